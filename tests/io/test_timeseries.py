"""Time-series reader (drillwave.io.timeseries): CSV and LAS to an SI TimeSeries.

Independent sources: the unit factors are checked against hand values from the definitions
(1 rpm = 2π/60 rad/s; 1 ft·lbf = 0.3048 m × 4.4482216152605 N = 1.3558179483 N·m; 1 ms =
1e-3 s); LAS files are written with lasio itself (its writer, not our reader); the real rig
excerpt (tests/data/imaging, 1 Hz surface log with jittery time stamps and a −999.25 gap) is
checked against its own cells read with the csv module. Values are compared to 1e-12 relative
(a single multiplication by a conversion factor: round-off only).
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import lasio
import numpy as np
import pytest

from drillwave.errors import InputError
from drillwave.io.timeseries import read_timeseries, si_unit

DATA = Path(__file__).resolve().parents[1] / "data" / "imaging"
RPM = 2.0 * math.pi / 60.0  # rad/s per rpm, by definition
FT_LBF = 0.3048 * 4.4482216152605  # N·m per ft·lbf: international foot × pound-force


def _signals(n=64, dt=0.01):
    t = np.arange(n) * dt
    speed_rpm = 60.0 + 2.0 * np.sin(2 * np.pi * 1.5 * t)
    torque_ftlbf = 8000.0 + 300.0 * np.cos(2 * np.pi * 0.7 * t)
    return t, speed_rpm, torque_ftlbf


def _zip(*arrays):
    """Rows of plain floats (their repr is the number)."""
    return zip(*(np.asarray(a, dtype=float).tolist() for a in arrays), strict=True)


def test_hand_factors():
    # The two factors the issue names, from the definitions (not from pint).
    assert RPM == pytest.approx(0.10471975511965977, rel=1e-15)
    assert FT_LBF == pytest.approx(1.3558179483314004, rel=1e-12)
    assert si_unit("rpm") == "rad/s"
    assert si_unit("ft.lbf") == "N*m"
    assert si_unit("ms") == "s"
    assert si_unit("m/s^2") == "m/s^2"


def test_csv_header_with_bracketed_units_semicolons(tmp_path):
    t, rpm, ftlbf = _signals()
    path = tmp_path / "log.csv"
    with path.open("w", newline="") as f:
        w = csv.writer(f, delimiter=";")
        w.writerow(["Time [ms]", "Speed [rpm]", "Torque [ft.lbf]", "Hookload [klbf]"])
        for row in _zip(t * 1000.0, rpm, ftlbf, np.full(t.size, 200.0)):
            w.writerow([repr(float(x)) for x in row])
    r = read_timeseries(path, input="speed", output="Torque")
    np.testing.assert_allclose(r.time_s, t, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(r.input, rpm * RPM, rtol=1e-12)
    np.testing.assert_allclose(r.output, ftlbf * FT_LBF, rtol=1e-12)
    assert (r.input_name, r.output_name) == ("Speed", "Torque")
    assert (r.input_unit, r.output_unit) == ("rad/s", "N*m")
    assert r.source == str(path)
    assert r.fs_hz == pytest.approx(100.0, rel=1e-9)


def test_csv_without_header_by_numbers_with_units(tmp_path):
    t, rpm, ftlbf = _signals()
    path = tmp_path / "log.txt"
    path.write_text("\n".join(f"{a:.6f}  {b!r}  {c!r}" for a, b, c in _zip(t, rpm, ftlbf)) + "\n")
    r = read_timeseries(path, units={"input": "rpm", 3: "ft*lbf"})  # whitespace, 3 columns
    np.testing.assert_allclose(r.input, rpm * RPM, rtol=1e-12)
    np.testing.assert_allclose(r.output, ftlbf * FT_LBF, rtol=1e-12)
    assert (r.input_name, r.output_name) == ("2", "3")


def test_simulate_csv_columns_are_the_defaults(tmp_path):
    # The columns drillwave simulate --csv writes: time_s, ..., surface_rpm, surface_torque_nm.
    t, rpm, ftlbf = _signals()
    path = tmp_path / "run.csv"
    rows = ["time_s,setpoint_rpm,surface_rpm,bit_rpm,surface_torque_nm"]
    rows += [f"{a!r},60,{b!r},0,{c!r}" for a, b, c in _zip(t, rpm, ftlbf)]
    path.write_text("\n".join(rows))
    r = read_timeseries(path)
    np.testing.assert_allclose(r.input, rpm * RPM, rtol=1e-12)
    np.testing.assert_allclose(r.output, ftlbf, rtol=1e-12)  # _nm: already N·m
    assert (r.input_name, r.output_name) == ("surface_rpm", "surface_torque_nm")


def test_units_row_under_the_header(tmp_path):
    t, rpm, ftlbf = _signals()
    path = tmp_path / "log.csv"
    rows = ["TIME,SPEED,TORQUE", "s,rpm,ft.lbf"]
    rows += [f"{a!r},{b!r},{c!r}" for a, b, c in _zip(t, rpm, ftlbf)]
    path.write_text("\n".join(rows))
    r = read_timeseries(path)
    np.testing.assert_allclose(r.output, ftlbf * FT_LBF, rtol=1e-12)


def test_las_round_trip(tmp_path):
    t, rpm, ftlbf = _signals()
    las = lasio.LASFile()
    las.append_curve("TIME", t, unit="S")
    las.append_curve("RPM", rpm, unit="RPM")
    las.append_curve("TORQUE", ftlbf, unit="FT.LBF")
    path = tmp_path / "log.las"
    with path.open("w") as f:
        las.write(f, version=2.0)
    r = read_timeseries(path, input="rpm", output="torque")
    # lasio writes the values with 5 decimals ("%.5f"): compare with those, to round-off
    np.testing.assert_allclose(r.time_s, np.round(t, 5), rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(r.input, np.round(rpm, 5) * RPM, rtol=1e-12)
    np.testing.assert_allclose(r.output, np.round(ftlbf, 5) * FT_LBF, rtol=1e-12)
    assert (r.input_name, r.output_name) == ("RPM", "TORQUE")


def test_las_null_run_names_curve_and_rows(tmp_path):
    t, rpm, ftlbf = _signals()
    ftlbf = ftlbf.copy()
    ftlbf[20:25] = np.nan  # lasio writes NaN as the ~W section's NULL value
    las = lasio.LASFile()
    las.well.NULL.value = -999.25
    las.append_curve("TIME", t, unit="S")
    las.append_curve("RPM", rpm, unit="RPM")
    las.append_curve("TORQUE", ftlbf, unit="FT.LBF")
    path = tmp_path / "gap.las"
    with path.open("w") as f:
        las.write(f, version=2.0)
    assert path.read_text().count("-999.25") == 6  # the NULL line and five samples
    with pytest.raises(InputError) as info:
        read_timeseries(path)
    assert info.value.file == str(path)
    assert info.value.where == "column TORQUE"
    assert "rows 21-25" in info.value.message  # samples 21-25 of the ~A section


def test_real_rig_excerpt_by_column_numbers():
    # 200 rows of a real 1 Hz rig log (no header): time stamps jitter (0.4-1.9 s), the
    # index column is the sample number. Speed is column 5 [rpm], torque column 9 [ft·lbf].
    path = DATA / "rig-surface-1hz-rotating.csv"
    with pytest.raises(InputError) as info:
        read_timeseries(path, time=1, input=5, output=9, units={5: "rpm", 9: "ft.lbf"})
    assert info.value.where == "column 1"
    assert info.value.message.startswith("row 2: the time step 1.14 s")
    r = read_timeseries(path, time=12, input=5, output=9, units={5: "rpm", 9: "ft.lbf", 12: "s"})
    cells = list(csv.reader(path.open()))
    speed = np.array([float(row[4]) for row in cells])
    torque = np.array([float(row[8]) for row in cells])
    np.testing.assert_allclose(r.input, speed * RPM, rtol=1e-12)
    np.testing.assert_allclose(r.output, torque * FT_LBF, rtol=1e-12)
    assert r.fs_hz == pytest.approx(1.0, rel=1e-12)
    assert r.time_s.size == 200
    same = read_timeseries(path, input=5, output=9, units={5: "rpm", 9: "ft.lbf"}, fs_hz=1.0)
    np.testing.assert_array_equal(same.output, r.output)


def test_real_rig_gap_of_missing_values():
    path = DATA / "rig-surface-1hz-gap.csv"  # -999.25 from file row 50 to the end (row 100)
    with pytest.raises(InputError) as info:
        read_timeseries(path, time=12, input=5, output=9, units={5: "rpm", 9: "ft.lbf"})
    assert info.value.where == "column 5"
    assert info.value.message.startswith("rows 50-100: missing values")


def test_empty_cells_are_a_missing_run(tmp_path):
    t, rpm, ftlbf = _signals()
    rows = ["t [s],speed [rpm],torque [N.m]"]
    rows += [
        f"{a!r},{'' if 10 <= k < 13 else repr(b)},{c!r}"
        for k, (a, b, c) in enumerate(_zip(t, rpm, ftlbf))
    ]
    path = tmp_path / "gaps.csv"
    path.write_text("\n".join(rows))
    with pytest.raises(InputError) as info:
        read_timeseries(path)
    assert info.value.where == "column speed"
    assert info.value.message.startswith("rows 12-14:")  # file rows: the header is row 1


def test_non_uniform_time_names_the_row(tmp_path):
    t, rpm, ftlbf = _signals()
    t = t.copy()
    t[30:] += 0.005  # one step of 15 ms among 10 ms steps
    rows = ["time [s],speed [rpm],torque [N.m]"]
    rows += [f"{a!r},{b!r},{c!r}" for a, b, c in _zip(t, rpm, ftlbf)]
    path = tmp_path / "jitter.csv"
    path.write_text("\n".join(rows))
    with pytest.raises(InputError) as info:
        read_timeseries(path)
    assert info.value.where == "column time"
    assert info.value.message.startswith("row 32: the time step 0.015 s")


def test_missing_column_lists_the_columns(tmp_path):
    t, rpm, ftlbf = _signals()
    rows = ["time [s],speed [rpm],torque [N.m],wob [klbf]"]
    rows += [f"{a!r},{b!r},{c!r},10" for a, b, c in _zip(t, rpm, ftlbf)]
    path = tmp_path / "four.csv"
    path.write_text("\n".join(rows))
    with pytest.raises(InputError) as info:
        read_timeseries(path, input="speed", output="pipe torque")
    message = str(info.value)
    assert info.value.where == "column pipe torque"
    assert "1: time [s], 2: speed [rpm], 3: torque [N.m], 4: wob [klbf]" in message
    with pytest.raises(InputError) as info:
        read_timeseries(path)  # four columns: the input and output must be named
    assert info.value.parameter == "input"


def test_non_numeric_cell_and_unknown_unit(tmp_path):
    t, rpm, ftlbf = _signals()
    rows = ["time [s],speed [rpm],torque [ft-lbz]"]
    rows += [
        f"{a!r},{'x' if k == 5 else repr(b)},{c!r}"
        for k, (a, b, c) in enumerate(_zip(t, rpm, ftlbf))
    ]
    path = tmp_path / "bad.csv"
    path.write_text("\n".join(rows))
    with pytest.raises(InputError) as info:
        read_timeseries(path)
    assert info.value.where == "row 7, column speed"
    assert "'x' is not a number" in info.value.message
    path.write_text("\n".join(rows[:6] + rows[7:]))
    with pytest.raises(InputError) as info:
        read_timeseries(path)
    assert info.value.where == "column torque"
    assert "unknown unit 'ft-lbz'" in info.value.message


def test_unit_mapping_that_contradicts_the_header(tmp_path):
    t, rpm, ftlbf = _signals()
    rows = ["time [s],speed [rpm],torque [N.m]"]
    rows += [f"{a!r},{b!r},{c!r}" for a, b, c in _zip(t, rpm, ftlbf)]
    path = tmp_path / "log.csv"
    path.write_text("\n".join(rows))
    with pytest.raises(InputError) as info:
        read_timeseries(path, units={"torque": "ft*lbf"})
    assert info.value.where == "column torque"
    assert "the header says 'N.m'" in info.value.message
    same = read_timeseries(path, units={"torque": "N*m"})  # the same unit spelled otherwise
    np.testing.assert_allclose(same.output, ftlbf, rtol=1e-12)


def test_bad_arguments(tmp_path):
    path = tmp_path / "x.csv"
    path.write_text("1,2,3\n" * 20)
    with pytest.raises(InputError) as info:
        read_timeseries(path, time=1, fs_hz=10.0)
    assert info.value.parameter == "fs_hz"
    with pytest.raises(InputError) as info:
        read_timeseries(path, input=2, output=2)
    assert info.value.parameter == "output"
    with pytest.raises(InputError) as info:
        read_timeseries(path, input=1, output=2)  # column 1 is the time
    assert info.value.parameter == "input" and "the time column 1" in info.value.message
    with pytest.raises(InputError) as info:
        read_timeseries(tmp_path / "none.csv")
    assert "not found" in info.value.message
    (tmp_path / "empty.csv").write_text("\n\n")
    with pytest.raises(InputError, match="empty"):
        read_timeseries(tmp_path / "empty.csv")


def test_too_few_samples(tmp_path):
    path = tmp_path / "short.csv"
    path.write_text("\n".join(f"{k / 100},{k},{k}" for k in range(15)))
    with pytest.raises(InputError) as info:
        read_timeseries(path)
    assert info.value.message == "a record needs at least 16 samples, got 15"
    path.write_text("\n".join(f"{k / 100},{k},{k}" for k in range(16)))
    assert read_timeseries(path).fs_hz == pytest.approx(100.0, rel=1e-12)


def test_row_limit(tmp_path, monkeypatch):
    import drillwave.io.timeseries as ts

    monkeypatch.setattr(ts, "MAX_ROWS", 100)  # the limit's logic, on a small file
    path = tmp_path / "long.csv"
    path.write_text("\n".join(f"{k / 100},{k},{k}" for k in range(200)))
    with pytest.raises(InputError, match="at most 100 data rows"):
        read_timeseries(path)
    path.write_text("\n".join(f"{k / 100},{k},{k}" for k in range(100)))
    assert read_timeseries(path).time_s.size == 100


def test_a_simulate_csv_reads_without_a_mapping(tmp_path):
    # drillwave's own time series (simulate --csv): its surface speed and pipe torque are the
    # defaults, their unit suffixes converted (rpm -> rad/s by 2π/60; _nm is N·m already)
    import drillwave as dw

    path = tmp_path / "run.csv"
    run = dw.simulate("stickslip", duration_s=2.0, csv_path=path)
    series = read_timeseries(path)
    assert (series.input_name, series.output_name) == ("surface_rpm", "surface_torque_nm")
    # the CSV holds the floats as Python writes them: the same numbers after the factor
    np.testing.assert_allclose(series.input, run.surface_rad_s, rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(series.output, run.surface_torque_nm, rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(series.time_s, run.time_s, rtol=0, atol=1e-12)
