"""The bit–rock law of the time domain (Shor 2016 eq. 5.17, Table 5.3, §5.3.2–5.3.3).

Sources: eq. 5.17 evaluated by hand with Table 5.3's a = 100, b = 30, c = 4000; the
statics of a twisted pipe (T = GJ θ / L, J_p from the geometry); the steady state of a bit
turning at the top's speed (the pipe then carries exactly the law's torque at that speed);
the small-signal reflection at a bit whose torque falls with speed (a negative slope larger
than nothing reflects more than it receives: self-excited stick-slip below √(a/b)).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from drillwave.errors import InputError
from drillwave.model import build_model
from drillwave.time import BitLaw, run_line, time_line

CUTOFF = 0.5  # [rad/s]


def test_law_values_by_hand():
    """Eq. 5.17 with Table 5.3: τ = 100/|ω| + 30|ω| + 4000, saturated at the cutoff."""
    law = BitLaw.table_5_3(cutoff_speed_rad_s=CUTOFF)
    assert law.torque(2.0) == pytest.approx(100 / 2 + 30 * 2 + 4000, rel=1e-15)
    assert law.torque(-6.0) == pytest.approx(100 / 6 + 30 * 6 + 4000, rel=1e-15)
    np.testing.assert_allclose(law.torque([0.1, 0.0]), 100 / 0.5 + 15 + 4000, rtol=1e-15)
    assert law.static_torque_nm == pytest.approx(4215.0, rel=1e-15)
    assert law.minimum_speed_rad_s == pytest.approx(math.sqrt(100 / 30), rel=1e-15)
    double = law.at_wob(20e3, 10e3)
    assert double.torque(2.0) == pytest.approx(2 * law.torque(2.0), rel=1e-15)
    np.testing.assert_allclose(
        double.kernel_parameters(), [200.0, 60.0, 8000.0, CUTOFF], rtol=1e-15
    )


@pytest.mark.parametrize(
    ("field", "value"),
    [("a", -1.0), ("b", math.nan), ("c", "x"), ("cutoff_speed_rad_s", 0.0), ("wob_scale", 0.0)],
)
def test_law_validation_names_the_field(field, value):
    """Each bad coefficient is an InputError naming it."""
    args = {"a": 100.0, "b": 30.0, "c": 4000.0, "cutoff_speed_rad_s": CUTOFF, field: value}
    with pytest.raises(InputError) as err:
        BitLaw(**args)
    assert err.value.parameter == field


def test_a_law_without_torque_is_refused():
    with pytest.raises(InputError) as err:
        BitLaw(a=0, b=0, c=0, cutoff_speed_rad_s=1.0)
    assert err.value.parameter == "bit"
    with pytest.raises(InputError) as err:
        BitLaw.table_5_3(1.0).at_wob(0.0, 1e4)
    assert err.value.parameter == "wob_n"


@pytest.fixture(scope="module")
def short_model(uniform_pipe_case):
    """100 m of 5 in pipe with some viscous damping (waves settle within seconds)."""
    case = uniform_pipe_case(length=100.0, loss_factor=0.0, torsional_constant=2.0)
    return build_model(case, motion="torsional")


def _stiffness():
    polar = math.pi / 32 * (0.127**4 - 0.1086**4)
    return 79.3e9 * polar / 100.0  # GJ/L [N·m/rad]


def test_stuck_bit_holds_until_the_law_at_the_cutoff_then_breaks_free(short_model):
    """Slow top ramp: the bit stays exactly still while the torque on it is below
    law(cutoff) = 4215 N·m, the torque on it equals the pipe's twist GJθ/L (statics; 1 %:
    the ramp's small dynamic part), and it breaks free once that value is passed."""
    law = BitLaw.table_5_3(cutoff_speed_rad_s=CUTOFF)
    line = time_line(short_model, cell_length_m=5.0)
    duration, ramp = 6.0, 0.05
    times = line.chain_times(duration)
    run = run_line(
        line, duration, top="speed", bit=law, setpoint_rad_s=ramp * times, output_rate_hz=1000.0
    )
    moving = np.flatnonzero(run.bit_speed_rad_s != 0.0)
    assert moving.size
    first = moving[0]
    assert np.all(run.bit_stuck[:first]) and not run.bit_stuck[first + 5]
    stuck_torque = run.bit_torque_nm[:first]
    assert np.max(stuck_torque) <= law.static_torque_nm * (1 + 1e-12)
    assert stuck_torque[-1] == pytest.approx(law.static_torque_nm, rel=0.01)
    twist = 0.5 * ramp * run.time_s[first - 1] ** 2
    assert stuck_torque[-1] == pytest.approx(_stiffness() * twist, rel=0.01)


def test_stuck_bit_does_not_creep(short_model):
    """Twisted to about 80 % of the break-out torque and held: the bit stays exactly at rest
    and the torque on it stays constant (no regularisation that lets it creep)."""
    law = BitLaw.table_5_3(cutoff_speed_rad_s=CUTOFF)
    line = time_line(short_model, cell_length_m=5.0)
    duration = 12.0
    times = line.chain_times(duration)
    angle = 0.8 * law.static_torque_nm / _stiffness()
    pulse = np.where(times < 2.0, angle / 1.0 * np.sin(np.pi * times / 2.0) ** 2, 0.0)
    run = run_line(line, duration, top="speed", bit=law, setpoint_rad_s=pulse)
    assert np.all(run.bit_speed_rad_s == 0.0) and np.all(run.bit_stuck)
    held = run.bit_torque_nm[run.time_s > 8.0]
    assert held[0] == pytest.approx(0.8 * law.static_torque_nm, rel=0.01)
    assert np.ptp(held) < 1e-6 * held[0]


@pytest.mark.parametrize("inertia", [0.0, 40.0])
def test_turning_bit_carries_the_law_torque(short_model, inertia):
    """Top at 6 rad/s (above √(a/b), where the law stiffens with speed): the bit settles at
    the top's speed and the torque on it is eq. 5.17 at 6 rad/s (1e-5: what remains of the
    transient), the top's that plus the dampers' drag, with and without a BHA inertia at
    the bit (backward Euler at the chain step)."""
    law = BitLaw.table_5_3(cutoff_speed_rad_s=CUTOFF)
    line = time_line(short_model, cell_length_m=5.0, bit_inertia_kg_m2=inertia)
    duration = 15.0
    times = line.chain_times(duration)
    speed = 6.0 * np.minimum(times / 3.0, 1.0)
    run = run_line(line, duration, top="speed", bit=law, setpoint_rad_s=speed)
    end = run.time_s > duration - 1.0
    np.testing.assert_allclose(run.bit_speed_rad_s[end], 6.0, rtol=1e-5)
    np.testing.assert_allclose(run.bit_torque_nm[end], law.torque(6.0), rtol=1e-5)
    # the pipe at the top also carries the viscous drag of the string below it
    drag = 6.0 * line.node_damping[1:].sum()
    np.testing.assert_allclose(run.top_torque_nm[end], law.torque(6.0) + drag, rtol=1e-5)


def test_velocity_weakening_gives_stick_slip(uniform_pipe_case):
    """Top at 1 rad/s, below √(a/b) = 1.83 rad/s: the law's slope b − a/ω² = −70 N·m·s/rad
    makes the bit reflect more than it receives (|(Z + 70)/(Z − 70)| > 1 for an undamped
    pipe), so oscillations grow until the bit sticks: it sticks and slips repeatedly. At
    6 rad/s the same string turns steadily (previous test)."""
    case = uniform_pipe_case(length=100.0, loss_factor=0.0)
    line = time_line(build_model(case, motion="torsional"), cell_length_m=5.0)
    law = BitLaw.table_5_3(cutoff_speed_rad_s=CUTOFF)
    duration = 20.0
    times = line.chain_times(duration)
    run = run_line(line, duration, top="speed", bit=law, setpoint_rad_s=np.minimum(times, 1.0))
    late = run.time_s > 10.0
    stuck = run.bit_stuck[late]
    assert 0.02 < np.mean(stuck) < 0.98
    assert np.count_nonzero(np.diff(stuck.astype(int)) == 1) >= 3  # repeated sticking
    assert np.max(run.bit_speed_rad_s[late]) > 1.5  # the slip phases overshoot the top


def test_law_from_the_case_section(stickslip_case):
    """The embedded stickslip case's bit_rock section is Table 5.3 (its cutoff the case's);
    with a reference WOB the law scales with the weight (proportional), and a zero weight is
    refused (off bottom the bit is free)."""
    law = BitLaw.from_case(stickslip_case)
    assert (law.a, law.b, law.c) == (100.0, 30.0, 4000.0)
    assert law.cutoff_speed_rad_s == pytest.approx(stickslip_case.bit_rock.cutoff_speed)
    rock = stickslip_case.bit_rock.model_copy(update={"reference_wob": 1e5})
    case = stickslip_case.model_copy(update={"bit_rock": rock})
    assert BitLaw.from_case(case, wob_n=5e4).wob_scale == pytest.approx(0.5, rel=1e-15)
    with pytest.raises(InputError) as err:
        BitLaw.from_case(case, wob_n=0.0)
    assert err.value.parameter == "wob_n"
    with pytest.raises(InputError) as err:
        BitLaw.from_case(stickslip_case.model_copy(update={"bit_rock": None}))
    assert err.value.where == "bit_rock"
