"""Runs from a state: a 20 ms run equals a 10 ms run continued from its final state, in every
model; a state that does not fit its model and scene is refused in one line."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose, assert_array_equal

from evs.analysis.cli import main
from evs.models.runs import load_scene, simulate
from evs.models.state import State, StateError
from evs.models.trajectory import Trajectory

# (scene, settings) of each model's fixed-step RK4, and of a solve_ivp method
FIXED = [
    ("sample_6x40", {"model": "engine", "timestep": "T_rec/8"}),
    ("sample_6x40", {"model": "engine", "method": "Euler", "timestep": "T_rec/64"}),
    ("sample_6x40", {"model": "lattice", "method": "RK4", "timestep": "T_rec/8"}),
    ("chain_40", {"model": "chain", "method": "RK4", "timestep": "T_rec/8"}),
]
ADAPTIVE = [
    ("sample_6x40", {"model": "lattice", "method": "DOP853"}),
    ("chain_40", {"model": "chain", "method": "DOP853"}),
]
FIELDS = ("u", "v", "theta", "u_t", "v_t", "theta_t")


def _runs(name: str, settings: dict) -> tuple[Trajectory, Trajectory, Trajectory]:
    """The 20 ms run, its first 10 ms, and those 10 ms continued to 20 ms from their final
    state (velocities recorded)."""
    over = {"run.duration_ms": 20.0, "run.fields": list(FIELDS)}
    full = simulate(load_scene(name, over), **settings)
    half = simulate(load_scene(name, {**over, "run.duration_ms": 10.0}), **settings)
    rest = simulate(load_scene(name, over), **settings, initial_state=half.final_state())
    return full, half, rest


@pytest.mark.parametrize(("name", "settings"), FIXED, ids=lambda x: str(x))
def test_a_continued_fixed_step_run_is_the_whole_run_to_the_bit(name, settings):
    full, half, rest = _runs(name, settings)
    k = len(half.t) - 1  # the 10 ms record, the continued run's first
    assert rest.t[0] == half.t[-1] == full.t[k] and len(rest.t) == len(full.t) - k
    assert_array_equal(rest.t, full.t[k:])
    for f in FIELDS:
        assert_array_equal(getattr(rest, f), getattr(full, f)[k:], err_msg=f)
        assert_array_equal(getattr(half, f), getattr(full, f)[: k + 1], err_msg=f)
    a, b = rest.final_state(), full.final_state()
    assert a.t == b.t and a.layout == b.layout
    assert_array_equal(a.q, b.q)
    assert_array_equal(a.v, b.v)
    assert rest.meta["initial_state"] == {"t": half.t[-1], "model": a.model, "layout": a.layout}


@pytest.mark.parametrize(("name", "settings"), ADAPTIVE, ids=lambda x: str(x))
def test_a_continued_solve_ivp_run_is_the_whole_run_within_the_tolerance(name, settings):
    """solve_ivp steps anew from the state, so the two differ by its error control: at the
    default rtol 1e-10 (atol 1e-14 m, 1e-12 a) the largest difference relative to each field's
    largest, measured: lattice u 3.4e-13, theta 1.7e-11, theta_t 2.3e-10; chain u 3.8e-13,
    theta 7.1e-11, theta_t 1.6e-9 (the rates' error control is looser: rtol times the state's
    scale); the bound, 3e-8, is ~20x the largest."""
    full, half, rest = _runs(name, settings)
    k = len(half.t) - 1
    assert_array_equal(rest.t, full.t[k:])
    for f in FIELDS:
        ref = getattr(full, f)[k:]
        assert_allclose(getattr(rest, f), ref, rtol=0, atol=3e-8 * np.abs(ref).max(), err_msg=f)


def test_the_velocities_are_the_rates_of_the_positions():
    """u_t is du/dt: the centred difference of the 30 kHz records, second order in their
    spacing (33 us), agrees with it to the difference's own error (measured: 1.9e-4 of the
    largest u_t, 4.4e-4 of the largest theta_t; bound 5e-3, 11x and 26x)."""
    scene = load_scene("sample_6x40", {"run.record_rate_hz": 30000.0, "run.fields": list(FIELDS)})
    traj = simulate(scene, model="lattice", method="RK4", timestep="T_rec/1")
    du = (traj.u[2:] - traj.u[:-2]) / (traj.t[2:] - traj.t[:-2])[:, None, None]
    assert_allclose(du, traj.u_t[1:-1], rtol=0, atol=5e-3 * np.abs(traj.u_t).max())
    dth = (traj.theta[2:] - traj.theta[:-2]) / (traj.t[2:] - traj.t[:-2])[:, None, None]
    assert_allclose(dth, traj.theta_t[1:-1], rtol=0, atol=5e-3 * np.abs(traj.theta_t).max())


def test_a_state_of_another_model_or_shape_is_refused_in_one_line():
    scene = load_scene("sample_6x40", {"run.duration_ms": 2.0})
    lattice = simulate(scene, model="lattice", method="RK4", timestep="T_rec/8").final_state()
    with pytest.raises(StateError, match=r"^initial_state is a state of .*lattice.*engine") as e:
        simulate(scene, initial_state=lattice)
    assert "\n" not in str(e.value)
    chain = simulate(load_scene("chain_40", {"run.duration_ms": 2.0}), model="chain")
    with pytest.raises(StateError, match="does not fit"):
        simulate(scene, model="lattice", method="RK4", timestep="T_rec/8",
                 initial_state=chain.final_state())  # fmt: skip
    short = State(lattice.t, lattice.q[:-1], lattice.v[:-1], lattice.model, lattice.layout)
    with pytest.raises(StateError, match="positions"):
        simulate(scene, model="lattice", method="RK4", timestep="T_rec/8", initial_state=short)
    with pytest.raises(StateError, match="shapes"):
        State(0.0, np.zeros(3), np.zeros(4), "lattice", "x")
    late = State(1.0, lattice.q, lattice.v, lattice.model, lattice.layout)
    with pytest.raises(StateError, match=r"t = 1000 ms .* record"):
        simulate(scene, model="lattice", method="RK4", timestep="T_rec/8", initial_state=late)


def test_evs_run_from_a_saved_trajectory(tmp_path, capsys):
    """``evs run SCENE --from F.npz`` continues F's run; a file of another model is one line,
    exit 2."""
    half = tmp_path / "half.npz"
    args = ["--model", "lattice", "--method", "RK4", "--timestep", "T_rec/8"]
    assert (
        main(["run", "sample_6x40", "--set", "run.duration_ms=5", "--out", str(half), *args]) == 0
    )
    rest = tmp_path / "rest.npz"
    assert main(["run", "sample_6x40", "--set", "run.duration_ms=10", "--from", str(half),
                 "--out", str(rest), *args]) == 0  # fmt: skip
    traj = Trajectory.load(rest)
    assert traj.t[0] == pytest.approx(5e-3, rel=1e-12) and traj.t[-1] == pytest.approx(1e-2)
    assert traj.final_state().t == traj.t[-1]
    capsys.readouterr()
    assert main(["run", "sample_6x40", "--from", str(half), "--out", str(tmp_path / "x.npz")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "does not fit" in err[0] and "Traceback" not in err[0]
