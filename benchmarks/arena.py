"""How much of MuJoCo's mjData arena the engine's models use, and what a build then holds.

MuJoCo reserves an arena (its stack and constraint memory) that grows about as 48 nv^2 bytes by
default (1.7 GB at 20x100, 23 GB at 40x200, which cannot be allocated from 60x300 on), though a
model without contact touches little of it. This script measures the need: for each size and
integrator, the largest arena use (``mjData.maxuse_arena``) after ``mj_forward``, three
``mj_step`` calls, the energies and, with the engine's RK4, the sparse stability analysis; and,
in a fresh process each, the peak resident memory of compiling and stepping a 40x200 lattice
with the arena the engine now gives it (``evs.mjcf_gen.cost.arena_bytes``) and with MuJoCo's
default (where that can be allocated). It writes ``benchmarks/results/arena.json``.

    python benchmarks/arena.py            # about 2 minutes on 2 cores
    python benchmarks/arena.py --quick    # the two smallest sizes only
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
from pathlib import Path

import mujoco

from evs.mjcf_gen.build import build_spec, driven_last, free_dof_indices
from evs.mjcf_gen.cost import arena_bytes
from evs.mjcf_gen.files import atomic_write_text
from evs.mjcf_gen.stability import max_frequency
from evs.models.runs import load_scene
from evs.models.trajectory import versions

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "benchmarks" / "results" / "arena.json"
SIZES = ((6, 40), (10, 100), (20, 100), (40, 200))
INTEGRATORS = ("RK4", "Euler", "implicitfast", "mujoco-RK4")


def use(rows: int, cols: int, integrator: str, contact: bool = False) -> dict:
    """The arena's largest use, bytes, of one model (the module docstring)."""
    over = {"lattice.rows": rows, "lattice.columns": cols, "run.integrator": integrator}
    if contact:
        over |= {"physics.contact": True, "physics.visual": True}
    scene = load_scene("sample_6x40", over)
    spec = build_spec(scene, timestep=1e-6)[0]
    if not contact:
        spec.memory = arena_bytes(scene)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    for _ in range(3):
        mujoco.mj_step(model, data)
    mujoco.mj_energyPos(model, data)
    mujoco.mj_energyVel(model, data)
    if integrator == "RK4" and not contact:
        max_frequency(model, free_dof_indices(model, driven_last(scene)))
    return {
        "rows": rows,
        "columns": cols,
        "integrator": integrator,
        "contact": contact,
        "nv": int(model.nv),
        "arena_bytes": int(model.narena),
        "maxuse_arena": int(data.maxuse_arena),
        "bytes_per_dof": data.maxuse_arena / model.nv,
    }


def peak(rows: int, cols: int, sized: bool) -> dict:
    """Peak resident memory of compiling and stepping ``rows x cols`` in a fresh process."""
    code = (
        "import json, resource, time, mujoco\n"
        "from evs.models.runs import load_scene\n"
        "from evs.mjcf_gen.build import build_spec\n"
        "from evs.mjcf_gen.cost import arena_bytes\n"
        f"s = load_scene('sample_6x40', {{'lattice.rows': {rows}, 'lattice.columns': {cols}}})\n"
        "spec = build_spec(s, timestep=1e-6)[0]\n"
        f"if {sized}: spec.memory = arena_bytes(s)\n"
        "t = time.process_time(); m = spec.compile(); d = mujoco.MjData(m)\n"
        "[mujoco.mj_step(m, d) for _ in range(10)]\n"
        "print(json.dumps({'cpu_s': time.process_time() - t, 'nv': m.nv, 'arena_bytes': "
        "m.narena, 'peak_rss_mib': resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}))\n"
    )
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    if res.returncode:
        return {"rows": rows, "columns": cols, "sized": sized, "failed": res.stderr[-300:]}
    return {"rows": rows, "columns": cols, "sized": sized, **json.loads(res.stdout)}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--quick", action="store_true", help="the two smallest sizes only")
    args = p.parse_args(argv)
    sizes = SIZES[:2] if args.quick else SIZES
    uses = [use(r, c, i) for r, c in sizes for i in INTEGRATORS]
    uses += [use(r, c, "RK4", contact=True) for r, c in sizes[:3]]
    peaks = [peak(*sizes[-1], sized=True), peak(*sizes[-1], sized=False)]
    free = [u["bytes_per_dof"] for u in uses if not u["contact"]]
    doc = {
        "uses": uses,
        "peaks": peaks,
        "largest_bytes_per_dof_without_contact": max(free),
        "versions": versions(),
        "load_after": list(__import__("os").getloadavg()),
        "self_peak_rss_mib": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
    }
    atomic_write_text(OUT, json.dumps(doc, indent=2) + "\n")
    print(json.dumps({"largest_bytes_per_dof": max(free), "peaks": peaks}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
