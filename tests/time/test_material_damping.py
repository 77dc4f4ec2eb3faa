"""Material damping of the time-domain line (relaxation mechanisms) against the frequency
domain's loss factor.

Sources: the definition of the loss factor of a complex modulus (Shor 2016 eq. 3.105,
§3.4.1: ``ζ = η/2`` at every mode of a uniformly damped string); the transfer-matrix model of
the same string — its natural frequencies and undamped mode shapes
(:mod:`drillwave.frequency.modes`), whose modal strain energies weighted by each element's η
give the hysteretic damping ratio of each mode to first order in η, and its steady harmonic
response (:func:`drillwave.frequency.solve.solve`); and rigid-body mechanics (a material loss
does not act on a string that turns without twisting).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.optimize import curve_fit
from scipy.signal import butter, sosfiltfilt

import drillwave as dw
from drillwave.attachments import Attachment
from drillwave.errors import InputError
from drillwave.frequency.modes import mode_shapes, natural_frequencies
from drillwave.frequency.solve import Source, solve
from drillwave.model import build_model
from drillwave.time import BitLaw, run_line, time_line
from drillwave.time.relaxation import RELAXATION_BAND_HZ, fit_relaxation


@pytest.mark.parametrize("eta", [0.01, 0.02, 0.1])
def test_the_fit_gives_the_loss_factor_over_the_band(eta):
    """The stepped line's loss factor ``Im G*/Re G*`` (with the kernel's discrete update at a
    2.9 ms step) is η within 10.5 % from 0.05 to 20 Hz (measured at most 8.3 %, 8.3 % and 9.6 %:
    three mechanisms' ripple; the brief asks 10-20 %); the real modulus equals G at the
    reference frequency (to round-off); strengths are ≥ 0 with a sum below 1 (a positive
    static stiffness)."""
    fit = fit_relaxation(eta, reference_hz=0.28, time_step_s=2.877e-3)
    f = np.geomspace(*RELAXATION_BAND_HZ, 400)
    np.testing.assert_allclose(fit.loss_factor_at(f), eta, rtol=0.105)
    assert fit.modulus_ratio([0.28])[0].real == pytest.approx(1.0, abs=2e-5)
    assert np.all(fit.strengths >= 0) and fit.strengths.sum() < 1
    assert 0 < fit.relaxed_ratio < 1 < fit.unrelaxed_ratio


def test_the_fit_refuses_bad_arguments():
    """Loss factor at or above 1, a reversed band, no mechanisms: InputError naming them."""
    with pytest.raises(InputError) as err:
        fit_relaxation(1.0, reference_hz=1.0)
    assert err.value.parameter == "loss_factor"
    with pytest.raises(InputError) as err:
        fit_relaxation(0.01, reference_hz=1.0, band_hz=(20.0, 0.05))
    assert err.value.parameter == "band_hz"
    with pytest.raises(InputError) as err:
        fit_relaxation(0.01, reference_hz=1.0, mechanisms=0)
    assert err.value.parameter == "mechanisms"


@pytest.fixture(scope="module")
def stickslip_model():
    return build_model(dw.load_case("stickslip"), motion="torsional")


def _strain_energy_damping(model, count):
    """Hysteretic damping ratio of each mode, ½ Σ η_e U_e / Σ U_e over the elements' strain
    energies U_e of the transfer-matrix model's undamped mode shapes (fixed top, free bit)."""
    line = model.line
    ends = {"motion": "torsional", "top": Attachment.fixed(), "bit": Attachment.free()}
    freqs = natural_frequencies(line, count=count, **ends)
    shapes = mode_shapes(line, freqs, **ends)
    stiffness = np.asarray(line.stiffness) / np.asarray(line.length_m)
    energy = stiffness * np.diff(shapes, axis=1) ** 2
    eta = np.asarray(line.loss_factor)
    return freqs, 0.5 * (energy * eta).sum(axis=1) / energy.sum(axis=1)


def _decay_fit(t, x, f_guess, zeta_guess, rate):
    """Frequency [Hz] and damping ratio of one mode: band-pass around it, then a damped cosine
    fitted over 1.5 decay times from 15 s on."""
    band = min(0.25 * f_guess, 0.4)
    sos = butter(3, [f_guess - band, f_guess + band], btype="band", fs=rate, output="sos")
    y = sosfiltfilt(sos, x)
    tau = 1.0 / (zeta_guess * 2 * math.pi * f_guess)
    keep = (t > 15.0) & (t < min(15.0 + 1.5 * tau, t[-1] - 15.0))
    s, y = t[keep] - 15.0, y[keep]

    def ring(s, a, sigma, f, phase):
        return a * np.exp(-sigma * s) * np.cos(2 * math.pi * f * s + phase)

    best = None
    for phase in (0.0, 1.5, 3.0, 4.5):
        guess = [np.abs(y[:200]).max(), 1.0 / tau, f_guess, phase]
        popt, _ = curve_fit(ring, s, y, p0=guess, maxfev=20000)
        residual = float(np.sum((ring(s, *popt) - y) ** 2))
        if best is None or residual < best[0]:
            best = (residual, popt)
    _, sigma, f, _ = best[1]
    return f, sigma / math.hypot(2 * math.pi * f, sigma)


def test_modal_damping_of_the_first_ten_modes_matches_the_loss_factors(stickslip_model):
    """The stickslip string (loss factors 0.01 / 0.02 / 0.1, no BHA lump), fixed at the top,
    free at the bit, released turning at 1 rad/s, 300 s at 15 ft cells: each of the first 10
    modes' frequency and damping ratio from its free decay at the bit, against the
    transfer-matrix natural frequencies and the hysteretic damping ratios from modal strain
    energy. Measured: frequencies +0.3 % to +1.5 % (the causal model's dispersion, about
    (η/π) ln(f/f_ref) in wave speed, f_ref the first mode); damping ratios 0.91-1.06 of the
    hysteretic ones (the three mechanisms' ±10 % ripple of η). Bounds 2 % and 15 %. The
    earlier viscous conversion at the first mode gave 5.2× at mode 1 (the collars' η acting on
    their motion, not their twist) and 0.07-0.32 at modes 2-10."""
    freqs, zeta = _strain_energy_damping(stickslip_model, 10)
    line = time_line(stickslip_model, cell_length_m=4.572, bit_inertia_kg_m2=0.0)
    assert line.material_damping == "relaxation"
    rate = 100.0
    run = run_line(line, 300.0, top="fixed", bit="free", initial_speed=1.0, output_rate_hz=rate)
    for f0, z0 in zip(freqs, zeta, strict=True):
        f, z = _decay_fit(run.time_s, run.bit_speed, f0, z0, rate)
        assert f == pytest.approx(f0, rel=0.02)
        assert z == pytest.approx(z0, rel=0.15)


@pytest.mark.parametrize("fraction", [0.4, 0.95, 2.6, 5.1])
def test_harmonic_steady_state_with_a_loss_factor_matches_the_transfer_matrix(
    uniform_pipe_case, fraction
):
    """|ω_bit / ω_top| of 1000 m of pipe with η = 0.05 driven by a sinusoidal top speed, free
    bit, against the transfer-matrix engine with the complex modulus G(1 + iη), the line's
    reference frequency (``damping_frequency_hz``) at the drive frequency. At 0.4 and 0.95 of
    the first mode c/(4L) (the flank, |H| = 11) and between higher modes (2.6, 5.1): measured
    0.09 %, 2.2 %, 0.7 %, 2.6 % (the ±10 % ripple of η near a resonance); bound 4 %. With the
    reference left at the first mode, the causal model's dispersion (2.6 % in wave speed at
    5.1 c/(4L) for η = 0.05) moves the higher resonances: 9 % and 28 % at 2.6 and 5.1."""
    case = uniform_pipe_case(length=1000.0, loss_factor=0.05)
    model = build_model(case, motion="torsional")
    c = math.sqrt(79.3e9 / 7850.0)
    f = fraction * c / 4000.0
    reference = solve(
        model.line,
        [f],
        motion="torsional",
        top=Attachment.free(),
        bit=Attachment.free(),
        sources=[Source(0, 1.0, kind="displacement")],
    )
    expected = abs(reference.displacement[-1, 0] / reference.displacement[0, 0])
    line = time_line(model, cell_length_m=10.0, damping_frequency_hz=f)
    duration = 40.0
    times = line.chain_times(duration)
    run = run_line(
        line, duration, top="speed", bit="free", setpoint_rad_s=np.sin(2 * np.pi * f * times)
    )
    keep = run.time_s >= duration - math.floor(8.0 * f) / f
    basis = np.column_stack(
        [np.sin(2 * np.pi * f * run.time_s[keep]), np.cos(2 * np.pi * f * run.time_s[keep])]
    )
    top = np.linalg.lstsq(basis, run.top_speed[keep], rcond=None)[0]
    bit = np.linalg.lstsq(basis, run.bit_speed[keep], rcond=None)[0]
    assert math.hypot(*bit) / math.hypot(*top) == pytest.approx(expected, rel=0.04)


def test_a_rigidly_turning_string_is_not_resisted(stickslip_model):
    """Free top and free bit, the whole string turning at 1 rad/s: with the relaxation model the
    speed stays exactly 1 rad/s (no twist, no memory torque; to 1e-12) over 60 s, where the
    viscous conversion (dampers to ground) brakes it (measured: below 0.8 rad/s)."""
    for model_name in ("relaxation", "viscous"):
        line = time_line(stickslip_model, material_damping=model_name)
        run = run_line(line, 60.0, top="free", bit="free", initial_speed=1.0)
        if model_name == "relaxation":
            np.testing.assert_allclose(run.bit_speed, 1.0, atol=1e-12)
            np.testing.assert_allclose(run.top_speed, 1.0, atol=1e-12)
        else:
            assert run.bit_speed[-1] < 0.8


def test_steady_rotation_under_load_settles_without_creep(stickslip_model):
    """Top held at 1 rad/s, 3 kN·m at the bit (a Stribeck law with a = 0, b = 2000 N·m·s/rad,
    c = 1000 N·m: a damper that absorbs the waves): the string winds up, its memory torques
    relax (the slowest in 2.1 s), and over 60-90 s the bit turns at the top's speed (1e-6;
    measured 3e-7) and the pipe's mean torque at the top is the bit's (1e-6 relative; measured
    1e-8), the ringing that is left below 1e-4 of it (measured 1e-5, still decaying). The
    viscous conversion's dampers to ground instead add a steady drag (measured 18 N·m; bound
    above 10 N·m)."""
    law = BitLaw(a=0.0, b=2000.0, c=1000.0, cutoff_speed_rad_s=1e-3)
    for model_name in ("relaxation", "viscous"):
        line = time_line(stickslip_model, material_damping=model_name)
        run = run_line(line, 90.0, top="speed", bit=law, setpoint_rad_s=1.0, initial_speed=1.0)
        late = run.time_s >= 60.0
        torque = run.top_torque_nm[late]
        if model_name == "relaxation":
            np.testing.assert_allclose(run.bit_speed[late], 1.0, rtol=1e-6)
            assert torque.mean() == pytest.approx(3000.0, rel=1e-6)
            np.testing.assert_allclose(torque, 3000.0, rtol=1e-4)
        else:
            assert torque.mean() > 3010.0


def test_the_viscous_model_is_still_there_and_material_damping_is_validated(stickslip_model):
    """``material_damping='viscous'`` keeps the earlier conversion (dampers to ground, the
    model's impedance in the cells); anything else is refused by name."""
    viscous = time_line(stickslip_model, material_damping="viscous")
    assert viscous.material_damping == "viscous" and viscous.cell_relaxation_strength is None
    assert np.all(viscous.node_damping > 0)
    relaxed = time_line(stickslip_model)
    assert np.all(relaxed.node_damping == 0)
    assert relaxed.top_impedance == pytest.approx(viscous.top_impedance, rel=1e-12)
    with pytest.raises(InputError) as err:
        time_line(stickslip_model, material_damping="hysteretic")
    assert err.value.parameter == "material_damping"
