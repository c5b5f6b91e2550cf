"""Engine time per step with each effect on and off, and where a step's time goes.

For the 6x40 sample (impact (4.10 mm, 1166 mm/s), 20 ms, stage-timed RK4 at the auto
timestep), each variant switches one effect relative to the baseline scene (dofs x, y, rz; no
contact, damping, visual geoms or energy): y dofs off, contact on, damping on, visual geoms on,
energy on. Time per step is the median over 5 runs of the stepping time divided by the steps.
MuJoCo's own timers (``data.timer``) split a step of MuJoCo's Euler (``mj_step``) into its
stages. Writes ``benchmarks/results/effects.json``.

Run: ``.venv/bin/python benchmarks/effects.py`` (about 1 minute).
"""

from __future__ import annotations

import json
import statistics
import sys
from pathlib import Path

import mujoco

from evs.mjcf_gen.build import compile_model
from evs.models.runs import load_scene, simulate
from evs.models.trajectory import versions

VARIANTS = {
    "baseline (x, y, rz; nothing else)": {},
    "y dofs off (x, rz)": {"physics.dofs": ["x", "rz"]},
    "contact on": {"physics.contact": True},
    "damping on": {"physics.damping_N_m_s_rad": 5e-6},
    "visual geoms on": {"physics.visual": True},
    "energy on": {"run.fields": ["u", "v", "theta", "energy"]},
}


def per_step(scene, repeats: int = 5) -> dict:
    times, steps = [], 0
    for _ in range(repeats):
        traj = simulate(scene)
        times.append(traj.meta["wall_s"])
        steps = traj.meta["steps"]
    return {
        "us_per_step": statistics.median(times) / steps * 1e6,
        "steps": steps,
        "repeats_s": times,
    }


def timers(scene, nstep: int = 2000) -> dict:
    model = compile_model(scene.with_overrides({"run.integrator": "Euler"}))
    data = mujoco.MjData(model)
    for _ in range(nstep):
        mujoco.mj_step(model, data)
    out = {}
    for name, t in mujoco.mjtTimer.__members__.items():
        if name == "mjNTIMER":
            continue
        tm = data.timer[int(t)]
        if tm.number:
            out[name.removeprefix("mjTIMER_").lower()] = float(tm.duration / tm.number * 1e6)
    return out


def main() -> int:
    base = load_scene("sample_6x40")
    res = {"scene": "sample_6x40", "integrator": "RK4 (stage-timed, 4 mj_forward per step)"}
    rows = {}
    for name, over in VARIANTS.items():
        scene = base.with_overrides(over) if over else base
        rows[name] = per_step(scene)
        print(f"{name:36s} {rows[name]['us_per_step']:8.1f} us/step", flush=True)
    res["variants"] = rows
    res["mj_step_timers_us"] = timers(base)
    print("MuJoCo timers, mj_step (Euler), us per call:", res["mj_step_timers_us"])
    res["versions"] = versions()
    out = Path(__file__).with_name("results") / "effects.json"
    out.write_text(json.dumps(res, indent=1) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
