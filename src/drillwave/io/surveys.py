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
``dega``, ``rad``. Documents with a DTD or entity declarations are refused whatever their
encoding (no entity is ever resolved); a ``trajectoryStation`` outside a ``trajectory`` is an
error.

Limits
------
Every file is read as a regular file (no device or FIFO) of at most :data:`MAX_SURVEY_BYTES`;
at most :data:`~drillwave.io.delimited.MAX_SURVEY_ROWS` rows and
:data:`~drillwave.io.delimited.MAX_SURVEY_COLUMNS` cells per row are read; a header cell longer
than :data:`~drillwave.io.survey_table.MAX_HEADER_CELL_CHARS` is not a column name; a
spreadsheet is checked before it is parsed (:mod:`drillwave.io.xlsx`). Text is UTF-8, UTF-16
or UTF-8/16 with a byte-order mark, else Latin-1 (:mod:`drillwave.io.delimited`).

Tie-in: the first station's position is the file's listed TVD / north / east on its first row
when those columns exist, else TVD = first MD (a vertical hole above the first station) and
north = east = 0; the ``tie_in_*`` arguments override both.

A listed dogleg column is checked against the minimum-curvature DLS of the file's own angles:
where they differ by more than rounding to two decimals explains
(:func:`drillwave.well.survey.listed_dls_tolerance_deg_per_30m`), :func:`read_survey`'s survey
carries a warning (:func:`drillwave.well.survey.listed_dls_warnings`), in the file's unit system.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from drillwave.errors import InputError
from drillwave.io.delimited import (  # noqa: F401 - re-exported
    MAX_SURVEY_COLUMNS,
    MAX_SURVEY_ROWS,
    decode_survey_text,
    text_rows,
)
from drillwave.io.files import read_bytes
from drillwave.io.survey_table import (  # noqa: F401 - re-exported
    COLUMN_SYNONYMS,
    UNIT_SUFFIXED_NAMES,
    SurveyTable,
    _length_factor,
    _table_from_rows,
)
from drillwave.io.witsml import WITSML_NAMESPACE, witsml_table  # noqa: F401 - re-exported
from drillwave.io.xlsx import xlsx_rows
from drillwave.well.survey import (
    LISTED_ROUNDING,
    Survey,
    listed_dls_warnings,
    survey_from_stations,
)

MAX_SURVEY_BYTES = 16 * 1024 * 1024
"""Largest survey file read [bytes] (16 MiB; 10,000 stations of 20 columns are about 2 MB)."""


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
    data = read_bytes(p, what="survey file", file=name, max_bytes=MAX_SURVEY_BYTES)
    if not data.strip():
        raise InputError("survey file is empty", file=name)
    suffix = p.suffix.lower()
    if suffix in (".xlsx", ".xlsm") or (
        suffix not in (".xml", ".witsml") and data[:4] == b"PK\x03\x04"
    ):
        rows = xlsx_rows(data, name)
        return _table_from_rows(rows, name, depth_unit, decimal_comma=True)
    text = decode_survey_text(data, file=name)
    if not text.strip():
        raise InputError("survey file is empty", file=name)
    if suffix in (".xml", ".witsml") or text.lstrip().startswith("<"):
        return witsml_table(data, name, depth_unit)
    try:
        rows, delimiter = text_rows(text)
    except InputError as exc:
        raise exc.located(file=name) from None
    return _table_from_rows(rows, name, depth_unit, decimal_comma=delimiter != ",")


def _first(values) -> float | None:
    if values is None or values.size == 0 or not np.isfinite(values[0]):
        return None
    return float(values[0])
