"""Frequency-domain engine: nodal response of a 700-element string at 2048 frequencies.

Baseline: a straightforward per-frequency Python loop that builds the 2 × 2 element matrices
with numpy (Shor 2016 eq. 3.54), multiplies them from the top, solves the boundary conditions
for the source and recovers every node by a second product pass (the textbook method of
§3.2.3 / eq. 3.83).
"""

from __future__ import annotations

import numpy as np

from benchmarks.harness import Benchmark
from drillwave.attachments import rig_boundary, rock_boundary
from drillwave.frequency.elements import LineParameters
from drillwave.frequency.solve import Source, solve

E, RHO, INCH = 2.07e11, 7850.0, 0.0254
N_ELEMENTS, N_FREQ = 700, 2048


def _string() -> LineParameters:
    def area(od, id_):
        return np.pi / 4 * ((od * INCH) ** 2 - (id_ * INCH) ** 2)

    sections = [(600, 9.5, area(5, 4.276)), (40, 9.0, area(5, 3.0)), (59, 9.0, area(6.5, 2.875))]
    length = np.concatenate([np.full(c, le) for c, le, _ in sections] + [[2.2]])
    a = np.concatenate([np.full(c, ar) for c, _, ar in sections] + [[area(8.25, 2.8)]])
    spring = np.zeros(N_ELEMENTS)
    spring[-1] = 1.3e7
    return LineParameters(
        length, E * a, np.where(spring > 0, 0.0, RHO * a), np.full(N_ELEMENTS, 0.005), spring
    )


PARAMS = _string()
FREQ = np.linspace(0.1, 60.0, N_FREQ)
TOP = rig_boundary(15876.0, 10, 1.5 * INCH, 40.0, damping=2e4)
BIT = rock_boundary(5e8, 1e4)
DAMPING = 40.0
SOURCE = Source(N_ELEMENTS, 1.0e4)


def run_engine():
    return solve(PARAMS, FREQ, top=TOP, bit=BIT, sources=[SOURCE], damping_per_length=DAMPING)


def run_baseline(freq=FREQ):
    p = PARAMS
    n = p.n_elements
    out = np.empty((n + 1, freq.size), dtype=complex)
    for k, f in enumerate(freq):
        w = 2 * np.pi * f
        mats = []
        for i in range(n):
            if p.spring[i] > 0:  # spring with its damping lumped half to each end (eq. 3.69)
                r = 1 / (p.spring[i] * (1 + 1j * p.loss_factor[i]))
                kap = 0.5j * w * DAMPING * p.length_m[i]
                mats.append(
                    np.array([[1 + kap * r, r], [kap * (2 + kap * r), 1 + kap * r]], dtype=complex)
                )
                continue
            ks = p.stiffness[i] * (1 + 1j * p.loss_factor[i])
            gam = np.sqrt((1j * w * DAMPING - w**2 * p.inertia_per_length[i]) / ks)
            gl = gam * p.length_m[i]
            z = ks * gam
            mats.append(np.array([[np.cosh(gl), np.sinh(gl) / z], [z * np.sinh(gl), np.cosh(gl)]]))
        ktop = TOP.spring + 1j * w * TOP.damping - TOP.mass * w**2
        kbit = BIT.spring + 1j * w * BIT.damping
        states = np.empty((n + 1, 2, 2), dtype=complex)  # columns: unit U0 response, source
        s = np.array([[1, 0], [ktop, 0]], dtype=complex)
        states[0] = s
        for i in range(n):
            s = mats[i] @ s
            states[i + 1] = s
        states[n, 1, 1] -= SOURCE.amplitude  # F_below = F_above − P at the bit node
        a = np.array([[states[n, 1, 0] + kbit * states[n, 0, 0]]])
        b = -(states[n, 1, 1] + kbit * states[n, 0, 1])
        u0 = np.linalg.solve(a, np.array([b]))[0]
        out[:, k] = states[:, 0, 0] * u0 + states[:, 0, 1]
    return out


def benchmarks() -> list[Benchmark]:
    return [
        Benchmark(
            name=f"frequency: nodal response {N_ELEMENTS} elements x {N_FREQ} frequencies",
            run=run_engine,
            target_s=0.2,
            baseline=run_baseline,
            baseline_name="per-frequency Python loop, numpy 2x2 matrices per element",
            repeat=5,
        )
    ]
