"""The command line's input rules: every value checked, nothing ignored, nothing guessed.

- Every number read from the command line is checked finite and in range before use: ``inf``,
  ``nan``, overflowing text, a frequency grid too fine to count and a non-integer count are
  one ``error: <command line>:<flag>:`` line and exit 2, never an internal failure (exit 1).
- An option the function actually called does not take is refused, naming the option and the
  variant (``--bit-depths: does not apply with --formations``), in both directions, for every
  verb with variants; ``--bit-depth`` sets ``formation_spectra``'s ``bit_depth_m``.
- ``--sensor``, ``--sensor-md`` and ``--sensor-from-bit`` place one sensor: two of them is an
  error naming both flags.
- ``-o`` writes ``check``'s figure; a verb or result without a figure refuses ``-o``.
- Flags are never abbreviated (``--form`` is not ``--formations``).
- An API error about a value the command line converted from the case's units quotes the text
  as typed (``(given '-5')``); errors about unconverted values are as the API said.
"""

from __future__ import annotations

import argparse
import inspect
import json

import pytest

from drillwave import demo_cases
from drillwave.cli import build_parser, main, parse, table
from drillwave.cli.command import run as run_args
from drillwave.cli.table import VERBS, Option, Verb
from drillwave.errors import InputError


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def one_error_line(code, out, err) -> str:
    lines = err.strip().splitlines()
    assert code == 2 and out == "", (code, err)
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    assert "internal failure" not in err and "Traceback" not in err
    return lines[0]


# ------------------------------------------------------------------------------------------
# 1. numbers: finite and in range
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("argv", "flag", "needle"),
    [
        (["spectra", "vibounce", "--fmax", "inf"], "--fmax", "'inf' is not a finite number"),
        (["spectra", "vibounce", "--fmin", "nan"], "--fmin", "'nan' is not a finite number"),
        (["spectra", "vibounce", "--fmin", "-1"], "--fmin", "> 0"),
        (["spectra", "vibounce", "--df", "0"], "--df", "> 0"),
        (["spectra", "vibounce", "--df", "inf"], "--df", "finite"),
        (["spectra", "vibounce", "--df", "nan"], "--df", "finite"),
        (["spectra", "vibounce", "--df", "1e-300"], "--df", "more than the 100000 allowed"),
        (
            ["spectra", "vibounce", "--fmax", "1e308", "--df", "1e-308"],
            "--df",
            "more than the 100000 allowed",
        ),
        (["spectra", "vibounce", "--fmin", "5", "--fmax", "2"], "--fmax", "larger than --fmin"),
        (["spectra", "vibounce", "--fmin", "200"], "--fmin", "100, the default"),
        (["bounce", "vibounce", "--n-rpm", "1e30"], "--n-rpm", "'1e30' is not a whole number"),
        (["bounce", "vibounce", "--n-rpm", "100000000000000"], "--n-rpm", "100000 allowed"),
        (["bounce", "vibounce", "--rpm-max", "inf"], "--rpm-max", "finite"),
        (["bounce", "vibounce", "--threshold", "nan"], "--threshold", "finite"),
        (["bounce", "vibounce", "--levels", "25,nan"], "--levels", "'nan' is not a finite"),
        (["bounce", "vibounce", "--levels", "25,,50"], "--levels", "empty item"),
        (["modes", "vibounce", "--count", "2.5"], "--count", "'2.5' is not a whole number"),
        (["aot", "horizontal-aot", "--aot-index", "x"], "--aot-index", "not a whole number"),
        (["aot", "horizontal-aot", "--force", "inf"], "--force", "finite"),
        (["spectra", "vibounce", "--bit-depths", "1e400"], "--bit-depths", "'1e400'"),
        (["spectra", "vibounce", "--formations", "soft=1e307"], "--formations", "too large"),
        (["spectra", "vibounce", "--formations", "soft=1,soft=2"], "--formations", "twice"),
    ],
)
def test_numbers_are_checked_finite_and_in_range(capsys, argv, flag, needle):
    line = one_error_line(*run(capsys, *argv))
    assert line.startswith(f"error: <command line>:{flag}: "), line
    assert needle in line, line


def test_frequency_grid_refuses_values_that_are_not_finite():
    # Also when called with parsed values that did not come through parse.number.
    for flag in ("--fmin", "--fmax", "--df"):
        with pytest.raises(InputError) as info:
            parse.frequency_grid({flag: float("inf")})
        assert info.value.where == flag
    assert len(parse.frequency_grid({"--fmax": 2.0})) == 16


def test_options_parse_with_the_checked_parsers():
    # argparse's float takes 'inf' and 'nan': a bare int/float parser cannot be declared.
    with pytest.raises(TypeError, match="--x"):
        Option("--x", parameter="x", parse=float)
    for verb in VERBS:
        for option in verb.options:
            assert option.parse is None or isinstance(option.parse, parse.CaseParser)


# ------------------------------------------------------------------------------------------
# 2. options that do not apply to the function called
# ------------------------------------------------------------------------------------------


def test_options_of_the_other_variant_are_refused(capsys):
    line = one_error_line(
        *run(
            capsys,
            "spectra",
            "horizontal-aot",
            "--formations",
            "--bit-depths",
            "2000",
        )
    )
    assert line == (
        "error: <command line>:--bit-depths: does not apply with --formations: the formation "
        "response is at one bit depth; give --bit-depth"
    )
    # the formation response is axial: torsion is refused, saying why (not computed axially)
    line = one_error_line(
        *run(capsys, "spectra", "horizontal-aot", "--formations", "--motion", "torsional")
    )
    assert line == (
        "error: <command line>:--motion: does not apply with --formations: the formation "
        "response is axial only (the formations are axial bit-rock springs); leave --motion out"
    )
    line = one_error_line(*run(capsys, "spectra", "vibounce", "--formations", "--torque", "5"))
    assert line.startswith("error: <command line>:--torque: does not apply with --formations")
    line = one_error_line(*run(capsys, "spectra", "vibounce", "--formations", "--bit", "free"))
    assert line == (
        "error: <command line>:--bit: does not apply with --formations: each formation is its "
        "own bit-rock spring"
    )
    line = one_error_line(*run(capsys, "spectra", "vibounce", "--bit-depth", "6000"))
    assert line == "error: <command line>:--bit-depth: applies only with --formations"
    line = one_error_line(*run(capsys, "demo", "--list", "--case", "vibounce"))
    assert line == "error: <command line>:--case: does not apply with --list"


def _value(option: Option) -> list[str]:
    if option.action == "store_true":
        return []
    return [option.choices[0] if option.choices else "1"]


def _inapplicable():
    """(argv, flag, message) for every option of a verb with variants that the function its
    command line calls does not take."""
    out = []
    for verb in VERBS:
        if not verb.variants:
            continue
        head = [verb.name] + (["vibounce"] if verb.argument is not None else [])
        switches = {v.flag for v in verb.variants}
        choices = [(verb.api, [], None)]
        for variant in verb.variants:
            switch = next(o for o in verb.options if o.flag == variant.flag)
            choices.append((variant.api, [variant.flag, *_value(switch)], variant.flag))
        for api, switch_argv, chosen in choices:
            taken = set(inspect.signature(api).parameters)
            for option in verb.options:
                if option.parameter is None or option.flag in switches:
                    continue
                if option.parameter in taken:
                    continue
                message = f"does not apply with {chosen}" if chosen else "applies only with"
                argv = [*head, *switch_argv, option.flag, *_value(option)]
                out.append((argv, option.flag, message))
    return out


def test_every_inapplicable_option_of_every_variant_is_refused(capsys):
    combos = _inapplicable()
    flags = {flag for _, flag, _ in combos}
    assert {"--bit-depths", "--motion", "--bit-depth", "--case", "--units", "-o"} <= flags
    for argv, flag, message in combos:
        line = one_error_line(*run(capsys, *argv))
        assert line.startswith(f"error: <command line>:{flag}: {message}"), (argv, line)


def test_bit_depth_sets_the_formation_spectra_bit_depth(capsys):
    code, out, err = run(
        capsys,
        "spectra",
        "vibounce",
        "--formations",
        "--bit-depth",
        "6000",
        "--fmax",
        "5",
        "--json",
    )
    assert code == 0, err
    assert json.loads(out)["bit_depth_m"] == pytest.approx(6000 * 0.3048)


def test_demo_list_still_runs_without_its_progress_keyword(capsys):
    code, out, _ = run(capsys, "demo", "--list", "--json")
    assert code == 0 and "vibounce" in json.loads(out)["cases"]


# ------------------------------------------------------------------------------------------
# 3. one sensor, one way
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("argv", "first", "second"),
    [
        (["--sensor", "surface", "--sensor-md", "500"], "--sensor", "--sensor-md"),
        (["--sensor", "bit", "--sensor-from-bit", "100"], "--sensor", "--sensor-from-bit"),
        (["--sensor-md", "500", "--sensor-from-bit", "100"], "--sensor-md", "--sensor-from-bit"),
    ],
)
def test_two_ways_of_placing_the_sensor_are_refused(capsys, argv, first, second):
    line = one_error_line(*run(capsys, "spectra", "vibounce", *argv))
    assert line.startswith(f"error: <command line>:{second}: cannot be given with {first}")


def test_parse_sensor_refuses_sensor_and_sensor_md():
    with pytest.raises(InputError) as info:
        parse.sensor({"--sensor": "surface", "--sensor-md": 152.4})
    assert info.value.where == "--sensor-md" and "--sensor" in info.value.message
    assert parse.sensor({"--sensor-md": 152.4}) == 152.4
    assert parse.sensor({"--sensor": "surface"}) == "surface"


# ------------------------------------------------------------------------------------------
# 4. -o writes a figure or is refused
# ------------------------------------------------------------------------------------------


def test_check_writes_its_figure(tmp_path, capsys):
    fig = tmp_path / "check.png"
    code, out, err = run(capsys, "check", "vibounce", "-o", str(fig))
    assert code == 0 and "valid" in out and f"wrote {fig}" in err
    assert fig.stat().st_size > 10_000


def test_figure_verbs_return_results_that_draw():
    # figure=True: every function the verb calls returns a result class with its own plot();
    # figure=False: the verb's -o is its own (a folder), so no -o is ever silently dropped.
    for verb in VERBS:
        for function in (verb.api, *(v.api for v in verb.variants)):
            annotation = inspect.signature(function).return_annotation
            module = inspect.getmodule(function)
            cls = getattr(module, annotation) if isinstance(annotation, str) else annotation
            draws = "plot" in vars(cls)
            if verb.figure:
                assert draws, (verb.name, function.__name__)
        if not verb.figure:
            assert "-o" in verb.flags, verb.name


def _args(verb, output):
    return argparse.Namespace(verb=verb, output=output, json=False, units=None)


def test_a_verb_without_a_figure_refuses_o(tmp_path):
    verb = Verb("names", demo_cases, "the embedded cases", figure=False)
    with pytest.raises(InputError) as info:
        run_args(_args(verb, str(tmp_path / "x.png")))
    assert info.value.one_line().startswith("<command line>:-o: names draws no figure")
    assert not (tmp_path / "x.png").exists()


def test_a_result_without_a_figure_is_an_error_under_o(tmp_path):
    class NoFigure:
        def display_units(self, units):
            return units or "si"

        def plot(self, ax=None, units=None):
            raise InputError("NoFigure has no figure", parameter="plot")

    def nothing():
        """A function whose result has no figure."""
        return NoFigure()

    with pytest.raises(InputError) as info:
        run_args(_args(Verb("nothing", nothing, "nothing"), str(tmp_path / "x.png")))
    assert info.value.one_line() == "<command line>:-o: NoFigure has no figure"


# ------------------------------------------------------------------------------------------
# 5. no abbreviations
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "argv",
    [
        ["spectra", "vibounce", "--form"],
        ["torque-drag", "vibounce", "--bit-d", "9000"],
        ["modes", "vibounce", "--mot", "torsional"],
        ["check", "vibounce", "--js"],
    ],
)
def test_flags_are_not_abbreviated(capsys, argv):
    line = one_error_line(*run(capsys, *argv))
    assert "unrecognized arguments" in line and argv[2] in line, line


def test_every_parser_refuses_abbreviations():
    parser = build_parser()
    assert parser.allow_abbrev is False
    (sub,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    assert {v.name for v in VERBS} == set(sub.choices)
    for name, verb_parser in sub.choices.items():
        assert verb_parser.allow_abbrev is False, name


def test_argparse_errors_name_the_option(capsys):
    line = one_error_line(*run(capsys, "modes", "vibounce", "--motion", "sideways"))
    assert line.startswith("error: <command line>:--motion: invalid choice: 'sideways'"), line
    line = one_error_line(*run(capsys, "torque-drag", "vibounce", "-o"))
    assert line == "error: <command line>:-o: expected one argument"


# ------------------------------------------------------------------------------------------
# 6. converted values quoted as typed
# ------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("argv", "head"),
    [
        (["bounce", "vibounce", "--collar-lengths", "-5"], "--collar-lengths: (given '-5') "),
        (["spectra", "vibounce", "--sensor-from-bit", "-1"], "--sensor-from-bit: (given '-1') "),
        (["spectra", "vibounce", "--formations", "soft=-1"], "--formations: (given 'soft=-1') "),
        (["spectra", "vibounce", "--sensor-md", "99999"], "--sensor-md: (given '99999') "),
        (["torque-drag", "vibounce", "--bit-depth", "100"], "--bit-depth: (given '100') "),
        # quantities in any unit: the number the API saw is in SI, the text as typed is quoted
        (
            ["bounce", "vibounce", "--rpm-min", "200", "--rpm-max", "100"],
            "--rpm-min: (given '200') ",
        ),
        (["aot", "horizontal-aot", "--force", "-5"], "--force: (given '-5') "),
    ],
)
def test_errors_about_converted_values_quote_the_text_as_typed(capsys, argv, head):
    line = one_error_line(*run(capsys, *argv))
    assert line.startswith(f"error: <command line>:{head}"), line


@pytest.mark.parametrize(
    "argv",
    [
        ["modes", "vibounce", "--count", "0"],
        ["aot", "horizontal-aot", "--aot-index", "7"],
    ],
)
def test_errors_about_unconverted_values_are_as_the_api_said(capsys, argv):
    line = one_error_line(*run(capsys, *argv))
    assert line.startswith(f"error: <command line>:{argv[2]}: ") and "(given" not in line, line


# ------------------------------------------------------------------------------------------
# 7. no unused helpers
# ------------------------------------------------------------------------------------------


def test_verb_named_is_gone():
    assert not hasattr(table, "verb_named")
    assert "verb_named" not in table.__all__
