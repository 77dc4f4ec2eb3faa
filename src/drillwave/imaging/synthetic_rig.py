"""A drilling rig as a synthetic imaging experiment (Shor 2016 §6.5.3).

The case's string on drillwave's time-domain line (:func:`drillwave.time.time_line`), turned
by its top drive under its speed controller (the control chain of
:mod:`drillwave.control.chain`: encoder filter, delays, PI law, VFD), logged at 100 Hz like a
rig's drilling-data system. Three excitations of the set point:

- ``white_noise``: the string rotating off bottom at the case's speed, with ± ``amplitude_rpm``
  white noise on the set point (the random telegraph of the laboratory string, holds of
  0.1–2 s);
- ``square``: the same with a square wave of ± ``amplitude_rpm`` and period ``period_s``
  (§6.5.3's injected square waves);
- ``startup``: the start of rotation after a connection: the string at rest, the bit stuck
  (held: the bit end is fixed), the set point ramping from 0 to the case's speed over
  ``ramp_s`` (one to two seconds on the rig of §6.5.3).

The record's input is the surface (quill) speed [rad/s]; its output the torque the VFD reports
(``torque="vfd"``, the motor torque: the pipe torque plus the top drive's inertia torque,
Shor 2016 eq. 6.10) or the pipe torque below the top drive (``torque="pipe"``).
"""

from __future__ import annotations

import math

import numpy as np

from drillwave.errors import InputError, number_argument, whole_number_argument
from drillwave.imaging.record import Record, record
from drillwave.imaging.resolution import resolvable_feature_m
from drillwave.imaging.synthetic_string import INPUT_BANDWIDTH_HZ, RPM, telegraph_speed

EXCITATIONS = ("white_noise", "square", "startup")
"""Set-point excitations of :func:`rig`."""

TORQUES = ("vfd", "pipe")
"""Which torque :func:`rig` records."""

DEFAULT_DURATION_S = {"white_noise": 120.0, "square": 120.0, "startup": 10.0}
"""Default record length of each excitation [s]."""

DEFAULT_SPEED_RPM = 60.0
"""Speed of a case that gives none [rpm]."""


def _case(case):
    from drillwave.case import Case, as_case

    if isinstance(case, Case):
        return case
    if isinstance(case, str):
        return as_case(case)
    raise InputError(
        f"case must be a drillwave Case or the name of one; got {type(case).__name__}",
        parameter="case",
    )


def _check(
    excitation,
    duration_s,
    fs_hz,
    seed,
    noise_std,
    amplitude_rpm,
    period_range_s,
    period_s,
    ramp_s,
    settle_s,
    torque,
):
    if not isinstance(excitation, str) or excitation not in EXCITATIONS:
        raise InputError(
            f"excitation must be one of {', '.join(EXCITATIONS)}; got {excitation!r}",
            parameter="excitation",
        )
    if duration_s is None:
        duration_s = DEFAULT_DURATION_S[excitation]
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
    seed_value = whole_number_argument(seed, "seed", minimum=0)
    noise = number_argument(noise_std, "noise_std", minimum=0)
    amplitude = number_argument(amplitude_rpm, "amplitude_rpm", above=0)
    try:
        lo, hi = (float(v) for v in period_range_s)
    except (TypeError, ValueError):
        raise InputError(
            "period_range_s must be two times [s], shortest and longest hold",
            parameter="period_range_s",
        ) from None
    if not (math.isfinite(lo) and math.isfinite(hi) and 1.0 / fs <= lo <= hi):
        raise InputError(
            f"period_range_s must be one sample <= shortest <= longest [s]; got {period_range_s!r}",
            parameter="period_range_s",
        )
    period = number_argument(period_s, "period_s", above=0)
    if period * fs < 2:
        raise InputError(
            f"period_s must last at least two samples; got {period:g}", parameter="period_s"
        )
    ramp = number_argument(ramp_s, "ramp_s", minimum=0)
    settle = number_argument(settle_s, "settle_s", minimum=0)
    if not isinstance(torque, str) or torque not in TORQUES:
        raise InputError(
            f"torque must be one of {', '.join(TORQUES)}; got {torque!r}", parameter="torque"
        )
    return duration, fs, seed_value, noise, amplitude, (lo, hi), period, ramp, settle


def _bha_top_m(model) -> float:
    """Top of the first collar, else of the last component above the bit [m]."""
    components = [c for c in model.grid.components if c.md_bottom_m > c.md_top_m]
    for comp in components:
        if comp.kind == "collar":
            return float(comp.md_top_m)
    return float(components[-1].md_top_m)


def rig(
    excitation: str = "white_noise",
    case="stickslip",
    duration_s: float | None = None,
    fs_hz: float = 100.0,
    seed: int = 0,
    *,
    controller: str | None = None,
    noise_std: float = 0.0,
    amplitude_rpm: float = 2.0,
    period_range_s: tuple[float, float] = (0.1, 2.0),
    period_s: float = 4.0,
    ramp_s: float = 1.5,
    settle_s: float = 30.0,
    torque: str = "vfd",
) -> Record:
    """A rig's speed and torque log under a set-point excitation (Shor 2016 §6.5.3).

    The case's string on the time-domain line (:func:`drillwave.time.time_line`, the case's
    damping, wall friction and BHA inertia), its top drive and controller
    (:func:`drillwave.control.chain.pack_chain`; a ``speed`` controller makes the top follow
    the set point), run by :func:`drillwave.time.run_line` and logged at ``fs_hz``.

    - ``white_noise`` and ``square``: the bit off bottom (free); the set point ramps from rest
      to the case's speed over ``ramp_s``, holds it for ``settle_s`` (the start-up decays),
      then carries the excitation; the record is the ``duration_s`` after ``settle_s``,
      its time starting at 0. White noise: ± ``amplitude_rpm``, holds drawn from
      ``period_range_s`` (:func:`~drillwave.imaging.synthetic_string.telegraph_speed`);
      square: ± ``amplitude_rpm``, period ``period_s``.
    - ``startup``: the string at rest and the bit stuck (a fixed bit end for the whole
      record: §6.5.3 models the early start-up as fixed–fixed); 1 s of rest, then the set
      point ramps to the case's speed over ``ramp_s`` and holds.

    Parameters
    ----------
    excitation : {'white_noise', 'square', 'startup'}
        The set point's excitation.
    case : drillwave.case.Case or str
        The rig: a case or the name of one (default the embedded ``stickslip``). Its
        ``operation.rpm`` is the speed (60 rpm when 0).
    duration_s : float, optional
        Record length [s], > 0, at most 3600 s; default 120 s, or 10 s for ``startup``
        (a stuck bit winds the string up without end: the stickslip case reaches about
        28 kN·m in 10 s, below its 40 kN·m VFD limit).
    fs_hz : float
        Logging rate [Hz], 100 Hz (as §6.5.3) to 10 kHz.
    seed : int
        Seed of the white noise and of the measurement noise, ≥ 0.
    controller : str, optional
        One of the case's controllers; default its first.
    noise_std : float
        Standard deviation of white noise added to the recorded torque [N·m], ≥ 0.
    amplitude_rpm : float
        Amplitude of the white noise or the square wave [rpm], > 0.
    period_range_s : tuple of float
        Shortest and longest hold of the white noise [s].
    period_s : float
        Period of the square wave [s].
    ramp_s : float
        Ramp time of the set point from rest to the case's speed [s], ≥ 0.
    settle_s : float
        Rotation before a white-noise or square record starts [s], ≥ 0.
    torque : {'vfd', 'pipe'}
        The torque recorded: the VFD's (motor) torque, or the pipe torque below the top drive.

    Returns
    -------
    Record
        ``input`` the surface speed [rad/s], ``output`` the torque [N·m], ``source``
        ``"<synthetic:rig-noise>"``, ``"<synthetic:rig-square>"`` or
        ``"<synthetic:rig-startup>"``. ``truth`` (SI): ``features_m`` (the lower end of every
        impedance section: the steps and the bit, one way from the surface), ``length_m``
        (the bit), ``bha_top_m`` (top of the first collar), ``section_ends_m``,
        ``impedance_n_m_s_rad`` and ``impedance_relative`` per section, ``wave_speed_m_s``
        (of the top section), ``travel_time_s`` (one way, surface to bit),
        ``top_drive_inertia_kg_m2``, ``controller``, ``bit`` (``"free"`` or ``"fixed"``),
        ``excitation``, ``speed_rad_s`` (the mean set point), ``setpoint_rad_s``,
        ``pipe_torque_nm`` and ``vfd_torque_nm`` (arrays, the record's samples),
        ``sampling_resolution_m`` (2 c Δt, eq. 6.8), ``input_bandwidth_hz``, ``stable``,
        ``warnings``, ``seed``, ``noise_std_nm``.

    Raises
    ------
    InputError
        Any argument out of range, named by its parameter; a case that cannot run
        (no top drive for a controller that needs one ...).
    """
    from drillwave.control.chain import check_delays, pack_chain
    from drillwave.control.controllers import controller_spec
    from drillwave.model import build_model
    from drillwave.time import run_line, time_line

    duration, fs, seed_value, noise, amplitude, periods, period, ramp, settle = _check(
        excitation,
        duration_s,
        fs_hz,
        seed,
        noise_std,
        amplitude_rpm,
        period_range_s,
        period_s,
        ramp_s,
        settle_s,
        torque,
    )
    the_case = _case(case)
    name, spec = controller_spec(the_case, controller)
    model = build_model(the_case, motion="torsional")
    line = time_line(model)
    speed = float(the_case.operation.rpm or 0.0) or DEFAULT_SPEED_RPM * RPM
    lead = settle if excitation != "startup" else 0.0
    total = lead + duration
    chain_dt = line.chain_dt_s()
    chain = None
    if spec.kind != "speed":
        check_delays(the_case.top_drive, total)
        chain = pack_chain(the_case.top_drive, spec, chain_dt, line.top_mobility)
    times = line.chain_times(total, chain_dt)
    rng = np.random.default_rng(seed_value)
    n = int(math.floor(duration * fs + 1e-9)) + 1
    if excitation == "white_noise":
        levels = telegraph_speed(
            n, fs, amplitude_rad_s=amplitude * RPM, period_range_s=periods, rng=rng
        )
    elif excitation == "square":
        k = np.arange(n)
        levels = amplitude * RPM * np.where((k / fs) % period < 0.5 * period, 1.0, -1.0)
    bit = "fixed" if excitation == "startup" else "free"
    ramp_start = 1.0 if excitation == "startup" else 0.0

    def setpoint_of(t):
        """The set point at times ``t`` [rad/s]: the ramp, plus the excitation held from each
        logged sample to the next."""
        if ramp == 0:
            fraction = (t >= ramp_start).astype(float)
        else:
            fraction = np.clip((t - ramp_start) / ramp, 0.0, 1.0)
        value = speed * fraction
        if excitation != "startup":
            index = np.floor((t - lead) * fs + 1e-9).astype(int)
            held = levels[np.clip(index, 0, n - 1)]
            value = value + np.where(index >= 0, held, 0.0)
        return value

    setpoint = setpoint_of(times)
    run = run_line(
        line,
        total,
        top="speed" if chain is None else "top_drive",
        bit=bit,
        chain=chain,
        setpoint_rad_s=setpoint,
        chain_dt_s=chain_dt,
        output_rate_hz=fs,
    )
    if not run.stable:
        raise InputError(
            f"the rig run of case '{the_case.name}' blew up ({'; '.join(run.warnings)}); "
            "choose another controller or a smaller amplitude",
            parameter="case",
        )
    first = int(round(lead * fs))
    sl = slice(first, first + n)
    surface = run.top_speed_rad_s[sl]
    pipe = run.top_torque_nm[sl]
    vfd = run.motor_torque_nm[sl]
    if surface.size < n:  # pragma: no cover - run_line covers the whole duration
        raise InputError("the run ended early", parameter="duration_s")
    recorded = (vfd if torque == "vfd" else pipe).copy()
    if noise > 0:
        recorded = recorded + rng.normal(0.0, noise, size=recorded.size)
    c = float(model.line.wave_speed_m_s[0])
    sections = [s for s in line.sections if s.cells > 0]
    ends = [float(s.md_bottom_m) for s in sections]
    impedance = [float(s.impedance) for s in sections]
    setpoint_at = setpoint_of(run.time_s[sl])
    inertia = getattr(the_case.top_drive, "inertia", None) if the_case.top_drive else None
    truth = {
        "features_m": ends,
        "length_m": float(model.bit_depth_m),
        "bha_top_m": _bha_top_m(model),
        "section_ends_m": ends,
        "impedance_n_m_s_rad": impedance,
        "impedance_relative": [z / impedance[0] for z in impedance],
        "wave_speed_m_s": c,
        "travel_time_s": float(np.sum(model.line.length_m / model.line.wave_speed_m_s)),
        "top_drive_inertia_kg_m2": None if inertia is None else float(inertia),
        "controller": name,
        "bit": bit,
        "excitation": excitation,
        "speed_rad_s": speed,
        "setpoint_rad_s": setpoint_at,
        "pipe_torque_nm": pipe.copy(),
        "vfd_torque_nm": vfd.copy(),
        "torque": torque,
        "sampling_resolution_m": resolvable_feature_m(c, fs),
        "input_bandwidth_hz": INPUT_BANDWIDTH_HZ if excitation == "white_noise" else None,
        "case": the_case.name,
        "stable": bool(run.stable),
        "warnings": list(run.warnings),
        "seed": seed_value,
        "noise_std_nm": noise,
        "method": "drillwave.time.run_line with the case's top drive and controller",
    }
    label = {"white_noise": "rig-noise", "square": "rig-square", "startup": "rig-startup"}
    return record(
        np.arange(n) / fs,
        surface,
        recorded,
        input_name="surface_speed",
        output_name="vfd_torque" if torque == "vfd" else "pipe_torque",
        input_unit="rad/s",
        output_unit="N*m",
        source=f"<synthetic:{label[excitation]}>",
        truth=truth,
    )
