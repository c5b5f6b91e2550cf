"""The compiled lattice path against the numpy one, on the full 6x40 sample.

In one run, on ``sample_6x40`` (20 ms, recorded at the scene's 3000 Hz):

- the converged reference: DOP853 with the numpy RHS at rtol 1e-11, atol 1e-15 (as
  ``analysis/bench.py``);
- ``solve_ivp`` DOP853 and RK45 with the numpy and the numba RHS at several rtols (atol =
  rtol * max|u_ref| * 1e-2, as ``analysis/bench.py``), and the compiled RK4 at several
  timesteps: error ``max |u - u_ref| / max |u_ref|`` (``evs.analysis.metrics.relative``),
  median stepping time of the repeats (``meta["wall_s"]``), the first call's compile time
  (``meta["compile_s"]``), and RHS evaluations;
- the RHS cost per call (numpy, numba through its Python wrapper, and the compiled kernel
  inside the RK4 loop) and the agreement of the two RHS on random states;
- the compile time from scratch (a subprocess with an empty numba cache) and from the cache.

It reports the setting that reaches error <= 1e-6 fastest, against the 10 ms target, and
writes ``benchmarks/results/lattice_fast.json``.

Run: ``.venv/bin/python benchmarks/lattice_fast.py [--repeats N]``.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

from evs.analysis.metrics import relative
from evs.models.lattice_ode import LatticeODE
from evs.models.runs import load_scene
from evs.models.trajectory import Trajectory, versions

SCENE = "sample_6x40"
TARGET_ERROR = 1e-6
TARGET_MS = 10.0
PERIOD = 1 / 3000.0  # the scene's record period, s
RTOLS = (1e-4, 1e-5, 1e-6, 1e-7)
IVP_METHODS = ("DOP853", "RK45")
RK4_SUBSTEPS = (4, 6, 7, 8, 10, 12, 16)  # timestep = PERIOD / n
RHS_CALLS = 2000
ROOT = Path(__file__).resolve().parents[1]
COLD_COMPILE = """
import json, time
t0 = time.perf_counter()
from evs.models import lattice_ode
from evs.models.runs import load_scene
import_s = time.perf_counter() - t0
ode = lattice_ode.LatticeODE(load_scene("sample_6x40"))
print(json.dumps({"import_lattice_ode_and_runs_s": import_s, **ode.compile()}))
"""


def _point(label: str, setting: str, run, ref: Trajectory, repeats: int) -> dict[str, Any]:
    """One setting: the first call (compiling if needed), then ``repeats`` timed calls."""
    first = run()  # compiles (or loads the cache) in this process, if it has to
    walls = [float(first.meta["wall_s"])]
    for _ in range(repeats):
        walls.append(float(run().meta["wall_s"]))
    timed = walls[1:]  # the first call is reported apart from the repeats
    p = {
        "method": label,
        "setting": setting,
        "error": relative(first.u, ref.u),
        "wall_ms": statistics.median(timed) * 1e3,
        "wall_ms_repeats": [w * 1e3 for w in timed],
        "first_call_wall_ms": walls[0] * 1e3,
        "compile_s": float(first.meta["compile_s"]),
        "nfev": int(first.meta["nfev"]),
    }
    for key in ("rtol", "atol", "timestep", "steps"):
        if key in first.meta:
            p[key] = first.meta[key]
    print(
        f"{label:14s} {setting:22s} error {p['error']:.2e}  {p['wall_ms']:8.2f} ms  "
        f"nfev {p['nfev']:6d}  compile {p['compile_s']:.2f} s"
    )
    return p


def _per_call_us(fn, *args) -> float:
    times = []
    for _ in range(5):
        t = time.perf_counter()
        for _ in range(RHS_CALLS):
            fn(*args)
        times.append((time.perf_counter() - t) / RHS_CALLS * 1e6)
    return statistics.median(times)


def cold_compile() -> dict[str, float]:
    """Compile times from scratch: a fresh interpreter with an empty numba cache directory."""
    with tempfile.TemporaryDirectory() as tmp:
        env = os.environ | {"NUMBA_CACHE_DIR": tmp}
        out = subprocess.run(
            [sys.executable, "-c", COLD_COMPILE],
            cwd=ROOT,
            env=env,
            capture_output=True,
            text=True,
            check=True,
        )
    return json.loads(out.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=7, help="timed repeats per setting (>= 5)")
    args = ap.parse_args(argv)
    if args.repeats < 5:
        ap.error(f"--repeats {args.repeats}: allowed >= 5")
    load_start = os.getloadavg()
    scene = load_scene(SCENE)
    ode = LatticeODE(scene)

    t0 = time.perf_counter()
    ref = ode.simulate(rhs="numpy", rtol=1e-11, atol=1e-15)
    ref_s = time.perf_counter() - t0
    scale = float(np.abs(ref.u).max())
    print(f"reference DOP853 numpy rtol 1e-11: {ref.meta['nfev']} evaluations, {ref_s:.2f} s")

    # compile first in this process (from the cache, or compiling if the cache is stale)
    in_process = ode.compile()
    print(f"first call in this process: {in_process}")

    # the RHS per call, and the two RHS on random states
    rng = np.random.default_rng(0)
    nq = ode.nq
    y = np.concatenate(
        [rng.normal(0, 5e-4, ode.nx + ode.ny), rng.normal(0, 0.1, ode.nrz), rng.normal(0, 0.3, nq)]
    )
    rhs_us = {
        "numpy": _per_call_us(ode.rhs, 5e-3, y),
        "numba": _per_call_us(ode.rhs_numba, 5e-3, y),
    }
    agree = 0.0
    for _ in range(20):
        t = float(rng.uniform(0, scene.run.duration))
        yy = y * rng.uniform(0.5, 2.0)
        a, b = ode.rhs(t, yy), ode.rhs_numba(t, yy)
        blocks = (
            slice(nq, nq + ode.nx),
            slice(nq + ode.nx, 2 * nq - ode.nrz),
            slice(2 * nq - ode.nrz, None),
        )
        for sl in blocks:
            agree = max(agree, float(np.abs(a[sl] - b[sl]).max() / np.abs(a[sl]).max()))
    print(
        f"RHS per call: numpy {rhs_us['numpy']:.1f} us, numba {rhs_us['numba']:.1f} us; "
        f"agreement {agree:.1e}"
    )

    points = []
    for rhs in ("numpy", "numba"):
        for meth in IVP_METHODS:
            for rtol in RTOLS:
                atol = rtol * scale * 1e-2
                points.append(
                    _point(
                        f"{meth} {rhs}",
                        f"rtol = {rtol:g}",
                        lambda m=meth, r=rtol, a=atol, h=rhs: ode.simulate(
                            method=m, rtol=r, atol=a, rhs=h
                        ),
                        ref,
                        args.repeats,
                    )
                )
    for n in RK4_SUBSTEPS:
        points.append(
            _point(
                "RK4 numba",
                f"dt = T_rec/{n} = {PERIOD / n * 1e6:.3g} us",
                lambda n=n: ode.simulate(method="RK4", timestep=PERIOD / n),
                ref,
                args.repeats,
            )
        )
    rk4 = [p for p in points if p["method"] == "RK4 numba"]
    kernel_us = min(p["wall_ms"] * 1e3 / p["nfev"] for p in rk4)
    errs = np.array([p["error"] for p in rk4])
    dts = np.array([p["timestep"] for p in rk4])
    order = float(np.polyfit(np.log(dts), np.log(errs), 1)[0])
    by_n = {n: p["error"] for n, p in zip(RK4_SUBSTEPS, rk4, strict=True)}
    halvings = {
        f"T/{n} -> T/{2 * n}": float(np.log2(by_n[n] / by_n[2 * n]))
        for n in (4, 6, 8)
        if 2 * n in by_n
    }

    ok = [p for p in points if p["error"] <= TARGET_ERROR]
    best = min(ok, key=lambda p: p["wall_ms"]) if ok else None
    cold = cold_compile()
    print(f"compile from scratch: {cold}")
    res = {
        "scene": SCENE,
        "scene_hash": scene.content_hash(),
        "duration_s": scene.run.duration,
        "record_rate_hz": scene.run.record_rate_hz,
        "error": "max|u - u_ref| / max|u_ref| (analysis.metrics.relative)",
        "reference": {
            "method": "DOP853",
            "rhs": "numpy",
            "rtol": 1e-11,
            "atol": 1e-15,
            "nfev": ref.meta["nfev"],
            "wall_s": ref.meta["wall_s"],
        },
        "atol_rule": "rtol * max|u_ref| * 1e-2 (analysis/bench.py)",
        "repeats": args.repeats,
        "rhs_us_per_call": {
            **rhs_us,
            "numba_kernel_in_rk4_loop": kernel_us,
            "note": "numpy and numba through LatticeODE.rhs / rhs_numba (the drive evaluated "
            "with numpy each call); the kernel figure is RK4 wall / nfev, stage updates included",
        },
        "rhs_agreement_numba_vs_numpy": agree,
        "compile_s": {
            "first_call_in_process": in_process,
            "from_scratch_subprocess": cold,
        },
        "rk4_order_fit": order,
        "rk4_order_per_halving": halvings,
        "points": points,
        "fastest_to_target": None
        if best is None
        else {
            "target_error": TARGET_ERROR,
            "method": best["method"],
            "setting": best["setting"],
            "wall_ms": best["wall_ms"],
            "error": best["error"],
            "target_ms": TARGET_MS,
            "meets_target": best["wall_ms"] <= TARGET_MS,
        },
        "load_average": {"start": load_start, "end": os.getloadavg(), "cpus": os.cpu_count()},
        "command": " ".join(
            [
                ".venv/bin/python",
                "benchmarks/lattice_fast.py",
                *(sys.argv[1:] if argv is None else argv),
            ]
        ),
        "versions": versions(),
    }
    out = Path(__file__).with_name("results") / "lattice_fast.json"
    out.write_text(json.dumps(res, indent=1) + "\n")
    if best is None:
        print(f"no setting reaches error <= {TARGET_ERROR:g}")
    else:
        verdict = "meets" if best["wall_ms"] <= TARGET_MS else "misses"
        print(
            f"fastest to error <= {TARGET_ERROR:g}: {best['method']} {best['setting']}: "
            f"{best['wall_ms']:.2f} ms (error {best['error']:.2e}); {verdict} the "
            f"{TARGET_MS:g} ms target"
        )
    print(f"RK4 order: fit over {len(rk4)} timesteps {order:.2f}, per halving {halvings}")
    print(f"wrote {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
