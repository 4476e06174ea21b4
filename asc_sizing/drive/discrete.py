"""Exact zero-order-hold step matrices of the coupled body + two actuators, per gear-mode pair.

State ``x = (i0, w0, q0, i1, w1, q1, phi, phi')`` (0 front, 1 rear): motor current [A], rotor
speed [rad/s], bar torque referred to the motor ``q = tau_f/n`` [N*m] of each actuator, roll
angle [rad] and rate [rad/s]; with compliant tyres also ``(phi_u0, phi_u1)``, the roll of each
axle on its tyres [rad] (10 states). Inputs held over a step ``w = (u0, u1, c0, c1, a_y)``:
drive voltages [V], ``c = s*tau_b`` [N*m], lateral acceleration [m/s^2]. On each gear mode
(stuck, forward branch, reverse branch; Table 5 as in :mod:`asc_sizing.model._integrator`) the
model is linear:

    L*i' = u - R*i - K_e*w                                   (Eqs. 20-25, rotor frame)
    J*w' = K_t*i - D*w - g*(q + c)   turning;  w' = 0 stuck  (Eqs. 26-31; g = 1/eta_p or eta_n)
    q' = kappa*(w + n*phi'/gamma)                            (bar twist: rotor angle/n + phi/gamma)
    I_x*phi'' = W_s*h_s*a_y + (W_s*g*h_s - K_c)*phi - c_phi*phi' - sum(n*q/gamma)    (Eq. 1, RollPlane)

with ``kappa = k_out/n**2``. With compliant tyres (an extension beyond the paper,
:class:`~asc_sizing.drive.vehicle.RollPlane`) each massless axle carries its damper ``c_a``
across the suspension and its tyres ``K_t`` under it, and the lateral force ``Fh*a_y`` at its
roll centre:

    c_a*(phi' - phi_u') = K_t*phi_u - Fh*a_y - K_c*(phi - phi_u) - n*q/gamma   (axle about the ground)
    I_x*phi'' = W_s*h_s*a_y + W_s*g*h_s*phi - sum(K_t*phi_u - Fh*a_y)           (body, Eq. 1')
    q' = kappa*(w + n*(phi' - phi_u')/gamma)                                    (the bar twists with the suspension)

The charge ``Q = integral(i)`` and the rotor turn ``Theta = integral(w)`` of each actuator are
integrated alongside for the energy terms.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from asc_sizing.gear import branch_slopes
from asc_sizing.model import expm, gramian

N_STATE, N_INPUT = 8, 5  # states of the rigid-tyre roll plane, inputs
I_, W_, Q_ = 0, 1, 2  # offsets inside an actuator's block
PHI, DPHI = 6, 7
PHI_U = 8  # row of the front axle's roll with compliant tyres (rear: +1)
CHARGE, TURN = 8, 10  # rigid tyres: rows of the charge and rotor turn of actuator 0 (actuator 1: +1)
U_, C_, AY = 12, 14, 16  # rigid tyres: columns of the inputs in the augmented matrix
STUCK, FORWARD, REVERSE = 0, 1, 2


@dataclass(frozen=True)
class Layout:
    """Rows and columns of the augmented matrix ``(x, Q0, Q1, Theta0, Theta1, w)`` for
    ``n_state`` states (8 with rigid tyres, 10 with compliant ones)."""

    n_state: int

    @property
    def charge(self) -> int:
        return self.n_state

    @property
    def turn(self) -> int:
        return self.n_state + 2

    @property
    def u(self) -> int:
        return self.n_state + 4

    @property
    def c(self) -> int:
        return self.n_state + 6

    @property
    def ay(self) -> int:
        return self.n_state + 8

    @property
    def size(self) -> int:
        return self.n_state + 4 + N_INPUT

    @property
    def state_cols(self) -> list[int]:
        """Columns of ``xi = (x, w)``: the states, then the inputs."""
        return list(range(self.n_state)) + list(range(self.u, self.u + N_INPUT))


@dataclass(frozen=True)
class ActuatorData:
    """One actuator's transient-model data in SI (see :class:`asc_sizing.model.params.ActuatorParams`)."""

    R: float
    L: float
    K_t: float
    K_e: float
    J: float
    D: float
    n: float
    eta_p: float
    eta_n: float
    tau_b: float
    k_out: float
    V: float
    I_max: float
    gamma: float

    @property
    def kappa(self) -> float:
        return self.k_out / self.n**2


def continuous_matrix(acts, body, modes) -> np.ndarray:
    """The augmented matrix ``M`` of ``(x, Q0, Q1, Theta0, Theta1, w)`` for one mode pair:
    ``(17, 17)`` with rigid tyres, ``(19, 19)`` with compliant ones (:class:`Layout`).

    Parameters
    ----------
    acts : (ActuatorData, ActuatorData)
    body : :class:`asc_sizing.drive.vehicle.RollPlane`
    modes : (int, int) STUCK, FORWARD or REVERSE per actuator

    Returns
    -------
    M : ndarray (m, m)
    """
    lay = Layout(body.n_state)
    M = np.zeros((lay.size, lay.size))
    for a, (p, mode) in enumerate(zip(acts, modes)):
        b = 3 * a
        M[b + I_, b + I_] = -p.R / p.L
        M[b + I_, b + W_] = -p.K_e / p.L
        M[b + I_, lay.u + a] = 1.0 / p.L
        if mode != STUCK:
            g_forward, g_reverse = branch_slopes(p.eta_p, p.eta_n)
            g = g_forward if mode == FORWARD else g_reverse
            M[b + W_, b + I_] = p.K_t / p.J
            M[b + W_, b + W_] = -p.D / p.J
            M[b + W_, b + Q_] = -g / p.J
            M[b + W_, lay.c + a] = -g / p.J
        M[b + Q_, b + W_] = p.kappa
        M[lay.charge + a, b + I_] = 1.0
        M[lay.turn + a, b + W_] = 1.0
        if body.K_t is None or body.K_t[a] is None:
            # rigid tyres on this axle: the suspension moment acts on the body directly (Eq. 1)
            M[b + Q_, DPHI] = p.kappa * p.n / p.gamma
            M[DPHI, b + Q_] = -p.n / (p.gamma * body.I_x)
            continue
        # compliant tyres: the suspension deflection rate phi' - phi_u' = r @ xi / c_a
        r = np.zeros(lay.size)
        r[lay.state_cols] = suspension_force_row(body, acts, a)
        M[PHI_U + a] = -r / body.c_axle[a]
        M[PHI_U + a, DPHI] += 1.0
        M[b + Q_] += (p.kappa * p.n / p.gamma / body.c_axle[a]) * r
        M[DPHI, PHI_U + a] = -body.K_t[a] / body.I_x  # the axle's moment on the body, K_t*phi_u - Fh*a_y
        M[DPHI, lay.ay] += body.Fh[a] / body.I_x
    M[PHI, DPHI] = 1.0
    M[DPHI, PHI] += body.M_per_phi / body.I_x  # Eq. (1): the roll moment per unit roll angle
    M[DPHI, DPHI] += -body.c_phi / body.I_x
    M[DPHI, lay.ay] += body.M_per_a_y / body.I_x  # Eq. (1): the roll moment per unit lateral acceleration
    return M


def suspension_force_row(body, acts, a: int) -> np.ndarray:
    """``v`` with ``c_a*(phi' - phi_u') = v @ xi`` for axle ``a`` with compliant tyres, ``xi = (x, w)``:
    ``K_t*phi_u - Fh*a_y - K_c*(phi - phi_u) - n*q/gamma``, the moment in its damper [N*m] (the
    massless axle's balance about the ground).

    Parameters
    ----------
    body : RollPlane
        With compliant tyres on axle ``a`` (``K_t[a]`` [N*m/rad], ``K_c_axle[a]`` [N*m/rad],
        ``Fh[a]`` [kg*m])
    acts : (ActuatorData, ActuatorData)
        For the lever ``n/gamma`` of the bar torque ``q`` [N*m]
    a : int
        0 front, 1 rear

    Returns
    -------
    ndarray (n_state + 5,)
        Coefficients over ``xi`` [N*m per unit of each entry]
    """
    lay = Layout(body.n_state)
    v = np.zeros(lay.n_state + N_INPUT)
    v[PHI_U + a] = body.K_t[a] + body.K_c_axle[a]
    v[PHI] = -body.K_c_axle[a]
    v[3 * a + Q_] = -acts[a].n / acts[a].gamma
    v[lay.n_state + 4] = -body.Fh[a]  # the a_y input
    return v


@dataclass
class StepMatrices:
    """Step matrices ``T`` (9, ns + 4, ns + 5) of the mode pairs (``ns`` states: 8, or 10 with
    compliant tyres) and, for the energy terms, the ``(9, ns + 5, ns + 5)`` generators ``F`` of
    ``xi = (x, w)`` (inputs constant)."""

    T: np.ndarray
    F: np.ndarray
    dt: float
    _W: dict

    def gramian(self, C: np.ndarray) -> np.ndarray:
        """``integral_0^dt xi(t)' C xi(t) dt = xi0' W xi0`` for every mode pair, ``W`` (9, m, m)."""
        key = C.tobytes()
        if key not in self._W:
            self._W[key] = gramian(self.F, C, np.full(9, self.dt))
        return self._W[key]


def step_matrices(acts, body, dt: float) -> StepMatrices:
    """Exact steps of length ``dt`` [s] for the nine gear-mode pairs."""
    lay = Layout(body.n_state)
    cols = lay.state_cols
    Ms = np.stack([continuous_matrix(acts, body, (m0, m1)) for m0 in range(3) for m1 in range(3)])
    E = expm(Ms * dt)
    T = np.ascontiguousarray(E[:, : lay.u, :][:, :, cols])
    F = np.ascontiguousarray(Ms[:, cols, :][:, :, cols])
    return StepMatrices(T=T, F=F, dt=float(dt), _W={})
