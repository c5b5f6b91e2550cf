"""One place per rule: the impact's start, the models' meta keys, each model's hinge law, the
results' row runner."""

from __future__ import annotations

import ast
from pathlib import Path

import numpy as np
import pytest

from evs.mjcf_gen.params import preset
from evs.models import lattice_fast, lattice_ode
from evs.models.chain import Chain
from evs.models.drives import Impact, start_from_rest
from evs.models.runs import META_KEYS, load_scene
from evs.models.scene_drive import drive_of
from evs.models.trajectory import MODEL_META_KEYS, model_meta

ROOT = Path(__file__).resolve().parents[2]


@pytest.mark.parametrize("name", ["sample_6x40", "chain_40", "quasistatic_mirror"])
def test_shipped_impacts_start_from_rest(name):
    drive = drive_of(load_scene(name))
    assert isinstance(drive, Impact)
    assert drive.t0 == start_from_rest(drive.u_max, drive.v_max) == 3.0 * drive.tau
    # an override of the impact moves its start with it
    moved = drive_of(load_scene(name, {"drive.u_max_mm": 2.0, "drive.v_max_mm_s": 500.0}))
    assert moved.t0 == pytest.approx(3.0 * 2e-3 / (2.0 * 0.5), rel=1e-15)


def test_model_meta_writes_the_common_keys_once():
    assert META_KEYS[: len(MODEL_META_KEYS)] == MODEL_META_KEYS
    meta = model_meta("lattice", "RK4", timestep=1e-5, steps=4, nfev=16, rhs="numba")
    assert meta == {
        "model": "lattice",
        "method": "RK4",
        "timestep": 1e-5,
        "steps": 4,
        "nfev": 16,
        "rhs": "numba",
    }
    assert list(model_meta("chain", "DOP853", variant="energy", rtol=1e-10)) == [
        "model",
        "method",
        "variant",
        "rtol",
    ]


def test_lattice_hinge_law_is_the_same_in_numpy_and_numba():
    """The numpy law and the compiled kernel's law give the same forces, bit for bit."""
    ode = lattice_ode.LatticeODE(load_scene("sample_6x40"))
    rng = np.random.default_rng(1)
    gx, gy = rng.normal(size=(2, len(ode.kw))) * 1e-4
    fx, fy = ode._vertex_hinge(gx, gy)
    law = lattice_fast._vertex_hinge_force.py_func
    got = np.array([law(k, x, y) for k, x, y in zip(ode.kw, gx, gy, strict=True)])
    assert np.array_equal(got, np.stack([fx, fy], axis=1))
    energy = ode._vertex_hinge(gx, gy, energy=True)
    assert np.array_equal(energy, 0.5 * ode.kw * (gx**2 + gy**2))


def test_chain_printed_law_is_the_energy_law_plus_its_term():
    norm = preset("prl2017").normalized()
    rng = np.random.default_rng(2)
    U, th = rng.normal(size=(2, 12)) * 0.05
    energy = Chain(12, norm, "energy")
    printed = Chain(12, norm, "printed")
    FU_e, G_e = energy._energy_hinges(U, th)
    FU_p, G_p = printed._printed_hinges(U, th)
    assert np.array_equal(G_p, G_e)
    c0, S = np.cos(norm.theta0), np.sin(norm.theta0 + th)
    f = norm.K / (2 * c0) * (th[:-1] + th[1:])
    extra = np.zeros(12)
    extra[:-1] -= f * S[:-1]
    extra[1:] += f * S[1:]
    np.testing.assert_allclose(FU_p - FU_e, extra, rtol=1e-12, atol=1e-15)
    assert energy._energy_hinges(U, th, potential=True) == energy.potential(U, th)


def _functions(path: Path) -> dict[str, ast.FunctionDef]:
    tree = ast.parse(path.read_text(encoding="utf-8"))
    return {n.name: n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)}


def _calls(fn: ast.FunctionDef) -> set[str]:
    names = set()
    for n in ast.walk(fn):
        if isinstance(n, ast.Call):
            f = n.func
            names.add(f.id if isinstance(f, ast.Name) else getattr(f, "attr", ""))
    return names


def test_one_resumable_row_runner_for_the_sweeps_and_the_maps():
    """results_file.append_rows is the only row runner: the sweeps and the maps call it, and no
    other analysis module keeps its own row writer or ordered result loop."""
    analysis = ROOT / "analysis"
    sweep = _functions(analysis / "sweep.py")
    maps = _functions(analysis / "procedures" / "maps.py")
    assert "append_rows" in _calls(sweep["run_sweep"])
    assert "append_rows" in _calls(maps["compute"])
    private = {"_write_row", "_csv_line", "_ordered", "_results"}
    for path in sorted(analysis.rglob("*.py")):
        if path != analysis / "results_file.py":
            assert not private & set(_functions(path)), f"{path.name} keeps its own row runner"


def _sources(*packages: str) -> list[tuple[Path, ast.AST]]:
    return [
        (p, ast.parse(p.read_text(encoding="utf-8")))
        for package in packages
        for p in sorted((ROOT / package).rglob("*.py"))
    ]


def test_one_variants_table_each_and_no_record_period_by_hand():
    """The variants are spelled once per concept: the chain's force laws in models/chain.py
    (VARIANTS, and COMPARED, the two the project compares) and the continuum soliton's in
    models/continuum.py (SOLITON_VARIANTS); every other module takes them from there. No
    module writes the record period 1/3000 s by hand (it is the scene's)."""
    spelled, by_hand = [], []
    for path, tree in _sources("mjcf_gen", "models", "analysis"):
        for n in ast.walk(tree):
            if isinstance(n, ast.Assign | ast.AnnAssign) and isinstance(
                n.value, ast.Tuple | ast.Dict
            ):
                if isinstance(n.value, ast.Tuple):
                    elts = n.value.elts
                else:  # a table of variants: name -> a number (not a mapping per variant)
                    numbers = all(
                        isinstance(v, ast.UnaryOp)
                        or (isinstance(v, ast.Constant) and isinstance(v.value, float))
                        for v in n.value.values
                    )
                    elts = n.value.keys if numbers else []
                values = {e.value for e in elts if isinstance(e, ast.Constant)}
                if {"energy", "printed"} <= values:
                    spelled.append(path.name)
            if (
                isinstance(n, ast.BinOp)
                and isinstance(n.op, ast.Div)
                and isinstance(n.right, ast.Constant)
                and n.right.value == 3000
            ):
                by_hand.append(f"{path.name}:{n.lineno}")
    assert sorted(spelled) == ["chain.py", "chain.py", "continuum.py"]
    assert not by_hand


def _defined(path: Path) -> set[str]:
    """Top-level names ``path`` defines (functions, classes, assignments)."""
    out = set()
    for n in ast.parse(path.read_text(encoding="utf-8")).body:
        if isinstance(n, ast.FunctionDef | ast.ClassDef):
            out.add(n.name)
        elif isinstance(n, ast.Assign):
            out.update(t.id for t in n.targets if isinstance(t, ast.Name))
    return out


@pytest.mark.parametrize(
    ("home", "former", "names"),
    [
        (
            "cost.py",
            "build.py",
            {"TooLargeError", "Cost", "build_cost", "check_cost", "physical_memory", "announce"}
            | {"format_seconds", "format_bytes", "BUILD_LIMIT_S", "PROGRESS_ABOVE_S"},
        ),
        (
            "limits.py",
            "scene.py",
            {"contact_limits", "hinge_strain", "physical_limits", "describe_limits"}
            | {"STRAIN_LIMIT", "LIMITS_CHUNK"},
        ),
    ],
)
def test_mjcf_gen_by_job(home, former, names):
    """The build-cost model is in mjcf_gen/cost.py, the trajectory limits in mjcf_gen/limits.py,
    each defined once (not in build.py or scene.py)."""
    pkg = ROOT / "mjcf_gen"
    assert names <= _defined(pkg / home)
    assert not names & _defined(pkg / former)
