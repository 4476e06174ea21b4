"""The exit-code contract: 0 pass, 1 fail, 2 bad input or usage, 3 internal error. A bug never
exits 1 (CI would read it as a failing verdict), and non-UTF-8 output streams work."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from asc_sizing.cli._runtime import ASCII_FALLBACK

ROOT = Path(__file__).resolve().parents[1]


def _boom(*args, **kwargs):
    raise ZeroDivisionError("float division by zero")


@pytest.mark.parametrize(
    "target, args",
    [
        ("asc_sizing.sheet.build.build_sheet", ["size", "--no-cache"]),
        ("asc_sizing.sheet.check.run_check", ["check", "configs/bench/reference-table4.csv"]),
        ("asc_sizing.sheet.diff.run_diff", ["diff", "configs/reference.yaml", "configs/reference.yaml"]),
        ("asc_sizing.motor.study.motor_study", ["motor"]),
        ("asc_sizing.model.scenarios.simulate_step", ["simulate", "step"]),
    ],
)
def test_unexpected_exception_is_exit_3_without_traceback(run_cli, monkeypatch, target, args):
    module, name = target.rsplit(".", 1)
    monkeypatch.setattr(__import__(module, fromlist=[name]), name, _boom)
    res = run_cli(args)
    assert res.exit_code == 3, res.output
    assert res.stdout == ""
    assert "Traceback" not in res.output
    assert res.stderr.startswith("error: internal error, please report: ZeroDivisionError: float division by zero")
    assert "--debug" in res.stderr


def test_debug_shows_the_traceback(run_cli, monkeypatch):
    monkeypatch.setattr("asc_sizing.sheet.build.build_sheet", _boom)
    res = run_cli(["--debug", "size", "--no-cache"])
    assert res.exit_code == 3
    assert "Traceback (most recent call last)" in res.stderr
    assert "_boom" in res.stderr


def test_debug_environment_variable_shows_the_traceback(run_cli, monkeypatch):
    monkeypatch.setattr("asc_sizing.sheet.build.build_sheet", _boom)
    monkeypatch.setenv("ASC_DEBUG", "1")
    res = run_cli(["size", "--no-cache"])
    assert res.exit_code == 3 and "Traceback" in res.stderr


def test_usage_error_stays_exit_2(run_cli):
    assert run_cli(["size", "--format", "yaml"]).exit_code == 2
    assert run_cli(["no-such-command"]).exit_code == 2


def test_exit_codes_are_in_the_help(run_cli):
    res = run_cli(["--help"])
    text = " ".join(res.stdout.split())
    assert "0 pass, 1 fail" in text and "2 bad input or usage" in text and "3 internal error" in text


def test_internal_error_of_a_real_process_exits_3(tmp_path):
    # the installed entry point, not only the in-process runner: a bug in a command is exit 3
    code = (
        "import sys, asc_sizing.sheet.build as s\n"
        "def boom(*a, **k):\n    raise RuntimeError('bug')\n"
        "s.build_sheet = boom\n"
        "sys.argv = ['asc', 'size', '--no-cache']\n"
        "from asc_sizing.cli import main\nmain()\n"
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert proc.returncode == 3, proc.stderr
    assert "internal error, please report: RuntimeError: bug" in proc.stderr
    assert "Traceback" not in proc.stderr


ASCII_ENV = {"PYTHONIOENCODING": "ascii"}
C_LOCALE = {"LC_ALL": "C", "LANG": "C", "PYTHONCOERCECLOCALE": "0", "PYTHONUTF8": "0"}
SLOW = pytest.mark.slow  # a process each: the default tier runs each format and each way to ASCII once


@pytest.mark.parametrize(
    "env, fmt",
    [
        pytest.param(ASCII_ENV, "markdown", id="markdown-PYTHONIOENCODING=ascii"),
        pytest.param(C_LOCALE, "table", id="table-LC_ALL=C"),
        pytest.param(ASCII_ENV, "table", id="table-PYTHONIOENCODING=ascii", marks=SLOW),
        pytest.param(C_LOCALE, "markdown", id="markdown-LC_ALL=C", marks=SLOW),
    ],
)
def test_non_utf8_stdout_gets_an_ascii_sheet(env, fmt):
    full = {k: v for k, v in os.environ.items() if k not in ("PYTHONIOENCODING", "PYTHONUTF8", "LC_ALL", "LANG")}
    full.update(env)
    proc = subprocess.run(
        [sys.executable, "-m", "asc_sizing", "size", "--format", fmt],
        capture_output=True,
        cwd=ROOT,
        env=full,
        timeout=60,
    )
    assert proc.returncode == 0, proc.stderr.decode("ascii", "replace")
    out = proc.stdout.decode("ascii")  # raises if anything but ASCII was written
    assert "49 +/- 4.9" in out or "49 +/- 4.9" in " ".join(out.split())
    assert ">=" in out


def test_ascii_fallback_covers_every_symbol_the_renderers_print():
    # every non-ASCII character in a renderer or CLI module has an ASCII spelling
    used = set()
    for folder in ("output", "cli"):
        for path in (ROOT / "asc_sizing" / folder).rglob("*.py"):
            used |= {c for c in path.read_text(encoding="utf-8") if ord(c) > 127}
    used -= set(ASCII_FALLBACK)
    assert not used, f"no ASCII spelling for {sorted(used)}"
