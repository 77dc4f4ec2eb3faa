"""Tests of the lumped n-DOF model (Shor 2016 eq. 3.99–3.104, 5.12–5.16; drillwave.time.lumped).

References, none produced by the code under test: the closed-form modes of a uniform rod
(f_k = (2k − 1) c / 4L, Shor 2016 eq. 4.14) and of the uniform fixed–free chain of equal springs
(the discrete sine solution, derived in the test); the transfer-matrix solver of the same
string model (drillwave.frequency: exact distributed elements, itself tested against closed
forms); eq. 5.16 evaluated literally with numpy's dense solve; python-control's state-space and
polynomial evaluations; scipy.integrate.solve_ivp; the one-mass oscillator's closed form; and
conservation of angular momentum.
"""

from __future__ import annotations

import dataclasses
import functools
import sys

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from drillwave.attachments import Attachment
from drillwave.errors import InputError
from drillwave.frequency.elements import LineParameters
from drillwave.frequency.modes import mode_shapes, natural_frequencies
from drillwave.frequency.solve import solve, transfer_mobility
from drillwave.model import Source, build_model
from drillwave.time.lumped import lumped_model
from drillwave.time.lumped_kernels import tridiagonal_solve

G, RHO = 79.3e9, 7850.0
OD, ID = 0.127, 0.1086
JP = np.pi / 32 * (OD**4 - ID**4)
L_PIPE = 1000.0  # the uniform pipe's grid has 110 elements of 9.09 m
C_WAVE = np.sqrt(G / RHO)


@pytest.fixture(scope="module")
def stickslip():
    """The embedded stickslip string (Shor 2016 Tables 5.1–5.3), torsional, fixed top (the
    speed-driven top of eq. 5.15), free bit."""
    return build_model("stickslip", motion="torsional")


@pytest.fixture(scope="module")
def pipe_case(uniform_pipe_case):
    """``pipe_case(**options)``: 1000 m of uniform 5 in drill pipe in air, no damping unless
    asked (conftest's uniform pipe)."""
    return functools.partial(
        uniform_pipe_case,
        length=L_PIPE,
        od=OD,
        id_=ID,
        fluid_density=0.0,
        constant=0.0,
        torsional_constant=0.0,
    )


@pytest.fixture(scope="module")
def pipe(pipe_case):
    """The uniform pipe, torsional, fixed top, free bit."""
    return build_model(pipe_case(), motion="torsional")


def _tm_speed_transfer(model, f, line=None, damping=None):
    """Transfer-matrix bit speed and top (pipe) torque per unit top speed: the top driven by
    an imposed rotation (a free top with a displacement source at node 0 is the speed-driven
    top), exact distributed elements."""
    line = model.line if line is None else line
    damping = model.damping_per_length(f) if damping is None else damping
    r = solve(
        line,
        f,
        motion="torsional",
        top=Attachment.free(),
        bit=model.bit,
        sources=[Source(0, 1.0, kind="displacement")],
        damping_per_length=damping,
    )
    iw = 2j * np.pi * f
    # per unit speed: U0 = 1/(iω); the transmitted torque is −F (F = GJ φ', twist positive)
    return r.displacement[-1], -r.force[0] / iw


# ------------------------------------------------------------------------------------------
# Assembly and modes
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("n", [10, 22, 55])
def test_uniform_pipe_is_the_classic_fixed_free_chain(pipe, n):
    # Source: the exact eigenvalues of n equal springs k = GJ/h from a fixed support with n
    # equal masses m = ρJh, the last one m/2 (the lever rule gives half of each run to each
    # end). u_j = sin(jθ) solves the interior equations for ω² = (4k/m) sin²(θ/2); the half
    # mass at the free end is the ghost condition u_{n+1} = u_{n−1}, cos(nθ) = 0, so
    # f_k = (c / π h) sin((2k − 1) π / 4n). n divides the grid's 110 elements, so the runs are
    # equal and the formula is exact: 1e-10 is rounding in the eigensolver only.
    lm = lumped_model(pipe, n)
    h = L_PIPE / n
    np.testing.assert_allclose(lm.spring_stiffness, G * JP / h, rtol=1e-12)
    expected_inertia = np.full(n, RHO * JP * h)
    expected_inertia[-1] /= 2
    np.testing.assert_allclose(lm.inertia, expected_inertia, rtol=1e-12)
    assert lm.top_support_inertia == pytest.approx(RHO * JP * h / 2, rel=1e-12)
    k = np.arange(1, n + 1)
    chain = C_WAVE / (np.pi * h) * np.sin((2 * k - 1) * np.pi / (4 * n))
    np.testing.assert_allclose(lm.modes().frequency_hz, chain, rtol=1e-10)
    # eq. 3.102 / 5.14: K tridiagonal with k_i + k_{i+1} on the diagonal, k_n last
    kmat = lm.stiffness
    assert kmat[0, 0] == pytest.approx(2 * G * JP / h) and kmat[-1, -1] == pytest.approx(G * JP / h)
    assert np.count_nonzero(np.triu(kmat, 2)) == 0


def test_uniform_pipe_modes_at_50_within_1pct_of_the_closed_form(pipe):
    # Source: f_k = (2k − 1) c / 4L (Shor 2016 eq. 4.14). The tolerance is 1 %; the
    # chain's own error is sin(x)/x − 1 ≈ −x²/6 with x = (2k − 1)π/4n (2.6e-4 for k = 3) plus
    # the unequal runs of 2 or 3 elements that 50 lumps on 110 elements need: 2e-3 holds both.
    f = lumped_model(pipe, 50).modes(count=3).frequency_hz
    exact = (2 * np.arange(1, 4) - 1) * C_WAVE / (4 * L_PIPE)
    np.testing.assert_allclose(f, exact, rtol=1e-2)
    np.testing.assert_allclose(f, exact, rtol=2e-3)
    assert np.all(f < exact)  # a lumped-mass chain is softer than the rod


def test_stickslip_modes_at_50_within_1pct_of_the_transfer_matrix(stickslip):
    # Source: the transfer-matrix natural frequencies and shapes of the same model (exact
    # distributed elements). Issue tolerance 1 %; the measured error is 1e-3 for the third
    # mode (second order in the run length), so 2e-3 is asserted too. Shapes at the lumps'
    # grid nodes agree to the same order (sign aligned: each is normalised to max |φ| = 1).
    lm = lumped_model(stickslip, 50)
    got = lm.modes(count=3)
    kw = dict(motion="torsional", top=stickslip.top, bit=stickslip.bit)
    f_tm = natural_frequencies(stickslip.line, count=3, **kw)
    np.testing.assert_allclose(got.frequency_hz, f_tm, rtol=1e-2)
    np.testing.assert_allclose(got.frequency_hz, f_tm, rtol=2e-3)
    shapes = mode_shapes(stickslip.line, f_tm, **kw)[:, lm.node_index]
    for lumped, exact in zip(got.shapes, shapes, strict=True):
        lumped = lumped * np.sign(lumped @ exact)
        assert np.max(np.abs(lumped - exact)) < 5e-3
    np.testing.assert_allclose(got.node_md_m, stickslip.grid.node_md_m[lm.node_index])


def test_modes_converge_with_n(stickslip):
    # Source: transfer-matrix modes; a lumped chain converges as 1/n² (second order in the
    # run length): 10 → 80 lumps must cut each of the first 3 errors by more than 40 (64 in
    # the limit; measured 62–75), and every doubling by more than 2.5 (runs snapped to whole
    # elements make single steps irregular: measured 2.7–4.3).
    kw = dict(motion="torsional", top=stickslip.top, bit=stickslip.bit)
    f_tm = natural_frequencies(stickslip.line, count=3, **kw)
    errors = np.array(
        [
            np.abs(lumped_model(stickslip, n).modes(count=3).frequency_hz / f_tm - 1)
            for n in (10, 20, 40, 80)
        ]
    )
    assert np.all(errors[1:] < errors[:-1] / 2.5)
    assert np.all(errors[-1] < errors[0] / 40)
    assert np.all(errors[-1] < 5e-4)


def test_axial_string_with_rig_rock_and_shock_sub(vibounce_case):
    # Source: transfer-matrix modes of the vibounce string (Shor 2016 Tables 4.1–4.2): rig
    # mass on the hoisting-line spring at the top, bit–rock spring, a shock sub spring element.
    # The lumps conserve the string's mass plus the rig's exactly (lever rule: weights sum to
    # one); modes within 1 % at n = 50 (measured 3e-3 for the fourth).
    model = build_model(vibounce_case, motion="axial")
    assert (model.top_kind, model.bit_kind) == ("rig", "rock")
    lm = lumped_model(model, 50)
    total = np.sum(model.line.inertia_per_length * model.line.length_m) + np.sum(
        model.line.node_mass
    )
    assert lm.inertia.sum() == pytest.approx(total + model.top.mass, rel=1e-12)
    assert (
        lm.ground_stiffness[0] == model.top.spring and lm.ground_stiffness[-1] == model.bit.spring
    )
    f_tm = natural_frequencies(model.line, motion="axial", top=model.top, bit=model.bit, count=4)
    np.testing.assert_allclose(lm.modes(count=4).frequency_hz, f_tm, rtol=1e-2)


def test_inertia_is_conserved_and_options_add_to_the_ends(stickslip):
    # Source: the lever rule's weights sum to one, so Σ lumps + the support's share is the
    # string's ∫ρJ dx exactly (rounding only); top/bit inertias add where they are put.
    total = float(np.sum(stickslip.line.inertia_per_length * stickslip.line.length_m))
    lm = lumped_model(stickslip, 37)
    assert lm.inertia.sum() + lm.top_support_inertia == pytest.approx(total, rel=1e-13)
    free = stickslip.with_motion("torsional", top="free")
    lf = lumped_model(free, 37, top_inertia=1200.0, bit_inertia=50.0)
    assert lf.top_support_inertia == 0.0
    assert lf.inertia.sum() == pytest.approx(total + 1250.0, rel=1e-13)
    plain = lumped_model(free, 37)
    assert lf.inertia[0] - plain.inertia[0] == pytest.approx(1200.0)
    assert lf.inertia[-1] - plain.inertia[-1] == pytest.approx(50.0)


# ------------------------------------------------------------------------------------------
# G(s) against the transfer matrices
# ------------------------------------------------------------------------------------------


# Tolerance of G(s) below the first mode. Near a pole G ≈ 1/(1 − r²), r = f/f1, so a modal
# frequency error δ (1e-5 to 4e-5 for the first mode at n = 50, second order in the run
# length) becomes 2r²/(1 − r²)·δ, and the second mode and the zeros add their own share: up to
# 1e-3 at r = 0.9. That the difference is the discretisation, not a model mismatch, is shown by
# doubling n: the worst error must fall by more than 3 (4 for a second-order method).
G_RTOL = 1e-3


def _assert_converging(errors_n, errors_2n):
    assert np.max(errors_n) < G_RTOL
    assert np.max(errors_2n) < np.max(errors_n) / 3


def test_transfer_function_below_the_first_mode_undamped(stickslip):
    # Source: transfer-matrix bit speed / top speed and top torque / top speed of the same
    # undamped string (exact distributed elements); tolerance G_RTOL and convergence. The top
    # torque adds the support's inertia (half the first run), which moves with the driven top.
    model = dataclasses.replace(stickslip, line=stickslip.line.undamped())
    f1 = natural_frequencies(model.line, motion="torsional", top=model.top, bit=model.bit)[0]
    f = np.linspace(0.01, 0.9 * f1, 60)
    s = 2j * np.pi * f
    bit_tm, torque_tm = _tm_speed_transfer(model, f)
    errors = []
    for n in (50, 100):
        lm = lumped_model(model, n, hysteretic=False)
        torque = lm.transfer_function(s, outputs="top_torque") + s * lm.top_support_inertia
        errors.append(
            np.concatenate(
                [np.abs(lm.transfer_function(s) / bit_tm - 1), np.abs(torque / torque_tm - 1)]
            )
        )
    _assert_converging(*errors)


def test_transfer_function_with_the_same_damping_law(stickslip):
    # Source: the transfer matrices with the damping the lumped model has: its dashpots
    # η k/ω_ref are a loss factor growing as ω/ω_ref, so each frequency is solved with
    # η_e·f/f_ref per element (one solve per frequency). Tolerance G_RTOL at n = 50.
    lm = lumped_model(stickslip, 50)
    f_ref = lm.damping_frequency_hz
    f = np.linspace(0.01, 0.9 * f_ref, 30)
    line = stickslip.line
    bit_tm = np.empty(f.size, dtype=complex)
    for i, fi in enumerate(f):
        viscous = LineParameters(
            line.length_m,
            line.stiffness,
            line.inertia_per_length,
            line.loss_factor * fi / f_ref,
            line.spring,
            line.node_mass,
        )
        bit_tm[i] = _tm_speed_transfer(stickslip, f[i : i + 1], line=viscous)[0][0]
    g = lm.transfer_function(2j * np.pi * f)
    np.testing.assert_allclose(g, bit_tm, rtol=G_RTOL)
    # Against the hysteretic string itself the damping laws differ away from f_ref by the
    # factor f/f_ref on the loss, a second-order change of |G|: measured 0.45 % at 0.9 f1,
    # bounded here by 1 % (the modal loss factor, ~0.01, of the mostly-HWDP first mode).
    hysteretic, _ = _tm_speed_transfer(stickslip, f)
    np.testing.assert_allclose(g, hysteretic, rtol=1e-2)


def test_transfer_function_with_viscous_damping_per_length(pipe_case):
    # Source: transfer matrices with the case's torsional viscous damping per length (the
    # model's damping_per_length), which the lumps integrate with the inertia's weights: the
    # same damping law, so tolerance G_RTOL and convergence. The support's share of inertia
    # and damping (half the first run) moves with the driven top and adds to its torque.
    model = build_model(pipe_case(torsional_constant=3.0), motion="torsional")
    f1 = C_WAVE / (4 * L_PIPE)
    f = np.linspace(0.05, 0.9 * f1, 40)
    s = 2j * np.pi * f
    bit_tm, torque_tm = _tm_speed_transfer(model, f)
    errors = []
    for n in (55, 110):
        lm = lumped_model(model, n)
        support = lm.top_support_damping + s * lm.top_support_inertia
        assert lm.ground_damping.sum() + lm.top_support_damping == pytest.approx(3.0 * L_PIPE)
        torque = lm.transfer_function(s, outputs="top_torque") + support
        errors.append(
            np.concatenate(
                [np.abs(lm.transfer_function(s) / bit_tm - 1), np.abs(torque / torque_tm - 1)]
            )
        )
    _assert_converging(*errors)


def test_free_top_torque_input_against_transfer_mobility(stickslip):
    # Source: transfer-matrix transfer mobility bit speed / top torque of the free–free
    # undamped string: a rigid-body pole at 0, a zero below the first elastic mode (where the
    # rigid and elastic parts cancel), then the mode. Around the zero a relative error means
    # nothing, so the error is taken relative to the band's largest |mobility|; G_RTOL and
    # convergence as above.
    free = stickslip.with_motion("torsional", top="free")
    model = dataclasses.replace(free, line=free.line.undamped())
    f1 = natural_frequencies(model.line, motion="torsional", top=model.top, bit=model.bit)[0]
    f = np.linspace(0.01, 0.9 * f1, 40)
    mob = transfer_mobility(
        model.line, f, model.n_elements, 0, motion="torsional", top=model.top, bit=model.bit
    )
    errors = []
    for n in (50, 100):
        lm = lumped_model(model, n, hysteretic=False)
        assert not lm.top_fixed and lm.state_space()[1].shape[1] == 1  # one input: top torque
        errors.append(np.abs(lm.transfer_function(2j * np.pi * f) - mob) / np.max(np.abs(mob)))
    _assert_converging(*errors)


def test_transfer_function_is_eq_5_16_and_the_state_space(stickslip):
    # Source: eq. 5.16 evaluated literally, G = k1 e_nᵀ (M s² + C s + K)⁻¹ e1 with numpy's
    # dense LU solve (the seven-lump model of §5.3.1, no spring dashpots so that the equation
    # applies as printed), and C (sI − A)⁻¹ B + D from state_space() for every input and
    # output at once (general form). Both are the same algebra: rounding only, 1e-9.
    lm = lumped_model(stickslip, 7, hysteretic=False)
    s = 2j * np.pi * np.geomspace(0.02, 20.0, 25) - 0.05
    e1, en = np.eye(7)[0], np.eye(7)[-1]
    literal = [
        lm.spring_stiffness[0]
        * en
        @ np.linalg.solve(lm.mass * x**2 + lm.damping * x + lm.stiffness, e1)
        for x in s
    ]
    np.testing.assert_allclose(lm.transfer_function(s), literal, rtol=1e-9)
    damped = lumped_model(stickslip, 12)
    for model, inputs in ((damped, ["top_speed", "node_torques"]),):
        outputs = ["bit_speed", "top_speed", "top_torque", "bit_torque", "speeds", "torques"]
        a, b, c, d = model.state_space(inputs, outputs)
        dense = np.stack(
            [c @ np.linalg.solve(x * np.eye(a.shape[0]) - a, b) + d for x in s], axis=-1
        )
        g = model.transfer_function(s, inputs, outputs)
        assert g.shape == dense.shape == (2 + 2 + 12 + 12, 1 + 12, s.size)
        scale = np.max(np.abs(dense), axis=-1, keepdims=True) + 1e-300
        assert np.max(np.abs(g - dense) / scale) < 1e-9


def test_transfer_function_shapes_and_zero(stickslip):
    # The rigid-body limit: at s = 0 a speed-driven string turns as one, G = 1 exactly.
    lm = lumped_model(stickslip, 20)
    assert lm.transfer_function(0.0) == pytest.approx(1.0, rel=1e-12)
    s = 2j * np.pi * np.linspace(0.1, 1.0, 6).reshape(2, 3)
    assert lm.transfer_function(s).shape == (2, 3)
    assert lm.transfer_function(s, outputs=["bit_speed", "top_torque"]).shape == (2, 1, 2, 3)


def test_tridiagonal_solver_pivots(rng=None):
    # Source: numpy.linalg.solve (LAPACK, dense LU) on random complex tridiagonal systems,
    # including a zero diagonal entry that needs a row interchange; rounding only, 1e-10.
    rng = np.random.default_rng(8)
    ns, n, nrhs = 20, 9, 3
    lower = rng.normal(size=(ns, n - 1)) + 1j * rng.normal(size=(ns, n - 1))
    upper = rng.normal(size=(ns, n - 1)) + 1j * rng.normal(size=(ns, n - 1))
    diag = rng.normal(size=(ns, n)) + 1j * rng.normal(size=(ns, n))
    diag[:, 0] = 0.0
    diag[3, 4] = 0.0
    rhs = rng.normal(size=(ns, n, nrhs)) + 0j
    x, ok = tridiagonal_solve(lower, diag, upper, rhs)
    assert ok.all()
    for k in range(ns):
        t = np.diag(diag[k]) + np.diag(lower[k], -1) + np.diag(upper[k], 1)
        np.testing.assert_allclose(x[k], np.linalg.solve(t, rhs[k]), rtol=1e-10, atol=1e-12)


# ------------------------------------------------------------------------------------------
# python-control
# ------------------------------------------------------------------------------------------


def test_to_ss_and_to_tf_match_transfer_function(stickslip):
    # Source: python-control's own evaluation of the StateSpace (its resolvent) and of the
    # TransferFunction polynomials. State space: rounding only, 1e-9. Polynomials of order 14
    # (the seven-lump model) lose digits to the coefficients' spread (measured 1.5e-10): 1e-8.
    control = pytest.importorskip("control")
    lm = lumped_model(stickslip, 50)
    s = 2j * np.pi * np.geomspace(0.02, 5.0, 30)
    sys_ss = lm.to_ss()
    assert isinstance(sys_ss, control.StateSpace)
    assert sys_ss.input_labels == ["top_speed"] and sys_ss.output_labels == ["bit_speed"]
    np.testing.assert_allclose(sys_ss(s), lm.transfer_function(s), rtol=1e-9)
    mimo = lm.to_ss(["top_speed", "bit_torque"], ["bit_speed", "top_torque"])
    np.testing.assert_allclose(
        mimo(s),
        lm.transfer_function(s, ["top_speed", "bit_torque"], ["bit_speed", "top_torque"]),
        rtol=1e-9,
    )
    small = lumped_model(stickslip, 7)
    sys_tf = small.to_tf()
    assert isinstance(sys_tf, control.TransferFunction)
    np.testing.assert_allclose(sys_tf(s), small.transfer_function(s), rtol=1e-8)


def test_to_ss_without_python_control(stickslip, monkeypatch):
    # python-control is an optional extra: its absence is an ImportError naming the extra.
    monkeypatch.setitem(sys.modules, "control", None)
    lm = lumped_model(stickslip, 5)
    with pytest.raises(ImportError, match=r"pip install drillwave\[control\]"):
        lm.to_ss()
    with pytest.raises(ImportError, match=r"pip install drillwave\[control\]"):
        lm.to_tf()


# ------------------------------------------------------------------------------------------
# Time integration
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("method", ["modal", "dense"])
def test_simulate_step_against_solve_ivp(stickslip, method):
    # Source: scipy.integrate.solve_ivp (RK45, rtol 1e-10, atol 1e-12) on ż = A z + B w of the
    # same state space. A step held over each sample is exact for the zero-order hold, so the
    # only difference is RK45's error: 1e-7 of the response's peak.
    lm = lumped_model(stickslip, 10)
    a, b, c, d = lm.state_space("top_speed", ["bit_speed", "top_torque"])
    t = np.linspace(0.0, 8.0, 801)
    speed = 6.283  # 60 rpm [rad/s]
    sim = lm.simulate(t, np.full(t.size, speed), outputs=["bit_speed", "top_torque"], method=method)
    assert sim.method == method
    ref = solve_ivp(
        lambda _t, z: a @ z + b[:, 0] * speed,
        (t[0], t[-1]),
        np.zeros(a.shape[0]),
        t_eval=t,
        rtol=1e-10,
        atol=1e-12,
    )
    y_ref = (c @ ref.y).T + d[:, 0] * speed
    scale = np.max(np.abs(y_ref), axis=0)
    assert np.max(np.abs(sim.output - y_ref) / scale) < 1e-7
    assert sim.output_names == ("bit_speed", "top_torque") and sim.input_names == ("top_speed",)
    np.testing.assert_array_equal(sim.signal("bit_speed"), sim.output[:, 0])


def test_simulate_first_order_hold_on_a_ramp(stickslip):
    # Source: solve_ivp with the input linear in time (a 1 s ramp to 60 rpm, then constant).
    # The first-order hold is exact for inputs linear between samples, so even a coarse
    # 20 ms sample matches RK45 (rtol 1e-10) to 1e-7 of the peak; the zero-order hold lags by
    # half a sample on the ramp and must be worse.
    lm = lumped_model(stickslip, 10)
    a, b, c, d = lm.state_space()
    t = np.linspace(0.0, 6.0, 301)

    def ramp(x):
        return 6.283 * np.clip(x, 0.0, 1.0)

    ref = solve_ivp(
        lambda x, z: a @ z + b[:, 0] * ramp(x),
        (0.0, 6.0),
        np.zeros(a.shape[0]),
        t_eval=t,
        rtol=1e-10,
        atol=1e-12,
        max_step=0.01,
    )
    y_ref = (c @ ref.y)[0]
    foh = lm.simulate(t, ramp(t), hold="foh").output[:, 0]
    zoh = lm.simulate(t, ramp(t), hold="zoh").output[:, 0]
    peak = np.max(np.abs(y_ref))
    assert np.max(np.abs(foh - y_ref)) < 1e-7 * peak
    assert np.max(np.abs(zoh - y_ref)) > 100 * np.max(np.abs(foh - y_ref))


def test_modal_and_dense_stepping_agree(stickslip):
    # Source: the two exact discretisations of one system (eigen-decomposition with scalar
    # hold integrals vs the augmented matrix exponential); their difference is rounding times
    # the eigenvectors' condition number (~400 here): 1e-10 of the peak, for a 50-lump string
    # with every input, outputs and both holds, from a twisted initial state.
    lm = lumped_model(stickslip.with_motion("torsional", bit="fixed"), 50)
    t = np.linspace(0.0, 3.0, 601)
    rng = np.random.default_rng(3)
    u = np.column_stack([np.sin(3 * t), 2000.0 * np.cos(7 * t) * (t > 0.5)])
    z0 = 1e-3 * rng.normal(size=len(lm.state_names()))
    kw = dict(inputs=["top_speed", "node_torques"], outputs=["speeds", "torques"])
    u = np.column_stack([u[:, 0], np.outer(u[:, 1], np.linspace(0, 1, lm.n_dof))])
    for hold in ("zoh", "foh"):
        modal = lm.simulate(t, u, initial_state=z0, hold=hold, method="modal", **kw)
        dense = lm.simulate(t, u, initial_state=z0, hold=hold, method="dense", **kw)
        peak = np.max(np.abs(dense.output), axis=0)
        assert np.max(np.abs(modal.output - dense.output) / peak) < 1e-10
        scale = np.max(np.abs(dense.final_state))
        np.testing.assert_allclose(modal.final_state, dense.final_state, rtol=0, atol=1e-10 * scale)


def test_critically_damped_mass_steps_densely(pipe_case):
    # Source: closed form of a critically damped oscillator m p̈ + c ṗ + k p = 0 (c = 2√(km)):
    # one lump (m = ρJL/2, its ground damping c'L/2 of the viscous damping per length c'),
    # driven at the top by a speed step V. With the twist offset p = q − cV/k:
    # p = (p0 + (ṗ0 + ω p0) t) e^{−ωt}, p0 = −cV/k, ṗ0 = V, bit speed V − ṗ. A double
    # eigenvalue makes the eigenvectors singular, so 'auto' must step densely (and 'modal'
    # refuse); the dense discretisation is exact: 1e-9 of V.
    k, m = G * JP / L_PIPE, RHO * JP * L_PIPE / 2
    c = 2 * np.sqrt(k * m)
    model = build_model(pipe_case(torsional_constant=2 * c / L_PIPE), motion="torsional")
    lm = lumped_model(model, 1, hysteretic=False)
    assert lm.ground_damping[0] == pytest.approx(c, rel=1e-12)
    t = np.linspace(0.0, 2.0, 401)
    v = 3.0
    sim = lm.simulate(t, np.full(t.size, v))
    assert sim.method == "dense"
    w = np.sqrt(k / m)
    p0, dp0 = -c * v / k, v
    dp = (dp0 + w * p0 - w * (p0 + (dp0 + w * p0) * t)) * np.exp(-w * t)
    np.testing.assert_allclose(sim.output[:, 0], v - dp, rtol=0, atol=1e-9 * v)
    with pytest.raises(InputError, match="defective") as err:
        lm.simulate(t, np.full(t.size, v), method="modal")
    assert err.value.parameter == "method"


def test_one_mass_on_a_spring_closed_form(pipe):
    # Source: closed form of one inertia m on a spring k driven at its top by a speed step V
    # (n = 1, fixed top): ω = √(k/m), bit speed V(1 − cos ωt), spring torque (kV/ω) sin ωt.
    # From the lumping rule m = ρJL/2 (+ the bit inertia added), k = GJ/L. Exact
    # discretisation: rounding only, 1e-9 of the amplitude.
    lm = lumped_model(pipe, 1, bit_inertia=20.0, hysteretic=False)
    k, m = G * JP / L_PIPE, RHO * JP * L_PIPE / 2 + 20.0
    assert lm.spring_stiffness[0] == pytest.approx(k, rel=1e-12)
    assert lm.inertia[0] == pytest.approx(m, rel=1e-12)
    w = np.sqrt(k / m)
    t = np.linspace(0.0, 10.0, 5001)
    v = 2.0
    sim = lm.simulate(t, np.full(t.size, v), outputs=["bit_speed", "top_torque"])
    np.testing.assert_allclose(sim.output[:, 0], v * (1 - np.cos(w * t)), rtol=0, atol=1e-9 * v)
    amp = k * v / w
    np.testing.assert_allclose(sim.output[:, 1], amp * np.sin(w * t), rtol=0, atol=1e-9 * amp)


def test_free_string_conserves_angular_momentum(stickslip):
    # Source: Newton's second law for the whole free–free string: with no damping to ground,
    # Σ J_i ω_i = ∫ T dt whatever the internal dashpots do. A torque step T at the top gives
    # Σ J_i ω_i = T t exactly (discretisation exact for a step): 1e-9 relative.
    free = stickslip.with_motion("torsional", top="free")
    lm = lumped_model(free, 30, top_inertia=1200.0)
    t = np.linspace(0.0, 20.0, 2001)
    sim = lm.simulate(t, np.full(t.size, 5000.0), inputs="top_torque", outputs="speeds")
    momentum = sim.output @ lm.inertia
    np.testing.assert_allclose(momentum, 5000.0 * t, rtol=1e-9, atol=1e-9 * 5000.0)


# ------------------------------------------------------------------------------------------
# Bad input
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("n_dof", [0, 1.5, True, "many", 169, -3])
def test_bad_n_dof(stickslip, n_dof):
    # stickslip has 168 elements and a fixed top: 1..168 lumps
    with pytest.raises(InputError) as err:
        lumped_model(stickslip, n_dof)
    assert err.value.parameter == "n_dof" and "1 to 168" in str(err.value)


def test_bad_model_options(stickslip):
    cases = [
        (dict(model="stickslip", n_dof=5), "model"),
        (dict(model=stickslip, n_dof=5, top_inertia=1200.0), "top_inertia"),
        (dict(model=stickslip, n_dof=5, bit_inertia=-1.0), "bit_inertia"),
        (dict(model=stickslip, n_dof=5, damping_frequency_hz=0.0), "damping_frequency_hz"),
        (dict(model=stickslip, n_dof=5, hysteretic="yes"), "hysteretic"),
    ]
    for kwargs, parameter in cases:
        with pytest.raises(InputError) as err:
            lumped_model(**kwargs)
        assert err.value.parameter == parameter
    free_free = stickslip.with_motion("torsional", top="free")
    with pytest.raises(InputError, match="2 to 169"):
        lumped_model(free_free, 1)
    impedance = dataclasses.replace(stickslip, top=Attachment.impedance(lambda w: 1e6 + 0 * w))
    with pytest.raises(InputError, match="no lumped form") as err:
        lumped_model(impedance, 5)
    assert err.value.parameter == "model"


def test_bad_signals_and_samples(stickslip):
    lm = lumped_model(stickslip, 5)
    bad = [
        (lambda: lm.state_space(inputs="torque"), "inputs"),
        (lambda: lm.state_space(inputs="top_torque"), "inputs"),
        (lambda: lm.state_space(inputs=["top", "top_speed"]), "inputs"),
        (lambda: lm.state_space(outputs=[]), "outputs"),
        (lambda: lm.state_space(inputs="bit_torque", outputs="top_speed"), "outputs"),
        (lambda: lm.transfer_function(0.0, outputs="top_torque"), "s"),
        (lambda: lm.transfer_function(np.inf), "s"),
        (lambda: lm.transfer_function([None]), "s"),
        (lambda: lm.simulate(["a", "b"], [1.0, 1.0]), "time_s"),
        (lambda: lm.simulate([0.0, 0.1], ["x", 1.0]), "input_signal"),
        (lambda: lm.modes(count=0), "count"),
        (lambda: lm.simulate([0.0, 0.1, 0.3], [1.0, 1.0, 1.0]), "time_s"),
        (lambda: lm.simulate([0.0], [1.0]), "time_s"),
        (lambda: lm.simulate([0.0, 0.1, 0.2], [1.0, 1.0]), "input_signal"),
        (lambda: lm.simulate([0.0, 0.1, 0.2], [1.0, np.nan, 1.0]), "input_signal"),
        (lambda: lm.simulate([0.0, 0.1, 0.2], [1.0, 1.0, 1.0], hold="cubic"), "hold"),
        (lambda: lm.simulate([0.0, 0.1, 0.2], [1.0, 1.0, 1.0], method="rk4"), "method"),
        (lambda: lm.simulate([0.0, 0.1], [1.0, 1.0], initial_state=[0.0]), "initial_state"),
    ]
    for call, parameter in bad:
        with pytest.raises(InputError) as err:
            call()
        assert err.value.parameter == parameter, call
    fixed_bit = lumped_model(stickslip.with_motion("torsional", bit="fixed"), 5)
    with pytest.raises(InputError, match="fixed bit") as err:
        fixed_bit.state_space(outputs="bit_speed")
    assert err.value.parameter == "outputs"
    # an exactly singular system: a free–free pair of lumps at s = 0 (a rigid body under a
    # constant torque has no steady speed)
    pair = lumped_model(stickslip.with_motion("torsional", top="free"), 2, hysteretic=False)
    with pytest.raises(InputError, match="pole") as err:
        pair.transfer_function(0.0, inputs="top_torque")
    assert err.value.parameter == "s"
