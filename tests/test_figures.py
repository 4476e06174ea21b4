"""Figure functions draw the result's numbers: the curve points of each figure equal the result
object's arrays, and the results themselves match hand calculations and the paper."""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest
from conftest import needs

from asc_sizing.engine.curves import jerk_curve, roll_curves, torque_curves
from asc_sizing.output.figures import model as model_figs
from asc_sizing.output.figures import sizing
from asc_sizing.output.figures._backend import Stamp, close_figure, figure_bytes
from asc_sizing.report.runs import model_runs

pytestmark = needs("matplotlib")

REFERENCE_YAML = Path(__file__).resolve().parents[1] / "configs" / "reference.yaml"

DEG = 180.0 / math.pi


@pytest.fixture(scope="module")
def ref(reference_sheet):
    return reference_sheet


@pytest.fixture(scope="module")
def stamp(ref):
    _, path, raw, _ = ref
    return Stamp.of(path, raw, "front")


@pytest.fixture(scope="module")
def runs(ref):
    return model_runs(ref[0], "front")


def _line(fig, gid):
    hits = [ln for ax in fig.axes for ln in ax.get_lines() if ln.get_gid() == gid]
    assert len(hits) == 1, f"{gid}: {len(hits)} lines"
    return hits[0]


def test_fig4_target_and_passive_roll_by_hand(ref, stamp):
    cfg = ref[0]
    c = roll_curves(cfg)
    # hand calculation, Table 1: passive gradient W_s*h_s/(K_f + K_r - W_s*g*h_s)
    s_p = 1762 * 0.452 / (48380 + 44330 - 1762 * 9.80665 * 0.452) * DEG  # [deg/(m/s^2)]
    assert s_p == pytest.approx(0.537, abs=0.001)  # docs/paper-reproduction.md
    below = c.mu <= 5.0
    assert np.allclose(c.phi_target[below], c.mu[below] / 5.0, atol=1e-12)  # 1 deg at 5 m/s^2
    assert np.allclose(c.phi_passive, s_p * c.mu, rtol=1e-12)
    # "hold": beyond 5 m/s^2 the passive gradient from 1 deg on: 3.69 deg at 10 m/s^2
    assert c.phi_target[-1] == pytest.approx(1.0 + s_p * 5.0, rel=1e-9)
    assert c.phi_target[-1] == pytest.approx(3.69, abs=0.01)
    fig = sizing.fig04_target_roll(c, stamp)
    assert np.array_equal(_line(fig, "target").get_ydata(), c.phi_target)
    assert np.array_equal(_line(fig, "passive").get_xdata(), c.mu)
    # the shaded blend region is labelled with the spec's blend (reference.yaml: hold)
    assert "blend (hold)" in [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    close_figure(fig)


def test_fig7_fig8_curves_are_the_sheet_numbers(ref, stamp):
    cfg, _, _, sheet = ref
    c = torque_curves(cfg, sheet, "front")
    assert tuple(c.beta) == (0.52, 0.6, 0.7)
    k052, j5 = 0, int(np.argmin(abs(c.mu - 5.0)))
    assert c.mu[j5] == pytest.approx(5.0)
    assert c.m_a[k052, j5] == pytest.approx(390.0, rel=0.01)  # Fig. 7 of the paper: 390 N*m
    # Eq. (19) right-hand side by hand: eta_p*eta_n*T_a = 0.73*0.51*T_a
    assert np.allclose(c.holding_limit, 0.73 * 0.51 * c.T_a, rtol=1e-12)
    # Eq. (15) minus Eq. (12): T_a - m_a = gamma*2*k_t*phi (the torsion spring's passive torque)
    phi = roll_curves(cfg, points=c.mu.size).phi_target / DEG
    assert np.allclose(c.T_a - c.m_a, 0.301 * 2 * 14760 * phi[None, :], rtol=1e-9, atol=1e-9)
    # Eq. (14) minus Eq. (15): m_phi - T_a = gamma*2*k_c*phi (the coil springs' share)
    assert np.allclose(c.m_phi - c.T_a, 0.301 * 2 * 10440 * phi[None, :], rtol=1e-9, atol=1e-9)
    req = sheet.actuator("front").requirement("torque")
    assert c.requirement == (req.basis["beta"], req.basis["a_y"], req.computed)
    assert c.effective == 585.0
    fig7 = sizing.fig07_actuator_torques((c,), stamp)
    for k in range(c.beta.size):
        assert np.array_equal(_line(fig7, f"front-m_a-{k}").get_ydata(), c.m_a[k])
        assert np.array_equal(_line(fig7, f"front-T_a-{k}").get_ydata(), c.T_a[k])
        assert np.array_equal(_line(fig7, f"front-m_phi-{k}").get_ydata(), c.m_phi[k])
    close_figure(fig7)
    fig8 = sizing.fig08_active_torque((c,), stamp)
    pt = _line(fig8, "front-requirement")
    assert (pt.get_xdata()[0], pt.get_ydata()[0]) == (req.basis["a_y"], req.computed)
    close_figure(fig8)


def test_rear_requirement_beta_gets_a_curve(ref):
    cfg, _, _, sheet = ref
    c = torque_curves(cfg, sheet, "rear")
    b, mu, m = c.requirement
    assert b == 0.5 and b in c.beta  # the rear peaks at the low end of the beta range
    k, j = list(c.beta).index(b), int(np.argmin(abs(c.mu - mu)))
    assert c.m_a[k, j] == pytest.approx(m, rel=1e-9)


def test_fig10_design_point_by_hand(ref, stamp):
    c = jerk_curve(ref[0])
    assert c.design == pytest.approx((150.0, 1.4))  # Fig. 10: 150 deg/s -> 1.4 g/s
    assert c.reference == pytest.approx((150.0, 1.4))  # the relation's point, in deg/s and g0/s
    assert np.allclose(c.jerk, 1.4 / 150.0 * c.steering_rate)
    assert (c.steering_rate[0], c.steering_rate[-1]) == (0.0, pytest.approx(1.5 * 150.0, rel=1e-12))  # 1.5 x the rate
    fig = sizing.fig10_jerk(c, stamp)
    assert np.array_equal(_line(fig, "jerk").get_ydata(), c.jerk)
    close_figure(fig)


def test_fig15_draws_every_step(runs, stamp):
    res = runs.step
    V = np.ravel(res.voltage)
    assert 17.0 in V and 17.5 in V and V.size >= 5
    fig = model_figs.fig15_step(res, model_figs.RateRequirement(1400.0, 17.0), stamp)
    T = np.atleast_2d(res.series.output_torque)
    for j in range(V.size):
        assert np.array_equal(_line(fig, f"torque-{j}").get_ydata(), T[j])
    rate = _line(fig, "rate")
    order = np.argsort(V)
    assert np.array_equal(rate.get_ydata(), np.ravel(res.torque_rate_max)[order])
    # the model's rate grows with the voltage (Fig. 15) and passes 1400 N*m/s at 17 V
    assert np.all(np.diff(rate.get_ydata()) > 0)
    assert float(np.ravel(res.torque_rate_max)[list(V).index(17.0)]) > 1400.0
    close_figure(fig)


def test_fig16_model_and_bench_points(runs, stamp):
    sw = runs.sweep
    bench = (model_figs.ResponsePoint(2.1, 0.9, 45.0, "paper Fig. 16"),)
    fig = model_figs.fig16_response(sw, bench, stamp)
    assert np.array_equal(_line(fig, "lag").get_ydata(), np.ravel(sw.phase_lag))
    assert np.array_equal(_line(fig, "gain").get_xdata(), np.ravel(sw.frequency))
    b = _line(fig, "bench-lag")
    assert (b.get_xdata()[0], b.get_ydata()[0]) == (2.1, 45.0)
    assert fig.axes[1].get_xscale() == "log"
    close_figure(fig)


def test_fig21_current_and_angle_with_target(ref, runs, stamp):
    h = runs.hold
    assert runs.target_angle == pytest.approx(500.0 / (49.0 * DEG), rel=1e-9)  # 500 N*m / 49 N*m/deg
    fig = model_figs.fig21_hold(h, runs.target_angle, runs.dead_band, stamp)
    I = np.asarray(h.series.motor_current)
    q = np.asarray(h.series.output_angle)
    for k in (0, 1):
        assert np.array_equal(_line(fig, f"current-{k}").get_ydata(), I[k])
        assert np.allclose(_line(fig, f"angle-{k}").get_ydata(), q[k] * DEG)
    # with the reduction the holding current falls towards eta_p*eta_n of the unreduced one (Eq. 18)
    assert h.holding_current[1] < 0.6 * h.holding_current[0]
    close_figure(fig)


def test_stamp_units_and_text_kept_as_text(ref, stamp):
    _, path, raw, _ = ref
    import hashlib

    fig = sizing.fig04_target_roll(roll_curves(ref[0]), stamp)
    svg = figure_bytes(fig, "svg").decode("utf-8")
    assert svg == figure_bytes(fig, "svg").decode("utf-8")  # deterministic
    sha8 = hashlib.sha256(raw).hexdigest()[:8]
    assert f"reference.yaml · sha256 {sha8} · front · asc-sizing" in svg
    assert "<text" in svg and "Target roll angle (Fig. 4)" in svg  # svg.fonttype = none
    close_figure(fig)
    fig7 = sizing.fig07_actuator_torques((torque_curves(ref[0], ref[3], "front"),), stamp)
    text = figure_bytes(fig7, "svg").decode("utf-8")
    assert "[N·m]" in text and "N*m" not in text
    close_figure(fig7)


@pytest.mark.slow  # a figure encoded twice more, as PDF and PNG (the CLI tests write both formats too)
def test_pdf_and_png_encodings(ref, stamp):
    fig = sizing.fig04_target_roll(roll_curves(ref[0]), stamp)
    pdf, png = figure_bytes(fig, "pdf"), figure_bytes(fig, "png")
    assert pdf.startswith(b"%PDF") and len(re.findall(rb"/Type /Page\b", pdf)) == 1  # one page
    assert png[:8] == b"\x89PNG\r\n\x1a\n"
    close_figure(fig)


def test_motor_figure_marks_the_spec_choice(ref, stamp):
    from asc_sizing.motor.study import motor_study
    from asc_sizing.output.figures.motor import fig12_13_motor

    cfg, _, _, sheet = ref
    s = motor_study(cfg, "front", sheet.actuator("front").requirement("torque").value)
    fig = fig12_13_motor(s, stamp)
    spec = _line(fig, "spec-choice")
    c = s.candidate(8)  # pole_pairs: 4 -> 12 slots / 8 poles
    assert (spec.get_xdata()[0], spec.get_ydata()[0]) == (12, c.core_outer_diameter * 1e3)
    od = _line(fig, "core-od")
    assert list(od.get_xdata()) == [k.slots for k in s.candidates if k.feasible]
    close_figure(fig)


@pytest.mark.slow  # the gear identification of the example traces (about a second of CPU)
def test_bench_overlays_draw_the_record_and_the_model(ref):
    """Each trace's overlay draws the recorded samples and the model torque the identification
    compared them with (spec and identified parameters), and marks the extracted window."""
    from asc_sizing.bench.check import load_bench
    from asc_sizing.output.figures.bench import fig_bench_trace
    from asc_sizing.output.figures.collect import trace_overlays
    from asc_sizing.sheet.check import run_check

    cfg, path, raw, _ = ref
    data = load_bench([REFERENCE_YAML.parent / "bench" / "examples"])
    report = run_check(cfg, path, raw, data)
    overlays = {o.file: o for o in trace_overlays(report, data, cfg)}
    comps = {c.source: c for i in report.identification for c in i.comparisons if c.overlay is not None}
    step = overlays["front-step-17V.csv"]
    c = next(v for k, v in comps.items() if k.endswith("front-step-17V.csv"))
    assert np.array_equal(step.model_spec, c.overlay.model_spec) and np.array_equal(step.model_fit, c.overlay.model_fit)
    assert step.figure[0] == "torque_rate" and step.line[0] == step.figure[1]
    lo, hi = step.window
    assert 0.0 < lo < hi < 0.3  # the steepest window sits right after the step
    # the identified parameters explain the record better than the spec's (the example records
    # were made with tau_b = 0.5 N*m, eta_p = 0.7; the spec says 0 and 0.73)
    assert c.rms_fit < 0.2 * c.rms_spec
    fig = fig_bench_trace(step, Stamp.of(path, raw, "front"))
    assert np.array_equal(_line(fig, "measured").get_ydata(), step.measured)
    assert np.array_equal(_line(fig, "model-fit").get_ydata(), step.model_fit)
    close_figure(fig)
    stiff = overlays["front-stiffness.csv"]
    assert stiff.figure[1] == pytest.approx(49.0, rel=0.02) and stiff.figure[2] == "N·m/deg"
