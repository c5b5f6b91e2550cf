"""The engine's mjData arena is sized from the model's need (``evs.mjcf_gen.cost.arena_bytes``),
not MuJoCo's automatic ~48 nv^2 bytes: every lattice the size guard admits compiles and steps,
in a fraction of the memory (``benchmarks/arena.py``, ``benchmarks/results/arena.json``)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from evs.mjcf_gen.cost import ARENA_BYTES_PER_DOF, BUILD_LIMIT_S, arena_bytes, build_cost
from evs.models.runs import load_scene

RUN = """
import json, resource
from evs.models.runs import load_scene, simulate
scene = load_scene("sample_6x40", {{"lattice.rows": {rows}, "lattice.columns": {cols},
                                    "run.duration_ms": 0.34}})
traj = simulate(scene, force=True)
print(json.dumps({{"records": len(traj.t), "steps": traj.meta["steps"],
                  "peak_rss_mib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}}))
"""


def _run(rows: int, cols: int) -> dict:
    res = subprocess.run(
        [sys.executable, "-c", RUN.format(rows=rows, cols=cols)], capture_output=True, text=True
    )
    assert res.returncode == 0, res.stderr[-2000:]
    return json.loads(res.stdout.strip().splitlines()[-1])


def test_the_arena_is_the_need_and_a_contact_scene_keeps_mujocos():
    sample = load_scene("sample_6x40")
    assert arena_bytes(sample) == 2**21 + ARENA_BYTES_PER_DOF * 6 * 40 * 3
    assert arena_bytes(load_scene("sample_6x40", {"physics.contact": True})) is None
    # the guard counts it: the build's estimate grows by the arena
    big = load_scene("sample_6x40", {"lattice.rows": 40, "lattice.columns": 200})
    assert build_cost(big).nbytes > arena_bytes(big) > 24_000_000


def test_a_40x200_engine_model_compiles_and_steps_in_little_memory():
    """Measured (this test's process: build, compile, the stability analysis and 4 RK4 steps
    of the 23920-dof model, 40 s on 2 shared cores): 509 MiB peak resident, with a 25 MiB
    arena where MuJoCo would reserve 23 GB. The bound, 1.5 GiB, is well under 4 GiB."""
    out = _run(40, 200)
    assert out["records"] == 2 and out["steps"] > 0
    assert out["peak_rss_mib"] < 1536


@pytest.mark.slow
def test_the_largest_lattice_the_guard_admits_compiles():
    """100 x 319 squares, the largest the 120 s limit admits (the default arena's 48 nv^2
    bytes, 4.4 TB, could not be allocated): it compiles and steps."""
    scene = load_scene("sample_6x40", {"lattice.rows": 100, "lattice.columns": 319})
    assert build_cost(scene).seconds <= BUILD_LIMIT_S * 1.01
    out = _run(100, 319)
    assert out["records"] == 2 and out["peak_rss_mib"] < 8192
