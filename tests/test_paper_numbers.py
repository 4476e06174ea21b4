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
from asc_sizing.sheet.build import build_sheet
from asc_sizing.spec.loader import load_config

DEG = math.pi / 180


@pytest.fixture(scope="module")
def cfg():
    return load_config(None)[0]


@pytest.fixture(scope="module")
def sheet(cfg):
    c, path, raw = load_config(None)
    return build_sheet(c, path, raw)


def test_fig7_front_active_torque_at_beta_052(cfg):
    # Table 1: phi = 0.01745 rad at 5 m/s^2; Fig. 7: maximum m_af = 390 N*m at beta = 0.52.
    t = torques_at(cfg.vehicle, 5.0, 0.01745, 0.52)
    assert float(t.front.m_a) == pytest.approx(390.0, rel=0.01)  # computed 387.1 N*m
    # the same value from the target roll curve (1 deg at 5 m/s^2)
    t2 = actuator_torques(cfg.vehicle, cfg.targets, 5.0, 0.52)
    assert float(t2.front.m_a) == pytest.approx(387.1, abs=0.1)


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
    assert float(t5.front.m_a) == pytest.approx(650.9, abs=0.5)
    tn = actuator_torques(cfg.vehicle, cfg.targets, 0.5 * 9.80665, 0.7)
    assert float(tn.front.m_a) == pytest.approx(638.3, abs=0.5)


def test_sheet_front_rows(sheet):
    a = sheet.actuator("front")
    tq = a.requirement("torque")
    assert tq.computed == pytest.approx(650.9, abs=0.5)
    assert tq.basis["beta"] == pytest.approx(0.7) and tq.basis["a_y"] == pytest.approx(5.0)
    assert tq.value == 585.0 and tq.override is not None
    tr = a.requirement("torque_rate")
    assert tr.computed == pytest.approx(1.4 * 638.3 / 0.5, rel=0.002)  # 1787 N*m/s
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
    assert tq.computed == pytest.approx(255.9, abs=0.5)


def test_holding_check_front(sheet, cfg):
    c = {c.id: c for c in sheet.actuator("front").checks}["holding_torque"]
    # T_af at 10 m/s^2 for the worst beta (0.7), by the chain with the actuators holding their
    # active moment from 5 m/s^2 on
    t = actuator_torques(cfg.vehicle, cfg.targets, 10.0, 0.7)
    assert c.limit == pytest.approx(0.73 * 0.51 * float(t.front.T_a), rel=1e-9)
    assert c.limit == pytest.approx(455.2, abs=0.5)
    assert c.passed is True


def test_fig7_T_af_at_vehicle_limit(cfg):
    # Sec. 2.1.4 a quotes T_af = 720 N*m at 10 m/s^2 (beta = 0.52); the chain gives 959 N*m
    t = actuator_torques(cfg.vehicle, cfg.targets, 10.0, 0.52)
    assert float(t.front.T_a) == pytest.approx(959.0, abs=1.0)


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
