"""High-frequency vibration analysis: frequency intensity maps (Shor 2016 §4.8).

A harmonic force of unit (or given) amplitude acts at the bit; the frequency-domain engine
gives the steady response along the string at every frequency at once. With the default unit
amplitude the magnitudes are transfer functions, **per unit force** at the bit (``m/s^2 per
N``, ``rad/s^2 per N.m`` in torsion: :class:`BitExcitation`); the response is linear in the
force, so a given force (``force_n``, ``--force``) scales them to physical levels. The
magnitude of the response at one sensor, against frequency and bit depth, is the *frequency
intensity map* of Shor (2016) Fig. 4.12–4.14: near the bit the peaks are the BHA / bit–rock
resonances and shift with the formation (the bit–rock spring, §4.8.1); at the surface they are
the drill-pipe resonances and fall as the string lengthens (§4.8.2).

Sensor position
---------------
``sensor="bit"`` is the bit node, ``"surface"`` node 0. A sensor given as a number is an MD
measured from the surface that stays at that **fixed MD** while the bit deepens (a sensor
that the string slides past, e.g. a fixed point of reference in the hole); it must lie inside
the string at every bit depth. ``sensor_from_bit_m`` instead places the sensor a **fixed
distance above the bit** (a sensor sub or recorder in the BHA, which travels with the bit);
that is the position of a downhole recorder and what §4.8.1 measured. The response is taken
at the grid node nearest to the asked position; the actual node MD is reported
(``sensor_md_m``).

Frequencies and depths
----------------------
Default frequencies: 0.5–100 Hz on a **linear** grid of 0.1 Hz steps (996 values), the
resolution of the FFT maps of Fig. 4.12–4.14 and fine enough to resolve the drill-pipe
harmonics (spacing ``c / 2L`` ≈ 0.8 Hz for 3 km of pipe). Default bit depths: 40 depths from
30 % of the case's bit depth (TD) to TD, raised where needed so that at least one element of
top drill pipe remains (the builder adds or removes pipe at the top).

Damping is the case's (:meth:`drillwave.model.StringModel.damping_per_length`) at every
frequency;
Coulomb wall friction (eq. 4.5) uses the torque-and-drag normal force of each bit depth. A map
or formation response of a motion with no damping at all (no loss factor, no viscous, mud or
Coulomb damping, no damper at the ends; :func:`drillwave.analysis.modes.undamped`) is computed
with a warning: its peak heights depend on how close the frequency grid falls to each
resonance. The map's grid is not refined near the peaks (without damping a peak is infinite, so a
finer grid only moves the number, and with damping the 0.1 Hz default resolves the drill-pipe
harmonics), but the strongest peaks the summary reports (``resonance_peaks``, at the deepest bit
depth, and per formation) are: each is searched again on a fine grid between its neighbours
(:func:`refine_peaks_of`), so its frequency and height do not depend on where the map's grid
falls (with damping).

Zero at the sensor
------------------
A fixed end does not move and a free end carries no force, so some sensor and boundary pairs
give a map that is zero at every frequency: in torsion the defaults (a fixed top, a free bit)
make the surface acceleration and the bit torque zero. Such a map is computed with a warning
saying which boundary does it (:func:`zero_at_sensor`); ``top="free"`` (``--top free``) gives
the torsional response at a free top.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np

from drillwave.analysis.assumptions import DampingAssumptions, damping_assumptions
from drillwave.analysis.progress import Progress
from drillwave.attachments import rock_stiffness
from drillwave.case import Case, as_case
from drillwave.errors import InputError, whole_number_argument
from drillwave.model import case_and_depth, check_bit_depths, models_for_depths
from drillwave.results import Result
from drillwave.string.builder import shallowest_bit_depth_m
from drillwave.string.grid import Grid
from drillwave.string.line import check_motion
from drillwave.units import convert

QUANTITIES = ("acceleration", "displacement", "force")
"""Response quantities of a map."""

DEFAULT_FREQUENCY_MIN_HZ = 0.5
DEFAULT_FREQUENCY_MAX_HZ = 100.0
DEFAULT_FREQUENCY_STEP_HZ = 0.1
DEFAULT_DEPTH_COUNT = 40
DEFAULT_START_FRACTION = 0.3
"""Default depth sweep: from 30 % of TD to TD in 40 steps."""

SHOR_BIT_STIFFNESS_N_PER_M = convert(2.85e6, "lbf/in", "N/m")
"""Bit–rock spring of the ViBounce string, Shor (2016) Table 4.2: 2.85e6 lbf/in [N/m]."""

FORMATION_SCALES: Mapping[str, float] = {"soft": 0.1, "medium": 1.0, "hard": 10.0}
"""Default formations as multiples of the case's bit–rock stiffness (or of Shor's Table 4.2
value when the bit has none). Shor (2016) §4.8.1 chose the springs to fit the data and prints
none; a decade either side spans the 13–15 Hz shift of Fig. 4.12 and is our choice."""

_UNITS = {
    ("axial", "acceleration"): "m/s^2",
    ("axial", "displacement"): "m",
    ("axial", "force"): "N",
    ("torsional", "acceleration"): "rad/s^2",
    ("torsional", "displacement"): "rad",
    ("torsional", "force"): "N.m",
}

_OILFIELD_UNITS = {
    "m/s^2": "ft/s^2",
    "m": "in",
    "N": "lbf",
    "rad/s^2": "rad/s^2",
    "rad": "rad",
    "N.m": "ft-lbf",
}
"""The unit an oilfield summary or figure shows each SI unit of :data:`_UNITS` in."""


# ------------------------------------------------------------------------------------------
# Pure array functions
# ------------------------------------------------------------------------------------------


def default_frequencies_hz() -> np.ndarray:
    """The default frequency grid [Hz]: 0.5–100 Hz in 0.1 Hz steps (linear)."""
    count = round((DEFAULT_FREQUENCY_MAX_HZ - DEFAULT_FREQUENCY_MIN_HZ) / DEFAULT_FREQUENCY_STEP_HZ)
    return np.linspace(DEFAULT_FREQUENCY_MIN_HZ, DEFAULT_FREQUENCY_MAX_HZ, count + 1)


def sensor_quantity(displacement, force, frequency_hz, quantity: str) -> np.ndarray:
    """The response quantity at a node from its displacement and force.

    Parameters
    ----------
    displacement : array_like, shape (..., nf)
        Complex displacement [m] or twist [rad].
    force : array_like, shape (..., nf)
        Complex internal force [N] or torque [N·m].
    frequency_hz : array_like, shape (nf,)
        [Hz].
    quantity : {'acceleration', 'displacement', 'force'}
        Acceleration is ``−ω² U`` (Shor 2016 eq. 4.10 prints ``+ω² U``; docs/models/errata.md).

    Returns
    -------
    ndarray, shape (..., nf), complex
    """
    if quantity == "displacement":
        return np.asarray(displacement)
    if quantity == "force":
        return np.asarray(force)
    if quantity == "acceleration":
        omega = 2.0 * np.pi * np.asarray(frequency_hz, dtype=float)
        return -(omega**2) * np.asarray(displacement)
    raise ValueError(f"quantity must be one of {QUANTITIES}, got {quantity!r}")


def uniform_rod_bit_displacement(
    force, stiffness, inertia_per_length, length_m, frequency_hz, *, loss_factor=0.0, damping=0.0
) -> np.ndarray:
    """Closed form: displacement at the free end of a uniform rod fixed at the other end.

    ``k* U'' = (iωc − ω²ρA) U``, ``U(0) = 0``, ``k* U'(L) = F`` give ``U = B sinh γx`` and

        U(L) = F tanh(γL) / (k* γ),   γ² = (iωc − ω²ρA) / k*,   k* = k (1 + iη)

    (Shor 2016 eq. 3.52–3.54). A reference for tests and a check of a map column.

    Parameters
    ----------
    force : complex
        Force at the free end [N], positive towards the free end (tension).
    stiffness : float
        ``E A`` [N].
    inertia_per_length : float
        ``ρ A`` [kg/m].
    length_m : float
        [m].
    frequency_hz : array_like, shape (nf,)
        [Hz].
    loss_factor : float
        η [-].
    damping : float
        Viscous damping per length ``c`` [N·s/m²].

    Returns
    -------
    ndarray, shape (nf,), complex
        ``U(L)`` [m].
    """
    omega = 2.0 * np.pi * np.asarray(frequency_hz, dtype=float)
    kstar = stiffness * (1.0 + 1j * loss_factor)
    gamma = np.sqrt((1j * omega * damping - omega**2 * inertia_per_length) / kstar)
    return force * np.tanh(gamma * length_m) / (kstar * gamma)


# ------------------------------------------------------------------------------------------
# Validation shared by the spectra, attenuation and recorder analyses
# ------------------------------------------------------------------------------------------


MAX_FREQUENCIES = 100_000
"""Most frequencies one map or spectrum takes."""


def check_frequencies(frequency_hz, where: str = "frequency_hz") -> np.ndarray:
    """Frequencies [Hz] as a 1-D array, finite and > 0, or an InputError at ``where``.

    Parameters
    ----------
    frequency_hz : float or array_like, shape (nf,)
        Frequencies [Hz]: 1 to :data:`MAX_FREQUENCIES` values, finite and > 0.
    where : str
        Option named in the error.

    Returns
    -------
    ndarray, shape (nf,)
    """
    f = np.atleast_1d(np.asarray(frequency_hz, dtype=float))
    if f.ndim != 1 or f.size == 0:
        raise InputError("give one or more frequencies [Hz]", parameter=where)
    if f.size > MAX_FREQUENCIES:
        raise InputError(
            f"{f.size} frequencies is more than the {MAX_FREQUENCIES} allowed; use a coarser "
            "step or a narrower band",
            parameter=where,
        )
    if not np.all(np.isfinite(f)) or np.any(f <= 0):
        raise InputError(
            f"frequencies must be finite and > 0 Hz, got {f[~(np.isfinite(f) & (f > 0))][0]}",
            parameter=where,
        )
    return f


def default_bit_depths_m(case: Case, count: int = DEFAULT_DEPTH_COUNT) -> np.ndarray:
    """``count`` equally spaced bit depths up to the case's bit depth [m].

    The first is the deeper of 30 % of the case's bit depth (``operation.bit_depth``) and the
    shallowest bit depth the string reaches plus one element; the last is the case's bit
    depth. A single depth when the two meet.

    Parameters
    ----------
    case : Case
    count : int
        Number of depths; default :data:`DEFAULT_DEPTH_COUNT`.
    """
    td = case.bit_depth_m
    # One element of drill pipe at the top at the shallowest.
    reachable = shallowest_bit_depth_m(case) + case.grid.element_length
    start = max(DEFAULT_START_FRACTION * td, min(td, reachable))
    if start >= td:
        return np.array([td])
    return np.linspace(start, td, count)


def _check_quantity(quantity: str) -> str:
    if quantity not in QUANTITIES:
        raise InputError(
            f"quantity '{quantity}' is not one of {', '.join(QUANTITIES)}",
            parameter="quantity",
        )
    return quantity


def _check_force(force, parameter: str = "force", unit: str = "N or N·m") -> complex:
    try:
        value = complex(force)
    except (TypeError, ValueError):
        raise InputError("the force amplitude must be a number", parameter=parameter) from None
    if not np.isfinite(value) or value == 0:
        raise InputError(
            f"the force amplitude must be finite and non-zero [{unit}]",
            parameter=parameter,
        )
    return value


def bit_excitation(
    motion: str, force=None, force_n=None, torque_nm=None, *, torque: bool = True
) -> complex:
    """The amplitude of the harmonic force (torque) at the bit from the ways to give it.

    ``force`` is the generic amplitude (a force [N] in axial motion, a torque [N·m] in
    torsion); ``force_n`` an axial force [N], ``torque_nm`` a torsional torque [N·m] (the
    command line's ``--force`` and ``--torque``, so that a value in the case's force unit
    cannot be taken as a torque). At most one may be given; none gives 1 (a response *per
    unit force*, a transfer function).

    Parameters
    ----------
    motion : {'axial', 'torsional'}
    force : complex, optional
        [N] or [N·m], finite and non-zero.
    force_n, torque_nm : float, optional
        [N], [N·m], finite and > 0; ``force_n`` for axial motion only, ``torque_nm`` for
        torsional motion only.
    torque : bool
        Whether ``torque_nm`` is an argument of the caller (its errors name it).

    Returns
    -------
    complex

    Raises
    ------
    InputError
        Two of them given, ``force_n`` in torsion or ``torque_nm`` axially, a value that is not
        finite, zero or (``force_n``, ``torque_nm``) negative.
    """
    given = [
        name
        for name, value in (("force", force), ("force_n", force_n), ("torque_nm", torque_nm))
        if value is not None
    ]
    if len(given) > 1:
        raise InputError(
            f"give the excitation at the bit once: {given[0]} or {given[1]}, not both",
            parameter=given[1],
        )
    if force_n is not None:
        if motion == "torsional":
            raise InputError(
                "a torsional response is driven by a torque at the bit: give a torque "
                "(torque_nm [N·m]), not a force",
                parameter="force_n",
            )
        value = _check_force(force_n, "force_n", "N")
    elif torque_nm is not None:
        if motion != "torsional":
            raise InputError(
                "an axial response is driven by a force at the bit: give a force "
                "(force_n [N]), not a torque",
                parameter="torque_nm",
            )
        value = _check_force(torque_nm, "torque_nm", "N·m")
    else:
        return 1.0 + 0j if force is None else _check_force(force)
    if value.imag != 0 or value.real < 0:
        raise InputError(
            f"the amplitude must be a number > 0, got {value.real:g}",
            parameter="force_n" if force_n is not None else "torque_nm",
        )
    return value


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


def _zero_warnings(
    motion: str, quantity: str, rows: np.ndarray, ends: list, top, bit, whose: str
) -> tuple[str, ...]:
    """The warning of a sensor whose quantity is zero at every frequency at some (or all) bit
    depths: because of a boundary (:func:`zero_at_sensor`) or, failing that, found zero."""
    rows = np.atleast_2d(rows)
    total = rows.shape[0]
    texts: list[str] = []
    reasons: dict[tuple, int] = {}
    found = 0
    for row, at in zip(rows, ends, strict=True):
        why = zero_at_sensor(quantity, at, top, bit, motion)
        if why is not None:
            key = (at, *why)
            reasons[key] = reasons.get(key, 0) + 1
        elif not np.any(row):
            found += 1
    for (at, reason, hint), count in reasons.items():
        where = "" if count == total else f" at {count} of the {total} bit depths"
        texts.append(
            f"the {motion} {quantity} at the {at} is zero at every frequency{where} because "
            f"{reason}, so the {whose} is blank; {hint}"
        )
    if found:
        where = "" if found == total else f" at {found} of the {total} bit depths"
        texts.append(
            f"the {motion} {quantity} at the sensor is zero at every frequency{where}, so the "
            f"{whose} is blank there; check the sensor's place and the boundaries"
        )
    return tuple(texts)


def _sensor_end(grid: Grid, node: int) -> str | None:
    """``surface`` for node 0, ``bit`` for the last node, None inside the string."""
    if node == 0:
        return "surface"
    if node == grid.n_elements:
        return "bit"
    return None


def resolve_sensor(
    sensor, sensor_from_bit_m, depths: np.ndarray, units: str = "si"
) -> tuple[str, float, str]:
    """Check the sensor options: returns ``(mode, value, label)``.

    ``mode`` is ``bit``, ``surface``, ``md`` (fixed MD ``value``) or ``from_bit`` (``value``
    above the bit).

    Parameters
    ----------
    sensor : None, 'bit', 'surface', float or str
        Where the sensor is: the bit (default), the surface, or an MD [m] (a number or a
        numeric string) between 0 and the shallowest bit depth.
    sensor_from_bit_m : float or None
        Distance of the sensor above the bit [m], ≥ 0 and below the shallowest bit depth;
        excludes a ``sensor`` other than None or ``bit``.
    depths : ndarray
        The bit depths of the analysis [m]; the shallowest bounds the sensor position.
    units : {'si', 'oilfield'}
        Unit system of the lengths in the errors (the case's); default SI.

    Returns
    -------
    mode : str
    value : float
        MD or distance above the bit [m] (0 for ``bit`` and ``surface``).
    label : str
        Human description (``"MD 1200 m"``, ``"30 m above the bit"``).
    """
    from drillwave.results import length_text

    shallowest = float(np.min(depths))
    if sensor_from_bit_m is not None:
        if sensor not in (None, "bit"):
            raise InputError(
                "give the sensor either as an MD or as a distance above the bit, not both",
                parameter="sensor_from_bit_m",
            )
        d = float(sensor_from_bit_m)
        if not np.isfinite(d) or d < 0 or d >= shallowest:
            raise InputError(
                f"the sensor must be inside the string: its distance above the bit must be "
                f">= 0 and below the shallowest bit depth {length_text(shallowest, units)}, "
                f"got {length_text(d, units) if np.isfinite(d) else d}",
                parameter="sensor_from_bit_m",
            )
        return "from_bit", d, f"{d:g} m above the bit"
    if sensor is None or sensor == "bit":
        return "bit", 0.0, "bit"
    if sensor == "surface":
        return "surface", 0.0, "surface"
    if isinstance(sensor, str):
        try:
            sensor = float(sensor)
        except ValueError:
            raise InputError(
                f"sensor '{sensor}' is not bit, surface or an MD [m]",
                parameter="sensor",
            ) from None
    md = float(sensor)
    if not np.isfinite(md) or md < 0 or md > shallowest:
        raise InputError(
            f"sensor MD {length_text(md, units) if np.isfinite(md) else md} is outside the "
            f"string: it must be between 0 and the shallowest bit depth "
            f"{length_text(shallowest, units)}; a sensor that moves with the bit is placed by "
            "its distance above the bit instead",
            parameter="sensor",
        )
    return "md", md, f"MD {md:g} m"


def sensor_node(grid: Grid, mode: str, value: float) -> int:
    """The node of a sensor resolved by :func:`resolve_sensor` on one grid.

    Parameters
    ----------
    grid : Grid
        The discretised string for one bit depth.
    mode : {'bit', 'surface', 'md', 'from_bit'}
    value : float
        MD (``md``) or distance above the bit (``from_bit``) [m]; unused otherwise.

    Returns
    -------
    int
        The node nearest to that position.
    """
    if mode == "bit":
        return grid.n_elements
    if mode == "surface":
        return 0
    if mode == "md":
        return grid.node_at(value)
    return grid.node_at(grid.bit_depth_m - value)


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


class BitExcitation:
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

    def assumptions_text(self, units: str | None = None, *, figure: bool = False) -> str:
        """Boundaries and damping for a title or a summary: ``top rig, bit rock; damping:
        constant 50 N·s/m²`` (with the Coulomb regime and amplitude where there is Coulomb
        damping, :class:`~drillwave.analysis.assumptions.DampingAssumptions`; what the result
        recorded, empty when it recorded neither).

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
        from drillwave.analysis.modes import damping_sources_text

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
        frame.attrs.update(
            quantity=self.quantity,
            unit=self.unit,
            magnitude_unit=self.magnitude_unit,
            sensor=self.sensor,
        )
        return frame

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
        frame.attrs.update(
            quantity=self.quantity,
            unit=self.unit,
            magnitude_unit=self.magnitude_unit,
            sensor=self.sensor,
        )
        return frame

    def sensor_label(self, units: str | None = None) -> str:
        """Where the sensor is, its length in a unit system (:func:`sensor_text`).

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            None for the case's.

        Returns
        -------
        str
        """
        return sensor_text(
            self.sensor, self.sensor_mode, self.sensor_position_m, self.display_units(units)
        )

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


# ------------------------------------------------------------------------------------------
# Case entry points
# ------------------------------------------------------------------------------------------


def spectra(
    case: Case,
    *,
    sensor: str | float = "bit",
    sensor_from_bit_m: float | None = None,
    bit_depths_m=None,
    frequency_hz=None,
    motion: str = "axial",
    quantity: str = "acceleration",
    force: complex | None = None,
    top: str | None = None,
    bit: str | None = None,
    rock_stiffness_n_per_m: float | None = None,
    natural_frequency_count: int = 0,
    force_n: float | None = None,
    torque_nm: float | None = None,
) -> SpectraResult:
    """Frequency intensity map: response at a sensor against frequency and bit depth.

    Shor (2016) §4.8, Fig. 4.12–4.14: a harmonic force at the bit (the bit–rock excitation)
    and the steady response at a sensor near the bit, at the surface or anywhere between.

    Parameters
    ----------
    case : Case
    sensor : 'bit', 'surface' or float
        The sensor: the bit node, the top node, or a fixed MD from the surface [m] (inside the
        string at every bit depth).
    sensor_from_bit_m : float, optional
        Instead of ``sensor``: the sensor is this far above the bit [m] and moves with it (a
        sensor sub in the BHA).
    bit_depths_m : array_like, optional
        Bit depths [m]; default 40 from 30 % of TD to TD (see module notes).
    frequency_hz : array_like, optional
        Frequencies [Hz], > 0; default 0.5–100 Hz in 0.1 Hz steps.
    motion : {'axial', 'torsional'}
    quantity : {'acceleration', 'displacement', 'force'}
        Acceleration ``−ω²U`` [m/s² or rad/s²], displacement [m or rad] or internal force
        [N or N·m] just below the sensor node (at the bit: the force in the bit–rock spring,
        zero for a free bit).
    force : complex, optional
        Amplitude of the harmonic force [N] (torque [N·m] in torsion) at the bit; default 1,
        so that the magnitudes are *per unit force* (transfer functions, ``m/s^2 per N``).
        Responses are linear in it.
    top, bit : str, optional
        Attachment kinds (:func:`drillwave.model.build_model`): top ``fixed``, ``free`` or
        ``rig``, bit ``free``, ``fixed`` or ``rock``; default the case's (in torsion a fixed
        top and a free bit, where the surface acceleration and the bit torque are zero: the
        result then warns, and ``top="free"`` draws the response at a free top).
    rock_stiffness_n_per_m : float, optional
        Bit–rock spring [N/m] overriding the case's.
    natural_frequency_count : int
        Undamped natural frequencies to compute per depth for the overlay (root finding, one
        call per depth); 0 (default) computes none.
    force_n : float, optional
        Instead of ``force``: an axial force amplitude at the bit [N], > 0 (``--force``);
        refused in torsion.
    torque_nm : float, optional
        Instead of ``force``: a torque amplitude at the bit [N·m], > 0, torsional motion only
        (``--torque``).

    Returns
    -------
    SpectraResult
        With a warning where the quantity at the sensor is zero at every frequency because
        of a boundary (a fixed end does not move, a free end carries no force;
        :func:`zero_at_sensor`) and where the motion has no damping at all.

    Raises
    ------
    InputError
        Sensor outside the string (``sensor``, ``sensor_from_bit_m``), frequencies ≤ 0
        (``frequency_hz``), bit depths outside the well path (``bit_depths_m``), unknown motion
        or quantity, the excitation given twice or for the other motion (``force``,
        ``force_n``, ``torque_nm``; :func:`bit_excitation`).
    """
    case = as_case(case)
    from drillwave.frequency.modes import natural_frequencies
    from drillwave.frequency.solve import solve
    from drillwave.string.builder import well_survey

    motion = check_motion(motion)
    quantity = _check_quantity(quantity)
    amplitude = bit_excitation(motion, force, force_n, torque_nm)
    f = default_frequencies_hz() if frequency_hz is None else check_frequencies(frequency_hz)
    natural_frequency_count = whole_number_argument(
        natural_frequency_count, "natural_frequency_count", minimum=0
    )
    survey = well_survey(case)
    depths = check_bit_depths(
        case, default_bit_depths_m(case) if bit_depths_m is None else bit_depths_m, survey
    )
    mode, value, label = resolve_sensor(sensor, sensor_from_bit_m, depths, case.units)
    models = models_for_depths(
        case,
        depths,
        motion=motion,
        top=top,
        bit=bit,
        rock_stiffness_n_per_m=rock_stiffness_n_per_m,
        survey=survey,
    )

    from drillwave.analysis.modes import damping_sources, merge_damping_sources, undamped

    rows = np.empty((depths.size, f.size))
    sensor_md = np.empty(depths.size)
    modes: list[np.ndarray] = []
    ends: list[str | None] = []
    sources: list[tuple[str, ...]] = []
    assumed = []
    without_damping = 0
    progress = Progress("spectra", depths.size, "bit depths")
    deepest = int(np.argmax(depths))  # its strongest peaks are refined for the summary
    deepest_model = None
    for i, model in enumerate(models):
        if i == deepest:
            deepest_model = model
        grid = model.grid
        top_b, bit_b = model.top, model.bit
        node = sensor_node(grid, mode, value)
        ends.append(_sensor_end(grid, node))
        parts = model.damping_breakdown(f)
        damping = parts.total
        sources.append(damping_sources(model, f, breakdown=parts))
        assumed.append(damping_assumptions(model, sources[-1]))
        without_damping += undamped(model, f, damping_per_length=damping)
        progress.advance()
        response = solve(
            grid,
            f,
            motion=motion,
            top=top_b,
            bit=bit_b,
            sources=(model.bit_source(amplitude),),
            damping_per_length=damping,
        )
        rows[i] = np.abs(
            sensor_quantity(response.displacement[node], response.force[node], f, quantity)
        )
        sensor_md[i] = grid.node_md_m[node]
        if natural_frequency_count:
            modes.append(
                np.asarray(
                    natural_frequencies(
                        grid,
                        motion=motion,
                        top=top_b,
                        bit=bit_b,
                        count=natural_frequency_count,
                        fmax_hz=float(f.max()),
                    )
                )
            )
        else:
            modes.append(np.empty(0))
    progress.done()
    top_kind, bit_kind = model.top_kind, model.bit_kind  # the same at every depth
    peaks = refine_peaks_of(
        f,
        rows[deepest],
        _sensor_response(
            deepest_model, sensor_node(deepest_model.grid, mode, value), quantity, amplitude
        ),
    )
    return SpectraResult(
        frequency_hz=f,
        bit_depth_m=depths,
        magnitude=rows,
        sensor=label,
        sensor_md_m=sensor_md,
        quantity=quantity,
        unit=_UNITS[(motion, quantity)],
        motion=motion,
        force_amplitude=float(abs(amplitude)),
        natural_frequencies_hz=tuple(modes),
        sensor_mode=mode,
        sensor_position_m=value,
        top=top_kind,
        bit=bit_kind,
        damping_sources=merge_damping_sources(*sources),
        damping_assumptions=assumed[0].merged(*assumed[1:]),
        lobes=_lobes_of(case),
        resonance_peaks=peaks,
        case_units=case.units,
        case_label=case.name,
        warnings=(
            *_undamped_warnings(motion, without_damping, depths.size, "map's"),
            *_zero_warnings(motion, quantity, rows, ends, top_kind, bit_kind, "map"),
        ),
    )


def _sensor_response(model, node: int, quantity: str, amplitude, bit=None):
    """``evaluate(f)``: the magnitude of ``quantity`` at ``node`` for the bit excitation, with
    the model's damping at those frequencies (and ``bit`` instead of the model's)."""
    from drillwave.frequency.solve import solve

    def evaluate(frequency_hz):
        fs = np.asarray(frequency_hz, dtype=float)
        response = solve(
            model.grid,
            fs,
            motion=model.motion,
            top=model.top,
            bit=model.bit if bit is None else bit,
            sources=(model.bit_source(amplitude),),
            damping_per_length=model.damping_per_length(fs),
        )
        return np.abs(
            sensor_quantity(response.displacement[node], response.force[node], fs, quantity)
        )

    return evaluate


def _lobes_of(case: Case) -> int | None:
    """Lobes of the case's bit (None when it has none or no bit)."""
    bit = case.bit
    return None if bit is None or bit.lobes is None else int(bit.lobes)


def _undamped_warnings(motion: str, count: int, total: int, whose: str) -> tuple[str, ...]:
    """The warning of a map (or formation curves) computed without any damping at ``count``
    of ``total`` bit depths; none when ``count`` is 0. ``whose``: ``"map's"``."""
    from drillwave.analysis.modes import undamped_text

    if not count:
        return ()
    where = "" if count == total else f" at {count} of the {total} bit depths"
    return (
        undamped_text(
            motion,
            f"the {whose} peak heights depend on how close the frequency grid falls to each "
            "resonance, not on the string",
            where,
        ),
    )


def default_formation_stiffnesses(case: Case) -> dict[str, float]:
    """Soft / medium / hard bit–rock springs [N/m]: :data:`FORMATION_SCALES` times the case's
    bit stiffness, or times Shor (2016) Table 4.2's 2.85e6 lbf/in when the bit has none."""
    base = rock_stiffness(case, "axial") or SHOR_BIT_STIFFNESS_N_PER_M
    return {name: scale * base for name, scale in FORMATION_SCALES.items()}


def formation_spectra(
    case: Case,
    *,
    stiffnesses_n_per_m: Mapping[str, float] | None = None,
    bit_depth_m: float | None = None,
    sensor: str | float = "bit",
    sensor_from_bit_m: float | None = None,
    frequency_hz=None,
    quantity: str = "acceleration",
    force: complex | None = None,
    top: str | None = None,
    force_n: float | None = None,
) -> FormationSpectraResult:
    """Axial response against frequency for several formations (bit–rock springs).

    Shor (2016) §4.8.1, Fig. 4.12: the bit–rock spring characterises the formation; a stiffer
    rock raises the BHA / bit resonances, which a sensor near the bit sees shift at formation
    tops. One engine call per formation, all frequencies at once.

    Parameters
    ----------
    case : Case
    stiffnesses_n_per_m : mapping of str to float, optional
        Formation name → bit–rock spring [N/m], > 0; default
        :func:`default_formation_stiffnesses`.
    bit_depth_m : float, optional
        [m]; default the case's.
    sensor, sensor_from_bit_m, frequency_hz, quantity, force, top, force_n
        As :func:`spectra` (axial motion only: the formations are axial bit–rock springs, so
        there is no ``motion``; default amplitude 1, magnitudes per unit force).

    Returns
    -------
    FormationSpectraResult
        With a warning where the quantity at the sensor is zero at every frequency because
        of the top boundary (:func:`zero_at_sensor`), and where nothing damps the motion.
    """
    case, bit_depth_m = case_and_depth(case, bit_depth_m)
    from drillwave.attachments import rock_boundary
    from drillwave.frequency.solve import solve
    from drillwave.string.builder import well_survey

    quantity = _check_quantity(quantity)
    amplitude = bit_excitation("axial", force, force_n)
    f = default_frequencies_hz() if frequency_hz is None else check_frequencies(frequency_hz)
    springs = (
        default_formation_stiffnesses(case)
        if stiffnesses_n_per_m is None
        else dict(stiffnesses_n_per_m)
    )
    if not springs:
        raise InputError("give at least one formation stiffness", parameter="stiffnesses_n_per_m")
    for name, k in springs.items():
        if not np.isfinite(k) or k <= 0:
            raise InputError(
                f"the bit-rock stiffness of '{name}' must be finite and > 0 N/m, got {k:.6g}",
                parameter="stiffnesses_n_per_m",
            )
    survey = well_survey(case)
    depth = float(
        check_bit_depths(
            case, case.bit_depth_m if bit_depth_m is None else bit_depth_m, survey, "bit_depth_m"
        )[0]
    )
    mode, value, label = resolve_sensor(sensor, sensor_from_bit_m, np.array([depth]), case.units)
    (model,) = models_for_depths(
        case, [depth], motion="axial", top=top, bit="free", survey=survey, parameter="bit_depth_m"
    )
    from drillwave.analysis.modes import damping_sources, undamped

    grid = model.grid
    node = sensor_node(grid, mode, value)
    top_b = model.top
    parts = model.damping_breakdown(f)
    damping = parts.total
    # the rock springs below are undamped: only the line, the damping and the top count
    without_damping = undamped(model, f, damping_per_length=damping, ends=(top_b,))
    sources = damping_sources(model, f, breakdown=parts, ends={"top": top_b})
    magnitude = {}
    peaks = {}
    for name, k in springs.items():
        response = solve(
            grid,
            f,
            motion="axial",
            top=top_b,
            bit=rock_boundary(float(k)),
            sources=(model.bit_source(amplitude),),
            damping_per_length=damping,
        )
        magnitude[name] = np.abs(
            sensor_quantity(response.displacement[node], response.force[node], f, quantity)
        )
        peaks[name] = refine_peaks_of(
            f,
            magnitude[name],
            _sensor_response(model, node, quantity, amplitude, bit=rock_boundary(float(k))),
        )
    return FormationSpectraResult(
        frequency_hz=f,
        bit_depth_m=depth,
        stiffness_n_per_m={k: float(v) for k, v in springs.items()},
        magnitude=magnitude,
        sensor=label,
        sensor_md_m=float(grid.node_md_m[node]),
        quantity=quantity,
        unit=_UNITS[("axial", quantity)],
        motion="axial",
        force_amplitude=float(abs(amplitude)),
        sensor_mode=mode,
        sensor_position_m=value,
        top=model.top_kind,
        damping_sources=sources,
        damping_assumptions=damping_assumptions(model, sources),
        lobes=_lobes_of(case),
        resonance_peaks=peaks,
        case_units=case.units,
        case_label=case.name,
        warnings=(
            *_undamped_warnings("axial", int(without_damping), 1, "formation curves'"),
            *_zero_warnings(
                "axial",
                quantity,
                np.max(np.vstack(list(magnitude.values())), axis=0),
                [_sensor_end(grid, node)],
                model.top_kind,
                "rock",
                "figure",
            ),
        ),
    )


__all__ = [
    "BitExcitation",
    "FormationSpectraResult",
    "SpectraResult",
    "bit_excitation",
    "default_formation_stiffnesses",
    "default_frequencies_hz",
    "formation_spectra",
    "refine_peaks_of",
    "sensor_quantity",
    "spectra",
    "uniform_rod_bit_displacement",
    "zero_at_sensor",
]
