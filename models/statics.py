"""Quasi-static uniaxial compression of the discrete model, (S35)-(S37).

A square of the periodic lattice loaded by a force F at two opposite hinges, stress-free in
the other direction, rotates by theta where the moment of F balances its four torsional
springs (S35): ``F = 4 k_theta theta / (l sin(theta0 + theta))`` (S36). The strain along the
load (S37) is the springs' stretch plus the rotation's shortening, both per half-diagonal pair
2l: ``eps = F/(2 l k) + cos(theta0) - cos(theta0 + theta)``.
"""

from __future__ import annotations

import numpy as np

from evs.mjcf_gen.params import Params


def force_strain(theta: np.ndarray, params: Params) -> tuple[np.ndarray, np.ndarray]:
    """``(F, eps)`` of (S36)-(S37) at rotations ``theta`` (rad): F in N, eps dimensionless."""
    th = np.asarray(theta, dtype=float)
    F = 4.0 * params.k_theta * th / (params.l * np.sin(params.theta0 + th))
    eps = F / (2.0 * params.l * params.k) + np.cos(params.theta0) - np.cos(params.theta0 + th)
    return F, eps
