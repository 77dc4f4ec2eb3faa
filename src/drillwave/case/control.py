"""The time-domain and control sections of a case: ``top_drive``, ``controllers``, ``bit_rock``
and ``setpoint`` (Shor 2016 §5.2-5.6; docs/models/control.md)."""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

import pydantic
from pydantic import Field

from drillwave.case.quantities import (
    AngularFrequency,
    AngularVelocity,
    DerivativeGain,
    Dimensionless,
    Duration,
    Frequency,
    Inertia,
    IntegralGain,
    PlainNumber,
    ProportionalGain,
    StribeckA,
    StribeckB,
    StribeckC,
    Torque,
    WholeNumber,
    Wob,
    _Model,
    _si_gain,
)
from drillwave.errors import InputError
from drillwave.units import excerpt, to_si


class Vfd(_Model):
    """Variable frequency drive (Shor 2016 eq. 5.9, low pass 1/(1 + s/ω_c) times exp(−s t_vfd)).

    Without ``cutoff`` the VFD passes the torque through; without ``torque_limit`` it has no
    limit. The limit is on the motor side (a gear ratio multiplies it at the quill).
    """

    cutoff: AngularFrequency | None = Field(
        default=None, gt=0, description="Cutoff [rad/s] (written in Hz: 200 Hz is 2π·200 rad/s)"
    )
    delay: Duration = Field(default=0.0, ge=0, description="Pure delay t_vfd [s]")
    torque_limit: Torque | None = Field(
        default=None, gt=0, description="Motor torque limit [N·m] (motor side)"
    )


class TopDriveFriction(_Model):
    """Friction of the top drive itself, at the quill: ``torque`` (Coulomb, sign of speed)
    and ``viscous`` [N·m·s/rad, SI unless written with a unit]."""

    torque: Torque = Field(default=0.0, ge=0, description="Coulomb friction torque [N·m]")
    viscous: ProportionalGain = Field(default=0.0, ge=0, description="Viscous friction [N·m·s/rad]")


class TopDrive(_Model):
    """The top drive and its drive chain (Shor 2016 Fig. 5.2/5.7, Table 5.2).

    ``inertia`` and ``vfd.torque_limit`` are the motor's (Table 5.2's "top drive motor
    inertia", 1200 kg·m², printed there as N·m); ``gear_ratio`` is motor speed over quill speed
    (1: direct drive), so the quill sees the inertia times gear_ratio² and the limit times
    gear_ratio. ``friction`` is at the quill. Filters are first-order low passes given by their
    time constant τ (cutoff 1/τ rad/s); a time constant or delay of 0 means none.
    """

    inertia: Inertia = Field(gt=0, description="Motor (rotor + gearbox input) inertia [kg·m²]")
    vfd: Vfd = Vfd()
    encoder_filter: Duration = Field(
        default=0.0, ge=0, description="Time constant of the encoder low pass [s]"
    )
    speed_filter: Duration = Field(
        default=0.0, ge=0, description="Time constant of the additional speed low pass [s]"
    )
    sensor_delay: Duration = Field(default=0.0, ge=0, description="Sensor delay [s]")
    controller_delay: Duration = Field(default=0.0, ge=0, description="Controller delay [s]")
    gear_ratio: Dimensionless = Field(
        default=1.0, gt=0, description="Motor speed over quill speed [-] (1: direct drive)"
    )
    friction: TopDriveFriction = TopDriveFriction()

    @property
    def quill_inertia_kg_m2(self) -> float:
        """The top drive's inertia seen at the quill [kg·m²]: inertia × gear_ratio²."""
        return self.inertia * self.gear_ratio**2

    @property
    def quill_torque_limit_nm(self) -> float | None:
        """The torque limit at the quill [N·m] (vfd.torque_limit × gear_ratio), or None."""
        limit = self.vfd.torque_limit
        return None if limit is None else limit * self.gear_ratio


class SpeedControl(_Model):
    """``kind: speed``: the top of the string follows the set point exactly (no top drive)."""

    kind: Literal["speed"]


class PIControl(_Model):
    """``kind: pi``: C(s) = kp + ki/s + kd·s (Shor 2016 eq. 5.3) acting on the speed error,
    gains at the quill (SI unless written with a unit)."""

    kind: Literal["pi"]
    kp: ProportionalGain = Field(ge=0, description="Proportional gain [N·m·s/rad]")
    ki: IntegralGain = Field(ge=0, description="Integral gain [N·m/rad]")
    kd: DerivativeGain = Field(default=0.0, ge=0, description="Derivative gain [N·m·s²/rad]")


class PI2Control(_Model):
    """``kind: pi2``: C(s) = cf·(a1 s + a2)/s·(b1 s + b2)/s (Shor 2016 eq. 5.23): two PI
    factors in series, zeros at −a2/a1 and −b2/b1 rad/s; cf·a1·b1 is the proportional gain
    [N·m·s/rad]. Plain numbers (SI)."""

    kind: Literal["pi2"]
    cf: PlainNumber = Field(gt=0, allow_inf_nan=False, description="Gain factor c_f")
    a1: PlainNumber = Field(ge=0, allow_inf_nan=False, description="First factor, s coefficient")
    a2: PlainNumber = Field(ge=0, allow_inf_nan=False, description="First factor, constant")
    b1: PlainNumber = Field(ge=0, allow_inf_nan=False, description="Second factor, s coefficient")
    b2: PlainNumber = Field(ge=0, allow_inf_nan=False, description="Second factor, constant")


class ImpedanceMatchingControl(_Model):
    """``kind: impedance_matching`` (Shor 2016 §5.6.4, Fig. 5.14): the PI (kp, ki) on a speed
    set point lowered by fraction · z0 · HP(s) · LP(s) · T_pipe, z0 = 1/(J_p√(ρG)) the top
    pipe's mobility. ``high_pass`` and ``low_pass`` are the filters' time constants; the
    dissertation does not print them: the defaults (5 s, 30 ms) are explained in
    docs/models/control.md. ``low_pass_order: 2`` makes LP(s) = 1/(1 + s·low_pass)², two
    first-order stages in series."""

    kind: Literal["impedance_matching"]
    kp: ProportionalGain = Field(ge=0, description="Proportional gain [N·m·s/rad]")
    ki: IntegralGain = Field(ge=0, description="Integral gain [N·m/rad]")
    fraction: Dimensionless = Field(ge=0, le=1, description="Matching fraction [-], 0 to 1")
    high_pass: Duration = Field(
        default=5.0, gt=0, description="Time constant of the torque high pass [s]"
    )
    low_pass: Duration = Field(
        default=0.03, ge=0, description="Time constant of the torque low pass [s]"
    )
    low_pass_order: Literal[1, 2] = Field(
        default=1,
        description="Order of the torque low pass [-]: 1, or 2 (two low_pass stages in series)",
    )

    @pydantic.field_validator("low_pass_order", mode="before")
    @classmethod
    def _order_is_a_whole_number(cls, value: Any) -> Any:
        """Refuse what pydantic would coerce to 1 or 2 (true, 2.0): the order is 1 or 2."""
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError(f"{excerpt(value)!r} is not allowed: the order is 1 or 2")
        return value


class SoftSpeedControl(_Model):
    """``kind: soft_speed``: the tuned PI of NORCE Simulator4nDOF (SoftTorque/SoftSpeed
    style): kp = kp_factor · Z, ki = (2π·frequency)² · I_TD·(1 − inertia_compensation), plus
    the torque inertia_compensation · I_TD · dω/dt of the measured speed; Z = J_p√(ρG) of the
    top pipe, I_TD the top drive's inertia at the quill."""

    kind: Literal["soft_speed"]
    kp_factor: Dimensionless = Field(default=4.0, gt=0, description="kp over Z [-] (4)")
    frequency: Frequency = Field(default=0.2, gt=0, description="Tuning frequency [Hz] (0.2)")
    inertia_compensation: Dimensionless = Field(
        default=0.0, ge=0, lt=1, description="Compensated share of I_TD [-] (0)"
    )


class ZTorqueControl(_Model):
    """``kind: z_torque``: impedance matching on an estimated pipe torque, as NORCE
    Simulator4nDOF's ZTorque: T_est = LP(T_motor) − inertia_correction · I_TD · LP(dω/dt),
    high- and low-passed, times fraction/Z, subtracted from the set point of a PI with
    kp = kp_factor · Z and ki = ki_factor · I_TD. The source's filter constants (VFD 5 ms,
    encoder 2 ms, torque high pass 20 s, low pass 5 ms, acceleration 5 ms) are filters
    exp(−2πΔt/τ), cutoffs of 1/τ Hz: the time constants here default to τ/2π."""

    kind: Literal["z_torque"]
    kp_factor: Dimensionless = Field(default=50.0, gt=0, description="kp over Z [-] (50)")
    ki_factor: Annotated[float, _si_gain("1/s^2")] = Field(
        default=5.0, ge=0, description="ki over I_TD [1/s²] (5)"
    )
    fraction: Dimensionless = Field(default=0.25, ge=0, le=1, description="Tuning factor [-]")
    high_pass: Duration = Field(default=20.0 / (2.0 * math.pi), gt=0, description="[s]")
    low_pass: Duration = Field(default=0.005 / (2.0 * math.pi), ge=0, description="[s]")
    torque_filter: Duration = Field(
        default=0.005 / (2.0 * math.pi), ge=0, description="Motor-torque low pass [s]"
    )
    encoder_filter: Duration = Field(
        default=0.002 / (2.0 * math.pi), ge=0, description="Extra speed low pass [s]"
    )
    acceleration_filter: Duration = Field(
        default=0.005 / (2.0 * math.pi), ge=0, description="Acceleration low pass [s]"
    )
    inertia_correction: Dimensionless = Field(
        default=1.0, ge=0, description="Share of I_TD in the torque estimate [-]"
    )


CONTROLLER_KINDS = ("speed", "pi", "pi2", "impedance_matching", "soft_speed", "z_torque")
"""Controller kinds a ``controllers`` entry may have."""


def _controller_tag(value: Any) -> str | None:
    """The union tag of a controller entry: ``[kind]`` (bracketed, so that error paths read
    ``controllers.stiff.kp`` without the tag)."""
    kind = value.get("kind") if isinstance(value, dict) else getattr(value, "kind", None)
    return f"[{kind}]" if kind in CONTROLLER_KINDS else None


ControllerSpec = Annotated[
    Annotated[SpeedControl, pydantic.Tag("[speed]")]
    | Annotated[PIControl, pydantic.Tag("[pi]")]
    | Annotated[PI2Control, pydantic.Tag("[pi2]")]
    | Annotated[ImpedanceMatchingControl, pydantic.Tag("[impedance_matching]")]
    | Annotated[SoftSpeedControl, pydantic.Tag("[soft_speed]")]
    | Annotated[ZTorqueControl, pydantic.Tag("[z_torque]")],
    pydantic.Discriminator(
        _controller_tag,
        custom_error_type="controller_kind",
        custom_error_message=f"kind must be one of {', '.join(CONTROLLER_KINDS)}",
    ),
]
"""One ``controllers`` entry, chosen by its ``kind``."""


class BitRock(_Model):
    """Bit–rock torque law (Shor 2016 eq. 5.17, Table 5.3): τ = a/|ω| + b|ω| + c above
    ``cutoff_speed``; below it the bit is stuck until the torque on it exceeds the law's value
    at the cutoff. a [N·m·rad/s], b [N·m·s/rad], c [N·m] are SI unless written with a unit.
    ``reference_wob``: the WOB at which a, b, c hold (the law scales in proportion to the
    operating WOB); without it the law holds as written at any WOB. ``bha_inertia``: an extra
    rotary inertia at the bit [kg·m²] (Table 5.1 gives none: the BHA's own inertia comes from
    its components)."""

    kind: Literal["stribeck"] = "stribeck"
    a: StribeckA = Field(ge=0, description="a [N·m·rad/s]")
    b: StribeckB = Field(ge=0, description="b [N·m·s/rad]")
    c: StribeckC = Field(ge=0, description="c [N·m]")
    cutoff_speed: AngularVelocity = Field(gt=0, description="Stick threshold [rad/s]")
    reference_wob: Wob | None = Field(default=None, gt=0, description="WOB of a, b, c [N]")
    bha_inertia: Inertia | None = Field(default=None, gt=0, description="[kg·m²]")

    def torque_at(self, speed_rad_s: float) -> float:
        """The law's torque magnitude at a speed [N·m] (eq. 5.17), ``speed_rad_s`` > 0 [rad/s]."""
        w = abs(speed_rad_s)
        return self.a / w + self.b * w + self.c


SETPOINT_KINDS = ("step", "ramp", "lag", "sine", "noise", "file")
"""Set-point kinds."""

_SETPOINT_FIELDS = {
    "step": {"start"},
    "ramp": {"start", "ramp_time"},
    "lag": {"start", "time_constant"},
    "sine": {"start", "ramp_time", "amplitude", "frequency"},
    "noise": {"start", "ramp_time", "amplitude", "min_period", "max_period", "seed"},
    "file": {"file", "time_column", "speed_column", "speed_unit", "max_gap"},
}


class Setpoint(_Model):
    """The speed set point of a simulation, from rest to the operating rpm (the target).

    ``step``: 0 before ``start``, the target after. ``ramp``: linear from 0 at ``start`` to the
    target at ``start + ramp_time``. ``lag``: target·(1 − exp(−(t − start)/time_constant)).
    ``sine``: the ramp plus ``amplitude``·sin(2π·frequency·(t − start)) from ``start``.
    ``noise``: the ramp plus white noise of RMS ``amplitude`` band-limited to periods between
    ``min_period`` and ``max_period`` (``seed``). ``file``: a CSV of time [s] and speed
    (``speed_unit``, rpm by default) read from ``file`` (relative to the case file),
    linearly interpolated; it must cover the run, and a missing value or a time step longer
    than ``max_gap`` is refused.
    """

    kind: Literal["step", "ramp", "lag", "sine", "noise", "file"]
    start: Duration = Field(default=0.0, ge=0, description="Start time [s]")
    ramp_time: Duration = Field(default=1.0, ge=0, description="Ramp duration [s] (1 s)")
    time_constant: Duration | None = Field(default=None, gt=0, description="Lag [s]")
    amplitude: AngularVelocity | None = Field(default=None, ge=0, description="[rad/s]")
    frequency: Frequency | None = Field(default=None, gt=0, description="Sine frequency [Hz]")
    min_period: Duration | None = Field(default=None, gt=0, description="Noise band [s]")
    max_period: Duration | None = Field(default=None, gt=0, description="Noise band [s]")
    seed: WholeNumber = Field(default=0, ge=0, le=2**63 - 1, description="Noise seed")
    file: str | None = None
    time_column: str | WholeNumber = Field(default=0, description="Time column (name or index)")
    speed_column: str | WholeNumber = Field(default=1, description="Speed column (name or index)")
    speed_unit: str = Field(default="rpm", description="Unit of the speed column")
    max_gap: Duration = Field(default=1.0, gt=0, description="Longest time step allowed [s]")

    @pydantic.model_validator(mode="after")
    def _fields_of_kind(self) -> Setpoint:
        needs = {
            "lag": ("time_constant",),
            "sine": ("amplitude", "frequency"),
            "noise": ("amplitude", "min_period", "max_period"),
            "file": ("file",),
        }.get(self.kind, ())
        missing = [name for name in needs if getattr(self, name) is None]
        if missing:
            raise ValueError(f"a {self.kind} set point needs {' and '.join(missing)}")
        if self.kind == "noise" and self.min_period >= self.max_period:
            raise ValueError(
                f"min_period ({self.min_period:g} s) must be shorter than max_period "
                f"({self.max_period:g} s)"
            )
        allowed = _SETPOINT_FIELDS[self.kind]
        extra = sorted(
            name
            for name, field in type(self).model_fields.items()
            if name not in allowed and name != "kind" and getattr(self, name) != field.default
        )
        if extra:
            raise ValueError(
                f"{', '.join(extra)} does not apply to a {self.kind} set point (it takes "
                f"{', '.join(sorted(allowed))})"
            )
        if self.kind == "file":
            try:
                to_si(f"1 {self.speed_unit}", "angular_velocity")
            except InputError as exc:
                raise ValueError(f"speed_unit: {exc.message}") from None
        return self
