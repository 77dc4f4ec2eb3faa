"""The top-drive end of the kernel: a quill mass driven by the control chain (Shor 2016 §5.2,
Fig. 5.7) against the pipe, integrated at the chain step with the incoming wave interpolated.

Source: the closed loop in the frequency domain, built here from independent pieces — the
PI law ``C(s) = kp + ki/s`` (eq. 5.3), the quill's ``J s``, and the string's input impedance
at the top from the transfer-matrix engine (``1 / driving_point_mobility`` with a free top):
``ω_top / ω_sp = C / (J s + C + Z_in)``; the bit then follows by the engine's own transfer
``ω_bit / ω_top``.
"""

from __future__ import annotations

import math
from types import SimpleNamespace

import numpy as np
import pytest

from drillwave.attachments import Attachment
from drillwave.control.chain import pack_chain
from drillwave.frequency.solve import Source, driving_point_mobility, solve
from drillwave.model import build_model
from drillwave.time import run_line, time_line

C_TORSION = math.sqrt(79.3e9 / 7850.0)
INERTIA = 500.0  # quill inertia [kg·m²]
KP, KI = 400.0, 800.0  # a soft PI [N·m·s/rad], [N·m/rad]


def _plain_top_drive():
    """A top drive with no filters, delays or limit: the chain is the PI alone."""
    return SimpleNamespace(
        inertia=INERTIA,
        quill_inertia_kg_m2=INERTIA,
        quill_torque_limit_nm=None,
        vfd=SimpleNamespace(cutoff=None, delay=0.0, torque_limit=None),
        encoder_filter=0.0,
        speed_filter=0.0,
        sensor_delay=0.0,
        controller_delay=0.0,
        gear_ratio=1.0,
        friction=SimpleNamespace(torque=0.0, viscous=0.0),
    )


def _amplitude(t, x, f):
    basis = np.column_stack([np.exp(2j * np.pi * f * t).real, np.exp(2j * np.pi * f * t).imag])
    basis = np.column_stack([basis, np.ones_like(t)])
    coef, *_ = np.linalg.lstsq(basis, x, rcond=None)
    return math.hypot(coef[0], coef[1])


@pytest.fixture(scope="module")
def string_model(uniform_pipe_case):
    case = uniform_pipe_case(length=1000.0, loss_factor=0.0, torsional_constant=0.1)
    return build_model(case, motion="torsional")


@pytest.mark.parametrize("fraction", [0.5, 1.5])
def test_pi_top_drive_matches_the_closed_loop_transfer_function(string_model, fraction):
    """|ω_top/ω_sp| and |ω_bit/ω_sp| in harmonic steady state against the closed loop of the
    frequency domain (module docstring), at 0.5 and 1.5 times c/(4L). Tolerance 1 %: the
    quill is integrated by backward Euler at the 1 ms chain step (amplitude error of order
    (ω h)² ≈ 1e-4) and the PI by the trapezoid rule; the string's own error is below 1e-5
    (test_characteristics)."""
    model = string_model
    f = fraction * C_TORSION / 4000.0
    s = 2j * math.pi * f
    damping = model.damping_per_length([f])
    mobility = driving_point_mobility(
        model.line,
        [f],
        0,
        motion="torsional",
        top=Attachment.free(),
        bit=Attachment.free(),
        damping_per_length=damping,
    )[0]
    controller = KP + KI / s
    top_over_sp = controller / (INERTIA * s + controller + 1.0 / mobility)
    along = solve(
        model.line,
        [f],
        motion="torsional",
        top=Attachment.free(),
        bit=Attachment.free(),
        sources=[Source(0, 1.0, kind="displacement")],
        damping_per_length=damping,
    ).displacement[:, 0]
    bit_over_sp = top_over_sp * along[-1] / along[0]

    line = time_line(model, cell_length_m=10.0)
    h = line.chain_dt_s()
    chain = pack_chain(
        _plain_top_drive(),
        SimpleNamespace(kind="pi", kp=KP, ki=KI, kd=0.0),
        h,
        line.top_mobility,
    )
    duration = 40.0
    times = line.chain_times(duration)
    run = run_line(
        line,
        duration,
        top="top_drive",
        bit="free",
        chain=chain,
        setpoint_rad_s=np.sin(2 * np.pi * f * times),
    )
    assert run.stable
    keep = run.time_s >= duration - math.floor(8 * f) / f
    t = run.time_s[keep]
    assert _amplitude(t, run.top_speed[keep], f) == pytest.approx(abs(top_over_sp), rel=0.01)
    assert _amplitude(t, run.bit_speed[keep], f) == pytest.approx(abs(bit_over_sp), rel=0.01)
    # the motor torque balances the quill's inertia and the pipe: J dω/dt = T_m − T_pipe
    dwdt = np.gradient(run.top_speed, run.time_s)
    np.testing.assert_allclose(
        run.motor_torque_nm[keep] - run.top_torque_nm[keep],
        INERTIA * dwdt[keep],
        atol=0.02 * np.max(np.abs(run.motor_torque_nm[keep])),
    )


def test_top_drive_run_keeps_the_chain_unchanged_and_refuses_a_wrong_step(string_model):
    """The packed chain is copied (two runs give the same result); a chain packed for another
    step is refused, naming chain_dt_s."""
    from drillwave.errors import InputError

    line = time_line(string_model, cell_length_m=50.0)
    h = line.chain_dt_s()
    chain = pack_chain(
        _plain_top_drive(),
        SimpleNamespace(kind="pi", kp=KP, ki=KI, kd=0.0),
        h,
        line.top_mobility,
    )
    first = run_line(line, 2.0, top="top_drive", bit="free", chain=chain, setpoint_rad_s=1.0)
    second = run_line(line, 2.0, top="top_drive", bit="free", chain=chain, setpoint_rad_s=1.0)
    np.testing.assert_array_equal(first.top_speed, second.top_speed)
    assert np.all(chain.state == 0)
    other = pack_chain(
        _plain_top_drive(),
        SimpleNamespace(kind="pi", kp=KP, ki=KI, kd=0.0),
        h / 2,
        line.top_mobility,
    )
    with pytest.raises(InputError) as err:
        run_line(line, 2.0, top="top_drive", bit="free", chain=other, setpoint_rad_s=1.0)
    assert err.value.parameter == "chain_dt_s"
    with pytest.raises(InputError) as err:
        run_line(line, 2.0, top="top_drive", bit="free", setpoint_rad_s=1.0)
    assert err.value.parameter == "chain"


def test_an_unstable_loop_stops_with_a_warning(string_model):
    """A controller with negative feedback sign (kp < 0 through a hand-packed chain) drives the
    loop unstable: the run stops with stable=False and a warning, and returns no NaN."""
    line = time_line(string_model, cell_length_m=50.0)
    h = line.chain_dt_s()
    chain = pack_chain(
        _plain_top_drive(),
        SimpleNamespace(kind="pi", kp=KP, ki=KI, kd=0.0),
        h,
        line.top_mobility,
    )
    from drillwave.control import chain as chain_module

    chain.params[chain_module.P_KP] = -20000.0  # positive feedback
    run = run_line(line, 30.0, top="top_drive", bit="free", chain=chain, setpoint_rad_s=1.0)
    assert not run.stable
    assert any("blew up" in w for w in run.warnings)
    assert run.time_s[-1] < 30.0
    for values in (run.top_speed, run.bit_speed, run.top_load, run.motor_load):
        assert np.all(np.isfinite(values))
