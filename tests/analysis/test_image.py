"""Drillstring imaging (drillwave.analysis.image): the interface over the imaging methods.

Independent sources:

- a record made by convolving white noise with a known discrete impulse response, the input
  impedance of a string with one step of impedance ratio 2 and a free end:
  ``h = Z₁[δ₀ + 2Γ δ_k1 + 2(1 − Γ²)Γ_end δ_k2]``, Γ = 1/3 (Shor 2016 eq. 6.9 for a contrast of
  2), Γ_end = −1; its reflectors sit on whole samples, so the picks must land on them and the
  layer stripping must give back Γ and the ratio 2;
- the laboratory string of Shor (2016) §6.5.2 (drillwave's characteristics solver, in
  drillwave.imaging.synthetic): BHA top at 4500 m, bit at 5750 m; the issue's criterion is
  the resolution limit max(2cΔt, c/(2B)) ≈ 190 m at the §6.5.2 bandwidth of 8.5 Hz;
- the free–free beam of §6.5.1 (closed-form d'Alembert): length 7.2 m;
- hand formulas for the case's wave speed √(G/ρ) and impedance J_p √(Gρ).
"""

from __future__ import annotations

import csv
import json
import math

import numpy as np
import pytest
from scipy.signal import lfilter

from drillwave.analysis.image import image
from drillwave.analysis.image_inputs import check_duration, input_bandwidth_hz, string_sections
from drillwave.case import case_from_mapping
from drillwave.errors import InputError
from drillwave.imaging.record import record
from drillwave.imaging.synthetic_string import laboratory_string

FS = 125.0
C = 3200.0
GAMMA = 1.0 / 3.0  # contrast 2
STEP_LAG, END_LAG = 200, 300  # samples: 2560 m and 3840 m one-way at 3200 m/s, 125 Hz
STEP_M, END_M = C * STEP_LAG / FS / 2, C * END_LAG / FS / 2

# Within the resolution limit the issue asks for at the laboratory string's 8.5 Hz:
# c/(2B) = 3202.6 / 17 = 188 m, about 190 m.
LAB_TOLERANCE_M = 190.0


def _fir_record(n=25000, seed=3, source="<fir>"):
    rng = np.random.default_rng(seed)
    x = rng.standard_normal(n)
    h = np.zeros(END_LAG + 1)
    h[0], h[STEP_LAG], h[END_LAG] = 1.0, 2 * GAMMA, 2 * (1 - GAMMA**2) * -1.0
    y = lfilter(500.0 * h, [1.0], x)  # Z₁ = 500 N·m·s/rad
    truth = {"length_m": END_M, "wave_speed_m_s": C, "features_m": [STEP_M, END_M]}
    return record(np.arange(n) / FS, x, y, source=source, truth=truth)


@pytest.fixture(scope="module")
def fir():
    return _fir_record()


@pytest.fixture(scope="module")
def laboratory():
    return laboratory_string(duration_s=100.0, seed=1)


def _laboratory_case():
    """The laboratory string as a case: 5 in pipe to 4500 m, 6-3/4 in collars to 5750 m."""
    return case_from_mapping(
        {
            "name": "laboratory",
            "units": "si",
            "well": {"plan": {"type": "vertical", "total_depth": 6000}, "hole_diameter": "8.5 in"},
            "string": [
                {"kind": "drill_pipe", "length": 4500, "od": "5 in", "id": "4.276 in"},
                {"kind": "collar", "length": 1250, "od": "6.75 in", "id": "2.8125 in"},
                {"kind": "bit", "od": "8.5 in"},
            ],
            "material": {"shear_modulus": "80 GPa", "density": "7800 kg/m3"},
            "fluid": {"density": "1000 kg/m3"},
        }
    )


@pytest.mark.parametrize("method", ["transfer", "xcorr", "deconvolution", "map"])
def test_known_impulse_response_gives_back_the_reflectors_and_the_ratio(fir, method):
    result = image(fir, method=method)
    # the picks land on the reflectors' samples: within a tenth of a sample (1.28 m)
    assert result.features_m == pytest.approx([STEP_M, END_M], abs=1.3)
    step, end = result.features
    # noise-free, whole-sample echoes: Γ back to 3 % (H1/Welch leakage, AR whitening fit)
    assert step.reflection == pytest.approx(GAMMA, rel=0.03)
    assert step.impedance_ratio == pytest.approx(2.0, rel=0.03)
    assert end.label == "end (free)" and end.impedance_ratio is None
    assert end.reflection == pytest.approx(-1.0, abs=0.05)
    # the profile: 1 above the step, the ratio below it, held past the end
    z = result.impedance_relative
    assert np.all(z[result.distance_m < STEP_M - 1] == 1.0)
    assert z[-1] == pytest.approx(step.impedance_ratio)
    assert result.length_m == END_M


def test_laboratory_transfer_and_xcorr_find_the_bha_and_the_bit_in_100_s(laboratory):
    case = _laboratory_case()
    for method in ("transfer", "xcorr"):
        result = image(laboratory, method=method, case=case)
        assert result.wave_speed_m_s == pytest.approx(math.sqrt(80e9 / 7800), rel=1e-12)
        labels = [f.label for f in result.features]
        assert labels == ["collar top", "bit (string end, free: off bottom)"], method
        assert result.features_m == pytest.approx([4500.0, 5750.0], abs=LAB_TOLERANCE_M)
        assert result.features[0].impedance_ratio > 2.0  # up onto the collars
        assert result.features[1].reflection < 0  # a free bit: the torque echo flips
        assert result.case_label == "laboratory"


def test_summary_speaks_as_findings(laboratory):
    result = image(laboratory, method="transfer", case=_laboratory_case())
    first = result.summary().splitlines()[0]
    assert first.startswith("laboratory: collar top (impedance step ×")
    assert "bit (string end, free: off bottom) at 575" in first
    assert " m ± " in first
    feet = result.summary(units="oilfield").splitlines()[0]
    assert " ft ± " in feet


def test_json_keys_and_types(laboratory):
    result = image(laboratory, method="transfer")
    data = json.loads(json.dumps(result.to_json()))
    n = len(data["distance_m"])
    assert len(data["image"]) == n and len(data["impedance_relative"]) == n
    assert all(isinstance(v, float) for v in data["distance_m"] + data["image"])
    assert data["distance_m"][0] == 0.0 and data["image"][0] == pytest.approx(1.0)
    assert all(isinstance(v, float) for v in data["features_m"])
    assert len(data["feature_uncertainty_m"]) == len(data["features_m"])
    assert data["impedance_relative"][0] == 1.0
    for key in ("wave_speed_m_s", "resolution_m", "fs_hz", "duration_s", "bandwidth_hz"):
        assert isinstance(data[key], float), key
    assert data["method"] == "transfer"
    assert data["fs_hz"] == pytest.approx(125.0) and data["duration_s"] == pytest.approx(100.0)
    coherence = data["coherence"]
    assert 0.0 < coherence["mean_in_band"] <= 1.0 and coherence["n_averages"] >= 2
    assert set(data["transfer"]) == {"frequency_hz", "magnitude", "coherence"}
    assert data["truth"]["features_m"] == [4500.0, 5750.0]
    assert data["warnings"] == []
    frame = result.to_dataframe()
    assert list(frame.columns) == ["distance_m", "image", "impedance_relative"]
    assert frame.attrs["features_m"] == data["features_m"]


def test_invert_end_to_end_fast():
    rec = laboratory_string(duration_s=20.0, seed=2)
    result = image(rec, method="invert", n_cells=48)
    data = result.to_json()
    assert data["method"] == "invert"
    assert len(data["distance_m"]) == len(data["impedance_relative"]) == 48
    assert data["impedance_relative"][0] == pytest.approx(1.0)
    # the collar step is the inversion's largest; a 48-cell model of 5750 m has 120 m
    # cells: within the 190 m of the issue
    big = max(result.features, key=lambda f: f.impedance_ratio or 0.0)
    assert big.distance_m == pytest.approx(4500.0, abs=LAB_TOLERANCE_M)
    # the criterion on noise-free data: the collar/pipe ratio (6.93) within 20 %
    z, d = result.impedance_relative, result.distance_m
    below = np.median(z[(d > 4500.0 + LAB_TOLERANCE_M) & (d < 5750.0)])
    assert below / np.median(z[d < 4500.0]) == pytest.approx(6.93, rel=0.2)
    assert "relative_misfit" in data and isinstance(data["n_iterations"], int)


def test_map_of_a_hammer_blow_on_the_beam():
    result = image(synthetic="beam-axial", method="map")
    assert result.source == "<synthetic:beam-axial>"
    assert result.output_unit == "m/s"  # the acceleration, integrated: a mobility
    (end,) = result.features
    # the free end at 7.2 m within half the resolution (±0.18 m at the blow's 7 kHz band)
    assert end.distance_m == pytest.approx(7.2, abs=end.uncertainty_m)
    assert end.uncertainty_m == pytest.approx(0.5 * result.resolution_m)
    assert end.label == "end (free)" and end.reflection < 0


def test_file_with_oilfield_units_images_as_the_record(tmp_path, laboratory):
    path = tmp_path / "lab.csv"
    rpm, ftlbf = 2 * math.pi / 60, 1.3558179483314004
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["Time [s]", "Speed [rpm]", "Torque"])
        for row in zip(
            laboratory.time_s.tolist(),
            (laboratory.input / rpm).tolist(),
            (laboratory.output / ftlbf).tolist(),
            strict=True,
        ):
            w.writerow([repr(v) for v in row])
    from_file = image(
        path,
        units={"Torque": "ft*lbf"},
        wave_speed_m_s=3202.563,
        method="xcorr",
        max_distance_m=7000.0,
    )
    direct = image(laboratory, wave_speed_m_s=3202.563, method="xcorr", max_distance_m=7000.0)
    # the same samples to round-off (a factor and its inverse): the same image
    np.testing.assert_allclose(from_file.image, direct.image, rtol=1e-8, atol=1e-10)
    assert from_file.features_m == pytest.approx(direct.features_m, abs=1e-6)
    assert from_file.source == str(path) and from_file.input_unit == "rad/s"


def test_string_sections_by_hand():
    sections = string_sections(_laboratory_case())
    assert [s["label"] for s in sections] == ["drill_pipe", "collar"]
    inch = 0.0254
    polar = math.pi / 32 * ((5 * inch) ** 4 - (4.276 * inch) ** 4)
    assert sections[0]["impedance"] == pytest.approx(polar * math.sqrt(80e9 * 7800), rel=1e-12)
    assert sections[1]["top_m"] == 4500.0 and sections[1]["bottom_m"] == 5750.0
    collar = math.pi / 32 * ((6.75 * inch) ** 4 - (2.8125 * inch) ** 4)
    assert sections[1]["impedance_relative"] == pytest.approx(collar / polar, rel=1e-12)


def test_input_bandwidth_of_the_laboratory_noise(laboratory):
    # 0.1-2 s holds of ±2 rpm: a band of about 10 Hz (Shor 2016 §6.8); -30 dB of the peak
    assert input_bandwidth_hz(laboratory) == pytest.approx(10.0, rel=0.25)


# --- bad input -------------------------------------------------------------------------------


def test_record_shorter_than_two_travel_times(fir):
    short = record(fir.time_s[:250], fir.input[:250], fir.output[:250], source="short.csv")
    with pytest.raises(InputError) as info:
        image(short, wave_speed_m_s=C, max_distance_m=3840.0)
    assert info.value.parameter == "source"
    message = info.value.message
    assert "short.csv lasts 1.992 s" in message and "2L/c = 2.4 s" in message
    with pytest.raises(InputError, match="2L/c"):
        check_duration(short, C, 3840.0)
    check_duration(short, C, 1000.0)  # 0.625 s: long enough


@pytest.mark.parametrize(
    ("rows", "where", "start"),
    [
        ("jitter", "column time", "row 12: the time step"),
        ("gap", "column torque", "rows 21-23: missing values"),
    ],
)
def test_file_errors_name_the_column_and_row(tmp_path, rows, where, start):
    t = np.arange(200) / FS
    if rows == "jitter":
        t[10:] += 0.002
    lines = ["time [s],speed [rpm],torque [N.m]"]
    for k, v in enumerate(t.tolist()):
        torque = "" if rows == "gap" and 19 <= k < 22 else "1.0"
        lines.append(f"{v!r},{math.sin(k)!r},{torque}")
    path = tmp_path / "bad.csv"
    path.write_text("\n".join(lines))
    with pytest.raises(InputError) as info:
        image(path, wave_speed_m_s=C, max_distance_m=100.0)
    assert info.value.file == str(path) and info.value.where == where
    assert info.value.message.startswith(start)


def test_missing_column_through_image(tmp_path):
    path = tmp_path / "four.csv"
    path.write_text("time,a,b,c\n" + "\n".join(f"{k / FS},{k},{k},{k}" for k in range(40)))
    with pytest.raises(InputError) as info:
        image(path, input="speed", output="c", wave_speed_m_s=C)
    assert info.value.where == "column speed"
    assert "the columns are 1: time, 2: a, 3: b, 4: c" in info.value.message


@pytest.mark.parametrize(
    ("kwargs", "parameter"),
    [
        ({"method": "radar"}, "method"),
        ({"synthetic": "laboratory"}, "synthetic"),  # with a source too
        ({"input": 2}, "input"),  # file options with a Record
        ({"wave_speed_m_s": -1.0}, "wave_speed_m_s"),
        ({"max_distance_m": 0.0}, "max_distance_m"),
        ({"n_cells": 10}, "n_cells"),  # not with transfer
        ({"nperseg": 64, "method": "xcorr"}, "nperseg"),
        ({"inertia_kg_m2": -5.0}, "inertia_kg_m2"),
        ({"max_distance_m": 1e-3}, "max_distance_m"),  # not four samples of travel
        ({"wave_speed_m_s": 1e300}, "wave_speed_m_s"),
    ],
)
def test_bad_arguments_name_the_parameter(fir, kwargs, parameter):
    with pytest.raises(InputError) as info:
        image(fir, **kwargs)
    assert info.value.parameter == parameter


def test_no_source_no_speed_unknown_synthetic(fir):
    with pytest.raises(InputError) as info:
        image()
    assert info.value.parameter == "source"
    with pytest.raises(InputError) as info:
        image(synthetic="sonar")
    assert info.value.parameter == "synthetic" and "laboratory" in info.value.message
    bare = record(fir.time_s, fir.input, fir.output, source="bare")  # no truth: no speed
    with pytest.raises(InputError) as info:
        image(bare)
    assert info.value.parameter == "wave_speed_m_s"


def test_figures(fir):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    transfer = image(fir, method="transfer")
    fig = transfer.plot()
    assert len(fig.axes) == 4  # image, impedance, |H|, coherence
    labels = [ax.get_xlabel() for ax in fig.axes]  # row by row: image, |H|, impedance, γ²
    assert "one-way distance" in labels[2] and "frequency" in labels[3]
    plt.close(fig)
    fig = image(fir, method="xcorr").plot(units="oilfield")
    assert len(fig.axes) == 2 and "[ft]" in fig.axes[1].get_xlabel()
    plt.close(fig)
    _, axes = plt.subplots(1, 2)
    with pytest.raises(InputError) as info:
        transfer.plot(ax=axes)
    assert info.value.parameter == "ax"
    plt.close("all")


def test_echoes_weaker_than_the_floor_are_not_reported():
    # one echo of 1 % of the direct arrival (Γ = 0.005) and one of 10 %: only the second is
    # reported (the floor MIN_ECHO is 2 %), its Γ = 0.05 back within 5 % (H1's bias from the
    # Hann window's taper over a segment: measured -2 to -4 % on these records)
    rng = np.random.default_rng(4)
    x = rng.standard_normal(25000)
    h = np.zeros(END_LAG + 1)
    h[0], h[STEP_LAG], h[END_LAG] = 1.0, 0.01, 0.1
    rec = record(
        np.arange(x.size) / FS,
        x,
        lfilter(h, [1.0], x),
        source="<weak>",
        truth={"wave_speed_m_s": C},
    )
    result = image(rec, method="transfer", max_distance_m=4000.0)
    (only,) = result.features
    assert only.distance_m == pytest.approx(END_M, abs=1.3)
    assert only.reflection == pytest.approx(0.05, rel=0.05)
    quiet = record(
        rec.time_s,
        x,
        lfilter(h[: STEP_LAG + 1], [1.0], x),
        source="<quiet>",
        truth={"wave_speed_m_s": C},
    )
    assert (
        image(quiet, method="transfer", max_distance_m=4000.0)
        .summary()
        .startswith("no reflector stands out")
    )


def test_constant_signals_are_refused(fir):
    for swap in ("input", "output"):
        values = {"input": fir.input, "output": fir.output, swap: np.ones(fir.time_s.size)}
        flat = record(fir.time_s, values["input"], values["output"], source="flat", truth=fir.truth)
        with pytest.raises(InputError) as info:
            image(flat, method="map")
        assert info.value.parameter == "source"
        assert info.value.message == f"the {swap} of flat is constant: there is no wave to image"


def test_flexural_beam_by_dispersion_compensation():
    # the Euler-Bernoulli beam, sensor 1.5 cm from the struck end: the far end 7.185 m away;
    # within half the compensated band's resolution (0.196 m)
    result = image(synthetic="beam-flexural", method="flexural")
    end = result.features[-1]
    assert end.distance_m == pytest.approx(7.185, abs=0.5 * result.resolution_m)
    assert result.resolution_m == pytest.approx(0.196, abs=0.001)
    assert end.label == "end" and end.impedance_ratio is None
    assert np.all(result.impedance_relative == 1.0)
    assert result.wave_speed_m_s == pytest.approx(2 * 2444.6, rel=1e-3)  # group = 2 x phase
    with pytest.raises(InputError) as info:
        image(_fir_record(n=2000), method="flexural", max_distance_m=500.0)
    assert info.value.parameter == "case"  # no beam properties


def test_rig_start_up_with_the_bit_stuck_by_deconvolution():
    # the synthetic rig start-up (3200 m string, BHA top at 3020 m, bit stuck; the drive's
    # torque less J dΩ/dt, done by image itself from the record's truth), deconvolved from
    # rest over every lag. The criteria: the string length within 2 % (64 m), the BHA
    # top within 10 % (302 m); the stuck bit's echo is a torque reflection of +1 (fixed)
    from drillwave.imaging.synthetic_rig import rig

    result = image(rig("startup"), method="deconvolution")
    end = result.features[-1]
    assert end.label == "end (fixed)" and end.reflection > 0
    assert end.distance_m == pytest.approx(3200.0, rel=0.02)
    assert min(abs(f.distance_m - 3020.0) for f in result.features[:-1]) <= 302.0


@pytest.mark.parametrize(
    ("name", "method"),
    [
        ("laboratory", "transfer"),
        ("beam-axial", "map"),
        ("beam-flexural", "flexural"),
        ("rig-noise", "transfer"),
        ("rig-square", "transfer"),
        ("rig-startup", "deconvolution"),
    ],
)
def test_every_synthetic_is_imaged_right_with_the_default_method(name, method):
    """Each synthetic experiment, imaged with no method asked for, gets the method made for it
    (default_method) and a pick within the resolution limit of every reflector its truth
    holds (the laboratory string's truth 4500/5750 m, the beam's end, the rig's section tops
    and bit). The bound is the larger of the reported resolution and 2cΔt (one-way), as the
    issue's must-holds state it. rig-square also shows one spurious pick (753 m), not
    asserted against; rig-startup three (2210-2456 m) from the inertia correction's error at
    the ramp corners, and of its truth only the BHA top and the bit are asked for (the issue's
    start-up must-hold): the weak HWDP step (×1.87) at 2880 m is not found from the drive's
    torque."""
    import drillwave as dw

    result = dw.image(synthetic=name)
    assert result.method == method
    truth = np.asarray(result.truth["features_m"], dtype=float)
    if name == "rig-startup":
        truth = np.asarray([result.truth["bha_top_m"], result.truth["length_m"]], dtype=float)
    found = np.asarray(result.features_m, dtype=float)
    bound = max(result.resolution_m, 2.0 * result.wave_speed_m_s / result.fs_hz)
    assert found.size >= 1
    for target in truth:
        assert np.min(np.abs(found - target)) <= bound, (name, target, found, bound)
