"""``drillwave simulate``: the JSON of the command line, its options in the case's units, the
comparison variant and one-line errors with exit status 2."""

import json

import numpy as np
import pytest

from drillwave.cli import main


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_json_time_series_and_metrics(capsys):
    code, out, err = run(
        capsys,
        "simulate",
        "stickslip",
        "--duration",
        "3",
        "--bit",
        "off",
        "--json",
        "--probe-md",
        "2500",
    )
    assert code == 0, err
    data = json.loads(out)
    assert data["bit"] == "off"
    assert len(data["time_s"]) == len(data["surface_rpm"]) >= 300  # ≥ 100 samples per second
    assert data["probes"][0]["md_m"] == pytest.approx(762.0, abs=10.0)  # 2500 ft, case's unit
    assert set(data["metrics"]) >= {"stick_slip_index", "stuck_fraction"}


def test_options_take_units(capsys):
    """--rpm in rpm or with a unit, --duration with a unit: 1 rev/s is 60 rpm."""
    code, out, err = run(
        capsys,
        "simulate",
        "stickslip",
        "--duration",
        "2000 ms",
        "--rpm",
        "1 rev/s",
        "--bit",
        "off",
        "--json",
    )
    assert code == 0, err
    data = json.loads(out)
    assert data["target_rpm"] == pytest.approx(60.0)
    assert data["time_s"][-1] == pytest.approx(2.0, abs=0.01)


def test_csv_is_written(capsys, tmp_path):
    path = tmp_path / "run.csv"
    code, out, err = run(
        capsys,
        "simulate",
        "stickslip",
        "--duration",
        "1",
        "--csv",
        str(path),
    )
    assert code == 0, err
    table = np.loadtxt(path, delimiter=",", skiprows=1)
    assert table.shape[0] >= 100


def test_compare_prints_a_table(capsys):
    code, out, err = run(
        capsys,
        "simulate",
        "stickslip",
        "--compare",
        "--controllers",
        "stiff,tuned",
        "--duration",
        "3",
        "--bit",
        "off",
    )
    assert code == 0, err
    assert "controller" in out and "stiff" in out and "tuned" in out


@pytest.mark.parametrize(
    "argv, words",
    [
        (["--controller", "nope"], ["nope", "stiff"]),
        (["--compare", "--controller", "stiff"], ["--controller", "--compare"]),
        (["--controllers", "stiff"], ["--controllers", "--compare"]),
        (["--bit", "sideways"], ["--bit"]),
        (["--duration", "2 ft"], ["--duration"]),
    ],
)
def test_bad_options_are_one_line_errors(capsys, argv, words):
    code, out, err = run(capsys, "simulate", "stickslip", *argv)
    assert code == 2
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("error:")
    assert "Traceback" not in err
    for word in words:
        assert word in lines[0]
