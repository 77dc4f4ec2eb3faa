"""Case values that used to pass with the wrong meaning (issue 11): overflow after unit
conversion, values outside any physical range, angles taken for plain numbers and back, YAML
booleans taken for counts, and the wording of schema messages.

Source of every expectation: the rule stated in drillwave.case.quantities.PHYSICAL_RANGES and
drillwave.units.to_si (a value is refused, located at the field the user wrote, with the range
in the case's units); the exact unit definitions (1 ft = 0.3048 m, 1 psi = 6894.757293168 Pa)
for the bounds quoted in messages. No tolerances: these are refusals and texts.
"""

import copy
import re

import pytest

from drillwave.case import PHYSICAL_RANGES, case_from_mapping, embedded_case_names, load_case
from drillwave.errors import InputError, problems_of


def minimal(**overrides):
    data = {
        "units": "oilfield",
        "well": {"plan": {"type": "vertical", "total_depth": 6000}, "hole_diameter": 8.5},
        "string": [
            {"kind": "drill_pipe", "length": 5000, "od": 5, "id": 4.276, "weight": 19.5},
            {"kind": "collar", "length": 300, "od": 6.5, "id": 2.875},
            {"kind": "shock_sub", "length": 7, "od": 6.5, "id": 2, "axial_stiffness": 7.5e4},
            {"kind": "bit", "od": 8.5, "lobes": 3},
        ],
        "friction": {"cased": 0.2, "open_hole": 0.3},
        "fluid": {"density": "10 ppg"},
        "rig": {"surface_mass": 35000, "lines": 10, "line_diameter": 1.5},
    }
    data.update(overrides)
    return data


def _set(data, path, value):
    cursor = data
    for part in path[:-1]:
        cursor = cursor[part]
    cursor[path[-1]] = value
    return data


def _refused(path, value, **overrides):
    """The one problem of the minimal case with ``value`` at ``path``."""
    data = _set(copy.deepcopy(minimal(**overrides)), path, value)
    with pytest.raises(InputError) as info:
        case_from_mapping(data, source="case.yaml")
    problems = problems_of(info.value)
    assert len(problems) == 1, [str(p) for p in problems]
    return problems[0]


def test_the_minimal_case_loads():
    # Guard: every refusal below comes from the one value changed, not from the base case.
    case = case_from_mapping(minimal())
    assert case.rig.lines == 10 and case.bit.lobes == 3


# --- 1. overflow after conversion and physical ranges ---------------------------------------


@pytest.mark.parametrize(
    ("path", "value", "where"),
    [
        (("material",), {"youngs_modulus": "1e300 GPa"}, "material.youngs_modulus"),
        (("string", 2, "axial_stiffness"), "1e307 lbf/in", "string[2].axial_stiffness"),
        (("operation",), {"wob": "1e308 klbf"}, "operation.wob"),
    ],
)
def test_a_value_that_overflows_in_si_is_refused(path, value, where):
    # 1e300 GPa is 1e309 Pa: beyond the largest float, it was inf and check accepted it.
    problem = _refused(path, value)
    assert problem.where == where
    assert "too large" in problem.message


@pytest.mark.parametrize(
    ("path", "value", "where", "side", "bounds"),
    [
        # 1e-300 Pa and 1e-160 in divided by zero in `modes` (exit 1).
        (
            ("material",),
            {"youngs_modulus": "1e-300 Pa"},
            "material.youngs_modulus",
            "small",
            "14503.8 psi to 1.45038e+08 psi",  # 0.1 GPa to 1000 GPa in psi
        ),
        (("string", 0, "od"), "1e-160 in", "string[0].od", "small", "0.0393701 in to 393.701 in"),
        (("string", 0, "length"), "1e-300 ft", "string[0].length", "small", "3.28084e-09 ft"),
        (("fluid", "density"), 1e300, "fluid.density", "large", "250.362 ppg"),
        (("string", 0, "length"), 10**400, "string[0].length", "large", "328084 ft"),
        (("rig", "surface_mass"), "1" * 300, "rig.surface_mass", "large", "2.20462e+08 lb"),
    ],
)
def test_a_value_outside_its_physical_range_is_refused_in_the_case_units(
    path, value, where, side, bounds
):
    problem = _refused(path, value)
    assert problem.where == where
    assert f"too {side}" in problem.message
    assert bounds in problem.message
    assert len(problem.message) < 200  # never the 300 digits as written


def test_the_ranges_are_stated_in_si_units_of_an_si_case():
    data = minimal(units="si")
    data["well"]["hole_diameter"] = 0.2159
    data["string"] = [{"kind": "drill_pipe", "length": 1000, "od": 0.127, "id": 0.1}]
    data["string"].append({"kind": "bit", "od": 1e-9})
    data.pop("rig")
    with pytest.raises(InputError) as info:
        case_from_mapping(data)
    problem = problems_of(info.value)[0]
    assert problem.where == "string[1].od"
    assert "0.001 m to 10 m" in problem.message


def test_a_tiny_total_depth_says_it_is_below_the_minimum():
    # It used to say "well.plan.plan: a survey needs at least two stations".
    problem = _refused(("well", "plan", "total_depth"), "8.5e-97 ft")
    assert problem.where == "well.plan.total_depth"
    assert "too small for a length" in problem.message
    assert "stations" not in problem.message


def test_a_number_that_underflows_to_zero_is_refused():
    # float("1e-400") is 0.0: a length that is not what was written.
    problem = _refused(("string", 0, "length"), "1e-400 ft")
    assert "underflows" in problem.message


def test_a_station_md_outside_the_range_is_refused():
    well = {"stations": [[0, 0, 0], [1e300, 0, 0]], "hole_diameter": 8.5}
    problem = _refused(("well",), well)
    assert problem.where == "well.stations[1]"
    assert "too large for a length" in problem.message


def test_a_station_angle_outside_the_range_is_refused():
    well = {"stations": [[0, 0, 0], [6000, 0, 1e300]], "hole_diameter": 8.5}
    problem = _refused(("well",), well)
    assert problem.where == "well.stations[1]"
    assert problem.message.startswith("azimuth 1e+300 deg is too large for an angle")


def test_zero_is_left_to_the_field_rule_and_negatives_to_the_sign_rule():
    # 0 is a length (casing shoe at surface); a negative diameter gets the field's own rule.
    case = case_from_mapping(minimal(well={**minimal()["well"], "casing_shoe_md": 0}))
    assert case.well.casing_shoe_md == 0.0
    problem = _refused(("well", "hole_diameter"), -1e-200)
    assert problem.message == "must be > 0 in, got -1e-200"


def test_every_kind_has_a_range_and_the_embedded_cases_are_inside_them():
    from drillwave.units import DEFAULT_UNITS

    assert set(DEFAULT_UNITS["si"]) <= set(PHYSICAL_RANGES) | {"torsional_damping"}
    for low, high in PHYSICAL_RANGES.values():
        assert 0 <= low < high
    for name in embedded_case_names():
        load_case(name)  # raises if a shipped value were outside its range


# --- 2. angles and dimensionless numbers -----------------------------------------------------


@pytest.mark.parametrize(
    ("path", "value", "where"),
    [
        (("friction", "cased"), "20 deg", "friction.cased"),  # was 0.349
        (("material",), {"loss_factor": "5 deg"}, "material.loss_factor"),  # was 0.087
    ],
)
def test_a_dimensionless_field_takes_no_angle(path, value, where):
    problem = _refused(path, value)
    assert problem.where == where
    assert "counts an angle" in problem.message
    assert "not an angle" in problem.message


def test_a_dimensionless_field_takes_a_ratio_of_equal_units():
    case = case_from_mapping(minimal(friction={"cased": "20 %", "open_hole": "0.3 ft/ft"}))
    assert case.friction.cased == pytest.approx(0.2, rel=1e-15)
    assert case.friction.open_hole == pytest.approx(0.3, rel=1e-15)


@pytest.mark.parametrize(
    ("plan", "key"),
    [
        (
            {
                "type": "horizontal",
                "kickoff_md": 3000,
                "build_length": 900,
                "lateral_length": 2000,
                "final_inclination": "90 %",  # was 51.6 deg
            },
            "final_inclination",
        ),
        ({"type": "vertical", "total_depth": 6000, "azimuth": "45 ft/ft"}, "azimuth"),
    ],
)
def test_an_angle_field_takes_only_angle_units(plan, key):
    with pytest.raises(InputError) as info:
        case_from_mapping(minimal(well={"plan": plan, "hole_diameter": 8.5}))
    problem = problems_of(info.value)[0]
    assert problem.where == f"well.plan.{key}"
    assert "is not an angle unit" in problem.message


def test_a_bare_angle_is_degrees_and_a_unit_angle_converts():
    # The documented default (docs/interface.md): bare angles are degrees.
    plan = {"type": "build_and_hold", "kickoff_md": 1000, "build_rate": 3, "total_depth": 6000}
    for hold in (30, "30 deg", "0.5235987755982988 rad"):
        case = case_from_mapping(
            minimal(well={"plan": {**plan, "hold_inclination": hold}, "hole_diameter": 8.5})
        )
        assert case.well.plan["hold_inclination"] == hold  # kept as written, read at use


# --- 3. YAML 1.1 booleans and fractions in whole-number fields ------------------------------


@pytest.mark.parametrize(
    ("path", "value", "where", "words"),
    [
        (("rig", "lines"), True, "rig.lines", "booleans"),  # `lines: yes` was 1 line
        (("string", 3, "lobes"), True, "string[3].lobes", "booleans"),  # `lobes: true`
        (("rig", "lines"), 2.5, "rig.lines", "whole number"),
        (("rig", "lines"), "10", "rig.lines", "whole number"),
    ],
)
def test_a_whole_number_field_refuses_booleans_and_fractions(path, value, where, words):
    problem = _refused(path, value)
    assert problem.where == where
    assert words in problem.message


def test_a_whole_number_written_as_a_float_is_accepted():
    case = case_from_mapping(_set(minimal(), ("rig", "lines"), 8.0))
    assert case.rig.lines == 8 and isinstance(case.rig.lines, int)


def test_number_fields_refuse_booleans():
    problem = _refused(("damping",), {"levels": [10, True]})
    assert problem.where == "damping.levels[1]"
    well = {"stations": [[0, 0, 0], [1000, True, 0]], "hole_diameter": 8.5}
    problem = _refused(("well",), well)
    assert problem.where == "well.stations[1][1]"
    assert "booleans" in problem.message


def test_a_pi2_coefficient_refuses_a_boolean():
    data = minimal(
        top_drive={"inertia": 1200},
        controllers={"c": {"kind": "pi2", "cf": True, "a1": 1, "a2": 1, "b1": 1, "b2": 1}},
    )
    with pytest.raises(InputError) as info:
        case_from_mapping(data)
    assert problems_of(info.value)[0].where == "controllers.c.cf"


def test_a_gain_that_overflows_is_refused():
    data = minimal(
        top_drive={"inertia": 1200},
        controllers={"c": {"kind": "pi", "kp": "1e307 kN.m.s/rad", "ki": 1}},
    )
    with pytest.raises(InputError) as info:
        case_from_mapping(data)
    problem = problems_of(info.value)[0]
    assert problem.where == "controllers.c.kp"
    assert "too large" in problem.message


# --- 4. messages -------------------------------------------------------------------------


def test_a_wrong_section_type_says_a_mapping_is_expected():
    problem = _refused(("string", 0), 1)
    assert problem.where == "string[0]"
    assert "instance of" not in problem.message
    assert problem.message == "expected a mapping of fields (name: value), got 1"


def test_a_dimensionless_unit_error_names_what_is_expected():
    problem = _refused(("friction", "cased"), "0.2 ft")
    assert "convertible to )" not in problem.message
    assert "a plain number or a ratio such as %" in problem.message


@pytest.mark.parametrize(
    ("path", "value"),
    [
        (("fluid", "density"), 1e300),
        (("fluid", "density"), float("inf")),
        (("string", 0, "length"), -(10**350)),
        (("rig", "line_diameter"), "1" * 500 + " in"),
        (("string", 0, "kind"), "x" * 500),
    ],
)
def test_numbers_in_messages_are_short(path, value):
    problem = _refused(path, value)
    assert "np.float64" not in problem.message
    assert not re.search(r"\d{16,}", problem.message), problem.message
    assert len(problem.message) < 300


# --- 5. what `check` refuses is refused at load, for every verb ---------------------------


@pytest.mark.parametrize(
    ("overrides", "where", "words"),
    [
        # 8000 ft of string at 0.1 m elements: 24,385 elements > 20,000
        (
            {
                "grid": {"element_length": "0.1 m"},
                "well": {"plan": {"type": "vertical", "total_depth": 8000}, "hole_diameter": 8.5},
                "operation": {"bit_depth": 8000},
            },
            "grid.element_length",
            "more than the 20000",
        ),
        ({"operation": {"bit_depth": 7000}}, "operation.bit_depth", "beyond the well path"),
        ({"operation": {"bit_depth": 100}}, "operation.bit_depth", "cannot reach the bit depth"),
    ],
)
def test_a_case_that_check_refuses_is_refused_at_load(overrides, where, words):
    # Source: the rules of drillwave.case.placement, the ones build_grid applies (check).
    with pytest.raises(InputError) as info:
        case_from_mapping(minimal(**overrides), source="case.yaml")
    problem = problems_of(info.value)[0]
    assert (problem.file, problem.where) == ("case.yaml", where)
    assert words in problem.message


def test_a_component_wider_than_the_hole_is_refused_at_load():
    data = minimal()
    data["string"][1]["od"] = 9  # a 9 in collar in an 8.5 in hole
    with pytest.raises(InputError) as info:
        case_from_mapping(data, source="case.yaml")
    problem = problems_of(info.value)[0]
    assert problem.where == "string[1]"
    assert "does not fit the hole" in problem.message


def test_the_load_rules_are_the_grid_rules():
    # Agreement: build_grid of a loadable case places it (no rule of placement is stricter at
    # load than where the grid is built), for every embedded case.
    from drillwave.string.builder import build_grid

    for name in embedded_case_names():
        case = load_case(name)
        assert build_grid(case).bit_depth_m == pytest.approx(case.bit_depth_m, rel=1e-9)


def test_a_missing_survey_file_is_refused_at_load(tmp_path):
    data = minimal(well={"survey": "missing.csv", "hole_diameter": 8.5})
    with pytest.raises(InputError) as info:
        case_from_mapping(data, base_dir=str(tmp_path))
    assert problems_of(info.value)[0].file == str(tmp_path / "missing.csv")


def test_a_survey_file_is_placed_against_at_load(tmp_path):
    (tmp_path / "short.csv").write_text("MD[ft],Inc[deg],Azi[deg]\n0,0,0\n3000,0,0\n")
    data = minimal(well={"survey": "short.csv", "hole_diameter": 8.5})
    with pytest.raises(InputError) as info:
        case_from_mapping(data, source="case.yaml", base_dir=str(tmp_path))
    problem = problems_of(info.value)[0]
    assert problem.where == "operation.bit_depth"
    assert "beyond the well path" in problem.message


def test_spectra_refuses_before_work_a_case_that_check_refuses(tmp_path, capsys):
    # `spectra` ran 60 s and 3.3 GB on a case whose grid check refuses: the bit depths it
    # sweeps are shallower, their grids smaller. Now load_case refuses it.
    import yaml

    from drillwave.cli import main

    data = yaml.safe_load(_vibounce_text())  # the embedded case, refined to 0.1 m elements
    data["grid"] = {"element_length": "0.1 m"}
    path = tmp_path / "fine.yaml"
    path.write_text(yaml.safe_dump(data))
    assert main(["spectra", str(path)]) == 2
    err = capsys.readouterr().err
    assert "grid.element_length" in err and "more than the 20000" in err


def _vibounce_text() -> str:
    from importlib import resources

    return (resources.files("drillwave") / "data" / "cases" / "vibounce.yaml").read_text()


def test_a_case_file_is_read_as_a_regular_file_only(tmp_path):
    # /dev/zero gave a MemoryError; the hardened reader refuses anything but a regular file.
    with pytest.raises(InputError) as info:
        load_case("/dev/zero")
    assert info.value.file == "/dev/zero"


def test_a_case_file_refuses_yaml_1_1_numbers_and_booleans_for_counts(tmp_path):
    base = _vibounce_text()
    for old, new, words in (
        ("lines: 10", "lines: yes", "whole number"),  # yes is text for the hardened loader
        ("lines: 10", "lines: true", "booleans"),
        ("length: 90 ft", "length: 010", "leading zero"),
    ):
        path = tmp_path / "c.yaml"
        path.write_text(base.replace(old, new, 1))
        with pytest.raises(InputError, match=words):
            load_case(path)


# --- property: any value in any quantity field loads finite and in range, or is refused ----

_FIELDS = [
    ("string", 0, "length"),
    ("string", 0, "od"),
    ("string", 0, "id"),
    ("string", 0, "weight"),
    ("string", 2, "axial_stiffness"),
    ("string", 3, "lobes"),
    ("fluid", "density"),
    ("friction", "cased"),
    ("rig", "surface_mass"),
    ("rig", "lines"),
    ("rig", "line_diameter"),
    ("well", "hole_diameter"),
    ("well", "plan", "total_depth"),
    ("well", "plan", "azimuth"),
]


def _numbers():
    from hypothesis import strategies as st

    return st.one_of(
        st.floats(allow_nan=True, allow_infinity=True),
        st.integers(min_value=-(10**400), max_value=10**400),
        st.booleans(),
        st.sampled_from([0, 1, -1, 1e-300, 1e300, 5e-324, 1.7976931348623157e308]),
    )


def _values():
    from hypothesis import strategies as st

    from drillwave.units import SYNONYMS

    number_text = st.one_of(
        st.sampled_from(["1e300", "1e-300", "1e400", "1e-400", "0", "-5", "8-1/2", "2.5"]),
        st.floats(allow_nan=False, allow_infinity=False).map(repr),
    )
    unit = st.sampled_from(sorted(SYNONYMS) + ["ft/ft", "rpm/gpm", "1/s", "deg/s"])
    return st.one_of(_numbers(), st.builds(lambda n, u: f"{n} {u}", number_text, unit))


def _all_finite(model) -> bool:
    import math

    from pydantic import BaseModel

    for name in type(model).model_fields:
        value = getattr(model, name)
        if isinstance(value, BaseModel) and not _all_finite(value):
            return False
        if isinstance(value, list):
            for item in value:
                if isinstance(item, BaseModel) and not _all_finite(item):
                    return False
        if isinstance(value, float) and not math.isfinite(value):
            return False
    return True


def test_any_value_in_a_quantity_field_loads_finite_or_is_refused():
    # Property (hypothesis): whatever is written in one field (numbers of any size, booleans,
    # any unit of the table, malformed numbers), loading either gives a case whose every
    # quantity is a finite float, or raises InputError. Never another exception (exit 1).
    from hypothesis import HealthCheck, given, settings
    from hypothesis import strategies as st

    @settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
    @given(st.sampled_from(_FIELDS), _values())
    def run(path, value):
        data = _set(copy.deepcopy(minimal()), path, value)
        try:
            case = case_from_mapping(data)
        except InputError:
            return
        assert _all_finite(case)

    run()


def test_a_field_of_two_types_says_both_on_one_line():
    data = minimal(setpoint={"kind": "file", "file": "x.csv", "time_column": True})
    with pytest.raises(InputError) as info:
        case_from_mapping(data)
    (problem,) = problems_of(info.value)
    assert problem.where == "setpoint.time_column"
    assert problem.message.startswith("expected a text, got true; or expected a whole number")


def test_a_switch_says_true_or_false():
    problem = _refused(("damping",), {"mud": "maybe"})
    assert problem.message == "expected true or false, got 'maybe'"


@pytest.mark.parametrize(
    ("old", "new", "where"),
    [
        ("youngs_modulus: 207 GPa", "youngs_modulus: 1e-300 Pa", "material.youngs_modulus"),
        ("od: 5 in, id: 4 in", "od: 1e-160 in, id: 0", "string[0].od"),
    ],
)
def test_modes_exits_2_where_it_divided_by_zero(tmp_path, capsys, old, new, where):
    # `modes` ended in ZeroDivisionError (exit 1) on these; now the load refuses them.
    from drillwave.cli import main

    text = _vibounce_text()
    assert old in text
    path = tmp_path / "c.yaml"
    path.write_text(text.replace(old, new, 1))
    assert main(["modes", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("error: ") and f":{where}: " in err[0]
    assert "too small" in err[0]
