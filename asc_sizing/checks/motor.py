"""The motor the ``motor_fit`` check judges: the smallest N_s = 1.5 P candidate that can be built
for each variant's motor torque (Sec. 2.2.2 a, :mod:`asc_sizing.motor.sizing`).

Every distinct motor torque is sized exactly up to :data:`MOTOR_EXACT_LIMIT` of them per motor
design; above that the smallest housing diameter is interpolated (linear in ``log tau_m``)
between exactly sized nodes spanning the batch, at most :data:`MOTOR_NODE_SPACING` apart in
``log tau_m`` (up to 129 nodes; the error is measured by ``benchmarks/design_bench.py``: below
0.001 mm at that spacing, 0.01 mm with 129 nodes over a 16:1 torque range).
"""

from __future__ import annotations

import math
from functools import lru_cache

import numpy as np

from asc_sizing.gear import motor_torque_for_output
from asc_sizing.motor.sizing import size_candidates

MOTOR_EXACT_LIMIT = 128  # distinct motor torques sized exactly; more are interpolated
MOTOR_NODE_SPACING = 0.01  # largest step of the interpolation nodes in log(tau_m)
MOTOR_NODES = (9, 129)  # fewest and most interpolation nodes


@lru_cache(maxsize=1024)
def candidates(design, tau_m: float) -> tuple:
    """The N_s = 1.5 P candidates sized for the motor torque ``tau_m`` [N*m] whatever the
    packaging allows (:func:`asc_sizing.motor.sizing.size_candidates` without a diameter limit);
    cached, the sheet's row and the batch ask for the same ones.

    Parameters
    ----------
    design : MotorDesignSpec
        The spec's motor design assumptions (hashable, frozen).
    tau_m : float
        Motor torque [N*m].

    Returns
    -------
    tuple of MotorCandidate
    """
    return size_candidates(design, tau_m, math.inf)


def smallest_candidate(design, tau_m: float):
    """The buildable candidate with the smallest stator core (fewer poles on a tie, as
    :func:`asc_sizing.motor.sizing.select_candidate`), or None when none can be built.

    Parameters
    ----------
    design : MotorDesignSpec
        The spec's motor design assumptions.
    tau_m : float
        Motor torque [N*m].

    Returns
    -------
    MotorCandidate or None
    """
    built = [c for c in candidates(design, tau_m) if c.feasible]
    return min(built, key=lambda c: (c.core_outer_diameter, c.poles)) if built else None


def min_housing(design, tau_m: float) -> float:
    """Housing diameter [m] of :func:`smallest_candidate` (NaN when no candidate can be built)."""
    c = smallest_candidate(design, tau_m)
    return math.nan if c is None else c.housing_diameter


def motor_housing(designs, group, T_req, n, eta_p, tau_b) -> tuple[np.ndarray, np.ndarray]:
    """Motor torque (Eq. 16 with Table 5) and smallest housing diameter of each variant.

    Parameters
    ----------
    designs : sequence of MotorDesignSpec
        The motor designs, one per group of variants.
    group : ndarray of int
        Each variant's index into ``designs``.
    T_req : ndarray
        Torque requirement [N*m]
    n : ndarray
        Gear ratio [-]
    eta_p : ndarray
        Forward gear efficiency [-]
    tau_b : ndarray
        Gear loss constant [N*m]

    Returns
    -------
    tau_m : ndarray
        Motor torque for the torque requirement [N*m]
    housing : ndarray
        Housing diameter of the smallest buildable candidate [m] (NaN: none)
    """
    tau_m = np.asarray(motor_torque_for_output(T_req, n, eta_p, tau_b), dtype=float)
    out = np.full(tau_m.shape, np.nan)
    for gi in sorted(set(group.tolist())):  # (np.unique without an inverse imports numpy.ma: 6 ms)
        sel = group == gi
        d = designs[gi]
        t = tau_m[sel]
        ok = np.isfinite(t) & (t > 0)
        uniq, inv = np.unique(t[ok], return_inverse=True)
        if uniq.size <= MOTOR_EXACT_LIMIT:
            vals = np.array([min_housing(d, float(x)) for x in uniq])[inv.ravel()]
        else:
            k = int(np.clip(math.ceil(math.log(uniq[-1] / uniq[0]) / MOTOR_NODE_SPACING) + 1, *MOTOR_NODES))
            nodes = np.geomspace(uniq[0], uniq[-1], k)
            h = np.array([min_housing(d, float(x)) for x in nodes])
            vals = np.interp(np.log(t[ok]), np.log(nodes), h)
        res = np.full(t.shape, np.nan)
        res[ok] = vals
        out[sel] = res
    return tau_m, out
