"""The chain's compiled fast path (evs.models.chain_fast) for the discrete maps.

In one run:

- the RHS cost per call at the paper's point (printed, A = 0.05, the map's chain of 224
  squares driven at square 0): numpy (``Chain.rhs``) and numba (``chain_fast.rhs``, through its
  Python wrapper), median of the repeats, and their largest difference on random states;
- the accuracy study that sets ``evs.analysis.procedures.map_points.STEP_FRACTION``: points across
  the maps (per 20x20 map, the smallest and largest simulated A of its first and last simulated rows
  and the points of smallest and largest W; the cuts' first, middle and last points; the sample-grid
  chain's corners; both variants, all three axes), each computed by ``map_points.chain_point`` with
  RK4 at several fractions of the stable step ``2 sqrt 2 / omega_max``, against the committed values
  (benchmarks/results/maps/*.csv, DOP853 at rtol 1e-7 up to map_points.VERSION 1): c, W, c_U, W_U,
  amplitude relative, drift_A, drift_W absolute; the largest over the points per fraction, and the
  largest fraction whose worst c and W are within TARGET (1e-4, ten times inside the issue's 1e-3);
- the time per point, before (DOP853, rtol 1e-7) and after (RK4 at the chosen fraction), at
  the paper's point and three hard ones (median of the repeats; compile time excluded).

Writes ``benchmarks/results/chain_fast.json``. Run: ``.venv/bin/python benchmarks/chain_fast.py
[--repeats N] [--reference DIR]`` (DIR: the maps' CSVs to compare with; default the DOP853 ones,
benchmarks/results/maps/*.csv as committed at git revision REFERENCE_REV, read with ``git
show``: the committed CSVs are RK4's since). A few minutes on 2 cores.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

import numpy as np

from evs.analysis.procedures import map_points, maps
from evs.analysis.procedures.discrete_soliton import LEAD_WIDTHS
from evs.models import chain_fast, continuum
from evs.models.chain import Chain
from evs.models.drives import SolitonMatched
from evs.models.trajectory import versions

ROOT = Path(__file__).resolve().parents[1]
FRACTIONS = (1.0, 0.5, 0.25, 1 / 6, 0.125, 0.0625)
TARGET = 1e-4
REL_KEYS = ("c", "W", "c_U", "W_U", "amplitude")
ABS_KEYS = ("drift_A", "drift_W")
RHS_CALLS = 2000
TIMED = (  # (map, A, y): the paper's point and hard ones
    ("cut-printed-25", 0.05, None),
    ("chain-printed-theta0-20", 0.3, 0.0873),
    ("chain-energy-K-20", 0.33, 0.0),
    ("chain-printed-alpha-20", 0.17, 3.0),
)


REFERENCE_REV = (
    "dbe0b81"  # the last commit whose committed maps are DOP853's (map_points.VERSION 1)
)


def _reference_dir(given: str | None) -> Path:
    """The reference CSVs: ``given``, else those of REFERENCE_REV in a temporary directory."""
    if given:
        return Path(given)
    out = Path(tempfile.mkdtemp(prefix="maps_dop853_"))
    for spec in maps.all_specs():
        path = f"benchmarks/results/maps/{spec.name}.csv"
        text = subprocess.run(
            ["git", "show", f"{REFERENCE_REV}:{path}"],
            cwd=ROOT,
            check=True,
            capture_output=True,
            text=True,
        ).stdout
        (out / f"{spec.name}.csv").write_text(text)
    return out


def study_points(ref: Path) -> list[tuple[maps.MapSpec, int, int, maps.Map]]:
    """(spec, row, column, reference map) of the points the study computes (module docstring)."""
    out = []
    for spec in maps.all_specs():
        if spec.is_sample:
            continue
        m = maps.read_map(spec, ref / f"{spec.name}.csv")
        assert m is not None, f"{ref}/{spec.name}.csv is missing or incomplete"
        ok = m.ok
        picks: set[tuple[int, int]] = set()
        rows = [i for i in range(ok.shape[0]) if ok[i].any()]
        if len(spec.Y) == 1:  # a cut: first, middle, last
            cols = np.flatnonzero(ok[0])
            picks |= {(0, int(cols[0])), (0, int(cols[len(cols) // 2])), (0, int(cols[-1]))}
        else:
            for i in (rows[0], rows[-1]):
                cols = np.flatnonzero(ok[i])
                picks |= {(i, int(cols[0])), (i, int(cols[-1]))}
            if "sample" not in spec.name:
                W = np.where(ok, m["W"], np.nan)
                picks.add(tuple(int(x) for x in np.unravel_index(np.nanargmin(W), W.shape)))
                picks.add(tuple(int(x) for x in np.unravel_index(np.nanargmax(W), W.shape)))
        out += [(spec, i, j, m) for i, j in sorted(picks)]
    return out


def deviations(row: dict, m: maps.Map, i: int, j: int) -> dict[str, float]:
    d = {k: abs(row[k] / m[k][i, j] - 1.0) for k in REL_KEYS}
    return d | {k: abs(row[k] - m[k][i, j]) for k in ABS_KEYS}


def rhs_costs(repeats: int) -> dict:
    norm = map_points.norm_at("K", maps.cut_spec("printed").Y[0])
    sol = continuum.soliton(0.05, norm, "printed")
    times = map_points._times(sol.c)
    n = map_points.chain_length(sol, norm, times[-1])
    ch = Chain(n=n, norm=norm, variant="printed")
    drive = SolitonMatched.of(sol, LEAD_WIDTHS * sol.W / sol.c)
    rng = np.random.default_rng(0)
    ys = rng.normal(0.0, 0.05, (RHS_CALLS, 4 * (n - 1)))
    out: dict = {"n": n}
    for name, f in (("numpy", ch.rhs(drive)), ("numba", chain_fast.rhs(ch, drive))):
        f(1.0, ys[0])
        per = []
        for _ in range(repeats):
            t = time.perf_counter()
            for y in ys:
                f(1.0, y)
            per.append((time.perf_counter() - t) / RHS_CALLS * 1e6)
        out[f"{name}_us_per_call"] = statistics.median(per)
    fa, fb = ch.rhs(drive), chain_fast.rhs(ch, drive)
    diff = max(float(np.max(np.abs(fa(3.0, y) - fb(3.0, y)))) for y in ys[:200])
    out["max_abs_difference"] = diff
    out["speedup"] = out["numpy_us_per_call"] / out["numba_us_per_call"]
    return out


def point_times(repeats: int, fraction: float, ref: Path) -> list[dict]:
    """Seconds per point, DOP853 (rtol 1e-7) and RK4 at ``fraction``, at the simulated point of
    each TIMED map nearest its (A, y) in the reference."""
    out = []
    specs = {s.name: s for s in maps.all_specs()}
    for name, A, y in TIMED:
        spec = specs[name]
        m = maps.read_map(spec, ref / f"{name}.csv")
        assert m is not None
        AA, YY = np.meshgrid(m.A, m.Y)
        dist = np.where(m.ok, np.abs(AA - A) + (0.0 if y is None else np.abs(YY - y)), np.inf)
        i, j = np.unravel_index(np.argmin(dist), dist.shape)
        a, yy = spec.A[j], spec.Y[i]
        norm = map_points.norm_at(spec.axis, yy)
        rec: dict = {"map": name, "A": a, "y": yy}
        for label, kw in (
            ("dop853", {"method": "DOP853"}),
            ("rk4", {"method": "RK4", "step_fraction": fraction}),
        ):
            per = []
            for _ in range(repeats):
                t = time.perf_counter()
                map_points.chain_point(a, norm, spec.variant, **kw)
                per.append(time.perf_counter() - t)
            rec[f"{label}_s"] = statistics.median(per)
        rec["speedup"] = rec["dop853_s"] / rec["rk4_s"]
        out.append(rec)
    return out


def compare_all(new: Path, ref: Path) -> dict:
    """Every point of every map in ``new`` (CSVs as ``--export`` writes them) against ``ref``:
    per map and over all, the largest |dc|, |dW| (absolute and relative) and the other
    quantities' deviations over the points fitted in both, the points whose status or whose
    soliton mark (``Map.soliton``: drift within maps.TOL) differs, and the computing time."""
    per_map, total = {}, {}
    for spec in maps.all_specs():
        a = maps.read_map(spec, new / f"{spec.name}.csv")
        b = maps.read_map(spec, ref / f"{spec.name}.csv")
        assert a is not None and b is not None, spec.name
        both = a.ok & b.ok
        rec: dict = {"points_fitted_in_both": int(both.sum())}
        for k in REL_KEYS:
            rec[f"max_rel_{k}"] = float(np.max(np.abs(a[k][both] / b[k][both] - 1.0)))
        for k in ("c", "W"):
            rec[f"max_abs_{k}"] = float(np.max(np.abs(a[k][both] - b[k][both])))
        for k in ABS_KEYS:
            rec[f"max_abs_{k}"] = float(np.max(np.abs(a[k][both] - b[k][both])))
        rec["status_flips"] = int((a["status"] != b["status"]).sum())
        rec["soliton_flips"] = int((a.soliton() != b.soliton()).sum())
        rec["wall_s_new"] = float(np.sum(a["wall_s"]))
        rec["wall_s_ref"] = float(np.sum(b["wall_s"]))
        per_map[spec.name] = rec
        for k, v in rec.items():
            total[k] = max(total.get(k, 0), v) if k.startswith("max_") else total.get(k, 0) + v
    chain_only = [v for k, v in per_map.items() if not k.startswith("sample-")]
    total["max_rel_c_W_chain_maps"] = max(max(v["max_rel_c"], v["max_rel_W"]) for v in chain_only)
    return {"all": total, "per_map": per_map}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--reference", help="the maps' CSVs to compare with (module docstring)")
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "chain_fast.json"))
    ap.add_argument(
        "--compare",
        metavar="DIR",
        help="only compare every point of the maps exported to DIR with the reference and add "
        "it to the JSON as all_maps (the recomputed maps: fig3_discrete --workers 2 --export DIR)",
    )
    args = ap.parse_args()
    ref = _reference_dir(args.reference)
    if args.compare:
        out = Path(args.out)
        result = json.loads(out.read_text()) if out.exists() else {}
        result["all_maps"] = {"compared": args.compare, **compare_all(Path(args.compare), ref)}
        out.write_text(json.dumps(result, indent=2) + "\n")
        print(json.dumps(result["all_maps"]["all"], indent=1))
        return 0
    compile_s = chain_fast.compile()
    points = study_points(ref)
    rows = []
    for spec, i, j, m in points:
        A, y = spec.A[j], spec.Y[i]
        norm = map_points.norm_at(spec.axis, y)
        ch = Chain(n=2, norm=norm, variant=spec.variant)
        rec = {
            "map": spec.name,
            "A": A,
            "y": y,
            "omega_max": chain_fast.max_frequency(ch),
            "stable_step": chain_fast.stable_timestep(ch),
            "W_over_c": float(m["W"][i, j] / m["c"][i, j]),
            "fractions": {},
        }
        for frac in FRACTIONS:
            t = time.perf_counter()
            try:
                row = map_points.chain_point(A, norm, spec.variant, step_fraction=frac)
                dev = deviations(row, m, i, j)
            except (ValueError, RuntimeError) as exc:
                dev = {"error": f"{type(exc).__name__}: {exc}"}
            rec["fractions"][str(frac)] = dev | {"wall_s": time.perf_counter() - t}
        rows.append(rec)
    worst = {}
    for frac in FRACTIONS:
        devs = [r["fractions"][str(frac)] for r in rows]
        failed = sum("error" in d for d in devs)
        worst[str(frac)] = {
            "failed": failed,
            **{k: max((d[k] for d in devs if k in d), default=math.nan) for k in REL_KEYS},
            **{k: max((d[k] for d in devs if k in d), default=math.nan) for k in ABS_KEYS},
        }
    good = [
        f
        for f in FRACTIONS
        if worst[str(f)]["failed"] == 0 and max(worst[str(f)]["c"], worst[str(f)]["W"]) <= TARGET
    ]
    chosen = max(good) if good else None
    result = {
        "what": "the chain's compiled RK4 against the maps' DOP853 (rtol 1e-7) values",
        "reference": args.reference or f"git show {REFERENCE_REV}:benchmarks/results/maps/*.csv",
        "fractions_of_stable_step": FRACTIONS,
        "target_c_W_relative": TARGET,
        "chosen_fraction": chosen,
        "maps_step_fraction": map_points.STEP_FRACTION,
        "worst_per_fraction": worst,
        "points": rows,
        "rhs": rhs_costs(args.repeats),
        "compile_s": compile_s,
        "point_time_s": point_times(args.repeats, chosen or map_points.STEP_FRACTION, ref),
        "repeats": args.repeats,
        "load_average": os.getloadavg(),
        "command": "python benchmarks/chain_fast.py",
        "versions": versions(),
    }
    Path(args.out).write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps({k: result[k] for k in ("chosen_fraction", "worst_per_fraction")}, indent=1))
    print(json.dumps(result["rhs"]), json.dumps(result["point_time_s"], indent=1))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
