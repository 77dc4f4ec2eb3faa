"""Tests of the bit-bounce phase diagram (drillwave.analysis.bounce), Shor (2016) §4.6.2."""

from __future__ import annotations

import functools
import json

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from drillwave.analysis.bounce import (  # noqa: E402
    bit_dynamic_stiffness,
    bit_phase,
    bounce,
    case_with_collar_below_shock_sub,
    phase_deg,
    union_of_intervals,
    unsafe_intervals,
)
from drillwave.attachments import rig_from_case  # noqa: E402
from drillwave.errors import InputError  # noqa: E402
from drillwave.frequency.elements import line_parameters  # noqa: E402

L_ROD = 2000.0
OD, ID = 0.127, 0.1086
E, RHO = 207e9, 7850.0
LEVELS = [25.0, 50.0, 100.0]  # the levels recommended for the vibounce case [N·s/m²]


# The uniform rod of the closed forms: 2000 m of 5 in pipe in air (no buoyancy or mud damping),
# hung from the rig, tricone bit (3 lobes), undamped; options of build_uniform_pipe_case.
UNIFORM_CASE = dict(length=L_ROD, od=OD, id_=ID, fluid_density=0.0, rig=True, lobes=3, constant=0.0)


@pytest.fixture(scope="module")
def uniform_case(uniform_pipe_case):
    """``uniform_case(*, rig=True, lobes=3, rock=None, constant=0.0)``: a uniform drill pipe in
    a vertical well, hung from a rig (SI case mapping, UNIFORM_CASE)."""
    return functools.partial(uniform_pipe_case, **UNIFORM_CASE)


def closed_form_bit_stiffness(case, frequency_hz, rock=None):
    """Bit dynamic stiffness of a uniform undamped rod under a rig spring-mass [N/m].

    Derivation (x down from the rig, U = A cos βx + B sin βx, β = ω/v, F = EA U'): the rig
    node gives F(0) = K0 U(0) with K0 = k − mω² (Shor 2016 eq. 4.17; docs/models/errata.md), so
    U(L) = U0 (cos βL + K0 sin βL / z), F(L) = U0 (K0 cos βL − z sin βL), z = EA β = ω √(EA ρA):

        K_bit = F(L)/U(L) = z (K0 cos βL − z sin βL) / (z cos βL + K0 sin βL)
              = z (K0 − z tan βL) / (z + K0 tan βL).

    A rock spring k_r in series gives K k_r / (K + k_r).
    """
    rig = rig_from_case(case)  # k and m of the rig (inputs, not under test)
    area = np.pi / 4 * (OD**2 - ID**2)
    ea, rho_a = E * area, RHO * area
    w = 2 * np.pi * np.asarray(frequency_hz)
    z = w * np.sqrt(ea * rho_a)
    bl = w * np.sqrt(rho_a / ea) * L_ROD
    k0 = rig.spring - rig.mass * w**2
    k = z * (k0 * np.cos(bl) - z * np.sin(bl)) / (z * np.cos(bl) + k0 * np.sin(bl))
    if rock is not None:
        k = k * rock / (k + rock)
    return k


def test_bit_stiffness_matches_closed_form_uniform_rod_on_rig(uniform_case):
    # Source: closed form derived in closed_form_bit_stiffness (uniform undamped rod, rig
    # spring-mass on top), 400 RPMs over 20–250 RPM (about 13 resonances of the string).
    # Tolerance 1e-9 of |K| + z: the engine's element matrices are exact for a uniform rod, so
    # only rounding remains (measured ~2e-11); near a zero of K the error is absolute at
    # the scale z of the pipe's characteristic stiffness, hence the + z.
    case = uniform_case()
    result = bounce(case, levels=[0.0], n_rpm=400)
    k_cf = closed_form_bit_stiffness(case, result.frequency_hz)
    z = 2 * np.pi * result.frequency_hz * np.sqrt(E * RHO) * np.pi / 4 * (OD**2 - ID**2)
    k = result.bit_dynamic_stiffness_n_per_m[0]
    np.testing.assert_array_less(np.abs(k - k_cf) / (np.abs(k_cf) + z), 1e-9)
    # eq. 4.15: tricone at surface speed only, f = 3 RPM / 60.
    np.testing.assert_allclose(result.frequency_hz, 3 * result.rpm / 60, rtol=1e-14)
    # Undamped: the phase is 0° (spring-like) or 180° (mass-like) exactly, as sign(K) says.
    expected = np.where(k_cf > 0, 0.0, 180.0)
    np.testing.assert_allclose(result.phase_deg[0], expected, atol=1e-6)


def test_rock_spring_in_series_matches_closed_form(uniform_case):
    # Source: the closed form with the bit-rock spring in series (Table 4.1's bit element as
    # the last factor of eq. 4.16). Same tolerance argument as above.
    rock = 5.0e8
    case = uniform_case(rock=rock)
    result = bounce(case, levels=[0.0], n_rpm=150)
    k_cf = closed_form_bit_stiffness(case, result.frequency_hz, rock=rock)
    k = result.bit_dynamic_stiffness_n_per_m[0]
    np.testing.assert_array_less(np.abs(k - k_cf) / (np.abs(k_cf) + rock), 1e-9)
    assert result.rock_stiffness_n_per_m == pytest.approx(rock)


def test_small_damping_phase_leaves_0_and_180_continuously(uniform_case):
    # Source: first-order perturbation of the closed form: with viscous damping c the bit
    # stiffness gains Im K ∝ c, so the phase departs from 0°/180° linearly in c. Checked:
    # 0 < φ < 180 strictly for c > 0 (passive, Im K > 0), deviation from the undamped
    # value below 2° at c = 1e-3 N·s/m², and deviation(1e-2)/deviation(1e-3) = 10 within 2 %
    # wherever the deviation is small (< 1°, the linear regime; measured 9.9992–10.0000).
    case = uniform_case()
    result = bounce(case, levels=[0.0, 1e-3, 1e-2], n_rpm=400)
    undamped, small, larger = result.phase_deg
    for row in (small, larger):
        assert np.all((row > 0) & (row < 180))
    dev_small = np.abs(small - undamped)
    dev_larger = np.abs(larger - undamped)
    assert dev_small.max() < 2.0
    linear = dev_larger < 1.0
    assert linear.mean() > 0.9
    np.testing.assert_allclose(dev_larger[linear] / dev_small[linear], 10.0, rtol=0.02)


def raw_product_bit_stiffness(grid, top, frequency_hz, c):
    """Straightforward eq. 4.16–4.18: multiply the 2 × 2 element matrices top to bit.

    Beam: eq. 4.1 with γ, Z0 of eq. 4.2–4.3 (iωZ0 = EA γ). Shock sub: a massless spring
    (eq. 4.4 with m = 0) with its own mass lumped half to each end node (Shor eq. 3.60/3.69,
    the engine's documented convention). State (U, F) with F = EA U'; top F = K0 U.
    """
    w = 2 * np.pi * np.asarray(frequency_hz)
    p11 = np.ones_like(w, dtype=complex)
    p12 = np.zeros_like(p11)
    p21 = np.zeros_like(p11)
    p22 = np.ones_like(p11)

    def apply(a11, a12, a21, a22):
        nonlocal p11, p12, p21, p22
        p11, p12, p21, p22 = (
            a11 * p11 + a12 * p21,
            a11 * p12 + a12 * p22,
            a21 * p11 + a22 * p21,
            a21 * p12 + a22 * p22,
        )

    ea = grid.axial_stiffness_n
    for i in range(grid.n_elements):
        m, length = grid.mass_per_length_kg_m[i], grid.length_m[i]
        if grid.axial_spring_n_per_m[i] > 0:
            half = 0.5 * length * (1j * w * c - w**2 * m)
            one = np.ones_like(p11)
            apply(one, 0 * one, half, one)
            apply(one, one / grid.axial_spring_n_per_m[i], 0 * one, one)
            apply(one, 0 * one, half, one)
        else:
            gamma = np.sqrt((1j * w * c - w**2 * m) / ea[i])
            gamma = np.where(gamma.real < 0, -gamma, gamma)
            zc = ea[i] * gamma
            ch, sh = np.cosh(gamma * length), np.sinh(gamma * length)
            apply(ch, sh / zc, zc * sh, ch)
    k0 = top.spring - top.mass * w**2 + 1j * w * top.damping
    return (p21 + p22 * k0) / (p11 + p12 * k0)


def test_vibounce_stiffness_agrees_with_raw_transfer_matrix_product(vibounce_grid, vibounce_case):
    # Source: an independent straightforward implementation (raw product of eq. 4.1/4.4
    # matrices, fine at these low frequencies where |γL| stays small) for the whole
    # Table 4.1 string. Tolerance 1e-8 relative: the products of ~280 well-conditioned
    # matrices lose a few digits (condition ~1e4 near sharp resonances).
    case = vibounce_case
    grid = vibounce_grid
    top = rig_from_case(case)
    f = np.linspace(1.0, 12.5, 97)
    for c in (0.0, 50.0):
        ours = bit_dynamic_stiffness(
            line_parameters(grid, "axial"), f, top=top, damping_per_length=c
        )
        ref = raw_product_bit_stiffness(grid, top, f, c)
        np.testing.assert_allclose(ours, ref, rtol=1e-8)


def test_vibounce_default_diagram_shape_and_json(vibounce_case):
    # Source: the embedded case (Tables 4.1–4.2, three damping levels, tricone lobes: 3).
    case = vibounce_case
    result = bounce(case)
    assert result.rpm.size >= 100
    assert result.rpm[0] == 20.0 and result.rpm[-1] == 250.0  # documented default range
    assert result.phase_deg.shape[0] >= 3
    assert result.lobes == 3
    data = result.to_json()
    json.dumps(data)
    assert set(data) >= {
        "rpm",
        "frequency_hz",
        "phase_deg",
        "unsafe_rpm",
        "threshold_deg",
        "unsafe_rpm_by_curve",
    }
    assert data["threshold_deg"] == 90.0
    assert len(data["phase_deg"]) == result.phase_deg.shape[0]
    for row in data["phase_deg"].values():
        assert len(row) == len(data["rpm"])
    # Passive string: phases in [0, 180].
    assert np.all((result.phase_deg >= -1e-9) & (result.phase_deg <= 180 + 1e-9))


def test_unsafe_windows_lie_where_phase_exceeds_threshold(vibounce_case):
    # Source: the definition of the windows (phase > threshold), checked against fresh
    # engine evaluations at window and gap midpoints (not the sampled curve itself).
    case = vibounce_case
    result = bounce(case, levels=LEVELS)
    thr = result.threshold_deg
    assert len(result.unsafe_rpm) >= 2
    for level, windows in zip(LEVELS, result.unsafe_rpm_by_curve, strict=True):
        mids = np.array([0.5 * (lo + hi) for lo, hi in windows])
        _, phase = bit_phase(case, mids, level=level)
        assert np.all(phase > thr)
    # union: every midpoint is above threshold on at least one curve
    mids = np.array([0.5 * (lo + hi) for lo, hi in result.unsafe_rpm])
    on_any = np.zeros(mids.size, dtype=bool)
    for level in LEVELS:
        on_any |= bit_phase(case, mids, level=level)[1] > thr
    assert np.all(on_any)
    # gaps between union windows: every curve below threshold
    gaps = [
        0.5 * (a[1] + b[0])
        for a, b in zip(result.unsafe_rpm[:-1], result.unsafe_rpm[1:], strict=True)
    ]
    assert gaps
    for level in LEVELS:
        assert np.all(bit_phase(case, np.array(gaps), level=level)[1] <= thr)
    # the union covers each curve's windows
    for windows in result.unsafe_rpm_by_curve:
        for lo, hi in windows:
            assert any(a - 1e-9 <= lo and hi <= b + 1e-9 for a, b in result.unsafe_rpm)


def test_more_damping_lowers_phase_peaks(vibounce_case):
    # Source: damping broadens and lowers resonances; at every phase peak of the lightest
    # curve the local maximum (±3 RPM) decreases strictly with the damping level (measured
    # for all 13 peaks of 20–250 RPM).
    case = vibounce_case
    levels = [12.5, 25.0, 50.0, 100.0, 200.0]
    result = bounce(case, levels=levels)
    x, light = result.rpm, result.phase_deg[0]
    peaks = np.flatnonzero((light[1:-1] > light[:-2]) & (light[1:-1] >= light[2:])) + 1
    assert peaks.size >= 8
    for i in peaks:
        local = result.phase_deg[:, np.abs(x - x[i]) <= 3.0].max(axis=1)
        assert np.all(np.diff(local) < 0), (x[i], local)
    # and the bounce-prone fraction of 85–180 RPM shrinks with damping
    band = (x > 95) & (x < 180)
    fractions = (result.phase_deg[:, band] > 90).mean(axis=1)
    assert np.all(np.diff(fractions) <= 0) and fractions[0] > fractions[-1]


def test_collar_below_shock_sub_variant_fig_4_8(vibounce_case):
    # Source: Fig. 4.8 construction — collar moved from above the shock sub to below it,
    # total length unchanged; the curve set must change with the length, and the variant
    # with the case's own 90 ft reproduces the plain diagram (same string up to rounding of
    # the moved length, tolerance 1e-6 deg).
    case = vibounce_case
    lengths = [9.144, 27.432, 54.864]  # 30, 90, 180 ft
    for length in lengths:
        variant = case_with_collar_below_shock_sub(case, length)
        assert variant.string_length_m == pytest.approx(case.string_length_m, rel=1e-12)
        sub = [c.kind for c in variant.string].index("shock_sub")
        assert variant.string[sub + 1].length == pytest.approx(length)
    result = bounce(case, shock_sub_collar_lengths_m=lengths)
    assert result.phase_deg.shape == (3, 500)
    assert result.collar_below_shock_sub_m.tolist() == lengths
    for i in range(3):
        for j in range(i + 1, 3):
            assert np.max(np.abs(result.phase_deg[i] - result.phase_deg[j])) > 20.0
    plain = bounce(case, levels=[case.damping.constant])
    np.testing.assert_allclose(result.phase_deg[1], plain.phase_deg[0], atol=1e-6)
    json.dumps(result.to_json())
    assert set(result.to_json()["collar_below_shock_sub_m"]) == set(result.labels)
    # shock sub directly on the bit (0 m) removes the lower collar
    bare = case_with_collar_below_shock_sub(case, 0.0)
    assert [c.kind for c in bare.string][-2:] == ["shock_sub", "bit"]
    assert bare.string_length_m == pytest.approx(case.string_length_m, rel=1e-12)


def test_interval_helpers():
    # Source: construction — a linear ramp crosses the threshold at a known RPM.
    rpm = np.linspace(0.0, 10.0, 11)
    phase = np.array([100, 80, 60, 80, 100, 120, 100, 80, 70, 95, 100.0])
    windows = unsafe_intervals(rpm, phase, 90.0)
    np.testing.assert_allclose(windows, [[0.0, 0.5], [3.5, 6.5], [8.8, 10.0]], rtol=1e-12)
    assert unsafe_intervals(rpm, np.zeros(11), 90.0) == []
    assert union_of_intervals([[5, 7], [1, 2], [1.5, 3], [6, 8]]) == [[1, 3], [5, 8]]
    # phase convention: mass-like with a rounding-level negative Im reads 180, not -180
    assert phase_deg(np.array([-1 - 1e-30j, 1 + 0j, 1j]))[0] == pytest.approx(180.0)
    assert phase_deg(np.array([1j]))[0] == pytest.approx(90.0)


def test_plot_returns_figure(vibounce_case):
    case = vibounce_case
    result = bounce(case, levels=LEVELS, n_rpm=50)
    fig = result.plot()
    assert len(fig.axes[0].lines) == 4  # three curves + threshold
    fig2 = result.plot(units="oilfield")
    assert "lbf" in fig2.axes[0].get_legend().get_texts()[0].get_text()
    with pytest.raises(InputError):
        result.plot(units="furlongs")


def test_legend_gives_the_total_damping(vibounce_case):
    # Source: bounce() adds the case's mud (and Coulomb) damping to every constant level
    # (docstring of bounce); the legend, the summary and the JSON say so. Mud damping is
    # switched on here with a viscosity (Lee 1991 needs one); vibounce is vertical, so the
    # Coulomb equivalent (normal force 0) adds nothing and is not named.
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    plain = bounce(vibounce_case, levels=[25.0, 100.0], n_rpm=20)
    assert plain.added_damping == ()
    assert plain.to_json()["added_damping"] == []
    texts = [t.get_text() for t in plain.plot(units="si").axes[0].get_legend().get_texts()]
    assert texts[:2] == ["C = 25 N·s/m²", "C = 100 N·s/m²"]

    mud = vibounce_case.replace(
        damping={"mud": True, "coulomb": True}, fluid={"viscosity": "20 cP"}
    )
    result = bounce(mud, levels=[25.0, 100.0], n_rpm=20)
    assert result.added_damping == ("mud",)
    data = result.to_json()
    assert data["added_damping"] == ["mud"]
    assert list(data["phase_deg"]) == ["C = 25 N·s/m²", "C = 100 N·s/m²"]  # keys as they were
    assert data["damping_per_length_n_s_per_m2"]["C = 25 N·s/m²"] == 25.0  # the level alone
    texts = [t.get_text() for t in result.plot(units="si").axes[0].get_legend().get_texts()]
    assert texts[:2] == ["C = 25 N·s/m² + mud", "C = 100 N·s/m² + mud"]
    assert result.total_damping_labels() == texts[:2]
    assert "curves C = 25 N·s/m², C = 100 N·s/m² (each level + mud);" in result.summary()
    # more mud damping than none: the phase differs (the mud is really in the curves)
    assert not np.allclose(result.phase_deg, plain.phase_deg)

    collars = bounce(mud, levels=[50.0], n_rpm=20, shock_sub_collar_lengths_m=[9.144, 27.432])
    legend = collars.plot(units="oilfield").axes[0].get_legend()
    assert legend.get_title().get_text().startswith("damping C = ")
    assert legend.get_title().get_text().endswith(" lbf·s/ft² + mud")
    assert "(damping C = 50 N·s/m² + mud)" in collars.summary()
    plt.close("all")


def test_title_names_the_lobes_and_the_rock_spring(vibounce_case):
    result = bounce(vibounce_case, n_rpm=10)
    title = result.plot(units="oilfield").axes[0].get_title()
    assert title.startswith("Bit bounce phase diagram — vibounce, bit at 8487.2 ft\n3 lobes")
    assert "bit–rock spring 2.85e+06 lbf/in in series" in title
    no_spring = bounce(vibounce_case, n_rpm=10, rock_spring=False)
    assert "spring" not in no_spring.plot().axes[0].get_title()


@pytest.mark.parametrize(
    "kwargs, where",
    [
        ({"rpm_min": 100.0, "rpm_max": 100.0}, "rpm_min"),
        ({"rpm_min": 200.0, "rpm_max": 100.0}, "rpm_min"),
        ({"n_rpm": 1}, "n_rpm"),
        ({"levels": [10.0, -1.0]}, "levels"),
        ({"levels": []}, "levels"),
        ({"threshold_deg": 200.0}, "threshold_deg"),
        ({"shock_sub_collar_lengths_m": [130.0]}, "shock_sub_collar_lengths_m"),
        ({"shock_sub_collar_lengths_m": [-1.0]}, "shock_sub_collar_lengths_m"),
    ],
)
def test_bad_options_raise_input_error(kwargs, where, vibounce_case):
    case = vibounce_case
    with pytest.raises(InputError) as err:
        bounce(case, **kwargs)
    assert err.value.where == where


def test_case_errors(uniform_case):
    # no rig: the rig top boundary is needed
    with pytest.raises(InputError) as err:
        bounce(uniform_case(rig=False), n_rpm=10)
    assert err.value.where == "rig"
    # bit without lobes
    with pytest.raises(InputError) as err:
        bounce(uniform_case(lobes=None), n_rpm=10)
    assert "lobes" in err.value.where and "lobes" in err.value.message
    # no shock sub for the collar comparison
    with pytest.raises(InputError):
        bounce(uniform_case(), shock_sub_collar_lengths_m=[10.0])
