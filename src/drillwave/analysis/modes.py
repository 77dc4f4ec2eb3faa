"""Natural frequencies and mode shapes of a case's string (axial or torsional).

The undamped natural frequencies come from the engine's root finding on the real, pole-free
characteristic function of the chain (:func:`drillwave.frequency.modes.natural_frequencies`;
Shor 2016 §4.6.1 checks them against eq. 4.14, ``ω_n = (n + ½) π v / l`` for a rod fixed at
the top and free at the bit). The mode shapes are the undamped shapes along MD. With the case's
damping (constant, mud, Coulomb as the case says;
:meth:`drillwave.model.StringModel.damping_per_length`) the resonance frequencies actually seen
are the peaks of the damped driving-point mobility ``|V/F|``: at the bit, or — when the bit is
fixed and cannot be driven — at the top (or, with both ends fixed, at the node where the first
mode is largest). A mode with a node at the driving point shows no peak there.

Boundaries (:data:`drillwave.attachments.KINDS`): ``top`` is ``fixed``, ``free`` or ``rig``
(default: ``rig`` for axial motion when the case has a rig section, else ``fixed``); ``bit`` is
``free``, ``fixed`` or ``rock`` (default: ``rock`` for axial motion when the bit has an
``axial_stiffness``, else ``free``).

Undamped motion
---------------
A response analysis of a motion in which nothing dissipates energy — no loss factor in the
line, no viscous, mud or Coulomb damping per length, no damper at either end — has infinite
resonance peaks, so the heights it shows depend only on how close its frequency grid falls to
each resonance: the maps of :mod:`~drillwave.analysis.spectra` and the bit stiffness of
:mod:`~drillwave.analysis.bounce` are then computed with a warning (:func:`undamped` tells,
:func:`undamped_text` words it); ``vibounce`` in torsion is such a motion (its damping is axial
only). :func:`modes` itself does not warn: it reports no peak heights, its natural
frequencies and mode shapes are undamped by definition, and without damping the peaks of the
driving-point mobility are the natural frequencies (to the scan's resolution, 1e-6 relative for
``vibounce`` in torsion), so nothing it returns depends on the missing damping.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from drillwave.analysis.assumptions import (  # noqa: F401 - DAMPING_SOURCE_NAMES, damping_sources_text re-exported
    DAMPING_SOURCE_NAMES,
    DampingAssumptions,
    damping_assumptions,
    damping_sources_text,
)
from drillwave.errors import InputError, whole_number_argument
from drillwave.limits import MAX_FREQUENCY_HZ
from drillwave.model import StringModel, as_model
from drillwave.results import Result
from drillwave.string.line import check_motion

_COARSE_PER_MODE = 400
"""Frequency samples per mode spacing for the damped-peak scan [-]."""
_FINE_POINTS = 201
"""Samples of the refinement grid around each coarse peak [-]."""
_MAX_COARSE = 50_000
"""Most samples of the damped-peak scan [-]."""
_CHUNK = 4096
"""Frequencies per engine call in the damped-peak scan [-] (bounds memory)."""
MAX_MODES = 200
"""Most modes one call computes."""


_DAMPING_FIELDS = {
    "axial": "material.loss_factor, damping.constant, damping.mud or damping.coulomb",
    "torsional": "material.loss_factor, damping.torsional_constant, damping.mud or damping.coulomb",
}
"""Where a case can give each motion damping (the hint of :func:`undamped_text`)."""


def undamped(model, frequency_hz, *, damping_per_length=None, ends=None) -> bool:
    """Whether nothing dissipates energy in the model's motion at these frequencies.

    True when the line has no loss factor, the damping per length (viscous, mud, Coulomb) is
    zero everywhere and no end attachment has a damping part (``Im K(ω) > 0``).

    Parameters
    ----------
    model : drillwave.model.StringModel
        The model of the motion analysed (:attr:`~drillwave.model.StringModel.line`,
        :meth:`~drillwave.model.StringModel.damping_per_length`, its attachments).
    frequency_hz : array_like, shape (nf,)
        Frequencies of the analysis [Hz], > 0 (a few are enough: every damping source is
        non-zero at every frequency or at none).
    damping_per_length : array_like, optional
        The damping per length the analysis used, shape ``(n, nf)``, instead of the model's
        at ``frequency_hz``.
    ends : sequence of drillwave.attachments.Attachment, optional
        The attachments the analysis uses; default the model's top and bit.

    Returns
    -------
    bool
    """
    if np.any(np.asarray(model.line.loss_factor, dtype=float) > 0.0):
        return False
    f = np.atleast_1d(np.asarray(frequency_hz, dtype=float))
    c = model.damping_per_length(f) if damping_per_length is None else damping_per_length
    if np.any(np.asarray(c, dtype=float) > 0.0):
        return False
    omega = 2.0 * np.pi * f
    for end in (model.top, model.bit) if ends is None else ends:
        if end.kind == "impedance" and np.any(np.imag(end.dynamic_stiffness(omega)) > 0.0):
            return False
    return True


def damping_sources(model, frequency_hz, *, breakdown=None, ends=None) -> tuple[str, ...]:
    """What dissipates energy in the model's motion: names of :data:`DAMPING_SOURCE_NAMES`.

    The figures' titles and the results' ``damping_sources`` say with it which damping a
    response was computed with; a part that is zero everywhere (Coulomb friction in a vertical
    hole, where the normal force is zero) is not listed. An empty tuple is an undamped motion
    (:func:`undamped`).

    Parameters
    ----------
    model : drillwave.model.StringModel
        The model of the motion analysed.
    frequency_hz : array_like, shape (nf,)
        Frequencies of the analysis [Hz], > 0.
    breakdown : drillwave.mechanics.damping.DampingBreakdown, optional
        The damping per length by source the analysis used (its ``constant``, ``mud`` and
        ``coulomb`` parts); default the model's at ``frequency_hz``.
    ends : mapping of str to Attachment, optional
        The attachments the analysis uses, by end (``{"top": ...}``); default the model's top
        and bit.

    Returns
    -------
    tuple of str
        In the order of :data:`DAMPING_SOURCE_NAMES`.
    """
    f = np.atleast_1d(np.asarray(frequency_hz, dtype=float))
    parts = model.damping_breakdown(f) if breakdown is None else breakdown
    names = []
    if np.any(np.asarray(model.line.loss_factor, dtype=float) > 0.0):
        names.append("loss factor")
    for attribute, name in (("constant", "constant"), ("mud", "mud"), ("coulomb", "Coulomb")):
        if np.any(np.asarray(getattr(parts, attribute), dtype=float) > 0.0):
            names.append(name)
    omega = 2.0 * np.pi * f
    attached = {"top": model.top, "bit": model.bit} if ends is None else dict(ends)
    for where, end in attached.items():
        if end.kind == "impedance" and np.any(np.imag(end.dynamic_stiffness(omega)) > 0.0):
            rig = where == "top" and getattr(model, "top_kind", None) == "rig"
            names.append("rig" if rig else f"{where} damper")
    return tuple(names)


def merge_damping_sources(*groups) -> tuple[str, ...]:
    """The union of several :func:`damping_sources` tuples, in the order of
    :data:`DAMPING_SOURCE_NAMES` (unknown names after, as met).

    Parameters
    ----------
    *groups : sequence of str
        Source names, e.g. one tuple per bit depth of a map.

    Returns
    -------
    tuple of str
    """
    seen = dict.fromkeys(name for group in groups for name in group)
    known = [name for name in DAMPING_SOURCE_NAMES if name in seen]
    return tuple(known + [name for name in seen if name not in DAMPING_SOURCE_NAMES])


def undamped_text(motion: str, consequence: str, where: str = "", *, fields=None) -> str:
    """The warning of an undamped resonance analysis (module docstring), one line.

    Parameters
    ----------
    motion : {'axial', 'torsional'}
        The motion analysed.
    consequence : str
        What is suspect in this analysis's numbers (``"the damped peaks ..."``).
    where : str
        Where in the analysis, with a leading space (``" at 3 of 40 bit depths"``); default
        everywhere.
    fields : str, optional
        What in the case would give damping; default the case fields of ``motion``
        (``material.loss_factor, damping.constant, ...``).

    Returns
    -------
    str
    """
    hint = fields if fields is not None else _DAMPING_FIELDS.get(motion, "damping")
    return (
        f"no damping at all in the {motion} motion{where} (no loss factor, no viscous, mud or "
        f"Coulomb damping, no damper at the ends): {consequence}; give the case {hint}"
    )


def driving_node(top_kind: str, bit_kind: str, first_shape: np.ndarray) -> int:
    """Node where the damped driving-point response is taken (see module docstring).

    Parameters
    ----------
    top_kind : {'fixed', 'free', 'rig'}
        Top boundary kind.
    bit_kind : {'free', 'fixed', 'rock'}
        Bit boundary kind.
    first_shape : ndarray, shape (n+1,)
        Undamped shape of the first mode at the nodes.

    Returns
    -------
    int
        ``n`` (the bit) unless the bit is fixed; then 0 (the top) unless the top is fixed
        too; then the node where ``|first_shape|`` is largest.
    """
    n = first_shape.size - 1
    if bit_kind != "fixed":
        return n
    if top_kind != "fixed":
        return 0
    return int(np.argmax(np.abs(first_shape)))


def refine_peaks(response, coarse_hz: np.ndarray, peaks_hz: np.ndarray) -> np.ndarray:
    """Refine peak frequencies [Hz] on a fine grid around each coarse peak.

    ``response(f) -> complex array`` is evaluated once on all refinement windows (each two
    coarse steps either side of a peak); the peak of each window is then located with
    :func:`drillwave.frequency.solve.peak_frequencies`.

    Parameters
    ----------
    response : callable
        ``response(f)`` for a 1-D array of frequencies [Hz], returning the complex response
        (e.g. a mobility) at each.
    coarse_hz : ndarray, shape (nc,)
        The uniformly spaced coarse scan [Hz]; its first step sets the window width.
    peaks_hz : ndarray, shape (k,)
        Peak frequencies found on the coarse scan [Hz].

    Returns
    -------
    ndarray
        Refined peak frequencies [Hz], ascending, duplicates removed.
    """
    from drillwave.frequency.modes import peak_frequencies

    if peaks_hz.size == 0:
        return peaks_hz
    step = float(coarse_hz[1] - coarse_hz[0])
    t = np.linspace(-2.0, 2.0, _FINE_POINTS)
    windows = np.maximum(peaks_hz[:, None] + step * t[None, :], 0.5 * coarse_hz[0])
    values = np.abs(response(windows.ravel())).reshape(windows.shape)
    out = []
    for f, y in zip(windows, values, strict=True):
        found = peak_frequencies(y, f)
        if found.size:
            out.append(found[np.argmax(np.interp(found, f, y))])
        else:  # the maximum sits at a window edge: keep the coarse estimate
            out.append(f[np.argmax(y)])
    return np.unique(np.asarray(out, dtype=float))


@dataclass(frozen=True, eq=False)
class ModesResult(Result):
    """Natural frequencies and mode shapes of a string.

    Attributes
    ----------
    frequencies_hz : ndarray, shape (count,)
        Undamped natural frequencies [Hz], ascending.
    mode_shapes : ndarray, shape (count, n+1)
        Undamped displacement (or twist) shapes at the nodes, max |u| = 1, largest entry +1.
    md_m : ndarray, shape (n+1,)
        MD of the nodes [m].
    motion : str
        ``axial`` or ``torsional``.
    top, bit : str
        Boundary kinds used (``fixed|free|rig``, ``free|fixed|rock``).
    damped_peak_frequencies_hz : ndarray
        Peaks of the damped driving-point mobility at :attr:`driving_node` [Hz], ascending, up
        to a little above the highest natural frequency.
    driving_node : int
        Node of the damped driving-point response (n = the bit).
    bit_depth_m : float
        Bit depth [m].
    case_name : str
    damping_sources : tuple of str or None
        What damps the driving-point mobility whose peaks are :attr:`damped_peak_frequencies_hz`
        (:func:`damping_sources`; empty: undamped, the peaks are then the natural
        frequencies); None when not recorded.
    damping_assumptions : DampingAssumptions or None
        The damping's values and assumptions (loss factor, constant level, Coulomb regime
        and amplitude; :mod:`drillwave.analysis.assumptions`); None when not recorded.
    lobes : int or None
        Lobes of the bit (a roller-cone bit excites the string at lobes × bit speed, Shor
        2016 eq. 4.15); None when the bit has none (no critical speeds then).
    motor_speed_rad_s : float
        Speed a mud motor adds to the surface speed at the bit [rad/s] (0 without a motor).
    """

    frequencies_hz: np.ndarray
    mode_shapes: np.ndarray
    md_m: np.ndarray
    motion: str
    top: str
    bit: str
    damped_peak_frequencies_hz: np.ndarray
    driving_node: int
    bit_depth_m: float
    case_name: str = ""
    damping_sources: tuple | None = None
    damping_assumptions: DampingAssumptions | None = None
    lobes: int | None = None
    motor_speed_rad_s: float = 0.0

    @property
    def periods_s(self) -> np.ndarray:
        """Periods of the natural frequencies [s]."""
        return 1.0 / self.frequencies_hz

    def damping_text(self, units: str | None = None, *, figure: bool = False) -> str:
        """``"damping: constant 50 N·s/m² + Coulomb (reversing, X = 0.5 in)"``
        (:meth:`DampingAssumptions.text`), ``"damping: constant + mud"`` when only the sources
        were recorded (:func:`damping_sources_text`), ``"no damping"``; ``""`` when the
        result did not record its damping.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of the values; None for the case's.
        figure : bool
            For a figure's title (:meth:`DampingAssumptions.text`); default False.

        Returns
        -------
        str
        """
        if self.damping_assumptions is not None:
            return self.damping_assumptions.text(self.display_units(units), figure=figure)
        return "" if self.damping_sources is None else damping_sources_text(self.damping_sources)

    def critical_speeds_rpm(self) -> np.ndarray:
        """Surface rotary speeds at which the bit's lobes excite each mode [rpm].

        A bit with ``lobes`` excites the string at ``lobes × bit speed`` (Shor 2016 eq. 4.15),
        the bit speed being the surface speed plus a motor's; the critical surface speed of a
        mode of frequency ``f`` is ``60 f / lobes`` [rpm] less the motor's speed. NaN where
        that is not above 0 (a motor alone already turns the bit faster) and for every mode
        when the bit has no lobes.

        Returns
        -------
        ndarray, shape (count,)
        """
        from drillwave.units import from_si

        f = np.asarray(self.frequencies_hz, dtype=float)
        if not self.lobes:
            return np.full(f.size, np.nan)
        motor = float(from_si(float(self.motor_speed_rad_s), "angular_velocity", "rpm"))
        rpm = 60.0 * f / self.lobes - motor
        return np.where(rpm > 0.0, rpm, np.nan)

    @property
    def driving_point(self) -> str:
        """Where the damped peaks are taken: ``the bit``, ``the top`` or ``MD <x> m``."""
        n = self.md_m.size - 1
        if self.driving_node == n:
            return "the bit"
        if self.driving_node == 0:
            return "the top"
        return f"MD {float(self.md_m[self.driving_node]):g} m"

    def damped_peak_of_modes(self) -> np.ndarray:
        """The damped peak that belongs to each mode [Hz], NaN where the mode shows none.

        A peak belongs to the mode whose natural frequency is nearest, within half the
        spacing to the neighbouring natural frequencies (the spacing below for the highest);
        a mode with a node at the driving point has no peak there.

        Returns
        -------
        ndarray, shape (count,)
        """
        f = np.asarray(self.frequencies_hz, dtype=float)
        peaks = np.asarray(self.damped_peak_frequencies_hz, dtype=float)
        out = np.full(f.size, np.nan)
        if f.size == 0 or peaks.size == 0:
            return out
        gaps = np.diff(f)
        below = np.concatenate([[f[0]], gaps]) / 2.0
        above = np.concatenate([gaps, [gaps[-1] if gaps.size else f[0]]]) / 2.0
        for i, fi in enumerate(f):
            inside = peaks[(peaks >= fi - below[i]) & (peaks < fi + above[i])]
            if inside.size:
                out[i] = inside[np.argmin(np.abs(inside - fi))]
        return out

    def to_json(self) -> dict:
        """Plain-JSON form, as ``drillwave modes --json`` prints it; ``damped_peak_by_mode_hz``
        pairs the damped peaks with the modes (null where a mode shows none,
        :meth:`damped_peak_of_modes`), ``damping_sources`` says what damps them."""
        return {
            "frequencies_hz": self.frequencies_hz.tolist(),
            "motion": self.motion,
            "top": self.top,
            "bit": self.bit,
            "mode_shapes": self.mode_shapes.tolist(),
            "md_m": self.md_m.tolist(),
            "damped_peak_frequencies_hz": self.damped_peak_frequencies_hz.tolist(),
            "driving_node_md_m": float(self.md_m[self.driving_node]),
            "bit_depth_m": float(self.bit_depth_m),
            "damped_peak_by_mode_hz": [
                None if np.isnan(v) else float(v) for v in self.damped_peak_of_modes()
            ],
            "damping_sources": None if self.damping_sources is None else list(self.damping_sources),
            "damping_assumptions": (
                None if self.damping_assumptions is None else self.damping_assumptions.to_json()
            ),
            "lobes": self.lobes,
            "critical_speed_rpm": [
                None if np.isnan(v) else float(v) for v in self.critical_speeds_rpm()
            ],
        }

    def to_dataframe(self):
        """One row per (mode, node): ``mode`` (1 = lowest), ``frequency_hz``, ``md_m`` and
        ``mode_shape`` (the normalised displacement or twist).

        Returns
        -------
        pandas.DataFrame
        """
        from drillwave.results import long_frame

        frame = long_frame(
            {"mode": np.arange(1, self.frequencies_hz.size + 1), "md_m": self.md_m},
            {"frequency_hz": self.frequencies_hz, "mode_shape": self.mode_shapes},
        )
        return frame[["mode", "frequency_hz", "md_m", "mode_shape"]]

    def summary(self, units: str | None = None) -> str:
        """The findings of ``drillwave modes``: the boundaries and the bit depth, the damping
        and what it assumed, then one line per mode with its natural frequency, its damped
        peak at the driving point and, for a bit with lobes, its critical surface speed
        (:meth:`critical_speeds_rpm`).

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Unit system of the bit depth and the damping values (frequencies are in Hz, speeds
            in rpm either way); None for the case's.

        Returns
        -------
        str
        """
        from drillwave.results import heading, length_text

        shown = self.display_units(units)
        head = (
            f"{self.motion} natural frequencies [Hz], top {self.top}, bit {self.bit}, "
            f"bit at {length_text(self.bit_depth_m, shown)}"
        )
        where = self.driving_point
        if where.startswith("MD "):
            where = f"MD {length_text(float(self.md_m[self.driving_node]), shown)}"
        lines = [heading(self, head)]
        damping = self.damping_text(shown)
        lines.append(
            f"  damped peaks of the mobility at {where}" + (f"; {damping}" if damping else "")
        )
        critical = self.critical_speeds_rpm()
        columns = "  mode  natural [Hz]  damped peak [Hz]"
        if self.lobes:
            columns += f"  critical speed [rpm] ({self.lobes} lobes × bit speed)"
        lines.append(columns)
        for i, (f, peak, rpm) in enumerate(
            zip(self.frequencies_hz, self.damped_peak_of_modes(), critical, strict=True)
        ):
            row = f"  {i + 1:4d}  {f:12.4f}  " + (
                f"{peak:16.4f}" if np.isfinite(peak) else f"{'-':>16}"
            )
            if self.lobes:
                row += f"  {rpm:10.1f}" if np.isfinite(rpm) else f"  {'-':>10}"
            lines.append(row)
        if self.frequencies_hz.size and not np.any(np.isfinite(self.damped_peak_of_modes())):
            lines.append(
                f"  no damped peak of these modes at {where}: the damping removes them there, or "
                "it hardly moves in them (whether they show depends on the damping above)"
            )
        if self.lobes and np.any(np.isfinite(critical)):
            reached = ", ".join(f"{v:.0f}" for v in critical[np.isfinite(critical)])
            lines.append(
                f"  critical surface speeds: {reached} rpm (where the bit's {self.lobes} lobes "
                "excite these modes)"
            )
        return "\n".join(lines)

    def plot(self, ax=None, units: str | None = None):
        """Mode shapes against MD (MD downwards), one line per mode
        (:func:`drillwave.plot.modes.plot_modes`).

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
            Axes to draw on; a new figure when omitted.
        units : {'si', 'oilfield'}, optional
            Display unit of MD (m or ft); None for the case's (:attr:`case_units`). The data
            stay SI.

        Returns
        -------
        matplotlib.figure.Figure
        """
        from drillwave.plot.modes import plot_modes

        units = self.display_units(units)
        return plot_modes(self, ax=ax, units=units)


def modes(
    case,
    *,
    motion: str | None = None,
    top: str | None = None,
    bit: str | None = None,
    count: int = 5,
    bit_depth_m: float | None = None,
) -> ModesResult:
    """Natural frequencies, mode shapes and damped resonance peaks of a case's string.

    Parameters
    ----------
    case : Case, str or drillwave.model.StringModel
        The case (or an embedded case's name, or a case file), or a model of it
        (:func:`drillwave.model.build_model`) to reuse.
    motion : {'axial', 'torsional'}, optional
        Default ``axial``, or the motion of the model given.
    top : {'fixed', 'free', 'rig'}, optional
        Top boundary; default ``rig`` for axial motion with a rig section, else ``fixed``.
    bit : {'free', 'fixed', 'rock'}, optional
        Bit boundary; default ``rock`` for axial motion when the bit has an axial_stiffness,
        else ``free``.
    count : int
        Number of lowest natural frequencies, ≥ 1; default 5.
    bit_depth_m : float, optional
        Bit depth [m]; default the case's operating point.

    Returns
    -------
    ModesResult

    Raises
    ------
    InputError
        An unknown motion or boundary kind, ``count < 1``, a rig boundary without a rig
        section or for torsion, a rock boundary without a bit–rock spring.
    """
    from drillwave.frequency.modes import mode_shapes, natural_frequencies, peak_frequencies
    from drillwave.frequency.solve import driving_point_mobility

    if motion is None:
        motion = case.motion if isinstance(case, StringModel) else "axial"
    check_motion(motion)
    count = whole_number_argument(count, "count", minimum=1, maximum=MAX_MODES)
    model = as_model(case, bit_depth_m=bit_depth_m, motion=motion, top=top, bit=bit)
    case = model.case
    top_kind, bit_kind = model.top_kind, model.bit_kind
    top_b, bit_b = model.top, model.bit
    grid = model.grid
    params = model.line

    freqs = natural_frequencies(params, motion=motion, top=top_b, bit=bit_b, count=count)
    if freqs.size == 0:
        raise InputError(
            "no natural frequency found for these boundaries", file=case.source, where="string"
        )
    if freqs.size < count:  # a short string: its modes are far apart
        raise InputError(
            f"the search found {freqs.size} natural frequencies (up to {freqs[-1]:.6g} Hz; it "
            f"looks no higher than {MAX_FREQUENCY_HZ:.6g} Hz), fewer than the {count} asked "
            f"for; ask for {freqs.size} or fewer",
            parameter="count",
        )
    shapes = np.atleast_2d(mode_shapes(params, freqs, motion=motion, top=top_b, bit=bit_b)).astype(
        float
    )
    node = driving_node(top_kind, bit_kind, shapes[0])

    # Damped peaks: coarse scan to a little above the highest mode, then refinement.
    spacing = freqs[0] if freqs.size == 1 else float(np.min(np.diff(freqs)))
    spacing = min(spacing, float(freqs[0]))
    f_max = float(freqs[-1]) + 0.5 * spacing
    n_coarse = int(np.clip(_COARSE_PER_MODE * f_max / spacing, 200, _MAX_COARSE))
    coarse = np.linspace(f_max / n_coarse, f_max, n_coarse)

    def response(f):
        f = np.asarray(f, dtype=float)
        out = np.empty(f.size, dtype=complex)
        chunk = max(64, min(_CHUNK, 10_000_000 // params.n_elements))
        for start in range(0, f.size, chunk):  # bounded memory: (n, chunk) arrays
            part = f[start : start + chunk]
            out[start : start + chunk] = driving_point_mobility(
                params,
                part,
                node,
                motion=motion,
                top=top_b,
                bit=bit_b,
                damping_per_length=model.damping_per_length(part),
            )
        return out

    coarse_peaks = peak_frequencies(np.abs(response(coarse)), coarse)
    damped = refine_peaks(response, coarse, coarse_peaks)
    sources = damping_sources(model, coarse[-1:])
    return ModesResult(
        frequencies_hz=np.asarray(freqs, dtype=float),
        mode_shapes=shapes,
        md_m=np.asarray(grid.node_md_m, dtype=float),
        motion=motion,
        top=top_kind,
        bit=bit_kind,
        damped_peak_frequencies_hz=damped,
        driving_node=node,
        bit_depth_m=float(grid.bit_depth_m),
        case_name=case.name,
        case_units=case.units,
        damping_sources=sources,
        damping_assumptions=damping_assumptions(model, sources),
        lobes=None if case.bit is None or case.bit.lobes is None else int(case.bit.lobes),
        motor_speed_rad_s=_motor_speed_rad_s(case),
    )


def _motor_speed_rad_s(case) -> float:
    """What a motor adds to the surface speed at the bit [rad/s]; 0 without one, and where
    the motor's speed cannot be formed (no rev_per_gal: the critical speeds are then those of
    the surface speed, which :func:`drillwave.model.bit_speed_rad_s` would refuse)."""
    from drillwave.model import bit_speed_rad_s

    if not any(c.kind == "motor" for c in case.string):
        return 0.0
    try:
        return float(bit_speed_rad_s(case, 0.0))
    except InputError:
        return 0.0
