"""The fitting loop of :func:`drillwave.imaging.inversion.invert_impedance`: the discretised
objective with its adjoint gradient (:class:`_Problem`), L-BFGS-B over growing time windows
(:func:`fit`) and the constants of the fit. The method is described in
:mod:`drillwave.imaging.inversion` and ``docs/models/imaging.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from drillwave.imaging import mass_coordinate as _mc

TV_SMOOTHING = 0.01
"""``δ`` of the smoothed total variation ``√(d² + δ²)`` [-]: differences of ln Z much larger
than 1 % count by their size, smaller ones quadratically (a differentiable TV)."""

WEIGHT_FACTOR = {"tv": 1e-3, "tikhonov": 1e-2, "none": 0.0}
"""``f`` of the weight rule ``λ = f · J_data(uniform)`` per regularisation (module docstring)."""

CONTINUATION_START = 2.0
"""The first window of the continuation in time: this many two-way travel times [-]."""

CONTINUATION_GROWTH = 2.0
"""Each window of the continuation is this much longer than the last [-]."""

STALL_ITERATIONS = 20
"""A window's fit ends when its objective fell by less than :data:`STALL_FRACTION` of itself
over this many iterations (the slow polishing of a fit that no longer changes the map)."""

STALL_FRACTION = 0.01
"""See :data:`STALL_ITERATIONS` [-]."""


class _Problem:
    """The discretised fit: interpolation operators, objective and adjoint gradient."""

    def __init__(self, t, x, y, tau, n, bottom, scale, reg, free_mask, kappa_fixed, hold):
        self.n = n
        self.tau = tau
        self.free_bottom = bottom == "free"
        k = int(math.ceil(t[-1] / tau - 1e-9)) + 1
        self.steps = np.arange(k + 1) * tau
        if hold == "linear":
            self.x = np.interp(self.steps, t, x)
        else:  # "previous": each sample held until the next (a logged set point)
            dt = t[1] - t[0]
            self.x = x[np.minimum(np.floor(self.steps / dt + 1e-9).astype(np.int64), t.size - 1)]
        pos = t / tau
        idx = np.minimum(np.floor(pos).astype(np.int64), k - 1)
        self.idx = idx
        self.w = pos - idx
        self.y = y
        self.energy = float(np.sum((self.y - self.y.mean()) ** 2))
        self.known_scale = scale
        self.reg = reg
        self.weight = 0.0
        self.free = free_mask
        self.kappa_fixed = kappa_fixed
        self.normal = 1.0
        self.every = _mc.checkpoint_interval(self.steps.size)

    def theta(self, p):
        theta = np.zeros(self.n)
        theta[self.free] = p[: int(self.free.sum())]
        return theta

    def kappa(self, p, fit_decay):
        """``κ = 1/(1 + γτ)``; the fitted parameter is ``γ N τ``, the decay over one way."""
        return 1.0 / (1.0 + p[-1] / self.n) if fit_decay else self.kappa_fixed

    def sample(self, y_steps):
        return (1.0 - self.w) * y_steps[self.idx] + self.w * y_steps[self.idx + 1]

    def unsample(self, g_rec):
        size = self.steps.size
        return np.bincount(self.idx, (1.0 - self.w) * g_rec, size) + np.bincount(
            self.idx + 1, self.w * g_rec, size
        )

    def fit_linear(self, yhat):
        """Impedance scale and torque offset minimising the misfit for a model output."""
        if self.known_scale is not None:
            scale = self.known_scale
        else:
            centred = yhat - yhat.mean()
            denom = float(np.sum(centred * centred))  # not @: BLAS threads cost more here
            scale = float(np.sum(centred * self.y)) / denom if denom > 0 else 0.0
        offset = float(np.mean(self.y - scale * yhat))
        return scale, offset

    def regulariser(self, theta):
        d = np.diff(theta)
        if self.reg == "tv":
            root = np.sqrt(d * d + TV_SMOOTHING**2)
            value, dd = float(np.sum(root - TV_SMOOTHING)), d / root
        elif self.reg == "tikhonov":
            value, dd = float(np.sum(d * d)), 2.0 * d
        else:
            return 0.0, np.zeros_like(theta)
        grad = np.zeros_like(theta)
        grad[:-1] -= dd
        grad[1:] += dd
        return value, grad

    def data_misfit(self, theta, kappa):
        """(J_data, scale, offset, modelled torque at the record's samples)."""
        yhat = self.sample(
            _mc.forward(_mc.reflection_coefficients(theta), kappa, self.free_bottom, self.x)
        )
        scale, offset = self.fit_linear(yhat)
        resid = self.y - scale * yhat - offset
        return float(np.sum(resid * resid)) / self.energy, scale, offset, scale * yhat + offset

    def evaluate(self, p, fit_decay):
        """Objective and gradient with respect to the free parameters."""
        theta = self.theta(p)
        kappa = self.kappa(p, fit_decay)
        refl = _mc.reflection_coefficients(theta)
        y_steps, saved_a, saved_b = _mc.forward_checkpointed(
            refl, kappa, self.free_bottom, self.x, self.every
        )
        yhat = self.sample(y_steps)
        scale, offset = self.fit_linear(yhat)
        resid = self.y - scale * yhat - offset
        data = float(np.sum(resid * resid)) / self.energy
        g_steps = self.unsample(-2.0 * scale * resid / self.energy)
        d_refl, d_kappa = _mc.adjoint(
            refl, kappa, self.free_bottom, self.x, g_steps, self.every, saved_a, saved_b
        )
        grad_theta = _mc.reflection_gradient_to_log_impedance(refl, d_refl)
        reg_value, reg_grad = self.regulariser(theta)
        grad_theta = grad_theta + self.weight * reg_grad
        grad = grad_theta[self.free]
        if fit_decay:
            grad = np.append(grad, d_kappa * (-kappa * kappa / self.n))
        value = (data + self.weight * reg_value) * self.normal
        grad = grad * self.normal
        return value, grad


class _Monitor:
    """L-BFGS-B's callback: the whole record's L2 misfit after each iteration, and the stall
    rule (:data:`STALL_ITERATIONS`)."""

    def __init__(self, full, fit_decay, history):
        self.full = full
        self.fit_decay = fit_decay
        self.history = history
        self.values: list[float] = []
        self.stalled = False

    def __call__(self, intermediate_result):
        full = self.full
        params = np.asarray(intermediate_result.x, dtype=float)
        data = full.data_misfit(full.theta(params), full.kappa(params, self.fit_decay))[0]
        self.history.append(math.sqrt(data * full.energy))
        values = self.values
        values.append(float(intermediate_result.fun))
        if len(values) > STALL_ITERATIONS:
            gain = values[-1 - STALL_ITERATIONS] - values[-1]
            if gain < STALL_FRACTION * values[-1]:
                self.stalled = True
                raise StopIteration


@dataclass(frozen=True)
class Settings:
    """What every grid of one inversion shares (the arguments of ``invert_impedance``).

    Attributes
    ----------
    speed : float
        Wave speed [m/s].
    bottom : {'free', 'fixed'}
        The model's bottom end.
    scale : float or None
        Known ``Z_1`` [N·m·s/rad], or None to fit it.
    regularisation : {'tv', 'tikhonov', 'none'}
        Penalty on the differences of ln Z.
    weight : float or None
        ``λ``, or None for the weight rule.
    log_bounds : (float, float)
        Bounds on ln(Z/Z_1).
    fit_decay : bool
        Whether the decay rate is fitted.
    iterations : int
        Most L-BFGS-B iterations per window.
    ftol : float
        L-BFGS-B's relative tolerance.
    continuation : bool
        Whether to fit growing windows.
    hold : {'linear', 'previous'}
        How the input is read between samples.
    """

    speed: float
    bottom: str
    scale: float | None
    regularisation: str
    weight: float | None
    log_bounds: tuple
    fit_decay: bool
    iterations: int
    ftol: float
    continuation: bool
    hold: str


@dataclass(frozen=True)
class Fit:
    """One grid fitted.

    Attributes
    ----------
    theta : numpy.ndarray
        ln(Z/Z_1) per cell.
    kappa : float
        The nodes' damping factor.
    decay_rate_1_s : float
        γ [1/s].
    weight : float
        ``λ`` of the last window.
    windows : tuple of float
        Ends of the windows [s].
    n_iterations, n_evaluations : int
        Summed over the windows.
    found : scipy.optimize.OptimizeResult
        The last window's optimiser result.
    stalled : bool
        Whether the last window ended by the stall rule.
    full : _Problem
        The whole record on this grid.
    """

    theta: np.ndarray
    kappa: float
    decay_rate_1_s: float
    weight: float
    windows: tuple
    n_iterations: int
    n_evaluations: int
    found: object
    stalled: bool
    full: object


def fit(t, x, y, n, cell, free, theta0, gamma0, settings, history) -> Fit:
    """Fit one grid of ``n`` cells of ``cell`` [m] over growing windows of the record.

    Parameters
    ----------
    t, x, y : numpy.ndarray
        Record times from 0 [s], input from its first sample [rad/s], output [N·m].
    n : int
        Cells.
    cell : float
        Cell length [m].
    free : numpy.ndarray of bool
        Cells whose impedance is fitted.
    theta0 : numpy.ndarray
        Starting ln(Z/Z_1) per cell (held cells are 0).
    gamma0 : float
        Starting (or fixed) decay rate [1/s].
    settings : Settings
        The shared arguments.
    history : list of float
        The record's L2 misfit [N·m] is appended to it at the start and after every
        iteration.

    Returns
    -------
    Fit
    """
    from scipy.optimize import minimize

    tau = cell / settings.speed
    kappa_fixed = 1.0 / (1.0 + gamma0 * tau)
    fit_decay = settings.fit_decay

    def problem_until(t_end):
        m = int(np.searchsorted(t, t_end * (1 + 1e-12), side="right"))
        return _Problem(
            t[:m],
            x[:m],
            y[:m],
            tau,
            n,
            settings.bottom,
            settings.scale,
            settings.regularisation,
            free,
            kappa_fixed,
            settings.hold,
        )

    full = problem_until(t[-1])
    windows = [t[-1]]
    if settings.continuation:
        first = CONTINUATION_START * 2.0 * n * tau
        windows = [first * CONTINUATION_GROWTH**k for k in range(64)]
        windows = [w for w in windows if w < t[-1] / CONTINUATION_GROWTH**0.5] + [t[-1]]
    low, high = settings.log_bounds
    p = np.clip(np.asarray(theta0, dtype=float)[free], low, high)
    box = [(low, high)] * p.size
    if fit_decay:
        p = np.append(p, gamma0 * tau * n)
        box.append((0.0, 10.0))
    history.append(
        math.sqrt(full.data_misfit(full.theta(p), full.kappa(p, fit_decay))[0] * full.energy)
    )
    iterations = evaluations = 0
    found = None
    stalled = False
    weight = 0.0
    for t_end in windows:
        problem = full if t_end == t[-1] else problem_until(t_end)
        if problem.energy <= 0:
            continue
        start_data, *_ = problem.data_misfit(problem.theta(p), problem.kappa(p, fit_decay))
        if settings.regularisation == "none":
            problem.weight = 0.0
        elif settings.weight is None:
            uniform, *_ = problem.data_misfit(np.zeros(n), kappa_fixed)
            problem.weight = WEIGHT_FACTOR[settings.regularisation] * uniform
        else:
            problem.weight = settings.weight
        weight = problem.weight
        problem.normal = 1.0 / max(start_data, 1e-300)  # J / J_start: ftol relative to it

        def objective(params, problem=problem):
            return problem.evaluate(np.asarray(params, dtype=float), fit_decay)

        monitor = _Monitor(full, fit_decay, history)
        found = minimize(
            objective,
            p,
            jac=True,
            method="L-BFGS-B",
            bounds=box,
            callback=monitor,
            options={
                "maxiter": settings.iterations,
                "ftol": settings.ftol,
                "gtol": 1e-12,
                "maxcor": 20,
            },
        )
        stalled = monitor.stalled
        p = np.asarray(found.x, dtype=float)
        iterations += int(found.nit)
        evaluations += int(found.nfev)
    kappa = full.kappa(p, fit_decay)
    return Fit(
        theta=full.theta(p),
        kappa=kappa,
        decay_rate_1_s=(1.0 / kappa - 1.0) / tau,
        weight=weight,
        windows=tuple(float(w) for w in windows),
        n_iterations=iterations,
        n_evaluations=evaluations,
        found=found,
        stalled=stalled,
        full=full,
    )


__all__ = [
    "CONTINUATION_GROWTH",
    "CONTINUATION_START",
    "STALL_FRACTION",
    "STALL_ITERATIONS",
    "TV_SMOOTHING",
    "WEIGHT_FACTOR",
    "Fit",
    "Settings",
    "fit",
]
