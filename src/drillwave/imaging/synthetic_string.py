"""The laboratory string of Shor (2016) §6.5.2 as a synthetic experiment.

A 5750 m torsional string (5 in drillpipe to 4500 m, 6¾ in drill collars from there to the
bit) turned at the surface by a prescribed white-noise speed and logged at 125 Hz: the input
is the surface speed [rad/s], the output the pipe torque at the surface [N·m].

The torque is computed by drillwave's own time-domain solver (:func:`drillwave.time.run_line`,
method of characteristics at CFL = 1) on a :class:`~drillwave.time.TimeLine` built here cell by
cell, with the surface node following the speed exactly (``top='speed'``) and a free bit.
Light viscous damping to ground (uniform per length, lumped at the nodes) lets the echoes
decay slowly. Between nodes the cells are lossless lines and every node is a massless linear
junction, so the solver is exact for this line up to the sampling of the speed at the wave
steps; :func:`laboratory_transfer_function` gives the same line's transfer function in closed
form (transfer matrices), the independent reference of the tests.

Derivation and the choices made: ``docs/models/imaging.md``.
"""

from __future__ import annotations

import math

import numpy as np

from drillwave.errors import InputError, number_argument, whole_number_argument
from drillwave.imaging.record import Record, record
from drillwave.imaging.resolution import (
    bandwidth_resolution_m,
    resolution_limit_m,
    resolvable_feature_m,
    torsional_wave_speed_m_s,
)

STEEL_SHEAR_MODULUS_PA = 80.0e9
"""Shear modulus of steel [Pa] (with the density, c_t = 3202.6 m/s as Shor 2016 §6.3.2)."""

STEEL_YOUNGS_MODULUS_PA = 210.0e9
"""Young's modulus of steel [Pa] (c_a = 5188.7 m/s as Shor 2016 §6.3.2)."""

STEEL_DENSITY_KG_M3 = 7800.0
"""Density of steel [kg/m³]."""

INCH_M = 0.0254
"""One inch [m]."""

DRILLPIPE_OD_M = 5.0 * INCH_M
"""5 in 19.5 lb/ft drillpipe body: outside diameter [m]."""

DRILLPIPE_ID_M = 4.276 * INCH_M
"""5 in 19.5 lb/ft drillpipe body: inside diameter [m]."""

COLLAR_OD_M = 6.75 * INCH_M
"""6¾ in drill collar: outside diameter [m]."""

COLLAR_ID_M = 2.8125 * INCH_M
"""6¾ in drill collar: inside diameter (2 13/16 in) [m]."""

LABORATORY_LENGTH_M = 5750.0
"""Simulated length of the laboratory string, surface to bit [m] (Shor 2016 §6.5.2)."""

LABORATORY_BHA_TOP_M = 4500.0
"""Top of the BHA (collars) [m] (Shor 2016 §6.5.2)."""

LABORATORY_USABLE_BANDWIDTH_HZ = 8.5
"""The low-pass corner Shor (2016) §6.5.2 used on the laboratory data [Hz]."""

INPUT_BANDWIDTH_HZ = 10.0
"""Upper bandwidth of a white-noise speed whose shortest hold is 0.1 s [Hz] (Shor 2016 §6.8)."""

RPM = 2.0 * math.pi / 60.0
"""One rpm in rad/s."""


def polar_moment_m4(od_m: float, id_m: float) -> float:
    """Polar second moment of area of a tube, ``π (OD⁴ − ID⁴) / 32`` [m⁴].

    Parameters
    ----------
    od_m : float
        Outside diameter [m], > 0.
    id_m : float
        Inside diameter [m], ≥ 0 and below ``od_m``.

    Returns
    -------
    float
    """
    od = number_argument(od_m, "od_m", above=0)
    inner = number_argument(id_m, "id_m", minimum=0)
    if inner >= od:
        raise InputError(f"id_m ({inner:g} m) must be below od_m ({od:g} m)", parameter="id_m")
    return math.pi * (od**4 - inner**4) / 32.0


def torsional_impedance(od_m: float, id_m: float) -> float:
    """Torsional characteristic impedance of a steel tube, ``J √(G ρ)`` [N·m·s/rad]
    (Shor 2016 eq. 5.24), with :data:`STEEL_SHEAR_MODULUS_PA` and :data:`STEEL_DENSITY_KG_M3`.

    Parameters
    ----------
    od_m : float
        Outside diameter [m].
    id_m : float
        Inside diameter [m].

    Returns
    -------
    float
    """
    return polar_moment_m4(od_m, id_m) * math.sqrt(STEEL_SHEAR_MODULUS_PA * STEEL_DENSITY_KG_M3)


def _loss(round_trip_loss) -> float:
    loss = number_argument(round_trip_loss, "round_trip_loss", minimum=0)
    if loss >= 1.0:
        raise InputError(
            f"round_trip_loss must be in [0, 1) (a share of the amplitude); got {loss:g}",
            parameter="round_trip_loss",
        )
    return loss


def decay_rate_for_loss(round_trip_loss: float, wave_speed_m_s: float) -> float:
    """The decay rate α [1/s] that takes ``round_trip_loss`` of a wave's amplitude over the
    laboratory string's round trip, ``α = −ln(1 − loss) / (2 L / c)``.

    The damper to ground is proportional to the inertia, ``c' = 2 α ρ J`` per length
    [N·m·s/(rad·m)]: a torsional wave loses power ``c' ω²`` per metre out of its flux
    ``Z ω²`` (``Z = ρ J c``), so its amplitude decays as ``exp(−c' z / (2 Z)) = exp(−α t)``
    in pipe and collars alike, and every mode decays at α (damping ratio α/ω).

    Parameters
    ----------
    round_trip_loss : float
        Share of the amplitude lost [-], in [0, 1).
    wave_speed_m_s : float
        Torsional wave speed [m/s], > 0.

    Returns
    -------
    float
    """
    loss = _loss(round_trip_loss)
    c = number_argument(wave_speed_m_s, "wave_speed_m_s", above=0)
    return -math.log1p(-loss) / (2.0 * LABORATORY_LENGTH_M / c)


def telegraph_speed(
    n_samples: int,
    fs_hz: float,
    *,
    amplitude_rad_s: float,
    period_range_s: tuple[float, float],
    rng: np.random.Generator,
) -> np.ndarray:
    """White-noise speed as Shor (2016) §6.5.2 describes it: ±amplitude held for random times.

    The speed jumps between ``+amplitude`` and ``−amplitude`` (a random telegraph signal, the
    first sign random); each hold lasts a time drawn uniformly from ``period_range_s``, rounded
    to whole samples (at least one), so every jump falls on a sample.

    Parameters
    ----------
    n_samples : int
        Samples wanted.
    fs_hz : float
        Sampling rate [Hz].
    amplitude_rad_s : float
        Half the peak-to-peak speed [rad/s].
    period_range_s : tuple of float
        Shortest and longest hold [s].
    rng : numpy.random.Generator
        The random source.

    Returns
    -------
    numpy.ndarray
        The speed at the samples [rad/s].
    """
    lo, hi = period_range_s
    mean_hold = 0.5 * (lo + hi) * fs_hz
    n_holds = int(n_samples / max(mean_hold, 1.0) * 2 + 16)
    holds = np.maximum(1, np.rint(rng.uniform(lo, hi, size=n_holds) * fs_hz)).astype(int)
    while holds.sum() < n_samples:  # pragma: no cover - the estimate above is generous
        more = rng.uniform(lo, hi, size=n_holds) * fs_hz
        holds = np.concatenate([holds, np.maximum(1, np.rint(more)).astype(int)])
    sign = 1.0 if rng.random() < 0.5 else -1.0
    levels = sign * amplitude_rad_s * (1.0 - 2.0 * (np.arange(holds.size) % 2))
    return np.repeat(levels, holds)[:n_samples]


def _line(cell_length_m, round_trip_loss):
    """The laboratory TimeLine: equal cells, pipe then collars, dampers at the nodes."""
    from drillwave.time import TimeLine

    c = torsional_wave_speed_m_s(STEEL_SHEAR_MODULUS_PA, STEEL_DENSITY_KG_M3)
    n_pipe = LABORATORY_BHA_TOP_M / cell_length_m
    n_total = LABORATORY_LENGTH_M / cell_length_m
    if abs(n_pipe - round(n_pipe)) > 1e-9 or abs(n_total - round(n_total)) > 1e-9:
        raise InputError(
            f"cell_length_m must divide both 4500 m and 5750 m (250 m / k: 12.5, 6.25, 5, "
            f"2.5 ...); got {cell_length_m:g} m",
            parameter="cell_length_m",
        )
    n_pipe, n_total = int(round(n_pipe)), int(round(n_total))
    z_pipe = torsional_impedance(DRILLPIPE_OD_M, DRILLPIPE_ID_M)
    z_collar = torsional_impedance(COLLAR_OD_M, COLLAR_ID_M)
    impedance = np.where(np.arange(n_total) < n_pipe, z_pipe, z_collar)
    alpha = decay_rate_for_loss(round_trip_loss, c)
    # c' = 2 α ρ J per length, lumped over the half cells on either side of each node
    cell_damping = 2.0 * alpha * (impedance / c) * cell_length_m
    damping = np.zeros(n_total + 1)
    damping[:-1] += 0.5 * cell_damping
    damping[1:] += 0.5 * cell_damping
    zeros = np.zeros(n_total + 1)
    line = TimeLine(
        motion="torsional",
        time_step_s=cell_length_m / c,
        node_md_m=np.linspace(0.0, LABORATORY_LENGTH_M, n_total + 1),
        cell_impedance=impedance,
        node_inertia=zeros,
        node_damping=damping,
        node_static_friction=zeros,
        node_kinetic_friction=zeros,
        stick_speed=0.0,
        cell_length_m=cell_length_m,
        name="laboratory string (Shor 2016 §6.5.2)",
    )
    return line, c, z_pipe, z_collar, alpha


def record_timing(duration_s, fs_hz) -> tuple[float, float]:
    """A synthetic record's length [s] and rate [Hz], checked: 100 Hz to 10 kHz (the solver's
    output rates), at least 16 samples, at most an hour.

    Parameters
    ----------
    duration_s : float
        Length of the record [s].
    fs_hz : float
        Sampling rate [Hz].

    Returns
    -------
    tuple of float
        ``(duration_s, fs_hz)``.

    Raises
    ------
    InputError
        Naming ``fs_hz`` or ``duration_s``.
    """
    duration = number_argument(duration_s, "duration_s", above=0)
    fs = number_argument(fs_hz, "fs_hz", above=0)
    if not 100.0 <= fs <= 1e4:
        raise InputError(
            f"fs_hz must be from 100 Hz to 10 kHz (the solver's output rates); got {fs:g}",
            parameter="fs_hz",
        )
    if duration * fs < 16:
        raise InputError(
            f"duration_s × fs_hz must give at least 16 samples; got {duration * fs:.3g}",
            parameter="duration_s",
        )
    if duration > 3600.0:
        raise InputError(
            f"duration_s must be at most 3600 s; got {duration:g}", parameter="duration_s"
        )
    return duration, fs


def _check_args(
    duration_s,
    fs_hz,
    noise_std,
    amplitude_rpm,
    period_range_s,
    cell_length_m,
    round_trip_loss,
    seed,
):
    duration, fs = record_timing(duration_s, fs_hz)
    noise = number_argument(noise_std, "noise_std", minimum=0)
    amplitude = number_argument(amplitude_rpm, "amplitude_rpm", above=0)
    try:
        lo, hi = (float(v) for v in period_range_s)
    except (TypeError, ValueError):
        raise InputError(
            "period_range_s must be two times [s], shortest and longest hold",
            parameter="period_range_s",
        ) from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 0 < lo <= hi):
        raise InputError(
            f"period_range_s must be 0 < shortest <= longest [s]; got {period_range_s!r}",
            parameter="period_range_s",
        )
    if lo * fs < 1.0:
        raise InputError(
            f"period_range_s: the shortest hold ({lo:g} s) must last at least one sample "
            f"({1 / fs:g} s)",
            parameter="period_range_s",
        )
    cell = number_argument(cell_length_m, "cell_length_m", above=0)
    if cell < 1.0 or cell > 62.5:
        raise InputError(
            f"cell_length_m must be from 1 m to 62.5 m; got {cell:g}", parameter="cell_length_m"
        )
    loss = _loss(round_trip_loss)
    seed_value = whole_number_argument(seed, "seed", minimum=0)
    return duration, fs, noise, amplitude, (lo, hi), cell, loss, seed_value


def laboratory_string(
    duration_s: float = 400.0,
    fs_hz: float = 125.0,
    seed: int = 0,
    noise_std: float = 0.0,
    *,
    amplitude_rpm: float = 2.0,
    period_range_s: tuple[float, float] = (0.1, 2.0),
    cell_length_m: float = 6.25,
    round_trip_loss: float = 0.5,
) -> Record:
    """The laboratory string of Shor (2016) §6.5.2 driven by white-noise surface speed.

    A 5750 m string: 5 in 19.5 lb/ft drillpipe (OD 127.0 mm, ID 108.6 mm) from the surface to
    4500 m, 6¾ × 2 13/16 in drill collars from 4500 m to the bit (impedance 6.9 times the
    pipe's); steel, G = 80 GPa, ρ = 7800 kg/m³, so c = 3202.6 m/s in both. The surface node
    follows the speed exactly, the bit is free (off bottom), and a viscous damper to ground
    (proportional to the inertia, so that every wave and mode decays at one rate and loses
    ``round_trip_loss`` of its amplitude on each round trip to the bit) keeps the echoes.
    The torque is the pipe torque at the surface, computed by
    :func:`drillwave.time.run_line` (``top='speed'``, ``bit='free'``); its transfer function
    is :func:`laboratory_transfer_function`.

    The string is linear (no wall friction, free bit), so a steady rotation would only add a
    constant speed and torque: the record holds the deviations about it. It is at rest at
    t = 0; the white noise starts at the second sample.

    Parameters
    ----------
    duration_s : float
        Record length [s], > 0, at most 3600 s.
    fs_hz : float
        Logging rate [Hz], 100 Hz to 10 kHz (125 Hz as §6.5.2).
    seed : int
        Seed of the white noise (and of the measurement noise), ≥ 0.
    noise_std : float
        Standard deviation of white Gaussian noise added to the torque [N·m], ≥ 0.
    amplitude_rpm : float
        Amplitude of the white-noise speed [rpm] (±2 rpm as §6.5.2).
    period_range_s : tuple of float
        Shortest and longest hold of the white-noise speed [s] (0.1 s to 2 s as §6.5.2):
        a random telegraph signal, ± ``amplitude_rpm``, each hold drawn uniformly from the
        range and rounded to whole samples (:func:`telegraph_speed`).
    cell_length_m : float
        Cell length of the solver [m]: must divide 4500 m and 5750 m (250 m / k), 1 m to
        62.5 m.
    round_trip_loss : float
        Share of a wave's amplitude the damping takes on the round trip from the surface to
        the bit and back, in [0, 1) (0: lossless; 0.5: the amplitude halves in each
        3.59 s round trip). It sets a viscous damper to ground proportional to the inertia,
        ``c' = 2 α ρ J`` per length, ``α = −ln(1 − loss) c / (2 L)`` [1/s]
        (:func:`decay_rate_for_loss`).

    Returns
    -------
    Record
        ``input`` the surface speed [rad/s], ``output`` the surface pipe torque [N·m],
        ``source`` ``"<synthetic:laboratory>"``. ``truth`` (SI): ``features_m`` [4500, 5750]
        (BHA top, bit), ``bha_top_m``, ``bit_m``, ``length_m``, ``section_ends_m``,
        ``wave_speed_m_s``, ``impedance_n_m_s_rad`` and ``impedance_relative`` per section,
        ``travel_time_s`` (one way to the bit), ``input_bandwidth_hz`` (10 Hz),
        ``usable_bandwidth_hz`` (8.5 Hz), ``resolution_m`` (max(2 c Δt, c/(2 B)) at the
        usable bandwidth, Shor 2016 eq. 6.8), ``sampling_resolution_m``,
        ``bandwidth_resolution_m``, ``round_trip_loss``,
        ``decay_rate_1_s`` (α), ``noise_std_nm``, ``seed``,
        ``top`` ``"speed"``, ``bit`` ``"free"``, ``method`` (how it was computed).

    Raises
    ------
    InputError
        Any argument out of range, named by its parameter.
    """
    from drillwave.time import run_line

    duration, fs, noise, amplitude, periods, cell, loss, seed_value = _check_args(
        duration_s,
        fs_hz,
        noise_std,
        amplitude_rpm,
        period_range_s,
        cell_length_m,
        round_trip_loss,
        seed,
    )
    line, c, z_pipe, z_collar, damping = _line(cell, loss)
    n = int(math.floor(duration * fs + 1e-9)) + 1
    rng = np.random.default_rng(seed_value)
    speed = telegraph_speed(n, fs, amplitude_rad_s=amplitude * RPM, period_range_s=periods, rng=rng)
    speed[0] = 0.0  # the string is at rest at t = 0 (the solver's initial state)
    times = line.chain_times(duration)
    # the solver reads the speed at its chain times: hold each logged sample until the next
    index = np.minimum(np.floor(times * fs + 1e-9).astype(int), n - 1)
    run = run_line(
        line,
        duration,
        top="speed",
        bit="free",
        setpoint_rad_s=speed[index],
        output_rate_hz=fs,
    )
    torque = run.top_torque_nm[:n]
    if noise > 0:
        torque = torque + rng.normal(0.0, noise, size=torque.size)
    time = np.arange(n) / fs
    truth = {
        "features_m": [LABORATORY_BHA_TOP_M, LABORATORY_LENGTH_M],
        "bha_top_m": LABORATORY_BHA_TOP_M,
        "bit_m": LABORATORY_LENGTH_M,
        "length_m": LABORATORY_LENGTH_M,
        "section_ends_m": [LABORATORY_BHA_TOP_M, LABORATORY_LENGTH_M],
        "wave_speed_m_s": c,
        "impedance_n_m_s_rad": [z_pipe, z_collar],
        "impedance_relative": [1.0, z_collar / z_pipe],
        "travel_time_s": LABORATORY_LENGTH_M / c,
        "input_bandwidth_hz": 1.0 / periods[0],
        "usable_bandwidth_hz": LABORATORY_USABLE_BANDWIDTH_HZ,
        "resolution_m": resolution_limit_m(c, fs, LABORATORY_USABLE_BANDWIDTH_HZ),
        "sampling_resolution_m": resolvable_feature_m(c, fs),
        "bandwidth_resolution_m": bandwidth_resolution_m(c, LABORATORY_USABLE_BANDWIDTH_HZ),
        "round_trip_loss": loss,
        "decay_rate_1_s": damping,
        "cell_length_m": cell,
        "amplitude_rad_s": amplitude * RPM,
        "period_range_s": list(periods),
        "noise_std_nm": noise,
        "seed": seed_value,
        "top": "speed",
        "bit": "free",
        "method": "drillwave.time.run_line (characteristics, CFL = 1), top='speed', bit='free'",
    }
    return record(
        time,
        speed,
        torque,
        input_name="surface_speed",
        output_name="surface_torque",
        input_unit="rad/s",
        output_unit="N*m",
        source="<synthetic:laboratory>",
        truth=truth,
    )


def laboratory_transfer_function(
    frequency_hz,
    *,
    cell_length_m: float = 6.25,
    round_trip_loss: float = 0.5,
) -> np.ndarray:
    """The exact torque-over-speed transfer function of the laboratory line [N·m·s/rad].

    ``H(f) = T_top(f) / Ω_top(f)`` for the line :func:`laboratory_string` simulates (the same
    cells and node dampers; e^{iωt} convention, as ``numpy.fft`` and ``scipy.signal.csd``),
    from transfer matrices: across a lossless cell of impedance ``Z`` and travel time ``τ``,
    ``Ω_top = Ω_bot cos ωτ + i (T_bot / Z) sin ωτ``, ``T_top = T_bot cos ωτ + i Z Ω_bot sin ωτ``;
    a node damper ``c`` adds ``c Ω`` to the torque above it; the free bit has only its damper.
    The surface node's own damper is not in the pipe torque (as ``run_line``'s
    ``top_torque_nm``).

    A record logged at ``fs`` holds the speed piecewise constant between samples, so an H1
    estimate from it tends to ``H(f)`` times the zero-order hold's ``sinc(f/fs) e^{−iπf/fs}``
    plus aliases (a few per cent near 10 Hz at 125 Hz).

    Parameters
    ----------
    frequency_hz : array_like
        Frequencies [Hz], ≥ 0.
    cell_length_m : float
        As :func:`laboratory_string`.
    round_trip_loss : float
        As :func:`laboratory_string`.

    Returns
    -------
    numpy.ndarray of complex
        ``H`` at each frequency [N·m·s/rad].
    """
    f = np.asarray(frequency_hz, dtype=float)
    if not np.all(np.isfinite(f)) or np.any(f < 0):
        raise InputError("frequency_hz must be finite and >= 0", parameter="frequency_hz")
    cell = number_argument(cell_length_m, "cell_length_m", above=0)
    line = _line(cell, _loss(round_trip_loss))[0]
    theta = 2.0 * math.pi * f * line.time_step_s
    cos, sin = np.cos(theta), np.sin(theta)
    speed = np.ones_like(f, dtype=complex)
    torque = line.node_damping[-1] * speed
    for j in range(line.n_cells - 1, -1, -1):
        z = line.cell_impedance[j]
        speed, torque = speed * cos + 1j * (torque / z) * sin, torque * cos + 1j * z * speed * sin
        if j > 0:
            torque = torque + line.node_damping[j] * speed
    return torque / speed
