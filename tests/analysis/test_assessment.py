"""Controller × well assessment (Shor 2016 §5.7.3): the modes along depth against the closed
form of a uniform rod fixed at the top with an inertia at its free end, the retuning rule
(zero at the first mode, §5.6.2), the reflectivity at the modes against eq. 5.28–5.29 written
out for an ideal top drive, §5.7.3.1's account of a tuned PI on the stickslip string (first
mode absorbed, second left), the result protocol and input errors."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from scipy.optimize import brentq

import drillwave as dw
from drillwave.case import load_case
from drillwave.errors import InputError
from tests.conftest import PIPE_ID, PIPE_OD, STEEL_G, STEEL_RHO

BHA_INERTIA = 150.0  # kg·m²
TOP_DRIVE = {"inertia": 1000.0}  # no filters, delays or VFD: eq. 5.28 with B = I s, A = D = 1


@pytest.fixture(scope="module")
def rod(uniform_pipe_case):
    """A 3000 m uniform 5 in pipe in a vertical hole (steel, no mud), a 150 kg·m² BHA inertia
    at the bit (bit_rock.bha_inertia), an ideal top drive of 1000 kg·m² and a PI."""
    return uniform_pipe_case(
        length=3000.0,
        extra={
            "bit_rock": {
                "kind": "stribeck",
                "a": 100,
                "b": 30,
                "c": 4000,
                "cutoff_speed": 0.1,
                "bha_inertia": BHA_INERTIA,
            },
            "top_drive": TOP_DRIVE,
            "controllers": {
                "pi": {"kind": "pi", "kp": 2000.0, "ki": 500.0},
                "second": {"kind": "pi2", "cf": 100, "a1": 4, "a2": 0.1, "b1": 3, "b2": 1},
            },
        },
    )


def _rod_modes(length, count):
    """Roots of cot(kL) = (J_b/(ρ J_p)) k: θ = sin(kx) fixed at x = 0, and at the free end
    G J_p θ'(L) = J_b ω² θ(L) (the inertia's reaction), ω = c k, c = √(G/ρ) [Hz]."""
    jp = math.pi / 32 * (PIPE_OD**4 - PIPE_ID**4)
    ratio = BHA_INERTIA / (STEEL_RHO * jp)
    c = math.sqrt(STEEL_G / STEEL_RHO)
    roots = []
    for n in range(count):
        lo, hi = (n * math.pi + 1e-9) / length, ((n + 1) * math.pi - 1e-9) / length
        k = brentq(lambda k: math.cos(k * length) - ratio * k * math.sin(k * length), lo, hi)
        roots.append(c * k / (2 * math.pi))
    return np.array(roots)


def test_modes_are_those_of_a_rod_with_an_inertia_at_the_bit(rod):
    """The modes at each depth (top fixed, bit free with the case's BHA inertia as a lumped
    inertia) are the roots of cot(kL) = (J_b/(ρ J_p)) k for the pipe lengthened to the depth;
    the transfer matrices of a uniform rod are exact, the roots found to 1e-6 relative."""
    depths = [1500.0, 2200.0, 3000.0]
    out = dw.controller_assessment(rod, "pi", bit_depths_m=depths, count=3)
    assert out.bha_inertia_kg_m2 == BHA_INERTIA
    for d, depth in enumerate(depths):
        np.testing.assert_allclose(out.mode_frequency_hz[d], _rod_modes(depth, 3), rtol=1e-6)
    fixed = dw.controller_assessment(rod, "pi", bit_depths_m=[3000.0], count=2, bit="fixed")
    c = math.sqrt(STEEL_G / STEEL_RHO)
    np.testing.assert_allclose(fixed.mode_frequency_hz[0], [c / 6000.0, c / 3000.0], rtol=1e-6)
    assert fixed.bha_inertia_kg_m2 == 0.0


def test_reflectivity_at_the_modes_and_the_retuned_pi_are_eq_5_28(rod):
    """On an ideal top drive (no filters or delays) eq. 5.28 is Z_td = −1/(I s + kp + ki/s) and
    eq. 5.29 R = |(Z + z0)/(Z − z0)|², written out here at each mode: the PI assessed, and the
    PI retuned at each depth with the same kp and ki = kp · 2π f_1 (its zero at the first
    mode, §5.6.2). Round-off: 1e-12."""
    out = dw.controller_assessment(rod, "pi", bit_depths_m=[1500.0, 3000.0], count=3)
    z0 = out.pipe_mobility_rad_per_nm_s
    jp = math.pi / 32 * (PIPE_OD**4 - PIPE_ID**4)
    assert z0 == pytest.approx(1 / (jp * math.sqrt(STEEL_RHO * STEEL_G)), rel=1e-12)

    def r(kp, ki, f):
        s = 2j * np.pi * f
        z = -1.0 / (TOP_DRIVE["inertia"] * s + kp + ki / s)
        return np.abs((z + z0) / (z - z0)) ** 2

    np.testing.assert_allclose(
        out.reflectivity, r(2000.0, 500.0, out.mode_frequency_hz), rtol=1e-12
    )
    assert out.retuned_kp == 2000.0
    np.testing.assert_allclose(out.retuned_ki, 2000.0 * 2 * np.pi * out.mode_frequency_hz[:, 0])
    for d in range(2):
        expected = r(2000.0, out.retuned_ki[d], out.mode_frequency_hz[d])
        np.testing.assert_allclose(out.retuned_reflectivity[d], expected, rtol=1e-12)
    other = dw.controller_assessment(rod, "second", bit_depths_m=[3000.0], count=1)
    assert other.retuned_kp == pytest.approx(4.0 / z0, rel=1e-12)  # the tuning rule's 4 Z


def test_a_retuned_pi_absorbs_the_first_mode_and_leaves_the_second(stickslip_case):
    """Shor (2016) §5.7.3.1: a PI tuned to the first structural mode absorbs it, "but since the
    second mode lies outside the tuned band, higher order modes continue undamped". On the
    stickslip string (Table 5.2's top drive, kp = 850, retuned at every depth from 1500 to
    5000 ft): R at the first mode 0.60–0.95, at the second above 0.99 — it absorbs at least
    five times less of the second mode; the stiff PI reflects every mode (R > 0.97)."""
    out = dw.controller_assessment(stickslip_case, "tuned", count=2)
    first = 1.0 - out.retuned_reflectivity[:, 0]
    second = 1.0 - out.retuned_reflectivity[:, 1]
    assert np.all((first > 0.05) & (first < 0.41))
    assert np.all(second < 0.01)
    assert np.all(second < first / 5)
    assert np.all(np.diff(out.mode_frequency_hz[:, 0]) < 0)  # the first mode falls with depth
    stiff = dw.controller_assessment(stickslip_case, "stiff", count=3)
    assert stiff.reflectivity.min() > 0.97


def test_result_protocol(rod):
    """to_json is plain JSON (one row per depth); to_dataframe has a row per depth × mode
    with the same numbers; summary has a line per depth; plot has the two panels."""
    out = dw.controller_assessment(rod, "pi", bit_depths_m=[1500.0, 3000.0], count=2)
    data = out.to_json()
    assert json.loads(json.dumps(data, allow_nan=False)) == data
    assert data["retuned_pi"]["tuning_frequency_hz"] == [
        row[0] for row in data["mode_frequency_hz"]
    ]
    frame = out.to_dataframe()
    assert len(frame) == 4
    rows = frame[frame["mode"] == 2]
    np.testing.assert_allclose(rows["reflectivity"], [row[1] for row in data["reflectivity"]])
    text = out.summary()
    assert "1500 m" in text and "3000 m" in text and "retuned" in text
    import matplotlib

    matplotlib.use("Agg")
    assert len(out.plot().axes) == 2


def test_a_speed_controller_without_top_drive(uniform_pipe_case):
    """A case whose only controller is `speed` needs no top drive: R = 1 at every mode (a rigid
    top reflects everything) and no retuned PI (there is no top drive to tune)."""
    case = uniform_pipe_case(length=2000.0, extra={"controllers": {"ideal": {"kind": "speed"}}})
    out = dw.controller_assessment(case, bit_depths_m=[2000.0], count=2)
    np.testing.assert_allclose(out.reflectivity, 1.0)
    assert out.retuned_reflectivity is None and out.to_json()["retuned_pi"] is None


@pytest.mark.parametrize(
    "kwargs,parameter",
    [
        ({"controller": "nope"}, "controller"),
        ({"count": 0}, "count"),
        ({"count": 50}, "count"),
        ({"bit": "rock"}, "bit"),
        ({"bit_depths_m": [99999.0]}, "bit_depths_m"),
    ],
)
def test_bad_input_names_the_parameter(kwargs, parameter):
    """Bad input raises InputError naming the argument."""
    with pytest.raises(InputError) as err:
        dw.controller_assessment(load_case("stickslip"), **kwargs)
    assert err.value.parameter == parameter
