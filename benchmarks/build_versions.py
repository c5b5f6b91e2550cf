"""Building and compiling the 6-row sample, resized, under two MuJoCo installations, interleaved.

A MuJoCo upgrade changes how long ``build_spec`` (the MjSpec) and ``spec.compile()`` take. On a
shared machine a build measured today and one measured last week differ by the load as much as
by the version, so this script measures both versions in the same window: for each size and
each repeat it runs ``benchmarks/stability.py``'s build stage (one build and compile, in its own
process) under each interpreter in turn, and takes the medians of the repeats. Each
interpreter is a virtual environment with the project installed and the MuJoCo to measure
(e.g. the main checkout's ``.venv`` at the old pin and this one's at the new). It also fits
``time = c n^e`` (least squares in log-log, n = squares) to each version's spec and compile
medians: MuJoCo's compile has stayed superlinear.

Writes ``benchmarks/results/build_versions.json`` (``--out``), with ``os.getloadavg()`` before
and after each build. Run::

    .venv/bin/python benchmarks/build_versions.py --python OLD/.venv/bin/python \\
        --python .venv/bin/python [--sizes 20x100,40x100,40x200] [--repeats 3]
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

OUT = Path(__file__).with_name("results") / "build_versions.json"
STAGE = Path(__file__).with_name("stability.py")
SIZES = "20x100,40x100,40x200"  # 2000, 4000 and 8000 squares, as the issue measured


def _mujoco_version(python: str) -> str:
    out = subprocess.run(
        [python, "-c", "import mujoco; print(mujoco.__version__)"],
        capture_output=True,
        text=True,
        check=True,
    )
    return out.stdout.strip()


def _build(python: str, size: str, tmp: Path) -> dict:
    """One build and compile of ``size`` under ``python`` (stability.py's build stage)."""
    mjb = tmp / f"{size}.mjb"
    cmd = [python, str(STAGE), "--stage", "build", size, str(mjb), "--repeats", "1"]
    out = subprocess.run(cmd, capture_output=True, text=True, cwd=STAGE.parents[1], check=True)
    mjb.unlink(missing_ok=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def power_law(n: list[int], t: list[float]) -> dict[str, float]:
    """``c`` and ``e`` of ``t = c n^e`` (least squares in log-log), and the largest residual."""
    e, logc = np.polyfit(np.log(n), np.log(t), 1)
    fit = np.exp(logc) * np.asarray(n, float) ** e
    worst = float(np.abs(fit / np.asarray(t) - 1).max())
    return {"c": float(np.exp(logc)), "exponent": float(e), "largest_residual": worst}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--python", action="append", required=True, help="an interpreter (twice)")
    ap.add_argument("--sizes", default=SIZES)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args(argv)
    pythons = {p: _mujoco_version(p) for p in args.python}
    sizes = args.sizes.split(",")
    raw: dict[str, dict[str, list[dict]]] = {p: {s: [] for s in sizes} for p in pythons}
    with tempfile.TemporaryDirectory() as tmp:
        for size in sizes:
            for r in range(args.repeats):
                for python, version in pythons.items():
                    res = _build(python, size, Path(tmp))
                    raw[python][size].append(res)
                    print(
                        f"{size} mujoco {version} #{r + 1}: spec {res['build_spec_s']:.3g} s "
                        f"+ compile {res['compile_s']:.3g} s (load {res['loadavg_before'][0]:.1f})",
                        flush=True,
                    )
    versions = []
    for python, version in pythons.items():
        rows = []
        for size in sizes:
            rs = raw[python][size]
            r, c = size.split("x")
            med = {
                k: statistics.median(x[k] for x in rs)
                for k in ("build_spec_s", "compile_s", "build_spec_cpu_s", "compile_cpu_s")
            }
            rows.append({"size": size, "squares": int(r) * int(c), **med, "repeats": rs})
        n = [row["squares"] for row in rows]
        versions.append(
            {
                "python": python,
                "mujoco": version,
                "sizes": rows,
                "laws": {
                    k: power_law(n, [row[k] for row in rows]) for k in ("build_spec_s", "compile_s")
                }
                | {
                    "build_and_compile_s": power_law(
                        n, [r["build_spec_s"] + r["compile_s"] for r in rows]
                    )
                },
            }
        )
    doc = {
        "command": " ".join(["python", *sys.argv]),
        "date": datetime.datetime.now().isoformat(timespec="seconds"),
        "machine": {"cpus": os.cpu_count(), "platform": platform.platform()},
        "repeats": args.repeats,
        "versions": versions,
    }
    args.out.write_text(json.dumps(doc, indent=1) + "\n")
    for v in versions:
        laws = ", ".join(f"{k} n^{law['exponent']:.2f}" for k, law in v["laws"].items())
        print(f"mujoco {v['mujoco']}: {laws}")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
