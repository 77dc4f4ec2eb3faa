"""The figure of ``drillwave check`` (CheckResult.plot) and the base Result.plot.

Source of the expected numbers: the grid the check places the string on
(:func:`drillwave.model.build_model`, the same builder the check uses), its node MDs, positions
and inclinations, and the case files: horizontal-aot's string is 9436 ft as written, lengthened
at the top to reach the 10300 ft bit depth; below its drill pipe come 270 ft of HWDP, a 10 ft
AOT, an 8 ft shock sub, 90 ft of NMDC, 30 ft of MWD and a 28 ft motor on an 8.5 in PDC bit
(src/drillwave/data/cases/horizontal-aot.yaml). Lengths are shown with 1 ft = 0.3048 m and
1 in = 0.0254 m exactly; tolerance 1e-12 relative (the factor comes through pint).
"""

from __future__ import annotations

import dataclasses

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import drillwave as dw  # noqa: E402
from drillwave.analysis.check import check  # noqa: E402
from drillwave.model import build_model  # noqa: E402
from drillwave.plot.check import (  # noqa: E402
    bha_components,
    closure_azimuth_deg,
    component_label,
    plot_check,
    vertical_section_m,
)

UNITS = ("si", "oilfield")
LENGTH = {"si": 1.0, "oilfield": 0.3048}
"""Metres per displayed length unit (m, ft)."""
LENGTH_NAME = {"si": "m", "oilfield": "ft"}
DIAMETER = {"si": 0.001, "oilfield": 0.0254}
"""Metres per displayed diameter unit (mm, in)."""
DIAMETER_NAME = {"si": "mm", "oilfield": "in"}
RTOL = 1e-12


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def horizontal_check():
    return check("horizontal-aot")


@pytest.fixture(scope="module")
def horizontal_grid():
    return build_model(dw.load_case("horizontal-aot")).grid


def _close(actual, expected):
    np.testing.assert_allclose(np.asarray(actual, dtype=float), expected, rtol=RTOL, atol=1e-9)


def _x_extent(span) -> tuple[float, float]:
    """MD extent of an ``axvspan`` patch (a Rectangle, or a Polygon in older matplotlib)."""
    if hasattr(span, "get_width"):
        return span.get_x(), span.get_x() + span.get_width()
    xs = np.asarray(span.get_xy())[:, 0]
    return xs.min(), xs.max()


def _section(grid) -> tuple[float, np.ndarray]:
    """Closure azimuth of the bit [deg] and the nodes' vertical section on it [m]."""
    az = np.degrees(np.arctan2(grid.east_m[-1], grid.north_m[-1])) % 360.0
    return az, grid.north_m * np.cos(np.radians(az)) + grid.east_m * np.sin(np.radians(az))


def test_check_result_keeps_the_well_path_of_its_grid(horizontal_check, horizontal_grid):
    r, grid = horizontal_check, horizontal_grid
    np.testing.assert_array_equal(r.node_md_m, grid.node_md_m)
    np.testing.assert_array_equal(r.node_tvd_m, grid.tvd_m)
    np.testing.assert_array_equal(r.node_north_m, grid.north_m)
    np.testing.assert_array_equal(r.node_east_m, grid.east_m)
    _close(r.node_inclination_deg, np.degrees(grid.inclination_rad))
    # the JSON is what it was: no well path in it
    assert "node_md_m" not in r.to_json() and set(r.to_dataframe().columns) >= {"md_top_m"}


@pytest.mark.parametrize("units", UNITS)
def test_check_figure_draws_the_placed_string(horizontal_check, horizontal_grid, units):
    r, grid = horizontal_check, horizontal_grid
    lu, scale = LENGTH_NAME[units], LENGTH[units]
    fig = r.plot(units=units)
    path, along, bha = fig.axes

    # 1. well path: one line per component of non-zero length (string order), the bit marker
    az, section = _section(grid)
    placed = [c for c in grid.components if c.md_bottom_m > c.md_top_m]
    assert len(path.lines) == len(placed) + 1
    for line, c in zip(path.lines, placed, strict=False):
        nodes = slice(c.first_element, c.last_element + 1)
        _close(line.get_xdata(), section[nodes] / scale)
        _close(line.get_ydata(), grid.tvd_m[nodes] / scale)
    bit = path.lines[-1]
    _close(bit.get_xdata(), [section[-1] / scale])
    _close(bit.get_ydata(), [grid.tvd_m[-1] / scale])
    assert path.get_xlabel() == f"vertical section on {az:.1f}° [{lu}]"
    assert path.get_ylabel() == f"TVD [{lu}]" and path.yaxis_inverted()
    legend = [t.get_text() for t in path.get_legend().get_texts()]
    expected = []
    for c in r.components:
        od = c["od_m"] / DIAMETER[units]
        expected.append(f"{c['kind']} {c['name']}: OD {od:g} {DIAMETER_NAME[units]}")
    assert legend == expected
    if units == "oilfield":
        assert "collar NMDC: OD 6.5 in" in legend and "bit PDC: OD 8.5 in" in legend

    # 2. inclination against MD, one shaded span per component of non-zero length, the bit
    (inclination, bit_line) = along.lines
    _close(inclination.get_xdata(), grid.node_md_m / scale)
    _close(inclination.get_ydata(), np.degrees(grid.inclination_rad))
    spans = along.patches
    assert len(spans) == len(placed)
    for span, c in zip(spans, placed, strict=True):
        _close(_x_extent(span), [c.md_top_m / scale, c.md_bottom_m / scale])
    _close(bit_line.get_xdata(), [grid.bit_depth_m / scale] * 2)
    assert along.get_xlabel() == f"MD [{lu}]" and along.get_ylabel() == "inclination [deg]"

    # 3. the BHA below the last drill pipe, one text per component at its mid MD
    names = [t.get_text() for t in bha.texts]
    assert names == [f"{c['kind']} {c['name']}" for c in r.components[1:]]
    mids = [0.5 * (c["md_top_m"] + c["md_bottom_m"]) / scale for c in r.components[1:]]
    _close([t.get_position()[1] for t in bha.texts], mids)
    (face,) = bha.lines  # the bit's face, its OD wide
    _close(face.get_ydata(), [grid.bit_depth_m / scale] * 2)
    _close(face.get_xdata(), np.array([-0.5, 0.5]) * 0.2159 / DIAMETER[units])
    assert bha.get_ylabel() == f"MD [{lu}]" and bha.yaxis_inverted()
    assert bha.get_xlabel() == f"radius [{DIAMETER_NAME[units]}]"


def test_check_figure_shows_the_component_mds_in_ft(horizontal_check):
    # horizontal-aot is an oilfield case: plot() draws in ft. The bit at 10300 ft; the BHA
    # above it: motor 28 ft, MWD 30 ft, NMDC 90 ft, shock sub 8 ft, AOT 10 ft, HWDP 270 ft, so
    # the HWDP spans 9864–10134 ft and the drill pipe 0–9864 ft (lengthened by 864 ft).
    fig = horizontal_check.plot()
    _, along, bha = fig.axes
    tops, bottoms = zip(*(_x_extent(span) for span in along.patches), strict=True)
    _close(tops, [0.0, 9864.0, 10134.0, 10144.0, 10152.0, 10242.0, 10272.0])
    _close(bottoms, [9864.0, 10134.0, 10144.0, 10152.0, 10242.0, 10272.0, 10300.0])
    assert along.get_xlabel() == "MD [ft]" and along.get_xlim() == pytest.approx((0, 10300))
    assert fig.get_suptitle() == "horizontal-aot: String as placed, bit at 10300 ft"
    assert bha.texts[0].get_text() == "hwdp HWDP"
    assert bha.texts[0].get_position()[1] == pytest.approx((9864.0 + 10134.0) / 2, rel=RTOL)


def test_check_figure_of_a_vertical_well():
    r = check("vibounce")
    fig = r.plot(units="oilfield")
    path, _, bha = fig.axes
    assert path.get_xlabel() == "vertical section on 0.0° [ft]"
    for line in path.lines:
        _close(line.get_xdata(), np.zeros(len(line.get_xdata())))
    _close(path.lines[-1].get_ydata(), [r.bit_depth_m / 0.3048])
    # below the second drill pipe: HWDP, upper collar, shock sub, lower collar, bit
    assert [t.get_text() for t in bha.texts] == [
        "hwdp HWDP",
        "collar DC upper",
        "shock_sub shock sub",
        "collar DC lower",
        "bit tricone",
    ]


def test_check_figure_on_given_axes_and_errors(horizontal_check):
    fig, panels = plt.subplots(1, 3)
    assert plot_check(horizontal_check, ax=panels, units="oilfield") is fig
    assert horizontal_check.plot(ax=panels) is fig
    with pytest.raises(dw.InputError):
        plot_check(horizontal_check, ax=panels[:2])
    with pytest.raises(dw.InputError):
        horizontal_check.plot(units="imperial")
    bare = dataclasses.replace(horizontal_check, node_md_m=None)
    with pytest.raises(dw.InputError) as info:
        bare.plot()
    assert "no well path" in str(info.value)


def test_check_figure_helpers():
    assert closure_azimuth_deg([0.0, 0.0], [0.0, 0.0]) == 0.0
    assert closure_azimuth_deg([0.0, -1.0], [0.0, -1.0]) == pytest.approx(225.0, rel=RTOL)
    _close(vertical_section_m([1.0, 1.0, 4.0], [2.0, 6.0, 6.0], 90.0), [0.0, 4.0, 4.0])
    c = {"kind": "collar", "name": "DC", "od_m": 0.1651}
    assert component_label(c, "oilfield") == "collar DC: OD 6.5 in"
    assert component_label(c, "si") == "collar DC: OD 165.1 mm"
    kinds = [{"kind": k} for k in ("drill_pipe", "hwdp", "drill_pipe", "collar", "bit")]
    assert bha_components(kinds) == [3, 4]
    assert bha_components([{"kind": "collar"}, {"kind": "bit"}]) == [0, 1]
    assert bha_components([{"kind": "drill_pipe"}]) == []


def _result_class(name: str) -> type:
    """A subclass of :class:`drillwave.Result` by name (wherever the package defines it)."""
    found, todo = {}, [dw.Result]
    while todo:
        cls = todo.pop()
        for sub in cls.__subclasses__():
            found[sub.__name__] = sub
            todo.append(sub)
    return found[name]


def test_a_result_without_a_figure_says_so(tmp_path):
    report_result = _result_class("ReportResult")
    demo_result = _result_class("DemoResult")
    for result in (
        dw.demo_cases(),
        report_result(case="vibounce", folder=str(tmp_path), analyses=()),
        demo_result(folder=str(tmp_path), reports=()),
    ):
        with pytest.raises(dw.InputError) as info:
            result.plot()
        assert info.value.message.startswith(f"{type(result).__name__} has no figure")
        assert info.value.parameter == "plot"
    with pytest.raises(dw.InputError, match="CaseNames has no figure"):
        dw.demo_cases().plot(units="oilfield")
