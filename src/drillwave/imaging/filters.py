"""Filters for imaging records (Shor 2016 §6.4.1.3): matched filter, detrend, FIR derivative,
Gaussian input (eq. 6.14), zero-phase Butterworth and moving average.

Each is a thin, validated layer over :mod:`scipy.signal`, :mod:`scipy.ndimage` or
:mod:`scipy.fft`: time runs along ``axis`` (default the last), rates are ``fs_hz`` [Hz] as
:mod:`scipy.signal` spells ``fs``.
"""

from __future__ import annotations

import math

import numpy as np

from drillwave.errors import InputError

HALF_POWER_GAUSSIAN = math.sqrt(2.0 * math.log(2.0))
"""``σ·2πB`` for a Gaussian input whose amplitude falls to 1/2 at ``B`` (eq. 6.14) [-]."""


def _signal(values, name: str, axis: int = -1, min_samples: int = 2) -> np.ndarray:
    a = np.asarray(values, dtype=float)
    if a.ndim == 0:
        raise InputError("must be an array of samples, got a single number", parameter=name)
    try:
        n = a.shape[axis]
    except IndexError:
        raise InputError(
            f"has {a.ndim} dimension(s), so axis {axis} does not exist", parameter="axis"
        ) from None
    if n < min_samples:
        raise InputError(
            f"needs at least {min_samples} samples along axis {axis}, got {n}", parameter=name
        )
    if not np.all(np.isfinite(a)):
        raise InputError("contains NaN or inf; fill or cut those samples", parameter=name)
    return a


def _positive(value, name: str) -> float:
    v = float(value)
    if not (math.isfinite(v) and v > 0):
        raise InputError(f"must be a finite number > 0, got {value!r}", parameter=name)
    return v


def _count(value, name: str, minimum: int) -> int:
    if isinstance(value, bool) or int(value) != value or int(value) < minimum:
        raise InputError(f"must be a whole number >= {minimum}, got {value!r}", parameter=name)
    return int(value)


def matched_filter(signal, template, *, axis: int = -1) -> np.ndarray:
    """The output of the matched filter: ``signal`` correlated with ``template`` (Shor 2016
    §6.4.1.3), the optimal linear filter for a known pulse in white noise.

    ``y_f[k] = Σ_m template[m] · signal[k + m]`` for ``k = 0 … n-1`` (``signal`` is taken as
    zero after its end): the signal filtered with the time-reversed template, aligned so that
    a copy of the template starting at sample ``k`` gives the peak ``Σ template²`` at ``k``.

    Parameters
    ----------
    signal : array_like
        Samples, time along ``axis``.
    template : array_like, shape (m,)
        The pulse to look for (the input ``x(t)`` truncated to the pulse), ``m`` ≥ 1.
    axis : int
        Time axis of ``signal``.

    Returns
    -------
    numpy.ndarray
        Same shape as ``signal``.
    """
    from scipy.signal import fftconvolve

    y = _signal(signal, "signal", axis, 1)
    t = _signal(template, "template", -1, 1)
    if t.ndim != 1:
        raise InputError(f"must be one pulse (1-D), got shape {t.shape}", parameter="template")
    y = np.moveaxis(y, axis, -1)
    n = y.shape[-1]
    kernel = t[::-1].reshape((1,) * (y.ndim - 1) + (t.size,))
    full = fftconvolve(y, kernel, mode="full", axes=-1)
    out = full[..., t.size - 1 : t.size - 1 + n]
    return np.moveaxis(out, -1, axis)


def detrend(signal, *, kind: str = "linear", axis: int = -1) -> np.ndarray:
    """The signal less its mean (``kind="constant"``) or least-squares line (``"linear"``)
    (:func:`scipy.signal.detrend`; Shor 2016 Fig. 6.25b detrends the torque).

    Parameters
    ----------
    signal : array_like
        Samples, time along ``axis``.
    kind : {'linear', 'constant'}
        What to remove.
    axis : int
        Time axis.

    Returns
    -------
    numpy.ndarray
    """
    from scipy.signal import detrend as scipy_detrend

    if kind not in ("linear", "constant"):
        raise InputError(f"must be 'linear' or 'constant', got {kind!r}", parameter="kind")
    y = _signal(signal, "signal", axis, 2)
    return scipy_detrend(y, axis=axis, type=kind)


def fir_derivative(
    signal, fs_hz: float, *, window_length: int = 5, polyorder: int = 2, axis: int = -1
) -> np.ndarray:
    """The time derivative by a Savitzky–Golay FIR differentiator [unit/s]
    (:func:`scipy.signal.savgol_filter` with ``deriv=1``).

    Each sample's derivative is that of the least-squares polynomial of degree ``polyorder``
    through the ``window_length`` samples around it (the edges use the polynomial fitted to
    the first and last window), so the derivative of a polynomial of degree ≤ ``polyorder`` is
    exact. Used for ``dω/dt`` in the top-drive inertia correction (Shor 2016 eq. 6.10) and for
    the derivative of the speed in Fig. 6.26b.

    Parameters
    ----------
    signal : array_like
        Samples, time along ``axis``, at least ``window_length``.
    fs_hz : float
        Sampling rate [Hz], > 0.
    window_length : int
        Odd number of taps, > ``polyorder``.
    polyorder : int
        Degree of the local polynomial, ≥ 1.
    axis : int
        Time axis.

    Returns
    -------
    numpy.ndarray
        Same shape as ``signal``, in its unit per second.
    """
    from scipy.signal import savgol_filter

    fs = _positive(fs_hz, "fs_hz")
    n_taps = _count(window_length, "window_length", 3)
    if n_taps % 2 == 0:
        raise InputError(f"must be odd, got {window_length}", parameter="window_length")
    order = _count(polyorder, "polyorder", 1)
    if order >= n_taps:
        raise InputError(
            f"must be smaller than window_length ({n_taps}), got {polyorder}",
            parameter="polyorder",
        )
    y = _signal(signal, "signal", axis, n_taps)
    return savgol_filter(y, n_taps, order, deriv=1, delta=1.0 / fs, axis=axis, mode="interp")


def gaussian_sigma_s(bandwidth_hz: float) -> float:
    """The width σ [s] of the Gaussian input whose spectrum (eq. 6.14) falls to half its
    zero-frequency value at ``bandwidth_hz``: ``σ = √(2 ln 2) / (2π B)``.

    Parameters
    ----------
    bandwidth_hz : float
        ``B`` [Hz], > 0.

    Returns
    -------
    float
    """
    return HALF_POWER_GAUSSIAN / (2.0 * math.pi * _positive(bandwidth_hz, "bandwidth_hz"))


def gaussian_input(frequency_hz, sigma_s: float) -> np.ndarray:
    """The spectrum of a smooth Gaussian input of width σ, ``X_f = exp(-½ (σ ω)²)``
    (Shor 2016 eq. 6.14), ω = 2π f.

    It is the Fourier transform of the unit-area pulse ``exp(-t²/(2σ²)) / (σ √(2π))``:
    multiplying a transfer function by it simulates the response to that pulse.

    Parameters
    ----------
    frequency_hz : array_like
        Frequencies [Hz].
    sigma_s : float
        σ [s], > 0 (:func:`gaussian_sigma_s` for a given bandwidth).

    Returns
    -------
    numpy.ndarray
        ``X_f`` [-], shaped as ``frequency_hz``.
    """
    sigma = _positive(sigma_s, "sigma_s")
    omega = 2.0 * math.pi * np.asarray(frequency_hz, dtype=float)
    return np.exp(-0.5 * (sigma * omega) ** 2)


def gaussian_filter(signal, fs_hz: float, bandwidth_hz: float, *, axis: int = -1) -> np.ndarray:
    """``signal`` post-filtered with the Gaussian input of eq. 6.14 (zero phase).

    The signal is zero-padded by at least 16σ (its ends do not wrap onto each other), transformed,
    multiplied by ``exp(-½(σω)²)`` with σ from :func:`gaussian_sigma_s` and transformed back.

    Parameters
    ----------
    signal : array_like
        Samples, time along ``axis``.
    fs_hz : float
        Sampling rate [Hz], > 0.
    bandwidth_hz : float
        Frequency [Hz] at which the filter's gain is 1/2, > 0.
    axis : int
        Time axis.

    Returns
    -------
    numpy.ndarray
        Same shape as ``signal``.
    """
    from scipy import fft

    fs = _positive(fs_hz, "fs_hz")
    sigma = gaussian_sigma_s(bandwidth_hz)
    y = np.moveaxis(_signal(signal, "signal", axis, 1), axis, -1)
    n = y.shape[-1]
    pad = int(math.ceil(8.0 * sigma * fs)) + 1
    n_fft = fft.next_fast_len(n + 2 * pad, real=True)  # >= 16σ of zeros
    spectrum = fft.rfft(y, n_fft, axis=-1) * gaussian_input(fft.rfftfreq(n_fft, 1.0 / fs), sigma)
    # what spreads before sample 0 wraps past n + pad, what spreads after the end stays
    # before it: the first n samples are the linear (unwrapped) convolution
    out = fft.irfft(spectrum, n_fft, axis=-1)[..., :n]
    return np.moveaxis(out, -1, axis)


def butterworth(
    signal,
    fs_hz: float,
    cutoff_hz,
    *,
    order: int = 2,
    btype: str = "lowpass",
    axis: int = -1,
) -> np.ndarray:
    """``signal`` filtered forward and backward with a Butterworth filter: zero phase
    (:func:`scipy.signal.butter` as second-order sections, :func:`scipy.signal.sosfiltfilt`).

    The two passes square the gain: ``|H|²``, 1/2 (−6 dB) at the cutoff (Shor 2016 Fig. 6.9
    shows the single pass).

    Parameters
    ----------
    signal : array_like
        Samples, time along ``axis``.
    fs_hz : float
        Sampling rate [Hz], > 0.
    cutoff_hz : float or (float, float)
        Cutoff [Hz], below ``fs_hz/2``; two for ``bandpass`` and ``bandstop``.
    order : int
        Order of the single pass, ≥ 1.
    btype : {'lowpass', 'highpass', 'bandpass', 'bandstop'}
        Kind of filter.
    axis : int
        Time axis.

    Returns
    -------
    numpy.ndarray
        Same shape as ``signal``.
    """
    from scipy.signal import butter, sosfiltfilt

    fs = _positive(fs_hz, "fs_hz")
    n_order = _count(order, "order", 1)
    kinds = ("lowpass", "highpass", "bandpass", "bandstop")
    if btype not in kinds:
        raise InputError(f"must be one of {', '.join(kinds)}, got {btype!r}", parameter="btype")
    cut = np.atleast_1d(np.asarray(cutoff_hz, dtype=float))
    wanted = 2 if btype in ("bandpass", "bandstop") else 1
    if cut.size != wanted or not np.all((cut > 0) & (cut < fs / 2)):
        raise InputError(
            f"a {btype} needs {wanted} frequency(ies) between 0 and fs_hz/2 = {fs / 2:g} Hz, "
            f"got {cutoff_hz!r}",
            parameter="cutoff_hz",
        )
    if wanted == 2 and not cut[0] < cut[1]:
        raise InputError(f"must be increasing, got {cutoff_hz!r}", parameter="cutoff_hz")
    sos = butter(n_order, cut if wanted == 2 else cut[0], btype=btype, output="sos", fs=fs)
    y = _signal(signal, "signal", axis, 2)
    return sosfiltfilt(sos, y, axis=axis)


def moving_average(signal, window: int, *, axis: int = -1) -> np.ndarray:
    """The centred moving average over ``window`` samples (:func:`scipy.ndimage.
    uniform_filter1d`; the ends repeat the edge sample).

    Parameters
    ----------
    signal : array_like
        Samples, time along ``axis``.
    window : int
        Number of samples averaged, ≥ 1 (odd keeps it centred exactly).
    axis : int
        Time axis.

    Returns
    -------
    numpy.ndarray
        Same shape as ``signal``.
    """
    from scipy.ndimage import uniform_filter1d

    size = _count(window, "window", 1)
    y = _signal(signal, "signal", axis, 1)
    return uniform_filter1d(y, size, axis=axis, mode="nearest")
