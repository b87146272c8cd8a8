"""The layering of wmrlab's top-level packages, read from every module's imports (including those inside
functions): no two packages import each other, directly or round a longer cycle, and the core imports nothing
but the standard library, numpy, scipy, numba, `wmrlab.errors` and itself (and, in the modules of
`wmrlab.core.engines` only, the optional physics engine each runs)."""

from __future__ import annotations

import ast
import sys
from collections import defaultdict
from pathlib import Path

import wmrlab

PACKAGE = Path(wmrlab.__file__).resolve().parent
CORE_ALLOWED = {"numpy", "scipy", "numba", "wmrlab.errors", "wmrlab.core"}
# optional engines, each imported only by its own module of wmrlab.core.engines (an extra: wmrlab[mujoco]);
# CasADi only by the NMPC's modules (wmrlab.core.nmpc)
CORE_ENGINES = {"mujoco": "wmrlab.core.engines.", "casadi": "wmrlab.core.nmpc."}


def _module_name(path: Path) -> tuple[str, bool]:
    """The dotted name of a source file and whether it is a package's `__init__`."""
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    if parts[-1] == "__init__":
        return ".".join(parts[:-1]), True
    return ".".join(parts), False


def imports(source: str, name: str, is_package: bool = False) -> list[tuple[int, str]]:
    """(line, imported module or `module.name`) for every import statement anywhere in module `name`'s
    source, function bodies included; relative imports resolved against `name`."""
    here = name.split(".") if is_package else name.split(".")[:-1]
    out = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, ast.Import):
            out += [(node.lineno, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = here[:len(here) - node.level + 1]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ""
            out.append((node.lineno, module))
            out += [(node.lineno, f"{module}.{alias.name}") for alias in node.names]
    return out


def _top_level(dotted: str) -> str | None:
    """The top-level package (or module) of wmrlab that `dotted` lies in, None outside wmrlab."""
    parts = dotted.split(".")
    if parts[0] != "wmrlab" or len(parts) < 2:
        return None
    if (PACKAGE / parts[1]).is_dir() or (PACKAGE / f"{parts[1]}.py").is_file():
        return parts[1]
    return None  # a name imported from wmrlab/__init__.py itself


def package_edges() -> dict[tuple[str, str], list[str]]:
    """(importer, imported) between different top-level packages -> the import statements that make it."""
    edges: dict[tuple[str, str], list[str]] = defaultdict(list)
    for path in sorted(PACKAGE.rglob("*.py")):
        name, is_package = _module_name(path)
        source = _top_level(name)
        if source is None:
            continue
        for line, imported in imports(path.read_text(encoding="utf-8"), name, is_package):
            target = _top_level(imported)
            if target is not None and target != source:
                edges[(source, target)].append(f"{name}:{line} imports {imported}")
    return edges


def _cycles(edges) -> list[list[str]]:
    """The strongly connected components of more than one package (Tarjan)."""
    graph: dict[str, set[str]] = defaultdict(set)
    for a, b in edges:
        graph[a].add(b)
        graph[b]
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    found = []

    def visit(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for nxt in sorted(graph[node]):
            if nxt not in index:
                visit(nxt)
                low[node] = min(low[node], low[nxt])
            elif nxt in on_stack:
                low[node] = min(low[node], index[nxt])
        if low[node] == index[node]:
            component = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                component.append(member)
                if member == node:
                    break
            if len(component) > 1:
                found.append(sorted(component))

    for node in sorted(graph):
        if node not in index:
            visit(node)
    return found


def test_no_import_cycle_between_top_level_packages():
    edges = package_edges()
    problems = []
    for component in _cycles(edges):
        inside = sorted((a, b) for a, b in edges if a in component and b in component)
        problems.append(f"cycle between {', '.join(component)}:")
        problems += [f"  {a} -> {b}: {statement}" for a, b in inside for statement in edges[(a, b)][:3]]
    assert not problems, "\n".join(problems)


def test_the_core_imports_only_the_standard_library_numpy_scipy_numba_and_errors():
    offending = []
    for path in sorted((PACKAGE / "core").rglob("*.py")):
        name, is_package = _module_name(path)
        for line, imported in imports(path.read_text(encoding="utf-8"), name, is_package):
            root = imported.split(".")[0]
            allowed = root in sys.stdlib_module_names or root in CORE_ALLOWED or root == "__future__" or any(
                imported == a or imported.startswith(a + ".") for a in CORE_ALLOWED) or (
                root in CORE_ENGINES and name.startswith(CORE_ENGINES[root]))
            if not allowed:
                offending.append(f"{name}:{line} imports {imported}")
    assert not offending, "\n".join(offending)


def test_the_reader_finds_imports_inside_functions_and_relative_ones():
    source = "import os\n\ndef f():\n    from ..jobs import states\n    from . import sibling\n"
    assert imports(source, "wmrlab.db.repositories") == [
        (1, "os"), (4, "wmrlab.jobs"), (4, "wmrlab.jobs.states"), (5, "wmrlab.db"), (5, "wmrlab.db.sibling")]
    assert imports("from .x import y\n", "wmrlab.db", is_package=True) == [(1, "wmrlab.db.x"),
                                                                          (1, "wmrlab.db.x.y")]


def test_a_cycle_round_three_packages_is_found_and_a_chain_is_not():
    assert _cycles({("a", "b"): [], ("b", "c"): [], ("c", "a"): [], ("c", "d"): []}) == [["a", "b", "c"]]
    assert _cycles({("a", "b"): [], ("b", "c"): [], ("a", "c"): []}) == []
