"""Trajectory cache: simulate once, replot many times.

A trajectory is stored as NPZ under the cache directory (default ``out/cache``, or
``$EVS_CACHE``), keyed by the scene's content hash, the model settings
(:class:`models.runs.Settings`) and the project's version. A changed scene or setting is a
different key, so a stale result is never reused. Every run goes through
:func:`models.runs.simulate`.
"""

from __future__ import annotations

import hashlib
import json
import os
from pathlib import Path
from typing import Any

from mjcf_gen.scene import Scene
from models.runs import Settings, simulate
from models.trajectory import Trajectory, versions


def cache_dir(default: str | Path = "out/cache") -> Path:
    return Path(os.environ.get("EVS_CACHE", default))


def key(scene: Scene, settings: Settings) -> str:
    text = json.dumps(
        {
            "scene": scene.content_hash(),
            "settings": settings.as_dict(),
            "version": versions().get("elastic-vector-solitons"),
        },
        sort_keys=True,
        default=str,
    )
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def trajectory(
    scene: Scene, model: str = "engine", *, directory: Path | None = None, **settings: Any
) -> Trajectory:
    """The trajectory of ``scene`` under ``model`` with ``settings`` (keywords of
    :class:`models.runs.Settings`), from the cache if there, else simulated and stored."""
    s = Settings(model=model, **settings)
    d = directory if directory is not None else cache_dir()
    d.mkdir(parents=True, exist_ok=True)
    path = d / f"{scene.name}-{model}-{key(scene, s)}.npz"
    if path.exists():
        return Trajectory.load(path)
    traj = simulate(scene, settings=s)
    traj.save(path)
    return traj
