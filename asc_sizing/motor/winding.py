"""Tooth-coil windings: slot/pole candidates, winding factor, cogging periods, electrical frequency.

Sec. 2.2.2 a: the winding is fixed by ``N_s = 1.5 x (magnet poles)``. Pole counts here are the
number of magnet poles ``P = 2p``; ``p`` is the number of pole pairs, as in Eqs. (23)-(27).
"""

from __future__ import annotations

import math
from fractions import Fraction


def slots_for_poles(P: int) -> int:
    """Slot number of the paper's winding rule, ``N_s = 1.5 P`` (Sec. 2.2.2 a).

    Parameters
    ----------
    P : int
        Number of magnet poles (2p) [-]

    Returns
    -------
    N_s : int
        Number of stator slots (= teeth = tooth coils) [-]
    """
    if P % 2:
        raise ValueError(f"the number of magnet poles must be even, got {P}")
    return 3 * P // 2


def cogging_periods(N_s: int, P: int) -> int:
    """Cogging-torque periods per mechanical revolution, ``LCM(N_s, P)``.

    The magnet field squared repeats every pole pitch and the slot permeance every slot pitch;
    their product's energy changes with rotor angle only at common harmonics, the multiples of
    the least common multiple.

    Parameters
    ----------
    N_s : int
        Number of slots [-]
    P : int
        Number of magnet poles [-]

    Returns
    -------
    N_L : int
        Cogging periods per revolution [-] (24 for 12 slots / 8 poles)
    """
    return N_s * P // math.gcd(N_s, P)


def electrical_frequency(p: int, omega: float) -> float:
    """Electrical (commutation) frequency of the winding at rotor speed ``omega``.

    Parameters
    ----------
    p : int
        Number of pole pairs [-]
    omega : float
        Rotor angular speed [rad/s]

    Returns
    -------
    f_e : float
        Electrical frequency ``p*omega/(2*pi)`` [Hz]
    """
    return p * omega / (2.0 * math.pi)


# phase belts of 60 electrical degrees: (start angle [deg], phase index, sign); +A -C +B -A +C -B
_BELTS = ((-30, 0, 1), (30, 2, -1), (90, 1, 1), (150, 0, -1), (210, 2, 1), (270, 1, -1))


def tooth_coil_layout(N_s: int, p: int) -> list[tuple[int, int]]:
    """Phase and polarity of the coil on every tooth of a double-layer tooth-coil winding.

    The star of slots: the EMF of the coil on tooth ``i`` lags by ``i*p*360/N_s`` electrical
    degrees; each coil joins the phase whose 60-degree belt holds its phasor (reversed if the
    belt is a negative one). Angles are handled as exact fractions so belt edges are sharp.

    Parameters
    ----------
    N_s : int
        Number of teeth (= coils) [-]
    p : int
        Number of pole pairs [-]

    Returns
    -------
    list of tuple of int
        ``(phase, sign)`` per tooth: phase 0, 1, 2 for A, B, C; sign +1 or -1
    """
    if N_s % 3 or (N_s // math.gcd(N_s, p)) % 3:
        raise ValueError(f"{N_s} slots with {p} pole pairs give no balanced three-phase winding")
    layout = []
    for i in range(N_s):
        angle = Fraction(i * p * 360, N_s) % 360
        if angle >= 330:
            angle -= 360
        for start, phase, sign in reversed(_BELTS):
            if angle >= start:
                layout.append((phase, sign))
                break
    return layout


def winding_factor(N_s: int, p: int) -> float:
    """Fundamental winding factor of a double-layer tooth-coil winding, ``k_w1 = k_p1 * k_d1``.

    Pitch factor of a coil spanning one tooth, ``k_p1 = |sin(p*pi/N_s)|``; distribution factor from
    the vector sum of the phase-A coil EMFs of :func:`tooth_coil_layout`.

    Parameters
    ----------
    N_s : int
        Number of slots [-]
    p : int
        Number of pole pairs [-]

    Returns
    -------
    k_w1 : float
        [-] (sqrt(3)/2 = 0.866 for every N_s = 1.5 x 2p winding; 0.945 for 9/8)
    """
    layout = tooth_coil_layout(N_s, p)
    re = im = 0.0
    n = 0
    for i, (phase, sign) in enumerate(layout):
        if phase:
            continue
        a = 2.0 * math.pi * i * p / N_s
        re += sign * math.cos(a)
        im += sign * math.sin(a)
        n += 1
    k_d = math.hypot(re, im) / n
    k_p = abs(math.sin(p * math.pi / N_s))
    return k_p * k_d
