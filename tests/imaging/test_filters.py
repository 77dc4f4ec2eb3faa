"""Filters of drillwave.imaging.filters against exact small cases.

Sources: closed forms (a polynomial's derivative, a Gaussian's Fourier transform, the sum of
a sinusoid over whole periods), the Butterworth magnitude ``1/(1 + (f/fc)^(2n))`` and
scipy.signal's own frequency response (:func:`scipy.signal.sosfreqz`) for the zero-phase
pass, which squares it. Tolerances are float64 round-off unless a comment says otherwise.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.signal import butter, sosfreqz

from drillwave.errors import InputError
from drillwave.imaging import filters

FS = 100.0


def test_matched_filter_peaks_at_the_template_copy_with_its_energy():
    # a copy of the template starting at sample 40: the output there is Σ template², and the
    # output around it is the template's autocorrelation (symmetric about the peak)
    template = np.array([1.0, -2.0, 3.0, 0.5])
    signal = np.zeros(100)
    signal[40:44] = template
    out = filters.matched_filter(signal, template)
    assert out.shape == signal.shape
    assert int(np.argmax(out)) == 40
    assert out[40] == pytest.approx(float(template @ template), rel=1e-12)
    auto = np.correlate(template, template, mode="full")  # numpy's own, lags -3..3
    np.testing.assert_allclose(out[37:44], auto, atol=1e-12)


def test_matched_filter_with_a_delta_template_returns_the_signal_and_works_on_axis():
    rng = np.random.default_rng(0)
    signal = rng.standard_normal((3, 50))
    np.testing.assert_allclose(filters.matched_filter(signal, [1.0]), signal, atol=1e-12)
    # along axis 0 of the transposed array: the same numbers
    np.testing.assert_allclose(
        filters.matched_filter(signal.T, [0.0, 1.0], axis=0).T,
        np.concatenate([signal[:, 1:], np.zeros((3, 1))], axis=1),
        atol=1e-12,
    )


def test_detrend_removes_a_line_and_a_mean_exactly():
    t = np.arange(200) / FS
    wave = np.sin(2 * math.pi * 5.0 * t)  # 5 Hz over 2 s: whole periods, zero mean
    line = 3.0 + 2.0 * t
    removed = filters.detrend(wave + line)
    # the least-squares line of a whole-period sine is not zero (its slope against t), so the
    # reference is scipy's fit of the sine alone: detrend is linear in its input
    np.testing.assert_allclose(removed, filters.detrend(wave), atol=1e-12)
    np.testing.assert_allclose(filters.detrend(line), 0.0, atol=1e-12)
    np.testing.assert_allclose(filters.detrend(wave + 7.0, kind="constant"), wave, atol=1e-12)


def test_fir_derivative_is_exact_for_a_polynomial_of_its_order_edges_included():
    t = np.arange(60) / FS
    quadratic = 1.0 - 4.0 * t + 2.5 * t**2
    np.testing.assert_allclose(filters.fir_derivative(quadratic, FS), -4.0 + 5.0 * t, atol=1e-9)
    cubic = t**3 - t
    d = filters.fir_derivative(cubic, FS, window_length=7, polyorder=3)
    np.testing.assert_allclose(d, 3 * t**2 - 1.0, atol=1e-9)
    # a cubic through the 5-tap quadratic differentiator, whose interior taps are
    # [-2, -1, 0, 1, 2]/(10 h): Σ k (t + k h)³ / (10 h) = 3 t² + 3.4 h², an error of 3.4 h²
    d2 = filters.fir_derivative(cubic, FS, window_length=5, polyorder=2)
    h = 1.0 / FS
    np.testing.assert_allclose(d2[2:-2] - (3 * t[2:-2] ** 2 - 1.0), 3.4 * h**2, rtol=1e-6)


def test_gaussian_input_falls_to_half_at_its_bandwidth_and_is_a_unit_area_gaussian():
    band = 8.5
    sigma = filters.gaussian_sigma_s(band)
    assert filters.gaussian_input(band, sigma) == pytest.approx(0.5, rel=1e-12)
    assert filters.gaussian_input(0.0, sigma) == 1.0
    # a unit sample through the filter: samples of exp(-t²/2σ²)/(σ√2π) times Δt, the pulse
    # whose transform eq. 6.14 is (σ·fs = 5.5 samples: its spectrum at Nyquist is e^-150,
    # so sampling and truncation errors are round-off)
    fs = 250.0
    delta = np.zeros(401)
    delta[200] = 1.0
    out = filters.gaussian_filter(delta, fs, band)
    t = (np.arange(401) - 200) / fs
    pulse = np.exp(-(t**2) / (2 * sigma**2)) / (sigma * math.sqrt(2 * math.pi)) / fs
    np.testing.assert_allclose(out, pulse, atol=1e-12)


def test_gaussian_filter_does_not_wrap_one_end_onto_the_other():
    fs = 100.0
    signal = np.zeros(64)
    signal[0] = 1.0  # a pulse at the very start spreads before it, not onto the end
    out = filters.gaussian_filter(signal, fs, 10.0)
    # a circular filter would put 0.87 of the peak at the last sample (one sample before the
    # first); what is left is the spectrum's cut at Nyquist, e^{-½(σπ fs)²} = 3e-8 of the
    # peak, an alternating ripple spread over the block
    assert np.max(np.abs(out[32:])) < 1e-9
    assert out[0] == pytest.approx(out.max())


def test_butterworth_is_zero_phase_with_the_squared_magnitude():
    fs, cutoff, order = 200.0, 10.0, 2
    t = np.arange(4000) / fs
    for f in (5.0, 10.0, 20.0):
        x = np.cos(2 * math.pi * f * t)
        y = filters.butterworth(x, fs, cutoff, order=order)
        mid = slice(1000, 3000)  # away from the ends' transients
        # |H|² of the digital Butterworth: the analog prototype at the bilinear transform's
        # warped frequency tan(πf/fs)/tan(πfc/fs)
        warped = math.tan(math.pi * f / fs) / math.tan(math.pi * cutoff / fs)
        gain = 1.0 / (1.0 + warped ** (2 * order))
        sos = butter(order, cutoff, output="sos", fs=fs)
        _, h = sosfreqz(sos, worN=[f], fs=fs)
        assert abs(h[0]) ** 2 == pytest.approx(gain, rel=1e-9)
        # zero phase: the output is the input times |H|², not shifted (the steady state
        # away from the ends; the edge transients of sosfiltfilt decay within ~200 samples)
        np.testing.assert_allclose(y[mid], gain * x[mid], atol=1e-6)
    # −6 dB at the cutoff: the two passes of a −3 dB filter
    y = filters.butterworth(np.cos(2 * math.pi * cutoff * t), fs, cutoff)
    assert np.max(np.abs(y[1000:3000])) == pytest.approx(0.5, abs=1e-3)


def test_butterworth_band_pass_needs_two_increasing_frequencies():
    x = np.ones(100)
    with pytest.raises(InputError, match="cutoff_hz"):
        filters.butterworth(x, FS, 10.0, btype="bandpass")
    with pytest.raises(InputError, match="cutoff_hz"):
        filters.butterworth(x, FS, 60.0)  # above Nyquist
    with pytest.raises(InputError, match="btype"):
        filters.butterworth(x, FS, 10.0, btype="notch")


def test_moving_average_cancels_a_whole_period_and_keeps_a_line():
    n = np.arange(300)
    period = 15
    wave = np.sin(2 * math.pi * n / period)
    out = filters.moving_average(wave, period)
    np.testing.assert_allclose(out[period:-period], 0.0, atol=1e-12)
    line = 2.0 * n + 1.0
    np.testing.assert_allclose(filters.moving_average(line, 5)[2:-2], line[2:-2], atol=1e-9)


@pytest.mark.parametrize(
    ("call", "parameter"),
    [
        (lambda: filters.fir_derivative(np.ones(10), 0.0), "fs_hz"),
        (lambda: filters.fir_derivative(np.ones(10), FS, window_length=4), "window_length"),
        (lambda: filters.fir_derivative(np.ones(10), FS, polyorder=5), "polyorder"),
        (lambda: filters.fir_derivative(np.ones(3), FS), "signal"),
        (lambda: filters.detrend(np.ones(10), kind="quadratic"), "kind"),
        (lambda: filters.moving_average(np.ones(10), 0), "window"),
        (lambda: filters.matched_filter(np.ones(10), np.ones((2, 2))), "template"),
        (lambda: filters.gaussian_sigma_s(-1.0), "bandwidth_hz"),
        (lambda: filters.detrend([1.0, np.nan, 2.0]), "signal"),
        (lambda: filters.detrend(np.ones(10), axis=3), "axis"),
    ],
)
def test_bad_arguments_are_named(call, parameter):
    with pytest.raises(InputError) as info:
        call()
    assert info.value.parameter == parameter
