"""Units: the one registry converts oilfield quantities exactly.

Source of every expected value: the exact definitions (NIST SP 811): 1 ft = 0.3048 m,
1 in = 0.0254 m, 1 lb = 0.45359237 kg, 1 lbf = 4.4482216152605 N, 1 US gal = 3.785411784e-3 m³,
1 psi = 6894.757293168 Pa. Tolerance 1e-12 relative: the conversions are exact up to round-off.
"""

import math

import pytest

from drillwave.errors import InputError
from drillwave.units import SYNONYMS, convert, to_si, unit_of

LB = 0.45359237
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
