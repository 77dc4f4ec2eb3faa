"""Stable frequency-domain solution of the axial/torsional drillstring chain.

API
---
``Source(node, amplitude, kind="force")``
    Harmonic source at a node (force or imposed displacement).
``LumpedLoad(node, mass=0.0, stiffness=0.0, damping=0.0)``
    Lumped mass/inertia and spring/damper to ground at a node: ``K_L = k + iωc − mω²``.
``Response``
    Nodal ``displacement`` and ``force`` (n+1, nf); ``velocity``, ``acceleration``,
    ``to_json()``, ``plot()``.
``solve(params, frequency_hz, *, motion="axial", top, bit, sources=(), loads=(),
damping_per_length=0.0) -> Response``
``driving_point_mobility(params, frequency_hz, node, *, motion, top, bit, loads=(),
damping_per_length=0.0) -> ndarray``  ``V/P`` [m/(N·s)] or [rad/(N·m·s)]
``transfer_mobility(params, frequency_hz, node_response, node_force, *, motion, top, bit,
loads=(), damping_per_length=0.0) -> ndarray``
``end_dynamic_stiffness(params, frequency_hz, *, motion, top, loads=(), damping_per_length=0.0,
at="bit", bit=None) -> ndarray``  the bit impedance ``z_bit`` (Shor 2016 eq. 4.16–4.19)
``node_dynamic_stiffness(params, frequency_hz, *, motion, top, bit, loads=(),
damping_per_length=0.0) -> NodeStiffness``
    Both sweeps at every node: the dynamic stiffness of the part above and of the part below
    each node, and the bounded per-element ratios that carry a nodal state to the other nodes
    (what a batch of point sources needs, e.g. :mod:`drillwave.frequency.greens`).
``natural_frequencies``, ``peak_frequencies``, ``mode_shapes``
    Re-exported from :mod:`drillwave.frequency.modes`.

Conventions
-----------
Nodes ``0..n`` from the surface to the bit; ``x`` (MD) increases downhole. ``U`` is displacement
[m] (axial, positive downhole) or twist [rad]; ``F`` the internal force [N] (tension positive) or
torque [N·m], ``F = k U'``. Time convention ``exp(+iωt)``.

*Force source sign.* ``Source.amplitude`` ``P`` is the external force applied to the node,
positive towards the bit (increasing MD) — or the external torque, positive in the sense of
positive twist. Displacement is continuous across the node and the internal force jumps:
``F_above − F_below = P − K_L U`` (node equilibrium, ``K_L`` the node's lumped load). This is
Shor (2016) eq. 3.36, ``F_lower = F_upper − F_e`` (§4.4.3: "a jump discontinuity is introduced in
the force, with magnitude equal to the force exerted at the node"); in the 3 × 3 form of eq. 3.83
it is ``F_external = −P`` (see :func:`drillwave.frequency.elements.augmented_transfer_matrix`).
Mobilities are ``V / P`` with the same ``P``, so a passive string has ``Re ≥ 0``.

*Displacement source.* ``kind="displacement"`` imposes ``U_node = amplitude`` (the node is driven
kinematically, e.g. a bit-bounce displacement at the bit); the constraint force it needs is the
jump ``F_above − F_below`` there.

Method
------
Shor (2016) §3.2.3 multiplies the element matrices over the string (eq. 3.73), which overflows or
loses all precision for long damped strings at high frequency. Here the state direction
(equivalently the dynamic stiffness ``F/U``, a Möbius transform per element) is propagated from
each boundary inwards with bounded matrices (:mod:`drillwave.frequency.elements`): a downward
sweep for the part above each node and an upward sweep for the part below. At a source node the
continuity and jump conditions give the two amplitudes; nodal values elsewhere follow by bounded
per-element ratios from the source node. Several sources superpose (imposed displacements by
solving for their constraint forces). All of it is vectorised over frequency.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from drillwave.attachments import Attachment
from drillwave.errors import InputError, format_value
from drillwave.frequency.elements import (
    LineParameters,
    ScaledChain,
    add_lower_field,
    add_upper_field,
    as_line_parameters,
    check_frequency,
    log_ratio_down,
    log_ratio_up,
    scaled_chain,
    sweep_down,
    sweep_up,
)
from drillwave.limits import MAX_ELEMENT_FREQUENCIES, check_size
from drillwave.model.sources import SOURCE_KINDS, Source  # noqa: F401  (engine input)
from drillwave.results import Result


@dataclass(frozen=True)
class LumpedLoad:
    """A lumped mass/inertia and a spring/damper to ground at a node.

    Its dynamic stiffness ``K_L = k + iωc − mω²`` enters the node equilibrium
    ``F_below = F_above + K_L U − P`` (Shor 2016 eq. 3.60, 3.68).

    Attributes
    ----------
    node : int
    mass : float
        [kg] or [kg·m²].
    stiffness : float
        [N/m] or [N·m/rad].
    damping : float
        [N·s/m] or [N·m·s/rad].
    """

    node: int
    mass: float = 0.0
    stiffness: float = 0.0
    damping: float = 0.0


@dataclass(frozen=True, eq=False)
class Response(Result):
    """Steady harmonic response at every node.

    Attributes
    ----------
    frequency_hz : ndarray (nf,)
        [Hz].
    node_md_m : ndarray (n+1,)
        MD of the nodes [m].
    displacement : ndarray (n+1, nf) complex
        Displacement [m] or twist [rad] per unit of the sources as given.
    force : ndarray (n+1, nf) complex
        Internal force [N] (tension positive) or torque [N·m] just below each node (at node n:
        the force in the bit attachment, ``−K_bit U``).
    motion : str
        ``"axial"`` or ``"torsional"``.
    force_above : ndarray (n+1, nf) complex or None
        Internal force just above each node (at node 0: the force in the top attachment).
    """

    frequency_hz: np.ndarray
    node_md_m: np.ndarray
    displacement: np.ndarray
    force: np.ndarray
    motion: str
    force_above: np.ndarray | None = None

    @property
    def omega(self) -> np.ndarray:
        """Angular frequency [rad/s]."""
        return 2 * np.pi * self.frequency_hz

    @property
    def velocity(self) -> np.ndarray:
        """``iω U`` [m/s] or [rad/s]."""
        return 1j * self.omega * self.displacement

    @property
    def acceleration(self) -> np.ndarray:
        """``−ω² U`` [m/s²] or [rad/s²] (Shor 2016 eq. 4.10 with the erratum's sign)."""
        return -(self.omega**2) * self.displacement

    def to_json(self) -> dict:
        """Plain-list dict: amplitudes and phases [deg] of U and F, (n+1) × nf nested lists."""
        if self.motion == "axial":
            du, fu = ("displacement", "m"), ("force", "n")
        else:
            du, fu = ("twist", "rad"), ("torque", "nm")
        return {
            "motion": self.motion,
            "frequency_hz": self.frequency_hz.tolist(),
            "md_m": self.node_md_m.tolist(),
            f"{du[0]}_amplitude_{du[1]}": np.abs(self.displacement).tolist(),
            f"{du[0]}_phase_deg": np.degrees(np.angle(self.displacement)).tolist(),
            f"{fu[0]}_amplitude_{fu[1]}": np.abs(self.force).tolist(),
            f"{fu[0]}_phase_deg": np.degrees(np.angle(self.force)).tolist(),
        }

    def to_dataframe(self):
        """One row per (node, frequency): ``md_m, frequency_hz`` and the amplitudes and phases
        named as in :meth:`to_json` (``displacement_amplitude_m`` ... or ``twist_...``).

        Returns
        -------
        pandas.DataFrame
        """
        from drillwave.results import long_frame

        if self.motion == "axial":
            du, fu = ("displacement", "m"), ("force", "n")
        else:
            du, fu = ("twist", "rad"), ("torque", "nm")
        return long_frame(
            {"md_m": self.node_md_m, "frequency_hz": self.frequency_hz},
            {
                f"{du[0]}_amplitude_{du[1]}": np.abs(self.displacement),
                f"{du[0]}_phase_deg": np.degrees(np.angle(self.displacement)),
                f"{fu[0]}_amplitude_{fu[1]}": np.abs(self.force),
                f"{fu[0]}_phase_deg": np.degrees(np.angle(self.force)),
            },
            {"motion": self.motion},
        )

    def summary(self, units: str | None = None) -> str:
        """Size of the response and its largest amplitudes.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of MD; None for :attr:`case_units` (amplitudes are per unit source,
            in SI).

        Returns
        -------
        str
        """
        from drillwave.results import heading, length_unit
        from drillwave.units import from_si

        lu = length_unit(self.display_units(units))
        u = np.abs(self.displacement)
        node, k = np.unravel_index(int(np.argmax(u)), u.shape)
        what, unit = ("displacement", "m") if self.motion == "axial" else ("twist", "rad")
        md = from_si(float(self.node_md_m[node]), "length", lu)
        return heading(
            self,
            f"{self.motion} response at {self.node_md_m.size} nodes × {self.frequency_hz.size} "
            f"frequencies; largest {what} amplitude {u[node, k]:.4g} {unit} at MD {md:.1f} "
            f"{lu}, {self.frequency_hz[k]:g} Hz",
        )

    def plot(
        self,
        ax=None,
        units: str | None = None,
        quantity: str = "displacement",
        frequency_index=None,
    ):
        """Amplitude along MD, one curve per frequency
        (:func:`drillwave.plot.frequency.plot_response`).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Display units (MD in m or ft, force in kN or klbf); None for the case's
            (:attr:`case_units`). The data stay SI.
        quantity : {'displacement', 'force'}, optional
            Which amplitude to draw; default ``'displacement'``.
        frequency_index : int, sequence of int or None, optional
            Frequencies to draw; default all when there are at most 8, else 8 spread evenly.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.frequency import plot_response

        units = self.display_units(units)
        return plot_response(
            self, ax=ax, units=units, quantity=quantity, frequency_index=frequency_index
        )


# --------------------------------------------------------------------------------------------
# Chain preparation and sweeps
# --------------------------------------------------------------------------------------------


def _check_boundary(b, name: str) -> Attachment:
    if not isinstance(b, Attachment):
        raise InputError(
            f"{name} must be an Attachment (Attachment.fixed(), .free(), "
            ".spring_mass_damper(...), .impedance(...))",
            parameter=name,
        )
    return b


def _check_node(node, n: int, where: str) -> int:
    if isinstance(node, bool) or not isinstance(node, int | np.integer) or not 0 <= node <= n:
        raise InputError(
            f"node {node!r} must be an integer in 0..{n} (0 = surface, {n} = bit)",
            parameter=where,
        )
    return int(node)


def load_kappa(
    loads: Sequence, n: int, omega: np.ndarray, kref: np.ndarray, damped: bool = True
) -> np.ndarray:
    """Scaled lumped dynamic stiffness ``(k + iωc − mω²)/K_ref`` per node, (n+1, nf).

    Parameters
    ----------
    loads : sequence of LumpedLoad
        Loads at nodes ``0..n`` (several at one node add); mass, stiffness and damping finite
        and ≥ 0.
    n : int
        Number of elements.
    omega : ndarray, shape (nf,)
        Angular frequencies [rad/s].
    kref : ndarray, shape (nf,)
        Reference stiffness ``K_ref`` [N/m] or [N·m/rad].
    damped : bool
        Keep the ``iωc`` terms; False drops them (undamped chain).
    """
    kappa = np.zeros((n + 1, omega.size), dtype=complex)
    for i, load in enumerate(loads):
        where = f"loads[{i}]"
        if not all(hasattr(load, a) for a in ("node", "mass", "stiffness", "damping")):
            raise InputError("loads must be LumpedLoad objects", parameter=where)
        node = _check_node(load.node, n, where + ".node")
        vals = []
        for attr in ("mass", "stiffness", "damping"):
            v = getattr(load, attr)
            if (
                not isinstance(v, int | float | np.floating | np.integer)
                or not math.isfinite(v)
                or v < 0
            ):
                raise InputError(
                    f"{attr} must be a finite number >= 0 (got {format_value(v)})",
                    parameter=f"{where}.{attr}",
                )
            vals.append(float(v))
        m, k, c = vals
        kl = k - m * omega**2 + (1j * omega * c if damped else 0.0)
        kappa[node] += kl / kref
    return kappa


@dataclass(frozen=True, eq=False)
class _Chain:
    """Scaled chain, node loads and both sweeps at a set of frequencies (internal)."""

    params: LineParameters
    frequency_hz: np.ndarray
    sc: ScaledChain
    kappa: np.ndarray  # (n+1, nf) scaled node dynamic stiffness (loads + spring lumps)
    down: tuple | None  # (tu, tf, nu)
    up: tuple | None  # (bu, bf, nu)

    @property
    def n(self) -> int:
        return self.params.n_elements

    @property
    def kref(self) -> np.ndarray:
        return self.sc.kref

    def determinant(self, j: int) -> np.ndarray:
        """``D = t_F b_U − t_U b_F`` at node ``j`` (scaled Wronskian), shape (nf,)."""
        tu, tf, _ = self.down
        bu, bf, _ = self.up
        return tf[j] * bu[j] - tu[j] * bf[j]

    def add_force_field(self, j: int, amplitude: np.ndarray, u: np.ndarray, f: np.ndarray) -> None:
        """Add the response to an external force ``amplitude`` (nf,) at node ``j`` to the
        displacement ``u`` and force-below ``f`` arrays (n+1, nf), in place."""
        tu, tf, nut = self.down
        bu, bf, nub = self.up
        scale = amplitude / (self.kref * self.determinant(j))
        lam_t = np.ascontiguousarray(bu[j] * scale)
        lam_b = np.ascontiguousarray(tu[j] * scale)
        kref = np.ascontiguousarray(self.kref)
        add_upper_field(self.sc.eneg, self.sc.index, nut, tu, tf, lam_t, j, kref, u, f)
        add_lower_field(self.sc.eneg, self.sc.index, nub, bu, bf, lam_b, j, kref, u, f)

    def transfer_receptance(self, i: int, j: int) -> np.ndarray:
        """``U_i`` for a unit external force at node ``j`` [m/N], shape (nf,)."""
        tu, tf, nut = self.down
        bu, bf, nub = self.up
        dj = self.determinant(j)
        if i <= j:
            lam = bu[j] / dj * np.exp(log_ratio_down(self.sc.g, self.sc.index, nut, i, j))
            return lam * tu[i] / self.kref
        lam = tu[j] / dj * np.exp(log_ratio_up(self.sc.g, self.sc.index, nub, j, i))
        return lam * bu[i] / self.kref


def prepare_chain(
    params,
    frequency_hz,
    *,
    motion: str,
    top: Attachment | None,
    bit: Attachment | None,
    loads: Sequence = (),
    damping_per_length=0.0,
    undamped: bool = False,
    down_to: int | None = None,
    up_to: int = 0,
) -> _Chain:
    """Validate inputs and run the sweeps that have a boundary (internal, shared with modes).

    The downward sweep covers nodes ``0..down_to`` (default all), the upward sweep nodes
    ``up_to..n``; rows outside are not computed. With ``undamped=True`` the lossless real
    chain is built (η = 0, c = 0, lumped and boundary damping dropped), with unscaled real
    matrices.

    Parameters
    ----------
    params : LineParameters or Grid
    frequency_hz : array_like, shape (nf,)
        Frequencies [Hz], > 0.
    motion : {'axial', 'torsional'}
    top, bit : Attachment or None
        End attachments; None skips that end's sweep.
    loads : sequence of LumpedLoad
        Lumped masses, springs and dampers to ground.
    damping_per_length : float or array broadcastable to (n, nf)
        Viscous damping per length [N·s/m²] (axial) or [N·m·s/m] (torsional).
    undamped : bool
        Build the lossless real chain (natural frequencies, mode shapes).
    down_to : int, optional
        Last node of the downward sweep; default ``n``.
    up_to : int
        First node of the upward sweep; default 0.
    """
    p = as_line_parameters(params, motion)
    f = check_frequency(frequency_hz)
    check_size(
        p.n_elements * f.size,
        MAX_ELEMENT_FREQUENCIES,
        what=f"elements x frequencies in one solve ({p.n_elements} elements x {f.size} "
        "frequencies)",
        parameter="frequency_hz",
        hint="use fewer frequencies or longer elements",
    )
    omega = 2 * np.pi * f
    sc = scaled_chain(p, omega, damping_per_length, undamped=undamped)
    kappa = sc.node_kappa + load_kappa(
        tuple(loads), p.n_elements, omega, sc.kref, damped=not undamped
    )
    down = up = None
    if top is not None:
        u0, f0 = _check_boundary(top, "top").state_direction(
            omega, sc.kref, "top", damped=not undamped
        )
        stop = p.n_elements if down_to is None else down_to
        down = sweep_down(sc.m11, sc.m12, sc.m21, sc.m22, sc.index, kappa, u0, f0, stop)
    if bit is not None:
        un, fn = _check_boundary(bit, "bit").state_direction(
            omega, sc.kref, "bit", damped=not undamped
        )
        up = sweep_up(sc.m11, sc.m12, sc.m21, sc.m22, sc.index, kappa, un, fn, up_to)
    return _Chain(p, f, sc, kappa, down, up)


def _node_md(params, p: LineParameters) -> np.ndarray:
    md = getattr(params, "node_md_m", None)
    if md is not None and not isinstance(params, LineParameters):
        return np.asarray(md, dtype=float)
    return p.node_md_m


def _require_finite(arr: np.ndarray, f: np.ndarray, what: str) -> np.ndarray:
    bad = ~np.isfinite(arr)
    if np.any(bad):
        cols = np.flatnonzero(np.any(bad.reshape(-1, f.size), axis=0))
        raise InputError(
            f"the {what} is unbounded at {f[cols[0]]:.6g} Hz (an undamped "
            "resonance or a source/constraint on a clamped node); add damping or "
            "move the frequency",
            parameter="frequency_hz",
        )
    return arr


# --------------------------------------------------------------------------------------------
# Per-node sweep data for batches of point sources
# --------------------------------------------------------------------------------------------


def _stiffness_from_state(u: np.ndarray, f: np.ndarray, kref: np.ndarray) -> np.ndarray:
    """``K_ref f / u`` with ``inf`` where ``u = 0`` (a clamped end: infinitely stiff)."""
    out = np.full(np.broadcast(u, f).shape, np.inf, dtype=complex)
    ok = u != 0
    out[ok] = (np.broadcast_to(kref, u.shape) * f)[ok] / u[ok]
    return out


@dataclass(frozen=True, eq=False)
class NodeStiffness:
    """The two sweeps of the stable chain at every node (Shor 2016 §3.2.3, §4.4.3).

    The downward sweep carries the state direction of the part of the string above each node
    (top boundary, the elements above, the lumped loads of the nodes above and of the node
    itself), the upward sweep that of the part below (bit boundary, the elements below, the
    loads of the nodes below). Directions are normalised, ``max(|U|, |F/K_ref|) = 1`` in the
    l1 sense of each complex component, so they never overflow; the discarded scale factors
    are kept as per-element log ratios that carry a nodal amplitude to the neighbouring node.

    A unit external force at node ``j`` (positive towards the bit) gives the field
    ``w_i = λ_i (upper_u_i, upper_f_i)`` for ``i ≤ j`` and ``w_i = μ_i (lower_u_i, lower_f_i)``
    for ``i ≥ j`` (``U`` and ``F_below / K_ref``), with ``λ_j = lower_u_j / (K_ref D_j)``,
    ``μ_j = upper_u_j / (K_ref D_j)``, ``D_j`` = :meth:`determinant`, and
    ``log(λ_e / λ_{e+1}) = upper_log_ratio[e]``, ``log(μ_{e+1} / μ_e) = lower_log_ratio[e]``.
    Equivalently ``U_j = 1 / (upper_j + node_load_j + lower_j)``.

    Attributes
    ----------
    frequency_hz : ndarray (nf,)
        [Hz].
    kref : ndarray (nf,)
        Reference stiffness ``K_ref`` that scales the forces [N/m] or [N·m/rad].
    node_load : ndarray (n+1, nf) complex
        Lumped dynamic stiffness ``k + iωc − mω²`` at each node [N/m] or [N·m/rad]: the
        lumped loads and the halves of the spring elements' own mass and damping.
    upper_u, upper_f : ndarray (n+1, nf) complex
        Normalised state ``(U, F_below / K_ref)`` of the upper part at each node (the force
        just below the node, node load included, no source). ``upper_u[0] = 0`` for a fixed
        top.
    lower_u, lower_f : ndarray (n+1, nf) complex
        Normalised state ``(U, F_below / K_ref)`` of the lower part at each node (node load
        not included). ``lower_u[n] = 0`` for a fixed bit.
    upper_log_ratio : ndarray (n, nf) complex
        ``log(λ_e / λ_{e+1})`` of the upper solution across element ``e`` (``−γL − log ν``:
        bounded for any element length and frequency).
    lower_log_ratio : ndarray (n, nf) complex
        ``log(μ_{e+1} / μ_e)`` of the lower solution across element ``e``.
    """

    frequency_hz: np.ndarray
    kref: np.ndarray
    node_load: np.ndarray
    upper_u: np.ndarray
    upper_f: np.ndarray
    lower_u: np.ndarray
    lower_f: np.ndarray
    upper_log_ratio: np.ndarray
    lower_log_ratio: np.ndarray

    @property
    def n_elements(self) -> int:
        """Number of elements ``n``."""
        return int(self.upper_log_ratio.shape[0])

    @property
    def upper(self) -> np.ndarray:
        """Dynamic stiffness ``F_above / U`` of everything above each node, node load excluded
        [N/m] or [N·m/rad], (n+1, nf); ``upper[0]`` is the top boundary's (``inf`` if fixed)."""
        return _stiffness_from_state(self.upper_u, self.upper_f, self.kref) - self.node_load

    @property
    def lower(self) -> np.ndarray:
        """Dynamic stiffness ``−F_below / U`` of everything below each node [N/m] or
        [N·m/rad], (n+1, nf); ``lower[n]`` is the bit boundary's (``inf`` if fixed)."""
        return _stiffness_from_state(self.lower_u, -self.lower_f, self.kref)

    def determinant(self, node: int) -> np.ndarray:
        """Scaled Wronskian ``D = upper_f lower_u − upper_u lower_f`` at ``node``, (nf,)."""
        j = _check_node(node, self.n_elements, "node")
        return self.upper_f[j] * self.lower_u[j] - self.upper_u[j] * self.lower_f[j]

    def driving_point_receptance(self, node: int) -> np.ndarray:
        """``U / P`` of a force at ``node`` [m/N] or [rad/(N·m)], (nf,) (0 at a clamped end)."""
        j = _check_node(node, self.n_elements, "node")
        with np.errstate(divide="ignore", invalid="ignore"):
            out = self.upper_u[j] * self.lower_u[j] / (self.kref * self.determinant(j))
        return _require_finite(out, self.frequency_hz, "driving-point receptance")

    def driving_point_stiffness(self, node: int) -> np.ndarray:
        """``P / U = upper + node_load + lower`` at ``node`` [N/m] or [N·m/rad], (nf,)
        (``inf`` at a clamped end)."""
        j = _check_node(node, self.n_elements, "node")
        return _stiffness_from_state(
            self.upper_u[j] * self.lower_u[j], self.determinant(j), self.kref
        )


def node_dynamic_stiffness(
    params,
    frequency_hz,
    *,
    motion: str,
    top: Attachment,
    bit: Attachment,
    loads: Sequence[LumpedLoad] = (),
    damping_per_length=0.0,
) -> NodeStiffness:
    """Both stable sweeps at every node: stiffness above and below, and the bounded ratios.

    The same sweeps as :func:`solve` (Möbius maps of the scaled state direction, element by
    element, from each boundary; see the module's Method), kept at every node so that the
    response to a point force at any node, or at many nodes at once, follows without another
    sweep (:mod:`drillwave.frequency.greens`).

    Parameters
    ----------
    params : LineParameters or Grid
    frequency_hz : array_like (nf,)
        [Hz], > 0.
    motion : {'axial', 'torsional'}
    top, bit : Attachment
    loads : sequence of LumpedLoad
    damping_per_length : float or array broadcastable to (n, nf)
        [N·s/m²] or [N·m·s/m].

    Returns
    -------
    NodeStiffness
    """
    chain = prepare_chain(
        params,
        frequency_hz,
        motion=motion,
        top=top,
        bit=bit,
        loads=loads,
        damping_per_length=damping_per_length,
    )
    tu, tf, nut = chain.down
    bu, bf, nub = chain.up
    g = chain.sc.g[chain.sc.index]
    return NodeStiffness(
        frequency_hz=chain.frequency_hz,
        kref=chain.kref,
        node_load=chain.kref * chain.kappa,
        upper_u=tu,
        upper_f=tf,
        lower_u=bu,
        lower_f=bf,
        upper_log_ratio=-(g + np.log(nut[1:])),
        lower_log_ratio=-(g + np.log(nub[:-1])),
    )


# --------------------------------------------------------------------------------------------
# Public solvers
# --------------------------------------------------------------------------------------------


def solve(
    params,
    frequency_hz,
    *,
    motion: str = "axial",
    top: Attachment,
    bit: Attachment,
    sources: Sequence[Source] = (),
    loads: Sequence[LumpedLoad] = (),
    damping_per_length=0.0,
) -> Response:
    """Steady harmonic response of the string to point sources (Shor 2016 §3.2, §4.4.3).

    Parameters
    ----------
    params : LineParameters or Grid
        The line (a Grid is mapped by :func:`~drillwave.frequency.elements.line_parameters`).
    frequency_hz : array_like (nf,)
        Frequencies [Hz], > 0.
    motion : {'axial', 'torsional'}
    top, bit : Attachment
        Attachments at node 0 and node n.
    sources : sequence of Source
        Harmonic sources (superposed). Without sources the response is zero.
    loads : sequence of LumpedLoad
        Lumped masses, springs and dampers to ground.
    damping_per_length : float or array broadcastable to (n, nf)
        Viscous damping per length [N·s/m²] (axial) or [N·m·s/m] (torsional); adds ``iωc`` to
        the distributed impedance (Shor 2016 eq. 3.52, §4.4.2).

    Returns
    -------
    Response
    """
    p = as_line_parameters(params, motion)
    f = check_frequency(frequency_hz)
    n, nf = p.n_elements, f.size
    force_amp: dict[int, np.ndarray] = {}
    disp_amp: dict[int, np.ndarray] = {}
    for i, s in enumerate(sources):
        where = f"sources[{i}]"
        if not isinstance(s, Source):
            raise InputError("sources must be Source objects", parameter=where)
        node = _check_node(s.node, n, where + ".node")
        try:
            amp = np.broadcast_to(np.asarray(s.amplitude, dtype=complex), (nf,))
        except (ValueError, TypeError):
            raise InputError(
                "amplitude must be a complex number or one per frequency",
                parameter=where + ".amplitude",
            ) from None
        if not np.all(np.isfinite(amp)):
            raise InputError("amplitude must be finite", parameter=where + ".amplitude")
        if s.kind == "force":
            force_amp[node] = force_amp.get(node, 0.0) + amp
        else:
            if node in disp_amp:
                raise InputError(
                    f"two displacement sources at node {node}; give one", parameter=where
                )
            disp_amp[node] = amp
    nodes = set(force_amp) | set(disp_amp)
    # each sweep only needs to reach the farthest source node from its boundary
    chain = prepare_chain(
        p,
        f,
        motion=motion,
        top=top,
        bit=bit,
        loads=loads,
        damping_per_length=damping_per_length,
        down_to=max(nodes, default=0),
        up_to=min(nodes, default=n),
    )
    u = np.zeros((n + 1, nf), dtype=complex)
    fb = np.zeros((n + 1, nf), dtype=complex)
    jump: dict[int, np.ndarray] = {}  # total external force per node
    for j, amp in force_amp.items():
        chain.add_force_field(j, amp, u, fb)
        jump[j] = jump.get(j, 0.0) + amp
    if disp_amp:
        dn = sorted(disp_amp)
        one = np.ones(nf, dtype=complex)
        unit = {}
        for db in dn:
            uu = np.zeros((n + 1, nf), dtype=complex)
            ff = np.zeros((n + 1, nf), dtype=complex)
            chain.add_force_field(db, one, uu, ff)
            unit[db] = (uu, ff)
        g = np.empty((nf, len(dn), len(dn)), dtype=complex)
        rhs = np.empty((nf, len(dn)), dtype=complex)
        for a, da in enumerate(dn):
            rhs[:, a] = disp_amp[da] - u[da]
            for b, db in enumerate(dn):
                g[:, a, b] = unit[db][0][da]
        _require_finite(g, f, "constraint system of the displacement sources")
        try:
            react = np.linalg.solve(g, rhs[..., None])[..., 0]
        except np.linalg.LinAlgError:
            raise InputError(
                "a displacement source sits on a node that cannot move "
                "(clamped by a fixed boundary or another displacement "
                "source)",
                parameter="sources",
            ) from None
        for b, db in enumerate(dn):
            u += unit[db][0] * react[:, b]
            fb += unit[db][1] * react[:, b]
            jump[db] = jump.get(db, 0.0) + react[:, b]
    fa = fb.copy()
    loaded = np.flatnonzero(np.any(chain.kappa != 0, axis=1))
    fa[loaded] -= chain.kref * chain.kappa[loaded] * u[loaded]
    for j, amp in jump.items():
        fa[j] += amp
    _require_finite(u, f, "response")
    _require_finite(fb, f, "response")
    return Response(chain.frequency_hz, _node_md(params, chain.params), u, fb, motion, fa)


def driving_point_mobility(
    params,
    frequency_hz,
    node,
    *,
    motion: str,
    top: Attachment,
    bit: Attachment,
    loads: Sequence[LumpedLoad] = (),
    damping_per_length=0.0,
) -> np.ndarray:
    """Driving-point mobility ``V/P`` at ``node`` [m/(N·s)] or [rad/(N·m·s)], shape (nf,).

    ``U = P / (Z_above + K_L + Z_below)`` with the dynamic stiffnesses of the parts above and
    below the node from the two sweeps; ``V = iωU``. Passive strings give ``Re ≥ 0``.

    Parameters
    ----------
    params : LineParameters or Grid
    frequency_hz : array_like, shape (nf,)
        Frequencies [Hz], > 0.
    motion : {'axial', 'torsional'}
    node : int
        Node of the force and the velocity, 0 (surface) to n (bit).
    top, bit : Attachment
        Attachments at node 0 and node n.
    loads : sequence of LumpedLoad
        Lumped masses, springs and dampers to ground.
    damping_per_length : float or array broadcastable to (n, nf)
        Viscous damping per length [N·s/m²] (axial) or [N·m·s/m] (torsional).
    """
    j = _check_node(node, as_line_parameters(params, motion).n_elements, "node")
    chain = prepare_chain(
        params,
        frequency_hz,
        motion=motion,
        top=top,
        bit=bit,
        loads=loads,
        damping_per_length=damping_per_length,
        down_to=j,
        up_to=j,
    )
    tu, _, _ = chain.down
    bu, _, _ = chain.up
    dj = chain.determinant(j)
    omega = 2 * np.pi * chain.frequency_hz
    with np.errstate(divide="ignore", invalid="ignore"):
        mob = 1j * omega * tu[j] * bu[j] / (chain.kref * dj)
    return _require_finite(mob, chain.frequency_hz, "mobility")


def transfer_mobility(
    params,
    frequency_hz,
    node_response,
    node_force,
    *,
    motion: str,
    top: Attachment,
    bit: Attachment,
    loads: Sequence[LumpedLoad] = (),
    damping_per_length=0.0,
) -> np.ndarray:
    """Transfer mobility ``V(node_response) / P(node_force)``, shape (nf,).

    Reciprocal: ``transfer_mobility(i, j) == transfer_mobility(j, i)``.
    [m/(N·s)] or [rad/(N·m·s)].

    Parameters
    ----------
    params : LineParameters or Grid
    frequency_hz : array_like, shape (nf,)
        Frequencies [Hz], > 0.
    motion : {'axial', 'torsional'}
    node_response : int
        Node whose velocity is taken, 0 to n.
    node_force : int
        Node of the external force (positive towards the bit), 0 to n.
    top, bit : Attachment
        Attachments at node 0 and node n.
    loads : sequence of LumpedLoad
        Lumped masses, springs and dampers to ground.
    damping_per_length : float or array broadcastable to (n, nf)
        Viscous damping per length [N·s/m²] (axial) or [N·m·s/m] (torsional).
    """
    chain = prepare_chain(
        params,
        frequency_hz,
        motion=motion,
        top=top,
        bit=bit,
        loads=loads,
        damping_per_length=damping_per_length,
    )
    i = _check_node(node_response, chain.n, "node_response")
    j = _check_node(node_force, chain.n, "node_force")
    omega = 2 * np.pi * chain.frequency_hz
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        mob = 1j * omega * chain.transfer_receptance(i, j)
    return _require_finite(mob, chain.frequency_hz, "mobility")


def end_dynamic_stiffness(
    params,
    frequency_hz,
    *,
    motion: str,
    top: Attachment | None = None,
    loads: Sequence[LumpedLoad] = (),
    damping_per_length=0.0,
    at: str = "bit",
    bit: Attachment | None = None,
) -> np.ndarray:
    """Dynamic stiffness of the string seen from one end [N/m or N·m/rad], shape (nf,).

    ``at="bit"``: ``z_bit = F_bit / U_bit`` of the string hanging from the ``top`` boundary, with
    the lumped loads at every node including the bit node: what a bit attachment of stiffness
    ``K_bit`` sees (``U_bit = P / (z_bit + K_bit)`` for a force ``P`` at the bit). This is the bit
    impedance of Shor (2016) eq. 4.16–4.18, computed by the stable downward sweep (the Möbius
    form of eq. 4.18 applied element by element) instead of the matrix product; its phase
    ``angle(z_bit)`` is eq. 4.19. A static string clamped at the top gives ``z_bit = k/L > 0``;
    passive strings have ``Im z_bit ≥ 0``.

    ``at="top"``: the stiffness ``−F_top / U_top`` the string presents to the top attachment when
    it stands on the ``bit`` boundary (loads at node 0 included).

    Parameters
    ----------
    params : LineParameters or Grid
    frequency_hz : array_like, shape (nf,)
        Frequencies [Hz], > 0.
    motion : {'axial', 'torsional'}
    top : Attachment, optional
        Top attachment; needed for ``at="bit"``.
    loads : sequence of LumpedLoad
        Lumped masses, springs and dampers to ground.
    damping_per_length : float or array broadcastable to (n, nf)
        Viscous damping per length [N·s/m²] (axial) or [N·m·s/m] (torsional).
    at : {'bit', 'top'}
        The end the string is seen from; default ``'bit'``.
    bit : Attachment, optional
        Bit attachment; needed for ``at="top"``.
    """
    if at == "bit":
        if top is None:
            raise InputError("at='bit' needs the top boundary", parameter="top")
        chain = prepare_chain(
            params,
            frequency_hz,
            motion=motion,
            top=top,
            bit=None,
            loads=loads,
            damping_per_length=damping_per_length,
        )
        tu, tf, _ = chain.down
        with np.errstate(divide="ignore", invalid="ignore"):
            z = tf[-1] / tu[-1] * chain.kref
    elif at == "top":
        if bit is None:
            raise InputError("at='top' needs the bit boundary", parameter="bit")
        chain = prepare_chain(
            params,
            frequency_hz,
            motion=motion,
            top=None,
            bit=bit,
            loads=loads,
            damping_per_length=damping_per_length,
        )
        bu, bf, _ = chain.up
        with np.errstate(divide="ignore", invalid="ignore"):
            z = (-bf[0] / bu[0] + chain.kappa[0]) * chain.kref
    else:
        raise InputError(f"at='{at}' is not one of bit, top", parameter="at")
    return _require_finite(z, chain.frequency_hz, "end dynamic stiffness")


__all__ = [
    "LumpedLoad",
    "NodeStiffness",
    "Response",
    "Source",
    "driving_point_mobility",
    "end_dynamic_stiffness",
    "node_dynamic_stiffness",
    "solve",
    "transfer_mobility",
]
