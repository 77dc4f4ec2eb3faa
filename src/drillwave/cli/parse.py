"""Command-line values to the SI arguments of the API.

Lengths on the command line are bare numbers in the **case's** length unit (ft for an oilfield
case) or quantities with a unit (``"900 m"``, ``"10300 FT"``, ``"8-1/2 in"``: read as a case
file's quantities are, :func:`drillwave.units.to_si`); lists are comma-separated; bit-rock
springs are ``name=stiffness`` items in the case's stiffness unit. The API takes SI numbers;
the parsers here are the only place that reads the case's unit system for a command-line value.

Every parser is a :class:`CaseParser` (made with :func:`case_parser`): the command line calls
it with the option's text and the loaded case (None for a verb without one) after argparse has
run. An :class:`~drillwave.errors.InputError` it raises without a file is reported under the
option (``error: <command line>:--bit-depths: ...``); one with a file (a case-file rule) as it
is. Every number read here is checked finite (``inf``, ``nan`` and overflowing text such as
``1e400`` are refused, quoting the text as typed); whole numbers are plain integers
(:func:`integer`). A parser that converts units (``converts=True``: lengths, stiffnesses) makes
the command line quote the text as typed in front of an API error about the value it set
(``(given '-5') ...``), because the API's message shows the converted SI value.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from drillwave.errors import MAX_PROBLEMS, InputError, problems_of
from drillwave.limits import MAX_FREQUENCIES, MAX_FREQUENCY_HZ, MIN_FREQUENCY_HZ, check_size

CLI = "<command line>"
"""The ``file`` of an error in a command-line option."""


def error_lines(error: InputError, limit: int = MAX_PROBLEMS) -> list[str]:
    """The lines the command line prints after ``error:`` for an input error: one per problem
    (``<file>[:<where>]: <what>``), at most ``limit``, then ``... and N more``.

    Parameters
    ----------
    error : InputError
        A single error, or :class:`drillwave.case.InputErrors` with several problems.
    limit : int
        How many problems to print at most (default :data:`drillwave.case.MAX_PROBLEMS`).

    Returns
    -------
    list of str
        Without the ``error:`` prefix.
    """
    problems = problems_of(error)
    lines = [problem.one_line() for problem in problems[:limit]]
    if len(problems) > limit:
        lines.append(f"... and {len(problems) - limit} more")
    return lines


@dataclass(frozen=True)
class CaseParser:
    """A parser of an option's text that needs the loaded case (its unit system).

    Attributes
    ----------
    function : callable
        ``function(text, case) -> value``.
    converts : bool
        The value is converted from the case's units to SI (the API's errors about it quote
        SI numbers, so the command line shows the text as typed with them).
    """

    function: Callable
    converts: bool = False

    def __call__(self, text: str, case):
        """Parse ``text`` for ``case``.

        Parameters
        ----------
        text : str
            The option's value as typed.
        case : drillwave.case.Case
            The verb's case.
        """
        return self.function(text, case)


def case_parser(function: Callable | None = None, *, converts: bool = False):
    """Mark ``function(text, case)`` as a parser that runs once the case is loaded.

    ``@case_parser`` or ``@case_parser(converts=True)``.

    Parameters
    ----------
    function : callable
        ``function(text, case) -> value``; raises InputError without a file on bad text.
    converts : bool
        See :attr:`CaseParser.converts`.

    Returns
    -------
    CaseParser
        Or, without ``function``, a decorator that makes one.
    """
    if function is None:
        return lambda f: CaseParser(f, converts=converts)
    return CaseParser(function, converts=converts)


MAX_LIST_ITEMS = 10_000
"""Most items of one comma-separated list (each is converted on its own; the API's limits,
such as :data:`drillwave.limits.MAX_BIT_DEPTHS`, are checked after)."""


def _items(text: str) -> list[str]:
    """The stripped comma-separated items of ``text``; an empty item or more than
    :data:`MAX_LIST_ITEMS` is an error (counted before anything is converted)."""
    count = text.count(",") + 1
    if count > MAX_LIST_ITEMS:
        raise InputError(
            f"{count} items is more than the {MAX_LIST_ITEMS} a list may have ({typed(text)})"
        )
    items = [item.strip() for item in text.split(",")]
    if any(not item for item in items):
        raise InputError(f"{typed(text)} has an empty item")
    return items


TYPED_CHARS = 40
"""Longest piece of an option's text an error quotes (then ``...`` and its end)."""


def typed(text: str, limit: int = TYPED_CHARS) -> str:
    """An option's text as an error quotes it: stripped, quoted, on one line (control
    characters escaped) and cut to about ``limit`` characters (``'3000,3001,...,7999'``), so
    that a 5,000-item list or a 4,300-digit number is not echoed whole.

    Parameters
    ----------
    text : str
        The text as typed.
    limit : int
        Longest excerpt [characters].

    Returns
    -------
    str
        ``'<excerpt>'``.
    """
    text = str(text).strip()
    text = "".join(c if c.isprintable() else repr(c)[1:-1] for c in text)
    if len(text) > limit:
        head = limit * 2 // 3
        text = f"{text[:head]}...{text[-(limit - head - 3) :]} ({len(text)} characters)"
    return f"'{text}'"


def _finite(text: str, what: str = "a number") -> float:
    """``float(text)``, refusing text that is not a number or not finite."""
    try:
        value = float(text)
    except ValueError:
        raise InputError(f"{typed(text)} is not {what}") from None
    if not math.isfinite(value):
        raise InputError(f"{typed(text)} is not a finite number")
    return value


def _quantity(item: str, kind: str, case) -> float:
    from drillwave.units import to_si

    try:
        value: object = float(item)
    except ValueError:
        value = item.strip()
    else:
        if not math.isfinite(value):
            raise InputError(f"{typed(item)} is not a finite number")
    try:
        si = to_si(value, kind, case.units)
    except InputError as exc:
        raise InputError(exc.message) from None
    if not math.isfinite(si):  # finite as typed, but overflows once converted
        raise InputError(f"{typed(item)} is too large: not finite in SI units")
    return si


@case_parser
def number(text: str, case=None) -> float:
    """One finite number (``"2.5"``, ``"1e3"``; not ``inf`` or ``nan``).

    Parameters
    ----------
    text : str
        The option's value.
    case : drillwave.case.Case, optional
        Not used (a plain number has no case unit).

    Returns
    -------
    float
    """
    return _finite(text)


def whole_number(maximum: int | None = None, why: str = "") -> CaseParser:
    """A parser of one whole number (``"500"``; not ``"2.5"`` or ``"1e3"``), at most
    ``maximum``.

    Parameters
    ----------
    maximum : int, optional
        The largest value allowed (the API checks the rest of the range).
    why : str
        Why, for the error (``"one frequency per RPM point"``).

    Returns
    -------
    CaseParser
    """

    def parse_whole(text: str, case=None) -> int:
        digits = text.strip().lstrip("+-").lstrip("0")
        if len(digits) > WHOLE_DIGITS and digits.isdigit():  # before int(): no 4,300-digit text
            limit = f"the {maximum} allowed" if maximum is not None else f"{WHOLE_DIGITS} digits"
            raise InputError(f"{typed(text)} is too large: more than {limit}")
        try:
            value = int(text)
        except ValueError:
            hint = ""
            try:
                number = float(text)
            except ValueError:
                number = None
            if number is not None and math.isfinite(number) and number.is_integer():
                hint = " (write it with digits only, without an exponent or a decimal point)"
            raise InputError(f"{typed(text)} is not a whole number{hint}") from None
        if maximum is not None and value > maximum:
            reason = f" ({why})" if why else ""
            raise InputError(f"{value} is more than the {maximum} allowed{reason}")
        return value

    return CaseParser(parse_whole)


WHOLE_DIGITS = 15
"""Most digits of a whole number on the command line (exact as a float: the API's range
checks convert it)."""

integer = whole_number()
"""One whole number of at most :data:`WHOLE_DIGITS` digits (the API checks its range)."""


def quantity(kind: str, *, to: str | None = None) -> CaseParser:
    """A parser of one quantity of ``kind``: a number with a unit in that dimension
    (``"5 klbf"``), or a bare number in the case's unit of ``kind``.

    Parameters
    ----------
    kind : str
        A kind of :data:`drillwave.units.DEFAULT_UNITS` (``force``, ``frequency``, ``angle``,
        ``angular_velocity``, ``damping_per_length`` ...).
    to : str, optional
        A unit to return the value in instead of SI (``"rpm"`` for an API argument in rpm).

    Returns
    -------
    CaseParser
    """

    def parse_quantity(text: str, case) -> float:
        if "," in text:
            raise InputError(f"give one value, not a list ({typed(text)})")
        value = _quantity(text, kind, case)
        if to is None:
            return value
        from drillwave.units import from_si

        return float(from_si(value, kind, to))

    return CaseParser(parse_quantity, converts=True)


def quantities(kind: str) -> CaseParser:
    """A parser of a comma-separated list of quantities of ``kind`` (see :func:`quantity`).

    Parameters
    ----------
    kind : str
        A kind of :data:`drillwave.units.DEFAULT_UNITS`.

    Returns
    -------
    CaseParser
    """

    def parse_quantities(text: str, case) -> list[float]:
        return [_quantity(item, kind, case) for item in _items(text)]

    return CaseParser(parse_quantities, converts=True)


@case_parser(converts=True)
def lengths(text: str, case) -> list[float]:
    """A comma-separated list of lengths [m] (bare numbers in the case's length unit).

    Parameters
    ----------
    text : str
        ``"8000,10000"`` or ``"2500 m, 3000 m"``.
    case : drillwave.case.Case
        Its ``units`` give the unit of bare numbers.

    Returns
    -------
    list of float
    """
    return [_quantity(item, "length", case) for item in _items(text)]


@case_parser(converts=True)
def length(text: str, case) -> float:
    """One length [m] (a bare number in the case's length unit, or ``"900 m"``).

    Parameters
    ----------
    text : str
        The option's value.
    case : drillwave.case.Case
        Its ``units`` give the unit of a bare number.

    Returns
    -------
    float
    """
    values = lengths(text, case)
    if len(values) != 1:
        raise InputError("give one length")
    return values[0]


@case_parser
def numbers(text: str, case=None) -> list[float]:
    """A comma-separated list of plain numbers (``"25,50,100"``).

    Parameters
    ----------
    text : str
        The option's value.
    case : drillwave.case.Case, optional
        Not used (plain numbers have no case unit).

    Returns
    -------
    list of float
        Each finite.
    """
    return [_finite(item, f"a number (in {typed(text)})") for item in _items(text)]


@case_parser(converts=True)
def stiffnesses(text: str, case) -> dict[str, float] | None:
    """``"soft=1e5,hard=1e7"`` to {name: N/m} (bare numbers in the case's stiffness unit).

    Parameters
    ----------
    text : str
        ``name=stiffness`` items, comma-separated; empty for the API's defaults.
    case : drillwave.case.Case
        Its ``units`` give the unit of bare numbers (lbf/in for an oilfield case).

    Returns
    -------
    dict of str to float, or None
        None for an empty text (the default formations).
    """
    if not text:
        return None
    out: dict[str, float] = {}
    if text.count(",") + 1 > MAX_LIST_ITEMS:
        _items(text)  # the count error
    for item in text.split(","):
        name, sep, value = item.partition("=")
        name = name.strip()
        if not sep or not name:
            raise InputError(f"{typed(item)} is not name=stiffness")
        if name in out:
            raise InputError(f"formation {typed(name)} is given twice; give each name once")
        out[name] = _quantity(value, "stiffness", case)
    return out


def sensor(values: Mapping[str, object]):
    """The ``sensor`` argument of ``spectra`` from ``--sensor`` or ``--sensor-md``.

    Parameters
    ----------
    values : mapping of str to object
        Flag → parsed value of the options given: ``--sensor`` (``bit`` or ``surface``) or
        ``--sensor-md`` (an MD [m]), not both.

    Returns
    -------
    str or float

    Raises
    ------
    InputError
        Both given (at ``--sensor-md``).
    """
    if "--sensor-md" in values and "--sensor" in values:
        raise InputError(
            "cannot be given with --sensor: give the sensor as --sensor bit|surface or as "
            "--sensor-md MD, not both",
            file=CLI,
            where="--sensor-md",
        )
    if "--sensor-md" in values:
        return values["--sensor-md"]
    return values.get("--sensor")


DEFAULT_FMIN_HZ = 0.5
DEFAULT_FMAX_HZ = 100.0
DEFAULT_DF_HZ = 0.1
"""A frequency grid given in part takes these for the options left out."""


def frequency_grid(values: Mapping[str, float]) -> np.ndarray:
    """The frequencies [Hz] of ``--fmin``, ``--fmax`` and ``--df`` (those left out default
    to 0.5, 100 and 0.1 Hz).

    Parameters
    ----------
    values : mapping of str to float
        Flag → value of the options given (at least one), each finite (:func:`number`).

    Returns
    -------
    ndarray
        ``fmin, fmin + df, ...`` up to ``fmax``.

    Raises
    ------
    InputError
        Under the option at fault: ``fmin <= 0`` (``--fmin``), ``fmax <= fmin`` (``--fmax``,
        or ``--fmin`` when ``--fmax`` is left out), ``df <= 0`` or more than
        :data:`drillwave.limits.MAX_FREQUENCIES` frequencies (``--df``, or the
        last of ``--fmin``/``--fmax`` given when ``--df`` is left out), a band outside
        :data:`drillwave.limits.MIN_FREQUENCY_HZ` to :data:`drillwave.limits.MAX_FREQUENCY_HZ`.
    """
    fmin = values.get("--fmin", DEFAULT_FMIN_HZ)
    fmax = values.get("--fmax", DEFAULT_FMAX_HZ)
    df = values.get("--df", DEFAULT_DF_HZ)
    for flag, value in (("--fmin", fmin), ("--fmax", fmax), ("--df", df)):
        if not math.isfinite(value):  # the parsers refuse these; a caller's values too
            raise InputError(f"must be a finite number, got {value}", file=CLI, where=flag)

    def shown(flag: str, value: float) -> str:
        return f"{value:g}" if flag in values else f"{value:g}, the default"

    if fmin <= 0:
        raise InputError(f"must be > 0 Hz, got {fmin:g}", file=CLI, where="--fmin")
    if fmin < MIN_FREQUENCY_HZ:
        raise InputError(
            f"must be at least {MIN_FREQUENCY_HZ:.6g} Hz, got {fmin:.6g}", file=CLI, where="--fmin"
        )
    if fmax <= fmin:
        raise InputError(
            f"--fmax ({shown('--fmax', fmax)}) must be larger than --fmin "
            f"({shown('--fmin', fmin)})",
            file=CLI,
            where="--fmax" if "--fmax" in values else "--fmin",
        )
    if df <= 0:
        raise InputError(f"must be > 0 Hz, got {df:g}", file=CLI, where="--df")
    # fmin + k df for k = 0 .. floor((fmax - fmin) / df): the last never beyond fmax
    steps = (fmax - fmin) / df * (1 + 1e-12)  # inf when it overflows
    bounds = [flag for flag in ("--fmin", "--fmax") if flag in values]
    count = check_size(
        math.floor(steps) + 1 if math.isfinite(steps) else math.inf,
        MAX_FREQUENCIES,
        what="frequencies",
        file=CLI,
        where=bounds[-1] if bounds and "--df" not in values else "--df",
        hint="use a larger --df or a narrower band",
    )
    if fmax > MAX_FREQUENCY_HZ:
        raise InputError(
            f"must be at most {MAX_FREQUENCY_HZ:.6g} Hz, got {fmax:.6g}",
            file=CLI,
            where="--fmax" if "--fmax" in values else "--fmin",
        )
    return np.minimum(fmin + df * np.arange(count), fmax)


__all__ = [
    "CaseParser",
    "case_parser",
    "error_lines",
    "frequency_grid",
    "length",
    "lengths",
    "integer",
    "number",
    "numbers",
    "sensor",
    "stiffnesses",
    "whole_number",
]
