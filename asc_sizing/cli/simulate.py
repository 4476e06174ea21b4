"""``asc simulate step|sine|hold``: the transient model on the bench (both bar ends fixed)."""

from __future__ import annotations

import math
import sys
from enum import Enum
from pathlib import Path

import typer

from asc_sizing import progress
from asc_sizing.cli.app import app
from asc_sizing.cli.common import (
    EXIT_PASS,
    OUTPUT,
    Axle,
    load_spec,
    output_format,
    print_rich,
    quantity_option,
    render_rich,
    spec_axle,
    usage_error,
    write_output,
)
from asc_sizing.cli.params import input_argument, max_steps_option, output_option, quantity
from asc_sizing.cli.plot import DPI_OPTION, PLOT_SUFFIXES, check_plot_path, save_items
from asc_sizing.output import format_enum, render


class Scenario(str, Enum):
    step = "step"
    sine = "sine"
    hold = "hold"


SummaryFormat = format_enum("simulate", "SummaryFormat")


MAX_STEPS = 2_000_000  # integration steps of one run unless --max-steps says otherwise
SECONDS_PER_STEP = 10e-6  # rough cost of one step of a small batch, for the refusal's estimate


STEP_BYTES = 100.0  # memory of one recorded step of a run (the time series of every channel) [bytes]


def _bounded(what: str, steps: int, cap: int) -> None:
    """Refuse (exit 2) a run of more than ``cap`` integration steps, with the estimate
    (:func:`asc_sizing.io.work.bound`)."""
    from asc_sizing.io.work import Estimate, bound

    est = Estimate(what, steps, "integration steps", steps * STEP_BYTES, steps * SECONDS_PER_STEP)
    bound(est, cap, fix="use a larger --dt or a shorter --duration")


def _figure_item(cfg, path: str, raw: bytes, axle: str, kind: str, res):
    """The figure of a simulated scenario (Fig. 15, 16 or 21) as a figure item."""
    from functools import partial

    from asc_sizing.output.figures import FigureItem, Stamp, model

    stamp = Stamp.of(path, raw, axle)
    if kind == "step":
        from asc_sizing.sheet.build import build_sheet

        req = build_sheet(cfg, path, raw).actuator(axle).requirement("torque_rate")
        line = model.RateRequirement(req.value, cfg.actuator(axle).circuit.test_voltage)
        return FigureItem("fig15", "Fig. 15", "", model.FIG15_SIZE, partial(model.fig15_step, res, line, stamp))
    if kind == "sine":
        return FigureItem("fig16", "Fig. 16", "", model.FIG16_SIZE, partial(model.fig16_response, res, (), stamp))
    k_out = cfg.actuator(axle).stiffness.total
    target = float(res.torque) / k_out
    draw = partial(model.fig21_hold, res, target, cfg.simulation.hold_dead_band, stamp)
    return FigureItem("fig21", "Fig. 21", "", model.FIG21_SIZE, draw)


@app.command("simulate")
def simulate(
    scenario: Scenario = typer.Argument(..., help="step: voltage step; sine: torque sine sweep; hold: hold a target."),
    config: Path = input_argument(
        "spec", "Spec YAML ('-': standard input). Omitted: the embedded reference vehicle.", stdin=True
    ),
    axle: Axle = typer.Option(
        None, "--axle", help="Actuator to simulate. Default: front, or the spec's only actuator.", show_default=False
    ),
    voltage_text: list[float] = quantity(
        None,
        "--voltage",
        "-V",
        unit="V",
        metavar="VOLTAGE",
        help="step: step voltage(s), repeat for a sweep (default: test voltage); sine, hold: supply voltage; "
        "17, 17V or '17 V'",
    ),
    frequency_text: list[float] = quantity(
        None, "--frequency", unit="Hz", metavar="FREQUENCY", help="sine: frequency(ies) to record, e.g. 2 or '2 Hz'"
    ),
    torque_text: float = quantity(
        None, "--torque", unit="N*m", metavar="TORQUE", help="hold: output torque at the target, e.g. 500 or '500 N*m'"
    ),
    amplitude_text: float = quantity(
        None, "--amplitude", unit="N*m", metavar="TORQUE", help="sine: command amplitude, e.g. 130 or '130 N*m'"
    ),
    bandwidth_text: float = quantity(
        None, "--bandwidth", unit="Hz", metavar="FREQUENCY", help="sine, hold: controller pole frequency, e.g. '5 Hz'"
    ),
    dt_text: float = quantity(
        None, "--dt", unit="s", metavar="TIME", help="Integration step, e.g. 0.001 or '1 ms' (sine: the largest step)"
    ),
    duration_text: float = quantity(
        None,
        "--duration",
        unit="s",
        metavar="TIME",
        help="Simulated time, e.g. 2 or '2 s' (sine: periods = duration x lowest frequency, at least 2)",
    ),
    output: Path = output_option(
        "-o", "--output", help="Write the time series as CSV to FILE ('-': stdout).", kind="csv", suffixes=(".csv",)
    ),
    fmt: SummaryFormat = typer.Option(SummaryFormat.table, "--format", "-f", help="Summary format."),
    plot: Path = output_option(
        "--plot",
        help="Also draw the run (step: Fig. 15, sine: Fig. 16, hold: Fig. 21) into FILE (.png/.svg/.pdf).",
        kind="plot",
        suffixes=PLOT_SUFFIXES,
    ),
    max_steps: int = max_steps_option(MAX_STEPS, "integration steps"),
    dpi: float = DPI_OPTION,
) -> None:
    """Simulate a bench scenario, print a summary and optionally write the time series (CSV).

    Exit 0 when the run completes, 2 on bad input or usage (a run longer than --max-steps steps
    is refused before it starts).
    """
    torque = quantity_option("--torque", torque_text, "N*m")
    amplitude = quantity_option("--amplitude", amplitude_text, "N*m")
    bandwidth = quantity_option("--bandwidth", bandwidth_text, "Hz")
    dt = quantity_option("--dt", dt_text, "s")
    duration = quantity_option("--duration", duration_text, "s")
    voltage = [quantity_option("--voltage", v, "V") for v in voltage_text or []]
    frequency = [quantity_option("--frequency", f, "Hz") for f in frequency_text or []]
    if scenario is not Scenario.step and voltage and len(voltage) > 1:
        usage_error(f"{scenario.value}: give at most one --voltage (the supply voltage)")
    if scenario is not Scenario.sine and (frequency or amplitude is not None):
        usage_error("--frequency and --amplitude apply to the sine scenario only")
    if scenario is not Scenario.hold and torque is not None:
        usage_error("--torque applies to the hold scenario only")
    if scenario is Scenario.step and bandwidth is not None:
        usage_error("--bandwidth applies to the sine and hold scenarios only")

    check_plot_path(plot)
    output_format(("csv",), None, output, [config])  # -o takes the time series as CSV

    cfg, path, raw = load_spec(config)
    axle = Axle(spec_axle(cfg, axle, path, raw))

    import numpy as np

    from asc_sizing.model.params import ActuatorParams
    from asc_sizing.output.csv.simulate import series_csv
    from asc_sizing.output.json import simulate as report

    params = ActuatorParams.from_config(cfg, axle.value)
    if scenario is not Scenario.step and (torque is None or amplitude is None):
        from asc_sizing.checks.chain import scenario_torques

        # the spec's values, or the defaults scaled to this actuator's torque requirement
        hold_default, amplitude_default = scenario_torques(cfg, axle.value)
        torque = hold_default if torque is None else torque
        amplitude = amplitude_default if amplitude is None else amplitude
    s = cfg.simulation
    to_stdout = output is not None and str(output) == "-"
    try:
        if scenario is Scenario.step:
            from asc_sizing.model.scenarios import simulate_step, step_run_length

            V = np.array(voltage, dtype=float) if voltage else np.array([params.V_test])
            dur, step = step_run_length(params, V, duration, dt, s)
            _bounded("the voltage step", round(dur / step), max_steps)
            with progress.task("voltage step", int(round(dur / step))) as bar:
                res = simulate_step(params, V, duration=dur, dt=step, settings=s, progress=bar.to)
            summary = report.step_summary(res, path, axle.value)
            figure = ("step", res)
            csv = series_csv(res.series, "voltage", "V", V) if output is not None else None
        elif scenario is Scenario.sine:
            from asc_sizing.model.scenarios import (
                recorded_frequencies,
                simulate_sine,
                sine_cycles_for_duration,
                sine_sweep,
                sweep_grid,
            )

            if voltage:
                params = params.replace(V=voltage[0])
            grid = np.asarray(sweep_grid(params, s))
            cycles = sine_cycles_for_duration(duration, grid, frequency or [])
            opts = {"cycles": cycles, "dt": dt, "bandwidth": bandwidth}
            M = s.sine_steps_per_period
            if dt is not None:  # the least steps per period that keep the step at most dt
                lowest = min(float(grid.min()), min(frequency) if frequency else math.inf)
                M = max(16, math.ceil(1.0 / (lowest * dt) - 1e-9))
            _bounded("the sine sweep", (cycles or s.sine_cycles) * M, max_steps)
            with progress.task("sine sweep", (cycles or s.sine_cycles) * M) as bar:
                sweep = sine_sweep(params, grid, amplitude, settings=s, progress=bar.to, **opts)
            record_f = recorded_frequencies(frequency, sweep)
            cases = None
            if record_f:
                with progress.task("recorded runs", (cycles or s.sine_cycles) * M) as bar:
                    cases = simulate_sine(params, np.array(record_f), amplitude, settings=s, progress=bar.to, **opts)
            summary = report.sine_summary(sweep, cases, path, axle.value)
            figure = ("sine", sweep)
            csv = None
            if output is not None:
                if cases is None:
                    usage_error("no frequency to record: the lag does not cross 45 deg; give --frequency")
                csv = series_csv(cases.series, "frequency", "Hz", record_f)
        else:
            from asc_sizing.model.scenarios import hold_run_length, simulate_hold

            if voltage:
                params = params.replace(V=voltage[0])
            step = dt if dt is not None else s.hold_dt
            total = hold_run_length(s, duration)
            _bounded("the hold", round(total / step), max_steps)
            with progress.task("hold", int(round(total / step))) as bar:
                res = simulate_hold(
                    params, torque, dt=step, duration=duration, bandwidth=bandwidth, settings=s, progress=bar.to
                )
            summary = report.hold_summary(res, path, axle.value)
            figure = ("hold", res)
            csv = series_csv(res.series, "reduction", "-", [0, 1]) if output is not None else None
    except ValueError as exc:
        usage_error(str(exc))

    if plot is not None:
        save_items([_figure_item(cfg, path, raw, axle.value, *figure)], plot, dpi=dpi)
    if csv is not None:
        write_output(csv, output)
    if OUTPUT["quiet"]:
        pass
    else:
        produced = render("simulate", fmt.value, report.document(summary, raw))
        if isinstance(produced, str):
            (sys.stderr if to_stdout else sys.stdout).write(produced)
        elif to_stdout:
            sys.stderr.write(render_rich(produced))
        else:
            print_rich(produced)
    raise typer.Exit(EXIT_PASS)
