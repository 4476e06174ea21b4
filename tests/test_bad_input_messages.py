"""Bad input is exit 2 with a message that names the place, never exit 3 or a verdict; and nothing
but the tool's own messages reaches stderr."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time

import pytest
from conftest import ROOT


def test_an_override_of_1e300_is_a_failing_sheet_not_a_crash(run_cli, write_config):
    cfg = write_config({"value: 585 N*m": "value: 1e300 N*m"})
    res = run_cli(["size", cfg.path, "-f", "json", "--no-cache"])
    assert res.exit_code == 1, res.output  # was ZeroDivisionError, exit 3
    assert '"id": "motor_fit"' in res.stdout


def test_a_negative_test_condition_in_a_bench_summary_is_refused(run_cli, tmp_path):
    text = (ROOT / "configs" / "bench" / "reference-table4.csv").read_text(encoding="utf-8")
    bench = tmp_path / "neg.csv"
    bench.write_text(text.replace("N*m,40 A,", "N*m,-40 A,"), encoding="utf-8")
    res = run_cli(["check", bench, "--no-model"])
    assert res.exit_code == 2, res.output  # was read as "at 40 A" and passed
    assert res.error_lines()[0].startswith(f"error: {bench}:5:16: condition: ")
    assert "the current must be positive" in res.stderr


def test_a_tolerance_outside_its_field_is_reported_at_its_entry(run_cli, tmp_path):
    text = (ROOT / "configs" / "tolerances.yaml").read_text(encoding="utf-8")
    old = "actuators.front.gear.eta_p: {distribution: normal, sd: 2 %}"
    spec = tmp_path / "tol.yaml"
    spec.write_text(text.replace(old, old.replace("2 %", "20 %")), encoding="utf-8")
    line = next(i for i, ln in enumerate(text.splitlines(), 1) if old in ln)
    res = run_cli(["tolerance", spec])
    assert res.exit_code == 2, res.output
    # was at line 15 (the vehicle: section, where the document's validator points)
    assert res.error_lines()[0].startswith(f"error: {spec}:{line}:3: tolerances.actuators.front.gear.eta_p: ")
    assert "nominal -/+ 3 sd reaches 1.168" in res.stderr


def test_numpy_floating_point_warnings_stay_off_stderr(run_cli, monkeypatch):
    import numpy as np

    from asc_sizing.schema import models

    original = models.Config.model_json_schema.__func__

    def noisy(cls, *args, **kwargs):
        np.float64(1.0) / np.float64(0.0)  # RuntimeWarning: divide by zero
        return original(cls, *args, **kwargs)

    monkeypatch.setattr(models.Config, "model_json_schema", classmethod(noisy))
    import warnings

    def printed(message, category, filename, lineno, file=None, line=None):
        sys.stderr.write(warnings.formatwarning(message, category, filename, lineno, line))

    with warnings.catch_warnings():  # as outside pytest: a warning is printed on (the run's) stderr
        warnings.simplefilter("always")
        warnings.showwarning = printed
        res = run_cli(["schema"])
    assert res.exit_code == 0 and res.stderr == "", res.stderr


@pytest.mark.slow  # runs a report until its figure workers are busy (a few seconds)
@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="the workers' parent-death signal is Linux's")
def test_a_killed_report_leaves_no_workers_and_no_tracebacks(tmp_path):
    pytest.importorskip("matplotlib")
    err = tmp_path / "stderr.txt"
    with open(err, "wb") as fh:
        proc = subprocess.Popen(
            [sys.executable, "-m", "asc_sizing", "report", "-o", str(tmp_path / "r.html")],
            stderr=fh,
            stdout=subprocess.DEVNULL,
            cwd=ROOT,
        )
    children: list[int] = []
    deadline = time.monotonic() + 60
    while time.monotonic() < deadline and not children:
        time.sleep(0.2)
        out = subprocess.run(["ps", "-o", "pid=", "--ppid", str(proc.pid)], capture_output=True, text=True)
        children = [int(p) for p in out.stdout.split()]
    assert children, "the report forked no figure workers"
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait()
    time.sleep(2.0)
    alive = [
        p for p in children if os.path.exists(f"/proc/{p}") and "Z" not in open(f"/proc/{p}/stat").read().split()[2]
    ]
    assert not alive, f"workers {alive} outlived the report"
    assert "Traceback" not in err.read_text(encoding="utf-8", errors="replace")
