"""The quantity types of the case schema: a bare number in the case's unit system or a string
with its unit, converted to SI at validation (:func:`_quantity`); control gains and bit-law
coefficients, SI unless written with a unit (:func:`_si_gain`); and the frozen base model of
every section."""

from __future__ import annotations

import math
import re
from typing import Annotated, Any

from pydantic import BaseModel, BeforeValidator, ConfigDict, ValidationInfo

from drillwave.errors import InputError
from drillwave.units import DEFAULT_UNITS, from_si, to_si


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


# Time domain and control: durations, rates, gains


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
