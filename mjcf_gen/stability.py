"""Largest linear frequency of a compiled model and the largest stable timestep.

The stiffness is the finite-difference Jacobian of MuJoCo's own passive force at rest,
``K = -d qfrc_passive / d qpos`` (central differences), restricted to the free dofs; with the
mass matrix M from ``mj_fullM`` the highest frequency is ``omega_max = sqrt(max eig(K, M))``.
For this lattice it is close to ``l sqrt(8 k / J)``, but it is computed from the model, so it
holds for any scene (defects, other stiffnesses, the mirrored chain).

Stability limits on ``h omega_max`` for an undamped oscillator: semi-implicit (symplectic)
Euler 2; classical RK4 2 sqrt 2 = 2.83 (where its stability region meets the imaginary axis).
implicitfast is treated like Euler here: without damping its update of positions is the same
semi-implicit one.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
from scipy.linalg import eigh

LIMIT = {
    "Euler": 2.0,
    "implicitfast": 2.0,
    "RK4": 2.0 * math.sqrt(2.0),
    "mujoco-RK4": 2.0 * math.sqrt(2.0),
}


def stiffness_matrix(model: mujoco.MjModel, *, h: float = 1e-7) -> np.ndarray:
    """``-d qfrc_passive / d qpos`` at ``qpos0``: (nv, nv). Slide and hinge joints only.

    The springs are linear in the vertex positions, so central differences are exact up to the
    rotation's curvature (O(h^2) relative) and rounding (O(eps / h))."""
    if model.nq != model.nv:
        raise ValueError("stiffness_matrix needs a model with nq == nv (slide and hinge joints)")
    data = mujoco.MjData(model)
    K = np.zeros((model.nv, model.nv))
    for k in range(model.nv):
        cols = []
        for s in (h, -h):
            data.qpos[:] = model.qpos0
            data.qpos[k] += s
            data.qvel[:] = 0
            mujoco.mj_fwdPosition(model, data)
            mujoco.mj_fwdVelocity(model, data)
            cols.append(data.qfrc_passive.copy())
        K[:, k] = -(cols[0] - cols[1]) / (2 * h)
    return 0.5 * (K + K.T)


def max_frequency(model: mujoco.MjModel, free_dofs: np.ndarray | None = None) -> float:
    """Largest linear angular frequency, rad/s, of the free dofs (default all)."""
    K = stiffness_matrix(model)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    M = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, M)
    idx = np.arange(model.nv) if free_dofs is None else np.asarray(free_dofs)
    lam = eigh(K[np.ix_(idx, idx)], M[np.ix_(idx, idx)], eigvals_only=True)
    return float(math.sqrt(max(lam.max(), 0.0)))


def stable_timestep(
    model: mujoco.MjModel, integrator: str, free_dofs: np.ndarray | None = None
) -> float:
    """Largest stable timestep, s, for ``integrator``: ``LIMIT[integrator] / omega_max``."""
    if integrator not in LIMIT:
        raise ValueError(f"unknown integrator {integrator!r}: allowed {', '.join(LIMIT)}")
    if free_dofs is None:
        free_dofs = free_dof_indices(model)
    return LIMIT[integrator] / max_frequency(model, free_dofs)


def free_dof_indices(model: mujoco.MjModel) -> np.ndarray:
    """Dofs of the squares not in the driven column 0 (bodies named ``square_<i>_<j>``)."""
    out = []
    for jnt in range(model.njnt):
        body = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, model.jnt_bodyid[jnt]) or ""
        parts = body.split("_")
        if len(parts) == 3 and parts[0] == "square" and int(parts[2]) > 0:
            out.append(model.jnt_dofadr[jnt])
    return np.array(out, dtype=int)
