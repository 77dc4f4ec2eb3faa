"""Delimited-text survey files (CSV / TSV / TXT): their encoding and their rows.

The text is UTF-8, or UTF-8/16/32 with a byte-order mark, or UTF-16 without one (recognised by
its zero bytes); a file that is none of these is read as Latin-1 (older Windows exports with
``°`` in a header), since every survey number is ASCII in any of them. At most
:data:`MAX_SURVEY_ROWS` lines and :data:`MAX_SURVEY_COLUMNS` cells per row are read.
"""

from __future__ import annotations

import codecs
import csv
import io

from drillwave.errors import InputError
from drillwave.io.files import decode_text

MAX_SURVEY_ROWS = 100_000
"""Most rows (lines) of a survey file or sheet (a survey of 10,000 stations is large; reading
100,000 rows takes about 5-10 s)."""
MAX_SURVEY_COLUMNS = 1_024
"""Most cells in one row of a survey file or sheet (a survey report has about 20 columns)."""
MAX_CELL_CHARS = 10_000
"""Longest cell of a delimited file [characters] (the csv module's own limit is 131,072)."""

_BOMS = (codecs.BOM_UTF8, codecs.BOM_UTF16_LE, codecs.BOM_UTF16_BE, codecs.BOM_UTF32_BE)


def decode_survey_text(data: bytes, *, file: str) -> str:
    """The text of a survey file's bytes (the module docstring lists the encodings).

    Parameters
    ----------
    data : bytes
        The file's contents.
    file : str
        How errors name the file.

    Returns
    -------
    str

    Raises
    ------
    InputError
        UTF-16 (by its byte-order mark or its zero bytes) that does not decode, naming the
        encoding and the byte.
    """
    if data.startswith(_BOMS):
        return decode_text(data, what="survey file", file=file)
    if b"\x00" in data[:4096]:
        # UTF-16 without a byte-order mark: ASCII text has a zero in every other byte
        head = data[:4096]
        even, odd = head[0::2].count(0), head[1::2].count(0)
        encoding = "utf-16-le" if odd > even else "utf-16-be"
        try:
            return data.decode(encoding)
        except UnicodeDecodeError as exc:
            raise InputError(
                f"the survey file has zero bytes but is not {encoding.upper()} text (byte "
                f"{exc.start}); save it as UTF-8 or UTF-16 text",
                file=file,
            ) from None
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError:
        return data.decode("latin-1")


def text_rows(text: str) -> tuple[list[tuple[int, list[str]]], str | None]:
    """Rows of a delimited text file as (line number, cells) and the delimiter used.

    Delimiter: tab if any line has one, else ``;``, else ``,``, else runs of whitespace.

    Parameters
    ----------
    text : str
        The file's text.

    Returns
    -------
    rows : list of (int, list of str)
        The line number and the stripped cells of every line (blank lines included).
    delimiter : str or None
        ``None`` for runs of whitespace.

    Raises
    ------
    InputError
        Without a file: more than :data:`MAX_SURVEY_ROWS` lines, a row of more than
        :data:`MAX_SURVEY_COLUMNS` cells, a cell longer than :data:`MAX_CELL_CHARS`, or text
        the csv module cannot read (``where`` the row).
    """
    count = text.count("\n") + 1
    if count > MAX_SURVEY_ROWS:
        raise InputError(
            f"the survey file has {count:,} lines; at most {MAX_SURVEY_ROWS:,} are read"
        )
    lines = text.splitlines()
    if any("\t" in ln for ln in lines):
        delimiter = "\t"
    elif any(";" in ln for ln in lines):
        delimiter = ";"
    elif any("," in ln for ln in lines):
        delimiter = ","
    else:
        delimiter = None
    rows: list[tuple[int, list[str]]] = []
    if delimiter is None:
        for number, line in enumerate(lines, start=1):
            rows.append((number, _checked(line.split(), number)))
        return rows, None
    reader = csv.reader(io.StringIO(text, newline=""), delimiter=delimiter)
    previous = 0
    try:
        for cells in reader:
            rows.append((previous + 1, _checked([c.strip() for c in cells], previous + 1)))
            previous = reader.line_num
    except csv.Error as exc:
        raise InputError(
            f"not a readable delimited text file ({exc})", where=f"row {previous + 1}"
        ) from None
    return rows, delimiter


def _checked(cells: list[str], number: int) -> list[str]:
    if len(cells) > MAX_SURVEY_COLUMNS:
        raise InputError(
            f"{len(cells):,} cells in one row; a survey row has at most {MAX_SURVEY_COLUMNS:,}",
            where=f"row {number}",
        )
    longest = max((len(c) for c in cells), default=0)
    if longest > MAX_CELL_CHARS:
        raise InputError(
            f"a cell of {longest:,} characters; a survey cell has at most {MAX_CELL_CHARS:,}",
            where=f"row {number}",
        )
    return cells
