"""Frequency intensity map (Shor 2016 §4.8): 40 bit depths × 1000 frequencies, horizontal-aot.

The case has mud and Coulomb damping (torque and drag at every depth). Benchmarks:

- the full map (40 depths × 1000 frequencies, bit sensor, acceleration);
- one depth × 1000 frequencies (one vectorised engine call) against the baseline: the same
  depth solved frequency by frequency in a Python loop over ``solve`` (1000 calls). Multiply
  the per-depth figures by 40 for the whole map.
"""

from __future__ import annotations

import numpy as np

from benchmarks.harness import Benchmark

FREQUENCIES_HZ = np.linspace(0.1, 100.0, 1000)
N_DEPTHS = 40


def benchmarks() -> list[Benchmark]:
    from drillwave.analysis.spectra import spectra
    from drillwave.case import load_case
    from drillwave.frequency.solve import Source, solve
    from drillwave.model import build_model

    case = load_case("horizontal-aot")
    depths = np.linspace(0.3 * case.bit_depth_m, case.bit_depth_m, N_DEPTHS)
    model = build_model(case)
    grid, top, bit = model.grid, model.top, model.bit
    source = (Source(grid.n_elements, 1.0),)

    def full_map():
        return spectra(case, bit_depths_m=depths, frequency_hz=FREQUENCIES_HZ)

    def one_depth():
        return spectra(case, bit_depths_m=[case.bit_depth_m], frequency_hz=FREQUENCIES_HZ)

    def one_depth_loop():
        damping = model.damping_per_length(FREQUENCIES_HZ)
        damping = np.broadcast_to(damping, (grid.n_elements, FREQUENCIES_HZ.size))
        out = np.empty(FREQUENCIES_HZ.size)
        for k, f in enumerate(FREQUENCIES_HZ):
            r = solve(
                grid,
                [f],
                motion="axial",
                top=top,
                bit=bit,
                sources=source,
                damping_per_length=damping[:, k : k + 1],
            )
            out[k] = (2 * np.pi * f) ** 2 * abs(r.displacement[-1, 0])
        return out

    return [
        Benchmark(
            name="spectra: horizontal-aot map 40 depths x 1000 freq",
            run=full_map,
            baseline=one_depth_loop,
            baseline_name="per-frequency Python loop over solve(), one depth timed, x40",
            baseline_scale=40,
            repeat=1,
        ),
        Benchmark(
            name="spectra: horizontal-aot 1 depth x 1000 freq",
            run=one_depth,
            baseline=one_depth_loop,
            baseline_name="per-frequency Python loop over solve()",
            repeat=3,
        ),
    ]
