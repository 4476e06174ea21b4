"""The unit parser against pint (test-only): every unit, every prefix, the grammar, the errors."""

from __future__ import annotations

import functools
import math

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from asc_sizing import units
from asc_sizing.units import UnitError, describe, from_si, parse_quantity, parse_unit, to_si


@functools.cache
def ureg():
    """pint's registry, made on first use (importing pint costs about a second: not at collection)."""
    import pint

    return pint.UnitRegistry()


# our spelling -> pint's, where they differ (pint has no "gn" or "rev")
PINT_NAME = {"gn": "g_n", "rev": "revolution"}
# pint dimension / base unit -> index in our dimension vector (kg, m, s, A, rad)
PINT_BASE = {"kilogram": 0, "meter": 1, "second": 2, "ampere": 3, "radian": 4}

REL = 1e-12


def pint_unit(expr: str) -> units.Unit:
    """Factor to SI and dimension vector of a pint unit expression, angle kept as radian."""
    q = ureg().Quantity(1.0, expr).to_base_units()
    dim = [0, 0, 0, 0, 0]
    for name, exp in q._units.items():
        assert name in PINT_BASE, f"pint base unit {name!r} of {expr!r} has no counterpart"
        assert float(exp).is_integer()
        dim[PINT_BASE[name]] = int(exp)
    return units.Unit(float(q.magnitude), tuple(dim))


def assert_same(ours: units.Unit, theirs: units.Unit) -> None:
    assert ours.dim == theirs.dim
    assert ours.factor == pytest.approx(theirs.factor, rel=REL)


# ------------------------------------------------------------------ the unit table vs pint
@pytest.mark.parametrize("name", sorted(units._BASE))
def test_every_table_unit_converts_like_pint(name):
    assert_same(parse_unit(name), pint_unit(PINT_NAME.get(name, name)))


def test_standard_gravity_is_g0_and_gn_not_g():
    assert parse_unit("g0").factor == pint_unit("standard_gravity").factor == 9.80665
    assert parse_unit("gn") == parse_unit("g0")
    assert parse_unit("g") == pint_unit("gram")  # g is the gram, as in pint


PREFIXED = sorted(p + u for u in units._PREFIXABLE for p in units._PREFIX)


@pytest.mark.parametrize("name", PREFIXED)
def test_every_prefix_on_every_prefixable_unit_converts_like_pint(name):
    assert_same(parse_unit(name), pint_unit(name))


@pytest.mark.parametrize("name", ["kh", "kmin", "Mt", "klb", "mdeg", "krpm", "kg0"])
def test_units_without_prefixes_reject_them(name):
    with pytest.raises(UnitError, match="unknown unit"):
        parse_unit(name)


@pytest.mark.parametrize(
    "ours, pints",
    [
        ("N*m/deg", "N*m/deg"),
        ("N*m/rad", "N*m/rad"),
        ("V/(rad/s)", "V/(rad/s)"),
        ("V*s/rad", "V*s/rad"),
        ("N*m*s/rad", "N*m*s/rad"),
        ("kg*m^2", "kg*m**2"),
        ("kg*m**2", "kg*m**2"),
        ("kg m^2", "kg*m**2"),  # juxtaposition multiplies
        ("N m", "N*m"),
        ("N m/deg", "N*m/deg"),
        ("N·m", "N*m"),
        ("m²", "m**2"),
        ("m³/s²", "m**3/s**2"),
        ("s⁻¹", "1/s"),
        ("s^-1", "1/s"),
        ("1/s", "1/s"),
        ("m/s/s", "m/s**2"),  # left to right
        ("kg/m/s^2", "kg/(m*s**2)"),
        ("(kg*m)^2/(s^2)^2", "kg**2*m**2/s**4"),
        ("m/s^3", "m/s**3"),
        ("g0/s", "standard_gravity/s"),
        ("deg/s", "deg/s"),
        ("rpm", "rpm"),
        ("mH", "mH"),
        ("kΩ", "kohm"),
        ("µA", "uA"),
        ("μA", "uA"),
        ("lbf*ft", "lbf*ft"),
        ("  N * m  ", "N*m"),
    ],
)
def test_compound_expressions_match_pint(ours, pints):
    assert_same(parse_unit(ours), pint_unit(pints))


# random products and quotients of table units with prefixes and exponents
FACTOR_NAMES = sorted(set(units._BASE) - {"%", "percent"}) + [p + "m" for p in "kcmu"] + ["kN", "mA", "MPa"]
_factor = st.tuples(st.sampled_from(FACTOR_NAMES), st.integers(-3, 3).filter(bool))


def _spell(name: str, exp: int, style: int) -> str:
    if exp == 1:
        return name
    if style == 0:
        return f"{name}^{exp}"
    if style == 1:
        return f"{name}**{exp}"
    sup = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")
    return name + str(exp).translate(sup)


@settings(max_examples=60, deadline=None, database=None)
@given(
    factors=st.lists(_factor, min_size=1, max_size=4),
    joins=st.lists(st.sampled_from(["*", " ", "·", "/"]), min_size=3, max_size=3),
    style=st.integers(0, 2),
)
def test_random_expressions_match_pint(factors, joins, style):
    text = _spell(*factors[0], style)
    expected = pint_unit(PINT_NAME.get(factors[0][0], factors[0][0])) ** factors[0][1]
    for (name, exp), join in zip(factors[1:], joins):
        text += join + _spell(name, exp, style)
        f = pint_unit(PINT_NAME.get(name, name)) ** exp
        # "/" divides by the next factor only; "*", "·" and a space multiply
        expected = expected / f if join == "/" else expected * f
    assert_same(parse_unit(text), expected)


# ------------------------------------------------------------------ quantities
@pytest.mark.parametrize(
    "text, unit, pint_text",
    [
        ("49 N*m/deg", "N*m/rad", "49 N*m/deg"),
        ("1762 kg", "kg", "1762 kg"),
        ("103 mm", "m", "103 mm"),
        ("0.1 mH", "H", "0.1 mH"),
        ("150 deg/s", "rad/s", "150 deg/s"),
        ("1.4 g0/s", "m/s^3", "1.4 standard_gravity/s"),
        ("0.5 g0", "m/s^2", "0.5 standard_gravity"),
        ("3000 rpm", "rad/s", "3000 rpm"),
        ("0.000196 kg*m^2", "kg*m^2", "0.000196 kg*m**2"),
        ("1e3 mm", "m", "1000 mm"),
        (".5 m", "m", "0.5 m"),
        ("+2 m", "m", "2 m"),
        ("-3.5e-1 N*m", "N*m", "-0.35 N*m"),
        ("2m", "m", "2 m"),
        ("25 1/s", "Hz", "25 Hz"),
        ("10 V/(rad/s)", "V*s/rad", "10 V*s/rad"),
        ("0.15 N*m/A", "V*s", "0.15 V*s"),
    ],
)
def test_quantities_convert_like_pint(text, unit, pint_text):
    expected = ureg().Quantity(pint_text).to(unit.replace("^", "**")).magnitude
    assert to_si(text, unit) == pytest.approx(expected, rel=REL)


def test_bare_numbers_are_read_in_the_expected_unit():
    assert to_si(1762, "kg") == 1762.0
    assert to_si(0.452, "m") == 0.452
    assert to_si("1762", "kg") == 1762.0  # a number inside a string, no unit
    assert to_si(2, "mm") == pytest.approx(0.002, rel=REL)
    assert to_si(1, "deg") == pytest.approx(math.pi / 180, rel=REL)


def test_percent_is_dimensionless():
    assert to_si("50 %", "") == pytest.approx(0.5)
    assert to_si("5 percent", "") == pytest.approx(0.05)


def test_parse_quantity_splits_number_and_unit():
    value, unit = parse_quantity("49 N*m/deg")
    assert value == 49.0 and unit == parse_unit("N*m/deg")
    assert parse_quantity("7") == (7.0, None)


def test_from_si_inverts_to_si():
    for unit in ("deg", "mm", "N*m/deg", "g0", "rpm"):
        assert from_si(to_si(f"3.25 {unit}", unit), unit) == pytest.approx(3.25, rel=REL)


def test_describe_dimensions():
    assert describe(parse_unit("N*m").dim) == "kg*m^2/s^2"
    assert describe(parse_unit("N*m/rad").dim) == "kg*m^2/(s^2*rad)"
    assert describe(parse_unit("").dim) == "dimensionless"
    assert describe(parse_unit("1/s").dim) == "1/s"


# ------------------------------------------------------------------ errors
@pytest.mark.parametrize(
    "value, unit",
    [
        ("5 m", "kg"),
        ("1762 m", "kg"),
        ("17 V", "A"),
        ("0.1 mH", "ohm"),
        ("5 m/s", "m/s^2"),
        ("1 rad", ""),  # an angle is not a pure number here
        ("2 s", "Hz"),
    ],
)
def test_wrong_dimension_is_an_error_naming_both_dimensions(value, unit):
    with pytest.raises(UnitError, match="has dimension") as exc:
        to_si(value, unit)
    assert describe(parse_unit(unit).dim) in str(exc.value)
    assert describe(parse_quantity(value)[1].dim) in str(exc.value)


def test_angle_is_its_own_dimension():
    # a torque where a stiffness per angle is expected is rejected, not silently read per radian
    with pytest.raises(UnitError, match="has dimension kg\\*m\\^2/s\\^2"):
        to_si("49 N*m", "N*m/deg")
    with pytest.raises(UnitError):
        to_si("49 N*m/deg", "N*m")
    with pytest.raises(UnitError):
        to_si("150 1/s", "rad/s")
    assert to_si("49 N*m/deg", "N*m/rad") == pytest.approx(49 * 180 / math.pi, rel=REL)


def test_gram_for_acceleration_gives_the_hint():
    with pytest.raises(UnitError, match="'g' is the gram; write standard gravity as 'g0' or 'gn'"):
        to_si("0.5 g", "m/s^2")
    with pytest.raises(UnitError, match="gram"):
        to_si("1.4 g/s", "m/s^3")
    # no hint where no gram was written
    with pytest.raises(UnitError) as exc:
        to_si("0.5 kg", "m/s^2")
    assert "gram" not in str(exc.value)


@pytest.mark.parametrize(
    "text, match",
    [
        ("stone", "unknown unit"),
        ("kgg", "unknown unit"),
        ("m2", "unknown unit"),
        ("N*(m", "ends too early|unbalanced"),
        ("N*m)", "unexpected"),
        ("(N*m", "ends too early|unbalanced"),
        ("m^x", "whole number"),
        ("m^2.5", "unexpected|cannot read"),
        ("m^", "ends too early"),
        ("kg//m", "unexpected"),
        ("*m", "unexpected"),
        ("m*", "ends too early"),
        ("2 m", "unexpected"),
        ("m$", "cannot read"),
    ],
)
def test_malformed_unit_expressions_raise(text, match):
    with pytest.raises(UnitError, match=match):
        parse_unit(text)


@pytest.mark.parametrize(
    "value, match",
    [
        (True, "boolean"),
        (None, "NoneType"),
        ([1, 2], "list"),
        ({"value": 1}, "dict"),
        ("abc", "expected a number"),
        ("", "expected a number"),
        ("1762 stone", "unknown unit"),
    ],
)
def test_non_quantities_raise(value, match):
    with pytest.raises(UnitError, match=match):
        to_si(value, "kg")


def test_unit_error_is_a_value_error():
    assert issubclass(UnitError, ValueError)
