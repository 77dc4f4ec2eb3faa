"""Soft-string torque and drag (Johancsik et al. 1984; Shor 2016 §3.4.4, eq. 3.124–3.126).

The string is a cable lying on the low (or high) side of the hole: no bending stiffness, contact
all along, Coulomb friction. Forces are integrated element by element from the bit up.

Derivation and sign conventions
-------------------------------
Let ``s`` be the measured depth (increasing downhole), ``t(s)`` the unit tangent pointing
downhole, ``F(s)`` the axial force (tension positive, compression negative) and ``w`` the buoyed
weight per length. With ``α`` the inclination and ``φ`` the azimuth, and the high-side unit
vector ``e_α = ∂t/∂α`` and the horizontal lateral vector ``e_φ``, the equilibrium of a short
piece of string, ``d(F t)/ds + w e_z + n + f = 0``, gives along the tangent ::

    dF/ds = −w cos α − f_t

and, normal to it, the contact force per length ::

    n = sqrt((F φ' sin α)² + (F α' − w sin α)²)

(tension in a build section, ``α' > 0``, pulls the string to the high side and weight pulls it to
the low side, hence the minus sign). ``f_t`` is the axial friction on the string, ``+μ n`` when the
string moves up (tripping out: friction points downhole, so the force grows upward faster),
``−μ n`` when it moves down (tripping in, sliding), and ``0`` when it rotates (the classic
soft-string assumption that all the friction of a rotating string acts tangentially and goes to
torque). Torque grows upward by ``μ n r`` per length, ``r`` the radius at which the string
touches the wall.

The Johancsik element form integrates this over one element of length ``L`` with the force at
the element's lower end ``F_bot`` (known, because the sweep goes from the bit up)::

    N     = sqrt((F_bot Δφ sin ᾱ)² + (F_bot Δα − W sin ᾱ)²)       (Shor 2016 eq. 3.124)
    F_top = F_bot + W cos ᾱ + s μ N                                 (eq. 3.125)
    M_top = M_bot + μ N r            (rotating modes only)          (eq. 3.126)

with ``W = w L``, ``ᾱ`` the element's mean inclination, ``Δα = α_bot − α_top`` the inclination
increase going downhole, and ``s = +1`` (trip out), ``−1`` (trip in, sliding), ``0`` (rotating).
Eq. 3.124 is printed with ``+ W sin θ`` because Johancsik et al. take ``Δθ`` as the increment
from the lower to the upper end (``α_top − α_bot``): the two forms are the same. The torque arm
``r`` is the contact (tool-joint) radius ``contact_od / 2`` — not the borehole radius that the
dissertation's text names (see docs/models/errata.md).

The out-of-plane term ``Δφ sin ᾱ`` is evaluated as ``sqrt(β² − Δα²)`` with ``β`` the
minimum-curvature dogleg between the tangents at the element's two nodes. The two agree to
second order in the element's angles, but the dogleg form stays right where the azimuth wraps
through north and where the well passes through vertical (where ``Δφ`` is meaningless).

Boundary conditions at the bit (node ``n``): off bottom (``trip_out``, ``trip_in``,
``rotating``) the bit is free, ``F = 0`` (or a hanging load, :func:`soft_string`) and
``M = 0``; on bottom ``F = −WOB``
(``rotating_on_bottom``, ``sliding``) and ``M = bit torque`` (``rotating_on_bottom``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from types import MappingProxyType

import numpy as np
from numba import njit

from drillwave.errors import InputError
from drillwave.mechanics.buckling import BucklingResult, buckling_check
from drillwave.results import Result
from drillwave.string.grid import GRAVITY, Grid

MODES = ("trip_out", "trip_in", "rotating", "rotating_on_bottom", "sliding")
"""The torque-and-drag operating modes."""

ROTATING_MODES = ("rotating", "rotating_on_bottom")
"""Modes in which the string rotates (friction goes to torque)."""

ON_BOTTOM_MODES = ("rotating_on_bottom", "sliding")
"""Modes with the bit on bottom (``F = −WOB`` at the bit)."""

_AXIAL_FRICTION_SIGN = {
    "trip_out": 1.0,
    "trip_in": -1.0,
    "rotating": 0.0,
    "rotating_on_bottom": 0.0,
    "sliding": -1.0,
}


def buoyancy_factor(mud_density_kg_m3, steel_density_kg_m3):
    """Buoyancy factor ``1 − ρ_mud / ρ_steel`` [-].

    Exact for the effective weight of a string open at the bit with the same mud inside and
    outside (Lubinski 1950).

    Parameters
    ----------
    mud_density_kg_m3 : float or array_like
        Mud density [kg/m³].
    steel_density_kg_m3 : float or array_like
        Density of the string material [kg/m³].

    Returns
    -------
    float or ndarray
    """
    result = 1.0 - np.asarray(mud_density_kg_m3, dtype=float) / np.asarray(
        steel_density_kg_m3, dtype=float
    )
    return float(result) if result.ndim == 0 else result


def element_angles(inc_rad, azi_rad) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Mean inclination, in-plane and out-of-plane angle change of each element.

    Parameters
    ----------
    inc_rad, azi_rad : array_like, shape (n+1,)
        Inclination and azimuth at the nodes [rad].

    Returns
    -------
    mean_inc : ndarray, shape (n,)
        ``ᾱ = (α_top + α_bot) / 2`` [rad].
    d_inc : ndarray, shape (n,)
        ``Δα = α_bot − α_top`` [rad] (positive in a build section).
    lateral : ndarray, shape (n,)
        ``sqrt(β² − Δα²)`` [rad] with ``β`` the dogleg between the node tangents; equals
        ``|Δφ| sin ᾱ`` to second order (Johancsik et al. 1984).
    """
    inc = np.asarray(inc_rad, dtype=float)
    azi = np.asarray(azi_rad, dtype=float)
    sin_i = np.sin(inc)
    tangent = np.stack([sin_i * np.cos(azi), sin_i * np.sin(azi), np.cos(inc)], axis=-1)
    chord = np.linalg.norm(np.diff(tangent, axis=0), axis=-1)
    dogleg = 2.0 * np.arcsin(np.minimum(0.5 * chord, 1.0))
    d_inc = np.diff(inc)
    lateral = np.sqrt(np.maximum(dogleg * dogleg - d_inc * d_inc, 0.0))
    return 0.5 * (inc[:-1] + inc[1:]), d_inc, lateral


@njit(cache=True)
def _johancsik(t_bit, m_bit, axial_sign, torque_on, mu, w_cos, w_sin, d_inc, lateral, radius):
    """Bit-up Johancsik recursion for ``p`` independent rows (modes × friction sets)."""
    p, n = mu.shape
    tension = np.empty((p, n + 1))
    normal = np.empty((p, n))
    torque = np.empty((p, n + 1))
    for j in range(p):
        f = t_bit[j]
        m = m_bit[j]
        sign = axial_sign[j]
        rot = torque_on[j]
        tension[j, n] = f
        torque[j, n] = m
        for i in range(n - 1, -1, -1):
            a = f * lateral[i]
            b = f * d_inc[i] - w_sin[i]
            fn = math.sqrt(a * a + b * b)
            drag = mu[j, i] * fn
            # (F + W cos) first, then the friction: keeps trip_out >= rotating >= trip_in exact
            f = (f + w_cos[i]) + sign * drag
            m = m + rot * drag * radius[i]
            tension[j, i] = f
            normal[j, i] = fn
            torque[j, i] = m
    return tension, normal, torque


def _check_modes(mode) -> tuple[tuple[str, ...], bool]:
    """Modes as a tuple, and whether a single mode (no mode axis) was asked for."""
    single = isinstance(mode, str)
    modes = (mode,) if single else tuple(mode)
    if not modes:
        raise InputError("at least one mode is needed", parameter="mode")
    for m in modes:
        if m not in _AXIAL_FRICTION_SIGN:
            raise InputError(f"mode '{m}' is not one of {', '.join(MODES)}", parameter="mode")
    return modes, single


def soft_string(
    inc_rad,
    azi_rad,
    length_m,
    buoyed_weight_n_per_m,
    friction,
    contact_radius_m,
    *,
    mode,
    bit_force_n: float = 0.0,
    bit_torque_nm: float = 0.0,
    hanging_load_n: float = 0.0,
):
    """Soft-string tension, normal force and torque, integrated from the bit up.

    Johancsik et al. (1984); Shor (2016) eq. 3.124–3.126 (see the module docstring for the
    derivation, the sign conventions and the torque arm).

    Parameters
    ----------
    inc_rad, azi_rad : array_like, shape (n+1,)
        Inclination and azimuth at the nodes [rad], node 0 at the surface.
    length_m : array_like, shape (n,)
        Element lengths [m].
    buoyed_weight_n_per_m : array_like, shape (n,)
        Buoyed weight per length [N/m].
    friction : array_like, shape (n,) or (..., n)
        Friction factor of each element [-]; leading axes (e.g. a sweep over friction factors)
        are computed together.
    contact_radius_m : array_like, shape (n,)
        Torque arm: half the contact (tool-joint) OD [m].
    mode : str or sequence of str
        One of :data:`MODES`, or several (then the outputs get a leading mode axis).
    bit_force_n : float
        Weight on bit [N], compression positive; applied (as ``F = −WOB``) only in the
        on-bottom modes ``rotating_on_bottom`` and ``sliding``. Off bottom the bit is free.
    bit_torque_nm : float
        Torque at the bit [N·m]; applied only in ``rotating_on_bottom``.
    hanging_load_n : float
        Tension at the bit in the off-bottom modes (a load hung below the string) [N];
        0 (the default) is a free bit.

    Returns
    -------
    tension_n : ndarray, shape ([m,] ..., n+1)
        Axial force at the nodes [N], tension positive, compression negative.
    normal_force_n : ndarray, shape ([m,] ..., n)
        Contact force on each element [N] (integrated over the element, not per length).
    torque_nm : ndarray, shape ([m,] ..., n+1)
        Torque at the nodes [N·m]; zero in the non-rotating modes.
    """
    modes, single = _check_modes(mode)
    length = np.asarray(length_m, dtype=float)
    if length.ndim != 1:
        raise InputError("length_m must be one-dimensional, shape (n,)", parameter="length_m")
    n = length.size
    inc = np.asarray(inc_rad, dtype=float)
    azi = np.asarray(azi_rad, dtype=float)
    for name, arr in (("inc_rad", inc), ("azi_rad", azi)):
        if arr.shape != (n + 1,):
            raise InputError(f"{name} must have shape ({n + 1},), got {arr.shape}", parameter=name)
    weight = np.broadcast_to(np.asarray(buoyed_weight_n_per_m, dtype=float), (n,))
    radius = np.ascontiguousarray(np.broadcast_to(np.asarray(contact_radius_m, float), (n,)))
    mu = np.asarray(friction, dtype=float)
    if mu.ndim == 0 or mu.shape[-1] != n:
        raise InputError(
            f"friction must have shape (..., {n}), got {mu.shape}", parameter="friction"
        )
    lead = mu.shape[:-1]
    k = int(np.prod(lead, dtype=int))

    mean_inc, d_inc, lateral = element_angles(inc, azi)
    w_el = weight * length
    w_cos = w_el * np.cos(mean_inc)
    w_sin = w_el * np.sin(mean_inc)

    m_count = len(modes)
    sign = np.repeat([_AXIAL_FRICTION_SIGN[m] for m in modes], k)
    torque_on = np.repeat([1.0 if m in ROTATING_MODES else 0.0 for m in modes], k)
    t_bit = np.repeat(
        [-float(bit_force_n) if m in ON_BOTTOM_MODES else float(hanging_load_n) for m in modes], k
    )
    m_bit = np.repeat(
        [float(bit_torque_nm) if m == "rotating_on_bottom" else 0.0 for m in modes], k
    )
    mu_rows = np.ascontiguousarray(np.tile(mu.reshape(k, n), (m_count, 1)))

    tension, normal, torque = _johancsik(
        t_bit, m_bit, sign, torque_on, mu_rows, w_cos, w_sin, d_inc, lateral, radius
    )
    shape = lead if single else (m_count, *lead)
    return (
        tension.reshape(*shape, n + 1),
        normal.reshape(*shape, n),
        torque.reshape(*shape, n + 1),
    )


def _readonly(a) -> np.ndarray:
    a = np.array(a, dtype=float, copy=True)
    a.flags.writeable = False
    return a


def node_normal_force(normal_force_n) -> np.ndarray:
    """Tributary normal force at each node [N]: half of each adjacent element's force.

    Parameters
    ----------
    normal_force_n : array_like, shape (..., n)
        Normal force on each element [N].

    Returns
    -------
    ndarray, shape (..., n+1)
        The node values; they sum to the total normal force.
    """
    half = 0.5 * np.asarray(normal_force_n, dtype=float)
    pad = [(0, 0)] * (half.ndim - 1)
    return np.pad(half, [*pad, (0, 1)]) + np.pad(half, [*pad, (1, 0)])


@dataclass(frozen=True, eq=False)
class TorqueDragResult(Result):
    """Soft-string torque and drag along the string for one bit depth.

    Attributes
    ----------
    md_m : ndarray, shape (n+1,)
        MD of the nodes [m], 0 at the surface.
    inclination_deg : ndarray, shape (n+1,)
        Inclination at the nodes [deg].
    element_md_m : ndarray, shape (n,)
        MD of the element midpoints [m].
    length_m : ndarray, shape (n,)
        Element lengths [m].
    friction : ndarray, shape (n,)
        Friction factor used on each element [-].
    tension_n : Mapping[str, ndarray (n+1,)]
        Axial force at the nodes per mode [N], tension positive.
    normal_force_n : Mapping[str, ndarray (n,)]
        Contact force on each element per mode [N].
    torque_nm : Mapping[str, ndarray (n+1,)]
        Torque at the nodes per mode [N·m] (zeros for the non-rotating modes).
    hookload_n : Mapping[str, float]
        Axial force at the top of the string (node 0) per mode [N], surface equipment
        (block, top drive) excluded.
    surface_torque_nm : float or None
        Rotating torque at the surface [N·m]: from ``rotating_on_bottom`` when a WOB or a bit
        torque was given and that mode was computed, else from ``rotating`` (off bottom);
        ``None`` when no rotating mode was computed.
    surface_torque_mode : str or None
        The mode ``surface_torque_nm`` comes from.
    buckling : BucklingResult
        Sinusoidal and helical critical forces and the elements exceeding them, per mode.
    wob_n, bit_torque_nm : float
        The on-bottom boundary conditions used [N, N·m].
    """

    md_m: np.ndarray
    inclination_deg: np.ndarray
    element_md_m: np.ndarray
    length_m: np.ndarray
    friction: np.ndarray
    tension_n: Mapping[str, np.ndarray]
    normal_force_n: Mapping[str, np.ndarray]
    torque_nm: Mapping[str, np.ndarray]
    hookload_n: Mapping[str, float]
    surface_torque_nm: float | None
    surface_torque_mode: str | None
    buckling: BucklingResult
    wob_n: float = 0.0
    bit_torque_nm: float = 0.0

    @property
    def modes(self) -> tuple[str, ...]:
        """The modes computed."""
        return tuple(self.tension_n)

    @property
    def normal_force_mode(self) -> str:
        """Mode whose normal force is reported per node in :meth:`to_json`.

        ``rotating`` if computed, else ``rotating_on_bottom``, else the first mode.
        """
        for mode in ROTATING_MODES:
            if mode in self.normal_force_n:
                return mode
        return self.modes[0]

    def node_normal_force_n(self, mode: str | None = None) -> np.ndarray:
        """Tributary normal force at the nodes [N] (half of each adjacent element's).

        Parameters
        ----------
        mode : str, optional
            A computed mode (a key of :attr:`normal_force_n`); default
            :attr:`normal_force_mode`.

        Returns
        -------
        ndarray, shape (n+1,)
        """
        return node_normal_force(self.normal_force_n[mode or self.normal_force_mode])

    def to_json(self) -> dict:
        """Plain-JSON dict, as ``drillwave torque-drag --json`` prints it.

        ``normal_force_n`` is per node (tributary: half of each adjacent element's normal
        force) for :attr:`normal_force_mode`; ``normal_force_element_n`` gives the element
        values of every mode.
        """
        return {
            "md_m": self.md_m.tolist(),
            "inclination_deg": self.inclination_deg.tolist(),
            "normal_force_n": self.node_normal_force_n().tolist(),
            "normal_force_mode": self.normal_force_mode,
            "element_md_m": self.element_md_m.tolist(),
            "normal_force_element_n": {m: v.tolist() for m, v in self.normal_force_n.items()},
            "friction": self.friction.tolist(),
            "tension_n": {m: v.tolist() for m, v in self.tension_n.items()},
            "torque_nm": {m: v.tolist() for m, v in self.torque_nm.items() if m in ROTATING_MODES},
            "hookload_n": {m: float(v) for m, v in self.hookload_n.items()},
            "surface_torque_nm": self.surface_torque_nm,
            "surface_torque_mode": self.surface_torque_mode,
            "wob_n": self.wob_n,
            "bit_torque_nm": self.bit_torque_nm,
            "buckling": self.buckling.to_json(),
        }

    def to_dataframe(self):
        """One row per (mode, node): ``mode, md_m, inclination_deg, tension_n, torque_nm,
        normal_force_n`` (tributary node normal force of that mode; torque zero while not
        rotating).

        Returns
        -------
        pandas.DataFrame
        """
        import pandas as pd

        frames = [
            pd.DataFrame(
                {
                    "mode": mode,
                    "md_m": self.md_m,
                    "inclination_deg": self.inclination_deg,
                    "tension_n": self.tension_n[mode],
                    "torque_nm": self.torque_nm[mode],
                    "normal_force_n": self.node_normal_force_n(mode),
                }
            )
            for mode in self.modes
        ]
        return pd.concat(frames, ignore_index=True)

    def summary(self, units: str | None = None) -> str:
        """Bit depth, hookload per mode, surface torque and buckling (``drillwave
        torque-drag``).

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of depths, forces and torque; None for the case's.

        Returns
        -------
        str
        """
        from drillwave.results import heading
        from drillwave.units import display_units, from_si

        shown = display_units(self.display_units(units))
        length, f, t = shown["length"], shown["force"], shown["torque"]
        lines = [
            heading(
                self,
                f"bit at {from_si(float(self.md_m[-1]), 'length', length):.1f} {length}, "
                f"{self.length_m.size} elements",
            )
        ]
        for mode, value in self.hookload_n.items():
            lines.append(f"  hookload {mode:20s} {from_si(value, 'force', f):10.2f} {f}")
        if self.surface_torque_nm is not None:
            torque = from_si(self.surface_torque_nm, "torque", t)
            lines.append(f"  surface torque             {torque:10.1f} {t}")
        buckling = self.buckling
        for mode in buckling.sinusoidal:
            for label, flags in (
                ("helical", buckling.helical[mode]),
                ("sinusoidal", buckling.sinusoidal[mode]),
            ):
                if flags.any():
                    md = from_si(buckling.element_md_m[flags], "length", length)
                    lines.append(
                        f"  {label} buckling while {mode}: {flags.sum()} elements between "
                        f"{md.min():.0f} and {md.max():.0f} {length}"
                    )
                    break
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """Tension, normal force per length and torque against MD (three panels;
        :func:`drillwave.plot.torque_drag.plot_torque_drag`).

        Parameters
        ----------
        ax : sequence of three matplotlib.axes.Axes, optional
            Where to draw; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Display units; None for the case's (:attr:`case_units`).

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.torque_drag import plot_torque_drag

        units = self.display_units(units)
        return plot_torque_drag(self, ax=ax, units=units)


def _check_number(value, where: str, *, minimum: float | None = 0.0) -> float:
    """A finite float (``>= minimum``) or an InputError naming the argument at ``where``
    (``wob_n``, ``friction_factors[2]``)."""
    parameter = where.split("[", 1)[0]
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise InputError(
            f"{where} must be a number, got {value!r}", parameter=parameter, where=where
        ) from None
    if not math.isfinite(number):
        raise InputError(f"{where} must be finite, got {value!r}", parameter=parameter, where=where)
    if minimum is not None and number < minimum:
        raise InputError(
            f"{where} must be >= {minimum:g}, got {number:g}", parameter=parameter, where=where
        )
    return number


def _buoyed_weight(grid: Grid, mud_density_kg_m3: float) -> np.ndarray:
    steel = np.asarray(grid.density_kg_m3, dtype=float)
    if np.any(mud_density_kg_m3 >= steel):
        raise InputError(
            f"mud density {mud_density_kg_m3:g} kg/m3 must be below the string's density"
            f" ({steel.min():g} kg/m3): a floating string has no soft-string solution",
            where="fluid.density",
        )
    mass = np.array(grid.mass_per_length_kg_m, dtype=float)
    # Concentrated masses (the grid's ``mass`` items) weigh on the element just above their
    # node, smeared over its length.
    for item in getattr(grid, "lumped", ()):
        if item.kind == "mass" and item.mass_kg > 0 and item.node > 0:
            mass[item.node - 1] += item.mass_kg / grid.length_m[item.node - 1]
    return mass * GRAVITY * buoyancy_factor(mud_density_kg_m3, steel)


def _check_mode_list(modes) -> tuple[str, ...]:
    if isinstance(modes, str):
        modes = (modes,)
    modes = tuple(modes)
    if not modes:
        raise InputError("at least one mode is needed", parameter="modes")
    for m in modes:
        if m not in _AXIAL_FRICTION_SIGN:
            raise InputError(f"mode '{m}' is not one of {', '.join(MODES)}", parameter="modes")
    if len(set(modes)) != len(modes):
        raise InputError(f"modes {modes} repeat a mode", parameter="modes")
    return modes


def friction_per_element(grid: Grid, friction_cased: float, friction_open_hole: float):
    """Friction factor of each element: ``friction_cased`` where ``grid.cased``, else open hole.

    Parameters
    ----------
    grid : Grid
        Its ``cased`` flags (one per element).
    friction_cased : float
        Friction factor inside casing [-].
    friction_open_hole : float
        Friction factor in open hole [-].

    Returns
    -------
    ndarray, shape (n,)
    """
    return np.where(np.asarray(grid.cased, dtype=bool), friction_cased, friction_open_hole)


def torque_drag(
    grid: Grid,
    *,
    mud_density_kg_m3: float,
    friction_cased: float,
    friction_open_hole: float,
    wob_n: float = 0.0,
    bit_torque_nm: float = 0.0,
    modes: Sequence[str] = MODES,
) -> TorqueDragResult:
    """Soft-string torque and drag for a grid, in every requested mode, with a buckling check.

    Johancsik et al. (1984); Shor (2016) §3.4.4, eq. 3.124–3.126, with the torque arm the
    contact radius ``grid.contact_od_m / 2`` (erratum to eq. 3.126, docs/models/errata.md).
    Buoyed weight per length ``m g (1 − ρ_mud/ρ_steel)``; friction from ``grid.cased``.

    Parameters
    ----------
    grid : Grid
        The discretised string for one bit depth.
    mud_density_kg_m3 : float
        Mud density [kg/m³], ``>= 0`` and below the string's density.
    friction_cased, friction_open_hole : float
        Friction factors inside casing and in open hole [-], ``>= 0``.
    wob_n : float
        Weight on bit [N], ``>= 0``, for the on-bottom modes.
    bit_torque_nm : float
        Bit torque [N·m], ``>= 0``, for ``rotating_on_bottom``.
    modes : sequence of str
        Subset of :data:`MODES`.

    Returns
    -------
    TorqueDragResult

    Raises
    ------
    InputError
        On a negative or non-finite friction factor (``friction.cased``,
        ``friction.open_hole``), mud density (``fluid.density``), WOB (``operation.wob``),
        bit torque (``operation.bit_torque``) or an unknown mode (``operation.mode``).
    """
    mu_c = _check_number(friction_cased, "friction.cased")
    mu_o = _check_number(friction_open_hole, "friction.open_hole")
    rho = _check_number(mud_density_kg_m3, "fluid.density")
    wob = _check_number(wob_n, "operation.wob")
    tob = _check_number(bit_torque_nm, "operation.bit_torque")
    modes = _check_mode_list(modes)

    weight = _buoyed_weight(grid, rho)
    mu = friction_per_element(grid, mu_c, mu_o)
    radius = 0.5 * np.asarray(grid.contact_od_m, dtype=float)
    tension, normal, torque = soft_string(
        grid.inclination_rad,
        grid.azimuth_rad,
        grid.length_m,
        weight,
        mu,
        radius,
        mode=modes,
        bit_force_n=wob,
        bit_torque_nm=tob,
    )
    tension_d = {m: _readonly(tension[i]) for i, m in enumerate(modes)}
    normal_d = {m: _readonly(normal[i]) for i, m in enumerate(modes)}
    torque_d = {m: _readonly(torque[i]) for i, m in enumerate(modes)}

    if "rotating_on_bottom" in modes and (wob > 0.0 or tob > 0.0 or "rotating" not in modes):
        st_mode = "rotating_on_bottom"
    elif "rotating" in modes:
        st_mode = "rotating"
    else:
        st_mode = None
    surface_torque = float(torque_d[st_mode][0]) if st_mode else None

    od = np.asarray(grid.od_m, dtype=float)
    idm = np.asarray(grid.id_m, dtype=float)
    moment = np.pi / 64.0 * (od**4 - idm**4)
    clearance = 0.5 * (np.asarray(grid.hole_diameter_m, float) - np.asarray(grid.contact_od_m))
    mean_inc = 0.5 * (grid.inclination_rad[:-1] + grid.inclination_rad[1:])
    buckling = buckling_check(
        grid.element_md_m,
        mean_inc,
        weight,
        grid.youngs_modulus_pa,
        moment,
        clearance,
        tension_d,
    )
    return TorqueDragResult(
        md_m=_readonly(grid.node_md_m),
        inclination_deg=_readonly(np.degrees(grid.inclination_rad)),
        element_md_m=_readonly(grid.element_md_m),
        length_m=_readonly(grid.length_m),
        friction=_readonly(mu),
        tension_n=MappingProxyType(tension_d),
        normal_force_n=MappingProxyType(normal_d),
        torque_nm=MappingProxyType(torque_d),
        hookload_n=MappingProxyType({m: float(t[0]) for m, t in tension_d.items()}),
        surface_torque_nm=surface_torque,
        surface_torque_mode=st_mode,
        buckling=buckling,
        wob_n=wob,
        bit_torque_nm=tob,
    )


@dataclass(frozen=True, eq=False)
class BroomstickResult(Result):
    """Hookload against bit depth per friction factor and mode (a broomstick chart).

    Attributes
    ----------
    bit_depth_m : ndarray, shape (d,)
        Bit depth of each grid [m], in the order given.
    friction_factors : ndarray, shape (k,)
        The friction factors swept [-].
    cased_factor_fixed : float or None
        Friction factor held inside casing; ``None`` when the swept factor applies everywhere.
    hookload_n : Mapping[str, ndarray (k, d)]
        Hookload per mode [N]: ``hookload_n[mode][j, i]`` for factor ``j`` and depth ``i``.
    surface_torque_nm : Mapping[str, ndarray (k, d)]
        Surface torque of the rotating modes among those computed [N·m].
    """

    bit_depth_m: np.ndarray
    friction_factors: np.ndarray
    cased_factor_fixed: float | None
    hookload_n: Mapping[str, np.ndarray]
    surface_torque_nm: Mapping[str, np.ndarray]

    @property
    def modes(self) -> tuple[str, ...]:
        """The modes computed."""
        return tuple(self.hookload_n)

    def to_json(self) -> dict:
        """Plain-JSON dict: hookloads as ``[factor][depth]`` nested lists."""
        return {
            "bit_depth_m": self.bit_depth_m.tolist(),
            "friction_factors": self.friction_factors.tolist(),
            "cased_factor_fixed": self.cased_factor_fixed,
            "hookload_n": {m: v.tolist() for m, v in self.hookload_n.items()},
            "surface_torque_nm": {m: v.tolist() for m, v in self.surface_torque_nm.items()},
        }

    def to_dataframe(self):
        """One row per (mode, friction factor, bit depth): ``mode, friction_factor,
        bit_depth_m, hookload_n, surface_torque_nm`` (NaN torque for non-rotating modes).

        Returns
        -------
        pandas.DataFrame
        """
        import pandas as pd

        from drillwave.results import long_frame

        frames = []
        for mode, hookload in self.hookload_n.items():
            torque = self.surface_torque_nm.get(mode)
            frame = long_frame(
                {"friction_factor": self.friction_factors, "bit_depth_m": self.bit_depth_m},
                {
                    "hookload_n": hookload,
                    "surface_torque_nm": np.full(np.shape(hookload), np.nan)
                    if torque is None
                    else torque,
                },
            )
            frames.append(frame.assign(mode=mode))
        columns = ["mode", "friction_factor", "bit_depth_m", "hookload_n", "surface_torque_nm"]
        return pd.concat(frames, ignore_index=True)[columns]

    def summary(self, units: str | None = None) -> str:
        """Depths and factors swept, and the hookload range per mode at the deepest depth.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of depths and forces; None for the case's.

        Returns
        -------
        str
        """
        from drillwave.results import heading
        from drillwave.units import display_units, from_si

        shown = display_units(self.display_units(units))
        length, f = shown["length"], shown["force"]
        depth = from_si(self.bit_depth_m, "length", length)
        factors = ", ".join(f"{x:g}" for x in self.friction_factors)
        cased = (
            ""
            if self.cased_factor_fixed is None
            else f" (cased held at {self.cased_factor_fixed:g})"
        )
        lines = [
            heading(
                self,
                f"broomstick chart, {depth.size} bit depths {depth.min():.0f} to "
                f"{depth.max():.0f} {length}, friction factors {factors}{cased}",
            )
        ]
        deepest = int(np.argmax(self.bit_depth_m))
        for mode, hookload in self.hookload_n.items():
            values = from_si(np.asarray(hookload)[:, deepest], "force", f)
            spread = f"{values.min():10.2f}"
            if f"{values.max():.2f}" != f"{values.min():.2f}":
                spread += f" to {values.max():.2f}"
            lines.append(f"  hookload {mode:20s} {spread} {f} at {depth[deepest]:.0f} {length}")
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """Broomstick chart: hookload (x) against bit depth (y, down) per factor and mode
        (:func:`drillwave.plot.torque_drag.plot_broomstick`).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Display units of hookload and depth (kN, m or klbf, ft); None for the case's
            (:attr:`case_units`). The data stay SI.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.torque_drag import plot_broomstick

        units = self.display_units(units)
        return plot_broomstick(self, ax=ax, units=units)


def friction_sweep(
    grids: Sequence[Grid],
    friction_factors: Sequence[float],
    *,
    mud_density_kg_m3: float,
    modes: Sequence[str] = ("trip_out", "trip_in", "rotating"),
    cased_factor_fixed: float | None = None,
    wob_n: float = 0.0,
    bit_torque_nm: float = 0.0,
) -> BroomstickResult:
    """Hookload (and rotating surface torque) vs bit depth for several friction factors.

    One soft-string sweep (:func:`soft_string`) per grid, all factors and modes at once.

    Parameters
    ----------
    grids : sequence of Grid
        One grid per bit depth.
    friction_factors : sequence of float
        Friction factors to sweep [-], each ``>= 0``.
    mud_density_kg_m3 : float
        Mud density [kg/m³].
    modes : sequence of str
        Subset of :data:`MODES`.
    cased_factor_fixed : float, optional
        Hold this factor inside casing and sweep only the open-hole factor; by default the
        swept factor applies in casing and open hole alike.
    wob_n, bit_torque_nm : float
        On-bottom boundary conditions [N, N·m] (used by the on-bottom modes only).

    Returns
    -------
    BroomstickResult

    Raises
    ------
    InputError
        On an empty grid list or factor list, a negative or non-finite factor
        (``friction_factors[j]``, ``friction.cased``), a bad mud density or mode.
    """
    grids = tuple(grids)
    if not grids:
        raise InputError("at least one grid (bit depth) is needed", parameter="grids")
    factors = np.array(
        [_check_number(f, f"friction_factors[{j}]") for j, f in enumerate(friction_factors)]
    )
    if factors.size == 0:
        raise InputError("at least one friction factor is needed", parameter="friction_factors")
    cased = (
        None if cased_factor_fixed is None else _check_number(cased_factor_fixed, "friction.cased")
    )
    rho = _check_number(mud_density_kg_m3, "fluid.density")
    wob = _check_number(wob_n, "operation.wob")
    tob = _check_number(bit_torque_nm, "operation.bit_torque")
    modes = _check_mode_list(modes)
    rotating = [m for m in modes if m in ROTATING_MODES]

    k, d = factors.size, len(grids)
    hookload = np.empty((len(modes), k, d))
    torque_top = np.empty((len(modes), k, d))
    for i, grid in enumerate(grids):
        in_casing = np.asarray(grid.cased, dtype=bool)
        mu = np.broadcast_to(factors[:, None], (k, grid.n_elements))
        if cased is not None:
            mu = np.where(in_casing[None, :], cased, mu)
        tension, _, torque = soft_string(
            grid.inclination_rad,
            grid.azimuth_rad,
            grid.length_m,
            _buoyed_weight(grid, rho),
            mu,
            0.5 * np.asarray(grid.contact_od_m, dtype=float),
            mode=modes,
            bit_force_n=wob,
            bit_torque_nm=tob,
        )
        hookload[:, :, i] = tension[..., 0]
        torque_top[:, :, i] = torque[..., 0]
    return BroomstickResult(
        bit_depth_m=_readonly([g.bit_depth_m for g in grids]),
        friction_factors=_readonly(factors),
        cased_factor_fixed=cased,
        hookload_n=MappingProxyType({m: _readonly(hookload[j]) for j, m in enumerate(modes)}),
        surface_torque_nm=MappingProxyType(
            {m: _readonly(torque_top[modes.index(m)]) for m in rotating}
        ),
    )
