"""The batched integrator against the per-row reference stepper, bit for bit.

:func:`asc_sizing.model._integrator.integrate` shares numpy calls across the batch and keeps
tables, partial gathers and fast paths; :func:`reference_stepper.reference_run` steps
each row on its own in plain floats. Equality is IEEE equality of every recorded value (the sign
of a zero is not compared).
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from reference_stepper import reference_run

from asc_sizing.model import ActuatorParams
from asc_sizing.model import _integrator as integ
from asc_sizing.model._integrator import State, _uniform, discretize, integrate
from asc_sizing.schema.loader import load_config

FIELDS = ("i", "omega", "q", "u", "direction", "forward", "stick_loss")
BASE = ActuatorParams.from_config(load_config(None)[0], "front")


class _Commands:
    """A drive that replays a current command and a voltage limit per step and row."""

    def __init__(self, i_star, v_lim):
        self.i_star, self.v_lim = i_star, v_lim

    def command(self, k, state):
        return self.i_star[k], self.v_lim[k]

    def observe(self, k, state, u, turning):
        pass


def _batch(seed: int, nb: int, n_steps: int, tau_b_share: float, rest_share: float):
    """Random parameters, steps, commands and initial states of ``nb`` rows."""
    rng = np.random.default_rng(seed)
    p = BASE.replace(
        eta_p=rng.uniform(0.6, 0.9, nb),
        eta_n=rng.uniform(0.4, 0.7, nb),
        tau_b=np.where(rng.random(nb) < tau_b_share, rng.uniform(0.05, 0.6, nb), 0.0),
        k_out=rng.uniform(1500.0, 4000.0, nb),
        J=rng.uniform(1e-4, 3e-4, nb),
    ).flat()
    disc = discretize(p, rng.uniform(5e-4, 3e-3, nb))
    I_max = float(np.ravel(p.I_max)[0])
    blocks = 4  # the command changes sign and size a few times: rotors reverse, stop, break away
    per = -(-n_steps // blocks)
    i_star = np.repeat(rng.uniform(-1.0, 1.0, (blocks, nb)) * I_max, per, axis=0)[:n_steps]
    v_lim = np.repeat(rng.uniform(2.0, 20.0, (blocks, nb)), per, axis=0)[:n_steps]
    omega = np.where(rng.random(nb) < rest_share, 0.0, rng.normal(0.0, 60.0, nb))
    state = State(rng.normal(0.0, 10.0, nb), omega, rng.normal(0.0, 2.0, nb), disc.kappa)
    return p, disc, i_star, v_lim, state


def _compare(p, disc, i_star, v_lim, state):
    start = State(state.i.copy(), state.omega.copy(), state.q.copy(), state.kappa)
    run = integrate(p, disc, _Commands(i_star, v_lim), i_star.shape[0], state=start)
    ref = reference_run(p, disc, i_star, v_lim, state)
    for name in FIELDS:
        got = getattr(run.record, name)
        assert np.array_equal(got, ref[name]), f"{name} differs in {np.count_nonzero(got != ref[name])} entries"
    return run.record


@settings(max_examples=8, deadline=None, database=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    nb=st.integers(257, 320),
    n_steps=st.integers(24, 60),
    tau_b_share=st.sampled_from([0.0, 0.5, 1.0]),
    rest_share=st.floats(0.0, 0.6),
)
def test_batch_matches_the_reference_bit_for_bit(seed, nb, n_steps, tau_b_share, rest_share):
    rec = _compare(*_batch(seed, nb, n_steps, tau_b_share, rest_share))
    d = rec.direction
    # the batch changed mode: rotors stopped, broke away, turned on both branches, hit the limit
    assert np.any((d[:-1] != 0) & (d[1:] == 0)) and np.any((d[:-1] == 0) & (d[1:] != 0))
    assert np.any(rec.forward) and np.any(rec.turning & ~rec.forward)


def test_large_batch_takes_the_partial_gather_and_still_matches(monkeypatch):
    """Over 256 rows a step in which few rows change mode gathers only those rows."""
    calls = []
    original = integ._Stepper.gather_rows

    def counting(self, idx, new_cols):
        calls.append(idx.size)
        return original(self, idx, new_cols)

    monkeypatch.setattr(integ._Stepper, "gather_rows", counting)
    _compare(*_batch(7, 400, 80, 0.5, 0.3))
    assert calls and max(calls) * 8 <= 400


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_uniform_direction_fast_path_runs_and_matches(monkeypatch, sign):
    """Every rotor turning the same way, no loss constant: the branch test is two comparisons."""
    fast = []
    original = integ._Stepper.select_modes

    def watching(self, turning):
        fwd, cols = original(self, turning)
        fast.append(fwd is True)
        return fwd, cols

    monkeypatch.setattr(integ._Stepper, "select_modes", watching)
    p, disc, _, _, state = _batch(3, 300, 40, 0.0, 0.0)
    nb = 300
    I_max = float(np.ravel(p.I_max)[0])
    state.i[:] = sign * I_max  # driving at the limit ...
    state.omega[:] = sign * (np.abs(state.omega) + 50.0)  # ... every rotor turning one way ...
    state.q[:] = sign * np.abs(state.q)  # ... against the bars: the forward branch
    i_star = np.full((40, nb), sign * I_max)
    v_lim = np.full((40, nb), 17.0)
    _compare(p, disc, i_star, v_lim, state)
    assert fast[:4] == [True] * 4 and not all(fast)  # taken until the first rotor stalls against its bar


def test_uniform():
    assert _uniform(np.array([1.0, 1.0])) == 1.0
    assert _uniform(np.array([-1.0, -1.0, -1.0])) == -1.0
    assert _uniform(np.array([1.0, -1.0])) == 0.0
    assert _uniform(np.array([1.0, 0.0])) == 0.0
    assert _uniform(np.array([0.0, 0.0])) == 0.0
    assert _uniform(np.array([])) == 0.0
