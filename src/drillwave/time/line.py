"""The data of the time domain: the line of cells (:class:`TimeLine`) and a run's outputs
(:class:`LineRun`).

Built by :func:`drillwave.time.characteristics.time_line` and
:func:`drillwave.time.characteristics.run_line`; see that module for the conventions and
``docs/models/time-domain.md`` for the derivation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from drillwave.errors import InputError, number_argument

MAX_CHAIN_STEP_S = 1e-3
"""Longest chain step [s]: the control chain runs at 1 kHz or faster."""


@dataclass(frozen=True)
class Section:
    """A run of elements with one impedance and one wave speed, as the time line cuts it.

    Attributes
    ----------
    md_top_m, md_bottom_m : float
        Its ends [m].
    impedance : float
        Characteristic impedance [N·m·s/rad] or [N·s/m].
    cells : int
        Cells it got (0: shorter than half a step, its inertia lumped to a node).
    travel_time_s : float
        The section's own one-way travel time [s].
    model_travel_time_s : float
        ``cells · dt`` [s].
    """

    md_top_m: float
    md_bottom_m: float
    impedance: float
    cells: int
    travel_time_s: float
    model_travel_time_s: float


@dataclass(frozen=True, eq=False)
class TimeLine:
    """Cells of equal travel time with lumped damping, friction and inertia at the nodes.

    Build it with :func:`time_line`; the fields are SI arrays, node 0 at the surface.

    Attributes
    ----------
    motion : {'torsional', 'axial'}
    time_step_s : float
        Wave step ``dt`` [s]: every cell's travel time.
    node_md_m : ndarray, shape (N+1,)
        MD of the nodes (cell boundaries) [m].
    cell_impedance : ndarray, shape (N,)
        Characteristic impedance of each cell [N·m·s/rad] or [N·s/m] (Shor 2016 eq. 5.24).
    node_inertia : ndarray, shape (N+1,)
        Concentrated inertia at each node [kg·m²] or [kg].
    node_damping : ndarray, shape (N+1,)
        Viscous damper to ground at each node [N·m·s/rad] or [N·s/m].
    node_static_friction, node_kinetic_friction : ndarray, shape (N+1,)
        Wall friction limits at each node [N·m] or [N].
    stick_speed : float
        Speed below which a sliding wall contact sticks again [rad/s] or [m/s].
    cell_length_m : float
        The nominal cell length asked for [m] (cells of the fastest section have it).
    damping_frequency_hz : float or None
        The frequency at which frequency-dependent damping was evaluated [Hz].
    sections : tuple of Section
        How the string was cut.
    static_tension_n : ndarray or None, shape (N+1,)
        Axial lines: the static true tension about which the kernel runs [N].
    static_displacement_m : ndarray or None, shape (N+1,)
        Axial lines: the static stretch below the hook [m].
    warnings : tuple of str
        What the cutting changed (collapsed sections).
    name : str
        Where it came from.
    material_damping : {'relaxation', 'viscous', 'none'}
        How the loss factors entered: relaxation mechanisms on each cell's twist (the cell
        impedance and wave speed are then the unrelaxed ones,
        :mod:`drillwave.time.relaxation`), viscous dampers to ground at
        :attr:`damping_frequency_hz` (in :attr:`node_damping`), or not at all.
    relaxation_times_s : ndarray, shape (K,)
        ``T_k`` of the relaxation mechanisms [s] (empty: none).
    cell_relaxation_strength : ndarray or None, shape (N, K)
        ``r_k`` of each cell [-] (None: no mechanisms).
    relaxation_fits : tuple of RelaxationFit
        The fit of each distinct loss factor (its error, unrelaxed and relaxed moduli).
    cell_modulus_ratio : ndarray or None, shape (N,)
        ``G_U / G`` of each cell: its unrelaxed modulus over the model's (None: 1); the
        cell impedance is ``√(G_U/G)`` times the model's.
    """

    motion: str
    time_step_s: float
    node_md_m: np.ndarray
    cell_impedance: np.ndarray
    node_inertia: np.ndarray
    node_damping: np.ndarray
    node_static_friction: np.ndarray
    node_kinetic_friction: np.ndarray
    stick_speed: float
    cell_length_m: float = math.nan
    damping_frequency_hz: float | None = None
    sections: tuple = ()
    static_tension_n: np.ndarray | None = None
    static_displacement_m: np.ndarray | None = None
    warnings: tuple = ()
    name: str = ""
    material_damping: str = "none"
    relaxation_times_s: np.ndarray = field(default_factory=lambda: np.zeros(0))
    cell_relaxation_strength: np.ndarray | None = None
    relaxation_fits: tuple = ()
    cell_modulus_ratio: np.ndarray | None = None

    def __post_init__(self):
        if self.motion not in ("torsional", "axial"):
            raise InputError(
                f"motion '{self.motion}' is not one of axial, torsional", parameter="motion"
            )
        number_argument(self.time_step_s, "time_step_s", above=0)
        z = _float_array(self.cell_impedance, "cell_impedance")
        if z.size < 1 or np.any(z <= 0):
            raise InputError("cell_impedance must be > 0, one per cell", parameter="cell_impedance")
        n = z.size
        md = _float_array(self.node_md_m, "node_md_m", n + 1)
        if np.any(np.diff(md) <= 0):
            raise InputError("node_md_m must increase", parameter="node_md_m")
        arrays = {"cell_impedance": z, "node_md_m": md}
        for name in ("node_inertia", "node_damping", "node_static_friction"):
            arr = _float_array(getattr(self, name), name, n + 1)
            if np.any(arr < 0):
                raise InputError(f"{name} must be >= 0", parameter=name)
            arrays[name] = arr
        kinetic = _float_array(self.node_kinetic_friction, "node_kinetic_friction", n + 1)
        if np.any(kinetic < 0) or np.any(kinetic > arrays["node_static_friction"] * (1 + 1e-12)):
            raise InputError(
                "node_kinetic_friction must be >= 0 and not above node_static_friction",
                parameter="node_kinetic_friction",
            )
        arrays["node_kinetic_friction"] = np.minimum(kinetic, arrays["node_static_friction"])
        number_argument(self.stick_speed, "stick_speed", minimum=0)
        if self.material_damping not in ("relaxation", "viscous", "none"):
            raise InputError(
                f"material_damping '{self.material_damping}' is not one of relaxation, "
                "viscous, none",
                parameter="material_damping",
            )
        times = _float_array(self.relaxation_times_s, "relaxation_times_s")
        if np.any(times <= 0):
            raise InputError("relaxation_times_s must be > 0", parameter="relaxation_times_s")
        arrays["relaxation_times_s"] = times
        strength = self.cell_relaxation_strength
        if strength is not None:
            strength = np.asarray(strength, dtype=float)
            if strength.shape != (n, times.size) or not np.all(np.isfinite(strength)):
                raise InputError(
                    f"cell_relaxation_strength must be finite, shape ({n}, {times.size})",
                    parameter="cell_relaxation_strength",
                )
            if np.any(strength < 0) or np.any(strength.sum(axis=1) >= 1):
                raise InputError(
                    "cell_relaxation_strength must be >= 0 with a sum below 1 per cell",
                    parameter="cell_relaxation_strength",
                )
            arrays["cell_relaxation_strength"] = strength
        if self.cell_modulus_ratio is not None:
            ratio = _float_array(self.cell_modulus_ratio, "cell_modulus_ratio", n)
            if np.any(ratio <= 0):
                raise InputError("cell_modulus_ratio must be > 0", parameter="cell_modulus_ratio")
            arrays["cell_modulus_ratio"] = ratio
        for name, arr in arrays.items():
            arr = arr.copy()
            arr.setflags(write=False)
            object.__setattr__(self, name, arr)

    @property
    def n_cells(self) -> int:
        """Number of cells N."""
        return int(self.cell_impedance.size)

    @property
    def length_m(self) -> float:
        """Length of the line [m]."""
        return float(self.node_md_m[-1] - self.node_md_m[0])

    @property
    def travel_time_s(self) -> float:
        """One-way travel time of the line, ``N · dt`` [s]."""
        return self.n_cells * self.time_step_s

    @property
    def top_impedance(self) -> float:
        """The model's impedance of the top cell [N·m·s/rad] or [N·s/m] (the pipe the top
        drive sees; with relaxation mechanisms the unrelaxed ``cell_impedance[0]`` over
        ``√(G_U/G)``, the impedance at :attr:`damping_frequency_hz`)."""
        ratio = 1.0 if self.cell_modulus_ratio is None else float(self.cell_modulus_ratio[0])
        return float(self.cell_impedance[0]) / math.sqrt(ratio)

    @property
    def top_mobility(self) -> float:
        """``1 / Z`` of the top cell [rad/(N·m·s)] or [m/(N·s)] (the chain's
        ``pipe_mobility_rad_per_nm_s``)."""
        return 1.0 / self.top_impedance

    def substeps(self, chain_dt_s: float | None = None) -> int:
        """Chain steps per wave step.

        Parameters
        ----------
        chain_dt_s : float, optional
            The chain step [s]: ``dt / chain_dt_s`` must be a whole number and the step at
            most 1 ms. Default: the longest such step, ``dt / ceil(dt / 1 ms)``.
        """
        dt = self.time_step_s
        if chain_dt_s is None:
            return max(1, math.ceil(dt / MAX_CHAIN_STEP_S * (1 - 1e-12)))
        h = number_argument(chain_dt_s, "chain_dt_s", above=0)
        if h > MAX_CHAIN_STEP_S * (1 + 1e-9):
            raise InputError(
                f"chain_dt_s must be at most {MAX_CHAIN_STEP_S * 1e3:g} ms (got {h * 1e3:g} ms)",
                parameter="chain_dt_s",
            )
        m = round(dt / h)
        if m < 1 or abs(m * h - dt) > 1e-9 * dt:
            raise InputError(
                f"chain_dt_s ({h * 1e3:.6g} ms) must divide the wave step "
                f"({dt * 1e3:.6g} ms) a whole number of times; "
                f"e.g. {dt / max(1, math.ceil(dt / MAX_CHAIN_STEP_S)) * 1e3:.6g} ms",
                parameter="chain_dt_s",
            )
        return int(m)

    def chain_dt_s(self, chain_dt_s: float | None = None) -> float:
        """The chain step [s]: ``dt / substeps(chain_dt_s)``.

        Parameters
        ----------
        chain_dt_s : float, optional
            A step to check (see :meth:`substeps`); default the longest allowed.
        """
        return self.time_step_s / self.substeps(chain_dt_s)

    def wave_steps(self, duration_s: float) -> int:
        """Wave steps that cover ``duration_s``: ``ceil(duration / dt)``.

        Parameters
        ----------
        duration_s : float
            Run length [s], > 0.
        """
        duration = number_argument(duration_s, "duration_s", above=0)
        return max(1, math.ceil(duration / self.time_step_s - 1e-9))

    def chain_times(self, duration_s: float, chain_dt_s: float | None = None) -> np.ndarray:
        """The times at which :func:`run_line` reads ``setpoint_rad_s`` [s].

        ``k · chain_dt`` for ``k = 0 … wave_steps · substeps``: one value per chain step and
        the final time.

        Parameters
        ----------
        duration_s : float
            Run length [s].
        chain_dt_s : float, optional
            Chain step [s] (see :meth:`substeps`).
        """
        m = self.substeps(chain_dt_s)
        return np.arange(self.wave_steps(duration_s) * m + 1) * (self.time_step_s / m)

    def node_at(self, md_m: float) -> int:
        """Index of the node nearest to a measured depth.

        Parameters
        ----------
        md_m : float
            Measured depth [m], within the line.
        """
        md = number_argument(md_m, "md_m")
        if md < self.node_md_m[0] - 1e-9 or md > self.node_md_m[-1] + 1e-9:
            raise InputError(
                f"md_m {md:.3f} m is outside the string (0 to {self.node_md_m[-1]:.3f} m)",
                parameter="md_m",
            )
        return int(np.argmin(np.abs(self.node_md_m - md)))


def _float_array(value, name: str, size: int | None = None) -> np.ndarray:
    arr = np.asarray(value, dtype=float)
    if arr.ndim != 1 or (size is not None and arr.size != size):
        want = f"{size} values" if size is not None else "a 1-D array"
        raise InputError(f"{name} must be {want}", parameter=name)
    if not np.all(np.isfinite(arr)):
        raise InputError(f"{name} must be finite", parameter=name)
    return arr


def _unit_property(attr: str, motion: str, unit: str):
    def getter(self):
        if self.motion != motion:
            raise InputError(
                f"this is a {self.motion} run; {attr} in {unit} belongs to a {motion} run",
                parameter=attr,
            )
        return getattr(self, attr)

    getter.__doc__ = f"``{attr}`` of a {motion} run [{unit}] (InputError for the other motion)."
    return property(getter)


@dataclass(frozen=True, eq=False)
class LineRun:
    """The outputs of :func:`run_line`, sampled at ``output_rate_hz`` (SI).

    Speeds are [rad/s] (torsional) or [m/s] (axial, positive downhole); loads are the torque
    [N·m] or force [N] the pipe transmits downward (positive when the upper end leads:
    against the quill for a turning top drive; axially, a compression change about the static
    solution). The torsional and axial names (``top_speed_rad_s``, ``top_torque_nm``,
    ``top_speed_m_s``, ``top_force_n`` ...) are properties over the same arrays.

    Attributes
    ----------
    motion : {'torsional', 'axial'}
    time_s : ndarray, shape (K,)
        Sample times [s], ``k / output_rate_hz``.
    top_speed, bit_speed : ndarray, shape (K,)
        Speed of the top node (the quill) and of the bit node.
    top_load : ndarray, shape (K,)
        Load in the pipe at the top (the pipe torque against the quill).
    motor_load : ndarray, shape (K,)
        Torque of the motor on the quill after VFD and limiter (top drive); the torque that
        holds the top at its speed (prescribed speed, fixed top); 0 for a free top.
    bit_load : ndarray, shape (K,)
        Resistance of the rock (bit law) and of the wall on the bit node, against its motion;
        the clamp's reaction for a fixed bit; 0 for a free bit without wall friction.
    stuck_nodes : ndarray of int, shape (K,)
        Wall contacts stuck at each sample.
    bit_stuck : ndarray of bool, shape (K,)
        The bit held at zero speed (by the law's stick phase, wall friction or a clamp).
    probe_md_m : ndarray, shape (P,)
        MD of the nodes the probes read (the nearest to each asked position) [m].
    probe_speed, probe_load : ndarray, shape (P, K)
        Speed and load (in the cell below the node; above it at the bit) at each probe.
    wave_energy_j : ndarray or None, shape (K,)
        Energy in the waves and the lumped inertias [J] (``record_energy=True``).
    stable : bool
        False when the run blew up (non-finite or absurd values); the arrays then stop at the
        last good sample and :attr:`warnings` says when.
    warnings : tuple of str
        What the caller should report.
    time_step_s : float
        Wave step [s].
    chain_dt_s : float
        Chain step [s].
    output_rate_hz : float
        Sampling rate of the arrays [Hz].
    friction_nodes : int
        Nodes with wall friction.
    """

    motion: str
    time_s: np.ndarray
    top_speed: np.ndarray
    bit_speed: np.ndarray
    top_load: np.ndarray
    motor_load: np.ndarray
    bit_load: np.ndarray
    stuck_nodes: np.ndarray
    bit_stuck: np.ndarray
    probe_md_m: np.ndarray
    probe_speed: np.ndarray
    probe_load: np.ndarray
    wave_energy_j: np.ndarray | None
    stable: bool
    warnings: tuple
    time_step_s: float
    chain_dt_s: float
    output_rate_hz: float
    friction_nodes: int = 0
    _extra: dict = field(default_factory=dict, repr=False)

    top_speed_rad_s = _unit_property("top_speed", "torsional", "rad/s")
    bit_speed_rad_s = _unit_property("bit_speed", "torsional", "rad/s")
    top_torque_nm = _unit_property("top_load", "torsional", "N·m")
    motor_torque_nm = _unit_property("motor_load", "torsional", "N·m")
    bit_torque_nm = _unit_property("bit_load", "torsional", "N·m")
    probe_speed_rad_s = _unit_property("probe_speed", "torsional", "rad/s")
    probe_torque_nm = _unit_property("probe_load", "torsional", "N·m")
    top_speed_m_s = _unit_property("top_speed", "axial", "m/s")
    bit_speed_m_s = _unit_property("bit_speed", "axial", "m/s")
    top_force_n = _unit_property("top_load", "axial", "N")
    bit_force_n = _unit_property("bit_load", "axial", "N")
    probe_speed_m_s = _unit_property("probe_speed", "axial", "m/s")
    probe_force_n = _unit_property("probe_load", "axial", "N")

    @property
    def n_samples(self) -> int:
        """Number of samples K."""
        return int(self.time_s.size)
