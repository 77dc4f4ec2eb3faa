"""Figures of the frequency-domain engine.

API
---
``plot_response(response, ax=None, units="si", quantity="displacement", frequency_index=None)``
    Amplitude along MD of a :class:`drillwave.frequency.solve.Response` (Shor 2016 Fig. 4.3);
    returns the Figure.
``plot_spectrum(frequency_hz, values, ax=None, kind="magnitude", label=None)``
    Magnitude or phase [deg] of a complex spectrum (mobility, bit impedance) against frequency.
"""

from __future__ import annotations

import numpy as np

from drillwave.errors import InputError
from drillwave.plot.axes import (
    axis_label,
    depth_downwards,
    figure_and_axes,
    small_legend,
    to_display,
    unit_names,
)

_KINDS = {
    ("axial", "displacement"): ("length", "Displacement amplitude", "m"),
    ("axial", "force"): ("force", "Force amplitude", "N"),
    ("torsional", "displacement"): ("angle", "Twist amplitude", "rad"),
    ("torsional", "force"): ("torque", "Torque amplitude", "N.m"),
}


def plot_response(
    response, ax=None, units: str = "si", quantity: str = "displacement", frequency_index=None
):
    """Plot ``|U|`` or ``|F|`` against MD (MD increasing downwards), one curve per frequency.

    Parameters
    ----------
    response : drillwave.frequency.solve.Response
        The steady response along the string.
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; a new figure when omitted.
    units : {'si', 'oilfield'}
        Display units (MD in m or ft, force in kN or klbf, torque in N.m or ft-lbf; angles
        stay in rad).
    quantity : {'displacement', 'force'}
        Which amplitude to draw: ``|U|`` or ``|F|``.
    frequency_index : int, sequence of int or None
        Frequencies to draw; default: all when there are at most 8, else 8 spread evenly.

    Returns
    -------
    matplotlib.figure.Figure
    """
    shown = unit_names(units)
    key = (response.motion, quantity)
    if key not in _KINDS:
        raise InputError(
            f"quantity '{quantity}' is not one of displacement, force",
            file="<argument>",
            where="quantity",
        )
    kind, label, si_unit = _KINDS[key]
    values = response.displacement if quantity == "displacement" else response.force
    nf = response.frequency_hz.size
    if frequency_index is None:
        idx = np.arange(nf) if nf <= 8 else np.unique(np.linspace(0, nf - 1, 8).astype(int))
    else:
        idx = np.atleast_1d(np.asarray(frequency_index, dtype=int))
    md_unit = shown["length"]
    md = to_display(response.node_md_m, "length", md_unit)
    unit = si_unit if kind == "angle" else shown[kind]
    fig, ax = figure_and_axes(ax)
    for i in idx:
        amp = np.abs(values[:, i])
        if kind != "angle":
            amp = to_display(amp, kind, unit)
        ax.plot(amp, md, label=f"{response.frequency_hz[i]:.3g} Hz")
    ax.set_xlabel(axis_label(label, unit))
    ax.set_ylabel(axis_label("MD", md_unit))
    depth_downwards(ax)
    small_legend(ax)
    return fig


def plot_spectrum(frequency_hz, values, ax=None, kind: str = "magnitude", label=None):
    """Magnitude (log scale) or phase [deg] of a complex spectrum against frequency [Hz].

    Parameters
    ----------
    frequency_hz : array_like, shape (nf,)
        Frequencies [Hz].
    values : array_like, shape (nf,)
        The complex spectrum (any unit; the axis is labelled "Magnitude").
    ax : matplotlib.axes.Axes, optional
        Axes to draw on; new ones when omitted.
    kind : {'magnitude', 'phase'}
        ``|values|`` on a log scale, or ``angle(values)`` [deg].
    label : str, optional
        Legend label (a legend is drawn when given).

    Returns
    -------
    matplotlib.axes.Axes
        The axes drawn on (not a Figure).
    """
    if kind not in ("magnitude", "phase"):
        raise InputError(
            f"kind '{kind}' is not one of magnitude, phase", file="<argument>", where="kind"
        )
    _, ax = figure_and_axes(ax)
    values = np.asarray(values)
    if kind == "magnitude":
        ax.semilogy(frequency_hz, np.abs(values), label=label)
        ax.set_ylabel("Magnitude")
    else:
        ax.plot(frequency_hz, np.degrees(np.angle(values)), label=label)
        ax.set_ylabel("Phase [deg]")
    ax.set_xlabel("Frequency [Hz]")
    if label is not None:
        ax.legend(fontsize="small")
    return ax
