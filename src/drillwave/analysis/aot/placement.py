"""AOT placement map: dynamic-friction fraction over bit depth × AOT distance (Shor 2016 §4.9)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from drillwave.analysis import coulomb
from drillwave.analysis.aot.criterion import (
    LATERAL_INCLINATION_DEG,
    MOVE_MODES,
    PLACEMENT_DEPTHS,
    PLACEMENT_DISTANCES,
    PLACEMENT_MAX_DISTANCE_M,
    _check_force,
    amplitude_rule_of,
    best_distances,
    best_window_m,
    case_tools,
    criterion_of,
    dynamic_fraction,
    dynamic_share,
    force_model_of,
    friction_limit_n,
    shock_sub_below,
)
from drillwave.analysis.aot.summary import not_converged_warning
from drillwave.analysis.coulomb import (
    AOT_TOLERANCE,
    DEFAULT_START_AMPLITUDE_M,
    self_consistent_columns,
    serial_sweeps,
)
from drillwave.case import Case, as_case
from drillwave.errors import InputError, format_value
from drillwave.frequency.greens import greens_function
from drillwave.limits import MAX_PLACEMENT_POINTS, check_size
from drillwave.model import AotTool, aot_node, check_bit_depths, models_for_depths
from drillwave.model.depths import decimal_text
from drillwave.results import Result
from drillwave.string.builder import well_survey
from drillwave.string.line import LineParameters


@dataclass(frozen=True, eq=False)
class AotPlacementResult(Result):
    """Dynamic fraction over bit depth × AOT-to-bit distance (Shor 2016 Fig. 4.4, 4.23).

    Attributes
    ----------
    bit_depth_m : ndarray (d,)
        [m].
    aot_distance_m : ndarray (p,)
        Requested distances of the AOT's source node above the bit [m].
    dynamic_fraction : ndarray (d, p)
        Length-weighted fraction of the string in dynamic friction [-].
    best_distance_m : ndarray (d,)
        Per depth, the shortest distance whose score (the fraction averaged over
        :attr:`best_window_m`) is within 1 % of the largest score [m]
        (:func:`~drillwave.analysis.aot.criterion.best_distances`).
    node_distance_m : ndarray (d, p)
        Distance of the grid node actually used (nearest node; within half an element) [m].
    aot_name : str
    aot_force_n, aot_frequency_hz : float
    move : str
        ``with_shock_sub`` or ``source`` (see :func:`aot`).
    best_band_m : ndarray (d, 2)
        Shortest and longest distance of the run around the best whose scores are within 5 %
        of the largest [m].
    criterion : {'stand', 'element'}
        How the static-friction limit was taken.
    reference_length_m : float
        Reference length of the ``stand`` criterion [m].
    force_model : {'pair', 'external'}
        How the tool's force acts (:func:`~drillwave.analysis.aot.criterion.force_model_of`).
    amplitude : {'self_consistent', 'fixed'}
        Amplitude of the Coulomb equivalent (:mod:`drillwave.analysis.coulomb`).
    amplitude_floor_m : float
        Smallest self-consistent amplitude [m].
    iterations : ndarray of int (d, p)
        Solves per depth and distance (1 with the fixed amplitude).
    residual : ndarray (d, p)
        Final ``max |(|U| − X)/X|`` over the elements in contact [-] (0 with the fixed
        amplitude).
    friction_relief_n : ndarray (d, p)
        Static friction removed: ``Σ (μ_s − μ_k) F_n`` over the elements in contact that the
        tool frees [N], the first-order gain of hookload (at the same WOB) and of WOB (at the
        same slack-off) while sliding (docs/models/aot-criterion.md).
    best_friction_relief_n : ndarray (d,)
        The friction relief at the best distance of each depth [N].
    fixed_amplitude_m : float or None
        ``damping.axial_amplitude`` [m], the amplitude of the ``fixed`` rule (None without
        Coulomb damping).
    best_window_m : float
        Width of the window the best distance and the band average the fraction over, a
        quarter wavelength of the tool's frequency in the top drill pipe [m]
        (:func:`~drillwave.analysis.aot.criterion.best_distances`).
    """

    bit_depth_m: np.ndarray
    aot_distance_m: np.ndarray
    dynamic_fraction: np.ndarray
    best_distance_m: np.ndarray
    node_distance_m: np.ndarray
    aot_name: str
    aot_force_n: float
    aot_frequency_hz: float
    move: str
    best_band_m: np.ndarray | None = None
    criterion: str = "stand"
    reference_length_m: float = 0.0
    force_model: str = "external"
    amplitude: str = "fixed"
    amplitude_floor_m: float = 0.0
    iterations: np.ndarray | None = None
    residual: np.ndarray | None = None
    friction_relief_n: np.ndarray | None = None
    best_friction_relief_n: np.ndarray | None = None
    fixed_amplitude_m: float | None = None
    best_window_m: float = 0.0

    @property
    def converged(self) -> bool:
        """Whether every position's amplitude iteration reached its tolerance."""
        return self.residual is None or bool(np.all(self.residual <= AOT_TOLERANCE))

    def to_json(self) -> dict:
        """The ``drillwave aot --json`` keys (fraction shaped depths × distances)."""

        def listed(a):
            return [] if a is None else np.asarray(a).tolist()

        return {
            "bit_depth_m": self.bit_depth_m.tolist(),
            "aot_distance_m": self.aot_distance_m.tolist(),
            "dynamic_fraction": self.dynamic_fraction.tolist(),
            "best_distance_m": self.best_distance_m.tolist(),
            "node_distance_m": self.node_distance_m.tolist(),
            "aot_name": self.aot_name,
            "aot_force_n": float(self.aot_force_n),
            "aot_frequency_hz": float(self.aot_frequency_hz),
            "move": self.move,
            "best_band_m": [] if self.best_band_m is None else self.best_band_m.tolist(),
            "criterion": self.criterion,
            "reference_length_m": float(self.reference_length_m),
            "force_model": self.force_model,
            "amplitude": self.amplitude,
            "amplitude_floor_m": float(self.amplitude_floor_m),
            "iterations": listed(self.iterations),
            "converged": self.converged,
            "max_residual": 0.0 if self.residual is None else float(np.max(self.residual)),
            "friction_relief_n": listed(self.friction_relief_n),
            "best_friction_relief_n": listed(self.best_friction_relief_n),
            "best_window_m": float(self.best_window_m),
        }

    def to_dataframe(self):
        """One row per (bit depth, AOT distance): ``bit_depth_m, aot_distance_m,
        dynamic_fraction, node_distance_m, best`` (the best distance of that depth).

        Returns
        -------
        pandas.DataFrame
        """
        from drillwave.results import long_frame

        best = self.aot_distance_m[None, :] == self.best_distance_m[:, None]
        return long_frame(
            {"bit_depth_m": self.bit_depth_m, "aot_distance_m": self.aot_distance_m},
            {
                "dynamic_fraction": self.dynamic_fraction,
                "node_distance_m": self.node_distance_m,
                "best": best,
            },
        )

    def summary(self, units: str | None = None) -> str:
        """The map's findings (``drillwave aot``): how it was computed, then per bit depth
        the best AOT distance, the band of good distances, the share of the string freed and
        the static friction removed (the hookload / WOB gain while sliding).

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of depths, distances and forces; None for the case's.

        Returns
        -------
        str
        """
        from drillwave.analysis.aot.summary import assumption_lines
        from drillwave.results import heading
        from drillwave.units import display_units, from_si

        shown_units = self.display_units(units)
        shown = display_units(shown_units)
        lu, fu = shown["length"], shown["force"]

        def show(x):
            return f"{from_si(float(x), 'length', lu):.0f}"

        best = float(np.max(self.dynamic_fraction))
        iterations = np.ones(1, dtype=int) if self.iterations is None else self.iterations
        residual = np.zeros(1) if self.residual is None else self.residual
        lines = [
            heading(
                self,
                f"AOT placement map, {self.bit_depth_m.size} bit depths × "
                f"{self.aot_distance_m.size} AOT distances ({self.aot_frequency_hz:g} Hz, "
                f"{from_si(self.aot_force_n, 'force', fu):.3g} {fu}, move {self.move}); "
                f"best dynamic fraction {best:.2f}",
            ),
            *assumption_lines(
                units=shown_units,
                criterion=self.criterion,
                reference_length_m=self.reference_length_m,
                force_model=self.force_model,
                amplitude=self.amplitude,
                amplitude_floor_m=self.amplitude_floor_m,
                fixed_amplitude_m=self.fixed_amplitude_m,
                iterations=iterations,
                residual=residual,
                tolerance=AOT_TOLERANCE,
            ),
        ]
        index = np.arange(self.aot_distance_m.size)
        for i, depth in enumerate(self.bit_depth_m):
            at = int(index[self.aot_distance_m == self.best_distance_m[i]][0])
            text = (
                f"  bit at {show(depth)} {lu}: AOT {show(self.best_distance_m[i])} {lu} above "
                "the bit"
            )
            if self.best_band_m is not None:
                lo, hi = self.best_band_m[i]
                text += f" (within 5 %: {show(lo)}-{show(hi)} {lu})"
            text += f", frees {100 * self.dynamic_fraction[i, at]:.0f} % of the string in contact"
            if self.best_friction_relief_n is not None:
                relief = from_si(float(self.best_friction_relief_n[i]), "force", fu)
                text += f", static friction removed {relief:.3g} {fu} (≈ WOB gain, same slack-off)"
            lines.append(text)
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """The map (distance × bit depth, colour = dynamic fraction) with the best distance
        (:func:`drillwave.plot.aot.plot_aot_placement`).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Display units of the distances and depths (m or ft); None for the case's
            (:attr:`case_units`). The data stay SI.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.aot import plot_aot_placement

        units = self.display_units(units)
        return plot_aot_placement(self, ax=ax, units=units)


def _default_depths(case: Case, survey, min_depth: float) -> np.ndarray:
    """Bit depths over the lateral (inclination ≥ 80°), else over the last 40 % of TD."""
    td = float(survey.md_m[-1])
    inc = np.asarray(survey.inc_deg, dtype=float)
    lateral = np.flatnonzero(inc >= LATERAL_INCLINATION_DEG)
    start = float(survey.md_m[lateral[0]]) if lateral.size else 0.6 * td
    if start >= td:
        start = 0.6 * td
    start = max(start, min_depth)
    if start >= td:
        raise InputError(
            f"no bit depth between {decimal_text(min_depth, 1)} m (needed for the AOT distances) "
            f"and the end of the well path ({decimal_text(td, 1)} m)",
            parameter="bit_depths_m",
        )
    return np.linspace(start, td, PLACEMENT_DEPTHS)


def _check_array(values, parameter: str) -> np.ndarray:
    try:
        arr = np.atleast_1d(np.asarray(values, dtype=float))
    except (TypeError, ValueError):
        raise InputError(
            f"{parameter} must be numbers, got {format_value(values)}", parameter=parameter
        ) from None
    if arr.ndim != 1 or arr.size == 0 or not np.all(np.isfinite(arr)):
        raise InputError(
            f"{parameter} must be a non-empty list of finite numbers", parameter=parameter
        )
    return arr


def aot(
    case: Case,
    *,
    bit_depths_m: Sequence[float] | None = None,
    aot_distances_m: Sequence[float] | None = None,
    force_n: float | None = None,
    move: str | None = None,
    aot_index: int | None = None,
    criterion: str | None = None,
    reference_length_m: float | None = None,
    amplitude: str | None = None,
    force_model: str | None = None,
) -> AotPlacementResult:
    """Placement map: dynamic fraction for each bit depth × AOT-to-bit distance.

    Shor (2016) §4.5 ("iterating through a series of depths of interest … and for a range of
    agitator–bit distances") and Fig. 4.4 / 4.23. Per depth: one grid, one torque-and-drag
    normal force, and the responses to the tool at every position at once. With the
    self-consistent amplitude (the default) each position has its own Coulomb damping, and
    the iteration runs over all positions together, one batched sweep per iteration
    (:func:`drillwave.analysis.coulomb.self_consistent_columns`); with the fixed amplitude one
    damping serves every position and one Green's-function pass
    (:func:`drillwave.frequency.greens.greens_function`) gives them all (the response is then
    linear in the force and the map monotone in it).

    The fraction counts the freed length of each element (the force amplitude linear along
    it, :func:`~drillwave.analysis.aot.criterion.dynamic_share`); the best distance and its
    band are taken on the fraction averaged over a quarter wavelength of the tool's frequency
    (:func:`~drillwave.analysis.aot.criterion.best_distances`, docs/models/aot-criterion.md).

    How the tool moves (``move``):

    - ``with_shock_sub`` (default when a shock sub sits directly below the AOT): the AOT and
      its shock-sub spring move together. The grid is not rebuilt; the original shock-sub
      element becomes a beam of its own geometry and, for each position, the element just
      below the source node is replaced by the shock-sub spring (its own mass lumped to its
      ends, as for any spring element). At the AOT's home position this is the case's string
      exactly. The AOT body's own geometry stays where the case puts it, and torque and drag
      use the case's string (the small change of mass distribution is neglected).
    - ``source``: only the force source moves, the string stays as built (what Shor's
      iteration does). Default when there is no shock sub below the AOT.

    Parameters
    ----------
    case : Case
    bit_depths_m : sequence of float, optional
        [m]; default :data:`PLACEMENT_DEPTHS` depths over the lateral (from the first survey
        point with inclination ≥ 80° to TD), or over the last 40 % of TD without a lateral.
    aot_distances_m : sequence of float, optional
        Distances of the AOT's source node above the bit [m], each at least the length of the
        BHA below the AOT (shock sub to bit) and below every bit depth. Default
        :data:`PLACEMENT_DISTANCES` values from that BHA length (the home position) to
        min(1500 m, 90 % of the shallowest bit depth). Each is snapped to the nearest grid node.
    force_n : float, optional
        AOT force amplitude [N] (> 0); default the case's (given or from the nozzles).
    move : {'with_shock_sub', 'source'}, optional
    aot_index : int, optional
        Index in ``case.string`` of the AOT to move when the string has several (the others
        are left out of the map).
    criterion : {'stand', 'element'}, optional
        Static-friction criterion (:func:`~drillwave.analysis.aot.criterion.friction_limit_n`);
        default the case's ``aot.criterion`` (``stand``).
    reference_length_m : float, optional
        Reference length of the ``stand`` criterion [m]; default the case's
        ``aot.reference_length``, else one stand (three joints of the top drill pipe).
    amplitude : {'self_consistent', 'fixed'}, optional
        Amplitude of the Coulomb equivalent (Shor 2016 eq. 4.5): per element and position the
        amplitude the model computes there (:func:`~drillwave.analysis.coulomb.
        self_consistent_columns`, to 1 %, each depth starting from the previous depth's
        amplitudes by distance from the bit), or the case's ``damping.axial_amplitude`` for
        every element; default the case's ``aot.amplitude`` (``self_consistent``).
    force_model : {'pair', 'external'}, optional
        ``pair``: the pump-open force on both ends of the shock sub that moves with the tool;
        ``external``: Shor (2016) eq. 4.6's point force at the tool's lower end. Default the
        case's ``aot.force_model``, else ``pair`` when the shock sub moves with the tool
        (``move='with_shock_sub'``) and ``external`` when the force moves alone.

    Returns
    -------
    AotPlacementResult

    Raises
    ------
    InputError
        No AOT; several AOTs and no ``aot_index``; a distance inside the BHA below the AOT or
        at/above the surface (``aot_distances_m``); a bad bit depth (``bit_depths_m``); a
        force ≤ 0 (``force_n``); ``move='with_shock_sub'`` without a shock sub below the AOT;
        ``force_model='pair'`` without a shock sub below the AOT or with ``move='source'``
        (the shock sub would stay behind); an unknown ``amplitude``; more bit depths × distances
        than :data:`drillwave.limits.MAX_PLACEMENT_POINTS`.
    """
    case = as_case(case)
    rule, reference = criterion_of(case, criterion, reference_length_m)
    force_override = _check_force(force_n)
    tools = case_tools(case, force_override)
    if aot_index is None:
        if len(tools) > 1:
            raise InputError(
                "the string has several AOTs; choose the one to move with aot_index "
                f"(one of {', '.join(str(t.index) for t in tools)})",
                parameter="aot_index",
            )
        tool = tools[0]
    else:
        chosen = [t for t in tools if t.index == aot_index]
        if not chosen:
            raise InputError(
                f"string[{aot_index}] is not an aot (AOTs: "
                f"{', '.join(str(t.index) for t in tools)})",
                parameter="aot_index",
            )
        tool = chosen[0]
    has_shock = shock_sub_below(case, tool)
    if move is None:
        move = "with_shock_sub" if has_shock else "source"
    if move not in MOVE_MODES:
        raise InputError(f"move '{move}' is not one of {', '.join(MOVE_MODES)}", parameter="move")
    if move == "with_shock_sub" and not has_shock:
        raise InputError(
            "move 'with_shock_sub' needs a shock_sub directly below the AOT in the string",
            parameter="move",
        )
    if move == "source" and force_model is None and case.aot.force_model is None:
        forces = "external"  # the shock sub stays behind: nothing for a pair to act across
    else:
        forces = force_model_of(case, [tool], force_model)
    if forces == "pair" and move == "source":
        raise InputError(
            "the pair acts across the shock sub, which stays where the case puts it with move "
            "'source'; move it with the tool (move 'with_shock_sub') or give force_model "
            "'external'",
            parameter="move",
        )
    amplitude_rule = amplitude_rule_of(case, amplitude)
    floor = case.aot.amplitude_floor
    home = float(sum(c.length for c in case.string[tool.index + 1 :]))
    survey = well_survey(case)
    if bit_depths_m is None:
        depths = _default_depths(case, survey, home + 2 * case.grid.element_length)
    else:
        depths = check_bit_depths(case, bit_depths_m, survey)
    shallowest = float(depths.min())
    if aot_distances_m is None:
        top = min(PLACEMENT_MAX_DISTANCE_M, 0.9 * shallowest)
        if top <= home:
            raise InputError(
                f"the shallowest bit depth {decimal_text(shallowest, 1)} m leaves no room to move "
                f"the AOT above its BHA ({decimal_text(home, 1)} m)",
                parameter="bit_depths_m",
            )
        distances = np.linspace(home, top, PLACEMENT_DISTANCES)
    else:
        distances = _check_array(aot_distances_m, "aot_distances_m")
        tol = 1e-6 * max(1.0, home)
        if np.any(distances < home - tol):
            bad = float(distances[distances < home - tol][0])
            raise InputError(
                f"an AOT {decimal_text(bad, 2)} m above the bit would overlap the BHA below it "
                f"({', '.join(c.label for c in case.string[tool.index + 1 :])}: "
                f"{decimal_text(home, 2)} m) or sit below the bit; distances must be at least that",
                parameter="aot_distances_m",
            )
        if np.any(distances >= shallowest):
            bad = float(distances[distances >= shallowest][0])
            raise InputError(
                f"an AOT {decimal_text(bad, 2)} m above the bit is above the surface for the bit "
                f"depth {decimal_text(shallowest, 2)} m; distances must be below every bit depth",
                parameter="aot_distances_m",
            )
    check_size(
        depths.size * distances.size,
        MAX_PLACEMENT_POINTS,
        what=f"map points ({depths.size} bit depths x {distances.size} AOT distances)",
        parameter="bit_depths_m" if aot_distances_m is None else "aot_distances_m",
        hint="give fewer bit depths or distances",
    )
    rows = []
    previous = None
    window = 0.0
    models = models_for_depths(case, depths, motion="axial", survey=survey)
    for model in models:
        previous = _placement_one_depth(
            model, tool, distances, move, rule, reference, forces, amplitude_rule, floor, previous
        )
        rows.append(previous)
        window = best_window_m(model, tool.frequency_hz)
    fractions = np.stack([r.fraction for r in rows])
    best, band = best_distances(fractions, distances, window_m=window)
    relief = np.stack([r.relief_n for r in rows])
    pick = np.searchsorted(distances, best) if np.all(np.diff(distances) > 0) else None
    if pick is None:
        pick = np.array([int(np.flatnonzero(distances == b)[0]) for b in best])
    result = AotPlacementResult(
        bit_depth_m=depths,
        aot_distance_m=distances,
        dynamic_fraction=fractions,
        best_distance_m=best,
        node_distance_m=np.stack([r.node_distance_m for r in rows]),
        aot_name=tool.name,
        aot_force_n=tool.force_n,
        aot_frequency_hz=tool.frequency_hz,
        move=move,
        best_band_m=band,
        criterion=rule,
        reference_length_m=reference,
        force_model=forces,
        amplitude=amplitude_rule,
        amplitude_floor_m=floor,
        iterations=np.stack([r.iterations for r in rows]),
        residual=np.stack([r.residual for r in rows]),
        friction_relief_n=relief,
        best_friction_relief_n=relief[np.arange(depths.size), pick],
        fixed_amplitude_m=(case.damping.axial_amplitude if case.damping.coulomb else None),
        best_window_m=window,
        case_units=case.units,
        case_label=case.name,
    )
    return result.with_warnings(not_converged_warning(result.residual))


@dataclass(frozen=True)
class _DepthMap:
    """One depth's row of the placement map (internal)."""

    fraction: np.ndarray
    node_distance_m: np.ndarray
    relief_n: np.ndarray
    iterations: np.ndarray
    residual: np.ndarray
    converged: np.ndarray
    amplitude_m: np.ndarray | None
    distance_from_bit_m: np.ndarray


def _warm_start(previous: _DepthMap | None, grid, start_m: float):
    """The previous depth's converged amplitudes moved to this grid by distance from the bit
    (each element takes the nearest one), or ``start_m`` for the first depth."""
    if previous is None or previous.amplitude_m is None:
        return start_m
    here = grid.bit_depth_m - np.asarray(grid.element_md_m, dtype=float)
    there = previous.distance_from_bit_m  # ascending from the top: descending distances
    order = np.argsort(there)
    k = np.clip(np.searchsorted(there[order], here), 1, there.size - 1)
    left, right = order[k - 1], order[k]
    nearest = np.where(np.abs(there[left] - here) <= np.abs(there[right] - here), left, right)
    return previous.amplitude_m[nearest]


def _placement_one_depth(
    model,
    tool: AotTool,
    distances: np.ndarray,
    move: str,
    rule: str,
    reference: float,
    force_model: str,
    amplitude: str,
    floor: float,
    previous: _DepthMap | None,
) -> _DepthMap:
    """Dynamic fraction, friction relief and iteration record at each distance, one depth."""
    grid = model.grid
    normal, mu_s, mu_k = model.wall.normal_force_n, model.wall.static, model.wall.kinetic
    f = tool.frequency_hz
    p = model.line
    kwargs = {}
    if move == "with_shock_sub":
        shock = grid.components[tool.index + 1]
        elements = np.arange(shock.first_element, shock.last_element)
        spring = p.spring.copy()
        k_spring = float(spring[elements[0]])
        loss = float(p.loss_factor[elements[0]])
        spring[elements] = 0.0
        p = LineParameters(
            p.length_m, p.stiffness, p.inertia_per_length, p.loss_factor, spring, p.node_mass
        )
        kwargs = {"moving_spring": k_spring, "moving_spring_loss_factor": loss}
    source = "pair" if force_model == "pair" else "force"
    md = grid.node_md_m
    target = grid.bit_depth_m - distances
    nodes = np.argmin(np.abs(md[None, :] - target[:, None]), axis=1)
    home = aot_node(grid, tool.index)
    nodes = np.minimum(nodes, home)  # never inside the BHA below the tool (rounding)
    nodes = np.maximum(nodes, 1)
    m = nodes.size
    if amplitude == "self_consistent":
        solution = self_consistent_columns(
            model,
            f,
            nodes,
            tool.force_n,
            line=p,
            source=source,
            amplitude_floor_m=floor,
            initial_amplitude_m=_warm_start(previous, grid, DEFAULT_START_AMPLITUDE_M),
            max_iterations=coulomb.DEFAULT_MAX_ITERATIONS,
            restart_amplitude_m=None if previous is None else DEFAULT_START_AMPLITUDE_M,
            **kwargs,
        )
        g = solution.greens
        iterations, residual = solution.iterations, solution.residual
        converged, x = solution.converged, solution.amplitude_m
    else:
        with serial_sweeps(1):
            g = greens_function(
                p,
                [f],
                nodes,
                motion="axial",
                top=model.top,
                bit=model.bit,
                damping_per_length=model.damping_per_length([f]),
                source=source,
                **kwargs,
            )
        iterations, residual = np.ones(m, dtype=int), np.zeros(m)
        converged, x = np.ones(m, dtype=bool), None
    limit = friction_limit_n(
        normal, grid.length_m, mu_s, criterion=rule, reference_length_m=reference
    )
    share = dynamic_share(
        g.element_force_top[:, :, 0] * tool.force_n,
        g.element_force_bottom[:, :, 0] * tool.force_n,
        limit,
        criterion=rule,
    )
    relief = np.sum(share * ((mu_s - mu_k) * normal)[:, None], axis=0)
    return _DepthMap(
        fraction=dynamic_fraction(share, grid.length_m, normal),
        node_distance_m=grid.bit_depth_m - md[nodes],
        relief_n=relief,
        iterations=iterations,
        residual=residual,
        converged=converged,
        amplitude_m=x,
        distance_from_bit_m=grid.bit_depth_m - np.asarray(grid.element_md_m, dtype=float),
    )
