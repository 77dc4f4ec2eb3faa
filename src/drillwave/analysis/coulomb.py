"""Self-consistent equivalent-linear Coulomb damping (an option; the default is Shor's).

Shor (2016) eq. 4.5 replaces wall friction by a viscous damper per length
``C = 4 μ N / (π ω X)`` with an *assumed* displacement amplitude ``X`` — one value for the whole
string, tuned to 0.5 in against field data (§4.9.1). That is the default in every analysis.

With ``case.damping.self_consistent`` (or by calling :func:`self_consistent_response`) ``X`` is
made consistent with the response instead: per element and per frequency, ``X_e`` is iterated
to the element's computed amplitude ``|U|_e = (|U_e| + |U_{e+1}|) / 2`` (the mean of its two
nodes, the same averaging as the AOT's element force) until the fixed-point residual
``max |(|U|_e − X_e)| / X_e ≤ tol``.

The iteration is done in logarithms, ``log X ← log X + β (log |U| − log X)``. For one degree of
freedom the map ``log X → log |U|`` is increasing with a slope in (0, 1) (more assumed amplitude,
less damping, more response, but less than proportionally), so plain substitution (``β = 1``)
converges monotonically; the slope approaches 1 where friction dominates, which makes it slow.
The iteration starts with ``β = 1`` and under-relaxes (``β`` halved, down to 1/8, then
recovering by 25 % per step) whenever the residual grows. (A per-element secant
extrapolation was tried and rejected: the map is non-local and it overshot.) On the
embedded ``horizontal-aot`` case it converges to 1e-3 in about 20 solves.

Amplitude floor
---------------
Where the force reaching a section is below its friction limit, the equivalent-linear model
drives ``X`` towards 0 (less motion, more damping, less motion): the section sticks. ``X`` is
kept at least ``amplitude_floor_m`` (default :data:`DEFAULT_AMPLITUDE_FLOOR_M`, 1 µm), which
avoids dividing by zero and caps the equivalent damping at ``4 μ N / (π ω X_floor)``. Elements
whose computed amplitude is below the floor count as converged when ``X`` sits on the floor.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from drillwave.errors import InputError

DEFAULT_TOLERANCE = 1e-3
"""Relative fixed-point residual at which the iteration stops [-]."""

DEFAULT_MAX_ITERATIONS = 50
"""Largest number of solves."""

DEFAULT_AMPLITUDE_FLOOR_M = 1e-6
"""Smallest amplitude X an element may take [m] (1 µm): below it the section is stuck."""


def element_amplitude(displacement) -> np.ndarray:
    """Element amplitude ``(|U_e| + |U_{e+1}|) / 2`` from nodal values (n+1, ...) → (n, ...).

    Parameters
    ----------
    displacement : array_like, shape (n+1, ...)
        Nodal (complex) displacement [m] or twist [rad], e.g. ``Response.displacement``.

    Returns
    -------
    ndarray, shape (n, ...)
        Mean amplitude at the two ends of each element [m] or [rad].
    """
    mag = np.abs(np.asarray(displacement))
    return 0.5 * (mag[:-1] + mag[1:])


def _positive(value, where: str, *, integer: bool = False) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float | np.integer | np.floating):
        raise InputError(f"{where} must be a number, got {value!r}", parameter=where)
    if not math.isfinite(float(value)) or value <= 0:
        raise InputError(f"{where} must be finite and > 0, got {value!r}", parameter=where)
    if integer and int(value) != value:
        raise InputError(f"{where} must be a whole number, got {value!r}", parameter=where)
    return float(value)


def self_consistent_response(
    model,
    frequency_hz,
    sources: Sequence,
    *,
    loads: Sequence = (),
    tol: float = DEFAULT_TOLERANCE,
    max_iterations: int = DEFAULT_MAX_ITERATIONS,
    amplitude_floor_m: float = DEFAULT_AMPLITUDE_FLOOR_M,
    initial_amplitude_m: float | np.ndarray | None = None,
):
    """Axial response with Coulomb damping at the self-consistent amplitude.

    Shor (2016) eq. 4.5 with ``X`` per element and frequency equal to the computed local
    amplitude (module docstring). Other damping (constant, mud, hysteresis) is as the case says.

    Parameters
    ----------
    model : drillwave.model.StringModel
        The string (axial), its attachments, damping sources and wall friction.
    frequency_hz : array_like (nf,)
        Frequencies [Hz], each > 0.
    sources : sequence of drillwave.model.Source
        Harmonic sources (their amplitudes set the amplitude the damping follows).
    loads : sequence of LumpedLoad
        Lumped loads, as for :func:`~drillwave.frequency.solve.solve`.
    tol : float
        Relative residual ``max |(|U| − X)/X|`` to stop at [-] (default 1e-3).
    max_iterations : int
        Largest number of solves (default 50).
    amplitude_floor_m : float
        Smallest X [m] (default 1 µm).
    initial_amplitude_m : float or ndarray, optional
        Starting X [m] (scalar, (n,) or (n, nf)); default the case's ``damping.axial_amplitude``.

    Returns
    -------
    response : drillwave.frequency.solve.Response
        The response computed with the final X.
    iterations : int
        Number of solves made.
    converged : bool
        Whether the residual reached ``tol``. Without Coulomb damping in the case the first
        solve is the answer (``iterations == 1``, converged).

    Raises
    ------
    InputError
        A model that is not axial, a frequency ≤ 0 (``frequency_hz``), bad ``tol``/
        ``max_iterations``/``amplitude_floor_m``, no sources.
    """
    from drillwave.frequency.solve import solve

    if model.motion != "axial":
        raise InputError("self-consistent Coulomb damping is axial", parameter="model")
    f = np.atleast_1d(np.asarray(frequency_hz, dtype=float))
    if f.ndim != 1 or f.size == 0 or not np.all(np.isfinite(f)) or np.any(f <= 0):
        raise InputError(
            f"source frequencies must be finite and > 0 Hz, got {np.asarray(frequency_hz)!r}",
            parameter="frequency_hz",
        )
    tol = _positive(tol, "tol")
    max_iterations = int(_positive(max_iterations, "max_iterations", integer=True))
    floor = _positive(amplitude_floor_m, "amplitude_floor_m")
    sources = tuple(sources)
    if not sources:
        raise InputError("at least one source is needed", parameter="sources")
    n, nf = model.n_elements, f.size
    coulomb = model.damping.coulomb

    def run(amplitude):
        return solve(
            model.grid,
            f,
            motion="axial",
            top=model.top,
            bit=model.bit,
            sources=sources,
            loads=loads,
            damping_per_length=model.damping_per_length(f, displacement_amplitude_m=amplitude),
        )

    if not coulomb:
        return run(None), 1, True
    start = (
        model.damping.displacement_amplitude_m
        if initial_amplitude_m is None
        else initial_amplitude_m
    )
    x = np.maximum(np.broadcast_to(np.asarray(start, dtype=float), (n, nf)).copy(), floor)
    if not np.all(np.isfinite(x)):
        raise InputError("initial_amplitude_m must be finite", parameter="initial_amplitude_m")
    resid_prev = None
    beta = 1.0
    response = None
    for iteration in range(1, max_iterations + 1):
        response = run(x)
        computed = np.maximum(element_amplitude(response.displacement), floor)
        residual = float(np.max(np.abs(computed - x) / x))
        if residual <= tol:
            return response, iteration, True
        if resid_prev is not None and residual > resid_prev:
            beta = max(0.5 * beta, 0.125)  # under-relax after a growing residual
        else:
            beta = min(1.25 * beta, 1.0)
        resid_prev = residual
        x = np.maximum(x ** (1.0 - beta) * computed**beta, floor)
    return response, max_iterations, False
