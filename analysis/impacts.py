"""Impacts on the shipped scenes: a scene with the impact (u_max, v_max) of Figs. 1, 2 and 4."""

from __future__ import annotations

from evs.mjcf_gen.scene import Scene
from evs.models.runs import load_scene

FINE_HZ = 30000.0  # record rate where velocities are differentiated from u


def impact_scene(name: str, u_mm: float, v_mm_s: float, **over) -> Scene:
    """A shipped scene with the impact (u_max, v_max); its drive starts from rest
    (``t0_ms = "auto"``, 3 tau: u_1(0) = 0.25% of u_max)."""
    drive = {"drive.u_max_mm": u_mm, "drive.v_max_mm_s": v_mm_s, "drive.t0_ms": "auto"}
    return load_scene(name, drive | over)
