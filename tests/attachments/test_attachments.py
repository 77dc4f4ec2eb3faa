"""Attachments at the ends of the string (drillwave.attachments): kinds, two faces, registry."""

from __future__ import annotations

import math

import numpy as np
import pytest

from drillwave.attachments import (
    KINDS,
    Attachment,
    Fixed,
    Free,
    Impedance,
    SpringMassDamper,
    attachment_for,
    default_kind,
    hoisting_line_stiffness,
    kinds_at,
    rig_from_case,
    rock_from_case,
)
from drillwave.errors import InputError


def test_spring_mass_damper_dynamic_stiffness():
    # Closed form: K = k + i omega c - m omega^2 (Shor 2016 eq. 4.17 with the mass term's sign
    # corrected), exact in floating point for these numbers.
    a = Attachment.spring_mass_damper(1.0e6, mass=100.0, damping=50.0)
    omega = np.array([0.0, 10.0, 100.0])
    np.testing.assert_array_equal(
        a.dynamic_stiffness(omega), 1.0e6 + 1j * omega * 50.0 - 100.0 * omega**2
    )
    np.testing.assert_array_equal(a.dynamic_stiffness(omega, damped=False).imag, 0.0)
    # passive: Im K >= 0 for omega > 0 (the exp(+i omega t) convention)
    assert np.all(a.dynamic_stiffness(omega[1:]).imag > 0)


def test_time_faces():
    # What each kind carries in time: nothing for a clamp, a free end, a massless spring; the
    # displacement and velocity of a mass; an arbitrary K(omega) has no time-domain form.
    assert Fixed().state_names == () and Free().state_names == ()
    assert SpringMassDamper(spring=1.0).state_names == ()
    assert SpringMassDamper(spring=1.0, mass=2.0).state_names == ("displacement", "velocity")
    impedance = Attachment.impedance(lambda w: 1.0 + 0j * w)
    assert isinstance(impedance, Impedance) and not impedance.time_domain
    assert Fixed().time_domain and SpringMassDamper(spring=1.0).time_domain


def test_state_directions_close_the_chain():
    omega = np.array([1.0, 2.0])
    kref = np.array([10.0, 10.0])
    u, f = Fixed().state_direction(omega, kref, "top")
    assert np.all(u == 0) and np.all(f == 1)
    u, f = Free().state_direction(omega, kref, "bit")
    assert np.all(u == 1) and np.all(f == 0)
    # a 5 N/m spring at the bit: F = -K U, scaled by K_ref = 10
    u, f = SpringMassDamper(spring=5.0).state_direction(omega, kref, "bit")
    np.testing.assert_allclose(f / u, -0.5)


def test_rig_is_the_hoisting_line_under_the_block(vibounce_case):
    # Closed form: k = n E A / L with A = 0.53 pi d^2 / 4 (parallel lines; Dareing 1984), the
    # 100 ft default line length; the mass is the case's surface mass (Table 4.2).
    rig = rig_from_case(vibounce_case)
    r = vibounce_case.rig
    k = r.lines * 1.0e11 * 0.53 * math.pi * r.line_diameter**2 / 4 / 30.48
    assert rig.spring == pytest.approx(k, rel=1e-12)
    assert rig.spring == pytest.approx(hoisting_line_stiffness(r.lines, r.line_diameter, 30.48))
    assert rig.mass == r.surface_mass and rig.name == "rig"


def test_registry_and_defaults(vibounce_case, uniform_pipe_case):
    assert kinds_at("top") == ("fixed", "free", "rig")
    assert kinds_at("bit") == ("free", "fixed", "rock")
    assert set(KINDS) == {"fixed", "free", "rig", "rock"}
    assert default_kind(vibounce_case, "top", "axial") == "rig"
    assert default_kind(vibounce_case, "top", "torsional") == "fixed"
    assert default_kind(vibounce_case, "bit", "axial") == "rock"
    plain = uniform_pipe_case()
    assert default_kind(plain, "top", "axial") == "fixed"
    assert default_kind(plain, "bit", "axial") == "free"
    assert default_kind(plain, "bit", "axial", rock_stiffness_n_per_m=1e8) == "rock"
    name, rock = attachment_for(plain, "bit", "axial", "rock", rock_stiffness_n_per_m=1e8)
    assert name == "rock" and rock.spring == 1e8


def test_registry_errors_name_the_parameter(uniform_pipe_case):
    plain = uniform_pipe_case()
    with pytest.raises(InputError) as err:
        attachment_for(plain, "top", "axial", "rock")
    assert err.value.parameter == "top" and "fixed, free, rig" in err.value.message
    with pytest.raises(InputError) as err:
        attachment_for(uniform_pipe_case(rig=True), "top", "torsional", "rig")
    assert err.value.parameter == "top"
    with pytest.raises(InputError) as err:
        attachment_for(plain, "top", "axial", "rig")
    assert err.value.where == "rig"  # the case lacks the section
    with pytest.raises(InputError) as err:
        rock_from_case(plain, "torsional")
    assert err.value.where == "string[1].torsional_stiffness"


def test_bad_values_are_refused():
    with pytest.raises(InputError, match="stiffness"):
        Attachment.spring_mass_damper(-1.0)
    with pytest.raises(InputError, match="finite"):
        SpringMassDamper(spring=float("inf"))
    with pytest.raises(InputError, match="callable"):
        Attachment.impedance(3.0)
    with pytest.raises(InputError, match="not finite"):
        Attachment.impedance(lambda w: np.full_like(w, np.nan, dtype=complex)).dynamic_stiffness(
            np.array([1.0])
        )
