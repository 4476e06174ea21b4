"""The compiled stepping kernel against the numpy integrator and the per-row reference, bit for bit.

:func:`asc_sizing.model._kernel.bench_steps` (compiled by numba) and
:func:`asc_sizing.model._integrator.integrate` (numpy, the reference) run the same method; the
step coefficients come from one set-up (:mod:`asc_sizing.model._zoh`), evaluated vectorised by
numpy or one scenario at a time by the compiled loop. Equality is IEEE equality of every recorded
value and result (``np.array_equal``: the sign of a zero is not compared, NaN equals NaN where a
probe is undefined). The set-up's accuracy is checked against an independent exponential in
60-digit decimal arithmetic.
"""

from __future__ import annotations

import dataclasses
import warnings
from decimal import Decimal, localcontext

import numpy as np
import pytest
from reference_stepper import reference_run

from asc_sizing import _fast
from asc_sizing.model import (
    ActuatorParams,
    SimulationSpec,
    _kernel,
    _zoh,
    model_results,
    simulate_hold,
    simulate_sine,
    simulate_step,
)
from asc_sizing.model._advance import Replay, _compiled_exponentials, advance
from asc_sizing.model._integrator import State, discretize
from asc_sizing.schema.loader import load_config

pytest.importorskip("numba")

CFG = load_config(None)[0]
BASE = ActuatorParams.from_config(CFG, "front")
FIELDS = ("i", "omega", "q", "u", "direction", "forward", "stick_loss")


def _batch(seed: int, nb: int, n_steps: int, tau_b_share: float, rest_share: float):
    """Random parameters, steps, commands and initial states of ``nb`` rows (as the integrator's test)."""
    rng = np.random.default_rng(seed)
    p = BASE.replace(
        eta_p=rng.uniform(0.6, 0.9, nb),
        eta_n=rng.uniform(0.4, 0.7, nb),
        tau_b=np.where(rng.random(nb) < tau_b_share, rng.uniform(0.05, 0.6, nb), 0.0),
        k_out=rng.uniform(1500.0, 4000.0, nb),
        J=rng.uniform(1e-4, 3e-4, nb),
        L=rng.uniform(5e-5, 1e-3, nb),
    ).flat()
    dt = rng.uniform(5e-4, 3e-3, nb)
    I_max = float(np.ravel(p.I_max)[0])
    blocks = 4
    per = -(-n_steps // blocks)
    i_star = np.repeat(rng.uniform(-1.0, 1.0, (blocks, nb)) * I_max, per, axis=0)[:n_steps]
    v_lim = np.repeat(rng.uniform(2.0, 20.0, (blocks, nb)), per, axis=0)[:n_steps]
    omega = np.where(rng.random(nb) < rest_share, 0.0, rng.normal(0.0, 60.0, nb))
    kappa = np.asarray(p.k_out) / np.asarray(p.n) ** 2
    state = State(rng.normal(0.0, 10.0, nb), omega, rng.normal(0.0, 2.0, nb), kappa)
    return p, dt, i_star, v_lim, state


def _copy(state: State) -> State:
    return State(state.i.copy(), state.omega.copy(), state.q.copy(), state.kappa)


@pytest.mark.parametrize(
    "seed, nb, tau_b_share, rest_share",
    [(1, 1, 0.0, 0.0), (2, 1, 1.0, 1.0), (3, 2, 0.5, 0.5), (4, 17, 1.0, 0.3), (5, 300, 0.5, 0.3), (6, 2000, 0.0, 0.6)],
)
def test_kernel_matches_the_numpy_integrator_and_the_reference(seed, nb, tau_b_share, rest_share):
    p, dt, i_star, v_lim, state = _batch(seed, nb, 60, tau_b_share, rest_share)
    numpy_run = advance(p, dt, Replay(i_star, v_lim), 60, state=_copy(state), compiled=False)
    kernel_run = advance(p, dt, Replay(i_star, v_lim), 60, state=_copy(state), compiled=True)
    ref = reference_run(p, discretize(p, dt), i_star, v_lim, _copy(state))
    for name in FIELDS:
        a, b = getattr(numpy_run.record, name), getattr(kernel_run.record, name)
        assert np.array_equal(a, b), f"{name}: {np.count_nonzero(a != b)} entries differ"
        if name != "forward":  # the reference leaves a batch at rest off the forward branch
            assert np.array_equal(b, ref[name]), f"{name} differs from the reference"
    rec = kernel_run.record
    if nb >= 17:  # the batch stopped, broke away and turned on both branches
        d = rec.direction
        assert np.any((d[:-1] != 0) & (d[1:] == 0)) and np.any((d[:-1] == 0) & (d[1:] != 0))
        assert np.any(rec.forward & rec.turning) and np.any(rec.turning & ~rec.forward)


def test_the_kernel_source_runs_as_python_with_the_same_numbers():
    """The compiled function is the Python function: run both on a small batch."""
    p, dt, i_star, v_lim, state = _batch(11, 3, 25, 1.0, 0.3)
    compiled = advance(p, dt, Replay(i_star, v_lim), 25, state=_copy(state), compiled=True)
    original = _kernel._COMPILED["bench_steps"]
    try:
        _kernel._COMPILED["bench_steps"] = _kernel.bench_steps
        python = advance(p, dt, Replay(i_star, v_lim), 25, state=_copy(state), compiled=True)
    finally:
        _kernel._COMPILED["bench_steps"] = original
    for name in FIELDS:
        assert np.array_equal(getattr(compiled.record, name), getattr(python.record, name)), name


def _differences(a, b, path="") -> list:
    """Paths of the fields of two result objects that are not equal (arrays: IEEE equality, NaN = NaN)."""
    if dataclasses.is_dataclass(a) and not isinstance(a, type):
        out = []
        for f in dataclasses.fields(a):
            if f.name != "run":
                out += _differences(getattr(a, f.name), getattr(b, f.name), f"{path}.{f.name}")
        return out
    if isinstance(a, (tuple, list)) and not isinstance(a, str):
        return [d for k, (x, y) in enumerate(zip(a, b)) for d in _differences(x, y, f"{path}[{k}]")]
    if isinstance(a, (np.ndarray, float, np.floating, bool, np.bool_, int, np.integer)):
        x, y = np.asarray(a), np.asarray(b)
        same = np.array_equal(x, y, equal_nan=x.dtype.kind == "f")
        return [] if same else [path]
    return [] if a == b else [path]


@pytest.mark.parametrize("tau_b", [0.0, 0.3])
@pytest.mark.parametrize(
    "scenario",
    [
        lambda p, c: simulate_step(p, voltage=[5.0, 11.0, 17.0], compiled=c),
        lambda p, c: simulate_sine(p, [0.5, 2.0, 6.0], compiled=c),
        lambda p, c: simulate_hold(p, compiled=c),
        lambda p, c: simulate_hold(p, torque=[300.0, 500.0], include_return=False, record=False, compiled=c),
    ],
    ids=["step", "sine", "hold", "hold-no-return"],
)
def test_scenarios_give_the_same_results_on_either_path(scenario, tau_b):
    """Every figure, time series and energy term of the bench scenarios, whichever path ran."""
    p = BASE.replace(tau_b=tau_b)
    assert _differences(scenario(p, False), scenario(p, True)) == []


@pytest.mark.parametrize("tau_b", [0.0, 0.4])
def test_the_sheets_model_batch_is_the_same_on_either_path(tau_b):
    """Voltage steps, sine sweep and hold rows of both axles in one batch (the sheet's checks)."""
    params = ActuatorParams.stack([ActuatorParams.from_config(CFG, a).replace(tau_b=tau_b) for a in CFG.axles])
    a = model_results(params, CFG.axles, SimulationSpec(), compiled=False)
    b = model_results(params, CFG.axles, SimulationSpec(), compiled=True)
    assert _differences(a, b) == []
    assert np.all(np.isfinite(b.holding_current_ratio)) and np.all(b.torque_rate > 0)


def test_a_stalled_voltage_step_is_finished_in_one_go():
    """Once every rotor rests at the current limit with a current that no longer changes, every
    later step repeats the last: the kernel stops stepping and the record is filled, equal to the
    step-by-step numpy run."""
    calls = []
    p = BASE.replace(tau_b=0.2)
    a = simulate_step(p, voltage=17.0, duration=3.0, dt=5e-4, compiled=False)
    b = simulate_step(p, voltage=17.0, duration=3.0, dt=5e-4, compiled=True, progress=calls.append)
    assert _differences(a, b) == []
    d = b.run.record.direction[:, 0]
    last_turn = int(np.flatnonzero(d != 0.0)[-1])
    assert last_turn < 0.5 * d.size and b.settled  # stalled well before the end
    assert calls[-1] == b.run.n_steps


def test_the_progress_of_a_long_run_rises_to_the_step_count():
    seen = []
    p = BASE.replace(eta_p=np.linspace(0.6, 0.8, 4000))
    res = simulate_sine(p, 1.0, cycles=3, record=False, compiled=True, progress=seen.append)
    n = res.cycles * res.steps_per_period
    assert seen == sorted(seen) and seen[-1] == n and len(seen) > 1


def test_compiled_setup_is_bit_identical_to_numpy_vectorised_and_per_row():
    p, dt, *_ = _batch(21, 700, 10, 0.0, 0.0)
    kappa = np.asarray(p.k_out) / np.asarray(p.n) ** 2
    X, s, _ = _zoh.branch_inputs(p.R_total, p.L, p.K_t, p.K_e, p.J, p.D, 1.0 / np.asarray(p.eta_p), kappa, dt)
    vector = _zoh.exponentials(X, s)
    per_row = _zoh.exponentials(X[:, :16], s[:16])
    compiled = _compiled_exponentials(X, s)
    assert np.array_equal(vector, compiled)
    assert np.array_equal(vector[:, :16], per_row)
    assert np.array_equal(discretize(p, dt).S, discretize(p, dt, exponentials=_compiled_exponentials).S)


def _decimal_expm(M: list[list[float]]) -> list[list[Decimal]]:
    """Exponential of a small matrix in 60-digit decimals: scaled to norm 1/64, 40 Taylor terms, squared."""
    n = len(M)
    with localcontext() as ctx:
        ctx.prec = 60
        A = [[Decimal(repr(float(x))) for x in row] for row in M]
        norm = max(sum(abs(A[i][j]) for i in range(n)) for j in range(n))
        s = 0
        while norm > Decimal(1) / 64:
            norm /= 2
            s += 1
        A = [[x / (2**s) for x in row] for row in A]
        E = [[Decimal(int(i == j)) for j in range(n)] for i in range(n)]
        T = [row[:] for row in E]
        for k in range(1, 40):
            T = [[sum(T[i][m] * A[m][j] for m in range(n)) / k for j in range(n)] for i in range(n)]
            E = [[E[i][j] + T[i][j] for j in range(n)] for i in range(n)]
        for _ in range(s):
            E = [[sum(E[i][m] * E[m][j] for m in range(n)) for j in range(n)] for i in range(n)]
    return E


def test_step_coefficients_against_a_60_digit_exponential():
    """The set-up's step matrices against the exponential of the same augmented matrix
    ``[[A*h, B*h], [0, 0]]`` (the entries as the model forms them in floats) in 60-digit
    arithmetic: within 2e-14 of each column's largest entry, on both branches, over motor
    inductances from 50 uH to 1 mH (electrical poles from far faster than the mechanical ones
    to among them) and steps from 0.5 to 3 ms. The stacked 6 x 6 exponential the model used
    before met 1e-13 on the same set."""
    p, dt, *_ = _batch(31, 12, 10, 0.0, 0.0)
    p = p.replace(D=np.linspace(0.0, 1e-3, 12))
    kappa = np.asarray(p.k_out) / np.asarray(p.n) ** 2
    disc = discretize(p, dt)
    worst = 0.0
    for branch, g in ((disc.forward, 1.0 / np.asarray(p.eta_p)), (disc.reverse, np.asarray(p.eta_n))):
        for b in range(dt.size):
            h = dt[b]
            R, L, K_t, K_e, J, D = (float(np.ravel(getattr(p, f))[b]) for f in ("R_total", "L", "K_t", "K_e", "J", "D"))
            e = -g[b] / J * h
            M = [
                [-R / L * h, -K_e / L * h, 0.0, 1.0 / L * h, 0.0],
                [K_t / J * h, -D / J * h, e, 0.0, e],
                [0.0, kappa[b] * h, 0.0, 0.0, 0.0],
                [0.0] * 5,
                [0.0] * 5,
            ]
            E = np.array([[float(x) for x in row] for row in _decimal_expm(M)])
            got = np.column_stack([branch.C[:, :, b], branch.Gu[:, b], branch.Gc[:, b]])
            err = np.abs(got - E[0:3, :]).max(axis=0) / np.abs(E[0:3, :]).max(axis=0)
            worst = max(worst, float(err.max()))
    assert worst < 2e-14


def test_stuck_step_against_its_closed_form():
    """Stuck rotor: ``i(h) = exp(-R*h/L)*i0 + (1 - exp(-R*h/L))/R*u`` (written out here)."""
    R, L = 0.299, np.array([1e-4, 5e-4, 2e-3])
    h = np.array([2e-3, 1e-3, 5e-4])
    S = _zoh.stuck_coefficients(R, L, h)
    decay = np.exp(-R * h / L)
    np.testing.assert_allclose(S[:, 0, 0], decay, rtol=1e-14)
    np.testing.assert_allclose(S[:, 0, 1], -np.expm1(-R * h / L) / R, rtol=1e-14)
    np.testing.assert_allclose(S[:, 1, 0], -np.expm1(-R * h / L) * L / R, rtol=1e-13)


def test_a_scenario_gives_the_same_bits_alone_and_in_a_batch():
    """The set-up and the step of a scenario depend on its own parameters only."""
    p = BASE.replace(eta_p=np.array([0.6, 0.7, 0.73, 0.8]))
    together = simulate_step(p, voltage=17.0, record=False, compiled=True)
    alone = simulate_step(BASE.replace(eta_p=0.73), voltage=17.0, record=False, compiled=True)
    assert together.torque_final[2] == alone.torque_final
    assert together.torque_rate_max[2] == alone.torque_rate_max


def test_kernel_choice(monkeypatch):
    monkeypatch.setenv("ASC_KERNEL", "numpy")
    assert not _fast.use_compiled(100.0, "x")
    monkeypatch.setenv("ASC_KERNEL", "numba")
    assert _fast.use_compiled(0.0, "x")
    monkeypatch.delenv("ASC_KERNEL")
    assert _fast.use_compiled(10.0, "x")  # numba is installed here and the run is long


def test_a_long_run_without_numba_says_so_once(monkeypatch):
    monkeypatch.delenv("ASC_KERNEL", raising=False)
    monkeypatch.setattr(_fast, "_available", False)
    monkeypatch.setattr(_fast, "_warned", False)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        assert not _fast.use_compiled(0.1, "a short run")
        assert not _fast.use_compiled(30.0, "asc tolerance")
        assert not _fast.use_compiled(30.0, "asc tolerance")
    notes = [w for w in caught if issubclass(w.category, _fast.SlowPathWarning)]
    assert len(notes) == 1
    text = str(notes[0].message)
    assert "asc tolerance" in text and _fast.INSTALL_HINT in text and "30 s" in text
