"""Errors raised on bad input.

Validation happens at the edges (case loading, file readers, CLI arguments). Every error names
the file, the place in it (a field path such as ``string[2].id`` or a row number) and the rule
that was broken, so that the command line can print it as one line::

    error: case.yaml:string[2].id: id (5 in) must be smaller than od (4 in)
"""

from __future__ import annotations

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
        """The error as ``<file>[:<where>]: <message>`` on one line."""
        head = self.file or "<input>"
        if self.where:
            head = f"{head}:{self.where}"
        return f"{head}: {' '.join(self.message.split())}"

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
