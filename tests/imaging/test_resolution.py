"""Wave speeds, resolvable features and reflectivity (Shor 2016 §6.3).

Independent sources: the numbers printed in §6.3.2 and §6.3.2.1 of the dissertation, the
dispersion relation ω = β² √(EI/ρA) differentiated numerically, energy conservation at an
impedance step.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from drillwave.errors import InputError
from drillwave.imaging import resolution as res


def test_steel_wave_speeds_are_those_of_section_6_3_2():
    # G = 80 GPa, E = 210 GPa, rho = 7800 kg/m3 give §6.3.2's 3202.6 m/s and 5188.7 m/s
    assert res.torsional_wave_speed_m_s(80e9, 7800) == pytest.approx(3202.6, abs=0.05)
    assert res.axial_wave_speed_m_s(210e9, 7800) == pytest.approx(5188.7, abs=0.05)


@pytest.mark.parametrize(
    ("speed", "fs", "printed", "decimals"),
    [
        (2436.2, 50_000.0, 0.097, 3),  # flexural waves in the 7.2 m beam
        (5188.7, 50_000.0, 0.208, 3),  # axial waves in the beam
        (3202.6, 100.0, 64.05, 2),  # torsional waves at the rig
        (3202.6, 125.0, 51.24, 2),  # torsional waves on the laboratory string
    ],
)
def test_resolvable_feature_sizes_of_section_6_3_2(speed, fs, printed, decimals):
    # eq. 6.8 rounded as the dissertation prints it
    assert round(res.resolvable_feature_m(speed, fs), decimals) == pytest.approx(printed)


def test_resolution_table_lists_the_four_set_ups():
    rows = res.resolution_table()
    assert [round(r["feature_m"], 3) for r in rows] == [0.097, 0.208, 64.052, 51.242]


def test_bandwidth_limit_and_the_resolution_limit():
    # §6.5.2: an 8.5 Hz low pass limits the laboratory image to 376 m of two-way distance
    band = res.bandwidth_resolution_m(3202.6, 8.5)
    assert 2 * band == pytest.approx(376.8, abs=0.05)
    assert res.resolution_limit_m(3202.6, 125.0, 8.5) == pytest.approx(band)
    # a broadband input: the sampling rules (20 kHz of bandwidth at 50 kHz sampling)
    assert res.resolution_limit_m(5188.7, 50e3, 20e3) == pytest.approx(2 * 5188.7 / 50e3)
    np.testing.assert_allclose(
        res.resolution_limit_m(3202.6, 125.0, np.array([1.0, 8.5, 60.0])),
        [1601.3, 188.388, 51.2416],
        rtol=1e-4,
    )


def test_flexural_group_speed_is_the_derivative_of_the_dispersion_relation():
    e, rho, width, thick = 210e9, 7800.0, 0.0508, 0.0254
    area, second = width * thick, width * thick**3 / 12
    f = np.array([100.0, 1e3, 1e4])
    vp = res.flexural_phase_speed_m_s(f, e, rho, area, second)
    vg = res.flexural_group_speed_m_s(f, e, rho, area, second)
    beta = res.flexural_wavenumber_rad_m(f, e, rho, area, second)
    np.testing.assert_allclose(vp, 2 * np.pi * f / beta, rtol=1e-12)  # v_p = ω/β
    # numerical dω/dβ of ω = β² √(EI/ρA) (eq. 6.3), central difference: error ~ (h/β)²
    a = math.sqrt(e * second / (rho * area))
    h = 1e-4 * beta
    np.testing.assert_allclose(vg, (a * (beta + h) ** 2 - a * (beta - h) ** 2) / (2 * h), rtol=1e-9)
    np.testing.assert_allclose(vg, 2 * vp, rtol=1e-12)
    # the 1 in bar's phase speed at the 25 kHz Nyquist frequency is §6.3.2's bound of
    # 2436.2 m/s within 0.4 % (the dissertation gives no section)
    nyquist = res.flexural_phase_speed_m_s(25e3, e, rho, area, second)
    assert nyquist == pytest.approx(2436.2, rel=4e-3)


def test_reflection_coefficient_of_a_contrast_of_two_is_one_third():
    assert res.reflection_coefficient(2.0) == pytest.approx(1 / 3)  # §6.3.2.1
    assert res.reflection_coefficient(0.5) == pytest.approx(-1 / 3)
    assert res.reflection_coefficient(2.0, quantity="speed") == pytest.approx(-1 / 3)
    assert res.reflection_coefficient(0.0) == -1.0  # free end: torque vanishes
    assert res.reflection_coefficient(math.inf) == 1.0  # clamped end: speed vanishes
    assert res.reflection_coefficient(1.0) == 0.0


def test_transmission_conserves_energy_and_the_inverse_recovers_the_contrast():
    a = np.array([0.1, 0.5, 1.0, 2.0, 7.0])
    gamma = res.reflection_coefficient(a)
    t_torque = res.transmission_coefficient(a)
    t_speed = res.transmission_coefficient(a, quantity="speed")
    np.testing.assert_allclose(t_torque, 1 + gamma, rtol=1e-12)
    np.testing.assert_allclose(t_speed, 1 - gamma, rtol=1e-12)
    # power: reflected Γ² plus transmitted τ_T τ_ω = 1
    np.testing.assert_allclose(gamma**2 + t_torque * t_speed, 1.0, rtol=1e-12)
    np.testing.assert_allclose(res.impedance_ratio_from_reflection(gamma), a, rtol=1e-12)
    np.testing.assert_allclose(
        res.impedance_ratio_from_reflection(-gamma, quantity="speed"), a, rtol=1e-12
    )


@pytest.mark.parametrize(
    ("call", "parameter"),
    [
        (lambda: res.torsional_wave_speed_m_s(-1, 7800), "shear_modulus_pa"),
        (lambda: res.axial_wave_speed_m_s(210e9, 0), "density_kg_m3"),
        (lambda: res.flexural_phase_speed_m_s(-5, 210e9, 7800, 1e-3, 1e-8), "frequency_hz"),
        (lambda: res.flexural_group_speed_m_s(5, 210e9, 7800, 0, 1e-8), "area_m2"),
        (lambda: res.flexural_wavenumber_rad_m(5, 210e9, 7800, 1e-3, "x"), "second_moment_m4"),
        (lambda: res.resolvable_feature_m(3202.6, 0), "fs_hz"),
        (lambda: res.resolvable_feature_m(float("nan"), 100), "wave_speed_m_s"),
        (lambda: res.bandwidth_resolution_m(3202.6, -8.5), "bandwidth_hz"),
        (lambda: res.resolution_limit_m(3202.6, 100, 0), "bandwidth_hz"),
        (lambda: res.reflection_coefficient(-2), "impedance_ratio"),
        (lambda: res.reflection_coefficient(2, quantity="power"), "quantity"),
        (lambda: res.transmission_coefficient(math.inf), "impedance_ratio"),
        (lambda: res.impedance_ratio_from_reflection(1.0), "reflection"),
    ],
)
def test_bad_input_names_the_parameter(call, parameter):
    with pytest.raises(InputError) as err:
        call()
    assert err.value.parameter == parameter


def test_reflectivity_figure_draws_eq_6_9_and_marks_a_contrast_of_two():
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from drillwave.plot.resolution import plot_reflectivity

    fig = plot_reflectivity()
    assert isinstance(fig, matplotlib.figure.Figure)
    line = fig.axes[0].lines[0]
    a, gamma = line.get_xdata(), line.get_ydata()
    np.testing.assert_allclose(gamma, (a - 1) / (a + 1), rtol=1e-12)
    dashed = sorted(
        float(ln.get_xdata()[0]) for ln in fig.axes[0].lines if ln.get_linestyle() == "--"
    )
    assert dashed[-2:] == [0.5, 2.0]  # the vertical markers come after the horizontal ones
    plt.close(fig)
    with pytest.raises(InputError) as err:
        plot_reflectivity(contrast_range=(2.0, 10.0))
    assert err.value.parameter == "contrast_range"


def test_resolution_figure_draws_the_limit_in_the_units_asked():
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from drillwave.plot.resolution import plot_resolution

    fig = plot_resolution(units="oilfield")
    assert isinstance(fig, matplotlib.figure.Figure)
    lines = fig.axes[0].lines
    band, limit_ft = lines[2].get_xdata(), lines[2].get_ydata()  # 125 Hz curve
    expected = np.maximum(2 * 3202.6 / 125.0, 3202.6 / (2 * band)) / 0.3048  # 1 ft = 0.3048 m
    np.testing.assert_allclose(limit_ft, expected, rtol=1e-12)
    assert "[ft]" in fig.axes[0].get_ylabel()
    plt.close(fig)
    with pytest.raises(InputError) as err:
        plot_resolution(fs_hz=0.0)
    assert err.value.parameter == "fs_hz"
    with pytest.raises(InputError) as err:
        plot_resolution(mark_bandwidth_hz=100.0)
    assert err.value.parameter == "mark_bandwidth_hz"
