"""Figure of a drillstring image (Shor 2016 Fig. 6.13-6.27 style): the image against one-way
distance from the sensor with the picked reflectors and their uncertainty, the impedance
profile under it, and for the transfer-function method |H| and the coherence."""

from __future__ import annotations

import numpy as np

from drillwave.errors import InputError
from drillwave.plot.axes import (
    axis_label,
    check_units,
    length_unit,
    light_grid,
    small_legend,
    to_display,
    wrapped_title,
)


def _distance_panels(result, image_ax, impedance_ax, unit: str) -> None:
    x = to_display(result.distance_m, "length", unit)
    image_ax.plot(x, result.image, lw=1.0, color="C0", label=f"image ({result.method})")
    image_ax.axhline(0.0, color="k", lw=0.5)
    impedance_ax.step(
        x,
        result.impedance_relative,
        where="post",
        lw=1.2,
        color="C1",
        label="impedance / first section",
    )
    for k, feature in enumerate(result.features):
        at = to_display(feature.distance_m, "length", unit)
        half = to_display(feature.uncertainty_m, "length", unit)
        for ax in (image_ax, impedance_ax):
            ax.axvspan(
                at - half,
                at + half,
                color="C3",
                alpha=0.12,
                lw=0,
                label="pick ± half the resolution" if k == 0 and ax is image_ax else None,
            )
            ax.axvline(at, color="C3", lw=0.9, ls="--")
        image_ax.annotate(
            feature.label,
            (at, 1.0),
            xycoords=("data", "axes fraction"),
            xytext=(2, -2),
            textcoords="offset points",
            fontsize="x-small",
            va="top",
            rotation=90,
        )
    for k, truth in enumerate(result.truth.get("features_m") or ()):
        image_ax.axvline(
            to_display(float(truth), "length", unit),
            color="k",
            lw=0.8,
            ls=":",
            label="synthetic truth" if k == 0 else None,
        )
    truth_profile = result.truth.get("impedance_relative")
    ends = result.truth.get("section_ends_m")
    if truth_profile and ends and len(truth_profile) == len(ends):
        edges = np.concatenate([[0.0], np.asarray(ends, dtype=float)])
        impedance_ax.stairs(
            truth_profile,
            to_display(edges, "length", unit),
            color="k",
            lw=0.8,
            ls=":",
            label="synthetic truth",
        )
    image_ax.set_ylabel("image / direct arrival [-]")
    impedance_ax.set_ylabel("Z / Z₁ [-]")
    impedance_ax.set_xlabel(axis_label("one-way distance from the sensor", unit))
    for ax in (image_ax, impedance_ax):
        light_grid(ax)
        ax.set_xlim(x[0], x[-1])
    small_legend(image_ax, loc="upper right")
    small_legend(impedance_ax, loc="upper left")


def _transfer_panels(result, magnitude_ax, coherence_ax) -> None:
    f = result.frequency_hz
    band = f <= min(f[-1], 3.0 * result.bandwidth_hz)
    magnitude_ax.semilogy(f[band][1:], result.transfer_magnitude[band][1:], lw=1.0)
    unit = f"{result.output_unit or 'output'}/({result.input_unit or 'input'})"
    magnitude_ax.set_ylabel(f"|H₁| [{unit}]")
    coherence_ax.plot(f[band], result.coherence[band], lw=1.0, color="C2")
    coherence_ax.set_ylim(0.0, 1.05)
    coherence_ax.set_ylabel("coherence γ² [-]")
    coherence_ax.set_xlabel(axis_label("frequency", "Hz"))
    for ax in (magnitude_ax, coherence_ax):
        ax.axvline(result.bandwidth_hz, color="k", lw=0.7, ls=":")
        light_grid(ax)


def plot_image(result, ax=None, units: str = "si"):
    """The image, its picks and the impedance profile (and |H|, coherence for ``transfer``).

    Parameters
    ----------
    result : drillwave.analysis.image_result.ImageResult
        The image.
    ax : sequence of matplotlib.axes.Axes, optional
        Two Axes (image, impedance), or four for ``transfer`` (image, impedance, |H|,
        coherence); a new figure when omitted.
    units : {'si', 'oilfield'}
        Unit system of the distances.

    Returns
    -------
    matplotlib.figure.Figure
    """
    check_units(units)
    unit = length_unit(units)
    transfer = result.method == "transfer" and result.frequency_hz is not None
    count = 4 if transfer else 2
    if ax is None:
        import matplotlib.pyplot as plt

        if transfer:
            fig, grid = plt.subplots(
                2, 2, figsize=(12, 6.5), sharex="col", gridspec_kw={"width_ratios": [2.2, 1]}
            )
            panels = [grid[0, 0], grid[1, 0], grid[0, 1], grid[1, 1]]
        else:
            fig, grid = plt.subplots(2, 1, figsize=(9, 6.5), sharex=True)
            panels = list(grid)
    else:
        panels = list(ax)
        if len(panels) != count:
            names = "image, impedance, |H|, coherence" if transfer else "image, impedance"
            raise InputError(f"ax must be {count} Axes ({names})", parameter="ax")
        fig = panels[0].figure
    _distance_panels(result, panels[0], panels[1], unit)
    if transfer:
        _transfer_panels(result, panels[2], panels[3])
    found = "; ".join(f.text(units) for f in result.features) or "no reflector stands out"
    title = f"{result.case_title}: " if result.case_title else ""
    panels[0].set_title(
        wrapped_title(f"{title}{result.source}, {result.method}: {found}"), fontsize="small"
    )
    fig.tight_layout()
    return fig


__all__ = ["plot_image"]
