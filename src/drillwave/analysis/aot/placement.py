"""AOT placement map: dynamic-friction fraction over bit depth × AOT distance (Shor 2016 §4.9)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from drillwave.analysis.aot.criterion import (
    LATERAL_INCLINATION_DEG,
    MOVE_MODES,
    PLACEMENT_DEPTHS,
    PLACEMENT_DISTANCES,
    PLACEMENT_MAX_DISTANCE_M,
    _check_force,
    best_distances,
    case_tools,
    criterion_of,
    dynamic_fraction,
    friction_limit_n,
)
from drillwave.case import Case, as_case
from drillwave.errors import InputError
from drillwave.frequency.greens import greens_function
from drillwave.model import AotTool, aot_node, check_bit_depths, models_for_depths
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
        Per depth, the shortest distance whose fraction is within 1 % of the largest [m]
        (:func:`~drillwave.analysis.aot.criterion.best_distances`).
    node_distance_m : ndarray (d, p)
        Distance of the grid node actually used (nearest node; within half an element) [m].
    aot_name : str
    aot_force_n, aot_frequency_hz : float
    move : str
        ``with_shock_sub`` or ``source`` (see :func:`aot`).
    best_band_m : ndarray (d, 2)
        Shortest and longest distance whose fraction is within 5 % of the largest [m].
    criterion : {'stand', 'element'}
        How the static-friction limit was taken.
    reference_length_m : float
        Reference length of the ``stand`` criterion [m].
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

    def to_json(self) -> dict:
        """The ``drillwave aot --json`` keys (fraction shaped depths × distances)."""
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
        """Size of the map and its best dynamic fraction (``drillwave aot``), the criterion,
        and per bit depth the best distance with its band.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of depths and distances; None for the case's.

        Returns
        -------
        str
        """
        from drillwave.results import heading, length_unit
        from drillwave.units import from_si

        lu = length_unit(self.display_units(units))

        def show(x):
            return f"{from_si(float(x), 'length', lu):.0f}"

        best = float(np.max(self.dynamic_fraction))
        rule = (
            f"static friction per {show(self.reference_length_m)} {lu} of string"
            if self.criterion == "stand"
            else "static friction per element (eq. 4.11 as printed)"
        )
        lines = [
            heading(
                self,
                f"placement map {self.bit_depth_m.size} depths × {self.aot_distance_m.size} "
                f"distances; best dynamic fraction {best:.2f}",
            ),
            f"  criterion: {rule}",
        ]
        for i, depth in enumerate(self.bit_depth_m):
            band = ""
            if self.best_band_m is not None:
                lo, hi = self.best_band_m[i]
                band = f" (within 5 %: {show(lo)}-{show(hi)} {lu})"
            lines.append(
                f"  bit at {show(depth)} {lu}: best AOT distance {show(self.best_distance_m[i])}"
                f" {lu}, fraction {float(np.max(self.dynamic_fraction[i])):.2f}{band}"
            )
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
            f"no bit depth between {min_depth:.1f} m (needed for the AOT distances) and the end "
            f"of the well path ({td:.1f} m)",
            parameter="bit_depths_m",
        )
    return np.linspace(start, td, PLACEMENT_DEPTHS)


def _check_array(values, parameter: str) -> np.ndarray:
    try:
        arr = np.atleast_1d(np.asarray(values, dtype=float))
    except (TypeError, ValueError):
        raise InputError(
            f"{parameter} must be numbers, got {values!r}", parameter=parameter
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
) -> AotPlacementResult:
    """Placement map: dynamic fraction for each bit depth × AOT-to-bit distance.

    Shor (2016) §4.5 ("iterating through a series of depths of interest … and for a range of
    agitator–bit distances") and Fig. 4.4 / 4.23. Per depth: one grid, one torque-and-drag
    normal force, one damping (Coulomb at the case's assumed amplitude: the equivalent-linear
    damping is held fixed, so the response is linear in the force and the map is monotone in
    it; ``case.damping.self_consistent`` is not applied here), and one Green's-function pass
    (:func:`drillwave.frequency.greens.greens_function`) for all positions.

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

    Returns
    -------
    AotPlacementResult

    Raises
    ------
    InputError
        No AOT; several AOTs and no ``aot_index``; a distance inside the BHA below the AOT or
        at/above the surface (``aot_distances_m``); a bad bit depth (``bit_depths_m``); a
        force ≤ 0 (``force_n``); ``move='with_shock_sub'`` without a shock sub below the AOT.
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
    below = case.string[tool.index + 1] if tool.index + 1 < len(case.string) else None
    has_shock = below is not None and below.kind == "shock_sub"
    if move is None:
        move = "with_shock_sub" if has_shock else "source"
    if move not in MOVE_MODES:
        raise InputError(f"move '{move}' is not one of {', '.join(MOVE_MODES)}", parameter="move")
    if move == "with_shock_sub" and not has_shock:
        raise InputError(
            "move 'with_shock_sub' needs a shock_sub directly below the AOT in the string",
            parameter="move",
        )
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
                f"the shallowest bit depth {shallowest:.1f} m leaves no room to move the AOT "
                f"above its BHA ({home:.1f} m)",
                parameter="bit_depths_m",
            )
        distances = np.linspace(home, top, PLACEMENT_DISTANCES)
    else:
        distances = _check_array(aot_distances_m, "aot_distances_m")
        tol = 1e-6 * max(1.0, home)
        if np.any(distances < home - tol):
            bad = float(distances[distances < home - tol][0])
            raise InputError(
                f"an AOT {bad:.2f} m above the bit would overlap the BHA below it "
                f"({', '.join(c.label for c in case.string[tool.index + 1 :])}: {home:.2f} m) "
                "or sit below the bit; distances must be at least that",
                parameter="aot_distances_m",
            )
        if np.any(distances >= shallowest):
            bad = float(distances[distances >= shallowest][0])
            raise InputError(
                f"an AOT {bad:.2f} m above the bit is above the surface for the bit depth "
                f"{shallowest:.2f} m; distances must be below every bit depth",
                parameter="aot_distances_m",
            )
    fractions = np.empty((depths.size, distances.size))
    node_dist = np.empty_like(fractions)
    models = models_for_depths(case, depths, motion="axial", survey=survey)
    for i, model in enumerate(models):
        frac, used = _placement_one_depth(model, tool, distances, move, rule, reference)
        fractions[i] = frac
        node_dist[i] = used
    best, band = best_distances(fractions, distances)
    return AotPlacementResult(
        bit_depth_m=depths,
        aot_distance_m=distances,
        dynamic_fraction=fractions,
        best_distance_m=best,
        node_distance_m=node_dist,
        aot_name=tool.name,
        aot_force_n=tool.force_n,
        aot_frequency_hz=tool.frequency_hz,
        move=move,
        best_band_m=band,
        criterion=rule,
        reference_length_m=reference,
        case_units=case.units,
        case_label=case.name,
    )


def _placement_one_depth(
    model, tool: AotTool, distances: np.ndarray, move: str, rule: str, reference: float
):
    """Dynamic fraction at each distance for one depth's model, and the node distances used."""
    grid = model.grid
    normal, mu_s = model.wall.normal_force_n, model.wall.static
    f = [tool.frequency_hz]
    damping = model.damping_per_length(f)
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
    md = grid.node_md_m
    target = grid.bit_depth_m - distances
    nodes = np.argmin(np.abs(md[None, :] - target[:, None]), axis=1)
    home = aot_node(grid, tool.index)
    nodes = np.minimum(nodes, home)  # never inside the BHA below the tool (rounding)
    nodes = np.maximum(nodes, 1)
    g = greens_function(
        p,
        f,
        nodes,
        motion="axial",
        top=model.top,
        bit=model.bit,
        damping_per_length=damping,
        **kwargs,
    )
    el = g.element_force_amplitude()[:, :, 0] * tool.force_n
    limit = friction_limit_n(
        normal, grid.length_m, mu_s, criterion=rule, reference_length_m=reference
    )
    dyn = el >= limit[:, None]
    return dynamic_fraction(dyn, grid.length_m, normal), grid.bit_depth_m - md[nodes]


# ---------------------------------------------------------------------------------------------
# Benefit
