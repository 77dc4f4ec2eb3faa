"""An error the API raises names its keyword arguments (``max_distance_m``, ``fs_hz``); on the
command line the same text names the options the user typed (``--max-distance``, ``--fs``),
whatever the error's place (an option, the positional argument, a file's column)."""

from __future__ import annotations

from pathlib import Path

from drillwave.cli import main

LOG = Path(__file__).resolve().parents[1] / "data" / "imaging" / "rig-surface-1hz-rotating.csv"


def _error(capsys, *argv) -> str:
    assert main(list(argv)) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    return line


def test_a_file_error_names_the_option_not_the_keyword(capsys):
    line = _error(capsys, "image", str(LOG), "--input", "5", "--output", "9")
    assert line.startswith(f"error: {LOG}:column 1: row 2: ")  # the file's own place
    assert "--fs" in line and "fs_hz" not in line


def test_an_argument_error_names_the_option_not_the_keyword(capsys):
    line = _error(capsys, "image", "--synthetic", "laboratory", "--max-distance", "1e9")
    assert "--max-distance" in line and "max_distance_m" not in line


def test_english_words_are_left_alone(capsys):
    # 'count' is a parameter and a word: only underscore-joined names are replaced
    line = _error(capsys, "modes", "vibounce", "--count", "500")
    assert (
        line == "error: <command line>:--count: count must be a whole number from 1 to 200, got 500"
    )
