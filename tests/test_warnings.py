"""Warnings on the result protocol: ``Result.warnings``, the ``"warnings"`` JSON key, the
``warning:`` lines of a summary, the command line's stderr and the HTML report.

Source of truth: the interface users depend on (docs/interface.md, "Exit status, errors and
warnings"): a result that is computed but physically suspect exits 0, prints ``warning: ...``
lines on stderr and lists the same texts under ``"warnings"`` in the JSON. The physics rules of
the warnings themselves are tested in tests/analysis/test_analysis_warnings.py.
"""

from __future__ import annotations

import html
import json
import textwrap
from dataclasses import dataclass
from pathlib import Path

import pytest

import drillwave as dw
from drillwave.cli import main
from drillwave.errors import InputError
from drillwave.results import Result, plain_summary

DATA = Path(__file__).resolve().parent / "data"

# The command-line test case of tests/cli/test_cli.py with a WOB of 25 000: in an oilfield case
# a bare WOB is in klbf, so this is 25 000 klbf, far more than the ~106 klbf the string weighs.
CASE = textwrap.dedent(
    """\
    units: oilfield
    well: {plan: {type: vertical, total_depth: 6000}, hole_diameter: 8.5}
    string:
      - {kind: drill_pipe, length: 5000, od: 5, id: 4.276, weight: 19.5}
      - {kind: collar, length: 300, od: 6.5, id: 2.875}
      - {kind: bit, od: 8.5}
    friction: {cased: 0.2, open_hole: 0.3}
    fluid: {density: 10 ppg}
    """
)


def write_case(tmp_path, wob: str | None = "25000") -> str:
    text = CASE if wob is None else CASE + f"operation: {{wob: {wob}}}\n"
    path = tmp_path / "c.yaml"
    path.write_text(text)
    return str(path)


def run(capsys, *argv):
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def warning_lines(err: str) -> list[str]:
    return [line for line in err.splitlines() if line.startswith("warning: ")]


# ---------------------------------------------------------------------------------------------
# The protocol, on small results of our own


@dataclass(frozen=True, eq=False)
class _Inner(Result):
    """A result with one key and one summary line."""

    value: float = 1.0

    def to_json(self) -> dict:
        """``{"value"}``."""
        return {"value": self.value}

    def summary(self, units: str | None = None) -> str:
        """One line."""
        return f"value {self.value:g}"


@dataclass(frozen=True, eq=False)
class _Outer(Result):
    """A result whose JSON and summary contain another result's."""

    inner: _Inner = None

    def to_json(self) -> dict:
        """``{"inner": inner's JSON}``."""
        return {"inner": self.inner.to_json()}

    def summary(self, units: str | None = None) -> str:
        """The inner summary, indented."""
        return "outer\n  " + self.inner.summary(units)


@dataclass(frozen=True, eq=False)
class _Child(_Inner):
    """A subclass that extends its parent's JSON and summary through super()."""

    def to_json(self) -> dict:
        """The parent's keys and ``child``."""
        return {**super().to_json(), "child": True}

    def summary(self, units: str | None = None) -> str:
        """The parent's line and one more."""
        return super().summary(units) + "\nchild"


def test_warnings_default_to_none_and_are_listed_after_the_keys():
    plain = _Inner()
    assert plain.warnings == ()
    assert plain.to_json() == {"value": 1.0, "warnings": []}
    assert plain.summary() == "value 1"
    warned = plain.with_warnings("value is suspect; check it")
    assert warned.warnings == ("value is suspect; check it",)
    assert list(warned.to_json()) == ["value", "warnings"]
    assert warned.to_json()["warnings"] == ["value is suspect; check it"]
    assert warned.summary() == "value 1\nwarning: value is suspect; check it"
    assert plain_summary(warned) == "value 1"
    assert "warning: value is suspect" in warned._repr_html_()
    assert plain.with_warnings() is plain and plain.with_warnings("") is plain


def test_warnings_are_one_line_texts():
    assert _Inner(warnings="a single text").warnings == ("a single text",)
    assert _Inner(warnings=["  padded  "]).warnings == ("padded",)
    for bad in (["two\nlines"], [""], [3]):
        with pytest.raises(InputError) as info:
            _Inner(warnings=bad)
        assert info.value.parameter == "warnings"
    # a subclass with its own __post_init__ (Survey) is checked too
    survey = dw.survey(DATA / "survey-ft-header.csv")
    with pytest.raises(InputError):
        survey.with_warnings("first\nsecond")


def test_nested_results_and_super_calls_get_the_warnings_once():
    inner = _Inner(warnings=("inner is suspect",))
    outer = _Outer(inner=inner, warnings=("outer is suspect",))
    # the outer result's keys stay as they are: the nested JSON has no warnings key
    assert outer.to_json() == {"inner": {"value": 1.0}, "warnings": ["outer is suspect"]}
    assert outer.summary() == "outer\n  value 1\nwarning: outer is suspect"
    child = _Child(warnings=("child is suspect",))
    assert child.to_json() == {"value": 1.0, "child": True, "warnings": ["child is suspect"]}
    assert child.summary() == "value 1\nchild\nwarning: child is suspect"
    assert child.summary().count("warning:") == 1


def test_every_analysis_result_lists_warnings_in_its_json(tmp_path):
    # One result of each kind the verbs return, cheap settings; the key is always there.
    results = [
        dw.survey(DATA / "survey-ft-header.csv"),
        dw.check("vibounce"),
        dw.torque_drag("vibounce"),
        dw.broomstick("vibounce", bit_depths_m=[2000.0], friction_factors=[0.2]),
        dw.modes("vibounce", count=2),
        dw.bounce("vibounce", n_rpm=5),
        dw.spectra("vibounce", bit_depths_m=[2000.0], frequency_hz=[1.0, 2.0]),
        dw.formation_spectra("vibounce", frequency_hz=[1.0, 2.0]),
        dw.demo_cases(),
    ]
    for result in results:
        data = result.to_json()
        assert data["warnings"] == list(result.warnings), type(result).__name__
        json.dumps(data["warnings"])
    # what a report wrote keeps its keys (its analyses' warnings are in their own files)
    report = dw.report(write_case(tmp_path), tmp_path / "rep")
    assert "warnings" not in report.to_json()


# ---------------------------------------------------------------------------------------------
# The command line: stderr, the JSON on stdout, exit 0


def test_cli_prints_the_warning_on_stderr_and_lists_it_in_the_json(tmp_path, capsys):
    path = write_case(tmp_path)
    code, out, err = run(capsys, "torque-drag", path, "--json")
    assert code == 0
    data = json.loads(out)
    assert len(data["warnings"]) == 1
    text = data["warnings"][0]
    assert text.startswith("a WOB of 25000.00 klbf cannot be delivered")
    assert "check operation.wob" in text
    assert warning_lines(err) == [f"warning: {text}"]
    assert "warning" not in out.replace('"warnings"', "")  # the key only, never a line

    code, out, err = run(capsys, "torque-drag", path)
    assert code == 0
    assert "warning:" not in out and "hookload sliding" in out
    assert warning_lines(err) == [f"warning: {text}"]
    assert err.strip() == f"warning: {text}"  # one line each, nothing else
    # stdout is the summary without its warning lines; the API's summary ends with them
    result = dw.torque_drag(path)
    assert out == plain_summary(result) + "\n"
    assert result.summary().endswith(f"\nwarning: {text}")
    assert result.warnings == (text,)


def test_cli_prints_nothing_on_stderr_without_warnings(tmp_path, capsys):
    code, out, err = run(capsys, "torque-drag", write_case(tmp_path, "10"), "--json")
    assert code == 0 and err == ""
    assert json.loads(out)["warnings"] == []


def test_cli_survey_warning(capsys):
    # The vendor report's last two listed DLS values do not follow from its angles
    # (tests/io/test_survey_io.py::test_vendor_report_dls_roughly).
    code, out, err = run(capsys, "survey", str(DATA / "vendor-wellpath-report.xlsx"), "--json")
    assert code == 0
    data = json.loads(out)
    assert len(data["warnings"]) == 1 and "row 84" in data["warnings"][0]
    assert warning_lines(err) == [f"warning: {data['warnings'][0]}"]
    code, out, err = run(capsys, "survey", str(DATA / "survey-ft-header.csv"), "--json")
    assert code == 0 and err == "" and json.loads(out)["warnings"] == []


def test_cli_spectra_warning_without_damping(capsys):
    # vibounce has axial damping only (damping.constant, levels): torsion is undamped.
    argv = ["spectra", "vibounce", "--bit-depths", "6000", "--fmax", "2", "--json"]
    code, out, err = run(capsys, *argv, "--motion", "torsional")
    assert code == 0
    data = json.loads(out)
    assert len(data["warnings"]) == 1
    assert data["warnings"][0].startswith("no damping at all in the torsional motion")
    assert warning_lines(err) == [f"warning: {data['warnings'][0]}"]
    code, out, err = run(capsys, *argv)
    assert code == 0 and err == "" and json.loads(out)["warnings"] == []


def test_cli_warnings_go_to_stderr_with_a_figure_too(tmp_path, capsys):
    fig = tmp_path / "td.png"
    code, out, err = run(capsys, "torque-drag", write_case(tmp_path), "-o", str(fig))
    assert code == 0 and fig.is_file() and "warning:" not in out
    assert f"wrote {fig}" in err and len(warning_lines(err)) == 1


# ---------------------------------------------------------------------------------------------
# The HTML report shows them per analysis


def test_report_shows_the_warnings_of_each_analysis(tmp_path):
    report = dw.report(write_case(tmp_path), tmp_path / "rep")
    by_name = {a["name"]: a["warnings"] for a in report.analyses}
    # the WOB in torque and drag; the case has no damping at all: the map and the formations
    assert len(by_name["torque-drag"]) == 1 and by_name["survey"] == []
    assert len(by_name["spectra"]) == 1 and len(by_name["formations"]) == 1
    index = (tmp_path / "rep" / "index.html").read_text()
    for name, texts in by_name.items():
        written = json.loads((tmp_path / "rep" / f"{name}.json").read_text())
        assert written["warnings"] == texts, name
        for text in texts:
            assert html.escape(text) in index, (name, text)
    # each warning once in the findings table at the top and once under its analysis's heading
    table_end = index.index("</table>")
    table, sections = index[:table_end], index[table_end:]
    expected = sum(map(len, by_name.values()))
    assert table.count("<strong>warning:</strong>") == expected
    assert sections.count("<strong>warning:</strong>") == expected
    heading = sections.index("Soft-string torque and drag")
    assert heading < sections.index("cannot be delivered") < sections.index("(broomstick)")
    assert report.to_dataframe().shape[0] == len(report.analyses) + len(report.skipped)
