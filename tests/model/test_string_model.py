"""The model layer (drillwave.model): one string model per case, depth and motion.

Sources are named per test; where a test compares two paths through our own code it says why
the numbers must be identical.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

import drillwave.model as dm
from drillwave.analysis.aot import aot_benefit, aot_response
from drillwave.analysis.modes import modes
from drillwave.analysis.torque_drag import torque_drag
from drillwave.errors import InputError
from drillwave.mechanics.torque_drag import friction_per_element
from drillwave.mechanics.torque_drag import torque_drag as torque_drag_of_grid
from drillwave.string.builder import build_grid


def test_one_model_serves_several_analyses(horizontal_aot_case):
    # Agreement: an analysis given a model returns exactly what it returns for the case (the
    # same computation on the same arrays), and the wall friction is computed once.
    model = dm.build_model(horizontal_aot_case)
    first = model.wall
    td = torque_drag(model)
    response = aot_response(model)
    benefit = aot_benefit(model, response=response)
    assert model.wall is first  # one torque-and-drag run for all of them
    assert td.to_json() == torque_drag(horizontal_aot_case).to_json()
    assert response.to_json() == aot_response(horizontal_aot_case).to_json()
    assert benefit.to_json() == aot_benefit(horizontal_aot_case).to_json()
    torsion = modes(model, motion="torsional", count=3)
    assert torsion.to_json() == modes(horizontal_aot_case, motion="torsional", count=3).to_json()


def test_with_motion_shares_grid_and_wall(horizontal_aot_case):
    axial = dm.build_model(horizontal_aot_case)
    wall = axial.wall
    torsion = axial.with_motion("torsional")
    assert torsion.grid is axial.grid and torsion.wall is wall
    assert torsion.motion == "torsional" and torsion.top_kind == "fixed"
    assert torsion.bit_kind == "free"  # no torsional rock spring by default
    # the torsional line is G J and rho J (Shor 2016 eq. 3.63 notation)
    grid = axial.grid
    np.testing.assert_array_equal(
        torsion.line.stiffness, grid.shear_modulus_pa * grid.polar_moment_m4
    )


def test_model_defaults_follow_the_case(vibounce_case):
    # Source: the case — vibounce has a rig section and a bit-rock spring (Tables 4.1-4.2).
    model = dm.build_model(vibounce_case)
    assert (model.top_kind, model.bit_kind) == ("rig", "rock")
    assert model.bit.spring == pytest.approx(vibounce_case.bit.axial_stiffness, rel=0)
    assert model.top.mass == pytest.approx(vibounce_case.rig.surface_mass, rel=0)
    assert model.units == vibounce_case.units
    assert model.bit_depth_m == pytest.approx(vibounce_case.bit_depth_m, rel=1e-12)


def test_wall_friction_is_the_torque_and_drag_normal_force(horizontal_aot_case):
    # Source: the soft-string model called directly with the case's own numbers in the
    # operating mode (sliding for horizontal-aot): the same arithmetic, identical arrays.
    case = horizontal_aot_case
    model = dm.build_model(case)
    grid = build_grid(case)
    direct = torque_drag_of_grid(
        grid,
        mud_density_kg_m3=case.fluid.density,
        friction_cased=case.friction.cased,
        friction_open_hole=case.friction.open_hole,
        wob_n=case.operation.wob,
        bit_torque_nm=case.operation.bit_torque,
        modes=(model.wall.mode,),
    )
    assert model.wall.mode == dm.operating_mode(case)
    np.testing.assert_array_equal(model.wall.normal_force_n, direct.normal_force_n[model.wall.mode])
    static = friction_per_element(grid, case.friction.static_cased, case.friction.static_open_hole)
    np.testing.assert_array_equal(model.wall.static, static)
    np.testing.assert_array_equal(
        model.wall.kinetic, friction_per_element(grid, case.friction.cased, case.friction.open_hole)
    )


def test_static_friction_defaults_to_kinetic(uniform_pipe_case):
    case = uniform_pipe_case(friction={"cased": 0.2, "open_hole": 0.3})
    factors = dm.FrictionFactors.from_case(case)
    assert (factors.static_cased, factors.static_open_hole) == (0.2, 0.3)


def test_coulomb_part_is_eq_4_5(horizontal_aot_case):
    # Closed form: Shor (2016) eq. 4.5 per length, C = 4 mu N' / (pi omega X), with N' the
    # element normal force over its length, mu the kinetic factor, X the case's assumed
    # amplitude (0.5 in). Relative 1e-12: the same formula evaluated elsewhere.
    model = dm.build_model(horizontal_aot_case)
    f = np.array([8.0, 16.0])
    parts = model.damping_breakdown(f)
    wall = model.wall
    omega = 2 * math.pi * f
    x = horizontal_aot_case.damping.axial_amplitude
    expected = (
        4
        * wall.kinetic[:, None]
        * wall.normal_force_per_length_n_per_m[:, None]
        / (math.pi * omega * x)
    )
    np.testing.assert_allclose(parts.coulomb, expected, rtol=1e-12, atol=0)
    np.testing.assert_array_equal(
        model.damping_per_length(f), parts.constant + parts.mud + parts.coulomb
    )
    # an amplitude per element and frequency replaces X (the self-consistent option)
    amplitude = np.full((model.n_elements, f.size), 2 * x)
    halved = model.damping_breakdown(f, displacement_amplitude_m=amplitude).coulomb
    np.testing.assert_allclose(halved, expected / 2, rtol=1e-12, atol=0)
    # switched off: no wall term at all
    assert not np.any(model.damping_breakdown(f, coulomb=False).coulomb)


def test_coulomb_off_needs_no_friction(uniform_pipe_case):
    # A case without a friction section still has a model; only what needs friction refuses.
    case = uniform_pipe_case()
    model = dm.build_model(case)
    assert model.friction is None
    assert model.damping_per_length([5.0]).shape == (model.n_elements, 1)
    with pytest.raises(InputError) as err:
        model.wall  # noqa: B018  (the property raises)
    assert err.value.where == "friction"


def test_line_wave_speed_and_impedance_of_steel(uniform_pipe_case):
    # Closed forms: torsional wave speed sqrt(G/rho) = 3178 m/s for G = 79.3 GPa, rho = 7850
    # (Shor 2016 §6.3.2 quotes about 3200 m/s) and impedance Z = J sqrt(G rho) (eq. 5.24);
    # axial c = sqrt(E/rho). Relative 1e-12 (floating point only).
    case = uniform_pipe_case()
    od, id_ = case.string[0].od, case.string[0].id
    polar = math.pi * (od**4 - id_**4) / 32
    area = math.pi * (od**2 - id_**2) / 4
    g, e, rho = 79.3e9, 207e9, 7850.0
    torsion = dm.build_model(case, motion="torsional").line
    assert torsion.wave_speed_m_s[0] == pytest.approx(math.sqrt(g / rho), rel=1e-12)
    assert math.sqrt(g / rho) == pytest.approx(3178.4, abs=0.1)
    assert torsion.impedance[0] == pytest.approx(polar * math.sqrt(g * rho), rel=1e-12)
    axial = dm.build_model(case).line
    assert axial.wave_speed_m_s[0] == pytest.approx(math.sqrt(e / rho), rel=1e-12)
    assert axial.impedance[0] == pytest.approx(area * math.sqrt(e * rho), rel=1e-12)


def test_sources_of_the_case(horizontal_aot_case):
    model = dm.build_model(horizontal_aot_case)
    (tool,) = model.aots
    assert tool.node == dm.aot_node(model.grid, tool.index)
    (source,) = model.aot_sources()
    assert (source.node, source.amplitude, source.kind) == (tool.node, tool.force_n, "force")
    bit = model.bit_source(2.0)
    assert (bit.node, bit.amplitude) == (model.n_elements, 2.0)


def test_aot_errors_only_where_aots_are_used(case_mapping):
    # A nozzle-driven AOT without flow cannot give a force: the AOT analyses refuse it, but
    # the string still has a model (modes, torque and drag need no AOT force).
    data = case_mapping("horizontal-aot")
    data["operation"]["flow_rate"] = 0
    from drillwave.case import case_from_mapping

    case = case_from_mapping(data)
    model = dm.build_model(case)
    assert model.n_elements > 0
    with pytest.raises(InputError) as err:
        model.aots  # noqa: B018
    assert err.value.where == "operation.flow_rate"


def test_bad_inputs_name_the_parameter(uniform_pipe_case, horizontal_aot_case):
    case = uniform_pipe_case()
    for kwargs, parameter in (
        ({"motion": "lateral"}, "motion"),
        ({"top": "crane"}, "top"),
        ({"bit": "crane"}, "bit"),
        ({"bit_depth_m": 5000.0}, "bit_depth_m"),
        ({"bit_depth_m": float("nan")}, "bit_depth_m"),
    ):
        with pytest.raises(InputError) as err:
            dm.build_model(case, **kwargs)
        assert err.value.where == parameter and "--" not in str(err.value)
    with pytest.raises(InputError) as err:
        list(dm.models_for_depths(horizontal_aot_case, [100.0, 2000.0]))
    assert err.value.parameter == "bit_depths_m"
    # a model handed to an analysis at another depth is refused, not silently rebuilt
    model = dm.build_model(horizontal_aot_case)
    with pytest.raises(InputError) as err:
        dm.as_model(model, bit_depth_m=2000.0)
    assert err.value.parameter == "bit_depth_m"


def test_models_for_depths_places_the_string(horizontal_aot_case):
    depths = [2000.0, 2500.0, horizontal_aot_case.bit_depth_m]
    models = list(dm.models_for_depths(horizontal_aot_case, depths))
    assert [m.bit_depth_m for m in models] == pytest.approx(depths, rel=1e-12)
    one = dm.build_model(horizontal_aot_case, bit_depth_m=2500.0)
    np.testing.assert_array_equal(models[1].grid.length_m, one.grid.length_m)


def test_every_analysis_takes_a_model(vibounce_case, horizontal_aot_case):
    # Agreement: a model in place of its case gives the case's answer (single-depth analyses
    # work at the model's depth; depth sweeps use the model's case), identically.
    import drillwave as dw

    v, h = dw.build_model(vibounce_case), dw.build_model(horizontal_aot_case)
    f = np.linspace(1.0, 40.0, 40)
    calls = [
        (dw.check, v, {}),
        (dw.torque_drag, h, {}),
        (dw.broomstick, h, {"bit_depths_m": [2000.0, 3000.0]}),
        (dw.modes, v, {"count": 2}),
        (dw.bounce, v, {"n_rpm": 20}),
        (dw.spectra, h, {"bit_depths_m": [2500.0], "frequency_hz": f}),
        (dw.formation_spectra, v, {"frequency_hz": f}),
        (dw.aot, h, {"bit_depths_m": [2500.0], "aot_distances_m": [100.0, 300.0]}),
        (dw.aot_response, h, {}),
        (dw.aot_benefit, h, {}),
        (
            dw.attenuation,
            h,
            {
                "upper_sensor_from_bit_m": 500.0,
                "lower_sensor_from_bit_m": 80.0,
                "bit_depths_m": [2500.0],
            },
        ),
        (dw.recorder, h, {"recorder_from_aot_m": 100.0, "bit_depths_m": [2500.0]}),
    ]
    for function, model, kwargs in calls:
        assert function(model, **kwargs).to_json() == function(model.case, **kwargs).to_json()


def test_a_model_keeps_its_motion_and_depth(vibounce_case):
    # A torsional model handed to modes is analysed in torsion (not silently as axial), a
    # name builds a model like a case does, and a model with another depth is refused by the
    # single-depth analyses that take a depth.
    import drillwave as dw

    torsion = dw.build_model("vibounce", motion="torsional")
    assert torsion.case == vibounce_case
    by_model = dw.modes(torsion, count=3).frequencies_hz
    by_case = dw.modes(vibounce_case, motion="torsional", count=3).frequencies_hz
    np.testing.assert_array_equal(by_model, by_case)
    axial = dw.build_model(vibounce_case)
    for function in (dw.bounce, dw.formation_spectra, dw.modes, dw.aot_response):
        with pytest.raises(InputError) as err:
            function(axial, bit_depth_m=2000.0)
        assert err.value.parameter == "bit_depth_m"
