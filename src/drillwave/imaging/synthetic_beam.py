"""A free–free steel beam struck at one end by a hammer (Shor 2016 §6.5.1), in closed form.

The beam of §6.5.1: 7.2 m long, hanging freely, struck at one end, accelerometers near the
struck end, logged at 50 kHz. The dissertation gives no cross-section; this one is a
solid steel bar of 50.8 mm × 25.4 mm (2 in × 1 in), bent about its thin side, whose
Euler–Bernoulli flexural phase speed at the 25 kHz Nyquist frequency, 2445 m/s, is the
dissertation's bound of about 2436 m/s (Shor 2016 §6.3.2).

- ``kind="axial"``: the exact d'Alembert solution of the free–free rod under an end force
  (every echo of the far end, summed in closed form); the sensor's acceleration;
- ``kind="flexural"``: Euler–Bernoulli modal superposition of the free–free beam (the two
  rigid-body modes and the elastic modes ``cos βL cosh βL = 1``, βL = 4.730, 7.853, …, up
  beyond the pulse's bandwidth and the Nyquist frequency), each mode's response to the
  half-sine force in closed form, with a modal damping ratio.

The hammer is a half-sine force pulse of adjustable contact time. Both the force and the
acceleration are recorded as averages over each sample interval (an ideal integrating
sensor: the velocity change over the interval divided by it), which is the sampling of a
band-limited instrument without aliasing of the pulse's sharp start and end; both signals go
through the same average, so their ratio, the transfer function, is untouched.

Derivations and the set-up: ``docs/models/imaging.md``.
"""

from __future__ import annotations

import math

import numpy as np

from drillwave.errors import InputError, number_argument, whole_number_argument
from drillwave.imaging.record import Record, record
from drillwave.imaging.resolution import (
    axial_wave_speed_m_s,
    flexural_group_speed_m_s,
    flexural_phase_speed_m_s,
    resolvable_feature_m,
)

BEAM_LENGTH_M = 7.2
"""Length of the beam of Shor (2016) §6.5.1 [m]."""

BEAM_WIDTH_M = 0.0508
"""Width of the bar's section [m] (2 in; our choice, §6.5.1 gives none)."""

BEAM_THICKNESS_M = 0.0254
"""Thickness of the bar's section, in the plane of bending [m] (1 in; our choice)."""

BEAM_YOUNGS_MODULUS_PA = 210.0e9
"""Young's modulus of the steel [Pa] (c_a = 5188.7 m/s as Shor 2016 §6.3.2)."""

BEAM_DENSITY_KG_M3 = 7800.0
"""Density of the steel [kg/m³]."""

FLEXURAL_SENSOR_M = 0.015
"""The transverse accelerometer near the struck end, 1.5 cm from it (Shor 2016 §6.5.1) [m]."""

KINDS = ("axial", "flexural")
"""Waves :func:`beam_hammer` simulates."""

MAX_SAMPLES = 2_000_000
"""Most samples of one record."""

MAX_MODES = 2000
"""Most elastic modes of the flexural sum."""


def free_free_eigenvalues(count: int) -> np.ndarray:
    """The first ``count`` roots βL of ``cos βL cosh βL = 1`` (free–free Euler–Bernoulli
    beam, elastic modes): 4.7300, 7.8532, 10.9956, 14.1372, … → (n + ½) π.

    Parameters
    ----------
    count : int
        How many, ≥ 1.

    Returns
    -------
    numpy.ndarray
        βL [-], increasing.
    """
    n_modes = whole_number_argument(count, "count", minimum=1, maximum=MAX_MODES)
    z = (np.arange(1, n_modes + 1) + 0.5) * math.pi
    for _ in range(30):  # Newton on cos z − sech z = 0 (well conditioned near (n + ½)π)
        sech = 1.0 / np.cosh(np.minimum(z, 700.0))
        g = np.cos(z) - sech
        dg = -np.sin(z) + sech * np.tanh(z)
        z = z - g / dg
    return z


def free_free_mode_shape(beta_l, x_over_l) -> np.ndarray:
    """Elastic mode shapes of the free–free beam at points along it, in a form that stays
    accurate for high modes.

    ``φ(x) = cosh βx + cos βx − σ (sinh βx + sin βx)``, ``σ = (cosh βL − cos βL)/(sinh βL −
    sin βL)``; normalised so that ``φ(0) = 2`` and ``∫₀ᴸ φ² dx = L``. The growing
    exponentials are rewritten with ``e^{−β(L−x)}`` and ``e^{−βx}`` so nothing overflows.

    Parameters
    ----------
    beta_l : array_like
        Eigenvalues βL (:func:`free_free_eigenvalues`), shape (M,).
    x_over_l : array_like
        Positions as a share of the length, in [0, 1], shape (P,).

    Returns
    -------
    numpy.ndarray
        ``φ``, shape (M, P).
    """
    bl = np.asarray(beta_l, dtype=float)[:, None]
    s = np.asarray(x_over_l, dtype=float)[None, :]
    if np.any(s < 0) or np.any(s > 1):
        raise InputError("x_over_l must be in [0, 1]", parameter="x_over_l")
    bx = bl * s
    e_l = np.exp(-bl)
    denominator = 1.0 - e_l * e_l - 2.0 * np.sin(bl) * e_l  # 2 e^{-βL} (sinh βL − sin βL)
    sigma = (1.0 + e_l * e_l - 2.0 * np.cos(bl) * e_l) / denominator
    # (1 − σ) e^{βx} = 2 (cos βL − sin βL − e^{−βL}) e^{−β(L − x)} / denominator
    grow = 2.0 * (np.cos(bl) - np.sin(bl) - e_l) * np.exp(-(bl - bx)) / denominator
    hyperbolic = 0.5 * (grow + (1.0 + sigma) * np.exp(-bx))  # cosh βx − σ sinh βx
    return hyperbolic + np.cos(bx) - sigma * np.sin(bx)


def _half_sine_integral(t, contact_time_s, peak_force_n):
    """∫₀ᵗ F dt of the half-sine pulse [N·s]."""
    tc = np.clip(t, 0.0, contact_time_s)
    return peak_force_n * contact_time_s / math.pi * (1.0 - np.cos(math.pi * tc / contact_time_s))


def _axial_velocity(
    x_m, t, *, length_m, wave_speed, impedance, contact_time_s, peak_force_n, round_trip_loss
):
    """Velocity of the free–free rod at ``x_m`` (d'Alembert): ``v = P(t − x/c) + P(t + x/c −
    2L/c)``, ``P(t) = (1/Z) Σ_k r^k F(t − 2kL/c)``."""
    period = 2.0 * length_m / wave_speed
    n_echo = int(math.ceil((float(np.max(t)) + contact_time_s) / period)) + 2
    k = np.arange(n_echo)[:, None]
    weight = (1.0 - round_trip_loss) ** k

    def pulse(tt):
        local = tt[None, :] - k * period
        inside = (local > 0.0) & (local < contact_time_s)
        force = np.where(inside, peak_force_n * np.sin(math.pi * local / contact_time_s), 0.0)
        return np.sum(weight * force, axis=0) / impedance

    delay = x_m / wave_speed
    return pulse(t - delay) + pulse(t + delay - period)


def _flexural_velocity(
    x_m, t, *, length_m, ei_over_rho_a, mass_kg, beta_l, damping_ratio, contact_time_s, peak_force_n
):
    """Transverse velocity of the free–free beam at ``x_m`` by modal superposition."""
    t = np.asarray(t, dtype=float)
    impulse = _half_sine_integral(t, contact_time_s, peak_force_n)
    # rigid body: translation (φ = 1, M = m) and rotation about the centre (φ = x − L/2,
    # M = m L²/12), forced at x = 0
    translation = impulse / mass_kg
    rotation = (-0.5 * length_m) * (x_m - 0.5 * length_m) * impulse / (mass_kg * length_m**2 / 12)
    omega = beta_l**2 * math.sqrt(ei_over_rho_a) / length_m**2
    shapes = free_free_mode_shape(beta_l, [0.0, x_m / length_m])
    participation = shapes[:, 0] * shapes[:, 1] / mass_kg  # φ(0) φ(x) / (ρ A L)
    zeta = damping_ratio
    omega_d = omega * math.sqrt(1.0 - zeta**2)
    s1 = (-zeta * omega + 1j * omega_d)[:, None]
    big_omega = math.pi / contact_time_s
    m = np.minimum(t, contact_time_s)[None, :]
    tt = t[None, :]
    total = np.zeros((beta_l.size, t.size), dtype=complex)
    for sign in (1.0, -1.0):
        x = sign * 1j * big_omega - s1
        small = np.abs(x * contact_time_s) < 1e-9
        x_safe = np.where(small, 1.0, x)
        # ∫₀ᵐ e^{s1 (t − τ)} e^{±iΩτ} dτ
        exact = (np.exp(s1 * (tt - m) + sign * 1j * big_omega * m) - np.exp(s1 * tt)) / x_safe
        limit = m * np.exp(s1 * tt)
        total += sign * np.where(small, limit, exact)
    integral = peak_force_n * total / 2j  # ∫ e^{s1(t−τ)} F(τ) dτ
    velocity = 2.0 * np.real(s1 / (2j * omega_d[:, None]) * integral)
    velocity = np.where(tt > 0.0, velocity, 0.0)
    return translation + rotation + participation @ velocity


def _check(
    kind,
    length_m,
    contact_time_s,
    fs_hz,
    duration_s,
    peak_force_n,
    sensor_m,
    noise_std,
    seed,
    damping_ratio,
    round_trip_loss,
):
    if not isinstance(kind, str) or kind not in KINDS:
        raise InputError(f"kind must be one of {', '.join(KINDS)}; got {kind!r}", parameter="kind")
    length = number_argument(length_m, "length_m", above=0)
    contact = number_argument(contact_time_s, "contact_time_s", above=0)
    fs = number_argument(fs_hz, "fs_hz", above=0)
    duration = number_argument(duration_s, "duration_s", above=0)
    if duration * fs < 16:
        raise InputError(
            f"duration_s × fs_hz must give at least 16 samples; got {duration * fs:.3g}",
            parameter="duration_s",
        )
    if duration * fs > MAX_SAMPLES:
        raise InputError(
            f"duration_s × fs_hz must give at most {MAX_SAMPLES} samples; got {duration * fs:.3g}",
            parameter="duration_s",
        )
    if contact * fs < 2.0:
        raise InputError(
            f"contact_time_s ({contact:g} s) must last at least two samples at fs_hz "
            f"({2 / fs:g} s)",
            parameter="contact_time_s",
        )
    if contact >= duration:
        raise InputError(
            f"contact_time_s ({contact:g} s) must be shorter than duration_s ({duration:g} s)",
            parameter="contact_time_s",
        )
    force = number_argument(peak_force_n, "peak_force_n", above=0)
    sensor = FLEXURAL_SENSOR_M if sensor_m is None and kind == "flexural" else sensor_m
    sensor = 0.0 if sensor is None else number_argument(sensor, "sensor_m", minimum=0)
    if sensor > length:
        raise InputError(
            f"sensor_m ({sensor:g} m) must be on the beam (0 to {length:g} m)",
            parameter="sensor_m",
        )
    noise = number_argument(noise_std, "noise_std", minimum=0)
    seed_value = whole_number_argument(seed, "seed", minimum=0)
    zeta = number_argument(damping_ratio, "damping_ratio", minimum=0)
    if zeta >= 1.0:
        raise InputError(
            f"damping_ratio must be in [0, 1) (light damping); got {zeta:g}",
            parameter="damping_ratio",
        )
    loss = number_argument(round_trip_loss, "round_trip_loss", minimum=0)
    if loss >= 1.0:
        raise InputError(
            f"round_trip_loss must be in [0, 1); got {loss:g}", parameter="round_trip_loss"
        )
    return length, contact, fs, duration, force, sensor, noise, seed_value, zeta, loss


def beam_hammer(
    kind: str = "axial",
    *,
    length_m: float = BEAM_LENGTH_M,
    contact_time_s: float = 2e-4,
    fs_hz: float = 50_000.0,
    duration_s: float = 0.1,
    peak_force_n: float = 1000.0,
    sensor_m: float | None = None,
    noise_std: float = 0.0,
    seed: int = 0,
    damping_ratio: float = 0.002,
    round_trip_loss: float = 0.0,
) -> Record:
    """A hammer blow on the end of the free–free beam of Shor (2016) §6.5.1.

    A half-sine force ``F(t) = F₀ sin(π t / T)`` for ``0 < t < T`` at ``x = 0`` (axially along
    the bar, or across it), the sensor's acceleration at ``sensor_m``. Steel
    (E = 210 GPa, ρ = 7800 kg/m³), section 50.8 mm × 25.4 mm bent about the thin side.
    Axial: the exact d'Alembert solution (Shor 2016 eq. 6.6 speed); flexural: Euler–Bernoulli
    modal superposition (eq. 6.1–6.5). Both signals are sample-interval averages (see the
    module).

    Parameters
    ----------
    kind : {'axial', 'flexural'}
        The wave.
    length_m : float
        Beam length [m], > 0 (7.2 m as §6.5.1).
    contact_time_s : float
        Hammer contact time T [s]: at least two samples, shorter than the record; about
        0.1 ms for a metal tip, 0.2–0.5 ms for nylon, several ms for rubber (§6.5.1.1:
        a rubber blow outlasts the 2.8 ms axial round trip).
    fs_hz : float
        Sampling rate [Hz] (50 kHz as §6.5.1).
    duration_s : float
        Record length [s]; the blow starts at t = 0.
    peak_force_n : float
        Peak force F₀ [N], > 0.
    sensor_m : float, optional
        Sensor position from the struck end [m]; default the struck end (axial) or 1.5 cm
        from it (flexural, as §6.5.1).
    noise_std : float
        Standard deviation of white noise added to the acceleration [m/s²], ≥ 0.
    seed : int
        Seed of the noise, ≥ 0.
    damping_ratio : float
        Modal damping ratio of the flexural modes [-], in [0, 1) (not used axially).
    round_trip_loss : float
        Axial only: share of the wave's amplitude lost per round trip (a loss lumped at the
        far end), in [0, 1); 0 keeps the exact lossless rod, whose momentum the blow's
        impulse fixes.

    Returns
    -------
    Record
        ``input`` the hammer force [N], ``output`` the acceleration [m/s²], ``source``
        ``"<synthetic:beam-axial>"`` or ``"<synthetic:beam-flexural>"``. ``truth`` (SI):
        ``features_m`` [far end, one way from the sensor], ``length_m``, ``section_ends_m``,
        ``impedance_relative`` [1.0], ``wave_speed_m_s`` (axial: c_a; flexural: the phase
        speed at the Nyquist frequency, the bound of §6.3.2), ``sensor_m``, ``kind``,
        ``youngs_modulus_pa``, ``density_kg_m3``, ``area_m2``, ``second_moment_m4``,
        ``mass_kg``, ``contact_time_s``, ``impulse_n_s``, ``rigid_body_velocity_m_s``
        (impulse / mass), ``resolution_m`` (2 c Δt, eq. 6.8), and for flexural waves
        ``group_speed_nyquist_m_s``, ``beta_l`` (the eigenvalues used) and
        ``natural_frequencies_hz``; axially ``natural_frequencies_hz`` n c / (2 L).

    Raises
    ------
    InputError
        Any argument out of range, named by its parameter.
    """
    length, contact, fs, duration, force, sensor, noise, seed_value, zeta, loss = _check(
        kind,
        length_m,
        contact_time_s,
        fs_hz,
        duration_s,
        peak_force_n,
        sensor_m,
        noise_std,
        seed,
        damping_ratio,
        round_trip_loss,
    )
    e, rho = BEAM_YOUNGS_MODULUS_PA, BEAM_DENSITY_KG_M3
    area = BEAM_WIDTH_M * BEAM_THICKNESS_M
    second_moment = BEAM_WIDTH_M * BEAM_THICKNESS_M**3 / 12.0
    mass = rho * area * length
    n = int(math.floor(duration * fs + 1e-9)) + 1
    dt = 1.0 / fs
    time = np.arange(n) * dt
    half = 0.5 * dt
    force_avg = (
        _half_sine_integral(time + half, contact, force)
        - _half_sine_integral(time - half, contact, force)
    ) / dt
    impulse = 2.0 * force * contact / math.pi
    c_axial = axial_wave_speed_m_s(e, rho)
    truth = {
        "kind": kind,
        "length_m": length,
        "features_m": [length - sensor],
        "section_ends_m": [length],
        "impedance_relative": [1.0],
        "sensor_m": sensor,
        "youngs_modulus_pa": e,
        "density_kg_m3": rho,
        "area_m2": area,
        "second_moment_m4": second_moment,
        "mass_kg": mass,
        "contact_time_s": contact,
        "peak_force_n": force,
        "impulse_n_s": impulse,
        "rigid_body_velocity_m_s": impulse / mass,
        "noise_std_m_s2": noise,
        "seed": seed_value,
    }
    if kind == "axial":
        args = dict(
            length_m=length,
            wave_speed=c_axial,
            impedance=area * math.sqrt(e * rho),
            contact_time_s=contact,
            peak_force_n=force,
            round_trip_loss=loss,
        )
        v_hi = _axial_velocity(sensor, time + half, **args)
        v_lo = _axial_velocity(sensor, time - half, **args)
        count = max(1, int(fs / 2 / (c_axial / (2 * length))))
        truth.update(
            wave_speed_m_s=c_axial,
            natural_frequencies_hz=(
                np.arange(1, min(count, 50) + 1) * c_axial / (2 * length)
            ).tolist(),
            round_trip_loss=loss,
            method="d'Alembert, exact (every far-end echo summed)",
        )
    else:
        ei_over_rho_a = e * second_moment / (rho * area)
        f_top = max(0.75 * fs, 8.0 / contact)
        beta_top = math.sqrt(2 * math.pi * f_top / math.sqrt(ei_over_rho_a)) * length
        count = int(min(MAX_MODES, max(4, math.ceil(beta_top / math.pi))))
        beta_l = free_free_eigenvalues(count)
        args = dict(
            length_m=length,
            ei_over_rho_a=ei_over_rho_a,
            mass_kg=mass,
            beta_l=beta_l,
            damping_ratio=zeta,
            contact_time_s=contact,
            peak_force_n=force,
        )
        v_hi = _flexural_velocity(sensor, time + half, **args)
        v_lo = _flexural_velocity(sensor, time - half, **args)
        nyquist = 0.5 * fs
        truth.update(
            wave_speed_m_s=flexural_phase_speed_m_s(nyquist, e, rho, area, second_moment),
            group_speed_nyquist_m_s=flexural_group_speed_m_s(nyquist, e, rho, area, second_moment),
            beta_l=beta_l.tolist(),
            natural_frequencies_hz=(
                beta_l**2 * math.sqrt(ei_over_rho_a) / (2 * math.pi * length**2)
            ).tolist(),
            damping_ratio=zeta,
            method="Euler-Bernoulli modal superposition (free-free, closed-form modal response)",
        )
    truth["resolution_m"] = resolvable_feature_m(truth["wave_speed_m_s"], fs)
    acceleration = (v_hi - v_lo) / dt
    if noise > 0:
        acceleration = acceleration + np.random.default_rng(seed_value).normal(0.0, noise, n)
    return record(
        time,
        force_avg,
        acceleration,
        input_name="hammer_force",
        output_name=f"{kind}_acceleration",
        input_unit="N",
        output_unit="m/s^2",
        source=f"<synthetic:beam-{kind}>",
        truth=truth,
    )
