"""Buckling critical forces (Dawson & Paslay 1984; Chen, Lin & Cheatham 1990; Lubinski 1950;
Wu & Juvkam-Wold 1993) and the flags where compression exceeds them."""

from __future__ import annotations

import math

import numpy as np
import pytest

from drillwave.mechanics.buckling import (
    buckling_check,
    critical_buckling_forces,
    element_compression,
)
from drillwave.mechanics.torque_drag import torque_drag
from drillwave.string.grid import Grid

# One pipe: 5 in × 4.276 in drill pipe body, 6.625 in tool joints in 8.5 in hole, E = 207 GPa,
# 29.02 kg/m in 1200 kg/m³ mud (steel 7850 kg/m³).
OD, ID, CONTACT, HOLE, E = 0.127, 0.10861, 0.1651, 0.2159, 207e9
I = math.pi / 64 * (OD**4 - ID**4)  # 5.93937e-6 m⁴
W = 29.02 * 9.80665 * (1 - 1200 / 7850)  # 241.085 N/m
R = (HOLE - CONTACT) / 2  # 0.0254 m


@pytest.fixture(scope="module")
def make_grid(grid_from_arrays):
    """``make_grid(node_md, inc)``: a Grid of the pipe above straight from arrays (the Grid
    builder is written elsewhere): open hole, 29.02 kg/m, dogleg = |Δ inclination|, positions
    left at 0 (buckling reads none of them)."""

    def make(node_md, inc) -> Grid:
        n = node_md.size - 1
        one = np.ones(n)
        polar = 2 * I
        return grid_from_arrays(
            node_md,
            length_m=np.diff(node_md),
            od_m=OD,
            id_m=ID,
            contact_od_m=CONTACT,
            area_m2=math.pi / 4 * (OD**2 - ID**2) * one,
            polar_moment_m4=polar,
            mass_per_length_kg_m=29.02,
            rotary_inertia_per_length_kg_m=7850 * polar * one,
            youngs_modulus_pa=E,
            inclination_rad=inc,
            tvd_m=0.0,
            dogleg_rad=np.abs(np.diff(inc)),
            cased=False,
            hole_diameter_m=HOLE,
        )

    return make


def test_moment_and_inputs_hand_values():
    # Source: hand arithmetic of the inputs used below (6 significant digits, so rtol 1e-5).
    assert I == pytest.approx(5.93937e-6, rel=1e-5)
    assert W == pytest.approx(241.085, rel=1e-5)
    assert R == pytest.approx(0.0254, rel=1e-12)


@pytest.mark.parametrize(
    ("inc_deg", "sinusoidal", "helical"),
    [
        # 60°: Dawson & Paslay 2 sqrt(E I w sin α / r) = 2 sqrt(1.22945e6 × 241.085 × 0.866025
        # / 0.0254) = 201 057 N; helical (Chen et al.) × √2 = 284 337 N.
        (60.0, 201056.9, 284337.4),
        # 0.5°: still the inclined formulas (20 182 N > 2.55 (E I w²)^(1/3) = 10 582 N).
        (0.5, 20182.48, 28542.34),
        # 0°: vertical limits 2.55 and 5.55 × (E I w²)^(1/3) = 4149.7 N (Lubinski 1950;
        # Wu & Juvkam-Wold 1993).
        (0.0, 10581.74, 23030.85),
        # 90°: sin α = 1.
        (90.0, 216049.7, 305540.4),
    ],
)
def test_critical_forces_hand_values(inc_deg, sinusoidal, helical):
    # Source: the published formulas evaluated by hand for one pipe (values to 7 significant
    # digits, hence rtol 1e-6).
    s, h = critical_buckling_forces(np.radians([inc_deg]), [W], [E], [I], [R])
    assert s[0] == pytest.approx(sinusoidal, rel=1e-6)
    assert h[0] == pytest.approx(helical, rel=1e-6)


def test_no_clearance_cannot_buckle():
    # Source: definition — a full-gauge stabilizer (contact OD = hole) has no room to buckle.
    s, h = critical_buckling_forces([1.0, 1.0], [W, W], [E, E], [I, I], [0.0, -0.01])
    assert np.all(np.isinf(s)) and np.all(np.isinf(h))


def test_flags_where_compression_exceeds():
    # Source: definition of the flags. Three elements at 90° (critical 216 050 / 305 540 N):
    # compression 100 kN (neither), 250 kN (sinusoidal only), 320 kN (both). The most
    # compressive end of each element governs.
    inc = np.radians([90.0, 90.0, 90.0])
    tension = np.array([50e3, -100e3, -250e3, -320e3])
    res = buckling_check([1.0, 2.0, 3.0], inc, W, E, I, R, {"sliding": tension})
    np.testing.assert_array_equal(element_compression(tension), [100e3, 250e3, 320e3])
    np.testing.assert_array_equal(res.sinusoidal["sliding"], [False, True, True])
    np.testing.assert_array_equal(res.helical["sliding"], [False, False, True])
    assert res.any_helical == {"sliding": True}
    out = res.to_json()
    assert out["sinusoidal_buckled"]["sliding"] == [False, True, True]
    assert out["sinusoidal_critical_n"][0] == pytest.approx(216049.7, rel=1e-6)


def test_torque_drag_flags_heavy_wob_in_horizontal(make_grid):
    # Source: agreement of the buckling check in torque_drag with the formulas: sliding with a
    # WOB above the helical limit in a horizontal hole flags the elements next to the bit,
    # and tension (trip out) never flags anything.
    md = np.linspace(0.0, 1000.0, 101)
    inc = np.radians(np.clip(md / 500.0 * 90.0, 0.0, 90.0))
    grid = make_grid(md, inc)
    res = torque_drag(
        grid,
        mud_density_kg_m3=1200.0,
        friction_cased=0.2,
        friction_open_hole=0.3,
        wob_n=400e3,
        modes=("trip_out", "sliding"),
    )
    b = res.buckling
    assert b.helical["sliding"][-1] and b.sinusoidal["sliding"][-1]
    assert not b.sinusoidal["trip_out"].any()
    comp = -np.minimum(res.tension_n["sliding"][:-1], res.tension_n["sliding"][1:])
    np.testing.assert_array_equal(b.sinusoidal["sliding"], comp > b.sinusoidal_n)
