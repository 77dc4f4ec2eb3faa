"""Figure of the natural modes of a string: mode shapes against MD."""

from __future__ import annotations

from drillwave.plot.axes import (
    axis_label,
    depth_downwards,
    figure_and_axes,
    length_unit,
    light_grid,
    small_legend,
    to_display,
)


def plot_modes(result, ax=None, units: str = "si"):
    """Mode shapes against MD (MD downwards), one line per mode.

    Parameters
    ----------
    result : drillwave.analysis.modes.ModesResult
        Natural frequencies and mode shapes.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    units : {'si', 'oilfield'}
        Display unit of MD (m or ft); the data stay SI.

    Returns
    -------
    matplotlib.figure.Figure
    """
    lu = length_unit(units)
    fig, ax = figure_and_axes(ax, figsize=(6, 7), constrained_layout=True)
    md = to_display(result.md_m, "length", lu)
    shapes = zip(result.frequencies_hz, result.mode_shapes, strict=True)
    for i, (f, shape) in enumerate(shapes):
        ax.plot(shape, md, lw=1.3, label=f"mode {i + 1}: {f:.4g} Hz")
    ax.axvline(0.0, color="0.5", lw=0.8)
    ax.set_xlim(-1.05, 1.05)
    ax.set_xlabel("normalised " + ("axial displacement" if result.motion == "axial" else "twist"))
    ax.set_ylabel(axis_label("MD", lu))
    depth_downwards(ax)
    light_grid(ax)
    small_legend(ax)
    title = f"{result.motion.capitalize()} modes (top {result.top}, bit {result.bit})"
    if result.case_name:
        title = f"{result.case_name}: {title}"
    ax.set_title(title)
    return fig
