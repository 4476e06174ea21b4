"""Progress of long work: computing code reports into :mod:`asc_sizing.progress` without knowing
who shows it; the command line draws a rich bar on a terminal when a run lasts, nothing off a
terminal or under ``-q``."""

from __future__ import annotations

import io
import os
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest

from asc_sizing import progress

ROOT = Path(__file__).resolve().parents[1]


class Recorder:
    """A reporter that keeps every call."""

    def __init__(self):
        self.calls = []
        self.n = 0

    def start(self, label, total):
        self.n += 1
        self.calls.append(("start", label, total))
        return self.n

    def update(self, handle, completed):
        self.calls.append(("update", handle, completed))

    def finish(self, handle):
        self.calls.append(("finish", handle))

    def tasks(self) -> dict:
        """label -> (total, last completed, finished)."""
        out, label_of = {}, {}
        for call in self.calls:
            if call[0] == "start":
                label_of[len(label_of) + 1] = call[1]
                out[call[1]] = [call[2], 0.0, False]
            elif call[0] == "update":
                out[label_of[call[1]]][1] = call[2]
            else:
                out[label_of[call[1]]][2] = True
        return {k: tuple(v) for k, v in out.items()}


def test_tasks_are_no_ops_without_a_reporter():
    assert not progress.active()
    with progress.task("nothing", 3) as t:
        t.advance()
        t.to(3)
    assert t.completed == 3.0


def test_a_reporter_gets_every_task_and_a_nested_block_can_silence_it():
    rec = Recorder()
    with progress.reporting(rec):
        assert progress.active()
        with progress.task("outer", 2) as outer:
            with progress.task("inner", 10) as inner:
                for _ in range(10):
                    inner.advance()
            outer.advance()
            with progress.reporting(None), progress.task("hidden", 1) as hidden:
                hidden.advance()
            outer.advance()
    assert not progress.active()
    assert rec.tasks() == {"outer": (2, 2.0, True), "inner": (10, 10.0, True)}


def test_the_terminal_bar_shows_only_once_a_run_lasts():
    from rich.console import Console

    from asc_sizing.cli._progress import TerminalProgress

    quick_out = io.StringIO()
    quick = TerminalProgress(Console(file=quick_out, force_terminal=True, width=80), delay=0.5)
    with progress.reporting(quick), progress.task("quick run", 2) as t:
        t.advance(2)
    quick.close()
    assert not quick.shown and quick_out.getvalue() == ""

    slow_out = io.StringIO()
    slow = TerminalProgress(Console(file=slow_out, force_terminal=True, width=80), delay=0.05)
    with progress.reporting(slow), progress.task("long run", 4) as t:
        for _ in range(4):
            time.sleep(0.06)
            t.advance()
    slow.close()
    assert slow.shown and "long run" in slow_out.getvalue()


def test_the_bar_is_wanted_on_a_terminal_only(monkeypatch):
    from asc_sizing.cli._progress import wanted

    class Tty(io.StringIO):
        def isatty(self):
            return True

    monkeypatch.setenv("TERM", "xterm")
    assert wanted(quiet=False, stream=Tty())
    assert not wanted(quiet=True, stream=Tty())  # asc -q
    assert not wanted(quiet=False, stream=io.StringIO())  # a pipe or a file
    monkeypatch.setenv("TERM", "dumb")
    assert not wanted(quiet=False, stream=Tty())


def test_the_model_and_the_drive_report_their_steps():
    from asc_sizing.drive import manoeuvres, simulate
    from asc_sizing.model.batch import step_figures
    from asc_sizing.model.params import ActuatorParams
    from asc_sizing.schema.loader import load_config

    cfg, _, _ = load_config(None)
    s = cfg.simulation
    rec = Recorder()
    with progress.reporting(rec):
        step_figures(ActuatorParams.from_config(cfg, "front"), s)
        simulate.run_drive(cfg, manoeuvres.iso7401(cfg, simulate.drive_spec(cfg)))
    tasks = rec.tasks()
    n = s.sine_cycles * s.sine_steps_per_period  # the steps of the sheet's batch run
    model = [v for k, v in tasks.items() if k.startswith("transient model")]
    assert model == [(n, float(n), True)]  # every step counted
    assert any(k.startswith("vehicle in the loop: iso7401") and v[2] for k, v in tasks.items())


def test_no_computing_module_imports_rich():
    """The computing layers report progress through asc_sizing.progress; only the command line
    and the output formats import rich."""
    offenders = []
    for path in (ROOT / "asc_sizing").rglob("*.py"):
        rel = path.relative_to(ROOT / "asc_sizing").as_posix()
        if rel.startswith(("cli/", "output/")):
            continue
        if re.search(r"^\s*(from rich|import rich)\b", path.read_text(encoding="utf-8"), flags=re.M):
            offenders.append(rel)
    assert offenders == []


def _on_a_terminal(args: list[str], timeout: float = 120.0) -> str:
    """Run ``asc ARGS`` with its standard error on a pseudo-terminal: what it wrote there."""
    import pty
    import select

    leader, follower = pty.openpty()
    env = {**os.environ, "TERM": "xterm", "COLUMNS": "100", "ASC_PROGRESS_DELAY": "0"}
    proc = subprocess.Popen(
        [sys.executable, "-m", "asc_sizing", *args],
        stdout=subprocess.DEVNULL,
        stderr=follower,
        stdin=subprocess.DEVNULL,
        env=env,
        cwd=ROOT,
    )
    os.close(follower)
    out = b""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        ready, _, _ = select.select([leader], [], [], 0.2)
        if ready:
            try:
                chunk = os.read(leader, 65536)
            except OSError:
                break
            if not chunk:
                break
            out += chunk
        elif proc.poll() is not None:
            break
    proc.wait(timeout=30)
    os.close(leader)
    return out.decode("utf-8", "replace")


@pytest.mark.slow
def test_a_long_run_on_a_terminal_shows_a_bar_and_quiet_silences_it():
    # the bar's delay set to 0 (ASC_PROGRESS_DELAY), so that the test does not hang on timing
    shown = _on_a_terminal(["drive", "-m", "iso7401", "--python"])
    assert "vehicle in the loop: iso7401, active" in shown and "━" in shown  # the task and its bar
    assert shown.rstrip().endswith("\x1b[?25h")  # erased at the end, the cursor shown again
    quiet = _on_a_terminal(["-q", "drive", "-m", "iso7401", "--python"])
    assert quiet == ""


def test_a_drive_and_a_sweep_advance_their_bars_block_by_block(monkeypatch):
    # a long drive reports every block of steps (an hour's log on the Python path is minutes of
    # work: its bar must move), and a --vary sweep its scenario-steps across its batches
    from asc_sizing.drive import batch, manoeuvres, simulate, sweep
    from asc_sizing.schema.loader import load_config

    cfg, _, _ = load_config(None)
    d = simulate.drive_spec(cfg)
    inp = manoeuvres.iso7401(cfg, d)
    monkeypatch.setattr(batch, "BLOCK_STEPS", 1000)
    rec = Recorder()
    with progress.reporting(rec):
        simulate.run_drive(cfg, inp, compiled=False)
    (label,) = [k for k in rec.tasks() if k.startswith("vehicle in the loop")]
    assert "Python reference kernel" in label
    n = inp.n_steps
    handle = [c for c in rec.calls if c[0] == "start" and c[1] == label][0]
    updates = [c[2] for c in rec.calls if c[0] == "update"]
    assert handle[2] == n and updates == [float(min(k + 1000, n)) for k in range(0, n, 1000)]

    rec = Recorder()
    monkeypatch.setattr(sweep, "SWEEP_BATCH_STEPS", 2 * n)  # three points and the passive run: two batches
    with progress.reporting(rec):
        sweep.run_sweep(
            cfg, "drive.feedforward_gain", "-", 0.0, 1.0, 3, lambda c, s: manoeuvres.iso7401(c, s), compiled=False
        )
    ((label, (total, done, finished)),) = [(k, v) for k, v in rec.tasks().items() if k.startswith("sweep of")]
    assert total == 4 * n and done == 4 * n and finished
    # two batches of two scenarios, each reported after each of its blocks of 1000 steps
    blocks = -(-n // 1000)
    steps = [c[2] for c in rec.calls if c[0] == "update"]
    assert steps == [float(2 * min(k + 1000, n) + b * 2 * n) for b in range(2) for k in range(0, n, 1000)]
    assert len(steps) == 2 * blocks
