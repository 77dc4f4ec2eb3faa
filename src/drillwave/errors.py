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
        (``count``, ``sensor_md``). Without ``file`` and ``where`` the error reads
        ``<argument>:count: ...``; the command line reports it under the option that sets
        that parameter (:meth:`for_option`).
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
        self.parameter = parameter
        if parameter is not None:
            file = file or ARGUMENT
            where = where or parameter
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
