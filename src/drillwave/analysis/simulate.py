"""Time-domain torsional simulation of a case with its top drive, controller and bit.

:func:`simulate` runs the compiled wave solver (:mod:`drillwave.time.characteristics`) on the
case's string model — the same model the frequency-domain analyses use — with the top of the
string driven by the top drive and the named controller of the case's ``controllers`` section
(:mod:`drillwave.control`), or prescribed exactly (a controller of kind ``speed``), and the bit
free (off bottom) or on the rock's Stribeck law with its stick phase (Shor 2016 §5.3,
eq. 5.17). :func:`compare_controllers` runs several controllers over the same set point and
tabulates the stick-slip metrics of :mod:`drillwave.analysis.metrics` (the comparison of Shor
2016 §5.6.5).

Conventions: rotation and torque are positive in the drilling direction; the string is at rest
at t = 0; ``surface`` is the top of the string (the quill side of any gear),
``surface_torque`` the pipe torque there, ``vfd_torque`` the motor torque after the VFD and the
limiter (quill side), ``bit_torque`` the rock's reaction on the bit. Samples are at least 100
per second.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from drillwave.analysis.metrics import RPM, StickSlipMetrics
from drillwave.errors import InputError
from drillwave.results import Result, heading, length_text


@dataclass(frozen=True)
class ProbeSeries:
    """Speed and torque at one measured depth of the string.

    Attributes
    ----------
    md_m : float
        Measured depth of the node the probe reads [m].
    speed_rad_s : numpy.ndarray
        Rotary speed there [rad/s].
    torque_nm : numpy.ndarray
        Pipe torque there [N·m].
    """

    md_m: float
    speed_rad_s: np.ndarray
    torque_nm: np.ndarray

    def to_json(self) -> dict:
        """``{"md_m", "rpm", "torque_nm"}``."""
        return {
            "md_m": float(self.md_m),
            "rpm": (self.speed_rad_s / RPM).tolist(),
            "torque_nm": self.torque_nm.tolist(),
        }


_SERIES = (
    ("time_s", "time_s", 1.0),
    ("setpoint_rpm", "setpoint_rad_s", RPM),
    ("surface_rpm", "surface_rad_s", RPM),
    ("bit_rpm", "bit_rad_s", RPM),
    ("surface_torque_nm", "surface_torque_nm", 1.0),
    ("vfd_torque_nm", "vfd_torque_nm", 1.0),
    ("bit_torque_nm", "bit_torque_nm", 1.0),
)
"""JSON key, attribute and divisor of each time series."""


@dataclass(frozen=True, eq=False)
class SimulationResult(Result):
    """One simulated run (SI arrays, time on the last axis).

    Attributes
    ----------
    case_name : str
        The case.
    controller : str
        Name of the case's controller that drove the top.
    controller_kind : str
        Its kind (``speed``, ``pi``, ``pi2``, ``impedance_matching`` ...).
    bit_on_bottom : bool
        Whether the bit was on the rock's law (else a free end).
    bit_depth_m : float
        Bit depth [m].
    target_rad_s : float
        The set point's final speed [rad/s].
    wob_n : float
        Weight on bit the bit law was scaled to [N] (0 off bottom).
    time_s : numpy.ndarray
        Sample times [s].
    setpoint_rad_s, surface_rad_s, bit_rad_s : numpy.ndarray
        Set point, top-of-string and bit speeds [rad/s].
    surface_torque_nm : numpy.ndarray
        Pipe torque at the top [N·m].
    vfd_torque_nm : numpy.ndarray or None
        Motor torque after VFD and limiter, quill side [N·m]; None without a top drive.
    bit_torque_nm : numpy.ndarray
        The rock's reaction torque on the bit [N·m].
    probes : tuple of ProbeSeries
        Series at the requested measured depths.
    metrics : StickSlipMetrics
        Stick-slip metrics over the window.
    cell_length_m : float
        Cell length of the wave solver [m].
    time_step_s : float
        Wave step [s] (one cell's travel time).
    chain_step_s : float or None
        Step of the top-drive chain [s].
    stable : bool
        False when the run blew up and was stopped (the arrays end there).
    """

    case_name: str
    controller: str
    controller_kind: str
    bit_on_bottom: bool
    bit_depth_m: float
    target_rad_s: float
    wob_n: float
    time_s: np.ndarray
    setpoint_rad_s: np.ndarray
    surface_rad_s: np.ndarray
    bit_rad_s: np.ndarray
    surface_torque_nm: np.ndarray
    vfd_torque_nm: np.ndarray | None
    bit_torque_nm: np.ndarray
    probes: tuple[ProbeSeries, ...]
    metrics: StickSlipMetrics
    cell_length_m: float
    time_step_s: float
    chain_step_s: float | None = None
    stable: bool = True

    def title(self, units: str | None = None) -> str:
        """``case, controller, bit on/off bottom at depth, target rpm`` for figure titles.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system; None for the case's.
        """
        units = self.display_units(units)
        where = "on bottom" if self.bit_on_bottom else "off bottom"
        return (
            f"{self.case_title or self.case_name}: controller {self.controller} "
            f"({self.controller_kind}), bit {where} at {length_text(self.bit_depth_m, units)}, "
            f"{self.target_rad_s / RPM:.0f} rpm"
        )

    def to_json(self) -> dict:
        """The time series, probes, metrics and run parameters (SI, rpm for speeds)."""
        data = {"case": self.case_name, "controller": self.controller}
        data["controller_kind"] = self.controller_kind
        data["bit"] = "on" if self.bit_on_bottom else "off"
        data["bit_depth_m"] = float(self.bit_depth_m)
        data["target_rpm"] = float(self.target_rad_s / RPM)
        data["wob_n"] = float(self.wob_n)
        for key, attribute, scale in _SERIES:
            values = getattr(self, attribute)
            data[key] = None if values is None else (np.asarray(values) / scale).tolist()
        data["probes"] = [p.to_json() for p in self.probes]
        data["metrics"] = self.metrics.to_json()
        data["cell_length_m"] = float(self.cell_length_m)
        data["time_step_s"] = float(self.time_step_s)
        data["chain_step_s"] = None if self.chain_step_s is None else float(self.chain_step_s)
        data["stable"] = bool(self.stable)
        return data

    def columns(self) -> dict[str, np.ndarray]:
        """The time series as named columns (the CSV and DataFrame columns)."""
        out = {}
        for key, attribute, scale in _SERIES:
            values = getattr(self, attribute)
            if values is not None:
                out[key] = np.asarray(values) / scale
        for probe in self.probes:
            out[f"rpm_at_{probe.md_m:.1f}_m"] = probe.speed_rad_s / RPM
            out[f"torque_nm_at_{probe.md_m:.1f}_m"] = probe.torque_nm
        return out

    def to_dataframe(self):
        """One row per sample; columns as :meth:`columns`."""
        import pandas as pd

        return pd.DataFrame(self.columns())

    def to_csv(self, path) -> Path:
        """Write the time series to ``path`` (CSV, a header row of the column names).

        Parameters
        ----------
        path : str or os.PathLike
            File to write.

        Returns
        -------
        pathlib.Path
        """
        path = Path(path)
        columns = self.columns()
        try:
            with path.open("w", newline="") as stream:
                writer = csv.writer(stream)
                writer.writerow(list(columns))
                writer.writerows(np.column_stack(list(columns.values())).tolist())
        except OSError as exc:
            raise InputError(
                f"cannot write {path}: {exc.strerror or exc}", parameter="csv_path"
            ) from None
        return path

    def summary(self, units: str | None = None) -> str:
        """The run and its stick-slip metrics, in the case's units.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system; None for the case's.
        """
        from drillwave.units import display_units, from_si

        units = self.display_units(units)
        torque_unit = display_units(units)["torque"]
        m = self.metrics
        where = "on bottom" if self.bit_on_bottom else "off bottom (free end)"
        lines = [
            heading(
                self,
                f"{self.time_s[-1]:.4g} s simulated, controller {self.controller} "
                f"({self.controller_kind}), bit {where} at {length_text(self.bit_depth_m, units)}",
            ),
            f"  set point {self.target_rad_s / RPM:.1f} rpm; cells "
            f"{length_text(self.cell_length_m, units)}, wave step {self.time_step_s * 1e3:.3g} ms"
            + (
                ""
                if self.chain_step_s is None
                else f", control step {self.chain_step_s * 1e3:.3g} ms"
            ),
            f"  window {m.window_s[0]:.4g} to {m.window_s[1]:.4g} s:",
            f"    stick-slip index        {_number(m.stick_slip_index)}",
            f"    stuck fraction          {m.stuck_fraction:.3f}",
            f"    dominant frequency      {_number(m.dominant_frequency_hz, ' Hz')}",
            f"    decay time              {_number(m.decay_time_s, ' s', 'none (sustained)')}",
        ]
        if m.vfd_torque_rms_above_1hz_nm is not None:
            noise = from_si(m.vfd_torque_rms_above_1hz_nm, "torque", torque_unit)
            lines.append(f"    VFD torque RMS > 1 Hz   {noise:.4g} {torque_unit}")
        w = self.bit_rad_s[self._window()]
        lines.append(f"    bit speed               {w.min() / RPM:.1f} to {w.max() / RPM:.1f} rpm")
        if not self.stable:
            lines.append("  the run became unstable and was stopped early")
        return "\n".join(lines)

    def _window(self) -> np.ndarray:
        start, end = self.metrics.window_s
        return (self.time_s >= start - 1e-12) & (self.time_s <= end + 1e-12)

    def findings(self, units: str | None = None) -> list[str]:
        """The metrics lines, for a report's findings table.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system; None for the case's.
        """
        return [line.strip() for line in self.summary(units).splitlines()[2:] if line.strip()]

    def plot(self, ax=None, units: str | None = None):
        """Speeds above torques against time (:func:`drillwave.plot.simulate.plot_simulation`).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes for the speeds; a new two-panel figure when omitted.
        units : {'si', 'oilfield'}, optional
            Unit system of the torque axis; None for the case's.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.simulate import plot_simulation

        return plot_simulation(self, ax=ax, units=self.display_units(units))


def _number(value, unit: str = "", missing: str = "-") -> str:
    if value is None:
        return missing
    if not np.isfinite(value):
        return "inf (bit does not turn on average)"
    return f"{value:.4g}{unit}"


@dataclass(frozen=True, eq=False)
class ComparisonResult(Result):
    """Several controllers run over the same set point, with their metrics side by side.

    Attributes
    ----------
    case_name : str
        The case.
    runs : dict of str to SimulationResult
        One run per controller name, in the order asked.
    """

    case_name: str
    runs: dict

    def title(self, units: str | None = None) -> str:
        """The case, the bit and the set point of the runs, for the figure.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system; None for the case's.
        """
        first = next(iter(self.runs.values()))
        units = self.display_units(units)
        where = "on bottom" if first.bit_on_bottom else "off bottom"
        return (
            f"{self.case_title or self.case_name}: controllers compared, bit {where} at "
            f"{length_text(first.bit_depth_m, units)}, {first.target_rad_s / RPM:.0f} rpm, "
            f"{first.time_s[-1]:.0f} s"
        )

    def to_json(self) -> dict:
        """``{"case", "controllers": {name: metrics}, "runs": {name: run JSON}}``."""
        return {
            "case": self.case_name,
            "controllers": {name: run.metrics.to_json() for name, run in self.runs.items()},
            "runs": {name: run.to_json() for name, run in self.runs.items()},
        }

    def to_dataframe(self):
        """One row per controller with its metrics."""
        import pandas as pd

        rows = []
        for name, run in self.runs.items():
            row = {"controller": name, "controller_kind": run.controller_kind}
            row.update({k: v for k, v in run.metrics.to_json().items() if k != "window_s"})
            rows.append(row)
        return pd.DataFrame(rows)

    def summary(self, units: str | None = None) -> str:
        """A table of the metrics, one line per controller, torque noise in the case's units.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system; None for the case's.
        """
        from drillwave.units import display_units, from_si

        units = self.display_units(units)
        torque_unit = display_units(units)["torque"]
        first = next(iter(self.runs.values()))
        window = first.metrics.window_s
        lines = [
            heading(self, self.title(units).split(": ", 1)[-1]),
            f"  metrics over {window[0]:.4g} to {window[1]:.4g} s",
            f"  {'controller':18s} {'index':>7s} {'stuck':>6s} {'f_dom Hz':>9s} "
            f"{'bit rpm min-max':>16s} {'VFD RMS>1Hz ' + torque_unit:>20s}",
        ]
        for name, run in self.runs.items():
            m = run.metrics
            w = run.bit_rad_s[run._window()] / RPM
            noise = (
                "-"
                if m.vfd_torque_rms_above_1hz_nm is None
                else f"{from_si(m.vfd_torque_rms_above_1hz_nm, 'torque', torque_unit):.4g}"
            )
            freq = "-" if m.dominant_frequency_hz is None else f"{m.dominant_frequency_hz:.3f}"
            index = f"{m.stick_slip_index:.3f}" if np.isfinite(m.stick_slip_index) else "inf"
            lines.append(
                f"  {name:18s} {index:>7s} {m.stuck_fraction:6.3f} {freq:>9s} "
                f"{f'{w.min():.0f}-{w.max():.0f}':>16s} {noise:>20s}"
            )
        return "\n".join(lines)

    def findings(self, units: str | None = None) -> list[str]:
        """The table's lines, for a report's findings.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system; None for the case's.
        """
        return [line.strip() for line in self.summary(units).splitlines()[1:]]

    def plot(self, ax=None, units: str | None = None):
        """Bit speeds and the stick-slip index per controller
        (:func:`drillwave.plot.simulate.plot_comparison`).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes for the bit speeds; a new two-panel figure when omitted.
        units : {'si', 'oilfield'}, optional
            Unit system; None for the case's.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.simulate import plot_comparison

        return plot_comparison(self, ax=ax, units=self.display_units(units))


DEFAULT_DURATION_S = 60.0
"""Run length of :func:`simulate` when none is given [s]."""

COMPARE_DURATION_S = 120.0
"""Run length of :func:`compare` when none is given [s] (Shor 2016 §5.6.5)."""

MAX_CONTROL_STEPS = 20_000_000
"""Most control steps one run takes (the set point is held per step: 160 MB at this count)."""

AT_LIMIT_WARNING = 0.01
"""Share of the metrics window with the motor torque at its limit above which a run warns."""

LIMIT_SHARE_OF_LIMIT = 0.999
"""A motor torque within 0.1 % of the limit counts as at the limit."""

BIT_CHOICES = ("on", "off")
SETPOINT_CHOICES = ("step", "ramp")


def _bit_law(case, on_bottom: bool, wob_n: float, warnings: list):
    """The bit end: 'free' off bottom, the case's Stribeck law (scaled to the WOB) on bottom."""
    from drillwave.time.bit import BitLaw

    if not on_bottom:
        return "free"
    rock = case.bit_rock
    if rock is None:
        raise InputError(
            f"bit 'on' needs a bit_rock section in case '{case.name}' (the Stribeck law of "
            "Shor 2016 eq. 5.17); use bit 'off' for a free bit",
            parameter="bit",
        )
    law = BitLaw(a=rock.a, b=rock.b, c=rock.c, cutoff_speed_rad_s=rock.cutoff_speed)
    reference = rock.reference_wob or (case.operation.wob or None)
    if reference is None:
        if wob_n > 0:
            warnings.append(
                "bit_rock has no reference_wob and the case no WOB: the bit law holds as "
                "written, the WOB changes only the torque and drag"
            )
        return law
    if wob_n <= 0:
        raise InputError(
            "the bit is on bottom but the WOB is 0; give a WOB or use bit 'off'",
            parameter="wob_n",
        )
    return law.at_wob(wob_n, reference)


def _probe_depths(probe_md_m, case) -> tuple[float, ...]:
    """The probe depths as floats (a number, or a sequence of numbers) [m]."""
    try:
        depths = np.atleast_1d(np.asarray(probe_md_m, dtype=float))
    except (TypeError, ValueError):
        raise InputError(
            f"probe_md_m must be measured depths in metres, got {probe_md_m!r}",
            parameter="probe_md_m",
        ) from None
    if depths.ndim != 1 or not np.all(np.isfinite(depths)):
        raise InputError("probe_md_m must be finite measured depths", parameter="probe_md_m")
    return tuple(float(d) for d in depths)


def _check_steps(duration_s: float, chain_dt_s: float) -> None:
    """A run short enough to hold in memory: at most :data:`MAX_CONTROL_STEPS` steps."""
    steps = duration_s / chain_dt_s
    if steps > MAX_CONTROL_STEPS:
        longest = MAX_CONTROL_STEPS * chain_dt_s
        raise InputError(
            f"a {duration_s:g} s run is {steps:.3g} control steps of {chain_dt_s * 1e3:.3g} ms; "
            f"at most {MAX_CONTROL_STEPS:.0e} ({longest:.0f} s): run it in parts or with "
            "longer cells",
            parameter="duration_s",
        )


def _check_probes(depths, bit_depth_m: float, units: str) -> None:
    """Every probe on the string, between the surface and the bit."""
    for d in depths:
        if d < 0 or d > bit_depth_m + 1e-9:
            raise InputError(
                f"probe at {length_text(d, units)} is off the string: probes go from "
                f"0 to the bit at {length_text(bit_depth_m, units)}",
                parameter="probe_md_m",
            )


def _setpoint_spec(case, setpoint):
    """The set point section: the case's, or one of kind ``setpoint`` (step or ramp)."""
    from drillwave.case import Setpoint

    if setpoint is None:
        return case.setpoint
    if isinstance(setpoint, Setpoint):
        return setpoint
    if setpoint not in SETPOINT_CHOICES:
        raise InputError(
            f"setpoint '{setpoint}' is not one of {', '.join(SETPOINT_CHOICES)} (or a "
            "drillwave.case.Setpoint)",
            parameter="setpoint",
        )
    base = case.setpoint
    if base is not None and base.kind == setpoint:
        return base
    return Setpoint(kind=setpoint)


@dataclass(frozen=True)
class _Setup:
    """What a run needs besides its set point: the case, the controller, the bit end, the line
    and the packed chain (shared by the runs of a map at one WOB)."""

    case: object
    name: str
    spec: object
    on_bottom: bool
    wob_n: float
    bit_end: object
    line: object
    chain: object
    chain_dt_s: float
    bit_depth_m: float
    warnings: tuple


def _setup(case, controller, bit, wob, cell_length_m, damping_frequency_hz, duration_s):
    """Check the arguments that do not depend on the set point and build the line and chain."""
    from drillwave.control.chain import check_delays, pack_chain
    from drillwave.control.controllers import controller_spec
    from drillwave.errors import number_argument
    from drillwave.model import build_model
    from drillwave.time.characteristics import time_line

    name, spec = controller_spec(case, controller)
    if bit is None:
        bit = "on" if case.bit_rock is not None else "off"
    if bit not in BIT_CHOICES:
        raise InputError(f"bit '{bit}' is not one of {', '.join(BIT_CHOICES)}", parameter="bit")
    on_bottom = bit == "on"
    wob_n = case.operation.wob if wob is None else number_argument(wob, "wob_n", minimum=0.0)
    if wob is not None and wob_n != case.operation.wob:
        run_case = case.replace(operation={"wob": f"{wob_n!r} N"})
    else:
        run_case = case
    warnings: list[str] = []
    bit_end = _bit_law(case, on_bottom, wob_n, warnings)
    if spec.kind != "speed":
        try:
            check_delays(case.top_drive, duration_s)
        except InputError as exc:
            raise exc.located(file=case.source) from None
    model = build_model(run_case, motion="torsional")
    # bit_rock.bha_inertia is at the bit, on or off bottom
    line = time_line(model, cell_length_m, damping_frequency_hz=damping_frequency_hz)
    chain_dt = line.chain_dt_s()
    chain = None
    if spec.kind != "speed":
        chain = pack_chain(case.top_drive, spec, chain_dt, line.top_mobility)
    return _Setup(
        case=case,
        name=name,
        spec=spec,
        on_bottom=on_bottom,
        wob_n=float(wob_n),
        bit_end=bit_end,
        line=line,
        chain=chain,
        chain_dt_s=chain_dt,
        bit_depth_m=model.bit_depth_m,
        warnings=tuple(warnings),
    )


def _run(setup, target, duration, setpoint, probe_md_m, window_s, output_rate_hz):
    """One run of a prepared setup to the set point's target [rad/s]."""
    from drillwave.analysis.metrics import stick_slip_metrics
    from drillwave.control.setpoint import setpoint_series
    from drillwave.time.characteristics import run_line

    case, line, chain_dt = setup.case, setup.line, setup.chain_dt_s
    spec_setpoint = _setpoint_spec(case, setpoint)
    times = line.chain_times(duration, chain_dt)
    speeds = setpoint_series(spec_setpoint, target, times, base_dir=case.base_dir)
    run = run_line(
        line,
        duration,
        top="speed" if setup.chain is None else "top_drive",
        bit=setup.bit_end,
        chain=setup.chain,
        setpoint_rad_s=speeds,
        chain_dt_s=chain_dt,
        probe_positions_m=tuple(probe_md_m),
        output_rate_hz=output_rate_hz,
    )
    motor = None if setup.chain is None else run.motor_torque_nm
    sampled_setpoint = np.interp(run.time_s, times, speeds)
    # An unstable run stops early: the default window is the last quarter of what it computed.
    metrics = stick_slip_metrics(run.time_s, run.bit_speed_rad_s, motor, window_s)
    warnings = [*setup.warnings, *run.warnings]
    limit = None if setup.chain is None else setup.chain.torque_limit_quill_nm
    if motor is not None and np.isfinite(limit) and run.stable:
        start, end = metrics.window_s
        inside = (run.time_s >= start - 1e-12) & (run.time_s <= end + 1e-12)
        share = float(np.mean(np.abs(motor[inside]) >= LIMIT_SHARE_OF_LIMIT * limit))
        if share > AT_LIMIT_WARNING:
            warnings.append(
                f"the motor torque is at the VFD's limit for {100 * share:.0f} % of the metrics "
                "window: the loop saturates (an oscillation held by the limit, not by the "
                "controller); its metrics describe the limit"
            )
    probes = tuple(
        ProbeSeries(
            md_m=float(md), speed_rad_s=run.probe_speed_rad_s[i], torque_nm=run.probe_torque_nm[i]
        )
        for i, md in enumerate(run.probe_md_m)
    )
    return SimulationResult(
        case_name=case.name,
        controller=setup.name,
        controller_kind=setup.spec.kind,
        bit_on_bottom=setup.on_bottom,
        bit_depth_m=setup.bit_depth_m,
        target_rad_s=float(target),
        wob_n=setup.wob_n if setup.on_bottom else 0.0,
        time_s=run.time_s,
        setpoint_rad_s=sampled_setpoint,
        surface_rad_s=run.top_speed_rad_s,
        bit_rad_s=run.bit_speed_rad_s,
        surface_torque_nm=run.top_torque_nm,
        vfd_torque_nm=motor,
        bit_torque_nm=run.bit_torque_nm,
        probes=probes,
        metrics=metrics,
        cell_length_m=float(line.length_m / line.n_cells),
        time_step_s=float(run.time_step_s),
        chain_step_s=float(run.chain_dt_s),
        stable=bool(run.stable),
        case_units=case.units,
        case_label=case.name,
        warnings=tuple(warnings),
    )


def simulate(
    case,
    controller: str | None = None,
    duration_s: float = DEFAULT_DURATION_S,
    bit: str | None = None,
    speed_rad_s: float | None = None,
    wob_n: float | None = None,
    setpoint=None,
    probe_md_m=(),
    window_s: tuple[float, float] | None = None,
    cell_length_m: float | None = None,
    output_rate_hz: float = 200.0,
    csv_path=None,
    damping_frequency_hz: float | None = None,
) -> SimulationResult:
    """Simulate the torsional motion of the string in time (Shor 2016 §5.3–5.6).

    The string is the case's model at its bit depth (cells of equal travel time, wall friction
    with a static phase per cell from torque and drag, viscous damping from the case's damping
    sources: :func:`drillwave.time.characteristics.time_line`). The top is driven by the named
    controller: a ``speed`` controller makes the top follow the set point exactly; any other
    kind drives the top-drive inertia through the whole chain of ``top_drive`` (filters,
    delays, VFD, limiter: :mod:`drillwave.control.chain`). The bit is a free end (``bit='off'``)
    or on the rock's Stribeck law with its stick phase (``bit='on'``, eq. 5.17).

    Parameters
    ----------
    case : drillwave.case.Case, str or Path
        The case (or an embedded case's name, or a case file).
    controller : str, optional
        Name of a ``controllers`` entry; default the case's first.
    duration_s : float
        Run length [s], > 0 (default 60 s).
    bit : {'on', 'off'}, optional
        On the rock (the case's ``bit_rock``) or a free end; default ``on`` when the case has a
        ``bit_rock`` section, else ``off``.
    speed_rad_s : float, optional
        The set point's final surface speed [rad/s]; default the case's ``operation.rpm``.
    wob_n : float, optional
        Weight on bit [N]; default the case's ``operation.wob``. The bit law scales with it in
        proportion to ``bit_rock.reference_wob`` (default the case's WOB).
    setpoint : {'step', 'ramp'} or drillwave.case.Setpoint, optional
        The set point from rest; default the case's ``setpoint`` section (a 1 s ramp if none).
    probe_md_m : sequence of float
        Measured depths to record speed and torque at [m].
    window_s : tuple of float, optional
        ``(start, end)`` of the metrics [s]; default the last quarter of the run.
    cell_length_m : float, optional
        Cell length of the wave solver [m]; default the case's element length.
    output_rate_hz : float
        Samples per second of the outputs [Hz], at least 100.
    csv_path : str or os.PathLike, optional
        Also write the time series there (:meth:`SimulationResult.to_csv`).
    damping_frequency_hz : float, optional
        Frequency at which loss factors become viscous damping [Hz]; default the first mode of
        the string clamped at the top and free at the bit
        (:func:`drillwave.time.characteristics.first_mode_hz`).

    Returns
    -------
    SimulationResult

    Raises
    ------
    InputError
        A controller the case does not have, a bit law missing for ``bit='on'``, a delay
        longer than the run, a set-point file with gaps, a cell length that gives an unstable
        or impossible step — each naming its parameter or case field.
    """
    from drillwave.case import as_case
    from drillwave.errors import number_argument

    case = as_case(case)
    duration = number_argument(duration_s, "duration_s", above=0.0)
    if speed_rad_s is None:
        target = case.operation.rpm
    else:
        target = number_argument(speed_rad_s, "speed_rad_s")
        if not target > 0:
            raise InputError(
                f"the set point's final speed must be above 0 rpm, got {target / RPM:g} rpm",
                parameter="speed_rad_s",
            )
    if not target > 0:
        raise InputError(
            f"case '{case.name}' has operation.rpm 0: set it in the case or give the set "
            "point's final speed",
            parameter="speed_rad_s",
        )
    probes_m = _probe_depths(probe_md_m, case)
    setup = _setup(case, controller, bit, wob_n, cell_length_m, damping_frequency_hz, duration)
    _check_probes(probes_m, setup.bit_depth_m, case.units)
    _check_steps(duration, setup.chain_dt_s)
    result = _run(setup, target, duration, setpoint, probes_m, window_s, output_rate_hz)
    if csv_path is not None:
        result.to_csv(csv_path)
    return result


def compare_controllers(
    case,
    controllers=None,
    duration_s: float = COMPARE_DURATION_S,
    bit: str | None = None,
    speed_rad_s: float | None = None,
    wob_n: float | None = None,
    setpoint=None,
    window_s: tuple[float, float] | None = None,
    cell_length_m: float | None = None,
) -> ComparisonResult:
    """Run several controllers over the same set point and compare their stick-slip metrics
    (Shor 2016 §5.6.5: 120 s of drilling time).

    Parameters
    ----------
    case : drillwave.case.Case, str or Path
        The case.
    controllers : sequence of str, optional
        Names of ``controllers`` entries; default all of the case's.
    duration_s : float
        Run length [s] (default 120 s).
    bit : {'on', 'off'}, optional
        As :func:`simulate`.
    speed_rad_s : float, optional
        Set point's final surface speed [rad/s]; default the case's ``operation.rpm``.
    wob_n : float, optional
        Weight on bit [N]; default the case's ``operation.wob``.
    setpoint : {'step', 'ramp'} or drillwave.case.Setpoint, optional
        As :func:`simulate`.
    window_s : tuple of float, optional
        Window of the metrics [s]; default the last quarter.
    cell_length_m : float, optional
        Cell length of the wave solver [m].

    Returns
    -------
    ComparisonResult
    """
    from drillwave.case import as_case
    from drillwave.control.controllers import controller_spec

    case = as_case(case)
    if controllers is None:
        names = list(case.controllers or {})
    elif isinstance(controllers, str):
        names = [c.strip() for c in controllers.split(",") if c.strip()]
    else:
        names = list(controllers)
    if not case.controllers:
        controller_spec(case, None)  # raises: no controllers section
    if not names:
        raise InputError(
            f"controllers must name at least one of {', '.join(case.controllers)}",
            parameter="controllers",
        )
    unknown = [n for n in names if n not in case.controllers]
    if unknown:
        raise InputError(
            f"no controller {', '.join(repr(n) for n in unknown)} in case '{case.name}'; its "
            f"controllers are {', '.join(case.controllers)}",
            parameter="controllers",
        )
    runs = {}
    for name in names:
        runs[name] = simulate(
            case,
            controller=name,
            duration_s=duration_s,
            bit=bit,
            speed_rad_s=speed_rad_s,
            wob_n=wob_n,
            setpoint=setpoint,
            window_s=window_s,
            cell_length_m=cell_length_m,
        )
    warnings = tuple(f"{n}: {w}" for n, r in runs.items() for w in r.warnings)
    return ComparisonResult(
        case_name=case.name,
        runs=runs,
        case_units=case.units,
        case_label=case.name,
        warnings=warnings,
    )
