"""The grid builder: lengths, masses, materials and placement along the well.

References: exact geometry (π/4 (OD² − ID²), π/32 (OD⁴ − ID⁴)), mass conservation (the
string's total mass does not depend on how it is cut into elements) and the documented rule
that drill pipe is added or removed at the top for another bit depth.
"""

import math

import numpy as np
import pytest

from drillwave.case import case_from_mapping
from drillwave.errors import InputError
from drillwave.string.builder import build_grid, grids_for_depths

FT = 0.3048
IN = 0.0254


def case(**overrides):
    data = {
        "units": "oilfield",
        "well": {
            "plan": {
                "type": "build_and_hold",
                "kickoff_md": 2000,
                "build_rate": 3,
                "hold_inclination": 60,
                "total_depth": 12000,
            },
            "hole_diameter": 8.5,
            "casing_shoe_md": 3000,
            "casing_id": 8.835,
        },
        "string": [
            {
                "kind": "drill_pipe",
                "length": 9000,
                "od": 5,
                "id": 4.276,
                "joint_length": 31,
                "tool_joint": {"od": 6.625, "id": 3.25, "length": 1.5},
            },
            {
                "kind": "hwdp",
                "length": 270,
                "od": 5,
                "id": 3,
                "weight": 49.3,
                "material": {"youngs_modulus": "30e6 psi", "loss_factor": 0.05},
            },
            {"kind": "collar", "length": 300, "od": 6.5, "id": 2.875},
            {"kind": "shock_sub", "length": 7, "od": 8, "id": 3, "axial_stiffness": 7.5e4},
            {"kind": "stabilizer", "length": 5, "od": 6.5, "id": 2.875, "blade_od": 8.4},
            {"kind": "bit", "od": 8.5, "axial_stiffness": 2.85e6},
        ],
        "friction": {"cased": 0.2, "open_hole": 0.3},
        "fluid": {"density": "10 ppg"},
    }
    data.update(overrides)
    return case_from_mapping(data, source="grid.yaml")


def test_lengths_nodes_and_element_size():
    c = case()
    grid = build_grid(c)
    assert grid.node_md_m[0] == 0.0
    assert grid.node_md_m[-1] == pytest.approx(c.string_length_m, rel=1e-12)
    assert np.all(np.diff(grid.node_md_m) > 0)
    assert grid.length_m.max() <= c.grid.element_length + 1e-12  # 30 ft default
    assert np.sum(grid.length_m) == pytest.approx(grid.bit_depth_m, rel=1e-12)


def test_geometry_and_material_overrides():
    grid = build_grid(case())
    dp = grid.elements_of("drill_pipe")
    od, id_ = 5 * IN, 4.276 * IN
    assert grid.area_m2[dp] == pytest.approx(math.pi / 4 * (od**2 - id_**2), rel=1e-12)
    assert grid.polar_moment_m4[dp] == pytest.approx(math.pi / 32 * (od**4 - id_**4), rel=1e-12)
    hw = grid.elements_of("hwdp")
    assert grid.youngs_modulus_pa[hw] == pytest.approx(30e6 * 6894.757293168, rel=1e-12)
    assert grid.loss_factor[hw] == pytest.approx(0.05)
    assert grid.youngs_modulus_pa[dp] == pytest.approx(207e9)
    assert grid.mass_per_length_kg_m[hw] == pytest.approx(49.3 * 0.45359237 / FT, rel=1e-12)
    stab = grid.elements_of("stabilizer")
    assert grid.contact_od_m[stab] == pytest.approx(8.4 * IN)
    assert grid.contact_od_m[dp] == pytest.approx(6.625 * IN)  # tool-joint OD touches the wall
    ss = grid.elements_of("shock_sub")
    assert ss.size == 1 and grid.axial_spring_n_per_m[ss[0]] > 0
    assert np.all(grid.axial_spring_n_per_m[dp] == 0)


def test_tool_joint_mass_is_conserved_when_split_into_elements():
    c = case()
    smeared = build_grid(c)
    split = build_grid(c, tool_joints_as_elements=True)
    assert split.n_elements > smeared.n_elements
    m_smeared = np.sum(smeared.mass_per_length_kg_m * smeared.length_m)
    m_split = np.sum(split.mass_per_length_kg_m * split.length_m)
    assert m_split == pytest.approx(m_smeared, rel=1e-10)
    # Tool-joint elements are 1.5 ft long with the tool-joint OD.
    tj = np.isclose(split.length_m, 1.5 * FT)
    assert np.all(np.isclose(split.od_m[tj], 6.625 * IN))


def test_rotary_inertia_is_consistent_with_mass():
    grid = build_grid(case())
    ratio = grid.rotary_inertia_per_length_kg_m / grid.mass_per_length_kg_m
    assert ratio == pytest.approx(grid.polar_moment_m4 / grid.area_m2, rel=1e-12)


def test_deeper_bit_adds_drill_pipe_at_the_top():
    c = case()
    shallow, deep = grids_for_depths(c, [8000 * FT, 11000 * FT])
    for grid in (shallow, deep):
        bha = [p for p in grid.components if p.kind != "drill_pipe"]
        # The BHA keeps its length and sits at the bottom.
        assert bha[-1].md_bottom_m == pytest.approx(grid.bit_depth_m)
        assert sum(p.length_m for p in bha) == pytest.approx((270 + 300 + 7 + 5) * FT)
    assert deep.components[0].length_m - shallow.components[0].length_m == pytest.approx(3000 * FT)


def test_well_path_and_casing_along_the_grid():
    grid = build_grid(case())
    assert math.degrees(grid.inclination_rad[-1]) == pytest.approx(60.0, abs=1e-9)
    assert grid.inclination_rad[grid.node_md_m < 2000 * FT].max() == 0.0
    mid = grid.element_md_m
    assert np.all(grid.cased == (mid < 3000 * FT))
    assert np.all(grid.hole_diameter_m[grid.cased] == pytest.approx(8.835 * IN))
    # Dogleg per element: 3 deg/100 ft in the build, zero in the hold.
    build = (grid.node_md_m[:-1] > 2000 * FT) & (grid.node_md_m[1:] < 3900 * FT)
    rate = grid.dogleg_rad[build] / grid.length_m[build]
    assert rate == pytest.approx(math.radians(3) / (100 * FT), rel=1e-6)


@pytest.mark.parametrize(
    ("depth_ft", "message"),
    [(400, "components below the top drill pipe"), (13000, "beyond the well path")],
)
def test_unreachable_bit_depth(depth_ft, message):
    with pytest.raises(InputError, match=message) as info:
        build_grid(case(), depth_ft * FT)
    assert info.value.where == "operation.bit_depth"


def test_top_component_must_be_drill_pipe_to_adjust():
    c = case(
        string=[
            {"kind": "collar", "length": 300, "od": 6.5, "id": 2.875},
            {"kind": "bit", "od": 8.5},
        ]
    )
    with pytest.raises(InputError, match="not drill_pipe"):
        build_grid(c, 1000 * FT)


def test_embedded_horizontal_case_reaches_the_lateral(horizontal_aot_grid):
    grid = horizontal_aot_grid
    assert math.degrees(grid.inclination_rad[-1]) == pytest.approx(90.0, abs=1e-6)
    assert grid.bit_depth_m == pytest.approx(10300 * FT)


def test_lumped_items_at_their_nodes(horizontal_aot_case):
    # A concentrated mass and inertia at a component's lower end, the AOT source at the AOT's
    # lower end (above its shock sub) and the bit-rock spring at the bit node.
    c = horizontal_aot_case
    data = c.model_dump(exclude={"source", "base_dir"})
    data["string"][5]["lumped_mass"] = 500.0  # MWD, SI value in kg passed as a bare number
    data["units"] = "si"
    data["string"][5]["lumped_inertia"] = 2.0
    si = case_from_mapping(data, source="lumped.yaml")
    grid = build_grid(si)
    by_kind = {item.kind: item for item in grid.lumped}
    mwd = grid.components[5]
    assert by_kind["mass"].node == mwd.last_element
    assert grid.node_md_m[by_kind["mass"].node] == pytest.approx(mwd.md_bottom_m)
    assert by_kind["mass"].mass_kg == 500.0 and by_kind["mass"].inertia_kg_m2 == 2.0
    aot, shock = grid.components[2], grid.components[3]
    assert by_kind["aot_source"].node == aot.last_element == shock.first_element
    assert by_kind["bit_rock_spring"].node == grid.n_elements
    assert by_kind["bit_rock_spring"].axial_stiffness_n_per_m == pytest.approx(
        1.0e6 * 4.4482216152605 / IN
    )


def test_tool_joints_as_elements_keep_the_given_weight():
    # With a nominal weight and tool joints as their own elements, body and joint elements
    # take geometric masses scaled so that the component's mean mass per length is the
    # weight it was given (mass conservation, exact up to round-off).
    c = case()
    data = c.model_dump(exclude={"source", "base_dir"})
    data["units"] = "si"
    data["string"][0]["weight"] = 29.0  # kg/m, heavier than the geometry gives
    split = build_grid(case_from_mapping(data), tool_joints_as_elements=True)
    dp = split.elements_of("drill_pipe")
    mean = np.sum(split.mass_per_length_kg_m[dp] * split.length_m[dp]) / np.sum(split.length_m[dp])
    assert mean == pytest.approx(29.0, rel=1e-12)
    joints = dp[np.isclose(split.od_m[dp], 6.625 * IN)]
    assert joints.size > 0
    assert np.all(split.mass_per_length_kg_m[joints] > split.mass_per_length_kg_m[dp].min())


def test_component_wider_than_the_hole_is_refused():
    c = case()
    data = c.model_dump(exclude={"source", "base_dir"})
    data["units"] = "si"
    data["string"][2]["od"] = 0.30  # a 11.8 in collar in an 8.5 in hole
    with pytest.raises(InputError, match="does not fit the hole") as info:
        build_grid(case_from_mapping(data, source="wide.yaml"))
    assert info.value.where == "string[2]"


def test_well_path_must_start_at_the_surface():
    """Refused when the case is loaded (the placement rules run at load, so every verb refuses
    it before any work), with the same message and place build_grid gives."""
    with pytest.raises(InputError, match="must start at the surface") as info:
        case(well={"stations": [[100, 0, 0], [12000, 0, 0]], "hole_diameter": 8.5})
    assert info.value.where == "well.stations"
