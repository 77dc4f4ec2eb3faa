"""Torque and drag of a case: the operating point and the broomstick chart.

The case-level face of :mod:`drillwave.mechanics.torque_drag` (which works on arrays only): the
string model supplies the grid, the mud density, the friction factors per element and the
operating point.

Warnings
--------
The results carry a warning (:attr:`drillwave.results.Result.warnings`, in the case's units)
when the numbers are computed but physically suspect:

- **negative hookload** (:func:`torque_drag_warnings`): the axial force at the top of the string
  is negative in a mode, i.e. the string would have to be pushed into the hole from the
  surface; in an off-bottom mode it does not go in under its own weight;
- **a WOB the string cannot deliver**, by either of two rules:

  1. the axial force at the top is negative in an on-bottom mode (``rotating_on_bottom``,
     ``sliding``): the string's weight less its drag is smaller than the WOB asked for, so the
     rest would have to be pushed from the surface (``wob: 25000`` in an oilfield case is
     25 000 klbf);
  2. *helical lock-up while sliding*: the soft-string model has no wall contact from the helix
     itself. A helically buckled pipe under compression ``F`` presses on the wall with an extra
     ``r F² / (4 E I)`` per length (Mitchell 1986; ``r`` the radial clearance, ``E I`` the
     bending stiffness), and sliding that contact costs ``μ`` times it in drag. Summed over the
     elements the buckling check flags as helically buckled, that drag is taken off the
     sliding hookload; when it exceeds the hookload, the surface has no weight left to slack
     off and the WOB is not delivered (lock-up). A short helix near the bit costs little drag
     and passes; a long one in a high-compression section does not: "long" is measured by the
     drag it adds, not by a fixed length. The estimate is first order (the added drag would
     raise the compression above it, and with it the drag), so it errs towards no warning.
     ``rotating_on_bottom`` is judged by rule 1 only: in the soft-string model a rotating
     string's friction goes to torque, so the helix does not hold WOB back there (its cost is
     torque and bending fatigue, listed by the summary's buckling lines).

- **broomstick** (:func:`broomstick_warnings`): a negative hookload (trip in, in practice) at
  some bit depth and friction factor of the chart.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from drillwave.case import as_case
from drillwave.errors import InputError
from drillwave.limits import MAX_HELD_ELEMENTS, MAX_SWEEP_CELLS, check_size
from drillwave.mechanics.torque_drag import (
    MODES,
    ON_BOTTOM_MODES,
    BroomstickResult,
    TorqueDragResult,
    friction_sweep,
)
from drillwave.model import (
    FrictionFactors,
    as_model,
    check_bit_depths,
    estimated_elements,
    models_for_depths,
)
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
    result = for_case(model.torque_drag(modes), model.case)
    return result.with_warnings(*torque_drag_warnings(result, model.grid, model.case.units))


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

    Raises
    ------
    InputError
        Bit depths the string cannot reach or more than :data:`drillwave.limits.MAX_BIT_DEPTHS`
        (or, estimated, more than :data:`drillwave.limits.MAX_HELD_ELEMENTS` grid elements in
        all) (``bit_depths_m``); more elements × factors than
        :data:`drillwave.limits.MAX_SWEEP_CELLS` (``friction_factors``).
    """
    from drillwave.string.builder import shallowest_bit_depth_m, well_survey

    case = as_case(case)
    friction = FrictionFactors.from_case(case)
    bit = case.bit_depth_m
    if bit_depths_m is None:
        shallowest = max(bit / BROOMSTICK_DEPTHS, shallowest_bit_depth_m(case) + 1.0)
        bit_depths_m = np.linspace(min(shallowest, bit), bit, BROOMSTICK_DEPTHS)
    if friction_factors is None:
        friction_factors = sorted({*BROOMSTICK_FACTORS, float(friction.open_hole)})
    depths = check_bit_depths(case, bit_depths_m, well_survey(case))
    elements = sum(estimated_elements(case, d) for d in depths)
    check_size(
        elements,
        MAX_HELD_ELEMENTS,
        what=f"grid elements over {depths.size} bit depths",
        parameter="bit_depths_m",
        hint="give fewer bit depths",
    )
    n_factors = np.atleast_1d(np.asarray(friction_factors, dtype=object)).size
    check_size(
        elements * n_factors,
        MAX_SWEEP_CELLS,
        what=f"elements x friction factors x bit depths ({n_factors} factors)",
        parameter="friction_factors",
        hint="give fewer factors or fewer bit depths",
    )
    grids = [model.grid for model in models_for_depths(case, depths)]
    try:
        result = friction_sweep(
            grids,
            friction_factors,
            mud_density_kg_m3=case.fluid.density,
            cased_factor_fixed=friction.cased,
        )
    except InputError as exc:
        raise exc.located(file=case.source) from None
    result = for_case(result, case)
    return result.with_warnings(*broomstick_warnings(result, case.units))


# ---------------------------------------------------------------------------------------------
# Warnings (module docstring)


def _force(value_n: float, units: str) -> str:
    from drillwave.units import display_units, from_si

    unit = display_units(units)["force"]
    return f"{float(from_si(value_n, 'force', unit)) + 0.0:.2f} {unit}"


def _length(value_m: float, units: str) -> str:
    from drillwave.units import display_units, from_si

    unit = display_units(units)["length"]
    return f"{float(from_si(value_m, 'length', unit)) + 0.0:.0f} {unit}"


def helical_contact_drag_n(result: TorqueDragResult, grid, mode: str = "sliding") -> float:
    """Drag of the helix's own wall contact over the helically buckled elements [N].

    ``Σ μ r F² / (4 E I) L`` over the elements the buckling check flags as helically buckled in
    ``mode`` (Mitchell 1986 contact force of a helix, ``F`` the element's compression, ``r``
    the radial clearance, ``E I`` the body's bending stiffness, ``μ`` the element's friction
    factor, ``L`` its length): the axial friction the soft-string model leaves out.

    Parameters
    ----------
    result : TorqueDragResult
        Torque and drag of the grid (its buckling check, friction and element lengths).
    grid : drillwave.string.grid.Grid
        The grid it was computed on (Young's modulus, OD and ID per element).
    mode : str
        A computed mode; default ``sliding``.

    Returns
    -------
    float
        [N]; 0 when no element is helically buckled in ``mode``.
    """
    buckling = result.buckling
    flags = np.asarray(buckling.helical.get(mode, ()), dtype=bool)
    if flags.size == 0 or not flags.any():
        return 0.0
    od = np.asarray(grid.od_m, dtype=float)
    idm = np.asarray(grid.id_m, dtype=float)
    ei = np.asarray(grid.youngs_modulus_pa, dtype=float) * np.pi / 64.0 * (od**4 - idm**4)
    compression = np.asarray(buckling.compression_n[mode], dtype=float)
    contact = np.asarray(buckling.radial_clearance_m, dtype=float) * compression**2 / (4.0 * ei)
    drag = np.asarray(result.friction, dtype=float) * contact * np.asarray(result.length_m)
    return float(np.sum(drag[flags]))


def torque_drag_warnings(result: TorqueDragResult, grid, units: str) -> tuple[str, ...]:
    """The warnings of a torque-and-drag result: negative hookloads and a WOB the string cannot
    deliver (the rules of the module docstring).

    Parameters
    ----------
    result : TorqueDragResult
        Torque and drag at one bit depth.
    grid : drillwave.string.grid.Grid
        The grid it was computed on (for the helix's bending stiffness).
    units : {'si', 'oilfield'}
        Unit system of the texts (the case's).

    Returns
    -------
    tuple of str
        One line each; empty when nothing is suspect.
    """
    out: list[str] = []
    hookload = dict(result.hookload_n)
    for mode, value in hookload.items():
        if mode in ON_BOTTOM_MODES and result.wob_n > 0.0:
            continue  # said below, with the WOB
        if value < 0.0:
            out.append(
                f"the {mode} hookload is {_force(value, units)}: the string would have to be "
                "pushed into the hole, it does not go in under its own weight; check the "
                "friction factors and the weight of the string above the high-drag section"
            )
    from drillwave.units import display_units

    force_unit = display_units(units)["force"]
    wob = _force(result.wob_n, units)
    pushed = {m: v for m, v in hookload.items() if m in ON_BOTTOM_MODES and v < 0.0}
    if result.wob_n > 0.0 and pushed:
        values = " and ".join(f"{_force(v, units)} {m}" for m, v in pushed.items())
        out.append(
            f"a WOB of {wob} cannot be delivered: the hookload would be {values}, so the string "
            "would have to be pushed in at the surface for the rest; check operation.wob (in "
            f"{force_unit} in this case) against the weight of the string"
        )
    if "sliding" in hookload and hookload["sliding"] >= 0.0:
        drag = helical_contact_drag_n(result, grid, "sliding")
        if drag > hookload["sliding"]:
            flags = np.asarray(result.buckling.helical["sliding"], dtype=bool)
            md = np.asarray(result.buckling.element_md_m)[flags]
            length = float(np.sum(np.asarray(result.length_m)[flags]))
            delivers = f" and cannot deliver the WOB of {wob}" if result.wob_n > 0.0 else ""
            out.append(
                f"while sliding the string probably locks up{delivers}: it is helically buckled "
                f"over {_length(length, units)} between MD {_length(md.min(), units)} and "
                f"{_length(md.max(), units)}, and the helix's own wall drag (Mitchell 1986), "
                f"about {_force(drag, units)} and not in the soft-string numbers, exceeds the "
                f"sliding hookload of {_force(hookload['sliding'], units)}; check "
                "operation.wob, the friction factors and the string's stiffness there"
            )
    return tuple(out)


def broomstick_warnings(result: BroomstickResult, units: str) -> tuple[str, ...]:
    """The warnings of a broomstick chart: a negative hookload (trip in, in practice) at some
    bit depth and friction factor.

    Parameters
    ----------
    result : BroomstickResult
        The chart.
    units : {'si', 'oilfield'}
        Unit system of the texts (the case's).

    Returns
    -------
    tuple of str
        One line per mode with a negative hookload; empty when there is none.
    """
    out: list[str] = []
    depths = np.asarray(result.bit_depth_m, dtype=float)
    factors = np.asarray(result.friction_factors, dtype=float)
    for mode, values in result.hookload_n.items():
        values = np.asarray(values, dtype=float)
        negative = values < 0.0
        if not negative.any():
            continue
        j, i = np.unravel_index(int(np.argmin(values)), values.shape)
        shallowest = float(depths[negative.any(axis=0)].min())
        lowest_factor = float(factors[negative.any(axis=1)].min())
        out.append(
            f"the {mode} hookload of the broomstick chart is negative at {int(negative.sum())} "
            f"of its {values.size} points (bit depth × friction factor), at bit depths from "
            f"{_length(shallowest, units)} and factors from {lowest_factor:g}, down to "
            f"{_force(values[j, i], units)} at {_length(depths[i], units)} with factor "
            f"{factors[j]:g}: the string would have to be pushed in there; check which factors "
            "apply to the well, and the string's weight"
        )
    return tuple(out)
