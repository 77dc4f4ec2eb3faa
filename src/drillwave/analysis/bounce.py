"""Roller-cone bit bounce: the phase of the bit dynamic stiffness against rotary speed.

Shor (2016) §4.6.2 and §4.7 (after ViBounce, Nicholson 1986, Kriesels et al. 1999). A bit with
``lobes`` cones (3 for a tricone) excites the string axially at ``lobes × N`` where ``N`` is the
bit speed (eq. 4.15, ``ω = RPM · 2π · 3 / 60``); with a motor the bit speed is the surface
speed plus the motor's rev/gal × flow rate. The string above the bit, hung from the rig (the
surface-equipment mass on the hoisting-line spring, eq. 4.17 corrected, docs/models/errata.md), has
at the bit the dynamic stiffness

    z_bit(ω) = F_bit / U_bit   [N/m]                                    (eq. 4.16–4.18)

computed by the frequency engine (:func:`drillwave.frequency.solve.end_dynamic_stiffness`, a
stable Möbius propagation of the rig's ``k + iωc − mω²`` down the chain of element matrices
instead of the raw product of eq. 4.16). When the bit has an ``axial_stiffness`` (the bit–rock
spring of Table 4.1, which ViBounce carries as the last element of the chain product), it is
in series below the string: ``z = z_bit k_r / (z_bit + k_r)``, i.e. the force–displacement
phase is taken at the rock face, where the lobed bottom-hole pattern is imposed.

The phase between force and displacement is the angle of ``z`` (eq. 4.19), ``φ = arg z``,
in ``[0°, 180°]`` for the passive string (``Im z ≥ 0``): near 0° the string behaves as a spring
(force and displacement in phase), near 180° as a mass. Fig. 4.6: with ``φ > 90°`` there are
parts of each cycle where force and displacement increase together, which the dissertation
reads as energy being pumped into the bit–rock interaction, so a phase above the threshold
(90° by default) marks a bounce-prone rotary speed (§4.7: "if greater than a threshold value
the trilobed bottomhole pattern may form in competent rock").

Unsafe windows
--------------
``unsafe_rpm_by_curve`` are the RPM intervals where that curve's phase is above the threshold;
``unsafe_rpm`` is their union over all curves (a speed is flagged when *any* of the damping
levels or collar lengths compared says bounce is possible: the conservative reading, since the
damping of a real well is uncertain). Interval ends are the linearly interpolated threshold
crossings between RPM samples; a window that reaches an end of the RPM range stops there.

Default RPM range: 20–250 RPM (surface), which covers the rotary speeds of the ViBounce
demonstration (Fig. 4.7–4.8) and of roller-cone drilling generally; 500 points.

A curve with no damping at all (a level of 0 with no loss factor, no mud or Coulomb damping
and no damper in the rig; :func:`drillwave.analysis.modes.undamped`) is computed with a
warning: its ``z`` is real, the phase jumps between 0° and 180° at each resonance and ``|z|``
near one depends on how close the RPM grid falls to it.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from drillwave.analysis.assumptions import damping_assumptions
from drillwave.analysis.bounce_result import (  # noqa: F401 - re-exported
    BounceResult,
    added_damping_text,
    collar_label,
    complement_of_intervals,
    damping_label,
    union_of_intervals,
)
from drillwave.attachments import rock_stiffness
from drillwave.case import Case
from drillwave.errors import InputError, format_value, number_argument, whole_number_argument
from drillwave.limits import MAX_FREQUENCY_HZ, MAX_RPM_POINTS
from drillwave.model import (
    DampingSources,
    bit_speed_rad_s,
    build_model,
    case_and_depth,
    check_sweep_size,
)

DEFAULT_RPM_MIN = 20.0
"""Lowest surface rotary speed of the default bounce diagram [rpm]."""
DEFAULT_RPM_MAX = 250.0
"""Highest surface rotary speed of the default bounce diagram [rpm]."""
DEFAULT_N_RPM = 500
"""Number of rotary speeds of the default bounce diagram [-]."""
DEFAULT_THRESHOLD_DEG = 90.0
"""Phase above which a rotary speed is bounce-prone [deg] (Shor 2016 Fig. 4.6)."""


# ---------------------------------------------------------------------------------------------
# Pure array functions


def rpm_to_rad_s(rpm) -> np.ndarray:
    """Rotary speed [rpm] to angular speed [rad/s]."""
    from drillwave.units import convert

    return np.asarray(rpm, dtype=float) * convert(1.0, "rpm", "rad/s")


def excitation_frequency_hz(bit_speed_rad_s, lobes: int) -> np.ndarray:
    """Axial excitation frequency of a lobed bit [Hz], Shor (2016) eq. 4.15.

    ``f = lobes · Ω_bit / (2π)``; for a tricone at surface speed only,
    ``ω = 2π f = RPM · 2π · 3 / 60``.

    Parameters
    ----------
    bit_speed_rad_s : array_like
        Bit rotary speed [rad/s].
    lobes : int
        Lobes of the bottom-hole pattern (cones of a roller-cone bit) [-].
    """
    return lobes * np.asarray(bit_speed_rad_s, dtype=float) / (2.0 * np.pi)


def series_rock_spring(string_stiffness, rock_stiffness_n_per_m: float | None) -> np.ndarray:
    """Bit dynamic stiffness with the bit–rock spring in series below the string [N/m].

    ``z = z_s k_r / (z_s + k_r)`` (two springs in series: the bit element of Shor 2016
    Table 4.1 as the last factor of the chain product eq. 4.16). ``None`` returns ``z_s``.

    Parameters
    ----------
    string_stiffness : array_like, complex
        Dynamic stiffness ``z_s`` of the string at the bit [N/m]
        (:func:`bit_dynamic_stiffness` without the rock spring).
    rock_stiffness_n_per_m : float or None
        Bit–rock spring ``k_r`` [N/m], > 0; None for no spring.

    Returns
    -------
    ndarray, complex, shape of ``string_stiffness``
        [N/m].
    """
    z = np.asarray(string_stiffness, dtype=complex)
    if rock_stiffness_n_per_m is None:
        return z
    k = float(rock_stiffness_n_per_m)
    return z * k / (z + k)


def phase_deg(dynamic_stiffness) -> np.ndarray:
    """Phase of force relative to displacement [deg], Shor (2016) eq. 4.19.

    ``φ = arg z``, taken in ``(−90°, 270°]``: passive strings (``Im z ≥ 0``) give
    ``0 ≤ φ ≤ 180°`` and the range is continuous across 180°, so that an undamped mass-like
    stiffness whose imaginary part is a rounding-level negative number reads 180°, not −180°.

    Parameters
    ----------
    dynamic_stiffness : array_like, complex
        Bit dynamic stiffness ``z`` [N/m] (any shape).

    Returns
    -------
    ndarray, shape of ``dynamic_stiffness``
        Phase [deg] in (−90, 270].
    """
    z = np.asarray(dynamic_stiffness, dtype=complex)
    phi = np.degrees(np.arctan2(z.imag, z.real))
    return np.where(phi <= -90.0, phi + 360.0, phi)


def unsafe_intervals(rpm, phase, threshold_deg: float) -> list[list[float]]:
    """RPM intervals ``[[lo, hi], ...]`` where ``phase > threshold_deg`` [rpm].

    Ends are the linear interpolations of the threshold crossing between neighbouring samples;
    an interval open at an end of the range stops at that end. ``rpm`` must increase.

    Parameters
    ----------
    rpm : array_like, shape (n,)
        Increasing rotary speeds [rpm].
    phase : array_like, shape (n,)
        Phase at each speed [deg].
    threshold_deg : float
        Threshold [deg].
    """
    x = np.asarray(rpm, dtype=float)
    p = np.asarray(phase, dtype=float)
    above = p > threshold_deg
    if not np.any(above):
        return []
    edges = np.diff(above.astype(np.int8))
    starts = np.flatnonzero(edges == 1) + 1  # first index above
    stops = np.flatnonzero(edges == -1)  # last index above
    if above[0]:
        starts = np.concatenate([[0], starts])
    if above[-1]:
        stops = np.concatenate([stops, [x.size - 1]])

    def crossing(i: np.ndarray) -> np.ndarray:  # between samples i and i + 1
        t = (threshold_deg - p[i]) / (p[i + 1] - p[i])
        return x[i] + t * (x[i + 1] - x[i])

    lo = x[starts].copy()
    inner = starts > 0
    lo[inner] = crossing(starts[inner] - 1)
    hi = x[stops].copy()
    inner = stops < x.size - 1
    hi[inner] = crossing(stops[inner])
    return [[float(a), float(b)] for a, b in zip(lo, hi, strict=True)]


def bit_dynamic_stiffness(
    params,
    frequency_hz,
    *,
    top,
    damping_per_length=0.0,
    rock_stiffness_n_per_m: float | None = None,
) -> np.ndarray:
    """Dynamic stiffness at the bit looking up the string to the top boundary [N/m].

    One vectorised engine call (:func:`drillwave.frequency.solve.end_dynamic_stiffness`),
    then the bit–rock spring in series (:func:`series_rock_spring`); Shor (2016)
    eq. 4.16–4.18 (rig term ``k + iωc − mω²``, see docs/models/errata.md).

    Parameters
    ----------
    params : LineParameters or Grid
        The axial line.
    frequency_hz : array_like, shape (nf,)
        Excitation frequencies [Hz], > 0.
    top : drillwave.attachments.Attachment
        The top boundary (the rig).
    damping_per_length : float or array broadcastable to (n, nf)
        Viscous damping per length [N·s/m²].
    rock_stiffness_n_per_m : float, optional
        Bit–rock spring in series [N/m]; None for the bare string.

    Returns
    -------
    ndarray, shape (nf,), complex
    """
    from drillwave.frequency.solve import end_dynamic_stiffness

    z = end_dynamic_stiffness(
        params,
        np.asarray(frequency_hz, dtype=float),
        motion="axial",
        top=top,
        damping_per_length=(damping_per_length),
        at="bit",
    )
    return series_rock_spring(z, rock_stiffness_n_per_m)


# ---------------------------------------------------------------------------------------------
# Case → diagram


def case_with_collar_below_shock_sub(case: Case, length_m: float) -> Case:
    """The case with ``length_m`` of collar between shock sub and bit (Shor 2016 Fig. 4.8).

    Collar length is moved from the collar directly above the shock sub to the collar
    directly below it (created from a copy of the upper collar if the shock sub sits on the
    bit; removed if ``length_m`` is 0), so the string's total length and everything else stay
    the same.

    Raises
    ------
    InputError
        Without exactly one shock sub, without a collar directly above it, with something
        other than a collar or the bit directly below it, or when the upper collar would get
        a length ≤ 0.
    """
    from drillwave.results import length_text

    where = "shock_sub_collar_lengths_m"
    if not math.isfinite(length_m) or length_m < 0:
        raise InputError(
            "collar length below the shock sub must be finite and >= 0, got "
            + (length_text(length_m, case.units) if math.isfinite(length_m) else f"{length_m}"),
            parameter=where,
        )
    subs = [i for i, c in enumerate(case.string) if c.kind == "shock_sub"]
    if len(subs) != 1:
        raise InputError(
            f"the collar-length comparison needs exactly one shock_sub in the string, found "
            f"{len(subs)}",
            file=case.source,
            where="string",
        )
    s = subs[0]
    if s == 0 or case.string[s - 1].kind != "collar":
        raise InputError(
            "the collar-length comparison needs a collar directly above the shock sub to move "
            "length from",
            file=case.source,
            where=f"string[{s}]",
        )
    upper = case.string[s - 1]
    below = case.string[s + 1] if s + 1 < len(case.string) else None
    if below is not None and below.kind not in ("collar", "bit"):
        raise InputError(
            f"the collar-length comparison needs a collar (or the bit) directly below the "
            f"shock sub, found a {below.kind}",
            file=case.source,
            where=f"string[{s + 1}]",
        )
    has_lower = below is not None and below.kind == "collar"
    current = below.length if has_lower else 0.0
    new_upper = upper.length + current - length_m
    if new_upper <= 1e-9:
        raise InputError(
            f"{length_text(length_m, case.units)} of collar below the shock sub leaves none "
            f"above it: the collars around the shock sub are "
            f"{length_text(upper.length + current, case.units)} long in total; give lengths "
            "below that",
            parameter=where,
        )
    string = list(case.string)
    string[s - 1] = upper.model_copy(update={"length": new_upper})
    if has_lower:
        if length_m > 0:
            string[s + 1] = below.model_copy(update={"length": float(length_m)})
        else:
            del string[s + 1]
    elif length_m > 0:
        string.insert(s + 1, upper.model_copy(update={"length": float(length_m)}))
    return case.model_copy(update={"string": string})


def _check_levels(levels) -> np.ndarray:
    arr = np.atleast_1d(np.asarray(levels, dtype=float))
    if arr.ndim != 1 or arr.size == 0:
        raise InputError(
            "damping levels must be a non-empty list of numbers [N·s/m²]",
            parameter="levels",
        )
    if not np.all(np.isfinite(arr)) or np.any(arr < 0):
        raise InputError(
            f"damping levels must be finite and >= 0 N·s/m², got {arr.tolist()}",
            parameter="levels",
        )
    return arr


def _lobes(case: Case, lobes: int | None) -> int:
    if lobes is not None:
        return whole_number_argument(lobes, "lobes", minimum=1)
    bit = case.bit
    if bit is None:
        raise InputError(
            "the bounce diagram needs a bit (the last string component, kind: bit) with lobes "
            "(3 for a tricone)",
            file=case.source,
            where="string",
        )
    if bit.lobes is None:
        raise InputError(
            "the bounce diagram needs the bit's lobes (the excitation is lobes × bit speed; "
            "lobes: 3 for a tricone roller-cone bit)",
            file=case.source,
            where=f"string[{len(case.string) - 1}].lobes",
        )
    return int(bit.lobes)


def _rpm_grid(rpm_min, rpm_max, n_rpm) -> np.ndarray:
    """The RPM axis; a bad range is blamed on the bound the caller gave (``rpm_min`` when
    both are given)."""
    lo = DEFAULT_RPM_MIN if rpm_min is None else number_argument(rpm_min, "rpm_min", minimum=0.0)
    hi = DEFAULT_RPM_MAX if rpm_max is None else number_argument(rpm_max, "rpm_max", above=0.0)
    if lo >= hi:
        default = {"rpm_min": rpm_min is None, "rpm_max": rpm_max is None}
        shown = {
            name: f"{value:.6g}{', the default' if default[name] else ''}"
            for name, value in (("rpm_min", lo), ("rpm_max", hi))
        }
        blamed = "rpm_max" if rpm_min is None else "rpm_min"
        raise InputError(
            f"rpm_max ({shown['rpm_max']}) must be larger than rpm_min ({shown['rpm_min']})",
            parameter=blamed,
        )
    count = whole_number_argument(n_rpm, "n_rpm", minimum=2, maximum=MAX_RPM_POINTS)
    return np.linspace(lo, hi, count)


def _check_excitation(case: Case, rpm: np.ndarray, lobes: int, rpm_given: bool) -> None:
    """Refuse an RPM range whose excitation (lobes × bit speed) goes beyond
    :data:`drillwave.limits.MAX_FREQUENCY_HZ`, before any solve."""
    top = float(_frequencies(case, rpm[-1:], lobes)[0])
    if top > MAX_FREQUENCY_HZ:
        raise InputError(
            f"{rpm[-1]:.6g} rpm excites the bit at {top:.6g} Hz ({lobes} lobes x bit speed), "
            f"above the {MAX_FREQUENCY_HZ:.6g} Hz allowed; give a lower rpm_max",
            parameter="rpm_max" if rpm_given else "lobes",
        )


def bit_phase(
    case: Case,
    rpm,
    *,
    level: float | None = None,
    collar_below_shock_sub_m: float | None = None,
    lobes: int | None = None,
    top: str = "rig",
    rock_spring: bool = True,
    bit_depth_m: float | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """Bit dynamic stiffness [N/m] and its phase [deg] at any surface speeds (one curve).

    The single-curve kernel of :func:`bounce`: excitation ``lobes × bit speed``
    (eq. 4.15, motor speed added), bit dynamic stiffness by :func:`bit_dynamic_stiffness`,
    phase by eq. 4.19.

    Parameters
    ----------
    case : Case
        Needs a bit with ``lobes`` (or ``lobes`` given) and, for ``top='rig'``, a ``rig``.
    rpm : array_like
        Surface rotary speeds [rpm], any shape; the bit must turn at each (bit speed > 0).
    level : float, optional
        Constant axial viscous damping per length [N·s/m²]; default the case's
        ``damping.constant``. Mud and Coulomb damping switched on in the case are added.
    collar_below_shock_sub_m : float, optional
        Collar length between shock sub and bit [m]
        (:func:`case_with_collar_below_shock_sub`); default the string as given.
    lobes : int, optional
        Override of the bit's ``lobes`` (≥ 1).
    top : {'rig', 'fixed', 'free'}
        Top boundary; default the rig.
    rock_spring : bool
        Put the bit's ``axial_stiffness`` in series below the string; default True.
    bit_depth_m : float, optional
        Bit depth [m]; default the case's operating point.

    Returns
    -------
    z : ndarray, complex, shape of ``rpm``
        Bit dynamic stiffness [N/m].
    phase_deg : ndarray, shape of ``rpm``
        Its phase [deg] (:func:`phase_deg`).
    """
    n_lobes = _lobes(case, lobes)
    rpm = np.asarray(rpm, dtype=float)
    sources = DampingSources.from_case(case)
    c = float(_check_levels(sources.viscous_axial_n_s_per_m2 if level is None else level)[0])
    variant = (
        case
        if collar_below_shock_sub_m is None
        else case_with_collar_below_shock_sub(case, float(collar_below_shock_sub_m))
    )
    model = build_model(variant, bit_depth_m=bit_depth_m, motion="axial", top=top)
    frequency = _frequencies(variant, rpm.ravel(), n_lobes)
    k_rock = rock_stiffness(variant, "axial") if rock_spring else None
    z = bit_dynamic_stiffness(
        model.line,
        frequency,
        top=model.top,
        damping_per_length=model.damping_per_length(
            frequency, constant=c, rotation_speed_rad_s=rpm_to_rad_s(rpm.ravel())
        ),
        rock_stiffness_n_per_m=k_rock,
    )
    return z.reshape(rpm.shape), phase_deg(z).reshape(rpm.shape)


def _frequencies(case: Case, rpm: np.ndarray, lobes: int) -> np.ndarray:
    frequency = excitation_frequency_hz(bit_speed_rad_s(case, rpm_to_rad_s(rpm)), lobes)
    if np.any(frequency <= 0):
        raise InputError(
            "the bit must turn at every rotary speed of the diagram (bit speed > 0): raise "
            "rpm_min above 0 or give a motor with flow",
            parameter="rpm_min",
        )
    return frequency


def bounce(
    case: Case,
    *,
    rpm_min: float | None = None,
    rpm_max: float | None = None,
    n_rpm: int = DEFAULT_N_RPM,
    levels: Sequence[float] | None = None,
    shock_sub_collar_lengths_m: Sequence[float] | None = None,
    threshold_deg: float = DEFAULT_THRESHOLD_DEG,
    lobes: int | None = None,
    top: str = "rig",
    rock_spring: bool = True,
    bit_depth_m: float | None = None,
) -> BounceResult:
    """The bit-bounce phase diagram of a case (Shor 2016 §4.6.2, Fig. 4.7–4.8).

    Parameters
    ----------
    case : Case
        Needs a ``rig`` section (for the default top) and a bit with ``lobes``.
    rpm_min, rpm_max : float, optional
        Surface rotary speed range [rpm]; default 20–250.
    n_rpm : int
        Number of speeds, ≥ 2; default 500.
    levels : sequence of float, optional
        Constant axial viscous damping levels [N·s/m²], one curve each (Fig. 4.7); default
        the case's ``damping.levels``, else its ``damping.constant``. Mud and Coulomb damping
        switched on in the case are added to every level.
    shock_sub_collar_lengths_m : sequence of float, optional
        Lengths of collar between shock sub and bit [m], one curve each (Fig. 4.8), made with
        :func:`case_with_collar_below_shock_sub` (total length unchanged). Without
        ``levels`` these curves use the case's ``damping.constant``; with ``levels`` every
        length is drawn at every level.
    threshold_deg : float
        Phase above which a speed is bounce-prone [deg], in (0, 180); default 90 (Fig. 4.6).
    lobes : int, optional
        Override of the bit's ``lobes``.
    top : {'rig', 'fixed', 'free'}
        Top boundary; default the rig (surface mass on the hoisting-line spring).
    rock_spring : bool
        Put the bit's ``axial_stiffness`` (bit–rock spring) in series below the string;
        default True (Table 4.1 lists it as the last element of the chain).
    bit_depth_m : float, optional
        Bit depth [m]; default the case's operating point.

    Returns
    -------
    BounceResult

    Raises
    ------
    InputError
        ``rpm_min >= rpm_max`` (blaming the bound given, ``rpm_min`` if both), ``n_rpm``
        outside 2 to :data:`drillwave.limits.MAX_RPM_POINTS`, an excitation above
        :data:`drillwave.limits.MAX_FREQUENCY_HZ`, more curves × speeds × elements than
        :data:`drillwave.limits.MAX_SWEEP_CELLS`, negative levels, a threshold outside
        (0, 180), no rig for the rig boundary, a bit without lobes, a bad collar length.
    """
    case, bit_depth_m = case_and_depth(case, bit_depth_m)
    rpm = _rpm_grid(rpm_min, rpm_max, n_rpm)
    thr = number_argument(threshold_deg, "threshold_deg")
    if not 0.0 < thr < 180.0:
        raise InputError(
            f"threshold_deg must be in (0, 180) degrees, got {format_value(threshold_deg)}",
            parameter="threshold_deg",
        )
    n_lobes = _lobes(case, lobes)
    _check_excitation(case, rpm, n_lobes, rpm_max is not None)
    damping = DampingSources.from_case(case)
    if levels is not None:
        level_values = _check_levels(levels)
    elif shock_sub_collar_lengths_m is None and damping.levels_n_s_per_m2:
        level_values = _check_levels(damping.levels_n_s_per_m2)
    else:
        level_values = _check_levels(damping.viscous_axial_n_s_per_m2)

    if shock_sub_collar_lengths_m is None:
        variants = [(None, case)]
    else:
        lengths = np.atleast_1d(np.asarray(shock_sub_collar_lengths_m, dtype=float))
        if lengths.ndim != 1 or lengths.size == 0:
            raise InputError(
                "shock_sub_collar_lengths_m must be a non-empty list of lengths [m]",
                parameter="shock_sub_collar_lengths_m",
            )
    n_variants = 1 if shock_sub_collar_lengths_m is None else lengths.size
    blamed = "n_rpm"  # the argument that makes the diagram large
    if n_variants > 1:
        blamed = "shock_sub_collar_lengths_m"
    elif levels is not None and level_values.size > 1:
        blamed = "levels"
    check_sweep_size(
        case,
        np.full(
            n_variants * level_values.size, case.bit_depth_m if bit_depth_m is None else bit_depth_m
        ),
        rpm.size,
        parameter=blamed,
        what="curves",
    )
    if shock_sub_collar_lengths_m is not None:
        variants = [(float(x), case_with_collar_below_shock_sub(case, float(x))) for x in lengths]

    from drillwave.analysis.modes import damping_sources, merge_damping_sources, undamped

    frequency = _frequencies(case, rpm, n_lobes)
    added: list[tuple[str, ...]] = []
    labels: list[str] = []
    zs: list[np.ndarray] = []
    curve_levels: list[float] = []
    curve_lengths: list[float] = []
    without_damping: list[int] = []  # curves with no damping at all
    critical: list[tuple[float, ...]] = []
    assumed = []
    for length, variant in variants:
        model = build_model(variant, bit_depth_m=bit_depth_m, motion="axial", top=top)
        boundary, params = model.top, model.line
        speeds = _critical_rpm(variant, model, rpm, n_lobes)
        k_rock = rock_stiffness(variant, "axial") if rock_spring else None
        # The case's mud and Coulomb parts once; the constant level adds (DampingSpec).
        # each point of the diagram turns the string at its own surface speed
        parts = model.damping_breakdown(
            frequency, constant=0.0, rotation_speed_rad_s=rpm_to_rad_s(rpm)
        )
        other = parts.total
        # z looks up the string from the bit: the rig is the only end that counts
        bare = undamped(model, frequency, damping_per_length=other, ends=(boundary,))
        found = damping_sources(model, frequency, breakdown=parts, ends={"top": boundary})
        added.append(found)
        assumed.append(
            damping_assumptions(
                model,
                tuple(n for n in found if n != "constant"),
                each_point_rotation=True,
                constant=False,
            )
        )
        for level in level_values:
            critical.append(speeds)
            if bare and float(level) == 0.0:
                without_damping.append(len(zs))
            damping = other + float(level)
            zs.append(
                bit_dynamic_stiffness(
                    params,
                    frequency,
                    top=boundary,
                    damping_per_length=damping,
                    rock_stiffness_n_per_m=k_rock,
                )
            )
            curve_levels.append(float(level))
            if length is None:
                labels.append(damping_label(float(level)))
            else:
                curve_lengths.append(length)
                label = collar_label(length)
                if level_values.size > 1:
                    label = f"{damping_label(float(level))}, {label}"
                labels.append(label)
    z = np.vstack(zs)
    phase = phase_deg(z)
    by_curve = tuple(tuple((lo, hi) for lo, hi in unsafe_intervals(rpm, row, thr)) for row in phase)
    union = tuple((lo, hi) for lo, hi in union_of_intervals([w for c in by_curve for w in c]))
    result = BounceResult(
        rpm=rpm,
        frequency_hz=frequency,
        labels=tuple(labels),
        phase_deg=phase,
        bit_dynamic_stiffness_n_per_m=z,
        threshold_deg=thr,
        unsafe_rpm_by_curve=by_curve,
        unsafe_rpm=union,
        damping_levels_n_s_per_m2=np.asarray(curve_levels),
        collar_below_shock_sub_m=None
        if shock_sub_collar_lengths_m is None
        else np.asarray(curve_lengths),
        lobes=n_lobes,
        rock_stiffness_n_per_m=(rock_stiffness(case, "axial") if rock_spring else None),
        bit_depth_m=float(model.grid.bit_depth_m),
        case_name=case.name,
        case_units=case.units,
        added_damping=tuple(n for n in merge_damping_sources(*added) if n != "constant"),
        damping_assumptions=assumed[0].merged(*assumed[1:]),
        critical_rpm_by_curve=tuple(critical),
    )
    return result.with_warnings(*_undamped_warnings(result, without_damping))


def _critical_rpm(case: Case, model, rpm: np.ndarray, lobes: int) -> tuple[float, ...]:
    """Surface speeds of the RPM range at which lobes × bit speed is an undamped axial natural
    frequency of the string with the model's top and a free bit [rpm], ascending.

    The bit speed is linear in the surface speed (a motor adds a constant), so each natural
    frequency ``f`` of the range ``lobes × bit speed`` maps back to one surface speed.
    """
    from drillwave.attachments import attachment_for
    from drillwave.frequency.modes import natural_frequencies

    frequency = _frequencies(case, np.array([rpm[0], rpm[-1]]), lobes)
    _, free = attachment_for(case, "bit", "axial", "free")
    try:
        f = natural_frequencies(
            model.line, motion="axial", top=model.top, bit=free, count=None, fmax_hz=frequency[1]
        )
    except InputError as exc:  # the scan to the top excitation is too large: the RPM range is
        if exc.parameter != "fmax_hz":
            raise
        found = exc.message.split(";")[0]  # without the search's own hint
        raise InputError(
            f"{rpm[-1]:.6g} rpm excites the bit up to {frequency[1]:.6g} Hz: {found}; give a "
            "lower rpm_max",
            parameter="rpm_max",
        ) from None
    f = f[f >= frequency[0]]
    # frequency = a + b·rpm (eq. 4.15 with the motor's constant speed): invert
    slope = (frequency[1] - frequency[0]) / (rpm[-1] - rpm[0])
    return tuple(float(v) for v in rpm[0] + (f - frequency[0]) / slope)


def _undamped_warnings(result: BounceResult, curves: list[int]) -> tuple[str, ...]:
    """The warning of the curves (row indices) computed without any damping; none if none."""
    from drillwave.analysis.modes import undamped_text

    if not curves:
        return ()
    shown = result.curve_labels()
    names = ", ".join(dict.fromkeys(shown[i] for i in curves))
    return (
        undamped_text(
            "axial",
            "the bit stiffness is real, so the phase only jumps between 0 and 180 deg at each "
            "resonance and |z| near one depends on how close the RPM grid falls to it",
            f" of curve{'s' if len(curves) > 1 else ''} {names}",
            fields="a damping level above 0 (damping.levels, or the levels argument), "
            "material.loss_factor, damping.mud or damping.coulomb",
        ),
    )
