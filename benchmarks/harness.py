"""Tiny benchmark harness: best-of-N wall time, baselines run in the same process.

Each ``benchmarks/bench_*.py`` module defines ``benchmarks() -> list[Benchmark]``.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass


@dataclass(frozen=True)
class Benchmark:
    """One timed job.

    Attributes
    ----------
    name : str
        What is timed.
    run : callable
        The job (no arguments). Set-up belongs outside it.
    target_s : float or None
        The issue's time target [s], reported against.
    baseline : callable or None
        A straightforward implementation of the same job, timed in the same run.
    baseline_name : str
        What the baseline is.
    baseline_scale : float
        How many baseline runs make up the job (a baseline timed on one of 40 depths has
        scale 40); the reported baseline time is the measured one times this.
    repeat : int
        Timings taken; the best is reported (the machine is shared and noisy).
    """

    name: str
    run: Callable[[], object]
    target_s: float | None = None
    baseline: Callable[[], object] | None = None
    baseline_name: str = ""
    baseline_scale: float = 1.0
    repeat: int = 5


def best_time(fn: Callable[[], object], repeat: int) -> float:
    """Best wall time of ``repeat`` calls after one warm-up call [s]."""
    fn()
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best
