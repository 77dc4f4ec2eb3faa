"""InputError and the argument checkers (drillwave.errors): exact small cases."""

from __future__ import annotations

import math

import pytest

import drillwave as dw
from drillwave.errors import InputError, number_argument, whole_number_argument


def test_parameter_errors_read_as_arguments():
    err = InputError("count must be >= 1", parameter="count")
    assert (err.file, err.where, err.parameter) == ("<argument>", "count", "count")
    assert str(err) == "<argument>:count: count must be >= 1"
    # a place inside an argument keeps the place and names the argument
    err = InputError("amplitude must be finite", parameter="sources[2].amplitude")
    assert (err.where, err.parameter) == ("sources[2].amplitude", "sources")
    # the command line reports it under its flag
    flagged = err.for_option("--sources")
    assert str(flagged) == "<command line>:--sources: amplitude must be finite"
    # locating an argument's error in a case file leaves it the argument's
    assert err.located(file="case.yaml", where="string") is err
    plain = InputError("too big", where="od").located(file="case.yaml", where="string[2]")
    assert str(plain) == "case.yaml:string[2].od: too big"


@pytest.mark.parametrize(
    "value, kwargs, expected",
    [(3, {}, 3.0), ("2.5", {}, 2.5), (0.0, {"minimum": 0.0}, 0.0), (1e-9, {"above": 0.0}, 1e-9)],
)
def test_number_argument_accepts(value, kwargs, expected):
    assert number_argument(value, "x", **kwargs) == expected


@pytest.mark.parametrize(
    "value, kwargs",
    [
        (math.nan, {}),
        (math.inf, {}),
        ("x", {}),
        (None, {}),
        (True, {}),
        (-1.0, {"minimum": 0.0}),
        (0.0, {"above": 0.0}),
    ],
)
def test_number_argument_refuses(value, kwargs):
    with pytest.raises(InputError) as err:
        number_argument(value, "x", **kwargs)
    assert err.value.parameter == "x"


def test_whole_number_argument():
    assert whole_number_argument(4.0, "n", minimum=2) == 4
    for bad in (1, 2.5, math.nan, None, "three", True, 10**6):
        with pytest.raises(InputError) as err:
            whole_number_argument(bad, "n", minimum=2, maximum=1000)
        assert err.value.parameter == "n" and "whole number from 2 to 1000" in err.value.message


@pytest.mark.parametrize(
    "call, parameter",
    [
        (lambda c: dw.modes(c, count=math.nan), "count"),
        (lambda c: dw.modes(c, count=None), "count"),
        (lambda c: dw.modes(c, motion="lateral"), "motion"),
        (lambda c: dw.bounce(c, n_rpm=math.nan), "n_rpm"),
        (lambda c: dw.bounce(c, rpm_min="x"), "rpm_min"),
        (lambda c: dw.bounce(c, threshold_deg="a"), "threshold_deg"),
        (lambda c: dw.bounce(c, lobes=0), "lobes"),
        (lambda c: dw.spectra(c, natural_frequency_count=1.5, bit_depths_m=[2000.0]), None),
    ],
)
def test_python_callers_get_input_errors_not_python_errors(vibounce_case, call, parameter):
    # What a notebook user types by mistake gets an InputError naming the argument, never a
    # ValueError/TypeError from deep inside.
    with pytest.raises(InputError) as err:
        call(vibounce_case)
    assert err.value.parameter == (parameter or "natural_frequency_count")
    assert "--" not in str(err.value)
