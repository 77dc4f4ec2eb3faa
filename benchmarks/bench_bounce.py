"""Bit-bounce phase diagram: 500 RPM points × 3 damping levels for the vibounce case.

Baseline: the straightforward Shor (2016) eq. 4.16–4.19 — for every damping level and every
RPM, a Python loop over the elements multiplying 2 × 2 transfer matrices (eq. 4.1 beams,
eq. 4.4 shock sub), then the Möbius map of the rig stiffness (eq. 4.18) and the angle
(eq. 4.19).
"""

from __future__ import annotations

import cmath

import numpy as np

from benchmarks.harness import Benchmark

LEVELS = (25.0, 50.0, 100.0)
"""Damping levels [N·s/m²] (the values recommended for the vibounce case)."""


def _setup():
    from drillwave.case import load_case
    from drillwave.model import build_model

    model = build_model(load_case("vibounce"), top="rig", bit="rock")
    return model.case, model.grid, model.top, model.bit.spring


def _baseline(grid, top, rock, rpm, levels):
    """Per-RPM loop over 2 × 2 element matrices (eq. 4.16), phase (eq. 4.19) [deg]."""
    ea = grid.axial_stiffness_n
    mass = grid.mass_per_length_kg_m
    length = grid.length_m
    spring = grid.axial_spring_n_per_m
    out = np.empty((len(levels), rpm.size))
    for a, c in enumerate(levels):
        for b, n in enumerate(rpm):
            w = 3.0 * n * 2.0 * np.pi / 60.0  # eq. 4.15
            product = np.eye(2, dtype=complex)
            for i in range(length.size):
                if spring[i] > 0:
                    half = 0.5 * length[i] * (1j * w * c - w * w * mass[i])
                    lump = np.array([[1.0, 0.0], [half, 1.0]], dtype=complex)
                    sp = np.array([[1.0, 1.0 / spring[i]], [0.0, 1.0]], dtype=complex)
                    element = lump @ sp @ lump
                else:
                    gamma = cmath.sqrt((1j * w * c - w * w * mass[i]) / ea[i])
                    if gamma.real < 0:
                        gamma = -gamma
                    zc = ea[i] * gamma
                    ch, sh = cmath.cosh(gamma * length[i]), cmath.sinh(gamma * length[i])
                    element = np.array([[ch, sh / zc], [zc * sh, ch]])
                product = element @ product
            k0 = top.spring - top.mass * w * w + 1j * w * top.damping
            z = (product[1, 0] + product[1, 1] * k0) / (product[0, 0] + product[0, 1] * k0)
            z = z * rock / (z + rock)
            out[a, b] = np.degrees(np.angle(z))
    return out


def benchmarks() -> list[Benchmark]:
    from drillwave.analysis.bounce import bounce

    case, grid, top, rock = _setup()
    rpm = np.linspace(20.0, 250.0, 500)

    def run():
        return bounce(case, levels=LEVELS, n_rpm=500)

    def baseline():
        return _baseline(grid, top, rock, rpm, LEVELS)

    return [
        Benchmark(
            name="bounce: vibounce 500 rpm x 3 damping levels",
            run=run,
            target_s=0.05,
            baseline=baseline,
            baseline_name="per-RPM Python loop over 2x2 matrix products (eq. 4.16)",
            repeat=3,
        )
    ]


if __name__ == "__main__":  # quick agreement check between the two
    from drillwave.analysis.bounce import bounce

    case, grid, top, rock = _setup()
    result = bounce(case, levels=LEVELS, n_rpm=50)
    ref = _baseline(grid, top, rock, result.rpm, LEVELS)
    ref = np.where(ref <= -90.0, ref + 360.0, ref)
    print("max |phase difference| [deg]:", float(np.max(np.abs(ref - result.phase_deg))))
