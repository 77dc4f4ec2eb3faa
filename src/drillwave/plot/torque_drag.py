"""Figures for soft-string torque and drag: profiles along MD and the broomstick chart."""

from __future__ import annotations

import numpy as np

from drillwave.errors import InputError
from drillwave.units import display_units, from_si

_MODE_STYLE = {
    "trip_out": ("tab:red", "trip out"),
    "trip_in": ("tab:blue", "trip in"),
    "rotating": ("tab:green", "rotating off bottom"),
    "rotating_on_bottom": ("tab:olive", "rotating on bottom"),
    "sliding": ("tab:purple", "sliding"),
}


def _units(units: str) -> dict[str, str]:
    if units not in ("si", "oilfield"):
        raise InputError(f"units '{units}' is not one of si, oilfield", where="units")
    shown = dict(display_units(units))
    shown["force_per_length"] = "lbf/ft" if units == "oilfield" else "N/m"
    return shown


def plot_torque_drag(result, ax=None, units: str = "si"):
    """Tension, normal force per length and torque against MD, one panel each.

    Parameters
    ----------
    result : drillwave.mechanics.torque_drag.TorqueDragResult
    ax : sequence of three matplotlib Axes, optional
    units : {'si', 'oilfield'}

    Returns
    -------
    matplotlib.figure.Figure
    """
    u = _units(units)
    if ax is None:
        import matplotlib.pyplot as plt

        fig, axes = plt.subplots(1, 3, sharey=True, figsize=(12, 6), constrained_layout=True)
    else:
        axes = list(ax)
        if len(axes) != 3:
            raise InputError("ax must be three Axes (tension, normal force, torque)", where="ax")
        fig = axes[0].figure
    md = from_si(result.md_m, "length", u["length"])
    emd = from_si(result.element_md_m, "length", u["length"])
    for mode in result.modes:
        color, label = _MODE_STYLE[mode]
        axes[0].plot(
            from_si(result.tension_n[mode], "force", u["force"]), md, color=color, label=label
        )
        per_length = result.normal_force_n[mode] / result.length_m
        axes[1].plot(
            from_si(per_length, "stiffness", u["force_per_length"]), emd, color=color, label=label
        )
        if mode in ("rotating", "rotating_on_bottom"):
            axes[2].plot(
                from_si(result.torque_nm[mode], "torque", u["torque"]), md, color=color, label=label
            )
    axes[0].axvline(0.0, color="0.5", lw=0.8)
    axes[0].set_xlabel(f"axial force [{u['force']}] (tension +)")
    axes[1].set_xlabel(f"normal force per length [{u['force_per_length']}]")
    axes[2].set_xlabel(f"torque [{u['torque']}]")
    axes[0].set_ylabel(f"MD [{u['length']}]")
    for a in axes:
        a.grid(True, alpha=0.3)
    if not axes[0].yaxis_inverted():
        axes[0].invert_yaxis()
    axes[0].legend(loc="best", fontsize="small")
    fig.suptitle("Soft-string torque and drag")
    return fig


def plot_broomstick(result, ax=None, units: str = "si"):
    """Broomstick chart: hookload against bit depth, one line per friction factor and mode.

    Parameters
    ----------
    result : drillwave.mechanics.torque_drag.BroomstickResult
    ax : matplotlib Axes, optional
    units : {'si', 'oilfield'}

    Returns
    -------
    matplotlib.figure.Figure
    """
    u = _units(units)
    if ax is None:
        import matplotlib.pyplot as plt

        fig, ax = plt.subplots(figsize=(7, 7), constrained_layout=True)
    else:
        fig = ax.figure
    depth = from_si(result.bit_depth_m, "length", u["length"])
    order = np.argsort(depth)
    factors = result.friction_factors
    for mode in result.modes:
        color, label = _MODE_STYLE[mode]
        loads = from_si(result.hookload_n[mode], "force", u["force"])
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
    ax.set_xlabel(f"hookload [{u['force']}]")
    ax.set_ylabel(f"bit depth [{u['length']}]")
    if not ax.yaxis_inverted():
        ax.invert_yaxis()
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize="small")
    title = "Broomstick chart (friction factors labelled)"
    if result.cased_factor_fixed is not None:
        title += f", cased μ = {result.cased_factor_fixed:g}"
    ax.set_title(title)
    return fig
