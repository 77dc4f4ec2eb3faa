"""Case files: everything the user states about a well, a string and an operating point.

A case is YAML (docs/interface.md), validated once at load into frozen models whose quantities
are SI floats. A quantity is a bare number, taken in the case's unit system (``units:
oilfield`` or ``si``; per-field defaults in :data:`drillwave.units.DEFAULT_UNITS`), or a string
with its unit (``"5 in"``, ``"19.5 lb/ft"``, ``"10 ppg"``). Relative paths are relative to the
case file.

Every error is an :class:`~drillwave.errors.InputError` naming the file, the field path
(``string[2].id``) and the rule, e.g. ``id (5 in) must be smaller than od (4 in)``. A case with
several problems raises :class:`InputErrors`: every problem found, each an InputError in
``problems`` (the command line prints one ``error:`` line each, at most 10); ``str()`` is the
first problem and ``(and N more)``.

``#`` starts a YAML comment, also right after a number: ``weight: 19.5 #/ft`` is the bare
number 19.5 with the comment ``#/ft``. The loader reads the raw line behind every plain number
of a case file and refuses a number followed by a comment that starts ``#/`` (``write 19.5
lb/ft``); in a flow mapping (``{weight: 19.5 #/ft, ...}``) the comment hides the rest of the
line, which is usually broken YAML, and the error names the line with the ``#``. Not
detectable: a quoted ``"19.5 #/ft"`` is not a comment and is read as lb/ft (``#/ft`` is a unit
name); ``19.5#/ft`` (no space) is not a comment either; a mapping handed to
:func:`case_from_mapping` has no lines to look at; and a comment that does not start with
``#/`` (``19.5 # lb/ft``) is taken as a comment.

Defaults that a field takes when it is left out are stated in its description below; nothing
the user wrote is ever replaced. Friction factors have **no** default: an analysis that needs
them refuses a case without a ``friction`` section.
"""

from __future__ import annotations

import math
import re
from importlib import resources
from os import PathLike
from pathlib import Path
from typing import Annotated, Any, Literal

import pydantic
import yaml
from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationInfo

from drillwave.errors import MAX_PROBLEMS, InputError, InputErrors, problems_of  # noqa: F401
from drillwave.units import DEFAULT_UNITS, from_si, to_si


def _combined(problems: list[InputError]) -> InputError:
    """The one problem, or :class:`InputErrors` for several (at least one)."""
    return problems[0] if len(problems) == 1 else InputErrors(problems)


def _raise_all(problems: list[InputError]) -> None:
    """Raise :func:`_combined` of the problems, if there are any."""
    if problems:
        raise _combined(problems)


COMPONENT_KINDS = (
    "drill_pipe",
    "hwdp",
    "collar",
    "shock_sub",
    "aot",
    "motor",
    "stabilizer",
    "mwd",
    "jar",
    "sub",
    "bit",
)
"""Component kinds a ``string`` entry may have."""


class _SI(float):
    """A value already in SI (a field of a validated case that :meth:`Case.replace` keeps):
    the quantity validators take it as it is, whatever the unit system."""


def _quantity(kind: str):
    """A pydantic before-validator converting a case quantity of ``kind`` to SI."""

    def convert(value: Any, info: ValidationInfo) -> float:
        if isinstance(value, _SI):
            return float(value)
        system = (info.context or {}).get("units", "si")
        try:
            return to_si(value, kind, system)
        except InputError as exc:
            raise ValueError(exc.message) from None

    convert.quantity_kind = kind  # what _field_kind reads to word errors in the case's units
    return BeforeValidator(convert)


Length = Annotated[float, _quantity("length")]
Diameter = Annotated[float, _quantity("diameter")]
Force = Annotated[float, _quantity("force")]
Wob = Annotated[float, _quantity("wob")]
Torque = Annotated[float, _quantity("torque")]
Density = Annotated[float, _quantity("density")]
MassPerLength = Annotated[float, _quantity("mass_per_length")]
Mass = Annotated[float, _quantity("mass")]
Modulus = Annotated[float, _quantity("modulus")]
Pressure = Annotated[float, _quantity("pressure")]
Stiffness = Annotated[float, _quantity("stiffness")]
TorsionalStiffness = Annotated[float, _quantity("torsional_stiffness")]
Damping = Annotated[float, _quantity("damping")]
AngularVelocity = Annotated[float, _quantity("angular_velocity")]
Frequency = Annotated[float, _quantity("frequency")]
FlowRate = Annotated[float, _quantity("flow_rate")]
Viscosity = Annotated[float, _quantity("viscosity")]
Area = Annotated[float, _quantity("area")]
Inertia = Annotated[float, _quantity("inertia")]
RevPerVolume = Annotated[float, _quantity("revolutions_per_volume")]
Dimensionless = Annotated[float, _quantity("dimensionless")]


class _Model(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid", populate_by_name=True)


def _fmt(value_si: float, kind: str, info_units: str) -> str:
    """A value for an error message, in the case's unit system."""
    unit = DEFAULT_UNITS[info_units][kind]
    return f"{from_si(value_si, kind if kind != 'diameter' else 'length', unit):.4g} {unit}"


def _check_id(value: float, info: ValidationInfo) -> float:
    """ID must be smaller than the OD validated before it."""
    od = info.data.get("od")
    if od is not None and value >= od:
        units = (info.context or {}).get("units", "si")
        raise ValueError(
            f"id ({_fmt(value, 'diameter', units)}) must be smaller than od "
            f"({_fmt(od, 'diameter', units)})"
        )
    return value


class Material(_Model):
    """Material properties. Defaults: steel, E = 207 GPa, G = 79.3 GPa, ρ = 7850 kg/m³, η = 0."""

    youngs_modulus: Modulus = Field(default=207e9, gt=0, description="Young's modulus [Pa]")
    shear_modulus: Modulus = Field(default=79.3e9, gt=0, description="Shear modulus [Pa]")
    density: Density = Field(default=7850.0, gt=0, description="Density [kg/m³]")
    loss_factor: Dimensionless = Field(
        default=0.0, ge=0, lt=1, description="Structural loss factor η [-] (complex modulus)"
    )


class MaterialOverride(_Model):
    """Per-component material overrides; fields left out take the case-wide value."""

    youngs_modulus: Modulus | None = Field(default=None, gt=0)
    shear_modulus: Modulus | None = Field(default=None, gt=0)
    density: Density | None = Field(default=None, gt=0)
    loss_factor: Dimensionless | None = Field(default=None, ge=0, lt=1)


class ToolJoint(_Model):
    """Tool joints of a pipe component: OD, ID and length of one joint's tool joint (box + pin)."""

    od: Diameter = Field(gt=0, description="Tool-joint OD [m]")
    id: Diameter = Field(gt=0, description="Tool-joint ID [m]")
    length: Length = Field(gt=0, description="Tool-joint length per joint [m]")

    @pydantic.field_validator("id")
    @classmethod
    def _id_below_od(cls, value: float, info: ValidationInfo) -> float:
        return _check_id(value, info)


class Nozzles(_Model):
    """What an AOT's force is computed from (Shor 2016 eq. 4.8–4.9)."""

    flow_area: Area = Field(gt=0, description="Total flow area of the valve/nozzle [m²]")
    discharge_coefficient: Dimensionless = Field(
        default=0.95, gt=0, le=1, description="Nozzle discharge coefficient C_d [-] (0.95)"
    )
    pump_open_area: Area = Field(gt=0, description="Shock sub pump-open area [m²]")


class Component(_Model):
    """One component of the string, listed from the surface down to the bit.

    ``length`` is required except for a ``bit`` (0). ``id`` may be 0 for a solid part. Mass per
    length is ``weight`` where given, else geometry × density (plus tool joints where given).
    """

    kind: Literal[
        "drill_pipe",
        "hwdp",
        "collar",
        "shock_sub",
        "aot",
        "motor",
        "stabilizer",
        "mwd",
        "jar",
        "sub",
        "bit",
    ]
    name: str | None = None
    length: Length = Field(default=0.0, ge=0, description="Length [m]")
    od: Diameter = Field(gt=0, description="Body outer diameter [m]")
    id: Diameter = Field(default=0.0, ge=0, description="Body inner diameter [m]")
    weight: MassPerLength | None = Field(
        default=None, gt=0, description="Nominal weight per length (as a mass) [kg/m]"
    )
    joint_length: Length | None = Field(
        default=None, gt=0, description="Length of one joint [m] (tool-joint spacing)"
    )
    tool_joint: ToolJoint | None = None
    blade_od: Diameter | None = Field(default=None, gt=0, description="Stabilizer blade OD [m]")
    material: MaterialOverride | None = None
    axial_stiffness: Stiffness | None = Field(
        default=None,
        gt=0,
        description="Axial spring stiffness [N/m]: shock sub spring, or bit–rock for a bit",
    )
    torsional_stiffness: TorsionalStiffness | None = Field(default=None, gt=0)
    lumped_mass: Mass | None = Field(
        default=None, gt=0, description="Concentrated mass at the component's lower end [kg]"
    )
    lumped_inertia: Inertia | None = Field(
        default=None,
        gt=0,
        description="Concentrated rotary inertia at the component's lower end [kg·m²]",
    )
    lobes: int | None = Field(default=None, ge=1, description="Bit lobes (3 for a tricone)")
    rev_per_gal: RevPerVolume | None = Field(
        default=None, gt=0, description="Motor speed per flow [rad/m³] (input in rev/gal)"
    )
    frequency: Frequency | None = Field(default=None, gt=0, description="AOT frequency [Hz]")
    frequency_per_flow: Annotated[float, _quantity("frequency_per_flow")] | None = Field(
        default=None,
        gt=0,
        description="AOT frequency per flow rate [Hz per m³/s] (bare numbers in Hz/gpm)",
    )
    force: Force | None = Field(default=None, gt=0, description="AOT force amplitude [N]")
    nozzles: Nozzles | None = None

    @pydantic.field_validator("id")
    @classmethod
    def _id_below_od(cls, value: float, info: ValidationInfo) -> float:
        return _check_id(value, info)

    @pydantic.model_validator(mode="after")
    def _rules(self) -> Component:
        if self.kind != "bit" and self.length <= 0:
            raise ValueError(f"a {self.kind} needs a length > 0")
        if self.kind == "shock_sub" and self.axial_stiffness is None:
            raise ValueError(
                "a shock_sub needs axial_stiffness (its spring rate, e.g. 7.5e4 lbf/in)"
            )
        if self.kind == "aot":
            if self.force is None and self.nozzles is None:
                raise ValueError("an aot needs force (amplitude) or nozzles to compute it from")
            if self.force is not None and self.nozzles is not None:
                raise ValueError("give an aot's force or its nozzles, not both")
            if self.frequency is None and self.frequency_per_flow is None:
                raise ValueError("an aot needs frequency, or frequency_per_flow with a flow rate")
        if self.tool_joint is not None and self.joint_length is None:
            raise ValueError("tool_joint needs joint_length (the length of one joint)")
        if self.tool_joint is not None and self.tool_joint.od < self.od:
            raise ValueError("tool_joint.od must not be smaller than the body od")
        if self.tool_joint is not None and self.joint_length is not None:
            if self.tool_joint.length >= self.joint_length:
                raise ValueError("tool_joint.length must be shorter than joint_length")
        if self.kind == "stabilizer" and self.blade_od is not None and self.blade_od < self.od:
            raise ValueError("blade_od must not be smaller than od")
        return self

    @property
    def label(self) -> str:
        """The component's name, or its kind."""
        return self.name or self.kind


class Well(_Model):
    """The well path and the hole around the string.

    Exactly one of ``survey`` (a file), ``stations`` (``[[md, inc, azi], ...]``, MD in the
    case's length unit, angles in degrees) or ``plan`` (see :mod:`drillwave.well.plans`).
    ``casing_id`` is the hole diameter above ``casing_shoe_md``; where it is left out the
    cased section takes ``hole_diameter`` (it only matters for buckling clearance).
    """

    survey: str | None = None
    depth_unit: Literal["m", "ft"] | None = None
    stations: list[list[float]] | None = None
    plan: dict[str, Any] | None = None
    hole_diameter: Diameter = Field(gt=0)
    casing_shoe_md: Length = Field(default=0.0, ge=0, description="MD of the casing shoe [m]")
    casing_id: Diameter | None = Field(default=None, gt=0)

    @pydantic.model_validator(mode="after")
    def _one_path(self) -> Well:
        given = [n for n in ("survey", "stations", "plan") if getattr(self, n) is not None]
        if len(given) != 1:
            raise ValueError(
                "give exactly one of survey (a file), stations ([[md, inc, azi], ...]) or plan; "
                f"got {', '.join(given) if given else 'none'}"
            )
        if self.stations is not None:
            if len(self.stations) < 2:
                raise ValueError("stations needs at least two rows [md, inc, azi]")
            for i, row in enumerate(self.stations):
                if len(row) != 3:
                    raise ValueError(f"stations[{i}] must be [md, inc, azi], got {row}")
        return self


class Fluid(_Model):
    """Drilling fluid, required: buoyancy is never assumed (``density: 0`` is air drilling).

    ``viscosity`` is needed only for mud damping.
    """

    density: Density = Field(ge=0, le=3000.0, description="Mud density [kg/m³], at most 3000")
    viscosity: Viscosity | None = Field(default=None, gt=0, description="Plastic viscosity [Pa·s]")


class Friction(_Model):
    """Friction factors [-]: sliding (kinetic) by section; ``static`` for the AOT criterion.

    ``static`` is the static friction factor of eq. 4.11 (default: the section's own factor).
    """

    cased: Dimensionless = Field(ge=0, le=2)
    open_hole: Dimensionless = Field(ge=0, le=2)
    static_cased: Dimensionless | None = Field(default=None, ge=0, le=2)
    static_open_hole: Dimensionless | None = Field(default=None, ge=0, le=2)
    stick_speed: AngularVelocity = Field(
        default=1.0,
        gt=0,
        description="Below this sliding speed a wall contact holds as stuck [rad/s] (1 rad/s)",
    )

    @pydantic.model_validator(mode="after")
    def _static_not_below_kinetic(self) -> Friction:
        for section in ("cased", "open_hole"):
            static = getattr(self, f"static_{section}")
            if static is not None and static < getattr(self, section):
                raise ValueError(
                    f"static_{section} ({static:g}) must not be below the kinetic {section} "
                    f"factor ({getattr(self, section):g})"
                )
        return self


class Operation(_Model):
    """Operating point. A missing ``bit_depth`` means the string's length."""

    bit_depth: Length | None = Field(default=None, gt=0)
    rpm: AngularVelocity = Field(default=0.0, ge=0, description="Surface rotary speed [rad/s]")
    wob: Wob = Field(default=0.0, ge=0, description="Weight on bit [N]")
    bit_torque: Torque = Field(default=0.0, ge=0, description="Torque at the bit [N·m]")
    flow_rate: FlowRate = Field(default=0.0, ge=0, description="Flow rate [m³/s]")
    mode: Literal["rotating", "sliding", "trip_in", "trip_out"] = "rotating"


class Rig(_Model):
    """Surface equipment on the hoisting line (Shor 2016 Table 4.2, eq. 4.17)."""

    surface_mass: Mass = Field(gt=0, description="Mass of the surface equipment [kg]")
    lines: int = Field(gt=0, description="Number of lines strung")
    line_diameter: Diameter = Field(gt=0, description="Drill line diameter [m]")
    line_length: Length | None = Field(
        default=None,
        gt=0,
        description="Length of the lines between crown and block [m] (default: 100 ft derrick)",
    )
    damping: Damping = Field(default=0.0, ge=0, description="Damper on the hoist [N·s/m]")


class DampingSpec(_Model):
    """Damping along the string (Shor 2016 §3.4). All parts add.

    ``levels`` are constant viscous damping levels compared side by side (the bit-bounce
    diagram draws one curve per level); ``constant`` is the single level used otherwise.
    """

    constant: Annotated[float, _quantity("damping_per_length")] = Field(
        default=0.0, ge=0, description="Constant axial viscous damping per length [N·s/m²]"
    )
    levels: list[Annotated[float, _quantity("damping_per_length"), Field(ge=0)]] | None = Field(
        default=None,
        min_length=1,
        description="Constant damping levels compared side by side [N·s/m²], each >= 0",
    )
    torsional_constant: Annotated[float, _quantity("torsional_damping_per_length")] = Field(
        default=0.0, ge=0, description="Constant torsional damping per length [N·m·s/m]"
    )
    mud: bool = False
    coulomb: bool = False
    axial_amplitude: Length = Field(
        default=0.0127,
        gt=0,
        description="Axial displacement amplitude for Coulomb eq. 4.5 [m] (0.5 in, Shor §4.9.1)",
    )
    torsional_amplitude: Annotated[float, _quantity("angle")] | None = Field(
        default=None,
        gt=0,
        description="Assumed twist amplitude Θ of the torsional Coulomb equivalent [rad]; "
        "default None: the twist that slides each element's wall contact (radius r) as far "
        "as axial_amplitude, Θ = X / r (the same sliding amplitude in both motions)",
    )
    self_consistent: bool = False
    coulomb_regime: Literal["reversing", "from_operation"] = Field(
        default="reversing",
        description="reversing: eq. 4.5, the wall friction reverses with the oscillation "
        "(Shor's); from_operation: a rotating string (operation.mode rotating, rpm > 0) slides "
        "across the axis, which lowers axial Coulomb damping and removes torsional Coulomb "
        "damping where the rotation outruns the oscillation",
    )


class GridSpec(_Model):
    """Discretisation: element length (default 30 ft) and tool joints as their own elements."""

    element_length: Length = Field(
        default=9.144, ge=0.1, le=100.0, description="Longest element [m], 0.1 m to 100 m"
    )
    tool_joints_as_elements: bool = False


class AotSpec(_Model):
    """How the AOT analyses judge that the tool frees the string from static friction.

    ``criterion: stand`` (default) compares the force amplitude reaching a point with the static
    friction the wall exerts over ``reference_length`` of string there (``μ_s N′ L_ref``, N′ the
    normal force per length): independent of the mesh. ``criterion: element`` is Shor (2016)
    eq. 4.11 applied per element (``μ_s F_n`` of the whole element), which changes with the
    element length. ``reference_length`` defaults to one stand: three joints of the top drill
    pipe (its ``joint_length``), else 90 ft.

    ``amplitude: self_consistent`` (default) forms the Coulomb damping of Shor (2016) eq. 4.5
    per element with the amplitude the model itself computes there (iterated, with
    ``amplitude_floor`` where the string sticks); ``fixed`` uses ``damping.axial_amplitude``
    everywhere (the dissertation's tuned 0.5 in). ``force_model: pair`` (the default when a
    shock sub sits directly below the AOT) puts the pump-open force on both ends of the shock
    sub, equal and opposite; ``external`` is eq. 4.6's point force at the AOT's lower end (the
    default without a shock sub below it).
    """

    criterion: Literal["stand", "element"] = "stand"
    reference_length: Length | None = Field(
        default=None, gt=0, le=1000.0, description="Reference length of the criterion [m]"
    )
    amplitude: Literal["self_consistent", "fixed"] = "self_consistent"
    amplitude_floor: Length = Field(
        default=1e-6,
        gt=0,
        le=1e-3,
        description="Smallest self-consistent amplitude [m] (1 µm): below it the string sticks",
    )
    force_model: Literal["pair", "external"] | None = None


# ---------------------------------------------------------------------------------------------
# Time domain and control: top drive, controllers, bit-rock law, set point (Shor 2016 §5.2-5.6)


Duration = Annotated[float, _quantity("time")]


def _angular_frequency():
    """A before-validator: a frequency (bare numbers in Hz, or any rate with its unit) as an
    angular frequency [rad/s]: 200 Hz is 2π·200 rad/s (a cycle is 2π rad)."""

    def convert(value: Any, info: ValidationInfo) -> float:
        if isinstance(value, _SI):
            return float(value)
        system = (info.context or {}).get("units", "si")
        try:
            return 2.0 * math.pi * to_si(value, "frequency", system)
        except InputError as exc:
            raise ValueError(exc.message) from None

    return BeforeValidator(convert)


_NUMBER_AND_UNIT = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")


def _si_gain(unit: str):
    """A before-validator for a control gain or bit-law coefficient: a bare number is SI
    (``unit``) whatever the case's unit system; a string carries its own unit."""

    def convert(value: Any) -> float:
        from drillwave.units import convert as convert_units

        if isinstance(value, bool):
            raise ValueError(f"expected a number (in {unit}) or a quantity with unit")
        if isinstance(value, int | float):
            if not math.isfinite(value):
                raise ValueError(f"value {value!r} is not finite")
            return float(value)
        if isinstance(value, str):
            match = _NUMBER_AND_UNIT.match(value)
            if match is None:
                raise ValueError(f"'{value}' is not a number with a unit (in {unit})")
            number, written = match.groups()
            if not written:
                return float(number)
            try:
                return convert_units(float(number), written, unit)
            except InputError as exc:
                raise ValueError(f"{exc.message} (expected a unit of {unit})") from None
        raise ValueError(f"expected a number (in {unit}) or a quantity with unit, got {value!r}")

    return BeforeValidator(convert)


ProportionalGain = Annotated[float, _si_gain("N.m.s/rad")]
IntegralGain = Annotated[float, _si_gain("N.m/rad")]
DerivativeGain = Annotated[float, _si_gain("N.m.s^2/rad")]
StribeckA = Annotated[float, _si_gain("N.m.rad/s")]
StribeckB = Annotated[float, _si_gain("N.m.s/rad")]
StribeckC = Annotated[float, _si_gain("N.m")]
AngularFrequency = Annotated[float, _angular_frequency()]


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
    cf: float = Field(gt=0, allow_inf_nan=False, description="Gain factor c_f")
    a1: float = Field(ge=0, allow_inf_nan=False, description="First factor, s coefficient")
    a2: float = Field(ge=0, allow_inf_nan=False, description="First factor, constant")
    b1: float = Field(ge=0, allow_inf_nan=False, description="Second factor, s coefficient")
    b2: float = Field(ge=0, allow_inf_nan=False, description="Second factor, constant")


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
            raise ValueError(f"{value!r} is not allowed: the order is 1 or 2")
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
    seed: int = Field(default=0, ge=0, description="Noise seed")
    file: str | None = None
    time_column: str | int = Field(default=0, description="Time column (name or index)")
    speed_column: str | int = Field(default=1, description="Speed column (name or index)")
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


class Case(_Model):
    """A validated case. Quantities are SI floats; see the module docstring for the file format."""

    name: str = "unnamed"
    description: str = ""
    units: Literal["oilfield", "si"] = "oilfield"
    well: Well
    string: list[Component] = Field(min_length=1)
    material: Material = Material()
    fluid: Fluid
    friction: Friction | None = None
    operation: Operation = Operation()
    rig: Rig | None = None
    damping: DampingSpec = DampingSpec()
    grid: GridSpec = GridSpec()
    aot: AotSpec = AotSpec()
    top_drive: TopDrive | None = None
    controllers: dict[str, ControllerSpec] | None = Field(default=None, min_length=1)
    bit_rock: BitRock | None = None
    setpoint: Setpoint | None = None
    # Set by the loader (not part of the file): where the case came from.
    source: str = Field(default="<case>", exclude=True)
    base_dir: str | None = Field(default=None, exclude=True)

    @pydantic.field_validator("string")
    @classmethod
    def _string_rules(cls, string: list[Component]) -> list[Component]:
        bits = [i for i, c in enumerate(string) if c.kind == "bit"]
        if len(bits) > 1:
            raise ValueError(
                f"string has {len(bits)} bits; the bit must be the last component "
                "of string, and only one"
            )
        if bits and bits[0] != len(string) - 1:
            below = bits[0] + 1
            raise ValueError(
                f"string[{below}] ({string[below].kind}) is below the bit; the bit "
                "must be the last component of string, and only one"
            )
        return string

    @property
    def bit(self) -> Component | None:
        """The bit component, if the string ends with one."""
        last = self.string[-1]
        return last if last.kind == "bit" else None

    @property
    def string_length_m(self) -> float:
        """Total length of the string as written [m]."""
        return float(sum(c.length for c in self.string))

    @property
    def bit_depth_m(self) -> float:
        """Bit depth of the operating point [m] (the string's length if not given)."""
        if self.operation.bit_depth is not None:
            return self.operation.bit_depth
        return self.string_length_m

    def require_friction(self) -> Friction:
        """The friction section, or an InputError saying the analysis needs one."""
        if self.friction is None:
            raise InputError(
                "this analysis needs a friction section with cased and open_hole factors "
                "(no default is assumed)",
                file=self.source,
                where="friction",
            )
        return self.friction

    def replace(self, **sections: Any) -> Case:
        """A validated copy with some top-level sections replaced or merged.

        Each keyword names a top-level field of the case (``operation``, ``friction``,
        ``string``, ``well``, ``damping``, ``units``, ``name`` ...). A mapping given for a
        section that is a mapping is merged into it key by key (``operation={"bit_depth":
        "9000 ft"}`` changes the bit depth and keeps the rest of the operation); any other value
        (a list for ``string``, ``None`` to remove an optional section, a section model)
        replaces the section. New quantities are written as in a case file: strings with a
        unit or bare numbers in the case's unit system; the copy is validated exactly as a
        loaded case is. The case itself is not changed (it is frozen).

        Parameters
        ----------
        **sections
            Section name → new value or mapping to merge.

        Returns
        -------
        Case
            The new case, with the same ``source`` and ``base_dir``.

        Raises
        ------
        InputError
            For an unknown section (``parameter`` the keyword), or a value that breaks a rule
            of the case schema: ``parameter`` is the section and ``where`` the field path
            (``operation.bit_depth``). A change of ``units`` without a new ``well`` is refused
            when the well's stations, plan or survey file are read in the case's unit system.

        Examples
        --------
        >>> deeper = case.replace(operation={"bit_depth": "9000 ft"})  # doctest: +SKIP
        """
        allowed = [name for name in type(self).model_fields if name not in ("source", "base_dir")]
        new_units = sections.get("units", self.units)
        if new_units != self.units and "well" not in sections:
            written = [f for f in ("stations", "plan", "survey") if getattr(self.well, f, None)]
            if written:
                raise InputError(
                    f"the well's {written[0]} is read in the case's unit system "
                    f"({self.units}); changing units to '{new_units}' would change what its "
                    "numbers mean: give the well again (well=...) together with units",
                    parameter="units",
                )
        data = _as_si_mapping(self)
        for key, value in sections.items():
            if key not in allowed:
                raise InputError(
                    f"'{key}' is not a section of a case; sections are {', '.join(allowed)}",
                    parameter=key,
                )
            value = _as_si_value(value)
            current = data.get(key)
            if isinstance(value, dict) and isinstance(current, dict) and key != "string":
                value = {**current, **value}
            data[key] = value
        try:
            case = _validated(data, source=self.source)
        except InputError as exc:
            problems = []
            for problem in problems_of(exc):
                top = (problem.where or "").split(".")[0].split("[")[0]
                if top in sections:
                    problem = InputError(problem.message, parameter=top, where=problem.where)
                problems.append(problem)
            raise _combined(problems) from None
        return case.model_copy(update={"source": self.source, "base_dir": self.base_dir})


_KEPT_AS_WRITTEN = frozenset({"stations", "plan"})
"""Fields a case keeps as written (converted where used), not as SI values."""


def _as_si_value(value: Any) -> Any:
    """A section value for :meth:`Case.replace`: models become mappings of SI-marked values."""
    if isinstance(value, BaseModel):
        return _as_si_mapping(value)
    if isinstance(value, list | tuple):
        return [_as_si_value(v) for v in value]
    return value


def _as_si_mapping(model: BaseModel) -> dict[str, Any]:
    """A validated model as a mapping whose numbers are marked as SI (:class:`_SI`)."""
    out: dict[str, Any] = {}
    for name in type(model).model_fields:
        if name in ("source", "base_dir"):
            continue
        value = getattr(model, name)
        if name in _KEPT_AS_WRITTEN:
            out[name] = value
        elif isinstance(value, BaseModel):
            out[name] = _as_si_mapping(value)
        elif isinstance(value, list):
            out[name] = [_as_si_mapping(v) if isinstance(v, BaseModel) else _mark(v) for v in value]
        else:
            out[name] = _mark(value)
    return out


def _mark(value: Any) -> Any:
    return _SI(value) if type(value) is float else value


def as_case(case: Case | str | Path) -> Case:
    """The case to analyse: a :class:`Case` as it is, or one loaded by name or path.

    Parameters
    ----------
    case : Case, str or Path
        A validated case, the name of an embedded case (``"vibounce"``), or a case file. For
        an object built from a case that carries it as ``.case`` (a
        :class:`drillwave.model.StringModel`) its case is returned.

    Returns
    -------
    Case

    Raises
    ------
    InputError
        For anything else (``parameter="case"``), or what :func:`load_case` raises.
    """
    if isinstance(case, Case):
        return case
    if isinstance(getattr(case, "case", None), Case):
        return case.case
    if isinstance(case, str | PathLike):
        return load_case(case)
    raise InputError(
        f"expected a Case, an embedded case name or a case file, got {type(case).__name__}",
        parameter="case",
    )


# ---------------------------------------------------------------------------------------------
# Loading


_PYDANTIC_LOC_PARTS = frozenset({"float", "int", "str", "bool", "none", "list", "dict"})


def _format_loc(loc: tuple) -> str:
    """A pydantic error location as a field path: ``('string', 2, 'id')`` → ``string[2].id``."""
    path = ""
    for part in loc:
        if isinstance(part, int):
            path += f"[{part}]"
        elif "[" in str(part) or str(part) in _PYDANTIC_LOC_PARTS:
            continue  # pydantic's own markers for union members and validators
        else:
            path += f".{part}" if path else str(part)
    return path


def _annotation_kind(annotation: Any) -> tuple[str | None, Any]:
    """The quantity kind of a field's annotation (its :func:`_quantity` validator), and the
    model or element type to look into for the next part of a location."""
    import typing

    kind, inner = None, None
    stack = [annotation]
    while stack:
        item = stack.pop()
        func = getattr(item, "func", None)
        if kind is None and getattr(func, "quantity_kind", None):
            kind = func.quantity_kind
        if isinstance(item, type) and issubclass(item, BaseModel):
            inner = item
        stack.extend(typing.get_args(item))
        stack.extend(getattr(item, "__metadata__", ()))
    return kind, inner


def _field_kind(loc: tuple) -> str | None:
    """The quantity kind of the case field at a pydantic location (``('string', 2, 'length')``
    → ``length``); None where the field is not a quantity or cannot be told."""
    model: Any = Case
    kind = None
    for part in loc:
        if isinstance(part, int) or "[" in str(part) or str(part) in _PYDANTIC_LOC_PARTS:
            continue
        fields = getattr(model, "model_fields", None)
        if not fields or part not in fields:
            return None
        kind, model = _annotation_kind(fields[part].annotation)
        for meta in fields[part].metadata:  # Annotated metadata that pydantic moved here
            found, _ = _annotation_kind(meta)
            kind = kind or found
    return kind


def _written_at(data: Any, loc: tuple) -> Any:
    """The value at a pydantic location in the mapping as written (``_MISSING`` if none)."""
    value = data
    for part in loc:
        if isinstance(part, str) and ("[" in part or part in _PYDANTIC_LOC_PARTS):
            continue
        try:
            value = value[part]
        except (KeyError, IndexError, TypeError):
            return _MISSING
    return value


_MISSING = object()


def _in_case_units(value: float, kind: str, units: str) -> str:
    """An SI value in the case's unit for ``kind``: ``-10 ft``, ``8.5 in``."""
    unit = DEFAULT_UNITS[units].get(kind)
    if unit is None:
        return f"{value:.6g}"
    shown = float(from_si(float(value), kind, unit)) + 0.0  # + 0.0: no "-0"
    return f"{shown:.6g}" + ("" if unit == "1" else f" {unit}")


def _message(err: dict, data: Any = None, units: str = "si") -> str:
    """The text of one pydantic error; bounds and values in the case's units (``must be >= 0
    ft, got -10``: the value as written, the bound in the unit a bare number means)."""
    kind = err.get("type", "")
    msg = str(err.get("msg", ""))
    if msg.startswith("Value error, "):
        msg = msg[len("Value error, ") :]
    if kind == "missing":
        return "required field is missing"
    if kind == "extra_forbidden":
        return "unknown field (check the spelling; see the user guide for allowed fields)"
    if kind == "too_short":
        return f"needs at least {(err.get('ctx') or {}).get('min_length', 1)} value(s)"
    if kind == "literal_error":
        return f"'{err.get('input')}' is not allowed: {msg.lower()}"
    ops = {
        "greater_than": ("gt", ">"),
        "greater_than_equal": ("ge", ">="),
        "less_than": ("lt", "<"),
        "less_than_equal": ("le", "<="),
    }
    if kind in ops:
        key, op = ops[kind]
        limit = (err.get("ctx") or {}).get(key)
        given = err.get("input")
        quantity = _field_kind(tuple(err.get("loc", ())))
        written = _MISSING if data is None else _written_at(data, tuple(err.get("loc", ())))
        if quantity is not None and isinstance(limit, int | float) and not isinstance(limit, bool):
            bound = _in_case_units(limit, quantity, units)
            if isinstance(written, _SI) or written is _MISSING:  # SI already: say it in units
                shown = (
                    _in_case_units(given, quantity, units)
                    if isinstance(given, float)
                    else repr(given)
                )
            else:
                shown = f"{written:g}" if isinstance(written, int | float) else repr(written)
            return f"must be {op} {bound}, got {shown}"
        # A zero or whole-number limit (counts such as lobes) needs no unit; others are SI.
        unit = "" if limit == 0 or isinstance(limit, int) else " (in SI units)"
        shown = f"{given:.6g}" if isinstance(given, float) else repr(given)
        return f"must be {op} {limit}{unit}, got {shown}"
    return msg


def _validation_problems(
    exc: pydantic.ValidationError, source: str, data: Any = None, units: str = "si"
) -> list[InputError]:
    """Every error pydantic found, as InputErrors naming the field (duplicates dropped), their
    bounds and values in the case's units (``data``: the mapping as written)."""
    problems: list[InputError] = []
    seen: set[tuple[str, str]] = set()
    for err in exc.errors():
        where, message = _format_loc(err["loc"]), _message(err, data, units)
        if (where, message) not in seen:
            seen.add((where, message))
            problems.append(InputError(message, file=source, where=where or None))
    return problems


def case_from_mapping(data: Any, *, source: str = "<case>", base_dir: str | None = None) -> Case:
    """Validate a parsed case mapping into a :class:`Case`.

    Parameters
    ----------
    data : mapping
        The parsed YAML.
    source : str
        The file name, for error messages.
    base_dir : str, optional
        Folder that relative paths in the case are relative to.

    Raises
    ------
    InputError
        Naming ``source``, the field path and the rule broken; :class:`InputErrors` (every
        problem in ``problems``) when several rules are broken.
    """
    case = _validated(data, source=source)
    return case.model_copy(update={"source": source, "base_dir": base_dir})


def _validated(data: Any, *, source: str) -> Case:
    """The schema check of a case mapping (loading and :meth:`Case.replace` alike): every
    problem found is raised together (:class:`InputErrors`)."""
    if not isinstance(data, dict):
        raise InputError(
            "a case file must be a YAML mapping (name:, well:, string:, ...)", file=source
        )
    commented = list(_numbers_before_comments(data))
    problems = [
        InputError(_comment_message(number), file=source, where=where or None)
        for where, number in commented
    ]
    units = data.get("units", "oilfield")
    if units not in ("oilfield", "si"):
        problems.append(
            InputError(
                f"'{units}' is not allowed: units must be oilfield or si",
                file=source,
                where="units",
            )
        )
        _raise_all(problems)
    try:
        case = Case.model_validate(data, context={"units": units})
    except pydantic.ValidationError as exc:
        flagged = {where for where, _ in commented}
        found = _validation_problems(exc, source, data, units)
        problems += [p for p in found if p.where not in flagged]
        problems += _path_problems(_well_alone(data, units), units, source)
        raise _combined(problems) from None
    problems += _path_problems(case.well, units, source)
    _raise_all(problems)
    return case


def _well_alone(data: dict, units: str) -> Well | None:
    """The ``well`` section validated on its own (None when it is itself invalid: the schema
    problems already say why)."""
    try:
        return Well.model_validate(data.get("well"), context={"units": units})
    except pydantic.ValidationError:
        return None


def plan_in_si(plan: dict, units: str, source: str = "<case>") -> dict:
    """A plan mapping with its bare-named quantities converted to SI numbers.

    Keys keep their spelling so that errors name what the user wrote. Bare-named keys
    (``kickoff_md``, ``build_rate`` ...) take the case's unit system; keys with a unit suffix
    (``kickoff_md_m``) and strings with a unit are left to
    :func:`drillwave.well.plans.plan_from_mapping`. Lengths become metres, angles degrees,
    rates deg/30 m.

    Parameters
    ----------
    plan : dict
        The ``well.plan`` mapping as written.
    units : {'oilfield', 'si'}
        The case's unit system.
    source : str
        The case file, for errors.

    Returns
    -------
    dict
    """
    from drillwave.well.plans import PLAN_PARAMETERS

    kind_of = {alias: kind for kind, aliases in PLAN_PARAMETERS.values() for alias in aliases}
    out: dict = {}
    for key, value in (plan or {}).items():
        kind = kind_of.get(key)
        if kind is None:
            out[key] = value
            continue
        try:
            si = to_si(value, kind, units)
        except InputError as exc:
            raise InputError(exc.message, file=source, where=f"well.plan.{key}") from None
        if kind == "length":
            out[key] = si
        elif kind == "angle":
            out[key] = math.degrees(si)
        else:
            out[key] = math.degrees(si) * 30.0
    return out


def planned_path(well: Well, units: str, source: str = "<case>"):
    """The well path of a ``plan`` or of ``stations`` (a :class:`drillwave.well.survey.Survey`,
    SI), or None for a survey file (read where it is used, relative to the case file).

    Parameters
    ----------
    well : Well
        The validated ``well`` section.
    units : {'oilfield', 'si'}
        The case's unit system (bare station MDs and plan quantities).
    source : str
        The case file, for errors.

    Raises
    ------
    InputError
        A plan or a station list that does not make a well path, located at its field.
    """
    from drillwave.well.plans import plan_from_mapping
    from drillwave.well.survey import survey_from_stations

    if well.stations is not None:
        rows = [list(map(float, row)) for row in well.stations]
        factor = to_si(1.0, "length", units)
        return survey_from_stations(
            [r[0] * factor for r in rows],
            [r[1] for r in rows],
            [r[2] for r in rows],
            source="<stations>",
            file=source,
            where="well.stations",
        )
    if well.plan is not None:
        try:
            return plan_from_mapping(
                plan_in_si(well.plan, units, source),
                file=source,
                length_unit=DEFAULT_UNITS[units]["length"],
            )
        except InputError as exc:
            raise exc.located(file=source) from None
    return None


def _path_problems(well: Well | None, units: str, source: str) -> list[InputError]:
    """The problems of a plan or station list, found at load beside the schema's."""
    if well is None:
        return []
    try:
        planned_path(well, units, source)
    except InputErrors as exc:
        return list(exc.problems)
    except InputError as exc:
        return [exc]
    return []


def embedded_case_names() -> list[str]:
    """Names of the example cases shipped with drillwave."""
    folder = resources.files("drillwave") / "data" / "cases"
    return sorted(p.name[:-5] for p in folder.iterdir() if p.name.endswith(".yaml"))


def load_case(name_or_path: str | Path) -> Case:
    """Load a case file, or an embedded case by name (see :func:`embedded_case_names`).

    Parameters
    ----------
    name_or_path : str or Path
        A YAML case file, or the name of an embedded case (used when no such file exists).

    Returns
    -------
    Case

    Raises
    ------
    InputError
        For a missing or unreadable file, broken YAML, or any schema or physics rule broken.
    """
    text_path = str(name_or_path)
    path = Path(text_path)
    if not path.exists() and path.suffix == "" and text_path in embedded_case_names():
        resource = resources.files("drillwave") / "data" / "cases" / f"{text_path}.yaml"
        with resources.as_file(resource) as real:
            return _load_file(real, source=f"{text_path}.yaml")
    if not path.exists():
        names = ", ".join(embedded_case_names())
        raise InputError(f"no such file (embedded cases are: {names})", file=text_path)
    return _load_file(path, source=text_path)


def _load_file(path: Path, *, source: str) -> Case:
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(
            f"cannot read the file ({exc.__class__.__name__}: {exc})", file=source
        ) from None
    try:
        data = yaml.load(text, Loader=_UniqueKeyLoader)  # noqa: S506 - a SafeLoader subclass
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark is not None else None
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        hint = _comment_hint(text, mark.line if mark is not None else None)
        raise InputError(f"broken YAML: {problem}{hint}", file=source, where=where) from None
    if data is None:
        raise InputError("the file is empty", file=source)
    return case_from_mapping(data, source=source, base_dir=str(path.parent.resolve()))


_UNIT_COMMENT = re.compile(r"[ \t]+(#/[^\s,\]}]*)")
"""A comment right after a number that reads as the pound sign of a unit: `` #/ft``."""
_NUMBER_THEN_UNIT_COMMENT = re.compile(
    r"(?:^|[\s:,\[{-])([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)[ \t]+(#/[^\s,\]}]*)"
)


class _CommentedNumber:
    """Mixin of a YAML number that a ``#/...`` comment follows on its line (the unit lost)."""

    comment: str = ""
    text: str = ""


class _CommentedFloat(_CommentedNumber, float):
    pass


class _CommentedInt(_CommentedNumber, int):
    pass


def _comment_message(number: _CommentedNumber) -> str:
    written = f"{number.text} {number.comment}"
    return (
        f"'{written}': `#` starts a YAML comment, so this was read as the bare number "
        f"{number.text} and '{number.comment}' was lost; write '{number.text} "
        f'lb{number.comment[1:]}\' (or quote it: "{written}")'
    )


def _numbers_before_comments(data: Any, where: str = ""):
    """(field path, number) for every number of the loaded data that the loader marked as
    followed by a ``#/...`` comment (:class:`_CommentedNumber`)."""
    if isinstance(data, _CommentedNumber):
        yield where, data
    elif isinstance(data, dict):
        for key, value in data.items():
            yield from _numbers_before_comments(value, f"{where}.{key}" if where else str(key))
    elif isinstance(data, list):
        for i, value in enumerate(data):
            yield from _numbers_before_comments(value, f"{where}[{i}]")


def _comment_hint(text: str, line: int | None) -> str:
    """For broken YAML: the last line up to the error's that has a number followed by a
    ``#/...`` comment, which hid the rest of that line."""
    lines = text.splitlines()
    last = len(lines) - 1 if line is None else min(line, len(lines) - 1)
    for number in range(last, -1, -1):
        if lines[number].lstrip().startswith("#"):
            continue  # a comment line: nothing of it is read
        match = _NUMBER_THEN_UNIT_COMMENT.search(lines[number])
        if match:
            value, comment = match.groups()
            return (
                f" (line {number + 1}: `#` starts a YAML comment, so '{value} {comment}' lost "
                f"its unit and the rest of the line; write '{value} lb{comment[1:]}')"
            )
    return ""


class _UniqueKeyLoader(yaml.SafeLoader):
    """PyYAML's safe loader, refusing a key given twice in one mapping (YAML says keys are
    unique; PyYAML would silently keep the last), and marking a plain number that a ``#/...``
    comment follows on its line (:class:`_CommentedNumber`)."""

    def _commented(self, node, value):
        mark = node.end_mark
        buffer = getattr(mark, "buffer", None)
        if node.style is not None or buffer is None or isinstance(value, bool):
            return value
        end = buffer.find("\n", mark.pointer)
        match = _UNIT_COMMENT.match(buffer[mark.pointer : end if end >= 0 else None])
        if match is None:
            return value
        marked = (_CommentedInt if isinstance(value, int) else _CommentedFloat)(value)
        marked.comment, marked.text = match.group(1), node.value
        return marked

    def construct_yaml_int(self, node):
        return self._commented(node, super().construct_yaml_int(node))

    def construct_yaml_float(self, node):
        return self._commented(node, super().construct_yaml_float(node))

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"key '{key}' is given twice", key_node.start_mark
                )
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


_UniqueKeyLoader.add_constructor("tag:yaml.org,2002:int", _UniqueKeyLoader.construct_yaml_int)
_UniqueKeyLoader.add_constructor("tag:yaml.org,2002:float", _UniqueKeyLoader.construct_yaml_float)


def resolve_path(case: Case, relative: str) -> Path:
    """A path from the case file, relative to the case file's folder."""
    path = Path(relative)
    if not path.is_absolute() and case.base_dir is not None:
        path = Path(case.base_dir) / path
    return path
