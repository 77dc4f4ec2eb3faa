"""AOT analysis: nozzle force, Green's function, eq. 4.11 criterion, placement map, benefit.

Sources are named per test; tolerances are justified next to each assertion.
"""

from __future__ import annotations

import dataclasses

import matplotlib
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

matplotlib.use("Agg")

import drillwave.model as dm  # noqa: E402
from drillwave.analysis.aot import (  # noqa: E402
    aot,
    aot_benefit,
    aot_response,
    criterion,  # noqa: E402
    dynamic_fraction,
    dynamic_friction,
    element_force_amplitude,
)
from drillwave.attachments import Attachment  # noqa: E402
from drillwave.case import case_from_mapping  # noqa: E402
from drillwave.errors import InputError  # noqa: E402
from drillwave.frequency.elements import LineParameters, line_parameters  # noqa: E402
from drillwave.frequency.greens import greens_function  # noqa: E402
from drillwave.frequency.solve import (  # noqa: E402
    LumpedLoad,
    Source,
    node_dynamic_stiffness,
    solve,
)
from drillwave.mechanics.damping import damping_per_length  # noqa: E402
from drillwave.mechanics.torque_drag import torque_drag  # noqa: E402
from drillwave.string.builder import build_grid  # noqa: E402
from drillwave.units import convert  # noqa: E402


@pytest.fixture(scope="module")
def case(horizontal_aot_case):
    """The embedded horizontal-aot case (the suite's session fixture)."""
    return horizontal_aot_case


# --- nozzle force (Shor 2016 eq. 4.8-4.9, C_d squared, docs/models/errata.md) -----------------


def test_nozzle_force_matches_oilfield_hand_number(case):
    # Hand number (Robinson 2010 nozzle formula, oilfield units): 10 ppg, 500 gpm,
    # C_d = 0.95, A = 0.6 in^2: dP = 10 * 500^2 / (12032 * 0.95^2 * 0.6^2) = 639.52 psi;
    # F = dP * 7.0 in^2 = 4476.6 lbf.
    hand_lbf = 10 * 500**2 / (12032 * 0.95**2 * 0.6**2) * 7.0
    assert hand_lbf == pytest.approx(4476.6, abs=0.1)
    index, comp = dm.aot_components(case)[0]
    force_lbf = convert(dm.aot_force_n(case, comp), "N", "lbf")
    # 12032 is a rounded constant: the exact value from the unit definitions is 12033.9
    # (rho Q^2 / (2 A^2) in consistent units), 1.6e-4 relative; allow 3e-4.
    assert force_lbf == pytest.approx(hand_lbf, rel=3e-4)


# --- Green's function against engine.solve ------------------------------------------------------


def _random_line(rng, n=40):
    spring = np.zeros(n)
    spring[[7, 25]] = [3.0e6, 8.0e5]
    return LineParameters(
        length_m=rng.uniform(1.0, 12.0, n),
        stiffness=rng.uniform(2e8, 1.5e9, n),
        inertia_per_length=rng.uniform(20.0, 200.0, n),
        loss_factor=rng.uniform(0.0, 0.05, n),
        spring=spring,
    )


@pytest.mark.parametrize(
    "top,bit",
    [
        (Attachment.fixed(), Attachment.free()),
        (Attachment.spring_mass_damper(2e6, 1.5e4, 1e3), Attachment.spring_mass_damper(4e8)),
        (Attachment.free(), Attachment.fixed()),
    ],
)
def test_greens_function_matches_engine_solve(top, bit):
    # Source: the engine's projective chain solver (drillwave.frequency.solve.solve), a
    # different algorithm on the same line model. Both are exact up to rounding; 1e-9
    # relative to the field's maximum leaves ~1e3 of margin over the 1e-13 observed.
    rng = np.random.default_rng(7)
    p = _random_line(rng)
    f = np.array([0.7, 16.0, 95.0])
    c = rng.uniform(0.0, 80.0, (p.n_elements, f.size))
    loads = (LumpedLoad(3, mass=250.0, stiffness=1e5, damping=50.0), LumpedLoad(30, mass=40.0))
    nodes = [1, 7, 8, 20, 39]
    g = greens_function(p, f, nodes, top=top, bit=bit, loads=loads, damping_per_length=c)
    for col, j in enumerate(nodes):
        r = solve(
            p, f, top=top, bit=bit, sources=[Source(j, 1.0)], loads=loads, damping_per_length=c
        )
        for ours, theirs in ((g.displacement[:, col], r.displacement), (g.force[:, col], r.force)):
            scale = np.abs(theirs).max(axis=0)
            assert np.all(np.abs(ours - theirs).max(axis=0) <= 1e-9 * scale)


def test_greens_function_moving_spring_matches_engine_with_spring_in_place():
    # Source: engine.solve on the line with the spring actually placed below node j; the
    # Green's pass replaces element j on the fly. Tolerance as above.
    rng = np.random.default_rng(11)
    p = _random_line(rng)
    base = LineParameters(
        p.length_m, p.stiffness, p.inertia_per_length, p.loss_factor, np.zeros(p.n_elements)
    )
    top, bit = Attachment.spring_mass_damper(3e6, 2e4), Attachment.spring_mass_damper(1e8)
    f = np.array([5.0, 16.0])
    nodes = [2, 18, 38]
    g = greens_function(
        base,
        f,
        nodes,
        top=top,
        bit=bit,
        damping_per_length=12.0,
        moving_spring=2.0e6,
        moving_spring_loss_factor=0.03,
    )
    for col, j in enumerate(nodes):
        spring = np.zeros(p.n_elements)
        spring[j] = 2.0e6
        loss = p.loss_factor.copy()
        loss[j] = 0.03
        moved = LineParameters(p.length_m, p.stiffness, p.inertia_per_length, loss, spring)
        r = solve(moved, f, top=top, bit=bit, sources=[Source(j, 1.0)], damping_per_length=12.0)
        for ours, theirs in ((g.displacement[:, col], r.displacement), (g.force[:, col], r.force)):
            scale = np.abs(theirs).max(axis=0)
            assert np.all(np.abs(ours - theirs).max(axis=0) <= 1e-9 * scale)


def test_greens_function_on_case_grid_matches_engine(case, horizontal_aot_grid):
    # Source: engine.solve on the embedded case's grid (rig top, rock bit, case damping).
    grid = horizontal_aot_grid
    f = [16.0]
    model = dm.build_model(case)
    damping = damping_per_length(
        grid,
        "axial",
        f,
        model.damping.damping_model(),
        normal_force_n=np.full(grid.n_elements, 500.0),
        friction=model.wall.kinetic,
    )
    top, bit = model.top, model.bit
    nodes = [10, 200, dm.aot_node(grid, 2)]
    g = greens_function(grid, f, nodes, top=top, bit=bit, damping_per_length=damping)
    ns = node_dynamic_stiffness(
        grid, f, motion="axial", top=top, bit=bit, damping_per_length=damping
    )
    for col, j in enumerate(nodes):
        r = solve(grid, f, top=top, bit=bit, sources=[Source(j, 1.0)], damping_per_length=damping)
        scale = np.abs(r.displacement).max()
        assert np.abs(g.displacement[:, col] - r.displacement).max() <= 1e-9 * scale
        # driving point: U_j = 1 / (S_up + q + S_low), the same number
        assert abs(1 / ns.driving_point_stiffness(j)[0] - r.displacement[j, 0]) <= 1e-9 * scale


def test_greens_function_high_frequency_undamped_vertical_section(case_mapping):
    # Source: engine.solve (stable to 500 Hz on a 12 km string, tests/frequency/test_stability.py)
    # and Maxwell–Betti reciprocity G[i, j] = G[j, i]. The horizontal-aot case with the
    # material's default loss factor (0) and Coulomb damping only (no mud): the elements of the
    # vertical section carry no damping at all. At ω L / c = π, 2π of the joint elements (~270
    # and ~539 Hz) each of them sits at its own clamped-clamped resonance, where the former
    # end-stiffness recursion (a = Z_c coth γL, b = −Z_c / sinh γL) was singular and lost every
    # digit (1e-3 relative errors); 300 and 500 Hz in between. Tolerance 1e-9 of the field's
    # maximum as in the tests above (observed ~1e-14).
    mapping = case_mapping("horizontal-aot")
    del mapping["material"]["loss_factor"]
    mapping["damping"]["mud"] = False
    case = case_from_mapping(mapping)
    grid = build_grid(case)
    p = line_parameters(grid, "axial")
    joint = int(np.argmax(np.bincount(np.unique(p.length_m, return_inverse=True)[1])))
    e = int(np.flatnonzero(p.length_m == np.unique(p.length_m)[joint])[0])
    f1 = p.wave_speed_m_s[e] / (2 * p.length_m[e])
    f = np.array([f1, 300.0, 500.0, 2 * f1])
    assert 250.0 < f1 < 300.0
    model = dm.build_model(case)
    damping = model.damping_per_length(f)
    undamped = (damping[:, 0] == 0) & (p.loss_factor == 0)
    assert undamped[e] and undamped.mean() > 0.3
    top, bit = model.top, model.bit
    nodes = [10, 120, 200, dm.aot_node(grid, 2)]
    g = greens_function(p, f, nodes, top=top, bit=bit, damping_per_length=damping)
    for col, j in enumerate(nodes):
        r = solve(p, f, top=top, bit=bit, sources=[Source(j, 1.0)], damping_per_length=damping)
        for ours, theirs in ((g.displacement[:, col], r.displacement), (g.force[:, col], r.force)):
            scale = np.abs(theirs).max(axis=0)
            assert np.all(np.abs(ours - theirs).max(axis=0) <= 1e-9 * scale)
        assert np.allclose(g.force_above[:, col], r.force_above, rtol=0, atol=1e-9 * scale.max())
    for a, i in enumerate(nodes):
        for b, j in enumerate(nodes):
            gij, gji = g.displacement[i, b], g.displacement[j, a]
            assert np.all(np.abs(gij - gji) <= 1e-9 * np.abs(g.displacement[:, b]).max(axis=0))
    # the moving spring at the same frequencies (the shock sub turned into a beam, as the
    # placement map does): engine.solve with the spring in place below the source node
    k_spring = 3.5e6
    base = LineParameters(
        p.length_m, p.stiffness, p.inertia_per_length, p.loss_factor, np.zeros(p.n_elements)
    )
    nodes = [150, dm.aot_node(grid, 2)]
    gm = greens_function(
        base, f, nodes, top=top, bit=bit, damping_per_length=damping, moving_spring=k_spring
    )
    for col, j in enumerate(nodes):
        spring = np.zeros(p.n_elements)
        spring[j] = k_spring
        moved = LineParameters(p.length_m, p.stiffness, p.inertia_per_length, p.loss_factor, spring)
        r = solve(moved, f, top=top, bit=bit, sources=[Source(j, 1.0)], damping_per_length=damping)
        for ours, theirs in (
            (gm.displacement[:, col], r.displacement),
            (gm.force[:, col], r.force),
        ):
            scale = np.abs(theirs).max(axis=0)
            assert np.all(np.abs(ours - theirs).max(axis=0) <= 1e-9 * scale)


def test_greens_function_refuses_bad_nodes():
    p = _random_line(np.random.default_rng(1))
    with pytest.raises(InputError, match="clamped"):
        greens_function(p, [10.0], [0], top=Attachment.fixed(), bit=Attachment.free())
    with pytest.raises(InputError, match="source nodes"):
        greens_function(
            p,
            [10.0],
            [p.n_elements],
            top=Attachment.fixed(),
            bit=Attachment.free(),
            moving_spring=1e6,
        )


# --- eq. 4.11 criterion ------------------------------------------------------------------------


def test_criterion_hand_computed_small_string():
    # Hand-computed, three elements. Forces just below / above nodes 0..3:
    below = np.array([100.0, 40.0, 30.0, 0.0])
    above = np.array([0.0, 60.0, 10.0, 50.0])
    # element force = mean of |F| at its two ends: (100+60)/2, (40+10)/2, (30+50)/2
    el = element_force_amplitude(below, above)
    assert el.tolist() == [80.0, 25.0, 40.0]
    normal = np.array([100.0, 100.0, 0.0])
    mu_s = np.array([0.8, 0.3, 0.4])
    # mu_s Fn = 80, 30, 0  ->  80 >= 80 yes, 25 >= 30 no, 40 >= 0 yes
    dyn = dynamic_friction(el, normal, mu_s)
    assert dyn.tolist() == [True, False, True]
    # length-weighted: (2 + 5) / (2 + 3 + 5)
    assert dynamic_fraction(dyn, [2.0, 3.0, 5.0]) == pytest.approx(0.7, abs=1e-15)
    # Only elements in wall contact count when the normal force is given: element 3 has
    # N = 0, so the fraction is 2 / (2 + 3).
    assert dynamic_fraction(dyn, [2.0, 3.0, 5.0], normal) == pytest.approx(0.4, abs=1e-15)
    assert dynamic_fraction(dyn, [2.0, 3.0, 5.0], [0.0, 0.0, 0.0]) == 1.0


def test_response_criterion_is_eq_4_11_of_the_engine_fields(case, horizontal_aot_grid):
    # Agreement with a direct engine solve at the case's operating point, criterion by hand:
    # eq. 4.11 per element (criterion "element") and per stand (the default), with Shor's
    # model: the point force of eq. 4.6 and Coulomb damping at the assumed amplitude.
    shor = {"amplitude": "fixed", "force_model": "external"}
    r = aot_response(case, criterion="element", **shor)
    stand = aot_response(case, **shor)
    grid = horizontal_aot_grid
    index, comp = dm.aot_components(case)[0]
    node = dm.aot_node(grid, index)
    model = dm.build_model(case)
    np.testing.assert_array_equal(model.wall.normal_force_n, r.normal_force_n)
    damping = model.damping_per_length([r.aot_frequency_hz[0]])
    s = solve(
        grid,
        [r.aot_frequency_hz[0]],
        top=model.top,
        bit=model.bit,
        sources=[Source(node, r.aot_force_n[0])],
        damping_per_length=damping,
    )
    el = 0.5 * (np.abs(s.force[:-1, 0]) + np.abs(s.force_above[1:, 0]))
    # same solve, same numbers: only rounding differs
    np.testing.assert_allclose(r.element_force_n, el, rtol=1e-12)
    np.testing.assert_array_equal(r.dynamic, el >= r.static_friction * r.normal_force_n)
    # one stand of the case's 31 ft joints: mu_s N' (3 x 31 ft)
    assert stand.criterion == "stand" and stand.reference_length_m == pytest.approx(3 * 31 * 0.3048)
    per_length = r.normal_force_n / grid.length_m
    np.testing.assert_array_equal(
        stand.dynamic, el >= r.static_friction * per_length * stand.reference_length_m
    )
    np.testing.assert_allclose(
        r.acceleration_m_s2, (2 * np.pi * 16.0) ** 2 * np.abs(s.displacement[:, 0]), rtol=1e-12
    )
    js = r.to_json()
    for key in (
        "md_m",
        "displacement_m",
        "force_n",
        "normal_force_n",
        "dynamic",
        "dynamic_fraction",
        "aot_force_n",
        "aot_frequency_hz",
        "acceleration_m_s2",
    ):
        assert key in js
    assert 0.0 <= js["dynamic_fraction"] <= 1.0
    r.plot()
    r.plot(units="oilfield")


def test_two_aots_at_different_frequencies_add_amplitudes(case_mapping):
    # Superposition bound of the module docstring: |U| is the sum of the per-frequency
    # amplitudes, each frequency solved with its own tool only.
    data = case_mapping("horizontal-aot")
    string = data["string"]
    extra = dict(string[2], name="AOT2", frequency="19 Hz", force="3000 lbf")
    extra.pop("nozzles")  # given a force, the second tool has no nozzles (one or the other)
    data["string"] = [string[0], extra, *string[1:]]
    two = case_from_mapping(data)
    r = aot_response(two)
    assert r.frequency_hz.tolist() == [16.0, 19.0]
    np.testing.assert_allclose(r.displacement_m, np.abs(r.displacement).sum(axis=1))
    assert len(r.to_json()["aot_force_n"]) == 2


# --- placement map -----------------------------------------------------------------------------


@pytest.mark.parametrize(
    "options",
    [{}, {"amplitude": "fixed", "force_model": "external"}],
    ids=["defaults", "shor"],
)
def test_placement_home_position_equals_response(case, options):
    # Agreement between the Green's-function map and the engine response at the tool's home
    # position (with_shock_sub moves the spring back exactly there): same fraction. With the
    # defaults (force pair, self-consistent amplitude) both run the same iteration from the
    # same start, the map on the batched columns and the response on engine solves: equal to
    # the round-off the iterations carry (1e-9 of a fraction, observed ~1e-15).
    depth = case.bit_depth_m
    home = sum(c.length for c in case.string[3:])
    p = aot(case, bit_depths_m=[depth], aot_distances_m=[home, 600.0], **options)
    r = aot_response(case, **options)
    assert p.node_distance_m[0, 0] == pytest.approx(home, abs=1e-6)
    assert p.dynamic_fraction[0, 0] == pytest.approx(r.dynamic_fraction, abs=1e-9)
    assert p.iterations[0, 0] == r.iterations[0]
    js = p.to_json()
    assert np.shape(js["dynamic_fraction"]) == (1, 2)
    assert len(js["best_distance_m"]) == 1
    p.plot()


def test_placement_default_grid(case):
    p = aot(case)
    assert p.dynamic_fraction.shape == (criterion.PLACEMENT_DEPTHS, criterion.PLACEMENT_DISTANCES)
    assert min(p.dynamic_fraction.shape) >= 20  # the issue asks for at least 20 x 20
    assert p.move == "with_shock_sub"
    # defaults: depths from the first survey point at >= 80 deg (80 deg is reached at
    # 4400 + 800 ft, 90 deg at 5300 ft) to TD (10300 ft); distances from the BHA up
    assert convert(5200.0, "ft", "m") - 1e-6 <= p.bit_depth_m[0] <= convert(5300.0, "ft", "m")
    assert p.bit_depth_m[-1] == pytest.approx(convert(10300.0, "ft", "m"), rel=1e-9)
    assert p.aot_distance_m[0] == pytest.approx(sum(c.length for c in case.string[3:]))
    assert np.all((p.dynamic_fraction >= 0) & (p.dynamic_fraction <= 1))
    assert set(p.best_distance_m) <= set(p.aot_distance_m)


@settings(
    max_examples=12, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture]
)
@given(st.floats(500.0, 2e5), st.floats(1.01, 5.0))
def test_placement_fraction_bounded_and_monotone_in_force(case, force, factor):
    # Property (linear response with fixed equivalent-linear damping): the set of elements
    # meeting |F| >= mu_s Fn only grows with the force, so the fraction never falls.
    kw = {
        "bit_depths_m": [2000.0, 3000.0],
        "aot_distances_m": [50.0, 300.0, 900.0],
        "amplitude": "fixed",
    }
    lo = aot(case, force_n=force, **kw).dynamic_fraction
    hi = aot(case, force_n=force * factor, **kw).dynamic_fraction
    assert np.all((lo >= 0) & (lo <= 1)) and np.all((hi >= 0) & (hi <= 1))
    assert np.all(hi >= lo)


def test_placement_move_source_only(case):
    p = aot(
        case,
        bit_depths_m=[2500.0],
        aot_distances_m=[100.0, 400.0],
        move="source",
        force_model="external",
    )
    assert p.move == "source"
    assert np.all((p.dynamic_fraction >= 0) & (p.dynamic_fraction <= 1))


def test_placement_bad_input(case):
    with pytest.raises(InputError) as err:
        aot(case, bit_depths_m=[2500.0], aot_distances_m=[10.0])
    assert err.value.parameter == "aot_distances_m"
    with pytest.raises(InputError) as err:
        aot(case, bit_depths_m=[2500.0], aot_distances_m=[2500.0])
    assert err.value.parameter == "aot_distances_m"
    for bad in (0.0, -5.0, float("nan")):
        with pytest.raises(InputError) as err:
            aot(case, force_n=bad)
        assert err.value.parameter == "force_n"
    with pytest.raises(InputError) as err:
        aot(case, move="teleport")
    assert err.value.parameter == "move"
    with pytest.raises(InputError):
        aot(case, bit_depths_m=[1e5])


def test_no_aot_is_an_input_error(vibounce_case):
    with pytest.raises(InputError) as err:
        aot_response(vibounce_case)
    assert err.value.where == "string"


# --- benefit -----------------------------------------------------------------------------------


def _sliding_hookload(case, grid, cased, open_hole):
    res = torque_drag(
        grid,
        mud_density_kg_m3=case.fluid.density,
        friction_cased=cased,
        friction_open_hole=open_hole,
        wob_n=case.operation.wob,
        modes=("sliding",),
    )
    return res.hookload_n["sliding"]


def test_benefit_limits_equal_kinetic_and_static_torque_drag(case, horizontal_aot_grid):
    # Source: the torque-and-drag module's sliding hookload with scalar factors.
    r = aot_response(case)
    grid = horizontal_aot_grid
    fr = case.friction
    kinetic = _sliding_hookload(case, grid, fr.cased, fr.open_hole)
    static = _sliding_hookload(case, grid, fr.static_cased, fr.static_open_hole)
    ones, zeros = np.ones(r.dynamic.size), np.zeros(r.dynamic.size)
    all_dyn = aot_benefit(
        case, response=dataclasses.replace(r, dynamic=ones > 0, dynamic_share=ones)
    )
    none_dyn = aot_benefit(
        case, response=dataclasses.replace(r, dynamic=zeros > 0, dynamic_share=zeros)
    )
    # same soft-string recursion with the same numbers: rounding only
    assert all_dyn.hookload_with_n == pytest.approx(kinetic, rel=1e-12)
    assert none_dyn.hookload_with_n == pytest.approx(static, rel=1e-12)
    assert none_dyn.hookload_without_n == pytest.approx(static, rel=1e-12)
    # without any dynamic element the tool transfers exactly the case's WOB (root to 1e-6 N)
    assert none_dyn.wob_with_n == pytest.approx(case.operation.wob, abs=1e-3)
    b = aot_benefit(case, response=r)
    assert b.wob_with_n > b.wob_without_n
    assert b.hookload_with_n > b.hookload_without_n
    b.plot()
    assert set(b.to_json()) >= {"wob_n", "hookload_n", "slack_off_n"}


# --- mesh-independent criterion and the best distance ----------------------------------------


def test_friction_limit_per_stand_and_per_element():
    # Hand numbers: two elements of 10 m and 5 m with 1000 N and 500 N of wall force (100 N/m
    # each), mu_s = 0.3. Per element (eq. 4.11): 300 N and 150 N; per 27 m stand: 810 N both.
    normal, length, mu = np.array([1000.0, 500.0]), np.array([10.0, 5.0]), np.array([0.3, 0.3])
    np.testing.assert_allclose(
        criterion.friction_limit_n(normal, length, mu, criterion="element", reference_length_m=27),
        [300.0, 150.0],
    )
    np.testing.assert_allclose(
        criterion.friction_limit_n(normal, length, mu, criterion="stand", reference_length_m=27),
        [810.0, 810.0],
    )
    with pytest.raises(InputError) as err:
        criterion.friction_limit_n(normal, length, mu, criterion="joint", reference_length_m=27)
    assert err.value.parameter == "criterion"


def test_best_distance_is_the_shortest_near_the_best():
    # Exact small case: a flat optimum at 0.80 / 0.805 picks the shorter 100 m (within 1 %);
    # the 5 % band is the run of neighbours with a fraction >= 0.76475 around it: 150 m
    # (0.7) breaks it, so the band is 100-100 m, not 100-250 m.
    distances = [50.0, 100.0, 150.0, 200.0, 250.0]
    fraction = np.array(
        [[0.5, 0.8, 0.7, 0.805, 0.77], [0.9, 0.1, 0.1, 0.1, 0.1], [0.79, 0.8, 0.78, 0.5, 0.8]]
    )
    best, band = criterion.best_distances(fraction, distances)
    np.testing.assert_array_equal(best, [100.0, 50.0, 100.0])  # 0.79 is not within 1 % of 0.8
    np.testing.assert_array_equal(band, [[100.0, 100.0], [50.0, 50.0], [50.0, 150.0]])


def test_quasi_static_reach_by_hand():
    # Hand numbers: five 10 m elements with static friction 100, 200, 0, 300, 400 N
    # (mu_s F_n); a 250 N tool at node 2. Above: 200 N drags element 1 fully (10 m), 50 N of
    # element 0's 100 N gives 5 m more -> 15 m. Below: element 2 is free (0 N, 10 m), element 3
    # takes 250 of 300 N -> 10 + 10 * 250 / 300 m.
    normal = np.array([100.0, 200.0, 0.0, 300.0, 400.0])
    above, below = criterion.quasi_static_reach(normal, np.ones(5), np.full(5, 10.0), 2, 250.0)
    assert above == pytest.approx(15.0, abs=1e-12)
    assert below == pytest.approx(10.0 + 10.0 * 250.0 / 300.0, abs=1e-12)
    # a force larger than all the friction drags the whole string on that side
    above, below = criterion.quasi_static_reach(normal, np.ones(5), np.full(5, 10.0), 2, 1e4)
    assert (above, below) == (20.0, 30.0)
