"""Drillstring mobility map (Shor 2016 §5.7.2): 100 bit depths × 2000 frequencies.

The case is ``mobility-shallow-horizontal`` (vertical to 2000 m, a 90° build over 400 m, a
lateral to 5000 m): mud and Coulomb damping, the wall friction from torque and drag at every
depth, the stiff PI's Z_td at the top. Targets (the issue): the map ≤ 10 s, and ≥ 50× a
per-frequency loop.

- the map: ``mobility`` over 100 depths from 500 to 5000 m and its 2000 default frequencies
  (models, torque and drag, damping, sweeps and peaks included);
- the baseline, timed in the same run: the same 100 depths with the engine called frequency by
  frequency (``end_dynamic_stiffness`` at one frequency, the straightforward loop), on every
  20th of the 2000 frequencies and scaled by 20. Its models and damping arrays are built once
  before the timing, so the baseline is the loop alone: the ratio understates the gain.
"""

from __future__ import annotations

import numpy as np

from benchmarks.harness import Benchmark

N_DEPTHS = 100
N_FREQUENCIES = 2000
BASELINE_EVERY = 20
CASE = "mobility-shallow-horizontal"


def benchmarks() -> list[Benchmark]:
    from drillwave.analysis.mobility import mobility, mobility_frequencies, resolve_top
    from drillwave.case import load_case
    from drillwave.frequency.solve import end_dynamic_stiffness
    from drillwave.model import models_for_depths

    case = load_case(CASE)
    depths = np.linspace(500.0, 5000.0, N_DEPTHS)
    f = mobility_frequencies(n_frequencies=N_FREQUENCIES)
    top, _, _ = resolve_top(case)
    sample = f[::BASELINE_EVERY]
    prepared = [
        (model.line, model.damping_per_length(sample))
        for model in models_for_depths(case, depths, motion="torsional", top="fixed", bit="free")
    ]

    def full_map():
        return mobility(case, bit_depths_m=depths, compare_regime=False)

    def per_frequency_loop():
        out = np.empty((len(prepared), sample.size), dtype=complex)
        for i, (line, damping) in enumerate(prepared):
            for k in range(sample.size):
                z = end_dynamic_stiffness(
                    line,
                    sample[k : k + 1],
                    motion="torsional",
                    top=top,
                    damping_per_length=damping[:, k : k + 1],
                )
                out[i, k] = 2j * np.pi * sample[k] / z[0]
        return out

    return [
        Benchmark(
            name=f"mobility: {CASE} {N_DEPTHS} depths x {N_FREQUENCIES} freq",
            run=full_map,
            target_s=10.0,
            baseline=per_frequency_loop,
            baseline_name=(
                f"per-frequency loop over end_dynamic_stiffness, every {BASELINE_EVERY}th "
                f"frequency timed, x{BASELINE_EVERY}"
            ),
            baseline_scale=BASELINE_EVERY,
            repeat=3,
        ),
    ]
