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
