"""Every figure of a spec (and of its bench data), as ``asc figures`` writes and ``asc report``
embeds them: each group computes its results (the sizing curves, a motor study, the model runs)
and builds its figure items from them, so that independent groups can run in parallel
(:func:`asc_sizing.output.figures.encode_figures`)."""

from __future__ import annotations


def sizing_items(cfg, sheet, stamp, fig7_betas=None) -> list:
    """Figs. 4, 7, 8 and 10: the sizing curves of every actuator of the spec; Fig. 7 for
    ``fig7_betas`` (default: alpha, the roll-stiffness distribution, as the paper's beta = 0.52)."""
    from asc_sizing.engine.curves import jerk_curve, roll_curves, torque_curves
    from asc_sizing.output.figures import sizing_figures

    betas = tuple(fig7_betas) if fig7_betas else (cfg.vehicle.alpha,)
    torques = tuple(torque_curves(cfg, sheet, a) for a in cfg.axles)
    fig7 = tuple(torque_curves(cfg, sheet, a, betas=betas) for a in cfg.axles)
    return sizing_figures(roll_curves(cfg), torques, jerk_curve(cfg), stamp, fig7)


def motor_items(cfg, sheet, path: str, raw: bytes, axle: str, stamp) -> list:
    """Figs. 12 and 13 of one actuator's motor study."""
    import hashlib

    from asc_sizing.motor.study import motor_study
    from asc_sizing.output.figures import motor_figure

    T_a = sheet.actuator(axle).requirement("torque").value
    study = motor_study(cfg, axle, T_a, config_path=path, config_sha256=hashlib.sha256(raw).hexdigest())
    return [motor_figure(study, stamp)]


def model_items(cfg, sheet, axle: str, stamp, points=()) -> list:
    """Figs. 15, 16 and 21 of one actuator's model runs, with the measured sine ``points``."""
    from asc_sizing.output.figures import RateRequirement, model_figures
    from asc_sizing.report.runs import model_runs

    req = sheet.actuator(axle).requirement("torque_rate")
    line = RateRequirement(req.value, cfg.actuator(axle).circuit.test_voltage)
    return model_figures(model_runs(cfg, axle), line, stamp, points)


def drive_items(cfg, stamp) -> list:
    """Figs. 22, 23 and 24: the vehicle-in-the-loop runs of the spec (both actuators)."""
    from asc_sizing.engine.curves import roll_curves
    from asc_sizing.output.figures import drive_figures
    from asc_sizing.report.runs import drive_runs

    runs = drive_runs(cfg)
    return drive_figures(runs.lane_change, runs.step_steer, runs.road_mix, roll_curves(cfg), stamp)


def fleet_items(result) -> list:
    """Figs. 5, 9 and 10 of fleet drive logs, stamped with the sha256 of their statistics (the
    JSON of ``asc usage``)."""
    from asc_sizing.output import render
    from asc_sizing.output.figures import fleet_figures, fleet_stamp

    return fleet_figures(result, fleet_stamp(result, render("usage", "json", result).encode()))


def figure_groups(r, axles=None, fig7_betas=None) -> list[tuple]:
    """The figures of the report inputs ``r`` (:class:`~asc_sizing.report.inputs.ReportInputs`) as
    independent ``(function, args)`` groups, each function returning a list of figure items: the
    sizing figures (Fig. 7 for ``fig7_betas``), each actuator's motor study and model runs, the
    vehicle in the loop (a spec with both actuators), the fleet figures (fleet logs given) and the
    bench overlays."""
    from asc_sizing.output.figures import Stamp, bench_figures, response_points

    cfg, sheet = r.cfg, r.sheet
    stamp = Stamp.of(r.path, r.raw, " + ".join(cfg.axles))
    axles = cfg.axles if axles is None else axles
    # the longest first (the drive, the magnet-arc studies, then the model runs), so that two
    # workers finish together; the output is sorted into paper order afterwards
    groups: list[tuple] = []
    if len(cfg.axles) == 2:
        groups.append((drive_items, (cfg, stamp)))
    groups += [(motor_items, (cfg, sheet, r.path, r.raw, a, stamp)) for a in axles]
    groups += [(model_items, (cfg, sheet, a, stamp, response_points(r.check, a))) for a in axles]
    groups.append((sizing_items, (cfg, sheet, stamp, fig7_betas)))
    if r.fleet is not None and r.fleet.result is not None:
        groups.append((fleet_items, (r.fleet.result,)))
    if r.check is not None and r.bench is not None:
        groups.append((bench_figures, (r.check, r.bench, cfg, stamp)))
    return groups


def figure_items(r, axles=None, fig7_betas=None) -> list:
    """Every figure of the report inputs ``r``, in paper order; bench overlays when bench data is given."""
    from asc_sizing.output.figures import paper_order

    items = []
    for fn, args in figure_groups(r, axles, fig7_betas):
        items += fn(*args)
    return paper_order(items)
