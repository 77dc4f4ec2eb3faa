"""Figures of axial attenuation along the string and of the AOT at a recorder (Shor 2016 §4.9)."""

from __future__ import annotations

import numpy as np

from drillwave.plot.axes import (
    axis_label,
    figure_and_axes,
    length_unit,
    light_grid,
    small_legend,
    to_display,
    wrapped_title,
)
from drillwave.results import length_text


def _titled(result, head: str, units: str = "si") -> str:
    """``"<case>: <head>"``, then the result's boundaries and damping (with the Coulomb
    regime and amplitude) on the next lines."""
    if result.case_title:
        head = f"{result.case_title}: {head}"
    extra = result.assumptions_text(units, figure=True)
    return wrapped_title(f"{head}\n{extra}" if extra else head, 95)


def attenuation_title(result, units: str = "si") -> str:
    """The attenuation figure's title: case, source and frequency, the sensors, then the
    boundaries and the damping (``Coulomb`` scaled per curve).

    Parameters
    ----------
    result : drillwave.analysis.attenuation.AttenuationResult
    units : {'si', 'oilfield'}
        Unit system of the sensor distances and the AOT force.

    Returns
    -------
    str
    """
    head = (
        f"{result.excitation_text(units)} at {result.frequency_hz:g} Hz, sensors "
        f"{length_text(result.upper_sensor_from_bit_m, units)} and "
        f"{length_text(result.lower_sensor_from_bit_m, units)} above the bit"
    )
    title = _titled(result, head, units)
    return title.replace("Coulomb", "Coulomb × curve scale", 1)


def recorder_title(result, units: str = "si") -> str:
    """The recorder figure's title: case, AOT frequency and force, where the recorder is
    (above or below the tool), then the boundaries and the damping.

    Parameters
    ----------
    result : drillwave.analysis.attenuation.RecorderResult
    units : {'si', 'oilfield'}
        Unit system of the recorder's distance and the force.

    Returns
    -------
    str
    """
    distance = result.recorder_from_aot_m
    side = "above" if distance >= 0 else "below"
    head = (
        f"AOT {result.force_text(units)} at {result.frequency_hz:g} Hz, recorder "
        f"{length_text(abs(distance), units)} {side} it"
    )
    return _titled(result, head, units)


def plot_attenuation(result, ax=None, units: str = "si"):
    """``Z_U/L`` against bit depth, one curve per friction level (low red → high violet).

    Parameters
    ----------
    result : drillwave.analysis.attenuation.AttenuationResult
        Attenuation per friction level.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    units : {'si', 'oilfield'}
        Display unit of the bit depth (m or ft); the data stay SI.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    lu = length_unit(units)
    fig, ax = figure_and_axes(ax, figsize=(7, 5), constrained_layout=True)
    depth = to_display(result.bit_depth_m, "length", lu)
    colors = plt.get_cmap("rainbow")(np.linspace(1.0, 0.0, max(len(result.attenuation), 2)))
    for color, (label, z) in zip(colors, result.attenuation.items(), strict=False):
        ax.plot(depth, z, color=color, label=label)
    ax.set_xlabel(axis_label("bit depth", lu))
    ax.set_ylabel("attenuation $Z_{U/L}$ = |a upper| / |a lower| [-]")
    ax.set_title(attenuation_title(result, units), fontsize=10)
    ax.legend()
    return fig


def plot_recorder(result, ax=None, units: str = "si"):
    """Acceleration at the recorder [g] against bit depth: the amplitude (peak) and the RMS
    (peak / √2, the response being harmonic), named in the legend.

    Parameters
    ----------
    result : drillwave.analysis.attenuation.RecorderResult
        Acceleration at the recorder per bit depth.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    units : {'si', 'oilfield'}
        Display unit of the bit depth and of the recorder's distance in the title (m or ft);
        the data stay SI.

    Returns
    -------
    matplotlib.figure.Figure
    """
    lu = length_unit(units)
    fig, ax = figure_and_axes(ax, figsize=(7, 5), constrained_layout=True)
    depth = to_display(result.bit_depth_m, "length", lu)
    ax.plot(depth, result.acceleration_g, color="tab:blue", label="peak (amplitude)")
    ax.plot(
        depth,
        result.acceleration_rms_g,
        color="tab:orange",
        ls="--",
        label="RMS = peak/√2 (harmonic)",
    )
    ax.set_xlabel(axis_label("bit depth", lu))
    ax.set_ylabel("axial acceleration at the recorder [g]")
    ax.set_title(recorder_title(result, units), fontsize=10)
    light_grid(ax)
    small_legend(ax)
    return fig
