"""The free–free beam struck by a hammer (Shor 2016 §6.5.1).

Independent sources: the free–free rod's natural frequencies n c/(2L) and travel time 2L/c,
impulse–momentum (the rigid-body velocity after the blow is impulse / mass), the published
free–free Euler–Bernoulli eigenvalues βL = 4.7300, 7.8532, 10.9956, 14.1372, 17.2788
(e.g. Blevins, Formulas for natural frequency and mode shape, table 8-1) and the numerical
orthogonality of the mode shapes.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import signal

from drillwave.errors import InputError
from drillwave.imaging.synthetic_beam import (
    beam_hammer,
    free_free_eigenvalues,
    free_free_mode_shape,
)

C_A = math.sqrt(210e9 / 7800)  # axial wave speed of the steel [m/s], eq. 6.6
L = 7.2


def _peaks(rec, count):
    """Frequencies of the ``count`` lowest clear peaks of the output's spectrum [Hz], refined
    by a parabola through the log-magnitude of three bins."""
    spectrum = np.abs(np.fft.rfft(rec.output * np.hanning(rec.output.size)))
    f = np.fft.rfftfreq(rec.output.size, 1 / rec.fs_hz)
    # 1 % of the largest: above the aliases of the pulse's harmonics beyond Nyquist (~0.2 %)
    idx, _ = signal.find_peaks(spectrum, prominence=1e-2 * spectrum.max())
    idx = idx[:count]
    y0, y1, y2 = (np.log(spectrum[idx + k]) for k in (-1, 0, 1))
    shift = 0.5 * (y0 - y2) / (y0 - 2 * y1 + y2)
    return (idx + shift) * (f[1] - f[0])


def test_free_free_eigenvalues_are_the_published_ones():
    np.testing.assert_allclose(
        free_free_eigenvalues(5), [4.7300, 7.8532, 10.9956, 14.1372, 17.2788], atol=1e-4
    )
    # cos βL cosh βL = 1 holds, and the roots tend to (n + 1/2) π
    beta = free_free_eigenvalues(60)
    # (cosh βL grows as e^βL: the product is checked where it keeps digits)
    np.testing.assert_allclose(np.cos(beta[:6]) * np.cosh(beta[:6]), 1.0, rtol=1e-6)
    assert beta[-1] == pytest.approx(60.5 * math.pi, abs=1e-12)


def test_mode_shapes_are_orthonormal_up_to_high_modes():
    beta = free_free_eigenvalues(120)[[0, 1, 2, 60, 119]]
    x = np.linspace(0.0, 1.0, 40001)
    phi = free_free_mode_shape(beta, x)
    gram = np.trapezoid(phi[:, None, :] * phi[None, :, :], x, axis=-1)
    # ∫ φ_m φ_n dx / L = δ_mn; trapezoid error of mode 120 on 40 000 intervals ~ 1e-5
    np.testing.assert_allclose(gram, np.eye(5), atol=2e-5)
    np.testing.assert_allclose(phi[:, 0], 2.0, rtol=1e-12)  # free end: φ(0) = 2


def test_axial_echo_arrives_after_two_travel_times():
    rec = beam_hammer("axial", contact_time_s=2e-4)
    t = rec.time_s
    quiet = (t > 2e-4 + 1.5 / rec.fs_hz) & (t < 2 * L / C_A - 1.5 / rec.fs_hz)
    assert np.all(rec.output[quiet] == 0.0)  # d'Alembert: nothing until the far end echoes
    first = t[np.flatnonzero((t > 3e-4) & (np.abs(rec.output) > 1e-6))[0]]
    assert first == pytest.approx(2 * L / C_A, abs=1.0 / rec.fs_hz)
    assert rec.truth["features_m"] == [L]
    assert rec.truth["wave_speed_m_s"] == pytest.approx(5188.7, abs=0.05)


def test_axial_impulse_gives_the_rigid_body_velocity():
    """Impulse–momentum: the rod's mean velocity after the blow is impulse / mass; the
    struck end's velocity, averaged over whole round trips, is that too (each period carries
    the pulse twice at amplitude 1/Z)."""
    rec = beam_hammer("axial", contact_time_s=3e-4, duration_s=0.2)
    impulse = np.sum(rec.input) / rec.fs_hz  # the sample averages integrate exactly
    assert impulse == pytest.approx(2 * 1000.0 * 3e-4 / math.pi, rel=1e-12)
    velocity = np.cumsum(rec.output) / rec.fs_hz  # at the half-sample points
    period = 2 * L / C_A
    t = rec.time_s + 0.5 / rec.fs_hz
    whole = (t > 3e-4) & (t <= 3e-4 + 60 * period)
    mass = rec.truth["mass_kg"]
    # sample mean of a smooth periodic velocity over 60 periods (8300 samples): ~1e-4
    assert np.mean(velocity[whole]) == pytest.approx(impulse / mass, rel=2e-3)
    assert rec.truth["rigid_body_velocity_m_s"] == pytest.approx(impulse / mass)


def test_axial_spectrum_peaks_at_n_c_over_2l():
    rec = beam_hammer("axial", fs_hz=20_000.0, duration_s=1.0, contact_time_s=2e-4)
    found = _peaks(rec, 5)
    # 1 Hz bins, refined: within 0.3 Hz of 360.33 n Hz
    np.testing.assert_allclose(found, np.arange(1, 6) * C_A / (2 * L), atol=0.3)
    np.testing.assert_allclose(
        rec.truth["natural_frequencies_hz"][:5], np.arange(1, 6) * C_A / 14.4
    )


def test_flexural_spectrum_peaks_at_the_euler_bernoulli_frequencies():
    rec = beam_hammer(
        "flexural", fs_hz=5000.0, duration_s=4.0, contact_time_s=1e-3, damping_ratio=1e-3
    )
    ei_over_rho_a = 210e9 * 0.0254**2 / 12 / 7800
    beta = np.array([4.7300, 7.8532, 10.9956, 14.1372, 17.2788, 20.4204])
    expected = beta**2 * math.sqrt(ei_over_rho_a) / (2 * math.pi * L**2)
    found = _peaks(rec, 6)
    # 0.25 Hz bins, refined: within 0.05 Hz (the 2.6 Hz first mode to 0.2 %)
    np.testing.assert_allclose(found, expected, atol=0.05)
    assert rec.truth["features_m"] == [pytest.approx(L - 0.015)]
    # the bound of §6.3.2: phase speed at the 25 kHz Nyquist frequency of a 50 kHz record
    default = beam_hammer("flexural", duration_s=0.01)
    assert default.truth["wave_speed_m_s"] == pytest.approx(2436.2, rel=4e-3)


def test_flexural_blow_moves_the_struck_end_as_a_rigid_body_would_on_average():
    """Translation plus rotation about the centre of a free body struck at its end: the
    struck end's mean velocity is (4 − 6 x/L) impulse / mass at x from it; the elastic modes
    average out over many periods."""
    rec = beam_hammer(
        "flexural", fs_hz=5000.0, duration_s=4.0, contact_time_s=1e-3, damping_ratio=0.0
    )
    velocity = np.cumsum(rec.output) / rec.fs_hz
    x = rec.truth["sensor_m"]
    expected = (4 - 6 * x / L) * rec.truth["rigid_body_velocity_m_s"]
    # the first mode (2.6 Hz, 10 periods in 4 s) leaves a residue of about 1 %
    assert np.mean(velocity[rec.time_s > 0.1]) == pytest.approx(expected, rel=0.03)


def test_noise_is_seeded():
    a = beam_hammer("axial", noise_std=1.0, seed=5, duration_s=0.01)
    b = beam_hammer("axial", noise_std=1.0, seed=5, duration_s=0.01)
    c = beam_hammer("axial", noise_std=1.0, seed=6, duration_s=0.01)
    np.testing.assert_array_equal(a.output, b.output)
    assert not np.array_equal(a.output, c.output)


def test_record_units_and_names():
    rec = beam_hammer("flexural", duration_s=0.01)
    assert rec.source == "<synthetic:beam-flexural>"
    assert rec.input_unit == "N" and rec.output_unit == "m/s^2"
    assert rec.fs_hz == pytest.approx(50_000.0)


@pytest.mark.parametrize(
    ("kwargs", "parameter"),
    [
        ({"kind": "torsional"}, "kind"),
        ({"length_m": 0}, "length_m"),
        ({"contact_time_s": 1e-5}, "contact_time_s"),
        ({"contact_time_s": 1.0}, "contact_time_s"),
        ({"fs_hz": -1}, "fs_hz"),
        ({"duration_s": 1e-4}, "duration_s"),
        ({"duration_s": 1e3}, "duration_s"),
        ({"peak_force_n": 0}, "peak_force_n"),
        ({"sensor_m": 8.0}, "sensor_m"),
        ({"noise_std": -1}, "noise_std"),
        ({"seed": 1.5}, "seed"),
        ({"damping_ratio": 1.0}, "damping_ratio"),
        ({"round_trip_loss": -0.1}, "round_trip_loss"),
    ],
)
def test_bad_arguments_name_their_parameter(kwargs, parameter):
    with pytest.raises(InputError) as err:
        beam_hammer(**{"duration_s": 0.01, **kwargs})
    assert err.value.parameter == parameter


def test_eigenvalue_count_is_checked():
    with pytest.raises(InputError) as err:
        free_free_eigenvalues(0)
    assert err.value.parameter == "count"
