"""The required checks at the operating-temperature corners.

With ``operating_temperature: [T_min, T_max]`` every required check of both axles is evaluated
at ``T_min``, at the reference temperature and at ``T_max`` in one batch
(:func:`asc_sizing.checks.batch.evaluate`). The motor and gear data at a temperature ``T``
[degC] are (``T_ref`` the reference temperature of the spec's values):

* winding resistance ``R(T) = R (1 + alpha_R (T - T_ref))``, copper ``alpha_R = 0.393 %/K``
  (the harness and driver resistance outside the motor is held);
* torque and back-EMF constant ``K(T) = K (1 + alpha_K (T - T_ref))``, NdFeB remanence
  ``alpha_K = -0.1 %/K`` (an unset ``emf_constant`` keeps following ``K_t``);
* gear efficiencies ``eta_p_cold``/``eta_n_cold`` at ``T_min`` (required when ``T_min`` lies
  below the reference: no default is conservative, see
  :func:`asc_sizing.schema.consistency.missing_cold_efficiencies`), the spec's values at and
  above the reference.

The sheet shows, per check that changes with temperature, the corner with the smallest margin
(:mod:`asc_sizing.sheet.temperature`); the hints of a failing corner start from its values.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from asc_sizing.checks.batch import evaluate
from asc_sizing.checks.terms import BatchResult
from asc_sizing.schema.consistency import cold_efficiency_message


def resistance_at(R, T, T_ref, alpha_R):
    """Copper winding resistance at temperature ``T``: ``R (1 + alpha_R (T - T_ref))``.

    Parameters
    ----------
    R : float or array
        Resistance at ``T_ref`` [ohm].
    T : float or array
        Temperature [degC].
    T_ref : float
        Reference temperature of ``R`` [degC].
    alpha_R : float
        Temperature coefficient of the resistance [1/K] (copper 0.00393).

    Returns
    -------
    float or array
        Resistance at ``T`` [ohm].
    """
    return R * (1.0 + alpha_R * (T - T_ref))


def torque_constant_at(K, T, T_ref, alpha_K):
    """Torque (or back-EMF) constant at temperature ``T``: ``K (1 + alpha_K (T - T_ref))``;
    the magnet remanence, and with it the flux linkage, falls as the magnets warm.

    Parameters
    ----------
    K : float or array
        Constant at ``T_ref`` [N*m/A or V*s/rad].
    T : float or array
        Temperature [degC].
    T_ref : float
        Reference temperature of ``K`` [degC].
    alpha_K : float
        Temperature coefficient [1/K] (NdFeB about -0.001).

    Returns
    -------
    float or array
        The constant at ``T``, in the unit of ``K``.
    """
    return K * (1.0 + alpha_K * (T - T_ref))


def corners(cfg) -> tuple[float, ...]:
    """The temperatures judged: min, reference, max (ascending, distinct) [degC]."""
    lo, hi = cfg.operating_temperature
    return tuple(sorted({float(lo), float(cfg.temperature.reference), float(hi)}))


def corner_values(cfg, T: float) -> dict[str, float]:
    """The spec values (dotted path -> SI) of both actuators at temperature ``T`` [degC]."""
    t = cfg.temperature
    T_min = cfg.operating_temperature[0]
    out = {}
    for axle in cfg.axles:
        act = cfg.actuator(axle)
        p = f"actuators.{axle}"
        out[f"{p}.motor.resistance"] = resistance_at(act.motor.resistance, T, t.reference, t.resistance_coefficient)
        out[f"{p}.motor.torque_constant"] = torque_constant_at(
            act.motor.torque_constant, T, t.reference, t.torque_constant_coefficient
        )
        if act.motor.emf_constant is not None:
            out[f"{p}.motor.emf_constant"] = torque_constant_at(
                act.motor.emf_constant, T, t.reference, t.torque_constant_coefficient
            )
        cold = T <= T_min and T < t.reference
        g = act.gear
        if cold and (g.eta_p_cold is None or g.eta_n_cold is None):
            # the loader refuses such a spec (schema.consistency); a spec built in code lands here
            raise ValueError(f"{p}.gear: {cold_efficiency_message(T_min, t.reference)}")
        out[f"{p}.gear.eta_p"] = g.eta_p_cold if cold else g.eta_p
        out[f"{p}.gear.eta_n"] = g.eta_n_cold if cold else g.eta_n
    return out


@dataclass(frozen=True)
class CornerResult:
    temperatures: tuple[float, ...]  # [degC]
    values: tuple[dict[str, float], ...]  # the spec values at each corner
    batch: BatchResult

    def worst(self, axle: str, cid: str) -> int:
        """Index of the corner with the smallest relative margin of the check."""
        return int(np.argmin(self.batch.check(axle, cid).relative_margin))


def evaluate_corners(cfg) -> CornerResult:
    """Every required check of both axles at each temperature corner, one batch."""
    temps = corners(cfg)
    vals = tuple(corner_values(cfg, T) for T in temps)
    var = {path: np.array([v[path] for v in vals]) for path in vals[0]}
    return CornerResult(temps, vals, evaluate(cfg, var, n=len(temps)))
