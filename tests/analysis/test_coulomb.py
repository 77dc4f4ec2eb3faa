"""Self-consistent equivalent-linear Coulomb damping (drillwave.analysis.coulomb)."""

from __future__ import annotations

import numpy as np
import pytest

import drillwave.model as dm
from drillwave.analysis.aot import aot_response
from drillwave.analysis.coulomb import (
    element_amplitude,
    self_consistent_response,
)
from drillwave.case import case_from_mapping
from drillwave.errors import InputError
from drillwave.frequency.solve import Source, solve
from drillwave.string.builder import build_grid


@pytest.fixture(scope="module")
def case(horizontal_aot_case):
    """The embedded horizontal-aot case (the suite's session fixture)."""
    return horizontal_aot_case


@pytest.fixture(scope="module")
def setup_case(case, horizontal_aot_grid):
    grid = horizontal_aot_grid
    index, comp = dm.aot_components(case)[0]
    source = Source(dm.aot_node(grid, index), dm.aot_force_n(case, comp))
    return grid, source, dm.build_model(case)


def test_iteration_converges_to_its_fixed_point(case, setup_case):
    # Definition of the fixed point: X_e = (|U_e| + |U_e+1|)/2 wherever that is above the
    # floor; the stopping rule guarantees a relative residual <= tol (1e-3).
    grid, source, model = setup_case
    tol, floor = 1e-3, 1e-6
    found = self_consistent_response(
        model,
        [16.0, 24.0],
        [source],
        tol=tol,
        amplitude_floor_m=floor,
    )
    resp, iterations, converged = found.response, found.iterations, found.converged
    assert converged and 1 < iterations <= 50 and found.residual <= tol
    # the amplitude the response was computed with is the computed one to tol on every
    # element in contact (and on the floor where the computed one is below it)
    contact = model.wall.normal_force_n > 0
    computed = np.maximum(element_amplitude(resp.displacement), floor)
    used = found.amplitude_m
    assert np.max(np.abs(computed - used)[contact] / used[contact]) <= tol
    x_final = element_amplitude(resp.displacement)
    # Re-solve with X = the computed amplitude: one more substitution moves it by <= ~tol.
    x = np.maximum(x_final, floor)
    damping = model.damping_per_length([16.0, 24.0], displacement_amplitude_m=x)
    again = solve(
        grid,
        [16.0, 24.0],
        top=model.top,
        bit=model.bit,
        sources=[source],
        damping_per_length=damping,
    )
    x_again = np.maximum(element_amplitude(again.displacement), floor)
    moving = x_again > floor
    # the map's slope is < 1, so the residual at the next step is below the last one (tol);
    # allow 2 tol for the product of both steps' residuals
    assert np.max(np.abs(x_again - x)[moving] / x[moving]) <= 2 * tol


def test_self_consistent_differs_from_fixed_amplitude(case, setup_case):
    # The assumed 0.5 in is far above the computed sub-mm amplitude: the self-consistent
    # damping is larger, so the response away from the source is smaller.
    grid, source, model = setup_case
    fixed = solve(
        grid,
        [16.0],
        top=model.top,
        bit=model.bit,
        sources=[source],
        damping_per_length=model.damping_per_length([16.0]),
    )
    found = self_consistent_response(model, [16.0], [source])
    assert found.converged
    assert np.abs(found.response.displacement[0, 0]) < np.abs(fixed.displacement[0, 0])


def test_vertical_hole_self_consistent_equals_fixed(case_mapping):
    # Source: no normal force in a vertical hole, so the Coulomb term is zero whatever X is
    # and both runs solve the same system: equal to rounding (1e-12).
    data = case_mapping("horizontal-aot")
    data["well"] = {
        "stations": [[0, 0, 0], [12000, 0, 0]],
        "hole_diameter": "8.5 in",
        "casing_shoe_md": "4000 ft",
    }
    vertical = case_from_mapping(data)
    grid = build_grid(vertical)
    model = dm.build_model(vertical)
    normal = model.wall.normal_force_n
    assert np.max(np.abs(normal)) < 1e-6 * grid.mass_per_length_kg_m.sum()
    index, comp = dm.aot_components(vertical)[0]
    source = Source(dm.aot_node(grid, index), dm.aot_force_n(vertical, comp))
    fixed = solve(
        grid,
        [16.0],
        top=model.top,
        bit=model.bit,
        sources=[source],
        damping_per_length=model.damping_per_length([16.0]),
    )
    found = self_consistent_response(model, [16.0], [source])
    assert found.converged and found.iterations == 1
    np.testing.assert_allclose(found.response.displacement, fixed.displacement, rtol=1e-12, atol=0)
    # and the AOT response's self-consistent default gives the fixed amplitude's response
    a = aot_response(vertical, amplitude="fixed")
    b = aot_response(vertical)
    assert b.amplitude == "self_consistent" and b.converged and b.iterations == (1,)
    np.testing.assert_allclose(b.displacement_m, a.displacement_m, rtol=1e-12)


def test_case_switch_runs_the_iteration(case, case_mapping):
    # aot.amplitude chooses: self_consistent (the default) iterates, fixed solves once
    r = aot_response(case)
    assert r.self_consistent and r.converged and r.iterations[0] > 1
    data = case_mapping("horizontal-aot")
    data["aot"] = {"amplitude": "fixed"}
    fixed = aot_response(case_from_mapping(data))
    assert not fixed.self_consistent and fixed.iterations == (1,) and fixed.residual == (0.0,)


@pytest.mark.parametrize("bad", [0.0, -3.0, float("nan")])
def test_bad_frequency(case, setup_case, bad):
    grid, source, model = setup_case
    with pytest.raises(InputError) as err:
        self_consistent_response(model, [bad], [source])
    assert err.value.where == "frequency_hz"


def test_bad_options(case, setup_case):
    grid, source, model = setup_case
    for kw, where in (
        ({"tol": 0.0}, "tol"),
        ({"max_iterations": 0}, "max_iterations"),
        ({"amplitude_floor_m": -1.0}, "amplitude_floor_m"),
    ):
        with pytest.raises(InputError) as err:
            self_consistent_response(model, [16.0], [source], **kw)
        assert err.value.where == where
    with pytest.raises(InputError):
        self_consistent_response(model, [16.0], [])
