"""Per-row reference stepper (a test oracle): the integrator's method for one scenario, in plain floats.

:func:`asc_sizing.model._integrator.integrate` advances a whole batch with shared numpy calls and
a good deal of bookkeeping (mode tables, partial gathers, fast paths while every rotor turns the
same way). This module states the same method one row at a time with nothing but the step
coefficients of :class:`~asc_sizing.model._integrator.Discretization`; the tests check that the
batch gives the same numbers bit for bit. It is a specification, not a fast path: about 10 us
per row and step.

One step of a row with state ``(i, omega, q)`` and turning direction ``s`` (0 at rest):

1. at rest, the rotor breaks away when the motor torque ``K_t*i`` leaves the stuck band
   ``[backdrive, push]`` of its resting ``q`` (Table 5 with the loss constant): ``s = +1`` above
   the push threshold, ``s = -1`` below the backdrive threshold;
2. a turning rotor uses the forward branch (motor drives the bar) when ``s*q + tau_b >= 0``,
   else the reverse branch; a resting one the stuck coefficients (current only);
3. the drive voltage is the one that brings the current to the command at the end of the step
   (deadbeat), clipped to ``+/- v_lim``; the step is exact for that held voltage;
4. a rotor whose speed does not keep the sign of ``s`` stops (``omega = 0``, the kinetic energy
   booked as gear loss) and takes the stuck band of its new ``q``.
"""

from __future__ import annotations

import math

import numpy as np

from asc_sizing.gear import stuck_band


def _band(q: float, eta_p: float, eta_n: float, tau_b: float) -> tuple[float, float]:
    """Push and backdrive thresholds at rest (Table 5: :func:`asc_sizing.gear.stuck_band`)."""
    push, back = stuck_band(q, eta_p, eta_n, tau_b)
    return float(push), float(back)


def reference_run(p, disc, i_star, v_lim, state) -> dict[str, np.ndarray]:
    """Step every row of a flat batch on its own.

    Parameters
    ----------
    p : ActuatorParams
        Flat batch (fields of shape (B,) or scalars).
    disc : Discretization
        Its step coefficients (:func:`~asc_sizing.model._integrator.discretize`).
    i_star : ndarray, shape (N, B)
        Current command of every step [A], within ``+/- I_max``.
    v_lim : ndarray, shape (N, B)
        Voltage limit of every step [V].
    state : State
        Initial ``i`` [A], ``omega`` [rad/s], ``q`` [N*m] of every row.

    Returns
    -------
    dict of ndarray
        ``i``, ``omega``, ``q`` of shape (N + 1, B); ``u``, ``direction``, ``forward``,
        ``stick_loss`` of shape (N, B), as in :class:`~asc_sizing.model._integrator.Record`.
    """
    n_steps, nb = i_star.shape
    shape = (nb,)
    K_t = np.broadcast_to(np.asarray(p.K_t, dtype=float), shape)
    J = np.broadcast_to(np.asarray(p.J, dtype=float), shape)
    eta_p = np.broadcast_to(np.asarray(p.eta_p, dtype=float), shape)
    eta_n = np.broadcast_to(np.asarray(p.eta_n, dtype=float), shape)
    tau_b = np.broadcast_to(np.asarray(p.tau_b, dtype=float), shape)
    out = {k: np.empty((n_steps + 1, nb)) for k in ("i", "omega", "q")}
    out.update({k: np.empty((n_steps, nb)) for k in ("u", "direction", "stick_loss")})
    out["forward"] = np.empty((n_steps, nb), dtype=bool)
    for b in range(nb):
        F, R = disc.forward, disc.reverse
        modes = {
            # (C (3x3), Gu (3), Gc (3)): end (i, omega, q) from (i, omega, q), from u, from s*tau_b
            "stuck": (
                [[disc.S[b, 0, 0], 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
                [disc.S[b, 0, 1], 0.0, 0.0],
                [0.0, 0.0, 0.0],
            ),
            "forward": (F.C[:, :, b].tolist(), F.Gu[:, b].tolist(), F.Gc[:, b].tolist()),
            "reverse": (R.C[:, :, b].tolist(), R.Gu[:, b].tolist(), R.Gc[:, b].tolist()),
        }
        tb = float(tau_b[b])
        i, w, q = float(state.i[b]), float(state.omega[b]), float(state.q[b])
        s = math.copysign(1.0, w) if w != 0.0 else 0.0
        push, back = _band(q, float(eta_p[b]), float(eta_n[b]), tb) if s == 0.0 else (math.inf, -math.inf)
        out["i"][0, b], out["omega"][0, b], out["q"][0, b] = i, w, q
        for k in range(n_steps):
            if s == 0.0:  # 1. break-away
                tm = float(K_t[b]) * i
                if tm > push:
                    s = 1.0
                elif tm < back:
                    s = -1.0
            forward = True
            if s == 0.0:  # 2. mode
                C, Gu, Gc = modes["stuck"]
            else:
                d = s * q + tb if tb != 0.0 else s * q
                forward = d >= 0.0
                C, Gu, Gc = modes["forward" if forward else "reverse"]
            x = (i, w, q)
            y = [(C[r][0] * x[0] + C[r][1] * x[1]) + C[r][2] * x[2] for r in range(3)]
            if tb != 0.0:
                c = s * tb
                y = [y[r] + Gc[r] * c for r in range(3)]
            u = (float(i_star[k, b]) - y[0]) / Gu[0]  # 3. deadbeat voltage, clipped
            u = max(min(u, float(v_lim[k, b])), -float(v_lim[k, b]))
            y = [y[r] + Gu[r] * u for r in range(3)]
            keep = s * y[1] > 0.0  # 4. stop when the speed changes sign
            out["u"][k, b] = u
            out["direction"][k, b] = s
            out["forward"][k, b] = forward if s != 0.0 else False
            out["stick_loss"][k, b] = 0.0 if keep or s == 0.0 else 0.5 * float(J[b]) * y[1] * y[1]
            i, w, q = y[0], y[1] * float(keep), y[2]
            if s != 0.0 and not keep:
                s = 0.0
                push, back = _band(q, float(eta_p[b]), float(eta_n[b]), tb)
            out["i"][k + 1, b], out["omega"][k + 1, b], out["q"][k + 1, b] = i, w, q
    return out
