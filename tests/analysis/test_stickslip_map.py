"""The stick-slip map over RPM × WOB: each point is the run simulate() gives at that point, the
threads change nothing, and bad grids are refused."""

import numpy as np
import pytest

import drillwave as dw
from drillwave.analysis.metrics import RPM
from drillwave.analysis.simulate import simulate
from drillwave.analysis.stickslip_map import stick_slip_map
from drillwave.errors import InputError

KLBF = 4448.2216152605


@pytest.fixture(scope="module")
def case():
    return dw.load_case("stickslip").replace(
        bit_rock={"reference_wob": "20 klbf"}, operation={"wob": "20 klbf"}
    )


@pytest.fixture(scope="module")
def small_map(case):
    return stick_slip_map(case, np.array([40, 120]) * RPM, np.array([10, 30]) * KLBF, duration_s=8)


def test_each_point_is_the_run_simulate_gives(case, small_map):
    """Agreement with the single-run path (same line, chain and bit law at that WOB)."""
    run = simulate(case, bit="on", speed_rad_s=120 * RPM, wob_n=30 * KLBF, duration_s=8)
    assert small_map.stick_slip_index[1, 1] == pytest.approx(run.metrics.stick_slip_index)
    assert small_map.stuck_fraction[1, 1] == pytest.approx(run.metrics.stuck_fraction)


def test_threads_change_nothing(case, small_map):
    one = stick_slip_map(
        case, np.array([40, 120]) * RPM, np.array([10, 30]) * KLBF, duration_s=8, workers=1
    )
    np.testing.assert_array_equal(one.stick_slip_index, small_map.stick_slip_index)


def test_outputs_follow_the_protocol(small_map):
    data = small_map.to_json()
    assert data["rpm"] == pytest.approx([40, 120])
    assert len(data["stick_slip_index"]) == 2 and len(data["stick_slip_index"][0]) == 2
    assert len(small_map.to_dataframe()) == 4
    text = small_map.summary()
    assert "klbf" in text and "stick-slip map" in text
    small_map.plot()


@pytest.mark.parametrize(
    "rpms, wobs, parameter",
    [
        ([], [1e4], "rpm_values_rad_s"),
        ([2.0, 1.0], [1e4], "rpm_values_rad_s"),
        ([1.0], [np.nan], "wob_values_n"),
        ([1.0], [-5.0], "wob_values_n"),
    ],
)
def test_bad_grids_are_refused(case, rpms, wobs, parameter):
    with pytest.raises(InputError) as info:
        stick_slip_map(case, rpms, wobs, duration_s=1)
    assert info.value.parameter == parameter


def test_a_map_whose_wob_cannot_change_the_bit_is_refused():
    """stickslip as shipped has no reference_wob and no WOB: the law would not scale."""
    with pytest.raises(InputError) as info:
        stick_slip_map("stickslip", [6.0], [1e4], duration_s=1)
    assert info.value.parameter == "wob_values_n" and "reference_wob" in str(info.value)


def test_workers_must_be_a_whole_number(case):
    with pytest.raises(InputError) as info:
        stick_slip_map(case, [6.0], [1e4], duration_s=1, workers=1.5)
    assert info.value.parameter == "workers"
