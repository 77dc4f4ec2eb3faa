"""Bit depths a case's string can be placed at: the one check every analysis uses.

A string is placed for a bit depth by lengthening or shortening its top drill pipe (the BHA
stays at the bottom). A depth is valid when it lies within the well path and deeper than the
components below the top drill pipe; a string whose top is not drill pipe has its own length
as its only bit depth.
"""

from __future__ import annotations

import numpy as np

from drillwave.errors import InputError
from drillwave.limits import MAX_BIT_DEPTHS, MAX_SWEEP_CELLS, check_size
from drillwave.units import MD_TOLERANCE, from_si


def decimal_text(value: float, decimals: int) -> str:
    """A number for a message with ``decimals`` decimals, or 6 significant digits when it is
    too large for that to be short (``1e+300``, never 300 digits).

    Parameters
    ----------
    value : float
        The number.
    decimals : int
        Decimals of an ordinary value.

    Returns
    -------
    str
    """
    value = float(value)
    if abs(value) < 1e7:
        return f"{value:.{decimals}f}"
    return f"{value:.6g}"


def check_bit_depths(case, bit_depths_m, survey, parameter: str = "bit_depths_m") -> np.ndarray:
    """Bit depths [m] inside the well path and reachable by the string, or InputError.

    Parameters
    ----------
    case : drillwave.case.Case
    bit_depths_m : float or array_like
        Bit depths [m]: one, or a non-empty list of at most
        :data:`drillwave.limits.MAX_BIT_DEPTHS`. Each must lie deeper than the components
        below the top drill pipe and not beyond the well path's last MD (by more than
        :data:`drillwave.units.MD_TOLERANCE` × the MD: float round-off, which the grid builder
        places at the last MD).
    survey : drillwave.well.survey.Survey
        The case's well path.
    parameter : str
        The argument named in the error.

    Returns
    -------
    ndarray, shape (nd,)
    """
    try:
        depths = np.atleast_1d(np.asarray(bit_depths_m, dtype=float))
    except (TypeError, ValueError):
        raise InputError(
            f"bit depths must be numbers [m], got {bit_depths_m!r}", parameter=parameter
        ) from None
    if depths.ndim != 1 or depths.size == 0:
        raise InputError("give one or more bit depths [m]", parameter=parameter)
    check_size(
        depths.size,
        MAX_BIT_DEPTHS,
        what="bit depths",
        parameter=parameter,
        hint="sweep fewer depths (each is a grid and a solve of its own)",
    )
    if not np.all(np.isfinite(depths)):
        raise InputError("bit depths must be finite numbers [m]", parameter=parameter)
    last = float(survey.md_m[-1])

    def shown(value_m: float) -> str:
        # In the case's length unit (the command line's), with metres beside for the API.
        if case.units == "si":
            return f"{decimal_text(value_m, 2)} m"
        return (
            f"{decimal_text(from_si(value_m, 'length', 'ft'), 1)} ft ({decimal_text(value_m, 2)} m)"
        )

    fixed = case.string[0].kind != "drill_pipe"
    lowest = case.string_length_m if fixed else sum(c.length for c in case.string[1:])
    for d in depths:
        if d > last + MD_TOLERANCE * max(last, 1.0):  # beyond float round-off (units)
            raise InputError(
                f"bit depth {shown(d)} is beyond the well path, which ends at {shown(last)}",
                parameter=parameter,
            )
        if fixed and abs(d - lowest) > 1e-6 * max(1.0, lowest):
            raise InputError(
                f"bit depth {shown(d)}: the string's top component is not drill pipe, so the "
                f"only bit depth is the string length {shown(lowest)}",
                parameter=parameter,
            )
        if not fixed and d <= lowest:
            raise InputError(
                f"bit depth {shown(d)} is outside the reach of the string: bit depths must be "
                f"above {shown(lowest)} (the components below the top drill pipe) and at most "
                f"{shown(last)} (the end of the well path)",
                parameter=parameter,
            )
    return depths


def estimated_elements(case, bit_depth_m: float) -> float:
    """About how many grid elements the string has at a bit depth (before building it).

    ``bit_depth / element_length`` plus one per component (each is cut into whole elements):
    within 2 % of the grids of the embedded cases (tool joints modelled as elements add more).

    Parameters
    ----------
    case : drillwave.case.Case
    bit_depth_m : float
        Bit depth [m].

    Returns
    -------
    float
    """
    return float(bit_depth_m) / case.grid.element_length + len(case.string)


def check_sweep_size(
    case,
    depths_m,
    frequency_count: int,
    *,
    parameter: str = "bit_depths_m",
    what: str = "bit depths",
) -> None:
    """Refuse a sweep whose elements × frequencies × depths exceed
    :data:`drillwave.limits.MAX_SWEEP_CELLS`, from the estimate, before any grid is built.

    Parameters
    ----------
    case : drillwave.case.Case
    depths_m : array_like, shape (nd,)
        The bit depths of the sweep [m] (checked by :func:`check_bit_depths`), one per solve
        (a formation sweep repeats its one depth per formation).
    frequency_count : int
        Frequencies of each solve.
    parameter : str
        The argument named in the error (the one that makes the sweep large).
    what : str
        What ``depths_m`` counts, for the message (``bit depths``, ``formations``).

    Raises
    ------
    InputError
        ``<cells> elements x frequencies x <what> ... is more than the 500000000 allowed``.
    """
    depths = np.atleast_1d(np.asarray(depths_m, dtype=float))
    elements = sum(estimated_elements(case, d) for d in depths)
    check_size(
        elements * int(frequency_count),
        MAX_SWEEP_CELLS,
        what=f"elements x frequencies x {what} (about {elements / max(depths.size, 1):.0f} "
        f"elements, {int(frequency_count)} frequencies, {depths.size} {what})",
        parameter=parameter,
        hint="use fewer frequencies or fewer depths",
    )
