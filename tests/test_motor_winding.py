"""Slot/pole rules of the tooth-coil winding: winding factor, cogging periods, frequency."""

from __future__ import annotations

import math

import pytest

from asc_sizing.motor import winding


@pytest.mark.parametrize("P", [4, 6, 8, 10, 12, 14, 16, 20])
def test_paper_rule_gives_one_and_a_half_slots_per_pole_and_k_w_sqrt3_over_2(P):
    N_s = winding.slots_for_poles(P)
    assert N_s == 1.5 * P
    # q = 1/2: coil span 2/3 of a pole pitch, every phase coil in phase -> k_w1 = sin(60 deg)
    assert winding.winding_factor(N_s, P // 2) == pytest.approx(math.sqrt(3) / 2, abs=1e-12)


@pytest.mark.parametrize(
    ("N_s", "p", "k_w"),
    [
        # textbook tooth-coil values: 9/8 and 18/16 -> 0.945, 12/10 and 12/14 -> 0.933
        (9, 4, 0.9452),
        (18, 8, 0.9452),
        (12, 5, 0.9330),
        (12, 7, 0.9330),
    ],
)
def test_winding_factor_of_other_tooth_coil_windings(N_s, p, k_w):
    assert winding.winding_factor(N_s, p) == pytest.approx(k_w, abs=5e-5)


def test_every_phase_gets_the_same_number_of_coils():
    for N_s, p in [(12, 4), (9, 4), (12, 5), (24, 10)]:
        layout = winding.tooth_coil_layout(N_s, p)
        counts = [sum(1 for ph, _ in layout if ph == k) for k in range(3)]
        assert counts == [N_s // 3] * 3


def test_unbalanced_combination_is_rejected():
    with pytest.raises(ValueError, match="balanced"):
        winding.winding_factor(12, 6)  # 12 slots, 12 poles
    with pytest.raises(ValueError, match="even"):
        winding.slots_for_poles(7)


@pytest.mark.parametrize(("N_s", "P", "N_L"), [(6, 4, 12), (9, 6, 18), (12, 8, 24), (15, 10, 30), (9, 8, 72)])
def test_cogging_periods_are_the_least_common_multiple(N_s, P, N_L):
    assert winding.cogging_periods(N_s, P) == N_L
    assert N_L % N_s == 0 and N_L % P == 0


def test_electrical_frequency_hand_value():
    # 4 pole pairs at 1000 rpm: 4 * 1000 / 60 = 66.67 Hz
    assert winding.electrical_frequency(4, 1000 * 2 * math.pi / 60) == pytest.approx(200.0 / 3.0, rel=1e-12)
