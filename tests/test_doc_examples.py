"""Every ```python block of README.md and docs/user-guide.md runs as written.

Source: the documents themselves. Each file's blocks run in order in one fresh namespace (a
later block may use names an earlier one defined, as a reader following the page would), in an
empty temporary working directory (the examples write case files, surveys and figures there),
with matplotlib's non-interactive Agg backend. A block passes when it raises nothing; the
printed values are illustrations, not assertions (the analyses' numbers are tested elsewhere).
"""

from __future__ import annotations

import re
from pathlib import Path

import matplotlib
import pytest

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
DOCUMENTS = ("README.md", "docs/user-guide.md")
FENCE = re.compile(r"^```python[ \t]*\n(.*?)^```[ \t]*$", re.S | re.M)


def python_blocks(text: str) -> list[tuple[int, str]]:
    """The ```python blocks of a Markdown text as (line of the fence, code), in order.

    Parameters
    ----------
    text : str
        Markdown source.
    """
    return [(text.count("\n", 0, m.start()) + 1, m.group(1)) for m in FENCE.finditer(text)]


def test_python_blocks_are_found():
    # Guards against a vacuous pass: both documents carry examples, and the extraction sees
    # a block's code without its fences.
    sample = "text\n```python\nx = 1\n```\n```sh\nls\n```\n```python\ny = x\n```\n"
    assert python_blocks(sample) == [(2, "x = 1\n"), (8, "y = x\n")]
    for name in DOCUMENTS:
        assert python_blocks((ROOT / name).read_text(encoding="utf-8")), name


@pytest.mark.parametrize("name", DOCUMENTS)
def test_examples_run(name, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    namespace: dict = {"__name__": f"doc_examples_{Path(name).stem}"}
    failure = None
    try:
        for line, code in python_blocks((ROOT / name).read_text(encoding="utf-8")):
            compiled = compile(code, f"{name}, block at line {line}", "exec")
            try:
                exec(compiled, namespace)  # noqa: S102 - running the documentation is the test
            except Exception as exc:  # noqa: BLE001 - any exception fails the example
                failure = f"{name}: the python block at line {line} raises {exc!r}"
                break
    finally:
        plt.close("all")
    if failure:
        pytest.fail(failure, pytrace=False)
