"""Vehicle in the loop."""
