"""Model-based inversion of an impedance map (Shor 2016 §6.4.3.1, §6.5.2.3, §6.5.3.2).

:func:`invert_impedance` fits the impedance of every cell of a Goupillaud-layered string,
Drumheller's mass-coordinate wave equation (Shor 2016 eq. 6.16–6.23, the scheme and its
boundary conditions derived in :mod:`drillwave.imaging.mass_coordinate`), to a record of
surface speed (input) and surface torque (output).

The fit
-------
Cells of equal travel time ``τ = cell_length_m / wave_speed_m_s`` run from the sensor to the
model's end (``length_m`` when the length is known: the prior ends the model there). The
record's input, taken relative to its first sample (the string at rest, or turning rigidly
at that speed: a constant speed twists nothing), drives the top; the model's torque
``Z_1 ŷ(t) + c`` is compared with the measured one at the record's samples (linear
interpolation between the model's steps and back, exact adjoints of each other). The
unknowns are ``θ_k = ln(Z_k / Z_1)`` of cells 2…N (positivity; ``θ_1 = 0``, the prior that
the first section is the reference, and any cells within ``fixed_top_m`` held at 0 too),
and optionally the wave decay rate. The impedance scale ``Z_1`` [N·m·s/rad] and the torque
offset ``c`` [N·m] (steady friction the lossless model cannot make) enter linearly and are
solved for in closed form at every evaluation (variable projection); ``Z_1`` may be given
instead.

Objective (the L2 misfit of eq. 6.24 with its sum restored, ``‖e‖ = √Σ(y_i − ŷ_i)²``, made
dimensionless by the energy of the measured torque about its mean, ``E = Σ(y_i − ȳ)²``)::

    J(θ) = Σ(y_i − Z_1 ŷ_i − c)² / E + λ R(θ)

with ``R`` on the differences ``d_k = θ_{k+1} − θ_k``: total variation smoothed as
``Σ(√(d_k² + δ²) − δ)``, ``δ =`` :data:`TV_SMOOTHING` (keeps steps sharp), or Tikhonov
``Σ d_k²`` (smooth maps). Weight rule (``regularisation_weight=None``): ``λ =
f · J_data(uniform)``, :data:`WEIGHT_FACTOR` ``f`` times the misfit the uniform starting
string leaves: a step of ``|Δ ln Z| = 1`` (TV) has to explain at least that fraction ``f`` of
what the uniform string cannot, whatever the record's units, length and level. The gradient
is the adjoint of the discrete scheme (never finite differences); the optimiser is
:func:`scipy.optimize.minimize` with L-BFGS-B and the ``bounds`` on ``Z/Z_1``.

Continuation in time: the fit runs on growing windows of the record, the first
:data:`CONTINUATION_START` two-way travel times long, each next :data:`CONTINUATION_GROWTH`
times longer, the last the whole record, each starting from the fit before. The early data
hold each reflection once; the later ones its multiples and the string's resonances, whose
misfit from a uniform start has many local minima (a 100 s lossless record fitted at once
stays at the uniform string). In each window ``λ`` follows the rule on that window, the
objective is divided by its value at the window's start (so that ``tolerance`` is relative)
and the fit ends at convergence, at ``max_iterations`` or when it stalls
(:data:`STALL_ITERATIONS`).

Steps (:func:`find_steps`): the runs of interfaces where ``θ`` changes by more than
:data:`STEP_CELL_CHANGE` per cell in one direction, kept when their total change is at least
``ln`` :data:`STEP_MIN_RATIO`; each reported at the change-weighted mean of its interfaces.
"""

from __future__ import annotations

import math

import numpy as np

from drillwave.errors import InputError, number_argument
from drillwave.imaging import inversion_fit as _fit
from drillwave.imaging.inversion_fit import (
    CONTINUATION_GROWTH,
    CONTINUATION_START,
    STALL_FRACTION,
    STALL_ITERATIONS,
    TV_SMOOTHING,
    WEIGHT_FACTOR,
)
from drillwave.imaging.inversion_result import (
    STEP_CELL_CHANGE,
    STEP_MIN_RATIO,
    Inversion,
    find_steps,
)

REGULARISATIONS = ("tv", "tikhonov", "none")
"""Regularisation choices of :func:`invert_impedance`."""

HOLDS = ("linear", "previous")
"""How :func:`invert_impedance` reads the input between its samples."""

BOTTOMS = ("free", "fixed")
"""Bottom ends of the model: free (zero torque, a bit off bottom), fixed (a stuck bit)."""

DEFAULT_BOUNDS = (0.02, 50.0)
"""Default bounds on ``Z/Z_1`` [-]: 0.02 behaves as a free end (speed-wave reflection 0.96),
50 as a fixed one."""

MAX_CELLS = 5000
"""Most cells of a model."""

MAX_WORK = 4e9
"""Most cell-steps (cells × model steps) of one forward run: about a minute per evaluation."""


def _positive_int(value, parameter: str, minimum: int, maximum: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)):
        raise InputError(
            f"{parameter} must be a whole number from {minimum} to {maximum}, got {value!r}",
            parameter=parameter,
        )
    if not minimum <= int(value) <= maximum:
        raise InputError(
            f"{parameter} must be from {minimum} to {maximum}, got {value!r}",
            parameter=parameter,
        )
    return int(value)


def _grid(record, speed, n_cells, cell_length_m, length_m):
    """(n, cell length [m], whether the length is a prior) from the arguments (documented in
    :func:`invert_impedance`)."""
    dt = record.dt_s
    natural = speed * dt  # Δz = v Δt, the dissertation's grid
    if n_cells is not None:
        n_cells = _positive_int(n_cells, "n_cells", 2, MAX_CELLS)
    if cell_length_m is not None:
        cell_length_m = number_argument(cell_length_m, "cell_length_m", above=0)
    if length_m is not None:
        length = number_argument(length_m, "length_m", above=0)
        if n_cells is not None and cell_length_m is not None:
            if not math.isclose(n_cells * cell_length_m, length, rel_tol=1e-6):
                raise InputError(
                    f"n_cells × cell_length_m = {n_cells * cell_length_m:.6g} m is not the "
                    f"length_m {length:.6g} m; give two of the three",
                    parameter="cell_length_m",
                )
        if n_cells is None:
            cell = natural if cell_length_m is None else cell_length_m
            n_cells = max(2, int(round(length / cell)))
            if n_cells > MAX_CELLS:
                raise InputError(
                    f"length_m {length:.6g} m in cells of {cell:.4g} m makes {n_cells} cells, "
                    f"more than {MAX_CELLS}; give a longer cell_length_m or fewer n_cells",
                    parameter="cell_length_m" if cell_length_m is not None else "n_cells",
                )
        return n_cells, length / n_cells, True
    if n_cells is None:
        raise InputError(
            "give length_m (a known string length: the model ends there) or n_cells (the "
            "model runs n_cells × cell_length_m from the sensor)",
            parameter="length_m",
        )
    return n_cells, natural if cell_length_m is None else cell_length_m, False


def invert_impedance(
    record,
    *,
    wave_speed_m_s=None,
    n_cells: int | None = None,
    cell_length_m: float | None = None,
    length_m: float | None = None,
    bottom: str = "free",
    regularisation: str = "tv",
    regularisation_weight: float | None = None,
    bounds: tuple[float, float] = DEFAULT_BOUNDS,
    max_iterations: int = 300,
    impedance_scale: float | None = None,
    fixed_top_m: float = 0.0,
    fit_decay: bool = False,
    decay_rate_1_s: float = 0.0,
    tolerance: float = 1e-7,
    continuation: bool = True,
    input_hold: str = "linear",
) -> Inversion:
    """Impedance map of a string from its surface speed and torque, by fitting Drumheller's
    mass-coordinate wave equation (Shor 2016 eq. 6.16–6.24, §6.5.2.3, §6.5.3.2).

    The model, its boundary conditions, the objective, the weight rule and the adjoint
    gradient are in the module docstrings (:mod:`drillwave.imaging.inversion`,
    :mod:`drillwave.imaging.mass_coordinate`) and ``docs/models/imaging.md``.

    Parameters
    ----------
    record : drillwave.imaging.record.Record
        Input: surface speed [rad/s]; output: surface (pipe) torque [N·m]; uniformly sampled.
        It must last at least the model's two-way travel time ``2 L / c``.
    wave_speed_m_s : float
        Torsional wave speed ``√(G/ρ)`` [m/s] (about 3200 m/s in steel), > 0. Required.
    n_cells : int, optional
        Cells of the model, 2 to :data:`MAX_CELLS`. Without ``length_m`` the model runs
        ``n_cells × cell_length_m`` from the sensor; with it the cells share ``length_m``.
    cell_length_m : float, optional
        Cell length [m], > 0; default ``wave_speed_m_s / fs_hz`` (``Δz = v Δt``, the
        dissertation's grid: one model step per sample). With ``length_m`` and without
        ``n_cells`` the length is cut into ``round(length_m / cell_length_m)`` equal cells.
    length_m : float, optional
        Known string length [m] (a prior): the model's bottom end is there. Without it give
        ``n_cells``; the model then ends at ``n_cells × cell_length_m``.
    bottom : {'free', 'fixed'}
        The model's bottom end: free (zero torque: a bit off bottom, the laboratory string of
        §6.5.2.3) or fixed (zero speed: a stuck bit, the start of rotation of §6.5.3.2).
    regularisation : {'tv', 'tikhonov', 'none'}
        Penalty on the differences of ln Z between neighbouring cells: smoothed total
        variation (sharp steps), Tikhonov (smooth changes) or none.
    regularisation_weight : float, optional
        ``λ`` [-], ≥ 0; default the rule ``λ = f · J_data(uniform)`` with ``f`` from
        :data:`WEIGHT_FACTOR`.
    bounds : (float, float)
        Lowest and highest ``Z / Z_1`` [-], ``0 < low < 1 < high``.
    max_iterations : int
        Most L-BFGS-B iterations, 1 to 100 000.
    impedance_scale : float, optional
        Known impedance of the first cell ``Z_1 = J_p √(ρ G)`` [N·m·s/rad], > 0; default
        fitted (closed form, each evaluation).
    fixed_top_m : float
        Cells whose centre lies within this distance of the sensor are held at ``Z_1`` (a
        top section known to be uniform) [m], ≥ 0; cell 1 always is.
    fit_decay : bool
        Fit the decay rate ``γ`` too (a viscous damper to ground proportional to the inertia,
        ``2 γ ρ J`` per length, at the nodes); default ``γ`` fixed at ``decay_rate_1_s``.
    decay_rate_1_s : float
        Amplitude decay rate ``γ`` of waves and modes (``e^{−γ t}``) [1/s], ≥ 0 (0:
        lossless): fixed, or the start of the fit with ``fit_decay``.
    tolerance : float
        L-BFGS-B's ``ftol``: a window's fit stops when an iteration lowers the objective by
        less than this fraction of the window's starting misfit [-], > 0.
    continuation : bool
        Fit growing windows of the record (:data:`CONTINUATION_START` two-way times, then
        ×:data:`CONTINUATION_GROWTH` until the whole record), each starting from the last
        fit: early data see each reflector once, late data its multiples and the string's
        resonances, whose misfit has many local minima from a uniform start. False fits the
        whole record at once.
    input_hold : {'linear', 'previous'}
        How the input is read between its samples at the model's steps: linearly (a sampled
        speed) or each sample held until the next (a logged set point that steps at the
        samples, as the laboratory's white noise).
    Returns
    -------
    Inversion
        Cell centres one-way from the sensor, ``Z/Z_1``, the misfit history, iterations,
        convergence, the steps found (:func:`find_steps`).

    Raises
    ------
    InputError
        Naming the parameter: no or a bad wave speed, ``n_cells`` < 2, a record shorter than
        the model's two-way time (``record``), out-of-range bounds, unknown choices.
    """

    if not all(hasattr(record, name) for name in ("time_s", "input", "output", "dt_s")):
        raise InputError(
            "record must be a drillwave Record (drillwave.imaging.record.record)",
            parameter="record",
        )
    if wave_speed_m_s is None:
        raise InputError(
            "the inversion needs the wave speed (torsion: √(G/ρ), about 3200 m/s in steel) to "
            "turn travel time into distance",
            parameter="wave_speed_m_s",
        )
    speed = number_argument(wave_speed_m_s, "wave_speed_m_s", above=0)
    if bottom not in BOTTOMS:
        raise InputError(
            f"bottom must be one of {', '.join(BOTTOMS)}; got {bottom!r}", parameter="bottom"
        )
    if input_hold not in HOLDS:
        raise InputError(
            f"input_hold must be one of {', '.join(HOLDS)}; got {input_hold!r}",
            parameter="input_hold",
        )
    if regularisation not in REGULARISATIONS:
        raise InputError(
            f"regularisation must be one of {', '.join(REGULARISATIONS)}; got {regularisation!r}",
            parameter="regularisation",
        )
    try:
        low, high = (float(v) for v in bounds)
    except (TypeError, ValueError):
        raise InputError(
            "bounds must be two numbers (lowest, highest Z/Z_1)", parameter="bounds"
        ) from None
    if not (0 < low < 1 < high < math.inf):
        raise InputError(
            f"bounds must satisfy 0 < low < 1 < high (Z/Z_1 of the first cell is 1); got {bounds}",
            parameter="bounds",
        )
    iterations = _positive_int(max_iterations, "max_iterations", 1, 100_000)
    scale = (
        None
        if impedance_scale is None
        else number_argument(impedance_scale, "impedance_scale", above=0)
    )
    top_m = number_argument(fixed_top_m, "fixed_top_m", minimum=0)
    if not isinstance(fit_decay, bool):
        raise InputError("fit_decay must be True or False", parameter="fit_decay")
    gamma = number_argument(decay_rate_1_s, "decay_rate_1_s", minimum=0)
    ftol = number_argument(tolerance, "tolerance", above=0)
    n, cell, length_prior = _grid(record, speed, n_cells, cell_length_m, length_m)
    model_length = n * cell
    two_way = 2.0 * model_length / speed
    if record.duration_s < two_way:
        raise InputError(
            f"the record lasts {record.duration_s:.4g} s, shorter than the model's two-way travel "
            f"time {two_way:.4g} s (2 × {model_length:.6g} m / {speed:.6g} m/s): no reflection "
            "from the model's end would be in it; give a longer record or a shorter model "
            "(length_m, n_cells)",
            parameter="record",
        )
    tau = cell / speed
    n_steps = int(math.ceil(record.duration_s / tau)) + 1
    if n * n_steps > MAX_WORK:
        raise InputError(
            f"{n} cells × {n_steps} model steps is more than {MAX_WORK:.0e} cell-steps per "
            "run; use longer cells (cell_length_m) or a shorter record",
            parameter="cell_length_m",
        )
    weight = (
        None
        if regularisation_weight is None
        else number_argument(regularisation_weight, "regularisation_weight", minimum=0)
    )
    centres = (np.arange(n) + 0.5) * cell
    free = centres > top_m
    free[0] = False
    if not free.any():
        raise InputError(
            f"fixed_top_m {top_m:.6g} m holds every cell of the {model_length:.6g} m model",
            parameter="fixed_top_m",
        )
    t = np.asarray(record.time_s, dtype=float) - float(record.time_s[0])
    x = np.asarray(record.input, dtype=float) - float(record.input[0])
    y = np.asarray(record.output, dtype=float)
    if float(np.sum((y - y.mean()) ** 2)) <= 0:
        raise InputError("the measured torque is constant: nothing to fit", parameter="record")
    settings = _fit.Settings(
        speed=speed,
        bottom=bottom,
        scale=scale,
        regularisation=regularisation,
        weight=weight,
        log_bounds=(math.log(low), math.log(high)),
        fit_decay=fit_decay,
        iterations=iterations,
        ftol=ftol,
        continuation=continuation,
        hold=input_hold,
    )
    history: list[float] = []
    result = _fit.fit(t, x, y, n, cell, free, np.zeros(n), gamma, settings, history)
    found, stalled, full, windows = result.found, result.stalled, result.full, result.windows
    theta, kappa = result.theta, result.kappa
    data, z1, offset, modelled = full.data_misfit(theta, kappa)
    misfit = math.sqrt(data * full.energy)
    steps_m, ratios = find_steps(np.arange(1, n) * cell, theta)
    warnings = []
    if not (found.success or stalled):
        warnings.append(
            f"the fit stopped after {found.nit} iterations without converging "
            f"({found.message}); raise max_iterations or check the model's ends"
        )
    at_bound = np.isclose(theta[free], math.log(low)) | np.isclose(theta[free], math.log(high))
    if at_bound.any():
        warnings.append(
            f"{int(at_bound.sum())} cells sit at the bounds on Z/Z_1 ({low:g}, {high:g}): "
            "the model's end or a feature the bounds clip"
        )
    return Inversion(
        distance_m=centres,
        impedance_relative=np.exp(theta),
        cell_length_m=float(cell),
        wave_speed_m_s=speed,
        length_m=float(model_length),
        length_known=length_prior,
        bottom=bottom,
        regularisation=regularisation,
        regularisation_weight=float(result.weight),
        windows_s=tuple(float(w) for w in windows),
        impedance_scale=float(z1),
        impedance_scale_fitted=scale is None,
        torque_offset_nm=float(offset),
        decay_rate_1_s=float(result.decay_rate_1_s),
        misfit_history_nm=np.asarray(history, dtype=float),
        misfit_nm=float(misfit),
        relative_misfit=float(data),
        n_iterations=result.n_iterations,
        n_evaluations=result.n_evaluations,
        converged=bool(found.success or stalled),
        message="the objective fell by less than "
        f"{STALL_FRACTION:.0%} over {STALL_ITERATIONS} iterations"
        if stalled
        else str(found.message),
        steps_m=steps_m,
        step_ratios=ratios,
        resolution_m=float(max(2.0 * speed * record.dt_s, cell)),
        time_s=np.asarray(record.time_s, dtype=float),
        measured_output=np.asarray(record.output, dtype=float),
        modelled_output=modelled,
        source=str(getattr(record, "source", "")),
        warnings=tuple(warnings),
    )


__all__ = [
    "BOTTOMS",
    "CONTINUATION_GROWTH",
    "CONTINUATION_START",
    "STALL_FRACTION",
    "STALL_ITERATIONS",
    "DEFAULT_BOUNDS",
    "MAX_CELLS",
    "REGULARISATIONS",
    "STEP_CELL_CHANGE",
    "STEP_MIN_RATIO",
    "TV_SMOOTHING",
    "WEIGHT_FACTOR",
    "Inversion",
    "find_steps",
    "invert_impedance",
]
