"""asc-sizing: requirement sheets for electric active stabilizer actuators."""

__version__ = "0.2.0"
