"""Batched point-force responses: the Green's function of the string for many source nodes.

The AOT placement map (Shor 2016 §4.5, Fig. 4.4 / 4.23) moves one force source over dozens of
nodes at one frequency. Every source position shares the same two sweeps of the stable chain
engine (:func:`drillwave.frequency.solve.node_dynamic_stiffness`): the state direction of the
part of the string above each node and of the part below it, with the bounded per-element
ratios that carry a nodal amplitude to the other nodes. They are computed once, and the
response to a unit force at every candidate node follows in one vectorised pass (a
Green's-function matrix ``G[k, j] = U_k / P_j``). There is no second implementation of the
sweeps here: the engine's projective Möbius sweeps have no element-length or frequency limit
(a beam element at its own clamped–clamped resonance ``ωL/c = kπ`` is an ordinary step).

Field of a unit force at node ``j`` (Shor 2016 §4.4.3, eq. 3.36: displacement continuous,
``F_above − F_below = P``): with the normalised states ``t_i`` (upper) and ``b_i`` (lower) and
``D_j = t_F b_U − t_U b_F`` at ``j``: ``w_i = λ_i t_i`` for ``i ≤ j`` and ``w_i = μ_i b_i`` for
``i ≥ j``, ``λ_j = b_U / (K_ref D_j)``, ``μ_j = t_U / (K_ref D_j)``, and outwards from the source
``λ_i = λ_{i+1} exp(upper_log_ratio[i])``, ``μ_{i+1} = μ_i exp(lower_log_ratio[i])`` — the
engine's bounded per-element ratios, multiplied from the source node out as in
:func:`~drillwave.frequency.solve.solve`.

Moving a spring with the source
-------------------------------
An AOT sits on a shock sub (Shor 2016 Fig. 4.2). With ``moving_spring`` the element just below
each candidate node ``j`` is replaced, for that candidate only, by a massless spring of the given
stiffness, the element's own mass and damping lumped half to each of its nodes (as the engine
does for a spring element, Shor 2016 eq. 3.63, 3.69). The sweeps stay valid: the upper state at
``j`` only gains the half lump at ``j``; the lower state at ``j + 1`` (which does not include the
node's load) is unchanged, and the spring enters as one more step of the upward sweep
(``U_j = U_{j+1} − F/k_s``, ``F`` continuous), with no rescaling across it. The line passed in
should then carry no spring at the tool's home position (the caller turns the original shock sub
into a beam).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numba
import numpy as np

from drillwave.attachments import Attachment
from drillwave.errors import InputError
from drillwave.frequency.elements import as_line_parameters, damping_array
from drillwave.frequency.solve import NodeStiffness, Response, node_dynamic_stiffness

__all__ = ["GreensFunction", "NodeStiffness", "greens_function"]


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
    force_above : ndarray (n+1, m, nf) complex
        Internal force just above each node (at node 0: in the top attachment) per unit force;
        ``force_above[1:] == element_force_bottom``.
    motion : str
        ``axial`` or ``torsional``.
    """

    frequency_hz: np.ndarray
    node_md_m: np.ndarray
    source_nodes: np.ndarray
    displacement: np.ndarray
    element_force_top: np.ndarray
    element_force_bottom: np.ndarray
    force: np.ndarray
    spring_moved: bool
    force_above: np.ndarray
    motion: str = "axial"

    def element_force_amplitude(self) -> np.ndarray:
        """Mean of ``|F|`` at the two ends of each element per unit force, (n, m, nf)."""
        return 0.5 * (np.abs(self.element_force_top) + np.abs(self.element_force_bottom))

    def response(self, column: int, amplitude=1.0) -> Response:
        """The :class:`~drillwave.frequency.solve.Response` of source ``column`` × amplitude.

        Parameters
        ----------
        column : int
            Which source node (index into :attr:`source_nodes`).
        amplitude : complex or array_like, shape (nf,)
            Force amplitude [N] (or torque [N·m]) of the source; default 1.
        """
        amp = np.asarray(amplitude, dtype=complex)
        return Response(
            self.frequency_hz,
            self.node_md_m,
            self.displacement[:, column, :] * amp,
            self.force[:, column, :] * amp,
            self.motion,
            self.force_above[:, column, :] * amp,
        )


def _element_half_lump(p, omega: np.ndarray, damping_per_length) -> np.ndarray:
    """Half of each element's own ``L (iωc − ω² ρA)`` [N/m], (n, nf): what the element lumps to
    each of its nodes when it is a (massless) spring, the engine's rule for spring elements
    (:func:`~drillwave.frequency.elements.scaled_chain`, Shor 2016 eq. 3.69)."""
    c = damping_array(damping_per_length, p.n_elements, omega.size)
    return (
        0.5
        * p.length_m[:, None]
        * (1j * omega[None, :] * c - omega[None, :] ** 2 * p.inertia_per_length[:, None])
    )


@numba.njit(cache=True)
def _unit_fields(
    rup, rlow, tu, tf, bu, bf, nodes, start, lam_up, lam_low, kref
):  # pragma: no cover
    """Fields of the unit forces, ``(U, F_below)`` of shape (n+1, m, nf) (compiled).

    Column ``c``: nodes ``i < nodes[c]`` take ``λ_i t_i`` with ``λ_i = λ_{i+1} rup[i]``
    from ``λ = lam_up[c]`` at the source node; nodes ``i ≥ start[c]`` take ``μ_i b_i`` with
    ``μ_{i+1} = μ_i rlow[i]`` from ``μ = lam_low[c]`` at ``start[c]``. The products run
    outwards from the source (the engine's per-element ratios; values below the float range
    underflow to 0, i.e. below 1e-308 of the source node's amplitude).
    """
    n1, nf = tu.shape
    m = nodes.size
    u = np.zeros((n1, m, nf), dtype=np.complex128)
    fb = np.zeros((n1, m, nf), dtype=np.complex128)
    for c in range(m):
        j = nodes[c]
        s = start[c]
        for f in range(nf):
            v = lam_up[c, f]
            for i in range(j - 1, -1, -1):
                v = v * rup[i, f]
                u[i, c, f] = v * tu[i, f]
                fb[i, c, f] = v * tf[i, f] * kref[f]
            v = lam_low[c, f]
            u[s, c, f] = v * bu[s, f]
            fb[s, c, f] = v * bf[s, f] * kref[f]
            for i in range(s, n1 - 1):
                v = v * rlow[i, f]
                u[i + 1, c, f] = v * bu[i + 1, f]
                fb[i + 1, c, f] = v * bf[i + 1, f] * kref[f]
    return u, fb


def greens_function(
    params,
    frequency_hz,
    source_nodes,
    *,
    motion: str = "axial",
    top: Attachment,
    bit: Attachment,
    loads: Sequence = (),
    damping_per_length=0.0,
    moving_spring: float | None = None,
    moving_spring_loss_factor: float = 0.0,
    stiffness: NodeStiffness | None = None,
) -> GreensFunction:
    """Unit-force responses at every node for a unit force at each of ``source_nodes``.

    One pair of sweeps (:func:`~drillwave.frequency.solve.node_dynamic_stiffness`) serves
    every source node; the fields follow by the engine's bounded per-element ratios (module
    docstring). Agrees with :func:`~drillwave.frequency.solve.solve` for each single source
    (tests).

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
        Precomputed sweeps of the same line and inputs (saves the sweeps); ``frequency_hz``,
        ``top``, ``bit`` and ``loads`` are then not used, ``damping_per_length`` only for the
        moving spring's lumped halves.

    Returns
    -------
    GreensFunction
    """
    p = as_line_parameters(params, motion)
    n = p.n_elements
    if stiffness is None:
        ns = node_dynamic_stiffness(
            p,
            frequency_hz,
            motion=motion,
            top=top,
            bit=bit,
            loads=loads,
            damping_per_length=damping_per_length,
        )
    elif isinstance(stiffness, NodeStiffness) and stiffness.n_elements == n:
        ns = stiffness
    else:
        raise InputError(
            f"stiffness must be the NodeStiffness of this line ({n} elements), from "
            "drillwave.frequency.solve.node_dynamic_stiffness",
            parameter="stiffness",
        )
    nodes = np.asarray(source_nodes)
    if nodes.ndim != 1 or nodes.size == 0 or not np.issubdtype(nodes.dtype, np.integer):
        raise InputError(
            "source_nodes must be a non-empty 1-D sequence of node indices",
            parameter="source_nodes",
        )
    use_spring = moving_spring is not None
    hi = n - 1 if use_spring else n
    if np.any(nodes < 0) or np.any(nodes > hi):
        raise InputError(
            f"source nodes must lie in 0..{hi}"
            + (" (a moving spring needs an element below the node)" if use_spring else ""),
            parameter="source_nodes",
        )
    top_fixed = bool(np.all(ns.upper_u[0] == 0))
    bit_fixed = bool(np.all(ns.lower_u[n] == 0))
    if (top_fixed and np.any(nodes == 0)) or (bit_fixed and np.any(nodes == n)):
        raise InputError(
            "a force source on a clamped end does nothing; move it inside the string",
            parameter="source_nodes",
        )
    nodes = nodes.astype(np.int64)
    m, nf = nodes.size, ns.frequency_hz.size
    cols = np.arange(m)
    kref = ns.kref
    tu, tf, bu, bf = ns.upper_u, ns.upper_f, ns.lower_u, ns.lower_f
    node_load = np.broadcast_to(ns.node_load[:, None, :], (n + 1, m, nf))
    # states at the source node: the upper one, and the lower one seen from just below it
    tu_j, tf_j = tu[nodes], tf[nodes]  # (m, nf)
    if use_spring:
        k = float(moving_spring)
        eta = float(moving_spring_loss_factor)
        if not np.isfinite(k) or k <= 0:
            raise InputError("moving_spring must be > 0 [N/m]", parameter="moving_spring")
        if not np.isfinite(eta) or eta < 0:
            raise InputError(
                "moving_spring_loss_factor must be finite and >= 0",
                parameter="moving_spring_loss_factor",
            )
        omega = 2 * np.pi * ns.frequency_hz
        half = _element_half_lump(p, omega, damping_per_length)
        half[p.is_spring] = 0.0  # a spring element's halves are already in node_load
        kh = half[nodes] / kref  # (m, nf), scaled
        r = kref / (k * (1.0 + 1j * eta))  # scaled compliance of the spring
        tf_j = tf_j + kh * tu_j
        below = nodes + 1
        q = bf[below] - (ns.node_load[below] / kref + kh) * bu[below]
        bu_j, bf_j = bu[below] - r * q, q
        start = below  # the lower field's ratios start below the spring
        node_load = node_load.copy()
        node_load[nodes, cols] += kh * kref
        node_load[below, cols] += kh * kref
    else:
        bu_j, bf_j = bu[nodes], bf[nodes]
        start = nodes
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = 1.0 / (kref * (tf_j * bu_j - tu_j * bf_j))
    lam_up = bu_j * scale  # (m, nf)
    lam_low = tu_j * scale
    with np.errstate(under="ignore"):
        ratio_up = np.exp(ns.upper_log_ratio)
        ratio_low = np.exp(ns.lower_log_ratio)
    u, fb = _unit_fields(
        ratio_up,
        ratio_low,
        tu,
        tf,
        bu,
        bf,
        nodes,
        np.ascontiguousarray(start, dtype=np.int64),
        np.ascontiguousarray(lam_up),
        np.ascontiguousarray(lam_low),
        np.ascontiguousarray(kref),
    )
    if use_spring:  # the source node's own lower state is the one just above the spring
        u[nodes, cols] = lam_low * bu_j
        fb[nodes, cols] = lam_low * bf_j * kref
    if not (np.all(np.isfinite(u)) and np.all(np.isfinite(fb))):
        bad = np.flatnonzero(~np.all(np.isfinite(u) & np.isfinite(fb), axis=(0, 1)))
        raise InputError(
            f"the response is unbounded at {ns.frequency_hz[bad[0]]:.6g} Hz (an undamped "
            "resonance); add damping or move the frequency",
            parameter="frequency_hz",
        )
    fa = fb - node_load * u
    fa[nodes, cols] += 1.0
    md = getattr(params, "node_md_m", None)
    node_md = np.asarray(md, dtype=float) if md is not None else p.node_md_m
    return GreensFunction(
        ns.frequency_hz, node_md, nodes, u, fb[:n], fa[1:], fb, use_spring, fa, motion
    )
