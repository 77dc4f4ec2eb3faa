"""Self-consistent equivalent-linear Coulomb damping: the amplitude of eq. 4.5 from the response.

Shor (2016) eq. 4.5 replaces wall friction by a viscous damper per length
``C = 4 μ N′ / (π ω X)`` with an *assumed* displacement amplitude ``X`` — one value for the whole
string, tuned to 0.5 in against field data (§4.9.1). That stays the default of the analyses
that have no source of their own to set the amplitude (spectra, modes, attenuation per unit
force). The AOT analyses drive the string with a force of known size, so there ``X`` is made
consistent with the response (``aot.amplitude: self_consistent``, their default): per element
and per column (a frequency, or a tool position of the placement map), ``X_e`` is iterated to
the element's computed amplitude ``|U|_e = (|U_e| + |U_{e+1}|) / 2`` (the mean of its two nodes,
the same averaging as the AOT's element force) until the fixed-point residual
``max_e |(|U|_e − X_e) / X_e| ≤ tol`` over the elements in wall contact (elsewhere the Coulomb
term is zero and ``X`` does not matter).

Iteration
---------
The unknown is ``x = log X``, the map ``g(x) = log |U|``. For one degree of freedom ``g`` is
increasing with a slope in (0, 1) (more assumed amplitude, less damping, more response, less
than proportionally), so plain substitution converges; the slope approaches 1 where friction
dominates the local impedance, and there it is slow (on ``horizontal-aot``: 18 solves per
position to 1 % from 0.5 in, 35 for the slowest). Two measures, both measured on that case:

- *Over-relaxation* ``x ← x + β (g − x)`` with ``β =`` :data:`RELAXATION` (1.5): stable for
  any slope in (0, 1) (``|1 − β (1 − s)| < 1``) and faster where the slope is near 1.
- *Anderson mixing* of depth :data:`ANDERSON_DEPTH` (2) per column: the step that minimises
  the residual over the last steps' residual differences (least squares over the elements that
  slide, ``g > log X_floor``). Elements sticking and unsticking make the map kinked, so the
  history is cleared whenever the set of sliding elements of a column changes.

From a start of 1 mm (:data:`DEFAULT_START_AMPLITUDE_M`, of the order of the tool's own
amplitude) the placement map of ``horizontal-aot`` needs a median 9 solves per position (14 at
most) to 1 %; the placement map also starts each depth from the previous depth's amplitudes
(by distance from the bit), which leaves about 4. (A per-element secant step was tried and
rejected: the map is non-local and it overshot.)

Amplitude floor
---------------
Where the force reaching a section is below its friction limit, the equivalent-linear model
drives ``X`` towards 0 (less motion, more damping, less motion): the section sticks. ``X`` is
kept at least ``amplitude_floor_m`` (default :data:`DEFAULT_AMPLITUDE_FLOOR_M`, 1 µm), which
avoids dividing by zero and caps the equivalent damping at ``4 μ N′ / (π ω X_floor)``. An
element whose computed amplitude is below the floor is *stuck*: it counts as converged when
``X`` sits on the floor, and the self-consistency (``X = |U|``) holds on every other element in
contact to the tolerance. The fraction freed does not depend on the floor: on
``horizontal-aot`` floors from 0.1 µm to 3 µm give the same placement map at 10300 ft
(docs/models/aot-criterion.md).
"""

from __future__ import annotations

import contextlib
import dataclasses
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numba
import numpy as np

from drillwave.errors import InputError

DEFAULT_TOLERANCE = 1e-3
"""Relative fixed-point residual at which :func:`self_consistent_response` stops [-]."""

AOT_TOLERANCE = 1e-2
"""Relative residual of the AOT analyses [-]: the amplitude used equals the computed one to
1 % on every element in contact (the criterion's force changes by less)."""

DEFAULT_MAX_ITERATIONS = 50
"""Largest number of solves."""

DEFAULT_AMPLITUDE_FLOOR_M = 1e-6
"""Smallest amplitude X an element may take [m] (1 µm): below it the section is stuck."""

DEFAULT_START_AMPLITUDE_M = 1e-3
"""Start of the AOT analyses' iteration [m] (1 mm, of the order of the tool's amplitude)."""

RELAXATION = 1.5
"""Over-relaxation factor β of the substitution in log X [-]."""

ANDERSON_DEPTH = 2
"""Past steps the Anderson mixing uses [-]."""

RESTART_RESIDUAL = 1.0
"""A column whose first residual exceeds this restarts from ``restart_amplitude_m`` [-]."""

_SERIAL_COLUMNS = 256
"""Columns up to which the engine's sweeps form one parallel block (its ``_BLOCK``)."""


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


@contextlib.contextmanager
def serial_sweeps(columns: int):
    """Run the engine's sweeps on the calling thread while ``columns`` fit one parallel block.

    The compiled sweeps split their columns into parallel blocks of 256; with fewer columns
    there is one block, and handing it to a worker thread only costs (ten times the sweep on
    a loaded two-core machine, measured). Restores numba's thread count afterwards.

    Parameters
    ----------
    columns : int
        Columns (frequencies or source positions) of the sweeps to come.
    """
    if columns > _SERIAL_COLUMNS:
        yield
        return
    before = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        yield
    finally:
        numba.set_num_threads(before)


def contact_elements(model) -> np.ndarray:
    """Elements whose Coulomb equivalent depends on the amplitude (wall contact, μ > 0).

    Parameters
    ----------
    model : drillwave.model.StringModel

    Returns
    -------
    ndarray of bool, shape (n,)
        All False when the case has no Coulomb damping.
    """
    if not model.damping.coulomb:
        return np.zeros(model.n_elements, dtype=bool)
    wall = model.wall
    return (np.asarray(wall.normal_force_n) > 0) & (np.asarray(wall.kinetic) > 0)


def relative_residual(assumed_m, computed_m, contact, floor: float) -> np.ndarray:
    """``max |(max(|U|, X_floor) − X) / X|`` over the contact elements, per column [-].

    Parameters
    ----------
    assumed_m : ndarray, shape (n, m)
        The amplitude X the damping was formed with [m].
    computed_m : ndarray, shape (n, m)
        The element amplitude the response gives [m].
    contact : ndarray of bool, shape (n,)
        Elements that count (:func:`contact_elements`).
    floor : float
        Amplitude floor [m]: a computed amplitude below it counts as the floor.

    Returns
    -------
    ndarray, shape (m,)
        0 where no element is in contact.
    """
    assumed = np.asarray(assumed_m, dtype=float)
    if not np.any(contact):
        return np.zeros(assumed.shape[1])
    x = assumed[contact]
    return np.max(np.abs(np.maximum(np.asarray(computed_m)[contact], floor) - x) / x, axis=0)


class _FixedPoint:
    """Over-relaxed, Anderson-mixed substitution on ``log X``, column by column (vectorised).

    ``x`` is (e, m): the contact elements of every column. :meth:`step` takes the new
    ``g = log max(|U|, X_floor)`` of some columns and moves their ``x``.
    """

    def __init__(self, x_log: np.ndarray, floor_log: float):
        e, m = x_log.shape
        self.x = x_log.copy()
        self.floor_log = floor_log
        self.hist_x = np.zeros((ANDERSON_DEPTH + 1, e, m))
        self.hist_f = np.zeros((ANDERSON_DEPTH + 1, e, m))
        self.count = np.zeros(m, dtype=int)
        self.sliding = np.zeros((e, m), dtype=bool)

    def restart(self, cols: np.ndarray, x_log: float) -> None:
        """Start ``cols`` afresh from ``x_log`` everywhere (history cleared)."""
        self.x[:, cols] = x_log
        self.count[cols] = 0
        self.sliding[:, cols] = True

    def step(self, cols: np.ndarray, g: np.ndarray) -> None:
        x = self.x[:, cols]
        f = g - x
        sliding = g > self.floor_log
        changed = np.any(sliding != self.sliding[:, cols], axis=0)
        count = np.where(changed, 0, self.count[cols])
        hx = np.roll(self.hist_x[:, :, cols], -1, axis=0)
        hf = np.roll(self.hist_f[:, :, cols], -1, axis=0)
        hx[-1], hf[-1] = x, f
        count = np.minimum(count + 1, ANDERSON_DEPTH + 1)
        dx, df = np.diff(hx, axis=0), np.diff(hf, axis=0)  # (depth, e, mc)
        # difference i is valid when both its entries belong to this column's current run
        valid = np.arange(ANDERSON_DEPTH)[:, None] >= (ANDERSON_DEPTH + 1 - count)[None, :]
        weights = sliding[None, :, :] & valid[:, None, :]
        dfs = np.where(weights, df, 0.0)
        a = np.einsum("iec,jec->cij", dfs, dfs)
        b = np.einsum("iec,ec->ci", dfs, np.where(sliding, f, 0.0))
        diag = np.arange(ANDERSON_DEPTH)
        scale = np.maximum(np.einsum("cii->c", a), 1e-300)
        a[:, diag, diag] += 1e-12 * scale[:, None] + ~valid.T  # unused differences: γ = 0
        gamma = np.linalg.solve(a, b[..., None])[..., 0] * valid.T
        step = RELAXATION * f - np.einsum("iec,ci->ec", dx + RELAXATION * df, gamma)
        self.x[:, cols] = np.maximum(x + step, self.floor_log)
        self.hist_x[:, :, cols], self.hist_f[:, :, cols] = hx, hf
        self.count[cols] = count
        self.sliding[:, cols] = sliding


def _start(model, initial_amplitude_m, n: int, m: int, floor: float) -> np.ndarray:
    """The starting X (n, m) [m]: the given one (scalar, per element or per element and
    column) or the case's ``damping.axial_amplitude``, at least the floor."""
    start = (
        model.damping.displacement_amplitude_m
        if initial_amplitude_m is None
        else initial_amplitude_m
    )
    arr = np.asarray(start, dtype=float)
    if arr.ndim == 1 and arr.size == n:
        arr = arr[:, None]
    try:
        x = np.broadcast_to(arr, (n, m)).copy()
    except ValueError:
        raise InputError(
            f"initial_amplitude_m must be one value, one per element ({n}) or per element and "
            f"column ({n}, {m})",
            parameter="initial_amplitude_m",
        ) from None
    if not np.all(np.isfinite(x)) or np.any(x <= 0):
        raise InputError(
            "initial_amplitude_m must be finite and > 0", parameter="initial_amplitude_m"
        )
    return np.maximum(x, floor)


@dataclass(frozen=True, eq=False)
class SelfConsistentResponse:
    """The response at the self-consistent amplitude (:func:`self_consistent_response`).

    Attributes
    ----------
    response : drillwave.frequency.solve.Response
        Computed with the final amplitude.
    iterations : int
        Solves made.
    converged : bool
        Whether the residual reached the tolerance.
    residual : float
        Final ``max |(|U| − X)/X|`` over the contact elements and frequencies [-].
    amplitude_m : ndarray, shape (n, nf)
        The amplitude X the response's Coulomb damping was formed with [m].
    """

    response: object
    iterations: int
    converged: bool
    residual: float
    amplitude_m: np.ndarray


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
) -> SelfConsistentResponse:
    """Axial response with Coulomb damping at the self-consistent amplitude.

    Shor (2016) eq. 4.5 with ``X`` per element and frequency equal to the computed local
    amplitude (module docstring; each frequency is a column of the iteration). Other damping
    (constant, mud, hysteresis) is as the case says.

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
    SelfConsistentResponse
        Without Coulomb damping in the case the first solve is the answer (one iteration,
        converged, residual 0).

    Raises
    ------
    InputError
        A model that is not axial, a frequency ≤ 0 (``frequency_hz``), bad ``tol``/
        ``max_iterations``/``amplitude_floor_m``/``initial_amplitude_m``, no sources.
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
    contact = contact_elements(model)
    x = _start(model, initial_amplitude_m, n, nf, floor)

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

    if not np.any(contact):
        return SelfConsistentResponse(run(x), 1, True, 0.0, x)
    iteration = _FixedPoint(np.log(x[contact]), math.log(floor))
    everything = np.arange(nf)
    response, residual = None, np.inf
    for k in range(1, max_iterations + 1):
        x_now = x.copy()
        x_now[contact] = np.exp(iteration.x)
        response = run(x_now)
        computed = element_amplitude(response.displacement)
        residual = float(np.max(relative_residual(x_now, computed, contact, floor)))
        if residual <= tol or k == max_iterations:
            return SelfConsistentResponse(response, k, residual <= tol, residual, x_now)
        iteration.step(everything, np.log(np.maximum(computed[contact], floor)))
    raise AssertionError("unreachable")  # pragma: no cover


MIN_UPPER_ELEMENTS = 8
"""Elements above the first amplitude-dependent one from which they are reduced once [-]."""


def _upper_of(model, line, frequency_hz: float, contact, nodes, amplitude_m):
    """The part above the first contact element and every source, reduced to its dynamic
    stiffness once (:func:`drillwave.frequency.greens.upper_part`): its damping does not
    depend on the amplitude, so it is the same in every column and iteration. None when it is
    shorter than :data:`MIN_UPPER_ELEMENTS`."""
    from drillwave.frequency.greens import upper_part

    first = int(np.argmax(contact)) if np.any(contact) else line.n_elements
    cut = min(first, int(np.min(nodes)))
    while cut > 0 and line.is_spring[cut - 1]:
        cut -= 1
    if cut < MIN_UPPER_ELEMENTS:
        return None
    damping = model.damping_per_length([frequency_hz], displacement_amplitude_m=amplitude_m[:, :1])
    return upper_part(
        line, frequency_hz, cut, top=model.top, bit=model.bit, damping_per_length=damping
    )


@dataclass(frozen=True, eq=False)
class ColumnSolution:
    """Self-consistent responses to one source per column (:func:`self_consistent_columns`).

    Attributes
    ----------
    greens : drillwave.frequency.greens.GreensFunction
        Fields per unit source of each column, on the line damped with that column's final
        amplitude (one frequency).
    amplitude_m : ndarray, shape (n, m)
        The amplitude X each column's Coulomb damping was formed with [m].
    iterations : ndarray of int, shape (m,)
        Solves made for each column (1 with nothing to iterate).
    converged : ndarray of bool, shape (m,)
    residual : ndarray, shape (m,)
        Final ``max |(|U| − X)/X|`` over the contact elements [-].
    """

    greens: object
    amplitude_m: np.ndarray
    iterations: np.ndarray
    converged: np.ndarray
    residual: np.ndarray


def self_consistent_columns(
    model,
    frequency_hz: float,
    source_nodes,
    force_n: float,
    *,
    line=None,
    moving_spring: float | None = None,
    moving_spring_loss_factor: float = 0.0,
    source: str = "force",
    tol: float = AOT_TOLERANCE,
    max_iterations: int = DEFAULT_MAX_ITERATIONS,
    amplitude_floor_m: float = DEFAULT_AMPLITUDE_FLOOR_M,
    initial_amplitude_m=None,
    restart_amplitude_m: float | None = None,
) -> ColumnSolution:
    """Coulomb damping at the self-consistent amplitude for many source positions at once.

    Column ``c`` is the string driven by ``force_n`` at ``source_nodes[c]``; its Coulomb
    equivalent (Shor 2016 eq. 4.5) is formed per element with ``X_e,c`` iterated to the
    element's computed amplitude (module docstring), every column at once: one sweep pair over
    all columns per iteration (:func:`drillwave.frequency.greens.greens_columns`). A column
    that has converged is left out of the following iterations.

    Parameters
    ----------
    model : drillwave.model.StringModel
        Axial model: damping sources, wall friction, attachments.
    frequency_hz : float
        Source frequency [Hz], > 0.
    source_nodes : sequence of int, shape (m,)
        Source node of each column.
    force_n : float
        Source amplitude [N], > 0 (the response, and so the damping, depends on it).
    line : LineParameters, optional
        The line to solve instead of ``model.line`` (a shock sub turned into a beam when the
        spring moves with the source); same elements as the model's grid.
    moving_spring, moving_spring_loss_factor, source
        As for :func:`~drillwave.frequency.greens.greens_columns`.
    tol : float
        Relative residual at which a column stops [-] (default :data:`AOT_TOLERANCE`).
    max_iterations : int
        Largest number of solves per column.
    amplitude_floor_m : float
        Smallest X [m] (module docstring).
    initial_amplitude_m : float or ndarray, optional
        Starting X [m] (scalar, (n,) or (n, m)); default the case's ``damping.axial_amplitude``.
    restart_amplitude_m : float, optional
        A column whose first residual exceeds :data:`RESTART_RESIDUAL` starts again from this
        amplitude everywhere [m] (a warm start that turned out poor).

    Returns
    -------
    ColumnSolution

    Raises
    ------
    InputError
        A model that is not axial; bad ``tol``, ``max_iterations``, ``amplitude_floor_m``,
        ``frequency_hz``, ``force_n`` or ``initial_amplitude_m``.
    """
    from drillwave.frequency.greens import greens_columns

    if model.motion != "axial":
        raise InputError("self-consistent Coulomb damping is axial", parameter="model")
    tol = _positive(tol, "tol")
    max_iterations = int(_positive(max_iterations, "max_iterations", integer=True))
    floor = _positive(amplitude_floor_m, "amplitude_floor_m")
    f = _positive(frequency_hz, "frequency_hz")
    force = _positive(force_n, "force_n")
    nodes = np.asarray(source_nodes)
    m, n = nodes.size, model.n_elements
    p = model.line if line is None else line
    contact = contact_elements(model)
    x = _start(model, initial_amplitude_m, n, m, floor)

    with serial_sweeps(1):
        upper = _upper_of(model, p, f, contact, nodes, x)

    def run(columns, amplitude):
        damping = model.damping_per_length(
            np.full(columns.size, f), displacement_amplitude_m=amplitude
        )
        return greens_columns(
            p,
            f,
            nodes[columns],
            top=model.top,
            bit=model.bit,
            damping_per_source=damping,
            moving_spring=moving_spring,
            moving_spring_loss_factor=moving_spring_loss_factor,
            source=source,
            upper=upper,
        )

    everything = np.arange(m)
    if not np.any(contact):
        with serial_sweeps(m):
            g = run(everything, x)
        ones = np.ones(m, dtype=int)
        return ColumnSolution(g, x, ones, np.ones(m, dtype=bool), np.zeros(m))
    iteration = _FixedPoint(np.log(x[contact]), math.log(floor))
    disp = np.zeros((n + 1, m, 1), dtype=complex)
    below = np.zeros_like(disp)
    above = np.zeros_like(disp)
    iterations = np.zeros(m, dtype=int)
    residual = np.full(m, np.inf)
    active = everything
    g = None
    with serial_sweeps(m):
        for k in range(1, max_iterations + 1):
            x_active = x[:, active]
            x_active[contact] = np.exp(iteration.x[:, active])
            x[:, active] = x_active
            g = run(active, x_active)
            disp[:, active], below[:, active], above[:, active] = (
                g.displacement,
                g.force,
                g.force_above,
            )
            iterations[active] += 1
            computed = element_amplitude(g.displacement[:, :, 0]) * force
            res = relative_residual(x_active, computed, contact, floor)
            residual[active] = res
            going = res > tol
            if not np.any(going) or k == max_iterations:
                break
            glog = np.log(np.maximum(computed[contact][:, going], floor))
            iteration.step(active[going], glog)
            if k == 1 and restart_amplitude_m is not None:
                poor = active[going][res[going] > RESTART_RESIDUAL]
                iteration.restart(poor, math.log(max(restart_amplitude_m, floor)))
            active = active[going]
    greens = dataclasses.replace(
        g,
        source_nodes=nodes.astype(np.int64),
        displacement=disp,
        force=below,
        force_above=above,
        element_force_top=below[:-1],
        element_force_bottom=above[1:],
    )
    return ColumnSolution(greens, x, iterations, residual <= tol, residual)
