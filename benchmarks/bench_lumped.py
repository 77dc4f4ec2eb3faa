"""Lumped model: 120 s of the 50-DOF stickslip string (Shor 2016 eq. 5.12–5.16) at 1 kHz.

The embedded ``stickslip`` string (Tables 5.1–5.3) as 50 lumps, driven at the top by a 1 s ramp
to 60 rpm (the case's default set point), bit speed and top torque sampled every 1 ms (the
control chain's rate) over the 120 s of a stick-slip run. The job is
:meth:`drillwave.time.lumped.LumpedModel.simulate` with a first-order hold: the exact modal
discretisation (scalar ``e^{λΔt}`` per mode) stepped in a numba loop; its set-up (eigen-
decomposition) is inside the timed call.

Baseline: :func:`scipy.integrate.solve_ivp` (RK45, the integrator the dissertation used as
MATLAB ode45) on the same ``ż = A z + B w`` with the same input, at its default tolerances and
``t_eval`` at the same samples. The loss factor's dashpots make the chain stiff (fastest decay
rate ~2500 s⁻¹), so RK45 is stability-limited to steps near 1 ms whatever its tolerance; the
exact discretisation has no step limit. The issue's target is a ratio of at least 10×.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from benchmarks.harness import Benchmark
from drillwave.model import build_model
from drillwave.time.lumped import lumped_model

N_DOF = 50
DURATION_S = 120.0
DT_S = 1e-3
SPEED_RAD_S = 2 * np.pi  # 60 rpm
RAMP_S = 1.0

MODEL = lumped_model(build_model("stickslip", motion="torsional"), N_DOF)
TIME_S = np.arange(0.0, DURATION_S + DT_S / 2, DT_S)
OUTPUTS = ("bit_speed", "top_torque")


def top_speed(t):
    """The set point: a ramp to 60 rpm over 1 s, then constant [rad/s]."""
    return SPEED_RAD_S * np.clip(np.asarray(t) / RAMP_S, 0.0, 1.0)


INPUT = top_speed(TIME_S)
A, B, C, D = MODEL.state_space("top_speed", OUTPUTS)


def run_lumped():
    return MODEL.simulate(TIME_S, INPUT, outputs=OUTPUTS, hold="foh").output


def run_baseline():
    b = B[:, 0]

    def rhs(t, z):
        return A @ z + b * (SPEED_RAD_S * min(max(t / RAMP_S, 0.0), 1.0))

    sol = solve_ivp(rhs, (0.0, DURATION_S), np.zeros(A.shape[0]), t_eval=TIME_S)
    return (C @ sol.y).T + np.outer(INPUT, D[:, 0])


def benchmarks() -> list[Benchmark]:
    return [
        Benchmark(
            name=f"lumped: stickslip {N_DOF} DOF, 120 s at 1 kHz (modal, compiled)",
            run=run_lumped,
            target_s=0.5,
            baseline=run_baseline,
            baseline_name="scipy solve_ivp RK45 on the same state space (target >= 10x)",
            repeat=3,
        )
    ]
