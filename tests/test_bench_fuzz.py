"""Property test: mutated bench files never end in a traceback.

Random mutations of the bench examples (random bytes, truncation, NaN/inf, duplicated or
reversed time, dropped columns) through ``asc check --no-model`` in this process: the exit code
is 0, 1 or 2 and nothing escapes. Fixed seed (``derandomize``) and a bounded number of examples,
so the run is the same every time: a few examples in the default tier, ``ASC_FUZZ_EXAMPLES``
(default 200) in the slow tier. The identification is fuzzed on a smaller set of mutated step
records below.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from asc_sizing.cli import app

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = sorted((ROOT / "configs" / "bench" / "examples").glob("*.csv"))
ROWS = 400  # rows kept of each example: enough for the extraction, fast to read


def _trimmed(path: Path) -> list[str]:
    lines = path.read_text(encoding="utf-8").splitlines()
    head = [ln for ln in lines if ln.startswith("#")]
    body = [ln for ln in lines if not ln.startswith("#")]
    return head + body[: ROWS + 1]


SOURCES = [_trimmed(p) for p in EXAMPLES]
KINDS = ("bytes", "truncate", "nan", "inf", "dup_time", "reverse", "drop_col", "huge")


def mutate(lines: list[str], kind: str, a: int, b: int, junk: bytes) -> bytes:
    head = [ln for ln in lines if ln.startswith("#")]
    header, rows = lines[len(head)], lines[len(head) + 1 :]
    i = a % len(rows)
    j = b % len(rows)
    if kind == "truncate":
        text = "\n".join(lines)
        return text[: (a * 7919) % (len(text) + 1)].encode()
    if kind == "bytes":
        raw = "\n".join(lines).encode()
        k = (a * 104729) % (len(raw) + 1)
        return raw[:k] + junk + raw[k + (b % 5) :]
    if kind in ("nan", "inf", "huge"):
        f = rows[i].split(",")
        f[b % len(f)] = {"nan": "nan", "inf": "-inf", "huge": "9" * 320}[kind]
        rows = rows[:i] + [",".join(f)] + rows[i + 1 :]
    elif kind == "dup_time":
        rows = rows[: i + 1] + [rows[i]] + rows[i + 1 :]
    elif kind == "reverse":
        lo, hi = sorted((i, j))
        rows = rows[:lo] + rows[lo : hi + 1][::-1] + rows[hi + 1 :]
    elif kind == "drop_col":
        n = len(header.split(","))
        c = b % n
        header = ",".join(x for k, x in enumerate(header.split(",")) if k != c)
        rows = [",".join(x for k, x in enumerate(r.split(",")) if k != c) for r in rows]
    return "\n".join([*head, header, *rows, ""]).encode()


FAST_EXAMPLES = 12  # the default tier: about 0.03 s of CPU each
LONG_EXAMPLES = int(os.environ.get("ASC_FUZZ_EXAMPLES", "200"))  # the slow tier


def _fuzz(examples: int):
    return settings(
        max_examples=examples,
        deadline=None,
        derandomize=True,
        database=None,
        suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
    )


_mutation = given(
    src=st.integers(0, len(SOURCES) - 1),
    kind=st.sampled_from(KINDS),
    a=st.integers(0, 10**6),
    b=st.integers(0, 10**6),
    junk=st.binary(min_size=1, max_size=12),
)


def _never_crashes(tmp_path, src, kind, a, b, junk):
    path = tmp_path / "mutated.csv"
    path.write_bytes(mutate(SOURCES[src], kind, a, b, junk))
    res = CliRunner().invoke(app, ["check", str(path), "--no-model", "--format", "json"])
    assert res.exception is None or isinstance(res.exception, SystemExit), (kind, repr(res.exception))
    assert res.exit_code in (0, 1, 2), (kind, res.exit_code, res.stderr[-500:])


test_mutated_bench_files_never_crash = _fuzz(FAST_EXAMPLES)(_mutation(_never_crashes))
test_mutated_bench_files_never_crash_long = pytest.mark.slow(_fuzz(LONG_EXAMPLES)(_mutation(_never_crashes)))


@pytest.mark.slow  # three Gauss-Newton fits on hostile records (about 1.3 s of CPU)
def test_identification_on_mutated_steps_never_crashes(tmp_path):
    """Steps the identification must survive: a reversed stretch of torque, a flat record, a
    step at the very end."""
    from asc_sizing.bench.check import load_bench
    from asc_sizing.bench.model_check import identify_all
    from asc_sizing.schema.loader import load_config

    cfg = load_config(None)[0]
    t = np.arange(0.0, 0.6, 1e-3)  # 0.6 s at 1 kHz: the step at 0.1 s, 0.5 s of response
    s = np.clip(t - 0.1, 0, None)
    T = 800 * (1 - np.exp(-s / 0.4))
    cases = {
        "reversed": np.concatenate([T[:200], T[200:400][::-1], T[400:]]),
        "flat": np.zeros_like(t),
        "late": 800 * (t > t[-1] - 0.005),
    }
    for name, y in cases.items():
        p = tmp_path / f"{name}.csv"
        rows = "".join(f"{a:.4f},{17.0 if a >= 0.1 else 0.0},{b:.4f}\n" for a, b in zip(t, y))
        p.write_text("# test: voltage_step\ntime [s],voltage [V],torque [N*m]\n" + rows, encoding="utf-8")
        bench = load_bench([p])
        reports = identify_all(cfg, bench)  # must return, whatever the record
        assert isinstance(reports, tuple), name
