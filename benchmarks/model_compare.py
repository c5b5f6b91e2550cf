"""Whether two MuJoCo versions compile the shipped scenes to the same model, by physics.

A MuJoCo upgrade changes ``MjSpec.to_xml``'s text (the shipped ``models/mjcf/*.xml`` are
regenerated), so the text is no evidence that the model is the same. This script dumps, for
every shipped scene and from three sources, every numeric array of the compiled ``MjModel``
(``model.opt`` and ``model.stat`` too, and the sizes ``nq``, ``nv``, ...) and the passive
force, the acceleration and 20 steps of a fixed random state, and (with ``--runs``) the
records of the engine's runs in :data:`RUNS` (contact included: no shipped scene has geoms):

* ``xml``: ``MjModel.from_xml_path`` of the MJCF file in ``--xml-dir`` (default the shipped
  ``models/mjcf``);
* ``text``: :func:`evs.mjcf_gen.build.compile_model`, the text this version's ``to_xml`` writes;
* ``spec``: ``evs.models.engine.Structure.compile``, the MjSpec the engine compiles.

``compare`` then reports, per scene, source and field, whether the two dumps are equal and
the largest absolute and relative difference; fields that exist in one version only are
listed apart (a new version adds fields its predecessor did not have); ``within_a`` is how far a
1-ulp change of the contact run's drive moves that run within the first dump's version (a
buckling run amplifies rounding, so its records are compared against that). Run, once with each
version installed::

    .venv/bin/python benchmarks/model_compare.py dump /tmp/mj40.npz --runs
    .venv/bin/python benchmarks/model_compare.py dump /tmp/mj41.npz --runs
    .venv/bin/python benchmarks/model_compare.py compare /tmp/mj40.npz /tmp/mj41.npz

``compare`` writes ``benchmarks/results/model_compare.json`` (``--out``).
"""

from __future__ import annotations

import argparse
import datetime
import json
import math
import os
import sys
from pathlib import Path

import numpy as np

OUT = Path(__file__).with_name("results") / "model_compare.json"
SOURCES = ("xml", "text", "spec")
# The random state the forward check starts from: qpos N(0, 1e-3), qvel N(0, 1e-2).
SEED = 20
STEPS = 20
# Engine runs whose records are compared (``--runs``): label, shipped scene, overrides. The
# last two are tests/models/test_effects.py's contact scene (pushed past the contact limit, squares
# touch and the lattice buckles), the second with the drive 1 ulp larger: how far rounding alone
# moves that run within one version (``compare``: ``within_a``).
_CONTACT = {"drive.v_max_mm_s": 60.0, "physics.contact": True}
RUNS = (
    ("run_sample_6x40", "sample_6x40", {}),
    ("run_sample_6x40_damped", "sample_6x40_damped", {}),
    ("run_collision_6x40", "collision_6x40", {}),
    ("run_contact", "quasistatic_mirror", _CONTACT | {"drive.u_max_mm": 30.0}),
    (
        "run_contact_nudged",
        "quasistatic_mirror",
        _CONTACT | {"drive.u_max_mm": math.nextafter(30.0, 31.0)},
    ),
)
NUDGED = "_nudged"


def model_arrays(model) -> dict[str, np.ndarray]:
    """Every numeric array of ``model``, its ``opt`` and ``stat``, and its integer sizes."""
    out: dict[str, np.ndarray] = {}
    for name in dir(model):
        if name.startswith("_"):
            continue
        try:
            value = getattr(model, name)
        except Exception:  # an accessor that needs arguments or is not a field
            continue
        if isinstance(value, np.ndarray) and value.dtype.kind in "biuf":
            out[name] = np.array(value)
        elif isinstance(value, (int, float)) and not isinstance(value, bool):
            out[name] = np.array(value)
    for prefix, struct in (("opt", model.opt), ("stat", model.stat)):
        for name in dir(struct):
            if name.startswith("_"):
                continue
            value = getattr(struct, name)
            if isinstance(value, (int, float, np.ndarray)) and not callable(value):
                arr = np.asarray(value)
                if arr.dtype.kind in "biuf":
                    out[f"{prefix}.{name}"] = np.array(arr)
    return out


def forward_arrays(model) -> dict[str, np.ndarray]:
    """The passive force, acceleration and tendon lengths at a fixed random state, and the
    state after :data:`STEPS` steps of the model's own integrator and timestep."""
    import mujoco

    data = mujoco.MjData(model)
    rng = np.random.default_rng(SEED)
    data.qpos[:] = model.qpos0 + rng.normal(0.0, 1e-3, model.nq)
    data.qvel[:] = rng.normal(0.0, 1e-2, model.nv)
    mujoco.mj_forward(model, data)
    out = {
        "forward.qfrc_passive": data.qfrc_passive.copy(),
        "forward.qacc": data.qacc.copy(),
        "forward.ten_length": data.ten_length.copy(),
    }
    for _ in range(STEPS):
        mujoco.mj_step(model, data)
    out["forward.qpos_after_steps"] = data.qpos.copy()
    out["forward.qvel_after_steps"] = data.qvel.copy()
    return out


def run_arrays(name: str, over: dict) -> dict[str, np.ndarray]:
    """The records of the engine's run of scene ``name`` with ``over``, and its timestep."""
    from evs.models.runs import load_scene, simulate

    traj = simulate(load_scene(name, over), model="engine")
    out = {f: getattr(traj, f) for f in ("t", "u", "v", "theta") if getattr(traj, f) is not None}
    return out | {"timestep": np.array(traj.meta["timestep"])}


def dump(path: Path, xml_dir: Path | None, runs: bool = False) -> None:
    """Write every scene's arrays from every source (see the module docstring) to ``path``;
    with ``runs``, the records of :data:`RUNS` too."""
    import mujoco

    from evs.mjcf_gen.build import compile_model
    from evs.models import engine
    from evs.models.runs import MJCF_DIR, load_scene, shipped_scenes

    xml_dir = xml_dir or MJCF_DIR
    arrays: dict[str, np.ndarray] = {"mujoco_version": np.array(mujoco.__version__)}
    for scene_path in shipped_scenes():
        name = scene_path.stem
        scene = load_scene(name)
        models = {
            "xml": mujoco.MjModel.from_xml_path(str(xml_dir / f"{name}.xml")),
            "text": compile_model(scene),
            "spec": engine.Structure.compile(scene).model,
        }
        for source, model in models.items():
            for field, arr in (model_arrays(model) | forward_arrays(model)).items():
                arrays[f"{name}/{source}/{field}"] = arr
        print(f"{name}: {len(arrays)} arrays so far", flush=True)
    for label, name, over in RUNS if runs else ():
        for field, arr in run_arrays(name, over).items():
            arrays[f"{label}/engine/{field}"] = np.asarray(arr)
        model = compile_model(load_scene(name, over))
        for field, arr in (model_arrays(model) | forward_arrays(model)).items():
            arrays[f"{label}/text/{field}"] = arr
        print(f"{label}: run", flush=True)
    np.savez_compressed(path, **arrays)
    print(f"wrote {path} (mujoco {mujoco.__version__})")


def difference(a: np.ndarray, b: np.ndarray) -> dict:
    """``equal`` (bit for bit), and for floats the largest absolute difference and that over
    the largest magnitude of ``a``; a shape change is reported as such."""
    if a.shape != b.shape:
        return {"equal": False, "shape": [list(a.shape), list(b.shape)]}
    equal = bool(np.array_equal(a, b, equal_nan=a.dtype.kind == "f"))
    out: dict = {"equal": equal}
    if not equal and a.size:
        d = np.abs(a.astype(float) - b.astype(float))
        scale = float(np.abs(a.astype(float)).max())
        out["max_abs"] = float(np.nanmax(d))
        out["max_rel"] = float(np.nanmax(d)) / scale if scale else None
        out["changed"] = int(np.count_nonzero(d))
        out["size"] = int(a.size)
    return out


def compare(path_a: Path, path_b: Path) -> dict:
    """Per scene and source: the fields that differ (with :func:`difference`), the number that
    are equal, and the fields found in one dump only."""
    a, b = np.load(path_a), np.load(path_b)
    keys_a, keys_b = set(a.files) - {"mujoco_version"}, set(b.files) - {"mujoco_version"}
    models: dict[str, dict] = {}
    for key in sorted(keys_a | keys_b):
        scene, source, field = key.split("/", 2)
        entry = models.setdefault(
            f"{scene}/{source}", {"equal": 0, "differ": {}, "only_a": [], "only_b": []}
        )
        if key not in keys_b:
            entry["only_a"].append(field)
        elif key not in keys_a:
            entry["only_b"].append(field)
        else:
            diff = difference(a[key], b[key])
            if diff["equal"]:
                entry["equal"] += 1
            else:
                entry["differ"][field] = diff
    within = {}  # a run against its nudged twin, in dump a: what rounding alone changes
    for key in sorted(keys_a):
        label, source, field = key.split("/", 2)
        twin = f"{label}{NUDGED}/{source}/{field}"
        if source == "engine" and twin in keys_a:
            within.setdefault(f"{label}/engine vs {label}{NUDGED}/engine", {})[field] = difference(
                a[key], a[twin]
            )
    return {
        "a": {"file": str(path_a), "mujoco": str(a["mujoco_version"])},
        "b": {"file": str(path_b), "mujoco": str(b["mujoco_version"])},
        "models": models,
        "within_a": within,
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    d = sub.add_parser("dump", help="write this MuJoCo's compiled arrays of the shipped scenes")
    d.add_argument("npz", type=Path)
    d.add_argument("--xml-dir", type=Path, default=None, help="MJCF files (default the shipped)")
    d.add_argument("--runs", action="store_true", help="also the records of the engine's RUNS")
    c = sub.add_parser("compare", help="compare two dumps; write the JSON")
    c.add_argument("a", type=Path)
    c.add_argument("b", type=Path)
    c.add_argument("--out", type=Path, default=OUT)
    args = ap.parse_args(argv)
    if args.cmd == "dump":
        dump(args.npz, args.xml_dir, args.runs)
        return 0
    doc = {
        "command": " ".join(["python", *sys.argv]),
        "date": datetime.datetime.now().isoformat(timespec="seconds"),
        "loadavg": list(os.getloadavg()),
        **compare(args.a, args.b),
    }
    args.out.write_text(json.dumps(doc, indent=1) + "\n")
    for model, e in doc["models"].items():
        differ = ", ".join(
            f"{f} ({v.get('max_abs', 'shape')})" for f, v in sorted(e["differ"].items())
        )
        print(
            f"{model}: {e['equal']} equal, {len(e['differ'])} differ"
            + (f": {differ}" if differ else "")
            + (f"; only in a: {e['only_a']}" if e["only_a"] else "")
            + (f"; only in b: {e['only_b']}" if e["only_b"] else "")
        )
    for pair, fields in doc["within_a"].items():
        worst = {f: v.get("max_abs", 0.0) for f, v in fields.items()}
        print(f"within a ({doc['a']['mujoco']}), {pair}: max abs {worst}")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
