"""Runs at scale: sweep throughput, worker scaling, compile-once setup, and Fig. 4 before/after.

    python benchmarks/sweep.py [--quick] [--before COMMIT]

writes ``benchmarks/results/sweep.json``. In one run, on this machine:

1. 1000 impacts on the 6x40 sample (``analysis/sweeps/impacts_engine.toml``, engine RK4)
   and the same grid with the lattice fast path (``impacts_lattice.toml``, numba RK4), each with
   1 and with 2 workers: wall time, runs/s, the scaling 1 -> 2.
2. Accuracy: a seeded sample of the runs against converged references (lattice ODE, DOP853,
   rtol 1e-11), error ``max |u - u_ref| / max |u_ref|``.
3. The engine's per-run floor: ``mj_forward`` time x 4 stages x steps.
4. Setup against stepping for a repeated 6x40 engine run (compile once).
5. Whole-process time of ``evs run sample_6x40 --model lattice`` at error <= 1e-6.
6. ``evs figure fig4`` from a cold cache, whole process, with this tree and (``--before``) with
   an earlier commit checked out in a temporary git worktree.

``--quick`` runs 100 impacts instead of 1000 (a smoke test of the script).

``--only overheads [--before COMMIT]`` measures the three overhead ratios (below) alone, into
the existing JSON's ``overheads`` (``--before``: also with that commit's code, in a temporary git
worktree, in the same run; about 2 minutes for each tree on this 2-core machine):

a. a warm lattice run, ``simulate(sample_6x40, model="lattice", method="RK4",
   timestep="T_rec/8")``: the whole call against its compiled loop (``meta["wall_s"]``), medians
   of 21 warm calls (target <= 1.15), and what the call spends outside the loop, part by part;
b. the lattice sweep (1000 impacts) on 1 and on 2 workers: the scaling (target >= 1.85), and,
   where the tree batches runs, the same on 2 workers one run at a time; 3 rounds in turn,
   medians; also the scaling the CPU seconds allow (2 x those of 1 worker over those of 2),
   and the scaling over the machine's capacity measured around it in the same round
   (:func:`capacity`: a fixed CPU-bound job alone and as two at once, 2.0 on two free cores:
   the raw scaling / capacity x 2 is what the pool achieves of what the machine could give),
   and the pool's overhead per run apart from the runs;
c. the engine sweep (1000 impacts) on 2 workers against MuJoCo's floor, ``mj_forward`` x 4
   stages x steps x runs / 2 (target <= 1.25; the floor measured before and after it), and 20
   single runs in this process, each against the floor measured right after it (median), and
   the Python between the mj_forward calls alone (10 runs with mj_forward a no-op).

A rerun keeps the earlier results under ``overheads_earlier``, newest first. The machine's
load (``os.getloadavg()``) is recorded before and after each part: on a machine
shared with other work the wall-time ratios move by tens of percent.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import mujoco
import numpy as np

from evs.analysis import sweep
from evs.analysis.metrics import relative
from evs.mjcf_gen.files import atomic_write_text
from evs.models import engine
from evs.models.runs import load_scene, simulate
from evs.models.trajectory import versions

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))  # the temporary-worktree helper is the tests' (tests/worktree.py)
from tests.worktree import importable, worktree  # noqa: E402

SPECS = ROOT / "analysis" / "sweeps"
OUT = ROOT / "benchmarks" / "results" / "sweep.json"
# the lattice fast path at error <= 1e-6 (benchmarks/lattice_fast.py picks it)
FAST_1E6 = ["--model", "lattice", "--method", "RK4", "--timestep", str(1 / 3000 / 8)]


def _spec(name: str, quick: bool) -> sweep.Spec:
    spec = sweep.load_spec(SPECS / name)
    if quick:
        spec.runs = spec.runs[::10]
    return spec


def throughput(name: str, quick: bool, tmp: Path) -> dict:
    out = {}
    for workers in (1, 2):
        spec = _spec(name, quick)
        res = sweep.run_sweep(spec, tmp / f"{name}-{workers}", workers=workers, progress=False)
        assert res.failed == 0, f"{name}: {res.failed} runs failed"
        per_run = res.table["wall_s"]
        out[f"workers_{workers}"] = {
            "runs": res.done,
            "wall_s": res.wall_s,
            "runs_per_s": res.runs_per_s,
            "median_run_s": float(np.median(per_run)),
        }
        print(f"{name}: {workers} worker(s): {res.done} runs in {res.wall_s:.1f} s", flush=True)
    out["scaling_1_to_2"] = out["workers_2"]["runs_per_s"] / out["workers_1"]["runs_per_s"]
    if not quick:  # the README's sweep plot is drawn from this table
        table = OUT.parent / f"sweep_{Path(name).stem}.csv"
        atomic_write_text(table, (tmp / f"{name}-2" / "results.csv").read_text())
        out["results_csv"] = str(table.relative_to(ROOT))
    return out


def accuracy(name: str, n: int, seed: int = 20171) -> dict:
    """Errors of ``n`` runs of the spec (seeded choice) against converged references."""
    spec = sweep.load_spec(SPECS / name)
    rng = np.random.default_rng(seed)
    picks = sorted(rng.choice(len(spec.runs), size=n, replace=False).tolist())
    errors = []
    for i in picks:
        run = spec.runs[i]
        ref = simulate(run.scene, model="lattice", rtol=1e-11, atol=1e-15)
        errors.append(relative(simulate(run.scene, settings=spec.settings).u, ref.u))
    return {
        "runs": picks,
        "values": [spec.runs[i].values for i in picks],
        "errors": errors,
        "max_error": max(errors),
        "reference": "lattice DOP853, rtol 1e-11, atol 1e-15",
        "seed": seed,
    }


def floor(name: str) -> dict:
    """MuJoCo's own cost of one run: mj_forward time x stages x steps."""
    spec = sweep.load_spec(SPECS / name)
    scene = spec.runs[0].scene
    eng = engine.Engine.load(scene, timestep=spec.settings.timestep)
    m, d = eng.model, eng.data
    times = []
    for _ in range(7):
        t = time.perf_counter()
        for _ in range(200):
            mujoco.mj_forward(m, d)
        times.append((time.perf_counter() - t) / 200)
    steps = round(scene.run.duration / eng.timestep)
    fwd = statistics.median(times)
    return {"mj_forward_s": fwd, "stages": 4, "steps": steps, "floor_s": fwd * 4 * steps}


# ---- the Python around the compiled loops and the sweeps ---------------------------------------
WARM_LATTICE = {"model": "lattice", "method": "RK4", "timestep": "T_rec/8"}


def _load() -> list[float]:
    return [round(x, 2) for x in os.getloadavg()]


def _median_ms(f, repeats: int) -> float:
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return statistics.median(times) * 1e3


def warm_lattice(repeats: int = 21) -> dict:
    """(a) The whole warm ``simulate`` call against its compiled loop, and its parts."""
    from evs.mjcf_gen.limits import physical_limits
    from evs.models.lattice_ode import LatticeODE
    from evs.models.runs import Settings, check
    from evs.models.scene_drive import drive_reach

    scene = load_scene("sample_6x40")
    for _ in range(3):  # numba's cache loaded, omega_max computed
        simulate(scene, **WARM_LATTICE)
    whole, loop = [], []
    for _ in range(repeats):
        t = time.perf_counter()
        traj = simulate(scene, **WARM_LATTICE)
        whole.append(time.perf_counter() - t)
        loop.append(traj.meta["wall_s"])
    ode = LatticeODE(scene)
    t, states, meta = ode.integrate(method="RK4", timestep="T_rec/8")
    parts = {
        "check_and_cost": _median_ms(lambda: check(scene, Settings(**WARM_LATTICE)), repeats),
        "drive_reach": _median_ms(lambda: drive_reach(scene), repeats),
        "LatticeODE": _median_ms(lambda: LatticeODE(scene), repeats),
        "trajectory": _median_ms(lambda: ode.trajectory(t, states, meta), repeats),
        "physical_limits": _median_ms(
            lambda: physical_limits(scene, traj.t, traj.u, traj.v, traj.theta), repeats
        ),
    }
    if hasattr(ode, "_diverged"):
        parts["divergence_check"] = _median_ms(lambda: ode._diverged(t, states), repeats)
    w, lp = statistics.median(whole), statistics.median(loop)
    return {
        "call": "simulate(load_scene('sample_6x40'), model='lattice', method='RK4', "
        "timestep='T_rec/8')",
        "repeats": repeats,
        "whole_ms": w * 1e3,
        "loop_ms": lp * 1e3,
        "ratio": w / lp,
        "ratio_per_call_median": statistics.median(a / b for a, b in zip(whole, loop, strict=True)),
        "target": 1.15,
        "outside_loop_ms": (w - lp) * 1e3,
        "parts_ms": parts,
    }


def _cpu_s() -> tuple[float, float]:
    """CPU seconds (user + system) of this process and of its children that have ended."""
    me, kids = (
        resource.getrusage(resource.RUSAGE_SELF),
        resource.getrusage(resource.RUSAGE_CHILDREN),
    )
    return me.ru_utime + me.ru_stime, kids.ru_utime + kids.ru_stime


def _sweep_run(name: str, workers: int, tmp: Path, tag: str = "") -> dict:
    """One sweep of the spec: wall time, and the CPU time of the driver and of its workers
    (ended when the sweep returns), which the other work on a shared machine does not change."""
    spec = _spec(name, False)
    cpu0 = _cpu_s()
    res = sweep.run_sweep(spec, tmp / f"{name}-{workers}{tag}", workers=workers, progress=False)
    cpu1 = _cpu_s()
    assert res.failed == 0, f"{name}: {res.failed} runs failed"
    print(f"{name}: {workers} worker(s){tag}: {res.done} runs in {res.wall_s:.2f} s", flush=True)
    return {
        "runs": res.done,
        "wall_s": res.wall_s,
        "runs_per_s": res.runs_per_s,
        "median_run_s": float(np.median(res.table["wall_s"])),
        "cpu_driver_s": cpu1[0] - cpu0[0],
        "cpu_workers_s": cpu1[1] - cpu0[1],
    }


def _cpu_scaling(one: dict, two: dict) -> float:
    """The scaling 1 -> 2 workers that the CPU time allows: 2 x the CPU seconds of the one
    worker sweep over those of the two worker sweep (driver and workers), what the wall times
    would give on two cores free of other work, the tail and the start left out."""
    return (
        2
        * (one["cpu_driver_s"] + one["cpu_workers_s"])
        / (two["cpu_driver_s"] + two["cpu_workers_s"])
    )


def _burn(seconds: float) -> float:
    """A fixed CPU-bound job (a numpy loop that fits in cache), about ``seconds`` long on one
    free core of this machine: its own wall time, s."""
    x = np.linspace(0.0, 1.0, 4096)
    t = time.perf_counter()
    for _ in range(int(seconds * 6000)):
        x = np.sin(x) * 0.999 + 0.001
    return time.perf_counter() - t


def capacity(seconds: float = 1.0, repeats: int = 3) -> dict:
    """The machine's capacity for two CPU-bound processes, measured now: the same fixed job
    alone and as two at once (two worker processes), ``2 t_alone / t_two``: 2.0 on two free
    cores, less while other work runs. The median of ``repeats`` rounds, each its pair."""
    import concurrent.futures as cf

    with cf.ProcessPoolExecutor(2) as pool:
        list(pool.map(_burn, [0.05, 0.05]))  # the workers started
        rounds = []
        for _ in range(repeats):
            alone = pool.submit(_burn, seconds).result()
            t = time.perf_counter()
            list(pool.map(_burn, [seconds, seconds]))
            two = time.perf_counter() - t
            rounds.append({"alone_s": alone, "two_s": two, "capacity": 2 * alone / two})
    return {
        "job": f"numpy sin loop, ~{seconds:g} s on a free core",
        "rounds": rounds,
        "capacity": statistics.median(r["capacity"] for r in rounds),
        "load": _load(),
    }


def lattice_scaling(tmp: Path, repeats: int = 3) -> dict:
    """(b) The lattice sweep on 1 and 2 workers (and, where this tree batches runs, 2 workers
    one run at a time), ``repeats`` times in turn: the scalings of each round and their
    medians (other work on a shared machine comes and goes between rounds)."""
    from evs.analysis import results_file

    name = "impacts_lattice.toml"
    batches = hasattr(results_file, "BATCH_S")  # this tree batches runs
    out: dict = {"load_before": _load(), "repeats": repeats, "rounds": []}
    for k in range(repeats):
        cap = capacity()
        rnd = {"workers_1": _sweep_run(name, 1, tmp, f"-{k}"), "load": _load()}
        rnd["workers_2"] = _sweep_run(name, 2, tmp, f"-{k}")
        rnd["capacity"] = statistics.median([cap["capacity"], capacity()["capacity"]])
        if batches:
            batch_s = results_file.BATCH_S
            results_file.BATCH_S = 0.0
            try:
                rnd["workers_2_one_run_at_a_time"] = _sweep_run(name, 2, tmp, f"-{k}-unbatched")
            finally:
                results_file.BATCH_S = batch_s
        one = rnd["workers_1"]
        for key in ("workers_2", "workers_2_one_run_at_a_time"):
            if key in rnd:
                tag = key.removeprefix("workers_2")
                rnd[f"scaling_1_to_2{tag}"] = one["wall_s"] / rnd[key]["wall_s"]
                rnd[f"scaling_from_cpu_time{tag}"] = _cpu_scaling(one, rnd[key])
                # the scaling over what the machine could give two processes just then
                rnd[f"scaling_over_capacity{tag}"] = (
                    rnd[f"scaling_1_to_2{tag}"] / rnd["capacity"] * 2.0
                )
        # what the pool adds to each run, apart from the runs themselves: the sweep's wall
        # time x workers less the runs' own (each run's wall_s), per run
        for key, workers in (("workers_1", 1), ("workers_2", 2)):
            r = rnd[key]
            r["overhead_per_run_ms"] = (
                (r["wall_s"] * workers - r["median_run_s"] * r["runs"]) / r["runs"] * 1e3
            )
        out["rounds"].append(rnd)
    for key in (
        "scaling_1_to_2",
        "scaling_from_cpu_time",
        "scaling_over_capacity",
        "capacity",
        "scaling_1_to_2_one_run_at_a_time",
        "scaling_from_cpu_time_one_run_at_a_time",
        "scaling_over_capacity_one_run_at_a_time",
    ):
        if key in out["rounds"][0]:
            out[key] = statistics.median(r[key] for r in out["rounds"])
    if batches:
        out["batch_s"] = results_file.BATCH_S
    out["target"] = 1.85
    out["load_after"] = _load()
    return out


def _mj_forward_s(model, data, calls: int = 100) -> float:
    t = time.perf_counter()
    for _ in range(calls):
        mujoco.mj_forward(model, data)
    return (time.perf_counter() - t) / calls


def engine_floor_ratio(tmp: Path, single: int = 20) -> dict:
    """(c) The engine sweep on 2 workers against the floor, and single runs here, each against
    the floor measured right after it (the pairs' median: load that comes and goes hits both)."""
    name = "impacts_engine.toml"
    out: dict = {"load_before": _load()}
    spec = sweep.load_spec(SPECS / name)
    tasks = [(r, spec.settings, spec.metrics, None) for r in spec.runs[:single]]
    sweep.run_one(tasks[0])  # the structure compiled
    eng = engine.Engine.load(spec.runs[0].scene, timestep=spec.settings.timestep)
    m, d = eng.model, eng.data  # (the structure every run of the spec shares)
    steps = round(spec.runs[0].scene.run.duration / eng.timestep)
    runs, fwds = [], []
    for task in tasks:
        t = time.perf_counter()
        sweep.run_one(task)
        runs.append(time.perf_counter() - t)
        fwds.append(_mj_forward_s(m, d))
    ratios = [r / (f * 4 * steps) for r, f in zip(runs, fwds, strict=True)]
    # the Python between the mj_forward calls alone: a run's loop with mj_forward a no-op (its
    # records meaningless, its time what the loop adds to the floor; load changes it little)
    forward, python = mujoco.mj_forward, []
    mujoco.mj_forward = lambda model, data: None
    try:
        for task in tasks[:10]:
            traj = engine.simulate(task[0].scene, timestep=spec.settings.timestep)
            python.append(traj.meta["wall_s"])
    finally:
        mujoco.mj_forward = forward
    out["single"] = {
        "runs": single,
        "median_run_s": statistics.median(runs),
        "median_mj_forward_s": statistics.median(fwds),
        "steps": steps,
        "ratio": statistics.median(ratios),
        "ratios": ratios,
        "python_between_mj_forward_s": statistics.median(python),
        "python_over_floor": statistics.median(python) / (statistics.median(fwds) * 4 * steps),
    }
    before = floor(name)
    out["workers_2"] = _sweep_run(name, 2, tmp)
    after = floor(name)
    floor_s = statistics.median([before["floor_s"], after["floor_s"]])
    runs_n = out["workers_2"]["runs"]
    sweep_floor = floor_s * runs_n / 2
    out["floor"] = after | {
        "floor_s": floor_s,
        "floor_before_after_s": [before["floor_s"], after["floor_s"]],
        "sweep_floor_s": sweep_floor,
        "runs": runs_n,
        "workers": 2,
    }
    out["ratio"] = out["workers_2"]["wall_s"] / sweep_floor
    # the same from the CPU seconds of driver and workers, over 2 x the floor of the sweep
    w2 = out["workers_2"]
    out["ratio_from_cpu_time"] = (w2["cpu_driver_s"] + w2["cpu_workers_s"]) / (2 * sweep_floor)
    out["target"] = 1.25
    out["load_after"] = _load()
    return out


def overheads(tmp: Path) -> dict:
    """The three overhead ratios (the module docstring), in one run."""
    res = {"machine": {"cpus": os.cpu_count()}, "commit": _commit("HEAD")}
    res["warm_lattice"] = warm_lattice() | {"load": _load()}
    res["lattice_sweep"] = lattice_scaling(tmp)
    res["engine_sweep"] = engine_floor_ratio(tmp)
    return res


def overheads_before(tmp: Path, before: str) -> dict:
    """:func:`overheads` with ``before``'s code (a temporary git worktree on PYTHONPATH), in a
    subprocess."""
    with worktree(before, tmp / "before-overheads") as tree:
        _, pythonpath = importable(tree, tmp)
        out = tmp / "before-overheads.json"
        env = os.environ | {"PYTHONPATH": str(pythonpath)}
        cmd = [sys.executable, __file__, "--only", "overheads", "--out", str(out)]
        subprocess.run(cmd, check=True, env=env, cwd=tree)
        res = json.loads(out.read_text())["overheads"]["after"]
        res["commit"] = _commit(before)
        return res


def setup_vs_stepping(repeats: int = 9) -> dict:
    """A repeated 6x40 engine run (the drive changes each time): build_s against wall_s."""
    base = load_scene("sample_6x40", {"drive.t0_ms": "auto"})
    simulate(base)  # compile the structure once
    build, wall = [], []
    for k in range(repeats):
        traj = simulate(base.with_overrides({"drive.u_max_mm": 3.0 + 0.1 * k}))
        assert not traj.meta["compiled"]
        build.append(traj.meta["build_s"])
        wall.append(traj.meta["wall_s"])
    b, w = statistics.median(build), statistics.median(wall)
    return {"build_s": b, "wall_s": w, "setup_fraction": b / w, "repeats": repeats}


def _process(
    cmd: list[str], env: dict | None = None, repeats: int = 1, cwd: Path | None = None
) -> float:
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True, env=env, cwd=cwd)
        times.append(time.perf_counter() - t)
    return statistics.median(times)


def whole_process(tmp: Path) -> dict:
    evs = [sys.executable, "-m", "evs.analysis.cli"]
    out = tmp / "x.npz"
    cmd = [*evs, "run", "sample_6x40", *FAST_1E6, "--out", str(out), "--quiet"]
    _process(cmd)  # numba's cache filled
    wall = _process(cmd, repeats=5)
    from evs.models.trajectory import Trajectory

    traj = Trajectory.load(out)
    scene = load_scene("sample_6x40")
    ref = simulate(scene, model="lattice", rtol=1e-11, atol=1e-15)
    return {
        "command": " ".join(["evs", *cmd[3:]]),
        "wall_s": wall,
        "error": relative(traj.u, ref.u),
        "stepping_s": traj.meta["wall_s"],
    }


def fig4(tmp: Path, before: str | None) -> dict:
    def timed(tree: Path, tag: str) -> float:
        module, pythonpath = importable(tree, tmp)
        env = os.environ | {"PYTHONPATH": str(pythonpath), "EVS_CACHE": str(tmp / f"cache-{tag}")}
        cmd = [sys.executable, "-m", module, "figure", "fig4", "--out", str(tmp / tag)]
        return _process(cmd, env=env, cwd=tree)

    out = {"after_s": timed(ROOT, "after"), "after_commit": _commit("HEAD")}
    if before:
        with worktree(before, tmp / "before") as tree:
            out["before_s"] = timed(tree, "before")
            out["before_commit"] = _commit(before)
    return out


def _ratios(part: dict) -> dict:
    """The three ratios of :func:`overheads` results (after, and before where measured)."""
    out = {}
    for when in ("before", "after"):
        if when in part:
            r = part[when]
            out[when] = {
                "warm_lattice_ratio": r["warm_lattice"]["ratio"],
                "lattice_scaling_1_to_2": r["lattice_sweep"]["scaling_1_to_2"],
                "lattice_scaling_from_cpu_time": r["lattice_sweep"]["scaling_from_cpu_time"],
                "engine_sweep_over_floor": r["engine_sweep"]["ratio"],
                "engine_single_run_over_floor": r["engine_sweep"]["single"]["ratio"],
                "engine_python_over_floor": r["engine_sweep"]["single"].get("python_over_floor"),
            }
    return out


def _commit(ref: str) -> str:
    return subprocess.run(
        ["git", "-C", str(ROOT), "rev-parse", "--short", ref], capture_output=True, text=True
    ).stdout.strip()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="100 impacts instead of 1000")
    ap.add_argument("--before", help="commit to time `evs figure fig4` on, for comparison")
    ap.add_argument("--out", default=str(OUT))
    ap.add_argument(
        "--only", choices=["fig4", "overheads"], help="rerun one part into the existing JSON"
    )
    args = ap.parse_args()
    res: dict = {
        "command": "python benchmarks/sweep.py"
        + (" --quick" if args.quick else "")
        + (f" --before {args.before}" if args.before else ""),
        "machine": {"cpus": os.cpu_count()},
        "versions": versions(),
    }
    if args.only == "overheads":  # the three ratios, into the existing results
        path = Path(args.out)
        res = json.loads(path.read_text()) if path.exists() else res
        with tempfile.TemporaryDirectory() as d:
            part = {"command": "python benchmarks/sweep.py --only overheads"}
            if args.before:
                part["command"] += f" --before {args.before}"
            part["after"] = overheads(Path(d))
            if args.before:
                part["before"] = overheads_before(Path(d), args.before)
        if "overheads" in res:  # the earlier runs are kept, newest first
            res["overheads_earlier"] = [res["overheads"], *res.get("overheads_earlier", [])]
        res["overheads"] = part
        path.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_text(path, json.dumps(res, indent=2, default=float) + "\n")
        print(json.dumps(_ratios(part), indent=2))
        return
    if args.only == "fig4":  # rerun the Fig. 4 timing alone, into the existing results
        res = json.loads(Path(args.out).read_text())
        with tempfile.TemporaryDirectory() as d:
            res["fig4"] = fig4(Path(d), args.before)
        atomic_write_text(args.out, json.dumps(res, indent=2, default=float) + "\n")
        print(json.dumps(res["fig4"], indent=2))
        return
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        res["engine"] = throughput("impacts_engine.toml", args.quick, tmp)
        res["lattice_fast"] = throughput("impacts_lattice.toml", args.quick, tmp)
        res["engine"]["accuracy"] = accuracy("impacts_engine.toml", 3 if args.quick else 10)
        res["lattice_fast"]["accuracy"] = accuracy("impacts_lattice.toml", 3 if args.quick else 10)
        res["engine"]["floor"] = floor("impacts_engine.toml")
        res["setup"] = setup_vs_stepping()
        res["evs_run_lattice"] = whole_process(tmp)
        res["fig4"] = fig4(tmp, args.before)
    Path(args.out).parent.mkdir(parents=True, exist_ok=True)
    atomic_write_text(args.out, json.dumps(res, indent=2, default=float) + "\n")
    print(json.dumps({k: res[k] for k in ("setup", "evs_run_lattice", "fig4")}, indent=2))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
