"""AOT placement map: 40 bit depths × 60 AOT positions, torque and drag included (target 5 s).

Baseline: the straightforward way for ONE depth (grid, torque and drag, damping, then one
``engine.solve`` per AOT position, the source moved and the string as built). The harness
times that single depth; the full-map baseline is 40 times the printed baseline figure, so
the printed ratio must be multiplied by 40 (``python benchmarks/bench_aot.py`` prints the
scaled comparison directly).
"""

from __future__ import annotations

import time

import numpy as np

from benchmarks.harness import Benchmark
from drillwave.analysis.aot import aot, dynamic_fraction, dynamic_friction
from drillwave.case import load_case
from drillwave.frequency.solve import Source, solve
from drillwave.model import build_model

DEPTHS = 40
POSITIONS = 60


def _inputs():
    case = load_case("horizontal-aot")
    depths = np.linspace(1650.0, 3139.0, DEPTHS)
    home = sum(c.length for c in case.string[3:])
    distances = np.linspace(home, 1500.0, POSITIONS)
    return case, depths, distances


def _map(case, depths, distances):
    return aot(case, bit_depths_m=depths, aot_distances_m=distances, move="source")


def _baseline_one_depth(case, depth, distances):
    model = build_model(case, bit_depth_m=depth)
    grid = model.grid
    normal, mu_s = model.wall.normal_force_n, model.wall.static
    (tool,) = model.aots
    force = tool.force_n
    f = [tool.frequency_hz]
    damping = model.damping_per_length(f)
    top, bit = model.top, model.bit
    out = []
    for d in distances:
        node = grid.node_at(grid.bit_depth_m - d)
        r = solve(
            grid, f, top=top, bit=bit, sources=[Source(node, force)], damping_per_length=damping
        )
        el = 0.5 * (np.abs(r.force[:-1, 0]) + np.abs(r.force_above[1:, 0]))
        out.append(dynamic_fraction(dynamic_friction(el, normal, mu_s), grid.length_m))
    return out


def benchmarks() -> list[Benchmark]:
    case, depths, distances = _inputs()
    return [
        Benchmark(
            name=f"aot placement map {DEPTHS} depths x {POSITIONS} positions (+T&D)",
            run=lambda: _map(case, depths, distances),
            target_s=5.0,
            baseline=lambda: _baseline_one_depth(case, float(depths[-1]), distances),
            baseline_name=f"engine.solve per position, one depth timed, x{DEPTHS} depths",
            baseline_scale=DEPTHS,
            repeat=3,
        ),
        Benchmark(
            name=f"aot placement map {DEPTHS}x{POSITIONS}, shock sub moving with the AOT",
            run=lambda: aot(case, bit_depths_m=depths, aot_distances_m=distances),
            target_s=5.0,
            repeat=3,
        ),
    ]


if __name__ == "__main__":  # quick manual figures, baseline scaled by 40
    c, d, x = _inputs()
    _map(c, d, x)
    t0 = time.perf_counter()
    _map(c, d, x)
    t_map = time.perf_counter() - t0
    _baseline_one_depth(c, float(d[-1]), x)
    t0 = time.perf_counter()
    _baseline_one_depth(c, float(d[-1]), x)
    t_base = (time.perf_counter() - t0) * DEPTHS
    print(f"map {t_map:.3f} s; baseline scaled x{DEPTHS}: {t_base:.2f} s; {t_base / t_map:.0f}x")
