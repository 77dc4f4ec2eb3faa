"""Figures for soft-string torque and drag: profiles along MD and the broomstick chart."""

from __future__ import annotations

import numpy as np

from drillwave.plot.axes import (
    axis_label,
    depth_downwards,
    figure_and_axes,
    figure_and_panels,
    light_grid,
    small_legend,
    to_display,
    unit_names,
)

_MODE_STYLE = {
    "trip_out": ("tab:red", "trip out"),
    "trip_in": ("tab:blue", "trip in"),
    "rotating": ("tab:green", "rotating off bottom"),
    "rotating_on_bottom": ("tab:olive", "rotating on bottom"),
    "sliding": ("tab:purple", "sliding"),
}


def plot_torque_drag(result, ax=None, units: str = "si"):
    """Tension, normal force per length and torque against MD, one panel each.

    Parameters
    ----------
    result : drillwave.mechanics.torque_drag.TorqueDragResult
        Tension, normal force and torque per mode.
    ax : sequence of three matplotlib.axes.Axes, optional
        Where to draw (tension, normal force, torque); a new figure when omitted.
    units : {'si', 'oilfield'}
        MD in m or ft, forces in kN or klbf, normal force per length in N/m or lbf/ft,
        torque in N.m or ft-lbf.

    Returns
    -------
    matplotlib.figure.Figure
    """
    u = unit_names(units)
    fig, axes = figure_and_panels(
        ax,
        3,
        "tension, normal force, torque",
        sharey=True,
        figsize=(12, 6),
        constrained_layout=True,
    )
    md = to_display(result.md_m, "length", u["length"])
    emd = to_display(result.element_md_m, "length", u["length"])
    for mode in result.modes:
        color, label = _MODE_STYLE[mode]
        axes[0].plot(
            to_display(result.tension_n[mode], "force", u["force"]), md, color=color, label=label
        )
        per_length = result.normal_force_n[mode] / result.length_m
        axes[1].plot(
            to_display(per_length, "stiffness", u["force_per_length"]),
            emd,
            color=color,
            label=label,
        )
        if mode in ("rotating", "rotating_on_bottom"):
            axes[2].plot(
                to_display(result.torque_nm[mode], "torque", u["torque"]),
                md,
                color=color,
                label=label,
            )
    axes[0].axvline(0.0, color="0.5", lw=0.8)
    axes[0].set_xlabel(f"axial force [{u['force']}] (tension +)")
    axes[1].set_xlabel(axis_label("normal force per length", u["force_per_length"]))
    axes[2].set_xlabel(axis_label("torque", u["torque"]))
    axes[0].set_ylabel(axis_label("MD", u["length"]))
    for a in axes:
        light_grid(a)
    depth_downwards(axes[0])
    small_legend(axes[0])
    fig.suptitle("Soft-string torque and drag")
    return fig


def plot_broomstick(result, ax=None, units: str = "si"):
    """Broomstick chart: hookload against bit depth, one line per friction factor and mode.

    Parameters
    ----------
    result : drillwave.mechanics.torque_drag.BroomstickResult
        Hookloads per friction factor, mode and bit depth.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    units : {'si', 'oilfield'}
        Hookload in kN or klbf, bit depth in m or ft.

    Returns
    -------
    matplotlib.figure.Figure
    """
    u = unit_names(units)
    fig, ax = figure_and_axes(ax, figsize=(7, 7), constrained_layout=True)
    depth = to_display(result.bit_depth_m, "length", u["length"])
    order = np.argsort(depth)
    factors = result.friction_factors
    for mode in result.modes:
        color, label = _MODE_STYLE[mode]
        loads = to_display(result.hookload_n[mode], "force", u["force"])
        for j, mu in enumerate(factors):
            alpha = 0.35 + 0.65 * (j + 1) / factors.size
            ax.plot(
                loads[j, order],
                depth[order],
                color=color,
                alpha=alpha,
                lw=1.2,
                label=label if j == factors.size - 1 else None,
            )
            ax.annotate(
                f"{mu:g}",
                (loads[j, order[-1]], depth[order[-1]]),
                fontsize=6,
                color=color,
                textcoords="offset points",
                xytext=(2, -2),
            )
    ax.set_xlabel(axis_label("hookload", u["force"]))
    ax.set_ylabel(axis_label("bit depth", u["length"]))
    depth_downwards(ax)
    light_grid(ax)
    small_legend(ax)
    title = "Broomstick chart (friction factors labelled)"
    if result.cased_factor_fixed is not None:
        title += f", cased μ = {result.cased_factor_fixed:g}"
    ax.set_title(title)
    return fig
