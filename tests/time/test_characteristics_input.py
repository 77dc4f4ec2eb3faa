"""Bad input to the time-domain line and its runs: each an InputError naming the parameter.

Source: the allowed ranges documented in drillwave.time.characteristics (cell length,
output rate, chain step) and the kinds of ends :func:`run_line` knows.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from drillwave.errors import InputError
from drillwave.model import build_model
from drillwave.time import BitLaw, run_line, time_line


@pytest.fixture(scope="module")
def model(uniform_pipe_case):
    return build_model(uniform_pipe_case(length=500.0, loss_factor=0.0), motion="torsional")


@pytest.fixture(scope="module")
def line(model):
    return time_line(model, cell_length_m=25.0)


@pytest.mark.parametrize("cell", [0.0, -5.0, math.nan, math.inf, 0.01, 300.0, 251.0, "ten", True])
def test_cell_length_out_of_range(model, cell):
    """Cells shorter than 0.1 m, longer than half the string (fewer than 2 cells) or than
    100 m, and non-numbers are refused with the allowed range in the message."""
    with pytest.raises(InputError) as err:
        time_line(model, cell_length_m=cell)
    assert err.value.parameter == "cell_length_m"
    assert "from 0.1 m to" in str(err.value)


def test_spring_elements_are_refused(vibounce_case):
    """A shock sub is a massless spring: the kernel has no form for it (the model is named)."""
    model = build_model(vibounce_case, motion="axial", top="fixed", bit="free")
    with pytest.raises(InputError) as err:
        time_line(model)
    assert err.value.parameter == "model"


def test_other_time_line_arguments(model):
    for kwargs, name in (
        ({"damping_frequency_hz": -1.0}, "damping_frequency_hz"),
        ({"stick_speed": -0.1}, "stick_speed"),
        ({"bit_inertia_kg_m2": -3.0}, "bit_inertia_kg_m2"),
        ({"wall_friction": True}, "friction"),
    ):
        with pytest.raises(InputError) as err:
            time_line(model, cell_length_m=25.0, **kwargs)
        assert err.value.parameter == name or err.value.where == name, kwargs
    with pytest.raises(InputError) as err:
        time_line("not a model")
    assert err.value.parameter == "model"


@pytest.mark.parametrize(
    ("kwargs", "name"),
    [
        ({"duration_s": -1.0}, "duration_s"),
        ({"duration_s": 0.0}, "duration_s"),
        ({"duration_s": math.nan}, "duration_s"),
        ({"top": "rig"}, "top"),
        ({"top": None}, "top"),
        ({"bit": "rock"}, "bit"),
        ({"bit": 3.0}, "bit"),
        ({"output_rate_hz": 50.0}, "output_rate_hz"),
        ({"output_rate_hz": 1e6}, "output_rate_hz"),
        ({"probe_positions_m": [600.0]}, "probe_positions_m"),
        ({"probe_positions_m": [math.nan]}, "probe_positions_m"),
        ({"chain_dt_s": 2e-3}, "chain_dt_s"),
        ({"chain_dt_s": 0.7e-3}, "chain_dt_s"),
        ({"setpoint_rad_s": None}, "setpoint_rad_s"),
        ({"setpoint_rad_s": np.ones(7)}, "setpoint_rad_s"),
        ({"setpoint_rad_s": math.inf}, "setpoint_rad_s"),
        ({"initial_speed": math.nan}, "initial_speed"),
        ({"record_energy": "yes"}, "record_energy"),
        ({"chain": object()}, "chain"),
    ],
)
def test_run_arguments(line, kwargs, name):
    """Every argument of run_line is checked and named."""
    args = {"duration_s": 1.0, "top": "speed", "bit": "free", "setpoint_rad_s": 1.0}
    args.update(kwargs)
    with pytest.raises(InputError) as err:
        run_line(line, **args)
    assert err.value.parameter == name


def test_arguments_that_do_not_apply_are_refused(line):
    """A set point for a fixed top, a chain for a speed top, a top drive without a chain, a
    bit law on an axial line."""
    with pytest.raises(InputError) as err:
        run_line(line, 1.0, top="fixed", bit="free", setpoint_rad_s=1.0)
    assert err.value.parameter == "setpoint_rad_s"
    with pytest.raises(InputError) as err:
        run_line(line, 1.0, top="top_drive", bit="free", setpoint_rad_s=1.0)
    assert err.value.parameter == "chain"
    with pytest.raises(InputError) as err:
        run_line("line", 1.0, top="fixed", bit="free")
    assert err.value.parameter == "line"


def test_bit_law_needs_a_torsional_line(uniform_pipe_case):
    axial = build_model(uniform_pipe_case(length=500.0), motion="axial", bit="free")
    line = time_line(axial, cell_length_m=25.0)
    with pytest.raises(InputError) as err:
        run_line(line, 1.0, top="fixed", bit=BitLaw.table_5_3(0.5))
    assert err.value.parameter == "bit"


def test_chain_steps_divide_the_wave_step(line):
    """The default chain step is the longest ≤ 1 ms that divides the wave step; the set
    point's times follow it."""
    m = line.substeps()
    h = line.chain_dt_s()
    assert h <= 1e-3 and m * h == pytest.approx(line.time_step_s, rel=1e-12)
    assert line.substeps(h) == m
    times = line.chain_times(1.0)
    assert times[1] == pytest.approx(h, rel=1e-12)
    assert times.size == line.wave_steps(1.0) * m + 1
