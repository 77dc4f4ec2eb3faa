"""Figures of the imaging theory (Shor 2016 §6.3): reflectivity against impedance contrast
(Fig. 6.1) and the resolution limit against the input's bandwidth."""

from __future__ import annotations

import numpy as np

from drillwave.errors import InputError
from drillwave.imaging.resolution import (
    bandwidth_resolution_m,
    reflection_coefficient,
    resolution_limit_m,
    resolvable_feature_m,
)
from drillwave.plot.axes import axis_label, figure_and_axes, length_unit, light_grid, to_display


def plot_reflectivity(ax=None, contrast_range=(0.05, 20.0)):
    """Reflectivity of an impedance step against its contrast ``a = Z₂/Z₁`` (Shor 2016
    eq. 6.9, Fig. 6.1).

    The torque wave's Γ = (a − 1)/(a + 1) (the speed wave's is −Γ) and its magnitude, on a
    logarithmic contrast axis; red dashed lines mark a 100 % change of impedance (a = 2 and
    a = ½, |Γ| = 1/3).

    Parameters
    ----------
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    contrast_range : tuple of float
        Smallest and largest contrast shown [-], 0 < smallest < 1 < largest.

    Returns
    -------
    matplotlib.figure.Figure
    """
    try:
        lo, hi = (float(v) for v in contrast_range)
    except (TypeError, ValueError):
        raise InputError(
            "contrast_range must be two contrasts, smallest and largest",
            parameter="contrast_range",
        ) from None
    if not (0 < lo < 1 < hi < np.inf):
        raise InputError(
            f"contrast_range must satisfy 0 < smallest < 1 < largest; got {contrast_range!r}",
            parameter="contrast_range",
        )
    fig, ax = figure_and_axes(ax, figsize=(7, 4.5), constrained_layout=True)
    a = np.geomspace(lo, hi, 400)
    gamma = reflection_coefficient(a)
    ax.semilogx(a, gamma, color="C0", label="Γ of the torque wave, (a − 1)/(a + 1)")
    ax.semilogx(a, np.abs(gamma), color="C1", linestyle=":", label="|Γ|")
    for x in (0.5, 2.0):
        ax.axvline(x, color="red", linestyle="--", linewidth=1)
    for y in (-1 / 3, 1 / 3):
        ax.axhline(y, color="red", linestyle="--", linewidth=1)
    ax.set_xlabel("impedance contrast a = Z₂ / Z₁ [-]")
    ax.set_ylabel("reflectivity Γ [-]")
    ax.set_ylim(-1.05, 1.05)
    ax.set_title(
        "Reflectivity against impedance contrast (Shor 2016 eq. 6.9); dashed: a 100 % change, "
        "|Γ| = 1/3",
        fontsize=9,
    )
    light_grid(ax)
    ax.legend(fontsize=8)
    return fig


def plot_resolution(
    wave_speed_m_s: float = 3202.6,
    fs_hz=(100.0, 125.0),
    ax=None,
    units: str = "si",
    bandwidth_range_hz=(0.1, 60.0),
    mark_bandwidth_hz: float | None = 8.5,
):
    """The resolution limit max(2 c Δt, c/(2B)) against the input's bandwidth B (Shor 2016
    eq. 6.8 and §6.5.2), one curve per sampling rate.

    Parameters
    ----------
    wave_speed_m_s : float
        Wave speed c [m/s], > 0 (torsional steel: 3202.6 m/s).
    fs_hz : float or sequence of float
        Sampling rates [Hz], > 0 (the rig's 100 Hz and the laboratory's 125 Hz).
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    units : {'si', 'oilfield'}
        Display unit of the lengths (m or ft); the data stay SI.
    bandwidth_range_hz : tuple of float
        Bandwidths shown [Hz], 0 < smallest < largest.
    mark_bandwidth_hz : float, optional
        A bandwidth to mark (8.5 Hz: §6.5.2's low pass); None for none.

    Returns
    -------
    matplotlib.figure.Figure
    """
    rates = np.atleast_1d(np.asarray(fs_hz, dtype=float))
    resolvable_feature_m(wave_speed_m_s, rates)  # checks both
    try:
        lo, hi = (float(v) for v in bandwidth_range_hz)
    except (TypeError, ValueError):
        raise InputError(
            "bandwidth_range_hz must be two bandwidths [Hz]", parameter="bandwidth_range_hz"
        ) from None
    if not (0 < lo < hi < np.inf):
        raise InputError(
            f"bandwidth_range_hz must be 0 < smallest < largest; got {bandwidth_range_hz!r}",
            parameter="bandwidth_range_hz",
        )
    lu = length_unit(units)
    fig, ax = figure_and_axes(ax, figsize=(7, 4.5), constrained_layout=True)
    band = np.geomspace(lo, hi, 300)
    c = float(wave_speed_m_s)
    ax.loglog(
        band,
        to_display(bandwidth_resolution_m(c, band), "length", lu),
        color="0.5",
        linestyle="--",
        label="bandwidth limit c / (2B)",
    )
    for k, fs in enumerate(rates):
        limit = resolution_limit_m(c, fs, band)
        ax.loglog(
            band,
            to_display(limit, "length", lu),
            color=f"C{k}",
            label=f"{fs:g} Hz sampling: max(2 c Δt, c / (2B))",
        )
    if mark_bandwidth_hz is not None:
        b = float(mark_bandwidth_hz)
        if not lo <= b <= hi:
            raise InputError(
                f"mark_bandwidth_hz must lie in bandwidth_range_hz ({lo:g} to {hi:g} Hz)",
                parameter="mark_bandwidth_hz",
            )
        value = float(to_display(bandwidth_resolution_m(c, b), "length", lu))
        ax.axvline(b, color="red", linestyle=":", linewidth=1)
        ax.annotate(f"{b:g} Hz: {value:.0f} {lu}", (b, value), fontsize=8, color="red")
    ax.set_xlabel("usable bandwidth of the input B [Hz]")
    ax.set_ylabel(axis_label("resolution limit, one way", lu))
    ax.set_title(f"Resolvable feature size at c = {c:.1f} m/s (Shor 2016 eq. 6.8)", fontsize=9)
    light_grid(ax)
    ax.legend(fontsize=8)
    return fig
