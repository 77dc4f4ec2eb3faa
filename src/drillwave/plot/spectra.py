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
    wrapped_title,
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


def spectra_title(result, units: str = "si", bit_depth_m: float | None = None) -> str:
    """A spectra figure's title: the case, what is shown where (and the bit depth of a single
    curve), then on a second line the boundaries and the damping the result was computed with.

    ``"vibounce: axial acceleration at the bit, bit at 8484.25 ft\ntop rig, bit rock;
    damping: constant"``.

    Parameters
    ----------
    result : SpectraResult or FormationSpectraResult
        Of :mod:`drillwave.analysis.spectra`.
    units : {'si', 'oilfield'}
        Unit system of the lengths.
    bit_depth_m : float, optional
        The one bit depth shown [m]; None for a map over bit depths.

    Returns
    -------
    str
    """
    head = f"{result.motion} {result.quantity} at {sensor_title(result, units)}"
    if bit_depth_m is not None:
        head += f", bit at {length_text(bit_depth_m, units)}"
    if result.case_title:
        head = f"{result.case_title}: {head}"
    assumptions = result.assumptions_text(units, figure=True)
    return wrapped_title(f"{head}\n{assumptions}" if assumptions else head, 85)


def zero_text(result) -> str:
    """What a blank spectra figure says: ``|acceleration| is zero at every frequency: the top
    is fixed (it does not move)``, or without the reason when no boundary explains it.

    Parameters
    ----------
    result : SpectraResult or FormationSpectraResult
        Its ``zero_reason()`` (:meth:`drillwave.analysis.spectra.BitExcitation.zero_reason`).

    Returns
    -------
    str
    """
    why = result.zero_reason()
    text = f"|{result.quantity}| is zero at every frequency"
    return f"{text}:\n{why}" if why else text


def _blank(ax, result) -> None:
    ax.text(
        0.5,
        0.5,
        zero_text(result),
        transform=ax.transAxes,
        ha="center",
        va="center",
        color="tab:red",
    )


def plot_spectra(result, ax=None, units: str = "si"):
    """Intensity map: frequency (x) against bit depth (y, down), log colour scale.

    Natural frequencies, where computed, are drawn as white dots. With a single bit depth the
    magnitude is drawn as a curve against frequency instead. The colour bar (or the curve's
    axis) says what the magnitudes are per: ``per unit force at the bit [m/s^2 per N]``, or
    the force they are for (:meth:`~drillwave.analysis.spectra.BitExcitation.magnitude_label`).
    The title names the case and, on a second line, the boundaries and the damping
    (:func:`spectra_title`). A map that is zero everywhere (a fixed top seen from the surface,
    a free bit's force) says so in the middle of the axes (:func:`zero_text`).

    Parameters
    ----------
    result : drillwave.analysis.spectra.SpectraResult
        The map.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    units : {'si', 'oilfield'}
        Display unit of the bit depth and of the sensor's place in the title (m or ft) and
        of the magnitudes (ft/s^2 per lbf in an oilfield figure,
        :meth:`~drillwave.analysis.spectra.BitExcitation.shown_magnitude_unit`); the data
        stay SI.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from matplotlib.colors import LogNorm

    lu = length_unit(units)
    fig, ax = figure_and_axes(ax, figsize=(8, 6), constrained_layout=True)
    depth = to_display(result.bit_depth_m, "length", lu)
    scale = result.magnitude_scale(units)  # SI to the unit of the label
    mag = np.where(result.magnitude > 0, result.magnitude * scale, np.nan)
    finite = mag[np.isfinite(mag)]
    norm = LogNorm(vmin=finite.min(), vmax=finite.max()) if finite.size else None
    label = result.magnitude_label(units)
    if depth.size > 1:
        mesh = ax.pcolormesh(result.frequency_hz, depth, mag, norm=norm, shading="nearest")
        depth_downwards(ax)
        for d, f in zip(depth, result.natural_frequencies_hz, strict=True):
            f = np.asarray(f)
            ax.plot(f, np.full(f.shape, d), ".", color="white", markersize=2)
        fig.colorbar(mesh, ax=ax, label=label)
        ax.set_ylabel(axis_label("bit depth", lu))
        title = spectra_title(result, units)
    else:
        ax.semilogy(result.frequency_hz, mag[0])
        ax.set_ylabel(label)
        title = spectra_title(result, units, float(result.bit_depth_m[0]))
    if not finite.size:
        _blank(ax, result)
    ax.set_xlabel("frequency [Hz]")
    ax.set_title(title)
    return fig


def plot_formation_spectra(result, ax=None, units: str = "si"):
    """One curve per formation, magnitude (log) against frequency.

    Parameters
    ----------
    result : drillwave.analysis.spectra.FormationSpectraResult
        Responses per formation; the axis label, title and a blank figure as
        :func:`plot_spectra`'s.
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
    blank = True
    scale = result.magnitude_scale(units)  # SI to the unit of the label
    for label, mag in result.magnitude.items():
        k = to_display(result.stiffness_n_per_m[label], "stiffness", ku)
        shown = np.where(np.asarray(mag) > 0, np.asarray(mag) * scale, np.nan)
        blank = blank and not np.any(np.isfinite(shown))
        ax.semilogy(result.frequency_hz, shown, label=f"{label} ({k:.3g} {ku})")
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel(result.magnitude_label(units))
    ax.set_title(spectra_title(result, units, float(result.bit_depth_m)))
    if blank:
        _blank(ax, result)
    ax.legend()
    return fig
