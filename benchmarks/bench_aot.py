"""AOT placement map: 40 bit depths × 60 AOT positions, torque and drag included.

Two maps of the same case, depths and positions, timed in the same run:

- the default model (force pair across the shock sub moving with the tool, Coulomb damping at
  the self-consistent amplitude, iterated per position: target 2 s), with the old
  fixed-amplitude map (the case's 0.5 in everywhere, the same pair) as its baseline, so that
  the printed ratio is the cost of the iteration;
- Shor's model (the point force of eq. 4.6 moved alone, fixed amplitude: target 5 s), against
  the straightforward way for ONE depth (grid, torque and drag, damping, then one
  ``engine.solve`` per position), scaled by 40.

``python -m benchmarks.bench_aot`` prints the figures directly.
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


def _map(case, depths, distances, **options):
    return aot(case, bit_depths_m=depths, aot_distances_m=distances, **options)


SHOR = {"move": "source", "force_model": "external", "amplitude": "fixed"}
"""Shor (2016) §4.5: the point force moved alone, Coulomb at the assumed amplitude."""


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
            name=f"aot map {DEPTHS}x{POSITIONS}, pair, self-consistent amplitude (+T&D)",
            run=lambda: _map(case, depths, distances),
            target_s=2.0,
            baseline=lambda: _map(case, depths, distances, amplitude="fixed"),
            baseline_name="the same map with the fixed 0.5 in amplitude (no iteration)",
            repeat=3,
        ),
        Benchmark(
            name=f"aot map {DEPTHS}x{POSITIONS}, Shor's point force, fixed amplitude (+T&D)",
            run=lambda: _map(case, depths, distances, **SHOR),
            target_s=5.0,
            baseline=lambda: _baseline_one_depth(case, float(depths[-1]), distances),
            baseline_name=f"engine.solve per position, one depth timed, x{DEPTHS} depths",
            baseline_scale=DEPTHS,
            repeat=3,
        ),
    ]


def _best(fn, repeat: int = 3) -> float:
    fn()
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


if __name__ == "__main__":  # quick manual figures
    c, d, x = _inputs()
    result = _map(c, d, x)
    t_sc = _best(lambda: _map(c, d, x))
    t_fixed = _best(lambda: _map(c, d, x, amplitude="fixed"))
    t_shor = _best(lambda: _map(c, d, x, **SHOR))
    t_base = _best(lambda: _baseline_one_depth(c, float(d[-1]), x), 1) * DEPTHS
    its = result.iterations
    print(
        f"self-consistent map {t_sc:.3f} s (target 2 s; {int(np.median(its))} solves per "
        f"position median, {its.max()} at most, converged {result.converged}); fixed-amplitude "
        f"map {t_fixed:.3f} s; Shor's map {t_shor:.3f} s, engine.solve per position x{DEPTHS}: "
        f"{t_base:.2f} s"
    )
