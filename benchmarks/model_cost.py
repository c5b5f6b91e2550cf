"""What a run costs with each model: the measurements the size guard's laws are fitted to.

``evs.models.runs.cost`` estimates a run's time, memory and output before it starts, from
laws in the number of squares n (the chain: its columns) kept in each model's row of
``evs.models.runs.MODELS``. This script measures them, on the 6x40 sample resized (engine and
lattice: 6x40, 12x80, 24x80, 24x160) and on ``chain_40`` lengthened (chain: 40, 160, 640,
2560 columns), each with the scene's own drive and 20 ms record at 3 kHz, through
``runs.simulate`` (one warm-up run first: MuJoCo's compile and numba's cache load are not
what is measured):

* engine, each integrator at the auto timestep: stepping seconds per step (``meta["wall_s"] /
  meta["steps"]``);
* lattice: the compiled RK4 at T_rec/8, stepping seconds per step; the solve_ivp methods at
  their default tolerances (rtol 1e-10, atol 1e-14): stepping seconds per right-hand side
  evaluation (``wall_s / nfev``) with DOP853, and evaluations per unit of normalised time
  T = t / sqrt(m/k) with DOP853 (every size), RK45 and RK23 (6x40), DOP853 at rtol 1e-7
  (6x40: how the count follows the tolerance); the setup (``LatticeODE``, without numba's
  compile);
* chain, DOP853 at its defaults (rtol 1e-10, atol 1e-12): seconds per evaluation and
  evaluations per T;
* every model: the seconds per record of what follows the stepping (the records' conversion
  and ``physical_limits``: the call's wall time less build and stepping), fitted to runs at
  30 kHz (601 records: engine and lattice RK4 at 6x40 and 24x160, chain at 40 and 2560
  columns) and to the large runs below, and the size of the saved Trajectory file;
* lattice and chain, in a separate pass: the peak of the memory numpy allocates during the
  call (``tracemalloc``), against the estimate;
* the issue's 200x2000 lattice (DOP853 and RK4) and a chain of as many squares (200000
  columns), over 1 ms: the seconds per step and per evaluation where the state no longer fits
  in the caches (the laws would otherwise be extrapolated 100-fold).

Each time is the median of ``--repeats`` calls, with one BLAS thread (below). Every law is
``a + b n`` seconds (a cost per call and one per square; :func:`fit`: the line through the
smallest and the largest size measured). Writes
``benchmarks/results/model_cost.json`` with the fitted laws; ``tests/system/test_failures_input.py``
fits them again from its measurements. Run::

    .venv/bin/python benchmarks/model_cost.py [--repeats 5]
    .venv/bin/python benchmarks/model_cost.py --fit benchmarks/results/model_cost.json
"""

from __future__ import annotations

import os

# One BLAS thread: solve_ivp's numpy work on the state (DOP853's stages) would otherwise use both
# cores, and on this shared machine that ran up to 8 times slower and as erratic (DOP853 at
# 3840 squares: 1.6 to 1.8 ms an evaluation with two threads next to other processes, 0.21 ms
# with one). Set before numpy is imported.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import datetime  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
import tracemalloc  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

OUT = Path(__file__).with_name("results") / "model_cost.json"
LATTICE_SIZES = ((6, 40), (12, 80), (24, 80), (24, 160))
CHAIN_COLUMNS = (40, 160, 640, 2560)
INTEGRATORS = ("RK4", "Euler", "implicitfast", "mujoco-RK4")
# The lattice (and chain) of the 181 s run, measured over LARGE_MS only: per step and
# per evaluation.
LARGE = (200, 2000)
LARGE_N = LARGE[0] * LARGE[1]
LARGE_MS = 1.0
# The records' cost (per record, after the stepping) is fitted to runs recording at this rate,
# 601 records in 20 ms, where it is well above the timing's noise.
RECORDS_HZ = 30000.0
RECORDS_RECORDS = 601


# The scene each model's sizes are made from; a size is (rows, columns), or the chain's columns.
BASE = {"engine": "sample_6x40", "lattice": "sample_6x40", "chain": "chain_40"}


def _scene(model: str, size: int | tuple[int, int], over: dict | None = None):
    from evs.models.runs import load_scene

    rows, cols = size if isinstance(size, tuple) else (None, size)
    shape = {"lattice.columns": cols} | ({"lattice.rows": rows} if rows else {})
    return load_scene(BASE[model], shape | (over or {}))


def _measure(scene, settings: dict, repeats: int) -> dict:
    """Median wall time of ``runs.simulate``, its meta's build and stepping times, the file."""
    from evs.models import runs

    runs.simulate(scene, **settings)  # warm-up: compile, caches
    totals, builds, walls, traj = [], [], [], None
    for _ in range(repeats):
        t = time.perf_counter()
        traj = runs.simulate(scene, **settings)
        totals.append(time.perf_counter() - t)
        m = traj.meta
        builds.append(float(m["build_s"]) - float(m.get("compile_s") or 0.0))
        walls.append(float(m["wall_s"]))
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "t.npz"
        traj.save(path)
        file_bytes = path.stat().st_size
    m = traj.meta
    nrec = len(traj.t)
    total, build, wall = (statistics.median(x) for x in (totals, builds, walls))
    p = scene.params
    return {
        "model": m["model"],
        "method": m["method"],
        "rows": scene.rows,
        "columns": scene.columns,
        "squares": scene.rows * scene.columns,
        "records": nrec,
        "duration_s": scene.run.duration,
        "T": scene.run.duration / p.time_scale,
        "timestep_s": m["timestep"],
        "steps": m["steps"],
        "nfev": m["nfev"],
        "rtol": m["rtol"],
        "total_s": total,
        "build_s": build,
        "wall_s": wall,
        "record_s": max(total - build - wall, 0.0) / nrec,
        "repeats_total_s": totals,
        "file_bytes": file_bytes,
    }


def _traced(scene, settings: dict) -> dict:
    """Peak numpy/Python memory of one ``runs.simulate`` call, and the estimate of it."""
    from evs.models import runs

    runs.simulate(scene, **settings)  # warm-up outside the trace
    tracemalloc.start()
    try:
        runs.simulate(scene, **settings)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    return {"peak_traced_bytes": peak}


def _law(n, y) -> tuple[float, float]:
    """``(a, b)`` of ``y = a + b n``: the line through the measured points of the smallest and
    the largest n, to 3 digits (a, the cost per call, at least 0: else the line through 0 and
    the largest). The largest n sets the cost per square, where the state no longer fits in
    the caches and a step costs more per square than at small n (a DOP853 evaluation: 4.8e-8 s
    a square at 3840 squares, 8.8e-8 at 400000), so that a large run is not underestimated."""
    n, y = np.asarray(n, float), np.asarray(y, float)
    lo, hi = int(np.argmin(n)), int(np.argmax(n))
    b = (y[hi] - y[lo]) / (n[hi] - n[lo])
    a = y[lo] - b * n[lo]
    if a < 0:
        a, b = 0.0, y[hi] / n[hi]
    return float(f"{a:.3g}"), float(f"{b:.3g}")


def fit(doc: dict) -> dict:
    """The laws of ``evs.models.runs.MODELS`` from the measurements (what the test refits)."""
    runs_ = doc["runs"]

    def sel(model, method=None, rtol=None):
        return [
            r
            for r in runs_
            if r["model"] == model
            and method in (None, r["method"])
            and (rtol is None or r["rtol"] == rtol)
        ]

    out = {}
    for integ in INTEGRATORS:
        rs = sel("engine", integ)
        out[f"engine {integ}"] = _law(
            [r["squares"] for r in rs], [r["wall_s"] / r["steps"] for r in rs]
        )
    for model in ("engine", "lattice", "chain"):
        rs = [r for r in sel(model) if r["records"] == RECORDS_RECORDS or r["squares"] == LARGE_N]
        out[f"{model} record"] = _law([r["squares"] for r in rs], [r["record_s"] for r in rs])
    rs = sel("lattice", "RK4")
    out["lattice RK4"] = _law([r["squares"] for r in rs], [r["wall_s"] / r["steps"] for r in rs])
    rs = sel("lattice", "DOP853", 1e-10)
    out["lattice evaluation"] = _law(
        [r["squares"] for r in rs], [r["wall_s"] / r["nfev"] for r in rs]
    )
    for method in ("DOP853", "RK45", "RK23"):
        rs = [r for r in sel("lattice", method, 1e-10) if r["records"] == 61]  # 20 ms, 3 kHz
        out[f"lattice evaluations_per_T {method}"] = float(
            f"{statistics.median(r['nfev'] / r['T'] for r in rs):.3g}"
        )
    rs = sel("chain", "DOP853")
    out["chain evaluation"] = _law(
        [r["columns"] for r in rs], [r["wall_s"] / r["nfev"] for r in rs]
    )
    rs = [r for r in rs if r["records"] == 61]
    out["chain evaluations_per_T DOP853"] = float(
        f"{statistics.median(r['nfev'] / r['T'] for r in rs):.3g}"
    )
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--out", type=Path, default=OUT)
    ap.add_argument(
        "--fit", type=Path, help="measure nothing: fit this JSON's runs again and write its laws"
    )
    args = ap.parse_args(argv)
    if args.fit:
        doc = json.loads(args.fit.read_text())
        doc["laws"] = fit(doc)
        args.fit.write_text(json.dumps(doc, indent=1) + "\n")
        print(json.dumps(doc["laws"], indent=1))
        return 0
    runs_out = []

    def run(model, size, settings, over=None, traced=False):
        scene = _scene(model, size, over)
        settings = {"model": model, **settings, "force": True}  # measured, never refused
        res = _measure(scene, settings, args.repeats)
        if traced:
            res |= _traced(scene, settings)
        print(json.dumps({k: res[k] for k in ("model", "method", "squares", "total_s")}))
        runs_out.append(res)

    for size in LATTICE_SIZES:
        for integ in INTEGRATORS:
            run("engine", size, {"method": integ})
        run("lattice", size, {"method": "RK4", "timestep": "T_rec/8"}, traced=True)
        run("lattice", size, {}, traced=True)  # DOP853, the default
    for method in ("RK45", "RK23"):
        run("lattice", LATTICE_SIZES[0], {"method": method})
    run("lattice", LATTICE_SIZES[0], {"rtol": 1e-7})
    for cols in CHAIN_COLUMNS:
        run("chain", cols, {}, traced=True)
    # the 200 x 2000 lattice (and a chain of as many squares), over 1 ms: the cost of a
    # step or an evaluation where the state no longer fits in the caches
    short = {"run.duration_ms": LARGE_MS}
    run("lattice", LARGE, {}, short)
    run("lattice", LARGE, {"method": "RK4", "timestep": "T_rec/8"}, short)
    run("chain", LARGE[0] * LARGE[1] // 2, {}, short)
    fine = {"run.record_rate_hz": RECORDS_HZ}  # the records' own cost, measured apart
    for size in (LATTICE_SIZES[0], LATTICE_SIZES[-1]):
        run("engine", size, {}, fine)
        run("lattice", size, {"method": "RK4", "timestep": "T_rec/2"}, fine)
    for cols in (CHAIN_COLUMNS[0], CHAIN_COLUMNS[-1]):
        run("chain", cols, {}, fine)

    import mujoco
    import numba
    import scipy

    doc = {
        "command": " ".join([Path(sys.executable).name, *sys.argv]),
        "date": datetime.datetime.now().isoformat(timespec="seconds"),
        "machine": {
            "platform": platform.platform(),
            "cpus": os.cpu_count(),
            "blas_threads": os.environ["OPENBLAS_NUM_THREADS"],
        },
        "versions": {
            "python": platform.python_version(),
            "numpy": np.__version__,
            "scipy": scipy.__version__,
            "mujoco": mujoco.__version__,
            "numba": numba.__version__,
        },
        "repeats": args.repeats,
        "runs": runs_out,
    }
    doc["laws"] = fit(doc)
    args.out.write_text(json.dumps(doc, indent=1) + "\n")
    print(json.dumps(doc["laws"], indent=1))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
