"""Torque and drag of a case: the operating point and the broomstick chart.

The case-level face of :mod:`drillwave.mechanics.torque_drag` (which works on arrays only): the
string model supplies the grid, the mud density, the friction factors per element and the
operating point.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from drillwave.errors import InputError
from drillwave.mechanics.torque_drag import (
    MODES,
    BroomstickResult,
    TorqueDragResult,
    friction_sweep,
)
from drillwave.mechanics.torque_drag import torque_drag as torque_drag_of_grid
from drillwave.string.grid import Grid

BROOMSTICK_FACTORS = (0.1, 0.2, 0.3, 0.4, 0.5)
"""Open-hole friction factors of the case broomstick chart, with the case's own factor added."""

BROOMSTICK_DEPTHS = 20
"""Number of bit depths of the case broomstick chart."""


def torque_drag(
    case, grid: Grid | None = None, *, modes: Sequence[str] = MODES
) -> TorqueDragResult:
    """Torque and drag of a case at its operating point, for ``modes`` (default all).

    Parameters
    ----------
    case : drillwave.case.Case
        A validated case with a ``friction`` section; mud density from ``fluid.density``,
        WOB and bit torque from ``operation``.
    grid : Grid, optional
        The case's grid; built with :func:`drillwave.string.builder.build_grid` when omitted.
    modes : sequence of str, optional
        Modes to compute (subset of :data:`MODES`); default all.

    Returns
    -------
    TorqueDragResult

    Raises
    ------
    InputError
        Without a friction section, or on inputs :func:`torque_drag` refuses (located in the
        case file).
    """
    friction = case.require_friction()
    if grid is None:
        from drillwave.string.builder import build_grid

        grid = build_grid(case)
    try:
        return torque_drag_of_grid(
            grid,
            mud_density_kg_m3=case.fluid.density,
            friction_cased=friction.cased,
            friction_open_hole=friction.open_hole,
            wob_n=case.operation.wob,
            bit_torque_nm=case.operation.bit_torque,
            modes=tuple(modes),
        )
    except InputError as exc:
        raise exc.located(file=case.source) from None


def broomstick(
    case,
    *,
    bit_depths_m: Sequence[float] | None = None,
    friction_factors: Sequence[float] | None = None,
) -> BroomstickResult:
    """Broomstick chart of a case: hookload vs bit depth for several open-hole factors.

    The cased factor is held at the case's ``friction.cased``; the open-hole factor is swept.

    Parameters
    ----------
    case : drillwave.case.Case
        A validated case with a ``friction`` section.
    bit_depths_m : sequence of float, optional
        Bit depths [m]; default :data:`BROOMSTICK_DEPTHS` depths evenly from 1/20 of the
        operating bit depth (or the shallowest depth the string reaches, if deeper) to the
        operating bit depth.
    friction_factors : sequence of float, optional
        Open-hole factors [-]; default :data:`BROOMSTICK_FACTORS` and the case's own
        ``friction.open_hole``.

    Returns
    -------
    BroomstickResult (modes ``trip_out``, ``trip_in``, ``rotating``)
    """
    friction = case.require_friction()
    from drillwave.string.builder import grids_for_depths, shallowest_bit_depth_m

    bit = case.bit_depth_m
    if bit_depths_m is None:
        shallowest = max(bit / BROOMSTICK_DEPTHS, shallowest_bit_depth_m(case) + 1.0)
        bit_depths_m = np.linspace(min(shallowest, bit), bit, BROOMSTICK_DEPTHS)
    if friction_factors is None:
        friction_factors = sorted({*BROOMSTICK_FACTORS, float(friction.open_hole)})
    grids = grids_for_depths(case, bit_depths_m)
    try:
        return friction_sweep(
            grids,
            friction_factors,
            mud_density_kg_m3=case.fluid.density,
            cased_factor_fixed=friction.cased,
        )
    except InputError as exc:
        raise exc.located(file=case.source) from None
