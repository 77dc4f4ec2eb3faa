"""Regenerate the survey reader fixtures in tests/data from the reference files.

Run from the repository root: ``python tests/data/make_survey_fixtures.py``. The fixtures are
committed; this script documents how they were made (same numbers as the reference files in
/work/shared/reference/data, laid out as other exporters do).
"""

from __future__ import annotations

import csv
from pathlib import Path

import openpyxl

REFERENCE = Path("/work/shared/reference/data")
HERE = Path(__file__).parent


def _iscwsa(name):
    rows = []
    for line in (REFERENCE / name).read_text().splitlines():
        if line.strip():
            rows.append([c.strip() for c in line.split("\t")])
    return rows


def vendor_xlsx():
    """The vendor report as a spreadsheet: same cells, numbers as numeric cells."""
    book = openpyxl.Workbook()
    sheet = book.active
    sheet.title = "Wellpath"
    with open(REFERENCE / "vendor-wellpath-report.csv", newline="") as f:
        for r, cells in enumerate(csv.reader(f), start=1):
            for c, text in enumerate(cells, start=1):
                if not text:
                    continue
                try:
                    value = float(text)
                except ValueError:
                    value = text
                sheet.cell(row=r, column=c, value=value)
    book.save(HERE / "vendor-wellpath-report.xlsx")


def witsml_iscwsa2():
    """ISCWSA well #2 (feet) as a WITSML 1.4.1 trajectory."""
    rows = _iscwsa("iscwsa-2.txt")
    out = [
        '<?xml version="1.0" encoding="utf-8"?>',
        '<trajectorys xmlns="http://www.witsml.org/schemas/1series" version="1.4.1.1">',
        '  <trajectory uidWell="W-2" uidWellbore="B-2" uid="T-2">',
        "    <nameWell>ISCWSA example well 2</nameWell>",
        "    <nameWellbore>ISCWSA example well 2</nameWellbore>",
        "    <name>Definitive survey</name>",
    ]
    for i, (md, inc, azi, tvd) in enumerate(rows):
        md, inc, azi, tvd = (x.replace(",", ".") for x in (md, inc, azi, tvd))
        out += [
            f'    <trajectoryStation uid="S{i}">',
            "      <typeTrajStation>MWD</typeTrajStation>",
            f'      <md uom="ft">{md}</md>',
            f'      <tvd uom="ft">{tvd}</tvd>',
            f'      <incl uom="dega">{inc}</incl>',
            f'      <azi uom="dega">{azi}</azi>',
            "    </trajectoryStation>",
        ]
    out += ["  </trajectory>", "</trajectorys>", ""]
    (HERE / "iscwsa-2-trajectory.xml").write_text("\n".join(out))


def csv_feet_header():
    """ISCWSA well #2, first 60 stations, with title rows, a '(ft)' header and a footer."""
    rows = _iscwsa("iscwsa-2.txt")[:60]
    with open(HERE / "survey-ft-header.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["Survey listing"])
        w.writerow(["Well: ISCWSA #2"])
        w.writerow([])
        w.writerow(["MD (ft)", "Inclination (deg)", "Azimuth (deg)", "TVD (ft)"])
        for row in rows:
            w.writerow([x.replace(",", ".") for x in row])
        w.writerow([])
        w.writerow(["End of listing"])


def semicolon_units_row():
    """ISCWSA well #3, first 80 stations, ';' separated with decimal commas and a units row."""
    rows = _iscwsa("iscwsa-3.txt")[:80]
    lines = ["Md;Incl;Azim;TVD", "m;deg;deg;m"] + [";".join(r) for r in rows]
    (HERE / "survey-semicolon-units-row.txt").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    vendor_xlsx()
    witsml_iscwsa2()
    csv_feet_header()
    semicolon_units_row()
