"""The result of the impedance inversion (:func:`drillwave.imaging.inversion.invert_impedance`)
and the picking of its steps (:func:`find_steps`)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from drillwave.results import Result, heading, length_text

STEP_CELL_CHANGE = 0.02
"""Smallest change of ln Z across one interface that belongs to a step [-]."""

STEP_MIN_RATIO = 1.2
"""Smallest impedance ratio across a run of interfaces that :func:`find_steps` reports [-]."""


@dataclass(frozen=True, eq=False, kw_only=True)
class Inversion(Result):
    """An impedance map fitted to a record (Shor 2016 §6.4.3.1, Fig. 6.23 and 6.27).

    Attributes
    ----------
    distance_m : numpy.ndarray, shape (N,)
        Cell centres, one-way distance from the sensor [m].
    impedance_relative : numpy.ndarray, shape (N,)
        ``Z / Z_1`` of each cell [-] (the first cell is 1).
    cell_length_m : float
        [m].
    wave_speed_m_s : float
        The wave speed the travel times were turned into distance with [m/s].
    length_m : float
        The model's length, ``N × cell_length_m`` [m].
    length_known : bool
        Whether ``length_m`` was a prior (the model ends at the known string end).
    bottom : {'free', 'fixed'}
        The model's bottom end.
    regularisation : {'tv', 'tikhonov', 'none'}
        Penalty on the differences of ln Z.
    regularisation_weight : float
        ``λ`` used in the last window [-].
    windows_s : tuple of float
        Ends of the growing windows of the continuation in time, the last the record's [s].
    impedance_scale : float
        ``Z_1`` [N·m·s/rad]: fitted, or the one given.
    impedance_scale_fitted : bool
        Whether ``impedance_scale`` was fitted.
    torque_offset_nm : float
        The fitted constant torque the lossless model cannot make (steady friction) [N·m].
    decay_rate_1_s : float
        Wave amplitude decay rate used or fitted [1/s].
    misfit_history_nm : numpy.ndarray
        The L2 misfit ``√Σ(y_i − ŷ_i)²`` (Shor 2016 eq. 6.24, sum restored) at the start and
        after every iteration [N·m].
    misfit_nm : float
        The final L2 misfit [N·m].
    relative_misfit : float
        ``Σ(y − ŷ)² / Σ(y − ȳ)²`` at the end [-] (0: a perfect fit, 1: nothing explained).
    n_iterations, n_evaluations : int
        L-BFGS-B iterations and objective evaluations.
    converged : bool
        Whether the optimiser met its tolerance (not its iteration limit).
    message : str
        The optimiser's own word.
    steps_m : numpy.ndarray
        Impedance steps found, one-way distance from the sensor [m]
        (:func:`~drillwave.imaging.inversion.find_steps`).
    step_ratios : numpy.ndarray
        ``Z`` below / above each step [-].
    resolution_m : float
        ``max(2 c Δt, cell_length_m)``: the smallest feature the record's sampling (Shor 2016
        eq. 6.8) and the grid can place [m]; the input's bandwidth may limit more
        (``c/(2B)``).
    time_s : numpy.ndarray
        The record's times [s].
    measured_output, modelled_output : numpy.ndarray
        Measured and modelled surface torque at them [N·m].
    source : str
        The record's source.
    """

    distance_m: np.ndarray
    impedance_relative: np.ndarray
    cell_length_m: float
    wave_speed_m_s: float
    length_m: float
    length_known: bool
    bottom: str
    regularisation: str
    regularisation_weight: float
    windows_s: tuple
    impedance_scale: float
    impedance_scale_fitted: bool
    torque_offset_nm: float
    decay_rate_1_s: float
    misfit_history_nm: np.ndarray
    misfit_nm: float
    relative_misfit: float
    n_iterations: int
    n_evaluations: int
    converged: bool
    message: str
    steps_m: np.ndarray
    step_ratios: np.ndarray
    resolution_m: float
    time_s: np.ndarray
    measured_output: np.ndarray
    modelled_output: np.ndarray
    source: str = ""

    def to_json(self) -> dict:
        """SI keys: the map (``distance_m``, ``impedance_relative``), the steps, the fit."""
        return {
            "method": "invert",
            "distance_m": self.distance_m.tolist(),
            "impedance_relative": self.impedance_relative.tolist(),
            "features_m": self.steps_m.tolist(),
            "step_impedance_ratio": self.step_ratios.tolist(),
            "cell_length_m": self.cell_length_m,
            "wave_speed_m_s": self.wave_speed_m_s,
            "length_m": self.length_m,
            "length_known": self.length_known,
            "bottom": self.bottom,
            "regularisation": self.regularisation,
            "regularisation_weight": self.regularisation_weight,
            "windows_s": list(self.windows_s),
            "impedance_scale_n_m_s_per_rad": self.impedance_scale,
            "impedance_scale_fitted": self.impedance_scale_fitted,
            "torque_offset_n_m": self.torque_offset_nm,
            "decay_rate_1_s": self.decay_rate_1_s,
            "misfit_history_n_m": self.misfit_history_nm.tolist(),
            "misfit_n_m": self.misfit_nm,
            "relative_misfit": self.relative_misfit,
            "n_iterations": self.n_iterations,
            "n_evaluations": self.n_evaluations,
            "converged": self.converged,
            "message": self.message,
            "resolution_m": self.resolution_m,
            "source": self.source,
        }

    def to_dataframe(self):
        """One row per cell: ``distance_m``, ``impedance_relative``, ``impedance_n_m_s_per_rad``."""
        import pandas as pd

        return pd.DataFrame(
            {
                "distance_m": self.distance_m,
                "impedance_relative": self.impedance_relative,
                "impedance_n_m_s_per_rad": self.impedance_relative * self.impedance_scale,
            }
        )

    def summary(self, units: str | None = None) -> str:
        """The model, the fit and the steps found.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of the lengths; None for the case's.
        """
        u = self.display_units(units)
        n = self.distance_m.size
        known = "known" if self.length_known else "assumed"
        lines = [
            heading(
                self,
                f"impedance inversion: {n} cells of {length_text(self.cell_length_m, u)} to "
                f"{length_text(self.length_m, u)} ({known} length, {self.bottom} bottom), "
                f"c = {self.wave_speed_m_s:.6g} m/s",
            ),
            f"  fit: L2 misfit {self.misfit_history_nm[0]:.4g} -> {self.misfit_nm:.4g} N·m "
            f"(relative {self.relative_misfit:.3g}) in {self.n_iterations} iterations, "
            f"{'converged' if self.converged else 'not converged'}; "
            f"{self.regularisation} weight {self.regularisation_weight:.3g}",
            f"  Z_1 = {self.impedance_scale:.4g} N·m·s/rad"
            f" ({'fitted' if self.impedance_scale_fitted else 'given'}), torque offset "
            f"{self.torque_offset_nm:.4g} N·m, decay {self.decay_rate_1_s:.3g} 1/s",
        ]
        if self.steps_m.size:
            found = ", ".join(
                f"{length_text(round(float(x), 1), u)} (x{r:.3g})"
                for x, r in zip(self.steps_m, self.step_ratios, strict=True)
            )
            lines.append(f"  steps (± {length_text(round(self.resolution_m / 2, 1), u)}): {found}")
        else:
            lines.append("  no impedance step found")
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """Measured and modelled torque (top) and the impedance map (bottom), as Shor (2016)
        Fig. 6.23 and 6.27.

        Parameters
        ----------
        ax : sequence of two matplotlib.axes.Axes, optional
            Where to draw; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Unit system of the distance axis; None for the case's.

        Returns
        -------
        matplotlib.figure.Figure
        """
        import matplotlib.pyplot as plt

        from drillwave.units import from_si

        u = self.display_units(units)
        unit = "ft" if u == "oilfield" else "m"
        if ax is None:
            fig, ax = plt.subplots(2, 1, figsize=(8, 6), constrained_layout=True)
        top, bottom = ax
        fig = top.figure
        top.plot(self.time_s, self.measured_output, color="tab:blue", lw=0.8, label="measured")
        top.plot(self.time_s, self.modelled_output, color="tab:red", lw=0.8, label="model")
        top.set_xlabel("time [s]")
        top.set_ylabel("surface torque [N·m]")
        top.legend(loc="upper right")
        x = np.asarray(from_si(self.distance_m, "length", unit), dtype=float)
        bottom.step(x, self.impedance_relative, where="mid", color="k")
        for step in self.steps_m:
            bottom.axvline(float(from_si(step, "length", unit)), color="tab:orange", ls="--")
        bottom.set_xlabel(f"distance from the sensor (one way) [{unit}]")
        bottom.set_ylabel("Z / Z_1")
        return fig


def find_steps(interface_m, log_impedance) -> tuple[np.ndarray, np.ndarray]:
    """Steps of an impedance map: the runs of interfaces where ln Z changes by more than
    :data:`STEP_CELL_CHANGE` per cell in one direction, kept when their total change is at
    least ln :data:`STEP_MIN_RATIO`, each at the change-weighted mean of its interfaces.

    Parameters
    ----------
    interface_m : array_like, shape (N − 1,)
        Distances of the interfaces between cells from the sensor [m].
    log_impedance : array_like, shape (N,)
        ``ln(Z/Z_1)`` of the cells [-].

    Returns
    -------
    steps_m : numpy.ndarray
        Each step's change-weighted mean interface distance [m], sorted by distance.
    ratios : numpy.ndarray
        ``Z`` below / ``Z`` above each step [-] (exp of its summed change).
    """
    x = np.asarray(interface_m, dtype=float)
    d = np.diff(np.asarray(log_impedance, dtype=float))
    sign = np.where(d > STEP_CELL_CHANGE, 1, np.where(d < -STEP_CELL_CHANGE, -1, 0))
    steps, ratios = [], []
    k = 0
    while k < d.size:
        if sign[k] == 0:
            k += 1
            continue
        end = k
        while end + 1 < d.size and sign[end + 1] == sign[k]:
            end += 1
        total = float(np.sum(d[k : end + 1]))
        if abs(total) >= math.log(STEP_MIN_RATIO):
            steps.append(float(np.sum(x[k : end + 1] * d[k : end + 1]) / total))
            ratios.append(math.exp(total))
        k = end + 1
    return np.asarray(steps), np.asarray(ratios)


__all__ = ["STEP_CELL_CHANGE", "STEP_MIN_RATIO", "Inversion", "find_steps"]
