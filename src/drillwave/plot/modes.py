"""Figure of the natural modes of a string: mode shapes against MD."""

from __future__ import annotations

import numpy as np

from drillwave.plot.axes import (
    axis_label,
    depth_downwards,
    figure_and_axes,
    length_unit,
    light_grid,
    small_legend,
    to_display,
    wrapped_title,
)
from drillwave.results import length_text


def plot_modes(result, ax=None, units: str = "si"):
    """Mode shapes against MD (MD downwards), one line per mode.

    The legend gives each mode's undamped natural frequency and, where the result has one,
    the damped peak of the driving-point mobility that belongs to it
    (:meth:`~drillwave.analysis.modes.ModesResult.damped_peak_of_modes`); the driving point is
    marked on the shapes. The title names the case, the bit depth, the boundaries, the
    damping of the peaks with its assumptions (the Coulomb regime and amplitude) and, for a bit
    with lobes, the critical surface speeds.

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
    damped = result.damped_peak_of_modes()
    shapes = zip(result.frequencies_hz, result.mode_shapes, damped, strict=True)
    for i, (f, shape, peak) in enumerate(shapes):
        label = f"mode {i + 1}: {f:.4g} Hz"
        if np.isfinite(peak):
            label += f", damped peak {peak:.4g} Hz"
        (line,) = ax.plot(shape, md, lw=1.3, label=label)
        if np.isfinite(peak):  # the shape at the driving point, where the peak is seen
            ax.plot(
                shape[result.driving_node],
                md[result.driving_node],
                "o",
                color=line.get_color(),
                ms=4,
            )
    ax.axvline(0.0, color="0.5", lw=0.8)
    ax.set_xlim(-1.05, 1.05)
    ax.set_xlabel("normalised " + ("axial displacement" if result.motion == "axial" else "twist"))
    ax.set_ylabel(axis_label("MD", lu))
    depth_downwards(ax)
    light_grid(ax)
    small_legend(ax)
    title = f"{result.motion.capitalize()} modes, top {result.top}, bit {result.bit}"
    title += f", bit at {length_text(result.bit_depth_m, units)}"
    if result.case_name:
        title = f"{result.case_name}: {title}"
    where = result.driving_point
    if where.startswith("MD "):
        where = f"MD {length_text(float(result.md_m[result.driving_node]), units)}"
    second = (
        f"damped peaks at {where} (dots)"
        if np.any(np.isfinite(damped))
        else f"no damped peak of these modes at {where} (damped out, or it hardly moves)"
    )
    damping = result.damping_text(units, figure=True)
    if damping:
        second += f"; {damping}"
    critical = result.critical_speeds_rpm()
    if np.any(np.isfinite(critical)):
        speeds = ", ".join(f"{v:.0f}" for v in critical[np.isfinite(critical)])
        second += f"\ncritical surface speeds ({result.lobes} lobes): {speeds} rpm"
    ax.set_title(wrapped_title(f"{title}\n{second}", 75), fontsize=9)
    return fig
