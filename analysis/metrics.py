"""Named scalar metrics of one Trajectory: what a sweep writes per run.

Each metric is a function ``(traj, scene=None, **params) -> {column: value}`` in
:data:`METRICS`, with the parameters it accepts. The scene is the trajectory's: without one it
is read from ``traj.meta["scene"]`` (:func:`evs.analysis.origin.scene_of`), and one given is
checked against it (:func:`evs.analysis.origin.check_belongs`: shape and content hash), so
that a metric never reads a trajectory with another scene's parameters. Rows are 0-based (as in
the MJCF names: row 2 is the paper's row 3); squares are 1-based (as in the paper's Fig. 4:
square 1 is the driven column). Rows and squares out of range, or not integers, are refused
(``ValueError``, ``TypeError``: one line naming the parameter, its value and what is allowed).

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
from evs.analysis.origin import check_belongs, scene_of
from evs.mjcf_gen.scene import Scene
from evs.models.runs import Settings, simulate
from evs.models.scene_drive import drive_of
from evs.models.trajectory import Trajectory

Values = dict[str, float]


def _scene(name: str, traj: Trajectory, scene: Scene | None) -> Scene:
    """The scene metric ``name`` reads: ``scene`` checked against ``traj``, or (None) the
    trajectory's own, from its meta."""
    try:
        if scene is None:
            return scene_of(traj)
        check_belongs(traj, scene)
    except TypeError as exc:
        raise TypeError(f"metric {name}: {exc}") from None
    except ValueError as exc:
        raise ValueError(f"metric {name}: {exc}") from None
    return scene


def _is_int(x: Any) -> bool:
    return isinstance(x, int | np.integer) and not isinstance(x, bool)


def _a(x: Any) -> str:
    """``x``'s type with its article: 'a str', 'an int'."""
    kind = type(x).__name__
    return f"{'an' if kind[0] in 'aeiou' else 'a'} {kind}"


def check_row(name: str, row: Any, scene: Scene) -> int:
    """``row`` as metric ``name`` takes it: an int, 0-based, ``0 .. rows - 1``.

    Raises:
        TypeError: not an int. ValueError: out of range (a negative row included).
    """
    allowed = f"allowed 0..{scene.rows - 1} (0-based)"
    if not _is_int(row):
        raise TypeError(f"metric {name}: row = {row!r} is {_a(row)}, not an int: {allowed}")
    if not 0 <= row < scene.rows:
        raise ValueError(f"metric {name}: row = {row!r} is out of range: {allowed}")
    return int(row)


def check_square(name: str, square: Any, scene: Scene) -> int:
    """A square as metric ``name`` takes it: an int, 1-based (1 is the driven column),
    ``1 .. columns``.

    Raises:
        TypeError: not an int. ValueError: out of range (0 included).
    """
    allowed = f"allowed 1..{scene.columns} (1-based: 1 is the driven column)"
    if not _is_int(square):
        raise TypeError(f"metric {name}: square {square!r} is {_a(square)}, not an int: {allowed}")
    if not 1 <= square <= scene.columns:
        raise ValueError(f"metric {name}: square {square!r} is out of range: {allowed}")
    return int(square)


def check_squares(name: str, squares: Any, scene: Scene) -> list[int]:
    """``squares`` as metric ``name`` takes them: a non-empty list of squares
    (:func:`check_square`).

    Raises:
        TypeError: not a list or tuple, or a square not an int. ValueError: empty, or a square
            out of range.
    """
    if not isinstance(squares, list | tuple):
        raise TypeError(
            f"metric {name}: squares = {squares!r} is {_a(squares)}, not a list: "
            f"allowed a list of squares 1..{scene.columns}, e.g. [{min(20, scene.columns)}]"
        )
    if not squares:
        raise ValueError(
            f"metric {name}: squares = []: allowed a list of squares 1..{scene.columns}"
        )
    return [check_square(name, sq, scene) for sq in squares]


def relative(a: np.ndarray, b: np.ndarray) -> float:
    """``max |a - b| / max |b|``: the difference of two records relative to the reference's
    largest magnitude (every cross-check, benchmark error and :func:`diff`)."""
    return float(np.abs(a - b).max() / np.abs(b).max())


def pulse(traj: Trajectory, scene: Scene | None = None, *, row: int = 2) -> Values:
    """Speed, width and amplitude of the pulse in ``row`` (see the module docstring).

    Raises:
        TypeError, ValueError: a scene that is not the trajectory's, a bad row; ValueError: no
            trackable pulse.
    """
    scene = _scene("pulse", traj, scene)
    row = check_row("pulse", row, scene)
    p = scene.params
    track = profiles.track_pulse(traj, row=row, time_scale=p.time_scale)
    return {
        f"c_row{row}": float(track.c),
        f"W_row{row}": float(np.median(track.width)),
        f"A_row{row}": float(np.median(track.amplitude)),
    }


def maxima(
    traj: Trajectory, scene: Scene | None = None, *, squares: list[int], row: int = 2
) -> Values:
    """U^max, V^max; the reflection cut-off needs the pulse speed, from :func:`pulse`'s fits,
    and without a trackable pulse the whole record is used (as Fig. 4 does).

    Raises:
        TypeError, ValueError: a scene that is not the trajectory's, bad squares or row.
    """
    scene = _scene("maxima", traj, scene)
    squares = check_squares("maxima", squares, scene)
    row = check_row("maxima", row, scene)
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
    traj: Trajectory,
    scene: Scene | None = None,
    *,
    square: int,
    row: int = 2,
    fraction: float = 0.5,
) -> Values:
    """When u at ``square`` first reaches ``fraction`` of the driven column's peak (ms).

    Raises:
        TypeError, ValueError: a scene that is not the trajectory's, a bad square or row.
    """
    scene = _scene("arrival", traj, scene)
    square = check_square("arrival", square, scene)
    row = check_row("arrival", row, scene)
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


def lateral(traj: Trajectory, scene: Scene | None = None) -> Values:
    """The largest |v| of any square, mm.

    Raises:
        TypeError, ValueError: a scene that is not the trajectory's.
    """
    _scene("lateral", traj, scene)
    return {"lateral_max_mm": float(np.abs(traj.v).max()) * 1e3}


def energy_drift(traj: Trajectory, scene: Scene | None = None, *, quiet: float = 1e-6) -> Values:
    """The relative energy drift once the drive is quiet (see the module docstring).

    Raises:
        TypeError, ValueError: a scene that is not the trajectory's; ValueError: no energy
            recorded.
    """
    scene = _scene("energy_drift", traj, scene)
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
    scene: Scene | None = None,
    *,
    set: dict[str, Any] | None = None,  # the spec's word for scene overrides
    model: dict[str, Any] | None = None,
    row: int = 2,
) -> Values:
    """The difference from a reference variant of the same run (see the module docstring).

    Raises:
        TypeError, ValueError: a scene that is not the trajectory's, a bad row, bad overrides
            or settings.
    """
    scene = _scene("diff", traj, scene)
    row = check_row("diff", row, scene)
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
    try:  # a spec's value of the wrong type is a bad value of the spec: ValueError
        if "row" in m.params:
            check_row(name, params.get("row", 2), scene)
        if "squares" in params:
            check_squares(name, params["squares"], scene)
        if "square" in params:
            check_square(name, params["square"], scene)
    except TypeError as exc:
        raise ValueError(str(exc)) from None
    if name == "energy_drift" and "energy" not in scene.run.fields:
        raise ValueError("metric energy_drift needs run.fields to include 'energy'")
    if name == "diff":
        if "set" in params:
            scene.with_overrides(params["set"])
        if "model" in params:
            Settings.from_dict(params["model"])


def compute(spec: dict[str, Any], traj: Trajectory, scene: Scene | None = None) -> Values:
    """The columns of one metric for one run (``scene``: the trajectory's, or None: from its
    meta)."""
    params = {k: v for k, v in spec.items() if k != "name"}
    return METRICS[spec["name"]].fn(traj, scene, **params)


def columns(spec: dict[str, Any]) -> list[str]:
    """The column names a metric writes."""
    return METRICS[spec["name"]].columns(spec)
