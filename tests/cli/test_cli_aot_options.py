"""``drillwave aot --amplitude`` and ``--force-model`` reach the analysis (its JSON says which
model ran) and refuse other values with one error line."""

import json

import pytest

from drillwave.cli import main


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_the_options_choose_the_model(capsys):
    code, out, err = run(
        capsys,
        "aot",
        "horizontal-aot",
        "--bit-depths",
        "9000",
        "--amplitude",
        "fixed",
        "--force-model",
        "external",
        "--json",
    )
    assert code == 0, err
    data = json.loads(out)
    assert data["amplitude"] == "fixed" and data["force_model"] == "external"


@pytest.mark.parametrize("flag", ["--amplitude", "--force-model"])
def test_other_values_are_refused(capsys, flag):
    code, out, err = run(capsys, "aot", "horizontal-aot", flag, "sometimes")
    assert code == 2
    assert err.count("\n") == 1 and err.startswith("error:") and flag in err
