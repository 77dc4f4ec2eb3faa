"""Survey columns as read from a file (:class:`SurveyTable`) and the table of a header row and
data rows, shared by the delimited-text and spreadsheet readers (:mod:`drillwave.io.surveys`
documents the rules).

Header cells are matched exactly, never by a pattern that can backtrack: a cell longer than
:data:`MAX_HEADER_CELL_CHARS` is not a column name, and the unit in brackets is found by
scanning from the end of the cell (linear in its length).
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import numpy as np

from drillwave.errors import InputError, excerpt
from drillwave.units import convert, unit_of

MAX_HEADER_CELL_CHARS = 200
"""Longest header cell read as a column name [characters] (``Dogleg Severity [deg/100ft]`` is
27); a longer cell is not a name, whatever the delimiter."""
MAX_UNIT_CHARS = 40
"""Longest unit text looked up (``deg/100ft`` is 9 characters)."""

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
_DECIMAL_COMMA = re.compile(r"^[-+]?(?:\d+,\d*|,\d+)(?:[eE][-+]?\d+)?$")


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


def _shown(text) -> str:
    """A cell or unit as messages quote it: one line, at most 40 characters."""
    return excerpt(text, 40)


def _short_unit(unit: str, kind: str, *, file: str, where: str) -> None:
    if len(unit) > MAX_UNIT_CHARS:
        raise InputError(
            f"unit '{_shown(unit)}' is not {kind} (longer than {MAX_UNIT_CHARS} characters)",
            file=file,
            where=where,
        )


def _length_factor(unit: str, *, file: str, where: str) -> float:
    """Metres per ``unit``; InputError if the unit is unknown or not a length."""
    _short_unit(unit, "a length unit", file=file, where=where)
    try:
        factor = convert(1.0, unit, "m")
    except InputError as exc:
        raise InputError(
            f"depth unit '{_shown(unit)}' is not a length unit ({exc.message})",
            file=file,
            where=where,
        ) from None
    return factor


def _angle_factor(unit: str, *, file: str, where: str) -> float:
    _short_unit(unit, "an angle unit", file=file, where=where)
    try:
        return convert(1.0, unit, "deg")
    except InputError as exc:
        raise InputError(
            f"unit '{_shown(unit)}' is not an angle unit ({exc.message})", file=file, where=where
        ) from None


def _dls_factor(unit: str, *, file: str, where: str) -> float:
    _short_unit(unit, "a dogleg-severity unit", file=file, where=where)
    try:
        return convert(1.0, unit, "deg/30m")
    except InputError as exc:
        raise InputError(
            f"unit '{_shown(unit)}' is not a dogleg-severity unit such as deg/30m or "
            f"deg/100ft ({exc.message})",
            file=file,
            where=where,
        ) from None


def _split_bracket(s: str) -> tuple[str, str] | None:
    """(name, unit) of ``name [unit]`` or ``name (unit)`` ending the cell, or None.

    The unit is the text between the cell's last bracket and the nearest opening one after
    the previous closing bracket (a unit holds no bracket of its kind), found by scanning from
    the end: linear in the cell's length (the regular expression it replaces backtracked,
    33 s on a 100 kB cell).
    """
    s = s.rstrip()
    if len(s) < 2 or s[-1] not in "])":
        return None
    close = s[-1]
    opening = "[" if close == "]" else "("
    previous_close = s.rfind(close, 0, len(s) - 1)
    start = s.find(opening, previous_close + 1, len(s) - 1)
    if start < 0:
        return None
    return s[:start].rstrip(), s[start + 1 : -1]


def _parse_header_cell(text: str) -> tuple[str | None, str | None]:
    """(column key or None, unit or None) of one header cell; a cell longer than
    :data:`MAX_HEADER_CELL_CHARS` is not a name."""
    if len(text) > MAX_HEADER_CELL_CHARS:
        return None, None
    s = " ".join(text.split())
    if not s:
        return None, None
    lowered = s.lower()
    if lowered in UNIT_SUFFIXED_NAMES:
        return UNIT_SUFFIXED_NAMES[lowered]
    if lowered in COLUMN_SYNONYMS:
        return COLUMN_SYNONYMS[lowered], None
    parts = _split_bracket(s)
    if parts is not None:
        name, unit = parts[0].lower().strip(), parts[1].strip()
        if name in COLUMN_SYNONYMS:
            return COLUMN_SYNONYMS[name], unit or None
    return None, None


def _listed(cells, most: int = 12) -> str:
    """The non-empty cells quoted and excerpted, at most ``most`` of them."""
    shown = [f"'{_shown(c)}'" for c in cells if c]
    more = f" and {len(shown) - most} more" if len(shown) > most else ""
    return ", ".join(shown[:most]) + more


def _is_unit_name(text: str) -> bool:
    if len(text) > MAX_UNIT_CHARS:
        return False
    try:
        unit_of(text)
    except InputError:
        return False
    return True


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
                        f"'{_shown(_cell_text(cells[columns[key]]))}' and "
                        f"'{_shown(_cell_text(cells[j]))}'",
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
            found = _listed(headers)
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
                f"{_listed(found)}; need MD, inclination and azimuth "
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
                f"the header says depths are in '{_shown(file_depth_unit)}' but the depth "
                f"unit '{_shown(depth_unit)}' was given; drop the depth-unit option or fix the "
                "header"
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
                        f"column '{_shown(title)}' is empty; every station needs MD, inclination "
                        f"and azimuth",
                        where=f"row {number}",
                    )
                values[key].append(math.nan)
                continue
            x = _number(raw, decimal_comma)
            if x is None:
                raise InputError(
                    f"column '{_shown(title)}': '{_shown(_cell_text(raw))}' is not a number",
                    where=f"row {number}",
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
