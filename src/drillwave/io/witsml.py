"""WITSML 1.4.1 trajectory files: the stations of the first ``<trajectory>``.

The XML is parsed by defusedxml with every document type declaration refused, so no entity is
ever defined or resolved whatever the file's encoding (a UTF-16 file with
``<!DOCTYPE ... [<!ENTITY x "150">]>`` is refused like a UTF-8 one). A
``<trajectoryStation>`` that is not a child of a ``<trajectory>`` is an error, not dropped.
User text that goes into a message (a ``uid``, a value) is excerpted and kept on one line.
"""

from __future__ import annotations

import codecs
import math
import xml.etree.ElementTree as ET

import numpy as np
from defusedxml import DTDForbidden, EntitiesForbidden, ExternalReferenceForbidden
from defusedxml import ElementTree as DefusedET

from drillwave.errors import InputError, excerpt, format_value
from drillwave.io.survey_table import (
    _REQUIRED,
    SurveyTable,
    _dls_factor,
    _is_empty,
    _length_factor,
    _number,
)
from drillwave.units import convert

WITSML_NAMESPACE = "http://www.witsml.org/schemas/1series"

_WITSML_LENGTH_UOM = {
    "m": "m",
    "ft": "ft",
    "ftUS": "survey_foot",
    "usft": "survey_foot",
    "km": "km",
    "cm": "cm",
    "mm": "mm",
    "in": "in",
}
_WITSML_ANGLE_UOM = {"dega": "deg", "deg": "deg", "rad": "rad"}


def _local(tag: str) -> str:
    return tag.rsplit("}", 1)[-1]


def _child(element, name: str):
    for sub in element:
        if _local(sub.tag) == name:
            return sub
    return None


def _check_station_parents(root, name: str) -> None:
    """Every ``<trajectoryStation>`` is a child of a ``<trajectory>``."""
    parents = {child: parent for parent in root.iter() for child in parent}
    for count, station in enumerate(
        (el for el in root.iter() if _local(el.tag) == "trajectoryStation"), start=1
    ):
        parent = parents.get(station)
        if parent is None or _local(parent.tag) != "trajectory":
            where = (
                f"is inside <{excerpt(_local(parent.tag), 40)}>"
                if parent is not None
                else "is the document's root"
            )
            raise InputError(
                f"<trajectoryStation> number {count} of the file {where}, not inside a "
                "<trajectory>: stations must be children of a <trajectory>",
                file=name,
            )


def witsml_table(data: bytes, name: str, depth_unit: str | None) -> SurveyTable:
    """The stations of the first ``<trajectory>`` of a WITSML 1.4.1 document.

    Parameters
    ----------
    data : bytes
        The file's contents (the XML declares its own encoding).
    name : str
        How errors name the file.
    depth_unit : str, optional
        Unit of lengths without a ``uom`` attribute; a ``uom`` that contradicts it is an error.

    Returns
    -------
    SurveyTable

    Raises
    ------
    InputError
        A DTD or entity declaration (in any encoding), XML that is not well-formed, no
        trajectory or no stations, a station outside a ``<trajectory>``, a missing or
        non-numeric value, an unknown or contradicting uom.
    """
    if data.startswith((codecs.BOM_UTF32_LE, codecs.BOM_UTF32_BE)):
        raise InputError("UTF-32 XML cannot be read; save it as UTF-8 or UTF-16", file=name)
    try:
        root = DefusedET.fromstring(data, forbid_dtd=True, forbid_entities=True)
    except (DTDForbidden, EntitiesForbidden, ExternalReferenceForbidden):
        raise InputError(
            "XML with a DTD or entity declarations is not accepted "
            "(a WITSML trajectory needs neither)",
            file=name,
        ) from None
    except ET.ParseError as exc:
        line = exc.position[0] if exc.position else None
        raise InputError(
            f"not well-formed XML ({excerpt(exc)})",
            file=name,
            where=f"line {line}" if line else None,
        ) from None
    trajectories = [el for el in root.iter() if _local(el.tag) == "trajectory"]
    if not trajectories:
        raise InputError("no <trajectory> element: not a WITSML 1.4.1 trajectory", file=name)
    _check_station_parents(root, name)
    stations = [el for el in trajectories[0] if _local(el.tag) == "trajectoryStation"]
    if not stations:
        raise InputError("the trajectory has no <trajectoryStation> elements", file=name)

    def length_factor(uom, where):
        if uom is None:
            if depth_unit is None:
                raise InputError(
                    "length without a uom attribute (and no depth unit given)",
                    file=name,
                    where=where,
                )
            return _length_factor(depth_unit, file=name, where=where)
        unit = _WITSML_LENGTH_UOM.get(uom)
        if unit is None:
            raise InputError(
                f"length uom '{excerpt(uom, 40)}' is not one of {', '.join(_WITSML_LENGTH_UOM)}",
                file=name,
                where=where,
            )
        factor = _length_factor(unit, file=name, where=where)
        if depth_unit is not None and not math.isclose(
            factor, _length_factor(depth_unit, file=name, where="depth unit"), rel_tol=1e-12
        ):
            raise InputError(
                f"the file says uom '{excerpt(uom, 40)}' but the depth unit '{depth_unit}' "
                f"was given; drop the depth-unit option",
                file=name,
                where=where,
            )
        return factor

    def angle_factor(uom, where):
        unit = _WITSML_ANGLE_UOM.get(uom) if uom is not None else None
        if unit is None:
            raise InputError(
                f"angle uom {format_value(uom, 40)} is not one of {', '.join(_WITSML_ANGLE_UOM)}",
                file=name,
                where=where,
            )
        return convert(1.0, unit, "deg")

    def dls_factor(uom, where):
        if uom is None:
            raise InputError("dls without a uom attribute", file=name, where=where)
        unit = uom.replace("dega", "deg")
        return _dls_factor(unit, file=name, where=where)

    fields = {
        "md": ("md", length_factor),
        "inc": ("incl", angle_factor),
        "azi": ("azi", angle_factor),
        "tvd": ("tvd", length_factor),
        "north": ("dispNs", length_factor),
        "east": ("dispEw", length_factor),
        "dls": ("dls", dls_factor),
    }
    values: dict[str, list[float]] = {key: [] for key in fields}
    present = dict.fromkeys(fields, False)
    labels = []
    first_md = _child(stations[0], "md")
    md_uom = first_md.get("uom") if first_md is not None else None
    for i, station in enumerate(stations):
        uid = station.get("uid")
        label = f"trajectoryStation[{i}]" + (f" (uid {excerpt(uid, 40)})" if uid else "")
        for key, (tag, factor_of) in fields.items():
            element = _child(station, tag)
            where = f"{label}.{tag}"
            if element is None or _is_empty(element.text):
                if key in _REQUIRED:
                    raise InputError(
                        f"<{tag}> is missing; every station needs md, incl and azi",
                        file=name,
                        where=label,
                    )
                values[key].append(math.nan)
                continue
            x = _number(element.text, decimal_comma=False)
            if x is None:
                raise InputError(
                    f"'{excerpt(element.text.strip(), 40)}' is not a number",
                    file=name,
                    where=where,
                )
            present[key] = True
            values[key].append(x * factor_of(element.get("uom"), where))
        labels.append(label)

    def col(key):
        return np.array(values[key], dtype=float) if present[key] or key in _REQUIRED else None

    return SurveyTable(
        path=name,
        md_m=col("md"),
        inc_deg=col("inc"),
        azi_deg=col("azi"),
        tvd_m=col("tvd"),
        north_m=col("north"),
        east_m=col("east"),
        dls_deg_per_30m=col("dls"),
        labels=tuple(labels),
        headers=(),
        depth_unit=_WITSML_LENGTH_UOM.get(md_uom, depth_unit or "m"),
    )
