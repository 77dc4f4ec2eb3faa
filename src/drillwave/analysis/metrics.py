"""Stick-slip metrics of a simulated (or measured) run, over a window the user names.

Each metric is a pure function of sampled arrays, with time on the last axis:

- :func:`stick_slip_index`: ``(max − min) / (2 mean)`` of the bit speed, the usual severity
  measure of torsional stick-slip (0 for steady rotation, 1 when the bit stops once per cycle
  and peaks at twice the mean);
- :func:`stuck_fraction`: the share of samples with ``|ω_bit|`` below a threshold (1 rpm);
- :func:`dominant_frequency_hz`: the frequency of the strongest line of the bit-speed
  spectrum (mean removed, Hann window, parabolic interpolation between bins);
- :func:`decay_time_s`: the time constant of the envelope of the oscillation about its mean,
  ``None`` when the oscillation does not decay;
- :func:`rms_above_hz`: the RMS of a signal's content above a frequency (by Parseval over the
  FFT bins above it), the >1 Hz VFD-torque noise of Shor (2016) §5.7.3.2.

:func:`window_mask` turns a window ``(start, end)`` [s] — default the last quarter of the run —
into a boolean mask, and :func:`stick_slip_metrics` gathers all of them in one
:class:`StickSlipMetrics`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drillwave.errors import InputError

RPM = 2.0 * np.pi / 60.0
"""One revolution per minute [rad/s]."""

STUCK_SPEED_RAD_S = 1.0 * RPM
"""Below this bit speed [rad/s] a sample counts as stuck (1 rpm)."""

NOISE_CUTOFF_HZ = 1.0
"""The VFD-torque noise is its RMS content above this frequency [Hz] (Shor 2016 §5.7.3.2)."""


def _series(values, name: str) -> np.ndarray:
    array = np.asarray(values, dtype=float)
    if array.ndim < 1 or array.shape[-1] < 2:
        raise InputError(
            f"{name} needs at least 2 samples, got shape {array.shape}", parameter=name
        )
    if not np.all(np.isfinite(array)):
        raise InputError(f"{name} has non-finite samples", parameter=name)
    return array


def _sample_rate(time_s: np.ndarray) -> float:
    steps = np.diff(time_s)
    if steps.size == 0 or np.any(steps <= 0):
        raise InputError("time_s must increase strictly", parameter="time_s")
    step = float(np.mean(steps))
    if np.max(np.abs(steps - step)) > 1e-6 * step + 1e-12:
        raise InputError("time_s must be evenly sampled", parameter="time_s")
    return 1.0 / step


def window_mask(time_s, window_s: tuple[float, float] | None = None) -> np.ndarray:
    """The samples inside ``window_s = (start, end)`` [s]; default the last quarter of the run.

    Parameters
    ----------
    time_s : array_like
        Sample times [s], increasing.
    window_s : tuple of float, optional
        ``(start, end)`` [s]; ``end`` may be ``None`` for the end of the run. Default: the last
        quarter, ``(t_end − (t_end − t_0)/4, t_end)``.

    Returns
    -------
    numpy.ndarray of bool
        True for the samples in the window (at least 2).
    """
    time_s = _series(time_s, "time_s")
    t0, t1 = float(time_s[0]), float(time_s[-1])
    if window_s is None:
        start, end = t1 - 0.25 * (t1 - t0), t1
    else:
        try:
            start, end = window_s
            end = t1 if end is None else float(end)
            start = float(start)
        except (TypeError, ValueError):
            raise InputError(
                f"the window must be (start, end) in seconds, got {window_s!r}",
                parameter="window_s",
            ) from None
        if not (np.isfinite(start) and np.isfinite(end)) or end <= start:
            raise InputError(
                f"the window must have start < end, got ({start:g}, {end:g}) s",
                parameter="window_s",
            )
        if start < t0 - 1e-9 or end > t1 + 1e-9:
            raise InputError(
                f"the window ({start:g}, {end:g}) s is outside the run ({t0:g} to {t1:g} s)",
                parameter="window_s",
            )
    mask = (time_s >= start - 1e-12) & (time_s <= end + 1e-12)
    if np.count_nonzero(mask) < 2:
        raise InputError(
            f"the window ({start:g}, {end:g}) s holds fewer than 2 samples", parameter="window_s"
        )
    return mask


def stick_slip_index(bit_speed_rad_s) -> float:
    """``(max − min) / (2 mean)`` of the bit speed [-].

    Parameters
    ----------
    bit_speed_rad_s : array_like
        Bit speed samples over the window [rad/s].

    Returns
    -------
    float
        The index; ``inf`` when the mean speed is zero or negative (a bit stuck for the whole
        window included), 0 for a constant positive speed.
    """
    speed = _series(bit_speed_rad_s, "bit_speed_rad_s")
    spread = float(np.max(speed) - np.min(speed))
    mean = float(np.mean(speed))
    if mean <= 0.0:  # stuck throughout, or turning backwards on average: the worst case
        return float("inf")
    return spread / (2.0 * mean)


def stuck_fraction(bit_speed_rad_s, threshold_rad_s: float = STUCK_SPEED_RAD_S) -> float:
    """The share of samples with ``|ω_bit| < threshold`` [-].

    Parameters
    ----------
    bit_speed_rad_s : array_like
        Bit speed samples [rad/s].
    threshold_rad_s : float
        Speed below which a sample is stuck [rad/s] (default 1 rpm).

    Returns
    -------
    float
        Between 0 and 1.
    """
    speed = _series(bit_speed_rad_s, "bit_speed_rad_s")
    if not threshold_rad_s > 0:
        raise InputError(
            f"threshold must be > 0 rad/s, got {threshold_rad_s!r}", parameter="threshold"
        )
    return float(np.mean(np.abs(speed) < threshold_rad_s))


def dominant_frequency_hz(time_s, signal) -> float | None:
    """The frequency of the strongest spectral line of ``signal`` (mean removed) [Hz].

    A Hann window limits leakage; the peak is refined by a parabola through the log magnitudes
    of the three bins around it (exact for a Gaussian line, within a few percent of a bin for a
    Hann-windowed sine).

    Parameters
    ----------
    time_s : array_like
        Evenly spaced sample times [s].
    signal : array_like
        Samples at those times.

    Returns
    -------
    float or None
        The frequency [Hz]; ``None`` for a constant signal.
    """
    time_s = _series(time_s, "time_s")
    signal = _series(signal, "signal")
    fs = _sample_rate(time_s)
    x = signal - np.mean(signal)
    if not np.any(np.abs(x) > 1e-12 * max(1.0, float(np.max(np.abs(signal))))):
        return None
    spectrum = np.abs(np.fft.rfft(x * np.hanning(x.size)))
    spectrum[0] = 0.0
    k = int(np.argmax(spectrum))
    shift = 0.0
    if 0 < k < spectrum.size - 1 and np.all(spectrum[k - 1 : k + 2] > 0):
        left, mid, right = np.log(spectrum[k - 1 : k + 2])
        denominator = left - 2.0 * mid + right
        if denominator < 0:
            shift = 0.5 * (left - right) / denominator
    return float((k + shift) * fs / x.size)


def _peaks(x: np.ndarray) -> np.ndarray:
    """Indices of the local maxima of ``x`` (strictly above the left neighbour, not below the
    right one)."""
    return np.flatnonzero((x[1:-1] > x[:-2]) & (x[1:-1] >= x[2:])) + 1


def decay_time_s(time_s, signal) -> float | None:
    """The time constant of the decaying envelope of ``signal`` about its final level [s].

    The envelope is the successive peaks of ``|signal − final|``, the final level being the mean
    of the last tenth of the samples; a straight line fitted to the logarithm of the peaks gives
    ``envelope ∝ exp(−t/τ)``.

    Parameters
    ----------
    time_s : array_like
        Sample times [s].
    signal : array_like
        Samples at those times.

    Returns
    -------
    float or None
        ``τ`` [s]; ``None`` when the envelope does not decay (sustained or growing oscillation,
        or an envelope that loses less than a fifth over the samples) or there are fewer than
        three peaks above the noise.
    """
    time_s = _series(time_s, "time_s")
    signal = _series(signal, "signal")
    tail = max(2, signal.size // 10)
    deviation = np.abs(signal - np.mean(signal[-tail:]))
    peaks = _peaks(deviation)
    if peaks.size < 3:
        return None
    heights = deviation[peaks]
    keep = heights > 1e-3 * float(np.max(heights))
    if np.count_nonzero(keep) < 3:
        return None
    slope = np.polyfit(time_s[peaks][keep], np.log(heights[keep]), 1)[0]
    # A sustained oscillation (steady stick-slip) fits a slope within the scatter of its peaks:
    # count as decaying only an envelope that loses at least a fifth over the samples.
    span = float(time_s[peaks][keep][-1] - time_s[peaks][keep][0])
    if slope >= 0 or np.exp(slope * span) > 0.8:
        return None
    return float(-1.0 / slope)


def rms_above_hz(time_s, signal, cutoff_hz: float = NOISE_CUTOFF_HZ) -> float:
    """RMS of the content of ``signal`` above ``cutoff_hz``, by Parseval over the FFT bins.

    Parameters
    ----------
    time_s : array_like
        Evenly spaced sample times [s].
    signal : array_like
        Samples at those times (a torque [N·m] for the VFD noise).
    cutoff_hz : float
        Bins strictly above this frequency count [Hz] (default 1 Hz).

    Returns
    -------
    float
        The RMS, in the unit of ``signal``.
    """
    time_s = _series(time_s, "time_s")
    signal = _series(signal, "signal")
    if not cutoff_hz >= 0:
        raise InputError(f"cutoff must be >= 0 Hz, got {cutoff_hz!r}", parameter="cutoff_hz")
    fs = _sample_rate(time_s)
    n = signal.size
    coefficients = np.fft.rfft(signal)
    frequencies = np.fft.rfftfreq(n, 1.0 / fs)
    weights = np.full(frequencies.size, 2.0)
    weights[0] = 1.0
    if n % 2 == 0:
        weights[-1] = 1.0
    above = frequencies > cutoff_hz
    power = np.sum(weights[above] * np.abs(coefficients[above]) ** 2) / n**2
    return float(np.sqrt(power))


@dataclass(frozen=True)
class StickSlipMetrics:
    """The metrics of one run over one window (SI).

    Attributes
    ----------
    window_s : tuple of float
        The window ``(start, end)`` [s] the metrics were taken over.
    stick_slip_index : float
        ``(max − min)/(2 mean)`` of the bit speed [-].
    stuck_fraction : float
        Share of samples with ``|ω_bit| < 1 rpm`` [-].
    dominant_frequency_hz : float or None
        Strongest line of the bit-speed spectrum [Hz].
    decay_time_s : float or None
        Envelope time constant of the bit-speed oscillation [s]; None if it does not decay.
    vfd_torque_rms_above_1hz_nm : float or None
        RMS of the VFD torque above 1 Hz [N·m]; None without a top drive.
    """

    window_s: tuple[float, float]
    stick_slip_index: float
    stuck_fraction: float
    dominant_frequency_hz: float | None
    decay_time_s: float | None
    vfd_torque_rms_above_1hz_nm: float | None

    def to_json(self) -> dict:
        """The metrics as plain values (``inf`` index as None)."""
        index = self.stick_slip_index
        return {
            "window_s": [float(self.window_s[0]), float(self.window_s[1])],
            "stick_slip_index": None if not np.isfinite(index) else float(index),
            "stuck_fraction": float(self.stuck_fraction),
            "dominant_frequency_hz": self.dominant_frequency_hz,
            "decay_time_s": self.decay_time_s,
            "vfd_torque_rms_above_1hz_nm": self.vfd_torque_rms_above_1hz_nm,
        }


def stick_slip_metrics(
    time_s, bit_speed_rad_s, vfd_torque_nm=None, window_s: tuple[float, float] | None = None
) -> StickSlipMetrics:
    """All the stick-slip metrics of a run over ``window_s`` (default the last quarter).

    Parameters
    ----------
    time_s : array_like
        Evenly spaced sample times [s].
    bit_speed_rad_s : array_like
        Bit speed [rad/s] at those times.
    vfd_torque_nm : array_like, optional
        Motor torque after the VFD [N·m]; None for a run without a top drive.
    window_s : tuple of float, optional
        ``(start, end)`` [s]; default the last quarter.

    Returns
    -------
    StickSlipMetrics
    """
    time_s = _series(time_s, "time_s")
    speed = _series(bit_speed_rad_s, "bit_speed_rad_s")
    if speed.shape != time_s.shape:
        raise InputError(
            f"bit_speed_rad_s has {speed.shape} samples, time_s {time_s.shape}",
            parameter="bit_speed_rad_s",
        )
    mask = window_mask(time_s, window_s)
    t, w = time_s[mask], speed[mask]
    noise = None
    if vfd_torque_nm is not None:
        torque = _series(vfd_torque_nm, "vfd_torque_nm")
        if torque.shape != time_s.shape:
            raise InputError(
                f"vfd_torque_nm has {torque.shape} samples, time_s {time_s.shape}",
                "vfd_torque_nm",
            )
        noise = rms_above_hz(t, torque[mask])
    return StickSlipMetrics(
        window_s=(float(t[0]), float(t[-1])),
        stick_slip_index=stick_slip_index(w),
        stuck_fraction=stuck_fraction(w),
        dominant_frequency_hz=dominant_frequency_hz(t, w),
        decay_time_s=decay_time_s(t, w),
        vfd_torque_rms_above_1hz_nm=noise,
    )
