"""The ``controllers`` analysis (Shor 2016 §5.7.1, §5.7.3, eq. 5.28–5.38, Fig. 5.36–5.37):
limits against closed forms (a pure inertia is eq. 6.12, zero gains and no inertia is a free
top, an ideal matching element reflects nothing), properties that hold for any observer
constants, the stickslip case's curves against the dissertation's account of them, the band
edges, the result protocol, the command line and the input errors."""

from __future__ import annotations

import json

import numpy as np
import pytest

import drillwave as dw
from drillwave.analysis.controllers import bands_below, log_frequency_grid
from drillwave.case import load_case
from drillwave.cli import main
from drillwave.control.controllers import Controller, pipe_mobility
from drillwave.errors import InputError

F = np.geomspace(0.01, 50.0, 600)
S = 2j * np.pi * F


@pytest.fixture(scope="module")
def stickslip():
    """The embedded stickslip case (Tables 5.1–5.3, the §5.6 controllers)."""
    return load_case("stickslip")


@pytest.fixture(scope="module")
def result(stickslip):
    """dw.controllers on the stickslip case, default grid."""
    return dw.controllers(stickslip)


def _ideal_top_drive(case, inertia=None):
    """The case's top drive with no filters, delays, VFD low pass or limit."""
    vfd = case.top_drive.vfd.model_copy(update={"cutoff": None, "torque_limit": None})
    update = {"encoder_filter": 0.0, "sensor_delay": 0.0, "speed_filter": 0.0, "vfd": vfd}
    if inertia is not None:
        update["inertia"] = inertia
    return case.top_drive.model_copy(update=update)


# --- limits -----------------------------------------------------------------------------------


def test_a_pure_inertia_is_eq_6_12(stickslip):
    """Zero gains leave the top drive's inertia alone: with Table 5.2's filters and delays
    (which then carry nothing), Z_td = −1/(I s), and the reflection coefficient in eq. 6.12's
    convention (z_td = −Z_td = 1/(jωJ)), Γ = (z0 − 1/(jωJ))/(z0 + 1/(jωJ)), written out here;
    eq. 5.29's R is |Γ|² = 1 (a mass absorbs nothing). Round-off only: 1e-12."""
    case = stickslip.replace(controllers={"none": {"kind": "pi", "kp": 0.0, "ki": 0.0}})
    z0 = pipe_mobility(case)
    controller = Controller.from_case(case, "none", pipe_mobility_rad_per_nm_s=z0)
    jw = 1j * 2 * np.pi * F
    inertia = case.top_drive.inertia
    gamma_6_12 = (z0 - 1 / (jw * inertia)) / (z0 + 1 / (jw * inertia))
    z_td = -controller.top_drive_mobility(S)
    np.testing.assert_allclose((z0 - z_td) / (z0 + z_td), gamma_6_12, rtol=1e-12)
    np.testing.assert_allclose(controller.reflectivity(S), 1.0, atol=1e-12)
    out = dw.controllers(case, controllers="none", n=50)
    np.testing.assert_allclose(out.reflectivity, 1.0, atol=1e-12)
    assert out.figures("none").absorbing_bands_hz == ()


def test_zero_gains_and_no_inertia_absorb_nothing(stickslip):
    """Zero gains and an inertia going to zero: the top is free (Z_td → ∞), R = 1 exactly
    (eq. 5.29's limit for a free top); and the sensitivity I s Z_td stays 1 (eq. 5.30 with
    no open-loop gain). Round-off: 1e-9."""
    for inertia in (1e-3, 1e-9):
        case = stickslip.replace(
            top_drive=_ideal_top_drive(stickslip, inertia),
            controllers={"none": {"kind": "pi", "kp": 0.0, "ki": 0.0}},
        )
        out = dw.controllers(case, controllers="none", n=200)
        np.testing.assert_allclose(out.reflectivity[0], 1.0, atol=1e-9)
        np.testing.assert_allclose(out.sensitivity[0], 1.0, atol=1e-9)


def test_an_ideal_matching_element_reflects_nothing(stickslip):
    """Z_td = −z0 (the eq. 5.28 sign convention) gives R = 0: a 100 % matching top drive with
    no filters or delays, a PI stiff enough (kp = 1e12) that the speed loop does what the
    observer asks, a high pass of 1e6 s and no low pass, so Z_td = −z0 HP − 1/C ≈ −z0 to
    about 1e-6 and R ≈ (1e-6/2)² — below 1e-9 from 0.1 to 10 Hz. The same element with the
    sign reversed (the set point raised by the torque) reflects as much as possible, R → ∞."""
    spec = {
        "kind": "impedance_matching",
        "kp": 1e12,
        "ki": 0.0,
        "fraction": 1.0,
        "high_pass": 1e6,
        "low_pass": 0.0,
    }
    case = stickslip.replace(top_drive=_ideal_top_drive(stickslip), controllers={"matched": spec})
    out = dw.controllers(case, controllers="matched", fmin_hz=0.1, fmax_hz=10.0, n=100)
    z0 = out.pipe_mobility_rad_per_nm_s
    np.testing.assert_allclose(out.top_drive_mobility[0], -z0, rtol=1e-5)
    assert out.reflectivity.max() < 1e-9
    z = out.top_drive_mobility[0]
    assert np.all(np.abs((-z + z0) / (-z - z0)) ** 2 > 1e9)  # Z_td = +z0: a pole of R


# --- properties for any observer constants ----------------------------------------------------


def _observers(count=12, seed=5):
    """Random observer constants: fraction, high pass, low pass, and the top drive's sensor
    delay (so the observer's phase lag passes 90° somewhere)."""
    rng = np.random.default_rng(seed)
    for _ in range(count):
        yield (
            float(rng.uniform(0.05, 1.0)),
            float(10 ** rng.uniform(-0.5, 1.0)),
            float(10 ** rng.uniform(-3, 0.3)),
            float(10 ** rng.uniform(-3.5, -1.5)),
        )


def test_zero_fraction_is_the_pi_for_any_observer_constants(stickslip):
    """Property: at fraction 0 the observer adds nothing (eq. 5.36 with z0 fraction = 0 is
    eq. 5.28): the matching controller's R is that of its PI, whatever the filters; and an
    ideal matching element Z_td = −f z0 reflects ((1 − f)/(1 + f))² (eq. 5.29), which is 1 at
    f = 0. Round-off: 1e-12."""
    for _, high, low, _ in _observers():
        spec = {"kind": "impedance_matching", "kp": 38000, "ki": 1e5, "fraction": 0.0}
        case = stickslip.replace(
            controllers={
                "m": {**spec, "high_pass": high, "low_pass": low},
                "pi": {"kind": "pi", "kp": 38000, "ki": 1e5},
            }
        )
        out = dw.controllers(case, controllers=["m", "pi"], n=300)
        np.testing.assert_allclose(out.reflectivity[0], out.reflectivity[1], rtol=1e-12)
    for f in (0.0, 0.25, 1.0):
        r = np.abs((-f + 1) / (-f - 1)) ** 2
        assert r == pytest.approx(((1 - f) / (1 + f)) ** 2, abs=1e-15)
    assert np.abs((0 + 1) / (0 - 1)) ** 2 == 1.0


def test_r_at_most_1_where_the_observer_lags_less_than_90_degrees(stickslip):
    """Property: Z_td = Z_PI + Z_obs, with Z_PI = −1/(I s + b + P_ω) the top drive without the
    observer and Z_obs = Z_PI · P_T what the observer adds (eq. 5.36). The observer's phase
    lag is the phase of −Z_obs (an ideal element adds −Z_obs = f z0, no lag): where it stays
    below 90° (Re Z_obs ≤ 0)
    and the PI alone absorbs (Re Z_PI ≤ 0), Re Z_td ≤ 0 and R ≤ 1, for any observer constants
    and sensor delays (12 random draws); and with a lag beyond 90° somewhere R exceeds 1
    there for at least one draw (the property is not empty). Round-off: 1e-12."""
    exceeded = False
    for fraction, high, low, delay in _observers():
        top_drive = stickslip.top_drive.model_copy(update={"sensor_delay": delay})
        spec = {"kind": "impedance_matching", "kp": 38000, "ki": 1e5, "fraction": fraction}
        case = stickslip.replace(
            top_drive=top_drive, controllers={"m": {**spec, "high_pass": high, "low_pass": low}}
        )
        z0 = pipe_mobility(case)
        controller = Controller.from_case(case, "m", pipe_mobility_rad_per_nm_s=z0)
        _, p_w, p_t = controller.responses(S)
        z_pi = -1.0 / (top_drive.inertia * S + top_drive.friction.viscous + p_w)
        z_obs = z_pi * p_t
        np.testing.assert_allclose(z_pi + z_obs, controller.top_drive_mobility(S), rtol=1e-12)
        lag_below_90 = z_obs.real <= 0
        passive_pi = z_pi.real <= 0
        r = controller.reflectivity(S)
        assert np.all(r[lag_below_90 & passive_pi] <= 1.0 + 1e-12)
        exceeded |= bool(np.any(r[~lag_below_90] > 1.0))
    assert exceeded


# --- the stickslip case -----------------------------------------------------------------------


def _band(result, name, low, high):
    i = result.names.index(name)
    keep = (result.frequency_hz >= low) & (result.frequency_hz <= high)
    return result.reflectivity[i][keep], result.sensitivity[i][keep]


def test_stiff_pi_reflects_and_tuned_pi_absorbs_near_its_zero(result):
    """Shor (2016) §5.7.3.1, Fig. 5.36: the stiff PI (38000/100000) rejects disturbances —
    R ≥ 0.97 over 0.1–2 Hz (R ≈ 1: it absorbs at most 2.3 %, at 1.65 Hz); the tuned PI
    (850/1061.65, zero at 1.25 rad/s = 0.199 Hz) absorbs in a band around its zero — R below
    0.4 at 0.1–0.3 Hz and back above 0.95 from 1 Hz on (its second-mode frequencies,
    1.3–3.8 Hz, lie outside the band); its sensitivity peaks near 1 there (1.45 at 0.18 Hz),
    as §5.7.3.1 says ("approaching 1 at the tuned frequency")."""
    r, _ = _band(result, "stiff", 0.1, 2.0)
    assert r.min() >= 0.97 and r.max() <= 1.0
    r, _ = _band(result, "tuned", 0.1, 0.3)
    assert r.min() < 0.4
    r, _ = _band(result, "tuned", 1.0, 50.0)
    assert r.min() > 0.95
    figures = result.figures("tuned")
    assert 0.1 < figures.min_reflectivity_hz < 0.3
    assert 0.1 < figures.peak_sensitivity_hz < 0.3 and 1.0 < figures.peak_sensitivity < 2.0


def test_matching_controllers_of_the_case(result):
    """Shor (2016) §5.7.3.2, Fig. 5.37, with the case's observer (torque high pass 1 s, low
    pass 0.45 s in two stages, chosen so that these shapes appear: docs/models/control.md,
    "Calibration of the stickslip case"): a much wider band of R < 1 than the PIs', deepening
    with the fraction; 50 % and 100 % above 1 near 1 Hz, 100 % higher (the dissertation: 1.2
    and 1.45; measured 1.206 and 1.476 at 0.77 and 0.78 Hz; bounds 1.1-1.3 and 1.35-1.6 within
    0.5-1.5 Hz), their first absorbing band ending below 1 Hz (0.48 Hz; R < 1 again from 3.3
    and 4.7 Hz, where the low pass has cut the observer); 10 % and 25 % stay near 1 above 0.5 Hz
    (measured 0.984-1.022 and 0.988-1.088; bounds 0.95-1.1) with a sensitivity below 2
    (measured 1.18 and 1.43), while 50 % and 100 % exceed 2 (2.89 and 5.82)."""
    lowest = [result.figures(f"matching-{p}").min_reflectivity for p in (10, 25, 50, 100)]
    assert lowest == sorted(lowest, reverse=True) and lowest[-1] < 0.2
    peaks = {}
    for p in (50, 100):
        figures = result.figures(f"matching-{p}")
        peaks[p] = figures.peak_reflectivity
        assert 0.5 < figures.peak_reflectivity_hz < 1.5
        assert 0.2 < figures.absorbing_bands_hz[0][1] < 1.0  # 0.48 Hz, measured
        assert figures.peak_sensitivity > 2.0
    assert 1.1 < peaks[50] < 1.3 and 1.35 < peaks[100] < 1.6
    for p in (10, 25):
        r, _ = _band(result, f"matching-{p}", 0.5, 50.0)
        assert r.min() > 0.95 and r.max() < 1.1
        assert result.figures(f"matching-{p}").peak_sensitivity < 2.0


def test_a_speed_controller_is_a_rigid_top(result):
    """kind speed: Z_td = 0, R = 1 (eq. 5.29, a rigid top), S = 0, no band where R < 1."""
    i = result.names.index("ideal")
    assert result.kinds[i] == "speed"
    np.testing.assert_array_equal(result.top_drive_mobility[i], 0.0)
    np.testing.assert_allclose(result.reflectivity[i], 1.0)
    np.testing.assert_array_equal(result.sensitivity[i], 0.0)
    assert result.figures("ideal").absorbing_bands_hz == ()


# --- band edges -------------------------------------------------------------------------------


def test_band_edges_are_interpolated_in_log_frequency():
    """|ln f| < 1 on (1/e, e), exactly (the curve is linear in ln f on either side, so the
    interpolated crossings are exact); bands reaching the ends of the grid end there; none
    when the curve never goes below."""
    f = np.geomspace(0.1, 10.0, 37)
    bands = bands_below(f, np.abs(np.log(f)), 1.0)
    assert len(bands) == 1
    np.testing.assert_allclose(bands[0], (np.exp(-1), np.e), rtol=1e-12)
    assert bands_below(f, -np.abs(np.log(f)), -1.0) == [
        (0.1, pytest.approx(np.exp(-1))),
        (pytest.approx(np.e), 10.0),
    ]
    assert bands_below(f, np.full(f.size, 2.0)) == []


# --- protocol, command line, errors -----------------------------------------------------------


def test_result_protocol(result, stickslip):
    """to_json: the keys of the controllers verb (frequency_hz, pipe_mobility_rad_per_nm_s,
    reflectivity and sensitivity per controller, top_drive_mobility re/im per controller) as
    plain JSON; to_dataframe holds the same numbers; summary names each controller; plot is
    two panels per group (PI-type, observers)."""
    data = result.to_json()
    text = json.dumps(data, allow_nan=False)
    assert json.loads(text) == data
    names = list(stickslip.controllers)
    assert list(data["reflectivity"]) == names
    assert list(data["sensitivity"]) == names
    assert set(data["top_drive_mobility_rad_per_nm_s"]["matching-50"]) == {"re", "im"}
    assert data["pipe_mobility_rad_per_nm_s"] == pytest.approx(1 / 219.14, rel=1e-4)
    assert len(data["frequency_hz"]) == 1000
    assert data["per_controller"]["tuned"]["kind"] == "pi"
    frame = result.to_dataframe()
    rows = frame[frame["controller"] == "matching-50"]
    np.testing.assert_allclose(rows["reflectivity"], data["reflectivity"]["matching-50"])
    np.testing.assert_allclose(
        rows["top_drive_mobility_im"], data["top_drive_mobility_rad_per_nm_s"]["matching-50"]["im"]
    )
    text = result.summary()
    for name in names:
        assert name in text
    assert "matching-100" in text.splitlines()[-1]  # |S| > 2
    import matplotlib

    matplotlib.use("Agg")
    figure = result.plot()
    assert len(figure.axes) == 4
    one = dw.controllers(stickslip, controllers=["stiff", "tuned"], n=50)
    assert len(one.plot().axes) == 2


def test_choosing_controllers_and_the_grid(stickslip):
    """A comma-separated text or a list picks controllers in the order given; the grid is
    logarithmic from fmin_hz to fmax_hz with n points."""
    out = dw.controllers(stickslip, controllers="tuned, stiff", fmin_hz=0.1, fmax_hz=10, n=3)
    assert out.names == ("tuned", "stiff")
    np.testing.assert_allclose(out.frequency_hz, [0.1, 1.0, 10.0])
    np.testing.assert_allclose(log_frequency_grid(1.0, 100.0, 3), [1.0, 10.0, 100.0])


@pytest.mark.parametrize(
    "kwargs,parameter",
    [
        ({"controllers": "stiff,nope"}, "controllers"),
        ({"controllers": []}, "controllers"),
        ({"controllers": "stiff,stiff"}, "controllers"),
        ({"fmin_hz": 5.0, "fmax_hz": 1.0}, "fmax_hz"),
        ({"fmin_hz": 1.0, "fmax_hz": 1.0}, "fmax_hz"),
        ({"fmin_hz": 0.0}, "fmin_hz"),
        ({"fmin_hz": float("nan")}, "fmin_hz"),
        ({"fmax_hz": 1e6}, "fmax_hz"),
        ({"n": 1}, "n"),
        ({"n": 2.5}, "n"),
    ],
)
def test_bad_input_names_the_parameter(stickslip, kwargs, parameter):
    """Bad input raises InputError naming the argument as the function spells it."""
    with pytest.raises(InputError) as err:
        dw.controllers(stickslip, **kwargs)
    assert err.value.parameter == parameter


def test_a_case_without_controllers_or_top_drive(stickslip):
    """No controllers section, or a PI without the top drive it needs: InputError naming the
    case field."""
    with pytest.raises(InputError) as err:
        dw.controllers("vibounce")
    assert "controllers" in str(err.value)
    with pytest.raises(InputError) as err:
        dw.controllers(stickslip.replace(top_drive=None), controllers="stiff")
    assert "top_drive" in str(err.value)


def test_command_line(capsys, tmp_path):
    """drillwave controllers CASE [--controllers --fmin --fmax] [--json] [-o FIG]; a bad name
    exits 2 with one error line naming --controllers."""
    code = main(
        [
            "controllers",
            "stickslip",
            "--json",
            "--controllers",
            "stiff,tuned",
            "--fmin",
            "0.1",
            "--fmax",
            "2 Hz",
        ]
    )
    out, err = capsys.readouterr()
    assert code == 0
    data = json.loads(out)
    assert list(data["reflectivity"]) == ["stiff", "tuned"]
    assert data["frequency_hz"][0] == pytest.approx(0.1)
    assert data["frequency_hz"][-1] == pytest.approx(2.0)
    code = main(["controllers", "stickslip", "--controllers", "nope"])
    out, err = capsys.readouterr()
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error:") and "--controllers" in lines[0]
    figure = tmp_path / "r.png"
    assert main(["controllers", "stickslip", "-o", str(figure)]) == 0
    assert figure.stat().st_size > 0


@pytest.mark.parametrize("low_pass", [0.005, 0.03, 0.1, 0.3, 1.0, 2.0, 5.0])
def test_a_first_order_observer_injects_only_above_1_5_hz(stickslip, low_pass):
    """The module docstring's account of Fig. 5.37: with the chain's first-order torque low
    pass (time constants 5 ms to 5 s), the case's 1 s high pass and Table 5.2's delays, 50 %
    and 100 % matching reflect more than they receive (R > 1) only above 1.5 Hz (measured
    lowest onset 1.54 Hz, at 1–2 s), never near the dissertation's 1 Hz."""
    spec = {"kind": "impedance_matching", "kp": 38000, "ki": 100000, "high_pass": 1.0}
    case = stickslip.replace(
        controllers={
            f"m{p}": {**spec, "fraction": p / 100, "low_pass": low_pass} for p in (50, 100)
        }
    )
    out = dw.controllers(case, controllers=["m50", "m100"], n=3000)
    for i in range(2):
        assert out.frequency_hz[out.reflectivity[i] > 1.0 + 1e-9].min() > 1.5


@pytest.mark.parametrize("low_pass", [0.45, 0.5])
def test_a_second_order_observer_gives_the_published_shapes(stickslip, low_pass):
    """Shor (2016) §5.7.3.2, Fig. 5.37 with ``low_pass_order: 2`` (two first-order stages of
    0.45–0.5 s; high pass 1 s, Table 5.2's top drive): 50 % and 100 % matching peak above 1
    near 1 Hz, 100 % higher (the dissertation: 1.2 and 1.45; measured 1.206 / 1.476 at 0.77 /
    0.78 Hz for 0.45 s, 1.192 / 1.443 at 0.71 / 0.72 Hz for 0.5 s: bounds 1.1–1.3 and
    1.35–1.6, peaks within 0.6–1.0 Hz); 10 % and 25 % stay near 1 above 0.5 Hz (measured
    R ≥ 0.983, max 1.09: bounds 0.95 and 1.1) with |S| below 2 (measured 1.18 and 1.26–1.43),
    50 % and 100 % above 2 (2.55–5.82). The stickslip case uses the 0.45 s one
    (docs/models/control.md, "Calibration of the stickslip case"). The same time constant in
    one stage has no R > 1 below 1.5 Hz."""
    spec = {"kind": "impedance_matching", "kp": 38000, "ki": 100000, "high_pass": 1.0}
    order2 = {**spec, "low_pass": low_pass, "low_pass_order": 2}
    case = stickslip.replace(
        controllers={f"m{p}": {**order2, "fraction": p / 100} for p in (10, 25, 50, 100)}
    )
    out = dw.controllers(case, n=3000)
    peak = {p: out.figures(f"m{p}").peak_reflectivity for p in (10, 25, 50, 100)}
    assert 1.1 < peak[50] < 1.3 and 1.35 < peak[100] < 1.6
    for p in (50, 100):
        assert 0.6 < out.figures(f"m{p}").peak_reflectivity_hz < 1.0
        assert out.figures(f"m{p}").peak_sensitivity > 2.0
    for p in (10, 25):
        r, _ = _band(out, f"m{p}", 0.5, 50.0)
        assert r.min() > 0.95 and r.max() < 1.1
        assert out.figures(f"m{p}").peak_sensitivity < 2.0
    # the same time constant as one stage: no R > 1 below 1.5 Hz (as the test above)
    one = {**spec, "low_pass": low_pass, "fraction": 1.0}
    first = dw.controllers(stickslip.replace(controllers={"m100": one}), controllers=["m100"])
    r, _ = _band(first, "m100", 0.01, 1.5)
    assert r.max() <= 1.0 + 1e-9
