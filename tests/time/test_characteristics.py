"""The wave kernel against closed forms and the transfer-matrix engine (Shor 2016 §3.3, §5.3).

Sources: the travelling-wave solution of the lossless wave equation (d'Alembert), the
characteristic impedance ``Z = J_p √(ρG)`` of Shor (2016) eq. 5.24 computed here from the
pipe's geometry, the reflection coefficient ``(Z2 − Z1)/(Z2 + Z1)`` of a junction of two
lines, energy conservation of a lossless line, and the steady harmonic response of the
frequency-domain engine (:func:`drillwave.frequency.solve.solve`) — code that shares nothing
with the kernel but the model.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from drillwave.attachments import Attachment
from drillwave.errors import InputError
from drillwave.frequency.solve import Source, solve
from drillwave.model import build_model
from drillwave.time import TimeLine, run_line, time_line

G, RHO = 79.3e9, 7850.0
OD, ID = 0.127, 0.1086
HOLE = 0.2159


def polar(od, id_):
    return math.pi / 32 * (od**4 - id_**4)


def impedance(od, id_):
    """Shor (2016) eq. 5.24 by hand: Z = J_p √(ρ G)."""
    return polar(od, id_) * math.sqrt(RHO * G)


C_TORSION = math.sqrt(G / RHO)


@pytest.fixture(scope="module")
def uniform_model(uniform_pipe_case):
    """1000 m of 5 in drill pipe, vertical, no damping, torsional."""
    case = uniform_pipe_case(length=1000.0, loss_factor=0.0)
    return build_model(case, motion="torsional")


@pytest.fixture(scope="module")
def uniform_line(uniform_model):
    """100 cells of 10 m: the string is a whole number of cells."""
    return time_line(uniform_model, cell_length_m=10.0)


def test_cells_have_equal_travel_time_and_the_pipe_impedance(uniform_line):
    """Cells: one section of 100 cells, dt = cell / c, impedance of eq. 5.24 (by hand)."""
    line = uniform_line
    assert line.n_cells == 100
    assert line.time_step_s == pytest.approx(10.0 / C_TORSION, rel=1e-12)
    np.testing.assert_allclose(line.cell_impedance, impedance(OD, ID), rtol=1e-12)
    assert line.travel_time_s == pytest.approx(1000.0 / C_TORSION, rel=1e-12)
    assert not line.warnings
    assert np.all(line.node_damping == 0) and np.all(line.node_static_friction == 0)


def test_section_rounding_keeps_each_boundary_within_half_a_step(uniform_pipe_case):
    """Documented rounding: every section boundary is reached within dt/2 of its true travel
    time (cumulative rounding), whatever the cell length."""
    string = [
        {"kind": "drill_pipe", "length": 433.0, "od": OD, "id": ID},
        {"kind": "drill_pipe", "length": 77.0, "od": 0.1524, "id": 0.1143},
        {"kind": "drill_pipe", "length": 490.0, "od": 0.2032, "id": 0.0508},
        {"kind": "bit", "od": HOLE},
    ]
    case = uniform_pipe_case(length=1000.0, loss_factor=0.0, extra={"string": string})
    model = build_model(case, motion="torsional")
    for cell in (9.144, 13.0, 31.0):
        line = time_line(model, cell_length_m=cell)
        dt = line.time_step_s
        true = np.cumsum([s.travel_time_s for s in line.sections])
        kept = np.cumsum([s.model_travel_time_s for s in line.sections])
        assert np.all(np.abs(kept - true) <= 0.5 * dt * (1 + 1e-9))
        # boundaries sit on nodes, at their own MD
        for s in line.sections:
            assert np.min(np.abs(line.node_md_m - s.md_bottom_m)) < 1e-9


def test_speed_step_closed_form(uniform_line):
    """d'Alembert for a lossless string, top speed stepped by Δω, free bit: the front reaches
    the bit after L/c (one step of discretisation allowed: the step is applied over the first
    wave step), the bit turns at 2Δω until 3L/c and then stops, and the top torque is
    Z·Δω (Z by hand, eq. 5.24) until the reflection returns at 2L/c. Tolerances: times one
    wave step (the issue's), amplitudes 1e-9 (the scheme is exact at CFL = 1; round-off)."""
    line = uniform_line
    dt, travel = line.time_step_s, line.travel_time_s
    dw = 2.0
    run = run_line(
        line, 4.5 * travel, top="speed", bit="free", setpoint_rad_s=dw, output_rate_hz=1 / dt
    )
    t = run.time_s
    assert run.stable and not run.warnings
    t_top = t[np.argmax(run.top_speed > 0.5 * dw)]
    t_bit = t[np.argmax(run.bit_speed > 0.5 * dw)]
    assert abs((t_bit - t_top) - travel) <= dt * (1 + 1e-9)
    turning = (t > t_top + travel + 0.5 * dt) & (t < t_top + 3 * travel - 0.5 * dt)
    np.testing.assert_allclose(run.bit_speed[turning], 2 * dw, rtol=1e-9)
    stopped = (t > t_top + 3 * travel + 0.5 * dt) & (t < t_top + 4.4 * travel)
    np.testing.assert_allclose(run.bit_speed[stopped], 0.0, atol=1e-9 * dw)
    before = (t >= t_top) & (t < t_top + 2 * travel - 0.5 * dt)
    np.testing.assert_allclose(run.top_torque_nm[before], impedance(OD, ID) * dw, rtol=1e-9)
    assert np.all(run.bit_torque_nm == 0)


def test_impedance_step_reflects_the_textbook_coefficient(uniform_pipe_case):
    """A torque wave meeting a change of pipe reflects R = (Z2 − Z1)/(Z2 + Z1) of itself
    (impedances by hand, eq. 5.24). The top is speed-stepped; once the reflection is back the
    top torque is Z1 Δω (1 + 2R) (incident, plus the reflection doubled at the speed-held top)
    until the next arrival at 4 T1. The issue asks 1 %; the junction is exact at CFL = 1, so
    the test holds it to 1e-9 for a thin-to-thick and a thick-to-thin step."""
    pipes = [(OD, ID), (0.2032, 0.0714)]
    for upper, lower in (pipes, pipes[::-1]):
        string = [
            {"kind": "drill_pipe", "length": 500.0, "od": upper[0], "id": upper[1]},
            {"kind": "drill_pipe", "length": 500.0, "od": lower[0], "id": lower[1]},
            {"kind": "bit", "od": 0.25},
        ]
        case = uniform_pipe_case(
            length=1000.0,
            loss_factor=0.0,
            extra={
                "string": string,
                "well": {"plan": {"type": "vertical", "total_depth": 1000.0}, "hole_diameter": 0.3},
            },
        )
        line = time_line(build_model(case, motion="torsional"), cell_length_m=10.0)
        z1, z2 = impedance(*upper), impedance(*lower)
        reflection = (z2 - z1) / (z2 + z1)
        half = line.travel_time_s / 2
        dw = 1.0
        run = run_line(line, 3.9 * half, top="speed", bit="free", setpoint_rad_s=dw)
        window = (run.time_s > 2 * half + 2 * line.time_step_s) & (run.time_s < 3.8 * half)
        measured = (run.top_torque_nm[window] / (z1 * dw) - 1) / 2
        np.testing.assert_allclose(measured, reflection, rtol=1e-9)


@pytest.mark.parametrize(
    ("top", "bit"), [("fixed", "free"), ("free", "fixed"), ("fixed", "fixed"), ("free", "free")]
)
def test_lossless_energy_is_conserved(uniform_model, top, bit):
    """Energy of the lossless line (Z dt Σ (a² + b²): kinetic + strain energy of the waves):
    the string set turning at 1 rad/s, then held by a clamp at one or both ends, keeps its
    energy to 1e-6 relative (the issue's bound) over 1e5 wave steps; a clamp or free end
    reflects without loss, so only round-off remains."""
    line = time_line(uniform_model, cell_length_m=50.0)  # 20 cells: 1e5 steps stay cheap
    duration = 1e5 * line.time_step_s
    run = run_line(
        line,
        duration,
        top=top,
        bit=bit,
        initial_speed=1.0,
        output_rate_hz=100.0,
        record_energy=True,
        probe_positions_m=[500.0],
    )
    energy = run.wave_energy_j
    kinetic = 0.5 * RHO * polar(OD, ID) * 1000.0 * 1.0**2  # ½ ρ J_p L ω² at t = 0
    assert energy[0] == pytest.approx(kinetic, rel=1e-12)
    assert np.max(np.abs(energy / energy[0] - 1)) < 1e-6
    if top == "fixed" or bit == "fixed":  # a clamp stopped an end: the disturbance is real
        assert np.ptp(run.probe_speed[0]) > 0.5


def test_damping_and_friction_never_add_energy(uniform_pipe_case):
    """Passivity: with viscous dampers and wall friction at the nodes (inclined hole) the
    wave energy of a freely ringing string never increases (to round-off)."""
    case = uniform_pipe_case(
        length=1000.0,
        loss_factor=0.02,
        torsional_constant=0.05,
        friction={"cased": 0.2, "open_hole": 0.2, "static_cased": 0.3, "static_open_hole": 0.3},
        extra={
            "well": {
                "plan": {
                    "type": "build_and_hold",
                    "kickoff_md": 200.0,
                    "build_rate": 6.0,
                    "hold_inclination": 60.0,
                    "total_depth": 1000.0,
                },
                "hole_diameter": HOLE,
            }
        },
    )
    line = time_line(build_model(case, motion="torsional"), cell_length_m=20.0)
    assert np.any(line.node_static_friction > 0) and np.all(line.node_damping > 0)
    run = run_line(
        line,
        5.0,
        top="fixed",
        bit="free",
        initial_speed=3.0,
        record_energy=True,
        output_rate_hz=1000.0,
    )
    energy = run.wave_energy_j
    assert np.all(np.diff(energy) <= 1e-12 * energy[0])
    assert energy[-1] < 0.5 * energy[0]


def _harmonic_amplitude(t, x, f):
    """Least-squares amplitude of the f component of x(t) (with an offset)."""
    basis = np.column_stack([np.sin(2 * np.pi * f * t), np.cos(2 * np.pi * f * t), np.ones_like(t)])
    coef, *_ = np.linalg.lstsq(basis, x, rcond=None)
    return math.hypot(coef[0], coef[1])


@pytest.mark.parametrize("fraction", [0.4, 0.95])
def test_harmonic_steady_state_matches_the_transfer_matrix(uniform_pipe_case, fraction):
    """|ω_bit / ω_top| of a string driven by a sinusoidal top speed, free bit, with constant
    viscous damping, against the transfer-matrix engine on the same model (top driven by an
    imposed motion, the model's damping per length). Frequencies: 0.4 and 0.95 of the first
    mode c/(4L) (off resonance; on its flank, where the response is most sensitive to the
    damping). The issue asks 2 %; the test holds 0.1 %: the string is a whole number of
    cells (no travel-time rounding) and the kernel's only approximation is the distributed
    damping lumped at nodes 10 m apart, an error of order (C Δz / Z)² ≈ 1e-5 (measured
    2e-6)."""
    case = uniform_pipe_case(length=1000.0, loss_factor=0.0, torsional_constant=0.1)
    model = build_model(case, motion="torsional")
    f = fraction * C_TORSION / 4000.0
    reference = solve(
        model.line,
        [f],
        motion="torsional",
        top=Attachment.free(),
        bit=Attachment.free(),
        sources=[Source(0, 1.0, kind="displacement")],
        damping_per_length=model.damping_per_length([f]),
    )
    expected = abs(reference.displacement[-1, 0] / reference.displacement[0, 0])
    line = time_line(model, cell_length_m=10.0)
    duration = 30.0
    times = line.chain_times(duration)
    run = run_line(
        line, duration, top="speed", bit="free", setpoint_rad_s=np.sin(2 * np.pi * f * times)
    )
    periods = math.floor(8.0 * f)
    keep = run.time_s >= duration - periods / f
    top = _harmonic_amplitude(run.time_s[keep], run.top_speed[keep], f)
    bit = _harmonic_amplitude(run.time_s[keep], run.bit_speed[keep], f)
    assert top == pytest.approx(1.0, rel=1e-3)
    assert bit / top == pytest.approx(expected, rel=1e-3)


def test_probes_read_the_nearest_node(uniform_line):
    """A probe at the bit reads the bit's speed; one mid-string reads the nearest node."""
    run = run_line(
        uniform_line,
        0.5,
        top="speed",
        bit="free",
        setpoint_rad_s=1.0,
        probe_positions_m=[1000.0, 503.0],
    )
    np.testing.assert_allclose(run.probe_md_m, [1000.0, 500.0], rtol=1e-12)
    np.testing.assert_array_equal(run.probe_speed_rad_s[0], run.bit_speed_rad_s)
    assert run.probe_speed.shape == (2, run.n_samples)


def test_axial_line_runs_about_the_static_solution(uniform_pipe_case):
    """Axial: the same kernel, the static tension of eq. 3.91 by hand (buoyed weight below,
    less the mud pressure on the steel area: w(L − z) − A p(L) in air-weight form) and the
    axial impedance A √(E ρ) by hand; a speed step at the hook gives Z·Δv at the top."""
    case = uniform_pipe_case(length=1000.0, fluid_density=1200.0, loss_factor=0.0)
    model = build_model(case, motion="axial", bit="free")
    line = time_line(model, cell_length_m=10.0)
    area = math.pi / 4 * (OD**2 - ID**2)
    z = area * math.sqrt(207e9 * RHO)
    np.testing.assert_allclose(line.cell_impedance, z, rtol=1e-12)
    weight = RHO * area * 9.80665  # air weight per length
    md = line.node_md_m
    expected = weight * (1000.0 - md) - area * 1200.0 * 9.80665 * 1000.0
    np.testing.assert_allclose(line.static_tension_n, expected, rtol=1e-9, atol=1e-6 * weight)
    run = run_line(line, 0.15, top="speed", bit="free", setpoint_rad_s=0.01)
    early = (run.time_s > 2 * line.time_step_s) & (run.time_s < 0.3)
    np.testing.assert_allclose(run.top_force_n[early], z * 0.01, rtol=1e-9)
    with pytest.raises(InputError):
        _ = run.top_torque_nm


def test_a_timeline_from_arrays_validates_its_fields():
    """A TimeLine built by hand checks its arrays (shapes, signs, kinetic ≤ static)."""
    ok = dict(
        motion="torsional",
        time_step_s=1e-3,
        node_md_m=[0.0, 1.0, 2.0],
        cell_impedance=[1.0, 2.0],
        node_inertia=[0, 0, 0],
        node_damping=[0, 0, 0],
        node_static_friction=[0, 1, 0],
        node_kinetic_friction=[0, 0.5, 0],
        stick_speed=1.0,
    )
    assert TimeLine(**ok).n_cells == 2
    for key, bad in (
        ("cell_impedance", [1.0, -2.0]),
        ("node_md_m", [0.0, 2.0, 1.0]),
        ("node_kinetic_friction", [0, 2.0, 0]),
        ("node_damping", [0, 0]),
        ("motion", "lateral"),
    ):
        with pytest.raises(InputError) as err:
            TimeLine(**{**ok, key: bad})
        assert err.value.parameter == key
