"""Stick-slip map: the stick-slip index and the stuck fraction over a grid of surface speeds and
weights on bit, one time-domain run per point (:func:`drillwave.analysis.simulate.simulate`).

The classic chart of torsional stability: stick-slip grows with WOB (the bit law scales with it)
and fades with RPM (above the law's velocity-weakening range). Each point is an independent run
from rest with the same controller, set point and duration; the runs are spread over the
machine's cores by threads (the compiled kernel releases the interpreter lock).
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from drillwave.analysis.metrics import RPM
from drillwave.errors import InputError, number_argument, whole_number_argument
from drillwave.results import Result, heading, long_frame

SEVERE_INDEX = 0.5
"""Stick-slip index above which a point counts as severe stick-slip [-] (a common rig
threshold: the bit speed swings by more than half its mean either way)."""

MAX_POINTS = 2500
"""Most grid points one map runs."""


def _values(values, name: str, minimum: float) -> np.ndarray:
    try:
        array = np.atleast_1d(np.asarray(values, dtype=float))
    except (TypeError, ValueError):
        raise InputError(f"{name} must be numbers, got {values!r}", parameter=name) from None
    if array.ndim != 1 or array.size == 0:
        raise InputError(f"{name} must be a non-empty list of numbers", parameter=name)
    if not np.all(np.isfinite(array)) or np.any(array < minimum):
        raise InputError(f"{name} must be finite and >= {minimum:g}", parameter=name)
    if np.any(np.diff(array) <= 0):
        raise InputError(f"{name} must increase", parameter=name)
    return array


@dataclass(frozen=True, eq=False)
class StickSlipMapResult(Result):
    """Stick-slip metrics over surface speed × WOB.

    Attributes
    ----------
    case_name : str
        The case.
    controller : str
        The controller of every run.
    rpm_rad_s : numpy.ndarray, shape (R,)
        Surface speeds (set-point targets) [rad/s].
    wob_n : numpy.ndarray, shape (W,)
        Weights on bit [N].
    stick_slip_index : numpy.ndarray, shape (W, R)
        ``(max − min)/(2 mean)`` of the bit speed over each run's window [-] (inf where the bit
        does not turn on average).
    stuck_fraction : numpy.ndarray, shape (W, R)
        Share of samples with the bit below 1 rpm [-].
    dominant_frequency_hz : numpy.ndarray, shape (W, R)
        Strongest line of the bit speed [Hz] (NaN-free: 0 where the speed is constant).
    stable : numpy.ndarray of bool, shape (W, R)
        False where a run blew up.
    duration_s : float
        Length of each run [s].
    """

    case_name: str
    controller: str
    rpm_rad_s: np.ndarray
    wob_n: np.ndarray
    stick_slip_index: np.ndarray
    stuck_fraction: np.ndarray
    dominant_frequency_hz: np.ndarray
    stable: np.ndarray
    duration_s: float

    def to_json(self) -> dict:
        """The grid and the metrics (rows per WOB; inf index as None)."""
        index = np.where(np.isfinite(self.stick_slip_index), self.stick_slip_index, np.nan)
        return {
            "case": self.case_name,
            "controller": self.controller,
            "rpm": (self.rpm_rad_s / RPM).tolist(),
            "wob_n": self.wob_n.tolist(),
            "stick_slip_index": [[None if np.isnan(v) else float(v) for v in row] for row in index],
            "stuck_fraction": self.stuck_fraction.tolist(),
            "dominant_frequency_hz": self.dominant_frequency_hz.tolist(),
            "stable": self.stable.tolist(),
            "duration_s": float(self.duration_s),
        }

    def to_dataframe(self):
        """One row per WOB × RPM point."""
        return long_frame(
            {"wob_n": self.wob_n, "rpm": self.rpm_rad_s / RPM},
            {
                "stick_slip_index": self.stick_slip_index,
                "stuck_fraction": self.stuck_fraction,
                "dominant_frequency_hz": self.dominant_frequency_hz,
                "stable": self.stable,
            },
        )

    def safe_rpm(self) -> list[tuple[float, float | None]]:
        """Per WOB, the lowest surface speed from which every faster point of the grid stays
        below :data:`SEVERE_INDEX` [rad/s], or None when none does."""
        out = []
        for w, row, stable in zip(self.wob_n, self.stick_slip_index, self.stable, strict=True):
            ok = (row < SEVERE_INDEX) & stable  # a run that blew up is not mild
            start = None
            for k in range(row.size - 1, -1, -1):
                if not ok[k]:
                    break
                start = float(self.rpm_rad_s[k])
            out.append((float(w), start))
        return out

    def summary(self, units: str | None = None) -> str:
        """Per WOB, the stick-slip index along RPM and the speed above which it stays mild.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of the WOB; None for the case's.
        """
        from drillwave.units import DEFAULT_UNITS, from_si

        units = self.display_units(units)
        unit = DEFAULT_UNITS[units]["wob"]
        lines = [
            heading(
                self,
                f"stick-slip map, controller {self.controller}, {self.duration_s:g} s runs "
                f"(index > {SEVERE_INDEX:g} is severe)",
            ),
            "  WOB \\ rpm   " + " ".join(f"{r / RPM:7.0f}" for r in self.rpm_rad_s),
        ]
        for w, row in zip(self.wob_n, self.stick_slip_index, strict=True):
            cells = " ".join(f"{v:7.2f}" if np.isfinite(v) else "    inf" for v in row)
            lines.append(f"  {from_si(w, 'wob', unit):8.4g} {unit:3s} {cells}")
        for w, start in self.safe_rpm():
            where = f"{from_si(w, 'wob', unit):.4g} {unit}"
            if start is None:
                lines.append(f"  at {where}: severe stick-slip up to the fastest speed mapped")
            else:
                lines.append(f"  at {where}: mild from {start / RPM:.0f} rpm up")
        if not np.all(self.stable):
            lines.append(f"  {int(np.count_nonzero(~self.stable))} runs became unstable")
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """The index over RPM × WOB, with the severe threshold as a contour.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Unit system of the WOB axis; None for the case's.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.axes import figure_and_axes
        from drillwave.units import DEFAULT_UNITS, from_si

        units = self.display_units(units)
        unit = DEFAULT_UNITS[units]["wob"]
        fig, ax = figure_and_axes(ax, figsize=(7, 5), constrained_layout=True)
        rpm = self.rpm_rad_s / RPM
        wob = np.asarray(from_si(self.wob_n, "wob", unit), dtype=float)
        index = np.where(np.isfinite(self.stick_slip_index), self.stick_slip_index, 5.0)
        mesh = ax.pcolormesh(rpm, wob, np.minimum(index, 5.0), shading="nearest", cmap="magma_r")
        fig.colorbar(mesh, ax=ax, label="stick-slip index [-]")
        if rpm.size > 1 and wob.size > 1:
            ax.contour(rpm, wob, index, levels=[SEVERE_INDEX], colors="w", linewidths=1.2)
        ax.set_xlabel("surface speed [rpm]")
        ax.set_ylabel(f"WOB [{unit}]")
        ax.set_title(f"{self.case_title}: stick-slip map, controller {self.controller}")
        return fig


def stick_slip_map(
    case,
    rpm_values_rad_s,
    wob_values_n,
    controller: str | None = None,
    duration_s: float = 60.0,
    window_s: tuple[float, float] | None = None,
    cell_length_m: float | None = None,
    workers: int | None = None,
) -> StickSlipMapResult:
    """Simulate every RPM × WOB point of a grid with the bit on bottom and map the metrics.

    Parameters
    ----------
    case : drillwave.case.Case, str or Path
        The case; needs ``bit_rock`` (the law scales with WOB: ``bit_rock.reference_wob``, or
        the case's own WOB).
    rpm_values_rad_s : array_like
        Surface speeds [rad/s], increasing, > 0.
    wob_values_n : array_like
        Weights on bit [N], increasing, > 0.
    controller : str, optional
        A ``controllers`` entry; default the case's first.
    duration_s : float
        Length of each run [s] (default 60).
    window_s : tuple of float, optional
        Window of the metrics [s]; default the last quarter of each run.
    cell_length_m : float, optional
        Cell length of the wave solver [m].
    workers : int, optional
        Threads running the points; default the machine's cores.

    Returns
    -------
    StickSlipMapResult
    """
    from drillwave.analysis.simulate import _check_steps, _run, _setup
    from drillwave.case import as_case
    from drillwave.model import build_model
    from drillwave.time.characteristics import first_mode_hz

    case = as_case(case)
    rpms = _values(rpm_values_rad_s, "rpm_values_rad_s", 1e-9)
    wobs = _values(wob_values_n, "wob_values_n", 1e-9)
    if rpms.size * wobs.size > MAX_POINTS:
        raise InputError(
            f"{rpms.size} × {wobs.size} points; at most {MAX_POINTS} per map",
            parameter="rpm_values_rad_s",
        )
    count = (os.cpu_count() or 1) if workers is None else workers
    count = whole_number_argument(count, "workers", minimum=1)
    rock = case.bit_rock
    if rock is not None and rock.reference_wob is None and not case.operation.wob > 0:
        raise InputError(
            f"case '{case.name}' gives the bit law no WOB to scale from: set "
            "bit_rock.reference_wob (or operation.wob) so the map's WOB axis changes the bit",
            parameter="wob_values_n",
        )
    duration = number_argument(duration_s, "duration_s", above=0.0)
    # The damping frequency depends on the string only; the line and the chain on the WOB
    # (torque and drag, the bit law): built once per WOB, on this thread (Python work).
    damping_hz = first_mode_hz(build_model(case, motion="torsional"))
    setups = [_setup(case, controller, "on", w, cell_length_m, damping_hz, duration) for w in wobs]
    _check_steps(duration, setups[0].chain_dt_s)
    points = [(i, j) for i in range(wobs.size) for j in range(rpms.size)]

    def one(point):
        i, j = point
        return point, _run(setups[i], rpms[j], duration, None, (), window_s, 200.0)

    # The first run compiles the kernel (and checks the window) before the pool starts.
    runs = [one(points[0])]
    shape = (wobs.size, rpms.size)
    index, stuck, freq = np.zeros(shape), np.zeros(shape), np.zeros(shape)
    stable = np.ones(shape, dtype=bool)
    warnings: list[str] = []

    def store(point, run):
        m = run.metrics
        index[point] = m.stick_slip_index
        stuck[point] = m.stuck_fraction
        freq[point] = m.dominant_frequency_hz or 0.0
        stable[point] = run.stable

    with ThreadPoolExecutor(max_workers=count) as pool:
        runs.extend(pool.map(one, points[1:]))
    for point, run in runs:
        store(point, run)
        warnings.extend(w for w in run.warnings if w not in warnings)
    return StickSlipMapResult(
        case_name=case.name,
        controller=setups[0].name,
        rpm_rad_s=rpms,
        wob_n=wobs,
        stick_slip_index=index,
        stuck_fraction=stuck,
        dominant_frequency_hz=freq,
        stable=stable,
        duration_s=float(duration),
        case_units=case.units,
        case_label=case.name,
        warnings=tuple(warnings[:10]),
    )
