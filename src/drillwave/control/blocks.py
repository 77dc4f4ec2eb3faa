"""Blocks of the top-drive chain (Shor 2016 §5.2, Fig. 5.2/5.7/5.14), each with its frequency
response and the discrete step the compiled chain (:mod:`drillwave.control.chain`) uses.

Frequency responses are vectorised over the Laplace variable ``s`` (a numpy complex array;
``s = 2πi f`` for a frequency response, eq. 5.38). The filters follow the corrected forms of
Shor (2016) eq. 5.6/5.7/5.9, which the text prints swapped:

- low pass ``LP(s) = 1/(1 + s/ω_c)``, high pass ``HP(s) = s/(s + ω_c)``;
- delay ``exp(−s τ)`` (eq. 5.8); VFD ``LP(s)·exp(−s t_vfd)`` (eq. 5.9 corrected);
- PID ``kp + ki/s + kd s`` (eq. 5.3); second-order PI ``cf (a1 s + a2)/s · (b1 s + b2)/s``
  (eq. 5.23).

Discretisation. Every linear block is stepped with the **first-order-hold (triangle) equivalent**
of its transfer function: the input is taken as linear between two samples and the block's
differential equation is solved exactly over the step. For the first-order filter
``dy/dt = ω_c (u − y)``, with ``h = ω_c Δt`` and ``a = e^{−h}``::

    y_n = a y_{n−1} + b0 u_n + b1 u_{n−1},   b1 = (1 − a − a h)/h,   b0 = 1 − a − b1

(the high pass is ``u − LP(u)``); the integrator ``1/s`` is the trapezoid rule, ``1/s²`` its
exact FOH form ``x2_n = x2_{n−1} + Δt x1_{n−1} + Δt² (2 e_{n−1} + e_n)/6``; the derivative of
a PID is the backward difference ``(e_n − e_{n−1})/Δt``. A delay is a ring buffer read with
linear interpolation between the two samples around ``t − τ``, so a 2 ms delay is 2 ms at any
step (not rounded to it), and a ramp comes out exactly delayed. Each block is therefore exact
for piecewise-linear inputs (what ``scipy.signal.lsim`` assumes between samples) and stable
at any step (``0 < a < 1``). The torque limiter exists in time only.

The ``*_step`` functions are numba-compiled and called from inside the chain's compiled step;
the blocks' ``simulate`` methods run the same steps over a whole series (for checks).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from drillwave.errors import InputError, number_argument

# ---------------------------------------------------------------------------------------------
# Discrete steps (compiled; shared with the chain)


def first_order_coefficients(cutoff_rad_s: float, dt_s: float) -> tuple[float, float, float]:
    """The FOH coefficients ``(a, b0, b1)`` of the low pass ``1/(1 + s/ω_c)`` at step ``dt_s``.

    ``y_n = a y_{n−1} + b0 u_n + b1 u_{n−1}`` (module docstring). An infinite cutoff (no
    filter) gives ``(0, 1, 0)``, a cutoff of 0 (a filter that passes nothing) ``(1, 0, 0)``.

    Parameters
    ----------
    cutoff_rad_s : float
        Cutoff ω_c [rad/s], 0 to inf.
    dt_s : float
        Step Δt [s], > 0.

    Returns
    -------
    tuple of float
        ``(a, b0, b1)``.
    """
    if math.isinf(cutoff_rad_s):
        return 0.0, 1.0, 0.0
    h = cutoff_rad_s * dt_s
    if h == 0.0:
        return 1.0, 0.0, 0.0
    a = math.exp(-h)
    one_minus_a = -math.expm1(-h)
    if h < 1e-4:  # series of (1 − a − a h)/h, free of cancellation
        b1 = h / 2.0 - h * h / 3.0 + h**3 / 8.0
    else:
        b1 = (one_minus_a - a * h) / h
    return a, one_minus_a - b1, b1


@njit(cache=True)
def first_order_step(a, b0, b1, y_prev, u_prev, u):
    """One FOH step of a first-order low pass: ``a y_prev + b0 u + b1 u_prev``.

    Parameters
    ----------
    a, b0, b1 : float
        Coefficients from :func:`first_order_coefficients`.
    y_prev : float
        The previous output.
    u_prev : float
        The previous input.
    u : float
        The input now.

    Returns
    -------
    float
        The output now.
    """
    return a * y_prev + b0 * u + b1 * u_prev


@njit(cache=True)
def delay_step(buffers, row, position, steps, fraction, u):
    """Write ``u`` at ``position`` of a ring buffer row and read it ``steps + fraction`` steps ago.

    The value is interpolated linearly between the samples ``steps`` and ``steps + 1`` back:
    ``(1 − fraction)·x[n − steps] + fraction·x[n − steps − 1]``; the row must be at least
    ``steps + 2`` long. The caller advances ``position`` once per step for all rows.

    Parameters
    ----------
    buffers : float64[:, :]
        Ring buffers, one row per delay (zeros: at rest).
    row : int
        The delay's row.
    position : int
        Where the sample of this step goes, 0 ≤ position < buffers.shape[1].
    steps : int
        Whole steps of the delay, floor(τ/Δt).
    fraction : float
        The rest, τ/Δt − steps, in [0, 1).
    u : float
        The input now.

    Returns
    -------
    float
        The input τ ago.
    """
    buffers[row, position] = u
    if steps == 0 and fraction == 0.0:
        return u
    i0 = position - steps
    if i0 < 0:
        i0 += buffers.shape[1]
    i1 = i0 - 1
    if i1 < 0:
        i1 += buffers.shape[1]
    return (1.0 - fraction) * buffers[row, i0] + fraction * buffers[row, i1]


@njit(cache=True)
def pid_step(kp, ki, kd, integral, e_prev, e, dt, limit):
    """One step of a PID with conditional-integration anti-windup (clamping).

    The integral of the error grows by the trapezoid rule; when the output before the limit
    ``kp e + ki I + kd (e − e_prev)/Δt`` is beyond ``±limit`` and the new integration would
    push it further out, the integral holds its previous value. The output is clipped to
    ``±limit``.

    Parameters
    ----------
    kp, ki, kd : float
        Gains [N·m·s/rad, N·m/rad, N·m·s²/rad].
    integral : float
        ∫e dt so far [rad].
    e_prev : float
        The previous error [rad/s].
    e : float
        The error now [rad/s].
    dt : float
        Step [s].
    limit : float
        Output limit [N·m] (inf: none).

    Returns
    -------
    tuple of float
        ``(output [N·m], new integral [rad])``.
    """
    trial = integral + 0.5 * dt * (e + e_prev)
    direct = kp * e + kd * (e - e_prev) / dt
    u = direct + ki * trial
    if (u > limit and trial > integral) or (u < -limit and trial < integral):
        trial = integral
        u = direct + ki * trial
    if u > limit:
        u = limit
    elif u < -limit:
        u = -limit
    return u, trial


@njit(cache=True)
def pi2_step(k0, k1, k2, x1, x2, e_prev, e, dt, limit):
    """One step of the second-order PI ``k0 + k1/s + k2/s²`` with clamping anti-windup.

    ``k0 = cf a1 b1``, ``k1 = cf (a1 b2 + a2 b1)``, ``k2 = cf a2 b2`` (Shor 2016 eq. 5.23
    expanded); ``x1 = ∫e`` (trapezoid), ``x2 = ∫x1`` (exact for a piecewise-linear error).
    Both integrals hold when the output is beyond ``±limit`` and they would push it further.

    Parameters
    ----------
    k0, k1, k2 : float
        Coefficients [N·m·s/rad, N·m/rad, N·m/(rad·s)].
    x1, x2 : float
        The integrals so far.
    e_prev, e : float
        The previous error and the error now [rad/s].
    dt : float
        Step [s].
    limit : float
        Output limit [N·m] (inf: none).

    Returns
    -------
    tuple of float
        ``(output [N·m], new x1, new x2)``.
    """
    n1 = x1 + 0.5 * dt * (e + e_prev)
    n2 = x2 + dt * x1 + dt * dt * (2.0 * e_prev + e) / 6.0
    u = k0 * e + k1 * n1 + k2 * n2
    push = k1 * (n1 - x1) + k2 * (n2 - x2)
    if (u > limit and push > 0.0) or (u < -limit and push < 0.0):
        n1, n2 = x1, x2
        u = k0 * e + k1 * n1 + k2 * n2
    if u > limit:
        u = limit
    elif u < -limit:
        u = -limit
    return u, n1, n2


@njit(cache=True)
def _first_order_series(a, b0, b1, u):
    y = np.empty_like(u)
    y_prev = 0.0
    u_prev = 0.0
    for n in range(u.size):
        y_prev = first_order_step(a, b0, b1, y_prev, u_prev, u[n])
        u_prev = u[n]
        y[n] = y_prev
    return y


@njit(cache=True)
def _delay_series(steps, fraction, u):
    buffers = np.zeros((1, steps + 2))
    y = np.empty_like(u)
    width = steps + 2
    for n in range(u.size):
        y[n] = delay_step(buffers, 0, n % width, steps, fraction, u[n])
    return y


@njit(cache=True)
def _pid_series(kp, ki, kd, e, dt, limit):
    y = np.empty_like(e)
    integral = 0.0
    e_prev = 0.0
    for n in range(e.size):
        y[n], integral = pid_step(kp, ki, kd, integral, e_prev, e[n], dt, limit)
        e_prev = e[n]
    return y


@njit(cache=True)
def _pi2_series(k0, k1, k2, e, dt, limit):
    y = np.empty_like(e)
    x1 = 0.0
    x2 = 0.0
    e_prev = 0.0
    for n in range(e.size):
        y[n], x1, x2 = pi2_step(k0, k1, k2, x1, x2, e_prev, e[n], dt, limit)
        e_prev = e[n]
    return y


def delay_steps(delay_s: float, dt_s: float) -> tuple[int, float]:
    """A delay as whole steps and the fraction of a step: ``τ/Δt = steps + fraction``.

    Parameters
    ----------
    delay_s : float
        Delay τ [s], ≥ 0.
    dt_s : float
        Step Δt [s], > 0.

    Returns
    -------
    tuple
        ``(steps, fraction)`` with ``0 ≤ fraction < 1``; a ratio within 1e-9 of a whole
        number is that number.
    """
    ratio = delay_s / dt_s
    whole = round(ratio)
    if abs(ratio - whole) <= 1e-9 * max(1.0, ratio):
        return int(whole), 0.0
    steps = math.floor(ratio)
    return int(steps), float(ratio - steps)


# ---------------------------------------------------------------------------------------------
# The blocks


def _as_s(s) -> np.ndarray:
    return np.asarray(s, dtype=complex)


def _series_input(u, dt_s, name: str = "u") -> tuple[np.ndarray, float]:
    dt = number_argument(dt_s, "dt_s", above=0.0)
    values = np.asarray(u, dtype=float)
    if values.ndim != 1 or not np.all(np.isfinite(values)):
        raise InputError(f"{name} must be a 1-D array of finite numbers", parameter=name)
    return np.ascontiguousarray(values), dt


def cutoff_of_time_constant(time_constant_s: float) -> float:
    """The cutoff ω_c = 1/τ [rad/s] of a first-order filter's time constant τ [s].

    A time constant of 0 means no filter: an infinite cutoff.

    Parameters
    ----------
    time_constant_s : float
        τ [s], ≥ 0.
    """
    return math.inf if time_constant_s == 0 else 1.0 / time_constant_s


@dataclass(frozen=True)
class LowPass:
    """First-order low pass ``1/(1 + s/ω_c)`` (Shor 2016 eq. 5.6, corrected).

    Parameters
    ----------
    cutoff_rad_s : float
        Cutoff ω_c [rad/s]; inf: no filter (passes everything).
    """

    cutoff_rad_s: float

    @classmethod
    def from_time_constant(cls, time_constant_s: float) -> LowPass:
        """The low pass of time constant τ (ω_c = 1/τ; τ = 0: none).

        Parameters
        ----------
        time_constant_s : float
            τ [s].
        """
        return cls(cutoff_of_time_constant(time_constant_s))

    def response(self, s) -> np.ndarray:
        """``1/(1 + s/ω_c)`` at the Laplace variable(s) ``s``.

        Parameters
        ----------
        s : complex or array of complex
            Laplace variable [rad/s].
        """
        s = _as_s(s)
        if math.isinf(self.cutoff_rad_s):
            return np.ones_like(s)
        return 1.0 / (1.0 + s / self.cutoff_rad_s)

    def coefficients(self, dt_s: float) -> tuple[float, float, float]:
        """The FOH step's ``(a, b0, b1)`` (:func:`first_order_coefficients`).

        Parameters
        ----------
        dt_s : float
            Step [s].
        """
        return first_order_coefficients(self.cutoff_rad_s, dt_s)

    def simulate(self, u, dt_s: float) -> np.ndarray:
        """The discrete output for input samples ``u`` at step ``dt_s``, from rest.

        Parameters
        ----------
        u : array of float
            Input samples at t = 0, Δt, 2Δt, ... (before t = 0 the input is 0).
        dt_s : float
            Step [s].
        """
        u, dt = _series_input(u, dt_s)
        return _first_order_series(*self.coefficients(dt), u)


@dataclass(frozen=True)
class HighPass:
    """First-order high pass ``s/(s + ω_c)`` (Shor 2016 eq. 5.7, corrected), ``1 − LP``.

    Parameters
    ----------
    cutoff_rad_s : float
        Cutoff ω_c [rad/s]; 0: no filter (passes everything).
    """

    cutoff_rad_s: float

    @classmethod
    def from_time_constant(cls, time_constant_s: float) -> HighPass:
        """The high pass of time constant τ (ω_c = 1/τ; τ = 0: none, passes everything).

        Parameters
        ----------
        time_constant_s : float
            τ [s].
        """
        return cls(0.0 if time_constant_s == 0 else 1.0 / time_constant_s)

    def response(self, s) -> np.ndarray:
        """``s/(s + ω_c)`` at ``s``.

        Parameters
        ----------
        s : complex or array of complex
            Laplace variable [rad/s].
        """
        s = _as_s(s)
        if self.cutoff_rad_s == 0:
            return np.ones_like(s)
        return s / (s + self.cutoff_rad_s)

    def coefficients(self, dt_s: float) -> tuple[float, float, float]:
        """The coefficients of the complementary low pass (output ``u − LP(u)``).

        Parameters
        ----------
        dt_s : float
            Step [s].
        """
        return first_order_coefficients(self.cutoff_rad_s, dt_s)

    def simulate(self, u, dt_s: float) -> np.ndarray:
        """The discrete output for input samples ``u`` at step ``dt_s``, from rest.

        Parameters
        ----------
        u : array of float
            Input samples at t = 0, Δt, ...
        dt_s : float
            Step [s].
        """
        u, dt = _series_input(u, dt_s)
        return u - _first_order_series(*self.coefficients(dt), u)


@dataclass(frozen=True)
class Delay:
    """Pure delay ``exp(−s τ)`` (Shor 2016 eq. 5.8): a ring buffer with linear interpolation.

    Parameters
    ----------
    delay_s : float
        τ [s], ≥ 0.
    """

    delay_s: float

    def response(self, s) -> np.ndarray:
        """``exp(−s τ)`` at ``s``.

        Parameters
        ----------
        s : complex or array of complex
            Laplace variable [rad/s].
        """
        return np.exp(-_as_s(s) * self.delay_s)

    def simulate(self, u, dt_s: float) -> np.ndarray:
        """The discrete output (zeros before t = 0) for samples ``u`` at step ``dt_s``.

        Parameters
        ----------
        u : array of float
            Input samples at t = 0, Δt, ...
        dt_s : float
            Step [s].
        """
        u, dt = _series_input(u, dt_s)
        steps, fraction = delay_steps(self.delay_s, dt)
        return _delay_series(steps, fraction, u)


@dataclass(frozen=True)
class Vfd:
    """Variable frequency drive: ``LP(s)·exp(−s t_vfd)`` (Shor 2016 eq. 5.9, corrected).

    Parameters
    ----------
    cutoff_rad_s : float
        Cutoff [rad/s] (inf: none).
    delay_s : float
        t_vfd [s].
    """

    cutoff_rad_s: float
    delay_s: float = 0.0

    def response(self, s) -> np.ndarray:
        """``LP(s)·exp(−s t_vfd)`` at ``s``.

        Parameters
        ----------
        s : complex or array of complex
            Laplace variable [rad/s].
        """
        return LowPass(self.cutoff_rad_s).response(s) * Delay(self.delay_s).response(s)

    def simulate(self, u, dt_s: float) -> np.ndarray:
        """The discrete output for samples ``u`` at step ``dt_s`` (low pass, then delay).

        Parameters
        ----------
        u : array of float
            Input samples.
        dt_s : float
            Step [s].
        """
        return Delay(self.delay_s).simulate(LowPass(self.cutoff_rad_s).simulate(u, dt_s), dt_s)


@dataclass(frozen=True)
class Encoder:
    """Speed measurement: the encoder's low pass (time constant) and the sensor delay.

    Parameters
    ----------
    time_constant_s : float
        Encoder low pass τ [s] (0: none).
    delay_s : float
        Sensor delay [s].
    """

    time_constant_s: float
    delay_s: float = 0.0

    def response(self, s) -> np.ndarray:
        """``exp(−s τ_d)/(1 + s τ)`` at ``s``.

        Parameters
        ----------
        s : complex or array of complex
            Laplace variable [rad/s].
        """
        lp = LowPass.from_time_constant(self.time_constant_s)
        return lp.response(s) * Delay(self.delay_s).response(s)

    def simulate(self, u, dt_s: float) -> np.ndarray:
        """The discrete output for samples ``u`` at step ``dt_s`` (low pass, then delay).

        Parameters
        ----------
        u : array of float
            Input samples.
        dt_s : float
            Step [s].
        """
        lp = LowPass.from_time_constant(self.time_constant_s)
        return Delay(self.delay_s).simulate(lp.simulate(u, dt_s), dt_s)


@dataclass(frozen=True)
class PID:
    """PID on the speed error: ``kp + ki/s + kd s`` (Shor 2016 eq. 5.3); a PI with ``kd = 0``.

    Parameters
    ----------
    kp : float
        Proportional gain [N·m·s/rad].
    ki : float
        Integral gain [N·m/rad].
    kd : float
        Derivative gain [N·m·s²/rad].
    """

    kp: float
    ki: float
    kd: float = 0.0

    def response(self, s) -> np.ndarray:
        """``kp + ki/s + kd s`` at ``s`` (s ≠ 0).

        Parameters
        ----------
        s : complex or array of complex
            Laplace variable [rad/s].
        """
        s = _as_s(s)
        return self.kp + self.ki / s + self.kd * s

    def zeros(self) -> np.ndarray:
        """The zeros of ``(kd s² + kp s + ki)/s`` (Shor 2016 eq. 5.5) [rad/s]."""
        if self.kd == 0:
            return np.array([-self.ki / self.kp]) if self.kp else np.array([])
        return np.roots([self.kd, self.kp, self.ki])

    def simulate(self, e, dt_s: float, limit: float = math.inf) -> np.ndarray:
        """The discrete output for error samples ``e`` at step ``dt_s`` (anti-windup at
        ``limit``, :func:`pid_step`).

        Parameters
        ----------
        e : array of float
            Error samples [rad/s].
        dt_s : float
            Step [s].
        limit : float
            Output limit [N·m] (inf: none).
        """
        e, dt = _series_input(e, dt_s, "e")
        return _pid_series(self.kp, self.ki, self.kd, e, dt, float(limit))


PI = PID
"""A PI is a :class:`PID` with ``kd = 0``."""


@dataclass(frozen=True)
class PI2:
    """Second-order PI ``cf (a1 s + a2)/s · (b1 s + b2)/s`` (Shor 2016 eq. 5.23).

    Parameters
    ----------
    cf, a1, a2, b1, b2 : float
        The coefficients of eq. 5.23 (SI: ``cf a1 b1`` in N·m·s/rad).
    """

    cf: float
    a1: float
    a2: float
    b1: float
    b2: float

    @property
    def expanded(self) -> tuple[float, float, float]:
        """``(k0, k1, k2)`` of ``k0 + k1/s + k2/s²``."""
        cf, a1, a2, b1, b2 = self.cf, self.a1, self.a2, self.b1, self.b2
        return cf * a1 * b1, cf * (a1 * b2 + a2 * b1), cf * a2 * b2

    def response(self, s) -> np.ndarray:
        """``cf (a1 s + a2)(b1 s + b2)/s²`` at ``s`` (s ≠ 0).

        Parameters
        ----------
        s : complex or array of complex
            Laplace variable [rad/s].
        """
        s = _as_s(s)
        return self.cf * (self.a1 * s + self.a2) * (self.b1 * s + self.b2) / s**2

    def simulate(self, e, dt_s: float, limit: float = math.inf) -> np.ndarray:
        """The discrete output for error samples ``e`` at step ``dt_s`` (:func:`pi2_step`).

        Parameters
        ----------
        e : array of float
            Error samples [rad/s].
        dt_s : float
            Step [s].
        limit : float
            Output limit [N·m] (inf: none).
        """
        e, dt = _series_input(e, dt_s, "e")
        return _pi2_series(*self.expanded, e, dt, float(limit))


@dataclass(frozen=True)
class TorqueLimiter:
    """The VFD's torque limit: the torque clipped to ``±limit`` (time domain only).

    Parameters
    ----------
    limit_nm : float
        Limit [N·m] (inf: none).
    """

    limit_nm: float

    def apply(self, torque_nm) -> np.ndarray:
        """The torque clipped to ``±limit``.

        Parameters
        ----------
        torque_nm : float or array of float
            Torque [N·m].
        """
        return np.clip(np.asarray(torque_nm, dtype=float), -self.limit_nm, self.limit_nm)
