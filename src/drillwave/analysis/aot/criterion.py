"""The dynamic-friction criterion of Shor (2016) eq. 4.11 and the AOTs of a case."""

from __future__ import annotations

import math

import numpy as np

from drillwave.case import Case
from drillwave.errors import InputError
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

MOVE_MODES = ("with_shock_sub", "source")
"""How the placement map moves the AOT (see :func:`aot`)."""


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


def dynamic_fraction(dynamic, length_m, normal_force_n=None) -> np.ndarray:
    """Length-weighted fraction of elements in dynamic friction [-], over axis 0.

    With ``normal_force_n`` only elements in wall contact (``N > 0``) count, in the numerator
    and the denominator: the fraction of the string held by wall friction that the tool frees.
    Elements without contact satisfy eq. 4.11 trivially (``|F| ≥ 0``) and would otherwise
    count as freed, so that a long vertical section inflates the figure. A string with no
    wall contact at all has nothing to free and gives 1.

    Parameters
    ----------
    dynamic : array_like of bool, shape (n, ...)
        Whether each element is in dynamic friction (eq. 4.11, :func:`dynamic_friction`).
    length_m : array_like, shape (n,)
        Element lengths [m], the weights.
    normal_force_n : array_like, shape (n,), optional
        Element normal force [N]; when given, only elements with ``N > 0`` count.

    Returns
    -------
    ndarray, shape (...), or float
        Fraction in [0, 1] [-].
    """
    dyn = np.asarray(dynamic, dtype=bool)
    length = np.asarray(length_m, dtype=float)
    if normal_force_n is not None:
        length = length * (np.asarray(normal_force_n, dtype=float) > 0.0)
        if not np.any(length > 0):
            return np.ones(dyn.shape[1:]) if dyn.ndim > 1 else np.float64(1.0)
    length = np.broadcast_to(length.reshape(length.shape + (1,) * (dyn.ndim - 1)), dyn.shape)
    # The same reduction above and below the line, so that an all-dynamic string gives 1.0
    # exactly rather than 1 + 1 ulp.
    return np.sum(np.where(dyn, length, 0.0), axis=0) / np.sum(length, axis=0)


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
            f"the AOT force must be a number, got {force_n!r}",
            parameter="force_n",
        ) from None
    if not math.isfinite(value) or value <= 0:
        raise InputError(
            f"the AOT force must be finite and > 0 N, got {force_n!r}",
            parameter="force_n",
        )
    return value
