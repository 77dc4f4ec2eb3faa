"""The quantity types of the case schema: a bare number in the case's unit system or a string
with its unit, converted to SI at validation (:func:`_quantity`); control gains and bit-law
coefficients, SI unless written with a unit (:func:`_si_gain`); and the frozen base model of
every section."""

from __future__ import annotations

import math
import re
from typing import Annotated, Any

from pydantic import BaseModel, BeforeValidator, ConfigDict, Field, ValidationInfo

from drillwave.errors import InputError
from drillwave.units import DEFAULT_UNITS, excerpt, from_si, to_si


class _SI(float):
    """A value already in SI (a field of a validated case that :meth:`Case.replace` keeps):
    the quantity validators take it as it is, whatever the unit system."""


PHYSICAL_RANGES: dict[str, tuple[float, float]] = {
    "length": (1e-9, 1e5),
    "diameter": (1e-3, 10.0),
    "area": (1e-9, 10.0),
    "mass": (1e-9, 1e8),
    "mass_per_length": (1e-3, 1e5),
    "density": (0.1, 3e4),
    "modulus": (1e8, 1e12),
    "pressure": (1e-3, 1e10),
    "force": (1e-6, 1e9),
    "wob": (1e-6, 1e9),
    "torque": (1e-6, 1e13),
    "stiffness": (1e-3, 1e15),
    "torsional_stiffness": (1e-3, 1e15),
    "damping": (0.0, 1e12),
    "torsional_damping": (0.0, 1e12),
    "damping_per_length": (0.0, 1e12),
    "torsional_damping_per_length": (0.0, 1e12),
    "inertia": (1e-15, 1e12),
    "time": (1e-9, 1e9),
    "frequency": (1e-6, 1e6),
    "angular_velocity": (1e-6, 1e5),
    "angle": (0.0, 1e4),
    "dogleg": (0.0, 1.0),
    "viscosity": (1e-6, 1e3),
    "flow_rate": (1e-9, 10.0),
    "revolutions_per_volume": (1e-3, 1e9),
    "frequency_per_flow": (1e-6, 1e10),
    "dimensionless": (0.0, 1e6),
}
"""The physical range of every quantity kind of a case, SI (m, kg, s, N, Pa, rad): the
smallest magnitude other than 0 and the largest (0 is left to each field's own rule: a length
may be 0, a diameter may not). A value outside is refused at load, after its unit is
converted, in the case's units (:func:`check_physical_range`): no quantity of a drillstring is
1e-160 in or 1e300 GPa, and values like these overflow or divide by zero downstream. The
bounds are generous (a 100 km string, a 10 m hole, moduli 0.1-1000 GPa, stiffnesses up to
1e15 N/m for a rigid link); docs/limits.md lists them."""


def _kind_dimension(kind: str) -> str:
    return "length" if kind == "diameter" else kind


def _in_units(value_si: float, kind: str, system: str) -> str:
    unit = DEFAULT_UNITS[system][kind]
    shown = f"{from_si(value_si, _kind_dimension(kind), unit):.6g}"
    return shown if unit == "1" else f"{shown} {unit}"


def check_physical_range(value_si: float, kind: str, system: str = "si", written: Any = None):
    """``value_si`` if it is finite and within the physical range of ``kind``
    (:data:`PHYSICAL_RANGES`; 0 always passes), else an InputError saying the range in the
    unit system's units.

    Parameters
    ----------
    value_si : float
        The value in SI (the unit of ``kind`` in :data:`drillwave.units.DEFAULT_UNITS` 's SI
        column: m, kg, Pa, rad ...).
    kind : str
        Its quantity kind (``length``, ``modulus`` ...).
    system : {'oilfield', 'si'}
        The unit system the range is stated in.
    written : object, optional
        What the user wrote, shown in the message (default: the value in the system's units).

    Returns
    -------
    float

    Raises
    ------
    InputError
        A value that is not finite or outside the range.
    """
    shown = excerpt(written) if written is not None else _in_units(value_si, kind, system)
    unit = DEFAULT_UNITS[system][kind]
    if isinstance(written, int | float) and not isinstance(written, bool) and unit != "1":
        shown = f"{excerpt(written)} {unit}"
    if math.isnan(value_si):
        raise InputError(f"{shown} is not a number")
    low, high = PHYSICAL_RANGES[kind]
    size = abs(value_si)
    if size == 0 or low <= size <= high or (value_si < 0 and size <= high):
        return value_si  # a negative value in range: the field's own sign rule speaks
    words = kind.replace("_", " ") if kind != "dimensionless" else "dimensionless number"
    article = "an" if words[0] in "aeiou" else "a"
    if low == 0:
        allowed = f"at most {_in_units(high, kind, system)}"
    else:
        allowed = f"{_in_units(low, kind, system)} to {_in_units(high, kind, system)}"
    side = "small" if size < low else "large"
    of = "of its magnitude " if value_si < 0 else ""
    raise InputError(
        f"{shown} is too {side} for {article} {words}: the physical range {of}is {allowed}"
    )


def _quantity(kind: str):
    """A pydantic before-validator converting a case quantity of ``kind`` to SI, finite and
    within its physical range (:func:`check_physical_range`)."""

    def convert(value: Any, info: ValidationInfo) -> float:
        if isinstance(value, _SI):
            return float(value)
        system = (info.context or {}).get("units", "si")
        try:
            si = to_si(value, kind, system, finite=False)
            return check_physical_range(si, kind, system, value)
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


_BOOLEAN_HINT = "true and false are booleans, not numbers"


def _whole_number(value: Any) -> int:
    """A whole number as written: an int, or a float without a fraction (``3.0``); never a
    boolean (``lines: yes`` is no count of lines) or text."""
    if isinstance(value, bool):
        raise ValueError(f"expected a whole number, got {excerpt(value)} ({_BOOLEAN_HINT})")
    if isinstance(value, float):
        if not math.isfinite(value) or not value.is_integer():
            raise ValueError(f"expected a whole number, got {excerpt(value)}")
        return int(value)
    if isinstance(value, int):
        return value
    raise ValueError(f"expected a whole number, got {excerpt(value)!r}")


def _plain_number(value: Any) -> Any:
    """A number as written, never a boolean (pydantic would read ``true`` as 1.0)."""
    if isinstance(value, bool):
        raise ValueError(f"expected a number, got {excerpt(value)} ({_BOOLEAN_HINT})")
    if isinstance(value, float) and not math.isfinite(value):
        raise ValueError(f"{excerpt(value)} is not finite")
    if isinstance(value, int) and value.bit_length() > 1000:
        raise ValueError(f"{excerpt(value)} is too large")
    return value


WholeNumber = Annotated[int, BeforeValidator(_whole_number)]
"""An integer field of the case (lines, lobes, seed): no booleans, no fractions."""
PlainNumber = Annotated[float, BeforeValidator(_plain_number), Field(allow_inf_nan=False)]
"""A bare number field (station rows, pi2 coefficients): no booleans, finite."""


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
            hertz = to_si(value, "frequency", system, finite=False)
            hertz = check_physical_range(hertz, "frequency", system, value)
            return 2.0 * math.pi * hertz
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
            raise ValueError(
                f"expected a number (in {unit}) or a quantity with unit, got {excerpt(value)}"
            )
        if isinstance(value, int | float):
            return _finite_gain(value, value)
        if isinstance(value, str):
            match = _NUMBER_AND_UNIT.match(value)
            if match is None:
                raise ValueError(f"'{excerpt(value)}' is not a number with a unit (in {unit})")
            number, written = match.groups()
            if not written:
                return _finite_gain(float(number), value)
            try:
                return _finite_gain(convert_units(float(number), written, unit), value)
            except InputError as exc:
                raise ValueError(f"{exc.message} (expected a unit of {unit})") from None
        raise ValueError(
            f"expected a number (in {unit}) or a quantity with unit, got {excerpt(value)!r}"
        )

    return BeforeValidator(convert)


_LARGEST_GAIN = 1e15
"""Largest magnitude of a control gain or bit-law coefficient in SI (a PI of kp = 1e12
N·m·s/rad is already a clamp)."""


def _finite_gain(value: float | int, written: Any) -> float:
    """A gain as a float: finite, at most :data:`_LARGEST_GAIN` in magnitude."""
    try:
        number = float(value)
    except OverflowError:
        number = math.inf
    if not math.isfinite(number) or abs(number) > _LARGEST_GAIN:
        raise ValueError(
            f"{excerpt(written)!r} is too large: a gain or coefficient is at most "
            f"{_LARGEST_GAIN:g} in SI"
            if not (isinstance(number, float) and math.isnan(number))
            else f"{excerpt(written)!r} is not a number"
        )
    return number


ProportionalGain = Annotated[float, _si_gain("N.m.s/rad")]
IntegralGain = Annotated[float, _si_gain("N.m/rad")]
DerivativeGain = Annotated[float, _si_gain("N.m.s^2/rad")]
StribeckA = Annotated[float, _si_gain("N.m.rad/s")]
StribeckB = Annotated[float, _si_gain("N.m.s/rad")]
StribeckC = Annotated[float, _si_gain("N.m")]
AngularFrequency = Annotated[float, _angular_frequency()]
