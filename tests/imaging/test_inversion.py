"""Impedance inversion with Drumheller's mass-coordinate wave equation (Shor 2016 §6.4.3.1).

Sources, each independent of the code under test:

- the closed-form reflection of one impedance step: a speed step at the top returns a torque
  wave of relative amplitude ``(Z2 − Z1)/(Z1 + Z2)`` at ``2 L1 / c`` (d'Alembert);
- a second implementation of the scheme in plain numpy (:func:`forward_numpy`);
- central finite differences of the objective for the adjoint gradient (the right use of FD:
  a small problem);
- noise-free synthetic records from drillwave's time-domain characteristics solver
  (:func:`drillwave.time.run_line`, a pipe + collar string built from a case) and from
  the synthetic laboratory string (:func:`laboratory_string`, §6.5.2), whose
  truth gives the impedances and the step location.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.signal import butter, sosfiltfilt

from drillwave.errors import InputError
from drillwave.imaging import mass_coordinate as mc
from drillwave.imaging.inversion import find_steps, invert_impedance
from drillwave.imaging.inversion_fit import _Problem
from drillwave.imaging.record import record
from drillwave.model import build_model
from drillwave.time import run_line, time_line

PIPE = (0.127, 0.1086)  # 5 in drill pipe OD, ID [m]
COLLAR = (0.1651, 0.0714)  # 6.5 in collar [m]
PIPE_M, TOTAL_M = 4500.0, 5750.0
FS = 125.0
BAND_HZ = 10.0


def _polar(od, id_):
    return math.pi / 32 * (od**4 - id_**4)


def _pipe_collar(case_factory, bit, duration):
    """A lossless 4500 m pipe + 1250 m collar string driven by a band-limited white-noise speed
    (Gaussian noise through a 4th-order 10 Hz Butterworth, ±2 rpm scale), computed by run_line
    at 10 m cells and logged at 125 Hz: (record, wave speed, collar/pipe impedance ratio)."""
    string = [
        {"kind": "drill_pipe", "length": PIPE_M, "od": PIPE[0], "id": PIPE[1]},
        {"kind": "collar", "length": TOTAL_M - PIPE_M, "od": COLLAR[0], "id": COLLAR[1]},
        {"kind": "bit", "od": 0.2159},
    ]
    case = case_factory(length=TOTAL_M, loss_factor=0.0, extra={"string": string})
    line = time_line(build_model(case, motion="torsional"), cell_length_m=10.0)
    rng = np.random.default_rng(0)
    fine = 1000.0
    t_fine = np.arange(0.0, duration + 1.0, 1.0 / fine)
    noise = sosfiltfilt(butter(4, BAND_HZ, fs=fine, output="sos"), rng.normal(size=t_fine.size))
    noise *= (2.0 * 2 * math.pi / 60) / (3 * np.std(noise))
    noise -= noise[0]
    times = line.chain_times(duration, line.chain_dt_s())
    run = run_line(
        line,
        duration,
        top="speed",
        bit=bit,
        setpoint_rad_s=np.interp(times, t_fine, noise),
        output_rate_hz=FS,
    )
    speed = PIPE_M / line.sections[0].travel_time_s
    ratio = line.sections[1].impedance / line.sections[0].impedance
    return record(run.time_s, run.top_speed, run.top_torque_nm, source="<test>"), speed, ratio


@pytest.fixture(scope="module")
def pipe_collar_record(uniform_pipe_case):
    """20 s of the pipe + collar string with a free bit."""
    return _pipe_collar(uniform_pipe_case, "free", 20.0)


def test_forward_reflects_one_impedance_step_as_the_closed_form():
    """A unit speed step into cells 0..n1-1 of Z1 then Z2: the top torque is Z1 until the
    reflection returns 2 n1 steps (2 L1/c) later, then Z1 (1 + 2R), R = (Z2 − Z1)/(Z1 + Z2)
    (the reflected torque wave doubled at the speed-held top), until the bottom echo. The
    scheme is exact at CFL = 1: 1e-12 (round-off)."""
    n1, n = 30, 50
    for z2 in (3.0, 0.25):
        theta = np.where(np.arange(n) < n1, 0.0, math.log(z2))
        x = np.ones(2 * n + 5)
        x[0] = 0.0
        y = mc.forward(mc.reflection_coefficients(theta), 1.0, True, x)
        reflection = (z2 - 1.0) / (1.0 + z2)
        # the step enters at step 1; its reflection is back 2 n1 steps (2 L1 / c) later
        np.testing.assert_allclose(y[1 : 2 * n1 + 1], 1.0, atol=1e-12)
        np.testing.assert_allclose(y[2 * n1 + 1 : 2 * n + 1], 1.0 + 2.0 * reflection, atol=1e-12)
        assert (y[2 * n1 + 1] - 1.0) / 2.0 == pytest.approx(reflection, abs=1e-12)


def test_forward_matches_an_independent_numpy_scheme():
    """The compiled kernel against forward_numpy (same equations, written vectorised): random
    impedances, damped and lossless, both ends; round-off only (1e-12 relative)."""
    rng = np.random.default_rng(3)
    theta = np.concatenate([[0.0], rng.normal(0, 0.5, 39)])
    x = rng.normal(size=500)
    for kappa in (1.0, 0.98):
        for free in (True, False):
            refl = mc.reflection_coefficients(theta)
            expected = mc.forward_numpy(refl, kappa, free, x)
            got = mc.forward(refl, kappa, free, x)
            np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-12 * np.abs(x).max())


def test_damped_line_decays_at_the_stated_rate():
    """A uniform damped line with a fixed bottom, kicked by one speed pulse: the wave meets the
    N − 1 damped interior nodes twice per round trip and keeps κ = 1/(1 + γτ) at each, so
    the first echo is −κ^(2(N−1)) of the pulse, up to the paths that reflect twice off the
    dampers (each −γτ) and off the held top and arrive at the same step: O(N (γτ)²) = 2e-5
    here, tolerance 1e-4. That is the continuous e^(−γ 2Nτ) up to the two end half-cells,
    e^(±2γτ): tolerance 2.5 γτ."""
    n, gamma_tau = 20, 1e-3
    kappa = 1.0 / (1.0 + gamma_tau)
    x = np.zeros(200)
    x[1] = 1.0
    y = mc.forward(np.zeros(n + 1), kappa, False, x)
    echo = -y[1 + 2 * n] / 2.0  # the top reads x − 2β: the returning wave is −y/2
    assert echo == pytest.approx(-(kappa ** (2 * (n - 1))), rel=1e-4)
    assert echo == pytest.approx(-math.exp(-gamma_tau * 2 * n), rel=2.5 * gamma_tau)


@pytest.mark.parametrize("bottom", ["free", "fixed"])
@pytest.mark.parametrize("hold", ["linear", "previous"])
def test_adjoint_gradient_matches_finite_differences(bottom, hold):
    """The whole objective (interpolation to the steps and back, the closed-form scale and
    offset, TV regularisation, the decay parameter) differentiated by the adjoint against
    central differences (h = 1e-6: truncation ~1e-12, round-off ~1e-10) on 12 cells and 200
    samples whose sample interval is not a multiple of the cell's travel time: 1e-6 relative
    (the issue's), on the largest component."""
    rng = np.random.default_rng(5)
    n, m = 12, 200
    t = np.arange(m) * 0.01
    x = np.cumsum(rng.normal(size=m)) * 0.01
    y = rng.normal(size=m) * 50.0
    free = np.ones(n, dtype=bool)
    free[0] = False
    problem = _Problem(t, x - x[0], y, 0.0137, n, bottom, None, "tv", free, 1.0, hold)
    problem.weight = 0.3
    p = np.concatenate([rng.normal(0, 0.4, n - 1), [0.3]])
    value, grad = problem.evaluate(p, True)
    fd = np.zeros_like(p)
    h = 1e-6
    for i in range(p.size):
        up, down = p.copy(), p.copy()
        up[i] += h
        down[i] -= h
        fd[i] = (problem.evaluate(up, True)[0] - problem.evaluate(down, True)[0]) / (2 * h)
    assert np.max(np.abs(grad - fd)) <= 1e-6 * np.max(np.abs(fd))


def test_inversion_recovers_pipe_and_collars_from_the_characteristics_solver(pipe_collar_record):
    """Noise-free run_line data, the length known: the collar/pipe impedance ratio within 20 %
    (the issue's) and the step within the resolution limit max(2cΔt, c/(2B)) = max(2·3178·0.008,
    3178/20) = 159 m one-way (B = 10 Hz, the input's band)."""
    rec, speed, ratio = pipe_collar_record
    inv = invert_impedance(rec, wave_speed_m_s=speed, length_m=TOTAL_M)
    resolution = max(2 * speed / FS, speed / (2 * BAND_HZ))
    assert resolution == pytest.approx(158.9, abs=0.1)
    z, d = inv.impedance_relative, inv.distance_m
    found = np.median(z[(d > PIPE_M + resolution) & (d < TOTAL_M)]) / np.median(z[d < PIPE_M])
    assert found == pytest.approx(ratio, rel=0.2)
    main = inv.steps_m[np.argmax(np.abs(np.log(inv.step_ratios)))]
    assert abs(main - PIPE_M) <= resolution
    assert inv.converged
    assert inv.misfit_history_nm[-1] < 0.05 * inv.misfit_history_nm[0]


@pytest.fixture(scope="module")
def laboratory():
    """40 s of the synthetic laboratory string, noise-free."""
    from drillwave.imaging.synthetic_string import laboratory_string

    return laboratory_string(duration_s=40.0)


def test_fixed_bottom_inversion_of_a_stuck_bit(uniform_pipe_case):
    """The same string with the bit held (run_line bit='fixed', the start of rotation of
    §6.5.3.2), 15 s, inverted with bottom='fixed' and the length known: the ratio within 20 %
    and the step within the resolution limit, 159 m as above."""
    rec, speed, ratio = _pipe_collar(uniform_pipe_case, "fixed", 15.0)
    inv = invert_impedance(rec, wave_speed_m_s=speed, length_m=TOTAL_M, bottom="fixed")
    resolution = max(2 * speed / FS, speed / (2 * BAND_HZ))
    z, d = inv.impedance_relative, inv.distance_m
    found = np.median(z[(d > PIPE_M + resolution) & (d < TOTAL_M)]) / np.median(z[d < PIPE_M])
    assert found == pytest.approx(ratio, rel=0.2)
    main = inv.steps_m[np.argmax(np.abs(np.log(inv.step_ratios)))]
    assert abs(main - PIPE_M) <= resolution
    # the free-bottom model cannot fit a held bit as well
    wrong = invert_impedance(rec, wave_speed_m_s=speed, length_m=TOTAL_M, bottom="free")
    assert inv.relative_misfit < wrong.relative_misfit


def test_inversion_of_the_laboratory_string(laboratory):
    """the synthetic laboratory string (§6.5.2: 4500 m pipe, collars to 5750 m, ±2 rpm
    telegraph speed logged at 125 Hz, waves losing half their amplitude per round trip), 40 s
    noise-free, length known, its held set point read as held, the decay fitted: the
    impedance ratio within 20 %, the BHA top within the truth's resolution limit (188 m at
    8.5 Hz), the decay rate within 10 % (its damper is the model's, lumped on other cells)."""
    rec = laboratory
    truth = rec.truth
    inv = invert_impedance(
        rec,
        wave_speed_m_s=truth["wave_speed_m_s"],
        length_m=truth["length_m"],
        input_hold="previous",
        fit_decay=True,
    )
    z, d = inv.impedance_relative, inv.distance_m
    resolution = truth["resolution_m"]
    assert resolution == pytest.approx(188.4, abs=0.1)
    bha = truth["bha_top_m"]
    found = np.median(z[(d > bha + resolution) & (d < truth["length_m"])]) / np.median(z[d < bha])
    assert found == pytest.approx(truth["impedance_relative"][1], rel=0.2)
    main = inv.steps_m[np.argmax(np.abs(np.log(inv.step_ratios)))]
    assert abs(main - bha) <= resolution
    assert inv.decay_rate_1_s == pytest.approx(truth["decay_rate_1_s"], rel=0.1)
    assert inv.impedance_scale == pytest.approx(truth["impedance_n_m_s_rad"][0], rel=0.2)


def test_laboratory_string_with_measurement_noise():
    """The laboratory string with white noise of 50 N·m on the torque (its signal's standard
    deviation is about 125 N·m), 40 s, length known: the ratio still within 20 % and the BHA
    top within the resolution limit (188 m). The weight rule does not know the noise: at
    200 N·m spurious steps appear (docs/models/imaging.md, Limits)."""
    from drillwave.imaging.synthetic_string import laboratory_string

    rec = laboratory_string(duration_s=40.0, noise_std=50.0)
    truth = rec.truth
    inv = invert_impedance(
        rec,
        wave_speed_m_s=truth["wave_speed_m_s"],
        length_m=truth["length_m"],
        input_hold="previous",
        fit_decay=True,
    )
    z, d = inv.impedance_relative, inv.distance_m
    bha, resolution = truth["bha_top_m"], truth["resolution_m"]
    found = np.median(z[(d > bha + resolution) & (d < truth["length_m"])]) / np.median(z[d < bha])
    assert found == pytest.approx(truth["impedance_relative"][1], rel=0.2)
    main = inv.steps_m[np.argmax(np.abs(np.log(inv.step_ratios)))]
    assert abs(main - bha) <= resolution


def test_without_a_length_prior_the_bit_shows_as_a_free_end(laboratory):
    """The same record, the model run on to 250 cells (6405 m) past the bit: the BHA top is
    the strongest rise and the bit the strongest fall of the map (the cells beyond a free end
    sink towards the lower bound), each within the truth's resolution limit (188 m)."""
    truth = laboratory.truth
    inv = invert_impedance(
        laboratory,
        wave_speed_m_s=truth["wave_speed_m_s"],
        n_cells=250,
        input_hold="previous",
        fit_decay=True,
    )
    assert inv.length_m > truth["length_m"] + truth["resolution_m"]
    ratios = inv.step_ratios
    rise, fall = inv.steps_m[np.argmax(ratios)], inv.steps_m[np.argmin(ratios)]
    assert abs(rise - truth["bha_top_m"]) <= truth["resolution_m"]
    assert abs(fall - truth["bit_m"]) <= truth["resolution_m"]


def test_find_steps_locates_a_smeared_step():
    """A step of ln 4 spread over three interfaces at 95, 100 and 105 m (weights 1:2:1): one
    step at their weighted mean, 100 m, ratio 4; a 10 % wiggle is not a step."""
    theta = np.zeros(30)
    theta[20:] = math.log(4.0)
    theta[19] = math.log(4.0) * 0.25
    theta[20] = math.log(4.0) * 0.75
    theta[5:8] += math.log(1.1)
    interfaces = 5.0 * (np.arange(29) + 1)  # interface k, between cells k and k + 1
    steps, ratios = find_steps(interfaces, theta)
    assert steps.size == 1
    assert steps[0] == pytest.approx(100.0)
    assert ratios[0] == pytest.approx(4.0)


def _small_record(duration=4.0):
    t = np.arange(0.0, duration, 1.0 / FS)
    speed = np.sin(2 * np.pi * 1.3 * t) * (1 - np.exp(-t))
    return record(t, speed, 300.0 * speed + np.cos(t), source="<small>")


def test_result_protocol():
    """JSON (SI keys, the map one-way from the sensor), DataFrame, summary and figure."""
    pytest.importorskip("matplotlib")
    import matplotlib

    matplotlib.use("Agg")
    inv = invert_impedance(
        _small_record(), wave_speed_m_s=3200.0, n_cells=10, cell_length_m=100.0, max_iterations=5
    )
    data = inv.to_json()
    assert data["distance_m"] == pytest.approx((np.arange(10) + 0.5) * 100.0)
    assert data["impedance_relative"][0] == 1.0
    assert {"features_m", "misfit_history_n_m", "n_iterations", "converged", "warnings"} <= set(
        data
    )
    frame = inv.to_dataframe()
    assert list(frame.columns) == ["distance_m", "impedance_relative", "impedance_n_m_s_per_rad"]
    assert "impedance inversion: 10 cells" in inv.summary()
    assert len(inv.plot().axes) == 2


@pytest.mark.parametrize(
    ("kwargs", "parameter"),
    [
        ({}, "wave_speed_m_s"),
        ({"wave_speed_m_s": -1.0}, "wave_speed_m_s"),
        ({"wave_speed_m_s": 3200.0, "n_cells": 1}, "n_cells"),
        ({"wave_speed_m_s": 3200.0, "n_cells": 2.5}, "n_cells"),
        ({"wave_speed_m_s": 3200.0}, "length_m"),
        ({"wave_speed_m_s": 3200.0, "length_m": 5750.0}, "record"),
        ({"wave_speed_m_s": 3200.0, "n_cells": 10, "bottom": "stuck"}, "bottom"),
        ({"wave_speed_m_s": 3200.0, "n_cells": 10, "regularisation": "l1"}, "regularisation"),
        ({"wave_speed_m_s": 3200.0, "n_cells": 10, "bounds": (1.5, 2.0)}, "bounds"),
        ({"wave_speed_m_s": 3200.0, "n_cells": 10, "input_hold": "cubic"}, "input_hold"),
        ({"wave_speed_m_s": 3200.0, "n_cells": 10, "max_iterations": 0}, "max_iterations"),
        (
            {"wave_speed_m_s": 3200.0, "length_m": 1000.0, "n_cells": 10, "cell_length_m": 50.0},
            "cell_length_m",
        ),
    ],
)
def test_bad_input_names_the_parameter(kwargs, parameter):
    """No or a bad wave speed, n_cells < 2 or not whole, no extent of the model, a record (1 s)
    shorter than the 5750 m model's two-way time (3.6 s), unknown choices, bad bounds,
    contradicting grid arguments: each an InputError naming its parameter."""
    rec = _small_record(1.0 if parameter == "record" else 4.0)
    with pytest.raises(InputError) as info:
        invert_impedance(rec, **kwargs)
    assert info.value.parameter == parameter


def test_record_must_be_a_record():
    """Anything but a Record is refused, naming record."""
    with pytest.raises(InputError) as info:
        invert_impedance({"time_s": [0, 1]}, wave_speed_m_s=3200.0, n_cells=4)
    assert info.value.parameter == "record"
