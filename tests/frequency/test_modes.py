"""Tests of natural frequencies, mode shapes and peak picking (Shor 2016 §4.6.1, eq. 4.14).

Sources: closed-form modes of uniform rods, a frequency determinant written independently for a
three-section rod, the fixed-free rod with a tip mass (Rao, *Mechanical Vibrations*, §8.4
"Longitudinal vibration of a bar or rod": ``βtanβ = m_rod/M``) checked against the published
roots of ``ζ tan ζ = Bi`` (Incropera & DeWitt, *Fundamentals of Heat and Mass Transfer*,
Table 5.1, the same equation), and the rig boundary frequency equation.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.optimize import brentq

from drillwave.attachments import Attachment
from drillwave.errors import InputError
from drillwave.frequency.elements import LineParameters
from drillwave.frequency.modes import mode_shapes, natural_frequencies, peak_frequencies
from drillwave.frequency.solve import LumpedLoad, Source, solve

E, G, RHO = 2.07e11, 7.93e10, 7850.0
INCH = 0.0254


# Exact distributed elements: the only error is the root finder's (xtol 1e-14), so 1e-9
# relative is used — far inside the 0.5 % the issue asks for.
RTOL = 1e-9


@pytest.mark.parametrize("modulus", [E, G], ids=["axial", "torsional"])
def test_uniform_rod_modes(modulus, uniform_line):
    # Shor eq. 4.14: fixed–free ω_n = (n − ½)π v / L, i.e. f = (2n−1) v/4L; fixed–fixed nv/2L;
    # v = sqrt(E/ρ) axial, sqrt(G/ρ) torsional (stiffness G J, inertia ρ J: v = sqrt(G/ρ)).
    length = 2500.0
    jp = np.pi / 32 * ((5 * INCH) ** 4 - (4.276 * INCH) ** 4)
    p = uniform_line(83, length, jp, modulus=modulus)
    v = np.sqrt(modulus / RHO)
    n = np.arange(1, 6)
    ff = natural_frequencies(p, motion="axial", top=Attachment.fixed(), bit=Attachment.free())
    assert np.allclose(ff, (2 * n - 1) * v / (4 * length), rtol=RTOL)
    fx = natural_frequencies(p, motion="axial", top=Attachment.fixed(), bit=Attachment.fixed())
    assert np.allclose(fx, n * v / (2 * length), rtol=RTOL)


def test_three_section_rod_with_per_component_moduli():
    # Independent frequency equation: in section s, U = a_s cos(k_s x_s) + b_s sin(k_s x_s)
    # (x_s local); fixed top (a_1 = 0), continuity of U and of E_s A_s U' at the two joints, free
    # bottom. The 5 × 5 real determinant's sign changes are bracketed and solved by brentq.
    sec_l = np.array([1800.0, 150.0, 240.0])
    sec_a = np.array([3.6e-3, 6.1e-3, 1.7e-2])
    sec_e = np.array([2.07e11, 1.1e11, 2.07e11])  # titanium-like HWDP section
    sec_rho = np.array([7850.0, 4500.0, 7850.0])
    counts = [60, 5, 8]
    p = LineParameters(
        np.repeat(sec_l / counts, counts),
        np.repeat(sec_e * sec_a, counts),
        np.repeat(sec_rho * sec_a, counts),
        np.zeros(73),
        np.zeros(73),
    )
    v = np.sqrt(sec_e / sec_rho)
    ea = sec_e * sec_a

    def det(f):
        k = 2 * np.pi * f / v
        c, s = np.cos(k * sec_l), np.sin(k * sec_l)
        m = np.zeros((5, 5))  # unknowns b1, a2, b2, a3, b3
        m[0] = [s[0], -1, 0, 0, 0]  # U continuity at joint 1
        m[1] = [ea[0] * k[0] * c[0], 0, -ea[1] * k[1], 0, 0]  # force continuity
        m[2] = [0, c[1], s[1], -1, 0]
        m[3] = [0, -ea[1] * k[1] * s[1], ea[1] * k[1] * c[1], 0, -ea[2] * k[2]]
        m[4] = [0, 0, 0, -ea[2] * k[2] * s[2], ea[2] * k[2] * c[2]]  # free bottom
        return np.linalg.det(m / np.abs(m).max(axis=1, keepdims=True))

    grid = np.linspace(0.01, 6.0, 6000)
    vals = np.array([det(f) for f in grid])
    roots = [
        brentq(det, grid[i], grid[i + 1], xtol=1e-13)
        for i in np.flatnonzero(np.sign(vals[:-1]) != np.sign(vals[1:]))
    ][:5]
    got = natural_frequencies(p, motion="axial", top=Attachment.fixed(), bit=Attachment.free())
    assert len(roots) == 5
    assert np.allclose(got, roots, rtol=RTOL)


@pytest.mark.parametrize(
    ("ratio", "published"),
    [(0.1, 0.3111), (0.5, 0.6533), (1.0, 0.8603), (2.0, 1.0769), (5.0, 1.3138), (10.0, 1.4289)],
)
def test_pipe_with_collar_as_tip_mass(ratio, published, uniform_line):
    # A pipe with a short, heavy collar idealised as a rigid tip mass M at the free end of a
    # fixed-free rod: β tan β = m_rod/M, β = ωL/v (Rao §8.4). Published roots of ζ tan ζ = Bi
    # (Incropera Table 5.1) are given to 4 decimals: tolerance 6e-5 on β from the rounding.
    length, area = 1500.0, 3.6e-3
    p = uniform_line(50, length, area)
    m_rod = RHO * area * length
    load = LumpedLoad(50, mass=m_rod / ratio)
    f1 = natural_frequencies(
        p, motion="axial", top=Attachment.fixed(), bit=Attachment.free(), loads=[load], count=2
    )
    v = np.sqrt(E / RHO)
    beta = 2 * np.pi * f1 * length / v
    assert abs(beta[0] - published) < 6e-5
    exact = [
        brentq(lambda b: b * np.tan(b) - ratio, lo + 1e-12, lo + np.pi / 2 - 1e-12)
        for lo in (0.0, np.pi)
    ]
    assert np.allclose(beta, exact, rtol=RTOL)


def test_rig_boundary_frequency_equation(uniform_line):
    # Uniform rod hanging from a mass m on a spring k (K = k − mω²), free bit: with
    # U = a cos κx + b sin κx, F(0) = K U(0) and F(L) = 0 give EA κ tan(κL) = K(ω).
    length, area = 3000.0, 3.6e-3
    p = uniform_line(100, length, area)
    top = Attachment.spring_mass_damper(4.0e7, 1.6e4, 3e4)  # damping is dropped for modes
    v = np.sqrt(E / RHO)

    def eq(f):
        w = 2 * np.pi * f
        kap = w / v
        return E * area * kap * np.sin(kap * length) - (4.0e7 - 1.6e4 * w**2) * np.cos(kap * length)

    grid = np.linspace(0.01, 8.0, 16000)
    vals = eq(grid)
    roots = [
        brentq(eq, grid[i], grid[i + 1], xtol=1e-13)
        for i in np.flatnonzero(np.sign(vals[:-1]) != np.sign(vals[1:]))
    ][:6]
    got = natural_frequencies(p, motion="axial", top=top, bit=Attachment.free(), count=6)
    assert np.allclose(got, roots, rtol=RTOL)
    # fmax_hz limits; count=None returns all below
    below = natural_frequencies(
        p, motion="axial", top=top, bit=Attachment.free(), count=None, fmax_hz=roots[3] + 1e-3
    )
    assert np.allclose(below, roots[:4], rtol=RTOL)


def test_mode_shapes_uniform_fixed_free(uniform_line):
    # Closed form: u_n(x) = sin((2n−1)πx/2L), normalised to max 1 (tolerance: the shapes are
    # exact; brentq's root error perturbs them by ~1e-12).
    p = uniform_line(40, 1000.0, 3.6e-3)
    f = natural_frequencies(
        p, motion="axial", top=Attachment.fixed(), bit=Attachment.free(), count=4
    )
    shapes = mode_shapes(p, f, motion="axial", top=Attachment.fixed(), bit=Attachment.free())
    x = p.node_md_m
    for n in range(4):
        ref = np.sin((2 * n + 1) * np.pi * x / (2 * 1000.0))
        ref = ref / ref[np.argmax(np.abs(ref))]
        assert np.max(np.abs(shapes[n] - ref)) < 1e-8
    assert shapes.shape == (4, 41)


def test_peaks_of_damped_response_near_natural_frequencies(uniform_line):
    # Hysteretic damping η = 0.02: a modal receptance 1/(k(1 + iη) − mω²) peaks exactly at the
    # undamped frequency; the other modes' tails shift the peak by far less than the 1e-3
    # relative tolerance, and a 0.005 Hz grid (peak half-width ≈ ηf/2 ≥ 0.013 Hz) with
    # parabolic refinement locates it to ~1e-4.
    p = uniform_line(40, 1000.0, 3.6e-3, loss=0.02)
    f = np.arange(0.5, 12.0, 0.005)
    r = solve(p, f, top=Attachment.fixed(), bit=Attachment.free(), sources=[Source(40, 1.0)])
    peaks = peak_frequencies(np.abs(r.displacement[-1]), f)
    fn = natural_frequencies(
        p.undamped(),
        motion="axial",
        top=Attachment.fixed(),
        bit=Attachment.free(),
        count=len(peaks),
    )
    assert len(peaks) >= 4
    assert np.allclose(peaks, fn, rtol=1e-3)


def test_bad_input(uniform_line):
    p = uniform_line(4, 40.0, 3.6e-3)
    with pytest.raises(InputError, match="count"):
        natural_frequencies(
            p, motion="axial", top=Attachment.fixed(), bit=Attachment.free(), count=0
        )
    with pytest.raises(InputError, match="count, fmax_hz"):
        natural_frequencies(
            p, motion="axial", top=Attachment.fixed(), bit=Attachment.free(), count=None
        )
    with pytest.raises(InputError, match="shape"):
        peak_frequencies(np.ones(3), np.arange(1.0, 5.0))
