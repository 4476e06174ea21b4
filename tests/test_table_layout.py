"""The plain text of a terminal table on a pipe (asc_sizing.output.table.layout) against rich itself:
what the command prints without rich is what it printed through rich, character for character,
or the layout declines and rich prints it."""

from __future__ import annotations

import random

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from rich.cells import cell_len

from asc_sizing.cli import common
from asc_sizing.output import render
from asc_sizing.output.table import layout
from asc_sizing.output.table.layout import Group, Padding, Table, Text, plain_text
from asc_sizing.sheet.cache import size_sheet


def printed(renderable, capsys, monkeypatch, plain: bool) -> str:
    """What ``asc`` writes on a pipe for ``renderable``: through the plain layout or through rich."""
    monkeypatch.setattr(common, "_plain_stdout", lambda: plain)
    monkeypatch.setitem(common.OUTPUT, "quiet", False)
    monkeypatch.delenv("FORCE_COLOR", raising=False)
    monkeypatch.delenv("TTY_COMPATIBLE", raising=False)
    capsys.readouterr()
    common.print_rich(renderable)
    return capsys.readouterr().out


def test_narrow_characters_are_one_cell_wide_for_rich():
    wide = sorted(c for c in layout.NARROW if cell_len(c) != 1)
    assert wide == []


def test_the_reference_sheet_is_printed_without_rich_as_rich_prints_it(capsys, monkeypatch, tmp_path):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    doc = render("sheet", "table", size_sheet(None, use_cache=False))
    assert plain_text(doc, common.MAX_WIDTH) is not None  # the layout takes it
    assert printed(doc, capsys, monkeypatch, plain=True) == printed(doc, capsys, monkeypatch, plain=False)


# cells: ASCII, the sheet's symbols, blanks at either end, and what only rich lays out right
# (markup, emoji codes, wide and control characters, tabs)
PIECES = ["a", "Torque", "585", " ", "  x", "y  ", "±", "≥", "⚑", "—", "é", "β", "[1]", "(Eq. 16)", "", "at 40 A"]
RICH_ONLY = ["[bold]b[/bold]", ":smile:", "漢字", "\t", "\x07", "\\[x]", "[#ff0000]r", "e\u0301"]
cell_text = st.lists(st.sampled_from(PIECES * 12 + RICH_ONLY), max_size=5).map("".join)


@st.composite
def documents(draw):
    n_cols = draw(st.integers(1, 5))
    table = Table(
        title=draw(st.sampled_from(["Front actuator"] * 4 + ["", "A title wider than a narrow table", "[b]x"])),
        title_justify="left",
        title_style="bold",
        expand=False,
    )
    for _ in range(n_cols):
        table.add_column(
            draw(st.sampled_from(["Item", "Requirement", "Ref", "Unit of the value", "x"])),
            justify=draw(st.sampled_from(["left", "right"])),
            no_wrap=draw(st.booleans()),
        )
    for _ in range(draw(st.integers(1, 4))):
        cells = [draw(cell_text) for _ in range(n_cols)]
        table.add_row(*(Text(c) if draw(st.booleans()) else c for c in cells))
    notes = Text()
    for _ in range(draw(st.integers(0, 4))):
        notes.append(draw(cell_text), style=draw(st.sampled_from([None, "bold", "dim"])))
        notes.append(draw(st.sampled_from(["\n", "; ", ""])))
    long_line = Text("w" * draw(st.sampled_from([10, 200, 399, 401])))
    return Group(Text(draw(cell_text), style="bold"), Text(""), table, Padding(notes, (0, 0, 0, 1)), long_line)


@settings(max_examples=150, deadline=None)
@given(documents())
def test_plain_text_is_rich_s_text_or_declines(doc):
    import io

    from rich.console import Console

    text = plain_text(doc, common.MAX_WIDTH)
    if text is None:
        return
    width = common._fitting_width(doc, 80, unwrapped=True)
    console = Console(file=io.StringIO(), width=width, force_terminal=False, color_system=None)
    with console.capture() as captured:
        console.print(doc)
    assert text == "".join(line.rstrip() + "\n" for line in captured.get().splitlines())


@pytest.mark.parametrize("cell", RICH_ONLY)
def test_what_only_rich_lays_out_goes_to_rich(cell):
    t = Table(title="t")
    t.add_column("c")
    t.add_row(cell)
    assert plain_text(Group(t), common.MAX_WIDTH) is None
    assert plain_text(Group(Text("x" * (common.MAX_WIDTH + 1))), common.MAX_WIDTH) is None


def test_a_shuffled_sheet_table_matches_rich(capsys, monkeypatch):
    """Columns of the sheet's shape with values of different widths on either side of the header's."""
    rng = random.Random(7)
    t = Table(title="Rear actuator", title_justify="left", title_style="bold", expand=False)
    for name, justify in (("Item", "left"), ("Requirement", "right"), ("Computed", "right"), ("Ref", "left")):
        t.add_column(name, justify=justify, no_wrap=name != "Item")
    for k in range(6):
        t.add_row(*("x" * rng.randint(0, 15) + " " * rng.randint(0, 2) for _ in range(3)), f"[{k}]")
    doc = Group(t)
    assert printed(doc, capsys, monkeypatch, plain=True) == printed(doc, capsys, monkeypatch, plain=False)
