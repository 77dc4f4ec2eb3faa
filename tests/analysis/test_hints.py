"""Error hints in the case's units: an oilfield case is told its limits in ft.

Source: the rule that human text (summaries, hints) follows the case's unit system
(drillwave.results); the numbers are the limits the functions enforce, converted by the exact
definition 1 ft = 0.3048 m.
"""

from __future__ import annotations

import pytest

import drillwave as dw
from drillwave.errors import InputError

FT = 0.3048


@pytest.mark.parametrize(
    "call, parameter, text",
    [
        (
            lambda: dw.spectra(
                "vibounce", bit_depths_m=[7000 * FT], frequency_hz=[1.0], sensor=9000 * FT
            ),
            "sensor",
            "sensor MD 9000 ft is outside the string: it must be between 0 and the shallowest "
            "bit depth 7000 ft",
        ),
        (
            lambda: dw.spectra(
                "vibounce", bit_depths_m=[7000 * FT], frequency_hz=[1.0], sensor_from_bit_m=8e3 * FT
            ),
            "sensor_from_bit_m",
            "below the shallowest bit depth 7000 ft, got 8000 ft",
        ),
        (
            lambda: dw.attenuation(
                "vibounce",
                upper_sensor_from_bit_m=10 * FT,
                lower_sensor_from_bit_m=20 * FT,
                frequency_hz=10.0,
            ),
            "upper_sensor_from_bit_m",
            "the upper sensor (10 ft above the bit) must be farther above the bit than the "
            "lower sensor (20 ft)",
        ),
        (
            lambda: dw.bounce("vibounce", shock_sub_collar_lengths_m=[500 * FT]),
            "shock_sub_collar_lengths_m",
            "500 ft of collar below the shock sub leaves none above it: the collars around the "
            "shock sub are 390 ft long in total",
        ),
    ],
)
def test_hints_are_in_the_case_units(call, parameter, text):
    with pytest.raises(InputError) as info:
        call()
    assert info.value.parameter == parameter
    assert text in info.value.message
    assert " m " not in info.value.message and not info.value.message.endswith(" m")
