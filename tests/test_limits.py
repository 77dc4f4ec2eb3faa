"""Size limits (drillwave.limits): estimates refused before allocation, the limit in the message.

Independent source: the arithmetic of the estimates (plan length / step, band / step) done by
hand in each test; every refusal is checked to be quick and small by construction (the inputs
would need gigabytes: 1e9 stations, 1e12 frequencies), so a test that allocated first would
fail with a MemoryError instead of the InputError asserted.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from drillwave import limits
from drillwave.errors import InputError
from drillwave.limits import MAX_STATIONS, check_size, count_text
from drillwave.well.plans import (
    build_and_hold_plan,
    horizontal_plan,
    plan_from_mapping,
    s_shaped_plan,
    vertical_plan,
)
from drillwave.well.survey import survey_from_stations


def test_check_size_passes_within_the_limit_and_rounds_up():
    assert check_size(10, 10, what="things") == 10
    assert check_size(9.2, 10, what="things") == 10  # an estimate: ceil


@pytest.mark.parametrize(
    "count, shown",
    [(11, "11"), (2.5e20, "about 2.5e+20"), (math.inf, "more than 1e308"), (math.nan, "more")],
)
def test_check_size_refuses_with_the_estimate_and_the_limit(count, shown):
    with pytest.raises(InputError) as info:
        check_size(count, 10, what="stations", parameter="step_m", hint="use a larger step")
    message = str(info.value)
    assert shown in message
    assert "more than the 10 allowed; use a larger step" in message
    assert info.value.parameter == "step_m"


def test_count_text():
    assert count_text(3) == "3"
    assert count_text(3.2) == "4"
    assert count_text(9_999_999) == "9999999"
    assert count_text(1e16) == "about 1e+16"


def test_every_limit_is_listed_with_its_value():
    names = [name for name in dir(limits) if name.startswith(("MAX_", "MIN_"))]
    assert sorted(names) == sorted(limits.LIMITS)
    for name, (value, what) in limits.LIMITS.items():
        assert getattr(limits, name) == value and what


# -- plans: 1e-6 m steps grew to 24 GB, 5e9 ft ran 60 s at 9 GB (issue 11) ----------------------


def test_plan_with_a_micrometre_step_is_refused_before_allocating():
    # 2586.9 m / 1e-6 m = 2.6e9 stations (about 20 GB of MD alone)
    with pytest.raises(InputError, match=r"about 2.59e\+09 stations .* than the 1000000 allowed"):
        vertical_plan(2586.9, step_m=1e-6)


def test_plan_step_error_is_at_the_case_field_in_the_case_unit():
    with pytest.raises(InputError) as info:
        plan_from_mapping(
            {"type": "vertical", "total_depth": "8487.2 ft", "step": "1e-6 m"},
            file="case.yaml",
            length_unit="ft",
        )
    assert info.value.where == "well.plan.step"
    assert "8487.2 ft every 3.28084e-06 ft" in info.value.message


@pytest.mark.parametrize(
    "call, where",
    [
        (lambda: vertical_plan(1.524e9), "total_depth_m"),
        (lambda: build_and_hold_plan(1e9, 3.0, 30.0, 2e9), "kickoff_md_m"),
        (lambda: build_and_hold_plan(500.0, 3.0, 30.0, 2e9), "total_depth_m"),
        (lambda: horizontal_plan(1000.0, 300.0, 2e9), "lateral_length_m"),
        (lambda: s_shaped_plan(1e9, 3.0, 30.0, 100.0, 3.0, 2e9), "kickoff_md_m"),
    ],
)
def test_plan_deeper_than_the_limit_is_refused_at_the_field_at_fault(call, where):
    with pytest.raises(InputError, match="deeper than the 100000 m a plan may reach") as info:
        call()
    assert info.value.where == where


def test_plan_too_shallow_says_the_depth_is_too_small():
    # 8.5e-97 ft gave "well.plan.plan: a survey needs at least two stations" (issue 11)
    with pytest.raises(InputError) as info:
        plan_from_mapping(
            {"type": "vertical", "total_depth": 2.6e-97}, file="case.yaml", length_unit="ft"
        )
    assert info.value.where == "well.plan.total_depth"
    assert "is too small: a plan needs at least 0.00328084 ft" in info.value.message


def test_plan_at_the_limit_is_built():
    # 100 m every 0.0001 m: exactly 1e6 intervals plus the two ends is over; 0.00011 m is under
    with pytest.raises(InputError):
        vertical_plan(100.0, step_m=1e-4)
    survey = vertical_plan(100.0, step_m=1.1e-4)
    assert survey.n_stations == math.ceil(100.0 / 1.1e-4) + 1
    assert survey.n_stations <= MAX_STATIONS


# -- surveys -------------------------------------------------------------------------------------


def test_survey_with_too_many_stations_is_refused():
    n = MAX_STATIONS + 1
    md = np.arange(n, dtype=float)
    zeros = np.zeros(n)
    with pytest.raises(InputError, match="1000001 stations is more than the 1000000 allowed"):
        survey_from_stations(md, zeros, zeros)


def test_resample_estimates_its_stations_first():
    survey = vertical_plan(3000.0)
    # 3000 m / 1e-9 m = 3e12 stations (24 TB): refused from the estimate
    with pytest.raises(InputError, match="about 3e\\+12 stations") as info:
        survey.resample(1e-9)
    assert info.value.parameter == "step_m"
    assert survey.resample(10.0).n_stations == 301


# -- sweeps: estimated from the inputs, refused before any grid or solve ---------------------------


def test_bit_depth_count_is_refused_before_the_depths_are_checked():
    from drillwave.case import load_case
    from drillwave.model import check_bit_depths
    from drillwave.string.builder import well_survey

    case = load_case("vibounce")
    # 1001 depths, every one beyond the well: the count is refused first, naming the argument
    with pytest.raises(InputError, match="1001 bit depths is more than the 1000") as info:
        check_bit_depths(case, np.full(1001, 1e6), well_survey(case))
    assert info.value.parameter == "bit_depths_m"


def test_sweep_estimate_counts_elements_per_depth():
    from drillwave.case import load_case
    from drillwave.model import build_model, check_sweep_size, estimated_elements

    case = load_case("vibounce")
    # 2586.9 m / 9.144 m + 7 components = 289.9 for the 284 elements built: an estimate of the
    # grid's size (the limits are decades above real inputs), within 5 %
    assert estimated_elements(case, case.bit_depth_m) == pytest.approx(
        build_model(case).n_elements, rel=0.05
    )
    check_sweep_size(case, [case.bit_depth_m] * 10, 1000)  # 2.3e6 cells: allowed
    with pytest.raises(InputError, match=r"x formations .* than the 5e\+08 allowed") as info:
        # 3000 x 1e5 x 232 = 7e10
        check_sweep_size(
            case, [case.bit_depth_m] * 3000, 100_000, parameter="stiffnesses", what="formations"
        )
    assert info.value.parameter == "stiffnesses"


def test_broomstick_factors_and_depths_are_bounded():
    from drillwave.analysis.torque_drag import broomstick

    with pytest.raises(InputError) as info:
        broomstick("horizontal-aot", friction_factors=[0.2] * 3_000_000)
    assert info.value.parameter == "friction_factors"
    with pytest.raises(InputError, match="1001 bit depths") as info:
        broomstick("horizontal-aot", bit_depths_m=np.linspace(5000, 9000, 1001))
    assert info.value.parameter == "bit_depths_m"


@pytest.mark.parametrize(
    "kwargs, parameter",
    [
        ({"fmax_hz": 2e6}, "fmax_hz"),
        ({"fmin_hz": 1e-300}, "fmin_hz"),
        ({"df_hz": 1e-9}, "df_hz"),  # (5 - 0.02) / 1e-9 = 5e9 frequencies
        ({"bit_depths_m": np.linspace(1000, 1500, 1001)}, "bit_depths_m"),
    ],
)
def test_mobility_frequency_and_depth_bounds(kwargs, parameter):
    from drillwave import mobility

    with pytest.raises(InputError) as info:
        mobility("stickslip", **kwargs)
    assert info.value.parameter == parameter


def test_mobility_linear_grid_ends_at_fmax():
    from drillwave.analysis.mobility import mobility_frequencies

    # (1 - 0.5) / 0.3 = 1.67 steps: 0.5 and 0.8, never 1.1
    np.testing.assert_allclose(mobility_frequencies(0.5, 1.0, 0.3), [0.5, 0.8])
    assert mobility_frequencies(0.5, 1.0, 0.1).size == 6


def test_natural_frequency_search_is_bounded_by_its_root_estimate():
    from drillwave.attachments import attachment_for
    from drillwave.case import load_case
    from drillwave.frequency.modes import natural_frequencies
    from drillwave.model import build_model

    case = load_case("vibounce")
    model = build_model(case, motion="axial", top="rig")
    _, free = attachment_for(case, "bit", "axial", "free")
    # modes about 1/(2 tau) = 1 Hz apart: up to 50 kHz about 50 000 roots > 1000
    with pytest.raises(InputError, match="natural frequencies below 50000 Hz") as info:
        natural_frequencies(
            model.line, motion="axial", top=model.top, bit=free, count=None, fmax_hz=5e4
        )
    assert info.value.parameter == "fmax_hz"
    with pytest.raises(InputError, match="at most 1e\\+06 Hz"):
        natural_frequencies(model.line, motion="axial", top=model.top, bit=free, fmax_hz=2e6)
