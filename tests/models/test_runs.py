"""The front door (models/runs.py): one signature, one meta schema, scenes by name, and
compile-once reuse that gives the same numbers as a fresh compile."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import mujoco
import numpy as np
import pytest

from evs.mjcf_gen.build import FieldMap, build_spec, set_fields, structure_key
from evs.mjcf_gen.scene import SceneError
from evs.models import engine, runs
from evs.models.model import Model
from evs.models.runs import META_KEYS, Settings, load_scene, simulate

ROOT = Path(__file__).resolve().parents[2]


def _short(name: str = "sample_6x40", **over):
    return load_scene(name, {"run.duration_ms": 2.0} | over)


@pytest.mark.parametrize(
    ("scene_name", "settings"),
    [
        ("sample_6x40", {}),
        ("sample_6x40", {"model": "lattice", "rtol": 1e-6, "atol": 1e-12}),
        ("sample_6x40", {"model": "lattice", "method": "RK4", "timestep": 1 / 3000 / 4}),
        ("chain_40", {"model": "chain", "variant": "printed"}),
    ],
)
def test_every_model_has_one_meta_schema_and_one_record_grid(scene_name, settings):
    scene = _short(scene_name)
    traj = simulate(scene, **settings)
    assert set(META_KEYS) <= set(traj.meta)
    assert traj.meta["model"] == settings.get("model", "engine")
    assert traj.meta["scene"]["hash"] == scene.content_hash()
    assert traj.meta["settings"] == Settings(**settings).as_dict()
    assert traj.meta["wall_s"] > 0 and traj.meta["build_s"] >= 0
    # one grid for all: every record period from 0 to the duration (engine: dt divides it)
    np.testing.assert_allclose(traj.t, scene.run.record_times(), rtol=0, atol=1e-15)


@pytest.mark.parametrize(
    ("settings", "message"),
    [
        ({"model": "engine", "variant": "printed"}, "variant = 'printed' does not apply"),
        ({"model": "engine", "rtol": 1e-6}, "rtol = 1e-06 does not apply to the engine"),
        ({"model": "chain", "method": "Euler"}, "method 'Euler' is not a chain method"),
        ({"model": "chain", "method": "RK4"}, "the chain model's method 'RK4' needs a timestep"),
        ({"model": "lattice", "method": "RK4"}, "the lattice model's method 'RK4' needs a"),
        ({"model": "nope"}, "unknown model 'nope': allowed engine, lattice, chain"),
        ({"model": "lattice", "rtol": -1.0}, "rtol = -1.0 is out of range"),
    ],
)
def test_settings_that_do_not_apply_are_errors(settings, message):
    with pytest.raises(ValueError, match=message):
        Settings(**settings)


@pytest.mark.parametrize("model", ["lattice", "chain"])
def test_effects_a_model_does_not_simulate_are_refused(model):
    """Damping and contact exist in the engine only: the other models refuse such a scene
    rather than return an undamped (or interpenetrating) answer."""
    damped = load_scene("sample_6x40_damped")
    with pytest.raises(ValueError, match=f"has damping, which the {model} model does not"):
        simulate(damped, model=model)
    with pytest.raises(ValueError, match=r"has contact.*allowed with engine"):
        simulate(_short(**{"physics.contact": True}), model=model)


def test_shipped_scene_by_bare_name_from_any_directory(tmp_path):
    code = (
        "from evs.models.runs import load_scene; s = load_scene('sample_6x40'); "
        "print(s.rows, s.columns)"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], cwd=tmp_path, capture_output=True, text=True, check=True
    )
    assert out.stdout.split() == ["6", "40"]
    with pytest.raises(SceneError, match=r"no such scene file or shipped scene: allowed .*chain"):
        load_scene("sample_6x41")


def _fresh(scene):
    """The engine trajectory of ``scene`` with the structure cache emptied first."""
    engine.clear_cache()
    traj = simulate(scene)
    assert traj.meta["compiled"]
    return traj


@pytest.mark.parametrize(
    "over",
    [
        {"drive.u_max_mm": 3.11, "drive.v_max_mm_s": 524.0, "drive.t0_ms": 8.9},
        {"lattice.k_N_m": 15000.0, "lattice.k_theta_N_m_rad": 0.05},
        {"lattice.m_g": 2.5, "lattice.J_g_mm2": 20.0},
        {"lattice.defects": [{"row": 2, "column": 5, "mass_factor": 3.0}]},
        {"physics.damping_N_m_s_rad": 5e-6, "run.fields": ["u", "v", "theta", "energy"]},
        {"run.timestep": 1 / 3000 / 8},
    ],
)
def test_reused_structure_gives_the_numbers_of_a_fresh_compile(over):
    """A scene that differs from the cached one only in the drive or in model fields reuses the
    compiled model, and its trajectory is bit-for-bit that of a fresh compile."""
    base = _short()
    changed = base.with_overrides(over)
    assert structure_key(changed) == structure_key(base)
    fresh = _fresh(changed)
    _fresh(base)  # now the cache holds the base scene's values
    reused = simulate(changed)
    assert not reused.meta["compiled"]
    assert reused.meta["timestep"] == fresh.meta["timestep"]
    assert np.array_equal(reused.u, fresh.u) and np.array_equal(reused.theta, fresh.theta)
    if fresh.energy is not None:
        assert np.array_equal(reused.energy, fresh.energy)


def test_set_fields_reproduces_the_compiled_fields():
    """set_fields on a model compiled from another scene of the same structure gives exactly
    the fields (and derived constants) of the scene's own compile."""
    a = _short()
    b = a.with_overrides(
        {
            "lattice.k_N_m": 12000.0,
            "lattice.m_g": 3.0,
            "lattice.defects": [{"row": 0, "column": 3, "mass_factor": 0.5}],
            "physics.damping_N_m_s_rad": 1e-5,
        }
    )
    own = build_spec(b, timestep=1e-5)[0].compile()
    other = build_spec(a, timestep=1e-5)[0].compile()
    assert set_fields(other, b, FieldMap.of(other, b))
    for name in ("tendon_stiffness", "tendon_damping", "body_mass", "body_inertia", "dof_M0"):
        np.testing.assert_array_equal(getattr(other, name), getattr(own, name), err_msg=name)
    assert other.opt.disableflags == own.opt.disableflags
    assert other.opt.enableflags == own.opt.enableflags
    # the model's own values: nothing to change, no mj_setConst
    assert not set_fields(own, b, FieldMap.of(own, b))


def test_structure_changes_recompile():
    base = _short()
    for over in ({"lattice.rows": 4}, {"physics.dofs": ["x", "rz"]}, {"lattice.theta0_deg": 20}):
        assert structure_key(base.with_overrides(over)) != structure_key(base)


def test_spec_compiled_model_equals_the_shipped_mjcf():
    """The engine compiles the MjSpec directly; the shipped MJCF (full-precision text) is the
    same model."""
    scene = load_scene("sample_6x40")
    st = engine.Structure.compile(scene)
    xml = mujoco.MjModel.from_xml_path(str(runs.MJCF_DIR / "sample_6x40.xml"))
    for name in ("body_pos", "site_pos", "body_mass", "body_inertia", "tendon_stiffness"):
        np.testing.assert_array_equal(getattr(st.model, name), getattr(xml, name), err_msg=name)


def _imports(path: Path) -> set[str]:
    out = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom) and node.module:
            out.add(node.module)
        elif isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
    return out


def test_drives_and_chain_import_nothing_that_imports_them_back():
    """The drive kinds (models/drives/) depend on nothing else in models/ but the continuum
    (the soliton drive's signal), which depends on nothing in models/; chain only on drives
    and trajectory (its scene adapter, run_scene, is given the scene's drive): the old circle
    chain -> drives -> continuum -> chain is gone (tests/system/test_architecture.py checks that no
    circle remains anywhere)."""
    models = ROOT / "models"
    for path in (models / "drives").glob("*.py"):
        used = {m for m in _imports(path) if m.startswith("evs.models")}
        allowed = ("evs.models.drives", "evs.models.continuum")
        assert all(m == "evs.models" or m.startswith(allowed) for m in used), (path, used)
    assert not {m for m in _imports(models / "continuum.py") if m.startswith("evs.models")}
    assert {m for m in _imports(models / "chain.py") if m.startswith("evs.models")} == {
        "evs.models.drives",
        "evs.models.trajectory",  # model_meta; trajectory imports nothing from models/
    }
    assert "evs.mjcf_gen.scene" not in _imports(models / "chain.py")
    for user in ("continuum.py", "scene_drive.py"):
        assert "evs.models.chain" not in _imports(models / user), user
    # trajectory imports only the state it keeps, which imports nothing from models/
    assert {m for m in _imports(models / "trajectory.py") if m.startswith("evs.models")} == {
        "evs.models.state"
    }
    assert not {m for m in _imports(models / "state.py") if m.startswith("evs.models")}
    # no module outside runs.py branches on the model's name
    for path in [*ROOT.glob("analysis/*.py"), *ROOT.glob("benchmarks/*.py")]:
        assert 'model == "' not in path.read_text(), path


def test_engine_rk4_and_compiled_lattice_rk4_are_one_integrator():
    """The stage-timed engine RK4 and the numba lattice RK4 take the same steps on the same
    equations: at dt = T_rec/2 each is ~1e-4 from the converged solution, yet they agree to
    rounding. Measured on the 20 ms sample: u 2.2e-12, theta 3.5e-12, v 3.0e-12 (this test's
    command); the bound is ~20x that."""
    scene = load_scene("sample_6x40")
    dt = 1 / 3000 / 2
    eng = simulate(scene, timestep=dt)
    lat = simulate(scene, model="lattice", method="RK4", timestep=dt)
    for name in ("u", "v", "theta"):
        a, b = getattr(eng, name), getattr(lat, name)
        assert np.abs(a - b).max() / np.abs(b).max() < 7e-11, name


def _compares_a_model_name(node: ast.AST) -> bool:
    if not isinstance(node, ast.Compare):
        return False
    sides = [node.left, *node.comparators]
    named = any(
        (isinstance(x, ast.Attribute) and x.attr == "model")
        or (isinstance(x, ast.Name) and x.id == "model")
        for x in sides
    )
    literal = any(isinstance(x, ast.Constant) and x.value in runs.MODELS for x in sides)
    return named and literal


def test_runs_has_no_branch_on_a_model_name():
    """What differs between models is in their MODELS row (refusal, check, estimate, laws,
    auto_timestep, options): runs.py never compares a model to a name."""
    tree = ast.parse((ROOT / "models" / "runs.py").read_text(encoding="utf-8"))
    bad = [n.lineno for n in ast.walk(tree) if _compares_a_model_name(n)]
    assert not bad, f"models/runs.py compares a model to a name on lines {bad}"


def test_a_model_row_must_give_its_cost_refusal_and_check():
    """No silent fall-through: a new row that leaves out its estimate, laws, refusal or check
    is a TypeError, not another model's behaviour."""
    row = runs.MODELS["lattice"]
    minimal = dict(
        name="new",
        methods=("RK45",),
        options=frozenset({"method"}),
        run=row.run,
        summary="",
        module="evs.models.lattice_ode",
    )
    full = minimal | dict(
        estimate=row.estimate, laws=row.laws, refusal=row.refusal, check=row.check
    )
    Model(**full)
    for left_out in ("estimate", "laws", "refusal", "check"):
        with pytest.raises(TypeError, match=left_out):
            Model(**{k: v for k, v in full.items() if k != left_out})


def test_default_tolerances_are_written_once():
    """The adapters' defaults are the models' own (the solvers' signatures and the meta)."""
    import inspect

    from evs.models import chain, lattice_ode

    sig = inspect.signature(lattice_ode.LatticeODE.simulate).parameters
    assert (sig["rtol"].default, sig["atol"].default) == (lattice_ode.RTOL, lattice_ode.ATOL)
    assert (
        sig["method"].default == lattice_ode.DEFAULT_METHOD == runs.MODELS["lattice"].default_method
    )
    sig = inspect.signature(chain.Chain.simulate).parameters
    assert (sig["rtol"].default, sig["atol"].default) == (chain.RTOL, chain.ATOL)
    assert sig["method"].default == chain.DEFAULT_METHOD == runs.MODELS["chain"].default_method
    lat = simulate(_short(), model="lattice")
    assert (lat.meta["rtol"], lat.meta["atol"]) == (lattice_ode.RTOL, lattice_ode.ATOL)
    ch = simulate(_short("chain_40"), model="chain")
    assert (ch.meta["rtol"], ch.meta["atol"]) == (chain.RTOL, chain.ATOL)
