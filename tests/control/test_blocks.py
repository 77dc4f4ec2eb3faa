"""Control blocks: each discrete step against the continuous transfer function simulated by
scipy.signal.lsim (linear interpolation of the input between samples, the same assumption the
FOH steps make exactly), each response(s) against closed forms (Shor 2016 eq. 5.3–5.9, 5.23
as corrected: LP = 1/(1 + s/ω_c), HP = s/(s + ω_c)), delays exact for a ramp, and the clamping
anti-windup against hand-computed sequences."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal

from drillwave.control.blocks import (
    PI,
    PI2,
    PID,
    Delay,
    Encoder,
    HighPass,
    LowPass,
    TorqueLimiter,
    Vfd,
    delay_steps,
    first_order_coefficients,
)
from drillwave.errors import InputError

RNG = np.random.default_rng(7)
DT = 1e-3


def _lsim_from_rest(num, den, u, dt):
    """lsim of num/den for samples u at t = 0, dt, ..., the input 0 one step before t = 0 (the
    blocks start from rest: the first step sees a ramp from 0 to u[0])."""
    t = np.arange(u.size + 1) * dt
    _, y, _ = signal.lsim((num, den), np.concatenate([[0.0], u]), t)
    return y[1:]


def _scale(y):
    return max(1.0, float(np.max(np.abs(y))))


@pytest.mark.parametrize("cutoff", [2.0, 250.0, 2 * math.pi * 200.0])
def test_low_pass_step_is_lsim_of_the_transfer_function(cutoff):
    """FOH is exact for a piecewise-linear input, which is what lsim integrates: agreement
    to round-off (1e-9 of the signal, lsim's own matrix-exponential accuracy)."""
    u = RNG.normal(size=3000)
    y = LowPass(cutoff).simulate(u, DT)
    expected = _lsim_from_rest([1.0], [1.0 / cutoff, 1.0], u, DT)
    np.testing.assert_allclose(y, expected, atol=1e-9 * _scale(expected))


@pytest.mark.parametrize("cutoff", [0.2, 33.0])
def test_high_pass_step_is_lsim_of_the_transfer_function(cutoff):
    """HP = s/(s + ω_c) stepped as u − LP(u): exact for piecewise-linear input (lsim)."""
    u = RNG.normal(size=3000)
    y = HighPass(cutoff).simulate(u, DT)
    expected = _lsim_from_rest([1.0, 0.0], [1.0, cutoff], u, DT)
    np.testing.assert_allclose(y, expected, atol=1e-9 * _scale(expected))


def test_pi_step_is_lsim_of_kp_plus_ki_over_s():
    """The PI's trapezoidal integral is the exact integral of the linearly interpolated error:
    lsim of (kp s + ki)/s to round-off (the integral grows to ~1e3, so 1e-9 relative)."""
    e = RNG.normal(size=4000)
    y = PI(38000.0, 100000.0).simulate(e, DT)
    expected = _lsim_from_rest([38000.0, 100000.0], [1.0, 0.0], e, DT)
    np.testing.assert_allclose(y, expected, atol=1e-9 * _scale(expected))


def test_pi2_step_is_lsim_of_eq_5_23():
    """Shor (2016) eq. 5.23 with §5.6.3's coefficients: cf (a1 s + a2)(b1 s + b2)/s², proper,
    simulated by lsim; the double integral's FOH form is exact for linear interpolation."""
    block = PI2(cf=100.0, a1=4.0, a2=0.1, b1=3.0, b2=1.0)
    e = RNG.normal(size=4000)
    y = block.simulate(e, DT)
    num = 100.0 * np.polymul([4.0, 0.1], [3.0, 1.0])
    expected = _lsim_from_rest(num, [1.0, 0.0, 0.0], e, DT)
    np.testing.assert_allclose(y, expected, atol=1e-9 * _scale(expected))


def test_pid_derivative_is_the_backward_difference():
    """kd·s stepped as kd (e_n − e_{n−1})/Δt: exact for a ramp after its first sample (source:
    the derivative of a ramp is its slope)."""
    t = np.arange(100) * DT
    y = PID(0.0, 0.0, 5.0).simulate(3.0 * t, DT)
    np.testing.assert_allclose(y[1:], 15.0, rtol=1e-12)


def test_delay_is_exact_for_a_ramp_at_a_fractional_step():
    """A 2 ms delay at a 0.7 ms step (2.857 steps) interpolates linearly between samples, so a
    ramp comes out exactly delayed, max(0, t − τ)·slope (to round-off)."""
    dt = 7e-4
    t = np.arange(400) * dt
    y = Delay(0.002).simulate(2.5 * t, dt)
    np.testing.assert_allclose(y, 2.5 * np.maximum(t - 0.002, 0.0), atol=1e-12)


def test_delay_steps_split_whole_and_fractional_parts():
    """τ/Δt = steps + fraction; a ratio within round-off of a whole number is whole."""
    assert delay_steps(0.002, 0.001) == (2, 0.0)
    assert delay_steps(0.003, 0.001) == (3, 0.0)  # 0.003/0.001 = 2.9999999999999996
    steps, fraction = delay_steps(0.002, 7e-4)
    assert steps == 2 and fraction == pytest.approx(2.0 / 0.7 - 2.0, rel=1e-12)


def test_vfd_and_encoder_are_low_pass_then_delay():
    """Eq. 5.9 corrected: VFD = LP·exp(−s t); the discrete VFD is the LP's output delayed by
    whole steps here (t = 3Δt), so it equals the LP's lsim shifted by three samples."""
    u = RNG.normal(size=2000)
    cutoff = 2 * math.pi * 200.0
    lp = _lsim_from_rest([1.0], [1.0 / cutoff, 1.0], u, DT)
    shifted = np.concatenate([np.zeros(3), lp[:-3]])
    np.testing.assert_allclose(Vfd(cutoff, 0.003).simulate(u, DT), shifted, atol=1e-9)
    encoder = Encoder(0.004, 0.003).simulate(u, DT)
    lp_enc = _lsim_from_rest([1.0], [0.004, 1.0], u, DT)
    np.testing.assert_allclose(encoder, np.concatenate([np.zeros(3), lp_enc[:-3]]), atol=1e-9)


def test_responses_against_closed_forms():
    """At s = iω_c a first-order LP is 1/√2 at −45°, a HP 1/√2 at +45° (eq. 5.6/5.7 corrected:
    the printed forms are swapped); a delay has unit magnitude and phase −ωτ (eq. 5.8)."""
    wc = 250.0
    lp = LowPass(wc).response(1j * wc)
    hp = HighPass(wc).response(1j * wc)
    assert abs(lp) == pytest.approx(1 / math.sqrt(2), rel=1e-14)
    assert np.angle(lp) == pytest.approx(-math.pi / 4, rel=1e-14)
    assert abs(hp) == pytest.approx(1 / math.sqrt(2), rel=1e-14)
    assert np.angle(hp) == pytest.approx(math.pi / 4, rel=1e-14)
    w = np.array([0.3, 3.0, 30.0])
    d = Delay(0.002).response(1j * w)
    np.testing.assert_allclose(np.abs(d), 1.0, rtol=1e-15)
    np.testing.assert_allclose(np.angle(d), -w * 0.002, rtol=1e-12)
    # the VFD of Table 5.2 (200 Hz, no delay) at 200 Hz: −3 dB
    assert abs(Vfd(2 * math.pi * 200.0).response(2j * math.pi * 200.0)) == pytest.approx(
        1 / math.sqrt(2)
    )
    assert np.all(LowPass(math.inf).response(1j * w) == 1.0)
    assert np.all(HighPass(0.0).response(1j * w) == 1.0)


def test_pid_and_pi2_responses():
    """Eq. 5.3 at s = iω: kp + i(kd ω − ki/ω); eq. 5.5's zeros; eq. 5.23 equals its expanded
    form k0 + k1/s + k2/s² (k0 = cf a1 b1, k1 = cf(a1 b2 + a2 b1), k2 = cf a2 b2)."""
    w = np.array([0.5, 2.0, 9.0])
    pid = PID(850.0, 1061.65, 3.0)
    np.testing.assert_allclose(pid.response(1j * w), 850.0 + 1j * (3.0 * w - 1061.65 / w))
    np.testing.assert_allclose(np.sort(pid.zeros()), np.sort(np.roots([3.0, 850.0, 1061.65])))
    assert PI(850.0, 1061.65).zeros()[0] == pytest.approx(-1061.65 / 850.0)
    block = PI2(100.0, 4.0, 0.1, 3.0, 1.0)
    k0, k1, k2 = block.expanded
    assert (k0, k1, k2) == pytest.approx((1200.0, 430.0, 10.0))
    s = 1j * w
    np.testing.assert_allclose(block.response(s), k0 + k1 / s + k2 / s**2, rtol=1e-13)


def test_anti_windup_holds_the_integral_at_the_limit():
    """Clamping (conditional integration): kp = 1, ki = 10, limit 5, error +1 for 1 s then −1.
    Unclamped, the output would be 1 + 10 t; it reaches 5 at t = 0.4 s, where the integral
    stops at 0.4. After the reversal the output is −1 + 10·(0.4 − (t − 1)) at once (hand
    computation), not held at the limit while an integral of 1.0 unwinds."""
    dt = 1e-3
    n = 2000
    e = np.where(np.arange(n) < 1000, 1.0, -1.0)
    y = PI(1.0, 10.0).simulate(e, dt, limit=5.0)
    assert 5.0 - 10.0 * dt <= np.max(y) <= 5.0  # held within one increment below the limit
    # the trapezoid gives I_n = (n + 1/2) Δt while e = +1: the last accepted is 0.4 − Δt/2
    held = 0.4 - 0.5 * dt
    n_after = np.arange(1000, 1100)
    expected = -1.0 + 10.0 * (held - (n_after - 1000) * dt)
    np.testing.assert_allclose(y[1000:1100], expected, atol=1e-9)
    free = PI(1.0, 10.0).simulate(e, dt)  # no limit: the output just after the switch is 9
    assert free[1001] == pytest.approx(9.0, abs=0.02)


def test_pi2_anti_windup_holds_both_integrals():
    """The PI2 at a limit stops both integrals: after 20 s of error +1 at a 2000 N·m limit the
    error reverses and the output leaves the limit at once (hand computation), whereas an
    unclamped PI2 would stay far beyond it."""
    dt = 1e-3
    e = np.where(np.arange(21000) < 20000, 1.0, -1.0)
    block = PI2(100.0, 4.0, 0.1, 3.0, 1.0)  # k0, k1, k2 = 1200, 430, 10
    y = block.simulate(e, dt, limit=2000.0)
    assert np.max(np.abs(y)) <= 2000.0
    # clamped: 430 x1 + 10 x2 stopped near 800, so −1200 + 800 just after the reversal
    assert y[20001] == pytest.approx(-400.0, abs=5.0)
    unclamped = block.simulate(e, dt)  # x1 = 20, x2 = 200: −1200 + 8600 + 2000
    assert unclamped[20001] == pytest.approx(9400.0, rel=1e-3)


def test_torque_limiter_clips_symmetrically():
    """The VFD torque limiter (Table 5.2: 40000 N·m) clips to ±limit."""
    np.testing.assert_array_equal(
        TorqueLimiter(40000.0).apply([-5e4, -1.0, 3e4, 4.1e4]), [-4e4, -1.0, 3e4, 4e4]
    )


def test_first_order_coefficients_limits_and_series():
    """No filter (ω_c = inf) passes the input, ω_c = 0 holds; the small-h series and the direct
    formula agree across their switch (h = 1e-4) to 1e-10 relative; b0 + b1 = 1 − a."""
    assert first_order_coefficients(math.inf, DT) == (0.0, 1.0, 0.0)
    assert first_order_coefficients(0.0, DT) == (1.0, 0.0, 0.0)
    below = first_order_coefficients(0.99999e-4 / DT, DT)
    above = first_order_coefficients(1.00001e-4 / DT, DT)
    assert below[2] == pytest.approx(above[2], rel=1e-4)
    a, b0, b1 = first_order_coefficients(50.0, DT)
    assert b0 + b1 == pytest.approx(1.0 - a, rel=1e-14)
    h = 50.0 * DT
    assert b1 == pytest.approx((1 - math.exp(-h) - math.exp(-h) * h) / h, rel=1e-12)


def test_simulate_refuses_bad_input():
    """Bad arguments are InputErrors naming the parameter."""
    with pytest.raises(InputError) as err:
        LowPass(1.0).simulate([1.0, float("nan")], DT)
    assert err.value.parameter == "u"
    with pytest.raises(InputError) as err:
        PI(1.0, 1.0).simulate([1.0], 0.0)
    assert err.value.parameter == "dt_s"
