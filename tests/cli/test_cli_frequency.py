"""Command line of the frequency-domain analyses (docs/interface.md shapes and the issue's figures).

- ``bounce vibounce --json``: at least 100 RPM points and 3 phase curves (Shor 2016 Fig. 4.7).
- ``aot CASE --json``: a map of at least 20 × 20 whose fractions lie in [0, 1] and never fall
  when the AOT force rises (linear response at fixed equivalent damping).
- bad input: exit 2 with one ``error:`` line naming the field or option.
"""

import json
import textwrap

import numpy as np
import pytest

from drillwave.cli import main


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_bounce_json_contract(capsys):
    code, out, _ = run(capsys, "bounce", "vibounce", "--json")
    assert code == 0
    data = json.loads(out)
    assert len(data["rpm"]) >= 100
    assert len(data["phase_deg"]) >= 3
    for curve in data["phase_deg"].values():
        assert len(curve) == len(data["rpm"])
    for lo, hi in data["unsafe_rpm"]:
        assert data["rpm"][0] <= lo <= hi <= data["rpm"][-1]


def test_modes_json_is_ascending(capsys):
    code, out, _ = run(capsys, "modes", "vibounce", "--motion", "torsional", "--json")
    assert code == 0
    freqs = json.loads(out)["frequencies_hz"]
    assert len(freqs) == 5 and np.all(np.diff(freqs) > 0)


def test_aot_json_contract_and_monotone_in_force(capsys):
    code, out, _ = run(capsys, "aot", "horizontal-aot", "--json")
    assert code == 0
    data = json.loads(out)
    fraction = np.asarray(data["dynamic_fraction"])
    assert fraction.shape == (len(data["bit_depth_m"]), len(data["aot_distance_m"]))
    assert fraction.shape[0] >= 20 and fraction.shape[1] >= 20
    assert np.all((fraction >= 0) & (fraction <= 1))
    assert len(data["best_distance_m"]) == fraction.shape[0]
    common = [
        "aot",
        "horizontal-aot",
        "--json",
        "--bit-depths",
        "8000,10000",
        "--aot-distances",
        "300,900,2000,3500",
    ]
    low = np.asarray(json.loads(run(capsys, *common, "--force", "2000")[1])["dynamic_fraction"])
    high = np.asarray(json.loads(run(capsys, *common, "--force", "8000")[1])["dynamic_fraction"])
    assert np.all(high >= low) and np.any(high > low)


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["spectra", "vibounce", "--sensor-md", "99999"], "--sensor-md"),
        (["aot", "horizontal-aot", "--aot-distances", "10"], "--aot-distances"),
        (["aot", "horizontal-aot", "--aot-distances", "40000"], "--aot-distances"),
        (
            [
                "attenuation",
                "horizontal-aot",
                "--upper-sensor",
                "900",
                "--lower-sensor",
                "100",
                "--frequency",
                "0",
            ],
            "--frequency",
        ),
        (["aot", "horizontal-aot", "--force", "-5"], "--force"),
        (["bounce", "vibounce", "--rpm-min", "200", "--rpm-max", "100"], "--rpm"),
        (["modes", "vibounce", "--motion", "sideways"], "--motion"),
    ],
)
def test_bad_options_are_one_error_line(capsys, argv, needle):
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ") and needle in lines[0], err


CASE = textwrap.dedent(
    """\
    units: oilfield
    well: {plan: {type: vertical, total_depth: 8000}, hole_diameter: 8.5}
    string:
      - {kind: drill_pipe, length: 7000, od: 5, id: 4.276, weight: 19.5}
      - {kind: aot, length: 10, od: 6.75, id: 2.25, frequency: 16 Hz, force: 5000 lbf}
      - {kind: shock_sub, length: 8, od: 6.75, id: 2.25, axial_stiffness: 2.0e4}
      - {kind: collar, length: 300, od: 6.5, id: 2.875}
      - {kind: bit, od: 8.5, axial_stiffness: 1.0e6}
    friction: {cased: 0.2, open_hole: 0.3}
    fluid: {density: 10 ppg}
    """
)


AOT_LINE = "  - {kind: aot, length: 10, od: 6.75, id: 2.25, frequency: 16 Hz, force: 5000 lbf}\n"
BIT_LINE = "  - {kind: bit, od: 8.5, axial_stiffness: 1.0e6}\n"


@pytest.mark.parametrize(
    ("text", "where", "rule"),
    [
        (
            CASE.replace(AOT_LINE, "").replace(BIT_LINE, BIT_LINE + AOT_LINE),
            "string",
            "bit must be the last",
        ),
        (CASE.replace("frequency: 16 Hz", "frequency: 0 Hz"), "string[1].frequency", "> 0"),
        (CASE.replace(", axial_stiffness: 2.0e4", ""), "string[2]", "axial_stiffness"),
    ],
    ids=["aot-below-bit", "frequency-zero", "shock-sub-without-stiffness"],
)
def test_bad_case_files_for_the_frequency_verbs(tmp_path, capsys, text, where, rule):
    path = tmp_path / "case.yaml"
    path.write_text(text)
    code, out, err = run(capsys, "aot", str(path), "--json")
    assert code == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith(f"error: {path}:{where}:"), err
    assert rule in lines[0]


def test_spectra_by_formation(capsys):
    # One curve per named bit-rock spring (bare numbers in the case's lbf/in), each as long
    # as the frequency axis; a malformed item is one error line naming the option.
    code, out, _ = run(
        capsys, "spectra", "vibounce", "--formations", "soft=1e5,hard=1e7", "--fmax", "40", "--json"
    )
    assert code == 0
    data = json.loads(out)
    assert set(data["magnitude"]) == {"soft", "hard"}
    assert data["stiffness_n_per_m"]["hard"] == pytest.approx(1e7 * 4.4482216152605 / 0.0254)
    for curve in data["magnitude"].values():
        assert len(curve) == len(data["frequency_hz"])
    code, out, err = run(capsys, "spectra", "vibounce", "--formations", "soft")
    assert code == 2 and "--formations" in err and len(err.splitlines()) == 1
