"""The fixed-step RK4 runs give the records they gave before the integrators moved into
``models/integrators.py`` (commit 06bbcdd, before the move): to the bit, for every shipped scene
that a model runs with RK4 (the engine's stage-timed RK4 at the scene's timestep, the lattice
ODE's compiled RK4 at T_rec/8, or where that is unstable at the largest T_rec/N within half its
stability limit, the chain's compiled RK4, ``evs.models.chain_fast.simulate``, at an eighth of
its stability limit), and the same error message for each kind of divergence.

Bit equality only holds on one machine (nothing in this project depends on a float's last bit
across CPUs), so nothing is stored: the earlier commit is checked out in a temporary git
worktree (``tests/worktree.py``) and runs the same jobs (``tests/rk4_records.py``) in a
subprocess, and the test compares the records it writes with this tree's, computed here.
Skipped where there is no git checkout holding that commit (a source archive, a shallow clone).
The subprocess compiles the earlier commit's numba kernels from cold, most of the test's ~27 s
on the 2-core development machine (the runs themselves, at the scenes' full durations, take
~9 s in each tree).
"""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from evs.mjcf_gen.scene import Scene
from evs.models import runs
from evs.models.lattice_ode import LatticeODE
from tests import rk4_records
from tests.worktree import ROOT, importable, unavailable, worktree

BEFORE = "06bbcdd"  # the last commit with the three RK4s written apart
CHAIN_FRACTION = 0.125  # of the chain's RK4 stability limit (the maps' STEP_FRACTION)
# runs that diverge, one of each kind of message: the lattice at a stable timestep (the drive
# blamed), above the limit (the kinetic energy; its overflow to inf; a state that is not
# finite at the first record after it, where the compiled loop now stops), the engine above
# the limit, the chain above its limit and at a stable step
DIVERGING = [
    ("lattice", "sample_6x40", {"drive.u_max_mm": 1000, "drive.v_max_mm_s": 1e6}, "T_rec/8", True),
    ("lattice", "sample_6x40", {}, "T_rec/1", False),
    (
        "lattice",
        "sample_6x40",
        {"run.record_rate_hz": 10.0, "run.duration_ms": 200.0},
        "T_rec/100",
        False,
    ),
    (
        "lattice",
        "sample_6x40",
        {"run.record_rate_hz": 5.0, "run.duration_ms": 400.0},
        "T_rec/200",
        False,
    ),
    ("engine", "sample_6x40", {"run.duration_ms": 6.0}, "T_rec/1", False),
    ("chain", "chain_40", {}, 1.5, False),
    ("chain", "chain_40", {"drive.u_max_mm": 1000, "drive.v_max_mm_s": 1e6}, CHAIN_FRACTION, True),
]


def _lattice_timestep(scene: Scene) -> str:
    """T_rec/8, or the largest T_rec/N at or below half the lattice's RK4 stability limit."""
    period = 1.0 / scene.run.record_rate_hz
    limit = LatticeODE(scene).stable_timestep("RK4")
    return f"T_rec/{max(8, math.ceil(period / (0.5 * limit)))}"


def _runs(scene: Scene, model: str) -> bool:
    """Whether ``model`` runs ``scene`` (:func:`evs.models.runs.check`)."""
    try:
        runs.check(scene, runs.Settings(model=model))
    except ValueError:
        return False
    return True


def jobs() -> list[dict]:
    """Every shipped scene with each model that runs it, then :data:`DIVERGING`."""
    out = []
    for path in runs.shipped_scenes():
        scene = runs.load_scene(path.stem)
        for model in ("engine", "lattice", "chain"):
            if not _runs(scene, model):
                continue
            job = {"id": f"{model}-{path.stem}", "model": model, "scene": path.stem}
            if model == "chain":
                job["fraction"] = CHAIN_FRACTION
            else:
                job["timestep"] = _lattice_timestep(scene) if model == "lattice" else None
            out.append(job | {"overrides": {}, "check_timestep": True})
    for k, (model, name, over, step, check) in enumerate(DIVERGING):
        job = {"id": f"diverging-{k}", "model": model, "scene": name, "overrides": over}
        job["fraction" if model == "chain" else "timestep"] = step
        out.append(job | {"check_timestep": check})
    return out


def _before(jobs: list[dict], tmp: Path) -> Path:
    """Run ``jobs`` with the code of :data:`BEFORE` in a subprocess: the folder of its npz."""
    with worktree(BEFORE, tmp / "before") as tree:
        _, pythonpath = importable(tree, tmp)
        spec, out = tmp / "jobs.json", tmp / "records"
        spec.write_text(json.dumps(jobs))
        env = os.environ | {"PYTHONPATH": str(pythonpath)}
        script = Path(rk4_records.__file__)
        done = subprocess.run(
            [sys.executable, str(script), str(spec), str(out)],
            env=env,
            cwd=tmp,
            capture_output=True,
            text=True,
        )
        assert done.returncode == 0, done.stderr
        where = Path(json.loads((out / "evs.json").read_text())["runs"])
        assert where.resolve().is_relative_to(tree.resolve()), where  # the old code ran
    return out


def _compare(jobs: list[dict], tmp: Path) -> None:
    before = _before(jobs, tmp)
    for job in jobs:
        after = rk4_records.run(job)
        with np.load(before / f"{job['id']}.npz") as old:
            assert sorted(old.files) == sorted(after), job["id"]
            for name in old.files:
                np.testing.assert_array_equal(after[name], old[name], err_msg=job["id"])
        # not an empty case: the diverging runs diverge, the others run to the end
        assert ("error" in after) == job["id"].startswith("diverging"), job["id"]


def test_every_rk4_run_gives_the_records_it_gave_before(tmp_path):
    """Every job of :func:`jobs` against the earlier commit's, array by array, to the bit."""
    why = unavailable(BEFORE, ROOT)
    if why is not None:
        pytest.skip(f"no earlier commit to compare with: {why}")
    _compare(jobs(), tmp_path)
