"""The verb table of the command line (drillwave.cli.table) against the API it calls.

- ``drillwave --help`` and ``python -m drillwave --help`` list every verb of the table.
- Every option of the table sets a real parameter of its verb's function (by
  ``inspect.signature``): the table cannot drift from the API. Options without a parameter are
  the switches of a variant; every required parameter of a function is set by the positional
  argument or by a required option.
- An InputError the API raises about a parameter is reported under the option that sets it
  (``error: <command line>:--count: ...``, exit 2), also for converted parameters
  (``bit_depths_m`` from ``--bit-depths``) and for one parameter set by several options.
- The human output is the result's ``summary()``; ``--json`` its ``to_json()``.
"""

from __future__ import annotations

import inspect
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import drillwave as dw
from drillwave.cli import main
from drillwave.cli.command import call
from drillwave.cli.table import COMMON_OPTIONS, VERBS, Argument, Option, Verb
from drillwave.errors import InputError


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def _help_texts():
    yield subprocess.run(
        [sys.executable, "-m", "drillwave", "--help"], capture_output=True, text=True, check=True
    ).stdout
    script = shutil.which("drillwave") or str(Path(sys.executable).parent / "drillwave")
    if Path(script).exists():
        yield subprocess.run([script, "--help"], capture_output=True, text=True, check=True).stdout


def test_help_lists_every_verb():
    texts = list(_help_texts())
    assert texts
    for text in texts:
        for verb in VERBS:
            assert verb.name in text, (verb.name, text)


@pytest.mark.parametrize("verb", VERBS, ids=[v.name for v in VERBS])
def test_every_option_sets_a_parameter_of_the_function(verb):
    parameters = verb.parameters()
    switches = {v.flag for v in verb.variants}
    if verb.argument is not None:
        assert verb.argument.parameter in inspect.signature(verb.api).parameters
    for option in verb.options:
        if option.parameter is None:
            assert option.flag in switches, option.flag
        else:
            assert option.parameter in parameters, (option.flag, option.parameter)
    for parameter, setters in _setters(verb).items():
        if len(setters) > 1:
            assert parameter in verb.combine, (parameter, setters)
    # every parameter without a default is given by the command line
    given = {o.parameter for o in verb.options if o.required or o.missing}
    if verb.argument is not None:
        given.add(verb.argument.parameter)
    for function in (verb.api, *(v.api for v in verb.variants)):
        for name, p in inspect.signature(function).parameters.items():
            if p.default is inspect.Parameter.empty and p.kind is not p.VAR_KEYWORD:
                assert name in given, (verb.name, function.__name__, name)


def _setters(verb):
    out: dict[str, list[str]] = {}
    for option in verb.options:
        if option.parameter:
            out.setdefault(option.parameter, []).append(option.flag)
    return out


def test_verbs_call_the_public_functions():
    for verb in VERBS:
        for function in (verb.api, *(v.api for v in verb.variants)):
            assert (
                getattr(dw, function.__name__, None) is function
                or getattr(dw, verb.name.replace("-", "_"), None) is function
            ), verb.name
    assert {o.flag for o in COMMON_OPTIONS} == {"--json", "--units", "-o"}


@pytest.mark.parametrize(
    ("argv", "head"),
    [
        (["modes", "vibounce", "--count", "0"], "error: <command line>:--count: "),
        (["modes", "vibounce", "--count", "500"], "error: <command line>:--count: "),
        (["spectra", "vibounce", "--bit-depths", "1000"], "error: <command line>:--bit-depths: "),
        (["spectra", "vibounce", "--sensor-md", "99999"], "error: <command line>:--sensor-md: "),
        (["bounce", "vibounce", "--threshold", "200"], "error: <command line>:--threshold: "),
        (
            ["aot", "horizontal-aot", "--aot-distances", "10"],
            "error: <command line>:--aot-distances: ",
        ),
    ],
)
def test_api_errors_are_reported_under_their_option(capsys, argv, head):
    code, out, err = run(capsys, *argv)
    assert code == 2 and out == ""
    assert err.startswith(head) and len(err.splitlines()) == 1, err


def _fake_verb(error_parameter):
    def fake(case, *, bit_depths_m=None, sensor="bit"):
        """A verb function that refuses its argument ``error_parameter``.

        Parameters
        ----------
        case : Case
        bit_depths_m, sensor : optional
        """
        raise InputError("refused", parameter=error_parameter)

    return Verb(
        "fake",
        fake,
        "a test verb",
        Argument("case", "case", "case"),
        (
            Option("--bit-depths", parameter="bit_depths_m"),
            Option("--sensor", parameter="sensor"),
            Option("--sensor-md", parameter="sensor"),
        ),
        combine={"sensor": lambda values: list(values.values())[-1]},
    )


@pytest.mark.parametrize(
    ("parameter", "argv", "where"),
    [
        ("bit_depths_m", [], "--bit-depths"),
        ("sensor", [], "--sensor"),  # not given: the first option that sets it
        ("sensor", ["--sensor-md", "5"], "--sensor-md"),  # the one given
        ("case", [], "CASE"),  # the positional argument: under its name as the help spells it
        ("elsewhere", [], None),  # nothing on the command line sets it: as the API said
    ],
)
def test_parameter_errors_map_to_the_option_given(parameter, argv, where):
    import argparse

    verb = _fake_verb(parameter)
    args = argparse.Namespace(case="vibounce", bit_depths=None, sensor=None, sensor_md=None)
    for flag, value in zip(argv[::2], argv[1::2], strict=True):
        setattr(args, flag.lstrip("-").replace("-", "_"), value)
    with pytest.raises(InputError) as info:
        call(verb, args)
    if where is None:
        assert info.value.one_line() == f"<argument>:{parameter}: refused"
    else:
        assert info.value.one_line() == f"<command line>:{where}: refused"


def test_human_output_is_the_summary_and_json_the_result(capsys):
    code, out, _ = run(capsys, "modes", "vibounce", "--count", "2", "--motion", "torsional")
    result = dw.modes("vibounce", count=2, motion="torsional")
    assert code == 0 and out == result.summary() + "\n"
    code, out, _ = run(capsys, "modes", "vibounce", "--count", "2", "--json")
    assert json.loads(out) == json.loads(json.dumps(dw.modes("vibounce", count=2).to_json()))
    code, out, _ = run(capsys, "check", "vibounce", "--units", "si")
    assert code == 0 and out == dw.check("vibounce").summary("si") + "\n"


def test_lengths_on_the_command_line_are_in_the_case_units(capsys):
    # "--bit-depths 8000" in an oilfield case is 8000 ft; "2438.4 m" is the same depth.
    _, feet, _ = run(capsys, "spectra", "vibounce", "--bit-depths", "8000", "--fmax", "2", "--json")
    _, metres, _ = run(
        capsys, "spectra", "vibounce", "--bit-depths", "2438.4 m", "--fmax", "2", "--json"
    )
    feet, metres = json.loads(feet), json.loads(metres)
    assert feet["bit_depth_m"] == pytest.approx([2438.4], rel=1e-12)
    assert metres["bit_depth_m"] == pytest.approx([2438.4], rel=1e-12)
    np.testing.assert_allclose(feet["magnitude"], metres["magnitude"], rtol=1e-9)


def test_python_dash_m_drillwave_runs_a_verb():
    proc = subprocess.run(
        [sys.executable, "-m", "drillwave", "demo", "--list", "--json"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    assert "vibounce" in json.loads(proc.stdout)["cases"]
