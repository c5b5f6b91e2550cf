"""Cost of omega_max (:mod:`mjcf_gen.stability`) on lattices from 6x40 to 100x1000.

For each size (the 6x40 sample scene with ``lattice.rows`` and ``lattice.columns`` overridden),
times separately, each stage in its own process (so that its peak memory is its own):

* build: ``build_spec`` and ``spec.compile()`` (the compiled model is saved as MJB for the
  next stages);
* sparse: ``max_frequency`` (coloured finite differences, diagonal mass, Lanczos), and once
  more split into its parts (free dofs, stiffness, mass, eigenvalue) with the colours, the
  evaluations of the passive force and the Lanczos steps;
* dense (only where nv <= ``DENSE_MAX_NV``): ``max_frequency_dense``, the former method.

Cheap stages are repeated (median of ``--repeats``); one taking over ``CHEAP_S`` runs once.
Peak memory is the stage process's maximum resident set size (``getrusage``).

Writes ``benchmarks/results/stability.json``. Run::

    .venv/bin/python benchmarks/stability.py [--sizes 6x40,20x100] [--repeats 3] [--cache DIR]
        [--build-limit-s SECONDS]

``--cache DIR`` keeps each size's compiled model (``sample_RxC.mjb``) and its build timings
(``sample_RxC.json``) in DIR and reuses them on a later run (the JSON then says so and when
they were measured). ``--build-limit-s`` gives up a size whose build does not finish in time and
records it as failed: building is superlinear in the number of squares (MuJoCo's MjSpec; 40x200
takes ~30 s), and 100x1000 takes most of an hour.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

SIZES = ((6, 40), (10, 100), (20, 100), (40, 200), (60, 300), (100, 1000))
DENSE_MAX_NV = 3000
CHEAP_S = 5.0
OUT = Path(__file__).with_name("results") / "stability.json"


def _peak_rss_mib() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # KiB on Linux


def _timed(fn, repeats: int) -> tuple[float, list[float], object]:
    """Median wall time of ``fn()`` over ``repeats`` calls (one if the first is not cheap)."""
    times, out = [], None
    for _ in range(repeats):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
        if times[0] > CHEAP_S:
            break
    return statistics.median(times), times, out


def _scene(rows: int, cols: int):
    from analysis import crosscheck

    return crosscheck.scene("sample_6x40", **{"lattice.rows": rows, "lattice.columns": cols})


def _stage_build(rows: int, cols: int, mjb: Path, repeats: int) -> dict:
    import mujoco

    from mjcf_gen.build import build_spec

    scene = _scene(rows, cols)
    spec_t, spec_all, (spec, _) = _timed(lambda: build_spec(scene, timestep=1e-5), repeats)
    comp_t, comp_all, model = _timed(spec.compile, repeats)
    mujoco.mj_saveModel(model, str(mjb), None)
    return {
        "build_spec_s": spec_t,
        "build_spec_repeats_s": spec_all,
        "compile_s": comp_t,
        "compile_repeats_s": comp_all,
        "measured_at": datetime.datetime.now().isoformat(timespec="seconds"),
        "peak_rss_mib": _peak_rss_mib(),
    }


def _stage_sparse(mjb: Path, repeats: int) -> dict:
    import mujoco
    import scipy.sparse as sp

    from mjcf_gen import stability

    model = mujoco.MjModel.from_binary_path(str(mjb))
    rss0 = _peak_rss_mib()

    def total() -> float:
        return stability.max_frequency(model, stability.free_dof_indices(model))

    tot, tot_all, omega = _timed(total, repeats)
    parts = {}
    t = time.perf_counter()
    free = stability.free_dof_indices(model)
    parts["free_dof_indices_s"] = time.perf_counter() - t
    t = time.perf_counter()
    res = stability.sparse_stiffness(model)
    parts["stiffness_s"] = time.perf_counter() - t
    t = time.perf_counter()
    graph = stability.coupling_graph(model)
    stability.tree_colours(graph)
    parts["of_which_colouring_s"] = time.perf_counter() - t
    t = time.perf_counter()
    inv = 1.0 / np.sqrt(stability.diagonal_mass(model))
    parts["mass_s"] = time.perf_counter() - t
    t = time.perf_counter()
    S = sp.diags(inv[free])
    A = (S @ res.K[free][:, free] @ S).tocsr()
    parts["assemble_s"] = time.perf_counter() - t
    t = time.perf_counter()
    lam, steps = stability.lanczos_max(A)
    parts["lanczos_s"] = time.perf_counter() - t
    return {
        "nv": model.nv,
        "free_dofs": len(free),
        "omega_max_rad_s": omega,
        "omega_from_parts_rad_s": float(np.sqrt(lam)),
        "sparse_s": tot,
        "sparse_repeats_s": tot_all,
        "parts": parts,
        "colours": res.colours,
        "evaluations": res.evaluations,
        "check": res.check,
        "K_nnz": int(res.K.nnz),
        "lanczos_steps": steps,
        "peak_rss_mib": _peak_rss_mib(),
        "model_rss_mib": rss0,
    }


def _stage_dense(mjb: Path, repeats: int) -> dict:
    import mujoco

    from mjcf_gen import stability

    model = mujoco.MjModel.from_binary_path(str(mjb))

    def total() -> float:
        return stability.max_frequency_dense(model, stability.free_dof_indices(model))

    tot, tot_all, omega = _timed(total, repeats)
    return {
        "omega_max_rad_s": omega,
        "dense_s": tot,
        "dense_repeats_s": tot_all,
        "evaluations": 2 * model.nv,
        "peak_rss_mib": _peak_rss_mib(),
    }


def _child(stage: str, size: str, mjb: str, repeats: int, limit_s: float | None = None) -> dict:
    """Run one stage in its own process; ``{"failed": why, "after_s": ...}`` if it did not
    finish (over ``limit_s``, or ended by a signal or an error)."""
    cmd = [sys.executable, __file__, "--stage", stage, size, mjb, "--repeats", str(repeats)]
    root = Path(__file__).resolve().parents[1]
    env = dict(os.environ, PYTHONPATH=str(root) + os.pathsep + os.environ.get("PYTHONPATH", ""))
    t = time.perf_counter()
    try:
        out = subprocess.run(
            cmd, capture_output=True, text=True, env=env, cwd=root, timeout=limit_s
        )
    except subprocess.TimeoutExpired:
        return {"failed": f"not finished within {limit_s:g} s", "after_s": limit_s}
    if out.returncode != 0:
        why = out.stderr.strip().splitlines()[-1:] or [f"exit status {out.returncode}"]
        return {"failed": why[0], "returncode": out.returncode, "after_s": time.perf_counter() - t}
    return json.loads(out.stdout.strip().splitlines()[-1])


def _python() -> str:
    """The interpreter, relative to the repository if it is inside it (``.venv/bin/python``)."""
    root = Path(__file__).resolve().parents[1]
    exe = Path(sys.executable)
    return str(exe.relative_to(root)) if exe.is_relative_to(root) else exe.name


def _size(text: str) -> tuple[int, int]:
    rows, _, cols = text.partition("x")
    return int(rows), int(cols)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sizes", default=",".join(f"{r}x{c}" for r, c in SIZES))
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--cache", type=Path, default=None)
    ap.add_argument(
        "--build-limit-s",
        type=float,
        default=None,
        help="give up a size whose build and compile take longer (recorded as failed)",
    )
    ap.add_argument("--stage", nargs=3, metavar=("STAGE", "RxC", "MJB"), help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.stage:
        stage, size, mjb = args.stage
        rows, cols = _size(size)
        if stage == "build":
            res = _stage_build(rows, cols, Path(mjb), args.repeats)
        elif stage == "sparse":
            res = _stage_sparse(Path(mjb), args.repeats)
        else:
            res = _stage_dense(Path(mjb), args.repeats)
        print(json.dumps(res))
        return 0

    from models.trajectory import versions

    results = []
    with tempfile.TemporaryDirectory() as tmp:
        cache = args.cache if args.cache is not None else Path(tmp)
        cache.mkdir(parents=True, exist_ok=True)
        for rows, cols in map(_size, args.sizes.split(",")):
            size = f"{rows}x{cols}"
            mjb, meta = cache / f"sample_{size}.mjb", cache / f"sample_{size}.json"
            entry: dict = {"rows": rows, "cols": cols, "bodies": rows * cols}
            if args.cache is not None and mjb.exists() and meta.exists():
                entry["build"] = json.loads(meta.read_text()) | {"from_cache": True}
            else:
                entry["build"] = _child("build", size, str(mjb), args.repeats, args.build_limit_s)
                entry["build"]["from_cache"] = False
                if "failed" not in entry["build"]:
                    meta.write_text(json.dumps(entry["build"]) + "\n")
            build = entry["build"]
            if "failed" in build:
                print(f"{size}: build failed: {build['failed']}", flush=True)
                results.append(entry)
                continue
            print(
                f"{size}: build {build['build_spec_s']:.3g} s + compile {build['compile_s']:.3g} s",
                flush=True,
            )
            entry["sparse"] = sparse = _child("sparse", size, str(mjb), args.repeats)
            if "failed" in sparse:
                print(f"{size}: sparse failed: {sparse['failed']}", flush=True)
                results.append(entry)
                continue
            print(
                f"{size}: nv {sparse['nv']}, sparse omega_max {sparse['omega_max_rad_s']:.12g} "
                f"in {sparse['sparse_s']:.3g} s ({sparse['colours']} colours, "
                f"{sparse['evaluations']} evaluations, {sparse['lanczos_steps']} Lanczos "
                f"steps, {sparse['peak_rss_mib']:.0f} MiB)",
                flush=True,
            )
            if sparse["nv"] <= DENSE_MAX_NV:
                entry["dense"] = dense = _child("dense", size, str(mjb), args.repeats)
                if "failed" in dense:
                    print(f"{size}: dense failed: {dense['failed']}", flush=True)
                    results.append(entry)
                    continue
                rel = sparse["omega_max_rad_s"] / dense["omega_max_rad_s"] - 1
                entry["omega_relative_difference"] = rel
                print(
                    f"{size}: dense omega_max {dense['omega_max_rad_s']:.12g} in "
                    f"{dense['dense_s']:.3g} s ({dense['peak_rss_mib']:.0f} MiB), relative "
                    f"difference {rel:.3g}",
                    flush=True,
                )
            results.append(entry)
    doc = {
        "command": " ".join([_python(), *sys.argv]),
        "date": datetime.datetime.now().isoformat(timespec="seconds"),
        "machine": {"cpus": os.cpu_count(), "platform": platform.platform()},
        "versions": versions(),
        "repeats": args.repeats,
        "dense_max_nv": DENSE_MAX_NV,
        "build_limit_s": args.build_limit_s,
        "results": results,
    }
    OUT.parent.mkdir(exist_ok=True)
    OUT.write_text(json.dumps(doc, indent=1) + "\n")
    print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
