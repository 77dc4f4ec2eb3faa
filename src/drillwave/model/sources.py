"""What drives the string: harmonic loads at nodes, the axial oscillation tools of a case, and
the bit speed a motor adds.

An AOT (Shor 2016 §4.3–4.4) is a harmonic force inside the string at the lower end of the tool,
just above the shock sub it drives. Its amplitude is given, or the pressure drop across its
nozzles times the shock sub's pump-open area (eq. 4.8–4.9; the nozzle formula has ``C_d``
squared, see docs/models/errata.md). Its frequency is given, or a frequency per flow times the
flow rate.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from drillwave.errors import InputError

SOURCE_KINDS = ("force", "displacement")
"""Kinds of :class:`Source`."""


@dataclass(frozen=True)
class Source:
    """A harmonic source at a node.

    Attributes
    ----------
    node : int
        Node index (0 = surface, n = bit).
    amplitude : complex or array of shape (nf,)
        ``kind="force"``: external force [N] / torque [N·m] on the node, positive towards the
        bit; the internal force jumps by it, ``F_above − F_below = amplitude`` (Shor 2016
        §4.4.3, eq. 3.36), displacement continuous. ``kind="displacement"``: imposed nodal
        displacement [m] / twist [rad].
    kind : {'force', 'displacement'}
    """

    node: int
    amplitude: complex
    kind: str = "force"

    def __post_init__(self):
        if self.kind not in SOURCE_KINDS:
            raise InputError(
                f"source kind '{self.kind}' is not one of force, displacement",
                parameter="sources",
                where="sources.kind",
            )


def nozzle_pressure_drop_pa(
    mud_density_kg_m3: float,
    flow_rate_m3_s: float,
    flow_area_m2: float,
    discharge_coefficient: float,
) -> float:
    """Pressure drop across a nozzle [Pa], Shor (2016) eq. 4.8 with C_d squared.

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


def aot_components(case) -> list[tuple[int, object]]:
    """The AOTs of a case as ``(index in string, component)``.

    Parameters
    ----------
    case : drillwave.case.Case
    """
    return [(i, c) for i, c in enumerate(case.string) if c.kind == "aot"]


def aot_force_n(case, component, flow_rate_m3_s: float | None = None) -> float:
    """Force amplitude of an AOT [N]: given, or ΔP × shock-sub pump-open area (eq. 4.9).

    Parameters
    ----------
    case : drillwave.case.Case
        Gives the mud density and, by default, the flow rate.
    component : drillwave.case.Component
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


def aot_frequency_hz(case, component, flow_rate_m3_s: float | None = None) -> float:
    """Frequency of an AOT [Hz]: given, or frequency per flow × flow rate.

    Parameters
    ----------
    case : drillwave.case.Case
        Gives the flow rate by default.
    component : drillwave.case.Component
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


def aot_node(grid, component_index: int) -> int:
    """The node where an AOT's force acts: the AOT's lower end, above the shock sub it drives
    (the grid's ``aot_source`` lumped item).

    Parameters
    ----------
    grid : drillwave.string.grid.Grid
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


@dataclass(frozen=True)
class AotTool:
    """One axial oscillation tool of a case, placed in the string.

    Attributes
    ----------
    index : int
        Its index in ``case.string``.
    name : str
        Its label.
    node : int or None
        Node its force acts at (:func:`aot_node`); None when not placed in a grid.
    force_n : float
        Force amplitude [N].
    frequency_hz : float
        Frequency [Hz].
    """

    index: int
    name: str
    node: int | None
    force_n: float
    frequency_hz: float

    def source(self, node: int | None = None) -> Source:
        """The tool as a harmonic force at its node (or at ``node``).

        Parameters
        ----------
        node : int, optional
            Another node to put the force at (placement studies).
        """
        at = self.node if node is None else node
        if at is None:
            raise InputError(
                f"the AOT string[{self.index}] is not placed in a grid", parameter="node"
            )
        return Source(node=at, amplitude=self.force_n, kind="force")

    def sources(self, force_model: str = "external", node_below: int | None = None):
        """The tool's harmonic forces for a force model.

        ``external``: one force +F at its node (Shor 2016 eq. 4.6). ``pair``: the pump-open
        pressure on both ends of the shock sub, −F at its node (the part above pushed towards
        the surface) and +F at ``node_below``, the node below the shock-sub spring (the part
        below pushed towards the bit).

        Parameters
        ----------
        force_model : {'external', 'pair'}
        node_below : int, optional
            The node at the lower end of the shock sub (``pair``).

        Returns
        -------
        tuple of Source
        """
        if force_model == "external":
            return (self.source(),)
        if force_model != "pair" or node_below is None:
            raise InputError(
                "force_model must be 'external', or 'pair' with the node below the shock sub",
                parameter="force_model",
            )
        at = self.source().node
        return (
            Source(node=at, amplitude=-self.force_n, kind="force"),
            Source(node=int(node_below), amplitude=self.force_n, kind="force"),
        )


def aot_tools(case, grid=None, *, force_n: float | None = None) -> tuple[AotTool, ...]:
    """The case's AOTs, with force, frequency and (in ``grid``) node; empty without AOTs.

    Parameters
    ----------
    case : drillwave.case.Case
    grid : drillwave.string.grid.Grid, optional
        The string they are placed in; None leaves ``node`` unset.
    force_n : float, optional
        A force amplitude for every tool instead of the case's [N].

    Raises
    ------
    InputError
        A tool whose force or frequency is not finite and > 0.
    """
    tools = []
    for index, comp in aot_components(case):
        force = aot_force_n(case, comp) if force_n is None else force_n
        freq = aot_frequency_hz(case, comp)
        if not math.isfinite(freq) or freq <= 0:
            raise InputError(
                f"the AOT frequency must be > 0 Hz, got {freq}",
                file=case.source,
                where=f"string[{index}].frequency",
            )
        if not math.isfinite(force) or force <= 0:
            raise InputError(
                f"the AOT force must be > 0 N, got {force}",
                file=case.source,
                where=f"string[{index}].force",
            )
        node = None if grid is None else aot_node(grid, index)
        tools.append(AotTool(index, comp.label, node, float(force), float(freq)))
    return tuple(tools)


def bit_speed_rad_s(case, surface_speed_rad_s, flow_rate_m3_s: float | None = None):
    """Bit speed [rad/s]: surface speed plus each motor's speed (rev/gal × flow rate).

    A motor needs ``rev_per_gal`` and the case a flow rate > 0: a motor is never assumed
    to stand still.

    Parameters
    ----------
    case : drillwave.case.Case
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
