"""Parameter identification from bench data: gear loss constant, forward efficiency, motor
constants (Sec. 2.2.3-2.2.4, Sec. 3.3).

The ``fit_*`` functions on closed-form relations (:func:`fit_gear_loss`,
:func:`fit_motor_electrical`) take plain arrays. :func:`fit_gear_loss_model` identifies the
same constants by running the transient model of :mod:`asc_sizing.model` through each recorded
test and matching the measured torque.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from asc_sizing import _fast
from asc_sizing.gear import loss_constant_from_drive


@dataclass(frozen=True)
class Fit:
    """Identified values with one standard uncertainty each (``None`` where fixed).

    ``values`` and ``se`` map a parameter name (the paper's symbol: ``tau_b``, ``eta_p``,
    ``K_e``, ``R_total``) to SI values; ``fixed`` names the parameters taken as given;
    ``rms`` is the RMS residual of the fit in ``rms_unit``; ``points`` the data count.
    """

    values: dict
    se: dict
    fixed: tuple[str, ...]
    rms: float
    rms_unit: str
    points: int
    method: str
    ok: bool = True
    reason: str = ""  # why the values are not identified, when ``ok`` is False


def _ols(X, y):
    """Least squares with the coefficient covariance from the residual variance."""
    coef, *_ = np.linalg.lstsq(X, y, rcond=None)
    res = y - X @ coef
    dof = y.size - X.shape[1]
    s2 = float(res @ res) / dof if dof > 0 else 0.0
    cov = s2 * np.linalg.pinv(X.T @ X)
    return coef, cov, res


def fit_gear_loss(current, torque, n, K_t, eta_p=None, torque_se=None) -> Fit:
    """Gear loss constant (and forward efficiency) from output torques at known motor currents.

    With the gear turning forward and the motor driving (Table 5, first row) Eq. (28) gives the
    output torque ``T = n*(eta_p*K_t*i - tau_b)`` (:func:`asc_sizing.gear.output_torque_from_motor`
    solved for ``tau_f``). With currents spread over a range both ``eta_p`` and ``tau_b`` follow
    from a straight line of ``T/n`` against ``K_t*i``; with one current, or when ``eta_p`` is
    given, only ``tau_b``. The relation is quasi-static: rotor inertia and the kinetic energy a
    stalling rotor puts into the bars are not in it (:func:`fit_gear_loss_model` includes them).

    Parameters
    ----------
    current : array_like  motor current of each point [A]
    torque : array_like  output torque at that current [N*m]
    n : float  reduction ratio [-]
    K_t : float  torque constant [N*m/A]
    eta_p : float or None  forward efficiency [-]; None fits it (needs two currents or more)
    torque_se : array_like or None  standard uncertainty of each torque [N*m]; used when a
        single point leaves no residual to estimate the scatter from

    Returns
    -------
    Fit  ``values["tau_b"]`` [N*m], ``values["eta_p"]`` [-]; ``rms`` residual torque [N*m].

    References
    ----------
    Paper, Sec. 3.3, Eq. (28) and Table 5; Table 4 (665 N*m at 40 A).
    """
    i = np.atleast_1d(np.asarray(current, dtype=float))
    T = np.atleast_1d(np.asarray(torque, dtype=float))
    se_T = None if torque_se is None else np.broadcast_to(np.asarray(torque_se, dtype=float), T.shape)
    x = K_t * i  # motor torque [N*m]
    y = T / n  # output torque referred to the wave generator [N*m]
    spread = float(np.ptp(i)) > 0.05 * float(np.max(np.abs(i))) if i.size >= 2 else False
    if eta_p is None and spread:
        coef, cov, res = _ols(np.column_stack([x, -np.ones_like(x)]), y)
        values = {"eta_p": float(coef[0]), "tau_b": float(coef[1])}
        se = {"eta_p": math.sqrt(cov[0, 0]), "tau_b": math.sqrt(cov[1, 1])}
        fixed: tuple[str, ...] = ()
        method = "Eq. (28), Table 5 row 1: straight line of T/n against K_t*i"
    else:
        if eta_p is None:
            raise ValueError("one motor current identifies tau_b only: give eta_p, or points at two currents or more")
        tb = loss_constant_from_drive(x, T, n, eta_p)
        values = {"eta_p": float(eta_p), "tau_b": float(tb.mean())}
        if tb.size > 1:
            s = float(tb.std(ddof=1) / math.sqrt(tb.size))
        else:
            s = float(se_T[0] / n) if se_T is not None else float("nan")
        se = {"eta_p": None, "tau_b": s}
        fixed = ("eta_p",)
        res = tb - tb.mean()
        method = "Eq. (28), Table 5 row 1: tau_b = eta_p*K_t*i - T/n"
    rms = float(np.sqrt(np.mean((n * res) ** 2)))
    return Fit(values, se, fixed, rms, "N*m", int(i.size), method)


def fit_motor_electrical(voltage, current, omega, di_dt=None, L=0.0) -> Fit:
    """Resistance and back-EMF constant from the DC-equivalent motor circuit.

    ``u = R_total*i + L*di/dt + K_e*omega`` (Eqs. 20-25 under the commutation of
    :mod:`asc_sizing.model._motor`), solved by least squares for ``R_total`` and ``K_e`` with
    ``L`` taken as given. Use only samples where the drive applies the full voltage (below the
    current limit); ``K_t`` equals ``K_e`` in SI for this motor model.

    Parameters
    ----------
    voltage : array_like  drive voltage u [V]
    current : array_like  motor current i [A]
    omega : array_like  motor speed [rad/s] (n times the output speed)
    di_dt : array_like or None  rate of change of the current [A/s]
    L : float  inductance [H]

    Returns
    -------
    Fit  ``values["R_total"]`` [ohm], ``values["K_e"]`` [V*s/rad]; ``rms`` residual voltage [V].

    References
    ----------
    Paper, Sec. 2.2.3, Eqs. (20)-(25); Table 3 (R = 0.204 ohm + 0.095 ohm, K_t = 0.15 N*m/A).
    """
    u = np.asarray(voltage, dtype=float)
    i = np.asarray(current, dtype=float)
    w = np.asarray(omega, dtype=float)
    if di_dt is not None:
        u = u - L * np.asarray(di_dt, dtype=float)
    coef, cov, res = _ols(np.column_stack([i, w]), u)
    values = {"R_total": float(coef[0]), "K_e": float(coef[1])}
    se = {"R_total": math.sqrt(cov[0, 0]), "K_e": math.sqrt(cov[1, 1])}
    return Fit(values, se, ("L",), float(np.sqrt(np.mean(res**2))), "V", int(u.size), "Eqs. (20)-(25), DC-equivalent")


# ---------------------------------------------------------------- with the transient model
@dataclass(frozen=True)
class StepRecord:
    """A recorded voltage step (bar ends fixed) for :func:`fit_gear_loss_model`.

    ``t`` [s] and ``torque`` [N*m] are the record; ``voltage`` the step voltage [V],
    ``current_limit`` the drive's limit [A], ``t_step`` the first guess of the step time [s] and
    ``offset`` of the torque sensor offset [N*m].
    """

    t: np.ndarray
    torque: np.ndarray
    voltage: float
    current_limit: float
    t_step: float
    offset: float = 0.0
    label: str = ""
    current: np.ndarray | None = None  # recorded motor current [A], same sign as the torque


MODEL_DT = 5e-4  # integration step of the identification runs [s]; halving it moves tau_b by 0.3 %
FIT_SAMPLES = 20_000  # a record with more samples is fitted on every k-th of them (k the least that fits)
MAX_CONDITION = 1e10  # a column-scaled Jacobian beyond this condition number leaves the values undetermined
MAX_MODEL_STEPS = 40_000  # a model run over a record longer than this many steps (20 s) is refused
MODEL_SPAN = MAX_MODEL_STEPS * MODEL_DT  # [s]
MODEL_ERROR = 1e-3  # RMS discretisation error of the identification runs, share of the torque range
CURRENT_RTOL_FIT = 0.05  # model current within 5 % of the recorded peak current (RMS over the record)
RESIDUAL_MAX = 2.0  # a fit whose RMS residual exceeds twice the record's noise does not explain the record
# model runs of a fit and its checks, usually: the start, two or three line-search batches, the
# current check, the comparisons (6 for the example records, 27 for a 10^6-row step)
FIT_RUNS_USUAL = 8


def _not_identified(reason: str, points: int, method: str) -> Fit:
    return Fit({}, {}, (), float("nan"), "N*m", points, method, ok=False, reason=reason)


def step_runs(params, tau_b, eta_p, records, duration: float, dt: float, compiled=None):
    """Run the model's voltage step of every record for every ``(tau_b, eta_p)`` in one batch.

    :func:`asc_sizing.model.step_traces` (the numbers of :func:`asc_sizing.model.simulate_step`,
    torque and current only) over the pairs (parameter set, record).

    Parameters
    ----------
    params : ActuatorParams
        The actuator (single set).
    tau_b : array_like, shape (P,)
        Loss constants [N*m].
    eta_p : array_like, shape (P,)
        Forward efficiencies [-].
    records : list of StepRecord
        Step voltage and current limit of each record.
    duration : float
        Simulated time [s].
    dt : float
        Integration step [s].
    compiled : bool or None
        The compiled kernel or the numpy path (the same numbers).

    Returns
    -------
    StepTraces
        Arrays of shape (P, R, ...).
    """
    from asc_sizing.model import step_traces

    tb = np.asarray(tau_b, dtype=float)[:, None]
    ep = np.asarray(eta_p, dtype=float)[:, None]
    V = np.array([r.voltage for r in records])[None, :]
    I_max = np.array([r.current_limit for r in records])[None, :]
    p = params.replace(tau_b=tb, eta_p=ep, I_max=I_max)
    return step_traces(p, V, duration, dt, compiled=compiled, what="bench identification")


def _model_torques(params, tau_b, eta_p, records, duration, dt, compiled=None):
    """Output torque of the transient model for every (parameter set, record) pair.

    ``tau_b`` and ``eta_p`` are arrays of shape (P,); returns (t [N+1], T [P, R, N+1]).
    """
    runs = step_runs(params, tau_b, eta_p, records, duration, dt, compiled)
    return runs.t, runs.torque


def decimated(rec: StepRecord, every: int) -> StepRecord:
    """Every ``every``-th sample of a record (the same test, fewer points for the fit)."""
    if every <= 1:
        return rec
    cur = None if rec.current is None else rec.current[::every]
    return StepRecord(
        rec.t[::every], rec.torque[::every], rec.voltage, rec.current_limit, rec.t_step, rec.offset, rec.label, cur
    )


def predict_torque(t_sim, T_sim, rec: StepRecord, t0: float, offset: float, derivative: bool = True):
    """Model torque at the record's sample times for a step at ``t0`` plus the offset, and its
    derivative with respect to ``t0`` (None unless ``derivative``)."""
    s = rec.t - t0
    m = np.interp(s, t_sim, T_sim, left=0.0, right=T_sim[-1])
    if not derivative:
        return m + offset, None
    dm = np.interp(s, t_sim, np.gradient(T_sim, t_sim), left=0.0, right=0.0)
    return m + offset, -dm


def fit_gear_loss_model(params, records, fit_eta_p: bool = True, dt: float = MODEL_DT, max_iter: int = 20) -> Fit:
    """Gear loss constant and forward efficiency that make the transient model reproduce
    recorded voltage steps.

    The model (:func:`asc_sizing.model.simulate_step`: motor, drive with current
    limit, strain-wave gear of Table 5 with its stuck band, bars fixed) is run for every record;
    ``tau_b``, ``eta_p`` (shared by all records) and a step time and a sensor offset per record
    are adjusted by Gauss-Newton least squares on the torque samples, with step halving. A long
    record (more than :data:`FIT_SAMPLES` samples in all) is fitted on every k-th sample, k the
    least that keeps to that count; its noise is measured on all of them. The model runs on the
    compiled kernel once its numpy runs, with the :data:`FIT_RUNS_USUAL` runs a fit usually makes
    at the cost of the last, would cost what importing numba costs (the same numbers either way). The
    other parameters are those of ``params``. The uncertainty is the least-squares one from
    the residual scatter; model error that repeats from sample to sample makes it optimistic.

    The values are refused (``ok`` False with the ``reason``) when the iterations fail
    numerically or do not converge, when the Jacobian is ill-conditioned (column-scaled condition
    number above :data:`MAX_CONDITION`), or when the RMS residual exceeds :data:`RESIDUAL_MAX`
    times the noise of the records (:func:`~asc_sizing.bench.extract.noise_sigma`, at least
    :data:`MODEL_ERROR` of the torque range for noise-free records): then the model
    does not describe the record and its best fit is not a measurement.

    Parameters
    ----------
    params : ActuatorParams  the actuator (single set); its ``tau_b`` and ``eta_p`` start the fit
    records : list of StepRecord  the voltage steps
    fit_eta_p : bool  False keeps ``eta_p`` at the value of ``params``
    dt : float  integration step [s]
    max_iter : int  Gauss-Newton iterations at most

    Returns
    -------
    Fit  ``values["tau_b"]`` [N*m], ``values["eta_p"]`` [-]; ``rms`` torque residual [N*m]; the
    per-record step times and offsets under ``values["t_step"]`` [s] and ``values["offset"]``
    [N*m] (lists).

    References
    ----------
    Paper, Sec. 3.3 (Eqs. 28-31, Table 5) and Sec. 2.2.4 (Table 4, Fig. 15).
    """
    from asc_sizing.bench.extract import noise_sigma

    K = len(records)
    duration = max(float(r.t[-1] - r.t_step) for r in records) + 5 * dt
    # the residual a good fit leaves: the records' noise, at least the model's own discretisation
    # error (about 0.1 % of the torque range at MODEL_DT)
    span = max(float(np.ptp(r.torque)) for r in records)
    noise = max(max(noise_sigma(r.t, r.torque) for r in records), MODEL_ERROR * span)
    # a long record is fitted on a decimated time grid: every k-th sample, the noise measured above
    # on all of them
    n_samples = sum(int(r.t.size) for r in records)
    every = max(1, -(-n_samples // FIT_SAMPLES))
    records = [decimated(r, every) for r in records]
    if duration / dt > MAX_MODEL_STEPS:
        return _not_identified(
            f"the records last {duration:.4g} s, more than the {MAX_MODEL_STEPS * dt:.4g} s the model is run over; "
            "a voltage step settles within seconds: check the unit of the time column (s or ms)",
            sum(int(r.t.size) for r in records),
            "transient model, least squares",
        )
    y = np.concatenate([r.torque for r in records])
    tb, ep = float(params.tau_b), float(params.eta_p)
    t0 = np.array([r.t_step for r in records], dtype=float)
    off = np.array([r.offset for r in records], dtype=float)
    d_tb, d_ep = 0.01, 0.002
    n_g = 2 if fit_eta_p else 1
    kernel = {"compiled": None, "spent": 0.0, "runs": 0}  # the numpy runs so far, whether to run compiled

    def evaluate_many(points, jacobian: bool):
        """Residuals (and Jacobians) at several parameter points from one model batch."""
        cand_tb, cand_ep, rows = [], [], []
        for tb_, ep_, _, _ in points:
            ctb = [tb_, tb_ + d_tb] + ([tb_] if fit_eta_p else [])
            # a forward difference in eta_p, backward at its bound 1 (a zero step is no derivative)
            cep = [ep_, ep_] + ([ep_ + d_ep if ep_ + d_ep <= 1.0 else ep_ - d_ep] if fit_eta_p else [])
            if not jacobian:
                ctb, cep = ctb[:1], cep[:1]
            rows.append(len(cand_tb))
            cand_tb += ctb
            cand_ep += cep
        started = time.process_time()
        t_sim, T = _model_torques(params, cand_tb, cand_ep, records, duration, dt, kernel["compiled"] or False)
        if not kernel["compiled"]:  # the same numbers either way; compiled as soon as the fit is long
            cost = time.process_time() - started
            kernel["spent"] += cost
            kernel["runs"] += 1
            # ski rental with a forecast: once the numpy runs so far and the runs a fit usually still
            # makes at this cost would cost what numba's import costs, import it
            ahead = max(0, FIT_RUNS_USUAL - kernel["runs"]) * cost
            kernel["compiled"] = _fast.use_compiled(kernel["spent"] + ahead, "bench identification")
        out = []
        for (_, ep_, t0_, off_), a in zip(points, rows):
            preds, cols = [], []
            for k, rec in enumerate(records):
                m, dm_dt0 = predict_torque(t_sim, T[a, k], rec, t0_[k], off_[k], jacobian)
                preds.append(m)
                if jacobian:
                    c = np.zeros((rec.t.size, n_g + 2 * K))
                    c[:, 0] = (predict_torque(t_sim, T[a + 1, k], rec, t0_[k], off_[k], False)[0] - m) / d_tb
                    if fit_eta_p:
                        step = cand_ep[a + 2] - ep_
                        c[:, 1] = (predict_torque(t_sim, T[a + 2, k], rec, t0_[k], off_[k], False)[0] - m) / step
                    c[:, n_g + k] = dm_dt0
                    c[:, n_g + K + k] = 1.0
                    cols.append(c)
            out.append((y - np.concatenate(preds), np.vstack(cols) if jacobian else None))
        return out

    method = "transient model, least squares"
    if every > 1:
        method += f" on every {every}-th of the {n_samples} samples"
    try:
        with np.errstate(all="ignore"):
            fit = _gauss_newton(evaluate_many, y, tb, ep, t0, off, fit_eta_p, n_g, K, max_iter, noise, method)
            return _current_check(fit, params, records, duration, dt, kernel["compiled"] or False) if fit.ok else fit
    except (np.linalg.LinAlgError, FloatingPointError, ValueError, OverflowError, ZeroDivisionError) as exc:
        return _not_identified(f"the least-squares fit failed ({type(exc).__name__}: {exc})", int(y.size), method)


def _current_check(fit: Fit, params, records, duration, dt, compiled=None) -> Fit:
    """Refuse a fit whose model current does not follow the recorded current.

    The torque alone cannot tell a loss constant from a winding resistance that differs from the
    spec's: another ``eta_p`` can absorb it. Where the records hold the motor current, the fitted
    model's current must match it within the current's noise plus :data:`CURRENT_RTOL_FIT` of
    its peak (RMS over the record)."""
    from asc_sizing.bench.extract import noise_sigma

    with_current = [r for r in records if r.current is not None]
    if not with_current:
        return fit
    tb, ep = fit.values["tau_b"], fit.values["eta_p"]
    runs = step_runs(params, [tb], [ep], with_current, duration, dt, compiled)
    t_sim = runs.t
    i_sim = runs.current.reshape(len(with_current), -1)
    labels = [r.label for r in records]
    for k, rec in enumerate(with_current):
        t0 = fit.values["t_step"][labels.index(rec.label)]
        model = np.interp(rec.t - t0, t_sim, i_sim[k], left=0.0, right=i_sim[k, -1])
        rms = float(np.sqrt(np.mean((rec.current - model) ** 2)))
        limit = 2.0 * noise_sigma(rec.t, rec.current) + CURRENT_RTOL_FIT * float(np.max(np.abs(rec.current)))
        if not rms <= limit:
            return _not_identified(
                f"the model's current differs from the recorded current of {rec.label or 'a record'} by "
                f"{rms:.3g} A RMS (more than {limit:.3g} A): the spec's electrical constants (R, K_e) do not "
                "describe this record, and the gear constants fitted to its torque would be wrong",
                fit.points,
                fit.method,
            )
    return fit


LINE_SEARCH_BATCH = 3  # step fractions 1, 1/2, 1/4 run in one batch with their Jacobians


def _gauss_newton(evaluate_many, y, tb, ep, t0, off, fit_eta_p, n_g, K, max_iter, noise, method) -> Fit:
    """The iterations of :func:`fit_gear_loss_model`, with the checks that make a result trustworthy.

    Gauss-Newton with step halving: the first step fraction (1, 1/2, 1/4, ...) that lowers the
    residual is taken. The first :data:`LINE_SEARCH_BATCH` fractions and the Jacobians at them
    come from one model batch, so an iteration costs one run of the model in the usual case."""

    def point(delta, lam):
        return (
            max(tb + lam * delta[0], 0.0),
            min(max(ep + lam * delta[1], 0.05), 1.0) if fit_eta_p else ep,
            t0 + lam * delta[n_g : n_g + K],
            off + lam * delta[n_g + K :],
        )

    ((r, Jm),) = evaluate_many([(tb, ep, t0, off)], True)
    ssr = float(r @ r)
    converged = False
    for _ in range(max_iter):
        if not (np.isfinite(r).all() and np.isfinite(Jm).all()):
            return _not_identified("the model gives non-finite torques for these parameters", int(y.size), method)
        delta, *_ = np.linalg.lstsq(Jm, r, rcond=None)
        lams = [0.5**k for k in range(8)]
        first = [point(delta, lam) for lam in lams[:LINE_SEARCH_BATCH]]
        found = None
        for cand, (r_new, J_new) in zip(first, evaluate_many(first, True)):
            if float(r_new @ r_new) < ssr:
                found = (cand, r_new, J_new)
                break
        if found is None:
            for lam in lams[LINE_SEARCH_BATCH:]:
                cand = point(delta, lam)
                ((r_new, _),) = evaluate_many([cand], False)
                if float(r_new @ r_new) < ssr:
                    ((r_new, J_new),) = evaluate_many([cand], True)
                    found = (cand, r_new, J_new)
                    break
        if found is None:
            converged = True  # no step lowers the residual: at a minimum
            break
        (ntb, nep, nt0, noff), r, Jm = found
        change = abs(ntb - tb) + (abs(nep - ep) if fit_eta_p else 0.0)
        tb, ep, t0, off = ntb, nep, nt0, noff
        ssr = float(r @ r)
        if change < 1e-5:
            converged = True
            break
    n = int(y.size)
    if not (np.isfinite(r).all() and np.isfinite(Jm).all()):
        return _not_identified("the model gives non-finite torques for these parameters", n, method)
    if not converged:
        return _not_identified(f"no convergence in {max_iter} Gauss-Newton iterations", n, method)
    scale = np.linalg.norm(Jm, axis=0)
    if not (scale > 0).all():
        return _not_identified("the record does not depend on every parameter (a column of zeros)", n, method)
    cond = float(np.linalg.cond(Jm / scale))
    if not cond < MAX_CONDITION:
        why = f"ill-conditioned: the parameters cannot be told apart (condition number {cond:.2g})"
        return _not_identified(why, n, method)
    rms = math.sqrt(ssr / n)
    if noise > 0 and rms > RESIDUAL_MAX * noise:
        return _not_identified(
            f"the model does not explain the record: RMS residual {rms:.3g} N*m is {rms / noise:.1f} times the "
            f"record's noise ({noise:.3g} N*m)",
            n,
            method,
        )
    dof = max(1, n - Jm.shape[1])
    cov = ssr / dof * np.linalg.pinv(Jm.T @ Jm)
    values = {"tau_b": tb, "eta_p": ep, "t_step": t0.tolist(), "offset": off.tolist()}
    se = {"tau_b": math.sqrt(cov[0, 0]), "eta_p": math.sqrt(cov[1, 1]) if fit_eta_p else None}
    fixed = () if fit_eta_p else ("eta_p",)
    return Fit(values, se, fixed, rms, "N*m", n, method)


def _rest_torque(params, tau_b, voltage, duration):
    """Output torque at which a voltage step comes to rest, for each ``tau_b`` [N*m]; the run is
    lengthened (up to 8 times) until every rotor has stopped."""
    from asc_sizing.model import simulate_step

    for _ in range(4):
        res = simulate_step(params.replace(tau_b=tau_b), voltage=voltage, duration=duration, record=False)
        if np.all(res.settled):
            break
        duration = 2.0 * float(res.duration)
    return np.asarray(res.torque_final)


def gear_loss_for_torque(params, torque: float, current: float, voltage: float, duration: float | None = None):
    """Loss constant ``tau_b`` for which the transient model's voltage step, current-limited at
    ``current``, comes to rest at the output torque ``torque``.

    The final torque falls with ``tau_b``; it is evaluated on a grid in one batch and the
    crossing refined twice. Beside Eq. (28)'s quasi-static ``tau_b = eta_p*K_t*i - T/n`` this
    includes the kinetic energy the stalling rotor puts into the bars.

    Parameters
    ----------
    params : ActuatorParams  single set (its ``tau_b`` is ignored)
    torque : float  output torque at rest [N*m] (Table 4: 665 N*m)
    current : float  current limit [A] (40 A)
    voltage : float  step voltage [V]
    duration : float or None  simulated time [s]; None: the model's default step duration

    Returns
    -------
    (tau_b [N*m], torque_at_zero_loss [N*m]); tau_b is None when even ``tau_b = 0`` falls short
    of ``torque``.

    References
    ----------
    Paper, Table 4 (665 N*m at 40 A), Sec. 3.3 Table 5.
    """
    p = params.replace(I_max=float(current))
    lo, hi = 0.0, float(params.eta_p) * float(params.K_t) * float(current)  # at hi no torque is left
    T0 = None
    for _ in range(3):
        grid = np.linspace(lo, hi, 41)
        final = _rest_torque(p, grid, voltage, duration)
        if T0 is None:
            T0 = float(final[0])
            if T0 < torque:
                return None, T0
        below = final < torque
        if not below.any():
            return float(grid[-1]), T0
        k = int(np.argmax(below))
        lo, hi, f_lo, f_hi = float(grid[k - 1]), float(grid[k]), float(final[k - 1]), float(final[k])
    return float(lo + (f_lo - torque) / (f_lo - f_hi) * (hi - lo)), T0
