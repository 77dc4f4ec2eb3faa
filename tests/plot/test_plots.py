"""The figures of drillwave.plot: what they draw, in which units, on which axes.

Source of the expected numbers: each figure draws a result's SI arrays converted to the asked
unit system with the exact definitions 1 ft = 0.3048 m, 1 in = 0.0254 m, 1 lbf =
4.4482216152605 N (so 1 klbf = 4448.2216152605 N, 1 ft·lbf = 1.3558179483314004 N·m), kN =
1000 N, mm = 0.001 m. Tolerance: 1e-12 relative (the converted factor comes through pint, so
it may differ from the literal division in the last bits).
"""

from __future__ import annotations

import dataclasses

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from drillwave.analysis.aot import aot, aot_benefit, aot_response  # noqa: E402
from drillwave.analysis.attenuation import attenuation, recorder  # noqa: E402
from drillwave.analysis.bounce import bounce  # noqa: E402
from drillwave.analysis.modes import modes  # noqa: E402
from drillwave.analysis.spectra import formation_spectra, spectra  # noqa: E402
from drillwave.analysis.torque_drag import broomstick, torque_drag  # noqa: E402
from drillwave.case import load_case  # noqa: E402
from drillwave.errors import InputError  # noqa: E402
from drillwave.frequency.solve import Source, solve  # noqa: E402
from drillwave.mechanics.damping import DampingModel, damping_breakdown  # noqa: E402
from drillwave.model import build_model  # noqa: E402
from drillwave.plot import axes as pax  # noqa: E402
from drillwave.plot.aot import plot_aot_benefit, plot_aot_placement, plot_aot_response  # noqa: E402
from drillwave.plot.attenuation import plot_attenuation, plot_recorder  # noqa: E402
from drillwave.plot.bounce import plot_bounce  # noqa: E402
from drillwave.plot.damping import plot_damping  # noqa: E402
from drillwave.plot.frequency import plot_response  # noqa: E402
from drillwave.plot.modes import plot_modes  # noqa: E402
from drillwave.plot.spectra import plot_formation_spectra, plot_spectra  # noqa: E402
from drillwave.plot.survey import plot_survey  # noqa: E402
from drillwave.plot.torque_drag import plot_broomstick, plot_torque_drag  # noqa: E402
from drillwave.results import for_case  # noqa: E402
from drillwave.string.builder import build_grid, well_survey  # noqa: E402

UNITS = ("si", "oilfield")
LBF = 4.4482216152605
"""[N]"""
LENGTH = {"si": 1.0, "oilfield": 0.3048}
"""Metres per displayed length unit (m, ft)."""
LENGTH_NAME = {"si": "m", "oilfield": "ft"}
SMALL = {"si": 0.001, "oilfield": 0.0254}
"""Metres per displayed diameter / displacement unit (mm, in)."""
SMALL_NAME = {"si": "mm", "oilfield": "in"}
FORCE = {"si": 1000.0, "oilfield": 1000.0 * LBF}
"""Newtons per displayed force unit (kN, klbf)."""
FORCE_NAME = {"si": "kN", "oilfield": "klbf"}
TORQUE = {"si": 1.0, "oilfield": LBF * 0.3048}
"""N·m per displayed torque unit (N.m, ft-lbf)."""
RTOL = 1e-12


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


@pytest.fixture(scope="module")
def vibounce():
    return load_case("vibounce")


@pytest.fixture(scope="module")
def horizontal():
    return load_case("horizontal-aot")


def _close(actual, expected):
    np.testing.assert_allclose(np.asarray(actual, dtype=float), expected, rtol=RTOL)


def _given_axes():
    fig, ax = plt.subplots()
    return fig, ax


# ---------------------------------------------------------------------------- shared helpers


def test_axes_helpers():
    # The helpers every figure uses: unit check, scalar/array conversion, labels, axes.
    assert pax.check_units("oilfield") == "oilfield"
    with pytest.raises(InputError):
        pax.check_units("imperial")
    with pytest.raises(InputError):
        pax.unit_names("furlongs")
    assert pax.length_unit("si") == "m" and pax.length_unit("oilfield") == "ft"
    assert pax.unit_names("oilfield")["force_per_length"] == "lbf/ft"
    shown = pax.to_display(304.8, "length", "ft")
    assert isinstance(shown, float) and shown == pytest.approx(1000.0, rel=RTOL)
    _close(pax.to_display([0.3048, 0.6096], "length", "ft"), [1.0, 2.0])
    assert pax.axis_label("Measured depth", "ft") == "Measured depth [ft]"
    fig, ax = pax.figure_and_axes(None, figsize=(3, 2))
    assert fig.axes == [ax] and tuple(fig.get_size_inches()) == (3.0, 2.0)
    assert pax.figure_and_axes(ax) == (fig, ax)
    fig3, panels = pax.figure_and_panels(None, 3, "a, b, c")
    assert len(panels) == 3 and fig3.axes == panels
    assert pax.figure_and_panels(panels, 3, "a, b, c") == (fig3, panels)
    with pytest.raises(InputError):
        pax.figure_and_panels(panels[:2], 3, "a, b, c")
    pax.depth_downwards(ax)
    pax.depth_downwards(ax)  # once: a second call keeps it downwards
    assert ax.yaxis_inverted()


# ---------------------------------------------------------------------------- modes


@pytest.fixture(scope="module")
def modes_result(vibounce):
    return modes(vibounce, count=3)


@pytest.mark.parametrize("units", UNITS)
def test_modes_figure(modes_result, units):
    r = modes_result
    fig = plot_modes(r, units=units)
    (ax,) = fig.axes
    assert len(ax.lines) == 3 + 1  # one per mode and the zero line
    for line, shape in zip(ax.lines, r.mode_shapes, strict=False):
        _close(line.get_xdata(), shape)
        _close(line.get_ydata(), r.md_m / LENGTH[units])
    assert ax.get_ylabel() == f"MD [{LENGTH_NAME[units]}]"
    assert ax.get_xlabel() == "normalised axial displacement"
    assert ax.yaxis_inverted()
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    damped = r.damped_peak_of_modes()
    for i, label in enumerate(labels):
        expected = f"mode {i + 1}: {r.frequencies_hz[i]:.4g} Hz"
        if np.isfinite(damped[i]):
            expected += f", damped peak {damped[i]:.4g} Hz"
        assert label == expected
    title = ax.get_title()
    assert title.startswith(f"vibounce: Axial modes, top {r.top}, bit {r.bit}, bit at ")
    # the damping with its value, in lbf·s/ft² in an oilfield figure (no SI there):
    # 50 N·s/m² × 0.3048² m²/ft² / 4.448 N/lbf = 1.04 lbf·s/ft²
    level = {"si": "50 N·s/m²", "oilfield": "1.04 lbf·s/ft²"}[units]
    assert f"damping: constant {level}" in title
    shown = np.isfinite(damped)
    assert ("damped peaks at the bit (dots)" in title) == bool(np.any(shown))
    assert ("no damped peak of these modes at the bit" in title) == (not np.any(shown))
    critical = 60.0 * r.frequencies_hz / 3  # vibounce: a tricone (3 lobes), no motor
    assert "critical surface speeds (3 lobes): " + ", ".join(f"{v:.0f}" for v in critical) in (
        title.replace("\n", " ")
    )


def test_modes_on_given_axes_and_case_units(modes_result):
    fig, ax = _given_axes()
    assert plot_modes(modes_result, ax=ax) is fig
    # a dot at the driving point for each mode with a damped peak
    dots = int(np.isfinite(modes_result.damped_peak_of_modes()).sum())
    assert len(ax.lines) == 4 + dots
    # the result's plot() resolves units=None to the case's unit system
    oil = dataclasses.replace(modes_result, case_units="oilfield")
    assert oil.plot().axes[0].get_ylabel() == "MD [ft]"
    assert oil.plot(units="si").axes[0].get_ylabel() == "MD [m]"
    with pytest.raises(InputError):
        modes_result.plot(units="imperial")


# ---------------------------------------------------------------------------- bounce


@pytest.fixture(scope="module")
def bounce_result(vibounce):
    return bounce(vibounce, levels=[25.0, 100.0], n_rpm=20)


@pytest.mark.parametrize("units", UNITS)
def test_bounce_figure(bounce_result, units):
    r = bounce_result
    fig = plot_bounce(r, units=units)
    (ax,) = fig.axes
    assert len(ax.lines) == 2 + 1  # two curves and the threshold
    for line, row in zip(ax.lines, r.phase_deg, strict=False):
        _close(line.get_xdata(), r.rpm)
        _close(line.get_ydata(), row)
    assert ax.get_xlabel() == "surface rotary speed [rpm]"
    text = ax.get_legend().get_texts()[0].get_text()
    if units == "si":
        assert text == f"C = {r.damping_levels_n_s_per_m2[0]:.3g} N·s/m²"
    else:  # N·s/m² → lbf·s/ft²: × 0.3048² / 4.4482216152605
        shown = r.damping_levels_n_s_per_m2[0] * 0.3048**2 / LBF
        assert text == f"C = {shown:.3g} lbf·s/ft²"
    fig2, ax2 = _given_axes()
    assert plot_bounce(r, ax=ax2, units=units) is fig2


@pytest.mark.parametrize("units", UNITS)
def test_bounce_collar_legend_in_the_display_units(vibounce, units):
    # 30 ft and 90 ft of collar below the shock sub (9.144 m, 27.432 m): the legend in ft
    # for oilfield, short (no float noise); the JSON keys stay the SI labels.
    r = bounce(vibounce, n_rpm=5, shock_sub_collar_lengths_m=[30 * 0.3048, 90 * 0.3048])
    texts = [t.get_text() for t in r.plot(units=units).axes[0].get_legend().get_texts()]
    if units == "oilfield":
        assert texts[:2] == ["30 ft collar below shock sub", "90 ft collar below shock sub"]
    else:
        assert texts[:2] == ["9.144 m collar below shock sub", "27.432 m collar below shock sub"]
    assert list(r.to_json()["phase_deg"]) == [
        "9.144 m collar below shock sub",
        "27.43 m collar below shock sub",
    ]


# ---------------------------------------------------------------------------- spectra


@pytest.fixture(scope="module")
def spectra_result(vibounce):
    return spectra(
        vibounce,
        bit_depths_m=[2000.0, 2586.0],
        frequency_hz=np.arange(1.0, 5.0, 0.5),
        natural_frequency_count=2,
    )


@pytest.mark.parametrize("units", UNITS)
def test_spectra_map(spectra_result, units):
    r = spectra_result
    fig = plot_spectra(r, units=units)
    assert len(fig.axes) == 2  # the map and its colour bar
    ax = fig.axes[0]
    depth = r.bit_depth_m / LENGTH[units]
    (mesh,) = ax.collections
    # shown in the units of the colour bar: SI, or (ft/s^2)/lbf = (m/s^2)/N × 4.448.../0.3048
    scale = {"si": 1.0, "oilfield": LBF / 0.3048}[units]
    np.testing.assert_allclose(
        np.ma.filled(mesh.get_array(), np.nan), r.magnitude * scale, rtol=RTOL
    )
    y_edges = mesh.get_coordinates()[:, 0, 1]
    _close(0.5 * (y_edges[:-1] + y_edges[1:]), depth)  # cells centred on the bit depths
    assert len(ax.lines) == 2  # natural-frequency dots, one line per depth
    for line, d, f in zip(ax.lines, depth, r.natural_frequencies_hz, strict=True):
        _close(line.get_xdata(), f)
        _close(line.get_ydata(), np.full(np.shape(f), d))
    assert ax.get_ylabel() == f"bit depth [{LENGTH_NAME[units]}]"
    assert ax.get_xlabel() == "frequency [Hz]"
    assert ax.yaxis_inverted()
    # a unit force at the bit: the colour bar says the map is per unit force
    unit = {"si": "m/s^2 per N", "oilfield": "ft/s^2 per lbf"}[units]
    assert fig.axes[1].get_ylabel() == f"|acceleration| per unit force at the bit [{unit}]"
    level = {"si": "50 N·s/m²", "oilfield": "1.04 lbf·s/ft²"}[units]  # as in the modes figure
    assert ax.get_title() == (
        f"vibounce: axial acceleration at the bit\ntop rig, bit rock; damping: constant {level}"
    )


def test_spectra_single_depth_is_a_curve(vibounce):
    r = spectra(vibounce, bit_depths_m=[2586.0], frequency_hz=[1.0, 2.0, 3.0])
    fig, ax = _given_axes()
    assert plot_spectra(r, ax=ax, units="oilfield") is fig
    (line,) = ax.lines
    _close(line.get_xdata(), r.frequency_hz)
    _close(line.get_ydata(), r.magnitude[0] * LBF / 0.3048)  # in (ft/s^2)/lbf
    # the curve is the magnitude (not "bit depth"); the bit depth (2586 m = 8484.25 ft) goes
    # to the title
    assert ax.get_yscale() == "log"
    assert ax.get_ylabel() == "|acceleration| per unit force at the bit [ft/s^2 per lbf]"
    assert ax.get_title() == (
        "vibounce: axial acceleration at the bit, bit at 8484.25 ft\n"
        "top rig, bit rock; damping: constant 1.04 lbf·s/ft²"  # oilfield figure
    )


# Sensor places as the command line gives them for vibounce (oilfield): --sensor-from-bit 100
# (30.48 m), --sensor-md 7000 (2133.6 m); the figure shows them in ft, the JSON keeps SI.
SENSORS = {
    "from_bit": (
        {"sensor_from_bit_m": 100 * 0.3048},
        "100 ft above the bit",
        "30.48 m above the bit",
    ),
    "md": ({"sensor": 7000 * 0.3048}, "MD 7000 ft", "MD 2133.6 m"),
    "surface": ({"sensor": "surface"}, "the surface", "the surface"),
}


@pytest.mark.parametrize("where", list(SENSORS))
def test_spectra_titles_show_the_sensor_in_the_display_units(vibounce, where):
    kwargs, in_ft, in_m = SENSORS[where]
    f = [1.0, 2.0]
    r = spectra(vibounce, bit_depths_m=[2200.0, 2500.0], frequency_hz=f, **kwargs)
    first = r.plot().axes[0].get_title().splitlines()[0]
    assert first == f"vibounce: axial acceleration at {in_ft}"  # case: oilfield
    first = r.plot(units="si").axes[0].get_title().splitlines()[0]
    assert first == f"vibounce: axial acceleration at {in_m}"
    assert r.to_json()["sensor"] == in_m.removeprefix("the ")  # JSON: SI, as it was
    formations = formation_spectra(vibounce, frequency_hz=f, **kwargs)
    title = formations.plot().axes[0].get_title()
    assert title == (
        f"vibounce: axial acceleration at {in_ft}, bit at 8487.2 ft\n"
        "top rig, bit rock; damping: constant 1.04 lbf·s/ft²"  # oilfield figure
    )
    assert formations.to_json()["sensor"] == in_m.removeprefix("the ")


@pytest.mark.parametrize("units", UNITS)
def test_formation_spectra_figure(vibounce, units):
    r = formation_spectra(vibounce, frequency_hz=[1.0, 2.0, 3.0])
    fig = plot_formation_spectra(r, units=units)
    (ax,) = fig.axes
    assert len(ax.lines) == len(r.magnitude)
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    for line, text, (label, mag) in zip(ax.lines, texts, r.magnitude.items(), strict=True):
        _close(line.get_xdata(), r.frequency_hz)
        # in the label's unit: (ft/s^2)/lbf = (m/s^2)/N × 4.448.../0.3048 in an oilfield one
        _close(line.get_ydata(), mag * {"si": 1.0, "oilfield": LBF / 0.3048}[units])
        k = r.stiffness_n_per_m[label]
        if units == "oilfield":  # N/m → lbf/in: × 0.0254 / 4.4482216152605
            assert text == f"{label} ({k * 0.0254 / LBF:.3g} lbf/in)"
        else:
            assert text == f"{label} ({k:.3g} N/m)"
    assert ax.get_yscale() == "log"
    fig2, ax2 = _given_axes()
    assert plot_formation_spectra(r, ax=ax2) is fig2


# ---------------------------------------------------------------------------- AOT


@pytest.fixture(scope="module")
def response_result(horizontal):
    return aot_response(horizontal)


@pytest.mark.parametrize("units", UNITS)
def test_aot_response_figure(response_result, units):
    r = response_result
    fig = plot_aot_response(r, units=units)
    assert len(fig.axes) == 5 + 1  # five panels and the 3-D well-path inset
    assert fig.axes[5].name == "3d"
    disp, force, size, normal, inc = fig.axes[:5]
    md = r.md_m / LENGTH[units]
    emd = r.element_md_m / LENGTH[units]
    _close(disp.lines[0].get_xdata(), r.displacement_m / SMALL[units])
    _close(disp.lines[0].get_ydata(), md)
    _close(force.lines[0].get_xdata(), r.element_force_n / FORCE[units])
    _close(force.lines[0].get_ydata(), emd)
    # the per-stand limit mu_s N' L_ref (N' = element normal force / element length)
    per_length = r.normal_force_n / r.element_length_m
    limit = r.static_friction * per_length * r.reference_length_m / FORCE[units]
    _close(force.lines[1].get_xdata(), limit)
    _close(normal.lines[0].get_xdata(), r.normal_force_n / FORCE[units])
    _close(inc.lines[0].get_xdata(), r.inclination_deg)
    assert disp.get_ylabel() == f"MD [{LENGTH_NAME[units]}]"
    assert disp.get_xlabel() == f"|U| [{SMALL_NAME[units]}]"
    assert size.get_xlabel() == f"OD / ID [{SMALL_NAME[units]}]"
    assert normal.get_xlabel() == f"normal force per element [{FORCE_NAME[units]}]"
    assert force.get_xlabel().startswith(f"force [{FORCE_NAME[units]}]")
    # the AOT's MD is marked on every panel
    aot_md = r.aot_md_m[0] / LENGTH[units]
    for a in fig.axes[:5]:
        assert any(np.allclose(line.get_ydata(), aot_md, rtol=RTOL) for line in a.lines)
    assert disp.yaxis_inverted()


def test_aot_response_on_given_axes(response_result):
    fig, panels = plt.subplots(1, 5, sharey=True)
    assert plot_aot_response(response_result, ax=panels, units="oilfield") is fig
    assert len(fig.axes) == 5  # no inset on given axes
    with pytest.raises(InputError):
        plot_aot_response(response_result, ax=panels[:3])


@pytest.mark.parametrize("units", UNITS)
def test_aot_placement_figure(horizontal, units):
    home = sum(c.length for c in horizontal.string[3:])
    r = aot(
        horizontal, bit_depths_m=[3000.0, horizontal.bit_depth_m], aot_distances_m=[home, 600.0]
    )
    fig = plot_aot_placement(r, units=units)
    assert len(fig.axes) == 2  # the map and its colour bar
    ax = fig.axes[0]
    (best,) = ax.lines
    _close(best.get_xdata(), r.best_distance_m / LENGTH[units])
    _close(best.get_ydata(), r.bit_depth_m / LENGTH[units])
    (mesh,) = ax.collections
    np.testing.assert_allclose(mesh.get_array(), 100 * r.dynamic_fraction, rtol=RTOL)
    assert ax.get_xlabel() == f"AOT distance above the bit [{LENGTH_NAME[units]}]"
    assert ax.get_ylabel() == f"bit depth [{LENGTH_NAME[units]}]"
    assert ax.yaxis_inverted()
    fig2, ax2 = _given_axes()
    assert plot_aot_placement(r, ax=ax2, units=units) is fig2


@pytest.mark.parametrize("units", UNITS)
def test_aot_benefit_figure(horizontal, response_result, units):
    r = aot_benefit(horizontal, response=response_result)
    fig = plot_aot_benefit(r, units=units)
    (ax,) = fig.axes
    heights = [p.get_height() for p in ax.patches]
    expected = (
        np.array([r.wob_without_n, r.hookload_without_n, r.wob_with_n, r.hookload_with_n])
        / FORCE[units]
    )
    _close(heights, expected)
    assert ax.get_ylabel() == f"force [{FORCE_NAME[units]}]"
    assert [t.get_text() for t in ax.get_xticklabels()] == [
        "WOB (same slack-off)",
        "hookload (case WOB)",
    ]
    fig2, ax2 = _given_axes()
    assert plot_aot_benefit(r, ax=ax2, units=units) is fig2


# ---------------------------------------------------------------------------- attenuation


@pytest.mark.parametrize("units", UNITS)
def test_attenuation_figure(horizontal, units):
    r = attenuation(
        horizontal,
        upper_sensor_from_bit_m=300.0,
        lower_sensor_from_bit_m=60.0,
        bit_depths_m=[2500.0, 3000.0],
        friction_scales=(1.0, 4.0),
    )
    fig = plot_attenuation(r, units=units)
    (ax,) = fig.axes
    assert len(ax.lines) == 2
    for line, z in zip(ax.lines, r.attenuation.values(), strict=True):
        _close(line.get_xdata(), r.bit_depth_m / LENGTH[units])
        _close(line.get_ydata(), z)
    assert ax.get_xlabel() == f"bit depth [{LENGTH_NAME[units]}]"
    assert [t.get_text() for t in ax.get_legend().get_texts()] == list(r.attenuation)
    fig2, ax2 = _given_axes()
    assert plot_attenuation(r, ax=ax2, units=units) is fig2


@pytest.mark.parametrize("units", UNITS)
def test_recorder_figure(horizontal, units):
    r = recorder(horizontal, recorder_from_aot_m=100.0, bit_depths_m=[2500.0, 3000.0])
    fig = plot_recorder(r, units=units)
    (ax,) = fig.axes
    peak, rms = ax.lines
    _close(peak.get_xdata(), r.bit_depth_m / LENGTH[units])
    _close(peak.get_ydata(), r.acceleration_g)
    # the RMS of the harmonic response is the peak over sqrt(2)
    _close(rms.get_xdata(), r.bit_depth_m / LENGTH[units])
    _close(rms.get_ydata(), r.acceleration_g / np.sqrt(2.0))
    texts = [t.get_text() for t in ax.get_legend().get_texts()]
    assert texts == ["peak (amplitude)", "RMS = peak/√2 (harmonic)"]
    assert ax.get_xlabel() == f"bit depth [{LENGTH_NAME[units]}]"
    assert ax.get_ylabel().endswith("[g]")
    distance = {"si": "100 m", "oilfield": f"{100 / 0.3048:g} ft"}[units]  # 328.084 ft
    force = {"si": f"{r.force_n / 1000:.3g} kN", "oilfield": f"{r.force_n / 1000 / LBF:.3g} klbf"}
    amplitude = {"si": "12.7 mm", "oilfield": "0.5 in"}[units]  # damping.axial_amplitude
    assert ax.get_title().replace("\n", " ") == (
        f"horizontal-aot: AOT {force[units]} at {r.frequency_hz:g} Hz, recorder {distance} "
        "above it top rig, bit rock; damping: loss factor 0.04 + mud + Coulomb (reversing, "
        f"X = {amplitude})"
    )
    below = recorder(horizontal, recorder_from_aot_m=-10.0, bit_depths_m=[2500.0])
    assert "recorder 10 m below it" in below.plot(units="si").axes[0].get_title()
    fig2, ax2 = _given_axes()
    assert plot_recorder(r, ax=ax2, units=units) is fig2


# ---------------------------------------------------------------------------- damping


@pytest.mark.parametrize("units", UNITS)
def test_damping_figure(vibounce, units):
    grid = build_grid(vibounce)
    model = DampingModel(
        constant_per_length_axial=50.0, mud_viscosity_pa_s=0.02, mud_density_kg_m3=1200.0
    )
    r = damping_breakdown(grid, "axial", [1.0, 10.0], model)
    fig = plot_damping(r, units=units, frequency_index=1)
    (ax,) = fig.axes
    # constant, mud and total; Coulomb is zero everywhere and left out
    assert [line.get_label() for line in ax.lines] == ["constant", "mud", "total"]
    for line, name in zip(ax.lines, ("constant", "mud", "total"), strict=True):
        _close(line.get_xdata(), getattr(r, name)[:, 1])
        _close(line.get_ydata(), r.element_md_m / LENGTH[units])
    assert ax.get_ylabel() == f"MD [{LENGTH_NAME[units]}]"
    assert ax.get_xlabel() == "axial damping per length [N·s/m²]"
    assert ax.get_title() == "10 Hz"
    assert ax.yaxis_inverted()
    fig2, ax2 = _given_axes()
    assert r.plot(ax=ax2, units=units, frequency_index=0) is fig2
    assert ax2.get_title() == "1 Hz"


# ---------------------------------------------------------------------------- torque & drag


@pytest.mark.parametrize("units", UNITS)
def test_torque_drag_figure(horizontal, units):
    r = torque_drag(horizontal, modes=("trip_out", "rotating"))
    fig = plot_torque_drag(r, units=units)
    tension, normal, torque = fig.axes
    md = r.md_m / LENGTH[units]
    _close(tension.lines[0].get_xdata(), r.tension_n["trip_out"] / FORCE[units])
    _close(tension.lines[0].get_ydata(), md)
    per_length = {"si": 1.0, "oilfield": LBF / 0.3048}[units]  # N/m per N/m or lbf/ft
    _close(normal.lines[0].get_xdata(), r.normal_force_n["trip_out"] / r.length_m / per_length)
    _close(normal.lines[0].get_ydata(), r.element_md_m / LENGTH[units])
    rot, torque_shoe = torque.lines
    _close(rot.get_xdata(), r.torque_nm["rotating"] / TORQUE[units])
    # the buckling limits: minus the critical forces per element (none where it cannot buckle)
    sinusoidal, helical = tension.lines[2:4]
    b = r.buckling
    for line, critical in ((sinusoidal, b.sinusoidal_n), (helical, b.helical_n)):
        expected = np.where(np.isfinite(critical), -critical, np.nan) / FORCE[units]
        np.testing.assert_allclose(line.get_xdata(), expected, rtol=RTOL)
        _close(line.get_ydata(), b.element_md_m / LENGTH[units])
    assert sinusoidal.get_label() == "sinusoidal buckling limit"
    assert helical.get_label() == "helical buckling limit"
    # the casing shoe, from the change of friction (0.2 cased, 0.3 open hole): within half an
    # element of the case's 4000 ft, on every panel
    shoe = horizontal.well.casing_shoe_md
    for a in fig.axes:
        (marked,) = [line for line in a.lines if line.get_linestyle() == "-."]
        md_shown = marked.get_ydata()[0] * LENGTH[units]
        assert abs(md_shown - shoe) <= 0.5 * horizontal.grid.element_length + 1e-9
    assert torque_shoe.get_linestyle() == "-."
    title = fig.get_suptitle()
    assert title.startswith("horizontal-aot: Soft-string torque and drag, bit at ")
    assert "friction factors 0.2 cased, 0.3 open hole; casing shoe ≈ " in title
    # given the shoe, the figure marks it there exactly
    exact = plot_torque_drag(r, units=units, shoe_md_m=shoe)
    (marked,) = [line for line in exact.axes[0].lines if line.get_linestyle() == "-."]
    _close(marked.get_ydata()[0], shoe / LENGTH[units])
    assert "casing shoe at " in exact.get_suptitle()
    assert tension.get_ylabel() == f"MD [{LENGTH_NAME[units]}]"
    assert tension.get_xlabel() == f"axial force [{FORCE_NAME[units]}] (tension +)"
    force_per_length = {"si": "N/m", "oilfield": "lbf/ft"}[units]
    assert normal.get_xlabel() == f"normal force per length [{force_per_length}]"
    assert torque.get_xlabel() == f"torque [{ {'si': 'N.m', 'oilfield': 'ft-lbf'}[units] }]"
    assert tension.yaxis_inverted()
    fig2, given = plt.subplots(1, 3)
    assert plot_torque_drag(r, ax=given, units=units) is fig2
    with pytest.raises(InputError):
        plot_torque_drag(r, ax=given[:2])


def test_torque_drag_figure_without_a_shoe(vibounce):
    # vibounce has no casing (shoe MD 0): every element has the open-hole factor 0.3, so
    # nothing marks a shoe and the title gives the one factor
    r = torque_drag(vibounce, modes=("trip_out",))
    fig = plot_torque_drag(r, units="oilfield")
    assert not [line for a in fig.axes for line in a.lines if line.get_linestyle() == "-."]
    title = fig.get_suptitle()
    assert title.startswith("vibounce: Soft-string torque and drag, bit at 8487.2 ft\n")
    assert "friction factor 0.3;" in title and "shoe" not in title


@pytest.mark.parametrize("units", UNITS)
def test_broomstick_figure(horizontal, units):
    r = broomstick(horizontal, bit_depths_m=[2000.0, 3000.0], friction_factors=[0.2, 0.4])
    fig = plot_broomstick(r, units=units)
    (ax,) = fig.axes
    assert len(ax.lines) == len(r.modes) * 2
    order = np.argsort(r.bit_depth_m)
    first = r.modes[0]
    _close(ax.lines[0].get_xdata(), r.hookload_n[first][0, order] / FORCE[units])
    _close(ax.lines[0].get_ydata(), r.bit_depth_m[order] / LENGTH[units])
    assert ax.get_xlabel() == f"hookload [{FORCE_NAME[units]}]"
    assert ax.get_ylabel() == f"bit depth [{LENGTH_NAME[units]}]"
    # the title names the case and the deepest bit depth (3000 m = 9843 ft)
    deepest = {"si": "3000 m", "oilfield": "9843 ft"}[units]
    assert ax.get_title().startswith("horizontal-aot: Broomstick chart")
    assert ax.get_title().endswith(f"bit depths to {deepest}")
    fig2, ax2 = _given_axes()
    assert plot_broomstick(r, ax=ax2, units=units) is fig2


# ---------------------------------------------------------------------------- frequency engine


@pytest.mark.parametrize("units", UNITS)
def test_response_figure(vibounce, units):
    grid = build_grid(vibounce)
    r = solve(
        grid,
        [1.0, 2.0],
        top=build_model(vibounce).top,
        bit=build_model(vibounce).bit,
        sources=[Source(node=grid.n_elements, amplitude=1000.0)],
    )
    fig = plot_response(r, units=units)
    (ax,) = fig.axes
    assert len(ax.lines) == 2
    for i, line in enumerate(ax.lines):
        _close(line.get_xdata(), np.abs(r.displacement[:, i]) / LENGTH[units])
        _close(line.get_ydata(), r.node_md_m / LENGTH[units])
    assert ax.get_xlabel() == f"Displacement amplitude [{LENGTH_NAME[units]}]"
    assert ax.get_ylabel() == f"MD [{LENGTH_NAME[units]}]"
    fig2, ax2 = _given_axes()
    assert r.plot(ax=ax2, units=units, quantity="force", frequency_index=1) is fig2
    (line,) = ax2.lines
    _close(line.get_xdata(), np.abs(r.force[:, 1]) / FORCE[units])
    assert ax2.get_xlabel() == f"Force amplitude [{FORCE_NAME[units]}]"


# ---------------------------------------------------------------------------- survey


@pytest.mark.parametrize("units", UNITS)
def test_survey_figure(horizontal, units):
    survey = well_survey(horizontal)
    fig = plot_survey(survey, units=units)
    plan, section, dls = fig.axes
    _close(plan.lines[1].get_xdata(), survey.east_m / LENGTH[units])
    _close(plan.lines[1].get_ydata(), survey.north_m / LENGTH[units])
    _close(section.lines[1].get_ydata(), survey.tvd_m / LENGTH[units])
    _close(dls.lines[0].get_xdata(), survey.md_m / LENGTH[units])
    lu = LENGTH_NAME[units]
    assert (plan.get_xlabel(), plan.get_ylabel()) == (f"East [{lu}]", f"North [{lu}]")
    assert section.get_ylabel() == f"TVD [{lu}]" and section.yaxis_inverted()
    assert dls.get_xlabel() == f"MD [{lu}]"
    assert dls.get_ylabel() == f"DLS [{ {'si': 'deg/30m', 'oilfield': 'deg/100ft'}[units] }]"
    assert fig._suptitle.get_text() == "Survey: <plan:horizontal>"  # a survey without a case
    # a case's well path (as a report draws it) names the case and the MD
    named = for_case(survey, horizontal).plot(units=units)
    md = {"si": "3139 m", "oilfield": "10300 ft"}[units]
    assert (
        named._suptitle.get_text() == f"horizontal-aot: well path (<plan:horizontal>), MD to {md}"
    )


def test_survey_on_given_axes_or_figure(horizontal):
    survey = well_survey(horizontal)
    fig, panels = plt.subplots(1, 3)
    assert survey.plot(panels, units="oilfield") is fig
    assert panels[2].get_xlabel() == "MD [ft]"
    target = plt.figure()
    assert survey.plot(fig=target, azimuth_deg=90.0) is target
    assert target.axes[1].get_xlabel().startswith("Vertical section on 90.0°")
    with pytest.raises(InputError):
        plot_survey(survey, ax=panels, fig=target)
    oil = dataclasses.replace(survey, case_units="oilfield")
    assert oil.plot().axes[2].get_xlabel() == "MD [ft]"


# ---------------------------------------------------------------------------- lazy import


def test_computing_a_result_does_not_import_matplotlib():
    # plot modules are imported inside plot(): computing results must not pull matplotlib in.
    import subprocess
    import sys

    code = (
        "import sys\n"
        "from drillwave.case import load_case\n"
        "from drillwave.analysis.modes import modes\n"
        "from drillwave.analysis.aot import aot_response\n"
        "from drillwave.analysis.attenuation import recorder\n"
        "modes(load_case('vibounce'), count=2)\n"
        "case = load_case('horizontal-aot')\n"
        "aot_response(case)\n"
        "recorder(case, recorder_from_aot_m=100.0, bit_depths_m=[3000.0])\n"
        "print('matplotlib' in sys.modules)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
