"""The benchmark modules import and declare their jobs (no timing here: the machine is shared).

A refactor that breaks ``python -m benchmarks`` fails this test instead of going unnoticed.
"""

import importlib
import pkgutil
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
MODULES = sorted(
    m.name for m in pkgutil.iter_modules([str(ROOT / "benchmarks")]) if m.name.startswith("bench_")
)


def test_there_are_benchmarks():
    assert {
        "bench_survey",
        "bench_torque_drag",
        "bench_frequency",
        "bench_bounce",
        "bench_aot",
    } <= set(MODULES)


@pytest.mark.parametrize("name", MODULES)
def test_benchmark_module_imports_and_declares_benchmarks(name, monkeypatch):
    monkeypatch.syspath_prepend(str(ROOT))
    module = importlib.import_module(f"benchmarks.{name}")
    assert callable(module.benchmarks)
