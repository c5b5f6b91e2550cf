"""Hard cases that must stay numerically stable (issue: "test that hard cases stay stable").

Driven runs assert a finite state and the engine's stated energy bound (kinetic energy below
n_squares k a^2, checked at every record; a violation raises DivergenceError), plus what each
case adds. The free lattice (d) asserts the integrators' own energy behaviour.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from mjcf_gen.build import compile_model, resolve_timestep
from mjcf_gen.scene import Scene
from models import engine
from models.engine import DivergenceError, Engine
from models.runs import load_scene

CONTACT_LIMIT = math.pi / 4 - math.radians(25.0)


def _bounded(traj, scene):
    assert np.isfinite(traj.u).all() and np.isfinite(traj.theta).all()
    assert np.abs(traj.theta).max() < math.pi / 2  # no square flips over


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
    """(b) a tanh step whose tau is one timestep."""
    scene = load_scene("sample_6x40", {"run.duration_ms": 5.0})
    dt = resolve_timestep(scene)
    u = 1e-3
    stepped = scene.with_overrides(
        {"drive.u_max_m": u, "drive.v_max_m_s": u / (2 * dt), "drive.t0_ms": 0.5}
    )
    traj = engine.simulate(stepped)
    _bounded(traj, stepped)


def test_c_near_existence_limits():
    """(c) K = 0.33 and theta0 = 36 deg (the soliton's existence limits are 0.336, 36.7 deg)."""
    base = load_scene("sample_6x40_noy", {"run.duration_ms": 10.0})
    p = base.params
    k_theta = 0.33 * p.k * p.l**2
    scene = base.with_overrides({"lattice.theta0_deg": 36.0, "lattice.k_theta_N_m_rad": k_theta})
    assert abs(scene.params.K - 0.33) < 1e-12
    traj = engine.simulate(scene)
    _bounded(traj, scene)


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
    from mjcf_gen.stability import max_frequency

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
    from mjcf_gen.stability import max_frequency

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
    ok = engine.simulate(scene, timestep=0.95 * limit, check_timestep=False)
    _bounded(ok, scene)
    with pytest.raises(DivergenceError) as exc:
        engine.simulate(scene, timestep=1.05 * limit, check_timestep=False)
    assert f"{limit:.4g} s" in str(exc.value) and "use e.g." in str(exc.value)


def test_f_heavy_and_light_defects():
    """(f) one square 100x heavier and one 100x lighter: the light one raises omega_max ~10x, and
    the auto timestep follows."""
    base = load_scene("sample_6x40_noy", {"run.duration_ms": 10.0})
    scene = base.with_overrides(
        {
            "lattice.defects": [
                {"row": 2, "column": 10, "mass_factor": 100.0},
                {"row": 3, "column": 20, "mass_factor": 0.01},
            ]
        }
    )
    dt0, dt1 = resolve_timestep(base), resolve_timestep(scene)
    assert 5 < dt0 / dt1 < 15
    traj = engine.simulate(scene)
    _bounded(traj, scene)
    assert np.abs(traj.u[:, 2, 10]).max() < np.abs(traj.u[:, 2, 9]).max()  # the heavy one lags
