"""Helpers every figure of :mod:`drillwave.plot` shares: axes, display units and labels.

The data of a result are SI; a figure shows them in a unit system (``si`` or ``oilfield``,
:data:`drillwave.results.UNIT_SYSTEMS`) with the unit names of
:func:`drillwave.units.display_units`. matplotlib is imported only when a new figure is made.
"""

from __future__ import annotations

import numpy as np

from drillwave.errors import InputError
from drillwave.results import UNIT_SYSTEMS
from drillwave.units import display_units, from_si

_FORCE_PER_LENGTH = {"si": "N/m", "oilfield": "lbf/ft"}
"""Unit of a force per length of string (normal force) in a figure."""


def check_units(units: str) -> str:
    """The unit system ``units``, checked.

    Parameters
    ----------
    units : {'si', 'oilfield'}
        Unit system of the figure.

    Returns
    -------
    str
        ``units`` unchanged.

    Raises
    ------
    InputError
        ``units`` is not one of :data:`drillwave.results.UNIT_SYSTEMS`.
    """
    if units not in UNIT_SYSTEMS:
        raise InputError(
            f"units '{units}' is not one of {', '.join(UNIT_SYSTEMS)}", parameter="units"
        )
    return units


def unit_names(units: str) -> dict[str, str]:
    """Unit names of a figure per quantity kind (``length``, ``force`` ...), checked.

    :func:`drillwave.units.display_units` plus ``force_per_length`` (N/m or lbf/ft).

    Parameters
    ----------
    units : {'si', 'oilfield'}
        Unit system of the figure.

    Returns
    -------
    dict of str to str
        Kind → unit name (``{'length': 'ft', 'force': 'klbf', ...}`` for ``oilfield``).
    """
    shown = dict(display_units(check_units(units)))
    shown["force_per_length"] = _FORCE_PER_LENGTH[units]
    return shown


def length_unit(units: str) -> str:
    """Unit of lengths and depths in a figure: ``m`` or ``ft``.

    Parameters
    ----------
    units : {'si', 'oilfield'}
        Unit system of the figure.

    Returns
    -------
    str
    """
    return unit_names(units)["length"]


def to_display(values, kind: str, unit: str):
    """SI values of a quantity kind in the unit shown.

    Parameters
    ----------
    values : float or array_like
        SI values (``length`` [m], ``force`` [N], ``stiffness`` [N/m] ...).
    kind : str
        Quantity kind (:func:`drillwave.units.from_si`).
    unit : str
        Unit name to show them in (``ft``, ``klbf`` ...).

    Returns
    -------
    float or ndarray
        A float for a scalar, else an array of the shape of ``values``.
    """
    array = np.asarray(values, dtype=float)
    shown = from_si(array, kind, unit)
    return float(shown) if array.ndim == 0 else shown


def axis_label(name: str, unit: str) -> str:
    """Axis label ``"<name> [<unit>]"``, e.g. ``axis_label("MD", "ft")`` is ``"MD [ft]"``.

    Parameters
    ----------
    name : str
        What the axis shows.
    unit : str
        Unit of the axis.

    Returns
    -------
    str
    """
    return f"{name} [{unit}]"


def figure_and_axes(ax=None, **subplots):
    """The figure and axes to draw on: a new figure when ``ax`` is None, else ``ax``'s.

    Parameters
    ----------
    ax : matplotlib.axes.Axes, optional
        Axes to draw on.
    **subplots
        Keywords of :func:`matplotlib.pyplot.subplots` for a new figure (``figsize`` ...).

    Returns
    -------
    tuple of (matplotlib.figure.Figure, matplotlib.axes.Axes)
    """
    if ax is None:
        import matplotlib.pyplot as plt

        return plt.subplots(**subplots)
    return ax.figure, ax


def figure_and_panels(ax, count: int, names: str, **subplots):
    """The figure and ``count`` panels in a row: new ones when ``ax`` is None, else ``ax``.

    Parameters
    ----------
    ax : sequence of matplotlib.axes.Axes, optional
        ``count`` Axes to draw on.
    count : int
        Number of panels.
    names : str
        What the panels are, for the error (``"tension, normal force, torque"``).
    **subplots
        Keywords of :func:`matplotlib.pyplot.subplots` for a new figure (``sharey`` ...).

    Returns
    -------
    tuple of (matplotlib.figure.Figure, list of matplotlib.axes.Axes)

    Raises
    ------
    InputError
        ``ax`` is not ``count`` Axes.
    """
    if ax is None:
        import matplotlib.pyplot as plt

        fig, panels = plt.subplots(1, count, **subplots)
        return fig, list(panels)
    panels = list(ax)
    if len(panels) != count:
        raise InputError(f"ax must be {count} Axes ({names})", parameter="ax")
    return panels[0].figure, panels


def depth_downwards(ax) -> None:
    """Make the y axis of ``ax`` (a depth) increase downwards, once.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes whose y axis is a depth.
    """
    if not ax.yaxis_inverted():
        ax.invert_yaxis()


def light_grid(ax) -> None:
    """The faint grid of every drillwave figure.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes to grid.
    """
    ax.grid(True, alpha=0.3)


def small_legend(ax, loc: str = "best") -> None:
    """A legend in small type.

    Parameters
    ----------
    ax : matplotlib.axes.Axes
        Axes with labelled artists.
    loc : str
        Legend location; default ``best``.
    """
    ax.legend(loc=loc, fontsize="small")


def wrapped_title(text: str, width: int = 90) -> str:
    """A title with each of its lines wrapped at ``width`` characters (between words), so
    that the assumptions a title states (damping, Coulomb regime and amplitudes) stay inside
    the figure.

    Parameters
    ----------
    text : str
        The title, lines separated by ``\\n``.
    width : int
        Longest line [characters]; default 90.

    Returns
    -------
    str
    """
    import textwrap

    return "\n".join(
        "\n".join(textwrap.wrap(line, width=width, break_on_hyphens=False)) or line
        for line in text.split("\n")
    )
