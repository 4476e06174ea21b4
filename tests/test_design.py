"""Design space, temperature corners and tolerances: verified against hand calculations and
analytic cases (a batch against batches of one is a consistency check, named as such)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from conftest import svg_texts

from asc_sizing.checks.batch import REQUIRED, evaluate
from asc_sizing.design.gate import with_hints
from asc_sizing.schema.loader import load_config
from asc_sizing.schema.paths import PathError, apply, field_ref, get_value, parse_value, resolve_tolerances
from asc_sizing.sheet.build import build_sheet

FRONT = "actuators.front"


@pytest.fixture(scope="module")
def cfg():
    return load_config(None)[0]


def _phi(x: float) -> float:
    """Standard normal CDF, written out here (independent of scipy)."""
    return 0.5 * (1.0 + math.erf(x / math.sqrt(2.0)))


# ---------------------------------------------------------------- paths
def test_paths_resolve_units_limits_and_reject_bad_names(cfg):
    ref = field_ref(cfg, f"{FRONT}.motor.torque_constant")
    assert (ref.unit, ref.lower, ref.lower_open) == ("N*m/A", 0.0, True)
    assert field_ref(cfg, f"{FRONT}.gear.eta_p").upper == 1.0
    assert parse_value("160 mN*m/A", ref) == pytest.approx(0.16, rel=1e-12)
    assert get_value(cfg, f"{FRONT}.motor.emf_constant") == 0.15  # unset: K_e follows K_t
    for bad, words in (
        ("actuators.front.gear", "not a numeric field"),
        ("actuators.middle.gear.ratio", "no field 'middle'"),
        ("targets.beta_range", "not a numeric field"),
    ):
        with pytest.raises(PathError, match=words):
            field_ref(cfg, bad)
    with pytest.raises(PathError, match="outside the field's limits"):
        apply(cfg, {f"{FRONT}.gear.eta_p": 1.2})
    with pytest.raises(PathError, match="vehicle"):  # l_f + l_r no longer equals the wheelbase
        apply(cfg, {"vehicle.l_f": 1.5})


# ---------------------------------------------------------------- batch
VARIANTS = {
    f"{FRONT}.gear.ratio": [150.0, 260.0],
    f"{FRONT}.motor.torque_constant": [0.12, 0.2],
    "vehicle.sprung_mass": [1700.0, 1900.0],
}


def test_batch_checks_against_hand_calculations(cfg):
    """The vectorised checks on two variants, against relations written out here: Eq. (16) with
    Table 5 (tau_b = 0), 2 k_t gamma^2 in N*m/deg, and the no-load bound of the torque rate,
    k_out V_test / (n K_e) (the model's rate stays below it and within 10 % of it for these
    stiff-bar variants)."""
    res = evaluate(cfg, VARIANTS)
    assert res.n == 2
    front = cfg.actuator("front")
    k_out = front.stiffness.total
    for j, (n, K_t) in enumerate(zip(VARIANTS[f"{FRONT}.gear.ratio"], VARIANTS[f"{FRONT}.motor.torque_constant"])):
        c = res.check("front", "torque_at_current_limit")
        assert c.value[j] == pytest.approx(n * (0.73 * K_t * 40.0 - 0.0), rel=1e-12)
        assert c.limit[j] == 585.0 and bool(c.passed[j]) is bool(c.value[j] >= 585.0)
        k = res.check("front", "total_stiffness_consistency")
        assert k.value[j] == pytest.approx(2 * 14760 * 0.301**2 * math.pi / 180, rel=1e-12)
        assert k.limit[j] == pytest.approx(49.0, rel=1e-12) and bool(k.passed[j])
        bound = k_out * 17.0 / (n * K_t)  # K_e follows K_t
        rate = res.check("front", "torque_rate_model").value[j]
        assert 0.9 * bound < rate < bound
    # Eq. (19): the requirement is the override, the limit eta_p*eta_n*T_a grows with the sprung mass
    hold = res.check("front", "holding_torque")
    assert list(hold.value) == [585.0, 585.0] and hold.limit[0] < hold.limit[1]
    assert hold.term("magnification") == pytest.approx(1 / (0.73 * 0.51), rel=1e-12)
    assert res.check("front", "holding_torque").op == ">=" and res.check("front", "motor_fit").op == "<="


def test_batch_variants_equal_their_own_batch_of_one(cfg):
    """Regression of consistency (one implementation, two batchings): each variant of a batch
    that varies actuator arrays and a vehicle path equals the batch of one of the changed spec,
    so the grouping gives every variant its own requirements and model run."""
    res = evaluate(cfg, VARIANTS)
    for j in range(2):
        one = evaluate(apply(cfg, {k: v[j] for k, v in VARIANTS.items()}))
        for c in one.checks:
            b = res.check(c.axle, c.id)
            assert b.value[j] == pytest.approx(c.value[0], rel=1e-12), (c.axle, c.id)
            assert b.limit[j] == pytest.approx(c.limit[0], rel=1e-12), (c.axle, c.id)
            assert bool(b.passed[j]) == bool(c.passed[0]), (c.axle, c.id)
    assert [c.id for c in res.axle_checks("front")] == list(REQUIRED)


# ---------------------------------------------------------------- hints
@pytest.fixture(scope="module")
def failing(cfg):
    """The reference with n = 300 at the front (the torque rate fails) and its sheet (with hints)."""
    spec = apply(cfg, {f"{FRONT}.gear.ratio": 300.0})
    return spec, with_hints(spec, build_sheet(spec, "x", b""))


def test_hint_bounds_land_on_the_boundary(failing):
    """n = 300 fails the front torque rate. The gear-ratio hint's lower end is the hand
    calculation n = T_req / (eta_p K_t I_max) (torque at the current limit); at each bound the
    design passes, 1 % beyond it fails."""
    spec, sheet = failing
    ranges = {
        h["parameter"]: (h["feasible"], tuple(map(tuple, h["limited_by"])))
        for h in sheet.actuator("front").extra["hints"]
    }
    (lo, hi), (lim_lo, lim_hi) = ranges[f"{FRONT}.gear.ratio"]
    assert lo == pytest.approx(585.0 / (0.73 * 0.15 * 40.0), rel=1e-4)  # 133.56
    assert lim_lo == ("torque_at_current_limit",) and lim_hi == ("torque_rate_model",)
    assert 200.0 < hi < 300.0
    (k_lo, k_hi), _ = ranges[f"{FRONT}.motor.torque_constant"]
    assert k_lo == pytest.approx(585.0 / (300.0 * 0.73 * 40.0), rel=1e-4)
    trial = {
        f"{FRONT}.gear.ratio": [lo, lo * 0.99, hi, hi * 1.01, 300.0, 300.0, 300.0, 300.0],
        f"{FRONT}.motor.torque_constant": [0.15] * 4 + [k_lo, k_lo * 0.99, k_hi, k_hi * 1.01],
    }
    ok = evaluate(spec, trial).axle_passed("front")
    assert ok.tolist() == [True, False, True, False, True, False, True, False]
    assert ranges[f"{FRONT}.motor.resistance"][0] is None  # no resistance alone fixes it


def test_hints_only_for_failing_or_marginal_checks(failing, run_cli):
    from asc_sizing.cli.common import render_rich
    from asc_sizing.design.margins import MARGINAL, needs_hint
    from asc_sizing.output.registry import render
    from asc_sizing.output.wording.hints import hint_lines

    assert needs_hint(False, 0.5) and needs_hint(True, MARGINAL / 2) and not needs_hint(True, MARGINAL * 2)
    assert not needs_hint(None, None)
    res = run_cli(["size", "--format", "json"])
    assert res.exit_code == 0
    assert all("hints" not in a for a in json.loads(res.stdout)["actuators"])
    sheet = failing[1]
    assert not sheet.passed
    doc = json.loads(render("sheet", "json", sheet))
    front = doc["actuators"][0]
    h = {x["parameter"]: x for x in front["hints"]}[f"{FRONT}.gear.ratio"]
    assert h["check"] == "torque_rate_model" and h["current"] == 300.0
    assert h["feasible"][0] == pytest.approx(133.56, abs=0.01)
    assert "hints" not in doc["actuators"][1]  # the rear passes with a margin
    lines = hint_lines(sheet)
    assert lines[0].startswith("Hints, front actuator (torque_rate_model)")
    assert any(
        line.strip().startswith("gear ratio n passes with 133.6–") and "the spec has 300" in line for line in lines
    )
    assert "Hints, front actuator" in render_rich(render("sheet", "table", sheet))


# ---------------------------------------------------------------- temperature
def _cold_study(cfg, cold: dict | None = None, span=(-40.0, 85.0)):
    """``cfg`` judged over ``span`` degC with the cold gear efficiencies stated: the warm values
    (no cold loss) unless ``cold`` (path -> value) says otherwise."""
    data = cfg.model_dump()
    data["operating_temperature"] = span
    for axle in ("front", "rear"):
        gear = data["actuators"][axle]["gear"]
        gear["eta_p_cold"], gear["eta_n_cold"] = gear["eta_p"], gear["eta_n"]
    return apply(type(cfg).model_validate(data), cold or {})


def test_worst_temperature_corner_equals_a_direct_run(cfg):
    from asc_sizing.checks.temperature import evaluate_corners, resistance_at
    from asc_sizing.sheet.temperature import temperature_checks

    hot_cold = _cold_study(cfg, {f"{FRONT}.gear.eta_p_cold": 0.65})
    # hand calculation: copper +0.393 %/K from 20 degC
    assert resistance_at(0.204, 85.0, 20.0, 0.00393) == pytest.approx(0.204 * (1 + 0.00393 * 65), rel=1e-15)
    res = evaluate_corners(hot_cold)
    assert res.temperatures == (-40.0, 20.0, 85.0)
    cold = res.values[0]
    assert cold[f"{FRONT}.motor.resistance"] == pytest.approx(0.204 * (1 - 0.00393 * 60), rel=1e-12)
    assert cold[f"{FRONT}.motor.torque_constant"] == pytest.approx(0.15 * (1 + 0.001 * 60), rel=1e-12)
    assert cold[f"{FRONT}.gear.eta_p"] == 0.65 and res.values[2][f"{FRONT}.gear.eta_p"] == 0.73
    checks = {c.id: c for c in temperature_checks(hot_cold, "front", res)}
    # n eta_p K_t I_max by hand: cold 200*0.65*(0.15*1.06)*40 = 826.8, hot 200*0.73*(0.15*0.935)*40
    # = 819.0 N*m: the hot corner is the worst one
    cold_t, hot_t = 200 * 0.65 * 0.15 * 1.06 * 40, 200 * 0.73 * 0.15 * 0.935 * 40
    worst = checks["torque_at_current_limit_temperature"]
    assert hot_t < cold_t and worst.term("T") == 85.0
    assert worst.value == pytest.approx(hot_t, rel=1e-12)
    for c in checks.values():
        k = res.temperatures.index(c.term("T"))
        direct = apply(hot_cold, res.values[k]).model_copy(update={"operating_temperature": None})
        base = build_sheet(direct, "x", b"").actuator("front").check(c.id.removesuffix("_temperature"))
        assert c.value == pytest.approx(base.value, rel=1e-10), c.id
        assert c.limit == pytest.approx(base.limit, rel=1e-10), c.id
        assert c.passed == base.passed


def test_temperature_study_without_cold_efficiencies_is_refused(write_config, run_cli):
    """Below the reference temperature the gear's efficiencies must be stated: exit 2 at the gear
    section, naming each missing field, with the reason no default is safe."""
    from conftest import assert_input_error

    cold_n = "eta_n: 0.51\n      eta_n_cold: 0.5"
    spec = write_config({"actuators:\n": "operating_temperature: [-40, 85]\nactuators:\n", "eta_n: 0.51": cold_n})
    res = run_cli(["size", spec.path, "--format", "json"])
    # front: eta_p_cold missing (eta_n_cold given); rear: both missing
    first = assert_input_error(res, spec.path, field="actuators.front.gear.eta_p_cold", count=3)
    for words in ("-40 degC", "no default is safe", "eta_p_cold and eta_n_cold", "Eq. 19"):
        assert words in first
    assert ": actuators.rear.gear.eta_n_cold: " in res.stderr and ": actuators.rear.gear.eta_p_cold: " in res.stderr
    # the front error sits on the front gear section's line (where the fields go)
    gear_line = next(i for i, t in enumerate(spec.text.splitlines(), 1) if t.strip().startswith("gear:"))
    assert f"{spec.path}:{gear_line}:" in first


def test_cold_efficiency_margin_is_the_hand_calculation(cfg):
    """With eta_p,cold = 0.45 the front torque at the current limit fails at -40 degC by
    n*eta_p*K_t(T)*I_max/585 - 1, K_t(-40) = 0.15*(1 + 0.001*60) (hand calculation)."""
    from asc_sizing.checks.temperature import corner_values, evaluate_corners

    hot_cold = _cold_study(cfg, {f"{FRONT}.gear.eta_p_cold": 0.45, f"{FRONT}.gear.eta_n_cold": 0.30})
    res = evaluate_corners(hot_cold)
    c = res.batch.check("front", "torque_at_current_limit")
    k = res.temperatures.index(-40.0)
    expected = 200 * 0.45 * (0.15 * 1.06) * 40 / 585.0 - 1.0
    assert expected == pytest.approx(-0.0215, abs=1e-4)
    assert float(c.value[k]) / float(c.limit[k]) - 1.0 == pytest.approx(expected, rel=1e-9)
    assert not bool(c.passed[k])
    # a spec built in code without the cold fields is a ValueError, not a silent default
    bare = cfg.model_copy(update={"operating_temperature": (-40.0, 85.0)})
    with pytest.raises(ValueError, match="no default is safe"):
        corner_values(bare, -40.0)


def test_temperature_study_above_the_reference_needs_no_cold_efficiencies(write_config, run_cli):
    spec = write_config({"actuators:\n": "operating_temperature: [20, 85]\nactuators:\n"})
    res = run_cli(["size", spec.path, "--format", "json"])
    assert res.exit_code == 0, res.output  # the reference passes between 20 and 85 degC
    ids = {c["id"] for a in json.loads(res.stdout)["actuators"] for c in a["checks"]}
    assert "torque_at_current_limit_temperature" in ids


# ---------------------------------------------------------------- tolerance
def _with_tolerances(cfg, tolerances: dict):
    data = cfg.model_dump()
    data["tolerances"] = tolerances
    return type(cfg).model_validate(data)


@pytest.fixture(scope="module")
def kt_normal(cfg):
    """K_t normal on a front actuator with 4 % torque margin at the current limit."""
    spec = apply(cfg, {f"{FRONT}.gear.ratio": 139.2})  # n eta_p K_t I = 609.7 N*m against 585
    spec = _with_tolerances(spec, {f"{FRONT}.motor.torque_constant": {"distribution": "normal", "sd": "3 %"}})
    from asc_sizing.design import tolerance

    return spec, tolerance.run(spec, samples=512, seed=3)


def test_linear_check_gives_the_analytic_pass_probability(kt_normal):
    """torque_at_current_limit = n eta_p K_t I_max (tau_b = 0) is linear in K_t: with K_t normal
    (0.15, 3 %) it passes when K_t >= K* = T_req/(n eta_p I_max), so P = 1 - Phi((K* - 0.15)/0.0045)."""
    _spec, r = kt_normal
    K_star = 585.0 / (139.2 * 0.73 * 40.0)
    p_exact = 1.0 - _phi((K_star - 0.15) / (0.03 * 0.15))
    (c,) = [c for c in r.checks if c["axle"] == "front" and c["id"] == "torque_at_current_limit"]
    lo, hi = c["ci95"]
    assert lo <= p_exact <= hi
    assert abs(c["pass_probability"] - p_exact) < 0.02  # QMC at 512 points: well inside the interval
    assert hi - lo < 0.07
    # percentiles of a linear map of a normal: P50 = nominal, P5/P95 = nominal -/+ 1.645 sd
    nom = 139.2 * 0.73 * 0.15 * 40.0
    assert c["percentiles"]["p50"] == pytest.approx(nom, rel=2e-3)
    assert c["percentiles"]["p95"] - c["percentiles"]["p5"] == pytest.approx(2 * 1.6449 * 0.03 * nom, rel=0.03)
    # one toleranced value: it carries all the variance of the margin
    s = c["sobol"][f"{FRONT}.motor.torque_constant"]
    assert s["first"] == pytest.approx(1.0, abs=0.05) and s["total"] == pytest.approx(1.0, abs=0.05)
    # worst case: K_t at -3 sd fails (609.7 * 0.91 < 585)
    assert c["worst_case"]["passed"] is False
    assert c["worst_case"]["value"] == pytest.approx(nom * 0.91, rel=1e-12)
    tor = c["tornado"][0]
    assert (tor["low"], tor["high"]) == (pytest.approx(nom * 0.91, rel=1e-12), pytest.approx(nom * 1.09, rel=1e-12))
    # the margin of a ">=" check against a fixed 585 N*m is value - 585, percentile by percentile
    # (a shift commutes with the percentiles; only rounding of numbers near 600 differs)
    for key, value in c["percentiles"].items():
        assert c["margin_percentiles"][key] == pytest.approx(value - 585.0, abs=1e-9)
    # a check K_t does not enter, 2 k_t_phi gamma^2 = 49 N*m/deg, passes at every corner with its value
    (k,) = [c for c in r.checks if c["axle"] == "front" and c["id"] == "total_stiffness_consistency"]
    assert k["worst_case"]["passed"] is True
    assert k["worst_case"]["value"] == pytest.approx(2 * 14760 * 0.301**2 * math.pi / 180, rel=1e-12)


def test_one_sample_is_a_run_with_the_interval_of_one_trial(kt_normal):
    """samples = 1 is the smallest run: the pass probability is 0 or 1, and its 95 % Clopper-Pearson
    interval is that of one trial, solved by hand: 1 - (1 - p) = 0.025 after a pass gives
    [0.025, 1], (1 - p) = 0.025 after a failure [0, 0.975]. Unseeded, the run takes seed 0, the
    CLI's --seed default."""
    from asc_sizing.design import tolerance

    spec, _ = kt_normal
    r = tolerance.run(spec, samples=1)
    assert (r.samples, r.seed) == (1, 0)
    (c,) = [c for c in r.checks if c["axle"] == "front" and c["id"] == "torque_at_current_limit"]
    p = c["pass_probability"]
    assert p in (0.0, 1.0)
    assert c["ci95"] == pytest.approx([0.025, 1.0] if p else [0.0, 0.975], abs=1e-12)


def test_uniform_tolerance_on_a_linear_check(cfg):
    """eta_p uniform 0.73 +/- 0.05 on n eta_p K_t I_max >= 585 with n = 139.2: passes when
    eta_p >= 585/(139.2*0.15*40) = 0.70043, so P = (0.78 - 0.70043)/0.10."""
    from asc_sizing.design import tolerance

    spec = apply(cfg, {f"{FRONT}.gear.ratio": 139.2})
    spec = _with_tolerances(spec, {f"{FRONT}.gear.eta_p": {"distribution": "uniform", "plus_minus": 0.05}})
    r = tolerance.run(spec, samples=512, seed=1)
    (c,) = [c for c in r.checks if c["axle"] == "front" and c["id"] == "torque_at_current_limit"]
    p_exact = (0.78 - 585.0 / (139.2 * 0.15 * 40.0)) / 0.10
    assert c["ci95"][0] <= p_exact <= c["ci95"][1]
    assert abs(c["pass_probability"] - p_exact) < 0.01


def test_symmetric_triangular_tolerance_on_a_linear_check(cfg):
    """eta_p triangular on [0.68, 0.78] with its mode at the centre 0.73 (a symmetric triangle):
    the check passes when eta_p >= x* = 585/(139.2*0.15*40) = 0.70043, below the mode, so
    P = 1 - (x* - a)^2 / ((b - a)(m - a)) = 0.9165. A mode moved to 0.2 of the range (0.70)
    would give P = (b - x*)^2 / ((b - a)(b - m)) = 0.7914 instead."""
    from asc_sizing.design import tolerance

    spec = apply(cfg, {f"{FRONT}.gear.ratio": 139.2})
    spec = _with_tolerances(spec, {f"{FRONT}.gear.eta_p": {"distribution": "triangular", "plus_minus": 0.05}})
    r = tolerance.run(spec, samples=512, seed=1)
    (c,) = [c for c in r.checks if c["axle"] == "front" and c["id"] == "torque_at_current_limit"]
    a, m, b = 0.68, 0.73, 0.78
    x = 585.0 / (139.2 * 0.15 * 40.0)
    p_exact = 1.0 - (x - a) ** 2 / ((b - a) * (m - a))
    # one toleranced value: the 512 points of the scrambled Sobol sequence's first dimension are a
    # (0, 9, 1)-net, one point in each interval [j/512, (j+1)/512), so the passing fraction of a
    # threshold on a monotone map of it is within 1/512 of the exact probability
    assert c["pass_probability"] == pytest.approx(p_exact, abs=1 / 512 + 1e-12)
    # the median of a symmetric triangle is its mode: the value at eta_p = 0.73, nominal
    assert c["percentiles"]["p50"] == pytest.approx(139.2 * 0.73 * 0.15 * 40.0, rel=2 / 512)


def _binomial_cdf(k: int, n: int, p: float) -> float:
    """P(X <= k) for X ~ Binomial(n, p), summed term by term in logarithms (independent of scipy)."""
    if p <= 0.0:
        return 1.0
    if p >= 1.0:
        return 1.0 if k >= n else 0.0
    lp, lq = math.log(p), math.log1p(-p)
    lg = math.lgamma
    return sum(math.exp(lg(n + 1) - lg(i + 1) - lg(n - i + 1) + i * lp + (n - i) * lq) for i in range(k + 1))


def _clopper_pearson_by_hand(k: int, n: int, confidence: float) -> tuple[float, float]:
    """The exact interval by its definition: lo solves P(X >= k | lo) = alpha/2, hi solves
    P(X <= k | hi) = alpha/2; both by bisection (the tails are monotone in p)."""
    alpha = 1.0 - confidence

    def solve(f) -> float:  # f decreasing in p, root in (0, 1)
        a, b = 0.0, 1.0
        for _ in range(200):
            mid = 0.5 * (a + b)
            a, b = (mid, b) if f(mid) > 0 else (a, mid)
        return 0.5 * (a + b)

    lo = 0.0 if k == 0 else solve(lambda p: alpha / 2 - (1.0 - _binomial_cdf(k - 1, n, p)))
    hi = 1.0 if k == n else solve(lambda p: _binomial_cdf(k, n, p) - alpha / 2)
    return lo, hi


def test_clopper_pearson_interval_is_at_95_percent(kt_normal):
    """The pass probabilities' intervals are called ci95: their ends are the 95 % Clopper-Pearson
    bounds computed here from the binomial sums. An 80 % interval would be about 35 % narrower."""
    from asc_sizing.design.tolerance import clopper_pearson

    # the sums are accurate to about 1e-13 in probability and the tails change by O(n) per unit
    # of p, so the bisected bounds carry an error far below 1e-9
    for k, n in ((0, 20), (20, 20), (7, 20), (480, 512)):
        assert clopper_pearson(k, n) == pytest.approx(_clopper_pearson_by_hand(k, n, 0.95), abs=1e-9), (k, n)
    lo, hi = _clopper_pearson_by_hand(7, 20, 0.95)
    assert (lo, hi) == (pytest.approx(0.1539, abs=5e-5), pytest.approx(0.5922, abs=5e-5))  # tables: 0.1539-0.5922
    _spec, r = kt_normal
    (c,) = [c for c in r.checks if c["axle"] == "front" and c["id"] == "torque_at_current_limit"]
    k = round(c["pass_probability"] * r.samples)
    assert c["ci95"] == pytest.approx(list(_clopper_pearson_by_hand(k, r.samples, 0.95)), abs=1e-9)
    k_all = round(r.sheet_pass_probability * r.samples)
    assert r.sheet_ci95 == pytest.approx(_clopper_pearson_by_hand(k_all, r.samples, 0.95), abs=1e-9)


def test_holding_verdict_fails_when_the_torque_is_one_percent_short(cfg):
    """Eq. (19), m_a >= eta_p eta_n T_a: with eta_n chosen so that the required holding torque is
    the effective torque / 0.99 (1 % short) the check fails, at / 1.01 it passes; in the sheet
    and in the batched checks of the design space alike."""
    base = build_sheet(cfg, "x", b"").actuator("front").check("holding_torque")
    m_a, T_a, eta_p = base.value, base.term("T_a"), 0.73
    assert base.limit == pytest.approx(eta_p * 0.51 * T_a, rel=1e-12)  # 0.73 * 0.51 * T_a by hand
    path = f"{FRONT}.gear.eta_n"
    eta_n = [m_a / (0.99 * eta_p * T_a), m_a / (1.01 * eta_p * T_a)]  # 0.662, 0.649
    batch = evaluate(cfg, {path: eta_n}).check("front", "holding_torque")
    for j, ok in enumerate((False, True)):
        sheet = build_sheet(apply(cfg, {path: eta_n[j]}), "x", b"").actuator("front").check("holding_torque")
        assert sheet.term("T_a") == T_a and sheet.value == m_a  # T_a and m_a do not depend on eta_n
        need = m_a / (0.99 if j == 0 else 1.01)
        assert sheet.limit == pytest.approx(need, rel=1e-12)
        assert sheet.passed is ok
        assert batch.limit[j] == pytest.approx(need, rel=1e-12) and batch.value[j] == m_a
        assert bool(batch.passed[j]) is ok


def test_tolerance_spec_errors(cfg, run_cli, write_config):
    with pytest.raises(ValueError, match="needs sd"):
        _with_tolerances(cfg, {f"{FRONT}.gear.eta_p": {"distribution": "normal", "plus_minus": 0.01}})
    with pytest.raises(ValueError, match="outside the field's limits"):  # judged where the loader locates it
        resolve_tolerances(
            _with_tolerances(
                cfg, {f"{FRONT}.gear.loss_constant": {"distribution": "uniform", "plus_minus": "0.01 N*m"}}
            )
        )
    with pytest.raises(ValueError, match="no field"):
        _with_tolerances(cfg, {"actuators.front.gear.ratioo": {"distribution": "uniform", "plus_minus": 1}})
    res = run_cli(["tolerance", "--samples", "16"])
    assert res.exit_code == 2 and "no tolerances section" in res.stderr


@pytest.mark.slow  # two tolerance runs through the CLI (the analytic cases above run in-process)
def test_tolerance_cli_json_is_deterministic(run_cli, write_config, reference_text):
    body = reference_text + (
        "\ntolerances:\n"
        "  actuators.rear.motor.torque_constant: {distribution: normal, sd: 2 %}\n"
        "  actuators.rear.gear.eta_p: {distribution: triangular, plus_minus: 0.02}\n"
    )
    spec = write_config(text=body)
    args = ["tolerance", spec.path, "--samples", "32", "--seed", "5", "--format", "json"]
    first, second = run_cli(args), run_cli(args)
    # exit 1: without --min-probability every worst-case corner must pass, and the rear torque
    # rate fails at the low K_t, low eta_p corner (its pass probability is below 1 below)
    assert first.exit_code == second.exit_code == 1 and first.stdout == second.stdout
    doc = json.loads(first.stdout)
    assert doc["seed"] == 5 and doc["samples"] == 32 and len(doc["checks"]) == 12
    c = next(c for c in doc["checks"] if c["axle"] == "rear" and c["id"] == "torque_rate_model")
    assert set(c) >= {"id", "axle", "pass_probability", "ci95", "percentiles", "sobol", "tornado", "worst_case"}
    assert set(c["sobol"]) == {"actuators.rear.motor.torque_constant", "actuators.rear.gear.eta_p"}
    front = next(c for c in doc["checks"] if c["axle"] == "front" and c["id"] == "torque_rate_model")
    assert front["sobol"] is None and front["pass_probability"] == 1.0  # the front does not vary
    assert c["worst_case"]["passed"] is False and c["pass_probability"] < 1.0


# ---------------------------------------------------------------- explore
def _ticks(texts: list[str], label: str) -> list[float]:
    """The numeric tick labels drawn just before the axis label ``label``."""
    out = []
    for t in reversed(texts[: texts.index(label)]):
        try:
            out.append(float(t.replace("\u2212", "-")))
        except ValueError:
            break
    return out[::-1]


def test_explore_front_n_by_kt_contains_the_spec_point(run_cli, tmp_path):
    plot = tmp_path / "region.svg"
    res = run_cli(
        [
            "explore",
            "--vary",
            "actuators.front.gear.ratio=100:400",
            "--vary",
            "actuators.front.motor.torque_constant=0.08 N*m/A:0.25 N*m/A",
            "--points",
            "5",
            "--format",
            "json",
            "--plot",
            plot,
        ]
    )
    assert res.exit_code == 0, res.stderr
    doc = json.loads(res.stdout)
    assert doc["spec_point"] == {"values": [200.0, 0.15], "passed": True, "failed": []}
    assert doc["points"] == 25 and len(doc["rows"]) == 25 and 0 < doc["feasible_fraction"] < 1
    # the plot: both paths with their units on the axes over the explored ranges, the zero-margin
    # line of every check that fails somewhere in the grid, labelled, and the spec's point
    texts = svg_texts(plot.read_text(encoding="utf-8"))
    x = _ticks(texts, "actuators.front.gear.ratio [-]")
    y = _ticks(texts, "actuators.front.motor.torque_constant [N*m/A]")
    assert (x[0], x[-1]) == (100.0, 400.0) and 0.08 <= y[0] < y[-1] <= 0.25 and y[-1] - y[0] > 0.15
    assert "Feasible region (shaded): every required check passes" in texts
    failing = {f for r in doc["rows"] for f in r["failed"]}
    assert failing and failing <= set(texts) and "spec" in texts
    # n = 100 cannot reach 585 N*m at 40 A for any K_t <= 0.25 (100*0.73*0.25*40 = 730, but the
    # transient model's torque needs K_t >= 585/(100*0.73*40) = 0.2003 and the torque rate then fails)
    row100 = [r for r in doc["rows"] if r["values"][0] == 100.0]
    assert all(not r["passed"] for r in row100)
    # a row below the current-limit torque names that check
    low = next(r for r in doc["rows"] if r["values"] == [100.0, 0.08])
    assert "front.torque_at_current_limit" in low["failed"]


def test_explore_usage_errors(run_cli):
    res = run_cli(["explore", "--vary", "actuators.front.gear.ratio=300:100"])
    assert res.exit_code == 2 and "low to high" in res.stderr
    res = run_cli(["explore", "--vary", "actuators.front.gear.eta_p=0.5:1.2"])
    assert res.exit_code == 2 and "outside the field's limits" in res.stderr
    res = run_cli(["explore", "--vary", "simulation.step_dt=1:2"])
    assert res.exit_code == 2
    res = run_cli(["explore", "--vary", "actuators.rear.overrides.torque.value=200:300"])
    assert res.exit_code == 2 and "not set in the spec" in res.stderr


def test_plots_of_tolerance_and_one_path_explore(cfg, kt_normal, tmp_path):
    pytest.importorskip("matplotlib")
    from asc_sizing.design import explore
    from asc_sizing.output.figures.design import PlotError, save_explore_plot, save_tolerance_plot

    _spec, r = kt_normal
    save_tolerance_plot(r, tmp_path / "t.svg")
    texts = svg_texts((tmp_path / "t.svg").read_text(encoding="utf-8"))
    varying = [c for c in r.checks if c["sobol"] is not None]  # the checks K_t moves
    # a tornado per varying check, in the check's own unit, a bar per toleranced value
    tornados = sorted(t for t in texts if t.endswith(": tornado of the margin"))
    assert tornados == sorted(f"{c['axle']}.{c['id']}: tornado of the margin" for c in varying)
    assert texts.count("front.motor.torque_constant") == len(varying)
    assert {"margin [N·m]", "margin [N·m/s]"} <= set(texts)
    # one histogram per varying check, titled with its pass probability; the current-limit
    # torque's panel (in N*m) spans the middle 90 % of n eta_p K_t I_max: nominal -/+ 1.645 sd
    titles = [t for t in texts if ": P(pass) " in t]
    assert len(titles) == len(varying)
    c = next(c for c in varying if c["id"] == "torque_at_current_limit")
    title = f"front.torque_at_current_limit: P(pass) {c['pass_probability'] * 100:.1f} %"
    panel = texts[: texts.index(title)]
    x = _ticks(panel, "value [N·m]")
    nom = 139.2 * 0.73 * 0.15 * 40.0
    assert x[0] <= nom * (1 - 1.645 * 0.03) and x[-1] >= nom * (1 + 1.645 * 0.03)
    one = explore.run(cfg, [explore.parse_vary(cfg, f"{FRONT}.gear.ratio=100:300")], points=5)
    save_explore_plot(one, tmp_path / "e.svg")
    texts = svg_texts((tmp_path / "e.svg").read_text(encoding="utf-8"))
    x = _ticks(texts, "actuators.front.gear.ratio [-]")
    assert (x[0], x[-1]) == (100.0, 300.0) and "margin to the limit [%]" in texts
    # a curve per check that fails somewhere on the line: n = 100 misses 585 N*m at 40 A
    # (100*0.73*0.15*40 = 438 N*m), n = 300 the torque rate (the hint test above)
    assert {"front.torque_at_current_limit", "front.torque_rate_model", "spec"} <= set(texts)
    save_explore_plot(one, tmp_path / "e.png")
    png = (tmp_path / "e.png").read_bytes()
    # PNG signature, then the IHDR chunk: 7.5 x 5.5 in at the default 150 dpi
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and (
        int.from_bytes(png[16:20], "big"),
        int.from_bytes(png[20:24], "big"),
    ) == (1125, 825)
    # grid 100, 150, ..., 300 against the passing range 133.6-224.7 of the hint test
    assert [b["runs"] for b in one.boundary()] == [[[150.0, 200.0]]]
    with pytest.raises(PlotError, match=".png or .svg"):
        save_explore_plot(one, tmp_path / "e.pdf")


def test_explore_sobol_sample_is_seeded(cfg):
    pytest.importorskip("scipy")
    from asc_sizing.design import explore

    axes = [explore.parse_vary(cfg, f"{FRONT}.gear.ratio=120:300")]
    a = explore.run(cfg, axes, points=8, sample="sobol", seed=2)
    b = explore.run(cfg, axes, points=8, sample="sobol", seed=2)
    assert a.points.shape == (8, 1) and np.array_equal(a.points, b.points)
    assert ((a.points >= 120) & (a.points <= 300)).all() and a.grid is None and a.boundary() == []


@pytest.mark.slow  # hint search at the temperature corners (about 1.5 s of CPU)
def test_temperature_hint_is_in_spec_values_and_lands_on_the_cold_boundary(cfg):
    """The reference rear torque rate fails at -40 degC (cold magnets raise K_e). The K_t hint of
    that check is a range of the spec's K_t (at 20 degC): at its upper end the cold corner
    passes, 1 % above it fails."""
    from asc_sizing.checks.temperature import evaluate_corners

    hot_cold = _cold_study(cfg)
    sheet = with_hints(hot_cold, build_sheet(hot_cold, "x", b""))
    rear = sheet.actuator("rear")
    assert rear.check("torque_rate_model_temperature").passed is False
    assert rear.check("torque_rate_model_temperature").term("T") == -40.0
    (h,) = [x for x in rear.extra["hints"] if x["parameter"] == "actuators.rear.motor.torque_constant"]
    assert h["temperature"] == -40.0 and h["current"] == pytest.approx(0.15, rel=1e-12)
    k_hi = h["feasible"][1]
    for k, ok in ((k_hi, True), (k_hi * 1.01, False)):
        res = evaluate_corners(apply(hot_cold, {"actuators.rear.motor.torque_constant": k}))
        assert bool(res.batch.axle_passed("rear")[0]) is ok  # corner 0 is -40 degC


def test_explore_marks_points_the_schema_rejects(cfg):
    from asc_sizing.design import explore

    r = explore.run(cfg, [explore.parse_vary(cfg, "targets.roll_angle_at=4:6")], points=5)
    assert r.feasible.tolist() == [True, True, True, False, False]  # beyond blend_start = 5 m/s^2
    assert r.failed(4)[0].startswith("invalid:") and "blend_start" in r.failed(4)[0]
    with pytest.raises(PathError, match="blend_start"):
        evaluate(cfg, {"targets.roll_angle_at": [4.0, 6.0]})


def test_shipped_tolerance_config_loads():
    from pathlib import Path

    from asc_sizing.schema.paths import resolve_tolerances

    spec = load_config(Path(__file__).resolve().parents[1] / "configs" / "tolerances.yaml")[0]
    tol = {t.path: t for t in resolve_tolerances(spec)}
    assert len(tol) == 10
    assert tol["actuators.front.gear.eta_p"].scale == pytest.approx(0.02 * 0.73, rel=1e-12)
    assert (tol["actuators.rear.gear.loss_constant"].lo, tol["actuators.rear.gear.loss_constant"].hi) == (
        pytest.approx(0.01, rel=1e-12),
        pytest.approx(0.03, rel=1e-12),
    )


def test_sobol_indices_of_a_product_against_the_analytic_shares(cfg):
    """n eta_p K_t I_max (tau_b = 0) with eta_p and K_t independent normals of relative sd a and
    b: Var(eta K) / (mu_eta mu_K)^2 = a^2 + b^2 + a^2 b^2, so S_K = b^2/(a^2 + b^2 + a^2 b^2),
    S_eta = a^2/(...), and the total indices add the a^2 b^2 interaction to each."""
    from asc_sizing.design import tolerance

    a, b = 0.03, 0.02
    spec = _with_tolerances(
        cfg,
        {
            f"{FRONT}.gear.eta_p": {"distribution": "normal", "sd": "3 %"},
            f"{FRONT}.motor.torque_constant": {"distribution": "normal", "sd": "2 %"},
        },
    )
    r = tolerance.run(spec, samples=64, seed=7, sobol_base=1024)
    (c,) = [c for c in r.checks if c["axle"] == "front" and c["id"] == "torque_at_current_limit"]
    var = a**2 + b**2 + a**2 * b**2
    s_eta, s_k = c["sobol"][f"{FRONT}.gear.eta_p"], c["sobol"][f"{FRONT}.motor.torque_constant"]
    assert s_eta["first"] == pytest.approx(a**2 / var, abs=0.03)  # 0.692
    assert s_k["first"] == pytest.approx(b**2 / var, abs=0.03)  # 0.308
    assert s_eta["total"] == pytest.approx((a**2 + a**2 * b**2) / var, abs=0.03)
    assert s_k["total"] == pytest.approx((b**2 + a**2 * b**2) / var, abs=0.03)
    for s, share in ((s_eta, a**2 / var), (s_k, b**2 / var)):  # the bootstrap interval holds the share
        assert s["first_ci95"][0] <= share <= s["first_ci95"][1] and 0.0 < s["first_ci95"][1] - s["first_ci95"][0] < 0.2
        assert 0.0 <= s["total_ci95"][0] <= s["total"] <= s["total_ci95"][1] <= 1.0


def test_sobol_estimators_match_scipy_and_are_clipped_with_a_note():
    """The point estimates are scipy.stats.sobol_indices' (Saltelli 2010 on centred outputs); at a
    small base sample an index can stray beyond 1, and is then clipped and flagged."""
    from scipy import stats

    from asc_sizing.design.tolerance import _sobol, saltelli_indices

    rng = np.random.default_rng(3)
    n, d = 256, 3
    A, B = rng.random((d, n)), rng.random((d, n))
    AB = np.repeat(A[None], d, axis=0)
    for i in range(d):
        AB[i, i] = B[i]

    def f(x):
        return x[0] + 2.0 * x[1] + 0.1 * x[2] ** 2

    f_A, f_B = f(A)[None], f(B)[None]
    f_AB = np.stack([f(AB[i]) for i in range(d)])[:, None]
    ref = stats.sobol_indices(func={"f_A": f_A, "f_B": f_B, "f_AB": f_AB}, n=n)
    mean = np.mean(np.concatenate([f_A, f_B], axis=1))
    first, total = saltelli_indices(f_A - mean, f_B - mean, f_AB - mean)
    np.testing.assert_allclose(first[:, 0], ref.first_order, rtol=1e-12)
    np.testing.assert_allclose(total[:, 0], ref.total_order, rtol=1e-12)

    class P:
        def __init__(self, path):
            self.path = path

    out = _sobol([P("x0"), P("x1"), P("x2")], f_A, f_B, f_AB, n, seed=0)[0]
    assert [out[p]["first"] for p in ("x0", "x1")] == pytest.approx(list(np.clip(ref.first_order[:2], 0, 1)))
    assert _sobol([P("x0"), P("x1"), P("x2")], f_A, f_B, f_AB, n, seed=0)[0] == out  # seeded: reproducible
    small = 8  # too few rows: the estimates stray outside [0, 1]
    f_A8, f_B8, f_AB8 = f_A[:, :small], f_B[:, :small].copy(), f_AB[:, :, :small]
    f_B8[0, 0] += 3.0  # an outlier
    m8 = np.mean(np.concatenate([f_A8, f_B8], axis=1))
    raw_first, raw_total = saltelli_indices(f_A8 - m8, f_B8 - m8, f_AB8 - m8)
    outside = [not (0 <= raw_first[i, 0] <= 1 and 0 <= raw_total[i, 0] <= 1) for i in range(d)]
    assert any(outside)
    clipped = _sobol([P("x0"), P("x1"), P("x2")], f_A8, f_B8, f_AB8, small, seed=0)[0]
    for i, p in enumerate(("x0", "x1", "x2")):
        s = clipped[p]
        assert 0.0 <= s["first"] <= 1.0 and 0.0 <= s["total"] <= 1.0
        assert s["clipped"] == outside[i]


def test_a_stiffness_failure_reads_as_it_fails_and_hints_the_inputs_of_its_relation(cfg):
    """gamma_f = 0.26 instead of 0.301: 2 k_t_phi gamma^2 = 2 * 14760 * 0.26^2 N*m/rad = 34.83 N*m/deg,
    outside 49 +/- 4.9 N*m/deg. The detail says "outside", and the hints vary the relation's own
    inputs: k_t_phi and gamma pass where 2 k_t_phi gamma^2 lies in [44.1, 53.9] N*m/deg, by hand."""
    spec = apply(cfg, {"vehicle.front.transmission_ratio": 0.26})
    sheet = with_hints(spec, build_sheet(spec, "x", b""))
    c = sheet.actuator("front").check("total_stiffness_consistency")
    assert c.passed is False and c.value == pytest.approx(2 * 14760 * 0.26**2 * math.pi / 180, rel=1e-9)
    assert "= 34.83 N*m/deg outside 49 +/- 4.9 N*m/deg" in c.detail and "within" not in c.detail
    hints = {h["parameter"]: h for h in sheet.actuator("front").extra["hints"]}
    assert set(hints) == {
        "vehicle.front.torsion_roll_rate",
        "vehicle.front.transmission_ratio",
        f"{FRONT}.stiffness.total",
    }
    band = np.array([49 - 4.9, 49 + 4.9]) * 180 / math.pi  # [N*m/rad]
    k_lo, k_hi = hints["vehicle.front.torsion_roll_rate"]["feasible"]
    assert (k_lo, k_hi) == pytest.approx(tuple(band / (2 * 0.26**2)), rel=2e-3)  # 18690 .. 22840 N*m/rad
    g_lo, g_hi = hints["vehicle.front.transmission_ratio"]["feasible"]
    assert (g_lo, g_hi) == pytest.approx(tuple(np.sqrt(band / (2 * 14760))), rel=2e-3)  # 0.2926 .. 0.3234
    # the specified stiffness alone cannot fix it: at 34.8 N*m/deg the bar is too soft for the torque rate
    total = hints[f"{FRONT}.stiffness.total"]
    assert total["feasible"] is None and "torque_rate_model" in total["limited_by"][0]
