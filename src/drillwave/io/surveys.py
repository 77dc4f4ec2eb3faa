"""Survey readers: CSV / TSV / TXT, XLSX and WITSML 1.4.1 trajectory XML.

:func:`read_survey` returns a validated :class:`~drillwave.well.survey.Survey` (minimum
curvature computed); :func:`read_survey_table` returns the columns as read (MD, inclination,
azimuth and any listed TVD, north, east, dogleg), converted to metres / degrees, for checks
against the file's own values.

Text and spreadsheet files
--------------------------
* The format is chosen by extension (``.xlsx``/``.xlsm``: spreadsheet, first sheet; ``.xml``/
  ``.witsml``: WITSML) and otherwise by content (a zip signature is a spreadsheet, a leading
  ``<`` is XML, anything else is delimited text).
* Delimiter: tab if any line has one, else ``;``, else ``,``, else runs of whitespace. With a
  delimiter other than ``,`` a decimal comma (``49,33``) is read as a decimal point.
* The header row is the first row with at least two recognised column names, found among any
  title and blank rows above it. Names are matched exactly (case and repeated blanks aside)
  against :data:`COLUMN_SYNONYMS`, never by substring; a unit in brackets follows the name
  (``MD[m]``, ``MD (ft)``, ``Dogleg [deg/30m]``), and ``md_m``-style names carry their unit. A row
  of units directly under the header (``m, deg, deg``) is understood too.
* A file whose first non-blank row is all numbers has no header: its columns are MD,
  inclination, azimuth and optionally TVD (3 or 4 columns, as the ISCWSA example files).
* Depth unit: the header's bracket, else the ``depth_unit`` argument, else **metres**. A
  header unit that contradicts ``depth_unit`` is an error. Angles are degrees unless a bracket
  says otherwise; a dogleg column without a unit is per 30 m (metres) or per 100 ft (feet).
* The data block starts under the header and ends at the first row whose MD, inclination and
  azimuth cells are all empty, or whose MD cell is text with the others empty (a footer).
  Later rows are ignored unless they hold numbers again (an error: data after a gap). Inside
  the block a missing or non-numeric cell is an error naming the row and the column.

WITSML 1.4.1
------------
``<trajectorys><trajectory><trajectoryStation><md uom="m">…</md><incl uom="dega">…</incl>
<azi uom="dega">…</azi>…`` in the namespace ``http://www.witsml.org/schemas/1series`` (or
none); the first ``trajectory`` is read. Length uoms ``m``, ``ft``, ``ftUS`` ...; angle uoms
``dega``, ``rad``. Documents with a DTD or entity declarations are refused (no entity is ever
resolved).

Tie-in: the first station's position is the file's listed TVD / north / east on its first row
when those columns exist, else TVD = first MD (a vertical hole above the first station) and
north = east = 0; the ``tie_in_*`` arguments override both.

A listed dogleg column is checked against the minimum-curvature DLS of the file's own angles:
where they differ by more than rounding to two decimals explains
(:func:`drillwave.well.survey.listed_dls_tolerance_deg_per_30m`), :func:`read_survey`'s survey
carries a warning (:func:`drillwave.well.survey.listed_dls_warnings`), in the file's unit system.
"""

from __future__ import annotations

import csv
import io
import math
import re
import xml.etree.ElementTree as ET
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from drillwave.errors import InputError
from drillwave.units import convert, unit_of
from drillwave.well.survey import (
    LISTED_ROUNDING,
    Survey,
    listed_dls_warnings,
    survey_from_stations,
)

WITSML_NAMESPACE = "http://www.witsml.org/schemas/1series"

COLUMN_SYNONYMS: dict[str, str] = {
    # measured depth
    "md": "md",
    "measured depth": "md",
    "meas. depth": "md",
    "meas depth": "md",
    "depth": "md",
    "mdepth": "md",
    "measured_depth": "md",
    # inclination
    "inc": "inc",
    "inc.": "inc",
    "incl": "inc",
    "incl.": "inc",
    "inclination": "inc",
    # azimuth
    "azi": "azi",
    "azi.": "azi",
    "az": "azi",
    "azim": "azi",
    "azim.": "azi",
    "azimuth": "azi",
    "true azimuth": "azi",
    "azimuth true": "azi",
    "grid azimuth": "azi",
    "azimuth grid": "azi",
    "azi true": "azi",
    "azi grid": "azi",
    "direction": "azi",
    # true vertical depth
    "tvd": "tvd",
    "true vertical depth": "tvd",
    # local coordinates
    "north": "north",
    "n": "north",
    "n/s": "north",
    "ns": "north",
    "n-s": "north",
    "+n/-s": "north",
    "local north": "north",
    "north/south": "north",
    "dispns": "north",
    "east": "east",
    "e": "east",
    "e/w": "east",
    "ew": "east",
    "e-w": "east",
    "+e/-w": "east",
    "local east": "east",
    "east/west": "east",
    "dispew": "east",
    # dogleg severity
    "dogleg": "dls",
    "dog leg": "dls",
    "dls": "dls",
    "dogleg severity": "dls",
    "dog leg severity": "dls",
    "dleg": "dls",
    # vertical section (recognised, not used)
    "vertical section": "vs",
    "vs": "vs",
    "vsec": "vs",
    "v.sec": "vs",
    "v. sec": "vs",
}
"""Exact header names (lower case, blanks collapsed) and the column they denote."""

UNIT_SUFFIXED_NAMES: dict[str, tuple[str, str]] = {
    "md_m": ("md", "m"),
    "md_ft": ("md", "ft"),
    "inc_deg": ("inc", "deg"),
    "inc_rad": ("inc", "rad"),
    "azi_deg": ("azi", "deg"),
    "azi_rad": ("azi", "rad"),
    "inclination_deg": ("inc", "deg"),
    "azimuth_deg": ("azi", "deg"),
    "tvd_m": ("tvd", "m"),
    "tvd_ft": ("tvd", "ft"),
    "north_m": ("north", "m"),
    "north_ft": ("north", "ft"),
    "east_m": ("east", "m"),
    "east_ft": ("east", "ft"),
    "dls_deg_per_30m": ("dls", "deg/30m"),
    "dls_deg_per_100ft": ("dls", "deg/100ft"),
}
"""Header names that carry their unit (drillwave's own JSON/CSV keys)."""

_COLUMN_TITLES = {
    "md": "MD",
    "inc": "inclination",
    "azi": "azimuth",
    "tvd": "TVD",
    "north": "north",
    "east": "east",
    "dls": "dogleg",
    "vs": "vertical section",
}
_REQUIRED = ("md", "inc", "azi")
_DEPTH_COLUMNS = ("md", "tvd", "north", "east", "vs")
_BRACKETED = re.compile(r"^(.*?)\s*(?:\[([^\]]*)\]|\(([^)]*)\))\s*$")
_DECIMAL_COMMA = re.compile(r"^[-+]?(?:\d+,\d*|,\d+)(?:[eE][-+]?\d+)?$")

_WITSML_LENGTH_UOM = {
    "m": "m",
    "ft": "ft",
    "ftUS": "survey_foot",
    "usft": "survey_foot",
    "km": "km",
    "cm": "cm",
    "mm": "mm",
    "in": "in",
}
_WITSML_ANGLE_UOM = {"dega": "deg", "deg": "deg", "rad": "rad"}


@dataclass(frozen=True, eq=False)
class SurveyTable:
    """Survey columns as read from a file, in metres and degrees.

    Attributes
    ----------
    path : str
        The file.
    md_m, inc_deg, azi_deg : ndarray, shape (n,)
        Measured depth [m], inclination [deg], azimuth [deg] as listed (not yet validated).
    tvd_m, north_m, east_m : ndarray or None
        Listed positions [m] where the file has those columns (NaN for an empty cell).
    dls_deg_per_30m : ndarray or None
        Listed dogleg severity [deg/30 m] (NaN for an empty cell).
    labels : tuple of str
        Where each station is in the file (``"row 7"``, ``"trajectoryStation[3]"``).
    headers : tuple of str
        The header cells as found (empty for a file without a header).
    depth_unit : str
        The depth unit the file was read in.
    """

    path: str
    md_m: np.ndarray
    inc_deg: np.ndarray
    azi_deg: np.ndarray
    tvd_m: np.ndarray | None
    north_m: np.ndarray | None
    east_m: np.ndarray | None
    dls_deg_per_30m: np.ndarray | None
    labels: tuple[str, ...]
    headers: tuple[str, ...]
    depth_unit: str


# ---------------------------------------------------------------------------------------------
# Public entry points
# ---------------------------------------------------------------------------------------------


def read_survey(
    path,
    *,
    depth_unit: str | None = None,
    tie_in_tvd_m: float | None = None,
    tie_in_north_m: float | None = None,
    tie_in_east_m: float | None = None,
) -> Survey:
    """Read a survey file and compute its well path by minimum curvature.

    Parameters
    ----------
    path : str or Path
        CSV / TSV / TXT, XLSX or WITSML 1.4.1 trajectory XML (see the module docstring).
    depth_unit : str, optional
        Unit of depths where the file does not say (``"m"`` or ``"ft"``); metres when neither
        the file nor this argument says.
    tie_in_tvd_m, tie_in_north_m, tie_in_east_m : float, optional
        Position of the first station [m]; default from the file (module docstring).

    Returns
    -------
    Survey
        With ``source`` the file name.

    Raises
    ------
    InputError
        With ``file=path`` and ``where`` the row / column / station: missing or empty file,
        no recognisable header or data, a missing column, a non-numeric cell, a unit that is
        unknown or of the wrong kind, or a broken survey rule (MD increasing, inclination in
        [0, 180], finite values, at least two stations).
    """
    table = read_survey_table(path, depth_unit=depth_unit)
    md = table.md_m
    tie_tvd = tie_in_tvd_m
    if tie_tvd is None:
        listed = _first(table.tvd_m)
        tie_tvd = listed if listed is not None else float(md[0]) if md.size else 0.0
    tie_n = tie_in_north_m
    if tie_n is None:
        tie_n = _first(table.north_m) or 0.0
    tie_e = tie_in_east_m
    if tie_e is None:
        tie_e = _first(table.east_m) or 0.0
    survey = survey_from_stations(
        table.md_m,
        table.inc_deg,
        table.azi_deg,
        source=table.path,
        file=table.path,
        tie_in_tvd_m=tie_tvd,
        tie_in_north_m=tie_n,
        tie_in_east_m=tie_e,
        station_labels=list(table.labels) if table.labels else None,
    )
    return survey.with_warnings(*_dls_warnings(table, survey))


def _dls_warnings(table: SurveyTable, survey: Survey) -> tuple[str, ...]:
    """The warning of a listed DLS column that disagrees with the computed one, in the file's
    unit system (feet: oilfield)."""
    if table.dls_deg_per_30m is None:
        return ()
    try:
        metres = _length_factor(table.depth_unit, file=table.path, where="depth unit")
    except InputError:
        metres = 1.0
    units = "oilfield" if abs(metres - 0.3048) < 1e-5 else "si"  # ft or US survey ft
    return listed_dls_warnings(
        survey,
        table.dls_deg_per_30m,
        labels=list(table.labels) if table.labels else None,
        units=units,
        md_step_m=LISTED_ROUNDING * metres,
    )


def read_survey_table(path, *, depth_unit: str | None = None) -> SurveyTable:
    """Read the columns of a survey file (MD, inclination, azimuth, listed positions).

    Errors as :func:`read_survey`; no survey rule (MD order, inclination range) is checked
    here.

    Parameters
    ----------
    path : str or Path
        CSV / TSV / TXT, XLSX or WITSML 1.4.1 trajectory XML (see the module docstring).
    depth_unit : str, optional
        Unit of depths where the file does not say (``"m"`` or ``"ft"``); metres when neither
        the file nor this argument says.

    Returns
    -------
    SurveyTable
    """
    name = str(path)
    if depth_unit is not None:
        try:
            _length_factor(depth_unit, file=name, where="depth unit")
        except InputError as exc:
            raise InputError(exc.message, parameter="depth_unit") from None
    p = Path(path)
    try:
        data = p.read_bytes()
    except FileNotFoundError:
        raise InputError("survey file not found", file=name) from None
    except IsADirectoryError:
        raise InputError("is a directory, not a survey file", file=name) from None
    except OSError as exc:
        raise InputError(
            f"cannot read the survey file ({exc.strerror or exc})", file=name
        ) from None
    if not data.strip():
        raise InputError("survey file is empty", file=name)
    suffix = p.suffix.lower()
    if suffix in (".xlsx", ".xlsm") or (
        suffix not in (".xml", ".witsml") and data[:4] == b"PK\x03\x04"
    ):
        rows = _xlsx_rows(data, name)
        return _table_from_rows(rows, name, depth_unit, decimal_comma=True)
    text = _decode(data)
    if suffix in (".xml", ".witsml") or text.lstrip().startswith("<"):
        return _witsml_table(data, text, name, depth_unit)
    try:
        rows, delimiter = _text_rows(text)
    except InputError as exc:
        raise exc.located(file=name) from None
    return _table_from_rows(rows, name, depth_unit, decimal_comma=delimiter != ",")


# ---------------------------------------------------------------------------------------------
# Helpers: cells, units
# ---------------------------------------------------------------------------------------------


def _first(values) -> float | None:
    if values is None or values.size == 0 or not np.isfinite(values[0]):
        return None
    return float(values[0])


def _decode(data: bytes) -> str:
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError:
        return data.decode("latin-1")


def _is_empty(value) -> bool:
    return value is None or (isinstance(value, str) and not value.strip())


def _number(value, decimal_comma: bool) -> float | None:
    """The cell as a float, or None when it is not a number (empty cells: not a number)."""
    if isinstance(value, bool):
        return None
    if isinstance(value, int | float):
        return float(value)
    if not isinstance(value, str):
        return None
    s = value.strip()
    if decimal_comma and _DECIMAL_COMMA.match(s):
        s = s.replace(",", ".")
    if not s or s.lower().lstrip("+-") in ("nan", "inf", "infinity"):
        # textual nan/inf are not survey numbers
        return None
    try:
        return float(s)
    except ValueError:
        return None


def _cell_text(value) -> str:
    if value is None:
        return ""
    if isinstance(value, float) and value.is_integer():
        return str(int(value))
    return str(value).strip()


def _length_factor(unit: str, *, file: str, where: str) -> float:
    """Metres per ``unit``; InputError if the unit is unknown or not a length."""
    try:
        factor = convert(1.0, unit, "m")
    except InputError as exc:
        raise InputError(
            f"depth unit '{unit}' is not a length unit ({exc.message})", file=file, where=where
        ) from None
    return factor


def _angle_factor(unit: str, *, file: str, where: str) -> float:
    try:
        return convert(1.0, unit, "deg")
    except InputError as exc:
        raise InputError(
            f"unit '{unit}' is not an angle unit ({exc.message})", file=file, where=where
        ) from None


def _dls_factor(unit: str, *, file: str, where: str) -> float:
    try:
        return convert(1.0, unit, "deg/30m")
    except InputError as exc:
        raise InputError(
            f"unit '{unit}' is not a dogleg-severity unit such as deg/30m or "
            f"deg/100ft ({exc.message})",
            file=file,
            where=where,
        ) from None


def _parse_header_cell(text: str) -> tuple[str | None, str | None]:
    """(column key or None, unit or None) of one header cell."""
    s = " ".join(text.split())
    if not s:
        return None, None
    lowered = s.lower()
    if lowered in UNIT_SUFFIXED_NAMES:
        return UNIT_SUFFIXED_NAMES[lowered]
    if lowered in COLUMN_SYNONYMS:
        return COLUMN_SYNONYMS[lowered], None
    m = _BRACKETED.match(s)
    if m:
        name = m.group(1).lower().strip()
        unit = (m.group(2) if m.group(2) is not None else m.group(3)).strip()
        if name in COLUMN_SYNONYMS:
            return COLUMN_SYNONYMS[name], unit or None
    return None, None


def _is_unit_name(text: str) -> bool:
    try:
        unit_of(text)
    except InputError:
        return False
    return True


# ---------------------------------------------------------------------------------------------
# Row sources
# ---------------------------------------------------------------------------------------------


def _text_rows(text: str) -> tuple[list[tuple[int, list[str]]], str | None]:
    """Rows of a delimited text file as (line number, cells) and the delimiter used."""
    lines = [ln for ln in text.splitlines() if ln.strip()]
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
        for number, line in enumerate(text.splitlines(), start=1):
            rows.append((number, line.split()))
        return rows, None
    reader = csv.reader(io.StringIO(text, newline=""), delimiter=delimiter)
    previous = 0
    try:
        for cells in reader:
            rows.append((previous + 1, [c.strip() for c in cells]))
            previous = reader.line_num
    except csv.Error as exc:
        raise InputError(
            f"not a readable delimited text file ({exc})", where=f"row {previous + 1}"
        ) from None
    return rows, delimiter


def _xlsx_rows(data: bytes, name: str) -> list[tuple[int, list]]:
    try:
        import openpyxl
    except ImportError:  # pragma: no cover - openpyxl is a dependency
        raise InputError("reading .xlsx needs openpyxl", file=name) from None
    try:
        book = openpyxl.load_workbook(io.BytesIO(data), read_only=True, data_only=True)
    except (zipfile.BadZipFile, KeyError, ValueError, OSError) as exc:
        raise InputError(f"not a readable .xlsx workbook ({exc})", file=name) from None
    try:
        if not book.worksheets:
            raise InputError("workbook has no sheets", file=name)
        sheet = book.worksheets[0]
        return [
            (number, list(values))
            for number, values in enumerate(sheet.iter_rows(min_row=1, values_only=True), start=1)
        ]
    finally:
        book.close()


# ---------------------------------------------------------------------------------------------
# Tables from rows (text and spreadsheets)
# ---------------------------------------------------------------------------------------------


def _table_from_rows(rows, name: str, depth_unit: str | None, *, decimal_comma: bool):
    try:
        return _table_from_rows_inner(rows, name, depth_unit, decimal_comma)
    except InputError as exc:
        raise exc.located(file=name) from None


def _table_from_rows_inner(rows, name, depth_unit, decimal_comma):
    header_at = None  # index into rows
    columns: dict[str, int] = {}
    units: dict[str, str | None] = {}
    first_data = None
    hinted: list[tuple[int, list[str]]] = []  # title rows with one recognised name
    for k, (number, cells) in enumerate(rows):
        if all(_is_empty(c) for c in cells):
            continue
        nonempty = [c for c in cells if not _is_empty(c)]
        if all(_number(c, decimal_comma) is not None for c in nonempty):
            first_data = k
            break
        parsed = [_parse_header_cell(_cell_text(c)) for c in cells]
        recognised = [(j, key, unit) for j, (key, unit) in enumerate(parsed) if key is not None]
        if len(recognised) >= 2:
            header_at = k
            for j, key, unit in recognised:
                if key in columns:
                    raise InputError(
                        f"two columns are the {_COLUMN_TITLES[key]}: "
                        f"'{_cell_text(cells[columns[key]])}' and '{_cell_text(cells[j])}'",
                        where=f"row {number}",
                    )
                columns[key] = j
                units[key] = unit
            break
        if recognised:
            hinted.append((number, [_cell_text(c) for c in nonempty]))

    if header_at is None and first_data is None:
        raise InputError(
            "no survey data found: no header row naming MD, inclination and azimuth "
            "columns and no numeric rows"
        )

    headers: tuple[str, ...] = ()
    if header_at is not None:
        number, cells = rows[header_at]
        headers = tuple(_cell_text(c) for c in cells)
        missing = [key for key in _REQUIRED if key not in columns]
        if missing:
            found = ", ".join(f"'{h}'" for h in headers if h)
            need = ", ".join(_COLUMN_TITLES[key] for key in missing)
            raise InputError(
                f"missing {need} column{'s' if len(missing) > 1 else ''} in the header row "
                f"{number}; found headers: {found}. Recognised names include MD, Measured "
                f"Depth, Depth, Inc, Incl, Inclination, Azi, Az, Azimuth, with the unit in "
                f"brackets (MD[m], MD (ft))",
                where=f"column {_COLUMN_TITLES[missing[0]]}",
            )
        start = header_at + 1
        # an optional row of units right under the header
        for k in range(start, len(rows)):
            cells = rows[k][1]
            if all(_is_empty(c) for c in cells):
                continue
            candidate = {
                key: _cell_text(cells[j]) if j < len(cells) else "" for key, j in columns.items()
            }
            texts = [t for t in candidate.values() if t]
            if texts and all(_number(t, decimal_comma) is None and _is_unit_name(t) for t in texts):
                for key, text in candidate.items():
                    if text and units.get(key) is None:
                        units[key] = text
                start = k + 1
            break
    else:
        if hinted:
            number, found = hinted[0]
            raise InputError(
                f"could not recognise the header row {number}: found headers "
                f"{', '.join(repr(h) for h in found)}; need MD, inclination and azimuth "
                f"columns (names such as MD, Inc, Azi, with the unit in brackets)",
                where=f"row {number}",
            )
        number, cells = rows[first_data]
        width = len(cells)
        while width and _is_empty(cells[width - 1]):
            width -= 1
        if width not in (3, 4):
            raise InputError(
                f"a survey without a header row must have 3 columns (MD, inclination, "
                f"azimuth) or 4 (with TVD); this one has {width}. Add a header row naming "
                f"the columns",
                where=f"row {number}",
            )
        columns = {"md": 0, "inc": 1, "azi": 2}
        if width == 4:
            columns["tvd"] = 3
        units = {key: None for key in columns}
        start = first_data

    # units
    file_depth_unit = next((units[k] for k in _DEPTH_COLUMNS if units.get(k)), None)
    if file_depth_unit is not None and depth_unit is not None:
        f_file = _length_factor(file_depth_unit, file=name, where=f"column {_COLUMN_TITLES['md']}")
        f_arg = _length_factor(depth_unit, file=name, where="depth unit")
        if not math.isclose(f_file, f_arg, rel_tol=1e-12):
            raise InputError(
                f"the header says depths are in '{file_depth_unit}' but the depth unit "
                f"'{depth_unit}' was given; drop the depth-unit option or fix the header"
            )
    chosen_depth = file_depth_unit or depth_unit or "m"
    factors: dict[str, float] = {}
    for key in columns:
        where = f"column {_COLUMN_TITLES[key]}"
        unit = units.get(key)
        if key in _DEPTH_COLUMNS:
            factors[key] = _length_factor(unit or chosen_depth, file=name, where=where)
        elif key in ("inc", "azi"):
            factors[key] = _angle_factor(unit or "deg", file=name, where=where)
        elif key == "dls":
            per_foot = math.isclose(
                _length_factor(chosen_depth, file=name, where=where), 0.3048, rel_tol=1e-5
            )
            default = "deg/100ft" if per_foot else "deg/30m"
            factors[key] = _dls_factor(unit or default, file=name, where=where)

    # data block
    values: dict[str, list[float]] = {key: [] for key in columns}
    labels: list[str] = []
    ended_at = None
    for number, cells in rows[start:]:

        def cell(key, cells=cells):
            j = columns[key]
            return cells[j] if j < len(cells) else None

        key_cells = [cell(key) for key in _REQUIRED]
        md_cell = key_cells[0]
        blank = all(_is_empty(c) for c in key_cells)
        footer = (
            not _is_empty(md_cell)
            and _number(md_cell, decimal_comma) is None
            and all(_is_empty(c) for c in key_cells[1:])
        )
        if ended_at is not None:
            if all(_number(c, decimal_comma) is not None for c in key_cells):
                raise InputError(
                    f"survey data resume after the end of the data block at row {ended_at}; "
                    f"remove the gap so the stations form one block",
                    where=f"row {number}",
                )
            continue
        if blank or footer:
            if labels:
                ended_at = number
            continue
        for key in columns:
            raw = cell(key)
            title = headers[columns[key]] if headers else _COLUMN_TITLES[key]
            if _is_empty(raw):
                if key in _REQUIRED:
                    raise InputError(
                        f"column '{title}' is empty; every station needs MD, inclination "
                        f"and azimuth",
                        where=f"row {number}",
                    )
                values[key].append(math.nan)
                continue
            x = _number(raw, decimal_comma)
            if x is None:
                raise InputError(
                    f"column '{title}': {_cell_text(raw)!r} is not a number", where=f"row {number}"
                )
            values[key].append(x * factors[key])
        labels.append(f"row {number}")
    if not labels:
        raise InputError("the survey has a header but no data rows")

    def col(key):
        return np.array(values[key], dtype=float) if key in values else None

    return SurveyTable(
        path=name,
        md_m=col("md"),
        inc_deg=col("inc"),
        azi_deg=col("azi"),
        tvd_m=col("tvd"),
        north_m=col("north"),
        east_m=col("east"),
        dls_deg_per_30m=col("dls"),
        labels=tuple(labels),
        headers=headers,
        depth_unit=chosen_depth,
    )


# ---------------------------------------------------------------------------------------------
# WITSML 1.4.1 trajectory
# ---------------------------------------------------------------------------------------------


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


def _child(element, name: str):
    for sub in element:
        if _local(sub.tag) == name:
            return sub
    return None


def _witsml_table(data: bytes, text: str, name: str, depth_unit: str | None) -> SurveyTable:
    if "<!DOCTYPE" in text or "<!ENTITY" in text:
        raise InputError(
            "XML with a DTD or entity declarations is not accepted "
            "(a WITSML trajectory needs neither)",
            file=name,
        )
    try:
        root = ET.fromstring(data)
    except ET.ParseError as exc:
        line = exc.position[0] if exc.position else None
        raise InputError(
            f"not well-formed XML ({exc})", file=name, where=f"line {line}" if line else None
        ) from None
    trajectories = [el for el in root.iter() if _local(el.tag) == "trajectory"]
    if not trajectories:
        raise InputError("no <trajectory> element: not a WITSML 1.4.1 trajectory", file=name)
    stations = [el for el in trajectories[0] if _local(el.tag) == "trajectoryStation"]
    if not stations:
        raise InputError("the trajectory has no <trajectoryStation> elements", file=name)

    def length_factor(uom, where):
        if uom is None:
            if depth_unit is None:
                raise InputError(
                    "length without a uom attribute (and no depth unit given)",
                    file=name,
                    where=where,
                )
            return _length_factor(depth_unit, file=name, where=where)
        unit = _WITSML_LENGTH_UOM.get(uom)
        if unit is None:
            raise InputError(
                f"length uom '{uom}' is not one of {', '.join(_WITSML_LENGTH_UOM)}",
                file=name,
                where=where,
            )
        factor = _length_factor(unit, file=name, where=where)
        if depth_unit is not None and not math.isclose(
            factor, _length_factor(depth_unit, file=name, where="depth unit"), rel_tol=1e-12
        ):
            raise InputError(
                f"the file says uom '{uom}' but the depth unit '{depth_unit}' "
                f"was given; drop the depth-unit option",
                file=name,
                where=where,
            )
        return factor

    def angle_factor(uom, where):
        unit = _WITSML_ANGLE_UOM.get(uom) if uom is not None else None
        if unit is None:
            raise InputError(
                f"angle uom {uom!r} is not one of {', '.join(_WITSML_ANGLE_UOM)}",
                file=name,
                where=where,
            )
        return convert(1.0, unit, "deg")

    def dls_factor(uom, where):
        if uom is None:
            raise InputError("dls without a uom attribute", file=name, where=where)
        unit = uom.replace("dega", "deg")
        return _dls_factor(unit, file=name, where=where)

    fields = {
        "md": ("md", length_factor),
        "inc": ("incl", angle_factor),
        "azi": ("azi", angle_factor),
        "tvd": ("tvd", length_factor),
        "north": ("dispNs", length_factor),
        "east": ("dispEw", length_factor),
        "dls": ("dls", dls_factor),
    }
    values: dict[str, list[float]] = {key: [] for key in fields}
    present = dict.fromkeys(fields, False)
    labels = []
    first_md = _child(stations[0], "md")
    md_uom = first_md.get("uom") if first_md is not None else None
    for i, station in enumerate(stations):
        uid = station.get("uid")
        label = f"trajectoryStation[{i}]" + (f" (uid {uid})" if uid else "")
        for key, (tag, factor_of) in fields.items():
            element = _child(station, tag)
            where = f"{label}.{tag}"
            if element is None or _is_empty(element.text):
                if key in _REQUIRED:
                    raise InputError(
                        f"<{tag}> is missing; every station needs md, incl and azi",
                        file=name,
                        where=label,
                    )
                values[key].append(math.nan)
                continue
            x = _number(element.text, decimal_comma=False)
            if x is None:
                raise InputError(
                    f"{element.text.strip()!r} is not a number", file=name, where=where
                )
            present[key] = True
            values[key].append(x * factor_of(element.get("uom"), where))
        labels.append(label)

    def col(key):
        return np.array(values[key], dtype=float) if present[key] or key in _REQUIRED else None

    return SurveyTable(
        path=name,
        md_m=col("md"),
        inc_deg=col("inc"),
        azi_deg=col("azi"),
        tvd_m=col("tvd"),
        north_m=col("north"),
        east_m=col("east"),
        dls_deg_per_30m=col("dls"),
        labels=tuple(labels),
        headers=(),
        depth_unit=_WITSML_LENGTH_UOM.get(md_uom, depth_unit or "m"),
    )
