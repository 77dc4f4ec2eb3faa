"""Figures of the frequency-domain controller analyses: reflectivity and sensitivity of a case's
controllers (Shor 2016 Fig. 5.36–5.37), the top-drive inertia's reflection and transmission
(Fig. 6.3–6.4) and the reflectivity at the string's modes along depth (§5.7.3)."""

from __future__ import annotations

import numpy as np

from drillwave.plot.axes import (
    axis_label,
    check_units,
    figure_and_panels,
    length_unit,
    light_grid,
    small_legend,
    to_display,
    wrapped_title,
)


def _curves(result, rows, reflectivity_ax, sensitivity_ax) -> None:
    f = result.frequency_hz
    for i in rows:
        name = result.names[i]
        line = reflectivity_ax.semilogx(f, result.reflectivity[i], lw=1.2, label=name)[0]
        sensitivity_ax.semilogx(f, result.sensitivity[i], lw=1.2, color=line.get_color())
    reflectivity_ax.axhline(1.0, color="k", lw=0.7, ls=":")
    sensitivity_ax.axhline(2.0, color="k", lw=0.7, ls=":")
    reflectivity_ax.set_ylabel("power reflectivity R [-]")
    sensitivity_ax.set_ylabel("sensitivity |S| [-]")
    for ax in (reflectivity_ax, sensitivity_ax):
        ax.set_xlabel(axis_label("frequency", "Hz"))
        light_grid(ax)
    small_legend(reflectivity_ax)


def plot_controllers(result, ax=None, units: str = "si"):
    """R and |S| of every controller against frequency, side by side (Fig. 5.36–5.37).

    Parameters
    ----------
    result : drillwave.analysis.controllers.ControllersResult
        The curves.
    ax : sequence of two matplotlib.axes.Axes, optional
        Axes for R and |S|; a new figure when omitted, with a row for the PI-type controllers
        and a row for those with a torque observer when the result has both.
    units : {'si', 'oilfield'}
        Accepted for the protocol (frequencies and ratios are the same in both).

    Returns
    -------
    matplotlib.figure.Figure
    """
    check_units(units)
    title = f"{result.case_title}: top-drive reflectivity and sensitivity".lstrip(": ")
    if ax is not None:
        fig, (left, right) = figure_and_panels(ax, 2, "reflectivity, sensitivity")
        _curves(result, range(len(result.names)), left, right)
        left.set_title(title)
        return fig
    observers = result.observers
    groups = [
        ("PI-type controllers (Fig. 5.36)", [i for i, o in enumerate(observers) if not o]),
        ("torque observers (Fig. 5.37)", [i for i, o in enumerate(observers) if o]),
    ]
    groups = [(label, rows) for label, rows in groups if rows]
    import matplotlib.pyplot as plt

    fig, panels = plt.subplots(
        len(groups), 2, figsize=(11, 3.8 * len(groups)), squeeze=False, constrained_layout=True
    )
    for (label, rows), (left, right) in zip(groups, panels, strict=True):
        _curves(result, rows, left, right)
        left.set_title(label, fontsize="medium")
    fig.suptitle(title)
    return fig


def plot_top_drive_inertia(result, ax=None, units: str = "si"):
    """Reflection and transmission of the top drive's inertia against frequency, without and
    with the velocity-dependent friction (Fig. 6.3–6.4).

    Left: the amplitude reflection Γ of eq. 6.12 (its real part, −1 for a free end to +1 for
    a rigid one; its magnitude) and the speed transmission |1 − Γ|; right: the power
    reflectivity |Γ|² and the power the top drive absorbs, 1 − |Γ|².

    Parameters
    ----------
    result : drillwave.analysis.top_drive_inertia.TopDriveInertiaResult
        The curves.
    ax : sequence of two matplotlib.axes.Axes, optional
        Axes for the amplitude and the power panels of the case with friction; a new figure
        (two rows: without, with friction) when omitted.
    units : {'si', 'oilfield'}
        Accepted for the protocol (inertias are in kg·m², frequencies in Hz in both).

    Returns
    -------
    matplotlib.figure.Figure
    """
    check_units(units)
    f = result.frequency_hz
    rows = [(0, "inertia only (Fig. 6.3)"), (1, "with velocity-dependent friction (Fig. 6.4)")]
    if ax is not None:
        fig, panels = figure_and_panels(ax, 2, "amplitude, power")
        panel_rows = [(rows[1], panels)]
    else:
        import matplotlib.pyplot as plt

        fig, grid = plt.subplots(2, 2, figsize=(11, 7.5), constrained_layout=True, sharex=True)
        panel_rows = list(zip(rows, grid, strict=True))
    for (k, label), (left, right) in panel_rows:
        gamma = result.reflection[k]
        for j, inertia in enumerate(result.inertias_kg_m2):
            name = f"{inertia:g} kg·m²"
            line = left.semilogx(f, gamma[j].real, lw=1.2, label=f"Re Γ, {name}")[0]
            color = line.get_color()
            left.semilogx(f, np.abs(1.0 - gamma[j]), lw=1.0, ls="--", color=color)
            right.semilogx(f, np.abs(gamma[j]) ** 2, lw=1.2, color=color, label=name)
            right.semilogx(f, 1.0 - np.abs(gamma[j]) ** 2, lw=1.0, ls="--", color=color)
        friction = result.viscous_nm_s_per_rad if k == 1 else 0.0
        left.set_title(f"{label}, b = {friction:g} N·m·s/rad", fontsize="medium")
        left.set_ylabel("Re Γ (solid), speed transmission |1 − Γ| (dashed)")
        right.set_ylabel("|Γ|² (solid), absorbed 1 − |Γ|² (dashed)")
        for a in (left, right):
            a.set_xlabel(axis_label("frequency", "Hz"))
            light_grid(a)
        small_legend(right)
    z0 = result.pipe_mobility_rad_per_nm_s
    fig.suptitle(
        wrapped_title(
            f"{result.case_title + ': ' if result.case_title else ''}top-drive inertia against a "
            f"pipe of z0 = {z0:.4g} rad/(N·m·s) (Z = {1 / z0:.4g} N·m·s/rad), eq. 6.12-6.13"
        )
    )
    return fig


def plot_assessment(result, ax=None, units: str = "si"):
    """The string's modes against bit depth, and the reflectivity at each: the controller's
    and that of a PI retuned at each depth (Shor 2016 §5.7.3).

    Parameters
    ----------
    result : drillwave.analysis.assessment.AssessmentResult
        The assessment.
    ax : sequence of two matplotlib.axes.Axes, optional
        Axes for the modes and the reflectivities; a new figure when omitted.
    units : {'si', 'oilfield'}
        Unit system of the depth axis.

    Returns
    -------
    matplotlib.figure.Figure
    """
    unit = length_unit(check_units(units))
    fig, (left, right) = figure_and_panels(
        ax, 2, "modes, reflectivity", figsize=(11, 4.5), constrained_layout=True
    )
    depth = to_display(result.bit_depth_m, "length", unit)
    for k in range(result.mode_frequency_hz.shape[1]):
        line = left.plot(depth, result.mode_frequency_hz[:, k], marker=".", label=f"mode {k + 1}")
        color = line[0].get_color()
        right.plot(
            depth,
            result.reflectivity[:, k],
            color=color,
            marker=".",
            label=f"{result.controller}, mode {k + 1}",
        )
        if result.retuned_reflectivity is not None:
            right.plot(
                depth,
                result.retuned_reflectivity[:, k],
                color=color,
                ls="--",
                label=f"retuned PI, mode {k + 1}",
            )
    left.set_ylabel(axis_label("natural frequency (top fixed)", "Hz"))
    right.set_ylabel("power reflectivity R at the mode [-]")
    right.axhline(1.0, color="k", lw=0.7, ls=":")
    for a in (left, right):
        a.set_xlabel(axis_label("bit depth", unit))
        light_grid(a)
        small_legend(a)
    title = f"controller {result.controller} at the string's modes"
    left.set_title(f"{result.case_title}: {title}" if result.case_title else title)
    return fig
