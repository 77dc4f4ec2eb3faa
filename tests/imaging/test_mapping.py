"""Time–space maps, images, dispersion compensation and reflector picking of
drillwave.imaging against systems written down from first principles in this file.

Sources, all independent of drillwave's solvers:

- a lossy torsional line with impedance steps, speed imposed at the top, its surface
  impedance in closed form by the reflection recursion ``R_top = e^{-2iωτ} a (r + R)/(1 + rR)``
  and ``Z_in = Z₁ (1 − R)/(1 + R)`` (:func:`_line_impedance`), delays of whole samples so its
  discrete impulse response is exact;
- the free–free rod struck at one end (d'Alembert): the end's velocity
  ``v(t) = [F(t) + 2 Σ_n F(t − 2nL/c)] / Z``;
- a flexural echo of the Euler–Bernoulli dispersion relation ``ω = a k²`` (eq. 6.3), with the
  free end's reflection −i of a propagating wave.

Each test states the resolution limit ``max(2cΔt, c/(2B))`` it allows, in metres.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from drillwave.errors import InputError
from drillwave.imaging.dispersion import (
    dispersion_compensation,
    flexural_constant,
    flexural_image,
)
from drillwave.imaging.mapping import (
    deconvolution_image,
    map_image,
    time_space_map,
    transfer_image,
    xcorr_image,
)
from drillwave.imaging.picking import pick_reflectors, resolution_limit
from drillwave.imaging.record import record

C = 3200.0  # torsional wave speed of steel [m/s]
FS = 125.0  # laboratory logging rate [Hz]
SAMPLE_M = C / (2 * FS)  # one sample of two-way lag in one-way distance: 12.8 m


def _line_impedance(frequency_hz, sections, round_trip_loss=0.3, bottom=1.0):
    """Surface torque/speed of a line of ``(impedance, length)`` sections, top speed-imposed.

    Speed waves: ``ω = ω⁺ + ω⁻``, torque ``τ = Z (ω⁺ − ω⁻)``; at a step from Z₁ down into Z₂
    the speed reflection is ``r = (Z₁ − Z₂)/(Z₁ + Z₂)``; the bottom reflects ``bottom``
    (+1 free, −1 fixed); a uniform loss takes ``round_trip_loss`` of the amplitude over the
    whole line and back, shared by length.
    """
    omega = 2 * math.pi * np.asarray(frequency_hz, dtype=float)
    total = sum(length for _, length in sections)
    refl = np.full(omega.shape, complex(bottom))
    for i in range(len(sections) - 1, -1, -1):
        z, length = sections[i]
        decay = (1.0 - round_trip_loss) ** (length / total)
        refl = refl * decay * np.exp(-2j * omega * length / C)
        if i > 0:
            r = (sections[i - 1][0] - z) / (sections[i - 1][0] + z)
            refl = (r + refl) / (1 + r * refl)
    return sections[0][0] * (1 - refl) / (1 + refl)


def _line_record(sections, duration_s, seed=0, noise_std=0.0, bottom=1.0):
    """White-noise speed (held over 0.1–2 s like §6.5.2, ±1) through the line."""
    rng = np.random.default_rng(seed)
    n = int(duration_s * FS) + 1
    holds = rng.uniform(0.1, 2.0, size=n)
    edges = np.cumsum(np.maximum(1, np.round(holds * FS)).astype(int))
    level = rng.choice([-1.0, 1.0], size=edges.size)
    speed = level[np.searchsorted(edges, np.arange(n), side="right")]
    m = 2**16  # 524 s of impulse response: the echoes have decayed by 0.7^145
    h = np.fft.irfft(_line_impedance(np.fft.rfftfreq(m, 1 / FS), sections, bottom=bottom), m)
    torque = np.fft.irfft(np.fft.rfft(speed, 2 * m) * np.fft.rfft(h, 2 * m), 2 * m)[:n]
    torque = torque + noise_std * rng.standard_normal(n)
    return record(np.arange(n) / FS, speed, torque, source="<test line>")


# 5 in pipe to 4492.8 m, collars 6.9 times heavier to 5747.2 m: both whole samples of lag
LAB = [(1.0, 351 * SAMPLE_M), (6.9, 98 * SAMPLE_M)]
LAB_FEATURES = (351 * SAMPLE_M, 449 * SAMPLE_M)


def test_time_space_map_halves_the_two_way_lag():
    lag = np.array([-0.01, 0.0, 0.5, 1.0])
    d, img = time_space_map(lag, np.array([9.0, 1.0, 2.0, 3.0]), 3200.0)
    np.testing.assert_allclose(d, [0.0, 800.0, 1600.0])
    np.testing.assert_allclose(img, [1.0, 2.0, 3.0])
    d1, _ = time_space_map(lag, np.zeros(4), 3200.0, two_way=False)
    np.testing.assert_allclose(d1, [0.0, 1600.0, 3200.0])


def test_the_closed_form_line_is_the_reflection_series():
    # the impulse response of the recursion, expanded by hand for a free uniform line with a
    # round-trip amplitude of 0.8: Z (1 − R)/(1 + R) with R = 0.8 e^{-2iωT} is
    # Z [1 + 2 Σ_n (−R)^n], spikes of 2Z(−0.8)^n every 2T (5 samples: the line is 5 samples
    # of two-way lag long); the circular wrap after 1024 samples carries 0.8^204 ~ 1e-20
    m = 1024
    z = _line_impedance(np.fft.rfftfreq(m, 1 / FS), [(2.0, 5 * SAMPLE_M)], round_trip_loss=0.2)
    h = np.fft.irfft(z, m)
    expected = np.zeros(m)
    expected[0] = 2.0
    n = np.arange(1, (m - 1) // 5 + 1)
    expected[5 * n] = 4.0 * (-0.8) ** n
    np.testing.assert_allclose(h, expected, atol=1e-9)


def test_pick_reflectors_finds_isolated_gaussians_and_merges_closer_than_resolution():
    d = np.arange(0.0, 6000.0, 10.0)

    def pulse(at, amplitude, width=60.0):
        return amplitude * np.exp(-0.5 * ((d - at) / width) ** 2)

    image = pulse(0.0, 5.0) + pulse(2003.0, 1.0) + pulse(3500.0, -0.8) + pulse(3560.0, -0.3)
    found = pick_reflectors(d, image, resolution_m=190.0)
    # the parabola through three samples of a Gaussian 6 samples wide: within 1 m
    assert found.features_m.size == 2
    assert found.features_m[0] == pytest.approx(2003.0, abs=1.0)
    # two reflectors 60 m apart, closer than the resolution, are one pick between them,
    # nearer the stronger: within half the resolution of it
    assert 3500.0 < found.features_m[1] < 3530.0
    np.testing.assert_allclose(found.uncertainty_m, 95.0)  # ± half the resolution
    np.testing.assert_allclose(found.amplitude, [1.0, -1.0], atol=0.1)
    assert found.to_json()["features_m"] == found.features_m.tolist()
    assert list(found.to_dataframe()["feature_m"]) == found.features_m.tolist()
    assert "2 reflector(s), resolution 190 m" in found.summary()
    assert "resolution 623.36 ft" in found.summary("oilfield")  # 190 m / 0.3048
    # the direct arrival at 0 is searched when asked for, and a prior on the length cuts
    near = pick_reflectors(d, image, resolution_m=190.0, min_distance_m=0.0, max_distance_m=3000)
    assert near.features_m.size == 0  # the peak at 0 sits on the range's edge: not a peak
    assert pick_reflectors(d, image, resolution_m=190.0, max_distance_m=3000).features_m.size == 1


def test_pick_reflectors_on_an_envelope_finds_a_wavelet_centre():
    d = np.arange(0.0, 20.0, 0.01)
    wavelet = np.exp(-0.5 * ((d - 7.2) / 0.1) ** 2) * np.sin(2 * math.pi * (d - 7.2) / 0.08)
    lobes = pick_reflectors(d, wavelet, resolution_m=0.2, min_relative_height=0.5)
    centre = pick_reflectors(d, wavelet, resolution_m=0.2, envelope=True)
    assert abs(lobes.features_m[0] - 7.2) > 0.01  # |image| peaks on a lobe
    np.testing.assert_allclose(centre.features_m, [7.2], atol=0.01)


def test_transfer_and_xcorr_images_of_the_closed_form_line():
    # 400 s, output noise of about half the torque's spread; B = 8.5 Hz as §6.5.2:
    # resolution max(2·3200/125, 3200/17) = 188 m one-way
    rec = _line_record(LAB, 400.0, seed=1, noise_std=1.0)
    resolution = resolution_limit(C, FS, 8.5)
    assert resolution == pytest.approx(188.2, abs=0.1)
    for image in (
        transfer_image(rec, wave_speed_m_s=C, bandwidth_hz=8.5),
        xcorr_image(rec, wave_speed_m_s=C, bandwidth_hz=8.5),
        deconvolution_image(rec, wave_speed_m_s=C, bandwidth_hz=8.5, max_lag_s=6.0),
    ):
        found = image.reflectors(max_distance_m=6000.0)
        assert image.resolution_m == pytest.approx(resolution)
        assert found.features_m.size == 2, (image.method, found.features_m)
        np.testing.assert_allclose(found.features_m, LAB_FEATURES, atol=resolution)
        # heavier collars: a positive torque echo; the free bit below them: negative
        assert found.amplitude[0] > 0 > found.amplitude[1]


def test_deconvolution_of_a_stuck_bit_start_up_from_rest():
    # the rig start-up of §6.5.3 as a closed-form line: pipe, heavy pipe 4.2 times heavier
    # from 1216 m, collars 22.3 times from 1459.2 m to a stuck (fixed) bit at 1523.2 m; at
    # rest, then a 1.5 s speed ramp, 8 s at 125 Hz, no noise. The ramp's band is ~1 Hz, yet
    # an exact record deconvolves to every step, 64 m apart, at the sampling resolution
    # 2cΔt = 51.2 m (each pick within half of it)
    sections = [(1.0, 95 * SAMPLE_M), (4.2, 19 * SAMPLE_M), (22.3, 5 * SAMPLE_M)]
    ends = np.cumsum([length for _, length in sections])
    n = 1001
    t = np.arange(n) / FS
    speed = np.clip((t - 1.0) / 1.5, 0.0, 1.0) * 6.28
    m = 2**15
    z = _line_impedance(np.fft.rfftfreq(m, 1 / FS), sections, round_trip_loss=0.1, bottom=-1.0)
    h = np.fft.irfft(z, m)
    torque = np.fft.irfft(np.fft.rfft(speed, 2 * m) * np.fft.rfft(h, 2 * m), 2 * m)[:n]
    image = deconvolution_image(record(t, speed, torque), wave_speed_m_s=C, at_rest=True)
    # searched to the bit and half a resolution on: the next pick, 1587 m, is the echo
    # inside the collars (one collar round trip after the bit's)
    found = image.reflectors(max_distance_m=ends[-1] + 25.6)
    assert image.resolution_m == pytest.approx(51.2)
    np.testing.assert_allclose(found.features_m, ends, atol=image.resolution_m / 2)
    assert np.all(found.amplitude > 0)  # heavier below, and a fixed end: positive echoes


def test_map_image_of_a_struck_rod_from_dalembert():
    # velocity at the struck end of a free-free rod: each round trip 2L/c adds 2F/Z;
    # 50 kHz and c = 5188.7 m/s: 2cΔt = 0.208 m, the half-sine of 0.1 ms a bandwidth of
    # ~10 kHz, c/(2B) = 0.26 m — the resolution allowed
    fs, c, length, contact = 50_000.0, 5188.7, 7.2, 1e-4
    t = np.arange(5000) / fs
    force = np.where(t < contact, np.sin(math.pi * t / contact), 0.0)
    velocity = force.copy()
    for n in range(1, 10):
        delay = 2 * n * length / c
        shifted = t - delay
        velocity += (
            2
            * np.where((shifted >= 0) & (shifted < contact), force.max(), 0.0)
            * (np.sin(math.pi * np.clip(shifted, 0, contact) / contact))
        )
    rec = record(t, force, velocity, source="<rod>")
    image = map_image(rec, wave_speed_m_s=c, max_lag_s=0.004)
    found = image.reflectors()
    limit = max(resolution_limit(c, fs, None), c / (2 * 1e4))
    np.testing.assert_allclose(found.features_m, [length], atol=limit / 2)


def _flexural_echo(fs, n, length, contact, a):
    t = np.arange(n) / fs
    force = np.where(t < contact, np.sin(math.pi * t / contact), 0.0)
    nf = 4 * n
    w = 2 * math.pi * np.fft.rfftfreq(nf, 1 / fs)
    k = np.sqrt(w / a)
    spectrum = np.fft.rfft(force, nf) * (1 - 1j * np.exp(-2j * k * length))
    return t, force, np.fft.irfft(spectrum, nf)[:n]


def test_dispersion_compensation_gathers_a_flexural_echo_at_the_beam_end():
    # a 50 × 10 mm steel bar (a = 15 m²/s), a 0.1 ms blow, 50 kHz: the echo of the far end
    # of a 7.2 m beam, smeared over 2 ms by dispersion, compensated back to 7.2 m. Allowed:
    # π/k_max one-way, 0.078 m at 10 kHz (2 % of the length is 0.144 m)
    e, rho, area, inertia = 210e9, 7800.0, 5e-4, 0.05 * 0.01**3 / 12
    a = flexural_constant(e, rho, area, inertia)
    fs, length = 50_000.0, 7.2
    t, force, y = _flexural_echo(fs, 2**14, length, 1e-4, a)
    kw = dict(youngs_modulus_pa=e, density_kg_m3=rho, area_m2=area, second_moment_m4=inertia)
    d, h = dispersion_compensation(y, fs, band_hz=(200.0, 10_000.0), max_distance_m=12.0, **kw)
    found = pick_reflectors(d, h.real, resolution_m=0.078, envelope=True)
    np.testing.assert_allclose(found.features_m, [length], atol=0.039)
    image = flexural_image(record(t, force, y), band_hz=(200.0, 10_000.0), **kw)
    assert image.envelope and image.resolution_m == pytest.approx(0.078, abs=0.001)
    np.testing.assert_allclose(image.reflectors(max_distance_m=12.0).features_m, [7.2], atol=0.04)
    # without compensation, mapped at the group speed of the band's centre, the echo is
    # spread: the middle half of its energy covers metres, compensated centimetres

    def spread(distance, values):
        energy = np.cumsum(np.abs(values) ** 2)
        energy /= energy[-1]
        return np.interp(0.75, energy, distance) - np.interp(0.25, energy, distance)

    c_mid = 2 * math.sqrt(a * 2 * math.pi * 5000.0)
    raw_d = c_mid * t / 2
    late = (raw_d > 2.0) & (t > 2e-4)  # after the blow
    far = (d > 2.0) & (d < 12.0)
    assert spread(raw_d[late], y[late]) > 20 * spread(d[far], h[far])


@pytest.mark.parametrize(
    ("call", "parameter"),
    [
        (lambda: time_space_map([0.0, 1.0], [1.0], 3200.0), "response"),
        (lambda: time_space_map([0.0], [1.0], -1.0), "wave_speed_m_s"),
        (lambda: pick_reflectors([0.0, 1.0, 2.0], [0, 1, 0], resolution_m=0.0), "resolution_m"),
        (lambda: pick_reflectors([0.0, 2.0, 3.0], [0, 1, 0], resolution_m=1.0), "distance_m"),
        (
            lambda: pick_reflectors(
                [0.0, 1.0, 2.0],
                [0, 1, 0],
                resolution_m=1.0,
                envelope=False,
                min_relative_height=2.0,
            ),
            "min_relative_height",
        ),
        (
            lambda: dispersion_compensation(
                np.ones(64),
                100.0,
                youngs_modulus_pa=1.0,
                density_kg_m3=1.0,
                area_m2=1.0,
                second_moment_m4=-1.0,
            ),
            "second_moment_m4",
        ),
        (
            lambda: dispersion_compensation(
                np.ones(64),
                100.0,
                youngs_modulus_pa=1.0,
                density_kg_m3=1.0,
                area_m2=1.0,
                second_moment_m4=1.0,
                band_hz=(10.0, 80.0),
            ),
            "band_hz",
        ),
    ],
)
def test_bad_arguments_are_named(call, parameter):
    with pytest.raises(InputError) as info:
        call()
    assert info.value.parameter == parameter
