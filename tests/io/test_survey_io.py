"""Survey readers (drillwave.io.surveys) against published reference wells and bad input.

Sources: ISCWSA example wells #1–#3 (listed TVD, /work/shared/reference/data/iscwsa-*.txt),
a real vendor wellpath report with its own minimum-curvature TVD/North/East/DLS
(vendor-wellpath-report.csv), and fixtures in tests/data made from those files by
tests/data/make_survey_fixtures.py (XLSX, WITSML 1.4.1, other CSV layouts).
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np
import pytest

from drillwave.errors import InputError
from drillwave.io.surveys import read_survey, read_survey_table
from drillwave.units import from_si

REFERENCE = Path("/work/shared/reference/data")
DATA = Path(__file__).resolve().parents[1] / "data"
VENDOR = REFERENCE / "vendor-wellpath-report.csv"


def _iscwsa_listed(name):
    """The four listed columns (MD, inc, azi, TVD) in file units, parsed independently."""
    text = (REFERENCE / name).read_text().replace(",", ".")
    return np.loadtxt(text.splitlines(), delimiter="\t")


def _vendor_listed():
    """Listed MD, TVD, North, East, DLS of the vendor report, parsed independently."""
    out = []
    with open(VENDOR, newline="") as f:
        for cells in csv.reader(f):
            if len(cells) > 7 and cells[1].replace(".", "").isdigit():
                out.append([float(cells[k]) if cells[k] else np.nan for k in (1, 4, 5, 6, 7)])
    return np.array(out)


# ---------------------------------------------------------------------------------------------
# Reference wells
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("name", "unit"), [("iscwsa-1.txt", "m"), ("iscwsa-2.txt", "ft"), ("iscwsa-3.txt", "m")]
)
def test_iscwsa_wells_reproduce_listed_tvd(name, unit):
    # Source: ISCWSA example wells #1-#3, TVD column (file units: #2 in feet). The listed TVD
    # is rounded to 0.01, and inc/azi to 0.01 deg; 0.05 (file units) is the brief's tolerance
    # and about 5x the worst rounding effect over these wells (observed max 0.036).
    listed = _iscwsa_listed(name)
    s = read_survey(REFERENCE / name, depth_unit=unit)
    assert s.n_stations == listed.shape[0]
    tvd = from_si(s.tvd_m, "length", unit)
    np.testing.assert_allclose(tvd, listed[:, 3], rtol=0, atol=0.05)
    np.testing.assert_allclose(from_si(s.md_m, "length", unit), listed[:, 0], rtol=1e-12)


def test_iscwsa_3_goes_beyond_horizontal_and_through_north():
    # Source: the README description of well #3 (inclination > 90 deg, azimuth through north,
    # a 15 deg/30 m dogleg section); checks that such a file is read without complaint.
    s = read_survey(REFERENCE / "iscwsa-3.txt", depth_unit="m")
    assert s.inc_deg.max() > 90
    assert s.dls_deg_per_30m.max() == pytest.approx(15.0, abs=0.05)  # rounding of listed angles


def test_vendor_report_as_is():
    # Source: the vendor's own minimum-curvature TVD/North/East, rounded to 0.01 m, from angles
    # rounded to 0.01-0.1 deg; the brief allows 0.06 m (observed max 0.044 m over 2267 m).
    listed = _vendor_listed()
    s = read_survey(VENDOR)
    assert s.n_stations == listed.shape[0] == 80
    np.testing.assert_allclose(s.md_m, listed[:, 0], rtol=0, atol=1e-9)
    np.testing.assert_allclose(s.tvd_m, listed[:, 1], rtol=0, atol=0.06)
    np.testing.assert_allclose(s.north_m, listed[:, 2], rtol=0, atol=0.06)
    np.testing.assert_allclose(s.east_m, listed[:, 3], rtol=0, atol=0.06)


def test_vendor_report_dls_roughly():
    # Source: the vendor's listed dogleg [deg/30m], rounded to 0.01; the angles it comes from
    # are rounded to 0.01 deg, which moves a DLS by up to ~0.01 deg/30 m: tolerance 0.02.
    # The last two listed values (0.30, 0.29) do not follow from the listed angles
    # (e.g. 2228.15 -> 2248.73 m: inc 35.8 -> 35.8, azi 298.39 -> 298.49 is a dogleg of
    # 0.1 sin 35.8 = 0.058 deg over 20.6 m = 0.085 deg/30 m), so they are excluded.
    listed = _vendor_listed()
    s = read_survey(VENDOR)
    np.testing.assert_allclose(s.dls_deg_per_30m[1:-2], listed[1:-2, 4], rtol=0, atol=0.02)


def test_vendor_table_columns_and_rows():
    t = read_survey_table(VENDOR)
    assert t.headers[1:4] == ("MD[m]", "Inc[deg]", "Azi[deg]")
    assert t.labels[0] == "row 6" and t.labels[-1] == "row 85"
    assert np.isnan(t.dls_deg_per_30m[0]) and t.dls_deg_per_30m[1] == 0.35


# ---------------------------------------------------------------------------------------------
# Other formats and layouts
# ---------------------------------------------------------------------------------------------


def test_xlsx_same_as_csv():
    # Source: the same cells as the vendor CSV written to a spreadsheet (fixture script);
    # the stations and row numbers must be identical (exact).
    a = read_survey(VENDOR)
    b = read_survey(DATA / "vendor-wellpath-report.xlsx")
    for name in ("md_m", "inc_deg", "azi_deg", "tvd_m", "north_m", "east_m"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    assert read_survey_table(DATA / "vendor-wellpath-report.xlsx").labels[0] == "row 6"


def test_witsml_trajectory_in_feet():
    # Source: ISCWSA #2 (feet) written as WITSML 1.4.1 with uom="ft" / "dega"; the listed TVD in
    # feet is reproduced to 0.05 ft as from the text file.
    listed = _iscwsa_listed("iscwsa-2.txt")
    s = read_survey(DATA / "iscwsa-2-trajectory.xml")
    np.testing.assert_allclose(from_si(s.tvd_m, "length", "ft"), listed[:, 3], atol=0.05)
    t = read_survey_table(DATA / "iscwsa-2-trajectory.xml")
    assert t.depth_unit == "ft"
    assert t.labels[3] == "trajectoryStation[3] (uid S3)"


def test_witsml_radians_without_namespace(tmp_path):
    # Source: unit definitions (rad -> deg exact to rounding, 1e-12).
    path = tmp_path / "traj.xml"
    path.write_text(
        "<trajectorys><trajectory>"
        "<trajectoryStation><md uom='m'>0</md><incl uom='rad'>0</incl>"
        "<azi uom='rad'>0</azi></trajectoryStation>"
        "<trajectoryStation><md uom='m'>100</md><incl uom='rad'>0.1</incl>"
        "<azi uom='rad'>1.0</azi></trajectoryStation>"
        "</trajectory></trajectorys>"
    )
    s = read_survey(path)
    np.testing.assert_allclose(s.inc_deg, [0, np.degrees(0.1)], rtol=1e-12)
    np.testing.assert_allclose(s.azi_deg[1], np.degrees(1.0), rtol=1e-12)


def test_feet_header_with_titles_and_footer():
    # Source: ISCWSA #2 listed TVD (ft) through a '(ft)'-bracketed header; 0.05 ft as above.
    listed = _iscwsa_listed("iscwsa-2.txt")[:60]
    s = read_survey(DATA / "survey-ft-header.csv")
    np.testing.assert_allclose(from_si(s.md_m, "length", "ft"), listed[:, 0], rtol=1e-12)
    np.testing.assert_allclose(from_si(s.tvd_m, "length", "ft"), listed[:, 3], atol=0.05)
    # the header already says ft: a consistent depth unit is fine, a contradicting one is not
    read_survey(DATA / "survey-ft-header.csv", depth_unit="ft")
    with pytest.raises(InputError, match="header says depths are in 'ft'"):
        read_survey(DATA / "survey-ft-header.csv", depth_unit="m")


def test_semicolon_decimal_comma_units_row():
    # Source: ISCWSA #3 listed TVD (m), written ';'-separated with decimal commas and a row of
    # units under the header; 0.05 m as for the original file.
    listed = _iscwsa_listed("iscwsa-3.txt")[:80]
    s = read_survey(DATA / "survey-semicolon-units-row.txt")
    np.testing.assert_allclose(s.tvd_m, listed[:, 3], atol=0.05)


def test_headerless_depth_unit_and_default_metres(tmp_path):
    # Source: unit definition 1 ft = 0.3048 m (exact to rounding). Without a unit, metres.
    path = tmp_path / "s.txt"
    path.write_text("0 0 0\n100 5 45\n200 10 45\n")
    m = read_survey(path)
    ft = read_survey(path, depth_unit="ft")
    np.testing.assert_allclose(ft.md_m, m.md_m * 0.3048, rtol=1e-12)
    np.testing.assert_allclose(ft.tvd_m, m.tvd_m * 0.3048, rtol=1e-12)


def test_unit_suffixed_headers_round_trip(tmp_path):
    # Source: our own JSON keys as CSV headers must read back the same stations (exact).
    s = read_survey(VENDOR)
    path = tmp_path / "own.csv"
    keys = ("md_m", "inc_deg", "azi_deg", "tvd_m", "north_m", "east_m", "dls_deg_per_30m")
    rows = [",".join(keys)] + [
        ",".join(repr(v) for v in st.values())
        for st in ({k: d[k] for k in keys} for d in s.to_json()["stations"])
    ]
    path.write_text("\n".join(rows) + "\n")
    back = read_survey(path)
    np.testing.assert_array_equal(back.md_m, s.md_m)
    np.testing.assert_allclose(back.tvd_m, s.tvd_m, atol=1e-9)


def test_tie_in_from_first_station(tmp_path):
    # A survey starting below the surface without a TVD column: vertical hole above it
    # (TVD = first MD, documented); with a TVD column, the listed first TVD.
    path = tmp_path / "tie.csv"
    path.write_text("MD,Inc,Azi\n1000,0,0\n1100,10,90\n")
    assert read_survey(path).tvd_m[0] == 1000.0
    path.write_text("MD,Inc,Azi,TVD,N/S,E/W\n1000,3,0,998.5,12,-4\n1100,10,90,1097,14,-2\n")
    s = read_survey(path)
    assert (s.tvd_m[0], s.north_m[0], s.east_m[0]) == (998.5, 12.0, -4.0)
    assert read_survey(path, tie_in_tvd_m=0.0).tvd_m[0] == 0.0


# ---------------------------------------------------------------------------------------------
# Bad input: every error names the file and the place
# ---------------------------------------------------------------------------------------------


def _raises(path, **kwargs):
    with pytest.raises(InputError) as info:
        read_survey(path, **kwargs)
    assert info.value.file == str(path)
    return info.value


def test_missing_file(tmp_path):
    err = _raises(tmp_path / "nope.csv")
    assert "not found" in err.message


@pytest.mark.parametrize("content", ["", "\n\n  \n"])
def test_empty_file(tmp_path, content):
    path = tmp_path / "empty.csv"
    path.write_text(content)
    assert "empty" in _raises(path).message


def test_directory_is_not_a_file(tmp_path):
    assert "directory" in _raises(tmp_path).message


def test_non_numeric_cell_names_row_and_column(tmp_path):
    path = tmp_path / "s.csv"
    path.write_text("Title\n\nMD[m],Inc[deg],Azi[deg]\n0,0,0\n30,1.5,10\n60,abc,10\n90,2,10\n")
    err = _raises(path)
    assert err.where == "row 6"
    assert "Inc[deg]" in err.message and "'abc'" in err.message


def test_empty_required_cell_inside_data(tmp_path):
    path = tmp_path / "s.csv"
    path.write_text("MD,Inc,Azi\n0,0,0\n30,,10\n60,2,10\n")
    err = _raises(path)
    assert err.where == "row 3" and "'Inc' is empty" in err.message


def test_missing_column_lists_found_headers(tmp_path):
    path = tmp_path / "s.csv"
    path.write_text("MD [ft],Inclination,TVD [ft],Bearing\n0,0,0,0\n100,1,100,20\n")
    err = _raises(path)
    assert err.where == "column azimuth"
    assert "'MD [ft]'" in err.message and "'Bearing'" in err.message


def test_header_not_recognised(tmp_path):
    path = tmp_path / "s.csv"
    path.write_text("Measured Depth,Hole angle,Bearing\n0,0,0\n100,1,20\n")
    err = _raises(path)
    assert err.where == "row 1" and "'Hole angle'" in err.message


def test_no_substring_matching(tmp_path):
    # 'MDX' / 'Incline' / 'Azimuthal' contain synonyms but are not synonyms: no header found.
    path = tmp_path / "s.csv"
    path.write_text("MDX,Incline,Azimuthal\nfoo,bar,baz\n")
    assert "no survey data found" in _raises(path).message


def test_duplicate_column(tmp_path):
    path = tmp_path / "s.csv"
    path.write_text("MD,Inc,Azi,Azimuth\n0,0,0,0\n")
    err = _raises(path)
    assert err.where == "row 1" and "two columns" in err.message


def test_bad_units(tmp_path):
    path = tmp_path / "s.csv"
    path.write_text("MD [xyz],Inc,Azi\n0,0,0\n10,1,1\n")
    assert _raises(path).where == "column MD"
    path.write_text("MD [m],Inc [m],Azi\n0,0,0\n10,1,1\n")
    err = _raises(path)
    assert err.where == "column inclination" and "not an angle" in err.message
    path.write_text("0,0,0\n10,1,1\n")
    # a bad argument names the argument (the command line reports it under --depth-unit)
    with pytest.raises(InputError) as info:
        read_survey(path, depth_unit="deg")
    assert info.value.parameter == "depth_unit"


def test_headerless_wrong_width(tmp_path):
    path = tmp_path / "s.txt"
    path.write_text("0\t0\t0\t0\t0\n30\t1\t2\t30\t0\n")
    err = _raises(path)
    assert err.where == "row 1" and "3 columns" in err.message


def test_data_after_gap(tmp_path):
    path = tmp_path / "s.csv"
    path.write_text("MD,Inc,Azi\n0,0,0\n30,1,1\n\n60,2,2\n")
    err = _raises(path)
    assert err.where == "row 5" and "resume" in err.message


def test_header_without_data(tmp_path):
    path = tmp_path / "s.csv"
    path.write_text("MD,Inc,Azi\n\nnotes\n")
    assert "no data rows" in _raises(path).message


def test_survey_rule_broken_names_file_row(tmp_path):
    path = tmp_path / "s.csv"
    path.write_text("MD,Inc,Azi\n0,0,0\n30,1,1\n20,2,2\n")
    err = _raises(path)
    assert err.where == "row 4" and "increase strictly" in err.message
    path.write_text("MD,Inc,Azi\n0,0,0\n30,190,1\n")
    assert _raises(path).where == "row 3"
    path.write_text("MD,Inc,Azi\n0,0,0\n")
    assert "at least two" in _raises(path).message


def test_xlsx_non_numeric_cell(tmp_path):
    import openpyxl

    path = tmp_path / "s.xlsx"
    book = openpyxl.Workbook()
    sheet = book.active
    sheet.append(["Survey"])
    sheet.append([])
    sheet.append(["MD (ft)", "Inc (deg)", "Azi (deg)"])
    sheet.append([0, 0, 0])
    sheet.append([100, "n/a", 3])
    book.save(path)
    err = _raises(path)
    assert err.where == "row 5" and "Inc (deg)" in err.message


def test_corrupt_xlsx(tmp_path):
    path = tmp_path / "s.xlsx"
    path.write_bytes(b"PK\x03\x04 not really a zip")
    assert "xlsx" in _raises(path).message


@pytest.mark.parametrize(
    ("body", "where", "match"),
    [
        (
            "<trajectorys><trajectory><trajectoryStation><md uom='m'>0</md>"
            "<incl uom='dega'>0</incl></trajectoryStation></trajectory></trajectorys>",
            "trajectoryStation[0]",
            "<azi> is missing",
        ),
        (
            "<trajectorys><trajectory><trajectoryStation><md uom='furlong'>0</md>"
            "<incl uom='dega'>0</incl><azi uom='dega'>0</azi></trajectoryStation>"
            "</trajectory></trajectorys>",
            "trajectoryStation[0].md",
            "length uom",
        ),
        (
            "<trajectorys><trajectory><trajectoryStation><md uom='m'>0</md>"
            "<incl uom='dega'>x</incl><azi uom='dega'>0</azi></trajectoryStation>"
            "</trajectory></trajectorys>",
            "trajectoryStation[0].incl",
            "not a number",
        ),
        (
            "<trajectorys><trajectory><trajectoryStation><md uom='m'>0</md>"
            "<incl>0</incl><azi uom='dega'>0</azi></trajectoryStation>"
            "</trajectory></trajectorys>",
            "trajectoryStation[0].incl",
            "angle uom",
        ),
        ("<trajectorys><trajectory></trajectory></trajectorys>", None, "no <trajectoryStation>"),
        ("<wells><well/></wells>", None, "no <trajectory>"),
        ("<trajectorys><trajectory>", "line 1", "not well-formed"),
        ('<?xml version="1.0"?><!DOCTYPE x [<!ENTITY a "aaaa">]><trajectorys/>', None, "DTD"),
    ],
)
def test_bad_witsml(tmp_path, body, where, match):
    path = tmp_path / "t.xml"
    path.write_text(body)
    err = _raises(path)
    assert match in err.message
    assert err.where == where
