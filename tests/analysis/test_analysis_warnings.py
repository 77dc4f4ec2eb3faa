"""The physics warnings of the analyses: each rule with a case that triggers it and one that
does not.

Rules (docstrings of drillwave.analysis.torque_drag, .spectra, .bounce, .modes and
drillwave.well.survey): a negative hookload; a WOB the string cannot deliver (negative top force
on bottom, or helical lock-up while sliding by Mitchell's 1986 helix contact force); a negative
hookload on the broomstick chart; a response map or bounce curve without any damping; a survey
file's DLS column that disagrees with its own angles beyond rounding.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path
from types import MappingProxyType

import numpy as np
import pytest

import drillwave as dw
from drillwave.analysis.modes import undamped
from drillwave.analysis.torque_drag import helical_contact_drag_n
from drillwave.io.surveys import read_survey, read_survey_table
from drillwave.model import build_model
from drillwave.string.grid import GRAVITY
from drillwave.well.survey import (
    listed_dls_tolerance_deg_per_30m,
    listed_dls_warnings,
    survey_from_stations,
)

DATA = Path(__file__).resolve().parents[1] / "data"
KLBF = 4448.2216152605  # N


@pytest.fixture(scope="module")
def horizontal():
    return dw.load_case("horizontal-aot")


@pytest.fixture(scope="module")
def vibounce():
    return dw.load_case("vibounce")


# ---------------------------------------------------------------------------------------------
# Torque and drag


def test_no_warning_at_the_demo_operating_points(horizontal, vibounce):
    # horizontal-aot slides with 10 klbf: 16.1 klbf of hookload left, and its 3500 ft of helix
    # in the vertical and build sections cost about 8 klbf of drag: no lock-up.
    for case in (horizontal, vibounce, dw.load_case("stickslip")):
        assert dw.torque_drag(case).warnings == (), case.name


def test_negative_trip_in_hookload(horizontal):
    # Open-hole friction 0.6 in the 5000 ft lateral: more drag than the string weighs.
    case = horizontal.replace(friction={"open_hole": 0.6, "static_open_hole": 0.7})
    result = dw.torque_drag(case)
    assert result.hookload_n["trip_in"] < 0
    trip_in = [w for w in result.warnings if w.startswith("the trip_in hookload is -")]
    assert len(trip_in) == 1 and trip_in[0].split()[5] == "klbf:"  # the case's units
    assert f"is {result.hookload_n['trip_in'] / KLBF:.2f} klbf:" in trip_in[0]
    assert "pushed into the hole" in trip_in[0] and "check the friction factors" in trip_in[0]
    # the same warning when trip_in is the only mode computed
    assert dw.torque_drag(case, modes=("trip_in",)).warnings == tuple(trip_in)
    assert dw.torque_drag(horizontal, modes=("trip_in",)).warnings == ()


def test_a_wob_the_string_cannot_deliver(horizontal):
    # 24 klbf is more than the sliding string can give: the top would be pushed.
    result = dw.torque_drag(horizontal.replace(operation={"wob": "24 klbf"}))
    assert result.hookload_n["sliding"] < 0 < result.hookload_n["rotating_on_bottom"]
    (text,) = result.warnings
    assert text.startswith("a WOB of 24.00 klbf cannot be delivered: the hookload would be -")
    assert "klbf sliding" in text and "rotating_on_bottom" not in text
    assert "check operation.wob (in klbf in this case)" in text


def test_wob_in_the_wrong_unit_is_caught(tmp_path):
    # "wob: 25000" in an oilfield case is 25 000 klbf: both on-bottom modes go negative.
    case = tmp_path / "c.yaml"
    case.write_text(
        "units: oilfield\n"
        "well: {plan: {type: vertical, total_depth: 6000}, hole_diameter: 8.5}\n"
        "string:\n"
        "  - {kind: drill_pipe, length: 5000, od: 5, id: 4.276, weight: 19.5}\n"
        "  - {kind: collar, length: 300, od: 6.5, id: 2.875}\n"
        "  - {kind: bit, od: 8.5}\n"
        "friction: {cased: 0.2, open_hole: 0.3}\n"
        "fluid: {density: 10 ppg}\n"
        "operation: {wob: 25000}\n"
    )
    result = dw.torque_drag(str(case))
    (text,) = result.warnings
    assert "a WOB of 25000.00 klbf cannot be delivered" in text
    for mode in ("rotating_on_bottom", "sliding"):
        assert f"{result.hookload_n[mode] / KLBF:.2f} klbf {mode}" in text
    assert dw.torque_drag(str(case), modes=("trip_out", "trip_in", "rotating")).warnings == ()


def test_helical_lock_up_while_sliding(horizontal):
    # 14 klbf: the sliding hookload (9.7 klbf) stays positive, but the helix's wall drag
    # (about 11.3 klbf over 3500 ft of helix) is more than it: lock-up. 10 klbf: 16.1 > 8.2.
    locked = dw.torque_drag(horizontal.replace(operation={"wob": "14 klbf"}))
    assert locked.hookload_n["sliding"] > 0
    (text,) = locked.warnings
    assert text.startswith("while sliding the string probably locks up and cannot deliver the")
    assert "WOB of 14.00 klbf" in text and "Mitchell 1986" in text and " ft between MD " in text
    model = build_model(horizontal.replace(operation={"wob": "14 klbf"}))
    drag = helical_contact_drag_n(locked, model.grid)
    assert drag > locked.hookload_n["sliding"]
    assert f"about {drag / KLBF:.2f} klbf" in text
    free = dw.torque_drag(horizontal)
    assert (
        0 < helical_contact_drag_n(free, build_model(horizontal).grid) < free.hookload_n["sliding"]
    )


def test_helix_contact_drag_at_the_helical_critical_force(horizontal):
    # Mitchell's contact force r F^2/(4 E I) at Chen et al.'s helical critical force
    # F_h = 2 sqrt(2 E I w sin(a) / r) is exactly 2 w sin(a): the drag of a helix that is just
    # helical over drill pipe in the lateral is 2 mu w sin(a) L (w from the mass, g and the
    # buoyancy factor, independently of the buckling module).
    model = build_model(horizontal)
    grid = model.grid
    result = dw.torque_drag(horizontal)
    b = result.buckling
    inc = grid.element_inclination_rad
    pipe = np.zeros(grid.n_elements, dtype=bool)
    pipe[grid.elements_of("drill_pipe")] = True
    chosen = pipe & (inc > np.radians(88.0))
    assert chosen.sum() > 10
    compression = np.where(chosen, b.helical_n * (1.0 + 1e-12), 0.0)
    buckling = dataclasses.replace(
        b,
        compression_n=MappingProxyType({"sliding": compression}),
        helical=MappingProxyType({"sliding": compression > b.helical_n}),
    )
    fake = dataclasses.replace(result, buckling=buckling)
    rho_mud = 10 * 119.826427  # 10 ppg [kg/m3]
    w = grid.mass_per_length_kg_m * GRAVITY * (1 - rho_mud / grid.density_kg_m3)
    expected = np.sum((2 * result.friction * w * np.sin(inc) * grid.length_m)[chosen])
    assert helical_contact_drag_n(fake, grid) == pytest.approx(expected, rel=1e-9)


def test_broomstick_negative_trip_in(horizontal):
    # The default chart sweeps open-hole factors up to 0.5: at 0.5 the string does not trip in
    # to TD under its own weight. Factors up to 0.3 (the case's) it does.
    chart = dw.broomstick(horizontal)
    assert np.min(chart.hookload_n["trip_in"]) < 0
    (text,) = chart.warnings
    assert text.startswith("the trip_in hookload of the broomstick chart is negative at ")
    assert "factors from 0.5" in text and " ft" in text and "klbf" in text
    low = dw.broomstick(horizontal, friction_factors=[0.1, 0.2, 0.3])
    assert np.min(low.hookload_n["trip_in"]) > 0 and low.warnings == ()


# ---------------------------------------------------------------------------------------------
# No damping at all


def test_undamped_tells_every_source(vibounce):
    torsion = build_model(vibounce, motion="torsional")
    f = np.array([1.0, 10.0])
    assert undamped(torsion, f)  # vibounce's damping is axial only
    assert not undamped(build_model(vibounce), f)  # damping.constant 50
    bare = vibounce.replace(damping={"levels": None, "constant": 0.0})
    assert undamped(build_model(bare), f)
    assert not undamped(build_model(bare.replace(material={"loss_factor": 0.01})), f)
    assert not undamped(
        build_model(bare.replace(damping={"torsional_constant": 1.0}), motion="torsional"), f
    )
    mud = bare.replace(fluid={"viscosity": "20 cP"}, damping={"mud": True})
    assert not undamped(build_model(mud), f)
    damper = bare.replace(rig={"damping": "2e5 N*s/m"})
    assert not undamped(build_model(damper), f)  # the rig's dashpot
    assert undamped(build_model(damper), f, ends=())  # ... the only damping there is


def test_spectra_without_damping(vibounce):
    depths, f = [1800.0, 2500.0], np.linspace(0.5, 3.0, 6)
    torsion = dw.spectra(vibounce, motion="torsional", bit_depths_m=depths, frequency_hz=f)
    (text,) = torsion.warnings
    assert text.startswith("no damping at all in the torsional motion (")
    assert "peak heights depend on how close the frequency grid falls" in text
    assert "damping.torsional_constant" in text
    assert dw.spectra(vibounce, bit_depths_m=depths, frequency_hz=f).warnings == ()
    assert (
        dw.spectra("stickslip", motion="torsional", bit_depths_m=[1000.0], frequency_hz=f).warnings
        == ()
    )  # per-component loss factors


def test_formation_spectra_without_damping(vibounce):
    f = [1.0, 2.0]
    bare = vibounce.replace(damping={"levels": None, "constant": 0.0})
    (text,) = dw.formation_spectra(bare, frequency_hz=f).warnings
    assert text.startswith("no damping at all in the axial motion (")
    assert "formation curves' peak heights" in text
    assert dw.formation_spectra(vibounce, frequency_hz=f).warnings == ()


def test_bounce_curve_without_damping(vibounce):
    mixed = dw.bounce(vibounce, n_rpm=20, levels=[0.0, 50.0])
    (text,) = mixed.warnings
    assert text.startswith("no damping at all in the axial motion of curve C = 0 N·s/m² (")
    assert "C = 50" not in text
    z = mixed.bit_dynamic_stiffness_n_per_m[0]
    assert np.all(np.abs(z.imag) < 1e-12 * np.abs(z))  # real: an undamped stiffness
    assert dw.bounce(vibounce, n_rpm=20).warnings == ()  # levels 25, 50, 100
    # a dashpot in the rig damps the zero level
    damper = vibounce.replace(rig={"damping": "2e5 N*s/m"})
    assert dw.bounce(damper, n_rpm=20, levels=[0.0]).warnings == ()


def test_modes_do_not_warn_without_damping(vibounce):
    # Nothing modes returns depends on damping: undamped natural frequencies and shapes, and
    # without damping the mobility peaks are the natural frequencies (to 1e-5 relative here).
    result = dw.modes(vibounce, motion="torsional", count=4)
    assert result.warnings == ()
    np.testing.assert_allclose(
        result.damped_peak_frequencies_hz[:4], result.frequencies_hz, rtol=1e-5
    )


# ---------------------------------------------------------------------------------------------
# Survey: a listed DLS column against the computed one


def test_vendor_report_dls_column_warning():
    # Rows 84 and 85 of the vendor report list 0.30 and 0.29 deg/30 m where its angles give
    # 0.085 and 0.615 (tests/io/test_survey_io.py::test_vendor_report_dls_roughly); the other
    # 77 listed values agree to 0.005, inside the rounding tolerance (~0.02).
    survey = read_survey(DATA / "vendor-wellpath-report.xlsx")
    (text,) = survey.warnings
    assert "at 2 of 79 stations" in text
    assert "row 84 (MD 2248.73 m) lists 0.30, computed 0.09" in text
    assert "row 85 (MD 2267.00 m) lists 0.29, computed 0.62 deg/30m" in text
    table = read_survey_table(DATA / "vendor-wellpath-report.xlsx")
    tolerance = listed_dls_tolerance_deg_per_30m(survey)
    diff = np.abs(table.dls_deg_per_30m - survey.dls_deg_per_30m)
    assert np.nanmax(diff[1:-2]) < 0.005 < 0.01 < np.min(tolerance[1:-2])
    assert np.all(diff[-2:] > 5 * tolerance[-2:])


def test_tolerance_is_what_rounding_explains():
    # 30 m intervals, straight: 0.005 (listed DLS) + sqrt(2) 0.01 (angles) = 0.0191 deg/30 m;
    # 10 m intervals triple the angle part; the MD part is 0.01 / dMD of the DLS.
    survey = survey_from_stations([0.0, 30.0, 40.0], [0.0, 0.0, 10.0], [0.0, 0.0, 0.0])
    tolerance = listed_dls_tolerance_deg_per_30m(survey)
    assert np.isinf(tolerance[0])
    assert tolerance[1] == pytest.approx(0.005 + np.sqrt(2) * 0.01)
    assert tolerance[2] == pytest.approx(0.005 + 3 * np.sqrt(2) * 0.01 + 30.0 * 0.01 / 10)


def _write_csv(path, survey, listed, unit="m"):
    lines = [f"MD[{unit}],Inc[deg],Azi[deg],DLS[deg/{'30m' if unit == 'm' else '100ft'}]"]
    factor = 1.0 if unit == "m" else 1 / 0.3048
    dls_factor = 1.0 if unit == "m" else 30.48 / 30.0
    for md, inc, azi, dls in zip(survey.md_m, survey.inc_deg, survey.azi_deg, listed, strict=True):
        lines.append(f"{md * factor:.2f},{inc:.2f},{azi:.2f},{dls * dls_factor:.2f}")
    path.write_text("\n".join(lines) + "\n")
    return path


def test_consistent_dls_column_gives_no_warning(tmp_path):
    vendor = read_survey(DATA / "vendor-wellpath-report.xlsx")
    kept = read_survey_table(DATA / "vendor-wellpath-report.xlsx")
    # the report without its last two rows, rounded to two decimals as a vendor writes it
    path = _write_csv(tmp_path / "ok.csv", vendor, np.nan_to_num(kept.dls_deg_per_30m))
    lines = path.read_text().splitlines()
    path.write_text("\n".join(lines[:-2]) + "\n")
    assert read_survey(path).warnings == ()
    # no DLS column: nothing to check
    assert read_survey(DATA / "survey-ft-header.csv").warnings == ()


def test_dls_column_in_feet(tmp_path):
    # A build of 3 deg/100 ft listed in deg/100 ft: agrees; listed per 30 m by mistake (a 1.6 %
    # difference is inside the tolerance at 3 deg/100 ft, so list it twice as large): warns,
    # in feet and deg/100 ft (the file's unit system).
    md = np.arange(0.0, 3001.0, 100.0) * 0.3048
    inc = np.clip((np.arange(md.size) - 10) * 3.0, 0.0, None)
    survey = survey_from_stations(md, inc, np.zeros(md.size))
    good = _write_csv(tmp_path / "good.csv", survey, survey.dls_deg_per_30m, unit="ft")
    assert read_survey(good).warnings == ()
    bad = _write_csv(tmp_path / "bad.csv", survey, 2 * survey.dls_deg_per_30m, unit="ft")
    (text,) = read_survey(bad).warnings
    assert "at 20 of 30 stations" in text and "lists 6.00, computed 3.00" in text
    assert " ft) " in text and text.count("deg/100ft") == 1 and "deg/30m" not in text
    assert "and 17 more" in text


def test_listed_dls_warnings_edge_cases():
    survey = survey_from_stations([0.0, 30.0, 60.0], [0.0, 1.0, 2.0], [0.0, 0.0, 0.0])
    assert listed_dls_warnings(survey, None) == ()
    assert listed_dls_warnings(survey, [np.nan, np.nan, np.nan]) == ()  # empty cells
    assert listed_dls_warnings(survey, [5.0, 1.0, 1.0]) == ()  # the first station is not checked
    (text,) = listed_dls_warnings(survey, [np.nan, 1.0, 3.0])
    assert "station 2 (MD 60.00 m) lists 3.00, computed 1.00 deg/30m" in text
