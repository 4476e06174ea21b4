"""Command-line interface: a thin layer over the engine. See :mod:`asc_sizing.cli.app`."""

from asc_sizing.cli.app import app, main

__all__ = ["app", "main"]
