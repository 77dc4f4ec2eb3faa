"""The results of the frequency intensity maps (Shor 2016 §4.8): what they are per, where the
sensor is, their strongest peaks.

:class:`SpectraResult` (a map over bit depths and frequencies) and
:class:`FormationSpectraResult` (curves per bit–rock spring) are made by
:func:`drillwave.analysis.spectra.spectra` and :func:`~drillwave.analysis.spectra.formation_spectra`
(which re-exports everything here). :class:`BitExcitation` says what their magnitudes are per
(a unit force at the bit by default), in the case's units (``ft/s^2 per lbf`` oilfield);
:func:`refine_peaks_of` refines the strongest peaks the summaries report.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drillwave.analysis.assumptions import BoundariesAndDamping, DampingAssumptions
from drillwave.results import Result

_OILFIELD_UNITS = {
    "m/s^2": "ft/s^2",
    "m": "in",
    "N": "lbf",
    "rad/s^2": "rad/s^2",
    "rad": "rad",
    "N.m": "ft-lbf",
}
"""The unit an oilfield summary or figure shows each SI unit of :data:`_UNITS` in."""


def zero_at_sensor(
    quantity: str, at: str | None, top: str | None, bit: str | None, motion: str = "axial"
):
    """Why a sensor's quantity is zero at every frequency because of a boundary, or None.

    A fixed end does not move (displacement and acceleration zero there); a free end carries
    no force (the force at a free top or free bit is zero). Elsewhere, and at a spring, a rig
    or a rock spring, nothing is zero by construction.

    Parameters
    ----------
    quantity : {'acceleration', 'displacement', 'force'}
    at : {'surface', 'bit'} or None
        The end the sensor node is at (None: inside the string).
    top, bit : str or None
        Boundary kinds (``fixed``, ``free``, ``rig``; ``free``, ``fixed``, ``rock``).
    motion : {'axial', 'torsional'}
        For the advice (the rig is an axial top only).

    Returns
    -------
    tuple of (str, str) or None
        ``(reason, what to do)``: ``("the top is fixed (it does not move)", "use a free top
        ...")``.
    """
    moves = quantity in ("acceleration", "displacement")
    if at == "surface":
        if moves and top == "fixed":
            other = (
                "a free top (top='free')"
                if motion == "torsional"
                else "a free top or the rig (top='free' or 'rig')"
            )
            return (
                "the top is fixed (it does not move)",
                f"use {other} or a sensor below the surface",
            )
        if not moves and top == "free":
            return (
                "the top is free (no force at a free end)",
                "use quantity acceleration or displacement, or another top",
            )
    if at == "bit":
        if moves and bit == "fixed":
            return (
                "the bit is fixed (it does not move)",
                "use a free bit or a rock spring (bit='free' or 'rock') or a sensor above the bit",
            )
        if not moves and bit == "free":
            return (
                "the bit is free (no force at a free end)",
                "use quantity acceleration or displacement, or a rock spring or fixed bit "
                "(bit='rock' or 'fixed')",
            )
    return None


def sensor_text(label: str, mode: str | None, position_m: float | None, units: str) -> str:
    """Where a sensor is, for human lines, with its length in a unit system.

    ``"100 ft above the bit"`` or ``"MD 7000 ft"`` in ``oilfield`` for the SI labels
    ``"30.48 m above the bit"`` and ``"MD 2133.6 m"`` of :func:`resolve_sensor`; ``bit`` and
    ``surface`` as they are.

    Parameters
    ----------
    label : str
        The SI label (:func:`resolve_sensor`, a result's ``sensor``).
    mode : {'bit', 'surface', 'md', 'from_bit'} or None
        As :func:`resolve_sensor` returns it; None to read mode and position from ``label``
        (a result that did not record them).
    position_m : float or None
        MD (``md``) or distance above the bit (``from_bit``) [m].
    units : {'si', 'oilfield'}
        Unit system of the length.

    Returns
    -------
    str
    """
    import re

    from drillwave.results import length_text

    if mode is None or position_m is None:
        number = r"([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)"
        found = re.fullmatch(rf"MD {number} m|{number} m above the bit", label)
        if found is None:
            return label
        mode = "md" if found.group(1) is not None else "from_bit"
        position_m = float(found.group(1) or found.group(2))
    if mode == "md":
        return f"MD {length_text(position_m, units)}"
    if mode == "from_bit":
        return f"{length_text(position_m, units)} above the bit"
    return label


# ------------------------------------------------------------------------------------------
# Results
# ------------------------------------------------------------------------------------------


class BitExcitation(BoundariesAndDamping):
    """What a spectra result's magnitudes are for: the harmonic force (torque) at the bit.

    Shared by :class:`SpectraResult` and :class:`FormationSpectraResult` (which carry
    ``force_amplitude``, ``motion``, ``quantity`` and ``unit``). With the default unit
    amplitude the magnitudes are transfer functions, *per unit force* at the bit
    (``m/s^2 per N``; ``rad/s^2 per N.m`` in torsion); with a force given (``force_n``,
    ``--force``) they are the levels for that force.
    """

    @property
    def per_unit_force(self) -> bool:
        """Whether the magnitudes are per unit force (torque) at the bit (amplitude 1)."""
        return float(self.force_amplitude) == 1.0

    @property
    def force_unit(self) -> str:
        """Unit of the excitation: ``N`` (axial) or ``N.m`` (torsional)."""
        return "N.m" if self.motion == "torsional" else "N"

    @property
    def magnitude_unit(self) -> str:
        """Unit of the magnitudes as they are meant: ``m/s^2 per N`` per unit force, else
        :attr:`unit` (the level for :attr:`force_amplitude`)."""
        return f"{self.unit} per {self.force_unit}" if self.per_unit_force else self.unit

    def shown_magnitude_unit(self, units: str | None = None) -> str:
        """:attr:`magnitude_unit` in a unit system: ``ft/s^2 per lbf`` for an oilfield case
        (per unit force), ``ft/s^2`` for a given force; SI as it is.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            None for the case's.

        Returns
        -------
        str
        """
        if self.display_units(units) == "si":
            return self.magnitude_unit
        shown = _OILFIELD_UNITS.get(self.unit, self.unit)
        if not self.per_unit_force:
            return shown
        return f"{shown} per {_OILFIELD_UNITS.get(self.force_unit, self.force_unit)}"

    def magnitude_scale(self, units: str | None = None) -> float:
        """Factor from the SI magnitudes to :meth:`shown_magnitude_unit` [-].

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            None for the case's.

        Returns
        -------
        float
        """
        from drillwave.units import convert

        if self.display_units(units) == "si":
            return 1.0
        scale = convert(1.0, self.unit, _OILFIELD_UNITS.get(self.unit, self.unit))
        if self.per_unit_force:  # per lbf: a lbf is 4.448 N, so 4.448 times the response
            scale /= convert(1.0, self.force_unit, _OILFIELD_UNITS.get(self.force_unit))
        return float(scale)

    def excitation_text(self, units: str | None = None) -> str:
        """``per unit force at the bit`` (``per unit torque`` in torsion), or ``for a 5 klbf
        force at the bit`` with the amplitude in a unit system.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of the force (kN or klbf) or torque (N.m or ft-lbf); None for the
            case's.

        Returns
        -------
        str
        """
        from drillwave.units import display_units, from_si

        what = "torque" if self.motion == "torsional" else "force"
        if self.per_unit_force:
            return f"per unit {what} at the bit"
        unit = display_units(self.display_units(units))[what]
        value = float(from_si(float(self.force_amplitude), what, unit))
        return f"for a {value:.4g} {unit} {what} at the bit"

    def magnitude_label(self, units: str | None = None) -> str:
        """Axis label of the magnitudes: ``|acceleration| per unit force at the bit [m/s^2 per
        N]`` or ``|acceleration| for a 5 klbf force at the bit [m/s^2]``.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of the force and of the magnitudes in the label (ft/s^2 per lbf in an
            oilfield one, :meth:`shown_magnitude_unit`); None for the case's.

        Returns
        -------
        str
        """
        return (
            f"|{self.quantity}| {self.excitation_text(units)} [{self.shown_magnitude_unit(units)}]"
        )

    def _excitation_json(self) -> dict:
        amplitude = "torque_amplitude_nm" if self.motion == "torsional" else "force_amplitude_n"
        return {
            "magnitude_unit": self.magnitude_unit,
            "per_unit_force": self.per_unit_force,
            "force_unit": self.force_unit,
            amplitude: float(self.force_amplitude),
        }

    def zero_reason(self) -> str | None:
        """Why the quantity at the sensor is zero at every frequency (:func:`zero_at_sensor`:
        ``"the top is fixed (it does not move)"``), or None when no boundary makes it so.

        The sensor is at the surface when its node's MD is 0 at every bit depth, at the bit
        when it is the bit depth at every one.

        Returns
        -------
        str or None
        """
        md = np.atleast_1d(np.asarray(self.sensor_md_m, dtype=float))
        depth = np.atleast_1d(np.asarray(self.bit_depth_m, dtype=float))
        at = "surface" if np.all(md == 0.0) else "bit" if np.allclose(md, depth, rtol=0.0) else None
        why = zero_at_sensor(self.quantity, at, self.top, self.bit, self.motion)
        return None if why is None else why[0]

    def sensor_label(self, units: str | None = None) -> str:
        """Where the sensor is, its length in a unit system (:func:`sensor_text`).

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            None for the case's.

        Returns
        -------
        str
            ``bit``, ``surface``, ``MD 7000 ft``, ``100 ft above the bit`` ...
        """
        return sensor_text(
            self.sensor, self.sensor_mode, self.sensor_position_m, self.display_units(units)
        )

    def _with_attrs(self, frame):
        """``frame`` with the quantity, units and sensor in its ``attrs`` (both results'
        DataFrames)."""
        frame.attrs.update(
            quantity=self.quantity,
            unit=self.unit,
            magnitude_unit=self.magnitude_unit,
            sensor=self.sensor,
        )
        return frame


@dataclass(frozen=True, eq=False)
class SpectraResult(BitExcitation, Result):
    """A frequency intensity map (Shor 2016 Fig. 4.12–4.14).

    Attributes
    ----------
    frequency_hz : ndarray, shape (nf,)
        [Hz].
    bit_depth_m : ndarray, shape (nd,)
        [m].
    magnitude : ndarray, shape (nd, nf)
        Response magnitude at the sensor, one row per bit depth, in :attr:`unit` for the
        force :attr:`force_amplitude` at the bit.
    sensor : str
        Where the sensor is (``bit``, ``surface``, ``MD 1200 m``, ``30 m above the bit``).
    sensor_md_m : ndarray, shape (nd,)
        MD of the sensor node at each bit depth [m].
    quantity : str
        ``acceleration`` | ``displacement`` | ``force``.
    unit : str
        Unit of :attr:`magnitude` (``m/s^2``, ``m``, ``N`` ...).
    motion : str
        ``axial`` | ``torsional``.
    force_amplitude : float
        Magnitude of the harmonic force [N] or torque [N·m] at the bit.
    natural_frequencies_hz : tuple of ndarray
        Undamped natural frequencies below the top frequency at each bit depth [Hz] (empty
        arrays when not computed).
    sensor_mode : {'bit', 'surface', 'md', 'from_bit'} or None
        How the sensor was placed (:func:`resolve_sensor`); None when not recorded, the place
        is then read from :attr:`sensor`.
    sensor_position_m : float or None
        The asked MD (``md``) or distance above the bit (``from_bit``) [m].
    top, bit : str or None
        Boundary kinds used (``fixed|free|rig``, ``free|fixed|rock``); None when not recorded.
    damping_sources : tuple of str or None
        What dissipated energy at any bit depth
        (:func:`drillwave.analysis.modes.damping_sources`; empty: undamped); None when not
        recorded.
    damping_assumptions : DampingAssumptions or None
        The damping's values and assumptions over the bit depths (loss factor, constant
        level, Coulomb regime and amplitude); None when not recorded.
    lobes : int or None
        Lobes of the case's bit, for the critical speeds of the peaks (``60 f / lobes``);
        None when the bit has none.
    resonance_peaks : tuple of (float, float) or None
        The strongest resonance peaks at the deepest bit depth, each refined on a fine grid
        between its neighbouring frequencies of the map: ``(frequency [Hz], magnitude)``,
        largest first (:func:`refine_peaks_of`); None when not computed (the summary then
        takes them from the map's grid).

    :attr:`sensor` is SI and stays so in :meth:`to_json`; :meth:`summary` and :meth:`plot`
    show the place in the display unit system (:meth:`sensor_label`). With the default unit
    amplitude the magnitudes are per unit force at the bit (:class:`BitExcitation`): ``unit``
    stays the unit of the quantity (``m/s^2``), ``magnitude_unit`` says ``m/s^2 per N``.
    """

    frequency_hz: np.ndarray
    bit_depth_m: np.ndarray
    magnitude: np.ndarray
    sensor: str
    sensor_md_m: np.ndarray
    quantity: str
    unit: str
    motion: str
    force_amplitude: float
    natural_frequencies_hz: tuple
    sensor_mode: str | None = None
    sensor_position_m: float | None = None
    top: str | None = None
    bit: str | None = None
    damping_sources: tuple | None = None
    damping_assumptions: DampingAssumptions | None = None
    lobes: int | None = None
    resonance_peaks: tuple | None = None

    def strongest_peaks(self, depth_index: int, count: int = 3) -> list[tuple[float, float]]:
        """The largest local maxima of the map at one bit depth: ``(frequency [Hz],
        magnitude)`` pairs, largest first (the magnitude in :attr:`magnitude_unit`).

        Parameters
        ----------
        depth_index : int
            Row of :attr:`bit_depth_m`.
        count : int
            Most peaks; default 3.

        Returns
        -------
        list of tuple
        """
        return _strongest(self.frequency_hz, self.magnitude[depth_index], count)

    def to_json(self) -> dict:
        """``{"frequency_hz", "bit_depth_m", "magnitude": [[per frequency] per depth], ...}``.

        ``unit`` is the quantity's unit; ``magnitude_unit`` what the magnitudes are in
        (``m/s^2 per N`` per unit force), ``per_unit_force``, ``force_unit`` and the amplitude
        as ``force_amplitude_n`` (axial) or ``torque_amplitude_nm`` (torsional) say it
        (:class:`BitExcitation`); ``top``, ``bit`` and ``damping_sources`` where recorded.
        """
        return {
            "frequency_hz": self.frequency_hz.tolist(),
            "bit_depth_m": self.bit_depth_m.tolist(),
            "magnitude": self.magnitude.tolist(),
            "sensor": self.sensor,
            "sensor_md_m": self.sensor_md_m.tolist(),
            "quantity": self.quantity,
            "unit": self.unit,
            "motion": self.motion,
            "force_amplitude": self.force_amplitude,
            "natural_frequencies_hz": [np.asarray(f).tolist() for f in self.natural_frequencies_hz],
            **self._excitation_json(),
            "top": self.top,
            "bit": self.bit,
            "damping_sources": None if self.damping_sources is None else list(self.damping_sources),
            "damping_assumptions": (
                None if self.damping_assumptions is None else self.damping_assumptions.to_json()
            ),
            "lobes": self.lobes,
            "resonance_peaks": _peaks_json(self.resonance_peaks),
        }

    def to_dataframe(self):
        """One row per (bit depth, frequency): ``bit_depth_m, frequency_hz, magnitude,
        sensor_md_m`` (``magnitude`` in :attr:`unit`, also in the frame's ``attrs``).

        Returns
        -------
        pandas.DataFrame
        """
        from drillwave.results import long_frame

        frame = long_frame(
            {"bit_depth_m": self.bit_depth_m, "frequency_hz": self.frequency_hz},
            {"magnitude": self.magnitude, "sensor_md_m": self.sensor_md_m},
        )
        return self._with_attrs(frame)

    def summary(self, units: str | None = None) -> str:
        """The findings of ``drillwave spectra``: the size of the map, what it shows where and
        per what (first line), the boundaries and the damping with its assumptions, and the
        strongest peaks at the deepest bit depth with their critical speeds (a bit with
        lobes excites ``f`` at ``60 f / lobes`` rpm of bit speed).

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of the bit depths, the sensor's place and the magnitudes; None for the
            case's.

        Returns
        -------
        str
        """
        from drillwave.results import heading, length_unit
        from drillwave.units import from_si

        shown = self.display_units(units)
        lu = length_unit(shown)
        depth = from_si(np.asarray(self.bit_depth_m, dtype=float), "length", lu)
        nd, nf = depth.size, self.frequency_hz.size
        depths = (
            f"1 bit depth {depth.min():.1f} {lu}"
            if nd == 1
            else f"{nd} bit depths {depth.min():.1f} to {depth.max():.1f} {lu}"
        )
        f = self.frequency_hz
        band = f"{f.min():g} Hz" if nf == 1 else f"{f.min():g} to {f.max():g} Hz"
        first = heading(
            self,
            f"{depths} × {nf} frequenc{'y' if nf == 1 else 'ies'} {band}, "
            f"{self.excitation_text(shown)} [{self.shown_magnitude_unit(shown)}], "
            f"{self.quantity} at {self.sensor_label(shown)}",
        )
        lines = [first]
        assumed = self.assumptions_text(shown)
        if assumed:
            lines.append(f"  {assumed}")
        deepest = int(np.argmax(self.bit_depth_m))
        peaks = (
            self.strongest_peaks(deepest)
            if self.resonance_peaks is None
            else list(self.resonance_peaks)
        )
        lines.extend(_peak_lines(self, peaks, f"bit at {depth[deepest]:.1f} {lu}", shown))
        return "\n".join(lines)

    def peak_frequencies_hz(self, depth_index: int) -> np.ndarray:
        """Local maxima of the map at one bit depth [Hz] (interior points only).

        Parameters
        ----------
        depth_index : int
            Row of :attr:`bit_depth_m`.
        """
        row = self.magnitude[depth_index]
        inner = (row[1:-1] > row[:-2]) & (row[1:-1] > row[2:])
        return self.frequency_hz[1:-1][inner]

    def plot(self, ax=None, units: str | None = None):
        """Intensity map: frequency (x) against bit depth (y, down), log colour scale
        (:func:`drillwave.plot.spectra.plot_spectra`).

        Natural frequencies, where computed, are drawn as white dots.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Display unit of the bit depth and of the sensor's place in the title (m or ft);
            None for the case's (:attr:`case_units`). The data stay SI.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.spectra import plot_spectra

        units = self.display_units(units)
        return plot_spectra(self, ax=ax, units=units)


@dataclass(frozen=True, eq=False)
class FormationSpectraResult(BitExcitation, Result):
    """Response against frequency for several bit–rock stiffnesses (Shor 2016 §4.8.1).

    Attributes
    ----------
    frequency_hz : ndarray, shape (nf,)
        [Hz].
    bit_depth_m : float
        [m].
    stiffness_n_per_m : dict of str to float
        Bit–rock spring of each formation [N/m].
    magnitude : dict of str to ndarray (nf,)
        Response magnitude at the sensor per formation, in :attr:`unit`.
    sensor, sensor_md_m, quantity, unit, motion, force_amplitude
        As :class:`SpectraResult` (``sensor_md_m`` a float).
    sensor_mode, sensor_position_m
        As :class:`SpectraResult`: how the sensor was placed, None when not recorded.
    top : str or None
        Top boundary kind used; None when not recorded (the bit is each formation's spring).
    damping_sources : tuple of str or None
        As :class:`SpectraResult`.
    damping_assumptions : DampingAssumptions or None
        As :class:`SpectraResult`.
    lobes : int or None
        As :class:`SpectraResult`.
    resonance_peaks : dict of str to tuple, or None
        Per formation, its strongest resonance peaks refined as :class:`SpectraResult`'s;
        None when not computed.
    """

    frequency_hz: np.ndarray
    bit_depth_m: float
    stiffness_n_per_m: dict
    magnitude: dict
    sensor: str
    sensor_md_m: float
    quantity: str
    unit: str
    motion: str
    force_amplitude: float
    sensor_mode: str | None = None
    sensor_position_m: float | None = None
    top: str | None = None
    damping_sources: tuple | None = None
    damping_assumptions: DampingAssumptions | None = None
    lobes: int | None = None
    resonance_peaks: dict | None = None

    @property
    def bit(self) -> str | None:
        """``rock``: every curve has its formation's bit–rock spring (None when the top was
        not recorded either, as :meth:`assumptions_text` needs both)."""
        return None if self.top is None else "rock"

    def dominant_frequency_hz(self, label: str, fmin_hz: float = 0.0) -> float:
        """Frequency of the largest response at or above ``fmin_hz`` for one formation [Hz].

        Parameters
        ----------
        label : str
            Formation, a key of :attr:`magnitude`.
        fmin_hz : float
            Lowest frequency considered [Hz]; default 0.
        """
        keep = self.frequency_hz >= fmin_hz
        row = self.magnitude[label][keep]
        return float(self.frequency_hz[keep][int(np.argmax(row))])

    def to_json(self) -> dict:
        """``{"frequency_hz", "bit_depth_m", "stiffness_n_per_m": {..}, "magnitude": {..}}``
        and, as for :meth:`SpectraResult.to_json`, what the magnitudes are per
        (``magnitude_unit``, ``per_unit_force``, ``force_unit``, ``force_amplitude_n``),
        ``top`` and ``damping_sources``."""
        return {
            "frequency_hz": self.frequency_hz.tolist(),
            "bit_depth_m": self.bit_depth_m,
            "stiffness_n_per_m": dict(self.stiffness_n_per_m),
            "magnitude": {k: v.tolist() for k, v in self.magnitude.items()},
            "sensor": self.sensor,
            "sensor_md_m": self.sensor_md_m,
            "quantity": self.quantity,
            "unit": self.unit,
            "motion": self.motion,
            "force_amplitude": self.force_amplitude,
            **self._excitation_json(),
            "top": self.top,
            "damping_sources": None if self.damping_sources is None else list(self.damping_sources),
            "damping_assumptions": (
                None if self.damping_assumptions is None else self.damping_assumptions.to_json()
            ),
            "lobes": self.lobes,
            "resonance_peaks": (
                None
                if self.resonance_peaks is None
                else {k: _peaks_json(v) for k, v in self.resonance_peaks.items()}
            ),
        }

    def to_dataframe(self):
        """One row per (formation, frequency): ``formation, stiffness_n_per_m, frequency_hz,
        magnitude`` (in :attr:`unit`, also in the frame's ``attrs``).

        Returns
        -------
        pandas.DataFrame
        """
        import pandas as pd

        frames = [
            pd.DataFrame(
                {
                    "formation": name,
                    "stiffness_n_per_m": float(self.stiffness_n_per_m[name]),
                    "frequency_hz": self.frequency_hz,
                    "magnitude": np.asarray(values),
                }
            )
            for name, values in self.magnitude.items()
        ]
        frame = pd.concat(frames, ignore_index=True)
        return self._with_attrs(frame)

    def summary(self, units: str | None = None) -> str:
        """The findings of ``drillwave spectra --formations``: what is shown where and per
        what, for which formations (first line), the boundaries and the damping with its
        assumptions, then per formation its bit–rock spring and strongest peaks with their
        critical speeds.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of the bit depth, the sensor's place, the springs and the magnitudes;
            None for the case's.

        Returns
        -------
        str
        """
        from drillwave.results import heading, length_unit
        from drillwave.units import display_units, from_si

        shown = self.display_units(units)
        lu = length_unit(shown)
        depth = from_si(float(self.bit_depth_m), "length", lu)
        lines = [
            heading(
                self,
                f"{self.quantity} at {self.sensor_label(shown)}, bit at {depth:.1f} {lu}, "
                f"{self.excitation_text(shown)} [{self.shown_magnitude_unit(shown)}], for "
                f"formations {', '.join(str(k) for k in self.stiffness_n_per_m)}",
            )
        ]
        assumed = self.assumptions_text(shown)
        if assumed:
            lines.append(f"  {assumed}")
        ku = display_units(shown)["stiffness"]
        for name, values in self.magnitude.items():
            k = float(from_si(float(self.stiffness_n_per_m[name]), "stiffness", ku))
            peaks = (
                _strongest(self.frequency_hz, np.asarray(values), 3)
                if self.resonance_peaks is None
                else list(self.resonance_peaks[name])
            )
            lines.extend(_peak_lines(self, peaks, f"{name} ({k:.3g} {ku})", shown))
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """One curve per formation, magnitude (log) against frequency
        (:func:`drillwave.plot.spectra.plot_formation_spectra`).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Unit of the stiffnesses in the legend (N/m or lbf/in) and of the lengths in the
            title (m or ft); None for the case's (:attr:`case_units`). The data stay SI.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.spectra import plot_formation_spectra

        units = self.display_units(units)
        return plot_formation_spectra(self, ax=ax, units=units)


PEAK_PROMINENCE_DECADES = 0.3
"""How far a peak must stand above the valleys around it to count as a resonance in a
summary [decades of magnitude]: a factor of 2 (a shoulder or ripple on a larger peak is not
one)."""


def _strongest(frequency_hz, row, count: int) -> list[tuple[float, float]]:
    """The ``count`` largest resonance peaks of ``row`` (interior maxima standing
    :data:`PEAK_PROMINENCE_DECADES` above their surroundings): ``(frequency, value)``, largest
    first."""
    from scipy.signal import find_peaks

    row = np.asarray(row, dtype=float)
    if row.size < 3 or not np.any(row > 0.0):
        return []
    logs = np.log10(np.where(row > 0.0, row, np.min(row[row > 0.0])))
    inner, _ = find_peaks(logs, prominence=PEAK_PROMINENCE_DECADES)
    best = inner[np.argsort(row[inner])[::-1][:count]]
    return [(float(frequency_hz[i]), float(row[i])) for i in best]


REFINE_POINTS = 41
"""Frequencies of the fine grid that refines a peak between its neighbours on the map [-]."""


def refine_peaks_of(frequency_hz, row, evaluate, count: int = 3) -> tuple:
    """The strongest resonance peaks of a row, refined: each peak of the frequency grid
    (:func:`_strongest`) is searched again on :data:`REFINE_POINTS` frequencies between its two
    neighbours on the grid, with ``evaluate(f) -> magnitudes`` (one engine call for all).

    On a grid coarser than a peak's width the sampled maximum can be far below the peak (the
    height then depends on where the grid falls); the refined one is the peak's own to the fine
    grid's spacing (2 grid steps / 40).

    Parameters
    ----------
    frequency_hz : array_like, shape (nf,)
        The grid [Hz], increasing.
    row : array_like, shape (nf,)
        Magnitudes on it.
    evaluate : callable
        ``evaluate(f)`` for a 1-D array of frequencies [Hz] (inside the grid's range), the
        magnitudes there.
    count : int
        Most peaks; default 3.

    Returns
    -------
    tuple of (float, float)
        ``(frequency [Hz], magnitude)``, largest first.
    """
    f = np.asarray(frequency_hz, dtype=float)
    peaks = _strongest(f, row, count)
    if not peaks:
        return ()
    windows = []
    for f0, _ in peaks:
        i = int(np.argmin(np.abs(f - f0)))
        windows.append(np.linspace(f[max(i - 1, 0)], f[min(i + 1, f.size - 1)], REFINE_POINTS))
    values = np.abs(np.asarray(evaluate(np.concatenate(windows)))).reshape(len(peaks), -1)
    found = [
        (float(w[int(np.argmax(v))]), float(np.max(v)))
        for w, v in zip(windows, values, strict=True)
    ]
    return tuple(sorted(found, key=lambda pair: -pair[1]))


def _peaks_json(peaks) -> list | None:
    if peaks is None:
        return None
    return [{"frequency_hz": f, "magnitude": v} for f, v in peaks]


def _peak_lines(result, peaks, where: str, units: str) -> list[str]:
    """``"  peaks, bit at 8487.2 ft: 37.3 Hz (0.0101 ft/s^2 per lbf; 746 rpm for 3 lobes)"``;
    a line saying there is none when the curve has no interior maximum."""
    if not peaks:
        return [f"  {where}: no resonance peak inside the frequency range"]
    scale = result.magnitude_scale(units)
    unit = result.shown_magnitude_unit(units)
    shown = []
    for f, value in peaks:
        text = f"{f:.4g} Hz ({value * scale:.3g} {unit}"
        if result.lobes:
            text += f", {60.0 * f / result.lobes:.0f} rpm × {result.lobes} lobes"
        shown.append(text + ")")
    return [f"  strongest peaks, {where}: {', '.join(shown)}"]


__all__ = [
    "PEAK_PROMINENCE_DECADES",
    "REFINE_POINTS",
    "BitExcitation",
    "FormationSpectraResult",
    "SpectraResult",
    "refine_peaks_of",
    "sensor_text",
    "zero_at_sensor",
]
