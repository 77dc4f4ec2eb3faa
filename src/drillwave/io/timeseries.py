"""Time-series readers for imaging: CSV / TSV / TXT and LAS 2.0 logs of an input and an output
signal, to a :class:`TimeSeries` in SI.

The reader sits in the ``io`` layer, below :mod:`drillwave.imaging`, so it returns its own
:class:`TimeSeries` (the same fields as :class:`drillwave.imaging.record.Record`, checked as
strictly, every error naming the file row); :func:`drillwave.analysis.image_inputs.read_record`
makes the imaging ``Record`` of it.

Text files
----------
* Delimiter: the one of tab, ``;``, ``,`` (in that order of preference) that splits the first
  rows into the same number (> 1) of cells; else runs of whitespace.
* Header: the first non-blank row, unless all its cells are numbers (then the file has no
  header and its columns are known by number, ``1`` the first). A header cell is a name with
  an optional unit in brackets, ``Torque [ft.lbf]`` or ``Speed (rpm)``; drillwave's own
  unit-suffixed names (``time_s``, ``surface_rpm``, ``surface_torque_nm``, ``speed_rad_s``)
  carry theirs. A row of unit names right under the header is read as the units.
* Missing values: an empty cell, ``nan`` and :data:`NULL_VALUE` (−999.25, the LAS habit that
  rig exports keep) are missing; a run of them in a column used is an error naming the column
  and the file rows (fill or cut them: imaging needs every sample).

LAS files (``.las``, or text starting with ``~V``)
--------------------------------------------------
Read with lasio; the curves are the columns (known by mnemonic or by number, the index curve
``1``), their units those of the ``~C`` section; the LAS ``NULL`` value is missing.

Columns and units
-----------------
``time``, ``input`` and ``output`` name a column (its name as in the header, in any capitals,
without the bracketed unit) or give its 1-based number. Left out: ``time`` is the column
named ``time``/``t``/``time_s`` (else the first); ``input`` and ``output`` are
``surface_rpm`` and ``surface_torque_nm`` where the file has them (a ``drillwave simulate
--csv`` file), else the second and third columns of a three-column file; otherwise they
must be given. ``units`` maps a column (name or number) or a role (``"time"``, ``"input"``,
``"output"``) to a unit name (``{"torque": "ft*lbf", 5: "rpm"}``) for columns whose header
says none; a unit that contradicts the header's is an error. Every unit is converted to SI
with :mod:`drillwave.units`: rpm → rad/s (1 rpm = 2π/60 rad/s), ft·lbf → N·m
(1 ft·lbf = 1.3558179 N·m), ms → s. A time column without a unit is in seconds; a signal
without one is read as it is (its unit recorded as ``""``): the distances of an image and the
impedance relative to the first section do not depend on the signals' scale.
"""

from __future__ import annotations

import csv
import io
import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from drillwave.errors import InputError
from drillwave.io.files import read_text
from drillwave.io.timeseries_units import (
    LAS_UNITS,
    SUFFIX_UNITS,
    same_unit,
    si_unit,
    unit_text,
)
from drillwave.units import convert, unit_of

UNIFORM_TOLERANCE = 1e-3
"""Largest deviation of a time step from the mean step, relative [-] (as
:data:`drillwave.imaging.record.UNIFORM_TOLERANCE`); each step is held to half of it about
the median step, which keeps every step within it of the mean."""

MIN_SAMPLES = 16
"""Fewest samples of a record (as :func:`drillwave.imaging.record.record`)."""

MAX_ROWS = 1_000_000
"""Most data rows of a text file (2.8 h at 100 Hz; about 8 s to read): imaging needs minutes
of log, and a longer one is cut before it is read (each row's cells are held as text)."""

NULL_VALUE = -999.25
"""The missing-value marker of LAS files and of many rig exports [-]."""

WHAT = "time-series file"

TIME_NAMES = ("time", "t", "time_s", "elapsed time", "elapsed_time")
"""Column names (lower case) taken as the time column when ``time`` is left out."""

DEFAULT_INPUT = "surface_rpm"
DEFAULT_OUTPUT = "surface_torque_nm"
"""The input and output taken by default where a file has them (``simulate --csv``)."""

_BRACKETED = re.compile(r"^(.*?)\s*(?:\[([^\]]*)\]|\(([^)]*)\))\s*$")


@dataclass(frozen=True, eq=False)
class TimeSeries:
    """An input and an output read from a file, in SI, uniformly sampled.

    Attributes
    ----------
    time_s : numpy.ndarray
        Sample times [s], uniform (each step within half of :data:`UNIFORM_TOLERANCE` of the
        median step), increasing, at least :data:`MIN_SAMPLES`.
    input, output : numpy.ndarray
        The two signals in SI, finite.
    input_name, output_name : str
        The columns' names as the file gives them (their numbers for a file without a
        header).
    input_unit, output_unit : str
        SI unit of each signal (``"rad/s"``, ``"N*m"``; ``""`` when the file gives none).
    source : str
        The file.
    """

    time_s: np.ndarray
    input: np.ndarray
    output: np.ndarray
    input_name: str
    output_name: str
    input_unit: str
    output_unit: str
    source: str

    @property
    def fs_hz(self) -> float:
        """Sampling rate [Hz]."""
        return (self.time_s.size - 1) / float(self.time_s[-1] - self.time_s[0])


def read_timeseries(
    path,
    *,
    time=None,
    input=None,  # noqa: A002 - the signal's name in the dissertation's terms
    output=None,
    units: Mapping | None = None,
    fs_hz: float | None = None,
) -> TimeSeries:
    """Read an input and an output signal from a CSV or LAS file, in SI.

    Parameters
    ----------
    path : str or path-like
        The file (CSV / TSV / TXT or LAS 2.0; module docstring).
    time : str or int, optional
        The time column: a name or a 1-based number (default: a column named ``time``,
        ``t`` or ``time_s``, else the first). Not with ``fs_hz``.
    input : str or int, optional
        The excitation column (surface speed for torsional imaging); default as the module
        docstring says.
    output : str or int, optional
        The response column (surface torque); default as the module docstring says.
    units : mapping, optional
        Column name, column number or role (``"time"``, ``"input"``, ``"output"``) → unit
        name, for columns whose header gives none (``{"torque": "ft*lbf"}``).
    fs_hz : float, optional
        Sampling rate [Hz] of a file without a time column: sample ``k`` is at ``k / fs_hz``.

    Returns
    -------
    TimeSeries
        Time [s], input and output in SI, named as the file names them; ``source`` the path.

    Raises
    ------
    InputError
        Naming the file and the column or row: an unreadable or empty file, a missing column
        (the message lists the columns there are), a non-numeric cell, an unknown unit or one
        that contradicts the header, a run of missing values, a time column that is not
        uniform and increasing, fewer than 16 samples.
    """
    name = str(path)
    if fs_hz is not None:
        if time is not None:
            raise InputError(
                "give the time column or the sampling rate fs_hz, not both", parameter="fs_hz"
            )
        if isinstance(fs_hz, bool) or not isinstance(fs_hz, int | float) or not fs_hz > 0:
            raise InputError(f"fs_hz must be a number > 0 [Hz], got {fs_hz!r}", parameter="fs_hz")
        if not math.isfinite(fs_hz):
            raise InputError(f"fs_hz must be finite, got {fs_hz!r}", parameter="fs_hz")
    if units is not None and not isinstance(units, Mapping):
        raise InputError(
            f"units must be a mapping of column to unit name, got {units!r}", parameter="units"
        )
    text = read_text(path, what=WHAT, file=name)
    if not text.strip():
        raise InputError(f"the {WHAT} is empty", file=name)
    if Path(name).suffix.lower() == ".las" or text.lstrip().upper().startswith("~V"):
        table = _las_table(text, name)
    else:
        table = _text_table(text, name)
    return _record(table, name, time=time, input=input, output=output, units=units, fs_hz=fs_hz)


class _Table:
    """Columns as read: names, units (or None), values (NaN where missing), file rows."""

    def __init__(self, names, units, rows, numbered, *, values=None, cells=None, las=False):
        self.las: bool = las  # LAS unit mnemonics (capitals) are mapped by LAS_UNITS
        self.names: list[str] = names
        self.units: list[str | None] = units
        self.rows: np.ndarray = rows  # file line of each sample
        self.numbered: bool = numbered  # no header: columns known by number only
        self.n: int = len(rows)
        self._values = values  # (n_rows, n_columns) of a LAS file
        self._cells = cells  # the text rows' cells, converted a column at a time
        self._columns: dict[int, np.ndarray] = {}
        self.file = ""

    def column(self, j: int) -> np.ndarray:
        """Column ``j`` as floats (NaN where missing); a non-numeric cell is an error."""
        if self._values is not None:
            return self._values[:, j]
        if j not in self._columns:
            texts = [cells[j] if j < len(cells) else "" for cells in self._cells]
            try:  # numpy parses the whole column at once; a bad cell falls back below
                x = np.array(texts).astype(float)
            except ValueError:
                x = np.empty(len(texts))
                for i, text in enumerate(texts):
                    value = _number(text)
                    if value is None:
                        raise InputError(
                            f"{text!r} is not a number",
                            file=self.file,
                            where=f"row {int(self.rows[i])}, {self.label(j)}",
                        ) from None
                    x[i] = value
            x[x == NULL_VALUE] = math.nan
            self._columns[j] = x
        return self._columns[j]

    def label(self, j: int) -> str:
        return f"column {j + 1}" if self.numbered else f"column {self.names[j]}"

    def listing(self) -> str:
        if self.numbered:
            return f"the file has {len(self.names)} columns, 1 to {len(self.names)}"
        shown = ", ".join(
            f"{k + 1}: {n}" + (f" [{u}]" if u else "")
            for k, (n, u) in enumerate(zip(self.names, self.units, strict=True))
        )
        return f"the columns are {shown}"

    def find(self, key, role: str, name: str) -> int:
        """The index of the column ``key`` (a name or a 1-based number)."""
        if isinstance(key, bool):
            raise InputError(f"{role} must be a column name or number, got {key!r}", parameter=role)
        if isinstance(key, int | np.integer) or (isinstance(key, str) and key.strip().isdigit()):
            number = int(key)
            if not 1 <= number <= len(self.names):
                raise InputError(
                    f"no column {number} for the {role}: {self.listing()}",
                    file=name,
                    where=f"column {number}",
                )
            return number - 1
        if not isinstance(key, str) or not key.strip():
            raise InputError(f"{role} must be a column name or number, got {key!r}", parameter=role)
        wanted = _bare(key).lower()
        for exact in (True, False):
            for j, n in enumerate(self.names):
                if (n == key.strip()) if exact else (n.lower() == wanted):
                    return j
        raise InputError(
            f"no column '{key}' for the {role}: {self.listing()}", file=name, where=f"column {key}"
        )


def _bare(name: str) -> str:
    match = _BRACKETED.match(name.strip())
    return (match.group(1) if match else name).strip()


def _header_cell(cell: str) -> tuple[str, str | None]:
    """A header cell as (name, unit): ``Torque [ft.lbf]``, ``Speed (rpm)``, ``time_s``."""
    cell = " ".join(cell.split())
    match = _BRACKETED.match(cell)
    if match:
        unit = match.group(2) if match.group(2) is not None else match.group(3)
        return match.group(1).strip() or cell, unit.strip() or None
    lower = cell.lower()
    for suffix in sorted(SUFFIX_UNITS, key=len, reverse=True):
        if lower.endswith(suffix) and len(lower) > len(suffix):
            return cell, SUFFIX_UNITS[suffix]
    return cell, None


def _number(cell: str) -> float | None:
    """A cell as a float; NaN for a missing one (empty, nan, the null value); None for text."""
    s = cell.strip()
    if not s or s.lower() in ("nan", "na", "n/a", "null"):
        return math.nan
    try:
        x = float(s)
    except ValueError:
        return None
    return math.nan if x == NULL_VALUE else x


def _delimiter(lines: list[str]) -> str | None:
    sample = [line for line in lines if line.strip()][:20]
    for candidate in ("\t", ";", ","):
        counts = {len(next(csv.reader([line], delimiter=candidate))) for line in sample}
        if len(counts) == 1 and counts.pop() > 1:
            return candidate
    return None


def _text_table(text: str, name: str) -> _Table:
    count = text.count("\n")
    if count > MAX_ROWS + 10:  # a few header or blank lines aside
        raise InputError(
            f"the file has {count} lines; at most {MAX_ROWS} data rows are read (2.8 h at "
            "100 Hz): cut the log to the minutes to image",
            file=name,
        )
    lines = text.splitlines()
    delimiter = _delimiter(lines)
    rows: list[tuple[int, list[str]]] = []
    if delimiter is None:
        rows = [(k, line.split()) for k, line in enumerate(lines, start=1) if line.strip()]
    else:
        reader = csv.reader(io.StringIO(text, newline=""), delimiter=delimiter)
        previous = 0
        try:
            for cells in reader:
                if any(c.strip() for c in cells):
                    rows.append((previous + 1, [c.strip() for c in cells]))
                previous = reader.line_num
        except csv.Error as exc:
            raise InputError(
                f"not a readable delimited text file ({exc})",
                file=name,
                where=f"row {previous + 1}",
            ) from None
    first_line, first = rows[0]
    numbered = all(_number(c) is not None for c in first)
    if numbered:
        names = [str(j + 1) for j in range(len(first))]
        units: list[str | None] = [None] * len(first)
        body = rows
    else:
        parsed = [_header_cell(c) for c in first]
        names = [n for n, _ in parsed]
        units = [u for _, u in parsed]
        body = rows[1:]
        if body and all(_number(c) is None for c in body[0][1] if c) and _all_units(body[0][1]):
            units = [u or (c or None) for u, c in zip(units, body[0][1] + [""] * 999, strict=False)]
            body = body[1:]
    if not body:
        raise InputError("the file has a header but no data rows", file=name)
    width = len(names)
    for line, cells in body:
        if len(cells) > width and any(c.strip() for c in cells[width:]):
            raise InputError(
                f"{len(cells)} cells, the header row {first_line} has {width}",
                file=name,
                where=f"row {line}",
            )
    table = _Table(
        names, units, np.array([b[0] for b in body]), numbered, cells=[b[1] for b in body]
    )
    table.file = name
    return table


def _all_units(cells: list[str]) -> bool:
    texts = [c for c in cells if c.strip()]
    if not texts:
        return False
    try:
        for c in texts:
            unit_of(c)
    except InputError:
        return False
    return True


def _las_table(text: str, name: str) -> _Table:
    import lasio

    try:
        las = lasio.read(io.StringIO(text), ignore_header_errors=False)
    except Exception as exc:  # noqa: BLE001 - lasio raises many kinds; any is an unreadable file
        raise InputError(
            f"not a readable LAS file ({exc.__class__.__name__}: {exc})", file=name
        ) from None
    if not las.curves:
        raise InputError("the LAS file has no curves (~C section)", file=name)
    names = [c.mnemonic for c in las.curves]
    units = [(c.unit or "").strip() or None for c in las.curves]
    try:
        values = np.column_stack([np.asarray(c.data, dtype=float) for c in las.curves])
    except (TypeError, ValueError) as exc:
        raise InputError(f"a LAS curve holds text, not numbers ({exc})", file=name) from None
    if values.shape[0] == 0:
        raise InputError("the LAS file has no data (~A section)", file=name)
    values = np.where(values == NULL_VALUE, math.nan, values)
    rows = np.arange(1, values.shape[0] + 1)
    table = _Table(names, units, rows, False, values=values, las=True)
    table.file = name
    return table


def _record(table: _Table, name: str, *, time, input, output, units, fs_hz) -> TimeSeries:  # noqa: A002
    las = table.las
    roles: dict[str, int | None] = {}
    lower = [n.lower() for n in table.names]
    if time is not None:
        roles["time"] = table.find(time, "time", name)
    elif fs_hz is None:
        named = [j for j, n in enumerate(lower) if _bare(n) in TIME_NAMES]
        roles["time"] = named[0] if named else 0
    else:
        roles["time"] = None
    rest = [j for j in range(len(table.names)) if j != roles["time"]]
    for role, key, default in (
        ("input", input, DEFAULT_INPUT),
        ("output", output, DEFAULT_OUTPUT),
    ):
        if key is not None:
            roles[role] = table.find(key, role, name)
        elif default in lower:
            roles[role] = lower.index(default)
        elif len(rest) == 2:
            roles[role] = rest[0 if role == "input" else 1]
        else:
            raise InputError(
                f"say which column is the {role} ({role}=NAME or number); {table.listing()}",
                parameter=role,
            )
    for role in ("input", "output"):
        if roles[role] is not None and roles[role] == roles["time"]:
            raise InputError(
                f"the {role} is the time {table.label(roles[role])}; give another column",
                parameter=role,
            )
    if roles["input"] == roles["output"]:
        raise InputError(
            f"the input and the output are the same {table.label(roles['input'])}; give two "
            "columns",
            parameter="output",
        )
    mapped = _mapped_units(table, units or {}, roles, name)
    columns: dict[str, np.ndarray] = {}
    si_units: dict[str, str] = {}
    for role, j in roles.items():
        if j is None:
            continue
        header = table.units[j]
        given = mapped.get(j)
        label = table.label(j)
        if header is not None and given is not None and not same_unit(header, given, las):
            raise InputError(
                f"the header says '{header}' but units gives '{given}'; drop one",
                file=name,
                where=label,
            )
        unit = header or given
        if unit is None:
            unit = "s" if role == "time" else ""
        try:
            if unit:
                text = unit_text(unit, las)
                target = si_unit(text)
                factor = convert(1.0, text, target)
            else:
                target, factor = "", 1.0
        except InputError as exc:
            raise InputError(exc.message, file=name, where=label) from None
        columns[role] = table.column(j) * factor
        si_units[role] = target
    if roles["time"] is None:
        columns["time"] = np.arange(table.n) / float(fs_hz)
    _check_missing(table, roles, name)
    if roles["time"] is not None:
        _check_time(table, columns["time"], roles["time"], name)
        if si_units["time"] != "s":
            raise InputError(
                f"the time column must be in a time unit, not '{table.units[roles['time']]}'",
                file=name,
                where=table.label(roles["time"]),
            )
    n = table.n
    if n < MIN_SAMPLES:
        raise InputError(f"a record needs at least {MIN_SAMPLES} samples, got {n}", file=name)
    return TimeSeries(
        time_s=columns["time"],
        input=columns["input"],
        output=columns["output"],
        input_name=table.names[roles["input"]],
        output_name=table.names[roles["output"]],
        input_unit=si_units["input"],
        output_unit=si_units["output"],
        source=name,
    )


def _mapped_units(table: _Table, units: Mapping, roles: dict, name: str) -> dict[int, str]:
    out: dict[int, str] = {}
    for key, unit in units.items():
        if not isinstance(unit, str) or not unit.strip():
            raise InputError(
                f"units[{key!r}] must be a unit name such as 'rpm' or 'ft*lbf', got {unit!r}",
                parameter="units",
            )
        if key in ("time", "input", "output") and key not in [n.lower() for n in table.names]:
            j = roles.get(key)
            if j is None:
                raise InputError(
                    f"units[{key!r}]: there is no time column (fs_hz was given)",
                    parameter="units",
                )
        else:
            try:
                j = table.find(key, "units", name)
            except InputError as exc:
                raise InputError(exc.message, parameter="units") from None
        out[j] = unit.strip()
    return out


def _check_missing(table: _Table, roles: dict, name: str) -> None:
    """A run of missing values in a column used: an error naming the column and file rows."""
    for j in (j for j in roles.values() if j is not None):
        values = table.column(j)
        bad = np.flatnonzero(~np.isfinite(values))
        if not bad.size:
            continue
        first = last = int(bad[0])
        while last + 1 < values.size and not np.isfinite(values[last + 1]):
            last += 1
        r0, r1 = int(table.rows[first]), int(table.rows[last])
        rows = f"row {r0}" if first == last else f"rows {r0}-{r1}"
        raise InputError(
            f"{rows}: missing values (empty, nan, inf or {NULL_VALUE:g}; {bad.size} in this column "
            "in all); imaging needs every sample: fill the gap or cut the record around it",
            file=name,
            where=table.label(j),
        )


def _check_time(table: _Table, t: np.ndarray, j: int, name: str) -> None:
    """A non-uniform or non-increasing time column: an error naming the file row.

    Each step must be within half of :data:`UNIFORM_TOLERANCE` of
    the median step (so that all are within the tolerance of the mean, which
    :func:`~drillwave.imaging.record.record` checks)."""
    label = table.label(j)
    if t.size < 2 or not t[-1] > t[0]:
        raise InputError("time does not increase", file=name, where=label)
    steps = np.diff(t)
    typical = float(np.median(steps))  # the odd step stands out against the median
    if not typical > 0:
        i = int(np.flatnonzero(steps <= 0)[0])
        raise InputError(
            f"row {int(table.rows[i + 1])}: time does not increase ({t[i]:.6g} s, then "
            f"{t[i + 1]:.6g} s)",
            file=name,
            where=label,
        )
    off = np.flatnonzero(np.abs(steps - typical) > 0.5 * UNIFORM_TOLERANCE * typical)
    if off.size:
        i = int(off[0])
        raise InputError(
            f"row {int(table.rows[i + 1])}: the time step {steps[i]:.6g} s differs from the "
            f"typical step {typical:.6g} s by more than {0.5 * UNIFORM_TOLERANCE:.2%} "
            f"({off.size} steps do); imaging needs a uniformly sampled record: resample it, "
            "or give fs_hz without a time column when the samples are uniform and the time "
            "stamps are not",
            file=name,
            where=label,
        )


__all__ = [
    "LAS_UNITS",
    "MAX_ROWS",
    "MIN_SAMPLES",
    "NULL_VALUE",
    "SUFFIX_UNITS",
    "UNIFORM_TOLERANCE",
    "TimeSeries",
    "read_timeseries",
    "si_unit",
]
