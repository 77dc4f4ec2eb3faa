"""Distributed stiction along the string (Aarsnes & Shor 2018; Shor 2016 §3.4.4).

Source: soft-string torque and drag (:func:`drillwave.mechanics.torque_drag.torque_drag`,
Johancsik et al. 1984) run with the *static* friction factors in the rotating off-bottom mode:
its surface torque is the accumulated static friction the top must overcome before the bit
turns, and ``∫ T(z) / (G J) dz`` the twist stored in the string at that moment (quasi-static
equilibrium of a string that holds at every contact at its static limit). The time-domain
line takes its normal forces from the same torque and drag, but lumps them at the nodes and
applies them through the kernel's stick/slip junctions — the comparison checks the stick
logic, the accumulation along the string and the break-out, not the normal force itself.
"""

from __future__ import annotations

import numpy as np
import pytest

from drillwave.mechanics.torque_drag import torque_drag
from drillwave.model import build_model
from drillwave.time import run_line, time_line

STATIC, KINETIC = 0.3, 0.2
RAMP = 0.01  # top acceleration [rad/s²]: quasi-static (top speed ≪ stick speed at break-out)


def _inclined(uniform_pipe_case, **damping):
    """1000 m of 5 in pipe, kick-off at 200 m, 6°/30 m to 60°, held to 1000 m; air-filled
    hole (no buoyancy), static 0.3 / kinetic 0.2."""
    case = uniform_pipe_case(
        length=1000.0,
        loss_factor=0.0,
        **damping,
        friction={
            "cased": KINETIC,
            "open_hole": KINETIC,
            "static_cased": STATIC,
            "static_open_hole": STATIC,
        },
        extra={
            "well": {
                "plan": {
                    "type": "build_and_hold",
                    "kickoff_md": 200.0,
                    "build_rate": 6.0,
                    "hold_inclination": 60.0,
                    "total_depth": 1000.0,
                },
                "hole_diameter": 0.2159,
            }
        },
    )
    return build_model(case, motion="torsional")


@pytest.fixture(scope="module")
def inclined_model(uniform_pipe_case):
    """The inclined string without damping."""
    return _inclined(uniform_pipe_case)


@pytest.fixture(scope="module")
def static_reference(inclined_model):
    """Torque and drag with the static factors: surface torque and stored twist."""
    grid = inclined_model.grid
    td = torque_drag(
        grid,
        mud_density_kg_m3=0.0,
        friction_cased=STATIC,
        friction_open_hole=STATIC,
        modes=("rotating",),
    )
    torque = td.torque_nm["rotating"]
    stiffness = inclined_model.line.stiffness
    twist = float(np.sum(0.5 * (torque[1:] + torque[:-1]) * np.diff(grid.node_md_m) / stiffness))
    return float(torque[0]), twist


@pytest.fixture(scope="module")
def ramp_run(inclined_model):
    line = time_line(inclined_model, cell_length_m=20.0)  # 1000 m: a whole number of cells
    duration = 30.0
    run = run_line(
        line,
        duration,
        top="speed",
        bit="free",
        setpoint_rad_s=RAMP * line.chain_times(duration),
        output_rate_hz=1000.0,
    )
    return line, run


def test_the_line_lumps_the_static_friction_of_torque_and_drag(ramp_run, static_reference):
    """The static limits at the nodes add up to the torque-and-drag static surface torque
    (lumping conserves the integral; round-off)."""
    line, _ = ramp_run
    surface, _ = static_reference
    assert line.node_static_friction.sum() == pytest.approx(surface, rel=1e-9)
    ratio = (
        line.node_kinetic_friction[line.node_static_friction > 0]
        / line.node_static_friction[line.node_static_friction > 0]
    )
    np.testing.assert_allclose(ratio, KINETIC / STATIC, rtol=1e-12)


def test_bit_holds_until_the_static_friction_is_overcome(ramp_run, static_reference):
    """Under a slow speed ramp the bit stays exactly still while the top torque is below the
    accumulated static friction, breaks out when it reaches it (within 1 %: the top torque
    also carries the ramp's small dynamic part, Z·α·L/c ≈ 1 N·m, and the slips' quantum;
    measured 0.05 %), and then turns with the string."""
    _, run = ramp_run
    surface, _ = static_reference
    moving = np.flatnonzero(run.bit_speed_rad_s != 0.0)
    assert moving.size
    first = moving[0]
    assert run.time_s[first] > 5.0  # it did hold for a while
    assert np.all(run.bit_speed_rad_s[:first] == 0.0)
    assert np.all(run.top_torque_nm[:first] < surface * (1 + 1e-3))
    assert run.top_torque_nm[first] == pytest.approx(surface, rel=0.01)
    assert run.stuck_nodes[0] == run.friction_nodes  # all held at rest
    late = run.time_s > run.time_s[-1] - 5.0
    assert np.mean(run.bit_speed_rad_s[late]) > 0.5 * np.mean(run.top_speed_rad_s[late])


def test_stored_twist_matches_the_static_integral(ramp_run, static_reference):
    """At break-out the twist (top angle, the bit not having moved) equals ∫ T/(GJ) dz of the
    static torque profile. Tolerance 1 %: the friction is lumped at nodes 20 m apart, which
    changes the integral only at second order (measured 4e-5)."""
    _, run = ramp_run
    _, twist = static_reference
    first = np.flatnonzero(run.bit_speed_rad_s != 0.0)[0]
    angle = np.trapezoid(run.top_speed_rad_s[: first + 1], run.time_s[: first + 1])
    assert angle == pytest.approx(twist, rel=0.01)


def test_a_twisted_string_below_its_static_limit_does_not_creep(uniform_pipe_case):
    """Twist the string to about half its break-out angle with a smooth speed pulse, then hold
    the top: every wall contact and the bit stay exactly still (a stick phase, not a
    regularised law that creeps), and once viscous damping (0.5 N·m·s/m) has taken the
    waves trapped in the frictionless vertical part, the stored torque stays constant."""
    line = time_line(_inclined(uniform_pipe_case, torsional_constant=0.5), cell_length_m=20.0)
    duration = 30.0
    times = line.chain_times(duration)
    pulse = np.where(times < 8.0, 0.125 * np.sin(np.pi * times / 8.0) ** 2, 0.0)  # ≈ 0.5 rad
    run = run_line(
        line,
        duration,
        top="speed",
        bit="free",
        setpoint_rad_s=pulse,
        output_rate_hz=200.0,
        probe_positions_m=[700.0, 900.0],
    )
    hold = run.time_s > 10.0
    assert np.all(run.bit_speed_rad_s[hold] == 0.0)
    assert np.all(run.probe_speed_rad_s[:, hold] == 0.0)
    assert np.all(np.diff(run.stuck_nodes[hold]) == 0)
    assert run.stuck_nodes[-1] > 0
    torque = run.top_torque_nm[run.time_s > 25.0]
    assert torque[0] > 300.0  # the string is loaded
    assert np.ptp(torque) < 1e-6 * torque[0]
