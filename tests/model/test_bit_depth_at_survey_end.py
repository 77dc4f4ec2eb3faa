"""A bit depth exactly at the end of the well path is accepted, whatever route its metres took.

The end MD of an oilfield survey (10300 ft) and a bit depth of 10300 ft reach metres by
different float routes (a survey file's depth factor, a case quantity, a caller's own
``10300 * 0.3048`` or ``10300 / 3.28084...``); they may differ by an ulp or two. Depths beyond
the last MD by at most ``drillwave.units.MD_TOLERANCE`` (1e-9) relative are the last MD; more
is refused. Reference: the exact definition 1 ft = 0.3048 m (NIST SP 811).
"""

import math
import textwrap

import numpy as np
import pytest

import drillwave as dw
from drillwave.errors import InputError
from drillwave.string.builder import build_grid, well_survey
from drillwave.units import MD_TOLERANCE

TD_FT = 10300
END_M = 3139.44  # 10300 ft


def oilfield_case(tmp_path, well: str):
    text = textwrap.dedent(
        """\
        name: td at the survey end
        units: oilfield
        well: {well}
        string:
          - {{kind: drill_pipe, length: 9000 ft, od: 5 in, id: 4.276 in, weight: 19.5 lb/ft}}
          - {{kind: hwdp, length: 1000 ft, od: 5 in, id: 3 in, weight: 49.3 lb/ft}}
          - {{kind: collar, length: 300 ft, od: 6.5 in, id: 2.8125 in}}
          - {{kind: bit, od: 8.5 in}}
        fluid: {{density: 10 ppg}}
        friction: {{cased: 0.2, open_hole: 0.3}}
        operation: {{bit_depth: 10300 ft}}
        """
    ).format(well=well)
    path = tmp_path / "td.yaml"
    path.write_text(text)
    return dw.load_case(path)


def survey_file(tmp_path) -> str:
    rows = ["MD (ft),Inclination (deg),Azimuth (deg)"]
    rows += [f"{md},{min(md / 100.0, 30.0) if md > 4000 else 0},45" for md in range(0, 10301, 100)]
    (tmp_path / "survey-ft.csv").write_text("\n".join(rows) + "\n")
    return "survey-ft.csv"


WELLS = {
    "survey file in ft": lambda tmp: f"{{survey: {survey_file(tmp)}, hole_diameter: 8.5}}",
    "stations in ft": lambda tmp: (
        "{stations: [[0, 0, 0], [4000, 0, 0], [10300, 40, 45]], hole_diameter: 8.5}"
    ),
    "vertical plan": lambda tmp: (
        "{plan: {type: vertical, total_depth: 10300 ft}, hole_diameter: 8.5}"
    ),
}

ROUTES = {
    "times 0.3048": TD_FT * 0.3048,
    "over 3.28084": TD_FT / 3.280839895013123,
    "times 12 x 0.0254": TD_FT * 12 * 0.0254,
}


@pytest.mark.parametrize("well", WELLS)
def test_the_case_bit_depth_at_the_survey_end(tmp_path, well):
    case = oilfield_case(tmp_path, WELLS[well](tmp_path))
    end = float(well_survey(case).md_m[-1])
    assert end == pytest.approx(END_M, rel=1e-15)
    assert case.bit_depth_m == END_M
    result = dw.torque_drag(case)
    assert result.to_json()["md_m"][-1] == end


@pytest.mark.parametrize("route", ROUTES)
@pytest.mark.parametrize("well", WELLS)
def test_the_api_bit_depth_at_the_survey_end_by_any_route(tmp_path, well, route):
    case = oilfield_case(tmp_path, WELLS[well](tmp_path))
    end = float(well_survey(case).md_m[-1])
    depth = ROUTES[route]
    one_ulp_beyond = float(np.nextafter(end, math.inf))
    for bit_depth_m in (depth, one_ulp_beyond, end * (1 + 0.5 * MD_TOLERANCE)):
        grid = build_grid(case, bit_depth_m=bit_depth_m)
        assert grid.node_md_m[-1] == end  # taken as the end of the well path
        dw.torque_drag(case, bit_depth_m=bit_depth_m)
    broom = dw.broomstick(case, bit_depths_m=[END_M - 100.0, depth, one_ulp_beyond])
    assert len(broom.to_json()["bit_depth_m"]) == 3


def test_a_bit_depth_beyond_round_off_is_refused(tmp_path):
    case = oilfield_case(tmp_path, WELLS["stations in ft"](tmp_path))
    beyond = END_M * (1 + 10 * MD_TOLERANCE)  # 31 µm beyond the end
    with pytest.raises(InputError, match="beyond the well path") as info:
        dw.torque_drag(case, bit_depth_m=beyond)
    assert info.value.parameter == "bit_depth_m"
    with pytest.raises(InputError, match="beyond the well path"):
        dw.broomstick(case, bit_depths_m=[END_M - 100.0, beyond])
    with pytest.raises(InputError, match="beyond the well path") as info:
        build_grid(case, bit_depth_m=beyond)
    assert info.value.where == "operation.bit_depth"
