"""Tyre compliance (``vehicle.<axle>.tyre_vertical_stiffness``), an extension beyond the paper:
the extended Eqs. (1')-(15') against a hand calculation and a free-body model written here, the
rigid limit, bad input; the vehicle in the loop against CommonRoad's multi-body vehicle model
(an independent implementation, ``commonroad-vehicle-models``)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from asc_sizing.engine.torques import actuator_torques, passive_gradient, roll_curve, torques_at
from asc_sizing.schema.loader import load_config
from asc_sizing.schema.paths import apply
from asc_sizing.sheet.build import build_sheet

DEG = math.pi / 180
G = 9.80665
# Table 1, typed here (not read through the loader)
W_S, H_S, L, L_F, L_R = 1762.0, 0.452, 2.85, 1.304, 1.546
D = {"f": 1.536, "r": 1.546}
H = {"f": 0.084, "r": 0.09035}
K = {"f": 48380.0, "r": 44330.0}
L_OTHER = {"f": L_R, "r": L_F}
K_Z = 200e3  # [N/m] per tyre, a typical passenger-car value (docs/paper-reproduction.md)


@pytest.fixture(scope="module")
def rigid():
    return load_config(None)[0]


@pytest.fixture(scope="module")
def tyred(rigid):
    return apply(rigid, {f"vehicle.{a}.tyre_vertical_stiffness": K_Z for a in ("front", "rear")})


def _hand(kz: float = K_Z):
    """Tyre roll stiffness, series share and roll-centre moment per unit a_y of both axles."""
    K_t = {x: kz * D[x] ** 2 / 2 for x in D}
    rho = {x: K_t[x] / (K_t[x] + K[x]) for x in D}
    Fh = {x: W_S * L_OTHER[x] / L * H[x] for x in D}
    return K_t, rho, Fh


def test_passive_gradient_is_the_hand_calculation(tyred):
    """Eq. (1') with no active moment, written out: s_p = [W_s h_s + sum (1 - rho) F h] /
    (sum rho K_phi - W_s g h_s) = 0.674982 deg/(m/s^2) at 200 kN/m per tyre (rigid: 0.5375)."""
    K_t, rho, Fh = _hand()
    s_p = (W_S * H_S + sum((1 - rho[x]) * Fh[x] for x in D)) / (sum(rho[x] * K[x] for x in D) - W_S * G * H_S)
    assert s_p / DEG == pytest.approx(0.674982, abs=5e-7)
    assert passive_gradient(tyred.vehicle) == pytest.approx(s_p, rel=1e-12)
    # beyond the control range the target curve follows it
    phi_10 = float(roll_curve(tyred.vehicle, tyred.targets, 10.0))
    assert phi_10 == pytest.approx(DEG + s_p * 5.0, rel=1e-12)


def test_extended_equations_balance_a_free_body_model(tyred):
    """A free-body model written here: the body about its roll axis and each massless axle about
    its contact line, loaded with the active moments of Eq. (4') at 5 m/s^2. Solving the three
    balances for (phi, phi_uf, phi_ur) gives back the target roll, and the tyre loads
    K_t phi_u / d are Eqs. (6')-(7'); the torques of Eq. (15') use the suspension deflection."""
    mu, phi_t = 5.0, 1.0 * DEG
    tq = torques_at(tyred.vehicle, mu, phi_t, 0.6)
    # the record names the point it was evaluated at, as the rigid-tyre path's does
    assert (float(tq.mu), float(tq.phi), float(tq.beta)) == (mu, phi_t, 0.6)
    M = {"f": float(tq.front.M_a), "r": float(tq.rear.M_a)}
    K_t, rho, Fh = _hand()
    # unknowns (phi, phi_uf, phi_ur); rows: body, front axle, rear axle
    A = np.array(
        [
            [K["f"] + K["r"] - W_S * G * H_S, -K["f"], -K["r"]],
            [-K["f"], K_t["f"] + K["f"], 0.0],
            [-K["r"], 0.0, K_t["r"] + K["r"]],
        ]
    )
    b = np.array([mu * W_S * H_S - M["f"] - M["r"], M["f"] + mu * Fh["f"], M["r"] + mu * Fh["r"]])
    phi, phi_uf, phi_ur = np.linalg.solve(A, b)
    assert phi == pytest.approx(phi_t, abs=1e-12)
    assert M["r"] == pytest.approx((1 - tyred.vehicle.alpha) / tyred.vehicle.alpha * M["f"], rel=1e-12)  # Eq. (3)
    assert float(tq.front.dW) == pytest.approx(K_t["f"] * phi_uf / D["f"], abs=1e-9)
    assert float(tq.rear.dW) == pytest.approx(K_t["r"] * phi_ur / D["r"], abs=1e-9)
    # Eqs. (10')-(11') invert Eqs. (6')-(7'): with M' the axle carries dW' = K_t phi_u'/d
    for x, ax in (("f", tq.front), ("r", tq.rear)):
        Mp = float(ax.M_prime)
        phi_up = (K[x] * phi_t + Mp + mu * Fh[x]) / (K_t[x] + K[x])
        assert float(ax.dW_prime) == pytest.approx(K_t[x] * phi_up / D[x], rel=1e-12)
        assert float(ax.phi_u) == pytest.approx(phi_up, rel=1e-12)
    # Eq. (15'): T_a = gamma (2 k_t_phi (phi - phi_u) + M')
    f = tyred.vehicle.front
    T_a = f.transmission_ratio * (2 * f.torsion_roll_rate * (phi_t - float(tq.front.phi_u)) + float(tq.front.M_prime))
    assert float(tq.front.T_a) == pytest.approx(T_a, rel=1e-12)


def test_beyond_the_hold_the_axles_roll_with_the_actual_lateral_acceleration(tyred):
    """Beyond the blend start the actuators hold M'; the axle roll follows the actual a_y:
    phi_u = (K_phi phi + M'_held + F(mu) h)/(K_t + K_phi)."""
    K_t, _, Fh = _hand()
    held = torques_at(tyred.vehicle, 5.0, 1.0 * DEG, 0.7).front
    tq = actuator_torques(tyred.vehicle, tyred.targets, 10.0, 0.7).front
    phi = float(roll_curve(tyred.vehicle, tyred.targets, 10.0))
    phi_u = (K["f"] * phi + float(held.M_prime) + 10.0 * Fh["f"]) / (K_t["f"] + K["f"])
    assert float(tq.phi_u) == pytest.approx(phi_u, rel=1e-12)
    g, k_t = tyred.vehicle.front.transmission_ratio, tyred.vehicle.front.torsion_roll_rate
    assert float(tq.T_a) == pytest.approx(g * (2 * k_t * (phi - phi_u) + float(held.M_prime)), rel=1e-12)


def test_stiff_tyres_approach_the_paper(rigid):
    """k_z = 1e12 N/m: every sheet number within 1e-6 of the paper's equations (the series terms
    are of order K_phi/K_t = 5e-8)."""
    stiff = apply(rigid, {f"vehicle.{a}.tyre_vertical_stiffness": 1e12 for a in ("front", "rear")})
    a, b = build_sheet(rigid, "a", b""), build_sheet(stiff, "b", b"")
    for sa, sb in zip(a.actuators, b.actuators):
        for ra, rb in zip(sa.requirements, sb.requirements):
            for x, y in ((ra.computed, rb.computed), (ra.value, rb.value)):
                assert (x is None and y is None) or y == pytest.approx(x, rel=1e-6), ra.id
        checks_b = {c.id: c for c in sb.checks}
        assert set(checks_b) - {c.id for c in sa.checks} == {"plausible_tyre_vertical_stiffness"}
        for ca in sa.checks:
            if ca.value is not None:
                assert checks_b[ca.id].value == pytest.approx(ca.value, rel=1e-6, abs=1e-9), ca.id


def test_typical_tyres_raise_the_reference_requirements(tyred, rigid):
    """The reference vehicle at 200 kN/m per tyre (docs/paper-reproduction.md): front torque
    650.9 -> 861.2 N*m (+32 %), torque rate 1787 -> 2365 N*m/s, rear torque 255.9 -> 344.5 N*m."""
    a, b = build_sheet(rigid, "a", b""), build_sheet(tyred, "b", b"")
    f0, f1 = a.actuator("front").requirement("torque"), b.actuator("front").requirement("torque")
    assert (f0.computed, f1.computed) == (pytest.approx(650.9, abs=0.05), pytest.approx(861.2, abs=0.05))
    assert b.actuator("front").requirement("torque_rate").computed == pytest.approx(2365, abs=0.5)
    assert b.actuator("rear").requirement("torque").computed == pytest.approx(344.5, abs=0.05)
    assert "tyre compliance" in f1.source and "tyre compliance" not in f0.source


def test_bad_tyre_values_are_input_errors(write_config, run_cli):
    from conftest import assert_input_error

    tr = "transmission_ratio: 0.301"
    spec = write_config({tr: f"{tr}\n    tyre_vertical_stiffness: -5 kN/m"})
    assert_input_error(
        run_cli(["size", spec.path]),
        spec.path,
        line=spec.line_of("tyre_vertical_stiffness"),
        field="vehicle.front.tyre_vertical_stiffness",
    )
    # so soft that suspension and tyres in series no longer hold the body up
    soft = "tyre_vertical_stiffness: 2 kN/m"
    tr_r = "transmission_ratio: 0.195"
    spec = write_config({tr: f"{tr}\n    {soft}", tr_r: f"{tr_r}\n    {soft}"})
    first = assert_input_error(
        run_cli(["size", spec.path]),
        spec.path,
        line=spec.line_of("transmission_ratio: 0.301") + 1,
        field="vehicle.front.tyre_vertical_stiffness",
    )
    assert "no stable roll angle" in first
    # a plausible but unusual value is a warning on the sheet
    spec = write_config({tr: f"{tr}\n    tyre_vertical_stiffness: 2000 kN/m"})
    r = run_cli(["size", spec.path, "--format", "json"])
    assert r.exit_code == 0, r.output  # a warning only: the verdict stays PASS
    ids = [c["id"] for c in json.loads(r.stdout)["actuators"][0]["checks"]]
    assert "plausible_tyre_vertical_stiffness" in ids


# ---------------------------------------------------------------- the vehicle in the loop
def _drive_with(cfg, **drive_fields):
    from asc_sizing.schema.drive import DriveSpec

    base = cfg.drive or DriveSpec()
    man = drive_fields.pop("manoeuvres", {})
    d = base.model_copy(update={**drive_fields, "manoeuvres": base.manoeuvres.model_copy(update=man)})
    return cfg.model_copy(update={"drive": d}), d


def test_drive_steady_state_is_eq1_prime(tyred):
    """The 10-state roll plane (massless axles on their tyres) held at 2 m/s^2 with the actuators
    held settles on the passive gradient of Eq. (1'), the engine's: two implementations of one
    balance (rel 1e-6; the step response has decayed to below 1e-8 after 8 s)."""
    from asc_sizing.drive import kernel, simulate
    from asc_sizing.drive.inputs import DriveInputs

    c, d = _drive_with(tyred)
    n_ramp, n_hold = 1000, 7000
    a = np.concatenate([np.linspace(0.0, 2.0, n_ramp), np.full(n_hold, 2.0)])
    run = simulate.run_drive(c, DriveInputs("hold", d.control_dt, a), passive=True)
    assert run.body.n_state == 10
    assert run.rec[-1, kernel.REC_PHI] / 2.0 == pytest.approx(passive_gradient(tyred.vehicle), rel=1e-6)


@pytest.mark.parametrize("axles", [("front", "rear"), ("front",)])
def test_drive_energy_balance_with_tyres(rigid, axles):
    """electrical + lateral work = losses + d(stored) with the tyre springs, the dampers across the
    suspensions and the roll-centre forces on the axle rolls; also with one axle compliant."""
    from asc_sizing.drive import kernel, manoeuvres, simulate

    spec = apply(rigid, {f"vehicle.{a}.tyre_vertical_stiffness": K_Z for a in axles})
    c, d = _drive_with(spec, manoeuvres={"step_duration": 2.0})
    run = simulate.run_drive(c, manoeuvres.iso7401(c, d), full=True)
    e = simulate.energy_balance(run)
    assert e["electrical"] > 10.0 and e["damper"] > 0.0
    assert abs(e["residual"]) <= 1e-6 * e["electrical"]
    assert e["electrical"] == pytest.approx(run.acc[0, :, kernel.ACC_E].sum(), rel=1e-9)


def test_tyres_without_damping_on_their_axle_are_refused(tyred):
    from asc_sizing.drive import manoeuvres, simulate

    c, d = _drive_with(tyred, roll_damping=0.0)
    with pytest.raises(ValueError, match="drive.roll_damping"):
        simulate.run_drive(c, manoeuvres.iso7401(c, d))


@pytest.fixture(scope="module")
def multibody():
    """The BMW 320i parameter set and its mapped spec with tyres (tests/multibody_oracle.py; the
    multi-body package is a test dependency, imported here: a missing oracle is an error, not a
    skipped test)."""
    import multibody_oracle as mb
    import yaml

    from asc_sizing.schema.loader import load_config_bytes

    p = mb.parameters(2)
    cfg, _, _ = load_config_bytes(yaml.safe_dump(mb.mapped_spec(p), sort_keys=False).encode(), "multibody.yaml")
    return mb, p, cfg


def test_passive_roll_gradient_against_the_multibody_model(multibody):
    """`asc drive --passive` on the ISO 4138 ramp against CommonRoad's multi-body BMW 320i in steady
    cornering at 60 km/h (an independent model): 0.9052 deg/(m/s^2). Within 2 %: the multi-body
    model also has lateral tyre compliance, unsprung-mass inertia and its own geometry (each about
    1 % of roll, partly cancelling). Without the tyres the roll plane reads 18 % low."""
    from asc_sizing.drive import kernel, manoeuvres, simulate

    mb, p, cfg = multibody
    g_mb = mb.steady_gradient(p, 60.0)
    assert g_mb == pytest.approx(0.9052, abs=5e-4)
    c, d = _drive_with(cfg, manoeuvres={"ramp_rate": 0.5, "ramp_end": 5.0})
    inp = manoeuvres.iso4138(c, d)
    run = simulate.run_drive(c, inp, passive=True)
    a, phi = inp.a_y, np.degrees(run.rec[:, kernel.REC_PHI])
    sel = (a >= 1.0) & (a <= 5.0)
    slope = np.polyfit(a[sel], phi[sel], 1)[0]  # with intercept: the ramp's constant lag drops out
    assert slope == pytest.approx(g_mb, rel=0.02)
    rigid_gradient = math.degrees(
        passive_gradient(
            cfg.vehicle.model_copy(
                update={
                    "front": cfg.vehicle.front.model_copy(update={"tyre_vertical_stiffness": None}),
                    "rear": cfg.vehicle.rear.model_copy(update={"tyre_vertical_stiffness": None}),
                }
            )
        )
    )
    assert rigid_gradient / g_mb - 1.0 < -0.15


def test_roll_inertia_axis_against_the_multibody_lane_change(multibody, tmp_path, run_cli):
    """The multi-body model's own ISO 3888-1 lane change at 60 km/h (tests/data, made by
    benchmarks/multibody_lane_change.py) replayed through `asc drive LOG --passive`: driven by the
    roll axis's lateral acceleration with the inertia about the roll axis, or by the centre of
    gravity's with the inertia about the centre of gravity, the peak roll is within 4 % of the
    multi-body model's (model differences about 2 %; the mixed pairing is 10-13 % off) and the two
    consistent pairings agree within 1 %; the hysteresis widths are within 5 % (found -0.6 % and
    +1.9 %; the tyres folded into the roll stiffness instead of axle states give +35 %)."""
    import yaml

    mb, p, _ = multibody
    data = np.loadtxt(
        Path(__file__).parent / "data" / "multibody-lane-change-bmw320i.csv", delimiter=",", comments="#", skiprows=7
    )
    t, a_G, a_R, roll = data.T
    from asc_sizing.drive.summary import hysteresis_width

    peak_mb = float(np.max(np.abs(roll)))
    peaks, widths = {}, {}
    for name, a, at in (("roll_axis", a_R, "roll_axis"), ("cg", a_G, "centre_of_gravity")):
        spec = mb.mapped_spec(p)
        spec["drive"]["log_lateral_acceleration_at"] = at
        spec_path = tmp_path / f"{name}.yaml"
        spec_path.write_text(yaml.safe_dump(spec, sort_keys=False), encoding="utf-8")
        log = tmp_path / f"{name}.csv"
        log.write_text("time [s],lateral_acceleration [m/s^2]\n" + "".join(f"{x:.4f},{y:.9g}\n" for x, y in zip(t, a)))
        r = run_cli(["drive", log, "-c", spec_path, "--passive", "-f", "json"])
        assert r.exit_code == 0, r.output
        s = json.loads(r.stdout)
        peaks[name] = s["peak_roll_deg"]
        # the hysteresis loop against the acceleration that drives the model: the multi-body
        # model's own roll against the same signal, read with the same definition
        widths[name] = (s["hysteresis_width_deg"], hysteresis_width(a, roll))
    for name, peak in peaks.items():
        assert peak == pytest.approx(peak_mb, rel=0.04), name
        assert widths[name][0] == pytest.approx(widths[name][1], rel=0.05), name
    assert peaks["roll_axis"] == pytest.approx(peaks["cg"], rel=0.01)


def test_tyres_without_damping_are_refused_with_the_line(write_config, run_cli):
    """A spec with tyres and a drive section without roll damping: exit 2 at drive.roll_damping."""
    from conftest import assert_input_error

    tr = "transmission_ratio: 0.301"
    tyre = f"{tr}\n    tyre_vertical_stiffness: 200 kN/m"
    spec = write_config({tr: tyre, "simulation:": "drive:\n  roll_damping: 0 N*m*s/rad\nsimulation:"})
    assert_input_error(
        run_cli(["drive", "-m", "iso7401", "-c", spec.path]),
        spec.path,
        line=spec.line_of("roll_damping: 0"),
        field="drive.roll_damping",
        message="needs roll damping",
    )


def test_implausible_roll_inertia_is_a_warning(rigid):
    """sqrt(I_cg/W_s) against the mean track: 542 kg*m^2 (the default) is 0.36, 5000 kg*m^2 is 1.09."""
    from asc_sizing.schema.drive import DriveSpec
    from asc_sizing.sheet.checks import AxleContext
    from asc_sizing.sheet.plausibility import _roll_gyration

    def warn(I_cg):
        c = rigid.model_copy(update={"drive": DriveSpec(roll_inertia_cg=I_cg)})
        return _roll_gyration(AxleContext.of(c, "front", {}))

    assert warn(542.0) is None
    w = warn(5000.0)
    assert w.id == "plausible_roll_radius_of_gyration" and w.passed is False
    assert w.value == pytest.approx(math.sqrt(5000.0 / W_S) / ((D["f"] + D["r"]) / 2), rel=1e-12)
