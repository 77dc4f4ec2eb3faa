"""Speed set points of a simulation, from rest (the case's ``setpoint`` section).

Kinds (fields in :class:`drillwave.case.Setpoint`), with ``W`` the target speed and
``r(t) = clip((t − start)/ramp_time, 0, 1)`` the ramp fraction (a step where ramp_time is 0):

- ``step``: ``W`` from ``start`` on, 0 before;
- ``ramp``: ``W r(t)``;
- ``lag``: ``W (1 − exp(−(t − start)/time_constant))`` from ``start`` on;
- ``sine``: ``W r(t) + amplitude · sin(2π frequency (t − start))`` from ``start`` on;
- ``noise``: ``W r(t) + r(t) n(t)``, ``n`` white noise band-limited to periods between
  ``min_period`` and ``max_period``: a random-phase multisine (every Fourier component of the
  band with the same amplitude and a phase drawn from ``seed``), i.e. a flat spectrum inside
  the band and nothing outside, scaled to the RMS ``amplitude`` over its period; it is built
  on a uniform grid of step min_period/16 covering the requested times (one realisation per
  seed and duration) and linearly interpolated to them;
- ``file``: the speeds of a CSV file (time [s], speed in ``speed_unit``), linearly
  interpolated; ``W`` is not used. The file must cover the requested times; a missing value,
  times that do not increase or a time step longer than ``max_gap`` are refused.
"""

from __future__ import annotations

import csv
import math
from pathlib import Path

import numpy as np

from drillwave.errors import InputError, number_argument
from drillwave.io.files import read_text
from drillwave.units import to_si

_NOISE_GRID_PER_PERIOD = 16
_COVER_TOLERANCE_S = 1e-9


def _times(time_s) -> np.ndarray:
    t = np.asarray(time_s, dtype=float)
    if t.ndim != 1 or t.size == 0 or not np.all(np.isfinite(t)):
        raise InputError("time_s must be a non-empty 1-D array of finite times", parameter="time_s")
    if np.any(t < 0) or np.any(np.diff(t) < 0):
        raise InputError("time_s must start at >= 0 s and never decrease", parameter="time_s")
    return t


def _ramp_fraction(t: np.ndarray, start: float, ramp_time: float) -> np.ndarray:
    if ramp_time == 0:
        return (t >= start).astype(float)
    return np.clip((t - start) / ramp_time, 0.0, 1.0)


def band_limited_noise(
    time_s, rms: float, min_period_s: float, max_period_s: float, seed: int = 0
) -> np.ndarray:
    """White noise band-limited to periods in [min_period, max_period], RMS ``rms``.

    A random-phase multisine on a uniform grid (module docstring), interpolated to
    ``time_s``.

    Parameters
    ----------
    time_s : array of float
        Times [s], ≥ 0, non-decreasing.
    rms : float
        RMS over the grid's period [same unit as the result].
    min_period_s, max_period_s : float
        The band [s], 0 < min < max.
    seed : int
        Seed of the phases.

    Returns
    -------
    ndarray
        The noise at ``time_s``.
    """
    t = _times(time_s)
    step = min_period_s / _NOISE_GRID_PER_PERIOD
    span = max(float(t[-1]), max_period_s)
    n = int(math.ceil(span / step)) + 1
    n += n % 2  # even length for irfft
    period = n * step
    k = np.arange(n // 2 + 1)
    frequency = k / period
    band = (frequency >= 1.0 / max_period_s) & (frequency <= 1.0 / min_period_s)
    count = int(np.count_nonzero(band))
    if count == 0:
        raise InputError(
            f"the band {min_period_s:g}-{max_period_s:g} s holds no frequency of a "
            f"{period:g} s series: widen it",
            where="setpoint.min_period",
        )
    rng = np.random.default_rng(seed)
    spectrum = np.zeros(k.size, dtype=complex)
    spectrum[band] = np.exp(2j * np.pi * rng.random(count))
    grid = np.fft.irfft(spectrum, n)
    grid *= rms / np.sqrt(np.mean(grid**2))
    return np.interp(t, np.arange(n) * step, grid)


def setpoint_series(spec, target_rad_s: float, time_s, base_dir=None) -> np.ndarray:
    """The speed set point [rad/s] at the given times (Shor 2016 §5.6: the drivers' set point).

    Parameters
    ----------
    spec : drillwave.case.Setpoint or None
        The case's ``setpoint`` section; None: a 1 s ramp from 0 at t = 0.
    target_rad_s : float
        The operating speed W [rad/s] (the case's rpm); not used by ``file``.
    time_s : array of float
        Times [s], ≥ 0, non-decreasing.
    base_dir : str or Path, optional
        Folder a relative ``file`` is read from (the case's ``base_dir``).

    Returns
    -------
    ndarray
        The set point at ``time_s`` [rad/s].

    Raises
    ------
    InputError
        Bad times (``time_s``), a target that is not finite (``target_rad_s``), or a file
        that is unreadable, has a missing value, a gap or does not cover the times.
    """
    t = _times(time_s)
    target = number_argument(target_rad_s, "target_rad_s")
    if spec is None:
        return target * _ramp_fraction(t, 0.0, 1.0)
    kind = spec.kind
    if kind == "file":
        return _file_series(spec, t, base_dir)
    ramp = _ramp_fraction(t, spec.start, spec.ramp_time)
    if kind == "step":
        return target * (t >= spec.start)
    if kind == "ramp":
        return target * ramp
    if kind == "lag":
        after = np.maximum(t - spec.start, 0.0)
        return np.where(t >= spec.start, target * -np.expm1(-after / spec.time_constant), 0.0)
    if kind == "sine":
        phase = 2.0 * np.pi * spec.frequency * (t - spec.start)
        return target * ramp + np.where(t >= spec.start, spec.amplitude * np.sin(phase), 0.0)
    if kind == "noise":
        noise = band_limited_noise(t, spec.amplitude, spec.min_period, spec.max_period, spec.seed)
        return ramp * (target + noise)
    raise InputError(f"unknown set-point kind '{kind}'", where="setpoint.kind")


def _column(header: list[str] | None, column, name: str, where: str) -> int:
    if isinstance(column, int):
        width = len(header) if header is not None else None
        if column < 0 or (width is not None and column >= width):
            raise InputError(f"{name} {column} is not a column of the file", where=where)
        return column
    if header is None or column not in header:
        found = ", ".join(header) if header else "none (no header row)"
        raise InputError(f"{name} '{column}' is not in the header (columns: {found})", where=where)
    return header.index(column)


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def read_setpoint_file(spec, base_dir=None) -> tuple[np.ndarray, np.ndarray]:
    """The (time [s], speed [rad/s]) samples of a ``file`` set point, checked.

    Parameters
    ----------
    spec : drillwave.case.Setpoint
        A set point of kind ``file``.
    base_dir : str or Path, optional
        Folder a relative path is read from.

    Returns
    -------
    tuple of ndarray

    Raises
    ------
    InputError
        Naming the file and row: unreadable, a missing or non-numeric value, times that do
        not increase, a time step longer than ``max_gap``, fewer than two rows.
    """
    path = Path(spec.file)
    if not path.is_absolute() and base_dir is not None:
        path = Path(base_dir) / path
    name = str(spec.file)
    try:  # a regular file of bounded size, UTF-8 or with a byte-order mark
        text = read_text(path, what="set-point file", file=name)
    except InputError as exc:
        raise InputError(
            f"cannot read the set-point file ({exc.message})", file=name, where="setpoint.file"
        ) from None
    rows = [(i + 1, row) for i, row in enumerate(csv.reader(text.splitlines())) if row]
    if not rows:
        raise InputError("the set-point file is empty", file=name)
    header = None
    if not all(_is_number(cell) for cell in rows[0][1] if cell.strip()):
        header = [cell.strip() for cell in rows[0][1]]
        rows = rows[1:]
    it = _column(header, spec.time_column, "time_column", "setpoint.time_column")
    iv = _column(header, spec.speed_column, "speed_column", "setpoint.speed_column")
    factor = to_si(f"1 {spec.speed_unit}", "angular_velocity")
    times, speeds = [], []
    for number, row in rows:
        values = []
        for index, label in ((it, "time"), (iv, "speed")):
            cell = row[index].strip() if index < len(row) else ""
            if not cell or not _is_number(cell) or not math.isfinite(float(cell)):
                raise InputError(
                    f"missing or non-numeric {label} ('{cell}'): a set-point file may not have "
                    "gaps",
                    file=name,
                    where=f"row {number}",
                )
            values.append(float(cell))
        times.append(values[0])
        speeds.append(values[1] * factor)
    if len(times) < 2:
        raise InputError("the set-point file needs at least two rows of data", file=name)
    t = np.array(times)
    steps = np.diff(t)
    if np.any(steps <= 0):
        i = int(np.argmax(steps <= 0))
        raise InputError(
            f"times must increase: {t[i + 1]:g} s follows {t[i]:g} s",
            file=name,
            where=f"row {rows[i + 1][0]}",
        )
    if np.any(steps > spec.max_gap):
        i = int(np.argmax(steps > spec.max_gap))
        raise InputError(
            f"a gap of {steps[i]:g} s between {t[i]:g} s and {t[i + 1]:g} s, longer than "
            f"max_gap ({spec.max_gap:g} s): a set-point file may not have gaps",
            file=name,
            where=f"row {rows[i + 1][0]}",
        )
    return t, np.array(speeds)


def _file_series(spec, t: np.ndarray, base_dir) -> np.ndarray:
    times, speeds = read_setpoint_file(spec, base_dir)
    if times[0] > t[0] + _COVER_TOLERANCE_S or times[-1] < t[-1] - _COVER_TOLERANCE_S:
        raise InputError(
            f"the file covers {times[0]:g} s to {times[-1]:g} s, the run needs {t[0]:g} s to "
            f"{t[-1]:g} s (nothing is assumed outside it)",
            file=str(spec.file),
            where="setpoint.file",
        )
    return np.interp(t, times, speeds)
