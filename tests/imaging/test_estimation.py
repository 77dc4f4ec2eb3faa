"""Transfer function, impulse response, cross-correlation and inertia correction of
drillwave.imaging against known linear systems.

Sources: systems built with :func:`scipy.signal.lfilter` (a known FIR and a known IIR) whose
true frequency response is :func:`scipy.signal.freqz`; the expectation of Welch's H1 for a
white input, ``E[Pxy]/E[Pxx] = Σ_k h[k] ρ_w[k] e^{-iωk}`` with ``ρ_w`` the window's
normalised autocorrelation (derived in the test); the coherence of a noisy output,
``γ² = S/(S + N)``; closed forms of eq. 6.10 and 6.12. Tolerances are justified beside each.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.signal import freqz, get_window, lfilter

from drillwave.errors import InputError
from drillwave.imaging.correlation import cross_correlation, whitening_filter
from drillwave.imaging.estimation import TransferEstimate, impulse_response, transfer_function_h1
from drillwave.imaging.inertia import compensate_inertia, inertia_correction, top_drive_reflection
from drillwave.imaging.record import record

FS = 100.0
FIR = np.array([0.5, 0.3, -0.2, 0.1])  # a known short system
IIR_B, IIR_A = np.array([0.4, 0.2]), np.array([1.0, -0.6])  # pole at 0.6: h[k] ~ 0.6^k


def _record(x, y):
    return record(np.arange(x.size) / FS, x, y, source="<test>")


def _white(n, seed=0):
    return np.random.default_rng(seed).standard_normal(n)


def _true(b, a, frequency_hz):
    return freqz(b, a, worN=frequency_hz, fs=FS)[1]


def _tapered(h, nperseg, frequency_hz):
    """The transform of ``h[k]·ρ_w[k]``: what Welch's H1 tends to for a white input.

    E[X_w* Y_w] = σ² Σ_k h[k] e^{-iωk} Σ_n w[n] w[n+k] and E[|X_w|²] = σ² Σ w², so with many
    segments H1 tends to the transform of ``h[k] ρ_w[k]``, ``ρ_w`` the window's normalised
    autocorrelation; ρ_w -> 1 as the segments lengthen, and H1 -> H.
    """
    w = get_window("hann", nperseg)
    rho = np.correlate(w, w, mode="full")[nperseg - 1 :] / (w @ w)
    return _true(h * rho[: h.size], [1.0], frequency_hz)


def test_h1_of_a_noise_free_fir_converges_as_the_record_lengthens():
    # H1's error about its expectation (:func:`_tapered`) is the segment-to-segment leakage,
    # which shrinks as 1/√segments: 16x the record, ~4x less
    errors = []
    for n in (1_000, 16_000, 256_000):
        x = _white(n, seed=n)
        # no detrend: the expectation of :func:`_tapered` is that of the raw segments
        rec = _record(x, lfilter(FIR, [1.0], x))
        est = transfer_function_h1(rec, nperseg=128, detrend="none")
        expected = _tapered(FIR, 128, est.frequency_hz)
        errors.append(float(np.sqrt(np.mean(np.abs(est.h - expected) ** 2))))
        # and the expectation's bias from H itself is the taper's, ρ_w[3] = 1 − 5e-3 here
        true = _true(FIR, [1.0], est.frequency_hz)
        assert np.max(np.abs(est.h - true)) < 1e-2
    assert errors[0] > 2.5 * errors[1] > 2.5 * 2.5 * errors[2]
    assert errors[2] < 5e-4


def test_coherence_tends_to_one_without_noise_as_the_segments_lengthen():
    # without noise only leakage keeps γ² below 1, and it shrinks as the segment grows
    # (measured: 1 − min γ² = 0.25, 0.02, 0.001 for 64, 256, 1024 samples)
    n = 64_000
    x = _white(n, seed=20)
    y = lfilter(FIR, [1.0], x)
    deficits = [
        1.0 - transfer_function_h1(_record(x, y), nperseg=m).coherence.min()
        for m in (64, 256, 1024)
    ]
    assert deficits[0] > 5 * deficits[1] > 25 * deficits[2]
    assert deficits[2] < 5e-3


def test_h1_of_an_iir_tends_to_the_window_tapered_response_and_to_h_as_segments_grow():
    n = 400_000
    x = _white(n, seed=1)
    y = lfilter(IIR_B, IIR_A, x)
    errors = []
    for nperseg in (32, 256):
        est = transfer_function_h1(_record(x, y), nperseg=nperseg, detrend="none")
        h = lfilter(IIR_B, IIR_A, np.r_[1.0, np.zeros(nperseg - 1)])
        # statistical error with 25 000 (3 000) segments: ~1/√segments of |H| ~ 1e-2
        np.testing.assert_allclose(est.h, _tapered(h, nperseg, est.frequency_hz), atol=2e-2)
        errors.append(np.max(np.abs(est.h - _true(IIR_B, IIR_A, est.frequency_hz))))
    assert errors[0] > 0.04  # 32-sample segments taper the 0.6^k tail: a visible bias (0.063)
    assert errors[1] < 0.01


def test_coherence_with_output_noise_follows_signal_over_signal_plus_noise():
    # γ² = |H|² σx² / (|H|² σx² + σn²) = 1/(1 + N/S). Estimator spread with n segments:
    # ≈ √(2/n) γ (1 − γ²) ≤ 0.4 √(2/n); with 3 000 segments, 0.01: 5 of them is 0.05.
    n = 200_000
    x = _white(n, seed=2)
    noise_std = 0.4
    y = lfilter(FIR, [1.0], x) + noise_std * _white(n, seed=3)
    est = transfer_function_h1(_record(x, y), nperseg=128)
    s = np.abs(_true(FIR, [1.0], est.frequency_hz)) ** 2
    theory = s / (s + noise_std**2)
    assert est.n_averages == 1 + (n - 128) // 64
    np.testing.assert_allclose(est.coherence[1:], theory[1:], atol=0.05)
    assert theory.min() < 0.7  # the test sees a real drop of the coherence
    # and H1 stays unbiased by the output noise: within the same statistical spread
    np.testing.assert_allclose(est.h[1:], _true(FIR, [1.0], est.frequency_hz)[1:], atol=0.05)


def test_usable_bandwidth_ends_where_the_input_power_sinks_into_the_noise():
    # an input low-passed to 10 Hz (8th-order Butterworth at 100 Hz): its power falls by
    # 48 dB per octave above 10 Hz, so the output's signal sinks below the noise (0.05, a
    # coherence of 1/2: half the best) between 10 and 15 Hz (measured: γ² = 0.79 at 12.5 Hz,
    # 0.08 at 15.6 Hz)
    from scipy.signal import butter, sosfilt

    n = 100_000
    x = sosfilt(butter(8, 10.0, fs=FS, output="sos"), _white(n, seed=4))
    y = lfilter(FIR, [1.0], x) + 0.05 * _white(n, seed=5)
    band = transfer_function_h1(_record(x, y), nperseg=256).usable_bandwidth_hz()
    assert 10.0 < band < 15.0


def test_h1_impulse_response_is_the_tapered_inverse_transform():
    n = 100_000
    x = _white(n, seed=6)
    est = transfer_function_h1(_record(x, lfilter(FIR, [1.0], x)), nperseg=256)
    ir = impulse_response(est, bandwidth_hz=30.0)
    lag, response = ir  # unpacks as the interface's (lag_s, response)
    from drillwave.imaging.filters import gaussian_input, gaussian_sigma_s

    taper = gaussian_input(est.frequency_hz, gaussian_sigma_s(30.0))
    expected = np.fft.irfft(_true(FIR, [1.0], est.frequency_hz) * taper, 256)[: lag.size]
    # H1's error here is ~1e-3 per bin (previous tests), its inverse transform averages it
    np.testing.assert_allclose(response, expected, atol=2e-3)
    assert lag[1] == pytest.approx(1 / FS)
    assert lag.size == 129 and ir.method == "h1" and ir.bandwidth_hz == 30.0


def test_deconvolution_recovers_a_system_exactly_without_noise():
    n = 20_000
    x = _white(n, seed=7)
    y = lfilter(IIR_B, IIR_A, x)
    ir = impulse_response(_record(x, y), method="deconvolution", max_lag_s=0.6)
    true = lfilter(IIR_B, IIR_A, np.r_[1.0, np.zeros(60)])
    # 61 taps of a response that decays as 0.6^k: the cut tail (0.6^61 ~ 3e-14) and GCV's
    # tiny λ leave round-off
    np.testing.assert_allclose(ir.response, true, atol=1e-8)
    assert ir.regularisation < 1e-6


def test_deconvolution_of_a_start_up_from_rest():
    # a smooth start (raised-cosine ramp) from rest through the IIR, recorded from the
    # start: at_rest uses every row of the convolution, the transient included
    n = 600
    t = np.arange(n) / FS
    x = np.where(t < 1.0, 0.5 - 0.5 * np.cos(math.pi * t), 1.0) + 0.01 * _white(n, seed=8)
    y = lfilter(IIR_B, IIR_A, x)
    ir = impulse_response(_record(x, y), method="deconvolution", max_lag_s=0.5, at_rest=True)
    true = lfilter(IIR_B, IIR_A, np.r_[1.0, np.zeros(50)])
    np.testing.assert_allclose(ir.response, true, atol=1e-6)  # noise-free: exact


def test_gcv_and_the_l_curve_choose_a_near_optimal_regularisation_with_noise():
    n = 4_000
    x = lfilter([1.0], [1.0, -0.95], _white(n, seed=9))  # a red input: ill-conditioned
    y = lfilter(IIR_B, IIR_A, x) + 0.5 * _white(n, seed=10)
    rec = _record(x, y)
    true = lfilter(IIR_B, IIR_A, np.r_[1.0, np.zeros(40)])

    def error(reg):
        r = impulse_response(rec, method="deconvolution", max_lag_s=0.4, regularisation=reg)
        return float(np.linalg.norm(r.response - true)), r.regularisation

    oracle = min(error(float(lam))[0] for lam in np.logspace(-10, 0, 41))
    unregularised, _ = error(0.0)
    for rule in ("gcv", "lcurve"):
        e, lam = error(rule)
        assert lam > 0
        # GCV estimates the predictive risk, not this error: within 2x of the best λ on the
        # grid, and better than none
        assert e < 2.0 * oracle
        assert e < unregularised


def test_prewhitened_cross_correlation_is_the_normalised_impulse_response():
    # a red AR(1) input (pole 0.9) through the FIR: after whitening both signals the
    # correlation is h[k]/‖h‖; unwhitened, each tap is smeared over the input's ~10-sample
    # correlation time. Spread of a correlation estimate: 1/√n = 0.002 per lag.
    n = 200_000
    x = lfilter([1.0], [1.0, -0.9], _white(n, seed=11))
    y = lfilter(FIR, [1.0], x)
    corr = cross_correlation(_record(x, y), max_lag_s=0.2)
    lag, c = corr
    assert lag.size == 41 and lag[20] == 0.0
    expected = np.zeros(41)
    expected[20:24] = FIR / np.linalg.norm(FIR)
    np.testing.assert_allclose(c, expected, atol=0.01)
    plain = cross_correlation(_record(x, y), max_lag_s=0.2, prewhiten=False).correlation
    assert np.max(np.abs(plain - expected)) > 0.3


def test_yule_walker_whitening_filter_recovers_an_ar2_model():
    n = 100_000
    a1, a2 = 1.2, -0.5  # x[n] = 1.2 x[n-1] − 0.5 x[n-2] + e[n]: stable (|poles| = 0.71)
    x = lfilter([1.0], [1.0, -a1, -a2], _white(n, seed=12))
    filt = whitening_filter(x, order=4)
    # Yule–Walker's spread is ~1/√n = 0.003; higher orders come out ~0
    np.testing.assert_allclose(filt, [1.0, -a1, -a2, 0.0, 0.0], atol=0.015)


def test_inertia_correction_removes_j_domega_dt_exactly_for_a_quadratic_speed():
    t = np.arange(200) / FS
    speed = 0.5 + 2.0 * t - 0.3 * t**2  # [rad/s]
    pipe = 1000.0 + 50.0 * np.sin(t)  # [N·m]
    inertia = 40.0  # [kg·m²]
    measured = pipe + inertia * (2.0 - 0.6 * t)  # eq. 6.10: τ_vfd = τ_pipe + J dΩ/dt
    corrected = inertia_correction(_record(speed, measured), inertia_kg_m2=inertia)
    # the FIR derivative is exact for a quadratic (test_filters)
    np.testing.assert_allclose(corrected.output, pipe, atol=1e-9)
    assert corrected.output_name.endswith("less J dΩ/dt")


def test_compensate_inertia_subtracts_j_omega_j():
    f = np.linspace(0.0, 10.0, 11)
    z0, inertia = 500.0, 30.0
    est = TransferEstimate(
        frequency_hz=f,
        h=z0 + 1j * 2 * math.pi * f * inertia,
        coherence=np.ones_like(f),
        n_averages=1,
        nperseg=20,
        window="hann",
        overlap=0.5,
        fs_hz=20.0,
    )
    np.testing.assert_allclose(compensate_inertia(est, inertia_kg_m2=inertia).h, z0, atol=1e-9)


def test_top_drive_reflection_closed_forms():
    z0, inertia = 500.0, 30.0  # [N·m·s/rad], [kg·m²]
    corner = z0 / inertia / (2 * math.pi)  # ωJ = Z0
    r = top_drive_reflection([0.0, corner, 1e4], pipe_impedance_n_m_s=z0, inertia_kg_m2=inertia)
    # a pure inertia reflects all the power; Γ turns from −1 (a speed-controlled end) to +1
    np.testing.assert_allclose(r.power_reflectivity, 1.0, atol=1e-12)
    assert r.reflection[0] == pytest.approx(-1.0)
    assert r.reflection[1] == pytest.approx((1j - 1) / (1j + 1))  # (jωJ − Z0)/(jωJ + Z0)
    assert r.reflection[2].real == pytest.approx(1.0, abs=1e-3)
    # the share of the measured torque that is pipe torque, Z0/(Z0 + jωJ): 1/√2 at the corner
    assert abs(r.transmission[1]) == pytest.approx(1 / math.sqrt(2))
    np.testing.assert_allclose(r.transmission, (1 - r.reflection) / 2, atol=1e-12)
    # a friction equal to the pipe's impedance and no inertia: a matched end, nothing back
    matched = top_drive_reflection(
        [1.0], pipe_impedance_n_m_s=z0, inertia_kg_m2=0.0, friction_n_m_s=z0
    )
    assert abs(matched.reflection[0]) < 1e-12 and matched.power_absorbed[0] == 1.0


@pytest.mark.parametrize(
    ("call", "parameter"),
    [
        (lambda r: transfer_function_h1(r, nperseg=8), "nperseg"),
        (lambda r: transfer_function_h1(r, overlap=1.0), "overlap"),
        (lambda r: transfer_function_h1(r, window="no-such-window"), "window"),
        (lambda r: transfer_function_h1("not a record"), "record"),
        (lambda r: impulse_response(r, method="raw"), "method"),
        (
            lambda r: impulse_response(r, method="deconvolution", regularisation=-1),
            "regularisation",
        ),
        (lambda r: impulse_response(r, method="deconvolution", max_lag_s=1e3), "max_lag_s"),
        (lambda r: cross_correlation(r, order=0), "order"),
        (lambda r: inertia_correction(r, inertia_kg_m2=-1.0), "inertia_kg_m2"),
    ],
)
def test_bad_arguments_are_named(call, parameter):
    x = _white(400, seed=13)
    with pytest.raises(InputError) as info:
        call(_record(x, x))
    assert info.value.parameter == parameter


def test_transfer_estimate_follows_the_result_protocol():
    import matplotlib

    matplotlib.use("Agg")
    x = _white(4_000, seed=14)
    est = transfer_function_h1(_record(x, lfilter(FIR, [1.0], x)), nperseg=256)
    data = est.to_json()
    assert data["frequency_hz"] == est.frequency_hz.tolist()
    assert data["h_real"] == est.h.real.tolist() and data["warnings"] == []
    frame = est.to_dataframe()
    assert list(frame.columns) == ["frequency_hz", "h_real", "h_imag", "h_abs", "coherence"]
    assert "30 segments of 256 samples" in est.summary()  # 1 + (4000 - 256) // 128
    assert len(est.plot().axes) == 2
