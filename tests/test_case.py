"""Case files: loading, unit handling and the errors that name file, field and rule.

Expected SI values follow from the exact unit definitions (1 in = 0.0254 m, 1 ft = 0.3048 m,
1 lb = 0.45359237 kg); Table values from Shor (2016) Tables 4.1-4.2.
"""

import pytest

from drillwave.case import case_from_mapping, embedded_case_names, load_case
from drillwave.errors import InputError, InputErrors


def minimal(**overrides):
    data = {
        "units": "oilfield",
        "well": {"plan": {"type": "vertical", "total_depth": 6000}, "hole_diameter": 8.5},
        "string": [
            {"kind": "drill_pipe", "length": 5000, "od": 5, "id": 4.276, "weight": 19.5},
            {"kind": "collar", "length": 300, "od": 6.5, "id": 2.875},
            {"kind": "bit", "od": 8.5},
        ],
        "friction": {"cased": 0.2, "open_hole": 0.3},
        "fluid": {"density": "10 ppg"},
    }
    data.update(overrides)
    return data


def test_embedded_cases_load_and_include_the_contract_names():
    names = embedded_case_names()
    assert {"vibounce", "stickslip", "horizontal-aot"} <= set(names)
    for name in names:
        case = load_case(name)
        assert case.string[-1].kind == "bit"


def test_vibounce_matches_tables_4_1_and_4_2():
    case = load_case("vibounce")
    lengths_ft = [c.length / 0.3048 for c in case.string]
    assert lengths_ft == pytest.approx([3000, 5000, 90, 300, 7.2, 90, 0], abs=1e-9)
    assert case.string[4].kind == "shock_sub"
    # 7.5e4 lbf/in and 2.85e6 lbf/in in N/m (1 lbf = 4.4482216152605 N).
    assert case.string[4].axial_stiffness == pytest.approx(7.5e4 * 4.4482216152605 / 0.0254)
    assert case.bit.axial_stiffness == pytest.approx(2.85e6 * 4.4482216152605 / 0.0254)
    assert case.bit.lobes == 3
    assert case.rig.surface_mass == pytest.approx(35000 * 0.45359237)
    assert case.rig.lines == 10
    assert case.rig.line_diameter == pytest.approx(1.5 * 0.0254)
    assert len(case.damping.levels) == 3


def test_bare_numbers_and_strings_mix():
    case = case_from_mapping(minimal(operation={"bit_depth": "1700 m", "wob": 20}))
    assert case.operation.bit_depth == 1700.0
    assert case.operation.wob == pytest.approx(20e3 * 4.4482216152605)
    assert case.string[0].od == pytest.approx(0.127)
    assert case.string[0].weight == pytest.approx(19.5 * 0.45359237 / 0.3048)


def test_si_case_takes_si_defaults():
    data = minimal(units="si")
    data["string"] = [{"kind": "drill_pipe", "length": 1000, "od": 0.127, "id": 0.1086}]
    data["well"] = {"plan": {"type": "vertical", "total_depth": 1000}, "hole_diameter": 0.2159}
    case = case_from_mapping(data)
    assert case.string[0].length == 1000.0
    assert case.bit_depth_m == 1000.0


@pytest.mark.parametrize(
    ("mutate", "where", "message"),
    [
        (
            lambda d: d["string"][1].update(id=7),
            "string[1].id",
            r"id \(7 in\) must be smaller than od \(6.5 in\)",
        ),
        (
            lambda d: d["string"][0].update(length="5000 fts"),
            "string[0].length",
            "unknown unit 'fts'",
        ),
        (
            lambda d: d["string"][0].update(kind="drillpipe"),
            "string[0].kind",
            "'drillpipe' is not allowed",
        ),
        (lambda d: d["friction"].update(cased=-0.1), "friction.cased", "must be >= 0"),
        (lambda d: d["string"][0].update(colour="red"), "string[0].colour", "unknown field"),
        (lambda d: d["string"][1].pop("od"), "string[1].od", "required field is missing"),
        (
            lambda d: d["string"].insert(1, {"kind": "shock_sub", "length": 7, "od": 8, "id": 3}),
            "string[1]",
            "needs axial_stiffness",
        ),
        (
            lambda d: d["string"].insert(0, {"kind": "bit", "od": 8.5}),
            "string",
            "bit must be the last",
        ),
        (lambda d: d.update(units="imperial"), "units", "must be oilfield or si"),
        (
            lambda d: d["string"][0].update(weight="19.5 ppg"),
            "string[0].weight",
            "not a mass per length unit",
        ),
        (lambda d: d.pop("fluid"), "fluid", "required field is missing"),
        (
            lambda d: d["friction"].update(static_cased=0.1),
            "friction",
            r"static_cased \(0.1\) must not be below the kinetic cased factor",
        ),
        (
            lambda d: d["string"].insert(
                1,
                {
                    "kind": "aot",
                    "length": 10,
                    "od": 6.75,
                    "id": 2.25,
                    "frequency": 16,
                    "force": 5000,
                    "nozzles": {"flow_area": 0.6, "pump_open_area": 7},
                },
            ),
            "string[1]",
            "not both",
        ),
        (
            lambda d: d["string"][0].update(
                joint_length=31, tool_joint={"od": 4.5, "id": 3.25, "length": 1.5}
            ),
            "string[0]",
            "tool_joint.od must not be smaller",
        ),
        (lambda d: d["well"].update(plan=None, stations=[[0, 0, 0]]), "well", "at least two rows"),
        (lambda d: d.update(damping={"levels": []}), "damping.levels", "at least 1"),
        # bounds in the case's units (oilfield: 0.1 m = 0.328084 ft, 3000 kg/m3 = 25.04 ppg),
        # the value as written
        (
            lambda d: d.update(grid={"element_length": "1 cm"}),
            "grid.element_length",
            "must be >= 0.328084 ft, got '1 cm'",
        ),
        (
            lambda d: d["fluid"].update(density="40 ppg"),
            "fluid.density",
            "must be <= 25.0362 ppg, got '40 ppg'",
        ),
        (
            lambda d: d["string"][0].update(length=-10),
            "string[0].length",
            "must be >= 0 ft, got -10",
        ),
        (
            lambda d: d["well"].update(hole_diameter=-8.5),
            "well.hole_diameter",
            "must be > 0 in, got -8.5",
        ),
    ],
)
def test_schema_errors_name_field_and_rule(mutate, where, message):
    data = minimal()
    mutate(data)
    with pytest.raises(InputError, match=message) as info:
        case_from_mapping(data, source="case.yaml")
    assert info.value.file == "case.yaml"
    assert info.value.where == where


def test_broken_yaml_missing_file_and_empty_file(tmp_path):
    broken = tmp_path / "broken.yaml"
    broken.write_text("well: [1, 2\n  x: : y\n")
    with pytest.raises(InputError, match="broken YAML") as info:
        load_case(broken)
    assert info.value.where == "line 2"
    with pytest.raises(InputError, match="no such file"):
        load_case(tmp_path / "nope.yaml")
    empty = tmp_path / "empty.yaml"
    empty.write_text("")
    with pytest.raises(InputError, match="empty"):
        load_case(empty)


def test_friction_has_no_default():
    data = minimal()
    del data["friction"]
    case = case_from_mapping(data, source="c.yaml")
    assert case.friction is None
    with pytest.raises(InputError, match="needs a friction section") as info:
        case.require_friction()
    assert info.value.where == "friction"


def test_a_key_given_twice_is_refused(tmp_path):
    # YAML keys are unique; PyYAML alone would keep the last one silently.
    path = tmp_path / "twice.yaml"
    path.write_text("name: a\noperation: {wob: 10}\noperation: {wob: 20}\n")
    with pytest.raises(InputError, match="'operation' is given twice") as info:
        load_case(path)
    assert info.value.where == "line 3"


# ------------------------------------------------------------------------------------------
# Fractions, capitals and the inch mark in a case file
# ------------------------------------------------------------------------------------------

FRACTION_CASE = """\
units: oilfield
well:
  plan: {type: vertical, total_depth: 6000}
  hole_diameter: 8-1/2 in
string:
  - {kind: drill_pipe, length: 5000 FT, od: 5 IN, id: 4.276 in, weight: 19.5 LB/FT}
  - {kind: collar, length: 300, od: 6-1/2", id: 2 13/16 in}
  - {kind: stabilizer, length: 5, od: 6.5, blade_od: '8-1/2"', id: "2 13/16"}
  - {kind: bit, od: "8-1/2\\""}
fluid: {density: 10 PPG, viscosity: 20 CP}
friction: {cased: 0.2, open_hole: 0.3}
operation: {wob: 20 KLBF, flow_rate: 500 GPM, rpm: 120 RPM}
"""


def test_fractions_capitals_and_inch_marks_in_a_case_file(tmp_path):
    path = tmp_path / "fractions.yaml"
    path.write_text(FRACTION_CASE)
    case = load_case(path)
    # Exact: 8-1/2 in = 0.2159 m, 2 13/16 in = 0.0714375 m, 6-1/2 in = 0.1651 m.
    assert case.well.hole_diameter == 0.2159
    assert case.string[1].od == 0.1651
    assert case.string[1].id == 0.0714375
    assert case.string[2].blade_od == 0.2159 and case.string[2].id == 0.0714375
    assert case.bit.od == 0.2159
    assert case.string[0].length == 1524.0
    assert case.operation.wob == pytest.approx(20e3 * 4.4482216152605, rel=1e-15)
    assert case.fluid.viscosity == 0.02


def test_a_malformed_fraction_names_the_field():
    data = minimal()
    data["string"][1]["od"] = "6-1/0 in"
    with pytest.raises(InputError, match="denominator of 1/0 is 0") as info:
        case_from_mapping(data, source="case.yaml")
    assert info.value.where == "string[1].od"
    assert "8-1/2, 8 1/2, 2 13/16 or 5/8" in str(info.value)


def test_a_unit_in_capitals_that_changes_meaning_names_the_field():
    data = minimal()
    data["string"][0]["length"] = "1 Mm"  # a megametre, never a millimetre
    with pytest.raises(InputError, match="unknown unit 'Mm'") as info:
        case_from_mapping(data, source="case.yaml")
    assert info.value.where == "string[0].length"


# ------------------------------------------------------------------------------------------
# `#` after a number is a YAML comment: `weight: 19.5 #/ft` lost its unit
# ------------------------------------------------------------------------------------------


def test_a_pound_sign_comment_after_a_number_is_refused(tmp_path):
    text = FRACTION_CASE.replace("weight: 19.5 LB/FT}", "weight: 19.5 LB/FT}\n  # a comment")
    text = text.replace("hole_diameter: 8-1/2 in", "hole_diameter: 8.5 # inches, a comment")
    text += "rig:\n  surface_mass: 35000 #/ft is nonsense here, but a unit was lost\n"
    text += "  lines: 10 # lines\n  line_diameter: 1.5\n"
    path = tmp_path / "pound.yaml"
    path.write_text(text)
    with pytest.raises(InputError, match="`#` starts a YAML comment") as info:
        load_case(path)
    assert info.value.where == "rig.surface_mass"
    assert "write '35000 lb/ft'" in info.value.message
    # Ordinary comments ("# inches", "# lines", "# a comment") are comments.
    path.write_text(text.replace("35000 #/ft", "35000 # lb"))
    assert load_case(path).rig.lines == 10


def test_a_lost_unit_is_caught_in_a_block_mapping_of_an_si_case(tmp_path):
    # In an SI case the bare 19.5 would be 19.5 kg/m: the unit the user meant is lost.
    text = (
        "units: si\n"
        "well: {plan: {type: vertical, total_depth: 2000}, hole_diameter: 0.2159}\n"
        "string:\n"
        "  - kind: drill_pipe\n"
        "    length: 1800\n"
        "    od: 5 in\n"
        "    weight: 19.5 #/ft\n"
        "  - {kind: bit, od: 8.5 in}\n"
        "fluid: {density: 1200}\n"
    )
    path = tmp_path / "si.yaml"
    path.write_text(text)
    with pytest.raises(InputError) as info:
        load_case(path)
    assert info.value.where == "string[0].weight"
    assert "`#` starts a YAML comment" in info.value.message
    assert "write '19.5 lb/ft'" in info.value.message
    # Quoted, or without the space, `#` is no comment: "#/ft" is a unit name (lb/ft).
    for written in ('"19.5 #/ft"', "19.5#/ft"):
        path.write_text(text.replace("19.5 #/ft", written))
        assert load_case(path).string[0].weight == pytest.approx(19.5 * 0.45359237 / 0.3048)


def test_a_pound_sign_comment_in_a_flow_mapping_names_its_line(tmp_path):
    # In a flow mapping the comment hides the rest of the line: broken YAML, and the error
    # says which line's `#` did it.
    text = (
        "units: oilfield\n"
        "well: {plan: {type: vertical, total_depth: 6000}, hole_diameter: 8.5}\n"
        "string:\n"
        "  - {kind: drill_pipe, length: 5000, od: 5, weight: 19.5 #/ft,\n"
        "     joint_length: 31}\n"
        "  - {kind: bit, od: 8.5}\n"
        "fluid: {density: 10}\n"
    )
    path = tmp_path / "flow.yaml"
    path.write_text(text)
    with pytest.raises(InputError, match="broken YAML") as info:
        load_case(path)
    assert "line 4: `#` starts a YAML comment" in info.value.message
    assert "'19.5 lb/ft'" in info.value.message


# ------------------------------------------------------------------------------------------
# Every schema problem is reported, not only the first
# ------------------------------------------------------------------------------------------


def broken_in_three_places():
    data = minimal()
    data["string"][1]["id"] = 7  # id >= od
    data["friction"]["cased"] = -0.1
    data["string"][0]["colour"] = "red"
    return data


def test_every_schema_problem_is_reported():
    from drillwave.case import InputErrors

    with pytest.raises(InputErrors) as info:
        case_from_mapping(broken_in_three_places(), source="case.yaml")
    err = info.value
    assert [p.where for p in err.problems] == [
        "string[0].colour",
        "string[1].id",
        "friction.cased",
    ]
    assert all(p.file == "case.yaml" and isinstance(p, InputError) for p in err.problems)
    assert isinstance(err, InputError)  # callers catching InputError still do
    # str() stays one line: the first problem and how many more.
    text = str(err)
    assert "\n" not in text
    assert text.startswith("case.yaml:string[0].colour: unknown field")
    assert text.endswith("(and 2 more)")
    assert err.where == "string[0].colour" and err.file == "case.yaml"


def test_a_single_problem_is_a_plain_input_error():
    from drillwave.case import InputErrors, problems_of

    data = minimal()
    data["string"][1]["id"] = 7
    with pytest.raises(InputError) as info:
        case_from_mapping(data, source="case.yaml")
    assert not isinstance(info.value, InputErrors)
    assert problems_of(info.value) == (info.value,)


def test_replace_reports_every_problem_under_its_section(vibounce_case):
    from drillwave.case import InputErrors

    with pytest.raises(InputErrors) as info:
        vibounce_case.replace(operation={"bit_depth": "-5 ft", "wob": "1 Mm"})
    wheres = [p.where for p in info.value.problems]
    assert wheres == ["operation.bit_depth", "operation.wob"]
    assert {p.parameter for p in info.value.problems} == {"operation"}
    assert info.value.parameter == "operation"


def test_a_comment_problem_and_schema_problems_together(tmp_path):
    from drillwave.case import InputErrors

    text = FRACTION_CASE.replace("weight: 19.5 LB/FT}", "weight: 19.5 #/ft\n     }")
    text = text.replace("id: 4.276 in", "id: 6 in")  # id >= od
    path = tmp_path / "two.yaml"
    path.write_text(text)
    with pytest.raises(InputErrors) as info:
        load_case(path)
    assert [p.where for p in info.value.problems] == ["string[0].weight", "string[0].id"]


def test_schema_bounds_are_in_the_case_units_of_each_system():
    # Source: the unit systems' bare-number units (drillwave.units.DEFAULT_UNITS): an SI case
    # states its bounds in m and N, an oilfield case in ft and klbf; the value as written.
    data = minimal(units="si")
    data["string"][0]["length"] = "-10 ft"
    data["operation"] = {"wob": -5}
    with pytest.raises(InputErrors) as info:
        case_from_mapping(data, source="si.yaml")
    messages = {p.where: p.message for p in info.value.problems}
    assert messages["string[0].length"] == "must be >= 0 m, got '-10 ft'"
    assert messages["operation.wob"] == "must be >= 0 N, got -5"  # a bare SI WOB is in N
    # a whole-number bound (lobes) has no unit
    data = minimal()
    data["string"][2]["lobes"] = 0
    with pytest.raises(InputError, match=r"must be >= 1, got 0"):
        case_from_mapping(data, source="c.yaml")


def test_plan_problems_come_with_the_schema_problems_in_the_case_units(tmp_path):
    """A plan that makes no well path is one of the load's problems (not found later, when a
    grid is built), and its lengths are in the case's unit: 5000 ft ends inside a build that
    ends at 9000 ft + 30°/(3°/100 ft) = 10000 ft."""
    path = tmp_path / "bad.yaml"
    path.write_text(
        "units: oilfield\n"
        "well: {plan: {type: build_and_hold, kickoff_md: 9000, build_rate: 3,"
        " hold_inclination: 30, total_depth: 5000}, hole_diameter: 8.5}\n"
        "string:\n  - {kind: drill_pipe, length: -5000, od: 5, id: 4.276}\n"
        "  - {kind: bit, od: 8.5}\n"
        "fluid: {density: 10 ppg}\n"
    )
    with pytest.raises(InputErrors) as info:
        load_case(path)
    wheres = [p.where for p in info.value.problems]
    assert wheres == ["string[0].length", "well.plan"]
    assert "5000 ft" in str(info.value.problems[1]) and "10000 ft" in str(info.value.problems[1])


def test_stations_that_make_no_path_are_refused_at_load(tmp_path):
    """MD must increase along the stations (minimum curvature needs it)."""
    path = tmp_path / "bad.yaml"
    path.write_text(
        "units: si\n"
        "well: {stations: [[0, 0, 0], [500, 10, 0], [400, 20, 0]], hole_diameter: 0.2}\n"
        "string:\n  - {kind: drill_pipe, length: 300, od: 0.127, id: 0.108}\n"
        "fluid: {density: 1200}\n"
    )
    with pytest.raises(InputError) as info:
        load_case(path)
    assert "well.stations" in str(info.value)
