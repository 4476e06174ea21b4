"""Bounded work: every run is estimated before it starts and refused above its cap; inputs are
regular files or standard input, so nothing blocks. A refusal that hung instead would be stopped
by the suite's per-test timeout."""

from __future__ import annotations

import os

import pytest
from conftest import assert_input_error

from asc_sizing.cli.simulate import MAX_STEPS


@pytest.mark.parametrize(
    "args, what, steps",
    [
        # reference: 1.3 x the estimated stall time of the 17 V step = 1.237 s; 1.237 s / 1e-7 s
        (["step", "--dt", "1e-7"], "the voltage step", None),
        (["step", "--duration", "1e6"], "the voltage step", 1e6 / 0.002),
        # 1e6 s x 0.5 Hz (lowest sweep frequency) = 5e5 periods x 400 steps
        (["sine", "--duration", "1e6"], "the sine sweep", 5e5 * 400),
        # move 0.8 + hold 1.0 + return 0.8 + rest 0.2 = 2.8 s in steps of 1e-7 s
        (["hold", "--dt", "1e-7"], "the hold", 2.8 / 1e-7),
    ],
)
def test_long_simulation_is_refused_with_the_estimate(run_cli, args, what, steps):
    res = run_cli(["simulate", *args])
    assert res.exit_code == 2, res.output
    assert f"error: {what} would take " in res.stderr
    assert f"more than the cap of {MAX_STEPS:,}" in res.stderr
    if steps is not None:
        assert f"{round(steps):,} integration steps" in res.stderr


def test_the_cap_can_be_raised(run_cli):
    # 0.001 s in steps of 1e-7 s = 10,000 steps: above a cap of 5,000, below one of 20,000
    base = ["simulate", "step", "--dt", "1e-7", "--duration", "0.001", "-f", "json"]
    res = run_cli([*base, "--max-steps", "5000"])
    assert res.exit_code == 2 and "10,000 integration steps" in res.stderr and "cap of 5,000" in res.stderr
    assert run_cli([*base, "--max-steps", "20000"]).exit_code == 0


def test_tiny_step_dt_in_the_spec_is_bounded_too(run_cli, write_config):
    cfg = write_config({"step_dt: 2 ms": "step_dt: 1 ns"})
    res = run_cli(["simulate", "step", cfg.path])
    assert res.exit_code == 2 and "integration steps" in res.stderr


def test_long_hold_time_is_refused_for_the_sheet(run_cli, write_config):
    # the sheet's batch: (0.8 s + 1e6 s) / (3 x 400) steps = 833 s a step
    cfg = write_config({"hold_time: 1.0 s": "hold_time: 1e6 s"})
    res = run_cli(["size", cfg.path])
    assert_input_error(
        res, cfg.path, line=cfg.line_of("hold_time: 1e6 s"), field="simulation.hold_time", message="in steps of 833 s"
    )
    res = run_cli(["simulate", "hold", cfg.path])
    assert res.exit_code == 2


def test_sheet_batch_size_is_bounded(run_cli, write_config):
    cfg = write_config({"sine_steps_per_period: 400": "sine_steps_per_period: 100000"})
    res = run_cli(["size", cfg.path])
    assert_input_error(res, cfg.path, field="simulation.sine_steps_per_period", message="300,000 steps")


def test_step_dt_is_documented_as_a_simulate_setting(run_cli):
    # asc size does not use step_dt: the schema says so (behaviour and description agree)
    res = run_cli(["schema", "--format", "markdown"])
    row = next(line for line in res.stdout.splitlines() if "`simulation.step_dt`" in line)
    assert "asc simulate step" in row and "sine_cycles x sine_steps_per_period" in row


@pytest.mark.skipif(not hasattr(os, "mkfifo"), reason="no FIFOs here")
def test_fifo_as_input_is_refused_without_blocking(run_cli, tmp_path):
    fifo = tmp_path / "spec.yaml"
    os.mkfifo(fifo)
    res = run_cli(["size", fifo])  # opening a FIFO for reading would block: refused before that
    assert_input_error(res, fifo, message="is not a regular file")
    res = run_cli(["check", fifo])
    assert res.exit_code == 2 and "is not a regular file" in res.stderr


def test_device_as_input_is_refused(run_cli):
    if not os.path.exists("/dev/zero"):
        pytest.skip("no /dev/zero")
    res = run_cli(["size", "/dev/zero"])
    assert res.exit_code == 2 and "is not a regular file" in res.stderr


def test_config_from_standard_input(run_cli, reference_text):
    from typer.testing import CliRunner

    from asc_sizing.cli import app

    res = CliRunner().invoke(app, ["size", "-", "-f", "json"], input=reference_text)
    assert res.exit_code == 0, res.output
    assert '"path": "<stdin>"' in res.stdout
    bad = reference_text.replace("sprung_mass: 1762 kg", "sprung_mass: 1762 m")
    res = CliRunner().invoke(app, ["size", "-"], input=bad)
    assert res.exit_code == 2
    assert res.stderr.startswith("error: <stdin>:")
