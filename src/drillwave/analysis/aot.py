"""Axial oscillation tools: response, dynamic-friction criterion, placement map and benefit.

Shor (2016) §4.3–4.5 and §4.9. An AOT is a harmonic force source inside the string
(eq. 4.6–4.7): displacement continuous, the internal force jumps by the tool's force at the
bottom of the tool, just above its shock sub (Fig. 4.2; node from
:func:`drillwave.analysis.setup.aot_node`). Its amplitude is given, or the nozzle pressure drop
times the shock sub's pump-open area (eq. 4.8–4.9, with ``C_d`` squared per DESIGN.md errata:
``ΔP[psi] = ρ[ppg] Q[gpm]² / (12032 C_d² A[in²]²)``; :func:`drillwave.analysis.setup.aot_force_n`).

Dynamic-friction criterion (eq. 4.11)
------------------------------------
An element is in dynamic friction when the force amplitude reaching it can overcome static
friction, ``|F_i| ≥ μ_s,i F_n,i`` with ``F_n,i`` the element's torque-and-drag normal force
[N] (integrated over the element, in the case's operating mode) and ``μ_s`` the static factor
(``friction.static_cased`` / ``static_open_hole``, default the kinetic factor). The element force
``|F_i|`` is the mean of ``|F|`` at its two ends (the internal force at the element's top and
bottom, so a force jump at a source node does not count twice). Elements without contact
(``F_n = 0``) satisfy the criterion trivially. The **dynamic fraction** is the length-weighted
fraction of the string's elements in dynamic friction.

Several AOTs
------------
All AOTs of a case act at once. Tools with the same frequency are superposed (one solve with
several sources). Tools at different frequencies are solved per frequency and reported per
frequency; the combined amplitude used for the criterion, the displacement and the acceleration
is the **sum of the per-frequency amplitudes**: the peak of a sum of sinusoids at
incommensurate frequencies approaches ``Σ |F_k|`` over time, so this is the peak force the
string sees (an upper bound for commensurate frequencies).

Acceleration is ``a = −ω² U`` (eq. 4.10 with the DESIGN.md erratum's sign); the amplitude
``ω² |U|`` is reported.

Damping is :func:`drillwave.analysis.setup.damping_for` with the torque-and-drag normal force
of the case's operating mode (Coulomb at the case's assumed amplitude, Shor's default), or the
self-consistent amplitude of :mod:`drillwave.analysis.coulomb` when
``case.damping.self_consistent`` is set.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from drillwave.analysis import setup
from drillwave.analysis.coulomb import self_consistent_response
from drillwave.case import Case
from drillwave.errors import InputError
from drillwave.frequency.elements import LineParameters, line_parameters
from drillwave.frequency.greens import greens_function
from drillwave.frequency.solve import Source, solve
from drillwave.string.builder import build_grid, well_survey
from drillwave.string.grid import GRAVITY, Grid

PLACEMENT_DEPTHS = 20
"""Default number of bit depths of the placement map."""

PLACEMENT_DISTANCES = 60
"""Default number of AOT-to-bit distances of the placement map: fine enough to resolve the
standing-wave pattern (half a wavelength is about 160 m at 16 Hz, and 1500 m / 60 = 25 m)."""

PLACEMENT_MAX_DISTANCE_M = 1500.0
"""Default largest AOT-to-bit distance of the placement map [m]."""

LATERAL_INCLINATION_DEG = 80.0
"""Inclination from which the well counts as lateral for the default bit depths [deg]."""

MOVE_MODES = ("with_shock_sub", "source")
"""How the placement map moves the AOT (see :func:`aot_placement_for_case`)."""


# ---------------------------------------------------------------------------------------------
# Pure array functions


def element_force_amplitude(force_below, force_above) -> np.ndarray:
    """Mean ``|F|`` at the two ends of each element [N].

    Parameters
    ----------
    force_below : array_like (n+1, ...)
        Internal force just below each node [N] (``Response.force``); row ``e`` is the force at
        the top of element ``e``.
    force_above : array_like (n+1, ...)
        Internal force just above each node [N] (``Response.force_above``); row ``e + 1`` is
        the force at the bottom of element ``e``.

    Returns
    -------
    ndarray (n, ...)
    """
    below = np.abs(np.asarray(force_below))
    above = np.abs(np.asarray(force_above))
    return 0.5 * (below[:-1] + above[1:])


def dynamic_friction(element_force_n, normal_force_n, static_friction) -> np.ndarray:
    """Shor (2016) eq. 4.11: ``|F_i| ≥ μ_s F_n,i`` per element (broadcasting).

    Parameters
    ----------
    element_force_n : array_like (n, ...)
        Force amplitude reaching each element [N].
    normal_force_n : array_like (n,)
        Element normal force [N].
    static_friction : array_like (n,)
        Static friction factor [-].

    Returns
    -------
    ndarray of bool (n, ...)
    """
    force = np.asarray(element_force_n, dtype=float)
    limit = np.asarray(static_friction, dtype=float) * np.asarray(normal_force_n, dtype=float)
    limit = limit.reshape(limit.shape + (1,) * (force.ndim - 1))
    return force >= limit


def dynamic_fraction(dynamic, length_m, normal_force_n=None) -> np.ndarray:
    """Length-weighted fraction of elements in dynamic friction [-], over axis 0.

    With ``normal_force_n`` only elements in wall contact (``N > 0``) count, in the numerator
    and the denominator: the fraction of the string held by wall friction that the tool frees.
    Elements without contact satisfy eq. 4.11 trivially (``|F| ≥ 0``) and would otherwise
    count as freed, so that a long vertical section inflates the figure. A string with no
    wall contact at all has nothing to free and gives 1.

    Parameters
    ----------
    dynamic : array_like of bool, shape (n, ...)
        Whether each element is in dynamic friction (eq. 4.11, :func:`dynamic_friction`).
    length_m : array_like, shape (n,)
        Element lengths [m], the weights.
    normal_force_n : array_like, shape (n,), optional
        Element normal force [N]; when given, only elements with ``N > 0`` count.

    Returns
    -------
    ndarray, shape (...), or float
        Fraction in [0, 1] [-].
    """
    dyn = np.asarray(dynamic, dtype=bool)
    length = np.asarray(length_m, dtype=float)
    if normal_force_n is not None:
        length = length * (np.asarray(normal_force_n, dtype=float) > 0.0)
        if not np.any(length > 0):
            return np.ones(dyn.shape[1:]) if dyn.ndim > 1 else np.float64(1.0)
    length = np.broadcast_to(length.reshape(length.shape + (1,) * (dyn.ndim - 1)), dyn.shape)
    # The same reduction above and below the line, so that an all-dynamic string gives 1.0
    # exactly rather than 1 + 1 ulp.
    return np.sum(np.where(dyn, length, 0.0), axis=0) / np.sum(length, axis=0)


# ---------------------------------------------------------------------------------------------
# Case helpers


@dataclass(frozen=True)
class _Tool:
    index: int
    name: str
    force_n: float
    frequency_hz: float


def _tools(case: Case, force_n: float | None = None) -> list[_Tool]:
    found = setup.aot_components(case)
    if not found:
        raise InputError(
            "the case has no aot component (kind: aot) in its string",
            file=case.source,
            where="string",
        )
    tools = []
    for index, comp in found:
        force = setup.aot_force_n(case, comp) if force_n is None else force_n
        freq = setup.aot_frequency_hz(case, comp)
        if not math.isfinite(freq) or freq <= 0:
            raise InputError(
                f"the AOT frequency must be > 0 Hz, got {freq}",
                file=case.source,
                where=f"string[{index}].frequency",
            )
        if not math.isfinite(force) or force <= 0:
            raise InputError(
                f"the AOT force must be > 0 N, got {force}",
                file=case.source,
                where=f"string[{index}].force",
            )
        tools.append(_Tool(index, comp.label, float(force), float(freq)))
    return tools


def _check_force(force_n) -> float | None:
    if force_n is None:
        return None
    try:
        value = float(force_n)
    except (TypeError, ValueError):
        raise InputError(
            f"the AOT force must be a number, got {force_n!r}",
            file="<command line>",
            where="--force",
        ) from None
    if not math.isfinite(value) or value <= 0:
        raise InputError(
            f"the AOT force must be finite and > 0 N, got {force_n!r}",
            file="<command line>",
            where="--force",
        )
    return value


def _friction(case: Case, grid: Grid, static: bool) -> np.ndarray:
    return np.asarray(setup.friction_per_element(case, grid, static=static), dtype=float)


# ---------------------------------------------------------------------------------------------
# Response


@dataclass(frozen=True, eq=False)
class AotResponse:
    """The string's response to its AOTs at one bit depth (Shor 2016 Fig. 4.3, 4.21–4.22).

    Attributes
    ----------
    bit_depth_m : float
        [m].
    md_m : ndarray (n+1,)
        Node MD [m].
    element_md_m, element_length_m : ndarray (n,)
        Element midpoint MD and length [m].
    displacement_m : ndarray (n+1,)
        Displacement amplitude [m] (sum over frequencies, module docstring).
    force_n : ndarray (n+1,)
        Internal force amplitude just below each node [N] (sum over frequencies).
    element_force_n : ndarray (n,)
        Force amplitude reaching each element [N]: mean of ``|F|`` at its two ends.
    acceleration_m_s2 : ndarray (n+1,)
        Acceleration amplitude ``Σ ω² |U|`` [m/s²] (eq. 4.10).
    normal_force_n : ndarray (n,)
        Element normal force from torque and drag [N].
    static_friction : ndarray (n,)
        μ_s per element [-].
    dynamic : ndarray of bool (n,)
        Eq. 4.11 per element.
    dynamic_fraction : float
        Length-weighted fraction of the string in wall contact that is in dynamic friction
        [-] (see :func:`dynamic_fraction`).
    dynamic_fraction_of_string : float
        The same over the whole string, contact or not (Shor's figure) [-].
    aot_names : tuple of str
    aot_force_n, aot_frequency_hz, aot_md_m : tuple of float
        Per tool: force amplitude [N], frequency [Hz], MD of its source node [m].
    aot_nodes : tuple of int
    frequency_hz : ndarray (k,)
        The distinct tool frequencies [Hz].
    displacement : ndarray (n+1, k) complex
        Per-frequency complex displacement [m].
    force : ndarray (n+1, k) complex
        Per-frequency complex force just below each node [N].
    od_m, id_m : ndarray (n,)
        String dimensions [m].
    inclination_deg : ndarray (n+1,)
    tvd_m, north_m, east_m : ndarray (n+1,)
        Well path of the nodes [m] (3-D inset).
    operating_mode : str
        Torque-and-drag mode of the normal force.
    self_consistent : bool
        Whether the Coulomb amplitude was iterated (:mod:`drillwave.analysis.coulomb`).
    iterations : tuple of int
        Solves per frequency (1 each with the fixed amplitude).
    converged : bool
    """

    bit_depth_m: float
    md_m: np.ndarray
    element_md_m: np.ndarray
    element_length_m: np.ndarray
    displacement_m: np.ndarray
    force_n: np.ndarray
    element_force_n: np.ndarray
    acceleration_m_s2: np.ndarray
    normal_force_n: np.ndarray
    static_friction: np.ndarray
    dynamic: np.ndarray
    dynamic_fraction: float
    dynamic_fraction_of_string: float
    aot_names: tuple
    aot_force_n: tuple
    aot_frequency_hz: tuple
    aot_md_m: tuple
    aot_nodes: tuple
    frequency_hz: np.ndarray
    displacement: np.ndarray
    force: np.ndarray
    od_m: np.ndarray
    id_m: np.ndarray
    inclination_deg: np.ndarray
    tvd_m: np.ndarray
    north_m: np.ndarray
    east_m: np.ndarray
    operating_mode: str
    self_consistent: bool
    iterations: tuple
    converged: bool

    def to_json(self) -> dict:
        """Plain JSON: node arrays (n+1) and element arrays (n); per-tool lists."""
        return {
            "bit_depth_m": float(self.bit_depth_m),
            "md_m": self.md_m.tolist(),
            "element_md_m": self.element_md_m.tolist(),
            "displacement_m": self.displacement_m.tolist(),
            "force_n": self.force_n.tolist(),
            "element_force_n": self.element_force_n.tolist(),
            "acceleration_m_s2": self.acceleration_m_s2.tolist(),
            "normal_force_n": self.normal_force_n.tolist(),
            "static_friction": self.static_friction.tolist(),
            "dynamic": [bool(d) for d in self.dynamic],
            "dynamic_fraction": float(self.dynamic_fraction),
            "dynamic_fraction_of_string": float(self.dynamic_fraction_of_string),
            "aot_name": list(self.aot_names),
            "aot_force_n": [float(v) for v in self.aot_force_n],
            "aot_frequency_hz": [float(v) for v in self.aot_frequency_hz],
            "aot_md_m": [float(v) for v in self.aot_md_m],
            "frequency_hz": self.frequency_hz.tolist(),
            "amplitude_combination": "single" if self.frequency_hz.size == 1 else "sum",
            "operating_mode": self.operating_mode,
            "self_consistent": bool(self.self_consistent),
            "iterations": [int(i) for i in self.iterations],
            "converged": bool(self.converged),
        }

    def plot(self, ax=None, units: str = "si"):
        """Five panels against MD and a 3-D well-path inset (Shor 2016 Fig. 4.3 / 4.21).

        Displacement amplitude; force amplitude with the static-friction limit ``μ_s F_n``
        (elements in dynamic friction shaded); OD/ID; normal force per element; inclination.

        Parameters
        ----------
        ax : sequence of five Axes, optional
            Where to draw (no inset then); a new figure when omitted.
        units : {'si', 'oilfield'}

        Returns
        -------
        matplotlib.figure.Figure
        """
        import matplotlib.pyplot as plt

        from drillwave.units import display_units, from_si

        if units not in ("si", "oilfield"):
            raise InputError(f"units '{units}' is not one of si, oilfield", where="--units")
        names = display_units(units)
        lu, du, fu = names["length"], ("in" if units == "oilfield" else "mm"), names["force"]
        new = ax is None
        if new:
            fig, axes = plt.subplots(1, 5, figsize=(15, 7), sharey=True)
        else:
            axes = list(ax)
            fig = axes[0].figure
        md = from_si(self.md_m, "length", lu)
        emd = from_si(self.element_md_m, "length", lu)
        limit = self.static_friction * self.normal_force_n
        axes[0].plot(from_si(self.displacement_m, "length", du), md, color="tab:green")
        axes[0].set_xlabel(f"|U| [{du}]")
        axes[0].set_ylabel(f"MD [{lu}]")
        axes[1].plot(from_si(self.element_force_n, "force", fu), emd, label="|F|")
        axes[1].plot(from_si(limit, "force", fu), emd, "--", color="tab:red", label="μs Fn")
        dyn = self.dynamic
        axes[1].fill_betweenx(
            emd,
            0,
            from_si(self.element_force_n, "force", fu),
            where=dyn,
            color="tab:blue",
            alpha=0.2,
            label="dynamic",
        )
        axes[1].set_xlabel(f"force [{fu}] (dynamic {100 * self.dynamic_fraction:.0f} %)")
        axes[1].legend(loc="lower right", fontsize="small")
        axes[2].step(from_si(self.od_m, "length", du), emd, where="mid", label="OD")
        axes[2].step(from_si(self.id_m, "length", du), emd, where="mid", label="ID")
        axes[2].set_xlabel(f"OD / ID [{du}]")
        axes[2].legend(loc="lower right", fontsize="small")
        axes[3].plot(from_si(self.normal_force_n, "force", fu), emd, color="tab:brown")
        axes[3].set_xlabel(f"normal force per element [{fu}]")
        axes[4].plot(self.inclination_deg, md, color="k")
        axes[4].set_xlabel("inclination [deg]")
        for a in axes:
            for aot_md in self.aot_md_m:
                a.axhline(from_si(aot_md, "length", lu), color="tab:green", lw=0.8, ls=":")
            a.grid(True, alpha=0.3)
        axes[0].invert_yaxis()
        fig.suptitle(
            f"AOT response, bit at {from_si(self.bit_depth_m, 'length', lu):.0f} {lu}, "
            + ", ".join(f"{f:g} Hz" for f in self.aot_frequency_hz)
        )
        if new:
            fig.subplots_adjust(left=0.2)
            inset = fig.add_axes([0.0, 0.55, 0.17, 0.3], projection="3d")
            east = from_si(self.east_m, "length", lu)
            north = from_si(self.north_m, "length", lu)
            tvd = from_si(self.tvd_m, "length", lu)
            inset.plot(east, north, tvd, color="tab:red", lw=1)
            for node in self.aot_nodes:
                inset.scatter([east[node]], [north[node]], [tvd[node]], color="tab:green", s=20)
            inset.invert_zaxis()
            inset.set_xticks([])
            inset.set_yticks([])
            inset.set_zticks([])
            inset.set_title("well path", fontsize="small")
        return fig


def _build(case: Case, bit_depth_m: float | None, survey=None) -> Grid:
    return build_grid(case, bit_depth_m, survey=survey)


def aot_response_for_case(case: Case, *, bit_depth_m: float | None = None) -> AotResponse:
    """The axial response of the string to all AOTs of ``case`` (Shor 2016 §4.4.3–4.5).

    Parameters
    ----------
    case : Case
        With at least one ``aot`` component and a ``friction`` section.
    bit_depth_m : float, optional
        Bit depth [m]; default the case's operating point.

    Returns
    -------
    AotResponse

    Raises
    ------
    InputError
        No AOT in the string; no friction section; a bit depth the string cannot reach; an AOT
        force or frequency that is not > 0.
    """
    tools = _tools(case)
    grid = _build(case, bit_depth_m)
    normal = setup.normal_force_for_damping(case, grid)
    mu_s = _friction(case, grid, static=True)
    top = setup.top_boundary(case, "axial")
    bit = setup.bit_boundary(case, "axial")
    nodes = [setup.aot_node(grid, t.index) for t in tools]
    freqs = sorted({t.frequency_hz for t in tools})
    n = grid.n_elements
    disp = np.zeros((n + 1, len(freqs)), dtype=complex)
    force = np.zeros((n + 1, len(freqs)), dtype=complex)
    el_force = np.zeros((n, len(freqs)))
    iterations = []
    converged = True
    for k, f in enumerate(freqs):
        sources = [
            Source(node, t.force_n)
            for t, node in zip(tools, nodes, strict=True)
            if t.frequency_hz == f
        ]
        if case.damping.self_consistent:
            resp, its, ok = self_consistent_response(
                case, grid, [f], sources, top=top, bit=bit, normal_force_n=normal
            )
        else:
            damping = setup.damping_for(case, grid, "axial", [f], normal_force_n=normal)
            resp = solve(
                grid,
                [f],
                motion="axial",
                top=top,
                bit=bit,
                sources=sources,
                damping_per_length=damping,
            )
            its, ok = 1, True
        iterations.append(its)
        converged = converged and ok
        disp[:, k] = resp.displacement[:, 0]
        force[:, k] = resp.force[:, 0]
        el_force[:, k] = element_force_amplitude(resp.force, resp.force_above)[:, 0]
    omega = 2 * np.pi * np.asarray(freqs)
    disp_amp = np.abs(disp).sum(axis=1)
    force_amp = np.abs(force).sum(axis=1)
    element_amp = el_force.sum(axis=1)
    dyn = dynamic_friction(element_amp, normal, mu_s)
    return AotResponse(
        bit_depth_m=float(grid.bit_depth_m),
        md_m=np.asarray(grid.node_md_m, dtype=float),
        element_md_m=np.asarray(grid.element_md_m, dtype=float),
        element_length_m=np.asarray(grid.length_m, dtype=float),
        displacement_m=disp_amp,
        force_n=force_amp,
        element_force_n=element_amp,
        acceleration_m_s2=(np.abs(disp) * omega**2).sum(axis=1),
        normal_force_n=normal,
        static_friction=mu_s,
        dynamic=dyn,
        dynamic_fraction=float(dynamic_fraction(dyn, grid.length_m, normal)),
        dynamic_fraction_of_string=float(dynamic_fraction(dyn, grid.length_m)),
        aot_names=tuple(t.name for t in tools),
        aot_force_n=tuple(t.force_n for t in tools),
        aot_frequency_hz=tuple(t.frequency_hz for t in tools),
        aot_md_m=tuple(float(grid.node_md_m[j]) for j in nodes),
        aot_nodes=tuple(int(j) for j in nodes),
        frequency_hz=np.asarray(freqs, dtype=float),
        displacement=disp,
        force=force,
        od_m=np.asarray(grid.od_m, dtype=float),
        id_m=np.asarray(grid.id_m, dtype=float),
        inclination_deg=np.degrees(grid.inclination_rad),
        tvd_m=np.asarray(grid.tvd_m, dtype=float),
        north_m=np.asarray(grid.north_m, dtype=float),
        east_m=np.asarray(grid.east_m, dtype=float),
        operating_mode=setup.operating_mode(case),
        self_consistent=bool(case.damping.self_consistent),
        iterations=tuple(iterations),
        converged=converged,
    )


# ---------------------------------------------------------------------------------------------
# Placement map


@dataclass(frozen=True, eq=False)
class AotPlacementResult:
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
        Distance with the largest fraction per depth [m] (the smallest such distance on ties).
    node_distance_m : ndarray (d, p)
        Distance of the grid node actually used (nearest node; within half an element) [m].
    aot_name : str
    aot_force_n, aot_frequency_hz : float
    move : str
        ``with_shock_sub`` or ``source`` (see :func:`aot_placement_for_case`).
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

    def to_json(self) -> dict:
        """CONTRACT.md ``aot`` keys (fraction shaped depths × distances) and more."""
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
        }

    def plot(self, ax=None, units: str = "si"):
        """The map (distance × bit depth, colour = dynamic fraction) with the best distance.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Display units of the distances and depths (m or ft); the data stay SI.

        Returns
        -------
        matplotlib.figure.Figure
        """
        import matplotlib.pyplot as plt

        from drillwave.units import display_units, from_si

        if units not in ("si", "oilfield"):
            raise InputError(f"units '{units}' is not one of si, oilfield", where="--units")
        lu = display_units(units)["length"]
        if ax is None:
            fig, ax = plt.subplots(figsize=(7, 6))
        else:
            fig = ax.figure
        dist = from_si(self.aot_distance_m, "length", lu)
        depth = from_si(self.bit_depth_m, "length", lu)
        mesh = ax.pcolormesh(
            dist,
            depth,
            100 * self.dynamic_fraction,
            shading="nearest",
            cmap="viridis",
            vmin=0,
            vmax=100,
        )
        fig.colorbar(mesh, ax=ax, label="string in dynamic friction [%]")
        ax.plot(from_si(self.best_distance_m, "length", lu), depth, "w.-", label="best")
        ax.set_xlabel(f"AOT distance above the bit [{lu}]")
        ax.set_ylabel(f"bit depth [{lu}]")
        ax.invert_yaxis()
        ax.legend(loc="lower right")
        ax.set_title(f"AOT placement ({self.aot_frequency_hz:g} Hz, move: {self.move})")
        return fig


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
            file="<command line>",
            where="--bit-depths",
        )
    return np.linspace(start, td, PLACEMENT_DEPTHS)


def _check_array(values, where: str) -> np.ndarray:
    try:
        arr = np.atleast_1d(np.asarray(values, dtype=float))
    except (TypeError, ValueError):
        raise InputError(f"{where} must be numbers, got {values!r}", where=where) from None
    if arr.ndim != 1 or arr.size == 0 or not np.all(np.isfinite(arr)):
        raise InputError(f"{where} must be a non-empty list of finite numbers", where=where)
    return arr


def aot_placement_for_case(
    case: Case,
    *,
    bit_depths_m: Sequence[float] | None = None,
    aot_distances_m: Sequence[float] | None = None,
    force_n: float | None = None,
    move: str | None = None,
    aot_index: int | None = None,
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

    Returns
    -------
    AotPlacementResult

    Raises
    ------
    InputError
        No AOT; several AOTs and no ``aot_index``; a distance inside the BHA below the AOT or
        at/above the surface (``--aot-distances``); a bad bit depth (``--bit-depths``); a
        force ≤ 0 (``--force``); ``move='with_shock_sub'`` without a shock sub below the AOT.
    """
    force_override = _check_force(force_n)
    tools = _tools(case, force_override)
    if aot_index is None:
        if len(tools) > 1:
            raise InputError(
                "the string has several AOTs; choose the one to move with aot_index "
                f"(one of {', '.join(str(t.index) for t in tools)})",
                file="<command line>",
                where="--aot-index",
            )
        tool = tools[0]
    else:
        chosen = [t for t in tools if t.index == aot_index]
        if not chosen:
            raise InputError(
                f"string[{aot_index}] is not an aot (AOTs: "
                f"{', '.join(str(t.index) for t in tools)})",
                file="<command line>",
                where="--aot-index",
            )
        tool = chosen[0]
    below = case.string[tool.index + 1] if tool.index + 1 < len(case.string) else None
    has_shock = below is not None and below.kind == "shock_sub"
    if move is None:
        move = "with_shock_sub" if has_shock else "source"
    if move not in MOVE_MODES:
        raise InputError(f"move '{move}' is not one of {', '.join(MOVE_MODES)}", where="--move")
    if move == "with_shock_sub" and not has_shock:
        raise InputError(
            "move 'with_shock_sub' needs a shock_sub directly below the AOT in the string",
            file="<command line>",
            where="--move",
        )
    home = float(sum(c.length for c in case.string[tool.index + 1 :]))
    survey = well_survey(case)
    td = float(survey.md_m[-1])
    if bit_depths_m is None:
        depths = _default_depths(case, survey, home + 2 * case.grid.element_length)
    else:
        depths = _check_array(bit_depths_m, "--bit-depths")
        if np.any(depths <= 0) or np.any(depths > td + 1e-6):
            raise InputError(
                f"bit depths must lie in (0, {td:.2f}] m (the well path's end)",
                file="<command line>",
                where="--bit-depths",
            )
    shallowest = float(depths.min())
    if aot_distances_m is None:
        top = min(PLACEMENT_MAX_DISTANCE_M, 0.9 * shallowest)
        if top <= home:
            raise InputError(
                f"the shallowest bit depth {shallowest:.1f} m leaves no room to move the AOT "
                f"above its BHA ({home:.1f} m)",
                file="<command line>",
                where="--bit-depths",
            )
        distances = np.linspace(home, top, PLACEMENT_DISTANCES)
    else:
        distances = _check_array(aot_distances_m, "--aot-distances")
        tol = 1e-6 * max(1.0, home)
        if np.any(distances < home - tol):
            bad = float(distances[distances < home - tol][0])
            raise InputError(
                f"an AOT {bad:.2f} m above the bit would overlap the BHA below it "
                f"({', '.join(c.label for c in case.string[tool.index + 1 :])}: {home:.2f} m) "
                "or sit below the bit; distances must be at least that",
                file="<command line>",
                where="--aot-distances",
            )
        if np.any(distances >= shallowest):
            bad = float(distances[distances >= shallowest][0])
            raise InputError(
                f"an AOT {bad:.2f} m above the bit is above the surface for the bit depth "
                f"{shallowest:.2f} m; distances must be below every bit depth",
                file="<command line>",
                where="--aot-distances",
            )
    fractions = np.empty((depths.size, distances.size))
    node_dist = np.empty_like(fractions)
    for i, depth in enumerate(depths):
        grid = _build(case, float(depth), survey=survey)
        frac, used = _placement_one_depth(case, grid, tool, distances, move)
        fractions[i] = frac
        node_dist[i] = used
    best = distances[np.argmax(fractions, axis=1)]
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
    )


def _placement_one_depth(case: Case, grid: Grid, tool: _Tool, distances: np.ndarray, move: str):
    """Dynamic fraction at each distance for one grid, and the node distances used."""
    normal = setup.normal_force_for_damping(case, grid)
    mu_s = _friction(case, grid, static=True)
    f = [tool.frequency_hz]
    damping = setup.damping_for(case, grid, "axial", f, normal_force_n=normal)
    p = line_parameters(grid, "axial")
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
    home = setup.aot_node(grid, tool.index)
    nodes = np.minimum(nodes, home)  # never inside the BHA below the tool (rounding)
    nodes = np.maximum(nodes, 1)
    g = greens_function(
        p,
        f,
        nodes,
        motion="axial",
        top=setup.top_boundary(case, "axial"),
        bit=setup.bit_boundary(case, "axial"),
        damping_per_length=damping,
        **kwargs,
    )
    el = g.element_force_amplitude()[:, :, 0] * tool.force_n
    dyn = dynamic_friction(el, normal, mu_s)
    return dynamic_fraction(dyn, grid.length_m, normal), grid.bit_depth_m - md[nodes]


# ---------------------------------------------------------------------------------------------
# Benefit


@dataclass(frozen=True, eq=False)
class AotBenefit:
    """What the AOT buys while sliding: WOB and hookload with and without the tool.

    Attributes
    ----------
    bit_depth_m : float
        [m].
    free_weight_n : float
        Off-bottom hookload without axial friction (the string rotating off bottom) [N].
    wob_case_n : float
        The case's WOB [N].
    hookload_without_n, hookload_with_n : float
        Surface hookload for the case's WOB, sliding, without the tool (static friction on
        every element) and with it (kinetic where the tool makes friction dynamic) [N].
    slack_off_n : float
        The case's surface slack-off ``free_weight − hookload_without`` [N]: what the driller
        slacks off to put the case's WOB on the bit without the tool.
    wob_without_n, wob_with_n : float
        WOB transferred to the bit for that slack-off, without and with the tool [N]
        (``wob_without_n`` is the case's WOB by construction).
    dynamic_fraction : float
        Of the AOT response [-].
    friction_with, friction_without : ndarray (n,)
        Friction factors used per element [-].
    """

    bit_depth_m: float
    free_weight_n: float
    wob_case_n: float
    hookload_without_n: float
    hookload_with_n: float
    slack_off_n: float
    wob_without_n: float
    wob_with_n: float
    dynamic_fraction: float
    friction_with: np.ndarray
    friction_without: np.ndarray

    def to_json(self) -> dict:
        """Plain JSON, SI unit-suffixed keys."""
        return {
            "bit_depth_m": self.bit_depth_m,
            "free_weight_n": self.free_weight_n,
            "wob_case_n": self.wob_case_n,
            "hookload_n": {
                "without_aot": self.hookload_without_n,
                "with_aot": self.hookload_with_n,
            },
            "slack_off_n": self.slack_off_n,
            "wob_n": {"without_aot": self.wob_without_n, "with_aot": self.wob_with_n},
            "dynamic_fraction": self.dynamic_fraction,
        }

    def plot(self, ax=None, units: str = "si"):
        """Bars of WOB at the bit and surface hookload, without and with the tool.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Display unit of the forces (kN or klbf); the data stay SI.

        Returns
        -------
        matplotlib.figure.Figure
        """
        import matplotlib.pyplot as plt

        from drillwave.units import display_units, from_si

        if units not in ("si", "oilfield"):
            raise InputError(f"units '{units}' is not one of si, oilfield", where="--units")
        fu = display_units(units)["force"]
        if ax is None:
            fig, ax = plt.subplots(figsize=(6, 4))
        else:
            fig = ax.figure
        labels = ["WOB (same slack-off)", "hookload (case WOB)"]
        without = from_si(np.array([self.wob_without_n, self.hookload_without_n]), "force", fu)
        with_ = from_si(np.array([self.wob_with_n, self.hookload_with_n]), "force", fu)
        x = np.arange(2)
        ax.bar(x - 0.2, without, 0.4, label="without AOT")
        ax.bar(x + 0.2, with_, 0.4, label="with AOT")
        ax.set_xticks(x, labels)
        ax.set_ylabel(f"force [{fu}]")
        ax.legend()
        ax.set_title(f"AOT benefit while sliding ({100 * self.dynamic_fraction:.0f} % dynamic)")
        return fig


def sliding_hookload(grid: Grid, buoyed_weight_n_per_m, friction, wob_n) -> np.ndarray:
    """Sliding soft-string hookload [N] for friction rows ``(..., n)`` and one WOB [N].

    Johancsik et al. (1984), :func:`drillwave.mechanics.torque_drag.soft_string` in mode
    ``sliding`` with ``F = −WOB`` at the bit.

    Parameters
    ----------
    grid : Grid
        The discretised string (inclination, azimuth, element lengths, contact OD).
    buoyed_weight_n_per_m : array_like, shape (n,)
        Buoyed weight per length of each element [N/m].
    friction : array_like, shape (..., n)
        Friction factor of each element [-]; leading axes are separate friction sets (e.g.
        without and with the tool), solved at once.
    wob_n : float
        Weight on bit [N], ≥ 0 (compression at the bit).

    Returns
    -------
    ndarray, shape (...)
        Axial force at the top of the string [N], one per friction row.
    """
    from drillwave.mechanics.torque_drag import soft_string

    tension, _, _ = soft_string(
        grid.inclination_rad,
        grid.azimuth_rad,
        grid.length_m,
        buoyed_weight_n_per_m,
        friction,
        0.5 * np.asarray(grid.contact_od_m, dtype=float),
        mode="sliding",
        bit_force_n=float(wob_n),
    )
    return tension[..., 0]


def _buoyed_weight(case: Case, grid: Grid) -> np.ndarray:
    from drillwave.mechanics.torque_drag import buoyancy_factor

    return (
        np.asarray(grid.mass_per_length_kg_m, dtype=float)
        * GRAVITY
        * buoyancy_factor(case.fluid.density, np.asarray(grid.density_kg_m3, dtype=float))
    )


def wob_for_hookload(grid: Grid, buoyed_weight_n_per_m, friction, hookload_n: float) -> float:
    """The WOB [N] at which the sliding hookload equals ``hookload_n`` (bisection/brentq).

    The sliding hookload decreases with WOB; raises InputError if ``hookload_n`` exceeds the
    hookload at zero WOB (the string would not reach bottom).

    Parameters
    ----------
    grid : Grid
        The discretised string.
    buoyed_weight_n_per_m : array_like, shape (n,)
        Buoyed weight per length of each element [N/m].
    friction : array_like, shape (n,)
        Friction factor of each element [-].
    hookload_n : float
        Target sliding hookload [N].

    Returns
    -------
    float
        WOB [N], ≥ 0, to an absolute tolerance of 1e-6 N.
    """
    from scipy.optimize import brentq

    def residual(w):
        return float(sliding_hookload(grid, buoyed_weight_n_per_m, friction, w)) - hookload_n

    at_zero = residual(0.0)
    if at_zero < 0:
        raise InputError(
            "the hookload asked for is above the sliding hookload at zero WOB", where="hookload"
        )
    if at_zero == 0:
        return 0.0
    hi = max(1.0, hookload_n, at_zero)
    while residual(hi) > 0:
        hi *= 2.0
        if hi > 1e12:
            raise InputError("no WOB gives the hookload asked for", where="hookload")
    return float(brentq(residual, 0.0, hi, xtol=1e-6, rtol=1e-12))


def aot_benefit_for_case(
    case: Case, *, bit_depth_m: float | None = None, response: AotResponse | None = None
) -> AotBenefit:
    """WOB transfer and hookload while sliding, with and without the AOT.

    Sliding soft-string torque and drag (:func:`~drillwave.mechanics.torque_drag.soft_string`,
    which takes a per-element friction array) with the elements in dynamic friction at the
    kinetic factor (``friction.cased`` / ``open_hole``) and the rest at the static factor
    (``friction.static_cased`` / ``static_open_hole``, default the kinetic one); without the
    tool every element is at the static factor. Reported: the hookload for the case's WOB
    (``operation.wob``) with and without the tool, and the WOB transferred for the case's
    surface slack-off (the slack-off from the free off-bottom weight that gives the case's WOB
    without the tool).

    Parameters
    ----------
    case : Case
    bit_depth_m : float, optional
        [m]; default the case's.
    response : AotResponse, optional
        A response already computed for the same case and depth (saves the solve).

    Returns
    -------
    AotBenefit
    """
    from drillwave.mechanics.torque_drag import soft_string

    response = response or aot_response_for_case(case, bit_depth_m=bit_depth_m)
    grid = _build(case, response.bit_depth_m)
    mu_k = _friction(case, grid, static=False)
    mu_s = _friction(case, grid, static=True)
    with_tool = np.where(response.dynamic, mu_k, mu_s)
    weight = _buoyed_weight(case, grid)
    wob = float(case.operation.wob)
    hook = sliding_hookload(grid, weight, np.stack([mu_s, with_tool]), wob)
    tension, _, _ = soft_string(
        grid.inclination_rad,
        grid.azimuth_rad,
        grid.length_m,
        weight,
        mu_k,
        0.5 * np.asarray(grid.contact_od_m, dtype=float),
        mode="rotating",
    )
    free = float(tension[0])
    slack = free - float(hook[0])
    wob_with = wob_for_hookload(grid, weight, with_tool, float(hook[0]))
    return AotBenefit(
        bit_depth_m=float(grid.bit_depth_m),
        free_weight_n=free,
        wob_case_n=wob,
        hookload_without_n=float(hook[0]),
        hookload_with_n=float(hook[1]),
        slack_off_n=slack,
        wob_without_n=wob,
        wob_with_n=wob_with,
        dynamic_fraction=response.dynamic_fraction,
        friction_with=with_tool,
        friction_without=mu_s,
    )
