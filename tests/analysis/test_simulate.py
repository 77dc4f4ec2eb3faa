"""The simulate and compare analyses: the contract's JSON, its defaults and conventions, the
stiff PI's off-bottom behaviour of Shor (2016) Fig. 5.8a, and bad input."""

import json

import numpy as np
import pytest

import drillwave as dw
from drillwave.analysis.metrics import RPM
from drillwave.analysis.simulate import compare_controllers, simulate
from drillwave.errors import InputError

CONTRACT_KEYS = {
    "time_s",
    "setpoint_rpm",
    "surface_rpm",
    "bit_rpm",
    "surface_torque_nm",
    "vfd_torque_nm",
    "bit_torque_nm",
    "probes",
    "metrics",
}
METRIC_KEYS = {
    "stick_slip_index",
    "stuck_fraction",
    "dominant_frequency_hz",
    "vfd_torque_rms_above_1hz_nm",
}


@pytest.fixture(scope="module")
def stickslip():
    return dw.load_case("stickslip")


@pytest.fixture(scope="module")
def off_bottom(stickslip):
    return simulate(stickslip, bit="off", duration_s=12.0, probe_md_m=[0.0, 762.0])


def test_json_has_the_documented_keys_and_defaults(stickslip):
    """Keys and defaults of the command line's JSON: controller the case's first, bit on when
    the case has bit_rock, at least 100 samples per second, rpm series."""
    r = simulate(stickslip, duration_s=2.0)
    data = json.loads(json.dumps(r.to_json()))
    assert CONTRACT_KEYS <= set(data)
    assert METRIC_KEYS <= set(data["metrics"])
    assert data["controller"] == next(iter(stickslip.controllers)) == "stiff"
    assert data["bit"] == "on"
    t = np.asarray(data["time_s"])
    assert np.all(np.diff(t) <= 0.01 + 1e-12)
    assert t[0] == 0.0 and t[-1] == pytest.approx(2.0, abs=0.01)
    assert len(data["bit_rpm"]) == t.size == len(data["vfd_torque_nm"])
    assert data["warnings"] == []


def test_the_string_starts_at_rest_and_the_ramp_reaches_the_target(off_bottom):
    """Conventions: rest at t = 0; the default set point is the case's 1 s ramp to 60 rpm."""
    assert off_bottom.surface_rad_s[0] == 0.0
    assert off_bottom.bit_rad_s[0] == 0.0
    t = off_bottom.time_s
    assert off_bottom.setpoint_rad_s[np.searchsorted(t, 0.5)] == pytest.approx(30 * RPM, rel=1e-6)
    assert off_bottom.setpoint_rad_s[-1] == pytest.approx(60 * RPM)


def test_stiff_pi_off_bottom_swings_the_bit_between_zero_and_twice_the_surface(off_bottom):
    """Shor (2016) Fig. 5.8a: with the stiff PI (38000/100000) and a free bit the surface holds
    60 rpm while the bit swings between about 0 and 120 rpm (a free end doubles the incident
    speed wave). Bounds: the bit comes within 15 rpm of stopping and peaks at 100–130 rpm in the
    first 10 s; the surface stays within 10 % of 60 rpm after the ramp."""
    t, w = off_bottom.time_s, off_bottom.bit_rad_s / RPM
    first = t < 10
    assert w[first].min() < 15.0
    assert 100.0 < w[first].max() < 130.0
    after = t > 2.0
    assert np.all(np.abs(off_bottom.surface_rad_s[after] / RPM - 60) < 6.0)


def test_probe_at_the_surface_reads_the_surface(off_bottom):
    """A probe at MD 0 reads the top node: its speed is the surface speed (same node)."""
    top = off_bottom.probes[0]
    assert top.md_m == 0.0
    np.testing.assert_allclose(top.speed_rad_s, off_bottom.surface_rad_s, rtol=0, atol=1e-9)
    assert off_bottom.probes[1].md_m == pytest.approx(762.0, abs=10.0)


def test_speed_controller_follows_the_set_point_exactly(stickslip):
    """Controller kind speed: the top of the string is the set point (no top drive, no VFD).
    The outputs are interpolated linearly between wave steps, so at the ramp's corner the two
    differ by at most slope · dt / 4 (linear interpolation across a kink)."""
    r = simulate(stickslip, controller="ideal", bit="off", duration_s=3.0)
    slope = 60 * RPM / 1.0
    np.testing.assert_allclose(
        r.surface_rad_s, r.setpoint_rad_s, rtol=0, atol=slope * r.time_step_s / 4
    )
    assert r.vfd_torque_nm is None
    assert r.to_json()["vfd_torque_nm"] is None
    assert r.metrics.vfd_torque_rms_above_1hz_nm is None


def test_csv_and_dataframe_hold_the_series(off_bottom, tmp_path):
    path = off_bottom.to_csv(tmp_path / "run.csv")
    header = path.read_text().splitlines()[0].split(",")
    assert header[:4] == ["time_s", "setpoint_rpm", "surface_rpm", "bit_rpm"]
    table = np.loadtxt(path, delimiter=",", skiprows=1)
    np.testing.assert_allclose(table[:, 3], off_bottom.bit_rad_s / RPM, rtol=1e-12)
    frame = off_bottom.to_dataframe()
    assert len(frame) == off_bottom.time_s.size
    assert "rpm_at_0.0_m" in frame.columns


def test_summary_and_plot(off_bottom):
    text = off_bottom.summary()
    assert "stick-slip index" in text and "ft" in text  # oilfield case: lengths in ft
    fig = off_bottom.plot()
    assert "controller stiff" in fig.axes[0].get_title()


def test_compare_tabulates_each_controller(stickslip):
    r = compare_controllers(stickslip, controllers=["stiff", "tuned"], duration_s=4.0, bit="off")
    assert list(r.runs) == ["stiff", "tuned"]
    assert set(r.to_json()["controllers"]) == {"stiff", "tuned"}
    assert len(r.to_dataframe()) == 2
    lines = r.summary().splitlines()
    assert any(line.strip().startswith("stiff") for line in lines)
    r.plot()


def test_unknown_controller_names_the_choices(stickslip):
    with pytest.raises(InputError) as info:
        simulate(stickslip, controller="nope", duration_s=1.0)
    assert info.value.parameter == "controller"
    assert "stiff" in str(info.value) and "matching-50" in str(info.value)


def test_bit_on_without_a_bit_law_is_refused(stickslip):
    with pytest.raises(InputError) as info:
        simulate(stickslip.replace(bit_rock=None), bit="on", duration_s=1.0)
    assert info.value.parameter == "bit"


def test_a_delay_longer_than_the_run_is_refused(stickslip):
    """Table 5.2's 2 ms sensor delay does not fit in a 1 ms run."""
    with pytest.raises(InputError) as info:
        simulate(stickslip, duration_s=0.001)
    assert "top_drive.sensor_delay" in str(info.value)


@pytest.mark.parametrize(
    "kwargs, parameter",
    [
        ({"duration_s": -1.0}, "duration_s"),
        ({"bit": "maybe"}, "bit"),
        ({"speed_rad_s": 0.0}, "speed_rad_s"),
        ({"setpoint": "jump"}, "setpoint"),
        ({"wob_n": -5.0}, "wob_n"),
    ],
)
def test_bad_arguments_name_their_parameter(stickslip, kwargs, parameter):
    with pytest.raises(InputError) as info:
        simulate(stickslip, **{"duration_s": 1.0, **kwargs})
    assert info.value.parameter == parameter


def test_an_unstable_loop_is_a_warning_not_a_crash(stickslip):
    """A stiff loop behind a 200 ms controller delay diverges: the run stops with stable False
    and a warning; the arrays it returns are finite."""
    case = stickslip.replace(
        top_drive={"controller_delay": "200 ms", "vfd": {"torque_limit": "1e12 N*m"}},
        controllers={"stiff": {"kind": "pi", "kp": 1e6, "ki": 1e6}},
    )
    r = simulate(case, duration_s=30.0)
    assert not r.stable
    assert r.warnings and "blew up" in r.warnings[0]
    assert np.all(np.isfinite(r.bit_rad_s)) and np.all(np.isfinite(r.vfd_torque_nm))
    assert r.time_s[-1] < 30.0


def test_a_loop_held_by_the_torque_limit_warns(stickslip):
    """100 % matching with the library's 30 ms torque low pass oscillates near 8 Hz against the
    40 kN·m limit on this lightly damped string (docs/models/control.md): the run says so."""
    case = stickslip.replace(
        controllers={
            "m": {
                "kind": "impedance_matching",
                "kp": 38000,
                "ki": 100000,
                "fraction": 1.0,
                "low_pass": "30 ms",
                "high_pass": "5 s",
            }
        }
    )
    r = simulate(case, controller="m", duration_s=60.0, bit="off")
    assert any("at the VFD's limit" in w for w in r.warnings)
    quiet = simulate(stickslip, controller="tuned", duration_s=30.0)
    assert not any("limit" in w for w in quiet.warnings)


def test_probe_and_comparison_arguments_are_checked(stickslip):
    """A number is one probe; a probe off the string, an empty or unknown controller list are
    InputErrors naming the argument."""
    one = simulate(stickslip, probe_md_m=100.0, duration_s=1.0, bit="off")
    assert len(one.probes) == 1
    for kwargs, parameter in (
        ({"probe_md_m": [-3.0]}, "probe_md_m"),
        ({"probe_md_m": [1e9]}, "probe_md_m"),
        ({"probe_md_m": "deep"}, "probe_md_m"),
    ):
        with pytest.raises(InputError) as info:
            simulate(stickslip, duration_s=1.0, **kwargs)
        assert info.value.parameter == parameter
    for names in ([], ["nope"]):
        with pytest.raises(InputError) as info:
            compare_controllers(stickslip, controllers=names, duration_s=1.0)
        assert info.value.parameter == "controllers"


def test_a_run_too_long_to_hold_is_refused(stickslip):
    """1e7 s at a 0.96 ms control step is 1e10 steps (the set point alone 80 GB): refused
    before any allocation, naming duration_s."""
    with pytest.raises(InputError) as info:
        simulate(stickslip, duration_s=1e7)
    assert info.value.parameter == "duration_s" and "control steps" in str(info.value)
