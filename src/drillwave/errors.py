"""Errors raised on bad input.

Validation happens at the edges (case loading, file readers, CLI arguments). Every error names
the file, the place in it (a field path such as ``string[2].id`` or a row number) and the rule
that was broken, so that the command line can print it as one line::

    error: case.yaml:string[2].id: id (5 in) must be smaller than od (4 in)
"""

from __future__ import annotations

import math
import unicodedata

ARGUMENT = "<argument>"
"""The ``file`` of an error in a function argument (see ``InputError.parameter``)."""


class InputError(ValueError):
    """Bad input: an unreadable file, a schema rule or a physics rule broken.

    Parameters
    ----------
    message : str
        What is wrong and what is allowed.
    file : str, optional
        The file the input came from (a path, or ``"<embedded:NAME>"``, or ``"<argument>"``).
    where : str, optional
        The place inside it: a field path (``string[2].id``), ``row 14`` or ``column MD``.
    parameter : str, optional
        The argument of a Python function that is wrong, spelled as the function spells it
        (``count``, ``bit_depths_m``), or a place inside it (``sources[2].amplitude``: the
        parameter is then ``sources`` and the place ``where``). Without ``file`` the error
        reads ``<argument>:count: ...``; the command line reports it under the option that
        sets that parameter (:meth:`for_option`).
    """

    def __init__(
        self,
        message: str,
        *,
        file: str | None = None,
        where: str | None = None,
        parameter: str | None = None,
    ):
        self.message = message
        if parameter is not None:
            file = file or ARGUMENT
            where = where or parameter
            # "sources[2].amplitude" is about the argument "sources"
            parameter = parameter.split("[", 1)[0].split(".", 1)[0]
        self.parameter = parameter
        self.file = file
        self.where = where
        super().__init__(self.one_line())

    def one_line(self) -> str:
        """The error as ``<file>[:<where>]: <message>`` on one line.

        Whatever the user wrote cannot break the line or forge another one: in the file and
        the place, line breaks and other control characters are escaped (``\\n``); in the
        message, runs of blanks and line breaks become one space and other control characters
        are escaped (:func:`single_line`). A message longer than :data:`MAX_MESSAGE_CHARS`
        keeps its beginning and end.
        """
        head = single_line(self.file or "<input>", limit=MAX_LOCATION_CHARS)
        if self.where:
            head = f"{head}:{single_line(self.where, limit=MAX_LOCATION_CHARS)}"
        message = single_line(" ".join(str(self.message).split()), limit=MAX_MESSAGE_CHARS)
        return f"{head}: {message}"

    def located(self, *, file: str | None = None, where: str | None = None) -> InputError:
        """A copy with the file and/or a place prefix filled in where missing.

        ``where`` is prefixed to an existing place: ``located(where="string[2]")`` on an
        error at ``od`` gives ``string[2].od``. An error about a function argument
        (:attr:`parameter` set) is returned as it is.
        """
        if self.parameter is not None:  # an argument's error stays the argument's
            return self
        new_where = self.where
        if where:
            new_where = f"{where}.{self.where}" if self.where else where
        return InputError(self.message, file=self.file or file, where=new_where)

    def for_option(self, option: str, file: str = "<command line>") -> InputError:
        """The same error reported against a command-line ``option`` (``--count``).

        Parameters
        ----------
        option : str
            The flag that sets :attr:`parameter`.
        file : str
            What to name as the source; default ``<command line>``.
        """
        return InputError(self.message, file=file, where=option)


MAX_EXCERPT_CHARS = 80
"""Longest piece of a user's value that a message shows (:func:`excerpt`)."""
MAX_LOCATION_CHARS = 200
"""Longest file name or place an error line shows (the middle is cut)."""
MAX_MESSAGE_CHARS = 600
"""Longest message an error line shows (the middle is cut)."""

_ESCAPES = {"\n": "\\n", "\r": "\\r", "\t": "\\t"}


def _escaped(char: str) -> str:
    if char in _ESCAPES:
        return _ESCAPES[char]
    code = ord(char)
    return f"\\x{code:02x}" if code < 0x100 else f"\\u{code:04x}"


def _breaks_line(char: str) -> bool:
    """A control, format (bidirectional override, zero-width) or line/paragraph separator
    character: nothing a terminal should receive raw inside one error line."""
    return unicodedata.category(char) in ("Cc", "Cf", "Zl", "Zp")


def _cut(text: str, limit: int) -> str:
    """``text`` with its middle replaced by ``...`` when it is longer than ``limit``."""
    if len(text) <= limit:
        return text
    head = max(limit * 2 // 3, 1)
    tail = max(limit - head - 3, 0)
    return text[:head] + "..." + (text[-tail:] if tail else "")


def single_line(text: object, *, limit: int | None = None) -> str:
    """``text`` as it can appear inside one line: control characters escaped.

    Line breaks, tabs, other ASCII and C1 control characters, Unicode format characters
    (bidirectional overrides, zero-width joiners) and line or paragraph separators are
    written as escapes (``\\n``, ``\\x1b``, ``\\u2028``), so that a key, a file name or an
    attribute the user wrote cannot end the line and forge an ``error:`` line of its own.

    Parameters
    ----------
    text : object
        The text (anything else is converted with ``str``).
    limit : int, optional
        Longest result [characters]: a longer one keeps its beginning and end around
        ``...``.

    Returns
    -------
    str
    """
    text = str(text)
    if any(_breaks_line(c) for c in text):
        text = "".join(_escaped(c) if _breaks_line(c) else c for c in text)
    return text if limit is None else _cut(text, limit)


def excerpt(text: object, limit: int = MAX_EXCERPT_CHARS) -> str:
    """A piece of a user's text short enough for a message: one line, at most ``limit``
    characters (the beginning, ``...``, the end).

    Parameters
    ----------
    text : object
        The text (anything else is converted with ``str``).
    limit : int
        Longest result [characters]; default :data:`MAX_EXCERPT_CHARS`.

    Returns
    -------
    str
    """
    return single_line(text, limit=limit)


def format_value(value: object, limit: int = MAX_EXCERPT_CHARS) -> str:
    """A value as a message shows it.

    A number has at most 6 significant digits (``1e+300``, ``0.333333``), infinities and NaN
    read ``inf``, ``-inf``, ``nan`` (never ``np.float64(inf)``); a whole number of up to 15
    digits is written out, a longer one by its size (``a whole number of 4301 digits``,
    without converting it to text, which Python refuses beyond 4300 digits); a boolean is
    ``true``/``false``; a quantity (anything with ``magnitude`` and ``units``) is its number
    and unit; a text is quoted and cut to ``limit`` characters (:func:`excerpt`); a short
    list shows its first items.

    Parameters
    ----------
    value : object
        What the user wrote or what it became.
    limit : int
        Longest text shown [characters]; default :data:`MAX_EXCERPT_CHARS`.

    Returns
    -------
    str
    """
    if isinstance(value, bool) or type(value).__name__ in ("bool_", "bool"):
        return "true" if value else "false"
    if isinstance(value, int) or (
        hasattr(value, "dtype") and getattr(value.dtype, "kind", "") in "iu" and not value.shape
    ):
        number = int(value)
        if number.bit_length() <= 50:
            return str(number)
        # at most one digit off, never str() of the whole number
        digits = int(number.bit_length() * math.log10(2)) + 1
        return f"{'-' if number < 0 else ''}a whole number of about {digits} digits"
    if isinstance(value, float) or (hasattr(value, "dtype") and not getattr(value, "shape", ())):
        try:
            return _number_text(float(value))
        except (TypeError, ValueError, OverflowError):
            pass
    if hasattr(value, "magnitude") and hasattr(value, "units"):
        units = f"{value.units:~}" if hasattr(value.units, "__format__") else str(value.units)
        return excerpt(f"{format_value(value.magnitude, limit)} {units}".strip(), limit)
    if isinstance(value, str):
        return f"'{excerpt(value, limit)}'"
    if isinstance(value, list | tuple) or hasattr(value, "tolist"):
        items = value.tolist() if hasattr(value, "tolist") else value
        if not isinstance(items, list | tuple):
            return format_value(items, limit)
        shown = ", ".join(format_value(x, limit) for x in items[:6])
        more = ", ..." if len(items) > 6 else ""
        return excerpt(f"[{shown}{more}]", limit)
    return excerpt(repr(value), limit)


def _number_text(x: float) -> str:
    if math.isnan(x):
        return "nan"
    if math.isinf(x):
        return "inf" if x > 0 else "-inf"
    return f"{x:.6g}"


def number_argument(
    value, parameter: str, *, minimum: float | None = None, above: float | None = None
) -> float:
    """A function argument as a finite float, or an InputError naming ``parameter``.

    Parameters
    ----------
    value : object
        What the caller gave.
    parameter : str
        The argument's name.
    minimum : float, optional
        Smallest allowed value (inclusive).
    above : float, optional
        The value must be larger than this.
    """
    if isinstance(value, bool):
        raise InputError(f"{parameter} must be a number, got {value!r}", parameter=parameter)
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise InputError(
            f"{parameter} must be a number, got {value!r}", parameter=parameter
        ) from None
    if number != number or number in (float("inf"), float("-inf")):
        raise InputError(f"{parameter} must be finite, got {value!r}", parameter=parameter)
    if minimum is not None and number < minimum:
        raise InputError(f"{parameter} must be >= {minimum:g}, got {value!r}", parameter=parameter)
    if above is not None and number <= above:
        raise InputError(f"{parameter} must be > {above:g}, got {value!r}", parameter=parameter)
    return number


def whole_number_argument(
    value, parameter: str, *, minimum: int = 0, maximum: int | None = None
) -> int:
    """A function argument as a whole number in ``[minimum, maximum]``, or an InputError.

    Parameters
    ----------
    value : object
        What the caller gave (an int, or a float with no fractional part).
    parameter : str
        The argument's name.
    minimum : int
        Smallest allowed value.
    maximum : int, optional
        Largest allowed value.
    """
    allowed = f"from {minimum} to {maximum}" if maximum is not None else f">= {minimum}"
    message = f"{parameter} must be a whole number {allowed}, got {value!r}"
    if isinstance(value, bool):
        raise InputError(message, parameter=parameter)
    try:
        number = float(value)
    except (TypeError, ValueError):
        raise InputError(message, parameter=parameter) from None
    if not number.is_integer() or number < minimum or (maximum is not None and number > maximum):
        raise InputError(message, parameter=parameter)
    return int(number)


MAX_PROBLEMS = 10
"""How many problems of one input the command line prints (then ``... and N more``)."""


class InputErrors(InputError):
    """Several problems of one input (a case file): every one found, in order.

    ``str()`` and :meth:`one_line` give the first problem with ``(and N more)``; ``file``,
    ``where`` and ``parameter`` are the first problem's.

    Parameters
    ----------
    problems : sequence of InputError
        At least one; each names its own file and field.

    Attributes
    ----------
    problems : tuple of InputError
        All the problems.
    """

    def __init__(self, problems):
        problems = tuple(problems)
        if not problems:
            raise ValueError("InputErrors needs at least one problem")
        first = problems[0]
        more = len(problems) - 1
        super().__init__(
            f"{first.message} (and {more} more)" if more else first.message,
            file=first.file,
            where=first.where,
        )
        self.parameter = first.parameter
        self.problems = problems


def problems_of(error: InputError) -> tuple[InputError, ...]:
    """Every problem an error carries: its ``problems``, or the error itself.

    Parameters
    ----------
    error : InputError
        Any input error (an :class:`InputErrors` or a single one).

    Returns
    -------
    tuple of InputError
    """
    return tuple(getattr(error, "problems", None) or (error,))
