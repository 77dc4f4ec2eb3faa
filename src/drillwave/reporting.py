"""An HTML report with every analysis that applies to a case (``drillwave report``/``demo``).

Each analysis writes a figure (PNG) and its JSON next to ``index.html``. An analysis applies
when the case has what it needs (a friction section for torque and drag, a rig and a bit with
lobes for bit bounce, an AOT for the AOT analyses); the report says which were skipped and why.

:func:`report` and :func:`demo` are the functions behind the verbs (``drillwave.report`` and
``drillwave.demo`` at the package top).
"""

from __future__ import annotations

import html
import json
import math
import sys
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from drillwave.case import Case, as_case
from drillwave.errors import InputError
from drillwave.io.json import jsonable
from drillwave.results import Result

DEMO_CASES = ("horizontal-aot", "vibounce", "stickslip")
"""Cases ``drillwave demo`` runs: the default (a horizontal well with an AOT), the bit-bounce
case of Shor (2016) Tables 4.1-4.2 and the controller comparison of Tables 5.1-5.3."""

DEMO_FOLDER = "drillwave-demo"
"""Folder ``drillwave demo`` writes to by default."""


@dataclass(frozen=True)
class Analysis:
    """One report entry: ``run(case)`` returns a result with ``.plot()`` and ``.to_json()``,
    or raises :class:`NotApplicable` saying why it does not apply.

    Attributes
    ----------
    name : str
        File stem of its figure and JSON (``torque-drag``).
    title : str
        Heading in ``index.html``.
    run : callable
        ``run(case) -> Result``.
    plot_kind : str, optional
        The ``kind`` its figure is drawn as (``result.plot(kind=...)``); None: the default.
    """

    name: str
    title: str
    run: Callable[[Case], object]
    plot_kind: str | None = None


class NotApplicable(Exception):
    """Raised by an analysis that does not apply to a case (the message says why)."""


# ---------------------------------------------------------------------------------------------
# The analyses of a report, each through the public function of its verb


def _survey(case: Case):
    from drillwave.results import for_case
    from drillwave.string.builder import well_survey

    return for_case(well_survey(case), case)  # the figure and findings name the case


def _needs_friction(case: Case) -> None:
    if case.friction is None:
        raise NotApplicable("the case has no friction section")


def _torque_drag(case: Case):
    from drillwave.analysis.torque_drag import torque_drag

    _needs_friction(case)
    return torque_drag(case)


def _broomstick(case: Case):
    from drillwave.analysis.torque_drag import broomstick

    _needs_friction(case)
    return broomstick(case)


def _axial_modes(case: Case):
    from drillwave.analysis.modes import modes

    return modes(case, motion="axial")


def _torsional_modes(case: Case):
    from drillwave.analysis.modes import modes

    return modes(case, motion="torsional")


def _bounce(case: Case):
    from drillwave.analysis.bounce import bounce

    if case.rig is None or case.bit is None or case.bit.lobes is None:
        raise NotApplicable("bit bounce needs a rig section and a bit with lobes")
    return bounce(case)


def _spectra(case: Case):
    from drillwave.analysis.spectra import spectra

    return spectra(case, sensor="bit")


def _formations(case: Case):
    from drillwave.analysis.spectra import formation_spectra

    return formation_spectra(case)


def _needs_aot(case: Case) -> None:
    from drillwave.model import aot_components

    if not aot_components(case):
        raise NotApplicable("the case has no AOT")


def _aot_response(case: Case):
    from drillwave.analysis.aot import aot_response

    _needs_aot(case)
    return aot_response(case)


def _aot_placement(case: Case):
    from drillwave.analysis.aot import aot

    _needs_aot(case)
    return aot(case)


def _aot_benefit(case: Case):
    from drillwave.analysis.aot import aot_benefit

    _needs_aot(case)
    return aot_benefit(case)


def _needs_controllers(case: Case) -> None:
    if not case.controllers:
        raise NotApplicable("the case has no controllers section")


def _applies(run, case: Case):
    """``run(case)``, or NotApplicable with the reason when the case's controller setup cannot
    run it (a ``pi`` controller without ``top_drive``, ``operation.rpm`` 0 ...)."""
    _needs_controllers(case)
    try:
        return run(case)
    except InputError as exc:
        raise NotApplicable(str(exc)) from None


def _simulate(case: Case):
    from drillwave.analysis.simulate import simulate

    return _applies(simulate, case)


def _controller_comparison(case: Case):
    from drillwave.analysis.simulate import compare_controllers

    _needs_controllers(case)
    if len(case.controllers) < 2:
        raise NotApplicable("the case has one controller: nothing to compare")
    return _applies(compare_controllers, case)


def _controllers(case: Case):
    from drillwave.analysis.controllers import controllers

    return _applies(controllers, case)


def _mobility(case: Case):
    from drillwave.analysis.mobility import mobility

    return _applies(mobility, case)


def _assessment(case: Case):
    from drillwave.analysis.assessment import controller_assessment

    return _applies(controller_assessment, case)


def _top_drive_inertia(case: Case):
    from drillwave.analysis.top_drive_inertia import top_drive_inertia

    _needs_controllers(case)
    if case.top_drive is None:
        raise NotApplicable("the case has no top_drive: no inertia to assess")
    return _applies(top_drive_inertia, case)


def _image(case: Case):
    from drillwave.analysis.image import image
    from drillwave.imaging.synthetic import rig

    _needs_controllers(case)
    if case.top_drive is None:
        raise NotApplicable(
            "imaging drives the case's rig (top drive and controller) with white-noise speed"
        )

    def run(c):
        return image(rig("white_noise", case=c, torque="pipe"), case=c, method="transfer")

    return _applies(run, case)


ENVELOPE_RPM = (20.0, 40.0, 60.0, 90.0, 120.0)
"""Surface speeds of the report's stick-slip envelope [rpm]."""

ENVELOPE_WOB_SCALE = (0.5, 0.75, 1.0, 1.5, 2.0)
"""Its weights on bit, as multiples of the bit law's reference WOB [-]."""

ENVELOPE_DURATION_S = 40.0
"""Length of each of its time-domain runs [s]: long enough for the stiff PI's stick-slip to
settle on stickslip (its cycle is about 4 s), short enough for a report."""


def _envelope(case: Case):
    from drillwave.analysis.envelope import stick_slip_envelope

    _needs_controllers(case)
    rock = case.bit_rock
    if rock is None:
        raise NotApplicable("the case has no bit_rock: no stick-slip to map")
    reference = rock.reference_wob if rock.reference_wob is not None else case.operation.wob
    if not reference > 0:
        raise NotApplicable(
            "the case gives the bit law no WOB to scale from (bit_rock.reference_wob or "
            "operation.wob): an envelope over WOB would repeat one bit"
        )
    rpm = [v * 2.0 * math.pi / 60.0 for v in ENVELOPE_RPM]
    wob = [k * float(reference) for k in ENVELOPE_WOB_SCALE]

    def run(c):
        return stick_slip_envelope(c, rpm, wob, duration_s=ENVELOPE_DURATION_S)

    return _applies(run, case)


ANALYSES: tuple[Analysis, ...] = (
    Analysis("survey", "Well path: plan view, vertical section, dogleg severity", _survey),
    Analysis("torque-drag", "Soft-string torque and drag", _torque_drag),
    Analysis(
        "broomstick", "Hookload against bit depth by friction factor (broomstick)", _broomstick
    ),
    Analysis("modes-axial", "Axial natural frequencies and mode shapes", _axial_modes),
    Analysis("modes-torsional", "Torsional natural frequencies and mode shapes", _torsional_modes),
    Analysis(
        "bounce", "Bit-bounce phase diagram against surface RPM (Shor 2016 Fig. 4.7)", _bounce
    ),
    Analysis(
        "spectra", "Response near the bit against frequency and bit depth (Fig. 4.12)", _spectra
    ),
    Analysis(
        "formations", "Response near the bit by formation stiffness (Fig. 4.13-4.14)", _formations
    ),
    Analysis("aot-response", "AOT response along the string (Fig. 4.3/4.21)", _aot_response),
    Analysis("aot-placement", "AOT placement map (Fig. 4.4/4.23)", _aot_placement),
    Analysis(
        "aot-benefit",
        "What the AOT buys: sliding hookload and WOB with and without it",
        _aot_benefit,
    ),
    Analysis(
        "simulate",
        "Time-domain run with the case's first controller (Shor 2016 Fig. 5.19)",
        _simulate,
    ),
    Analysis(
        "controller-comparison",
        "Controllers compared over 120 s: stick-slip metrics (Shor 2016 §5.6.5)",
        _controller_comparison,
    ),
    Analysis(
        "controllers",
        "Top-drive reflectivity and sensitivity of each controller (Fig. 5.36-5.37)",
        _controllers,
    ),
    Analysis(
        "mobility",
        "Drillstring mobility seen from the bit against frequency and depth (Fig. 5.27-5.30)",
        _mobility,
    ),
    Analysis(
        "mobility-spectrogram",
        "Drillstring mobility as a spectrogram over bit depth (Fig. 5.31-5.35)",
        _mobility,
        plot_kind="spectrogram",
    ),
    Analysis(
        "controller-assessment",
        "The first controller's reflectivity at each torsional mode along depth, and a PI "
        "retuned at every depth (Shor 2016 §5.7.3)",
        _assessment,
    ),
    Analysis(
        "top-drive-inertia",
        "Reflection and transmission of the top drive's inertia alone (Fig. 6.3-6.4)",
        _top_drive_inertia,
    ),
    Analysis(
        "stick-slip-envelope",
        "Stick-slip severity over surface RPM x WOB per controller, time domain against the "
        "frequency-domain prediction",
        _envelope,
    ),
    Analysis(
        "image",
        "Torsional image of the string: the rig under white-noise speed, the H1 transfer "
        "function against one-way distance (Shor 2016 §6.5.3, Fig. 6.20-6.22)",
        _image,
    ),
)
"""The analyses a report runs, in order."""


# ---------------------------------------------------------------------------------------------
# Results


@dataclass(frozen=True, eq=False)
class ReportResult(Result):
    """What :func:`report` wrote.

    Attributes
    ----------
    case : str
        The case's name.
    folder : str
        The report's folder (``index.html`` inside).
    analyses : tuple of dict
        Per analysis written: ``name``, ``title``, ``figure`` and ``json`` (file names) and
        ``warnings`` (the analysis's :attr:`~drillwave.results.Result.warnings`, a list).
    skipped : dict of str to str
        Analyses that do not apply to the case → why.

    Its JSON is what the report wrote, without a ``warnings`` key: each analysis's warnings
    are in its JSON file, in :attr:`analyses` and under its heading in ``index.html``.
    """

    case: str
    folder: str
    analyses: tuple
    skipped: dict = field(default_factory=dict)

    _lists_warnings = False

    @property
    def index(self) -> Path:
        """Path of the report's ``index.html``."""
        return Path(self.folder) / "index.html"

    def to_json(self) -> dict:
        """``{"case", "folder", "analyses": [names], "skipped": {name: why}}``."""
        return {
            "case": self.case,
            "folder": self.folder,
            "analyses": [a["name"] for a in self.analyses],
            "skipped": dict(self.skipped),
        }

    def to_dataframe(self):
        """One row per analysis, written or skipped (``name, title, figure, json, skipped``).

        Returns
        -------
        pandas.DataFrame
        """
        import pandas as pd

        rows = [{**a, "skipped": None} for a in self.analyses]
        rows += [
            {"name": k, "title": None, "figure": None, "json": None, "skipped": v}
            for k, v in self.skipped.items()
        ]
        columns = ["name", "title", "figure", "json", "skipped"]
        return pd.DataFrame(rows, columns=columns).assign(case=self.case)

    def summary(self, units: str | None = None) -> str:
        """``wrote FOLDER/index.html (N analyses)``.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Accepted for the protocol; the line has no quantities.
        """
        self.display_units(units)
        return f"wrote {self.index} ({len(self.analyses)} analyses)"


@dataclass(frozen=True, eq=False)
class DemoResult(Result):
    """What :func:`demo` wrote: one report per case and an ``index.html`` linking them.

    Attributes
    ----------
    folder : str
        The demo's folder.
    reports : tuple of ReportResult
        One per case, in ``folder/<case>/``.

    Its JSON, like a report's, has no ``warnings`` key (they are in the reports).
    """

    folder: str
    reports: tuple

    _lists_warnings = False

    def to_json(self) -> dict:
        """``{"folder", "cases": [each report's JSON]}``."""
        return {"folder": self.folder, "cases": [r.to_json() for r in self.reports]}

    def to_dataframe(self):
        """One row per case and analysis (:meth:`ReportResult.to_dataframe` stacked).

        Returns
        -------
        pandas.DataFrame
        """
        import pandas as pd

        return pd.concat([r.to_dataframe() for r in self.reports], ignore_index=True)

    def summary(self, units: str | None = None) -> str:
        """``wrote FOLDER/index.html (N analyses)``, N over all cases.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Accepted for the protocol; the line has no quantities.
        """
        self.display_units(units)
        count = sum(len(r.analyses) for r in self.reports)
        return f"wrote {Path(self.folder) / 'index.html'} ({count} analyses)"


@dataclass(frozen=True, eq=False)
class CaseNames(Result):
    """The embedded cases (``drillwave demo --list``).

    Attributes
    ----------
    names : tuple of str
        Names, sorted; each loads with :func:`drillwave.load_case`.
    """

    names: tuple

    def to_json(self) -> dict:
        """``{"cases": [names]}``."""
        return {"cases": list(self.names)}

    def to_dataframe(self):
        """One row per case (column ``case``).

        Returns
        -------
        pandas.DataFrame
        """
        import pandas as pd

        return pd.DataFrame({"case": list(self.names)})

    def summary(self, units: str | None = None) -> str:
        """One name per line.

        Parameters
        ----------
        units : {'si', 'oilfield'}, optional
            Accepted for the protocol; the lines have no quantities.
        """
        self.display_units(units)
        return "\n".join(self.names)


# ---------------------------------------------------------------------------------------------
# The verbs


def report(
    case: Case | str, folder: str | Path, *, units: str | None = None, progress: bool = False
) -> ReportResult:
    """Run every analysis that applies to a case; write figures, JSON and ``index.html``.

    Parameters
    ----------
    case : Case, str or Path
        A case, an embedded case name or a case file (:func:`drillwave.case.as_case`).
    folder : str or Path
        Output folder, created if needed.
    units : {'si', 'oilfield'}, optional
        Units of the figures; the JSON files are SI either way. Default: the case's own.
    progress : bool
        Print each analysis name on stderr as it runs; default False.

    Returns
    -------
    ReportResult

    Raises
    ------
    InputError
        A bad case, units or folder, or an analysis refusing the case.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    case = as_case(case)
    units = units or case.units  # each case in its own unit system by default
    if units not in ("si", "oilfield"):
        raise InputError(f"units '{units}' is not one of si, oilfield", parameter="units")
    folder = Path(folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"cannot create the output folder ({exc})", file=str(folder)) from None
    done: list[dict] = []
    skipped: dict[str, str] = {}
    for analysis in ANALYSES:
        if progress:
            print(f"  {analysis.name} ...", file=sys.stderr)
        try:
            result = analysis.run(case)
        except NotApplicable as why:
            skipped[analysis.name] = str(why)
            continue
        (folder / f"{analysis.name}.json").write_text(json.dumps(jsonable(result.to_json())))
        if analysis.plot_kind is None:
            fig = result.plot(units=units)
        else:
            fig = result.plot(units=units, kind=analysis.plot_kind)
        fig.savefig(folder / f"{analysis.name}.png", dpi=110, bbox_inches="tight")
        plt.close(fig)
        done.append(
            {
                "name": analysis.name,
                "title": analysis.title,
                "figure": f"{analysis.name}.png",
                "json": f"{analysis.name}.json",
                "warnings": list(getattr(result, "warnings", ())),
                "findings": list(result.findings(units)),
            }
        )
    _write_index(folder, case, done, skipped)
    return ReportResult(
        case=case.name,
        folder=str(folder),
        analyses=tuple(done),
        skipped=skipped,
        case_units=case.units,
        case_label=case.name,
    )


def demo(
    case: Case | str | Sequence[Case | str] | None = None,
    folder: str | Path = DEMO_FOLDER,
    *,
    units: str | None = None,
    progress: bool = False,
) -> DemoResult:
    """The reports of the demo cases (or of the given cases) and an ``index.html`` of them.

    Parameters
    ----------
    case : Case, str, Path or a sequence of them, optional
        The case or cases to report on (embedded names, files or cases); default
        :data:`DEMO_CASES`. Each report goes to ``folder/<case file stem>/``.
    folder : str or Path
        Output folder; default :data:`DEMO_FOLDER`.
    units : {'si', 'oilfield'}, optional
        Units of the figures; default each case's own.
    progress : bool
        Print each case and analysis name on stderr as it runs; default False.

    Returns
    -------
    DemoResult
    """
    if case is None:
        cases: list = list(DEMO_CASES)
    elif isinstance(case, Case | str | Path):
        cases = [case]
    else:
        cases = list(case)
    folder = Path(folder)
    reports = []
    for item in cases:
        label = Path(item.source if isinstance(item, Case) else str(item))
        if progress:
            print(f"{item.name if isinstance(item, Case) else item}:", file=sys.stderr)
        reports.append(report(item, folder / label.stem, units=units, progress=progress))
    links = "\n".join(
        f"<li><a href='{Path(r.folder).name}/index.html'>{html.escape(r.case)}</a>"
        + _findings_table(list(r.analyses))
        .replace("<h2>Findings</h2>", "")
        .replace("href='#", f"href='{Path(r.folder).name}/index.html#")
        + "</li>"
        for r in reports
    )
    (folder / "index.html").write_text(
        "<!doctype html><html><head><meta charset='utf-8'><title>drillwave demo</title>"
        f"</head><body><h1>drillwave demo</h1><ul>{links}</ul></body></html>",
        encoding="utf-8",
    )
    return DemoResult(folder=str(folder), reports=tuple(reports))


def demo_cases() -> CaseNames:
    """The embedded cases, by name (``drillwave demo --list``).

    Returns
    -------
    CaseNames
    """
    from drillwave.case import embedded_case_names

    return CaseNames(names=tuple(embedded_case_names()))


def _findings_table(done: list[dict]) -> str:
    """The findings of every analysis (its summary lines, warnings marked) as an HTML table."""
    rows = []
    for d in done:
        lines = [html.escape(line.strip()) for line in d.get("findings", ()) if line.strip()]
        lines += [f"<strong>warning:</strong> {html.escape(w)}" for w in d.get("warnings", ())]
        rows.append(
            f"<tr><td><a href='#{d['name']}'>{html.escape(d['title'])}</a></td>"
            f"<td>{'<br>'.join(lines)}</td></tr>"
        )
    return (
        "<h2>Findings</h2><table class='findings'><tr><th>analysis</th><th>what it found</th>"
        "</tr>" + "".join(rows) + "</table>"
    )


def _write_index(folder: Path, case: Case, done: list[dict], skipped: dict[str, str]) -> None:
    parts = [
        "<!doctype html><html><head><meta charset='utf-8'>",
        f"<title>drillwave — {html.escape(case.name)}</title>",
        "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}"
        "img{max-width:100%;border:1px solid #ddd}"
        ".warnings{background:#fff4e5;border-left:4px solid #e67e00;padding:.5em 1.5em}"
        "table.findings{border-collapse:collapse}table.findings td,table.findings th{"
        "border:1px solid #ddd;padding:.3em .6em;vertical-align:top;text-align:left}"
        "</style></head><body>",
        f"<h1>drillwave report — {html.escape(case.name)}</h1>",
        f"<p>{html.escape(case.description)}</p>",
        _findings_table(done),
    ]
    for d in done:
        parts.append(f"<h2 id='{d['name']}'>{html.escape(d['title'])}</h2>")
        parts.append(f"<pre>{html.escape(chr(10).join(d['findings']))}</pre>")
        if d.get("warnings"):
            parts.append("<ul class='warnings'>")
            parts.extend(
                f"<li><strong>warning:</strong> {html.escape(w)}</li>" for w in d["warnings"]
            )
            parts.append("</ul>")
        parts.append(f"<p><a href='{d['json']}'>{d['json']}</a></p>")
        parts.append(f"<img src='{d['figure']}' alt='{html.escape(d['title'])}'>")
    if skipped:
        parts.append("<h2>Not applicable to this case</h2><ul>")
        parts.extend(f"<li>{html.escape(k)}: {html.escape(v)}</li>" for k, v in skipped.items())
        parts.append("</ul>")
    parts.append("</body></html>")
    (folder / "index.html").write_text("\n".join(parts), encoding="utf-8")


__all__ = [
    "ANALYSES",
    "DEMO_CASES",
    "Analysis",
    "CaseNames",
    "DemoResult",
    "NotApplicable",
    "ReportResult",
    "demo",
    "demo_cases",
    "report",
]
