"""The metrics' arguments (evs.analysis.metrics): the scene is the trajectory's (checked by
shape and content hash, or read from its meta when not given), and rows and squares are
refused, in one line naming the argument, its value and what is allowed, when they are out of
range or of the wrong type. (The metrics' values are tested in tests/analysis/test_sweep.py.)"""

from __future__ import annotations

import pytest

from evs.analysis import metrics
from evs.models.runs import load_scene, simulate
from evs.models.trajectory import Trajectory

# A scene whose parameters are not the base scene's (k doubled: a faster pulse), so that a
# metric given the base scene would read the trajectory in the wrong units.
STIFF = {"lattice.k_N_m": 2 * 19235.0}
# each metric with the parameters it needs on sample_6x40
CALLS = {
    "pulse": {},
    "maxima": {"squares": [1, 20]},
    "arrival": {"square": 20},
    "lateral": {},
    "energy_drift": {},
    "diff": {"set": {"physics.dofs": ["x", "rz"]}},
}


@pytest.fixture(scope="module")
def stiff():
    scene = load_scene("sample_6x40", STIFF)
    return scene, simulate(scene)


def test_every_metric_is_covered():
    assert set(CALLS) == set(metrics.METRICS)


@pytest.mark.parametrize("name", list(CALLS))
def test_a_scene_that_is_not_the_trajectorys_is_refused(stiff, name):
    """The easy slip of the Python API: the base scene instead of the overridden one. Before,
    pulse gave the base scene's c silently (its time scale on the stiff run's records)."""
    scene, traj = stiff
    base = load_scene("sample_6x40")
    with pytest.raises(ValueError) as exc:
        metrics.METRICS[name].fn(traj, base, **CALLS[name])
    msg = str(exc.value)
    assert "\n" not in msg
    assert msg == (
        f"metric {name}: trajectory was recorded from scene hash {scene.content_hash()} "
        f"('sample_6x40'), not {base.content_hash()} ('sample_6x40') (the same scene with "
        "other keys: overrides such as --set differ): allowed a trajectory of this scene, or "
        "no scene (the trajectory's own)"
    )
    with pytest.raises(TypeError) as exc:
        metrics.METRICS[name].fn(traj, "sample_6x40", **CALLS[name])
    assert str(exc.value) == (
        f"metric {name}: scene = 'sample_6x40' is not a Scene (str): allowed a Scene "
        "(evs.models.runs.load_scene) or none (the trajectory's own)"
    )


def test_without_a_scene_a_metric_reads_the_trajectorys(stiff, tmp_path):
    """No scene given: the trajectory's own, from its meta (also after a save and a load)."""
    scene, traj = stiff
    right = metrics.pulse(traj, scene)
    assert metrics.pulse(traj) == right
    assert metrics.compute({"name": "pulse"}, traj) == right
    back = Trajectory.load(traj.save(tmp_path / "stiff.npz"))
    assert metrics.maxima(back, squares=[1, 20]) == metrics.maxima(traj, scene, squares=[1, 20])
    # what the slip gave before: c in the base scene's units (time scale sqrt(m/k)), sqrt 2 off
    base = load_scene("sample_6x40")
    assert base.params.time_scale / scene.params.time_scale == pytest.approx(2**0.5, rel=1e-12)
    unscened = Trajectory(t=traj.t, u=traj.u, v=traj.v, theta=traj.theta)
    with pytest.raises(
        ValueError,
        match=r"^metric lateral: trajectory has no scene in its metadata: pass the scene too$",
    ):
        metrics.lateral(unscened)


@pytest.mark.parametrize(
    ("name", "kwargs", "error", "message"),
    [
        ("pulse", {"row": 6}, ValueError, "row = 6 is out of range: allowed 0..5 (0-based)"),
        ("pulse", {"row": -1}, ValueError, "row = -1 is out of range: allowed 0..5 (0-based)"),
        ("pulse", {"row": "2"}, TypeError, "row = '2' is a str, not an int: allowed 0..5"),
        ("diff", {"row": 2.0}, TypeError, "row = 2.0 is a float, not an int: allowed 0..5"),
        ("maxima", {"squares": 20}, TypeError, "squares = 20 is an int, not a list: allowed a "
         "list of squares 1..40, e.g. [20]"),
        ("maxima", {"squares": [1, 41]}, ValueError, "square 41 is out of range: allowed 1..40 "
         "(1-based: 1 is the driven column)"),
        ("maxima", {"squares": []}, ValueError, "squares = []: allowed a list of squares 1..40"),
        ("arrival", {"square": 41}, ValueError, "square 41 is out of range: allowed 1..40"),
        ("arrival", {"square": 0}, ValueError, "square 0 is out of range: allowed 1..40"),
        ("arrival", {"square": "20"}, TypeError, "square '20' is a str, not an int"),
        ("arrival", {"square": 20, "row": True}, TypeError, "row = True is a bool, not an int"),
    ],
)  # fmt: skip
def test_rows_and_squares_out_of_range_or_of_the_wrong_type(stiff, name, kwargs, error, message):
    """Before: numpy's IndexError or TypeError, or silently row 5 (row = -1, keyed c_row-1)
    and NaN (square = 0)."""
    scene, traj = stiff
    params = {k: v for k, v in CALLS[name].items() if k not in kwargs} | kwargs
    with pytest.raises(error) as exc:
        metrics.METRICS[name].fn(traj, scene, **params)
    assert str(exc.value).startswith(f"metric {name}: {message}"), exc.value
    assert "\n" not in str(exc.value)
