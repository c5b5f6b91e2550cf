"""The chain model's compiled fast path: a numba right-hand side and a compiled fixed-step RK4.

The same (S8) as :class:`evs.models.chain.Chain`, which stays the numpy reference, for every
variant (``energy``, ``printed``, ``eq1``), open chain or ring, driven at square 0 and
optionally at square n-1:

* :func:`accelerations` / :func:`rhs`: ``@numba.njit(cache=True)`` kernels with plain loops
  over squares and hinges, the arithmetic of :meth:`Chain.accelerations` operation by
  operation and in its order (the hinges' stretch, shear and relative rotation first, then
  the scatters onto the left and the right squares), with the lattice kernel's vectorisable
  sin/cos (:func:`evs.models.sincos.sincos_into`, 1.1e-16 from numpy's; libm's scalar calls
  were most of the kernel's time); they differ from it by rounding
  (tests/models/test_chain_fast.py).
* :func:`simulate`: classical RK4 whose whole time loop runs in numba, the lattice's
  (:func:`evs.models.integrators.rk4`, with :func:`_accel`, the integrators' signature:
  (S8)'s forces read neither the velocities nor the time). The steps go from record to
  record: each interval between consecutive output times (and from T = 0 to the first) is
  cut into the fewest equal steps of at most ``timestep``, so every record is at an exact
  step end, whatever the output times (the step varies a little from interval to interval;
  the method stays fourth order). Before
  the loop the drives are evaluated, vectorised, at every stage time ``t_n``, ``t_n + h_n/2``,
  ``t_n + h_n`` (the forces need only the driven squares' positions; their velocities enter
  the records, filled in from the drives afterwards).
* The step must be stable: at most ``2 sqrt 2 / omega_max`` (``LIMIT["RK4"]`` of
  :mod:`evs.mjcf_gen.stability`), omega_max the chain's largest linear frequency
  (:func:`evs.models.dispersion.max_frequency`); a larger one is refused before stepping, and a
  run whose state stops being finite, or whose kinetic energy at a record exceeds ``n k a^2``
  (every square with the energy of a spring stretched by a whole spacing, the lattice's
  bound: the chain's trigonometric forces keep a blown-up state finite), raises a
  RuntimeError.

Compilation, or loading numba's on-disk cache, happens once per process in a warm-up call timed
apart from the stepping (``meta["compile_s"]``; ``meta["wall_s"]`` is the stepping alone).
"""

from __future__ import annotations

import functools
import time
from collections.abc import Callable

import numba
import numpy as np

from evs.mjcf_gen.params import normalized_preset
from evs.mjcf_gen.step_limits import LIMIT, UnstableTimestepError, is_above
from evs.models import integrators
from evs.models.chain import VARIANTS, Chain, ChainSolution
from evs.models.dispersion import max_frequency as band_max_frequency
from evs.models.drives import Drive
from evs.models.jit import compile_time
from evs.models.sincos import sincos_into

METHOD = "RK4"


# ---- the kernels -----------------------------------------------------------------------------
@numba.njit(cache=True)
def _forces(U, th, L, R, c0, t0, K, extra, FU, G, ws):  # pragma: no cover - compiled
    """``FU``, ``G`` (n,) = the generalised forces of :meth:`Chain.accelerations` (before the
    rotational mass) at ``U``, ``th`` (n,): :meth:`Chain._energy_hinges`, plus
    :meth:`Chain._printed_hinges`' term times ``extra`` where ``extra != 0``. ``c0`` = cos
    ``t0`` (theta0); ``L``, ``R`` (nh,): the hinges' squares; ``ws`` (5, max(n, nh))
    scratch."""
    n = U.shape[0]
    nh = L.shape[0]
    C, S, DX, DY, DTH = ws[0, :n], ws[1, :n], ws[2], ws[3], ws[4]
    for j in range(n):
        DX[j] = t0 + th[j]  # the angles, before DX holds the stretches
        FU[j] = 0.0
        G[j] = 0.0
    sincos_into(DX[:n], C, S)
    cc = c0
    two = 2.0 * cc
    for h in range(nh):
        a, b = L[h], R[h]
        DX[h] = U[b] - U[a] - (C[b] + C[a] - 2.0 * cc) / two
        DY[h] = (S[b] - S[a]) / two
        DTH[h] = th[a] + th[b]
    for h in range(nh):  # linear springs: the left squares, then the right ones (as _scatter)
        FU[L[h]] += DX[h]
    for h in range(nh):
        FU[R[h]] += -DX[h]
    for h in range(nh):
        a = L[h]
        G[a] += -DX[h] * S[a] / two + DY[h] * C[a] / two
    for h in range(nh):
        b = R[h]
        G[b] += -DX[h] * S[b] / two - DY[h] * C[b] / two
    kt = K / (4.0 * cc**2)
    for h in range(nh):
        G[L[h]] += -(kt * DTH[h])
    for h in range(nh):
        G[R[h]] += -(kt * DTH[h])
    c2 = cc**2
    for j in range(n):
        G[j] += (C[j] - cc) * S[j] / c2 - K * th[j] / c2
    if extra != 0.0:
        kf = extra * K / two
        for h in range(nh):
            a = L[h]
            FU[a] += -(kf * DTH[h]) * S[a]
        for h in range(nh):
            b = R[h]
            FU[b] += (kf * DTH[h]) * S[b]


@numba.njit(cache=True)
def _rhs_kernel(t, y, drv, ctx):  # pragma: no cover - compiled
    """``f(t, y) = (velocities, accelerations)`` as a new array (what ``solve_ivp`` wants):
    :func:`evs.models.integrators.first_order` with :func:`_accel`."""
    return integrators.first_order(_accel, ctx, t, y, drv)


@numba.njit(cache=True)
def _accel(q, v, t, drv, out, ctx):  # pragma: no cover - compiled
    """``out`` (2 nf,) = the accelerations ``(U'', theta'')`` of the free squares ``first ..
    stop - 1`` of a chain of ``n`` at their positions ``q = (U, theta)`` (2 nf,), the driven
    squares at ``drv = (U_0, theta_0, U_{n-1}, theta_{n-1})`` (only the driven ones are read);
    the integrators' signature (:mod:`evs.models.integrators`): (S8)'s forces read neither the
    velocities ``v`` nor the time ``t``. ``ctx = (first, stop, n, p, L, R, full)``
    (:func:`_layout`): ``p = (cos theta0, theta0, K, inv_theta_mass, extra)``, ``full``
    (9, max(n, nh)) scratch."""
    first, stop, n, p, L, R, full = ctx
    nf = stop - first
    U, th, FU, G = full[0, :n], full[1, :n], full[2, :n], full[3, :n]
    for k in range(nf):
        U[first + k] = q[k]
        th[first + k] = q[nf + k]
    if first == 1:
        U[0] = drv[0]
        th[0] = drv[1]
    if stop == n - 1:
        U[n - 1] = drv[2]
        th[n - 1] = drv[3]
    _forces(U, th, L, R, p[0], p[1], p[2], p[4], FU, G, full[4:9])
    inv = p[3]
    for k in range(nf):
        out[k] = FU[first + k]
        out[nf + k] = inv * G[first + k]


@numba.njit(cache=True)
def _rk4_kernel(ctx, q0, v0, hs, rec, ts, drv, out):  # pragma: no cover - compiled
    """:func:`evs.models.integrators.rk4` with :func:`_accel` (its arguments and return),
    compiled and cached as one kernel."""
    return integrators.rk4(_accel, ctx, q0, v0, hs, rec, ts, drv, out)


# ---- the chain as the kernels see it ---------------------------------------------------------
def _params(chain: Chain) -> np.ndarray:
    """``(cos theta0, theta0, K, inv_theta_mass, extra)``, each computed as
    :meth:`Chain.accelerations` computes it."""
    norm = chain.norm
    extra = VARIANTS[chain.variant]
    return np.array([np.cos(norm.theta0), norm.theta0, norm.K, chain.inv_theta_mass, extra])


def _layout(chain: Chain, drive: Drive | None, drive_right: Drive | None):
    """``(first, stop, n, p, L, R, scratch)``: the free squares ``first .. stop - 1`` (as
    :meth:`Chain.rhs` orders them) and the kernels' arguments: the ``ctx`` of :func:`_accel`."""
    if drive_right is not None and drive is None:
        raise ValueError("drive_right needs a drive of square 0 too (a Drive() holds it)")
    n = chain.n
    first = 0 if drive is None else 1
    stop = n - 1 if drive_right is not None else n
    L = np.ascontiguousarray(chain.left, dtype=np.int64)
    R = np.ascontiguousarray(chain.right, dtype=np.int64)
    scratch = np.zeros((9, max(n, len(L))))
    return first, stop, n, _params(chain), L, R, scratch


def _drives_at(T: float | np.ndarray, drive: Drive | None, drive_right: Drive | None):
    """``(U_0, theta_0, U_{n-1}, theta_{n-1})`` at ``T``: (4,) for a scalar, (nt, 4) for an
    array; zeros where no drive."""
    T = np.asarray(T, dtype=float)
    out = np.zeros((*T.shape, 4))
    for col, d in ((0, drive), (2, drive_right)):
        if d is not None:
            out[..., col] = d.displacement(T)[0]
            out[..., col + 1] = d.rotation(T)[0]
    return out


def accelerations(chain: Chain, U: np.ndarray, th: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """:meth:`Chain.accelerations` of one state ``U``, ``th`` (n,) by the compiled kernel:
    ``(U'', theta'')``, each (n,), the same to rounding."""
    ctx = _layout(chain, None, None)
    n = chain.n
    q = np.ascontiguousarray(np.concatenate([U, th]), dtype=np.float64)
    if q.shape != (2 * n,):
        raise ValueError(f"U and th have shapes {np.shape(U)}, {np.shape(th)}: expected ({n},)")
    out = np.empty(2 * n)
    _accel(q, np.zeros(2 * n), 0.0, np.zeros(4), out, ctx)
    return out[:n], out[n:]


def rhs(
    chain: Chain, drive: Drive | None = None, drive_right: Drive | None = None
) -> Callable[[float, np.ndarray], np.ndarray]:
    """:meth:`Chain.rhs` computed by the compiled kernel: ``y' = f(T, y)``, ``y`` the free
    squares' ``(U, theta, U', theta')`` in the same order; the same values to rounding."""
    ctx = _layout(chain, drive, drive_right)

    def f(T: float, y: np.ndarray) -> np.ndarray:
        drv = _drives_at(T, drive, drive_right)
        y = np.ascontiguousarray(y, dtype=np.float64)
        return _rhs_kernel(float(T), y, drv, ctx)

    return f


# ---- stability -------------------------------------------------------------------------------
@functools.lru_cache(maxsize=256)
def _omega(norm, variant: str) -> float:
    return band_max_frequency(norm, variant)


def max_frequency(chain: Chain) -> float:
    """omega_max of ``chain``, units of sqrt(k/m): :func:`evs.models.dispersion.max_frequency`
    of its parameters and variant."""
    return _omega(chain.norm, chain.variant)


def stable_timestep(chain: Chain) -> float:
    """RK4's largest stable step, normalised time: ``2 sqrt 2 / omega_max``."""
    return LIMIT[METHOD] / max_frequency(chain)


def step_grid(
    T_eval: np.ndarray, timestep: float, T0: float = 0.0
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """RK4's steps from ``T0`` through the output times ``T_eval`` (increasing, >= T0): each
    interval between consecutive times (and from T0 to the first) in the fewest equal steps of
    at most ``timestep``. The steps of an interval depend on its two ends only, so a run from
    an output time takes the very steps of a run from T = 0 through it.

    Returns:
        ``(hs, rec, stages)``: the steps (nsteps,), whether a record follows each (nsteps,),
        and the stage times (2 nsteps + 1,): ``t_k``, ``t_k + hs[k]/2`` at ``2k``, ``2k + 1``,
        the last output time at the end.
    """
    bounds = np.concatenate([[T0], T_eval[T_eval > T0]])
    d = np.diff(bounds)
    # the fewest steps of at most timestep; a ratio within 1e-9 of an integer counts as it,
    # so that a step count does not hang on the last bit of the times
    m = np.maximum(np.ceil(d / timestep * (1.0 - 1e-9)), 1).astype(np.int64)
    seg = np.repeat(np.arange(len(d)), m)
    within = np.arange(int(m.sum())) - np.repeat(np.cumsum(m) - m, m)
    hs = (d / m)[seg]
    starts = bounds[:-1][seg] + within * hs
    rec = np.zeros(len(hs), dtype=np.bool_)
    rec[np.cumsum(m) - 1] = True
    stages = np.empty(2 * len(hs) + 1)
    stages[0:-1:2] = starts
    stages[1::2] = starts + 0.5 * hs
    stages[-1] = bounds[-1]
    return hs, rec, stages


def _tiny():
    """The kernels' arguments for a chain of 4 squares driven at both ends (warm-ups)."""
    return _layout(Chain(n=4, norm=normalized_preset("prl2017")), Drive(), Drive())


def compile() -> dict[str, float]:
    """Compile (or load from numba's cache) both kernels; seconds each took, 0 when they were
    already compiled in this process."""
    ctx = _tiny()
    first, stop = ctx[0], ctx[1]
    y = np.zeros(4 * (stop - first))
    q, v = y[: len(y) // 2], y[len(y) // 2 :]
    one = np.ones(1)
    return {
        "rhs": compile_time(_rhs_kernel, lambda: _rhs_kernel(0.0, y, np.zeros(4), ctx)),
        "rk4": compile_time(
            _rk4_kernel,
            lambda: _rk4_kernel(
                ctx, q, v, one, one > 0, np.zeros(3), np.zeros((3, 4)), np.empty((1, len(y)))
            ),
        ),
    }


# ---- integration -----------------------------------------------------------------------------
def simulate(
    chain: Chain,
    T_end: float,
    *,
    timestep: float,
    drive: Drive | None = None,
    drive_right: Drive | None = None,
    U0: np.ndarray | None = None,
    theta0: np.ndarray | None = None,
    V0: np.ndarray | None = None,
    omega0: np.ndarray | None = None,
    T_eval: np.ndarray | None = None,
    check_timestep: bool = True,
    T0: float = 0.0,
) -> ChainSolution:
    """:meth:`Chain.simulate` by the compiled RK4 (module docstring): (S8) from ``T0``
    (default 0), recorded at ``T_eval`` (each an exact step end).

    Args:
        chain: the chain (any variant, open or ring).
        T_end: normalised end time, > 0.
        timestep: the largest step, normalised time (each interval between output times is cut
            into the fewest equal steps of at most this).
        drive, drive_right, U0, theta0, V0, omega0: as :meth:`Chain.simulate` (the state at
            ``T0``).
        T_eval: (nt,) output times, increasing, in [T0, T_end]; default 201 equally spaced.
            The run stops at the last of them.
        check_timestep: refuse a timestep above :func:`stable_timestep` before running.
        T0: the start, normalised time (:func:`step_grid`: a run from an output time of
            another run takes its steps).

    Returns:
        The :class:`ChainSolution`; its meta has ``timestep`` (the given one), ``steps``,
        ``omega_max``, ``compile_s`` and ``wall_s`` (the stepping alone).

    Raises:
        ValueError: T_end, timestep or T_eval out of range, a state of the wrong shape;
            an :class:`evs.models.divergence.UnstableTimestepError` for a timestep above the
            stability limit (``check_timestep``).
        RuntimeError: the run diverged (the module docstring).
    """
    if not (np.isfinite(T_end) and T_end > 0):
        raise ValueError(f"T_end = {T_end!r} is out of range: allowed T_end > 0")
    if not (np.isfinite(T0) and 0 <= T0 <= T_end):
        raise ValueError(f"T0 = {T0!r} is out of range: allowed 0 <= T0 <= T_end = {T_end!r}")
    if not (np.isfinite(timestep) and timestep > 0):
        raise ValueError(f"timestep = {timestep!r} is out of range: allowed timestep > 0")
    T_eval = np.linspace(T0, T_end, 201) if T_eval is None else np.asarray(T_eval, float)
    if T_eval.ndim != 1 or len(T_eval) == 0:
        raise ValueError(f"T_eval has shape {T_eval.shape}: expected (nt,) with nt >= 1")
    bad = ~np.isfinite(T_eval) | (T_eval < T0) | (T_eval > T_end)
    if bad.any() or np.any(np.diff(T_eval) <= 0):
        what = float(T_eval[bad][0]) if bad.any() else "not increasing"
        raise ValueError(
            f"T_eval = {what!r} is out of range: allowed increasing times in [T0 = {T0!r}, "
            f"T_end = {T_end!r}]"
        )
    omega = max_frequency(chain)
    limit = LIMIT[METHOD] / omega
    if check_timestep and is_above(timestep, limit):
        raise UnstableTimestepError(
            f"timestep {timestep!r} is above the RK4 stability limit {limit:.4g} "
            f"({LIMIT[METHOD]:.3g}/omega_max, omega_max = {omega:.5g}): allowed timestep <= "
            f"{limit:.4g}"
        )
    ctx = _layout(chain, drive, drive_right)
    first, stop, n = ctx[0], ctx[1], ctx[2]
    y0 = np.ascontiguousarray(
        chain.initial_state(U0, theta0, V0, omega0, first=first, stop=stop), dtype=np.float64
    )
    compile_s = compile()["rk4"] if not _rk4_kernel.overloads else 0.0
    wall = time.perf_counter()
    hs, rec, stages = step_grid(T_eval, float(timestep), float(T0))
    drv = _drives_at(stages, drive, drive_right)
    yrec = np.empty((len(T_eval), len(y0)))
    if T_eval[0] == T0:
        yrec[0] = y0
    nq = len(y0) // 2
    q0, v0 = y0[:nq], y0[nq:]
    done = _rk4_kernel(ctx, q0, v0, hs, rec, stages, drv, yrec[len(yrec) - int(rec.sum()) :])
    wall = time.perf_counter() - wall
    nf = stop - first
    kinetic = (
        0.5 * np.sum(yrec[:, 2 * nf : 3 * nf] ** 2, axis=1)
        + 0.5 * np.sum(yrec[:, 3 * nf :] ** 2, axis=1) / chain.inv_theta_mass
    )
    wild = np.flatnonzero(~(kinetic <= n))  # NaN too
    if done < len(hs) or len(wild):
        at = stages[2 * done] if done < len(hs) else T_eval[wild[0]]
        if len(wild) and T_eval[wild[0]] < at:
            at = T_eval[wild[0]]
        raise RuntimeError(
            f"RK4 diverged at T = {at:.6g} (timestep {timestep:.4g}, the RK4 stability limit "
            f"{limit:.4g}): the state is not finite or its kinetic energy is above n k a^2"
        )
    return chain.solution(
        T_eval,
        yrec,
        drive=drive,
        drive_right=drive_right,
        method=METHOD,
        timestep=float(timestep),
        steps=len(hs),
        omega_max=omega,
        compile_s=compile_s,
        wall_s=wall,
    )
