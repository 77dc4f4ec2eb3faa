"""Set-point profiles: exact small cases of each kind computed by hand, the noise's RMS and
band (its spectrum), and the set-point file's checks (gaps, missing values, coverage)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from drillwave.case import Setpoint
from drillwave.control.setpoint import band_limited_noise, setpoint_series
from drillwave.errors import InputError

W = 2 * math.pi  # 60 rpm [rad/s]
T = np.array([0.0, 0.5, 1.0, 1.5, 2.0, 3.0])


def _spec(**fields) -> Setpoint:
    return Setpoint.model_validate(fields, context={"units": "si"})


def test_default_is_a_one_second_ramp():
    """No setpoint section: 0 → W over 1 s from t = 0 (the time-series convention)."""
    np.testing.assert_allclose(setpoint_series(None, W, T), W * np.array([0, 0.5, 1, 1, 1, 1]))


def test_step_ramp_lag_sine_exact_values():
    """Hand values: step at 1 s; ramp 2 s from 0.5 s; lag τ = 1 s from 0; sine 0.5 Hz of
    amplitude 1 rad/s on a 1 s ramp (a bare amplitude would be rpm, as every speed)."""
    step = setpoint_series(_spec(kind="step", start=1.0), W, T)
    np.testing.assert_array_equal(step, W * np.array([0, 0, 1, 1, 1, 1]))
    ramp = setpoint_series(_spec(kind="ramp", start=0.5, ramp_time=2.0), W, T)
    np.testing.assert_allclose(ramp, W * np.array([0, 0, 0.25, 0.5, 0.75, 1.0]))
    lag = setpoint_series(_spec(kind="lag", time_constant=1.0), W, T)
    np.testing.assert_allclose(lag, W * (1 - np.exp(-T)), rtol=1e-15)
    sine = setpoint_series(_spec(kind="sine", amplitude="1 rad/s", frequency=0.5), W, T)
    expected = W * np.clip(T, 0, 1) + np.sin(np.pi * T)
    np.testing.assert_allclose(sine, expected, atol=1e-15)


def test_noise_is_band_limited_white_noise_of_the_given_rms():
    """Random-phase multisine: RMS equal to the amplitude over its period, all power inside
    the period band (FFT of the grid series), the same series for the same seed and another
    for another seed."""
    t = np.arange(0.0, 100.0, 0.01)
    noise = band_limited_noise(t, 0.3, 0.5, 5.0, seed=3)
    assert np.sqrt(np.mean(noise**2)) == pytest.approx(0.3, rel=0.02)  # interpolation: 2 %
    spectrum = np.abs(np.fft.rfft(noise)) ** 2
    f = np.fft.rfftfreq(t.size, 0.01)
    inside = (f >= 0.2 * 0.97) & (f <= 2.0 * 1.03)
    assert spectrum[~inside].sum() < 1e-3 * spectrum.sum()
    np.testing.assert_array_equal(noise, band_limited_noise(t, 0.3, 0.5, 5.0, seed=3))
    assert not np.allclose(noise, band_limited_noise(t, 0.3, 0.5, 5.0, seed=4))
    spec = _spec(kind="noise", amplitude="0.3 rad/s", min_period=0.5, max_period=5.0, seed=3)
    series = setpoint_series(spec, W, t)
    assert series[0] == 0.0  # from rest: the noise fades in with the ramp
    np.testing.assert_allclose(series[t >= 1.0], (W + noise)[t >= 1.0])


def _file(tmp_path, text: str, **fields) -> Setpoint:
    path = tmp_path / "sp.csv"
    path.write_text(text)
    return _spec(kind="file", file="sp.csv", **fields)


def test_file_is_interpolated_in_its_unit(tmp_path):
    """A CSV with a header, rpm by default: 0 → 60 rpm over 2 s, linearly interpolated."""
    spec = _file(tmp_path, "time_s,rpm\n0,0\n1,30\n2,60\n3,60\n")
    out = setpoint_series(spec, 0.0, T, base_dir=tmp_path)
    np.testing.assert_allclose(out, W * np.array([0, 0.25, 0.5, 0.75, 1.0, 1.0]), rtol=1e-12)
    spec = _file(tmp_path, "0, 0\n3, 6.0\n", speed_unit="rad/s", max_gap=5.0)
    np.testing.assert_allclose(setpoint_series(spec, 0.0, T, base_dir=tmp_path), 2 * T)


@pytest.mark.parametrize(
    "text,where,words",
    [
        ("t,rpm\n0,0\n1,\n2,60\n3,60\n", "row 3", "gaps"),
        ("t,rpm\n0,0\n1,x\n3,60\n", "row 3", "non-numeric"),
        ("t,rpm\n0,0\n2,30\n1,60\n3,60\n", "row 4", "increase"),
        ("t,rpm\n0,0\n0.5,30\n3,60\n", "row 4", "gap of 2.5 s"),
    ],
)
def test_file_with_gaps_is_refused(tmp_path, text, where, words):
    """A set-point file with a missing value, a non-number, times that go back or a time step
    longer than max_gap (1 s) is an InputError naming the file and the row."""
    spec = _file(tmp_path, text)
    with pytest.raises(InputError) as err:
        setpoint_series(spec, 0.0, T, base_dir=tmp_path)
    assert err.value.file == "sp.csv" and err.value.where == where
    assert words in err.value.message


def test_file_must_cover_the_run(tmp_path):
    """Nothing is assumed beyond the file: a run longer than it is refused."""
    spec = _file(tmp_path, "t,rpm\n0,0\n1,60\n")
    with pytest.raises(InputError) as err:
        setpoint_series(spec, 0.0, T, base_dir=tmp_path)
    assert err.value.where == "setpoint.file" and "covers" in err.value.message
    missing = _spec(kind="file", file="nope.csv")
    with pytest.raises(InputError) as err:
        setpoint_series(missing, 0.0, T, base_dir=tmp_path)
    assert "cannot read" in err.value.message


def test_bad_times_are_refused():
    """Times must be finite, ≥ 0 and non-decreasing."""
    for bad in ([1.0, 0.5], [-1.0, 0.0], [0.0, float("nan")], []):
        with pytest.raises(InputError) as err:
            setpoint_series(None, W, bad)
        assert err.value.parameter == "time_s"
