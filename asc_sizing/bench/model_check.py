"""Model against bench: identify the gear loss constant, the forward efficiency and (where a
trace records voltage, current and angle) the motor constants, then run the transient model
through each recorded test with the spec's and with the identified parameters and report the
model-vs-measurement error (paper Sec. 2.2.4 and Sec. 3).

The verdict of ``asc check`` does not depend on anything here; it is information for the
engineer who tunes the model to the bench.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from asc_sizing.bench import extract, identify
from asc_sizing.bench.identify import StepRecord

SINE_DT = 1e-3  # largest step of the model's sine runs [s] (200 steps per period is too coarse at 0.5 Hz)
CURRENT_LIMIT_MARGIN = 0.95  # electrical fit: samples below 95 % of the current limit (full voltage)


@dataclass(frozen=True)
class Identified:
    """One identified parameter: value and standard uncertainty [unit], the spec's value."""

    name: str  # the paper's symbol: tau_b, eta_p, R, K_e
    value: float
    se: float | None
    unit: str
    spec: float | None
    method: str
    source: str


@dataclass(frozen=True)
class Comparison:
    """A recorded figure beside the model's, run with the spec's and the identified parameters.

    ``rms_spec`` / ``rms_fit``: RMS torque difference over the record [N*m] (None for figures
    without a time history). ``overlay`` (recorded steps only): the record's time [s] and
    torque [N*m] with the model's torque at those samples, spec and identified parameters
    (``None`` when nothing was identified), for the bench overlay figure.
    """

    source: str
    figure: str
    unit: str
    measured: float | None
    model_spec: float | None
    model_fit: float | None
    rms_spec: float | None = None
    rms_fit: float | None = None
    detail: str = ""
    overlay: StepOverlay | None = None


@dataclass(frozen=True)
class StepOverlay:
    """A recorded step beside the model: arrays at the record's samples (time [s], torque [N*m])."""

    t: np.ndarray
    measured: np.ndarray
    model_spec: np.ndarray
    model_fit: np.ndarray | None


@dataclass(frozen=True)
class IdentificationReport:
    actuator: str
    values: tuple[Identified, ...]
    comparisons: tuple[Comparison, ...]
    notes: tuple[str, ...] = ()


def _step_voltage(trace, cfg_act) -> tuple[float, str]:
    if "step_voltage" in trace.conditions:
        return float(trace.conditions["step_voltage"]), ""
    if trace.has("voltage"):
        level = extract.step_level(trace.channels["voltage"])
        return level, f"step voltage {level:.4g} V read from the voltage column"
    return float(
        cfg_act.circuit.test_voltage
    ), f"step voltage not stated: the spec's test voltage {cfg_act.circuit.test_voltage:g} V"


NO_LIMIT = 1e6  # current limit of a model run whose record shows no active limit [A]


def record_current_limit(trace, spec_limit: float) -> tuple[float, str]:
    """The drive's current limit as the record shows it.

    With a current channel, its peak (a moving mean over 1 % of the record, at least 5 samples,
    so that noise does not raise it) is compared with the stated limit (or the spec's): within
    :data:`~asc_sizing.bench.extract.CURRENT_RTOL` the limit was active and the plateau's level
    (:func:`plateau_level`) is used; above it the limit was not active and the model runs without
    one; below it the limit was not reached and the stated one is kept. Without a current channel
    the stated limit is used.

    Returns
    -------
    (I_max [A], note)
    """
    stated = float(trace.conditions.get("current_limit", spec_limit))
    if not trace.has("current"):
        return stated, ""
    i = np.abs(np.asarray(trace.channels["current"], dtype=float))
    k = max(5, i.size // 100)
    if i.size < 2 * k:
        return stated, ""
    c = np.concatenate([[0.0], np.cumsum(i)])
    means = (c[k:] - c[:-k]) / k
    peak = float(np.max(means))
    if peak > (1.0 + extract.CURRENT_RTOL) * stated:
        return NO_LIMIT, (
            f"the recorded current reaches {peak:.4g} A, above the limit {stated:.4g} A: the model runs without "
            "a current limit, as recorded"
        )
    if peak >= (1.0 - extract.CURRENT_RTOL) * stated:
        return plateau_level(i, means, k), ""
    return stated, ""


PLATEAU_BAND = 0.01  # windows whose mean is within 1 % of the highest belong to the plateau


def plateau_level(i, means, k: int) -> float:
    """The level of a current plateau [A]: the median of the samples under the windows whose
    mean lies within :data:`PLATEAU_BAND` of the highest window mean.

    The highest moving mean itself is the largest of many noisy averages and reads high by a few
    standard errors (about 0.1 A on 40 A with 0.1 A of noise, enough to move an identified tau_b
    by 2 %); the median of the plateau's samples is not biased by symmetric noise.

    Parameters
    ----------
    i : ndarray
        Current magnitude of each sample [A].
    means : ndarray
        Mean of each window of ``k`` samples, ``means[j] = mean(i[j:j + k])`` [A].
    k : int
        Samples per window.
    """
    top = np.flatnonzero(means >= (1.0 - PLATEAU_BAND) * float(np.max(means)))
    covered = np.zeros(i.size + 1, dtype=np.int64)
    np.add.at(covered, top, 1)
    np.add.at(covered, top + k, -1)
    return float(np.median(i[np.cumsum(covered[:-1]) > 0]))


def step_records(traces, cfg, actuator: str):
    """Voltage-step and current-limit traces of one actuator as :class:`StepRecord` (with the
    notes of any assumption made)."""
    act = cfg.actuator(actuator)
    out, notes = [], []
    for tr in traces:
        if tr.actuator != actuator or tr.test not in ("voltage_step", "current_limit"):
            continue
        t, T = tr.t, tr.channels["torque"]
        i0 = extract.step_index(t, T, tr.channels.get("voltage"))
        off, _, _ = extract.baseline(t, T, i0)
        V, note = _step_voltage(tr, act)
        if note:
            notes.append(f"{tr.file}: {note}")
        I_max, note = record_current_limit(tr, float(act.circuit.current_limit))
        if note:
            notes.append(f"{tr.file}: {note}")
        sign = 1.0 if np.median(T[len(T) // 2 :] - off) >= 0 else -1.0
        i_rec = sign * np.asarray(tr.channels["current"], dtype=float) if tr.has("current") else None
        out.append(StepRecord(t, sign * T, V, I_max, float(t[i0]), sign * off, tr.file, i_rec))
    return out, notes


def electrical_fit(trace, params, w: float = 0.01):
    """:func:`~asc_sizing.bench.identify.fit_motor_electrical` on a voltage-step trace that
    records voltage, current and angle: motor speed ``n*d(angle)/dt`` and ``di/dt`` from local
    least-squares slopes over ``w`` seconds; samples after the first window, turning, and below
    the current limit (where the drive applies the full step voltage)."""
    t = trace.t
    i = trace.channels["current"]
    u = trace.channels["voltage"]
    d_angle, di = extract.local_slope(t, np.stack([trace.channels["angle"], i]), w)  # the same windows
    omega = float(params.n) * d_angle
    i0 = extract.step_index(t, trace.channels["torque"], u)
    I_max = float(trace.conditions.get("current_limit", params.I_max))
    sel = (
        (np.arange(t.size) > i0)
        & (t > t[i0] + w)
        & np.isfinite(omega)
        & np.isfinite(di)
        & (np.abs(i) < CURRENT_LIMIT_MARGIN * I_max)
        & (t < t[-1] - w)
    )
    sel &= np.abs(omega) > 0.2 * np.nanmax(np.abs(omega[sel])) if sel.any() else sel
    if sel.sum() < 20:
        return None
    sign = 1.0 if np.median(u[sel]) >= 0 else -1.0
    return identify.fit_motor_electrical(
        sign * u[sel], sign * i[sel], sign * omega[sel], sign * di[sel], float(params.L)
    )


def _rms(a) -> float:
    return float(np.sqrt(np.mean(np.square(a))))


def _step_comparisons(records, traces_by_file, reports_by_file, p_spec, p_fit, fit):
    """Every record run through the model with the spec's and the identified gear constants, in
    one batch (parameter set x record)."""
    out = []
    duration = max(float(r.t[-1] - r.t_step) for r in records) + 0.01
    sets = [p_spec] + ([p_fit] if p_fit is not None else [])
    tb = [float(p.tau_b) for p in sets]
    ep = [float(p.eta_p) for p in sets]
    batch = identify.step_runs(p_spec, tb, ep, records, duration, identify.MODEL_DT)
    t_sim = batch.t
    T_sim = batch.torque
    rate = batch.torque_rate_max
    final = batch.torque_final
    for k, rec in enumerate(records):
        tr = traces_by_file[rec.label]
        t0s = [rec.t_step, fit.values["t_step"][k] if fit else None]
        offs = [rec.offset, fit.values["offset"][k] if fit else None]
        rms, curves = [None, None], [None, None]
        for j in range(len(sets)):
            m, _ = identify.predict_torque(t_sim, T_sim[j, k], rec, t0s[j], offs[j], derivative=False)
            rms[j] = _rms(rec.torque - m)
            curves[j] = m
        meas = reports_by_file[rec.label].measurements[0]
        if tr.test == "voltage_step":
            fig, unit, figure = "torque_rate", "N*m/s", rate
        else:
            fig, unit, figure = "torque", "N*m", final
        model = [float(figure[j, k]) for j in range(len(sets))] + [None] * (2 - len(sets))
        out.append(
            Comparison(
                source=rec.label,
                figure=fig,
                unit=unit,
                measured=meas.value if meas.usable else None,
                model_spec=model[0],
                model_fit=model[1],
                rms_spec=rms[0],
                rms_fit=rms[1],
                overlay=StepOverlay(rec.t, rec.torque, curves[0], curves[1]),
                detail=f"{rec.voltage:.4g} V step, "
                + ("no current limit" if rec.current_limit >= NO_LIMIT else f"current limit {rec.current_limit:.4g} A")
                + ("" if meas.usable else f"; measured: {meas.detail}"),
            )
        )
    return out


def _sine_comparisons(reports, p_spec, p_fit):
    from asc_sizing.model import simulate_sine

    out = []
    for rep in reports:
        pts = [pt for pt in rep.sine if pt.usable and pt.input_unit == "N*m"]
        if not pts:
            continue
        f = np.array([pt.frequency for pt in pts])
        amp = float(np.median([pt.input_amplitude for pt in pts]))
        # the spec's and the identified gear in one batch (parameter set x frequency)
        sets = [p_spec] + ([p_fit] if p_fit is not None else [])
        tb = np.array([[float(p.tau_b)] for p in sets])
        ep = np.array([[float(p.eta_p)] for p in sets])
        run = simulate_sine(p_spec.replace(tau_b=tb, eta_p=ep), f[None, :], amplitude=amp, dt=SINE_DT, record=False)
        lag = np.asarray(run.phase_lag).reshape(len(sets), f.size)
        lags = [lag[0], lag[1] if p_fit is not None else None]
        for j, pt in enumerate(pts):
            out.append(
                Comparison(
                    source=pt.source,
                    figure="phase_lag",
                    unit="deg",
                    measured=pt.lag,
                    model_spec=float(lags[0][j]),
                    model_fit=float(lags[1][j]) if lags[1] is not None else None,
                    detail=f"+/-{amp:.4g} N*m command through the model's angle controller",
                )
            )
    return out


def identify_actuator(cfg, actuator: str, bench) -> IdentificationReport | None:
    """Everything the bench data of one actuator allows (see the module docstring)."""
    from asc_sizing.model import ActuatorParams

    act = cfg.actuator(actuator)
    g, m = act.gear, act.motor
    p_spec = ActuatorParams.from_config(cfg, actuator)
    values: list[Identified] = []
    notes: list[str] = []

    # the figures of a Table 4 summary: which tau_b explains the torque at the current limit
    trace_files = {tr.file for tr in bench.traces}
    for item in bench.measurements:
        if item.actuator != actuator or item.id != "torque" or not item.usable or item.condition is None:
            continue
        if item.source in trace_files:
            continue  # a figure taken from a trace: the trace fit below uses the whole record
        I, T = item.condition, item.value
        static = identify.fit_gear_loss(I, T, g.ratio, m.torque_constant, eta_p=g.eta_p, torque_se=item.uncertainty)
        values.append(
            Identified(
                "tau_b",
                static.values["tau_b"],
                static.se["tau_b"] if item.uncertainty is not None else None,
                "N*m",
                g.loss_constant,
                f"Eq. (28), quasi-static: eta_p*K_t*i - T/n with eta_p = {g.eta_p:g} (spec)",
                f"{item.source} ({T:.4g} N*m at {I:.4g} A)",
            )
        )
        V = act.circuit.test_voltage
        tb, T0 = identify.gear_loss_for_torque(p_spec, T, I, V)
        if tb is None:
            notes.append(
                f"{item.source}: the model reaches only {T0:.4g} N*m at {I:.4g} A with tau_b = 0, "
                f"below the measured {T:.4g} N*m"
            )
        else:
            values.append(
                Identified(
                    "tau_b",
                    tb,
                    None,
                    "N*m",
                    g.loss_constant,
                    f"transient model: {V:g} V step limited to {I:.4g} A comes to rest at the measured torque",
                    f"{item.source} ({T:.4g} N*m at {I:.4g} A)",
                )
            )

    # the recorded steps: tau_b and eta_p from the whole torque history
    records, rec_notes = step_records(bench.traces, cfg, actuator)
    notes += rec_notes
    fit = None
    p_fit = None
    if records:
        fit = identify.fit_gear_loss_model(p_spec, records)
        src = ", ".join(r.label for r in records)
        if fit.ok:
            p_fit = p_spec.replace(tau_b=fit.values["tau_b"], eta_p=fit.values["eta_p"])
            grid = fit.method.partition(" on every ")[2]
            grid = f" (on every {grid})" if grid else ""
            method = f"transient model fitted to {len(records)} recorded step(s){grid}, RMS {fit.rms:.3g} N*m"
            values.append(
                Identified("tau_b", fit.values["tau_b"], fit.se["tau_b"], "N*m", g.loss_constant, method, src)
            )
            values.append(Identified("eta_p", fit.values["eta_p"], fit.se["eta_p"], "-", g.eta_p, method, src))
        else:
            notes.append(f"tau_b and eta_p not identified from {src}: {fit.reason}")
            fit = None

    # motor constants where a step records voltage, current and angle
    for tr in bench.traces:
        if tr.actuator != actuator or tr.test != "voltage_step":
            continue
        if not all(tr.has(c) for c in ("voltage", "current", "angle")):
            continue
        ef = electrical_fit(tr, p_spec)
        if ef is None:
            notes.append(f"{tr.file}: too few turning samples below the current limit for the motor constants")
            continue
        R_ext = act.circuit.external_resistance
        how = "Eqs. (20)-(25) DC-equivalent: u = R_total*i + L*di/dt + K_e*omega"
        values.append(
            Identified(
                "R",
                ef.values["R_total"] - R_ext,
                ef.se["R_total"],
                "ohm",
                m.resistance,
                f"{how}, less the spec's external {R_ext:g} ohm",
                tr.file,
            )
        )
        values.append(
            Identified("K_e", ef.values["K_e"], ef.se["K_e"], "V*s/rad", m.K_e, f"{how}; K_t = K_e in SI", tr.file)
        )

    comparisons: list[Comparison] = []
    if records and fit is None and max(float(r.t[-1] - r.t_step) for r in records) > identify.MODEL_SPAN:
        records = []  # too long to run the model through: no comparison either
    if records:
        traces_by_file = {t.file: t for t in bench.traces}
        reports_by_file = {r.file: r for r in bench.reports}
        comparisons += _step_comparisons(records, traces_by_file, reports_by_file, p_spec, p_fit, fit)
    reports = [r for r in bench.reports if r.actuator == actuator]
    comparisons += _sine_comparisons(reports, p_spec, p_fit)
    for rep in reports:
        for item in rep.measurements:
            if item.id == "total_stiffness" and item.usable:
                comparisons.append(
                    Comparison(
                        rep.file,
                        "total_stiffness",
                        "N*m/deg",
                        item.value * math.pi / 180,
                        act.stiffness.total * math.pi / 180,
                        None,
                        detail="model: the spec's total stiffness",
                    )
                )
    if not values and not comparisons and not notes:
        return None
    return IdentificationReport(actuator, tuple(values), tuple(comparisons), tuple(notes))


def identify_all(cfg, bench) -> tuple[IdentificationReport, ...]:
    """:func:`identify_actuator` for every actuator that has bench data."""
    from asc_sizing import progress

    out = []
    actuators = sorted({m.actuator for m in bench.measurements} | {t.actuator for t in bench.traces})
    with progress.task("identifying the actuators from the bench records", len(actuators)) as bar:
        for actuator in actuators:
            out.append(_identified(cfg, actuator, bench))
            bar.advance()
    return tuple(rep for rep in out if rep is not None)


def _identified(cfg, actuator: str, bench) -> IdentificationReport | None:
    """:func:`identify_actuator`, a numerical failure reported as a note."""
    try:
        with np.errstate(all="ignore"):
            return identify_actuator(cfg, actuator, bench)
    except (np.linalg.LinAlgError, FloatingPointError, OverflowError, ZeroDivisionError, ValueError) as exc:
        # information only: a numerical failure is reported, it never replaces the verdict
        why = f"identification failed ({type(exc).__name__}: {exc})"[:300]
        return IdentificationReport(actuator, (), (), (why,))
