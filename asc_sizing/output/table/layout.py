"""Terminal text and tables that need rich only at the terminal.

:class:`Text`, :class:`Table`, :class:`Padding` and :class:`Group` take the same calls as their
rich namesakes (the subset the requirement sheet uses) and record them. At a terminal the
command prints them through rich (``__rich__`` replays the calls on rich's own classes, so
colours, widths and wrapping are rich's). On a pipe or in a file, where the command prints every
line unwrapped and without styles, :func:`plain_text` writes the same characters without
importing rich (rich's import and layout are most of the start-up of ``asc size`` with a
warm cache). It returns None for anything whose rich layout it does not reproduce exactly
(markup or emoji codes in a string, control or wide characters, a line wider than the widest
non-terminal table, options it does not know); the command then prints through rich.
"""

from __future__ import annotations

import re

# characters rich draws one cell wide, besides printable ASCII (tests/test_table_layout.py holds
# this set to rich's own cell widths), written by code point: they reach only a UTF-8 stdout
NARROW = frozenset(
    [chr(c) for c in range(0xA1, 0x100) if c != 0xAD]  # Latin-1 letters and signs, no soft hyphen
    + [chr(c) for c in range(0x391, 0x3CA) if c != 0x3A2]  # Greek letters
    + list("\u2013\u2014\u2212\u2026\u2192\u2264\u2265\u207b\u2691")  # dashes, minus, ..., ->, <=, >=, ^-, flag
)
# what rich reads as markup or an emoji code in a plain string (a table cell or title): a tag
# ``[bold]``, ``[/]``, ``[#fff]``, ``[@click]``, an escaped bracket, ``:name:``
_MARKUP = re.compile(r"\[[a-z#/@]|\\|:\S*:")

# HEAVY_HEAD, rich's default table box: top, header row, header rule, rows, bottom
_TOP, _HEAD, _RULE = "\u250f\u2501\u2533\u2513", "\u2503 \u2503\u2503", "\u2521\u2501\u2547\u2529"
_ROW, _BOTTOM = "\u2502 \u2502\u2502", "\u2514\u2500\u2534\u2518"
_TABLE_OPTIONS = {"title", "title_justify", "title_style", "expand"}
_COLUMN_OPTIONS = {"justify", "no_wrap"}


def _narrow(text: str) -> bool:
    """Every character of ``text`` is printable and one cell wide (``\\n`` separates lines)."""
    if text.isascii():
        return text.replace("\n", " ").isprintable()
    return all(("\x20" <= c < "\x7f") or c in NARROW or c == "\n" for c in text)


class Text:
    """rich's ``Text``: a base style and appended pieces, each with its own style."""

    def __init__(self, text: str = "", style: str = ""):
        self.text, self.style = text, style
        self.pieces: list[tuple[str, str | None]] = []

    def append(self, text: str, style: str | None = None) -> Text:
        self.pieces.append((text, style))
        return self

    @property
    def plain(self) -> str:
        return self.text + "".join(t for t, _ in self.pieces)

    def __rich__(self):
        from rich.text import Text as RichText

        out = RichText(self.text, style=self.style)
        for text, style in self.pieces:
            out.append(text, style=style)
        return out

    def _lines(self) -> list[str] | None:
        text = self.plain
        return text.split("\n") if _narrow(text) else None


class Padding:
    """rich's ``Padding`` of a renderable by ``(top, right, bottom, left)`` cells."""

    def __init__(self, renderable, pad: tuple[int, int, int, int]):
        self.renderable, self.pad = renderable, pad

    def __rich__(self):
        from rich.padding import Padding as RichPadding

        return RichPadding(_rich(self.renderable), self.pad)

    def _lines(self) -> list[str] | None:
        top, _, bottom, left = self.pad
        inner = _lines(self.renderable)
        if inner is None or top or bottom:
            return None
        return [" " * left + line for line in inner]


class Group:
    """rich's ``Group``: renderables one below the other."""

    def __init__(self, *renderables):
        self.renderables = renderables

    def __rich__(self):
        from rich.console import Group as RichGroup

        return RichGroup(*(_rich(r) for r in self.renderables))

    def _lines(self) -> list[str] | None:
        out: list[str] = []
        for r in self.renderables:
            lines = _lines(r)
            if lines is None:
                return None
            out += lines
        return out


class Table:
    """rich's ``Table`` with its default box, header and padding: columns and rows of cells
    (strings, which rich reads as markup, or :class:`Text`)."""

    def __init__(self, **options):
        self.options = options
        self.columns: list[tuple[str, dict]] = []
        self.rows: list[tuple] = []

    def add_column(self, header: str, **options) -> None:
        self.columns.append((header, options))

    def add_row(self, *cells) -> None:
        self.rows.append(cells)

    def __rich__(self):
        from rich.table import Table as RichTable

        table = RichTable(**self.options)
        for header, options in self.columns:
            table.add_column(header, **options)
        for cells in self.rows:
            table.add_row(*(_rich(c) for c in cells))
        return table

    def _lines(self) -> list[str] | None:
        o = self.options
        if set(o) - _TABLE_OPTIONS or o.get("expand") or o.get("title_justify", "left") != "left":
            return None
        if not self.rows or any(set(opt) - _COLUMN_OPTIONS for _, opt in self.columns):
            return None
        justify = [opt.get("justify", "left") for _, opt in self.columns]
        if any(j not in ("left", "default", "right") for j in justify):
            return None
        grid = [[_cell(h) for h, _ in self.columns]] + [[_cell(c) for c in row] for row in self.rows]
        if any(len(row) != len(self.columns) or None in row for row in grid):
            return None
        widths = [max(len(row[j]) for row in grid) + 2 for j in range(len(self.columns))]

        def rule(box: str) -> str:
            return box[0] + box[2].join(box[1] * w for w in widths) + box[3]

        def line(box: str, row: list[str]) -> str:
            # rich right-justifies a cell's text without its trailing blanks
            cells = (
                f" {c.rstrip().rjust(w - 2)} " if j == "right" else f" {c.ljust(w - 2)} "
                for c, w, j in zip(row, widths, justify)
            )
            return box[0] + box[2].join(cells) + box[3]

        out = []
        title = o.get("title")
        if title:
            title = _cell(title)
            if title is None or len(title) > sum(widths) + len(widths) + 1:
                return None  # rich would wrap the title to the table's width
            out.append(title)
        out += [rule(_TOP), line(_HEAD, grid[0]), rule(_RULE)]
        out += [line(_ROW, row) for row in grid[1:]]
        out.append(rule(_BOTTOM))
        return out


def _cell(c) -> str | None:
    """The one line of a table cell or title, or None when rich would not draw it as written."""
    if isinstance(c, Text):
        lines = c._lines()
        return lines[0] if lines is not None and len(lines) == 1 else None
    if isinstance(c, str) and "\n" not in c and _narrow(c) and not _MARKUP.search(c):
        return c
    return None


def _rich(r):
    return r.__rich__() if isinstance(r, (Text, Padding, Group, Table)) else r


def _lines(r) -> list[str] | None:
    return r._lines() if isinstance(r, (Text, Padding, Group, Table)) else None


def plain_text(renderable, max_width: int) -> str | None:
    """The lines rich prints for ``renderable`` on a console without styles that is at least as
    wide as its widest line, each without trailing blanks; None when that is not certain
    (see the module's docstring) or when a line is wider than ``max_width`` cells."""
    lines = _lines(renderable)
    if lines is None or max((len(x) for x in lines), default=0) > max_width:
        return None
    return "".join(line.rstrip() + "\n" for line in lines)
