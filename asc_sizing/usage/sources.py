"""Finding trips in fleet logs and streaming their samples (Parquet and CSV).

* **Parquet**: a file, or a directory searched recursively for ``*.parquet``. Directory names of
  the form ``key=value`` (hive partitions such as ``vehicle=V01/trip=T0007``) name the trip:
  all files below the same partition values form one trip, read in file-name order. Without
  partition directories each file is one trip. Files and directories whose name starts with
  ``_`` or ``.`` are skipped (metadata, such as the generator's ``_synth.json``).
* **CSV**: each file is one trip (the bench CSV reader: ``#`` comments, units in the header).

Channels are found by name with the unit in the column name, as for bench traces:
``time [s]``, ``speed [km/h]``, ``steering_angle [deg]``, ``lateral_acceleration [m/s^2]``; other
columns are ignored. ``mapping`` renames columns (``{"steering_angle": "SWA [deg]"}``).
"""

from __future__ import annotations

import re
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from asc_sizing.io.columns import column_kinds
from asc_sizing.io.inputs import RECORD_BYTES, STREAMED_BYTES, files_in, open_binary, read_bytes, regular_file
from asc_sizing.schema.loader import InputError, Problem
from asc_sizing.units import UnitError, describe, parse_unit
from asc_sizing.usage.trip import CHANNELS

SI_UNITS = {"time": "s", "speed": "m/s", "steering_angle": "rad", "lateral_acceleration": "m/s^2"}
EXAMPLE = {"time": "s", "speed": "km/h", "steering_angle": "deg", "lateral_acceleration": "m/s^2"}
ALIASES = {
    "t": "time",
    "v": "speed",
    "vehicle_speed": "speed",
    "steering_wheel_angle": "steering_angle",
    "ay": "lateral_acceleration",
    "lateral_accel": "lateral_acceleration",
}
BATCH_ROWS = 65536  # record-batch rows (the trip's blocks are cut from them, whatever their size)
_HEADER = re.compile(r"^\s*([^\[\]()]*?)\s*(?:\[([^\]]*)\]|\(([^)]*)\))\s*$")


@dataclass(frozen=True)
class TripSource:
    """Where one trip's samples are: ``files`` read one after the other."""

    key: str
    kind: str  # "parquet" or "csv"
    files: tuple[str, ...]


@dataclass(frozen=True)
class Column:
    name: str  # column name in the file
    factor: float  # SI value = factor * file value


def _norm(name: str) -> str:
    key = re.sub(r"[\s\-]+", "_", name.strip().lower())
    return ALIASES.get(key, key)


def split_header(text: str) -> tuple[str, str | None]:
    """``"speed [km/h]"`` -> ``("speed", "km/h")``; no unit gives ``(name, None)``."""
    m = _HEADER.match(text)
    if not m:
        return _norm(text), None
    unit = m.group(2) if m.group(2) is not None else m.group(3)
    return _norm(m.group(1)), unit.strip()


def resolve_columns(names: list[str], file: str, mapping: dict[str, str] | None = None) -> list[Column]:
    """The four channels among a file's column names, with their SI factors.

    ``mapping[channel]`` is a column name in the file, or ``"NAME [UNIT]"`` for a column ``NAME``
    read in ``UNIT``. Raises :class:`InputError` for a missing channel or a unit of the wrong
    dimension.
    """
    mapping = mapping or {}
    found: dict[str, tuple[str, str | None]] = {}
    problems: list[Problem] = []
    for col in names:
        ch, unit = split_header(col)
        if ch in SI_UNITS and ch not in mapping:
            if ch in found:
                problems.append(Problem(file, None, None, col, f"channel {ch!r} appears twice"))
            found[ch] = (col, unit)
    for ch, target in mapping.items():
        if target in names:
            found[ch] = (target, split_header(target)[1])
        else:
            base, unit = split_header(target)
            raw = [c for c in names if c.strip() == target.split("[")[0].split("(")[0].strip()]
            if not raw:
                problems.append(Problem(file, None, None, ch, f"mapped column {target!r} is not in the file"))
                continue
            found[ch] = (raw[0], unit)
    out = []
    for ch in CHANNELS:
        if ch not in found:
            problems.append(
                Problem(
                    file,
                    None,
                    None,
                    ch,
                    f"channel missing: expected a column '{ch} [{EXAMPLE[ch]}]' (columns: {', '.join(names)[:200]})",
                )
            )
            continue
        col, unit = found[ch]
        if not unit:
            problems.append(Problem(file, None, None, col, f"column needs its unit, e.g. '{ch} [{EXAMPLE[ch]}]'"))
            continue
        try:
            u = parse_unit(unit)
        except UnitError as exc:
            problems.append(Problem(file, None, None, col, str(exc)))
            continue
        want = parse_unit(SI_UNITS[ch])
        if u.dim != want.dim:
            problems.append(
                Problem(
                    file,
                    None,
                    None,
                    col,
                    f"unit {unit!r} has dimension {describe(u.dim)}, expected {describe(want.dim)} "
                    f"(e.g. {EXAMPLE[ch]})",
                )
            )
            continue
        out.append(Column(col, u.factor))
    if problems:
        raise InputError(problems)
    return out


# ---------------------------------------------------------------- discovery
def _skipped(name: str) -> bool:
    return name.startswith(("_", "."))


def _partition_key(rel: Path) -> str | None:
    parts = [p for p in rel.parent.parts if "=" in p]
    return "/".join(parts) if parts else None


def discover(paths: list[str | Path]) -> list[TripSource]:
    """Trips in the given files and directories, sorted by key (the merge order)."""
    trips: dict[str, list[str]] = {}
    kinds: dict[str, str] = {}
    for given in paths:
        p = Path(given)
        if not p.exists():
            raise InputError([Problem(str(given), None, None, "", "no such file or directory")])
        if p.is_dir():
            # every .parquet file below, in path order; a FIFO or device among them is refused
            files = files_in(p, lambda name: name.endswith(".parquet"), recursive=True, skip=_skipped)
            if not files:
                raise InputError([Problem(str(given), None, None, "", "no .parquet files in this directory")])
            for f in files:
                rel = f.relative_to(p)
                part = _partition_key(rel)
                key = f"{p.name}/{part}" if part else f"{p.name}/{rel.as_posix()}"
                trips.setdefault(key, []).append(str(f))
                kinds[key] = "parquet"
        else:
            suffix = p.suffix.lower()
            if suffix == ".parquet":
                kind = "parquet"
            elif suffix in (".csv", ".txt", ".tsv"):
                kind = "csv"
            else:
                raise InputError(
                    [Problem(str(given), None, None, "", "expected a .parquet or .csv drive log, or a directory")]
                )
            regular_file(p, "drive log", STREAMED_BYTES if kind == "parquet" else RECORD_BYTES)
            key = p.name
            if key in trips:
                key = str(p)
            trips.setdefault(key, []).append(str(p))
            kinds[key] = kind
    return [TripSource(k, kinds[k], tuple(trips[k])) for k in sorted(trips)]


# ---------------------------------------------------------------- reading
@contextmanager
def _parquet_file(path: str):
    """The ``pyarrow.parquet.ParquetFile`` of ``path``, opened through the input gate (a FIFO
    put in its place is refused, not waited on)."""
    import pyarrow.parquet as pq

    with open_binary(path, "Parquet file", STREAMED_BYTES) as fh:
        try:
            pf = pq.ParquetFile(fh)
        except Exception as exc:  # pyarrow raises several kinds for a broken file
            raise InputError([Problem(path, None, None, "", f"not a readable Parquet file: {exc}"[:300])]) from None
        yield pf


def _parquet_columns(schema, file: str, mapping) -> tuple[list[Column], list]:
    """The four channel columns of a Parquet schema and how each is read. A column whose name
    carries no ``[unit]`` may carry it in its field metadata (``unit``), as for bench records."""
    shown, real = [], {}
    for f in schema:
        unit = (f.metadata or {}).get(b"unit")
        name = f.name if unit is None or "[" in f.name else f"{f.name} [{unit.decode('utf-8', 'replace')}]"
        shown.append(name)
        real[name] = f.name
    cols = [Column(real[c.name], c.factor) for c in resolve_columns(shown, file, mapping)]
    return cols, column_kinds(schema, cols, file)


def check_source(src: TripSource, mapping: dict[str, str] | None = None) -> None:
    """Check the channels of a trip's first file, their units and column types (a quick look
    before the full run)."""
    if src.kind == "parquet":
        with _parquet_file(src.files[0]) as pf:
            _parquet_columns(pf.schema_arrow, src.files[0], mapping)


def iter_blocks(src: TripSource, mapping: dict[str, str] | None = None, tally: list | None = None):
    """Yield the trip's samples as ``(columns, factors)``: the four channels (as
    :data:`CHANNELS`) in the file's units and the factors to SI. Each column is checked on the
    way (:mod:`asc_sizing.io.columns`: its type, timestamps in seconds, plausible values); the
    :class:`~asc_sizing.io.columns.ColumnKind` of every column read is appended to ``tally``
    (their counts of missing samples)."""
    if src.kind == "csv":
        yield from _csv_blocks(src.files[0], mapping, tally)
        return
    for path in src.files:
        with _parquet_file(path) as pf:
            cols, kinds = _parquet_columns(pf.schema_arrow, path, mapping)
            if tally is not None:
                tally.extend(kinds)
            names = [c.name for c in cols]
            factors = tuple(k.factor for k in kinds)
            row = 0
            try:
                for batch in pf.iter_batches(batch_size=BATCH_ROWS, columns=names, use_threads=False):
                    yield [k.values(batch.column(i), row) for i, k in enumerate(kinds)], factors
                    row += batch.num_rows
            except (ValueError, TypeError, OSError) as exc:
                raise InputError([Problem(path, None, None, "", f"cannot read the drive log: {exc}"[:300])]) from None


def _csv_blocks(path: str, mapping, tally=None):
    from asc_sizing.bench import number_problem, read_table
    from asc_sizing.io.columns import plain_kinds

    table = read_table(path, frozenset(), text_rows=True)
    names = [c.text for c in table.header]
    try:
        cols = resolve_columns(names, path, mapping)
    except InputError as err:  # point at the header cell where there is one
        cells = {c.text: c for c in table.header}
        first = table.header[0]
        raise InputError(
            [
                Problem(p.file, cells[p.field].line, cells[p.field].column, p.field, p.message)
                if p.field in cells
                else Problem(p.file, first.line, 1, p.field, p.message)
                for p in err.problems
            ]
        ) from None
    index = [names.index(c.name) for c in cols]
    block = np.empty((4, len(table.rows)))
    for r, row in enumerate(table.rows):
        for i, j in enumerate(index):
            text = row[j].strip() if j < len(row) else ""
            try:
                block[i, r] = float(text) if text else np.nan
            except ValueError:
                why = number_problem(text) or f"not a number: {text!r}"
                raise InputError([table.problem(r, j, why)]) from None
    kinds = plain_kinds(cols, path)
    for i, (k, j) in enumerate(zip(kinds, index)):
        k.checked(block[i], where=lambda r, why, j=j: table.problem(r, j, why))
    if tally is not None:
        tally.extend(kinds)
    yield block, tuple(c.factor for c in cols)


# ---------------------------------------------------------------- origin
@dataclass(frozen=True)
class Origin:
    """Where the trips come from, for the provenance of the targets they give.

    Attributes
    ----------
    logs : int
        Files read
    synthetic : bool or str
        True when every trip was written by ``asc usage synth``, ``"mixed"`` when some were
    synthetic_share : float
        Share of the trips that are synthetic [-]
    generator : dict or None
        The generator's record (name, seed, hours) from a ``_synth.json`` at an input root
    """

    logs: int
    synthetic: bool | str
    synthetic_share: float
    generator: dict | None


def _synthetic_file(path: str) -> bool:
    """Whether a Parquet file carries the generator's mark (its schema metadata; the footer only)."""
    import pyarrow.parquet as pq

    from asc_sizing.usage.synth import SYNTHETIC_KEY

    try:
        meta = pq.read_schema(path).metadata or {}
    except Exception:  # unreadable files are reported when they are read
        return False
    return meta.get(SYNTHETIC_KEY) == b"true"


def origin(paths: list[str | Path], sources: list[TripSource]) -> Origin:
    """The :class:`Origin` of the trips ``sources`` found under ``paths``: a trip is synthetic when
    its Parquet files carry the generator's mark or an input directory holds the generator's
    ``_synth.json``."""
    import json

    generator = None
    marked_dirs = []
    for given in paths:
        meta = Path(given) / "_synth.json"
        if Path(given).is_dir() and meta.is_file():
            marked_dirs.append(Path(given).name)
            try:
                d = json.loads(read_bytes(meta, "generator record"))
                generator = {"name": d.get("generator"), "seed": d.get("seed"), "hours": d.get("hours")}
            except (InputError, ValueError):
                generator = {"name": "asc usage synth"}
    flags = []
    for src in sources:
        in_dir = src.key.split("/", 1)[0] in marked_dirs
        flags.append(in_dir or (src.kind == "parquet" and _synthetic_file(src.files[0])))
    share = sum(flags) / len(flags) if flags else 0.0
    synthetic: bool | str = True if share == 1.0 else ("mixed" if share > 0.0 else False)
    if synthetic and generator is None:
        generator = {"name": "asc usage synth"}
    return Origin(sum(len(s.files) for s in sources), synthetic, share, generator)
