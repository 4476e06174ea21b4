"""Invariants of the sizing equations (Eqs. 1-15, Fig. 4) that hold for any input, by hypothesis."""

from __future__ import annotations

import math
import os
from functools import cache

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from asc_sizing.engine import roll
from asc_sizing.engine.torques import actuator_torques, hold_acceleration, roll_curve, torques_at
from asc_sizing.schema.loader import load_config
from asc_sizing.sheet.build import build_sheet

# examples per property: 25 in the default tier, more with ASC_PROPERTY_EXAMPLES (e.g. 500)
PROPERTY = settings(max_examples=int(os.environ.get("ASC_PROPERTY_EXAMPLES", "25")), deadline=None, database=None)
DEG = math.pi / 180
CFG, CFG_PATH, CFG_RAW = load_config(None)
AXLES = ("front", "rear")
BLENDS = st.sampled_from(["hold", "smooth"])


def targets(blend: str = "hold", **update):
    return CFG.targets.model_copy(update={"blend": blend, **update})


@cache
def reference_sheet(blend: str):
    cfg = CFG.model_copy(update={"targets": targets(blend)})
    return cfg, build_sheet(cfg, CFG_PATH, CFG_RAW)


def close(a, b, scale, rel=1e-10):
    """``a == b`` to ``rel`` of ``scale`` (the size of the terms that were added up)."""
    return abs(float(a) - float(b)) <= rel * (abs(float(scale)) + 1e-300)


# ------------------------------------------------------------------ Eq. (1)-(4)
vehicle_numbers = st.fixed_dictionaries(
    {
        "W_s": st.floats(300, 4000),
        "h_s": st.floats(0.1, 1.0),
        "K_phi_f": st.floats(5e3, 3e5),
        "K_phi_r": st.floats(5e3, 3e5),
        "alpha": st.floats(0.05, 0.95),
    }
)


@PROPERTY
@given(v=vehicle_numbers, mu=st.floats(-15, 15), phi=st.floats(-0.2, 0.2))
def test_front_plus_rear_active_moment_is_eq1_total(v, mu, phi):
    W_s, h_s, K_f, K_r, alpha = v["W_s"], v["h_s"], v["K_phi_f"], v["K_phi_r"], v["alpha"]
    M_af = roll.front_active_roll_moment(mu, phi, W_s, h_s, K_f, K_r, alpha)
    M_ar = roll.rear_active_roll_moment(M_af, alpha)
    total = roll.total_active_roll_moment(mu, phi, W_s, h_s, K_f + K_r)
    scale = abs(mu * W_s * h_s) + abs(W_s * roll.G0 * h_s * phi) + abs((K_f + K_r) * phi)
    assert close(M_af + M_ar, total, scale / alpha)
    # Eq. (1) itself: spring moment + active moments balance the inertial and gravity moments
    assert close((K_f + K_r) * phi + M_af + M_ar, mu * W_s * h_s + W_s * roll.G0 * h_s * phi, scale / alpha)
    # Eq. (3): the split follows alpha
    assert close(M_af, alpha * total, scale)


@PROPERTY
@given(mu=st.floats(-12, 12), phi=st.floats(-0.1, 0.1), beta=st.floats(0.3, 0.9))
def test_reference_chain_active_moments_sum_to_eq1_total(mu, phi, beta):
    v = CFG.vehicle
    tq = torques_at(v, mu, phi, beta)
    K = v.front.roll_stiffness + v.rear.roll_stiffness
    total = roll.total_active_roll_moment(mu, phi, v.sprung_mass, v.roll_arm, K)
    scale = abs(mu * v.sprung_mass * v.roll_arm) + abs(K * phi) + abs(v.sprung_mass * roll.G0 * v.roll_arm * phi)
    assert close(tq.front.M_a + tq.rear.M_a, total, scale)


def test_passive_gradient_is_eq1_without_active_moment():
    v = CFG.vehicle
    s_p = roll.passive_roll_gradient(v.sprung_mass, v.roll_arm, v.front.roll_stiffness, v.rear.roll_stiffness)
    K = v.front.roll_stiffness + v.rear.roll_stiffness
    total = roll.total_active_roll_moment(4.0, s_p * 4.0, v.sprung_mass, v.roll_arm, K)
    assert abs(total) < 1e-9 * v.sprung_mass * v.roll_arm * 4.0


# ------------------------------------------------------------------ Eqs. (5)-(11)
@PROPERTY
@given(dW_f=st.floats(-1e5, 1e5), dW_r=st.floats(-1e5, 1e5), beta=st.floats(0, 1))
def test_redistribution_conserves_the_total_load_transfer(dW_f, dW_r, beta):
    f, r = roll.redistribute_load_transfer(dW_f, dW_r, beta)
    scale = abs(dW_f) + abs(dW_r)
    assert close(f + r, dW_f + dW_r, scale, rel=1e-12)
    # beta is the front share (Eq. 8): both ends of its range, and the front part moves with it
    f0, r0 = roll.redistribute_load_transfer(dW_f, dW_r, 0.0)
    f1, r1 = roll.redistribute_load_transfer(dW_f, dW_r, 1.0)
    assert f0 == 0.0 and r1 == 0.0 and close(f1, dW_f + dW_r, scale, rel=1e-12)
    assert close(f, f0 + beta * (f1 - f0), scale, rel=1e-12)  # linear between them


@PROPERTY
@given(mu=st.floats(-12, 12), beta=st.floats(0.3, 0.9), blend=BLENDS)
def test_chain_conserves_the_total_load_transfer(mu, beta, blend):
    tq = actuator_torques(CFG.vehicle, targets(blend), mu, beta)
    scale = abs(tq.front.dW) + abs(tq.rear.dW)
    assert close(tq.front.dW_prime + tq.rear.dW_prime, tq.front.dW + tq.rear.dW, scale, rel=1e-12)
    assert close(tq.front.dW_prime, beta * (tq.front.dW + tq.rear.dW), scale, rel=1e-12)


@PROPERTY
@given(mu=st.floats(0.5, 10), phi_deg=st.floats(0, 3))
def test_natural_beta_leaves_the_active_moments_unchanged(mu, phi_deg):
    # Eqs. (10)-(11) invert Eqs. (6)-(7): redistributing with the load split the vehicle already
    # has gives back the active moments of Eqs. (3)-(4)
    v = CFG.vehicle
    phi = phi_deg * DEG
    base = torques_at(v, mu, phi, 0.5)
    natural = float(base.front.dW / (base.front.dW + base.rear.dW))
    tq = torques_at(v, mu, phi, natural)
    for axle in AXLES:
        a = tq.axle(axle)
        scale = abs(a.dW) * (v.front.track + v.rear.track) + abs(a.M_a)
        assert close(a.M_prime, a.M_a, scale, rel=1e-9)


# ------------------------------------------------------------------ target roll curve (Fig. 4)
@st.composite
def roll_targets(draw):
    mu_t = draw(st.floats(1.0, 6.0))
    phi_t = draw(st.floats(0.1, 3.0)) * DEG
    mu_b = mu_t + draw(st.sampled_from([0.0, draw(st.floats(0.0, 3.0))]))
    mu_c = mu_b + draw(st.floats(0.05, 3.0))
    s_p = draw(st.floats(0.1, 10.0)) * phi_t / mu_t  # passive slope either side of the target slope
    return phi_t, mu_t, mu_b, mu_c, s_p


def curve(mu, p, blend):
    phi_t, mu_t, mu_b, mu_c, s_p = p
    return roll.target_roll_angle(mu, phi_t, mu_t, mu_b, mu_c, s_p, blend)


@PROPERTY
@given(p=roll_targets(), blend=BLENDS, mu=st.floats(-20, 20))
def test_roll_curve_is_odd_and_passes_through_the_target(p, blend, mu):
    phi_t, mu_t = p[0], p[1]
    assert curve(-mu, p, blend) == -curve(mu, p, blend)
    assert curve(0.0, p, blend) == 0.0
    assert curve(mu_t, p, blend) == pytest.approx(phi_t, rel=1e-12)
    assert curve(-mu_t, p, blend) == pytest.approx(-phi_t, rel=1e-12)


@PROPERTY
@given(p=roll_targets(), blend=BLENDS)
def test_roll_curve_is_continuous_and_monotonic(p, blend):
    phi_t, mu_t, mu_b, mu_c, s_p = p
    s_t = phi_t / mu_t
    eps = 1e-9
    knots = [mu_b - eps, mu_b, mu_b + eps, mu_c - eps, mu_c, mu_c + eps]
    mu = np.unique(np.concatenate([np.linspace(-2 * mu_c, 2 * mu_c, 801), knots, [-k for k in knots]]))
    phi = curve(mu, p, blend)
    d_mu, d_phi = np.diff(mu), np.diff(phi)
    # the slope stays between the target and the passive slope: monotonic, and no jump anywhere
    tiny = 1e-15
    assert np.all(d_phi >= min(s_t, s_p) * d_mu * (1 - 1e-9) - tiny)
    assert np.all(d_phi <= max(s_t, s_p) * d_mu * (1 + 1e-9) + tiny)


@PROPERTY
@given(p=roll_targets(), blend=BLENDS, a=st.floats(0, 10), b=st.floats(0, 10))
def test_roll_curve_has_the_passive_slope_beyond_the_control_range(p, blend, a, b):
    mu_c, s_p = p[3], p[4]
    mu1, mu2 = mu_c + min(a, b), mu_c + max(a, b)
    for sign in (1, -1):
        rise = curve(sign * mu2, p, blend) - curve(sign * mu1, p, blend)
        assert rise == pytest.approx(sign * s_p * (mu2 - mu1), rel=1e-9, abs=1e-12)


@PROPERTY
@given(p=roll_targets(), a=st.floats(0, 10), b=st.floats(0, 10))
def test_hold_blend_has_the_passive_slope_from_blend_start(p, a, b):
    mu_b, s_p = p[2], p[4]
    mu1, mu2 = mu_b + min(a, b), mu_b + max(a, b)
    rise = curve(mu2, p, "hold") - curve(mu1, p, "hold")
    assert rise == pytest.approx(s_p * (mu2 - mu1), rel=1e-9, abs=1e-12)


@PROPERTY
@given(p=roll_targets())
def test_smooth_blend_has_continuous_slope_and_curvature(p):
    phi_t, mu_t, mu_b, mu_c, s_p = p
    s_t = phi_t / mu_t
    span = mu_c - mu_b
    h = 1e-6 * span

    def left(m):
        return (curve(m, p, "smooth") - curve(m - h, p, "smooth")) / h

    def right(m):
        return (curve(m + h, p, "smooth") - curve(m, p, "smooth")) / h

    tol = 1e-4 * max(s_t, s_p)
    assert left(mu_b) == pytest.approx(s_t, abs=tol)
    assert right(mu_b) == pytest.approx(s_t, abs=tol)
    assert left(mu_c) == pytest.approx(s_p, abs=tol)
    assert right(mu_c) == pytest.approx(s_p, abs=tol)
    # curvature: the central second difference at a knot vanishes with h (it would be
    # ~|s_p - s_t|/h at a kink, as with the hold blend)
    h2 = 1e-3 * span
    for knot in (mu_b, mu_c):
        c = curve(np.array([knot - h2, knot, knot + h2]), p, "smooth")
        second = (c[2] - 2 * c[1] + c[0]) / h2**2
        assert abs(second) <= 1.01 * abs(s_p - s_t) * h2 / span**2 + 1e-6 * max(s_t, s_p) / span


@pytest.mark.parametrize("blend", ["hold", "smooth"])
def test_reference_roll_curve_hits_target_and_ends_on_the_passive_gradient(blend):
    v, t = CFG.vehicle, targets(blend)
    s_p = roll.passive_roll_gradient(v.sprung_mass, v.roll_arm, v.front.roll_stiffness, v.rear.roll_stiffness)
    assert float(roll_curve(v, t, t.roll_angle_at)) == pytest.approx(1.0 * DEG, rel=1e-12)
    mu = np.array([t.control_range_end, 8.0, 12.0])
    phi = roll_curve(v, t, mu)
    assert np.diff(phi) == pytest.approx(s_p * np.diff(mu), rel=1e-9)


# ------------------------------------------------------------------ actuator torques (Eqs. 12-15)
@PROPERTY
@given(
    blend=BLENDS,
    mu=st.lists(st.floats(0, 5.0), min_size=2, max_size=2, unique=True),
    beta=st.floats(0.5, 0.7),
    phi_t_deg=st.floats(0.25, 1.25),
)
def test_active_torque_grows_with_lateral_acceleration_below_blend_start(blend, mu, beta, phi_t_deg):
    # the reference vehicle with a target roll angle well below the passive one (2.7 deg at 5 m/s^2);
    # close to it the rear active torque changes sign at beta = 0.7
    t = targets(blend, roll_angle=phi_t_deg * DEG)
    lo, hi = sorted(mu)
    tq = actuator_torques(CFG.vehicle, t, np.array([0.0, lo, hi]), beta)
    for axle in AXLES:
        m_a = tq.axle(axle).m_a
        assert m_a[0] == 0.0
        assert m_a[2] > m_a[1], (axle, m_a)


@PROPERTY
@given(mu=st.floats(0, 5.5), beta=st.floats(0.3, 0.9))
def test_smooth_blend_front_active_moment_rises_to_the_control_range_end(mu, beta):
    # Eq. (4) on the smooth curve: M_af grows while the roll gradient is below the passive one
    t = targets("smooth")
    tq = actuator_torques(CFG.vehicle, t, np.array([mu, t.control_range_end]), beta)
    assert tq.front.M_a[1] >= tq.front.M_a[0] * (1 - 1e-12)


@PROPERTY
@given(
    blend=BLENDS,
    mu=st.floats(-15, 15),
    b1=st.floats(0.2, 0.9),
    b2=st.floats(0.2, 0.9),
    lam=st.floats(0, 1),
)
def test_torques_are_linear_in_beta(blend, mu, b1, b2, lam):
    t = targets(blend)
    betas = np.array([b1, b2, lam * b1 + (1 - lam) * b2])
    tq = actuator_torques(CFG.vehicle, t, mu, betas)
    for axle in AXLES:
        a = tq.axle(axle)
        for name in ("m_a", "T_a", "m_phi", "M_prime", "dW_prime"):
            x = np.broadcast_to(getattr(a, name), betas.shape)
            scale = abs(x[0]) + abs(x[1]) + 1.0
            assert close(x[2], lam * x[0] + (1 - lam) * x[1], scale, rel=1e-11), (axle, name)


@PROPERTY
@given(blend=BLENDS, a=st.floats(0, 15), b=st.floats(0, 15), beta=st.floats(0.3, 0.9))
def test_active_torque_is_held_beyond_the_hold_point(blend, a, b, beta):
    # hold: m_a is constant from blend_start on; smooth: from the end of the control range on.
    # The torsion spring still adds its passive torque as the body rolls on (Eq. 15).
    t = targets(blend)
    mu_h = hold_acceleration(t)
    assert mu_h == (t.blend_start if blend == "hold" else t.control_range_end)
    mu = np.array([mu_h, mu_h + min(a, b), mu_h + max(a, b)])
    tq = actuator_torques(CFG.vehicle, t, mu, beta)
    neg = actuator_torques(CFG.vehicle, t, -mu, beta)
    v = CFG.vehicle
    s_p = roll.passive_roll_gradient(v.sprung_mass, v.roll_arm, v.front.roll_stiffness, v.rear.roll_stiffness)
    for axle in AXLES:
        x, spec = tq.axle(axle), v.axle(axle)
        assert x.m_a[1] == x.m_a[0] and x.m_a[2] == x.m_a[0]
        assert np.array_equal(neg.axle(axle).m_a, -x.m_a)  # left turns mirror right turns
        passive = spec.transmission_ratio * 2 * spec.torsion_roll_rate * s_p * (mu[2] - mu[1])
        assert close(x.T_a[2] - x.T_a[1], passive, abs(x.T_a[2]) + abs(x.T_a[1]), rel=1e-10)


def test_hold_blend_active_torque_is_constant_right_after_blend_start():
    t = targets("hold")
    mu = np.linspace(t.blend_start, t.limit_lateral_acceleration, 11)
    for beta in t.beta_table:
        tq = actuator_torques(CFG.vehicle, t, mu, beta)
        for axle in AXLES:
            assert np.ptp(tq.axle(axle).m_a) == 0.0
            assert np.all(np.diff(tq.axle(axle).T_a) > 0)


# ------------------------------------------------------------------ the sheet takes the worst case
@PROPERTY
@given(blend=BLENDS, mu=st.floats(0, 5.5), beta=st.floats(0.5, 0.7))
def test_torque_requirement_is_the_peak_over_control_and_beta_range(blend, mu, beta):
    cfg, sheet = reference_sheet(blend)
    tq = actuator_torques(cfg.vehicle, cfg.targets, mu, beta)
    for axle in AXLES:
        peak = sheet.actuator(axle).requirement("torque").computed
        # the sheet searches a 0.01 m/s^2 grid; between grid points the smooth curve can add
        # at most a fraction of a N*m
        slack = 0.0 if blend == "hold" else 0.05
        assert float(tq.axle(axle).m_a) <= peak + slack


@PROPERTY
@given(blend=BLENDS, beta=st.floats(0.5, 0.7))
def test_holding_check_takes_the_worst_beta(blend, beta):
    cfg, sheet = reference_sheet(blend)
    t = cfg.targets
    for axle in AXLES:
        g = cfg.actuator(axle).gear
        (chk,) = [c for c in sheet.actuator(axle).checks if c.id == "holding_torque"]
        T_a = float(actuator_torques(cfg.vehicle, t, t.limit_lateral_acceleration, beta).axle(axle).T_a)
        assert g.eta_p * g.eta_n * T_a <= chk.limit * (1 + 1e-12)
