"""Survey figures: plan view, vertical section and dogleg severity against MD."""

from __future__ import annotations

from pathlib import Path

from drillwave.errors import InputError
from drillwave.plot.axes import (
    axis_label,
    depth_downwards,
    figure_and_panels,
    light_grid,
    to_display,
    unit_names,
)

_PANELS = "plan view, vertical section, DLS"


def plot_survey(survey, ax=None, units: str = "si", *, azimuth_deg: float | None = None, fig=None):
    """Plan view (east against north), vertical section (TVD against the horizontal
    displacement along an azimuth) and DLS against MD.

    Parameters
    ----------
    survey : drillwave.well.survey.Survey
        The well path.
    ax : sequence of three matplotlib.axes.Axes, optional
        Where to draw (plan view, vertical section, DLS); not with ``fig``.
    units : {'si', 'oilfield'}
        Metres and deg/30 m, or feet and deg/100 ft.
    azimuth_deg : float, optional
        Azimuth of the vertical section [deg]; the closure azimuth when omitted.
    fig : matplotlib.figure.Figure, optional
        Figure to draw the three panels in; a new one when neither ``ax`` nor ``fig`` is given.

    Returns
    -------
    matplotlib.figure.Figure
        With the three axes: plan view, vertical section, DLS.

    Raises
    ------
    InputError
        Units other than si or oilfield, both ``ax`` and ``fig``, or ``ax`` not three Axes.
    """
    shown = unit_names(units)
    length_unit, dls_unit = shown["length"], shown["dogleg"]
    if ax is not None and fig is not None:
        raise InputError("give ax or fig, not both", parameter="fig")

    def length(x):
        return to_display(x, "length", length_unit)

    section_az = survey.closure_azimuth_deg if azimuth_deg is None else float(azimuth_deg)
    dense = survey.resample(max((survey.md_m[-1] - survey.md_m[0]) / 2000.0, 1e-3))
    dls = to_display(survey.dls_rad_per_m, "dogleg", dls_unit)

    if fig is None:
        fig, (ax_plan, ax_vs, ax_dls) = figure_and_panels(ax, 3, _PANELS, figsize=(13.0, 4.5))
    else:
        ax_plan, ax_vs, ax_dls = fig.subplots(1, 3)

    ax_plan.plot(length(dense.east_m), length(dense.north_m), color="C0")
    ax_plan.plot(length(survey.east_m), length(survey.north_m), ".", color="C0", ms=3)
    ax_plan.plot(length(survey.east_m[:1]), length(survey.north_m[:1]), "o", color="k", ms=4)
    ax_plan.set_xlabel(axis_label("East", length_unit))
    ax_plan.set_ylabel(axis_label("North", length_unit))
    ax_plan.set_title("Plan view")
    ax_plan.set_aspect("equal", adjustable="datalim")
    light_grid(ax_plan)

    ax_vs.plot(length(dense.vertical_section_m(section_az)), length(dense.tvd_m), color="C0")
    ax_vs.plot(
        length(survey.vertical_section_m(section_az)), length(survey.tvd_m), ".", color="C0", ms=3
    )
    depth_downwards(ax_vs)
    ax_vs.set_xlabel(axis_label(f"Vertical section on {section_az:.1f}°", length_unit))
    ax_vs.set_ylabel(axis_label("TVD", length_unit))
    ax_vs.set_title("Vertical section")
    ax_vs.set_aspect("equal", adjustable="datalim")
    light_grid(ax_vs)

    ax_dls.step(length(survey.md_m), dls, where="pre", color="C1")
    ax_dls.set_xlabel(axis_label("MD", length_unit))
    ax_dls.set_ylabel(axis_label("DLS", dls_unit))
    ax_dls.set_title("Dogleg severity")
    light_grid(ax_dls)

    source = survey.source if survey.source.startswith("<") else Path(survey.source).name
    title = f"Survey: {source}"
    if getattr(survey, "case_title", ""):  # a case's well path names the case
        title = f"{survey.case_title}: well path ({source}), MD to {length(survey.md_m[-1]):.0f} "
        title += length_unit
    fig.suptitle(title)
    fig.tight_layout()
    return fig
