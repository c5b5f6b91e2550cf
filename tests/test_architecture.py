"""The layering of README "A map of the code", read from the source with ``ast``.

Dependencies flow one way, ``analysis -> models -> mjcf_gen`` (installed as ``evs.analysis``,
``evs.models``, ``evs.mjcf_gen``); no package imports one above it
(function-level imports count too), no import circle exists inside a package, and only
:mod:`evs.analysis.figures` and :mod:`evs.analysis.movie` draw (matplotlib / MuJoCo's renderer).
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGES = ("mjcf_gen", "models", "analysis")


def _imports(path: Path) -> set[str]:
    """Every module ``path`` imports, at any depth (``from a import b`` gives ``a`` and
    ``a.b``: b may be a module)."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.add(node.module)
            out.update(f"{node.module}.{a.name}" for a in node.names)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
    return out


def _package(module: str) -> str:
    """``evs.models.runs`` -> ``models``; a module outside the project -> its top name."""
    parts = module.split(".")
    return parts[1] if parts[0] == "evs" and len(parts) > 1 else parts[0]


def _graph(package: str) -> dict[str, set[str]]:
    """Module -> the modules of the same package it imports."""
    mods = {f"evs.{package}.{p.stem}": p for p in (ROOT / package).glob("*.py")}
    return {m: {i for i in _imports(p) if i in mods and i != m} for m, p in mods.items()}


@pytest.mark.parametrize(
    ("package", "forbidden"),
    [("mjcf_gen", ("models", "analysis")), ("models", ("analysis",))],
)
def test_no_import_runs_back_up(package, forbidden):
    bad = {
        f"{p.relative_to(ROOT)} imports {m}"
        for p in (ROOT / package).glob("*.py")
        for m in _imports(p)
        if _package(m) in forbidden
    }
    assert not bad, sorted(bad)


@pytest.mark.parametrize("package", PACKAGES)
def test_no_import_circle_inside_a_package(package):
    graph = _graph(package)
    state: dict[str, int] = {}  # 1: on the current path, 2: done

    def visit(m: str, path: list[str]) -> None:
        state[m] = 1
        for n in sorted(graph[m]):
            if state.get(n) == 1:
                pytest.fail(f"import circle: {' -> '.join([*path, m, n])}")
            if n not in state:
                visit(n, [*path, m])
        state[m] = 2

    for m in sorted(graph):
        if m not in state:
            visit(m, [])


def test_the_graph_sees_real_imports():
    """The checks above would pass on an empty graph; this one pins two known edges."""
    assert "evs.models.drives" in _graph("models")["evs.models.chain"]
    assert "evs.analysis.experiments" in _graph("analysis")["evs.analysis.figures"]


def test_only_figures_and_movie_draw():
    """Computing apart from plotting: no other module imports matplotlib."""
    drawing = {
        str(p.relative_to(ROOT))
        for pkg in PACKAGES
        for p in (ROOT / pkg).glob("*.py")
        if any(_package(m) == "matplotlib" for m in _imports(p))
    }
    assert drawing <= {"analysis/figures.py", "analysis/movie.py"}, drawing
