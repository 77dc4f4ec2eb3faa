"""The result of drillstring imaging (:func:`drillwave.analysis.image.image`): the image
against one-way distance from the sensor, the reflectors picked in it with their
uncertainty, and the impedance profile relative to the first section (Shor 2016 §6.4-6.5).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from drillwave.results import Result, heading, length_text

METHOD_TITLES = {
    "transfer": "H1 transfer function (Welch) → impulse response",
    "map": "direct time-space map of the matched-filtered output",
    "deconvolution": "regularised deconvolution of the record → impulse response",
    "flexural": "dispersion-compensated flexural map (Wilcox 2003)",
    "xcorr": "pre-whitened cross-correlation",
    "invert": "model-based impedance inversion (mass-coordinate wave equation)",
}
"""What each method images, for the summary."""


@dataclass(frozen=True, eq=False)
class Feature:
    """One reflector picked in an image.

    Attributes
    ----------
    distance_m : float
        One-way distance from the sensor [m].
    uncertainty_m : float
        ± half the resolution limit [m].
    reflection : float
        Torque-wave reflection coefficient Γ at it [-] (Shor 2016 eq. 6.9: ``(r − 1)/(r + 1)``
        for an impedance ratio ``r`` below/above); ±1 at a fixed (stuck) or free end.
    impedance_ratio : float or None
        ``Z`` below over ``Z`` above [-]; None at the string's end, and where the echo is as
        large as a total reflection (|Γ| = 1).
    label : str
        What it is: the case's section that starts there, ``string end (free)`` / ``(fixed)``,
        or ``reflector``.
    """

    distance_m: float
    uncertainty_m: float
    reflection: float
    impedance_ratio: float | None
    label: str

    def to_json(self) -> dict:
        """The feature's numbers (SI keys)."""
        return {
            "distance_m": self.distance_m,
            "uncertainty_m": self.uncertainty_m,
            "reflection": self.reflection,
            "impedance_ratio": self.impedance_ratio,
            "label": self.label,
        }

    def text(self, units: str) -> str:
        """The feature as a finding: ``BHA top (impedance step ×2.1) at 4480 m ± 95 m``.

        Parameters
        ----------
        units : {'si', 'oilfield'}
            Unit system of the distances.
        """
        what = self.label
        if self.impedance_ratio is not None:
            what = f"{what} (impedance step ×{self.impedance_ratio:.2g})"
        return f"{what} at {distance_text(self.distance_m, self.uncertainty_m, units)}"


def distance_text(value_m: float, uncertainty_m: float, units: str) -> str:
    """``"4509 m ± 26 m"``, ``"7.19 m ± 0.11 m"``: a distance rounded to the two significant
    digits of its uncertainty, in the unit system's length unit.

    Parameters
    ----------
    value_m, uncertainty_m : float
        The distance and its uncertainty [m].
    units : {'si', 'oilfield'}
        Unit system.
    """
    from drillwave.results import length_unit
    from drillwave.units import from_si

    unit = length_unit(units)
    value = float(from_si(float(value_m), "length", unit))
    error = float(from_si(float(uncertainty_m), "length", unit))
    digits = max(0, 1 - math.floor(math.log10(error))) if error > 0 else 0
    return f"{value:.{digits}f} {unit} ± {error:.{digits}f} {unit}"


@dataclass(frozen=True, eq=False, kw_only=True)
class ImageResult(Result):
    """An image of a drillstring from a record of an input and an output at the surface.

    Attributes
    ----------
    method : {'transfer', 'map', 'xcorr', 'invert', 'deconvolution', 'flexural'}
        How the image was made (:data:`METHOD_TITLES`).
    distance_m : numpy.ndarray, shape (n,)
        One-way distance from the sensor [m] (two-way travel time × c / 2).
    image : numpy.ndarray, shape (n,)
        The image along ``distance_m``, relative to its direct arrival at 0 (1 there) [-]:
        the impulse response (transfer, deconvolution), the matched-filtered output (map),
        the correlation (xcorr), or the torque reflection coefficient between cells
        (invert).
    features : tuple of Feature
        Reflectors picked, nearest first.
    impedance_relative : numpy.ndarray, shape (n,)
        Impedance along ``distance_m`` over that of the first section [-].
    wave_speed_m_s : float
        Wave speed the travel times were turned into distance with [m/s].
    wave_speed_from : str
        Where it came from (``given``, the case's top section, the synthetic record's truth).
    resolution_m : float
        The resolution limit max(2 c Δt, c/(2B)) [m] (Shor 2016 eq. 6.8).
    bandwidth_hz : float
        The usable bandwidth B of the record [Hz].
    fs_hz, duration_s : float
        The record's sampling rate [Hz] and length [s].
    source : str
        The record's source (a file, ``<synthetic:NAME>``).
    input_name, output_name, input_unit, output_unit : str
        The record's signals.
    length_m : float or None
        The string length the image was checked against (case, synthetic truth) [m].
    frequency_hz, transfer_magnitude, coherence : numpy.ndarray or None
        The H1 estimate's frequencies [Hz], |H| [output unit per input unit] and coherence
        γ² [-] (transfer only).
    n_averages : int or None
        Welch segments averaged (transfer only).
    truth : dict
        A synthetic record's truth (``features_m``, ``wave_speed_m_s`` ...); empty otherwise.
    details : dict
        Method-specific numbers for the JSON (the inversion's misfit, the regularisation).
    """

    method: str
    distance_m: np.ndarray
    image: np.ndarray
    features: tuple[Feature, ...]
    impedance_relative: np.ndarray
    wave_speed_m_s: float
    wave_speed_from: str
    resolution_m: float
    bandwidth_hz: float
    fs_hz: float
    duration_s: float
    source: str
    input_name: str = "input"
    output_name: str = "output"
    input_unit: str = ""
    output_unit: str = ""
    length_m: float | None = None
    frequency_hz: np.ndarray | None = None
    transfer_magnitude: np.ndarray | None = None
    coherence: np.ndarray | None = None
    n_averages: int | None = None
    truth: dict = field(default_factory=dict)
    details: dict = field(default_factory=dict)

    @property
    def features_m(self) -> list[float]:
        """The features' one-way distances [m]."""
        return [f.distance_m for f in self.features]

    def coherence_summary(self) -> dict | None:
        """Mean coherence in the usable band, the band, and the segments (transfer only)."""
        if self.coherence is None:
            return None
        band = (self.frequency_hz > 0) & (self.frequency_hz <= self.bandwidth_hz)
        return {
            "mean_in_band": float(np.mean(self.coherence[band])) if band.any() else 0.0,
            "band_hz": [float(self.frequency_hz[1]), float(self.bandwidth_hz)],
            "n_averages": self.n_averages,
        }

    def to_json(self) -> dict:
        """The contract's keys (``distance_m``, ``image``, ``features_m``,
        ``impedance_relative``), the features with their uncertainty, the method's settings,
        and for ``transfer`` the coherence summary and the H1 magnitude."""
        out = {
            "method": self.method,
            "distance_m": self.distance_m.tolist(),
            "image": self.image.tolist(),
            "features_m": self.features_m,
            "feature_uncertainty_m": [f.uncertainty_m for f in self.features],
            "features": [f.to_json() for f in self.features],
            "impedance_relative": self.impedance_relative.tolist(),
            "wave_speed_m_s": self.wave_speed_m_s,
            "wave_speed_from": self.wave_speed_from,
            "resolution_m": self.resolution_m,
            "bandwidth_hz": self.bandwidth_hz,
            "fs_hz": self.fs_hz,
            "duration_s": self.duration_s,
            "length_m": self.length_m,
            "source": self.source,
            "input": {"name": self.input_name, "unit": self.input_unit},
            "output": {"name": self.output_name, "unit": self.output_unit},
        }
        if self.method == "transfer":
            out["coherence"] = self.coherence_summary()
            out["transfer"] = {
                "frequency_hz": self.frequency_hz.tolist(),
                "magnitude": self.transfer_magnitude.tolist(),
                "coherence": self.coherence.tolist(),
            }
        if self.truth:
            out["truth"] = {k: _plain(v) for k, v in self.truth.items()}
        out.update({k: _plain(v) for k, v in self.details.items()})
        return out

    def to_dataframe(self):
        """One row per distance: ``distance_m``, ``image``, ``impedance_relative``; the
        features in ``attrs["features_m"]``."""
        import pandas as pd

        frame = pd.DataFrame(
            {
                "distance_m": self.distance_m,
                "image": self.image,
                "impedance_relative": self.impedance_relative,
            }
        )
        frame.attrs["features_m"] = self.features_m
        frame.attrs["method"] = self.method
        return frame

    def summary(self, units: str | None = None) -> str:
        """The findings: each feature with its impedance step and uncertainty, then how the
        image was made (method, wave speed, resolution, record, coherence).

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of the distances; None for the case's.
        """
        u = self.display_units(units)
        found = "; ".join(f.text(u) for f in self.features) or "no reflector stands out"
        lines = [heading(self, found)]
        lines.append(
            f"  {self.method}: {METHOD_TITLES[self.method]} of {self.source} "
            f"({self.duration_s:.4g} s at {self.fs_hz:.4g} Hz)"
        )
        lines.append(
            f"  wave speed {self.wave_speed_m_s:.5g} m/s ({self.wave_speed_from}); resolution "
            f"{_three_digits(self.resolution_m, u)} one-way (max of 2cΔt and c/(2B), "
            f"B = {self.bandwidth_hz:.3g} Hz); distances one-way from the sensor"
        )
        coherence = self.coherence_summary()
        if coherence is not None:
            lines.append(
                f"  coherence {coherence['mean_in_band']:.2f} on average up to "
                f"{self.bandwidth_hz:.3g} Hz ({self.n_averages} segments)"
            )
        if "relative_misfit" in self.details:
            lines.append(
                f"  inversion: relative misfit {self.details['relative_misfit']:.3g}, "
                f"{self.details.get('n_iterations')} iterations"
                + ("" if self.details.get("converged") else " (not converged)")
            )
        truth = self.truth.get("features_m")
        if truth:
            shown = ", ".join(length_text(float(x), u) for x in truth)
            lines.append(f"  synthetic truth: reflectors at {shown}")
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """The image against distance with the picked features and their uncertainty (Shor
        2016 Fig. 6.13-6.27 style), the impedance profile, and for ``transfer`` |H| and the
        coherence against frequency.

        Parameters
        ----------
        ax : sequence of matplotlib.axes.Axes, optional
            Two Axes (image, impedance), four for ``transfer`` (adding |H| and coherence); a
            new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Unit system of the distances; None for the case's.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.image import plot_image

        return plot_image(self, ax=ax, units=self.display_units(units))


def _three_digits(value_m: float, units: str) -> str:
    """A length with three significant digits in the unit system's length unit."""
    from drillwave.results import length_unit
    from drillwave.units import from_si

    unit = length_unit(units)
    return f"{float(from_si(float(value_m), 'length', unit)):.3g} {unit}"


def _plain(value):
    """A value as JSON-ready plain Python (arrays to lists, numpy scalars to floats)."""
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_plain(v) for v in value]
    return value


__all__ = ["METHOD_TITLES", "Feature", "ImageResult", "distance_text"]
