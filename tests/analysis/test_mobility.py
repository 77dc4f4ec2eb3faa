"""Drillstring mobility seen from the bit (Shor 2016 §5.7.2, eq. 5.39–5.49): its convention and
numerics against references our sweep did not produce, and the behaviour of the five embedded
wells that §5.7.2 describes.

References: the algebra of eq. 5.28 (a PI's top drive is a spring, a damper and an inertia);
the product of the raw element transfer matrices of eq. 5.39 (``transfer_matrices``, the
textbook form) with eq. 5.44–5.49 written in speed and torque; the transfer-matrix engine's
general sweep (``end_dynamic_stiffness``); the undamped natural frequencies of the same string
and top by root finding (``natural_frequencies``); and the physics of the Coulomb equivalent
(eq. 4.5 and its reversal factor). The well-path claims quote §5.7.2 and are bounded with the
modal estimate derived in docs/models/mobility.md.
"""

from __future__ import annotations

import numpy as np
import pytest

from drillwave.analysis.mobility import (
    bit_mobility,
    merge_uniform_elements,
    mobility,
    mobility_frequencies,
    resolve_top,
    top_drive_attachment,
)
from drillwave.attachments import Fixed, Free
from drillwave.case import load_case
from drillwave.control.controllers import Controller
from drillwave.frequency.elements import LineParameters, transfer_matrices
from drillwave.frequency.modes import natural_frequencies
from drillwave.frequency.solve import end_dynamic_stiffness
from drillwave.model import build_model

WELLS = (
    "mobility-vertical",
    "mobility-deep-horizontal",
    "mobility-shallow-horizontal",
    "mobility-s-tangent",
    "mobility-s-vertical",
)
SWEEP = np.arange(1000.0, 5001.0, 250.0)


@pytest.fixture(scope="module")
def maps():
    """The five wells over 1000–5000 m every 250 m, default frequencies, stiff PI."""
    return {name: mobility(name, bit_depths_m=SWEEP, compare_regime=False) for name in WELLS}


def _at(result, depth):
    return result.mobility[result.row(depth)]


def _peaks(result, depth):
    return result.peaks()[result.row(depth)]


# ------------------------------------------------------------------------------------------
# Convention and numerics
# ------------------------------------------------------------------------------------------


def _bare_pi_case():
    """The vertical case with a PI and a top drive without filters, delays or VFD lag."""
    case = load_case("mobility-vertical")
    return case.replace(
        top_drive={
            "inertia": "1200 kg*m^2",
            "vfd": {"delay": 0.0},
            "encoder_filter": 0.0,
            "sensor_delay": 0.0,
            "friction": {"viscous": 250.0},
        },
        controllers={"pi": {"kind": "pi", "kp": 5000.0, "ki": 20000.0}},
    )


def test_a_pi_top_drive_is_a_spring_a_damper_and_an_inertia():
    # Source: eq. 5.28 with B_s = I s + b and D A C = kp + ki/s (no filter or delay):
    # Z_td = -1/(I s + b + kp + ki/s), so K = -iω/Z_td = ki + iω (kp + b) - I ω² exactly.
    # Tolerance: round-off of the complex arithmetic (1e-12 relative).
    case = _bare_pi_case()
    attachment = top_drive_attachment(Controller.from_case(case, "pi"))
    omega = 2 * np.pi * np.geomspace(0.01, 50.0, 200)
    expected = 20000.0 + 1j * omega * (5000.0 + 250.0) - 1200.0 * omega**2
    assert np.allclose(attachment.dynamic_stiffness(omega), expected, rtol=1e-12, atol=0)


def test_the_case_controllers_are_passive_tops_and_speed_control_is_a_fixed_top():
    # Source: a PI or an impedance-matching top drive that absorbs energy from the pipe has
    # Im K >= 0 (attachments.base: a passive attachment), here for the stiff PI and the tuned
    # PI of the case at 0.02-5 Hz, the band of the map; a speed controller has Z_td = 0.
    case = load_case("mobility-vertical")
    omega = 2 * np.pi * mobility_frequencies()
    for name in ("stiff", "tuned-3000"):
        k = top_drive_attachment(Controller.from_case(case, name)).dynamic_stiffness(omega)
        assert np.all(k.imag > 0), name
    assert isinstance(top_drive_attachment(Controller.from_case(case, "ideal")), Fixed)


def _product_mobility(line, f, z_td, damping, printed=False):
    """Eq. 5.39-5.49 by the matrix product, in speed and torque (the reference).

    ``A`` maps the bit state to the surface one (eq. 5.42); in speed/torque ``A'12 = iω A12``,
    ``A'21 = A21/(iω)``. The bit state is ``A'^{-1}`` of the surface one, whose diagonal is
    ``(A'22, A'11)``; ``printed`` takes eq. 5.44-5.45 as printed (``A'11`` first). At the
    surface the engine's torque ``F = GJ φ'`` is ``-T_pipe``, so ``ω/F = -Z_td``.
    """
    t = transfer_matrices(line, f, damping)  # (U, F)_bottom = T (U, F)_top per element
    total = np.broadcast_to(np.eye(2, dtype=complex), (f.size, 2, 2)).copy()
    for element in t:
        total = element @ total  # bit from surface
    a = np.linalg.inv(total)  # surface from bit: eq. 5.42
    iw = 2j * np.pi * f
    a11, a12, a21, a22 = a[:, 0, 0], iw * a[:, 0, 1], a[:, 1, 0] / iw, a[:, 1, 1]
    z = -z_td
    if printed:
        return (a11 * z - a12) / (-a21 * z + a22)
    return (a22 * z - a12) / (-a21 * z + a11)


def _short_string():
    """400 m of the mobility string's pipe, HWDP and collars: short enough for raw products."""
    model = build_model("mobility-vertical", bit_depth_m=400.0, motion="torsional")
    return model, model.damping_per_length(np.geomspace(0.05, 5.0, 300))


def test_bit_mobility_is_eq_5_49_in_speed_and_torque():
    # Source: the matrix product of eq. 5.39 (raw cosh/sinh matrices) and eq. 5.44-5.49 in
    # speed and torque with the inverse's diagonal, against the stable sweep. 400 m keeps
    # |γL| small enough for the product (no overflow); tolerance 1e-9 relative: the product's
    # round-off over 45 elements, well above the sweep's.
    model, damping = _short_string()
    f = np.geomspace(0.05, 5.0, 300)
    case = model.case
    for name in ("stiff", "tuned-3000", "matching-50"):
        controller = Controller.from_case(case, name)
        z_td = controller.top_drive_mobility(2j * np.pi * f)
        expected = _product_mobility(model.line, f, z_td, damping)
        got = bit_mobility(
            model.line, f, top=top_drive_attachment(controller), damping_per_length=damping
        )
        assert np.allclose(got, expected, rtol=1e-9, atol=0), name


def test_eq_5_44_as_printed_swaps_the_diagonal_which_matters_for_a_non_uniform_string():
    # Source: the inverse of a unimodular [[a, b], [c, d]] is [[d, -b], [-c, a]]. For the
    # pipe-HWDP-collar string the printed order (A11 with the surface twist) gives another
    # mobility (more than 10 % off somewhere in 0.05-5 Hz); for a uniform pipe A11 = A22 and
    # the two agree to round-off (1e-9).
    model, damping = _short_string()
    f = np.geomspace(0.05, 5.0, 300)
    z_td = Controller.from_case(model.case, "stiff").top_drive_mobility(2j * np.pi * f)
    right = _product_mobility(model.line, f, z_td, damping)
    printed = _product_mobility(model.line, f, z_td, damping, printed=True)
    assert np.max(np.abs(printed / right - 1)) > 0.1
    line = model.line
    uniform = LineParameters(
        line.length_m[:20],
        np.full(20, line.stiffness[0]),
        np.full(20, line.inertia_per_length[0]),
        np.full(20, line.loss_factor[0]),
        np.zeros(20),
    )
    same = _product_mobility(uniform, f, z_td, 0.01)
    assert np.allclose(_product_mobility(uniform, f, z_td, 0.01, printed=True), same, rtol=1e-9)


def test_a_free_inertia_top_and_the_limits_of_the_top():
    # Source: eq. 5.28 for a top drive with no control (D A C = 0): Z_td = -1/(I s); with the
    # inertia I -> 0 the top is free, and a speed controller (Z_td = 0) is a clamp. The sweep
    # with a Z_td of -1/(I s) equals the product reference (1e-9), a huge inertia approaches
    # the fixed top and a tiny one the free top (1e-6 relative for I = 1e12 and 1e-12 kg·m²).
    model, damping = _short_string()
    f = np.geomspace(0.05, 5.0, 300)
    s = 2j * np.pi * f
    from drillwave.attachments import SpringMassDamper

    for inertia, limit in ((1e12, Fixed()), (1e-12, Free()), (1200.0, None)):
        top = SpringMassDamper(mass=inertia)  # K = -I ω²  <=>  Z_td = -1/(I s)
        got = bit_mobility(model.line, f, top=top, damping_per_length=damping)
        expected = _product_mobility(model.line, f, -1.0 / (inertia * s), damping)
        assert np.allclose(got, expected, rtol=1e-9, atol=0)
        if limit is not None:
            ref = bit_mobility(model.line, f, top=limit, damping_per_length=damping)
            assert np.allclose(got, ref, rtol=1e-6, atol=0)


def test_merging_uniform_elements_is_exact_and_shrinks_the_line():
    # Source: A(L1) A(L2) = A(L1 + L2) for a uniform damped line (eq. 5.39). In the shallow
    # horizontal well at 5000 m the 548 elements merge into at most 60 (the vertical pipe is
    # one element, the lateral a few per component); the engine's end stiffness of the merged
    # line equals that of the full one to 1e-11 (round-off of 548 steps against 50).
    model = build_model("mobility-shallow-horizontal", bit_depth_m=5000.0, motion="torsional")
    f = mobility_frequencies()
    damping = model.damping_per_length(f)
    merged, rows = merge_uniform_elements(model.line, damping)
    assert model.n_elements == 548
    assert merged.n_elements <= 60
    assert merged.length_m.sum() == pytest.approx(model.line.length_m.sum(), rel=1e-14)
    top, _, _ = resolve_top(model.case)
    full = end_dynamic_stiffness(
        model.line, f, motion="torsional", top=top, damping_per_length=damping
    )
    short = end_dynamic_stiffness(merged, f, motion="torsional", top=top, damping_per_length=rows)
    assert np.allclose(short, full, rtol=1e-11, atol=0)


@pytest.mark.parametrize("name", ["mobility-s-tangent", "stickslip", "vibounce"])
def test_the_bit_sweep_equals_the_engine(name):
    # Source: the transfer-matrix engine's general sweep (end_dynamic_stiffness on the full
    # line) at the case's depth; stickslip has three components with their own loss factors,
    # vibounce a shock sub (a spring: the engine path). Tolerance 1e-10: round-off of the two
    # normalised sweeps.
    model = build_model(name, motion="torsional")
    f = mobility_frequencies()
    damping = model.damping_per_length(f)
    tops = [Fixed(), Free()]
    if model.case.controllers:
        tops.append(resolve_top(model.case)[0])
    for top in tops:
        z = end_dynamic_stiffness(
            model.line, f, motion="torsional", top=top, damping_per_length=damping
        )
        got = bit_mobility(model.line, f, top=top, damping_per_length=damping)
        assert np.allclose(got, 2j * np.pi * f / z, rtol=1e-10, atol=0)


def test_concentrated_inertias_at_the_nodes():
    # Source: the engine's sweep with node masses (its lumped loads -ω² J at each node, the
    # bit's included). A uniform line with a 50 kg·m² inertia at the bit and 5 kg·m² halfway;
    # tolerance 1e-10.
    n = 40
    node_mass = np.zeros(n + 1)
    node_mass[n], node_mass[n // 2] = 50.0, 5.0
    line = LineParameters(
        np.full(n, 25.0),
        np.full(n, 1.27e6),
        np.full(n, 0.159),
        np.full(n, 0.01),
        np.zeros(n),
        node_mass,
    )
    f = np.geomspace(0.05, 20.0, 400)
    z = end_dynamic_stiffness(line, f, motion="torsional", top=Fixed(), damping_per_length=0.02)
    got = bit_mobility(line, f, top=Fixed(), damping_per_length=0.02)
    assert np.allclose(got, 2j * np.pi * f / z, rtol=1e-10, atol=0)
    # damping given per frequency (one row for every element), as the engine broadcasts it
    per_f = 0.01 + 0.01 * f / f[-1]
    z = end_dynamic_stiffness(line, f, motion="torsional", top=Free(), damping_per_length=per_f)
    got = bit_mobility(line, f, top=Free(), damping_per_length=per_f)
    assert np.allclose(got, 2j * np.pi * f / z, rtol=1e-10, atol=0)


def test_a_passive_string_has_a_positive_real_mobility(maps):
    # Source: a passive string under a passive top absorbs the power Re(Y)|τ|²/2 >= 0 the
    # bit torque puts in (the driving-point mobility's real part, frequency.solve).
    model = build_model("mobility-s-vertical", bit_depth_m=4500.0, motion="torsional")
    f = mobility_frequencies()
    top, _, _ = resolve_top(model.case)
    y = bit_mobility(model.line, f, top=top, damping_per_length=model.damping_per_length(f))
    assert np.all(y.real > 0)


# ------------------------------------------------------------------------------------------
# Peaks against the transfer-matrix modes
# ------------------------------------------------------------------------------------------


def _half_power_damping(f, y, f_peak, y_peak):
    """ζ from the half-power points around a peak (None where they are not both found)."""
    level = y_peak / np.sqrt(2.0)
    i = int(np.argmin(np.abs(f - f_peak)))
    lo = i
    while lo > 0 and y[lo] > level:
        lo -= 1
    hi = i
    while hi < f.size - 1 and y[hi] > level:
        hi += 1
    if y[lo] > level or y[hi] > level:
        return None
    f1 = np.interp(level, [y[lo], y[lo + 1]], [f[lo], f[lo + 1]])
    f2 = np.interp(level, [y[hi], y[hi - 1]], [f[hi], f[hi - 1]])
    return (f2 - f1) / (2.0 * f_peak)


@pytest.mark.parametrize("depth", [2000.0, 3500.0, 5000.0])
def test_peaks_sit_on_the_damped_natural_frequencies_where_the_damping_is_light(depth, maps):
    # Source: the undamped natural frequencies f_n of the same string and top by root finding
    # of the transfer-matrix characteristic (natural_frequencies), and the damped natural
    # frequency f_n √(1 - ζ²), ζ from each peak's half-power width. Light damping: the
    # vertical well (no wall contact), modes with ζ < 0.05. There a mode's mobility peak lies
    # within 1 % of it: viscous damping moves a mobility peak by nothing and the damped
    # frequency by ζ²/2 < 0.13 %, hysteretic damping by ~η²; the tails of the neighbouring
    # modes add a shift of order ζ times the peak's width over the mode spacing (measured at
    # most 0.5 %, 15 modes with ζ = 0.013-0.041); the 0.28 % steps of the grid are
    # interpolated by the peak parabola. Top: fixed (an ideal speed control, the same top in
    # both); the stiff PI's peaks are within 1 % of the same frequencies too, its dynamic
    # stiffness being at least 30 times the string's ωZ over the band (checked), so that it
    # holds the top within a few per cent of a clamp. At least five modes are checked.
    model = build_model("mobility-vertical", bit_depth_m=depth, motion="torsional")
    f = mobility_frequencies(fmax_hz=4.5)
    fixed = mobility("mobility-vertical", bit_depths_m=[depth], top="fixed", fmax_hz=4.5)
    fn = natural_frequencies(model.line, motion="torsional", top=Fixed(), bit=Free(), fmax_hz=4.4)
    stiff = maps["mobility-vertical"]
    top, _, _ = resolve_top(model.case)
    omega = 2 * np.pi * f
    assert np.all(np.abs(top.dynamic_stiffness(omega)) >= 30 * omega * model.line.impedance[0])
    for result in (fixed, stiff):
        y, peaks = _at(result, depth), _peaks(result, depth)
        checked = 0
        for natural in fn:
            f_peak, y_peak = min(peaks, key=lambda p: abs(p[0] - natural))
            zeta = _half_power_damping(result.frequency_hz, y, f_peak, y_peak)
            if zeta is None or zeta >= 0.05:
                continue
            damped = natural * np.sqrt(1 - zeta**2)
            assert abs(f_peak - damped) <= 0.01 * damped, (result.top, natural, f_peak, zeta)
            checked += 1
        assert checked >= 5, result.top


# ------------------------------------------------------------------------------------------
# The four wells of §5.7.2 and the vertical one
# ------------------------------------------------------------------------------------------


def test_at_2000_m_the_wells_give_the_same_map(maps):
    # Source: §5.7.2, Fig. 5.27: "At a bit depth of 2000 meters, all four wellpaths
    # coincide"; so does the vertical well (all are vertical to 2000 m and share the string):
    # the same grid, no wall contact, the same damping. Equal to round-off (1e-12), and at
    # 1000-2000 m too.
    reference = maps["mobility-vertical"]
    for name in WELLS[1:]:
        for depth in (1000.0, 1500.0, 2000.0):
            assert np.allclose(_at(maps[name], depth), _at(reference, depth), rtol=1e-12, atol=0)


def test_in_the_vertical_well_the_first_mode_falls_with_depth_and_dominates(maps):
    # Source: §5.7.2.1, Fig. 5.31: "the first mode occurs at a lower frequency as depth
    # increases and remains the most significant", the second "increases in magnitude with
    # depth". Bound: at the free bit of a fixed-free pipe the peak of mode n is
    # 2/(π (2n-1) ζ_n Z) (docs/models/mobility.md), so with comparable damping ratios the
    # second stands a third of the first; mud damping (ζ falling with frequency) narrows
    # that, the collars' inertia widens it: the first is at least twice the second at
    # every depth, and the ratio falls with depth.
    result = maps["mobility-vertical"]
    first_f, first_y = result.first_peak()
    assert np.all(np.diff(first_f) < 0)
    ratios = []
    for i, peaks in enumerate(result.peaks()):
        strongest = sorted(peaks, key=lambda p: -p[1])
        assert strongest[0][0] == first_f[i]
        assert strongest[0][1] >= 2.0 * strongest[1][1]
        second = peaks[1][1]
        ratios.append(first_y[i] / second)
    assert ratios[0] > 4.0 and ratios[-1] < 3.0
    assert all(b < a for a, b in zip(ratios, ratios[1:], strict=False))


def _near_first_mode(result, depth):
    """Largest |Y| within ±15 % of the string's first natural frequency at ``depth``."""
    model = build_model(result.case_label, bit_depth_m=depth, motion="torsional")
    top, _, _ = resolve_top(model.case)
    f1 = natural_frequencies(model.line, motion="torsional", top=top, bit=Free(), count=1)[0]
    f = result.frequency_hz
    band = (f > 0.85 * f1) & (f < 1.15 * f1)
    return float(np.max(_at(result, depth)[band]))


@pytest.mark.parametrize(
    ("name", "depths"),
    [
        ("mobility-deep-horizontal", (4500.0, 5000.0)),
        ("mobility-shallow-horizontal", (2500.0, 3000.0, 4000.0, 5000.0)),
        ("mobility-s-tangent", (3000.0, 4000.0, 5000.0)),
    ],
)
def test_in_the_laterals_the_first_mode_is_damped(name, depths, maps):
    # Source: §5.7.2: in the horizontal wells "the first structural mode is ... damped out"
    # and "higher modes ... equal to or greater than the first mode" (Fig. 5.28-5.30,
    # 5.32-5.34). Bound (docs/models/mobility.md): with the BHA in the lateral the Coulomb
    # equivalent 4μNr/(πωΘ) gives the first mode a damping ratio above 0.6 against about 0.03
    # in the vertical well, so near the first natural frequency the mobility is at most 5 % of
    # the vertical well's first peak at the same depth, and some higher peak stands above it.
    vertical = maps["mobility-vertical"]
    result = maps[name]
    for depth in depths:
        near = _near_first_mode(result, depth)
        assert near <= 0.05 * np.max(_at(vertical, depth)), depth
        assert max(p[1] for p in _peaks(result, depth)) > near, depth


def test_the_well_dropping_back_to_vertical_revives_the_first_mode(maps):
    # Source: §5.7.2.1, Fig. 5.35: "the first mode briefly diminishes in the horizontal
    # section before coming back with a vengeance in the second vertical section". Below the
    # drop the BHA hangs in a vertical hole with no wall contact and the string below the
    # lateral rings against the lateral's friction; the lowest peak rises again. Bounds: while
    # the BHA lies in the lateral (2500-3500 m) the lowest peak falls below a tenth of its
    # 2000 m value; at 5000 m it is at least four times that minimum, the strongest peak of
    # its row, and five times any peak of the shallow horizontal well (the same well to
    # 3000 m) at 5000 m.
    result = maps["mobility-s-vertical"]
    _, lowest = result.first_peak()
    d = result.bit_depth_m
    in_lateral = (d >= 2500.0) & (d <= 3500.0)
    low = np.min(lowest[in_lateral])
    assert low < 0.1 * lowest[result.row(2000.0)]
    i5 = result.row(5000.0)
    assert lowest[i5] >= 4.0 * low
    assert lowest[i5] == max(p[1] for p in result.peaks()[i5])
    shallow = max(p[1] for p in _peaks(maps["mobility-shallow-horizontal"], 5000.0))
    assert lowest[i5] >= 5.0 * shallow
    rising = lowest[(d >= 3750.0)]
    assert np.all(np.diff(rising) > 0)


def test_from_operation_leaves_the_lateral_undamped_below_the_reversal_onset():
    # Source: the from_operation regime multiplies the torsional Coulomb equivalent by the
    # reversal factor √(1 - (Ω/ωΘ)²), zero where ωΘ <= Ω (mechanics.damping); at 60 rpm with
    # Θ = 2π rad that is below Ω/(2πΘ) = 0.159 Hz. There the lateral's damping is the
    # vertical well's (loss factor and mud), so the mobility equals the vertical well's to
    # round-off (1e-12), the first mode (0.128 Hz at 5000 m) included; above it the two
    # differ. The reversing regime damps the lateral's first mode to under 5 % of it.
    f = mobility_frequencies()
    vertical = mobility("mobility-vertical", bit_depths_m=[5000.0], compare_regime=False)
    lateral = mobility(
        "mobility-shallow-horizontal",
        bit_depths_m=[5000.0],
        coulomb_regime="from_operation",
        compare_regime=False,
    )
    onset = 6.283185307179586 / (2 * np.pi * 2 * np.pi)
    below = f < onset * (1 - 1e-9)
    assert np.allclose(lateral.mobility[0, below], vertical.mobility[0, below], rtol=1e-12)
    assert not np.allclose(lateral.mobility[0, ~below], vertical.mobility[0, ~below], rtol=0.01)
    assert lateral.first_peak()[0][0] == pytest.approx(vertical.first_peak()[0][0], rel=1e-12)
    reversing = mobility("mobility-shallow-horizontal", bit_depths_m=[5000.0])
    comparison = reversing.regime_comparison
    assert comparison.regime == "from_operation"
    assert np.allclose(comparison.mobility, lateral.mobility[0], rtol=1e-12)
    band = (f > 0.11) & (f < 0.15)
    assert np.max(reversing.mobility[0, band]) < 0.05 * np.max(lateral.mobility[0, band])
