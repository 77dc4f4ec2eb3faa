"""The torsional Coulomb amplitude tied to the axial one, and what the results say about it.

Sources:
- closed form: with ``Θ = X / r`` the torsional equivalent ``c_t = 4μNr/(πωΘ)`` is the axial
  ``C = 4μN/(πωX)`` times ``r²`` (Shor 2016 eq. 4.5 and its torsional counterpart,
  docs/models/damping.md); round-off tolerance (1e-12 relative);
- the work of sign friction integrated numerically over one cycle for a rotating string
  (``μNr sign(Ω + ωΘ cos ωt)`` against ``θ = Θ sin ωt``): zero when the rotation outruns the
  oscillation, so the ``from_operation`` regime has no torsional Coulomb damping below
  ``f = Ω / (2πΘ)``; quadrature tolerance 1e-6 relative;
- the case schema: the default amplitude is the tied one, an explicit one is kept.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import quad

import drillwave as dw
from drillwave.analysis.assumptions import damping_assumptions
from drillwave.analysis.modes import damping_sources
from drillwave.errors import InputError
from drillwave.mechanics import damping as dmp


def test_tied_twist_is_the_axial_equivalent_at_the_contact():
    normal, mu, radius = np.array([120.0, 300.0]), 0.3, np.array([0.0635, 0.0841])
    omega = 2 * np.pi * np.array([0.5, 4.0, 20.0])
    x = 0.0127
    theta = dmp.twist_amplitude_from_sliding(x, radius)
    np.testing.assert_allclose(theta[:, 0], x / radius, rtol=1e-15)
    torsional = dmp.coulomb_equivalent_torsional(normal, mu, radius, omega, theta)
    axial = dmp.coulomb_equivalent_axial(normal, mu, omega, x)
    np.testing.assert_allclose(torsional, radius[:, None] ** 2 * axial, rtol=1e-12)


def test_tied_twist_refuses_bad_radii():
    with pytest.raises(InputError) as info:
        dmp.twist_amplitude_from_sliding(0.0127, [0.05, 0.0])
    assert info.value.parameter == "contact_radius_m"


def test_model_takes_one_twist_amplitude():
    with pytest.raises(InputError) as info:
        dmp.DampingModel(coulomb=True, angle_amplitude_rad=0.1, angle_amplitude_from_sliding=True)
    assert info.value.where == "damping.angle_amplitude_rad"


def _work_of_sign_friction(rotation, omega, theta):
    """Work per cycle of a unit friction torque sign(Ω + ωΘ cos ωt) against θ = Θ sin ωt."""

    def power(t):
        rate = omega * theta * math.cos(omega * t)
        return math.copysign(1.0, rotation + rate) * rate

    period = 2 * math.pi / omega
    return sum(
        quad(power, a, a + period / 16, epsabs=1e-14, limit=200)[0]
        for a in np.linspace(0.0, period, 17)[:-1]
    )


@pytest.mark.parametrize("frequency_hz", [2.0, 8.0, 12.0, 30.0])
def test_rotating_string_damps_torsion_only_above_the_onset(frequency_hz):
    # 100 rpm, Θ = X / r for 5 in pipe: the onset f = Ω / (2πΘ) is near 10 Hz
    rotation, x, radius = 100 * 2 * math.pi / 60, 0.0127, 0.0635
    theta = x / radius
    omega = 2 * math.pi * frequency_hz
    ours = dmp.coulomb_equivalent_torsional(
        [1.0], [1.0], [1.0], [omega], theta, steady_speed_rad_s=rotation
    )[0, 0]
    by_work = _work_of_sign_friction(rotation, omega, theta) / (math.pi * omega * theta**2)
    assert ours == pytest.approx(by_work, rel=1e-6, abs=1e-12)
    onset = rotation / (2 * math.pi * theta)
    assert (ours > 0) == (frequency_hz > onset)


def test_case_default_is_the_tied_amplitude(horizontal_aot_case):
    case = horizontal_aot_case
    assert case.damping.torsional_amplitude is None
    model = dw.build_model(case, motion="torsional")
    assert model.damping.damping_model().angle_amplitude_from_sliding
    f = np.array([0.7, 3.0])
    coulomb = model.damping_breakdown(f).coulomb
    wall = model.wall
    radius = 0.5 * model.grid.contact_od_m
    expected = dmp.coulomb_equivalent_torsional(
        wall.normal_force_n / model.grid.length_m,
        wall.kinetic,
        radius,
        2 * np.pi * f,
        case.damping.axial_amplitude / radius[:, None],
    )
    np.testing.assert_allclose(coulomb, expected, rtol=1e-12)
    # an explicit amplitude is kept (a bare number is in degrees)
    given = case.replace(damping={"torsional_amplitude": "0.01 rad"})
    assert given.damping.torsional_amplitude == pytest.approx(0.01)
    model = dw.build_model(given, motion="torsional")
    assert not model.damping.damping_model().angle_amplitude_from_sliding
    explicit = model.damping_breakdown(f).coulomb
    np.testing.assert_allclose(
        explicit, expected * (case.damping.axial_amplitude / radius[:, None]) / 0.01, rtol=1e-12
    )


def test_assumptions_state_the_regime_and_the_amplitudes(horizontal_aot_case):
    case = horizontal_aot_case
    model = dw.build_model(case, motion="torsional")
    assumed = damping_assumptions(model, damping_sources(model, [2.0]))
    radius = 0.5 * model.grid.contact_od_m
    lo, hi = sorted(np.degrees(0.0127 / np.array([radius.max(), radius.min()])))
    assert assumed.angle_range_rad == pytest.approx((math.radians(lo), math.radians(hi)))
    text = assumed.text("oilfield")
    assert f"Coulomb (reversing, X = 0.5 in, Θ = X/r = {lo:.2g}-{hi:.2g} deg)" in text
    assert "X = 12.7 mm" in assumed.text("si")
    # rotating, from_operation: no torsional Coulomb damping below Ω/(2πΘ), said so
    rotating = case.replace(
        operation={"mode": "rotating", "rpm": 100}, damping={"coulomb_regime": "from_operation"}
    )
    model = dw.build_model(rotating, motion="torsional")
    low = damping_assumptions(model, damping_sources(model, [1.0]))
    omega = 100 * 2 * math.pi / 60
    onset = low.torsional_onset_hz()
    assert onset == pytest.approx(
        (omega / (2 * math.pi * math.radians(hi)), omega / (2 * math.pi * math.radians(lo)))
    )
    assert "Coulomb" not in low.sources  # nothing at 1 Hz, below the onset
    assert "Coulomb none here (from operation: rotating 100 rpm" in low.text("oilfield")
    assert f"none below {onset[0]:.2g}-{onset[1]:.2g} Hz" in low.text("oilfield")
    json = low.to_json()
    assert json["torsional_coulomb_onset_hz"] == pytest.approx(list(onset))
    assert json["coulomb_regime"] == "from_operation"


def test_torsional_modes_say_what_removed_their_peaks(horizontal_aot_case):
    result = dw.modes(horizontal_aot_case, motion="torsional")
    lines = result.summary().splitlines()
    assert "Coulomb (reversing, X = 0.5 in, Θ = X/r = " in lines[1]
    if not np.any(np.isfinite(result.damped_peak_of_modes())):
        assert any("no damped peak of these modes at the bit" in line for line in lines)
    data = result.to_json()
    assert data["damping_assumptions"]["angle_amplitude_rad"] is None  # tied, not given
    assert data["damping_assumptions"]["angle_amplitude_range_rad"][0] > 0
