"""Issue 10's must-holds for the imaging methods, end to end on the synthetic experiments of
drillwave.imaging.synthetic_* (the laboratory string of Shor 2016 §6.5.2, the hanging beam of
§6.5.1, the rig start-up of §6.5.3).

Independent sources: each experiment's ``truth`` (the lengths it was built with) and, for the
transfer function, :func:`~drillwave.imaging.synthetic_string.laboratory_transfer_function`
(the same line in closed form by transfer matrices). Every tolerance is the issue's: a
feature within the resolution limit ``max(2 c Δt, c/(2B))`` one-way (stated in metres in each
test), the beam within 2 %, the rig's string length within 2 % and its BHA top within 10 %.
"""

from __future__ import annotations

import functools

import numpy as np
import pytest

from drillwave.imaging.dispersion import flexural_image
from drillwave.imaging.estimation import transfer_function_h1
from drillwave.imaging.inertia import inertia_correction
from drillwave.imaging.mapping import deconvolution_image, map_image, transfer_image, xcorr_image
from drillwave.imaging.picking import resolution_limit
from drillwave.imaging.synthetic_beam import beam_hammer
from drillwave.imaging.synthetic_rig import rig
from drillwave.imaging.synthetic_string import laboratory_string, laboratory_transfer_function

USABLE_BANDWIDTH_HZ = 8.5  # Shor 2016 §6.5.2's low pass of the Zebra images
LAB_NOISE_NM = 50.0  # torque noise, about 0.4 of the torque's spread (130 N·m)


def _assert_found(features_m, truth_m, tolerance_m, label):
    for target in truth_m:
        errors = np.abs(np.asarray(features_m) - target)
        assert errors.size and errors.min() <= tolerance_m, (
            f"{label}: nothing within {tolerance_m:.1f} m of {target:.1f} m in {features_m}"
        )


@pytest.mark.parametrize("duration_s", [400.0, 100.0])
def test_laboratory_string_bha_top_and_bit_by_transfer_function_and_cross_correlation(
    duration_s,
):
    # resolution one-way: max(2·3202.6/125, 3202.6/(2·8.5)) = max(51.2, 188.4) = 188.4 m
    rec = laboratory_string(duration_s=duration_s, noise_std=LAB_NOISE_NM, seed=3)
    c = rec.truth["wave_speed_m_s"]
    limit = resolution_limit(c, rec.fs_hz, USABLE_BANDWIDTH_HZ)
    assert limit == pytest.approx(188.4, abs=0.1)
    assert limit == pytest.approx(rec.truth["resolution_m"])
    length = rec.truth["length_m"]
    for image in (
        transfer_image(rec, wave_speed_m_s=c, bandwidth_hz=USABLE_BANDWIDTH_HZ),
        xcorr_image(rec, wave_speed_m_s=c, bandwidth_hz=USABLE_BANDWIDTH_HZ),
    ):
        # picks inside the string (its length plus one resolution: the bit's own echo)
        found = image.reflectors(max_distance_m=length + limit)
        label = f"{image.method}, {duration_s:g} s"
        _assert_found(found.features_m, rec.truth["features_m"], limit, label)
        assert found.features_m.size == 2, (label, found.features_m)  # nothing spurious
        np.testing.assert_allclose(found.uncertainty_m, limit / 2)


def test_laboratory_h1_converges_to_the_true_transfer_function_as_the_record_lengthens():
    # Noise-free records of 100, 400 and 1600 s (Welch segments a quarter of each). The
    # record holds the speed between samples, so the reference is the line's H times the
    # zero-order hold sinc(f/fs) e^{-iπf/fs}; aliases of the hold leave a floor of a few
    # per cent. Measured: relative RMS error over 0.5–8.5 Hz 0.39, 0.089, 0.046; 1 − median
    # coherence 0.32, 0.037, 0.005 (the leakage of segments shorter than the echoes' decay).
    errors, deficits = [], []
    for duration_s in (100.0, 400.0, 1600.0):
        rec = laboratory_string(duration_s=duration_s)
        est = transfer_function_h1(rec)
        f = est.frequency_hz
        band = (f > 0.5) & (f < USABLE_BANDWIDTH_HZ)
        true = laboratory_transfer_function(f[band]) * np.sinc(f[band] / rec.fs_hz)
        true = true * np.exp(-1j * np.pi * f[band] / rec.fs_hz)
        errors.append(
            np.sqrt(np.mean(np.abs(est.h[band] - true) ** 2) / np.mean(np.abs(true) ** 2))
        )
        deficits.append(1.0 - float(np.median(est.coherence[band])))
    assert errors[0] > 1.5 * errors[1] > 1.5 * 1.5 * errors[2]
    assert errors[2] < 0.06
    assert deficits[0] > deficits[1] > deficits[2]
    assert deficits[2] < 0.01  # coherence -> 1 without noise


def test_beam_length_from_the_axial_time_space_map():
    # 50 kHz, c = 5188.7 m/s: 2cΔt = 0.208 m; 2 % of 7.2 m is 0.144 m
    rec = beam_hammer("axial")
    c = rec.truth["wave_speed_m_s"]
    image = map_image(rec, wave_speed_m_s=c, max_lag_s=0.004, envelope=True)
    assert image.resolution_m == pytest.approx(0.208, abs=0.001)
    found = image.reflectors()
    (far_end,) = rec.truth["features_m"]
    assert found.features_m.size >= 1
    assert found.features_m[0] == pytest.approx(far_end, rel=0.02)


def test_beam_length_from_the_dispersion_compensated_flexural_image():
    # the Euler–Bernoulli modal beam, sensor 1.5 cm from the struck end: the far end is
    # 7.185 m away; compensated over 0–25 kHz, resolution π/k_max = 0.196 m; 2 % is 0.144 m
    rec = beam_hammer("flexural")
    t = rec.truth
    image = flexural_image(
        rec,
        youngs_modulus_pa=t["youngs_modulus_pa"],
        density_kg_m3=t["density_kg_m3"],
        area_m2=t["area_m2"],
        second_moment_m4=t["second_moment_m4"],
        max_distance_m=2.5 * t["length_m"],
    )
    assert image.resolution_m == pytest.approx(0.196, abs=0.001)
    found = image.reflectors()
    (far_end,) = t["features_m"]
    assert found.features_m.size >= 1
    assert found.features_m[0] == pytest.approx(far_end, rel=0.02)


@functools.lru_cache(maxsize=2)
def _rig_start_up_features(torque):
    # The default start-up (the T700-like land well of synthetic_rig.startup_case: 2880 m
    # of 5 in pipe, HWDP to the BHA top at 3020 m, collars to the bit at 3200 m), the bit
    # stuck, 10 s logged at 100 Hz, seed 0. The drive's torque less J dΩ/dt (eq. 6.10,
    # J = 1200 kg·m²), or the pipe torque of a sub below the top drive; deconvolved from
    # rest (every lag of the record, λ by GCV) and mapped with the case's √(G/ρ), not the
    # line's own speed. Resolution 2cΔt = 2·3178.4/100 = 63.6 m (the deconvolution's band
    # is the record's own). Picks out to 1.3 L (the bit's echo and its multiples beyond).
    rec = rig("startup", torque=torque)
    t = rec.truth
    if torque == "vfd":
        rec = inertia_correction(rec, inertia_kg_m2=t["top_drive_inertia_kg_m2"])
    image = deconvolution_image(rec, wave_speed_m_s=t["wave_speed_m_s"], at_rest=True)
    assert image.resolution_m == pytest.approx(63.6, abs=0.1)
    found = image.reflectors(max_distance_m=1.3 * t["length_m"])
    return found.features_m, t


# Measured picks (m) inside the string: VFD torque corrected 2210, 2355, 2456 (ghosts of the
# correction's 313 N·m error at the ramp's corners, 1.5 s apart), 3000.4, 3183.4; pipe
# torque 2871.2, 3003.7, 3192.7. A map at the case's speed places the line's steps at
# c × its travel times, 2871.2, 3008.4 and 3191.3 m: its relaxation mechanisms run the waves
# 0.27 % faster than √(G/ρ) (synthetic_rig.STARTUP_LOSS_FACTOR).


@pytest.mark.parametrize("torque", ["vfd", "pipe"])
def test_rig_start_up_bha_top_within_ten_percent(torque):
    features, t = _rig_start_up_features(torque)
    # BHA top at 3020.0 m: within 302.0 m (measured 3000.4 m from the VFD, 3003.7 m pipe)
    assert t["bha_top_m"] == pytest.approx(3020.0)
    _assert_found(features, [t["bha_top_m"]], 302.0, "BHA top")


@pytest.mark.parametrize("torque", ["vfd", "pipe"])
def test_rig_start_up_string_length_within_two_percent(torque):
    features, t = _rig_start_up_features(torque)
    # the bit at 3200.0 m: within 64.0 m (measured 3183.4 m from the VFD, 3192.7 m pipe)
    assert t["length_m"] == pytest.approx(3200.0)
    _assert_found(features, [t["length_m"]], 64.0, "string length")
    # the 180 m of collars are resolved: the BHA top and the bit are two picks
    near = np.asarray(features)[np.abs(np.asarray(features) - 3110.0) < 200.0]
    assert near.size == 2, features
