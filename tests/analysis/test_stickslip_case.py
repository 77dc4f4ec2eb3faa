"""The embedded ``stickslip`` case against Shor (2016) §5.6: what its calibrated constants
(bit_rock.cutoff_speed 0.2 rpm, bit_rock.bha_inertia 100 kg·m², the impedance-matching torque
high pass 1 s and second-order low pass 0.45 s; docs/models/control.md, "Calibration of the
stickslip case") make the
compiled wave solver and the top-drive chain do over the 120 s of §5.6.5.

The time-domain string damps as the frequency domain's loss factors do (relaxation mechanisms,
ζ ≈ η/2 at every mode; docs/models/time-domain.md, "Material damping"): the stick-slip mode's
damping ratio is 0.0047 (the frequency domain's 0.0051), where the earlier viscous conversion
gave it 0.027. The cutoff was recalibrated for it (0.09 → 0.2 rpm) and the numbers below were
re-measured.

The stick-slip of this model is a limit cycle next to a stable steady rotation, so single runs
are chaotic: every time-domain check runs at the two cell lengths the issue names (30 ft, the
case's element length, and 15 ft) with the ramp set point of the case, where each was measured.
Bounds are set well inside the measured values (quoted in each test), not at them. The
controller ordering is also checked in the frequency domain (reflectivity, eq. 5.29), which is
deterministic.
"""

from __future__ import annotations

import numpy as np
import pytest

import drillwave as dw
from drillwave.analysis.metrics import RPM
from drillwave.analysis.simulate import simulate
from drillwave.control.controllers import Controller

CELLS = {"30 ft": 9.144, "15 ft": 4.572}
"""The cell lengths every time-domain check runs at [m]."""

DURATION_S = 120.0
"""§5.6.5: "broadening the simulation to 120 seconds of drilling time"."""

LAST_30_S = (90.0, 120.0)
"""The window of the issue's stuck-fraction bound."""

ENDING = ("tuned", "tuned-off-bottom", "second-order", "matching-25", "matching-50")
"""Controllers that end the stick-slip at both cell lengths (matching-10 does not: it sticks
0.47/0.45 over the last 30 s, as the stiff PI; matching-100 ends the sticking but drives the
second mode: test_full_matching_trades_the_sticking_for_the_second_mode)."""


@pytest.fixture(scope="module")
def case():
    return dw.load_case("stickslip")


@pytest.fixture(scope="module")
def runs(case):
    """120 s on bottom for the stiff PI, every controller of ENDING and matching-100, at both
    cell lengths."""
    out = {}
    for label, cell in CELLS.items():
        for name in ("stiff", *ENDING, "matching-100"):
            out[name, label] = simulate(
                case, controller=name, bit="on", duration_s=DURATION_S, cell_length_m=cell
            )
    return out


def _window(run, start, end):
    return (run.time_s >= start) & (run.time_s <= end)


def _stuck(run, start, end):
    w = run.bit_rad_s[_window(run, start, end)]
    return float(np.mean(np.abs(w) < RPM))


def _last_stuck_s(run):
    stuck = np.abs(run.bit_rad_s) < RPM
    return float(run.time_s[stuck].max()) if stuck.any() else 0.0


@pytest.mark.parametrize("label", CELLS)
def test_stiff_pi_sticks_and_slips_for_the_whole_120_s(runs, label):
    """Shor (2016) §5.6.5, Fig. 5.19: the stiff PI (38000/100000) "gives clear stick slip while
    maintaining a constant surface RPM" over 120 s. The issue's bound: stuck fraction > 0.1 over
    the last 30 s (the metrics' default window); measured 0.48 and 0.45 at 30 and 15 ft. Every
    30 s window sticks (measured ≥ 0.41), so it is a sustained cycle, not a decaying transient;
    the bit never turns backwards by more than the stuck threshold (1 rpm); the surface holds
    60 rpm within 10 % after 5 s (measured within 1.3 %)."""
    run = runs["stiff", label]
    assert run.stable
    assert run.metrics.window_s == pytest.approx(LAST_30_S)
    assert run.metrics.stuck_fraction > 0.1
    for start in (0.0, 30.0, 60.0, 90.0):
        assert _stuck(run, start, start + 30.0) > 0.1
    assert run.bit_rad_s.min() > -RPM
    after = run.time_s > 5.0
    assert np.all(np.abs(run.surface_rad_s[after] / RPM - 60.0) < 6.0)


@pytest.mark.parametrize("label", CELLS)
@pytest.mark.parametrize(
    "bit_rock",
    [
        {"cutoff_speed": "0.18 rpm"},
        {"cutoff_speed": "0.22 rpm"},
        {"bha_inertia": "75 kg*m^2"},
        {"bha_inertia": "125 kg*m^2"},
    ],
    ids=["cutoff-10%", "cutoff+10%", "bha-25%", "bha+25%"],
)
def test_the_stick_slip_survives_small_changes_of_the_calibrated_constants(case, label, bit_rock):
    """The calibration is not a knife edge: ±10 % on the cutoff and ±25 % on the BHA inertia
    keep the stiff PI sticking over the last 30 s (measured 0.41-0.48; bound the issue's 0.1).
    Over the sweep of docs/models/control.md the stiff PI sticks from 0.12 to 0.5 rpm (0.21 at
    0.5 rpm, none at 1 rpm)."""
    run = simulate(
        case.replace(bit_rock=bit_rock),
        bit="on",
        duration_s=DURATION_S,
        cell_length_m=CELLS[label],
    )
    assert _stuck(run, *LAST_30_S) > 0.1


def test_the_old_cutoff_of_1_rpm_does_not_sustain_stick_slip(case):
    """Why the cutoff is not 1 rpm: its static torque law(1 rpm) = 4958 N·m is only 18 % above
    the 4204 N·m at 60 rpm; the bit sticks while the string first winds up, then the law's
    rising branch (b − a/ω² = 27.5 N·m·s/rad at 60 rpm, a damping ratio of about 0.035 of the
    stick-slip mode, against the string's own 0.005) damps the cycle out: no stuck sample after
    10 s (measured: the last at 2.1 s) and a stick-slip index below 0.05 over the last 30 s
    (measured 0.005-0.006)."""
    run = simulate(
        case.replace(bit_rock={"cutoff_speed": "1 rpm"}), bit="on", duration_s=DURATION_S
    )
    assert _last_stuck_s(run) < 10.0
    assert run.metrics.stick_slip_index < 0.05


@pytest.mark.parametrize("label", CELLS)
def test_off_bottom_the_stiff_pi_swings_the_bit_between_zero_and_120_rpm(case, label):
    """Shor (2016) Fig. 5.8a: off bottom (free bit) the stiff PI holds 60 rpm at the surface
    while the bit fluctuates from 0 to 120 rpm (a free end doubles the incident speed wave). With
    the calibrated BHA inertia at the bit: in the first 10 s the bit comes within 15 rpm of
    stopping and peaks at 100-130 rpm (measured 0 and 118 rpm at both cell lengths)."""
    run = simulate(case, bit="off", duration_s=12.0, cell_length_m=CELLS[label])
    first = run.time_s < 10.0
    w = run.bit_rad_s[first] / RPM
    assert w.min() < 15.0
    assert 100.0 < w.max() < 130.0


@pytest.mark.parametrize("label", CELLS)
def test_the_stick_slip_on_bottom_is_slower_than_the_free_bit_oscillation(case, runs, label):
    """Shor (2016) §5.6.1: "the change in stick slip frequency, shifting from a higher frequency
    when the bit is free to a lower frequency when the bit is on bottom"; §5.6.2 tunes the
    on-bottom PI (Fig. 5.12, 850/1061.65) to 1.25 rad/s = 0.199 Hz, "closer to the frequency
    exhibited by the bit on bottom". Measured: 0.188/0.186 Hz on bottom, 0.228/0.226 Hz off
    bottom (30/15 ft); bound: on bottom lower, and within 25 % of 0.199 Hz."""
    on = runs["stiff", label].metrics.dominant_frequency_hz
    off = simulate(
        case, bit="off", duration_s=60.0, cell_length_m=CELLS[label]
    ).metrics.dominant_frequency_hz
    assert on < off
    assert on == pytest.approx(1.25 / (2 * np.pi), rel=0.25)


@pytest.mark.parametrize("label", CELLS)
@pytest.mark.parametrize("name", ENDING)
def test_tuned_second_order_and_matching_controllers_end_the_stick_slip(runs, label, name):
    """Shor (2016) §5.6.5, Figs. 5.20-5.24: the tuned PI, the second-order PI and impedance
    matching mitigate the stick-slip the stiff PI keeps. Bounds: the bit's last stuck instant
    before 30 s (measured 3.5-5.4 s), no stuck sample over the last 30 s (stiff: 0.48), and a
    stick-slip index there below 0.1 (measured at most 0.005) — 0.3 for matching-50, whose bit
    keeps a small 1.31 Hz (second-mode) swing from the observer's R > 1 there (measured 0.15,
    the noise of Fig. 5.23)."""
    run = runs[name, label]
    assert run.stable
    assert _last_stuck_s(run) < 30.0
    assert _stuck(run, *LAST_30_S) == 0.0
    assert run.metrics.stick_slip_index < (0.3 if name == "matching-50" else 0.1)


@pytest.mark.parametrize("label", CELLS)
def test_half_matching_ends_the_stick_slip_almost_immediately(runs, label):
    """Shor (2016) §5.6.4: "with 50% or 100% impedance matching, stick-slip oscillations
    attenuate almost immediately". Measured last stuck instant of matching-50: 5.4 s (both cell
    lengths); bound 15 s. Not reproduced, and not asserted: that matching ends it sooner than
    the tuned PIs (§5.6.5) — with the string's own damping the tuned and the second-order PI end
    it at 4.0 and 4.7 s, matching-25 at 3.9 s."""
    assert _last_stuck_s(runs["matching-50", label]) < 15.0


@pytest.mark.parametrize("label", CELLS)
def test_matching_noise_above_1_hz_grows_with_the_fraction(runs, label):
    """Shor (2016) §5.6.4-5.6.5, Figs. 5.22-5.24: matching brings high-frequency noise into the
    VFD torque, the more the higher the fraction (eq. 5.29: 50 % and 100 % reflect more than
    they receive near 1 Hz). VFD torque RMS above 1 Hz over the last 30 s, measured: 19 N·m
    (25 %), 1.2 kN·m (50 %), 36.6/37.0 kN·m (100 %) at 30/15 ft; bounds: each at least 10x the
    fraction below it."""
    noise = {
        p: runs[f"matching-{p}", label].metrics.vfd_torque_rms_above_1hz_nm for p in (25, 50, 100)
    }
    assert noise[50] > 10.0 * noise[25]
    assert noise[100] > 10.0 * noise[50]


@pytest.mark.parametrize("label", CELLS)
def test_full_matching_trades_the_sticking_for_the_second_mode(case, runs, label):
    """What 100 % matching does with the case's observer. Its R > 1 band (peak 1.48 at
    0.78 Hz) covers the string's second mode at 1.31 Hz (R 1.27 there), whose damping ratio is
    0.0057 (time domain; 0.0054 in the frequency domain): the top feeds that mode more than the
    string dissipates, and it grows until Table 5.2's 40 kN·m limit holds the VFD torque. The
    sticking of the stiff PI is gone (stuck fraction over the last 30 s 0.017/0.016 against
    0.48; bound 0.1), but the bit now swings backwards (measured −72 rpm; bound below −10 rpm)
    and the run carries simulate's saturation warning. This is Fig. 5.24's noise, bounded here
    by the limiter: the dissertation's own damping model is not printed, and a string that
    damped its second mode at ζ ≈ 0.015 (a loss factor near 0.03 in the HWDP) would keep it."""
    run = runs["matching-100", label]
    assert _stuck(run, *LAST_30_S) < 0.1 < _stuck(runs["stiff", label], *LAST_30_S)
    limit = case.top_drive.vfd.torque_limit  # Table 5.2: 40 kN·m
    assert limit - 1000.0 < np.abs(run.vfd_torque_nm).max() <= limit + 1e-6
    assert run.bit_rad_s.min() < -10.0 * RPM
    assert any("VFD's limit" in w for w in run.warnings)


def test_reflectivity_orders_the_controllers_as_section_5_6_5(case):
    """The frequency-domain view of §5.6.5 (eq. 5.29, Controller.reflectivity, Table 5.2's
    chain): at the on-bottom stick-slip frequency (0.18 Hz, measured) the stiff PI reflects
    nearly all (≥ 0.99, measured 0.996), "the second order PI controller can be matched with a
    25% impedance matching controller" (R 0.64 and 0.55: within 0.1), 50 % and 100 % absorb
    more than the tuned PI (0.30, 0.07 < 0.43). §5.7.3.2, Fig. 5.37: 10 % and 25 % keep R near 1
    above 0.5 Hz (measured 0.984-1.022 and 0.988-1.088; bounds 0.95-1.1), 50 % and 100 % peak
    above 1 near 1 Hz, 100 % the higher (the dissertation 1.2 and 1.45; measured 1.206 and 1.476
    at 0.77 and 0.78 Hz; bounds 1.1-1.3 and 1.35-1.6 within 0.5-1.5 Hz). Not reproduced, and
    not asserted: "a first order PI can be matched with just 10 % impedance matching" (R 0.79
    against the tuned PI's 0.43)."""
    f_ss = np.array([0.18])
    s_ss = 2j * np.pi * f_ss
    r = {
        name: Controller.from_case(case, name).reflectivity(s_ss)[0]
        for name, spec in case.controllers.items()
        if spec.kind != "speed"
    }
    assert r["stiff"] >= 0.99
    assert abs(r["matching-25"] - r["second-order"]) < 0.1
    assert max(r["matching-50"], r["matching-100"]) < r["tuned"]
    assert r["stiff"] > r["matching-10"] > r["matching-25"] > r["matching-50"] > r["matching-100"]
    f = np.geomspace(0.01, 50.0, 2000)
    above = f > 0.5
    reflect = {
        p: Controller.from_case(case, f"matching-{p}").reflectivity(2j * np.pi * f)
        for p in (10, 25, 50, 100)
    }
    for p in (10, 25):
        assert 0.95 < reflect[p][above].min() and reflect[p][above].max() < 1.1
    assert 1.1 < reflect[50].max() < 1.3 and 1.35 < reflect[100].max() < 1.6
    for p in (50, 100):
        assert 0.5 < f[reflect[p].argmax()] < 1.5


@pytest.mark.parametrize("label", CELLS)
def test_a_first_order_observer_keeps_full_matching_quiet_but_loses_fig_5_37(case, label):
    """The sensitivity of the observer choice: with a first-order 1 s low pass instead (high
    pass 1 s) the 100 % top reflects at most 1.066 (at 3.5 Hz) — not Fig. 5.37's 1.45 near
    1 Hz — and the string's damping there (ζ 0.006-0.007, modes 3-5) outweighs it: 100 % ends
    the sticking (no stuck sample over the last 30 s), its VFD torque stays far from the limit
    (measured 17.7 kN·m; bound 30 kN·m) and almost free of noise above 1 Hz (measured 2 N·m;
    bound 100 N·m). The case keeps the second-order observer because the published shapes are
    the frequency-domain result the issue pins; this is the alternative a user can choose."""
    first = {
        "kind": "impedance_matching",
        "kp": 38000,
        "ki": 100000,
        "fraction": 1.0,
        "high_pass": 1.0,
        "low_pass": 1.0,
    }
    trial = case.replace(controllers={"first-order-100": first})
    f = np.geomspace(0.01, 50.0, 2000)
    r = Controller.from_case(trial, "first-order-100").reflectivity(2j * np.pi * f)
    assert r.max() < 1.1 and f[r.argmax()] > 2.0
    run = simulate(
        trial,
        controller="first-order-100",
        bit="on",
        duration_s=DURATION_S,
        cell_length_m=CELLS[label],
    )
    assert _stuck(run, *LAST_30_S) == 0.0
    assert np.abs(run.vfd_torque_nm).max() < 30000.0
    assert run.metrics.vfd_torque_rms_above_1hz_nm < 100.0
