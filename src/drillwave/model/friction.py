"""Wall friction: the case's friction factors, read in one place, and the wall's normal force.

The factors are kinetic (sliding) by section — cased above the shoe, open hole below — with
static factors for the static-friction criterion of the axial oscillation tool (Shor 2016
eq. 4.11), each defaulting to its kinetic factor. The normal force per element is the
soft-string torque-and-drag contact force (Johancsik et al. 1984) in the case's operating mode.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drillwave.errors import InputError
from drillwave.mechanics.torque_drag import MODES, TorqueDragResult, friction_per_element
from drillwave.mechanics.torque_drag import torque_drag as torque_drag_of_grid
from drillwave.string.grid import Grid


@dataclass(frozen=True)
class FrictionFactors:
    """The friction factors of a case [-].

    Attributes
    ----------
    cased, open_hole : float
        Kinetic factors above and below the casing shoe.
    static_cased, static_open_hole : float
        Static factors (the kinetic factor where the case gives none).
    """

    cased: float
    open_hole: float
    static_cased: float
    static_open_hole: float

    @classmethod
    def from_case(cls, case) -> FrictionFactors:
        """The factors of ``case.friction``: the one place a case's friction is read.

        Parameters
        ----------
        case : drillwave.case.Case
            Needs a ``friction`` section (InputError otherwise: no factor is assumed).
        """
        friction = case.require_friction()
        return cls(
            cased=friction.cased,
            open_hole=friction.open_hole,
            static_cased=(
                friction.cased if friction.static_cased is None else friction.static_cased
            ),
            static_open_hole=(
                friction.open_hole
                if friction.static_open_hole is None
                else friction.static_open_hole
            ),
        )

    def per_element(self, grid: Grid, *, static: bool = False) -> np.ndarray:
        """The factor of each element by its section [-], shape (n,).

        Parameters
        ----------
        grid : Grid
            Its ``cased`` flags pick the section.
        static : bool
            Static factors instead of kinetic.
        """
        if static:
            return friction_per_element(grid, self.static_cased, self.static_open_hole)
        return friction_per_element(grid, self.cased, self.open_hole)


def operating_mode(case) -> str:
    """The torque-and-drag mode of the case's operating point.

    ``rotating`` with WOB is ``rotating_on_bottom``; the other modes are as written.

    Parameters
    ----------
    case : drillwave.case.Case
    """
    mode = case.operation.mode
    if mode == "rotating":
        return "rotating_on_bottom" if case.operation.wob > 0 else "rotating"
    return mode


def torque_drag_of_case(case, grid: Grid, factors: FrictionFactors, modes=MODES):
    """Soft-string torque and drag of ``grid`` with the case's mud, friction and operation.

    Parameters
    ----------
    case : drillwave.case.Case
        Mud density, WOB and bit torque.
    grid : Grid
        The string at one bit depth.
    factors : FrictionFactors
        Kinetic factors by section.
    modes : sequence of str
        Modes to compute (:data:`drillwave.mechanics.torque_drag.MODES`).

    Returns
    -------
    TorqueDragResult
    """
    try:
        return torque_drag_of_grid(
            grid,
            mud_density_kg_m3=case.fluid.density,
            friction_cased=factors.cased,
            friction_open_hole=factors.open_hole,
            wob_n=case.operation.wob,
            bit_torque_nm=case.operation.bit_torque,
            modes=tuple(modes),
        )
    except InputError as exc:
        raise exc.located(file=case.source) from None


@dataclass(frozen=True, eq=False)
class WallFriction:
    """Wall friction along the string: contact force and factors per element.

    Attributes
    ----------
    mode : str
        Torque-and-drag mode the normal force is computed in (:func:`operating_mode`).
    normal_force_n : ndarray, shape (n,)
        Wall contact force of each element, a total per element [N].
    kinetic : ndarray, shape (n,)
        Kinetic (sliding) friction factor of each element [-].
    static : ndarray, shape (n,)
        Static friction factor of each element [-].
    length_m : ndarray, shape (n,)
        Element lengths [m].
    """

    mode: str
    normal_force_n: np.ndarray
    kinetic: np.ndarray
    static: np.ndarray
    length_m: np.ndarray

    @property
    def normal_force_per_length_n_per_m(self) -> np.ndarray:
        """Contact force per length of each element [N/m]."""
        return self.normal_force_n / self.length_m


def wall_friction(case, grid: Grid, factors: FrictionFactors) -> WallFriction:
    """Wall friction of ``grid`` in the case's operating mode (normal force by torque & drag).

    Parameters
    ----------
    case : drillwave.case.Case
    grid : Grid
    factors : FrictionFactors
    """
    mode = operating_mode(case)
    result: TorqueDragResult = torque_drag_of_case(case, grid, factors, modes=(mode,))
    return WallFriction(
        mode=mode,
        normal_force_n=np.asarray(result.normal_force_n[mode], dtype=float),
        kinetic=np.asarray(factors.per_element(grid), dtype=float),
        static=np.asarray(factors.per_element(grid, static=True), dtype=float),
        length_m=np.asarray(grid.length_m, dtype=float),
    )
