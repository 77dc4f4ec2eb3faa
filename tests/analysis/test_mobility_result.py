"""The mobility result and its entry points: the JSON of the verb table, the long DataFrame,
the summary (the damping assumed and the other Coulomb regime), the figures, the command line,
and the errors that name the argument.

Sources: the verb table's JSON keys (``frequency_hz``, ``bit_depth_m``,
``mobility_rad_per_nm_s``: one row per depth); exact unit definitions (1 ft = 0.3048 m,
1 ft·lbf = 1.3558179483314004 N·m); the peak finder checked on a closed-form resonance.
"""

from __future__ import annotations

import json

import matplotlib
import numpy as np
import pytest

import drillwave as dw
from drillwave.analysis.mobility import (
    default_mobility_depths_m,
    mobility,
    mobility_frequencies,
    mobility_peaks,
)
from drillwave.case import load_case
from drillwave.cli.command import main
from drillwave.errors import InputError

matplotlib.use("Agg")

DEPTHS = [2000.0, 3000.0, 4000.0, 5000.0]


@pytest.fixture(scope="module")
def result():
    return mobility("mobility-s-vertical", bit_depths_m=DEPTHS, n_frequencies=400)


def test_json_has_the_verb_tables_keys_one_row_per_depth(result):
    # Source: the verb table: {"frequency_hz", "bit_depth_m", "mobility_rad_per_nm_s":
    # [[...] one row per depth]}; plain JSON (no NaN).
    data = result.to_json()
    text = json.dumps(data, allow_nan=False)
    assert json.loads(text)["bit_depth_m"] == DEPTHS
    rows = data["mobility_rad_per_nm_s"]
    assert len(rows) == 4 and all(len(r) == len(data["frequency_hz"]) == 400 for r in rows)
    assert data["controller"] == "stiff" and data["top"] == "top_drive"
    assert data["coulomb_regime"] == "reversing"
    assert data["regime_comparison"]["coulomb_regime"] == "from_operation"
    assert data["regime_comparison"]["bit_depth_m"] == 5000.0
    assert data["peaks"][0]["bit_depth_m"] == 2000.0
    assert data["warnings"] == []
    assert np.all(np.asarray(rows) > 0)


def test_dataframe_is_long_with_the_json_values(result):
    frame = result.to_dataframe()
    assert list(frame.columns) == ["bit_depth_m", "frequency_hz", "mobility_rad_per_nm_s"]
    assert len(frame) == 4 * 400
    row = frame[frame.bit_depth_m == 3000.0].mobility_rad_per_nm_s.to_numpy()
    assert np.allclose(row, result.to_json()["mobility_rad_per_nm_s"][1], rtol=1e-15)


def test_summary_states_the_damping_the_regime_and_the_peaks(result):
    text = result.summary()
    assert text.startswith("mobility-s-vertical: drillstring mobility")
    assert "controller 'stiff' (pi)" in text
    assert "Coulomb (reversing" in text and "Coulomb regime: reversing" in text
    assert "with from_operation (from operation: rotating 60 rpm" in text
    for depth in ("2000 m:", "3000 m:", "4000 m:", "5000 m:"):
        assert depth in text
    # oilfield: depths in ft, the mobility per ft·lbf (1.3558 times the value per N·m)
    oil = result.summary("oilfield")
    assert "6561.68 ft:" in oil and "rad/(ft·lbf·s)" in oil
    f, y = result.peaks()[0][0]
    assert f"{y * 1.3558179483314004:.2e}" in oil


def test_the_summary_says_when_there_is_no_wall_contact():
    vertical = mobility("mobility-vertical", bit_depths_m=[3000.0], n_frequencies=200)
    assert "Coulomb none here" in vertical.summary()
    assert vertical.damping_sources == ("loss factor", "mud", "top damper")


def test_peaks_of_a_closed_form_resonance():
    # Source: |Y| = 1/|1 - (f/f0)² + 2iζ f/f0| has its maximum at f0 √(1 - 2ζ²) with height
    # 1/(2ζ √(1 - ζ²)); on a geometric grid of 0.28 % steps the parabola in (log f, log |Y|)
    # finds the frequency within 1e-4 and the height within 1e-3 relative (ζ = 0.01 spans 7
    # steps at half power; the parabola leaves out the quartic term of log |Y| about the top,
    # measured 1.1e-4 of the height here).
    f = np.geomspace(0.02, 5.0, 2000)
    f0, zeta = 0.7, 0.01
    y = 1.0 / np.abs(1 - (f / f0) ** 2 + 2j * zeta * f / f0)
    ((fp, yp),) = mobility_peaks(f, y)
    assert fp == pytest.approx(f0 * np.sqrt(1 - 2 * zeta**2), rel=1e-4)
    assert yp == pytest.approx(1 / (2 * zeta * np.sqrt(1 - zeta**2)), rel=1e-3)
    assert mobility_peaks(f, np.ones_like(f)) == ()


def test_figures(result, tmp_path):
    fig = result.plot()
    assert len(fig.axes) == 3
    assert fig.axes[1].get_yscale() == "log" and fig.axes[2].get_yscale() == "linear"
    assert len(fig.axes[1].lines) == 4  # 2000, 3000, 4000, 5000 m
    spectrogram = result.plot(kind="spectrogram", units="oilfield")
    assert "bit depth [ft]" in spectrogram.axes[1].get_ylabel()
    from drillwave.plot.mobility import plot_wells

    others = [mobility(n, bit_depths_m=[3000.0], n_frequencies=200) for n in ("mobility-vertical",)]
    wells = plot_wells([result, *others], 3000.0)
    assert len(wells.axes[1].lines) == 2
    wells.savefig(tmp_path / "wells.png")
    from drillwave.plot.mobility import plot_spectrograms

    stacked = plot_spectrograms([result, result])
    assert len(stacked.axes) == 5  # two wells, two maps, one colour bar
    with pytest.raises(InputError) as info:
        plot_spectrograms(others)
    assert info.value.parameter == "results"
    with pytest.raises(InputError) as info:
        plot_wells([result], 3300.0)
    assert info.value.parameter == "bit_depth_m"
    with pytest.raises(InputError) as info:
        result.plot(kind="waterfall")
    assert info.value.parameter == "kind"
    with pytest.raises(InputError) as info:
        result.plot(kind="spectrogram", depths_m=[3000.0])
    assert info.value.parameter == "depths_m"


def test_frequency_grids():
    f = mobility_frequencies()
    assert f.size == 2000 and f[0] == pytest.approx(0.02) and f[-1] == pytest.approx(5.0)
    assert np.allclose(f[1:] / f[:-1], (5.0 / 0.02) ** (1 / 1999))
    linear = mobility_frequencies(0.1, 1.0, df_hz=0.01)
    assert linear.size == 91 and np.allclose(np.diff(linear), 0.01)


def test_default_depths_lengthen_the_string_from_a_fifth_of_the_depth():
    depths = default_mobility_depths_m(load_case("mobility-vertical"))
    assert depths.size == 81 and depths[0] == 1000.0 and depths[-1] == 5000.0


@pytest.mark.parametrize(
    ("kwargs", "parameter"),
    [
        ({"fmin_hz": 0.0}, "fmin_hz"),
        ({"fmin_hz": 2.0, "fmax_hz": 1.0}, "fmax_hz"),
        ({"df_hz": 0.01, "n_frequencies": 10}, "n_frequencies"),
        ({"n_frequencies": 1}, "n_frequencies"),
        ({"df_hz": 1e-9}, "df_hz"),
        ({"bit_depths_m": [6000.0]}, "bit_depths_m"),
        ({"top": "rig"}, "top"),
        ({"top": "fixed", "controller": "stiff"}, "controller"),
        ({"controller": "nope"}, "controller"),
        ({"coulomb_regime": "sometimes"}, "coulomb_regime"),
        ({"compare_regime": "yes"}, "compare_regime"),
    ],
)
def test_bad_arguments_name_the_parameter(kwargs, parameter):
    with pytest.raises(InputError) as info:
        dw.mobility("mobility-vertical", **kwargs)
    assert info.value.parameter == parameter
    assert "--" not in str(info.value)


def test_a_case_without_controllers_needs_a_fixed_or_free_top():
    with pytest.raises(InputError) as info:
        dw.mobility("vibounce")
    assert "controllers" in str(info.value) and "top='fixed'" in str(info.value)
    fixed = dw.mobility("vibounce", top="fixed", bit_depths_m=[2000.0], n_frequencies=100)
    assert fixed.top == "fixed" and fixed.controller is None
    assert "top fixed" in fixed.summary()


def test_command_line_json_and_figure(capsys, tmp_path):
    figure = tmp_path / "mobility.png"
    code = main(
        [
            "mobility",
            "mobility-deep-horizontal",
            "--bit-depths",
            "4000,5000",
            "--fmax",
            "2",
            "--df",
            "0.01",
            "--controller",
            "tuned-3000",
            "--json",
            "-o",
            str(figure),
        ]
    )
    out = capsys.readouterr().out
    assert code == 0
    data = json.loads(out)
    assert data["bit_depth_m"] == [4000.0, 5000.0] and data["controller"] == "tuned-3000"
    assert data["frequency_hz"][-1] == pytest.approx(2.0)
    assert figure.exists()
    code = main(["mobility", "mobility-vertical", "--top", "free", "--controller", "stiff"])
    err = capsys.readouterr().err
    assert code == 2 and err.startswith("error:") and "--controller" in err


def test_an_undamped_string_warns():
    # Source: with no loss factor, no viscous, mud or Coulomb damping and a fixed top nothing
    # dissipates energy: the peaks are unbounded and their heights depend on the grid.
    case = load_case("mobility-vertical").replace(
        material={"loss_factor": 0.0},
        damping={"mud": False, "coulomb": False},
    )
    r = dw.mobility(case, bit_depths_m=[2000.0], top="fixed", n_frequencies=333)
    assert len(r.warnings) == 1 and "no damping at all in the torsional motion" in r.warnings[0]
    assert r.to_json()["warnings"] == list(r.warnings)
    assert r.coulomb_regime is None and r.regime_comparison is None
