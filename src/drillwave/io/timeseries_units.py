"""Units of time-series columns: the name endings and LAS mnemonics that carry a unit, and
the SI unit a signal's unit converts to (:mod:`drillwave.io.timeseries`)."""

from __future__ import annotations

import math

from drillwave.errors import InputError
from drillwave.units import convert, unit_of, ureg

SUFFIX_UNITS: dict[str, str] = {
    "_s": "s",
    "_ms": "ms",
    "_rpm": "rpm",
    "_rad_s": "rad/s",
    "_nm": "N*m",
    "_knm": "kN*m",
    "_ftlbf": "ft*lbf",
    "_n": "N",
    "_kn": "kN",
    "_m_s2": "m/s^2",
    "_m_s": "m/s",
    "_m": "m",
}
"""Name endings that carry a unit (drillwave's JSON and CSV keys), longest match first."""

LAS_UNITS: dict[str, str] = {
    "S": "s",
    "SEC": "s",
    "MS": "ms",
    "MSEC": "ms",
    "MIN": "min",
    "RPM": "rpm",
    "RAD/S": "rad/s",
    "N.M": "N.m",
    "NM": "N.m",
    "KN.M": "kN.m",
    "KNM": "kN.m",
    "FT.LBF": "ft.lbf",
    "FT-LBF": "ft.lbf",
    "FTLBF": "ft.lbf",
    "LBF.FT": "ft.lbf",
    "FT.LB": "ft.lbf",
    "KFT.LBF": "kft-lbf",
    "N": "N",
    "KN": "kN",
    "LBF": "lbf",
    "KLBF": "klbf",
    "HZ": "Hz",
}
"""LAS unit mnemonics (written in capitals) → drillwave unit names; others go to
:func:`drillwave.units.unit_of` as written."""

_SI_TARGETS = (
    ("[time]", False, "s"),
    ("1 / [time]", True, "rad/s"),
    ("1 / [time]", False, "Hz"),
    ("[length] ** 2 * [mass] / [time] ** 2", False, "N*m"),
    ("[length] * [mass] / [time] ** 2", False, "N"),
    ("[length]", False, "m"),
    ("[length] / [time]", False, "m/s"),
    ("[length] / [time] ** 2", False, "m/s^2"),
    ("[mass] / [length] / [time] ** 2", False, "Pa"),
    ("", True, "rad"),
    ("", False, "1"),
)
"""(pint dimensionality, counts an angle, SI unit) a signal's unit is converted to."""


def si_unit(unit: str) -> str:
    """The SI unit a signal in ``unit`` is converted to (``rpm`` → ``rad/s``, ``ft.lbf`` →
    ``N*m``, ``ms`` → ``s``).

    Parameters
    ----------
    unit : str
        A unit name drillwave knows (:func:`drillwave.units.unit_of`).

    Returns
    -------
    str

    Raises
    ------
    InputError
        An unknown unit, or one of no quantity a signal is measured in.
    """
    u = unit_of(unit)
    angular = "radian" in str(ureg.get_root_units(u)[1])
    for dimensionality, counts_angle, target in _SI_TARGETS:
        same = u.dimensionality == ureg.get_dimensionality(dimensionality or "dimensionless")
        if same and (counts_angle == angular or dimensionality == "[time]"):
            return target
    raise InputError(
        f"unit '{unit}' is not a unit of time, speed, torque, force, length, velocity, "
        "acceleration or pressure"
    )


def unit_text(unit: str, las: bool) -> str:
    """A column's unit as drillwave spells it: a LAS mnemonic through :data:`LAS_UNITS`.

    Parameters
    ----------
    unit : str
        The unit as the file writes it.
    las : bool
        Whether the file is a LAS file (capitals such as ``S``, ``RPM``, ``FT.LBF``).

    Returns
    -------
    str
    """
    return LAS_UNITS.get(unit.strip().upper(), unit) if las else unit


def same_unit(a: str, b: str, las: bool) -> bool:
    """Whether two unit names are the same unit (``N.m`` and ``N*m``).

    Parameters
    ----------
    a, b : str
        Unit names.
    las : bool
        Whether they come from a LAS file (:func:`unit_text`).

    Returns
    -------
    bool
        False also when either is unknown or they do not convert.
    """
    try:
        return math.isclose(convert(1.0, unit_text(a, las), unit_text(b, las)), 1.0)
    except InputError:
        return False


__all__ = ["LAS_UNITS", "SUFFIX_UNITS", "si_unit"]
