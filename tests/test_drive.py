"""Vehicle in the loop (asc drive): checks against analytic cases, the paper's equations and
both kernel paths. Runs are short (a few thousand steps) to keep the suite fast."""

from __future__ import annotations

import importlib.util
import json
import math
from pathlib import Path

import numpy as np
import pytest

from asc_sizing.drive import batch, kernel, manoeuvres, roads, simulate, summary
from asc_sizing.drive.inputs import DriveInputs, read_log
from asc_sizing.schema.drive import DriveSpec, RoadMixSpec
from asc_sizing.schema.loader import InputError, load_config

G0 = 9.80665
HAS_NUMBA = importlib.util.find_spec("numba") is not None  # looked up, not imported, at collection


@pytest.fixture(scope="module")
def cfg():
    return load_config(None)[0]


def _with(cfg, **drive_fields):
    base = cfg.drive or DriveSpec()
    man = drive_fields.pop("manoeuvres", {})
    d = base.model_copy(update={**drive_fields, "manoeuvres": base.manoeuvres.model_copy(update=man)})
    return cfg.model_copy(update={"drive": d}), d


def _ramp(cfg, d, a_end, rate, hold=0.0):
    """a_y ramp from 0 at ``rate`` to ``a_end``, then held for ``hold`` seconds."""
    n1 = int(round(a_end / rate / d.control_dt))
    a = np.concatenate([np.arange(n1) * d.control_dt * rate, np.full(int(round(hold / d.control_dt)), a_end)])
    return DriveInputs("ramp", d.control_dt, a)


def test_passive_step_response_is_the_damped_roll_oscillator(cfg):
    # Held actuators: the body is I*phi'' + c*phi' + (K_f + K_r - W_s*g*h_s)*phi = W_s*h_s*a_y.
    # The closed-form step response, written out here from Table 1 and the drive defaults, must
    # match the stepped coupled model (exact zero-order hold) to rounding.
    c, d = _with(cfg)
    W_s, h_s = 1762.0, 0.452
    k = 48380.0 + 44330.0 - W_s * G0 * h_s
    # the default inertia about the roll axis: radius of gyration 0.36 of the mean track about the
    # centre of gravity, shifted by W_s*h_s^2 (parallel axes): 542.3 + 360.0 = 902.25 kg*m^2
    I, damping = W_s * ((0.36 * (1.536 + 1.546) / 2) ** 2 + h_s**2), d.roll_damping
    assert I == pytest.approx(902.25, abs=0.01)
    assert simulate.RollPlane.from_config(c, d).I_x == pytest.approx(I, rel=1e-12)
    a0 = 3.0
    n = 1500
    inp = DriveInputs("step", d.control_dt, np.full(n, a0))
    run = simulate.run_drive(c, inp, passive=True)
    t = np.arange(n) * d.control_dt
    wn = math.sqrt(k / I)
    zeta = damping / (2.0 * math.sqrt(k * I))
    wd = wn * math.sqrt(1.0 - zeta**2)
    phi_ss = W_s * h_s * a0 / k
    expected = phi_ss * (1.0 - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta * wn / wd * np.sin(wd * t)))
    np.testing.assert_allclose(run.rec[:, kernel.REC_PHI], expected, rtol=0, atol=1e-9 * phi_ss)


def test_passive_roll_gradient_matches_eq1(cfg):
    # W_s*h_s/(K_phi_f + K_phi_r - W_s*g*h_s) with Table 1: 1762*0.452/(92710 - 7810.4) rad per m/s^2
    c, d = _with(cfg)
    expected = math.degrees(1762 * 0.452 / (48380 + 44330 - 1762 * G0 * 0.452))
    assert expected == pytest.approx(0.5375, abs=1e-4)
    run = simulate.run_drive(c, _ramp(c, d, 5.0, 1.0), passive=True)
    # On a ramp the second-order body follows G*r*(t - 2*zeta/wn) once the transient has died
    # away: the slope of roll against a_y is G itself.
    a = run.inputs.a_y
    sel = a >= 2.0
    slope = np.polyfit(a[sel], np.degrees(run.rec[sel, kernel.REC_PHI]), 1)[0]
    assert slope == pytest.approx(expected, rel=1e-3)
    # the summary's gradient is a fit through the origin: the lag of ~0.06 s shows as a few %
    s = summary.summarize(run)
    assert s["roll_gradient_deg_per_mps2"] == pytest.approx(expected, rel=0.03)


def test_iso4138_quasi_static_roll_follows_the_target_curve(cfg):
    # Target of Fig. 4 with the reference numbers: 1 deg at 5 m/s^2, linear from the origin up to
    # the blend start (5 m/s^2). Ramp at 0.5 m/s^3 (the standard asks quasi-static).
    c, d = _with(cfg, manoeuvres={"ramp_rate": 0.5, "ramp_end": 5.0})
    inp = manoeuvres.iso4138(c, d)
    run = simulate.run_drive(c, inp)
    a = inp.a_y
    phi = np.degrees(run.rec[:, kernel.REC_PHI])
    sel = (a >= 0.5) & (a <= 4.9)
    target = 1.0 / 5.0 * a[sel]
    assert np.max(np.abs(phi[sel] - target)) < 0.05
    s = summary.summarize(run)
    assert s["roll_at_target_deg"] == pytest.approx(1.0, abs=0.05)


def test_holding_current_with_reduction_is_eta_p_eta_n_times_the_driving_current(cfg):
    # Eq. (18): tau_m2 = eta_p*eta_n*tau_m1, tau_m1 the motor torque that drives the bar torque
    # (Eq. 16: q/eta_p at the motor). The reduction lowers the current until the bar starts to
    # back-drive the gear, then adds the spec's margin (5 %). Without reduction the held current
    # is whatever the controller commanded on reaching the dead band: inside the stuck band.
    c, d = _with(cfg)
    inp = _ramp(c, d, 3.0, 3.0, hold=3.0)
    on = simulate.run_drive(c, inp, reduction=True)
    off = simulate.run_drive(c, inp, reduction=False)
    eta_p, eta_n, K_t = 0.73, 0.51, 0.15
    margin = c.simulation.hold_margin
    for a, n in ((0, 200.0), (1, 160.0)):
        q = on.rec[-1, kernel.REC_T0 + a] / n
        i_drive = q / (eta_p * K_t)
        ratio = on.rec[-1, kernel.REC_I0 + a] / i_drive
        assert eta_p * eta_n <= ratio <= eta_p * eta_n * (1 + margin + 0.02), (a, ratio)
        assert on.rec[-1, kernel.REC_H0 + a] == 1.0
        q_off = off.rec[-1, kernel.REC_T0 + a] / n
        i_off = off.rec[-1, kernel.REC_I0 + a]
        assert eta_n * q_off <= K_t * i_off <= q_off / eta_p
    assert on.acc[0, :, kernel.ACC_E].sum() < off.acc[0, :, kernel.ACC_E].sum()


@pytest.mark.parametrize("tau_b", [0.0, 0.02])
def test_energy_balance_over_a_drive(cfg, tau_b):
    # electrical + lateral work = copper + viscous + gear + damper + d(stored): the issue asks
    # 0.5 %; the exact step integrals close it to rounding.
    gear = cfg.actuators.front.gear.model_copy(update={"loss_constant": tau_b})
    fr = cfg.actuators.front.model_copy(update={"gear": gear})
    motor = fr.motor.model_copy(update={"viscous_damping": 1e-5})
    fr = fr.model_copy(update={"motor": motor})
    c0 = cfg.model_copy(update={"actuators": cfg.actuators.model_copy(update={"front": fr})})
    c, d = _with(c0, manoeuvres={"step_duration": 2.0})
    inp = manoeuvres.iso7401(c, d)
    run = simulate.run_drive(c, inp, full=True)
    e = simulate.energy_balance(run)
    assert e["electrical"] > 10.0
    assert abs(e["residual"]) <= 0.005 * e["electrical"]
    assert abs(e["residual"]) <= 1e-6 * e["electrical"]
    assert e["gear"] > 0 and e["copper"] > 0
    assert e["electrical"] == pytest.approx(run.acc[0, :, kernel.ACC_E].sum(), rel=1e-9)


@pytest.mark.skipif(not HAS_NUMBA, reason="numba not installed")
def test_compiled_and_python_kernels_agree(cfg):
    c, d = _with(cfg, manoeuvres={"step_duration": 1.5})
    inp = manoeuvres.iso7401(c, d)
    fast = simulate.run_drive(c, inp, compiled=True)
    ref = simulate.run_drive(c, inp, compiled=False)
    np.testing.assert_allclose(fast.rec, ref.rec, rtol=1e-12, atol=1e-12)
    np.testing.assert_allclose(fast.acc, ref.acc, rtol=1e-12, atol=1e-12)
    # the summary (JSON) does not say which path ran: it is the same
    assert summary.summarize(fast) == summary.summarize(ref)


def test_active_lane_change_rolls_less_with_less_hysteresis_than_passive(cfg):
    # Fig. 22's findings on the built-in ISO 3888-1 course at 60 km/h
    c, d = _with(cfg)
    inp = manoeuvres.iso3888(c, d)
    act = summary.summarize(simulate.run_drive(c, inp))
    pas = summary.summarize(simulate.run_drive(c, inp, passive=True))
    assert act["peak_lateral_acceleration"] > 4.0
    assert act["hysteresis_width_deg"] < pas["hysteresis_width_deg"]
    assert act["roll_gradient_deg_per_mps2"] == pytest.approx(0.2, abs=0.02)
    # Passive: the body is the damped roll oscillator of test_passive_step_response, H(jw) =
    # 1/(1 - r^2 + 2j zeta r), r = w/w_n. A least-squares line through the origin of its response
    # against the input has the slope G * sum(Re H |A|^2) / sum(|A|^2) over the input's spectrum
    # A (Parseval): Eq. (1)'s static G = 0.5375 deg/(m/s^2) times the lane change's dynamic
    # amplification, about 2 %. The summary fits |phi| against |a_y| below the blend start rather
    # than every sample: 0.5 % for that (measured 0.02 %).
    W_s, h_s = 1762.0, 0.452
    k = 48380.0 + 44330.0 - W_s * G0 * h_s
    G = math.degrees(W_s * h_s / k)
    # the roll plane's inertia about the roll axis: the ASSUMED default about the sprung mass's
    # centre of gravity, W_s*(0.36*mean track)^2, shifted by W_s*h_s^2 (parallel axes)
    I_x = W_s * (0.36 * (1.536 + 1.546) / 2.0) ** 2 + W_s * h_s**2
    w_n, zeta = math.sqrt(k / I_x), d.roll_damping / (2.0 * math.sqrt(k * I_x))
    A2 = np.abs(np.fft.rfft(inp.a_y)) ** 2
    r = 2.0 * math.pi * np.fft.rfftfreq(inp.a_y.size, inp.dt) / w_n
    re_h = (1.0 - r**2) / ((1.0 - r**2) ** 2 + (2.0 * zeta * r) ** 2)
    dynamic = float((re_h * A2).sum() / A2.sum())
    assert dynamic > 1.01  # the static gradient alone would miss by more than the tolerance
    assert pas["roll_gradient_deg_per_mps2"] == pytest.approx(G * dynamic, rel=0.005)


def test_road_mix_shares_and_per_class_table(cfg):
    c, d = _with(cfg, roads=RoadMixSpec(distance=1000.0, seed=3))
    inp = roads.road_mix(c, d)
    s = summary.summarize(simulate.run_drive(c, inp, rec_every=10))
    names = [r["name"] for r in s["roads"]]
    assert names == [k.name for k in d.roads.classes]
    for r, k in zip(s["roads"], d.roads.classes):
        assert r["distance"] == pytest.approx(k.share * 1000.0, abs=0.02 * 1000.0)
        assert r["peak_lateral_acceleration"] <= k.max_lateral_acceleration * 1.001
    assert s["distance"] == pytest.approx(1000.0, rel=0.02)
    total = sum(r["energy"] for r in s["roads"])
    assert total == pytest.approx(s["energy"], rel=1e-5)  # both rounded to 6 digits
    # seeded: the same spec gives the same drive
    assert np.array_equal(roads.road_mix(c, d).a_y, inp.a_y)


def test_gauss_markov_statistics():
    rng = np.random.default_rng(0)
    x = roads.gauss_markov(rng, 200_000, 2.0, 10.0)
    assert np.std(x) == pytest.approx(2.0, rel=0.05)
    lag = 10
    r = np.corrcoef(x[:-lag], x[lag:])[0, 1]
    assert r == pytest.approx(math.exp(-1.0), abs=0.03)


def test_drive_log_units_and_errors(tmp_path):
    p = tmp_path / "log.csv"
    t = np.arange(0, 2.0, 0.01)
    rows = ["time [s],lateral_acceleration [g0],speed [km/h],steering_angle [deg]"]
    rows += [f"{x:.3f},{0.2 * math.sin(x):.6f},72,{10 * math.sin(x):.5f}" for x in t]
    p.write_text("\n".join(rows) + "\n")
    inp = read_log(p, 0.001)
    assert inp.n_steps == 1991  # 0 ... 1.99 s at 1 ms
    assert inp.speed[0] == pytest.approx(20.0)
    assert inp.a_y[1000] == pytest.approx(0.2 * G0 * math.sin(1.0), rel=1e-4)
    assert inp.steering[1000] == pytest.approx(math.radians(10 * math.sin(1.0)), rel=1e-4)
    bad = tmp_path / "bad.csv"
    bad.write_text("time [s],lateral_acceleration [m/s^2]\n0,1\n0.1,x\n")
    with pytest.raises(InputError) as err:
        read_log(bad, 0.001)
    assert "bad.csv:3" in str(err.value.problems[0])
    unitless = tmp_path / "nounit.csv"
    unitless.write_text("time [s],lateral_acceleration\n0,1\n0.1,1\n")
    with pytest.raises(InputError):
        read_log(unitless, 0.001)


CELLS = ["1.5", " 2.5 ", ".5", "5.", "+.5e-3", "-7E+2", "0", "1_0", "nan", "-inf", "Infinity", "1e999", '"1.5"', "1,5"]
CELLS += ["", "0x10", "1e", "\u0661\u0662", "1.5\u00a0", "--1", "1.2.3"]


@pytest.mark.parametrize("cell", CELLS)
def test_a_log_column_is_read_in_one_pass_only_when_each_cell_would_pass(cell):
    # the one-pass reading of a log column against the cell-by-cell check of the readers' grammar
    # (bench._csv.number_problem, written apart): it never takes a column that check refuses, takes
    # it with the same values, and leaves only quoted cells and non-ASCII blanks, which the check
    # accepts, to the cell-by-cell reading
    from asc_sizing.bench._csv import number_problem
    from asc_sizing.drive.inputs import _plain_column

    rows = [["0.25", cell], ["1", "3.75"]]
    got = _plain_column(rows, 1)
    passes = number_problem(cell.strip()) is None
    if got is not None:
        assert passes and got.tolist() == [float(cell.strip()), 3.75]
    else:
        assert not passes or cell in ('"1.5"', "1.5\u00a0")
    assert _plain_column(rows, 0).tolist() == [0.25, 1.0]


def test_cli_drive_json_and_csv(tmp_path):
    from typer.testing import CliRunner

    from asc_sizing.cli.app import app

    out = tmp_path / "run.csv"
    res = CliRunner().invoke(app, ["drive", "-m", "iso7401", "-f", "json", "-o", str(out)])
    assert res.exit_code == 0, res.output
    s = json.loads(res.stdout)
    for key in (
        "roll_at_target_deg",
        "roll_gradient_deg_per_mps2",
        "hysteresis_width_deg",
        "peak_lateral_acceleration",
        "mean_power",
        "energy",
        "regenerated_energy",
        "peak_current",
        "rms_current",
        "holding_share",
        "distance",
        "energy_per_distance",
        "hydraulic_baseline_power",
    ):
        assert key in s
    assert set(s["axles"]) == {"front", "rear"}
    header = out.read_text().splitlines()[0]
    assert header.startswith("time [s],lateral_acceleration [m/s^2],target_roll [deg],roll [deg]")
    res = CliRunner().invoke(app, ["drive", "-m", "iso7401", "-f", "json"])
    assert json.loads(res.stdout) == s  # deterministic
    ref = CliRunner().invoke(app, ["drive", "-m", "iso7401", "-f", "json", "--python"])
    assert ref.exit_code == 0 and ref.stdout == res.stdout  # the same bytes from the reference path


def test_cli_drive_usage_errors(tmp_path):
    from typer.testing import CliRunner

    from asc_sizing.cli.app import app

    r = CliRunner()
    assert r.invoke(app, ["drive"]).exit_code == 2
    assert r.invoke(app, ["drive", "-m", "iso4138", "--speed", "50"]).exit_code == 2
    missing = r.invoke(app, ["drive", str(tmp_path / "nope.csv")])
    assert missing.exit_code == 2


def _sheet_checks(cfg):
    from asc_sizing.sheet import build_sheet

    sheet = build_sheet(cfg, "test.yaml", b"test")
    return {c.id: c for a in sheet.actuators for c in a.checks}, sheet


def test_drive_check_relations_by_hand():
    """The drive's two sheet checks as relations (the sheet test above is in the slow tier).
    roll_target is "within": |roll - target| <= tolerance, margin tolerance - |roll - target|; a
    ramp that never reaches the target (NaN) fails. mean_power is "<=": margin limit - power.
    The values are exact in binary, so the boundary cases are exact too."""
    from asc_sizing.checks import relations

    rt = relations.roll_target(np.array([0.75, 1.25, 1.5, 0.5, np.nan]), 1.0, 0.25, 5.0, 0.5)
    assert (rt.id, rt.unit, rt.op) == ("roll_target", "deg", "within")
    assert rt.passed.tolist() == [True, True, False, False, False]
    np.testing.assert_array_equal(rt.margin[:4], [0.0, 0.0, -0.25, -0.25])
    assert [(t.name, t.unit, t.value[0]) for t in rt.terms] == [
        ("tolerance", "deg", 0.25),
        ("a_y", "m/s^2", 5.0),
        ("ramp_rate", "m/s^3", 0.5),
    ]
    mp = relations.mean_power(np.array([15.0, 20.0, 21.0]), 20.0, 500.0, 80.0)
    assert (mp.id, mp.unit, mp.op) == ("mean_power", "W", "<=")
    assert mp.passed.tolist() == [True, True, False]
    np.testing.assert_array_equal(mp.margin, [5.0, 0.0, -1.0])
    assert [(t.name, t.unit, t.value[0]) for t in mp.terms] == [
        ("distance", "m", 500.0),
        ("hydraulic_baseline_power", "W", 80.0),
    ]


@pytest.mark.slow  # three sheets with drives and a hint search (about 1.5 s of CPU)
def test_sheet_has_drive_checks_only_with_a_drive_section(cfg):
    from asc_sizing.schema.drive import RoadMixSpec

    checks, _ = _sheet_checks(cfg)
    assert "roll_target" not in checks and "mean_power" not in checks
    c, d = _with(cfg, manoeuvres={"ramp_rate": 0.5, "ramp_end": 5.5}, roads=RoadMixSpec(distance=500.0))
    checks, sheet = _sheet_checks(c)
    rt, mp = checks["roll_target"], checks["mean_power"]
    assert rt.passed and rt.limit == pytest.approx(1.0) and abs(rt.value - 1.0) <= 0.1
    assert mp.passed is (mp.value <= 20.0) and mp.limit == 20.0
    assert [ch.id for ch in sheet.actuator("rear").checks].count("roll_target") == 0  # listed once
    strict = d.checks.model_copy(update={"mean_power_limit": 1e-3})
    c2 = c.model_copy(update={"drive": d.model_copy(update={"checks": strict})})
    checks2, sheet2 = _sheet_checks(c2)
    assert checks2["mean_power"].passed is False and not sheet2.passed


@pytest.mark.parametrize("blend, schedule", [("hold", None), ("smooth", ((0.0, 0.52), (5.0, 0.7)))])
def test_target_table_matches_the_chain_of_eqs_1_to_13(cfg, blend, schedule):
    from asc_sizing.drive import control
    from asc_sizing.engine.torques import actuator_torques, roll_curve

    c0 = cfg.model_copy(update={"targets": cfg.targets.model_copy(update={"blend": blend})})
    c, d = _with(c0, beta_schedule=schedule)
    a = np.random.default_rng(0).uniform(-8.0, 8.0, 20_000)
    phi, theta = control.targets(c, d, a)
    beta = control.beta_of(d, c.vehicle.alpha, np.abs(a))
    tq = actuator_torques(c.vehicle, c.targets, a, beta)
    for j, axle in enumerate(("front", "rear")):
        act = c.actuator(axle)
        direct = act.gear.ratio * tq.axle(axle).m_a / act.stiffness.total
        # rotor angle [rad]. Exact where the chain is piecewise linear; with the beta schedule it
        # is quadratic in a_y: linear interpolation errs by step^2/8*theta'' ~ 1e-5 rad at the
        # rotor (5e-8 rad at the output)
        tol = 1e-9 if schedule is None else 2e-5
        np.testing.assert_allclose(theta[:, j], direct, rtol=0, atol=tol)
    # the smooth blend is a quartic between blend start and control-range end: step^2/8*phi''
    np.testing.assert_allclose(phi, roll_curve(c.vehicle, c.targets, a), rtol=0, atol=1e-9 if blend == "hold" else 1e-7)


def test_clamped_body_reproduces_the_bench_integrator(cfg):
    # With a body that cannot roll (inertia 1e30) both bar ends are fixed, as on the bench of
    # Fig. 14. The coupled kernel with the hold logic off must then follow the bench model's own
    # integrator and PID controller (asc_sizing.model) on the same rotor-angle reference: the
    # same motor, gear branches, stuck band and deadbeat drive, built independently.
    from asc_sizing.drive import discrete
    from asc_sizing.model._control import BenchController, pid_gains
    from asc_sizing.model._integrator import discretize, integrate
    from asc_sizing.model.params import ActuatorParams

    c, d = _with(cfg, roll_inertia_cg=1e30)
    acts = tuple(simulate.actuator_data(c, axle) for axle in ("front", "rear"))
    body = simulate.RollPlane.from_config(c, d)
    mats = discrete.step_matrices(acts, body, d.control_dt)
    P = simulate.parameter_table(c, d, acts)
    P[:, kernel.STILL] = -1.0  # target never counts as constant: no hold
    n = 1500
    t = np.arange(n + 1) * d.control_dt
    shape = np.clip(t / 0.3, 0.0, 1.0) - np.clip((t - 0.8) / 0.3, 0.0, 1.0)  # up, hold, back down
    amp = np.array([200.0 * 400.0 / acts[0].k_out, 160.0 * 250.0 / acts[1].k_out])  # 400 / 250 N*m
    theta_ref = np.ascontiguousarray(shape[:n, None] * amp[None, :])
    sc = batch.Scenario(mats.T, P, np.zeros(n), np.zeros(n, dtype=np.int64), 1, theta_ref, False, True, 1)
    (out,) = batch.run([sc], compiled=False, full=True)
    X, U, MODE = out.full["X"], out.full["U"], out.full["MODE"]
    assert np.max(np.abs(X[:, 6])) < 1e-20  # the body did not roll
    pf = ActuatorParams.stack([ActuatorParams.from_config(c, axle) for axle in ("front", "rear")])
    fc = c.simulation.controller_bandwidth
    gains = pid_gains(pf.J, pf.D, pf.k_out / (pf.n**2 * pf.eta_p), fc)
    dt = np.full(2, d.control_dt)
    ctrl = BenchController(pf, dt, gains, np.ones(2), np.zeros(2), pf.V, a_hold=amp, hold_shape=shape)
    bench = integrate(pf, discretize(pf, dt), ctrl, n, record=True)
    for a in (0, 1):
        # equal to rounding (front bit for bit, rear ~1e-10 A: the 17x17 matrix exponential)
        np.testing.assert_allclose(X[:, 3 * a], bench.record.i[:, a], rtol=0, atol=1e-8)
        np.testing.assert_allclose(X[:, 3 * a + 2], bench.record.q[:, a], rtol=0, atol=1e-9)
        np.testing.assert_allclose(U[:, a], bench.record.u[:, a], rtol=0, atol=1e-8)
    assert np.count_nonzero(MODE == 2) > 0 and np.count_nonzero(MODE == 0) > 0  # reverse branch and stuck seen


def test_bad_drive_section_is_a_clear_input_error(tmp_path):
    from typer.testing import CliRunner

    from asc_sizing.cli.app import app

    ref = (Path(__file__).resolve().parents[1] / "configs" / "reference.yaml").read_text()
    bad = tmp_path / "bad.yaml"
    bad.write_text(
        ref
        + "\ndrive:\n  roll_inertia_cg: -3 kg*m^2\n  roads:\n    classes:\n"
        + "      - {name: a, share: 0.5, speed_mean: 50 km/h, speed_sd: 5 km/h, curvature_sd: 0.01 1/m,\n"
        + "         curvature_correlation_length: 50 m, max_lateral_acceleration: 3 m/s^2}\n"
    )
    res = CliRunner().invoke(app, ["drive", "-m", "iso7401", "--config", str(bad)])
    assert res.exit_code == 2
    err = res.stderr if hasattr(res, "stderr") else res.output
    assert "drive.roll_inertia_cg" in err and "drive.roads.classes" in err and "add up to 1" in err
    assert "Traceback" not in err
    # the inertia of earlier versions had no stated axis: the error says what replaces it
    bad.write_text(ref + "\ndrive:\n  roll_inertia: 600 kg*m^2\n")
    res = CliRunner().invoke(app, ["drive", "-m", "iso7401", "--config", str(bad)])
    err = res.stderr if hasattr(res, "stderr") else res.output
    assert res.exit_code == 2 and f"{bad}:{ref.count(chr(10)) + 3}:3: drive.roll_inertia: " in err
    assert "no stated axis" in err and "roll_inertia_cg" in err


def _mixed_batch(cfg):
    """Scenarios of one batch that differ in every way the kernel distinguishes: active with and
    without reduction, passive, changed actuator data, a shorter drive with its own inputs, another
    record step (the ISO 7401 step steer: both actuators move, hold and reduce)."""
    c, d = _with(cfg, manoeuvres={"step_duration": 1.5})
    inp = manoeuvres.iso7401(c, d)
    short = DriveInputs("short", inp.dt, inp.a_y[: inp.n_steps // 2 + 7])
    pr = simulate.prepare(c, inp, False)
    pr_short = simulate.prepare(c, short, False)
    (changed,) = simulate.run_variants(c, short, [{"front": {"eta_p": 0.6}, "rear": {"R": 0.35}}], compiled=False)
    pr_changed = (*pr_short[:3], changed.mats, changed.P, *pr_short[5:])
    return [
        simulate.scenario(inp, pr, False, True, 1),
        simulate.scenario(inp, pr, False, False, 3),
        simulate.scenario(inp, pr, True, False, 7),
        simulate.scenario(short, pr_short, False, True, 2),
        simulate.scenario(short, pr_changed, False, True, 5),
    ]


def test_batch_equals_the_same_scenarios_run_alone_in_any_blocks(cfg, monkeypatch):
    # Scenarios share nothing but their inputs: a batch gives each the numbers it gets alone, and
    # the block length (where progress is reported) changes nothing either.
    scens = _mixed_batch(cfg)
    together = batch.run(scens, compiled=False)
    done = []
    monkeypatch.setattr(batch, "BLOCK_STEPS", 977)  # divides no drive's length
    blocked = batch.run(scens, compiled=False, progress=done.append)
    n_max = max(s.n_steps for s in scens)
    assert done == [min(k + 977, n_max) for k in range(0, n_max, 977)]
    for s, t, b in zip(scens, together, blocked):
        (alone,) = batch.run([s], compiled=False)
        assert t.rec.shape == (s.n_records, kernel.N_REC)
        for o in (t, b):
            assert np.array_equal(o.rec, alone.rec) and np.array_equal(o.acc, alone.acc)
    assert together[0].acc[0, :, kernel.ACC_HELD].sum() > 0.1  # the hold logic took part
    assert together[2].acc[0, :, kernel.ACC_E].sum() == 0.0  # passive: no electrical energy


@pytest.mark.skipif(not HAS_NUMBA, reason="numba not installed")
@pytest.mark.parametrize("tyres", [False, True], ids=["rigid tyres", "compliant tyres"])
def test_batch_compiled_and_python_paths_agree_bit_for_bit(cfg, tyres):
    # The compiled kernel and the same source in CPython do the same IEEE operations in the same
    # order (no fast-math, no contraction): equal to the last bit, on threads or not, both state
    # sizes (8 states; 10 with the axle rolls of compliant tyres).
    from asc_sizing.schema.paths import apply

    c = apply(cfg, {f"vehicle.{a}.tyre_vertical_stiffness": 200e3 for a in ("front", "rear")}) if tyres else cfg
    scens = _mixed_batch(c)
    assert {s.n_state for s in scens} == {10 if tyres else 8}
    ref = batch.run(scens, compiled=False)
    for threads in (1, 2):
        fast = batch.run(scens, compiled=True, threads=threads)
        for r, f in zip(ref, fast):
            assert np.array_equal(r.rec, f.rec) and np.array_equal(r.acc, f.acc)


def test_batch_keeps_only_the_channels_asked_for(cfg):
    scens = _mixed_batch(cfg)[:2]
    full = batch.run(scens, compiled=False)
    roll = batch.run(scens, compiled=False, channels=batch.SUMMARY_CHANNELS)
    for f, r in zip(full, roll):
        assert r.rec.shape == (f.rec.shape[0], 1)
        assert np.array_equal(r.rec[:, 0], f.rec[:, kernel.REC_PHI]) and np.array_equal(r.acc, f.acc)


def test_variants_summarize_like_single_runs(cfg):
    # run_variants keeps only the roll channel; the summary reads the rest from the accumulators
    c, d = _with(cfg, manoeuvres={"step_duration": 1.5})
    inp = manoeuvres.iso7401(c, d)
    change = {"front": {"eta_n": 0.45}, "rear": {}}
    base, var = simulate.run_variants(c, inp, [{}, change], compiled=False)
    assert base.channels == batch.SUMMARY_CHANNELS
    alone = simulate.run_drive(c, inp, compiled=False, rec_every=base.rec_every)
    assert summary.summarize(base) == summary.summarize(alone)
    assert summary.summarize(var) != summary.summarize(base)
