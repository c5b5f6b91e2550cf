"""Fixed-step classical RK4, compiled, apart from the forces: the lattice ODE's and the chain's.

A model gives its compiled acceleration function of positions, velocities and time,

    accel(q, v, t, drv, out, ctx):  out[:] = a(q, v, t),

``q``, ``v`` (nq,) the free dofs' positions and velocities, ``t`` the stage time, ``drv``
(nd,) the drives' values at that stage (the model's own order), ``out`` (nq,) and ``ctx`` the
model's compiled data (a tuple or namedtuple of arrays and numbers). :func:`rk4` integrates
``q' = v, v' = a(q, v, t)`` with it and knows nothing of the forces, as jax-md's integrators
take a force function: a velocity-dependent force (damping, drag) is the model's own business.

The arithmetic is RK4's on the first-order state ``y = (q, v)``, written for a second-order
system: the stage values ``y + c h k`` are ``(q + c h V, v + c h A)`` (:func:`stage`), and the
update is ``q + h/6 (V1 + 2 V2 + 2 V3 + V4)``, ``v + h/6 (A1 + 2 A2 + 2 A3 + A4)``
(:func:`update`), summed left to right. The engine's stage-timed RK4
(:class:`evs.models.engine._RK4`, which calls MuJoCo's ``mj_forward`` between the stages and so
cannot run in one compiled loop) computes its stages and update with the same two functions:
the three integrators are one, operation by operation.

How a model calls it: numba caches a function that takes a compiled function as an argument
only for one process (the argument's type is that function object), so each model writes a
small cached kernel that calls ``rk4(_its_accel, ...)``; :func:`rk4` is inlined there
(``inline="always"``, numba's IR inlining), the model's acceleration with it, and the kernel is
cached on disk as any other (``models/lattice_fast.py``, ``models/chain_fast.py``). A change to
this module is not seen by numba's on-disk cache of those kernels (numba keys a cache on its
own source file); clear the ``__pycache__`` ``*.nbi``/``*.nbc`` files after editing it.
"""

from __future__ import annotations

import sys

import numba
import numpy as np

_MAX = sys.float_info.max  # the largest finite float


@numba.njit(cache=True, inline="always")
def stage(q0, v0, c, dq, dv, q, v):  # pragma: no cover - compiled
    """An RK4 stage's state: ``q = q0 + c dq``, ``v = v0 + c dv``, element by element (the
    same two operations per element as numpy's ``q0 + c * dq``); all (nq,), ``c`` the stage's
    fraction of the step times the step (h/2 or h). ``q``, ``v`` may not alias ``dq``, ``dv``."""
    for j in range(q.shape[0]):
        q[j] = q0[j] + c * dq[j]
        v[j] = v0[j] + c * dv[j]


@numba.njit(cache=True, inline="always")
def update(q0, v0, h6, v1, v2, v3, v4, a1, a2, a3, a4, q, v):  # pragma: no cover - compiled
    """RK4's update: ``q = q0 + h6 (((v1 + 2 v2) + 2 v3) + v4)``, ``v = v0 + h6 (((a1 + 2 a2)
    + 2 a3) + a4)``, ``h6 = h / 6``, the stages' velocities ``v1..v4`` and accelerations
    ``a1..a4``; all (nq,). ``q``, ``v`` may be ``q0``, ``v0`` (in place; ``v1`` may be ``v0``:
    each element of ``v0`` is read for ``q`` before it is written). Returns whether the new
    state is finite."""
    for j in range(q.shape[0]):
        qj = q0[j] + h6 * (((v1[j] + 2.0 * v2[j]) + 2.0 * v3[j]) + v4[j])
        vj = v0[j] + h6 * (((a1[j] + 2.0 * a2[j]) + 2.0 * a3[j]) + a4[j])
        q[j] = qj
        v[j] = vj
    # in a loop of its own, counted in an integer and branch-free (not abs(x) <= max is inf
    # or NaN): it vectorises, ~0.1 us a step on the 6 x 40 sample; the same test inside the
    # loop above (a bool and math.isfinite) made the lattice's step 3% slower
    bad = 0
    for j in range(q.shape[0]):
        bad += not abs(q[j]) <= _MAX
        bad += not abs(v[j]) <= _MAX
    return bad == 0


@numba.njit(cache=True, inline="always")
def first_order(accel, ctx, t, y, drv):  # pragma: no cover - compiled
    """``f(t, y) = (v, a(q, v, t))`` of the first-order state ``y = (q, v)`` (2 nq,), as a new
    array (what ``solve_ivp`` wants), with the model's ``accel`` at the drives ``drv``."""
    m = y.shape[0]
    nq = m // 2
    out = np.empty(m)
    for k in range(nq):
        out[k] = y[nq + k]
    accel(y[:nq], y[nq:], t, drv, out[nq:], ctx)
    return out


@numba.njit(cache=True, inline="always")
def rk4(accel, ctx, q0, v0, hs, rec, ts, drv, out):  # pragma: no cover - compiled
    """Classical RK4 of ``q' = v, v' = accel(q, v, t)`` from ``(q0, v0)`` over the steps ``hs``.

    Args:
        accel: the model's compiled acceleration, ``accel(q, v, t, drv, out, ctx)`` (module
            docstring).
        ctx: the model's compiled data, passed to ``accel`` as is.
        q0, v0: (nq,) the initial positions and velocities (not written).
        hs: (nsteps,) the steps.
        rec: (nsteps,) bool, whether the state after each step is recorded.
        ts: (2 nsteps + 1,) the stage times: ``t_k``, ``t_k + hs[k]/2`` at ``2k``, ``2k + 1``,
            and the end of the last step at ``2 nsteps`` (the end of step k is ``ts[2k + 2]``).
            Any origin: the times are the caller's.
        drv: (2 nsteps + 1, nd) the drives at each stage time.
        out: (nrec, 2 nq), nrec >= rec.sum(): the state ``(q, v)`` after the r-th recorded
            step goes to ``out[r]``.

    Returns:
        The number of steps done: all, or k where the state after step k (counting from 0) is
        the first that is not finite (neither it nor a later one is recorded).
    """
    nq = q0.shape[0]
    q, v = q0.copy(), v0.copy()
    a1, a2, a3, a4 = np.empty(nq), np.empty(nq), np.empty(nq), np.empty(nq)
    v2, v3, v4, qs = np.empty(nq), np.empty(nq), np.empty(nq), np.empty(nq)
    r = 0
    for k in range(hs.shape[0]):
        h = hs[k]
        half, sixth = 0.5 * h, h / 6.0
        i = 2 * k
        accel(q, v, ts[i], drv[i], a1, ctx)
        stage(q, v, half, v, a1, qs, v2)
        accel(qs, v2, ts[i + 1], drv[i + 1], a2, ctx)
        stage(q, v, half, v2, a2, qs, v3)
        accel(qs, v3, ts[i + 1], drv[i + 1], a3, ctx)
        stage(q, v, h, v3, a3, qs, v4)
        accel(qs, v4, ts[i + 2], drv[i + 2], a4, ctx)
        if not update(q, v, sixth, v, v2, v3, v4, a1, a2, a3, a4, q, v):
            return k
        if rec[k]:
            for j in range(nq):
                out[r, j] = q[j]
                out[r, nq + j] = v[j]
            r += 1
    return hs.shape[0]
