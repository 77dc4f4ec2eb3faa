"""From a :class:`~drillwave.case.Case` to the inputs of the frequency engine.

One place decides, for every analysis, what a case means for the solvers: the top and bit
boundaries, the damping along the string, the bit speed with a motor, the AOT's force and
frequency. Every analysis calls these; none re-derives them.
"""

from __future__ import annotations

import math

import numpy as np

from drillwave.case import Case, Component
from drillwave.errors import InputError
from drillwave.string.grid import Grid

TOP_KINDS = ("fixed", "free", "rig")
BIT_KINDS = ("free", "fixed", "rock")
DEFAULT_DERRICK_LINE_LENGTH_M = 30.48
"""Line length between crown and travelling block when the rig gives none [m] (100 ft)."""


def resolved_top_kind(case: Case, motion: str, kind: str | None = None) -> str:
    """The top boundary kind for ``kind=None``: ``rig`` for axial motion with a rig, else
    ``fixed``; a given kind is returned as it is (unchecked).

    Parameters
    ----------
    case : Case
        Its ``rig`` section decides the default.
    motion : {'axial', 'torsional'}
    kind : {'fixed', 'free', 'rig'}, optional
        The kind asked for; None for the default.
    """
    if kind is not None:
        return kind
    return "rig" if (motion == "axial" and case.rig is not None) else "fixed"


def resolved_bit_kind(
    case: Case, motion: str, kind: str | None = None, rock_stiffness_n_per_m: float | None = None
) -> str:
    """The bit boundary kind for ``kind=None``: ``rock`` for axial motion when the bit has a
    bit–rock spring, else ``free``; a given kind is returned as it is (unchecked).

    Parameters
    ----------
    case : Case
        Its bit's ``axial_stiffness`` decides the default when ``rock_stiffness_n_per_m`` is
        None.
    motion : {'axial', 'torsional'}
    kind : {'free', 'fixed', 'rock'}, optional
        The kind asked for; None for the default.
    rock_stiffness_n_per_m : float, optional
        Bit–rock spring to judge by instead of the case's [N/m].
    """
    if kind is not None:
        return kind
    stiffness = (
        rock_stiffness_n_per_m if rock_stiffness_n_per_m is not None else bit_rock_stiffness(case)
    )
    return "rock" if (motion == "axial" and stiffness is not None) else "free"


def top_boundary(case: Case, motion: str, kind: str | None = None):
    """The top boundary for ``motion``.

    ``kind`` is ``fixed``, ``free`` or ``rig`` (surface equipment on the hoisting line, axial
    only). Default: ``rig`` for axial motion when the case has a ``rig`` section, else
    ``fixed``.
    """
    from drillwave.frequency.boundaries import Boundary, rig_boundary

    kind = resolved_top_kind(case, motion, kind)
    if kind not in TOP_KINDS:
        raise InputError(
            f"top boundary '{kind}' is not one of {', '.join(TOP_KINDS)}",
            file="<command line>",
            where="--top",
        )
    if kind == "fixed":
        return Boundary.fixed()
    if kind == "free":
        return Boundary.free()
    if motion != "axial":
        raise InputError(
            "the rig boundary is axial; for torsion use fixed or free",
            file="<command line>",
            where="--top",
        )
    if case.rig is None:
        raise InputError(
            "top boundary 'rig' needs a rig section (surface_mass, lines, line_diameter)",
            file=case.source,
            where="rig",
        )
    rig = case.rig
    return rig_boundary(
        rig.surface_mass,
        rig.lines,
        rig.line_diameter,
        rig.line_length or DEFAULT_DERRICK_LINE_LENGTH_M,
        damping=rig.damping,
    )


def bit_rock_stiffness(case: Case) -> float | None:
    """The bit–rock spring [N/m] of the case's bit, if it has one."""
    bit = case.bit
    return None if bit is None else bit.axial_stiffness


def bit_boundary(
    case: Case, motion: str, kind: str | None = None, rock_stiffness_n_per_m: float | None = None
):
    """The bit boundary for ``motion``.

    ``kind`` is ``free``, ``fixed`` or ``rock``: the bit's ``axial_stiffness`` for axial
    motion, its ``torsional_stiffness`` for torsion. Default: ``rock`` for axial motion when
    the bit has an ``axial_stiffness``, else ``free``.
    ``rock_stiffness_n_per_m`` overrides the case's spring (formation sweeps).
    """
    from drillwave.frequency.boundaries import Boundary, rock_boundary

    bit = case.bit
    if rock_stiffness_n_per_m is not None:
        stiffness = rock_stiffness_n_per_m
    elif motion == "axial":
        stiffness = bit_rock_stiffness(case)
    else:
        stiffness = None if bit is None else bit.torsional_stiffness
    kind = resolved_bit_kind(case, motion, kind, stiffness)
    if kind not in BIT_KINDS:
        raise InputError(
            f"bit boundary '{kind}' is not one of {', '.join(BIT_KINDS)}",
            file="<command line>",
            where="--bit",
        )
    if kind == "fixed":
        return Boundary.fixed()
    if kind == "free":
        return Boundary.free()
    if stiffness is None:
        field = "axial_stiffness" if motion == "axial" else "torsional_stiffness"
        raise InputError(
            f"bit boundary 'rock' for {motion} motion needs the bit's {field} (the bit-rock "
            f"spring{' [N·m/rad]' if motion == 'torsional' else ''})",
            file=case.source,
            where=f"string[{len(case.string) - 1}].{field}",
        )
    return rock_boundary(stiffness)


def damping_model(
    case: Case,
    *,
    constant: float | None = None,
    coulomb: bool | None = None,
    displacement_amplitude_m: float | None = None,
):
    """The :class:`~drillwave.mechanics.damping.DampingModel` of a case.

    ``constant`` overrides the case's constant axial damping level [N·s/m²] (one curve per
    level in the bounce diagram); ``coulomb`` and ``displacement_amplitude_m`` override the
    case's Coulomb settings (self-consistent iteration, sweeps).
    """
    from drillwave.mechanics.damping import DampingModel

    spec = case.damping
    mud = spec.mud
    if mud and case.fluid.viscosity is None:
        raise InputError(
            "mud damping needs fluid.viscosity", file=case.source, where="fluid.viscosity"
        )
    return DampingModel(
        constant_per_length_axial=spec.constant if constant is None else constant,
        constant_per_length_torsional=spec.torsional_constant,
        mud_viscosity_pa_s=case.fluid.viscosity if mud else None,
        mud_density_kg_m3=case.fluid.density if mud else None,
        coulomb=spec.coulomb if coulomb is None else coulomb,
        displacement_amplitude_m=(
            spec.axial_amplitude if displacement_amplitude_m is None else displacement_amplitude_m
        ),
        angle_amplitude_rad=spec.torsional_amplitude,
    )


def friction_per_element(case: Case, grid: Grid, *, static: bool = False) -> np.ndarray:
    """Friction factor of each element [-] (kinetic, or static for eq. 4.11).

    Parameters
    ----------
    case : Case
        Needs a ``friction`` section (InputError otherwise).
    grid : Grid
        Its ``cased`` flags pick the cased or the open-hole factor per element.
    static : bool
        Use the static factors ``friction.static_cased`` / ``static_open_hole`` (each
        defaulting to its kinetic factor), as Shor (2016) eq. 4.11 needs; default kinetic.

    Returns
    -------
    ndarray, shape (n,)
    """
    friction = case.require_friction()
    cased, open_hole = friction.cased, friction.open_hole
    if static:
        cased = friction.static_cased if friction.static_cased is not None else cased
        open_hole = (
            friction.static_open_hole if friction.static_open_hole is not None else open_hole
        )
    from drillwave.mechanics.torque_drag import friction_per_element as by_section

    return by_section(grid, cased, open_hole)


def needs_normal_force(case: Case) -> bool:
    """True when the case's damping needs the torque-and-drag normal force."""
    return bool(case.damping.coulomb)


def normal_force_for_damping(case: Case, grid: Grid) -> np.ndarray:
    """Per-element wall normal force [N] at the case's operating mode, by torque & drag.

    The same numbers as :func:`~drillwave.mechanics.torque_drag.torque_drag_for_case` (mud
    density, kinetic friction, WOB and bit torque), computing the operating mode only.

    Parameters
    ----------
    case : Case
        Needs a ``friction`` section; its ``operation`` gives the mode, WOB and bit torque.
    grid : Grid
        The discretised string for one bit depth.

    Returns
    -------
    ndarray, shape (n,)
        Wall contact force of each element (a total per element) [N].
    """
    from drillwave.analysis.torque_drag import torque_drag as torque_drag_for_case

    mode = operating_mode(case)
    result = torque_drag_for_case(case, grid, modes=(mode,))
    return np.asarray(result.normal_force_n[mode], dtype=float)


def operating_mode(case: Case) -> str:
    """The torque-and-drag mode of the case's operating point."""
    mode = case.operation.mode
    if mode == "rotating":
        return "rotating_on_bottom" if case.operation.wob > 0 else "rotating"
    return mode


def damping_for(
    case: Case,
    grid: Grid,
    motion: str,
    frequency_hz,
    *,
    constant: float | None = None,
    normal_force_n: np.ndarray | None = None,
    displacement_amplitude_m: float | np.ndarray | None = None,
) -> np.ndarray:
    """Viscous damping per length ``(n, nf)`` for the engine [N·s/m²] or [N·m·s/m].

    The case's constant, mud and Coulomb damping (:func:`damping_model`,
    :func:`drillwave.mechanics.damping.damping_per_length`).

    Parameters
    ----------
    case : Case
    grid : Grid
        The discretised string for one bit depth.
    motion : {'axial', 'torsional'}
    frequency_hz : array_like, shape (nf,)
        Frequencies [Hz].
    constant : float, optional
        Constant axial damping per length [N·s/m²] instead of the case's
        ``damping.constant``.
    normal_force_n : ndarray, shape (n,), optional
        Element wall normal force for Coulomb damping [N]; default
        :func:`normal_force_for_damping` when the case's Coulomb damping is on.
    displacement_amplitude_m : float or ndarray, optional
        Axial displacement amplitude for Coulomb damping [m]. An array ``(n,)`` or ``(n, nf)``
        (self-consistent Coulomb damping) is used per element; a scalar overrides the case's
        assumed amplitude.

    Returns
    -------
    ndarray, shape (n, nf)
    """
    from drillwave.mechanics.damping import coulomb_equivalent_axial, damping_per_length

    array_amplitude = displacement_amplitude_m is not None and np.ndim(displacement_amplitude_m)
    coulomb = case.damping.coulomb
    if coulomb and normal_force_n is None:
        normal_force_n = normal_force_for_damping(case, grid)
    friction = friction_per_element(case, grid) if coulomb else None
    scalar_amplitude = None if array_amplitude else displacement_amplitude_m
    model = damping_model(
        case,
        constant=constant,
        coulomb=coulomb and not (array_amplitude and motion == "axial"),
        displacement_amplitude_m=scalar_amplitude,
    )
    total = damping_per_length(
        grid,
        motion,
        frequency_hz,
        model,
        normal_force_n=normal_force_n if model.coulomb else None,
        friction=friction if model.coulomb else None,
    )
    if coulomb and array_amplitude and motion == "axial":
        omega = 2 * np.pi * np.atleast_1d(np.asarray(frequency_hz, dtype=float))
        total = total + coulomb_equivalent_axial(
            np.asarray(normal_force_n) / grid.length_m,
            friction,
            omega,
            np.asarray(displacement_amplitude_m, dtype=float),
        )
    return total


def bit_speed_rad_s(case: Case, surface_speed_rad_s, flow_rate_m3_s: float | None = None):
    """Bit speed [rad/s]: surface speed plus each motor's speed (rev/gal × flow rate).

    A motor needs ``rev_per_gal`` and the case a flow rate > 0: a motor is never assumed
    to stand still.

    Parameters
    ----------
    case : Case
        Its ``motor`` components (``rev_per_gal``, held in [rad/m³]) add their speed.
    surface_speed_rad_s : array_like
        Surface rotary speed [rad/s], any shape.
    flow_rate_m3_s : float, optional
        Flow rate [m³/s]; default the case's ``operation.flow_rate``.

    Returns
    -------
    ndarray, shape of ``surface_speed_rad_s``
        [rad/s].
    """
    flow = case.operation.flow_rate if flow_rate_m3_s is None else flow_rate_m3_s
    motor_speed = 0.0
    for index, component in enumerate(case.string):
        if component.kind != "motor":
            continue
        if component.rev_per_gal is None:
            raise InputError(
                "the bit speed needs the motor's rev_per_gal (e.g. 0.3 rev/gal)",
                file=case.source,
                where=f"string[{index}].rev_per_gal",
            )
        if flow <= 0:
            raise InputError(
                "a string with a motor needs operation.flow_rate > 0 for the bit speed",
                file=case.source,
                where="operation.flow_rate",
            )
        motor_speed += component.rev_per_gal * flow
    return np.asarray(surface_speed_rad_s, dtype=float) + motor_speed


def nozzle_pressure_drop_pa(
    mud_density_kg_m3: float,
    flow_rate_m3_s: float,
    flow_area_m2: float,
    discharge_coefficient: float,
) -> float:
    """Pressure drop across a nozzle [Pa], Shor (2016) eq. 4.8 with C_d squared (errata).

    ``ΔP = ρ Q² / (2 C_d² A²)`` in SI, which is ``ρ[ppg] Q[gpm]² / (12032 C_d² A[in²]²)``
    [psi] in oilfield units (Robinson 2010).

    Parameters
    ----------
    mud_density_kg_m3 : float
        Mud density ``ρ`` [kg/m³].
    flow_rate_m3_s : float
        Flow rate ``Q`` through the nozzles [m³/s].
    flow_area_m2 : float
        Total nozzle flow area ``A`` [m²], > 0.
    discharge_coefficient : float
        Nozzle discharge coefficient ``C_d`` [-], > 0.
    """
    return (
        mud_density_kg_m3 * flow_rate_m3_s**2 / (2.0 * discharge_coefficient**2 * flow_area_m2**2)
    )


def aot_force_n(case: Case, component: Component, flow_rate_m3_s: float | None = None) -> float:
    """Force amplitude of an AOT [N]: given, or ΔP × shock-sub pump-open area (eq. 4.9).

    Parameters
    ----------
    case : Case
        Gives the mud density and, by default, the flow rate.
    component : Component
        The AOT (``kind: aot``) of ``case.string``: its ``force``, else its ``nozzles``
        (``flow_area``, ``discharge_coefficient``, ``pump_open_area``) with
        :func:`nozzle_pressure_drop_pa`.
    flow_rate_m3_s : float, optional
        Flow rate [m³/s] instead of the case's ``operation.flow_rate``.

    Raises
    ------
    InputError
        Nozzle data with a flow rate or a mud density that is not > 0.
    """
    if component.force is not None:
        return component.force
    flow = case.operation.flow_rate if flow_rate_m3_s is None else flow_rate_m3_s
    index = case.string.index(component)
    if flow <= 0:
        raise InputError(
            "an AOT whose force comes from its nozzles needs operation.flow_rate > 0",
            file=case.source,
            where="operation.flow_rate",
        )
    if case.fluid.density <= 0:
        raise InputError(
            "an AOT whose force comes from its nozzles needs fluid.density > 0",
            file=case.source,
            where="fluid.density",
        )
    noz = component.nozzles
    if noz is None:  # guarded by the schema; kept for direct callers
        raise InputError(
            "an aot needs force or nozzles", file=case.source, where=f"string[{index}]"
        )
    return (
        nozzle_pressure_drop_pa(case.fluid.density, flow, noz.flow_area, noz.discharge_coefficient)
        * noz.pump_open_area
    )


def aot_frequency_hz(
    case: Case, component: Component, flow_rate_m3_s: float | None = None
) -> float:
    """Frequency of an AOT [Hz]: given, or frequency per flow × flow rate (per gpm).

    Parameters
    ----------
    case : Case
        Gives the flow rate by default.
    component : Component
        The AOT of ``case.string``: its ``frequency`` [Hz], else its
        ``frequency_per_flow`` [Hz per m³/s] times the flow rate [m³/s].
    flow_rate_m3_s : float, optional
        Flow rate [m³/s] instead of the case's ``operation.flow_rate``.

    Raises
    ------
    InputError
        A frequency from ``frequency_per_flow`` that is not > 0 (no flow).
    """
    if component.frequency is not None:
        return component.frequency
    flow = case.operation.flow_rate if flow_rate_m3_s is None else flow_rate_m3_s
    frequency = component.frequency_per_flow * flow
    if not math.isfinite(frequency) or frequency <= 0:
        index = case.string.index(component)
        raise InputError(
            "the AOT frequency from frequency_per_flow needs operation.flow_rate > 0",
            file=case.source,
            where=f"string[{index}].frequency_per_flow",
        )
    return frequency


def aot_components(case: Case) -> list[tuple[int, Component]]:
    """The AOTs of a case as ``(index in string, component)``."""
    return [(i, c) for i, c in enumerate(case.string) if c.kind == "aot"]


def aot_node(grid: Grid, component_index: int) -> int:
    """The node where an AOT's force acts: the AOT's lower end, above the shock sub it drives
    (the grid's ``aot_source`` lumped item).

    Parameters
    ----------
    grid : Grid
        The discretised string.
    component_index : int
        Index of the AOT in ``case.string``.

    Returns
    -------
    int
        Node index (0 = surface).

    Raises
    ------
    InputError
        If that component is not an AOT of the grid.
    """
    for item in grid.lumped_of("aot_source"):
        if item.component_index == component_index:
            return item.node
    raise InputError(f"string[{component_index}] is not an aot", where=f"string[{component_index}]")
