"""The stick-slip envelope: the frequency-domain prediction against closed forms (one inertia on a
damped spring; two inertias with a PI top drive; the √(a/b) boundary of an undamped string on a
rigid top), the time-domain half against stick_slip_map, the result protocol and bad input."""

import json

import numpy as np
import pytest

import drillwave as dw
from drillwave.analysis.envelope import (
    ClosedLoop,
    bit_damping,
    predict_stick_slip,
    stick_slip_envelope,
)
from drillwave.analysis.metrics import RPM
from drillwave.analysis.stickslip_map import stick_slip_map
from drillwave.errors import InputError
from drillwave.model import build_model
from drillwave.time.bit import BitLaw
from drillwave.time.lumped import lumped_model
from drillwave.time.lumped_system import LumpedModel

KLBF = 4448.2216152605


@pytest.fixture(scope="module")
def case():
    return dw.load_case("stickslip").replace(
        bit_rock={"reference_wob": "20 klbf"}, operation={"wob": "20 klbf"}
    )


def _chain(inertia, stiffness, damping, top_fixed):
    """A hand-made chain: lumps ``inertia`` joined by springs ``stiffness`` with dashpots
    ``damping`` (the first spring to the support when ``top_fixed``)."""
    inertia = np.asarray(inertia, dtype=float)
    n = inertia.size
    return LumpedModel(
        motion="torsional",
        inertia=inertia,
        spring_stiffness=np.asarray(stiffness, dtype=float),
        spring_damping=np.asarray(damping, dtype=float),
        ground_stiffness=np.zeros(n),
        ground_damping=np.zeros(n),
        node_md_m=np.arange(1.0, n + 1.0),
        node_index=np.arange(1, n + 1),
        chain_md_m=np.arange(0.0, n + 1.0) if top_fixed else np.arange(1.0, n + 1.0),
        top_fixed=top_fixed,
        bit_fixed=False,
        top_support_inertia=0.0,
        bit_support_inertia=0.0,
        top_support_damping=0.0,
        bit_support_damping=0.0,
        damping_frequency_hz=1.0,
        top_kind="fixed" if top_fixed else "free",
        bit_kind="free",
    )


@pytest.mark.parametrize("bit_d", [-30.0, -12.0, -9.0, 0.0, 25.0])
def test_one_inertia_on_a_damped_spring_grows_as_the_closed_form(bit_d):
    """Closed form: J s² + (c + d) s + k = 0 has Re s = −(c + d)/(2J) when underdamped
    (J = 100 kg·m², k = 4e4 N·m/rad, c = 10 N·m·s/rad: ζ ≤ 0.01). The root search is Newton's
    method polished to 1e-10 of |s| = 20 rad/s: growth within 1e-7 1/s, and its sign flips at
    d = −c."""
    j, k, c = 100.0, 4e4, 10.0
    loop = ClosedLoop.from_lumped(_chain([j], [k], [c], top_fixed=True))
    growth, frequency = loop.growth(np.array([bit_d]), max_frequency_hz=10.0)
    expected = -(c + bit_d) / (2 * j)
    assert growth[0] == pytest.approx(expected, abs=1e-7)
    assert np.sign(growth[0]) == np.sign(expected) or expected == 0
    omega_d = np.sqrt(k / j - expected**2)
    assert frequency[0] == pytest.approx(omega_d / (2 * np.pi), rel=1e-8)


def test_two_inertias_with_a_pi_top_drive_match_the_characteristic_polynomial():
    """Closed form: top lump J1 with a PI top drive of inertia I (Y = I s + kp + ki/s, no
    delays), a spring k with dashpot c to the bit lump J2 with the bit damper d:
    ((J1 + I) s² + (c + kp) s + k + ki)(J2 s² + (c + d) s + k) − (c s + k)² = 0 (numpy.roots).
    Tolerance 1e-6 1/s on the largest real part: Newton converges to 1e-10 of |s|."""
    j1, j2, inertia, k, c, kp, ki = 5.0, 80.0, 1200.0, 3e4, 20.0, 850.0, 1061.65

    def impedance(s):
        return inertia * s + kp + ki / s

    loop = ClosedLoop.from_lumped(_chain([j1, j2], [k], [c], top_fixed=False), impedance)
    for bit_d in (-200.0, -60.0, 0.0, 300.0):
        first = np.poly1d([j1 + inertia, c + kp, k + ki])
        second = np.poly1d([j2, c + bit_d, k])
        roots = np.roots((first * second - np.poly1d([c, k]) ** 2).coeffs)
        growth, _ = loop.growth(np.array([bit_d]), max_frequency_hz=20.0)
        assert growth[0] == pytest.approx(roots.real.max(), abs=1e-6)


def test_rigid_top_undamped_string_loses_stability_at_root_a_over_b(case):
    """Closed form: with the top held and no damping in the string, the only damping is the bit's
    d = b − a/Ω², so a mode grows exactly below Ω = √(a/b) (Shor 2016 eq. 5.17; 1.826 rad/s
    for Table 5.3). The growth rate crosses zero linearly in d; bisection on it (40 steps) puts
    the boundary within 1e-6 of √(a/b) (the eigen-solution's noise of ~1e-12 1/s over a slope
    of ~1e-3 1/s per N·m·s/rad)."""
    model = build_model(case, motion="torsional", top="fixed", bit="free")
    chain = lumped_model(model, 40, bit_inertia=100.0)
    undamped = type(chain)(
        **{
            **chain.__dict__,
            "spring_damping": np.zeros_like(chain.spring_damping),
            "ground_damping": np.zeros_like(chain.ground_damping),
        }
    )
    loop = ClosedLoop.from_lumped(undamped)
    law = BitLaw.table_5_3(cutoff_speed_rad_s=0.01)
    critical = np.sqrt(law.a / law.b)

    def growth(speed):
        return loop.growth(bit_damping(law, np.array([speed])), 5.0)[0][0]

    assert growth(0.95 * critical) > 0 > growth(1.05 * critical)
    low, high = 0.95 * critical, 1.05 * critical
    for _ in range(40):
        mid = 0.5 * (low + high)
        low, high = (mid, high) if growth(mid) > 0 else (low, mid)
    assert 0.5 * (low + high) == pytest.approx(critical, rel=1e-6)


def test_damped_string_on_the_case_boundary_just_below_root_a_over_b(case):
    """Physics: the string's own (light) damping has to be overcome by a negative bit damper, so
    with the top held ('ideal') the predicted boundary lies just below √(a/b) = 17.4 rpm at every
    WOB: stick-slip predicted at 12 rpm, none from 19 rpm up (a grid bracketing it)."""
    rpms = np.array([12.0, 16.0, 19.0, 60.0]) * RPM
    result = predict_stick_slip(case, rpms, np.array([10.0, 40.0]) * KLBF, controller="ideal")
    assert result.stick_slip[:, 0].all() and not result.stick_slip[:, 2:].any()
    # the first mode grows: the fixed-free mode with the BHA, ~0.22 Hz (stickslip.yaml's comment)
    assert result.frequency_hz[0, 0] == pytest.approx(0.225, abs=0.01)


def test_time_domain_half_is_stick_slip_map(case):
    """Agreement: each controller's time-domain map is the one stick_slip_map gives alone (same
    runs, bit-for-bit), and the agreement share counts the points where the verdicts match."""
    rpms, wobs = np.array([40.0, 120.0]) * RPM, np.array([10.0, 30.0]) * KLBF
    envelope = stick_slip_envelope(case, rpms, wobs, controllers="stiff", duration_s=8)
    alone = stick_slip_map(case, rpms, wobs, controller="stiff", duration_s=8)
    np.testing.assert_array_equal(envelope.maps[0].stick_slip_index, alone.stick_slip_index)
    time_domain = ~(alone.stick_slip_index <= 0.5)
    expected = np.mean(time_domain == envelope.predictions[0].stick_slip)
    assert envelope.agreement()[0] == pytest.approx(expected)
    predicted = predict_stick_slip(case, rpms, wobs, controller="stiff")
    np.testing.assert_array_equal(
        predicted.growth_rate_1_s, envelope.predictions[0].growth_rate_1_s
    )


def test_outputs_follow_the_protocol(case):
    """Result protocol: JSON serialisable with both halves per controller, a long frame of
    controllers × points, a summary that states what the prediction cannot see, one panel per
    controller."""
    import matplotlib

    matplotlib.use("Agg")
    result = stick_slip_envelope(
        case,
        np.array([10.0, 60.0, 120.0]) * RPM,
        np.array([10.0, 30.0]) * KLBF,
        controllers=["stiff", "tuned"],
        duration_s=6,
    )
    data = json.loads(json.dumps(result.to_json()))
    assert [c["controller"] for c in data["controllers"]] == ["stiff", "tuned"]
    assert len(data["controllers"][0]["prediction"]["growth_rate_1_s"]) == 2
    frame = result.to_dataframe()
    assert len(frame) == 12 and set(frame["controller"]) == {"stiff", "tuned"}
    text = result.summary()
    assert "sub-critical" in text and "agree at" in text
    fig = result.plot()
    assert len([a for a in fig.axes if a.get_visible() and a.get_title()]) == 2
    alone = result.predictions[0]
    assert len(alone.to_dataframe()) == 6 and "stable from" in alone.summary()
    json.dumps(alone.to_json())
    alone.plot(units="si")


def test_bit_damping_is_the_slope_of_the_law():
    """Closed form: d/dΩ of wob_scale·(a/Ω + bΩ + c) is wob_scale·(b − a/Ω²), checked against a
    central difference (step 1e-6 rad/s: round-off ~ 6800 N·m × 1e-16 / 1e-6 ≈ 1e-6 N·m·s/rad,
    truncation ~ a h²/Ω⁴ < 1e-9; tolerance 1e-4 absolute); zero in the stick band."""
    law = BitLaw.table_5_3(cutoff_speed_rad_s=0.01, wob_scale=1.7)
    for speed in (0.5, 1.826, 6.0):
        h = 1e-6
        slope = (law.torque(speed + h) - law.torque(speed - h)) / (2 * h)
        assert float(bit_damping(law, speed)) == pytest.approx(slope, abs=1e-4)
    assert float(bit_damping(law, 0.005)) == 0.0


@pytest.mark.parametrize(
    "kwargs, parameter",
    [
        ({"controllers": ["nope"]}, "controller"),
        ({"controllers": ["stiff", "stiff"]}, "controllers"),
        ({"controllers": [3]}, "controllers"),
        ({"n_dof": 1}, "n_dof"),
        ({"max_frequency_hz": 0.0}, "max_frequency_hz"),
        ({"duration_s": -1.0}, "duration_s"),
    ],
)
def test_bad_input_names_the_argument(case, kwargs, parameter):
    """Bad input raises InputError naming the argument, before any run."""
    args = {"controllers": ["stiff"], **kwargs}
    with pytest.raises(InputError) as info:
        stick_slip_envelope(case, [6.0], [1e5], **args)
    assert info.value.parameter == parameter


def test_bad_grid_and_closed_loop_misuse(case):
    """A decreasing grid, a case without bit law, a top impedance on a held top (and none on a
    free top) are refused, naming what is wrong."""
    with pytest.raises(InputError) as info:
        predict_stick_slip(case, [6.0, 3.0], [1e5], controller="stiff")
    assert info.value.parameter == "rpm_values_rad_s"
    with pytest.raises(InputError):
        predict_stick_slip(dw.load_case("vibounce"), [6.0], [1e5])
    with pytest.raises(InputError) as info:
        ClosedLoop.from_lumped(_chain([1.0], [1.0], [0.0], top_fixed=True), lambda s: s)
    assert info.value.parameter == "top_impedance"
    with pytest.raises(InputError) as info:
        ClosedLoop.from_lumped(_chain([1.0, 1.0], [1.0], [0.0], top_fixed=False))
    assert info.value.parameter == "top_impedance"


@pytest.mark.parametrize("controller", ["tuned-off-bottom", "matching-25", "second-order"])
def test_continuation_finds_the_roots_a_fresh_search_finds(case, controller):
    """Self-consistency of the root search: the growth rate on a grid (roots followed along RPM)
    equals a fresh search at each point alone, and a brute-force search (Newton from a 31 × 81
    lattice of seeds over −1 ≤ Re s ≤ 0.5, 0 ≤ Im s ≤ 8 1/s, the band of the stick-slip modes)
    finds no root growing faster. These controllers bring a slow mode of the PI next to the
    first string mode (two roots near 1.3 rad/s), where a continuation can lose one. Tolerance
    1e-9 1/s: both converge Newton to 1e-10 of |s|."""
    rpms = np.array([10.0, 14.0, 30.0, 90.0]) * RPM
    wobs = np.array([20.0, 40.0]) * KLBF
    grid = predict_stick_slip(case, rpms, wobs, controller=controller)
    for i, wob in enumerate(wobs):
        for j, rpm in enumerate(rpms):
            alone = predict_stick_slip(case, [rpm], [wob], controller=controller)
            assert grid.growth_rate_1_s[i, j] == pytest.approx(
                alone.growth_rate_1_s[0, 0], abs=1e-9
            )
    from drillwave.analysis.envelope import top_impedance
    from drillwave.time.characteristics import first_mode_hz

    model = build_model(
        case.replace(operation={"wob": "40 klbf"}), motion="torsional", top="free", bit="free"
    )
    chain = lumped_model(
        model,
        40,
        bit_inertia=100.0,
        damping_frequency_hz=first_mode_hz(build_model(case, motion="torsional")),
    )
    loop = ClosedLoop.from_lumped(chain, top_impedance(case, controller))
    d = grid.bit_damping_n_m_s[1, 0]
    re, im = np.meshgrid(np.linspace(-1.0, 0.5, 31), np.linspace(0.05, 8.0, 81))
    with np.errstate(all="ignore"):
        roots, ok = loop._polish((re + 1j * im).ravel(), d)
    assert roots[ok].real.max() <= grid.growth_rate_1_s[1, 0] + 1e-9


@pytest.mark.parametrize("controller", ["stiff", "tuned", "second-order"])
def test_prediction_matches_python_control_closed_loop_poles(case, controller):
    """python-control: the same chain with the quill inertia on its top lump, closed by the
    controller's P_ω(s) (its delays by 2nd-order Padé, ``Controller.to_tf``) at the top and the
    static bit damper d at the bit (``control.feedback``); the largest real part of its poles
    below 5 Hz against the prediction's. The Padé phase error below 8 rad/s on the 2 ms sensor
    delay is ~(ωτ)⁵/7200 < 1e-12 (higher orders give the same poles until the companion form of
    a 6th-order Padé, coefficients over 17 decades, spoils the eigenvalues); tolerance 1e-6 1/s
    over the eigenvalue round-off of the 80-state loop."""
    control = pytest.importorskip("control")
    from drillwave.control.controllers import Controller
    from drillwave.time.characteristics import first_mode_hz

    chosen = Controller.from_case(case, controller)
    model = build_model(case, motion="torsional", top="free", bit="free")
    damping_hz = first_mode_hz(build_model(case, motion="torsional"))
    chain = lumped_model(
        model,
        40,
        top_inertia=case.top_drive.quill_inertia_kg_m2,
        bit_inertia=100.0,
        damping_frequency_hz=damping_hz,
    )
    a, b, c, d = chain.state_space(
        inputs=["top_torque", "bit_torque"], outputs=["top_speed", "bit_speed"]
    )
    plant = control.ss(a, b, c, d)
    top = control.ss(chosen.to_tf(2))
    rpm = 12.0 * RPM
    law = BitLaw.from_case(case, case.operation.wob)
    bit_d = float(bit_damping(law, rpm))
    loop = control.feedback(plant, control.append(top, control.ss([], [], [], [[bit_d]])))
    poles = loop.poles()
    poles = poles[np.abs(poles.imag) <= 2 * np.pi * 5.0]
    predicted = predict_stick_slip(case, [rpm], [case.operation.wob], controller=controller)
    assert predicted.growth_rate_1_s[0, 0] == pytest.approx(poles.real.max(), abs=1e-6)
