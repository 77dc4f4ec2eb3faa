"""Planned well paths: vertical, build-and-hold (J), horizontal and S-shaped.

Every plan is a sequence of straight holds and constant-rate builds/drops in one vertical plane
(fixed azimuth). A constant build rate in a vertical plane is a circular arc, which the minimum
curvature method represents exactly, so each plan is returned as a :class:`Survey` whose
stations lie every ``step_m`` of MD (multiples of ``step_m`` from the surface) *plus* the
section boundaries (kickoff, end of build, start and end of drop), so that no interval straddles
two sections. MD in metres, angles in degrees, build rates in deg/30 m.

Build radius: ``R = 30 m / rate[rad]``; over a build from inclination θ₁ to θ₂ the TVD grows by
``R (sin θ₂ − sin θ₁)`` and the horizontal displacement by ``R (cos θ₁ − cos θ₂)``.
"""

from __future__ import annotations

import inspect
import math
import re
from collections.abc import Mapping

import numpy as np

from drillwave.errors import InputError, format_value
from drillwave.limits import MAX_MEASURED_DEPTH_M, MAX_STATIONS, check_size
from drillwave.units import from_si, to_si
from drillwave.well.survey import Survey, survey_from_stations


def _check(
    name: str,
    value,
    *,
    positive=False,
    nonnegative=False,
    low=None,
    high=None,
    file=None,
    where=None,
) -> float:
    """A finite float obeying the stated rule, else InputError naming ``name``."""
    if isinstance(value, bool) or not isinstance(value, int | float | np.floating | np.integer):
        raise InputError(
            f"{name} must be a number, got {format_value(value)}", file=file, where=where
        )
    x = float(value)
    if not math.isfinite(x):
        raise InputError(
            f"{name} must be finite, got {format_value(value)}", file=file, where=where
        )
    if positive and not x > 0:
        raise InputError(f"{name} must be > 0, got {x:g}", file=file, where=where)
    if nonnegative and not x >= 0:
        raise InputError(f"{name} must be >= 0, got {x:g}", file=file, where=where)
    if low is not None and x < low or high is not None and x > high:
        raise InputError(
            f"{name} must be in [{low:g}, {high:g}], got {x:g}", file=file, where=where
        )
    return x


def _profile(
    kind: str,
    sections,
    total_depth_m: float,
    azimuth_deg: float,
    step_m: float,
    file=None,
    where=None,
) -> Survey:
    """Survey of a piecewise-linear inclination profile.

    ``sections`` are ``(md_start, md_end, inc_start, inc_end)`` in order from the surface;
    inclination is linear in MD inside each (a circular arc at fixed azimuth).
    """
    bounds = [0.0] + [s[1] for s in sections]
    k_max = math.ceil(total_depth_m / step_m)  # bounded by _check_size before
    grid = np.arange(0, k_max + 1) * step_m
    grid = grid[grid < total_depth_m]
    md = np.unique(np.concatenate([grid, bounds, [total_depth_m]]))
    md = md[md <= total_depth_m]
    keep = np.concatenate([[True], np.diff(md) > 1e-9 * (1.0 + md[1:])])
    md = md[keep]
    md[-1] = total_depth_m
    starts = np.array([s[0] for s in sections])
    ends = np.array([s[1] for s in sections])
    inc0 = np.array([s[2] for s in sections])
    inc1 = np.array([s[3] for s in sections])
    j = np.clip(np.searchsorted(ends, md, side="left"), 0, len(sections) - 1)
    span = ends[j] - starts[j]
    frac = np.where(span > 0, (md - starts[j]) / np.where(span > 0, span, 1.0), 1.0)
    inc = inc0[j] + np.clip(frac, 0.0, 1.0) * (inc1[j] - inc0[j])
    # exact section-boundary inclinations
    for s in sections:
        inc = np.where(md == s[1], s[3], inc)
    azi = np.full_like(md, azimuth_deg)
    return survey_from_stations(
        md, inc, azi, source=f"<plan:{kind}>", file=file, where=where or "plan"
    )


def _rate_length(delta_deg: float, rate_deg_per_30m: float) -> float:
    """MD [m] a build of ``delta_deg`` takes at ``rate_deg_per_30m``."""
    rate_rad_per_m = to_si(rate_deg_per_30m, "dogleg", "si")  # bare number: deg/30 m
    return math.radians(abs(delta_deg)) / rate_rad_per_m


def _shown(value_m: float, unit: str) -> str:
    """A length for an error message in ``unit``."""
    return f"{from_si(value_m, 'length', unit):.6g} {unit}"


_LABELS = {
    "kickoff_md_m": "kickoff MD",
    "build_length_m": "build length",
    "lateral_length_m": "lateral length",
    "hold_length_m": "hold length",
}

MIN_TOTAL_DEPTH_M = 1e-3
"""Shallowest total depth a plan may have [m] (1 mm): below it the first and last stations
cannot be told apart."""


def _check_size(
    total_depth_m: float,
    step_m: float,
    n_sections: int,
    length_unit: str,
    depth_parameter: str = "total_depth_m",
    label: str | None = None,
) -> None:
    """Refuse a plan too deep, too shallow or with too many stations, before any array is made.

    The stations are the multiples of ``step_m`` above the total depth plus the section ends:
    ``total_depth / step + sections + 1`` (:data:`drillwave.limits.MAX_STATIONS`). The error
    names ``depth_parameter`` for a depth out of range and ``step_m`` for too many stations.
    """
    label = label or _LABELS.get(depth_parameter, "total depth")
    if total_depth_m > MAX_MEASURED_DEPTH_M:
        raise InputError(
            f"{label} {_shown(total_depth_m, length_unit)} is deeper than the "
            f"{_shown(MAX_MEASURED_DEPTH_M, length_unit)} a plan may reach",
            where=depth_parameter,
        )
    if total_depth_m < MIN_TOTAL_DEPTH_M:
        raise InputError(
            f"total depth {_shown(total_depth_m, length_unit)} is too small: a plan needs at "
            f"least {_shown(MIN_TOTAL_DEPTH_M, length_unit)} between its first and last station",
            where=depth_parameter,
        )
    check_size(
        total_depth_m / step_m + n_sections + 1,
        MAX_STATIONS,
        what=f"stations (total depth {_shown(total_depth_m, length_unit)} every "
        f"{_shown(step_m, length_unit)})",
        where="step_m",
        hint="use a larger step",
    )


def vertical_plan(total_depth_m: float, *, step_m: float = 30.0, length_unit: str = "m") -> Survey:
    """A vertical well to ``total_depth_m``.

    Parameters
    ----------
    total_depth_m : float
        Total measured depth [m], from 1 mm to :data:`drillwave.limits.MAX_MEASURED_DEPTH_M`.
    step_m : float
        Station spacing [m], > 0; at most :data:`drillwave.limits.MAX_STATIONS` stations.
    length_unit : str
        Unit of the lengths in error messages (``m``, ``ft``); the arguments stay SI.

    Returns
    -------
    Survey
    """
    td = _check("total_depth_m", total_depth_m, positive=True)
    step = _check("step_m", step_m, positive=True)
    _check_size(td, step, 1, length_unit)
    return _profile("vertical", [(0.0, td, 0.0, 0.0)], td, 0.0, step)


def build_and_hold_plan(
    kickoff_md_m: float,
    build_rate_deg_per_30m: float,
    hold_inclination_deg: float,
    total_depth_m: float,
    *,
    azimuth_deg: float = 0.0,
    step_m: float = 30.0,
    length_unit: str = "m",
) -> Survey:
    """A J-shaped well: vertical to the kickoff, constant build to the hold angle, hold to TD.

    Parameters
    ----------
    kickoff_md_m : float
        MD of the kickoff point [m], ≥ 0.
    build_rate_deg_per_30m : float
        Build rate [deg/30 m], > 0.
    hold_inclination_deg : float
        Inclination of the hold [deg], in (0, 180).
    total_depth_m : float
        Total MD [m], at or beyond the end of the build.
    azimuth_deg : float
        Azimuth of the well plane [deg].
    step_m : float
        Station spacing [m].
    length_unit : str
        Unit of the lengths in error messages (``m``, ``ft``); the arguments stay SI.

    Returns
    -------
    Survey
        End of build at ``kickoff + hold/rate · 30 m``.
    """
    kop = _check("kickoff_md_m", kickoff_md_m, nonnegative=True)
    rate = _check("build_rate_deg_per_30m", build_rate_deg_per_30m, positive=True)
    hold = _check("hold_inclination_deg", hold_inclination_deg, low=0.0, high=180.0)
    td = _check("total_depth_m", total_depth_m, positive=True)
    azi = _check("azimuth_deg", azimuth_deg)
    step = _check("step_m", step_m, positive=True)
    if hold <= 0 or hold >= 180:
        raise InputError(f"hold_inclination_deg must be in (0, 180), got {hold:g}")
    if kop > MAX_MEASURED_DEPTH_M:  # the kickoff itself is too deep, whatever TD says
        _check_size(kop, step, 3, length_unit, "kickoff_md_m")
    eob = kop + _rate_length(hold, rate)
    if td < eob:
        raise InputError(
            f"total_depth_m {_shown(td, length_unit)} ends inside the build, which ends at "
            f"{_shown(eob, length_unit)}; total depth must be at or beyond the end of the build"
        )
    _check_size(td, step, 3, length_unit)
    sections = [(0.0, kop, 0.0, 0.0), (kop, eob, 0.0, hold), (eob, td, hold, hold)]
    return _profile("build_and_hold", [s for s in sections if s[1] > s[0]], td, azi, step)


def horizontal_plan(
    kickoff_md_m: float,
    build_length_m: float,
    lateral_length_m: float,
    *,
    final_inclination_deg: float = 90.0,
    azimuth_deg: float = 0.0,
    step_m: float = 30.0,
    length_unit: str = "m",
) -> Survey:
    """A horizontal well: vertical to the kickoff, one constant build, then the lateral.

    Parameters
    ----------
    kickoff_md_m : float
        MD of the kickoff point [m], ≥ 0.
    build_length_m : float
        MD of the build section [m], > 0; the build rate is
        ``final_inclination / build_length · 30 m`` [deg/30 m].
    lateral_length_m : float
        MD of the lateral (hold at the final inclination) [m], ≥ 0.
    final_inclination_deg : float
        Inclination of the lateral [deg], in (0, 180); 90 is horizontal.
    azimuth_deg, step_m : float
        Azimuth of the well plane [deg]; station spacing [m].
    length_unit : str
        Unit of the lengths in error messages (``m``, ``ft``); the arguments stay SI.

    Returns
    -------
    Survey
        Total depth ``kickoff + build_length + lateral_length``, at most
        :data:`drillwave.limits.MAX_MEASURED_DEPTH_M`.
    """
    kop = _check("kickoff_md_m", kickoff_md_m, nonnegative=True)
    build = _check("build_length_m", build_length_m, positive=True)
    lateral = _check("lateral_length_m", lateral_length_m, nonnegative=True)
    final = _check("final_inclination_deg", final_inclination_deg, low=0.0, high=180.0)
    azi = _check("azimuth_deg", azimuth_deg)
    step = _check("step_m", step_m, positive=True)
    if final <= 0 or final >= 180:
        raise InputError(f"final_inclination_deg must be in (0, 180), got {final:g}")
    eob = kop + build
    td = eob + lateral
    longest = max(
        ("kickoff_md_m", kop),
        ("build_length_m", build),
        ("lateral_length_m", lateral),
        key=lambda item: item[1],
    )[0]
    _check_size(td, step, 3, length_unit, longest, "total depth (kickoff + build + lateral)")
    sections = [(0.0, kop, 0.0, 0.0), (kop, eob, 0.0, final), (eob, td, final, final)]
    return _profile("horizontal", [s for s in sections if s[1] > s[0]], td, azi, step)


def s_shaped_plan(
    kickoff_md_m: float,
    build_rate_deg_per_30m: float,
    hold_inclination_deg: float,
    hold_length_m: float,
    drop_rate_deg_per_30m: float,
    total_depth_m: float,
    *,
    final_inclination_deg: float = 0.0,
    azimuth_deg: float = 0.0,
    step_m: float = 30.0,
    length_unit: str = "m",
) -> Survey:
    """An S-shaped well: vertical, build, hold, drop to the final inclination, hold to TD.

    Parameters
    ----------
    kickoff_md_m : float
        MD of the kickoff point [m], ≥ 0.
    build_rate_deg_per_30m : float
        Build rate [deg/30 m], > 0.
    hold_inclination_deg : float
        Inclination of the tangent section [deg], in (0, 180).
    hold_length_m : float
        MD of the tangent section [m], ≥ 0.
    drop_rate_deg_per_30m : float
        Drop rate [deg/30 m], > 0.
    total_depth_m : float
        Total MD [m], at or beyond the end of the drop.
    final_inclination_deg : float
        Inclination after the drop [deg], in [0, hold inclination).
    azimuth_deg, step_m : float
        Azimuth of the well plane [deg]; station spacing [m].
    length_unit : str
        Unit of the lengths in error messages (``m``, ``ft``); the arguments stay SI.

    Returns
    -------
    Survey
    """
    kop = _check("kickoff_md_m", kickoff_md_m, nonnegative=True)
    build_rate = _check("build_rate_deg_per_30m", build_rate_deg_per_30m, positive=True)
    hold = _check("hold_inclination_deg", hold_inclination_deg, low=0.0, high=180.0)
    hold_len = _check("hold_length_m", hold_length_m, nonnegative=True)
    drop_rate = _check("drop_rate_deg_per_30m", drop_rate_deg_per_30m, positive=True)
    td = _check("total_depth_m", total_depth_m, positive=True)
    final = _check("final_inclination_deg", final_inclination_deg, low=0.0, high=180.0)
    azi = _check("azimuth_deg", azimuth_deg)
    step = _check("step_m", step_m, positive=True)
    if hold <= 0 or hold >= 180:
        raise InputError(f"hold_inclination_deg must be in (0, 180), got {hold:g}")
    if not final < hold:
        raise InputError(
            f"final_inclination_deg ({final:g}) must be smaller than "
            f"hold_inclination_deg ({hold:g}) for the drop"
        )
    for name, value in (("kickoff_md_m", kop), ("hold_length_m", hold_len)):
        if value > MAX_MEASURED_DEPTH_M:
            _check_size(value, step, 5, length_unit, name)
    eob = kop + _rate_length(hold, build_rate)
    sod = eob + hold_len
    eod = sod + _rate_length(hold - final, drop_rate)
    if td < eod:
        raise InputError(
            f"total_depth_m {_shown(td, length_unit)} ends before the end of the drop at "
            f"{_shown(eod, length_unit)}; total depth must be at or beyond it"
        )
    _check_size(td, step, 5, length_unit)
    sections = [
        (0.0, kop, 0.0, 0.0),
        (kop, eob, 0.0, hold),
        (eob, sod, hold, hold),
        (sod, eod, hold, final),
        (eod, td, final, final),
    ]
    return _profile("s_shaped", [s for s in sections if s[1] > s[0]], td, azi, step)


# ---------------------------------------------------------------------------------------------
# Case-file mapping
# ---------------------------------------------------------------------------------------------

# parameter: (kind for to_si, the names a case file may use for it)
PLAN_PARAMETERS: dict[str, tuple[str, tuple[str, ...]]] = {
    "total_depth_m": ("length", ("total_depth",)),
    "kickoff_md_m": ("length", ("kickoff_md", "kickoff")),
    "build_rate_deg_per_30m": ("dogleg", ("build_rate",)),
    "hold_inclination_deg": ("angle", ("hold_inclination",)),
    "build_length_m": ("length", ("build_length",)),
    "lateral_length_m": ("length", ("lateral_length",)),
    "final_inclination_deg": ("angle", ("final_inclination",)),
    "hold_length_m": ("length", ("hold_length",)),
    "drop_rate_deg_per_30m": ("dogleg", ("drop_rate",)),
    "azimuth_deg": ("angle", ("azimuth",)),
    "step_m": ("length", ("step",)),
}

_PLANS = {
    "vertical": (vertical_plan, ("total_depth_m",), ("step_m",)),
    "build_and_hold": (
        build_and_hold_plan,
        ("kickoff_md_m", "build_rate_deg_per_30m", "hold_inclination_deg", "total_depth_m"),
        ("azimuth_deg", "step_m"),
    ),
    "horizontal": (
        horizontal_plan,
        ("kickoff_md_m", "build_length_m", "lateral_length_m"),
        ("final_inclination_deg", "azimuth_deg", "step_m"),
    ),
    "s_shaped": (
        s_shaped_plan,
        (
            "kickoff_md_m",
            "build_rate_deg_per_30m",
            "hold_inclination_deg",
            "hold_length_m",
            "drop_rate_deg_per_30m",
            "total_depth_m",
        ),
        ("final_inclination_deg", "azimuth_deg", "step_m"),
    ),
}


def _si_value(parameter: str, value, *, file, where) -> float:
    """A mapping value in the parameter's unit: bare numbers are SI (m, deg, deg/30 m);
    strings with a unit (``"5000 ft"``, ``"3 deg/100ft"``) are converted."""
    kind = PLAN_PARAMETERS[parameter][0]
    if isinstance(value, bool) or not isinstance(value, int | float | str):
        raise InputError(
            f"must be a number (or a string with a unit), got {format_value(value)}",
            file=file,
            where=where,
        )
    if isinstance(value, int | float):
        x = float(value)
        if not math.isfinite(x):
            raise InputError(f"must be finite, got {format_value(value)}", file=file, where=where)
        return x
    try:
        si = to_si(value, kind, "si")
    except InputError as exc:
        raise exc.located(file=file, where=where) from None
    if kind == "length":
        return si
    if kind == "angle":
        return float(from_si(si, "angle", "deg"))
    return float(from_si(si, "dogleg", "deg/30m"))


def plan_from_mapping(
    mapping: Mapping, *, file: str | None = None, where: str = "well.plan", length_unit: str = "m"
) -> Survey:
    """A planned well from a case-file mapping.

    Parameters
    ----------
    mapping : mapping
        ``{"type": "vertical" | "build_and_hold" | "horizontal" | "s_shaped", ...}`` with the
        keyword arguments of the plan function (:func:`vertical_plan`,
        :func:`build_and_hold_plan`, :func:`horizontal_plan`, :func:`s_shaped_plan`). Keys may
        be written with or without their unit suffix (``kickoff_md_m`` or ``kickoff_md``).
        Bare numbers are SI: metres, degrees, deg/30 m; a string with a unit (``"5000 ft"``,
        ``"3 deg/100ft"``) is converted.
    file : str, optional
        Case file named in errors.
    where : str
        Field path of the mapping in errors.
    length_unit : str
        Unit of the lengths in the plan rules' error messages (the case's: ``ft`` or ``m``).

    Returns
    -------
    Survey

    Raises
    ------
    InputError
        Unknown or missing ``type``, unknown / missing / duplicated key, a value that is not a
        finite number, or a plan rule broken (e.g. total depth inside the build).
    """
    if not isinstance(mapping, Mapping):
        raise InputError(
            f"a plan must be a mapping with a 'type', got {format_value(mapping)}",
            file=file,
            where=where,
        )
    kind = mapping.get("type")
    if kind is None:
        raise InputError(f"missing 'type'; allowed: {', '.join(_PLANS)}", file=file, where=where)
    if kind not in _PLANS:
        raise InputError(
            f"unknown plan type {kind!r}; allowed: {', '.join(_PLANS)}",
            file=file,
            where=f"{where}.type",
        )
    function, required, optional = _PLANS[kind]
    allowed = required + optional
    alias_of = {}
    for parameter in allowed:
        alias_of[parameter] = parameter
        for alias in PLAN_PARAMETERS[parameter][1]:
            alias_of[alias] = parameter
    given: dict[str, float] = {}
    spelled: dict[str, str] = {}
    for key, value in mapping.items():
        if key == "type":
            continue
        parameter = alias_of.get(key)
        if parameter is None:
            raise InputError(
                f"unknown key {key!r} for a {kind} plan; allowed: "
                f"{', '.join(PLAN_PARAMETERS[p][1][0] for p in allowed)}",
                file=file,
                where=f"{where}.{key}",
            )
        if parameter in given:
            raise InputError(
                f"{key!r} and {spelled[parameter]!r} give the same parameter",
                file=file,
                where=f"{where}.{key}",
            )
        given[parameter] = _si_value(parameter, value, file=file, where=f"{where}.{key}")
        spelled[parameter] = key
    missing = [PLAN_PARAMETERS[p][1][0] for p in required if p not in given]
    if missing:
        raise InputError(
            f"missing {', '.join(missing)} (required for a {kind} plan)",
            file=file,
            where=f"{where}.{missing[0]}",
        )
    positional = [given.pop(p) for p in required]
    if "length_unit" in inspect.signature(function).parameters:
        given["length_unit"] = length_unit
    try:
        return function(*positional, **given)
    except InputError as exc:
        # The plan functions name their SI parameters; say it as the case file does.
        message = exc.message
        for parameter, name in spelled.items():
            message = re.sub(rf"\b{parameter}\b", name, message)
        field = exc.where
        for parameter, name in spelled.items():
            field = field.replace(parameter, name) if field else field
        raise InputError(
            message, file=exc.file or file, where=f"{where}.{field}" if field else where
        ) from None
