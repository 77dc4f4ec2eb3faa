"""The public API at the package top: one function per verb, one result protocol.

- Every analysis runs through ``dw.<verb>(...)`` on the embedded cases ``vibounce`` and
  ``horizontal-aot`` (both oilfield) with small parameters, and its result follows the whole
  protocol of :class:`drillwave.results.Result`: ``to_json()`` is plain JSON (``json.dumps``
  with ``allow_nan=False``, no conversion), ``to_dataframe()`` is a non-empty DataFrame whose
  values are those of ``to_json`` (one column spot-checked against the JSON, to 1e-12
  relative), ``summary()`` is in the case's units (oilfield: lengths in ft; ``summary("si")``
  in m), ``plot()`` is a matplotlib Figure and ``_repr_html_()`` shows the summary.
- Every verb refuses one bad argument with an InputError whose ``parameter`` names the
  argument as the function spells it, and whose text names no command-line flag.
- ``Case.replace`` merges a section, validates it as loading does and leaves the case alone.
"""

from __future__ import annotations

import html
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import drillwave as dw

DATA = Path(__file__).parent / "data"
SURVEY_FILE = DATA / "survey-ft-header.csv"


def _column(frame: pd.DataFrame, name: str, **where) -> np.ndarray:
    rows = frame
    for key, value in where.items():
        rows = rows[rows[key] == value]
    return rows[name].to_numpy(dtype=float)


# Each entry: id -> (call, has lengths in its summary, spot check(result, json, frame)).
CALLS = {
    "survey": (
        lambda: dw.survey(SURVEY_FILE),
        True,
        lambda r, j, f: (_column(f, "tvd_m"), [s["tvd_m"] for s in j["stations"]]),
    ),
    "check": (
        lambda: dw.check("horizontal-aot"),
        True,
        lambda r, j, f: (_column(f, "length_m"), [c["length_m"] for c in j["components"]]),
    ),
    "torque_drag": (
        lambda: dw.torque_drag("horizontal-aot"),
        True,
        lambda r, j, f: (_column(f, "tension_n", mode="trip_out"), j["tension_n"]["trip_out"]),
    ),
    "broomstick": (
        lambda: dw.broomstick(
            "vibounce", bit_depths_m=[2000.0, 2500.0], friction_factors=[0.2, 0.3]
        ),
        True,
        lambda r, j, f: (
            _column(f, "hookload_n", mode="trip_out", friction_factor=0.3),
            j["hookload_n"]["trip_out"][1],
        ),
    ),
    "modes": (
        lambda: dw.modes("vibounce", count=2),
        False,
        lambda r, j, f: (
            _column(f, "mode_shape", mode=2),
            j["mode_shapes"][1],
        ),
    ),
    "bounce": (  # 30 ft and 90 ft of collar below the shock sub: the JSON keys stay SI
        lambda: dw.bounce(
            "vibounce", n_rpm=20, shock_sub_collar_lengths_m=[30 * 0.3048, 90 * 0.3048]
        ),
        True,
        lambda r, j, f: (
            _column(f, "phase_deg", curve="9.144 m collar below shock sub"),
            j["phase_deg"]["9.144 m collar below shock sub"],
        ),
    ),
    "spectra": (  # a sensor 100 ft above the bit
        lambda: dw.spectra(
            "vibounce",
            bit_depths_m=[2000.0, 2500.0],
            frequency_hz=np.linspace(1.0, 10.0, 10),
            sensor_from_bit_m=100 * 0.3048,
        ),
        True,
        lambda r, j, f: (
            _column(f, "magnitude", bit_depth_m=2500.0),
            j["magnitude"][1],
        ),
    ),
    "formation_spectra": (
        lambda: dw.formation_spectra("vibounce", frequency_hz=np.linspace(1.0, 10.0, 10)),
        True,
        lambda r, j, f: (_column(f, "magnitude", formation="hard"), j["magnitude"]["hard"]),
    ),
    "aot": (
        lambda: dw.aot("horizontal-aot", bit_depths_m=[3000.0], aot_distances_m=[100.0, 300.0]),
        False,
        lambda r, j, f: (_column(f, "dynamic_fraction"), j["dynamic_fraction"][0]),
    ),
    "aot_response": (
        lambda: dw.aot_response("horizontal-aot"),
        True,
        lambda r, j, f: (_column(f, "acceleration_m_s2"), j["acceleration_m_s2"]),
    ),
    "aot_benefit": (
        lambda: dw.aot_benefit("horizontal-aot"),
        True,
        lambda r, j, f: (
            _column(f, "hookload_n"),
            [j["hookload_n"]["without_aot"], j["hookload_n"]["with_aot"]],
        ),
    ),
    "attenuation": (
        lambda: dw.attenuation(
            "horizontal-aot",
            upper_sensor_from_bit_m=300.0,
            lower_sensor_from_bit_m=30.0,
            bit_depths_m=[2800.0, 3000.0],
        ),
        False,
        lambda r, j, f: (
            _column(f, "attenuation", curve="coulomb x2"),
            j["attenuation"]["coulomb x2"],
        ),
    ),
    "recorder": (
        lambda: dw.recorder(
            "horizontal-aot", recorder_from_aot_m=150.0, bit_depths_m=[2800.0, 3000.0]
        ),
        False,
        lambda r, j, f: (_column(f, "acceleration_g"), j["acceleration_g"]),
    ),
    "simulate": (
        lambda: dw.simulate("stickslip", duration_s=2.0),
        True,
        lambda r, j, f: (f["bit_rpm"].to_numpy(), j["bit_rpm"]),
    ),
    "compare_controllers": (
        lambda: dw.compare_controllers("stickslip", controllers=["stiff", "tuned"], duration_s=2),
        True,
        lambda r, j, f: (
            f["stuck_fraction"].to_numpy(),
            [j["controllers"][n]["stuck_fraction"] for n in ("stiff", "tuned")],
        ),
    ),
    "stick_slip_map": (
        lambda: dw.stick_slip_map(
            dw.load_case("stickslip").replace(bit_rock={"reference_wob": "20 klbf"}),
            [60 * np.pi / 30, 100 * np.pi / 30],
            [20 * 4448.2216152605],
            duration_s=4.0,
        ),
        False,
        lambda r, j, f: (f["stuck_fraction"].to_numpy(), j["stuck_fraction"][0]),
    ),
    "controllers": (
        lambda: dw.controllers("stickslip", controllers=["stiff", "matching-50"], n=40),
        False,
        lambda r, j, f: (
            f["reflectivity"].to_numpy()[40:],
            j["reflectivity"]["matching-50"],
        ),
    ),
    "mobility": (
        lambda: dw.mobility("stickslip", bit_depths_m=[1000.0, 1500.0]),
        True,
        lambda r, j, f: (
            f["mobility_rad_per_nm_s"].to_numpy()[: len(j["frequency_hz"])],
            j["mobility_rad_per_nm_s"][0],
        ),
    ),
    "controller_assessment": (
        lambda: dw.controller_assessment("stickslip", "tuned", bit_depths_m=[1000.0, 1500.0]),
        True,
        lambda r, j, f: (
            f["mode_frequency_hz"].to_numpy()[:3],
            j["mode_frequency_hz"][0],
        ),
    ),
}


@pytest.fixture(scope="module")
def results():
    """Each call of :data:`CALLS` once (several checks share a result)."""
    cache: dict = {}

    def get(name):
        if name not in cache:
            cache[name] = CALLS[name][0]()
        return cache[name]

    return get


@pytest.mark.parametrize("name", list(CALLS))
def test_every_result_follows_the_protocol(results, name):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.figure import Figure

    result = results(name)
    _, has_lengths, spot_check = CALLS[name]
    assert isinstance(result, dw.Result)

    data = result.to_json()
    json.dumps(data, allow_nan=False)  # plain values, as they are

    frame = result.to_dataframe()
    assert isinstance(frame, pd.DataFrame) and len(frame) > 0
    got, expected = spot_check(result, data, frame)
    np.testing.assert_allclose(got, np.asarray(expected, dtype=float), rtol=1e-12, atol=0)

    text = result.summary()
    assert text.strip()
    if name == "survey":  # a survey file has no case: SI unless asked
        assert result.case_units == "si" and "[m]" in text
        assert "[ft]" in result.summary("oilfield")
    else:
        assert result.case_units == "oilfield"
        assert text == result.summary("oilfield")
        if has_lengths:
            assert " ft" in text and " ft" not in result.summary("si"), text

    assert type(result).plot is not dw.Result.plot  # every verb's result has a figure
    fig = result.plot()
    assert isinstance(fig, Figure)
    plt.close(fig)
    assert html.escape(text) in result._repr_html_()


def _all_result_classes() -> dict[str, type]:
    """Every subclass of :class:`drillwave.Result` the package defines, by name (all its
    modules imported, the ``__main__`` ones excepted)."""
    import importlib
    import pkgutil

    for info in pkgutil.walk_packages(dw.__path__, prefix="drillwave."):
        if not info.name.endswith("__main__"):
            importlib.import_module(info.name)
    found, todo = {}, [dw.Result]
    while todo:
        for sub in todo.pop().__subclasses__():
            if sub.__module__.startswith("drillwave."):
                found[sub.__name__] = sub
            todo.append(sub)
    return found


def test_every_result_with_a_figure_overrides_plot(tmp_path):
    # The base Result.plot says that the result has no figure; the results that have none
    # are the lists of what the demo offers and of what a report or demo wrote.
    classes = _all_result_classes()
    without = {name for name, cls in classes.items() if cls.plot is dw.Result.plot}
    assert without == {"CaseNames", "ReportResult", "DemoResult"}, without
    names = dw.demo_cases()
    with pytest.raises(dw.InputError) as info:
        names.plot()
    assert str(info.value.message).startswith("CaseNames has no figure")
    assert info.value.parameter == "plot"


# drillwave spectra vibounce --sensor-from-bit 100 / --sensor-md 7000, drillwave bounce
# vibounce --collar-lengths 30,90: vibounce is oilfield, so the summary gives these lengths in
# ft, short; summary("si") and the JSON (whose keys users depend on) keep the SI labels.
FREQUENCIES = np.linspace(1.0, 10.0, 4)


def test_summaries_give_the_sensor_and_collar_lengths_in_the_case_units():
    import dataclasses

    above = dw.spectra(
        "vibounce", bit_depths_m=[2000.0], frequency_hz=FREQUENCIES, sensor_from_bit_m=30.48
    )
    first = above.summary().splitlines()[0]
    assert first.endswith("acceleration at 100 ft above the bit")
    assert above.summary("si").splitlines()[0].endswith("acceleration at 30.48 m above the bit")
    assert first.startswith("vibounce: 1 bit depth 6561.7 ft × 4 frequencies 1 to 10 Hz")
    assert above.to_json()["sensor"] == "30.48 m above the bit"
    # the same from the numbers the result may carry (sensor_mode, sensor_position_m)
    kept = dataclasses.replace(above, sensor_mode="from_bit", sensor_position_m=30.48)
    assert kept.summary() == above.summary() and kept.summary("si") == above.summary("si")

    at_md = dw.spectra(
        "vibounce", bit_depths_m=[2500.0], frequency_hz=FREQUENCIES, sensor=7000 * 0.3048
    )
    assert at_md.summary().splitlines()[0].endswith("acceleration at MD 7000 ft")
    assert at_md.summary("si").splitlines()[0].endswith("acceleration at MD 2133.6 m")
    assert at_md.to_json()["sensor"] == "MD 2133.6 m"

    formations = dw.formation_spectra("vibounce", frequency_hz=FREQUENCIES, sensor_from_bit_m=30.48)
    # the first line says what the curves are per (a unit force at the bit, in case units)
    assert formations.summary().splitlines()[0] == (
        "vibounce: acceleration at 100 ft above the bit, bit at 8487.2 ft, per unit force at "
        "the bit [ft/s^2 per lbf], for formations soft, medium, hard"
    )
    assert "per unit force at the bit [m/s^2 per N]" in formations.summary("si")

    collars = dw.bounce("vibounce", n_rpm=5, shock_sub_collar_lengths_m=[9.144, 27.432])
    assert "curves 30 ft collar below shock sub, 90 ft collar below shock sub;" in (
        collars.summary()
    )
    assert "curves 9.144 m collar below shock sub, 27.432 m collar below shock sub;" in (
        collars.summary("si")
    )
    assert list(collars.to_json()["phase_deg"]) == [
        "9.144 m collar below shock sub",
        "27.43 m collar below shock sub",
    ]
    both = dw.bounce("vibounce", n_rpm=5, levels=[25, 50], shock_sub_collar_lengths_m=[9.144])
    assert "curves C = 25 N·s/m², 30 ft collar below shock sub, C = 50 N·s/m², 30 ft" in (
        both.summary()
    )


def test_check_summary_is_what_the_command_line_printed():
    # drillwave check horizontal-aot before the command line used the result (user guide §6).
    lines = dw.check("horizontal-aot").summary().splitlines()
    assert lines[0] == "horizontal-aot.yaml: valid — horizontal-aot (oilfield units)"
    assert lines[1].startswith("  bit depth 10300.0 ft; string as written 9436.0 ft; 345 elements")
    assert lines[2] == "  top drill pipe lengthened by 864.0 ft to reach the bit depth"


def test_report_and_demo(tmp_path):
    report = dw.report("vibounce", tmp_path / "rep")
    assert isinstance(report, dw.Result)
    assert (tmp_path / "rep" / "index.html").is_file()
    data = report.to_json()
    json.dumps(data, allow_nan=False)
    assert set(data) == {"case", "folder", "analyses", "skipped"}
    for name in data["analyses"]:
        assert (tmp_path / "rep" / f"{name}.png").is_file()
        json.loads((tmp_path / "rep" / f"{name}.json").read_text())
    assert "aot-placement" in data["skipped"]  # vibounce has no AOT
    frame = report.to_dataframe()
    assert set(frame["name"]) == set(data["analyses"]) | set(data["skipped"])
    assert report.summary() == f"wrote {tmp_path / 'rep' / 'index.html'} (8 analyses)"

    names = dw.demo_cases()
    assert {"vibounce", "horizontal-aot", "stickslip"} <= set(names.to_json()["cases"])
    assert names.summary().splitlines() == list(names.names)


BAD_ARGUMENTS = {
    "survey": (lambda: dw.survey(SURVEY_FILE, depth_unit="furlong"), "depth_unit"),
    "check": (lambda: dw.check(42), "case"),
    "torque_drag": (lambda: dw.torque_drag("vibounce", modes=["flying"]), "modes"),
    "broomstick": (lambda: dw.broomstick("vibounce", friction_factors=[-1.0]), "friction_factors"),
    "modes": (lambda: dw.modes("vibounce", count=0), "count"),
    "bounce": (lambda: dw.bounce("vibounce", threshold_deg=200.0), "threshold_deg"),
    "spectra": (lambda: dw.spectra("vibounce", frequency_hz=[-1.0]), "frequency_hz"),
    "formation_spectra": (
        lambda: dw.formation_spectra("vibounce", stiffnesses_n_per_m={"soft": -1.0}),
        "stiffnesses_n_per_m",
    ),
    "aot": (lambda: dw.aot("horizontal-aot", aot_distances_m=[1.0]), "aot_distances_m"),
    "aot_response": (lambda: dw.aot_response("horizontal-aot", bit_depth_m=-5.0), "bit_depth_m"),
    "aot_benefit": (lambda: dw.aot_benefit("horizontal-aot", bit_depth_m=-5.0), "bit_depth_m"),
    "attenuation": (
        lambda: dw.attenuation(
            "horizontal-aot",
            upper_sensor_from_bit_m=300.0,
            lower_sensor_from_bit_m=30.0,
            frequency_hz=0.0,
        ),
        "frequency_hz",
    ),
    "recorder": (
        lambda: dw.recorder("horizontal-aot", recorder_from_aot_m=1e6),
        "recorder_from_aot_m",
    ),
    "report": (lambda: dw.report("vibounce", "unused", units="imperial"), "units"),
    "demo": (lambda: dw.demo("vibounce", "unused", units="imperial"), "units"),
}


@pytest.mark.parametrize("name", list(BAD_ARGUMENTS))
def test_a_bad_argument_names_the_parameter_not_a_flag(name, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # report/demo must refuse before writing anything
    call, parameter = BAD_ARGUMENTS[name]
    with pytest.raises(dw.InputError) as info:
        call()
    assert info.value.parameter == parameter, str(info.value)
    assert "--" not in str(info.value)
    assert not list(tmp_path.iterdir())


def test_functions_take_a_case_a_name_or_a_path(vibounce_case):
    path = Path(dw.__file__).parent / "data" / "cases" / "vibounce.yaml"
    by_case = dw.modes(vibounce_case, count=2).frequencies_hz
    for case in ("vibounce", path, str(path)):
        np.testing.assert_array_equal(dw.modes(case, count=2).frequencies_hz, by_case)
    assert dw.as_case(vibounce_case) is vibounce_case


def test_replace_merges_a_section(horizontal_aot_case):
    case = horizontal_aot_case
    deeper = case.replace(operation={"bit_depth": "9000 ft"})
    assert deeper.operation.bit_depth == pytest.approx(9000 * 0.3048, rel=1e-12)
    # the rest of the section and of the case is kept, exactly
    assert deeper.operation.wob == case.operation.wob
    assert deeper.operation.flow_rate == case.operation.flow_rate
    assert deeper.operation.mode == case.operation.mode
    assert deeper.string == case.string and deeper.well == case.well
    assert (deeper.source, deeper.base_dir) == (case.source, case.base_dir)
    # a bare number is in the case's units (ft for this oilfield case)
    bare = case.replace(operation={"bit_depth": 9000})
    assert bare.operation.bit_depth == deeper.operation.bit_depth
    # the original is unchanged
    assert case.operation.bit_depth == pytest.approx(10300 * 0.3048, rel=1e-12)


def test_replace_validates_as_loading_does(horizontal_aot_case):
    case = horizontal_aot_case
    with pytest.raises(dw.InputError) as info:
        case.replace(operation={"bit_depth": -5})
    assert info.value.where == "operation.bit_depth" and info.value.parameter == "operation"
    assert "must be > 0" in str(info.value)
    with pytest.raises(dw.InputError) as info:
        case.replace(friction={"cased": 0.2, "open_hole": 0.3, "static_open_hole": 0.1})
    assert info.value.where == "friction" and "static_open_hole" in str(info.value)
    with pytest.raises(dw.InputError) as info:
        case.replace(operation={"bit_depht": 1000})
    assert info.value.where == "operation.bit_depht" and "unknown field" in str(info.value)
    with pytest.raises(dw.InputError) as info:
        case.replace(fluid={"density": "10 furlongs"})
    assert info.value.where == "fluid.density"
    with pytest.raises(dw.InputError) as info:
        case.replace(operations={"bit_depth": 1000})
    assert info.value.parameter == "operations"


def test_replace_replaces_lists_and_removes_sections(vibounce_case):
    case = vibounce_case
    shorter = case.replace(string=[*case.string[:-2], case.string[-1]])
    assert len(shorter.string) == len(case.string) - 1
    assert case.replace(friction=None).friction is None
    # a unit switch needs the well again: its plan is read in the case's unit system
    with pytest.raises(dw.InputError) as err:
        case.replace(units="si")
    assert err.value.parameter == "units"
    well = {"plan": {"type": "vertical", "total_depth": 2700.0}}
    si = case.replace(units="si", well=well, damping={"constant": 10})  # bare numbers now SI
    assert si.units == "si" and si.damping.constant == 10.0
    assert si.well.hole_diameter == case.well.hole_diameter
    assert si.string == case.string  # what was SI stays as it was
    assert case.replace(damping={"levels": [10, 20]}).damping.levels == [10.0, 20.0]


def test_lower_level_results_follow_the_protocol(uniform_line, grid_from_arrays):
    # frequency.solve.Response and mechanics.damping.DampingBreakdown: not verbs, same protocol
    # (long frames: one row per node/element × frequency).
    from drillwave.attachments import Attachment
    from drillwave.frequency.solve import Source, solve
    from drillwave.mechanics.damping import DampingModel, damping_breakdown

    f = np.array([1.0, 2.0, 5.0])
    response = solve(
        uniform_line(n=10),
        f,
        top=Attachment.fixed(),
        bit=Attachment.free(),
        sources=[Source(10, 1.0)],
    )
    grid = grid_from_arrays(np.linspace(0.0, 300.0, 11))
    parts = damping_breakdown(grid, "axial", f, DampingModel(constant_per_length_axial=5.0))
    for result, column, key in (
        (response, "displacement_amplitude_m", "displacement_amplitude_m"),
        (parts, "total_n_s_per_m2", "total_n_s_per_m2"),
    ):
        data = result.to_json()
        json.dumps(data, allow_nan=False)
        frame = result.to_dataframe()
        assert len(frame) == np.size(data[key])
        np.testing.assert_allclose(frame[column], np.ravel(data[key]), rtol=1e-12)
        assert result.summary().strip() and result.summary("oilfield") != ""
        assert html.escape(result.summary()) in result._repr_html_()
    assert " ft" in response.summary("oilfield") and " m" in response.summary("si")
