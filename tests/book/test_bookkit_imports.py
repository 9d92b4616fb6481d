"""bookkit's modules import each other in one direction only, at module level.

The graph is read from the source with ``ast``, so an import inside a function counts as an
edge too; such an import of a bookkit module is not allowed at all, since it is the usual
way of hiding a cycle.
"""

from __future__ import annotations

import ast
import pathlib

import bookkit

PACKAGE = pathlib.Path(bookkit.__file__).resolve().parent


def _module_name(path: pathlib.Path) -> str:
    parts = ["bookkit", *path.relative_to(PACKAGE).with_suffix("").parts]
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


MODULES = {_module_name(p): p for p in sorted(PACKAGE.rglob("*.py"))}


def _targets(node: ast.AST) -> list[str]:
    """The bookkit modules an import statement loads (``from bookkit import x``: x if it is
    a module, else the package)."""
    if isinstance(node, ast.Import):
        names = [a.name for a in node.names]
    elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
        names = [f"{node.module}.{a.name}" if f"{node.module}.{a.name}" in MODULES
                 else node.module for a in node.names]
    else:
        names = []
    return [n for n in names if n.split(".")[0] == "bookkit"]


def _graph() -> dict[str, set[str]]:
    return {name: {t for node in ast.walk(ast.parse(path.read_text())) for t in _targets(node)}
            for name, path in MODULES.items()}


def test_bookkit_import_graph_is_acyclic():
    graph = _graph()
    done: set[str] = set()

    def visit(name: str, path: tuple[str, ...]) -> None:
        for dep in sorted(graph.get(name, ())):
            assert dep not in path, "import cycle: " + " -> ".join([*path, dep])
            if dep not in done:
                visit(dep, (*path, dep))
        done.add(name)

    for name in sorted(set(graph) - done):
        visit(name, (name,))
    assert graph["bookkit.sphinxext"] and graph["bookkit.student"]  # the graph sees edges


def test_bookkit_modules_are_imported_at_module_level():
    lazy = []
    for name, path in MODULES.items():
        tree = ast.parse(path.read_text())
        top = {id(node) for node in tree.body}
        lazy += [f"{name}: line {node.lineno}" for node in ast.walk(tree)
                 if _targets(node) and id(node) not in top]
    assert not lazy, lazy


def test_no_relative_imports():
    relative = [name for name, path in MODULES.items()
                for node in ast.walk(ast.parse(path.read_text()))
                if isinstance(node, ast.ImportFrom) and node.level]
    assert not relative, relative
