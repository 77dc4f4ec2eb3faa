"""Time series of a simulation (Shor 2016 Fig. 5.19–5.24) and the controller comparison."""

from __future__ import annotations

import numpy as np

from drillwave.plot.axes import light_grid, small_legend
from drillwave.units import display_units, from_si

RPM = 2.0 * np.pi / 60.0


def _torque_axis(units: str) -> tuple[str, float]:
    unit = display_units(units)["torque"]
    return unit, float(from_si(1.0, "torque", unit))


def plot_simulation(result, ax=None, units: str = "si"):
    """Speeds (set point, surface, bit) above torques (VFD, pipe at the top, bit) against time.

    Parameters
    ----------
    result : drillwave.analysis.simulate.SimulationResult
        The run to draw.
    ax : matplotlib.axes.Axes, optional
        Axes for the speeds (the torques then share them, as a twin axis); a new figure with two
        panels when omitted.
    units : {'si', 'oilfield'}
        Unit system of the torque axis (speeds are in rpm in both).

    Returns
    -------
    matplotlib.figure.Figure
    """
    unit, scale = _torque_axis(units)
    t = result.time_s
    if ax is None:
        import matplotlib.pyplot as plt

        fig, (top, bottom) = plt.subplots(
            2, 1, sharex=True, figsize=(9, 6), constrained_layout=True
        )
    else:
        top = ax
        fig = ax.figure
        bottom = ax.twinx()
    top.plot(t, result.setpoint_rad_s / RPM, "k--", lw=1, label="set point")
    top.plot(t, result.surface_rad_s / RPM, lw=1.2, label="surface")
    top.plot(t, result.bit_rad_s / RPM, lw=1.2, label="bit")
    for probe in result.probes:
        label = f"{from_si(probe.md_m, 'length', display_units(units)['length']):.0f} "
        top.plot(t, probe.speed_rad_s / RPM, lw=0.8, label=label + display_units(units)["length"])
    top.set_ylabel("speed [rpm]")
    light_grid(top)
    small_legend(top)
    if result.vfd_torque_nm is not None:
        bottom.plot(t, result.vfd_torque_nm * scale, lw=1, label="VFD (motor)")
    bottom.plot(t, result.surface_torque_nm * scale, lw=1, label="pipe at surface")
    bottom.plot(t, result.bit_torque_nm * scale, lw=1, label="bit")
    bottom.set_ylabel(f"torque [{unit}]")
    bottom.set_xlabel("time [s]")
    light_grid(bottom)
    small_legend(bottom)
    top.set_title(result.title(units))
    return fig


def plot_comparison(result, ax=None, units: str = "si"):
    """Bit speed of each controller against time, and a bar chart of the stick-slip index.

    Parameters
    ----------
    result : drillwave.analysis.simulate.ComparisonResult
        The runs to draw.
    ax : matplotlib.axes.Axes, optional
        Axes for the bit speeds; a new figure with two panels when omitted.
    units : {'si', 'oilfield'}
        Accepted for the protocol (speeds are in rpm in both).

    Returns
    -------
    matplotlib.figure.Figure
    """
    if ax is None:
        import matplotlib.pyplot as plt

        fig, (top, bottom) = plt.subplots(2, 1, figsize=(9, 7), constrained_layout=True)
    else:
        top, fig, bottom = ax, ax.figure, None
    for name, run in result.runs.items():
        top.plot(run.time_s, run.bit_rad_s / RPM, lw=0.9, label=name)
    top.set_xlabel("time [s]")
    top.set_ylabel("bit speed [rpm]")
    top.legend(loc="best", fontsize="small", ncol=2)
    top.set_title(result.title(units))
    if bottom is not None:
        names = list(result.runs)
        index = [result.runs[n].metrics.stick_slip_index for n in names]
        shown = [min(v, 5.0) if np.isfinite(v) else 5.0 for v in index]
        bottom.bar(names, shown)
        bottom.set_ylabel("stick-slip index [-]")
        bottom.tick_params(axis="x", labelrotation=30)
    return fig
