"""The import graph of ``src/turborotor`` has no circles and respects the layers.

Every import counts: at module level, inside functions and under
``if TYPE_CHECKING:``; a package's ``__init__`` is a module of its own. An import
``from a.b import c`` points at the module ``a.b.c`` when there is one, else at
``a.b``; ``import a.b`` points at ``a.b``.

Layers, lowest first (a module may import its own layer and the lower ones)::

    units, store  <  model  <  rotor, bearing  <  linear, calibration, interop
    <  nonlinear, signal  <  pipeline  <  study  <  plots, report  <  cli

``io`` (the file boundary) may import only ``units``, ``store`` and ``model`` (and the
root package, for the version), and
only the layers from ``pipeline`` up may import it. Inside ``bearing`` the concepts
sit below the coupled solution, and the package's ``__init__`` (which re-exports
them all) above it: ``film``, ``thrust``, ``energy``, ``thermal`` < ``thd`` <
``turborotor.bearing``. Packages that do not exist yet have no modules; a module
that matches no entry of the table fails the test, so that a new package is given
its place.
"""

from __future__ import annotations

import ast
from collections.abc import Iterator
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parents[1] / "src"
ROOT = "turborotor"

#: (prefix, layer) for every part of the package, lowest layer first; the longest
#: matching prefix places a module
LAYERS: dict[str, int] = {
    ROOT: 0,  # the root package holds the version only
    "turborotor.units": 0,
    "turborotor.store": 0,
    "turborotor.model": 1,
    "turborotor.rotor": 2,
    "turborotor.bearing": 2,
    "turborotor.linear": 3,
    "turborotor.calibration": 3,
    "turborotor.interop": 3,
    "turborotor.nonlinear": 4,
    "turborotor.signal": 4,
    "turborotor.io": 5,
    "turborotor.pipeline": 5,
    "turborotor.study": 6,
    "turborotor.plots": 7,
    "turborotor.report": 7,
    "turborotor.cli": 8,
}

#: what ``io`` may import, whatever the layer numbers say
IO_MAY_IMPORT = ("turborotor.units", "turborotor.store", "turborotor.model", "turborotor.io")

#: physics: never imports the file boundary, the command line or the figures
PHYSICS = (
    "turborotor.model",
    "turborotor.rotor",
    "turborotor.bearing",
    "turborotor.linear",
    "turborotor.calibration",
    "turborotor.interop",
    "turborotor.nonlinear",
    "turborotor.signal",
)
BOUNDARY = ("turborotor.io", "turborotor.cli", "turborotor.plots")

#: layers inside a package, lowest first, by prefix; modules of the package that
#: match none of them (its ``__init__`` among them) sit above all
SUBLAYERS: dict[str, dict[str, int]] = {
    "turborotor.bearing": {
        "turborotor.bearing.film": 0,
        "turborotor.bearing.thrust": 0,
        "turborotor.bearing.energy": 0,
        "turborotor.bearing.thermal": 0,
        "turborotor.bearing.thd": 1,
    },
}

#: imports that break a rule and wait for work under way elsewhere; each names why.
#: An entry that no longer occurs fails the test, so that it is removed.
PENDING: dict[tuple[str, str], str] = {}


def _within(module: str, prefix: str) -> bool:
    return module == prefix or module.startswith(prefix + ".")


def _place(module: str, table: dict[str, int]) -> int | None:
    matches = [prefix for prefix in table if _within(module, prefix)]
    return table[max(matches, key=len)] if matches else None


def _modules() -> dict[str, Path]:
    modules = {}
    for path in sorted((SRC / ROOT).rglob("*.py")):
        parts = list(path.relative_to(SRC).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        modules[".".join(parts)] = path
    return modules


MODULES = _modules()


def _imports(module: str, path: Path) -> Iterator[tuple[str, int]]:
    """(imported module, line) of every import of the package in ``path``."""
    package = module if path.name == "__init__.py" else module.rpartition(".")[0]
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"), str(path))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if _within(alias.name, ROOT):
                    yield alias.name, node.lineno
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                source = ".".join([*base, *([node.module] if node.module else [])])
            else:
                source = node.module or ""
            if not _within(source, ROOT):
                continue
            for alias in node.names:
                candidate = f"{source}.{alias.name}"
                yield (candidate if candidate in MODULES else source), node.lineno


GRAPH: dict[str, list[tuple[str, int]]] = {
    module: sorted(set(_imports(module, path))) for module, path in MODULES.items()
}


def _where(module: str, line: int) -> str:
    return f"{MODULES[module].relative_to(SRC.parent)}:{line}"


def _violation(importer: str, imported: str) -> str | None:
    """Why ``importer`` may not import ``imported``, or None."""
    if importer == imported:
        return None
    if _within(importer, "turborotor.io"):
        if imported != ROOT and not any(_within(imported, a) for a in IO_MAY_IMPORT):
            return "io imports only units, store and model"
        return None
    if any(_within(importer, p) for p in PHYSICS) and any(_within(imported, b) for b in BOUNDARY):
        return "physics never imports io, cli or plots"
    low, high = _place(importer, LAYERS), _place(imported, LAYERS)
    if low is None or high is None:
        return None  # reported by test_every_module_has_a_layer
    if high > low:
        return "imports a higher layer"
    for package, table in SUBLAYERS.items():
        if _within(importer, package) and _within(imported, package):
            inner = _place(importer, table)
            outer = _place(imported, table)
            inner = len(table) if inner is None else inner
            outer = len(table) if outer is None else outer
            if outer > inner:
                return f"imports a higher layer of {package}"
    return None


def _strongly_connected(graph: dict[str, set[str]]) -> list[list[str]]:
    """Tarjan's strongly connected components of ``graph`` (iterative)."""
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    components = []
    for start in graph:
        if start in index:
            continue
        work = [(start, iter(sorted(graph[start])))]
        index[start] = low[start] = len(index)
        stack.append(start)
        on_stack.add(start)
        while work:
            node, children = work[-1]
            child = next(children, None)
            if child is not None:
                if child not in index:
                    index[child] = low[child] = len(index)
                    stack.append(child)
                    on_stack.add(child)
                    work.append((child, iter(sorted(graph[child]))))
                elif child in on_stack:
                    low[node] = min(low[node], index[child])
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack.discard(member)
                    component.append(member)
                    if member == node:
                        break
                components.append(sorted(component))
    return components


def test_the_graph_is_read() -> None:
    """The walk finds the package and the kinds of import that the rules count."""
    assert "turborotor.model" in MODULES
    assert "turborotor.bearing.thd" in MODULES
    edges = {imported for targets in GRAPH.values() for imported, _ in targets}
    assert "turborotor.model.bearing" in edges


def test_every_module_has_a_layer() -> None:
    missing = [module for module in MODULES if _place(module, LAYERS) is None]
    assert not missing, f"modules without a layer in LAYERS: {missing}"


def test_no_import_circles() -> None:
    graph = {
        module: {imported for imported, _ in targets if imported in MODULES and imported != module}
        for module, targets in GRAPH.items()
    }
    circles = [c for c in _strongly_connected(graph) if len(c) > 1]
    lines = []
    for circle in circles:
        members = set(circle)
        lines.append(" <-> ".join(circle))
        lines.extend(
            f"    {_where(module, line)}: {module} imports {imported}"
            for module in circle
            for imported, line in GRAPH[module]
            if imported in members and imported != module
        )
    assert not circles, "import circles:\n" + "\n".join(lines)


def test_layers_hold() -> None:
    found = set()
    broken = []
    for module, targets in GRAPH.items():
        for imported, line in targets:
            why = _violation(module, imported)
            if why is None:
                continue
            if (module, imported) in PENDING:
                found.add((module, imported))
                continue
            broken.append(f"{_where(module, line)}: {module} imports {imported} ({why})")
    assert not broken, "layer violations:\n" + "\n".join(broken)
    stale = set(PENDING) - found
    assert not stale, f"PENDING entries that no longer occur (remove them): {sorted(stale)}"


@pytest.mark.parametrize(
    ("importer", "imported", "broken"),
    [
        ("turborotor.model.bearing", "turborotor.bearing.thd", True),
        ("turborotor.bearing.thd.films", "turborotor.model.bearing", False),
        ("turborotor.bearing.film.solve", "turborotor.bearing.thd.layout", True),
        ("turborotor.bearing.thd.films", "turborotor.bearing", True),
        ("turborotor.bearing", "turborotor.bearing.thd", False),
        ("turborotor.bearing.energy.solve", "turborotor.bearing.film.geometry", False),
        ("turborotor.rotor.assembly", "turborotor.io", True),
        ("turborotor.io.model_file", "turborotor.model", False),
        ("turborotor.io.model_file", "turborotor.store", False),
        ("turborotor.io.model_file", "turborotor.bearing", True),
        ("turborotor.cli.main", "turborotor.io", False),
        ("turborotor.pipeline", "turborotor.io", False),
        ("turborotor.linear.eigen", "turborotor.plots", True),
        ("turborotor.plots.thd", "turborotor.cli", True),
    ],
)
def test_the_rules_read_as_written(importer: str, imported: str, broken: bool) -> None:
    """The table says what the module docstring says (checks of the checker)."""
    assert (_violation(importer, imported) is not None) is broken


def test_the_circle_finder_finds_circles() -> None:
    graph = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": {"a"}, "e": set()}
    components = _strongly_connected(graph)
    assert ["a", "b", "c"] in components
    assert ["d"] in components
    assert ["e"] in components
