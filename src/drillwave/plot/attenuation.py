"""Figures of axial attenuation along the string and of the AOT at a recorder (Shor 2016 §4.9)."""

from __future__ import annotations

import numpy as np

from drillwave.plot.axes import axis_label, figure_and_axes, length_unit, to_display
from drillwave.results import length_text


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
    ax.set_title(f"{result.source} source at {result.frequency_hz:g} Hz")
    ax.legend()
    return fig


def plot_recorder(result, ax=None, units: str = "si"):
    """Acceleration amplitude [g] at the recorder against bit depth.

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
    ax.plot(to_display(result.bit_depth_m, "length", lu), result.acceleration_g)
    ax.set_xlabel(axis_label("bit depth", lu))
    ax.set_ylabel("axial acceleration amplitude at the recorder [g]")
    distance = result.recorder_from_aot_m
    side = "above" if distance >= 0 else "below"
    ax.set_title(
        f"AOT at {result.frequency_hz:g} Hz, recorder {length_text(abs(distance), units)} {side} it"
    )
    return fig
