"""Torque and drag of a case: the operating point and the broomstick chart.

The case-level face of :mod:`drillwave.mechanics.torque_drag` (which works on arrays only): the
string model supplies the grid, the mud density, the friction factors per element and the
operating point.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from drillwave.case import as_case
from drillwave.errors import InputError
from drillwave.mechanics.torque_drag import (
    MODES,
    BroomstickResult,
    TorqueDragResult,
    friction_sweep,
)
from drillwave.model import FrictionFactors, as_model, models_for_depths
from drillwave.results import for_case

BROOMSTICK_FACTORS = (0.1, 0.2, 0.3, 0.4, 0.5)
"""Open-hole friction factors of the case broomstick chart, with the case's own factor added."""

BROOMSTICK_DEPTHS = 20
"""Number of bit depths of the case broomstick chart."""


def torque_drag(
    case, *, bit_depth_m: float | None = None, modes: Sequence[str] = MODES
) -> TorqueDragResult:
    """Torque and drag of a case at its operating point, for ``modes`` (default all).

    Parameters
    ----------
    case : Case, str or drillwave.model.StringModel
        A validated case (or an embedded case's name, or a case file) with a ``friction``
        section — mud density from ``fluid.density``, WOB and bit torque from
        ``operation`` — or a model of it at the bit depth of interest.
    bit_depth_m : float, optional
        Bit depth [m]; default the case's operating point (or the model's).
    modes : sequence of str, optional
        Modes to compute (subset of :data:`MODES`); default all.

    Returns
    -------
    TorqueDragResult

    Raises
    ------
    InputError
        Without a friction section, or on inputs the soft-string model refuses (located in
        the case file).
    """
    model = as_model(case, bit_depth_m=bit_depth_m)
    return for_case(model.torque_drag(modes), model.case)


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
    from drillwave.string.builder import shallowest_bit_depth_m

    case = as_case(case)
    friction = FrictionFactors.from_case(case)
    bit = case.bit_depth_m
    if bit_depths_m is None:
        shallowest = max(bit / BROOMSTICK_DEPTHS, shallowest_bit_depth_m(case) + 1.0)
        bit_depths_m = np.linspace(min(shallowest, bit), bit, BROOMSTICK_DEPTHS)
    if friction_factors is None:
        friction_factors = sorted({*BROOMSTICK_FACTORS, float(friction.open_hole)})
    grids = [model.grid for model in models_for_depths(case, bit_depths_m)]
    try:
        result = friction_sweep(
            grids,
            friction_factors,
            mud_density_kg_m3=case.fluid.density,
            cased_factor_fixed=friction.cased,
        )
    except InputError as exc:
        raise exc.located(file=case.source) from None
    return for_case(result, case)
