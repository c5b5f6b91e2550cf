"""The layering of README "Architecture", read from the source with ``ast``.

Dependencies flow one way, ``analysis -> models -> mjcf_gen``; no package imports one above it
(function-level imports count too), no import circle exists inside a package, and only
:mod:`analysis.figures` and :mod:`analysis.movie` draw (matplotlib / MuJoCo's renderer).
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


def _graph(package: str) -> dict[str, set[str]]:
    """Module -> the modules of the same package it imports."""
    mods = {f"{package}.{p.stem}": p for p in (ROOT / package).glob("*.py")}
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
        if m.split(".")[0] in forbidden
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
    assert "models.drives" in _graph("models")["models.chain"]
    assert "analysis.experiments" in _graph("analysis")["analysis.figures"]


def test_only_figures_and_movie_draw():
    """Computing apart from plotting: no other module imports matplotlib."""
    drawing = {
        str(p.relative_to(ROOT))
        for pkg in PACKAGES
        for p in (ROOT / pkg).glob("*.py")
        if any(m.split(".")[0] == "matplotlib" for m in _imports(p))
    }
    assert drawing <= {"analysis/figures.py", "analysis/movie.py"}, drawing
