"""Every public function and method of drillwave documents every one of its arguments.

Source: python-control's practice ("every argument is documented", its
``doc/test_docstrings.py``) and the package's numpydoc convention. The check is structural, so
there is no tolerance: every public callable must have a docstring, and every parameter name of
its signature (except ``self``/``cls``) must appear in it as a word, preferably as a numpydoc
``name : type`` line in its ``Parameters`` section. Every public frozen dataclass must have a
class docstring.

What is checked, per module found by :func:`pkgutil.walk_packages` over the package:

- public functions (no leading ``_``) defined in that module (not re-exported imports),
  numba-compiled kernels included (checked through their ``py_func``);
- public classes defined there: their public methods, staticmethods, classmethods and
  ``@property`` getters (dunder methods and the ``__init__`` a dataclass generates are skipped,
  the class docstring's ``Attributes`` documents the fields).
"""

from __future__ import annotations

import dataclasses
import importlib
import inspect
import pkgutil
import re

import drillwave


def _modules():
    """Every module of the drillwave package, the package itself included."""
    yield drillwave
    for info in pkgutil.walk_packages(drillwave.__path__, prefix="drillwave."):
        yield importlib.import_module(info.name)


def _callables(module):
    """(qualified name, function) for the public functions and methods defined in ``module``."""
    for name, obj in sorted(vars(module).items()):
        if name.startswith("_") or getattr(obj, "__module__", None) != module.__name__:
            continue
        if inspect.isfunction(obj):
            yield f"{module.__name__}.{name}", obj
        elif inspect.isfunction(getattr(obj, "py_func", None)):
            yield f"{module.__name__}.{name}", obj.py_func  # a numba-compiled kernel
        elif inspect.isclass(obj):
            for attr, member in vars(obj).items():
                if attr.startswith("_"):
                    continue  # private and dunder methods, dataclass-generated __init__
                if isinstance(member, (staticmethod, classmethod)):
                    func = member.__func__
                elif isinstance(member, property):
                    func = member.fget
                elif inspect.isfunction(member):
                    func = member
                else:
                    continue
                if func is not None:
                    yield f"{module.__name__}.{name}.{attr}", func


def _classes(module):
    for name, obj in sorted(vars(module).items()):
        if not name.startswith("_") and inspect.isclass(obj) and obj.__module__ == module.__name__:
            yield f"{module.__name__}.{name}", obj


def _mentions(doc: str, name: str) -> bool:
    """Whether ``name`` occurs in ``doc`` as a whole word (``*args``/``**kw`` spellings too)."""
    return re.search(rf"(?<![\w.]){re.escape(name)}(?!\w)", doc) is not None


def _failures() -> tuple[list[str], int]:
    failures = []
    missing_count = 0
    for module in _modules():
        for qualname, func in _callables(module):
            params = [p for p in inspect.signature(func).parameters if p not in ("self", "cls")]
            doc = inspect.getdoc(func)
            if not doc:
                failures.append(f"{qualname}: no docstring (parameters {params})")
                missing_count += len(params)
                continue
            missing = [p for p in params if not _mentions(doc, p)]
            if missing:
                failures.append(f"{qualname}: undocumented parameters {missing}")
                missing_count += len(missing)
        for qualname, cls in _classes(module):
            params = getattr(cls, "__dataclass_params__", None)
            if dataclasses.is_dataclass(cls) and params.frozen and not cls.__dict__.get("__doc__"):
                failures.append(f"{qualname}: frozen dataclass without a class docstring")
    return failures, missing_count


def test_the_walk_finds_the_package():
    # Guard against a vacuous pass: the walk must reach the subpackages and their callables.
    # Source: the package layout (README.md: well, string, mechanics, frequency, analysis).
    names = {m.__name__ for m in _modules()}
    for sub in (
        "well.survey",
        "string.grid",
        "mechanics.torque_drag",
        "frequency.solve",
        "results",
        "cli.command",
        "cli.table",
        "cli.parse",
        "analysis.check",
        "reporting",
    ):
        assert f"drillwave.{sub}" in names
    count = sum(1 for m in _modules() for _ in _callables(m))
    assert count > 100, count


def test_mentions_is_a_word_match():
    # The check itself must be able to fail: a prefix or a dotted attribute is not a mention.
    assert _mentions("frequency_hz : array_like\n    [Hz]", "frequency_hz")
    assert not _mentions("frequency_hz_max : float", "frequency_hz")
    assert not _mentions("uses self.grid", "grid")
    assert _mentions("**kwargs", "kwargs")


def test_every_argument_is_documented():
    failures, missing = _failures()
    assert not failures, (
        f"{len(failures)} public callables/classes with documentation gaps "
        f"({missing} undocumented parameters):\n" + "\n".join(failures)
    )
