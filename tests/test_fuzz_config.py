"""Property-based fuzzing of the spec: random mutations of configs/reference.yaml give exit 0, 1
or 2 -- never 3 (an internal error), never a traceback -- and leave ``-o`` untouched on exit 2.

Fixed seed (``derandomize``). The default tier runs a few examples of each property; the slow
tier (``make test-slow``) runs the long corpus, ``ASC_FUZZ_EXAMPLES`` examples (default 200)
of ``asc size`` and a quarter of that of ``asc check``/``asc diff``. A hang is caught by the
suite's per-test timeout, not by timing each example.
"""

from __future__ import annotations

import copy
import os
from pathlib import Path

import pytest
import yaml
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from typer.testing import CliRunner

from asc_sizing.cli import app

ROOT = Path(__file__).resolve().parents[1]
REFERENCE = yaml.safe_load((ROOT / "configs" / "reference.yaml").read_text(encoding="utf-8"))
FAST_EXAMPLES = 8  # default tier: about 0.15 s of CPU each
LONG_EXAMPLES = int(os.environ.get("ASC_FUZZ_EXAMPLES", "200"))  # slow tier
SENTINEL = "previous output\n"


def _paths(node, prefix=()):
    """Every path to a value (mappings and lists included) of the reference data."""
    out = []
    if isinstance(node, dict):
        for k, v in node.items():
            out.append((*prefix, k))
            out += _paths(v, (*prefix, k))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            out.append((*prefix, i))
            out += _paths(v, (*prefix, i))
    return out


PATHS = _paths(REFERENCE)

HOSTILE = st.one_of(
    st.sampled_from(
        [
            -1,
            0,
            -0.0,
            float("nan"),
            float("inf"),
            float("-inf"),
            1e308,
            -1e308,
            5e-324,
            10**400,
            -(10**30),
            "",
            "banana",
            "1e999 N*m",
            "1e308 kN*m",
            "-5 kg",
            "12 parsecs",
            "3 m/s^2",
            "49 N*m",
            "0.5 g",
            "1:20",
            "0200",
            "\u0666\u0666\u0665",
            True,
            None,
            [],
            {},
            [1, 2, 3],
            {"value": 1},
        ]
    ),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(10**6), max_value=10**6),
    st.text(max_size=12),
    st.builds(
        lambda x, u: f"{x:g} {u}",
        st.floats(-1e6, 1e6),
        st.sampled_from(["kg", "m", "N*m/deg", "V", "A", "Hz", "s", "deg", "ohm", "T"]),
    ),
)


def _get(data, path):
    for p in path:
        data = data[p]
    return data


@st.composite
def mutated(draw):
    """A mutated copy of the reference data, plus optional text-level edits."""
    data = copy.deepcopy(REFERENCE)
    for _ in range(draw(st.integers(1, 3))):
        path = draw(st.sampled_from(PATHS))
        try:
            parent = _get(data, path[:-1])
            parent[path[-1]]
        except (KeyError, IndexError, TypeError):
            continue  # an earlier mutation removed or replaced it
        kind = draw(st.sampled_from(["replace", "replace", "replace", "delete", "add"]))
        if kind == "replace":
            parent[path[-1]] = draw(HOSTILE)
        elif kind == "delete":
            del parent[path[-1]]
        elif isinstance(parent, dict):
            parent[draw(st.sampled_from(["colour", "extra", "tolerance", "value", "front"]))] = draw(HOSTILE)
        else:
            parent.append(draw(HOSTILE))
    text = yaml.safe_dump(data, sort_keys=False, allow_unicode=True)
    lines = text.splitlines(keepends=True)
    edit = draw(st.sampled_from(["none", "none", "duplicate_line", "truncate"]))
    if edit == "duplicate_line" and lines:
        i = draw(st.integers(0, len(lines) - 1))
        lines.insert(i, lines[i])  # a duplicated key, or a line that no longer parses
    elif edit == "truncate" and lines:
        lines = lines[: draw(st.integers(0, len(lines) - 1))]
    return "".join(lines)


def _fuzz(examples: int):
    return settings(
        max_examples=examples,
        derandomize=True,
        deadline=None,
        database=None,
        suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
    )


def _size_never_crashes(tmp_path_factory, text):
    tmp = tmp_path_factory.mktemp("fuzz")
    spec, out = tmp / "spec.yaml", tmp / "out.json"
    spec.write_text(text, encoding="utf-8")
    out.write_text(SENTINEL, encoding="utf-8")
    res = CliRunner().invoke(app, ["size", str(spec), "--format", "json", "-o", str(out)])
    assert res.exit_code in (0, 1, 2), f"exit {res.exit_code}: {res.stderr}\n--- spec:\n{text}"
    assert res.exception is None or isinstance(res.exception, SystemExit), repr(res.exception)
    assert "Traceback" not in res.stdout + res.stderr
    if res.exit_code == 2:
        assert out.read_text(encoding="utf-8") == SENTINEL
        assert res.stderr.startswith("error: "), res.stderr
    else:
        assert out.read_text(encoding="utf-8") != SENTINEL


def _check_and_diff_never_crash(tmp_path_factory, text):
    tmp = tmp_path_factory.mktemp("fuzz")
    spec = tmp / "spec.yaml"
    spec.write_text(text, encoding="utf-8")
    table4 = str(ROOT / "configs" / "bench" / "reference-table4.csv")
    for args in (
        ["check", table4, "--config", str(spec), "--no-model", "-f", "json"],
        ["diff", str(ROOT / "configs" / "reference.yaml"), str(spec), "--bench", table4, "-f", "json"],
    ):
        res = CliRunner().invoke(app, args)
        assert res.exit_code in (0, 1, 2), f"{args[0]}: exit {res.exit_code}: {res.stderr}\n--- spec:\n{text}"
        assert "Traceback" not in res.stdout + res.stderr


test_mutated_spec_never_crashes = _fuzz(FAST_EXAMPLES)(given(text=mutated())(_size_never_crashes))
test_mutated_spec_in_check_and_diff_never_crashes = _fuzz(max(1, FAST_EXAMPLES // 4))(
    given(text=mutated())(_check_and_diff_never_crash)
)
test_mutated_spec_never_crashes_long = pytest.mark.slow(
    _fuzz(LONG_EXAMPLES)(given(text=mutated())(_size_never_crashes))
)
test_mutated_spec_in_check_and_diff_never_crashes_long = pytest.mark.slow(
    _fuzz(max(1, LONG_EXAMPLES // 4))(given(text=mutated())(_check_and_diff_never_crash))
)
