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
    torsion = model.with_motion("torsional").damping_breakdown(f).coulomb
    assert not np.any(torsion)  # 6.3 rad/s of rotation vs omega Theta = 0.5-1 rad/s
    # sliding (not rotating): from_operation is the reversing regime
    still = horizontal_aot_case.replace(damping={"coulomb_regime": "from_operation"})
    np.testing.assert_array_equal(
        dw.build_model(still).damping_breakdown(f).coulomb,
        dw.build_model(horizontal_aot_case).damping_breakdown(f).coulomb,
    )
