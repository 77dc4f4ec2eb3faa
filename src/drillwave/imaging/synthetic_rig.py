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

The noise and square-wave records run the embedded ``stickslip`` case by default. The
start-up runs :func:`startup_case` by default: a land well like §6.5.3's T700 field case,
whose 180 m of collars a 100 Hz log resolves (the stickslip case's 61 m it does not).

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
from drillwave.imaging.synthetic_string import (
    INPUT_BANDWIDTH_HZ,
    RPM,
    record_timing,
    telegraph_speed,
)

EXCITATIONS = ("white_noise", "square", "startup")
"""Set-point excitations of :func:`rig`."""

TORQUES = ("vfd", "pipe")
"""Which torque :func:`rig` records."""

DEFAULT_DURATION_S = {"white_noise": 120.0, "square": 120.0, "startup": 10.0}
"""Default record length of each excitation [s]."""

DEFAULT_SPEED_RPM = 60.0
"""Speed of a case that gives none [rpm]."""

DEFAULT_CASE = "stickslip"
"""Case of the noise and square-wave records when none is given."""

STARTUP_LOSS_FACTOR = 0.002
"""Material loss factor η of the start-up string's steel [-]. drillwave.time carries a loss
factor by relaxation mechanisms whose waves run at the unrelaxed speed, √(G_U/G) times the
case's √(G/ρ) (at a 0.2 Hz reference 1.0036 at η = 0.002, 1.018 at 0.01, 1.075 at 0.04: the
Kramers–Kronig price of a causal constant loss), so a map at the case's speed puts features
short by that ratio; the string's damping is therefore put mostly in the mud."""

STARTUP_CASE = {
    "name": "rig-startup",
    "description": (
        "A land well like the T700 field case of Shor (2016) section 6.5.3: 3200 m vertical, "
        "5 in drill pipe, 140 m of 5 in HWDP and 180 m of 6.5 in collars to the bit, in "
        "1200 kg/m3 mud of 20 cP; the top drive and controllers of Table 5.2 (the stickslip "
        "case's)."
    ),
    "units": "si",
    "well": {"plan": {"type": "vertical", "total_depth": "3200 m"}, "hole_diameter": "8.5 in"},
    "string": [
        {
            "kind": "drill_pipe",
            "name": "DP 5 in 19.5 lb/ft",
            "length": "2880 m",
            "od": "5 in",
            "id": "4.276 in",
            "material": {"loss_factor": STARTUP_LOSS_FACTOR},
        },
        {
            "kind": "drill_pipe",
            "name": "HWDP 5x3",
            "length": "140 m",
            "od": "5 in",
            "id": "3 in",
            "material": {"loss_factor": STARTUP_LOSS_FACTOR},
        },
        {
            "kind": "collar",
            "name": "DC 6.5x2.8125",
            "length": "180 m",
            "od": "6.5 in",
            "id": "2.8125 in",
            "material": {"loss_factor": STARTUP_LOSS_FACTOR},
        },
        {"kind": "bit", "od": "8.5 in"},
    ],
    "fluid": {"density": "1200 kg/m^3", "viscosity": "20 cP"},
    "damping": {"mud": True},
    "operation": {"rpm": 60},
}
"""The start-up string of :func:`startup_case` as a case mapping (``top_drive`` and
``controllers`` are added from the ``stickslip`` case)."""

_STARTUP_CASES: dict = {}


def startup_case():
    """The default rig of a start-up: a land well like Shor (2016) §6.5.3's T700 field case.

    3200 m vertical: 2880 m of 5 in 19.5 lb/ft drill pipe (4.276 in bore), 140 m of 5 in
    HWDP (3 in bore, about 15 joints) and 180 m of 6.5 in collars (2.8125 in bore, about 20
    joints) to an 8.5 in bit; 1200 kg/m³ mud of 20 cP with its shear damping on the pipe
    (Lee 1991), steel's own loss factor :data:`STARTUP_LOSS_FACTOR`; 60 rpm. The top drive
    (1200 kg·m², VFD, filters and delays of Table 5.2) and the controllers are the
    ``stickslip`` case's. Impedance relative to the pipe: HWDP 1.87, collars 5.93 (reflection
    coefficients 0.30 and 0.52, eq. 6.9); the collars' 180 m is 2.8 times the 63.6 m a 100 Hz
    log resolves (2 c Δt, eq. 6.8).

    Built by :func:`drillwave.case.case_from_mapping` from :data:`STARTUP_CASE` (no embedded
    case file).

    Returns
    -------
    drillwave.case.Case
    """
    from drillwave.case import as_case, case_from_mapping

    if "case" not in _STARTUP_CASES:
        table = as_case(DEFAULT_CASE)
        mapping = {
            **STARTUP_CASE,
            "top_drive": table.top_drive,
            "controllers": table.controllers,
        }
        _STARTUP_CASES["case"] = case_from_mapping(mapping, source="<synthetic:rig-startup>")
    return _STARTUP_CASES["case"]


def _case(case, excitation):
    from drillwave.case import Case, as_case

    if case is None:
        return startup_case() if excitation == "startup" else as_case(DEFAULT_CASE)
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
    duration, fs = record_timing(duration_s, fs_hz)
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
    case=None,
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
    case : drillwave.case.Case or str, optional
        The rig: a case or the name of one; default the embedded ``stickslip`` for
        ``white_noise`` and ``square``, :func:`startup_case` (the T700-like land well) for
        ``startup``. Its ``operation.rpm`` is the speed (60 rpm when 0).
    duration_s : float, optional
        Record length [s], > 0, at most 3600 s; default 120 s, or 10 s for ``startup``
        (a stuck bit winds the string up without end: the start-up string reaches about
        16.6 kN·m in 10 s, the stickslip case about 28 kN·m, both below the 40 kN·m VFD
        limit).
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
        (the case's √(G/ρ) of the top section), ``travel_time_s`` (one way, surface to
        bit, on the line: what the record's echoes carry), ``nominal_travel_time_s``
        (Σ L/c with the case's speeds), ``features_travel_time_s`` (the line's one-way time
        to each feature), ``line_wave_speed_m_s`` (per section: its length over its cells'
        travel time, the unrelaxed speed of the relaxation mechanisms, to the cutting's
        rounding),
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
    the_case = _case(case, excitation)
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
    # the line's own travel times: its cells of equal time dt, cut at the unrelaxed speed
    # (drillwave.time.time_line), not the case's L/c
    section_times = [float(s.model_travel_time_s) for s in sections]
    line_speeds = [
        float(s.md_bottom_m - s.md_top_m) / t for s, t in zip(sections, section_times, strict=True)
    ]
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
        "travel_time_s": float(line.travel_time_s),
        "nominal_travel_time_s": float(np.sum(model.line.length_m / model.line.wave_speed_m_s)),
        "features_travel_time_s": np.cumsum(section_times).tolist(),
        "line_wave_speed_m_s": line_speeds,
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
