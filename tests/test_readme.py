"""The README's example case is a valid case, and its quick start has exactly two commands."""

import re
from pathlib import Path

import yaml

from drillwave.case import case_from_mapping

README = Path(__file__).resolve().parents[1] / "README.md"


def blocks(language: str) -> list[str]:
    return re.findall(rf"```{language}\n(.*?)```", README.read_text(encoding="utf-8"), re.S)


def test_example_case_validates():
    (example,) = [b for b in blocks("yaml") if "string:" in b]
    case = case_from_mapping(yaml.safe_load(example), source="README.md")
    assert case.units == "oilfield"
    assert [c.kind for c in case.string][-1] == "bit"
    assert case.friction is not None and case.fluid.density > 0


def test_quick_start_is_two_commands():
    text = README.read_text(encoding="utf-8")
    section = text.split("## Quick start", 1)[1]
    (first,) = re.findall(r"```sh\n(.*?)```", section, re.S)[:1]
    commands = [line for line in first.splitlines() if line.strip()]
    assert len(commands) == 2
    assert "drillwave demo" in commands[0] and "pip install ." in commands[0]
    assert "pytest" in commands[1] and ".[test]" in commands[1]
