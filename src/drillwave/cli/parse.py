"""Command-line values to the SI arguments of the API.

Lengths on the command line are bare numbers in the **case's** length unit (ft for an oilfield
case) or quantities with a unit (``"900 m"``); lists are comma-separated; bit-rock springs are
``name=stiffness`` items in the case's stiffness unit. The API takes SI numbers; the parsers
here are the only place that reads the case's unit system for a command-line value.

A parser that needs the case is a :class:`CaseParser` (made with :func:`case_parser`): the
command line calls it with the option's text and the loaded case after argparse has run. An
:class:`~drillwave.errors.InputError` it raises without a file is reported under the option
(``error: <command line>:--bit-depths: ...``); one with a file (a case-file rule) as it is.
Any other callable given as an option's ``parse`` (``int``, ``float``) is an argparse type.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

import numpy as np

from drillwave.errors import InputError

CLI = "<command line>"
"""The ``file`` of an error in a command-line option."""


@dataclass(frozen=True)
class CaseParser:
    """A parser of an option's text that needs the loaded case (its unit system).

    Attributes
    ----------
    function : callable
        ``function(text, case) -> value``.
    """

    function: Callable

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


def case_parser(function: Callable) -> CaseParser:
    """Mark ``function(text, case)`` as a parser that runs once the case is loaded.

    Parameters
    ----------
    function : callable
        ``function(text, case) -> value``; raises InputError without a file on bad text.

    Returns
    -------
    CaseParser
    """
    return CaseParser(function)


def _quantity(item: str, kind: str, case) -> float:
    from drillwave.units import to_si

    try:
        value: object = float(item)
    except ValueError:
        value = item.strip()
    try:
        return to_si(value, kind, case.units)
    except InputError as exc:
        raise InputError(exc.message) from None


@case_parser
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
    values = []
    for item in (part.strip() for part in text.split(",")):
        if not item:
            raise InputError(f"'{text}' has an empty item")
        values.append(_quantity(item, "length", case))
    return values


@case_parser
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
    """
    try:
        return [float(v) for v in text.split(",")]
    except ValueError:
        raise InputError(f"'{text}' is not a comma-separated list of numbers") from None


@case_parser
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
    for item in text.split(","):
        name, sep, value = item.partition("=")
        if not sep or not name.strip():
            raise InputError(f"'{item}' is not name=stiffness")
        out[name.strip()] = _quantity(value, "stiffness", case)
    return out


def sensor(values: Mapping[str, object]):
    """The ``sensor`` argument of ``spectra`` from ``--sensor`` and ``--sensor-md``.

    Parameters
    ----------
    values : mapping of str to object
        Flag → parsed value of the options given; ``--sensor-md`` (an MD [m]) wins over
        ``--sensor`` (``bit`` or ``surface``).

    Returns
    -------
    str or float
    """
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
        Flag → value of the options given (at least one).

    Returns
    -------
    ndarray
        ``fmin, fmin + df, ...`` up to ``fmax``.

    Raises
    ------
    InputError
        ``fmin <= 0``, ``fmin >= fmax`` or ``df <= 0`` (at ``--fmin``); more than
        :data:`drillwave.analysis.spectra.MAX_FREQUENCIES` frequencies (at ``--df``).
    """
    from drillwave.analysis.spectra import MAX_FREQUENCIES

    fmin = values.get("--fmin", DEFAULT_FMIN_HZ)
    fmax = values.get("--fmax", DEFAULT_FMAX_HZ)
    df = values.get("--df", DEFAULT_DF_HZ)
    if not (0 < fmin < fmax) or df <= 0:
        raise InputError("need 0 < --fmin < --fmax and --df > 0", file=CLI, where="--fmin")
    count = int((fmax - fmin) / df) + 1
    if count > MAX_FREQUENCIES:
        raise InputError(
            f"{count} frequencies is more than the {MAX_FREQUENCIES} allowed; use a larger "
            "--df or a narrower band",
            file=CLI,
            where="--df",
        )
    return np.arange(fmin, fmax + 0.5 * df, df)


__all__ = [
    "CaseParser",
    "case_parser",
    "frequency_grid",
    "length",
    "lengths",
    "numbers",
    "sensor",
    "stiffnesses",
]
