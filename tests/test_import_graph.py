"""No module of ``src/gutree`` imports another in a circle.

Every import counts: at the top of a module, inside a function, and under
``TYPE_CHECKING`` (a circle there is a circle of meaning, the kind a lazy import hides).
``from package import name`` counts as an import of ``package.name`` when that is a
module, else of ``package``; a package's ``__init__`` is not counted as imported by its
submodules (Python runs it first, but it is not what the module depends on).
"""

from __future__ import annotations

import ast
from pathlib import Path

SRC = Path(__file__).resolve().parents[1] / "src"


def _modules() -> dict[str, Path]:
    out = {}
    for path in sorted((SRC / "gutree").rglob("*.py")):
        parts = list(path.relative_to(SRC).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        out[".".join(parts)] = path
    return out


def _owner(name: str, modules: dict[str, Path]) -> str | None:
    while name and name not in modules:
        name = name.rpartition(".")[0]
    return name or None


def import_graph() -> dict[str, set[str]]:
    """Module -> the gutree modules it imports (module docstring)."""
    modules = _modules()
    graph: dict[str, set[str]] = {}
    for name, path in modules.items():
        package = name if path.name == "__init__.py" else name.rpartition(".")[0]
        targets: set[str] = set()
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            if isinstance(node, ast.Import):
                wanted = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom):
                base = node.module or ""
                if node.level:
                    up = package
                    for _ in range(node.level - 1):
                        up = up.rpartition(".")[0]
                    base = f"{up}.{base}" if base else up
                wanted = [f"{base}.{a.name}" if f"{base}.{a.name}" in modules else base
                          for a in node.names]  # fmt: skip
            else:
                continue
            targets |= {t for t in map(lambda w: _owner(w, modules), wanted) if t}
        graph[name] = targets - {name}
    return graph


def circles(graph: dict[str, set[str]]) -> list[list[str]]:
    """The strongly connected components of more than one module (Tarjan)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found: list[list[str]] = []

    def visit(v: str) -> None:
        index[v] = low[v] = len(index)
        stack.append(v)
        on_stack.add(v)
        for w in sorted(graph[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on_stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                on_stack.discard(w)
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for v in sorted(graph):
        if v not in index:
            visit(v)
    return found


def test_no_module_imports_another_in_a_circle() -> None:
    assert circles(import_graph()) == []


def test_the_graph_sees_imports_inside_functions_and_under_type_checking() -> None:
    graph = {"a": {"b"}, "b": {"a"}, "c": set()}
    assert circles(graph) == [["a", "b"]]
    imports = import_graph()
    assert "gutree.domain.explore.layout" in imports["gutree.domain.explore.config"]
    # an import inside a function counts (experiments/calibrate.py runs the CLI lazily)
    assert "gutree.cli.main" in imports["gutree.experiments.calibrate"]
    # and one under TYPE_CHECKING (the contract names the config only for its types)
    assert "gutree.domain.explore.config" in imports["gutree.domain.explore.contract"]
