"""Images of the string from a record: two-way time mapped to one-way distance (Shor 2016
§6.4.1), one function per method, each ``record -> ReflectionImage`` (unpacks as
``distance_m, image``; :meth:`ReflectionImage.reflectors` picks its features).

- :func:`map_image`: direct time–space mapping of the (matched-filtered) output (§6.4.1.2,
  §6.4.1.3);
- :func:`transfer_image`: the impulse response from the H1 transfer function (§6.4.2,
  §6.5.2.1);
- :func:`deconvolution_image`: the impulse response by Tikhonov-regularised deconvolution;
- :func:`xcorr_image`: the pre-whitened cross-correlation (§6.5.2.2);
- flexural waves: :func:`drillwave.imaging.dispersion.flexural_image`.

A wave from the sensor to a reflector at ``d`` and back takes ``2d/c``: the image at lag τ
lies at ``d = c τ / 2``. The sensor's own response (the direct term) sits at ``d = 0``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from drillwave.errors import InputError
from drillwave.imaging.correlation import DEFAULT_AR_ORDER, cross_correlation
from drillwave.imaging.estimation import (
    _positive,
    _record,
    impulse_response,
    transfer_function_h1,
)
from drillwave.imaging.picking import Reflectors, pick_reflectors, resolution_limit
from drillwave.imaging.record import Record

PULSE_THRESHOLD = 0.05
"""A matched filter's template is the input where ``|x|`` is above this share of its peak
(from the first such sample to the last) [-]."""

PULSE_EDGE = 2
"""Samples just before a pulse left out of the output's rest level (:func:`after_pulse`)."""


def _speed(value) -> float:
    try:
        c = float(value)
    except (TypeError, ValueError):
        c = float("nan")
    if not (math.isfinite(c) and c > 0):
        raise InputError(f"must be a wave speed > 0 m/s, got {value!r}", parameter="wave_speed_m_s")
    return c


def time_space_map(lag_s, response, wave_speed_m_s: float, *, two_way: bool = True):
    """Rescale a response's time axis to distance (Shor 2016 §6.4.1.2): ``d = c τ / 2`` for
    a two-way (reflected) travel, ``d = c τ`` for a one-way one; negative lags are dropped.

    Parameters
    ----------
    lag_s : array_like, shape (n,)
        Lags (or times after the excitation) [s].
    response : array_like, shape (n,)
        The response on them.
    wave_speed_m_s : float
        c [m/s], > 0.
    two_way : bool
        Whether the sensor sees the reflection at the excitation's end (the usual case).

    Returns
    -------
    distance_m, image : numpy.ndarray
        One-way distance from the sensor [m] and the response there.
    """
    c = _speed(wave_speed_m_s)
    lag = np.asarray(lag_s, dtype=float)
    r = np.asarray(response)
    if lag.ndim != 1 or lag.shape != r.shape:
        raise InputError(
            f"lag_s and response must be 1-D of one length, got {lag.shape} and {r.shape}",
            parameter="response",
        )
    keep = lag >= -1e-12 * max(1.0, float(np.max(np.abs(lag), initial=0.0)))
    factor = c / 2.0 if two_way else c
    return np.abs(lag[keep]) * factor, r[keep]


@dataclass(frozen=True)
class ReflectionImage:
    """An image of the string along one-way distance; unpacks as ``distance_m, image``.

    Attributes
    ----------
    distance_m : numpy.ndarray, shape (n,)
        One-way distance from the sensor [m], from 0 in steps of ``c/(2 fs)``.
    image : numpy.ndarray, shape (n,)
        The method's response there: an impulse response [output unit / input unit] for
        ``transfer`` and ``deconvolution``, a correlation coefficient [-] for ``xcorr``, the
        matched-filtered output for ``map``, a dispersion-compensated amplitude for
        ``flexural``.
    method : str
        ``'map'``, ``'transfer'``, ``'deconvolution'``, ``'xcorr'`` or ``'flexural'``.
    wave_speed_m_s : float
        c used [m/s] (the group speed at the top of the band for ``flexural``).
    fs_hz : float
        Sampling rate of the record [Hz].
    bandwidth_hz : float or None
        Bandwidth of the image's Gaussian taper [Hz] (None: the record's own).
    resolution_m : float
        ``max(2 c Δt, c/(2B))`` [m] (:func:`~drillwave.imaging.picking.resolution_limit`).
    envelope : bool
        Whether its reflectors are peaks of the envelope (band-pass images) rather than of
        ``|image|``.
    """

    distance_m: np.ndarray
    image: np.ndarray
    method: str
    wave_speed_m_s: float
    fs_hz: float
    bandwidth_hz: float | None
    resolution_m: float
    envelope: bool = False

    def __iter__(self):
        """``distance_m`` then ``image``."""
        return iter((self.distance_m, self.image))

    def reflectors(self, **options) -> Reflectors:
        """Its reflectors by :func:`~drillwave.imaging.picking.pick_reflectors` with its
        resolution and envelope choice.

        Parameters
        ----------
        **options
            ``min_distance_m``, ``max_distance_m``, ``min_relative_height`` of
            :func:`~drillwave.imaging.picking.pick_reflectors`.

        Returns
        -------
        Reflectors
        """
        return pick_reflectors(
            self.distance_m,
            self.image,
            resolution_m=self.resolution_m,
            envelope=self.envelope,
            **options,
        )


def _image(lag_s, response, c, rec_fs, band, method, envelope=False) -> ReflectionImage:
    d, img = time_space_map(lag_s, response, c)
    return ReflectionImage(
        distance_m=d,
        image=np.asarray(img, dtype=float),
        method=method,
        wave_speed_m_s=c,
        fs_hz=rec_fs,
        bandwidth_hz=band,
        resolution_m=resolution_limit(c, rec_fs, band),
        envelope=envelope,
    )


def pulse_template(signal, threshold: float = PULSE_THRESHOLD) -> tuple[int, np.ndarray]:
    """The input truncated to its pulse (Shor 2016 §6.4.1.3 step 1): from the first to the
    last sample where ``|x − x̃|`` reaches ``threshold`` of its peak, less ``x̃`` (``x̃`` the
    median, the rest level of a record that is mostly rest).

    Parameters
    ----------
    signal : array_like, shape (n,)
        The input.
    threshold : float
        Share of the peak, in (0, 1).

    Returns
    -------
    start, template : int, numpy.ndarray
        The pulse's first sample and the pulse.
    """
    x = np.asarray(signal, dtype=float)
    level = float(threshold)
    if not 0 < level < 1:
        raise InputError(f"must be in (0, 1), got {threshold!r}", parameter="threshold")
    a = np.abs(x - np.median(x))
    if not a.max() > 0:
        raise InputError("the input is constant: there is no pulse", parameter="signal")
    big = np.flatnonzero(a >= level * a.max())
    return int(big[0]), x[big[0] : big[-1] + 1] - np.median(x)


def after_pulse(output, start: int) -> np.ndarray:
    """The output from the pulse's first sample on, less its rest level before the pulse:
    the mean of the samples before ``start`` except the last :data:`PULSE_EDGE` (a sampled
    pulse's edge may touch them); nothing is subtracted when no sample is left.

    Parameters
    ----------
    output : array_like, shape (n,)
        The response.
    start : int
        The pulse's first sample (:func:`pulse_template`).

    Returns
    -------
    numpy.ndarray, shape (n - start,)
    """
    y = np.asarray(output, dtype=float)
    rest = y[: max(start - PULSE_EDGE, 0)]
    return y[start:] - (float(np.mean(rest)) if rest.size else 0.0)


def map_image(
    record: Record,
    *,
    wave_speed_m_s: float,
    matched: bool = True,
    differentiate: bool = False,
    detrend: bool = False,
    bandwidth_hz: float | None = None,
    max_lag_s: float | None = None,
    pulse_threshold: float = PULSE_THRESHOLD,
    envelope: bool = False,
) -> ReflectionImage:
    """Direct time–space map (Shor 2016 §6.4.1.2–6.4.1.3, Fig. 6.14, 6.25, 6.26).

    The output after the input pulse starts, optionally detrended (linear) and
    differentiated (both signals, FIR derivative: a speed ramp becomes a pulse, Fig. 6.26b),
    matched-filtered with the input's pulse (:func:`pulse_template`,
    :func:`~drillwave.imaging.filters.matched_filter`), post-filtered with the Gaussian
    input of ``bandwidth_hz`` (eq. 6.14), then mapped to distance. Lag zero is the pulse's
    first sample.

    Parameters
    ----------
    record : Record
        A pulse (hammer blow, speed step) and the response.
    wave_speed_m_s : float
        c [m/s], > 0.
    matched : bool
        Matched-filter the output with the input's pulse.
    differentiate : bool
        Differentiate both signals first.
    detrend : bool
        Remove the least-squares line from both signals first.
    bandwidth_hz : float, optional
        Gaussian post-filter's half-amplitude frequency [Hz]; none by default.
    max_lag_s : float, optional
        Longest lag mapped [s]; default to the record's end.
    pulse_threshold : float
        Of :func:`pulse_template`.
    envelope : bool
        Whether its reflectors are picked on the envelope: for a band-pass response, such as
        an acceleration to a force pulse (each echo is then a derivative-shaped wavelet
        whose zero crossing, not its lobes, marks the reflector).

    Returns
    -------
    ReflectionImage
    """
    from drillwave.imaging import filters

    rec = _record(record)
    c = _speed(wave_speed_m_s)
    x, y = rec.input, rec.output
    if detrend:
        x, y = filters.detrend(x), filters.detrend(y)
    if differentiate:
        x = filters.fir_derivative(x, rec.fs_hz)
        y = filters.fir_derivative(y, rec.fs_hz)
    start, template = pulse_template(x, pulse_threshold)
    y = after_pulse(y, start)
    if matched:
        y = filters.matched_filter(y, template)
    if bandwidth_hz is not None:
        y = filters.gaussian_filter(y, rec.fs_hz, bandwidth_hz)
    n = y.size
    if max_lag_s is not None:
        n = min(n, int(round(_positive(max_lag_s, "max_lag_s") * rec.fs_hz)) + 1)
        if n < 3:
            raise InputError(
                f"must span at least 2 samples ({2 / rec.fs_hz:g} s), got {max_lag_s!r} s",
                parameter="max_lag_s",
            )
    band = None if bandwidth_hz is None else float(bandwidth_hz)
    return _image(np.arange(n) / rec.fs_hz, y[:n], c, rec.fs_hz, band, "map", bool(envelope))


def transfer_image(
    record: Record,
    *,
    wave_speed_m_s: float,
    bandwidth_hz: float | None = None,
    nperseg: int | None = None,
    max_lag_s: float | None = None,
    window: str = "hann",
    overlap: float = 0.5,
) -> ReflectionImage:
    """The impulse response from the H1 transfer function, tapered by the Gaussian input of
    the usable bandwidth, mapped to distance (Shor 2016 §6.5.2.1, Fig. 6.20–6.22).

    Parameters
    ----------
    record : Record
        Input and output (a white-noise injection and the torque).
    wave_speed_m_s : float
        c [m/s], > 0.
    bandwidth_hz : float, optional
        Taper's half-amplitude frequency [Hz]; default the estimate's usable bandwidth
        (:meth:`~drillwave.imaging.estimation.TransferEstimate.usable_bandwidth_hz`).
    nperseg : int, optional
        Welch segment length (:func:`~drillwave.imaging.estimation.transfer_function_h1`);
        it must exceed the string's response time for an unbiased image.
    max_lag_s : float, optional
        Longest lag [s], below ``nperseg/fs``; default half of it.
    window, overlap
        Welch window and overlap.

    Returns
    -------
    ReflectionImage
    """
    rec = _record(record)
    c = _speed(wave_speed_m_s)
    est = transfer_function_h1(rec, nperseg=nperseg, window=window, overlap=overlap)
    ir = impulse_response(est, bandwidth_hz=bandwidth_hz, max_lag_s=max_lag_s)
    return _image(ir.lag_s, ir.response, c, rec.fs_hz, ir.bandwidth_hz, "transfer")


def deconvolution_image(
    record: Record,
    *,
    wave_speed_m_s: float,
    bandwidth_hz: float | None = None,
    max_lag_s: float | None = None,
    regularisation="gcv",
    at_rest: bool = False,
) -> ReflectionImage:
    """The impulse response by Tikhonov-regularised deconvolution
    (:func:`~drillwave.imaging.estimation.impulse_response`), mapped to distance.

    Parameters
    ----------
    record : Record
        Input and output.
    wave_speed_m_s : float
        c [m/s], > 0.
    bandwidth_hz : float, optional
        Gaussian post-filter [Hz]; none by default.
    max_lag_s : float, optional
        Longest lag [s] (its default and limit in
        :func:`~drillwave.imaging.estimation.impulse_response`).
    regularisation : {'gcv', 'lcurve'} or float
        Choice of the Tikhonov parameter.
    at_rest : bool
        Whether the system was at rest before the record (a start-up).

    Returns
    -------
    ReflectionImage
    """
    rec = _record(record)
    c = _speed(wave_speed_m_s)
    ir = impulse_response(
        rec,
        method="deconvolution",
        bandwidth_hz=bandwidth_hz,
        max_lag_s=max_lag_s,
        regularisation=regularisation,
        at_rest=at_rest,
    )
    return _image(ir.lag_s, ir.response, c, rec.fs_hz, ir.bandwidth_hz, "deconvolution")


def xcorr_image(
    record: Record,
    *,
    wave_speed_m_s: float,
    bandwidth_hz: float | None = None,
    prewhiten: bool = True,
    order: int = DEFAULT_AR_ORDER,
    max_lag_s: float | None = None,
) -> ReflectionImage:
    """The pre-whitened cross-correlation of input and output
    (:func:`~drillwave.imaging.correlation.cross_correlation`) at lags ≥ 0, post-filtered by
    the Gaussian input of ``bandwidth_hz``, mapped to distance (Shor 2016 §6.5.2.2).

    Parameters
    ----------
    record : Record
        Input and output.
    wave_speed_m_s : float
        c [m/s], > 0.
    bandwidth_hz : float, optional
        Gaussian post-filter's half-amplitude frequency [Hz]; default the usable bandwidth
        of the record's H1 coherence (whitening lifts the bands the input hardly excited,
        and their noise with them).
    prewhiten : bool
        Whiten by the input's AR model.
    order : int
        Its order.
    max_lag_s : float, optional
        Longest lag [s]; default a quarter of the record.

    Returns
    -------
    ReflectionImage
    """
    from drillwave.imaging.filters import gaussian_filter

    rec = _record(record)
    c = _speed(wave_speed_m_s)
    corr = cross_correlation(rec, prewhiten=prewhiten, max_lag_s=max_lag_s, order=order)
    band = bandwidth_hz
    if band is None:
        band = transfer_function_h1(rec).usable_bandwidth_hz()
    smooth = gaussian_filter(corr.correlation, rec.fs_hz, band)
    return _image(corr.lag_s, smooth, c, rec.fs_hz, float(band), "xcorr")
