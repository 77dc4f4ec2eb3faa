"""What drillstring imaging (:mod:`drillwave.analysis.image`) starts from: the record (a
file, a :class:`~drillwave.imaging.record.Record` or a synthetic experiment), the pipe torque
(the top drive's inertia taken out), the wave speed, the string's sections and length, the
check that the record is long enough, and the input's usable bandwidth.
"""

from __future__ import annotations

import math
import os

import numpy as np

from drillwave.case import Case, as_case
from drillwave.errors import InputError, number_argument, whole_number_argument
from drillwave.imaging.record import Record

INPUT_BAND_DB = 30.0
"""The input's usable band ends where its power falls this far below its peak [dB] (a
white-noise speed of 0.1-2 s holds: about 10 Hz; a half-sine hammer blow of contact time T:
near its first spectral zero, 1.5/T)."""


def record_of(
    source,
    synthetic,
    case,
    seed,
    input,  # noqa: A002 - the signal's name in the dissertation's terms
    output,
    units,
    time,
    fs_hz,
) -> Record:
    """The record to image: a file read, a Record as it is, or a synthetic experiment run.

    Parameters
    ----------
    source : str, path-like, Record or None
        A CSV/LAS file or a record; None with ``synthetic``.
    synthetic : str or None
        A name of :data:`drillwave.imaging.synthetic.SYNTHETIC`.
    case : Case or None
        The string of a synthetic rig experiment.
    seed : int
        Seed of the synthetic experiment, ≥ 0.
    input, output, time, units, fs_hz
        The file's columns, units and sampling rate
        (:func:`drillwave.io.timeseries.read_timeseries`); None for a Record or a synthetic.

    Returns
    -------
    Record

    Raises
    ------
    InputError
        Both or neither of ``source`` and ``synthetic``, an unknown synthetic name, file
        options without a file, a source that is neither a path nor a Record; the file's own
        errors.
    """
    file_options = {"input": input, "output": output, "units": units, "time": time}
    file_options["fs_hz"] = fs_hz
    given = [name for name, value in file_options.items() if value is not None]
    if synthetic is not None:
        if source is not None:
            raise InputError(
                "give a source (a file or a record) or a synthetic experiment, not both",
                parameter="synthetic",
            )
        from drillwave.imaging.synthetic import SYNTHETIC

        if synthetic not in SYNTHETIC:
            raise InputError(
                f"synthetic must be one of {', '.join(SYNTHETIC)}, got {synthetic!r}",
                parameter="synthetic",
            )
        if given:
            raise InputError(
                f"{given[0]} applies to a file, not to a synthetic record", parameter=given[0]
            )
        seed = whole_number_argument(seed, "seed", minimum=0)
        return SYNTHETIC[synthetic](case, seed)
    if source is None:
        raise InputError(
            "give a source (a CSV or LAS file of the input and output, or a record) or the "
            "name of a synthetic experiment",
            parameter="source",
        )
    if isinstance(source, Record):
        if given:
            raise InputError(f"{given[0]} applies to a file, not to a Record", parameter=given[0])
        return source
    if not isinstance(source, str | os.PathLike):
        raise InputError(
            f"source must be a file path or a Record, got {type(source).__name__}",
            parameter="source",
        )
    return read_record(source, time=time, input=input, output=output, units=units, fs_hz=fs_hz)


def read_record(
    path,
    *,
    time=None,
    input=None,  # noqa: A002 - the signal's name in the dissertation's terms
    output=None,
    units=None,
    fs_hz=None,
) -> Record:
    """A CSV or LAS file as an imaging :class:`~drillwave.imaging.record.Record` (SI).

    :func:`drillwave.io.timeseries.read_timeseries` reads and checks it (every error naming
    the file, the column and the row); this makes its record.

    Parameters
    ----------
    path : str or path-like
        The file.
    time, input, output : str or int, optional
        Its time, input and output columns (name or 1-based number).
    units : mapping, optional
        Column (or role) → unit name, for columns whose header gives none.
    fs_hz : float, optional
        Sampling rate of a file without a time column [Hz].

    Returns
    -------
    Record
    """
    from drillwave.imaging.record import record
    from drillwave.io.timeseries import read_timeseries

    series = read_timeseries(path, time=time, input=input, output=output, units=units, fs_hz=fs_hz)
    return record(
        series.time_s,
        series.input,
        series.output,
        input_name=series.input_name,
        output_name=series.output_name,
        input_unit=series.input_unit,
        output_unit=series.output_unit,
        source=series.source,
    )


def pipe_torque(rec: Record, inertia_kg_m2) -> Record:
    """The record with the pipe torque as its output: the top drive's inertia taken out,
    ``τ_pipe = τ_vfd − J dΩ/dt`` (Shor 2016 eq. 6.10).

    Parameters
    ----------
    rec : Record
        Surface speed [rad/s] in, torque [N·m] out.
    inertia_kg_m2 : float or None
        The inertia between the speed sensor and the pipe [kg·m²], ≥ 0 (0: none); None: a
        synthetic record whose truth says it logged the drive's torque (``torque: vfd``) is
        corrected with its ``top_drive_inertia_kg_m2``, any other is left as it is.

    Returns
    -------
    Record
    """
    from drillwave.imaging.inertia import inertia_correction

    if inertia_kg_m2 is None:
        if rec.truth.get("torque") != "vfd" or not rec.truth.get("top_drive_inertia_kg_m2"):
            return rec
        inertia = float(rec.truth["top_drive_inertia_kg_m2"])
    else:
        inertia = number_argument(inertia_kg_m2, "inertia_kg_m2", minimum=0)
    return inertia_correction(rec, inertia_kg_m2=inertia) if inertia > 0 else rec


def as_velocity(rec: Record) -> Record:
    """A record of an acceleration as one of the velocity: the running integral of the
    output, ``v_k = Σ_{j≤k} a_j Δt`` (the samples of an integrating sensor are interval
    averages, so the sum is the velocity change exactly), unit ``m/s`` (``rad/s``). Other
    records are returned as they are.

    Parameters
    ----------
    rec : Record
        Output unit ``m/s^2`` or ``rad/s^2`` for an acceleration.

    Returns
    -------
    Record
    """
    import dataclasses

    if rec.output_unit not in ("m/s^2", "rad/s^2"):
        return rec
    velocity = np.cumsum(rec.output) * rec.dt_s
    return dataclasses.replace(
        rec,
        output=velocity,
        output_unit=rec.output_unit[:-2],
        output_name=f"{rec.output_name} (integrated to velocity)",
    )


def is_mobility(rec: Record) -> bool:
    """Whether a record is a mobility, velocity over force (``N`` or ``N*m`` in, ``m/s`` or
    ``rad/s`` out), rather than an impedance (speed in, torque out).

    Parameters
    ----------
    rec : Record
        The record (its SI units).

    Returns
    -------
    bool
    """
    return rec.input_unit in ("N", "N*m") and rec.output_unit in ("m/s", "rad/s")


def wave_speed(wave_speed_m_s, case: Case | None, rec: Record) -> tuple[float, str]:
    """The wave speed of the image and where it came from.

    Parameters
    ----------
    wave_speed_m_s : float or None
        Given [m/s], > 0.
    case : Case or None
        Else the torsional ``√(G/ρ)`` of its top section.
    rec : Record
        Else its synthetic truth's ``wave_speed_m_s``.

    Returns
    -------
    (float, str)
        [m/s], and ``given``, the case's section or the synthetic experiment's.

    Raises
    ------
    InputError
        None of the three (``wave_speed_m_s``).
    """
    if wave_speed_m_s is not None:
        return number_argument(wave_speed_m_s, "wave_speed_m_s", above=0), "given"
    if case is not None:
        top = string_sections(case)[0]
        return top["wave_speed_m_s"], f"√(G/ρ) of the case's {top['label']}"
    truth = rec.truth.get("wave_speed_m_s")
    if truth is not None:
        return float(truth), "the synthetic experiment's"
    raise InputError(
        "the image needs the wave speed to turn travel time into distance: give "
        "wave_speed_m_s (torsion √(G/ρ), about 3200 m/s in steel) or a case",
        parameter="wave_speed_m_s",
    )


def string_length(case: Case | None, rec: Record) -> float | None:
    """The string's length [m]: the case's, else the synthetic truth's, else None.

    Parameters
    ----------
    case : Case or None
        The case.
    rec : Record
        The record (its ``truth["length_m"]``).

    Returns
    -------
    float or None
    """
    if case is not None:
        return case.string_length_m
    truth = rec.truth.get("length_m")
    return None if truth is None else float(truth)


FLEXURAL_KEYS = ("youngs_modulus_pa", "density_kg_m3", "area_m2", "second_moment_m4")
"""What flexural imaging needs of the beam (the keys of a synthetic beam's truth)."""


def flexural_properties(rec: Record, case: Case | None) -> dict:
    """The beam's E [Pa], ρ [kg/m³], A [m²] and I [m⁴] for flexural imaging: a synthetic
    record's truth, else the case's top section (a tube: ``A = π(OD² − ID²)/4``,
    ``I = π(OD⁴ − ID⁴)/64``).

    Parameters
    ----------
    rec : Record
        The record (its ``truth``).
    case : Case or None
        The case.

    Returns
    -------
    dict
        Keyed as :data:`FLEXURAL_KEYS`.

    Raises
    ------
    InputError
        Neither gives them (``case``).
    """
    if case is None and all(key in rec.truth for key in FLEXURAL_KEYS):
        return {key: float(rec.truth[key]) for key in FLEXURAL_KEYS}
    if case is None:
        raise InputError(
            "flexural imaging needs the beam's Young's modulus, density, area and second "
            "moment: give a case (its top section) or image a synthetic beam",
            parameter="case",
        )
    top = next(c for c in case.string if c.length > 0)
    over = top.material
    return {
        "youngs_modulus_pa": (over and over.youngs_modulus) or case.material.youngs_modulus,
        "density_kg_m3": (over and over.density) or case.material.density,
        "area_m2": math.pi * (top.od**2 - top.id**2) / 4.0,
        "second_moment_m4": math.pi * (top.od**4 - top.id**4) / 64.0,
    }


def string_sections(case) -> tuple[dict, ...]:
    """The case's string as sections of one impedance, from the sensor (surface) down.

    Neighbouring components of the same torsional impedance ``J_p √(G ρ)`` (Shor 2016 eq.
    5.24) and wave speed ``√(G/ρ)`` merge into one section.

    Parameters
    ----------
    case : Case, str or path-like
        The case (or an embedded case's name, a case file).

    Returns
    -------
    tuple of dict
        Per section: ``label`` (the first component's), ``top_m`` and ``bottom_m`` one-way
        from the sensor [m], ``impedance`` [N·m·s/rad], ``impedance_relative`` (over the
        first section's) [-], ``wave_speed_m_s`` [m/s].
    """
    from drillwave.imaging.resolution import torsional_wave_speed_m_s

    case = as_case(case)
    out: list[dict] = []
    top = 0.0
    for component in case.string:
        if component.length <= 0:
            continue
        over = component.material
        g = (over and over.shear_modulus) or case.material.shear_modulus
        rho = (over and over.density) or case.material.density
        polar = math.pi * (component.od**4 - component.id**4) / 32.0
        z = polar * math.sqrt(g * rho)
        c = torsional_wave_speed_m_s(g, rho)
        bottom = top + component.length
        last = out[-1] if out else None
        if (
            last
            and math.isclose(last["impedance"], z, rel_tol=1e-9)
            and math.isclose(last["wave_speed_m_s"], c, rel_tol=1e-9)
        ):
            last["bottom_m"] = bottom
        else:
            out.append(
                {
                    "label": component.label,
                    "top_m": top,
                    "bottom_m": bottom,
                    "impedance": z,
                    "wave_speed_m_s": c,
                }
            )
        top = bottom
    for section in out:
        section["impedance_relative"] = section["impedance"] / out[0]["impedance"]
    return tuple(out)


def check_duration(record: Record, wave_speed_m_s: float, length_m: float) -> None:
    """Refuse a record shorter than two travel times over ``length_m``: the round trip
    ``2 L / c`` of a wave to the end and back, without which the end cannot show.

    Parameters
    ----------
    record : Record
        The record.
    wave_speed_m_s : float
        Wave speed c [m/s].
    length_m : float
        The length to be imaged [m].

    Raises
    ------
    InputError
        Naming ``source`` and the record.
    """
    need = 2.0 * length_m / wave_speed_m_s
    if record.duration_s < need:
        raise InputError(
            f"the record {record.source} lasts {record.duration_s:.4g} s, shorter than two "
            f"travel times over {length_m:.5g} m at {wave_speed_m_s:.5g} m/s (2L/c = "
            f"{need:.4g} s): its image cannot reach that far; give a longer record or a "
            "smaller max_distance_m",
            parameter="source",
        )


def input_bandwidth_hz(record: Record) -> float:
    """The input's usable bandwidth: the first frequency above the peak of its power
    spectrum where the power falls :data:`INPUT_BAND_DB` dB below the peak [Hz] (``fs/2``
    when it never does).

    The spectrum is the periodogram of the whole input less its mean (no window: a hammer
    blow at the record's start must not be windowed away), smoothed
    over ``max(5, n/256)`` bins; of its sample-to-sample differences for a step-like input
    (:func:`is_step`: a start of rotation, whose band is that of its rise).

    Parameters
    ----------
    record : Record
        The record.

    Returns
    -------
    float

    Raises
    ------
    InputError
        A constant input (``source``).
    """
    from scipy.ndimage import uniform_filter1d

    x = np.diff(record.input) if is_step(record.input) else record.input
    power = np.abs(np.fft.rfft(x - x.mean())) ** 2  # the mean carries no wave
    f = np.fft.rfftfreq(x.size, d=record.dt_s)
    power = uniform_filter1d(power, max(5, x.size // 256), mode="nearest")
    if not power.max() > 0:
        raise InputError(
            f"the input of {record.source} is constant: it excites no waves", parameter="source"
        )
    level = power.max() * 10.0 ** (-INPUT_BAND_DB / 10.0)
    peak = int(np.argmax(power))
    below = np.flatnonzero(power[peak:] < level)
    return float(f[peak + below[0]]) if below.size else float(f[-1])


def is_step(signal) -> bool:
    """Whether an input is a step (it ends more than half its largest excursion away from
    its first sample: a start of rotation) rather than a pulse or noise.

    Parameters
    ----------
    signal : array_like
        The input.

    Returns
    -------
    bool
    """
    x = np.asarray(signal, dtype=float)
    x = x - x[0]
    peak = float(np.max(np.abs(x)))
    return peak > 0 and abs(float(np.mean(x[-max(1, x.size // 20) :]))) > 0.5 * peak


__all__ = [
    "INPUT_BAND_DB",
    "as_velocity",
    "FLEXURAL_KEYS",
    "check_duration",
    "flexural_properties",
    "input_bandwidth_hz",
    "is_mobility",
    "is_step",
    "pipe_torque",
    "read_record",
    "record_of",
    "string_length",
    "string_sections",
    "wave_speed",
]
