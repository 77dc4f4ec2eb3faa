"""An HTML report with every analysis that applies to a case (``drillwave report``/``demo``).

Each analysis writes a figure (PNG) and its JSON next to ``index.html``. An analysis applies
when the case has what it needs (a rig for the axial rig boundary, an AOT for the placement
map, ...); the report says which were skipped and why.
"""

from __future__ import annotations

import html
import json
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

from drillwave.case import Case, load_case
from drillwave.errors import InputError


@dataclass(frozen=True)
class Analysis:
    """One report entry: ``run(case)`` returns a result with ``.plot()`` and ``.to_json()``,
    or ``None`` with ``why`` when it does not apply."""

    name: str
    title: str
    run: Callable[[Case], object]


class NotApplicable(Exception):
    """Raised by an analysis that does not apply to a case (the message says why)."""


def _survey(case: Case):
    from drillwave.string.builder import well_survey

    return well_survey(case)


def _torque_drag(case: Case):
    from drillwave.analysis.torque_drag import torque_drag as torque_drag_for_case
    from drillwave.string.builder import build_grid

    if case.friction is None:
        raise NotApplicable("the case has no friction section")
    return torque_drag_for_case(case, build_grid(case))


def _broomstick(case: Case):
    from drillwave.analysis.torque_drag import broomstick

    if case.friction is None:
        raise NotApplicable("the case has no friction section")
    return broomstick(case)


ANALYSES: list[Analysis] = [
    Analysis("survey", "Well path: plan view, vertical section, dogleg severity", _survey),
    Analysis("torque-drag", "Soft-string torque and drag", _torque_drag),
    Analysis(
        "broomstick", "Hookload against bit depth by friction factor (broomstick)", _broomstick
    ),
]
"""The analyses a report runs, in order. Later modules append theirs."""


def _extra_analyses() -> list[Analysis]:
    try:
        from drillwave.analysis.verbs import report_analyses
    except ImportError:
        return []
    return report_analyses(NotApplicable)


def write_report(
    case_name: str, folder: Path, *, units: str | None = None, progress: bool = True
) -> dict:
    """Run every analysis that applies to a case; write figures, JSON and ``index.html``.

    Parameters
    ----------
    case_name : str
        Case file path or embedded case name (:func:`drillwave.case.load_case`).
    folder : Path
        Output folder, created if needed.
    units : {'si', 'oilfield'}, optional
        Units of the figures; the JSON files are SI either way. Default: each case's own.
    progress : bool
        Print each analysis name on stderr as it runs; default True.

    Returns
    -------
    dict
        Summary ``{"case", "folder", "analyses": [...], "skipped": {name: why}}``.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    case = load_case(case_name)
    units = units or case.units  # each case in its own unit system by default
    folder = Path(folder)
    try:
        folder.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise InputError(f"cannot create the output folder ({exc})", file=str(folder)) from None
    done: list[dict] = []
    skipped: dict[str, str] = {}
    for analysis in ANALYSES + _extra_analyses():
        if progress:
            print(f"  {analysis.name} ...", file=sys.stderr)
        try:
            result = analysis.run(case)
        except NotApplicable as why:
            skipped[analysis.name] = str(why)
            continue
        from drillwave.cli import jsonable

        (folder / f"{analysis.name}.json").write_text(json.dumps(jsonable(result.to_json())))
        fig = result.plot(units=units)
        fig.savefig(folder / f"{analysis.name}.png", dpi=110, bbox_inches="tight")
        plt.close(fig)
        done.append(
            {
                "name": analysis.name,
                "title": analysis.title,
                "figure": f"{analysis.name}.png",
                "json": f"{analysis.name}.json",
            }
        )
    _write_index(folder, case, done, skipped)
    return {
        "case": case.name,
        "folder": str(folder),
        "analyses": [d["name"] for d in done],
        "skipped": skipped,
    }


def _write_index(folder: Path, case: Case, done: list[dict], skipped: dict[str, str]) -> None:
    parts = [
        "<!doctype html><html><head><meta charset='utf-8'>",
        f"<title>drillwave — {html.escape(case.name)}</title>",
        "<style>body{font-family:sans-serif;max-width:1100px;margin:auto}"
        "img{max-width:100%;border:1px solid #ddd}</style></head><body>",
        f"<h1>drillwave report — {html.escape(case.name)}</h1>",
        f"<p>{html.escape(case.description)}</p>",
    ]
    for d in done:
        parts.append(f"<h2>{html.escape(d['title'])}</h2>")
        parts.append(f"<p><a href='{d['json']}'>{d['json']}</a></p>")
        parts.append(f"<img src='{d['figure']}' alt='{html.escape(d['title'])}'>")
    if skipped:
        parts.append("<h2>Not applicable to this case</h2><ul>")
        parts.extend(f"<li>{html.escape(k)}: {html.escape(v)}</li>" for k, v in skipped.items())
        parts.append("</ul>")
    parts.append("</body></html>")
    (folder / "index.html").write_text("\n".join(parts), encoding="utf-8")


def write_demo(
    cases: list[str], folder: Path, *, units: str | None = None, progress: bool = True
) -> dict:
    """One report per case in ``folder/<case>/`` and an ``index.html`` linking them.

    Parameters
    ----------
    cases : list of str
        Case file paths or embedded case names; each report goes to ``folder/<stem>/``.
    folder : Path
        Output folder.
    units : {'si', 'oilfield'}, optional
        Units of the figures; the JSON files are SI either way. Default: each case's own.
    progress : bool
        Print each analysis name on stderr as it runs; default True.

    Returns
    -------
    dict
        ``{"folder", "cases": [summary of :func:`write_report` per case]}``.
    """
    folder = Path(folder)
    summaries = []
    for name in cases:
        if progress:
            print(f"{name}:", file=sys.stderr)
        sub = folder / Path(name).stem
        summaries.append(write_report(name, sub, units=units, progress=progress))
    links = "\n".join(
        f"<li><a href='{Path(s['folder']).name}/index.html'>{html.escape(s['case'])}</a>: "
        f"{html.escape(', '.join(s['analyses']))}</li>"
        for s in summaries
    )
    (folder / "index.html").write_text(
        "<!doctype html><html><head><meta charset='utf-8'><title>drillwave demo</title>"
        f"</head><body><h1>drillwave demo</h1><ul>{links}</ul></body></html>",
        encoding="utf-8",
    )
    return {"folder": str(folder), "cases": summaries}
