"""Figures of the high-frequency analysis: frequency intensity maps (Shor 2016 Fig. 4.12–4.14)."""

from __future__ import annotations

import numpy as np

from drillwave.plot.axes import (
    axis_label,
    check_units,
    depth_downwards,
    figure_and_axes,
    length_unit,
    to_display,
    unit_names,
)
from drillwave.results import length_text


def sensor_title(result, units: str = "si") -> str:
    """Where a map's sensor is, for a title: ``the bit``, ``the surface``, ``MD 7000 ft``,
    ``100 ft above the bit`` (the result's ``sensor_label`` in ``units``).

    Parameters
    ----------
    result : SpectraResult or FormationSpectraResult
        Of :mod:`drillwave.analysis.spectra`.
    units : {'si', 'oilfield'}
        Unit system of the length.

    Returns
    -------
    str
    """
    where = result.sensor_label(check_units(units))
    return f"the {where}" if where in ("bit", "surface") else where


def plot_spectra(result, ax=None, units: str = "si"):
    """Intensity map: frequency (x) against bit depth (y, down), log colour scale.

    Natural frequencies, where computed, are drawn as white dots. With a single bit depth the
    magnitude is drawn as a curve against frequency instead.

    Parameters
    ----------
    result : drillwave.analysis.spectra.SpectraResult
        The map.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    units : {'si', 'oilfield'}
        Display unit of the bit depth and of the sensor's place in the title (m or ft); the
        data stay SI.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from matplotlib.colors import LogNorm

    lu = length_unit(units)
    fig, ax = figure_and_axes(ax, figsize=(8, 6), constrained_layout=True)
    depth = to_display(result.bit_depth_m, "length", lu)
    mag = np.where(result.magnitude > 0, result.magnitude, np.nan)
    finite = mag[np.isfinite(mag)]
    norm = LogNorm(vmin=finite.min(), vmax=finite.max()) if finite.size else None
    if depth.size > 1:
        mesh = ax.pcolormesh(result.frequency_hz, depth, mag, norm=norm, shading="nearest")
        depth_downwards(ax)
        for d, f in zip(depth, result.natural_frequencies_hz, strict=True):
            f = np.asarray(f)
            ax.plot(f, np.full(f.shape, d), ".", color="white", markersize=2)
        fig.colorbar(mesh, ax=ax, label=f"|{result.quantity}| [{result.unit}]")
        ax.set_ylabel(axis_label("bit depth", lu))
        title = f"{result.motion} {result.quantity} at {sensor_title(result, units)}"
    else:
        ax.semilogy(result.frequency_hz, mag[0])
        ax.set_ylabel(f"|{result.quantity}| [{result.unit}]")
        title = (
            f"{result.motion} {result.quantity} at {sensor_title(result, units)}, "
            f"bit at {length_text(result.bit_depth_m[0], units)}"
        )
    ax.set_xlabel("frequency [Hz]")
    ax.set_title(title)
    return fig


def plot_formation_spectra(result, ax=None, units: str = "si"):
    """One curve per formation, magnitude (log) against frequency.

    Parameters
    ----------
    result : drillwave.analysis.spectra.FormationSpectraResult
        Responses per formation.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    units : {'si', 'oilfield'}
        Unit of the stiffnesses in the legend (N/m or lbf/in) and of the lengths in the title
        (m or ft); the data stay SI.

    Returns
    -------
    matplotlib.figure.Figure
    """
    ku = unit_names(units)["stiffness"]
    fig, ax = figure_and_axes(ax, figsize=(8, 5), constrained_layout=True)
    for label, mag in result.magnitude.items():
        k = to_display(result.stiffness_n_per_m[label], "stiffness", ku)
        ax.semilogy(result.frequency_hz, mag, label=f"{label} ({k:.3g} {ku})")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel(f"|{result.quantity}| [{result.unit}]")
    ax.set_title(
        f"{result.motion} {result.quantity} at {sensor_title(result, units)}, "
        f"bit at {length_text(result.bit_depth_m, units)}"
    )
    ax.legend()
    return fig
