"""Fig. S9: the engine's quasi-static compression against the force-strain curve (S36)-(S37).

The scene ``quasistatic_mirror`` compresses a mirrored two-row lattice slowly; at its middle
hinge the rotation, the force and the strain are measured (:func:`measured`) and kept while the
lattice is still in its homogeneous state (:func:`homogeneous_window`).
"""

from __future__ import annotations

import sys
from dataclasses import dataclass

import numpy as np

from evs.analysis import cache
from evs.analysis.experiments.result import Result as _Result
from evs.mjcf_gen.params import Params
from evs.mjcf_gen.scene import Scene
from evs.models import statics
from evs.models.runs import load_scene
from evs.models.trajectory import Trajectory

SCENE = "quasistatic_mirror"
EXPECTED_WARNING = (
    "figS9: the compression goes on past the homogeneous window, until the squares would touch; "
    "the warning about the contact limit that follows is expected (the figure shows the window)"
)


def measured(
    traj: Trajectory, scene: Scene, *, column: int | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(theta, F, eps)`` at the middle of a quasi-statically compressed lattice row 0, to
    compare with (S36)-(S37) (:func:`evs.models.statics.force_strain`).

    theta is the mean |theta| of the two squares of the middle horizontal hinge, F the
    compressive x-force in that hinge (``-k g_x`` of its zero-length spring), and eps the
    shortening of their centre distance over 2l, (S37)'s strain.
    """
    p = scene.params
    lat = scene.lattice
    j = scene.columns // 2 - 1 if column is None else column
    h = lat.hinges()
    hinge = next(k for k in range(len(h)) if not h.vertical[k] and h.ia[k] == 0 and h.ja[k] == j)
    F = np.empty(len(traj.t))
    for k in range(len(traj.t)):
        d = np.stack([traj.u[k], traj.v[k]], axis=-1)
        F[k] = -p.k * lat.hinge_gaps(d, lat.sign() * traj.theta[k])[hinge, 0]
    theta = 0.5 * (np.abs(traj.theta[:, 0, j]) + np.abs(traj.theta[:, 0, j + 1]))
    eps = -(traj.u[:, 0, j + 1] - traj.u[:, 0, j]) / (2.0 * p.l)
    return theta, F, eps


def homogeneous_window(
    traj: Trajectory, *, theta_min: float = 0.02, tied_m: float = 1e-9
) -> np.ndarray:
    """Samples where the compressed mirrored lattice is still in its homogeneous state: the two
    rows tied to ``tied_m`` (an antisymmetric, buckling mode grows exponentially from rounding
    once that state is unstable) and the rotation above ``theta_min`` (below it the ramp's
    start-up ringing is as large as the static response). Returns a (nt,) bool mask."""
    tied = np.abs(traj.u[:, 0] - traj.u[:, 1]).max(axis=1) < tied_m
    broken = np.flatnonzero(~tied)
    ok = np.ones(len(traj.t), bool)
    if broken.size:
        ok[broken[0] :] = False
    theta = np.abs(traj.theta[:, 0, traj.theta.shape[2] // 2])
    return ok & (theta > theta_min)


def curve(params: Params, n: int = 300) -> tuple[np.ndarray, np.ndarray]:
    """(S36)-(S37) from theta = 0 to contact (pi/4 - theta0): ``(F in N, eps)``."""
    th = np.linspace(0, np.pi / 4 - params.theta0, n)
    return statics.force_strain(th, params)


@dataclass(frozen=True)
class Result(_Result):
    """The engine's quasi-static compression: (theta, F, eps) per record, the mask of the
    homogeneous window, and (S36)-(S37) (``F_s36`` in N against ``eps_s37``)."""

    figures = ("figS9_force_strain",)

    params: Params
    theta: np.ndarray
    F: np.ndarray
    eps: np.ndarray
    window: np.ndarray
    F_s36: np.ndarray
    eps_s37: np.ndarray


def result(params: Params, theta, F, eps, window) -> Result:
    """A :class:`Result` from the measured arrays, with (S36)-(S37) for ``params``."""
    F_s36, eps_s37 = curve(params)
    return Result(params, theta, F, eps, window, F_s36, eps_s37)


def compute() -> Result:
    """The quasi-static engine run of ``quasistatic_mirror`` (cached), measured."""
    scene = load_scene(SCENE)
    if not cache.path_for(scene, "engine").exists():  # the run, with its warning, is next
        print(EXPECTED_WARNING, file=sys.stderr, flush=True)
    traj = cache.trajectory(scene, "engine")
    theta, F, eps = measured(traj, scene)
    return result(scene.params, theta, F, eps, homogeneous_window(traj))
