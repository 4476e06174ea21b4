"""Rotor moment of inertia of the hollow surface-magnet rotor (Sec. 2.2.2 a, Table 3)."""

from __future__ import annotations

import math


def tube_inertia(r_i, r_o, L, rho):
    """Moment of inertia of a tube about its axis, ``J = pi rho L (r_o^4 - r_i^4) / 2``.

    Parameters
    ----------
    r_i : float
        Inner radius [m]
    r_o : float
        Outer radius [m]
    L : float
        Length [m]
    rho : float
        Density [kg/m^3]

    Returns
    -------
    J : float
        [kg*m^2]
    """
    return 0.5 * math.pi * rho * L * (r_o**4 - r_i**4)


def rotor_inertia(r_b, R_r, R_m, L, alpha_p, rho_fe, rho_m):
    """Inertia and masses of the active rotor: hollow steel shaft plus arc magnets.

    The shaft is a tube from the free bore ``r_b`` to the magnet seat ``R_r``; the magnets fill
    the share ``alpha_p`` of the ring from ``R_r`` to ``R_m`` (``alpha_p`` = magnet arc over pole
    pitch). Shaft ends, bearings, sensor target and the gear's wave generator are not included.

    Parameters
    ----------
    r_b : float
        Bore radius [m]
    R_r : float
        Shaft outer radius [m]
    R_m : float
        Magnet outer radius [m]
    L : float
        Stack length [m]
    alpha_p : float
        Magnet arc ratio [-]
    rho_fe : float
        Shaft density [kg/m^3]
    rho_m : float
        Magnet density [kg/m^3]

    Returns
    -------
    J : float
        Rotor inertia [kg*m^2]
    m_m : float
        Magnet mass [kg]
    m_fe : float
        Shaft mass [kg]
    """
    J = tube_inertia(r_b, R_r, L, rho_fe) + alpha_p * tube_inertia(R_r, R_m, L, rho_m)
    m_fe = math.pi * rho_fe * L * (R_r**2 - r_b**2)
    m_m = alpha_p * math.pi * rho_m * L * (R_m**2 - R_r**2)
    return J, m_m, m_fe
