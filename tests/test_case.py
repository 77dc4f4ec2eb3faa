"""Case files: loading, unit handling and the errors that name file, field and rule.

Expected SI values follow from the exact unit definitions (1 in = 0.0254 m, 1 ft = 0.3048 m,
1 lb = 0.45359237 kg); Table values from Shor (2016) Tables 4.1-4.2.
"""

import pytest

from drillwave.case import case_from_mapping, embedded_case_names, load_case
from drillwave.errors import InputError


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
        (
            lambda d: d.update(grid={"element_length": "1 cm"}),
            "grid.element_length",
            "must be >= 0.1",
        ),
        (lambda d: d["fluid"].update(density="40 ppg"), "fluid.density", "must be <= 3000"),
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
