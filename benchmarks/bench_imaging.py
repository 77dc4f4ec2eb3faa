"""Impedance inversion (Shor 2016 §6.4.3.1): a 400-cell map from 100 s at 125 Hz.

The record is the laboratory string of §6.5.2 (``laboratory_string``: 5750 m, collars from
4500 m, ±2 rpm telegraph speed, waves losing half their amplitude per round trip), 100 s
noise-free at 125 Hz. Target (the issue): the map ≤ 60 s.

- the map: ``invert_impedance`` with the length known, 400 cells of 14.4 m, the held set
  point read as held, the decay fitted (everything included: interpolation, continuation
  over growing windows, L-BFGS-B, the misfit history). The harness's warm-up call compiles
  the numba kernels (cached on disk after the first run); the timed calls exclude it.
- one gradient of the objective on the whole record by the adjoint (forward with
  checkpoints, reverse sweep), against its baseline in the same run: the finite-difference
  gradient a solver without an adjoint would need, one central-difference column (two
  compiled forward runs) timed and scaled by the 400 cells.
- one forward run compiled, against the same scheme in plain numpy (vectorised over the
  cells, a Python loop over the steps), timed on a tenth of the record and scaled by 10.
"""

from __future__ import annotations

import numpy as np

from benchmarks.harness import Benchmark

N_CELLS = 400
DURATION_S = 100.0
FS_HZ = 125.0
NUMPY_FRACTION = 10


def benchmarks() -> list[Benchmark]:
    from drillwave.imaging import mass_coordinate as mc
    from drillwave.imaging.inversion import invert_impedance
    from drillwave.imaging.inversion_fit import _Problem
    from drillwave.imaging.synthetic_string import laboratory_string

    rec = laboratory_string(duration_s=DURATION_S, fs_hz=FS_HZ)
    truth = rec.truth
    speed, length = truth["wave_speed_m_s"], truth["length_m"]
    cell = length / N_CELLS
    tau = cell / speed
    t = rec.time_s - rec.time_s[0]
    free = np.ones(N_CELLS, dtype=bool)
    free[0] = False
    problem = _Problem(
        t,
        rec.input - rec.input[0],
        rec.output,
        tau,
        N_CELLS,
        "free",
        None,
        "tv",
        free,
        1.0,
        "previous",
    )
    problem.weight = 1e-6
    rng = np.random.default_rng(0)
    p = np.append(rng.normal(0.0, 0.1, N_CELLS - 1), 0.3)
    theta = problem.theta(p)
    refl = mc.reflection_coefficients(theta)
    x = problem.x
    short = x[: x.size // NUMPY_FRACTION]

    def inversion():
        return invert_impedance(
            rec,
            wave_speed_m_s=speed,
            length_m=length,
            n_cells=N_CELLS,
            input_hold="previous",
            fit_decay=True,
        )

    def adjoint_gradient():
        return problem.evaluate(p, True)

    def fd_column():
        h = 1e-6
        up, down = theta.copy(), theta.copy()
        up[N_CELLS // 2] += h
        down[N_CELLS // 2] -= h
        y_up = mc.forward(mc.reflection_coefficients(up), 1.0, True, x)
        y_down = mc.forward(mc.reflection_coefficients(down), 1.0, True, x)
        return (y_up - y_down) / (2 * h)

    def compiled_forward():
        return mc.forward(refl, 1.0, True, x)

    def numpy_forward():
        return mc.forward_numpy(refl, 1.0, True, short)

    name = f"imaging: invert {N_CELLS} cells, {DURATION_S:g} s at {FS_HZ:g} Hz"
    return [
        Benchmark(name=name, run=inversion, target_s=60.0, repeat=1),
        Benchmark(
            name=f"imaging: one adjoint gradient, {N_CELLS} cells x {x.size} steps",
            run=adjoint_gradient,
            baseline=fd_column,
            baseline_name=f"central finite differences: one column (2 forward runs) x {N_CELLS}",
            baseline_scale=float(N_CELLS),
            repeat=5,
        ),
        Benchmark(
            name=f"imaging: one forward run, {N_CELLS} cells x {x.size} steps",
            run=compiled_forward,
            baseline=numpy_forward,
            baseline_name=f"the scheme in numpy (loop over steps), 1/{NUMPY_FRACTION} timed "
            f"x{NUMPY_FRACTION}",
            baseline_scale=float(NUMPY_FRACTION),
            repeat=5,
        ),
    ]
