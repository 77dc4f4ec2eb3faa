"""The result of the bit-bounce phase diagram (Shor 2016 Fig. 4.7–4.8) and its curve labels.

:class:`BounceResult` is made by :func:`drillwave.analysis.bounce.bounce`, which re-exports
everything here: the phase curves, their bounce-prone and safe windows, the critical speeds and
the damping each curve has.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from drillwave.analysis.assumptions import DampingAssumptions
from drillwave.results import Result


def complement_of_intervals(
    intervals: Sequence[Sequence[float]], lo: float, hi: float
) -> list[list[float]]:
    """The parts of ``[lo, hi]`` outside the given intervals, sorted and disjoint.

    Parameters
    ----------
    intervals : sequence of [a, b]
        Closed intervals (any order, may overlap).
    lo, hi : float
        The range.

    Returns
    -------
    list of [a, b]
        Windows of positive width only.
    """
    out: list[list[float]] = []
    start = float(lo)
    for a, b in union_of_intervals(intervals):
        if a > start:
            out.append([start, min(a, hi)])
        start = max(start, b)
    if start < hi:
        out.append([start, float(hi)])
    return [w for w in out if w[1] > w[0]]


def _windows_text(windows) -> str:
    """``"20-77, 81-89"`` (whole rpm; a window narrower than that to one decimal,
    ``"169.7-170.5"``), ``"none"`` for no window."""
    shown = []
    for lo, hi in windows:
        digits = 0 if round(lo) != round(hi) else 1
        shown.append(f"{lo:.{digits}f}-{hi:.{digits}f}")
    return ", ".join(shown) or "none"


def union_of_intervals(intervals: Sequence[Sequence[float]]) -> list[list[float]]:
    """The union of closed intervals ``[[lo, hi], ...]`` as sorted, disjoint intervals."""
    merged: list[list[float]] = []
    for lo, hi in sorted((float(a), float(b)) for a, b in intervals):
        if merged and lo <= merged[-1][1]:
            merged[-1][1] = max(merged[-1][1], hi)
        else:
            merged.append([lo, hi])
    return merged


def damping_label(level: float) -> str:
    """Curve label of a damping level [N·s/m²]: ``"C = 50 N·s/m²"``."""
    return f"C = {level:g} N·s/m²"


def added_damping_text(added) -> str:
    """``" + mud + Coulomb"`` for the damping a case adds to every level (``"rig"`` reads
    ``rig damping``); ``""`` for none or not recorded.

    Parameters
    ----------
    added : sequence of str or None
        :attr:`BounceResult.added_damping`.

    Returns
    -------
    str
    """
    if not added:
        return ""
    return "".join(f" + {'rig damping' if name == 'rig' else name}" for name in added)


def collar_label(length_m: float) -> str:
    """Curve label of a collar length below the shock sub: ``"9.144 m collar below shock sub"``.

    Parameters
    ----------
    length_m : float
        Collar length between shock sub and bit [m].
    """
    return f"{length_m:.4g} m collar below shock sub"


# ---------------------------------------------------------------------------------------------
# Result


@dataclass(frozen=True, eq=False)
class BounceResult(Result):
    """A bit-bounce phase diagram (Shor 2016 Fig. 4.7 / 4.8).

    Attributes
    ----------
    rpm : ndarray, shape (n_rpm,)
        Surface rotary speeds [rpm].
    frequency_hz : ndarray, shape (n_rpm,)
        Excitation frequency at the bit, lobes × bit speed [Hz] (eq. 4.15).
    labels : tuple of str
        One label per curve (``"C = 50 N·s/m²"``, ``"27.4 m collar below shock sub"``).
    phase_deg : ndarray, shape (n_curves, n_rpm)
        Phase of the bit dynamic stiffness [deg] (eq. 4.19).
    bit_dynamic_stiffness_n_per_m : ndarray, shape (n_curves, n_rpm), complex
        ``z`` at the bit [N/m] (rock spring in series where the bit has one).
    threshold_deg : float
        Phase threshold [deg].
    unsafe_rpm_by_curve : tuple of tuple of (lo, hi)
        Per curve, the RPM intervals with phase above the threshold [rpm].
    unsafe_rpm : tuple of (lo, hi)
        Union over all curves [rpm].
    damping_levels_n_s_per_m2 : ndarray, shape (n_curves,)
        Constant viscous damping per length of each curve [N·s/m²].
    collar_below_shock_sub_m : ndarray or None, shape (n_curves,)
        Length of collar between shock sub and bit of each curve [m] (Fig. 4.8 variant), or
        None for the damping comparison (Fig. 4.7).
    lobes : int
        Lobes of the bit [-].
    rock_stiffness_n_per_m : float or None
        Bit–rock spring in series [N/m], if any.
    case_name : str
    bit_depth_m : float or None
        Bit depth of the diagram [m]; None when not recorded (the summary then leaves it out).
    added_damping : tuple of str or None
        What the case adds to every curve's constant level
        (:func:`drillwave.analysis.modes.damping_sources` without the constant: ``mud``,
        ``Coulomb``, ``loss factor``, ``rig``); empty when the level is all the damping, None
        when not recorded. The curve's total damping is its level plus these
        (:meth:`total_damping_labels`).
    damping_assumptions : DampingAssumptions or None
        The values and assumptions of what the case adds (loss factor, Coulomb regime and
        amplitude; :mod:`drillwave.analysis.assumptions`); None when not recorded.
    critical_rpm_by_curve : tuple of tuple of float or None
        Per curve, the critical surface speeds in the diagram's range [rpm]: where the bit's
        excitation, lobes × bit speed, meets an undamped natural frequency of the string hung
        from the top boundary with a free bit (the bit dynamic stiffness is zero there and the
        phase rises through 90°, so each bounce-prone window starts near one); None when not
        recorded.

    :attr:`labels` are SI (``"9.144 m collar below shock sub"``) and stay so in
    :meth:`to_json`, where they are keys; :meth:`summary` and :meth:`plot` show the curves
    in the display unit system (:meth:`curve_labels`).
    """

    rpm: np.ndarray
    frequency_hz: np.ndarray
    labels: tuple[str, ...]
    phase_deg: np.ndarray
    bit_dynamic_stiffness_n_per_m: np.ndarray
    threshold_deg: float
    unsafe_rpm_by_curve: tuple[tuple[tuple[float, float], ...], ...]
    unsafe_rpm: tuple[tuple[float, float], ...]
    damping_levels_n_s_per_m2: np.ndarray
    collar_below_shock_sub_m: np.ndarray | None
    lobes: int
    rock_stiffness_n_per_m: float | None
    case_name: str = ""
    bit_depth_m: float | None = None
    added_damping: tuple | None = None
    damping_assumptions: DampingAssumptions | None = None
    critical_rpm_by_curve: tuple | None = None

    def safe_rpm(self, curve: int | None = None) -> list[list[float]]:
        """The surface speeds of the diagram's range that are not bounce-prone [rpm].

        Parameters
        ----------
        curve : int, optional
            One curve (row of :attr:`phase_deg`); None: safe for every curve (the complement
            of :attr:`unsafe_rpm`, the conservative reading).

        Returns
        -------
        list of [lo, hi]
            Sorted, disjoint; a window of zero width (two unsafe windows touching) is left
            out.
        """
        windows = self.unsafe_rpm if curve is None else self.unsafe_rpm_by_curve[curve]
        return complement_of_intervals(windows, float(self.rpm[0]), float(self.rpm[-1]))

    def added_damping_suffix(self) -> str:
        """``" + mud + Coulomb"``: what the case adds to every level, for a label
        (:func:`added_damping_text`); ``""`` for nothing.

        Returns
        -------
        str
        """
        return added_damping_text(self.added_damping)

    def total_damping_labels(self, units: str | None = None) -> list[str]:
        """Each curve's total damping for a legend: its level plus what the case adds,
        ``"C = 50 N·s/m² + mud + Coulomb"`` (the level in N·s/m², as :attr:`labels` have it;
        the figure converts it, :func:`drillwave.plot.bounce.curve_labels`).

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Accepted for symmetry with :meth:`curve_labels`; None for the case's.

        Returns
        -------
        list of str
            One per curve.
        """
        self.display_units(units)
        added = added_damping_text(self.added_damping)
        return [damping_label(float(c)) + added for c in self.damping_levels_n_s_per_m2]

    def to_json(self) -> dict:
        """Plain-JSON form, as ``drillwave bounce --json`` prints it; ``added_damping`` lists
        what the case adds to every curve's level (``damping_per_length_n_s_per_m2`` is the
        level alone)."""
        out = {
            "rpm": self.rpm.tolist(),
            "frequency_hz": self.frequency_hz.tolist(),
            "phase_deg": {
                lab: row.tolist() for lab, row in zip(self.labels, self.phase_deg, strict=True)
            },
            "unsafe_rpm": [list(w) for w in self.unsafe_rpm],
            "unsafe_rpm_by_curve": {
                lab: [list(w) for w in wins]
                for lab, wins in zip(self.labels, self.unsafe_rpm_by_curve, strict=True)
            },
            "threshold_deg": float(self.threshold_deg),
            "damping_per_length_n_s_per_m2": {
                lab: float(c)
                for lab, c in zip(self.labels, self.damping_levels_n_s_per_m2, strict=True)
            },
            "bit_stiffness_magnitude_n_per_m": {
                lab: np.abs(row).tolist()
                for lab, row in zip(self.labels, self.bit_dynamic_stiffness_n_per_m, strict=True)
            },
            "lobes": int(self.lobes),
            "rock_stiffness_n_per_m": self.rock_stiffness_n_per_m,
            "added_damping": None if self.added_damping is None else list(self.added_damping),
            "safe_rpm": self.safe_rpm(),
            "damping_assumptions": (
                None if self.damping_assumptions is None else self.damping_assumptions.to_json()
            ),
            "critical_rpm": (
                None
                if self.critical_rpm_by_curve is None
                else {
                    lab: [float(v) for v in speeds]
                    for lab, speeds in zip(self.labels, self.critical_rpm_by_curve, strict=True)
                }
            ),
        }
        if self.collar_below_shock_sub_m is not None:
            out["collar_below_shock_sub_m"] = {
                lab: float(v)
                for lab, v in zip(self.labels, self.collar_below_shock_sub_m, strict=True)
            }
        return out

    def to_dataframe(self):
        """One row per (curve, RPM): ``curve`` (its label), ``rpm``, ``frequency_hz``,
        ``phase_deg``, ``bit_stiffness_magnitude_n_per_m``, ``damping_per_length_n_s_per_m2``,
        ``collar_below_shock_sub_m`` (with collar lengths) and ``unsafe`` (phase above the
        threshold).

        Returns
        -------
        pandas.DataFrame
        """
        from drillwave.results import long_frame

        values = {
            "frequency_hz": np.broadcast_to(self.frequency_hz, self.phase_deg.shape),
            "phase_deg": self.phase_deg,
            "bit_stiffness_magnitude_n_per_m": np.abs(self.bit_dynamic_stiffness_n_per_m),
            "damping_per_length_n_s_per_m2": self.damping_levels_n_s_per_m2,
        }
        if self.collar_below_shock_sub_m is not None:
            values["collar_below_shock_sub_m"] = self.collar_below_shock_sub_m
        values["unsafe"] = self.phase_deg > self.threshold_deg
        return long_frame({"curve": np.asarray(self.labels, dtype=object), "rpm": self.rpm}, values)

    def curve_labels(self, units: str | None = None) -> list[str]:
        """The curves' names for human lines, lengths in a unit system.

        ``"30 ft collar below shock sub"`` for an oilfield case where :attr:`labels` (and the
        JSON keys) say ``"9.144 m collar below shock sub"``. Damping levels stay in N·s/m²,
        the unit of case files and of ``levels`` in either system.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of the collar lengths; None for the case's.

        Returns
        -------
        list of str
            One per curve (row of :attr:`phase_deg`).
        """
        from drillwave.results import length_text

        shown = self.display_units(units)
        if self.collar_below_shock_sub_m is None:
            return list(self.labels)
        out = []
        for label, level, length in zip(
            self.labels, self.damping_levels_n_s_per_m2, self.collar_below_shock_sub_m, strict=True
        ):
            collar = f"{length_text(length, shown)} collar below shock sub"
            # the level leads the label when several levels were compared (as in labels)
            with_level = label != collar_label(float(length))
            out.append(f"{damping_label(float(level))}, {collar}" if with_level else collar)
        return out

    def summary(self, units: str | None = None) -> str:
        """The findings of ``drillwave bounce``: a first line with the RPM points, the curves
        and the bounce-prone surface RPM windows (their union over the curves), then the
        threshold, lobes and rock spring, the damping every curve has on top of its level
        and what it assumed, each curve's bounce-prone and safe windows, the speeds safe for
        every curve and the critical speeds (:attr:`critical_rpm_by_curve`).

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of the bit depth and the collar lengths (:meth:`curve_labels`); None
            for the case's.

        Returns
        -------
        str
        """
        from drillwave.results import heading, length_unit
        from drillwave.units import display_units, from_si

        shown = self.display_units(units)
        windows = _windows_text(self.unsafe_rpm)
        where = ""
        if self.bit_depth_m is not None:
            lu = length_unit(shown)
            where = f"bit at {from_si(float(self.bit_depth_m), 'length', lu):.1f} {lu}, "
        curves = ", ".join(dict.fromkeys(self.curve_labels(shown)))
        added = added_damping_text(self.added_damping)
        also = ""
        if added:
            one = np.unique(self.damping_levels_n_s_per_m2).size == 1
            also = (
                f" (damping {self.total_damping_labels(shown)[0]})"
                if one and self.collar_below_shock_sub_m is not None
                else f" (each level{added})"
            )
        lines = [
            heading(
                self,
                f"{where}{self.rpm.size} RPM points, curves {curves}{also}; "
                f"bounce-prone surface RPM: {windows}",
            )
        ]
        spring = ""
        if self.rock_stiffness_n_per_m is not None:
            unit = display_units(shown)["stiffness"]
            k = float(from_si(self.rock_stiffness_n_per_m, "stiffness", unit))
            spring = f", bit-rock spring {k:.3g} {unit} in series"
        lines.append(
            f"  bounce-prone: phase of the bit dynamic stiffness above {self.threshold_deg:g} "
            f"deg; excitation {self.lobes} lobes × bit speed{spring}"
        )
        if self.damping_assumptions is not None:
            text = self.damping_assumptions.text(shown, constant=False)
            if text.startswith("no damping"):  # nothing but the curve's constant level
                text = "the constant level only" + text.removeprefix("no damping")
            else:
                text = "its level + " + text.removeprefix("damping: ")
            lines.append(f"  damping of every curve: {text}")
        labels = self.curve_labels(shown)
        for i, label in enumerate(labels):
            unsafe = _windows_text(self.unsafe_rpm_by_curve[i])
            lines.append(
                f"  {label}: bounce-prone {unsafe}; safe {_windows_text(self.safe_rpm(i))} rpm"
            )
        if len(labels) > 1:
            lines.append(f"  safe for every curve: {_windows_text(self.safe_rpm())} rpm")
        if self.critical_rpm_by_curve is not None:
            distinct = dict.fromkeys(tuple(c) for c in self.critical_rpm_by_curve)
            for i, speeds in enumerate(distinct):
                whose = "" if len(distinct) == 1 else f" ({labels[i]})"
                listed = ", ".join(f"{v:.0f}" for v in speeds) or "none in the range"
                lines.append(
                    f"  critical speeds{whose}: {listed} rpm ({self.lobes} lobes × bit speed = "
                    "an axial natural frequency, free bit)"
                )
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """Phase against surface RPM, threshold line and shaded unsafe windows
        (:func:`drillwave.plot.bounce.plot_bounce`).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Units of the legend (damping per length, collar length) and of the bit depth in
            the title; RPM and degrees either way. None for the case's (:attr:`case_units`).

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.bounce import plot_bounce

        units = self.display_units(units)
        return plot_bounce(self, ax=ax, units=units)


__all__ = [
    "BounceResult",
    "added_damping_text",
    "collar_label",
    "complement_of_intervals",
    "damping_label",
    "union_of_intervals",
]
