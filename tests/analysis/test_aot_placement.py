"""AOT placement: the force pair across the shock sub, the self-consistent Coulomb amplitude
of the placement map, the freed length per element, the stable best distance, the friction
relief and the findings (issue 7, part 1).

Sources are named per test; tolerances are justified next to each assertion.
"""

from __future__ import annotations

import numpy as np
import pytest

import drillwave.model as dm
from drillwave.analysis.aot import aot, aot_benefit, aot_response, criterion
from drillwave.analysis.coulomb import (
    AOT_TOLERANCE,
    contact_elements,
    element_amplitude,
    self_consistent_columns,
    self_consistent_response,
)
from drillwave.attachments import Attachment
from drillwave.case import case_from_mapping
from drillwave.errors import InputError
from drillwave.frequency.elements import LineParameters
from drillwave.frequency.greens import greens_columns, greens_function, upper_part
from drillwave.frequency.solve import Source, solve


@pytest.fixture(scope="module")
def case(horizontal_aot_case):
    """The embedded horizontal-aot case (the suite's session fixture)."""
    return horizontal_aot_case


@pytest.fixture(scope="module")
def default_depths(case):
    """The default placement map's 20 bit depths (from the first point at 80° to TD)."""
    return aot(case, aot_distances_m=[100.0], amplitude="fixed").bit_depth_m


def _random_line(rng, n=40):
    return LineParameters(
        length_m=rng.uniform(1.0, 12.0, n),
        stiffness=rng.uniform(2e8, 1.5e9, n),
        inertia_per_length=rng.uniform(20.0, 200.0, n),
        loss_factor=rng.uniform(0.0, 0.05, n),
        spring=np.zeros(n),
    )


def _shock_sub_moving(model, tool):
    """The model's line with its shock sub a beam, and the spring that moves with the tool."""
    p = model.line
    e = model.grid.components[tool.index + 1].first_element
    spring = p.spring.copy()
    k, eta = float(spring[e]), float(p.loss_factor[e])
    spring[e] = 0.0
    line = LineParameters(
        p.length_m, p.stiffness, p.inertia_per_length, p.loss_factor, spring, p.node_mass
    )
    return line, {"moving_spring": k, "moving_spring_loss_factor": eta}


# --- the force pair across the moving spring (frequency/greens.py) ---------------------------


@pytest.mark.parametrize("source", ["force", "pair"])
def test_greens_pair_matches_engine_with_both_forces(source):
    # Source: engine.solve on the line with the spring placed below node j and the pair as two
    # external forces, −1 at j and +1 at j + 1 (the Green's column is the displacement-jump
    # formula of the module docstring, a different derivation). Exact up to rounding: 1e-9
    # of the field's maximum leaves ~1e6 of margin over the ~1e-15 observed.
    rng = np.random.default_rng(11)
    base = _random_line(rng)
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
        source=source,
    )
    for col, j in enumerate(nodes):
        spring = np.zeros(base.n_elements)
        spring[j] = 2.0e6
        loss = base.loss_factor.copy()
        loss[j] = 0.03
        moved = LineParameters(base.length_m, base.stiffness, base.inertia_per_length, loss, spring)
        sources = [Source(j, 1.0)] if source == "force" else [Source(j, -1.0), Source(j + 1, 1.0)]
        r = solve(moved, f, top=top, bit=bit, sources=sources, damping_per_length=12.0)
        for ours, theirs in (
            (g.displacement[:, col], r.displacement),
            (g.force[:, col], r.force),
            (g.force_above[:, col], r.force_above),
        ):
            scale = np.abs(theirs).max(axis=0)
            assert np.all(np.abs(ours - theirs).max(axis=0) <= 1e-9 * scale)


def test_rigid_shock_sub_cancels_the_pair_exactly():
    # Closed form: across a rigid link (moving_spring = inf) the pair's displacement jump
    # δ = 1/k is 0, so nothing outside the link moves: U == 0 exactly and the only internal
    # force is the pair itself, carried by the link (1 at its two ends). For a stiff spring the
    # field is δ-linear: k·|U| tends to a constant (1e12 -> 1e14 N/m: equal to 1e-3).
    rng = np.random.default_rng(3)
    p = _random_line(rng)
    top, bit = Attachment.spring_mass_damper(3e6, 2e4), Attachment.spring_mass_damper(1e8)
    nodes = [2, 18, 38]
    kw = {"top": top, "bit": bit, "damping_per_length": 12.0, "source": "pair"}
    g = greens_function(p, [5.0, 16.0], nodes, moving_spring=np.inf, **kw)
    assert np.all(g.displacement == 0)
    for col, j in enumerate(nodes):
        inside = np.zeros(p.n_elements + 1, dtype=bool)
        inside[j] = True  # force just below node j: in the link
        assert np.all(g.force[inside, col] == 1.0) and np.all(g.force[~inside, col] == 0)
        assert np.all(g.force_above[j + 1, col] == 1.0)
    stiff = [
        k * np.abs(greens_function(p, [16.0], nodes, moving_spring=k, **kw).displacement).max()
        for k in (1e12, 1e14)
    ]
    assert stiff[1] == pytest.approx(stiff[0], rel=1e-3)


def test_greens_columns_are_single_columns_of_their_own_damping():
    # Agreement: column c of the batched sweeps equals greens_function on the line damped by
    # column c alone (the same engine sweeps, the same arithmetic): 1e-12 of the maximum.
    rng = np.random.default_rng(5)
    p = _random_line(rng)
    top, bit = Attachment.spring_mass_damper(3e6, 2e4), Attachment.spring_mass_damper(1e8)
    nodes = [3, 17, 30]
    c = rng.uniform(0.0, 50.0, (p.n_elements, len(nodes)))
    for source in ("force", "pair"):
        kw = {"moving_spring": 2e6, "moving_spring_loss_factor": 0.04, "source": source}
        g = greens_columns(p, 16.0, nodes, top=top, bit=bit, damping_per_source=c, **kw)
        for col, j in enumerate(nodes):
            one = greens_function(
                p, [16.0], [j], top=top, bit=bit, damping_per_length=c[:, col], **kw
            )
            scale = np.abs(one.displacement).max()
            assert np.abs(g.displacement[:, col] - one.displacement[:, 0]).max() <= 1e-12 * scale
            scale = np.abs(one.force_above).max()
            assert np.abs(g.force_above[:, col] - one.force_above[:, 0]).max() <= 1e-12 * scale


def test_upper_part_reduction_is_exact(case):
    # Agreement: the string above the first contact element reduced to its dynamic stiffness
    # (greens.upper_part) gives the same fields as the sweeps over the whole string (the
    # same physics, the upper fields rebuilt by the engine's ratios): 1e-10 of the maximum.
    model = dm.build_model(case)
    (tool,) = model.aots
    line, kw = _shock_sub_moving(model, tool)
    first = int(np.argmax(contact_elements(model)))
    nodes = np.arange(first + 10, first + 70, 3)
    x = np.random.default_rng(1).uniform(1e-5, 1e-3, (model.n_elements, nodes.size))
    damping = model.damping_per_length(np.full(nodes.size, 16.0), displacement_amplitude_m=x)
    up = upper_part(
        line, 16.0, first, top=model.top, bit=model.bit, damping_per_length=damping[:, :1]
    )
    for source in ("force", "pair"):
        args = (line, 16.0, nodes)
        common = {"top": model.top, "bit": model.bit, "damping_per_source": damping, **kw}
        whole = greens_columns(*args, source=source, **common)
        cut = greens_columns(*args, source=source, upper=up, **common)
        for name in ("displacement", "force", "force_above"):
            a, b = getattr(whole, name), getattr(cut, name)
            assert np.abs(a - b).max() <= 1e-10 * np.abs(a).max()


# --- self-consistent amplitude (analysis/coulomb.py) ------------------------------------------


def test_self_consistent_amplitude_equals_the_computed_one(case, default_depths):
    # Must-hold of issue 7: the amplitude each element's Coulomb damping is formed with equals
    # the amplitude the model computes there within 5 % on every element in contact, for every
    # position of the placement map (the iteration aims at 1 %); elements whose computed
    # amplitude is below the floor are stuck and sit on the floor. Recomputed here from the
    # returned fields, not from the iteration's own bookkeeping.
    for depth in default_depths[[2, 12, 19]]:
        model = dm.build_model(case, bit_depth_m=float(depth))
        (tool,) = model.aots
        line, kw = _shock_sub_moving(model, tool)
        grid = model.grid
        distances = np.linspace(60.0, 1400.0, 24)
        nodes = np.argmin(np.abs(grid.node_md_m[None, :] - (depth - distances)[:, None]), axis=1)
        nodes = np.minimum(nodes, tool.node)
        sol = self_consistent_columns(
            model, tool.frequency_hz, nodes, tool.force_n, line=line, source="pair", **kw
        )
        assert np.all(sol.converged)
        contact = contact_elements(model)
        computed = element_amplitude(sol.greens.displacement[:, :, 0]) * tool.force_n
        used = sol.amplitude_m
        floor = 1e-6
        stuck = computed <= floor
        assert np.all(used[contact & stuck.all(axis=1)] == pytest.approx(floor, rel=1e-12))
        moving = contact[:, None] & ~stuck
        error = np.abs(computed - used)[moving] / used[moving]
        assert error.max() <= AOT_TOLERANCE <= 0.05
        # and the fields are those of the line damped with that amplitude (engine solve)
        c = 7
        spring = line.spring.copy()
        spring[nodes[c]] = kw["moving_spring"]
        loss = line.loss_factor.copy()
        loss[nodes[c]] = kw["moving_spring_loss_factor"]
        moved = LineParameters(
            line.length_m, line.stiffness, line.inertia_per_length, loss, spring, line.node_mass
        )
        damping = model.damping_per_length(
            [tool.frequency_hz], displacement_amplitude_m=used[:, c : c + 1]
        )
        direct = solve(
            moved,
            [tool.frequency_hz],
            top=model.top,
            bit=model.bit,
            sources=[Source(nodes[c], -tool.force_n), Source(nodes[c] + 1, tool.force_n)],
            damping_per_length=damping,
        )
        # same system, two algorithms: 1e-9 of the field's maximum
        scale = np.abs(direct.displacement).max()
        assert (
            np.abs(
                sol.greens.displacement[:, c, 0] * tool.force_n - direct.displacement[:, 0]
            ).max()
            <= 1e-9 * scale
        )


def test_placement_map_reports_its_iteration(case, default_depths):
    # The map's record: every position converged (residual <= 1 %, inside the must-hold 5 %),
    # iterations >= 2 where there is something to iterate, and the JSON carries both.
    p = aot(case, bit_depths_m=default_depths[[4, 15]])
    assert p.amplitude == "self_consistent" and p.force_model == "pair"
    assert p.converged and p.residual.max() <= AOT_TOLERANCE
    assert p.iterations.min() >= 2
    js = p.to_json()
    assert js["converged"] is True and js["max_residual"] <= AOT_TOLERANCE
    assert np.shape(js["iterations"]) == p.dynamic_fraction.shape
    assert js["force_model"] == "pair" and js["amplitude"] == "self_consistent"
    fixed = aot(case, bit_depths_m=default_depths[[4, 15]], amplitude="fixed")
    assert np.all(fixed.iterations == 1) and fixed.to_json()["max_residual"] == 0.0


def test_floor_does_not_move_the_map(case, default_depths):
    # The documented floor (1 µm, where the string sticks): from 0.1 µm to 10 µm the map of
    # four depths changes by at most 0.005 (measured 0.004) and the best distances not at all.
    depths = default_depths[[3, 8, 17, 19]]
    ref = aot(case, bit_depths_m=depths)
    for floor in ("1e-7 m", "1e-5 m"):
        other = aot(case.replace(aot={"amplitude_floor": floor}), bit_depths_m=depths)
        assert np.abs(other.dynamic_fraction - ref.dynamic_fraction).max() <= 0.005
        np.testing.assert_array_equal(other.best_distance_m, ref.best_distance_m)


# --- mesh convergence of the map and of the best distance -----------------------------------


def test_placement_converges_with_the_mesh(case, default_depths):
    # Must-hold of issue 7: 30 -> 15 -> 7.5 ft elements change the placement map by <= 0.02 on
    # average and the best distance by <= one position step (the default 60 distances), with
    # the default model (stand criterion, force pair, self-consistent amplitude). Four of the
    # default depths, among them those where the former definition (the shortest within 1 %
    # of the best) jumped by up to 31 steps: measured 0.005 / 0.004 and 1 / 1 step.
    depths = default_depths[[3, 8, 17, 19]]
    maps = {
        ft: aot(case.replace(grid={"element_length": f"{ft} ft"}), bit_depths_m=depths)
        for ft in (30.0, 15.0, 7.5)
    }
    step = float(np.diff(maps[30.0].aot_distance_m)[0])
    for a, b in ((30.0, 15.0), (15.0, 7.5)):
        assert np.mean(np.abs(maps[a].dynamic_fraction - maps[b].dynamic_fraction)) <= 0.02
        shift = np.abs(maps[a].best_distance_m - maps[b].best_distance_m)
        assert shift.max() <= step * (1 + 1e-9)


def test_dynamic_share_by_hand():
    # Hand numbers: |F| linear along each element between its ends (100 -> 50 N) against a
    # 75 N limit: half the element is freed; both ends above: all; both below: none; equal
    # ends exactly at the limit: all. 'element' (eq. 4.11 as printed) is all or nothing by the
    # mean, 75 >= 75.
    top = np.array([100.0, 200.0, 10.0, 75.0])
    bottom = np.array([50.0, 90.0, 20.0, 75.0])
    limit = np.array([75.0, 75.0, 75.0, 75.0])
    np.testing.assert_allclose(
        criterion.dynamic_share(top, bottom, limit, criterion="stand"), [0.5, 1.0, 0.0, 1.0]
    )
    np.testing.assert_array_equal(
        criterion.dynamic_share(top, bottom, limit, criterion="element"), [1.0, 1.0, 0.0, 1.0]
    )
    # fraction: shares weighted by length over the contact elements
    share = np.array([0.5, 1.0, 0.0, 1.0])
    frac = criterion.dynamic_fraction(share, [2.0, 4.0, 4.0, 1.0], [1.0, 1.0, 1.0, 0.0])
    assert frac == pytest.approx((1.0 + 4.0) / 10.0, abs=1e-15)


def test_best_distance_on_the_averaged_score_by_hand():
    # Hand numbers, 10 m apart, a 20 m window (each score the mean of the point and its two
    # neighbours, one at the ends): a single-point spike (0.9 at 40 m) no longer wins over a
    # broad optimum (0.8, 0.8, 0.8 at 70-90 m):
    distance = np.arange(0.0, 100.0, 10.0)
    fraction = np.array([[0.1, 0.2, 0.3, 0.2, 0.9, 0.2, 0.5, 0.8, 0.8, 0.8]])
    score = criterion.placement_score(fraction, distance, 20.0)
    np.testing.assert_allclose(score[0, 4], (0.2 + 0.9 + 0.2) / 3)
    np.testing.assert_allclose(score[0, 9], (0.8 + 0.8) / 2)
    best, band = criterion.best_distances(fraction, distance, window_m=20.0)
    assert best[0] == 80.0  # scores 0.7 (70 m), 0.8 (80 m), 0.8 (90 m)
    np.testing.assert_array_equal(band[0], [80.0, 90.0])  # 0.7 < 0.95 * 0.8
    best0, _ = criterion.best_distances(fraction, distance)  # without the window: the spike
    assert best0[0] == 40.0


# --- the force model and its errors -------------------------------------------------------------


def test_pair_and_external_responses_and_their_bit_amplitudes(case):
    # The two force models at the case's operating point, each agreeing with a direct engine
    # solve of its own sources on the case's line with its own damping (1e-9 of the maximum).
    # The pair drives the BHA below the shock sub directly: its bit amplitude is ~20x the point
    # force's with the fixed 0.5 in amplitude (measured 20.7, the 20x), and the point
    # force's self-consistent response dies in the stuck BHA (measured ~5e6x less).
    model = dm.build_model(case)
    (tool,) = model.aots
    node_below = model.grid.components[tool.index + 1].last_element
    bits = {}
    for amplitude in ("fixed", "self_consistent"):
        for forces in ("pair", "external"):
            r = aot_response(case, amplitude=amplitude, force_model=forces)
            sources = (
                [Source(tool.node, -tool.force_n), Source(node_below, tool.force_n)]
                if forces == "pair"
                else [Source(tool.node, tool.force_n)]
            )
            damping = model.damping_per_length(
                [tool.frequency_hz], displacement_amplitude_m=r.amplitude_m
            )
            direct = solve(
                model.grid,
                [tool.frequency_hz],
                top=model.top,
                bit=model.bit,
                sources=sources,
                damping_per_length=damping,
            )
            scale = np.abs(direct.displacement).max()
            assert np.abs(r.displacement[:, 0] - direct.displacement[:, 0]).max() <= 1e-9 * scale
            bits[amplitude, forces] = r.displacement_m[-1]
    assert 15.0 < bits["fixed", "pair"] / bits["fixed", "external"] < 30.0
    assert bits["self_consistent", "pair"] / bits["self_consistent", "external"] > 1e3


def test_force_model_rules(case, case_mapping):
    # Defaults and refusals: pair with a shock sub below the AOT, external without one; a pair
    # asked for without a shock sub, or with the shock sub left behind (move 'source'), is an
    # InputError naming what to change.
    assert aot_response(case).force_model == "pair"
    data = case_mapping("horizontal-aot")
    data["string"] = [c for c in data["string"] if c["kind"] != "shock_sub"]
    bare = case_from_mapping(data)
    assert aot_response(bare).force_model == "external"
    with pytest.raises(InputError) as err:
        aot_response(bare, force_model="pair")
    assert err.value.parameter == "force_model" and "shock sub" in str(err.value)
    data["aot"] = {"force_model": "pair"}
    with pytest.raises(InputError) as err:
        aot_response(case_from_mapping(data))
    assert err.value.where == "aot.force_model"
    moved_alone = aot(case, bit_depths_m=[2500.0], aot_distances_m=[100.0], move="source")
    assert moved_alone.force_model == "external"  # the shock sub stays: no pair by default
    with pytest.raises(InputError) as err:
        aot(
            case,
            bit_depths_m=[2500.0],
            aot_distances_m=[100.0],
            move="source",
            force_model="pair",
        )
    assert err.value.parameter == "move"
    for bad, parameter in (
        ({"amplitude": "guess"}, "amplitude"),
        ({"force_model": "x"}, "force_model"),
    ):
        with pytest.raises(InputError) as err:
            aot_response(case, **bad)
        assert err.value.parameter == parameter


# --- friction relief and the findings ------------------------------------------------------------


def test_friction_relief_is_the_wob_and_hookload_gain_in_a_straight_hole(case_mapping):
    # Closed form: in a straight inclined hole the soft-string normal force is w sinθ per
    # length whatever the tension (no curvature term), so freeing a share s of an element
    # lowers the sliding drag by s (μ_s − μ_k) F_n: the hookload at the same WOB and the WOB
    # at the same slack-off both gain exactly Σ s (μ_s − μ_k) F_n (root of the WOB to 1e-6 N).
    data = case_mapping("horizontal-aot")
    data["well"] = {
        "stations": [[0, 60, 45], [12000, 60, 45]],
        "hole_diameter": "8.5 in",
        "casing_shoe_md": "1000 ft",
    }
    slant = case_from_mapping(data)
    b = aot_benefit(slant)
    assert b.friction_relief_n > 100.0  # something is freed
    gain = b.hookload_with_n - b.hookload_without_n
    assert gain == pytest.approx(b.friction_relief_n, rel=1e-9)
    assert b.wob_with_n - b.wob_without_n == pytest.approx(b.friction_relief_n, rel=1e-6)
    r = b.response
    wall = dm.build_model(slant).wall
    hand = np.sum(r.dynamic_share * (wall.static - wall.kinetic) * wall.normal_force_n)
    assert r.friction_relief_n == pytest.approx(hand, rel=1e-12)


def test_summaries_state_the_findings_and_the_assumptions(case, default_depths):
    # The summary lines an engineer acts on: per depth the AOT distance, its band, the share
    # freed and the friction removed; and how they were computed (criterion, force model,
    # amplitude rule with its iterations and convergence).
    p = aot(case, bit_depths_m=default_depths[[10, 19]])
    text = p.summary()
    lines = text.splitlines()
    assert "criterion: static friction over 93 ft of string" in text
    assert "AOT force: pair" in text
    assert "Coulomb amplitude: self-consistent" in text and "converged" in text
    per_depth = [line for line in lines if line.startswith("  bit at ")]
    assert len(per_depth) == 2
    for line in per_depth:
        assert "above the bit (within 5 %:" in line and "static friction removed" in line
        assert "klbf" in line and "ft" in line
    assert "kN" in p.summary(units="si")
    fixed = aot(case, bit_depths_m=default_depths[[19]], amplitude="fixed", force_model="external")
    assert "fixed at 0.5 in" in fixed.summary() and "eq. 4.6" in fixed.summary()
    r = aot_response(case)
    assert "AOT force: pair" in r.summary() and "static friction removed" in r.summary()
    b = aot_benefit(case, response=r)
    assert "Coulomb amplitude: self-consistent" in b.summary()
    p.plot()
    r.plot()
    b.plot()


def test_single_column_iteration_is_the_response_iteration(case):
    # Agreement: the batched column iteration and the engine-solve iteration of one source run
    # the same fixed-point map from the same start: same solves, same amplitude (1e-9 relative,
    # the round-off of two algorithms carried through the iteration).
    model = dm.build_model(case)
    (tool,) = model.aots
    below = model.grid.components[tool.index + 1].last_element
    found = self_consistent_response(
        model,
        [tool.frequency_hz],
        [Source(tool.node, -tool.force_n), Source(below, tool.force_n)],
        tol=AOT_TOLERANCE,
        initial_amplitude_m=1e-3,
    )
    line, kw = _shock_sub_moving(model, tool)
    col = self_consistent_columns(
        model,
        tool.frequency_hz,
        [tool.node],
        tool.force_n,
        line=line,
        source="pair",
        initial_amplitude_m=1e-3,
        **kw,
    )
    assert col.iterations[0] == found.iterations
    np.testing.assert_allclose(col.amplitude_m[:, 0], found.amplitude_m[:, 0], rtol=1e-9)


def test_an_unconverged_amplitude_is_a_warning(case, monkeypatch):
    # Three solves cannot reach 1 % from a 1 mm start (the residual after three is ~0.9): the
    # map and the response say so in a warning (JSON and summary), and converged is False.
    import drillwave.analysis.coulomb as coulomb

    monkeypatch.setattr(coulomb, "DEFAULT_MAX_ITERATIONS", 3)
    p = aot(case, bit_depths_m=[3000.0], aot_distances_m=[100.0, 300.0])
    assert not p.converged and p.iterations.max() == 3
    assert any("did not converge at 2 of 2" in w for w in p.to_json()["warnings"])
    r = aot_response(case)
    assert not r.converged
    assert "warning: the self-consistent Coulomb amplitude did not converge" in r.summary()
    assert "NOT converged" in r.summary()
