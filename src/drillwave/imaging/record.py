"""A uniformly sampled record of an input and an output signal, the data every imaging
method takes.

:func:`record` is the validating constructor (lengths, finiteness, a uniform time column,
named by ``source`` and the signal names); :class:`Record` itself trusts its arrays.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from drillwave.errors import InputError

UNIFORM_TOLERANCE = 1e-3
"""Largest allowed deviation of a time step from the mean step, relative [-]."""


@dataclass(frozen=True)
class Record:
    """An input and an output sampled together at a constant rate.

    Attributes
    ----------
    time_s : numpy.ndarray
        Sample times [s], uniform, increasing.
    input : numpy.ndarray
        The excitation (surface speed [rad/s], a hammer force [N] ...) in SI.
    output : numpy.ndarray
        The response (surface torque [N·m], an acceleration [m/s²] ...) in SI.
    input_name, output_name : str
        Column names as the source spells them (for messages and labels).
    input_unit, output_unit : str
        SI unit of each signal (``"rad/s"``, ``"N*m"``).
    source : str
        Where the record came from: a file name or ``"<synthetic:NAME>"``.
    truth : dict
        For a synthetic record: what the experiment was built with, in SI (``features_m``
        one-way distances of its reflectors from the sensor, ``wave_speed_m_s``,
        ``impedance_relative`` ...); empty for measured data.
    """

    time_s: np.ndarray
    input: np.ndarray
    output: np.ndarray
    input_name: str = "input"
    output_name: str = "output"
    input_unit: str = ""
    output_unit: str = ""
    source: str = "<argument>"
    truth: dict = field(default_factory=dict)

    @property
    def dt_s(self) -> float:
        """Sample interval [s]."""
        return float((self.time_s[-1] - self.time_s[0]) / (self.time_s.size - 1))

    @property
    def fs_hz(self) -> float:
        """Sampling rate [Hz]."""
        return 1.0 / self.dt_s

    @property
    def duration_s(self) -> float:
        """Length of the record [s]."""
        return float(self.time_s[-1] - self.time_s[0])


def record(
    time_s,
    input,  # noqa: A002 - the signal's name in the dissertation's terms
    output,
    *,
    input_name: str = "input",
    output_name: str = "output",
    input_unit: str = "",
    output_unit: str = "",
    source: str = "<argument>",
    truth: dict | None = None,
) -> Record:
    """A validated :class:`Record`.

    Parameters
    ----------
    time_s : array_like
        Sample times [s]: at least 16, finite, increasing with a constant step (each step
        within :data:`UNIFORM_TOLERANCE` of the mean).
    input, output : array_like
        The two signals, as long as ``time_s``, finite.
    input_name, output_name, input_unit, output_unit, source, truth
        As :class:`Record`.

    Returns
    -------
    Record

    Raises
    ------
    InputError
        Naming ``source`` and the column (``input_name``, ``output_name`` or ``time``) and the
        first bad row (1-based sample number): a length mismatch, NaN or inf (the run of
        rows), a non-uniform or non-increasing time step.
    """
    t = np.asarray(time_s, dtype=float)
    signals = {}
    for name, values in (("time", t), (input_name, input), (output_name, output)):
        a = np.asarray(values, dtype=float)
        if a.ndim != 1:
            raise InputError(
                f"must be one column of numbers, got shape {a.shape}",
                file=source,
                where=f"column {name}",
            )
        if a.size != t.size:
            raise InputError(
                f"has {a.size} samples, the time column {t.size}",
                file=source,
                where=f"column {name}",
            )
        bad = np.flatnonzero(~np.isfinite(a))
        if bad.size:
            first = int(bad[0])
            last = first
            while last + 1 < a.size and not np.isfinite(a[last + 1]):
                last += 1
            rows = f"row {first + 1}" if last == first else f"rows {first + 1}-{last + 1}"
            raise InputError(
                f"{rows}: missing or non-finite values ({bad.size} in all); fill or cut them",
                file=source,
                where=f"column {name}",
            )
        signals[name] = a
    if t.size < 16:
        raise InputError(
            f"a record needs at least 16 samples, got {t.size}", file=source, where="column time"
        )
    steps = np.diff(t)
    mean = (t[-1] - t[0]) / (t.size - 1)
    if not mean > 0:
        raise InputError("time does not increase", file=source, where="column time")
    off = np.flatnonzero(np.abs(steps - mean) > UNIFORM_TOLERANCE * mean)
    if off.size:
        i = int(off[0])
        raise InputError(
            f"row {i + 2}: the time step {steps[i]:.6g} s differs from the mean step "
            f"{mean:.6g} s; imaging needs a uniformly sampled record (resample it)",
            file=source,
            where="column time",
        )
    return Record(
        time_s=t,
        input=signals[input_name],
        output=signals[output_name],
        input_name=input_name,
        output_name=output_name,
        input_unit=input_unit,
        output_unit=output_unit,
        source=source,
        truth=dict(truth or {}),
    )
