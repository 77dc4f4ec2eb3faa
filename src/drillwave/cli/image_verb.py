"""The ``image`` verb: ``drillwave image FILE [--method ...] [--input COL] [--output COL]
[--wave-speed V | --case CASE] [--synthetic NAME]`` (:func:`drillwave.analysis.image.image`).

``--output`` is the output *column* here, as the interface reference gives it, so the figure
is written with ``-o PATH`` / ``--figure-file PATH`` (a .png/.pdf/.svg file, or a folder for
``image.png``). ``FILE`` may be left out with ``--synthetic NAME`` (where the command line
supports an optional positional argument, :class:`OptionalArgument`). ``--units`` sets the
figure's unit system too (passed as ``figure_units``).
"""

from __future__ import annotations

from dataclasses import dataclass

from drillwave.analysis.image import METHODS, image
from drillwave.cli.parse import case_parser, integer
from drillwave.cli.verbs import Argument, Option, Verb
from drillwave.errors import InputError
from drillwave.imaging.synthetic import SYNTHETIC


@dataclass(frozen=True)
class OptionalArgument(Argument):
    """A positional argument that may be left out (``nargs="?"``).

    Attributes
    ----------
    optional : bool
        True: the command line passes None for it when it is not given.
    """

    optional: bool = True


def _number_with_unit(text: str, unit: str, what: str) -> float:
    from drillwave.units import convert

    item = text.strip()
    if "," in item:
        raise InputError(f"give one value, not a list ('{item}')")
    try:
        value = float(item)
    except ValueError:
        number, _, written = item.partition(" ")
        try:
            value = convert(float(number), written.strip() or unit, unit)
        except (InputError, ValueError):
            raise InputError(
                f"'{item}' is not {what} (a number in {unit}, or with a unit)"
            ) from None
    if not value == value or value in (float("inf"), float("-inf")):
        raise InputError(f"'{item}' is not a finite number")
    return value


@case_parser(converts=True)
def wave_speed(text: str, case=None) -> float:
    """``--wave-speed``: a speed [m/s] (``3200``, ``"10500 ft/s"``).

    Parameters
    ----------
    text : str
        The option's value.
    case : drillwave.case.Case, optional
        Not used (the verb takes a file, not a case, as its argument).

    Returns
    -------
    float
    """
    return _number_with_unit(text, "m/s", "a wave speed")


@case_parser(converts=True)
def distance(text: str, case=None) -> float:
    """``--max-distance``: a one-way distance [m] (``7000``, ``"23000 ft"``).

    Parameters
    ----------
    text : str
        The option's value.
    case : drillwave.case.Case, optional
        Not used (bare numbers are metres: the file has no unit system).

    Returns
    -------
    float
    """
    return _number_with_unit(text, "m", "a distance")


@case_parser(converts=True)
def rate(text: str, case=None) -> float:
    """``--fs``: a sampling rate [Hz] (``100`` or ``"100 Hz"``).

    Parameters
    ----------
    text : str
        The option's value.
    case : drillwave.case.Case, optional
        Not used.

    Returns
    -------
    float
    """
    return _number_with_unit(text, "Hz", "a sampling rate")


@case_parser(converts=True)
def inertia(text: str, case=None) -> float:
    """``--inertia``: the top drive's inertia [kg·m²] (``1200``, ``"28000 lb.ft2"``).

    Parameters
    ----------
    text : str
        The option's value.
    case : drillwave.case.Case, optional
        Not used.

    Returns
    -------
    float
    """
    return _number_with_unit(text, "kg*m^2", "an inertia")


@case_parser
def column_units(text: str, case=None) -> dict:
    """``--column-units``: ``"torque=ft*lbf,5=rpm"`` → ``{"torque": "ft*lbf", 5: "rpm"}``.

    Parameters
    ----------
    text : str
        ``COLUMN=UNIT`` items, comma-separated; a column by name, number or role (``time``,
        ``input``, ``output``).
    case : drillwave.case.Case, optional
        Not used.

    Returns
    -------
    dict
    """
    out: dict = {}
    for item in text.split(","):
        key, sep, unit = item.partition("=")
        key, unit = key.strip(), unit.strip()
        if not sep or not key or not unit:
            raise InputError(f"'{item.strip()}' is not COLUMN=UNIT (e.g. torque=ft*lbf)")
        out[int(key) if key.isdigit() else key] = unit
    return out


@case_parser
def column(text: str, case=None):
    """A column: its 1-based number (``"5"``) or its name as in the header.

    Parameters
    ----------
    text : str
        The option's value.
    case : drillwave.case.Case, optional
        Not used.

    Returns
    -------
    int or str
    """
    item = text.strip()
    return int(item) if item.isdigit() else item


def _keywords(args) -> dict:
    return {"figure_units": getattr(args, "units", None)}


IMAGE_VERB = Verb(
    "image",
    image,
    "image the string from surface speed and torque: reflectors against one-way distance "
    "and the impedance profile (Shor 2016 ch. 6)",
    OptionalArgument(
        "file",
        "source",
        "CSV or LAS time series of the input and the output (leave out with --synthetic)",
        is_case=False,
    ),
    (
        Option(
            "--method",
            parameter="method",
            choices=METHODS,
            help="default: chosen from the record (flexural for bending waves, deconvolution for "
            "a start from rest, else transfer); transfer (H1 + Welch), map (direct time-space "
            "map), xcorr "
            "(pre-whitened cross-correlation), invert (impedance inversion), deconvolution, "
            "or flexural (dispersion-compensated bending waves of a hammer blow)",
        ),
        Option(
            "--input",
            parameter="input",
            parse=column,
            metavar="COL",
            help="input column (surface speed): name or 1-based number",
        ),
        Option(
            "--output",
            parameter="output",
            parse=column,
            metavar="COL",
            help="output column (surface torque): name or 1-based number",
        ),
        Option(
            "--time",
            parameter="time",
            parse=column,
            metavar="COL",
            help="time column (default: one named time, else the first)",
        ),
        Option(
            "--fs",
            parameter="fs_hz",
            parse=rate,
            help="sampling rate [Hz] of a file without a time column",
        ),
        Option(
            "--column-units",
            parameter="units",
            parse=column_units,
            metavar="COL=UNIT,...",
            help="units of columns whose header gives none, e.g. 'torque=ft*lbf,5=rpm'",
        ),
        Option(
            "--wave-speed",
            parameter="wave_speed_m_s",
            parse=wave_speed,
            help="wave speed [m/s, or with a unit] (torsion: about 3200 m/s in steel)",
        ),
        Option(
            "--case",
            parameter="case",
            help="case file or embedded case: the wave speed of its top section, its length "
            "and section names; the string of a --synthetic rig experiment",
        ),
        Option(
            "--synthetic",
            parameter="synthetic",
            choices=tuple(SYNTHETIC),
            help="image a synthetic experiment instead of a file",
        ),
        Option("--seed", parameter="seed", parse=integer, help="seed of --synthetic (0)"),
        Option(
            "--max-distance",
            parameter="max_distance_m",
            parse=distance,
            help="how far the image runs, one-way [m, or with a unit] (default 1.25 x the "
            "string length)",
        ),
        Option(
            "--nperseg",
            parameter="nperseg",
            parse=integer,
            help="Welch segment of --method transfer [samples]",
        ),
        Option(
            "--n-cells",
            parameter="n_cells",
            parse=integer,
            help="cells of the --method invert model",
        ),
        Option(
            "--bottom",
            parameter="bottom",
            choices=("free", "fixed"),
            help="the --method invert model's bottom end (free: off bottom, fixed: stuck)",
        ),
        Option(
            "--inertia",
            parameter="inertia_kg_m2",
            parse=inertia,
            help="top-drive inertia [kg*m^2, or with a unit] to take out of a torque logged "
            "at the drive (VFD): pipe torque = VFD torque - J dw/dt (eq. 6.10)",
        ),
        Option(
            ("-o", "--figure-file"),
            parameter="figure_path",
            metavar="PATH",
            help="write the figure (.png/.pdf/.svg, or a folder for image.png)",
        ),
    ),
    exclusive=(("--wave-speed", "--case"),),
    figure=False,
    keywords=_keywords,
)
"""The ``image`` verb of the command line (registered in :data:`drillwave.cli.table.VERBS`)."""


__all__ = ["IMAGE_VERB", "OptionalArgument"]
