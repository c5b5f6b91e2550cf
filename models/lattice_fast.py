"""The lattice ODE's compiled fast path: the numba accelerations, right-hand side and RK4 driver.

The same forces as :class:`evs.models.lattice_ode.LatticeODE`, which stays the numpy reference
(the vertex-spring energy of its module docstring), on the lattice as the kernels see it
(:class:`CompiledLattice`, built once per lattice by :func:`arrays`):

* :func:`accelerations`: ``@numba.njit(cache=True)``, plain loops over squares and hinges, the
  arithmetic of :meth:`LatticeODE.forces` hinge by hinge, with a vectorisable sin/cos
  (:func:`evs.models.sincos.sincos_into`) and reciprocal masses (they differ from numpy's by
  rounding, ~4e-16; tests/models/test_lattice_fast.py holds them to 1e-12). Its signature is the
  integrators' (:mod:`evs.models.integrators`): ``accelerations(q, v, t, drv, out, lat)``;
  the spring forces read neither ``v`` nor ``t``, which are there for a force that does.
  The hinge laws are :func:`_vertex_hinge_force` and :func:`_anisotropic_hinge_force`, each
  the compiled twin of a numpy law of :class:`LatticeODE`.
* :func:`rhs`: ``f(t, y)`` for ``solve_ivp`` (``rhs="numba"``).
* :func:`rk4`: classical fixed-step RK4 whose whole time loop runs in numba
  (:func:`evs.models.integrators.rk4` with :func:`accelerations`), from record to record; the
  drives come from a table evaluated before the loop at every stage time (the caller's, as
  :meth:`LatticeODE._rk4_run`: the drives are Python objects).

The drives the kernels read, ``drv`` (4,): column 0's displacement (m) and paper-convention
rotation (rad), then the last column's (``[drive_right]``; 0 where it is not driven).
Compilation, or loading numba's on-disk cache, happens once per process (:func:`compile`).
"""

from __future__ import annotations

from collections import namedtuple

import numba
import numpy as np

from evs.models import integrators
from evs.models.jit import compile_time
from evs.models.sincos import sincos_into

# The lattice as the compiled kernels see it (every field a contiguous array):
#   a, b (nh,) uint64: flat square index of each hinge's vertex a and b; ra, rb, gap (nh, 2):
#   rest vertex vectors and rest gap; kw, ktw (nh,): k w and k_theta w; sx, sy, srz (nx,),
#   (ny,), (nrz,) uint64: the square of each free x, y, rz dof in state order; imx, imy, ijz:
#   the reciprocals of their mass or inertia; drv (ndrv,) uint64: the driven squares (column
#   0's, then the last column's with [drive_right]), sdrv their orientation sign, dside (ndrv,)
#   uint64 which drive moves each (0: column 0's, 1: the last column's); ws (8, n): scratch
#   (X, Y, RZ, cos, sin, Fx, Fy, Tz); aniso (bool): the anisotropic hinge law, with ksw (nh,)
#   k_s w and nax (nh, 2) the rest ligament axes.
CompiledLattice = namedtuple(
    "CompiledLattice",
    "a b ra rb gap kw ktw sx sy srz imx imy ijz drv sdrv dside ws aniso ksw nax",
)


def arrays(
    *,
    a_idx: np.ndarray,
    b_idx: np.ndarray,
    ra: np.ndarray,
    rb: np.ndarray,
    rest_gap: np.ndarray,
    kw: np.ndarray,
    ktw: np.ndarray,
    ksw: np.ndarray,
    axis: np.ndarray,
    anisotropic: bool,
    fx: np.ndarray,
    fy: np.ndarray,
    frz: np.ndarray,
    mass: np.ndarray,
    inertia: np.ndarray,
    driven_left: np.ndarray,
    driven_right: np.ndarray,
    sign: np.ndarray,
) -> CompiledLattice:
    """The arrays the compiled kernels read (:class:`CompiledLattice`), from the lattice's.

    Args:
        a_idx, b_idx: (nh,) flat square index of each hinge's vertex a and b.
        ra, rb, rest_gap: (nh, 2) m, rest vertex vectors and rest gap.
        kw, ktw, ksw: (nh,) k w (N/m), k_theta w (N m/rad), k_s w (N/m).
        axis: (nh, 2) rest ligament axes; anisotropic: whether the hinge law is
            the anisotropic one (k_s w and axis read only then).
        fx, fy, frz: (n,) bool, the free x, y, rz dofs, flat over squares.
        mass, inertia: (n,) kg, kg m^2.
        driven_left, driven_right: (n,) bool, the squares column 0's drive moves, and the
            last column's.
        sign: (n,) the squares' orientation signs.
    """

    def idx(x) -> np.ndarray:  # unsigned: numba then skips the negative-index wraparound
        return np.ascontiguousarray(x, dtype=np.uint64)

    def f64(x) -> np.ndarray:
        return np.ascontiguousarray(x, dtype=np.float64)

    sx, sy, srz = np.flatnonzero(fx), np.flatnonzero(fy), np.flatnonzero(frz)
    drv = np.concatenate([np.flatnonzero(driven_left), np.flatnonzero(driven_right)])
    dside = np.repeat([0, 1], [int(driven_left.sum()), int(driven_right.sum())])
    return CompiledLattice(
        a=idx(a_idx),
        b=idx(b_idx),
        ra=f64(ra),
        rb=f64(rb),
        gap=f64(rest_gap),
        kw=f64(kw),
        ktw=f64(ktw),
        sx=idx(sx),
        sy=idx(sy),
        srz=idx(srz),
        imx=f64(1.0 / mass[sx]),
        imy=f64(1.0 / mass[sy]),
        ijz=f64(1.0 / inertia[srz]),
        drv=idx(drv),
        sdrv=f64(sign[drv]),
        dside=idx(dside),
        ws=np.zeros((8, len(fx))),
        aniso=bool(anisotropic),
        ksw=f64(ksw),
        nax=f64(axis),
    )


# ---- the kernels -----------------------------------------------------------------------------
@numba.njit(cache=True, inline="always")
def _vertex_hinge_force(kw, gx, gy):  # pragma: no cover - compiled
    """The vertex-spring hinge law in the compiled kernel, one hinge: ``F_a = k w g = -F_b``,
    the force ``(fx, fy)`` on vertex a of a zero-length linear spring of stiffness ``kw``
    stretched by the gap ``g = (gx, gy)``. The same law as
    :meth:`evs.models.lattice_ode.LatticeODE._vertex_hinge`."""
    return kw * gx, kw * gy


@numba.njit(cache=True, inline="always")
def _anisotropic_hinge_force(kw, ksw, nx, ny, gx, gy):  # pragma: no cover - compiled
    """The anisotropic hinge law in the compiled kernel, one hinge: ``F_a = (k w n n^T +
    k_s w t t^T) g = -F_b``, n = ``(nx, ny)`` the rest ligament axis, t = ``(-ny, nx)``,
    ``kw`` = k w and ``ksw`` = k_s w. The same law as
    :meth:`evs.models.lattice_ode.LatticeODE._anisotropic_hinge`; with ``ksw == kw`` it is
    :func:`_vertex_hinge_force` to the bit (n and t are unit axes)."""
    tx, ty = -ny, nx
    gn = kw * (nx * gx + ny * gy)
    gt = ksw * (tx * gx + ty * gy)
    return gn * nx + gt * tx, gn * ny + gt * ty


@numba.njit(cache=True)
def accelerations(q, v, t, drv, out, lat):  # pragma: no cover - compiled
    """``out`` (nq,) = the accelerations of the free dofs at positions ``q`` (nq,), the driven
    columns at ``drv`` (4,) (module docstring). ``v`` (nq,) and ``t`` are not read: the spring
    forces depend on the positions alone.

    The same arithmetic as :meth:`evs.models.lattice_ode.LatticeODE.forces`, hinge by hinge;
    multiplying by the reciprocal mass instead of dividing differs from it by at most an ulp."""
    nx, ny, nrz = lat.sx.shape[0], lat.sy.shape[0], lat.srz.shape[0]
    ws = lat.ws
    X, Y, RZ, C, S, Fx, Fy, Tz = ws[0], ws[1], ws[2], ws[3], ws[4], ws[5], ws[6], ws[7]
    n = X.shape[0]
    for s in range(n):
        X[s] = 0.0
        Y[s] = 0.0
        RZ[s] = 0.0
        Fx[s] = 0.0
        Fy[s] = 0.0
        Tz[s] = 0.0
    for i in range(lat.drv.shape[0]):
        s = lat.drv[i]
        side = 2 * lat.dside[i]
        X[s] = drv[side]
        RZ[s] = lat.sdrv[i] * drv[side + 1]
    for k in range(nx):
        X[lat.sx[k]] = q[k]
    for k in range(ny):
        Y[lat.sy[k]] = q[nx + k]
    for k in range(nrz):
        RZ[lat.srz[k]] = q[nx + ny + k]
    sincos_into(RZ, C, S)
    ra, rb, gap, kw, ktw = lat.ra, lat.rb, lat.gap, lat.kw, lat.ktw
    for h in range(lat.a.shape[0]):
        a = lat.a[h]
        b = lat.b[h]
        ra0, ra1, rb0, rb1 = ra[h, 0], ra[h, 1], rb[h, 0], rb[h, 1]
        rax = C[a] * ra0 - S[a] * ra1
        ray = S[a] * ra0 + C[a] * ra1
        rbx = C[b] * rb0 - S[b] * rb1
        rby = S[b] * rb0 + C[b] * rb1
        gx = gap[h, 0] + (X[b] - X[a]) + (rbx - rb0) - (rax - ra0)
        gy = gap[h, 1] + (Y[b] - Y[a]) + (rby - rb1) - (ray - ra1)
        if lat.aniso:  # on vertex a; minus that on vertex b
            fx, fy = _anisotropic_hinge_force(
                kw[h], lat.ksw[h], lat.nax[h, 0], lat.nax[h, 1], gx, gy
            )
        else:
            fx, fy = _vertex_hinge_force(kw[h], gx, gy)
        tors = ktw[h] * (RZ[b] - RZ[a])
        Fx[a] += fx
        Fx[b] -= fx
        Fy[a] += fy
        Fy[b] -= fy
        Tz[a] += rax * fy - ray * fx + tors
        Tz[b] -= rbx * fy - rby * fx + tors
    for k in range(nx):
        out[k] = Fx[lat.sx[k]] * lat.imx[k]
    for k in range(ny):
        out[nx + k] = Fy[lat.sy[k]] * lat.imy[k]
    for k in range(nrz):
        out[nx + ny + k] = Tz[lat.srz[k]] * lat.ijz[k]


@numba.njit(cache=True)
def _rhs_kernel(t, y, drv, lat):  # pragma: no cover - compiled
    """``f(t, y) = (velocities, accelerations)`` as a new array (what ``solve_ivp`` wants):
    :func:`evs.models.integrators.first_order` with :func:`accelerations`."""
    return integrators.first_order(accelerations, lat, t, y, drv)


@numba.njit(cache=True)
def _rk4_kernel(lat, q0, v0, hs, rec, ts, drv, out):  # pragma: no cover - compiled
    """:func:`evs.models.integrators.rk4` with :func:`accelerations` (its arguments and
    return), compiled and cached as one kernel."""
    return integrators.rk4(accelerations, lat, q0, v0, hs, rec, ts, drv, out)


# ---- the Python side -------------------------------------------------------------------------
def rhs(lat: CompiledLattice, t: float, y: np.ndarray, drv: np.ndarray) -> np.ndarray:
    """``y' = f(t, y)``, ``y`` (2 nq,) the free state ``(q, v)``, the driven columns at ``drv``
    (4,) (module docstring): :meth:`evs.models.lattice_ode.LatticeODE.rhs` by the compiled
    kernel, the same forces to rounding."""
    return _rhs_kernel(float(t), np.ascontiguousarray(y, dtype=np.float64), drv, lat)


def rk4(
    lat: CompiledLattice,
    y0: np.ndarray,
    h: float,
    nsteps: int,
    rec_every: int,
    ts: np.ndarray,
    drv: np.ndarray,
) -> np.ndarray:
    """The compiled RK4 loop from ``y0 = (q, v)`` (2 nq,) over ``nsteps`` steps of ``h`` (s).

    Args:
        ts: (2 nsteps + 1,) s, the stage times ``t_0 + i h / 2``.
        drv: (2 nsteps + 1, 4) the drives at them (module docstring).
        rec_every: a record after every ``rec_every`` steps.

    Returns:
        The states (nsteps // rec_every + 1, 2 nq): ``y0``, then the state after every
        ``rec_every`` steps; NaN from the first record after a state that is not finite, where
        the loop stopped (:func:`evs.models.integrators.rk4`).
    """
    y0 = np.ascontiguousarray(y0, dtype=np.float64)
    nq = len(y0) // 2
    yrec = np.empty((nsteps // rec_every + 1, len(y0)))
    yrec[0] = y0
    hs = np.full(nsteps, float(h))
    rec = (np.arange(1, nsteps + 1) % rec_every) == 0
    q0, v0 = np.ascontiguousarray(y0[:nq]), np.ascontiguousarray(y0[nq:])
    done = _rk4_kernel(lat, q0, v0, hs, rec, ts, drv, yrec[1:])
    if done < nsteps:
        yrec[1 + done // rec_every :] = np.nan
    return yrec


def _warm_up(lat: CompiledLattice) -> tuple[np.ndarray, np.ndarray]:
    """A free state at rest and drives at 0 for one step: what a warm-up call runs on."""
    nq = len(lat.sx) + len(lat.sy) + len(lat.srz)
    return np.zeros(2 * nq), np.zeros((3, 4))


def compile_rhs(lat: CompiledLattice) -> float:
    """Compile (or load from numba's cache) the right-hand side's kernel on ``lat``: seconds,
    0 when it was already compiled in this process."""
    y, drv = _warm_up(lat)
    return compile_time(_rhs_kernel, lambda: rhs(lat, 0.0, y, drv[0]))


def compile_rk4(lat: CompiledLattice) -> float:
    """Compile (or load from numba's cache) the RK4 kernel on ``lat``: seconds, 0 when it was
    already compiled in this process."""
    y, drv = _warm_up(lat)
    return compile_time(
        _rk4_kernel, lambda: rk4(lat, y, 1e-9, 1, 1, np.array([0.0, 5e-10, 1e-9]), drv)
    )


def compile(lat: CompiledLattice) -> dict[str, float]:
    """:func:`compile_rhs` and :func:`compile_rk4`: seconds each took."""
    return {"rhs": compile_rhs(lat), "rk4": compile_rk4(lat)}
