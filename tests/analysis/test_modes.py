"""Tests of modes (drillwave.analysis.modes), Shor (2016) §4.6.1."""

from __future__ import annotations

import functools
import json

import matplotlib
import numpy as np
import pytest

matplotlib.use("Agg")

from drillwave.analysis.modes import modes  # noqa: E402
from drillwave.case import case_from_mapping  # noqa: E402
from drillwave.errors import InputError  # noqa: E402

L_ROD = 1000.0
OD, ID = 0.127, 0.1086
E, G, RHO = 207e9, 79.3e9, 7850.0


@pytest.fixture(scope="module")
def uniform_case(uniform_pipe_case):
    """``uniform_case(constant=0.0, torsional_constant=0.0, rig=False, rock=None)``: a uniform
    pipe in a vertical well from a YAML-style mapping (SI units), in air: the closed forms have
    no buoyancy or mud damping."""
    return functools.partial(
        uniform_pipe_case,
        length=L_ROD,
        od=OD,
        id_=ID,
        fluid_density=0.0,
        constant=0.0,
        torsional_constant=0.0,
    )


def quarter_wave(n, speed):
    """Fixed–free rod: f_n = (2n − 1) v / 4L (Shor 2016 eq. 4.14)."""
    return (2 * np.arange(1, n + 1) - 1) * speed / (4 * L_ROD)


@pytest.mark.parametrize("kinds", [{}, {"top": "fixed", "bit": "free"}])
def test_uniform_rod_axial_quarter_wave(kinds, uniform_case):
    # Source: closed form eq. 4.14, v = sqrt(E/ρ) (mass per length from geometry × ρ). The
    # brief's tolerance is 0.5 %; the transfer matrices are exact for a uniform rod, so the
    # engine's roots agree to ~1e-15 and we hold it to 1e-9.
    result = modes(uniform_case(), count=5, **kinds)
    assert (result.top, result.bit) == ("fixed", "free")  # defaults without rig / rock spring
    expected = quarter_wave(5, np.sqrt(E / RHO))
    np.testing.assert_allclose(result.frequencies_hz, expected, rtol=5e-3)
    np.testing.assert_allclose(result.frequencies_hz, expected, rtol=1e-9)
    # mode shapes: sin(β_n x), max |u| = 1 at the free bit (largest entry +1); exact at nodes
    beta = 2 * np.pi * expected / np.sqrt(E / RHO)
    shapes = np.sin(beta[:, None] * result.md_m[None, :])
    shapes *= np.sign(shapes[:, -1])[:, None]
    np.testing.assert_allclose(result.mode_shapes, shapes, atol=1e-9)


def test_uniform_rod_torsional_quarter_wave(uniform_case):
    # Source: eq. 4.14 with the shear wave speed sqrt(G/ρ); same tolerance argument.
    result = modes(uniform_case(), motion="torsional", count=3)
    np.testing.assert_allclose(result.frequencies_hz, quarter_wave(3, np.sqrt(G / RHO)), rtol=1e-9)


def test_light_damping_peaks_close_to_undamped(uniform_case):
    # Source: modal superposition. For uniform viscous damping c the modes decouple with
    # damping ratio ζ_n = c / (2 ρA ω_n) (here ζ_1 = 1.2 %, ζ_5 = 0.13 %); the mobility
    # peak of one mode is exactly at ω_n and the other modes' background shifts it by
    # O(ζ²) ≈ 1.4e-4 at most, so 1e-3 relative is safe yet far tighter than ζ_1.
    area = np.pi / 4 * (OD**2 - ID**2)
    c = 5.0
    result = modes(uniform_case(constant=c), count=5)
    zeta = c / (2 * RHO * area * 2 * np.pi * result.frequencies_hz)
    assert 0.005 < zeta[0] < 0.02
    peaks = result.damped_peak_frequencies_hz
    assert peaks.size >= 5
    nearest = np.array([peaks[np.argmin(np.abs(peaks - f))] for f in result.frequencies_hz])
    np.testing.assert_allclose(nearest, result.frequencies_hz, rtol=1e-3)
    assert result.driving_node == result.md_m.size - 1  # driven at the free bit


def test_heavier_damping_still_finds_peaks_near_modes(uniform_case):
    # Source: same modal argument; ζ_1 ≈ 6 % shifts the velocity peak by O(ζ²) ≲ 0.4 %
    # through the neighbours' background: 1 % tolerance.
    result = modes(uniform_case(constant=25.0), count=3)
    peaks = result.damped_peak_frequencies_hz
    nearest = np.array([peaks[np.argmin(np.abs(peaks - f))] for f in result.frequencies_hz])
    np.testing.assert_allclose(nearest, result.frequencies_hz, rtol=1e-2)


def test_damped_peaks_pair_with_their_modes(uniform_case):
    # Source: the same modal argument as test_light_damping_peaks_close_to_undamped: with
    # ζ ≤ 1.2 % every mode of the fixed–free rod shows a peak at the free bit within 1e-3 of
    # its natural frequency, so the pairing gives each mode its own peak. Undamped, the peaks
    # are the natural frequencies to the scan's resolution (module docstring: 1e-6).
    result = modes(uniform_case(constant=5.0), count=5)
    paired = result.damped_peak_of_modes()
    np.testing.assert_allclose(paired, result.frequencies_hz, rtol=1e-3)
    assert set(paired) <= set(result.damped_peak_frequencies_hz)
    assert result.damping_sources == ("constant",)
    data = result.to_json()
    assert data["damped_peak_by_mode_hz"] == pytest.approx(paired.tolist())
    assert data["damping_sources"] == ["constant"]
    assert result.driving_point == "the bit"
    bare = modes(uniform_case(), count=3)
    assert bare.damping_sources == ()
    np.testing.assert_allclose(bare.damped_peak_of_modes(), bare.frequencies_hz, rtol=1e-6)


def test_a_mode_without_a_peak_is_left_unpaired():
    # Source: the pairing rule (nearest within half the spacing to the neighbours) on made-up
    # numbers: a peak far from every mode is nobody's; a mode with none gets NaN.
    from drillwave.analysis.modes import ModesResult

    r = ModesResult(
        frequencies_hz=np.array([1.0, 2.0, 3.0]),
        mode_shapes=np.zeros((3, 2)),
        md_m=np.array([0.0, 10.0]),
        motion="axial",
        top="fixed",
        bit="free",
        damped_peak_frequencies_hz=np.array([1.98, 2.96, 9.0]),
        driving_node=1,
        bit_depth_m=10.0,
    )
    paired = r.damped_peak_of_modes()
    assert np.isnan(paired[0]) and paired[1] == 1.98 and paired[2] == 2.96
    assert r.to_json()["damped_peak_by_mode_hz"] == [None, 1.98, 2.96]
    assert r.to_json()["damping_sources"] is None  # not recorded


def test_vibounce_modes_json_and_plot(vibounce_case):
    # Source: the embedded case; the defaults follow drillwave.attachments.default_kind (rig
    # on top, rock spring at the bit), frequencies ascending, one shape per frequency along MD.
    case = vibounce_case
    result = modes(case, count=4)
    assert (result.top, result.bit) == ("rig", "rock")
    data = result.to_json()
    json.dumps(data)
    assert set(data) >= {"frequencies_hz", "motion", "top", "bit", "mode_shapes", "md_m"}
    f = np.asarray(data["frequencies_hz"])
    assert f.size == 4 and np.all(np.diff(f) > 0) and f[0] > 0
    assert np.asarray(data["mode_shapes"]).shape == (4, len(data["md_m"]))
    assert data["md_m"][-1] == pytest.approx(case.bit_depth_m)
    fig = result.plot(units="oilfield")
    assert len(fig.axes[0].lines) >= 4
    # the bit fixed: driven at the top (rig), peaks still near the undamped modes
    fixed = modes(case, bit="fixed", count=3)
    assert fixed.driving_node == 0
    assert fixed.damped_peak_frequencies_hz.size >= 3


@pytest.mark.parametrize(
    "kwargs, where",
    [
        ({"motion": "lateral"}, "motion"),
        ({"count": 0}, "count"),
        ({"top": "rig"}, "rig"),  # no rig section
        ({"top": "sideways"}, "top"),
        ({"bit": "rock"}, "string[1].axial_stiffness"),  # bit without a rock spring
        ({"bit": "sideways"}, "bit"),
    ],
)
def test_bad_input(kwargs, where, uniform_case):
    with pytest.raises(InputError) as err:
        modes(uniform_case(), **kwargs)
    assert err.value.where == where


def test_rig_is_axial_only(uniform_case):
    with pytest.raises(InputError) as err:
        modes(uniform_case(rig=True), motion="torsional", top="rig")
    assert err.value.parameter == "top"


def test_concentrated_mass_from_the_case_is_a_tip_mass():
    # Source: the fixed-free rod with a tip mass M (Rao, Mechanical Vibrations, §8.4):
    # ζ tan ζ = m_rod / M with ζ = ωL/c, axial with the mass and torsional with the inertia.
    # The mass enters through the case (lumped_mass / lumped_inertia at the pipe's lower end,
    # the bit node), the grid's lumped items and the engine's node masses. Tolerance 1e-6
    # relative: root finding to ~1e-9 and the exact element chain (no discretisation error).
    from scipy.optimize import brentq

    length, od, id_, rho = 1000.0, 0.127, 0.1086, 7850.0
    tip_mass, tip_inertia = 5000.0, 20.0
    case = case_from_mapping(
        {
            "units": "si",
            "well": {"plan": {"type": "vertical", "total_depth": length}, "hole_diameter": 0.2159},
            "string": [
                {
                    "kind": "drill_pipe",
                    "length": length,
                    "od": od,
                    "id": id_,
                    "lumped_mass": tip_mass,
                    "lumped_inertia": tip_inertia,
                }
            ],
            "fluid": {"density": 0.0},
        }
    )
    area = np.pi / 4 * (od**2 - id_**2)
    polar = np.pi / 32 * (od**4 - id_**4)
    for motion, modulus, ratio in (
        ("axial", 207e9, rho * area * length / tip_mass),
        ("torsional", 79.3e9, rho * polar * length / tip_inertia),
    ):
        c = np.sqrt(modulus / rho)
        roots = []
        for k in range(3):
            lo, hi = k * np.pi + 1e-9, k * np.pi + np.pi / 2 - 1e-9
            roots.append(brentq(lambda z, r=ratio: z * np.tan(z) - r, lo, hi, xtol=1e-14))
        expected = np.array(roots) * c / (2 * np.pi * length)
        result = modes(case, motion=motion, top="fixed", bit="free", count=3)
        got = np.asarray(result.to_json()["frequencies_hz"])
        np.testing.assert_allclose(got, expected, rtol=1e-6)


def test_a_string_of_several_loss_factors_states_their_range():
    """stickslip's components have η = 0.01, 0.02 and 0.1 (Shor 2016 Table 5.1): the damping
    line gives the range, not the largest alone."""
    import drillwave as dw

    text = dw.modes("stickslip", motion="torsional", count=2).summary()
    assert "loss factor 0.01-0.1" in text
