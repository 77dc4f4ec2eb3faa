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

A force pair across the moving spring
-------------------------------------
An AOT's pump-open pressure acts on both ends of its shock sub: it pushes the mandrel out of
the housing, a force towards the surface on the part above the spring and an equal one towards
the bit on the part below (``source="pair"``: −1 at ``j``, +1 at ``j + 1``). Outside the spring
this is the field of a *displacement jump* ``δ = 1/k*`` (``k* = k_s (1 + iη)``) across it with
the force continuous: the spring force is ``F_s = G + 1`` for the junction force ``G``, so
``U_{j+1} − U_j = F_s/k* = G/k* + 1/k*``. At the cut just below node ``j``, with the upper state
``(t_U, t_F)`` and the lower state seen through the spring ``(b_U, b_F)``, ``λ t_F = μ b_F`` and
``μ b_U − λ t_U = δ`` give ``λ = r b_F / (K_ref D)``, ``μ = r t_F / (K_ref D)`` with the scaled
compliance ``r = K_ref / k*`` — the force source's formulas with ``(b_U, t_U)`` replaced by
``r (b_F, t_F)``. A rigid link (``moving_spring=inf``, ``r = 0``) cancels the pair exactly.

Each source with its own damping
--------------------------------
:func:`greens_columns` evaluates ``m`` sources at one frequency on ``m`` differently damped
lines (the self-consistent Coulomb damping of each AOT position): the sweeps run once over
``m`` columns, column ``c`` carrying the damping of source ``c``, and source ``c`` is evaluated
on its own column only.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numba
import numpy as np

from drillwave.attachments import Attachment
from drillwave.errors import InputError
from drillwave.frequency.elements import LineParameters, as_line_parameters, damping_array
from drillwave.frequency.solve import NodeStiffness, Response, node_dynamic_stiffness

__all__ = [
    "SOURCE_TYPES",
    "GreensFunction",
    "NodeStiffness",
    "UpperPart",
    "greens_columns",
    "greens_function",
    "upper_part",
]

SOURCE_TYPES = ("force", "pair")
"""Unit sources of :func:`greens_function` and :func:`greens_columns`."""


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
    source : str
        ``force`` (a unit external force at each source node) or ``pair`` (unit forces −1 at
        the source node and +1 at the node below the moving spring).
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
    source: str = "force"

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


def _element_half_lump(p, omega: np.ndarray, damping_per_length, rows, cols=None) -> np.ndarray:
    """Half of element ``rows``' own ``L (iωc − ω² ρA)`` [N/m]: what the element lumps to each
    of its nodes when it is a (massless) spring, the engine's rule for spring elements
    (:func:`~drillwave.frequency.elements.scaled_chain`, Shor 2016 eq. 3.69). Shape (m, nf),
    or (m, 1) with ``cols`` (row ``rows[c]`` at frequency column ``cols[c]``)."""
    c = damping_array(damping_per_length, p.n_elements, omega.size)
    length = p.length_m[rows][:, None]
    inertia = p.inertia_per_length[rows][:, None]
    if cols is None:
        w, cc = omega[None, :], c[rows]
    else:
        w, cc = omega[cols][:, None], c[rows, cols][:, None]
    half = 0.5 * length * (1j * w * cc - w**2 * inertia)
    return np.where(p.is_spring[rows][:, None], 0.0, half)  # spring halves are in node_load


@numba.njit(cache=True)
def _column_fields(
    ulr, llr, tu, tf, bu, bf, nodes, start, lam_up, lam_low, kref
):  # pragma: no cover
    """Fields of the unit sources when source ``c`` is evaluated on frequency column ``c``
    only (:func:`greens_columns`): ``(U, F_below)`` of shape (n+1, m) (compiled).

    As :func:`_unit_fields` for the one frequency column of each source, the per-element ratios
    taken as the exponentials of the log ratios ``ulr``, ``llr`` on the fly (no (n, m) array
    of them).
    """
    n1, m = tu.shape
    u = np.zeros((n1, m), dtype=np.complex128)
    fb = np.zeros((n1, m), dtype=np.complex128)
    for c in range(m):
        j = nodes[c]
        s = start[c]
        k = kref[c]
        v = lam_up[c]
        for i in range(j - 1, -1, -1):
            v = v * np.exp(ulr[i, c])
            u[i, c] = v * tu[i, c]
            fb[i, c] = v * tf[i, c] * k
        v = lam_low[c]
        u[s, c] = v * bu[s, c]
        fb[s, c] = v * bf[s, c] * k
        for i in range(s, n1 - 1):
            v = v * np.exp(llr[i, c])
            u[i + 1, c] = v * bu[i + 1, c]
            fb[i + 1, c] = v * bf[i + 1, c] * k
    return u, fb


@numba.njit(cache=True)
def _unit_fields(
    rup, rlow, tu, tf, bu, bf, nodes, start, lam_up, lam_low, kref
):  # pragma: no cover
    """Fields of the unit sources, ``(U, F_below)`` of shape (n+1, m, nf) (compiled).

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


def _check_source_nodes(source_nodes, n: int, use_spring: bool, ns: NodeStiffness) -> np.ndarray:
    nodes = np.asarray(source_nodes)
    if nodes.ndim != 1 or nodes.size == 0 or not np.issubdtype(nodes.dtype, np.integer):
        raise InputError(
            "source_nodes must be a non-empty 1-D sequence of node indices",
            parameter="source_nodes",
        )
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
    return nodes.astype(np.int64)


def _check_spring(moving_spring, moving_spring_loss_factor, source: str):
    if source not in SOURCE_TYPES:
        raise InputError(
            f"source '{source}' is not one of {', '.join(SOURCE_TYPES)}", parameter="source"
        )
    if moving_spring is None:
        if source == "pair":
            raise InputError(
                "a pair source acts across the moving spring; give moving_spring",
                parameter="moving_spring",
            )
        return None, 0.0
    k = float(moving_spring)
    eta = float(moving_spring_loss_factor)
    if np.isnan(k) or k <= 0:
        raise InputError(
            "moving_spring must be > 0 [N/m] (inf for a rigid link)", parameter="moving_spring"
        )
    if not np.isfinite(eta) or eta < 0:
        raise InputError(
            "moving_spring_loss_factor must be finite and >= 0",
            parameter="moving_spring_loss_factor",
        )
    return k, eta


def _source_fields(p, ns: NodeStiffness, nodes, damping_per_length, k, eta, source, diagonal):
    """``(U, F_below, F_above)`` of the unit sources, each (n+1, m, nout) (module docstring)."""
    n = p.n_elements
    m = nodes.size
    cols = np.arange(m)
    tu, tf, bu, bf = ns.upper_u, ns.upper_f, ns.lower_u, ns.lower_f
    if diagonal:

        def at(arr, rows):  # (m, 1): column c at the sweeps' frequency column c
            return arr[rows, cols][:, None]

        kref = ns.kref[:, None]
        node_load = ns.node_load[:, :, None]  # (n+1, m, 1)
    else:

        def at(arr, rows):  # (m, nf)
            return arr[rows]

        kref = ns.kref[None, :]
        node_load = np.broadcast_to(ns.node_load[:, None, :], (n + 1, m, ns.kref.size))
    # states at the source node: the upper one, and the lower one seen from just below it
    tu_j, tf_j = at(tu, nodes), at(tf, nodes)
    use_spring = k is not None
    if use_spring:
        omega = 2 * np.pi * ns.frequency_hz
        half = _element_half_lump(p, omega, damping_per_length, nodes, cols if diagonal else None)
        kh = half / kref  # scaled
        # scaled compliance of the spring (0 for a rigid link)
        r = np.zeros_like(kref, dtype=complex) if np.isinf(k) else kref / (k * (1.0 + 1j * eta))
        tf_j = tf_j + kh * tu_j
        below = nodes + 1
        q = at(bf, below) - (at(ns.node_load, below) / kref + kh) * at(bu, below)
        bu_j, bf_j = at(bu, below) - r * q, q
        start = below  # the lower field's ratios start below the spring
        node_load = node_load.copy()
        node_load[nodes, cols] += kh * kref
        node_load[below, cols] += kh * kref
    else:
        bu_j, bf_j = at(bu, nodes), at(bf, nodes)
        start = nodes
    with np.errstate(divide="ignore", invalid="ignore"):
        scale = 1.0 / (kref * (tf_j * bu_j - tu_j * bf_j))
    if source == "pair":
        # a displacement jump δ = 1/k* across the spring, force continuous at the cut
        lam_up, lam_low = r * bf_j * scale, r * tf_j * scale
    else:
        lam_up, lam_low = bu_j * scale, tu_j * scale
    start = np.ascontiguousarray(start, dtype=np.int64)
    if diagonal:
        u, fb = _column_fields(
            ns.upper_log_ratio,
            ns.lower_log_ratio,
            tu,
            tf,
            bu,
            bf,
            nodes,
            start,
            np.ascontiguousarray(lam_up[:, 0]),
            np.ascontiguousarray(lam_low[:, 0]),
            np.ascontiguousarray(ns.kref),
        )
        u, fb = u[:, :, None], fb[:, :, None]
    else:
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
            start,
            np.ascontiguousarray(lam_up),
            np.ascontiguousarray(lam_low),
            np.ascontiguousarray(ns.kref),
        )
    if source == "pair":  # node j is above the cut: the upper field; its spring force + 1
        u[nodes, cols] = lam_up * tu_j
        fb[nodes, cols] = lam_up * tf_j * kref + 1.0
    elif use_spring:  # the source node's own lower state is the one just above the spring
        u[nodes, cols] = lam_low * bu_j
        fb[nodes, cols] = lam_low * bf_j * kref
    if not (np.all(np.isfinite(u)) and np.all(np.isfinite(fb))):
        bad = np.isfinite(u) & np.isfinite(fb)
        bad = ~(np.all(bad, axis=(0, 2)) if diagonal else np.all(bad, axis=(0, 1)))
        raise InputError(
            f"the response is unbounded at {ns.frequency_hz[np.flatnonzero(bad)[0]]:.6g} Hz "
            "(an undamped resonance); add damping or move the frequency",
            parameter="frequency_hz",
        )
    fa = fb - node_load * u
    if source == "pair":
        fa[nodes, cols] -= 1.0
        fa[nodes + 1, cols] += 1.0
    else:
        fa[nodes, cols] += 1.0
    return u, fb, fa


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
    source: str = "force",
) -> GreensFunction:
    """Unit-source responses at every node for a unit source at each of ``source_nodes``.

    One pair of sweeps (:func:`~drillwave.frequency.solve.node_dynamic_stiffness`) serves
    every source node; the fields follow by the engine's bounded per-element ratios (module
    docstring). Agrees with :func:`~drillwave.frequency.solve.solve` for each single source
    (tests).

    Parameters
    ----------
    params, frequency_hz, motion, top, bit, loads, damping_per_length
        As for :func:`~drillwave.frequency.solve.solve`.
    source_nodes : sequence of int (m,)
        Nodes of the unit sources; not a clamped end. With ``moving_spring``: in ``0..n−1``.
    moving_spring : float, optional
        Stiffness [N/m] of a spring that moves with the source: for each source node ``j`` the
        element ``j`` just below it is replaced by this spring (module docstring); ``inf`` is
        a rigid massless link.
    moving_spring_loss_factor : float
        η of the moving spring [-].
    stiffness : NodeStiffness, optional
        Precomputed sweeps of the same line and inputs (saves the sweeps); ``frequency_hz``,
        ``top``, ``bit`` and ``loads`` are then not used, ``damping_per_length`` only for the
        moving spring's lumped halves.
    source : {'force', 'pair'}
        ``force``: a unit external force at node ``j`` (Shor 2016 eq. 4.6). ``pair``: equal and
        opposite unit forces at the two ends of the moving spring, −1 at ``j`` (towards the
        surface) and +1 at ``j + 1`` (towards the bit), the spring pushed open (module
        docstring); needs ``moving_spring``.

    Returns
    -------
    GreensFunction
    """
    p = as_line_parameters(params, motion)
    n = p.n_elements
    k, eta = _check_spring(moving_spring, moving_spring_loss_factor, source)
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
    nodes = _check_source_nodes(source_nodes, n, k is not None, ns)
    u, fb, fa = _source_fields(p, ns, nodes, damping_per_length, k, eta, source, False)
    return _result(params, p, ns.frequency_hz, nodes, u, fb, fa, k is not None, motion, source)


@dataclass(frozen=True, eq=False)
class UpperPart:
    """The string above node ``k`` at one frequency, reduced to its dynamic stiffness.

    For :func:`greens_columns` when every column has the same damping above ``k`` (no
    amplitude-dependent damping there and no source): the columns' sweeps then start at ``k``
    with this stiffness as their top, and the fields above ``k`` follow from this part's own
    sweep by the engine's bounded ratios.

    Attributes
    ----------
    node : int
        The cut node ``k`` (> 0).
    frequency_hz : float
        [Hz].
    stiffness : complex
        ``F_above / U`` at node ``k`` of everything above it, node ``k``'s load excluded
        [N/m] (``NodeStiffness.upper[k]``).
    kref : float
        The sweep's reference stiffness [N/m].
    upper_u, upper_f : ndarray (k+1,) complex
        Normalised upper states at nodes ``0..k``.
    log_ratio : ndarray (k,) complex
        ``log(λ_i / λ_k)`` for the nodes ``i < k`` above the cut.
    node_load : ndarray (k,) complex
        Lumped dynamic stiffness of the nodes above the cut [N/m].
    below : LineParameters
        The line from the cut down (elements ``k..n−1``).
    top : Attachment
        The part above as an attachment (:meth:`Attachment.impedance` of :attr:`stiffness`).
    """

    node: int
    frequency_hz: float
    stiffness: complex
    kref: float
    upper_u: np.ndarray
    upper_f: np.ndarray
    log_ratio: np.ndarray
    node_load: np.ndarray
    below: LineParameters
    top: Attachment


def upper_part(
    params,
    frequency_hz: float,
    node: int,
    *,
    motion: str = "axial",
    top: Attachment,
    bit: Attachment,
    damping_per_length=0.0,
) -> UpperPart:
    """The part of the line above ``node`` reduced to its dynamic stiffness (:class:`UpperPart`).

    Parameters
    ----------
    params, motion, top, bit
        As for :func:`~drillwave.frequency.solve.solve` (the whole line).
    frequency_hz : float
        [Hz], > 0.
    node : int
        The cut, ``0 < node < n``; the element just above it must not be a spring (its half
        lump at ``node`` would be lost).
    damping_per_length : float or array_like, shape (n,) or (n, 1)
        The damping of the elements [N·s/m²] (only the rows above ``node`` matter).

    Returns
    -------
    UpperPart
    """
    p = as_line_parameters(params, motion)
    k = int(node)
    if not 0 < k < p.n_elements or p.is_spring[k - 1]:
        raise InputError(
            f"the cut node must lie in 1..{p.n_elements - 1} below a beam element",
            parameter="node",
        )
    ns = node_dynamic_stiffness(
        p, [frequency_hz], motion=motion, top=top, bit=bit, damping_per_length=damping_per_length
    )
    stiffness = complex(ns.upper[k, 0])
    if not np.isfinite(stiffness):
        raise InputError(
            "the part above the cut is clamped or unbounded at this frequency",
            parameter="node",
        )
    log_ratio = np.cumsum(ns.upper_log_ratio[:k, 0][::-1])[::-1]
    below = LineParameters(
        p.length_m[k:],
        p.stiffness[k:],
        p.inertia_per_length[k:],
        p.loss_factor[k:],
        p.spring[k:],
        p.node_mass[k:],
    )
    return UpperPart(
        k,
        float(ns.frequency_hz[0]),
        stiffness,
        float(ns.kref[0]),
        ns.upper_u[: k + 1, 0].copy(),
        ns.upper_f[: k + 1, 0].copy(),
        log_ratio,
        ns.node_load[:k, 0].copy(),
        below,
        Attachment.impedance(lambda omega: np.full(np.shape(omega), stiffness)),
    )


def _extend_above(upper: UpperPart, u, fb, fa):
    """Fields (n+1, m, 1) of the whole line from those of the part below the cut."""
    k = upper.node
    m = u.shape[1]
    with np.errstate(under="ignore"):
        ratio = np.exp(upper.log_ratio)  # λ_i / λ_k
    lam = u[0, :, 0] / upper.upper_u[k]  # λ_k per column (U_k = λ_k t_U,k)
    u_top = ratio[:, None] * upper.upper_u[:k, None] * lam[None, :]
    fb_top = ratio[:, None] * upper.upper_f[:k, None] * upper.kref * lam[None, :]
    fa_top = fb_top - upper.node_load[:, None] * u_top
    shape = (k, m, 1)
    return (
        np.concatenate([u_top.reshape(shape), u]),
        np.concatenate([fb_top.reshape(shape), fb]),
        np.concatenate([fa_top.reshape(shape), fa]),
    )


def greens_columns(
    params,
    frequency_hz: float,
    source_nodes,
    *,
    motion: str = "axial",
    top: Attachment,
    bit: Attachment,
    loads: Sequence = (),
    damping_per_source=0.0,
    moving_spring: float | None = None,
    moving_spring_loss_factor: float = 0.0,
    source: str = "force",
    upper: UpperPart | None = None,
) -> GreensFunction:
    """Unit-source responses at one frequency, each source node with its own damping.

    Where the damping depends on the response (the self-consistent Coulomb equivalent of
    Shor 2016 eq. 4.5, :mod:`drillwave.analysis.coulomb`), every source position has its own
    line. The ``m`` lines share one pair of sweeps with ``m`` columns (column ``c`` the line
    damped by ``damping_per_source[:, c]``), and source ``c`` is evaluated on column ``c``
    only: the cost is that of one sweep pair over ``m`` frequencies.

    Parameters
    ----------
    params, motion, top, bit, loads
        As for :func:`~drillwave.frequency.solve.solve`.
    frequency_hz : float
        The frequency [Hz], > 0.
    source_nodes : sequence of int (m,)
        Nodes of the unit sources (as for :func:`greens_function`).
    damping_per_source : float or array_like, shape (n,) or (n, m)
        Viscous damping per length of each element for each source [N·s/m²] or [N·m·s/m].
    moving_spring, moving_spring_loss_factor, source
        As for :func:`greens_function`.
    upper : UpperPart, optional
        The part above its node, the same in every column (:func:`upper_part` of this line,
        frequency and top): the sweeps start there. Every source node must lie at or below
        it; ``loads`` must be empty; the rows of ``damping_per_source`` above it are not used.

    Returns
    -------
    GreensFunction
        With one frequency: ``displacement[:, c, 0]`` is the field of source ``c``.
    """
    p = as_line_parameters(params, motion)
    n = p.n_elements
    k, eta = _check_spring(moving_spring, moving_spring_loss_factor, source)
    f = np.atleast_1d(np.asarray(frequency_hz, dtype=float))
    if f.size != 1:
        raise InputError("greens_columns takes one frequency", parameter="frequency_hz")
    m = np.asarray(source_nodes).size
    if m == 0:
        raise InputError(
            "source_nodes must be a non-empty 1-D sequence of node indices",
            parameter="source_nodes",
        )
    c = damping_array(damping_per_source, n, m)
    cut = 0
    line, line_top, nodes_in = p, top, np.asarray(source_nodes)
    if upper is not None:
        cut = upper.node
        if upper.frequency_hz != f[0] or loads or np.any(nodes_in < cut):
            raise InputError(
                "upper must be the upper_part of this line at this frequency, with no loads "
                "and every source node at or below its node",
                parameter="upper",
            )
        if upper.below.n_elements != n - cut:
            raise InputError("upper is the upper_part of another line", parameter="upper")
        line, line_top = upper.below, upper.top
        c = c[cut:]
        nodes_in = nodes_in - cut
    ns = node_dynamic_stiffness(
        line,
        np.full(m, f[0]),
        motion=motion,
        top=line_top,
        bit=bit,
        loads=loads,
        damping_per_length=c,
    )
    nodes = _check_source_nodes(nodes_in, line.n_elements, k is not None, ns)
    u, fb, fa = _source_fields(line, ns, nodes, c, k, eta, source, True)
    if upper is not None:
        u, fb, fa = _extend_above(upper, u, fb, fa)
        nodes = nodes + cut
    return _result(params, p, f, nodes, u, fb, fa, k is not None, motion, source)


def _result(params, p, frequency_hz, nodes, u, fb, fa, spring, motion, source):
    n = p.n_elements
    md = getattr(params, "node_md_m", None)
    node_md = np.asarray(md, dtype=float) if md is not None else p.node_md_m
    return GreensFunction(
        np.asarray(frequency_hz, dtype=float),
        node_md,
        nodes,
        u,
        fb[:n],
        fa[1:],
        fb,
        spring,
        fa,
        motion,
        source,
    )
