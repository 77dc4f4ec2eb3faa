"""Figure of the bit-bounce phase diagram (Shor 2016 Fig. 4.7–4.8)."""

from __future__ import annotations

import numpy as np

from drillwave.plot.axes import (
    check_units,
    figure_and_axes,
    light_grid,
    small_legend,
    to_display,
    unit_names,
    wrapped_title,
)
from drillwave.results import length_text

_DAMPING_UNIT = {"si": "N·s/m²", "oilfield": "lbf·s/ft²"}
_DAMPING_UNIT_NAME = {"si": "N*s/m^2", "oilfield": "lbf*s/ft^2"}


def damping_text(result, index: int, units: str = "si") -> str:
    """The total damping of one curve in a unit system: its constant level plus what the case
    adds to every level, ``"C = 50 N·s/m² + mud + Coulomb"``
    (:attr:`~drillwave.analysis.bounce.BounceResult.added_damping`).

    Parameters
    ----------
    result : drillwave.analysis.bounce.BounceResult
        The phase curves.
    index : int
        The curve (row of ``result.phase_deg``).
    units : {'si', 'oilfield'}
        Unit of the level (N·s/m² or lbf·s/ft²).

    Returns
    -------
    str
    """
    check_units(units)
    c = to_display(
        result.damping_levels_n_s_per_m2[index], "damping_per_length", _DAMPING_UNIT_NAME[units]
    )
    return f"C = {c:.3g} {_DAMPING_UNIT[units]}{result.added_damping_suffix()}"


def curve_labels(result, units: str = "si") -> list[str]:
    """Legend labels of a :class:`~drillwave.analysis.bounce.BounceResult` in a unit system.

    A damping comparison names each curve's total damping (:func:`damping_text`: the level
    plus ``mud``, ``Coulomb`` ... when the case adds them); a collar comparison at one level
    names the collar only (the damping, the same for every curve, is the legend's title,
    :func:`legend_title`).

    Parameters
    ----------
    result : drillwave.analysis.bounce.BounceResult
        The phase curves.
    units : {'si', 'oilfield'}
        Units of the damping level and the collar length in the labels.

    Returns
    -------
    list of str
        One per curve (row of ``result.phase_deg``).
    """
    check_units(units)
    labels = []
    for i in range(len(result.labels)):
        damping = damping_text(result, i, units)
        if result.collar_below_shock_sub_m is None:
            labels.append(damping)
            continue
        collar = f"{length_text(result.collar_below_shock_sub_m[i], units)} collar below shock sub"
        several = np.unique(result.damping_levels_n_s_per_m2).size > 1
        labels.append(f"{damping}, {collar}" if several else collar)
    return labels


def legend_title(result, units: str = "si") -> str | None:
    """``"damping C = 50 N·s/m² + mud"`` for a collar comparison at one level (every curve's
    damping), None otherwise (the labels carry it).

    Parameters
    ----------
    result : drillwave.analysis.bounce.BounceResult
    units : {'si', 'oilfield'}

    Returns
    -------
    str or None
    """
    if result.collar_below_shock_sub_m is None:
        return None
    if np.unique(result.damping_levels_n_s_per_m2).size > 1:
        return None
    return f"damping {damping_text(result, 0, units)}"


def plot_bounce(result, ax=None, units: str = "si"):
    """Phase of the bit dynamic stiffness against surface RPM, one line per curve.

    The threshold is drawn as a dashed line and the unsafe windows (the union over the curves)
    are shaded.

    The legend gives each curve's total damping (:func:`curve_labels`, :func:`legend_title`);
    the title names the case, the bit depth, the bit's lobes and the bit–rock spring in series
    (where there is one) and, where the case adds Coulomb damping to every level, its regime and
    amplitude. Ticks at the top of the axes mark the critical speeds (where the lobes' excitation
    meets a natural frequency of the string with a free bit).

    Parameters
    ----------
    result : drillwave.analysis.bounce.BounceResult
        The phase curves.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    units : {'si', 'oilfield'}
        Units of the legend (damping per length, collar length), of the bit depth and the
        rock spring in the title (when the result has them); RPM and degrees either way.

    Returns
    -------
    matplotlib.figure.Figure
    """
    labels = curve_labels(result, units)
    fig, ax = figure_and_axes(ax, figsize=(9, 5), constrained_layout=True)
    for lo, hi in result.unsafe_rpm:
        ax.axvspan(lo, hi, color="tab:red", alpha=0.12, lw=0)
    for row, label in zip(result.phase_deg, labels, strict=True):
        ax.plot(result.rpm, row, lw=1.3, label=label)
    ax.axhline(
        result.threshold_deg,
        color="k",
        ls="--",
        lw=0.9,
        label=f"threshold {result.threshold_deg:g}°",
    )
    ax.set_xlim(result.rpm[0], result.rpm[-1])
    ax.set_ylim(0.0, 180.0)
    ax.set_yticks(np.arange(0, 181, 30))
    ax.set_xlabel("surface rotary speed [rpm]")
    ax.set_ylabel("phase of bit dynamic stiffness [deg]")
    light_grid(ax)
    title_of_legend = legend_title(result, units)
    if title_of_legend is None:
        small_legend(ax)
    else:
        ax.legend(loc="best", fontsize="small", title=title_of_legend, title_fontsize="small")
    title = "Bit bounce phase diagram"
    if result.case_name:
        title += f" — {result.case_name}"
    if result.bit_depth_m is not None:
        title += f", bit at {length_text(result.bit_depth_m, units)}"
    spring = ""
    if result.rock_stiffness_n_per_m is not None:
        ku = unit_names(units)["stiffness"]
        k = to_display(result.rock_stiffness_n_per_m, "stiffness", ku)
        spring = f", bit–rock spring {k:.3g} {ku} in series"
    second = f"{result.lobes} lobes{spring}; shaded: phase > threshold"
    assumed = getattr(result, "damping_assumptions", None)
    if assumed is not None and assumed.coulomb_regime is not None:
        second += f"\nadded to every level: {assumed.text(units, constant=False, figure=True)}"
    critical = getattr(result, "critical_rpm_by_curve", None)
    if critical:
        speeds = sorted({round(v, 6) for curve in critical for v in curve})
        inside = [v for v in speeds if result.rpm[0] <= v <= result.rpm[-1]]
        if inside:  # one collection of ticks at the top of the axes (0-180 deg)
            ax.vlines(inside, 174.0, 180.0, colors="k", lw=1.2)
        if speeds:
            second += (
                "\nticks at the top: critical speeds (lobes × bit speed = a natural frequency)"
            )
    ax.set_title(wrapped_title(f"{title}\n{second}", 100), fontsize=9)
    return fig
