"""Frequency intensity maps (Shor 2016 §4.8): drillwave.analysis.spectra."""

from __future__ import annotations

import functools

import matplotlib

matplotlib.use("Agg")

import numpy as np
import pytest

from drillwave.analysis.spectra import (
    default_frequencies_hz,
    formation_spectra,
    spectra,
    uniform_rod_bit_displacement,
)
from drillwave.attachments import Attachment
from drillwave.errors import InputError
from drillwave.frequency.modes import natural_frequencies
from drillwave.string.builder import build_grid

OD, ID = 0.127, 0.1086  # 5 in drill pipe body [m]
LENGTH = 1000.0  # [m]


@pytest.fixture(scope="module")
def uniform_case(uniform_pipe_case):
    """``uniform_case(*, loss_factor=0.0, constant=0.0, length=LENGTH, extra=None)``: a vertical
    hole with one uniform pipe in 1200 kg/m³ mud, bit without a rock spring (free), no rig
    (fixed top): the uniform rod fixed at the top and free at the bit."""
    return functools.partial(
        uniform_pipe_case,
        name="uniform rod",
        length=LENGTH,
        od=OD,
        id_=ID,
        loss_factor=0.0,
        fluid_density=1200.0,
        friction={"cased": 0.2, "open_hole": 0.3},
        constant=0.0,
        source="<test>",
    )


def rod_properties():
    area = np.pi / 4 * (OD**2 - ID**2)
    return 207e9 * area, 7850.0 * area  # EA [N], ρA [kg/m]


# ------------------------------------------------------------------------------------------
# Closed form: uniform rod, force at the free bit end, fixed top
# ------------------------------------------------------------------------------------------


def test_uniform_rod_undamped_matches_closed_form_away_from_resonance(uniform_case):
    # Source: closed form U(L) = F tanh(γL)/(EA γ) (Shor 2016 eq. 3.52–3.54, derived in
    # uniform_rod_bit_displacement). Frequencies within 3 % of a resonance ((2n−1)c/4L) or an
    # antiresonance (n c/2L) are left out, where the undamped magnitude is ill-conditioned.
    # Tolerance 1e-9 relative: the transfer matrices of a uniform chain are exact, so only
    # round-off in γL (≤ 120 rad here) remains, ~1e-13 amplified by < 1/0.03.
    case = uniform_case()
    ea, rho_a = rod_properties()
    c = np.sqrt(ea / rho_a)
    f = default_frequencies_hz()
    spacing = c / (4 * LENGTH)  # poles and zeros alternate every c/4L
    phase = (f / spacing) % 1.0
    f = f[(phase > 0.03) & (phase < 0.97)]
    result = spectra(
        case, bit_depths_m=[LENGTH], frequency_hz=f, quantity="displacement", force=1.0
    )
    expected = np.abs(uniform_rod_bit_displacement(1.0, ea, rho_a, LENGTH, f))
    np.testing.assert_allclose(result.magnitude[0], expected, rtol=1e-9)


def test_uniform_rod_damped_acceleration_matches_closed_form(uniform_case):
    # Source: closed form with k* = EA(1 + iη) and viscous c per length; acceleration is
    # ω²|U| (eq. 4.10 with the errata sign). Damped: no singular frequencies, so all of the
    # default 0.5–100 Hz grid. Tolerance 1e-9 relative (round-off only, as above).
    eta, cvisc = 0.02, 50.0
    case = uniform_case(loss_factor=eta, constant=cvisc)
    ea, rho_a = rod_properties()
    force = 2.5e3
    result = spectra(case, bit_depths_m=[LENGTH], force=force)
    f = result.frequency_hz
    u = uniform_rod_bit_displacement(force, ea, rho_a, LENGTH, f, loss_factor=eta, damping=cvisc)
    expected = (2 * np.pi * f) ** 2 * np.abs(u)
    np.testing.assert_allclose(result.magnitude[0], expected, rtol=1e-9)
    assert result.unit == "m/s^2" and result.quantity == "acceleration"


def test_sensor_at_md_matches_closed_form_along_the_rod(uniform_case):
    # Source: closed form U(x) = F sinh(γx)/(EA γ cosh γL) for the same rod; a fixed-MD sensor
    # at 600 m (a node: 600/9.09 is not whole, so the nearest node's MD is used, as reported).
    # Tolerance 1e-9 relative (round-off).
    eta = 0.05
    case = uniform_case(loss_factor=eta)
    ea, rho_a = rod_properties()
    result = spectra(case, sensor=600.0, bit_depths_m=[LENGTH], quantity="displacement")
    x = result.sensor_md_m[0]
    assert abs(x - 600.0) < 9.144 / 2 + 1e-9
    f = result.frequency_hz
    omega = 2 * np.pi * f
    kstar = ea * (1 + 1j * eta)
    gamma = np.sqrt(-(omega**2) * rho_a / kstar)
    expected = np.abs(np.sinh(gamma * x) / (kstar * gamma * np.cosh(gamma * LENGTH)))
    np.testing.assert_allclose(result.magnitude[0], expected, rtol=1e-9)


# ------------------------------------------------------------------------------------------
# Map peaks and natural frequencies
# ------------------------------------------------------------------------------------------


def test_map_peaks_are_the_natural_frequencies_at_each_depth(vibounce_case):
    # Source: agreement of two of our solvers: the forced response (Möbius sweeps) and the
    # undamped root finder (natural_frequencies). The vibounce case has the rig on the
    # hoisting line, a shock sub and the rock spring; with 1 N·s/m² damping (ζ ≈ 5e-4) the
    # peaks sit within ζ²·f ≪ Δf of the undamped frequencies. Tolerance: one frequency step
    # Δf = 0.02 Hz (a grid local maximum is within Δf of the true peak).
    base = vibounce_case
    case = base.model_copy(update={"damping": base.damping.model_copy(update={"constant": 1.0})})
    df = 0.02
    f = np.arange(0.5, 30.0, df)
    depths = [1800.0, case.bit_depth_m]
    result = spectra(
        case,
        bit_depths_m=depths,
        frequency_hz=f,
        quantity="displacement",
        natural_frequency_count=200,
    )
    for i in range(len(depths)):
        peaks = result.peak_frequencies_hz(i)
        modes = result.natural_frequencies_hz[i]
        modes = modes[(modes > f[0] + df) & (modes < f[-1] - df)]
        assert peaks.size == modes.size > 10
        np.testing.assert_allclose(peaks, modes, atol=df)


def test_surface_sensor_resonances_fall_as_the_string_lengthens(vibounce_case):
    # Source: Shor (2016) §4.8.2 / Fig. 4.14 and the closed form of a fixed–free rod: the
    # drill-pipe resonances seen at the surface scale as c/(4L) and fall as depth increases.
    # Property: the first peak of the surface force map is lower at the deeper bit depth.
    case = vibounce_case
    f = np.arange(0.2, 5.0, 0.01)
    result = spectra(
        case,
        sensor="surface",
        bit_depths_m=[1700.0, case.bit_depth_m],
        frequency_hz=f,
        quantity="force",
    )
    first_shallow = result.peak_frequencies_hz(0)[0]
    first_deep = result.peak_frequencies_hz(1)[0]
    assert first_deep < first_shallow
    assert result.sensor_md_m.tolist() == [0.0, 0.0]


# ------------------------------------------------------------------------------------------
# Formations
# ------------------------------------------------------------------------------------------


def test_stiffer_formation_raises_the_bit_resonance(vibounce_case):
    # Source: Shor (2016) §4.8.1 (bit–rock spring characterises the formation) and Rayleigh's
    # principle (a stiffer spring to ground raises the natural frequencies). Property: the
    # dominant bit-displacement resonance above 5 Hz (below 5 Hz the hanging drill pipe's modes
    # dominate the displacement) rises strictly with the bit–rock stiffness. A loss factor of
    # 0.05 (ζ = 2.5 %) makes the peaks a few tenths of a Hz wide, so a 0.1 Hz grid resolves
    # them and the dominant peak does not depend on where the grid samples a needle-thin one.
    case = vibounce_case
    case = case.model_copy(
        update={"material": case.material.model_copy(update={"loss_factor": 0.05})}
    )
    f = np.arange(0.5, 100.0, 0.1)
    springs = {"very soft": 1e7, "soft": 5e7, "medium": 5e8, "hard": 5e9, "very hard": 5e10}
    result = formation_spectra(
        case, stiffnesses_n_per_m=springs, frequency_hz=f, quantity="displacement"
    )
    dominant = [result.dominant_frequency_hz(k, fmin_hz=5.0) for k in springs]
    assert all(b > a for a, b in zip(dominant, dominant[1:], strict=False))
    assert set(result.to_json()["magnitude"]) == set(springs)


def test_very_stiff_rock_approaches_the_fixed_bit_frequencies(vibounce_case):
    # Source: natural_frequencies with a fixed bit (independent root finder). A rock spring of
    # 1e13 N/m is 2e4 times the BHA's dynamic stiffness (EAγ ≈ 4e8 N/m at 100 Hz), so the
    # frequencies shift by < 1e-4 relative; the map peaks (sensor 30 m above the bit, in the
    # lower collar) match to the frequency step Δf = 0.02 Hz, with light damping
    # (1 N·s/m², ζ ≈ 5e-4) so that the damped peaks sit on the undamped frequencies.
    base = vibounce_case
    case = base.model_copy(update={"damping": base.damping.model_copy(update={"constant": 1.0})})
    df = 0.02
    f = np.arange(5.0, 60.0, df)
    result = formation_spectra(
        case,
        stiffnesses_n_per_m={"rigid": 1e13},
        frequency_hz=f,
        sensor_from_bit_m=30.0,
        quantity="displacement",
    )
    row = result.magnitude["rigid"]
    inner = (row[1:-1] > row[:-2]) & (row[1:-1] > row[2:])
    peaks = f[1:-1][inner]
    from drillwave.model import build_model

    grid = build_grid(case)
    fixed = natural_frequencies(
        grid,
        motion="axial",
        top=build_model(case).top,
        bit=Attachment.fixed(),
        count=None,
        fmax_hz=f[-1],
    )
    fixed = fixed[(fixed > f[0] + df) & (fixed < f[-1] - df)]
    # a mode with a node at the sensor may not show: every peak is a fixed-bit mode, and
    # nearly every fixed-bit mode shows.
    assert all(np.min(np.abs(fixed - p)) <= df for p in peaks)
    assert peaks.size >= fixed.size - 2 and peaks.size > 10


def test_default_formations_scale_the_case_bit_stiffness(vibounce_case):
    # Source: the documented default (FORMATION_SCALES x the case's bit–rock spring,
    # 2.85e6 lbf/in from Shor 2016 Table 4.2 in the vibounce case). Exact up to the unit
    # conversion (1e-12 relative).
    case = vibounce_case
    result = formation_spectra(case, frequency_hz=[1.0, 2.0])
    k = case.bit.axial_stiffness
    np.testing.assert_allclose(
        [result.stiffness_n_per_m[n] for n in ("soft", "medium", "hard")],
        [0.1 * k, k, 10 * k],
        rtol=1e-12,
    )


# ------------------------------------------------------------------------------------------
# Sensors, defaults, JSON, plots
# ------------------------------------------------------------------------------------------


def test_sensor_from_bit_moves_with_the_bit_and_fixed_md_stays(vibounce_case):
    # Source: the documented sensor semantics; node spacing is one 30 ft joint, so the
    # reported MD is within half an element (4.572 m) of the asked position.
    case = vibounce_case
    depths = [2000.0, 2400.0]
    f = [1.0, 2.0]
    moving = spectra(case, sensor_from_bit_m=100.0, bit_depths_m=depths, frequency_hz=f)
    fixed = spectra(case, sensor=1000.0, bit_depths_m=depths, frequency_hz=f)
    np.testing.assert_allclose(moving.sensor_md_m, np.array(depths) - 100.0, atol=4.6)
    np.testing.assert_allclose(fixed.sensor_md_m, [1000.0, 1000.0], atol=4.6)


def test_default_depths_and_frequencies_and_json(horizontal_aot_case):
    # Source: the documented defaults: 40 depths from 30 % of TD (raised to what the string
    # reaches) to TD, 0.5–100 Hz in 0.1 Hz steps.
    case = horizontal_aot_case
    f = default_frequencies_hz()
    assert f[0] == 0.5 and f[-1] == 100.0 and f.size == 996
    np.testing.assert_allclose(np.diff(f), 0.1, rtol=1e-9)
    result = spectra(case, frequency_hz=[5.0, 16.0], quantity="force")
    assert result.bit_depth_m.size == 40
    assert result.bit_depth_m[-1] == pytest.approx(case.bit_depth_m)
    assert result.bit_depth_m[0] == pytest.approx(0.3 * case.bit_depth_m)
    data = result.to_json()
    for key in ("frequency_hz", "bit_depth_m", "magnitude", "sensor", "quantity", "unit"):
        assert key in data
    assert np.shape(data["magnitude"]) == (40, 2)
    assert data["unit"] == "N"
    assert np.all(np.isfinite(data["magnitude"]))


def test_plots_draw(vibounce_case):
    # Source: smoke test of the figures (Agg backend): they return a Figure with axes.
    case = vibounce_case
    result = spectra(
        case,
        bit_depths_m=[2000.0, 2586.0],
        frequency_hz=np.arange(1.0, 5.0, 0.5),
        natural_frequency_count=3,
    )
    fig = result.plot(units="oilfield")
    assert fig.axes
    fig2 = formation_spectra(case, frequency_hz=[1.0, 2.0, 3.0]).plot()
    assert fig2.axes
    import matplotlib.pyplot as plt

    plt.close("all")


# ------------------------------------------------------------------------------------------
# Bad input
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize("md", [-1.0, 5000.0, float("nan")])
def test_sensor_md_outside_the_string(md, vibounce_case):
    case = vibounce_case
    with pytest.raises(InputError) as err:
        spectra(case, sensor=md, bit_depths_m=[2000.0], frequency_hz=[1.0])
    assert err.value.parameter == "sensor"


def test_sensor_md_deeper_than_the_shallowest_bit(vibounce_case):
    case = vibounce_case
    with pytest.raises(InputError) as err:
        spectra(case, sensor=2100.0, bit_depths_m=[2000.0, 2500.0], frequency_hz=[1.0])
    assert err.value.parameter == "sensor"


@pytest.mark.parametrize("distance", [-5.0, 2000.0])
def test_sensor_from_bit_outside_the_string(distance, vibounce_case):
    case = vibounce_case
    with pytest.raises(InputError) as err:
        spectra(case, sensor_from_bit_m=distance, bit_depths_m=[2000.0], frequency_hz=[1.0])
    assert err.value.parameter == "sensor_from_bit_m"


def test_sensor_md_and_from_bit_together(vibounce_case):
    case = vibounce_case
    with pytest.raises(InputError) as err:
        spectra(case, sensor=100.0, sensor_from_bit_m=10.0, frequency_hz=[1.0])
    assert err.value.parameter == "sensor_from_bit_m"


@pytest.mark.parametrize("f", [[0.0, 1.0], [-2.0], [float("inf")]])
def test_frequency_not_positive(f, vibounce_case):
    case = vibounce_case
    with pytest.raises(InputError) as err:
        spectra(case, frequency_hz=f, bit_depths_m=[2000.0])
    assert err.value.parameter == "frequency_hz"
    with pytest.raises(InputError) as err:
        formation_spectra(case, frequency_hz=f)
    assert err.value.parameter == "frequency_hz"


@pytest.mark.parametrize("depth", [3000.0, 1000.0, -10.0])
def test_bit_depths_outside_the_well_path(depth, vibounce_case):
    # vibounce: the well ends at 2586.9 m; the components below the top pipe are 1673 m long.
    case = vibounce_case
    with pytest.raises(InputError) as err:
        spectra(case, bit_depths_m=[2000.0, depth], frequency_hz=[1.0])
    assert err.value.parameter == "bit_depths_m"


def test_bad_quantity_motion_and_stiffness(vibounce_case):
    case = vibounce_case
    with pytest.raises(InputError) as err:
        spectra(case, quantity="velocity", frequency_hz=[1.0])
    assert err.value.parameter == "quantity"
    with pytest.raises(InputError) as err:
        spectra(case, motion="lateral", frequency_hz=[1.0])
    assert err.value.parameter == "motion"
    with pytest.raises(InputError) as err:
        formation_spectra(case, stiffnesses_n_per_m={"x": -1.0}, frequency_hz=[1.0])
    assert err.value.parameter == "stiffnesses_n_per_m"


# ------------------------------------------------------------------------------------------
# Per unit force, a given force, zero at a boundary
# ------------------------------------------------------------------------------------------

LBF = 4.4482216152605  # [N], exact definition


def test_default_map_is_per_unit_force_and_a_given_force_scales_it(vibounce_case):
    # Source: linearity of the steady harmonic response (the engine solves a linear system
    # whose right-hand side is the force): a force F gives F times the unit-force map. The
    # damping is linear too (vibounce: a constant level, no Coulomb term). Tolerance 1e-12
    # relative (round-off of one multiplication).
    f = [1.0, 7.0, 30.0]
    unit = spectra(vibounce_case, bit_depths_m=[2000.0, 2500.0], frequency_hz=f)
    data = unit.to_json()
    assert data["unit"] == "m/s^2"  # the quantity's unit, as it was
    assert data["magnitude_unit"] == "m/s^2 per N" and data["per_unit_force"] is True
    assert data["force_amplitude"] == 1.0 and data["force_amplitude_n"] == 1.0
    assert data["force_unit"] == "N" and "torque_amplitude_nm" not in data
    # human lines in the case's units: per lbf, ft/s^2 for an oilfield case (JSON stays SI)
    assert "per unit force at the bit [ft/s^2 per lbf]" in unit.summary()
    assert "per unit force at the bit [m/s^2 per N]" in unit.summary("si")
    assert unit.to_dataframe().attrs["magnitude_unit"] == "m/s^2 per N"
    # (ft/s^2)/lbf = (m/s^2)/N × (N per lbf)/(m per ft), both factors exact definitions
    assert unit.magnitude_scale("oilfield") == pytest.approx(LBF / 0.3048, rel=1e-14)
    assert unit.magnitude_scale("si") == 1.0

    force = 5000 * LBF
    given = spectra(vibounce_case, bit_depths_m=[2000.0, 2500.0], frequency_hz=f, force_n=force)
    np.testing.assert_allclose(given.magnitude, force * unit.magnitude, rtol=1e-12)
    data = given.to_json()
    assert data["magnitude_unit"] == "m/s^2" and data["per_unit_force"] is False
    assert data["force_amplitude_n"] == pytest.approx(force, rel=1e-15)
    # the level is for that force, shown in the case's units (oilfield: klbf)
    assert "for a 5 klbf force at the bit [ft/s^2]" in given.summary()
    assert given.magnitude_scale("oilfield") == pytest.approx(1 / 0.3048, rel=1e-14)
    assert given.magnitude_label("si") == "|acceleration| for a 22.24 kN force at the bit [m/s^2]"
    # the generic force argument is the same amplitude
    same = spectra(vibounce_case, bit_depths_m=[2000.0, 2500.0], frequency_hz=f, force=force)
    np.testing.assert_array_equal(same.magnitude, given.magnitude)


def test_torsional_map_is_per_unit_torque(vibounce_case):
    f = [0.7, 3.3]
    unit = spectra(vibounce_case, motion="torsional", bit_depths_m=[2500.0], frequency_hz=f)
    data = unit.to_json()
    assert data["magnitude_unit"] == "rad/s^2 per N.m" and data["force_unit"] == "N.m"
    assert data["torque_amplitude_nm"] == 1.0 and "force_amplitude_n" not in data
    assert unit.excitation_text() == "per unit torque at the bit"
    torque = 1000.0
    given = spectra(
        vibounce_case, motion="torsional", bit_depths_m=[2500.0], frequency_hz=f, torque_nm=torque
    )
    np.testing.assert_allclose(given.magnitude, torque * unit.magnitude, rtol=1e-12)
    # 1000 N.m = 737.56 ft-lbf (1 ft-lbf = 1.3558179483314004 N.m)
    assert given.excitation_text() == "for a 737.6 ft-lbf torque at the bit"


@pytest.mark.parametrize(
    "kwargs, where, text",
    [
        ({"motion": "torsional", "force_n": 10.0}, "force_n", "driven by a torque"),
        ({"torque_nm": 10.0}, "torque_nm", "driven by a force"),
        ({"force": 2.0, "force_n": 10.0}, "force_n", "not both"),
        ({"force_n": -10.0}, "force_n", "> 0"),
        ({"force_n": 0.0}, "force_n", "non-zero"),
        ({"force_n": float("inf")}, "force_n", "finite"),
    ],
)
def test_bad_excitation(kwargs, where, text, vibounce_case):
    with pytest.raises(InputError) as err:
        spectra(vibounce_case, bit_depths_m=[2500.0], frequency_hz=[1.0], **kwargs)
    assert err.value.parameter == where and text in err.value.message


def test_formation_response_takes_a_force_and_is_per_unit_force_otherwise(vibounce_case):
    # Source: linearity, as for the map.
    f = [2.0, 13.0]
    unit = formation_spectra(vibounce_case, frequency_hz=f)
    given = formation_spectra(vibounce_case, frequency_hz=f, force_n=1e4)
    for name in unit.magnitude:
        np.testing.assert_allclose(given.magnitude[name], 1e4 * unit.magnitude[name], rtol=1e-12)
    assert unit.to_json()["magnitude_unit"] == "m/s^2 per N"
    assert given.to_json()["magnitude_unit"] == "m/s^2"
    assert given.to_json()["force_amplitude_n"] == 1e4
    assert unit.to_json()["top"] == "rig"
    with pytest.raises(InputError) as err:
        formation_spectra(vibounce_case, frequency_hz=f, force=1.0, force_n=2.0)
    assert err.value.parameter == "force_n"


def test_torsional_surface_is_zero_with_the_fixed_top_and_warned(vibounce_case):
    # Source: the boundary conditions. The torsional defaults are a fixed top (twist 0 there)
    # and a free bit (torque 0 there), so the surface acceleration and the bit torque are zero
    # at every frequency: the result says so. A free top moves: no such warning.
    f = [0.5, 1.7, 4.2]
    depths = [2000.0, 2500.0]
    surface = spectra(
        vibounce_case, motion="torsional", sensor="surface", bit_depths_m=depths, frequency_hz=f
    )
    assert surface.top == "fixed" and surface.bit == "free"
    assert not np.any(surface.magnitude)
    zero = [w for w in surface.warnings if "zero at every frequency" in w]
    assert zero == [
        "the torsional acceleration at the surface is zero at every frequency because the top "
        "is fixed (it does not move), so the map is blank; use a free top (top='free') or a "
        "sensor below the surface"
    ]
    assert any(w.startswith("no damping at all") for w in surface.warnings)  # still undamped
    free = spectra(
        vibounce_case,
        motion="torsional",
        sensor="surface",
        top="free",
        bit_depths_m=depths,
        frequency_hz=f,
    )
    assert free.top == "free" and np.all(free.magnitude > 0)
    assert not [w for w in free.warnings if "zero at every frequency" in w]

    torque = spectra(
        vibounce_case, motion="torsional", quantity="force", bit_depths_m=depths, frequency_hz=f
    )
    assert not np.any(torque.magnitude)
    assert any("at the bit is zero" in w and "the bit is free" in w for w in torque.warnings)


def test_torsional_free_top_matches_the_free_free_rod(uniform_case):
    # Source: closed form for a uniform shaft free at both ends with a torque T at x = L:
    # θ = A cos(kx), GJ θ'(L) = T gives |θ(0)| = T / (GJ k |sin kL|), k = ω sqrt(ρ/G); the
    # acceleration is ω²|θ(0)|. Frequencies within 3 % of a resonance (n c/2L) or of an
    # antiresonance of the top's response are left out (ill-conditioned undamped magnitude).
    # Tolerance 1e-9 relative (round-off, as for the axial closed forms).
    case = uniform_case()
    g_modulus, rho = 79.3e9, 7850.0
    j = np.pi / 32 * (OD**4 - ID**4)
    c = np.sqrt(g_modulus / rho)
    f = default_frequencies_hz()[::7]
    phase = (f / (c / (2 * LENGTH))) % 1.0
    f = f[(phase > 0.03) & (phase < 0.97)]
    result = spectra(
        case,
        motion="torsional",
        sensor="surface",
        top="free",
        bit_depths_m=[LENGTH],
        frequency_hz=f,
    )
    omega = 2 * np.pi * f
    k = omega / c
    expected = omega**2 / (g_modulus * j * k * np.abs(np.sin(k * LENGTH)))
    np.testing.assert_allclose(result.magnitude[0], expected, rtol=1e-9)
    assert result.magnitude_unit == "rad/s^2 per N.m"


@pytest.mark.parametrize(
    "kwargs, reason",
    [
        ({"bit": "fixed"}, "the bit is fixed"),  # acceleration at a fixed bit
        ({"sensor": "surface", "top": "fixed"}, "the top is fixed"),
        ({"sensor": 0.0, "top": "fixed"}, "the top is fixed"),  # an MD of 0 is the top node
        ({"sensor": "surface", "top": "free", "quantity": "force"}, "the top is free"),
        ({"bit": "free", "quantity": "force"}, "the bit is free"),
    ],
)
def test_axial_zero_at_a_boundary_is_warned(kwargs, reason, vibounce_case):
    r = spectra(vibounce_case, bit_depths_m=[2500.0], frequency_hz=[1.0, 9.0], **kwargs)
    assert not np.any(r.magnitude)
    (text,) = [w for w in r.warnings if "zero at every frequency" in w]
    assert reason in text and "axial" in text


def test_no_zero_warning_where_the_sensor_moves(vibounce_case):
    # the defaults (rig on top, rock spring at the bit), a sensor inside the string and the
    # force in the rock spring are all non-zero: no warning at all (vibounce is damped axially)
    for kwargs in ({}, {"sensor": "surface"}, {"quantity": "force"}, {"sensor": 1000.0}):
        r = spectra(vibounce_case, bit_depths_m=[2500.0], frequency_hz=[1.0, 9.0], **kwargs)
        assert np.all(r.magnitude > 0) and r.warnings == (), kwargs


def test_formation_surface_sensor_under_a_fixed_top_is_warned(vibounce_case):
    r = formation_spectra(vibounce_case, frequency_hz=[1.0, 9.0], sensor="surface", top="fixed")
    assert all(not np.any(m) for m in r.magnitude.values())
    (text,) = r.warnings
    assert text.startswith("the axial acceleration at the surface is zero at every frequency")
    assert "so the figure is blank" in text


def test_map_records_boundaries_and_damping(vibounce_case, horizontal_aot_case):
    r = spectra(vibounce_case, bit_depths_m=[2500.0], frequency_hz=[1.0])
    assert (r.top, r.bit, r.damping_sources) == ("rig", "rock", ("constant",))
    data = r.to_json()
    assert (data["top"], data["bit"], data["damping_sources"]) == ("rig", "rock", ["constant"])
    torsion = spectra(vibounce_case, motion="torsional", bit_depths_m=[2500.0], frequency_hz=[1.0])
    assert torsion.damping_sources == ()  # undamped: the warning's case
    assert torsion.assumptions_text() == "top fixed, bit free; no damping"
    # horizontal-aot: loss factor, mud and Coulomb friction (the well has a build and a lateral)
    lateral = spectra(horizontal_aot_case, bit_depths_m=[3000.0], frequency_hz=[16.0])
    assert lateral.damping_sources == ("loss factor", "mud", "Coulomb")
