"""Drillstring mobility seen from the bit, against frequency and bit depth (Shor 2016 §5.7.2).

The mobility ``Y(f) = ω_bit / τ_bit`` [rad/(N·m·s)] is the bit's rotary speed per unit torque
applied at the bit, with the top of the string held by the top drive and its controller:
Shor (2016) eq. 5.39–5.49, written in speed and torque throughout (eq. 5.46 as printed divides
a twist by a torque, eq. 5.49 then uses the speed/torque Z_td of eq. 5.28). The structural
modes of the string appear as its peaks; stacked over bit depths, the rows make the
spectrograms of Fig. 5.31–5.35.

Convention
----------
The top drive's mobility is ``Z_td = ω_pipe / T_pipe`` (eq. 5.28/5.36 as corrected in
:meth:`drillwave.control.controllers.Controller.top_drive_mobility`), ``T_pipe`` the torque the
quill passes into the pipe. The transfer-matrix engine closes the top with an attachment of
dynamic stiffness ``K = −T_pipe / φ_top`` (it exerts ``−K φ`` on the string's end,
:mod:`drillwave.attachments.base`), so ``K(ω) = −iω / Z_td(iω)``: for a PI on a quill of
inertia I, ``Z_td = −1/(I s + kp + ki/s)`` gives ``K = ki + iω kp − I ω²``, a spring, a damper
and a mass (:func:`top_drive_attachment`). A ``speed`` controller (Z_td = 0) is a fixed top.

With the speed/torque transfer matrix ``A'`` of the string from the bit to the surface
(eq. 5.39 with ``φ`` replaced by ``ω = iωφ``: ``A'12 = iω A12``, ``A'21 = A21 / iω``), the
state at the bit follows from the surface one by ``A'^{-1}``, whose diagonal is ``(A'22,
A'11)`` (eq. 5.44–5.45 print ``A11`` and ``A22`` the other way round, which is the same only
for a uniform string). The engine does not multiply the matrices (which overflows for long
damped strings): :func:`bit_mobility` takes the stable downward sweep of
:func:`drillwave.frequency.solve.end_dynamic_stiffness` from the top attachment to the bit,
``z_bit = τ_bit / φ_bit``, and returns ``Y = iω / z_bit`` (a free bit: the driving-point
mobility of the string there).

Damping
-------
The model's (:meth:`drillwave.model.StringModel.damping_breakdown`): the loss factor, mud
and the Coulomb equivalent of the wall friction with the torque-and-drag normal force of each
bit depth, in the case's regime (``damping.coulomb_regime``: ``reversing``, the dissertation's,
by default; ``from_operation`` for a rotating string). The summary states it; with Coulomb
damping the result also holds the deepest bit depth's mobility in the other regime
(:attr:`MobilityResult.regime_comparison`), and ``coulomb_regime=`` recomputes the whole map
in either.

Speed
-----
Vectorised over frequency; at each depth runs of consecutive elements with the same line
properties and the same damping at every frequency are merged into one element before the
sweep (:func:`merge_uniform_elements`: exact, a uniform line's transfer matrices compose), so
a vertical section costs one element whatever its length.
"""

from __future__ import annotations

import numba
import numpy as np

from drillwave.analysis.assumptions import damping_assumptions
from drillwave.analysis.mobility_result import (
    MobilityResult,
    RegimeComparison,
    mobility_peaks,
    well_path_of,
)
from drillwave.analysis.progress import Progress
from drillwave.attachments import Attachment, Fixed, Free, Impedance
from drillwave.case import as_case
from drillwave.errors import InputError, number_argument, whole_number_argument
from drillwave.frequency.elements import LineParameters
from drillwave.limits import MAX_FREQUENCIES, MAX_FREQUENCY_HZ, MIN_FREQUENCY_HZ, check_size
from drillwave.model import check_bit_depths, check_sweep_size, models_for_depths
from drillwave.string.builder import shallowest_bit_depth_m, well_survey

DEFAULT_FMIN_HZ = 0.02
"""Lowest default frequency [Hz]: below the first torsional mode of a 10 km string."""

DEFAULT_FMAX_HZ = 5.0
"""Highest default frequency [Hz]: the band of Shor (2016) Fig. 5.27–5.35 (modes to 5 Hz)."""

DEFAULT_FREQUENCY_COUNT = 2000
"""Default number of frequencies, spaced geometrically (0.28 % steps from 0.02 to 5 Hz: a
mode with a damping ratio of 0.005 spans 3.6 steps at its half-power points)."""

DEFAULT_DEPTH_COUNT = 81
"""Default number of bit depths."""

DEFAULT_START_FRACTION = 0.2
"""The default depths run from this fraction of the case's bit depth to it (1000 m to 5000 m
in 50 m steps for the mobility cases)."""

TOPS = ("top_drive", "fixed", "free")
"""What holds the top: the case's top drive with a controller, a clamp (an ideal speed
control, Z_td = 0) or nothing (Z_td infinite)."""

REGIMES = ("reversing", "from_operation")
"""Regimes of the Coulomb equivalent of the wall friction (``damping.coulomb_regime``)."""


# ------------------------------------------------------------------------------------------
# Pieces
# ------------------------------------------------------------------------------------------


def mobility_frequencies(
    fmin_hz: float | None = None,
    fmax_hz: float | None = None,
    df_hz: float | None = None,
    n_frequencies: int | None = None,
) -> np.ndarray:
    """The frequency grid of a mobility map [Hz].

    With ``df_hz`` a linear grid ``fmin, fmin + df, ...`` up to ``fmax``; otherwise
    ``n_frequencies`` (default :data:`DEFAULT_FREQUENCY_COUNT`) frequencies spaced
    geometrically from ``fmin`` to ``fmax`` (the same relative resolution for every mode).

    Parameters
    ----------
    fmin_hz : float, optional
        Lowest frequency [Hz], > 0; default :data:`DEFAULT_FMIN_HZ`.
    fmax_hz : float, optional
        Highest frequency [Hz], > ``fmin_hz``; default :data:`DEFAULT_FMAX_HZ`.
    df_hz : float, optional
        Step of a linear grid [Hz], > 0; not with ``n_frequencies``.
    n_frequencies : int, optional
        Number of geometrically spaced frequencies, 2 to
        :data:`drillwave.limits.MAX_FREQUENCIES`.

    Returns
    -------
    ndarray, shape (nf,)

    Raises
    ------
    InputError
        A bound that is not a positive number or ``fmax_hz <= fmin_hz`` (naming the bound),
        both ``df_hz`` and ``n_frequencies``, or too many frequencies.
    """
    fmin = DEFAULT_FMIN_HZ if fmin_hz is None else number_argument(fmin_hz, "fmin_hz", above=0)
    fmax = DEFAULT_FMAX_HZ if fmax_hz is None else number_argument(fmax_hz, "fmax_hz", above=0)
    for name, value, given in (("fmin_hz", fmin, fmin_hz), ("fmax_hz", fmax, fmax_hz)):
        if given is not None and not MIN_FREQUENCY_HZ <= value <= MAX_FREQUENCY_HZ:
            raise InputError(
                f"{name} must be from {MIN_FREQUENCY_HZ:.6g} to {MAX_FREQUENCY_HZ:.6g} Hz, got "
                f"{value:.6g} Hz",
                parameter=name,
            )
    if fmax <= fmin:
        raise InputError(
            f"fmax_hz ({fmax:g} Hz) must be larger than fmin_hz ({fmin:g} Hz)",
            parameter="fmax_hz" if fmax_hz is not None else "fmin_hz",
        )
    if df_hz is not None:
        if n_frequencies is not None:
            raise InputError(
                "give the frequency step (df_hz) or the number of frequencies "
                "(n_frequencies), not both",
                parameter="n_frequencies",
            )
        df = number_argument(df_hz, "df_hz", above=0)
        # fmin + k df for k = 0 .. floor((fmax - fmin) / df): never beyond fmax
        steps = check_size(
            np.floor((fmax - fmin) / df * (1 + 1e-12)) + 1,  # inf for a subnormal step
            MAX_FREQUENCIES,
            what=f"frequencies ({fmin:.6g} to {fmax:.6g} Hz in steps of {df:.6g} Hz)",
            parameter="df_hz",
            hint="use a larger step",
        )
        return np.minimum(fmin + df * np.arange(steps), fmax)
    count = whole_number_argument(
        DEFAULT_FREQUENCY_COUNT if n_frequencies is None else n_frequencies,
        "n_frequencies",
        minimum=2,
        maximum=MAX_FREQUENCIES,
    )
    return np.geomspace(fmin, fmax, count)


def _frequency_parameter(fmax_hz, df_hz, n_frequencies) -> str:
    """The frequency argument that makes a mobility map large (for a size error)."""
    if df_hz is not None:
        return "df_hz"
    if n_frequencies is not None:
        return "n_frequencies"
    return "fmax_hz"


def default_mobility_depths_m(case, count: int = DEFAULT_DEPTH_COUNT) -> np.ndarray:
    """``count`` equally spaced bit depths from 20 % of the case's bit depth to it [m].

    The first is raised, where needed, to the shallowest bit depth the string reaches plus
    one element (the sweep lengthens the top drill pipe); a single depth when they meet.

    Parameters
    ----------
    case : drillwave.case.Case
    count : int
        Number of depths; default :data:`DEFAULT_DEPTH_COUNT`.
    """
    td = case.bit_depth_m
    reachable = shallowest_bit_depth_m(case) + case.grid.element_length
    start = max(DEFAULT_START_FRACTION * td, min(td, reachable))
    if start >= td:
        return np.array([td])
    return np.linspace(start, td, count)


def top_drive_attachment(controller) -> Attachment:
    """The top drive and its controller as the string's top attachment (module docstring).

    ``K(ω) = −iω / Z_td(iω)`` [N·m/rad] from the controller's top-drive mobility; a ``speed``
    controller (Z_td = 0, the top follows the set point) is a fixed top.

    Parameters
    ----------
    controller : drillwave.control.controllers.Controller
        A case's controller with its top drive.

    Returns
    -------
    Attachment
        :class:`~drillwave.attachments.Fixed` for a ``speed`` controller, else an
        :class:`~drillwave.attachments.Impedance` named ``top drive (<name>)``.
    """
    if controller.kind == "speed":
        return Fixed()

    def stiffness(omega):
        omega = np.asarray(omega, dtype=float)
        return -1j * omega / controller.top_drive_mobility(1j * omega)

    return Impedance(stiffness, name=f"top drive ({controller.name})")


def merge_uniform_elements(line: LineParameters, damping_per_length) -> tuple:
    """Runs of identical consecutive elements merged into one element each (exact).

    Two neighbouring beam elements merge when their stiffness, inertia per length and loss
    factor are equal, their common node carries no concentrated inertia and their damping per
    length is equal at every frequency: the transfer matrix of a uniform line over
    ``L1 + L2`` is the product of those over ``L1`` and ``L2`` (Shor 2016 eq. 5.39), so the
    merged line has the same end dynamic stiffness. Spring elements are kept as they are.

    Parameters
    ----------
    line : LineParameters
        The line (n elements).
    damping_per_length : float or array_like, shape (n,) or (n, nf)
        Viscous damping per length [N·m·s/m] (torsional) or [N·s/m²] (axial).

    Returns
    -------
    merged : LineParameters
        The line with ``m ≤ n`` elements.
    damping : ndarray, shape (m, nf) or (m, 1)
        The damping rows of the merged elements.
    """
    n = line.n_elements
    damping = np.asarray(damping_per_length, dtype=float)
    if damping.ndim < 2:
        damping = np.broadcast_to(damping.reshape(-1, 1) if damping.ndim else damping, (n, 1))
    damping = np.broadcast_to(damping, (n, damping.shape[-1]))
    beam = line.spring == 0
    same = (
        beam[1:]
        & beam[:-1]
        & (line.stiffness[1:] == line.stiffness[:-1])
        & (line.inertia_per_length[1:] == line.inertia_per_length[:-1])
        & (line.loss_factor[1:] == line.loss_factor[:-1])
        & (line.node_mass[1:-1] == 0)
        & np.all(damping[1:] == damping[:-1], axis=1)
    )
    starts = np.concatenate([[0], np.flatnonzero(~same) + 1])
    if starts.size == n:
        return line, np.ascontiguousarray(damping)
    nodes = np.concatenate([starts, [n]])
    merged = LineParameters(
        np.add.reduceat(line.length_m, starts),
        line.stiffness[starts],
        line.inertia_per_length[starts],
        line.loss_factor[starts],
        line.spring[starts],
        line.node_mass[nodes],
    )
    return merged, np.ascontiguousarray(damping[starts])


def bit_mobility(line, frequency_hz, *, top: Attachment, damping_per_length=0.0) -> np.ndarray:
    """Mobility ``ω_bit / τ_bit`` of the string seen from a free bit [rad/(N·m·s)], (nf,).

    Shor (2016) eq. 5.39–5.49 in speed and torque (module docstring): ``iω / z_bit`` with
    ``z_bit`` the dynamic stiffness of the string hanging from ``top``, with the concentrated
    inertias at every node including the bit's. The line is first merged
    (:func:`merge_uniform_elements`); a line of beam elements is then swept from the top to
    the bit by the compiled ``_sweep_to_bit`` (the bounded element matrices of
    :mod:`drillwave.frequency.elements`, ``e^{-γL}`` times eq. 5.39, its propagation constant
    formed per element and frequency in the same loop), a line with springs by
    :func:`drillwave.frequency.solve.end_dynamic_stiffness`. Both are the stable
    downward sweep; the first skips the engine's general set-up (nodal sources, both sweeps).
    Its real part is ≥ 0 for a passive string and top.

    Parameters
    ----------
    line : LineParameters or Grid
        The torsional line (a Grid is mapped to it).
    frequency_hz : array_like, shape (nf,)
        Frequencies [Hz], > 0.
    top : Attachment
        What holds the top (:func:`top_drive_attachment`, ``Fixed()``, ``Free()``).
    damping_per_length : float or array_like, shape (n,) or (n, nf)
        Viscous damping per length [N·m·s/m], finite and ≥ 0.

    Returns
    -------
    ndarray, complex, shape (nf,)
    """
    from drillwave.frequency.elements import as_line_parameters, check_frequency, damping_array

    f = check_frequency(frequency_hz)
    p = as_line_parameters(line, "torsional")
    # the engine's validation and broadcast: a scalar, one value per element or (n, nf)
    return _line_mobility(p, f, top, damping_array(damping_per_length, p.n_elements, f.size))


def _line_mobility(p, f, top, damping_per_length) -> np.ndarray:
    """:func:`bit_mobility` of a checked line, frequencies and damping (n, nf)."""
    from drillwave.frequency.solve import end_dynamic_stiffness

    merged, damping = merge_uniform_elements(p, damping_per_length)
    omega = 2.0 * np.pi * f
    if np.any(merged.is_spring):
        z = end_dynamic_stiffness(
            merged, f, motion="torsional", top=top, damping_per_length=damping
        )
        return 1j * omega / z
    u0, q0 = top.state_direction(omega, np.ones_like(omega), "top")
    u, q = _sweep_to_bit(
        np.ascontiguousarray(merged.length_m),
        np.ascontiguousarray(merged.stiffness * (1.0 + 1j * merged.loss_factor)),
        np.ascontiguousarray(merged.inertia_per_length),
        np.ascontiguousarray(np.broadcast_to(damping, (merged.n_elements, f.size))),
        np.ascontiguousarray(merged.node_mass),
        omega,
        np.asarray(u0, dtype=complex),
        np.asarray(q0, dtype=complex),
    )
    with np.errstate(divide="ignore", invalid="ignore"):
        y = 1j * omega * u / q
    if not np.all(np.isfinite(y)):
        bad = f[~np.isfinite(y)][0]
        raise InputError(
            f"the mobility is unbounded at {bad:.6g} Hz (an undamped resonance of the string "
            "clamped at the bit); add damping or move the frequency",
            parameter="frequency_hz",
        )
    return y


@numba.njit(cache=True)
def _sweep_to_bit(length, kstar, inertia, damping, node_mass, omega, u0, q0):  # pragma: no cover
    """The state ``(U, F)`` just below each node from the top down, returned at the bit.

    Per element and frequency: the propagation constant ``γ = √((iωc − ω²ρJ)/k*)`` with
    ``Re γ ≥ 0`` and ``zc = k* γ`` (Shor 2016 eq. 5.40–5.41; as
    :func:`drillwave.frequency.elements.propagation_constant`), the transfer matrix of eq. 5.39
    times ``e^{-γL}``, ``[[c, s/zc], [zc s, c]]`` with ``c = (1 + e^{-2γL})/2``,
    ``s = (1 − e^{-2γL})/2`` (bounded for any length), then the node's load ``F += −ω² J U``;
    the state is renormalised after each element (only its direction counts: ``z_bit = F/U``).

    Parameters
    ----------
    length : ndarray, shape (m,)
        Element lengths [m].
    kstar : ndarray, complex, shape (m,)
        ``G J (1 + iη)`` [N·m²].
    inertia : ndarray, shape (m,)
        ``ρ J`` [kg·m²/m].
    damping : ndarray, shape (m, nf)
        Viscous damping per length [N·m·s/m].
    node_mass : ndarray, shape (m+1,)
        Concentrated inertia at each node [kg·m²].
    omega : ndarray, shape (nf,)
        [rad/s].
    u0, q0 : ndarray, complex, shape (nf,)
        The top attachment's state direction ``(U, F)`` (``F = K U``).

    Returns
    -------
    u, q : ndarray, complex, shape (nf,)
        The state direction at the bit.
    """
    m = length.size
    nf = omega.size
    u = np.empty(nf, dtype=np.complex128)
    q = np.empty(nf, dtype=np.complex128)
    for k in range(nf):
        u[k] = u0[k]
        q[k] = q0[k] - omega[k] ** 2 * node_mass[0] * u0[k]
    for e in range(m):
        ks = kstar[e]
        root = 1.0 / np.sqrt(ks)  # γ = ±√(iωc − ω²ρJ) / √k*, the sign fixed below
        two_l = 2.0 * length[e]
        rho = inertia[e]
        mass = node_mass[e + 1]
        for k in range(nf):
            w = omega[k]
            g = np.sqrt(complex(-w * w * rho, w * damping[e, k])) * root
            if g.real < 0.0 or (g.real == 0.0 and g.imag < 0.0):
                g = -g
            z = ks * g
            inv = 1.0 / z
            e2 = np.exp(-two_l * g)
            c = 0.5 * (1.0 + e2)
            s = 0.5 * (1.0 - e2)
            u2 = c * u[k] + s * inv * q[k]
            q2 = c * q[k] + z * s * u[k] - w * w * mass * u2
            # any positive scale keeps the direction; this one keeps U and F/zc of order 1
            scale = 1.0 / max(
                abs(u2.real) + abs(u2.imag),
                (abs(q2.real) + abs(q2.imag)) * (abs(inv.real) + abs(inv.imag)),
            )
            u[k] = u2 * scale
            q[k] = q2 * scale
    return u, q


def _check_choice(value, allowed, parameter: str):
    if value is not None and value not in allowed:
        raise InputError(
            f"{parameter} '{value}' is not one of {', '.join(allowed)}", parameter=parameter
        )
    return value


def resolve_top(case, controller: str | None = None, top: str | None = None):
    """The top attachment of a mobility map and its description.

    Parameters
    ----------
    case : drillwave.case.Case
    controller : str, optional
        A ``controllers`` entry of the case; default its first (with ``top`` None or
        ``top_drive``).
    top : {'top_drive', 'fixed', 'free'}, optional
        What holds the top (:data:`TOPS`); default ``top_drive``.

    Returns
    -------
    attachment : Attachment
    top : str
        ``top_drive``, ``fixed`` or ``free``.
    controller : drillwave.control.controllers.Controller or None
        The controller (None for a fixed or free top).

    Raises
    ------
    InputError
        An unknown ``top``, a ``controller`` with a fixed or free top, a controller the
        case does not have, a case without controllers (or without ``top_drive``).
    """
    from drillwave.control.controllers import Controller

    _check_choice(top, TOPS, "top")
    if top in ("fixed", "free"):
        if controller is not None:
            raise InputError(
                f"a {top} top has no controller: give controller or top='{top}', not both",
                parameter="controller",
            )
        return (Fixed() if top == "fixed" else Free()), top, None
    if not case.controllers:
        raise InputError(
            "the mobility is seen with the top drive's controller at the surface, and the "
            "case has no controllers section; add one (with top_drive) or give top='fixed' "
            "or top='free'",
            file=case.source,
            where="controllers",
        )
    chosen = Controller.from_case(case, controller)
    return top_drive_attachment(chosen), "top_drive", chosen


# ------------------------------------------------------------------------------------------
# The analysis
# ------------------------------------------------------------------------------------------


def _regime_case(case, coulomb_regime: str | None):
    _check_choice(coulomb_regime, REGIMES, "coulomb_regime")
    if coulomb_regime is None or coulomb_regime == case.damping.coulomb_regime:
        return case
    return case.replace(damping={"coulomb_regime": coulomb_regime})


def _row(model, f: np.ndarray, top_attachment: Attachment):
    """|Y| at one depth with the model's damping, what damped it and whether nothing did."""
    from drillwave.analysis.modes import damping_sources, undamped

    parts = model.damping_breakdown(f)  # (n, nf), finite and >= 0 by construction
    y = np.abs(_line_mobility(model.line, f, top_attachment, parts.total))
    # What damps: every source is zero at all frequencies or at none, except the
    # from_operation Coulomb part, which grows with frequency from zero below its onset, so
    # the highest frequency tells (and costs one column instead of the map's).
    last = _column(parts, -1)
    ends = {"top": top_attachment, "bit": model.bit}
    sources = damping_sources(model, f[-1:], breakdown=last, ends=ends)
    quiet = undamped(model, f[-1:], damping_per_length=last.total, ends=tuple(ends.values()))
    return y, sources, damping_assumptions(model, sources), quiet


def _column(parts, k: int):
    """The damping breakdown at one of its frequencies (``k``: its index)."""
    import dataclasses

    pick = slice(k, k + 1) if k != -1 else slice(-1, None)
    return dataclasses.replace(
        parts,
        frequency_hz=parts.frequency_hz[pick],
        constant=parts.constant[:, pick],
        mud=parts.mud[:, pick],
        coulomb=parts.coulomb[:, pick],
        total=parts.total[:, pick],
    )


def mobility(
    case,
    *,
    bit_depths_m=None,
    fmin_hz: float | None = None,
    fmax_hz: float | None = None,
    df_hz: float | None = None,
    n_frequencies: int | None = None,
    controller: str | None = None,
    top: str | None = None,
    coulomb_regime: str | None = None,
    compare_regime: bool = True,
) -> MobilityResult:
    """Drillstring mobility |ω_bit/τ_bit| against frequency and bit depth (Shor 2016 §5.7.2).

    Eq. 5.39–5.49 in speed and torque (module docstring): the mobility of the string seen
    from a free bit with the top drive's Z_td of ``controller`` at the surface, damped as the
    case says (loss factor, mud, Coulomb equivalent of the wall friction from torque and
    drag at each bit depth). Depth sweeps lengthen the top drill pipe.

    Parameters
    ----------
    case : Case, str, Path or StringModel
        The case (an embedded case's name, a case file, or a model of it: its case is used).
    bit_depths_m : array_like, optional
        Bit depths [m]; default :func:`default_mobility_depths_m` (81 from 20 % of the case's
        bit depth to it).
    fmin_hz, fmax_hz : float, optional
        Frequency band [Hz]; default 0.02–5 Hz (:func:`mobility_frequencies`).
    df_hz : float, optional
        A linear grid of this step [Hz] instead of the geometric default.
    n_frequencies : int, optional
        Number of geometrically spaced frequencies; default 2000.
    controller : str, optional
        A ``controllers`` entry of the case; default its first.
    top : {'top_drive', 'fixed', 'free'}, optional
        What holds the top; default the top drive with ``controller`` (a fixed top is an
        ideal speed control, a free top has no drive).
    coulomb_regime : {'reversing', 'from_operation'}, optional
        The regime of the Coulomb equivalent instead of the case's ``damping.coulomb_regime``.
    compare_regime : bool
        With Coulomb damping, also compute the deepest bit depth in the other regime for the
        summary (:attr:`MobilityResult.regime_comparison`); default True.

    Returns
    -------
    MobilityResult
        With a warning where nothing damps the torsional motion (the peak heights then depend
        on the frequency grid).

    Raises
    ------
    InputError
        Bad frequencies (``fmin_hz``, ``fmax_hz``, ``df_hz``, ``n_frequencies``), bit depths
        the string cannot reach (``bit_depths_m``), an unknown ``top`` or ``coulomb_regime``,
        a ``controller`` the case does not have or a case without controllers.
    """
    from drillwave.analysis.modes import merge_damping_sources, undamped_text

    case = _regime_case(as_case(case), coulomb_regime)
    if not isinstance(compare_regime, bool):
        raise InputError("compare_regime must be True or False", parameter="compare_regime")
    f = mobility_frequencies(fmin_hz, fmax_hz, df_hz, n_frequencies)
    attachment, top_kind, chosen = resolve_top(case, controller, top)
    survey = well_survey(case)
    depths = check_bit_depths(
        case,
        default_mobility_depths_m(case) if bit_depths_m is None else bit_depths_m,
        survey,
    )
    check_sweep_size(
        case,
        depths,
        f.size,
        parameter=_frequency_parameter(fmax_hz, df_hz, n_frequencies)
        if bit_depths_m is None
        else "bit_depths_m",
    )
    rows = np.empty((depths.size, f.size))
    sources, assumed, quiet = [], [], 0
    progress = Progress("mobility", depths.size, "bit depths")
    models = models_for_depths(
        case, depths, motion="torsional", top="fixed", bit="free", survey=survey
    )
    for i, model in enumerate(models):
        rows[i], found, assumption, silent = _row(model, f, attachment)
        sources.append(found)
        assumed.append(assumption)
        quiet += int(silent)
        progress.advance()
    progress.done()
    comparison = None
    if compare_regime and case.damping.coulomb:
        comparison = _compare_regimes(case, depths, f, rows, attachment, survey)
    warnings = ()
    if quiet:
        where = "" if quiet == depths.size else f" at {quiet} of the {depths.size} bit depths"
        warnings = (
            undamped_text(
                "torsional",
                "the mobility's peaks are unbounded and their heights depend on how close "
                "the frequency grid falls to each mode",
                where,
            ),
        )
    return MobilityResult(
        frequency_hz=f,
        bit_depth_m=depths,
        mobility=rows,
        top=top_kind,
        controller=None if chosen is None else chosen.name,
        controller_kind=None if chosen is None else chosen.kind,
        pipe_mobility_rad_per_nm_s=_pipe_mobility(case, chosen),
        damping_sources=merge_damping_sources(*sources),
        damping_assumptions=assumed[0].merged(*assumed[1:]),
        coulomb_regime=case.damping.coulomb_regime if case.damping.coulomb else None,
        regime_comparison=comparison,
        well_path=well_path_of(survey),
        case_units=case.units,
        case_label=case.name,
        warnings=warnings,
    )


def _pipe_mobility(case, chosen) -> float:
    if chosen is not None:
        return float(chosen.pipe_mobility_rad_per_nm_s)
    from drillwave.control.controllers import pipe_mobility

    return float(pipe_mobility(case))


def _compare_regimes(case, depths, f, rows, attachment, survey) -> RegimeComparison:
    """The deepest bit depth's mobility in the other Coulomb regime."""
    deepest = int(np.argmax(depths))
    other = "from_operation" if case.damping.coulomb_regime == "reversing" else "reversing"
    other_case = case.replace(damping={"coulomb_regime": other})
    (model,) = models_for_depths(
        other_case,
        [float(depths[deepest])],
        motion="torsional",
        top="fixed",
        bit="free",
        survey=survey,
    )
    y, sources, assumption, _ = _row(model, f, attachment)
    return RegimeComparison(
        bit_depth_m=float(depths[deepest]),
        regime=other,
        mobility=y,
        peaks=mobility_peaks(f, y),
        case_peaks=mobility_peaks(f, rows[deepest]),
        damping_assumptions=assumption,
    )


__all__ = [
    "DEFAULT_DEPTH_COUNT",
    "DEFAULT_FMAX_HZ",
    "DEFAULT_FMIN_HZ",
    "DEFAULT_FREQUENCY_COUNT",
    "REGIMES",
    "TOPS",
    "MobilityResult",
    "RegimeComparison",
    "bit_mobility",
    "default_mobility_depths_m",
    "merge_uniform_elements",
    "mobility",
    "mobility_frequencies",
    "mobility_peaks",
    "resolve_top",
    "top_drive_attachment",
]
