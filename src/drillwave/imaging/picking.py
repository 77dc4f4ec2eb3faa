"""Reflectors picked from an image along the string, each with its uncertainty from the
resolution limit (Shor 2016 §6.3.2: a feature is located no better than half the smallest
resolvable size, ``max(2 c Δt, c/(2B))``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from drillwave.errors import InputError
from drillwave.imaging.resolution import resolution_limit_m
from drillwave.results import Result, heading, length_text

MIN_RELATIVE_HEIGHT = 0.25
"""Smallest pick, relative to the image's largest absolute value in the searched range [-]."""


def resolution_limit(wave_speed_m_s: float, fs_hz: float, bandwidth_hz: float | None) -> float:
    """``max(2 c Δt, c/(2B))`` [m], one-way: the Nyquist size of eq. 6.8 or the input
    bandwidth's, whichever is larger (B = fs/2 when None).

    Parameters
    ----------
    wave_speed_m_s : float
        c [m/s], > 0.
    fs_hz : float
        Sampling rate [Hz], > 0.
    bandwidth_hz : float or None
        Usable bandwidth B [Hz], > 0.

    Returns
    -------
    float
    """
    fs = float(fs_hz)
    band = fs / 2 if bandwidth_hz is None else float(bandwidth_hz)
    return float(resolution_limit_m(float(wave_speed_m_s), fs, band))


@dataclass(frozen=True, eq=False, kw_only=True)
class Reflectors(Result):
    """Reflectors picked from an image.

    Attributes
    ----------
    features_m : numpy.ndarray
        One-way distances from the sensor [m], increasing.
    uncertainty_m : numpy.ndarray
        ± half the resolution limit [m], per feature.
    amplitude : numpy.ndarray
        The image's signed value at each pick (in the image's unit).
    resolution_m : float
        The resolution limit used [m].
    """

    features_m: np.ndarray
    uncertainty_m: np.ndarray
    amplitude: np.ndarray
    resolution_m: float

    def to_json(self) -> dict:
        """``features_m``, ``uncertainty_m``, ``amplitude``, ``resolution_m``."""
        return {
            "features_m": self.features_m.tolist(),
            "uncertainty_m": self.uncertainty_m.tolist(),
            "amplitude": self.amplitude.tolist(),
            "resolution_m": self.resolution_m,
        }

    def to_dataframe(self):
        """One row per feature: ``feature_m``, ``uncertainty_m``, ``amplitude``."""
        import pandas as pd

        return pd.DataFrame(
            {
                "feature_m": self.features_m,
                "uncertainty_m": self.uncertainty_m,
                "amplitude": self.amplitude,
            }
        )

    def summary(self, units: str | None = None) -> str:
        """One line per feature, its distance ± uncertainty in ``units``.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system; None for the case's.
        """
        u = self.display_units(units)
        lines = [
            heading(
                self,
                f"{self.features_m.size} reflector(s), resolution "
                f"{length_text(self.resolution_m, u)}",
            )
        ]
        for d, e, a in zip(self.features_m, self.uncertainty_m, self.amplitude, strict=True):
            lines.append(f"  {length_text(d, u)} ± {length_text(e, u)} (amplitude {a:.3g})")
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """The features against distance: each pick's signed amplitude with its ± uncertainty.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Unit system of the distance axis; None for the case's.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.axes import (
            axis_label,
            figure_and_axes,
            length_unit,
            light_grid,
            to_display,
        )

        u = self.display_units(units)
        unit = length_unit(u)
        fig, axes = figure_and_axes(ax, figsize=(7, 3))
        d = to_display(self.features_m, "length", unit)
        e = to_display(self.uncertainty_m, "length", unit)
        axes.axhline(0.0, color="0.6", linewidth=0.8)
        if d.size:
            axes.errorbar(d, self.amplitude, xerr=e, fmt="o", capsize=3)
        axes.set_xlabel(axis_label("distance from the sensor", unit))
        axes.set_ylabel("amplitude")
        light_grid(axes)
        axes.set_title(heading(self, f"{d.size} reflector(s)"))
        if ax is None:
            fig.tight_layout()
        return fig


def pick_reflectors(
    distance_m,
    image,
    *,
    resolution_m: float,
    min_distance_m: float | None = None,
    max_distance_m: float | None = None,
    min_relative_height: float = MIN_RELATIVE_HEIGHT,
    envelope: bool = False,
) -> Reflectors:
    """The reflectors of an image: the peaks of ``|image|`` (or of its Hilbert envelope)
    that stand above ``min_relative_height`` of the largest in the searched range (and rise
    by half that above the ground separating them from higher peaks), at least one
    resolution apart (:func:`scipy.signal.find_peaks`), each refined by the vertex of the
    parabola through it and its neighbours, with the uncertainty ± ``resolution_m/2``.

    Parameters
    ----------
    distance_m : array_like, shape (n,)
        One-way distances [m], increasing, uniform.
    image : array_like, shape (n,)
        The image on them.
    resolution_m : float
        Resolution limit [m], > 0 (:func:`resolution_limit`).
    min_distance_m : float, optional
        Nearest distance searched [m]; default ``resolution_m`` (the sensor's own direct
        response fills the first resolution cell).
    max_distance_m : float, optional
        Farthest distance searched [m] (a prior such as the known string length); default
        the image's end.
    min_relative_height : float
        Smallest pick relative to the largest ``|image|`` in the searched range, in (0, 1].
    envelope : bool
        Pick the envelope ``|hilbert(image)|`` (for band-pass images: dispersion-compensated
        flexural waves, a hammer's acceleration) instead of ``|image|``.

    Returns
    -------
    Reflectors
    """
    from scipy.signal import find_peaks, hilbert

    d = np.asarray(distance_m, dtype=float)
    y = np.asarray(image, dtype=float)
    if d.ndim != 1 or d.shape != y.shape or d.size < 3:
        raise InputError(
            f"distance_m and image must be 1-D of the same length >= 3, got {d.shape} and "
            f"{y.shape}",
            parameter="image",
        )
    if not (np.all(np.isfinite(d)) and np.all(np.isfinite(y))):
        raise InputError("distance_m and image must be finite", parameter="image")
    step = (d[-1] - d[0]) / (d.size - 1)
    if not step > 0 or np.any(np.abs(np.diff(d) - step) > 1e-6 * abs(step) + 1e-12):
        raise InputError("must be increasing with a uniform step", parameter="distance_m")
    res = float(resolution_m)
    if not (math.isfinite(res) and res > 0):
        raise InputError(f"must be > 0 m, got {resolution_m!r}", parameter="resolution_m")
    level = float(min_relative_height)
    if not 0 < level <= 1:
        raise InputError(
            f"must be in (0, 1], got {min_relative_height!r}", parameter="min_relative_height"
        )
    lo = res if min_distance_m is None else float(min_distance_m)
    hi = d[-1] if max_distance_m is None else float(max_distance_m)
    if not lo < hi:
        raise InputError(
            f"the searched range {lo:g} m to {hi:g} m is empty", parameter="max_distance_m"
        )
    a = np.abs(hilbert(y)) if envelope else np.abs(y)
    inside = np.flatnonzero((d >= lo) & (d <= hi))
    empty = np.zeros(0)
    if inside.size < 3 or not np.max(a[inside]) > 0:
        return Reflectors(features_m=empty, uncertainty_m=empty, amplitude=empty, resolution_m=res)
    part = a[inside[0] : inside[-1] + 1]
    top = level * float(part.max())
    found, _ = find_peaks(
        part, height=top, prominence=0.5 * top, distance=max(1, int(round(res / step)))
    )
    idx = found + inside[0]
    features = []
    for i in idx:
        y0, y1, y2 = a[i - 1], a[i], a[i + 1]
        curvature = y0 - 2 * y1 + y2
        shift = 0.5 * (y0 - y2) / curvature if curvature < 0 else 0.0
        features.append(d[i] + float(np.clip(shift, -0.5, 0.5)) * step)
    features_m = np.asarray(features, dtype=float)
    return Reflectors(
        features_m=features_m,
        uncertainty_m=np.full(features_m.size, res / 2),
        amplitude=y[idx],
        resolution_m=res,
    )
