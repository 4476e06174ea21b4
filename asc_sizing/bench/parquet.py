"""Parquet records (a trace already converted from the rig's format) through ``pyarrow``.

Optional extra ``parquet`` (``pip install -e '.[parquet]'`` in a clone); imported only when such a file is read.
Column names follow the CSV header convention (``torque [N*m]``), or a channel map; a column
without ``[unit]`` may carry its unit in the field metadata (``unit``). Conditions (``test``,
``step_voltage``...) come from the file's key-value metadata, the channel map or the command line.
"""

from __future__ import annotations

from pathlib import Path

from asc_sizing.bench._csv import Cell, meta_key
from asc_sizing.bench.channels import TRACE_META, build_trace, map_columns, test_kind
from asc_sizing.bench.mdf import binary_record
from asc_sizing.bench.types import Trace
from asc_sizing.schema.loader import InputError, Problem


def read_parquet(path: str | Path, defaults: dict[str, str], profile=None) -> Trace:
    """Read a Parquet record into a :class:`~asc_sizing.bench.types.Trace` (SI channels)."""
    import numpy as np

    from asc_sizing.io.inputs import open_binary

    file, pq = binary_record(path, "Parquet files", "parquet", "pyarrow.parquet")
    with open_binary(path, "Parquet file") as fh:
        return _read(pq, fh, file, defaults, profile, np)


def _read(pq, fh, file: str, defaults, profile, np) -> Trace:
    try:
        pf = pq.ParquetFile(fh)
        schema = pf.schema_arrow
    except Exception as exc:  # pyarrow raises several kinds on a damaged file
        raise InputError([Problem(file, None, None, "", f"not a readable Parquet file: {exc}"[:300])]) from None
    cells = []
    for f in schema:
        unit = (f.metadata or {}).get(b"unit")
        text = f.name if unit is None or "[" in f.name else f"{f.name} [{unit.decode('utf-8', 'replace')}]"
        cells.append(Cell(text, None, None))
    meta = {}
    for k, v in (schema.metadata or {}).items():
        key = meta_key(k.decode("utf-8", "replace"))
        if key in TRACE_META:
            meta[key] = Cell(v.decode("utf-8", "replace"), None, None)
    columns, ignored = map_columns(file, cells, profile)
    h = Cell("", None, None)
    test = test_kind(meta, defaults, file, h)
    try:
        table = pf.read(columns=[schema.names[c.index] for c in columns.values()])
    except Exception as exc:
        raise InputError([Problem(file, None, None, "", f"cannot read the columns: {exc}"[:300])]) from None
    data = {}
    for name, cm in columns.items():
        col = table.column(schema.names[cm.index])
        if col.null_count:
            raise InputError([Problem(file, None, None, name, f"{col.null_count} missing values")])
        try:
            x = np.asarray(col.to_numpy(), dtype=float)
        except (TypeError, ValueError):
            raise InputError([Problem(file, None, None, name, "the column is not numeric")]) from None
        x = x * cm.scale + cm.offset if (cm.scale != 1.0 or cm.offset != 0.0) else x
        data[name] = x * cm.factor
    return build_trace(file, test, meta, defaults, data, h, [], ignored)
