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

import numpy as np

from drillwave.analysis.assumptions import damping_assumptions
from drillwave.analysis.progress import Progress
from drillwave.analysis.spectra_results import (
    BitExcitation,
    FormationSpectraResult,
    SpectraResult,
    refine_peaks_of,
    sensor_text,  # noqa: F401 - re-exported: the results' module is an implementation detail
    zero_at_sensor,
)
from drillwave.attachments import rock_stiffness
from drillwave.case import Case, as_case
from drillwave.errors import InputError, whole_number_argument
from drillwave.limits import MAX_FREQUENCIES, MAX_FREQUENCY_HZ, MIN_FREQUENCY_HZ
from drillwave.model import case_and_depth, check_bit_depths, check_sweep_size, models_for_depths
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


def check_frequencies(frequency_hz, where: str = "frequency_hz") -> np.ndarray:
    """Frequencies [Hz] as a 1-D array, finite and > 0, or an InputError at ``where``.

    Parameters
    ----------
    frequency_hz : float or array_like, shape (nf,)
        Frequencies [Hz]: 1 to :data:`drillwave.limits.MAX_FREQUENCIES` values, finite, from
        :data:`drillwave.limits.MIN_FREQUENCY_HZ` to :data:`drillwave.limits.MAX_FREQUENCY_HZ`.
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
            "frequencies must be finite and > 0 Hz, got "
            f"{float(f[~(np.isfinite(f) & (f > 0))][0]):.6g}",
            parameter=where,
        )
    if np.any(f < MIN_FREQUENCY_HZ):
        raise InputError(
            f"frequencies must be at least {MIN_FREQUENCY_HZ:.6g} Hz, got {float(f.min()):.6g} Hz",
            parameter=where,
        )
    if np.any(f > MAX_FREQUENCY_HZ):
        raise InputError(
            f"frequencies must be at most {MAX_FREQUENCY_HZ:.6g} Hz (the rod model of the "
            f"string has no meaning far below that), got {float(f.max()):.6g} Hz",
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


def _stiffness_text(value_n_per_m: float, units: str) -> str:
    """A bit-rock stiffness for a message in the case's unit system, with N/m beside."""
    from drillwave.units import DEFAULT_UNITS, from_si

    unit = DEFAULT_UNITS[units]["stiffness"]
    si = f"{value_n_per_m:.6g} N/m"
    if unit in ("N/m", "newton / meter") or not np.isfinite(value_n_per_m):
        return si
    return f"{float(from_si(value_n_per_m, 'stiffness', unit)):.6g} {unit} ({si})"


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
    check_sweep_size(
        case, depths, f.size, parameter="frequency_hz" if bit_depths_m is None else "bit_depths_m"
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
                f"the bit-rock stiffness of '{name}' must be finite and > 0, got "
                f"{_stiffness_text(k, case.units)}",
                parameter="stiffnesses_n_per_m",
            )
    survey = well_survey(case)
    depth = float(
        check_bit_depths(
            case, case.bit_depth_m if bit_depth_m is None else bit_depth_m, survey, "bit_depth_m"
        )[0]
    )
    check_sweep_size(
        case,
        np.full(len(springs), depth),
        f.size,
        parameter="frequency_hz" if stiffnesses_n_per_m is None else "stiffnesses_n_per_m",
        what="formations",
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
