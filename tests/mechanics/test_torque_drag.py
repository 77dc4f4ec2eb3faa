"""Soft-string torque and drag (Johancsik et al. 1984; Shor 2016 eq. 3.124–3.126)."""

from __future__ import annotations

import json
import math

import matplotlib
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.integrate import solve_ivp

from drillwave.errors import InputError
from drillwave.mechanics.torque_drag import (
    MODES,
    BroomstickResult,
    TorqueDragResult,
    buoyancy_factor,
    friction_sweep,
    soft_string,
    torque_drag,
)
from drillwave.string.grid import GRAVITY, Grid

matplotlib.use("Agg")

FT = 0.3048
JOINT = 30.0 * FT  # default element length, 9.144 m


def make_grid(
    node_md,
    inc,
    azi,
    *,
    od=0.127,
    id_=0.10861,
    contact_od=0.1651,
    mass=29.02,
    hole=0.2159,
    shoe_md=0.0,
    youngs=207e9,
    density=7850.0,
) -> Grid:
    """A Grid straight from arrays (the Grid builder is written elsewhere)."""
    node_md = np.asarray(node_md, dtype=float)
    n = node_md.size - 1
    inc = np.asarray(inc, dtype=float)
    azi = np.asarray(azi, dtype=float)
    ones = np.ones(n)
    length = np.diff(node_md)
    mid = 0.5 * (node_md[:-1] + node_md[1:])
    area = np.pi / 4 * (od**2 - id_**2)
    polar = np.pi / 32 * (od**4 - id_**4)
    t = np.stack([np.sin(inc) * np.cos(azi), np.sin(inc) * np.sin(azi), np.cos(inc)], axis=1)
    steps = 0.5 * (t[:-1] + t[1:]) * length[:, None]  # approximate positions (unused here)
    pos = np.vstack([np.zeros(3), np.cumsum(steps, axis=0)])
    dogleg = np.arccos(np.clip(np.sum(t[:-1] * t[1:], axis=1), -1, 1))
    return Grid(
        bit_depth_m=float(node_md[-1]),
        node_md_m=node_md,
        length_m=length,
        od_m=od * ones,
        id_m=id_ * ones,
        contact_od_m=contact_od * ones,
        area_m2=area * ones,
        polar_moment_m4=polar * ones,
        mass_per_length_kg_m=mass * ones,
        rotary_inertia_per_length_kg_m=density * polar * ones,
        youngs_modulus_pa=youngs * ones,
        shear_modulus_pa=79.3e9 * ones,
        density_kg_m3=density * ones,
        loss_factor=0.0 * ones,
        axial_spring_n_per_m=0.0 * ones,
        torsional_spring_nm_per_rad=0.0 * ones,
        inclination_rad=inc,
        azimuth_rad=azi,
        tvd_m=pos[:, 2],
        north_m=pos[:, 0],
        east_m=pos[:, 1],
        dogleg_rad=dogleg,
        cased=mid < shoe_md,
        hole_diameter_m=hole * ones,
        component_index=np.zeros(n, dtype=int),
    )


def joints(total_md: float, step: float = JOINT) -> np.ndarray:
    """Node MDs every ``step`` from 0, the last element shorter to end at ``total_md``."""
    md = np.arange(0.0, total_md, step)
    return np.append(md, total_md)


# --- closed form: straight inclined hole ------------------------------------------------------


def test_straight_inclined_hole_closed_form():
    # Source: closed form for a straight hole (no dogleg): dF/ds = -w (cos α ± μ sin α),
    # N = w L sin α, so F_top = w L (cos α ± μ sin α) and the rotating torque μ w L r sin α.
    # Johancsik's element form has no discretisation error without curvature, so the issue's
    # 0.5 % bound is met to rounding; 1e-10 still fails on any wrong sign or factor.
    alpha, mu, w, r = math.radians(40.0), 0.25, 350.0, 0.0826
    n = 200
    length = np.full(n, JOINT)
    total = length.sum()
    inc = np.full(n + 1, alpha)
    azi = np.full(n + 1, 1.0)
    t, normal, torque = soft_string(
        inc, azi, length, np.full(n, w), np.full(n, mu), np.full(n, r), mode=MODES[:3]
    )
    c, s = math.cos(alpha), math.sin(alpha)
    np.testing.assert_allclose(t[0, 0], w * total * (c + mu * s), rtol=1e-10)
    np.testing.assert_allclose(t[1, 0], w * total * (c - mu * s), rtol=1e-10)
    np.testing.assert_allclose(t[2, 0], w * total * c, rtol=1e-10)
    np.testing.assert_allclose(torque[2, 0], mu * w * total * r * s, rtol=1e-10)
    np.testing.assert_allclose(normal[0], w * JOINT * s, rtol=1e-10)
    assert np.all(torque[:2] == 0.0)


# --- closed form: capstan -------------------------------------------------------------------


@pytest.mark.parametrize(
    ("inc", "azi"),
    [
        (np.linspace(0.0, np.pi / 2, 101), np.zeros(101)),  # vertical-plane build 0 -> 90 deg
        (np.full(101, np.pi / 2), np.linspace(-np.pi / 4, np.pi / 4, 101)),  # horizontal turn
    ],
    ids=["build", "turn"],
)
def test_capstan_weightless_curve(inc, azi):
    # Source: capstan equation (Euler–Eytelwein). A weightless string around a curve of total
    # angle θ: F_top = F_bot e^{±μθ}. Johancsik's explicit element step multiplies by (1 ± μΔθ)
    # per element, so with n equal elements the relative deficit is bounded by
    # n (μΔθ)²/2 = μ²θ²/(2n) (trip out, from ln(1+x) >= x - x²/2) and μ²θ²/n (trip in, from
    # ln(1-x) >= -x - x² for x <= 1/2): 1.1e-3 and 2.2e-3 here for 100 elements.
    n = inc.size - 1
    theta, mu, f0, r = np.pi / 2, 0.3, 1.0e5, 0.08
    length = np.full(n, 400.0 * theta / n)  # radius 400 m
    t, _, torque = soft_string(
        inc,
        azi,
        length,
        np.zeros(n),
        np.full(n, mu),
        np.full(n, r),
        mode=("trip_out", "trip_in", "rotating"),
        hanging_load_n=f0,
    )
    bound = mu**2 * theta**2 / (2 * n)
    deficit_out = 1.0 - t[0, 0] / (f0 * math.exp(mu * theta))
    assert 0.0 < deficit_out <= bound
    excess_in = t[1, 0] / (f0 * math.exp(-mu * theta)) - 1.0
    assert -2.0 * bound <= excess_in < 0.0
    # Rotating: no axial friction, so F stays f0 and the torque is exactly μ f0 θ r.
    np.testing.assert_allclose(t[2], f0, rtol=1e-12)
    np.testing.assert_allclose(torque[2, 0], mu * f0 * theta * r, rtol=1e-9)


def test_capstan_converges_first_order_in_element_angle():
    # Source: capstan closed form; the deficit bound μ²θ²/(2n) falls as 1/n, so ten times as
    # many elements must cut the error about tenfold (between 8x and 12x).
    errs = []
    for n in (50, 500):
        inc = np.linspace(0.0, np.pi / 2, n + 1)
        t, _, _ = soft_string(
            inc,
            np.zeros(n + 1),
            np.full(n, 1.0),
            np.zeros(n),
            np.full(n, 0.4),
            np.full(n, 0.08),
            mode="trip_out",
            hanging_load_n=1.0,
        )
        errs.append(abs(t[0] / math.exp(0.4 * np.pi / 2) - 1.0))
    assert 8.0 < errs[0] / errs[1] < 12.0


# --- accurate integration of the soft-string ODE --------------------------------------------


KOP, BUILD_PER_M, HOLD = 500.0, math.radians(3.0) / 30.0, math.radians(60.0)


def _well(md, kop=KOP, build_per_m=BUILD_PER_M, hold=HOLD):
    """Vertical -> build 3°/30 m -> tangent at 60°: inclination and its derivative."""
    eob = kop + hold / build_per_m
    inc = np.clip((np.asarray(md) - kop) * build_per_m, 0.0, hold)
    dinc = np.where((md > kop) & (md < eob), build_per_m, 0.0)
    return inc, dinc, eob


def _ode_reference(mode, bit_md, shoe, mu_cased, mu_open, w, r, f_bit=0.0, turn_per_m=0.0):
    """solve_ivp (rtol 1e-10) of dF/ds = -w cos α - s μ n, dM/ds = -μ n r (rotating), with
    n = sqrt((F φ' sin α)² + (F α' - w sin α)²), from the bit up, piecewise between the
    points where α' or μ jump."""
    sign = {"trip_out": 1.0, "trip_in": -1.0, "rotating": 0.0, "sliding": -1.0}[mode]
    rot = 1.0 if mode == "rotating" else 0.0
    _, _, eob = _well(0.0)
    breaks = sorted({0.0, 500.0, eob, shoe, bit_md}, reverse=True)

    def rhs(s, y, mu):
        inc, dinc, _ = _well(s)
        lat = turn_per_m * math.sin(inc)
        n = math.hypot(y[0] * lat, y[0] * dinc - w * math.sin(inc))
        return [-w * math.cos(inc) - sign * mu * n, -rot * mu * n * r]

    y = np.array([f_bit, 0.0])
    for lo, hi in zip(breaks[1:], breaks[:-1], strict=True):
        mu = mu_cased if hi <= shoe else mu_open
        sol = solve_ivp(rhs, (hi, lo), y, args=(mu,), rtol=1e-10, atol=1e-6, method="DOP853")
        y = sol.y[:, -1]
    return y


@pytest.mark.parametrize("mode", ["trip_out", "trip_in", "rotating", "sliding"])
def test_against_accurate_ode_integration(mode):
    # Source: independent accurate integration (scipy solve_ivp, rtol 1e-10) of the continuous
    # soft-string equations on the exact curvature of a vertical -> 3°/30 m build -> 60° tangent
    # well with a casing shoe in the build (μ 0.2 cased / 0.35 open). Johancsik et al. (1984)
    # state < 1 % error for elements up to 100 ft; the issue asks 1 % at 30 ft elements.
    bit_md, shoe, mu_c, mu_o = 3000.0, 800.0, 0.2, 0.35
    rho_mud, mass, r = 1200.0, 29.02, 0.1651 / 2
    md = joints(bit_md)
    inc, _, _ = _well(md)
    grid = make_grid(md, inc, np.zeros_like(md), mass=mass, shoe_md=shoe)
    wob = 40e3 if mode == "sliding" else 0.0
    res = torque_drag(
        grid,
        mud_density_kg_m3=rho_mud,
        friction_cased=mu_c,
        friction_open_hole=mu_o,
        wob_n=wob,
    )
    w = mass * GRAVITY * (1 - rho_mud / 7850.0)
    ref_f, ref_m = _ode_reference(mode, bit_md, shoe, mu_c, mu_o, w, r, f_bit=-wob)
    assert res.hookload_n[mode] == pytest.approx(ref_f, rel=0.01)
    if mode == "rotating":
        assert res.torque_nm["rotating"][0] == pytest.approx(ref_m, rel=0.01)
        assert res.surface_torque_nm == res.torque_nm["rotating"][0]


@pytest.mark.parametrize("mode", ["trip_out", "trip_in", "rotating"])
def test_against_ode_with_turn(mode):
    # Source: solve_ivp of the same ODE with an azimuth turn of 2°/30 m throughout, testing the
    # out-of-plane term (F φ' sin α) of eq. 3.124. Tolerance 1 % as above.
    bit_md, turn = 2500.0, math.radians(2.0) / 30.0
    md = joints(bit_md)
    inc, _, _ = _well(md)
    azi = turn * md
    w, mu, r = 250.0, 0.3, 0.08
    n = md.size - 1
    t, _, m = soft_string(
        inc,
        azi,
        np.diff(md),
        np.full(n, w),
        np.full(n, mu),
        np.full(n, r),
        mode=mode,
        hanging_load_n=5e4,
    )
    ref_f, ref_m = _ode_reference(mode, bit_md, 0.0, mu, mu, w, r, f_bit=5e4, turn_per_m=turn)
    assert t[0] == pytest.approx(ref_f, rel=0.01)
    if mode == "rotating":
        assert m[0] == pytest.approx(ref_m, rel=0.01)


# --- ordering property ----------------------------------------------------------------------


@st.composite
def random_wells(draw):
    n = draw(st.integers(3, 40))
    steps = draw(st.lists(st.floats(-0.08, 0.08), min_size=n, max_size=n))
    inc0 = draw(st.floats(0.0, 1.5))
    inc = np.clip(inc0 + np.concatenate([[0.0], np.cumsum(steps)]), 0.0, np.pi)
    turns = draw(st.lists(st.floats(-0.2, 0.2), min_size=n, max_size=n))
    azi = draw(st.floats(0.0, 6.28)) + np.concatenate([[0.0], np.cumsum(turns)])
    length = np.array(draw(st.lists(st.floats(1.0, 15.0), min_size=n, max_size=n)))
    weight = np.array(draw(st.lists(st.floats(50.0, 2000.0), min_size=n, max_size=n)))
    mu = np.array(draw(st.lists(st.floats(0.0, 0.6), min_size=n, max_size=n)))
    return inc, azi, length, weight, mu


@settings(max_examples=60, deadline=None)
@given(random_wells())
def test_trip_out_above_rotating_above_trip_in(well):
    # Source: the ODE itself. Friction adds μN >= 0 (trip out), 0 (rotating) or subtracts it
    # (trip in) on top of the same weight term, so by induction from the bit F_out >= F_rot >=
    # F_in at every node. The recursion is written so that floating-point rounding preserves
    # the order exactly, hence no tolerance.
    inc, azi, length, weight, mu = well
    t, _, torque = soft_string(
        inc,
        azi,
        length,
        weight,
        mu,
        np.full(mu.size, 0.08),
        mode=("trip_out", "rotating", "trip_in"),
    )
    assert np.all(t[0] >= t[1])
    assert np.all(t[1] >= t[2])
    assert np.all(np.diff(torque[1]) <= 0.0)  # torque only accumulates going up


# --- wrapper, results, sweep ----------------------------------------------------------------


def _build_well_grid(bit_md=3000.0, shoe=800.0):
    md = joints(bit_md)
    inc, _, _ = _well(md)
    return make_grid(md, inc, np.zeros_like(md), shoe_md=shoe)


def test_friction_per_element_follows_casing_and_buoyancy():
    # Source: definitions. Friction from grid.cased; buoyed weight m g (1 - ρ_mud/ρ_steel).
    grid = _build_well_grid()
    res = torque_drag(grid, mud_density_kg_m3=1200.0, friction_cased=0.15, friction_open_hole=0.4)
    assert np.all(res.friction[grid.cased] == 0.15)
    assert np.all(res.friction[~grid.cased] == 0.4)
    assert buoyancy_factor(1200.0, 7850.0) == pytest.approx(1 - 1200 / 7850, rel=1e-15)
    # In the vertical top section (no friction effect) F changes by exactly the buoyed weight.
    top = grid.node_md_m <= 500.0
    dF = res.tension_n["trip_out"][0] - res.tension_n["trip_out"][top][-1]
    w = 29.02 * GRAVITY * buoyancy_factor(1200.0, 7850.0)
    assert dF == pytest.approx(w * grid.node_md_m[top][-1], rel=1e-12)


def test_on_bottom_boundary_conditions_and_surface_torque():
    # Source: boundary conditions. On bottom F_bit = -WOB and M_bit = bit torque; surface torque
    # is reported from rotating_on_bottom when WOB/bit torque are given, else off bottom.
    grid = _build_well_grid()
    kw = {"mud_density_kg_m3": 1200.0, "friction_cased": 0.2, "friction_open_hole": 0.3}
    off = torque_drag(grid, **kw)
    on = torque_drag(grid, wob_n=50e3, bit_torque_nm=4e3, **kw)
    assert on.tension_n["rotating_on_bottom"][-1] == -50e3
    assert on.tension_n["sliding"][-1] == -50e3
    assert on.torque_nm["rotating_on_bottom"][-1] == 4e3
    assert np.all(on.torque_nm["sliding"] == 0.0)
    assert off.surface_torque_mode == "rotating"
    assert on.surface_torque_mode == "rotating_on_bottom"
    assert on.surface_torque_nm == on.torque_nm["rotating_on_bottom"][0]
    # The 4 kN·m bit torque dominates; WOB lowers the hookload.
    assert on.surface_torque_nm > off.surface_torque_nm > 0.0
    assert on.hookload_n["rotating_on_bottom"] < off.hookload_n["rotating"]


def test_json_and_node_normal_force():
    # Source: docs/interface.md keys; tributary node forces (half of each adjacent element) must sum
    # to the total element normal force (to rounding).
    res = torque_drag(
        _build_well_grid(), mud_density_kg_m3=1200.0, friction_cased=0.2, friction_open_hole=0.3
    )
    out = json.loads(json.dumps(res.to_json()))
    n1 = len(out["md_m"])
    for key in (
        "md_m",
        "inclination_deg",
        "normal_force_n",
        "tension_n",
        "torque_nm",
        "hookload_n",
        "surface_torque_nm",
        "buckling",
    ):
        assert key in out
    assert len(out["normal_force_n"]) == n1
    assert set(out["tension_n"]) == set(MODES)
    assert set(out["torque_nm"]) == {"rotating", "rotating_on_bottom"}
    assert all(len(v) == n1 for v in out["tension_n"].values())
    assert out["normal_force_mode"] == "rotating"
    assert sum(out["normal_force_n"]) == pytest.approx(
        res.normal_force_n["rotating"].sum(), rel=1e-12
    )
    assert out["hookload_n"]["trip_out"] == res.tension_n["trip_out"][0]
    assert isinstance(res, TorqueDragResult)


def test_friction_sweep_matches_single_runs():
    # Source: agreement of two code paths (sweep over factors/depths vs one torque_drag call per
    # case); identical arithmetic, so agreement to rounding (1e-12).
    grids = [_build_well_grid(d) for d in (1000.0, 2000.0, 3000.0)]
    factors = [0.1, 0.25, 0.4]
    sweep = friction_sweep(grids, factors, mud_density_kg_m3=1100.0)
    fixed = friction_sweep(grids, factors, mud_density_kg_m3=1100.0, cased_factor_fixed=0.2)
    assert isinstance(sweep, BroomstickResult)
    for i, g in enumerate(grids):
        for j, mu in enumerate(factors):
            one = torque_drag(
                g,
                mud_density_kg_m3=1100.0,
                friction_cased=mu,
                friction_open_hole=mu,
                modes=("trip_out", "trip_in", "rotating"),
            )
            two = torque_drag(
                g,
                mud_density_kg_m3=1100.0,
                friction_cased=0.2,
                friction_open_hole=mu,
                modes=("trip_out", "trip_in", "rotating"),
            )
            for mode in ("trip_out", "trip_in", "rotating"):
                assert sweep.hookload_n[mode][j, i] == pytest.approx(
                    one.hookload_n[mode], rel=1e-12
                )
                assert fixed.hookload_n[mode][j, i] == pytest.approx(
                    two.hookload_n[mode], rel=1e-12
                )
            assert sweep.surface_torque_nm["rotating"][j, i] == pytest.approx(
                one.surface_torque_nm, rel=1e-12
            )
    out = json.loads(json.dumps(sweep.to_json()))
    assert np.array(out["hookload_n"]["trip_out"]).shape == (3, 3)
    # the broomstick opens with friction: trip out grows, trip in falls with μ
    assert np.all(np.diff(sweep.hookload_n["trip_out"][:, -1]) > 0)
    assert np.all(np.diff(sweep.hookload_n["trip_in"][:, -1]) < 0)


def test_vectorised_friction_axis_matches_rows():
    # Source: agreement of the (k, n) friction axis with k separate (n,) calls (to rounding).
    md = joints(1500.0)
    inc, _, _ = _well(md)
    n = md.size - 1
    mus = np.array([[0.1] * n, [0.3] * n])
    args = (inc, np.zeros(n + 1), np.diff(md), np.full(n, 300.0))
    both = soft_string(*args, mus, np.full(n, 0.08), mode=("trip_out", "rotating"))
    for j in range(2):
        one = soft_string(*args, mus[j], np.full(n, 0.08), mode="rotating")
        np.testing.assert_allclose(both[0][1, j], one[0], rtol=1e-14)
        np.testing.assert_allclose(both[2][1, j], one[2], rtol=1e-14)
    assert both[0].shape == (2, 2, n + 1) and both[1].shape == (2, 2, n)


def test_plots_draw():
    # Source: smoke test of the figures (three panels; broomstick), SI and oilfield.
    grids = [_build_well_grid(d) for d in (1500.0, 3000.0)]
    res = torque_drag(
        grids[-1], mud_density_kg_m3=1200.0, friction_cased=0.2, friction_open_hole=0.3
    )
    fig = res.plot(units="oilfield")
    assert len(fig.axes) == 3
    fig2 = friction_sweep(grids, [0.2, 0.3], mud_density_kg_m3=1200.0).plot()
    assert len(fig2.axes) == 1
    import matplotlib.pyplot as plt

    plt.close("all")


# --- bad input ------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("kwargs", "where"),
    [
        ({"friction_cased": -0.1}, "friction.cased"),
        ({"friction_open_hole": -0.2}, "friction.open_hole"),
        ({"friction_open_hole": float("nan")}, "friction.open_hole"),
        ({"mud_density_kg_m3": -1.0}, "fluid.density"),
        ({"mud_density_kg_m3": 9000.0}, "fluid.density"),
        ({"wob_n": -5.0}, "operation.wob"),
        ({"modes": ("trip_out", "backreaming")}, "modes"),
    ],
)
def test_bad_input_names_the_field(kwargs, where):
    # Source: the error rule (docs/interface.md): InputError naming the field and what is allowed.
    args = {"mud_density_kg_m3": 1200.0, "friction_cased": 0.2, "friction_open_hole": 0.3}
    args.update(kwargs)
    with pytest.raises(InputError) as info:
        torque_drag(_build_well_grid(1000.0), **args)
    assert info.value.where == where


def test_sweep_bad_factor_names_index():
    # Source: the error rule of docs/interface.md.
    with pytest.raises(InputError) as info:
        friction_sweep([_build_well_grid(1000.0)], [0.2, -0.1], mud_density_kg_m3=1200.0)
    assert info.value.where == "friction_factors[1]"


def test_case_entry_point_matches_wrapper(horizontal_aot_case, horizontal_aot_grid):
    # Source: agreement of the case-level entry point (CLI/report path) with torque_drag on the
    # same grid and the case's own numbers (same arithmetic: equal to rounding, 1e-12).
    from drillwave.analysis.torque_drag import torque_drag as torque_drag_for_case

    case, grid = horizontal_aot_case, horizontal_aot_grid
    res = torque_drag_for_case(case)
    ref = torque_drag(
        grid,
        mud_density_kg_m3=case.fluid.density,
        friction_cased=case.friction.cased,
        friction_open_hole=case.friction.open_hole,
        wob_n=case.operation.wob,
        bit_torque_nm=case.operation.bit_torque,
    )
    for mode in MODES:
        assert res.hookload_n[mode] == pytest.approx(ref.hookload_n[mode], rel=1e-12)
    assert res.hookload_n["trip_out"] > res.hookload_n["rotating"] > res.hookload_n["trip_in"]


def test_concentrated_mass_weighs_in_the_hookload():
    # Closed form: in a vertical hole the hookload is the buoyed weight of the string plus
    # that of a concentrated mass M: (m L + M) g (1 - rho_mud / rho_steel), exact up to
    # round-off (no friction acts in a straight vertical hole).
    from drillwave.analysis.torque_drag import torque_drag as torque_drag_for_case
    from drillwave.case import case_from_mapping

    mapping = {
        "units": "si",
        "well": {"plan": {"type": "vertical", "total_depth": 2000}, "hole_diameter": 0.2159},
        "string": [
            {"kind": "drill_pipe", "length": 1800, "od": 0.127, "id": 0.1086, "weight": 29.0},
            {
                "kind": "sub",
                "length": 200,
                "od": 0.1651,
                "id": 0.0714,
                "weight": 130.0,
                "lumped_mass": 2500.0,
            },
        ],
        "fluid": {"density": 1200.0},
        "friction": {"cased": 0.2, "open_hole": 0.3},
    }
    case = case_from_mapping(mapping)
    result = torque_drag_for_case(case)
    expected = (29.0 * 1800 + 130.0 * 200 + 2500.0) * 9.80665 * (1 - 1200 / 7850)
    assert result.hookload_n["trip_out"] == pytest.approx(expected, rel=1e-12)
