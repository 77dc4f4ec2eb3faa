"""Minimum curvature, interpolation and the Survey result (drillwave.well.survey).

Sources: exact circular-arc geometry (closed form), mpmath (independent library) for the ratio
factor, Shor (2016) eq. C.8 (the published dogleg formula) for the dogleg, and geometric
properties (a chord is never longer than its arc) with hypothesis.
"""

from __future__ import annotations

import json

import matplotlib

matplotlib.use("Agg")

import mpmath
import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from drillwave.errors import InputError
from drillwave.well.survey import (
    Survey,
    SurveyPoints,
    dogleg_angle,
    minimum_curvature,
    ratio_factor,
    survey_from_stations,
    tangent_vectors,
)

# ---------------------------------------------------------------------------------------------
# Exact wells made of circular arcs in arbitrary planes
# ---------------------------------------------------------------------------------------------


def _unit(v):
    return v / np.linalg.norm(v)


def _angles(t):
    inc = np.degrees(np.arctan2(np.hypot(t[0], t[1]), t[2]))
    azi = np.degrees(np.arctan2(t[1], t[0])) % 360.0
    return inc, azi


def _arc_well(seed, n_arcs=6, points_per_arc=3):
    """A well of circular arcs, each in its own (random) plane, with exact positions.

    An arc of length L and dogleg α starting at position p with tangent t, turning towards the
    unit normal n ⊥ t, has radius R = L/α and, at arc length s (angle κs, κ = α/L),
    tangent cos(κs) t + sin(κs) n and position p + R sin(κs) t + R (1 − cos κs) n.
    Returns MD, inclination, azimuth [deg] and exact (north, east, down) positions; stations at
    the arc ends and at random interior points (also exactly on the arcs).
    """
    rng = np.random.default_rng(seed)
    t = _unit(np.array([0.05, 0.02, 1.0]))
    p = np.zeros(3)
    md0 = 0.0
    md, tangents, positions = [0.0], [t], [p]
    for _ in range(n_arcs):
        length = rng.uniform(20.0, 400.0)
        alpha = rng.uniform(0.0, 1.3)  # up to ~75 deg in one arc
        n = _unit(np.cross(t, rng.normal(size=3)))  # random plane through the tangent
        kappa = alpha / length
        radius = length / alpha
        s_points = np.sort(np.concatenate([rng.uniform(0, length, points_per_arc), [length]]))
        for s in s_points:
            md.append(md0 + s)
            tangents.append(np.cos(kappa * s) * t + np.sin(kappa * s) * n)
            positions.append(
                p + radius * np.sin(kappa * s) * t + radius * (1 - np.cos(kappa * s)) * n
            )
        t, p, md0 = tangents[-1], positions[-1], md0 + length
    angles = np.array([_angles(v) for v in tangents])
    return np.array(md), angles[:, 0], angles[:, 1], np.array(positions), np.array(tangents)


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_positions_exact_on_3d_arcs(seed):
    # Source: exact arc geometry R sin, R(1 − cos) in each arc's plane. Minimum curvature is
    # exact for circular arcs, so the only error is rounding: 1e-6 m over a ~2 km well is far
    # above double-precision rounding (~1e-12 m) and far below the brief's 1 mm.
    md, inc, azi, exact, _ = _arc_well(seed)
    s = survey_from_stations(md, inc, azi)
    got = np.stack([s.north_m, s.east_m, s.tvd_m], axis=-1)
    np.testing.assert_allclose(got, exact, rtol=0, atol=1e-6)


@pytest.mark.parametrize("seed", [4, 5])
def test_interpolation_exact_on_3d_arcs(seed):
    # Source: exact arc geometry. Survey built from the arc end points only; the interior points
    # are predicted by slerp interpolation (Shor 2016 App. C; the eq. C.16 erratum in
    # docs/models/errata.md) and must land on the arc: positions to 1e-6 m, angles to 1e-9 deg
    # (rounding only).
    md, inc, azi, exact, tangents = _arc_well(seed, points_per_arc=3)
    ends = np.arange(0, md.size, 4)  # station 0 and every arc end (3 interior points per arc)
    s = survey_from_stations(md[ends], inc[ends], azi[ends])
    interior = np.setdiff1d(np.arange(md.size), ends)
    pts = s.at(md[interior])
    got = np.stack([pts.north_m, pts.east_m, pts.tvd_m], axis=-1)
    np.testing.assert_allclose(got, exact[interior], rtol=0, atol=1e-6)
    t_got = tangent_vectors(pts.inc_rad, pts.azi_rad)
    np.testing.assert_allclose(t_got, tangents[interior], rtol=0, atol=1e-11)


def test_build_section_closed_form():
    # Source: closed form for a vertical-plane build at 3 deg/30 m: R = 30/(3°) m,
    # TVD = KOP + R sin θ, displacement R (1 − cos θ). Exact up to rounding (1e-9 m).
    radius = 30.0 / np.radians(3.0)
    s = survey_from_stations([0, 1000, 1600], [0, 0, 60], [120, 120, 120])
    theta = np.radians(60.0)
    assert s.tvd_m[2] == pytest.approx(1000 + radius * np.sin(theta), abs=1e-9)
    disp = radius * (1 - np.cos(theta))
    assert s.north_m[2] == pytest.approx(disp * np.cos(np.radians(120)), abs=1e-9)
    assert s.east_m[2] == pytest.approx(disp * np.sin(np.radians(120)), abs=1e-9)
    # DLS: 60 deg over 600 m is 3 deg/30 m exactly (up to rounding)
    np.testing.assert_allclose(s.dls_deg_per_30m, [0, 0, 3.0], atol=1e-12)


# ---------------------------------------------------------------------------------------------
# Pure functions against independent references
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("beta", [0.0, 1e-9, 1e-6, 9.99e-5, 1e-4, 1.01e-4, 1e-3, 0.3, 1.5, 3.0])
def test_ratio_factor_against_mpmath(beta):
    # Source: mpmath at 50 digits of 2/β tan(β/2) (limit 1 at 0). Tolerance 4 ulp-ish (1e-15
    # relative) checks both the series branch and the closed form around the switch at 1e-4.
    with mpmath.workdps(50):
        b = mpmath.mpf(beta)
        exact = 1 if beta == 0 else 2 / b * mpmath.tan(b / 2)
    assert float(ratio_factor(beta)) == pytest.approx(float(exact), rel=1e-15, abs=0)


def test_dogleg_matches_eq_c8():
    # Source: Shor (2016) eq. C.8, α = 2 asin sqrt(sin²(Δθ/2) + sin θ1 sin θ2 sin²(Δφ/2)),
    # evaluated independently; the atan2 form must agree to 1e-12 rad (both well conditioned
    # away from α ≈ π, which the sample avoids).
    rng = np.random.default_rng(7)
    th1, th2 = rng.uniform(0, np.pi, (2, 500))
    ph1, ph2 = rng.uniform(0, 2 * np.pi, (2, 500))
    c8 = 2 * np.arcsin(
        np.sqrt(
            np.sin((th2 - th1) / 2) ** 2 + np.sin(th1) * np.sin(th2) * np.sin((ph2 - ph1) / 2) ** 2
        )
    )
    ok = c8 < 3.0
    got = dogleg_angle(tangent_vectors(th1, ph1), tangent_vectors(th2, ph2))
    np.testing.assert_allclose(got[ok], c8[ok], rtol=0, atol=1e-12)


def test_minimum_curvature_shapes_and_straight_hole():
    # Source: closed form for a straight inclined hole, Δp = ΔMD · t (RF = 1). Rounding: 1e-9 m.
    md = np.array([0.0, 100.0, 250.0])
    inc = np.radians([30.0, 30.0, 30.0])
    azi = np.radians([45.0, 45.0, 45.0])
    tvd, north, east, dogleg = minimum_curvature(md, inc, azi)
    assert tvd.shape == (3,) and dogleg.shape == (2,)
    np.testing.assert_allclose(tvd, md * np.cos(np.radians(30)), atol=1e-9)
    np.testing.assert_allclose(north, md * 0.5 * np.cos(np.radians(45)), atol=1e-9)
    np.testing.assert_allclose(east, north, atol=1e-9)
    np.testing.assert_allclose(dogleg, 0.0, atol=1e-15)


# ---------------------------------------------------------------------------------------------
# Properties (hypothesis)
# ---------------------------------------------------------------------------------------------

_stations = st.lists(
    st.tuples(st.floats(1.0, 200.0), st.floats(0.0, 180.0), st.floats(0.0, 359.99)),
    min_size=2,
    max_size=12,
)


def _survey(rows):
    md = np.cumsum([r[0] for r in rows])
    inc = [r[1] for r in rows]
    azi = [r[2] for r in rows]
    t = tangent_vectors(np.radians(inc), np.radians(azi))
    # consecutive tangents (nearly) opposite: the arc is undefined (refused) or ill-conditioned
    assume(np.all(dogleg_angle(t[:-1], t[1:]) < np.pi - 1e-3))
    return survey_from_stations(md, inc, azi)


@settings(max_examples=60, deadline=None)
@given(_stations, st.floats(0.01, 0.99))
def test_inserting_interpolated_station_changes_nothing(rows, fraction):
    # Source: property of the method — an interpolated point lies on the arc, so making it a
    # station splits the arc in two and every other position is unchanged. Tolerance 1e-6 m
    # (the brief): rounding is ~1e-12 m for km-scale wells except near 180° doglegs (excluded).
    s = _survey(rows)
    k = len(rows) // 2
    md_new = s.md_m[k - 1] + fraction * (s.md_m[k] - s.md_m[k - 1])
    p = s.at(md_new)
    md = np.insert(s.md_m, k, md_new)
    inc = np.insert(s.inc_deg, k, p.inc_deg)
    azi = np.insert(s.azi_deg, k, p.azi_deg)
    s2 = survey_from_stations(md, inc, azi)
    for name in ("tvd_m", "north_m", "east_m"):
        np.testing.assert_allclose(
            np.delete(getattr(s2, name), k), getattr(s, name), rtol=0, atol=1e-6
        )
        assert abs(getattr(s2, name)[k] - float(getattr(p, name))) <= 1e-6


@settings(max_examples=80, deadline=None)
@given(_stations)
def test_chord_never_longer_than_md(rows):
    # Source: geometry — the straight line between two points on a curve is never longer than
    # the curve. Tolerance 1e-9 relative for rounding.
    s = _survey(rows)
    pos = np.stack([s.north_m, s.east_m, s.tvd_m], axis=-1)
    chord = np.linalg.norm(pos[:, None, :] - pos[None, :, :], axis=-1)
    arc = np.abs(s.md_m[:, None] - s.md_m[None, :])
    assert np.all(chord <= arc * (1 + 1e-9) + 1e-9)


# ---------------------------------------------------------------------------------------------
# Survey.at, resample, to_json, plot
# ---------------------------------------------------------------------------------------------


def _j_well():
    return survey_from_stations(
        [0, 500, 800, 1500], [0, 0, 30, 30], [0, 0, 200, 200], source="<stations>"
    )


def test_at_returns_station_values_and_shapes():
    # Source: definition — at a station, at() returns the station itself (exact).
    s = _j_well()
    p = s.at(s.md_m)
    assert isinstance(p, SurveyPoints)
    for name in ("inc_deg", "azi_deg", "tvd_m", "north_m", "east_m"):
        np.testing.assert_allclose(getattr(p, name), getattr(s, name), rtol=0, atol=1e-9)
    scalar = s.at(650.0)
    assert np.shape(scalar.tvd_m) == () and float(scalar.inc_deg) == pytest.approx(15.0)
    # In the vertical section above the kickoff the azimuth is the station's, not NaN.
    assert float(s.at(250.0).azi_deg) == 0.0
    grid = s.at(np.linspace(0, 1500, 7).reshape(7, 1))
    assert grid.tvd_m.shape == (7, 1)


def test_at_outside_survey_and_extrapolation():
    # Source: rules of the API — outside the survey is an error unless asked to extrapolate,
    # which continues along the end tangent (closed form: straight line, 1e-9 m).
    s = _j_well()
    with pytest.raises(InputError, match="outside the survey"):
        s.at(1600.0)
    p = s.at(1600.0, extrapolate=True)
    t = tangent_vectors(np.radians(30.0), np.radians(200.0))
    assert float(p.tvd_m) == pytest.approx(s.tvd_m[-1] + 100 * t[2], abs=1e-9)
    assert float(p.north_m) == pytest.approx(s.north_m[-1] + 100 * t[0], abs=1e-9)
    assert float(p.inc_deg) == 30.0


def test_resample_keeps_stations_and_is_exact():
    # Source: resample keeps the original stations (documented choice), so the path is the same
    # arcs; positions at the original stations are unchanged (rounding, 1e-9 m), the spacing is
    # at most step_m, and the new DLS in the build equals the build rate (1e-9 deg/30 m).
    s = _j_well()
    r = s.resample(30.0)
    assert np.all(np.isin(s.md_m, r.md_m))
    assert np.max(np.diff(r.md_m)) <= 30.0 + 1e-9
    idx = np.searchsorted(r.md_m, s.md_m)
    for name in ("tvd_m", "north_m", "east_m", "inc_deg", "azi_deg"):
        np.testing.assert_allclose(getattr(r, name)[idx], getattr(s, name), atol=1e-9)
    in_build = (r.md_m > 500) & (r.md_m <= 800)
    np.testing.assert_allclose(r.dls_deg_per_30m[in_build], 1.0 * 30 / 10, atol=1e-9)
    # and the resampled survey, recomputed from its own stations, is the same path
    again = survey_from_stations(r.md_m, r.inc_deg, r.azi_deg)
    np.testing.assert_allclose(again.tvd_m, r.tvd_m, atol=1e-9)
    regular = s.resample(70.0, keep_stations=False)
    assert not np.isin(800.0, regular.md_m) and regular.md_m[-1] == 1500.0
    with pytest.raises(InputError):
        s.resample(0.0)


def test_to_json_contract_keys():
    # Source: docs/interface.md, `drillwave survey --json` keys.
    out = _j_well().to_json()
    json.dumps(out)
    assert len(out["stations"]) == 4
    assert set(out["stations"][0]) == {
        "md_m",
        "inc_deg",
        "azi_deg",
        "tvd_m",
        "north_m",
        "east_m",
        "dls_deg_per_30m",
    }
    assert out["stations"][2]["dls_deg_per_30m"] == pytest.approx(3.0)


def test_survey_arrays_are_read_only():
    s = _j_well()
    with pytest.raises(ValueError):
        s.tvd_m[0] = 1.0


def test_plot_units():
    # Source: unit definitions, 1 ft = 0.3048 m, 100 ft = 30.48 m: oilfield DLS is
    # DLS[deg/30m] · 30.48/30 (1e-9 relative for rounding).
    s = _j_well()
    fig = s.plot()
    assert len(fig.axes) == 3
    fig_o = s.plot(units="oilfield")
    assert "ft" in fig_o.axes[0].get_xlabel()
    assert "deg/100ft" in fig_o.axes[2].get_ylabel()
    y_si = fig.axes[2].lines[0].get_ydata()
    y_of = fig_o.axes[2].lines[0].get_ydata()
    np.testing.assert_allclose(y_of, y_si * 30.48 / 30.0, rtol=1e-9)
    x_of = fig_o.axes[2].lines[0].get_xdata()
    np.testing.assert_allclose(x_of, s.md_m / 0.3048, rtol=1e-12)
    with pytest.raises(InputError):
        s.plot(units="imperial")
    import matplotlib.pyplot as plt

    plt.close("all")


def test_vertical_section_and_closure():
    # Source: closed form — a plane well on azimuth 200: closure 200, VS = horizontal distance.
    s = _j_well()
    assert s.closure_azimuth_deg == pytest.approx(200.0, abs=1e-9)
    np.testing.assert_allclose(s.vertical_section_m(), np.hypot(s.north_m, s.east_m), atol=1e-9)


# ---------------------------------------------------------------------------------------------
# Validation
# ---------------------------------------------------------------------------------------------


def test_azimuth_wrapped():
    s = survey_from_stations([0, 100, 200], [0, 10, 10], [-10, 370, 360])
    np.testing.assert_allclose(s.azi_deg, [350, 10, 0])
    assert np.all((s.azi_deg >= 0) & (s.azi_deg < 360))


@pytest.mark.parametrize(
    ("md", "inc", "azi", "where", "match"),
    [
        ([0, 100, 100], [0, 1, 2], [0, 0, 0], "stations[2]", "increase strictly"),
        ([0, 100, 50], [0, 1, 2], [0, 0, 0], "stations[2]", "increase strictly"),
        ([0, 100, 200], [0, 181, 2], [0, 0, 0], "stations[1]", r"outside \[0, 180\]"),
        ([0, 100, 200], [0, -1, 2], [0, 0, 0], "stations[1]", r"outside \[0, 180\]"),
        ([0, np.nan, 200], [0, 1, 2], [0, 0, 0], "stations[1]", "not a finite"),
        ([0, 100, 200], [0, 1, 2], [0, np.inf, 0], "stations[1]", "not a finite"),
        ([0], [0], [0], "stations", "at least two"),
        ([0, 100], [0, 1, 2], [0, 0], "stations", "one value per station"),
        ([0, 100, 200], [0, 90, 90], [0, 0, 180], "stations[2]", "opposite directions"),
    ],
)
def test_bad_stations(md, inc, azi, where, match):
    with pytest.raises(InputError, match=match) as info:
        survey_from_stations(md, inc, azi, file="case.yaml")
    assert info.value.where == where
    assert info.value.file == "case.yaml"


def test_station_labels_and_where_prefix():
    with pytest.raises(InputError) as info:
        survey_from_stations([0, 10, 5], [0, 0, 0], [0, 0, 0], where="well.stations")
    assert info.value.where == "well.stations[2]"
    with pytest.raises(InputError) as info:
        survey_from_stations(
            [0, 10, 5], [0, 0, 0], [0, 0, 0], station_labels=["row 3", "row 4", "row 5"]
        )
    assert info.value.where == "row 5"


def test_tie_in_offsets_positions():
    s = survey_from_stations(
        [1000, 1100], [10, 10], [90, 90], tie_in_tvd_m=990.0, tie_in_north_m=5.0, tie_in_east_m=-3.0
    )
    assert s.tvd_m[0] == 990.0 and s.north_m[0] == 5.0 and s.east_m[0] == -3.0
    assert s.east_m[1] == pytest.approx(-3.0 + 100 * np.sin(np.radians(10)), abs=1e-9)


def test_survey_direct_construction_checks_shapes():
    with pytest.raises(ValueError):
        Survey(
            md_m=[0, 1],
            inc_deg=[0, 0],
            azi_deg=[0],
            tvd_m=[0, 1],
            north_m=[0, 0],
            east_m=[0, 0],
            dls_deg_per_30m=[0, 0],
            source="x",
        )
