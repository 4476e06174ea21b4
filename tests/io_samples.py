"""Small input files of every kind the commands read, and a guard that turns a read that would
block on a FIFO into a test failure instead of a hang. Shared by the tests of the input and output
gates and by the CLI contract test."""

from __future__ import annotations

import math
import os
import shutil
import threading
import time
from contextlib import contextmanager
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LOG_COLUMNS = "time [s],speed [km/h],steering_angle [deg],lateral_acceleration [m/s^2]"


def log_rows(n: int = 600, dt: float = 0.02):
    """``n`` rows of a smooth drive: 50 km/h, a 0.3 Hz steering sine and its lateral acceleration."""
    for i in range(n):
        t = i * dt
        yield (
            t,
            50.0 + 5.0 * math.sin(0.05 * t),
            40.0 * math.sin(2 * math.pi * 0.3 * t),
            2.0 * math.sin(2 * math.pi * 0.3 * t),
        )


def write_log(path: Path, n: int = 600, dt: float = 0.02) -> Path:
    """A drive log CSV (``asc drive LOG``, ``asc usage LOG``) of ``n`` samples."""
    lines = [LOG_COLUMNS] + [f"{t:.4f},{v:.4f},{d:.4f},{a:.5f}" for t, v, d, a in log_rows(n, dt)]
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


def write_parquet(path: Path, columns: dict, metadata: dict | None = None) -> Path:
    """A Parquet file of ``columns`` (name -> pyarrow array or list), with field ``metadata``
    (name -> {key: value})."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    fields, arrays = [], []
    for name, values in columns.items():
        arr = values if isinstance(values, (pa.Array, pa.ChunkedArray)) else pa.array(values)
        fields.append(pa.field(name, arr.type, metadata=(metadata or {}).get(name)))
        arrays.append(arr)
    path.parent.mkdir(parents=True, exist_ok=True)
    pq.write_table(pa.Table.from_arrays(arrays, schema=pa.schema(fields)), path)
    return path


def fleet_columns(n: int = 600, dt: float = 0.02) -> dict:
    rows = list(log_rows(n, dt))
    return {name: [r[i] for r in rows] for i, name in enumerate(LOG_COLUMNS.split(","))}


def write_spec(path: Path, source: str = "configs/reference.yaml") -> Path:
    shutil.copyfile(ROOT / source, path)
    return path


def write_table4(path: Path) -> Path:
    shutil.copyfile(ROOT / "configs" / "bench" / "reference-table4.csv", path)
    return path


def write_trace(path: Path, name: str = "front-step-17V.csv") -> Path:
    shutil.copyfile(ROOT / "configs" / "bench" / "examples" / name, path)
    return path


@contextmanager
def no_reader(fifo: Path, after: float = 3.0):
    """Fail the test, instead of hanging it, if anything opens ``fifo`` for reading: after
    ``after`` seconds a watchdog opens it for writing without blocking (which succeeds only when
    a reader is waiting) and closes it, so a blocked reader sees the end of the file. Yields a
    dict whose ``"reader"`` is True when a reader was found."""
    seen = {"reader": False}
    done = threading.Event()

    def watch():
        deadline = time.monotonic() + after
        while not done.wait(0.1):
            if time.monotonic() < deadline:
                continue
            try:
                fd = os.open(fifo, os.O_WRONLY | os.O_NONBLOCK)
            except OSError:  # ENXIO: nobody reads it, as it should be
                continue
            seen["reader"] = True
            os.close(fd)

    thread = threading.Thread(target=watch, daemon=True)
    thread.start()
    try:
        yield seen
    finally:
        done.set()
        thread.join(2.0)
