"""GitHub-flavoured Markdown, one module per result type (fits a CI job summary). Every string
from outside goes through :func:`cell` (text) or :func:`code` (a name in a code span), the
Markdown escapers of :mod:`asc_sizing.output.escape`."""

from __future__ import annotations

from asc_sizing.output.escape import code as _code
from asc_sizing.output.escape import markdown


def cell(text) -> str:
    """``text`` for a table cell or a line: no HTML, link or image can start in it, pipes escaped,
    line breaks as ``<br>``."""
    return markdown(text)


def code(text, table: bool = False) -> str:
    """``text`` (a path, a file name) as a code span; ``table``: inside a table cell."""
    return _code(text, table)
