"""The protocol every analysis result follows.

Each result is a frozen dataclass derived from :class:`Result`:

- ``to_json()``: the command line's ``--json`` object, a dict of plain values (lists, floats,
  str, bool, None), SI with unit-suffixed keys (``md_m``, ``tension_n``, ``frequency_hz``);
- ``to_dataframe()``: the same numbers as a :class:`pandas.DataFrame`, long (tidy) where the
  result is a map (one row per bit depth × frequency, per curve × RPM, ...), with the column
  names of ``to_json``;
- ``summary(units=None)``: the lines ``drillwave <verb>`` prints for it;
- ``plot(ax=None, units=None)``: a matplotlib Figure; a result that has no figure (a list of
  names, what a report wrote) keeps the base :meth:`Result.plot`, which raises an
  :class:`~drillwave.errors.InputError` saying so (``"CaseNames has no figure"``);
- ``_repr_html_()``: the summary, for notebooks.

``units=None`` means the unit system of the case the result came from (:attr:`Result.case_units`).
Human lines and figures show every quantity in that unit system (lengths in ft for an oilfield
case, :func:`length_text`), while ``to_json`` and ``to_dataframe`` stay SI, labels included.

Warnings
--------
A result that is computed but physically suspect (a negative hookload, a WOB the string cannot
deliver, a resonance analysis without any damping, a survey file whose listed DLS disagrees
with its angles) carries one-line texts in :attr:`Result.warnings`, in the case's units, each
saying what is suspect and what to check. The base class adds them to every subclass's output
in one place (:meth:`Result.__init_subclass__` wraps the subclass's own methods):

- ``to_json()`` gets a ``"warnings"`` key, a list of the texts, always present (possibly
  empty), after the subclass's keys; a result nested in another's JSON does not get it (the
  outer result's keys stay as they are). The two results that only say what a report or demo
  wrote keep their JSON as it is: the warnings of a report's analyses are in each analysis's
  JSON file, in ``ReportResult.analyses`` and in the report's ``index.html``;
- ``summary()`` ends with one ``warning: <text>`` line per warning; :func:`plain_summary` gives
  the lines without them (the command line prints those on stdout and the warnings on stderr).
"""

from __future__ import annotations

import contextvars
import dataclasses
import functools
import html
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

UNIT_SYSTEMS = ("si", "oilfield")
"""Unit systems of human output and figures."""

WARNING_PREFIX = "warning: "
"""What starts each warning line of a summary and of the command line's stderr."""

# How deep the current thread is inside wrapped to_json() / summary() calls: only the
# outermost call adds the warnings (a result nested in another's output keeps its keys, and a
# subclass calling its parent's method gets them once).
_JSON_DEPTH = contextvars.ContextVar("drillwave_results_json_depth", default=0)
_SUMMARY_DEPTH = contextvars.ContextVar("drillwave_results_summary_depth", default=0)


def _check_warnings(result) -> None:
    """Normalise ``result.warnings`` to a tuple of one-line strings (an InputError otherwise)."""
    from drillwave.errors import InputError

    value = result.warnings
    texts = (value,) if isinstance(value, str) else tuple(value)
    for text in texts:
        if not isinstance(text, str) or not text.strip():
            raise InputError(
                f"a warning must be a non-empty text, got {text!r}", parameter="warnings"
            )
        if "\n" in text or "\r" in text:
            raise InputError(f"a warning must be one line, got {text!r}", parameter="warnings")
    object.__setattr__(result, "warnings", tuple(t.strip() for t in texts))


def _outermost(depth: contextvars.ContextVar, method, finish):
    """``method`` wrapped so that its outermost call returns ``finish(self, value)``."""

    @functools.wraps(method)
    def wrapper(self, *args, **kwargs):
        token = depth.set(depth.get() + 1)
        try:
            value = method(self, *args, **kwargs)
        finally:
            depth.reset(token)
        return finish(self, value) if depth.get() == 0 else value

    wrapper._adds_warnings = True
    return wrapper


def _json_with_warnings(result, data):
    if type(result)._lists_warnings and isinstance(data, dict) and "warnings" not in data:
        data["warnings"] = list(result.warnings)
    return data


def _summary_with_warnings(result, text):
    if not result.warnings:
        return text
    lines = [WARNING_PREFIX + w for w in result.warnings]
    return "\n".join([text, *lines] if text else lines)


def _post_init_checking_warnings(method):
    @functools.wraps(method)
    def wrapper(self, *args, **kwargs):
        _check_warnings(self)
        return method(self, *args, **kwargs)

    wrapper._adds_warnings = True
    return wrapper


@dataclass(frozen=True, eq=False, kw_only=True)
class Result:
    """Base of every analysis result.

    Attributes
    ----------
    case_units : {'si', 'oilfield'}
        Unit system of the case the result was computed from: the default of
        :meth:`summary` and :meth:`plot`. JSON is SI whatever it is.
    case_label : str
        Name of the case the result was computed from (``""`` when unknown); the summary
        starts with it. Results that already carry a ``case_name`` field use that one.
    warnings : tuple of str
        What is physically suspect about the result, one line each, in the case's units
        (empty when nothing is); listed under ``"warnings"`` in :meth:`to_json` and as
        ``warning: <text>`` lines at the end of :meth:`summary` (module docstring).
    """

    case_units: str = "si"
    case_label: str = ""
    warnings: tuple[str, ...] = ()

    _lists_warnings: ClassVar[bool] = True
    """Whether :meth:`to_json` lists the warnings (False for what a report or demo wrote)."""

    def __init_subclass__(cls, **kwargs):
        """Add the warnings to the subclass's own ``to_json`` and ``summary`` (module
        docstring), and check them in its own ``__post_init__``.

        Parameters
        ----------
        **kwargs
            Passed on to :meth:`object.__init_subclass__`.
        """
        super().__init_subclass__(**kwargs)
        own = cls.__dict__
        if "to_json" in own and not getattr(own["to_json"], "_adds_warnings", False):
            cls.to_json = _outermost(_JSON_DEPTH, own["to_json"], _json_with_warnings)
        if "summary" in own and not getattr(own["summary"], "_adds_warnings", False):
            cls.summary = _outermost(_SUMMARY_DEPTH, own["summary"], _summary_with_warnings)
        if "__post_init__" in own and not getattr(own["__post_init__"], "_adds_warnings", False):
            cls.__post_init__ = _post_init_checking_warnings(own["__post_init__"])

    def __post_init__(self):
        _check_warnings(self)

    def with_warnings(self, *texts: str) -> Result:
        """A copy of the result with ``texts`` added to its :attr:`warnings`.

        Parameters
        ----------
        *texts : str
            One-line warnings; empty ones are left out.

        Returns
        -------
        Result
            Of the same class.
        """
        added = tuple(t for t in texts if t)
        if not added:
            return self
        return dataclasses.replace(self, warnings=(*self.warnings, *added))

    def display_units(self, units: str | None = None) -> str:
        """The unit system to show: ``units``, or the case's when None.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Asked-for unit system; None for :attr:`case_units`.

        Returns
        -------
        str
            ``'si'`` or ``'oilfield'``.
        """
        from drillwave.errors import InputError

        chosen = self.case_units if units is None else units
        if chosen not in UNIT_SYSTEMS:
            raise InputError(
                f"units '{chosen}' is not one of {', '.join(UNIT_SYSTEMS)}", parameter="units"
            )
        return chosen

    @property
    def case_title(self) -> str:
        """The case's name for human lines: :attr:`case_label`, else a ``case_name`` field."""
        return self.case_label or str(getattr(self, "case_name", "") or "")

    def to_json(self) -> dict:  # pragma: no cover - every subclass defines it
        """The result as the command line's JSON object (a dict, SI keys)."""
        raise NotImplementedError

    def to_dataframe(self):  # pragma: no cover - every subclass defines it
        """The result as a :class:`pandas.DataFrame` (SI columns named as in :meth:`to_json`)."""
        raise NotImplementedError

    def summary(self, units: str | None = None) -> str:  # pragma: no cover - per subclass
        """The human lines the command line prints, in ``units`` (default the case's).

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system; None for :attr:`case_units`.
        """
        raise NotImplementedError

    def plot(self, ax=None, units: str | None = None):
        """The result's figure; the base class has none and says so.

        Every result with a figure overrides this method (and delegates to
        :mod:`drillwave.plot`). Results without one (the names of the embedded cases, what a
        report or demo wrote) keep it.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on.
        units : {'si', 'oilfield'}, optional
            Unit system of the figure; None for :attr:`case_units`.

        Returns
        -------
        matplotlib.figure.Figure

        Raises
        ------
        InputError
            Always, here: ``"<ResultClass> has no figure"`` (``parameter`` ``plot``).
        """
        from drillwave.errors import InputError

        raise InputError(
            f"{type(self).__name__} has no figure; its numbers are in to_json() and "
            "to_dataframe(), its lines in summary()",
            parameter="plot",
        )

    def findings(self, units: str | None = None) -> list[str]:
        """What the result found, as lines for a report's findings table: the summary's lines
        without its warnings (results whose summary is a table give a shorter account).

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system; None for :attr:`case_units`.

        Returns
        -------
        list of str
        """
        return plain_summary(self, units).splitlines()

    def _repr_html_(self) -> str:
        """Notebook view: the summary as preformatted text."""
        return f"<pre>{html.escape(self.summary())}</pre>"


def for_case(result: Result, case) -> Result:
    """A copy of ``result`` that knows the case it came from (unit system and name).

    For results built below the case level (torque and drag of a grid, a broomstick sweep of
    grids) that the case-level analysis returns.

    Parameters
    ----------
    result : Result
        Any result.
    case : drillwave.case.Case
        The case: its ``units`` become :attr:`Result.case_units`, its ``name``
        :attr:`Result.case_label`.

    Returns
    -------
    Result
        Of the same class.
    """
    return dataclasses.replace(result, case_units=case.units, case_label=case.name)


def plain_summary(result: Result, units: str | None = None) -> str:
    """``result.summary(units)`` without its ``warning:`` lines (what the command line prints
    on stdout; the warnings go to stderr).

    Parameters
    ----------
    result : Result
        Any result.
    units : {'si', 'oilfield'}, optional
        Unit system; None for the result's :attr:`Result.case_units`.

    Returns
    -------
    str
    """
    token = _SUMMARY_DEPTH.set(_SUMMARY_DEPTH.get() + 1)  # as if nested: no warnings added
    try:
        return result.summary(units)
    finally:
        _SUMMARY_DEPTH.reset(token)


def heading(result: Result, text: str) -> str:
    """``"<case>: <text>"``, or ``text`` alone when the result does not know its case.

    Parameters
    ----------
    result : Result
        Whose :attr:`Result.case_title` starts the line.
    text : str
        The rest of the line.
    """
    title = result.case_title
    return f"{title}: {text}" if title else text


def length_unit(units: str) -> str:
    """Display unit of lengths in a unit system (``ft`` or ``m``).

    Parameters
    ----------
    units : {'si', 'oilfield'}
        A unit system, as :meth:`Result.display_units` returns it.
    """
    from drillwave.units import display_units

    return display_units(units)["length"]


def length_text(value_m: float, units: str) -> str:
    """A length for human lines, in a unit system: ``"100 ft"``, ``"30.48 m"``.

    The number is shown with at most 6 significant digits and no trailing zeros (``:g``), so
    a conversion's float noise (30.479999999999997 m, 99.99999999999999 ft) does not show.

    Parameters
    ----------
    value_m : float
        The length [m].
    units : {'si', 'oilfield'}
        A unit system, as :meth:`Result.display_units` returns it.

    Returns
    -------
    str
    """
    from drillwave.units import from_si

    unit = length_unit(units)
    shown = float(from_si(float(value_m), "length", unit))
    return f"{shown + 0.0:g} {unit}"  # + 0.0: no "-0"


def long_frame(index: Mapping[str, Sequence], values: Mapping[str, np.ndarray], constants=None):
    """A long (tidy) DataFrame of a map: one row per combination of the ``index`` axes.

    Parameters
    ----------
    index : mapping of str to sequence
        Axis name → its values, outermost first (``{"bit_depth_m": depths, "frequency_hz":
        f}``); the rows run through the last axis fastest, as ``numpy.ravel`` does.
    values : mapping of str to ndarray
        Column name → array shaped by the axes (``(len(axis0), len(axis1), ...)``), or
        shaped like one leading axis (broadcast over the others).
    constants : mapping of str to object, optional
        Columns with one value for every row.

    Returns
    -------
    pandas.DataFrame
    """
    import pandas as pd

    axes = [np.asarray(v) for v in index.values()]
    shape = tuple(a.size for a in axes)
    grids = np.meshgrid(*axes, indexing="ij") if axes else []
    data = {name: grid.ravel() for name, grid in zip(index, grids, strict=True)}
    for name, array in values.items():
        array = np.asarray(array)
        if array.shape != shape:
            array = array.reshape(array.shape + (1,) * (len(shape) - array.ndim))
            array = np.broadcast_to(array, shape)
        data[name] = array.ravel()
    for name, value in (constants or {}).items():
        data[name] = [value] * int(np.prod(shape))
    return pd.DataFrame(data)


__all__ = [
    "UNIT_SYSTEMS",
    "WARNING_PREFIX",
    "Result",
    "for_case",
    "heading",
    "length_text",
    "length_unit",
    "long_frame",
    "plain_summary",
]
