"""Coulomb damping that follows the sliding velocity (a rotating string's axial damping).

Reference: the work of Coulomb wall friction over one cycle, integrated numerically in time
from its definition — a force ``μN`` against the resultant sliding velocity ``(ωX cos ωt, rΩ)``
— and turned into the energy-equivalent viscous damping ``C = W / (π ω X²)``. Our closed form
(complete elliptic integrals, a series for large ratios) must match within 1 % (the issue's
figure); it does to about 1e-9, the quadrature's own accuracy.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

import drillwave as dw
from drillwave.mechanics.damping import coulomb_cross_sliding_factor, coulomb_equivalent_axial


def _equivalent_by_work(mu_n, omega, amplitude, cross_speed):
    """C = W / (pi omega X^2), W = integral over one period of the friction force's component
    along the oscillation times the oscillation velocity (both from their definitions)."""

    def power(t):
        v = omega * amplitude * math.cos(omega * t)
        return mu_n * v * v / math.hypot(v, cross_speed)

    period = 2 * math.pi / omega
    work = 0.0
    for a in np.linspace(0.0, period, 9)[:-1]:  # split at the quarter periods: smooth pieces
        work += quad(power, a, a + period / 8, epsabs=0.0, epsrel=1e-12, limit=200)[0]
    return work / (math.pi * omega * amplitude**2)


@pytest.mark.parametrize("cross_speed", [0.0, 1e-3, 0.05, 0.4, 1.28, 5.0, 25.0, 300.0])
def test_equivalent_damping_matches_the_work_per_cycle(cross_speed):
    mu_n, omega, amplitude = 150.0, 2 * math.pi * 16.0, 0.0127  # N/m, rad/s, m
    ours = coulomb_equivalent_axial([mu_n], [1.0], [omega], amplitude, cross_speed_m_s=cross_speed)[
        0, 0
    ]
    reference = _equivalent_by_work(mu_n, omega, amplitude, cross_speed)
    assert ours == pytest.approx(reference, rel=1e-2)
    assert ours == pytest.approx(reference, rel=1e-8)  # what it actually achieves


def test_limits_of_the_factor():
    # I(0) = 1 (the reversing regime, eq. 4.5); I(k) -> pi/(4k) for k >> 1, i.e. the
    # linearised mu N / V_c; monotone decreasing.
    k = np.logspace(-6, 6, 400)
    factor = coulomb_cross_sliding_factor(k, 1.0)
    assert coulomb_cross_sliding_factor(0.0, 1.0) == 1.0
    assert np.all(np.diff(factor) < 0)
    # tiny ratios, where m = 1/(1 + k^2) rounds to 1 and K(m) is infinite: still I -> 1
    tiny = coulomb_cross_sliding_factor(np.array([1e-300, 1e-12, 1e-9, 1.05e-8]), 1.0)
    np.testing.assert_allclose(tiny, 1.0, rtol=1e-12)
    # the sign of the velocity amplitude does not matter
    assert coulomb_cross_sliding_factor(3.0, -1.0) == coulomb_cross_sliding_factor(3.0, 1.0)
    np.testing.assert_allclose(factor[-50:], np.pi / (4 * k[-50:]), rtol=1e-6)


def test_from_operation_regime_of_a_rotating_case(horizontal_aot_case):
    # The case option: reversing (Shor's, the default) leaves the numbers as they were; with
    # from_operation a string rotating at 60 rpm has its axial Coulomb damping multiplied by
    # I(r Omega / (omega X)) element by element, and no torsional Coulomb damping where the
    # rotation outruns the oscillation (r Omega > omega Theta; reversal factor 0).
    rotating = horizontal_aot_case.replace(operation={"mode": "rotating", "rpm": 60})
    regime = rotating.replace(damping={"coulomb_regime": "from_operation"})
    f = np.array([8.0, 16.0])
    reversing = dw.build_model(rotating).damping_breakdown(f).coulomb
    model = dw.build_model(regime)
    sliding = model.damping_breakdown(f).coulomb
    omega = 2 * np.pi * f
    x = regime.damping.axial_amplitude
    cross = 0.5 * model.grid.contact_od_m[:, None] * (60 * 2 * np.pi / 60)
    expected = reversing * coulomb_cross_sliding_factor(cross, omega[None, :] * x)
    np.testing.assert_allclose(sliding, expected, rtol=1e-12, atol=0)
    assert np.all(sliding <= reversing) and np.any(sliding < reversing)
    # torsion at the default twist Theta = X / r (about 0.15-0.2 rad): the friction reverses
    # only where omega Theta exceeds the 6.3 rad/s of rotation, above 5-7 Hz
    torsion = model.with_motion("torsional").damping_breakdown(np.array([2.0, 16.0])).coulomb
    theta = x / (0.5 * model.grid.contact_od_m)
    onset = (60 * 2 * np.pi / 60) / (2 * np.pi * theta)
    assert np.all(onset > 2.0) and np.all(onset < 16.0)
    assert not np.any(torsion[:, 0]) and np.all(torsion[model.wall.normal_force_n > 0, 1] > 0)
    # sliding (not rotating): from_operation is the reversing regime
    still = horizontal_aot_case.replace(damping={"coulomb_regime": "from_operation"})
    np.testing.assert_array_equal(
        dw.build_model(still).damping_breakdown(f).coulomb,
        dw.build_model(horizontal_aot_case).damping_breakdown(f).coulomb,
    )


def test_bounce_turns_the_string_at_each_point_of_the_diagram(horizontal_aot_case):
    # Every point of a bounce diagram is a different surface speed: with from_operation the
    # cross-sliding factor follows that speed, so the operating rpm of the case plays no part,
    # while the curve differs from the reversing regime's.
    bit = horizontal_aot_case.string[-1].model_copy(update={"lobes": 3})

    def diagram(rpm, regime):
        case = horizontal_aot_case.replace(
            operation={"mode": "rotating", "rpm": rpm},
            damping={"coulomb_regime": regime},
            string=[*horizontal_aot_case.string[:-1], bit],
        )
        return dw.bounce(case, n_rpm=30).phase_deg

    slow, fast = diagram(50, "from_operation"), diagram(200, "from_operation")
    np.testing.assert_array_equal(slow, fast)
    assert np.max(np.abs(slow - diagram(50, "reversing"))) > 1.0  # degrees


def test_one_steady_sliding_at_a_time():
    from drillwave.errors import InputError

    with pytest.raises(InputError) as err:
        coulomb_equivalent_axial(
            [1.0], [0.3], [10.0], 0.01, steady_speed_m_s=0.1, cross_speed_m_s=0.2
        )
    assert err.value.parameter == "cross_speed_m_s"
