"""Stick-slip envelope: the time-domain stick-slip map of each controller over surface RPM × WOB,
and beside it a quick frequency-domain prediction of the same grid (beyond Shor 2016; the
assessment of §5.7 carried to the bit).

Time domain
-----------
For every controller, :func:`drillwave.analysis.stickslip_map.stick_slip_map` runs each grid
point from rest (threads over the cores); a point has stick-slip where its stick-slip index
exceeds :data:`~drillwave.analysis.stickslip_map.SEVERE_INDEX`.

Frequency-domain prediction
---------------------------
Linear stability of steady rotation at the set point Ω (the bit turning at the surface speed).
The string is the lumped chain of the same :class:`~drillwave.model.StringModel`
(:func:`drillwave.time.lumped.lumped_model`, ``n_dof`` lumps, top free, the case's
``bit_rock.bha_inertia`` on the bit lump, the damping evaluated at the first mode as the time
domain does). Its 2 × 2 end mobility ``H(s)`` (top and bit speed per external torque on the top
and bit lumps) comes from one eigen-decomposition of its state space, ``H(s) = Σ_k R_k/(s − p_k)``.
Two linear elements close it:

- at the bit, the bit law linearised about Ω (Shor 2016 eq. 5.17 scaled by the WOB):
  ``δτ = d δω`` with ``d = wob_scale·(b − a/Ω²)`` [N·m·s/rad], a damper that is negative below
  ``Ω = √(a/b)`` (the velocity-weakening branch; the BHA inertia is in the chain);
- at the top, the controller's top drive: the pipe torque is ``T = ω_top / Z_td(s)``
  (:meth:`~drillwave.control.controllers.Controller.top_drive_mobility`, eq. 5.28/5.36), an
  impedance ``Y(s) = −1/Z_td(s)`` acting on the top lump; a ``speed`` controller holds the top
  (a fixed top).

The closed loop's characteristic equation is ``det(I + H(s) diag(Y(s), d)) = 0``. ``Y`` holds
delays (not rational), so the roots are found *exactly* by a complex root search rather than
with ``Z_td`` frozen at each mode's frequency as an equivalent damper and inertia. The frozen
form is right only near the frequency it was taken at, and misses the roots the controller
itself brings (a PI's integral action makes the rigid rotation of the whole string a slow mode,
which the bit can destabilise when ``kp`` is small), while the roots that matter here are the
ones that cross the imaginary axis, where the controller's phase moves them. The frozen form
serves as the seed: at probe frequencies up to ``max_frequency_hz`` the top drive is replaced by
its tangent ``Y(s_p) + Y'(s_p)(s − s_p)`` (a complex damper and inertia on the top lump), the
eigenvalues near each probe are kept; sign changes of the (real) equation along the real
axis add the real roots of the controller's own dynamics; every seed is polished by Newton's
method on the exact equation. Along RPM (``d`` rises with Ω) the roots are followed by
continuation, seeded afresh whenever a root is lost. With the top held (``speed``) the equation
is linear and the eigenvalues are the roots. A point is predicted to stick-slip where a root below
``max_frequency_hz`` has a positive real part (a growing mode).

What the prediction cannot see
------------------------------
It is the stability of *small* oscillations about steady rotation. The bit's break-out torque
(the law's value at the cutoff speed, far above the running torque) lets a stuck bit wind the
string up and release it in a limit cycle that exists where steady rotation is linearly stable:
sub-critical stick-slip, reached from rest (as every time-domain run starts) or by a large
disturbance. It does not see the motor's torque limit, the ramp of the set point, nor the
amplitude of the oscillation. Where the two disagree with stick-slip in the time domain only,
this is the usual cause. Derivation and limits: ``docs/models/envelope.md``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drillwave.analysis.envelope_loop import ClosedLoop, bit_damping, top_impedance
from drillwave.analysis.metrics import RPM
from drillwave.analysis.stickslip_map import SEVERE_INDEX, StickSlipMapResult, _values
from drillwave.errors import InputError, number_argument, whole_number_argument
from drillwave.results import Result, heading, long_frame

DEFAULT_N_DOF = 40
"""Lumps of the chain of the prediction (on the ``stickslip`` string its fixed–free modes below
5 Hz lie within 0.5 % of the transfer-matrix modes: 0.45 % at 4.3 Hz, 0.002 % at the first)."""

DEFAULT_MAX_FREQUENCY_HZ = 5.0
"""Highest frequency of the roots the prediction looks for [Hz]."""

# ------------------------------------------------------------------------------------------
# Results
# ------------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class PredictionResult(Result):
    """The frequency-domain prediction of one controller over RPM × WOB.

    Attributes
    ----------
    case_name : str
        The case.
    controller : str
        The controller.
    rpm_rad_s : numpy.ndarray, shape (R,)
        Surface speeds (the steady bit speed Ω) [rad/s].
    wob_n : numpy.ndarray, shape (W,)
        Weights on bit [N].
    bit_damping_n_m_s : numpy.ndarray, shape (W, R)
        The linearised bit law d [N·m·s/rad].
    growth_rate_1_s : numpy.ndarray, shape (W, R)
        Largest real part of the closed loop's roots [1/s] (> 0: a growing mode).
    frequency_hz : numpy.ndarray, shape (W, R)
        Frequency of that root [Hz].
    n_dof : int
        Lumps of the chain.
    max_frequency_hz : float
        Highest root frequency looked for [Hz].
    """

    case_name: str
    controller: str
    rpm_rad_s: np.ndarray
    wob_n: np.ndarray
    bit_damping_n_m_s: np.ndarray
    growth_rate_1_s: np.ndarray
    frequency_hz: np.ndarray
    n_dof: int
    max_frequency_hz: float

    @property
    def stick_slip(self) -> np.ndarray:
        """Where a mode grows (the prediction of stick-slip), shape (W, R)."""
        return self.growth_rate_1_s > 0

    def to_json(self) -> dict:
        """The grid, d, the growth rates and where a mode grows."""
        return {
            "case": self.case_name,
            "controller": self.controller,
            "rpm": (self.rpm_rad_s / RPM).tolist(),
            "wob_n": self.wob_n.tolist(),
            "bit_damping_n_m_s": self.bit_damping_n_m_s.tolist(),
            "growth_rate_1_s": self.growth_rate_1_s.tolist(),
            "frequency_hz": self.frequency_hz.tolist(),
            "stick_slip": self.stick_slip.tolist(),
            "n_dof": int(self.n_dof),
            "max_frequency_hz": float(self.max_frequency_hz),
        }

    def to_dataframe(self):
        """One row per WOB × RPM point."""
        return long_frame(
            {"wob_n": self.wob_n, "rpm": self.rpm_rad_s / RPM},
            {
                "bit_damping_n_m_s": self.bit_damping_n_m_s,
                "growth_rate_1_s": self.growth_rate_1_s,
                "frequency_hz": self.frequency_hz,
                "predicted_stick_slip": self.stick_slip,
            },
        )

    def summary(self, units: str | None = None) -> str:
        """Per WOB, the speed above which no mode grows.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of the WOB; None for the case's.
        """
        from drillwave.units import DEFAULT_UNITS, from_si

        unit = DEFAULT_UNITS[self.display_units(units)]["wob"]
        lines = [
            heading(
                self,
                f"linear stability at the set point, controller {self.controller} "
                f"({self.n_dof}-lump chain, roots up to {self.max_frequency_hz:g} Hz)",
            )
        ]
        for w, row, freq in zip(self.wob_n, self.growth_rate_1_s, self.frequency_hz, strict=True):
            where = f"{from_si(w, 'wob', unit):.4g} {unit}"
            grows = row > 0
            if not grows.any():
                lines.append(f"  at {where}: no mode grows over the grid")
            elif grows[-1]:
                lines.append(
                    f"  at {where}: a mode grows up to the fastest speed "
                    f"({freq[-1]:.3g} Hz, {row[-1]:.3g} 1/s)"
                )
            else:
                last = int(np.flatnonzero(grows)[-1])
                lines.append(
                    f"  at {where}: stable from {self.rpm_rad_s[last + 1] / RPM:.0f} rpm up "
                    f"(the mode that grows below: {freq[last]:.3g} Hz)"
                )
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """The growth rate over RPM × WOB, its zero (the predicted boundary) dashed
        (:func:`drillwave.plot.envelope.plot_prediction`).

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
        from drillwave.plot.envelope import plot_prediction

        return plot_prediction(self, ax=ax, units=self.display_units(units))


def predict_stick_slip(
    case,
    rpm_values_rad_s,
    wob_values_n,
    controller: str | None = None,
    n_dof: int = DEFAULT_N_DOF,
    max_frequency_hz: float = DEFAULT_MAX_FREQUENCY_HZ,
) -> PredictionResult:
    """The frequency-domain prediction alone: linear stability of steady rotation at each
    RPM × WOB point (module docstring).

    Parameters
    ----------
    case : drillwave.case.Case, str or Path
        The case; needs ``bit_rock``.
    rpm_values_rad_s : array_like
        Surface speeds [rad/s], increasing, > 0.
    wob_values_n : array_like
        Weights on bit [N], increasing, > 0.
    controller : str, optional
        A ``controllers`` entry; default the case's first.
    n_dof : int
        Lumps of the chain (default 40), 2 to 400.
    max_frequency_hz : float
        Highest root frequency looked for [Hz] (default 5), > 0.

    Returns
    -------
    PredictionResult
    """
    from drillwave.analysis.simulate import _bit_law
    from drillwave.case import as_case
    from drillwave.control.controllers import controller_spec
    from drillwave.model import build_model
    from drillwave.time.characteristics import first_mode_hz
    from drillwave.time.lumped import lumped_model

    case = as_case(case)
    rpms = _values(rpm_values_rad_s, "rpm_values_rad_s", 1e-9)
    wobs = _values(wob_values_n, "wob_values_n", 1e-9)
    n = whole_number_argument(n_dof, "n_dof", minimum=2, maximum=400)
    top_f = number_argument(max_frequency_hz, "max_frequency_hz", above=0.0)
    name, spec = controller_spec(case, controller)
    impedance = top_impedance(case, name)
    rock = case.bit_rock
    if rock is None:
        raise InputError(
            f"case '{case.name}' has no bit_rock section: the prediction linearises the bit law",
            parameter="case",
        )
    bha = float(getattr(rock, "bha_inertia", None) or 0.0)
    damping_hz = first_mode_hz(build_model(case, motion="torsional"))
    top = "fixed" if impedance is None else "free"
    dampings = np.zeros((wobs.size, rpms.size))
    growth, frequency = np.zeros_like(dampings), np.zeros_like(dampings)
    warnings: list[str] = []
    for i, wob in enumerate(wobs):
        law = _bit_law(case, True, float(wob), warnings)
        row_case = case.replace(operation={"wob": f"{float(wob)!r} N"})
        model = build_model(row_case, motion="torsional", top=top, bit="free")
        chain = lumped_model(model, n, bit_inertia=bha, damping_frequency_hz=damping_hz)
        loop = ClosedLoop.from_lumped(chain, impedance)
        dampings[i] = bit_damping(law, rpms)
        growth[i], frequency[i] = loop.growth(dampings[i], top_f)
    return PredictionResult(
        case_name=case.name,
        controller=name,
        rpm_rad_s=rpms,
        wob_n=wobs,
        bit_damping_n_m_s=dampings,
        growth_rate_1_s=growth,
        frequency_hz=frequency,
        n_dof=n,
        max_frequency_hz=top_f,
        case_units=case.units,
        case_label=case.name,
        warnings=tuple(dict.fromkeys(warnings)),
    )


@dataclass(frozen=True, eq=False)
class EnvelopeResult(Result):
    """Per controller, the time-domain stick-slip map and the frequency-domain prediction on the
    same RPM × WOB grid.

    Attributes
    ----------
    case_name : str
        The case.
    maps : tuple of StickSlipMapResult
        The time-domain map of each controller (:func:`~drillwave.analysis.stickslip_map.
        stick_slip_map`).
    predictions : tuple of PredictionResult
        The prediction of each controller, in the same order.
    """

    case_name: str
    maps: tuple
    predictions: tuple

    @property
    def controllers(self) -> tuple[str, ...]:
        """The controllers, in order."""
        return tuple(m.controller for m in self.maps)

    @property
    def rpm_rad_s(self) -> np.ndarray:
        """Surface speeds of the grid [rad/s]."""
        return self.maps[0].rpm_rad_s

    @property
    def wob_n(self) -> np.ndarray:
        """Weights on bit of the grid [N]."""
        return self.maps[0].wob_n

    @staticmethod
    def time_domain_stick_slip(stick_slip_map: StickSlipMapResult) -> np.ndarray:
        """Where a map's index exceeds :data:`SEVERE_INDEX` (inf included), shape (W, R).

        Parameters
        ----------
        stick_slip_map : StickSlipMapResult
            A time-domain map.
        """
        return ~(stick_slip_map.stick_slip_index <= SEVERE_INDEX)

    def agreement(self) -> np.ndarray:
        """Per controller, the share of grid points where prediction and time domain agree
        on stick-slip [-]."""
        return np.array(
            [
                float(np.mean(self.time_domain_stick_slip(m) == p.stick_slip))
                for m, p in zip(self.maps, self.predictions, strict=True)
            ]
        )

    def to_json(self) -> dict:
        """Per controller the map's and the prediction's JSON and the agreement share."""
        share = self.agreement()
        return {
            "case": self.case_name,
            "rpm": (self.rpm_rad_s / RPM).tolist(),
            "wob_n": self.wob_n.tolist(),
            "severe_index": SEVERE_INDEX,
            "controllers": [
                {
                    "controller": m.controller,
                    "time_domain": m.to_json(),
                    "prediction": p.to_json(),
                    "time_domain_stick_slip": self.time_domain_stick_slip(m).tolist(),
                    "agreement": float(a),
                }
                for m, p, a in zip(self.maps, self.predictions, share, strict=True)
            ],
        }

    def to_dataframe(self):
        """One row per controller × WOB × RPM point: index, stuck fraction, growth rate, the
        two verdicts."""
        import pandas as pd

        frames = []
        for m, p in zip(self.maps, self.predictions, strict=True):
            frame = long_frame(
                {"wob_n": self.wob_n, "rpm": self.rpm_rad_s / RPM},
                {
                    "stick_slip_index": m.stick_slip_index,
                    "stuck_fraction": m.stuck_fraction,
                    "time_domain_stick_slip": self.time_domain_stick_slip(m),
                    "bit_damping_n_m_s": p.bit_damping_n_m_s,
                    "growth_rate_1_s": p.growth_rate_1_s,
                    "predicted_stick_slip": p.stick_slip,
                },
            )
            frame.insert(0, "controller", m.controller)
            frames.append(frame)
        return pd.concat(frames, ignore_index=True)

    def summary(self, units: str | None = None) -> str:
        """Per controller: the agreement share and where the two disagree.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of the WOB; None for the case's.
        """
        p0 = self.predictions[0]
        lines = [
            heading(
                self,
                f"stick-slip envelope over {self.rpm_rad_s.size} rpm × {self.wob_n.size} WOB, "
                f"{self.maps[0].duration_s:g} s runs (index > {SEVERE_INDEX:g}) against linear "
                f"stability at the set point ({p0.n_dof}-lump chain, roots up to "
                f"{p0.max_frequency_hz:g} Hz)",
            )
        ]
        for m, p, share in zip(self.maps, self.predictions, self.agreement(), strict=True):
            td = self.time_domain_stick_slip(m)
            only_td = int(np.count_nonzero(td & ~p.stick_slip))
            only_fd = int(np.count_nonzero(~td & p.stick_slip))
            lines.append(
                f"  {m.controller}: agree at {100 * share:.0f} % of the points; stick-slip in "
                f"the time domain at {int(td.sum())}, predicted at {int(p.stick_slip.sum())}; "
                f"time domain only {only_td}, prediction only {only_fd}"
            )
        lines.append(
            "  the prediction is the stability of small oscillations about steady rotation: it "
            "cannot see stick-slip held by the bit's break-out torque above the running one "
            "(sub-critical, reached from rest), the motor's torque limit nor the set point's ramp"
        )
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """One panel per controller: the index as colour, the time-domain boundary as a solid
        contour and the predicted one dashed (:func:`drillwave.plot.envelope.plot_envelope`).

        Parameters
        ----------
        ax : matplotlib.axes.Axes or sequence of Axes, optional
            One axes per controller; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Unit system of the WOB axis; None for the case's.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.envelope import plot_envelope

        return plot_envelope(self, ax=ax, units=self.display_units(units))


def stick_slip_envelope(
    case,
    rpm_values_rad_s,
    wob_values_n,
    controllers=None,
    duration_s: float = 60.0,
    workers: int | None = None,
    window_s: tuple[float, float] | None = None,
    cell_length_m: float | None = None,
    n_dof: int = DEFAULT_N_DOF,
    max_frequency_hz: float = DEFAULT_MAX_FREQUENCY_HZ,
) -> EnvelopeResult:
    """Stick-slip envelopes: per controller, the time-domain map over RPM × WOB and the
    frequency-domain prediction of the same grid (module docstring).

    The prediction is linear stability at the set point; it cannot see stick-slip that the
    bit's break-out torque holds where steady rotation is stable (sub-critical), which the
    time-domain runs from rest can reach. The summary gives the share of points where they
    agree.

    Parameters
    ----------
    case : drillwave.case.Case, str or Path
        The case; needs ``bit_rock`` (with ``reference_wob`` the law scales with the WOB).
    rpm_values_rad_s : array_like
        Surface speeds [rad/s], increasing, > 0.
    wob_values_n : array_like
        Weights on bit [N], increasing, > 0.
    controllers : str or sequence of str, optional
        ``controllers`` entries; default all of the case's.
    duration_s : float
        Length of each time-domain run [s] (default 60).
    workers : int, optional
        Threads of the time-domain runs; default the machine's cores.
    window_s : tuple of float, optional
        Window of the time-domain metrics [s]; default the last quarter of each run.
    cell_length_m : float, optional
        Cell length of the wave solver [m].
    n_dof : int
        Lumps of the prediction's chain (default 40).
    max_frequency_hz : float
        Highest root frequency the prediction looks for [Hz] (default 5).

    Returns
    -------
    EnvelopeResult

    Raises
    ------
    InputError
        An unknown or repeated controller, a bad grid or argument (named).
    """
    from drillwave.analysis.stickslip_map import stick_slip_map
    from drillwave.case import as_case
    from drillwave.control.controllers import controller_spec

    case = as_case(case)
    if controllers is None:
        names = list(case.controllers or {})
    elif isinstance(controllers, str):
        names = [controllers]
    else:
        try:
            names = list(controllers)
        except TypeError:
            raise InputError(
                f"controllers must be a name or a list of names, got {controllers!r}",
                parameter="controllers",
            ) from None
    if not names:
        raise InputError("no controller to map: the case has none", parameter="controllers")
    for name in names:
        if not isinstance(name, str):
            raise InputError(f"controller names are text, got {name!r}", parameter="controllers")
        controller_spec(case, name)
    if len(set(names)) != len(names):
        raise InputError(f"controllers repeats a name: {names}", parameter="controllers")
    # Arguments of the prediction are checked before the runs.
    whole_number_argument(n_dof, "n_dof", minimum=2, maximum=400)
    number_argument(max_frequency_hz, "max_frequency_hz", above=0.0)
    maps, predictions, warnings = [], [], []
    for name in names:
        predicted = predict_stick_slip(
            case, rpm_values_rad_s, wob_values_n, name, n_dof, max_frequency_hz
        )
        mapped = stick_slip_map(
            case,
            rpm_values_rad_s,
            wob_values_n,
            controller=name,
            duration_s=duration_s,
            window_s=window_s,
            cell_length_m=cell_length_m,
            workers=workers,
        )
        maps.append(mapped)
        predictions.append(predicted)
        for text in (*mapped.warnings, *predicted.warnings):
            line = f"{name}: {text}"
            if line not in warnings:
                warnings.append(line)
    return EnvelopeResult(
        case_name=case.name,
        maps=tuple(maps),
        predictions=tuple(predictions),
        case_units=case.units,
        case_label=case.name,
        warnings=tuple(warnings[:20]),
    )
