"""Schema errors as a user reads them: the field path as written (``string[2].id``), the bound
in the unit a bare number means in the case's unit system and the value as typed
(``must be >= 0 ft, got -10``)."""

from __future__ import annotations

from typing import Any

import pydantic
from pydantic import BaseModel

from drillwave.case.quantities import _SI
from drillwave.errors import InputError
from drillwave.units import DEFAULT_UNITS, excerpt, from_si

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


def _field_kind(loc: tuple, model: Any) -> str | None:
    """The quantity kind of the field of ``model`` (the case schema) at a pydantic location
    (``('string', 2, 'length')`` → ``length``); None where the field is not a quantity or cannot
    be told."""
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


def _message(err: dict, data: Any = None, units: str = "si", model: Any = None) -> str:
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
        return f"'{excerpt(err.get('input'))}' is not allowed: {msg.lower()}"
    if kind in ("model_type", "dict_type", "model_attributes_type"):
        return f"expected a mapping of fields (name: value), got {_written(err.get('input'))}"
    if kind == "list_type":
        return f"expected a list ([a, b, ...]), got {_written(err.get('input'))}"
    if kind in ("float_type", "float_parsing", "int_type", "int_parsing", "string_type"):
        what = {"f": "a number", "i": "a whole number", "s": "a text"}[kind[0]]
        return f"expected {what}, got {_written(err.get('input'))}"
    if kind in ("bool_type", "bool_parsing"):
        return f"expected true or false, got {_written(err.get('input'))}"
    if kind == "finite_number":
        return f"expected a finite number, got {_written(err.get('input'))}"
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
        quantity = None if model is None else _field_kind(tuple(err.get("loc", ())), model)
        written = _MISSING if data is None else _written_at(data, tuple(err.get("loc", ())))
        if quantity is not None and isinstance(limit, int | float) and not isinstance(limit, bool):
            bound = _in_case_units(limit, quantity, units)
            if isinstance(written, _SI) or written is _MISSING:  # SI already: say it in units
                shown = (
                    _in_case_units(given, quantity, units)
                    if isinstance(given, float)
                    else _written(given)
                )
            else:
                shown = _written(written)
            return f"must be {op} {bound}, got {shown}"
        # A zero or whole-number limit (counts such as lobes) needs no unit; others are SI.
        unit = "" if limit == 0 or isinstance(limit, int) else " (in SI units)"
        return f"must be {op} {excerpt(limit)}{unit}, got {_written(given)}"
    return msg


def _written(value: Any) -> str:
    """A value as a message shows it: numbers with at most 6 significant digits, text quoted
    and cut short (:func:`drillwave.units.excerpt`), a mapping or list by its kind."""
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list | tuple):
        return "a list"
    if isinstance(value, str):
        return f"'{excerpt(value)}'"
    return excerpt(value)


def _validation_problems(
    exc: pydantic.ValidationError,
    source: str,
    data: Any = None,
    units: str = "si",
    model: Any = None,
) -> list[InputError]:
    """Every error pydantic found, as InputErrors naming the field (duplicates dropped), their
    bounds and values in the case's units (``data``: the mapping as written; ``model``: the
    schema the fields belong to, the case's)."""
    problems: list[InputError] = []
    seen: set[tuple[str, str]] = set()
    members: dict[str, int] = {}  # field path -> its problem, for the members of a union
    for err in exc.errors():
        where, message = _format_loc(err["loc"]), _message(err, data, units, model)
        if (where, message) in seen:
            continue
        seen.add((where, message))
        union = bool(err["loc"]) and _is_member_marker(err["loc"][-1])
        if union and where in members:  # `str | int`: one line, every alternative said
            index = members[where]
            joined = f"{problems[index].message}; or {message}"
            problems[index] = InputError(joined, file=source, where=where or None)
            continue
        if union:
            members[where] = len(problems)
        problems.append(InputError(message, file=source, where=where or None))
    return problems


def _is_member_marker(part: Any) -> bool:
    """Whether a location part is pydantic's name of a union member (``str``,
    ``function-before[...]``) rather than a field."""
    return isinstance(part, str) and ("[" in part or part in _PYDANTIC_LOC_PARTS)
