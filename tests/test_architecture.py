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


def _modules(package: str) -> dict[str, Path]:
    """Module name -> file, for every module of ``package`` and of its subpackages
    (``analysis/experiments/__init__.py`` is ``evs.analysis.experiments``)."""
    out = {}
    for p in sorted((ROOT / package).rglob("*.py")):
        parts = p.relative_to(ROOT / package).with_suffix("").parts
        parts = parts[:-1] if parts[-1] == "__init__" else parts
        out[".".join(("evs", package, *parts))] = p
    return out


def _graph(package: str) -> dict[str, set[str]]:
    """Module -> the modules of the same package it imports."""
    mods = _modules(package)
    return {m: {i for i in _imports(p) if i in mods and i != m} for m, p in mods.items()}


@pytest.mark.parametrize(
    ("package", "forbidden"),
    [("mjcf_gen", ("models", "analysis")), ("models", ("analysis",))],
)
def test_no_import_runs_back_up(package, forbidden):
    bad = {
        f"{p.relative_to(ROOT)} imports {m}"
        for p in _modules(package).values()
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
    analysis = _graph("analysis")
    assert "evs.analysis.experiments.figS9" in analysis["evs.analysis.figures.figS9"]
    assert "evs.analysis.experiments.result" in analysis["evs.analysis.experiments"]


def test_only_figures_and_movie_draw():
    """Computing apart from plotting: no module but analysis/figures/* and movie imports
    matplotlib."""
    drawing = {
        str(p.relative_to(ROOT))
        for pkg in PACKAGES
        for p in _modules(pkg).values()
        if any(_package(m) == "matplotlib" for m in _imports(p))
    }
    figures = {str(p.relative_to(ROOT)) for p in (ROOT / "analysis/figures").glob("*.py")}
    assert drawing <= figures | {"analysis/movie.py"}, drawing


def test_figures_draw_only():
    """A figure module draws its experiment's Result: it imports no model (evs.models), no
    simulator (mujoco, scipy's integrators) and nothing that runs one (the cache, the runs)."""
    forbidden = ("evs.models", "mujoco", "scipy.integrate", "evs.analysis.cache")
    bad = {
        f"{p.relative_to(ROOT)} imports {m}"
        for name, p in _modules("analysis").items()
        if name.startswith("evs.analysis.figures")
        for m in _imports(p)
        if m.startswith(forbidden)
    }
    assert not bad, sorted(bad)


def test_each_figure_module_has_its_experiment():
    """analysis/figures/NAME.py draws the Result of analysis/experiments/NAME.py, and every
    experiment whose Result names figures has its figure module."""
    from evs.analysis.experiments import EXPERIMENTS

    shared = {"__init__", "style", "sweep", "bench"}  # not an experiment's: what all share
    drawn = {p.stem for p in (ROOT / "analysis/figures").glob("*.py")} - shared
    assert drawn <= set(EXPERIMENTS), drawn - set(EXPERIMENTS)
    for name in drawn:
        own = f"evs.analysis.experiments.{name}"
        assert own in _imports(ROOT / f"analysis/figures/{name}.py"), name
    with_figures = {n for n, e in EXPERIMENTS.items() if e.figures}
    assert with_figures <= drawn, with_figures - drawn


def test_report_names_no_experiment():
    """The report and the CLI loop over EXPERIMENTS: none imports an experiment's module."""
    experiments = {p.stem for p in (ROOT / "analysis/experiments").glob("*.py")} - {"__init__"}
    for path in (ROOT / "analysis/report.py", ROOT / "analysis/cli.py", ROOT / "analysis/verbs.py"):
        named = {
            m
            for m in _imports(path)
            if m.startswith("evs.analysis.experiments.")
            and m.split(".")[3] in experiments - {"result"}
        }
        assert not named, (path.name, sorted(named))
