"""Which scene a trajectory was recorded from: the scene in its meta (:func:`scene_of`), and the
check that a scene given with a trajectory is that one (:func:`check_belongs`: its shape, and
its content hash against ``meta["scene"]["hash"]``). Used by the metrics and ``evs movie``, so
that no number or frame reads a trajectory with another scene's parameters.

It imports the scene reader and the Trajectory only (no MuJoCo: ``evs movie`` picks its GL
back-end first).
"""

from __future__ import annotations

from evs.mjcf_gen.scene import Scene
from evs.models.trajectory import Trajectory


def scene_of(traj: Trajectory) -> Scene:
    """The Scene a trajectory's metadata describes (``meta["scene"]``, as
    :func:`evs.models.runs.simulate` writes it).

    Raises:
        ValueError: the trajectory has no scene in its metadata.
    """
    s = traj.meta.get("scene")
    if not isinstance(s, dict):
        raise ValueError("trajectory has no scene in its metadata: pass the scene too")
    raw = {k: v for k, v in s.items() if k not in ("name", "source", "hash")}
    return Scene.from_dict(raw, name=s.get("name", "scene"), source=s.get("source", "<npz>"))


def check_belongs(traj: Trajectory, scene: Scene) -> None:
    """Check that ``traj`` was recorded from ``scene``: its shape, and its content hash
    (:meth:`Scene.content_hash`) against ``meta["scene"]["hash"]`` where the trajectory has one.

    Raises:
        TypeError: ``scene`` is not a Scene.
        ValueError: the trajectory has another shape or was recorded from another scene (one
            line naming both).
    """
    if not isinstance(scene, Scene):
        raise TypeError(
            f"scene = {scene!r} is not a Scene ({type(scene).__name__}): allowed a Scene "
            "(evs.models.runs.load_scene) or none (the trajectory's own)"
        )
    if traj.shape != (scene.rows, scene.columns):
        raise ValueError(
            f"trajectory has {traj.shape[0]} x {traj.shape[1]} squares but scene {scene.name!r} "
            f"has {scene.rows} x {scene.columns}: allowed a trajectory of this scene"
        )
    meta = traj.meta.get("scene")
    stored = meta.get("hash") if isinstance(meta, dict) else None
    if stored is not None and stored != scene.content_hash():
        same = (
            " (the same scene with other keys: overrides such as --set differ)"
            if meta.get("name") == scene.name
            else ""
        )
        raise ValueError(
            f"trajectory was recorded from scene hash {stored} ({meta.get('name')!r}), not "
            f"{scene.content_hash()} ({scene.name!r}){same}: allowed a trajectory of this "
            "scene, or no scene (the trajectory's own)"
        )
