"""Time-domain wave kernel: 120 s of the embedded ``stickslip`` case, torsional.

Jobs (targets from issue 8, real time over the target's factor):

- the whole chain at 30 ft cells: the stiff PI of Fig. 5.9 (Table 5.2's top drive, VFD,
  filters and delays) on the Stribeck bit of Table 5.3 — ≥ 3000× real time (≤ 40 ms);
- the same at 1 m cells — ≥ 100× real time (≤ 1.2 s);
- the 30 ft job with the material damping as relaxation mechanisms (the default) against the
  same with the earlier viscous conversion (no memory torques): the cost of the memory;
- the kernel with a speed-driven top against a NumPy implementation of the same scheme that
  vectorises over the cells and loops over the steps in Python (the way published MATLAB
  models are written) — ≥ 30×. The baseline is timed over 12 s of the 120 s and scaled by 10
  (``baseline_scale``); :func:`numpy_run` reproduces the kernel's bit speed to round-off
  (``python benchmarks/bench_time.py`` prints the difference and the real-time factors);
  both run the viscous conversion, which :func:`numpy_run` mirrors.

Compilation happens in the harness's warm-up call (and is cached on disk by numba).
"""

from __future__ import annotations

import math
import time

import numpy as np

from benchmarks.harness import Benchmark
from drillwave.case import load_case
from drillwave.control.chain import pack_chain
from drillwave.model import build_model
from drillwave.time import BitLaw, run_line, time_line
from drillwave.time.kernel import bit_law_speed

DURATION = 120.0
BASELINE_SHARE = 10  # the NumPy baseline runs DURATION / BASELINE_SHARE and is scaled back
SPEED = 2 * math.pi  # 60 rpm [rad/s]


def _inputs(cell_length_m: float | None, material_damping: str = "relaxation"):
    case = load_case("stickslip")
    model = build_model(case, motion="torsional")
    line = time_line(model, cell_length_m=cell_length_m, material_damping=material_damping)
    rock = case.bit_rock
    law = BitLaw(a=rock.a, b=rock.b, c=rock.c, cutoff_speed_rad_s=rock.cutoff_speed)
    return case, line, law


def _setpoint(line, duration):
    """The case's 1 s ramp to 60 rpm at the chain steps."""
    return SPEED * np.minimum(line.chain_times(duration) / 1.0, 1.0)


def _chain_job(cell_length_m: float | None, material_damping: str = "relaxation"):
    case, line, law = _inputs(cell_length_m, material_damping)
    chain = pack_chain(
        case.top_drive, case.controllers["stiff"], line.chain_dt_s(), line.top_mobility
    )
    setpoint = _setpoint(line, DURATION)

    def run():
        return run_line(
            line, DURATION, top="top_drive", bit=law, chain=chain, setpoint_rad_s=setpoint
        )

    return run


def numpy_run(line, duration: float, law: BitLaw) -> dict:
    """The kernel's scheme in NumPy: waves vectorised over the cells, a Python loop over the
    steps; speed-driven top (the case's ramp), Stribeck bit, wall contacts by the same
    stick-band rule (vectorised). Returns the bit speed and the top torque at every wave step.

    Parameters
    ----------
    line : drillwave.time.TimeLine
        The cells.
    duration : float
        Run length [s].
    law : BitLaw
        The bit law.
    """
    z = np.asarray(line.cell_impedance)
    n = z.size
    dt = line.time_step_s
    steps = line.wave_steps(duration)
    m = line.substeps()
    setpoint = _setpoint(line, duration)[::m]
    zu2, zd2 = 2 * z[:-1], 2 * z[1:]
    z_eff = z[:-1] + z[1:] + line.node_damping[1:-1]
    fs, fk = line.node_static_friction[1:-1], line.node_kinetic_friction[1:-1]
    friction = fs > 0
    vs = line.stick_speed
    mode = np.zeros(n - 1, dtype=int)
    a = np.zeros(n + 1)
    b = np.zeros(n + 1)
    wn, bit_mode = 0.0, 0
    la, lb, lc, cutoff = law.kernel_parameters()
    bit_junction = bit_law_speed.py_func
    z_bit = z[-1] + line.node_damping[-1]
    bit_speed = np.zeros(steps + 1)
    top_torque = np.zeros(steps + 1)
    for step in range(1, steps + 1):
        w0 = setpoint[step]
        ain, bin_ = a[:-2], b[2:]
        d = zu2 * ain + zd2 * bin_
        w = d / z_eff
        if friction.any():
            x = np.abs(d)
            kinetic = np.where(x > fk, (x - fk) / z_eff, 0.0)
            band = (x - fs) / z_eff
            slide = (kinetic > vs) & ((mode == 2) | (band >= vs)) & ~((mode == 0) & (x <= fs))
            slip = ~slide & (x > fs) & ~((mode == 0) & (x <= fs))
            speed = np.where(slide, kinetic, np.where(slip, band, 0.0)) * np.sign(d)
            w = np.where(friction, speed, w)
            mode = np.where(friction, np.where(slide, 2, np.where(slip, 1, 0)), mode)
        a_new = np.empty_like(a)
        b_new = np.empty_like(b)
        a_new[0] = w0 - b[1]
        a_new[1:-1] = w - bin_
        b_new[1:-1] = w - ain
        wn, bit_mode = bit_junction(
            2 * z[-1] * a[-2],
            z_bit,
            la,
            lb,
            lc,
            cutoff,
            line.node_static_friction[-1],
            line.node_kinetic_friction[-1],
            bit_mode,
        )
        b_new[-1] = wn - a[-2]
        a, b = a_new, b_new
        bit_speed[step] = wn
        top_torque[step] = z[0] * (2 * a[0] - w0)
    return {"time_s": np.arange(steps + 1) * dt, "bit_speed": bit_speed, "top_torque": top_torque}


def _speed_jobs():
    _, line, law = _inputs(None, "viscous")  # numpy_run has no relaxation mechanisms
    setpoint = _setpoint(line, DURATION)

    def kernel():
        return run_line(line, DURATION, top="speed", bit=law, setpoint_rad_s=setpoint)

    def baseline():
        return numpy_run(line, DURATION / BASELINE_SHARE, law)

    return kernel, baseline


def benchmarks() -> list[Benchmark]:
    kernel, baseline = _speed_jobs()
    return [
        Benchmark(
            name="time: stickslip 120 s, 30 ft cells, stiff PI chain + bit",
            run=_chain_job(None),
            target_s=DURATION / 3000,
        ),
        Benchmark(
            name="time: stickslip 120 s, 30 ft cells, chain + bit, relaxation damping",
            run=_chain_job(None),
            baseline=_chain_job(None, "viscous"),
            baseline_name="the same with the loss factors as viscous dampers (no memory)",
        ),
        Benchmark(
            name="time: stickslip 120 s, 1 m cells, stiff PI chain + bit",
            run=_chain_job(1.0),
            target_s=DURATION / 100,
            repeat=2,
        ),
        Benchmark(
            name="time: stickslip 120 s, 30 ft cells, speed top + bit",
            run=kernel,
            baseline=baseline,
            baseline_name=f"NumPy over cells, Python over steps ({DURATION / BASELINE_SHARE:g} s "
            f"timed, x{BASELINE_SHARE})",
            baseline_scale=BASELINE_SHARE,
            repeat=5,
        ),
    ]


def _best(fn, repeat=3):
    fn()
    best = math.inf
    for _ in range(repeat):
        start = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - start)
    return best


if __name__ == "__main__":  # the figures of the issue, and the baseline's agreement
    for cell, label in ((None, "30 ft"), (1.0, "1 m")):
        t = _best(_chain_job(cell))
        print(f"whole chain, {label} cells: {t * 1e3:.1f} ms = {DURATION / t:.0f}x real time")
    kernel, baseline = _speed_jobs()
    t_kernel = _best(kernel)
    t_base = _best(baseline, repeat=1) * BASELINE_SHARE
    print(
        f"speed top: kernel {t_kernel * 1e3:.1f} ms, NumPy {t_base:.2f} s: {t_base / t_kernel:.0f}x"
    )
    _, line, law = _inputs(None, "viscous")
    ref = numpy_run(line, 10.0, law)
    run = run_line(
        line,
        10.0,
        top="speed",
        bit=law,
        setpoint_rad_s=_setpoint(line, 10.0),
        output_rate_hz=1 / line.time_step_s,
    )
    k = min(run.n_samples, ref["bit_speed"].size)
    diff = np.max(np.abs(run.bit_speed[:k] - ref["bit_speed"][:k]))
    print(f"kernel vs NumPy over 10 s: max |bit speed difference| {diff:.2e} rad/s")
