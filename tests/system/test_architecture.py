"""The layering of README "A map of the code", read from the source with ``ast``.

Dependencies flow one way, ``analysis -> models -> mjcf_gen`` (installed as ``evs.analysis``,
``evs.models``, ``evs.mjcf_gen``); no package imports one above it
(function-level imports count too), no import circle exists inside a package, and only
:mod:`evs.analysis.figures` and :mod:`evs.analysis.movie` draw (matplotlib / MuJoCo's renderer).

Inside analysis/ the modules stand on floors (:data:`FLOORS`, bottom to top): the general
modules (profiles, metrics, cache, sweep, paper, ...), the procedures (analysis/procedures/),
the experiments (analysis/experiments/), what draws (analysis/figures/, movie) and the front
door (report, cli, verbs, viewer, bench: what the ``evs`` verbs run). A module imports its own
floor and those below it, never one above. In particular nothing below the experiments
imports them: no procedure and no general module imports ``evs.analysis.experiments`` or any
module in it (the front door imports the package, the EXPERIMENTS table, and no experiment by
name). The procedures reach the models through their public API only: no name starting with
``_`` of a model's module or class (an attribute ``x._name`` of anything but ``self`` or
``cls``, or ``from evs.models... import _name``).
Every procedure has an int ``VERSION`` (the cache's key, :mod:`evs.analysis.cache`), and no
analysis module is over :data:`MAX_LINES` lines.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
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


# ---- the floors of analysis/ ----------------------------------------------------------------
# Bottom to top; a module not named by a floor below is general (floor 0).
FLOORS = ("general", "procedures", "experiments", "drawing", "front door")
DRAWING = ("evs.analysis.figures", "evs.analysis.movie")
FRONT_DOOR = (
    "evs.analysis.report",
    "evs.analysis.cli",
    "evs.analysis.verbs",
    "evs.analysis.viewer",
    "evs.analysis.bench",  # evs bench: the work-precision study, drawn by figures.bench
)
MAX_LINES = 600


def _under(module: str, packages: tuple[str, ...]) -> bool:
    return any(module == p or module.startswith(p + ".") for p in packages)


def floor(module: str) -> int:
    """The floor (an index of :data:`FLOORS`) of an ``evs.analysis`` module."""
    if _under(module, FRONT_DOOR):
        return 4
    if _under(module, DRAWING):
        return 3
    if _under(module, ("evs.analysis.experiments",)):
        return 2
    if _under(module, ("evs.analysis.procedures",)):
        return 1
    return 0


def test_no_analysis_module_imports_one_above_it():
    bad = sorted(
        f"{m} ({FLOORS[floor(m)]}) imports {n} ({FLOORS[floor(n)]})"
        for m, deps in _graph("analysis").items()
        for n in deps
        if floor(n) > floor(m)
    )
    assert not bad, bad


def test_nothing_below_the_experiments_imports_them():
    """The floors' rule where the issue named it: no procedure and no general module imports
    evs.analysis.experiments or a module in it (maps once took its grid from fig3_continuum)."""
    bad = sorted(
        f"{m} imports {n}"
        for m, deps in _graph("analysis").items()
        if floor(m) < floor("evs.analysis.experiments")
        for n in deps
        if _under(n, ("evs.analysis.experiments",))
    )
    assert not bad, bad


def test_the_floors_are_filled():
    """Each floor holds modules, and the graph sees edges down through them."""
    graph = _graph("analysis")
    assert {floor(m) for m in graph} == set(range(len(FLOORS)))
    assert all(m in graph for m in FRONT_DOOR)
    assert "evs.analysis.procedures.map_points" in graph["evs.analysis.procedures.maps"]
    assert "evs.analysis.procedures.maps" in graph["evs.analysis.experiments.fig3_discrete"]
    assert "evs.analysis.profiles" in graph["evs.analysis.procedures.discrete_soliton"]


# ---- the procedures reach the models through their public API ---------------------------


def _private_uses(path: Path) -> set[str]:
    """The private names ``path`` uses of other objects and modules: ``x._name`` (x not
    ``self`` or ``cls``; dunders are not private) and ``from evs.models... import _name`` or a
    private module of evs.models imported."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Attribute) and node.attr.startswith("_"):
            dunder = node.attr.startswith("__") and node.attr.endswith("__")
            own = isinstance(node.value, ast.Name) and node.value.id in ("self", "cls")
            if not (dunder or own):
                out.add(node.attr)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            if _package(node.module) == "models":
                out.update(n for n in node.module.split(".") if n.startswith("_"))
                out.update(a.name for a in node.names if a.name.startswith("_"))
        elif isinstance(node, ast.Import):
            for a in node.names:
                if _package(a.name) == "models":
                    out.update(n for n in a.name.split(".") if n.startswith("_"))
    return out


def _procedures() -> dict[str, Path]:
    return {
        m: p for m, p in _modules("analysis").items() if m.startswith("evs.analysis.procedures.")
    }


def test_procedures_use_no_private_name_of_a_model():
    bad = sorted(
        f"{p.relative_to(ROOT)} uses {name}"
        for m, p in _procedures().items()
        for name in _private_uses(p)
    )
    assert not bad, bad


def test_the_private_check_sees_private_uses(tmp_path):
    src = tmp_path / "p.py"
    src.write_text(
        "from evs.models.chain import _NONCONSERVATIVE, Chain\n"
        "import evs.models._hidden\n"
        "def f(ode, self):\n"
        "    self._own(); ode.__class__; return ode._rk4_run(), ode.public\n"
    )
    assert _private_uses(src) == {"_NONCONSERVATIVE", "_hidden", "_rk4_run"}


def test_every_procedure_has_an_int_version():
    """The cache keys a procedure's results by its VERSION (evs.analysis.cache): each module of
    analysis/procedures/ assigns an int literal to VERSION at its top level."""
    missing = []
    for m, p in _procedures().items():
        tree = ast.parse(p.read_text())
        versions = [
            n.value.value
            for n in tree.body
            if isinstance(n, ast.Assign)
            and [t.id for t in n.targets if isinstance(t, ast.Name)] == ["VERSION"]
            and isinstance(n.value, ast.Constant)
        ]
        if len(versions) != 1 or type(versions[0]) is not int or versions[0] < 1:
            missing.append(m)
    assert len(_procedures()) >= 6
    assert not missing, missing


def test_no_analysis_module_is_over_max_lines():
    """Over MAX_LINES a module holds more than one concept: split it (as maps and map_points)."""
    lines = {
        str(p.relative_to(ROOT)): len(p.read_text().splitlines())
        for p in _modules("analysis").values()
    }
    long = {name: n for name, n in lines.items() if n > MAX_LINES}
    assert not long, long
