"""Survey readers against hostile or unusual files (issue 11): regular files only, encodings,
header cells of any length, WITSML with DTDs in any encoding, stations outside a trajectory,
user text that would forge a second error line.

Independent source: the contract (bad input is one InputError line naming the file; a file is
read as the bytes say) and the shipped fixtures, whose stations are known (ISCWSA well 2,
read from the same data in another encoding). Comparisons of numbers read from the same digits
are exact.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from drillwave.errors import InputError
from drillwave.io.delimited import MAX_CELL_CHARS, MAX_SURVEY_COLUMNS, MAX_SURVEY_ROWS
from drillwave.io.survey_table import MAX_HEADER_CELL_CHARS, _parse_header_cell, _split_bracket
from drillwave.io.surveys import MAX_SURVEY_BYTES, read_survey, read_survey_table

DATA = Path(__file__).resolve().parents[1] / "data"
CSV = DATA / "survey-ft-header.csv"
XML = DATA / "iscwsa-2-trajectory.xml"


def _raises(path, **kwargs) -> InputError:
    with pytest.raises(InputError) as err:
        read_survey(path, **kwargs)
    line = err.value.one_line()
    assert "\n" not in line and "\r" not in line
    return err.value


# -- regular files only ---------------------------------------------------------------------


def test_dev_zero_is_refused_not_read():
    # the issue: /dev/zero as a survey gave a MemoryError
    err = _raises("/dev/zero")
    assert "not a regular file" in err.message and err.file == "/dev/zero"


def test_fifo_is_refused_without_blocking(tmp_path):
    # the issue: a FIFO blocked forever; stat() tells a FIFO from a file without opening it
    fifo = tmp_path / "survey.csv"
    os.mkfifo(fifo)
    assert "not a regular file" in _raises(fifo).message


def test_survey_over_the_size_limit_is_refused_before_reading(tmp_path):
    path = tmp_path / "big.csv"
    with path.open("wb") as stream:
        stream.truncate(MAX_SURVEY_BYTES + 1)  # sparse: nothing is written
    assert "at most 16 MiB" in _raises(path).message


# -- encodings ------------------------------------------------------------------------------


@pytest.mark.parametrize("encoding", ["utf-16", "utf-16-le", "utf-16-be", "utf-8-sig"])
def test_csv_in_utf16_or_with_a_bom_reads_as_utf8(tmp_path, encoding):
    # the issue: a UTF-16 CSV was "no survey data found"; "utf-16" writes a BOM, -le/-be not
    path = tmp_path / "survey.csv"
    path.write_bytes(CSV.read_text(encoding="utf-8").encode(encoding))
    expected, got = read_survey_table(CSV), read_survey_table(path)
    assert np.array_equal(got.md_m, expected.md_m)
    assert np.array_equal(got.inc_deg, expected.inc_deg)
    assert got.headers == expected.headers


def test_latin1_header_is_still_read(tmp_path):
    # older Windows exports: 'Inc (°)' in Latin-1 (not UTF-8); the numbers are ASCII
    path = tmp_path / "survey.csv"
    path.write_bytes("MD (m),Inc (°),Azi (°)\n0,0,0\n100,1,10\n".encode("latin-1"))
    table = read_survey_table(path)
    assert table.headers[1] == "Inc (°)" and list(table.inc_deg) == [0.0, 1.0]


def test_broken_utf16_names_the_encoding(tmp_path):
    path = tmp_path / "survey.csv"
    path.write_bytes("MD,Inc,Azi\n0,0,0\n".encode("utf-16-le") + b"\x00\xd8")  # lone surrogate
    assert "UTF-16" in _raises(path).message


def test_utf16_witsml_reads_as_utf8(tmp_path):
    text = XML.read_text(encoding="utf-8").replace('encoding="utf-8"', 'encoding="utf-16"')
    path = tmp_path / "t.xml"
    path.write_bytes(text.encode("utf-16"))
    got, expected = read_survey_table(path), read_survey_table(XML)
    assert np.array_equal(got.md_m, expected.md_m)
    assert np.array_equal(got.inc_deg, expected.inc_deg)


# -- header cells: linear, capped -----------------------------------------------------------


@pytest.mark.parametrize("delimiter", [",", ";", "\t", " "])
def test_long_header_cell_is_refused_for_every_delimiter(tmp_path, delimiter):
    # the issue: a 100 kB header cell took 33 s in the bracketed-unit regex
    cell = "MD" + "[" * 100_000 + "x"
    path = tmp_path / "survey.txt"
    path.write_text(f"{cell}{delimiter}Inc{delimiter}Azi\n0{delimiter}0{delimiter}0\n")
    err = _raises(path)
    assert f"at most {MAX_CELL_CHARS:,}" in err.message and err.where == "row 1"
    assert len(err.one_line()) < 300


def test_header_cell_over_the_name_limit_is_not_a_name(tmp_path):
    long_name = "MD" + " " * MAX_HEADER_CELL_CHARS + "[m]"  # blanks collapse to 'MD [m]'
    assert _parse_header_cell(long_name) == (None, None)
    assert _parse_header_cell("MD" + " " * 10 + "[m]") == ("md", "m")


@pytest.mark.parametrize(
    "cell, parts",
    [
        ("MD[m]", ("MD", "m")),
        ("MD (ft)", ("MD", "ft")),
        ("Dogleg [deg/30m]  ", ("Dogleg", "deg/30m")),
        ("MD[]", ("MD", "")),
        ("MD[a]b]", None),  # a unit holds no closing bracket
        ("MD[[m]", ("MD", "[m")),  # the earliest opening bracket, as the old pattern read it
        ("MD[m] [ft]", ("MD[m]", "ft")),
        ("MD", None),
        ("]", None),
    ],
)
def test_bracket_split_reads_as_the_old_pattern(cell, parts):
    # the replaced pattern ^(.*?)\s*(?:\[([^\]]*)\]|\(([^)]*)\))\s*$ gives these groups
    assert _split_bracket(cell) == parts


def test_bracket_split_of_pathological_cells_ends():
    # quadratic backtracking would take minutes on these; the scan is linear
    for cell in ("[" * 200_000 + "]", "(" * 200_000 + "x)", "]" * 200_000):
        _split_bracket(cell)


def test_too_many_rows_and_columns_are_refused(tmp_path):
    path = tmp_path / "rows.csv"
    path.write_text("MD,Inc,Azi\n" + "\n" * MAX_SURVEY_ROWS)
    assert f"at most {MAX_SURVEY_ROWS:,}" in _raises(path).message
    path = tmp_path / "cols.csv"
    path.write_text("MD,Inc,Azi" + "," * MAX_SURVEY_COLUMNS + "\n0,0,0\n")
    err = _raises(path)
    assert f"at most {MAX_SURVEY_COLUMNS:,}" in err.message and err.where == "row 1"


def test_long_cell_values_are_excerpted(tmp_path):
    path = tmp_path / "survey.csv"
    path.write_text("MD,Inc,Azi\n0,0,0\n" + "x" * 5000 + ",1,1\n100,1,1\n")
    err = _raises(path)
    assert "is not a number" in err.message and len(err.one_line()) < 200


# -- WITSML ---------------------------------------------------------------------------------

_ENTITY_XML = """<?xml version="1.0" encoding="{enc}"?>
<!DOCTYPE trajectorys [<!ENTITY x "150">]>
<trajectorys xmlns="http://www.witsml.org/schemas/1series"><trajectory>
<trajectoryStation><md uom="ft">0</md><incl uom="dega">0</incl><azi uom="dega">0</azi>
</trajectoryStation>
<trajectoryStation><md uom="ft">&x;</md><incl uom="dega">0</incl><azi uom="dega">0</azi>
</trajectoryStation>
</trajectory></trajectorys>
"""


@pytest.mark.parametrize("encoding", ["utf-8", "utf-16", "utf-16-le", "utf-32", "latin-1"])
def test_witsml_entities_are_refused_in_every_encoding(tmp_path, encoding):
    # the issue: the DTD check ran on Latin-1-decoded text, so UTF-16 hid it and the entity
    # turned an MD of 100 ft into 150 ft
    declared = {"utf-16-le": "utf-16", "latin-1": "iso-8859-1"}.get(encoding, encoding)
    path = tmp_path / "t.xml"
    data = _ENTITY_XML.format(enc=declared).encode(encoding)
    if encoding == "utf-16-le":
        data = b"\xff\xfe" + data  # expat needs the byte-order mark to read UTF-16
    path.write_bytes(data)
    message = _raises(path).message
    assert ("UTF-32" if encoding == "utf-32" else "DTD or entity") in message


def test_witsml_dtd_without_entities_is_refused(tmp_path):
    path = tmp_path / "t.xml"
    path.write_text(XML.read_text().replace("<trajectorys", "<!DOCTYPE trajectorys>\n<trajectorys"))
    assert "DTD" in _raises(path).message


def test_witsml_station_outside_a_trajectory_is_an_error(tmp_path):
    # the issue: stations that were not children of <trajectory> were silently dropped
    text = XML.read_text()
    first = text.index("<trajectoryStation")
    nested = text[:first] + "<group>" + text[first:]
    nested = nested.replace("</trajectory>", "</group></trajectory>", 1)
    path = tmp_path / "t.xml"
    path.write_text(nested)
    err = _raises(path)
    assert "inside <group>" in err.message and "children of a <trajectory>" in err.message


def test_witsml_uid_cannot_forge_an_error_line(tmp_path):
    # the issue: uid="S3&#10;error: fake" printed a second "error:" line
    text = XML.read_text().replace('uid="S3"', 'uid="S3&#10;error: fake"')
    text = text.replace('<md uom="ft">300</md>', '<md uom="ft">three</md>')
    path = tmp_path / "t.xml"
    path.write_text(text)
    err = _raises(path)
    assert "S3\\nerror: fake" in err.one_line() and "\n" not in err.one_line()


def test_file_name_with_a_newline_stays_on_one_line(tmp_path):
    path = tmp_path / "bad\nerror: fake.csv"
    path.write_text("MD,Inc,Azi\n0,0,0\n")
    line = _raises(path).one_line()
    assert "bad\\nerror: fake.csv" in line
