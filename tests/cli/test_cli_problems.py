"""The command line prints every problem of a case: one ``error:`` line each, at most 10, then
``error: ... and N more``; exit status 2, no traceback (docs/user-guide.md §8)."""

import textwrap

from drillwave.case import InputErrors
from drillwave.cli import main
from drillwave.cli.parse import error_lines
from drillwave.errors import InputError

CASE = textwrap.dedent(
    """\
    units: oilfield
    well: {plan: {type: vertical, total_depth: 6000}, hole_diameter: 8.5}
    string:
      - {kind: drill_pipe, length: 5000, od: 5, id: 4.276, weight: 19.5}
      {collars}
      - {kind: bit, od: 8.5}
    friction: {cased: 0.2, open_hole: 0.3}
    fluid: {density: 10 ppg}
    """
)


def case_with_bad_collars(tmp_path, count):
    """A case whose ``count`` collars each have an ID larger than their OD."""
    collars = "\n".join(
        "  - {kind: collar, length: 30, od: 6.5, id: 7}" for _ in range(count)
    ).lstrip()
    path = tmp_path / f"bad-{count}.yaml"
    path.write_text(CASE.replace("{collars}", collars))
    return str(path)


def test_three_problems_are_three_error_lines(tmp_path, capsys):
    path = case_with_bad_collars(tmp_path, 3)
    assert main(["check", path]) == 2
    out, err = capsys.readouterr()
    lines = err.strip().splitlines()
    assert out == "" and "Traceback" not in err
    assert lines == [
        f"error: {path}:string[{i}].id: id (7 in) must be smaller than od (6.5 in)"
        for i in (1, 2, 3)
    ]


def test_at_most_ten_error_lines_then_how_many_more(tmp_path, capsys):
    path = case_with_bad_collars(tmp_path, 13)
    assert main(["torque-drag", path]) == 2
    _, err = capsys.readouterr()
    lines = err.strip().splitlines()
    assert len(lines) == 11
    assert all(line.startswith("error: ") for line in lines)
    assert all(f"string[{i + 1}].id" in lines[i] for i in range(10))
    assert lines[-1] == "error: ... and 3 more"


def test_error_lines_of_one_and_of_several():
    one = InputError("bad", file="c.yaml", where="x")
    assert error_lines(one) == ["c.yaml:x: bad"]
    several = InputErrors([InputError(f"bad {i}", file="c.yaml", where=f"x{i}") for i in range(4)])
    assert error_lines(several, limit=2) == [
        "c.yaml:x0: bad 0",
        "c.yaml:x1: bad 1",
        "... and 2 more",
    ]
    assert str(several) == "c.yaml:x0: bad 0 (and 3 more)"


def test_every_bad_option_is_an_error_line(capsys):
    # Three options with bad values: three lines, each under its own flag, nothing run.
    argv = ["bounce", "vibounce", "--levels", "-3, 2 ft", "--rpm-min", "abc", "--rpm-max", "5 ft"]
    assert main(argv) == 2
    out, err = capsys.readouterr()
    lines = err.strip().splitlines()
    assert out == "" and len(lines) == 3 and all(line.startswith("error: ") for line in lines)
    assert {line.split(":")[2] for line in lines} == {"--levels", "--rpm-min", "--rpm-max"}
