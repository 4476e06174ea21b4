"""The long-record path of the bench CSV reader (pyarrow, where installed) against numpy's loadtxt:
the same bits where it reads a block, and every block it does not read is left to loadtxt and to
the line-by-line pass, so a bad cell is named by the same message."""

from __future__ import annotations

import io

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from asc_sizing.bench import _csv
from asc_sizing.bench.readers import read_trace
from asc_sizing.schema.loader import InputError

pytest.importorskip("pyarrow")

# numbers in the forms rigs write, with signs, exponents, leading zeros, too many digits for a
# double, out of range; and what is no number at all
NUMBERS = ["0", "-0", "17", "+3", "0.5", ".5", "5.", "-0.0012", "1e5", "1E-05", "2.5e+3", "007", "1e400", "1e-400"]
NUMBERS += ["3.14159265358979323846264338", "123456789012345678901234567890", "4.9406564584124654e-324"]
JUNK = ["", "1e", ".", "-", "1.2.3", "e5", "+-1", "--1", "1e5e5", "0x10", "nan", "inf", "1_0", " 1", "1 "]
field = st.one_of(st.sampled_from(NUMBERS * 8 + JUNK), st.floats(allow_nan=False).map(repr))  # junk now and then


def loadtxt(raw: bytes, offset: int, cols: list[int]):
    fh = io.BytesIO(raw)
    fh.seek(offset)
    kw = dict(usecols=cols, comments="#", quotechar='"', ndmin=2, dtype=float, encoding="latin-1")
    return np.loadtxt(fh, delimiter=",", **kw)


@st.composite
def bodies(draw):
    n = draw(st.integers(1, 4))
    rows = []
    for _ in range(draw(st.integers(1, 8))):
        k = n if draw(st.integers(0, 9)) else draw(st.integers(1, 5))  # now and then a row of another width
        rows.append(",".join(draw(field) for _ in range(k)))
    body = "\n".join(rows) + draw(st.sampled_from(["\n", "", "\n\n"]))
    cols = sorted(draw(st.sets(st.integers(0, n - 1), min_size=1)))
    return body.encode("ascii"), n, cols


@settings(max_examples=400, deadline=None)
@given(bodies())
def test_what_the_arrow_path_reads_loadtxt_reads_the_same(case):
    body, n, cols = case
    raw = b"a,b,c,d\n" + body
    offset = 8
    old = _csv.ARROW_MIN_BYTES
    _csv.ARROW_MIN_BYTES = 0
    try:
        got = _csv.arrow_numbers(raw, offset, ",", n, cols)
    finally:
        _csv.ARROW_MIN_BYTES = old
    if got is None:
        return  # left to loadtxt (and the line-by-line pass)
    want = loadtxt(raw, offset, cols)  # must not fail where the arrow path read the block
    assert got.shape == want.shape
    assert np.array_equal(got, want) and np.array_equal(np.signbit(got), np.signbit(want))


@pytest.fixture(autouse=True)
def _small_threshold(monkeypatch):
    """The arrow path from 256 kB on, so that a trace above its threshold stays cheap to read
    (the path is the same above any threshold)."""
    monkeypatch.setattr(_csv, "ARROW_MIN_BYTES", 1 << 18)


def _long_trace(tmp_path, bad: str | None = None):
    """A voltage-step trace of about 400 kB (above the arrow path's threshold)."""
    rows = 10_000
    t = np.arange(rows) * 1e-4
    T = 900.0 * (1.0 - np.exp(-t / 0.5)) * (1.0 - np.exp(-t / 0.004))
    buf = io.StringIO()
    np.savetxt(buf, np.column_stack([t, np.where(t > 0, 17.0, 0.0), T, T / 49.0]), fmt="%.9g", delimiter=",")
    lines = buf.getvalue().split("\n")
    if bad is not None:
        lines[8_000] = lines[8_000].rsplit(",", 1)[0] + "," + bad
    p = tmp_path / "step.csv"
    p.write_text("# test: voltage_step\ntime [s],voltage [V],torque [N*m],angle [deg]\n" + "\n".join(lines))
    assert p.stat().st_size > _csv.ARROW_MIN_BYTES
    return p


def test_a_long_record_reads_the_same_with_and_without_pyarrow(tmp_path, monkeypatch):
    p = _long_trace(tmp_path)
    read = []
    arrow_numbers = _csv.arrow_numbers
    monkeypatch.setattr(_csv, "arrow_numbers", lambda *a: read.append(arrow_numbers(*a)) or read[-1])
    with_arrow = read_trace(p).channels
    assert read and read[0] is not None  # the block went through the arrow path
    monkeypatch.setattr(_csv, "_arrow_installed", False)
    without = read_trace(p).channels
    assert with_arrow.keys() == without.keys()
    for name in with_arrow:
        assert np.array_equal(with_arrow[name], without[name])


@pytest.mark.parametrize("bad", ["1.2.3", "", "x"])
def test_a_bad_cell_of_a_long_record_is_named_as_without_pyarrow(tmp_path, monkeypatch, bad):
    p = _long_trace(tmp_path, bad)
    messages = []
    for installed in (True, False):
        monkeypatch.setattr(_csv, "_arrow_installed", installed)
        with pytest.raises(InputError) as err:
            read_trace(p)
        messages.append(str(err.value))
    assert messages[0] == messages[1]
    assert ":8003:" in messages[0]  # two header lines above the rows
