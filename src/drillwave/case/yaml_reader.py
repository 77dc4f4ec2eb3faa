"""The YAML reader of case files: unique keys, and the raw text behind every plain number so that
``weight: 19.5 #/ft`` (YAML reads ``#`` as a comment) is refused with a hint."""

from __future__ import annotations

import re
from typing import Any

import yaml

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
    written = f"{number.text} {number.comment}"
    return (
        f"'{written}': `#` starts a YAML comment, so this was read as the bare number "
        f"{number.text} and '{number.comment}' was lost; write '{number.text} "
        f'lb{number.comment[1:]}\' (or quote it: "{written}")'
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
            return (
                f" (line {number + 1}: `#` starts a YAML comment, so '{value} {comment}' lost "
                f"its unit and the rest of the line; write '{value} lb{comment[1:]}')"
            )
    return ""


class _UniqueKeyLoader(yaml.SafeLoader):
    """PyYAML's safe loader, refusing a key given twice in one mapping (YAML says keys are
    unique; PyYAML would silently keep the last), and marking a plain number that a ``#/...``
    comment follows on its line (:class:`_CommentedNumber`)."""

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
        return self._commented(node, super().construct_yaml_int(node))

    def construct_yaml_float(self, node):
        return self._commented(node, super().construct_yaml_float(node))

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            if key in seen:
                raise yaml.constructor.ConstructorError(
                    None, None, f"key '{key}' is given twice", key_node.start_mark
                )
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


_UniqueKeyLoader.add_constructor("tag:yaml.org,2002:int", _UniqueKeyLoader.construct_yaml_int)
_UniqueKeyLoader.add_constructor("tag:yaml.org,2002:float", _UniqueKeyLoader.construct_yaml_float)
