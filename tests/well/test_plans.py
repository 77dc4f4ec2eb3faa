"""Planned wells (drillwave.well.plans) against the closed-form geometry of builds and holds.

Source: a constant build rate r [rad/m] in a vertical plane is a circular arc of radius
R = 1/r; from inclination θ₁ to θ₂ it adds R (sin θ₂ − sin θ₁) of TVD and R (cos θ₁ − cos θ₂) of
horizontal displacement; a hold of length L at θ adds L cos θ and L sin θ. The plans are exact
arcs, so agreement is to rounding (1e-9 m on km-scale wells).
"""

from __future__ import annotations

import numpy as np
import pytest

from drillwave.errors import InputError
from drillwave.well.plans import (
    build_and_hold_plan,
    horizontal_plan,
    plan_from_mapping,
    s_shaped_plan,
    vertical_plan,
)

TOL = 1e-9  # [m] rounding on km-scale positions


def _radius(rate_deg_per_30m):
    return 30.0 / np.radians(rate_deg_per_30m)


def _station(s, md):
    i = int(np.flatnonzero(np.isclose(s.md_m, md, rtol=0, atol=1e-9))[0])
    return i


def test_vertical():
    s = vertical_plan(1000.0, step_m=30.0)
    assert s.source == "<plan:vertical>"
    np.testing.assert_allclose(s.tvd_m, s.md_m, atol=TOL)
    np.testing.assert_array_equal(s.north_m, 0.0)
    assert s.md_m[-1] == 1000.0 and s.md_m[0] == 0.0
    np.testing.assert_allclose(np.diff(s.md_m)[:-1], 30.0)  # last interval 1000 - 990 = 10
    assert np.diff(s.md_m)[-1] == pytest.approx(10.0)


def test_build_and_hold_closed_form():
    # Aarsnes & Shor (2018) synthetic well: vertical to 1500 m, 3 deg/30 m to 60 deg, TD 2500 m.
    s = build_and_hold_plan(1500.0, 3.0, 60.0, 2500.0, azimuth_deg=30.0, step_m=30.0)
    R = _radius(3.0)
    theta = np.radians(60.0)
    eob = 1500.0 + 600.0
    k = _station(s, eob)
    assert s.inc_deg[k] == 60.0 and s.inc_deg[-1] == 60.0
    assert s.tvd_m[k] == pytest.approx(1500.0 + R * np.sin(theta), abs=TOL)
    hd = R * (1 - np.cos(theta))
    assert np.hypot(s.north_m[k], s.east_m[k]) == pytest.approx(hd, abs=TOL)
    assert s.tvd_m[-1] == pytest.approx(s.tvd_m[k] + 400.0 * np.cos(theta), abs=TOL)
    assert s.closure_azimuth_deg == pytest.approx(30.0, abs=1e-9)
    # inside the build: TVD = KOP + R sin(inc) at every station
    build = (s.md_m > 1500) & (s.md_m <= eob)
    np.testing.assert_allclose(
        s.tvd_m[build], 1500 + R * np.sin(np.radians(s.inc_deg[build])), atol=TOL
    )
    np.testing.assert_allclose(s.dls_deg_per_30m[build], 3.0, atol=1e-9)
    np.testing.assert_allclose(s.dls_deg_per_30m[~build], 0.0, atol=1e-9)
    assert np.max(np.diff(s.md_m)) <= 30.0 + 1e-9


def test_build_and_hold_kickoff_between_grid_points():
    # the kickoff and end of build are stations even off the 30 m grid (exact arcs)
    s = build_and_hold_plan(1010.0, 2.5, 37.0, 2000.0)
    eob = 1010.0 + 37.0 / 2.5 * 30.0
    assert np.any(np.isclose(s.md_m, 1010.0)) and np.any(np.isclose(s.md_m, eob))
    R = _radius(2.5)
    k = _station(s, eob)
    assert s.tvd_m[k] == pytest.approx(1010.0 + R * np.sin(np.radians(37.0)), abs=TOL)


def test_horizontal_closed_form():
    s = horizontal_plan(2000.0, 600.0, 1500.0, azimuth_deg=135.0)
    R = 600.0 / (np.pi / 2)
    assert s.md_m[-1] == pytest.approx(4100.0)
    assert s.inc_deg[-1] == 90.0
    k = _station(s, 2600.0)
    assert s.tvd_m[k] == pytest.approx(2000.0 + R, abs=TOL)
    np.testing.assert_allclose(s.tvd_m[k:], 2000.0 + R, atol=TOL)  # horizontal lateral
    assert np.hypot(s.north_m[-1], s.east_m[-1]) == pytest.approx(R + 1500.0, abs=TOL)
    assert s.closure_azimuth_deg == pytest.approx(135.0, abs=1e-9)


def test_horizontal_other_final_inclination():
    s = horizontal_plan(500.0, 300.0, 200.0, final_inclination_deg=88.0)
    assert s.inc_deg[-1] == 88.0
    R = 300.0 / np.radians(88.0)
    k = _station(s, 800.0)
    assert s.tvd_m[k] == pytest.approx(500.0 + R * np.sin(np.radians(88.0)), abs=TOL)


def test_s_shaped_closed_form():
    s = s_shaped_plan(500.0, 2.0, 30.0, 400.0, 1.5, 3000.0, final_inclination_deg=5.0)
    r1, r2 = _radius(2.0), _radius(1.5)
    th, thf = np.radians(30.0), np.radians(5.0)
    eob = 500.0 + 30.0 / 2.0 * 30.0
    sod = eob + 400.0
    eod = sod + 25.0 / 1.5 * 30.0
    k = _station(s, eod)
    assert s.inc_deg[k] == 5.0 and s.inc_deg[-1] == 5.0
    tvd_eod = 500.0 + r1 * np.sin(th) + 400.0 * np.cos(th) + r2 * (np.sin(th) - np.sin(thf))
    hd_eod = r1 * (1 - np.cos(th)) + 400.0 * np.sin(th) + r2 * (np.cos(thf) - np.cos(th))
    assert s.tvd_m[k] == pytest.approx(tvd_eod, abs=TOL)
    assert s.north_m[k] == pytest.approx(hd_eod, abs=TOL)
    assert s.inc_deg[_station(s, sod)] == 30.0
    assert s.inc_deg.max() == 30.0
    drop = (s.md_m > sod) & (s.md_m <= eod)
    np.testing.assert_allclose(s.dls_deg_per_30m[drop], 1.5, atol=1e-9)


def test_plan_errors():
    with pytest.raises(InputError, match="ends inside the build"):
        build_and_hold_plan(1500.0, 3.0, 60.0, 2000.0)
    with pytest.raises(InputError, match="build_rate_deg_per_30m must be > 0"):
        build_and_hold_plan(1500.0, -3.0, 60.0, 3000.0)
    with pytest.raises(InputError, match=r"hold_inclination_deg must be in \(0, 180\)"):
        build_and_hold_plan(1500.0, 3.0, 0.0, 3000.0)
    with pytest.raises(InputError, match="must be smaller"):
        s_shaped_plan(500.0, 2.0, 30.0, 400.0, 1.5, 3000.0, final_inclination_deg=30.0)
    with pytest.raises(InputError, match="before the end of the drop"):
        s_shaped_plan(500.0, 2.0, 30.0, 400.0, 1.5, 1500.0)
    with pytest.raises(InputError, match="finite"):
        vertical_plan(float("nan"))
    with pytest.raises(InputError, match="step_m must be > 0"):
        vertical_plan(100.0, step_m=0.0)


# ---------------------------------------------------------------------------------------------
# plan_from_mapping
# ---------------------------------------------------------------------------------------------


def test_mapping_each_type_matches_function():
    # agreement with the direct calls (exact)
    cases = [
        ({"type": "vertical", "total_depth_m": 900}, vertical_plan(900.0)),
        (
            {
                "type": "build_and_hold",
                "kickoff_md_m": 1500,
                "build_rate_deg_per_30m": 3,
                "hold_inclination_deg": 60,
                "total_depth_m": 2500,
                "azimuth_deg": 10,
            },
            build_and_hold_plan(1500.0, 3.0, 60.0, 2500.0, azimuth_deg=10.0),
        ),
        (
            {
                "type": "horizontal",
                "kickoff_md": 1000,
                "build_length": 500,
                "lateral_length": 800,
                "step": 10,
            },
            horizontal_plan(1000.0, 500.0, 800.0, step_m=10.0),
        ),
        (
            {
                "type": "s_shaped",
                "kickoff_md_m": 500,
                "build_rate": 2,
                "hold_inclination": 30,
                "hold_length": 400,
                "drop_rate": 1.5,
                "total_depth": 3000,
            },
            s_shaped_plan(500.0, 2.0, 30.0, 400.0, 1.5, 3000.0),
        ),
    ]
    for mapping, expected in cases:
        got = plan_from_mapping(mapping)
        np.testing.assert_array_equal(got.md_m, expected.md_m)
        np.testing.assert_array_equal(got.tvd_m, expected.tvd_m)
        assert got.source == expected.source


def test_mapping_strings_with_units():
    # Source: unit definitions, 1 ft = 0.3048 m; 3 deg/100 ft = 3 · 30/30.48 deg/30 m.
    got = plan_from_mapping(
        {
            "type": "build_and_hold",
            "kickoff_md": "5000 ft",
            "build_rate": "3 deg/100ft",
            "hold_inclination": 45,
            "total_depth": "10000 ft",
        }
    )
    expected = build_and_hold_plan(5000 * 0.3048, 3 * 30 / 30.48, 45.0, 10000 * 0.3048)
    np.testing.assert_allclose(got.tvd_m[-1], expected.tvd_m[-1], rtol=1e-12)
    assert got.md_m[-1] == pytest.approx(3048.0, rel=1e-12)


@pytest.mark.parametrize(
    ("mapping", "where", "match"),
    [
        ({"type": "zigzag"}, "well.plan.type", "unknown plan type 'zigzag'"),
        ({"total_depth_m": 100}, "well.plan", "missing 'type'"),
        ({"type": "vertical"}, "well.plan.total_depth", "missing total_depth"),
        ({"type": "vertical", "total_depth_m": "abc"}, "well.plan.total_depth_m", "abc"),
        ({"type": "vertical", "total_depth_m": float("nan")}, "well.plan.total_depth_m", "finite"),
        ({"type": "vertical", "total_depth_m": True}, "well.plan.total_depth_m", "number"),
        (
            {"type": "vertical", "total_depth_m": "100 kg"},
            "well.plan.total_depth_m",
            "not a length",
        ),
        (
            {"type": "vertical", "total_depth_m": 100, "kickoff_md_m": 5},
            "well.plan.kickoff_md_m",
            "unknown key",
        ),
        (
            {"type": "vertical", "total_depth_m": 100, "total_depth": 100},
            "well.plan.total_depth",
            "same parameter",
        ),
        ({"type": "vertical", "total_depth_m": -100}, "well.plan", "must be > 0"),
        (
            {
                "type": "build_and_hold",
                "kickoff_md_m": 1500,
                "build_rate_deg_per_30m": 3,
                "hold_inclination_deg": 60,
                "total_depth_m": 1600,
            },
            "well.plan",
            "inside the build",
        ),
    ],
)
def test_mapping_errors(mapping, where, match):
    with pytest.raises(InputError, match=match) as info:
        plan_from_mapping(mapping, file="case.yaml")
    assert info.value.where == where
    assert info.value.file == "case.yaml"


def test_mapping_not_a_mapping():
    with pytest.raises(InputError, match="mapping"):
        plan_from_mapping([1, 2], file="c.yaml", where="well.plan")


def test_plan_errors_use_the_names_the_case_file_uses():
    # A case writes `kickoff`, not the SI parameter `kickoff_md_m`: errors say what was written.
    with pytest.raises(InputError, match="total_depth must be > 0, got -5") as info:
        plan_from_mapping({"type": "vertical", "total_depth": -5}, file="c.yaml")
    assert "total_depth_m" not in str(info.value)
    with pytest.raises(InputError, match="missing hold_inclination") as info:
        plan_from_mapping(
            {"type": "build_and_hold", "kickoff": 100, "build_rate": 3, "total_depth": 900},
            file="c.yaml",
        )
    assert info.value.where == "well.plan.hold_inclination"
