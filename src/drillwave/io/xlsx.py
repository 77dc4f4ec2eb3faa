"""Spreadsheet survey files (``.xlsx``/``.xlsm``): the rows of the first worksheet, bounded.

An XLSX file is a zip of XML parts; a few kB can describe a sheet of 10¹⁰ cells (one cell at
``XFD1048576``: openpyxl pads every row to the sheet's width) or expand to gigabytes. So,
before openpyxl parses anything:

* the zip's parts may hold at most :data:`MAX_XLSX_UNCOMPRESSED_BYTES` together, and every
  part's CRC is checked (a corrupt part is an error naming it, not a crash later);
* no XML part may have a document type declaration (a DTD: entity definitions live there),
  checked by expat whatever the part's encoding;

then the first worksheet is read in openpyxl's read-only mode, and:

* its declared dimension may be at most :data:`MAX_SURVEY_ROWS` rows,
  :data:`MAX_SURVEY_COLUMNS` columns and :data:`MAX_SHEET_CELLS` cells;
* the dimension is then ignored (producers write wrong ones) and the rows are read as the file
  has them, each as wide as its last cell, refused as soon as a row index, a row's width or
  the cell count passes those bounds.

Anything openpyxl cannot read (a chartsheet where a worksheet is expected, a broken part) is an
:class:`~drillwave.errors.InputError`, never a Python error.
"""

from __future__ import annotations

import io
import warnings
import xml.parsers.expat
import zipfile
import zlib

from drillwave.errors import InputError, excerpt
from drillwave.io.delimited import MAX_SURVEY_COLUMNS, MAX_SURVEY_ROWS

MAX_XLSX_UNCOMPRESSED_BYTES = 64 * 1024 * 1024
"""Most bytes the parts of a survey workbook may expand to (64 MiB; a 10,000-station survey
sheet is a few MB of XML)."""
MAX_SHEET_CELLS = 2_000_000
"""Most cells (rows × columns, empty ones included) of a survey sheet."""

_XML_PARTS = (".xml", ".rels", ".vml")


class _Prolog(Exception):
    """Raised by the expat handlers: the first element was reached (fine) or a DTD was met."""

    def __init__(self, dtd: bool):
        super().__init__()
        self.dtd = dtd


def _has_dtd(stream) -> bool:
    """Whether the XML read from ``stream`` declares a document type before its first element.

    Expat decodes the bytes by their own declaration or byte-order mark, so a UTF-16 part is
    checked as reliably as a UTF-8 one; only the prolog is read.
    """
    parser = xml.parsers.expat.ParserCreate()

    def doctype(*_args):
        raise _Prolog(dtd=True)

    def element(*_args):
        raise _Prolog(dtd=False)

    parser.StartDoctypeDeclHandler = doctype
    parser.EntityDeclHandler = doctype
    parser.StartElementHandler = element
    try:
        while chunk := stream.read(16384):
            parser.Parse(chunk, False)
        parser.Parse(b"", True)
    except _Prolog as reached:
        return reached.dtd
    except xml.parsers.expat.ExpatError:
        return False  # not well-formed: openpyxl reports it
    return False


def _check_archive(data: bytes, name: str) -> None:
    """The zip-level checks (module docstring): sizes, CRCs, no DTD in any XML part."""
    try:
        archive = zipfile.ZipFile(io.BytesIO(data))
    except (zipfile.BadZipFile, zipfile.LargeZipFile, ValueError, OSError) as exc:
        raise InputError(f"not a readable .xlsx workbook ({exc})", file=name) from None
    with archive:
        parts = archive.infolist()
        total = sum(part.file_size for part in parts)
        if total > MAX_XLSX_UNCOMPRESSED_BYTES:
            raise InputError(
                f"the workbook expands to {total / 2**20:.0f} MiB; a survey workbook may expand "
                f"to at most {MAX_XLSX_UNCOMPRESSED_BYTES / 2**20:.0f} MiB",
                file=name,
            )
        for part in parts:
            shown = excerpt(part.filename, 60)
            try:
                if part.filename.lower().endswith(_XML_PARTS):
                    with archive.open(part) as stream:
                        if _has_dtd(stream):
                            raise InputError(
                                f"part {shown} of the workbook declares a DTD (document type); "
                                "XML with a DTD or entities is not accepted",
                                file=name,
                            )
                with archive.open(part) as stream:  # reading to the end checks the CRC
                    while stream.read(1 << 20):
                        pass
            except InputError:
                raise
            except (zipfile.BadZipFile, zlib.error, EOFError, OSError, ValueError) as exc:
                raise InputError(
                    f"the workbook is corrupt: part {shown} cannot be read ({excerpt(exc)})",
                    file=name,
                ) from None
            except NotImplementedError as exc:  # a compression method zipfile lacks
                raise InputError(
                    f"the workbook's part {shown} cannot be read ({excerpt(exc)})", file=name
                ) from None


def _open_workbook(stream):
    """The workbook in openpyxl's read-only mode, values only, chartsheets left out (openpyxl
    3.1 fails on a chartsheet without drawings in read-only mode; a survey never is one)."""
    from openpyxl.reader.excel import ExcelReader

    class _WorksheetsOnly(ExcelReader):
        def read_chartsheet(self, sheet, rel):  # noqa: ARG002 - openpyxl's signature
            return None

    reader = _WorksheetsOnly(stream, read_only=True, data_only=True)
    reader.read()
    return reader.wb


def _first_worksheet(book, name: str):
    sheets = list(book.worksheets)
    if not sheets:
        raise InputError(
            "the workbook has no worksheet (a chartsheet is not a table of stations)", file=name
        )
    return sheets[0]


def _check_dimension(sheet, name: str) -> None:
    rows, columns = sheet.max_row, sheet.max_column
    if rows is None or columns is None:
        return
    if rows > MAX_SURVEY_ROWS or columns > MAX_SURVEY_COLUMNS or rows * columns > MAX_SHEET_CELLS:
        raise InputError(
            f"the sheet '{excerpt(sheet.title, 40)}' declares {rows:,} rows × {columns:,} "
            f"columns; a survey sheet may have at most {MAX_SURVEY_ROWS:,} rows, "
            f"{MAX_SURVEY_COLUMNS:,} columns and {MAX_SHEET_CELLS:,} cells",
            file=name,
        )


def _bounded_rows(sheet, name: str) -> list[tuple[int, list]]:
    sheet.reset_dimensions()  # no padding to a declared width: each row as wide as its cells
    rows: list[tuple[int, list]] = []
    cells = 0
    for number, values in enumerate(sheet.iter_rows(values_only=True), start=1):
        if number > MAX_SURVEY_ROWS:
            raise InputError(
                f"the sheet has cells beyond row {MAX_SURVEY_ROWS:,}; a survey sheet may have "
                f"at most {MAX_SURVEY_ROWS:,} rows",
                file=name,
            )
        width = len(values)
        if width > MAX_SURVEY_COLUMNS:
            raise InputError(
                f"row {number} has cells in {width:,} columns; a survey sheet may have at most "
                f"{MAX_SURVEY_COLUMNS:,}",
                file=name,
                where=f"row {number}",
            )
        cells += width
        if cells > MAX_SHEET_CELLS:
            raise InputError(
                f"the sheet has more than {MAX_SHEET_CELLS:,} cells; a survey sheet may have "
                "at most that many",
                file=name,
            )
        rows.append((number, list(values)))
    return rows


def xlsx_rows(data: bytes, name: str) -> list[tuple[int, list]]:
    """The rows of a workbook's first worksheet as (row number, cell values), bounded.

    Parameters
    ----------
    data : bytes
        The ``.xlsx`` file's contents.
    name : str
        How errors name the file.

    Returns
    -------
    list of (int, list)
        One entry per row up to the last row with a cell; each list as long as that row's
        last cell (values as openpyxl reads them: numbers, text, None).

    Raises
    ------
    InputError
        A zip that is not readable or corrupt, parts over the size limit, an XML part with a
        DTD, no worksheet, a sheet over the row, column or cell limits, or anything else
        openpyxl cannot read.
    """
    _check_archive(data, name)
    with warnings.catch_warnings():  # openpyxl's notes on styles are not the user's concern
        warnings.simplefilter("ignore")
        try:
            book = _open_workbook(io.BytesIO(data))
        except MemoryError:
            raise
        except Exception as exc:  # noqa: BLE001 - any failure to parse the user's file
            raise InputError(
                f"not a readable .xlsx workbook ({exc.__class__.__name__}: {excerpt(exc)})",
                file=name,
            ) from None
        try:
            sheet = _first_worksheet(book, name)
            _check_dimension(sheet, name)
            return _bounded_rows(sheet, name)
        except (InputError, MemoryError):
            raise
        except Exception as exc:  # noqa: BLE001 - a broken sheet part
            raise InputError(
                f"the first worksheet cannot be read ({exc.__class__.__name__}: {excerpt(exc)})",
                file=name,
            ) from None
        finally:
            book.close()
