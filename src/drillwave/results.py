"""The protocol every analysis result follows.

Each result is a frozen dataclass derived from :class:`Result`: ``to_json()`` (the command
line's ``--json`` object, a dict of plain values, SI with unit-suffixed keys),
``to_dataframe()`` (pandas; long/tidy where the result is a map), ``summary(units=None)`` (the
lines the command line prints), ``plot(ax=None, units=None)`` (a matplotlib Figure) and
``_repr_html_()`` for notebooks. ``units=None`` means the unit system of the case the result
came from (:attr:`Result.case_units`).
"""

from __future__ import annotations

import html
from dataclasses import dataclass

UNIT_SYSTEMS = ("si", "oilfield")
"""Unit systems of human output and figures."""


@dataclass(frozen=True, eq=False, kw_only=True)
class Result:
    """Base of every analysis result.

    Attributes
    ----------
    case_units : {'si', 'oilfield'}
        Unit system of the case the result was computed from: the default of
        :meth:`summary` and :meth:`plot`. JSON is SI whatever it is.
    """

    case_units: str = "si"

    def display_units(self, units: str | None = None) -> str:
        """The unit system to show: ``units``, or the case's when None.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Asked-for unit system; None for :attr:`case_units`.
        """
        from drillwave.errors import InputError

        chosen = self.case_units if units is None else units
        if chosen not in UNIT_SYSTEMS:
            raise InputError(
                f"units '{chosen}' is not one of {', '.join(UNIT_SYSTEMS)}", parameter="units"
            )
        return chosen

    def to_json(self) -> dict:  # pragma: no cover - every subclass defines it
        """The result as the command line's JSON object (a dict, SI keys)."""
        raise NotImplementedError

    def summary(self, units: str | None = None) -> str:  # pragma: no cover - per subclass
        """The human lines the command line prints, in ``units`` (default the case's).

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system; None for :attr:`case_units`.
        """
        raise NotImplementedError

    def _repr_html_(self) -> str:
        """Notebook view: the summary as preformatted text."""
        return f"<pre>{html.escape(self.summary())}</pre>"
