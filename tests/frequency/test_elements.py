"""Tests of drillwave.frequency.elements and the attachments (Shor 2016 eq. 3.50–3.69, 3.83, 4.17).

Sources: the closed-form element matrices (eq. 3.54 with γ from eq. 3.52), matrix identities
(det T = 1, T(L1) T(L2) = T(L1 + L2)), the Grid field mapping stated in the engine API, and the
hoisting-line spring ``k = n E A / L`` (Dareing 1984).
"""

from __future__ import annotations

import numpy as np
import pytest

from drillwave.attachments import (
    Attachment,
    attachment_for,
    hoisting_line_stiffness,
    rig_boundary,
    rock_boundary,
)
from drillwave.errors import InputError
from drillwave.frequency.elements import (
    LineParameters,
    augmented_transfer_matrix,
    line_parameters,
    propagation_constant,
    scaled_chain,
    transfer_matrices,
)

E, G, RHO, INCH = 2.07e11, 7.93e10, 7850.0, 0.0254


@pytest.fixture(scope="module")
def make_grid(grid_from_arrays):
    """``make_grid(n=3)``: 30 m of 5 in drill pipe, 9 m of 6.5 in collar and a 2 m, 8 in
    titanium-like sub that is also an axial (1e7 N/m) and torsional (2e6 N·m/rad) spring (the
    first ``n`` of them), mass 5 % above ρA for tool joints, loss factor 0.01."""

    def make(n=3):
        lengths = np.array([30.0, 9.0, 2.0])[:n]
        nodes = np.concatenate([[0.0], np.cumsum(lengths)])
        od = np.array([5.0, 6.5, 8.0])[:n] * INCH
        id_ = np.array([4.276, 2.875, 2.8])[:n] * INCH
        area = np.pi / 4 * (od**2 - id_**2)
        jp = np.pi / 32 * (od**4 - id_**4)
        return grid_from_arrays(
            nodes,
            length_m=lengths,
            od_m=od,
            id_m=id_,
            mass_per_length_kg_m=RHO * area * 1.05,
            rotary_inertia_per_length_kg_m=RHO * jp * 1.05,
            youngs_modulus_pa=np.array([E, E, 1.1e11])[:n],
            shear_modulus_pa=np.array([G, G, 4.1e10])[:n],
            loss_factor=0.01,
            axial_spring_n_per_m=np.array([0, 0, 1e7])[:n],
            torsional_spring_nm_per_rad=np.array([0, 0, 2e6])[:n],
            component_index=np.arange(n),
        )

    return make


def test_line_parameters_from_grid(make_grid):
    # Engine API mapping (exact).
    g = make_grid()
    ax = line_parameters(g, "axial")
    assert np.array_equal(ax.stiffness, g.youngs_modulus_pa * g.area_m2)
    assert np.array_equal(ax.inertia_per_length, g.mass_per_length_kg_m)
    assert np.array_equal(ax.spring, g.axial_spring_n_per_m)
    tor = line_parameters(g, "torsional")
    assert np.array_equal(tor.stiffness, g.shear_modulus_pa * g.polar_moment_m4)
    assert np.array_equal(tor.inertia_per_length, g.rotary_inertia_per_length_kg_m)
    assert np.array_equal(tor.spring, g.torsional_spring_nm_per_rad)
    assert np.array_equal(tor.loss_factor, g.loss_factor)


def test_propagation_constant_undamped_and_passive(uniform_line):
    # Undamped: γ = iω/v exactly (eq. 3.52 with C = 0); damped: Re γ ≥ 0 and the characteristic
    # stiffness k*γ is passive, Im ≥ 0 (exp(+iωt)).
    n = 4
    a = 3.6e-3
    p = uniform_line(n, 10.0 * n, a)
    w = 2 * np.pi * np.array([0.1, 10.0, 1000.0])
    gamma, _ = propagation_constant(p, w)
    assert np.allclose(gamma, 1j * w / np.sqrt(E / RHO), rtol=1e-14)
    pd = LineParameters(p.length_m, p.stiffness, p.inertia_per_length, np.full(n, 0.05), p.spring)
    gamma, zc = propagation_constant(pd, w, np.array([0.0, 10.0, 1e3, 1e6])[:, None])
    assert np.all(gamma.real >= 0) and np.all(zc.imag >= 0)


def test_transfer_matrix_identities():
    # det T = 1 (reciprocity) and T(L1) T(L2) = T(L1 + L2) for a uniform damped beam; both exact
    # identities of eq. 3.54, so rounding-level tolerances.
    a = 3.6e-3
    p = LineParameters(
        np.array([7.0, 13.0, 20.0]),
        np.full(3, E * a),
        np.full(3, RHO * a),
        np.full(3, 0.02),
        np.zeros(3),
    )
    t = transfer_matrices(p, [2.0, 55.0], 30.0)
    assert np.allclose(np.linalg.det(t), 1.0, rtol=1e-12)
    assert np.allclose(t[1] @ t[0], t[2], rtol=1e-12)


def test_scaled_matrices_reproduce_raw(make_grid):
    # T = e^{g} M with forces scaled by K_ref: the bounded form is the same matrix.
    g = make_grid()
    p = line_parameters(g, "axial")
    f = np.array([1.0, 40.0])
    sc = scaled_chain(p, 2 * np.pi * f, 5.0)
    t = transfer_matrices(p, f, 5.0)
    for i in range(p.n_elements):
        e = sc.index[i]
        scale = np.exp(sc.g[e])
        m = np.stack(
            [
                np.stack([sc.m11[e], sc.m12[e] / sc.kref], -1),
                np.stack([sc.m21[e] * sc.kref, sc.m22[e]], -1),
            ],
            -2,
        )
        if p.spring[i] == 0:
            assert np.allclose(scale[:, None, None] * m, t[i], rtol=1e-12, atol=0)
        else:  # spring: pure spring in M, its lumped halves are node loads (eq. 3.69 split)
            assert np.allclose(m[:, 0, 1], 1 / (1e7 * (1 + 0.01j)), rtol=1e-12, atol=0)
    # identical elements share one matrix
    pp = LineParameters(
        np.full(6, 9.0), np.full(6, 1e9), np.full(6, 40.0), np.zeros(6), np.zeros(6)
    )
    assert scaled_chain(pp, 2 * np.pi * f).m11.shape[0] == 1


def test_augmented_matrix():
    # eq. 3.83 layout
    m = augmented_transfer_matrix(np.array([[1, 2], [3, 4]]), 5.0, 6.0)
    assert np.array_equal(m, np.array([[1, 2, 5], [3, 4, 6], [0, 0, 1]], dtype=complex))


def test_boundaries():
    w = np.array([1.0, 10.0])
    b = Attachment.spring_mass_damper(1e6, 100.0, 50.0)
    assert np.allclose(b.dynamic_stiffness(w), 1e6 + 1j * w * 50.0 - 100.0 * w**2)
    assert np.allclose(b.dynamic_stiffness(w, damped=False), 1e6 - 100.0 * w**2)
    assert np.allclose(rock_boundary(2e8, 3e3).dynamic_stiffness(w), 2e8 + 3e3j * w)
    custom = Attachment.impedance(lambda om: 5e5 + 0j * om)
    assert np.allclose(custom.dynamic_stiffness(w), 5e5)
    # hoisting line: k = n E fill π d²/4 / L (Dareing 1984), Shor Table 4.2: 10 lines of 1.5 in
    k = hoisting_line_stiffness(10, 1.5 * INCH, 40.0)
    assert k == pytest.approx(10 * 1.0e11 * 0.53 * np.pi * (1.5 * INCH) ** 2 / 4 / 40.0, rel=1e-14)
    rig = rig_boundary(15876.0, 10, 1.5 * INCH, 40.0, damping=1e4)
    assert rig.spring == pytest.approx(k) and rig.mass == 15876.0 and rig.damping == 1e4
    # boundary condition directions: F = +K U at the top, F = −K U at the bit (scaled by K_ref)
    kref = np.array([1e6, 1e7])
    kk = rig.dynamic_stiffness(w) / kref
    u, f = rig.state_direction(w, kref, "bit")
    assert np.allclose(f / u, -kk, rtol=1e-14)
    u, f = rig.state_direction(w, kref, "top")
    assert np.allclose(f / u, kk, rtol=1e-14)
    assert Attachment.fixed().state_direction(w, kref, "top")[0].tolist() == [0, 0]


def test_bad_input(make_grid, vibounce_case):
    with pytest.raises(InputError, match="length"):
        LineParameters(np.array([1.0, -1.0]), np.ones(2), np.ones(2), np.zeros(2), np.zeros(2))
    with pytest.raises(InputError, match="expected 2"):
        LineParameters(np.ones(2), np.ones(3), np.ones(2), np.zeros(2), np.zeros(2))
    with pytest.raises(InputError, match="inertia"):
        LineParameters(np.ones(2), np.ones(2), np.zeros(2), np.zeros(2), np.zeros(2))
    with pytest.raises(InputError, match="is not one of fixed, free, rig"):
        attachment_for(vibounce_case, "top", "axial", "clamped")
    with pytest.raises(InputError, match="n_lines"):
        hoisting_line_stiffness(0, 0.038, 40.0)
    with pytest.raises(InputError, match="fill_factor"):
        hoisting_line_stiffness(10, 0.038, 40.0, fill_factor=1.5)
    with pytest.raises(InputError, match="motion"):
        line_parameters(make_grid(), "lateral")
