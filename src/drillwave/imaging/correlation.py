"""The pre-whitened cross-correlation of a record's input and output (Shor 2016 §6.5.2.2).

The correlation of a coloured input with the output smears every reflection over the
input's correlation time; whitening both signals with the input's AR prediction-error filter
(Yule–Walker) leaves the correlation proportional to the impulse response.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from drillwave.errors import InputError
from drillwave.imaging.estimation import _correlate_lags, _lag_count, _record
from drillwave.imaging.record import Record

DEFAULT_AR_ORDER = 32
"""Order of the Yule–Walker whitening filter of :func:`cross_correlation`."""


@dataclass(frozen=True)
class Correlation:
    """A normalised cross-correlation of input and output; unpacks as ``lag_s,
    correlation``.

    Attributes
    ----------
    lag_s : numpy.ndarray, shape (2K+1,)
        Lags [s], −K/fs … K/fs; a positive lag is the output after the input.
    correlation : numpy.ndarray, shape (2K+1,)
        ``Σ x_w[n] y_w[n+k] / √(Σx_w² Σy_w²)`` [-], ``x_w``, ``y_w`` the (whitened) signals.
    fs_hz : float
        Sampling rate [Hz].
    prewhitened : bool
        Whether the Yule–Walker whitening filter was applied.
    order : int
        Its order (0 when not whitened).
    """

    lag_s: np.ndarray
    correlation: np.ndarray
    fs_hz: float
    prewhitened: bool
    order: int

    def __iter__(self):
        """``lag_s`` then ``correlation``."""
        return iter((self.lag_s, self.correlation))


def whitening_filter(signal, order: int = DEFAULT_AR_ORDER) -> np.ndarray:
    """The FIR prediction-error filter ``[1, −a₁, …, −a_p]`` of the AR(p) model of
    ``signal`` fitted by the Yule–Walker equations (:func:`scipy.linalg.solve_toeplitz` on
    the biased autocorrelation of the de-meaned signal).

    Filtering the signal with it leaves the model's white innovation.

    Parameters
    ----------
    signal : array_like, shape (n,)
        Samples, n > 2·order.
    order : int
        p ≥ 1.

    Returns
    -------
    numpy.ndarray, shape (order + 1,)
    """
    from scipy.linalg import solve_toeplitz

    p = order
    if isinstance(p, bool) or int(p) != p or int(p) < 1:
        raise InputError(f"must be a whole number >= 1, got {order!r}", parameter="order")
    p = int(p)
    x = np.asarray(signal, dtype=float)
    if x.ndim != 1 or x.size <= 2 * p:
        raise InputError(
            f"needs a 1-D signal longer than 2·order = {2 * p} samples, got shape {x.shape}",
            parameter="signal",
        )
    x = x - x.mean()
    r = _correlate_lags(x, x, p + 1) / x.size
    if not r[0] > 0:
        raise InputError("is constant: it has no spectrum to whiten", parameter="signal")
    r = r.copy()
    r[0] *= 1.0 + 1e-10  # a hair of white noise keeps a band-limited input well posed
    a = solve_toeplitz(r[:p], r[1 : p + 1])
    return np.concatenate([[1.0], -a])


def cross_correlation(
    record: Record,
    *,
    prewhiten: bool = True,
    max_lag_s: float | None = None,
    order: int = DEFAULT_AR_ORDER,
) -> Correlation:
    """The normalised cross-correlation of input and output, with the input pre-whitened
    (Shor 2016 §6.5.2.2: the inverse transform of ``Y·X̄``).

    A coloured input (the held random levels of a white-noise injection are red) smears
    each reflection over the input's correlation time. Pre-whitening fits an AR(p) model to
    the input (:func:`whitening_filter`) and filters *both* signals with its prediction-error
    filter ``A``: ``A y = h * (A x)`` still holds, and ``A x`` is white, so the correlation
    of the filtered pair is ``σ² h[k]``, normalised here to ``h[k]/‖h‖``. The first
    ``order`` filtered samples (filter start-up) are dropped; both signals lose their mean.

    Parameters
    ----------
    record : Record
        Input ``x`` and output ``y``.
    prewhiten : bool
        Whether to whiten (else the plain correlation of the de-meaned signals).
    max_lag_s : float, optional
        Largest |lag| [s], below the record's length; default a quarter of the record.
    order : int
        AR order p ≥ 1 of the whitening filter (default :data:`DEFAULT_AR_ORDER`).

    Returns
    -------
    Correlation
    """
    from scipy.signal import correlate, lfilter

    rec = _record(record)
    n = rec.time_s.size
    lags = _lag_count(max_lag_s, rec.fs_hz, n, n // 4)
    x = rec.input - rec.input.mean()
    y = rec.output - rec.output.mean()
    p = 0
    if prewhiten:
        a = whitening_filter(x, order)
        p = a.size - 1
        x = lfilter(a, [1.0], x)[p:]
        y = lfilter(a, [1.0], y)[p:]
    scale = math.sqrt(float(x @ x) * float(y @ y))
    if not scale > 0:
        raise InputError(
            f"the {'input' if not np.any(x) else 'output'} of {rec.source} is constant: "
            "nothing to correlate",
            parameter="record",
        )
    full = correlate(y, x, mode="full", method="fft") / scale
    mid = x.size - 1
    return Correlation(
        lag_s=np.arange(-lags, lags + 1) / rec.fs_hz,
        correlation=full[mid - lags : mid + lags + 1],
        fs_hz=rec.fs_hz,
        prewhitened=bool(prewhiten),
        order=p,
    )
