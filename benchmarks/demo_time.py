"""How long `make demo` (`evs reproduce`) takes from a cold cache.

Runs ``EVS reproduce --out TMP/out`` with ``EVS_CACHE`` an empty temporary directory and
``MPLBACKEND=Agg``, and records its wall time, its CPU time (user + system of the process and
its workers), the load average before and after (the machine is shared: compare the CPU times
when the loads differ), the report's "Wall time per step" table, and the git revision of the
checkout it ran. Each run is kept under its ``--label`` in ``benchmarks/results/demo_time.json``
(other labels are left as they are), so a checkout before a change and one after it can be
measured into one file.

Run: ``.venv/bin/python benchmarks/demo_time.py --label after`` (this checkout), or
``--label before --evs /path/to/other/.venv/bin/evs --repo /path/to/other`` (another).
A few minutes per run on 2 cores.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import resource
import subprocess
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results" / "demo_time.json"


def _steps(report: str) -> dict[str, float]:
    """The report's "Wall time per step" table: step -> seconds."""
    part = report.split("## Wall time per step", 1)[1].split("\n## ", 1)[0]
    rows = re.findall(r"^\| (.+?) \| ([0-9.]+) \|$", part, flags=re.M)
    return {step: float(s) for step, s in rows}


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--label", required=True, help="the key of this run in the JSON")
    ap.add_argument("--evs", default=str(ROOT / ".venv" / "bin" / "evs"), help="the evs to run")
    ap.add_argument("--repo", default=str(ROOT), help="the checkout it runs (for its revision)")
    args = ap.parse_args()
    rev = subprocess.run(
        ["git", "-C", args.repo, "rev-parse", "--short", "HEAD"],
        check=True,
        capture_output=True,
        text=True,
    ).stdout.strip()
    with tempfile.TemporaryDirectory(prefix="demo_time_") as tmp:
        env = os.environ | {"EVS_CACHE": str(Path(tmp) / "cache"), "MPLBACKEND": "Agg"}
        load_before = os.getloadavg()
        cpu0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        run = subprocess.run(
            [args.evs, "reproduce", "--out", str(Path(tmp) / "out"), "--quiet"],
            env=env,
            capture_output=True,
            text=True,
        )
        wall = time.perf_counter() - t0
        cpu1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        if run.returncode != 0:
            print(run.stderr[-2000:])
            return run.returncode
        report = (Path(tmp) / "out" / "report.md").read_text()
        figures = sorted(p.stem for p in (Path(tmp) / "out").glob("*.png"))
    entry = {
        "revision": rev,
        "evs": args.evs,
        "wall_s": wall,
        "cpu_s": (cpu1.ru_utime - cpu0.ru_utime) + (cpu1.ru_stime - cpu0.ru_stime),
        "load_average_before": load_before,
        "load_average_after": os.getloadavg(),
        "cpu_count": os.cpu_count(),
        "figures": figures,
        "skipped": [line for line in report.splitlines() if line.startswith("- skipped")],
        "steps_s": _steps(report),
        "command": f"python benchmarks/demo_time.py --label {args.label}",
    }
    data = json.loads(OUT.read_text()) if OUT.exists() else {}
    data[args.label] = entry
    OUT.write_text(json.dumps(data, indent=2) + "\n")
    print(json.dumps({k: entry[k] for k in ("revision", "wall_s", "cpu_s")}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
