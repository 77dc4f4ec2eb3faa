"""The dynamic-friction criterion of Shor (2016) eq. 4.11 and the AOTs of a case."""

from __future__ import annotations

import math

import numpy as np

from drillwave.case import Case
from drillwave.errors import InputError, format_value
from drillwave.model import AotTool, aot_tools

PLACEMENT_DEPTHS = 20
"""Default number of bit depths of the placement map."""

PLACEMENT_DISTANCES = 60
"""Default number of AOT-to-bit distances of the placement map: fine enough to resolve the
standing-wave pattern (half a wavelength is about 160 m at 16 Hz, and 1500 m / 60 = 25 m)."""

PLACEMENT_MAX_DISTANCE_M = 1500.0
"""Default largest AOT-to-bit distance of the placement map [m]."""

LATERAL_INCLINATION_DEG = 80.0
"""Inclination from which the well counts as lateral for the default bit depths [deg]."""

CRITERIA = ("stand", "element")
"""How the static-friction limit is taken (see :func:`friction_limit_n`)."""

STAND_JOINTS = 3
"""Joints per stand for the default reference length [-]."""

DEFAULT_STAND_LENGTH_M = 27.432
"""Reference length when the top drill pipe gives no joint length [m]: a stand of three
30 ft (Range 2) joints, 90 ft."""

BEST_TOLERANCE = 0.01
"""The best distance is the shortest whose fraction is within this share of the best [-]."""

BAND_TOLERANCE = 0.05
"""The band of good distances: fractions within this share of the best [-]."""

MOVE_MODES = ("with_shock_sub", "source")
"""How the placement map moves the AOT (see :func:`aot`)."""

AMPLITUDE_RULES = ("self_consistent", "fixed")
"""Amplitude of the Coulomb equivalent (:func:`amplitude_rule_of`)."""

FORCE_MODELS = ("pair", "external")
"""How the tool's force acts (:func:`force_model_of`)."""


# ---------------------------------------------------------------------------------------------
# Pure array functions


def element_force_amplitude(force_below, force_above) -> np.ndarray:
    """Mean ``|F|`` at the two ends of each element [N].

    Parameters
    ----------
    force_below : array_like (n+1, ...)
        Internal force just below each node [N] (``Response.force``); row ``e`` is the force at
        the top of element ``e``.
    force_above : array_like (n+1, ...)
        Internal force just above each node [N] (``Response.force_above``); row ``e + 1`` is
        the force at the bottom of element ``e``.

    Returns
    -------
    ndarray (n, ...)
    """
    below = np.abs(np.asarray(force_below))
    above = np.abs(np.asarray(force_above))
    return 0.5 * (below[:-1] + above[1:])


def dynamic_friction(element_force_n, normal_force_n, static_friction) -> np.ndarray:
    """Shor (2016) eq. 4.11: ``|F_i| ≥ μ_s F_n,i`` per element (broadcasting).

    Parameters
    ----------
    element_force_n : array_like (n, ...)
        Force amplitude reaching each element [N].
    normal_force_n : array_like (n,)
        Element normal force [N].
    static_friction : array_like (n,)
        Static friction factor [-].

    Returns
    -------
    ndarray of bool (n, ...)
    """
    force = np.asarray(element_force_n, dtype=float)
    limit = np.asarray(static_friction, dtype=float) * np.asarray(normal_force_n, dtype=float)
    limit = limit.reshape(limit.shape + (1,) * (force.ndim - 1))
    return force >= limit


def friction_limit_n(
    normal_force_n, length_m, static_friction, *, criterion: str, reference_length_m: float
) -> np.ndarray:
    """The force amplitude each element must see to be freed from static friction [N].

    ``element``: Shor (2016) eq. 4.11 as printed, ``μ_s F_n,e`` with ``F_n,e`` the element's
    whole normal force — proportional to the element length, so the answer depends on the
    mesh. ``stand``: ``μ_s N′_e L_ref`` with ``N′_e = F_n,e / L_e`` the normal force per length
    and ``L_ref`` a stated reference length (one stand, as the dissertation reports the normal
    force per stand, Fig. 4.21): a property of the string and the well at that point, which
    converges as the mesh is refined (docs/models/aot-criterion.md).

    Parameters
    ----------
    normal_force_n : array_like, shape (n,)
        Element normal force [N].
    length_m : array_like, shape (n,)
        Element lengths [m], > 0.
    static_friction : array_like, shape (n,)
        Static friction factor [-].
    criterion : {'stand', 'element'}
    reference_length_m : float
        ``L_ref`` [m] (used by ``stand``).

    Returns
    -------
    ndarray, shape (n,)
    """
    normal = np.asarray(normal_force_n, dtype=float)
    mu = np.asarray(static_friction, dtype=float)
    if criterion == "element":
        return mu * normal
    if criterion == "stand":
        return mu * normal / np.asarray(length_m, dtype=float) * float(reference_length_m)
    raise InputError(
        f"criterion '{criterion}' is not one of {', '.join(CRITERIA)}", parameter="criterion"
    )


def criterion_of(case: Case, criterion: str | None, reference_length_m: float | None):
    """The criterion and reference length an AOT analysis uses: the arguments, else the case's
    ``aot`` section, else ``stand`` over one stand of the top drill pipe.

    Parameters
    ----------
    case : Case
    criterion : {'stand', 'element'}, optional
    reference_length_m : float, optional
        [m], > 0.

    Returns
    -------
    criterion : str
    reference_length_m : float
        [m].
    """
    from drillwave.errors import number_argument

    chosen = case.aot.criterion if criterion is None else criterion
    if chosen not in CRITERIA:
        raise InputError(
            f"criterion '{chosen}' is not one of {', '.join(CRITERIA)}", parameter="criterion"
        )
    if reference_length_m is not None:
        length = number_argument(reference_length_m, "reference_length_m", above=0.0)
    elif case.aot.reference_length is not None:
        length = case.aot.reference_length
    else:
        top = case.string[0]
        joint = getattr(top, "joint_length", None) if top.kind == "drill_pipe" else None
        length = STAND_JOINTS * joint if joint else DEFAULT_STAND_LENGTH_M
    return chosen, float(length)


def amplitude_rule_of(case: Case, amplitude: str | None) -> str:
    """The amplitude rule of the Coulomb damping: the argument, else ``aot.amplitude``.

    ``self_consistent``: eq. 4.5 per element at the amplitude the model computes there
    (:mod:`drillwave.analysis.coulomb`); ``fixed``: ``damping.axial_amplitude`` everywhere.

    Parameters
    ----------
    case : Case
    amplitude : {'self_consistent', 'fixed'}, optional

    Returns
    -------
    str
    """
    chosen = case.aot.amplitude if amplitude is None else amplitude
    if chosen not in AMPLITUDE_RULES:
        raise InputError(
            f"amplitude '{chosen}' is not one of {', '.join(AMPLITUDE_RULES)}",
            parameter="amplitude",
        )
    return chosen


def shock_sub_below(case: Case, tool: AotTool) -> bool:
    """Whether a shock sub sits directly below the tool in ``case.string``.

    Parameters
    ----------
    case : Case
    tool : AotTool
    """
    below = case.string[tool.index + 1] if tool.index + 1 < len(case.string) else None
    return below is not None and below.kind == "shock_sub"


def force_model_of(case: Case, tools, force_model: str | None) -> str:
    """How the tools' force acts: the argument, else ``aot.force_model``, else ``pair`` when a
    shock sub sits directly below every tool and ``external`` otherwise.

    ``pair``: the pump-open pressure acts on both ends of the shock sub, equal and opposite
    forces (the part above pushed towards the surface, the part below towards the bit);
    ``external``: Shor (2016) eq. 4.6, one force at the tool's lower end.

    Parameters
    ----------
    case : Case
    tools : sequence of AotTool
    force_model : {'pair', 'external'}, optional

    Returns
    -------
    str

    Raises
    ------
    InputError
        An unknown model; ``pair`` for a tool with no shock sub directly below it.
    """
    chosen = case.aot.force_model if force_model is None else force_model
    with_shock = all(shock_sub_below(case, t) for t in tools)
    if chosen is None:
        return "pair" if with_shock else "external"
    where = (
        {"parameter": "force_model"}
        if force_model is not None
        else {
            "file": case.source,
            "where": "aot.force_model",
        }
    )
    if chosen not in FORCE_MODELS:
        raise InputError(f"force_model '{chosen}' is not one of {', '.join(FORCE_MODELS)}", **where)
    if chosen == "pair" and not with_shock:
        bare = next(t for t in tools if not shock_sub_below(case, t))
        raise InputError(
            f"force_model 'pair' acts across the shock sub directly below the AOT, and "
            f"string[{bare.index}] ({bare.name}) has none; give force_model 'external' (Shor "
            "2016 eq. 4.6's point force) or put a shock_sub below it",
            **where,
        )
    return chosen


def tool_sources(tool: AotTool, grid, force_model: str) -> list:
    """The tool's harmonic sources in ``grid``: one force at its node (``external``), or −F at
    its node and +F at the node below its shock-sub spring (``pair``).

    Parameters
    ----------
    tool : AotTool
        Placed in ``grid`` (its ``node`` set).
    grid : Grid
        The string; the element below the tool's node is its shock sub for ``pair``.
    force_model : {'pair', 'external'}

    Returns
    -------
    list of Source
    """
    below = grid.components[tool.index + 1].last_element if force_model == "pair" else None
    return list(tool.sources(force_model, below))


def quasi_static_reach(
    normal_force_n, static_friction, length_m, node: int, force_n: float
) -> tuple[float, float]:
    """Lengths of string above and below a tool that its force can drag against static
    friction, treating the string as rigid (a quasi-static cross-check of the dynamic
    fraction).

    Going out from the tool's node, the static friction to overcome accumulates element by
    element, ``Σ μ_s,e F_n,e``; the reach on each side is the length over which that sum stays
    at most the tool's force (the last element counted in part, linearly). No dynamics, no
    stiffness: an upper bound where the string is short and stiff against the wave length, a
    plain reference elsewhere.

    Parameters
    ----------
    normal_force_n : array_like, shape (n,)
        Element normal force [N].
    static_friction : array_like, shape (n,)
        Static friction factor [-].
    length_m : array_like, shape (n,)
        Element lengths [m].
    node : int
        Node of the tool's force (0 = surface, n = bit).
    force_n : float
        Force amplitude of the tool [N], > 0.

    Returns
    -------
    above_m, below_m : float
        Reach towards the surface and towards the bit [m].
    """
    capacity = np.asarray(static_friction, dtype=float) * np.asarray(normal_force_n, dtype=float)
    length = np.asarray(length_m, dtype=float)

    def reach(cap: np.ndarray, lengths: np.ndarray) -> float:
        total = np.cumsum(cap)
        full = int(np.searchsorted(total, force_n, side="right"))  # elements fully dragged
        out = float(np.sum(lengths[:full]))
        if full < cap.size and cap[full] > 0:
            before = total[full - 1] if full > 0 else 0.0
            out += float(lengths[full] * (force_n - before) / cap[full])
        return out

    above = reach(capacity[:node][::-1], length[:node][::-1])
    below = reach(capacity[node:], length[node:])
    return above, below


def placement_score(fraction, distance_m, window_m: float) -> np.ndarray:
    """The fraction averaged over the distances within ``± window_m / 2`` of each distance.

    Parameters
    ----------
    fraction : array_like, shape (d, p)
        Dynamic fraction per depth and distance [-].
    distance_m : array_like, shape (p,)
        Distances [m].
    window_m : float
        Width of the window [m], ≥ 0 (0: the fraction itself).

    Returns
    -------
    ndarray, shape (d, p)
    """
    frac = np.atleast_2d(np.asarray(fraction, dtype=float))
    dist = np.asarray(distance_m, dtype=float)
    near = np.abs(dist[:, None] - dist[None, :]) <= 0.5 * float(window_m) * (1 + 1e-12)
    return frac @ near.T / near.sum(axis=1)


def best_distances(
    fraction,
    distance_m,
    *,
    window_m: float = 0.0,
    tolerance: float = BEST_TOLERANCE,
    band: float = BAND_TOLERANCE,
):
    """The best AOT distance per depth and the band of good ones.

    Both are taken on the *score*, the fraction averaged over a window of distances
    (:func:`placement_score`; the AOT analyses use a quarter wavelength of the tool's
    frequency, docs/models/aot-criterion.md). The best is the **shortest** distance whose
    score is within ``tolerance`` (relative) of the largest score of that depth, so that a
    flat optimum does not make the answer jump between distances far apart; the band is the
    run of neighbouring distances around the best whose scores all stay within ``band`` of
    the largest (a contiguous interval: distances outside the run may be far worse).

    Parameters
    ----------
    fraction : array_like, shape (d, p)
        Dynamic fraction per depth and distance [-].
    distance_m : array_like, shape (p,)
        Distances [m], ascending.
    window_m : float
        Width of the averaging window [m] (0: the fraction itself).
    tolerance : float
        Share of the best score within which the shortest distance is taken [-].
    band : float
        Share of the best score that defines the band [-].

    Returns
    -------
    best_m : ndarray, shape (d,)
        [m].
    band_m : ndarray, shape (d, 2)
        Shortest and longest distance of the contiguous band around the best [m].
    """
    dist = np.asarray(distance_m, dtype=float)
    score = placement_score(fraction, dist, window_m)
    top = score.max(axis=1, keepdims=True)
    # a relative margin of 1e-12 keeps equal scores equal after the averaging's round-off
    near = score >= top * (1.0 - tolerance) - 1e-12 * top
    best_index = np.argmax(near, axis=1)
    inside = score >= top * (1.0 - band) - 1e-12 * top
    positions = np.arange(dist.size)[None, :]
    # the run of `inside` around the best: bounded by the nearest outside points on each side
    outside_left = np.where(~inside & (positions < best_index[:, None]), positions, -1)
    outside_right = np.where(~inside & (positions > best_index[:, None]), positions, dist.size)
    lo = outside_left.max(axis=1) + 1
    hi = outside_right.min(axis=1) - 1
    return dist[best_index], np.stack([dist[lo], dist[hi]], axis=1)


def best_window_m(model, frequency_hz: float) -> float:
    """The averaging window of the best distance: a quarter wavelength ``c / (4 f)`` of the
    tool's frequency in the top drill pipe (its axial wave speed ``c``) [m].

    Parameters
    ----------
    model : drillwave.model.StringModel
        Axial model (its line's wave speed of element 0).
    frequency_hz : float
        Tool frequency [Hz], > 0.
    """
    return float(model.line.wave_speed_m_s[0]) / (4.0 * float(frequency_hz))


def dynamic_share(force_top_n, force_bottom_n, limit_n, *, criterion: str) -> np.ndarray:
    """Share of each element's length in dynamic friction [-], in [0, 1] (broadcasting).

    ``stand``: the force amplitude is taken linear along the element between its two ends, and
    the share is the part of the element where it reaches the element's limit
    (``μ_s N′ L_ref``, constant along the element): the freed length is then resolved below
    the element length, so that it converges with the mesh (docs/models/aot-criterion.md).
    ``element``: Shor (2016) eq. 4.11 as printed, all or nothing: 1 where the mean of ``|F|`` at
    the two ends reaches ``μ_s F_n``.

    Parameters
    ----------
    force_top_n, force_bottom_n : array_like, shape (n, ...)
        ``|F|`` at the top and the bottom end of each element [N].
    limit_n : array_like, shape (n,)
        Static-friction limit of each element [N] (:func:`friction_limit_n`).
    criterion : {'stand', 'element'}

    Returns
    -------
    ndarray, shape (n, ...)
    """
    top = np.abs(np.asarray(force_top_n))
    bottom = np.abs(np.asarray(force_bottom_n))
    limit = np.asarray(limit_n, dtype=float)
    limit = limit.reshape(limit.shape + (1,) * (top.ndim - 1))
    if criterion == "element":
        return (0.5 * (top + bottom) >= limit).astype(float)
    hi, lo = np.maximum(top, bottom), np.minimum(top, bottom)
    span = hi - lo
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        partial = np.clip((hi - limit) / span, 0.0, 1.0)
    return np.where(span > 0, partial, (hi >= limit).astype(float))


def dynamic_fraction(dynamic, length_m, normal_force_n=None) -> np.ndarray:
    """Length-weighted fraction of the string in dynamic friction [-], over axis 0.

    With ``normal_force_n`` only elements in wall contact (``N > 0``) count, in the numerator
    and the denominator: the fraction of the string held by wall friction that the tool frees.
    Elements without contact satisfy eq. 4.11 trivially (``|F| ≥ 0``) and would otherwise
    count as freed, so that a long vertical section inflates the figure. A string with no
    wall contact at all has nothing to free and gives 1.

    Parameters
    ----------
    dynamic : array_like of bool or float, shape (n, ...)
        Whether each element is in dynamic friction (eq. 4.11, :func:`dynamic_friction`), or
        the share of its length that is (:func:`dynamic_share`).
    length_m : array_like, shape (n,)
        Element lengths [m], the weights.
    normal_force_n : array_like, shape (n,), optional
        Element normal force [N]; when given, only elements with ``N > 0`` count.

    Returns
    -------
    ndarray, shape (...), or float
        Fraction in [0, 1] [-].
    """
    dyn = np.asarray(dynamic)
    share = dyn.astype(float) if dyn.dtype == bool else np.asarray(dyn, dtype=float)
    length = np.asarray(length_m, dtype=float)
    if normal_force_n is not None:
        length = length * (np.asarray(normal_force_n, dtype=float) > 0.0)
        if not np.any(length > 0):
            return np.ones(share.shape[1:]) if share.ndim > 1 else np.float64(1.0)
    length = np.broadcast_to(length.reshape(length.shape + (1,) * (share.ndim - 1)), share.shape)
    # The same reduction above and below the line, so that an all-dynamic string gives 1.0
    # exactly rather than 1 + 1 ulp.
    return np.sum(np.where(share >= 1.0, length, length * share), axis=0) / np.sum(length, axis=0)


# ---------------------------------------------------------------------------------------------
# Case helpers


def case_tools(case: Case, force_n: float | None = None) -> tuple[AotTool, ...]:
    """The case's AOTs (:func:`drillwave.model.aot_tools`), or InputError when it has none.

    Parameters
    ----------
    case : Case
    force_n : float, optional
        One force amplitude for every tool instead of the case's [N].
    """
    tools = aot_tools(case, force_n=force_n)
    if not tools:
        raise InputError(
            "the case has no aot component (kind: aot) in its string",
            file=case.source,
            where="string",
        )
    return tools


def _check_force(force_n) -> float | None:
    if force_n is None:
        return None
    try:
        value = float(force_n)
    except (TypeError, ValueError):
        raise InputError(
            f"the AOT force must be a number, got {format_value(force_n)}",
            parameter="force_n",
        ) from None
    if not math.isfinite(value) or value <= 0:
        raise InputError(
            f"the AOT force must be finite and > 0 N, got {format_value(force_n)}",
            parameter="force_n",
        )
    return value
