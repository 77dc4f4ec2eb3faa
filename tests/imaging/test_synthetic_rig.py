"""The rig of Shor (2016) §6.5.3 as a synthetic record, and the SYNTHETIC registry.

Independent sources: the quasi-static wind-up of a string clamped at the bit (torque = the
series torsional stiffness Σ(L/GJ)⁻¹ times the twist, GJ = Z c per section), Newton's law for
the top drive (VFD torque − pipe torque = J dω/dt, eq. 6.10) and the case file's geometry.
"""

from __future__ import annotations

import numpy as np
import pytest

from drillwave.errors import InputError
from drillwave.imaging.record import Record
from drillwave.imaging.synthetic import SYNTHETIC, synthetic
from drillwave.imaging.synthetic_rig import rig, startup_case

FT = 0.3048


IN = 0.0254


@pytest.fixture(scope="module")
def startup():
    return rig("startup")


@pytest.fixture(scope="module")
def stickslip_startup():
    return rig("startup", case="stickslip")


def _polar(od_in, id_in):
    return np.pi / 32 * ((od_in * IN) ** 4 - (id_in * IN) ** 4)


def test_startup_default_is_the_t700_like_land_well(startup):
    truth = startup.truth
    # STARTUP_CASE: 2880 m of 5 in x 4.276 in pipe, 140 m of 5 x 3 in HWDP, 180 m of
    # 6.5 x 2.8125 in collars to 3200 m; one steel, so the impedance ratios are the polar
    # moments' ratios (closed form J = π/32 (OD⁴ − ID⁴))
    np.testing.assert_allclose(truth["features_m"], [2880.0, 3020.0, 3200.0], atol=1e-6)
    assert truth["length_m"] == pytest.approx(3200.0)
    assert truth["bha_top_m"] == pytest.approx(3020.0)
    pipe = _polar(5, 4.276)
    np.testing.assert_allclose(
        truth["impedance_relative"], [1.0, _polar(5, 3) / pipe, _polar(6.5, 2.8125) / pipe]
    )
    # the Table 5.2 top drive and the stiff PI of the stickslip case
    assert truth["top_drive_inertia_kg_m2"] == pytest.approx(1200.0)
    assert truth["controller"] == "stiff" and truth["case"] == "rig-startup"
    assert truth["bit"] == "fixed" and truth["excitation"] == "startup"
    assert startup.fs_hz == pytest.approx(100.0)
    assert startup.duration_s == pytest.approx(10.0)
    assert startup.source == "<synthetic:rig-startup>"
    # the collars span 2.8 resolvable sizes of the 100 Hz log (2cΔt = 63.6 m, eq. 6.8)
    assert (truth["length_m"] - truth["bha_top_m"]) / truth["sampling_resolution_m"] > 2.5
    assert startup_case().name == "rig-startup"


def test_startup_truth_is_the_stickslip_string(stickslip_startup):
    truth = stickslip_startup.truth
    # stickslip.yaml: 4000 ft HWDP, 800 ft of 6 in pipe, 200 ft of collars to 5000 ft
    assert truth["length_m"] == pytest.approx(5000 * FT)
    assert truth["bha_top_m"] == pytest.approx(4800 * FT)
    np.testing.assert_allclose(truth["features_m"], [4000 * FT, 4800 * FT, 5000 * FT], atol=1e-6)
    assert truth["impedance_relative"][0] == 1.0 and truth["impedance_relative"][2] > 20
    assert truth["case"] == "stickslip" and truth["bit"] == "fixed"


@pytest.mark.parametrize(
    ("which", "case", "loss_factors", "shortfall"),
    [
        ("startup", None, [0.002] * 3, 0.0027),
        ("stickslip_startup", "stickslip", [0.01, 0.02, 0.1], 0.028),
    ],
)
def test_truth_travel_times_are_the_lines(which, case, loss_factors, shortfall, request):
    """The truth's travel times are the line's cells (drillwave.time cuts each section at
    the unrelaxed speed √(G_U/G) c of its relaxation mechanisms), not the case's L/c: the
    record's echoes run on them. Independent sources: the relaxation fit's own unrelaxed
    ratio (drillwave.time.relaxation.fit_relaxation at the line's reference frequency) and
    Σ L/c from the truth's section ends and speed."""
    from drillwave.model import build_model
    from drillwave.time import time_line
    from drillwave.time.relaxation import fit_relaxation

    truth = request.getfixturevalue(which).truth
    line = time_line(build_model(startup_case() if case is None else case, motion="torsional"))
    c = truth["wave_speed_m_s"]
    lengths = np.diff([0.0, *truth["section_ends_m"]])
    assert truth["nominal_travel_time_s"] == pytest.approx(np.sum(lengths) / c)  # one steel
    assert truth["travel_time_s"] == pytest.approx(line.travel_time_s)
    assert truth["travel_time_s"] == pytest.approx(truth["features_travel_time_s"][-1])
    times = np.diff([0.0, *truth["features_travel_time_s"]])
    np.testing.assert_allclose(truth["line_wave_speed_m_s"], lengths / times)
    ratios = [
        fit_relaxation(eta, reference_hz=line.damping_frequency_hz).unrelaxed_ratio
        for eta in loss_factors
    ]
    unrelaxed = np.sum(lengths / (c * np.sqrt(ratios)))
    # every section end is put within half a wave step of its unrelaxed time, so the bit too
    assert truth["travel_time_s"] == pytest.approx(unrelaxed, abs=line.time_step_s / 2)
    # measured: the start-up string's line 0.27 % faster than L/c, stickslip's 2.8 %
    measured = 1 - truth["travel_time_s"] / truth["nominal_travel_time_s"]
    assert measured == pytest.approx(shortfall, abs=0.001)


def test_startup_winds_the_stuck_string_up_quasi_statically(startup):
    truth = startup.truth
    lengths = np.diff([0.0, *truth["section_ends_m"]])
    gj = np.asarray(truth["impedance_n_m_s_rad"]) * truth["wave_speed_m_s"]  # Z c = G J
    stiffness = 1.0 / np.sum(lengths / gj)
    twist = np.cumsum(startup.input) / startup.fs_hz
    late = startup.time_s > 6.0
    # the fixed-fixed modes (0.5 Hz and up) ring about K θ; over 4 s they average to within
    # 5 % (measured 0.1 %)
    pipe = truth["pipe_torque_nm"][late]
    assert np.mean(pipe) == pytest.approx(stiffness * np.mean(twist[late]), rel=0.05)
    # the set point reaches the case's 60 rpm after the 1.5 s ramp that starts at 1 s
    assert np.mean(startup.input[startup.time_s > 4.0]) == pytest.approx(2 * np.pi, rel=0.01)
    assert np.all(startup.input[startup.time_s < 1.0] == 0.0)


def test_vfd_torque_carries_the_top_drive_inertia(startup):
    """Eq. 6.10: τ_vfd − τ_pipe = J_td dω/dt (Table 5.2's top drive has no friction), so its
    integral over the ramp is J_td Δω."""
    truth = startup.truth
    difference = startup.output - truth["pipe_torque_nm"]
    window = startup.time_s <= 5.0
    integral = np.trapezoid(difference[window], startup.time_s[window])
    change = startup.input[window][-1] - startup.input[0]
    # 100 Hz samples of a torque that the PI and VFD smooth: trapezoid error well below 3 %
    assert integral == pytest.approx(truth["top_drive_inertia_kg_m2"] * change, rel=0.03)


def test_white_noise_rides_on_the_case_speed_and_is_seeded():
    a = rig("white_noise", duration_s=20.0, settle_s=10.0, seed=2)
    b = rig("white_noise", duration_s=20.0, settle_s=10.0, seed=2)
    c = rig("white_noise", duration_s=20.0, settle_s=10.0, seed=3)
    np.testing.assert_array_equal(a.output, b.output)
    assert not np.array_equal(a.input, c.input)
    setpoint = a.truth["setpoint_rad_s"]
    rpm = 2 * np.pi / 60
    np.testing.assert_allclose(np.unique(np.round(setpoint[1:] / rpm, 6)), [58.0, 62.0])
    assert np.mean(a.input) == pytest.approx(60 * rpm, rel=0.01)  # the PI holds the mean
    assert a.truth["bit"] == "free" and a.output_name == "vfd_torque"


def test_square_wave_and_pipe_torque():
    rec = rig("square", duration_s=12.0, settle_s=10.0, period_s=4.0, torque="pipe")
    rpm = 2 * np.pi / 60
    setpoint = rec.truth["setpoint_rad_s"]
    # ± 2 rpm about 60 rpm, 2 s at each level
    assert np.mean(setpoint[rec.time_s < 1.99]) == pytest.approx(62 * rpm)
    assert np.mean(setpoint[(rec.time_s > 2.01) & (rec.time_s < 3.99)]) == pytest.approx(58 * rpm)
    np.testing.assert_array_equal(rec.output, rec.truth["pipe_torque_nm"])
    assert rec.output_name == "pipe_torque"


def test_registry_names_and_records():
    assert set(SYNTHETIC) == {
        "beam-axial",
        "beam-flexural",
        "laboratory",
        "rig-noise",
        "rig-square",
        "rig-startup",
    }
    rec = synthetic("beam-axial", seed=1)
    assert isinstance(rec, Record) and rec.source == "<synthetic:beam-axial>"
    assert synthetic("rig-startup").source == "<synthetic:rig-startup>"
    with pytest.raises(InputError) as err:
        synthetic("laboratory", case="stickslip")
    assert err.value.parameter == "case"
    with pytest.raises(InputError) as err:
        synthetic("zebra")
    assert err.value.parameter == "name"


@pytest.mark.parametrize(
    ("kwargs", "parameter"),
    [
        ({"excitation": "sine"}, "excitation"),
        ({"case": 3}, "case"),
        ({"duration_s": -1.0}, "duration_s"),
        ({"fs_hz": 50.0}, "fs_hz"),
        ({"seed": -2}, "seed"),
        ({"noise_std": -1.0}, "noise_std"),
        ({"amplitude_rpm": 0.0}, "amplitude_rpm"),
        ({"period_range_s": (1.0, 0.5)}, "period_range_s"),
        ({"period_s": 0.0}, "period_s"),
        ({"ramp_s": -1.0}, "ramp_s"),
        ({"settle_s": -1.0}, "settle_s"),
        ({"torque": "motor"}, "torque"),
    ],
)
def test_bad_arguments_name_their_parameter(kwargs, parameter):
    with pytest.raises(InputError) as err:
        rig(**{"duration_s": 1.0, **kwargs})
    assert err.value.parameter == parameter
