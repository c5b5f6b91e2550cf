"""Cost of omega_max (:mod:`evs.mjcf_gen.stability`) on lattices from 6x40 to 100x1000.

For each size (the 6x40 sample scene with ``lattice.rows`` and ``lattice.columns`` overridden),
times separately, each stage in its own process (so that its peak memory is its own):

* build: ``build_spec`` and ``spec.compile()`` (the compiled model is saved as MJB for the
  next stages). Where compiling fails because MuJoCo's automatic arena (memory for mjData)
  cannot be allocated, it is compiled again with ``spec.memory = ARENA_MIB`` and the JSON says
  so;
* sparse: ``max_frequency`` (coloured finite differences, diagonal mass, Lanczos), and once
  more split into its parts (free dofs, stiffness, mass, eigenvalue) with the colours, the
  evaluations of the passive force and the Lanczos steps;
* dense (only where nv <= ``DENSE_MAX_NV``): ``max_frequency_dense``, the former method;
* tiled, for a size whose build failed: Lanczos on its ``M^-1/2 K M^-1/2`` tiled from the
  10x100 model (:func:`_tiled_matrix`; checked by tiling the largest size built and comparing
  Lanczos steps and omega_max with the real one), and an estimate of the whole analysis (the
  other parts scaled with nv).

Cheap stages are repeated (median of ``--repeats``); one taking over ``--cheap-s`` (default
``CHEAP_S``) runs once. Peak memory is the stage process's maximum resident set size
(``getrusage``). The machine's load (``os.getloadavg()``) is recorded at the start and end of the
benchmark and of each build: other processes on a shared machine slow the build down. The
build and the sparse analysis also record their CPU time (``*_cpu_s``, ``time.process_time``),
which the load barely changes: ``evs.mjcf_gen.cost``'s laws are fitted to it.

Writes ``benchmarks/results/stability.json``. Run::

    .venv/bin/python benchmarks/stability.py [--sizes 6x40,20x100] [--repeats 3] [--cache DIR]
        [--build-limit-s SECONDS] [--cheap-s SECONDS]

``--cache DIR`` keeps each size's compiled model (``sample_RxC.mjb``) and its build timings
(``sample_RxC.json``) in DIR and reuses them on a later run (the JSON then says so and when
they were measured). ``--build-limit-s`` gives up a size whose build does not finish in time and
records it as failed: building is superlinear in the number of squares (MuJoCo 4.1's compile
grows ~n^1.9; 4.0's MjSpec grew ~n^2 too: 2000 squares 1.5 s, 8000 34 s, 18000 154 s, and
100x1000 did not finish in the 5 to 10 minutes tried). 100x1000 is more squares than MuJoCo
compiles bodies: ``build_spec`` refuses it (the JSON records the refusal), and the tiled stage
still estimates its analysis.
"""

from __future__ import annotations

import os

# One BLAS thread (as benchmarks/model_cost.py): next to other processes on this shared machine,
# the sparse analysis's numpy work with two threads ran 10 times slower than alone (40x200:
# 7.3 s against 0.53 s). Set before numpy is imported; the stages' processes inherit it.
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import argparse  # noqa: E402
import datetime  # noqa: E402
import json  # noqa: E402
import platform  # noqa: E402
import resource  # noqa: E402
import statistics  # noqa: E402
import subprocess  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402

# 100x330: about the largest lattice the size guard admits (evs.mjcf_gen.cost); 100x1000: more
# squares than MuJoCo compiles bodies (evs.mjcf_gen.build.MAX_SQUARES), refused at once.
SIZES = ((6, 40), (10, 100), (20, 100), (40, 200), (60, 300), (100, 330), (100, 1000))
DENSE_MAX_NV = 3000
CHEAP_S = 5.0
# Arena for a model whose compile fails with MuJoCo's automatic size (it grows ~nv^2: 1.7 GB at
# 20x100, 23 GB at 40x200, too large to allocate from 60x300 on); the analysis needs ~nv.
ARENA_MIB = 512
OUT = Path(__file__).with_name("results") / "stability.json"


def _peak_rss_mib() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0  # KiB on Linux


# The CPU time of the last _timed call's repeats (time.process_time: this process, all threads).
_cpu_times: list[float] = []


def _timed(fn, repeats: int) -> tuple[float, list[float], object]:
    """Median wall time of ``fn()`` over ``repeats`` calls (one if the first is not cheap); the
    CPU time of each call is left in ``_cpu_times`` (:func:`_cpu`)."""
    times, out = [], None
    _cpu_times.clear()
    cheap_s = float(os.environ.get("EVS_BENCH_CHEAP_S", CHEAP_S))  # --cheap-s, to the stages
    for _ in range(repeats):
        t, c = time.perf_counter(), time.process_time()
        out = fn()
        times.append(time.perf_counter() - t)
        _cpu_times.append(time.process_time() - c)
        if times[0] > cheap_s:
            break
    return statistics.median(times), times, out


def _cpu() -> tuple[float, list[float]]:
    """Median CPU time of the last :func:`_timed` call's repeats, and each: on a shared machine
    the wall time of a single-threaded stage grows with the other processes, its CPU time
    barely."""
    return statistics.median(_cpu_times), list(_cpu_times)


def _scene(rows: int, cols: int):
    from evs.models.runs import load_scene

    return load_scene("sample_6x40", {"lattice.rows": rows, "lattice.columns": cols})


def _stage_build(rows: int, cols: int, mjb: Path, repeats: int) -> dict:
    import mujoco

    from evs.mjcf_gen.build import build_spec

    scene = _scene(rows, cols)
    load_before = list(os.getloadavg())
    spec_t, spec_all, (spec, _) = _timed(lambda: build_spec(scene, timestep=1e-5), repeats)
    spec_cpu, spec_cpu_all = _cpu()
    default_arena = None
    try:
        comp_t, comp_all, model = _timed(spec.compile, repeats)
    except ValueError as exc:  # MuJoCo's automatic arena grows ~nv^2 (23 GB at 40x200)
        if "allocate memory" not in str(exc):
            raise
        default_arena = str(exc)
        spec.memory = ARENA_MIB * 2**20
        comp_t, comp_all, model = _timed(spec.compile, repeats)
    comp_cpu, comp_cpu_all = _cpu()
    mujoco.mj_saveModel(model, str(mjb), None)
    return {
        "arena_mib": model.narena / 2**20,
        "default_arena_failed": default_arena,
        "build_spec_s": spec_t,
        "build_spec_repeats_s": spec_all,
        "compile_s": comp_t,
        "compile_repeats_s": comp_all,
        "build_spec_cpu_s": spec_cpu,
        "build_spec_cpu_repeats_s": spec_cpu_all,
        "compile_cpu_s": comp_cpu,
        "compile_cpu_repeats_s": comp_cpu_all,
        "measured_at": datetime.datetime.now().isoformat(timespec="seconds"),
        "loadavg_before": load_before,
        "loadavg_after": list(os.getloadavg()),
        "peak_rss_mib": _peak_rss_mib(),
    }


def _stage_sparse(mjb: Path, repeats: int) -> dict:
    import mujoco
    import scipy.sparse as sp

    from evs.mjcf_gen import stability

    model = mujoco.MjModel.from_binary_path(str(mjb))
    rss0 = _peak_rss_mib()

    def total() -> float:
        return stability.max_frequency(model, stability.free_dof_indices(model))

    tot, tot_all, omega = _timed(total, repeats)
    tot_cpu, tot_cpu_all = _cpu()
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
        "sparse_cpu_s": tot_cpu,
        "sparse_cpu_repeats_s": tot_cpu_all,
        "parts": parts,
        "colours": res.colours,
        "evaluations": res.evaluations,
        "check": res.check,
        "K_nnz": int(res.K.nnz),
        "lanczos_steps": steps,
        "peak_rss_mib": _peak_rss_mib(),
        "model_rss_mib": rss0,
    }


def _tiled_matrix(small, rows: int, cols: int):
    """``M^-1/2 K M^-1/2`` on the free dofs of a rows x cols lattice, tiled from the compiled
    ``small`` lattice's sparse K and diagonal M: the lattice repeats with period 2 in both
    directions (the squares' alternating rotation) and its edges reach 2 squares in, so each
    square's rows of K are those of the square of ``small`` with the same place relative to the
    edges and the same parities. For timing Lanczos where the model itself cannot be compiled;
    checked against a compiled lattice in the same run."""
    import re

    import mujoco
    import scipy.sparse as sp

    from evs.mjcf_gen import stability

    K = stability.stiffness_matrix_sparse(small).tocoo()
    mass = stability.diagonal_mass(small)
    ij = np.full((small.ntree, 2), -1)
    for b in range(small.nbody):
        name = mujoco.mj_id2name(small, mujoco.mjtObj.mjOBJ_BODY, b) or ""
        m = re.fullmatch(r"square_(\d+)_(\d+)", name)
        if m and small.body_treeid[b] >= 0:
            ij[small.body_treeid[b]] = int(m.group(1)), int(m.group(2))
    r0, c0 = ij.max(axis=0) + 1
    tree_at = np.full((r0, c0), -1)
    tree_at[ij[:, 0], ij[:, 1]] = np.arange(small.ntree)
    dofadr, dofnum = np.asarray(small.tree_dofadr), np.asarray(small.tree_dofnum)
    dof_tree = np.asarray(small.dof_treeid)
    tr, tc = dof_tree[K.row], dof_tree[K.col]
    order = np.argsort(tr, kind="stable")
    tr, tc, val = tr[order], tc[order], K.data[order]
    slot_r, slot_c = K.row[order] - dofadr[tr], K.col[order] - dofadr[tc]
    off = ij[tc] - ij[tr]
    start = np.searchsorted(tr, np.arange(small.ntree))
    count = np.bincount(tr, minlength=small.ntree)

    def rep(k: np.ndarray, n: int, n0: int) -> np.ndarray:
        return np.where(k < 2, k, np.where(k >= n - 2, n0 - (n - k), 2 + (k - 2) % 2))

    I, J = (a.ravel() for a in np.meshgrid(np.arange(rows), np.arange(cols), indexing="ij"))
    src = tree_at[rep(I, rows, r0), rep(J, cols, c0)]
    nd = dofnum[src]
    adr = np.concatenate([[0], np.cumsum(nd)[:-1]])
    nv = int(nd.sum())
    cnt = count[src]
    T = np.repeat(np.arange(rows * cols), cnt)
    e = np.repeat(start[src] - np.concatenate([[0], np.cumsum(cnt)[:-1]]), cnt) + np.arange(
        int(cnt.sum())
    )
    ui, uj = I[T] + off[e, 0], J[T] + off[e, 1]
    ok = (ui >= 0) & (ui < rows) & (uj >= 0) & (uj < cols)
    U = np.where(ok, ui * cols + uj, 0)
    big = sp.csr_matrix(
        (val[e][ok], ((adr[T] + slot_r[e])[ok], (adr[U] + slot_c[e])[ok])), shape=(nv, nv)
    )
    big = (0.5 * (big + big.T)).tocsr()
    diag = np.empty(nv)
    for s in range(int(nd.max())):
        has = nd > s
        diag[adr[has] + s] = mass[dofadr[src[has]] + s]
    free = np.sort(np.concatenate([adr[(J > 0) & (nd > s)] + s for s in range(int(nd.max()))]))
    S = sp.diags(1.0 / np.sqrt(diag[free]))
    return (S @ big[free][:, free] @ S).tocsr()


def _stage_tiled(rows: int, cols: int, small_mjb: Path) -> dict:
    import mujoco

    from evs.mjcf_gen import stability

    small = mujoco.MjModel.from_binary_path(str(small_mjb))
    t = time.perf_counter()
    A = _tiled_matrix(small, rows, cols)
    tile_s = time.perf_counter() - t
    t = time.perf_counter()
    lam, steps = stability.lanczos_max(A)
    return {
        "tiled_from": small_mjb.stem,
        "free_dofs": A.shape[0],
        "A_nnz": int(A.nnz),
        "tile_s": tile_s,
        "lanczos_s": time.perf_counter() - t,
        "lanczos_steps": steps,
        "omega_max_rad_s": float(np.sqrt(lam)),
        "peak_rss_mib": _peak_rss_mib(),
    }


def _stage_dense(mjb: Path, repeats: int) -> dict:
    import mujoco

    from evs.mjcf_gen import stability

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
    t = time.perf_counter()
    try:
        out = subprocess.run(cmd, capture_output=True, text=True, cwd=root, timeout=limit_s)
    except subprocess.TimeoutExpired:
        return {"failed": f"not finished within {limit_s:g} s", "after_s": limit_s}
    if out.returncode != 0:
        why = out.stderr.strip().splitlines()[-1:] or [f"exit status {out.returncode}"]
        return {"failed": why[0], "returncode": out.returncode, "after_s": time.perf_counter() - t}
    return json.loads(out.stdout.strip().splitlines()[-1])


def _tiled(results: list[dict], cache: Path) -> None:
    """For sizes that could not be built: Lanczos on a matrix tiled from the 10x100 model (see
    :func:`_tiled_matrix`), checked by tiling the largest size that was built; and an estimate
    of the whole analysis, the other parts scaled with nv from that size."""
    built = [e for e in results if "sparse" in e and "failed" not in e["sparse"]]
    failed = [e for e in results if "failed" in e["build"]]
    source = cache / "sample_10x100.mjb"
    if not failed or not built or not source.exists():
        return
    ref = max(built, key=lambda e: e["sparse"]["nv"])
    check = _child("tiled", f"{ref['rows']}x{ref['cols']}", str(source), 1)
    if "failed" not in check:
        check["omega_relative_difference"] = (
            check["omega_max_rad_s"] / ref["sparse"]["omega_max_rad_s"] - 1
        )
        check["real_lanczos_s"] = ref["sparse"]["parts"]["lanczos_s"]
        check["real_lanczos_steps"] = ref["sparse"]["lanczos_steps"]
    ref["tiled_check"] = check
    print(f"{ref['rows']}x{ref['cols']}: tiled check {check}", flush=True)
    parts = ref["sparse"]["parts"]
    for entry in failed:
        res = _child("tiled", f"{entry['rows']}x{entry['cols']}", str(source), 1)
        entry["tiled"] = res
        if "failed" not in res:
            scale = res["free_dofs"] / ref["sparse"]["free_dofs"]
            rest = sum(
                v for k, v in parts.items() if k not in ("lanczos_s", "of_which_colouring_s")
            )
            entry["sparse_estimate"] = {
                "total_s": res["lanczos_s"] + scale * rest,
                "lanczos_s (measured on the tiled matrix)": res["lanczos_s"],
                f"other_parts_s (scaled with nv from {ref['rows']}x{ref['cols']})": scale * rest,
            }
        print(f"{entry['rows']}x{entry['cols']}: tiled {res}", flush=True)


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
    ap.add_argument(
        "--cheap-s",
        type=float,
        default=CHEAP_S,
        help="a stage whose first call takes longer runs once (else --repeats times)",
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
        elif stage == "tiled":
            res = _stage_tiled(rows, cols, Path(mjb))
        else:
            res = _stage_dense(Path(mjb), args.repeats)
        print(json.dumps(res))
        return 0

    from evs.models.trajectory import versions

    os.environ["EVS_BENCH_CHEAP_S"] = repr(args.cheap_s)  # the stages' processes inherit it
    load_start = list(os.getloadavg())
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
        _tiled(results, cache)
    doc = {
        "command": " ".join([_python(), *sys.argv]),
        "date": datetime.datetime.now().isoformat(timespec="seconds"),
        "machine": {
            "cpus": os.cpu_count(),
            "platform": platform.platform(),
            "blas_threads": os.environ["OPENBLAS_NUM_THREADS"],
        },
        "versions": versions(),
        "repeats": args.repeats,
        "dense_max_nv": DENSE_MAX_NV,
        "build_limit_s": args.build_limit_s,
        "cheap_s": args.cheap_s,
        "loadavg_start": load_start,
        "loadavg_end": list(os.getloadavg()),
        "results": results,
    }
    OUT.parent.mkdir(exist_ok=True)
    OUT.write_text(json.dumps(doc, indent=1) + "\n")
    print(f"wrote {OUT}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
