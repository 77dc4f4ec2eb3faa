"""Figure of the damping per length along the string, by source."""

from __future__ import annotations

import numpy as np

from drillwave.plot.axes import (
    axis_label,
    depth_downwards,
    figure_and_axes,
    length_unit,
    to_display,
)

_UNIT_LABEL = {"axial": "N·s/m²", "torsional": "N·m·s/m"}
"""Unit of damping per length on the axis (SI in both unit systems)."""

PARTS = ("constant", "mud", "coulomb", "total")
"""The damping sources drawn, and their sum."""


def plot_damping(result, ax=None, units: str = "si", frequency_index: int = 0):
    """Damping per length against MD (MD downwards) at one frequency, by source.

    A source that is zero everywhere is left out; the total is drawn thicker.

    Parameters
    ----------
    result : drillwave.mechanics.damping.DampingBreakdown
        Damping per length by source.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    units : {'si', 'oilfield'}
        Unit system of the MD axis (m or ft); damping is shown in SI [N·s/m²] or [N·m·s/m].
    frequency_index : int
        Which frequency of ``result.frequency_hz`` to show; default the first.

    Returns
    -------
    matplotlib.figure.Figure
    """
    lu = length_unit(units)
    fig, ax = figure_and_axes(ax)
    md = to_display(result.element_md_m, "length", lu)
    for name in PARTS:
        values = getattr(result, name)[:, frequency_index]
        if name == "total" or np.any(values):
            ax.plot(values, md, label=name, lw=2.0 if name == "total" else 1.0)
    depth_downwards(ax)
    ax.set_xlabel(f"{result.motion} damping per length [{_UNIT_LABEL[result.motion]}]")
    ax.set_ylabel(axis_label("MD", lu))
    ax.set_title(f"{result.frequency_hz[frequency_index]:.3g} Hz")
    ax.legend()
    return fig
