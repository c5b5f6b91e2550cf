"""What accuracy costs in time: a work-precision study of every integrator on two scenes.

For a scene, every method runs at several settings (fixed-step engine integrators at several
timesteps; ``solve_ivp`` methods at several tolerances), each timed as the median of
``repeats`` runs in the same process, with model building timed apart from stepping. The error
is ``max |u - u_ref| / max |u_ref|`` over every square and record. The reference is converged:
two references from different models and integrators must agree to ``REFERENCE_AGREEMENT``.

Scenes: ``sample_6x40`` (the full sample, impact (4.10 mm, 1166 mm/s), 20 ms) and
``soliton_chain`` (the chain soliton, A = 0.05). ``evs bench accuracy`` runs it and writes
``benchmarks/results/accuracy_<scene>.json`` and ``out/work_precision_<scene>.png``.
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from evs.analysis.metrics import relative
from evs.models.runs import MODELS, load_scene, simulate
from evs.models.trajectory import Trajectory, versions

REFERENCE_AGREEMENT = 1e-10
TARGETS = (1e-2, 1e-4, 1e-6)
SCENES = ("sample_6x40", "soliton_chain")
RECORD_RATE_HZ = 3000.0  # the camera's rate: every scene is benchmarked recorded at it
# timestep = record period / n (the record period read from the benchmarked scene)
STEPS = {
    "engine RK4": (2, 4, 8, 16, 32),
    "engine mujoco-RK4": (2, 4, 8, 16, 32),
    "engine Euler": (8, 16, 32, 64, 128),
    "engine implicitfast": (8, 16, 32, 64, 128),
    "lattice RK4": (2, 4, 8, 16, 32),  # the compiled fast path (numba)
}
RTOLS = (1e-3, 1e-4, 1e-5, 1e-6, 1e-7)
ODE_METHODS = ("RK45", "DOP853", "LSODA")


@dataclass
class Point:
    method: str  # e.g. "engine RK4", "lattice DOP853", "chain LSODA"
    setting: str  # "dt = ..." or "rtol = ..."
    value: float  # dt (s) or rtol
    error: float
    wall_s: float  # median stepping time
    build_s: float
    repeats: list[float] = field(default_factory=list)


def error(traj: Trajectory, ref: Trajectory) -> float:
    """``max |u - u_ref| / max |u_ref|``; the record times must match."""
    if traj.u.shape != ref.u.shape or np.abs(traj.t - ref.t).max() > 1e-12:
        raise ValueError("trajectories are not recorded at the same times and squares")
    return relative(traj.u, ref.u)


def bench_scene(scene_name: str):
    """The scene as benchmarked: recorded at 3000 Hz (the camera's rate) so that timesteps up
    to the record period can be compared at the same times."""
    return load_scene(scene_name, {"run.record_rate_hz": RECORD_RATE_HZ})


def references(scene_name: str) -> tuple[Trajectory, Trajectory, float]:
    """Two references from different models/integrators and their disagreement."""
    scene = bench_scene(scene_name)
    period = 1.0 / scene.run.record_rate_hz
    if scene_name == "sample_6x40":
        # atol far below the 4e-13 m the error target allows, but not at the rounding of the
        # fast rotation rates (1e-16 there stalls the step-size control: 1.7M evaluations)
        a = simulate(scene, model="lattice", rtol=1e-11, atol=1e-15)
        b = simulate(scene, timestep=period / 128)
    else:
        # U ~ 0.8: 1e-13 << 1e-10; u ~ 8e-3 m: 1e-14 << 1e-10
        a = simulate(scene, model="chain", variant="energy", rtol=1e-12, atol=1e-13)
        b = simulate(scene, model="lattice", rtol=1e-12, atol=1e-14)
    return a, b, error(b, a)


# A setting whose first run takes longer than this is timed once (LSODA on the full sample
# takes ~40 s a run; five would make the study hours long). The JSON lists every repeat.
SLOW_S = 10.0


def _timed(fn: Callable[[], Trajectory], repeats: int) -> tuple[Trajectory, list[float], float]:
    times, build, traj = [], 0.0, None
    for _ in range(repeats):
        traj = fn()
        times.append(float(traj.meta["wall_s"]))
        build = float(traj.meta.get("build_s", 0.0))
        if times[0] > SLOW_S:
            break
    assert traj is not None
    return traj, times, build


def study(
    scene_name: str,
    *,
    repeats: int = 5,
    progress: Callable[[str], None] | None = None,
    methods: tuple[str, ...] | None = None,
) -> dict[str, Any]:
    """Run the study on one scene; returns the JSON-able result."""
    if scene_name not in SCENES:
        raise ValueError(f"unknown scene {scene_name!r}: allowed {', '.join(SCENES)}")
    if repeats < 1:
        raise ValueError(f"repeats = {repeats} is out of range: allowed >= 1")
    say = progress or (lambda _m: None)
    scene = bench_scene(scene_name)
    period = 1.0 / scene.run.record_rate_hz
    t0 = time.perf_counter()
    ref, ref2, agree = references(scene_name)
    say(f"references agree to {agree:.2e} ({time.perf_counter() - t0:.1f} s)")
    if agree > REFERENCE_AGREEMENT:
        raise RuntimeError(f"references disagree by {agree:.2e} > {REFERENCE_AGREEMENT:g}")
    points: list[Point] = []
    for name, ns in STEPS.items():
        model, integ = name.split(" ")
        if methods and name not in methods:
            continue
        for n in ns:
            dt = period / n
            traj, times, build = _timed(
                lambda dt=dt, model=model, integ=integ: simulate(
                    scene, model=model, timestep=dt, method=integ
                ),
                repeats,
            )
            p = Point(
                name,
                f"dt = T_rec/{n} = {dt * 1e6:.3g} us",
                dt,
                error(traj, ref),
                statistics.median(times),
                build,
                times,
            )
            points.append(p)
            say(f"{name:18s} {p.setting:28s} error {p.error:.2e}  {p.wall_s * 1e3:8.1f} ms")
    odes = [("lattice", lambda **kw: simulate(scene, model="lattice", **kw))]
    if scene.physics.lateral == "chain":
        odes.append(("chain", lambda **kw: simulate(scene, model="chain", variant="energy", **kw)))
    scale = float(np.abs(ref.u).max())
    for model, run in odes:
        for meth in ODE_METHODS:
            name = f"{model} {meth}"
            if methods and name not in methods:
                continue
            for rtol in RTOLS:
                # atol in the state's units: the pulse scale times rtol (m for the lattice, a
                # for the chain), so that quiet squares do not force steps on rounding noise
                atol = rtol * scale / MODELS[model].length_unit(scene) * 1e-2
                traj, times, build_s = _timed(
                    lambda rtol=rtol, atol=atol, meth=meth, run=run: run(
                        method=meth, rtol=rtol, atol=atol
                    ),
                    repeats,
                )
                p = Point(
                    name,
                    f"rtol = {rtol:g}",
                    rtol,
                    error(traj, ref),
                    statistics.median(times),
                    build_s,
                    times,
                )
                points.append(p)
                say(f"{name:18s} {p.setting:28s} error {p.error:.2e}  {p.wall_s * 1e3:8.1f} ms")
    orders = {}
    for name in STEPS:
        pts = [p for p in points if p.method == name and 1e-12 < p.error < 0.1]
        if len(pts) >= 3:
            orders[name] = float(
                np.polyfit(np.log([p.value for p in pts]), np.log([p.error for p in pts]), 1)[0]
            )
    return {
        "scene": scene_name,
        "scene_hash": scene.content_hash(),
        "error": "max|u - u_ref| / max|u_ref|",
        "reference": {
            "a": f"{ref.meta['model']} {ref.meta['method']}",
            "b": f"{ref2.meta['model']} {ref2.meta['method']}",
            "agreement": agree,
        },
        "repeats": repeats,
        "points": [p.__dict__ for p in points],
        "order": orders,
        "cheapest": cheapest(points),
        "cheapest_engine": cheapest([p for p in points if p.method.startswith("engine ")]),
        "versions": versions(),
    }


def cheapest(points: list[Point], targets=TARGETS) -> dict[str, dict[str, Any] | None]:
    """For each target error, the fastest (method, setting) that reaches it."""
    out: dict[str, dict[str, Any] | None] = {}
    for eps in targets:
        ok = [p for p in points if p.error <= eps]
        best = min(ok, key=lambda p: p.wall_s) if ok else None
        out[f"{eps:g}"] = (
            None
            if best is None
            else {
                "method": best.method,
                "setting": best.setting,
                "wall_ms": best.wall_s * 1e3,
                "error": best.error,
            }
        )
    return out


def markdown(result: dict[str, Any]) -> str:
    """docs/performance.md's table: to reach error eps use method M at setting s: t ms (and
    the cheapest engine method, the model with every effect)."""
    lines = [
        "| to reach error | use | at | wall time (ms) | cheapest engine method | at | ms |",
        "|---|---|---|---|---|---|---|",
    ]
    engine = result.get("cheapest_engine", {})
    for eps, best in result["cheapest"].items():
        cells = []
        for b in (best, engine.get(eps)):
            cells += (
                ["(none of the settings)", "", ""]
                if b is None
                else [b["method"], b["setting"], f"{b['wall_ms']:.1f}"]
            )
        lines.append(f"| {eps} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def steps_markdown(result: dict[str, Any], duration_s: float = 20e-3) -> str:
    """docs/performance.md's table: steps per second of each fixed-step method at its middle
    timestep."""
    lines = ["| fixed-step method | dt | steps/s | error |", "|---|---|---|---|"]
    for name in STEPS:
        pts = sorted((p for p in result["points"] if p["method"] == name), key=lambda p: p["value"])
        if not pts:
            continue
        p = pts[len(pts) // 2]
        steps_s = duration_s / p["value"] / p["wall_s"]
        lines.append(f"| {name} | {p['value'] * 1e6:.3g} us | {steps_s:.0f} | {p['error']:.1e} |")
    return "\n".join(lines) + "\n"


def order_markdown(result: dict[str, Any]) -> str:
    return ", ".join(f"{m}: {o:.2f}" for m, o in result["order"].items())


def write(result: dict[str, Any], *, results_dir, out_dir) -> tuple[Any, Any]:
    """Write the JSON and the plot; returns their paths."""
    import json
    from pathlib import Path

    from evs.analysis.figures.bench import plot_work_precision
    from evs.analysis.figures.style import save
    from evs.mjcf_gen.files import atomic_write_text, check_writable_dir

    rd = check_writable_dir(Path(results_dir))
    path = atomic_write_text(
        rd / f"accuracy_{result['scene']}.json", json.dumps(result, indent=1, default=float) + "\n"
    )
    png = save(plot_work_precision(result), Path(out_dir), f"work_precision_{result['scene']}")
    return path, png
