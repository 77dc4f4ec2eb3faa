"""Architecture guards: no import cycles in src/drillwave, imports follow the layer table, and
the documentation's repository paths exist.

Sources of truth: the package's own source text (parsed with ``ast``, never imported) and the
repository tree. Every ``import drillwave...`` / ``from drillwave... import ...`` counts, at
module level and inside functions (lazy imports) alike.
"""

from __future__ import annotations

import ast
import hashlib
import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SRC = ROOT / "src"
PACKAGE = "drillwave"


# ------------------------------------------------------------------------------------------
# The import graph
# ------------------------------------------------------------------------------------------


def _module_files() -> dict[str, Path]:
    """Dotted module name -> file; a package's ``__init__`` is the package itself."""
    modules = {}
    for path in sorted((SRC / PACKAGE).rglob("*.py")):
        if "__pycache__" in path.parts:
            continue
        parts = list(path.relative_to(SRC).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        modules[".".join(parts)] = path
    return modules


MODULES = _module_files()


class Edge:
    """One import of a drillwave module by another."""

    def __init__(self, source, target, line, function=None, type_only=False):
        self.source, self.target, self.line = source, target, line
        self.function = function  # innermost enclosing function (None: module level)
        self.type_only = type_only  # under ``if TYPE_CHECKING:``

    @property
    def lazy(self) -> bool:
        return self.function is not None

    def key(self) -> tuple:
        return (self.source, self.target, self.line)

    def where(self) -> str:
        path = MODULES[self.source].relative_to(ROOT)
        kind = f"lazy, in {self.function}()" if self.lazy else "module-level"
        return f"{path}:{self.line}: {self.source} -> {self.target} ({kind})"


def _resolve(name: str) -> str | None:
    """The longest prefix of ``name`` that is a drillwave module (None outside drillwave)."""
    parts = name.split(".")
    while parts:
        candidate = ".".join(parts)
        if candidate in MODULES:
            return candidate
        parts.pop()
    return None


def _is_type_checking(test: ast.expr) -> bool:
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def _imports(module: str) -> list[Edge]:
    path = MODULES[module]
    try:
        tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    except SyntaxError as err:
        PARSE_ERRORS.append(f"{path.relative_to(ROOT)}:{err.lineno}: {err.msg}")
        return []
    is_package = path.name == "__init__.py"
    package = module if is_package else module.rpartition(".")[0]
    edges: list[Edge] = []

    def add(target: str | None, node: ast.stmt, function: str | None, type_only: bool) -> None:
        if target is not None and target != module:
            edges.append(Edge(module, target, node.lineno, function, type_only))

    def visit(node: ast.AST, function: str | None, type_only: bool) -> None:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            function = node.name
        for child in ast.iter_child_nodes(node):
            if isinstance(child, ast.If) and _is_type_checking(child.test):
                for stmt in child.body:
                    visit_stmt(stmt, function, True)
                for stmt in child.orelse:
                    visit_stmt(stmt, function, type_only)
                continue
            visit_stmt(child, function, type_only)

    def visit_stmt(node: ast.AST, function: str | None, type_only: bool) -> None:
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name == PACKAGE or alias.name.startswith(PACKAGE + "."):
                    add(_resolve(alias.name), node, function, type_only)
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # relative: from .x import y
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                origin = ".".join(base + ([node.module] if node.module else []))
            else:
                origin = node.module or ""
            if origin == PACKAGE or origin.startswith(PACKAGE + "."):
                for alias in node.names:
                    full = f"{origin}.{alias.name}"
                    add(full if full in MODULES else _resolve(origin), node, function, type_only)
        visit(node, function, type_only)

    visit(tree, None, False)
    unique = {edge.key(): edge for edge in edges}
    return list(unique.values())


PARSE_ERRORS: list[str] = []
EDGES = [edge for module in MODULES for edge in _imports(module)]


def _graph(edges) -> dict[str, set[str]]:
    graph: dict[str, set[str]] = {module: set() for module in MODULES}
    for edge in edges:
        graph[edge.source].add(edge.target)
    return graph


def strongly_connected_components(graph: dict[str, set[str]]) -> list[list[str]]:
    """Tarjan's algorithm (iterative), components in sorted order of their members."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    on_stack: set[str] = set()
    stack: list[str] = []
    components: list[list[str]] = []
    counter = 0
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            node, successors = work[-1]
            advanced = False
            for nxt in successors:
                if nxt not in index:
                    index[nxt] = low[nxt] = counter
                    counter += 1
                    stack.append(nxt)
                    on_stack.add(nxt)
                    work.append((nxt, iter(sorted(graph[nxt]))))
                    advanced = True
                    break
                if nxt in on_stack:
                    low[node] = min(low[node], index[nxt])
            if advanced:
                continue
            work.pop()
            if work:
                parent = work[-1][0]
                low[parent] = min(low[parent], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                components.append(sorted(component))
    return sorted(components)


def _shortest_cycle(graph: dict[str, set[str]], component: list[str]) -> list[str]:
    """A shortest cycle through the first member of a strongly connected component."""
    start, members = component[0], set(component)
    previous: dict[str, str] = {}
    frontier = [start]
    while frontier:
        following = []
        for node in frontier:
            for nxt in sorted(graph[node] & members):
                if nxt == start:
                    path = [node]
                    while path[-1] != start:
                        path.append(previous[path[-1]])
                    return [*reversed(path), start]
                if nxt not in previous:
                    previous[nxt] = node
                    following.append(nxt)
        frontier = following
    raise AssertionError(f"{component} is not a cycle")


def import_cycles() -> list[str]:
    """Each import cycle as ``a -> b -> a`` (imports under ``if TYPE_CHECKING`` are left out:
    they never run)."""
    graph = _graph(edge for edge in EDGES if not edge.type_only)
    cycles = []
    for component in strongly_connected_components(graph):
        if len(component) > 1:
            cycle = _shortest_cycle(graph, component)
            members = "" if len(component) == len(cycle) - 1 else f" (component: {component})"
            cycles.append(" -> ".join(cycle) + members)
    return cycles


def test_tarjan_finds_cycles_and_only_cycles():
    # Hand-made graph: a <-> b, c -> d -> e -> c, f alone, g -> f.
    graph = {"a": {"b"}, "b": {"a"}, "c": {"d"}, "d": {"e"}, "e": {"c"}, "f": set(), "g": {"f"}}
    components = strongly_connected_components(graph)
    assert [c for c in components if len(c) > 1] == [["a", "b"], ["c", "d", "e"]]
    assert _shortest_cycle(graph, ["c", "d", "e"]) == ["c", "d", "e", "c"]


def test_every_module_parses():
    assert not PARSE_ERRORS, "modules the import graph could not read:\n" + "\n".join(PARSE_ERRORS)


def test_import_graph_sees_lazy_imports():
    # The parser itself: function-level imports are edges, marked lazy.
    assert MODULES and any(edge.lazy for edge in EDGES) and any(not e.lazy for e in EDGES)


def test_no_import_cycles():
    cycles = import_cycles()
    assert not cycles, "import cycles in src/drillwave:\n" + "\n".join(cycles)


# ------------------------------------------------------------------------------------------
# Layers
# ------------------------------------------------------------------------------------------

# Bottom to top. A module may import from its own layer or a lower one. "drillwave" is the
# package __init__ (the public API): above every layer it re-exports (analyses, report), below
# the command line, whose verb table is made of the API's functions.
LAYERS: list[tuple[str, ...]] = [
    ("errors", "units", "results", "limits"),  # base
    ("well", "io"),  # know nothing of a case
    ("case",),  # checks a plan or stations through well/ at load
    ("string",),
    ("mechanics",),
    ("attachments", "model"),
    ("frequency", "time", "control", "imaging"),  # imaging: signals, and solvers for synthetic data
    ("analysis",),
    ("plot",),  # a leaf view: may import anything below it
    ("reporting",),
    (PACKAGE,),
    ("cli",),
    ("__main__",),
]
RANK = {name: rank for rank, names in enumerate(LAYERS) for name in names}

# Exceptions to the table, each with its reason.
#
# 1. Result classes' ``plot()`` methods import ``drillwave.plot.*`` lazily, inside the method:
#    plot is a leaf view that nothing below it needs at import time, and the lazy import keeps
#    matplotlib out of every computation that does not draw. Allowed from any layer, only
#    inside a function named ``plot`` or ``plot_*`` (today: the plot() methods of the results
#    of well.survey, mechanics.torque_drag and .damping, frequency.solve and the analyses).
# 2. ``mechanics`` works on arrays (a Grid and plain numbers), not on the case: it must not
#    import ``drillwave.case`` although the table would allow it.
FORBIDDEN: dict[str, tuple[str, str]] = {
    "mechanics": ("case", "mechanics works on arrays (a Grid and numbers), not on the case"),
}


def _layer_of(module: str) -> str:
    """The layer name of a module: its first subpackage (``drillwave`` for the package)."""
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else PACKAGE


def _is_plot_method(edge: Edge) -> bool:
    return edge.lazy and (edge.function == "plot" or edge.function.startswith("plot_"))


def layer_violations() -> list[str]:
    problems = []
    for edge in EDGES:
        source, target = _layer_of(edge.source), _layer_of(edge.target)
        for name in (source, target):
            if name not in RANK:
                problems.append(f"{edge.where()}: '{name}' is not in the layer table")
        if source not in RANK or target not in RANK:
            continue
        if source in FORBIDDEN and FORBIDDEN[source][0] == target:
            problems.append(f"{edge.where()}: {FORBIDDEN[source][1]}")
            continue
        if RANK[target] <= RANK[source]:
            continue
        if target == "plot" and _is_plot_method(edge):
            continue  # exception 1: a plot() method importing its view lazily
        problems.append(
            f"{edge.where()}: layer '{source}' may not import the higher layer '{target}'"
        )
    return sorted(set(problems))


def test_every_subpackage_is_in_the_layer_table():
    unknown = sorted({_layer_of(m) for m in MODULES} - set(RANK))
    assert not unknown, f"add to LAYERS in tests/test_architecture.py: {unknown}"


def test_imports_follow_the_layers():
    problems = layer_violations()
    assert not problems, "imports against the layer table:\n" + "\n".join(problems)


def test_layer_rule_catches_a_violation():
    # The rule on made-up edges: upward, forbidden (lazy too), plot() method, plot elsewhere,
    # downward.
    saved = list(EDGES)
    try:
        EDGES[:] = [
            Edge("drillwave.units", "drillwave.case", 1),
            Edge("drillwave.mechanics.buckling", "drillwave.case", 2, "helper"),
            Edge("drillwave.results", "drillwave.plot", 3, "plot"),
            Edge("drillwave.results", "drillwave.plot", 4, "summary"),
            Edge("drillwave.cli", "drillwave.units", 5),
        ]
        found = layer_violations()
    finally:
        EDGES[:] = saved
    assert len(found) == 3
    assert any(":1: " in p and "higher layer 'case'" in p for p in found)
    assert any(":2: " in p and "works on arrays" in p for p in found)
    assert any(":4: " in p and "higher layer 'plot'" in p for p in found)


# ------------------------------------------------------------------------------------------
# Documentation paths
# ------------------------------------------------------------------------------------------

DOCS = sorted((ROOT / "docs").rglob("*.md")) + [ROOT / "README.md"]
REPO_PATH = re.compile(r"(?<![\w/.~-])(?:docs|src|tests|benchmarks)/[\w./*+-]*[\w*]")
LINK = re.compile(r"!?\[[^\]]*\]\(\s*<?([^)\s>]+)>?(?:\s+\"[^\"]*\")?\s*\)")
CODE_SPAN = re.compile(r"(`+)(.+?)\1", re.S)


def _exists(path: Path) -> bool:
    text = str(path)
    if any(ch in text for ch in "*?["):
        return any(ROOT.glob(str(path.relative_to(ROOT))))
    return path.exists()


def broken_doc_paths() -> list[str]:
    problems = []
    for doc in DOCS:
        text = doc.read_text(encoding="utf-8")
        where = doc.relative_to(ROOT)
        for match in LINK.finditer(text):
            target = match.group(1)
            if re.match(r"^[a-z][a-z0-9+.-]*:", target, re.I) or target.startswith("#"):
                continue  # URL, mailto:, in-page anchor
            target = target.split("#", 1)[0]
            if target and not _exists((doc.parent / target).resolve()):
                line = text.count("\n", 0, match.start()) + 1
                problems.append(f"{where}:{line}: link to missing {target}")
        for span in CODE_SPAN.finditer(text):
            for found in REPO_PATH.finditer(span.group(2)):
                path = found.group(0).split("::", 1)[0].rstrip(".")
                if not _exists(ROOT / path):
                    line = text.count("\n", 0, span.start()) + 1
                    problems.append(f"{where}:{line}: `{path}` does not exist")
    return problems


def test_documentation_paths_exist():
    problems = broken_doc_paths()
    assert not problems, "paths in the documentation that do not exist:\n" + "\n".join(problems)


# Two planning documents that lived outside the repository's deliverables: nothing in the
# repository may refer to them. Named by the SHA-256 of their lower-case file names.
_PLANNING_DOCUMENTS = {
    "be587c6fc5d417e1f9d10be50292738384b9df23b4699c8852c990612d3374a6",
    "82f30b68d4f9e6f7aa64b583d759e437b7a170b6c59cd2545866432068db4aff",
}
TEXT_SUFFIXES = {".py", ".md", ".txt", ".yaml", ".yml", ".toml", ".cfg", ".csv", ".json", ".xml"}
MD_NAME = re.compile(r"[\w.-]+\.md\b", re.I)


def _scanned_files() -> list[Path]:
    files = [ROOT / "README.md"]
    for folder in ("src", "tests", "docs", "benchmarks"):
        for path in sorted((ROOT / folder).rglob("*")):
            if path.is_file() and path.suffix.lower() in TEXT_SUFFIXES:
                if "__pycache__" not in path.parts and ".egg-info" not in str(path):
                    files.append(path)
    return files


def planning_document_mentions() -> list[str]:
    problems = []
    for path in _scanned_files():
        try:
            text = path.read_text(encoding="utf-8")
        except UnicodeDecodeError:
            continue
        for number, line in enumerate(text.splitlines(), 1):
            for name in MD_NAME.findall(line):
                digest = hashlib.sha256(name.rsplit("/", 1)[-1].lower().encode()).hexdigest()
                if digest in _PLANNING_DOCUMENTS:
                    problems.append(f"{path.relative_to(ROOT)}:{number}: mentions {name}")
    return problems


def test_no_mentions_of_the_planning_documents():
    problems = planning_document_mentions()
    assert not problems, "\n".join(problems)


@pytest.mark.parametrize("name", ["README.md", "docs/validation.md"])
def test_doc_scanners_read_the_files(name):
    # The scanners see real files: each of these exists and is among those checked.
    assert (ROOT / name) in DOCS and (ROOT / name) in _scanned_files()
