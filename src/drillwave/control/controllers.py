"""Controllers of a case as linear systems: their frequency responses and the top-drive
mobility (Shor 2016 §5.7.1, eq. 5.25–5.37).

A :class:`Controller` is one ``controllers:`` entry of a case with the case's top drive and the
top pipe's mobility z0 = 1/(J_p√(ρG)). Its responses are those of the compiled chain
(:mod:`drillwave.control.chain`) with the limiter left out (small signals), built from the
blocks' responses (:mod:`drillwave.control.blocks`). With

- ``M(s)``: the speed measurement (encoder low pass, sensor delay, additional speed low pass),
- ``A(s)``: the actuation (controller delay, VFD low pass and delay),
- ``C(s)``: the control law (PID eq. 5.3, PI2 eq. 5.23),

the motor torque at the quill is ``T_m = P_sp ω_sp − P_ω ω − P_T T_pipe`` (ω the true quill
speed, T_pipe the true pipe torque at the top), and the quill obeys ``I s ω = T_m − T_pipe − b ω``
(I the top drive's quill-side inertia, b its viscous friction; Coulomb friction is not linear
and is left out). Then the top-drive mobility (eq. 5.28/5.36, corrected) is::

    Z_td(s) = ω / T_pipe = −(1 + P_T) / (I s + b + P_ω)

and the power reflectivity ``R = |(Z_td + z0)/(Z_td − z0)|²`` (eq. 5.29): 1 for a rigid or a
free top, 0 for a matched one (Z_td = −z0). Per kind:

- ``pi``, ``pi2``: ``P_sp = A C``, ``P_ω = A C M``, ``P_T = 0``;
- ``impedance_matching``: as the PI, and ``P_T = A C · fraction·z0 · HP · LP · D`` (D the sensor
  delay; LP squared for ``low_pass_order: 2``; eq. 5.36 prints the torque path without C, which
  is not dimensionally consistent: the filtered torque becomes a speed set point and passes C);
- ``soft_speed``: ``P_ω = A (C − c I s) M`` (the acceleration feed of the measured speed);
- ``z_torque``: the estimate ``T̂ = M (F_T T_m − c I F_a s ω)`` closes a loop around
  ``A C``: ``Q = 1 + A C G H L F_T M``, ``P_sp = A C/Q``, ``P_ω = A C M (E − G H L c I F_a s)/Q``
  (E the preset's extra speed filter, G = fraction·z0). The chain's estimate uses the
  previous step's motor torque and a backward difference for s, a lag of half a chain step
  to one step that is left out here.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from drillwave.case import Case, as_case
from drillwave.control.blocks import PI2, PID, Delay, HighPass, LowPass
from drillwave.control.chain import controller_gains
from drillwave.errors import InputError
from drillwave.model import as_model


def controller_spec(case: Case, name: str | None = None):
    """The name and spec of one of a case's controllers (default: the first).

    Parameters
    ----------
    case : drillwave.case.Case
        A case with a ``controllers`` section.
    name : str, optional
        The controller's name; default the case's first.

    Returns
    -------
    tuple
        ``(name, spec)``.

    Raises
    ------
    InputError
        A case without controllers (naming ``controllers``), a name the case does not have
        (``parameter="controller"``, listing the names), or a controller with a top-drive
        chain in a case without ``top_drive``.
    """
    controllers = case.controllers
    if not controllers:
        raise InputError(
            "the case has no controllers section (e.g. controllers: {stiff: {kind: pi, "
            "kp: 38000, ki: 100000}})",
            file=case.source,
            where="controllers",
        )
    if name is None:
        name = next(iter(controllers))
    if name not in controllers:
        raise InputError(
            f"no controller '{name}' in the case; its controllers are {', '.join(controllers)}",
            parameter="controller",
        )
    spec = controllers[name]
    if spec.kind != "speed" and case.top_drive is None:
        raise InputError(
            f"controller '{name}' ({spec.kind}) needs a top_drive section (inertia, vfd, "
            "filters, delays)",
            file=case.source,
            where="top_drive",
        )
    return name, spec


def pipe_mobility(case_or_model, bit_depth_m: float | None = None) -> float:
    """z0 = 1/(J_p√(ρG)) of the string's top element [rad/(N·m·s)] (Shor 2016 eq. 5.24).

    Parameters
    ----------
    case_or_model : Case, str, Path or StringModel
        The case (or a model of it).
    bit_depth_m : float, optional
        Bit depth [m]; default the case's (the model's).
    """
    model = as_model(case_or_model, bit_depth_m=bit_depth_m, motion="torsional")
    impedance = model.line.impedance
    beams = impedance[impedance > 0]
    return float(1.0 / beams[0])


@dataclass(frozen=True)
class Controller:
    """One controller of a case, with the case's top drive, as a linear system.

    Parameters
    ----------
    name : str
        The controller's name in the case.
    spec : drillwave.case controller spec
        The ``controllers:`` entry.
    top_drive : drillwave.case.TopDrive or None
        The case's top drive (None only for a ``speed`` controller).
    pipe_mobility_rad_per_nm_s : float
        z0 of the top pipe [rad/(N·m·s)].
    """

    name: str
    spec: object
    top_drive: object
    pipe_mobility_rad_per_nm_s: float

    @classmethod
    def from_case(
        cls,
        case,
        name: str | None = None,
        *,
        pipe_mobility_rad_per_nm_s: float | None = None,
    ) -> Controller:
        """The controller ``name`` of a case (default its first).

        Parameters
        ----------
        case : Case, str or Path
            The case.
        name : str, optional
            The controller's name.
        pipe_mobility_rad_per_nm_s : float, optional
            z0 [rad/(N·m·s)]; default that of the case's top pipe (:func:`pipe_mobility`).
        """
        case = as_case(case)
        name, spec = controller_spec(case, name)
        z0 = pipe_mobility_rad_per_nm_s
        if z0 is None:
            z0 = pipe_mobility(case)
        return cls(name, spec, case.top_drive, float(z0))

    @property
    def kind(self) -> str:
        """The controller's kind."""
        return self.spec.kind

    @property
    def gains(self) -> dict:
        """The gains at the quill, presets resolved (:func:`~drillwave.control.chain.
        controller_gains`)."""
        self._needs_chain()
        return controller_gains(self.spec, self.top_drive, self.pipe_mobility_rad_per_nm_s)

    def _needs_chain(self) -> None:
        if self.kind == "speed":
            raise InputError(
                f"controller '{self.name}' is kind speed: the top follows the set point, there "
                "is no control law (its top-drive mobility is 0)",
                parameter="controller",
            )

    # --- the pieces ------------------------------------------------------------------------

    def measurement(self, s) -> np.ndarray:
        """M(s): encoder low pass × sensor delay × additional speed low pass.

        Parameters
        ----------
        s : complex or array of complex
            Laplace variable [rad/s].
        """
        td = self.top_drive
        return (
            LowPass.from_time_constant(td.encoder_filter).response(s)
            * Delay(td.sensor_delay).response(s)
            * LowPass.from_time_constant(td.speed_filter).response(s)
        )

    def actuation(self, s) -> np.ndarray:
        """A(s): controller delay × VFD low pass × VFD delay (eq. 5.9 corrected).

        Parameters
        ----------
        s : complex or array of complex
            Laplace variable [rad/s].
        """
        td = self.top_drive
        cutoff = math.inf if td.vfd.cutoff is None else td.vfd.cutoff
        return (
            Delay(td.controller_delay).response(s)
            * LowPass(cutoff).response(s)
            * Delay(td.vfd.delay).response(s)
        )

    def law(self, s) -> np.ndarray:
        """C(s): the control law on the speed error (eq. 5.3 or 5.23) [N·m·s/rad].

        Parameters
        ----------
        s : complex or array of complex
            Laplace variable [rad/s], ≠ 0.
        """
        g = self.gains
        if self.kind == "pi2":
            c = self.spec
            return PI2(c.cf, c.a1, c.a2, c.b1, c.b2).response(s)
        return PID(g["kp"], g["ki"], g["kd"]).response(s)

    def _torque_filters(self, s):
        c = self.spec
        hp = HighPass.from_time_constant(c.high_pass).response(s)
        lp = LowPass.from_time_constant(c.low_pass).response(s)
        if getattr(c, "low_pass_order", 1) == 2:  # impedance_matching: two stages in series
            lp = lp * lp
        return hp * lp

    def responses(self, s) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``(P_sp, P_ω, P_T)``: motor torque per set point, per true quill speed (with the
        minus sign of feedback taken out) and per true pipe torque (module docstring).

        Parameters
        ----------
        s : complex or array of complex
            Laplace variable [rad/s], ≠ 0.
        """
        self._needs_chain()
        s = np.asarray(s, dtype=complex)
        a, m, c = self.actuation(s), self.measurement(s), self.law(s)
        g = self.gains
        zero = np.zeros_like(s)
        if self.kind in ("pi", "pi2"):
            return a * c, a * c * m, zero
        if self.kind == "impedance_matching":
            sensor = Delay(self.top_drive.sensor_delay).response(s)
            return a * c, a * c * m, a * c * g["match"] * self._torque_filters(s) * sensor
        if self.kind == "soft_speed":
            return a * c, a * (c - g["acceleration_torque"] * s) * m, zero
        spec = self.spec  # z_torque
        extra = LowPass.from_time_constant(spec.encoder_filter).response(s)
        f_t = LowPass.from_time_constant(spec.torque_filter).response(s)
        f_a = LowPass.from_time_constant(spec.acceleration_filter).response(s)
        ghl = g["match"] * self._torque_filters(s)
        q = 1.0 + a * c * ghl * f_t * m
        feedback = a * c * m * (extra - ghl * g["acceleration_torque"] * f_a * s) / q
        return a * c / q, feedback, zero

    def frequency_response(self, s) -> np.ndarray:
        """Motor torque per unit speed error, P_ω(s) [N·m·s/rad]: the loop's controller side
        with the measurement, law, controller delay and VFD as the chain has them.

        For ``pi`` and ``pi2`` this is A·C·M; for the others the speed path of
        :meth:`responses` (the torque path is :meth:`responses`' ``P_T``).

        Parameters
        ----------
        s : complex or array of complex
            Laplace variable [rad/s], ≠ 0 (``2πi f`` for a frequency response).
        """
        return self.responses(s)[1]

    def top_drive_mobility(self, s) -> np.ndarray:
        """Z_td(s) = ω_pipe/T_pipe [rad/(N·m·s)] (eq. 5.28/5.36 corrected; 0 for ``speed``).

        Parameters
        ----------
        s : complex or array of complex
            Laplace variable [rad/s], ≠ 0.
        """
        s = np.asarray(s, dtype=complex)
        if self.kind == "speed":
            return np.zeros_like(s)
        _, p_w, p_t = self.responses(s)
        td = self.top_drive
        return -(1.0 + p_t) / (td.quill_inertia_kg_m2 * s + td.friction.viscous + p_w)

    def reflectivity(self, s) -> np.ndarray:
        """Power reflectivity R = |(Z_td + z0)/(Z_td − z0)|² of the top (eq. 5.29) [-].

        Parameters
        ----------
        s : complex or array of complex
            Laplace variable [rad/s], ≠ 0.
        """
        z0 = self.pipe_mobility_rad_per_nm_s
        z = self.top_drive_mobility(s)
        return np.abs((z + z0) / (z - z0)) ** 2

    def sensitivity(self, s) -> np.ndarray:
        """S = −I s Z_td (eq. 5.30/5.37): the top drive's reaction to a pipe-torque change [-].

        Parameters
        ----------
        s : complex or array of complex
            Laplace variable [rad/s], ≠ 0.
        """
        s = np.asarray(s, dtype=complex)
        inertia = 0.0 if self.top_drive is None else self.top_drive.quill_inertia_kg_m2
        return -inertia * s * self.top_drive_mobility(s)

    def to_tf(self, pade_order: int = 4):
        """The frequency response P_ω as a python-control TransferFunction (delays by Padé).

        Parameters
        ----------
        pade_order : int
            Order of the Padé approximant of each delay (1 to 10).

        Returns
        -------
        control.TransferFunction

        Raises
        ------
        ImportError
            Without python-control (``pip install drillwave[control]``).
        """
        from drillwave.control.transfer import transfer_function

        return transfer_function(self, pade_order)
