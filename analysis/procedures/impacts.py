"""Impacts on the shipped scenes: a scene with the impact (u_max, v_max) of Figs. 1, 2 and 4,
and one row's u_j(t) of a run, as the figures show it."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from evs.mjcf_gen.scene import Scene
from evs.models.runs import load_scene
from evs.models.trajectory import Trajectory

# This procedure's version (evs.analysis.cache, "procedures"): bump it when a change here changes
# its results; a kept result of a procedure that runs this one is then computed again.
VERSION = 1
FINE_HZ = 30000.0  # record rate where velocities are differentiated from u


def impact_scene(name: str, u_mm: float, v_mm_s: float, **over) -> Scene:
    """A shipped scene with the impact (u_max, v_max); its drive starts from rest
    (``t0_ms = "auto"``, 3 tau: u_1(0) = 0.25% of u_max)."""
    drive = {"drive.u_max_mm": u_mm, "drive.v_max_mm_s": v_mm_s, "drive.t0_ms": "auto"}
    return load_scene(name, drive | over)


@dataclass(frozen=True)
class RowHistory:
    """One row's displacements u_j(t) of a run: ``t`` (s, nt) and ``u`` (m, nt x columns)."""

    t: np.ndarray
    u: np.ndarray

    @classmethod
    def of(cls, traj: Trajectory, row: int) -> RowHistory:
        """Row ``row`` (0-based) of ``traj``."""
        return cls(traj.t, traj.u[:, row])
