"""The result of the drillstring mobility map (Shor 2016 §5.7.2): the map, its peaks, the well
path it was computed in and the damping it assumed.

:class:`MobilityResult` is made by :func:`drillwave.analysis.mobility.mobility` (which
re-exports everything here); :func:`mobility_peaks` finds the structural modes of a mobility
curve; :class:`RegimeComparison` holds the deepest bit depth in the other Coulomb regime.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from drillwave.analysis.assumptions import DampingAssumptions
from drillwave.results import Result, heading, length_text, long_frame

PEAK_PROMINENCE = 1.05
"""A peak of the mobility stands at least 5 % above the higher of the two minima that
separate it from higher ground (:func:`scipy.signal.find_peaks` prominence, in log |Y|):
ripples of the top drive's filters or of the frequency grid are not modes."""

SUMMARY_DEPTHS = 9
"""Most bit depths the summary lists (evenly spread, the first and the last included)."""

SUMMARY_PEAKS = 3
"""Peaks the summary gives per bit depth (the strongest)."""

MOBILITY_UNITS = {"si": "rad/(N·m·s)", "oilfield": "rad/(ft·lbf·s)"}
"""The unit a summary or figure shows the mobility in."""


def mobility_scale(units: str) -> float:
    """Factor from rad/(N·m·s) to the unit of :data:`MOBILITY_UNITS` [-].

    Parameters
    ----------
    units : {'si', 'oilfield'}
        Unit system.
    """
    if units == "si":
        return 1.0
    from drillwave.units import convert

    return 1.0 / convert(1.0, "N.m", "ft-lbf")  # per ft·lbf: 1.3558 per N·m


def mobility_peaks(frequency_hz, magnitude, prominence: float = PEAK_PROMINENCE) -> tuple:
    """The peaks of a mobility curve: ``((f [Hz], |Y|), ...)`` ascending in frequency.

    Local maxima of ``log |Y|`` with a prominence of at least ``log(prominence)``
    (:func:`scipy.signal.find_peaks`), each refined by the vertex of the parabola through it
    and its two neighbours in ``(log f, log |Y|)`` (exact for a geometric grid near a
    resonance's top, where ``log |Y|`` is quadratic in ``log f``).

    Parameters
    ----------
    frequency_hz : array_like, shape (nf,)
        Increasing frequencies [Hz], > 0.
    magnitude : array_like, shape (nf,)
        ``|Y|`` > 0 on them.
    prominence : float
        Smallest ratio of a peak to the higher of its two separating minima [-], > 1;
        default :data:`PEAK_PROMINENCE`.

    Returns
    -------
    tuple of (float, float)
    """
    from scipy.signal import find_peaks

    f = np.asarray(frequency_hz, dtype=float)
    y = np.log(np.maximum(np.asarray(magnitude, dtype=float), np.finfo(float).tiny))
    found, _ = find_peaks(y, prominence=math.log(prominence))
    x = np.log(f)
    out = []
    for i in found:
        x0, x1, x2 = x[i - 1 : i + 2]
        y0, y1, y2 = y[i - 1 : i + 2]
        denom = (x0 - x1) * (x0 - x2) * (x1 - x2)
        a = (x2 * (y1 - y0) + x1 * (y0 - y2) + x0 * (y2 - y1)) / denom
        b = (x2**2 * (y0 - y1) + x1**2 * (y2 - y0) + x0**2 * (y1 - y2)) / denom
        if a < 0:
            xv = min(max(-b / (2 * a), x0), x2)
            c = y1 - a * x1**2 - b * x1
            out.append((float(np.exp(xv)), float(np.exp(a * xv**2 + b * xv + c))))
        else:  # a flat top: keep the grid's maximum
            out.append((float(f[i]), float(np.exp(y1))))
    return tuple(out)


def _strongest(peaks, count: int) -> tuple:
    return tuple(sorted(peaks, key=lambda p: -p[1])[:count])


@dataclass(frozen=True, eq=False)
class WellPath:
    """The well path of a mobility map: TVD against horizontal displacement (Fig. 5.27–5.30).

    Attributes
    ----------
    md_m, tvd_m, displacement_m : ndarray, shape (ns,)
        MD, TVD and horizontal displacement from the wellhead, √(north² + east²), of the
        stations [m].
    """

    md_m: np.ndarray
    tvd_m: np.ndarray
    displacement_m: np.ndarray

    def at(self, md_m) -> tuple[np.ndarray, np.ndarray]:
        """``(displacement, tvd)`` [m] at measured depths (interpolated between stations).

        Parameters
        ----------
        md_m : array_like
            MDs [m] inside the path.
        """
        md = np.asarray(md_m, dtype=float)
        return np.interp(md, self.md_m, self.displacement_m), np.interp(md, self.md_m, self.tvd_m)

    def to_json(self) -> dict:
        """``md_m``, ``tvd_m``, ``horizontal_displacement_m`` lists."""
        return {
            "md_m": self.md_m.tolist(),
            "tvd_m": self.tvd_m.tolist(),
            "horizontal_displacement_m": self.displacement_m.tolist(),
        }


def well_path_of(survey) -> WellPath:
    """The :class:`WellPath` of a survey, resampled every 10 m (a plan's arcs drawn smooth).

    Parameters
    ----------
    survey : drillwave.well.survey.Survey
        The case's well path.
    """
    dense = survey.resample(10.0)
    return WellPath(
        np.asarray(dense.md_m, dtype=float),
        np.asarray(dense.tvd_m, dtype=float),
        np.hypot(np.asarray(dense.north_m, dtype=float), np.asarray(dense.east_m, dtype=float)),
    )


@dataclass(frozen=True, eq=False)
class RegimeComparison:
    """The deepest bit depth's mobility in the other Coulomb regime.

    Attributes
    ----------
    bit_depth_m : float
        [m].
    regime : {'reversing', 'from_operation'}
        The other regime (not the map's).
    mobility : ndarray, shape (nf,)
        ``|Y|`` in it [rad/(N·m·s)], on the map's frequencies.
    peaks, case_peaks : tuple of (float, float)
        Its peaks and those of the map's row at that depth (:func:`mobility_peaks`).
    damping_assumptions : DampingAssumptions
        The damping in the other regime.
    """

    bit_depth_m: float
    regime: str
    mobility: np.ndarray
    peaks: tuple
    case_peaks: tuple
    damping_assumptions: DampingAssumptions

    def to_json(self) -> dict:
        """Plain values: the depth, the regime, the curve and both sets of peaks."""
        return {
            "bit_depth_m": self.bit_depth_m,
            "coulomb_regime": self.regime,
            "mobility_rad_per_nm_s": self.mobility.tolist(),
            "peaks": _peaks_json(self.peaks),
            "map_peaks": _peaks_json(self.case_peaks),
            "damping": self.damping_assumptions.to_json(),
        }


def _peaks_json(peaks) -> dict:
    return {
        "frequency_hz": [p[0] for p in peaks],
        "mobility_rad_per_nm_s": [p[1] for p in peaks],
    }


def _peaks_text(peaks, scale: float, count: int = SUMMARY_PEAKS) -> str:
    if not peaks:
        return "no peak"
    return ", ".join(f"{f:.3g} Hz {y * scale:.2e}" for f, y in _strongest(peaks, count))


@dataclass(frozen=True, eq=False)
class MobilityResult(Result):
    """Drillstring mobility |ω_bit/τ_bit| against frequency and bit depth (Shor 2016 §5.7.2).

    Attributes
    ----------
    frequency_hz : ndarray, shape (nf,)
        [Hz].
    bit_depth_m : ndarray, shape (nd,)
        [m].
    mobility : ndarray, shape (nd, nf)
        ``|Y|`` [rad/(N·m·s)], one row per bit depth.
    top : {'top_drive', 'fixed', 'free'}
        What held the top.
    controller, controller_kind : str or None
        The controller whose Z_td held the top (None for a fixed or free top).
    pipe_mobility_rad_per_nm_s : float
        z0 = 1/(J_p√(ρG)) of the top pipe [rad/(N·m·s)] (eq. 5.24), for scale.
    damping_sources : tuple of str
        What damped the map (:func:`drillwave.analysis.modes.damping_sources`).
    damping_assumptions : DampingAssumptions
        The damping's values and assumptions (loss factor, Coulomb regime and amplitude).
    coulomb_regime : str or None
        The regime of the Coulomb equivalent (None without Coulomb damping).
    regime_comparison : RegimeComparison or None
        The deepest depth in the other regime (None when not computed).
    well_path : WellPath
        The case's well path.
    """

    frequency_hz: np.ndarray
    bit_depth_m: np.ndarray
    mobility: np.ndarray
    top: str
    controller: str | None
    controller_kind: str | None
    pipe_mobility_rad_per_nm_s: float
    damping_sources: tuple
    damping_assumptions: DampingAssumptions
    coulomb_regime: str | None
    regime_comparison: RegimeComparison | None
    well_path: WellPath

    def peaks(self) -> tuple:
        """The peaks of every row: one tuple of ``(f [Hz], |Y|)`` per bit depth, ascending in
        frequency (:func:`mobility_peaks`)."""
        return tuple(mobility_peaks(self.frequency_hz, row) for row in self.mobility)

    def first_peak(self) -> tuple[np.ndarray, np.ndarray]:
        """The lowest peak of each row, the first structural mode seen from the bit.

        Returns
        -------
        frequency_hz, mobility : ndarray, shape (nd,)
            [Hz] and [rad/(N·m·s)]; NaN for a row without a peak.
        """
        f = np.full(self.bit_depth_m.size, np.nan)
        y = np.full(self.bit_depth_m.size, np.nan)
        for i, found in enumerate(self.peaks()):
            if found:
                f[i], y[i] = found[0]
        return f, y

    def mobility_unit(self, units: str | None = None) -> str:
        """The unit the summary and the figure show the mobility in (:data:`MOBILITY_UNITS`).

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system; None for the case's.
        """
        return MOBILITY_UNITS[self.display_units(units)]

    def mobility_scale(self, units: str | None = None) -> float:
        """Factor from rad/(N·m·s) to :meth:`mobility_unit` [-] (:func:`mobility_scale`).

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system; None for the case's.
        """
        return mobility_scale(self.display_units(units))

    def row(self, bit_depth_m: float) -> int:
        """Index of the map's bit depth nearest to ``bit_depth_m``.

        Parameters
        ----------
        bit_depth_m : float
            [m].
        """
        return int(np.argmin(np.abs(self.bit_depth_m - float(bit_depth_m))))

    @property
    def top_text(self) -> str:
        """What held the top, for the summary and the figures."""
        if self.top == "fixed":
            return "top fixed (an ideal speed control, Z_td = 0)"
        if self.top == "free":
            return "top free (Z_td infinite)"
        if self.controller_kind == "speed":
            return f"controller '{self.controller}' (speed: the top is fixed, Z_td = 0)"
        return f"controller '{self.controller}' ({self.controller_kind}): its Z_td at the top"

    def to_json(self) -> dict:
        """The contract's keys (``frequency_hz``, ``bit_depth_m``, ``mobility_rad_per_nm_s``:
        one row per depth), the peaks per depth, the top, the damping and the other regime."""
        return {
            "frequency_hz": self.frequency_hz.tolist(),
            "bit_depth_m": self.bit_depth_m.tolist(),
            "mobility_rad_per_nm_s": self.mobility.tolist(),
            "peaks": [
                {"bit_depth_m": float(d), **_peaks_json(p)}
                for d, p in zip(self.bit_depth_m, self.peaks(), strict=True)
            ],
            "top": self.top,
            "controller": self.controller,
            "controller_kind": self.controller_kind,
            "pipe_mobility_rad_per_nm_s": self.pipe_mobility_rad_per_nm_s,
            "damping_sources": list(self.damping_sources),
            "damping": self.damping_assumptions.to_json(),
            "coulomb_regime": self.coulomb_regime,
            "regime_comparison": (
                None if self.regime_comparison is None else self.regime_comparison.to_json()
            ),
            "well_path": self.well_path.to_json(),
        }

    def to_dataframe(self):
        """Long form: one row per bit depth × frequency (``bit_depth_m``, ``frequency_hz``,
        ``mobility_rad_per_nm_s``)."""
        return long_frame(
            {"bit_depth_m": self.bit_depth_m, "frequency_hz": self.frequency_hz},
            {"mobility_rad_per_nm_s": self.mobility},
        )

    def _depth_rows(self) -> list[int]:
        nd = self.bit_depth_m.size
        if nd <= SUMMARY_DEPTHS:
            return list(range(nd))
        return sorted(set(np.linspace(0, nd - 1, SUMMARY_DEPTHS).round().astype(int).tolist()))

    def summary(self, units: str | None = None) -> str:
        """The map's band and depths, the top, the damping (the Coulomb regime and, where
        computed, what the other regime gives at the deepest depth) and the strongest peaks
        at up to nine bit depths.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system; None for the case's (depths in m or ft, the mobility per N·m or per
            ft·lbf).
        """
        u = self.display_units(units)
        scale = mobility_scale(u)
        unit = MOBILITY_UNITS[u]
        f, d = self.frequency_hz, self.bit_depth_m
        band = f"{f[0]:.3g}-{f[-1]:.3g} Hz ({f.size} frequencies)"
        depths = (
            length_text(d[0], u)
            if d.size == 1
            else f"{d.size} bit depths {length_text(d.min(), u)} to {length_text(d.max(), u)}"
        )
        lines = [
            heading(self, f"drillstring mobility |ω/τ| at the bit, {depths}, {band}"),
            f"  {self.top_text}; pipe z0 = {self.pipe_mobility_rad_per_nm_s * scale:.3g} {unit}",
            f"  {self.damping_assumptions.text(u)}",
        ]
        lines.extend(self._regime_lines(u, scale, unit))
        lines.append(f"  strongest peaks [Hz, {unit}]:")
        peaks = self.peaks()
        width = max(len(length_text(d[i], u)) for i in self._depth_rows())
        for i in self._depth_rows():
            lines.append(f"    {length_text(d[i], u):>{width}}: {_peaks_text(peaks[i], scale)}")
        first_f, first_y = self.first_peak()
        ok = np.isfinite(first_f)
        if np.any(ok):
            i0, i1 = np.flatnonzero(ok)[[0, -1]]
            lines.append(
                f"  lowest peak: {first_f[i0]:.3g} Hz {first_y[i0] * scale:.2e} at "
                f"{length_text(d[i0], u)}, {first_f[i1]:.3g} Hz {first_y[i1] * scale:.2e} at "
                f"{length_text(d[i1], u)}"
            )
        return "\n".join(lines)

    def _regime_lines(self, u: str, scale: float, unit: str) -> list[str]:
        if self.coulomb_regime is None:
            return []
        name = {
            "reversing": "reversing (Shor 2016 eq. 4.5: the wall friction reverses with the "
            "oscillation)",
            "from_operation": "from_operation (a rotating string's friction reverses only "
            "where the oscillation outruns the rotation)",
        }[self.coulomb_regime]
        lines = [f"  Coulomb regime: {name}"]
        other = self.regime_comparison
        if other is not None:
            at = length_text(other.bit_depth_m, u)
            detail = other.damping_assumptions.coulomb_text(u) or "no Coulomb part"
            lines.append(
                f"  at {at}: {_peaks_text(other.case_peaks, scale)} [Hz, {unit}]; with "
                f"{other.regime} ({detail}): {_peaks_text(other.peaks, scale)}"
            )
        return lines

    def plot(
        self,
        ax=None,
        units: str | None = None,
        *,
        kind: str = "depths",
        depths_m=None,
    ):
        """The mobility figure: Shor (2016) Fig. 5.27–5.30 or the spectrogram of Fig. 5.31–5.35.

        Parameters
        ----------
        ax : sequence of matplotlib.axes.Axes, optional
            Three Axes (well path, log mobility, linear mobility) for ``depths``, two (well
            path, map) for ``spectrogram``; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Unit system of the figure; None for the case's.
        kind : {'depths', 'spectrogram'}
            ``depths``: the well path with the bit at each depth on the left, the mobility
            against frequency on log (top) and linear (bottom) axes on the right, one curve
            per depth; ``spectrogram``: the rows stacked into a frequency × bit depth map.
        depths_m : array_like, optional
            Bit depths to draw with ``depths`` (each the map's nearest); default four, near
            40, 60, 80 and 100 % of the deepest.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.mobility import plot_mobility

        return plot_mobility(
            self, ax=ax, units=self.display_units(units), kind=kind, depths_m=depths_m
        )


__all__ = [
    "MOBILITY_UNITS",
    "PEAK_PROMINENCE",
    "MobilityResult",
    "RegimeComparison",
    "WellPath",
    "mobility_peaks",
    "mobility_scale",
    "well_path_of",
]
