"""Errors raised on bad input.

Validation happens at the edges (case loading, file readers, CLI arguments). Every error names
the file, the place in it (a field path such as ``string[2].id`` or a row number) and the rule
that was broken, so that the command line can print it as one line::

    error: case.yaml:string[2].id: id (5 in) must be smaller than od (4 in)
"""

from __future__ import annotations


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
    """

    def __init__(self, message: str, *, file: str | None = None, where: str | None = None):
        self.message = message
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
        error at ``od`` gives ``string[2].od``.
        """
        new_where = self.where
        if where:
            new_where = f"{where}.{self.where}" if self.where else where
        return InputError(self.message, file=self.file or file, where=new_where)
