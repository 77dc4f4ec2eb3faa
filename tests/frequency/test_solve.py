"""Tests of drillwave.frequency.solve: the stable chain solver (Shor 2016 §3.2, §4.4, §4.6.1).

Sources of truth: closed-form steady harmonic solutions of a uniform damped bar, a naive
transfer-matrix product (Shor eq. 3.54/3.73/3.83) on short chains where it is exact to
rounding, Maxwell–Betti reciprocity, passivity, and the node equilibrium of §4.4.3.
"""

from __future__ import annotations

import matplotlib
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from drillwave.attachments import Attachment, rig_boundary, rock_boundary
from drillwave.errors import InputError
from drillwave.frequency.elements import LineParameters, transfer_matrices
from drillwave.frequency.solve import (
    LumpedLoad,
    Source,
    driving_point_mobility,
    end_dynamic_stiffness,
    node_dynamic_stiffness,
    solve,
    transfer_mobility,
)

matplotlib.use("Agg")

E, G, RHO = 2.07e11, 7.93e10, 7850.0
INCH = 0.0254


def pipe(od_in, id_in):
    od, id_ = od_in * INCH, id_in * INCH
    return np.pi / 4 * (od**2 - id_**2), np.pi / 32 * (od**4 - id_**4)


def multi_section(loss=0.01):
    """Drill pipe / HWDP / collar with a shock-sub spring between collars (Table 4.1 style)."""
    sections = [
        (12, 30.0, pipe(5, 4.276)[0], 0.0),
        (3, 27.0, pipe(5, 3.0)[0], 0.0),
        (4, 9.0, pipe(6.5, 2.875)[0], 0.0),
        (1, 2.2, pipe(8.25, 2.8125)[0], 1.3e7),
        (3, 9.0, pipe(6.5, 2.875)[0], 0.0),
    ]
    length, area, spring = [], [], []
    for count, le, a, k in sections:
        length += [le] * count
        area += [a] * count
        spring += [k] * count
    length, area, spring = map(np.asarray, (length, area, spring))
    n = length.size
    return LineParameters(length, E * area, RHO * area, np.full(n, loss), spring)


def naive_response(p, f, top_k, bit_k, source_node, amplitude, damping=0.0, loads=()):
    """Naive augmented-matrix solve (Shor 2016 eq. 3.83) on a short chain, one frequency.

    State at the top: ``(U0, top_k U0)`` (``top_k=None``: fixed, ``U0 = 0``, unknown ``F0``).
    The source ``P`` at node j enters as ``F_external = −P`` (F_below = F_above − P).
    """
    omega = 2 * np.pi * f
    t = transfer_matrices(p, [f], damping)[:, 0]
    kl = np.zeros(p.n_elements + 1, dtype=complex)
    for ld in loads:
        kl[ld.node] += ld.stiffness + 1j * omega * ld.damping - ld.mass * omega**2

    def run(state):
        out = []
        s = np.array(state, dtype=complex)
        for i in range(p.n_elements + 1):
            if i > 0:
                s = t[i - 1] @ s
            s = s + np.array([0, kl[i] * s[0] - (amplitude if i == source_node else 0)])
            out.append(s.copy())
        return np.array(out)

    # linear in the unknown x: U0 = x (impedance top) or F0 = x (fixed top)
    s0 = run([0, 0])
    a = (run([0, 1]) if top_k is None else run([1, top_k])) - s0
    # bit: F_n = -bit_k U_n  (bit_k=None: fixed, U_n = 0)
    if bit_k is None:
        x = -s0[-1, 0] / a[-1, 0]
    else:
        x = -(s0[-1, 1] + bit_k * s0[-1, 0]) / (a[-1, 1] + bit_k * a[-1, 0])
    return s0 + x * a


@pytest.fixture(scope="module")
def make_grid(grid_from_arrays):
    """``make_grid(lengths, od, id_, spring=None)``: a straight vertical steel string of the
    given element lengths and diameters, loss factor 0.005, cased, in an 8.5 in hole."""

    def make(lengths, od, id_, spring=None):
        lengths = np.asarray(lengths, float)
        nodes = np.concatenate([[0.0], np.cumsum(lengths)])
        springs = {} if spring is None else {"axial_spring_n_per_m": spring}
        return grid_from_arrays(
            nodes, length_m=lengths, od_m=od, id_m=id_, loss_factor=0.005, **springs
        )

    return make


def test_harmonic_force_at_free_end_matches_closed_form(uniform_line):
    # Closed form: k* U'' = (iωc − ω²ρA) U, U(0) = 0, k* U'(L) = P (external force at the free
    # end) → U(x) = P sinh(γx) / (k* γ cosh(γL)), F = P cosh(γx)/cosh(γL). Elements are exact,
    # so only rounding separates the two: 1e-10 relative to the largest value.
    p = uniform_line(n=60, loss=0.02)
    c = 40.0
    f = np.array([0.3, 2.1, 7.77, 33.0, 120.0])
    r = solve(
        p,
        f,
        top=Attachment.fixed(),
        bit=Attachment.free(),
        sources=[Source(60, 2.5e3)],
        damping_per_length=c,
    )
    omega = 2 * np.pi * f
    k = p.stiffness[0] * (1 + 0.02j)
    gamma = np.sqrt((1j * omega * c - omega**2 * p.inertia_per_length[0]) / k)
    x = r.node_md_m[:, None]
    big_l = x[-1]
    u = 2.5e3 * np.sinh(gamma * x) / (k * gamma * np.cosh(gamma * big_l))
    force = 2.5e3 * np.cosh(gamma * x) / np.cosh(gamma * big_l)
    assert np.max(np.abs(r.displacement - u) / np.max(np.abs(u), axis=0)) < 1e-10
    # force below the bit node is the (free) attachment's force: 0; compare above it
    assert np.max(np.abs(r.force[:-1] - force[:-1]) / np.max(np.abs(force), axis=0)) < 1e-10
    assert np.allclose(r.force_above[-1], 2.5e3, rtol=1e-10)
    assert np.allclose(r.force[-1], 0.0, atol=1e-9)


def test_imposed_displacement_matches_closed_form(uniform_line):
    # Closed form: U(0) = 0, U(L) = U* → U(x) = U* sinh(γx)/sinh(γL); tolerance as above.
    p = uniform_line(n=30, loss=0.01)
    f = np.array([1.0, 9.5, 40.0])
    r = solve(
        p,
        f,
        top=Attachment.fixed(),
        bit=rock_boundary(1e8),
        sources=[Source(30, 1e-3, kind="displacement")],
    )
    omega = 2 * np.pi * f
    k = p.stiffness[0] * (1 + 0.01j)
    gamma = np.sqrt(-(omega**2) * p.inertia_per_length[0] / k)
    x = r.node_md_m[:, None]
    u = 1e-3 * np.sinh(gamma * x) / np.sinh(gamma * x[-1])
    assert np.max(np.abs(r.displacement - u)) < 1e-12
    # the bit attachment carries F = −K U
    assert np.allclose(r.force[-1], -1e8 * 1e-3, rtol=1e-12)


def test_matches_naive_augmented_product_on_short_chain():
    # Naive eq. 3.83 product is exact to rounding on a short, lightly damped chain (no growth):
    # 1e-9 relative to the largest nodal value.
    p = multi_section()
    loads = (LumpedLoad(5, mass=300.0, stiffness=2e6, damping=1e3), LumpedLoad(22, mass=80.0))
    top = rig_boundary(15000.0, 10, 1.5 * INCH, 40.0, damping=2e4)
    bit = rock_boundary(5e8, 1e4)
    for f in (0.7, 4.0, 18.0, 61.0):
        ref = naive_response(
            p,
            f,
            top.dynamic_stiffness(2 * np.pi * f),
            bit.dynamic_stiffness(2 * np.pi * f),
            19,
            1000.0,
            25.0,
            loads,
        )
        r = solve(
            p,
            [f],
            top=top,
            bit=bit,
            sources=[Source(19, 1000.0)],
            loads=loads,
            damping_per_length=25.0,
        )
        scale_u = np.max(np.abs(ref[:, 0]))
        scale_f = np.max(np.abs(ref[:, 1]))
        assert np.max(np.abs(r.displacement[:, 0] - ref[:, 0])) < 1e-9 * scale_u
        # solve() lumps half of the spring element's mass/damping (element 19) on node 19 as a
        # node load, so its "force below node 19" is the spring force, after that lump; the
        # naive L·S·L element matrix reports the force before it.
        omega = 2 * np.pi * f
        half = 0.5 * p.length_m[19] * (1j * omega * 25.0 - omega**2 * p.inertia_per_length[19])
        ref_f = ref[:, 1].copy()
        ref_f[19] += half * ref[19, 0]
        assert np.max(np.abs(r.force[:, 0] - ref_f)) < 1e-9 * scale_f


def test_fixed_top_matches_naive_product():
    # Same source as above with a clamped top and a clamped bit (U = 0 ends).
    p = multi_section()
    for f in (3.3, 27.0):
        ref = naive_response(p, f, None, None, 7, 1.0 + 2.0j, 10.0)
        r = solve(
            p,
            [f],
            top=Attachment.fixed(),
            bit=Attachment.fixed(),
            sources=[Source(7, 1.0 + 2.0j)],
            damping_per_length=10.0,
        )
        assert np.max(np.abs(r.displacement[:, 0] - ref[:, 0])) < 1e-9 * np.max(np.abs(ref[:, 0]))
        assert r.displacement[0, 0] == 0 and abs(r.displacement[-1, 0]) < 1e-20


def test_source_jump_and_continuity():
    # §4.4.3: displacement continuous, internal force jumps by the source amplitude:
    # F_above − F_below = P − K_L U. F_above is rebuilt independently from the node above with
    # the raw element matrix (eq. 3.54), exact to rounding for one 30 m element: 1e-9.
    p = multi_section()
    load = LumpedLoad(8, mass=120.0, stiffness=3e5, damping=500.0)
    f = np.array([2.0, 11.0, 47.0])
    r = solve(
        p,
        f,
        top=Attachment.fixed(),
        bit=rock_boundary(1e9),
        sources=[Source(8, 7e3)],
        loads=(load,),
        damping_per_length=15.0,
    )
    t = transfer_matrices(p, f, 15.0)[7]  # element 7 spans nodes 7 → 8
    u7, f7 = r.displacement[7], r.force[7]
    u8_from_above = t[:, 0, 0] * u7 + t[:, 0, 1] * f7
    f_above = t[:, 1, 0] * u7 + t[:, 1, 1] * f7
    assert np.allclose(u8_from_above, r.displacement[8], rtol=1e-9, atol=0)
    omega = 2 * np.pi * f
    kl = load.stiffness + 1j * omega * load.damping - load.mass * omega**2
    jump = f_above - r.force[8]
    assert np.allclose(jump, 7e3 - kl * r.displacement[8], rtol=1e-9)
    assert np.allclose(r.force_above[8], f_above, rtol=1e-9)


def test_superposition_of_two_sources():
    # Linearity: the response to two sources equals the sum of the single-source responses.
    p = multi_section()
    kw = dict(
        top=rig_boundary(15000.0, 10, 1.5 * INCH, 40.0),
        bit=rock_boundary(3e8, 2e3),
        damping_per_length=20.0,
    )
    f = np.linspace(0.5, 80.0, 37)
    s1, s2 = Source(4, 1e3), Source(20, -3e2 + 4e2j)
    both = solve(p, f, sources=[s1, s2], **kw)
    one, two = solve(p, f, sources=[s1], **kw), solve(p, f, sources=[s2], **kw)
    scale = np.max(np.abs(both.displacement))
    assert np.max(np.abs(both.displacement - one.displacement - two.displacement)) < 1e-12 * scale
    assert np.max(np.abs(both.force - one.force - two.force)) < 1e-12 * np.max(np.abs(both.force))


def test_displacement_and_force_source_together():
    # A node with imposed displacement behaves as a support for the other source: response
    # equals that of a naive chain with the node held (checked via the imposed value and via
    # a zero-displacement source equalling a solve with the node pinned by a huge spring).
    p = multi_section()
    f = np.array([3.0, 15.0])
    kw = dict(top=Attachment.fixed(), bit=Attachment.free(), damping_per_length=10.0)
    r = solve(p, f, sources=[Source(10, 500.0), Source(15, 2e-4, kind="displacement")], **kw)
    assert np.allclose(r.displacement[15], 2e-4, rtol=1e-12)
    pinned = solve(p, f, sources=[Source(10, 500.0), Source(15, 0.0, kind="displacement")], **kw)
    spring = solve(p, f, sources=[Source(10, 500.0)], loads=[LumpedLoad(15, stiffness=1e20)], **kw)
    # a 1e20 N/m spring leaves ~1e-10 relative of the motion at the node: 1e-8 tolerance
    assert np.max(np.abs(pinned.displacement - spring.displacement)) < 1e-8 * np.max(
        np.abs(spring.displacement)
    )


def damped_kwargs():
    return dict(
        motion="axial",
        top=rig_boundary(15000.0, 10, 1.5 * INCH, 40.0, damping=1e4),
        bit=rock_boundary(4e8, 5e3),
        loads=(LumpedLoad(6, mass=500.0, stiffness=1e6, damping=800.0), LumpedLoad(21, mass=40.0)),
        damping_per_length=30.0,
    )


def test_reciprocity():
    # Maxwell–Betti: the transfer mobility i→j equals j→i for a reciprocal (det T = 1) chain;
    # computed by different sweeps and ratios, so agreement to 1e-9 tests the recovery.
    p = multi_section()
    f = np.linspace(0.2, 150.0, 61)
    kw = damped_kwargs()
    for i, j in ((0, 23), (3, 17), (9, 20), (22, 23)):
        a = transfer_mobility(p, f, i, j, **kw)
        b = transfer_mobility(p, f, j, i, **kw)
        assert np.max(np.abs(a - b) / np.abs(a)) < 1e-9
    # and equals the solve() response to a unit force
    r = solve(p, f, sources=[Source(17, 1.0)], **kw)
    assert np.allclose(
        1j * r.omega * r.displacement[3], transfer_mobility(p, f, 3, 17, **kw), rtol=1e-10
    )


def test_driving_point_matches_solve_and_end_stiffness():
    # U_bit = P / (z_bit + K_bit): the driving point at the bit from end_dynamic_stiffness
    # (downward sweep only) and from both sweeps must agree to rounding (1e-10).
    p = multi_section()
    f = np.linspace(0.3, 90.0, 40)
    kw = damped_kwargs()
    mob = driving_point_mobility(p, f, 23, **kw)
    z = end_dynamic_stiffness(
        p, f, motion="axial", top=kw["top"], loads=kw["loads"], damping_per_length=30.0
    )
    kbit = kw["bit"].dynamic_stiffness(2 * np.pi * f)
    assert np.allclose(mob, 1j * 2 * np.pi * f / (z + kbit), rtol=1e-10)
    r = solve(p, f, sources=[Source(23, 1.0)], **kw)
    assert np.allclose(1j * r.omega * r.displacement[23], mob, rtol=1e-10)


def test_end_dynamic_stiffness_uniform_closed_form(uniform_line):
    # Uniform bar clamped at the far end: z = k* γ coth(γL) (both ends by symmetry); static
    # limit k/L. Exact elements: 1e-10.
    p = uniform_line(n=25, loss=0.03)
    f = np.array([0.05, 1.0, 13.0, 70.0])
    omega = 2 * np.pi * f
    k = p.stiffness[0] * (1 + 0.03j)
    gamma = np.sqrt(-(omega**2) * p.inertia_per_length[0] / k)
    ref = k * gamma / np.tanh(gamma * 1200.0)
    z_bit = end_dynamic_stiffness(p, f, motion="axial", top=Attachment.fixed())
    z_top = end_dynamic_stiffness(p, f, motion="axial", at="top", bit=Attachment.fixed())
    assert np.allclose(z_bit, ref, rtol=1e-10)
    assert np.allclose(z_top, ref, rtol=1e-10)
    # quasi-static limit: z ≈ (k*/L)(1 + (γL)²/3), next term (γL)⁴/45 ≈ 1e-6 at 0.05 Hz
    quasi = k / 1200.0 * (1 + (gamma[0] * 1200.0) ** 2 / 3)
    assert abs(z_bit[0] / quasi - 1) < 1e-5


def test_end_dynamic_stiffness_matches_shor_eq_4_18():
    # Shor eq. 4.16–4.18 (with the erratum z0 = k − mω² + iωc): a naive product over a short
    # chain, A = Π T_i, z = (A21 + A22 z0)/(A11 + A12 z0) in our orientation (top → bit).
    p = multi_section()
    top = rig_boundary(15876.0, 10, 1.5 * INCH, 40.0, damping=5e3)
    f = np.array([0.8, 5.0, 23.0])
    t = transfer_matrices(p, f, 12.0)
    a = np.broadcast_to(np.eye(2), (f.size, 2, 2)).astype(complex)
    for ti in t:
        a = ti @ a
    z0 = top.dynamic_stiffness(2 * np.pi * f)
    ref = (a[:, 1, 0] + a[:, 1, 1] * z0) / (a[:, 0, 0] + a[:, 0, 1] * z0)
    z = end_dynamic_stiffness(p, f, motion="axial", top=top, damping_per_length=12.0)
    assert np.allclose(z, ref, rtol=1e-9)


@settings(max_examples=30, deadline=None)
@given(st.integers(2, 12), st.integers(0, 2**31 - 1))
def test_passivity_of_driving_point_mobility(n, seed):
    # Energy: a damped passive chain absorbs power at every node, Re(V/P) ≥ 0 (eq. 3.105 with
    # the loss sign of docs/models/errata.md).
    rng = np.random.default_rng(seed)
    area = rng.uniform(2e-3, 2e-2, n)
    spring = np.where(rng.random(n) < 0.2, rng.uniform(1e6, 1e9, n), 0.0)
    p = LineParameters(
        rng.uniform(1.0, 200.0, n), E * area, RHO * area, rng.uniform(0.0, 0.05, n), spring
    )
    loads = [
        LumpedLoad(
            int(rng.integers(0, n + 1)),
            mass=float(rng.uniform(0, 2e3)),
            stiffness=float(rng.uniform(0, 1e7)),
            damping=float(rng.uniform(0, 1e4)),
        )
    ]
    f = np.geomspace(0.05, 500.0, 200)
    boundaries = [
        Attachment.fixed(),
        Attachment.free(),
        Attachment.spring_mass_damper(*rng.uniform([1e5, 0, 1e2], [1e9, 2e4, 1e5])),
    ]
    top = boundaries[int(rng.integers(0, 3))]
    bit = boundaries[int(rng.integers(0, 3))]
    c = rng.uniform(0.1, 100.0, n)
    for node in range(n + 1):
        if (node == 0 and top.kind == "fixed") or (node == n and bit.kind == "fixed"):
            continue
        mob = driving_point_mobility(
            p, f, node, motion="axial", top=top, bit=bit, loads=loads, damping_per_length=c
        )
        assert np.all(mob.real >= -1e-12 * np.abs(mob))


def test_grid_input_and_torsional(make_grid):
    # A Grid maps to the torsional line G·J_p, ρ·J_p: the torsional closed form
    # U(x) = P sinh(γx)/(k*γ cosh γL) holds with k = G J_p (η from the grid). 1e-10.
    grid = make_grid(np.full(20, 30.0), 5 * INCH, 4.276 * INCH)
    f = np.array([0.5, 4.0])
    r = solve(
        grid,
        f,
        motion="torsional",
        top=Attachment.fixed(),
        bit=Attachment.free(),
        sources=[Source(20, 1e4)],
    )
    omega = 2 * np.pi * f
    k = G * grid.polar_moment_m4[0] * (1 + 0.005j)
    gamma = np.sqrt(-(omega**2) * grid.rotary_inertia_per_length_kg_m[0] / k)
    u = 1e4 * np.sinh(gamma * 600.0) / (k * gamma * np.cosh(gamma * 600.0))
    assert np.allclose(r.displacement[-1], u, rtol=1e-10)
    assert np.array_equal(r.node_md_m, grid.node_md_m)
    js = r.to_json()
    assert {"frequency_hz", "md_m", "twist_amplitude_rad", "torque_amplitude_nm"} <= set(js)
    assert len(js["md_m"]) == 21 and len(js["twist_phase_deg"][0]) == 2


def test_response_plot_and_json(uniform_line):
    p = uniform_line(n=10, loss=0.01)
    r = solve(
        p, [1.0, 2.0], top=Attachment.fixed(), bit=Attachment.free(), sources=[Source(10, 1.0)]
    )
    js = r.to_json()
    assert js["displacement_amplitude_m"][0] == [0.0, 0.0]
    ax = r.plot()
    assert ax is not None
    ax2 = r.plot(units="oilfield", quantity="force")
    assert ax2 is not None
    assert np.allclose(r.acceleration, -(r.omega**2) * r.displacement)


def test_bad_input(uniform_line):
    p = uniform_line(n=5)
    kw = dict(top=Attachment.fixed(), bit=Attachment.free())
    with pytest.raises(InputError, match="node"):
        solve(p, [1.0], sources=[Source(6, 1.0)], **kw)
    with pytest.raises(InputError, match="> 0 Hz"):
        solve(p, [0.0], **kw)
    with pytest.raises(InputError, match="motion"):
        solve(p, [1.0], motion="lateral", **kw)
    with pytest.raises(InputError, match="kind"):
        Source(1, 1.0, kind="velocity")
    with pytest.raises(InputError, match="cannot move|unbounded"):
        solve(p, [1.0], sources=[Source(0, 1.0, kind="displacement")], **kw)
    with pytest.raises(InputError, match="damping_per_length"):
        solve(p, [1.0], damping_per_length=-1.0, **kw)
    with pytest.raises(InputError, match="mass"):
        solve(p, [1.0], loads=[LumpedLoad(2, mass=-1.0)], **kw)
    with pytest.raises(InputError, match="Attachment"):
        solve(p, [1.0], top="fixed", bit=Attachment.free())


# --- node_dynamic_stiffness: both sweeps at every node ------------------------------------------


def test_node_dynamic_stiffness_uniform_closed_form(uniform_line):
    # Uniform damped bar, clamped top, free bit. Closed form (Shor 2016 eq. 3.54 solved for
    # F/U): the part above a node at depth x is a bar clamped at its far end, F/U = k*γ coth(γx);
    # the part below is a bar free at its far end, −F/U = k*γ tanh(γ(ℓ − x)). Exact elements,
    # so rounding only: 1e-10. 300 Hz puts ~1.5 wavelengths in each 48 m element.
    p = uniform_line(n=25, loss=0.03)
    f = np.array([0.05, 1.0, 13.0, 70.0, 300.0])
    omega = 2 * np.pi * f
    k = p.stiffness[0] * (1 + 0.03j)
    gamma = np.sqrt(-(omega**2) * p.inertia_per_length[0] / k)
    x = p.node_md_m[:, None]
    ns = node_dynamic_stiffness(p, f, motion="axial", top=Attachment.fixed(), bit=Attachment.free())
    above = k * gamma / np.tanh(gamma * x[1:])
    below = k * gamma * np.tanh(gamma * (1200.0 - x[:-1]))
    assert np.allclose(ns.upper[1:], above, rtol=1e-10, atol=0)
    assert np.allclose(ns.lower[:-1], below, rtol=1e-10, atol=0)
    # the ends: a clamped top is infinitely stiff, a free bit has no stiffness; no NaN
    assert np.all(np.isinf(ns.upper[0])) and np.all(ns.lower[-1] == 0)
    assert np.all(ns.driving_point_receptance(0) == 0)
    assert np.all(np.isinf(ns.driving_point_stiffness(0)))
    assert np.all(ns.node_load == 0) and ns.n_elements == 25


def test_node_dynamic_stiffness_agrees_with_engine_solvers():
    # Agreement with the engine's own solvers on a damped multi-section string with a shock-sub
    # spring, lumped loads and rig/rock boundaries: driving point (driving_point_mobility), both
    # end stiffnesses (end_dynamic_stiffness, downward or upward sweep only), and the field of a
    # unit force rebuilt from the per-element log ratios against solve(). Rounding only: 1e-10.
    p = multi_section()
    f = np.linspace(0.3, 400.0, 37)
    kw = damped_kwargs()
    ns = node_dynamic_stiffness(p, f, **kw)
    omega = 2 * np.pi * f
    n = p.n_elements
    for j in (0, 6, 19, 20, n):
        rec = ns.driving_point_receptance(j)
        assert np.allclose(1j * omega * rec, driving_point_mobility(p, f, j, **kw), rtol=1e-10)
        total = ns.upper[j] + ns.node_load[j] + ns.lower[j]
        assert np.allclose(ns.driving_point_stiffness(j), total, rtol=1e-10)
        assert np.allclose(rec * total, 1.0, rtol=1e-10)
    z_bit = end_dynamic_stiffness(
        p, f, motion="axial", top=kw["top"], loads=kw["loads"], damping_per_length=30.0
    )
    z_top = end_dynamic_stiffness(
        p, f, motion="axial", at="top", bit=kw["bit"], loads=kw["loads"], damping_per_length=30.0
    )
    assert np.allclose(ns.upper[n] + ns.node_load[n], z_bit, rtol=1e-10)
    assert np.allclose(ns.lower[0] + ns.node_load[0], z_top, rtol=1e-10)
    assert np.allclose(ns.lower[n], kw["bit"].dynamic_stiffness(omega), rtol=1e-12)
    assert np.allclose(ns.upper[0], kw["top"].dynamic_stiffness(omega), rtol=1e-12)
    # unit force at node j: U_i = λ_i t_i above, μ_i b_i below, by the log ratios
    j = 14
    d = ns.determinant(j)
    lam = ns.lower_u[j] / (ns.kref * d)
    mu = ns.upper_u[j] / (ns.kref * d)
    u = np.empty((n + 1, f.size), dtype=complex)
    up = np.cumsum(ns.upper_log_ratio[:j][::-1], axis=0)[::-1]  # Σ_{e=i}^{j-1}
    u[:j] = lam * np.exp(up) * ns.upper_u[:j]
    low = np.concatenate([np.zeros((1, f.size)), np.cumsum(ns.lower_log_ratio[j:], axis=0)])
    u[j:] = mu * np.exp(low) * ns.lower_u[j:]
    r = solve(p, f, sources=[Source(j, 1.0)], **kw)
    scale = np.abs(r.displacement).max(axis=0)
    assert np.all(np.abs(u - r.displacement).max(axis=0) <= 1e-10 * scale)


def test_node_dynamic_stiffness_bad_input(uniform_line):
    p = uniform_line(n=5)
    ns = node_dynamic_stiffness(
        p, [1.0], motion="axial", top=Attachment.fixed(), bit=Attachment.free()
    )
    with pytest.raises(InputError, match="node"):
        ns.driving_point_stiffness(6)
    with pytest.raises(InputError, match="Attachment"):
        node_dynamic_stiffness(p, [1.0], motion="axial", top="fixed", bit=Attachment.free())
    with pytest.raises(InputError, match="motion"):
        node_dynamic_stiffness(
            p, [1.0], motion="lateral", top=Attachment.fixed(), bit=Attachment.free()
        )
