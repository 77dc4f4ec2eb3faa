"""Attenuation between two sensors and the AOT's acceleration at a recorder (Shor 2016 §4.9):
drillwave.analysis.attenuation."""

from __future__ import annotations

import functools

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

import drillwave.model as dm
from drillwave.analysis.attenuation import (
    attenuation,
    friction_damping_levels,
    recorder,
)
from drillwave.errors import InputError
from drillwave.frequency.solve import Source, solve
from drillwave.mechanics.damping import damping_per_length
from drillwave.mechanics.torque_drag import friction_per_element, torque_drag
from drillwave.string.builder import build_grid
from drillwave.string.grid import GRAVITY

OD, ID = 0.127, 0.1086  # 5 in drill pipe body [m]
LENGTH = 1000.0  # [m]


@pytest.fixture(scope="module")
def uniform_case(uniform_pipe_case):
    """``uniform_case(length=LENGTH)``: one uniform pipe in a vertical hole in 1200 kg/m³ mud,
    undamped, free bit, no rig (fixed top)."""
    return functools.partial(
        uniform_pipe_case,
        name="uniform rod",
        length=LENGTH,
        od=OD,
        id_=ID,
        fluid_density=1200.0,
        friction={"cased": 0.2, "open_hole": 0.3},
        source="<test>",
    )


def wave_number(f_hz):
    return 2 * np.pi * f_hz / np.sqrt(207e9 / 7850.0)  # β = ω / c [1/m]


# ------------------------------------------------------------------------------------------
# Closed forms on a uniform undamped string
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("f_hz", [3.7, 11.3, 23.0])
def test_undamped_uniform_string_fixed_top_follows_the_standing_wave(f_hz, uniform_case):
    # Source: closed form. Undamped rod fixed at the top (x = 0), force at the bit: the
    # standing wave is U(x) ∝ sin(βx), so Z_U/L = |sin βx_u| / |sin βx_l| at the sensor
    # nodes' MDs. In a vertical hole there is no wall contact, so every friction level is the
    # undamped string. Tolerance 1e-9 relative: exact element matrices, round-off only.
    case = uniform_case()
    result = attenuation(
        case,
        upper_sensor_from_bit_m=400.0,
        lower_sensor_from_bit_m=50.0,
        frequency_hz=f_hz,
        bit_depths_m=[700.0, LENGTH],
    )
    beta = wave_number(f_hz)
    expected = np.abs(np.sin(beta * result.upper_sensor_md_m)) / np.abs(
        np.sin(beta * result.lower_sensor_md_m)
    )
    for z in result.attenuation.values():
        np.testing.assert_allclose(z, expected, rtol=1e-9)


@pytest.mark.parametrize("f_hz", [3.7, 11.3])
def test_undamped_uniform_string_free_top_follows_the_cos_ratio(f_hz, uniform_case):
    # Source: closed form. Free top (U'(0) = 0): U(x) ∝ cos(βx), Z_U/L = |cos βx_u|/|cos βx_l|.
    # Tolerance 1e-9 relative (round-off).
    case = uniform_case()
    result = attenuation(
        case,
        upper_sensor_from_bit_m=300.0,
        lower_sensor_from_bit_m=0.0,
        frequency_hz=f_hz,
        bit_depths_m=[LENGTH],
        top="free",
        friction_scales=(1.0,),
    )
    beta = wave_number(f_hz)
    expected = np.abs(np.cos(beta * result.upper_sensor_md_m)) / np.abs(
        np.cos(beta * result.lower_sensor_md_m)
    )
    np.testing.assert_allclose(result.attenuation["coulomb x1"], expected, rtol=1e-9)
    assert result.lower_sensor_md_m[0] == LENGTH


def test_coulomb_friction_has_no_effect_in_a_vertical_hole(vibounce_grid, vibounce_case):
    # Source: eq. 4.5, C = 4μN/(πωX): a vertical hole has no wall normal force (soft-string
    # torque & drag, N = 0), so every friction scale gives the same response. Checked on the
    # vibounce string (vertical, with rig, shock sub, rock spring). Tolerance 1e-12 relative:
    # identical inputs to the engine up to the zero Coulomb term.
    case = vibounce_case
    grid = vibounce_grid
    friction = case.friction
    normal = torque_drag(
        grid,
        mud_density_kg_m3=case.fluid.density,
        friction_cased=friction.cased,
        friction_open_hole=friction.open_hole,
        modes=("rotating",),
    ).normal_force_n["rotating"]
    assert np.max(np.abs(normal)) < 1e-6
    result = attenuation(
        case,
        upper_sensor_from_bit_m=900.0,
        lower_sensor_from_bit_m=20.0,
        frequency_hz=7.0,
        bit_depths_m=[2000.0, case.bit_depth_m],
        friction_scales=(0.0, 1.0, 10.0, 100.0),
    )
    curves = list(result.attenuation.values())
    for z in curves[1:]:
        np.testing.assert_allclose(z, curves[0], rtol=1e-12)


def test_attenuation_grows_with_friction_in_the_lateral(horizontal_aot_case):
    # Source: Shor (2016) §4.9.1 / Fig. 4.20 (attenuation rises with the frictional damping
    # coefficient). Property, horizontal-aot case with the AOT source and both sensors in the
    # lateral: Z_U/L falls strictly as the Coulomb damping is scaled up, at every depth.
    case = horizontal_aot_case
    scales = (0.5, 1.0, 2.0, 4.0, 8.0, 16.0)
    result = attenuation(
        case,
        upper_sensor_from_bit_m=600.0,
        lower_sensor_from_bit_m=100.0,
        source="aot",
        bit_depths_m=[2900.0, case.bit_depth_m],
        friction_scales=scales,
    )
    z = np.array([result.attenuation[f"coulomb x{s:g}"] for s in scales])
    assert np.all(np.diff(z, axis=0) < 0)
    assert result.frequency_hz == 16.0  # the AOT's frequency by default
    data = result.to_json()
    assert set(data["attenuation"]) == {f"coulomb x{s:g}" for s in scales}
    assert data["bit_depth_m"] == [2900.0, case.bit_depth_m]


def test_scale_one_is_the_case_damping(horizontal_aot_grid, horizontal_aot_case):
    # Source: a direct engine solve with the case's own damping (the model's damping, Coulomb on
    # in horizontal-aot): the "coulomb x1" curve is "as calculated by Coulomb friction"
    # (Fig. 4.20). Tolerance 1e-10 relative: the same computation.
    case = horizontal_aot_case
    result = attenuation(
        case,
        upper_sensor_from_bit_m=500.0,
        lower_sensor_from_bit_m=80.0,
        frequency_hz=16.0,
        bit_depths_m=[case.bit_depth_m],
        friction_scales=(1.0,),
    )
    grid = horizontal_aot_grid
    model = dm.build_model(case)
    response = solve(
        grid,
        [16.0],
        motion="axial",
        top=model.top,
        bit=model.bit,
        sources=(Source(grid.n_elements, 1.0),),
        damping_per_length=model.damping_per_length([16.0]),
    )
    u = response.displacement[:, 0]
    nu = grid.node_at(case.bit_depth_m - 500.0)
    nl = grid.node_at(case.bit_depth_m - 80.0)
    assert result.attenuation["coulomb x1"][0] == pytest.approx(abs(u[nu]) / abs(u[nl]), rel=1e-10)
    omega2 = (2 * np.pi * 16.0) ** 2
    assert result.lower_acceleration_m_s2["coulomb x1"][0] == pytest.approx(
        omega2 * abs(u[nl]), rel=1e-10
    )


def test_friction_damping_levels_adds_scaled_coulomb():
    # Source: definition (base + s · coulomb), exact.
    out = friction_damping_levels([1.0, 2.0], [10.0, 0.0], [0.0, 1.0, 3.0])
    np.testing.assert_array_equal(out, [[1.0, 11.0, 31.0], [2.0, 2.0, 2.0]])


# ------------------------------------------------------------------------------------------
# Recorder
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("distance", [250.0, -30.0])
def test_recorder_acceleration_is_omega_squared_u_of_a_direct_solve(distance, horizontal_aot_case):
    # Source: a direct engine solve set up by hand from the case (AOT force from eq. 4.8–4.9
    # at the AOT node, case boundaries, the case damping with the torque-and-drag normal force):
    # the analysis must return ω²|U| at the recorder node. Tolerance 1e-10 relative: the same
    # computation, any difference is a bookkeeping error.
    case = horizontal_aot_case
    depths = [2000.0, case.bit_depth_m]
    result = recorder(case, recorder_from_aot_m=distance, bit_depths_m=depths)
    ((index, aot),) = dm.aot_components(case)
    f = dm.aot_frequency_hz(case, aot)
    omega = 2 * np.pi * f
    friction = case.friction
    for i, depth in enumerate(depths):
        grid = build_grid(case, depth)
        node = dm.aot_node(grid, index)
        normal = torque_drag(
            grid,
            mud_density_kg_m3=case.fluid.density,
            friction_cased=friction.cased,
            friction_open_hole=friction.open_hole,
            wob_n=case.operation.wob,
            modes=("sliding",),
        ).normal_force_n["sliding"]
        model = dm.build_model(case, bit_depth_m=depth)
        damping = damping_per_length(
            grid,
            "axial",
            [f],
            model.damping.damping_model(),
            normal_force_n=normal,
            friction=friction_per_element(grid, friction.cased, friction.open_hole),
        )
        response = solve(
            grid,
            [f],
            motion="axial",
            top=model.top,
            bit=model.bit,
            sources=(Source(node, dm.aot_force_n(case, aot)),),
            damping_per_length=damping,
        )
        rnode = grid.node_at(grid.node_md_m[node] - distance)
        expected = omega**2 * abs(response.displacement[rnode, 0])
        assert result.acceleration_m_s2[i] == pytest.approx(expected, rel=1e-10)
        assert result.recorder_md_m[i] == grid.node_md_m[rnode]
        assert result.aot_md_m[i] == grid.node_md_m[node]
    data = result.to_json()
    np.testing.assert_allclose(
        data["acceleration_g"], np.array(data["acceleration_m_s2"]) / GRAVITY, rtol=1e-15
    )
    for key in ("bit_depth_m", "aot_md_m", "recorder_md_m", "acceleration_m_s2"):
        assert len(data[key]) == 2


def test_recorder_reports_peak_and_rms_and_its_sign(horizontal_aot_case):
    # Source: the response is steady harmonic, a(t) = A cos(ωt + φ), whose RMS over a period
    # is A/√2 (exactly: the mean of cos² is 1/2). Positive distances are above the tool
    # (smaller MD), negative below it (the dissertation's MWD): within half an element of the
    # asked distance. Tolerance 1e-15 relative (one multiplication).
    case = horizontal_aot_case
    depths = [2500.0, case.bit_depth_m]
    above = recorder(case, recorder_from_aot_m=100.0, bit_depths_m=depths)
    below = recorder(case, recorder_from_aot_m=-10.0, bit_depths_m=depths)
    half = 0.5 * case.grid.element_length + 1e-9
    np.testing.assert_allclose(above.aot_md_m - above.recorder_md_m, 100.0, atol=half)
    np.testing.assert_allclose(below.recorder_md_m - below.aot_md_m, 10.0, atol=half)
    assert np.all(above.recorder_md_m < above.aot_md_m)
    assert np.all(below.recorder_md_m > below.aot_md_m)
    # the RMS against a sampled period of the harmonic signal
    t = np.linspace(0.0, 1.0 / above.frequency_hz, 4001)[:-1]
    signal = above.acceleration_m_s2[0] * np.cos(2 * np.pi * above.frequency_hz * t + 0.3)
    assert above.acceleration_rms_m_s2[0] == pytest.approx(np.sqrt(np.mean(signal**2)), rel=1e-12)
    np.testing.assert_allclose(
        above.acceleration_rms_m_s2, above.acceleration_m_s2 / np.sqrt(2.0), rtol=1e-15
    )
    data = above.to_json()
    np.testing.assert_allclose(data["acceleration_rms_m_s2"], above.acceleration_rms_m_s2)
    np.testing.assert_allclose(
        data["acceleration_rms_g"], np.array(data["acceleration_rms_m_s2"]) / GRAVITY, rtol=1e-15
    )
    assert data["rms_per_peak"] == pytest.approx(2**-0.5, rel=1e-15)
    np.testing.assert_allclose(data["acceleration_m_s2"], above.acceleration_m_s2)  # peak, kept
    assert (data["top"], data["bit"]) == ("rig", "rock")
    assert data["damping_sources"] == ["loss factor", "mud", "Coulomb"]
    frame = above.to_dataframe()
    assert {"acceleration_rms_m_s2", "acceleration_rms_g"} <= set(frame.columns)
    peak = float(np.max(above.acceleration_g))
    rms = float(np.max(above.acceleration_rms_g))
    lines = above.summary().splitlines()
    assert lines[0] == (
        f"horizontal-aot: AOT acceleration at the recorder, max {peak:.3f} g over 2 bit depths "
        f"(peak; RMS {rms:.3f} g = peak/√2, harmonic)"
    )
    # the findings: where the recorder is, the damping assumed, where it is largest
    assert lines[1].startswith("  recorder 328.084 ft above the AOT (")  # 100 m, case units
    assert below.summary().splitlines()[1].startswith("  recorder 32.8084 ft below the AOT")
    assert "Coulomb (reversing, X = 0.5 in)" in lines[2]
    largest = int(np.argmax(above.acceleration_g))
    assert any(
        line.startswith("  largest with the bit at")
        and f"{above.acceleration_g[largest]:.3f} g peak" in line
        for line in lines
    )


def test_recorder_default_has_200_depths(horizontal_aot_case):
    # Source: the documented default (RECORDER_DEPTH_COUNT): 200 depths from 30 % of TD to TD.
    result = recorder(horizontal_aot_case, recorder_from_aot_m=100.0)
    assert result.bit_depth_m.size == 200
    assert result.bit_depth_m[0] == pytest.approx(0.3 * horizontal_aot_case.bit_depth_m)
    assert result.bit_depth_m[-1] == pytest.approx(horizontal_aot_case.bit_depth_m)


def test_bit_source_accelerations_are_per_unit_force(horizontal_aot_case):
    # Source: the bit source is a unit force (1 N), so its accelerations are transfer
    # functions (per N); the AOT source is the case's AOT force (eq. 4.8-4.9), the same total
    # the recorder reports.
    case = horizontal_aot_case
    kwargs = dict(
        upper_sensor_from_bit_m=300.0, lower_sensor_from_bit_m=60.0, bit_depths_m=[3000.0]
    )
    bit = attenuation(case, **kwargs, friction_scales=(1.0,))
    data = bit.to_json()
    assert data["acceleration_unit"] == "m/s^2 per N" and data["per_unit_force"] is True
    assert data["force_amplitude_n"] == 1.0
    first = bit.summary().splitlines()[0]
    assert first.endswith("sensor accelerations for a unit force at the bit [ft/s^2 per lbf]")
    assert bit.summary("si").splitlines()[0].endswith("a unit force at the bit [m/s^2 per N]")
    aot = attenuation(case, **kwargs, friction_scales=(1.0,), source="aot")
    data = aot.to_json()
    assert data["acceleration_unit"] == "m/s^2" and data["per_unit_force"] is False
    rec = recorder(case, recorder_from_aot_m=0.0, bit_depths_m=[3000.0])
    assert data["force_amplitude_n"] == pytest.approx(rec.force_n, rel=1e-12)
    assert "sensor accelerations for the AOT force " in aot.summary()
    assert data["damping_sources"] == ["loss factor", "mud", "Coulomb"]


def test_plots_draw(horizontal_aot_case):
    # Source: smoke test of the figures (Agg backend).
    case = horizontal_aot_case
    att = attenuation(
        case,
        upper_sensor_from_bit_m=300.0,
        lower_sensor_from_bit_m=60.0,
        bit_depths_m=[2500.0, 3000.0],
    )
    rec = recorder(case, recorder_from_aot_m=100.0, bit_depths_m=[2500.0])
    assert att.plot(units="oilfield").axes
    assert rec.plot().axes
    import matplotlib.pyplot as plt

    plt.close("all")


# ------------------------------------------------------------------------------------------
# Bad input
# ------------------------------------------------------------------------------------------


def test_upper_sensor_not_above_lower(horizontal_aot_case):
    case = horizontal_aot_case
    with pytest.raises(InputError) as err:
        attenuation(case, upper_sensor_from_bit_m=50.0, lower_sensor_from_bit_m=50.0)
    assert err.value.parameter == "upper_sensor_from_bit_m"
    with pytest.raises(InputError) as err:
        attenuation(case, upper_sensor_from_bit_m=10.0, lower_sensor_from_bit_m=200.0)
    assert err.value.parameter == "upper_sensor_from_bit_m"


def test_sensors_outside_the_string(horizontal_aot_case):
    case = horizontal_aot_case
    with pytest.raises(InputError) as err:
        attenuation(case, upper_sensor_from_bit_m=50.0, lower_sensor_from_bit_m=-1.0)
    assert err.value.parameter == "lower_sensor_from_bit_m"
    with pytest.raises(InputError) as err:
        attenuation(
            case,
            upper_sensor_from_bit_m=2500.0,
            lower_sensor_from_bit_m=10.0,
            bit_depths_m=[2000.0],
        )
    assert err.value.parameter == "upper_sensor_from_bit_m"


@pytest.mark.parametrize("f", [0.0, -16.0, float("nan")])
def test_attenuation_frequency_not_positive(f, horizontal_aot_case):
    case = horizontal_aot_case
    with pytest.raises(InputError) as err:
        attenuation(
            case, upper_sensor_from_bit_m=300.0, lower_sensor_from_bit_m=10.0, frequency_hz=f
        )
    assert err.value.parameter == "frequency_hz"


def test_frequency_required_without_an_aot(vibounce_case):
    case = vibounce_case
    with pytest.raises(InputError) as err:
        attenuation(case, upper_sensor_from_bit_m=300.0, lower_sensor_from_bit_m=10.0)
    assert err.value.parameter == "frequency_hz"


def test_aot_source_without_an_aot(vibounce_case):
    case = vibounce_case
    with pytest.raises(InputError) as err:
        attenuation(
            case,
            upper_sensor_from_bit_m=300.0,
            lower_sensor_from_bit_m=10.0,
            frequency_hz=10.0,
            source="aot",
        )
    assert err.value.parameter == "source"
    with pytest.raises(InputError) as err:
        recorder(case, recorder_from_aot_m=100.0)
    assert err.value.parameter is None and err.value.where == "string"  # the case lacks one
    with pytest.raises(InputError) as err:
        attenuation(
            case,
            upper_sensor_from_bit_m=300.0,
            lower_sensor_from_bit_m=10.0,
            frequency_hz=10.0,
            source="surface",
        )
    assert err.value.parameter == "source"


@pytest.mark.parametrize("depth", [4000.0, 100.0])
def test_bit_depths_outside_the_well_path(depth, horizontal_aot_case):
    # horizontal-aot: the well path ends at 3139 m; the components below the top pipe are
    # 133 m long.
    case = horizontal_aot_case
    with pytest.raises(InputError) as err:
        attenuation(
            case,
            upper_sensor_from_bit_m=100.0,
            lower_sensor_from_bit_m=10.0,
            bit_depths_m=[depth],
        )
    assert err.value.parameter == "bit_depths_m"
    with pytest.raises(InputError) as err:
        recorder(case, recorder_from_aot_m=10.0, bit_depths_m=[depth])
    assert err.value.parameter == "bit_depths_m"


@pytest.mark.parametrize("distance", [-100.0, 5000.0])
def test_recorder_outside_the_string(distance, horizontal_aot_case):
    case = horizontal_aot_case
    with pytest.raises(InputError) as err:
        recorder(case, recorder_from_aot_m=distance, bit_depths_m=[2000.0])
    assert err.value.parameter == "recorder_from_aot_m"


def test_bad_friction_scales(horizontal_aot_case):
    case = horizontal_aot_case
    for scales in ((), (-1.0,), (float("inf"),)):
        with pytest.raises(InputError) as err:
            attenuation(
                case,
                upper_sensor_from_bit_m=100.0,
                lower_sensor_from_bit_m=10.0,
                friction_scales=scales,
            )
        assert err.value.parameter == "friction_scales"
