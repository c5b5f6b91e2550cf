"""The Python around the compiled loops. A warm lattice RK4 run assembles
its Trajectory with array operations over all records (``LatticeODE.trajectory``), which must
give the per-record reference (``LatticeODE._full`` and ``LatticeODE.energy``, record by record)
to rounding; the lattice's drive-free arrays are built once per lattice. A sweep hands its
runs to the workers in batches sized from their measured time, its rows still in order."""

from __future__ import annotations

import csv
import time
from pathlib import Path

import mujoco
import numpy as np
import pytest

from evs.analysis import backends, results_file, sweep
from evs.mjcf_gen import limits
from evs.models import engine, lattice_ode
from evs.models.lattice_ode import LatticeODE
from evs.models.runs import load_scene

# The vectorised records against the per-record reference, relative to each field's max
# (test_trajectory_is_the_per_record_assembly): u, v, theta are the same copies (measured 0:
# identical bits, the drive's tanh on an array and on a scalar agree here), the energy the same
# sums in another order: measured at most 1.1e-15 (soliton_rotates; 1.5e-16 to 2.2e-16 the
# others); 30x.
ASSEMBLY_RTOL = 3e-14

FIELDS = {"run.fields": ["u", "v", "theta", "energy"], "run.duration_ms": 4.0}
CASES = {
    "sample": ("sample_6x40", {}),
    "both_ends": ("collision_6x40", {}),  # [drive_right]: the last column driven too
    "periodic": ("sample_6x40", {"physics.lateral": "periodic"}),
    "mirror": (  # two mirrored rows, y free, the right end clamped; the sample's impact
        "quasistatic_mirror",
        {"run.record_rate_hz": 3000.0, "drive.u_max_mm": 4.1, "drive.v_max_mm_s": 1166.0},
    ),
    "soliton_rotates": ("soliton_chain", {}),  # a drive that rotates column 0
    "anisotropic": ("sample_6x40", {"physics.k_s_over_k": 4.0}),
}


def _reference(ode: LatticeODE, t: np.ndarray, states: np.ndarray):
    """The per-record assembly the vectorised one replaced: _full and energy at each record."""
    shape = (len(t), ode.rows, ode.cols)
    U, V, TH, E = np.zeros(shape), np.zeros(shape), np.zeros(shape), np.zeros(len(t))
    for k, tk in enumerate(t):
        X, Y, RZ, *_ = ode._full(tk, states[k])
        U[k], V[k] = X.reshape(ode.rows, ode.cols), Y.reshape(ode.rows, ode.cols)
        TH[k] = ode.sign * RZ.reshape(ode.rows, ode.cols)
        E[k] = ode.energy(tk, states[k])
    return U, V, TH, E


@pytest.mark.parametrize("case", sorted(CASES))
def test_trajectory_is_the_per_record_assembly(case):
    name, over = CASES[case]
    scene = load_scene(name, {**FIELDS, **over})
    ode = LatticeODE(scene)
    t, states, meta = ode.integrate(method="RK4", timestep="T_rec/8")
    traj = ode.trajectory(t, states, meta)
    new_fields = (traj.u, traj.v, traj.theta, traj.energy)
    for new, ref in zip(new_fields, _reference(ode, t, states), strict=True):
        scale = max(float(np.abs(ref).max()), 1e-300)
        assert np.abs(new - ref).max() <= ASSEMBLY_RTOL * scale
    assert np.abs(traj.energy).max() > 0 and np.abs(traj.u).max() > 0  # not an empty case


def test_energies_in_chunks_are_the_energies(monkeypatch):
    """A chunk smaller than the records (a large lattice's) changes nothing but the order."""
    scene = load_scene("sample_6x40", FIELDS)
    ode = LatticeODE(scene)
    t, states, _ = ode.integrate(method="RK4", timestep="T_rec/8")
    pos, vel = ode.full_records(t, states)
    whole = ode.energies(pos, vel)
    monkeypatch.setattr(lattice_ode, "ENERGY_CHUNK", 7 * ode.n)  # 7 records at a time
    assert np.array_equal(ode.energies(pos, vel), whole)


def test_full_records_refuses_states_of_the_wrong_shape():
    ode = LatticeODE(load_scene("sample_6x40"))
    with pytest.raises(ValueError, match=r"states has shape \(3, 5\): expected \(3, "):
        ode.full_records(np.zeros(3), np.zeros((3, 5)))


def test_the_lattice_is_built_once_and_the_drives_are_each_scenes_own():
    """A second scene of the same lattice (another drive) shares its arrays but not its drive;
    another lattice builds its own."""
    a = LatticeODE(load_scene("sample_6x40"))
    b = LatticeODE(load_scene("sample_6x40", {"drive.u_max_mm": 2.0}))
    c = LatticeODE(load_scene("sample_6x40", {"physics.lateral": "periodic"}))
    assert b.a_idx is a.a_idx and b._lat is a._lat
    assert b.drive != a.drive and b.drive.u_max == pytest.approx(2e-3)
    assert c.a_idx is not a.a_idx and len(c.a_idx) != len(a.a_idx)
    right = LatticeODE(load_scene("collision_6x40"))  # [drive_right]: the last column held
    assert right.nx == a.nx - a.rows and right.drive_right is not None


# ---- sweeps: runs handed out in batches sized from their measured time ----------------------
LATTICE_SPEC = """
base = "sample_6x40"
[model]
model = "lattice"
method = "RK4"
timestep = 1.6666666666666666e-4
[set]
"run.duration_ms" = 3.0
"drive.t0_ms" = "auto"
[axes]
"drive.u_max_mm" = {start = 2.0, stop = 5.0, num = 6}
"drive.v_max_mm_s" = {start = 400.0, stop = 1600.0, num = 8}
[[metrics]]
name = "lateral"
"""


def _rows(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as fh:
        return [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(fh)]


def test_batch_size_is_sized_from_the_run_time_and_shrinks_at_the_end():
    assert results_file.batch_size(None, 1000, 2, 0.2) == 1  # nothing timed yet
    assert results_file.batch_size(0.004, 1000, 2, 0.2) == 50  # 0.2 s of 4 ms runs
    assert results_file.batch_size(0.004, 1000, 2, 0.0) == 1  # batch_s 0: one run at a time
    assert results_file.batch_size(1e-7, 10**6, 2, 0.2) == results_file.MAX_BATCH
    assert results_file.batch_size(0.004, 40, 2, 0.2) == 10  # the tail: remaining / (2 workers)
    assert results_file.batch_size(0.004, 3, 2, 0.2) == 1
    assert results_file.batch_size(0.5, 1000, 2, 0.2) == 1  # a run longer than a batch


class _Shuffled(backends._Serial):
    """A batched backend that finishes the futures in flight last-submitted first (as workers
    of different speeds would), recording each batch's size."""

    batched = True
    workers = 2

    def __init__(self) -> None:
        self.sizes: list[int] = []

    def submit(self, fn, arg):
        if fn is results_file._run_batch:
            self.sizes.append(len(arg[1]))
        return super().submit(fn, arg)

    def wait(self, futures: set) -> set:
        return {max(futures, key=id)}  # one of them, not the first submitted


def _slow_square(x: float) -> dict:
    time.sleep(0.002)
    return {"y": x * x, "status": "ok"}


def test_batched_rows_are_written_in_order_as_one_at_a_time(tmp_path, monkeypatch):
    monkeypatch.setattr(results_file, "BATCH_S", 0.02)  # ~10 runs of 2 ms a batch
    cols = ["index", "key", "x", "y", "status"]
    todo = [({"index": i, "key": f"{i:x}", "x": float(i)}, float(i)) for i in range(60)]
    backend = _Shuffled()
    results_file.append_rows(tmp_path / "b.csv", cols, backend, _slow_square, todo)
    results_file.append_rows(tmp_path / "s.csv", cols, backends._Serial(), _slow_square, todo)
    assert (tmp_path / "b.csv").read_text() == (tmp_path / "s.csv").read_text()
    assert backend.sizes[:4] == [1, 1, 1, 1] and max(backend.sizes) > 3  # timed, then batches
    assert backend.sizes[-1] == 1 and sum(backend.sizes) == 60


def test_a_batched_sweep_is_the_one_run_at_a_time_sweep_and_resumes(tmp_path, monkeypatch):
    """The lattice sweep on 2 workers in batches, on 2 workers one run at a time (BATCH_S 0)
    and on 1 worker: the same rows in the same order; a sweep killed after some rows (its
    results.csv cut to them and a torn line) resumes to the same file."""
    spec = tmp_path / "spec.toml"
    spec.write_text(LATTICE_SPEC)
    one = sweep.run_sweep(spec, tmp_path / "one", workers=1)
    batched = sweep.run_sweep(spec, tmp_path / "batched", workers=2)
    monkeypatch.setattr(results_file, "BATCH_S", 0.0)
    single = sweep.run_sweep(spec, tmp_path / "single", workers=2)
    assert one.ok == batched.ok == single.ok == 48
    want = _rows(tmp_path / "one" / "results.csv")
    assert _rows(tmp_path / "batched" / "results.csv") == want
    assert _rows(tmp_path / "single" / "results.csv") == want
    monkeypatch.setattr(results_file, "BATCH_S", 0.05)
    part = tmp_path / "part"
    part.mkdir()
    lines = (tmp_path / "one" / "results.csv").read_text().splitlines(keepends=True)
    (part / "results.csv").write_text("".join(lines[:12]) + lines[12][:30])  # 11 rows + torn
    res = sweep.run_sweep(spec, part, workers=2)
    assert res.done == 48 - 11 and res.ok == 48
    assert _rows(part / "results.csv") == want


# ---- the engine: the stage-timed RK4 without its Python overheads ---------------------------
ENGINE_CASES = {
    "sample_energy": ("sample_6x40", {"run.fields": ["u", "v", "theta", "energy"]}),
    "both_ends": ("collision_6x40", {}),  # [drive_right]
    "soliton_rotates": ("soliton_chain", {}),  # column 0's rz driven too
    "euler": ("sample_6x40", {"run.integrator": "Euler", "run.timestep": "T_rec/16"}),
}


def _engine_reference(scene, timestep):
    """The engine's loop as it was: Engine.set_drive, rk4_step (or mujoco_step) and record,
    step by step."""
    eng = engine.Engine.load(scene, timestep=timestep)
    dt, run = eng.timestep, scene.run
    nsteps = round(run.duration / dt)
    rec_steps = np.minimum(np.round(run.record_times() / dt).astype(int), nsteps)
    d = eng.data
    mujoco.mj_resetData(eng.model, d)
    eng.set_drive(0.0)
    out, energy, k = [], [], 0
    for n in range(nsteps + 1):
        t = n * dt
        while k < len(rec_steps) and rec_steps[k] == n:
            d.time = t
            eng.set_drive(t)
            mujoco.mj_forward(eng.model, d)
            energy.append(d.energy[0] + d.energy[1])
            out.append(eng.record())
            k += 1
        if n == nsteps:
            break
        eng.rk4_step(t, dt) if scene.run.integrator == "RK4" else eng.mujoco_step(t)
    u, v, th = (np.array([r[i] for r in out]) for i in range(3))
    return u, v, th, np.array(energy)


@pytest.mark.parametrize("case", sorted(ENGINE_CASES))
def test_the_engine_loop_is_its_step_by_step_reference_to_the_bit(case):
    """The same operations in the same order on the free dofs, the drive from tables evaluated
    once: the same records, bit for bit (measured: identical in every case)."""
    name, over = ENGINE_CASES[case]
    scene = load_scene(name, {"run.duration_ms": 3.0, **over})
    ts = None if "run.timestep" in over else "T_rec/2"
    traj = engine.simulate(scene, timestep=ts)
    u, v, th, energy = _engine_reference(scene, ts)
    assert np.array_equal(traj.u, u) and np.array_equal(traj.v, v)
    assert np.array_equal(traj.theta, th)
    if traj.energy is not None:
        assert np.array_equal(traj.energy, energy)
    assert np.abs(traj.u).max() > 0


def test_the_engine_stops_a_diverging_run_as_before():
    """The cheap per-record test lets the reference check (_diverged) name the cause."""
    base = load_scene("chain_40", {"run.duration_ms": 20.0})
    limit = engine.Engine.load(base).stable_timestep()
    scene = base.with_overrides({"run.record_rate_hz": 1 / (1.2 * limit)})  # a record a step
    with pytest.raises(engine.DivergenceError, match=r"diverged at t = .* ms \((kinetic|the s)"):
        engine.simulate(scene, timestep=1.2 * limit, check_timestep=False)


# ---- the limit checks: finite records take a faster path to the same extremes -------------
@pytest.mark.parametrize("shape", [(61, 6, 40), (5, 1, 9), (7, 4, 1), (3, 1, 1)])
def test_finite_limits_are_the_per_hinge_extremes(shape):
    """limits._finite_extremes (the strain's extremes from squared centre distances) against
    limits._extremes (hinge_strain at every hinge), the reference; records big enough to pass
    both limits. Measured 4.4e-16 (a square root against hypot); 10x."""
    rng = np.random.default_rng(3)
    a = 0.01
    u, v = rng.normal(0, 3e-3, shape), rng.normal(0, 3e-3, shape)
    theta = rng.normal(0, 0.4, shape)
    fast = limits._finite_extremes(a, u, v, theta)
    ref = limits._extremes(a, u, v, theta)
    for name in ("theta", "strain"):
        for got, want in zip(fast[name], ref[name], strict=True):
            np.testing.assert_allclose(got, want, rtol=0, atol=4.4e-15, equal_nan=True)


def test_limits_of_records_with_non_finite_values_skip_them():
    """A non-finite value takes the reference path: it is skipped, the finite values of its
    record still count."""
    scene = load_scene("sample_6x40")
    rng = np.random.default_rng(4)
    u, v = rng.normal(0, 1e-4, (2, 9, 6, 40))
    theta = rng.normal(0, 0.05, (9, 6, 40))
    clean = limits.physical_limits(scene, np.arange(9) * 1e-4, u, v, theta)
    theta[4, 2, 7], u[6, 0, 0] = np.nan, np.inf
    theta[5, 1, 1] = 2.0  # past the contact limit, in a record that is finite
    dirty = limits.physical_limits(scene, np.arange(9) * 1e-4, u, v, theta)
    assert dirty["exceeded"] == ["contact"] and dirty["t_exceeded"] == pytest.approx(5e-4)
    assert dirty["theta_max"] == 2.0 and clean["exceeded"] == []
    assert dirty["strain_max"] is not None and np.isfinite(dirty["strain_max"])
