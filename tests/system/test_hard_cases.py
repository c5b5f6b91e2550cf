"""Hard cases that must stay numerically stable.

Driven runs assert a finite state and the engine's stated energy bound (kinetic energy below
n_squares k a^2, checked at every record; a violation raises DivergenceError), plus what each
case adds. (b) and (c) also bound the recorded energy by the work the drive can have done, and,
once the drive has stopped, by RK4's own energy error. The free lattice (d) asserts the
integrators' own energy behaviour.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from evs.mjcf_gen.build import AUTO_MARGIN, compile_model, resolve_timestep
from evs.mjcf_gen.scene import Scene
from evs.mjcf_gen.stability import LIMIT
from evs.models import engine
from evs.models.engine import DivergenceError, Engine
from evs.models.runs import load_scene
from evs.models.scene_drive import drive_of

CONTACT_LIMIT = math.pi / 4 - math.radians(25.0)

# Energy after the drive has stopped (t >= t0 + 6 tau: the tanh drive has (1 - tanh 6) / 2 =
# 6e-6 of its travel left, and its velocity is sech^2(6) = 2.5e-5 of v_max), relative to the
# energy then. With no damping the energy is then constant, and what changes it is RK4's own
# error: inside the stability limit |R(i omega h)|^2 = 1 - (omega h)^6 / 72 + ... < 1, so RK4 only
# takes energy out, ~(omega h)^6 / 72 of a mode's energy per step, and at the auto timestep
# (h omega_max ~ 1) the top modes lose it fast. Measured (the values _check_energy returns,
# printed, for these tests): halving dt cuts it 28x, quartering it 1000x in (b), 3x and 60x in
# (c), so it is the integrator's. Bounds ~20x the measured drift.
STEP_DRIVE_DRIFT = 0.1  # (b) tau = dt: measured 5.1e-3 over 4 ms
NEAR_LIMIT_DRIFT = 1.2e-5  # (c): measured 6.2e-7 over 4.2 ms


def _bounded(traj, scene):
    assert np.isfinite(traj.u).all() and np.isfinite(traj.theta).all()
    assert np.abs(traj.theta).max() < math.pi / 2  # no square flips over


def _check_energy(traj, scene, drift_bound: float) -> tuple[float, float]:
    """The energy bounds of a run from rest with the impact (tanh) drive; see
    test_b_step_drive_excites_high_frequencies. Returns (max work ratio, drift)."""
    p = scene.params
    drive = drive_of(scene)
    b, b_dot, _ = drive.displacement(traj.t)
    E = traj.energy
    assert E is not None and np.isfinite(E).all()
    # MuJoCo's energy counts the driven column's kinetic energy; the work bound is on the rest
    E_free = E - 0.5 * scene.rows * p.m * b_dot**2
    V_step = scene.rows * 0.5 * p.k * b**2
    # 1e-9: rounding, for the t = 0 record, where E_free = V_step exactly
    assert np.all(E_free <= V_step * (1 + 1e-9))
    after = E[traj.t >= drive.t0 + 6 * drive.tau]
    assert len(after) >= 10
    assert np.all(np.diff(after) < 0)  # RK4 takes energy out, never puts it in
    drift = float(np.abs(after / after[0] - 1).max())
    assert drift <= drift_bound
    return float(np.max(E_free[1:] / V_step[1:])), drift


def test_a_amplitude_near_contact_limit():
    """(a) the chain soliton with theta up to 0.9 (pi/4 - theta0)."""
    A = 0.9 * CONTACT_LIMIT
    scene = load_scene(
        "soliton_chain",
        {"drive.amplitude_rad": A, "lattice.columns": 60, "run.duration_ms": 20.0},
    )
    traj = engine.simulate(scene)
    _bounded(traj, scene)
    assert np.abs(traj.theta).max() > 0.8 * A  # the large pulse is really there


def test_b_step_drive_excites_high_frequencies():
    """(b) a tanh step whose tau is one timestep.

    Energy bounds (``_check_energy``), with E MuJoCo's total energy and b(t) the drive:

    - work: the lattice starts at rest and the drive pushes monotonically, so the energy of the
      free squares (E less the driven column's kinetic energy, rows m b'^2 / 2) is the work done
      on them, and it is at most the potential of the driven column jumping to b(t) with
      everything else at rest, rows k b^2 / 2 (one hinge per row, stretched by b). For a
      linear lattice this is exact: the work is rows k b^2 / 2 less the integral of the
      neighbours' pull c.q db, and a push's step response pulls along it,
      c.q(t) = sum over modes (phi.c)^2 (1 - cos omega t) / omega^2 >= 0. Measured at most
      0.978 of it here (tau = dt: close to an instantaneous step, where it is all of it), 0.873
      in (c).
    - after the drive has stopped: no energy enters, and RK4 can only take it out: E decreases
      at every record, by at most STEP_DRIVE_DRIFT (measured 5.1e-3).
    """
    scene = load_scene("sample_6x40", {"run.duration_ms": 5.0})
    dt = resolve_timestep(scene)
    u = 1e-3
    stepped = scene.with_overrides(
        {
            "drive.u_max_m": u,
            "drive.v_max_m_s": u / (2 * dt),
            "drive.t0_ms": 0.5,
            "run.fields": ["u", "v", "theta", "energy"],
        }
    )
    traj = engine.simulate(stepped)
    _bounded(traj, stepped)
    _check_energy(traj, stepped, STEP_DRIVE_DRIFT)


def test_c_near_existence_limits():
    """(c) K = 0.33 and theta0 = 36 deg (the soliton's existence limits are 0.336, 36.7 deg).

    20 ms, so that the impact (t0 = 5.27 ms, tau = 1.76 ms) has stopped by t0 + 6 tau = 15.8 ms.
    The energy bounds of (b): the work bound at every record (measured at most 0.873 of
    rows k b^2 / 2) and, once the drive has stopped, a decrease at every record by at most
    NEAR_LIMIT_DRIFT in all (measured 6.2e-7)."""
    base = load_scene(
        "sample_6x40_noy", {"run.duration_ms": 20.0, "run.fields": ["u", "v", "theta", "energy"]}
    )
    p = base.params
    k_theta = 0.33 * p.k * p.l**2
    scene = base.with_overrides({"lattice.theta0_deg": 36.0, "lattice.k_theta_N_m_rad": k_theta})
    assert abs(scene.params.K - 0.33) < 1e-12
    traj = engine.simulate(scene)
    _bounded(traj, scene)
    _check_energy(traj, scene, NEAR_LIMIT_DRIFT)


def _free_model(integrator: str, dt: float):
    raw = {
        "lattice": {"rows": 2, "columns": 4},
        "drive": {"kind": "none"},
        "run": {
            "duration_ms": 1.0,
            "integrator": integrator,
            "timestep": dt,
            "record_rate_hz": 1000.0,
            "fields": ["u", "energy"],
        },
    }
    model = compile_model(Scene.from_dict(raw, name="free"))
    data = mujoco.MjData(model)
    rng = np.random.default_rng(11)
    data.qpos[:] = rng.normal(0, 1e-4, model.nq)
    data.qvel[:] = rng.normal(0, 1e-2, model.nv)
    return model, data


def _energies(model, data, nsteps: int, chunk: int) -> np.ndarray:
    out = []
    for _ in range(nsteps // chunk):
        mujoco.mj_step(model, data, nstep=chunk)
        mujoco.mj_forward(model, data)
        out.append(data.energy[0] + data.energy[1])
    return np.array(out)


@pytest.mark.slow
def test_d_million_steps_free_lattice():
    """(d) 1e6 steps of a free lattice from a random state. RK4 at h omega_max = 0.02 (its energy
    error per step, (h omega)^6/72, is then ~1e-12): relative error <= 1e-6. Semi-implicit Euler
    (symplectic) at h omega_max = 0.2: a bounded oscillation with no drift (fitted trend over
    the run below 1% of the oscillation's amplitude)."""
    model, _ = _free_model("RK4", 1e-6)
    from evs.mjcf_gen.stability import max_frequency

    w = max_frequency(model, np.arange(model.nv))
    for integ, hw, check in (("RK4", 0.02, "rk4"), ("Euler", 0.2, "euler")):
        model, data = _free_model(integ, hw / w)
        mujoco.mj_forward(model, data)
        E0 = data.energy[0] + data.energy[1]
        E = _energies(model, data, 1_000_000, 1000)
        rel = E / E0 - 1
        assert np.isfinite(E).all()
        if check == "rk4":
            assert np.abs(rel).max() <= 1e-6
        else:
            amp = rel.max() - rel.min()
            slope = np.polyfit(np.arange(len(rel)), rel, 1)[0] * len(rel)
            assert amp < 0.1 and abs(slope) < 0.01 * amp


def test_d_free_lattice_short():
    """(d), the part that fits the default suite: 1e5 RK4 steps at h omega_max = 0.02."""
    model, _ = _free_model("RK4", 1e-6)
    from evs.mjcf_gen.stability import max_frequency

    w = max_frequency(model, np.arange(model.nv))
    model, data = _free_model("RK4", 0.02 / w)
    mujoco.mj_forward(model, data)
    E0 = data.energy[0] + data.energy[1]
    E = _energies(model, data, 100_000, 1000)
    assert np.abs(E / E0 - 1).max() <= 1e-7


def test_e_stability_limit():
    """(e) 0.95 x the limit stays stable; 1.05 x is detected and stopped with the suggestion."""
    # 100 ms: ~440 steps, enough for rounding-level content of the top mode to grow (x1.41 a
    # step for RK4 at 1.05 x the limit) past the bound; 0.95 x the limit must not grow at all
    scene = load_scene("chain_40", {"run.duration_ms": 100.0})
    limit = Engine.load(scene).stable_timestep()

    def every_step(dt: float):  # a record every step: a timestep must divide the record period
        return scene.with_overrides({"run.record_rate_hz": 1 / dt})

    ok = engine.simulate(every_step(0.95 * limit), timestep=0.95 * limit, check_timestep=False)
    _bounded(ok, scene)
    with pytest.raises(DivergenceError) as exc:
        engine.simulate(every_step(1.05 * limit), timestep=1.05 * limit, check_timestep=False)
    assert f"{limit:.4g} s" in str(exc.value) and "use e.g." in str(exc.value)


def test_f_heavy_and_light_defects():
    """(f) one square 100x heavier and one 100x lighter (mass and rotational inertia: factor f =
    0.01): the light one sets omega_max, and the auto timestep follows.

    What physics predicts: the light square's neighbours are 100x heavier than it and barely
    move at its frequencies, so its own mode is that of a square with its neighbours clamped,
    times 1/sqrt(f) = 10. Its top one is the rotation: each of its 4 hinges is a zero-length
    spring k at a vertex (lever arm l) and a torsion spring k_theta, so
    omega_loc = sqrt((4 k l^2 + 4 k_theta) / (f J)) (its x mode, sqrt(4 k / (f m)), is lower).
    The neighbours' motion corrects this at O(f) = 1%: measured omega_max / omega_loc - 1 =
    5.4e-4, bound 1e-2. That is 8.16 x the uniform lattice's band top omega_0 (the heavy square
    only lowers its own frequency). The auto timestep is T_rec / n with
    n = ceil(T_rec omega / (AUTO_MARGIN LIMIT)): 25.17 -> 26 here and 3.08 -> 4 for omega_0, so
    dt0 / dt1 = 26 / 4 = 6.5 exactly, not 8.16 (the base timestep is rounded down by 23%)."""
    base = load_scene("sample_6x40_noy", {"run.duration_ms": 10.0})
    f = 0.01
    scene = base.with_overrides(
        {
            "lattice.defects": [
                {"row": 2, "column": 10, "mass_factor": 100.0},
                {"row": 3, "column": 20, "mass_factor": f},
            ]
        }
    )
    p = scene.params
    omega_loc = math.sqrt((4 * p.k * p.l**2 + 4 * p.k_theta) / (f * p.J))
    omega0, omega1 = Engine.load(base).omega_max, Engine.load(scene).omega_max
    assert abs(omega1 / omega_loc - 1) <= 1e-2  # measured 5.4e-4
    assert omega_loc > 5 * omega0  # the defect's mode, far above the band
    period = 1.0 / scene.run.record_rate_hz

    def substeps(omega: float) -> int:
        return math.ceil(period * omega / (AUTO_MARGIN * LIMIT[scene.run.integrator]))

    dt0, dt1 = resolve_timestep(base), resolve_timestep(scene)
    assert dt0 / dt1 == pytest.approx(substeps(omega_loc) / substeps(omega0), rel=1e-12)
    traj = engine.simulate(scene)
    _bounded(traj, scene)
    assert np.abs(traj.u[:, 2, 10]).max() < np.abs(traj.u[:, 2, 9]).max()  # the heavy one lags
