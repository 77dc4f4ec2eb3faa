"""The string's response to its AOTs at one bit depth (Shor 2016 §4.4.3–4.5)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drillwave.analysis import setup
from drillwave.analysis.aot.criterion import (
    _friction,
    _tools,
    dynamic_fraction,
    dynamic_friction,
    element_force_amplitude,
)
from drillwave.analysis.coulomb import self_consistent_response
from drillwave.case import Case
from drillwave.errors import InputError
from drillwave.frequency.solve import Source, solve
from drillwave.results import Result
from drillwave.string.builder import build_grid
from drillwave.string.grid import Grid


@dataclass(frozen=True, eq=False)
class AotResponse(Result):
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


def aot_response(case: Case, *, bit_depth_m: float | None = None) -> AotResponse:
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
