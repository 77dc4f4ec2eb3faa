"""Units: the one registry converts oilfield quantities exactly.

Source of every expected value: the exact definitions (NIST SP 811): 1 ft = 0.3048 m,
1 in = 0.0254 m, 1 lb = 0.45359237 kg, 1 lbf = 4.4482216152605 N, 1 US gal = 3.785411784e-3 m³,
1 psi = 6894.757293168 Pa. Tolerance 1e-12 relative: the conversions are exact up to round-off.
"""

import math
from fractions import Fraction

import pytest

from drillwave.errors import InputError
from drillwave.units import SYNONYMS, case_insensitive_names, convert, to_si, unit_of

LB = 0.45359237
LB_KG = Fraction(45359237, 100000000)
LBF = 4.4482216152605
GAL = 3.785411784e-3


@pytest.mark.parametrize(
    ("text", "kind", "expected"),
    [
        ("5 in", "diameter", 5 * 0.0254),
        ("1000 ft", "length", 304.8),
        ("19.5 lb/ft", "mass_per_length", 19.5 * LB / 0.3048),
        ("10 ppg", "density", 10 * LB / GAL),
        ("1.2 SG", "density", 1200.0),
        ("30 klbf", "wob", 30e3 * LBF),
        ("2.85e6 lbf/in", "stiffness", 2.85e6 * LBF / 0.0254),
        ("1000 ft-lbf", "torque", 1000 * 0.3048 * LBF),
        ("1000 ft·lbf", "torque", 1000 * 0.3048 * LBF),
        ("5000 psi", "pressure", 5000 * 6894.757293168),
        ("500 gpm", "flow_rate", 500 * GAL / 60),
        ("60 rpm", "angular_velocity", 2 * math.pi),
        ("20 cP", "viscosity", 0.02),
        ("3 deg/100ft", "dogleg", math.radians(3) / 30.48),
        ("3 deg/30m", "dogleg", math.radians(3) / 30.0),
        ("207 GPa", "modulus", 207e9),
        ("35000 lb", "mass", 35000 * LB),
        ("90 deg", "angle", math.pi / 2),
        ("0.3 rev/gal", "revolutions_per_volume", 0.3 * 2 * math.pi / GAL),
    ],
)
def test_string_quantities_convert_exactly(text, kind, expected):
    assert to_si(text, kind) == pytest.approx(expected, rel=1e-12)


def test_bare_numbers_take_the_unit_system_default():
    # Defaults documented in drillwave.units.DEFAULT_UNITS: oilfield diameters in inches,
    # lengths in feet, WOB in klbf; SI in metres and newtons.
    assert to_si(5, "diameter", "oilfield") == pytest.approx(0.127, rel=1e-12)
    assert to_si(100, "length", "oilfield") == pytest.approx(30.48, rel=1e-12)
    assert to_si(30, "wob", "oilfield") == pytest.approx(30e3 * LBF, rel=1e-12)
    assert to_si(0.127, "diameter", "si") == 0.127
    assert to_si(10, "density", "oilfield") == pytest.approx(10 * LB / GAL, rel=1e-12)


def test_unknown_unit_and_wrong_dimension_are_input_errors():
    with pytest.raises(InputError, match="unknown unit 'furlongz'"):
        to_si("5 furlongz", "length")
    with pytest.raises(InputError, match="not a length unit"):
        to_si("5 ppg", "length")
    with pytest.raises(InputError, match="not a number"):
        to_si("five in", "length")
    with pytest.raises(InputError, match="not finite"):
        to_si(float("nan"), "length")
    with pytest.raises(InputError):
        to_si(True, "length")


def test_synonyms_are_exact_not_substrings():
    # "inch" is a pint name, "inches" a synonym; "xin" must not match "in" by substring.
    assert unit_of("inches") == unit_of("in")
    with pytest.raises(InputError):
        unit_of("xin")
    assert all(key == " ".join(key.split()) for key in SYNONYMS)


def test_convert_round_trip():
    assert convert(convert(12.5, "in", "m"), "m", "in") == pytest.approx(12.5, rel=1e-14)
    with pytest.raises(InputError, match="cannot convert"):
        convert(1.0, "ft", "psi")


def test_cycle_and_angular_rates_differ_by_two_pi():
    # pint takes the radian as dimensionless; drillwave converts cycles (Hz) and turns (rpm)
    # explicitly: 16 rpm is 16/60 Hz, and 1 Hz is 2π rad/s (exact).
    assert to_si("16 rpm", "frequency") == pytest.approx(16 / 60, rel=1e-14)
    assert to_si("1 Hz", "angular_velocity") == pytest.approx(2 * math.pi, rel=1e-14)
    assert to_si("2 cps", "frequency") == 2.0
    assert to_si("60 rpm", "angular_velocity") == pytest.approx(2 * math.pi, rel=1e-14)
    assert to_si("6.283185307179586 rad/s", "frequency") == pytest.approx(1.0, rel=1e-14)


def test_aot_frequency_per_flow():
    # 0.032 Hz per gpm at 500 gpm is 16 Hz whatever the units it is written in (exact).
    per_flow = to_si("0.032 Hz/gpm", "frequency_per_flow")
    assert per_flow * to_si("500 gpm", "flow_rate") == pytest.approx(16.0, rel=1e-12)
    assert to_si(0.032, "frequency_per_flow", "oilfield") == pytest.approx(per_flow, rel=1e-14)


# ------------------------------------------------------------------------------------------
# Fractions as engineers write them. Expected values: exact rational arithmetic on the
# definitions (1 in = 0.0254 m, 1 ft = 0.3048 m, NIST SP 811), rounded once to a float, so the
# comparisons are exact (==), not approximate.
# ------------------------------------------------------------------------------------------

IN_M = Fraction(254, 10000)
FT_M = Fraction(3048, 10000)


@pytest.mark.parametrize(
    ("text", "kind", "expected"),
    [
        ("8-1/2 in", "diameter", float(Fraction(17, 2) * IN_M)),  # 0.2159 m
        ("8 1/2 in", "diameter", float(Fraction(17, 2) * IN_M)),
        ("8-1/2in", "diameter", float(Fraction(17, 2) * IN_M)),
        ("2 13/16 in", "diameter", float(Fraction(45, 16) * IN_M)),
        ('12-1/4"', "diameter", float(Fraction(49, 4) * IN_M)),
        ("5/8 in", "diameter", float(Fraction(5, 8) * IN_M)),
        ("1-1/2 ft", "length", float(Fraction(3, 2) * FT_M)),  # 0.4572 m
        ("-1/2 in", "diameter", float(-Fraction(1, 2) * IN_M)),
        ("3/2 in", "diameter", float(Fraction(3, 2) * IN_M)),
        ("1/2 lb/ft", "mass_per_length", float(Fraction(1, 2) * LB_KG / FT_M)),
    ],
)
def test_fractions_convert_exactly(text, kind, expected):
    assert to_si(text, kind) == expected


def test_fraction_and_decimal_are_the_same_exact_value():
    assert to_si("8-1/2 in", "diameter") == to_si("8.5 in", "diameter") == 0.2159
    assert to_si("1-1/2 ft", "length") == 0.4572
    assert to_si("10300 ft", "length") == 3139.44 == 10300 * 0.3048
    assert to_si(10300, "length", "oilfield") == 3139.44
    assert to_si("8 1/2", "diameter", "oilfield") == 0.2159  # the case's unit for a bare one
    assert convert(1.0, "ft", "m") == 0.3048


@pytest.mark.parametrize(
    ("text", "why"),
    [
        ("8-1/0 in", "denominator of 1/0 is 0"),
        ("5/0 in", "denominator of 5/0 is 0"),
        ("1//2 in", "8-1/2, 8 1/2, 2 13/16 or 5/8"),
        ("-1/2-3 in", "8-1/2, 8 1/2, 2 13/16 or 5/8"),
        ("8.5-1/2 in", "8-1/2, 8 1/2, 2 13/16 or 5/8"),
        ("1.5/2 in", "8-1/2, 8 1/2, 2 13/16 or 5/8"),
        ("8 1/2/3 in", "8-1/2, 8 1/2, 2 13/16 or 5/8"),
        ("8-3/2 in", "must be below 1"),
    ],
)
def test_malformed_fractions_say_what_is_allowed(text, why):
    with pytest.raises(InputError, match="is not a number with a unit") as info:
        to_si(text, "diameter")
    assert why in info.value.message
    assert "denominator > 0" in info.value.message


def test_a_unit_with_a_slash_after_a_number_is_not_a_fraction():
    # "5 1/s" is 5 per second, not 5 and a fraction; "0.3 -" is dimensionless.
    assert to_si("5 1/s", "frequency") == 5.0
    assert to_si("0.3 -", "dimensionless") == 0.3


# ------------------------------------------------------------------------------------------
# Capitals: accepted only where case cannot change the meaning (rule built from SYNONYMS).
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("text", "same_as", "kind"),
    [
        ("500 GPM", "500 gpm", "flow_rate"),
        ("10 PPG", "10 ppg", "density"),
        ("100 FT", "100 ft", "length"),
        ("5 IN", "5 in", "diameter"),
        ("5000 LBF", "5000 lbf", "force"),
        ("30 KLBF", "30 klbf", "wob"),
        ("5000 PSI", "5000 psi", "pressure"),
        ("120 RPM", "120 rpm", "angular_velocity"),
        ("120 Rpm", "120 rpm", "angular_velocity"),
        ("20 CP", "20 cP", "viscosity"),
        ("16 HZ", "16 Hz", "frequency"),
        ("1000 FT-LBF", "1000 ft-lbf", "torque"),
        ("19.5 LB/FT", "19.5 lb/ft", "mass_per_length"),
        ("3 DEG/100FT", "3 deg/100ft", "dogleg"),
        ("2.85e6 LBF/IN", "2.85e6 lbf/in", "stiffness"),
        ("30 MIN", "30 min", "time"),
    ],
)
def test_capitals_where_case_cannot_change_the_meaning(text, same_as, kind):
    assert to_si(text, kind) == to_si(same_as, kind)


def test_capitals_keep_the_cycle_and_turn_rates_apart():
    # "HZ" is a cycle rate and "Rpm" a turn rate, as "Hz" and "rpm" are (2π between them).
    assert to_si("1 HZ", "angular_velocity") == pytest.approx(2 * math.pi, rel=1e-14)
    assert to_si("60 Rpm", "frequency") == pytest.approx(1.0, rel=1e-14)


@pytest.mark.parametrize(
    ("text", "kind"),
    [
        ("5 Mm", "length"),  # megametre in SI: never the millimetre
        ("5 MM", "length"),
        ("5 M", "length"),
        ("5 S", "time"),
        ("5 G", "mass"),
        ("5 n", "force"),
        ("5 KN", "force"),
        ("5 KG", "mass"),
        ("5 mpa", "pressure"),  # mPa or MPa?
        ("5 PA", "pressure"),  # the petaampere
        ("5 pA", "pressure"),  # the picoampere
        ("5 nm", "torque"),  # the nanometre, not N·m
        ("5 NM", "torque"),
        ("5 Gal", "flow_rate"),  # the galileo
        ("5 lbf*S/ft^2", "damping_per_length"),
        ("5 RAD/S", "angular_velocity"),
        ("5 KG/M3", "density"),
    ],
)
def test_capitals_are_refused_where_case_changes_the_meaning(text, kind):
    with pytest.raises(InputError, match="unknown unit"):
        to_si(text, kind)


def test_mm_in_other_capitals_is_never_the_millimetre():
    with pytest.raises(InputError, match="'Mm' is not 'mm'"):
        unit_of("Mm")
    assert unit_of("mm") == unit_of("millimeter" if "millimeter" in SYNONYMS else "mm")
    assert to_si("5 mm", "length") == 0.005


def test_the_case_insensitive_names_follow_from_the_table():
    folded = case_insensitive_names()
    # The rule, checked on the table itself: a name is accepted in other capitals only if
    # every table name with its lower case means the same unit, and no word of it is a
    # single letter or an SI prefix on an SI symbol.
    for lower, key in folded.items():
        assert key in SYNONYMS and key.lower() == lower
        assert len({SYNONYMS[k] for k in SYNONYMS if k.lower() == lower}) == 1
    for name in ("gpm", "ppg", "ft", "in", "lbf", "klbf", "psi", "rpm", "cp", "hz", "lb/ft"):
        assert name in folded, name
    for name in ("m", "mm", "km", "kg", "kn", "mpa", "gpa", "kpa", "s", "ms", "n", "g", "nm"):
        assert name not in folded, name
    for name in ("n.m", "rad/s", "kg/m3", "l/min", "t", "h", "a", "w", "kw", "dan"):
        assert name not in folded, name


def test_the_quoted_pound_sign_is_a_unit():
    # "#/ft" in a quoted YAML string is not a comment: it is the synonym of lb/ft.
    assert to_si("19.5 #/ft", "mass_per_length") == to_si("19.5 lb/ft", "mass_per_length")


def test_a_cycle_is_a_turn_for_every_rate_unit():
    # Definition: 1 Hz = 1 cycle/s = 1 rev/s = 2*pi rad/s = 60 rpm = 360 deg/s, whatever unit
    # names are combined (pint alone takes the radian as dimensionless and would read
    # 1 rev/s as 2*pi Hz). Exact up to the one 2*pi rounding.
    import math

    from drillwave.units import convert, from_si, to_si

    two_pi = 2 * math.pi
    assert to_si("1 rev/s", "frequency") == pytest.approx(1.0, rel=1e-15)
    assert to_si("360 deg/s", "frequency") == pytest.approx(1.0, rel=1e-15)
    assert to_si("60 rpm", "frequency") == pytest.approx(1.0, rel=1e-15)
    assert to_si("6.283185307179586 rad/s", "frequency") == pytest.approx(1.0, rel=1e-15)
    assert to_si("1 Hz", "angular_velocity") == pytest.approx(two_pi, rel=1e-15)
    assert to_si("1 1/s", "angular_velocity") == pytest.approx(two_pi, rel=1e-15)
    assert to_si("60 rpm", "angular_velocity") == pytest.approx(two_pi, rel=1e-15)
    assert convert(60, "rpm", "Hz") == pytest.approx(1.0, rel=1e-15)
    assert convert(1, "Hz", "rpm") == pytest.approx(60.0, rel=1e-15)
    assert convert(30, "rpm", "rad/s") == pytest.approx(math.pi, rel=1e-15)  # both angles
    assert from_si(1.0, "frequency", "rpm") == pytest.approx(60.0, rel=1e-15)
    assert from_si(two_pi, "angular_velocity", "Hz") == pytest.approx(1.0, rel=1e-15)
    assert from_si(two_pi, "angular_velocity", "rpm") == pytest.approx(60.0, rel=1e-15)


def test_every_synonym_resolves():
    # The table is the only way names reach pint: each of its names must be usable, and the
    # torque and force prefixes it lists mean what they say (kft-lbf = 1000 ft·lbf,
    # daN = 10 N; 1 ft·lbf = 0.3048 m × 4.4482216152605 N exactly).
    from drillwave.units import SYNONYMS, to_si, unit_of

    for name in SYNONYMS:
        unit_of(name)
    assert to_si("2 kft-lbf", "torque") == pytest.approx(2000 * 0.3048 * 4.4482216152605, rel=1e-15)
    assert to_si("3 daN", "force") == pytest.approx(30.0, rel=1e-15)
