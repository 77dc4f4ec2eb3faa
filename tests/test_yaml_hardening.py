"""The hardened YAML reader of case files (drillwave.case.yaml_reader), issue 11.

Each test is one input of the issue's fuzzing campaign (or its general form) with the contract
as the independent source: bad input is an InputError naming the file and line, never a Python
error, never a value the author did not write. The limits are the module's constants, so the
tests are exact (no tolerance is involved).
"""

from __future__ import annotations

import os
import threading
from pathlib import Path

import pytest

from drillwave.case import load_case
from drillwave.case.yaml_reader import (
    MAX_CASE_BYTES,
    MAX_YAML_DEPTH,
    MAX_YAML_NODES,
    load_yaml_text,
    read_case_text,
)
from drillwave.errors import MAX_EXCERPT_CHARS, InputError

CASES = Path(__file__).resolve().parents[1] / "src" / "drillwave" / "data" / "cases"


def _laughs(levels: int, width: int = 10) -> str:
    """The "billion laughs" document: each anchor a list of ``width`` aliases of the previous,
    ``width ** levels`` strings in all once expanded, in a few hundred bytes."""
    lines = ["a0: &a0 [" + ", ".join(['"lol"'] * width) + "]"]
    for k in range(1, levels):
        lines.append(f"a{k}: &a{k} [" + ", ".join([f"*a{k - 1}"] * width) + "]")
    return "\n".join(lines) + "\n"


def _refused(text: str) -> InputError:
    with pytest.raises(InputError) as err:
        load_yaml_text(text, source="c.yaml")
    line = err.value.one_line()
    assert "\n" not in line and line.startswith("c.yaml")
    return err.value


def test_alias_bomb_is_refused_while_composing():
    # 10 levels of 10 aliases stand for 1e10 strings (the 2 kB case: 20 s, 3.9 GB);
    # the count is made while composing, so the refusal names the line where it overflows
    text = _laughs(10)
    assert len(text) < 1000
    err = _refused(text)
    assert f"more than {MAX_YAML_NODES:,} values" in err.message
    assert err.where == "line 6"  # a5 = 1e6 strings is the first anchor over 250,000


def test_aliases_within_the_limit_are_expanded():
    # 5 levels = 1e5 strings: legitimate use of anchors (a shared component) still works
    data = load_yaml_text(_laughs(5), source="c.yaml")
    assert len(data["a4"]) == 10 and data["a4"][0][0][0][0] == ["lol"] * 10


def test_the_case_loader_refuses_an_alias_bomb_in_a_field(tmp_path):
    # the bomb used as a value of a checked field (it took 13 s at 1e7 values before)
    case = (
        (CASES / "vibounce.yaml")
        .read_text()
        .replace("damping: {levels: [25, 50, 100], constant: 50}", "")
    )
    path = tmp_path / "bomb.yaml"
    path.write_text(case + "\n" + _laughs(8) + "damping: {levels: *a7, constant: 50}\n")
    with pytest.raises(InputError) as err:
        load_case(path)
    assert "aliases are expanded" in err.value.message
    assert len(err.value.one_line()) < 300  # the expanded value is never printed


def test_recursive_alias_is_refused():
    assert "recursive" in _refused("a: &x [1, *x]\n").message


def test_merge_keys_are_expanded_and_may_be_overridden():
    data = load_yaml_text("b: &b {x: 1, y: 2}\nc: {<<: *b, y: 3}\n", source="c.yaml")
    assert data["c"] == {"x": 1, "y": 3}


@pytest.mark.parametrize("flow", [True, False])
def test_nesting_of_a_thousand_levels_is_an_input_error(flow):
    depth = 1000  # the case: Python's RecursionError, exit 1
    if flow:
        text = "a: " + "[" * depth + "]" * depth + "\n"
    else:
        text = "".join("  " * k + f"k{k}:\n" for k in range(depth)) + "  " * depth + "x: 1\n"
    err = _refused(text)
    assert f"more than {MAX_YAML_DEPTH} levels" in err.message


def test_nesting_at_the_limit_is_read():
    depth = MAX_YAML_DEPTH - 2  # the mapping and the number are one level each
    data = load_yaml_text("a: " + "[" * depth + "1" + "]" * depth + "\n", source="c.yaml")
    data = data["a"]
    for _ in range(depth):
        data = data[0]
    assert data == 1
    with pytest.raises(InputError):  # one level more
        load_yaml_text("a: " + "[" * (depth + 1) + "1" + "]" * (depth + 1), source="c.yaml")


@pytest.mark.parametrize(
    "literal, words",
    [
        ("1" * 4301, "4301 digits"),  # beyond Python's int/str conversion limit
        ("1" + "0" * 400, "401 digits"),  # 10**400 as an integer
        ("1.0e+400", "too large"),  # 10**400 as a float: inf in PyYAML
        ("-1.0e+400", "too large"),
        ("1.0e-400", "underflows to 0"),  # a non-zero number read as 0
    ],
)
def test_numbers_beyond_float_range_are_refused(literal, words):
    err = _refused(f"length: {literal}\n")
    assert words in err.message and err.where == "line 1"
    assert len(err.one_line()) < 200  # never the 4301 digits


def test_largest_numbers_are_read():
    assert load_yaml_text("a: 1.7e+308\nb: 0.0\nc: 5.0e-324\n", source="c.yaml") == {
        "a": 1.7e308,
        "b": 0.0,
        "c": 5e-324,
    }


@pytest.mark.parametrize("literal, fixed", [("010", "(10)"), ("-0012", "(-12)"), ("09", "(9)")])
def test_leading_zero_is_refused_with_a_hint(literal, fixed):
    # YAML 1.1 reads 010 as octal 8 (the issue: length: 010 was 8 ft) and 09 as text
    err = _refused(f"length: {literal}\n")
    assert "quote it or drop the leading zero" in err.message and fixed in err.message


@pytest.mark.parametrize("literal", ["1:30", "-1:30", "1:30.5"])
def test_sexagesimal_is_refused_with_a_hint(literal):
    err = _refused(f"azimuth: {literal}\n")  # YAML 1.1: 1:30 is 90
    assert "base-60" in err.message and "quote it" in err.message


def test_numbers_yaml_reads_plainly_are_unchanged():
    text = "a: 0\nb: 0.5\nc: '010'\nd: 1_000\ne: 0x1F\nf: -7\ng: 12.5\n"
    assert load_yaml_text(text, source="c.yaml") == {
        "a": 0,
        "b": 0.5,
        "c": "010",
        "d": 1000,
        "e": 31,
        "f": -7,
        "g": 12.5,
    }


def test_only_true_and_false_are_booleans():
    # yes/no/on/off are text (YAML 1.2): an integer field then refuses 'yes' instead of
    # reading 1 line (the issue: lines: yes was 1 line)
    data = load_yaml_text("a: yes\nb: No\nc: ON\nd: off\ne: true\nf: False\n", source="c.yaml")
    assert data == {"a": "yes", "b": "No", "c": "ON", "d": "off", "e": True, "f": False}
    assert load_yaml_text("on: 1\n", source="c.yaml") == {"on": 1}  # a key, not True


def test_a_list_as_a_key_is_an_input_error():
    assert "keys are names" in _refused("{[1]: 2}\n").message


def test_long_keys_are_excerpted_and_newlines_escaped():
    key = "k" * 1000  # YAML allows implicit keys up to 1024 characters
    err = _refused(f"{key}: 1\n{key}: 2\n")
    assert "given twice" in err.message
    assert len(err.message) < 2 * MAX_EXCERPT_CHARS + 60
    err = _refused('"a\\nerror: fake": 1\n"a\\nerror: fake": 2\n')
    assert "\n" not in err.one_line() and "a\\nerror: fake" in err.one_line()


def test_broken_yaml_keeps_its_line_and_hint():
    err = _refused("string:\n  - {weight: 19.5 #/ft, od: 5 in}\n")
    assert err.message.startswith("broken YAML") and "lb/ft" in err.message


def test_case_file_is_read_as_a_regular_file_only(tmp_path):
    fifo = tmp_path / "case.yaml"
    os.mkfifo(fifo)
    for path in (fifo, Path("/dev/zero")):
        with pytest.raises(InputError) as err:
            read_case_text(path, source=str(path))
        assert "not a regular file" in err.value.message


def _load_case_outcome(path: Path, seconds: float) -> BaseException | None:
    """What load_case(path) raised, run in a thread; None if it was still reading after
    ``seconds`` (then a writer is opened on the FIFO so that the thread ends)."""
    outcome: list[BaseException | None] = []

    def load():
        try:
            load_case(path)
            outcome.append(None)
        except BaseException as exc:  # noqa: BLE001 - reported to the test
            outcome.append(exc)

    thread = threading.Thread(target=load, daemon=True)
    thread.start()
    thread.join(seconds)
    if thread.is_alive():  # blocked on the FIFO: release it
        os.close(os.open(path, os.O_WRONLY | os.O_NONBLOCK))
        thread.join(seconds)
        return None
    return outcome[0]


def test_load_case_refuses_a_fifo_without_blocking(tmp_path):
    fifo = tmp_path / "case.yaml"
    os.mkfifo(fifo)
    # 10 s: refusing takes a stat() call; a blocked read would never end on its own
    error = _load_case_outcome(fifo, 10.0)
    assert isinstance(error, InputError) and "not a regular file" in error.message


def test_case_file_over_the_limit_is_refused_before_reading(tmp_path):
    path = tmp_path / "big.yaml"
    with path.open("wb") as stream:
        stream.truncate(MAX_CASE_BYTES + 1)  # sparse: no bytes written
    with pytest.raises(InputError) as err:
        read_case_text(path, source="big.yaml")
    assert "at most 1 MiB" in err.value.message


def test_utf16_case_text_is_read(tmp_path):
    path = tmp_path / "case.yaml"
    path.write_bytes((CASES / "vibounce.yaml").read_text().encode("utf-16"))  # with a BOM
    text = read_case_text(path, source="case.yaml")
    assert load_yaml_text(text, source="case.yaml")["name"] == "vibounce"


def _cli_stderr(argv, capsys) -> tuple[int, list[str]]:
    from drillwave.cli.command import main

    code = main(argv)
    return code, capsys.readouterr().err.splitlines()


def test_command_line_prints_forged_keys_on_their_own_line(tmp_path, capsys):
    # the issue: a YAML key "a\nb" forged a second error line; every line the command line
    # prints must be one of its own error lines
    text = (CASES / "vibounce.yaml").read_text() + '"x\\nerror: forged": 1\n'
    path = tmp_path / "case.yaml"
    path.write_text(text)
    code, lines = _cli_stderr(["check", str(path)], capsys)
    assert code == 2 and lines and all(line.startswith("error: ") for line in lines)
    assert not any(line.startswith("error: forged") for line in lines)
    assert any("x\\nerror: forged" in line for line in lines)


def test_command_line_refuses_an_alias_bomb_in_one_short_line(tmp_path, capsys):
    path = tmp_path / "bomb.yaml"
    path.write_text((CASES / "vibounce.yaml").read_text() + _laughs(9) + "extra: *a8\n")
    code, lines = _cli_stderr(["check", str(path)], capsys)
    assert code == 2 and len(lines) == 1 and len(lines[0]) < 300
