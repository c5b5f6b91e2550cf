"""Named scalar metrics of one Trajectory: what a sweep writes per run.

Each metric is a function ``(traj, scene, **params) -> {column: value}`` in :data:`METRICS`,
with the parameters it accepts. Rows are 0-based (as in the MJCF names: row 2 is the paper's
row 3); squares are 1-based (as in the paper's Fig. 4: square 1 is the driven column).

- ``pulse(row)``: the sech^2 fits of the incoming rotation pulse
  (:func:`evs.analysis.profiles.track_pulse`): speed ``c`` (units of a sqrt(k/m)), median width
  ``W`` (units of a) and median amplitude ``A`` (rad).
- ``maxima(squares, row)``: U^max and V^max of the incoming pulse at those squares,
  normalised as in Fig. 4 (:func:`evs.analysis.profiles.maxima`).
- ``arrival(square, row, fraction)``: the first time (ms) that u at the square reaches
  ``fraction`` of the driven column's largest displacement, interpolated between records.
- ``lateral()``: the largest |v| of any square (mm).
- ``energy_drift(quiet)``: ``(max E - min E) / E`` over the records after the drive's speed
  has fallen below ``quiet`` (default 1e-6) times its peak for good (the drive's remaining
  work is then below the integrators' error; at 1e-3 it would dominate the drift);
  the scene must record ``energy``.
- ``diff(set, model, row)``: the E6-style difference from a reference variant of the same run
  (the scene with the overrides ``set``, and/or another model's settings ``model``):
  ``max_t,j |u - u_ref| / max |u_ref|`` over the row.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from evs.analysis import profiles
from evs.mjcf_gen.scene import Scene
from evs.models.runs import Settings, simulate
from evs.models.scene_drive import drive_of
from evs.models.trajectory import Trajectory

Values = dict[str, float]


def relative(a: np.ndarray, b: np.ndarray) -> float:
    """``max |a - b| / max |b|``: the difference of two records relative to the reference's
    largest magnitude (every cross-check, benchmark error and :func:`diff`)."""
    return float(np.abs(a - b).max() / np.abs(b).max())


def pulse(traj: Trajectory, scene: Scene, *, row: int = 2) -> Values:
    p = scene.params
    track = profiles.track_pulse(traj, row=row, time_scale=p.time_scale)
    return {
        f"c_row{row}": float(track.c),
        f"W_row{row}": float(np.median(track.width)),
        f"A_row{row}": float(np.median(track.amplitude)),
    }


def maxima(traj: Trajectory, scene: Scene, *, squares: list[int], row: int = 2) -> Values:
    """U^max, V^max; the reflection cut-off needs the pulse speed, from :func:`pulse`'s fits,
    and without a trackable pulse the whole record is used (as Fig. 4 does)."""
    p = scene.params
    try:
        track = profiles.track_pulse(traj, row=row, time_scale=p.time_scale)
    except ValueError:
        track = None
    c = None if track is None else track.c
    U, V = profiles.maxima(traj, squares, row=row, a=p.a, time_scale=p.time_scale, c=c, track=track)
    out = {f"U_max_{sq}": float(u) for sq, u in zip(squares, U, strict=True)}
    return out | {f"V_max_{sq}": float(v) for sq, v in zip(squares, V, strict=True)}


def arrival(
    traj: Trajectory, scene: Scene, *, square: int, row: int = 2, fraction: float = 0.5
) -> Values:
    level = fraction * np.abs(traj.u[:, row, 0]).max()
    u = np.abs(traj.u[:, row, square - 1])
    above = np.flatnonzero(u >= level)
    if level == 0 or len(above) == 0:
        return {f"arrival_ms_{square}": math.nan}
    k = int(above[0])
    if k == 0:
        t = traj.t[0]
    else:  # linear interpolation between the records around the crossing
        t = np.interp(level, [u[k - 1], u[k]], [traj.t[k - 1], traj.t[k]])
    return {f"arrival_ms_{square}": float(t) * 1e3}


def lateral(traj: Trajectory, scene: Scene) -> Values:
    return {"lateral_max_mm": float(np.abs(traj.v).max()) * 1e3}


def energy_drift(traj: Trajectory, scene: Scene, *, quiet: float = 1e-6) -> Values:
    if traj.energy is None:
        raise ValueError("energy_drift needs run.fields to include 'energy'")
    speed = np.abs(drive_of(scene).displacement(traj.t)[1])
    loud = np.flatnonzero(speed > quiet * speed.max()) if speed.max() > 0 else np.array([], int)
    start = int(loud[-1]) + 1 if len(loud) else 0
    E = traj.energy[start:]
    if len(E) < 2 or E[0] == 0:
        return {"energy_drift": math.nan}
    return {"energy_drift": float((E.max() - E.min()) / abs(E[0]))}


def diff(
    traj: Trajectory,
    scene: Scene,
    *,
    set: dict[str, Any] | None = None,  # the spec's word for scene overrides
    model: dict[str, Any] | None = None,
    row: int = 2,
) -> Values:
    ref_scene = scene.with_overrides(set) if set else scene
    settings = Settings.from_dict(model) if model else Settings.from_dict(traj.meta["settings"])
    ref = simulate(ref_scene, settings=settings)
    ref_row = min(row, ref.u.shape[1] - 1)  # a chain reference has its own row count
    a, b = traj.u[:, row], ref.u[:, ref_row]
    return {f"diff_row{row}": relative(a, b)}


@dataclass(frozen=True)
class Metric:
    """A metric: its function, its parameters (and which are required), and the columns it
    writes for given parameters (known before it runs)."""

    fn: Callable[..., Values]
    params: tuple[str, ...]
    columns: Callable[[dict[str, Any]], list[str]]
    required: tuple[str, ...] = ()


def _row(p: dict[str, Any]) -> int:
    return p.get("row", 2)


METRICS: dict[str, Metric] = {
    "pulse": Metric(pulse, ("row",), lambda p: [f"{q}_row{_row(p)}" for q in "cWA"]),
    "maxima": Metric(
        maxima,
        ("squares", "row"),
        lambda p: [f"{q}_max_{sq}" for q in "UV" for sq in p["squares"]],
        ("squares",),
    ),
    "arrival": Metric(
        arrival, ("square", "row", "fraction"), lambda p: [f"arrival_ms_{p['square']}"], ("square",)
    ),
    "lateral": Metric(lateral, (), lambda p: ["lateral_max_mm"]),
    "energy_drift": Metric(energy_drift, ("quiet",), lambda p: ["energy_drift"]),
    "diff": Metric(diff, ("set", "model", "row"), lambda p: [f"diff_row{_row(p)}"]),
}


def check(spec: dict[str, Any], scene: Scene) -> None:
    """Raise ValueError unless ``spec`` (``{"name": ..., params...}``) is a metric that can be
    computed for ``scene``: known name and parameters, rows and squares in range."""
    name = spec.get("name")
    if name not in METRICS:
        raise ValueError(f"metric {name!r} is not known: allowed {', '.join(METRICS)}")
    m = METRICS[name]
    params = {k: v for k, v in spec.items() if k != "name"}
    for k in params:
        if k not in m.params:
            allowed = ", ".join(m.params) or "no parameters"
            raise ValueError(f"metric {name}: {k!r} is not a parameter: allowed {allowed}")
    for k in m.required:
        if k not in params:
            raise ValueError(f"metric {name}: {k!r} is missing")
    row = params.get("row", 2 if "row" in m.params else 0)
    if not (isinstance(row, int) and 0 <= row < scene.rows):
        raise ValueError(
            f"metric {name}: row = {row!r} is out of range: allowed 0..{scene.rows - 1}"
        )
    squares = params.get("squares", [params["square"]] if "square" in params else [])
    for sq in squares:
        if not (isinstance(sq, int) and 1 <= sq <= scene.columns):
            raise ValueError(
                f"metric {name}: square {sq!r} is out of range: allowed 1..{scene.columns}"
            )
    if name == "energy_drift" and "energy" not in scene.run.fields:
        raise ValueError("metric energy_drift needs run.fields to include 'energy'")
    if name == "diff":
        if "set" in params:
            scene.with_overrides(params["set"])
        if "model" in params:
            Settings.from_dict(params["model"])


def compute(spec: dict[str, Any], traj: Trajectory, scene: Scene) -> Values:
    """The columns of one metric for one run."""
    params = {k: v for k, v in spec.items() if k != "name"}
    return METRICS[spec["name"]].fn(traj, scene, **params)


def columns(spec: dict[str, Any]) -> list[str]:
    """The column names a metric writes."""
    return METRICS[spec["name"]].columns(spec)
