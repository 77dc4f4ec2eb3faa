"""Figure of ``drillwave check``: the string as placed for the operating bit depth.

Three panels: the well path the string hangs in (TVD against the vertical section on the
closure azimuth of the bit), drawn in one colour per component with the bit marked; the
inclination against MD with each component's MD span shaded in the same colour; and the
bottom-hole assembly (the components below the last drill pipe) drawn to scale in MD as pipe
walls (OD and ID), each named. The legend names each component (kind, name, OD).
"""

from __future__ import annotations

import numpy as np

from drillwave.errors import InputError
from drillwave.plot.axes import (
    axis_label,
    depth_downwards,
    figure_and_panels,
    light_grid,
    small_legend,
    to_display,
    unit_names,
)
from drillwave.results import length_text

_PANELS = "well path, components along MD, bottom-hole assembly"

_MD_TOLERANCE_M = 1e-6
"""Nodes within this of a component's end belong to it [m]."""


def closure_azimuth_deg(north_m, east_m) -> float:
    """Azimuth of the last point seen from the first [deg, 0–360); 0 for a vertical well.

    Parameters
    ----------
    north_m, east_m : array_like, shape (n,)
        Horizontal position along the path [m].

    Returns
    -------
    float
    """
    north = np.asarray(north_m, dtype=float)
    east = np.asarray(east_m, dtype=float)
    dn, de = north[-1] - north[0], east[-1] - east[0]
    if np.hypot(dn, de) < 1e-9:
        return 0.0
    return float(np.degrees(np.arctan2(de, dn)) % 360.0)


def vertical_section_m(north_m, east_m, azimuth_deg: float) -> np.ndarray:
    """Horizontal displacement projected on an azimuth [m], from the first point.

    Parameters
    ----------
    north_m, east_m : array_like, shape (n,)
        Horizontal position along the path [m].
    azimuth_deg : float
        Azimuth of the section [deg].

    Returns
    -------
    ndarray, shape (n,)
    """
    north = np.asarray(north_m, dtype=float)
    east = np.asarray(east_m, dtype=float)
    az = np.radians(azimuth_deg)
    return (north - north[0]) * np.cos(az) + (east - east[0]) * np.sin(az)


def component_nodes(node_md_m, component) -> np.ndarray:
    """Indices of the grid nodes along one component (its ends included).

    Parameters
    ----------
    node_md_m : array_like, shape (n+1,)
        MD of each node [m].
    component : mapping
        A component of :attr:`~drillwave.analysis.check.CheckResult.components` (``md_top_m``,
        ``md_bottom_m``).

    Returns
    -------
    ndarray of int
        At least one node (the nearest, for a component of zero length such as the bit).
    """
    md = np.asarray(node_md_m, dtype=float)
    top, bottom = float(component["md_top_m"]), float(component["md_bottom_m"])
    inside = np.flatnonzero((md >= top - _MD_TOLERANCE_M) & (md <= bottom + _MD_TOLERANCE_M))
    if inside.size:
        return inside
    return np.array([int(np.argmin(np.abs(md - top)))])


def component_label(component, units: str = "si") -> str:
    """Legend label of a component: ``"collar NMDC: OD 6.5 in"``.

    Parameters
    ----------
    component : mapping
        ``kind``, ``name`` and ``od_m`` [m].
    units : {'si', 'oilfield'}
        Diameter in mm or in.

    Returns
    -------
    str
    """
    du = unit_names(units)["diameter"]
    od = to_display(component["od_m"], "length", du)
    return f"{component['kind']} {component['name']}: OD {od:g} {du}"


def bha_components(components) -> list[int]:
    """Indices of the bottom-hole assembly: the components below the last drill pipe.

    Parameters
    ----------
    components : sequence of mapping
        The placed components, top first (``kind``).

    Returns
    -------
    list of int
        All components when the string has no drill pipe, none when it ends with one.
    """
    pipes = [i for i, c in enumerate(components) if c["kind"] == "drill_pipe"]
    first = pipes[-1] + 1 if pipes else 0
    return list(range(first, len(components)))


def plot_check(result, ax=None, units: str = "si"):
    """The string as placed: well path by component, inclination along MD with the
    components' spans.

    Parameters
    ----------
    result : drillwave.analysis.check.CheckResult
        The placed string, with its well path (``node_md_m``, ``node_tvd_m``,
        ``node_north_m``, ``node_east_m``, ``node_inclination_deg``).
    ax : sequence of three matplotlib.axes.Axes, optional
        Where to draw (well path, components along MD, bottom-hole assembly); a new figure
        when omitted.
    units : {'si', 'oilfield'}
        Lengths in m or ft, diameters in mm or in; the data stay SI.

    Returns
    -------
    matplotlib.figure.Figure
        Its first axes hold one line per component of non-zero length (in string order, top
        first) and the bit marker; the second the inclination line, one shaded span per
        component of non-zero length and the bit's MD line; the third the walls of the
        bottom-hole assembly (:func:`bha_components`) against MD, one text per component
        (``kind name``, at its mid MD) and the bit's face as a line at its MD.

    Raises
    ------
    InputError
        The result carries no well path, units other than si or oilfield, or ``ax`` not three
        Axes.
    """
    shown = unit_names(units)
    lu = shown["length"]
    if result.node_md_m is None:
        raise InputError(
            f"{type(result).__name__} has no well path to draw (node_md_m is None); make it "
            "with drillwave.check",
            parameter="node_md_m",
        )

    def length(x):
        return to_display(x, "length", lu)

    md = np.asarray(result.node_md_m, dtype=float)
    tvd = np.asarray(result.node_tvd_m, dtype=float)
    azimuth = closure_azimuth_deg(result.node_north_m, result.node_east_m)
    section = vertical_section_m(result.node_north_m, result.node_east_m, azimuth)
    inclination = np.asarray(result.node_inclination_deg, dtype=float)

    fig, (ax_path, ax_md, ax_bha) = figure_and_panels(
        ax,
        3,
        _PANELS,
        figsize=(15.0, 5.5),
        constrained_layout=True,
        gridspec_kw={"width_ratios": [1.2, 1.2, 0.7]},
    )
    ax_md.plot(length(md), inclination, color="k", lw=1.2, label="inclination")
    for i, component in enumerate(result.components):
        label = component_label(component, units)
        nodes = component_nodes(md, component)
        if component["md_bottom_m"] - component["md_top_m"] > _MD_TOLERANCE_M:
            color = f"C{i % 10}"
            ax_path.plot(
                length(section[nodes]), length(tvd[nodes]), color=color, lw=2.5, label=label
            )
            ax_md.axvspan(
                length(component["md_top_m"]),
                length(component["md_bottom_m"]),
                color=color,
                alpha=0.25,
                lw=0,
            )
        else:  # the bit (no length): a marker at its node
            node = nodes[-1]
            ax_path.plot(
                [length(section[node])], [length(tvd[node])], "v", color="k", ms=7, label=label
            )
            ax_md.axvline(length(md[node]), color="k", ls=":", lw=1.0)

    depth_downwards(ax_path)
    ax_path.set_aspect("equal", adjustable="datalim")
    ax_path.set_xlabel(axis_label(f"vertical section on {azimuth:.1f}°", lu))
    ax_path.set_ylabel(axis_label("TVD", lu))
    ax_path.set_title("well path, by component")
    light_grid(ax_path)
    small_legend(ax_path)

    ax_md.set_xlim(length(md[0]), length(md[-1]))
    ax_md.set_ylim(0.0, max(5.0, float(np.max(inclination)) * 1.1))
    ax_md.set_xlabel(axis_label("MD", lu))
    ax_md.set_ylabel("inclination [deg]")
    ax_md.set_title("components along MD (shaded)")
    light_grid(ax_md)

    _draw_bha(ax_bha, result.components, units)

    title = f"String as placed, bit at {length_text(result.bit_depth_m, units)}"
    if result.case_title:
        title = f"{result.case_title}: {title}"
    fig.suptitle(title)
    return fig


def _draw_bha(ax, components, units: str) -> None:
    """The bottom-hole assembly as pipe walls (ID/2 to OD/2 either side) against MD."""
    shown = unit_names(units)
    lu, du = shown["length"], shown["diameter"]
    indices = bha_components(components)
    for i in indices:
        c = components[i]
        top, bottom = to_display([c["md_top_m"], c["md_bottom_m"]], "length", lu)
        outer = to_display(c["od_m"], "length", du) / 2.0
        inner = to_display(c["id_m"], "length", du) / 2.0
        if bottom - top <= 0:  # the bit: its face
            ax.plot([-outer, outer], [top, top], color="k", lw=3)
        else:
            color = f"C{i % 10}"
            for lo, hi in ((-outer, -inner), (inner, outer)):
                ax.fill_betweenx([top, bottom], lo, hi, color=color, alpha=0.8, lw=0.5)
        ax.text(
            1.02,
            0.5 * (top + bottom),
            f"{c['kind']} {c['name']}",
            transform=ax.get_yaxis_transform(),
            va="center",
            fontsize="x-small",
            clip_on=False,
        )
    if not indices:
        ax.text(0.5, 0.5, "no bottom-hole assembly", ha="center", transform=ax.transAxes)
    depth_downwards(ax)
    ax.set_xlabel(axis_label("radius", du))
    ax.set_ylabel(axis_label("MD", lu))
    ax.set_title("bottom-hole assembly")
    light_grid(ax)
