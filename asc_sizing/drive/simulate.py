"""Run the vehicle in the loop: set up the kernel from a spec and inputs, collect what it produced."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from asc_sizing.drive import batch, kernel
from asc_sizing.drive.control import (
    controller_lateral_acceleration,
    feedforward_gain,
    steering_lateral_acceleration,
    targets,
)
from asc_sizing.drive.discrete import ActuatorData, StepMatrices, step_matrices
from asc_sizing.drive.inputs import DriveInputs
from asc_sizing.drive.vehicle import RollPlane
from asc_sizing.schema.drive import DriveSpec
from asc_sizing.schema.models import AXLES

RECORD_RATE = 100.0  # [Hz] record rate of long drives (longer than RECORD_FULL_RATE_UP_TO)
RECORD_FULL_RATE_UP_TO = 600.0  # [s]


def record_step(inputs: DriveInputs) -> int:
    """Steps between recorded samples: every step up to 10 minutes of driving, else 100 Hz."""
    if inputs.n_steps * inputs.dt <= RECORD_FULL_RATE_UP_TO:
        return 1
    return max(1, int(round(1.0 / (RECORD_RATE * inputs.dt))))


def drive_spec(cfg) -> DriveSpec:
    """The spec's ``drive`` section, or the documented defaults when it has none."""
    return cfg.drive if cfg.drive is not None else DriveSpec()


def actuator_data(cfg, axle: str) -> ActuatorData:
    from asc_sizing.model.params import ActuatorParams

    p = ActuatorParams.from_config(cfg, axle)
    return ActuatorData(
        R=float(p.R_total),
        L=float(p.L),
        K_t=float(p.K_t),
        K_e=float(p.K_e),
        J=float(p.J),
        D=float(p.D),
        n=float(p.n),
        eta_p=float(p.eta_p),
        eta_n=float(p.eta_n),
        tau_b=float(p.tau_b),
        k_out=float(p.k_out),
        V=float(p.V),
        I_max=float(p.I_max),
        gamma=float(cfg.vehicle.axle(axle).transmission_ratio),
    )


def parameter_table(cfg, drive: DriveSpec, acts) -> np.ndarray:
    """The kernel's (2, NP) table: actuator data, PID gains (poles at the spec's controller
    bandwidth, as on the bench), hold-logic settings in rotor angle and per step."""
    from asc_sizing.model import pid_gains

    s = cfg.simulation
    dt = drive.control_dt
    P = np.zeros((2, kernel.NP))
    for a, p in enumerate(acts):
        K_p, K_i, K_d = pid_gains(p.J, p.D, p.k_out / (p.n**2 * p.eta_p), s.controller_bandwidth)
        row = P[a]
        row[kernel.R], row[kernel.L], row[kernel.KT], row[kernel.J], row[kernel.N] = p.R, p.L, p.K_t, p.J, p.n
        row[kernel.ETA_P], row[kernel.ETA_N], row[kernel.TAU_B], row[kernel.KAPPA] = p.eta_p, p.eta_n, p.tau_b, p.kappa
        row[kernel.V], row[kernel.I_MAX], row[kernel.GAMMA] = p.V, p.I_max, p.gamma
        row[kernel.KP], row[kernel.KI], row[kernel.KD], row[kernel.B] = (
            float(K_p),
            float(K_i),
            float(K_d),
            drive.setpoint_weight,
        )
        row[kernel.BAND] = p.n * s.hold_dead_band
        row[kernel.RATE_DT] = s.hold_reduction_rate * dt
        row[kernel.SLIP] = p.n * s.hold_slip
        row[kernel.MARGIN] = s.hold_margin
        row[kernel.STILL] = p.n * drive.hold_target_rate * dt
        row[kernel.DT] = dt
    return P


@dataclass
class DriveRun:
    """What one run produced (SI).

    ``rec`` is the decimated record, one column per channel of ``channels`` (the
    ``kernel.REC_*`` channels; all of them in the kernel's order unless a batch kept fewer:
    :meth:`channel` reads one by name), ``acc`` the accumulators per segment and axle; ``full``
    the full state record when asked for.
    """

    cfg: object
    drive: DriveSpec
    inputs: DriveInputs
    passive: bool
    reduction: bool
    a_ctrl: np.ndarray
    phi_target: np.ndarray
    theta_ref: np.ndarray
    rec: np.ndarray
    rec_every: int
    acc: np.ndarray
    acts: tuple
    body: RollPlane
    mats: StepMatrices
    P: np.ndarray
    full: dict | None
    compiled: bool
    channels: tuple[int, ...] = batch.ALL_CHANNELS

    @property
    def dt(self) -> float:
        return self.inputs.dt

    def channel(self, c: int) -> np.ndarray:
        """The recorded series of channel ``c`` (``kernel.REC_*``), one sample per ``rec_every`` steps."""
        if c not in self.channels:
            raise KeyError(f"record channel {c} was not kept in this run (kept: {self.channels})")
        return self.rec[:, self.channels.index(c)]


def choose_compiled(compiled: bool | None, scenario_steps: int, what: str = "asc drive") -> bool:
    """The kernel path of a run of ``scenario_steps`` steps (summed over its scenarios): ``compiled``
    when given, else compiled when numba is installed and the run pays for its import
    (:func:`asc_sizing._fast.use_compiled`, which also says once when a long run goes without it)."""
    if compiled is not None:
        return bool(compiled)
    from asc_sizing import _fast

    return _fast.use_compiled(scenario_steps * (batch.PYTHON_STEP_SECONDS - batch.COMPILED_STEP_SECONDS), what)


def prepare(cfg, inputs: DriveInputs, compiled: bool | None = None, what: str = "asc drive"):
    """Everything a run needs that does not depend on the passive / reduction switches."""
    drive = drive_spec(cfg)
    if abs(inputs.dt - drive.control_dt) > 1e-12 * drive.control_dt:
        raise ValueError(f"the inputs are sampled at {inputs.dt:g} s, the control step is {drive.control_dt:g} s")
    acts = tuple(actuator_data(cfg, axle) for axle in AXLES)
    body = RollPlane.from_config(cfg, drive, inputs.lateral_acceleration_at)
    mats = step_matrices(acts, body, drive.control_dt)
    P = parameter_table(cfg, drive, acts)
    use = choose_compiled(compiled, inputs.n_steps, what)
    a_steer = None
    if inputs.steering is not None and inputs.speed is not None:
        a_steer = steering_lateral_acceleration(cfg, drive, inputs.speed, inputs.steering)
    k_ff, _ = feedforward_gain(cfg, drive)
    a_ctrl = controller_lateral_acceleration(
        inputs.a_y, a_steer, k_ff, drive.lateral_lag, inputs.dt, kernel.loop("lowpass", use)
    )
    phi_t, theta_ref = targets(cfg, drive, a_ctrl)
    return drive, acts, body, mats, P, a_ctrl, phi_t, np.ascontiguousarray(theta_ref), use


def scenario(inputs: DriveInputs, prepared, passive: bool, reduction: bool, rec_every: int) -> batch.Scenario:
    """The kernel's scenario of a prepared run (:func:`prepare`)."""
    _drive, _acts, _body, mats, P, _a_ctrl, _phi_t, theta_ref, _use = prepared
    return batch.Scenario(
        T=mats.T,
        P=P,
        a_y=inputs.a_y,
        segment=inputs.segment,
        n_segments=len(inputs.segments),
        theta_ref=theta_ref,
        passive=bool(passive),
        reduction=bool(reduction),
        rec_every=int(rec_every),
    )


def collect(
    cfg, inputs: DriveInputs, prepared, passive, reduction, rec_every, out: batch.Outcome, channels
) -> DriveRun:
    """The :class:`DriveRun` of a scenario's outcome."""
    drive, acts, body, mats, P, a_ctrl, phi_t, theta_ref, use = prepared
    return DriveRun(
        cfg=cfg,
        drive=drive,
        inputs=inputs,
        passive=bool(passive),
        reduction=bool(reduction),
        a_ctrl=a_ctrl,
        phi_target=phi_t,
        theta_ref=theta_ref,
        rec=out.rec,
        rec_every=int(rec_every),
        acc=out.acc,
        acts=acts,
        body=body,
        mats=mats,
        P=P,
        full=out.full,
        compiled=bool(use),
        channels=tuple(channels),
    )


def run_drive(
    cfg,
    inputs: DriveInputs,
    passive: bool = False,
    reduction: bool = True,
    compiled: bool | None = None,
    rec_every: int = 1,
    full: bool = False,
    prepared=None,
    progress=None,
    what: str = "asc drive",
) -> DriveRun:
    """Drive ``inputs`` with the spec's vehicle and actuators.

    Parameters
    ----------
    cfg : validated spec
    inputs : manoeuvre, road mix or log, sampled at the control step
    passive : actuators held (normal stabilizers)
    reduction : holding-current reduction on (Sec. 3.5)
    compiled : numba kernel (True), Python reference (False), or numba when installed and the run
        is long enough to pay for its import (None; :func:`choose_compiled`)
    rec_every : keep every ``rec_every``-th step in the record
    full : keep the full state record (energy balance; memory ~ 80 bytes per step)
    prepared : the result of :func:`prepare` for the same ``cfg`` and ``inputs`` (reuse)
    progress : ``progress(steps_done)`` after each block of steps (:func:`asc_sizing.drive.batch.run`)
    what : the command named by the notice of a long run without numba
    """
    from asc_sizing import progress as _progress

    prepared = prepared or prepare(cfg, inputs, compiled, what)
    use = prepared[-1]
    sc = scenario(inputs, prepared, passive, reduction, rec_every)
    n = inputs.n_steps
    mode = "passive" if passive else "active"
    where = "" if use else ", Python reference kernel"
    with _progress.task(f"vehicle in the loop: {inputs.name}, {mode}, {n * inputs.dt:.4g} s driven{where}", n) as t:

        def advanced(k: int) -> None:
            t.to(k)
            if progress is not None:
                progress(k)

        # compiled on the first use of a machine, then cached
        (out,) = batch.run([sc], use, batch.ALL_CHANNELS, full=full, progress=advanced)
    return collect(cfg, inputs, prepared, passive, reduction, rec_every, out, batch.ALL_CHANNELS)


def energy_balance(run: DriveRun) -> dict[str, float]:
    """Energy terms of a fully recorded run over the whole drive [J], exact for the stepped
    trajectory (quadratic forms of the step Gramians).

    ``electrical + lateral_work = copper + viscous + gear + damper + d_stored``; ``residual`` is
    the difference. ``lateral_work`` is the work of the lateral-acceleration moment
    ``W_s*h_s*a_y`` on the roll angle (with compliant tyres also that of the roll-centre forces
    ``Fh*a_y`` on the axle rolls), ``d_stored`` the change of the magnetic, rotor kinetic, bar
    spring, body kinetic and coil-minus-gravity potential energies (and of the tyre springs).
    """
    from asc_sizing.drive.discrete import DPHI, PHI, PHI_U, suspension_force_row

    if run.full is None:
        raise ValueError("the energy balance needs a run with full=True")
    f = run.full
    X, U, S, MODE, STICK = f["X"], f["U"], f["S"], f["MODE"], f["STICK"]
    n = U.shape[0]
    acts, body, mats = run.acts, run.body, run.mats
    ns = body.n_state
    m = ns + 5
    tau_b = np.array([p.tau_b for p in acts])
    c = S * tau_b
    xi = np.concatenate([X[:-1], U, c, run.inputs.a_y[:n, None]], axis=1)  # (N, ns + 5)
    pair = 3 * MODE[:, 0] + MODE[:, 1]
    Tm = mats.T[pair]  # (N, ns + 4, ns + 5)
    lin = np.einsum("nrj,nj->nr", Tm, xi)

    def quad_form(C):
        W = mats.gramian(C)[pair]
        return np.einsum("nj,njk,nk->n", xi, W, xi)

    def quad(idx_a, idx_b):
        C = np.zeros((m, m))
        C[idx_a, idx_b] += 0.5
        C[idx_b, idx_a] += 0.5
        return quad_form(C)

    terms = {"electrical": 0.0, "copper": 0.0, "viscous": 0.0, "gear": 0.0}
    for a, p in enumerate(acts):
        b = 3 * a
        terms["electrical"] += float(np.sum(U[:, a] * lin[:, ns + a]))
        terms["copper"] += p.R * float(np.sum(quad(b, b)))
        turning = MODE[:, a] != 0
        if p.D:
            terms["viscous"] += p.D * float(np.sum(quad(b + 1, b + 1)))
        g = np.where(MODE[:, a] == 1, 1.0 / p.eta_p, p.eta_n)
        qw = quad(b + 2, b + 1)
        gear = (g - 1.0) * qw + g * c[:, a] * lin[:, ns + 2 + a]
        terms["gear"] += float(np.sum(np.where(turning, gear, 0.0)) + np.sum(STICK[:, a]))
    terms["damper"] = body.c_phi * float(np.sum(quad(DPHI, DPHI))) if body.c_phi else 0.0
    terms["lateral_work"] = body.M_per_a_y * float(np.sum(run.inputs.a_y[:n] * (X[1:, PHI] - X[:-1, PHI])))
    tyred = [a for a in range(2) if body.K_t is not None and body.K_t[a] is not None]
    for a in tyred:
        v = suspension_force_row(body, acts, a)  # c_a*(phi' - phi_u') = v @ xi
        terms["damper"] += float(np.sum(quad_form(np.outer(v, v)))) / body.c_axle[a]
        d_u = X[1:, PHI_U + a] - X[:-1, PHI_U + a]
        terms["lateral_work"] += body.Fh[a] * float(np.sum(run.inputs.a_y[:n] * d_u))

    def stored(x):
        e = 0.5 * body.I_x * x[DPHI] ** 2 - 0.5 * body.M_per_phi * x[PHI] ** 2
        for a in tyred:
            u = x[PHI_U + a]
            e += 0.5 * body.K_t[a] * u**2 + 0.5 * body.K_c_axle[a] * (x[PHI] - u) ** 2
        for a, p in enumerate(acts):
            b = 3 * a
            e += 0.5 * p.L * x[b] ** 2 + 0.5 * p.J * x[b + 1] ** 2 + x[b + 2] ** 2 / (2.0 * p.kappa)
        return float(e)

    terms["d_stored"] = stored(X[-1]) - stored(X[0])
    terms["residual"] = (
        terms["electrical"]
        + terms["lateral_work"]
        - (terms["copper"] + terms["viscous"] + terms["gear"] + terms["damper"] + terms["d_stored"])
    )
    return terms


TARGET_FIELDS = frozenset({"n", "k_out", "gamma"})  # actuator data the target angles depend on


def run_variants(
    cfg,
    inputs: DriveInputs,
    changes,
    passive=False,
    reduction=True,
    compiled=None,
    rec_every=None,
    workers=None,
    channels=batch.SUMMARY_CHANNELS,
    progress=None,
):
    """Drive ``inputs`` once per parameter variant, all variants in one batch of the kernel; the
    targets are computed once.

    ``changes`` is a sequence of ``{"front": {field: value}, "rear": {...}}`` over the fields of
    :class:`~asc_sizing.drive.discrete.ActuatorData` other than ``n``, ``k_out``, ``gamma``
    (those change the target angles: give a changed spec instead). The compiled kernel runs the
    batch on ``workers`` threads (default: the machine's cores). Records are kept at 100 Hz unless
    ``rec_every`` says otherwise, and only the ``channels`` the summary reads (the roll angle;
    every channel for :func:`~asc_sizing.drive.summary.series_csv`: ``batch.ALL_CHANNELS``).
    Returns one :class:`DriveRun` per variant, in order.
    """
    import dataclasses

    use = choose_compiled(compiled, inputs.n_steps * max(1, len(changes)))
    drive, acts, body, _mats, _P, a_ctrl, phi_t, theta_ref, use = prepare(cfg, inputs, use)
    # a batch keeps every run: record at 100 Hz by default
    step = max(record_step(inputs), int(round(0.01 / inputs.dt))) if rec_every is None else rec_every
    jobs = []
    for ch in changes:
        bad = sorted(set().union(*(set(ch.get(axle, {})) for axle in AXLES)) & TARGET_FIELDS)
        if bad:
            raise ValueError(f"variants may not change {', '.join(bad)} (the target angles depend on them)")
        new = tuple(dataclasses.replace(a, **ch.get(axle, {})) for a, axle in zip(acts, AXLES))
        mats = step_matrices(new, body, drive.control_dt)
        P = parameter_table(cfg, drive, new)
        jobs.append((drive, new, body, mats, P, a_ctrl, phi_t, theta_ref, use))
    scens = [scenario(inputs, j, passive, reduction, step) for j in jobs]
    outs = batch.run(scens, use, channels, threads=workers, progress=progress)
    return [collect(cfg, inputs, j, passive, reduction, step, o, channels) for j, o in zip(jobs, outs)]
