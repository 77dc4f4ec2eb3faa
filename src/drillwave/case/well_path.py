"""The well path of a case: a plan's quantities in SI (:func:`plan_in_si`), the path of a
plan or of station rows (:func:`planned_path`), and the path a case is placed against at load,
a survey file included (:func:`_well_path`). Every quantity is checked against its physical
range (:func:`drillwave.case.quantities.check_physical_range`)."""

from __future__ import annotations

import math
from pathlib import Path

from drillwave.case.quantities import check_physical_range
from drillwave.errors import InputError, InputErrors
from drillwave.units import DEFAULT_UNITS, excerpt, to_si


def _well_path(well, units: str, source: str, base_dir: str | None):
    """The well path of a validated ``well`` section (a plan, stations or the survey file,
    read relative to ``base_dir``) and the problems found making it: ``(survey or None,
    problems)``. A survey file is read only with a ``base_dir`` (a case loaded from a file, or
    :func:`case_from_mapping` told where relative paths start); without one it is read where
    it is used."""
    try:
        survey = planned_path(well, units, source)
        if survey is None and base_dir is None:
            return None, []  # a mapping without a folder: its survey file is read at use
        if survey is None:
            from drillwave.io.surveys import read_survey

            path = Path(well.survey)
            if not path.is_absolute() and base_dir is not None:
                path = Path(base_dir) / path
            try:
                survey = read_survey(path, depth_unit=well.depth_unit)
            except InputError as exc:
                raise exc.located(file=str(path)) from None
    except InputErrors as exc:
        return None, list(exc.problems)
    except InputError as exc:
        return None, [exc]
    return survey, []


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
    plan_type = (plan or {}).get("type")
    if plan_type is not None and not isinstance(plan_type, str):
        raise InputError(
            f"a plan's type is a name (vertical, build_and_hold, horizontal, s_shaped), got "
            f"{'a mapping' if isinstance(plan_type, dict) else excerpt(plan_type)}",
            file=source,
            where="well.plan.type",
        )
    out: dict = {}
    for key, value in (plan or {}).items():
        kind = kind_of.get(key)
        if kind is None:
            out[key] = value
            continue
        try:
            si = check_physical_range(to_si(value, kind, units, finite=False), kind, units, value)
        except InputError as exc:
            raise InputError(exc.message, file=source, where=f"well.plan.{key}") from None
        if kind == "length":
            out[key] = si
        elif kind == "angle":
            out[key] = math.degrees(si)
        else:
            out[key] = math.degrees(si) * 30.0
    return out


def planned_path(well, units: str, source: str = "<case>"):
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
        for i, row in enumerate(rows):
            for column, (name, kind, si) in enumerate(
                (
                    ("MD", "length", row[0] * factor),
                    ("inclination", "angle", math.radians(row[1])),
                    ("azimuth", "angle", math.radians(row[2])),
                )
            ):
                try:
                    check_physical_range(si, kind, units, row[column])
                except InputError as exc:
                    raise InputError(
                        f"{name} {exc.message}", file=source, where=f"well.stations[{i}]"
                    ) from None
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


def _path_problems(well, units: str, source: str) -> list[InputError]:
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
