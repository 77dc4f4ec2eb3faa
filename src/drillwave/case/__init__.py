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

Every quantity is checked after its unit is converted: it must be finite and within the
physical range of its kind (:data:`drillwave.case.quantities.PHYSICAL_RANGES`, e.g. moduli
0.1-1000 GPa, diameters 1 mm-10 m; 0 is left to each field's own rule), and the message states
the range in the case's units. An angle field takes only angle units (a bare number is degrees)
and a dimensionless field (friction factors, loss factors) takes no angle: ``20 deg`` is no
friction factor, ``90 %`` no inclination. Whole-number fields (``lines``, ``lobes``, ``seed``)
take no booleans and no fractions; number fields take no booleans. A case that passes the schema
is placed at its operating bit depth (:mod:`drillwave.case.placement`), so that a case
``drillwave check`` refuses is refused at load by every verb.

Defaults that a field takes when it is left out are stated in its description below; nothing
the user wrote is ever replaced. Friction factors have **no** default: an analysis that needs
them refuses a case without a ``friction`` section.
"""

from __future__ import annotations

from importlib import resources
from os import PathLike
from pathlib import Path
from typing import Annotated, Any, Literal

import pydantic
from pydantic import BaseModel, Field, ValidationInfo

from drillwave.case.control import (  # noqa: F401 - re-exported
    _SETPOINT_FIELDS,
    CONTROLLER_KINDS,
    SETPOINT_KINDS,
    BitRock,
    ControllerSpec,
    ImpedanceMatchingControl,
    PI2Control,
    PIControl,
    Setpoint,
    SoftSpeedControl,
    SpeedControl,
    TopDrive,
    TopDriveFriction,
    Vfd,
    ZTorqueControl,
    _controller_tag,
)
from drillwave.case.messages import (  # noqa: F401 - re-exported
    _MISSING,
    _PYDANTIC_LOC_PARTS,
    _annotation_kind,
    _field_kind,
    _format_loc,
    _in_case_units,
    _message,
    _validation_problems,
    _written_at,
)
from drillwave.case.placement import placement_problems
from drillwave.case.quantities import (  # noqa: F401 - re-exported
    _NUMBER_AND_UNIT,
    _SI,
    PHYSICAL_RANGES,
    AngularFrequency,
    AngularVelocity,
    Area,
    Damping,
    Density,
    DerivativeGain,
    Diameter,
    Dimensionless,
    Duration,
    FlowRate,
    Force,
    Frequency,
    Inertia,
    IntegralGain,
    Length,
    Mass,
    MassPerLength,
    Modulus,
    PlainNumber,
    Pressure,
    ProportionalGain,
    RevPerVolume,
    Stiffness,
    StribeckA,
    StribeckB,
    StribeckC,
    Torque,
    TorsionalStiffness,
    Viscosity,
    WholeNumber,
    Wob,
    _angular_frequency,
    _check_id,
    _fmt,
    _Model,
    _quantity,
    _si_gain,
    check_physical_range,
)
from drillwave.case.well_path import (  # noqa: F401 - re-exported
    _path_problems,
    _well_path,
    plan_in_si,
    planned_path,
)
from drillwave.case.yaml_reader import (  # noqa: F401 - re-exported
    _NUMBER_THEN_UNIT_COMMENT,
    _UNIT_COMMENT,
    _comment_hint,
    _comment_message,
    _CommentedFloat,
    _CommentedInt,
    _CommentedNumber,
    _numbers_before_comments,
    _UniqueKeyLoader,
    load_yaml_text,
    read_case_text,
)
from drillwave.errors import MAX_PROBLEMS, InputError, InputErrors, problems_of  # noqa: F401
from drillwave.units import DEFAULT_UNITS, to_si  # noqa: F401 - re-exported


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
    lobes: WholeNumber | None = Field(
        default=None, ge=1, le=100, description="Bit lobes (3 for a tricone), 1 to 100"
    )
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
    stations: list[list[PlainNumber]] | None = None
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
    lines: WholeNumber = Field(gt=0, le=100, description="Number of lines strung, 1 to 100")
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
            case = _validated(data, source=self.source, base_dir=self.base_dir)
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
        problem in ``problems``) when several rules are broken. The rules include placing the
        string at its operating bit depth (:func:`drillwave.case.placement.check_placement`:
        inside the well path, within reach, at most ``MAX_ELEMENTS`` elements, inside the
        hole); a survey file is read for that when ``base_dir`` is given.
    """
    case = _validated(data, source=source, base_dir=base_dir)
    return case.model_copy(update={"source": source, "base_dir": base_dir})


def _validated(data: Any, *, source: str, base_dir: str | None = None) -> Case:
    """The schema check of a case mapping (loading and :meth:`Case.replace` alike): every
    problem found is raised together (:class:`InputErrors`). A case that passes the schema is
    placed in its well at its operating bit depth (:mod:`drillwave.case.placement`; a survey
    file is read for it when ``base_dir`` is known: :func:`_well_path`), so that what
    ``drillwave check`` refuses is refused at load, before any verb starts work."""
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
        found = _validation_problems(exc, source, data, units, Case)
        problems += [p for p in found if p.where not in flagged]
        problems += _path_problems(_well_alone(data, units), units, source)
        raise _combined(problems) from None
    survey, found = _well_path(case.well, units, source, base_dir)
    problems += found
    if not problems:
        problems += placement_problems(case.model_copy(update={"source": source}), survey)
    _raise_all(problems)
    return case


def _well_alone(data: dict, units: str) -> Well | None:
    """The ``well`` section validated on its own (None when it is itself invalid: the schema
    problems already say why)."""
    try:
        return Well.model_validate(data.get("well"), context={"units": units})
    except pydantic.ValidationError:
        return None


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
    """A case file read and validated: a regular file within the size limit, UTF-8 (or with
    a UTF-16/32 byte-order mark), read by the hardened YAML loader (alias, size and nesting
    limits; numbers YAML 1.1 reads surprisingly refused: :mod:`drillwave.case.yaml_reader`)."""
    text = read_case_text(path, source=source)
    data = load_yaml_text(text, source=source)
    if data is None:
        raise InputError("the file is empty", file=source)
    return case_from_mapping(data, source=source, base_dir=str(path.parent.resolve()))


def resolve_path(case: Case, relative: str) -> Path:
    """A path from the case file, relative to the case file's folder."""
    path = Path(relative)
    if not path.is_absolute() and case.base_dir is not None:
        path = Path(case.base_dir) / path
    return path
