"""Element transfer matrices of the axial/torsional line and the stable chain kernels.

API
---
``LineParameters(length_m, stiffness, inertia_per_length, loss_factor, spring)``
    Per-element line data (frozen dataclass), validated on construction.
``line_parameters(grid, motion) -> LineParameters``
    The axial (``E A``, ``m``, axial spring) or torsional (``G J``, ``ρ J``, torsional spring)
    line of a :class:`~drillwave.string.grid.Grid`.
``as_line_parameters(params, motion) -> LineParameters``
    Accept a Grid or LineParameters.
``propagation_constant(params, omega, damping_per_length=0.0) -> (gamma, zc)``
    γ [1/m] (Re γ ≥ 0) and the characteristic dynamic stiffness ``Z_c = k* γ`` [N/m·m = N or N·m]
    of each element, shape (n, nf).
``transfer_matrices(params, frequency_hz, damping_per_length=0.0) -> ndarray (n, nf, 2, 2)``
    The raw (unscaled) element transfer matrices of Shor (2016) eq. 3.54 / 3.63, relating
    ``(U, F)`` at the top of each element to ``(U, F)`` at its bottom. For reference, tests and
    baselines: their product over a long damped string overflows (see
    docs/models/frequency-domain.md, "The stable sweep").
``augmented_transfer_matrix(matrix, u_external=0, f_external=0) -> ndarray (..., 3, 3)``
    The 3 × 3 augmented form of Shor (2016) eq. 3.83.

Conventions
-----------
State ``(U, F)``: displacement ``U`` [m] or twist [rad] and internal force ``F`` [N] (tension
positive) or torque [N·m], ``F = k* U'`` with ``x`` = MD increasing towards the bit. Time
convention ``exp(+iωt)``. A distributed beam obeys ``k* U'' = (iωc − ω² ρA) U`` with
``k* = k (1 + iη)`` (hysteretic loss) and viscous damping ``c`` per length, so ``U'' = γ² U``,
``γ² = (iωc − ω²ρA)/k*``, Re γ ≥ 0 (Shor 2016 eq. 3.52 with ``k = i γ``), and across an element
of length ``L``::

    U_b = cosh(γL) U_t + sinh(γL)/(k*γ) F_t
    F_b = k*γ sinh(γL) U_t + cosh(γL) F_t          (Shor 2016 eq. 3.54, iωZ_0 = k*γ)

A spring element (``spring > 0``) is massless: ``U_b = U_t + F_t / k_s*`` with
``k_s* = k_s (1 + iη)`` (Shor 2016 eq. 3.63); the element's own mass ``inertia · L`` and
damping ``c L`` are lumped half to each of its nodes (eq. 3.69 combines such a mass and spring).

Numerics
--------
The chain solver never multiplies raw matrices. Each beam matrix is written as
``T = e^{γL} M`` with the bounded ``M = [[c', s'/ζ], [ζ s', c']]``, ``c' = (1 + e^{-2γL})/2``,
``s' = (1 − e^{-2γL})/2`` (|e^{-2γL}| ≤ 1), ``ζ = Z_c / K_ref`` in units scaled by a reference
stiffness ``K_ref(ω)``. A state direction (a normalised 2-vector, i.e. a dynamic stiffness
``F/U`` carried projectively, so that fixed ends ``U = 0`` need no special case) is propagated
with ``M`` (a Möbius map of ``F/U``) and renormalised every step; the discarded scale factors are
kept as logarithms so that nodal amplitudes can be rebuilt by bounded per-element ratios
(:func:`add_upper_field`, :func:`add_lower_field`). The kernels are compiled with numba and loop
element by element with the frequency axis innermost.
"""

from __future__ import annotations

import functools
import types
from dataclasses import dataclass

import numba
import numpy as np

from drillwave.errors import InputError
from drillwave.string.line import (  # noqa: F401  (the engine's line, re-exported)
    MOTIONS,
    LineParameters,
    check_motion,
    line_parameters,
)


def as_line_parameters(params, motion: str) -> LineParameters:
    """A LineParameters from a LineParameters or a Grid (via :func:`line_parameters`).

    Parameters
    ----------
    params : LineParameters or Grid
        Returned as it is, or mapped to its line.
    motion : {'axial', 'torsional'}
        Validated in either case; selects the line of a Grid.
    """
    check_motion(motion)
    if isinstance(params, LineParameters):
        return params
    if hasattr(params, "length_m") and hasattr(params, "youngs_modulus_pa"):
        return line_parameters(params, motion)
    raise InputError("params must be a LineParameters or a Grid", parameter="params")


def check_frequency(frequency_hz) -> np.ndarray:
    """Validate a frequency array [Hz]: 1-D (a scalar is promoted), finite, > 0.

    Parameters
    ----------
    frequency_hz : float or array_like, shape (nf,)
        Frequencies [Hz], non-empty.

    Returns
    -------
    ndarray, shape (nf,)
    """
    f = np.atleast_1d(np.asarray(frequency_hz, dtype=float))
    if f.ndim != 1 or f.size == 0:
        raise InputError("frequency_hz must be a non-empty 1-D array", parameter="frequency_hz")
    if not np.all(np.isfinite(f)) or np.any(f <= 0):
        raise InputError("frequencies must be finite and > 0 Hz", parameter="frequency_hz")
    return f


def damping_array(damping_per_length, n: int, nf: int) -> np.ndarray:
    """Validate viscous damping per length and broadcast it to shape (n, nf) (a view).

    The view has zero strides along frequency (or elements) where the values do not change
    along that axis.

    Parameters
    ----------
    damping_per_length : float or array_like
        Viscous damping per length [N·s/m²] (axial) or [N·m·s/m] (torsional), finite and
        ≥ 0: a scalar, one value per element (n,), or an array broadcastable to (n, nf).
    n : int
        Number of elements.
    nf : int
        Number of frequencies.

    Returns
    -------
    ndarray, shape (n, nf)
        A read-only broadcast view.
    """
    c = np.asarray(damping_per_length, dtype=float)
    if c.ndim == 1 and c.size == n and n != nf:
        c = c[:, None]
    try:
        c = np.broadcast_to(c, (n, nf))
    except ValueError:
        raise InputError(
            f"damping_per_length of shape {np.shape(damping_per_length)} does not "
            f"broadcast to (n_elements, n_frequencies) = ({n}, {nf}); give a "
            "scalar, one value per element, or an (n, nf) array",
            parameter="damping_per_length",
        ) from None
    if not np.all(np.isfinite(c)) or np.any(c < 0):
        raise InputError(
            "damping_per_length must be finite and >= 0", parameter="damping_per_length"
        )
    # The most compact view: damping that does not change with frequency (or along the
    # string) is shared, so identical elements share their matrices cheaply.
    if nf > 1 and c.strides[1] != 0 and np.all(c == c[:, :1]):
        c = np.broadcast_to(c[:, :1], (n, nf))
    if n > 1 and c.strides[0] != 0 and np.all(c == c[:1, :]):
        c = np.broadcast_to(c[:1, :], (n, nf))
    return c


def propagation_constant(params: LineParameters, omega, damping_per_length=0.0):
    """Propagation constant and characteristic dynamic stiffness of each element.

    Parameters
    ----------
    params : LineParameters
    omega : ndarray, shape (nf,)
        Angular frequency [rad/s].
    damping_per_length : float or array broadcastable to (n, nf)
        Viscous damping per length [N·s/m²] or [N·m·s/m].

    Returns
    -------
    gamma : ndarray, shape (n, nf)
        γ = sqrt((iωc − ω²ρA)/k*) [1/m], Re γ ≥ 0 (Shor 2016 eq. 3.52).
    zc : ndarray, shape (n, nf)
        ``k* γ`` [N] or [N·m] (Shor's ``iω Z_0``, eq. 3.53). Meaningless for spring elements.
    """
    omega = np.asarray(omega, dtype=float)
    c = damping_array(damping_per_length, params.n_elements, omega.size)
    kstar = (params.stiffness * (1.0 + 1j * params.loss_factor))[:, None]
    num = 1j * omega[None, :] * c - omega[None, :] ** 2 * params.inertia_per_length[:, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        gamma = np.sqrt(num / kstar)
    flip = (gamma.real < 0) | ((gamma.real == 0) & (gamma.imag < 0))
    gamma = np.where(flip, -gamma, gamma)
    return gamma, kstar * gamma


def transfer_matrices(params: LineParameters, frequency_hz, damping_per_length=0.0):
    """Raw element transfer matrices, top state to bottom state, shape (n, nf, 2, 2).

    Beam: Shor (2016) eq. 3.54; spring: eq. 3.63 with the element's mass and damping lumped
    half to each end (eq. 3.60, 3.69). Overflows for long damped elements at high frequency:
    use only for short chains, tests and baselines.

    Parameters
    ----------
    params : LineParameters
    frequency_hz : array_like, shape (nf,)
        Frequencies [Hz], > 0.
    damping_per_length : float or array broadcastable to (n, nf)
        Viscous damping per length [N·s/m²] or [N·m·s/m].

    Returns
    -------
    ndarray, complex, shape (n, nf, 2, 2)
        ``(U, F)_bottom = T (U, F)_top`` per element and frequency.
    """
    f = check_frequency(frequency_hz)
    omega = 2 * np.pi * f
    n, nf = params.n_elements, f.size
    c = damping_array(damping_per_length, n, nf)
    gamma, zc = propagation_constant(params, omega, c)
    gl = gamma * params.length_m[:, None]
    with np.errstate(over="ignore", invalid="ignore"):
        ch, sh = np.cosh(gl), np.sinh(gl)
        t = np.empty((n, nf, 2, 2), dtype=complex)
        t[..., 0, 0] = ch
        t[..., 0, 1] = sh / zc
        t[..., 1, 0] = zc * sh
        t[..., 1, 1] = ch
    spring = params.is_spring
    if np.any(spring):
        ks = (params.spring * (1 + 1j * params.loss_factor))[spring, None]
        kap = (
            0.5
            * params.length_m[spring, None]
            * (1j * omega * c[spring] - omega**2 * params.inertia_per_length[spring, None])
        )
        r = 1.0 / ks
        t[spring, :, 0, 0] = 1 + kap * r
        t[spring, :, 0, 1] = r
        t[spring, :, 1, 0] = kap * (2 + kap * r)
        t[spring, :, 1, 1] = 1 + kap * r
    return t


def augmented_transfer_matrix(matrix, u_external=0.0, f_external=0.0) -> np.ndarray:
    """The 3 × 3 augmented transfer matrix of Shor (2016) eq. 3.83.

    ``(U, F, 1)_n = [[T11, T12, U_ext], [T21, T22, F_ext], [0, 0, 1]] (U, F, 1)_{n-1}``.
    With the sign convention of :class:`drillwave.frequency.solve.Source`, a force source of
    amplitude ``P`` (external force towards the bit) at the node below the element is
    ``f_external = -P``.

    Parameters
    ----------
    matrix : array_like, shape (..., 2, 2)
        Element transfer matrices (:func:`transfer_matrices`).
    u_external : complex or array_like, shape (...)
        Displacement jump ``U_ext`` [m] or [rad]; default 0.
    f_external : complex or array_like, shape (...)
        Force jump ``F_ext`` [N] or [N·m]; default 0.

    Returns
    -------
    ndarray, complex, shape (..., 3, 3)
    """
    matrix = np.asarray(matrix, dtype=complex)
    out = np.zeros(matrix.shape[:-2] + (3, 3), dtype=complex)
    out[..., :2, :2] = matrix
    out[..., 0, 2] = u_external
    out[..., 1, 2] = f_external
    out[..., 2, 2] = 1.0
    return out


# --------------------------------------------------------------------------------------------
# Scaled element data for the stable chain
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class ScaledChain:
    """Bounded element matrices of a line at a set of frequencies (see module Numerics).

    Attributes
    ----------
    omega : ndarray (nf,)
        [rad/s].
    kref : ndarray (nf,)
        Reference stiffness ``K_ref`` [N/m or N·m/rad] that scales forces (F/K_ref).
    m11, m12, m21, m22 : ndarray (n_unique, nf)
        Bounded matrices ``M`` of the distinct elements, with ``T = e^{g} M`` in scaled units.
    eneg : ndarray (n_unique, nf)
        ``e^{-g}`` (``e^{-γL}`` for beams, 1 for springs).
    g : ndarray (n_unique, nf)
        ``γL`` (0 for springs).
    index : ndarray of int (n,)
        The distinct element each element is.
    node_kappa : ndarray (n+1, nf)
        Scaled lumped dynamic stiffness ``(k + iωc − ω² m)/K_ref`` at each node from the
        lumped halves of spring elements (loads are added by the caller).
    """

    omega: np.ndarray
    kref: np.ndarray
    m11: np.ndarray
    m12: np.ndarray
    m21: np.ndarray
    m22: np.ndarray
    eneg: np.ndarray
    g: np.ndarray
    index: np.ndarray
    node_kappa: np.ndarray


def reference_stiffness(params: LineParameters, omega: np.ndarray) -> np.ndarray:
    """``K_ref(ω) = ω · exp(mean log sqrt(k ρA))`` over beam elements, or the mean spring
    stiffness for a line of springs only [N/m or N·m/rad]; positive for ω > 0.

    Parameters
    ----------
    params : LineParameters
    omega : ndarray, shape (nf,)
        Angular frequencies [rad/s].

    Returns
    -------
    ndarray, shape (nf,)
    """
    beam = ~params.is_spring
    if np.any(beam):
        z = np.exp(np.mean(0.5 * np.log(params.stiffness[beam] * params.inertia_per_length[beam])))
        return omega * z
    return np.full(omega.shape, float(np.mean(params.spring)))


def _unique_rows(values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Distinct rows of a 2-D array and each row's index among them.

    Rows are keyed on their bytes (one dictionary look-up per row), which is much faster than
    ``np.unique(axis=0)``'s lexicographic sort for long rows (one row per element, one column
    per frequency).
    """
    contiguous = np.ascontiguousarray(values)
    seen: dict[bytes, int] = {}
    ids = np.empty(contiguous.shape[0], dtype=np.int64)
    firsts: list[int] = []
    for i, row in enumerate(contiguous):
        key = row.tobytes()
        index = seen.get(key)
        if index is None:
            index = seen[key] = len(firsts)
            firsts.append(i)
        ids[i] = index
    return contiguous[firsts], ids


def scaled_chain(
    params: LineParameters, omega, damping_per_length=0.0, *, undamped: bool = False
) -> ScaledChain:
    """Bounded element matrices, shared between identical elements.

    Parameters
    ----------
    params : LineParameters
    omega : ndarray (nf,)
        [rad/s], > 0.
    damping_per_length : float or array broadcastable to (n, nf)
        Viscous damping per length.
    undamped : bool
        Build the real, lossless chain (η = 0, c = 0) with unscaled real matrices
        ``T = M`` (``g = 0``), used for the natural frequencies.
    """
    omega = np.asarray(omega, dtype=float)
    n, nf = params.n_elements, omega.size
    c = damping_array(0.0 if undamped else damping_per_length, n, nf)
    loss = np.zeros(n) if undamped else params.loss_factor
    # identical elements share their matrices: key on the scalar parameters and damping row
    if c.strides[0] == 0 and c.strides[1] == 0:
        crow_id = np.zeros(n, dtype=np.int64)
        c_rows = c[:1]
    elif c.strides[1] == 0:
        c_col, crow_id = np.unique(c[:, 0], return_inverse=True)
        c_rows = np.broadcast_to(c_col[:, None], (c_col.size, nf))
    else:
        c_rows, crow_id = _unique_rows(c)
    crow_id = np.asarray(crow_id).reshape(-1)
    keys = np.column_stack(
        [
            params.length_m,
            params.stiffness,
            params.inertia_per_length,
            loss,
            params.spring,
            crow_id.astype(float),
        ]
    )
    _, first, index = np.unique(keys, axis=0, return_index=True, return_inverse=True)
    index = np.asarray(index).reshape(-1).astype(np.int64)
    sub = LineParameters(
        params.length_m[first],
        params.stiffness[first],
        params.inertia_per_length[first],
        loss[first],
        params.spring[first],
    )
    csub = np.asarray(c_rows)[crow_id[first]]
    kref = reference_stiffness(params, omega)
    nu = first.size
    m11 = np.empty((nu, nf), dtype=complex)
    m12 = np.empty_like(m11)
    m21 = np.empty_like(m11)
    g = np.zeros((nu, nf), dtype=complex)
    spring = sub.is_spring
    beam = ~spring
    if np.any(beam):
        lb = sub.length_m[beam, None]
        if undamped:
            kb, mb = sub.stiffness[beam, None], sub.inertia_per_length[beam, None]
            theta = omega * lb * np.sqrt(mb / kb)
            z = omega * np.sqrt(kb * mb) / kref  # |Z_c| / K_ref
            m11[beam] = np.cos(theta)
            m12[beam] = np.sin(theta) / z
            m21[beam] = -z * np.sin(theta)
        else:
            bsub = LineParameters(
                sub.length_m[beam],
                sub.stiffness[beam],
                sub.inertia_per_length[beam],
                sub.loss_factor[beam],
                sub.spring[beam],
            )
            gamma, zc = propagation_constant(bsub, omega, csub[beam])
            gl = gamma * lb
            e2 = np.exp(-2.0 * gl)
            cp = 0.5 * (1.0 + e2)
            sp = -0.5 * np.expm1(-2.0 * gl)
            zeta = zc / kref
            m11[beam] = cp
            m12[beam] = sp / zeta
            m21[beam] = zeta * sp
            g[beam] = gl
    node_kappa = np.zeros((n + 1, nf), dtype=complex)
    if np.any(params.node_mass):
        node_kappa -= omega**2 * params.node_mass[:, None] / kref
    if np.any(spring):
        ks = sub.spring[spring, None] * (1 + 1j * sub.loss_factor[spring, None])
        m11[spring] = 1.0
        m12[spring] = kref / ks
        m21[spring] = 0.0
        full_spring = np.flatnonzero(params.is_spring)
        half = (
            0.5
            * params.length_m[full_spring, None]
            * (
                1j * omega * c[full_spring]
                - omega**2 * params.inertia_per_length[full_spring, None]
            )
        ) / kref
        np.add.at(node_kappa, full_spring, half)
        np.add.at(node_kappa, full_spring + 1, half)
    m22 = m11.copy()
    return ScaledChain(omega, kref, m11, m12, m21, m22, np.exp(-g), g, index, node_kappa)


# --------------------------------------------------------------------------------------------
# Compiled kernels (element loop outside, frequency loop inside)
# --------------------------------------------------------------------------------------------


@numba.njit(cache=True)
def _l1(z):
    return abs(z.real) + abs(z.imag)


_BLOCK = 256
"""Frequencies per parallel block of the sweeps."""

_FASTMATH = {"contract", "arcp"}


def _parallel_over_frequencies(function):
    """Compile a kernel whose first argument has frequency on its last axis twice — in
    parallel blocks of :data:`_BLOCK` frequencies, and serially — and call the serial one when
    there is at most one block: starting numba's thread pool costs more than a one-block sweep
    (about 3 ms against 30 µs for one frequency on a loaded machine)."""
    parallel = numba.njit(cache=True, parallel=True, fastmath=_FASTMATH)(function)
    twin = types.FunctionType(
        function.__code__, function.__globals__, function.__name__ + "_serial"
    )
    twin.__qualname__ = function.__qualname__ + "_serial"
    serial = numba.njit(cache=True, fastmath=_FASTMATH)(twin)

    @functools.wraps(function)
    def dispatch(*args):
        return (serial if args[0].shape[-1] <= _BLOCK else parallel)(*args)

    dispatch.parallel = parallel
    dispatch.serial = serial
    return dispatch


@_parallel_over_frequencies
def sweep_down(m11, m12, m21, m22, index, kappa, u0, f0, stop):  # pragma: no cover - compiled
    """Top-to-bit sweep of the upper-part state direction, nodes 0..stop (rows beyond unset).

    ``t_0 = normalise(L_0 (u0, f0))``, ``t_{i+1} = normalise(L_{i+1} M_i t_i)`` where
    ``L_k = [[1, 0], [kappa_k, 1]]`` adds the node's lumped dynamic stiffness. Returns
    ``(tu, tf, nu)`` of shape (n+1, nf): the state just below each node (``F`` = force below
    the node, scaled by K_ref) and the normalisation factors (``nu[0] = 1``).

    Parameters
    ----------
    m11, m12, m21, m22 : ndarray, complex, shape (n_unique, nf)
        Bounded matrices ``M`` of the distinct elements (:class:`ScaledChain`).
    index : ndarray of int64, shape (n,)
        The distinct element each element is.
    kappa : ndarray, complex, shape (n+1, nf)
        Scaled lumped dynamic stiffness ``K_L / K_ref`` at each node.
    u0, f0 : ndarray, complex, shape (nf,)
        Top boundary state direction (``Attachment.state_direction(..., "top")``).
    stop : int
        Last node swept (``n`` for all).
    """
    n = index.size
    nf = u0.size
    tu = np.empty((n + 1, nf), dtype=np.complex128)
    tf = np.empty((n + 1, nf), dtype=np.complex128)
    nu = np.ones((n + 1, nf), dtype=np.float64)
    for f in range(nf):
        u = u0[f]
        q = f0[f] + kappa[0, f] * u
        s = max(_l1(u), _l1(q))
        tu[0, f] = u / s
        tf[0, f] = q / s
    # Frequencies are independent: blocks of them run in parallel, each block stepping along
    # the string with its rows in cache.
    nblocks = (nf + _BLOCK - 1) // _BLOCK
    for b in numba.prange(nblocks):
        lo = b * _BLOCK
        hi = min(nf, lo + _BLOCK)
        for i in range(stop):
            e = index[i]
            for f in range(lo, hi):
                u = tu[i, f]
                q = tf[i, f]
                u2 = m11[e, f] * u + m12[e, f] * q
                q2 = m21[e, f] * u + m22[e, f] * q + kappa[i + 1, f] * u2
                s = max(_l1(u2), _l1(q2))
                r = 1.0 / s
                tu[i + 1, f] = u2 * r
                tf[i + 1, f] = q2 * r
                nu[i + 1, f] = s
    return tu, tf, nu


@_parallel_over_frequencies
def sweep_up(m11, m12, m21, m22, index, kappa, un, fn, stop):  # pragma: no cover - compiled
    """Bit-to-top sweep of the lower-part state direction, nodes stop..n (rows above unset).

    ``b_n = normalise(un, fn)`` (state just below node n), ``b_i = normalise(adj(M_i)
    L_{i+1}^{-1} b_{i+1})``. Returns ``(bu, bf, nu)`` of shape (n+1, nf): the state just below
    each node, not including that node's lumped load, and ``nu[i]`` the factor of step i
    (``nu[n] = 1``).

    Parameters
    ----------
    m11, m12, m21, m22 : ndarray, complex, shape (n_unique, nf)
        Bounded matrices ``M`` of the distinct elements (:class:`ScaledChain`).
    index : ndarray of int64, shape (n,)
        The distinct element each element is.
    kappa : ndarray, complex, shape (n+1, nf)
        Scaled lumped dynamic stiffness ``K_L / K_ref`` at each node.
    un, fn : ndarray, complex, shape (nf,)
        Bit boundary state direction (``Attachment.state_direction(..., "bit")``).
    stop : int
        First node swept (0 for all).
    """
    n = index.size
    nf = un.size
    bu = np.empty((n + 1, nf), dtype=np.complex128)
    bf = np.empty((n + 1, nf), dtype=np.complex128)
    nu = np.ones((n + 1, nf), dtype=np.float64)
    for f in range(nf):
        s = max(_l1(un[f]), _l1(fn[f]))
        bu[n, f] = un[f] / s
        bf[n, f] = fn[f] / s
    nblocks = (nf + _BLOCK - 1) // _BLOCK
    for b in numba.prange(nblocks):
        lo = b * _BLOCK
        hi = min(nf, lo + _BLOCK)
        for i in range(n - 1, stop - 1, -1):
            e = index[i]
            for f in range(lo, hi):
                u = bu[i + 1, f]
                q = bf[i + 1, f] - kappa[i + 1, f] * u
                u2 = m22[e, f] * u - m12[e, f] * q
                q2 = -m21[e, f] * u + m11[e, f] * q
                s = max(_l1(u2), _l1(q2))
                r = 1.0 / s
                bu[i, f] = u2 * r
                bf[i, f] = q2 * r
                nu[i, f] = s
    return bu, bf, nu


_BIG = 1e150
_SMALL = 1e-150


@numba.njit(cache=True)
def _unscale(m, k):
    out = m
    for _ in range(k):
        out = out * _SMALL
    return out


@_parallel_over_frequencies
def add_upper_field(eneg, index, nu, vu, vf, lam, j, fscale, u_out, f_out):  # pragma: no cover
    """Add the upper-part solution at nodes 0..j-1 to ``u_out``, ``f_out`` (n+1, nf).

    ``w_i = λ_i t_i`` with ``λ_i = λ_{i+1} e^{-g_i} / ν_{i+1}`` (bounded per-element ratios),
    ``λ_j = lam``; forces are multiplied by ``fscale`` (K_ref). Magnitudes are carried as a
    mantissa and a power of 1e-150 so that an intermediate underflow does not destroy values
    that grow again. Node j itself is left to :func:`add_lower_field`.

    Parameters
    ----------
    eneg : ndarray, complex, shape (n_unique, nf)
        ``e^{-g}`` of the distinct elements (:attr:`ScaledChain.eneg`).
    index : ndarray of int64, shape (n,)
        The distinct element each element is.
    nu : ndarray, shape (n+1, nf)
        Normalisation factors of the downward sweep (:func:`sweep_down`).
    vu, vf : ndarray, complex, shape (n+1, nf)
        Normalised states ``(U, F/K_ref)`` of that sweep.
    lam : ndarray, complex, shape (nf,)
        Amplitude at node ``j`` [m/unit state].
    j : int
        The source node.
    fscale : ndarray, shape (nf,)
        ``K_ref`` [N/m] or [N·m/rad], to turn scaled forces into forces.
    u_out, f_out : ndarray, complex, shape (n+1, nf)
        Displacement [m or rad] and force just below each node [N or N·m], added to in place.
    """
    nf = lam.size
    m = lam.copy()
    k = np.zeros(nf, dtype=np.int64)
    nblocks = (nf + _BLOCK - 1) // _BLOCK
    for b in numba.prange(nblocks):  # frequencies are independent
        lo = b * _BLOCK
        hi = min(nf, lo + _BLOCK)
        for i in range(j - 1, -1, -1):
            e = index[i]
            for ff in range(lo, hi):
                mm = m[ff] * eneg[e, ff] * (1.0 / nu[i + 1, ff])
                a = _l1(mm)
                if a < _SMALL and a > 0.0:
                    mm = mm * _BIG
                    k[ff] += 1
                elif a > _BIG and k[ff] > 0:
                    mm = mm * _SMALL
                    k[ff] -= 1
                m[ff] = mm
                val = _unscale(mm, k[ff]) if k[ff] > 0 else mm
                u_out[i, ff] += val * vu[i, ff]
                f_out[i, ff] += val * vf[i, ff] * fscale[ff]


@_parallel_over_frequencies
def add_lower_field(eneg, index, nu, vu, vf, lam, j, fscale, u_out, f_out):  # pragma: no cover
    """Add the lower-part solution at nodes j..n to ``u_out``, ``f_out`` (n+1, nf).

    ``w_i = λ_i b_i`` with ``λ_{i+1} = λ_i e^{-g_i} / ν_i``, ``λ_j = lam``.

    Parameters
    ----------
    eneg : ndarray, complex, shape (n_unique, nf)
        ``e^{-g}`` of the distinct elements (:attr:`ScaledChain.eneg`).
    index : ndarray of int64, shape (n,)
        The distinct element each element is.
    nu : ndarray, shape (n+1, nf)
        Normalisation factors of the upward sweep (:func:`sweep_up`).
    vu, vf : ndarray, complex, shape (n+1, nf)
        Normalised states ``(U, F/K_ref)`` of that sweep.
    lam : ndarray, complex, shape (nf,)
        Amplitude at node ``j`` [m/unit state].
    j : int
        The source node.
    fscale : ndarray, shape (nf,)
        ``K_ref`` [N/m] or [N·m/rad], to turn scaled forces into forces.
    u_out, f_out : ndarray, complex, shape (n+1, nf)
        Displacement [m or rad] and force just below each node [N or N·m], added to in place.
    """
    n = index.size
    nf = lam.size
    m = lam.copy()
    k = np.zeros(nf, dtype=np.int64)
    for ff in range(nf):
        u_out[j, ff] += m[ff] * vu[j, ff]
        f_out[j, ff] += m[ff] * vf[j, ff] * fscale[ff]
    nblocks = (nf + _BLOCK - 1) // _BLOCK
    for b in numba.prange(nblocks):  # frequencies are independent
        lo = b * _BLOCK
        hi = min(nf, lo + _BLOCK)
        for i in range(j, n):
            e = index[i]
            for ff in range(lo, hi):
                mm = m[ff] * eneg[e, ff] * (1.0 / nu[i, ff])
                a = _l1(mm)
                if a < _SMALL and a > 0.0:
                    mm = mm * _BIG
                    k[ff] += 1
                elif a > _BIG and k[ff] > 0:
                    mm = mm * _SMALL
                    k[ff] -= 1
                m[ff] = mm
                val = _unscale(mm, k[ff]) if k[ff] > 0 else mm
                u_out[i + 1, ff] += val * vu[i + 1, ff]
                f_out[i + 1, ff] += val * vf[i + 1, ff] * fscale[ff]


@numba.njit(cache=True)
def log_ratio_down(g, index, nu, i, j):  # pragma: no cover - compiled
    """``log(λ_i / λ_j)`` of the upper solution for ``i <= j``, shape (nf,).

    Parameters
    ----------
    g : ndarray, complex, shape (n_unique, nf)
        ``γL`` of the distinct elements (:attr:`ScaledChain.g`).
    index : ndarray of int64, shape (n,)
        The distinct element each element is.
    nu : ndarray, shape (n+1, nf)
        Normalisation factors of the downward sweep (:func:`sweep_down`).
    i, j : int
        Nodes, ``i <= j``.
    """
    nf = nu.shape[1]
    out = np.zeros(nf, dtype=np.complex128)
    for k in range(i, j):
        e = index[k]
        for ff in range(nf):
            out[ff] -= g[e, ff] + np.log(nu[k + 1, ff])
    return out


@numba.njit(cache=True)
def log_ratio_up(g, index, nu, j, i):  # pragma: no cover - compiled
    """``log(λ_i / λ_j)`` of the lower solution for ``i >= j``, shape (nf,).

    Parameters
    ----------
    g : ndarray, complex, shape (n_unique, nf)
        ``γL`` of the distinct elements (:attr:`ScaledChain.g`).
    index : ndarray of int64, shape (n,)
        The distinct element each element is.
    nu : ndarray, shape (n+1, nf)
        Normalisation factors of the upward sweep (:func:`sweep_up`).
    j, i : int
        Nodes, ``j <= i``.
    """
    nf = nu.shape[1]
    out = np.zeros(nf, dtype=np.complex128)
    for k in range(j, i):
        e = index[k]
        for ff in range(nf):
            out[ff] -= g[e, ff] + np.log(nu[k, ff])
    return out
