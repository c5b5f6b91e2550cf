"""The records of fixed-step RK4 runs, for ``tests/models/test_rk4_unchanged.py``: run in the test's
process with this tree's code and, as a script, in a subprocess with an earlier commit's.

    python tests/rk4_records.py JOBS.json OUT_DIR

writes ``OUT_DIR/<job id>.npz`` for each job of ``JOBS.json`` (a list of :func:`run`'s jobs)
and ``OUT_DIR/evs.json`` (where ``evs`` was imported from). Only the public API that both
trees have is used (``evs.models.runs``, ``evs.models.chain``, ``evs.models.chain_fast``,
``evs.models.scene_drive``, ``evs.models.drives``), and nothing of the tests, so that the
script runs against any commit's ``evs`` on PYTHONPATH.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np


def _chain(job: dict, scene) -> dict[str, np.ndarray]:
    """The chain's compiled RK4 (``evs.models.chain_fast.simulate``) on ``scene``, as the
    chain's scene adapter (``evs.models.chain.run_scene``) sets it up: one row of
    ``scene.columns`` squares, the scene's drives in its normalised units, recorded at its
    record times; the step ``job["fraction"]`` of the RK4 stability limit."""
    from evs.models import chain_fast
    from evs.models.chain import Chain
    from evs.models.drives import Scaled
    from evs.models.scene_drive import drive_of, drive_right_of

    p = scene.params
    ch = Chain(n=scene.columns, norm=p.normalized(), variant="energy")
    drive = Scaled(drive_of(scene), length=p.a, time=p.time_scale)
    right = drive_right_of(scene)
    if right is not None:
        right = Scaled(right, length=p.a, time=p.time_scale)
    T = scene.run.record_times() / p.time_scale
    sol = chain_fast.simulate(
        ch,
        float(T[-1]),
        timestep=job["fraction"] * chain_fast.stable_timestep(ch),
        drive=drive,
        drive_right=right,
        T_eval=T,
        check_timestep=job["check_timestep"],
    )
    fields = {"T": sol.T, "U": sol.U, "theta": sol.theta, "V": sol.V, "omega": sol.omega}
    return fields | ({"energy": sol.energy} if sol.energy is not None else {})


def run(job: dict) -> dict[str, np.ndarray]:
    """The records of one job, or its error: ``{"error": "<type>: <message>"}``.

    Args:
        job: ``id``; ``model`` (``engine``, ``lattice``: ``evs.models.runs.simulate`` with
            ``method="RK4"``; ``chain``: :func:`_chain`); ``scene`` (a shipped scene's name)
            and its ``overrides``; ``timestep`` (engine, lattice; None: the scene's) or
            ``fraction`` (chain); ``check_timestep``.
    """
    from evs.models import runs

    scene = runs.load_scene(job["scene"], job["overrides"])
    try:
        if job["model"] == "chain":
            return _chain(job, scene)
        traj = runs.simulate(
            scene,
            model=job["model"],
            method="RK4",
            timestep=job["timestep"],
            check_timestep=job["check_timestep"],
        )
    except (ValueError, RuntimeError) as exc:
        return {"error": np.array(f"{type(exc).__name__}: {exc}")}
    fields = {"t": traj.t, "u": traj.u, "v": traj.v, "theta": traj.theta}
    return fields | ({"energy": traj.energy} if traj.energy is not None else {})


def main() -> None:
    jobs_file, out = Path(sys.argv[1]), Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    import evs.models.runs

    (out / "evs.json").write_text(json.dumps({"runs": str(Path(evs.models.runs.__file__))}))
    for job in json.loads(jobs_file.read_text()):
        np.savez(out / f"{job['id']}.npz", **run(job))


if __name__ == "__main__":
    main()
