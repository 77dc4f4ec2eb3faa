"""Validate a case and summarise its string as placed for the operating bit depth.

What ``drillwave check CASE`` shows: the case loads (every schema and physics rule holds), the
string reaches the operating bit depth (the top drill pipe lengthened or shortened to get there),
the grid's element count, the maximum inclination along the string and the air weight of the
string (mass per length times length, plus the concentrated masses, times g).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drillwave.case import Case
from drillwave.model import as_model
from drillwave.results import Result
from drillwave.string.grid import GRAVITY


@dataclass(frozen=True, eq=False)
class CheckResult(Result):
    """A valid case and its string as placed for the operating bit depth.

    Attributes
    ----------
    name : str
        The case's name.
    units : str
        The case's unit system (``oilfield`` or ``si``).
    source : str
        Where the case came from (file name, or ``NAME.yaml`` for an embedded case).
    bit_depth_m : float
        Operating bit depth [m].
    string_length_m : float
        Length of the string as written in the case [m].
    n_elements : int
        Elements of the grid.
    air_weight_n : float
        Weight of the string in air [N].
    max_inclination_deg : float
        Largest inclination along the string [deg].
    top_length_change_m : float
        How much the top component was lengthened (> 0) or shortened (< 0) to reach the bit
        depth [m].
    components : tuple of dict
        Per component as placed: ``kind``, ``name``, ``length_m``, ``md_top_m``,
        ``md_bottom_m``, ``od_m``, ``id_m``, ``elements``.
    node_md_m, node_tvd_m, node_north_m, node_east_m : ndarray or None, shape (n+1,)
        MD and position of each grid node [m] (the well path the string is placed along),
        for :meth:`plot`; None when not recorded.
    node_inclination_deg : ndarray or None, shape (n+1,)
        Well inclination at each grid node [deg]; None when not recorded.
    """

    name: str
    units: str
    source: str
    bit_depth_m: float
    string_length_m: float
    n_elements: int
    air_weight_n: float
    max_inclination_deg: float
    top_length_change_m: float
    components: tuple
    node_md_m: np.ndarray | None = None
    node_tvd_m: np.ndarray | None = None
    node_north_m: np.ndarray | None = None
    node_east_m: np.ndarray | None = None
    node_inclination_deg: np.ndarray | None = None

    def to_json(self) -> dict:
        """Plain JSON: as ``drillwave check --json`` prints it."""
        return {
            "name": self.name,
            "units": self.units,
            "valid": True,
            "bit_depth_m": float(self.bit_depth_m),
            "string_length_m": float(self.string_length_m),
            "n_elements": int(self.n_elements),
            "air_weight_n": float(self.air_weight_n),
            "max_inclination_deg": float(self.max_inclination_deg),
            "components": [dict(c) for c in self.components],
        }

    def to_dataframe(self):
        """One row per component as placed (columns as the JSON ``components``).

        Returns
        -------
        pandas.DataFrame
        """
        import pandas as pd

        columns = ["kind", "name", "length_m", "md_top_m", "md_bottom_m", "od_m", "id_m"]
        return pd.DataFrame([dict(c) for c in self.components], columns=[*columns, "elements"])

    def summary(self, units: str | None = None) -> str:
        """The lines of ``drillwave check``: the case, the placed string, one line per component.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of lengths, diameters and weight; None for the case's.

        Returns
        -------
        str
        """
        from drillwave.units import display_units, from_si

        shown = display_units(self.display_units(units))
        length, dia = shown["length"], shown["diameter"]

        def conv(x, unit=length):
            return from_si(x, "length", unit)

        out = [
            f"{self.source}: valid — {self.name} ({self.units} units)",
            f"  bit depth {conv(self.bit_depth_m):.1f} {length}; string as written "
            f"{conv(self.string_length_m):.1f} {length}; {self.n_elements} elements; "
            f"max inclination {self.max_inclination_deg:.1f} deg; air weight "
            f"{from_si(self.air_weight_n, 'force', shown['force']):.1f} {shown['force']}",
        ]
        change = self.top_length_change_m
        if abs(change) > 1e-6:
            verb = "lengthened" if change > 0 else "shortened"
            out.append(
                f"  top drill pipe {verb} by {conv(abs(change)):.1f} {length} to reach the "
                "bit depth"
            )
        for c in self.components:
            out.append(
                f"  {c['kind']:11s} {c['name'][:22]:22s} {conv(c['length_m']):9.1f} {length}"
                f"  OD {conv(c['od_m'], dia):7.3f} ID {conv(c['id_m'], dia):7.3f} {dia}"
                f"  {c['elements']:4d} el."
            )
        return "\n".join(out)

    def plot(self, ax=None, units: str | None = None):
        """The string as placed: the well path (TVD against the vertical section) drawn in
        one colour per component, the inclination against MD with each component's MD span
        shaded, and the bottom-hole assembly to scale in MD; the legend gives each
        component's kind, name and OD (:func:`drillwave.plot.check.plot_check`).

        Parameters
        ----------
        ax : sequence of three matplotlib.axes.Axes, optional
            Where to draw (well path, components along MD, bottom-hole assembly); a new
            figure when omitted.
        units : {'si', 'oilfield'}, optional
            Display units (lengths in m or ft, diameters in mm or in); None for the case's
            (:attr:`case_units`). The data stay SI.

        Returns
        -------
        matplotlib.figure.Figure

        Raises
        ------
        InputError
            A result made without the well path (:attr:`node_md_m` None), units other than
            si or oilfield, or ``ax`` not three Axes.
        """
        from drillwave.plot.check import plot_check

        units = self.display_units(units)
        return plot_check(self, ax=ax, units=units)


def check(case: Case | str) -> CheckResult:
    """Validate a case and place its string at the operating bit depth.

    Parameters
    ----------
    case : Case, str or Path
        A case, an embedded case name or a case file (:func:`drillwave.case.as_case`).

    Returns
    -------
    CheckResult

    Raises
    ------
    InputError
        Whatever makes the case invalid: a schema or physics rule, a string that cannot reach
        the bit depth, a component that does not fit the hole.
    """
    model = as_model(case)
    case, grid = model.case, model.grid
    components = []
    for placed in grid.components:
        comp = case.string[placed.index]
        components.append(
            {
                "kind": placed.kind,
                "name": placed.name,
                "length_m": placed.length_m,
                "md_top_m": placed.md_top_m,
                "md_bottom_m": placed.md_bottom_m,
                "od_m": comp.od,
                "id_m": comp.id,
                "elements": placed.last_element - placed.first_element,
            }
        )
    lumped_mass = sum(item.mass_kg for item in grid.lumped_of("mass"))
    air_weight = float((np.sum(grid.mass_per_length_kg_m * grid.length_m) + lumped_mass) * GRAVITY)
    return CheckResult(
        name=case.name,
        units=case.units,
        source=case.source,
        bit_depth_m=float(grid.bit_depth_m),
        string_length_m=case.string_length_m,
        n_elements=int(grid.n_elements),
        air_weight_n=air_weight,
        max_inclination_deg=float(np.degrees(grid.inclination_rad.max())),
        top_length_change_m=float(grid.components[0].length_m - case.string[0].length),
        components=tuple(components),
        node_md_m=np.array(grid.node_md_m, dtype=float),
        node_tvd_m=np.array(grid.tvd_m, dtype=float),
        node_north_m=np.array(grid.north_m, dtype=float),
        node_east_m=np.array(grid.east_m, dtype=float),
        node_inclination_deg=np.degrees(grid.inclination_rad),
        case_units=case.units,
        case_label=case.name,
    )


__all__ = ["CheckResult", "check"]
