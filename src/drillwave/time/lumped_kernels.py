"""Compiled kernels and exact discretisations of the lumped model's time stepping.

Used by :class:`drillwave.time.lumped_system.LumpedModel`: a batched tridiagonal solver for
``G(s)`` and the two exact marches of :meth:`~drillwave.time.lumped_system.LumpedModel.simulate`
(dense ``e^{AΔt}``, or modal ``e^{λΔt}``), each a numba loop with no Python per step.
"""

from __future__ import annotations

import numpy as np
import scipy.linalg
from numba import njit

from drillwave.errors import InputError

MAX_MODAL_CONDITION = 1e6
"""Largest condition number of the eigenvector matrix for modal stepping (its rounding error
is about this times machine precision); ``auto`` steps densely above it."""


@njit(cache=True)
def tridiagonal_solve(lower, diag, upper, rhs):  # pragma: no cover - compiled
    """Solve ``T_k x_k = b_k`` for a batch of complex tridiagonal systems.

    Gaussian elimination with partial pivoting, the algorithm of LAPACK ``zgtsv``; the inputs
    are not modified.

    Parameters
    ----------
    lower : ndarray, complex, shape (ns, n−1)
        Subdiagonals.
    diag : ndarray, complex, shape (ns, n)
        Diagonals.
    upper : ndarray, complex, shape (ns, n−1)
        Superdiagonals.
    rhs : ndarray, complex, shape (ns, n, nrhs)
        Right-hand sides.

    Returns
    -------
    x : ndarray, complex, shape (ns, n, nrhs)
        Solutions (undefined where ``ok`` is False).
    ok : ndarray of bool, shape (ns,)
        False where the system is exactly singular.
    """
    ns, n = diag.shape
    nrhs = rhs.shape[2]
    x = rhs.copy()
    ok = np.ones(ns, dtype=np.bool_)
    dl = lower.copy()
    d = diag.copy()
    du = upper.copy()
    for k in range(ns):
        for i in range(n - 1):
            if abs(d[k, i]) >= abs(dl[k, i]):
                if d[k, i] == 0:
                    ok[k] = False
                    break
                fact = dl[k, i] / d[k, i]
                d[k, i + 1] -= fact * du[k, i]
                for j in range(nrhs):
                    x[k, i + 1, j] -= fact * x[k, i, j]
                dl[k, i] = 0.0
            else:
                fact = d[k, i] / dl[k, i]
                d[k, i] = dl[k, i]
                temp = d[k, i + 1]
                d[k, i + 1] = du[k, i] - fact * temp
                if i < n - 2:
                    dl[k, i] = du[k, i + 1]
                    du[k, i + 1] = -fact * dl[k, i]
                else:
                    dl[k, i] = 0.0
                du[k, i] = temp
                for j in range(nrhs):
                    temp = x[k, i, j]
                    x[k, i, j] = x[k, i + 1, j]
                    x[k, i + 1, j] = temp - fact * x[k, i + 1, j]
        if not ok[k] or d[k, n - 1] == 0:
            ok[k] = False
            continue
        for j in range(nrhs):
            x[k, n - 1, j] /= d[k, n - 1]
            if n > 1:
                x[k, n - 2, j] = (x[k, n - 2, j] - du[k, n - 2] * x[k, n - 1, j]) / d[k, n - 2]
            for i in range(n - 3, -1, -1):
                x[k, i, j] = (
                    x[k, i, j] - du[k, i] * x[k, i + 1, j] - dl[k, i] * x[k, i + 2, j]
                ) / d[k, i]
    return x, ok


@njit(cache=True)
def step_dense(ad, b0, b1, c, dd, u, z0):  # pragma: no cover - compiled
    """March ``z_{k+1} = Ad z_k + B0 u_k + B1 u_{k+1}``, ``y_k = C z_k + D u_k``.

    Parameters
    ----------
    ad : ndarray, shape (nz, nz)
        ``e^{AΔt}``.
    b0, b1 : ndarray, shape (nz, ni)
        Input matrices of the samples at the start and the end of each step.
    c : ndarray, shape (ny, nz)
        Output matrix.
    dd : ndarray, shape (ny, ni)
        Feedthrough.
    u : ndarray, shape (nt, ni)
        Input samples.
    z0 : ndarray, shape (nz,)
        State at the first sample.

    Returns
    -------
    y : ndarray, shape (nt, ny)
        Outputs at the samples.
    z : ndarray, shape (nz,)
        State at the last sample.
    """
    nt, ni = u.shape
    nz = ad.shape[0]
    ny = c.shape[0]
    y = np.empty((nt, ny))
    z = z0.copy()
    znew = np.empty(nz)
    for k in range(nt):
        for i in range(ny):
            acc = 0.0
            for j in range(nz):
                acc += c[i, j] * z[j]
            for j in range(ni):
                acc += dd[i, j] * u[k, j]
            y[k, i] = acc
        if k == nt - 1:
            break
        for i in range(nz):
            acc = 0.0
            for j in range(nz):
                acc += ad[i, j] * z[j]
            for j in range(ni):
                acc += b0[i, j] * u[k, j] + b1[i, j] * u[k + 1, j]
            znew[i] = acc
        for i in range(nz):
            z[i] = znew[i]
    return y, z


@njit(cache=True)
def step_modal(mult, b0, b1, cm, dd, u, xi0):  # pragma: no cover - compiled
    """The march in modal coordinates: ``ξ_{k+1} = μ ξ_k + B0 u_k + B1 u_{k+1}`` with
    diagonal ``μ = e^{λΔt}``, ``y_k = Re(Cm ξ_k) + D u_k`` (of each conjugate pair one mode,
    its weight 2 folded into ``Cm``).

    Parameters
    ----------
    mult : ndarray, complex, shape (nm,)
        ``e^{λΔt}`` per mode.
    b0, b1 : ndarray, complex, shape (nm, ni)
        Modal input matrices of the samples at the start and the end of each step.
    cm : ndarray, complex, shape (ny, nm)
        Modal output matrix.
    dd : ndarray, shape (ny, ni)
        Feedthrough.
    u : ndarray, shape (nt, ni)
        Input samples.
    xi0 : ndarray, complex, shape (nm,)
        Modal state at the first sample.

    Returns
    -------
    y : ndarray, shape (nt, ny)
        Outputs at the samples.
    xi : ndarray, complex, shape (nm,)
        Modal state at the last sample.
    """
    nt, ni = u.shape
    nm = mult.size
    ny = cm.shape[0]
    y = np.empty((nt, ny))
    xi = xi0.copy()
    for k in range(nt):
        for i in range(ny):
            acc = 0.0
            for j in range(nm):
                acc += (cm[i, j] * xi[j]).real
            for j in range(ni):
                acc += dd[i, j] * u[k, j]
            y[k, i] = acc
        if k == nt - 1:
            break
        for i in range(nm):
            acc = mult[i] * xi[i]
            for j in range(ni):
                acc += b0[i, j] * u[k, j] + b1[i, j] * u[k + 1, j]
            xi[i] = acc
    return y, xi


def phi(x: np.ndarray, order: int) -> np.ndarray:
    """``φ_1(x) = (eˣ − 1)/x`` or ``φ_2(x) = (eˣ − 1 − x)/x²``, the hold integrals of one mode.

    Taylor series where ``|x| < 0.1`` (no cancellation; 12 terms, truncation below 1e-20),
    ``expm1`` elsewhere.

    Parameters
    ----------
    x : ndarray, complex
        ``λ Δt``.
    order : {1, 2}
        Which function.
    """
    small = np.abs(x) < 0.1
    xs = np.where(small, x, 0.0)
    series = np.zeros_like(x)
    term = np.ones_like(x) / (1.0 if order == 1 else 2.0)
    for k in range(12):
        series = series + term
        term = term * xs / (k + order + 1)
    xl = np.where(small, 1.0, x)
    with np.errstate(invalid="ignore", over="ignore"):
        direct = np.expm1(xl) / xl if order == 1 else (np.expm1(xl) - xl) / xl**2
    return np.where(small, series, direct)


def modal_discretisation(a, b, c, dt: float, hold: str):
    """Modal form of the exact discretisation (:func:`step_modal`).

    ``A = V Λ V⁻¹``; per mode ``μ = e^{λΔt}``, ``Γ_0 = Δt φ_1(λΔt) β``, ``Γ_1 = Δt φ_2(λΔt) β``
    with ``β = V⁻¹ B`` (``Γ_1 = 0`` for a zero-order hold). Of each complex-conjugate pair only
    the mode with ``Im λ > 0`` is kept and its output weighted by 2.

    Parameters
    ----------
    a : ndarray, shape (nz, nz)
        State matrix.
    b : ndarray, shape (nz, ni)
        Input matrix.
    c : ndarray, shape (ny, nz)
        Output matrix.
    dt : float
        Step [s].
    hold : {'zoh', 'foh'}
        Input between samples.

    Returns
    -------
    tuple or None
        ``(mult, b0, b1, cm, vec, keep, weight)``: the arrays of :func:`step_modal`, the
        eigenvectors ``V``, the kept modes and their weights; None when ``V``'s condition
        number exceeds :data:`MAX_MODAL_CONDITION`.
    """
    lam, vec = np.linalg.eig(a)
    if not np.all(np.isfinite(vec)):
        return None
    condition = np.linalg.cond(vec)
    if not np.isfinite(condition) or condition > MAX_MODAL_CONDITION:
        return None
    keep = np.flatnonzero(lam.imag >= 0)
    weight = np.where(lam[keep].imag > 0, 2.0, 1.0)
    beta = np.linalg.solve(vec, b.astype(complex))[keep]
    x = lam[keep] * dt
    g0 = dt * phi(x, 1)
    g1 = dt * phi(x, 2) if hold == "foh" else np.zeros_like(x)
    b0 = np.ascontiguousarray((g0 - g1)[:, None] * beta)
    b1 = np.ascontiguousarray(g1[:, None] * beta)
    cm = np.ascontiguousarray((c @ vec[:, keep]) * weight[None, :])
    return np.exp(x), b0, b1, cm, vec, keep, weight


def dense_discretisation(a, b, dt: float, hold: str):
    """``(Ad, B0, B1)`` with ``z_{k+1} = Ad z_k + B0 u_k + B1 u_{k+1}``, exact for the hold.

    One :func:`scipy.linalg.expm` of the augmented matrix ``[[AΔt, BΔt, 0], [0, 0, I], [0, 0,
    0]]`` gives ``e^{AΔt}``, ``Γ_0 = ∫ e^{Aσ} dσ B`` and ``Γ_1`` (the ramp's), so that
    ``B0 = Γ_0 − Γ_1``, ``B1 = Γ_1`` (``B1 = 0`` for a zero-order hold).

    Parameters
    ----------
    a : ndarray, shape (nz, nz)
        State matrix.
    b : ndarray, shape (nz, ni)
        Input matrix.
    dt : float
        Step [s].
    hold : {'zoh', 'foh'}
        Input between samples.
    """
    nz, nw = b.shape
    if hold == "zoh":
        aug = np.zeros((nz + nw, nz + nw))
        aug[:nz, :nz] = a * dt
        aug[:nz, nz:] = b * dt
        e = scipy.linalg.expm(aug)
        return e[:nz, :nz].copy(), e[:nz, nz:].copy(), np.zeros((nz, nw))
    aug = np.zeros((nz + 2 * nw, nz + 2 * nw))
    aug[:nz, :nz] = a * dt
    aug[:nz, nz : nz + nw] = b * dt
    aug[nz : nz + nw, nz + nw :] = np.eye(nw)
    e = scipy.linalg.expm(aug)
    gamma0, gamma1 = e[:nz, nz : nz + nw], e[:nz, nz + nw :]
    return e[:nz, :nz].copy(), np.ascontiguousarray(gamma0 - gamma1), gamma1.copy()


def numeric_array(value, parameter: str, dtype=float) -> np.ndarray:
    """``value`` as a numpy array of ``dtype``, or an InputError naming ``parameter``.

    Parameters
    ----------
    value : array_like
        What the caller gave.
    parameter : str
        The argument's name.
    dtype : type
        ``float`` or ``complex``.
    """
    try:
        return np.asarray(value, dtype=dtype)
    except (TypeError, ValueError):
        message = f"{parameter} must be numbers, got {value!r}"
        raise InputError(message, parameter=parameter) from None


def time_axis(time_s) -> np.ndarray:
    """``time_s`` as an array of equally spaced, increasing sample times [s], else InputError.

    Parameters
    ----------
    time_s : array_like, shape (nt,)
        At least 2 finite times, the steps equal to 1e-9 of the largest time.
    """
    t = numeric_array(time_s, "time_s")
    if t.ndim != 1 or t.size < 2 or not np.all(np.isfinite(t)):
        raise InputError("time_s must be at least 2 finite sample times", parameter="time_s")
    dt = np.diff(t)
    if np.any(dt <= 0) or np.max(np.abs(dt - dt[0])) > 1e-9 * max(dt[0], abs(t[-1])):
        raise InputError(
            "time_s must be equally spaced and increasing (resample the input first)",
            parameter="time_s",
        )
    return t
