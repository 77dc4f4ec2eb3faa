"""Where a case's string sits in its well at a bit depth, and the rules that placement must
obey: the bit depth inside the well path, drill pipe added or removed at the top only, at most
:data:`MAX_ELEMENTS` elements, every component inside the hole or casing around it.

The rules live here, below the grid builder (:mod:`drillwave.string.builder`, which places the
string by these functions), so that a case is checked against them at load for its own
operating bit depth (:func:`placement_problems`): a case that ``drillwave check`` refuses is
refused by every verb before any work starts. A verb that works at other bit depths
(``--bit-depth``, depth sweeps) has them checked again where it builds each grid.
"""

from __future__ import annotations

import math

import numpy as np

from drillwave.errors import InputError
from drillwave.limits import MAX_ELEMENTS  # one limit for the package (20 000 elements)
from drillwave.units import MD_TOLERANCE


def shallowest_bit_depth_m(case) -> float:
    """The shallowest bit depth the string can reach [m]: all of it but the top drill pipe.

    A string whose top component is not drill pipe reaches only its own length.

    Parameters
    ----------
    case : drillwave.case.Case
    """
    if case.string[0].kind != "drill_pipe":
        return case.string_length_m
    return float(sum(c.length for c in case.string[1:]))


def placed_lengths(case, bit_depth_m: float) -> list[float]:
    """Component lengths [m] for a bit depth (drill pipe added or removed at the top).

    Parameters
    ----------
    case : drillwave.case.Case
    bit_depth_m : float
        Bit depth [m]: the sum of the lengths returned.

    Returns
    -------
    list of float
        One length per ``case.string`` component [m].

    Raises
    ------
    InputError
        If only a top drill pipe can change length and it is not drill pipe, or the depth is
        shallower than the components below the top drill pipe.
    """
    lengths = [c.length for c in case.string]
    difference = bit_depth_m - sum(lengths)
    if abs(difference) <= 1e-9 * max(1.0, bit_depth_m):
        return lengths
    top = case.string[0]
    if top.kind != "drill_pipe":
        raise InputError(
            f"the string cannot reach the bit depth {bit_depth_m:.2f} m: it is "
            f"{sum(lengths):.2f} m long and its top component is a {top.kind}, not drill_pipe "
            "(only drill pipe is added or removed at the top)",
            file=case.source,
            where="operation.bit_depth",
        )
    if lengths[0] + difference < 0:
        below = sum(lengths[1:])
        raise InputError(
            f"the string cannot reach the bit depth {bit_depth_m:.2f} m: the components below "
            f"the top drill pipe are {below:.2f} m long; the bit depth must be at least that",
            file=case.source,
            where="operation.bit_depth",
        )
    lengths[0] += difference
    return lengths


def joint_count(component, length: float) -> int:
    """Whole joints in a pipe component of ``length`` [m] (at least one).

    Parameters
    ----------
    component : drillwave.case.Component
        A component with a ``joint_length``.
    length : float
        Its placed length [m].
    """
    return max(1, round(length / component.joint_length))


def element_segments(
    component, length: float, element_length: float, tool_joints_as_elements: bool
) -> list[tuple[float, bool]]:
    """(length [m], is_tool_joint) of the elements a component of ``length`` is cut into.

    Parameters
    ----------
    component : drillwave.case.Component
    length : float
        Its placed length [m].
    element_length : float
        Longest element [m].
    tool_joints_as_elements : bool
        Cut a component with tool joints joint by joint into body and tool-joint elements.
    """
    if length <= 0:
        return []
    is_spring = component.axial_stiffness is not None or component.torsional_stiffness is not None
    if component.kind == "shock_sub" or (is_spring and component.kind != "bit"):
        return [(length, False)]
    if tool_joints_as_elements and component.tool_joint is not None:
        tj = component.tool_joint.length
        n_joints = joint_count(component, length)
        joint_actual = length / n_joints
        body = joint_actual - tj
        if body <= 0:
            return [(length, False)]
        per_body = max(1, math.ceil(body / element_length - 1e-9))
        out: list[tuple[float, bool]] = []
        for _ in range(n_joints):
            out.extend([(body / per_body, False)] * per_body)
            out.append((tj, True))
        return out
    count = max(1, math.ceil(length / element_length - 1e-9))
    return [(length / count, False)] * count


def contact_diameter_m(component) -> float:
    """The diameter a component touches the wall with [m]: the blade OD of a stabilizer, else
    the tool-joint OD where it has tool joints, else its OD.

    Parameters
    ----------
    component : drillwave.case.Component
    """
    if component.kind == "stabilizer" and component.blade_od is not None:
        return component.blade_od
    if component.tool_joint is not None:
        return max(component.od, component.tool_joint.od)
    return component.od


def path_field(case) -> str:
    """The field of the case's well path: ``well.survey``, ``well.stations`` or ``well.plan``.

    Parameters
    ----------
    case : drillwave.case.Case
    """
    well = case.well
    return "well.survey" if well.survey else ("well.stations" if well.stations else "well.plan")


def check_placement(
    case,
    survey,
    bit_depth_m: float | None = None,
    *,
    element_length_m: float | None = None,
    tool_joints_as_elements: bool | None = None,
):
    """The bit depth, component lengths and elements of the string placed at a bit depth, or
    the first rule of placement it breaks.

    Parameters
    ----------
    case : drillwave.case.Case
    survey : drillwave.well.survey.Survey
        The case's well path (SI).
    bit_depth_m : float, optional
        Bit depth [m]; default the case's operating point.
    element_length_m : float, optional
        Longest element [m]; default ``case.grid.element_length``.
    tool_joints_as_elements : bool, optional
        Default ``case.grid.tool_joints_as_elements``.

    Returns
    -------
    depth : float
        The bit depth [m] (at the end of the well path where it is beyond it by round-off).
    lengths : list of float
        Placed length per component [m].
    segments : list of list of (float, bool)
        Per component, its elements (:func:`element_segments`).

    Raises
    ------
    InputError
        A bit depth that is not > 0, beyond the well path or out of the string's reach; a well
        path that does not start at the surface; more than :data:`MAX_ELEMENTS` elements; a
        string without an element of positive length; a component wider than the hole.
    """
    depth = case.bit_depth_m if bit_depth_m is None else float(bit_depth_m)
    if not math.isfinite(depth) or depth <= 0:
        raise InputError(
            f"bit depth must be a finite number > 0, got {depth:.6g}",
            file=case.source,
            where="operation.bit_depth",
        )
    element_length = element_length_m or case.grid.element_length
    if element_length <= 0:
        raise InputError(
            "element length must be > 0", file=case.source, where="grid.element_length"
        )
    tj_elements = (
        case.grid.tool_joints_as_elements
        if tool_joints_as_elements is None
        else tool_joints_as_elements
    )
    if survey.md_m[0] > 1e-9:
        raise InputError(
            f"the well path starts at MD {survey.md_m[0]:.2f} m; it must start at the surface "
            "(MD 0) so that the string can be placed in it",
            file=case.source,
            where=path_field(case),
        )
    last_md = float(survey.md_m[-1])
    if depth > last_md + MD_TOLERANCE * max(last_md, 1.0):  # beyond round-off (units)
        raise InputError(
            f"the bit depth {depth:.2f} m is beyond the well path, which ends at {last_md:.2f} m",
            file=case.source,
            where="operation.bit_depth",
        )
    depth = min(depth, last_md)  # at the end of the well path up to round-off
    lengths = placed_lengths(case, depth)
    estimate = sum(math.ceil(length / element_length) for length in lengths)
    if estimate > MAX_ELEMENTS:
        raise InputError(
            f"{estimate} elements of {element_length:.3g} m is more than the {MAX_ELEMENTS} "
            "allowed; use a longer grid.element_length",
            file=case.source,
            where="grid.element_length",
        )
    segments = [
        element_segments(component, length, element_length, tj_elements)
        for component, length in zip(case.string, lengths, strict=True)
    ]
    _check_fit(case, depth, segments)
    return depth, lengths, segments


def _check_fit(case, depth: float, segments) -> None:
    """Every element's contact diameter within the hole (or casing) at its middle MD, the
    middles taken exactly as the grid takes them (node MDs summed over all elements, the last
    node at the bit depth)."""
    seg_length = np.array([seg for comp in segments for seg, _ in comp], dtype=float)
    if seg_length.size == 0:
        raise InputError(
            "the string has no element of positive length", file=case.source, where="string"
        )
    owner = np.array([i for i, comp in enumerate(segments) for _ in comp], dtype=int)
    contact = np.array([contact_diameter_m(c) for c in case.string])[owner]
    node_md = np.concatenate([[0.0], np.cumsum(seg_length)])
    node_md[-1] = depth
    mid_md = 0.5 * (node_md[:-1] + node_md[1:])
    cased = mid_md < case.well.casing_shoe_md
    casing_id = case.well.casing_id or case.well.hole_diameter
    hole = np.where(cased, casing_id, case.well.hole_diameter)
    too_big = np.flatnonzero(contact > hole)  # full gauge (equal) is allowed
    if too_big.size:
        first = int(too_big[0])
        i = int(owner[first])
        raise InputError(
            f"the {case.string[i].kind}'s outer diameter {contact[first] * 1e3:.1f} mm does not "
            f"fit the hole ({hole[first] * 1e3:.1f} mm) at MD {mid_md[first]:.1f} m; it must "
            "not be larger than the hole or casing ID",
            file=case.source,
            where=f"string[{i}]",
        )


def placement_problems(case, survey) -> list[InputError]:
    """The rule of placement the case breaks at its own operating bit depth, if any
    (:func:`check_placement`), for the checks at load.

    Parameters
    ----------
    case : drillwave.case.Case
    survey : drillwave.well.survey.Survey or None
        Its well path; None (a path that could not be made: its problems are reported
        already) checks nothing.

    Returns
    -------
    list of InputError
    """
    if survey is None:
        return []
    try:
        check_placement(case, survey)
    except InputError as exc:
        return [exc]
    return []
