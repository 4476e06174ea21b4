"""ASAM MDF4 records (``.mf4``, ``.mdf``: CANape, INCA, Vector loggers) through ``asammdf``.

Optional extra ``mdf`` (``pip install -e '.[mdf]'`` in a clone); imported only when such a file is read.

Each channel is read on its own (``MDF.get``) with its own time base, and resampled by linear
interpolation onto the time base of the torque channel. No table over the union of all time
bases is ever built (``MDF.to_dataframe`` can run out of memory on long multi-rate records).
Channels are picked by name, through the channel map where the names are not the documented ones,
and by ``group``/``index`` where a name occurs in several groups. Test conditions come from the
channel map, the command line, or ``key: value`` lines in the file's header comment.
"""

from __future__ import annotations

import logging
import re
from pathlib import Path

from asc_sizing.bench._csv import Cell, meta_key
from asc_sizing.bench.channels import CHANNELS, TESTS, TRACE_META, build_trace, channel_key, map_columns, test_kind
from asc_sizing.bench.types import Trace
from asc_sizing.schema.loader import InputError, Problem

_MASTER_NAMES = {"time", "t", "timestamps", "zeit"}


def binary_record(path, what: str, extra: str, module: str):
    """A binary record's path checked (a regular file) and the optional reader ``module`` imported;
    either failing is an :class:`InputError` that names the fix."""
    import importlib

    from asc_sizing.io.inputs import regular_file

    file = regular_file(path, what.removesuffix("s"))  # a FIFO or device is refused before any reader opens it
    try:
        return file, importlib.import_module(module)
    except ImportError:
        msg = f"reading {what} needs the {extra} extra: pip install -e '.[{extra}]' in a clone of asc-sizing"
        raise InputError([Problem(file, None, None, "", msg)]) from None


def comment_meta(comment: str) -> dict[str, Cell]:
    """``key: value`` lines of an MDF header comment (its XML tags dropped)."""
    text = re.sub(r"<[^>]+>", "\n", comment or "")
    out: dict[str, Cell] = {}
    for line in text.splitlines():
        m = re.match(r"^\s*([A-Za-z][\w ]*?)\s*:\s*(.+?)\s*$", line)
        if m and meta_key(m.group(1)) in TRACE_META:
            out.setdefault(meta_key(m.group(1)), Cell(m.group(2), None, None))
    return out


def read_mdf(path: str | Path, defaults: dict[str, str], profile=None) -> Trace:
    """Read an MDF4 record into a :class:`~asc_sizing.bench.types.Trace` (SI, torque time base)."""
    import numpy as np

    file, asammdf = binary_record(path, "MDF4 files", "mdf", "asammdf")
    MDF = asammdf.MDF
    log = logging.getLogger("asammdf")
    level = log.level
    log.setLevel(logging.CRITICAL)  # asammdf logs what it then raises; the message below says it
    try:
        try:
            mdf = MDF(file)
        except Exception as exc:  # asammdf raises many kinds on a damaged or foreign file
            raise InputError([Problem(file, None, None, "", f"not a readable MDF file: {exc}"[:300])]) from None
        try:
            return _read(mdf, file, defaults, profile, np)
        finally:
            mdf.close()
    finally:
        log.setLevel(level)


def _pick(mdf, file: str, channel: str, name: str, group, index):
    """The signal of one recorded channel; a name found in several groups needs group and index."""
    where = mdf.whereis(name)
    if not where:
        raise InputError([Problem(file, None, None, channel, f"no channel named {name!r} in the file")])
    if group is None and len(where) > 1:
        places = ", ".join(f"group {g} index {i}" for g, i in where)
        raise InputError(
            [
                Problem(
                    file,
                    None,
                    None,
                    channel,
                    f"channel {name!r} occurs {len(where)} times ({places}); pick one with 'group:' and 'index:' "
                    "in the channel map",
                )
            ]
        )
    if group is not None and index is None:
        index = next((i for g, i in where if g == group), None)
        if index is None:
            raise InputError([Problem(file, None, None, channel, f"channel {name!r} is not in group {group}")])
    try:
        return mdf.get(name, group=group, index=index, raw=False)
    except Exception as exc:
        raise InputError([Problem(file, None, None, channel, f"cannot read channel {name!r}: {exc}"[:300])]) from None


def _read(mdf, file, defaults, profile, np) -> Trace:
    names = [n for n in mdf.channels_db if n.strip().lower() not in _MASTER_NAMES]
    picks: dict[str, tuple[str, object, object]] = {}  # channel -> (recorded name, group, index)
    if profile is not None:
        for channel, spec in profile.channels.items():
            if channel != "time":
                picks[channel] = (spec.name, spec.group, spec.index)
    for n in names:
        ch = channel_key(n.split("[")[0])
        if ch in CHANNELS and ch != "time" and ch not in picks:
            picks[ch] = (n, None, None)
    h = Cell("", None, None)
    if "torque" not in picks:
        listed = ", ".join(repr(n) for n in names[:8]) + (", ..." if len(names) > 8 else "")
        raise InputError(
            [
                Problem(
                    file,
                    None,
                    None,
                    "torque",
                    f"no torque channel; the file has {listed}: map them with a channel map (--profile rig.yaml)",
                )
            ]
        )
    signals = {ch: _pick(mdf, file, ch, *picks[ch]) for ch in picks}
    # header cells as the CSV reader sees them: "name [unit]" (the map's unit wins when given)
    cells, order = [], []
    for ch, sig in signals.items():
        unit = (sig.unit or "").strip()
        cells.append(Cell(f"{picks[ch][0]} [{unit}]" if unit else picks[ch][0], None, None))
        order.append(ch)
    columns, _ = map_columns(file, cells, profile)
    meta = comment_meta(getattr(mdf.header, "comment", "") or "")
    test = test_kind(meta, defaults, file, h)
    base = signals["torque"]
    t = np.asarray(base.timestamps, dtype=float)
    data = {"time": t}
    notes = []
    for col_ch, cm in columns.items():
        ch = order[cm.index]
        sig = signals[ch]
        ts = np.asarray(sig.timestamps, dtype=float)
        try:
            x = np.asarray(sig.samples, dtype=float)
        except (TypeError, ValueError):
            raise InputError([Problem(file, None, None, col_ch, f"channel {picks[ch][0]!r} is not numeric")]) from None
        if x.ndim != 1 or x.size != ts.size or x.size < 2:
            raise InputError([Problem(file, None, None, col_ch, f"channel {picks[ch][0]!r} is not a 1-D signal")])
        if not np.all(np.diff(ts) > 0):
            raise InputError([Problem(file, None, None, col_ch, "the time base of this channel does not increase")])
        if sig is not base:
            if ts[0] > t[0] or ts[-1] < t[-1]:
                notes.append(f"{col_ch}: its time base covers {ts[0]:.6g}..{ts[-1]:.6g} s, held at its ends")
            if ts.size != t.size or not np.array_equal(ts, t):
                x = np.interp(t, ts, x)
                notes.append(f"{col_ch} resampled onto the torque time base ({ts.size} -> {t.size} samples)")
        x = x * cm.scale + cm.offset if (cm.scale != 1.0 or cm.offset != 0.0) else x
        data[col_ch] = x * cm.factor
    missing = [n for n in TESTS[test] if not isinstance(n, tuple) and n not in data]
    if missing:
        raise InputError([Problem(file, None, None, missing[0], f"a {test} test needs a {missing[0]} channel")])
    return build_trace(file, test, meta, defaults, data, h, notes)
