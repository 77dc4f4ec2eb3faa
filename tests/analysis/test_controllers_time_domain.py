"""The frequency and time domains of the top drive against each other (Shor 2016 §5.7.1,
eq. 5.28/5.36): the top-drive mobility Z_td(2πi f) of every controller kind equals the speed
response of the time-domain top drive — the compiled chain (``chain_step``) driving the quill
mass as the wave kernel integrates it — to a sinusoidal pipe torque, on the same block
parameters, in amplitude and phase, from 0.05 to 5 Hz.

No string: the pipe torque is imposed, ``T(t) = T0 sin ωt``, and the quill obeys
``I dω/dt = T_motor − T − b ω`` by backward Euler at the chain step, as in the kernel's top
node (the motor torque computed from the speed at the start of the step). The complex
amplitude of ω is fitted over whole periods after the transient (sine, cosine, and a constant
and a ramp for what the integrators keep of the start from rest).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from numba import njit

from drillwave.case import load_case
from drillwave.control.chain import chain_step, pack_chain
from drillwave.control.controllers import Controller, pipe_mobility

FREQUENCIES_HZ = (0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0)
DT_S = 1e-4
SETTLE_S = 60.0
TORQUE_NM = 100.0  # far below the 40 kN·m torque limit: the chain stays linear


@njit(cache=False)
def _drive(params, state, buffers, inertia, viscous, amplitude, omega, dt, n):
    """The quill speed at the end of each step under the pipe torque amplitude·sin(ωt)."""
    w = 0.0
    out = np.empty(n)
    mass = inertia / dt
    for i in range(n):
        motor = chain_step(params, state, buffers, 0.0, w, amplitude * math.sin(omega * i * dt), dt)
        pipe = amplitude * math.sin(omega * (i + 1) * dt)
        w = (mass * w + motor - pipe) / (mass + viscous)
        out[i] = w
    return out


def _measured_mobility(case, name, f, z0, dt=DT_S):
    """ω/T of the time-domain top drive at f [rad/(N·m·s)], as a complex amplitude."""
    period = 1.0 / f
    periods = max(3, math.ceil(20.0 / period))
    duration = SETTLE_S + periods * period
    n = int(round(duration / dt))
    chain = pack_chain(case.top_drive, case.controllers[name], dt, z0)
    omega = 2.0 * math.pi * f
    speed = _drive(
        chain.params,
        chain.state,
        chain.buffers,
        chain.inertia_quill_kg_m2,
        chain.viscous_quill_nm_s,
        TORQUE_NM,
        omega,
        dt,
        n,
    )
    t = (np.arange(n) + 1) * dt
    keep = t > t[-1] - periods * period
    basis = np.column_stack([np.sin(omega * t), np.cos(omega * t), np.ones_like(t), t])[keep]
    c, *_ = np.linalg.lstsq(basis, speed[keep], rcond=None)
    return (c[0] + 1j * c[1]) / TORQUE_NM


@pytest.fixture(scope="module")
def every_kind():
    """The stickslip case (Table 5.2's top drive, §5.6's controllers: pi, pi2,
    impedance_matching with the case's observer constants) plus soft_speed (half its inertia
    compensated), z_torque (Simulator4nDOF's constants) and a stiff PI on a top drive with
    viscous friction (its b path)."""
    case = load_case("stickslip")
    controllers = {n: c.model_dump() for n, c in case.controllers.items() if c.kind != "speed"}
    controllers["soft"] = {"kind": "soft_speed", "inertia_compensation": 0.5}
    controllers["zt"] = {"kind": "z_torque"}
    return case.replace(controllers=controllers)


def _kind_names():
    case = load_case("stickslip")
    return [n for n, c in case.controllers.items() if c.kind != "speed"] + ["soft", "zt"]


@pytest.mark.parametrize("name", _kind_names())
def test_top_drive_mobility_is_the_time_domain_top_drive(every_kind, name):
    """Issue must-hold: Z_td of every kind equals the time-domain top drive's speed response to
    a sinusoidal pipe torque within 2 % in amplitude and phase from 0.05 to 5 Hz (the
    tolerance of the issue). Expected error: the quill's backward Euler is first order
    (ωΔt/2 = 1.6e-3 at 5 Hz), the FOH blocks O((ωΔt)²), z_torque's estimate a step late
    (ωΔt): measured at most 2.6e-3 (stiff PI, 5 Hz), and below 1e-4 at 0.05 Hz.

    Where |Z_td| is far below the pipe's z0 the numerator 1 + P_T of Z_td nearly cancels
    (matching-100 at 5 Hz, whose observer is then a phase-inverted copy of the torque: |Z_td| =
    6.6e-4 z0), and the step's first-order error is magnified by that cancellation (phase
    2.3e-2 at Δt = 1e-4 s, 1.1e-2 at 5e-5 s, 5.6e-3 at 2.5e-5 s): there the test runs at Δt/2
    and Δt/4, asks for the 2 % at Δt/4 and for the error to halve with the step (first-order
    convergence, within 20 %) — the discretisation, not the model, is what is left."""
    z0 = pipe_mobility(every_kind)
    controller = Controller.from_case(every_kind, name, pipe_mobility_rad_per_nm_s=z0)
    for f in FREQUENCIES_HZ:
        expected = complex(controller.top_drive_mobility(2j * np.pi * f))
        if abs(expected) < 0.01 * z0:
            half = _measured_mobility(every_kind, name, f, z0, dt=DT_S / 2) / expected
            ratio = _measured_mobility(every_kind, name, f, z0, dt=DT_S / 4) / expected
            assert abs(ratio - 1.0) == pytest.approx(abs(half - 1.0) / 2, rel=0.2), (name, f)
            assert abs(ratio - 1.0) < 0.02, (name, f, abs(ratio - 1.0))
            continue
        ratio = _measured_mobility(every_kind, name, f, z0) / expected
        assert abs(abs(ratio) - 1.0) < 0.02, (name, f, abs(ratio))
        assert abs(np.angle(ratio)) < 0.02, (name, f, np.degrees(np.angle(ratio)))
        assert abs(ratio - 1.0) < 5 * 2 * np.pi * f * DT_S + 1e-4, (name, f, abs(ratio - 1))


def test_viscous_friction_of_the_top_drive_is_in_both_domains(every_kind):
    """Eq. 5.28's B = I s + b: a top drive with viscous friction b = 2000 N·m·s/rad under the
    tuned PI, time domain against Z_td at 0.1 and 1 Hz within the same 2 %; and b changes
    Z_td there by more than that (so the check sees it)."""
    top_drive = every_kind.top_drive.model_copy(
        update={"friction": every_kind.top_drive.friction.model_copy(update={"viscous": 2000.0})}
    )
    case = every_kind.replace(top_drive=top_drive)
    z0 = pipe_mobility(case)
    with_b = Controller.from_case(case, "tuned", pipe_mobility_rad_per_nm_s=z0)
    without = Controller.from_case(every_kind, "tuned", pipe_mobility_rad_per_nm_s=z0)
    for f in (0.1, 1.0):
        s = 2j * np.pi * f
        measured = _measured_mobility(case, "tuned", f, z0)
        expected = complex(with_b.top_drive_mobility(s))
        assert abs(measured / expected - 1.0) < 0.02
        assert abs(complex(without.top_drive_mobility(s)) / expected - 1.0) > 0.1
