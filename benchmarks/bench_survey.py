"""Minimum curvature of a long survey: vectorised numpy against a per-station Python loop."""

from __future__ import annotations

import math

import numpy as np

from benchmarks.harness import Benchmark
from drillwave.well.survey import minimum_curvature

N_STATIONS = 100_000


def _stations(n=N_STATIONS):
    rng = np.random.default_rng(0)
    md = np.cumsum(rng.uniform(5.0, 40.0, n))
    inc = np.radians(np.clip(np.cumsum(rng.normal(0, 0.5, n)), 0, 120))
    azi = np.radians(np.mod(np.cumsum(rng.normal(0, 1.0, n)), 360.0))
    return md, inc, azi


def loop_minimum_curvature(md, inc, azi):
    """The same formula (Shor 2016 eqs. C.8–C.11) one station at a time, in plain Python."""
    n = len(md)
    tvd, north, east = [0.0] * n, [0.0] * n, [0.0] * n
    dogleg = [0.0] * (n - 1)
    for i in range(1, n):
        i1, a1, i2, a2 = inc[i - 1], azi[i - 1], inc[i], azi[i]
        t1 = (math.sin(i1) * math.cos(a1), math.sin(i1) * math.sin(a1), math.cos(i1))
        t2 = (math.sin(i2) * math.cos(a2), math.sin(i2) * math.sin(a2), math.cos(i2))
        diff = math.sqrt(sum((b - a) ** 2 for a, b in zip(t1, t2, strict=True)))
        summ = math.sqrt(sum((b + a) ** 2 for a, b in zip(t1, t2, strict=True)))
        beta = 2.0 * math.atan2(diff, summ)
        rf = 1.0 + beta * beta / 12.0 if beta < 1e-4 else math.tan(beta / 2) / (beta / 2)
        half = 0.5 * (md[i] - md[i - 1]) * rf
        north[i] = north[i - 1] + half * (t1[0] + t2[0])
        east[i] = east[i - 1] + half * (t1[1] + t2[1])
        tvd[i] = tvd[i - 1] + half * (t1[2] + t2[2])
        dogleg[i - 1] = beta
    return tvd, north, east, dogleg


def benchmarks() -> list[Benchmark]:
    md, inc, azi = _stations()
    md_l, inc_l, azi_l = md.tolist(), inc.tolist(), azi.tolist()
    return [
        Benchmark(
            name=f"survey: minimum curvature, {N_STATIONS:,} stations",
            run=lambda: minimum_curvature(md, inc, azi),
            target_s=0.05,
            baseline=lambda: loop_minimum_curvature(md_l, inc_l, azi_l),
            baseline_name="per-station Python loop (math module), same formula",
            repeat=5,
        ),
    ]
