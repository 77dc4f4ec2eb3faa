"""Stick-slip metrics against exact small cases (closed forms of sampled sines and exponentials)."""

import numpy as np
import pytest

from drillwave.analysis import metrics
from drillwave.errors import InputError

FS = 200.0
T = np.arange(0, 40.0, 1 / FS)


def test_index_of_a_full_stick_slip_cycle_is_one():
    """60 ± 60 rpm: (120 − 0)/(2·60) = 1 exactly (definition)."""
    w = 60 * metrics.RPM * (1 + np.sin(2 * np.pi * 0.5 * T))
    assert metrics.stick_slip_index(w) == pytest.approx(1.0, abs=1e-3)  # sampled extremes
    assert metrics.stick_slip_index(np.full(10, 3.0)) == 0.0
    assert metrics.stick_slip_index(np.zeros(10)) == np.inf  # stuck throughout: the worst


def test_stuck_fraction_counts_samples_below_one_rpm():
    """4 of 10 samples below 1 rpm (one at exactly 1 rpm is not)."""
    w = np.array([0, 0.5, -0.9, 0.99, 1.0, 2, 3, 4, 5, 6]) * metrics.RPM
    assert metrics.stuck_fraction(w) == pytest.approx(0.4)


def test_dominant_frequency_off_bin():
    """A 0.37 Hz sine over 40 s (bins of 0.025 Hz, 0.37 between two): within 0.2 % after the
    parabolic refinement (Hann main lobe, refinement error a small fraction of a bin)."""
    f = metrics.dominant_frequency_hz(T, 3 + np.sin(2 * np.pi * 0.37 * T))
    assert f == pytest.approx(0.37, rel=2e-3)
    assert metrics.dominant_frequency_hz(T, np.full(T.size, 2.0)) is None


def test_decay_time_of_a_damped_sine():
    """exp(−t/3)·sin(2πt): envelope time constant 3 s; peaks of |x| sit slightly off the
    envelope's tangent points (by the phase of the sine), hence 2 %."""
    x = 10 + np.exp(-T / 3.0) * np.sin(2 * np.pi * 1.0 * T)
    assert metrics.decay_time_s(T, x) == pytest.approx(3.0, rel=0.02)


def test_sustained_oscillation_has_no_decay_time():
    assert metrics.decay_time_s(T, np.sin(2 * np.pi * 0.3 * T)) is None


def test_rms_above_one_hz_by_parseval():
    """0.5 Hz of amplitude 1 and 5 Hz of amplitude 2, whole cycles: RMS above 1 Hz is 2/√2."""
    x = 100 + np.sin(2 * np.pi * 0.5 * T) + 2 * np.sin(2 * np.pi * 5 * T)
    assert metrics.rms_above_hz(T, x) == pytest.approx(2 / np.sqrt(2), rel=1e-10)
    assert metrics.rms_above_hz(T, x, cutoff_hz=0.0) == pytest.approx(np.sqrt(0.5 + 2.0), rel=1e-10)


def test_default_window_is_the_last_quarter():
    mask = metrics.window_mask(T)
    assert T[mask][0] == pytest.approx(30.0, abs=1 / FS)
    assert T[mask][-1] == T[-1]


def test_metrics_gathered_over_a_window():
    w = 60 * metrics.RPM * (1 + np.sin(2 * np.pi * 0.5 * T))
    m = metrics.stick_slip_metrics(T, w, vfd_torque_nm=np.sin(2 * np.pi * 5 * T), window_s=(10, 20))
    assert m.window_s == pytest.approx((10.0, 20.0), abs=1 / FS)
    assert m.dominant_frequency_hz == pytest.approx(0.5, rel=1e-2)
    assert m.vfd_torque_rms_above_1hz_nm == pytest.approx(1 / np.sqrt(2), rel=1e-2)
    assert set(m.to_json()) >= {
        "stick_slip_index",
        "stuck_fraction",
        "dominant_frequency_hz",
        "vfd_torque_rms_above_1hz_nm",
    }


@pytest.mark.parametrize("window", [(20, 10), (-5, 10), (0, 1e3), ("a", 2), (5,)], ids=str)
def test_bad_windows_are_refused(window):
    with pytest.raises(InputError) as info:
        metrics.window_mask(T, window)
    assert info.value.parameter == "window_s"


def test_uneven_or_non_finite_series_are_refused():
    with pytest.raises(InputError):
        metrics.rms_above_hz(np.array([0, 1, 3.0]), np.ones(3))
    with pytest.raises(InputError):
        metrics.stick_slip_index([1.0, np.nan])
