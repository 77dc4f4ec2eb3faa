"""Command-line lengths are read as a case file's quantities are: fractions and capitals
(drillwave.units.to_si). Expected values: exact definitions 1 ft = 0.3048 m, 1 in = 0.0254 m."""

import json
import math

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


# Every numeric option with a dimension takes a quantity with a unit, or a bare number in the
# case's unit system (vibounce is oilfield): the same call two ways gives the same JSON.
_AOT = ["aot", "horizontal-aot", "--bit-depths", "9000", "--aot-distances", "300"]
_BOUNCE = ["bounce", "vibounce", "--n-rpm", "20"]
_SPECTRA = ["spectra", "vibounce", "--bit-depths", "8000"]
_LBF_S_PER_FT2 = 4.4482216152605 / 0.3048**2  # N·s/m² (exact definitions)


@pytest.mark.parametrize(
    "with_unit, bare",
    [
        ([*_AOT, "--force", "5 klbf"], [*_AOT, "--force", "5000"]),
        ([*_BOUNCE, "--levels", "1 lbf*s/ft^2"], [*_BOUNCE, "--levels", str(_LBF_S_PER_FT2)]),
        ([*_BOUNCE, "--rpm-min", "0.5 Hz"], [*_BOUNCE, "--rpm-min", "30"]),
        ([*_BOUNCE, "--threshold", "1.5 rad"], [*_BOUNCE, "--threshold", str(1.5 * 180 / math.pi)]),
        (
            [*_SPECTRA, "--fmax", "50 Hz", "--df", "0.5 Hz"],
            [*_SPECTRA, "--fmax", "50", "--df", "0.5"],
        ),
    ],
)
def test_options_take_quantities_in_any_unit(capsys, with_unit, bare):
    from drillwave.cli import main

    assert main([*with_unit, "--json"]) == 0
    first = json.loads(capsys.readouterr().out)
    assert main([*bare, "--json"]) == 0
    second = json.loads(capsys.readouterr().out)
    assert _close(first, second)


def _close(a, b, rel=1e-9):
    """Equal JSON values up to the rounding of the bare-number text (floats to 1e-9)."""
    if isinstance(a, dict):
        return a.keys() == b.keys() and all(_close(a[k], b[k], rel) for k in a)
    if isinstance(a, list):
        return len(a) == len(b) and all(_close(x, y, rel) for x, y in zip(a, b, strict=True))
    if isinstance(a, float) and isinstance(b, float):
        return math.isclose(a, b, rel_tol=rel, abs_tol=1e-12)
    if isinstance(a, str) and isinstance(b, str) and a != b:
        # curve labels carry the level as typed ("C = 47.8803 N·s/m²" vs "C = 47.880259 ...")
        return a.startswith("C = ") and b.startswith("C = ")
    return a == b
