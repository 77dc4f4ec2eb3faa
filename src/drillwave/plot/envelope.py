"""Stick-slip envelope figures.

:func:`plot_envelope`: one panel per controller over surface RPM × WOB, the time-domain
stick-slip index as colour, the time-domain boundary (index = severe threshold) as a solid
contour and the frequency-domain prediction's boundary (growth rate = 0) as a dashed one
(:class:`~drillwave.analysis.envelope.EnvelopeResult`). :func:`plot_prediction`: the
prediction's growth rate alone (:class:`~drillwave.analysis.envelope.PredictionResult`).
"""

from __future__ import annotations

import math

import numpy as np

from drillwave.errors import InputError
from drillwave.plot.axes import axis_label, check_units, to_display, unit_names

INDEX_CEILING = 5.0
"""Highest stick-slip index of the colour scale (a stuck bit's infinite index shows there)."""


def plot_envelope(result, ax=None, units: str = "si"):
    """The envelope of every controller of a result, one panel each.

    Parameters
    ----------
    result : drillwave.analysis.envelope.EnvelopeResult
        The envelope.
    ax : sequence of matplotlib.axes.Axes, optional
        One axes per controller (a single Axes for one controller); a new figure when omitted.
    units : {'si', 'oilfield'}
        Unit system of the WOB axis.

    Returns
    -------
    matplotlib.figure.Figure

    Raises
    ------
    InputError
        ``ax`` with another number of axes than controllers; unknown ``units``.
    """
    from matplotlib import patheffects
    from matplotlib.lines import Line2D

    from drillwave.analysis.metrics import RPM
    from drillwave.analysis.stickslip_map import SEVERE_INDEX

    if not (hasattr(result, "maps") and hasattr(result, "predictions")):
        raise InputError("result must be an EnvelopeResult", parameter="result")
    check_units(units)
    count = len(result.maps)
    if ax is None:
        import matplotlib.pyplot as plt

        columns = min(count, 3)
        rows = math.ceil(count / columns)
        fig, grid = plt.subplots(
            rows,
            columns,
            figsize=(4.6 * columns, 3.8 * rows),
            squeeze=False,
            constrained_layout=True,
        )
        panels = list(grid.ravel())
        for extra in panels[count:]:
            extra.set_visible(False)
        panels = panels[:count]
    else:
        panels = [ax] if hasattr(ax, "pcolormesh") else list(ax)
        if len(panels) != count:
            raise InputError(f"ax has {len(panels)} axes for {count} controllers", parameter="ax")
        fig = panels[0].figure
    unit = unit_names(units)["force"]
    rpm = result.rpm_rad_s / RPM
    wob = to_display(result.wob_n, "wob", unit)
    wob = np.atleast_1d(wob)
    contours = rpm.size > 1 and wob.size > 1
    mesh = None
    for panel, mapped, predicted in zip(panels, result.maps, result.predictions, strict=True):
        index = np.where(
            np.isfinite(mapped.stick_slip_index), mapped.stick_slip_index, INDEX_CEILING
        )
        index = np.minimum(index, INDEX_CEILING)
        mesh = panel.pcolormesh(
            rpm, wob, index, shading="nearest", cmap="magma_r", vmin=0.0, vmax=INDEX_CEILING
        )
        if contours:
            if index.min() < SEVERE_INDEX < index.max():
                panel.contour(rpm, wob, index, levels=[SEVERE_INDEX], colors="c", linewidths=1.5)
            growth = predicted.growth_rate_1_s
            if growth.min() < 0.0 < growth.max():
                drawn = panel.contour(
                    rpm, wob, growth, levels=[0.0], colors="k", linewidths=1.5, linestyles="--"
                )
                drawn.set(path_effects=[patheffects.withStroke(linewidth=3.5, foreground="w")])
        panel.set_title(f"{mapped.controller}", fontsize=10)
        panel.legend(
            handles=[
                Line2D([], [], color="c", lw=1.5, label=f"time domain: index {SEVERE_INDEX:g}"),
                Line2D([], [], color="k", lw=1.5, ls="--", label="prediction: a mode grows"),
            ],
            loc="upper right",
            fontsize=7,
            framealpha=0.8,
        )
        panel.set_xlabel(axis_label("surface speed", "rpm"))
        panel.set_ylabel(axis_label("WOB", unit))
    if mesh is not None:
        fig.colorbar(mesh, ax=panels, label="stick-slip index [-]", shrink=0.9)
    fig.suptitle(
        f"{result.case_title}: stick-slip envelope\ntime domain (colour, solid contour) and "
        "linear prediction (dashed)",
        fontsize=10,
    )
    return fig


def plot_prediction(result, ax=None, units: str = "si"):
    """The frequency-domain prediction of one controller: the largest growth rate of the
    closed loop's roots as colour (red grows, blue decays), its zero dashed.

    Parameters
    ----------
    result : drillwave.analysis.envelope.PredictionResult
        The prediction.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    units : {'si', 'oilfield'}
        Unit system of the WOB axis.

    Returns
    -------
    matplotlib.figure.Figure
    """
    from drillwave.analysis.metrics import RPM
    from drillwave.plot.axes import figure_and_axes

    if not hasattr(result, "growth_rate_1_s"):
        raise InputError("result must be a PredictionResult", parameter="result")
    check_units(units)
    fig, ax = figure_and_axes(ax, figsize=(6.5, 4.8), constrained_layout=True)
    unit = unit_names(units)["force"]
    rpm = result.rpm_rad_s / RPM
    wob = np.atleast_1d(to_display(result.wob_n, "wob", unit))
    growth = result.growth_rate_1_s
    scale = float(np.max(np.abs(growth))) or 1.0
    mesh = ax.pcolormesh(
        rpm, wob, growth, shading="nearest", cmap="coolwarm", vmin=-scale, vmax=scale
    )
    fig.colorbar(mesh, ax=ax, label="largest growth rate [1/s]")
    if rpm.size > 1 and wob.size > 1 and growth.min() < 0.0 < growth.max():
        ax.contour(rpm, wob, growth, levels=[0.0], colors="k", linewidths=1.5, linestyles="--")
    ax.set_xlabel(axis_label("surface speed", "rpm"))
    ax.set_ylabel(axis_label("WOB", unit))
    ax.set_title(
        f"{result.case_title}: linear stability at the set point, controller {result.controller}",
        fontsize=10,
    )
    return fig
