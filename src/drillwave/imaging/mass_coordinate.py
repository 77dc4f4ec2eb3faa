"""Drumheller's mass-coordinate wave equation on a Goupillaud-layered string, and its adjoint.

The forward solver and the hand-derived reverse sweep behind
:func:`drillwave.imaging.inversion.invert_impedance` (Shor 2016 eq. 6.16–6.23; Drumheller
1989). Everything that loops over time steps runs in numba (``@njit(cache=True)``).

Derivation
----------
Drumheller's change of variables ``dm = ρ A dz`` (eq. 6.17, torsion: ``ρ J dz``) turns the
wave equation with a varying impedance into ``∂²u/∂t² = Z² ∂²u/∂m² `` per unit of the new
coordinate (eq. 6.18). Measured in *travel time* instead, ``dθ = dz / c``, every cell of the
discretisation takes the same time ``τ`` to cross whatever its impedance (eq. 6.21/6.23 with
``Δz = c Δt``): the string becomes a Goupillaud medium, a stack of layers of equal travel
time and impedances ``Z_0 … Z_{N−1}`` (cell 0 at the surface).

Inside a cell the torsional wave equation is solved exactly by two Riemann invariants, the
down-going speed wave ``a`` and the up-going one ``b``: the cell turns at ``ω = a + b`` and
carries the torque ``τ = Z (a − b)`` (positive downward, the pipe's torque on the quill when
the top leads). Each invariant crosses one cell in exactly one step ``τ`` (CFL = 1), so the
scheme has no numerical dispersion: it is exact for piecewise-constant impedance. With
``a_j^n`` the wave leaving node ``j`` downward (into cell ``j``) and ``b_j^n`` the wave leaving
node ``j`` upward (into cell ``j − 1``) at step ``n``, the waves arriving at node ``j`` at step
``n + 1`` are ``α = a_{j−1}^n`` from above and ``β = b_{j+1}^n`` from below.

Interior node ``j`` (between cells ``j − 1`` and ``j``): continuity of speed, ``α + b = a + β
= ω``, and the torque balance ``Z_{j−1}(α − b) − Z_j(a − β) = c_j ω`` with a damper to ground
``c_j`` give

    ω = κ [(1 + r_j) α + (1 − r_j) β],   a_j^{n+1} = ω − β,   b_j^{n+1} = ω − α,

with the *speed-wave* reflection coefficient ``r_j = (Z_{j−1} − Z_j)/(Z_{j−1} + Z_j)
= tanh((ln Z_{j−1} − ln Z_j)/2)``. A torque wave is reflected with ``−r_j = (Z_j − Z_{j−1}) /
(Z_{j−1} + Z_j)``: positive into a stiffer section (Shor 2016 eq. 6.9). Eq. 6.22, the same
junction written for the displacement ``u``, is this update in another form. Damping: a
viscous damper to ground proportional to the inertia, ``c' = 2 γ ρ J`` per length, lumped at
the nodes over half a cell on each side, ``c_j = γ τ (Z_{j−1} + Z_j)``, so ``κ = 1/(1 + γ τ)``
for every node whatever the impedances: waves and modes decay as ``e^{−γ t}`` (``κ = 1``
lossless). The scheme therefore depends on the impedance ratios only.

Top node 0 (the sensor): driven by the measured surface speed ``x`` (the record's input):
``a_0^{n+1} = x^{n+1} − β`` with ``β = b_1^n``. The model's output is the surface torque, the
torque of cell 0 at the top, ``ŷ^{n+1} = Z_0 (a_0^{n+1} − β) = Z_0 (x^{n+1} − 2 β)`` (a
damper at the top node is carried by the drive, not by the pipe).

Bottom node ``N`` (the end of the model): free (zero torque: a bit off bottom; its damper
``γ τ Z_{N−1}`` gives ``ω = 2 κ α``, ``b_N^{n+1} = (2κ − 1) α``) or fixed (zero speed: a stuck
bit, ``b_N^{n+1} = −α``).

Start: the string at rest (all waves zero) and ``a_0^0 = x^0``, ``ŷ^0 = Z_0 x^0``. The output is
linear in ``Z_0`` for fixed ratios; the kernels work with ``Z_0 = 1`` (impedances relative to
the first cell) and :mod:`~drillwave.imaging.inversion` scales.

Adjoint
-------
For a loss ``L(ŷ)`` with ``g^n = ∂L/∂ŷ^n`` the reverse sweep carries ``λa_j``, ``λb_j``, the
derivatives of ``L`` with respect to the state of step ``n + 1``, back to step ``n``. At each
interior node the adjoint of its speed is ``λω = λa_j + λb_j``, and ``λa_{j−1}^n = κ (1 + r_j)
λω − λb_j``, ``λb_{j+1}^n = κ (1 − r_j) λω − λa_j``; at the top ``λb_1^n = −(2 g^{n+1} +
λa_0^{n+1})``; at the bottom ``λa_{N−1}^n = (2κ − 1) λb_N^{n+1}`` (free) or ``−λb_N^{n+1}``
(fixed). The parameters collect ``∂L/∂r_j = Σ_n λω κ (α − β)`` and ``∂L/∂κ = Σ_n λω [(1 +
r_j) α + (1 − r_j) β]`` (plus ``2 λb_N a_{N−1}`` at a free bottom). The states are needed in
reverse order: the forward pass keeps one every ``C ≈ √K`` steps (checkpoints) and the reverse
sweep recomputes each segment from its checkpoint (two forward passes and one reverse pass
per gradient, memory ``O(N √K)`` instead of ``O(N K)``). The reverse sweep is compiled with
``fastmath`` (its sums over the nodes may be reassociated: 2–3× faster, the gradient still
agrees with finite differences to 1e-6, ``tests/imaging/test_inversion.py``).
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True)
def _step(refl, kappa, free, a, b, a_new, b_new, x_next):
    """One step of the scheme from ``(a, b)`` to ``(a_new, b_new)``; returns ``ŷ`` (Z_0 = 1)."""
    n = a.size
    beta = b[1]
    a_new[0] = x_next - beta
    for j in range(1, n):
        alpha = a[j - 1]
        bet = b[j + 1]
        r = refl[j]
        w = kappa * ((1.0 + r) * alpha + (1.0 - r) * bet)
        a_new[j] = w - bet
        b_new[j] = w - alpha
    if free:
        b_new[n] = (2.0 * kappa - 1.0) * a[n - 1]
    else:
        b_new[n] = -a[n - 1]
    return x_next - 2.0 * beta


@njit(cache=True)
def forward(refl, kappa, free, x):
    """Surface torque of the layered string for the surface speed ``x`` (Z_0 = 1).

    Parameters
    ----------
    refl : float64[:], shape (N + 1,)
        Speed-wave reflection coefficient ``r_j`` of each node (``refl[0]`` and ``refl[N]``
        unused), ``|r| < 1`` [-].
    kappa : float
        ``κ = 1 / (1 + γ τ)`` of the nodes' dampers, ``0 < κ ≤ 1`` (1: lossless) [-].
    free : bool
        Bottom end free (True) or fixed (False).
    x : float64[:], shape (K + 1,)
        Surface speed at the steps ``n τ`` [rad/s].

    Returns
    -------
    float64[:], shape (K + 1,)
        Surface torque divided by ``Z_0`` at the steps [rad/s].
    """
    n = refl.size - 1
    k = x.size
    a = np.zeros(n)
    b = np.zeros(n + 1)
    a2 = np.zeros(n)
    b2 = np.zeros(n + 1)
    y = np.empty(k)
    a[0] = x[0]
    y[0] = x[0]
    for s in range(1, k):
        y[s] = _step(refl, kappa, free, a, b, a2, b2, x[s])
        a, a2 = a2, a
        b, b2 = b2, b
    return y


@njit(cache=True)
def forward_checkpointed(refl, kappa, free, x, every):
    """:func:`forward`, keeping the state every ``every`` steps for :func:`adjoint`.

    Parameters
    ----------
    refl, kappa, free, x
        As :func:`forward`.
    every : int
        Checkpoint interval [steps], ≥ 1.

    Returns
    -------
    y : float64[:], shape (K + 1,)
        As :func:`forward`.
    saved_a : float64[:, :], shape (ceil((K + 1) / every), N)
    saved_b : float64[:, :], shape (ceil((K + 1) / every), N + 1)
        The states at steps ``0, every, 2 every, …``.
    """
    n = refl.size - 1
    k = x.size
    m = (k + every - 1) // every
    saved_a = np.zeros((m, n))
    saved_b = np.zeros((m, n + 1))
    a = np.zeros(n)
    b = np.zeros(n + 1)
    a2 = np.zeros(n)
    b2 = np.zeros(n + 1)
    y = np.empty(k)
    a[0] = x[0]
    y[0] = x[0]
    saved_a[0, :] = a
    for s in range(1, k):
        y[s] = _step(refl, kappa, free, a, b, a2, b2, x[s])
        a, a2 = a2, a
        b, b2 = b2, b
        if s % every == 0:
            saved_a[s // every, :] = a
            saved_b[s // every, :] = b
    return y, saved_a, saved_b


@njit(cache=True, fastmath=True)
def adjoint(refl, kappa, free, x, g, every, saved_a, saved_b):
    """Gradient of a loss through :func:`forward` by the reverse sweep (module docstring).

    Parameters
    ----------
    refl, kappa, free, x
        As :func:`forward`.
    g : float64[:], shape (K + 1,)
        ``∂L/∂ŷ^n`` at every step.
    every : int
        The checkpoint interval used by :func:`forward_checkpointed`.
    saved_a, saved_b : float64[:, :]
        Its checkpoints.

    Returns
    -------
    d_refl : float64[:], shape (N + 1,)
        ``∂L/∂r_j`` (entries 0 and N zero).
    d_kappa : float
        ``∂L/∂κ``.
    """
    n = refl.size - 1
    k = x.size
    d_refl = np.zeros(n + 1)
    dk_node = np.zeros(n + 1)  # ∂L/∂κ per node, summed at the end (a vectorisable loop)
    la = np.zeros(n)  # adjoint of the state at step s + 1
    lb = np.zeros(n + 1)
    la_old = np.zeros(n)  # adjoint of the state at step s
    lb_old = np.zeros(n + 1)
    seg_a = np.zeros((every, n))
    seg_b = np.zeros((every, n + 1))
    a_tmp = np.zeros(n)
    b_tmp = np.zeros(n + 1)
    m = saved_a.shape[0]
    for c in range(m - 1, -1, -1):
        start = c * every
        stop = min(start + every, k - 1)  # steps start .. stop - 1 are the "from" states
        if stop <= start:
            continue
        seg_a[0, :] = saved_a[c, :]
        seg_b[0, :] = saved_b[c, :]
        for s in range(start + 1, stop):
            i = s - start
            _step(refl, kappa, free, seg_a[i - 1], seg_b[i - 1], a_tmp, b_tmp, x[s])
            seg_a[i, :] = a_tmp
            seg_b[i, :] = b_tmp
        for s in range(stop - 1, start - 1, -1):
            a = seg_a[s - start]
            b = seg_b[s - start]
            # every adjoint entry of step s gets exactly one contribution (assignment, no
            # zeroing): la_old[j-1] from node j (la_old[n-1] from the bottom), lb_old[j+1]
            # from node j, lb_old[1] from the top
            lb_old[1] = -(2.0 * g[s + 1] + la[0])
            for j in range(1, n):
                r = refl[j]
                lw = la[j] + lb[j]  # adjoint of the node's speed
                aj = a[j - 1]
                bj = b[j + 1]
                la_old[j - 1] = kappa * (1.0 + r) * lw - lb[j]
                lb_old[j + 1] = kappa * (1.0 - r) * lw - la[j]
                d_refl[j] += lw * kappa * (aj - bj)
                dk_node[j] += lw * ((1.0 + r) * aj + (1.0 - r) * bj)
            if free:
                la_old[n - 1] = (2.0 * kappa - 1.0) * lb[n]
                dk_node[n] += 2.0 * lb[n] * a[n - 1]
            else:
                la_old[n - 1] = -lb[n]
            la, la_old = la_old, la
            lb, lb_old = lb_old, lb
    return d_refl, np.sum(dk_node)


def reflection_coefficients(log_impedance: np.ndarray) -> np.ndarray:
    """Speed-wave reflection ``r_j = tanh((ln Z_{j−1} − ln Z_j)/2)`` at every node, padded with
    zeros at the two ends (shape ``(N + 1,)``).

    Parameters
    ----------
    log_impedance : numpy.ndarray, shape (N,)
        ``ln Z`` of the cells (any reference) [-].
    """
    theta = np.asarray(log_impedance, dtype=float)
    refl = np.zeros(theta.size + 1)
    refl[1:-1] = np.tanh(0.5 * (theta[:-1] - theta[1:]))
    return refl


def reflection_gradient_to_log_impedance(refl: np.ndarray, d_refl: np.ndarray) -> np.ndarray:
    """Chain rule from ``∂L/∂r_j`` to ``∂L/∂ln Z_k``: ``∂r_j/∂ln Z_{j−1} = (1 − r_j²)/2 =
    −∂r_j/∂ln Z_j``.

    Parameters
    ----------
    refl : numpy.ndarray, shape (N + 1,)
        :func:`reflection_coefficients`.
    d_refl : numpy.ndarray, shape (N + 1,)
        ``∂L/∂r_j`` (:func:`adjoint`).

    Returns
    -------
    numpy.ndarray, shape (N,)
    """
    inner = 0.5 * (1.0 - refl[1:-1] ** 2) * d_refl[1:-1]
    out = np.zeros(refl.size - 1)
    out[:-1] += inner
    out[1:] -= inner
    return out


def checkpoint_interval(n_steps: int) -> int:
    """Checkpoint spacing ``⌈√K⌉`` for ``K`` steps (memory ``O(N √K)``) [steps].

    Parameters
    ----------
    n_steps : int
        Steps of the run.
    """
    return max(1, math.ceil(math.sqrt(max(n_steps, 1))))


def forward_numpy(refl, kappa, free, x) -> np.ndarray:
    """:func:`forward` vectorised over the nodes in numpy, a loop over the steps only: the
    benchmark's baseline and an independent implementation for the tests.

    Parameters
    ----------
    refl, kappa, free, x
        As :func:`forward`.

    Returns
    -------
    numpy.ndarray, shape (K + 1,)
    """
    refl = np.asarray(refl, dtype=float)
    x = np.asarray(x, dtype=float)
    n = refl.size - 1
    r = refl[1:n]
    a = np.zeros(n)
    b = np.zeros(n + 1)
    y = np.empty(x.size)
    a[0] = x[0]
    y[0] = x[0]
    end = 2.0 * kappa - 1.0 if free else -1.0
    for s in range(1, x.size):
        alpha = a[:-1]
        beta = b[2:]
        w = kappa * ((1.0 + r) * alpha + (1.0 - r) * beta)
        new_a = np.empty(n)
        new_b = np.zeros(n + 1)
        new_a[0] = x[s] - b[1]
        new_a[1:] = w - beta
        new_b[1:n] = w - alpha
        new_b[n] = end * a[n - 1]
        y[s] = x[s] - 2.0 * b[1]
        a, b = new_a, new_b
    return y


__all__ = [
    "adjoint",
    "checkpoint_interval",
    "forward",
    "forward_checkpointed",
    "forward_numpy",
    "reflection_coefficients",
    "reflection_gradient_to_log_impedance",
]
