"""Validate a case and summarise its string as placed for the operating bit depth.

What ``drillwave check CASE`` shows: the case loads (every schema and physics rule holds), the
string reaches the operating bit depth (the top drill pipe lengthened or shortened to get there),
the grid's element count, the maximum inclination along the string and the air weight of the
string (mass per length times length, plus the concentrated masses, times g).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drillwave.case import Case, as_case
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
    from drillwave.string.builder import build_grid

    case = as_case(case)
    grid = build_grid(case)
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
        case_units=case.units,
        case_label=case.name,
    )


__all__ = ["CheckResult", "check"]
