"""The ``drillwave`` command line (CONTRACT.md).

``drillwave <verb> [ARGS] [--json] [--units si|oilfield] [-o PATH]``

Exit status: 0 success; 2 bad input, with one line ``error: <file>[:<where>]: <what>`` on
stderr and no traceback; 1 an internal failure. ``--json`` prints one JSON object on stdout
and nothing else there; JSON keys are SI with a unit suffix whatever ``--units`` says.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

import numpy as np

from drillwave.errors import InputError
from drillwave.string.grid import GRAVITY

DEMO_CASES = ("horizontal-aot", "vibounce")
"""Cases ``drillwave demo`` runs: the default (a horizontal well with an AOT) and the
bit-bounce case of Shor (2016) Tables 4.1-4.2."""


class _Parser(argparse.ArgumentParser):
    """argparse that reports a bad command line as one ``error:`` line and exit 2."""

    def error(self, message: str):  # noqa: D401 - argparse API
        raise InputError(message, file="<command line>")


def jsonable(value):
    """Plain-Python form of results for ``json.dumps`` (arrays to lists, non-finite refused).

    Parameters
    ----------
    value : object
        A result's ``to_json()`` or any part of it: dicts (keys made str), lists, tuples,
        ndarrays, numpy scalars; other values are returned as they are.

    Raises
    ------
    RuntimeError
        On a NaN or infinite number (an internal failure, exit status 1).
    """
    if isinstance(value, dict):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [jsonable(v) for v in value]
    if isinstance(value, np.ndarray):
        return jsonable(value.tolist())
    if isinstance(value, np.bool_ | bool):
        return bool(value)
    if isinstance(value, np.integer):
        return int(value)
    if isinstance(value, np.floating | float):
        number = float(value)
        if not math.isfinite(number):
            raise RuntimeError("a result is not finite; refusing to print NaN/inf")
        return number
    return value


def _emit(args, payload: dict, human: Callable[[], str]) -> None:
    if args.json:
        sys.stdout.write(json.dumps(jsonable(payload)) + "\n")
    else:
        sys.stdout.write(human() + "\n")


FIGURE_SUFFIXES = (".png", ".pdf", ".svg")
"""File types ``-o`` writes a figure as; any other path is a folder."""


def _save_figure(result, args, name: str) -> None:
    """Write ``result.plot()`` to ``-o PATH``: a .png/.pdf/.svg file, or a folder for
    ``<name>.png`` (a path without a suffix)."""
    if not args.output:
        return
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out = Path(args.output)
    suffix = out.suffix.lower()  # checked against FIGURE_SUFFIXES in main()
    try:
        if suffix:
            out.parent.mkdir(parents=True, exist_ok=True)
        else:
            out.mkdir(parents=True, exist_ok=True)
            out = out / f"{name}.png"
        fig = result.plot(units=args.units)
        fig.savefig(out, dpi=120, bbox_inches="tight")
    except OSError as exc:
        raise InputError(
            f"cannot write the figure ({exc.strerror or exc})", file=str(out), where="-o"
        ) from None
    plt.close(fig)
    if not args.json:
        print(f"wrote {out}", file=sys.stderr)


# ---------------------------------------------------------------------------------------------
# verbs


def _cmd_survey(args) -> None:
    from drillwave.io.surveys import read_survey
    from drillwave.units import display_units, from_si

    survey = read_survey(args.file, depth_unit=args.depth_unit)
    args.units = args.units or "si"

    def human() -> str:
        units = display_units(args.units)
        length, dls = units["length"], units["dogleg"]
        rows = [
            f"{'MD':>10s} {'Inc':>7s} {'Azi':>7s} {'TVD':>10s} {'North':>10s} "
            f"{'East':>10s} {'DLS':>7s}",
            f"{'[' + length + ']':>10s} {'[deg]':>7s} {'[deg]':>7s} {'[' + length + ']':>10s} "
            f"{'[' + length + ']':>10s} {'[' + length + ']':>10s} {'[' + dls + ']':>7s}",
        ]

        def conv(x):
            return from_si(x, "length", length)

        dls_values = from_si(survey.dls_rad_per_m, "dogleg", dls)
        for i in range(survey.md_m.size):
            rows.append(
                f"{conv(survey.md_m[i]):10.2f} {survey.inc_deg[i]:7.2f} {survey.azi_deg[i]:7.2f} "
                f"{conv(survey.tvd_m[i]):10.2f} {conv(survey.north_m[i]):10.2f} "
                f"{conv(survey.east_m[i]):10.2f} {dls_values[i]:7.2f}"
            )
        return "\n".join(rows)

    _save_figure(survey, args, "survey")
    _emit(args, survey.to_json(), human)


def _case_and_grid(args):
    from drillwave.case import load_case
    from drillwave.string.builder import build_grid

    case = load_case(args.case)
    args.units = args.units or case.units
    if getattr(args, "bit_depth", None) is None:
        return case, build_grid(case)
    depth = _length_argument(args.bit_depth, case.units, "--bit-depth")
    try:
        return case, build_grid(case, depth)
    except InputError as exc:
        if exc.where != "operation.bit_depth":
            raise
        raise InputError(exc.message, file="<command line>", where="--bit-depth") from None


def _length_argument(text: str, system: str, name: str) -> float:
    from drillwave.units import to_si

    try:
        value = float(text)
    except ValueError:
        value = text
    try:
        return to_si(value, "length", system)
    except InputError as exc:
        raise InputError(exc.message, file="<command line>", where=name) from None


def _cmd_torque_drag(args) -> None:
    from drillwave.analysis.torque_drag import torque_drag as torque_drag_for_case

    case, grid = _case_and_grid(args)
    result = torque_drag_for_case(case, grid)

    def human() -> str:
        from drillwave.units import display_units, from_si

        units = display_units(args.units)
        f, t = units["force"], units["torque"]
        lines = [
            f"{case.name}: bit at {from_si(grid.bit_depth_m, 'length', units['length']):.1f}"
            f" {units['length']}, {grid.n_elements} elements"
        ]
        for mode, value in result.hookload_n.items():
            lines.append(f"  hookload {mode:20s} {from_si(value, 'force', f):10.2f} {f}")
        torque = from_si(result.surface_torque_nm, "torque", t)
        lines.append(f"  surface torque             {torque:10.1f} {t}")
        buckling = result.buckling
        for mode in buckling.sinusoidal:
            for label, flags in (
                ("helical", buckling.helical[mode]),
                ("sinusoidal", buckling.sinusoidal[mode]),
            ):
                if flags.any():
                    md = from_si(buckling.element_md_m[flags], "length", units["length"])
                    lines.append(
                        f"  {label} buckling while {mode}: {flags.sum()} elements between "
                        f"{md.min():.0f} and {md.max():.0f} {units['length']}"
                    )
                    break
        return "\n".join(lines)

    _save_figure(result, args, "torque-drag")
    _emit(args, result.to_json(), human)


def _cmd_check(args) -> None:
    from drillwave.case import load_case
    from drillwave.string.builder import build_grid
    from drillwave.units import display_units, from_si

    case = load_case(args.case)
    args.units = args.units or case.units
    grid = build_grid(case)
    units = display_units(args.units)
    length, dia = units["length"], units["diameter"]
    components = []
    for placed in grid.components:
        comp = case.string[placed.index]
        components.append(
            {
                "kind": placed.kind,
                "name": placed.name,
                "length_m": placed.length_m,
                "md_top_m": placed.md_top_m,
                "md_bottom_m": placed.md_bottom_m,
                "od_m": comp.od,
                "id_m": comp.id,
                "elements": placed.last_element - placed.first_element,
            }
        )
    lumped_mass = sum(item.mass_kg for item in grid.lumped_of("mass"))
    air_weight = float((np.sum(grid.mass_per_length_kg_m * grid.length_m) + lumped_mass) * GRAVITY)
    payload = {
        "name": case.name,
        "units": case.units,
        "valid": True,
        "bit_depth_m": grid.bit_depth_m,
        "string_length_m": case.string_length_m,
        "n_elements": grid.n_elements,
        "air_weight_n": air_weight,
        "max_inclination_deg": float(np.degrees(grid.inclination_rad.max())),
        "components": components,
    }

    def human() -> str:
        def conv(x, u=length):
            return from_si(x, "length", u)

        out = [
            f"{case.source}: valid — {case.name} ({case.units} units)",
            f"  bit depth {conv(grid.bit_depth_m):.1f} {length}; string as written "
            f"{conv(case.string_length_m):.1f} {length}; {grid.n_elements} elements; "
            f"max inclination {payload['max_inclination_deg']:.1f} deg; air weight "
            f"{from_si(air_weight, 'force', units['force']):.1f} {units['force']}",
        ]
        change = grid.components[0].length_m - case.string[0].length
        if abs(change) > 1e-6:
            verb = "lengthened" if change > 0 else "shortened"
            out.append(
                f"  top drill pipe {verb} by {conv(abs(change)):.1f} {length} to reach the "
                "bit depth"
            )
        for c in components:
            out.append(
                f"  {c['kind']:11s} {c['name'][:22]:22s} {conv(c['length_m']):9.1f} {length}"
                f"  OD {from_si(c['od_m'], 'length', dia):7.3f} ID "
                f"{from_si(c['id_m'], 'length', dia):7.3f} {dia}  {c['elements']:4d} el."
            )
        return "\n".join(out)

    _emit(args, payload, human)


def _cmd_demo(args) -> None:
    from drillwave.case import embedded_case_names

    if args.list:
        if args.json:
            sys.stdout.write(json.dumps({"cases": embedded_case_names()}) + "\n")
        else:
            sys.stdout.write("\n".join(embedded_case_names()) + "\n")
        return
    from drillwave.report import write_demo

    out = Path(args.output or "drillwave-demo")
    cases = [args.case] if args.case else list(DEMO_CASES)
    summary = write_demo(cases, out, units=args.units, progress=not args.json)
    count = sum(len(c["analyses"]) for c in summary["cases"])
    _emit(args, summary, lambda: f"wrote {out / 'index.html'} ({count} analyses)")


def _cmd_report(args) -> None:
    from drillwave.report import write_report

    if not args.output:
        raise InputError("report needs -o DIR (the folder to write)", file="<command line>")
    out = Path(args.output)
    summary = write_report(args.case, out, units=args.units, progress=not args.json)
    _emit(
        args, summary, lambda: f"wrote {out / 'index.html'} ({len(summary['analyses'])} analyses)"
    )


# ---------------------------------------------------------------------------------------------


def _common(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--json", action="store_true", help="print one JSON object on stdout")
    parser.add_argument(
        "--units",
        choices=("si", "oilfield"),
        default=None,
        help="units of human tables and figures (default: the case's unit system; si for "
        "survey files). JSON is always SI",
    )
    parser.add_argument("-o", "--output", metavar="PATH", help="figure file or output folder")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``drillwave``."""
    parser = _Parser(
        prog="drillwave",
        description="drillwave: the drillstring as a waveguide for axial and torsional waves "
        "(surveys, torque & drag, damping, transfer-matrix dynamics after Shor 2016).",
        epilog="CASE is a case file or an embedded case (drillwave demo --list). --json prints "
        "SI JSON on stdout; errors are one line on stderr with exit status 2.",
    )
    sub = parser.add_subparsers(dest="verb", required=True, parser_class=_Parser)

    p = sub.add_parser("survey", help="minimum-curvature positions of a survey file")
    p.add_argument("file")
    p.add_argument(
        "--depth-unit",
        choices=("m", "ft"),
        default=None,
        help="depth unit where the file's header does not say (default m)",
    )
    _common(p)
    p.set_defaults(func=_cmd_survey)

    p = sub.add_parser("torque-drag", help="soft-string torque and drag")
    p.add_argument("case")
    p.add_argument("--bit-depth", help="bit depth (number in the case's length unit or '3000 m')")
    _common(p)
    p.set_defaults(func=_cmd_torque_drag)

    p = sub.add_parser("check", help="validate a case and summarise it")
    p.add_argument("case")
    _common(p)
    p.set_defaults(func=_cmd_check)

    p = sub.add_parser("demo", help="reports of the demo cases (or --case); --list the cases")
    p.add_argument("--list", action="store_true", help="print the embedded case names")
    p.add_argument(
        "--case",
        default=None,
        help="embedded case name or case file (default: the demo cases "
        + ", ".join(DEMO_CASES)
        + ")",
    )
    _common(p)
    p.set_defaults(func=_cmd_demo)

    p = sub.add_parser("report", help="an HTML report with every analysis that applies")
    p.add_argument("case")
    _common(p)
    p.set_defaults(func=_cmd_report)

    for register in _EXTRA_VERBS:
        register(sub, _common)
    return parser


_EXTRA_VERBS: list[Callable] = []


def _register_frequency_verbs(sub, common) -> None:
    try:
        from drillwave.analysis.verbs import register
    except ImportError:  # the frequency-domain analyses are optional parts of the tree
        return
    register(sub, common, _emit, _save_figure, _case_and_grid)


_EXTRA_VERBS.append(_register_frequency_verbs)


def main(argv: Sequence[str] | None = None) -> int:
    """Run ``drillwave``; returns the exit status.

    Parameters
    ----------
    argv : sequence of str, optional
        Command-line arguments without the program name; default ``sys.argv[1:]``.

    Returns
    -------
    int
        0 on success, 2 on bad input (one ``error:`` line on stderr), 1 on an internal
        failure.
    """
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
        suffix = Path(args.output).suffix.lower() if getattr(args, "output", None) else ""
        if suffix and suffix not in FIGURE_SUFFIXES and args.verb not in ("demo", "report"):
            raise InputError(
                f"cannot write a figure as '{suffix}'; give a {', '.join(FIGURE_SUFFIXES)} file "
                "or a folder",
                file=args.output,
                where="-o",
            )
        args.func(args)
    except InputError as exc:
        print(f"error: {exc.one_line()}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("error: interrupted", file=sys.stderr)
        return 1
    except Exception as exc:  # an internal failure: one line, exit 1
        if os.environ.get("DRILLWAVE_DEBUG"):
            raise
        print(
            f"error: internal failure ({exc.__class__.__name__}: {exc}); "
            "set DRILLWAVE_DEBUG=1 for a traceback",
            file=sys.stderr,
        )
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
