"""The string's response to its AOTs at one bit depth (Shor 2016 §4.4.3–4.5)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drillwave.analysis import coulomb as coulomb_module
from drillwave.analysis.aot.criterion import (
    amplitude_rule_of,
    case_tools,
    criterion_of,
    dynamic_fraction,
    dynamic_share,
    element_force_amplitude,
    force_model_of,
    friction_limit_n,
    quasi_static_reach,
    tool_sources,
)
from drillwave.analysis.aot.summary import not_converged_warning
from drillwave.analysis.coulomb import (
    AOT_TOLERANCE,
    DEFAULT_START_AMPLITUDE_M,
    self_consistent_response,
    serial_sweeps,
)
from drillwave.frequency.solve import solve
from drillwave.model import as_model
from drillwave.results import Result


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
        Whether the force reaching each element is at least its static-friction limit
        (:func:`~drillwave.analysis.aot.criterion.friction_limit_n`) over at least half its
        length (the mean of ``|F|`` at its ends reaches it).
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
        Whether every frequency's iteration reached :data:`~drillwave.analysis.coulomb.
        AOT_TOLERANCE`.
    criterion : {'stand', 'element'}
        How the static-friction limit was taken.
    reference_length_m : float
        Reference length of the ``stand`` criterion [m].
    friction_limit_n : ndarray (n,)
        Static-friction limit of each element [N].
    quasi_static_reach_m : tuple of float
        Length of string above and below the (first) tool that its force can drag against the
        accumulated static friction, the string taken as rigid [m]
        (:func:`~drillwave.analysis.aot.criterion.quasi_static_reach`).
    force_model : {'pair', 'external'}
        How the tools' force acts (:func:`~drillwave.analysis.aot.criterion.force_model_of`).
    amplitude : {'self_consistent', 'fixed'}
        Amplitude rule of the Coulomb equivalent.
    amplitude_floor_m : float
        Floor of the self-consistent amplitude [m].
    residual : tuple of float
        Final ``max |(|U| − X)/X|`` over the elements in contact, per frequency [-].
    amplitude_m : ndarray (n, k) or None
        The amplitude X the Coulomb damping was formed with, per frequency [m] (None without
        Coulomb damping).
    friction_relief_n : float
        Static friction removed, ``Σ (μ_s − μ_k) F_n`` over the freed elements in contact [N]
        (the first-order hookload / WOB gain while sliding).
    fixed_amplitude_m : float or None
        ``damping.axial_amplitude`` [m] (None without Coulomb damping).
    dynamic_share : ndarray (n,) or None
        Share of each element's length in dynamic friction [-]
        (:func:`~drillwave.analysis.aot.criterion.dynamic_share`); ``dynamic`` is
        ``share ≥ 1/2``.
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
    criterion: str = "stand"
    reference_length_m: float = 0.0
    friction_limit_n: np.ndarray | None = None
    quasi_static_reach_m: tuple = ()
    force_model: str = "external"
    amplitude: str = "fixed"
    amplitude_floor_m: float = 0.0
    residual: tuple = ()
    amplitude_m: np.ndarray | None = None
    friction_relief_n: float = 0.0
    fixed_amplitude_m: float | None = None
    dynamic_share: np.ndarray | None = None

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
            "dynamic_share": [] if self.dynamic_share is None else self.dynamic_share.tolist(),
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
            "criterion": self.criterion,
            "reference_length_m": float(self.reference_length_m),
            "quasi_static_reach_m": {
                "above": float(self.quasi_static_reach_m[0]),
                "below": float(self.quasi_static_reach_m[1]),
            }
            if self.quasi_static_reach_m
            else {},
            "friction_limit_n": []
            if self.friction_limit_n is None
            else self.friction_limit_n.tolist(),
            "force_model": self.force_model,
            "amplitude": self.amplitude,
            "amplitude_floor_m": float(self.amplitude_floor_m),
            "residual": [float(r) for r in self.residual],
            "coulomb_amplitude_m": [] if self.amplitude_m is None else self.amplitude_m.tolist(),
            "friction_relief_n": float(self.friction_relief_n),
        }

    def to_dataframe(self):
        """One row per node: ``md_m, inclination_deg, tvd_m, displacement_m, force_n,
        acceleration_m_s2`` and the element just below it (empty at the bit):
        ``element_md_m, element_force_n, normal_force_n, static_friction, dynamic``.

        Returns
        -------
        pandas.DataFrame
        """
        import pandas as pd

        def below(values, fill=np.nan):
            values = np.asarray(values)
            out = np.full(values.size + 1, fill, dtype=object if fill is None else float)
            out[:-1] = values
            return out

        return pd.DataFrame(
            {
                "md_m": self.md_m,
                "inclination_deg": self.inclination_deg,
                "tvd_m": self.tvd_m,
                "displacement_m": self.displacement_m,
                "force_n": self.force_n,
                "acceleration_m_s2": self.acceleration_m_s2,
                "element_md_m": below(self.element_md_m),
                "element_force_n": below(self.element_force_n),
                "normal_force_n": below(self.normal_force_n),
                "static_friction": below(self.static_friction),
                "dynamic": pd.array(list(np.asarray(self.dynamic).tolist()) + [None], "boolean"),
            }
        )

    def summary(self, units: str | None = None) -> str:
        """Dynamic fraction and the tools (``drillwave report``'s AOT response).

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of depths and forces; None for the case's.

        Returns
        -------
        str
        """
        from drillwave.analysis.aot.summary import assumption_lines
        from drillwave.results import heading
        from drillwave.units import display_units, from_si

        shown = display_units(self.display_units(units))
        length, f = shown["length"], shown["force"]
        lines = [
            heading(
                self,
                f"AOT response at bit depth {from_si(self.bit_depth_m, 'length', length):.1f} "
                f"{length}: {100 * self.dynamic_fraction:.1f} % of the string in wall contact "
                f"in dynamic friction ({100 * self.dynamic_fraction_of_string:.1f} % of the "
                "whole string)",
            )
        ]
        for name, force, freq, md in zip(
            self.aot_names, self.aot_force_n, self.aot_frequency_hz, self.aot_md_m, strict=True
        ):
            lines.append(
                f"  {name}: {from_si(force, 'force', f):.3g} {f} at {freq:g} Hz, MD "
                f"{from_si(md, 'length', length):.1f} {length}"
            )
        small = "mm" if self.display_units(units) == "si" else "in"
        lines.append(
            f"  static friction removed {from_si(self.friction_relief_n, 'force', f):.3g} {f} "
            "(≈ the WOB gain at the same slack-off); displacement amplitude at the tool "
            f"{from_si(float(self.displacement_m[self.aot_nodes[0]]), 'length', small):.3g} "
            f"{small}, at the bit {from_si(float(self.displacement_m[-1]), 'length', small):.3g} "
            f"{small}"
        )
        lines.extend(
            assumption_lines(
                units=self.display_units(units),
                criterion=self.criterion,
                reference_length_m=self.reference_length_m,
                force_model=self.force_model,
                amplitude=self.amplitude,
                amplitude_floor_m=self.amplitude_floor_m,
                fixed_amplitude_m=self.fixed_amplitude_m,
                iterations=np.asarray(self.iterations, dtype=int),
                residual=np.asarray(self.residual or (0.0,), dtype=float),
                tolerance=AOT_TOLERANCE,
            )
        )
        if self.quasi_static_reach_m:
            above, below = (from_si(x, "length", length) for x in self.quasi_static_reach_m)
            lines.append(
                f"  quasi-static check: the first tool's force drags {above:.0f} {length} above "
                f"and {below:.0f} {length} below it against static friction (rigid string)"
            )
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """Five panels against MD and a 3-D well-path inset (Shor 2016 Fig. 4.3 / 4.21;
        :func:`drillwave.plot.aot.plot_aot_response`).

        Displacement amplitude; force amplitude with the static-friction limit ``μ_s F_n``
        (elements in dynamic friction shaded); OD/ID; normal force per element; inclination.

        Parameters
        ----------
        ax : sequence of five matplotlib.axes.Axes, optional
            Where to draw (no inset then); a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Display units (MD in m or ft, displacement and diameters in mm or in, forces in kN
            or klbf); None for the case's (:attr:`case_units`). The data stay SI.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.aot import plot_aot_response

        units = self.display_units(units)
        return plot_aot_response(self, ax=ax, units=units)


def aot_response(
    case,
    *,
    bit_depth_m: float | None = None,
    criterion: str | None = None,
    reference_length_m: float | None = None,
    amplitude: str | None = None,
    force_model: str | None = None,
) -> AotResponse:
    """The axial response of the string to all AOTs of ``case`` (Shor 2016 §4.4.3–4.5).

    Parameters
    ----------
    case : Case or drillwave.model.StringModel
        With at least one ``aot`` component and a ``friction`` section; or its axial model.
    bit_depth_m : float, optional
        Bit depth [m]; default the case's operating point.
    criterion : {'stand', 'element'}, optional
        Static-friction criterion (:func:`~drillwave.analysis.aot.criterion.friction_limit_n`);
        default the case's ``aot.criterion`` (``stand``).
    reference_length_m : float, optional
        Reference length of the ``stand`` criterion [m]; default the case's
        ``aot.reference_length``, else one stand (three joints of the top drill pipe).
    amplitude : {'self_consistent', 'fixed'}, optional
        Amplitude of the Coulomb equivalent (Shor 2016 eq. 4.5): iterated to the computed
        amplitude per element (:mod:`drillwave.analysis.coulomb`, from 1 mm, to 1 %) or the
        case's ``damping.axial_amplitude``; default the case's ``aot.amplitude``
        (``self_consistent``). Each tool frequency is iterated with its own tools.
    force_model : {'pair', 'external'}, optional
        ``pair``: −F at the tool's node and +F at the node below its shock sub (the pump-open
        force on both ends of the shock sub); ``external``: +F at the tool's node (eq. 4.6).
        Default the case's ``aot.force_model``, else ``pair`` when a shock sub sits directly
        below every tool (:func:`~drillwave.analysis.aot.criterion.force_model_of`).

    Returns
    -------
    AotResponse

    Raises
    ------
    InputError
        No AOT in the string; no friction section; a bit depth the string cannot reach; an AOT
        force or frequency that is not > 0; ``force_model='pair'`` for a tool without a shock
        sub below it.
    """
    model = as_model(case, bit_depth_m=bit_depth_m, motion="axial")
    case = model.case
    case_tools(case)  # a case without AOTs is refused before any work
    rule, reference = criterion_of(case, criterion, reference_length_m)
    rule_of_amplitude = amplitude_rule_of(case, amplitude)
    tools = model.aots
    forces = force_model_of(case, tools, force_model)
    floor = case.aot.amplitude_floor
    grid = model.grid
    wall = model.wall
    normal, mu_s = wall.normal_force_n, wall.static
    top, bit = model.top, model.bit
    nodes = [t.node for t in tools]
    freqs = sorted({t.frequency_hz for t in tools})
    n = grid.n_elements
    disp = np.zeros((n + 1, len(freqs)), dtype=complex)
    force = np.zeros((n + 1, len(freqs)), dtype=complex)
    el_force = np.zeros((n, len(freqs)))
    ends = np.zeros((2, n))  # |F| at the top and the bottom of each element, summed
    x_used = np.zeros((n, len(freqs)))
    iterations, residuals = [], []
    for k, f in enumerate(freqs):
        sources = [s for t in tools if t.frequency_hz == f for s in tool_sources(t, grid, forces)]
        if rule_of_amplitude == "self_consistent":
            with serial_sweeps(1):
                found = self_consistent_response(
                    model,
                    [f],
                    sources,
                    tol=AOT_TOLERANCE,
                    amplitude_floor_m=floor,
                    initial_amplitude_m=DEFAULT_START_AMPLITUDE_M,
                    max_iterations=coulomb_module.DEFAULT_MAX_ITERATIONS,
                )
            resp, its, res = found.response, found.iterations, found.residual
            x_used[:, k] = found.amplitude_m[:, 0]
        else:
            damping = model.damping_per_length([f])
            resp = solve(
                grid,
                [f],
                motion="axial",
                top=top,
                bit=bit,
                sources=sources,
                damping_per_length=damping,
            )
            its, res = 1, 0.0
            x_used[:, k] = model.damping.displacement_amplitude_m
        iterations.append(its)
        residuals.append(res)
        disp[:, k] = resp.displacement[:, 0]
        force[:, k] = resp.force[:, 0]
        el_force[:, k] = element_force_amplitude(resp.force, resp.force_above)[:, 0]
        ends += np.abs([resp.force[:-1, 0], resp.force_above[1:, 0]])
    omega = 2 * np.pi * np.asarray(freqs)
    disp_amp = np.abs(disp).sum(axis=1)
    force_amp = np.abs(force).sum(axis=1)
    element_amp = el_force.sum(axis=1)
    limit = friction_limit_n(
        normal, grid.length_m, mu_s, criterion=rule, reference_length_m=reference
    )
    share = dynamic_share(ends[0], ends[1], limit, criterion=rule)
    dyn = share >= 0.5  # for |F| linear along the element: its mean reaches the limit
    coulomb = model.damping.coulomb
    result = AotResponse(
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
        dynamic_fraction=float(dynamic_fraction(share, grid.length_m, normal)),
        dynamic_fraction_of_string=float(dynamic_fraction(share, grid.length_m)),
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
        operating_mode=wall.mode,
        self_consistent=rule_of_amplitude == "self_consistent" and coulomb,
        iterations=tuple(iterations),
        converged=all(r <= AOT_TOLERANCE for r in residuals),
        criterion=rule,
        reference_length_m=reference,
        friction_limit_n=limit,
        quasi_static_reach_m=quasi_static_reach(
            normal, mu_s, grid.length_m, nodes[0], tools[0].force_n
        ),
        force_model=forces,
        amplitude=rule_of_amplitude,
        amplitude_floor_m=floor,
        residual=tuple(float(r) for r in residuals),
        amplitude_m=x_used if coulomb else None,
        friction_relief_n=float(np.sum(share * (mu_s - wall.kinetic) * normal)),
        dynamic_share=share,
        fixed_amplitude_m=model.damping.displacement_amplitude_m if coulomb else None,
        case_units=case.units,
        case_label=case.name,
    )
    return result.with_warnings(not_converged_warning(np.asarray(residuals)))
