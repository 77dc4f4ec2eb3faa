"""The time-domain line: cells of equal travel time on the shared string model, and its runs.

:func:`time_line` turns a :class:`~drillwave.model.StringModel` (torsional or axial) into a
:class:`TimeLine`: cells whose waves all take the same time ``dt`` to cross them, so that the
Riemann invariants of the wave equation move exactly one cell per step (CFL = 1; Shor 2016
eq. 5.11 solved along its characteristics instead of by the finite differences of eq. 3.97,
after Aarsnes & Shor 2018). Impedance steps between sections sit on cell boundaries and are
carried exactly. Damping, wall friction and concentrated inertias become lumps at the cell
boundaries (the nodes). :func:`run_line` runs the compiled kernel
(:mod:`drillwave.time.kernel`) on a line with chosen ends and returns a :class:`LineRun`.

Sign conventions: node 0 is the surface, node N the bit. Speeds are positive in the drilling
direction (torsion) or downhole (axial). The *load* is the torque (force) the pipe transmits
downward: positive when the upper end leads (the torque the pipe exerts against the quill
when the top drive turns it; axially, compression). The bit load is the resistance of the
rock and the wall on the bit node, positive against positive motion.

Derivation, rounding rules and what each test checks: ``docs/models/time-domain.md``.
"""

from __future__ import annotations

import math

import numpy as np

from drillwave.attachments import Attachment
from drillwave.errors import InputError, number_argument
from drillwave.frequency.modes import natural_frequencies
from drillwave.mechanics.damping import hysteretic_equivalent_damping_per_length
from drillwave.string.grid import GRAVITY
from drillwave.time import kernel as _kernel
from drillwave.time.bit import BitLaw
from drillwave.time.line import LineRun, Section, TimeLine
from drillwave.time.relaxation import WORST_ACCEPTED_ERROR, fit_relaxation

DEFAULT_STICK_SPEED = {"torsional": 1.0, "axial": 0.01}
"""Default re-stick threshold of the wall contacts: 1 rad/s in torsion (about 0.06 m/s at a
5 in pipe's wall), 0.01 m/s axially [rad/s], [m/s] (``docs/models/time-domain.md``)."""

MAX_CELLS = 100_000
"""Most cells a line may have (memory and run time)."""

MIN_CELL_LENGTH_M = 0.1
"""Shortest cell [m]."""

MAX_CELL_LENGTH_M = 100.0
"""Longest cell [m] (the case grid's own limit on element length)."""

OUTPUT_RATE_RANGE_HZ = (100.0, 1e5)
"""Allowed output rates [Hz]."""

TOPS = ("fixed", "free", "speed", "top_drive")
"""Top ends of :func:`run_line`."""

BITS = ("free", "fixed")
"""Bit ends of :func:`run_line` given by name (a :class:`~drillwave.time.bit.BitLaw` is the
third kind)."""

_LIMITS = {"torsional": (1e4, 1e8), "axial": (1e3, 1e10)}
"""Speeds [rad/s | m/s] and loads [N·m | N] beyond which a run has blown up."""

_TOP_CODE = {
    "fixed": _kernel.TOP_FIXED,
    "free": _kernel.TOP_FREE,
    "speed": _kernel.TOP_SPEED,
    "top_drive": _kernel.TOP_DRIVE,
}


# ------------------------------------------------------------------------------------------
# From the model to cells
# ------------------------------------------------------------------------------------------


def _sections(length, impedance, speed):
    """Index ranges ``[(i0, i1), ...]`` of runs of elements with equal impedance and speed."""
    bounds = [0]
    for i in range(1, length.size):
        same = math.isclose(impedance[i], impedance[i - 1], rel_tol=1e-9) and math.isclose(
            speed[i], speed[i - 1], rel_tol=1e-9
        )
        if not same:
            bounds.append(i)
    bounds.append(length.size)
    return list(zip(bounds[:-1], bounds[1:], strict=True))


def _lumped(edges_md, per_length, node_md) -> np.ndarray:
    """Integral of a piecewise-constant per-length quantity over each node's half cells.

    ``edges_md`` (n+1,) bounds the elements that carry ``per_length`` (n,); each node gets the
    integral from the middle of the cell above to the middle of the cell below (the ends from
    the node itself). The total is conserved exactly.
    """
    cumulative = np.concatenate([[0.0], np.cumsum(per_length * np.diff(edges_md))])
    mids = np.concatenate([[node_md[0]], 0.5 * (node_md[1:] + node_md[:-1]), [node_md[-1]]])
    at = np.interp(mids, edges_md, cumulative)
    return np.diff(at)


def _check_cell_length(cell_length_m, total_m: float) -> float:
    shortest = max(MIN_CELL_LENGTH_M, total_m / MAX_CELLS)
    longest = min(MAX_CELL_LENGTH_M, total_m / 2)
    allowed = f"from {shortest:.4g} m to {longest:.4g} m for this {total_m:.1f} m string"
    if isinstance(cell_length_m, bool):
        raise InputError(f"cell_length_m must be a number {allowed}", parameter="cell_length_m")
    try:
        value = float(cell_length_m)
    except (TypeError, ValueError):
        raise InputError(
            f"cell_length_m must be a number {allowed}", parameter="cell_length_m"
        ) from None
    if not math.isfinite(value) or value < shortest * (1 - 1e-12) or value > longest:
        raise InputError(
            f"cell_length_m must be {allowed} (at least 2 cells, at most {MAX_CELLS} cells); "
            f"got {cell_length_m!r}",
            parameter="cell_length_m",
        )
    return value


def _damping_frequency(model, damping_frequency_hz) -> float:
    """The frequency of frequency-dependent damping: given, or the first mode clamped at the
    top and free at the bit."""
    if damping_frequency_hz is not None:
        return number_argument(damping_frequency_hz, "damping_frequency_hz", above=0)
    return first_mode_hz(model)


def first_mode_hz(model) -> float:
    """The first natural frequency of a model's line clamped at the top and free at the bit
    [Hz]: the stick-slip mode, where :func:`time_line` turns loss factors into viscous damping
    by default.

    Parameters
    ----------
    model : drillwave.model.StringModel
        The string.

    Returns
    -------
    float
    """
    modes = natural_frequencies(
        model.line, motion=model.motion, top=Attachment.fixed(), bit=Attachment.free(), count=1
    )
    if modes.size == 0:  # pragma: no cover - a beam line always has a mode
        raise InputError("the string has no natural frequency", parameter="damping_frequency_hz")
    return float(modes[0])


def _wall_limits(model, wall_friction):
    """Static and kinetic wall friction per length of each element [N·m/m] or [N/m]."""
    n = model.n_elements
    if wall_friction is None:
        wall_friction = model.friction is not None
    if not wall_friction:
        return np.zeros(n), np.zeros(n), False
    wall = model.wall  # InputError when the case has no friction section
    per_length = wall.normal_force_per_length_n_per_m
    arm = (
        0.5 * np.asarray(model.grid.contact_od_m, dtype=float)
        if model.motion == "torsional"
        else 1.0
    )
    return per_length * wall.static * arm, per_length * wall.kinetic * arm, True


def _static_axial(model, node_md):
    """Static true tension and stretch at the nodes (Shor 2016 eq. 3.90–3.92, tapered).

    The effective tension of the operating mode (soft-string torque and drag without axial
    friction for a rotating string, WOB at the bit on bottom) minus the mud pressure on the
    steel cross-section, ``T = T_eff − p A`` (the ``−A p(L)`` term of eq. 3.91); the stretch is
    ``s(z) = ∫₀^z T / (E A) dz`` from the hook.
    """
    mode = model.wall.mode if model.friction is not None else "rotating"
    td = model.torque_drag((mode,)) if model.friction is not None else None
    grid = model.grid
    if td is None:
        from drillwave.mechanics.torque_drag import torque_drag

        td = torque_drag(
            grid,
            mud_density_kg_m3=model.case.fluid.density,
            friction_cased=0.0,
            friction_open_hole=0.0,
            wob_n=model.case.operation.wob,
            modes=(mode,),
        )
    effective = np.asarray(td.tension_n[mode], dtype=float)
    pressure = model.case.fluid.density * GRAVITY * np.asarray(grid.tvd_m, dtype=float)
    area = np.asarray(grid.area_m2, dtype=float)
    edges = np.asarray(grid.node_md_m, dtype=float)
    element = np.clip(np.searchsorted(edges, node_md, side="right") - 1, 0, area.size - 1)
    eff_nodes = np.interp(node_md, edges, effective)
    true_nodes = eff_nodes - np.interp(node_md, edges, pressure) * area[element]
    # stretch: integrate T/(EA) per element (trapezoid of the element's end tensions)
    true_edges = effective - pressure * np.concatenate([area, area[-1:]])
    strain = 0.5 * (true_edges[1:] + true_edges[:-1]) / model.line.stiffness
    stretch_edges = np.concatenate([[0.0], np.cumsum(strain * np.diff(edges))])
    return true_nodes, np.interp(node_md, edges, stretch_edges)


def time_line(
    model,
    cell_length_m: float | None = None,
    *,
    damping_frequency_hz: float | None = None,
    stick_speed: float | None = None,
    wall_friction: bool | None = None,
    bit_inertia_kg_m2: float | None = None,
    material_damping: str = "relaxation",
) -> TimeLine:
    """Cells of equal travel time on a string model (Shor 2016 §3.3, eq. 5.11; Aarsnes & Shor
    2018).

    The wave step is ``dt = cell_length_m / c_max`` (``c_max`` the fastest section's wave
    speed in the model; with relaxation mechanisms the cells carry the unrelaxed speed, so they
    are ``√(G_U/G)`` longer: 1.8 % for η = 0.01, 20 % for η = 0.1). Each section (a run of
    elements of one impedance and wave speed) gets a whole
    number of cells: its lower end is put at the multiple of ``dt`` nearest to the cumulative
    travel time from the surface, so every section boundary — and the bit — is reached within
    ``dt/2`` of the true time, and the cells of a section share its length equally. The
    impedance of every cell is its section's (impedance steps are exact); the wave speed of a
    section changes by at most ``dt / (2 T_section)``. A section shorter than ``dt/2`` of
    travel gets no cell: its inertia is lumped at the node where it sits (and a warning says
    so).

    Material damping (the loss factor η of each element, Shor 2016 §3.4.1), by default
    (``material_damping='relaxation'``): four relaxation mechanisms per cell acting on its
    twist (:func:`drillwave.time.relaxation.fit_relaxation`), fitted so that the stepped line's
    loss factor is η within a few per cent from 0.05 to 20 Hz — internal, like the frequency
    domain's complex modulus ``G(1 + iη)``: no torque on a rigidly turning string, ``ζ ≈ η/2`` at
    every mode. The cells then carry the unrelaxed modulus ``G_U`` (impedance and wave speed
    ``√(G_U/G)`` times the model's, cut as above), with ``Re G* = G`` at
    ``damping_frequency_hz``. ``material_damping='viscous'`` is the older model: the viscous
    equivalent ``η ω ρA`` to ground at ``damping_frequency_hz`` only (exact there, ``ζ`` falling
    as ``1/f`` above it, and a drag on steady rotation).

    Lumps at the nodes, each over the half cells on either side (totals conserved):

    - viscous damping to ground: ``model.damping_per_length(f, coulomb=False)`` (constant and
      mud damping, as the frequency domain has them; wall friction is modelled as friction,
      not as its Coulomb equivalent) at ``f = damping_frequency_hz`` (plus ``η ω ρA`` with
      ``material_damping='viscous'``);
    - wall friction: the normal force of the operating mode per length (``model.wall``,
      soft-string torque and drag) times the static and the kinetic factors, times the
      contact radius ``contact_od / 2`` for torsion;
    - inertia: the line's concentrated masses (``node_mass``), at their nearest node, and
      ``bit_inertia_kg_m2`` at the bit.

    Parameters
    ----------
    model : drillwave.model.StringModel
        The string (its ``motion`` picks the line). Spring elements (shock subs) are refused.
    cell_length_m : float, optional
        Length of the cells of the fastest section [m]; default the case's element length
        (``grid.element_length``, 30 ft). Allowed: at least 0.1 m (and at most 100 000
        cells), at most 100 m and half the string.
    damping_frequency_hz : float, optional
        Where frequency-dependent damping (mud; the viscous loss factor) is evaluated and where
        the relaxation model's modulus equals the model's [Hz], > 0; default the first natural
        frequency of the string clamped at the top and free at the bit (the stick-slip
        mode).
    stick_speed : float, optional
        Re-stick threshold of the wall contacts [rad/s] or [m/s], ≥ 0; default the case's
        ``friction.stick_speed`` (torsion) when it has one, else 1 rad/s (torsion) or
        0.01 m/s (axial) (:data:`DEFAULT_STICK_SPEED`).
    wall_friction : bool, optional
        Distributed wall friction on or off; default on when the case has a ``friction``
        section (True without one is an InputError).
    bit_inertia_kg_m2 : float, optional
        Extra inertia at the bit node [kg·m²] or [kg], ≥ 0 (a BHA lumped at the bit); default
        the case's ``bit_rock.bha_inertia`` for a torsional line when it gives one, else 0
        (the BHA's components are cells of the line already).
    material_damping : {'relaxation', 'viscous'}
        How the loss factors enter (above); default ``'relaxation'``.

    Returns
    -------
    TimeLine

    Raises
    ------
    InputError
        A cell length out of range (``cell_length_m``), spring elements (``model``), bad
        numbers in the other arguments.
    """
    if not hasattr(model, "line") or not hasattr(model, "grid"):
        raise InputError(
            "model must be a drillwave StringModel (dw.build_model)", parameter="model"
        )
    line = model.line
    motion = model.motion
    if np.any(line.is_spring):
        names = sorted(
            {
                c.name
                for c in model.grid.components
                if c.first_element < c.last_element
                and np.any(line.is_spring[c.first_element : c.last_element])
            }
        )
        raise InputError(
            "the time-domain line has no form for massless spring elements "
            f"({', '.join(names) or 'shock sub'}); remove them or use the frequency domain",
            parameter="model",
        )
    length = np.asarray(line.length_m, dtype=float)
    edges = np.asarray(line.node_md_m, dtype=float)
    total = float(edges[-1])
    if cell_length_m is None:
        grid_spec = getattr(getattr(model, "case", None), "grid", None)
        cell_length_m = getattr(grid_spec, "element_length", float(np.max(length)))
        cell_length_m = min(float(cell_length_m), total / 2)
    cell = _check_cell_length(cell_length_m, total)
    if material_damping not in ("relaxation", "viscous"):
        raise InputError(
            f"material_damping must be 'relaxation' or 'viscous'; got {material_damping!r}",
            parameter="material_damping",
        )
    freq = _damping_frequency(model, damping_frequency_hz)
    loss = np.broadcast_to(np.asarray(line.loss_factor, dtype=float), length.shape)
    relax = material_damping == "relaxation" and bool(np.any(loss > 0))
    ratio = np.ones(length.size)  # G_U / G per element
    if relax:
        for eta in np.unique(loss):
            ratio[loss == eta] = fit_relaxation(float(eta), reference_hz=freq).unrelaxed_ratio
    nominal_speed = np.asarray(line.wave_speed_m_s, dtype=float)
    speed = nominal_speed * np.sqrt(ratio)
    impedance = np.asarray(line.impedance, dtype=float) * np.sqrt(ratio)
    dt = cell / float(np.max(nominal_speed))  # the cells are √(G_U/G) longer

    runs = _sections(length, impedance, speed)
    travel = np.concatenate([[0.0], np.cumsum(length / speed)])
    node_md = [0.0]
    cell_z: list[float] = []
    cell_element: list[int] = []  # an element of each cell's section
    sections = []
    collapsed = []  # (md, inertia)
    notes = []
    for i0, i1 in runs:
        t0, t1 = travel[i0], travel[i1]
        cells = int(np.rint(t1 / dt) - np.rint(t0 / dt))
        md0, md1 = float(edges[i0]), float(edges[i1])
        sections.append(Section(md0, md1, float(impedance[i0]), cells, float(t1 - t0), cells * dt))
        if cells == 0:
            inertia = float(np.sum(line.inertia_per_length[i0:i1] * length[i0:i1]))
            collapsed.append((0.5 * (md0 + md1), inertia))
            notes.append(
                f"section {md0:.1f}-{md1:.1f} m ({(t1 - t0) * 1e3:.3g} ms of travel) is shorter "
                f"than half a step ({dt * 1e3:.3g} ms): its inertia is lumped at a node and its "
                "compliance dropped"
            )
            continue
        node_md.extend(np.linspace(md0, md1, cells + 1)[1:].tolist())
        cell_z.extend([float(impedance[i0])] * cells)
        cell_element.extend([i0] * cells)
    if len(cell_z) < 2:
        raise InputError(
            f"cell_length_m {cell:.4g} m leaves fewer than 2 cells; use a shorter cell",
            parameter="cell_length_m",
        )
    node_md_arr = np.asarray(node_md)
    node_md_arr[-1] = total

    c_per_length = np.asarray(model.damping_per_length([freq], coulomb=False), dtype=float)[:, 0]
    if material_damping == "viscous":
        c_per_length = (
            c_per_length
            + hysteretic_equivalent_damping_per_length(
                line.inertia_per_length, line.loss_factor, [2.0 * math.pi * freq]
            )[:, 0]
        )
    damping = _lumped(edges, c_per_length, node_md_arr)
    cell_eta = loss[np.asarray(cell_element, dtype=int)]
    times = np.zeros(0)
    strength = None
    fits = []
    if relax:
        for eta in np.unique(cell_eta):
            fit = fit_relaxation(float(eta), reference_hz=freq, time_step_s=dt)
            fits.append(fit)
            times = fit.relaxation_times_s
            if strength is None:
                strength = np.zeros((cell_eta.size, times.size))
            strength[cell_eta == eta] = fit.strengths
            if fit.max_error > WORST_ACCEPTED_ERROR:
                notes.append(
                    f"loss factor {eta:g}: the relaxation mechanisms give it within "
                    f"{fit.max_error:.0%} only over {fit.band_hz[0]:g}-{fit.band_hz[1]:g} Hz"
                )
    static_pl, kinetic_pl, has_wall = _wall_limits(model, wall_friction)
    static = _lumped(edges, static_pl, node_md_arr)
    kinetic = _lumped(edges, kinetic_pl, node_md_arr)

    inertia = np.zeros(node_md_arr.size)
    node_mass = np.asarray(line.node_mass, dtype=float)
    for md, mass in list(zip(edges, node_mass, strict=True)) + collapsed:
        if mass > 0:
            inertia[int(np.argmin(np.abs(node_md_arr - md)))] += mass
    if bit_inertia_kg_m2 is None:
        rock = getattr(getattr(model, "case", None), "bit_rock", None)
        extra = getattr(rock, "bha_inertia", None) if motion == "torsional" else None
        bit_inertia_kg_m2 = 0.0 if extra is None else extra
    inertia[-1] += number_argument(bit_inertia_kg_m2, "bit_inertia_kg_m2", minimum=0)

    if stick_speed is None:
        friction = getattr(getattr(model, "case", None), "friction", None)
        case_value = getattr(friction, "stick_speed", None) if motion == "torsional" else None
        stick = DEFAULT_STICK_SPEED[motion] if case_value is None else float(case_value)
    else:
        stick = number_argument(stick_speed, "stick_speed", minimum=0)

    tension = displacement = None
    if motion == "axial":
        tension, displacement = _static_axial(model, node_md_arr)
    name = getattr(getattr(model, "case", None), "name", "")
    return TimeLine(
        motion=motion,
        time_step_s=dt,
        node_md_m=node_md_arr,
        cell_impedance=np.asarray(cell_z),
        node_inertia=inertia,
        node_damping=damping,
        node_static_friction=static,
        node_kinetic_friction=np.minimum(kinetic, static),
        stick_speed=stick,
        cell_length_m=cell,
        damping_frequency_hz=freq,
        sections=tuple(sections),
        static_tension_n=tension,
        static_displacement_m=displacement,
        warnings=tuple(notes),
        name=str(name),
        material_damping=material_damping if relax else ("viscous" if np.any(loss > 0) else "none"),
        relaxation_times_s=times,
        cell_relaxation_strength=strength,
        relaxation_fits=tuple(fits),
        cell_modulus_ratio=ratio[np.asarray(cell_element, dtype=int)],
    )


# ------------------------------------------------------------------------------------------
# Runs
# ------------------------------------------------------------------------------------------


def _choice(value, allowed, parameter):
    if not isinstance(value, str) or value not in allowed:
        raise InputError(
            f"{parameter} must be one of {', '.join(allowed)}"
            + (" or a BitLaw" if parameter == "bit" else "")
            + f"; got {value!r}",
            parameter=parameter,
        )
    return value


def _setpoint(setpoint_rad_s, count: int) -> np.ndarray:
    arr = np.asarray(setpoint_rad_s, dtype=float) if setpoint_rad_s is not None else None
    if arr is None:
        raise InputError(
            "this top needs setpoint_rad_s (one value per chain step, TimeLine.chain_times)",
            parameter="setpoint_rad_s",
        )
    if arr.ndim == 0:
        arr = np.full(count, float(arr))
    if arr.ndim != 1 or arr.size != count:
        raise InputError(
            f"setpoint_rad_s must be a number or {count} values, one per chain step "
            f"(TimeLine.chain_times(duration_s, chain_dt_s)); got shape {arr.shape}",
            parameter="setpoint_rad_s",
        )
    if not np.all(np.isfinite(arr)):
        raise InputError("setpoint_rad_s must be finite", parameter="setpoint_rad_s")
    return np.ascontiguousarray(arr)


def _chain_arrays(chain):
    needed = (
        "params",
        "state",
        "buffers",
        "inertia_quill_kg_m2",
        "friction_quill_nm",
        "viscous_quill_nm_s",
    )
    missing = [name for name in needed if not hasattr(chain, name)]
    if missing:
        raise InputError(
            f"chain must be a ChainArrays (drillwave.control.chain.pack_chain); it lacks "
            f"{', '.join(missing)}",
            parameter="chain",
        )
    params = np.ascontiguousarray(np.asarray(chain.params, dtype=float))
    state = np.array(chain.state, dtype=float)  # copies: the kernel works in place
    buffers = np.array(chain.buffers, dtype=float, ndmin=2)
    if params.ndim != 1 or state.ndim != 1 or buffers.ndim != 2:
        raise InputError("chain arrays have the wrong shapes", parameter="chain")
    inertia = number_argument(chain.inertia_quill_kg_m2, "chain.inertia_quill_kg_m2", above=0)
    friction = number_argument(chain.friction_quill_nm, "chain.friction_quill_nm", minimum=0)
    viscous = number_argument(chain.viscous_quill_nm_s, "chain.viscous_quill_nm_s", minimum=0)
    return params, state, buffers, inertia, friction, viscous


def run_line(
    line: TimeLine,
    duration_s: float,
    *,
    top: str,
    bit,
    output_rate_hz: float = 200.0,
    probe_positions_m=(),
    chain=None,
    setpoint_rad_s=None,
    chain_dt_s: float | None = None,
    initial_speed: float = 0.0,
    record_energy: bool = False,
) -> LineRun:
    """Run the compiled wave kernel on a time line (Shor 2016 §5.3; Aarsnes & Shor 2018).

    Parameters
    ----------
    line : TimeLine
        The cells (:func:`time_line`).
    duration_s : float
        Run length [s], > 0 (rounded up to whole wave steps).
    top : {'fixed', 'free', 'speed', 'top_drive'}
        The surface end: clamped; free; the top node follows ``setpoint_rad_s`` exactly (the
        controller kind ``speed``); a top-drive mass driven by the control chain (``chain``;
        torsion only), ``J dω/dt = T_motor − T_pipe − T_friction − c ω`` by backward Euler at
        the chain step against the pipe's impedance.
    bit : {'free', 'fixed'} or BitLaw
        The bit end; a :class:`~drillwave.time.bit.BitLaw` (torsion only) is the Stribeck law
        of eq. 5.17 with a stick phase.
    output_rate_hz : float
        Sampling rate of the outputs [Hz], 100 Hz to 100 kHz (samples interpolated linearly
        between wave steps).
    probe_positions_m : sequence of float
        Measured depths to record speed and load at [m] (the nearest node is read).
    chain : ChainArrays, optional
        The packed control chain (``drillwave.control.chain.pack_chain``) for
        ``top='top_drive'``; its state is copied, not changed.
    setpoint_rad_s : float or array_like, optional
        Speed set point [rad/s] (or [m/s] for an axial ``speed`` top): one value per chain
        step, at :meth:`TimeLine.chain_times`, or one number for all. Needed by ``speed`` and
        ``top_drive``.
    chain_dt_s : float, optional
        Chain step [s], ≤ 1 ms, a whole fraction of the wave step; default the longest such.
    initial_speed : float
        Speed of the whole string at t = 0 [rad/s] or [m/s] (untwisted; 0: at rest, every
        wall contact stuck).
    record_energy : bool
        Also record the wave energy (:attr:`LineRun.wave_energy_j`).

    Returns
    -------
    LineRun

    Raises
    ------
    InputError
        Any argument out of range, named by its parameter.
    """
    if not isinstance(line, TimeLine):
        raise InputError("line must be a TimeLine (time_line(model))", parameter="line")
    n_steps = line.wave_steps(duration_s)
    duration = float(duration_s)
    top = _choice(top, TOPS, "top")
    if isinstance(bit, BitLaw):
        if line.motion != "torsional":
            raise InputError(
                "a BitLaw is a torsional bit law; an axial bit is free or fixed", parameter="bit"
            )
        bit_code, law = _kernel.BIT_LAW, bit.kernel_parameters()
    else:
        bit = _choice(bit, BITS, "bit")
        bit_code = _kernel.BIT_FREE if bit == "free" else _kernel.BIT_FIXED
        law = np.array([0.0, 0.0, 0.0, 1.0])
    rate = number_argument(output_rate_hz, "output_rate_hz")
    lo, hi = OUTPUT_RATE_RANGE_HZ
    if not lo <= rate <= hi:
        raise InputError(
            f"output_rate_hz must be from {lo:g} Hz to {hi:g} Hz (got {rate:g})",
            parameter="output_rate_hz",
        )
    if isinstance(record_energy, bool) is False:
        raise InputError("record_energy must be True or False", parameter="record_energy")
    speed0 = number_argument(initial_speed, "initial_speed")
    try:
        probes = np.asarray(probe_positions_m, dtype=float).reshape(-1)
    except (TypeError, ValueError):
        raise InputError(
            "probe_positions_m must be measured depths [m]", parameter="probe_positions_m"
        ) from None
    if not np.all(np.isfinite(probes)):
        raise InputError(
            "probe_positions_m must be finite measured depths", parameter="probe_positions_m"
        )
    md = line.node_md_m
    outside = probes[(probes < md[0] - 1e-9) | (probes > md[-1] + 1e-9)]
    if outside.size:
        raise InputError(
            f"probe_positions_m {outside[0]:.3f} m is outside the string (0 to {md[-1]:.3f} m)",
            parameter="probe_positions_m",
        )
    probe_nodes = np.array([int(np.argmin(np.abs(md - p))) for p in probes], dtype=np.int64)

    substeps = line.substeps(chain_dt_s)
    h = line.time_step_s / substeps
    count = n_steps * substeps + 1
    if top in ("speed", "top_drive"):
        setpoint = _setpoint(setpoint_rad_s, count)
    elif setpoint_rad_s is not None:
        raise InputError(
            f"setpoint_rad_s does not apply to top='{top}'", parameter="setpoint_rad_s"
        )
    else:
        setpoint = np.zeros(1)
    if top == "top_drive":
        if line.motion != "torsional":
            raise InputError("a top drive turns a torsional line", parameter="top")
        if _kernel.CHAIN_IMPORT_ERROR:
            raise InputError(
                f"top='top_drive' needs drillwave.control.chain ({_kernel.CHAIN_IMPORT_ERROR})",
                parameter="top",
            )
        if chain is None:
            raise InputError("top='top_drive' needs chain (pack_chain)", parameter="chain")
        params, state, buffers, q_inertia, q_friction, q_viscous = _chain_arrays(chain)
        packed_dt = getattr(chain, "dt_s", None)
        if packed_dt is not None and abs(float(packed_dt) - h) > 1e-9 * h:
            raise InputError(
                f"chain was packed for a {float(packed_dt) * 1e3:.6g} ms step but the run's chain "
                f"step is {h * 1e3:.6g} ms; pack it with dt_s=line.chain_dt_s(chain_dt_s)",
                parameter="chain_dt_s",
            )
    else:
        if chain is not None:
            raise InputError(f"chain does not apply to top='{top}'", parameter="chain")
        params, state, buffers = np.zeros(1), np.zeros(1), np.zeros((1, 1))
        q_inertia = q_friction = q_viscous = 0.0

    n_out = int(math.floor(duration * rate + 1e-9)) + 1
    n_probes = probe_nodes.size
    out = np.zeros((n_out, _kernel.N_FIXED_CHANNELS + 2 * n_probes))
    n = line.n_cells
    a = np.full(n + 1, 0.5 * speed0)
    b = np.full(n + 1, 0.5 * speed0)
    w = np.full(n + 1, speed0)
    speed_limit, load_limit = _LIMITS[line.motion]
    if line.cell_relaxation_strength is None:
        decay = np.zeros(0)
        strength = np.zeros((n, 0))
    else:
        decay = np.exp(-line.time_step_s / line.relaxation_times_s)
        strength = np.ascontiguousarray(line.cell_relaxation_strength)
    memory = np.zeros(strength.shape)  # untwisted at t = 0: no memory torque
    written, status, a, b = _kernel.run_kernel(
        np.ascontiguousarray(line.cell_impedance),
        np.ascontiguousarray(line.node_inertia),
        np.ascontiguousarray(line.node_damping),
        np.ascontiguousarray(line.node_static_friction),
        np.ascontiguousarray(line.node_kinetic_friction),
        float(line.stick_speed),
        _TOP_CODE[top],
        bit_code,
        np.ascontiguousarray(law, dtype=float),
        float(line.time_step_s),
        int(substeps),
        int(n_steps),
        setpoint,
        params,
        state,
        buffers,
        q_inertia,
        q_friction,
        q_viscous,
        a,
        b,
        w,
        probe_nodes,
        1.0 / rate,
        out,
        bool(record_energy),
        speed_limit,
        load_limit,
        decay,
        strength,
        memory,
    )
    notes = list(line.warnings)
    stable = status == _kernel.STATUS_OK
    if not stable:
        t_bad = written / rate
        notes.append(
            f"the run blew up near t = {t_bad:.3f} s (a non-finite or absurd speed or load); "
            f"the results stop at the last good sample — an unstable controller or set point?"
        )
    out = out[:written]
    ch = _kernel
    p0 = ch.N_FIXED_CHANNELS
    return LineRun(
        motion=line.motion,
        time_s=np.arange(written) / rate,
        top_speed=out[:, ch.CH_TOP_SPEED].copy(),
        bit_speed=out[:, ch.CH_BIT_SPEED].copy(),
        top_load=out[:, ch.CH_TOP_LOAD].copy(),
        motor_load=out[:, ch.CH_MOTOR_LOAD].copy(),
        bit_load=out[:, ch.CH_BIT_LOAD].copy(),
        stuck_nodes=np.rint(out[:, ch.CH_STUCK]).astype(int),
        bit_stuck=out[:, ch.CH_BIT_STUCK] > 0.5,
        probe_md_m=md[probe_nodes].copy(),
        probe_speed=out[:, p0 : p0 + n_probes].T.copy(),
        probe_load=out[:, p0 + n_probes : p0 + 2 * n_probes].T.copy(),
        wave_energy_j=out[:, ch.CH_ENERGY].copy() if record_energy else None,
        stable=stable,
        warnings=tuple(notes),
        time_step_s=float(line.time_step_s),
        chain_dt_s=h,
        output_rate_hz=rate,
        friction_nodes=int(np.count_nonzero(line.node_static_friction > 0)),
        _extra={"final_waves": (a, b)},
    )
