"""State: one model's full state at one time, to run a scene from (continue a run, relaunch a
cut-out pulse, seed a collision).

A state holds the time ``t`` on the scene's clock, and every dof's position ``q`` and velocity
``v`` in the model's own layout and units (the anchors' ``initial_state``: mujoco's
``rollout(model, data, initial_state, ...)``, scipy's ``solve_ivp(fun, t_span, y0)``):

- engine: MuJoCo's ``qpos`` and ``qvel`` (m, rad; the driven joints included, which the drive
  then sets);
- lattice: the lattice ODE's free dofs, x, y and rz of the free squares then their rates (SI);
- chain: the chain's free squares' ``U``, ``theta`` then ``U'``, ``theta'`` (units of a, rad,
  and their rates in normalised time ``T = t sqrt(k/m)``).

``layout`` names the model, the lattice's size, dofs, boundaries and driven ends: everything
that orders ``q`` and ``v``, and nothing that depends on a float. A run from a state checks it
against the scene's own layout (:meth:`State.check`): a state of another model, another lattice
or the wrong shape is refused in one line. :meth:`evs.models.trajectory.Trajectory.final_state`
gives the state at a run's last record.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np


class StateError(ValueError):
    """A state that does not fit the model and scene it is run with."""


@dataclass(frozen=True)
class State:
    """A model's state at time ``t`` (module docstring).

    Attributes:
        t: s, on the scene's clock.
        q: (n,) positions, in the model's layout and units.
        v: (n,) velocities, the same layout.
        model: the model it belongs to (``engine``, ``lattice``, ``chain``).
        layout: what orders ``q`` and ``v`` (the model's ``state_layout(scene)``).

    Raises:
        StateError: ``t`` not finite, or ``q`` and ``v`` not 1-D arrays of one length.
    """

    t: float
    q: np.ndarray
    v: np.ndarray
    model: str
    layout: str

    def __post_init__(self) -> None:
        if not (isinstance(self.t, int | float | np.floating) and math.isfinite(self.t)):
            raise StateError(f"state t = {self.t!r}: allowed a finite time, s")
        q = np.array(self.q, dtype=float)
        v = np.array(self.v, dtype=float)
        if q.ndim != 1 or q.shape != v.shape:
            raise StateError(
                f"state q and v have shapes {q.shape} and {v.shape}: expected (n,) and (n,)"
            )
        q.flags.writeable = False
        v.flags.writeable = False
        object.__setattr__(self, "t", float(self.t))
        object.__setattr__(self, "q", q)
        object.__setattr__(self, "v", v)

    def check(self, model: str, layout: str, n: int) -> None:
        """Refuse this state unless it is ``model``'s, in ``layout``, with ``n`` positions.

        Raises:
            StateError: one line naming both layouts.
        """
        if self.model != model or self.layout != layout:
            raise StateError(
                f"initial_state is a state of {self.layout} ({self.model} model): it does not "
                f"fit {layout} ({model} model); allowed a state of that model and scene, e.g. "
                "its own Trajectory.final_state()"
            )
        if len(self.q) != n:
            raise StateError(
                f"initial_state has {len(self.q)} positions: the {model} model's {layout} has {n}"
            )

    def as_meta(self) -> dict[str, Any]:
        """``t``, ``model`` and ``layout`` (a Trajectory file keeps q and v as arrays)."""
        return {"t": self.t, "model": self.model, "layout": self.layout}
