"""The drillstring grid: the one discretised string that every solver shares.

Element ``i`` spans nodes ``i`` (upper) and ``i + 1`` (lower); node 0 is at the surface
(MD 0) and node ``n`` at the bit. Arrays of element properties have shape ``(n,)``, arrays of
node properties ``(n + 1,)``. Everything is SI.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

GRAVITY = 9.80665
"""Standard gravity [m/s²]."""


@dataclass(frozen=True)
class PlacedComponent:
    """A string component where it sits for a given bit depth.

    Attributes
    ----------
    index : int
        Position in the case's ``string`` list (0 = top).
    kind : str
        ``drill_pipe``, ``hwdp``, ``collar``, ``shock_sub``, ``aot``, ``motor``, ``stabilizer``,
        ``bit`` ...
    name : str
        The component's name (``kind`` where none was given).
    md_top_m, md_bottom_m : float
        MD of its top and bottom [m].
    first_element, last_element : int
        The range ``first_element <= i < last_element`` of grid elements it occupies
        (equal for zero-length components such as the bit).
    """

    index: int
    kind: str
    name: str
    md_top_m: float
    md_bottom_m: float
    first_element: int
    last_element: int

    @property
    def length_m(self) -> float:
        """Length [m]."""
        return self.md_bottom_m - self.md_top_m


@dataclass(frozen=True)
class LumpedItem:
    """Something that acts at one node rather than along an element.

    Attributes
    ----------
    node : int
        Node index (0 = surface, n = bit).
    kind : str
        ``mass`` (a concentrated mass and/or rotary inertia of a component, at its lower end),
        ``aot_source`` (the force of an axial oscillation tool, at its lower end, above the
        shock sub it drives) or ``bit_rock_spring`` (the bit's axial spring on the rock, at
        the bit node).
    component_index : int
        Index into :attr:`Grid.components` of the component it belongs to.
    mass_kg : float
        Concentrated mass [kg] (``mass`` items).
    inertia_kg_m2 : float
        Concentrated rotary inertia [kg·m²] (``mass`` items).
    axial_stiffness_n_per_m : float
        Spring to ground [N/m] (``bit_rock_spring`` items).
    """

    node: int
    kind: str
    component_index: int
    mass_kg: float = 0.0
    inertia_kg_m2: float = 0.0
    axial_stiffness_n_per_m: float = 0.0


@dataclass(frozen=True, eq=False)
class Grid:
    """The discretised drillstring for one bit depth.

    Attributes
    ----------
    bit_depth_m : float
        MD of the bit [m].
    node_md_m : ndarray, shape (n+1,)
        MD of each node [m], 0 at the surface, ``bit_depth_m`` at the bit.
    length_m : ndarray, shape (n,)
        Element lengths [m].
    od_m, id_m : ndarray, shape (n,)
        Outer and inner diameter of the element's body [m] (tool joints are separate
        elements when the grid is built with ``tool_joints_as_elements=True``; otherwise their
        mass is smeared into ``mass_per_length_kg_m``).
    contact_od_m : ndarray, shape (n,)
        Diameter that touches the wall [m]: tool-joint OD where tool joints are given, blade OD
        for stabilizers, else the body OD. Torque arm for soft-string torque is half of it
        (Shor 2016 eq. 3.126 with the pipe radius, not the borehole radius its text names; see
        docs/models/errata.md).
    area_m2 : ndarray, shape (n,)
        Steel cross-section of the body ``π/4 (od² − id²)`` [m²].
    polar_moment_m4 : ndarray, shape (n,)
        Polar second moment of area of the body ``π/32 (od⁴ − id⁴)`` [m⁴].
    mass_per_length_kg_m : ndarray, shape (n,)
        Mass per length in air [kg/m] (from the component's ``weight`` or from geometry,
        tool joints included).
    rotary_inertia_per_length_kg_m : ndarray, shape (n,)
        Mass moment of inertia per length about the axis [kg·m²/m], consistent with
        ``mass_per_length_kg_m`` (``ρ J_p`` scaled by the same tool-joint factor).
    youngs_modulus_pa, shear_modulus_pa, density_kg_m3 : ndarray, shape (n,)
        Material properties [Pa, Pa, kg/m³] (per-component overrides applied).
    loss_factor : ndarray, shape (n,)
        Structural (hysteretic) loss factor η [-]; complex modulus ``E (1 + iη)``.
    axial_spring_n_per_m : ndarray, shape (n,)
        Axial stiffness of spring elements such as a shock sub [N/m]; 0 for beam elements.
    torsional_spring_nm_per_rad : ndarray, shape (n,)
        Torsional stiffness of spring elements [N·m/rad]; 0 for beam elements.
    inclination_rad, azimuth_rad : ndarray, shape (n+1,)
        Well inclination and azimuth at each node [rad] (minimum-curvature interpolation).
    tvd_m, north_m, east_m : ndarray, shape (n+1,)
        Position of each node [m].
    dogleg_rad : ndarray, shape (n,)
        Total change of direction over each element [rad] (the minimum-curvature dogleg angle
        between the tangents at its two nodes).
    cased : ndarray of bool, shape (n,)
        True where the element's midpoint is above the casing shoe.
    hole_diameter_m : ndarray, shape (n,)
        Wellbore (or casing inner) diameter around each element [m].
    component_index : ndarray of int, shape (n,)
        Index into :attr:`components` of the component each element belongs to.
    components : tuple of PlacedComponent
        The string's components, as placed for this bit depth (top first).
    lumped : tuple of LumpedItem
        Items acting at nodes: concentrated masses and inertias, AOT sources, the bit–rock
        spring. Concentrated masses and inertias are part of the string for every solver
        (:func:`drillwave.frequency.elements.line_parameters` carries them); sources and the
        rock spring are applied by the analyses that use them.
    """

    bit_depth_m: float
    node_md_m: np.ndarray
    length_m: np.ndarray
    od_m: np.ndarray
    id_m: np.ndarray
    contact_od_m: np.ndarray
    area_m2: np.ndarray
    polar_moment_m4: np.ndarray
    mass_per_length_kg_m: np.ndarray
    rotary_inertia_per_length_kg_m: np.ndarray
    youngs_modulus_pa: np.ndarray
    shear_modulus_pa: np.ndarray
    density_kg_m3: np.ndarray
    loss_factor: np.ndarray
    axial_spring_n_per_m: np.ndarray
    torsional_spring_nm_per_rad: np.ndarray
    inclination_rad: np.ndarray
    azimuth_rad: np.ndarray
    tvd_m: np.ndarray
    north_m: np.ndarray
    east_m: np.ndarray
    dogleg_rad: np.ndarray
    cased: np.ndarray
    hole_diameter_m: np.ndarray
    component_index: np.ndarray
    components: tuple[PlacedComponent, ...] = field(default_factory=tuple)
    lumped: tuple[LumpedItem, ...] = field(default_factory=tuple)

    @property
    def n_elements(self) -> int:
        """Number of elements."""
        return int(self.length_m.size)

    @property
    def element_md_m(self) -> np.ndarray:
        """MD of each element's midpoint [m]."""
        return 0.5 * (self.node_md_m[:-1] + self.node_md_m[1:])

    @property
    def element_inclination_rad(self) -> np.ndarray:
        """Mean inclination of each element [rad] (average of its two nodes)."""
        return 0.5 * (self.inclination_rad[:-1] + self.inclination_rad[1:])

    @property
    def axial_stiffness_n(self) -> np.ndarray:
        """Axial rigidity ``E A`` of each element [N]."""
        return self.youngs_modulus_pa * self.area_m2

    @property
    def torsional_stiffness_nm2(self) -> np.ndarray:
        """Torsional rigidity ``G J_p`` of each element [N·m²]."""
        return self.shear_modulus_pa * self.polar_moment_m4

    @property
    def is_axial_spring(self) -> np.ndarray:
        """True for elements that are axial springs (shock subs) rather than beams."""
        return self.axial_spring_n_per_m > 0.0

    def elements_of(self, kind: str) -> np.ndarray:
        """Indices of the elements that belong to components of ``kind``."""
        indices = [i for i, c in enumerate(self.components) if c.kind == kind]
        return np.flatnonzero(np.isin(self.component_index, indices))

    def lumped_of(self, kind: str) -> tuple[LumpedItem, ...]:
        """The lumped items of one kind (``mass``, ``aot_source``, ``bit_rock_spring``)."""
        return tuple(item for item in self.lumped if item.kind == kind)

    def node_at(self, md_m: float) -> int:
        """Index of the node nearest to ``md_m`` [m]."""
        return int(np.argmin(np.abs(self.node_md_m - md_m)))
