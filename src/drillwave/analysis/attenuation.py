"""Attenuation of axial vibration along the string and the AOT's acceleration at a recorder.

Shor (2016) §4.9.1: two downhole recorders at fixed distances above the bit; the ratio of the
axial acceleration amplitudes they see,

    Z_U/L = |a_upper| / |a_lower|,   a = −ω² U      (eq. 4.20; sign of a per docs/models/errata.md)

against bit depth, for a range of frictional damping (Fig. 4.20). At one frequency the ratio of
RMS values of harmonic signals is the ratio of their amplitudes, so eq. 4.20 needs no time
signal. Friction enters as the energy-equivalent viscous damping of Coulomb wall friction
(eq. 4.5, ``C = 4 μ N / (π ω X)`` per length, with the torque-and-drag normal force ``N`` of
each bit depth and the case's assumed amplitude ``X``, 0.5 in by default, §4.9.1). Each curve
scales that Coulomb damping by a factor (``friction_scales``; equivalently the friction factor
μ of eq. 4.5 with ``N`` held, or ``X`` divided by the factor); scale 1 is "as calculated by
Coulomb friction", larger scales are the blue→violet curves of Fig. 4.20. The curves always
include Coulomb wall friction, whether or not the case's damping section switches it on (this
is the analysis of frictional damping); scale 0 removes it. The case's other damping (constant,
mud, structural η) is kept in every curve.

With the bit source (``source="bit"``) the force at the bit is a unit force, so the sensors'
accelerations are transfer functions, **per unit force** at the bit (``m/s^2 per N``;
:attr:`AttenuationResult.acceleration_unit`); the ratio ``Z_U/L`` does not depend on the force.
With the AOT source they are the levels for the case's AOT force.

Shor (2016) §4.9.2, Fig. 4.24: the acceleration the AOT produces at a recorder a fixed
distance from it in the string, as the bit — and the tool with it — moves through the curve:
:func:`recorder`, with the case's own damping. The recorder's distance is **positive above
the tool** and negative below it; the dissertation's recorder is the MWD between the AOT and
the bit (§4.9.2), i.e. a negative distance. The response is steady harmonic at the AOT's
frequency, so the acceleration is reported as its amplitude (the peak, ``ω² |U|``) and as its
RMS, ``peak / √2``: downhole recorders store RMS and averaged values over a time window (§4.9.1,
Fig. 4.18–4.19, 4.24), not the peak of one cycle.

Sensors are taken at the grid node nearest to the asked position; the node MDs are reported.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from drillwave.analysis.assumptions import (
    BoundariesAndDamping,
    DampingAssumptions,
    damping_assumptions,
)
from drillwave.analysis.progress import Progress
from drillwave.analysis.spectra import check_frequencies, default_bit_depths_m
from drillwave.case import Case, as_case
from drillwave.errors import InputError
from drillwave.model import aot_components, aot_frequency_hz, check_bit_depths, models_for_depths
from drillwave.results import Result, length_text
from drillwave.string.grid import GRAVITY

SOURCES = ("bit", "aot")
"""Where the harmonic force acts: a unit force at the bit, or the case's AOTs."""

RECORDER_DEPTH_COUNT = 200
"""Bit depths of the default recorder curve (from 30 % of TD to TD): one engine call of one
frequency per depth, so 200 depths cost well under a second and resolve the curve's rise as
the AOT transits the build (Fig. 4.24)."""

RMS_PER_PEAK = 1.0 / np.sqrt(2.0)
"""RMS of a harmonic signal per its amplitude (peak) [-]."""

DEFAULT_FRICTION_SCALES = (1.0, 2.0, 4.0, 8.0)
"""Multiples of the Coulomb-equivalent damping drawn by default (Fig. 4.20: "as calculated by
Coulomb friction" and three levels of increasing friction)."""


# ------------------------------------------------------------------------------------------
# Pure array functions
# ------------------------------------------------------------------------------------------


def attenuation_ratio(displacement_upper, displacement_lower) -> np.ndarray:
    """``Z_U/L = |a_upper| / |a_lower|`` (Shor 2016 eq. 4.20).

    With ``a = −ω² U`` at one frequency the ω² cancels: the ratio of displacement amplitudes.

    Parameters
    ----------
    displacement_upper, displacement_lower : array_like, complex
        Displacements [m] at the upper and lower sensor (same shape).

    Returns
    -------
    ndarray
        The ratio [-] (< 1: the vibration decays upwards from the lower sensor).
    """
    return np.abs(np.asarray(displacement_upper)) / np.abs(np.asarray(displacement_lower))


def friction_damping_levels(base, coulomb, scales) -> np.ndarray:
    """Damping per length for each friction level: ``base + s · coulomb``.

    Parameters
    ----------
    base : array_like, shape (n,) or (n, 1)
        Damping without wall friction [N·s/m²].
    coulomb : array_like, shape (n,) or (n, 1)
        Coulomb-equivalent damping of the wall friction at scale 1 [N·s/m²].
    scales : array_like, shape (ns,)
        Friction scales [-].

    Returns
    -------
    ndarray, shape (n, ns)
        One column per level (the engine's frequency axis carries the levels).
    """
    b = np.asarray(base, dtype=float).reshape(-1, 1)
    c = np.asarray(coulomb, dtype=float).reshape(-1, 1)
    return b + c * np.asarray(scales, dtype=float)[np.newaxis, :]


# ------------------------------------------------------------------------------------------
# Results
# ------------------------------------------------------------------------------------------


def _label(scale: float) -> str:
    return f"coulomb x{scale:g}"


@dataclass(frozen=True, eq=False)
class AttenuationResult(BoundariesAndDamping, Result):
    """Attenuation between two sensors against bit depth (Shor 2016 Fig. 4.20).

    Attributes
    ----------
    bit_depth_m : ndarray, shape (nd,)
        [m].
    frequency_hz : float
        Frequency of the harmonic force [Hz].
    source : str
        ``bit`` (a unit force at the bit) or ``aot`` (the case's AOTs).
    upper_sensor_from_bit_m, lower_sensor_from_bit_m : float
        Asked distances of the sensors above the bit [m].
    upper_sensor_md_m, lower_sensor_md_m : ndarray, shape (nd,)
        MD of the sensor nodes at each bit depth [m].
    friction_scale : dict of str to float
        Scale of the Coulomb-equivalent damping of each curve [-].
    attenuation : dict of str to ndarray (nd,)
        ``Z_U/L`` per friction level [-].
    upper_acceleration_m_s2, lower_acceleration_m_s2 : dict of str to ndarray (nd,)
        Acceleration amplitudes at the sensors [m/s²] for the source's force: per unit force
        (``m/s^2 per N``) with the bit source (:attr:`acceleration_unit`).
    force_amplitude_n : float or None
        The source's force amplitude [N]: 1 for the bit source, the AOTs' total for the AOT
        source; None when not recorded.
    top, bit : str or None
        Boundary kinds used; None when not recorded.
    damping_sources : tuple of str or None
        The case's damping in every curve besides the scaled Coulomb equivalent
        (:func:`drillwave.analysis.modes.damping_sources`); None when not recorded.
    damping_assumptions : DampingAssumptions or None
        Their values and the Coulomb equivalent's regime and amplitude (each curve scales
        it); None when not recorded.
    """

    bit_depth_m: np.ndarray
    frequency_hz: float
    source: str
    upper_sensor_from_bit_m: float
    lower_sensor_from_bit_m: float
    upper_sensor_md_m: np.ndarray
    lower_sensor_md_m: np.ndarray
    friction_scale: dict
    attenuation: dict
    upper_acceleration_m_s2: dict
    lower_acceleration_m_s2: dict
    force_amplitude_n: float | None = None
    top: str | None = None
    bit: str | None = None
    damping_sources: tuple | None = None
    damping_assumptions: DampingAssumptions | None = None

    @property
    def per_unit_force(self) -> bool:
        """Whether the accelerations are per unit force at the bit (the bit source)."""
        return self.source == "bit"

    @property
    def acceleration_unit(self) -> str:
        """``m/s^2 per N`` for the bit source, ``m/s^2`` for the AOT source."""
        return "m/s^2 per N" if self.per_unit_force else "m/s^2"

    def shown_acceleration_unit(self, units: str | None = None) -> str:
        """:attr:`acceleration_unit` in a unit system: ``ft/s^2 per lbf`` (bit source) or
        ``ft/s^2`` for an oilfield case.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            None for the case's.

        Returns
        -------
        str
        """
        if self.display_units(units) == "si":
            return self.acceleration_unit
        return "ft/s^2 per lbf" if self.per_unit_force else "ft/s^2"

    def excitation_text(self, units: str | None = None) -> str:
        """``a unit force at the bit`` or ``the AOT force 5.2 klbf``, for human lines.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of the force; None for the case's.

        Returns
        -------
        str
        """
        if self.per_unit_force or self.force_amplitude_n is None:
            return "a unit force at the bit" if self.per_unit_force else "the AOT force"
        return f"the AOT force {_force_text(self.force_amplitude_n, self.display_units(units))}"

    def to_json(self) -> dict:
        """``{"bit_depth_m", "attenuation": {"<label>": [...]}, ...}``; the accelerations'
        unit (``acceleration_unit``: ``m/s^2 per N`` with the bit source), ``per_unit_force``,
        ``force_amplitude_n``, ``top``, ``bit`` and ``damping_sources`` after the keys of
        old."""
        return {
            "bit_depth_m": self.bit_depth_m.tolist(),
            "attenuation": {k: v.tolist() for k, v in self.attenuation.items()},
            "friction_scale": dict(self.friction_scale),
            "frequency_hz": self.frequency_hz,
            "source": self.source,
            "upper_sensor_from_bit_m": self.upper_sensor_from_bit_m,
            "lower_sensor_from_bit_m": self.lower_sensor_from_bit_m,
            "upper_sensor_md_m": self.upper_sensor_md_m.tolist(),
            "lower_sensor_md_m": self.lower_sensor_md_m.tolist(),
            "upper_acceleration_m_s2": {
                k: v.tolist() for k, v in self.upper_acceleration_m_s2.items()
            },
            "lower_acceleration_m_s2": {
                k: v.tolist() for k, v in self.lower_acceleration_m_s2.items()
            },
            "acceleration_unit": self.acceleration_unit,
            "per_unit_force": self.per_unit_force,
            "force_amplitude_n": self.force_amplitude_n,
            "top": self.top,
            "bit": self.bit,
            "damping_sources": None if self.damping_sources is None else list(self.damping_sources),
            "damping_assumptions": (
                None if self.damping_assumptions is None else self.damping_assumptions.to_json()
            ),
        }

    def to_dataframe(self):
        """One row per (curve, bit depth): ``curve, friction_scale, bit_depth_m, attenuation,
        upper_sensor_md_m, lower_sensor_md_m, upper_acceleration_m_s2,
        lower_acceleration_m_s2``.

        Returns
        -------
        pandas.DataFrame
        """
        import pandas as pd

        frames = [
            pd.DataFrame(
                {
                    "curve": label,
                    "friction_scale": float(self.friction_scale[label]),
                    "bit_depth_m": self.bit_depth_m,
                    "attenuation": np.asarray(z),
                    "upper_sensor_md_m": self.upper_sensor_md_m,
                    "lower_sensor_md_m": self.lower_sensor_md_m,
                    "upper_acceleration_m_s2": np.asarray(self.upper_acceleration_m_s2[label]),
                    "lower_acceleration_m_s2": np.asarray(self.lower_acceleration_m_s2[label]),
                }
            )
            for label, z in self.attenuation.items()
        ]
        return pd.concat(frames, ignore_index=True)

    def summary(self, units: str | None = None) -> str:
        """The findings of ``drillwave attenuation``: the bit depths and curves (first line),
        the boundaries and the damping with its assumptions, then per curve the range of
        ``Z_U/L`` over the bit depths and its value at the deepest.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of the AOT force, the lengths and the accelerations' unit; None for
            the case's.

        Returns
        -------
        str
        """
        from drillwave.results import heading, length_text

        shown = self.display_units(units)
        lines = [
            heading(
                self,
                f"attenuation Z_U/L at {self.bit_depth_m.size} bit depths, curves "
                f"{', '.join(self.attenuation)}; sensor accelerations for "
                f"{self.excitation_text(shown)} [{self.shown_acceleration_unit(shown)}]",
            ),
            f"  sensors {length_text(self.upper_sensor_from_bit_m, shown)} and "
            f"{length_text(self.lower_sensor_from_bit_m, shown)} above the bit, "
            f"{self.frequency_hz:g} Hz",
        ]
        assumed = self.assumptions_text(shown)
        if assumed:
            lines.append(f"  {assumed} (the Coulomb part × each curve's scale)")
        deepest = int(np.argmax(self.bit_depth_m))
        at = _depth_text(self.bit_depth_m[deepest], shown)
        for label, z in self.attenuation.items():
            z = np.asarray(z, dtype=float)
            lines.append(
                f"  {label}: Z_U/L {z.min():.3g} to {z.max():.3g} (mean {z.mean():.3g}); "
                f"{z[deepest]:.3g} with the bit at {at}"
            )
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """``Z_U/L`` against bit depth, one curve per friction level (low red → high violet)
        (:func:`drillwave.plot.attenuation.plot_attenuation`).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Display unit of the bit depth (m or ft); None for the case's (:attr:`case_units`).
            The data stay SI.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.attenuation import plot_attenuation

        units = self.display_units(units)
        return plot_attenuation(self, ax=ax, units=units)


@dataclass(frozen=True, eq=False)
class RecorderResult(BoundariesAndDamping, Result):
    """Acceleration the AOT produces at a recorder as the tool moves (Shor 2016 Fig. 4.24).

    Attributes
    ----------
    bit_depth_m, aot_md_m, recorder_md_m : ndarray, shape (nd,)
        Bit depth, MD of the AOT's force node and of the recorder node [m].
    acceleration_m_s2 : ndarray, shape (nd,)
        Axial acceleration amplitude (peak) ``ω² |U|`` at the recorder [m/s²]; its RMS is
        :attr:`acceleration_rms_m_s2`.
    frequency_hz : float
        AOT frequency [Hz].
    force_n : float
        Total AOT force amplitude [N].
    recorder_from_aot_m : float
        Asked distance of the recorder from the AOT's force node [m]: positive above the
        tool, negative below it (the MWD of Shor 2016 §4.9.2, between the AOT and the bit).
    top, bit : str or None
        Boundary kinds used; None when not recorded.
    damping_sources : tuple of str or None
        What dissipated energy at any bit depth
        (:func:`drillwave.analysis.modes.damping_sources`); None when not recorded.
    damping_assumptions : DampingAssumptions or None
        Their values and assumptions (Coulomb regime and amplitude); None when not recorded.
    """

    bit_depth_m: np.ndarray
    aot_md_m: np.ndarray
    recorder_md_m: np.ndarray
    acceleration_m_s2: np.ndarray
    frequency_hz: float
    force_n: float
    recorder_from_aot_m: float
    top: str | None = None
    bit: str | None = None
    damping_sources: tuple | None = None
    damping_assumptions: DampingAssumptions | None = None

    def force_text(self, units: str | None = None) -> str:
        """The AOT force for human lines: ``"4.48 klbf"``, ``"19.9 kN"``.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            None for the case's.

        Returns
        -------
        str
        """
        return _force_text(self.force_n, self.display_units(units))

    @property
    def acceleration_g(self) -> np.ndarray:
        """Acceleration amplitude (peak) in standard gravities [-]."""
        return self.acceleration_m_s2 / GRAVITY

    @property
    def acceleration_rms_m_s2(self) -> np.ndarray:
        """RMS of the acceleration at the recorder [m/s²]: ``peak / √2``, the RMS of the
        steady harmonic signal (what downhole recorders store, Shor 2016 §4.9.1)."""
        return self.acceleration_m_s2 * RMS_PER_PEAK

    @property
    def acceleration_rms_g(self) -> np.ndarray:
        """RMS of the acceleration in standard gravities [-] (:attr:`acceleration_rms_m_s2`)."""
        return self.acceleration_rms_m_s2 / GRAVITY

    def to_json(self) -> dict:
        """``{"bit_depth_m", "aot_md_m", "recorder_md_m", "acceleration_m_s2",
        "acceleration_g", ...}``: ``acceleration_m_s2`` and ``acceleration_g`` are the peak
        (amplitude), ``acceleration_rms_m_s2`` and ``acceleration_rms_g`` the RMS (peak / √2,
        the signal being harmonic); ``recorder_from_aot_m`` is positive above the tool,
        negative below; ``top``, ``bit``, ``damping_sources`` where recorded."""
        return {
            "bit_depth_m": self.bit_depth_m.tolist(),
            "aot_md_m": self.aot_md_m.tolist(),
            "recorder_md_m": self.recorder_md_m.tolist(),
            "acceleration_m_s2": self.acceleration_m_s2.tolist(),
            "acceleration_g": self.acceleration_g.tolist(),
            "frequency_hz": self.frequency_hz,
            "force_n": self.force_n,
            "recorder_from_aot_m": self.recorder_from_aot_m,
            "acceleration_rms_m_s2": self.acceleration_rms_m_s2.tolist(),
            "acceleration_rms_g": self.acceleration_rms_g.tolist(),
            "rms_per_peak": float(RMS_PER_PEAK),
            "top": self.top,
            "bit": self.bit,
            "damping_sources": None if self.damping_sources is None else list(self.damping_sources),
            "damping_assumptions": (
                None if self.damping_assumptions is None else self.damping_assumptions.to_json()
            ),
        }

    def to_dataframe(self):
        """One row per bit depth: ``bit_depth_m, aot_md_m, recorder_md_m,
        acceleration_m_s2, acceleration_g`` (the peak), ``acceleration_rms_m_s2,
        acceleration_rms_g`` (peak / √2).

        Returns
        -------
        pandas.DataFrame
        """
        import pandas as pd

        return pd.DataFrame(
            {
                "bit_depth_m": self.bit_depth_m,
                "aot_md_m": self.aot_md_m,
                "recorder_md_m": self.recorder_md_m,
                "acceleration_m_s2": self.acceleration_m_s2,
                "acceleration_g": self.acceleration_g,
                "acceleration_rms_m_s2": self.acceleration_rms_m_s2,
                "acceleration_rms_g": self.acceleration_rms_g,
            }
        )

    def summary(self, units: str | None = None) -> str:
        """The findings of ``drillwave recorder``: the largest acceleration at the recorder
        over the bit depths, peak and RMS (first line), where the recorder is, the damping
        with its assumptions, and the bit depths of the largest and the smallest acceleration
        and the value at the deepest.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of the lengths and the force (the acceleration is in g); None for the
            case's.

        Returns
        -------
        str
        """
        from drillwave.results import heading, length_text

        shown = self.display_units(units)
        g = np.asarray(self.acceleration_g, dtype=float)
        rms = np.asarray(self.acceleration_rms_g, dtype=float)
        side = "above" if self.recorder_from_aot_m >= 0 else "below"
        lines = [
            heading(
                self,
                f"AOT acceleration at the recorder, max {float(np.max(g)):.3f} g "
                f"over {self.bit_depth_m.size} bit depths (peak; RMS "
                f"{float(np.max(rms)):.3f} g = peak/√2, harmonic)",
            ),
            f"  recorder {length_text(abs(self.recorder_from_aot_m), shown)} {side} the AOT "
            f"({self.force_text(shown)} at {self.frequency_hz:g} Hz)",
        ]
        assumed = self.assumptions_text(shown)
        if assumed:
            lines.append(f"  {assumed}")
        for what, i in (("largest", int(np.argmax(g))), ("smallest", int(np.argmin(g)))):
            lines.append(
                f"  {what} with the bit at {_depth_text(self.bit_depth_m[i], shown)}: "
                f"{g[i]:.3f} g peak, {rms[i]:.3f} g RMS"
            )
        deepest = int(np.argmax(self.bit_depth_m))
        lines.append(
            f"  with the bit at {_depth_text(self.bit_depth_m[deepest], shown)}: "
            f"{g[deepest]:.3f} g peak, {rms[deepest]:.3f} g RMS"
        )
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """Acceleration at the recorder [g] against bit depth, peak and RMS
        (:func:`drillwave.plot.attenuation.plot_recorder`).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Display unit of the bit depth and of the recorder's distance in the title (m or
            ft); None for the case's (:attr:`case_units`). The data stay SI.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.attenuation import plot_recorder

        units = self.display_units(units)
        return plot_recorder(self, ax=ax, units=units)


# ------------------------------------------------------------------------------------------
# Helpers
# ------------------------------------------------------------------------------------------


def _aots(case: Case, parameter: str | None):
    """The case's AOTs; without any, an error about ``parameter`` (which asked for them) or,
    when None, about the case's string."""
    aots = aot_components(case)
    if not aots:
        if parameter is None:
            raise InputError(
                "the case has no aot component in its string (kind: aot)",
                file=case.source,
                where="string",
            )
        raise InputError(
            "the case has no aot component in its string; add one or use the bit source",
            parameter=parameter,
        )
    return aots


def _aot_frequency(case: Case, where: str = "frequency_hz") -> float:
    """The common frequency of the case's AOTs [Hz]."""
    freqs = {aot_frequency_hz(case, comp) for _, comp in _aots(case, None)}
    if len(freqs) > 1:
        raise InputError(
            "the case's AOTs run at different frequencies "
            f"({', '.join(f'{f:g}' for f in sorted(freqs))} Hz); give the frequency",
            parameter=where,
        )
    return freqs.pop()


def _depth_text(depth_m: float, units: str) -> str:
    """A bit depth for a summary line, to 0.1 of the case's length unit: ``3452.3 ft``."""
    from drillwave.results import length_unit
    from drillwave.units import from_si

    unit = length_unit(units)
    return f"{float(from_si(float(depth_m), 'length', unit)):.1f} {unit}"


def _force_text(force_n: float, units: str) -> str:
    """A force for human lines in a unit system: ``"5.2 klbf"``, ``"23.1 kN"``."""
    from drillwave.units import display_units, from_si

    unit = display_units(units)["force"]
    return f"{float(from_si(float(force_n), 'force', unit)):.3g} {unit}"


def _distance(value, where: str) -> float:
    try:
        d = float(value)
    except (TypeError, ValueError):
        raise InputError("give a distance in metres", parameter=where) from None
    if not np.isfinite(d):
        raise InputError("the distance must be finite [m]", parameter=where)
    return d


# ------------------------------------------------------------------------------------------
# Case entry points
# ------------------------------------------------------------------------------------------


def attenuation(
    case: Case,
    *,
    upper_sensor_from_bit_m: float,
    lower_sensor_from_bit_m: float,
    frequency_hz: float | None = None,
    source: str = "bit",
    bit_depths_m=None,
    friction_scales: Sequence[float] = DEFAULT_FRICTION_SCALES,
    top: str | None = None,
    bit: str | None = None,
) -> AttenuationResult:
    """Attenuation ``Z_U/L`` between two sensors against bit depth (Shor 2016 eq. 4.20).

    Parameters
    ----------
    case : Case
    upper_sensor_from_bit_m, lower_sensor_from_bit_m : float
        Distances of the two sensors above the bit [m] (they travel with the BHA); the upper
        one must be farther from the bit, both inside the string at every bit depth.
    frequency_hz : float, optional
        Frequency of the harmonic force [Hz], > 0; default the AOT's frequency when the case
        has an AOT; required otherwise.
    source : {'bit', 'aot'}
        A unit axial force at the bit (bit–rock excitation) or the case's AOT forces at their
        nodes.
    bit_depths_m : array_like, optional
        Bit depths [m]; default 40 from 30 % of TD to TD.
    friction_scales : sequence of float
        Multiples (≥ 0) of the Coulomb-equivalent damping, one curve each (module notes).
    top, bit : str, optional
        Attachment kinds (default the case's, see :func:`drillwave.model.build_model`).

    Returns
    -------
    AttenuationResult
        With the bit source its accelerations are per unit force at the bit (``m/s^2 per
        N``); the ratio does not depend on the force.

    Raises
    ------
    InputError
        Upper sensor not above the lower one or outside the string
        (``upper_sensor_from_bit_m``, ``lower_sensor_from_bit_m``), frequency ≤ 0 or missing
        (``frequency_hz``), ``source="aot"`` without an AOT or an unknown source (``source``),
        bit depths outside the well path (``bit_depths_m``), bad friction scales
        (``friction_scales``).
    """
    case = as_case(case)
    from drillwave.frequency.solve import solve
    from drillwave.string.builder import well_survey

    if source not in SOURCES:
        raise InputError(
            f"source '{source}' is not one of {', '.join(SOURCES)}", parameter="source"
        )
    if source == "aot":
        _aots(case, "source")
    if frequency_hz is None:
        if not aot_components(case):
            raise InputError(
                "the case has no AOT to take the frequency from; give the frequency [Hz]",
                parameter="frequency_hz",
            )
        frequency = _aot_frequency(case)
    else:
        frequency = float(check_frequencies(frequency_hz)[0])
        if np.size(frequency_hz) != 1:
            raise InputError("give one frequency [Hz]", parameter="frequency_hz")
    scales = np.atleast_1d(np.asarray(friction_scales, dtype=float))
    if scales.ndim != 1 or scales.size == 0:
        raise InputError("give one or more friction scales", parameter="friction_scales")
    if not np.all(np.isfinite(scales)) or np.any(scales < 0):
        raise InputError("friction scales must be finite and >= 0", parameter="friction_scales")
    upper = _distance(upper_sensor_from_bit_m, "upper_sensor_from_bit_m")
    lower = _distance(lower_sensor_from_bit_m, "lower_sensor_from_bit_m")
    units = case.units  # the errors' lengths in the case's units

    def shown(value_m: float) -> str:
        return length_text(value_m, units)

    if lower < 0:
        raise InputError(
            f"the lower sensor must be at or above the bit (distance >= 0), got {shown(lower)}",
            parameter="lower_sensor_from_bit_m",
        )
    if upper <= lower:
        raise InputError(
            f"the upper sensor ({shown(upper)} above the bit) must be farther above the bit "
            f"than the lower sensor ({shown(lower)})",
            parameter="upper_sensor_from_bit_m",
        )
    survey = well_survey(case)
    depths = check_bit_depths(
        case, default_bit_depths_m(case) if bit_depths_m is None else bit_depths_m, survey
    )
    if upper >= float(depths.min()):
        raise InputError(
            f"the upper sensor ({shown(upper)} above the bit) is outside the string at the "
            f"shallowest bit depth {shown(float(depths.min()))}",
            parameter="upper_sensor_from_bit_m",
        )
    models = models_for_depths(case, depths, motion="axial", top=top, bit=bit, survey=survey)
    from drillwave.analysis.modes import damping_sources, merge_damping_sources

    omega = 2.0 * np.pi * frequency
    f_columns = np.full(scales.size, frequency)  # the engine's frequency axis carries the levels
    found: list[tuple[str, ...]] = []
    assumed = []
    progress = Progress("attenuation", depths.size, "bit depths")
    force = 1.0
    z = np.empty((depths.size, scales.size))
    au = np.empty_like(z)
    al = np.empty_like(z)
    upper_md = np.empty(depths.size)
    lower_md = np.empty(depths.size)
    for i, model in enumerate(models):
        grid = model.grid
        # The case's constant and mud damping in every curve; the Coulomb equivalent of the
        # wall friction at the case's amplitude, scaled per curve (whatever damping.coulomb).
        parts = model.damping_breakdown(np.array([frequency]), coulomb=True)
        base = (parts.constant + parts.mud)[:, 0]
        damping = friction_damping_levels(base, parts.coulomb[:, 0], scales)
        found.append(damping_sources(model, [frequency], breakdown=parts))
        assumed.append(damping_assumptions(model, found[-1], coulomb=True))
        progress.advance()
        sources = model.aot_sources() if source == "aot" else (model.bit_source(1.0),)
        if source == "aot":
            force = float(abs(sum(s.amplitude for s in sources)))
        response = solve(
            grid,
            f_columns,
            motion="axial",
            top=model.top,
            bit=model.bit,
            sources=sources,
            damping_per_length=(damping),
        )
        nu = grid.node_at(grid.bit_depth_m - upper)
        nl = grid.node_at(grid.bit_depth_m - lower)
        upper_md[i] = grid.node_md_m[nu]
        lower_md[i] = grid.node_md_m[nl]
        du, dl = response.displacement[nu], response.displacement[nl]
        if np.any(np.abs(dl) == 0):
            raise InputError(
                "the lower sensor sits on a node that does not move (a fixed bit?); move it "
                "above the bit",
                parameter="lower_sensor_from_bit_m",
            )
        z[i] = attenuation_ratio(du, dl)
        au[i] = omega**2 * np.abs(du)
        al[i] = omega**2 * np.abs(dl)
    progress.done()
    labels = [_label(s) for s in scales]
    return AttenuationResult(
        bit_depth_m=depths,
        frequency_hz=frequency,
        source=source,
        upper_sensor_from_bit_m=upper,
        lower_sensor_from_bit_m=lower,
        upper_sensor_md_m=upper_md,
        lower_sensor_md_m=lower_md,
        friction_scale={lab: float(s) for lab, s in zip(labels, scales, strict=True)},
        attenuation={lab: z[:, k] for k, lab in enumerate(labels)},
        upper_acceleration_m_s2={lab: au[:, k] for k, lab in enumerate(labels)},
        lower_acceleration_m_s2={lab: al[:, k] for k, lab in enumerate(labels)},
        force_amplitude_n=force,
        top=model.top_kind,
        bit=model.bit_kind,
        damping_sources=merge_damping_sources(*found),
        damping_assumptions=assumed[0].merged(*assumed[1:]),
        case_units=case.units,
        case_label=case.name,
    )


def recorder(
    case: Case,
    *,
    recorder_from_aot_m: float,
    bit_depths_m=None,
    top: str | None = None,
    bit: str | None = None,
) -> RecorderResult:
    """Acceleration amplitude the AOT produces at a recorder as the tool moves (Fig. 4.24).

    Shor (2016) §4.9.2. The recorder sits a fixed distance from the AOT in the string (it is
    part of the BHA or the string and travels with the tool); the AOT's force (eq. 4.8–4.9 or
    as given) acts at its node at its frequency, with the case's damping (Coulomb friction
    from the torque-and-drag normal force of every bit depth when the case asks for it). With
    several AOTs all act; the distance is measured from the uppermost. The acceleration is
    reported as its amplitude (peak) and as its RMS (peak / √2, the response being harmonic):
    Fig. 4.24 and §4.9.1 speak of averaged / RMS recorder values.

    Parameters
    ----------
    case : Case
        A case with at least one ``aot`` component.
    recorder_from_aot_m : float
        Distance of the recorder from the AOT's force node [m], **positive above the tool**
        (towards the surface), negative below it. The dissertation's recorder, the MWD between
        the AOT and the bit (§4.9.2), is below the tool: a negative distance. It must lie
        inside the string at every bit depth.
    bit_depths_m : array_like, optional
        Bit depths [m]; default :data:`RECORDER_DEPTH_COUNT` (200) from 30 % of TD to TD.
    top, bit : str, optional
        Boundary kinds (default the case's).

    Returns
    -------
    RecorderResult

    Raises
    ------
    InputError
        No AOT in the case (the case's ``string``), recorder outside the string
        (``recorder_from_aot_m``), bit depths outside the well path (``bit_depths_m``).
    """
    case = as_case(case)
    from drillwave.frequency.solve import solve
    from drillwave.string.builder import well_survey

    aots = _aots(case, None)
    frequency = _aot_frequency(case)
    distance = _distance(recorder_from_aot_m, "recorder_from_aot_m")
    survey = well_survey(case)
    depths = check_bit_depths(
        case,
        default_bit_depths_m(case, RECORDER_DEPTH_COUNT) if bit_depths_m is None else bit_depths_m,
        survey,
    )
    models = models_for_depths(case, depths, motion="axial", top=top, bit=bit, survey=survey)
    from drillwave.analysis.modes import damping_sources, merge_damping_sources

    found: list[tuple[str, ...]] = []
    assumed = []
    progress = Progress("recorder", depths.size, "bit depths")
    f = np.array([frequency])
    omega = 2.0 * np.pi * frequency
    first = aots[0][0]
    acc = np.empty(depths.size)
    aot_md = np.empty(depths.size)
    rec_md = np.empty(depths.size)
    force = 0.0
    for i, (depth, model) in enumerate(zip(depths, models, strict=True)):
        grid = model.grid
        node = next(tool.node for tool in model.aots if tool.index == first)
        target = grid.node_md_m[node] - distance
        if target < -1e-9 or target > grid.bit_depth_m + 1e-9:
            raise InputError(
                f"the recorder ({length_text(distance, case.units)} above the AOT) is outside "
                f"the string at bit depth {length_text(float(depth), case.units)}, where the "
                f"AOT is at MD {length_text(float(grid.node_md_m[node]), case.units)}; allowed: "
                f"{length_text(float(grid.node_md_m[node] - grid.bit_depth_m), case.units)} "
                f"(below it) to {length_text(float(grid.node_md_m[node]), case.units)}",
                parameter="recorder_from_aot_m",
            )
        sources = model.aot_sources()
        force = float(abs(sum(s.amplitude for s in sources)))
        parts = model.damping_breakdown(f)
        found.append(damping_sources(model, f, breakdown=parts))
        assumed.append(damping_assumptions(model, found[-1]))
        progress.advance()
        response = solve(
            grid,
            f,
            motion="axial",
            top=model.top,
            bit=model.bit,
            sources=sources,
            damping_per_length=parts.total,
        )
        rnode = grid.node_at(target)
        acc[i] = omega**2 * abs(response.displacement[rnode, 0])
        aot_md[i] = grid.node_md_m[node]
        rec_md[i] = grid.node_md_m[rnode]
    progress.done()
    return RecorderResult(
        bit_depth_m=depths,
        aot_md_m=aot_md,
        recorder_md_m=rec_md,
        acceleration_m_s2=acc,
        frequency_hz=frequency,
        force_n=force,
        recorder_from_aot_m=distance,
        top=model.top_kind,
        bit=model.bit_kind,
        damping_sources=merge_damping_sources(*found),
        damping_assumptions=assumed[0].merged(*assumed[1:]),
        case_units=case.units,
        case_label=case.name,
    )
