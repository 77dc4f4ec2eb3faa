"""The whole top-drive chain in one compiled step (Shor 2016 Fig. 5.2, 5.7, 5.14).

::

    set point ω_sp ───────────────────────────┐
                                              ▼
    quill speed ω ─ encoder LP ─ sensor delay ─ speed LP ─(−)─► Σ ─ e ─► C(s) ─┐
                                                                ▲ (−)          │
    pipe torque T ─ sensor delay ─ HP ─ LP ─ × fraction·z0 ─────┘              │
        (impedance matching only; z_torque estimates T from the motor torque)  │
                                                                               ▼
    motor torque ◄─ limiter ◄─ VFD delay ◄─ VFD LP ◄─ controller delay ◄── torque command

:func:`pack_chain` turns the validated case sections into flat arrays; :func:`chain_step`
advances the chain by one step inside the time-domain kernel's compiled loop. Everything is
at the quill (a ``top_drive.gear_ratio`` n ≠ 1 is applied at packing: the quill sees the
motor inertia times n² and the torque limit times n; gains, speeds and torques are the
quill's). The blocks and their discretisation (FOH-exact filters, interpolated delays,
clamping anti-windup) are those of :mod:`drillwave.control.blocks`.

The controller kinds (``controllers:`` entries of a case):

- ``pi``: C(s) = kp + ki/s + kd s on the speed error (stiff and tuned PIs of §5.6.1–5.6.2);
- ``pi2``: C(s) of eq. 5.23;
- ``impedance_matching``: the PI on the set point lowered by fraction·z0·HP·LP·T_pipe
  (Fig. 5.14; z0 = 1/(J_p√(ρG)) the top pipe's mobility); the measured torque passes the
  sensor delay; with ``low_pass_order: 2`` LP is two first-order stages of ``low_pass`` in
  series (the second at ``P_TLP2``/``S_TLP2_*``; with order 1 it passes everything);
- ``soft_speed``: NORCE Simulator4nDOF's tuned PI, kp = kp_factor·Z, ki = (2π f)²·I_TD(1 − c),
  plus c·I_TD times the measured acceleration;
- ``z_torque``: impedance matching on the torque estimated as LP(T_motor) − I·LP(dω/dt)
  (Simulator4nDOF's ZTorque): the previous step's motor torque passes the same sensor path
  as the speed (encoder low pass, sensor delay, speed low pass), so that it lines up with the
  measured acceleration; without that alignment the estimate's motor-torque loop (gain
  kp·fraction·z0 = 12.5 with the preset's gains) chatters at the torque limit behind Table
  5.2's 6 ms of sensor lag.

Params layout (``ChainArrays.params``, float64): see the ``P_*`` indices below; state layout:
the ``S_*`` indices; buffer rows: ``R_*``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from drillwave.control.blocks import (
    HighPass,
    delay_step,
    delay_steps,
    first_order_coefficients,
    first_order_step,
    pi2_step,
    pid_step,
)
from drillwave.errors import InputError, number_argument

# Controller kinds in the compiled step
KIND_PI = 1
KIND_PI2 = 2
KIND_MATCHING = 3
KIND_SOFT_SPEED = 4
KIND_Z_TORQUE = 5
KIND_CODES = {
    "pi": KIND_PI,
    "pi2": KIND_PI2,
    "impedance_matching": KIND_MATCHING,
    "soft_speed": KIND_SOFT_SPEED,
    "z_torque": KIND_Z_TORQUE,
}
"""Controller kind → the code in ``params[P_KIND]``."""

# --- params indices -------------------------------------------------------------------------
P_DT = 0  # chain step [s]
P_KIND = 1  # controller kind code
P_ENC = 2  # encoder low pass a, b0, b1 (3 values)
P_SPD = 5  # additional speed low pass a, b0, b1
P_VFD = 8  # VFD low pass a, b0, b1
P_HP = 11  # torque high pass: its complementary low pass a, b0, b1
P_TLP = 14  # torque low pass a, b0, b1
P_ZENC = 17  # z_torque extra speed low pass a, b0, b1
P_ACC = 20  # z_torque acceleration low pass a, b0, b1
P_TQF = 23  # z_torque motor-torque low pass a, b0, b1
P_KP = 26  # kp [N·m·s/rad] (pi2: k0)
P_KI = 27  # ki [N·m/rad] (pi2: k1)
P_KD = 28  # kd [N·m·s²/rad] (pi2: k2 [N·m/(rad·s)])
P_MATCH = 29  # set-point gain on the filtered torque: fraction·z0 [rad/(N·m·s)]
P_ACCEL_TORQUE = 30  # soft_speed: c·I_TD; z_torque: correction·I_TD [kg·m²]
P_LIMIT = 31  # torque limit at the quill [N·m] (inf: none)
P_DELAY = 32  # per delay row: whole steps, fraction (2 values per row)
N_ROWS = 5
P_TLP2 = P_DELAY + 2 * N_ROWS  # second torque low pass a, b0, b1 (low_pass_order 2; else none)
N_PARAMS = P_TLP2 + 3

# --- buffer rows ----------------------------------------------------------------------------
R_SENSOR_SPEED = 0
R_SENSOR_TORQUE = 1
R_CONTROLLER = 2
R_VFD = 3
R_SENSOR_MOTOR = 4  # z_torque: the motor torque through the speed's sensor path

# --- state indices --------------------------------------------------------------------------
S_ENC_Y, S_ENC_U = 0, 1
S_SPD_Y, S_SPD_U = 2, 3
S_VFD_Y, S_VFD_U = 4, 5
S_HP_Y, S_HP_U = 6, 7  # the high pass's complementary low pass
S_TLP_Y, S_TLP_U = 8, 9
S_ZENC_Y, S_ZENC_U = 10, 11
S_ACC_Y, S_ACC_U = 12, 13
S_TQF_Y, S_TQF_U = 14, 15
S_X1 = 16  # ∫e [rad]
S_X2 = 17  # ∫∫e (pi2) [rad·s]
S_E_PREV = 18  # previous speed error [rad/s]
S_W_PREV = 19  # previous measured speed [rad/s]
S_T_OUT = 20  # previous output torque [N·m]
S_POSITION = 21  # ring-buffer position
S_STEPS = 22  # steps taken
S_MENC_Y, S_MENC_U = 23, 24  # z_torque: motor torque through the encoder low pass
S_MSPD_Y, S_MSPD_U = 25, 26  # ... and the additional speed low pass
S_TLP2_Y, S_TLP2_U = 27, 28  # impedance_matching: the second torque low pass (order 2)
N_STATE = 29


@dataclass(frozen=True)
class ChainArrays:
    """A packed chain, ready for :func:`chain_step`.

    ``state`` and ``buffers`` are changed in place by the steps: use :meth:`fresh` for a new
    run from rest.

    Parameters
    ----------
    params : ndarray of float64
        Coefficients (layout: the ``P_*`` indices of this module).
    state : ndarray of float64
        Filter and integrator states (``S_*``); zeros: at rest.
    buffers : ndarray of float64, shape (5, width)
        Ring buffers of the delays (rows ``R_*``); zeros: at rest.
    inertia_quill_kg_m2 : float
        Top-drive inertia at the quill (motor inertia × gear_ratio²) [kg·m²].
    friction_quill_nm : float
        Coulomb friction torque of the top drive at the quill [N·m].
    viscous_quill_nm_s : float
        Viscous friction of the top drive at the quill [N·m·s/rad].
    dt_s : float
        The chain step the arrays are packed for [s].
    kind : str
        The controller kind.
    torque_limit_quill_nm : float
        Torque limit at the quill [N·m] (inf: none).
    loop_delay_s : float
        Sum of the pure delays in the loop (sensor, controller, VFD) [s].
    """

    params: np.ndarray
    state: np.ndarray
    buffers: np.ndarray
    inertia_quill_kg_m2: float
    friction_quill_nm: float
    viscous_quill_nm_s: float
    dt_s: float
    kind: str
    torque_limit_quill_nm: float
    loop_delay_s: float

    def fresh(self) -> ChainArrays:
        """A copy at rest (zero state and buffers), sharing nothing mutable with this one."""
        return ChainArrays(
            params=self.params.copy(),
            state=np.zeros_like(self.state),
            buffers=np.zeros_like(self.buffers),
            inertia_quill_kg_m2=self.inertia_quill_kg_m2,
            friction_quill_nm=self.friction_quill_nm,
            viscous_quill_nm_s=self.viscous_quill_nm_s,
            dt_s=self.dt_s,
            kind=self.kind,
            torque_limit_quill_nm=self.torque_limit_quill_nm,
            loop_delay_s=self.loop_delay_s,
        )


def _lowpass_tau(time_constant_s: float, dt_s: float) -> tuple[float, float, float]:
    cutoff = math.inf if time_constant_s == 0 else 1.0 / time_constant_s
    return first_order_coefficients(cutoff, dt_s)


def controller_gains(controller, top_drive, pipe_mobility_rad_per_nm_s: float) -> dict:
    """The gains a controller spec stands for, at the quill (presets resolved).

    Parameters
    ----------
    controller : drillwave.case controller spec
        A ``controllers:`` entry (not ``speed``).
    top_drive : drillwave.case.TopDrive
        The top drive (its quill-side inertia for the presets).
    pipe_mobility_rad_per_nm_s : float
        z0 = 1/(J_p√(ρG)) of the top pipe [rad/(N·m·s)].

    Returns
    -------
    dict
        ``kp``, ``ki``, ``kd`` (pi2: ``k0``, ``k1``, ``k2``), ``match`` (fraction·z0, 0 if
        none), ``acceleration_torque`` (the inertia on the measured acceleration [kg·m²]).
    """
    z0 = pipe_mobility_rad_per_nm_s
    impedance = 1.0 / z0
    inertia = top_drive.quill_inertia_kg_m2
    kind = controller.kind
    out = {"kp": 0.0, "ki": 0.0, "kd": 0.0, "match": 0.0, "acceleration_torque": 0.0}
    if kind == "pi":
        out.update(kp=controller.kp, ki=controller.ki, kd=controller.kd)
    elif kind == "pi2":
        c = controller
        out.update(
            kp=c.cf * c.a1 * c.b1, ki=c.cf * (c.a1 * c.b2 + c.a2 * c.b1), kd=c.cf * c.a2 * c.b2
        )
    elif kind == "impedance_matching":
        out.update(kp=controller.kp, ki=controller.ki, match=controller.fraction * z0)
    elif kind == "soft_speed":
        share = controller.inertia_compensation
        omega = 2.0 * math.pi * controller.frequency
        out.update(
            kp=controller.kp_factor * impedance,
            ki=omega**2 * inertia * (1.0 - share),
            acceleration_torque=share * inertia,
        )
    elif kind == "z_torque":
        out.update(
            kp=controller.kp_factor * impedance,
            ki=controller.ki_factor * inertia,
            match=controller.fraction * z0,
            acceleration_torque=controller.inertia_correction * inertia,
        )
    else:
        raise InputError(
            f"a '{kind}' controller has no chain (kinds with one: {', '.join(KIND_CODES)})",
            parameter="controller",
        )
    return out


def pack_chain(
    top_drive, controller, dt_s: float, pipe_mobility_rad_per_nm_s: float
) -> ChainArrays:
    """Pack a top drive and a controller into the arrays of :func:`chain_step`.

    Parameters
    ----------
    top_drive : drillwave.case.TopDrive
        The case's ``top_drive`` section.
    controller : drillwave.case controller spec
        One ``controllers:`` entry of a kind with a chain (not ``speed``: the top then follows
        the set point and needs no chain).
    dt_s : float
        The chain step [s] (every call of :func:`chain_step` must use it).
    pipe_mobility_rad_per_nm_s : float
        z0 = 1/(J_p√(ρG)) of the pipe at the top [rad/(N·m·s)] (the presets' Z is 1/z0).

    Returns
    -------
    ChainArrays

    Raises
    ------
    InputError
        For a ``speed`` controller (``parameter="controller"``), a missing top drive
        (``top_drive``), a step or mobility that is not a positive finite number.
    """
    kind = getattr(controller, "kind", None)
    if kind not in KIND_CODES:
        raise InputError(
            f"a '{kind}' controller has no top-drive chain (the top follows the set point); "
            f"kinds with a chain: {', '.join(KIND_CODES)}",
            parameter="controller",
        )
    if top_drive is None:
        raise InputError(
            f"a {kind} controller needs a top_drive section (inertia, vfd, filters, delays)",
            parameter="top_drive",
        )
    dt = number_argument(dt_s, "dt_s", above=0.0)
    z0 = number_argument(pipe_mobility_rad_per_nm_s, "pipe_mobility_rad_per_nm_s", above=0.0)
    gains = controller_gains(controller, top_drive, z0)

    params = np.zeros(N_PARAMS)
    params[P_DT] = dt
    params[P_KIND] = KIND_CODES[kind]
    params[P_ENC : P_ENC + 3] = _lowpass_tau(top_drive.encoder_filter, dt)
    params[P_SPD : P_SPD + 3] = _lowpass_tau(top_drive.speed_filter, dt)
    vfd_cutoff = math.inf if top_drive.vfd.cutoff is None else top_drive.vfd.cutoff
    params[P_VFD : P_VFD + 3] = first_order_coefficients(vfd_cutoff, dt)
    passthrough = first_order_coefficients(math.inf, dt)
    params[P_HP : P_HP + 3] = first_order_coefficients(0.0, dt)  # no high pass: u − 0
    params[P_TLP : P_TLP + 3] = passthrough
    params[P_ZENC : P_ZENC + 3] = passthrough
    params[P_ACC : P_ACC + 3] = passthrough
    params[P_TQF : P_TQF + 3] = passthrough
    params[P_TLP2 : P_TLP2 + 3] = passthrough
    if kind in ("impedance_matching", "z_torque"):
        high_pass = HighPass.from_time_constant(controller.high_pass)
        params[P_HP : P_HP + 3] = first_order_coefficients(high_pass.cutoff_rad_s, dt)
        params[P_TLP : P_TLP + 3] = _lowpass_tau(controller.low_pass, dt)
    if kind == "impedance_matching" and controller.low_pass_order == 2:
        params[P_TLP2 : P_TLP2 + 3] = _lowpass_tau(controller.low_pass, dt)
    if kind == "z_torque":
        params[P_ZENC : P_ZENC + 3] = _lowpass_tau(controller.encoder_filter, dt)
        params[P_ACC : P_ACC + 3] = _lowpass_tau(controller.acceleration_filter, dt)
        params[P_TQF : P_TQF + 3] = _lowpass_tau(controller.torque_filter, dt)
    params[P_KP] = gains["kp"]
    params[P_KI] = gains["ki"]
    params[P_KD] = gains["kd"]
    params[P_MATCH] = gains["match"]
    params[P_ACCEL_TORQUE] = gains["acceleration_torque"]
    limit = top_drive.quill_torque_limit_nm
    params[P_LIMIT] = math.inf if limit is None else limit

    delays = {
        R_SENSOR_SPEED: top_drive.sensor_delay,
        R_SENSOR_TORQUE: top_drive.sensor_delay,
        R_CONTROLLER: top_drive.controller_delay,
        R_VFD: top_drive.vfd.delay,
        R_SENSOR_MOTOR: top_drive.sensor_delay,
    }
    widest = 0
    for row, delay in delays.items():
        steps, fraction = delay_steps(delay, dt)
        params[P_DELAY + 2 * row] = steps
        params[P_DELAY + 2 * row + 1] = fraction
        widest = max(widest, steps)
    return ChainArrays(
        params=params,
        state=np.zeros(N_STATE),
        buffers=np.zeros((N_ROWS, widest + 2)),
        inertia_quill_kg_m2=top_drive.quill_inertia_kg_m2,
        friction_quill_nm=top_drive.friction.torque,
        viscous_quill_nm_s=top_drive.friction.viscous,
        dt_s=dt,
        kind=kind,
        torque_limit_quill_nm=float(params[P_LIMIT]),
        loop_delay_s=top_drive.sensor_delay + top_drive.controller_delay + top_drive.vfd.delay,
    )


@njit(cache=True)
def _filter(params, state, p, s, u):
    """A first-order FOH filter with coefficients at ``params[p:p+3]`` and state
    ``state[s]`` (output), ``state[s+1]`` (input)."""
    y = first_order_step(params[p], params[p + 1], params[p + 2], state[s], state[s + 1], u)
    state[s] = y
    state[s + 1] = u
    return y


@njit(cache=True)
def _delay(params, buffers, row, position, u):
    steps = int(params[P_DELAY + 2 * row])
    return delay_step(buffers, row, position, steps, params[P_DELAY + 2 * row + 1], u)


@njit(cache=True)
def chain_step(params, state, buffers, setpoint_rad_s, quill_speed_rad_s, pipe_torque_nm, dt_s):
    """One step of the top-drive chain (Shor 2016 Fig. 5.2/5.7/5.14): the motor torque now.

    Sensor side (encoder low pass, sensor delay, additional speed low pass), the controller
    (PI/PID, PI2, impedance matching, soft_speed, z_torque) with clamping anti-windup against
    the torque limit, the controller delay, the VFD (low pass, delay) and the torque limiter.
    Everything at the quill.

    Parameters
    ----------
    params : float64[:]
        ``ChainArrays.params``.
    state : float64[:]
        ``ChainArrays.state``, updated in place.
    buffers : float64[:, :]
        ``ChainArrays.buffers``, updated in place.
    setpoint_rad_s : float
        Speed set point now [rad/s].
    quill_speed_rad_s : float
        True quill speed now [rad/s].
    pipe_torque_nm : float
        True pipe torque at the top now [N·m] (positive in the drilling direction: the torque
        the pipe transmits, which the quill works against).
    dt_s : float
        The step [s]; must be the one the chain was packed for.

    Returns
    -------
    float
        Motor torque on the quill after the VFD and the limiter [N·m].
    """
    dt = params[P_DT]
    if abs(dt_s - dt) > 1e-9 * dt:
        raise ValueError("chain_step: dt_s differs from the step the chain was packed for")
    position = int(state[S_POSITION])
    kind = int(params[P_KIND])
    limit = params[P_LIMIT]

    # sensor side
    w = _filter(params, state, P_ENC, S_ENC_Y, quill_speed_rad_s)
    w = _delay(params, buffers, R_SENSOR_SPEED, position, w)
    w_meas = _filter(params, state, P_SPD, S_SPD_Y, w)
    first = state[S_STEPS] == 0.0
    w_prev = w_meas if first else state[S_W_PREV]
    acceleration = (w_meas - w_prev) / dt

    # controller
    error = setpoint_rad_s - w_meas
    extra = 0.0
    if kind == KIND_MATCHING:
        torque = _delay(params, buffers, R_SENSOR_TORQUE, position, pipe_torque_nm)
        low = _filter(params, state, P_HP, S_HP_Y, torque)
        filtered = _filter(params, state, P_TLP, S_TLP_Y, torque - low)
        filtered = _filter(params, state, P_TLP2, S_TLP2_Y, filtered)
        error -= params[P_MATCH] * filtered
    elif kind == KIND_Z_TORQUE:
        w_z = _filter(params, state, P_ZENC, S_ZENC_Y, w_meas)
        acc = _filter(params, state, P_ACC, S_ACC_Y, acceleration)
        # the previous motor torque through the speed's own sensor path, so that it lines up
        # with the acceleration of the measured speed (the inertia torque it contains)
        motor = _filter(params, state, P_ENC, S_MENC_Y, state[S_T_OUT])
        motor = _delay(params, buffers, R_SENSOR_MOTOR, position, motor)
        motor = _filter(params, state, P_SPD, S_MSPD_Y, motor)
        motor = _filter(params, state, P_TQF, S_TQF_Y, motor)
        estimate = motor - params[P_ACCEL_TORQUE] * acc
        low = _filter(params, state, P_HP, S_HP_Y, estimate)
        filtered = _filter(params, state, P_TLP, S_TLP_Y, estimate - low)
        error = setpoint_rad_s - w_z - params[P_MATCH] * filtered
    elif kind == KIND_SOFT_SPEED:
        extra = params[P_ACCEL_TORQUE] * acceleration

    e_prev = state[S_E_PREV]
    if kind == KIND_PI2:
        command, x1, x2 = pi2_step(
            params[P_KP],
            params[P_KI],
            params[P_KD],
            state[S_X1],
            state[S_X2],
            e_prev,
            error,
            dt,
            limit,
        )
        state[S_X2] = x2
    else:
        command, x1 = pid_step(
            params[P_KP],
            params[P_KI],
            params[P_KD],
            state[S_X1],
            e_prev,
            error,
            dt,
            limit,
        )
        if extra != 0.0:  # soft_speed's acceleration torque, added after the PI, then clipped
            command += extra
            if command > limit:
                command = limit
            elif command < -limit:
                command = -limit
    state[S_X1] = x1
    state[S_E_PREV] = error
    state[S_W_PREV] = w_meas

    # actuation
    command = _delay(params, buffers, R_CONTROLLER, position, command)
    torque_out = _filter(params, state, P_VFD, S_VFD_Y, command)
    torque_out = _delay(params, buffers, R_VFD, position, torque_out)
    if torque_out > limit:
        torque_out = limit
    elif torque_out < -limit:
        torque_out = -limit
    state[S_T_OUT] = torque_out
    position += 1
    state[S_POSITION] = 0.0 if position == buffers.shape[1] else position
    state[S_STEPS] += 1.0
    return torque_out


def check_delays(top_drive, duration_s: float) -> None:
    """Refuse delays that do not fit in a run: each delay and their sum must be shorter.

    Parameters
    ----------
    top_drive : drillwave.case.TopDrive or None
        The case's ``top_drive`` section (None: nothing to check).
    duration_s : float
        The run's duration [s].

    Raises
    ------
    InputError
        Naming the field (``top_drive.sensor_delay``, ``top_drive.controller_delay``,
        ``top_drive.vfd.delay``) or, for the sum, ``top_drive``.
    """
    duration = number_argument(duration_s, "duration_s", above=0.0)
    if top_drive is None:
        return
    fields = {
        "top_drive.sensor_delay": top_drive.sensor_delay,
        "top_drive.controller_delay": top_drive.controller_delay,
        "top_drive.vfd.delay": top_drive.vfd.delay,
    }
    for where, delay in fields.items():
        if delay >= duration:
            raise InputError(
                f"the delay ({delay:g} s) is not shorter than the run ({duration:g} s): "
                "nothing would reach the top drive; run longer or shorten the delay",
                where=where,
            )
    total = sum(fields.values())
    if total >= duration:
        raise InputError(
            f"the delays of the loop add up to {total:g} s, not shorter than the run "
            f"({duration:g} s): run longer or shorten them",
            where="top_drive",
        )
