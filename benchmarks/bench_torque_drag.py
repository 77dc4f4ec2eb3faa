"""Soft-string torque and drag: one full run, and a broomstick friction sweep.

Baselines: a plain per-element Python loop of the same Johancsik recursion.
"""

from __future__ import annotations

import math

import numpy as np

from benchmarks.harness import Benchmark
from drillwave.mechanics.torque_drag import MODES, friction_sweep, torque_drag
from drillwave.string.grid import GRAVITY, Grid

FT = 0.3048
MUD = 1200.0
MU_CASED, MU_OPEN = 0.2, 0.3
SHOE = 2500.0
SWEEP_MODES = ("trip_out", "trip_in", "rotating")


def _inclination(md: np.ndarray) -> np.ndarray:
    """Vertical to 2000 m, build 3°/30 m to 90°, horizontal."""
    return np.clip((md - 2000.0) * math.radians(3.0) / 30.0, 0.0, math.pi / 2)


def _grid(bit_md: float) -> Grid:
    """A 5 in drill-pipe string to ``bit_md`` in one-joint (30 ft) elements, from arrays."""
    md = np.append(np.arange(0.0, bit_md, 30.0 * FT), bit_md)
    n = md.size - 1
    ones = np.ones(n)
    inc = _inclination(md)
    od, id_ = 0.127, 0.10861
    polar = math.pi / 32 * (od**4 - id_**4)
    return Grid(
        bit_depth_m=float(bit_md),
        node_md_m=md,
        length_m=np.diff(md),
        od_m=od * ones,
        id_m=id_ * ones,
        contact_od_m=0.1651 * ones,
        area_m2=math.pi / 4 * (od**2 - id_**2) * ones,
        polar_moment_m4=polar * ones,
        mass_per_length_kg_m=29.02 * ones,
        rotary_inertia_per_length_kg_m=7850.0 * polar * ones,
        youngs_modulus_pa=207e9 * ones,
        shear_modulus_pa=79.3e9 * ones,
        density_kg_m3=7850.0 * ones,
        loss_factor=0.0 * ones,
        axial_spring_n_per_m=0.0 * ones,
        torsional_spring_nm_per_rad=0.0 * ones,
        inclination_rad=inc,
        azimuth_rad=np.full(n + 1, 0.5),
        tvd_m=np.zeros(n + 1),
        north_m=np.zeros(n + 1),
        east_m=np.zeros(n + 1),
        dogleg_rad=np.abs(np.diff(inc)),
        cased=0.5 * (md[:-1] + md[1:]) < SHOE,
        hole_diameter_m=0.2159 * ones,
        component_index=np.zeros(n, dtype=int),
    )


_SIGN = {
    "trip_out": 1.0,
    "trip_in": -1.0,
    "rotating": 0.0,
    "rotating_on_bottom": 0.0,
    "sliding": -1.0,
}


def _python_soft_string(
    grid: Grid,
    mu_cased: float,
    mu_open: float,
    mode: str,
    wob: float = 0.0,
    bit_torque: float = 0.0,
):
    """Baseline: the same recursion, one element at a time in plain Python."""
    inc = grid.inclination_rad.tolist()
    azi = grid.azimuth_rad.tolist()
    length = grid.length_m.tolist()
    mass = grid.mass_per_length_kg_m.tolist()
    dens = grid.density_kg_m3.tolist()
    cased = grid.cased.tolist()
    contact = grid.contact_od_m.tolist()
    n = len(length)
    sign = _SIGN[mode]
    on_bottom = mode in ("rotating_on_bottom", "sliding")
    rotating = mode in ("rotating", "rotating_on_bottom")
    f = -wob if on_bottom else 0.0
    m = bit_torque if mode == "rotating_on_bottom" else 0.0
    tension = [0.0] * (n + 1)
    torque = [0.0] * (n + 1)
    tension[n], torque[n] = f, m
    for i in range(n - 1, -1, -1):
        a1, a2, p1, p2 = inc[i], inc[i + 1], azi[i], azi[i + 1]
        cos_dl = math.cos(a2 - a1) - math.sin(a1) * math.sin(a2) * (1.0 - math.cos(p2 - p1))
        dogleg = math.acos(max(-1.0, min(1.0, cos_dl)))
        d_inc = a2 - a1
        lateral = math.sqrt(max(dogleg * dogleg - d_inc * d_inc, 0.0))
        mean = 0.5 * (a1 + a2)
        w = mass[i] * GRAVITY * (1.0 - MUD / dens[i]) * length[i]
        mu = mu_cased if cased[i] else mu_open
        fn = math.hypot(f * lateral, f * d_inc - w * math.sin(mean))
        f = f + w * math.cos(mean) + sign * mu * fn
        if rotating:
            m += mu * fn * 0.5 * contact[i]
        tension[i], torque[i] = f, m
    return tension, torque


def benchmarks() -> list[Benchmark]:
    grid = _grid(20000.0 * FT)
    depths = np.linspace(1000.0, 20000.0 * FT, 20)
    grids = [_grid(d) for d in depths]
    factors = np.linspace(0.05, 0.5, 10)

    def all_modes():
        return torque_drag(
            grid,
            mud_density_kg_m3=MUD,
            friction_cased=MU_CASED,
            friction_open_hole=MU_OPEN,
            wob_n=80e3,
            bit_torque_nm=5e3,
            modes=MODES,
        )

    def all_modes_python():
        return [_python_soft_string(grid, MU_CASED, MU_OPEN, m, 80e3, 5e3) for m in MODES]

    def sweep():
        return friction_sweep(grids, factors, mud_density_kg_m3=MUD, modes=SWEEP_MODES)

    def sweep_python():
        return [
            _python_soft_string(g, mu, mu, m)[0][0]
            for g in grids
            for mu in factors
            for m in SWEEP_MODES
        ]

    return [
        Benchmark(
            name="torque_drag: 5 modes, 20,000 ft at 30 ft (667 el.), buckling",
            run=all_modes,
            target_s=0.02,
            baseline=all_modes_python,
            baseline_name="per-element Python loop, 5 modes (no buckling)",
        ),
        Benchmark(
            name="friction_sweep: 20 depths x 10 factors x 3 modes",
            run=sweep,
            target_s=0.2,
            baseline=sweep_python,
            baseline_name="per-element Python loop, 600 runs",
        ),
    ]
