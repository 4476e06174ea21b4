"""Identification on long records: the fit on a decimated time grid, and a fit that runs to the
efficiency's bound.

The records are made with the transient model plus noise (``tests/synthetic_bench.py``): they
show that decimation keeps what the full grid finds (consistency), not that the model is right.
"""

from __future__ import annotations

import numpy as np
import pytest
import synthetic_bench as synthetic

from asc_sizing.bench import extract, identify
from asc_sizing.bench.identify import StepRecord, fit_gear_loss_model
from asc_sizing.model import ActuatorParams
from asc_sizing.schema.loader import load_config

TAU_B, ETA_P = 0.5, 0.70


@pytest.fixture(scope="module")
def spec_params() -> ActuatorParams:
    return ActuatorParams.from_config(load_config(None)[0], "front")


def _record(rec, voltage, current_limit=40.0) -> StepRecord:
    t, T, v = rec.channels["time"], rec.channels["torque"], rec.channels["voltage"]
    i0 = extract.step_index(t, T, v)
    off, _, _ = extract.baseline(t, T, i0)
    return StepRecord(t, T, voltage, current_limit, float(t[i0]), off, "long")


@pytest.fixture(scope="module")
def long_record(spec_params):
    """A 17 V step sampled at 30 kHz for 1.5 s: 45,000 samples, fitted on every 3rd."""
    truth = spec_params.replace(tau_b=TAU_B, eta_p=ETA_P)
    rec = synthetic.step_record(truth, 17.0, rate=30_000.0, noise={**synthetic.DEFAULT_NOISE, "torque": 1.5}, seed=5)
    return _record(rec, 17.0)


def test_a_long_record_is_fitted_on_a_decimated_grid_with_the_same_result(spec_params, long_record, monkeypatch):
    decimated = fit_gear_loss_model(spec_params, [long_record])
    assert decimated.ok and f"on every 3-th of the {long_record.t.size} samples" in decimated.method
    assert decimated.points == -(-long_record.t.size // 3)
    monkeypatch.setattr(identify, "FIT_SAMPLES", 10**9)
    full = fit_gear_loss_model(spec_params, [long_record])
    assert full.ok and full.points == long_record.t.size
    for name in ("tau_b", "eta_p"):
        # the same values within the full grid's standard uncertainty (which is sqrt(3) smaller)
        assert abs(decimated.values[name] - full.values[name]) < 1.5 * full.se[name]
        assert decimated.se[name] == pytest.approx(np.sqrt(3.0) * full.se[name], rel=0.2)
    assert decimated.values["tau_b"] == pytest.approx(TAU_B, abs=0.02)
    assert decimated.values["eta_p"] == pytest.approx(ETA_P, abs=0.005)


def test_a_fit_at_the_efficiency_bound_gives_the_real_reason(spec_params):
    """A record the model cannot explain drives eta_p to its bound of 1; the derivative there is
    taken backwards, and the fit is refused for its residual, not for non-finite torques."""
    t = np.arange(0.0, 1.5, 1e-3)
    s = np.clip(t - 0.05, 0.0, None)
    torque = 900.0 * (1.0 - np.exp(-s / 0.5)) * (1.0 - np.exp(-s / 0.004))  # far slower than the model
    rng = np.random.default_rng(0)
    rec = StepRecord(t, torque + rng.normal(0.0, 2.0, t.size), 17.0, 40.0, 0.05, 0.0, "slow")
    fit = fit_gear_loss_model(spec_params, [rec])
    assert not fit.ok
    assert "does not explain the record" in fit.reason
