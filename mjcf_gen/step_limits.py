"""The stability limit of each fixed-step integrator, and when a timestep is above it.

A fixed step ``h`` is stable on an undamped linear oscillator of frequency omega while
``h omega`` is at most the integrator's :data:`LIMIT`: semi-implicit (symplectic) Euler 2;
classical RK4 2 sqrt 2 = 2.83 (where its stability region meets the imaginary axis).
implicitfast is treated like Euler here: without damping its update of positions is the same
semi-implicit one. A model's largest stable timestep is ``LIMIT[method] / omega_max``, omega_max
its largest linear frequency (the engine's from MuJoCo, :mod:`evs.mjcf_gen.stability`; the
lattice ODE's and the chain's from their own forces). This module imports no MuJoCo, so that a
model that uses these limits alone (the chain) does not depend on it.
"""

from __future__ import annotations

import math

LIMIT = {
    "Euler": 2.0,
    "implicitfast": 2.0,
    "RK4": 2.0 * math.sqrt(2.0),
    "mujoco-RK4": 2.0 * math.sqrt(2.0),
}
# A timestep counts as above the limit past this relative margin (a limit computed twice agrees
# to rounding, ~1e-16).
ABOVE_RTOL = 1e-12


class UnstableTimestepError(ValueError):
    """A requested fixed timestep is above its integrator's stability limit (the one class of
    every model: the engine, the lattice ODE and the chain; re-exported by
    :mod:`evs.models.divergence`)."""


def is_above(dt: float, limit: float) -> bool:
    """Whether the timestep ``dt`` is above the stability ``limit`` (same units)."""
    return dt > limit * (1 + ABOVE_RTOL)
