"""The top drive's inertia alone (Shor 2016 §6.3.2.2, eq. 6.10–6.13, Fig. 6.3–6.4): the
reflection coefficient against eq. 6.12 written out, the friction of eq. 6.13 against its
closed forms (absorbed power, its half-power frequency), the cut-off of the inertia, the same
numbers from chapter 5's controller objects, defaults, the result protocol and input errors."""

from __future__ import annotations

import json

import numpy as np
import pytest

import drillwave as dw
from drillwave.analysis.top_drive_inertia import FIG_6_3_PIPE_MOBILITY, inertia_reflection
from drillwave.case import load_case
from drillwave.errors import InputError


@pytest.fixture(scope="module")
def fig_6_3():
    """Fig. 6.3–6.4's set-up: a pipe of mobility 1/500, the default inertias (300–4800 kg·m²),
    the default friction b = Z = 500 N·m·s/rad."""
    return dw.top_drive_inertia(fmin_hz=1e-3, fmax_hz=10.0, n=2001)


def test_inertia_only_is_eq_6_12(fig_6_3):
    """Γ = (z0 − 1/(jωJ))/(z0 + 1/(jωJ)) (eq. 6.12, written out here) for every inertia:
    |Γ| = 1 (a mass stores, it does not absorb: power transmissivity 0), Γ → −1 below and
    +1 above the cut-off; round-off 1e-12."""
    z0 = 1.0 / 500.0
    assert fig_6_3.pipe_mobility_rad_per_nm_s == z0
    jw = 2j * np.pi * fig_6_3.frequency_hz
    for j, inertia in enumerate(fig_6_3.inertias_kg_m2):
        expected = (z0 - 1 / (jw * inertia)) / (z0 + 1 / (jw * inertia))
        np.testing.assert_allclose(fig_6_3.reflection[0, j], expected, rtol=1e-12)
    np.testing.assert_allclose(fig_6_3.power_reflectivity[0], 1.0, atol=1e-12)
    np.testing.assert_allclose(fig_6_3.power_transmissivity[0], 0.0, atol=1e-12)
    assert np.all(fig_6_3.reflection[0, :, 0].real < -0.99)
    assert np.all(fig_6_3.reflection[0, :, -1].real > 0.99)


def test_cutoff_falls_as_the_inertia_grows(fig_6_3):
    """§6.3.2.2: "the cut-off frequency is lower the larger the inertia": at f_c =
    1/(2π J z0) Re Γ = 0 and the speed transmission |1 − Γ| = |2/(1 + jωJz0)| = √2 (closed
    forms), here read off the curves by interpolation (grid of 2001 points per 4 decades:
    1e-3 relative)."""
    f = fig_6_3.frequency_hz
    cutoffs = []
    for j, inertia in enumerate(fig_6_3.inertias_kg_m2):
        real = fig_6_3.reflection[0, j].real
        crossing = np.exp(np.interp(0.0, real, np.log(f)))
        assert crossing == pytest.approx(1 / (2 * np.pi * inertia / 500.0), rel=1e-3)
        cutoffs.append(crossing)
        speed = np.interp(np.log(crossing), np.log(f), fig_6_3.speed_transmission[0, j])
        assert speed == pytest.approx(np.sqrt(2.0), rel=1e-3)
    assert np.all(np.diff(cutoffs) < 0)
    np.testing.assert_allclose(fig_6_3.cutoff_hz, cutoffs, rtol=1e-3)


def test_friction_absorbs_as_eq_6_13_says(fig_6_3):
    """With τ_td = (jωJ + b) φ̇ (eq. 6.13) the top absorbs 1 − |Γ|² = 4 z0 b/((1 + z0 b)² +
    (z0 ωJ)²) (derived from eq. 6.12 with z_td = 1/(jωJ + b)), everything at low frequency
    when b = Z (a matched damper), half of it at (Z + b)/(2π J); round-off 1e-12, the
    half-power point read off the curve to 1e-3."""
    z0, b = 1.0 / 500.0, 500.0
    assert fig_6_3.viscous_nm_s_per_rad == b
    w = 2 * np.pi * fig_6_3.frequency_hz
    for j, inertia in enumerate(fig_6_3.inertias_kg_m2):
        absorbed = 4 * z0 * b / ((1 + z0 * b) ** 2 + (z0 * w * inertia) ** 2)
        np.testing.assert_allclose(fig_6_3.power_transmissivity[1, j], absorbed, atol=1e-12)
        half = np.exp(
            np.interp(-0.5, -fig_6_3.power_transmissivity[1, j], np.log(fig_6_3.frequency_hz))
        )
        assert half == pytest.approx((500.0 + b) / (2 * np.pi * inertia), rel=1e-3)
    np.testing.assert_allclose(fig_6_3.power_transmissivity[1, :, 0], 1.0, atol=2e-3)


def test_chapter_5_objects_give_chapter_6_numbers():
    """A zero-gain PI on the stickslip top drive (Table 5.2's filters and delays, which carry
    nothing then) is the top drive's inertia: the controllers analysis's R (eq. 5.29) equals
    |Γ|² of eq. 6.12 at J = 1200 kg·m² and the case's z0, and with a viscous friction b the
    same as eq. 6.13's; round-off 1e-12."""
    case = load_case("stickslip")
    td = case.top_drive.model_copy(
        update={"friction": case.top_drive.friction.model_copy(update={"viscous": 300.0})}
    )
    case = case.replace(top_drive=td, controllers={"none": {"kind": "pi", "kp": 0, "ki": 0}})
    analysis = dw.controllers(case, controllers="none", fmin_hz=0.01, fmax_hz=10.0, n=200)
    inertia = dw.top_drive_inertia(case, inertias_kg_m2=[1200.0], fmin_hz=0.01, fmax_hz=10, n=200)
    assert inertia.viscous_nm_s_per_rad == 300.0  # the case's friction is the default
    np.testing.assert_allclose(
        analysis.reflectivity[0], inertia.power_reflectivity[1, 0], rtol=1e-12
    )
    z0 = analysis.pipe_mobility_rad_per_nm_s
    np.testing.assert_allclose(
        inertia_reflection(analysis.frequency_hz, 1200.0, 300.0, z0), inertia.reflection[1, 0]
    )


def test_no_inertia_and_no_friction_is_a_free_top():
    """J → 0 and b = 0: z_td → ∞, Γ → −1 (a free end, eq. 6.12's limit), R = 1."""
    gamma = inertia_reflection(np.geomspace(0.01, 10, 20), 1e-12, 0.0, 1 / 500)
    np.testing.assert_allclose(gamma, -1.0, atol=1e-9)


def test_defaults_follow_the_case():
    """With a case: its top pipe's z0, its inertia × (0.25 ... 4), b = Z when its top drive has
    no friction; without one, Fig. 6.3's 1/500 and 300–4800 kg·m²."""
    case = load_case("stickslip")
    out = dw.top_drive_inertia(case, n=20)
    assert out.pipe_mobility_rad_per_nm_s == pytest.approx(1 / 219.14, rel=1e-4)
    np.testing.assert_allclose(out.inertias_kg_m2, [300, 600, 1200, 2400, 4800])
    assert out.viscous_nm_s_per_rad == pytest.approx(219.14, rel=1e-4)
    plain = dw.top_drive_inertia(n=20)
    assert plain.pipe_mobility_rad_per_nm_s == FIG_6_3_PIPE_MOBILITY
    assert plain.case_label == ""


def test_result_protocol(fig_6_3):
    """to_json is plain JSON with both sets; to_dataframe holds the same numbers; summary has
    a line per inertia with its cut-off; plot is Fig. 6.3 above Fig. 6.4 (four panels)."""
    data = fig_6_3.to_json()
    assert json.loads(json.dumps(data, allow_nan=False)) == data
    assert set(data) >= {"frequency_hz", "inertia_kg_m2", "inertia_only", "with_friction"}
    assert len(data["with_friction"]["power_reflectivity"]) == 5
    frame = fig_6_3.to_dataframe()
    rows = frame[(frame["inertia_kg_m2"] == 1200.0) & (frame["viscous_friction_nm_s_per_rad"] > 0)]
    np.testing.assert_allclose(
        rows["power_transmissivity"], data["with_friction"]["power_transmissivity"][2]
    )
    text = fig_6_3.summary()
    assert "0.0663" in text and "1200" in text
    import matplotlib

    matplotlib.use("Agg")
    assert len(fig_6_3.plot().axes) == 4


@pytest.mark.parametrize(
    "kwargs,parameter",
    [
        ({"inertias_kg_m2": [0.0, 100.0]}, "inertias_kg_m2"),
        ({"inertias_kg_m2": []}, "inertias_kg_m2"),
        ({"inertias_kg_m2": "heavy"}, "inertias_kg_m2"),
        ({"viscous_nm_s_per_rad": -1.0}, "viscous_nm_s_per_rad"),
        ({"pipe_mobility_rad_per_nm_s": 0.0}, "pipe_mobility_rad_per_nm_s"),
        ({"fmin_hz": 2.0, "fmax_hz": 1.0}, "fmax_hz"),
        ({"n": 0}, "n"),
    ],
)
def test_bad_input_names_the_parameter(kwargs, parameter):
    """Bad input raises InputError naming the argument."""
    with pytest.raises(InputError) as err:
        dw.top_drive_inertia(**kwargs)
    assert err.value.parameter == parameter
