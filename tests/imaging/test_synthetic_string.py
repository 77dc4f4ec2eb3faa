"""The laboratory string of Shor (2016) §6.5.2 as a synthetic record.

Independent sources: the closed-form transfer function of the line (transfer matrices, no
time stepping) against drillwave's characteristics solver; the lossless line's travel times
2L/c and the reflection coefficient of eq. 6.9 for the first echo; scipy's Welch estimates for
the transfer function's convergence.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal

from drillwave.errors import InputError
from drillwave.imaging.record import Record
from drillwave.imaging.resolution import reflection_coefficient
from drillwave.imaging.synthetic_string import (
    RPM,
    _line,
    laboratory_string,
    laboratory_transfer_function,
    torsional_impedance,
)

C_T = math.sqrt(80e9 / 7800)  # torsional wave speed of the steel [m/s], eq. 6.7


def test_truth_describes_the_string_of_the_dissertation():
    rec = laboratory_string(20.0)
    assert isinstance(rec, Record)
    truth = rec.truth
    assert truth["features_m"] == [4500.0, 5750.0]
    assert truth["bha_top_m"] == 4500.0 and truth["bit_m"] == truth["length_m"] == 5750.0
    assert truth["wave_speed_m_s"] == pytest.approx(3202.6, abs=0.05)  # §6.3.2's speed
    # 5 in 19.5 lb/ft pipe and 6 3/4 x 2 13/16 in collars: J sqrt(G rho), by hand
    z_pipe = math.pi / 32 * (0.127**4 - (4.276 * 0.0254) ** 4) * math.sqrt(80e9 * 7800)
    assert truth["impedance_n_m_s_rad"][0] == pytest.approx(z_pipe, rel=1e-12)
    assert truth["impedance_relative"][1] == pytest.approx(6.93, abs=0.01)
    # max(2 c / 125 Hz, c / (2 * 8.5 Hz)) = 188.4 m one-way (376.8 m two-way, §6.5.2's 376 m)
    assert truth["resolution_m"] == pytest.approx(188.4, abs=0.05)
    assert rec.fs_hz == pytest.approx(125.0)
    assert rec.input_unit == "rad/s" and rec.output_unit == "N*m"
    assert rec.source == "<synthetic:laboratory>"


def test_white_noise_is_plus_minus_two_rpm_with_holds_from_a_tenth_to_two_seconds():
    rec = laboratory_string(400.0)
    speed = rec.input[1:]  # at rest at t = 0
    assert set(np.round(np.unique(speed) / RPM, 9)) == {-2.0, 2.0}
    jumps = np.flatnonzero(np.diff(speed)) + 1
    holds = np.diff(jumps) / rec.fs_hz
    # each hold is drawn in [0.1, 2] s and rounded to whole 8 ms samples
    assert holds.min() >= 0.1 - 0.5 / rec.fs_hz and holds.max() <= 2.0 + 0.5 / rec.fs_hz
    assert holds.mean() == pytest.approx(1.05, rel=0.1)  # uniform: mean 1.05 s, ~380 holds


def test_seed_reproduces_and_changes_the_record():
    a = laboratory_string(30.0, seed=3)
    b = laboratory_string(30.0, seed=3)
    c = laboratory_string(30.0, seed=4)
    np.testing.assert_array_equal(a.input, b.input)
    np.testing.assert_array_equal(a.output, b.output)
    assert not np.array_equal(a.input, c.input)


def test_noise_is_added_to_the_torque_with_its_standard_deviation():
    clean = laboratory_string(100.0, seed=1)
    noisy = laboratory_string(100.0, seed=1, noise_std=10.0)
    np.testing.assert_array_equal(clean.input, noisy.input)
    # 12 501 samples: the sample std of Gaussian noise is within 2 % (6 sigma) of 10 N·m
    assert np.std(noisy.output - clean.output) == pytest.approx(10.0, rel=0.02)


def test_solver_matches_the_closed_form_transfer_function():
    """Logged at the wave-step rate, every delay of the line is a whole number of samples and
    the solver's record is the exact convolution of the speed with the line's response; the
    impulse response decays (the amplitude halves per 3.6 s round trip) long before the
    zero-padded FFT could wrap it."""
    line = _line(6.25, 0.5)[0]
    fs = 1.0 / line.time_step_s
    rec = laboratory_string(60.0, fs_hz=fs)
    n = rec.time_s.size
    f = np.fft.rfftfreq(2 * n, 1.0 / fs)
    predicted = np.fft.irfft(laboratory_transfer_function(f) * np.fft.rfft(rec.input, 2 * n))[:n]
    # measured 1.7e-6: the remaining wrap-around of the decayed response and round-off
    assert np.sqrt(np.mean((predicted - rec.output) ** 2)) / np.std(rec.output) < 1e-4


def test_lossless_echoes_arrive_at_two_way_travel_times_with_eq_6_9_amplitude():
    """A speed step held from the first sample: the torque is Z_pipe Δω until the BHA's echo
    (2 × 4500 m / c), then Z Δω (1 + 2Γ) with Γ = (a − 1)/(a + 1) the torque reflection at the
    pipe–collar step (the speed-controlled top reflects torque with +1); the bit's echo
    changes it again at 2 × 5750 m / c."""
    fs = 1000.0
    rec = laboratory_string(
        5.0, fs_hz=fs, period_range_s=(100.0, 100.0), round_trip_loss=0.0, seed=0
    )
    step = rec.input[1]
    z_pipe = torsional_impedance(0.127, 4.276 * 0.0254)
    a = rec.truth["impedance_relative"][1]
    t_bha, t_bit = 2 * 4500.0 / C_T, 2 * 5750.0 / C_T
    t = rec.time_s
    before = (t > 0.01) & (t < t_bha - 0.005)
    np.testing.assert_allclose(rec.output[before], z_pipe * step, rtol=1e-9)
    after = (t > t_bha + 0.005) & (t < t_bit - 0.005)
    gamma = reflection_coefficient(a)
    np.testing.assert_allclose(rec.output[after], z_pipe * step * (1 + 2 * gamma), rtol=1e-9)
    # the first sample off each plateau: within one sample (1 ms) and one solver step (2 ms)
    first_bha = t[np.flatnonzero(~np.isclose(rec.output, z_pipe * step) & (t > 0.01))[0]]
    assert first_bha == pytest.approx(t_bha, abs=3e-3)
    plateau = z_pipe * step * (1 + 2 * gamma)
    first_bit = t[np.flatnonzero(~np.isclose(rec.output, plateau) & (t > t_bha + 0.005))[0]]
    assert first_bit == pytest.approx(t_bit, abs=3e-3)


def test_h1_estimate_converges_to_the_true_transfer_function():
    """scipy's Welch H1 (32.8 s segments) against the closed form times the zero-order hold
    of the 125 Hz speed, up to 8.5 Hz: the error falls with the record's length."""
    errors, coherences = [], []
    for duration in (100.0, 400.0):
        rec = laboratory_string(duration)
        f, pxy = signal.csd(rec.input, rec.output, fs=rec.fs_hz, nperseg=4096)
        _, pxx = signal.welch(rec.input, fs=rec.fs_hz, nperseg=4096)
        _, coh = signal.coherence(rec.input, rec.output, fs=rec.fs_hz, nperseg=4096)
        hold = np.sinc(f / rec.fs_hz) * np.exp(-1j * np.pi * f / rec.fs_hz)
        true = laboratory_transfer_function(f) * hold
        band = (f > 0.2) & (f <= 8.5)
        errors.append(np.linalg.norm((pxy / pxx - true)[band]) / np.linalg.norm(true[band]))
        coherences.append(np.median(coh[band]))
    # measured 0.23 -> 0.17 with coherence 0.90 / 0.88: leakage of the 32.8 s segments
    # dominates and falls with averaging
    assert errors[1] < 0.8 * errors[0]
    assert errors[1] < 0.25
    assert min(coherences) > 0.8


def test_band_limited_impulse_response_shows_bha_and_bit_within_the_resolution():
    """The closed-form transfer function, low-passed at 8.5 Hz and inverted, has its two
    largest echoes at the BHA top and the bit (one-way distance c·lag/2), within the
    188 m resolution limit max(2 c Δt, c/(2B))."""
    fs = 125.0
    n = 2**15
    f = np.fft.rfftfreq(n, 1 / fs)
    taper = np.where(f <= 8.5, np.cos(0.5 * np.pi * f / 8.5) ** 2, 0.0)
    response = np.fft.irfft(laboratory_transfer_function(f) * taper, n)
    distance = np.arange(n) / fs * C_T / 2
    window = (distance > 1000) & (distance < 8000)
    peaks, _ = signal.find_peaks(np.abs(response[window]))
    largest = peaks[np.argsort(-np.abs(response[window][peaks]))[:2]]
    found = np.sort(distance[window][largest])
    np.testing.assert_allclose(found, [4500.0, 5750.0], atol=188.4)


@pytest.mark.parametrize(
    ("kwargs", "parameter"),
    [
        ({"duration_s": 0}, "duration_s"),
        ({"duration_s": 1e5}, "duration_s"),
        ({"fs_hz": 50.0}, "fs_hz"),
        ({"seed": -1}, "seed"),
        ({"noise_std": -1.0}, "noise_std"),
        ({"amplitude_rpm": 0.0}, "amplitude_rpm"),
        ({"period_range_s": (2.0, 0.1)}, "period_range_s"),
        ({"period_range_s": (0.001, 2.0)}, "period_range_s"),
        ({"period_range_s": "fast"}, "period_range_s"),
        ({"cell_length_m": 7.0}, "cell_length_m"),
        ({"cell_length_m": 0.5}, "cell_length_m"),
        ({"round_trip_loss": 1.0}, "round_trip_loss"),
    ],
)
def test_bad_arguments_name_their_parameter(kwargs, parameter):
    with pytest.raises(InputError) as err:
        laboratory_string(**{"duration_s": 10.0, **kwargs})
    assert err.value.parameter == parameter


def test_transfer_function_refuses_negative_frequencies():
    with pytest.raises(InputError) as err:
        laboratory_transfer_function([-1.0, 2.0])
    assert err.value.parameter == "frequency_hz"
