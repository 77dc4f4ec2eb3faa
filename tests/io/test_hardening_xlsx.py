"""The spreadsheet survey reader (drillwave.io.xlsx) against hostile workbooks (issue 11).

Independent source: the contract (an InputError naming the file, before anything large is
allocated) and workbooks built here with openpyxl, then altered at the zip level the way the
fuzzing campaign did (a far cell, a wrong dimension, a bad CRC, a zlib error, a chartsheet
first, a DTD in a part). The stations of the good workbook are known exactly.
"""

from __future__ import annotations

import re
import zipfile
from pathlib import Path

import numpy as np
import pytest

from drillwave.errors import InputError
from drillwave.io.delimited import MAX_SURVEY_COLUMNS, MAX_SURVEY_ROWS
from drillwave.io.surveys import read_survey, read_survey_table
from drillwave.io.xlsx import MAX_XLSX_UNCOMPRESSED_BYTES

openpyxl = pytest.importorskip("openpyxl")

SHEET = "xl/worksheets/sheet1.xml"
ROWS = [["MD (ft)", "Inc (deg)", "Azi (deg)"], [0, 0, 0], [100, 1, 10], [200, 2, 20]]


def _book(path: Path, *, far_cell: str | None = None, chartsheet_first=False) -> Path:
    book = openpyxl.Workbook()
    sheet = book.active
    for row in ROWS:
        sheet.append(row)
    if far_cell:
        sheet[far_cell] = 1
    if chartsheet_first:
        book.create_chartsheet("chart", 0)
    book.save(path)
    return path


def _rewrite(path: Path, member: str, change, *, stored=False) -> Path:
    """The workbook with one part's bytes changed (and that part stored uncompressed)."""
    with zipfile.ZipFile(path) as old:
        parts = [(info, old.read(info)) for info in old.infolist()]
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as new:
        for info, data in parts:
            if info.filename == member:
                data = change(data)
                new.writestr(info.filename, data, zipfile.ZIP_STORED if stored else None)
            else:
                new.writestr(info, data)
    return path


def _raises(path) -> InputError:
    with pytest.raises(InputError) as err:
        read_survey(path)
    assert err.value.file == str(path) and "\n" not in err.value.one_line()
    return err.value


def test_plain_workbook_is_read(tmp_path):
    table = read_survey_table(_book(tmp_path / "s.xlsx"))
    assert np.array_equal(table.md_m, np.array([0.0, 100.0, 200.0]) * 0.3048)


def test_one_cell_at_xfd1048576_is_refused_by_the_dimension(tmp_path):
    # the issue: a 4.9 kB file with one cell at XFD1048576 took 4.8 GB (rows padded to width)
    path = _book(tmp_path / "s.xlsx", far_cell="XFD1048576")
    assert path.stat().st_size < 10_000
    err = _raises(path)
    assert "1,048,576 rows × 16,384 columns" in err.message


def _without_dimension(data: bytes) -> bytes:
    return re.sub(rb"<dimension[^>]*/>", b"", data)


def _lying_dimension(data: bytes) -> bytes:
    return re.sub(rb'<dimension ref="[^"]*"', b'<dimension ref="A1:C4"', data)


@pytest.mark.parametrize("dimension", [_without_dimension, _lying_dimension])
def test_far_row_is_refused_while_iterating(tmp_path, dimension):
    # a dimension that is absent or lies does not let the far cell through
    path = _book(tmp_path / "s.xlsx", far_cell="A1048576")
    _rewrite(path, SHEET, dimension)
    assert f"beyond row {MAX_SURVEY_ROWS:,}" in _raises(path).message


@pytest.mark.parametrize("dimension", [_without_dimension, _lying_dimension])
def test_far_column_is_refused_while_iterating(tmp_path, dimension):
    path = _book(tmp_path / "s.xlsx", far_cell="XFD3")
    _rewrite(path, SHEET, dimension)
    err = _raises(path)
    assert "16,384 columns" in err.message and f"at most {MAX_SURVEY_COLUMNS:,}" in err.message


def test_stray_cell_within_the_bounds_is_read(tmp_path):
    # a note far to the right of the table is no reason to refuse the survey
    path = _book(tmp_path / "s.xlsx", far_cell="Z50")
    assert read_survey_table(path).md_m.size == 3


def test_bad_crc_is_an_input_error(tmp_path):
    # the issue: a bad CRC ended in exit 1
    path = _book(tmp_path / "s.xlsx")
    _rewrite(path, SHEET, lambda data: data.replace(b"<v>100</v>", b"<v>900</v>"), stored=True)
    with zipfile.ZipFile(path) as archive:  # make the stored CRC the old one again
        crc = zipfile.crc32(archive.read(SHEET).replace(b"<v>900</v>", b"<v>100</v>"))
    raw = bytearray(path.read_bytes())
    with zipfile.ZipFile(path) as archive:
        info = archive.getinfo(SHEET)
    for offset in (info.header_offset + 14, _central_offset(raw, SHEET) + 16):
        raw[offset : offset + 4] = crc.to_bytes(4, "little")
    path.write_bytes(bytes(raw))
    err = _raises(path)
    assert "corrupt" in err.message and SHEET in err.message


def _central_offset(raw: bytes, member: str) -> int:
    """Offset of ``member``'s central-directory record in the zip bytes."""
    return raw.rindex(b"PK\x01\x02", 0, raw.rindex(member.encode()))


def test_zlib_error_is_an_input_error(tmp_path):
    path = _book(tmp_path / "s.xlsx")
    raw = bytearray(path.read_bytes())
    with zipfile.ZipFile(path) as archive:
        info = archive.getinfo(SHEET)
    start = info.header_offset + 30 + len(info.filename) + len(info.extra)
    raw[start : start + 40] = b"\xff" * 40  # the deflate stream itself
    path.write_bytes(bytes(raw))
    assert "corrupt" in _raises(path).message


def test_chartsheet_first_reads_the_first_worksheet(tmp_path):
    path = _book(tmp_path / "s.xlsx", chartsheet_first=True)
    assert read_survey_table(path).md_m.size == 3


def test_only_a_chartsheet_is_an_input_error(tmp_path):
    path = tmp_path / "s.xlsx"
    book = openpyxl.Workbook()
    book.create_chartsheet("chart", 0)
    book.remove(book["Sheet"])
    book.save(path)
    assert "no worksheet" in _raises(path).message


@pytest.mark.parametrize("encoding", ["utf-8", "utf-16"])
def test_dtd_in_any_part_is_refused_in_any_encoding(tmp_path, encoding):
    # entities inside XLSX parts are refused as in WITSML, whatever the part's encoding
    def with_dtd(data: bytes) -> bytes:
        text = data.decode("utf-8")
        body = text.split("?>", 1)[1] if text.startswith("<?xml") else text
        text = f'<?xml version="1.0" encoding="{encoding}"?><!DOCTYPE x [<!ENTITY a "150">]>'
        return (text + body.replace("<v>100</v>", "<v>&a;</v>")).encode(encoding)

    path = _rewrite(_book(tmp_path / "s.xlsx"), SHEET, with_dtd)
    err = _raises(path)
    assert "declares a DTD" in err.message and SHEET in err.message


def test_workbook_expanding_beyond_the_limit_is_refused(tmp_path):
    path = _book(tmp_path / "s.xlsx")
    with zipfile.ZipFile(path, "a", zipfile.ZIP_DEFLATED) as archive:
        archive.writestr("xl/media/padding.bin", b"\0" * (MAX_XLSX_UNCOMPRESSED_BYTES + 1))
    assert path.stat().st_size < 200_000  # zeros deflate about 1000:1
    assert "expands to" in _raises(path).message


def test_not_a_workbook_zip_is_an_input_error(tmp_path):
    path = tmp_path / "s.xlsx"
    with zipfile.ZipFile(path, "w") as archive:
        archive.writestr("hello.txt", "not a workbook")
    assert "not a readable .xlsx workbook" in _raises(path).message
