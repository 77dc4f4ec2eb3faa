"""Stick-slip map: 100 runs (10 RPM × 10 WOB, 60 s each) of the embedded ``stickslip`` case with
the stiff PI and the Stribeck bit, spread over both cores by threads (the compiled kernel runs
without the interpreter lock), against the same map on one thread, in the same process.

The ratio is the parallel speed-up (at most the number of idle cores; about 1 on a loaded
machine). The line and chain are built once per WOB on the calling thread in both.
"""

from __future__ import annotations

import numpy as np

from benchmarks.harness import Benchmark
from drillwave.analysis.metrics import RPM
from drillwave.analysis.stickslip_map import stick_slip_map
from drillwave.case import load_case

KLBF = 4448.2216152605


def _job(workers):
    case = load_case("stickslip").replace(
        bit_rock={"reference_wob": "20 klbf"}, operation={"wob": "20 klbf"}
    )
    rpms = np.linspace(40, 160, 10) * RPM
    wobs = np.linspace(5, 40, 10) * KLBF

    def run():
        return stick_slip_map(case, rpms, wobs, duration_s=60.0, workers=workers)

    return run


def benchmarks() -> list[Benchmark]:
    return [
        Benchmark(
            name="stick-slip map: 10 rpm x 10 WOB x 60 s, 2 threads",
            run=_job(2),
            baseline=_job(1),
            baseline_name="the same map on one thread",
            repeat=3,
        )
    ]
