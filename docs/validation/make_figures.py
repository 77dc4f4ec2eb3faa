"""Regenerate the figures of docs/validation.md.

Run from the repository root::

    cd /work/main && MPLBACKEND=Agg /work/venv/bin/python docs/validation/make_figures.py

Each figure recomputes one comparison of the validation report with the drillwave API and the
reference data in /work/shared/reference/data (the same set-ups as the tests named in each
function's docstring) and is written next to this script. The maximum error of each figure is
printed.
"""

from __future__ import annotations

import csv
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from scipy.integrate import solve_ivp  # noqa: E402

from drillwave.attachments import Attachment  # noqa: E402
from drillwave.frequency.elements import LineParameters, transfer_matrices  # noqa: E402
from drillwave.frequency.modes import natural_frequencies  # noqa: E402
from drillwave.frequency.solve import Source, solve  # noqa: E402
from drillwave.io.surveys import read_survey  # noqa: E402
from drillwave.mechanics.torque_drag import torque_drag  # noqa: E402
from drillwave.string.grid import GRAVITY  # noqa: E402
from drillwave.units import from_si  # noqa: E402

HERE = Path(__file__).resolve().parent
ROOT = HERE.parents[1]
REFERENCE = Path("/work/shared/reference/data")
DPI = 90
FIGSIZE = (7, 4)

# The long-string and uniform-rod set-ups are the tests' own (one definition of each).
sys.dont_write_bytecode = True  # leave no __pycache__ in tests/
for _folder in ("", "analysis", "frequency", "mechanics"):
    sys.path.insert(0, str(ROOT / "tests" / _folder))
import conftest as tc  # noqa: E402  (the shared builders behind the tests' fixtures)
import test_bounce as tb  # noqa: E402
import test_stability as ts  # noqa: E402
import test_torque_drag as ttd  # noqa: E402


def _save(fig, name):
    fig.tight_layout()
    path = HERE / name
    fig.savefig(path, dpi=DPI)
    plt.close(fig)
    print(f"wrote {path.relative_to(ROOT)} ({path.stat().st_size / 1024:.0f} KB)")


# --- 1. surveys -------------------------------------------------------------------------------


def _iscwsa_listed(name):
    """MD, inc, azi, TVD columns in file units (as tests/io/test_survey_io.py parses them)."""
    text = (REFERENCE / name).read_text().replace(",", ".")
    return np.loadtxt(text.splitlines(), delimiter="\t")


def _vendor_listed():
    """Listed MD, TVD, North, East, DLS of the vendor report."""
    out = []
    with open(REFERENCE / "vendor-wellpath-report.csv", newline="") as f:
        for cells in csv.reader(f):
            if len(cells) > 7 and cells[1].replace(".", "").isdigit():
                out.append([float(cells[k]) if cells[k] else np.nan for k in (1, 4, 5, 6, 7)])
    return np.array(out)


def fig_surveys():
    """tests/io/test_survey_io.py: ISCWSA #1–#3 and the vendor report, TVD ours − listed."""
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=FIGSIZE, sharex=False)
    worst = {}
    for name, unit, style in [
        ("iscwsa-1.txt", "m", "C0o-"),
        ("iscwsa-2.txt", "ft", "C1s-"),
        ("iscwsa-3.txt", "m", "C2^-"),
    ]:
        listed = _iscwsa_listed(name)
        s = read_survey(REFERENCE / name, depth_unit=unit)
        err_file_units = from_si(s.tvd_m, "length", unit) - listed[:, 3]
        err_m = err_file_units * (0.3048 if unit == "ft" else 1.0)  # plotted in metres
        worst[name] = (np.abs(err_file_units).max(), unit)
        label = f"ISCWSA #{name[7]} (max {np.abs(err_file_units).max():.4f} {unit})"
        ax1.plot(s.md_m, err_m, style, ms=2.5, lw=0.8, label=label)
    ax1.axhspan(-0.05, 0.05, color="0.9", zorder=0, label="±0.05 m (#1, #3)")
    for y in (-0.05 * 0.3048, 0.05 * 0.3048):
        ax1.axhline(y, color="C1", ls=":", lw=1)
    ax1.plot([], [], "C1:", label="±0.05 ft (#2)")
    ax1.set_ylim(-0.06, 0.06)
    ax1.set_ylabel("TVD error [m]")
    ax1.legend(fontsize=6.5, ncol=3, loc="lower left")
    ax1.set_title("Minimum curvature TVD: ours − listed", fontsize=9)

    listed = _vendor_listed()
    s = read_survey(REFERENCE / "vendor-wellpath-report.csv")
    err = s.tvd_m - listed[:, 1]
    worst["vendor"] = (np.abs(err).max(), "m")
    ax2.axhspan(-0.06, 0.06, color="0.9", zorder=0, label="±0.06 m")
    ax2.plot(
        s.md_m, err, "C3o-", ms=2.5, lw=0.8, label=f"vendor report (max {np.abs(err).max():.3f} m)"
    )
    ax2.set_ylim(-0.075, 0.075)
    ax2.set_xlabel("MD [m]")
    ax2.set_ylabel("TVD error [m]")
    ax2.legend(fontsize=6.5, loc="lower left")
    for ax in (ax1, ax2):
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3)
    _save(fig, "surveys.png")
    return worst


# --- 2. torque and drag -----------------------------------------------------------------------


def _ode_profiles(mode, md_out, bit_md, shoe, mu_cased, mu_open, w, r):
    """solve_ivp (DOP853, rtol 1e-10) of the continuous soft-string ODE of
    tests/mechanics/test_torque_drag.py::_ode_reference, from the bit up, evaluated at
    ``md_out``."""
    sign = {"trip_out": 1.0, "trip_in": -1.0, "rotating": 0.0}[mode]
    rot = 1.0 if mode == "rotating" else 0.0
    _, _, eob = ttd._well(0.0)
    breaks = sorted({0.0, ttd.KOP, eob, shoe, bit_md}, reverse=True)

    def rhs(s, y, mu):
        inc, dinc, _ = ttd._well(s)
        n = abs(y[0] * dinc - w * math.sin(inc))
        return [-w * math.cos(inc) - sign * mu * n, -rot * mu * n * r]

    out = np.empty((2, md_out.size))
    y = np.array([0.0, 0.0])
    for lo, hi in zip(breaks[1:], breaks[:-1], strict=True):
        mu = mu_cased if hi <= shoe else mu_open
        sol = solve_ivp(
            rhs, (hi, lo), y, args=(mu,), rtol=1e-10, atol=1e-6, method="DOP853", dense_output=True
        )
        inside = (md_out >= lo) & (md_out <= hi)
        out[:, inside] = sol.sol(md_out[inside])
        y = sol.y[:, -1]
    return out


def fig_torque_drag():
    """tests/mechanics/test_torque_drag.py::test_against_accurate_ode_integration: vertical →
    3°/30 m build → 60° tangent, shoe at 800 m (μ 0.2 cased / 0.35 open), 30 ft elements,
    bit 3000 m."""
    bit_md, shoe, mu_c, mu_o = 3000.0, 800.0, 0.2, 0.35
    rho_mud, mass, r = 1200.0, 29.02, 0.1651 / 2
    md = ttd.joints(bit_md)
    inc, _, _ = ttd._well(md)
    grid = ttd.make_grid(md, inc, np.zeros_like(md), mass=mass, shoe_md=shoe)
    res = torque_drag(grid, mud_density_kg_m3=rho_mud, friction_cased=mu_c, friction_open_hole=mu_o)
    w = mass * GRAVITY * (1 - rho_mud / 7850.0)
    fig, (ax1, ax3) = plt.subplots(1, 2, figsize=FIGSIZE, gridspec_kw={"width_ratios": [3, 2]})
    ax2 = ax1.twiny()
    errs = {}
    for mode, color in [("trip_out", "C0"), ("trip_in", "C1")]:
        ref = _ode_profiles(mode, md, bit_md, shoe, mu_c, mu_o, w, r)[0]
        ours = res.tension_n[mode]
        ax1.plot(ours / 1e3, md, color=color, lw=1.5, label=f"{mode.replace('_', ' ')} (ours)")
        ax1.plot(ref[::12] / 1e3, md[::12], "k.", ms=3)
        rel = np.abs(ours - ref) / np.abs(ref).max()
        errs[mode] = (np.abs(ours[0] - ref[0]) / abs(ref[0]), rel.max())
        ax3.semilogx(np.maximum(rel, 1e-12), md, color=color, label=mode.replace("_", " "))
    ref_m = _ode_profiles("rotating", md, bit_md, shoe, mu_c, mu_o, w, r)[1]
    ours_m = res.torque_nm["rotating"]
    ax2.plot(ours_m / 1e3, md, "C2", lw=1.5, label="rotating torque (ours)")
    ax2.plot(ref_m[::12] / 1e3, md[::12], "k.", ms=3)
    rel = np.abs(ours_m - ref_m) / np.abs(ref_m).max()
    errs["torque"] = (abs(ours_m[0] - ref_m[0]) / abs(ref_m[0]), rel.max())
    ax3.semilogx(np.maximum(rel, 1e-12), md, "C2", label="rotating torque")
    ax1.plot([], [], "C2", label="rotating torque (ours, top axis)")
    ax1.plot([], [], "k.", label="solve_ivp (DOP853)")
    for ax in (ax1, ax3):
        ax.axhline(shoe, color="0.5", ls="--", lw=0.8)
        ax.axhspan(ttd.KOP, ttd._well(0.0)[2], color="0.93", zorder=0)
    ax1.text(1, shoe, "shoe", fontsize=6, va="bottom", color="0.4")
    ax1.invert_yaxis()
    ax1.set_ylim(bit_md, 0)
    ax1.set_xlabel("tension [kN] (build shaded)", fontsize=8)
    ax2.set_xlabel("rotating torque [kN·m]", fontsize=8, color="C2")
    ax1.set_ylabel("MD [m]", fontsize=8)
    ax1.legend(fontsize=6.5, loc="lower right")
    ax3.axvline(0.01, color="r", ls=":", lw=1)
    ax3.text(0.011, 2900, "1 %", color="r", fontsize=7)
    ax3.set_ylim(bit_md, 0)
    ax3.set_xlim(1e-7, 3e-2)
    ax3.set_xlabel("|ours − ODE| / max|ODE|", fontsize=8)
    ax3.text(1.3e-7, 2000, "below the build: exact\n(error < 1e-7, at the edge)", fontsize=6)
    ax3.legend(fontsize=6.5, loc="lower left")
    for ax in (ax1, ax2, ax3):
        ax.tick_params(labelsize=7)
    ax1.grid(alpha=0.3)
    ax3.grid(alpha=0.3, which="both")
    _save(fig, "torque-drag.png")
    return errs


# --- 3. modes ---------------------------------------------------------------------------------


def fig_modes():
    """tests/frequency/test_modes.py::test_uniform_rod_modes: 2500 m rod of 83 elements."""
    E, G, RHO, INCH = 2.07e11, 7.93e10, 7850.0, 0.0254
    length = 2500.0
    jp = np.pi / 32 * ((5 * INCH) ** 4 - (4.276 * INCH) ** 4)
    n = np.arange(1, 6)
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=FIGSIZE)
    worst = 0.0
    for modulus, motion in [(E, "axial"), (G, "torsional")]:
        p = LineParameters(
            np.full(83, length / 83),
            np.full(83, modulus * jp),
            np.full(83, RHO * jp),
            np.zeros(83),
            np.zeros(83),
        )
        v = math.sqrt(modulus / RHO)
        for bit, closed, marker, bname in [
            (Attachment.free(), (2 * n - 1) * v / (4 * length), "o", "fixed–free"),
            (Attachment.fixed(), n * v / (2 * length), "s", "fixed–fixed"),
        ]:
            f = natural_frequencies(p, motion="axial", top=Attachment.fixed(), bit=bit)
            rel = np.abs(f - closed) / closed
            worst = max(worst, rel.max())
            label = f"{motion}, {bname}"
            ax1.plot(n, closed, marker, mfc="none", ms=8, color="0.5")
            ax1.plot(n, f, marker, ms=3.5, label=label)
            ax2.semilogy(n, np.maximum(rel, 1e-17), marker + "-", ms=4, label=label)
    ax1.plot([], [], "o", mfc="none", color="0.5", label="closed form (2n−1)v/4L, nv/2L")
    ax1.set_xlabel("mode n", fontsize=8)
    ax1.set_ylabel("natural frequency [Hz]", fontsize=8)
    ax1.legend(fontsize=6.5)
    ax2.axhline(1e-9, color="r", ls=":", lw=1)
    ax2.text(1, 1.4e-9, "test tolerance 1e-9", color="r", fontsize=7)
    ax2.set_ylim(1e-17, 1e-7)
    ax2.set_xlabel("mode n", fontsize=8)
    ax2.set_ylabel("|f − closed form| / closed form", fontsize=8)
    ax2.set_title("0 is drawn at 1e-17", fontsize=7)
    for ax in (ax1, ax2):
        ax.set_xticks(n)
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3, which="both")
    _save(fig, "modes.png")
    return worst


# --- 4. stability -----------------------------------------------------------------------------


def _naive_float64_bit_displacement(p, f, c, loads, amplitude):
    """U at the bit for a force at the bit by the plain float64 product top → bit (the
    algorithm of the mpmath reference in tests/frequency/test_stability.py, in float64)."""
    w = 2 * np.pi * f
    n = p.n_elements
    kap = np.zeros((n + 1, f.size), dtype=complex)
    for ld in loads:
        kap[ld.node] += ld.stiffness + 1j * w * ld.damping - ld.mass * w**2
    for i in np.flatnonzero(p.spring > 0):
        half = p.length_m[i] / 2 * (1j * w * c[i] - w**2 * p.inertia_per_length[i])
        kap[i] += half
        kap[i + 1] += half
    top, bit = ts.TOP, ts.BIT
    with np.errstate(over="ignore", invalid="ignore"):
        u = np.ones(f.size, dtype=complex)
        q = top.spring + 1j * w * top.damping - top.mass * w**2 + kap[0]
        for i in range(n):
            ks = p.stiffness[i] * (1 + 1j * p.loss_factor[i])
            if p.spring[i] > 0:
                u = u + q / (p.spring[i] * (1 + 1j * p.loss_factor[i]))
            else:
                gam = np.sqrt((1j * w * c[i] - w**2 * p.inertia_per_length[i]) / ks)
                gam = np.where(gam.real < 0, -gam, gam)
                gl = gam * p.length_m[i]
                z = ks * gam
                u, q = np.cosh(gl) * u + np.sinh(gl) / z * q, z * np.sinh(gl) * u + np.cosh(gl) * q
            q = q + kap[i + 1] * u
        kbit = bit.spring + 1j * w * bit.damping
        return amplitude * u / (q + kbit * u)


def fig_stability():
    """tests/frequency/test_stability.py: 11 627 m, 406 elements, force 1e4 N at the bit."""
    p, lateral = ts.long_string()
    n = p.n_elements
    loads = ts.loads_for(n)
    amp = 1e4
    f = np.geomspace(0.1, 500.0, 400)
    c = ts.damping(lateral, f)
    r = solve(
        p, f, top=ts.TOP, bit=ts.BIT, sources=[Source(n, amp)], loads=loads, damping_per_length=c
    )
    u_engine = r.displacement[n]
    naive = _naive_float64_bit_displacement(p, f, c, loads, amp)
    bad = ~np.isfinite(naive)
    # also the whole-string float64 product of the engine's own element matrices
    t = transfer_matrices(p, f, c)
    with np.errstate(over="ignore", invalid="ignore"):
        a = np.broadcast_to(np.eye(2), (f.size, 2, 2)).astype(complex)
        for ti in t:
            a = ti @ a
    prod_bad = ~np.all(np.isfinite(a), axis=(1, 2))

    fm = np.array([0.3, 3.0, 10.0, 45.0, 150.0, 500.0])
    cm = ts.damping(lateral, fm)
    rm = solve(
        p, fm, top=ts.TOP, bit=ts.BIT, sources=[Source(n, amp)], loads=loads, damping_per_length=cm
    )
    u_mp = np.array(
        [
            complex(ts.mp_reference(p, fk, cm[:, k], loads, n, amp, 60)[1][n])
            for k, fk in enumerate(fm)
        ]
    )
    rel_mp = np.abs(rm.displacement[n] - u_mp) / np.abs(u_mp)

    # along the string at 45 Hz: the response decays by hundreds of decades up the lateral
    k45 = 3
    with ts.mp.workdps(60):
        _, disp45 = ts.mp_reference(p, fm[k45], cm[:, k45], loads, n, amp, 60)
        log_mp = np.array([float(ts.mp.log10(abs(u))) for u in disp45])
    u45 = np.abs(rm.displacement[:, k45])
    held = u45 > 0
    node_md = np.concatenate([[0.0], np.cumsum(p.length_m)])
    nodal_rel = np.abs(rm.displacement[held, k45] - np.array([complex(u) for u in disp45])[held])
    nodal_rel = (nodal_rel / 10.0 ** log_mp[held]).max()

    fig, (ax, axr) = plt.subplots(1, 2, figsize=FIGSIZE, gridspec_kw={"width_ratios": [3, 2]})
    ymin = np.abs(u_engine).min() * 0.6
    ax.plot(f[bad], np.full(bad.sum(), ymin), "rx", ms=3, label="naive float64 product: inf/nan")
    ax.plot(
        f[prod_bad],
        np.full(prod_bad.sum(), ymin * 1.25),
        "m|",
        ms=5,
        label="whole-string product of element matrices: not finite",
    )
    ok = ~bad
    if ok.any():
        ax.loglog(f[ok], np.abs(naive[ok]), "C1--", lw=1, label="naive float64 (finite part)")
    ax.loglog(fm, np.abs(u_mp), "ko", mfc="none", ms=7, label="mpmath naive product, 60 digits")
    ax.loglog(f, np.abs(u_engine), "C0", lw=1.2, label="engine (Möbius sweep)")
    ax.set_ylim(ymin * 0.8, np.abs(u_engine).max() * 1.6)
    ax.set_xlabel("frequency [Hz]", fontsize=8)
    ax.set_ylabel("|U| at the bit [m] (1e4 N at the bit)", fontsize=8)
    ax.set_title(
        f"Naive float64 not finite at {bad.sum()}/{f.size} frequencies;\n"
        f"engine vs mpmath at the bit: max rel. error {rel_mp.max():.1e}",
        fontsize=8,
    )
    ax.legend(fontsize=6, loc="center left")
    axr.plot(node_md / 1e3, log_mp, "k-", lw=2.5, alpha=0.35, label="mpmath, 60 digits")
    axr.plot(node_md[held] / 1e3, np.log10(u45[held]), "C0", lw=1, label="engine (float64)")
    axr.axhline(np.log10(np.finfo(float).tiny), color="r", ls=":", lw=1)
    axr.text(0.2, np.log10(np.finfo(float).tiny) + 10, "float64 underflow", color="r", fontsize=6.5)
    axr.set_xlabel("MD [km]", fontsize=8)
    axr.set_ylabel("log10 |U| [m] at 45 Hz", fontsize=8)
    axr.set_title(
        f"along the string: max rel. error {nodal_rel:.1e}\n(nodes float64 holds)", fontsize=8
    )
    axr.legend(fontsize=6.5, loc="lower right")
    for a in (ax, axr):
        a.tick_params(labelsize=7, which="both")
        a.grid(alpha=0.3, which="both")
    _save(fig, "stability.png")
    return rel_mp.max(), nodal_rel, bad.sum(), prod_bad.sum()


# --- 5. bounce --------------------------------------------------------------------------------


def fig_bounce():
    """tests/analysis/test_bounce.py::test_bit_stiffness_matches_closed_form_uniform_rod_on_rig:
    2000 m uniform 5 in pipe in air under a 15 t rig, undamped, 400 RPMs 20–250."""
    from drillwave.analysis.bounce import bounce

    case = tc.build_uniform_pipe_case(**tb.UNIFORM_CASE)
    res = bounce(case, levels=[0.0], n_rpm=400)
    k_cf = tb.closed_form_bit_stiffness(case, res.frequency_hz)
    k = res.bit_dynamic_stiffness_n_per_m[0]
    z = 2 * np.pi * res.frequency_hz * np.sqrt(tb.E * tb.RHO) * np.pi / 4 * (tb.OD**2 - tb.ID**2)
    rel = np.abs(k - k_cf) / (np.abs(k_cf) + z)
    phase_cf = np.where(k_cf > 0, 0.0, 180.0)
    fig, (ax1, ax2) = plt.subplots(
        2, 1, figsize=FIGSIZE, sharex=True, gridspec_kw={"height_ratios": [3, 2]}
    )
    ax1.plot(res.rpm, res.phase_deg[0], "C0", lw=1.2, label="engine (bounce)")
    ax1.plot(res.rpm[::3], phase_cf[::3], "k.", ms=3, label="closed form: sign of K (0° / 180°)")
    ax1b = ax1.twinx()
    ax1b.plot(res.rpm, np.arcsinh(k_cf / 1e6), color="0.6", lw=0.7)
    ax1b.set_ylabel("asinh(K_closed / 1 MN/m)", fontsize=7, color="0.5")
    ax1b.tick_params(labelsize=6, colors="0.5")
    ax1.set_ylabel("bit stiffness phase [deg]", fontsize=8)
    ax1.set_yticks([0, 45, 90, 135, 180])
    ax1.legend(fontsize=6.5, loc="center right")
    ax1.set_title("Uniform 2000 m rod on the rig spring-mass, undamped (f = 3 RPM/60)", fontsize=8)
    ax2.semilogy(res.rpm, np.maximum(rel, 1e-17), "C3", lw=0.8)
    ax2.axhline(1e-9, color="r", ls=":", lw=1)
    ax2.text(25, 1.4e-9, "test tolerance 1e-9", color="r", fontsize=7)
    ax2.set_ylim(1e-17, 1e-7)
    ax2.set_ylabel("|K − K_cf| / (|K_cf| + z)", fontsize=8)
    ax2.set_xlabel("surface speed [RPM]", fontsize=8)
    for ax in (ax1, ax2):
        ax.tick_params(labelsize=7)
        ax.grid(alpha=0.3, which="both")
    _save(fig, "bounce.png")
    phase_err = np.abs(res.phase_deg[0] - phase_cf).max()
    return rel.max(), phase_err


def main():
    print("surveys: max |TVD error|", fig_surveys())
    print("torque-drag: (top rel. error, max rel. error along MD)", fig_torque_drag())
    print("modes: max rel. error", fig_modes())
    print(
        "stability: (max rel. at bit vs mpmath, max nodal rel. at 45 Hz, #naive bad, #product bad)",
        fig_stability(),
    )
    print("bounce: (max rel. K error, max phase error deg)", fig_bounce())


if __name__ == "__main__":
    main()
