"""The ``image`` verb (drillwave.cli.image_verb) run through the command line's own machinery.

Until the verb is registered in drillwave.cli.table.VERBS, the tests add it to the verb list
the parser is built from (``drillwave.cli.command.VERBS``) and run ``main([...])``: the real
argparse parser, option parsing, error lines and exit status. The record is white noise
through a known impulse response (one reflector of impedance ratio 2 at 2560 m, a free end
at 3840 m at 3200 m/s and 125 Hz; see tests/analysis/test_image.py), so the features the JSON
reports have an exact answer: the reflectors' sample positions, to a tenth of a sample.
"""

from __future__ import annotations

import argparse
import csv
import json

import numpy as np
import pytest
from scipy.signal import lfilter

from drillwave.analysis.image import image
from drillwave.cli import command
from drillwave.cli.image_verb import IMAGE_VERB, column_units
from drillwave.cli.table import VERBS
from drillwave.errors import InputError

FS, C = 125.0, 3200.0
STEP_M, END_M = 2560.0, 3840.0


@pytest.fixture(autouse=True)
def _registered(monkeypatch):
    if not any(verb.name == "image" for verb in VERBS):
        monkeypatch.setattr(command, "VERBS", (*VERBS, IMAGE_VERB))


@pytest.fixture(scope="module")
def log(tmp_path_factory):
    rng = np.random.default_rng(3)
    x = rng.standard_normal(25000)
    h = np.zeros(301)
    h[0], h[200], h[300] = 1.0, 2.0 / 3.0, -2.0 * (1.0 - 1.0 / 9.0)
    y = lfilter(500.0 * h, [1.0], x)
    path = tmp_path_factory.mktemp("image") / "log.csv"
    with path.open("w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["time [s]", "speed [rad/s]", "torque [N.m]", "hookload [kN]"])
        for k, (a, b) in enumerate(zip(x.tolist(), y.tolist(), strict=True)):
            w.writerow([repr(k / FS), repr(a), repr(b), "900"])
    return path


def _run(capsys, *argv):
    status = command.main(["image", *map(str, argv)])
    out, err = capsys.readouterr()
    return status, out, err


def test_json_of_a_file(capsys, log):
    status, out, err = _run(
        capsys,
        log,
        "--input",
        "speed",
        "--output",
        "3",
        "--wave-speed",
        "3200",
        "--max-distance",
        "4000 m",
        "--json",
    )
    assert status == 0, err
    data = json.loads(out)
    assert data["features_m"] == pytest.approx([STEP_M, END_M], abs=1.3)
    assert data["method"] == "transfer" and data["wave_speed_m_s"] == 3200.0
    assert data["distance_m"][-1] <= 4000.0
    assert data["features"][0]["impedance_ratio"] == pytest.approx(2.0, rel=0.03)
    assert data["features"][1]["label"] == "end (free)"
    assert err == ""


def test_summary_and_figure(capsys, log, tmp_path):
    figure = tmp_path / "image.png"
    status, out, err = _run(
        capsys,
        log,
        "--input",
        "2",
        "--output",
        "torque",
        "--wave-speed",
        "10498.7 ft/s",
        "--method",
        "xcorr",
        "--max-distance",
        "4000",
        "-o",
        figure,
    )
    assert status == 0, err
    assert out.startswith("reflector (impedance step ×2")
    assert "end (free) at 3840 m ± 26 m" in out
    assert figure.stat().st_size > 10_000 and err == ""


@pytest.mark.parametrize(
    ("argv", "start"),
    [
        (["--input", "rpm", "--output", "3", "--wave-speed", "3200"], ":column rpm: no column"),
        (["--input", "2", "--output", "3", "--wave-speed", "fast"], "<command line>:--wave-speed"),
        (
            ["--input", "2", "--output", "3", "--wave-speed", "3200", "--case", "stickslip"],
            "<command line>:--case: cannot be given with --wave-speed",
        ),
        (["--input", "2", "--output", "3", "--method", "sonar"], "<command line>:--method"),
        (
            ["--input", "2", "--output", "3", "--wave-speed", "3200", "--max-distance", "1e9"],
            ": the record ",
        ),
        (
            ["--input", "2", "--output", "3", "--wave-speed", "3200", "-o", "x.txt"],
            "<command line>:-o: cannot write a figure as '.txt'",
        ),
        (
            ["--input", "2", "--output", "3", "--wave-speed", "3200", "--n-cells", "9"],
            "<command line>:--n-cells: --n-cells applies to the invert method only",
        ),
    ],
)
def test_errors_are_one_line_and_exit_2(capsys, log, argv, start):
    status, out, err = _run(capsys, log, *argv)
    assert status == 2 and out == ""
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error: ")
    assert start in lines[0]


def test_short_record_is_reported_against_the_file(capsys, log):
    status, _, err = _run(
        capsys,
        log,
        "--input",
        "2",
        "--output",
        "3",
        "--wave-speed",
        "3200",
        "--max-distance",
        "1e9",
    )
    assert status == 2
    assert err.startswith(f"error: {log}: the record {log} lasts 200 s, shorter than two travel")


def test_synthetic_without_a_file():
    # The parser's FILE is optional once the command line supports an optional positional
    # (OptionalArgument); the verb's call path takes file=None already.
    values = {o.dest: None for o in IMAGE_VERB.all_options()}
    args = argparse.Namespace(**{**values, "file": None, "json": True})
    args.synthetic, args.method = "laboratory", "xcorr"
    result = command.call(IMAGE_VERB, args)
    assert result.source == "<synthetic:laboratory>"
    assert result.features_m == pytest.approx([4500.0, 5750.0], abs=190.0)  # c/(2·8.5 Hz)


def test_a_synthetic_record_error_names_the_parameter():
    with pytest.raises(InputError) as info:
        image(synthetic="laboratory", max_distance_m=1e9)
    assert info.value.parameter == "source"
    assert "<synthetic:laboratory> lasts 400 s" in info.value.message


def test_the_verb_calls_the_public_function():
    assert IMAGE_VERB.api is image
    for option in IMAGE_VERB.options:
        assert option.parameter in IMAGE_VERB.parameters(), option.flag


def test_column_units_parser():
    assert column_units("torque=ft*lbf, 5=rpm", None) == {"torque": "ft*lbf", 5: "rpm"}
    with pytest.raises(InputError, match="COLUMN=UNIT"):
        column_units("torque", None)


def test_a_real_1_hz_rig_log_cannot_place_a_reflector(capsys):
    # 200 rows of a real rig log at 1 Hz (tests/data/imaging): 2cΔt is 6.4 km at 3200 m/s,
    # coarser than the whole image, so no feature and a warning (exit 0)
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "data" / "imaging" / "rig-surface-1hz-rotating.csv"
    status, out, err = _run(
        capsys,
        path,
        "--fs",
        "1",
        "--input",
        "5",
        "--output",
        "9",
        "--column-units",
        "5=rpm,9=ft.lbf",
        "--wave-speed",
        "3200",
        "--json",
    )
    assert status == 0
    data = json.loads(out)
    assert data["features_m"] == [] and data["resolution_m"] >= 6400.0
    assert err.startswith("warning: the resolution") and len(data["warnings"]) == 1
    assert data["input"] == {"name": "5", "unit": "rad/s"}


def test_a_synthetic_image_writes_its_figure_with_o_alone(capsys, tmp_path):
    """``-o`` is the image verb's own figure option (``--output`` names the output column):
    given alone, with no column options, it writes the figure (it was once mistaken for the
    mobility verb's figure-kind switch and refused)."""
    figure = tmp_path / "beam.png"
    status, out, err = _run(capsys, "--synthetic", "beam-axial", "--method", "map", "-o", figure)
    assert status == 0, err
    assert figure.stat().st_size > 1000
