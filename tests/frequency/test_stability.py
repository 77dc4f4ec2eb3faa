"""Stability of the chain solver on a 12 km string with a long, strongly damped lateral.

Source of truth: an independent high-precision (mpmath) evaluation of the same chain by naive
transfer-matrix products (Shor 2016 eq. 3.54, 3.73) from each end, at mp.dps = 60 and checked
against mp.dps = 90. The float64 naive product over the whole string overflows at these
frequencies (shown), while the Möbius-sweep solver stays finite and agrees to 1e-8 relative.
"""

from __future__ import annotations

import mpmath as mp
import numpy as np

from drillwave.attachments import rig_boundary, rock_boundary
from drillwave.frequency.elements import LineParameters, transfer_matrices
from drillwave.frequency.solve import (
    LumpedLoad,
    Source,
    driving_point_mobility,
    end_dynamic_stiffness,
    solve,
)

E, RHO, INCH = 2.07e11, 7850.0, 0.0254
MU, NORMAL_N_PER_M, AMPLITUDE_M = 0.3, 500.0, 1e-6


def area(od_in, id_in):
    return np.pi / 4 * ((od_in * INCH) ** 2 - (id_in * INCH) ** 2)


def long_string():
    """3000 m vertical DP, 8400 m lateral alternating 5" and 5.5" DP, HWDP, collars, shock sub."""
    length, ar, spring, lateral = [], [], [], []

    def add(count, le, a, k=0.0, lat=False):
        length.extend([le] * count)
        ar.extend([a] * count)
        spring.extend([k] * count)
        lateral.extend([lat] * count)

    add(100, 30.0, area(5, 4.276))
    for _ in range(14):  # varying sections along the lateral
        add(10, 30.0, area(5, 4.276), lat=True)
        add(10, 30.0, area(5.5, 4.67), lat=True)
    add(10, 9.0, area(5, 3.0), lat=True)
    add(10, 9.0, area(6.5, 2.875), lat=True)
    add(1, 2.2, area(8.25, 2.8125), k=1.3e7)
    add(5, 9.0, area(6.5, 2.875), lat=True)
    length, ar, spring = map(np.asarray, (length, ar, spring))
    n = length.size
    inertia = np.where(spring > 0, 0.0, RHO * ar)
    p = LineParameters(length, E * ar, inertia, np.full(n, 0.01), spring)
    return p, np.asarray(lateral)


def damping(lateral, f):
    """Viscous 60 N·s/m² plus Coulomb friction in the lateral as an equivalent viscous damping
    C = 4 μ F_n / (π ω X) per length (Shor 2016 eq. 4.5), shape (n, nf)."""
    omega = 2 * np.pi * np.atleast_1d(f)
    coulomb = 4 * MU * NORMAL_N_PER_M / (np.pi * omega * AMPLITUDE_M)
    return 60.0 + lateral[:, None] * coulomb[None, :]


TOP = rig_boundary(15876.0, 10, 1.5 * INCH, 40.0, damping=2e4)
BIT = rock_boundary(5e8, 1e4)
LOADS = (LumpedLoad(0, mass=2000.0), LumpedLoad(-1, mass=400.0))


def loads_for(n):
    return (LumpedLoad(0, mass=2000.0), LumpedLoad(n, mass=400.0))


def mp_reference(p, f, c_row, loads, source_node, amplitude, dps):
    """Naive products from both ends in mpmath; returns (z_bit, U at all nodes)."""
    with mp.workdps(dps):
        w = 2 * mp.pi * mp.mpf(f)
        n = p.n_elements
        kap = [mp.mpc(0)] * (n + 1)
        for ld in loads:
            kap[ld.node] += ld.stiffness + 1j * w * ld.damping - ld.mass * w**2
        for i in np.flatnonzero(p.spring > 0):  # spring elements: mass and damping lumped
            half = (
                mp.mpf(p.length_m[i])
                / 2
                * (1j * w * mp.mpf(c_row[i]) - w**2 * mp.mpf(p.inertia_per_length[i]))
            )
            kap[i] += half
            kap[i + 1] += half
        mats = []
        for i in range(n):
            ks = mp.mpf(p.stiffness[i]) * (1 + 1j * mp.mpf(p.loss_factor[i]))
            if p.spring[i] > 0:
                mats.append(
                    ((1, 1 / (mp.mpf(p.spring[i]) * (1 + 1j * mp.mpf(p.loss_factor[i])))), (0, 1))
                )
                continue
            gam = mp.sqrt((1j * w * mp.mpf(c_row[i]) - w**2 * mp.mpf(p.inertia_per_length[i])) / ks)
            if mp.re(gam) < 0:
                gam = -gam
            gl = gam * mp.mpf(p.length_m[i])
            z = ks * gam
            mats.append(((mp.cosh(gl), mp.sinh(gl) / z), (z * mp.sinh(gl), mp.cosh(gl))))
        ktop = TOP.spring + 1j * w * TOP.damping - TOP.mass * w**2
        kbit = BIT.spring + 1j * w * BIT.damping
        up = [None] * (n + 1)
        u, q = mp.mpc(1), ktop + kap[0] * 1
        up[0] = (u, q)
        for i in range(n):
            (a, b), (cc, d) = mats[i]
            u, q = a * u + b * q, cc * u + d * q
            q = q + kap[i + 1] * u
            up[i + 1] = (u, q)
        dn = [None] * (n + 1)
        u, q = mp.mpc(1), -kbit
        dn[n] = (u, q)
        for i in range(n - 1, -1, -1):
            q = q - kap[i + 1] * u
            (a, b), (cc, d) = mats[i]
            u, q = d * u - b * q, -cc * u + a * q  # inverse of a det-1 matrix
            dn[i] = (u, q)
        z_bit = up[n][1] / up[n][0]
        j = source_node
        det = up[j][1] * dn[j][0] - up[j][0] * dn[j][1]
        lam_up = dn[j][0] * amplitude / det
        lam_dn = up[j][0] * amplitude / det
        disp = [lam_up * up[i][0] if i <= j else lam_dn * dn[i][0] for i in range(n + 1)]
        return z_bit, disp


def test_finite_over_band():
    # 0.1–500 Hz on a dense grid: every output finite (the solver raises otherwise).
    p, lateral = long_string()
    f = np.geomspace(0.1, 500.0, 400)
    loads = loads_for(p.n_elements)
    r = solve(
        p,
        f,
        top=TOP,
        bit=BIT,
        sources=[Source(p.n_elements, 1e4), Source(300, 5e3)],
        loads=loads,
        damping_per_length=damping(lateral, f),
    )
    assert np.all(np.isfinite(r.displacement)) and np.all(np.isfinite(r.force))
    z = end_dynamic_stiffness(
        p, f, motion="axial", top=TOP, loads=loads, damping_per_length=damping(lateral, f)
    )
    assert np.all(np.isfinite(z)) and np.all(z.imag >= 0)  # passive: Im z ≥ 0
    mob = driving_point_mobility(
        p,
        f,
        p.n_elements,
        motion="axial",
        top=TOP,
        bit=BIT,
        loads=loads,
        damping_per_length=damping(lateral, f),
    )
    assert np.all(np.isfinite(mob)) and np.all(mob.real >= 0)


def test_agrees_with_high_precision_naive_product():
    p, lateral = long_string()
    n = p.n_elements
    loads = loads_for(n)
    freqs = np.array([3.0, 45.0, 500.0])
    c = damping(lateral, freqs)
    # the naive float64 product over the whole string overflows at these frequencies
    t = transfer_matrices(p, freqs, c)
    with np.errstate(over="ignore", invalid="ignore"):
        a = np.broadcast_to(np.eye(2), (freqs.size, 2, 2)).astype(complex)
        for ti in t:
            a = ti @ a
    assert not np.all(np.isfinite(a), axis=(1, 2)).any()
    sources = {"bit": (n, 1e4), "aot": (n - 40, 5e3)}
    for name, (node, amp) in sources.items():
        r = solve(
            p,
            freqs,
            top=TOP,
            bit=BIT,
            sources=[Source(node, amp)],
            loads=loads,
            damping_per_length=c,
        )
        z = end_dynamic_stiffness(
            p, freqs, motion="axial", top=TOP, loads=loads, damping_per_length=c
        )
        for k, f in enumerate(freqs):
            z_ref, u_ref = mp_reference(p, f, c[:, k], loads, node, amp, 60)
            z_hi, u_hi = mp_reference(p, f, c[:, k], loads, node, amp, 90)
            # the reference itself is converged far below the 1e-8 tolerance
            assert abs(z_hi - z_ref) < mp.mpf(10) ** -40 * abs(z_hi)
            assert abs(complex(z_ref) - z[k]) < 1e-8 * abs(complex(z_ref)), name
            ref = np.array([complex(u) for u in u_hi])
            mags = np.array([float(abs(u)) for u in u_hi])
            ok = mags > 1e-250  # float64 holds these (the rest underflow, truly ~e^-1000)
            assert ok.sum() > 20
            err = np.abs(r.displacement[ok, k] - ref[ok]) / mags[ok]
            assert np.max(err) < 1e-8, (name, f, np.max(err))
            # response decays by hundreds of orders of magnitude towards the surface
            assert mags[node] / max(mags[0], 1e-300) > 1e30
