"""Trajectory cache: simulate once, replot many times.

A trajectory is stored as NPZ under the cache directory (default ``out/cache``, or
``$EVS_CACHE``), keyed by the scene's content hash, the model, its variant and settings, and
the project's version. A changed scene or setting is a different key, so a stale result is
never reused.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

from mjcf_gen.scene import Scene
from models.trajectory import Trajectory, versions


def cache_dir(default: str | Path = "out/cache") -> Path:
    return Path(os.environ.get("EVS_CACHE", default))


def key(scene: Scene, model: str, settings: dict[str, Any]) -> str:
    text = json.dumps(
        {
            "scene": scene.content_hash(),
            "model": model,
            "settings": settings,
            "version": versions().get("elastic-vector-solitons"),
        },
        sort_keys=True,
        default=str,
    )
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def trajectory(
    scene: Scene, model: str = "engine", *, directory: Path | None = None, **settings: Any
) -> Trajectory:
    """The trajectory of ``scene`` under ``model`` (engine, lattice or chain), from the cache if
    there, else simulated and stored. ``settings`` go to the model's ``simulate``."""
    d = directory if directory is not None else cache_dir()
    d.mkdir(parents=True, exist_ok=True)
    path = d / f"{scene.name}-{model}-{key(scene, model, settings)}.npz"
    if path.exists():
        return Trajectory.load(path)
    if model == "engine":
        from models import engine

        traj = engine.simulate(scene, progress=False, **settings)
    elif model == "lattice":
        from models import lattice_ode

        traj = lattice_ode.simulate(scene, **settings)
    elif model == "chain":
        from models import chain

        traj = chain.simulate(scene, **settings)
    else:
        raise ValueError(f"unknown model {model!r}: allowed engine, lattice, chain")
    traj.save(path)
    return traj
