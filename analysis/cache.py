"""The cache, and how it decides: a model's run by its code's fingerprint, a procedure's
result by its VERSION.

**Trajectories.** A trajectory is stored as NPZ under the cache directory, keyed by the scene's
content hash, the model settings (:class:`evs.models.runs.Settings`) and a fingerprint of the
code that produced it (:func:`code_fingerprint`: the model's source files and the versions of
the packages they import): any change in a model's code is a new key, and the run is done
again. A model's run is its output to the bit (the tests compare runs to the bit, a run is
seconds), and a model has no version of its own; Fig. 4's sweeps of runs are named the same
way (:func:`evs.analysis.experiments.fig4.sweep_dir`). The directory is ``$EVS_CACHE`` if set, else
the one :func:`use` sets (``OUT/cache`` under the ``--out`` of ``evs figure`` and ``evs
reproduce``), else ``out/cache``.

On load the file's own meta must match the key: the scene hash, the settings and the code
fingerprint it was written with, and its arrays the checksum in its meta
(:meth:`evs.models.trajectory.Trajectory.load`). A file that does not match (copied over
another's key, another run's arrays under the right meta, written before checksums were stored)
or cannot be read (truncated, damaged) is a miss: one line on stderr names the file and why, the
run is recomputed and the file replaced atomically. Every run goes through
:func:`evs.models.runs.simulate`.

**Procedures' results.** A procedure (a module of :mod:`evs.analysis.procedures`) has a
``VERSION``, an int bumped by hand when a change to it changes its results. What it keeps is
keyed by its inputs and the VERSION of the procedure and of every procedure it imports
(:func:`procedure_key`, :func:`procedure_versions`): a new VERSION is a new key, and the result
is computed again. The code digest of the procedure and all it imports (:func:`code_digest`) is
stored with the result (:func:`procedure_stamp`) as a second check: on load, a digest that
differs from the current code's is one line on stderr (:func:`check_procedure`) naming the
procedure and its entry, and the result is used. A digest is broad (the procedure's module and
every project module it imports, and the versions of the packages they import), so that it
sees every change; whether a change changed the method is the VERSION's to say.
"""

from __future__ import annotations

import ast
import functools
import hashlib
import importlib
import json
import os
import sys
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from evs.mjcf_gen.digest import canonical, digest
from evs.mjcf_gen.scene import Scene
from evs.models.runs import MODELS, Settings, simulate
from evs.models.trajectory import Trajectory, versions

ROOT = Path(__file__).resolve().parents[1]
_DEFAULT = Path("out/cache")
_chosen: Path | None = None


def use(directory: str | Path | None) -> None:
    """Keep the cache in ``directory`` from now on (``$EVS_CACHE`` still wins); None: the
    default ``out/cache``."""
    global _chosen
    _chosen = None if directory is None else Path(directory)


def cache_dir() -> Path:
    """Where trajectories are kept: ``$EVS_CACHE``, else the directory :func:`use` set, else
    ``out/cache``."""
    env = os.environ.get("EVS_CACHE")
    return Path(env) if env else (_chosen or _DEFAULT)


def _project_imports(path: Path) -> set[str]:
    """The project modules (``evs.*``) that a source file imports, at any depth (``from a
    import b`` gives ``a`` and ``a.b``: b may be a module)."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names = [node.module, *(f"{node.module}.{a.name}" for a in node.names)]
        elif isinstance(node, ast.Import):
            names = [a.name for a in node.names]
        else:
            continue
        out.update(n for n in names if n.startswith("evs."))
    return out


def _source(module: str) -> Path | None:
    path = ROOT.joinpath(*module.split(".")[1:]).with_suffix(".py")  # evs.models.x: models/x
    return path if path.is_file() else None


def code_modules(modules: tuple[str, ...]) -> dict[str, Path]:
    """The source files of ``modules`` and of every project module they import, transitively."""
    todo, seen = list(modules), {}
    while todo:
        mod = todo.pop()
        path = _source(mod)
        if mod in seen or path is None:
            continue
        seen[mod] = path
        todo.extend(_project_imports(path) - set(seen))
    return seen


# The packages of evs.models.trajectory.PACKAGES that a source file may import, by import name:
# a code digest holds the version of those its files import (and Python's and the project's),
# so that a new MuJoCo changes the keys of what runs MuJoCo and leaves the chain's alone.
IMPORTED_PACKAGES = {"mujoco": "mujoco", "numpy": "numpy", "scipy": "scipy", "numba": "numba"}


def _imported_packages(path: Path) -> set[str]:
    """The top-level names a source file imports (``import a.b``, ``from a.b import c``: a)."""
    out = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.add(node.module.split(".")[0])
        elif isinstance(node, ast.Import):
            out.update(a.name.split(".")[0] for a in node.names)
    return out


def code_versions(files: dict[str, Path]) -> dict[str, str]:
    """The versions (:func:`evs.models.trajectory.versions`) that ``files`` depend on: Python's,
    the project's and those of the :data:`IMPORTED_PACKAGES` that any of them imports."""
    imported = set().union(*(_imported_packages(p) for p in files.values()))
    return {
        name: v
        for name, v in versions().items()
        if name not in IMPORTED_PACKAGES or IMPORTED_PACKAGES[name] in imported
    }


@functools.cache
def code_digest(modules: tuple[str, ...], alone: tuple[str, ...] = ()) -> str:
    """SHA-256 (16 hex digits) of the source files of ``modules`` and of what they import
    (:func:`code_modules`), of the modules ``alone`` (their own file, not what they import),
    and of the versions of the packages those files import (:func:`code_versions`)."""
    files = code_modules(modules) | {m: p for m in alone if (p := _source(m)) is not None}
    h = hashlib.sha256()
    for mod in sorted(files):
        h.update(mod.encode() + b"\0" + files[mod].read_bytes() + b"\0")
    h.update(json.dumps(code_versions(files), sort_keys=True).encode())
    return h.hexdigest()[:16]


PROCEDURES = "evs.analysis.procedures"  # the package of the procedures (their VERSION)


@functools.cache
def _procedures_run(module: str) -> tuple[str, ...]:
    """The procedure modules that ``module`` is or imports, transitively, sorted."""
    return tuple(sorted(m for m in code_modules((module,)) if m.startswith(PROCEDURES + ".")))


def procedure_versions(module: str) -> dict[str, int]:
    """The ``VERSION`` of the procedure ``module`` (``evs.analysis.procedures.<name>``) and of
    every procedure it imports, transitively, by name (``{"maps": 1, "map_points": 2, ...}``).

    Raises:
        TypeError: one of them has no int ``VERSION`` (bool is not one).
    """
    out = {}
    for m in _procedures_run(module):
        version = getattr(importlib.import_module(m), "VERSION", None)
        if type(version) is not int:
            raise TypeError(f"{m}: a procedure needs an int VERSION, got {version!r}")
        out[m.removeprefix(PROCEDURES + ".")] = version
    return out


def procedure_key(module: str, inputs: Any, *, length: int = 16) -> str:
    """The key of a result of the procedure ``module``: its name, :func:`procedure_versions`
    and ``inputs`` (JSON-like), the floats rounded (:func:`evs.mjcf_gen.digest.digest`). The
    code is not in it: see :func:`procedure_stamp`."""
    name = module.removeprefix(PROCEDURES + ".")
    return digest([name, procedure_versions(module), inputs], length=length)


def procedure_stamp(module: str) -> dict[str, Any]:
    """What a result of the procedure ``module`` is stored with: its name (``procedure``), the
    versions its key holds (``versions``) and the code digest of the procedure and all it
    imports (``code``: :func:`code_digest`), the second check of :func:`check_procedure`."""
    return {
        "procedure": module.removeprefix(PROCEDURES + "."),
        "versions": procedure_versions(module),
        "code": code_digest((module,)),
    }


_warned: set[str] = set()  # the procedures whose changed code this process has reported


def check_procedure(stored: Any, module: str, entry: str | Path) -> bool:
    """The second check of a kept result of the procedure ``module``: whether the code digest it
    was stored with (``stored["code"]``, of :func:`procedure_stamp`; ``stored`` None or not a
    mapping: not recorded) is the current code's. If not, one line on stderr, once per
    procedure in a process, names the procedure and ``entry`` and says what to do; the result
    is used either way (its key, with the VERSIONs, decides)."""
    current = code_digest((module,))
    was = stored.get("code") if isinstance(stored, Mapping) else None
    if was == current:
        return True
    if module not in _warned:
        _warned.add(module)
        name = module.removeprefix(PROCEDURES + ".")
        versions = ", ".join(f"{n} {v}" for n, v in procedure_versions(module).items())
        what = "holds no code digest" if was is None else "was computed by other code"
        print(
            f"cache: {entry}: {what} (procedure {name}: code digest {was}, now {current}); it is "
            f"used, since its VERSIONs ({versions}) are the current ones: if the method "
            "changed, bump the VERSION of the procedure that changed (analysis/procedures/) to "
            "compute it again",
            file=sys.stderr,
        )
    return False


def code_fingerprint(model: str) -> str:
    """The code digest of what ``model`` runs: its module (``MODELS[model].module``), the drive
    and trajectory modules and every project module they import, plus ``models/runs.py`` (the
    front door) itself and the limits it writes into every meta (``evs.mjcf_gen.limits``); a
    change in another model's code leaves this model's alone."""
    modules = (
        MODELS[model].module,
        "evs.models.scene_drive",
        "evs.models.trajectory",
        "evs.mjcf_gen.limits",  # runs.simulate's meta["limits"], for every model
    )
    return code_digest(modules, alone=("evs.models.runs",))


def key(scene: Scene, settings: Settings) -> str:
    """The cache file's key: the scene's content hash, the settings and the code fingerprint,
    the floats rounded (:func:`evs.mjcf_gen.digest.digest`): the same on every machine."""
    return digest(
        {
            "scene": scene.content_hash(),
            "settings": settings.as_dict(),
            "code": code_fingerprint(settings.model),
        }
    )


def _mismatch(traj: Trajectory, scene: Scene, settings: Settings, k: str) -> str | None:
    """Why a loaded file is not the run asked for (None: it is)."""
    meta = traj.meta
    stored = (meta.get("scene") or {}).get("hash")
    if stored != scene.content_hash():
        return f"it holds another scene (hash {stored}, expected {scene.content_hash()})"
    if canonical(meta.get("settings")) != canonical(settings.as_dict()):  # as the key rounds
        return f"it holds other settings ({meta.get('settings')}, expected {settings.as_dict()})"
    if (meta.get("cache") or {}).get("key") != k:
        return "it was written by other code or package versions"
    if traj.shape != (scene.rows, scene.columns):
        return f"its shape {traj.shape} is not the scene's ({scene.rows}, {scene.columns})"
    return None


def path_for(
    scene: Scene, model: str = "engine", *, directory: Path | None = None, **settings: Any
) -> Path:
    """Where :func:`trajectory` keeps the run of ``scene`` under ``model`` with ``settings``
    (whether or not it is there yet)."""
    s = Settings(model=model, **settings)
    d = directory if directory is not None else cache_dir()
    return d / f"{scene.name}-{model}-{key(scene, s)}.npz"


def trajectory(
    scene: Scene, model: str = "engine", *, directory: Path | None = None, **settings: Any
) -> Trajectory:
    """The trajectory of ``scene`` under ``model`` with ``settings`` (keywords of
    :class:`evs.models.runs.Settings`), from the cache if there and valid, else simulated and
    stored."""
    s = Settings(model=model, **settings)
    path = path_for(scene, model, directory=directory, **settings)
    k, d = key(scene, s), path.parent
    if path.exists():
        try:
            traj = Trajectory.load(path, unverified="refuse")  # no checksum: a miss
            why = _mismatch(traj, scene, s, k)
        except ValueError as exc:
            why = str(exc).removeprefix(f"{path}: ")
        if why is None:
            return traj
        print(f"cache: {path}: {why}; recomputing", file=sys.stderr)
    traj = simulate(scene, settings=s)
    traj.meta["cache"] = {"key": k, "code": code_fingerprint(model)}
    d.mkdir(parents=True, exist_ok=True)
    traj.save(path)
    return traj
