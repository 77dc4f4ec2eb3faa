"""Tuning a PI at a frequency against Shor (2016) Fig. 5.10 and 5.12–5.13's gains."""

from __future__ import annotations

import math

import pytest

from drillwave.control.tuning import first_torsional_mode_hz, tune_pi
from drillwave.errors import InputError


def test_fig_5_10_gains_share_the_zero_at_1_56_rad_s():
    """Fig. 5.10: 1350/2107.6875 and 850/1327.0625 have ki/kp = 1.56125 rad/s (0.2485 Hz):
    tuning kp = 1350 and 850 there reproduces both ki to the printed digits (1e-9)."""
    frequency = 1.56125 / (2 * math.pi)
    assert tune_pi(frequency_hz=frequency, kp=1350.0).ki == pytest.approx(2107.6875, rel=1e-9)
    assert tune_pi(frequency_hz=frequency, kp=850.0).ki == pytest.approx(1327.0625, rel=1e-9)


def test_modified_tuning_of_fig_5_12_is_at_1_25_rad_s():
    """Fig. 5.12–5.13: 850/1061.65 is the zero at 1.249 rad/s (0.199 Hz)."""
    tuned = tune_pi(frequency_hz=1061.65 / 850.0 / (2 * math.pi), kp=850.0)
    assert tuned.ki == pytest.approx(1061.65, rel=1e-12)
    assert tuned.zero_rad_s == pytest.approx(1.249, abs=1e-3)
    assert tuned.as_spec() == {"kind": "pi", "kp": 850.0, "ki": pytest.approx(1061.65)}


def test_first_mode_of_the_stickslip_string_is_near_the_dissertations_tuning():
    """The transfer-matrix model's first torsional mode of the stickslip string (fixed top,
    free bit, 5000 ft) is 0.282 Hz; the dissertation tuned at 0.2485 Hz (ki/kp of Fig. 5.10),
    which its text calls roughly one over the travel time: the two agree within 15 % (the
    dissertation does not say how it obtained its frequency). The default kp is 4 Z =
    877 N·m·s/rad, within 4 % of Fig. 5.10b's 850."""
    mode = first_torsional_mode_hz("stickslip")
    assert mode == pytest.approx(0.2822, abs=5e-4)
    assert abs(mode / 0.2485 - 1) < 0.15
    tuned = tune_pi("stickslip")
    assert tuned.frequency_hz == mode
    assert tuned.kp == pytest.approx(850.0, rel=0.04)
    assert tuned.ki == pytest.approx(tuned.kp * 2 * math.pi * mode)
    assert "first torsional mode" in tuned.frequency_source


def test_tuning_follows_the_bit_depth():
    """A shallower bit (3000 ft) has a higher first mode: the tuned zero moves up."""
    deep = tune_pi("stickslip")
    shallow = tune_pi("stickslip", bit_depth_m=3000 * 0.3048)
    assert shallow.frequency_hz > 1.3 * deep.frequency_hz


def test_tuning_errors_name_the_parameter():
    """Without a case both values are needed; a frequency must be positive."""
    with pytest.raises(InputError) as err:
        tune_pi(frequency_hz=0.25)
    assert err.value.parameter == "case_or_model"
    with pytest.raises(InputError) as err:
        tune_pi("stickslip", frequency_hz=-1.0)
    assert err.value.parameter == "frequency_hz"
