"""Quasi-static uniaxial compression of the discrete model, (S35)-(S37).

A square of the periodic lattice loaded by a force F at two opposite hinges, stress-free in
the other direction, rotates by theta where the moment of F balances its four torsional
springs (S35): ``F = 4 k_theta theta / (l sin(theta0 + theta))`` (S36). The strain along the
load (S37) is the springs' stretch plus the rotation's shortening, both per half-diagonal pair
2l: ``eps = F/(2 l k) + cos(theta0) - cos(theta0 + theta)``.
"""

from __future__ import annotations

import numpy as np

from mjcf_gen.params import Params


def force_strain(theta: np.ndarray, params: Params) -> tuple[np.ndarray, np.ndarray]:
    """``(F, eps)`` of (S36)-(S37) at rotations ``theta`` (rad): F in N, eps dimensionless."""
    th = np.asarray(theta, dtype=float)
    F = 4.0 * params.k_theta * th / (params.l * np.sin(params.theta0 + th))
    eps = F / (2.0 * params.l * params.k) + np.cos(params.theta0) - np.cos(params.theta0 + th)
    return F, eps


def measured(
    traj, scene, *, column: int | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(theta, F, eps)`` at the middle of a quasi-statically compressed lattice row 0.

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


def homogeneous_window(traj, *, theta_min: float = 0.02, tied_m: float = 1e-9) -> np.ndarray:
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
