"""The string as a transmission line: per-element properties of one motion.

Neutral between the solvers: the transfer-matrix engine (``drillwave.frequency``) and the
time-domain solvers consume the same :class:`LineParameters`. For the axial motion a line is
``E A`` [N], mass per length ``ρ A`` [kg/m] and the shock subs' springs [N/m]; for torsion
``G J_p`` [N·m²], rotary inertia per length ``ρ J_p`` [kg·m²/m] and torsional springs
[N·m/rad]. Wave speed ``c = √(k / ρA)`` and characteristic impedance ``Z = √(k ρA)``
[N·s/m] or [N·m·s/rad] (Shor 2016 eq. 5.24 for torsion: ``Z = J_p √(G ρ)``) follow.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drillwave.errors import InputError

MOTIONS = ("axial", "torsional")
"""The two motions the line models."""


def _as_array(value, name: str, n: int | None = None) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.ndim != 1:
        raise InputError(f"{name} must be a 1-D array (one value per element)", parameter=name)
    if n is not None and arr.size != n:
        raise InputError(
            f"{name} has {arr.size} values; expected {n} (one per element)", parameter=name
        )
    if not np.all(np.isfinite(arr)):
        raise InputError(f"{name} must be finite", parameter=name)
    return arr


@dataclass(frozen=True, eq=False)
class LineParameters:
    """Per-element parameters of the axial or torsional line (element 0 at the surface).

    Attributes
    ----------
    length_m : ndarray, shape (n,)
        Element lengths [m], > 0.
    stiffness : ndarray, shape (n,)
        ``E A`` [N] (axial) or ``G J_p`` [N·m²] (torsional); > 0 for beam elements.
    inertia_per_length : ndarray, shape (n,)
        ``ρA`` = mass per length [kg/m] (axial) or rotary inertia per length [kg·m²/m]
        (torsional); > 0 for beam elements, ≥ 0 for spring elements (lumped to their nodes).
    loss_factor : ndarray, shape (n,)
        Hysteretic loss factor η ≥ 0 [-]; complex stiffness ``k (1 + iη)``.
    spring : ndarray, shape (n,)
        > 0: the element is a massless spring of this stiffness [N/m] or [N·m/rad]
        (a shock sub); 0: a distributed beam.
    node_mass : ndarray, shape (n+1,), optional
        Concentrated mass [kg] (axial) or rotary inertia [kg·m²] (torsional) at each node,
        part of the string (the grid's ``mass`` lumped items); default none.
    """

    length_m: np.ndarray
    stiffness: np.ndarray
    inertia_per_length: np.ndarray
    loss_factor: np.ndarray
    spring: np.ndarray
    node_mass: np.ndarray | None = None

    def __post_init__(self):
        length = _as_array(self.length_m, "length_m")
        n = length.size
        if n == 0:
            raise InputError("the line needs at least one element", parameter="length_m")
        stiffness = _as_array(self.stiffness, "stiffness", n)
        inertia = _as_array(self.inertia_per_length, "inertia_per_length", n)
        loss = _as_array(self.loss_factor, "loss_factor", n)
        spring = _as_array(self.spring, "spring", n)
        if np.any(length <= 0):
            raise InputError("element lengths must be > 0 m", parameter="length_m")
        if np.any(loss < 0):
            raise InputError("loss_factor must be >= 0", parameter="loss_factor")
        if np.any(spring < 0):
            raise InputError("spring must be >= 0 (0 for a beam element)", parameter="spring")
        if np.any(inertia < 0):
            raise InputError("inertia_per_length must be >= 0", parameter="inertia_per_length")
        beam = spring == 0
        if np.any(beam & (stiffness <= 0)):
            raise InputError(
                "stiffness must be > 0 for beam elements (spring == 0)",
                parameter="stiffness",
            )
        if np.any(beam & (inertia <= 0)):
            raise InputError(
                "inertia_per_length must be > 0 for beam elements (spring == 0)",
                parameter="inertia_per_length",
            )
        node_mass = (
            np.zeros(n + 1)
            if self.node_mass is None
            else _as_array(self.node_mass, "node_mass", n + 1)
        )
        if np.any(node_mass < 0):
            raise InputError("node_mass must be >= 0", parameter="node_mass")
        for name, arr in (
            ("length_m", length),
            ("stiffness", stiffness),
            ("inertia_per_length", inertia),
            ("loss_factor", loss),
            ("spring", spring),
            ("node_mass", node_mass),
        ):
            arr = arr.copy()
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @property
    def n_elements(self) -> int:
        """Number of elements."""
        return int(self.length_m.size)

    @property
    def is_spring(self) -> np.ndarray:
        """True for spring elements."""
        return self.spring > 0

    @property
    def node_md_m(self) -> np.ndarray:
        """MD of the nodes measured from the top of the line [m], shape (n+1,)."""
        return np.concatenate([[0.0], np.cumsum(self.length_m)])

    @property
    def wave_speed_m_s(self) -> np.ndarray:
        """Wave speed ``sqrt(k / ρA)`` of beam elements [m/s] (inf for springs)."""
        with np.errstate(divide="ignore"):
            return np.where(
                self.is_spring,
                np.inf,
                np.sqrt(self.stiffness / np.maximum(self.inertia_per_length, 1e-300)),
            )

    @property
    def impedance(self) -> np.ndarray:
        """Characteristic impedance ``√(k ρA)`` of beam elements [N·s/m] or [N·m·s/rad]
        (0 for springs): force (torque) per speed of a travelling wave."""
        return np.where(self.is_spring, 0.0, np.sqrt(self.stiffness * self.inertia_per_length))

    def travel_time_s(self) -> float:
        """One-way wave travel time through the beam elements [s]."""
        beam = ~self.is_spring
        return float(np.sum(self.length_m[beam] / self.wave_speed_m_s[beam]))

    def undamped(self) -> LineParameters:
        """The same line with zero loss factor."""
        return LineParameters(
            self.length_m,
            self.stiffness,
            self.inertia_per_length,
            np.zeros_like(self.loss_factor),
            self.spring,
            self.node_mass,
        )


def line_parameters(grid, motion: str) -> LineParameters:
    """The axial or torsional line of a Grid.

    Parameters
    ----------
    grid : drillwave.string.grid.Grid
        The discretised string.
    motion : {'axial', 'torsional'}
        Axial: stiffness ``E A`` [N], inertia = mass per length [kg/m], spring =
        ``axial_spring_n_per_m``. Torsional: ``G J_p`` [N·m²], rotary inertia per length
        [kg·m²/m], ``torsional_spring_nm_per_rad``. The grid's concentrated masses (axial)
        or inertias (torsional) become ``node_mass``.
    """
    motion = check_motion(motion)
    node_mass = np.zeros(grid.n_elements + 1)
    for item in getattr(grid, "lumped", ()):
        if item.kind == "mass":
            node_mass[item.node] += item.mass_kg if motion == "axial" else item.inertia_kg_m2
    if motion == "axial":
        return LineParameters(
            grid.length_m,
            grid.youngs_modulus_pa * grid.area_m2,
            grid.mass_per_length_kg_m,
            grid.loss_factor,
            grid.axial_spring_n_per_m,
            node_mass,
        )
    return LineParameters(
        grid.length_m,
        grid.shear_modulus_pa * grid.polar_moment_m4,
        grid.rotary_inertia_per_length_kg_m,
        grid.loss_factor,
        grid.torsional_spring_nm_per_rad,
        node_mass,
    )


def check_motion(motion: str) -> str:
    """``motion`` if it is one of :data:`MOTIONS`, else an InputError naming ``motion``.

    Parameters
    ----------
    motion : {'axial', 'torsional'}
    """
    if motion not in MOTIONS:
        raise InputError(f"motion '{motion}' is not one of axial, torsional", parameter="motion")
    return motion
