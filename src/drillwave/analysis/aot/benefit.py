"""What an AOT buys while sliding: hookload and WOB with and without the tool (Shor 2016 §4.9)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drillwave.analysis.aot.response import AotResponse, aot_response
from drillwave.case import Case
from drillwave.errors import InputError
from drillwave.model import as_model
from drillwave.results import Result
from drillwave.string.grid import GRAVITY, Grid


@dataclass(frozen=True, eq=False)
class AotBenefit(Result):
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
    friction_relief_n : float
        Static friction removed, ``Σ (μ_s − μ_k) F_n`` over the freed elements [N]: the
        first-order estimate of ``hookload_with − hookload_without`` (exact in a straight
        hole, where the normal force does not depend on the tension).
    response : AotResponse or None
        The response the freed elements come from (its assumptions are the benefit's).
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
    friction_relief_n: float = 0.0
    response: AotResponse | None = None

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
            "friction_relief_n": float(self.friction_relief_n),
            "force_model": None if self.response is None else self.response.force_model,
            "amplitude": None if self.response is None else self.response.amplitude,
            "converged": None if self.response is None else bool(self.response.converged),
        }

    def to_dataframe(self):
        """Two rows, ``without_aot`` and ``with_aot`` (column ``aot``): ``hookload_n, wob_n``,
        and the shared ``bit_depth_m, free_weight_n, wob_case_n, slack_off_n,
        dynamic_fraction``.

        Returns
        -------
        pandas.DataFrame
        """
        import pandas as pd

        return pd.DataFrame(
            {
                "aot": ["without_aot", "with_aot"],
                "hookload_n": [self.hookload_without_n, self.hookload_with_n],
                "wob_n": [self.wob_without_n, self.wob_with_n],
                "bit_depth_m": self.bit_depth_m,
                "free_weight_n": self.free_weight_n,
                "wob_case_n": self.wob_case_n,
                "slack_off_n": self.slack_off_n,
                "dynamic_fraction": self.dynamic_fraction,
            }
        )

    def summary(self, units: str | None = None) -> str:
        """Sliding hookload and WOB transferred, without and with the tool.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of depths and forces; None for the case's.

        Returns
        -------
        str
        """
        from drillwave.results import heading
        from drillwave.units import display_units, from_si

        shown = display_units(self.display_units(units))
        length, f = shown["length"], shown["force"]

        def force(x):
            return f"{from_si(x, 'force', f):.2f} {f}"

        lines = [
            heading(
                self,
                f"sliding at bit depth {from_si(self.bit_depth_m, 'length', length):.1f} "
                f"{length}, dynamic fraction {self.dynamic_fraction:.2f}",
            ),
            f"  hookload for WOB {force(self.wob_case_n)}: {force(self.hookload_without_n)}"
            f" without the AOT, {force(self.hookload_with_n)} with it (gain "
            f"{force(self.hookload_with_n - self.hookload_without_n)})",
            f"  WOB for a slack-off of {force(self.slack_off_n)}: "
            f"{force(self.wob_without_n)} without the AOT, {force(self.wob_with_n)} with it (gain "
            f"{force(self.wob_with_n - self.wob_without_n)})",
            f"  static friction removed over the freed string: {force(self.friction_relief_n)}",
        ]
        if self.response is not None:
            from drillwave.analysis.aot.summary import assumption_lines
            from drillwave.analysis.coulomb import AOT_TOLERANCE

            r = self.response
            lines.extend(
                assumption_lines(
                    units=self.display_units(units),
                    criterion=r.criterion,
                    reference_length_m=r.reference_length_m,
                    force_model=r.force_model,
                    amplitude=r.amplitude,
                    amplitude_floor_m=r.amplitude_floor_m,
                    fixed_amplitude_m=r.fixed_amplitude_m,
                    iterations=np.asarray(r.iterations, dtype=int),
                    residual=np.asarray(r.residual or (0.0,), dtype=float),
                    tolerance=AOT_TOLERANCE,
                )
            )
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """Bars of WOB at the bit and surface hookload, without and with the tool
        (:func:`drillwave.plot.aot.plot_aot_benefit`).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Display unit of the forces (kN or klbf); None for the case's (:attr:`case_units`).
            The data stay SI.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.aot import plot_aot_benefit

        units = self.display_units(units)
        return plot_aot_benefit(self, ax=ax, units=units)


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
            "the hookload asked for is above the sliding hookload at zero WOB",
            parameter="hookload_n",
        )
    if at_zero == 0:
        return 0.0
    hi = max(1.0, hookload_n, at_zero)
    while residual(hi) > 0:
        hi *= 2.0
        if hi > 1e12:
            raise InputError("no WOB gives the hookload asked for", parameter="hookload_n")
    return float(brentq(residual, 0.0, hi, xtol=1e-6, rtol=1e-12))


def aot_benefit(
    case,
    *,
    bit_depth_m: float | None = None,
    response: AotResponse | None = None,
    criterion: str | None = None,
    reference_length_m: float | None = None,
    amplitude: str | None = None,
    force_model: str | None = None,
) -> AotBenefit:
    """WOB transfer and hookload while sliding, with and without the AOT.

    Sliding soft-string torque and drag (:func:`~drillwave.mechanics.torque_drag.soft_string`,
    which takes a per-element friction array) with the freed part of each element
    (``AotResponse.dynamic_share``) at the kinetic factor (``friction.cased`` / ``open_hole``)
    and the rest at the static factor (``friction.static_cased`` / ``static_open_hole``,
    default the kinetic one): ``μ = μ_s − (μ_s − μ_k) s``; without the tool every element is
    at the static factor. Reported: the hookload for the case's WOB
    (``operation.wob``) with and without the tool, and the WOB transferred for the case's
    surface slack-off (the slack-off from the free off-bottom weight that gives the case's WOB
    without the tool).

    Parameters
    ----------
    case : Case or drillwave.model.StringModel
        The case, or its axial model at the depth of interest.
    bit_depth_m : float, optional
        [m]; default the case's (or the model's).
    response : AotResponse, optional
        A response already computed for the same case and depth (saves the solve).
    criterion, reference_length_m, amplitude, force_model : optional
        The static-friction criterion, the Coulomb amplitude rule and the force model of the
        response (:func:`aot_response`) when it is computed here.

    Returns
    -------
    AotBenefit
    """
    from drillwave.mechanics.torque_drag import soft_string

    model = as_model(case, bit_depth_m=bit_depth_m, motion="axial")
    case = model.case
    response = response or aot_response(
        model,
        criterion=criterion,
        reference_length_m=reference_length_m,
        amplitude=amplitude,
        force_model=force_model,
    )
    if abs(response.bit_depth_m - model.bit_depth_m) > 1e-9 * max(1.0, model.bit_depth_m):
        raise InputError(
            f"the response is for bit depth {response.bit_depth_m:.2f} m, not "
            f"{model.bit_depth_m:.2f} m",
            parameter="response",
        )
    grid = model.grid
    mu_k, mu_s = model.wall.kinetic, model.wall.static
    share = (
        np.asarray(response.dynamic, dtype=float)
        if response.dynamic_share is None
        else np.asarray(response.dynamic_share, dtype=float)
    )
    with_tool = mu_s - (mu_s - mu_k) * share  # kinetic over the freed part of each element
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
        friction_relief_n=float(np.sum(share * (mu_s - mu_k) * model.wall.normal_force_n)),
        response=response,
        case_units=case.units,
        case_label=case.name,
    )
