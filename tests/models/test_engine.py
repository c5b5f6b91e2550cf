"""MuJoCo engine against the lattice ODE and the chain model, convergence order, divergence."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from evs.analysis.experiments.crosscheck import tolerance
from evs.mjcf_gen.scene import Scene, record_substeps
from evs.models import engine, lattice_ode, runs
from evs.models.engine import DivergenceError, Engine, UnstableTimestepError
from evs.models.runs import shipped_scenes
from evs.models.trajectory import Trajectory

SCENES = {p.stem: p for p in shipped_scenes()}
PERIOD = 1 / 3000.0  # record period of the shipped scenes, s

# Cross-model bounds, relative to the reference's max (analysis.metrics.relative). Each is ~20x
# the value measured with a print of the test's own expression (`.venv/bin/python -m pytest
# tests/models/test_engine.py::<test>` with the values printed). The engine's error there is RK4's
# global truncation error, which goes as dt^4 (test_rk4_converges_at_fourth_order): the
# references are at rtol 1e-11 (the lattice ODE's agrees with rtol 1e-12 to 1.0e-13, four orders
# below), so what is measured is the engine's own error and a bound ~20x above it leaves room for
# the error constant only (rounding, platform). It still fails for a drive entering at the step's
# start (2nd order, mujoco-RK4 at T_rec/32: u 1.2e-5), not for a timestep 2x too large
# (dt^4: x16, u 3.1e-8 at T_rec/16).
# 6 x 40 sample, 10 ms, RK4 at T_rec/32 against the lattice ODE (test_engine_matches_lattice_ode_*)
ENGINE_VS_LATTICE = tolerance("test_engine_matches_lattice_ode_full_sample")  # u; 1.9e-9
ENGINE_VS_LATTICE_V = 1e-7  # y displacement, relative to max|u|; measured 3.86e-9
# rotations carry the upper-band vibrations near the impactor (omega ~ 7e3-1.3e4 rad/s), whose
# RK4 phase error (h omega)^4 is the larger
ENGINE_VS_LATTICE_THETA = 1e-6  # measured 5.35e-8
# chain_40, 20 ms, RK4 at T_rec/32 against (S8), energy variant (test_engine_chain_matches_*)
ENGINE_VS_CHAIN = tolerance("test_engine_chain_matches_energy_chain")  # u; 1.94e-9
# the two mirrored rows of chain_40 differ by rounding only (MuJoCo's tendon sums), m
MIRROR_ROWS_ATOL = 5e-14  # measured 2.2e-15 m (u ~ 4e-3 m)
# chain_40, 5 ms, RK4 at T_rec/16: MuJoCo's energy against the lattice ODE's, relative to
# max E (test_energy_field_is_lattice_energy)
ENGINE_VS_LATTICE_ENERGY = 2e-7  # measured 9.0e-9


@pytest.fixture(scope="module")
def sample10():
    """The 6 x 40 sample over 10 ms and its lattice-ODE reference (DOP853, rtol 1e-11)."""
    scene = Scene.load(SCENES["sample_6x40"]).with_overrides({"run.duration_ms": 10.0})
    return scene, lattice_ode.simulate(scene, rtol=1e-11, atol=1e-15)


def _err(a: Trajectory, b: Trajectory) -> float:
    return float(np.abs(a.u - b.u).max() / np.abs(b.u).max())


def test_engine_matches_lattice_ode_full_sample(sample10):
    """5(a): RK4 at dt = T_rec/32 = 10.4 us (h omega_max = 0.14): measured global error
    1.9e-9 of the pulse (u), 5.3e-8 (theta); the reference's rtol 1e-11 is far below. Bounds:
    the module's ENGINE_VS_LATTICE*."""
    scene, ref = sample10
    traj = engine.simulate(scene, timestep=PERIOD / 32)
    assert_allclose(traj.t, ref.t, rtol=0, atol=1e-15)
    assert _err(traj, ref) <= ENGINE_VS_LATTICE
    assert np.abs(traj.v - ref.v).max() <= ENGINE_VS_LATTICE_V * np.abs(ref.u).max()
    assert np.abs(traj.theta - ref.theta).max() <= ENGINE_VS_LATTICE_THETA * np.abs(ref.theta).max()


def test_engine_chain_matches_energy_chain():
    """5(b): the mirrored chain in MuJoCo against (S8), energy variant. Same RK4 error budget
    (measured 1.9e-9; bound ENGINE_VS_CHAIN)."""
    scene = Scene.load(SCENES["chain_40"])
    ref = runs.simulate(scene, model="chain", variant="energy", rtol=1e-11, atol=1e-13)
    traj = engine.simulate(scene, timestep=PERIOD / 32)
    assert _err(traj, ref) <= ENGINE_VS_CHAIN
    # mirror rows stay tied
    assert_allclose(traj.u[:, 0], traj.u[:, 1], rtol=0, atol=MIRROR_ROWS_ATOL)


def _slope(dts, errs) -> float:
    return float(np.polyfit(np.log(dts), np.log(errs), 1)[0])


def test_rk4_converges_at_fourth_order(sample10):
    scene, ref = sample10
    dts = [PERIOD / n for n in (8, 16, 32)]
    errs = [_err(engine.simulate(scene, timestep=dt), ref) for dt in dts]
    # measured 16.8x and 16.1x per halving; asymptotically 16
    assert 3.8 <= _slope(dts, errs) <= 4.3


def test_euler_converges_at_first_order(sample10):
    scene, ref = sample10
    dts = [PERIOD / n for n in (16, 32, 64)]
    errs = [_err(engine.simulate(scene, timestep=dt, integrator="Euler"), ref) for dt in dts]
    assert 0.9 <= _slope(dts, errs) <= 1.1


def test_mujoco_rk4_with_start_of_step_drive_is_second_order(sample10):
    """MuJoCo's own RK4 sees the drive only at the start of each step (its stages move the
    driven joint with the velocity set there): 2nd order, not 4th."""
    scene, ref = sample10
    dts = [PERIOD / n for n in (8, 16, 32)]
    errs = [_err(engine.simulate(scene, timestep=dt, integrator="mujoco-RK4"), ref) for dt in dts]
    assert 1.8 <= _slope(dts, errs) <= 2.2


def test_timestep_above_limit_is_refused():
    scene = Scene.load(SCENES["chain_40"]).with_overrides({"run.duration_ms": 2.0})
    limit = Engine.load(scene).stable_timestep()
    scene = scene.with_overrides({"run.record_rate_hz": 1 / (1.05 * limit)})  # dt divides it
    with pytest.raises(UnstableTimestepError, match="above the RK4 stability limit") as exc:
        engine.simulate(scene, timestep=1.05 * limit)
    assert f"{limit:.4g}" in str(exc.value)


def test_refusal_suggests_a_timestep_that_divides_the_record_period():
    """The engine's refusal of T_rec on the sample (above 216 us) names a timestep that the
    record period accepts, in full, to be typed back in (before: 0.5 x the limit, 0.000108 s,
    which does not divide it)."""
    scene = Scene.load(SCENES["sample_6x40"]).with_overrides({"run.duration_ms": 2.0})
    with pytest.raises(UnstableTimestepError) as exc:
        engine.simulate(scene, timestep=PERIOD)
    msg = str(exc.value)
    assert msg.endswith("e.g. 8.333333333333333e-05 s (T_rec/4) or 'auto'"), msg
    assert record_substeps(8.333333333333333e-05, PERIOD) == 4


def test_divergence_is_detected_and_named():
    base = Scene.load(SCENES["chain_40"]).with_overrides({"run.duration_ms": 20.0})
    limit = Engine.load(base).stable_timestep()
    # a record every step (a timestep must divide the record period)
    scene = base.with_overrides({"run.record_rate_hz": 1 / (1.2 * limit)})
    with pytest.raises(DivergenceError) as exc:
        engine.simulate(scene, timestep=1.2 * limit, check_timestep=False)
    msg = str(exc.value)
    assert "diverged at t =" in msg and f"{1.2 * limit:.4g}" in msg and f"{limit:.4g}" in msg


def test_auto_timestep_is_stable_and_divides_record_period():
    scene = Scene.load(SCENES["sample_6x40"])
    traj = engine.simulate(scene)
    dt = traj.meta["timestep"]
    n = PERIOD / dt
    assert abs(n - round(n)) < 1e-9
    assert dt <= 0.5 * Engine.load(scene).stable_timestep() * (1 + 1e-12)
    assert np.isfinite(traj.u).all() and len(traj.t) == 61


def test_energy_field_is_lattice_energy():
    scene = Scene.load(SCENES["chain_40"]).with_overrides(
        {"run.duration_ms": 5.0, "run.fields": ["u", "theta", "energy"]}
    )
    traj = engine.simulate(scene, timestep=PERIOD / 16)
    ref = lattice_ode.simulate(scene, rtol=1e-11, atol=1e-15)
    assert traj.energy is not None and ref.energy is not None
    # MuJoCo's energy leaves out the driven column's kinetic energy only if its qvel is unset;
    # it is set, so both count the same terms. RK4 at T_rec/16: measured 9.0e-9 of max E.
    assert_allclose(
        traj.energy, ref.energy, rtol=0, atol=ENGINE_VS_LATTICE_ENERGY * ref.energy.max()
    )


def test_trajectory_npz_round_trip(tmp_path):
    scene = Scene.load(SCENES["chain_40"]).with_overrides({"run.duration_ms": 1.0})
    traj = engine.simulate(scene)
    path = traj.save(tmp_path / "t.npz")
    back = Trajectory.load(path)
    for k in ("t", "u", "v", "theta"):
        assert np.array_equal(getattr(back, k), getattr(traj, k))
    assert back.meta == traj.meta
    assert not list(tmp_path.glob(".*tmp"))  # nothing half-written left behind
