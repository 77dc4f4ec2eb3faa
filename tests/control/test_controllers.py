"""Controllers as linear systems (Shor 2016 §5.7.1): top-drive mobility and reflectivity
against closed forms (rigid top, matched top, eq. 5.29's limits), the presets' gains against
their source rules (NORCE Simulator4nDOF), the python-control transfer function against the
frequency response, and the controller lookup's errors."""

from __future__ import annotations

import math

import numpy as np
import pytest

from drillwave.case import load_case
from drillwave.control.controllers import Controller, controller_spec, pipe_mobility
from drillwave.errors import InputError

S = 2j * np.pi * np.array([0.1, 0.3, 1.0, 3.0])


@pytest.fixture(scope="module")
def stickslip():
    """The embedded stickslip case (Tables 5.1–5.3, §5.6 controllers)."""
    return load_case("stickslip")


def _ideal(case, **controllers):
    """The case with an ideal top drive: no filters, delays, VFD low pass or limit."""
    vfd = case.top_drive.vfd.model_copy(update={"cutoff": None, "torque_limit": None})
    top_drive = case.top_drive.model_copy(
        update={"encoder_filter": 0.0, "sensor_delay": 0.0, "vfd": vfd}
    )
    return case.replace(top_drive=top_drive, controllers=controllers)


def test_pipe_mobility_is_one_over_jp_sqrt_rho_g(stickslip):
    """Eq. 5.24: Z = J_p √(ρG) of the 5 in × 4.5 in pipe of Table 5.1 in steel
    (G = 79.3 GPa, ρ = 7850 kg/m³), computed here by hand; z0 = 1/Z."""
    jp = math.pi / 32 * (0.127**4 - 0.1143**4)
    impedance = jp * math.sqrt(7850.0 * 79.3e9)
    assert pipe_mobility(stickslip) == pytest.approx(1.0 / impedance, rel=1e-12)
    assert impedance == pytest.approx(219.14, rel=1e-4)


def test_a_speed_controller_is_a_rigid_top(stickslip):
    """kind speed: the top follows the set point whatever the torque, Z_td = 0, R = 1
    (eq. 5.29: a rigid top reflects everything)."""
    controller = Controller.from_case(stickslip, "ideal")
    np.testing.assert_array_equal(controller.top_drive_mobility(S), 0.0)
    np.testing.assert_allclose(controller.reflectivity(S), 1.0)
    with pytest.raises(InputError) as err:
        controller.frequency_response(S)
    assert err.value.parameter == "controller"


def test_very_stiff_pi_reflects_everything_and_matching_fraction_f_reflects_closed_form(
    stickslip,
):
    """Ideal top drive (no filters, delays or VFD): a PI with kp = 1e9 makes the top rigid
    (R → 1); impedance matching at fraction f with the same PI makes Z_td → −f z0 HP LP, so at
    a frequency where HP·LP ≈ 1 the power reflectivity is ((1 − f)/(1 + f))² (eq. 5.29 with
    Z_td = −f z0; f = 1 matched: R = 0). Tolerance 1e-3: HP·LP at 1 Hz with 1000 s and 0 s
    time constants, and kp finite."""
    case = _ideal(
        stickslip,
        rigid={"kind": "pi", "kp": 1e9, "ki": 0.0},
        **{
            f"m{int(100 * f)}": {
                "kind": "impedance_matching",
                "kp": 1e9,
                "ki": 0.0,
                "fraction": f,
                "high_pass": 1000.0,
                "low_pass": 0.0,
            }
            for f in (0.1, 0.5, 1.0)
        },
    )
    s = np.array([2j * np.pi * 1.0])
    assert Controller.from_case(case, "rigid").reflectivity(s)[0] == pytest.approx(1.0, abs=1e-3)
    for f in (0.1, 0.5, 1.0):
        r = Controller.from_case(case, f"m{int(100 * f)}").reflectivity(s)[0]
        assert r == pytest.approx(((1 - f) / (1 + f)) ** 2, abs=1e-3)


def test_a_pi_top_drive_without_delays_is_passive(stickslip):
    """With no delays a PI top drive (Is + kp + ki/s on the measured speed, low passes only)
    absorbs energy at every frequency it is tested at: Re Z_td < 0, R ≤ 1 (§5.7.3.1: a PI only
    damps); the stickslip case's matching-100 top, whose observer lags past 90° there, injects
    energy above 0.5 Hz (R > 1, peak at 0.78 Hz, §5.7.3.2), the mechanism of the torque
    noise."""
    f = np.geomspace(0.01, 50.0, 400)
    s = 2j * np.pi * f
    case = _ideal(stickslip, tuned={"kind": "pi", "kp": 850, "ki": 1061.65})
    tuned = Controller.from_case(case, "tuned")
    assert np.all(tuned.top_drive_mobility(s).real < 0)
    assert np.all(tuned.reflectivity(s) <= 1.0 + 1e-12)
    matching = Controller.from_case(stickslip, "matching-100")
    r = matching.reflectivity(s)
    assert r.max() > 1.0 and f[r.argmax()] > 0.5
    low = f < 0.3  # below the 100 % top's band of R > 1 (from 0.48 Hz)
    assert np.all(r[low] < Controller.from_case(stickslip, "matching-25").reflectivity(s)[low])


def test_reflectivity_follows_from_the_mobility(stickslip):
    """R > 1 exactly where Re Z_td > 0 (the top injects power): |Z + z0|² − |Z − z0|² =
    4 z0 Re Z, for every controller of the case."""
    f = np.geomspace(0.05, 30.0, 200)
    s = 2j * np.pi * f
    for name in stickslip.controllers:
        if stickslip.controllers[name].kind == "speed":
            continue
        controller = Controller.from_case(stickslip, name)
        z = controller.top_drive_mobility(s)
        r = controller.reflectivity(s)
        np.testing.assert_array_equal(r > 1.0, z.real > 0)


def test_preset_gains_follow_simulator4ndof(stickslip):
    """NORCE Simulator4nDOF (TopdriveController.cs): SoftSpeed kp = 4 Z, ki = (2π·0.2 Hz)²·I_TD
    (no compensation); ZTorque kp = 50 Z, ki = 5 I_TD, tuning factor 0.25 on 1/Z."""
    case = stickslip.replace(
        controllers={"soft": {"kind": "soft_speed"}, "zt": {"kind": "z_torque"}}
    )
    z0 = pipe_mobility(case)
    soft = Controller.from_case(case, "soft").gains
    assert soft["kp"] == pytest.approx(4.0 / z0)
    assert soft["ki"] == pytest.approx((2 * math.pi * 0.2) ** 2 * 1200.0)
    assert soft["acceleration_torque"] == 0.0
    zt = Controller.from_case(case, "zt").gains
    assert zt["kp"] == pytest.approx(50.0 / z0)
    assert zt["ki"] == pytest.approx(5.0 * 1200.0)
    assert zt["match"] == pytest.approx(0.25 * z0)


def test_pi2_law_is_eq_5_23(stickslip):
    """The second-order controller of §5.6.3 (cf 100, a1 4, a2 0.1, b1 3, b2 1)."""
    controller = Controller.from_case(stickslip, "second-order")
    expected = 100 * (4 * S + 0.1) * (3 * S + 1) / S**2
    np.testing.assert_allclose(controller.law(S), expected, rtol=1e-13)


def test_to_tf_matches_the_frequency_response(stickslip):
    """python-control's TransferFunction (delays as order-6 Padé approximants) evaluated at
    s = 2πi f equals the frequency response: the 2 ms sensor delay's Padé error at 3 Hz
    ((ωτ)^13-small) is far below 1e-9."""
    pytest.importorskip("control")
    case = stickslip.replace(
        controllers={
            **{k: v for k, v in stickslip.controllers.items() if k != "ideal"},
            "soft": {"kind": "soft_speed", "inertia_compensation": 0.3},
            "zt": {"kind": "z_torque"},
        }
    )
    for name in ("stiff", "second-order", "matching-50", "soft", "zt"):
        controller = Controller.from_case(case, name)
        tf = controller.to_tf(pade_order=6)
        np.testing.assert_allclose(tf(S), controller.frequency_response(S), rtol=1e-9)


def test_controller_lookup_errors(stickslip):
    """A controller the case does not have is an InputError listing the names; a case without
    controllers names the section; the default is the first (stiff)."""
    assert controller_spec(stickslip)[0] == "stiff"
    with pytest.raises(InputError) as err:
        controller_spec(stickslip, "pid-9")
    assert err.value.parameter == "controller"
    assert "stiff" in err.value.message and "matching-100" in err.value.message
    bare = stickslip.replace(controllers=None, top_drive=None)
    with pytest.raises(InputError) as err:
        controller_spec(bare)
    assert err.value.where == "controllers"
    no_top = stickslip.replace(top_drive=None)
    with pytest.raises(InputError) as err:
        controller_spec(no_top, "stiff")
    assert err.value.where == "top_drive"
    assert controller_spec(no_top, "ideal")[1].kind == "speed"


def test_to_tf_without_python_control_names_the_extra(stickslip, monkeypatch):
    """python-control is optional: without it to_tf raises ImportError naming
    `pip install drillwave[control]` (a None entry in sys.modules blocks the import)."""
    monkeypatch.setitem(__import__("sys").modules, "control", None)
    with pytest.raises(ImportError, match=r"pip install drillwave\[control\]"):
        Controller.from_case(stickslip, "stiff").to_tf()
