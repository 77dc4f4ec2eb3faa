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


def casing_shoe_md_m(result) -> tuple[float | None, bool]:
    """The casing shoe's MD of a torque-and-drag result [m], and whether it is exact.

    A ``casing_shoe_md_m`` the result carries (exact); else the node where the friction
    factor of the elements changes once, from the cased to the open-hole factor (an element
    is cased when its midpoint is above the shoe,
    :func:`drillwave.mechanics.torque_drag.friction_per_element`), which places the shoe to
    within half an element (not exact). With equal cased and open-hole factors, or no casing,
    the friction does not show the shoe: ``(None, False)``.

    Parameters
    ----------
    result : drillwave.mechanics.torque_drag.TorqueDragResult

    Returns
    -------
    md : float or None
        [m].
    exact : bool
    """
    given = getattr(result, "casing_shoe_md_m", None)
    if given is not None:
        return (float(given), True) if given > 0 else (None, False)
    mu = np.asarray(result.friction, dtype=float)
    changes = np.flatnonzero(np.diff(mu) != 0.0)
    if changes.size != 1:
        return None, False
    return float(result.md_m[changes[0] + 1]), False


def friction_text(result, shoe_md_m: float | None) -> str:
    """``friction factors 0.2 cased, 0.3 open hole`` (or ``friction factor 0.3``) from the
    factors the result used on its elements.

    Parameters
    ----------
    result : drillwave.mechanics.torque_drag.TorqueDragResult
    shoe_md_m : float or None
        The casing shoe [m] (:func:`casing_shoe_md_m`).

    Returns
    -------
    str
    """
    mu = np.asarray(result.friction, dtype=float)
    if mu.size == 0:
        return ""
    if shoe_md_m is not None:
        cased = mu[np.asarray(result.element_md_m) < shoe_md_m]
        open_hole = mu[np.asarray(result.element_md_m) >= shoe_md_m]
        if cased.size and open_hole.size:
            return f"friction factors {cased[0]:g} cased, {open_hole[0]:g} open hole"
    values = np.unique(mu)
    if values.size == 1:
        return f"friction factor {values[0]:g}"
    return f"friction factors {values.min():g} to {values.max():g}"


def torque_drag_title(
    result, units: str = "si", shoe_md_m: float | None = None, exact: bool = True
) -> str:
    """The torque-and-drag figure's title: the case, the bit depth, the friction factors, the
    casing shoe and the WOB / bit torque of the on-bottom modes.

    Parameters
    ----------
    result : drillwave.mechanics.torque_drag.TorqueDragResult
    units : {'si', 'oilfield'}
    shoe_md_m : float or None
        The casing shoe [m].
    exact : bool
        False for a shoe read from the change of friction (``casing shoe ≈ ...``, to the
        element).

    Returns
    -------
    str
    """
    from drillwave.results import length_text

    u = unit_names(units)
    head = f"Soft-string torque and drag, bit at {length_text(result.md_m[-1], units)}"
    if result.case_title:
        head = f"{result.case_title}: {head}"
    parts = [friction_text(result, shoe_md_m)]
    if shoe_md_m is not None:
        if exact:
            parts.append(f"casing shoe at {length_text(shoe_md_m, units)}")
        else:
            md = to_display(shoe_md_m, "length", u["length"])
            parts.append(f"casing shoe ≈ {md:.0f} {u['length']} (friction change)")
    wob = to_display(float(result.wob_n), "force", u["force"])
    tob = to_display(float(result.bit_torque_nm), "torque", u["torque"])
    parts.append(f"on bottom: WOB {wob:.3g} {u['force']}, bit torque {tob:.4g} {u['torque']}")
    return head + "\n" + "; ".join(p for p in parts if p)


def plot_torque_drag(result, ax=None, units: str = "si", shoe_md_m: float | None = None):
    """Tension, normal force per length and torque against MD, one panel each.

    The axial-force panel also draws the buckling limits: minus the sinusoidal and helical
    critical compressive forces of each element (``result.buckling``; Dawson & Paslay 1984,
    Chen, Lin & Cheatham 1990, with the vertical-well limits, see
    :mod:`drillwave.mechanics.buckling`), so a mode's force left of a limit is buckled there;
    an element that cannot buckle (no clearance) has no limit. Every panel marks the casing
    shoe (:func:`casing_shoe_md_m`) where it can be told. The title names the case, the bit
    depth, the friction factors, the shoe and the on-bottom WOB and bit torque
    (:func:`torque_drag_title`).

    Parameters
    ----------
    result : drillwave.mechanics.torque_drag.TorqueDragResult
        Tension, normal force and torque per mode.
    ax : sequence of three matplotlib.axes.Axes, optional
        Where to draw (tension, normal force, torque); a new figure when omitted.
    units : {'si', 'oilfield'}
        MD in m or ft, forces in kN or klbf, normal force per length in N/m or lbf/ft,
        torque in N.m or ft-lbf.
    shoe_md_m : float, optional
        MD of the casing shoe [m] (``case.well.casing_shoe_md``) when the result does not
        show it (equal cased and open-hole friction factors); 0 for none. Default
        :func:`casing_shoe_md_m` of the result.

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
    buckling = result.buckling
    forces = np.concatenate([np.asarray(t, dtype=float) for t in result.tension_n.values()])
    helical = np.asarray(buckling.helical_n, dtype=float)
    finite = helical[np.isfinite(helical)]
    for critical, style, label in (
        (buckling.sinusoidal_n, "--", "sinusoidal buckling limit"),
        (buckling.helical_n, ":", "helical buckling limit"),
    ):
        limit = np.where(np.isfinite(critical), -np.asarray(critical, dtype=float), np.nan)
        axes[0].plot(
            to_display(limit, "force", u["force"]),
            to_display(buckling.element_md_m, "length", u["length"]),
            color="0.35",
            ls=style,
            lw=1.0,
            label=label,
        )
    # The axis spans the forces and the drill pipe's limits (the median element's helical
    # limit); the much larger limits of collars may run off its left edge.
    lo = min(float(forces.min()), -float(np.median(finite)) if finite.size else 0.0, 0.0)
    hi = max(float(forces.max()), 0.0)
    pad = 0.08 * (hi - lo) if hi > lo else 1.0
    axes[0].set_xlim(
        to_display(lo - pad, "force", u["force"]), to_display(hi + pad, "force", u["force"])
    )
    axes[0].axvline(0.0, color="0.5", lw=0.8)
    axes[0].set_xlabel(f"axial force [{u['force']}] (tension +)")
    axes[1].set_xlabel(axis_label("normal force per length", u["force_per_length"]))
    axes[2].set_xlabel(axis_label("torque", u["torque"]))
    axes[0].set_ylabel(axis_label("MD", u["length"]))
    if shoe_md_m is not None:
        shoe, exact = (float(shoe_md_m), True) if shoe_md_m > 0 else (None, False)
    else:
        shoe, exact = casing_shoe_md_m(result)
    if shoe is not None:
        shown = to_display(shoe, "length", u["length"])
        for i, a in enumerate(axes):
            label = "casing shoe" if i == 0 else None
            a.axhline(shown, color="tab:brown", ls="-.", lw=0.9, label=label)
    for a in axes:
        light_grid(a)
    depth_downwards(axes[0])
    small_legend(axes[0])
    fig.suptitle(torque_drag_title(result, units, shoe, exact), fontsize=10)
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
    deepest = float(np.max(result.bit_depth_m))
    title += f"\nbit depths to {to_display(deepest, 'length', u['length']):.0f} {u['length']}"
    if result.case_title:
        title = f"{result.case_title}: {title}"
    ax.set_title(title, fontsize=10)
    return fig
