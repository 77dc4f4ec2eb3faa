"""Batched point-force responses: the Green's function of the string for many source nodes.

The AOT placement map (Shor 2016 §4.5, Fig. 4.4 / 4.23) moves one force source over dozens of
nodes at one frequency. Every source position shares the same end-stiffness sweeps: the dynamic
stiffness of the part of the string above each node and of the part below it. This module
computes those once per frequency and then the response to a unit force at every candidate node
in one pass (a Green's-function matrix ``G[k, j] = U_k / P_j``).

Model (the same line as :mod:`drillwave.frequency.elements` and :func:`~.solve.solve`)
--------------------------------------------------------------------------------------
Element ``e`` joins nodes ``e`` (top) and ``e + 1`` (bottom). Its end forces are
``[f_t, f_b] = [[a, b], [b, a]] [U_t, U_b]`` (forces on the element, positive towards the bit):

- a beam (Shor 2016 eq. 3.54 / 4.1 solved for the end forces): ``a = Z_c coth(γL)``,
  ``b = −Z_c / sinh(γL)``, ``Z_c = k* γ``, ``k* = k (1 + iη)``, γ from
  :func:`~drillwave.frequency.elements.propagation_constant` (viscous damping per length
  included). Written with ``e^{−γL}`` only (``coth = (1 + e^{−2γL}) / (1 − e^{−2γL})``), so it
  never overflows;
- a spring (shock sub, Shor 2016 eq. 3.63 / 4.4): ``a = k_s*``, ``b = −k_s*``, with the element's
  mass and damping lumped half to each of its nodes, as the engine does.

Each node carries a lumped dynamic stiffness ``q = k + iωc − mω²`` (lumped loads and the spring
halves). The internal force is ``F = k* U'`` (tension positive): ``F_top = −(a U_t + b U_b)``,
``F_bot = b U_t + a U_b``.

Sweeps (Möbius recursion of a dynamic stiffness)
-----------------------------------------------
``S_up[j]`` is the dynamic stiffness of everything strictly above node ``j`` (the top boundary,
elements ``0..j−1`` and the loads of nodes ``< j``), ``S_low[j]`` of everything strictly below.
From the top, ``D = S_up[e] + q_e + a_e``, ``r_up[e] = −b_e / D`` (``U_e = r_up[e] U_{e+1}``)
and ``S_up[e+1] = a_e + b_e r_up[e]`` (= ``a − b²/D``, a Möbius map of ``S_up[e]``); the sweep
from the bit is the mirror image. A fixed end starts the sweep with ``r = 0``. A unit force at
node ``j`` gives ``U_j = 1 / (S_up[j] + q_j + S_low[j])`` and the other nodes by the bounded
ratios (``|r| < 1`` wherever the line is damped), so there are no growing exponentials.

Moving a spring with the source
-------------------------------
An AOT sits on a shock sub (Shor 2016 Fig. 4.2). With ``moving_spring`` the element just below
each candidate node is replaced, for that candidate only, by a spring of the given stiffness (its
own mass and damping lumped half to its nodes, as for a spring element). The sweeps stay valid:
the part above the node and the part below the replaced element are unchanged, and the replaced
element enters as one more Möbius step. The line passed in should then carry no spring at the
tool's home position (the caller turns the original shock sub into a beam).

Validity: the stiffness form ``a = Z_c coth(γL)`` is singular when an undamped element is at its
own clamped–clamped resonance (``ωL/c = π``), i.e. for elements longer than half a wavelength;
with joint-length elements this is above ~250 Hz. The engine's projective sweeps have no such
limit; use them for high-frequency spectra.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numba
import numpy as np

from drillwave.errors import InputError
from drillwave.frequency.boundaries import Boundary
from drillwave.frequency.elements import (
    LineParameters,
    as_line_parameters,
    check_frequency,
    damping_array,
    propagation_constant,
)

_WHERE = "<argument>"


@dataclass(frozen=True, eq=False)
class NodeStiffness:
    """Per-node dynamic stiffnesses of the parts above and below each node.

    Attributes
    ----------
    frequency_hz : ndarray (nf,)
        [Hz].
    element_a, element_b : ndarray (n, nf) complex
        End-stiffness coefficients of each element [N/m] (see module docstring).
    node_load : ndarray (n+1, nf) complex
        Lumped dynamic stiffness at each node [N/m] (loads and spring-element halves).
    upper : ndarray (n+1, nf) complex
        ``S_up``: dynamic stiffness of everything above each node [N/m] (``upper[0]`` is the
        top boundary's; undefined (0) for a fixed top).
    lower : ndarray (n+1, nf) complex
        ``S_low``: dynamic stiffness of everything below each node [N/m] (``lower[n]`` the
        bit boundary's; 0 for a fixed bit).
    ratio_up : ndarray (n, nf) complex
        ``U_e / U_{e+1}`` for a load below node ``e + 1``.
    ratio_down : ndarray (n, nf) complex
        ``U_{e+1} / U_e`` for a load above node ``e``.
    top_fixed, bit_fixed : bool
        Whether the ends are clamped.
    element_kappa_half : ndarray (n, nf) complex
        Half of each element's own ``L (iωc − ω² ρA)`` [N/m]: what an element contributes to
        each of its nodes when it is turned into a (massless) spring.
    """

    frequency_hz: np.ndarray
    element_a: np.ndarray
    element_b: np.ndarray
    node_load: np.ndarray
    upper: np.ndarray
    lower: np.ndarray
    ratio_up: np.ndarray
    ratio_down: np.ndarray
    top_fixed: bool
    bit_fixed: bool
    element_kappa_half: np.ndarray

    def driving_point_stiffness(self, node: int) -> np.ndarray:
        """``S_up + q + S_low`` at ``node`` [N/m], shape (nf,) (``P / U`` of a force there)."""
        return self.upper[node] + self.node_load[node] + self.lower[node]


@numba.njit(cache=True)
def _sweep_down(a, b, q, ktop, top_fixed):  # pragma: no cover - compiled
    n, nf = a.shape
    sup = np.zeros((n + 1, nf), dtype=np.complex128)
    rup = np.zeros((n, nf), dtype=np.complex128)
    for f in range(nf):
        sup[0, f] = 0.0 if top_fixed else ktop[f]
    for e in range(n):
        for f in range(nf):
            if e == 0 and top_fixed:
                rup[0, f] = 0.0
                sup[1, f] = a[0, f]
            else:
                r = -b[e, f] / (sup[e, f] + q[e, f] + a[e, f])
                rup[e, f] = r
                sup[e + 1, f] = a[e, f] + b[e, f] * r
    return sup, rup


@numba.njit(cache=True)
def _sweep_up(a, b, q, kbit, bit_fixed):  # pragma: no cover - compiled
    n, nf = a.shape
    slow = np.zeros((n + 1, nf), dtype=np.complex128)
    rlow = np.zeros((n, nf), dtype=np.complex128)
    for f in range(nf):
        slow[n, f] = 0.0 if bit_fixed else kbit[f]
    for e in range(n - 1, -1, -1):
        for f in range(nf):
            if e == n - 1 and bit_fixed:
                rlow[e, f] = 0.0
                slow[e, f] = a[e, f]
            else:
                r = -b[e, f] / (slow[e + 1, f] + q[e + 1, f] + a[e, f])
                rlow[e, f] = r
                slow[e, f] = a[e, f] + b[e, f] * r
    return slow, rlow


@numba.njit(cache=True)
def _unit_fields(sup, slow, rup, rlow, q, nodes, bit_fixed, ks, kh, use_spring):
    # pragma: no cover - compiled
    n = rup.shape[0]
    nf = rup.shape[1]
    m = nodes.size
    u = np.zeros((n + 1, m, nf), dtype=np.complex128)
    for c in range(m):
        j = nodes[c]
        for f in range(nf):
            r = 0.0 + 0.0j
            if use_spring:
                if j + 1 == n and bit_fixed:
                    s_low = ks[f]
                    r = 0.0 + 0.0j
                else:
                    r = ks[f] / (slow[j + 1, f] + q[j + 1, f] + kh[j, f] + ks[f])
                    s_low = ks[f] - ks[f] * r
                d = sup[j, f] + q[j, f] + kh[j, f] + s_low
            else:
                d = sup[j, f] + q[j, f] + slow[j, f]
            uj = 1.0 / d
            u[j, c, f] = uj
            v = uj
            for k in range(j - 1, -1, -1):
                v = rup[k, f] * v
                u[k, c, f] = v
            v = uj
            start = j
            if use_spring:
                v = r * uj
                u[j + 1, c, f] = v
                start = j + 1
            for k in range(start, n):
                v = rlow[k, f] * v
                u[k + 1, c, f] = v
    return u


def _check_boundary(b, name: str) -> Boundary:
    if not isinstance(b, Boundary):
        raise InputError(
            f"{name} must be a Boundary (Boundary.fixed(), .free(), .spring_mass_damper(...))",
            file=_WHERE,
            where=name,
        )
    return b


def _boundary_stiffness(b: Boundary, omega: np.ndarray) -> tuple[np.ndarray, bool]:
    if b.kind == "fixed":
        return np.zeros(omega.shape, dtype=complex), True
    if b.kind == "free":
        return np.zeros(omega.shape, dtype=complex), False
    return np.asarray(b.dynamic_stiffness(omega), dtype=complex), False


def element_end_stiffness(p: LineParameters, omega: np.ndarray, damping: np.ndarray):
    """End-stiffness coefficients ``a, b`` (n, nf) and half-element lumps (n, nf) [N/m].

    Beam: ``a = Z_c coth γL``, ``b = −Z_c csch γL`` (Shor 2016 eq. 4.1 solved for the end
    forces); spring: ``a = −b = k_s (1 + iη)`` with half of ``L (iωc − ω²ρA)`` at each node.
    """
    nf = omega.size
    gamma, zc = propagation_constant(p, omega, damping)
    gl = gamma * p.length_m[:, None]
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        e1 = np.exp(-gl)
        one_minus = -np.expm1(-2.0 * gl)
        a = zc * (1.0 + e1 * e1) / one_minus
        b = -zc * 2.0 * e1 / one_minus
    half = (
        0.5
        * p.length_m[:, None]
        * (1j * omega[None, :] * damping - omega[None, :] ** 2 * p.inertia_per_length[:, None])
    )
    spring = p.is_spring
    if np.any(spring):
        ks = (p.spring * (1.0 + 1j * p.loss_factor))[spring, None]
        a[spring] = np.broadcast_to(ks, (int(spring.sum()), nf))
        b[spring] = -np.broadcast_to(ks, (int(spring.sum()), nf))
    return a, b, half


def node_stiffness(
    params,
    frequency_hz,
    *,
    motion: str = "axial",
    top: Boundary,
    bit: Boundary,
    loads: Sequence = (),
    damping_per_length=0.0,
) -> NodeStiffness:
    """Upper and lower dynamic stiffness at every node, by the Möbius recursion.

    Parameters
    ----------
    params : LineParameters or Grid
    frequency_hz : array_like (nf,)
        [Hz], > 0.
    motion : {'axial', 'torsional'}
    top, bit : Boundary
    loads : sequence of LumpedLoad
    damping_per_length : float or array broadcastable to (n, nf)
        [N·s/m²] or [N·m·s/m].

    Returns
    -------
    NodeStiffness
    """
    from drillwave.frequency.solve import load_kappa

    p = as_line_parameters(params, motion)
    f = check_frequency(frequency_hz)
    omega = 2 * np.pi * f
    n, nf = p.n_elements, f.size
    c = np.ascontiguousarray(damping_array(damping_per_length, n, nf))
    a, b, half = element_end_stiffness(p, omega, c)
    q = load_kappa(tuple(loads), n, omega, np.ones(nf))
    spring = np.flatnonzero(p.is_spring)
    if spring.size:
        np.add.at(q, spring, half[spring])
        np.add.at(q, spring + 1, half[spring])
    ktop, top_fixed = _boundary_stiffness(_check_boundary(top, "top"), omega)
    kbit, bit_fixed = _boundary_stiffness(_check_boundary(bit, "bit"), omega)
    a = np.ascontiguousarray(a)
    b = np.ascontiguousarray(b)
    sup, rup = _sweep_down(a, b, q, ktop, top_fixed)
    slow, rlow = _sweep_up(a, b, q, kbit, bit_fixed)
    return NodeStiffness(f, a, b, q, sup, slow, rup, rlow, top_fixed, bit_fixed, half)


@dataclass(frozen=True, eq=False)
class GreensFunction:
    """Response to a unit force at each of ``m`` source nodes, at ``nf`` frequencies.

    Attributes
    ----------
    frequency_hz : ndarray (nf,)
        [Hz].
    node_md_m : ndarray (n+1,)
        [m].
    source_nodes : ndarray of int (m,)
        The nodes of the unit forces (positive towards the bit).
    displacement : ndarray (n+1, m, nf) complex
        ``U_k / P_j`` [m/N] (or [rad/(N·m)]).
    element_force_top, element_force_bottom : ndarray (n, m, nf) complex
        Internal force at the top and bottom end of each element per unit force [N/N].
    force : ndarray (n+1, m, nf) complex
        Internal force just below each node (at node n: in the bit attachment) per unit force,
        the :class:`~drillwave.frequency.solve.Response` convention.
    spring_moved : bool
        Whether the element below each source node was replaced by ``moving_spring``.
    """

    frequency_hz: np.ndarray
    node_md_m: np.ndarray
    source_nodes: np.ndarray
    displacement: np.ndarray
    element_force_top: np.ndarray
    element_force_bottom: np.ndarray
    force: np.ndarray
    spring_moved: bool

    def element_force_amplitude(self) -> np.ndarray:
        """Mean of ``|F|`` at the two ends of each element per unit force, (n, m, nf)."""
        return 0.5 * (np.abs(self.element_force_top) + np.abs(self.element_force_bottom))

    def response(self, column: int, amplitude=1.0, motion: str = "axial"):
        """The :class:`~drillwave.frequency.solve.Response` of source ``column`` × amplitude."""
        from drillwave.frequency.solve import Response

        amp = np.asarray(amplitude, dtype=complex)
        return Response(
            self.frequency_hz,
            self.node_md_m,
            self.displacement[:, column, :] * amp,
            self.force[:, column, :] * amp,
            motion,
        )


def greens_function(
    params,
    frequency_hz,
    source_nodes,
    *,
    motion: str = "axial",
    top: Boundary,
    bit: Boundary,
    loads: Sequence = (),
    damping_per_length=0.0,
    moving_spring: float | None = None,
    moving_spring_loss_factor: float = 0.0,
    stiffness: NodeStiffness | None = None,
) -> GreensFunction:
    """Unit-force responses at every node for a unit force at each of ``source_nodes``.

    One pair of sweeps per frequency (:func:`node_stiffness`) serves every source node; the
    fields follow by bounded ratios. Agrees with :func:`~drillwave.frequency.solve.solve`
    for each single source (tests).

    Parameters
    ----------
    params, frequency_hz, motion, top, bit, loads, damping_per_length
        As for :func:`~drillwave.frequency.solve.solve`.
    source_nodes : sequence of int (m,)
        Nodes of the unit forces; not a clamped end. With ``moving_spring``: in ``0..n−1``.
    moving_spring : float, optional
        Stiffness [N/m] of a spring that moves with the source: for each source node ``j`` the
        element ``j`` just below it is replaced by this spring (module docstring).
    moving_spring_loss_factor : float
        η of the moving spring [-].
    stiffness : NodeStiffness, optional
        Precomputed sweeps of the same line and inputs (saves the sweeps).

    Returns
    -------
    GreensFunction
    """
    p = as_line_parameters(params, motion)
    n = p.n_elements
    ns = stiffness or node_stiffness(
        p,
        frequency_hz,
        motion=motion,
        top=top,
        bit=bit,
        loads=loads,
        damping_per_length=damping_per_length,
    )
    nodes = np.asarray(source_nodes)
    if nodes.ndim != 1 or nodes.size == 0 or not np.issubdtype(nodes.dtype, np.integer):
        raise InputError(
            "source_nodes must be a non-empty 1-D sequence of node indices",
            file=_WHERE,
            where="source_nodes",
        )
    use_spring = moving_spring is not None
    hi = n - 1 if use_spring else n
    lo = 0
    if np.any(nodes < lo) or np.any(nodes > hi):
        raise InputError(
            f"source nodes must lie in {lo}..{hi}"
            + (" (a moving spring needs an element below the node)" if use_spring else ""),
            file=_WHERE,
            where="source_nodes",
        )
    if (ns.top_fixed and np.any(nodes == 0)) or (ns.bit_fixed and np.any(nodes == n)):
        raise InputError(
            "a force source on a clamped end does nothing; move it inside the string",
            file=_WHERE,
            where="source_nodes",
        )
    nf = ns.frequency_hz.size
    if use_spring:
        k = float(moving_spring)
        if not np.isfinite(k) or k <= 0:
            raise InputError("moving_spring must be > 0 [N/m]", file=_WHERE, where="moving_spring")
        ks = np.full(nf, k * (1.0 + 1j * float(moving_spring_loss_factor)), dtype=complex)
        kh = ns.element_kappa_half
    else:
        ks = np.zeros(nf, dtype=complex)
        kh = np.zeros((n, nf), dtype=complex)
    nodes = np.ascontiguousarray(nodes.astype(np.int64))
    u = _unit_fields(
        ns.upper,
        ns.lower,
        ns.ratio_up,
        ns.ratio_down,
        ns.node_load,
        nodes,
        ns.bit_fixed,
        ks,
        np.ascontiguousarray(kh),
        use_spring,
    )
    a = ns.element_a[:, None, :]
    b = ns.element_b[:, None, :]
    ftop = -(a * u[:-1] + b * u[1:])
    fbot = b * u[:-1] + a * u[1:]
    m = nodes.size
    cols = np.arange(m)
    q_bit = np.broadcast_to(ns.node_load[n], (m, nf)).copy()
    if use_spring:
        spring_force = ks[None, :] * (u[nodes + 1, cols] - u[nodes, cols])
        ftop[nodes, cols] = spring_force
        fbot[nodes, cols] = spring_force
        at_bit = nodes + 1 == n
        q_bit[at_bit] += kh[n - 1]
    force = np.empty((n + 1, m, nf), dtype=complex)
    force[:n] = ftop
    force[n] = fbot[n - 1] + q_bit * u[n] - (nodes == n)[:, None]
    md = getattr(params, "node_md_m", None)
    node_md = np.asarray(md, dtype=float) if md is not None else p.node_md_m
    return GreensFunction(ns.frequency_hz, node_md, nodes, u, ftop, fbot, force, use_spring)
