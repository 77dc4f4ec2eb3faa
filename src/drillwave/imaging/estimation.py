"""Estimates of a record's system: the transfer function by the H1 estimator with Welch
averaging and its coherence, and the impulse response (from H1, or by regularised
least-squares deconvolution) (Shor 2016 §6.4.2, §6.5.2); the pre-whitened cross-correlation
is in :mod:`drillwave.imaging.correlation`.

The raw ratio ``Y(ω)/X(ω)`` of eq. 6.15 is the estimate of one segment: its noise does not
average out. Here the record is cut into overlapping windowed segments and

    H1(f) = Pxy(f) / Pxx(f),     γ²(f) = |Pxy|² / (Pxx Pyy)

with the Welch cross and auto spectra (:func:`scipy.signal.csd`, :func:`scipy.signal.welch`);
output noise uncorrelated with the input averages out of ``Pxy`` and lowers the coherence,
``γ² = 1/(1 + N/S)`` (``S`` and ``N`` the output's signal and noise spectra).

Every impulse response is the discrete one: ``y[n] = Σ_k h[k] x[n-k]`` [output unit / input
unit], ``h[k]`` at lag ``k/fs``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from drillwave.errors import InputError
from drillwave.imaging.record import Record
from drillwave.results import Result, heading

COHERENCE_SMOOTHING = 5
"""Fewest frequency bins of the coherence's running median in the bandwidth test."""

COHERENCE_SMOOTHING_HZ = 1.0
"""Width of the coherence's running median in the bandwidth test [Hz]."""

MAX_DECONVOLUTION_TAPS = 4096
"""Most lags a deconvolution solves for (its normal matrix is lags × lags)."""

REGULARISATION_GRID = np.logspace(-14.0, 0.0, 281)
"""Tikhonov parameters searched, relative to the largest eigenvalue of XᵀX [-]."""


def _record(source, name: str = "record") -> Record:
    if not isinstance(source, Record):
        raise InputError(
            f"must be a drillwave.imaging.Record (drillwave.imaging.record.record(...)), "
            f"got {type(source).__name__}",
            parameter=name,
        )
    return source


def _positive(value, name: str) -> float:
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise InputError(f"must be a number > 0, got {value!r}", parameter=name) from None
    if not (math.isfinite(v) and v > 0):
        raise InputError(f"must be a finite number > 0, got {value!r}", parameter=name)
    return v


def _lag_count(max_lag_s, fs_hz: float, n: int, default: int) -> int:
    if max_lag_s is None:
        return default
    lags = int(round(_positive(max_lag_s, "max_lag_s") * fs_hz))
    if lags < 1 or lags >= n:
        raise InputError(
            f"must be between one sample ({1 / fs_hz:g} s) and the record's length "
            f"({(n - 1) / fs_hz:g} s), got {max_lag_s!r} s",
            parameter="max_lag_s",
        )
    return lags


def default_nperseg(n_samples: int) -> int:
    """Welch segment length when none is given: the largest power of two ≤ ``n/4`` (at
    least 7 segments at 50 % overlap), at least 16 and at most ``n``.

    Imaging favours long segments: a segment shorter than the string's ringing biases H1
    (leakage) and lowers the coherence even without noise.

    Parameters
    ----------
    n_samples : int
        Samples in the record.

    Returns
    -------
    int
    """
    n = int(n_samples)
    return int(min(n, max(16, 2 ** int(math.floor(math.log2(max(n / 4, 1)))))))


@dataclass(frozen=True, eq=False, kw_only=True)
class TransferEstimate(Result):
    """A transfer function estimated by H1 = Pxy/Pxx with Welch averaging.

    Attributes
    ----------
    frequency_hz : numpy.ndarray, shape (nf,)
        [Hz], 0 … fs/2 in steps of fs/nperseg.
    h : numpy.ndarray of complex, shape (nf,)
        H1 [output unit / input unit].
    coherence : numpy.ndarray, shape (nf,)
        γ² [-], 0 … 1.
    n_averages : int
        Segments averaged.
    nperseg : int
        Samples per segment.
    window : str
        Window of each segment (a :func:`scipy.signal.get_window` name).
    overlap : float
        Overlap of consecutive segments [-].
    fs_hz : float
        Sampling rate [Hz].
    input_unit, output_unit : str
        Units of the record's signals.
    source : str
        The record's source.
    """

    frequency_hz: np.ndarray
    h: np.ndarray
    coherence: np.ndarray
    n_averages: int
    nperseg: int
    window: str
    overlap: float
    fs_hz: float
    input_unit: str = ""
    output_unit: str = ""
    source: str = ""

    def usable_bandwidth_hz(self, min_coherence: float | None = None) -> float:
        """The top of the band the input excited well enough [Hz].

        The coherence is smoothed by a running median over :data:`COHERENCE_SMOOTHING_HZ`
        (narrow dips at anti-resonances, where the output sinks into the noise, do not end
        the band); the band is the stretch around its best value where it stays at or above
        ``min_coherence``, by default half that best value: a lightly damped string's
        segments leak (its echoes outlast a segment), which lowers the coherence evenly
        across frequencies even without noise, so an absolute level would depend on the
        segment length, while measurement noise lowers it where the input's power falls.

        Parameters
        ----------
        min_coherence : float, optional
            Absolute threshold in (0, 1) [-]; default half the best smoothed coherence.

        Returns
        -------
        float

        Raises
        ------
        InputError
            When no frequency reaches ``min_coherence`` (input and output unrelated).
        """
        from scipy.ndimage import median_filter

        df = float(self.frequency_hz[1] - self.frequency_hz[0])
        bins = max(COHERENCE_SMOOTHING, int(round(COHERENCE_SMOOTHING_HZ / df)) | 1)
        smooth = median_filter(self.coherence, bins, mode="nearest")
        smooth[0] = 0.0  # the mean is detrended away: zero frequency carries no information
        if min_coherence is None:
            level = 0.5 * float(smooth.max())
        else:
            level = float(min_coherence)
            if not 0 < level < 1:
                raise InputError(
                    f"must be in (0, 1), got {min_coherence!r}", parameter="min_coherence"
                )
        best = int(np.argmax(smooth))
        if not smooth[best] >= level or not smooth[best] > 0:
            raise InputError(
                f"the coherence of {self.source} never reaches {level:g}: the output does "
                "not follow the input (check the columns, or lengthen the record)",
                parameter="min_coherence",
            )
        below = np.flatnonzero(smooth[best:] < level)
        last = best + (int(below[0]) - 1 if below.size else smooth.size - 1 - best)
        return float(self.frequency_hz[last])

    def to_json(self) -> dict:
        """``frequency_hz``, ``h_real``, ``h_imag``, ``coherence`` and the Welch settings."""
        return {
            "frequency_hz": self.frequency_hz.tolist(),
            "h_real": self.h.real.tolist(),
            "h_imag": self.h.imag.tolist(),
            "coherence": self.coherence.tolist(),
            "n_averages": self.n_averages,
            "nperseg": self.nperseg,
            "window": self.window,
            "overlap": self.overlap,
            "fs_hz": self.fs_hz,
            "input_unit": self.input_unit,
            "output_unit": self.output_unit,
            "source": self.source,
        }

    def to_dataframe(self):
        """One row per frequency: ``frequency_hz``, ``h_real``, ``h_imag``, ``h_abs``,
        ``coherence``."""
        import pandas as pd

        return pd.DataFrame(
            {
                "frequency_hz": self.frequency_hz,
                "h_real": self.h.real,
                "h_imag": self.h.imag,
                "h_abs": np.abs(self.h),
                "coherence": self.coherence,
            }
        )

    def summary(self, units: str | None = None) -> str:
        """Segments, resolution and the usable band.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Accepted for the protocol; the lines are in Hz and the signals' own units.
        """
        self.display_units(units)
        df = self.frequency_hz[1] - self.frequency_hz[0]
        lines = [
            heading(self, f"H1 transfer function of {self.source}"),
            f"  {self.n_averages} segments of {self.nperseg} samples ({self.window}, "
            f"{self.overlap:.0%} overlap), resolution {df:.4g} Hz",
        ]
        best = float(np.max(self.coherence[1:], initial=0.0))
        try:
            band = self.usable_bandwidth_hz()
            lines.append(f"  best coherence {best:.2f}, usable (>= half of it) to {band:.3g} Hz")
        except InputError:
            lines.append("  the coherence is zero: the output does not follow the input")
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """|H1| (log) and the coherence against frequency, the usable band marked.

        Parameters
        ----------
        ax : sequence of two matplotlib.axes.Axes, optional
            Axes for |H1| and the coherence; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Accepted for the protocol; the axes are in Hz and the signals' own units.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.axes import axis_label, figure_and_panels, light_grid

        self.display_units(units)
        if ax is None:
            import matplotlib.pyplot as plt

            fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
        else:
            fig, (top, bottom) = figure_and_panels(ax, 2, "|H1|, coherence")
        f = self.frequency_hz[1:]
        top.semilogy(f, np.maximum(np.abs(self.h[1:]), np.finfo(float).tiny))
        unit = f"{self.output_unit}/({self.input_unit})" if self.output_unit else "-"
        top.set_ylabel(axis_label("|H1|", unit))
        bottom.plot(f, self.coherence[1:])
        bottom.set_ylim(0.0, 1.05)
        bottom.set_ylabel(axis_label("coherence γ²", "-"))
        bottom.set_xlabel(axis_label("frequency", "Hz"))
        try:
            band = self.usable_bandwidth_hz()
            for panel in (top, bottom):
                panel.axvline(band, color="0.5", linestyle="--", linewidth=0.8)
        except InputError:
            pass
        for panel in (top, bottom):
            light_grid(panel)
        top.set_title(
            heading(self, f"H1 of {self.source}: {self.n_averages} segments of {self.nperseg}"),
            fontsize="medium",
        )
        if ax is None:
            fig.tight_layout()
        return fig


def transfer_function_h1(
    record: Record,
    *,
    nperseg: int | None = None,
    window: str = "hann",
    overlap: float = 0.5,
    detrend: str = "constant",
) -> TransferEstimate:
    """The H1 estimate of the record's transfer function and its coherence (Welch averaging;
    Shor 2016 §6.4.2 with eq. 6.15 replaced by H1 = Pxy/Pxx, module docstring).

    Parameters
    ----------
    record : Record
        Input ``x`` and output ``y``.
    nperseg : int, optional
        Samples per segment, 16 … the record's length; default :func:`default_nperseg`.
        The frequency resolution is ``fs/nperseg``; a segment must be longer than the
        system's impulse response for an unbiased estimate.
    window : str
        Window of each segment (:func:`scipy.signal.get_window` name).
    overlap : float
        Overlap of consecutive segments, in [0, 1) [-].
    detrend : {'constant', 'linear', 'none'}
        What each segment loses before its transform.

    Returns
    -------
    TransferEstimate
    """
    from scipy.signal import csd, get_window, welch

    rec = _record(record)
    n = rec.time_s.size
    nps = default_nperseg(n) if nperseg is None else nperseg
    if isinstance(nps, bool) or int(nps) != nps or not 16 <= int(nps) <= n:
        raise InputError(
            f"must be a whole number between 16 and the record's {n} samples, got {nperseg!r}",
            parameter="nperseg",
        )
    nps = int(nps)
    ov = float(overlap)
    if not 0 <= ov < 1:
        raise InputError(f"must be in [0, 1), got {overlap!r}", parameter="overlap")
    try:
        get_window(window, nps)
    except (ValueError, TypeError) as exc:
        raise InputError(f"is not a scipy window: {exc}", parameter="window") from None
    if detrend not in ("constant", "linear", "none"):
        raise InputError(
            f"must be 'constant', 'linear' or 'none', got {detrend!r}", parameter="detrend"
        )
    noverlap = min(int(round(ov * nps)), nps - 1)
    kw = dict(
        fs=rec.fs_hz,
        window=window,
        nperseg=nps,
        noverlap=noverlap,
        detrend=False if detrend == "none" else detrend,
    )
    f, pxx = welch(rec.input, **kw)
    _, pyy = welch(rec.output, **kw)
    _, pxy = csd(rec.input, rec.output, **kw)
    tiny = np.finfo(float).tiny
    h = pxy / np.maximum(pxx, tiny)
    coherence = np.clip(np.abs(pxy) ** 2 / np.maximum(pxx * pyy, tiny), 0.0, 1.0)
    return TransferEstimate(
        frequency_hz=f,
        h=h,
        coherence=coherence,
        n_averages=1 + (n - nps) // (nps - noverlap),
        nperseg=nps,
        window=str(window),
        overlap=ov,
        fs_hz=rec.fs_hz,
        input_unit=rec.input_unit,
        output_unit=rec.output_unit,
        source=rec.source,
    )


@dataclass(frozen=True)
class ImpulseResponse:
    """An estimated discrete impulse response; unpacks as ``lag_s, response``.

    Attributes
    ----------
    lag_s : numpy.ndarray, shape (nl,)
        Lags [s], 0, 1/fs, ….
    response : numpy.ndarray, shape (nl,)
        ``h[k]`` [output unit / input unit] (module docstring), post-filtered with the
        Gaussian input of ``bandwidth_hz`` when that is set.
    method : str
        ``'h1'`` or ``'deconvolution'``.
    fs_hz : float
        Sampling rate [Hz].
    bandwidth_hz : float or None
        Gaussian input's half-amplitude frequency (eq. 6.14), None when not filtered.
    regularisation : float or None
        Tikhonov parameter used, relative to the largest eigenvalue of XᵀX (deconvolution).
    """

    lag_s: np.ndarray
    response: np.ndarray
    method: str
    fs_hz: float
    bandwidth_hz: float | None = None
    regularisation: float | None = None

    def __iter__(self):
        """``lag_s`` then ``response``."""
        return iter((self.lag_s, self.response))


def impulse_response(
    source,
    *,
    method: str = "h1",
    bandwidth_hz: float | None = None,
    max_lag_s: float | None = None,
    regularisation="gcv",
    at_rest: bool = False,
    nperseg: int | None = None,
    window: str = "hann",
    overlap: float = 0.5,
) -> ImpulseResponse:
    """The impulse response from the H1 estimate or by regularised deconvolution.

    ``method="h1"``: ``h[k] = IFFT(H1 · X_f)`` on the estimate's grid (``nperseg`` lags,
    the first half returned by default), ``X_f`` the Gaussian input of eq. 6.14 with its
    half-amplitude at ``bandwidth_hz`` (default the estimate's usable bandwidth,
    :meth:`TransferEstimate.usable_bandwidth_hz`): the taper that keeps the noise of the
    unexcited band out.

    ``method="deconvolution"``: Tikhonov-regularised least squares over the record itself,
    ``min ‖y − X h‖² + λ‖h‖²`` with ``X`` the convolution by the input (rows whose every
    input sample lies in the record, or every row when ``at_rest``: the system at rest before
    the record). The normal equations ``(XᵀX + λI) h = Xᵀy`` are formed from FFT
    correlations (``XᵀX`` the Toeplitz autocorrelation less the rows cut at the ends, lags ×
    lags, never samples × samples) and solved through the eigenvectors of ``XᵀX``; ``λ`` is
    chosen by generalised cross-validation, minimising ``m‖r‖²/(m − tr A)²`` with
    ``A = X(XᵀX + λI)⁻¹Xᵀ`` over :data:`REGULARISATION_GRID` (``"gcv"``), by the corner of
    the L-curve — the largest curvature of ``(log ‖r‖, log ‖h‖)`` (``"lcurve"``) — or given.
    ``bandwidth_hz`` then post-filters (eq. 6.14), none by default.

    Parameters
    ----------
    source : Record or TransferEstimate
        The record (either method) or an H1 estimate (``h1`` only).
    method : {'h1', 'deconvolution'}
        Estimator.
    bandwidth_hz : float, optional
        Half-amplitude frequency of the Gaussian taper [Hz], > 0.
    max_lag_s : float, optional
        Longest lag [s]: for ``h1`` below ``nperseg/fs``, default half of it; for
        ``deconvolution`` below the record's length and at most
        :data:`MAX_DECONVOLUTION_TAPS` samples, default the smaller of a quarter of the
        record (the whole record when ``at_rest``: a start-up's response lasts as long as
        the record) and that many samples.
    regularisation : {'gcv', 'lcurve'} or float
        How λ is chosen (deconvolution), a float is λ relative to the largest eigenvalue of
        ``XᵀX`` (≥ 0).
    at_rest : bool
        Whether the system was at rest (input zero) before the record started: a start-up
        transient (deconvolution).
    nperseg, window, overlap
        Welch settings of :func:`transfer_function_h1` when ``source`` is a record and
        ``method`` is ``h1``.

    Returns
    -------
    ImpulseResponse
    """
    if method not in ("h1", "deconvolution"):
        raise InputError(f"must be 'h1' or 'deconvolution', got {method!r}", parameter="method")
    band = None if bandwidth_hz is None else _positive(bandwidth_hz, "bandwidth_hz")
    if method == "h1":
        if isinstance(source, TransferEstimate):
            est = source
        else:
            est = transfer_function_h1(
                _record(source, "source"), nperseg=nperseg, window=window, overlap=overlap
            )
        return _h1_impulse(est, band, max_lag_s)
    if isinstance(source, TransferEstimate):
        raise InputError(
            "deconvolution needs the record itself, not an H1 estimate", parameter="source"
        )
    return _deconvolution(_record(source, "source"), band, max_lag_s, regularisation, at_rest)


def _h1_impulse(est: TransferEstimate, band, max_lag_s) -> ImpulseResponse:
    from drillwave.imaging.filters import gaussian_input, gaussian_sigma_s

    n = est.nperseg
    lags = _lag_count(max_lag_s, est.fs_hz, n, n // 2)
    if band is None:
        band = est.usable_bandwidth_hz()
    taper = gaussian_input(est.frequency_hz, gaussian_sigma_s(band))
    h = np.fft.irfft(est.h * taper, n)
    return ImpulseResponse(
        lag_s=np.arange(lags + 1) / est.fs_hz,
        response=h[: lags + 1],
        method="h1",
        fs_hz=est.fs_hz,
        bandwidth_hz=band,
    )


def _correlate_lags(a, b, lags: int) -> np.ndarray:
    """``c[k] = Σ_m a[m] b[m + k]`` for ``k = 0 … lags-1`` (FFT)."""
    from scipy.signal import correlate

    full = correlate(b, a, mode="full", method="fft")
    return full[a.size - 1 : a.size - 1 + lags]


def _edge_rows(x: np.ndarray, rows: np.ndarray, lags: int) -> np.ndarray:
    """Rows ``n`` of the convolution matrix: ``X[n, i] = x[n - i]`` (zero off the record)."""
    idx = rows[:, None] - np.arange(lags)[None, :]
    inside = (idx >= 0) & (idx < x.size)
    return np.where(inside, x[np.clip(idx, 0, x.size - 1)], 0.0)


def _deconvolution(rec: Record, band, max_lag_s, regularisation, at_rest) -> ImpulseResponse:
    from scipy.linalg import eigh, toeplitz

    x = rec.input - (0.0 if at_rest else rec.input.mean())
    y = rec.output - (0.0 if at_rest else rec.output.mean())
    n = x.size
    default = min(n - 1 if at_rest else n // 4, MAX_DECONVOLUTION_TAPS - 1)
    lags = _lag_count(max_lag_s, rec.fs_hz, n, default) + 1
    if lags > MAX_DECONVOLUTION_TAPS:
        raise InputError(
            f"asks for {lags} lags; deconvolution solves for at most "
            f"{MAX_DECONVOLUTION_TAPS} (max_lag_s <= {MAX_DECONVOLUTION_TAPS / rec.fs_hz:g} s)",
            parameter="max_lag_s",
        )
    first_row = 0 if at_rest else lags - 1  # rows with the whole input history in the record
    y_rows = y.copy()
    y_rows[:first_row] = 0.0
    gram = toeplitz(_correlate_lags(x, x, lags))
    tail = _edge_rows(x, np.arange(n, n + lags - 1), lags)
    gram -= tail.T @ tail
    if first_row:
        head = _edge_rows(x, np.arange(first_row), lags)
        gram -= head.T @ head
    rhs = _correlate_lags(x, y_rows, lags)
    e, v = eigh(gram, driver="evd")  # divide and conquer: the fastest for all eigenpairs
    e = np.maximum(e, 0.0)
    if not e[-1] > 0:
        raise InputError(
            f"the input of {rec.source} is zero: nothing to deconvolve by", parameter="source"
        )
    b = v.T @ rhs
    m = n - first_row
    yy = float(y_rows @ y_rows)
    if isinstance(regularisation, str):
        if regularisation not in ("gcv", "lcurve"):
            raise InputError(
                f"must be 'gcv', 'lcurve' or a number >= 0, got {regularisation!r}",
                parameter="regularisation",
            )
        lam = REGULARISATION_GRID * e[-1]
        d = e[None, :] + lam[:, None]
        residual = yy - np.sum(b**2 * (e + 2 * lam[:, None]) / d**2, axis=1)
        residual = np.maximum(residual, 1e-15 * yy)
        if regularisation == "gcv":
            dof = m - np.sum(e / d, axis=1)
            score = m * residual / np.maximum(dof, 1e-12) ** 2
            chosen = float(REGULARISATION_GRID[int(np.argmin(score))])
        else:
            norm = np.sum(b**2 / d**2, axis=1)
            chosen = float(REGULARISATION_GRID[_corner(np.log(residual), np.log(norm))])
    else:
        try:
            chosen = float(regularisation)
        except (TypeError, ValueError):
            chosen = -1.0
        if not (math.isfinite(chosen) and chosen >= 0):
            raise InputError(
                f"must be 'gcv', 'lcurve' or a number >= 0, got {regularisation!r}",
                parameter="regularisation",
            )
    lam = chosen * e[-1]
    h = v @ (b / np.maximum(e + lam, np.finfo(float).tiny * e[-1]))
    if band is not None:
        from drillwave.imaging.filters import gaussian_filter

        h = gaussian_filter(h, rec.fs_hz, band)
    return ImpulseResponse(
        lag_s=np.arange(lags) / rec.fs_hz,
        response=h,
        method="deconvolution",
        fs_hz=rec.fs_hz,
        bandwidth_hz=band,
        regularisation=chosen,
    )


def _corner(log_residual: np.ndarray, log_norm: np.ndarray) -> int:
    """Index of the L-curve's largest curvature (parametrised by the grid index)."""
    dx, dy = np.gradient(log_residual), np.gradient(log_norm)
    ddx, ddy = np.gradient(dx), np.gradient(dy)
    curvature = (dx * ddy - dy * ddx) / np.maximum((dx**2 + dy**2) ** 1.5, 1e-300)
    return int(np.argmax(curvature[1:-1])) + 1
