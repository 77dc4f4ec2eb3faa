"""The findings the summaries carry: critical speeds, safe windows, peaks, assumptions.

Sources:
- Shor (2016) eq. 4.15: a bit with ``lobes`` cones excites the string at ``lobes × bit
  speed``, so a mode of frequency ``f`` is critical at ``60 f / lobes`` rpm of bit speed;
- the natural frequencies from the modes analysis (root finding on the characteristic
  function, itself checked against eq. 4.14 in test_modes.py), not from the bounce code;
- the bounce diagram's own windows (the safe windows are their complement in the range);
- the map's own rows (the strongest peak is the row's largest interior maximum).
Tolerances: 1e-9 relative for speeds computed two ways from the same roots (root-finding
tolerance), exact for interval arithmetic.
"""

from __future__ import annotations

import numpy as np
import pytest

import drillwave as dw
from drillwave.analysis.bounce import complement_of_intervals


def test_modes_give_critical_speeds_of_the_lobes(vibounce_case):
    result = dw.modes(vibounce_case)
    np.testing.assert_allclose(
        result.critical_speeds_rpm(), 60.0 * result.frequencies_hz / 3, rtol=1e-15
    )
    lines = result.summary().splitlines()
    assert lines[0] == (
        "vibounce: axial natural frequencies [Hz], top rig, bit rock, bit at 8487.2 ft"
    )
    assert lines[1] == "  damped peaks of the mobility at the bit; damping: constant 50 N·s/m²"
    speeds = ", ".join(f"{v:.0f}" for v in result.critical_speeds_rpm())
    assert f"  critical surface speeds: {speeds} rpm" in result.summary()
    assert result.to_json()["critical_speed_rpm"] == pytest.approx(
        list(result.critical_speeds_rpm())
    )
    # a bit without lobes has no critical speeds
    pdc = dw.modes("horizontal-aot")
    assert pdc.lobes is None and np.all(np.isnan(pdc.critical_speeds_rpm()))
    assert "critical" not in pdc.summary()


def test_bounce_critical_speeds_are_the_free_bit_modes(vibounce_case):
    result = dw.bounce(vibounce_case, n_rpm=200)
    free = dw.modes(vibounce_case, top="rig", bit="free", count=20)
    expected = 60.0 * free.frequencies_hz / 3
    expected = expected[(expected >= 20.0) & (expected <= 250.0)]
    for speeds in result.critical_rpm_by_curve:
        np.testing.assert_allclose(speeds, expected, rtol=1e-9)
    # each bounce-prone window that starts inside the range starts near a critical speed:
    # the phase rises through 90 deg at the zero of z (eq. 4.19), which the damping of these
    # curves (25-100 N·s/m²) moves by less than 3 rpm
    for windows in result.unsafe_rpm_by_curve:
        for lo, _ in windows:
            if lo > 20.0:
                assert np.min(np.abs(expected - lo)) < 3.0


def test_bounce_safe_windows_complement_the_unsafe_ones(vibounce_case):
    result = dw.bounce(vibounce_case, n_rpm=200)
    for i, unsafe in enumerate(result.unsafe_rpm_by_curve):
        safe = result.safe_rpm(i)
        pieces = sorted([list(w) for w in unsafe] + safe)
        assert pieces[0][0] == 20.0 and pieces[-1][1] == 250.0
        for (_, b), (a, _) in zip(pieces[:-1], pieces[1:], strict=True):
            assert a == pytest.approx(b, abs=1e-9)  # no gap, no overlap
    assert result.to_json()["safe_rpm"] == result.safe_rpm()
    assert complement_of_intervals([[30.0, 40.0], [35.0, 50.0]], 20.0, 60.0) == [
        [20.0, 30.0],
        [50.0, 60.0],
    ]
    text = result.summary()
    assert "  safe for every curve: " in text and "  critical speeds: " in text
    assert "  damping of every curve: the constant level only" in text


def test_spectra_summary_names_the_strongest_peak(vibounce_case):
    f = np.arange(20.0, 60.0, 0.1)
    result = dw.spectra(vibounce_case, bit_depths_m=[2000.0, 2586.0], frequency_hz=f)
    row = result.magnitude[1]
    top = int(np.argmax(row[1:-1])) + 1
    (best, value), *_ = result.strongest_peaks(1)
    assert best == pytest.approx(f[top]) and value == row[top]
    lines = result.summary().splitlines()
    assert lines[1] == "  top rig, bit rock; damping: constant 50 N·s/m²"
    # the summary gives the refined peak (next test), within a grid step of the grid's
    (refined, _), *_ = result.resonance_peaks
    assert abs(refined - f[top]) <= 0.1
    assert lines[2].startswith(f"  strongest peaks, bit at 8484.3 ft: {refined:.4g} Hz (")
    assert f"{60 * refined / 3:.0f} rpm × 3 lobes" in lines[2]


def test_summary_peaks_are_refined_between_the_grid_points(vibounce_case):
    # Source: the same engine on an independent fine grid (0.0005 Hz over the peak's window,
    # 20x finer than the refinement's 0.01 Hz): the refined peak is within one refinement step
    # of the fine grid's maximum and its height within 0.5 % (the damped peak's curvature over
    # half a step, 0.005 Hz, of a peak about 0.5 Hz wide). The 0.2 Hz map grid alone misses it.
    f = np.arange(30.0, 45.0, 0.2)
    result = dw.spectra(vibounce_case, bit_depths_m=[2586.0], frequency_hz=f)
    (peak_hz, peak), *_ = result.resonance_peaks
    fine = np.arange(peak_hz - 0.2, peak_hz + 0.2, 0.0005)
    exact = dw.spectra(vibounce_case, bit_depths_m=[2586.0], frequency_hz=fine).magnitude[0]
    assert peak_hz == pytest.approx(fine[np.argmax(exact)], abs=0.4 / 40)
    assert peak == pytest.approx(exact.max(), rel=5e-3)
    assert peak >= result.magnitude[0].max()  # never below the grid's own sample
    data = result.to_json()["resonance_peaks"]
    assert data[0] == {"frequency_hz": peak_hz, "magnitude": peak}
    formations = dw.formation_spectra(vibounce_case, frequency_hz=f)
    medium = formations.resonance_peaks["medium"][0]
    assert medium[0] == pytest.approx(peak_hz, abs=0.4 / 40)  # the case's own spring
