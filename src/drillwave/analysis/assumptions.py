"""What a response's damping assumed, for summaries, figure titles and JSON.

A response analysis names its damping sources (:func:`drillwave.analysis.modes.damping_sources`:
``loss factor``, ``constant``, ``mud``, ``Coulomb``, ``rig`` ...). Two of them rest on numbers
the reader must see to judge the result:

- the constant levels and the loss factor, whose values the case gives;
- the Coulomb equivalent of the wall friction (Shor 2016 eq. 4.5), which needs an assumed
  amplitude (``X`` axially, ``Θ`` in torsion) and a regime (``reversing``, the dissertation's,
  or ``from_operation``, where a rotating string's friction follows the sliding velocity;
  docs/models/damping.md).

:class:`DampingAssumptions` records them; :meth:`DampingAssumptions.text` words them in a unit
system: ``damping: loss factor 0.04 + mud + Coulomb (reversing, Θ = X/r = 8.6-11 deg, X = 0.5
in)``. The torsional amplitude defaults to the twist that slides each contact as far as the
axial ``X`` (:func:`drillwave.mechanics.damping.twist_amplitude_from_sliding`), so the text
gives the range of ``Θ`` over the string; in the ``from_operation`` regime a rotating string
has torsional Coulomb damping only above the frequency where the oscillation's peak speed
``ωΘ`` exceeds the rotation ``Ω``, and the text gives that frequency.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from drillwave.errors import InputError

DAMPING_SOURCE_NAMES = (
    "loss factor",
    "constant",
    "mud",
    "Coulomb",
    "rig",
    "top damper",
    "bit damper",
)
"""Names of what can dissipate energy in a motion, in the order
:func:`drillwave.analysis.modes.damping_sources` lists them: the line's hysteretic loss factor,
the viscous parts per length (constant, mud, Coulomb equivalent of the wall friction) and a
damping part of an end attachment (the rig's ``c``, or another damped top or bit)."""

_CONSTANT_KIND = {"axial": "damping_per_length", "torsional": "torsional_damping_per_length"}
"""Unit kind (:data:`drillwave.units.DEFAULT_UNITS`) of a constant level by motion."""

_FIGURE_UNIT = {"axial": "lbf*s/ft^2", "torsional": "ft*lbf*s/ft"}
"""The unit of a constant level in an oilfield figure (no SI there)."""

_SHOWN = {
    "N.s/m2": "N·s/m²",
    "N.m.s/m": "N·m·s/m",
    "lbf*s/ft^2": "lbf·s/ft²",
    "ft*lbf*s/ft": "ft·lbf·s/ft",
}
"""How a unit of :data:`drillwave.units.DEFAULT_UNITS` is written in texts."""


def _short(value: float) -> str:
    """A number with 2 significant digits and no exponent for the usual ranges."""
    return f"{value:.2g}" if 1e-3 <= abs(value) < 1e4 else f"{value:.2e}"


@dataclass(frozen=True)
class DampingAssumptions:
    """The damping a response was computed with, and what it assumed.

    Attributes
    ----------
    motion : {'axial', 'torsional'}
    sources : tuple of str
        What dissipates energy (:func:`drillwave.analysis.modes.damping_sources`); empty for
        an undamped motion.
    loss_factor : float or None
        Largest hysteretic loss factor η of the line [-]; None when there is none.
    loss_factor_min : float or None
        Smallest loss factor of the line's elements [-] (a string of several materials has a
        range, ``loss factor 0.01-0.1``); None when it equals :attr:`loss_factor` or there is
        none.
    constant_per_length : float or None
        Constant viscous level of the motion [N·s/m²] or [N·m·s/m]; None when none (or when
        the analysis compares several levels and names them itself).
    coulomb_regime : {'reversing', 'from_operation'} or None
        Regime of the Coulomb equivalent when the case asks for it (``damping.coulomb``);
        None when it does not. A case may ask for it and the response still have none (no
        wall contact, or a rotation that outruns the oscillation): ``Coulomb`` is then not
        in :attr:`sources` and :meth:`text` says why.
    rotation_speed_rad_s : float or None
        Steady rotation the ``from_operation`` regime used [rad/s] (0: not rotating); None
        when each point of the analysis turns the string at its own speed (a bounce diagram).
    displacement_amplitude_m : float or None
        Axial (wall sliding) amplitude X of the Coulomb equivalent [m].
    angle_amplitude_rad : float or None
        Twist amplitude Θ as the case gives it [rad]; None when it is tied to X.
    angle_range_rad : tuple of float or None
        ``(min, max)`` over the elements of the tied twist amplitude ``Θ = X / r`` [rad]
        (torsional Coulomb damping with the default amplitude); None otherwise.
    """

    motion: str
    sources: tuple[str, ...] = ()
    loss_factor: float | None = None
    constant_per_length: float | None = None
    loss_factor_min: float | None = None
    coulomb_regime: str | None = None
    rotation_speed_rad_s: float | None = 0.0
    displacement_amplitude_m: float | None = None
    angle_amplitude_rad: float | None = None
    angle_range_rad: tuple[float, float] | None = None

    @property
    def coulomb(self) -> bool:
        """Whether the response has a Coulomb part."""
        return "Coulomb" in self.sources

    def torsional_onset_hz(self) -> tuple[float, float] | None:
        """Frequencies above which a rotating string has torsional Coulomb damping [Hz].

        In the ``from_operation`` regime the friction of a string rotating at Ω reverses only
        where the oscillation's peak speed exceeds the rotation, ``ωΘ > Ω``
        (:func:`~drillwave.mechanics.damping.coulomb_reversal_factor`): ``f > Ω / (2πΘ)``,
        one value per element (the range over them). None when that does not apply
        (axial motion, no Coulomb part, reversing regime, not rotating).

        Returns
        -------
        tuple of float or None
            ``(lowest, highest)`` [Hz].
        """
        omega = self.rotation_speed_rad_s
        if self.motion != "torsional" or self.coulomb_regime != "from_operation" or not omega:
            return None
        if self.angle_range_rad is not None:
            lo, hi = self.angle_range_rad
        elif self.angle_amplitude_rad is not None:
            lo = hi = self.angle_amplitude_rad
        else:
            return None
        return (omega / (2.0 * math.pi * hi), omega / (2.0 * math.pi * lo))

    def coulomb_text(self, units: str = "si") -> str:
        """The Coulomb assumptions: ``reversing, X = 0.5 in`` or ``from operation: rotating
        100 rpm, Θ = X/r = 8.6-11 deg (X = 0.5 in), none below 9.9-13 Hz``; ``""`` without a
        Coulomb part.

        Parameters
        ----------
        units : {'si', 'oilfield'}
            Unit system of the amplitude X (in or mm).

        Returns
        -------
        str
        """
        from drillwave.units import display_units, from_si

        if self.coulomb_regime is None:
            return ""
        if self.coulomb_regime == "from_operation":
            if self.rotation_speed_rad_s is None:
                regime = "from operation: each RPM's rotation"
            elif self.rotation_speed_rad_s > 0.0:
                rpm = float(from_si(self.rotation_speed_rad_s, "angular_velocity", "rpm"))
                regime = f"from operation: rotating {rpm:.4g} rpm"
            else:
                regime = "from operation: not rotating, reversing"
        else:
            regime = "reversing"
        parts = [regime]
        x = ""
        if self.displacement_amplitude_m is not None:
            unit = display_units(units)["diameter"]
            shown = float(from_si(self.displacement_amplitude_m, "length", unit))
            x = f"X = {shown:.3g} {unit}"
        if x and (self.motion == "axial" or self.angle_range_rad is not None):
            parts.append(x)
        if self.motion == "axial":
            pass
        elif self.angle_range_rad is not None:
            lo, hi = (math.degrees(v) for v in self.angle_range_rad)
            span = _short(lo) if _short(lo) == _short(hi) else f"{_short(lo)}-{_short(hi)}"
            parts.append(f"Θ = X/r = {span} deg")
        elif self.angle_amplitude_rad is not None:
            parts.append(f"Θ = {_short(math.degrees(self.angle_amplitude_rad))} deg")
        onset = self.torsional_onset_hz()
        if onset is not None:
            lo, hi = onset
            span = _short(lo) if _short(lo) == _short(hi) else f"{_short(lo)}-{_short(hi)}"
            parts.append(f"none below {span} Hz")
        return ", ".join(parts)

    def text(self, units: str = "si", *, constant: bool = True, figure: bool = False) -> str:
        """The damping for a summary or a title: ``damping: loss factor 0.04 + constant 50
        N·s/m² + mud + Coulomb (reversing, X = 0.5 in)``, or ``no damping``.

        Parameters
        ----------
        units : {'si', 'oilfield'}
            Unit system of the constant level and the amplitude. A summary gives the level in
            the unit a case file of that system writes it in
            (:data:`drillwave.units.DEFAULT_UNITS`: N·s/m² in either, the number the user
            wrote); a figure (``figure``) in that system's own unit, lbf·s/ft² for oilfield
            (as the bounce diagram's legend).
        constant : bool
            Give the constant level's value (False where the analysis names its levels
            itself, as a bounce diagram's curves do).
        figure : bool
            For a figure's title (the level in lbf·s/ft² in an oilfield one); default False.

        Returns
        -------
        str
        """
        from drillwave.units import DEFAULT_UNITS, from_si

        if units not in ("si", "oilfield"):
            raise InputError(f"units '{units}' is not one of si, oilfield", parameter="units")
        absent = ""
        if self.coulomb_regime is not None and not self.coulomb:
            why = self.coulomb_text(units)
            if self.torsional_onset_hz() is None:
                why = f"no wall contact or friction; {why}"
            absent = f"; Coulomb none here ({why})"
        if not self.sources:
            return "no damping" + absent
        shown = []
        for name in self.sources:
            if name == "loss factor" and self.loss_factor is not None:
                low = self.loss_factor_min
                if low is not None and low < self.loss_factor:
                    shown.append(f"loss factor {low:g}-{self.loss_factor:g}")
                else:
                    shown.append(f"loss factor {self.loss_factor:g}")
            elif name == "constant" and constant and self.constant_per_length is not None:
                kind = _CONSTANT_KIND[self.motion]
                unit = DEFAULT_UNITS[units][kind]  # the unit a case file writes it in
                if figure and units == "oilfield":
                    unit = _FIGURE_UNIT[self.motion]
                level = float(from_si(self.constant_per_length, kind, unit))
                shown.append(f"constant {level:.3g} {_SHOWN.get(unit, unit)}")
            elif name == "Coulomb":
                detail = self.coulomb_text(units)
                shown.append(f"Coulomb ({detail})" if detail else "Coulomb")
            elif name == "rig":
                shown.append("rig damping")
            else:
                shown.append(name)
        return "damping: " + " + ".join(shown) + absent

    def to_json(self) -> dict:
        """Plain values, SI (``displacement_amplitude_m``, ``angle_amplitude_rad`` ...)."""
        onset = self.torsional_onset_hz()
        return {
            "motion": self.motion,
            "sources": list(self.sources),
            "loss_factor": self.loss_factor,
            "loss_factor_min": self.loss_factor_min,
            "constant_per_length": self.constant_per_length,
            "coulomb_regime": self.coulomb_regime,
            "rotation_speed_rad_s": self.rotation_speed_rad_s,
            "displacement_amplitude_m": self.displacement_amplitude_m,
            "angle_amplitude_rad": self.angle_amplitude_rad,
            "angle_amplitude_range_rad": (
                None if self.angle_range_rad is None else list(self.angle_range_rad)
            ),
            "torsional_coulomb_onset_hz": None if onset is None else list(onset),
        }

    def merged(self, *others: DampingAssumptions) -> DampingAssumptions:
        """These assumptions and others' (the bit depths of a map): the sources' union, the
        widest amplitude range.

        Parameters
        ----------
        *others : DampingAssumptions
            Of the same motion.

        Returns
        -------
        DampingAssumptions
        """
        out = self
        for other in others:
            ranges = [r for r in (out.angle_range_rad, other.angle_range_rad) if r is not None]
            out = replace(
                out,
                sources=_union(out.sources, other.sources),
                loss_factor=_larger(out.loss_factor, other.loss_factor),
                loss_factor_min=_smaller(out.loss_factor_min, other.loss_factor_min),
                coulomb_regime=out.coulomb_regime or other.coulomb_regime,
                angle_range_rad=(
                    (min(r[0] for r in ranges), max(r[1] for r in ranges)) if ranges else None
                ),
            )
        return out


def _union(*groups) -> tuple[str, ...]:
    """Source names of several groups, in the order of :data:`DAMPING_SOURCE_NAMES`."""
    seen = dict.fromkeys(name for group in groups for name in group)
    known = [name for name in DAMPING_SOURCE_NAMES if name in seen]
    return tuple(known + [name for name in seen if name not in DAMPING_SOURCE_NAMES])


def _larger(a: float | None, b: float | None) -> float | None:
    values = [v for v in (a, b) if v is not None]
    return max(values) if values else None


def _smaller(a: float | None, b: float | None) -> float | None:
    values = [v for v in (a, b) if v is not None]
    return min(values) if values else None


def _beam_minimum(eta: np.ndarray, line) -> float | None:
    """The smallest loss factor of the line's pipe elements (springs have none), when it is
    below the largest; else None."""
    beams = eta[np.asarray(line.impedance, dtype=float) > 0.0]
    if beams.size == 0 or not np.any(beams > 0.0) or beams.min() >= beams.max():
        return None
    return float(beams.min())


def damping_assumptions(
    model,
    sources,
    *,
    each_point_rotation: bool = False,
    constant: bool = True,
    coulomb: bool | None = None,
) -> DampingAssumptions:
    """The :class:`DampingAssumptions` of a model's response.

    Parameters
    ----------
    model : drillwave.model.StringModel
        The model of the motion analysed (its damping sources, line and grid).
    sources : sequence of str
        What damps the response (:func:`drillwave.analysis.modes.damping_sources`).
    each_point_rotation : bool
        Each point of the analysis turns the string at its own speed (a bounce diagram):
        :attr:`DampingAssumptions.rotation_speed_rad_s` is then None.
    constant : bool
        Record the model's constant level (False when the analysis sets its own levels).
    coulomb : bool, optional
        Whether the analysis formed the Coulomb equivalent, when it decides that itself (an
        attenuation study scales it whatever the case says); default the case's
        ``damping.coulomb``.

    Returns
    -------
    DampingAssumptions
    """
    from drillwave.mechanics.damping import twist_amplitude_from_sliding

    sources = tuple(sources)
    damping = model.damping
    motion = model.motion
    eta = np.asarray(model.line.loss_factor, dtype=float)
    level = (
        damping.viscous_axial_n_s_per_m2
        if motion == "axial"
        else damping.viscous_torsional_nm_s_per_m
    )
    coulomb = bool(damping.coulomb) if coulomb is None else bool(coulomb)
    rotation: float | None = 0.0
    if damping.coulomb_regime == "from_operation":
        rotation = None if each_point_rotation else float(damping.rotation_speed_rad_s)
    angle_range = None
    if coulomb and motion == "torsional" and damping.angle_amplitude_rad is None:
        radius = 0.5 * np.asarray(model.grid.contact_od_m, dtype=float)
        theta = twist_amplitude_from_sliding(damping.displacement_amplitude_m, radius)
        angle_range = (float(np.min(theta)), float(np.max(theta)))
    return DampingAssumptions(
        motion=motion,
        sources=sources,
        loss_factor=float(eta.max()) if eta.size and np.any(eta > 0.0) else None,
        loss_factor_min=_beam_minimum(eta, model.line),
        constant_per_length=float(level) if constant and "constant" in sources else None,
        coulomb_regime=damping.coulomb_regime if coulomb else None,
        rotation_speed_rad_s=rotation,
        displacement_amplitude_m=float(damping.displacement_amplitude_m) if coulomb else None,
        angle_amplitude_rad=(
            float(damping.angle_amplitude_rad)
            if coulomb and motion == "torsional" and damping.angle_amplitude_rad is not None
            else None
        ),
        angle_range_rad=angle_range,
    )


__all__ = ["DAMPING_SOURCE_NAMES", "DampingAssumptions", "damping_assumptions"]


def damping_sources_text(sources) -> str:
    """``"damping: constant + mud + Coulomb"`` (``"rig"`` reads ``rig damping``), or
    ``"no damping"`` for an empty tuple; for titles and summaries.

    Parameters
    ----------
    sources : sequence of str
        :func:`damping_sources` names.

    Returns
    -------
    str
    """
    if not sources:
        return "no damping"
    shown = ["rig damping" if name == "rig" else name for name in sources]
    return "damping: " + " + ".join(shown)


class BoundariesAndDamping:
    """``assumptions_text()`` of a result with ``top``, ``bit``, ``damping_sources`` and
    (optionally) ``damping_assumptions``: the spectra, attenuation and recorder results."""

    def assumptions_text(self, units: str | None = None, *, figure: bool = False) -> str:
        """Boundaries and damping for a title or a summary: ``top rig, bit rock; damping: mud
        + Coulomb (reversing, X = 0.5 in)`` (what the result recorded; empty when it recorded
        neither).

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of the damping values; None for the case's.
        figure : bool
            For a figure's title (:meth:`DampingAssumptions.text`); default False.

        Returns
        -------
        str
        """
        shown = self.display_units(units)
        parts = []
        if self.top is not None and self.bit is not None:
            parts.append(f"top {self.top}, bit {self.bit}")
        assumed = getattr(self, "damping_assumptions", None)
        if assumed is not None:
            parts.append(assumed.text(shown, figure=figure))
        elif self.damping_sources is not None:
            parts.append(damping_sources_text(self.damping_sources))
        return "; ".join(parts)
