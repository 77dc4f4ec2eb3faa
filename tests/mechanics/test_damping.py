"""Tests of drillwave.mechanics.damping (Shor 2016 §3.4, eq. 3.117–3.123, eq. 4.5)."""

from __future__ import annotations

import matplotlib
import numpy as np
import pytest
from scipy.special import ive, kve

from drillwave.errors import InputError
from drillwave.mechanics import damping as dmp

matplotlib.use("Agg")

INCH = 0.0254


@pytest.fixture(scope="module")
def make_grid(grid_from_arrays):
    """``make_grid(n=4, length=9.144, od=5 in, id_=4.276 in)``: a small straight vertical Grid
    built directly from arrays (the builder is separate): ``n`` 30 ft joints of 5 in drill pipe
    with 6.625 in tool joints, loss factor 0.04, the upper half cased, in an 8.5 in hole."""

    def make(n: int = 4, length: float = 9.144, od: float = 5 * INCH, id_: float = 4.276 * INCH):
        nodes = np.concatenate([[0.0], np.cumsum(np.full(n, length))])
        return grid_from_arrays(
            nodes,
            length_m=np.full(n, length),
            od_m=od,
            id_m=id_,
            contact_od_m=6.625 * INCH,
            loss_factor=0.04,
            cased=np.array([True] * (n // 2) + [False] * (n - n // 2)),
        )

    return make


# ---------------------------------------------------------------- Coulomb energy equivalence


def _friction_work_per_cycle(force, amplitude, omega, steady=0.0, samples=400_000):
    """Work of friction force·sign(v₀ + ẋ) against ẋ over one cycle of x = X sin ωt.

    Midpoint rule on a uniform grid in phase; the integrand has jump discontinuities where the
    sliding direction reverses, so the error is at most (jump 2·F·V) × (step) per jump.
    """
    phase = (np.arange(samples) + 0.5) * (2 * np.pi / samples)
    velocity = omega * amplitude * np.cos(phase)
    integrand = force * np.sign(steady + velocity) * velocity  # power
    return integrand.sum() * (2 * np.pi / samples) / omega


def test_coulomb_axial_energy_closed_form():
    # Source: Shor (2016) eq. 3.117 and §3.4.2.1: Coulomb dissipates 4 μ N X per cycle and a
    # viscous damper π C ω X²; both sides are closed forms, so agreement is to round-off.
    normal = np.array([0.0, 150.0, 2500.0])
    mu = np.array([0.2, 0.3, 0.25])
    omega = np.array([0.5, 6.0, 300.0])
    amplitude = 0.0127
    c = dmp.coulomb_equivalent_axial(normal, mu, omega, amplitude)
    assert c.shape == (3, 3)
    viscous = np.pi * c * omega[None, :] * amplitude**2
    coulomb = 4 * (mu * normal)[:, None] * np.ones((1, 3)) * amplitude
    np.testing.assert_allclose(viscous, coulomb, rtol=1e-13, atol=0.0)


def test_coulomb_torsional_energy_closed_form():
    # Source: derivation in docs/models/damping.md: the torque μNr dissipates 4 μ N r Θ per
    # cycle; π c ω Θ² must equal it (closed forms, round-off tolerance).
    normal = np.array([100.0, 900.0])
    mu = np.array([0.2, 0.35])
    radius = np.array([0.0635, 0.084])
    omega = np.array([1.0, 12.0, 80.0])
    theta = 0.3
    c = dmp.coulomb_equivalent_torsional(normal, mu, radius, omega, theta)
    assert c.shape == (2, 3)
    viscous = np.pi * c * omega[None, :] * theta**2
    coulomb = np.broadcast_to((4 * mu * normal * radius * theta)[:, None], (2, 3))
    np.testing.assert_allclose(viscous, coulomb, rtol=1e-13, atol=0.0)


@pytest.mark.parametrize("motion", ["axial", "torsional"])
def test_coulomb_energy_by_quadrature(motion):
    # Source: independent numerical integration of one cycle of sinusoidal motion against a
    # sign-friction law (no use of the 4μNX result). With 400 000 midpoints the integrand
    # |cos| has only kinks at the reversals (exact zeros there), so the midpoint error is
    # O(h²) ≈ 2.5e-10 relative; rtol 1e-8 leaves margin.
    omega, amplitude = 7.0, (0.01 if motion == "axial" else 0.2)
    normal, mu, radius = 320.0, 0.27, 0.07
    if motion == "axial":
        c = dmp.coulomb_equivalent_axial([normal], [mu], [omega], amplitude)[0, 0]
        force = mu * normal
    else:
        c = dmp.coulomb_equivalent_torsional([normal], [mu], [radius], [omega], amplitude)[0, 0]
        force = mu * normal * radius
    work = _friction_work_per_cycle(force, amplitude, omega)
    assert np.pi * c * omega * amplitude**2 == pytest.approx(work, rel=1e-8)


@pytest.mark.parametrize("steady_fraction", [0.0, 0.3, 0.8, 1.5])
def test_coulomb_steady_speed_by_quadrature(steady_fraction):
    # Source: numerical integration of sign-friction with a steady sliding speed v₀ =
    # fraction·ωX (the reversal factor √(1 − (v₀/ωX)²) is derived in the docs). Here the
    # power jumps by 2·F·v₀ at each of the two reversal phases, so the midpoint error is at most
    # 2 × 2F·v₀·h/ω = 4FX·fraction·h with h = 2π/4e5 ≈ 1.6e-5, i.e. < 1.3e-5 of the full
    # 4FX; tolerance 1e-4 of 4FX (absolute, so that the fraction ≥ 1 case, 0, is covered).
    omega, amplitude, normal, mu, radius = 5.0, 0.25, 500.0, 0.3, 0.06
    steady = steady_fraction * omega * amplitude
    c = dmp.coulomb_equivalent_torsional([normal], [mu], [radius], [omega], amplitude, steady)[0, 0]
    force = mu * normal * radius
    work = _friction_work_per_cycle(force, amplitude, omega, steady=steady)
    full = 4 * force * amplitude
    assert abs(np.pi * c * omega * amplitude**2 - work) / full < 1e-4
    if steady_fraction >= 1.0:
        assert c == 0.0


def test_coulomb_matches_eq_4_5_by_hand():
    # Source: Shor (2016) eq. 4.5 evaluated by hand: N = 1000 N/m, μ = 0.25, f = 10 Hz,
    # X = 0.0127 m: C = 4·250 / (π · 20π · 0.0127) = 1000 / 2.506874 = 398.9023 N·s/m².
    c = dmp.coulomb_equivalent_axial([1000.0], [0.25], [2 * np.pi * 10.0], 0.0127)[0, 0]
    assert c == pytest.approx(1000.0 / (np.pi * 2 * np.pi * 10.0 * 0.0127), rel=1e-14)
    assert c == pytest.approx(398.9023, rel=1e-6)


# ---------------------------------------------------------------- mud damping


def test_mud_damping_hand_computation():
    # Source: Shor (2016) eq. 3.123 evaluated by hand for OD 5 in, ID 4.276 in, μ = 20 cP,
    # ρ = 1200 kg/m³, f = 10 Hz: r_o + r_i = 0.0635 + 0.0543052 = 0.1178052 m;
    # √(1200·0.02·62.83185/2) = √753.982 = 27.45874; c = 2π·0.1178052·27.45874 = 20.32473.
    # Torsional (derived): 2π(0.0635³ + 0.0543052³)·27.45874 = 2π·4.161969e-4·27.45874
    # = 0.0718058. rtol 1e-5: the hand values carry 6–7 significant figures.
    omega = [2 * np.pi * 10.0]
    axial = dmp.mud_damping_per_length([5 * INCH], [4.276 * INCH], 0.02, 1200.0, omega, "axial")
    tors = dmp.mud_damping_per_length([5 * INCH], [4.276 * INCH], 0.02, 1200.0, omega, "torsional")
    assert axial[0, 0] == pytest.approx(20.32473, rel=1e-5)
    assert tors[0, 0] == pytest.approx(0.0718058, rel=1e-5)
    mass = dmp.mud_added_mass_per_length([5 * INCH], [4.276 * INCH], 0.02, 1200.0, omega, "axial")
    # eq. 3.122 vs 3.123: c_m = ω m' exactly (round-off).
    assert axial[0, 0] == pytest.approx(omega[0] * mass[0, 0], rel=1e-14)


def test_mud_damping_scaling():
    # Source: the form of Shor (2016) eq. 3.123: c ∝ √μ, ∝ √ρ, ∝ √ω, ∝ (r_o + r_i); 0 at μ = 0.
    # Exact power laws, round-off tolerance.
    od, id_ = [0.127, 0.2], [0.1, 0.0]
    omega = np.array([1.0, 4.0, 100.0])
    base = dmp.mud_damping_per_length(od, id_, 0.01, 1000.0, omega, "axial")
    assert base.shape == (2, 3)
    np.testing.assert_allclose(base[:, 1] / base[:, 0], 2.0, rtol=1e-14)
    np.testing.assert_allclose(base[:, 2] / base[:, 0], 10.0, rtol=1e-14)
    np.testing.assert_allclose(
        dmp.mud_damping_per_length(od, id_, 0.04, 1000.0, omega, "axial") / base, 2.0, rtol=1e-14
    )
    np.testing.assert_allclose(
        dmp.mud_damping_per_length(od, id_, 0.01, 4000.0, omega, "axial") / base, 2.0, rtol=1e-14
    )
    assert base[0, 0] / base[1, 0] == pytest.approx((0.127 + 0.1) / 0.2, rel=1e-14)
    assert np.all(dmp.mud_damping_per_length(od, id_, 0.0, 1000.0, omega, "torsional") == 0.0)


def _exact_cylinder_damping(radius, mu, rho, omega, motion, side):
    """In-phase wall load per unit velocity of an oscillating cylinder in a viscous fluid.

    Exact solutions of the unsteady Stokes equations with k = √(iω/ν): outside (infinite
    fluid) axial w ∝ K0(kr), torsional v_θ ∝ K1(kr); inside (filled bore) I0(kr), I1(kr).
    """
    k = np.sqrt(1j * omega * rho / mu)
    z = k * radius
    if motion == "axial" and side == "outside":
        value = 2 * np.pi * radius * mu * k * kve(1, z) / kve(0, z)
    elif motion == "axial":
        value = 2 * np.pi * radius * mu * k * ive(1, z) / ive(0, z)
    elif side == "outside":
        value = 2 * np.pi * radius**2 * mu * (z * kve(0, z) / kve(1, z) + 2)
    else:
        value = 2 * np.pi * radius**2 * mu * (z * ive(0, z) / ive(1, z) - 2)
    return value.real


@pytest.mark.parametrize("motion, correction", [("axial", 0.5), ("torsional", 1.5)])
@pytest.mark.parametrize("side", ["outside", "inside"])
def test_mud_damping_is_the_thin_layer_limit_of_the_exact_cylinder(motion, correction, side):
    # Source: the exact Stokes-layer solutions for an axially / torsionally oscillating
    # cylinder (Bessel functions, scipy.special), independent of eq. 3.123. Asymptotically
    # exact / flat = 1 ± correction·δ/r + O((δ/r)²) with correction 1/2 (axial) and 3/2
    # (torsional), + outside, − in the bore (docs/models/damping.md). We check the flat
    # formula against the exact value with that first-order term, to (δ/r)² (the size of
    # the next term, whose coefficient is < 1 here), at δ/r between 0.004 and 0.04.
    mu, rho, radius = 0.02, 1200.0, 0.06
    for f in (1.0, 10.0, 100.0):
        omega = 2 * np.pi * f
        delta = np.sqrt(2 * mu / (rho * omega))
        ratio = delta / radius
        od, id_ = (2 * radius, 0.0) if side == "outside" else (0.0, 2 * radius)
        flat = dmp.mud_damping_per_length([od], [id_], mu, rho, [omega], motion)[0, 0]
        exact = _exact_cylinder_damping(radius, mu, rho, omega, motion, side)
        sign = 1.0 if side == "outside" else -1.0
        assert exact / flat == pytest.approx(1 + sign * correction * ratio, abs=ratio**2)


# ---------------------------------------------------------------- hysteretic equivalence


def test_hysteretic_viscous_energy_per_cycle():
    # Source: energy per cycle of F = Re[k(1 + iη) X e^{iωt}] against x = X cos ωt, integrated
    # numerically over one period (trapezoid rule on a periodic analytic integrand: spectral
    # accuracy, ~1e-15), equals π c ω X² for c = η k / ω.
    k, eta, omega, amplitude = 3.2e6, 0.04, 2 * np.pi * 7.5, 0.003
    c = dmp.structural_damping_coefficient([k], [eta], [omega])[0, 0]
    t = np.linspace(0.0, 2 * np.pi / omega, 257)[:-1]
    x = amplitude * np.exp(1j * omega * t)
    force = (k * (1 + 1j * eta) * x).real
    velocity = (1j * omega * x).real
    work = np.sum(force * velocity) * (t[1] - t[0])
    assert work == pytest.approx(np.pi * c * omega * amplitude**2, rel=1e-12)
    assert c == pytest.approx(eta * k / omega, rel=1e-15)


def test_hysteretic_equivalent_per_length_propagation_constant():
    # Source: Shor (2016) eq. 4.2 with C = η ω ρA against the complex-modulus γ² = −ω²ρ/(E(1+iη));
    # the relative difference is exactly η²/(1 + η²) (closed form), checked to round-off.
    E, rho, area, eta = 207e9, 7850.0, 3.6e-3, 0.04
    omega = np.array([1.0, 50.0, 2000.0])
    c = dmp.hysteretic_equivalent_damping_per_length([rho * area], [eta], omega)[0]
    gamma2_visc = (1j * omega / E) * (1j * omega * rho + c / area)
    gamma2_hyst = -(omega**2) * rho / (E * (1 + 1j * eta))
    rel = np.abs(gamma2_visc - gamma2_hyst) / np.abs(gamma2_visc)
    np.testing.assert_allclose(rel, eta**2 / (1 + eta**2), rtol=1e-10)
    # Shor (2016) §3.4.1: η is twice the modal damping ratio ζ = C / (2 ω ρA).
    np.testing.assert_allclose(c / (2 * omega * rho * area), eta / 2, rtol=1e-14)


# ---------------------------------------------------------------- constant, shapes, wrapper


def test_constant_damping_shape_and_value():
    # Source: definition (uniform C per length, Shor 2016 §4.6.2 / eq. 4.2); exact.
    c = dmp.constant_damping_per_length(250.0, 5, 3)
    assert c.shape == (5, 3) and np.all(c == 250.0)
    per_element = dmp.constant_damping_per_length(np.arange(5.0), 5, 2)
    assert np.array_equal(per_element[:, 1], np.arange(5.0))


def test_shapes_of_inner_functions():
    # Source: API contract (n, nf); exact.
    n, nf = 6, 11
    omega = np.linspace(1.0, 100.0, nf)
    ones = np.ones(n)
    for result in (
        dmp.structural_damping_coefficient(ones, 0.04, omega),
        dmp.hysteretic_equivalent_damping_per_length(ones, ones, omega),
        dmp.mud_damping_per_length(ones, ones, 0.01, 1000.0, omega, "axial"),
        dmp.mud_added_mass_per_length(ones, ones, 0.01, 1000.0, omega, "torsional"),
        dmp.coulomb_equivalent_axial(ones, 0.2, omega, 0.01),
        dmp.coulomb_equivalent_torsional(ones, 0.2, 0.05, omega, 0.1, 0.5),
    ):
        assert result.shape == (n, nf)


def test_per_element_amplitude():
    # Source: API contract: a 1-D amplitude (or steady speed) is one value per element (n,),
    # not per frequency; the result must equal the element-by-element scalar calls (exact).
    normal, mu, omega = np.array([100.0, 200.0, 300.0]), 0.3, np.array([1.0, 5.0])
    amplitude = np.array([0.01, 0.02, 0.04])
    c = dmp.coulomb_equivalent_axial(normal, mu, omega, amplitude)
    t = dmp.coulomb_equivalent_torsional(normal, mu, 0.06, omega, amplitude, amplitude)
    assert c.shape == t.shape == (3, 2)
    for i in range(3):
        np.testing.assert_array_equal(
            c[i], dmp.coulomb_equivalent_axial(normal[i : i + 1], mu, omega, amplitude[i])[0]
        )
        np.testing.assert_array_equal(
            t[i],
            dmp.coulomb_equivalent_torsional(
                normal[i : i + 1], mu, 0.06, omega, amplitude[i], amplitude[i]
            )[0],
        )


def test_wrapper_sums_the_parts(make_grid):
    # Source: the wrapper must equal the sum of the inner functions it calls (exact), with the
    # normal force per element divided by the element length.
    grid = make_grid(n=4)
    f = np.array([0.5, 2.0, 10.0])
    omega = 2 * np.pi * f
    normal = np.array([0.0, 100.0, 400.0, 900.0])
    mu = np.where(grid.cased, 0.2, 0.3)
    assert np.array_equal(mu, [0.2, 0.2, 0.3, 0.3])
    model = dmp.DampingModel(
        constant_per_length_axial=120.0,
        constant_per_length_torsional=3.0,
        mud_viscosity_pa_s=0.02,
        mud_density_kg_m3=1200.0,
        coulomb=True,
        displacement_amplitude_m=0.01,
        angle_amplitude_rad=0.2,
    )
    for motion in ("axial", "torsional"):
        parts = dmp.damping_breakdown(grid, motion, f, model, normal_force_n=normal, friction=mu)
        total = dmp.damping_per_length(grid, motion, f, model, normal_force_n=normal, friction=mu)
        assert total.shape == (4, 3)
        mud = dmp.mud_damping_per_length(grid.od_m, grid.id_m, 0.02, 1200.0, omega, motion)
        if motion == "axial":
            coul = dmp.coulomb_equivalent_axial(normal / grid.length_m, mu, omega, 0.01)
            const = 120.0
        else:
            coul = dmp.coulomb_equivalent_torsional(
                normal / grid.length_m, mu, grid.contact_od_m / 2, omega, 0.2
            )
            const = 3.0
        np.testing.assert_allclose(total, const + mud + coul, rtol=1e-14)
        np.testing.assert_allclose(parts.coulomb, coul, rtol=1e-14)
        assert np.all(parts.constant == const)
        assert np.array_equal(parts.total, total)
        assert np.all(coul[0] == 0.0) and np.all(coul[1:] > 0.0)


def test_wrapper_default_model_is_zero_and_json_plot(make_grid):
    # Source: DampingModel() asks for nothing, so the total is exactly 0; JSON keys are SI.
    grid = make_grid(n=3)
    total = dmp.damping_per_length(grid, "axial", [0.0, 1.0], dmp.DampingModel())
    assert total.shape == (3, 2) and np.all(total == 0.0)
    parts = dmp.damping_breakdown(
        grid, "torsional", [1.0], dmp.DampingModel(constant_per_length_torsional=2.0)
    )
    out = parts.to_json()
    assert out["total_nm_s_per_m"] == [[2.0]] * 3 and len(out["md_m"]) == 3
    ax = parts.plot(units="oilfield").axes[0]
    assert ax.get_ylabel() == "MD [ft]"
    dmp.DampingModel(mud_viscosity_pa_s=0.01, mud_density_kg_m3=1000.0).to_json()


# ---------------------------------------------------------------- bad input


@pytest.mark.parametrize(
    "kwargs, field",
    [
        ({"mud_viscosity_pa_s": -0.01, "mud_density_kg_m3": 1000.0}, "damping.mud_viscosity_pa_s"),
        ({"mud_viscosity_pa_s": 0.01}, "damping.mud_density_kg_m3"),
        ({"mud_viscosity_pa_s": 0.01, "mud_density_kg_m3": -1.0}, "damping.mud_density_kg_m3"),
        ({"constant_per_length_axial": -5.0}, "damping.constant_per_length_axial"),
        ({"constant_per_length_torsional": float("nan")}, "damping.constant_per_length_torsional"),
        ({"displacement_amplitude_m": 0.0}, "damping.displacement_amplitude_m"),
        ({"displacement_amplitude_m": -0.01}, "damping.displacement_amplitude_m"),
        ({"angle_amplitude_rad": 0.0}, "damping.angle_amplitude_rad"),
        ({"steady_speed_torsional_rad_s": float("inf")}, "damping.steady_speed_torsional_rad_s"),
    ],
)
def test_bad_model_fields(kwargs, field):
    # Source: the validation rules (InputError naming the field and the rule).
    with pytest.raises(InputError) as info:
        dmp.DampingModel(**kwargs)
    assert info.value.where == field


def test_bad_wrapper_input(make_grid):
    # Source: the validation rules of damping_breakdown.
    grid = make_grid(n=3)
    coulomb = dmp.DampingModel(coulomb=True)
    cases = [
        (dict(motion="lateral", model=dmp.DampingModel()), "motion"),
        (dict(model=coulomb, friction=0.3), "normal_force_n"),
        (dict(model=coulomb, normal_force_n=np.ones(3)), "friction"),
        (dict(model=coulomb, normal_force_n=np.ones(2), friction=0.3), "normal_force_n"),
        (dict(model=coulomb, normal_force_n=-np.ones(3), friction=0.3), "normal_force_n"),
        (dict(model=coulomb, normal_force_n=np.ones(3), friction=-0.3), "friction"),
        (
            dict(model=coulomb, normal_force_n=np.ones(3), friction=0.3, f=[0.0, 1.0]),
            "frequency_hz",
        ),
        (dict(model=dmp.DampingModel(), f=[-1.0]), "frequency_hz"),
        (
            dict(motion="torsional", model=coulomb, normal_force_n=np.ones(3), friction=0.3),
            "damping.angle_amplitude_rad",
        ),
    ]
    for case, field in cases:
        with pytest.raises(InputError) as info:
            dmp.damping_per_length(
                grid,
                case.get("motion", "axial"),
                case.get("f", [1.0, 2.0]),
                case["model"],
                normal_force_n=case.get("normal_force_n"),
                friction=case.get("friction"),
            )
        assert info.value.where == field, case
