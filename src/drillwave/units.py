"""One pint registry with the oilfield units a drilling engineer writes.

Everything inside drillwave is SI (m, kg, s, N, N·m, rad, Pa). Quantities enter as numbers in
the case's unit system or as strings with their unit (``"19.5 lb/ft"``, ``"10 ppg"``) and are
converted once, here, by :func:`to_si`.

Unit names are looked up in an exact synonym table (:data:`SYNONYMS`) before pint parses them;
nothing is matched by substring. A name written in other capitals (``GPM``, ``PPG``, ``FT``,
``KLBF``, ``CP``) is accepted only where case cannot change its meaning (see
:func:`case_insensitive_names`): never for a single letter (``m``/``M``, ``s``/``S``,
``g``/``G``, ``N``/``n``), an SI prefix on an SI unit (``mm``/``Mm``, ``kN``, ``MPa``/``mPa``,
``kg``), a name whose lower case is shared by different units, or a spelling that is itself
another unit (``PA`` is the petaampere, ``Gal`` the galileo, ``Min`` the megainch).

pint takes the radian as dimensionless; here an angle and a plain number are told apart by how
many times a unit counts an angle (:func:`_angles_differ`): ``20 deg`` is no friction factor,
``90 %`` and ``45 ft/ft`` are no angles, ``1/ft`` is no dogleg. Rates convert through a cycle
of 2π rad (Hz and rpm), and a per-radian unit takes one without the radian (``N·m`` for
``N·m/rad``). A conversion that overflows (``1e300 GPa``) or a number that underflows to 0
(``1e-400 ft``) is refused.

Numbers are decimals (``8.5``, ``2.85e6``) or, as engineers write diameters, a whole number
and a fraction: ``8-1/2 in``, ``8 1/2 in``, ``2 13/16 in``, ``5/8 in``, ``1-1/2 ft`` (whole
numbers only, a denominator > 0, the fraction of a mixed number below 1). ``"`` is the inch
(``12-1/4"``): YAML keeps it in a plain scalar (``od: 12-1/4"``) or a single-quoted one
(``'12-1/4"'``); inside a double-quoted scalar it must be escaped (``"12-1/4\\""``).

Conversions are exact where the units' definitions are: the number is read as the decimal or
fraction written, each unit's factor is taken exactly from pint's definitions (the decimals
and ratios they are written with: 1 yd = 0.9144 m, 1 ft = 1/3 yd, 1 grain = 64.79891 mg,
1 lb = 7000 grain, g₀ = 9.80665 m/s², 1 gal = 231 in³), and the product is rounded once to a
float: ``8-1/2 in`` and ``8.5 in`` are both 0.2159 m, ``1-1/2 ft`` is 0.4572 m, ``10300 ft``
is 3139.44 m. A factor with π in it (degrees, rpm) is pint's float.
"""

from __future__ import annotations

import functools
import math
import re
from collections.abc import Mapping
from fractions import Fraction

import pint

from drillwave.errors import InputError, format_value
from drillwave.errors import excerpt as _one_line

ureg = pint.UnitRegistry(autoconvert_offset_to_baseunit=True)
"""The single unit registry of drillwave."""

ureg.define("ppg = pound / gallon")
ureg.define("klbf = 1000 * force_pound")
ureg.define("kip = 1000 * force_pound")
ureg.define("bbl_oil = 42 * gallon")
ureg.define("gpm = gallon / minute")
ureg.define("spm = 1 / minute")
ureg.define("kft_lbf = 1000 * foot * force_pound")
ureg.define("decanewton = 10 * newton")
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
    "kft-lbf": "kft_lbf",
    "kft·lbf": "kft_lbf",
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
    "daN": "decanewton",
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

MD_TOLERANCE = 1e-9
"""Relative tolerance of a bit depth compared with the end of a well path: a depth at most
``MD_TOLERANCE × MD`` beyond the last MD (float round-off: 10300 ft reaches metres by several
routes, a plan's end is a sum of sections) is accepted, and the string is placed with the bit
at the last MD (``drillwave.string.builder.build_grid``); beyond that it is refused."""

_DECIMAL = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
_NUMBER_UNIT = re.compile(rf"^\s*({_DECIMAL})\s*(.*?)\s*$")

# A whole number and a fraction as engineers write them: "8-1/2", "8 1/2", "2 13/16", "5/8",
# with an optional sign in front. Whatever follows the denominator starts the unit; it may not
# be another digit, point, slash or sign ("8-1/2.5", "1/2/3", "-1/2-3" are malformed).
_FRACTION = re.compile(r"^\s*([-+]?)(?:(\d+)(?:-|\s+))?(\d+)/(\d+)(?![\d./+-])\s*(.*?)\s*$")
# What is left for the unit after a number when the text was a malformed fraction: "/2 in"
# (of "1//2 in", "-1/2-3 in"), "-1/2 in" (of "8.5-1/2 in"), "1/2/3 in" (of "8 1/2/3 in").
_BROKEN_FRACTION = re.compile(r"^(?:[-+]\s*\d|[\d.]*/+\s*[\d.])")
_FRACTION_FORMS = (
    "write a whole number and a fraction as 8-1/2, 8 1/2, 2 13/16 or 5/8 (whole numbers, "
    "a denominator > 0) or a decimal (8.5), followed by the unit"
)
_LONGEST_EXACT = 60
"""Longer number texts (or exponents beyond ±400) are read as floats, not exact fractions."""


def _split(value: str) -> tuple[Fraction | float, str]:
    """A quantity text as its number (exact where possible) and its unit name (maybe "")."""
    match = _FRACTION.match(value)
    if match is not None:
        sign, whole, numerator, denominator, unit = match.groups()
        if int(denominator) == 0:
            raise InputError(
                f"'{value}' is not a number with a unit: the denominator of "
                f"{numerator}/{denominator} is 0; {_FRACTION_FORMS}"
            )
        fraction = Fraction(int(numerator), int(denominator))
        if whole is not None and fraction >= 1:
            raise InputError(
                f"'{value}' is not a number with a unit: the fraction of {whole} and "
                f"{numerator}/{denominator} must be below 1; {_FRACTION_FORMS}"
            )
        number = int(whole or 0) + fraction
        return (-number if sign == "-" else number), unit
    match = _NUMBER_UNIT.match(value)
    if match is None:
        hint = f"; {_FRACTION_FORMS}" if "/" in value else " (e.g. '5 in', '10 ppg')"
        raise InputError(f"'{value}' is not a number with a unit{hint}")
    text, unit = match.groups()
    if _BROKEN_FRACTION.match(unit):
        raise InputError(f"'{value}' is not a number with a unit: {_FRACTION_FORMS}")
    number = float(text)
    if number == 0 and re.search(r"[1-9]", text.lower().split("e")[0]):
        raise InputError(f"'{excerpt(value)}' is too small: its number underflows to 0")
    if not math.isfinite(number):
        raise InputError(f"'{excerpt(value)}' is too large: its number is not finite")
    if number == 0 or len(text) > _LONGEST_EXACT:
        return number, unit
    if not 1e-300 < abs(number) < 1e300:  # keep exact powers of ten small
        return number, unit
    return Fraction(text), unit


_SI_PREFIXES = ("da", "Y", "Z", "E", "P", "T", "G", "M", "k", "h", "d", "c", "m", "µ", "u", "n")
_SI_PREFIXES += ("p", "f", "a", "z", "y")
_SI_SYMBOLS = frozenset(
    {"m", "g", "s", "A", "K", "mol", "cd", "N", "Pa", "J", "W", "Hz", "L", "l", "V", "C", "T"}
)
"""SI unit symbols; one with an SI prefix (``mm``, ``kN``, ``MPa``) is case-sensitive."""
_WORD = re.compile(r"[A-Za-zµ]+")


def _symbols(word: str) -> bool:
    """Whether ``word`` is one or more SI symbols, each maybe prefixed (``N``, ``kN``, ``Nm``)."""
    if word in _SI_SYMBOLS:
        return True
    for prefix in ("", *_SI_PREFIXES):
        for symbol in _SI_SYMBOLS:
            head = prefix + symbol
            if word.startswith(head) and len(head) < len(word) and _symbols(word[len(head) :]):
                return True
    return False


def _case_matters(name: str) -> bool:
    """Whether a table name's meaning could change with its case: one of its words is a single
    letter (``m``, ``s``, ``N``), an SI prefix on an SI symbol (``mm``, ``kN``, ``MPa``) or SI
    symbols run together (``Nm``, which is ``nm`` in other capitals)."""
    for word in _WORD.findall(name):
        if len(word) == 1:
            return True
        if word in _SI_SYMBOLS:
            continue  # "Pa", "Hz", "mol": their other spellings pint knows are refused
        if any(word.startswith(p) and word[len(p) :] in _SI_SYMBOLS for p in _SI_PREFIXES):
            return True
        if _symbols(word):
            return True
    return False


@functools.cache
def case_insensitive_names() -> Mapping[str, str]:
    """The table names accepted in any capitals: lower-case spelling → the name in the table.

    Built from :data:`SYNONYMS` itself. A name is in it when every table name with the same
    lower case means the same unit (``cp`` and ``cP``, ``hz`` and ``Hz``; not ``mPa.s`` and
    ``MPa``) and no word of it is a single letter or an SI prefix on an SI symbol
    (:func:`_case_matters`: ``mm``, ``kN``, ``MPa``, ``kg``, ``N.m``, ``rad/s`` are not in it).
    :func:`unit_of` also refuses a spelling that pint knows as another unit (``PA``, ``Gal``).

    Returns
    -------
    Mapping of str to str
        E.g. ``{"gpm": "gpm", "klbf": "klbf", "ft": "ft", "cp": "cP", ...}``.
    """
    meanings: dict[str, set[str]] = {}
    for key, spelled in SYNONYMS.items():
        meanings.setdefault(key.lower(), set()).add(spelled)
    out: dict[str, str] = {}
    for key in SYNONYMS:
        folded = key.lower()
        if folded == key.upper() or len(meanings[folded]) > 1:
            continue  # nothing to fold (no letters), or an ambiguous lower case
        if any(_case_matters(k) for k in SYNONYMS if k.lower() == folded):
            continue
        out.setdefault(folded, key)
    return out


def _pint_knows(spelling: str) -> bool:
    """Whether pint reads ``spelling`` (exactly as written) as a unit."""
    try:
        ureg.parse_units(spelling)
    except Exception:  # noqa: BLE001 - any refusal means "not a unit pint knows"
        return False
    return True


@functools.lru_cache(maxsize=4096)
def _table_name(name: str) -> str | None:
    """The :data:`SYNONYMS` key a unit name is: exactly, without spaces, or in other capitals
    where :func:`case_insensitive_names` allows it (and pint does not know the spelling as
    another unit). None if it is none of these."""
    key = " ".join(name.split())
    for candidate in (key, key.replace(" ", "")):
        if candidate in SYNONYMS:
            return candidate
    folded = case_insensitive_names()
    for candidate in (key, key.replace(" ", "")):
        found = folded.get(candidate.lower())
        if found is None:
            continue
        written = _WORD.findall(candidate)
        table = _WORD.findall(found)
        if any(w != t and _pint_knows(w) for w, t in zip(written, table, strict=False)):
            return None  # "PA" is the petaampere, "Gal" the galileo: not pascal, gallon
        return found
    return None


def _unknown(name: str, part: str | None = None) -> InputError:
    """An unknown-unit error, pointing at a different case of a case-sensitive table name."""
    part = name if part is None else part
    same = sorted(k for k in SYNONYMS if k.lower() == " ".join(part.split()).lower() and k != part)
    hint = ""
    if same:
        hint = (
            f" ('{part}' is not {' or '.join(repr(k) for k in same)}: unit names whose case"
            " changes the meaning, such as mm/Mm, m/M, s/S, N/n, g/G, are case-sensitive)"
        )
    return InputError(f"unknown unit '{name}'{hint}")


_TOKEN = re.compile(r"^([A-Za-z°\"%#µ]+)(?:\^|\*\*)?(-?\d+)?$")


def unit_of(name: str) -> pint.Unit:
    """The pint unit for a unit name spelled as in the table.

    The name is looked up in :data:`SYNONYMS` (exactly, or in other capitals where
    :func:`case_insensitive_names` allows it: ``GPM``, ``KLBF``, ``CP``); failing that, it may
    be a product or quotient of such names with integer powers (``"lbf*s/ft^2"``, ``"kN.m"``,
    ``"m3/s"``). Nothing else is guessed (pint's plural and prefix guessing, which would read
    ``"fts"`` as feet, is not used).

    Parameters
    ----------
    name : str
        The unit name.

    Returns
    -------
    pint.Unit

    Raises
    ------
    InputError
        If the name is not made of known unit names.
    """
    table = _table_name(name)
    if table is not None:
        return _parse(SYNONYMS[table], name)
    compact = "".join(name.split())
    unit = ureg.dimensionless
    for i, part in enumerate(compact.split("/")):
        for factor in re.split(r"[*·.]", part):
            if factor == "1" and i == 0:
                continue
            match = _TOKEN.match(factor)
            if not factor or match is None:
                raise _unknown(name)
            found = _table_name(match.group(1))
            if found is None:
                raise _unknown(name, match.group(1))
            base = _parse(SYNONYMS[found], name) ** int(match.group(2) or 1)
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


_DENOMINATOR = 10**6
"""Largest denominator of a ratio in a unit definition (``foot = yard / 3``, 1/180 of π)."""


@functools.cache
def _definition_value(scale: float) -> Fraction:
    """The exact number a unit definition's float stands for: the decimal it was written as
    (``0.9144``, ``64.79891``: the float's shortest repr, at most 15 digits) or a ratio of
    small whole numbers (``1/3``, ``1/36``) when it rounds to exactly this float; else the
    float's own binary value (π)."""
    exact = Fraction(scale)
    if scale == 0 or not math.isfinite(scale):
        return exact
    text = repr(scale)
    digits = text.lower().split("e")[0].replace("-", "").replace(".", "").strip("0")
    if len(digits) <= 15:
        return Fraction(text)
    ratio = exact.limit_denominator(_DENOMINATOR)
    return ratio if float(ratio) == scale else exact


@functools.cache
def _root_scale(name: str) -> Fraction:
    """A pint unit name's size in pint's root units, exactly, from its definition chain
    (pound = 7000 grain, grain = 64.79891 mg, foot = yard / 3, yard = 0.9144 m ...).

    Raises
    ------
    ValueError
        For a unit that is not a plain multiple (an offset or logarithmic unit).
    """
    definition = ureg._units[ureg.get_name(name)]
    if definition.is_base or name.startswith("["):
        return Fraction(1)
    if type(definition.converter).__name__ != "ScaleConverter":
        raise ValueError(f"{name} is not a multiple of its reference")
    scale = _definition_value(float(definition.converter.scale))
    for part, power in (definition.reference or {}).items():
        if part.startswith("["):
            continue
        if float(power) != int(power):
            raise ValueError(f"{name}: a fractional power")
        scale *= _root_scale(part) ** int(power)
    return scale


@functools.cache
def _exact_factor(unit: pint.Unit, target: pint.Unit) -> Fraction | float:
    """The factor from ``unit`` to ``target``, exact from the units' definitions
    (:func:`_root_scale`), or pint's float where that cannot be formed or disagrees with pint
    beyond round-off.

    Raises
    ------
    pint.errors.DimensionalityError
        The units do not convert.
    """
    approximate = float(Q_(1.0, unit).to(target).magnitude)
    factor = Fraction(1)
    try:
        for container, sign in ((unit, 1), (target, -1)):
            for part, power in container._units.items():
                if float(power) != int(power):
                    return approximate
                factor *= _root_scale(part) ** (sign * int(power))
    except (AttributeError, KeyError, TypeError, ValueError, ZeroDivisionError, RecursionError):
        return approximate
    except pint.errors.PintError:
        return approximate
    if approximate == 0 or abs(float(factor) / approximate - 1.0) > 1e-12:
        return approximate
    return factor


def _times(number: Fraction | float, factor: Fraction | float) -> float:
    """``number × factor`` rounded once to a float (inf where it overflows)."""
    if isinstance(number, Fraction) and isinstance(factor, Fraction):
        product = number * factor
        try:
            return float(product)
        except OverflowError:
            return math.inf if product > 0 else -math.inf
    return float(number) * float(factor)


def _is_angular(unit: pint.Unit) -> bool:
    """True when a unit counts an angle (rad, deg, turn): pint takes the radian as
    dimensionless, so this is read from the unit's root units, not its dimension."""
    return "radian" in ureg.get_root_units(unit)[1]._units


def _angle_power(unit: pint.Unit) -> int:
    """How many times a unit counts an angle: 1 for rad, deg, rev/min, deg/100ft; -1 for
    N·m/rad; 0 for m, %, ft/ft. pint takes the radian as dimensionless, so this is read from
    the unit's root units, not its dimension."""
    return int(ureg.get_root_units(unit)[1]._units.get("radian", 0))


def _is_rate(unit: pint.Unit) -> bool:
    return dict(unit.dimensionality) == {"[time]": -1}


def _angles_differ(source: pint.Unit, target: pint.Unit) -> bool:
    """True when ``source`` cannot stand for ``target`` because one counts angles and the
    other does not: ``20 deg`` is no friction factor, ``90 %`` or ``45 ft/ft`` no angle,
    ``3 1/100ft`` no dogleg. Allowed: the same angle count; rates, where a cycle is a turn
    (:func:`_cycle_factor`: Hz and rpm); and a unit without the radian of a per-radian target
    (``N·m`` for a torsional stiffness in N·m/rad: the radian is implied)."""
    have, want = _angle_power(source), _angle_power(target)
    if have == want or (_is_rate(source) and _is_rate(target)):
        return False
    return not (want < 0 and have == 0)


def _angle_mismatch(unit_name: str, source: pint.Unit, target: pint.Unit, what: str) -> str:
    """The message of :func:`_angles_differ`: what the unit is and what is expected."""
    if _angle_power(target) == 0 and not _is_dimensionless(target):
        return f"'{excerpt(unit_name)}' counts an angle, but {what} does not ({target:~})"
    if _angle_power(target) == 0:
        return (
            f"'{excerpt(unit_name)}' counts an angle, but {what} is not an angle (write a plain "
            "number, or a ratio such as %)"
        )
    if _angle_power(target) == 1 and not _angle_power(source):
        expected = "an angle unit (deg, rad)" if _is_dimensionless(target) else f"{target:~}"
        return f"'{excerpt(unit_name)}' is not an angle unit; {what} takes {expected}"
    return f"'{excerpt(unit_name)}' does not count angles as {what} does ({target:~})"


def _kind_words(kind: str) -> str:
    """A quantity kind as a message names it: ``an angle``, ``a dimensionless number``,
    ``a mass per length``."""
    words = {"dimensionless": "dimensionless number", "wob": "weight on bit"}.get(
        kind, kind.replace("_", " ")
    )
    return ("an " if words[0] in "aeiou" else "a ") + words


def _is_dimensionless(unit: pint.Unit) -> bool:
    return not dict(unit.dimensionality)


def angle_factor(unit_text: str) -> float:
    """Degrees per one ``unit_text`` of an angle (``deg`` 1, ``rad`` 57.3, ``rev`` 360).

    For a reader of angle columns (survey headers ``Inc[deg]``): a unit that is not an angle
    (``%``, ``ft/ft``, ``1``, which pint takes for radians since the radian is dimensionless)
    is refused.

    Parameters
    ----------
    unit_text : str
        The unit name as written.

    Returns
    -------
    float
        The number of degrees in one unit [deg].

    Raises
    ------
    InputError
        An unknown unit, or one that is not an angle.
    """
    return convert(1.0, unit_text, "deg")


_EXCERPT = 40
"""Longest piece of a user's text shown in a message (then ``...``)."""


def excerpt(value: object) -> str:
    """A value for an error message: a number with at most 6 significant digits (``inf``,
    ``1e+300``, never ``np.float64(inf)``), a whole number of at most 15 digits as written
    (longer ones by their size), a text on one line cut to 40 characters with runs of more than
    15 digits shortened (``111111...(300 digits)``). Numbers as
    :func:`drillwave.errors.format_value` writes them; texts unquoted.

    Parameters
    ----------
    value : object
        What the user wrote or what it became.

    Returns
    -------
    str
    """
    if isinstance(value, str):
        digits = _LONG_DIGITS.sub(lambda m: f"{m.group()[:6]}...({len(m.group())} digits)", value)
        return _one_line(digits, _EXCERPT)
    return format_value(value, _EXCERPT)


_LONG_DIGITS = re.compile(r"\d{16,}")


def _cycle_factor(source: pint.Unit, target: pint.Unit) -> float:
    """What pint's conversion between two rates must be multiplied by so that a cycle is a turn
    (2π rad): 1 Hz is 1 rev/s = 2π rad/s, never 1 rad/s. 1 where both or neither count angles,
    or where the units are not rates (1/[time])."""
    rate = {"[time]": -1}
    if dict(source.dimensionality) != rate or dict(target.dimensionality) != rate:
        return 1.0
    angular_source, angular_target = _is_angular(source), _is_angular(target)
    if angular_source and not angular_target:
        return 1.0 / (2.0 * math.pi)
    if angular_target and not angular_source:
        return 2.0 * math.pi
    return 1.0


def _exact_number(value: float) -> Fraction | float:
    """A finite number as the exact fraction of its value (ints and floats alike)."""
    if isinstance(value, int) or math.isfinite(value):
        return Fraction(value)
    return value


def convert(value: float, from_unit: str, to_unit: str) -> float:
    """Convert a plain number between two unit names (both looked up by :func:`unit_of`).

    Exact where the units' definitions are (``convert(1, "ft", "m")`` is 0.3048).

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
    source, target = unit_of(from_unit), unit_of(to_unit)
    try:
        factor = _exact_factor(source, target)
    except pint.errors.DimensionalityError as exc:
        raise InputError(f"cannot convert '{excerpt(from_unit)}' to '{excerpt(to_unit)}'") from exc
    if _angles_differ(source, target):
        raise InputError(
            f"cannot convert '{excerpt(from_unit)}' to '{excerpt(to_unit)}': "
            + _angle_mismatch(from_unit, source, target, f"'{excerpt(to_unit)}'")
        )
    cycles = _cycle_factor(source, target)
    if isinstance(value, bool) or not isinstance(value, int | float):
        return float(Q_(value, source).to(target).magnitude) * cycles
    if cycles != 1.0:
        return float(_times(_exact_number(value), factor)) * cycles
    return _times(_exact_number(value), factor)


def to_si(value: object, kind: str, system: str = "si", *, finite: bool = True) -> float:
    """Convert a case-file quantity to the SI unit of its kind.

    Parameters
    ----------
    value : float, int or str
        A bare number (taken in the default unit of ``kind`` in ``system``, see
        :data:`DEFAULT_UNITS`) or a string ``"<number> <unit>"`` such as ``"19.5 lb/ft"``; the
        number may be a whole number and a fraction (``"8-1/2 in"``, ``"2 13/16 in"``,
        ``"5/8 in"``).
    kind : str
        The quantity kind: ``length``, ``diameter``, ``force``, ``density``, ``torque`` ...
    system : {'oilfield', 'si'}
        The case's unit system, for bare numbers.
    finite : bool
        Refuse a value that overflows in SI (``"1e300 GPa"``); False returns it as ±inf for
        a caller that words the refusal itself (the physical ranges of a case).

    Returns
    -------
    float
        The value in SI (angles in radians, rotary speeds in rad/s, frequencies in Hz), exact
        where the unit's definition is (module docstring).

    Raises
    ------
    InputError
        On an unknown unit, a unit of the wrong dimension, a malformed fraction, or a value
        that is not a number.
    """
    if system not in DEFAULT_UNITS:
        raise InputError(f"unit system '{system}' is not one of oilfield, si")
    if isinstance(value, bool):
        raise InputError(f"expected a number or a quantity with unit, got {excerpt(value)}")
    number: Fraction | float
    if isinstance(value, int | float):
        if isinstance(value, float) and not math.isfinite(value):
            raise InputError(f"value {excerpt(value)} is not finite")
        number, unit_name = _exact_number(value), DEFAULT_UNITS[system][kind]
    elif isinstance(value, str):
        number, unit_name = _split(value)
        unit_name = unit_name or DEFAULT_UNITS[system][kind]
    else:
        raise InputError(f"expected a number or a quantity with unit, got {excerpt(value)!r}")
    if isinstance(number, float) and not math.isfinite(number):
        raise InputError(f"value {excerpt(value)!r} is not finite")
    unit = unit_of(unit_name)
    target = _si_unit(kind)
    what = _kind_words(kind)
    written = f"'{excerpt(value)}'" if isinstance(value, str) else f"{excerpt(value)} {unit_name}"
    # pint takes the radian as dimensionless, so it would read 1 Hz as 1 rad/s and 1 rev/s as
    # 2π Hz. A cycle is 2π rad: any rate that counts angles (rpm, rev/s, deg/s, rad/s) and any
    # that counts cycles (Hz, cps, 1/s) convert into each other through 2π.
    cycles = _cycle_factor(unit, target)
    if cycles != 1.0:
        si = float(Q_(float(number), unit).to(target).magnitude) * cycles
    else:
        try:
            factor = _exact_factor(unit, target)
        except pint.errors.DimensionalityError:
            expected = (
                "a plain number or a ratio such as %"
                if kind == "dimensionless"
                else (f"something convertible to {target:~}")
            )
            raise InputError(
                f"unit '{excerpt(unit_name)}' of {written} is not a "
                f"{kind.replace('_', ' ')} unit (expected {expected})"
            ) from None
        # The radian is dimensionless to pint: an angle and a plain number are told apart by
        # how many times the unit counts an angle (Shor's friction factor is no 20 deg).
        if _angles_differ(unit, target):
            raise InputError(f"{written}: " + _angle_mismatch(unit_name, unit, target, what))
        si = _times(number, factor)
    if finite and not math.isfinite(si):
        raise InputError(
            f"{written} is too large: it overflows in SI ({_si_unit(kind):~})"
            if kind != "dimensionless"
            else f"{written} is too large: it overflows"
        )
    return si


def from_si(value, kind: str, unit_name: str):
    """Convert an SI value (number or array) of ``kind`` to ``unit_name`` (for output).

    A cycle is a turn (2π rad) here too: ``from_si(1.0, "frequency", "rpm")`` is 60.

    Parameters
    ----------
    value : float or ndarray
        In the SI unit of ``kind`` (Hz for ``frequency``, rad/s for ``angular_velocity``).
    kind : str
        Its kind.
    unit_name : str
        The unit to show it in.
    """
    source, target = _si_unit(kind), unit_of(unit_name)
    factor = Q_(1.0, source).to(target).magnitude * _cycle_factor(source, target)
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
