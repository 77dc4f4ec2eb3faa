"""The compiled wave kernel: Riemann invariants on cells of equal travel time (CFL = 1).

Everything here runs inside numba (``@njit(cache=True)``); :func:`run_kernel` advances the
whole run — wave steps, friction junctions, the ends, the top-drive chain at its sub-step,
decimated outputs — without returning to Python. The Python side
(:mod:`drillwave.time.characteristics`) builds the arrays and validates every argument.
Derivation: ``docs/models/time-domain.md``.

State
-----
Per node ``j`` (``0`` at the surface, ``N`` at the bit) the waves that leave it: ``a[j]`` going
down into cell ``j`` and ``b[j]`` going up into cell ``j − 1`` [rad/s] (speed units), and the node
speed ``w[j]``. A cell of impedance ``Z`` carries speed ``ω = a + b`` and torque
``τ = Z (a − b)`` (torque transmitted downward: positive when the upper end leads). Each wave
crosses its cell in exactly one step, so the wave arriving at node ``j`` from above at step
``n + 1`` is ``a[j − 1]`` of step ``n``, and from below ``b[j + 1]``.

Junction
--------
With incoming ``a_in`` (from the cell above, impedance ``Z_u``) and ``b_in`` (from below,
``Z_d``) and continuity of speed, the torque imbalance on the node is
``τ_u − τ_d = D − (Z_u + Z_d) ω`` with the drive ``D = 2 Z_u a_in + 2 Z_d b_in``. A viscous
damper ``c`` adds ``c`` to the junction impedance; a lumped inertia ``J`` integrated by backward
Euler over the step ``h`` adds ``J/h`` and ``(J/h) ω_prev`` to the drive. Friction (static
limit ``F_s``, kinetic ``F_k``) then decides (:func:`junction`, Karnopp's stick band): stuck
(``ω = 0``) while ``|D| ≤ F_s``; slipping against the static limit below ``stick_speed``;
sliding against the kinetic limit above it. Outgoing waves follow from continuity:
``a_out = ω − b_in``, ``b_out = ω − a_in``.
"""

from __future__ import annotations

import hashlib
import math
from pathlib import Path

import numpy as np
from numba import njit

try:  # the top-drive chain (control helper); absent: run_line refuses top='top_drive'
    from drillwave.control import chain as _chain_module

    chain_step = _chain_module.chain_step
    CHAIN_IMPORT_ERROR = ""
except ImportError as _exc:  # pragma: no cover - depends on the control package
    _chain_module = None
    CHAIN_IMPORT_ERROR = str(_exc)

    @njit(cache=True)
    def chain_step(params, state, buffers, setpoint_rad_s, quill_speed_rad_s, pipe_torque_nm, dt_s):
        """Stand-in while :mod:`drillwave.control.chain` is missing (never called: the
        wrapper refuses a top drive then).

        Parameters
        ----------
        params, state, buffers : ndarray
            The chain's arrays (unused).
        setpoint_rad_s, quill_speed_rad_s, pipe_torque_nm, dt_s : float
            Set point [rad/s], quill speed [rad/s], pipe torque [N·m], step [s] (unused).
        """
        return 0.0


TOP_FIXED, TOP_FREE, TOP_SPEED, TOP_DRIVE = 0, 1, 2, 3
"""Kernel codes of the top end: clamped, free, prescribed speed, top-drive mass + chain."""

BIT_FIXED, BIT_FREE, BIT_LAW = 0, 1, 2
"""Kernel codes of the bit end: clamped, free, Stribeck law (``BitLaw``)."""

CH_TOP_SPEED, CH_BIT_SPEED, CH_TOP_LOAD, CH_MOTOR_LOAD, CH_BIT_LOAD = 0, 1, 2, 3, 4
CH_STUCK, CH_BIT_STUCK, CH_ENERGY = 5, 6, 7
N_FIXED_CHANNELS = 8
"""Output columns: top speed, bit speed, pipe load at the top, motor load, bit load, stuck
wall nodes, bit held, wave energy; then the probes' speeds and loads."""

STATUS_OK, STATUS_BLOWN_UP = 0, 1
"""Kernel return codes."""


@njit(cache=True)
def junction(drive, impedance, static_limit, kinetic_limit, mode, stick_speed):
    """Speed of a node with static and kinetic Coulomb friction and a true stick phase.

    Karnopp's stick band: a stuck node (``ω = 0``) holds while ``|D| ≤ F_s``; beyond it the
    node slips against the static limit, ``ω = sign(D)(|D| − F_s)/Z``, as long as that speed
    stays below ``stick_speed``; from there on it slides against the kinetic limit,
    ``ω = sign(D)(|D| − F_k)/Z``, until that speed falls to ``stick_speed`` or below, when it
    slips against the static limit again or sticks (``|D| ≤ F_s``).

    Parameters
    ----------
    drive : float
        ``D``: the torque (force) imbalance on the node at zero speed [N·m] or [N].
    impedance : float
        Effective junction impedance (cells + damper + inertia/step) [N·m·s/rad] or [N·s/m].
    static_limit, kinetic_limit : float
        Static and kinetic friction limits [N·m] or [N], ``0 ≤ F_k ≤ F_s``.
    mode : int
        The node's state at the previous step: 0 stuck, 1 slipping in the stick band,
        2 sliding.
    stick_speed : float
        Width of the stick band [rad/s] or [m/s], ≥ 0.

    Returns
    -------
    speed : float
        Node speed [rad/s] or [m/s].
    mode : int
        The state now (0, 1 or 2).
    """
    x = abs(drive)
    if mode == 0 and x <= static_limit:
        return 0.0, 0
    kinetic = (x - kinetic_limit) / impedance if x > kinetic_limit else 0.0
    band = (x - static_limit) / impedance
    if kinetic > stick_speed and (mode == 2 or band >= stick_speed):
        return (kinetic if drive > 0.0 else -kinetic), 2
    if x > static_limit:
        return (band if drive > 0.0 else -band), 1
    return 0.0, 0


@njit(cache=True)
def bit_law_speed(drive, impedance, a, b, c, cutoff, wall_static, wall_kinetic, mode):
    """Speed of the bit node under the Stribeck law of Shor (2016) eq. 5.17 with a stick phase.

    The same stick band as :func:`junction`, with the law's value at the cutoff as the static
    limit: stuck (``ω = 0``) while ``|D| ≤ law(cutoff) + F_s``; beyond it the bit slips against
    that static value, ``|ω| = (|D| − law(cutoff) − F_s)/Z``, while that stays below the
    cutoff; above the cutoff it turns against ``sign(ω)(a/|ω| + b|ω| + c) + F_k``: the larger
    root of ``Z ω + a/ω + b ω + c + F_k = |D|``, for as long as a root at or above the cutoff
    exists (then it drops back into the band or sticks).

    Parameters
    ----------
    drive : float
        ``D`` [N·m] (see :func:`junction`).
    impedance : float
        Effective junction impedance [N·m·s/rad].
    a, b, c : float
        Law coefficients, WOB scale applied [N·m·rad/s], [N·m·s/rad], [N·m].
    cutoff : float
        Cutoff speed [rad/s], > 0.
    wall_static, wall_kinetic : float
        Wall friction limits of the bit node [N·m].
    mode : int
        Previous state: 0 stuck, 1 slipping in the band below the cutoff, 2 turning above it.

    Returns
    -------
    speed : float
        Bit speed [rad/s].
    mode : int
        New state (0, 1 or 2).
    """
    x = abs(drive)
    static = a / cutoff + b * cutoff + c + wall_static
    if mode == 0 and x <= static:
        return 0.0, 0
    band = (x - static) / impedance
    p = x - c - wall_kinetic
    q = impedance + b
    disc = p * p - 4.0 * a * q
    root = -1.0
    if p > 0.0 and disc >= 0.0:
        root = (p + math.sqrt(disc)) / (2.0 * q)
    if root >= cutoff and (mode == 2 or band >= cutoff):
        w, new = root, 2
    elif band >= cutoff:  # round-off at the band's edge
        w, new = band, 2
    elif x > static:
        w, new = band, 1
    else:
        w, new = 0.0, 0
    return (w if drive > 0.0 else -w), new


@njit(cache=True, nogil=True)
def relax(memory, gain, decay, cell_impedance, a, b, inv_z, xi, push):
    """Advance every cell's memory torques one step (the material damping).

    ``ξ_k ← e^{−dt/T_k} ξ_k + r_k (1 − e^{−dt/T_k}) τ_c`` with ``τ_c = Z (a_j − b_{j+1})`` the
    cell's elastic torque at the half step (:mod:`drillwave.time.relaxation`); then each
    node's speed share ``(Σξ_below − Σξ_above) / Z_eff``. Three mechanisms (the default) run
    unrolled.

    Parameters
    ----------
    memory : float64[:, :], shape (N, K)
        Memory torques [N·m] or [N] (updated in place).
    gain : float64[:, :], shape (N, K)
        ``r_k (1 − e^{−dt/T_k})`` [-].
    decay : float64[:], shape (K,)
        ``e^{−dt/T_k}`` [-].
    cell_impedance : float64[:], shape (N,)
        [N·m·s/rad] or [N·s/m].
    a, b : float64[:], shape (N+1,)
        The waves of the last step [rad/s] or [m/s].
    inv_z : float64[:], shape (N+1,)
        ``1 / Z_eff`` of each node.
    xi : float64[:], shape (N,)
        Out: ``Σ_k ξ_k`` of each cell.
    push : float64[:], shape (N+1,)
        Out: the memory torques' share of each node's speed below the top [rad/s] or [m/s].
    """
    n = cell_impedance.size
    k = decay.size
    above = 0.0
    if k == 3:
        d0, d1, d2 = decay[0], decay[1], decay[2]
        for j in range(n):
            tc = cell_impedance[j] * (a[j] - b[j + 1])
            v0 = d0 * memory[j, 0] + gain[j, 0] * tc
            v1 = d1 * memory[j, 1] + gain[j, 1] * tc
            v2 = d2 * memory[j, 2] + gain[j, 2] * tc
            memory[j, 0] = v0
            memory[j, 1] = v1
            memory[j, 2] = v2
            total = v0 + v1 + v2
            xi[j] = total
            push[j] = inv_z[j] * (total - above)
            above = total
    else:
        for j in range(n):
            tc = cell_impedance[j] * (a[j] - b[j + 1])
            total = 0.0
            for m in range(k):
                value = decay[m] * memory[j, m] + gain[j, m] * tc
                memory[j, m] = value
                total += value
            xi[j] = total
            push[j] = inv_z[j] * (total - above)
            above = total


@njit(cache=True, nogil=True)
def run_kernel(
    cell_impedance,
    node_inertia,
    node_damping,
    static_limit,
    kinetic_limit,
    stick_speed,
    top_kind,
    bit_kind,
    law,
    dt,
    substeps,
    n_steps,
    setpoint,
    chain_params,
    chain_state,
    chain_buffers,
    quill_inertia,
    quill_friction,
    quill_viscous,
    a,
    b,
    w,
    probe_nodes,
    output_dt,
    out,
    record_energy,
    speed_limit,
    load_limit,
    relaxation_decay,
    relaxation_strength,
    memory,
):
    """Advance the line ``n_steps`` wave steps and write decimated outputs.

    Parameters
    ----------
    cell_impedance : float64[:], shape (N,)
        Impedance of each cell [N·m·s/rad] or [N·s/m].
    node_inertia : float64[:], shape (N+1,)
        Lumped inertia at each node [kg·m²] or [kg] (backward Euler; 0 for a massless node).
    node_damping : float64[:], shape (N+1,)
        Viscous damper to ground at each node [N·m·s/rad] or [N·s/m].
    static_limit, kinetic_limit : float64[:], shape (N+1,)
        Wall friction limits per node [N·m] or [N].
    stick_speed : float
        Wall re-stick threshold [rad/s] or [m/s].
    top_kind, bit_kind : int
        :data:`TOP_FIXED` ... :data:`TOP_DRIVE`; :data:`BIT_FIXED`, :data:`BIT_FREE`,
        :data:`BIT_LAW`.
    law : float64[:], shape (4,)
        ``a, b, c, cutoff`` of the bit law (WOB scale applied).
    dt : float
        Wave step [s].
    substeps : int
        Chain sub-steps per wave step (chain step ``dt / substeps``).
    n_steps : int
        Wave steps to run.
    setpoint : float64[:], shape (n_steps·substeps + 1,)
        Speed set point at the chain steps [rad/s] (prescribed speed or the chain's input).
    chain_params, chain_state : float64[:]
        The chain's parameters and state (:func:`chain_step`; state updated in place).
    chain_buffers : float64[:, :]
        The chain's delay lines (updated in place).
    quill_inertia, quill_friction, quill_viscous : float
        Top-drive inertia [kg·m²], Coulomb friction [N·m], viscous friction [N·m·s/rad], quill
        side.
    a, b, w : float64[:], shape (N+1,)
        Initial outgoing waves and node speeds (a string at rest or in rigid rotation:
        ``a = b = w/2``); updated in place to the final waves (``w``: the final speeds of
        the ends and of the nodes with friction or inertia).
    probe_nodes : int64[:]
        Nodes whose speed and load are written.
    output_dt : float
        Output interval [s].
    out : float64[:, :], shape (n_out, 8 + 2·n_probes)
        Output samples at ``k · output_dt`` (linear interpolation between wave steps; the
        stuck counts from the nearer step).
    record_energy : bool
        Write the wave + lumped kinetic energy [J] into column :data:`CH_ENERGY`.
    speed_limit, load_limit : float
        Speeds and loads beyond these mean a blown-up run [rad/s or m/s], [N·m or N].
    relaxation_decay : float64[:], shape (K,)
        ``exp(−dt/T_k)`` of each relaxation mechanism of the material damping
        (:mod:`drillwave.time.relaxation`; K = 0: none).
    relaxation_strength : float64[:, :], shape (N, K)
        ``r_k`` of each cell and mechanism [-].
    memory : float64[:, :], shape (N, K)
        The memory torques ``ξ_k`` of each cell and mechanism [N·m] or [N] (updated in
        place).

    Returns
    -------
    written : int
        Output rows written.
    status : int
        :data:`STATUS_OK`, or :data:`STATUS_BLOWN_UP` (the run stopped at the first
        non-finite or absurd value; rows after ``written`` are not valid).
    a, b : float64[:], shape (N+1,)
        The outgoing waves at the last step.
    """
    n = cell_impedance.size
    n_nodes = n + 1
    h = dt / substeps
    n_probes = probe_nodes.size
    n_out = out.shape[0]
    n_ch = out.shape[1]

    zu2 = np.zeros(n_nodes)  # 2 Z of the cell above
    zd2 = np.zeros(n_nodes)  # 2 Z of the cell below
    ku = np.zeros(n_nodes)  # 2 Z_u / Z_eff: a massless linear node's speed is ku a + kd b
    kd = np.zeros(n_nodes)
    inv_z = np.zeros(n_nodes)
    z_eff = np.zeros(n_nodes)
    j_dt = np.zeros(n_nodes)
    n_special = 0
    for j in range(n_nodes):
        zu = cell_impedance[j - 1] if j > 0 else 0.0
        zd = cell_impedance[j] if j < n else 0.0
        zu2[j] = 2.0 * zu
        zd2[j] = 2.0 * zd
        j_dt[j] = node_inertia[j] / dt
        z_eff[j] = zu + zd + node_damping[j] + j_dt[j]
        inv_z[j] = 1.0 / z_eff[j] if z_eff[j] > 0.0 else 0.0
        ku[j] = zu2[j] * inv_z[j]
        kd[j] = zd2[j] * inv_z[j]
        if 0 < j < n and (static_limit[j] > 0.0 or node_inertia[j] > 0.0):
            n_special += 1
    # interior nodes with friction or inertia: solved after the linear sweep
    special = np.zeros(n_special, dtype=np.int64)
    k = 0
    for j in range(1, n):
        if static_limit[j] > 0.0 or node_inertia[j] > 0.0:
            special[k] = j
            k += 1
    w_special = np.zeros(n_special)
    for k in range(n_special):
        w_special[k] = w[special[k]]
    in_a = np.zeros(n_special)  # waves arriving at the special nodes this step
    in_b = np.zeros(n_special)
    probe_in_b = np.zeros(n_probes)  # wave arriving from below at each probe this step
    for p in range(n_probes):
        j = probe_nodes[p]
        probe_in_b[p] = w[j] - a[j] if j < n else 0.0
    rest = True
    for j in range(n_nodes):
        if w[j] != 0.0:
            rest = False
    start_mode = 0 if rest else 1
    mode = np.zeros(n_nodes, dtype=np.int64)
    for j in range(n_nodes):
        if not rest and abs(w[j]) > stick_speed:
            mode[j] = 2
        else:
            mode[j] = start_mode

    # material damping: memory torques of each cell (generalized Maxwell body)
    n_mech = relaxation_decay.size
    gain = np.zeros((n, n_mech))  # r_k (1 − e^{−dt/T_k})
    has_memory = False
    for j in range(n):
        for m in range(n_mech):
            gain[j, m] = relaxation_strength[j, m] * (1.0 - relaxation_decay[m])
            if relaxation_strength[j, m] > 0.0:
                has_memory = True
    xi = np.zeros(n)  # Σ_k ξ_k of each cell: its torque is the waves' less this
    for j in range(n):
        for m in range(n_mech):
            xi[j] += memory[j, m]
    push = np.zeros(n_nodes)  # the memory torques' share of a linear node's speed

    # ends
    z_top = cell_impedance[0]
    z_bot = cell_impedance[n - 1]
    w0 = w[0]
    wn = w[n]
    b_top_prev = w0 - a[0]  # wave arriving at the top at t_0
    a_bit_prev = wn - b[n]  # wave arriving at the bit at t_0
    quill_h = quill_inertia / h
    quill_mode = start_mode if w0 == 0.0 or rest else 2
    top_mass_h = node_inertia[0] / h
    bit_mass_h = node_inertia[n] / h
    top_mode = mode[0]
    cutoff = law[3]
    if rest:
        bit_mode = 0
    elif bit_kind == BIT_LAW:
        bit_mode = 2 if abs(wn) >= cutoff else 1
    else:
        bit_mode = mode[n]
    motor = 0.0
    bit_load = 0.0
    if top_kind == TOP_FIXED:
        motor = z_top * (2.0 * a[0] - w0)
    count = 0
    for k in range(n_special):
        if static_limit[special[k]] > 0.0 and mode[special[k]] == 0:
            count += 1
    if static_limit[0] > 0.0 and top_kind == TOP_FREE and top_mode == 0:
        count += 1
    if static_limit[n] > 0.0 and bit_kind != BIT_FIXED and bit_mode == 0:
        count += 1

    prev = np.zeros(n_ch)
    cur = np.zeros(n_ch)
    status = STATUS_OK
    written = 0

    for step in range(n_steps + 1):
        if step > 0:
            # ------ memory torques from the waves of the last step (they meet mid-cell) ------
            if has_memory:
                relax(memory, gain, relaxation_decay, cell_impedance, a, b, inv_z, xi, push)
            # ---------------- top node (incoming b[1]) ----------------
            b_in0 = b[1]
            xi0 = xi[0]
            w0_old = w0
            if top_kind == TOP_FIXED:
                w0 = 0.0
            elif top_kind == TOP_SPEED:
                w0 = setpoint[step * substeps]
            elif top_kind == TOP_FREE:
                d = zd2[0] * b_in0 + j_dt[0] * w0_old + xi0
                w0, top_mode = junction(
                    d, z_eff[0], static_limit[0], kinetic_limit[0], top_mode, stick_speed
                )
            else:  # top drive: quill mass + node 0, chain at the sub-step
                zq = quill_h + top_mass_h + z_top + node_damping[0] + quill_viscous
                fs_q = quill_friction + static_limit[0]
                fk_q = quill_friction + kinetic_limit[0]
                for k in range(1, substeps + 1):
                    b_k0 = b_top_prev + (b_in0 - b_top_prev) * ((k - 1) / substeps)
                    pipe = z_top * (w0 - 2.0 * b_k0) - xi0
                    motor = chain_step(
                        chain_params,
                        chain_state,
                        chain_buffers,
                        setpoint[(step - 1) * substeps + k - 1],
                        w0,
                        pipe,
                        h,
                    )
                    b_k = b_top_prev + (b_in0 - b_top_prev) * (k / substeps)
                    d = (quill_h + top_mass_h) * w0 + motor + 2.0 * z_top * b_k + xi0
                    w0, quill_mode = junction(d, zq, fs_q, fk_q, quill_mode, 0.0)
                top_mode = quill_mode
            b_top_prev = b_in0

            # ---------------- interior nodes, in place ----------------
            for k in range(n_special):
                in_a[k] = a[special[k] - 1]
                in_b[k] = b[special[k] + 1]
            for p in range(n_probes):
                if probe_nodes[p] < n:
                    probe_in_b[p] = b[probe_nodes[p] + 1]
            a_prev = a[0]  # the wave node 1 receives (sent by the top last step)
            a[0] = w0 - b_in0
            if has_memory:  # the same, pushed by the cells' memory torques
                for j in range(1, n):
                    ain = a_prev
                    bin_ = b[j + 1]
                    a_prev = a[j]
                    wj = ku[j] * ain + kd[j] * bin_ + push[j]
                    a[j] = wj - bin_
                    b[j] = wj - ain
            else:
                for j in range(1, n):  # massless linear junctions
                    ain = a_prev
                    bin_ = b[j + 1]
                    a_prev = a[j]
                    wj = ku[j] * ain + kd[j] * bin_
                    a[j] = wj - bin_
                    b[j] = wj - ain
            a_inn = a_prev  # arrives at the bit
            count = 0
            for k in range(n_special):  # friction and inertia: redo these nodes
                j = special[k]
                ain = in_a[k]
                bin_ = in_b[k]
                d = zu2[j] * ain + zd2[j] * bin_ + j_dt[j] * w_special[k] + xi[j] - xi[j - 1]
                if static_limit[j] > 0.0:
                    wj, mj = junction(
                        d, z_eff[j], static_limit[j], kinetic_limit[j], mode[j], stick_speed
                    )
                    mode[j] = mj
                    if mj == 0:
                        count += 1
                else:
                    wj = d * inv_z[j]
                w_special[k] = wj
                a[j] = wj - bin_
                b[j] = wj - ain

            # ---------------- bit node ----------------
            if bit_kind == BIT_FIXED:
                wn = 0.0
                bit_load = zu2[n] * a_inn - xi[n - 1]
                bit_mode = 0
            else:
                zb = z_bot + node_damping[n]
                subs = substeps if bit_mass_h > 0.0 else 1
                mass_h = bit_mass_h * substeps / subs
                for k in range(1, subs + 1):
                    a_k = a_bit_prev + (a_inn - a_bit_prev) * (k / subs)
                    d = mass_h * wn + 2.0 * z_bot * a_k - xi[n - 1]
                    zk = zb + mass_h
                    if bit_kind == BIT_LAW:
                        wn, bit_mode = bit_law_speed(
                            d,
                            zk,
                            law[0],
                            law[1],
                            law[2],
                            cutoff,
                            static_limit[n],
                            kinetic_limit[n],
                            bit_mode,
                        )
                    else:
                        wn, bit_mode = junction(
                            d, zk, static_limit[n], kinetic_limit[n], bit_mode, stick_speed
                        )
                    bit_load = d - zk * wn
            a_bit_prev = a_inn
            b[n] = wn - a_inn

            if top_kind == TOP_SPEED or top_kind == TOP_FIXED:
                motor = z_top * (2.0 * a[0] - w0) - xi0 + node_damping[0] * w0
                motor += node_inertia[0] * (w0 - w0_old) / dt
                if w0 > 0.0:
                    motor += kinetic_limit[0]
                elif w0 < 0.0:
                    motor -= kinetic_limit[0]
            if static_limit[0] > 0.0 and top_kind == TOP_FREE and top_mode == 0:
                count += 1
            if static_limit[n] > 0.0 and bit_kind != BIT_FIXED and bit_mode == 0:
                count += 1

        # ---------------- outputs at t = step·dt ----------------
        cur[CH_TOP_SPEED] = w0
        cur[CH_BIT_SPEED] = wn
        cur[CH_TOP_LOAD] = z_top * (2.0 * a[0] - w0) - xi[0]
        cur[CH_MOTOR_LOAD] = motor
        cur[CH_BIT_LOAD] = bit_load
        cur[CH_STUCK] = count
        cur[CH_BIT_STUCK] = 1.0 if bit_mode == 0 else 0.0
        for p in range(n_probes):
            j = probe_nodes[p]
            if j == 0:
                wp = w0
            elif j == n:
                wp = wn
            else:
                wp = a[j] + probe_in_b[p]  # sent down plus what arrived from below
            cur[N_FIXED_CHANNELS + p] = wp
            if j < n:
                load = cell_impedance[j] * (2.0 * a[j] - wp) - xi[j]
            else:
                load = z_bot * (wp - 2.0 * b[j]) - xi[n - 1]
            cur[N_FIXED_CHANNELS + n_probes + p] = load

        # blown up?
        bad = False
        for c in range(CH_STUCK):
            v = cur[c]
            if not (v == v) or abs(v) > (speed_limit if c < CH_TOP_LOAD else load_limit):
                bad = True
        if bad:
            status = STATUS_BLOWN_UP
            break

        t_new = step * dt
        if step == 0 or written < n_out:
            energy = 0.0
            due = written < n_out and written * output_dt <= t_new + 1e-9 * dt
            if record_energy and due:
                for j in range(n):
                    energy += cell_impedance[j] * (a[j] * a[j] + b[j + 1] * b[j + 1])
                    if has_memory:  # the Maxwell springs: (Σ ξ²/(2r) − ξ τ_c) / Z
                        tc = cell_impedance[j] * (a[j] - b[j + 1])
                        extra = -xi[j] * tc
                        for m in range(n_mech):
                            r = relaxation_strength[j, m]
                            if r > 0.0:
                                extra += 0.5 * memory[j, m] * memory[j, m] / r
                        energy += extra / cell_impedance[j]
                energy *= dt
                for k in range(n_special):
                    energy += 0.5 * node_inertia[special[k]] * w_special[k] ** 2
                energy += 0.5 * node_inertia[0] * w0 * w0 + 0.5 * node_inertia[n] * wn * wn
                if top_kind == TOP_DRIVE:
                    energy += 0.5 * quill_inertia * w0 * w0
            cur[CH_ENERGY] = energy
            while written < n_out and written * output_dt <= t_new + 1e-9 * dt:
                if step == 0:
                    frac = 1.0
                else:
                    frac = (written * output_dt - (t_new - dt)) / dt
                    if frac < 0.0:
                        frac = 0.0
                    elif frac > 1.0:
                        frac = 1.0
                for c in range(n_ch):
                    if c == CH_STUCK or c == CH_BIT_STUCK:
                        out[written, c] = cur[c] if frac >= 0.5 else prev[c]
                    elif c == CH_ENERGY:
                        out[written, c] = cur[c]
                    else:
                        out[written, c] = prev[c] + frac * (cur[c] - prev[c])
                written += 1
        for c in range(n_ch):
            prev[c] = cur[c]

    # final speeds of the ends and of the special nodes (the waves hold the rest)
    w[0] = w0
    w[n] = wn
    for k in range(n_special):
        w[special[k]] = w_special[k]
    return written, status, a, b


def _control_fingerprint() -> str:
    """Hash of the control package's sources (or 'missing'): the compiled kernel calls
    :func:`chain_step`, and numba's cache does not notice when a called function changes."""
    if _chain_module is None:
        return "missing"
    digest = hashlib.sha256()
    for path in sorted(Path(_chain_module.__file__).parent.glob("*.py")):
        digest.update(path.name.encode())
        digest.update(path.read_bytes())
    return digest.hexdigest()


def _refresh_cache() -> None:
    """Drop the cached compiled kernel when the control sources changed since it was built."""
    cache = getattr(run_kernel, "_cache", None)
    path = getattr(cache, "_cache_path", None)
    if cache is None or path is None:  # pragma: no cover - numba internals moved
        return
    stamp = Path(path) / "kernel.run_kernel.control-fingerprint"
    fingerprint = _control_fingerprint()
    try:
        old = stamp.read_text() if stamp.exists() else ""
        if old != fingerprint:
            cache.flush()
            stamp.write_text(fingerprint)
    except OSError:  # pragma: no cover - read-only cache location
        pass


_refresh_cache()
