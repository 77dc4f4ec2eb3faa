"""The time-domain and control sections of a case: the stickslip case holds Shor (2016)
Tables 5.2–5.3 and §5.6's controllers; gains are SI whatever the unit system; frequencies in
Hz become rad/s through 2π; every validation error is an InputError naming the field."""

from __future__ import annotations

import math

import pytest

from drillwave.case import case_from_mapping, load_case
from drillwave.errors import InputError, problems_of
from tests.conftest import read_case_mapping


def _with(**sections):
    data = read_case_mapping("stickslip")
    data.update(sections)
    return case_from_mapping(data, source="t.yaml")


_MATCHING = {"kind": "impedance_matching", "kp": 1, "ki": 1, "fraction": 0.5}
"""A minimal impedance-matching entry."""


def _error(**sections) -> InputError:
    with pytest.raises(InputError) as err:
        _with(**sections)
    return problems_of(err.value)[0]


def test_stickslip_holds_tables_5_2_and_5_3():
    """Table 5.2 (inertia 1200 kg·m², printed as N·m; VFD 200 Hz, no delay, 40000 N·m; encoder
    4 ms; speed filter 0; sensor delay 2 ms; controller delay 0), Table 5.3 (a 100, b 30,
    c 4000) and §5.6's gains, `stiff` first (simulate's default)."""
    case = load_case("stickslip")
    td = case.top_drive
    assert td.inertia == 1200.0 and td.gear_ratio == 1.0
    assert td.vfd.cutoff == pytest.approx(2 * math.pi * 200.0)
    assert td.vfd.delay == 0.0 and td.vfd.torque_limit == pytest.approx(40000.0)
    assert (td.encoder_filter, td.speed_filter) == pytest.approx((0.004, 0.0))
    assert (td.sensor_delay, td.controller_delay) == pytest.approx((0.002, 0.0))
    names = list(case.controllers)
    assert names[0] == "stiff"
    gains = {n: (c.kp, c.ki) for n, c in case.controllers.items() if c.kind == "pi"}
    assert gains == {
        "stiff": (38000.0, 100000.0),
        "stiff-soft": (3800.0, 10000.0),
        "tuned": (850.0, 1061.65),
        "tuned-off-bottom": (1350.0, 2107.6875),
    }
    pi2 = case.controllers["second-order"]
    assert (pi2.cf, pi2.a1, pi2.a2, pi2.b1, pi2.b2) == (100.0, 4.0, 0.1, 3.0, 1.0)
    fractions = {
        n: c.fraction for n, c in case.controllers.items() if c.kind == "impedance_matching"
    }
    assert fractions == {
        "matching-10": 0.1,
        "matching-25": 0.25,
        "matching-50": 0.5,
        "matching-100": 1.0,
    }
    rock = case.bit_rock
    assert (rock.a, rock.b, rock.c) == (100.0, 30.0, 4000.0)
    assert rock.cutoff_speed == pytest.approx(0.2 * 2 * math.pi / 60)  # calibrated, control.md
    assert rock.torque_at(math.sqrt(100 / 30)) == pytest.approx(4000 + 2 * math.sqrt(3000))
    assert case.friction.stick_speed == 1.0  # the documented default [rad/s]


def test_gains_are_si_in_an_oilfield_case_unless_written_with_a_unit():
    """The case is `units: oilfield`, yet bare kp/ki and Stribeck coefficients are SI; a unit
    converts (1 ft·lbf = 1.3558179483314004 N·m)."""
    case = _with(
        controllers={
            "a": {"kind": "pi", "kp": 38000, "ki": "1000 ft*lbf/rad"},
            "b": {"kind": "pi", "kp": "1 kN.m.s/rad", "ki": 0},
        },
        bit_rock={"a": "100 N.m.rad/s", "b": 30, "c": "4 kN.m", "cutoff_speed": "0.1 rad/s"},
    )
    assert case.controllers["a"].kp == 38000.0
    assert case.controllers["a"].ki == pytest.approx(1355.8179483314004)
    assert case.controllers["b"].kp == pytest.approx(1000.0)
    assert case.bit_rock.c == pytest.approx(4000.0) and case.bit_rock.a == 100.0


def test_cutoff_frequencies_become_rad_per_s():
    """200 Hz → 2π·200 rad/s; a cutoff written in rad/s stays what it says."""
    td = {"inertia": 1200, "vfd": {"cutoff": "1000 rad/s"}}
    assert _with(top_drive=td).top_drive.vfd.cutoff == pytest.approx(1000.0)
    assert _with(top_drive={"inertia": 1200, "vfd": {"cutoff": 50}}).top_drive.vfd.cutoff == (
        pytest.approx(2 * math.pi * 50)
    )


@pytest.mark.parametrize(
    "sections,where,words",
    [
        ({"top_drive": {"inertia": 1200, "vfd": {"cutoff": -200}}}, "top_drive.vfd.cutoff", "> 0"),
        ({"top_drive": {"vfd": {}}}, "top_drive.inertia", "missing"),
        ({"top_drive": {"inertia": 1200, "sensor_delay": "-2 ms"}}, "top_drive.sensor_delay", ""),
        ({"top_drive": {"inertia": 1200, "gear_ratio": 0}}, "top_drive.gear_ratio", "> 0"),
        ({"controllers": {"x": {"kind": "pid", "kp": 1}}}, "controllers.x", "pi2"),
        ({"controllers": {"x": {"kp": 1}}}, "controllers.x", "kind must be one of"),
        ({"controllers": {"x": {"kind": "pi", "ki": 1}}}, "controllers.x.kp", "missing"),
        ({"controllers": {"x": {"kind": "pi", "kp": -1, "ki": 1}}}, "controllers.x.kp", ">= 0"),
        ({"controllers": {"x": {"kind": "pi", "kp": "3 N.m", "ki": 1}}}, "controllers.x.kp", ""),
        (
            {"controllers": {"x": {"kind": "impedance_matching", "kp": 1, "ki": 1, "fraction": 2}}},
            "controllers.x.fraction",
            "<= 1",
        ),
        (
            {"controllers": {"x": {**_MATCHING, "low_pass_order": 3}}},
            "controllers.x.low_pass_order",
            "1 or 2",
        ),
        (
            {"controllers": {"x": {**_MATCHING, "low_pass_order": True}}},
            "controllers.x.low_pass_order",
            "1 or 2",
        ),
        (
            {"controllers": {"x": {**_MATCHING, "low_pass_order": "2"}}},
            "controllers.x.low_pass_order",
            "1 or 2",
        ),
        ({"controllers": {"x": {"kind": "pi2", "cf": 1}}}, "controllers.x.a1", "missing"),
        ({"controllers": {}}, "controllers", "at least 1"),
        ({"bit_rock": {"a": 100, "b": 30, "c": 4000}}, "bit_rock.cutoff_speed", "missing"),
        ({"setpoint": {"kind": "lag"}}, "setpoint", "time_constant"),
        ({"setpoint": {"kind": "ramp", "amplitude": 1}}, "setpoint", "does not apply"),
        (
            {"setpoint": {"kind": "noise", "amplitude": 1, "min_period": 5, "max_period": 1}},
            "setpoint",
            "shorter than max_period",
        ),
        ({"setpoint": {"kind": "file", "file": "a.csv", "speed_unit": "ft"}}, "setpoint", "unit"),
        ({"setpoint": {"kind": "wobble"}}, "setpoint.kind", "not allowed"),
        (
            {"friction": {"cased": 0.2, "open_hole": 0.3, "stick_speed": 0}},
            "friction.stick_speed",
            "> 0",
        ),
    ],
)
def test_every_section_error_names_the_field(sections, where, words):
    """Each broken rule is an InputError at its field path with what is allowed."""
    error = _error(**sections)
    assert error.file == "t.yaml"
    assert error.where == where
    assert words in error.message


def test_the_torque_low_pass_order_is_1_unless_written_2():
    """low_pass_order (Fig. 5.14's torque low pass as one or two first-order stages): 1 when
    absent (the behaviour before the field existed), 2 when written; the other entries refuse
    it (it is impedance_matching's only)."""
    case = _with(controllers={"a": _MATCHING, "b": {**_MATCHING, "low_pass_order": 2}})
    assert case.controllers["a"].low_pass_order == 1
    assert case.controllers["b"].low_pass_order == 2
    error = _error(controllers={"x": {"kind": "pi", "kp": 1, "ki": 1, "low_pass_order": 2}})
    assert error.where == "controllers.x.low_pass_order"


def test_replace_keeps_the_sections():
    """Case.replace re-validates SI values as they are (no second 2π, no unit change) and
    merges a controllers mapping key by key."""
    case = load_case("stickslip")
    again = case.replace(name="copy")
    assert again.top_drive == case.top_drive
    assert again.controllers == case.controllers
    assert again.bit_rock == case.bit_rock and again.setpoint == case.setpoint
    more = case.replace(controllers={"extra": {"kind": "pi", "kp": 1, "ki": 2}})
    assert list(more.controllers)[-1] == "extra" and "stiff" in more.controllers
