"""Figures of the axial oscillation tool: response along MD, placement map and benefit."""

from __future__ import annotations

import numpy as np

from drillwave.plot.axes import (
    axis_label,
    depth_downwards,
    figure_and_axes,
    figure_and_panels,
    length_unit,
    light_grid,
    to_display,
    unit_names,
)


def plot_aot_response(result, ax=None, units: str = "si"):
    """Five panels against MD and a 3-D well-path inset (Shor 2016 Fig. 4.3 / 4.21).

    Displacement amplitude; force amplitude with the static-friction limit ``μ_s F_n``
    (elements in dynamic friction shaded); OD/ID; normal force per element; inclination. The
    AOTs' MDs are dotted lines on every panel.

    Parameters
    ----------
    result : drillwave.analysis.aot.response.AotResponse
        The string's response to its AOTs.
    ax : sequence of five matplotlib.axes.Axes, optional
        Where to draw (no inset then); a new figure when omitted.
    units : {'si', 'oilfield'}
        MD in m or ft, displacement and diameters in mm or in, forces in kN or klbf.

    Returns
    -------
    matplotlib.figure.Figure
    """
    names = unit_names(units)
    lu, du, fu = names["length"], names["diameter"], names["force"]
    new = ax is None
    fig, axes = figure_and_panels(
        ax, 5, "displacement, force, OD/ID, normal force, inclination", figsize=(15, 7), sharey=True
    )
    md = to_display(result.md_m, "length", lu)
    emd = to_display(result.element_md_m, "length", lu)
    force = to_display(result.element_force_n, "force", fu)
    limit_n = (
        result.static_friction * result.normal_force_n
        if result.friction_limit_n is None
        else result.friction_limit_n
    )
    limit = to_display(limit_n, "force", fu)
    axes[0].plot(to_display(result.displacement_m, "length", du), md, color="tab:green")
    axes[0].set_xlabel(axis_label("|U|", du))
    axes[0].set_ylabel(axis_label("MD", lu))
    axes[1].plot(force, emd, label="|F|")
    per = "μs Fn" if result.criterion == "element" else "μs N′ L_ref"
    axes[1].plot(limit, emd, "--", color="tab:red", label=per)
    axes[1].fill_betweenx(
        emd, 0, force, where=result.dynamic, color="tab:blue", alpha=0.2, label="dynamic"
    )
    axes[1].set_xlabel(f"force [{fu}] (dynamic {100 * result.dynamic_fraction:.0f} %)")
    axes[1].legend(loc="lower right", fontsize="small")
    axes[2].step(to_display(result.od_m, "length", du), emd, where="mid", label="OD")
    axes[2].step(to_display(result.id_m, "length", du), emd, where="mid", label="ID")
    axes[2].set_xlabel(axis_label("OD / ID", du))
    axes[2].legend(loc="lower right", fontsize="small")
    axes[3].plot(to_display(result.normal_force_n, "force", fu), emd, color="tab:brown")
    axes[3].set_xlabel(axis_label("normal force per element", fu))
    axes[4].plot(result.inclination_deg, md, color="k")
    axes[4].set_xlabel("inclination [deg]")
    for a in axes:
        for aot_md in result.aot_md_m:
            a.axhline(to_display(aot_md, "length", lu), color="tab:green", lw=0.8, ls=":")
        light_grid(a)
    depth_downwards(axes[0])
    fig.suptitle(
        f"{_case(result)}AOT response, bit at {to_display(result.bit_depth_m, 'length', lu):.0f} "
        f"{lu}, "
        + ", ".join(f"{f:g} Hz" for f in result.aot_frequency_hz)
        + f"; {_assumptions(result)}"
    )
    if new:
        fig.subplots_adjust(left=0.2)
        _well_path_inset(fig, result, lu)
    return fig


def _well_path_inset(fig, result, lu: str) -> None:
    """3-D well path with the AOT nodes, top left of ``fig``."""
    inset = fig.add_axes([0.0, 0.55, 0.17, 0.3], projection="3d")
    east = to_display(result.east_m, "length", lu)
    north = to_display(result.north_m, "length", lu)
    tvd = to_display(result.tvd_m, "length", lu)
    inset.plot(east, north, tvd, color="tab:red", lw=1)
    for node in result.aot_nodes:
        inset.scatter([east[node]], [north[node]], [tvd[node]], color="tab:green", s=20)
    inset.invert_zaxis()
    inset.set_xticks([])
    inset.set_yticks([])
    inset.set_zticks([])
    inset.set_title("well path", fontsize="small")


def plot_aot_placement(result, ax=None, units: str = "si"):
    """The placement map (distance × bit depth, colour = dynamic fraction) with the best distance.

    Parameters
    ----------
    result : drillwave.analysis.aot.placement.AotPlacementResult
        The map.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    units : {'si', 'oilfield'}
        Display units of the distances and depths (m or ft); the data stay SI.

    Returns
    -------
    matplotlib.figure.Figure
    """
    lu = length_unit(units)
    fig, ax = figure_and_axes(ax, figsize=(7, 6))
    dist = to_display(result.aot_distance_m, "length", lu)
    depth = to_display(result.bit_depth_m, "length", lu)
    mesh = ax.pcolormesh(
        dist,
        depth,
        100 * result.dynamic_fraction,
        shading="nearest",
        cmap="viridis",
        vmin=0,
        vmax=100,
    )
    fig.colorbar(mesh, ax=ax, label="string in dynamic friction [%]")
    ax.plot(to_display(result.best_distance_m, "length", lu), depth, "w.-", label="best")
    ax.set_xlabel(axis_label("AOT distance above the bit", lu))
    ax.set_ylabel(axis_label("bit depth", lu))
    depth_downwards(ax)
    ax.legend(loc="lower right")
    ax.set_title(
        f"{_case(result)}AOT placement ({result.aot_frequency_hz:g} Hz, move: {result.move})\n"
        f"{_assumptions(result)}",
        fontsize="medium",
    )
    return fig


def plot_aot_benefit(result, ax=None, units: str = "si"):
    """Bars of WOB at the bit and surface hookload, without and with the tool.

    Parameters
    ----------
    result : drillwave.analysis.aot.benefit.AotBenefit
        WOB and hookload with and without the AOT.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    units : {'si', 'oilfield'}
        Display unit of the forces (kN or klbf); the data stay SI.

    Returns
    -------
    matplotlib.figure.Figure
    """
    fu = unit_names(units)["force"]
    fig, ax = figure_and_axes(ax, figsize=(6, 4))
    labels = ["WOB (same slack-off)", "hookload (case WOB)"]
    without = to_display([result.wob_without_n, result.hookload_without_n], "force", fu)
    with_ = to_display([result.wob_with_n, result.hookload_with_n], "force", fu)
    x = np.arange(2)
    ax.bar(x - 0.2, without, 0.4, label="without AOT")
    ax.bar(x + 0.2, with_, 0.4, label="with AOT")
    ax.set_xticks(x, labels)
    ax.set_ylabel(axis_label("force", fu))
    ax.legend()
    title = (
        f"{_case(result)}AOT benefit while sliding ({100 * result.dynamic_fraction:.0f} % dynamic)"
    )
    if result.response is not None:
        title += f"\n{_assumptions(result.response)}"
    ax.set_title(title, fontsize="medium")
    return fig


def _case(result) -> str:
    """``"<case>: "`` or nothing."""
    name = getattr(result, "case_title", "")
    return f"{name}: " if name else ""


def _assumptions(result) -> str:
    """Criterion, force model and Coulomb amplitude rule of an AOT result, short."""
    criterion = "μs N′ per stand" if result.criterion == "stand" else "μs Fn per element"
    force = "force pair on the shock sub" if result.force_model == "pair" else "point force"
    if getattr(result, "fixed_amplitude_m", None) is None:
        amplitude = "no Coulomb damping"
    elif result.amplitude == "fixed":
        amplitude = "Coulomb at the assumed amplitude"
    else:
        amplitude = "self-consistent Coulomb amplitude"
    return f"{criterion}, {force}, {amplitude}"
