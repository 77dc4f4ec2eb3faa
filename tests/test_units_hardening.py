"""Units: angles are not plain numbers, conversions never return inf, messages stay short
(issue 11).

pint takes the radian as dimensionless, so without a rule of its own it would read ``20 deg``
as the number 0.349 and ``90 %`` as 0.9 rad. Source of the expectations: the rule of
:func:`drillwave.units._angles_differ` (a unit counts an angle as often as the target does;
rates convert through 2π; a per-radian target takes a unit without the radian) and the exact
definitions (1 deg = π/180 rad, 1 rev = 2π rad): tolerance 1e-15 relative (one rounding).
"""

import math

import pytest

from drillwave.errors import InputError
from drillwave.units import angle_factor, convert, excerpt, to_si


@pytest.mark.parametrize(
    ("text", "kind", "words"),
    [
        ("20 deg", "dimensionless", "counts an angle"),
        ("5 rad", "dimensionless", "counts an angle"),
        ("90 %", "angle", "not an angle unit"),
        ("45 ft/ft", "angle", "not an angle unit"),
        ("0.5 1", "angle", "not an angle unit"),
        ("3 rpm/gpm", "frequency_per_flow", "counts an angle, but a frequency per flow does not"),
    ],
)
def test_angles_and_plain_numbers_do_not_stand_for_each_other(text, kind, words):
    with pytest.raises(InputError, match=words):
        to_si(text, kind)


@pytest.mark.parametrize(
    ("text", "kind", "expected"),
    [
        ("20 %", "dimensionless", 0.2),
        ("0.3 ft/ft", "dimensionless", 0.3),
        ("90 deg", "angle", math.pi / 2),
        ("0.25 rev", "angle", math.pi / 2),
        ("60 rpm", "angular_velocity", 2 * math.pi),  # a rate: through 2π
        ("1 Hz", "angular_velocity", 2 * math.pi),
        ("60 rpm", "frequency", 1.0),
        ("100 N.m", "torsional_stiffness", 100.0),  # per radian implied
        ("3 deg/30m", "dogleg", math.radians(3) / 30),
    ],
)
def test_units_that_mean_the_same_still_convert(text, kind, expected):
    assert to_si(text, kind) == pytest.approx(expected, rel=1e-15)


def test_a_bare_angle_is_in_degrees():
    assert to_si(90, "angle", "oilfield") == pytest.approx(math.pi / 2, rel=1e-15)
    assert to_si(90, "angle", "si") == pytest.approx(math.pi / 2, rel=1e-15)


def test_angle_factor_is_degrees_per_unit_and_refuses_non_angles():
    assert angle_factor("deg") == 1.0
    assert angle_factor("rad") == pytest.approx(180 / math.pi, rel=1e-15)
    assert angle_factor("rev") == pytest.approx(360.0, rel=1e-15)
    for unit in ("%", "ft/ft", "1", "m"):
        with pytest.raises(InputError, match="cannot convert"):
            angle_factor(unit)


def test_convert_refuses_an_angle_for_a_number():
    with pytest.raises(InputError, match="counts an angle"):
        convert(1.0, "deg", "1")


@pytest.mark.parametrize(
    ("value", "kind", "words"),
    [
        ("1e300 GPa", "modulus", "too large"),  # 1e309 Pa: beyond the largest float
        ("1e307 lbf/in", "stiffness", "too large"),
        (10**400, "length", "too large"),  # an int the float cannot hold
        ("1e400 ft", "length", "too large"),
        ("1e-400 ft", "length", "underflows"),  # float("1e-400") is 0.0
    ],
)
def test_to_si_never_returns_inf_or_a_silent_zero(value, kind, words):
    with pytest.raises(InputError, match=words):
        to_si(value, kind)


def test_to_si_may_hand_inf_to_a_caller_that_words_the_refusal():
    assert to_si("1e300 GPa", "modulus", finite=False) == math.inf


def test_excerpt_keeps_numbers_and_texts_short():
    import numpy as np

    assert excerpt(np.float64("inf")) == "inf"
    assert excerpt(1 / 3) == "0.333333"
    assert excerpt(10**5000) == "a whole number of about 5001 digits"
    assert excerpt(123) == "123"
    assert excerpt(True) == "true"
    assert excerpt("1" * 300) == "111111...(300 digits)"
    assert len(excerpt("x" * 300)) == 40
