"""Size limits: how large an input may make a computation, checked before anything is allocated.

Every size a user's input sets (stations of a plan, elements of a grid, points of a frequency
or RPM axis, bit depths of a sweep and their products) is estimated from the input itself
(plan length / station step, string length / element length, ``(fmax − fmin) / df``,
``n_rpm``, ``len(depths) × elements × frequencies``) and compared with the limit here by
:func:`check_size` before the arrays are made. An input beyond a limit is bad input
(:class:`~drillwave.errors.InputError`, exit status 2 on the command line) whose message states
the estimate, the limit and what to change; it is never a MemoryError, a run killed by the
kernel or an hour of work.

The limits are generous for real wells (a 12 km well at a 30 ft grid has 1,300 elements; the
embedded cases' default maps are at most 9e7 element × frequency × depth cells) and small
enough that the largest input allowed stays within about 1 GB of arrays and a few minutes on
one core.
"""

from __future__ import annotations

import math

from drillwave.errors import InputError

MAX_STATIONS = 1_000_000
"""Most stations one well path may have: a plan's (total depth / step plus the section ends),
a survey file's, a resampled survey's. 1e6 stations are 1 mm steps over 1 km or 1 cm steps over
10 km; about 100 MB of arrays."""

MAX_MEASURED_DEPTH_M = 100_000.0
"""Deepest measured depth a plan may reach [m] (100 km; the deepest well drilled is 12.3 km)."""

MAX_ELEMENTS = 20_000
"""Most elements one drillstring grid may have (string length / element length, each
component cut into whole elements)."""

MAX_FREQUENCIES = 100_000
"""Most frequencies one frequency axis may have (a map, a spectrum, a mobility or bounce
sweep)."""

MAX_RPM_POINTS = MAX_FREQUENCIES
"""Most rotary speeds of a bounce diagram (one excitation frequency per speed)."""

MAX_FREQUENCY_HZ = 1.0e6
"""Highest frequency any analysis evaluates [Hz]. The rod model (plane axial and torsional
waves) stops describing a drillstring long before: its first cross-section modes are at tens of
kHz."""

MIN_FREQUENCY_HZ = 1.0e-6
"""Lowest frequency any analysis evaluates [Hz] (one cycle in 11.6 days; below it ω² of a
transfer matrix underflows towards zero and a static problem is solved as a dynamic one)."""

MAX_BIT_DEPTHS = 1_000
"""Most bit depths of one depth sweep (each is a grid of its own)."""

MAX_ELEMENT_FREQUENCIES = 50_000_000
"""Most elements × frequencies one transfer-matrix solve may hold (about 1 GB per set of
complex state arrays)."""

MAX_SWEEP_CELLS = 500_000_000
"""Most elements × frequencies × bit depths one analysis may compute (depth sweeps, and the
frequencies a natural-frequency search scans × elements). About 5 times the largest default map
of the embedded cases; at the slowest analysis' rate (about 1e6 cells/s on one core) a few
minutes."""

MAX_HELD_ELEMENTS = 2_000_000
"""Most grid elements an analysis holds at once over a depth sweep (a grid of every bit depth;
about 200 bytes per element, 400 MB)."""

MAX_PLACEMENT_POINTS = 20_000
"""Most bit depths × tool positions of a placement map (each point is a self-consistent
solve of its own; the default AOT map has 20 × 60)."""

MAX_NATURAL_FREQUENCIES = 1_000
"""Most natural frequencies one search up to a highest frequency may find (estimated from the
string's wave travel time τ: about ``2 τ fmax``). Each root is refined on its own (about 15 ms
for a 300-element string), so 1,000 roots are about 15 s."""

LIMITS: dict[str, tuple[float, str]] = {
    "MAX_STATIONS": (MAX_STATIONS, "stations of a well path (plan, survey, resample)"),
    "MAX_MEASURED_DEPTH_M": (MAX_MEASURED_DEPTH_M, "measured depth of a plan [m]"),
    "MAX_ELEMENTS": (MAX_ELEMENTS, "elements of a drillstring grid"),
    "MAX_FREQUENCIES": (MAX_FREQUENCIES, "frequencies of one frequency axis"),
    "MAX_RPM_POINTS": (MAX_RPM_POINTS, "rotary speeds of a bounce diagram"),
    "MAX_FREQUENCY_HZ": (MAX_FREQUENCY_HZ, "highest frequency evaluated [Hz]"),
    "MIN_FREQUENCY_HZ": (MIN_FREQUENCY_HZ, "lowest frequency evaluated [Hz]"),
    "MAX_BIT_DEPTHS": (MAX_BIT_DEPTHS, "bit depths of one sweep"),
    "MAX_ELEMENT_FREQUENCIES": (MAX_ELEMENT_FREQUENCIES, "elements x frequencies of one solve"),
    "MAX_SWEEP_CELLS": (MAX_SWEEP_CELLS, "elements x frequencies x depths of one analysis"),
    "MAX_NATURAL_FREQUENCIES": (MAX_NATURAL_FREQUENCIES, "natural frequencies one search finds"),
    "MAX_PLACEMENT_POINTS": (MAX_PLACEMENT_POINTS, "bit depths x tool positions of a map"),
    "MAX_HELD_ELEMENTS": (MAX_HELD_ELEMENTS, "grid elements held at once over a depth sweep"),
}
"""Every limit: name → (value, what it bounds), for the documentation and the tests."""


def count_text(count: float) -> str:
    """A size estimate as a message shows it: the whole number below 1e7, else three digits
    (``about 3.2e+12``), or ``more than 1e308`` when the estimate overflowed.

    Parameters
    ----------
    count : float
        The estimate (possibly inf or NaN from an overflowing input).

    Returns
    -------
    str
    """
    if not math.isfinite(count):
        return "more than 1e308"
    if count < 1e7:
        return str(math.ceil(count))
    return f"about {count:.3g}"


def check_size(
    count: float,
    limit: float,
    *,
    what: str,
    parameter: str | None = None,
    file: str | None = None,
    where: str | None = None,
    hint: str = "",
) -> int:
    """Refuse a size estimate above its limit, before anything of that size is allocated.

    Parameters
    ----------
    count : float
        The estimated size (an int, or a float estimate such as ``length / step``; inf and NaN
        from an overflowing input are refused).
    limit : float
        The largest size allowed (one of this module's ``MAX_*``).
    what : str
        What is counted, plural (``"stations"``, ``"elements x frequencies"``).
    parameter : str, optional
        The function argument that sets the size (the error names it; the command line reports
        it under the option that sets it).
    file, where : str, optional
        The file and place in it that set the size (a case file's field).
    hint : str
        What to change, appended after ``; `` (``"use a larger step"``).

    Returns
    -------
    int
        ``count`` rounded up, when it is within the limit.

    Raises
    ------
    InputError
        ``count`` above ``limit`` (or not a number): ``<count> <what> is more than the <limit>
        allowed; <hint>``.
    """
    value = float(count)
    if math.isfinite(value) and value <= limit:
        return math.ceil(value)
    shown = str(int(limit)) if float(limit).is_integer() and limit < 1e7 else f"{limit:.6g}"
    message = f"{count_text(value)} {what} is more than the {shown} allowed"
    if hint:
        message = f"{message}; {hint}"
    raise InputError(message, parameter=parameter, file=file, where=where)


__all__ = [
    "LIMITS",
    "MAX_BIT_DEPTHS",
    "MAX_ELEMENTS",
    "MAX_ELEMENT_FREQUENCIES",
    "MAX_FREQUENCIES",
    "MAX_FREQUENCY_HZ",
    "MAX_HELD_ELEMENTS",
    "MAX_MEASURED_DEPTH_M",
    "MAX_NATURAL_FREQUENCIES",
    "MAX_PLACEMENT_POINTS",
    "MAX_RPM_POINTS",
    "MAX_STATIONS",
    "MAX_SWEEP_CELLS",
    "MIN_FREQUENCY_HZ",
    "check_size",
    "count_text",
]
