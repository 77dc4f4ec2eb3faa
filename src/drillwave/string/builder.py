"""Build the :class:`~drillwave.string.grid.Grid` of a case for a bit depth.

How the string reaches a bit depth
----------------------------------
The string is listed from the surface down to the bit. For a bit depth other than the listed
length, **drill pipe is added or removed at the top**: the topmost component, which must then
be ``drill_pipe``, is lengthened or shortened by the difference; everything below it (the BHA
and any lower pipe sections) keeps its length and stays at the bottom. A bit depth that would
shorten the top drill pipe below zero, a mismatch with no drill pipe on top, or a bit depth
beyond the last survey station is an :class:`~drillwave.errors.InputError`.

Elements
--------
Each component is cut into elements of at most ``element_length`` (default one 30 ft joint),
of equal length within the component. With ``tool_joints_as_elements`` a component with tool
joints is cut joint by joint into a body element and a tool-joint element (the joint's last
``tool_joint.length``). Otherwise tool-joint mass is smeared into the mass per length and the
tool-joint OD is the contact diameter. Zero-length components (the bit) have no elements.

Shock subs (and any component other than the bit with an ``axial_stiffness`` or
``torsional_stiffness``) are one element that is a spring; its mass counts for torque and
drag.
"""

from __future__ import annotations

import math

import numpy as np

from drillwave.case import Case, Component, planned_path, resolve_path
from drillwave.case.placement import (  # noqa: F401 - re-exported: the rules of placement
    MAX_ELEMENTS,
    check_placement,
    placed_lengths,
    shallowest_bit_depth_m,
)
from drillwave.case.placement import joint_count as _joint_count
from drillwave.errors import InputError
from drillwave.string.grid import Grid, LumpedItem, PlacedComponent


def well_survey(case: Case):
    """The case's well path as a :class:`~drillwave.well.survey.Survey` (SI).

    Reads the survey file, takes the stations or computes the plan
    (:func:`drillwave.case.planned_path`). Depth sweeps should call it once and pass the survey
    to :func:`build_grid`.
    """
    from drillwave.io.surveys import read_survey

    well = case.well
    if well.survey is not None:
        path = resolve_path(case, well.survey)
        try:
            return read_survey(path, depth_unit=well.depth_unit)
        except InputError as exc:
            raise exc.located(file=str(path)) from None
    return planned_path(well, case.units, case.source)


def _material(case: Case, component: Component) -> tuple[float, float, float, float]:
    base = case.material
    over = component.material

    def pick(name):
        return (
            getattr(over, name)
            if over is not None and getattr(over, name) is not None
            else getattr(base, name)
        )

    return (pick("youngs_modulus"), pick("shear_modulus"), pick("density"), pick("loss_factor"))


def _mass_per_length(component: Component, density: float, length: float) -> float:
    """Mass per length in air [kg/m]: ``weight`` if given, else body plus tool joints.

    Tool joints count as a whole number of joints over the placed length, the same count
    the builder uses when it cuts tool joints into their own elements.
    """
    if component.weight is not None:
        return component.weight
    body_area = math.pi / 4 * (component.od**2 - component.id**2)
    mass = density * body_area
    if component.tool_joint is not None and length > 0:
        tj = component.tool_joint
        tj_area = math.pi / 4 * (tj.od**2 - tj.id**2)
        tj_fraction = _joint_count(component, length) * tj.length / length
        mass += density * (tj_area - body_area) * tj_fraction
    return mass


def build_grid(
    case: Case,
    bit_depth_m: float | None = None,
    *,
    element_length_m: float | None = None,
    tool_joints_as_elements: bool | None = None,
    survey=None,
) -> Grid:
    """The discretised string of ``case`` with the bit at ``bit_depth_m``.

    Parameters
    ----------
    case : Case
        A validated case.
    bit_depth_m : float, optional
        Bit depth [m]; default the case's operating point.
    element_length_m : float, optional
        Longest element [m]; default ``case.grid.element_length`` (30 ft).
    tool_joints_as_elements : bool, optional
        Tool joints as their own short elements; default ``case.grid.tool_joints_as_elements``.
    survey : Survey, optional
        The case's well path, if already computed (:func:`well_survey`); saves re-reading it.

    Raises
    ------
    InputError
        If the string cannot reach the bit depth or the well path does not reach it.
    """
    survey = well_survey(case) if survey is None else survey
    depth, lengths, all_segments = check_placement(
        case,
        survey,
        bit_depth_m,
        element_length_m=element_length_m,
        tool_joints_as_elements=tool_joints_as_elements,
    )

    cols: dict[str, list[np.ndarray]] = {}

    def add(name: str, values) -> None:
        cols.setdefault(name, []).append(np.asarray(values, dtype=float))

    placed: list[PlacedComponent] = []
    md = 0.0
    n_elements = 0
    for index, (component, length) in enumerate(zip(case.string, lengths, strict=True)):
        E, G, rho, eta = _material(case, component)
        first = n_elements
        segments = all_segments[index]
        seg_length = np.array([seg for seg, _ in segments], dtype=float)
        is_tj = np.array([tj for _, tj in segments], dtype=bool)
        n_elements += seg_length.size
        tool_joint = component.tool_joint
        od = np.where(is_tj, tool_joint.od if tool_joint else 0.0, component.od)
        id_ = np.where(is_tj, tool_joint.id if tool_joint else 0.0, component.id)
        area = np.pi / 4 * (od**2 - id_**2)
        polar = np.pi / 32 * (od**4 - id_**4)
        if is_tj.any():
            # Tool joints as elements: body and joints take their geometric masses, scaled
            # so that the component's mean mass per length is its weight where one is given.
            scale = 1.0
            if component.weight is not None:
                geometric = component.model_copy(update={"weight": None})
                scale = component.weight / _mass_per_length(geometric, rho, length)
            mass = scale * rho * area
        else:
            mass = np.full(seg_length.size, _mass_per_length(component, rho, length))
        contact = od.copy()
        if tool_joint is not None:
            contact = np.where(is_tj, od, np.maximum(od, tool_joint.od))
        if component.kind == "stabilizer" and component.blade_od is not None:
            contact = np.full(seg_length.size, component.blade_od)
        is_spring = component.kind != "bit"
        spring = component.axial_stiffness if is_spring and component.axial_stiffness else 0.0
        tspring = (
            component.torsional_stiffness if is_spring and component.torsional_stiffness else 0.0
        )
        add("length", seg_length)
        add("od", od)
        add("id", id_)
        add("contact", contact)
        add("mass", mass)
        # Rotary inertia consistent with the mass: ρ J_p scaled by the same mass factor.
        add("rotary", np.divide(mass * polar, area, out=np.zeros_like(mass), where=area > 0))
        for name, value in (
            ("E", E),
            ("G", G),
            ("rho", rho),
            ("eta", eta),
            ("kax", spring),
            ("ktor", tspring),
            ("comp", index),
        ):
            add(name, np.full(seg_length.size, value))
        placed.append(
            PlacedComponent(
                index=index,
                kind=component.kind,
                name=component.label,
                md_top_m=md,
                md_bottom_m=md + length,
                first_element=first,
                last_element=n_elements,
            )
        )
        md += length

    col = {name: np.concatenate(parts) for name, parts in cols.items()}
    length_arr = col["length"]
    if length_arr.size == 0:
        raise InputError(
            "the string has no element of positive length", file=case.source, where="string"
        )
    node_md = np.concatenate([[0.0], np.cumsum(length_arr)])
    node_md[-1] = depth
    points = survey.at(node_md)
    inc = np.radians(points.inc_deg)
    azi = np.radians(points.azi_deg)
    tangent = np.stack([np.sin(inc) * np.cos(azi), np.sin(inc) * np.sin(azi), np.cos(inc)])
    chord = np.linalg.norm(np.diff(tangent, axis=1), axis=0)
    dogleg = 2.0 * np.arcsin(np.clip(chord / 2.0, 0.0, 1.0))
    mid_md = 0.5 * (node_md[:-1] + node_md[1:])
    cased = mid_md < case.well.casing_shoe_md
    casing_id = case.well.casing_id or case.well.hole_diameter
    hole = np.where(cased, casing_id, case.well.hole_diameter)
    od = col["od"]
    id_ = col["id"]
    lumped = _lumped_items(case, placed)
    return Grid(
        bit_depth_m=depth,
        node_md_m=node_md,
        length_m=length_arr,
        od_m=od,
        id_m=id_,
        contact_od_m=col["contact"],
        area_m2=np.pi / 4 * (od**2 - id_**2),
        polar_moment_m4=np.pi / 32 * (od**4 - id_**4),
        mass_per_length_kg_m=col["mass"],
        rotary_inertia_per_length_kg_m=col["rotary"],
        youngs_modulus_pa=col["E"],
        shear_modulus_pa=col["G"],
        density_kg_m3=col["rho"],
        loss_factor=col["eta"],
        axial_spring_n_per_m=col["kax"],
        torsional_spring_nm_per_rad=col["ktor"],
        inclination_rad=inc,
        azimuth_rad=azi,
        tvd_m=np.asarray(points.tvd_m, dtype=float),
        north_m=np.asarray(points.north_m, dtype=float),
        east_m=np.asarray(points.east_m, dtype=float),
        dogleg_rad=dogleg,
        cased=cased,
        hole_diameter_m=hole,
        component_index=col["comp"].astype(int),
        components=tuple(placed),
        lumped=lumped,
    )


def _lumped_items(case: Case, placed: list[PlacedComponent]) -> tuple[LumpedItem, ...]:
    """Concentrated masses, AOT sources and the bit–rock spring at their nodes.

    A component's concentrated mass and its AOT force act at its lower end (the node
    ``last_element``); the bit–rock spring at the bit node.
    """
    items: list[LumpedItem] = []
    n_nodes = placed[-1].last_element + 1 if placed else 1
    for component, where in zip(case.string, placed, strict=True):
        node = min(where.last_element, n_nodes - 1)
        if component.lumped_mass is not None or component.lumped_inertia is not None:
            items.append(
                LumpedItem(
                    node=node,
                    kind="mass",
                    component_index=where.index,
                    mass_kg=component.lumped_mass or 0.0,
                    inertia_kg_m2=component.lumped_inertia or 0.0,
                )
            )
        if component.kind == "aot":
            items.append(LumpedItem(node=node, kind="aot_source", component_index=where.index))
        if component.kind == "bit" and component.axial_stiffness is not None:
            items.append(
                LumpedItem(
                    node=node,
                    kind="bit_rock_spring",
                    component_index=where.index,
                    axial_stiffness_n_per_m=component.axial_stiffness,
                )
            )
    return tuple(items)


def grids_for_depths(
    case: Case,
    bit_depths_m,
    *,
    element_length_m: float | None = None,
    tool_joints_as_elements: bool | None = None,
) -> list[Grid]:
    """Grids for several bit depths [m], reading the well path once (depth sweeps).

    Parameters
    ----------
    case : Case
        A validated case.
    bit_depths_m : iterable of float
        Bit depths [m].
    element_length_m : float, optional
        Longest element [m]; default ``case.grid.element_length``.
    tool_joints_as_elements : bool, optional
        Tool joints as their own elements; default ``case.grid.tool_joints_as_elements``.

    Returns
    -------
    list of Grid
        One per depth, in order.
    """
    survey = well_survey(case)
    return [
        build_grid(
            case,
            float(d),
            element_length_m=element_length_m,
            tool_joints_as_elements=tool_joints_as_elements,
            survey=survey,
        )
        for d in bit_depths_m
    ]
