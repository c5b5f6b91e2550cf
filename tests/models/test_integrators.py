"""The compiled fixed-step RK4 (models/integrators.py) apart from any model: a forced, damped
oscillator, whose acceleration reads the velocity and the time, against its exact solution
(fourth order, from any start time), and the stop at the first state that is not finite.
Its bit-for-bit identity with the three RK4s it replaced is tests/models/test_rk4_unchanged.py's."""

from __future__ import annotations

import numba
import numpy as np

from evs.models import integrators

# q'' = -w^2 q - 2 g q' + F cos(W t), each of the nq dofs with its own w (ctx = (w, g, F, W))
G, F, W = 0.3, 0.7, 1.3


@numba.njit(cache=True)
def _forced(q, v, t, drv, out, ctx):  # pragma: no cover - compiled
    w, g, f, om = ctx
    for j in range(q.shape[0]):
        out[j] = -(w[j] ** 2) * q[j] - 2.0 * g * v[j] + f * np.cos(om * t) + drv[0]


@numba.njit(cache=True)
def _blows_up(q, v, t, drv, out, ctx):  # pragma: no cover - compiled
    """Finite until t reaches ctx[0], then infinite."""
    for j in range(q.shape[0]):
        out[j] = -q[j] if t < ctx[0] else np.inf


@numba.njit(cache=True)
def _rk4_forced(ctx, q0, v0, hs, rec, ts, drv, out):  # pragma: no cover - compiled
    return integrators.rk4(_forced, ctx, q0, v0, hs, rec, ts, drv, out)


@numba.njit(cache=True)
def _rk4_blows_up(ctx, q0, v0, hs, rec, ts, drv, out):  # pragma: no cover - compiled
    return integrators.rk4(_blows_up, ctx, q0, v0, hs, rec, ts, drv, out)


def _steady(w: np.ndarray, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The forced oscillator's steady state ``Re(F e^{iWt} / (w^2 - W^2 + 2 i g W))`` and its
    rate, (nt, nq): started on it, the exact solution stays on it."""
    z = F / (w**2 - W**2 + 2j * G * W) * np.exp(1j * W * t[:, None])
    return z.real, (1j * W * z).real


def _run(w: np.ndarray, t0: float, h: float, nsteps: int, every: int):
    ts = t0 + np.arange(2 * nsteps + 1) * (0.5 * h)
    hs = np.full(nsteps, h)
    rec = np.arange(1, nsteps + 1) % every == 0
    q0, v0 = _steady(w, np.array([t0]))
    out = np.full((int(rec.sum()), 2 * len(w)), -1.0)
    ctx = (w, G, F, W)
    done = _rk4_forced(ctx, q0[0], v0[0], hs, rec, ts, np.zeros((len(ts), 1)), out)
    t_rec = ts[2::2][rec]
    return done, t_rec, out


def test_rk4_is_fourth_order_on_a_forced_damped_oscillator_from_any_start():
    """Started at t0 = 1.7 on the steady state, to t0 + 8: the error against the exact solution
    falls 16-fold per halving of the step; measured log2 ratios 4.01 to 4.14 (the larger of
    q's and v's errors) from h = 0.2 to 0.025; the bound is 3.8. Ignoring the velocity or the
    time would leave an O(1) error (G, F are not small)."""
    w = np.array([0.5, 1.0, 2.0])
    errs = []
    for n in (40, 80, 160, 320):
        done, t, out = _run(w, 1.7, 8.0 / n, n, n // 8)
        assert done == n and len(t) == 8
        q, v = _steady(w, t)
        errs.append(max(np.abs(out[:, :3] - q).max(), np.abs(out[:, 3:] - v).max()))
    order = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    assert np.all(order > 3.8), order
    assert errs[-1] < 5e-7  # measured 2.7e-8 at h = 0.025; 18x


def test_rk4_records_only_the_marked_steps():
    w = np.array([1.0])
    done, t, out = _run(w, 0.0, 0.1, 12, 4)
    assert done == 12 and np.allclose(t, [0.4, 0.8, 1.2], rtol=0, atol=1e-15)
    assert np.all(out != -1.0)


def test_rk4_stops_at_the_first_state_that_is_not_finite():
    """The acceleration turns infinite at t = 0.45: step 4 (t 0.4 -> 0.5, its middle stages at
    0.45) is the first whose state is not finite; it and the later ones are not recorded."""
    nsteps, h = 10, 0.1
    ts = np.arange(2 * nsteps + 1) * (0.5 * h)
    out = np.full((nsteps, 2), -1.0)
    done = _rk4_blows_up(
        (0.449,),
        np.ones(1),
        np.zeros(1),
        np.full(nsteps, h),
        np.ones(nsteps, dtype=np.bool_),
        ts,
        np.zeros((len(ts), 1)),
        out,
    )
    assert done == 4
    assert np.all(np.isfinite(out[:4])) and np.all(out[4:] == -1.0)
