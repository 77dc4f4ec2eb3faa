"""The YAML reader of case files: unique keys, and the raw text behind every plain number so that
``weight: 19.5 #/ft`` (YAML reads ``#`` as a comment) is refused with a hint.

The reader is hardened against input that would exhaust the machine or slip through with a
meaning the author did not intend (see ``docs/limits.md``):

* at most :data:`MAX_YAML_NODES` values once aliases are expanded, counted while the document
  is composed, so that an alias "bomb" (a 2 kB file of nested ``*alias`` lists standing for
  10⁹ values) is refused in milliseconds; an alias inside its own anchor (a recursive
  structure) is refused;
* at most :data:`MAX_YAML_DEPTH` levels of nesting (a clear error instead of Python's
  recursion limit);
* a plain number must be a float: more than 309 digits or beyond ±1.8e308 (``1.0e+400``) is
  refused, as is a non-zero number that underflows to 0;
* YAML 1.1's surprises are refused or read as YAML 1.2 reads them: ``010`` (an octal 8 in
  YAML 1.1) and ``1:30`` (a sexagesimal 90) are refused with a hint (quote it or drop the
  leading zero); ``yes``/``no``/``on``/``off`` are text, only ``true``/``false`` are booleans.
"""

from __future__ import annotations

import os
import re
import sys
from typing import Any

import yaml

from drillwave.errors import InputError, excerpt, format_value
from drillwave.io.files import read_text

MAX_CASE_BYTES = 1024 * 1024
"""Largest case file read [bytes] (1 MiB: a case is a few kB; YAML is read at about 0.1-1 MB/s,
so a larger file would take seconds before any rule is checked)."""
MAX_YAML_NODES = 250_000
"""Most values (scalars, lists, mappings) a case may hold with every alias expanded."""
MAX_YAML_DEPTH = 100
"""Deepest nesting of lists and mappings in a case file (a case needs about 6 levels)."""
MAX_NUMBER_DIGITS = 309
"""Most digits of a plain integer: more cannot be a float (the largest is about 1.8e308)."""

_UNIT_COMMENT = re.compile(r"[ \t]+(#/[^\s,\]}]*)")
"""A comment right after a number that reads as the pound sign of a unit: `` #/ft``."""
_NUMBER_THEN_UNIT_COMMENT = re.compile(
    r"(?:^|[\s:,\[{-])([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)[ \t]+(#/[^\s,\]}]*)"
)


class _CommentedNumber:
    """Mixin of a YAML number that a ``#/...`` comment follows on its line (the unit lost)."""

    comment: str = ""
    text: str = ""


class _CommentedFloat(_CommentedNumber, float):
    pass


class _CommentedInt(_CommentedNumber, int):
    pass


def _comment_message(number: _CommentedNumber) -> str:
    comment = excerpt(number.comment, 40)
    written = f"{number.text} {comment}"
    return (
        f"'{written}': `#` starts a YAML comment, so this was read as the bare number "
        f"{number.text} and '{comment}' was lost; write '{number.text} "
        f'lb{comment[1:]}\' (or quote it: "{written}")'
    )


def _numbers_before_comments(data: Any, where: str = ""):
    """(field path, number) for every number of the loaded data that the loader marked as
    followed by a ``#/...`` comment (:class:`_CommentedNumber`)."""
    if isinstance(data, _CommentedNumber):
        yield where, data
    elif isinstance(data, dict):
        for key, value in data.items():
            yield from _numbers_before_comments(value, f"{where}.{key}" if where else str(key))
    elif isinstance(data, list):
        for i, value in enumerate(data):
            yield from _numbers_before_comments(value, f"{where}[{i}]")


def _comment_hint(text: str, line: int | None) -> str:
    """For broken YAML: the last line up to the error's that has a number followed by a
    ``#/...`` comment, which hid the rest of that line."""
    lines = text.splitlines()
    last = len(lines) - 1 if line is None else min(line, len(lines) - 1)
    for number in range(last, -1, -1):
        if lines[number].lstrip().startswith("#"):
            continue  # a comment line: nothing of it is read
        match = _NUMBER_THEN_UNIT_COMMENT.search(lines[number])
        if match:
            value, comment = match.groups()
            value, comment = excerpt(value, 40), excerpt(comment, 40)
            return (
                f" (line {number + 1}: `#` starts a YAML comment, so '{value} {comment}' lost "
                f"its unit and the rest of the line; write '{value} lb{comment[1:]}')"
            )
    return ""


class _Refused(yaml.constructor.ConstructorError):
    """A YAML value that is well-formed but refused (a limit, an ambiguous number)."""

    def __init__(self, problem: str, mark):
        super().__init__(None, None, problem, mark)


_LEADING_ZERO = re.compile(r"^[-+]?0[0-9_]+$")
"""A plain integer with a leading zero (``010``: YAML 1.1 octal 8; ``09``: text)."""
_NONZERO_DIGIT = re.compile(r"[1-9]")


def _leading_zero_message(text: str) -> str:
    stripped = text.lstrip("+-").lstrip("0_") or "0"
    return (
        f"{format_value(text)} has a leading zero, which YAML 1.1 reads as an octal number "
        f"(010 is 8); quote it or drop the leading zero ({text[0] if text[0] in '+-' else ''}"
        f"{stripped})"
    )


def _sexagesimal_message(text: str) -> str:
    return (
        f"{format_value(text)} is a base-60 number in YAML 1.1 (1:30 is 90); quote it if it "
        "is text, or write the number"
    )


class _UniqueKeyLoader(yaml.SafeLoader):
    """PyYAML's safe loader, hardened for case files (see the module docstring).

    It refuses a key given twice in one mapping (YAML says keys are unique; PyYAML would
    silently keep the last), marks a plain number that a ``#/...`` comment follows on its line
    (:class:`_CommentedNumber`), bounds the expanded size and the depth of the document, and
    refuses numbers that YAML 1.1 reads with a surprising value.
    """

    def __init__(self, stream):
        super().__init__(stream)
        self._expanded: dict[int, int] = {}  # id(node) -> values it stands for, aliases expanded
        self._depth = 0

    # -- composing: size and depth bounds -------------------------------------------------

    def compose_document(self):
        try:
            return super().compose_document()
        finally:
            self._expanded = {}

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            target = self.anchors.get(event.anchor)
            if target is not None and id(target) not in self._expanded:
                raise _Refused(
                    f"the alias *{format_value(event.anchor)[1:-1]} is inside its own anchor "
                    "(a recursive structure); a case is a tree",
                    event.start_mark,
                )
            return super().compose_node(parent, index)
        event = self.peek_event()
        self._depth += 1
        try:
            if self._depth > MAX_YAML_DEPTH:
                raise _Refused(
                    f"nested more than {MAX_YAML_DEPTH} levels deep; a case needs a few levels",
                    event.start_mark,
                )
            node = super().compose_node(parent, index)
        finally:
            self._depth -= 1
        if isinstance(node, yaml.ScalarNode):
            size = 1
        elif isinstance(node, yaml.SequenceNode):
            size = 1 + sum(self._expanded.get(id(child), 1) for child in node.value)
        else:
            size = 1 + sum(
                self._expanded.get(id(key), 1) + self._expanded.get(id(value), 1)
                for key, value in node.value
            )
        if size > MAX_YAML_NODES:
            raise _Refused(
                f"this value stands for more than {MAX_YAML_NODES:,} values once its aliases "
                "are expanded; a case file is refused beyond that (an alias bomb?)",
                node.start_mark,
            )
        self._expanded[id(node)] = size
        return node

    # -- constructing: numbers YAML 1.1 reads with a surprising value ---------------------

    def _commented(self, node, value):
        mark = node.end_mark
        buffer = getattr(mark, "buffer", None)
        if node.style is not None or buffer is None or isinstance(value, bool):
            return value
        end = buffer.find("\n", mark.pointer)
        match = _UNIT_COMMENT.match(buffer[mark.pointer : end if end >= 0 else None])
        if match is None:
            return value
        marked = (_CommentedInt if isinstance(value, int) else _CommentedFloat)(value)
        marked.comment, marked.text = match.group(1), node.value
        return marked

    def construct_yaml_int(self, node):
        text = str(node.value)
        if ":" in text:
            raise _Refused(_sexagesimal_message(text), node.start_mark)
        if _LEADING_ZERO.match(text):
            raise _Refused(_leading_zero_message(text), node.start_mark)
        digits = text.replace("_", "").lstrip("+-")
        if len(digits) > MAX_NUMBER_DIGITS:
            raise _Refused(
                f"a whole number of {len(digits)} digits is too large: numbers must be below "
                "1.8e308 (at most 309 digits)",
                node.start_mark,
            )
        value = super().construct_yaml_int(node)
        try:
            float(value)
        except OverflowError:
            raise _Refused(
                f"{format_value(value)} is too large: numbers must be below 1.8e308",
                node.start_mark,
            ) from None
        return self._commented(node, value)

    def construct_yaml_float(self, node):
        text = str(node.value)
        if ":" in text:
            raise _Refused(_sexagesimal_message(text), node.start_mark)
        value = super().construct_yaml_float(node)
        lowered = text.lower()
        if value in (float("inf"), float("-inf")) and "inf" not in lowered:
            raise _Refused(
                f"{format_value(text)} is too large: numbers must be below 1.8e308 in magnitude",
                node.start_mark,
            )
        mantissa = lowered.split("e", 1)[0]
        if value == 0.0 and _NONZERO_DIGIT.search(mantissa):
            raise _Refused(
                f"{format_value(text)} is too small: it underflows to 0 (numbers must be 0 or "
                "above 2.2e-308 in magnitude)",
                node.start_mark,
            )
        return self._commented(node, value)

    def construct_yaml_bool(self, node):
        text = self.construct_scalar(node)
        if text.lower() in ("true", "false"):
            return text.lower() == "true"
        return text  # yes/no/on/off: text, as YAML 1.2 reads them

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value if isinstance(node, yaml.MappingNode) else ():
            if key_node.tag == "tag:yaml.org,2002:merge":
                continue  # "<<: *base": merged keys may be overridden (YAML's merge rule)
            key = self.construct_object(key_node, deep=deep)
            try:
                hash(key)
            except TypeError:
                raise _Refused(
                    "a list or mapping used as a key; keys are names", key_node.start_mark
                ) from None
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"key {format_value(key)} is given twice", key_node.start_mark
                )
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


_UniqueKeyLoader.add_constructor("tag:yaml.org,2002:int", _UniqueKeyLoader.construct_yaml_int)
_UniqueKeyLoader.add_constructor("tag:yaml.org,2002:float", _UniqueKeyLoader.construct_yaml_float)
_UniqueKeyLoader.add_constructor("tag:yaml.org,2002:bool", _UniqueKeyLoader.construct_yaml_bool)
# "09", "-0012": no YAML 1.1 integer (not octal), read as text; resolved as integers here so
# that every plain number with a leading zero gets the same refusal and hint as "010"
_UniqueKeyLoader.add_implicit_resolver("tag:yaml.org,2002:int", _LEADING_ZERO, list("-+0"))


def read_case_text(path: str | os.PathLike, *, source: str) -> str:
    """The text of a case file: a regular file of at most :data:`MAX_CASE_BYTES`, UTF-8 (or
    UTF-16/32 with a byte-order mark).

    Parameters
    ----------
    path : str or path-like
        The file.
    source : str
        How errors name the file.

    Returns
    -------
    str

    Raises
    ------
    InputError
        A missing file, a directory, device or FIFO, a file over the limit, bytes that are
        not text.
    """
    return read_text(path, what="case file", file=source, max_bytes=MAX_CASE_BYTES)


def load_yaml_text(text: str, *, source: str) -> Any:
    """The data of a case file's YAML text, read by the hardened loader (a
    :class:`yaml.SafeLoader` subclass, see the module docstring).

    Parameters
    ----------
    text : str
        The YAML text.
    source : str
        How errors name the file.

    Returns
    -------
    object
        The document (``None`` for an empty one).

    Raises
    ------
    InputError
        Broken YAML (with the line, and a hint when a ``#/...`` comment hid a unit), a key
        given twice, a document over the size or depth limits, a number out of float range or
        one YAML 1.1 reads surprisingly (``010``, ``1:30``); ``where`` is ``line N``.
    """
    try:
        return yaml.load(text, Loader=_UniqueKeyLoader)  # noqa: S506 - a SafeLoader subclass
    except _Refused as exc:
        mark = exc.problem_mark
        where = f"line {mark.line + 1}" if mark is not None else None
        raise InputError(exc.problem, file=source, where=where) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}" if mark is not None else None
        problem = getattr(exc, "problem", None) or str(exc).splitlines()[0]
        hint = _comment_hint(text, mark.line if mark is not None else None)
        raise InputError(f"broken YAML: {problem}{hint}", file=source, where=where) from None
    except RecursionError:  # pragma: no cover - the depth limit comes first
        raise InputError(
            f"nested too deeply (Python's limit {sys.getrecursionlimit()})", file=source
        ) from None
