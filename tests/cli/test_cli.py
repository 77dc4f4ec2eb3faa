"""The command line: JSON shapes (docs/interface.md) and one-line errors with exit status 2.

Every bad input listed in the foundation issue exits 2 with exactly one stderr line that
starts with ``error:``, names the file and the place, and no traceback.
"""

import json
import subprocess
import sys
import textwrap

import pytest

from drillwave.cli import main

GOOD_SURVEY = "MD[m],Inc[deg],Azi[deg]\n0,0,0\n500,0,0\n1000,30,45\n1500,60,45\n"
CASE = textwrap.dedent(
    """\
    units: oilfield
    well: {plan: {type: vertical, total_depth: 6000}, hole_diameter: 8.5}
    string:
      - {kind: drill_pipe, length: 5000, od: 5, id: 4.276, weight: 19.5}
      - {kind: collar, length: 300, od: 6.5, id: 2.875}
      - {kind: bit, od: 8.5}
    friction: {cased: 0.2, open_hole: 0.3}
    fluid: {density: 10 ppg}
    """
)


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return str(path)


def bad_cases(tmp_path):
    """(argv, text that the one error line must contain) for each bad input of the issue."""
    surveys = {
        "md-not-increasing.csv": ("MD[m],Inc[deg],Azi[deg]\n0,0,0\n500,1,0\n400,2,0\n", "row"),
        "inc-out-of-range.csv": ("MD[m],Inc[deg],Azi[deg]\n0,0,0\n500,181,0\n", "row"),
        "non-numeric.csv": ("MD[m],Inc[deg],Azi[deg]\n0,0,0\n500,abc,0\n", "row"),
        "missing-column.csv": ("MD[m],Inc[deg]\n0,0\n500,1\n", "azi"),
        "empty.csv": ("", "empty"),
    }
    cases = []
    for name, (text, where) in surveys.items():
        cases.append((["survey", write(tmp_path, name, text)], [name, where]))
    cases.append((["survey", str(tmp_path / "no-such-file.csv")], ["no-such-file.csv"]))
    case_edits = {
        "id-ge-od.yaml": (CASE.replace("id: 2.875", "id: 7"), "string[1].id"),
        "unknown-unit.yaml": (CASE.replace("length: 5000,", "length: 5000 fts,"), "unknown unit"),
        "negative-friction.yaml": (CASE.replace("cased: 0.2", "cased: -0.2"), "friction.cased"),
        "broken.yaml": ("well: [1, 2\n  x: : y\n", "broken YAML"),
        "unknown-kind.yaml": (CASE.replace("kind: collar", "kind: colar"), "string[1].kind"),
        "unreachable.yaml": (CASE + "operation: {bit_depth: 200 ft}\n", "operation.bit_depth"),
    }
    for name, (text, where) in case_edits.items():
        cases.append((["torque-drag", write(tmp_path, name, text)], [name, where]))
    return cases


def test_every_bad_input_is_one_error_line_and_exit_2(tmp_path, capsys):
    for argv, needles in bad_cases(tmp_path):
        code, out, err = run(capsys, *argv)
        lines = err.strip().splitlines()
        assert code == 2, (argv, err)
        assert len(lines) == 1 and lines[0].startswith("error: "), (argv, err)
        assert "Traceback" not in err
        assert out == ""
        for needle in needles:
            assert needle in lines[0], (needle, lines[0])


def test_console_script_prints_no_traceback(tmp_path):
    # The installed entry point, in a separate process, as a user runs it.
    path = write(tmp_path, "bad.yaml", CASE.replace("kind: collar", "kind: colar"))
    proc = subprocess.run(
        [sys.executable, "-m", "drillwave.cli", "check", path],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 2
    assert proc.stderr.startswith("error: ") and "Traceback" not in proc.stderr
    assert len(proc.stderr.strip().splitlines()) == 1


def test_bad_option_is_an_error_line(capsys):
    code, _, err = run(capsys, "modes", "vibounce", "--motion", "sideways")
    assert code == 2 and err.startswith("error: ") and len(err.strip().splitlines()) == 1


def test_survey_json_keys(tmp_path, capsys):
    code, out, _ = run(capsys, "survey", write(tmp_path, "s.csv", GOOD_SURVEY), "--json")
    assert code == 0
    data = json.loads(out)
    keys = {"md_m", "inc_deg", "azi_deg", "tvd_m", "north_m", "east_m", "dls_deg_per_30m"}
    assert keys <= set(data["stations"][0])
    assert len(data["stations"]) == 4


def test_torque_drag_json_contract(tmp_path, capsys):
    code, out, _ = run(capsys, "torque-drag", write(tmp_path, "c.yaml", CASE), "--json")
    assert code == 0
    data = json.loads(out)
    n = len(data["md_m"])
    assert len(data["inclination_deg"]) == n and len(data["normal_force_n"]) == n
    for mode in ("trip_out", "trip_in", "rotating"):
        assert len(data["tension_n"][mode]) == n
        assert mode in data["hookload_n"]
    assert len(data["torque_nm"]["rotating"]) == n
    assert isinstance(data["surface_torque_nm"], float)
    # Vertical hole, no friction contribution: hookload = buoyed weight for all three.
    assert data["hookload_n"]["trip_out"] == pytest.approx(data["hookload_n"]["trip_in"])


def test_check_and_demo_list(tmp_path, capsys):
    code, out, _ = run(capsys, "check", write(tmp_path, "c.yaml", CASE), "--json")
    assert code == 0 and json.loads(out)["valid"] is True
    code, out, _ = run(capsys, "demo", "--list")
    assert code == 0
    assert {"vibounce", "stickslip", "horizontal-aot"} <= set(out.split())


@pytest.mark.parametrize("units", ["si", "oilfield"])
def test_human_output_and_figures(tmp_path, capsys, units):
    fig = tmp_path / f"td-{units}.png"
    code, out, _ = run(capsys, "torque-drag", "vibounce", "--units", units, "-o", str(fig))
    assert code == 0 and "hookload" in out
    assert fig.stat().st_size > 10_000


def test_figure_path_errors_are_input_errors(tmp_path, capsys):
    # An unsupported figure type is refused before any work; an unwritable path names -o.
    for argv, needle in (
        (["torque-drag", "vibounce", "-o", str(tmp_path / "x.jpg")], "'.jpg'"),
        (["torque-drag", "vibounce", "-o", "/proc/no-such-dir/x.png"], "cannot write"),
        (["torque-drag", "vibounce", "--bit-depth", "-5"], "<command line>:--bit-depth"),
    ):
        code, out, err = run(capsys, *argv)
        assert code == 2 and out == "", argv
        assert err.startswith("error: ") and needle in err and len(err.splitlines()) == 1
