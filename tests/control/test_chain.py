"""The compiled chain (Shor 2016 Fig. 5.2/5.7/5.14): its linear part (no limiter, small
signals) identified by driving chain_step with sines and compared with the product of the
blocks' responses (Controller.responses); fractional delays exact for a ramp; anti-windup;
closed loop on a semi-infinite pipe against the top-drive mobility; packing and errors."""

from __future__ import annotations

import math

import numpy as np
import pytest

from drillwave.case import load_case
from drillwave.control.chain import (
    N_PARAMS,
    N_STATE,
    P_DELAY,
    P_TLP,
    P_TLP2,
    R_SENSOR_SPEED,
    S_X1,
    ChainArrays,
    chain_step,
    check_delays,
    pack_chain,
)
from drillwave.control.controllers import Controller, pipe_mobility
from drillwave.errors import InputError


@pytest.fixture(scope="module")
def linear_case():
    """The stickslip case (Table 5.2 top drive) without the torque limit, with one
    controller of each kind (a PID with kd, soft_speed with half its inertia compensated, and
    impedance matching with the second-order torque low pass too)."""
    case = load_case("stickslip")
    vfd = case.top_drive.vfd.model_copy(update={"torque_limit": None})
    return case.replace(
        top_drive=case.top_drive.model_copy(update={"vfd": vfd}),
        controllers={
            "pid": {"kind": "pi", "kp": 38000, "ki": 100000, "kd": 50},
            "pi2": {"kind": "pi2", "cf": 100, "a1": 4, "a2": 0.1, "b1": 3, "b2": 1},
            "matching": {
                "kind": "impedance_matching",
                "kp": 38000,
                "ki": 100000,
                "fraction": 0.5,
            },
            "matching2": {
                "kind": "impedance_matching",
                "kp": 38000,
                "ki": 100000,
                "fraction": 1.0,
                "high_pass": 1.0,
                "low_pass": 0.45,
                "low_pass_order": 2,
            },
            "soft": {"kind": "soft_speed", "inertia_compensation": 0.5},
            "zt": {"kind": "z_torque"},
        },
    )


def _fit(t, y, f, window):
    """Complex amplitude H of y ≈ Im(H e^{iωt}) + c + d t over t > window (the integrators
    keep the constant and the ramp that a sine started from rest leaves)."""
    keep = t > window
    w = 2 * np.pi * f
    basis = np.column_stack([np.sin(w * t), np.cos(w * t), np.ones_like(t), t])[keep]
    c, *_ = np.linalg.lstsq(basis, y[keep], rcond=None)
    return c[0] + 1j * c[1]


def _open_loop(case, name, which, f, dt, duration):
    z0 = pipe_mobility(case)
    chain = pack_chain(case.top_drive, case.controllers[name], dt, z0)
    n = int(round(duration / dt))
    t = np.arange(n) * dt
    u = np.sin(2 * np.pi * f * t)
    y = np.empty(n)
    inputs = [0.0, 0.0, 0.0]
    for i in range(n):
        inputs[which] = u[i]
        y[i] = chain_step(chain.params, chain.state, chain.buffers, *inputs, dt)
    return _fit(t, y, f, duration / 2)


@pytest.mark.parametrize(
    "name,which",
    [
        ("pid", 0),
        ("pid", 1),
        ("pi2", 0),
        ("pi2", 1),
        ("matching", 1),
        ("matching", 2),
        ("matching2", 1),
        ("matching2", 2),
        ("soft", 0),
        ("soft", 1),
    ],
)
@pytest.mark.parametrize("f", [0.3, 1.3, 5.0])
def test_linear_chain_is_the_product_of_the_block_responses(linear_case, name, which, f):
    """Torque per set point (P_sp), per quill speed (−P_ω) and per pipe torque (−P_T),
    identified from the chain's steady response to a sine, against Controller.responses
    (built from the blocks' closed-form responses, not from the chain's code). Tolerance: the
    FOH steps are exact for piecewise-linear signals; a cascade of them on a smooth signal is
    off by O((ωΔt)²) (measured 1e-6 to 6e-4 here), so (ωΔt)² + 1e-5; the PID's derivative and
    soft_speed's acceleration are backward differences, first order: ωΔt. ``matching2``'s
    torque path is HP·LP² (low_pass_order 2): its second 0.45 s stage must be in the chain."""
    dt = 1e-3
    duration = 120.0 if name.startswith("matching") else 20.0  # the torque high pass settles
    measured = _open_loop(linear_case, name, which, f, dt, duration)
    controller = Controller.from_case(linear_case, name)
    expected = [p for p in controller.responses(2j * np.pi * f)]
    expected = [expected[0], -expected[1], -expected[2]][which]
    wdt = 2 * np.pi * f * dt
    first_order = (name == "pid" and which < 2) or (name == "soft" and which == 1)
    tolerance = wdt if first_order else wdt**2 + 1e-5
    assert abs(measured / expected - 1) < tolerance


def _closed_loop(case, name, f, dt, duration=30.0):
    """The chain on a quill of the top drive's inertia on a semi-infinite pipe (T_pipe = Z ω:
    nothing comes back), the quill integrated exactly with the motor torque held over a step;
    returns the complex speed response to a set-point sine."""
    z0 = pipe_mobility(case)
    impedance = 1.0 / z0
    chain = pack_chain(case.top_drive, case.controllers[name], dt, z0)
    inertia = chain.inertia_quill_kg_m2
    decay = math.exp(-impedance * dt / inertia)
    n = int(round(duration / dt))
    t = np.arange(n) * dt
    w = 0.0
    y = np.empty(n)
    for i in range(n):
        y[i] = w
        torque = chain_step(
            chain.params,
            chain.state,
            chain.buffers,
            math.sin(2 * math.pi * f * t[i]),
            w,
            impedance * w,
            dt,
        )
        w = w * decay + (1.0 - decay) * torque / impedance
    return _fit(t, y, f, duration / 2), inertia, impedance


@pytest.mark.parametrize("name", ["zt", "matching", "soft"])
@pytest.mark.parametrize("f", [0.3, 5.0])
def test_closed_loop_on_a_semi_infinite_pipe(linear_case, name, f):
    """A quill on a semi-infinite pipe (Shor 2016 eq. 5.24: T = Z ω for a wave leaving the top)
    follows ω/ω_sp = P_sp/(I s + Z(1 + P_T) + P_ω) (Controller.responses). z_torque's estimate
    loop can only be checked closed (its motor-torque loop needs the quill). The harness holds
    the torque over a step and the estimate uses the previous step: first order in Δt, so
    the error must be below 3 ωΔt at Δt = 0.2 ms and shrink about fivefold from Δt = 1 ms."""
    s = 2j * np.pi * f
    controller = Controller.from_case(linear_case, name)
    p_sp, p_w, p_t = controller.responses(s)
    errors = []
    duration = 100.0 if name == "matching" else 30.0  # the 5 s torque high pass settles
    for dt in (1e-3, 2e-4):
        measured, inertia, impedance = _closed_loop(linear_case, name, f, dt, duration)
        expected = p_sp / (inertia * s + impedance * (1 + p_t) + p_w)
        errors.append(abs(measured / expected - 1))
    assert errors[1] < 3 * 2 * np.pi * f * 2e-4
    assert errors[0] / errors[1] > 3.0


def test_fractional_sensor_delay_is_exact_for_a_ramp():
    """A 2 ms sensor delay at a 0.7 ms chain step is not rounded: with a P controller (kp = 1,
    no filters) the torque is −kp ω(t − 2 ms) for a ramp ω, to round-off."""
    case = load_case("stickslip")
    top_drive = case.top_drive.model_copy(
        update={
            "encoder_filter": 0.0,
            "vfd": case.top_drive.vfd.model_copy(update={"cutoff": None, "torque_limit": None}),
        }
    )
    spec = case.replace(controllers={"p": {"kind": "pi", "kp": 1.0, "ki": 0.0}}).controllers["p"]
    dt = 7e-4
    chain = pack_chain(top_drive, spec, dt, 0.00456)
    t = np.arange(300) * dt
    out = [chain_step(chain.params, chain.state, chain.buffers, 0.0, 3.0 * x, 0.0, dt) for x in t]
    np.testing.assert_allclose(out, -3.0 * np.maximum(t - 0.002, 0.0), atol=1e-12)


def test_anti_windup_in_the_chain():
    """Stiff PI of Table 5.2 (38000/100000, limit 40000 N·m) commanded 60 rpm from rest with
    the quill held: the torque sits at the limit, and the integral stops where the command
    reaches it (clamping) instead of winding up: ki·∫e stays below 40000 + 38000·|e| after 2 s
    at the limit, whereas the unclamped integral would be ki·2π·2 s = 1.26e6 N·m."""
    case = load_case("stickslip")
    chain = pack_chain(case.top_drive, case.controllers["stiff"], 1e-3, pipe_mobility(case))
    out = [
        chain_step(chain.params, chain.state, chain.buffers, 2 * np.pi, 0.0, 0.0, 1e-3)
        for _ in range(2000)
    ]
    assert max(out) == pytest.approx(40000.0)
    assert out[-1] == pytest.approx(40000.0)
    integral = chain.state[S_X1]
    assert 100000.0 * integral < 40000.0
    # the quill now reaches the set point: the torque leaves the limit within a few steps
    after = [
        chain_step(chain.params, chain.state, chain.buffers, 2 * np.pi, 2 * np.pi, 0.0, 1e-3)
        for _ in range(20)
    ]
    assert after[-1] < 40000.0 * 0.5


def test_gear_ratio_puts_everything_on_the_quill():
    """Motor to quill n = 5: the quill sees n² × 1200 kg·m² and n × 40000 N·m."""
    case = load_case("stickslip")
    top_drive = case.top_drive.model_copy(update={"gear_ratio": 5.0})
    chain = pack_chain(top_drive, case.controllers["stiff"], 1e-3, pipe_mobility(case))
    assert chain.inertia_quill_kg_m2 == pytest.approx(25 * 1200.0)
    assert chain.torque_limit_quill_nm == pytest.approx(5 * 40000.0)


def test_pack_chain_layout_and_fresh_copy():
    """Table 5.2's delays: 2 ms sensor delay is two whole steps at 1 ms (buffer width 4 = the
    longest delay + 2); fresh() gives an independent copy at rest."""
    case = load_case("stickslip")
    chain = pack_chain(case.top_drive, case.controllers["stiff"], 1e-3, pipe_mobility(case))
    assert isinstance(chain, ChainArrays)
    assert chain.buffers.shape == (5, 4)
    assert chain.params[P_DELAY + 2 * R_SENSOR_SPEED] == 2.0
    assert chain.loop_delay_s == pytest.approx(0.002)
    chain_step(chain.params, chain.state, chain.buffers, 1.0, 0.0, 0.0, 1e-3)
    again = chain.fresh()
    assert not np.any(again.state) and not np.any(again.buffers)
    assert np.any(chain.state)


def test_low_pass_order_two_packs_a_second_stage_of_the_same_filter(linear_case):
    """low_pass_order 2 (Shor 2016 Fig. 5.14's LP as two first-order stages): the second
    stage's coefficients are those of the first (a = exp(−Δt/0.45 s)); order 1 leaves it a
    pass-through (0, 1, 0), so its chain is the order-1 chain of before."""
    z0 = pipe_mobility(linear_case)
    two = pack_chain(linear_case.top_drive, linear_case.controllers["matching2"], 1e-3, z0)
    one = pack_chain(linear_case.top_drive, linear_case.controllers["matching"], 1e-3, z0)
    assert linear_case.controllers["matching"].low_pass_order == 1
    assert np.array_equal(two.params[P_TLP2 : P_TLP2 + 3], two.params[P_TLP : P_TLP + 3])
    assert two.params[P_TLP2] == pytest.approx(math.exp(-1e-3 / 0.45), rel=1e-12)
    assert tuple(one.params[P_TLP2 : P_TLP2 + 3]) == (0.0, 1.0, 0.0)
    assert two.state.size == N_STATE and two.params.size == N_PARAMS


def test_chain_step_refuses_another_step():
    """The buffers and coefficients are for the packed step: another dt is an error."""
    case = load_case("stickslip")
    chain = pack_chain(case.top_drive, case.controllers["stiff"], 1e-3, pipe_mobility(case))
    with pytest.raises(ValueError, match="packed"):
        chain_step(chain.params, chain.state, chain.buffers, 0.0, 0.0, 0.0, 2e-3)


def test_pack_chain_errors_name_the_parameter():
    """A speed controller has no chain; a chain needs a top drive and a positive step."""
    case = load_case("stickslip")
    with pytest.raises(InputError) as err:
        pack_chain(case.top_drive, case.controllers["ideal"], 1e-3, 0.0045)
    assert err.value.parameter == "controller"
    with pytest.raises(InputError) as err:
        pack_chain(None, case.controllers["stiff"], 1e-3, 0.0045)
    assert err.value.parameter == "top_drive"
    with pytest.raises(InputError) as err:
        pack_chain(case.top_drive, case.controllers["stiff"], -1e-3, 0.0045)
    assert err.value.parameter == "dt_s"
    with pytest.raises(InputError) as err:
        pack_chain(case.top_drive, case.controllers["stiff"], 1e-3, 0.0)
    assert err.value.parameter == "pipe_mobility_rad_per_nm_s"


def test_check_delays_refuses_a_delay_longer_than_the_run():
    """A delay not shorter than the run would never reach the top drive: an InputError naming
    the field; Table 5.2's 2 ms passes for any run longer than that."""
    case = load_case("stickslip")
    check_delays(case.top_drive, 1.0)
    with pytest.raises(InputError) as err:
        check_delays(case.top_drive, 0.001)
    assert err.value.where == "top_drive.sensor_delay"
    vfd = case.top_drive.vfd.model_copy(update={"delay": 0.6})
    slow = case.top_drive.model_copy(update={"controller_delay": 0.6, "vfd": vfd})
    with pytest.raises(InputError) as err:
        check_delays(slow, 1.0)
    assert err.value.where == "top_drive"
