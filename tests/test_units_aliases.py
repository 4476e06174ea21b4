"""Unit spellings engineers write, and the suggestions for a misspelt unit or field."""

from __future__ import annotations

import math

import pytest

from asc_sizing.units import UnitError, parse_unit, to_si

DEG = math.pi / 180.0  # rad per degree


@pytest.mark.parametrize(
    ("text", "unit", "si"),
    [
        ("665 Nm", "N*m", 665.0),
        ("1.595 kNm/s", "N*m/s", 1595.0),
        ("49 Nm/deg", "N*m/rad", 49.0 / DEG),
        ("2807 Nm/rad", "N*m/rad", 2807.0),
        ("0.665 kNm", "N*m", 665.0),
        ("3000 rpm", "rad/s", 3000.0 * 2.0 * math.pi / 60.0),
        ("5 °", "rad", 5.0 * DEG),
        ("15 %", "", 0.15),
        ("250 mNm", "N*m", 0.25),
    ],
)
def test_aliases(text, unit, si):
    assert to_si(text, unit) == pytest.approx(si, rel=1e-12)


def test_nm_alias_has_the_dimension_of_a_torque():
    assert parse_unit("Nm").dim == parse_unit("N*m").dim
    assert parse_unit("Nm/deg").dim == parse_unit("N*m/rad").dim


@pytest.mark.parametrize(("text", "hint"), [("dgr", "deg"), ("Vv", "V"), ("kgg", "kg"), ("nM", "N*m"), ("NM", "N*m")])
def test_unknown_unit_suggests_the_nearest(text, hint):
    with pytest.raises(UnitError, match=f"did you mean {hint.replace('*', '[*]')}\\?"):
        parse_unit(text)


def test_nanometre_where_a_torque_is_expected_is_pointed_out():
    with pytest.raises(UnitError, match="'nm' is the nanometre"):
        to_si("665 nm", "N*m")


def test_misspelt_spec_field_gets_a_suggestion(write_config, run_cli):
    cfg = write_config({"  sprung_mass:": "  sprung_mas:"})
    res = run_cli(["size", cfg.path])
    assert res.exit_code == 2
    assert any("did you mean sprung_mass?" in line for line in res.error_lines()), res.stderr


def test_spec_accepts_the_aliases(write_config, run_cli, reference_text):
    assert "N*m/deg" in reference_text
    plain = run_cli(["size", write_config(name="a.yaml").path, "--format", "json"])
    alias = run_cli(["size", write_config({"N*m/deg": "Nm/deg"}, name="b.yaml").path, "--format", "json"])
    assert plain.exit_code == alias.exit_code == 0, alias.stderr
    strip = [line for line in alias.stdout.splitlines() if "b.yaml" not in line and "sha256" not in line]
    assert strip == [line for line in plain.stdout.splitlines() if "a.yaml" not in line and "sha256" not in line]
