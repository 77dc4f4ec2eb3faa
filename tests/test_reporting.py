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
    assert {
        "simulate",
        "controller-comparison",
        "controllers",
        "mobility",
        "mobility-spectrogram",
        "controller-assessment",
        "top-drive-inertia",
        "image",
    } <= set(names)
    for name in ("controller-comparison", "mobility-spectrogram", "top-drive-inertia", "image"):
        assert (tmp_path / "ss" / f"{name}.png").exists()
    # stickslip's bit law has no WOB to scale from (Table 5.3 gives none): no envelope over
    # WOB, and the report says why instead of drawing one bit five times
    assert "no WOB to scale from" in written.skipped["stick-slip-envelope"]
    index = (tmp_path / "ss" / "index.html").read_text()
    assert "stick-slip index" in index and "matching-50" in index
    other = dw.report("vibounce", tmp_path / "vb")
    assert other.skipped["simulate"] == "the case has no controllers section"
    assert other.skipped["image"] == "the case has no controllers section"


def test_the_envelope_joins_a_report_when_the_bit_law_scales_with_wob(monkeypatch):
    """With bit_rock.reference_wob the report maps stick-slip over its RPM x WOB grid for every
    controller: 20-120 rpm and 0.5-2x the reference WOB."""
    import pytest

    from drillwave import reporting

    case = dw.load_case("stickslip").replace(
        bit_rock={"reference_wob": "20 klbf"}, operation={"wob": "20 klbf"}
    )
    monkeypatch.setattr(reporting, "ENVELOPE_DURATION_S", 5.0)  # a smoke run, not a result
    analysis = next(a for a in reporting.ANALYSES if a.name == "stick-slip-envelope")
    data = analysis.run(case).to_json()
    assert data["rpm"] == pytest.approx(reporting.ENVELOPE_RPM, rel=1e-12)
    klbf = 4448.2216152605  # N
    wob = [k * 20 * klbf for k in reporting.ENVELOPE_WOB_SCALE]
    assert data["wob_n"] == pytest.approx(wob, rel=1e-9)
    assert [c["controller"] for c in data["controllers"]] == list(case.controllers)
