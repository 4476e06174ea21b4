"""Model checks for the requirement sheet: one shared batch for both axles, same figures as the
stand-alone scenarios."""

from __future__ import annotations

import math

import numpy as np
import pytest

from asc_sizing.checks import relations
from asc_sizing.checks.batch import evaluate
from asc_sizing.checks.registry import CHECKS
from asc_sizing.model import ActuatorParams, simulate_hold, simulate_step, sine_sweep
from asc_sizing.model.batch import config_model_results
from asc_sizing.schema.loader import load_config


@pytest.fixture(scope="module")
def cfg():
    return load_config(None)[0]


def test_checks_ids_levels_and_verdicts(cfg):
    res = evaluate(cfg, info=True)
    checks = {c.id: c for c in res.axle_checks("front") if CHECKS[c.id].source == "model"}
    assert list(checks) == ["torque_rate_model", "torque_model", "response_45deg", "holding_current_ratio"]
    for cid in ("torque_rate_model", "torque_model"):
        assert CHECKS[cid].level == "required" and bool(checks[cid].passed[0])
    assert checks["torque_rate_model"].limit[0] == 1400.0 and checks["torque_model"].limit[0] == 585.0
    for cid in ("response_45deg", "holding_current_ratio"):
        assert CHECKS[cid].level == "info" and checks[cid].passed is None
    assert checks["response_45deg"].unit == "Hz" and 1.0 < checks["response_45deg"].value[0] < 5.0
    # a requirement above the model's figure fails the check (the same function, a higher limit)
    rate, torque = checks["torque_rate_model"], checks["torque_model"]
    assert not relations.torque_rate_model(rate.value, 1600.0, 17.0).passed[0]
    assert not relations.torque_model(torque.value, 950.0, 17.5, True, 876.0).passed[0]
    # whether the model ended at the current limit is a term of the row, 1 or 0
    for limited in (True, False):
        flag = relations.torque_model(torque.value, 950.0, 17.5, limited, 876.0).term("at_current_limit")
        assert flag.tolist() == [float(limited)]
    assert relations.torque_rate_model(rate.value, rate.value, 17.0).passed[0]  # equal passes (>=)


def test_shared_batch_matches_the_stand_alone_scenarios(cfg):
    res = config_model_results(cfg)
    assert res.axles == ("front", "rear")
    na = len(res.axles)
    for j, axle in enumerate(res.axles):
        # the stand-alone scenarios with the batch's own steps: the same numbers to rounding (the
        # batch rows see the same arithmetic; measured differences 0 and 2e-12 N*m)
        p = ActuatorParams.from_config(cfg, axle)
        dt_test, dt_supply = res.step_dt[j], res.step_dt[na + j]
        step_test = simulate_step(p, p.V_test, duration=res.n_steps * dt_test, dt=dt_test, record=False)
        step_supply = simulate_step(p, p.V, duration=res.n_steps * dt_supply, dt=dt_supply, record=False)
        assert res.torque_rate[j] == pytest.approx(step_test.torque_rate_max, rel=1e-12)
        assert res.torque[j] == pytest.approx(step_supply.torque_final, rel=1e-12)
        hold = simulate_hold(p, include_return=False, record=False, dt=res.hold_dt)
        assert res.holding_current_ratio[j] == pytest.approx(hold.holding_current_ratio, rel=1e-12)
        # with their own default steps the stand-alone runs differ by the step-size error: 0.26 %
        # on the torque rate and 0.52 % on the holding-current ratio (docs/simulate.md)
    sweep = sine_sweep(ActuatorParams.stack([ActuatorParams.from_config(cfg, a) for a in res.axles]))
    np.testing.assert_allclose(res.phase_45deg_frequency, sweep.phase_45deg_frequency, rtol=1e-9)


def test_rear_actuator_of_the_reference_config(cfg):
    """The rear bar (18 N*m/deg) with the front's motor and gear: the torque rate at 17 V is bounded
    by the no-load speed against the softer bar, k_out*V/(n*K_e)."""
    p = ActuatorParams.from_config(cfg, "rear")
    res = config_model_results(cfg)
    bound = p.k_out * p.V_test / (p.n * p.K_e)
    assert 0.95 * bound < res.torque_rate[1] < bound
    assert math.isfinite(res.phase_45deg_frequency[1])


def test_requirement_boundaries_are_inclusive():
    """A requirement met exactly passes: ">=" and "within" include the boundary. The numbers are
    exact in binary: n*(eta_p*K_t*I_max - tau_b) = 100*(0.5*0.25*8 - 0) = 100 N*m against 100 N*m,
    and a derived stiffness equal to the specified one with no tolerance at all."""
    at_limit = relations.torque_at_current_limit(100.0, 100.0, 0.5, 0.25, 8.0, 0.0)
    assert at_limit.value[0] == 100.0 and bool(at_limit.passed[0])
    assert not relations.torque_at_current_limit(100.0, 100.0, 0.5, 0.25, 8.0, 0.001).passed[0]
    same = relations.total_stiffness_consistency(0.8, 0.8, 0.0)
    assert bool(same.passed[0])
    assert not relations.total_stiffness_consistency(0.8, 0.81, 0.0).passed[0]


def test_peak_search_grids_cover_the_ranges_without_repeats(cfg):
    """The peak-torque search runs over 0-5.5 m/s^2 in steps of 0.01 m/s^2 with the target point
    5 m/s^2 in it, and over beta 0.5-0.7 (21 points, the table's 0.52, 0.6, 0.7 in it): ascending,
    each value once, no gap wider than the step."""
    from asc_sizing.checks.chain import search_grids

    mu, beta = search_grids(cfg)
    for grid, lo, hi, step, points in ((mu, 0.0, 5.5, 0.01, (5.0,)), (beta, 0.5, 0.7, 0.01, (0.52, 0.6, 0.7))):
        assert (grid[0], grid[-1]) == (lo, pytest.approx(hi, abs=1e-12))
        assert np.all(np.diff(grid) > 0)
        assert np.diff(grid).max() <= step * (1 + 1e-9)
        assert all(p in grid for p in points)
        assert grid.size >= round((hi - lo) / step) + 1
