"""Magnet field of a surface-magnet rotor and the slotting corrections used by the motor study.

The rotor is a hollow steel shaft (infinitely permeable, radius ``R_r``) carrying radially
magnetized arc magnets up to radius ``R_m``; a smooth, infinitely permeable stator bore sits at
``R_s``. Each spatial harmonic of the magnetization gives a scalar potential that solves the 2-D
Laplace/Poisson equation in polar coordinates exactly (magnet layer and air gap, four boundary
conditions). Slotting enters the sizing through Carter's coefficient and the cogging model
through a relative air-gap permeance.

Angles are mechanical; ``p`` is the number of pole pairs, so harmonic ``nu`` of the pole
pattern has mechanical order ``k = nu*p``.
"""

from __future__ import annotations

import math

import numpy as np

MU_0 = 4e-7 * math.pi  # magnetic constant [H/m]


def magnetization_harmonics(B_r, alpha_p, nu):
    """Harmonic amplitudes of the radial magnetization of alternating arc magnets.

    The magnetization is ``+M`` over ``alpha_p`` of every north pole pitch, ``-M`` over the same
    share of every south pole pitch and zero between, with ``M = B_r/mu_0``. Its Fourier series in
    the electrical angle ``theta_e`` (origin on a north-pole centre) has odd terms only::

        M(theta_e) = sum_nu M_nu cos(nu*theta_e),   M_nu = 4 M / (nu pi) * sin(nu pi alpha_p / 2)

    Parameters
    ----------
    B_r : float
        Magnet remanence [T]
    alpha_p : float or array
        Magnet arc over pole pitch [-]
    nu : int or array
        Odd harmonic order(s) [-]

    Returns
    -------
    M_nu : float or array
        Amplitude(s) [A/m]
    """
    nu = np.asarray(nu, dtype=float)
    return 4.0 * B_r / (MU_0 * math.pi * nu) * np.sin(nu * math.pi * np.asarray(alpha_p) / 2.0)


def radial_field_factor(k, R_r, R_m, R_s, mu_r, r):
    """Radial flux density of one magnetization harmonic, per unit magnetization, ``B_r/(mu_0 M_k)``.

    Exact 2-D solution for a radially magnetized layer between an iron rotor surface (``R_r``)
    and a smooth iron stator bore (``R_s``). With ``rho = r/R_m`` the scalar potential is
    ``phi = M_k R_m f(rho) cos(k theta)``, ``f = a1 rho^k + b1 rho^-k + gamma rho`` in the magnet
    (``gamma = 1/(mu_r (1 - k^2))``, the particular solution of ``laplace(phi) = M_r/(mu_r r)``)
    and ``f = a2 rho^k + b2 rho^-k`` in the gap. Boundary conditions: ``phi = 0`` on both iron
    surfaces; ``phi`` and ``B_r`` continuous at ``R_m``. The 4x4 system is solved in closed form.

    Parameters
    ----------
    k : int or array
        Mechanical harmonic order ``nu*p`` (>= 2) [-]
    R_r : float
        Rotor iron (hollow shaft outer) radius [m]
    R_m : float
        Magnet outer radius [m]
    R_s : float
        Stator bore radius [m] (> R_m)
    mu_r : float
        Magnet recoil permeability [-]
    r : float or array
        Radius where the field is wanted, ``R_r <= r <= R_s`` [m]

    Returns
    -------
    float or array
        ``B_r(r)/(mu_0 M_k)`` [-], broadcast over ``k`` and ``r``
    """
    k = np.asarray(k, dtype=float)
    rho = np.asarray(r, dtype=float) / R_m
    c = _field_coefficients(k, R_r / R_m, R_s / R_m, mu_r)
    return np.where(rho >= 1.0, _gap_factor(k, c, rho), _magnet_factor(k, c, mu_r, rho))


def _field_coefficients(k, rho_r, rho_s, mu_r):
    """``(a1, b1, c, inv_s, gamma)`` of :func:`radial_field_factor`.

    The gap solution is written ``f = c (rho^(k-1) / s + rho^(-k-1))`` with ``s = rho_s^(2k)`` so
    that high harmonics neither overflow nor cancel. Plain arithmetic: takes floats (the fast
    scalar path of the sizing loop) or numpy arrays alike.
    """
    gamma = 1.0 / (mu_r * (1.0 - k * k))
    q = rho_r ** (2.0 * k)
    inv_s = rho_s ** (-2.0 * k)
    e = gamma * rho_r ** (k + 1.0)
    rhs1 = e - gamma
    rhs2 = mu_r * gamma - 1.0 + mu_r * k * e
    den = k * ((1.0 - q) * (1.0 + inv_s) + (1.0 - inv_s) * mu_r * (1.0 + q))
    a1 = (rhs1 * k * (1.0 + inv_s) + (inv_s - 1.0) * rhs2) / den
    c = -k * ((1.0 - q) * rhs2 + mu_r * k * (1.0 + q) * rhs1) / den
    b1 = -e - q * a1
    return a1, b1, c, inv_s, gamma


def _gap_factor(k, coef, rho):
    a1, b1, c, inv_s, gamma = coef
    return c * (rho ** (k - 1.0) * inv_s + rho ** (-k - 1.0))


def _magnet_factor(k, coef, mu_r, rho):
    a1, b1, c, inv_s, gamma = coef
    return 1.0 - mu_r * (k * a1 * rho ** (k - 1.0) - k * b1 * rho ** (-k - 1.0) + gamma)


def radial_field_harmonics(B_r, mu_r, alpha_p, p, R_r, R_m, R_s, r, n_harmonics=25):
    """Odd harmonics of the no-load radial flux density of the rotor at radius ``r``.

    ``B_r(r, theta) = sum_nu b_nu(r) cos(nu p theta)`` with ``b_nu = mu_0 M_nu * factor`` from
    :func:`magnetization_harmonics` and :func:`radial_field_factor`.

    Parameters
    ----------
    B_r : float
        Remanence [T]
    mu_r : float
        Recoil permeability [-]
    alpha_p : float
        Magnet arc over pole pitch [-]
    p : int
        Pole pairs [-]
    R_r : float
        Rotor iron, magnet outer and stator bore radii [m]
    R_m : float
        Rotor iron, magnet outer and stator bore radii [m]
    R_s : float
        Rotor iron, magnet outer and stator bore radii [m]
    r : float or array
        Radius (radii) [m]
    n_harmonics : int
        Number of odd harmonics kept (nu = 1, 3, ..., 2 n - 1)

    Returns
    -------
    nu : array of int, shape (n,)
        Harmonic orders [-]
    b : array, shape (n,) or (n, len(r))
        Amplitudes [T]
    """
    nu = np.arange(1, 2 * n_harmonics, 2)
    M = magnetization_harmonics(B_r, alpha_p, nu)
    r = np.asarray(r, dtype=float)
    k = (nu * p).astype(float)
    if r.ndim:
        return nu, MU_0 * M[:, None] * radial_field_factor(k[:, None], R_r, R_m, R_s, mu_r, r[None, :])
    return nu, MU_0 * M * radial_field_factor(k, R_r, R_m, R_s, mu_r, r)


def carter_coefficient(tau_s, b_0, g):
    """Carter's coefficient of a slotted bore, ``k_C = tau_s / (tau_s - kappa g)``.

    ``kappa = (4/pi) [u atan(u) - ln sqrt(1 + u^2)]`` with ``u = b_0/(2 g)`` (Carter 1901, flux
    lines in the slot opening mapped conformally). For a surface-magnet rotor ``g`` is the
    magnetic gap, the air gap plus the magnet thickness over its recoil permeability.

    Parameters
    ----------
    tau_s : float
        Slot pitch at the bore [m]
    b_0 : float
        Slot opening [m]
    g : float
        Magnetic gap [m]

    Returns
    -------
    k_C : float
        [-] (>= 1)
    """
    u = b_0 / (2.0 * g)
    kappa = 4.0 / math.pi * (u * math.atan(u) - 0.5 * math.log1p(u * u))
    return tau_s / (tau_s - kappa * g)


def relative_permeance(theta, N_s, b_0, R_s, g_m):
    """Relative air-gap permeance of the slotted stator against a smooth one, ``lambda(theta)``.

    Teeth are centred on ``theta = j 2 pi/N_s``, slot openings of width ``b_0`` half-way between.
    Under a tooth ``lambda = 1``. Over a slot opening the flux is taken to cross the magnetic gap
    ``g_m`` radially and then to reach the nearer tooth flank along a quarter circle of radius
    ``x`` (its distance from that flank), so ``lambda = g_m / (g_m + pi x / 2)``.

    Parameters
    ----------
    theta : array
        Mechanical angle [rad]
    N_s : int
        Number of slots [-]
    b_0 : float
        Slot opening [m]
    R_s : float
        Stator bore radius [m]
    g_m : float
        Magnetic gap, air gap + magnet thickness / mu_r [m]

    Returns
    -------
    lambda : array
        [-], between 0 and 1
    """
    theta = np.asarray(theta, dtype=float)
    tau = 2.0 * math.pi / N_s
    # arc distance from the nearest slot-opening centre
    d = R_s * np.abs((theta - 0.5 * tau) - tau * np.round((theta - 0.5 * tau) / tau))
    x = 0.5 * b_0 - d  # distance from the nearer flank, positive inside the opening
    return np.where(x > 0.0, g_m / (g_m + 0.5 * math.pi * np.maximum(x, 0.0)), 1.0)
