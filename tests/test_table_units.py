"""A unit in every numeric column and one unit per quantity: engineering notation in the report,
the drive's per-road-class table, the bench check's stiffness in the sheet's N*m/deg and its
gains without a unit of torque per torque."""

from __future__ import annotations

import pytest

from asc_sizing.output.numbers import eng, fixed


@pytest.mark.parametrize(
    "value, unit, text",
    [
        (5e-4, "m", "500 µm"),  # the air gap default, 0.5 mm (was 5.00000e-04 m)
        (1.5e7, "A/m^2", "15×10⁶ A/m²"),  # the current density default, 15 A/mm^2
        (2e4, "m", "20000 m"),
        (46.68, "N*m/deg", "46.68 N·m/deg"),
        (1e-4, "H", "100 µH"),
        (0.204, "ohm", "0.204 Ω"),
        (999_960.0, "W", "1 MW"),  # rounds up into the next prefix
        (1.2346e6, "N*m/rad", "1.235×10⁶ N·m/rad"),  # no prefix on a compound unit
        (0.0, "A", "0 A"),
        (None, "A", "–"),
    ],
)
def test_engineering_notation(value, unit, text):
    assert eng(value, unit) == text


def test_table_cells_have_no_exponent():
    assert [fixed(x) for x in (19999.4, 15850.2, 0.22014, 4.2)] == ["20000", "15850", "0.2201", "4.2"]


def test_the_road_class_table_names_every_unit_and_prints_no_exponent():
    from asc_sizing.cli.common import render_rich
    from asc_sizing.output import render

    road = {"name": "urban", "distance": 19999.4, "duration": 494.7, "mean_power": 7.283, "energy": 3603.0}
    s = {
        "manoeuvre": "roads",
        "mode": "active",
        "duration": 1270.0,
        "distance": 19999.4,
        "energy": 15850.2,
        "axles": {
            a: {
                "mean_power": 7.35,
                "energy": 9332.0,
                "regenerated_energy": 1103.0,
                "peak_current": 27.7,
                "rms_current": 4.3,
                "holding_share": 0.2,
                "peak_torque": 620.0,
            }
            for a in ("front", "rear")
        },
        "roads": [{**road, "peak_lateral_acceleration": 2.5}],
    }
    table = render_rich(render("drive", "table", s))
    for header in ("distance [m]", "duration [s]", "mean power [W]", "energy [J]", "peak a_y [m/s^2]"):
        assert header in table  # "[m]" is text, not rich markup
    assert "2e+04" not in table and "1.585e+04" not in table and "20000" in table and "15850" in table
    md = render("drive", "markdown", s)
    assert "| road | distance [m] | duration [s] | mean power [W] | energy [J] | peak a_y [m/s^2] |" in md


def test_the_bench_check_gives_stiffness_in_the_sheets_unit_and_gains_without_one(run_cli):
    from conftest import ROOT

    examples = ROOT / "configs" / "bench" / "examples"
    res = run_cli(
        ["check", examples / "front-stiffness.csv", examples / "front-sine.csv", "--no-model", "-f", "markdown"]
    )
    assert res.exit_code == 0, res.output
    # the record's slope, 2807 N*m/rad = 49.0 N*m/deg (x pi/180), as the sheet's row
    assert "total_stiffness = 49 ± 0.0092 N*m/deg" in res.stdout and "N*m/rad" not in res.stdout
    assert "gain 1.056, lag 4.75 deg" in res.stdout and "N*m/N*m" not in res.stdout


def test_the_simulate_tables_keep_the_units_of_their_headers(run_cli):
    """rich reads "[s]" or "[deg]" in a plain-string header as markup and drops it ("stall time [s]"
    printed "stall time"): the headers are Text."""
    res = run_cli(["simulate", "step", "--duration", "0.2"])
    assert res.exit_code == 0, res.output
    assert "stall time [s]" in res.stdout and "max rate [N*m/s]" in res.stdout


def test_every_unit_on_the_reference_sheet_is_one_the_spec_reader_reads(reference_sheet):
    """A sheet's units are read by engineers and by consumers of the JSON: the unit of each check
    and of each of its terms, on the sheet and in the batched checks of the design space, is "-"
    (dimensionless) or a unit expression the spec reader accepts ("N*M", "n*m/rad" are not)."""
    from asc_sizing.units import UnitError, parse_unit

    sheet = reference_sheet[3]
    bad, seen = [], set()
    for a in sheet.actuators:
        for c in a.checks:
            for where, unit in ((c.id, c.unit), *((f"{c.id}.{t.name}", t.unit) for t in c.terms)):
                seen.add(unit)
                if unit != "-":
                    try:
                        parse_unit(unit)
                    except UnitError:
                        bad.append((a.axle, where, unit))
    # the batched checks behind the design space carry their own terms (the sheet rebuilds some)
    from asc_sizing.checks.batch import evaluate

    for c in evaluate(reference_sheet[0]).checks:
        for where, unit in ((c.id, c.unit), *((f"{c.id}.{t.name}", t.unit) for t in c.terms)):
            if unit != "-":
                try:
                    parse_unit(unit)
                except UnitError:
                    bad.append((c.axle, where, unit))
    assert bad == []
    assert {"N*m", "N*m/rad", "N*m/deg", "Hz", "A", "m/s^2"} <= seen


# The names of each check's terms on the reference sheet: what a consumer of the JSON keys on (the
# contract gives their structure, not their names). A regression golden, written in the paper's
# symbols; a renamed term is a change of the contract and belongs in the changelog, not by accident.
TERM_NAMES = {
    "holding_torque": ("m_a", "T_a", "magnification", "a_y", "beta"),
    "torque_at_current_limit": ("n", "eta_p", "K_t", "I_max", "tau_b"),
    "holding_magnification": ("eta_p", "eta_n"),
    "current_reduction_ratio": ("eta_p", "eta_n", "I_hold", "I_max"),
    "total_stiffness_consistency": ("tolerance",),
    "roll_stiffness_split": ("k_c_phi", "k_t_phi", "K_phi"),
    "torque_rate_model": ("V_test",),
    "torque_model": ("V", "at_current_limit", "torque_static"),
    "response_45deg": ("amplitude", "bandwidth"),
    "holding_current_ratio": ("hold_torque", "I_without", "I_with", "slip_ratio", "eq18_ratio"),
    "motor_fit": ("tau_m", "t_wall", "N_s", "P", "candidates", "P_spec", "D_core", "D_housing"),
}


def test_the_reference_sheet_names_its_terms_as_the_contract_does(reference_sheet):
    sheet = reference_sheet[3]
    names = {(a.axle, c.id): tuple(t.name for t in c.terms) for a in sheet.actuators for c in a.checks}
    for (axle, cid), got in names.items():
        if cid in TERM_NAMES:
            assert got == TERM_NAMES[cid], (axle, cid)
    assert {cid for _, cid in names} >= set(TERM_NAMES)
