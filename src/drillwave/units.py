"""One pint registry with the oilfield units a drilling engineer writes.

Everything inside drillwave is SI (m, kg, s, N, N·m, rad, Pa). Quantities enter as numbers in
the case's unit system or as strings with their unit (``"19.5 lb/ft"``, ``"10 ppg"``) and are
converted once, here, by :func:`to_si`.

Unit names are looked up in an exact synonym table (:data:`SYNONYMS`) before pint parses them;
nothing is matched by substring.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping

import pint

from drillwave.errors import InputError

ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True)
"""The single unit registry of drillwave."""

ureg.define("ppg = pound / gallon")
ureg.define("klbf = 1000 * force_pound")
ureg.define("kip = 1000 * force_pound")
ureg.define("bbl_oil = 42 * gallon")
ureg.define("gpm = gallon / minute")
ureg.define("spm = 1 / minute")
# Specific gravity: density relative to fresh water at 4 degC.
ureg.define("SG = 1000 * kilogram / meter ** 3")
ureg.define("deg_per_100ft = degree / (100 * foot)")
ureg.define("deg_per_30m = degree / (30 * meter)")

Q_ = ureg.Quantity

# Exact spellings users write, mapped to what pint understands. Keys are compared exactly,
# after collapsing whitespace; no substring matching.
SYNONYMS: dict[str, str] = {
    "ft": "foot",
    "feet": "foot",
    "in": "inch",
    "inches": "inch",
    '"': "inch",
    "m": "meter",
    "metre": "meter",
    "metres": "meter",
    "meters": "meter",
    "mm": "millimeter",
    "cm": "centimeter",
    "km": "kilometer",
    "lbf": "force_pound",
    "lbs": "force_pound",
    "klbf": "klbf",
    "kips": "kip",
    "kip": "kip",
    "lb/ft": "pound / foot",
    "lbm/ft": "pound / foot",
    "ppf": "pound / foot",
    "#/ft": "pound / foot",
    "kg/m": "kilogram / meter",
    "ppg": "ppg",
    "lb/gal": "ppg",
    "lbm/gal": "ppg",
    "sg": "SG",
    "SG": "SG",
    "s.g.": "SG",
    "kg/m3": "kilogram / meter ** 3",
    "kg/m^3": "kilogram / meter ** 3",
    "kg/m**3": "kilogram / meter ** 3",
    "g/cc": "gram / centimeter ** 3",
    "g/cm3": "gram / centimeter ** 3",
    "lb/ft3": "pound / foot ** 3",
    "psi": "psi",
    "kpsi": "kilopsi",
    "ksi": "kilopsi",
    "bar": "bar",
    "pa": "pascal",
    "Pa": "pascal",
    "kPa": "kilopascal",
    "MPa": "megapascal",
    "GPa": "gigapascal",
    "gpm": "gpm",
    "gal/min": "gpm",
    "bpm": "bbl_oil / minute",
    "m3/s": "meter ** 3 / second",
    "l/min": "liter / minute",
    "L/min": "liter / minute",
    "lpm": "liter / minute",
    "rpm": "revolutions_per_minute",
    "RPM": "revolutions_per_minute",
    "rev/min": "revolutions_per_minute",
    "rad/s": "radian / second",
    "cps": "hertz",
    "Hz": "hertz",
    "hz": "hertz",
    "ft-lbf": "foot * force_pound",
    "ft.lbf": "foot * force_pound",
    "ft·lbf": "foot * force_pound",
    "ft*lbf": "foot * force_pound",
    "ftlbf": "foot * force_pound",
    "lbf-ft": "foot * force_pound",
    "lbf.ft": "foot * force_pound",
    "lbf·ft": "foot * force_pound",
    "kft-lbf": "1000 * foot * force_pound",
    "kft·lbf": "1000 * foot * force_pound",
    "N.m": "newton * meter",
    "N·m": "newton * meter",
    "Nm": "newton * meter",
    "N*m": "newton * meter",
    "kN.m": "kilonewton * meter",
    "kN·m": "kilonewton * meter",
    "kNm": "kilonewton * meter",
    "cP": "centipoise",
    "cp": "centipoise",
    "mPa.s": "millipascal * second",
    "mPa·s": "millipascal * second",
    "Pa.s": "pascal * second",
    "Pa·s": "pascal * second",
    "deg/100ft": "deg_per_100ft",
    "°/100ft": "deg_per_100ft",
    "deg/100 ft": "deg_per_100ft",
    "deg/30m": "deg_per_30m",
    "°/30m": "deg_per_30m",
    "deg/30 m": "deg_per_30m",
    "deg": "degree",
    "°": "degree",
    "degree": "degree",
    "degrees": "degree",
    "rad": "radian",
    "lbf/in": "force_pound / inch",
    "lbf/ft": "force_pound / foot",
    "N/m": "newton / meter",
    "kN/m": "kilonewton / meter",
    "MN/m": "meganewton / meter",
    "kg": "kilogram",
    "lb": "pound",
    "lbm": "pound",
    "t": "metric_ton",
    "kg.m2": "kilogram * meter ** 2",
    "kg·m2": "kilogram * meter ** 2",
    "kg*m^2": "kilogram * meter ** 2",
    "kg m2": "kilogram * meter ** 2",
    "lb.ft2": "pound * foot ** 2",
    "lbm.ft2": "pound * foot ** 2",
    "s": "second",
    "sec": "second",
    "ms": "millisecond",
    "min": "minute",
    "h": "hour",
    "in2": "inch ** 2",
    "in^2": "inch ** 2",
    "sq in": "inch ** 2",
    "m2": "meter ** 2",
    "mm2": "millimeter ** 2",
    "N": "newton",
    "kN": "kilonewton",
    "MN": "meganewton",
    "daN": "10 * newton",
    "N.s/m": "newton * second / meter",
    "N·s/m": "newton * second / meter",
    "lbf.s/in": "force_pound * second / inch",
    "lbf·s/in": "force_pound * second / inch",
    "lbf.s/ft": "force_pound * second / foot",
    "N.m.s/rad": "newton * meter * second / radian",
    "N·m·s/rad": "newton * meter * second / radian",
    "N.m/rad": "newton * meter / radian",
    "N·m/rad": "newton * meter / radian",
    "ft.lbf/rad": "foot * force_pound / radian",
    "ft-lbf/rad": "foot * force_pound / radian",
    "ft·lbf/rad": "foot * force_pound / radian",
    "rev/gal": "revolution / gallon",
    "N.s/m2": "newton * second / meter ** 2",
    "N·s/m²": "newton * second / meter ** 2",
    "N.s/m^2": "newton * second / meter ** 2",
    "lbf.s/ft2": "force_pound * second / foot ** 2",
    "N.m.s/m": "newton * second",
    "N·m·s/m": "newton * second",
    "N.m/A": "newton * meter / ampere",
    "gal": "gallon",
    "bbl": "bbl_oil",
    "A": "ampere",
    "rev": "revolution",
    "W": "watt",
    "kW": "kilowatt",
    "hp": "horsepower",
    "g": "gram",
    "l": "liter",
    "L": "liter",
    "1": "dimensionless",
    "-": "dimensionless",
    "": "dimensionless",
    "%": "percent",
}

ANGULAR_RATE_UNITS = frozenset({"rpm", "RPM", "rev/min", "rad/s"})
"""Unit names of angular rates (a turn is 2π rad)."""
CYCLE_RATE_UNITS = frozenset({"Hz", "hz", "cps"})
"""Unit names of cycle rates (one cycle per second is 2π rad/s)."""

# The SI unit each physical dimension is converted to.
_SI_UNITS: dict[str, str] = {
    "length": "meter",
    "mass": "kilogram",
    "time": "second",
    "force": "newton",
    "pressure": "pascal",
    "density": "kilogram / meter ** 3",
    "mass_per_length": "kilogram / meter",
    "torque": "newton * meter",
    "angle": "radian",
    "angular_velocity": "radian / second",
    "frequency": "hertz",
    "viscosity": "pascal * second",
    "flow_rate": "meter ** 3 / second",
    "stiffness": "newton / meter",
    "torsional_stiffness": "newton * meter / radian",
    "damping": "newton * second / meter",
    "torsional_damping": "newton * meter * second / radian",
    "inertia": "kilogram * meter ** 2",
    "area": "meter ** 2",
    "dogleg": "radian / meter",
    "dimensionless": "dimensionless",
    "revolutions_per_volume": "radian / meter ** 3",
    "damping_per_length": "newton * second / meter ** 2",
    "frequency_per_flow": "hertz / (meter ** 3 / second)",
    "torsional_damping_per_length": "newton * meter * second / meter",
}

# Units assumed for bare numbers, per quantity kind and unit system.
DEFAULT_UNITS: dict[str, dict[str, str]] = {
    "oilfield": {
        "length": "ft",
        "diameter": "in",
        "mass": "lb",
        "time": "s",
        "force": "lbf",
        "pressure": "psi",
        "density": "ppg",
        "mass_per_length": "lb/ft",
        "torque": "ft-lbf",
        "angle": "deg",
        "angular_velocity": "rpm",
        "frequency": "Hz",
        "viscosity": "cP",
        "flow_rate": "gpm",
        "stiffness": "lbf/in",
        "torsional_stiffness": "ft-lbf/rad",
        "damping": "lbf.s/in",
        "torsional_damping": "N.m.s/rad",
        "inertia": "kg.m2",
        "area": "in2",
        "dogleg": "deg/100ft",
        "dimensionless": "1",
        "modulus": "psi",
        "revolutions_per_volume": "rev/gal",
        "wob": "klbf",
        "damping_per_length": "N.s/m2",
        "torsional_damping_per_length": "N.m.s/m",
        "frequency_per_flow": "Hz/gpm",
    },
    "si": {
        "length": "m",
        "diameter": "m",
        "mass": "kg",
        "time": "s",
        "force": "N",
        "pressure": "Pa",
        "density": "kg/m3",
        "mass_per_length": "kg/m",
        "torque": "N.m",
        "angle": "deg",
        "angular_velocity": "rpm",
        "frequency": "Hz",
        "viscosity": "Pa.s",
        "flow_rate": "m3/s",
        "stiffness": "N/m",
        "torsional_stiffness": "N.m/rad",
        "damping": "N.s/m",
        "torsional_damping": "N.m.s/rad",
        "inertia": "kg.m2",
        "area": "m2",
        "dogleg": "deg/30m",
        "dimensionless": "1",
        "modulus": "Pa",
        "revolutions_per_volume": "rev/gal",
        "wob": "N",
        "damping_per_length": "N.s/m2",
        "torsional_damping_per_length": "N.m.s/m",
        "frequency_per_flow": "Hz/gpm",
    },
}
"""Units of bare numbers, per quantity kind and unit system (``units: oilfield|si``).

Angles are degrees and rotary speeds rpm in both systems; diameters are inches in oilfield
cases and metres in SI cases; WOB is klbf in oilfield cases; damping per length is N·s/m²
(axial) and N·m·s/m (torsional) in both.
"""

# Kinds that are aliases of a physical dimension for conversion purposes.
_KIND_DIMENSION = {"diameter": "length", "modulus": "pressure", "wob": "force"}

_NUMBER_UNIT = re.compile(r"^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)\s*(.*?)\s*$")


_TOKEN = re.compile(r"^([A-Za-z°\"%#µ]+)(?:\^|\*\*)?(-?\d+)?$")


def unit_of(name: str) -> pint.Unit:
    """The pint unit for an exactly spelled unit name.

    The name is looked up in :data:`SYNONYMS`; failing that, it may be a product or quotient
    of synonyms with integer powers (``"lbf*s/ft^2"``, ``"kN.m"``, ``"m3/s"``), each factor
    spelled exactly as in the table. Nothing else is guessed (pint's plural and prefix
    guessing, which would read ``"fts"`` as feet, is not used).

    Raises
    ------
    InputError
        If the name is not made of known unit names.
    """
    key = " ".join(name.split())
    if key in SYNONYMS:
        return _parse(SYNONYMS[key], name)
    compact = key.replace(" ", "")
    if compact in SYNONYMS:
        return _parse(SYNONYMS[compact], name)
    unit = ureg.dimensionless
    for i, part in enumerate(compact.split("/")):
        for factor in re.split(r"[*·.]", part):
            if factor == "1" and i == 0:
                continue
            match = _TOKEN.match(factor)
            if not factor or match is None or match.group(1) not in SYNONYMS:
                raise InputError(f"unknown unit '{name}'")
            base = _parse(SYNONYMS[match.group(1)], name) ** int(match.group(2) or 1)
            unit = unit / base if i > 0 else unit * base
    return unit


def _parse(spelled: str, name: str) -> pint.Unit:
    if spelled == "dimensionless":
        return ureg.dimensionless
    try:
        return ureg.parse_units(spelled)
    except (
        pint.errors.UndefinedUnitError,
        pint.errors.DefinitionSyntaxError,
        ValueError,
        AttributeError,
        TypeError,
    ) as exc:  # a table entry pint cannot read
        raise InputError(f"unknown unit '{name}'") from exc


def _si_unit(kind: str) -> pint.Unit:
    dimension = _KIND_DIMENSION.get(kind, kind)
    try:
        return ureg.parse_units(_SI_UNITS[dimension])
    except KeyError:  # programming error, not user input
        raise KeyError(f"unknown quantity kind {kind!r}") from None


def convert(value: float, from_unit: str, to_unit: str) -> float:
    """Convert a plain number between two unit names (both looked up by :func:`unit_of`).

    Parameters
    ----------
    value : float
        The number in ``from_unit``.
    from_unit, to_unit : str
        Unit names (``"ft"``, ``"gpm"``, ``"m3/s"``, ``"lbf/in"`` ...).

    Returns
    -------
    float
        The number in ``to_unit``.

    Raises
    ------
    InputError
        On an unknown unit or units of different dimensions.
    """
    quantity = Q_(value, unit_of(from_unit))
    try:
        return float(quantity.to(unit_of(to_unit)).magnitude)
    except pint.errors.DimensionalityError as exc:
        raise InputError(f"cannot convert '{from_unit}' to '{to_unit}'") from exc


def to_si(value: object, kind: str, system: str = "si") -> float:
    """Convert a case-file quantity to the SI unit of its kind.

    Parameters
    ----------
    value : float, int or str
        A bare number (taken in the default unit of ``kind`` in ``system``, see
        :data:`DEFAULT_UNITS`) or a string ``"<number> <unit>"`` such as ``"19.5 lb/ft"``.
    kind : str
        The quantity kind: ``length``, ``diameter``, ``force``, ``density``, ``torque`` ...
    system : {'oilfield', 'si'}
        The case's unit system, for bare numbers.

    Returns
    -------
    float
        The value in SI (angles in radians, rotary speeds in rad/s, frequencies in Hz).

    Raises
    ------
    InputError
        On an unknown unit, a unit of the wrong dimension, or a value that is not a number.
    """
    if system not in DEFAULT_UNITS:
        raise InputError(f"unit system '{system}' is not one of oilfield, si")
    if isinstance(value, bool):
        raise InputError(f"expected a number or a quantity with unit, got {value!r}")
    if isinstance(value, int | float):
        number, unit_name = float(value), DEFAULT_UNITS[system][kind]
    elif isinstance(value, str):
        match = _NUMBER_UNIT.match(value)
        if match is None:
            raise InputError(f"'{value}' is not a number with a unit (e.g. '5 in', '10 ppg')")
        number = float(match.group(1))
        unit_name = match.group(2) or DEFAULT_UNITS[system][kind]
    else:
        raise InputError(f"expected a number or a quantity with unit, got {value!r}")
    if not math.isfinite(number):
        raise InputError(f"value {value!r} is not finite")
    unit = unit_of(unit_name)
    target = _si_unit(kind)
    key = " ".join(unit_name.split())
    # pint takes the radian as dimensionless, so it would read 1 Hz as 1 rad/s. A cycle is
    # 2π rad: convert between cycle rates and angular rates explicitly.
    if kind == "frequency" and key in ANGULAR_RATE_UNITS:
        return float(Q_(number, unit).to("radian / second").magnitude) / (2.0 * math.pi)
    if kind == "angular_velocity" and key in CYCLE_RATE_UNITS:
        return float(Q_(number, unit).to("hertz").magnitude) * 2.0 * math.pi
    quantity = Q_(number, unit)
    try:
        converted = quantity.to(target)
    except pint.errors.DimensionalityError:
        raise InputError(
            f"unit '{unit_name}' of {value!r} is not a {kind.replace('_', ' ')} unit"
            f" (expected something convertible to {target:~})"
        ) from None
    return float(converted.magnitude)


def from_si(value, kind: str, unit_name: str):
    """Convert an SI value (number or array) of ``kind`` to ``unit_name`` (for output)."""
    factor = Q_(1.0, _si_unit(kind)).to(unit_of(unit_name)).magnitude
    return value * factor


def display_units(system: str) -> Mapping[str, str]:
    """Unit names used for human tables and figures in a unit system (``si`` or ``oilfield``)."""
    if system == "oilfield":
        return {
            "length": "ft",
            "diameter": "in",
            "force": "klbf",
            "torque": "ft-lbf",
            "dogleg": "deg/100ft",
            "acceleration": "ft/s^2",
            "stiffness": "lbf/in",
            "density": "ppg",
            "pressure": "psi",
        }
    return {
        "length": "m",
        "diameter": "mm",
        "force": "kN",
        "torque": "N.m",
        "dogleg": "deg/30m",
        "acceleration": "m/s^2",
        "stiffness": "N/m",
        "density": "kg/m3",
        "pressure": "kPa",
    }
