"""Survey figures: plan view, vertical section and dogleg severity against MD."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from drillwave.errors import InputError
from drillwave.units import from_si


def plot_survey(survey, units: str = "si", *, azimuth_deg: float | None = None, fig=None):
    """Plan view (east against north), vertical section (TVD against the horizontal
    displacement along an azimuth) and DLS against MD.

    Parameters
    ----------
    survey : drillwave.well.survey.Survey
        The well path.
    units : {'si', 'oilfield'}
        Metres and deg/30 m, or feet and deg/100 ft.
    azimuth_deg : float, optional
        Azimuth of the vertical section [deg]; the closure azimuth when omitted.
    fig : matplotlib Figure, optional
        Figure to draw in; a new one when omitted.

    Returns
    -------
    matplotlib.figure.Figure
        With three axes: plan view, vertical section, DLS.
    """
    if units not in ("si", "oilfield"):
        raise InputError(f"units must be 'si' or 'oilfield', got {units!r}", where="units")
    import matplotlib.pyplot as plt

    length_unit, dls_unit = ("m", "deg/30m") if units == "si" else ("ft", "deg/100ft")

    def length(x):
        return from_si(np.asarray(x, dtype=float), "length", length_unit)

    section_az = survey.closure_azimuth_deg if azimuth_deg is None else float(azimuth_deg)
    dense = survey.resample(max((survey.md_m[-1] - survey.md_m[0]) / 2000.0, 1e-3))
    dls = from_si(survey.dls_rad_per_m, "dogleg", dls_unit)

    if fig is None:
        fig = plt.figure(figsize=(13.0, 4.5))
    ax_plan, ax_vs, ax_dls = fig.subplots(1, 3)

    ax_plan.plot(length(dense.east_m), length(dense.north_m), color="C0")
    ax_plan.plot(length(survey.east_m), length(survey.north_m), ".", color="C0", ms=3)
    ax_plan.plot(length(survey.east_m[:1]), length(survey.north_m[:1]), "o", color="k", ms=4)
    ax_plan.set_xlabel(f"East [{length_unit}]")
    ax_plan.set_ylabel(f"North [{length_unit}]")
    ax_plan.set_title("Plan view")
    ax_plan.set_aspect("equal", adjustable="datalim")
    ax_plan.grid(True, alpha=0.3)

    ax_vs.plot(length(dense.vertical_section_m(section_az)), length(dense.tvd_m), color="C0")
    ax_vs.plot(
        length(survey.vertical_section_m(section_az)), length(survey.tvd_m), ".", color="C0", ms=3
    )
    ax_vs.invert_yaxis()
    ax_vs.set_xlabel(f"Vertical section on {section_az:.1f}° [{length_unit}]")
    ax_vs.set_ylabel(f"TVD [{length_unit}]")
    ax_vs.set_title("Vertical section")
    ax_vs.set_aspect("equal", adjustable="datalim")
    ax_vs.grid(True, alpha=0.3)

    ax_dls.step(length(survey.md_m), dls, where="pre", color="C1")
    ax_dls.set_xlabel(f"MD [{length_unit}]")
    ax_dls.set_ylabel(f"DLS [{dls_unit}]")
    ax_dls.set_title("Dogleg severity")
    ax_dls.grid(True, alpha=0.3)

    source = survey.source if survey.source.startswith("<") else Path(survey.source).name
    fig.suptitle(f"Survey: {source}")
    fig.tight_layout()
    return fig
