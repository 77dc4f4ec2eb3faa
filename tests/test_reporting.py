"""The HTML report's findings table (drillwave.reporting): what each analysis found, at the top."""

from __future__ import annotations

import html
import re

import drillwave as dw


def test_report_opens_with_the_findings_of_every_analysis(tmp_path, vibounce_case):
    result = dw.report(vibounce_case, tmp_path / "r")
    page = (tmp_path / "r" / "index.html").read_text(encoding="utf-8")
    findings = page[page.index("<h2>Findings</h2>") : page.index("</table>")]
    assert page.index("<h2>Findings</h2>") < page.index("<img")  # the table comes first
    for analysis in result.analyses:
        # every analysis has a row, linked to its section, holding its summary's first line
        assert f"href='#{analysis['name']}'" in findings
        assert f"id='{analysis['name']}'" in page
        first = analysis["findings"][0].strip()
        assert html.escape(first) in findings
    # the survey row is one line about the path, not the station table
    survey = next(a for a in result.analyses if a["name"] == "survey")
    assert len(survey["findings"]) == 1 and "stations to MD" in survey["findings"][0]
    assert "8487.2 ft" in survey["findings"][0]  # the case's own units
    # the torque-and-drag row holds the hookloads in klbf
    torque = next(a for a in result.analyses if a["name"] == "torque-drag")
    assert any(re.search(r"hookload trip_out\s+\d+\.\d+ klbf", line) for line in torque["findings"])


def test_demo_index_lists_each_case_with_its_findings(tmp_path):
    result = dw.demo("vibounce", tmp_path / "d")
    page = (tmp_path / "d" / "index.html").read_text(encoding="utf-8")
    (report,) = result.reports
    assert "vibounce/index.html#bounce" in page
    bounce = next(a for a in report.analyses if a["name"] == "bounce")
    assert html.escape(bounce["findings"][0].strip()) in page


def test_a_case_with_controllers_reports_a_run_and_their_comparison(tmp_path):
    """The report of stickslip gains the time-domain run and the controller comparison of
    Shor (2016) §5.6.5, each with its figure, JSON and findings; a case without controllers
    skips them and says why."""
    import drillwave as dw

    written = dw.report("stickslip", tmp_path / "ss")
    names = [a["name"] for a in written.analyses]
    assert {"simulate", "controller-comparison", "controllers", "mobility"} <= set(names)
    assert (tmp_path / "ss" / "controller-comparison.png").exists()
    index = (tmp_path / "ss" / "index.html").read_text()
    assert "stick-slip index" in index and "matching-50" in index
    other = dw.report("vibounce", tmp_path / "vb")
    assert other.skipped["simulate"] == "the case has no controllers section"
