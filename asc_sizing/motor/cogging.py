"""Cogging torque against magnet arc (Sec. 2.2.2 b, Fig. 13): the energy method in Fourier form.

The field energy of the air gap is ``W(alpha) = L/(2 mu_0) * integral of lambda(theta)^2 *
E(theta - alpha) dtheta`` with

* ``E(theta) = integral from R_m to R_s of B_r(r, theta)^2 r dr``, the slotless magnet field of
  :mod:`asc_sizing.motor.field` squared and summed over the gap (it turns with the rotor), and
* ``lambda(theta)``, the relative permeance of the slotted bore (:func:`field.relative_permeance`),
  which carries the slot-opening correction.

Writing both as cosine series, only orders common to the slot pattern (multiples of ``N_s``) and
to the squared pole pattern (multiples of ``P``), i.e. multiples of ``N_L = LCM(N_s, P)``, survive:

    T(alpha) = -dW/dalpha = pi L / (2 mu_0) * sum_j m_j Lambda_mj E_mj sin(m_j alpha),  m_j = j N_L

``E_m`` is integrated over the gap in closed form (each harmonic is a sum of powers of ``r``), so
the series is exact for the model. The magnet arc enters only through the magnetization
harmonics; the fundamental cogging term vanishes where ``E_NL(alpha_p) = 0``, the model's own
analytic condition for least cogging (:func:`arc_condition`). The search of
:func:`optimal_magnet_arc` minimises the peak of the whole series instead.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np

from asc_sizing.motor import field, winding

N_COGGING_HARMONICS = 48  # cogging orders j N_L kept, j = 1..48 (peak within 0.3 % of 96 orders)
MAX_FIELD_HARMONICS = 400  # odd field harmonics kept at most (nu <= 799)
_PERIOD_POINTS = 720  # rotor positions per cogging period for the peak
_PERMEANCE_NODES = 64  # Gauss-Legendre nodes over half a slot opening


@dataclass(frozen=True)
class CoggingGeometry:
    """What the cogging model needs of a motor. Lengths [m], ``B_r`` [T]."""

    N_s: int  # slots
    P: int  # magnet poles
    R_r: float  # hollow-shaft (magnet seat) radius
    R_m: float  # magnet outer radius
    R_s: float  # stator bore radius
    L: float  # stack length
    B_r: float  # remanence
    mu_r: float  # recoil permeability
    b_0: float  # slot opening

    @property
    def p(self) -> int:
        return self.P // 2

    @property
    def N_L(self) -> int:
        return winding.cogging_periods(self.N_s, self.P)

    @property
    def g_m(self) -> float:
        """Magnetic gap: air gap plus magnet thickness over recoil permeability [m]."""
        return (self.R_s - self.R_m) + (self.R_m - self.R_r) / self.mu_r

    def orders(self, n: int = N_COGGING_HARMONICS) -> np.ndarray:
        return self.N_L * np.arange(1, n + 1)


def permeance_harmonics(m, N_s, b_0, R_s, g_m):
    """Cosine coefficients ``Lambda_m`` of the squared relative permeance ``lambda(theta)^2``.

    Origin on a tooth centre. Only the slot openings differ from 1, and every opening is the same,
    so for ``m`` a multiple of ``N_s`` (``m = q N_s``)::

        Lambda_m = (-1)^q (2 N_s / pi) * integral_0^(beta/2) (lambda(u)^2 - 1) cos(m u) du

    with ``beta = b_0 / R_s`` the opening angle and ``u`` measured from the opening centre
    (Gauss-Legendre quadrature; the integrand is smooth there).

    Parameters
    ----------
    m : array of int
        Orders, multiples of ``N_s`` [-]
    N_s : int
        Slots [-]
    b_0 : float
        Slot opening [m]
    R_s : float
        Bore radius [m]
    g_m : float
        Magnetic gap [m]

    Returns
    -------
    Lambda_m : array
        [-]
    """
    m = np.asarray(m)
    if np.any(m % N_s):
        raise ValueError("permeance harmonics are only defined here for multiples of the slot number")
    half = 0.5 * b_0 / R_s
    x, w = np.polynomial.legendre.leggauss(_PERMEANCE_NODES)
    u = 0.5 * half * (x + 1.0)
    w = 0.5 * half * w
    lam = g_m / (g_m + 0.5 * math.pi * (0.5 * b_0 - R_s * u))
    integral = (np.cos(np.outer(m, u)) * (lam**2 - 1.0)) @ w
    return np.where((m // N_s) % 2, -1.0, 1.0) * 2.0 * N_s / math.pi * integral


def _field_harmonic_count(geom: CoggingGeometry) -> int:
    """Odd harmonics to keep: all up to MAX_FIELD_HARMONICS whose gap factors stay in range."""
    lr = math.log(geom.R_s / geom.R_m)
    k_cap = 300.0 / lr  # keeps rho_s^(2k) below e^600
    return max(1, min(MAX_FIELD_HARMONICS, int((k_cap / geom.p + 1) // 2)))


def _power_integral(n, lr):
    """``integral_1^rho_s rho^n drho`` with ``lr = ln rho_s``, stable for large ``|n|``."""
    n1 = n + 1.0
    safe = np.where(n1 == 0.0, 1.0, n1)
    return np.where(n1 == 0.0, lr, np.expm1(n1 * lr) / safe)


def energy_harmonics(alpha_p, geom: CoggingGeometry, m, n_harmonics: int | None = None):
    """Cosine coefficients ``E_m`` of ``E(theta) = integral_R_m^R_s B_r(r, theta)^2 r dr``.

    With ``B_r = sum_nu b_nu(r) cos(nu p theta)``, the coefficient of ``cos(n p theta)`` in ``B_r^2``
    is ``1/2 sum_{nu+mu=n} b_nu b_mu + sum_{nu-mu=n} b_nu b_mu``; each product is a sum of four
    powers of ``r``, integrated exactly.

    Parameters
    ----------
    alpha_p : float or array
        Magnet arc over pole pitch [-]
    geom : CoggingGeometry
    m : array of int
        Mechanical orders, multiples of ``P`` [-]
    n_harmonics : int, optional
        Odd field harmonics kept (default: as many as stay finite, <= 400)

    Returns
    -------
    E_m : array
        [T^2*m^2], shape ``alpha_p.shape + m.shape``
    """
    if n_harmonics is None:
        n_harmonics = _field_harmonic_count(geom)
    m = tuple(int(x) for x in np.atleast_1d(m))
    I, J, g, starts = _energy_kernel(geom, m, n_harmonics)
    alpha_p = np.asarray(alpha_p, dtype=float)
    nu = np.arange(1, 2 * n_harmonics, 2)
    beta = field.MU_0 * field.magnetization_harmonics(geom.B_r, alpha_p[..., None], nu)
    return np.add.reduceat(beta[..., I] * beta[..., J] * g, starts, axis=-1)


@functools.lru_cache(maxsize=16)
def _energy_kernel(geom: CoggingGeometry, m: tuple[int, ...], n_harmonics: int):
    """The arc-independent part of :func:`energy_harmonics`: for every order, the index pairs
    ``(I, J)`` into the odd harmonics and their weighted radial integrals ``g`` [m^2]; ``starts``
    marks where each order's pairs begin."""
    nu = np.arange(1, 2 * n_harmonics, 2)
    k = (nu * geom.p).astype(float)
    c = field._field_coefficients(k, geom.R_r / geom.R_m, geom.R_s / geom.R_m, geom.mu_r)[2]
    lr = math.log(geom.R_s / geom.R_m)
    idx = np.arange(nu.size)
    I_all, J_all, g_all, starts = [], [], [], []
    count = 0
    for mj in m:
        if mj % geom.P:
            raise ValueError(f"order {mj} is not a multiple of the pole number {geom.P}")
        n = mj // geom.p  # electrical order, even
        # pairs (i, j) of indices into nu with nu_i + nu_j = n (weight 1/2) or nu_i - nu_j = n (weight 1)
        j_sum = (n - nu - 1) // 2
        ok_s = (j_sum >= 0) & (j_sum < nu.size)
        j_dif = (nu - n - 1) // 2
        ok_d = (j_dif >= 0) & (j_dif < nu.size)
        I = np.concatenate([idx[ok_s], idx[ok_d]])
        J = np.concatenate([j_sum[ok_s], j_dif[ok_d]])
        wgt = np.concatenate([np.full(int(ok_s.sum()), 0.5), np.ones(int(ok_d.sum()))])
        ki, kj = k[I], k[J]
        # (rho^(a-1)/s_a + rho^(-a-1)) (rho^(b-1)/s_b + rho^(-b-1)) rho, integrated over [1, rho_s]
        radial = (
            np.exp(-2.0 * (ki + kj) * lr) * _power_integral(ki + kj - 1.0, lr)
            + np.exp(-2.0 * ki * lr) * _power_integral(ki - kj - 1.0, lr)
            + np.exp(-2.0 * kj * lr) * _power_integral(kj - ki - 1.0, lr)
            + _power_integral(-ki - kj - 1.0, lr)
        )
        if I.size == 0:  # no pair reaches this order with the harmonics kept: a zero term
            I, J, radial, wgt = np.array([0]), np.array([0]), np.array([0.0]), np.array([0.0])
        starts.append(count)
        count += I.size
        I_all.append(I)
        J_all.append(J)
        g_all.append(wgt * c[I] * c[J] * radial * geom.R_m**2)
    return np.concatenate(I_all), np.concatenate(J_all), np.concatenate(g_all), np.array(starts)


def cogging_torque(
    alpha, alpha_p, geom: CoggingGeometry, n_cogging: int = N_COGGING_HARMONICS, n_harmonics: int | None = None
):
    """Cogging torque at rotor angle ``alpha`` for magnet arc ratio ``alpha_p``.

    ``T(alpha) = pi L/(2 mu_0) sum_j m_j Lambda_mj E_mj sin(m_j alpha)``, ``m_j = j LCM(N_s, P)``;
    ``alpha = 0`` puts a magnet centre on a tooth centre.

    Parameters
    ----------
    alpha : float or array
        Rotor angle [rad]
    alpha_p : float
        Magnet arc over pole pitch [-]
    geom : CoggingGeometry
    n_cogging : int
        Cogging orders kept [-]
    n_harmonics : int, optional
        Odd field harmonics kept (see :func:`energy_harmonics`)

    Returns
    -------
    T : float or array
        Cogging torque on the rotor [N*m]
    """
    amp = cogging_amplitudes(alpha_p, geom, n_cogging, n_harmonics)
    m = geom.orders(n_cogging)
    return np.sin(np.multiply.outer(np.asarray(alpha, dtype=float), m)) @ amp


def cogging_amplitudes(
    alpha_p, geom: CoggingGeometry, n_cogging: int = N_COGGING_HARMONICS, n_harmonics: int | None = None
):
    """Sine amplitudes ``pi L/(2 mu_0) m Lambda_m E_m`` of the cogging series [N*m], one per order
    ``j LCM(N_s, P)``; shape ``alpha_p.shape + (n_cogging,)``."""
    m = geom.orders(n_cogging)
    E = energy_harmonics(alpha_p, geom, m, n_harmonics)
    return math.pi * geom.L / (2.0 * field.MU_0) * m * _permeance(geom, n_cogging) * E


@functools.lru_cache(maxsize=4)
def _sine_basis(n_cogging: int) -> np.ndarray:
    """``sin(j x)`` of the orders ``j = 1..n_cogging`` at the rotor positions of half a cogging
    period (half a period suffices: the series is odd), read-only."""
    x = np.linspace(0.0, math.pi, _PERIOD_POINTS, endpoint=False)
    basis = np.sin(np.outer(np.arange(1, n_cogging + 1), x))
    basis.flags.writeable = False
    return basis


@functools.lru_cache(maxsize=16)
def _permeance(geom: CoggingGeometry, n_cogging: int) -> np.ndarray:
    """:func:`permeance_harmonics` of the cogging orders of ``geom`` (they do not depend on the
    magnet arc: a search over the arc computes them once), read-only."""
    Lam = permeance_harmonics(geom.orders(n_cogging), geom.N_s, geom.b_0, geom.R_s, geom.g_m)
    Lam.flags.writeable = False
    return Lam


def peak_cogging_torque(alpha_p, geom: CoggingGeometry, n_cogging: int = N_COGGING_HARMONICS):
    """Peak of ``|T(alpha)|`` over a cogging period, for one or many arc ratios.

    Parameters
    ----------
    alpha_p : float or array
        Magnet arc over pole pitch [-]
    geom : CoggingGeometry
        Slots, poles and radii of the motor.
    n_cogging : int
        Cogging orders kept [-].

    Returns
    -------
    T_peak : float or array
        Peak cogging torque [N*m]
    """
    amp = cogging_amplitudes(alpha_p, geom, n_cogging)
    peak = np.max(np.abs(amp @ _sine_basis(n_cogging)), axis=-1)
    return float(peak) if np.ndim(peak) == 0 else peak


def arc_condition(alpha_p, geom: CoggingGeometry):
    """The model's analytic least-cogging condition: ``E_NL(alpha_p)``, zero where the fundamental
    cogging order cancels.

    Parameters
    ----------
    alpha_p : float or array
        Magnet arc over pole pitch [-]
    geom : CoggingGeometry

    Returns
    -------
    E_NL : float or array
        [T^2*m^2]
    """
    E = energy_harmonics(alpha_p, geom, np.array([geom.N_L]))[..., 0]
    return float(E) if np.ndim(E) == 0 else E


def arc_condition_roots(geom: CoggingGeometry, lo: float, hi: float, n_scan: int = 200) -> list[float]:
    """Every ``alpha_p`` in ``[lo, hi]`` where :func:`arc_condition` changes sign (bisection)."""
    a = np.linspace(lo, hi, n_scan + 1)
    f = arc_condition(a, geom)
    roots = []
    for i in np.nonzero(np.sign(f[:-1]) * np.sign(f[1:]) < 0)[0]:
        x0, x1, f0 = a[i], a[i + 1], f[i]
        for _ in range(60):
            xm = 0.5 * (x0 + x1)
            fm = arc_condition(xm, geom)
            if np.sign(fm) == np.sign(f0):
                x0, f0 = xm, fm
            else:
                x1 = xm
        roots.append(0.5 * (x0 + x1))
    return roots


GOLDEN_MAX_STEPS = 200


def optimal_magnet_arc(geom: CoggingGeometry, lo: float, hi: float, n_scan: int = 181) -> tuple[float, float]:
    """Arc ratio in ``[lo, hi]`` of least peak cogging torque: scan, then golden-section search.

    Returns
    -------
    alpha_p : float
        [-]
    T_peak : float
        Peak cogging torque there [N*m]
    """
    a = np.linspace(lo, hi, n_scan)
    T = peak_cogging_torque(a, geom)
    i = int(np.argmin(T))
    x0, x1 = a[max(i - 1, 0)], a[min(i + 1, a.size - 1)]
    r = (math.sqrt(5.0) - 1.0) / 2.0
    c, d = x1 - r * (x1 - x0), x0 + r * (x1 - x0)
    fc, fd = peak_cogging_torque(c, geom), peak_cogging_torque(d, geom)
    # the bracket shrinks by 0.618 a step: 1 -> 1e-9 takes 44 steps; the cap guards a NaN or
    # infinite bracket
    for _ in range(GOLDEN_MAX_STEPS):
        if not x1 - x0 > 1e-9:
            break
        if fc < fd:
            x1, d, fd = d, c, fc
            c = x1 - r * (x1 - x0)
            fc = peak_cogging_torque(c, geom)
        else:
            x0, c, fc = c, d, fd
            d = x0 + r * (x1 - x0)
            fd = peak_cogging_torque(d, geom)
    x = 0.5 * (x0 + x1)
    return x, peak_cogging_torque(x, geom)
