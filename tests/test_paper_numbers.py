"""The paper's quoted numbers (Sec. 2.1) against the printed equations, with stated tolerances.

Where the printed equations do not give the quoted number, the test asserts what the equations
give and the gap is explained in docs/paper-reproduction.md.
"""

import math

import numpy as np
import pytest

from asc_sizing import gear
from asc_sizing.engine import holding, rate, roll, stiffness
from asc_sizing.engine.torques import actuator_torques, torques_at
from asc_sizing.schema.loader import load_config

DEG = math.pi / 180

# ---------------------------------------------------------------------------- independent model
# Eqs. (1)-(15) written out again with plain floats from Table 1 (typed here, not read through the
# loader), so the package's numbers are checked against a second, separate implementation.
G = 9.80665
W_S, H_S, WHEELBASE, L_F, L_R = 1762.0, 0.452, 2.85, 1.304, 1.546
FRONT = {"d": 1.536, "h": 0.084, "K": 48380.0, "k_t": 14760.0, "gamma": 0.301}
REAR = {"d": 1.546, "h": 0.09035, "K": 44330.0, "k_t": 13524.0, "gamma": 0.195}


def hand_chain(mu: float, phi: float, beta: float) -> dict[str, float]:
    """m_a and the passive part of T_a of both axles at (mu, phi, beta), step by step."""
    K_sum = FRONT["K"] + REAR["K"]
    alpha = FRONT["K"] / K_sum  # Eq. (3)
    M_total = mu * W_S * H_S - phi * (K_sum - W_S * G * H_S)  # Eq. (1) solved for M_af + M_ar
    M = {"f": alpha * M_total, "r": (1.0 - alpha) * M_total}  # Eqs. (3)-(5)
    axles = {"f": (FRONT, L_R), "r": (REAR, L_F)}
    dW = {
        x: (a["K"] * phi + M[x]) / a["d"] + mu * W_S * l_o * a["h"] / (a["d"] * WHEELBASE)
        for x, (a, l_o) in axles.items()
    }
    total = dW["f"] + dW["r"]
    dWp = {"f": beta * total, "r": (1.0 - beta) * total}  # Eqs. (8)-(9)
    out = {}
    for x, (a, l_o) in axles.items():
        Mp = dWp[x] * a["d"] - mu * W_S * l_o / WHEELBASE * a["h"] - a["K"] * phi  # Eqs. (10)-(11)
        out[f"m_a{x}"] = a["gamma"] * Mp  # Eqs. (12)-(13)
        out[f"passive{x}"] = a["gamma"] * 2.0 * a["k_t"] * phi  # the torsion part of Eq. (15)
    return out


def hand_roll(mu: float) -> float:
    """Target roll angle [rad] of the reference (1 deg at 5 m/s^2, hold from 5 m/s^2)."""
    s_p = W_S * H_S / (FRONT["K"] + REAR["K"] - W_S * G * H_S)  # Eq. (1) with no active moment
    return mu * DEG / 5.0 if mu <= 5.0 else DEG + s_p * (mu - 5.0)


def hand_T_a_at_limit(beta: float, x: str = "f") -> float:
    """T_a (Eq. 15) at 10 m/s^2: the active moment held from 5 m/s^2, the roll angle passive."""
    held = hand_chain(5.0, hand_roll(5.0), beta)[f"m_a{x}"]
    return held + hand_chain(10.0, hand_roll(10.0), beta)[f"passive{x}"]


# Regression goldens: these numbers were copied from the tool's own output (the "computed" column
# of docs/paper-reproduction.md). They detect a change of the tool, not an error; each is also
# checked against the independent model above.
GOLDEN_M_AF_052 = 387.1  # m_af at 5 m/s^2, 1 deg, beta = 0.52 [N*m]
GOLDEN_M_AF_07 = 650.9  # m_af at 5 m/s^2, beta = 0.7 [N*m]
GOLDEN_M_AF_07_NORMAL = 638.3  # m_af at 0.5 g, beta = 0.7 [N*m]
GOLDEN_M_AR_05 = 255.9  # m_ar at 5 m/s^2, beta = 0.5 [N*m]
GOLDEN_HOLD_LIMIT = 455.2  # Eq. (19) right-hand side at 10 m/s^2 [N*m]
GOLDEN_T_AF_LIMIT_052 = 958.9  # T_af at 10 m/s^2, beta = 0.52 [N*m]


def test_regression_goldens_agree_with_the_independent_model():
    assert hand_chain(5.0, 0.01745, 0.52)["m_af"] == pytest.approx(GOLDEN_M_AF_052, abs=0.05)
    assert hand_chain(5.0, DEG, 0.7)["m_af"] == pytest.approx(GOLDEN_M_AF_07, abs=0.05)
    assert hand_chain(0.5 * G, hand_roll(0.5 * G), 0.7)["m_af"] == pytest.approx(GOLDEN_M_AF_07_NORMAL, abs=0.05)
    assert hand_chain(5.0, DEG, 0.5)["m_ar"] == pytest.approx(GOLDEN_M_AR_05, abs=0.05)
    assert 0.73 * 0.51 * hand_T_a_at_limit(0.7) == pytest.approx(GOLDEN_HOLD_LIMIT, abs=0.05)
    assert hand_T_a_at_limit(0.52) == pytest.approx(GOLDEN_T_AF_LIMIT_052, abs=0.05)


@pytest.fixture(scope="module")
def cfg():
    return load_config(None)[0]


@pytest.fixture(scope="module")
def sheet(embedded_sheet):
    return embedded_sheet[3]


def test_fig7_front_active_torque_at_beta_052(cfg):
    # Table 1: phi = 0.01745 rad at 5 m/s^2; Fig. 7: maximum m_af = 390 N*m at beta = 0.52.
    t = torques_at(cfg.vehicle, 5.0, 0.01745, 0.52)
    assert float(t.front.m_a) == pytest.approx(390.0, rel=0.01)  # the paper's figure; computed 387.1 N*m
    assert float(t.front.m_a) == pytest.approx(hand_chain(5.0, 0.01745, 0.52)["m_af"], rel=1e-12)
    # the same value from the target roll curve (1 deg at 5 m/s^2)
    t2 = actuator_torques(cfg.vehicle, cfg.targets, 5.0, 0.52)
    assert float(t2.front.m_a) == pytest.approx(hand_chain(5.0, DEG, 0.52)["m_af"], rel=1e-12)
    assert float(t2.front.m_a) == pytest.approx(GOLDEN_M_AF_052, abs=0.05)


def test_eq4_front_active_roll_moment_hand_calculation(cfg):
    v = cfg.vehicle
    # alpha [mu W_s h_s - phi (K_f + K_r - W_s g h_s)] by hand with alpha = 48380/92710
    alpha = 48380 / (48380 + 44330)
    hand = alpha * (5 * 1762 * 0.452 - 0.01745 * (48380 + 44330 - 1762 * 9.80665 * 0.452))
    got = roll.front_active_roll_moment(5.0, 0.01745, v.sprung_mass, v.roll_arm, 48380, 44330, v.alpha)
    assert got == pytest.approx(hand, rel=1e-12)
    assert got == pytest.approx(1304.9, abs=0.1)


def test_eq17_holding_magnification():
    assert holding.holding_torque_magnification(0.73, 0.51) == pytest.approx(2.69, abs=0.005)


def test_eq19_paper_right_hand_side():
    # 720 N*m / 2.69 = 268 N*m
    assert holding.min_active_torque_for_holding(0.73, 0.51, 720.0) == pytest.approx(268.0, abs=0.5)


def test_eq16_and_eq18():
    assert gear.active_torque_from_motor(0.73, 200, 5.0) == pytest.approx(730.0)
    assert holding.reduced_holding_motor_torque(0.73, 0.51, 6.0) == pytest.approx(6.0 / 2.686, rel=1e-3)


def test_torque_rate_from_paper_figures():
    # Sec. 2.1.4 b: 501 N*m x 1.4 g/s / 0.5 g = 1400 N*m/s
    g = 9.80665
    jerk = rate.lateral_jerk(150 * DEG, 150 * DEG, 1.4 * g)
    assert rate.required_torque_rate(jerk, 501.0, 0.5 * g) == pytest.approx(1400.0, rel=0.005)


def test_printed_equations_at_beta_07(cfg):
    # The paper quotes 585 N*m at 5 m/s^2 and 501 N*m at 0.5 g for beta = 0.7; the printed
    # equations give 651 and 638 N*m (gap explained in docs/paper-reproduction.md).
    t5 = actuator_torques(cfg.vehicle, cfg.targets, 5.0, 0.7)
    assert float(t5.front.m_a) == pytest.approx(hand_chain(5.0, DEG, 0.7)["m_af"], rel=1e-12)
    assert float(t5.front.m_a) == pytest.approx(GOLDEN_M_AF_07, abs=0.05)
    tn = actuator_torques(cfg.vehicle, cfg.targets, 0.5 * G, 0.7)
    assert float(tn.front.m_a) == pytest.approx(hand_chain(0.5 * G, hand_roll(0.5 * G), 0.7)["m_af"], rel=1e-12)
    assert float(tn.front.m_a) == pytest.approx(GOLDEN_M_AF_07_NORMAL, abs=0.05)


def test_sheet_front_rows(sheet):
    a = sheet.actuator("front")
    tq = a.requirement("torque")
    assert tq.computed == pytest.approx(hand_chain(5.0, DEG, 0.7)["m_af"], rel=1e-12)
    assert tq.basis["beta"] == pytest.approx(0.7) and tq.basis["a_y"] == pytest.approx(5.0)
    assert tq.value == 585.0 and tq.override is not None
    tr = a.requirement("torque_rate")
    # Sec. 2.1.4 b: jerk 1.4 g/s (150 deg/s) x m_af(0.5 g) / 0.5 g
    m_normal = hand_chain(0.5 * G, hand_roll(0.5 * G), 0.7)["m_af"]
    assert tr.computed == pytest.approx(1.4 * G * m_normal / (0.5 * G), rel=1e-12)  # 1787 N*m/s
    assert tr.value == 1400.0
    st = a.requirement("total_stiffness")
    assert st.value == pytest.approx(49.0)
    assert st.computed == pytest.approx(2 * 14760 * 0.301**2 * DEG, rel=1e-9)  # 46.68 N*m/deg
    assert a.requirement("diameter").value == pytest.approx(103.0)
    assert a.requirement("length").value == pytest.approx(290.0)


def test_sheet_rear_peaks_at_beta_min(sheet):
    tq = sheet.actuator("rear").requirement("torque")
    assert tq.basis["beta"] == pytest.approx(0.5)
    assert tq.basis["a_y"] == pytest.approx(5.0)
    assert tq.computed == pytest.approx(hand_chain(5.0, DEG, 0.5)["m_ar"], rel=1e-12)
    assert tq.computed == pytest.approx(GOLDEN_M_AR_05, abs=0.05)


def test_holding_check_front(sheet, cfg):
    c = {c.id: c for c in sheet.actuator("front").checks}["holding_torque"]
    # Eq. (19) with T_af at 10 m/s^2 for the worst beta (0.7), from the independent model with
    # the actuators holding their active moment from 5 m/s^2 on
    assert c.limit == pytest.approx(0.73 * 0.51 * hand_T_a_at_limit(0.7), rel=1e-12)
    assert c.limit == pytest.approx(GOLDEN_HOLD_LIMIT, abs=0.05)
    assert c.passed is True


def test_fig7_T_af_at_vehicle_limit(cfg):
    # Sec. 2.1.4 a quotes T_af = 720 N*m at 10 m/s^2 (beta = 0.52); the chain gives 959 N*m
    t = actuator_torques(cfg.vehicle, cfg.targets, 10.0, 0.52)
    assert float(t.front.T_a) == pytest.approx(hand_T_a_at_limit(0.52), rel=1e-12)
    assert float(t.front.T_a) == pytest.approx(GOLDEN_T_AF_LIMIT_052, abs=0.05)


def test_total_stiffness_relation():
    assert stiffness.actuator_total_stiffness(14760, 0.301) * DEG == pytest.approx(46.68, abs=0.01)


def test_beta_table_has_fig8_shape(sheet):
    t = sheet.actuator("front").beta_table
    assert t.beta == (0.52, 0.6, 0.7)
    m = np.array(t.m_a)
    i5 = t.a_y.index(5.0)
    # rises to the blend start, then held: the peak of each curve is at 5 m/s^2
    assert np.all(np.diff(m[:, : i5 + 1], axis=1) > 0)
    assert np.allclose(m[:, i5:], m[:, [i5]])
    # higher beta, more front torque
    assert np.all(np.diff(m[:, i5]) > 0)
