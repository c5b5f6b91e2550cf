"""Cost of one lattice-ODE right-hand side on the 6x40 sample, and where it goes.

Times 2000 calls of ``LatticeODE.rhs`` (median of 5) and prints cProfile's top entries.
Writes ``benchmarks/results/rhs_profile.json``. Run: ``.venv/bin/python benchmarks/rhs_profile.py``.
"""

from __future__ import annotations

import cProfile
import io
import json
import pstats
import statistics
import sys
import time
from pathlib import Path

import numpy as np

from evs.models.lattice_ode import LatticeODE
from evs.models.runs import load_scene
from evs.models.trajectory import versions

CALLS = 2000


def main() -> int:
    ode = LatticeODE(load_scene("sample_6x40"))
    y = np.random.default_rng(0).normal(0, 1e-4, 2 * ode.nq)
    times = []
    for _ in range(5):
        t = time.perf_counter()
        for _ in range(CALLS):
            ode.rhs(1e-3, y)
        times.append((time.perf_counter() - t) / CALLS * 1e6)
    prof = cProfile.Profile()
    prof.enable()
    for _ in range(CALLS):
        ode.rhs(1e-3, y)
    prof.disable()
    buf = io.StringIO()
    pstats.Stats(prof, stream=buf).sort_stats("tottime").print_stats(6)
    res = {
        "us_per_call": statistics.median(times),
        "repeats_us": times,
        "hinges": len(ode.kw),
        "profile": buf.getvalue(),
        "versions": versions(),
    }
    out = Path(__file__).with_name("results") / "rhs_profile.json"
    out.write_text(json.dumps(res, indent=1) + "\n")
    print(f"lattice RHS: {res['us_per_call']:.1f} us per call ({res['hinges']} hinges)")
    print(res["profile"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
