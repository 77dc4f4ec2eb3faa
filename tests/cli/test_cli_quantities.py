"""Command-line lengths are read as a case file's quantities are: fractions and capitals
(drillwave.units.to_si). Expected values: exact definitions 1 ft = 0.3048 m, 1 in = 0.0254 m."""

import pytest

from drillwave.cli.parse import length, lengths
from drillwave.errors import InputError


def test_fractions_and_capitals_on_the_command_line(vibounce_case):
    assert lengths("8-1/2 in, 10300 FT, 1-1/2 ft", vibounce_case) == [0.2159, 3139.44, 0.4572]
    assert length("8 1/2", vibounce_case) == 8.5 * 0.3048  # a bare number: the case's ft


def test_a_malformed_fraction_on_the_command_line(vibounce_case):
    with pytest.raises(InputError, match="denominator of 1/0 is 0"):
        length("8-1/0 ft", vibounce_case)
    with pytest.raises(InputError, match="'Mm' is not 'mm'"):
        length("1 Mm", vibounce_case)
