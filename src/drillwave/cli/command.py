"""The ``drillwave`` command line, run from the verb table (:mod:`drillwave.cli.table`).

``drillwave <verb> [ARGS] [--json] [--units si|oilfield] [-o PATH]``

For a verb the command line loads its case (when it takes one), parses the options given
(lengths in the case's units to SI), calls the verb's API function with them, writes the
result's figure where ``-o`` says and prints ``result.summary(units)`` or, with ``--json``,
``result.to_json()``.

Exit status: 0 success; 2 bad input, with one line ``error: <file>[:<where>]: <what>`` on
stderr and no traceback; 1 an internal failure. An error the API raises about a parameter is
reported under the option that sets it (``error: <command line>:--count: ...``), with the text
as typed in front when the command line converted it from the case's units (``--collar-lengths:
(given '-5') ...``: the API's message shows the SI value). An option that does not apply to the
function called (``--bit-depths`` with ``--formations``) is an error, as are two options that
say the same thing differently (``--sensor surface --sensor-md 500``). Flags are never
abbreviated (``--bit`` is ``--bit``, not ``--bit-depths``). ``-o ""`` is an error, not a run
that writes nothing. Python warnings raised during a run (numpy's ``RuntimeWarning``) never
reach stderr: stderr holds only ``error:`` and ``warning:`` lines (with ``DRILLWAVE_DEBUG=1``
they are printed as ``debug:`` lines).
"""

from __future__ import annotations

import argparse
import inspect
import json
import os
import re
import sys
import warnings
from collections.abc import Sequence
from pathlib import Path

from drillwave.cli.parse import CLI, error_lines, typed
from drillwave.cli.table import VERBS, Verb
from drillwave.errors import ARGUMENT, InputError, InputErrors, single_line
from drillwave.io.json import jsonable
from drillwave.results import WARNING_PREFIX, plain_summary

FIGURE_SUFFIXES = (".png", ".pdf", ".svg")
"""File types ``-o`` writes a figure as; any other path is a folder."""


_ARGUMENT_ERROR = re.compile(r"argument (-[^\s:/]*)(?:/\S*)?: (.*)", re.S)
"""argparse's ``argument -o/--output: <what>``: the option's first flag and the message."""


class _Parser(argparse.ArgumentParser):
    """argparse that reports a bad command line as one ``error:`` line and exit 2, under the
    option when argparse names one (``<command line>:--motion: invalid choice: ...``)."""

    def error(self, message: str):  # argparse API
        match = _ARGUMENT_ERROR.fullmatch(message)
        if match:
            raise InputError(match.group(2), file=CLI, where=match.group(1))
        raise InputError(message, file=CLI)


def build_parser() -> argparse.ArgumentParser:
    """The argument parser of ``drillwave``, one subcommand per verb of the table.

    Returns
    -------
    argparse.ArgumentParser
        ``parse_args`` gives a namespace with ``verb`` (the :class:`~drillwave.cli.table.Verb`)
        and one attribute per option.
    """
    parser = _Parser(
        prog="drillwave",
        allow_abbrev=False,
        description="drillwave: the drillstring as a waveguide for axial and torsional waves "
        "(surveys, torque & drag, damping, transfer-matrix dynamics after Shor 2016).",
        epilog="CASE is a case file or an embedded case (drillwave demo --list). --json prints "
        "SI JSON on stdout; errors are one line on stderr with exit status 2.",
    )
    sub = parser.add_subparsers(dest="verb_name", required=True, parser_class=_Parser)
    for verb in VERBS:
        p = sub.add_parser(verb.name, help=verb.help, allow_abbrev=False)
        if verb.argument is not None:
            optional = {"nargs": "?"} if getattr(verb.argument, "optional", False) else {}
            p.add_argument(verb.argument.name, help=verb.argument.help, **optional)
        for option in verb.all_options():
            kwargs: dict = {"help": option.help, "dest": option.dest}
            if option.action:
                kwargs["action"] = option.action
            else:
                kwargs["default"] = None
                if option.choices:
                    kwargs["choices"] = option.choices
                if option.nargs:
                    kwargs.update(nargs=option.nargs, const=option.const)
                if option.required:
                    kwargs["required"] = True
                if option.metavar:
                    kwargs["metavar"] = option.metavar
            p.add_argument(*option.names, **kwargs)
        p.set_defaults(verb=verb)
    return parser


def _given(verb: Verb, args) -> set[str]:
    """Flags of the verb's options given on the command line."""
    given = set()
    for option in verb.options:
        value = getattr(args, option.dest, None)
        if value is not None and value is not False:
            given.add(option.flag)
    return given


def call(verb: Verb, args):
    """Run one verb: the API call with the options given, errors under their options.

    Parameters
    ----------
    verb : drillwave.cli.table.Verb
        The verb.
    args : argparse.Namespace
        From :func:`build_parser`.

    Returns
    -------
    drillwave.results.Result

    Raises
    ------
    InputError
        Before any work: an option the function called does not take, exclusive options
        given together, a required option left out. Then a value the option's parser refuses
        and what the API refuses, under the option that set it.
    """
    from drillwave.case import load_case

    given = _given(verb, args)
    verb.check_given(given)
    for option in verb.options:
        if option.missing and option.flag not in given:
            raise InputError(option.missing, file=CLI)
    case = None
    kwargs: dict = {}
    if verb.argument is not None:
        value = getattr(args, verb.argument.name)
        if verb.argument.is_case:
            case = value = load_case(value)
        kwargs[verb.argument.parameter] = value
    by_parameter: dict[str, dict[str, object]] = {}
    problems: list[InputError] = []  # every bad option is reported, not only the first
    for option in verb.options:
        if option.parameter is None or option.flag not in given:
            continue
        value = getattr(args, option.dest)
        if option.parses_with_case:
            try:
                value = option.parse(value, case)
            except InputError as exc:
                if exc.file is not None:
                    raise
                problems.append(exc.for_option(option.flag))
                continue
        by_parameter.setdefault(option.parameter, {})[option.flag] = value
    if problems:
        raise problems[0] if len(problems) == 1 else InputErrors(problems)
    for parameter, values in by_parameter.items():
        if parameter in verb.combine:
            value = verb.combine[parameter](values)
        else:
            value = list(values.values())[-1]
        if value is not None:
            kwargs[parameter] = value
    api = verb.api_for(given)
    if verb.keywords is not None:
        # the command line's own arguments (progress): passed where the function takes them
        accepted = inspect.signature(api).parameters
        kwargs.update({k: v for k, v in verb.keywords(args).items() if k in accepted})
    try:
        return api(**kwargs)
    except InputError as exc:
        exc = _in_flags(exc, verb, given)
        flag = verb.flag_for(exc.parameter, given) if exc.parameter else None
        if flag is None:
            argument = verb.argument
            if (
                argument is not None
                and exc.parameter == argument.parameter
                and exc.file == ARGUMENT
            ):
                # about the positional argument: under its name, as the help spells it
                raise InputError(exc.message, file=CLI, where=argument.name.upper()) from None
            raise exc from None
        raise _under_option(exc, verb, flag, args) from None


_API_NAME = re.compile(r"(?<![\w.\-])[a-z][a-z0-9]*(?:_[a-z0-9]+)+(?![\w\[\-]|\.\w)")
"""A parameter name of the API in a message (``max_distance_m``, ``fs_hz``): words joined by
underscores, which no English word of a message is; not a part of a case's field path
(``damping.coulomb_regime``, ``string[2].od``) or of a file name."""


def _in_flags(exc: InputError, verb: Verb, given: set[str]) -> InputError:
    """The API's error with each of the verb's parameter names in its text replaced by the
    option that sets it (``give a larger max_distance_m`` → ``give a larger
    --max-distance``): the command line's user typed flags, not keyword arguments."""

    def flag(match: re.Match) -> str:
        return verb.flag_for(match.group(0), given) or match.group(0)

    message = _API_NAME.sub(flag, exc.message)
    if message == exc.message:
        return exc
    out = InputError(message, file=exc.file, where=exc.where)
    out.parameter = exc.parameter
    return out


def _under_option(exc: InputError, verb: Verb, flag: str, args) -> InputError:
    """The API's error about a parameter, reported under ``flag``; prefixed with the text as
    typed when the option's parser converted it (the message quotes the SI value)."""
    option = next(o for o in verb.options if o.flag == flag)
    text = getattr(args, option.dest, None)
    if option.converts and isinstance(text, str) and text.strip():
        return InputError(f"(given {typed(text)}) {exc.message}", file=CLI, where=flag)
    return exc.for_option(flag)


def _check_figure_path(verb: Verb, args) -> None:
    """Refuse ``-o`` for a verb without a figure, a figure type ``-o`` cannot write, and
    ``--figure`` without ``-o``, before any work."""
    if verb.figure_kinds and getattr(args, "figure", None) and not getattr(args, "output", None):
        raise InputError(
            "chooses the figure -o writes: give -o FILE or a folder with it",
            file=CLI,
            where="--figure",
        )
    if "-o" in verb.flags or not getattr(args, "output", None):
        return
    if not verb.figure:
        raise InputError(
            f"{verb.name} draws no figure, so there is nothing to write; leave -o out",
            file=CLI,
            where="-o",
        )
    suffix = Path(args.output).suffix.lower()
    if suffix and suffix not in FIGURE_SUFFIXES:
        raise InputError(
            f"cannot write a figure as '{suffix}'; give a {', '.join(FIGURE_SUFFIXES)} file "
            "or a folder",
            file=args.output,
            where="-o",
        )


def _save_figure(result, args, name: str) -> None:
    """Write ``result.plot()`` to ``-o PATH``: a .png/.pdf/.svg file, or a folder for
    ``<name>.png`` (a path without a suffix); with ``--figure KIND`` (a verb whose result
    draws more than one figure) ``result.plot(kind=KIND)`` into ``<name>-<KIND>.png``."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    kind = getattr(args, "figure", None)
    extra = {} if kind is None else {"kind": kind}
    if kind is not None:
        name = f"{name}-{kind}"
    try:
        fig = result.plot(units=result.display_units(args.units), **extra)
    except InputError as exc:
        if exc.parameter != "plot":
            raise
        raise InputError(exc.message, file=CLI, where="-o") from None  # a result without one
    out = Path(args.output)
    try:
        if out.suffix:
            out.parent.mkdir(parents=True, exist_ok=True)
        else:
            out.mkdir(parents=True, exist_ok=True)
            out = out / f"{name}.png"
        fig.savefig(out, dpi=120, bbox_inches="tight")
    except OSError as exc:
        raise InputError(
            f"cannot write the figure ({exc.strerror or exc})", file=str(out), where="-o"
        ) from None
    finally:
        plt.close(fig)
    if not args.json:
        print(f"wrote {out}", file=sys.stderr)


def run(args) -> None:
    """Run the verb of parsed arguments: call it, write its figure, print its result.

    The result goes to stdout (its summary without the warning lines, or its JSON with
    ``--json``); then each of its warnings as one ``warning: <text>`` line on stderr
    (:func:`print_warnings`). Warnings do not change the exit status (0). Without ``--json``
    a run that lasts more than a few seconds prints its progress on stderr
    (:func:`drillwave.analysis.progress.reporting`).

    Parameters
    ----------
    args : argparse.Namespace
        From :func:`build_parser`.
    """
    from drillwave.analysis.progress import reporting

    verb: Verb = args.verb
    output = getattr(args, "output", None)
    if output is not None and not output.strip():  # -o "" would write nothing, silently
        raise InputError(
            "is empty: give a figure file (.png, .pdf, .svg) or a folder", file=CLI, where="-o"
        )
    _check_figure_path(verb, args)
    if args.json:  # nothing but the JSON, and no progress (stderr stays for errors)
        result = call(verb, args)
    else:
        with reporting():  # long runs say how far they are on stderr
            result = call(verb, args)
    if verb.figure and args.output:
        _save_figure(result, args, verb.name)
    units = getattr(args, "units", None)
    if args.json:
        text = json.dumps(jsonable(result.to_json()))
    else:
        text = plain_summary(result, units)  # the warnings go to stderr, below
    sys.stdout.write(text + "\n")
    print_warnings(result)


def print_warnings(result, stream=None) -> None:
    """Print each of the result's warnings as one ``warning: <text>`` line on stderr.

    A result with warnings is still a success (exit status 0); with ``--json`` the same
    texts are under ``"warnings"`` in the JSON on stdout.

    Parameters
    ----------
    result : drillwave.results.Result
        Its :attr:`~drillwave.results.Result.warnings` are printed.
    stream : file-like, optional
        Where to print; default ``sys.stderr``.
    """
    warnings = tuple(getattr(result, "warnings", ()))
    if not warnings:
        return
    sys.stdout.flush()  # the result first, then what is suspect about it
    out = sys.stderr if stream is None else stream
    for text in warnings:  # user text inside a warning cannot forge a line of its own
        print(f"{WARNING_PREFIX}{single_line(text)}", file=out)


def _debug_warnings(caught) -> None:
    """Python warnings a run raised (numpy's RuntimeWarning ...) never reach stderr raw: what is
    suspect about a result is one of its ``warning:`` lines. With ``DRILLWAVE_DEBUG=1`` they
    are printed as ``debug:`` lines, for a developer to find their source."""
    if not os.environ.get("DRILLWAVE_DEBUG"):
        return
    for item in caught:
        where = f"{Path(item.filename).name}:{item.lineno}"
        print(f"debug: {item.category.__name__} at {where}: {item.message}", file=sys.stderr)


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
        with warnings.catch_warnings(record=True) as caught:
            # once per place, not per occurrence: a warning raised in a loop must not fill
            # the memory with millions of records
            warnings.simplefilter("default")
            run(parser.parse_args(argv))
        _debug_warnings(caught)
    except InputError as exc:
        for line in error_lines(exc):  # one line per problem, at most 10
            print(f"error: {line}", file=sys.stderr)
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


__all__ = ["FIGURE_SUFFIXES", "build_parser", "call", "main", "print_warnings", "run"]
