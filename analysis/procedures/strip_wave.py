"""The free 6-row strip's own solitary waves: launch, propagate, cut, relaunch.

Method (and why). The strip is the 6-row sample of ``sample_6x40`` (dofs x, y, rz; free top and
bottom edges) on a long strip, integrated by the compiled lattice ODE
(:mod:`evs.models.lattice_ode`, classical RK4 at the sample maps' step). A travelling wave of
speed c satisfies ``q_(j+2)(t + 2/c) = q_j(t)`` (the strip's period along x is two columns: the
squares' rest rotations alternate), so it is a fixed point of the map "propagate, then cut out
the pulse in its co-moving window". The iteration is that map:

1. launch: the chain's energy soliton (9)-(11) of amplitude ``A_drive`` drives column 0
   (``drive.kind = "soliton"``, :func:`evs.analysis.procedures.map_points.sample_scene`) and
   the pulse runs ``LAUNCH_SQUARES`` squares, or ``LAUNCH_WIDTHS`` of the soliton's widths if
   more;
2. cut: the state (positions and velocities of all six rows) in ``[X_c - BACK, X_c + FRONT]``
   widths around the fitted centre is kept; behind it the strip is set at rest at the window's
   back-edge positions, ahead at its front-edge positions, translated so that the back is at
   x = y = 0 (column 0 is held there), and placed on a fresh strip at rest (an even column
   offset: the same sublattice);
3. relaunch: the free strip (``drive.kind = "none"``) propagates it ``TRAVEL`` squares; cut
   again; repeat.

What the wave sheds (the chain soliton's mismatch with the strip, its dispersive tail, edge
modes) is slower than the pulse and falls out of the window at every cut, so the iteration
filters towards the strip's own wave. A Newton or Petviashvili solver of the advance-delay
equations would need the Jacobian of the 2-column-periodic 18-dof problem and handling of its
resonances with the strip's optical branches; the time-stepping map needs only the project's
tested, independent integrator, and its failure to settle is itself the evidence where no wave
exists. Convergence is shown two ways per iteration:

* the profile change ``delta_n = max_f ||P_n^f - P_(n-1)^f||_inf / ||P_n^f||_inf`` over the
  fields f = u/a, v/a, theta of all six rows, the two cut profiles compared at the same
  co-moving coordinate ``xi = j - X_c`` (each column parity splined apart);
* the residual of the equations of motion for a profile travelling at c. With
  ``q_j(t) = P_j(xi)``, ``xi = j - c T``, the equations of motion read
  ``c^2 d^2P/dxi^2 = M^-1 F(P)`` (chain units: T = t sqrt(k/m), lengths in a, so u and v
  residuals are in a k/m and theta's in rad k/m, i.e. both dimensionless).
  d^2P/dxi^2 is taken spectrally on each column parity (spacing 2) from its differences (the u
  front's step is then no jump). The residual reported is
  ``max |c^2 P'' - M^-1 F(P)|`` over the window's squares and dofs, divided by
  ``max |M^-1 F(P)|`` (``residual``; ``residual_abs`` is the numerator).

The wave's amplitude A, width W and centre are the sech^2 fit (:func:`fit_sech2`) of theta
averaged over the six rows (paper convention); c is the slope of the fitted centre against T
over the second half of each relaunch.
"""

from __future__ import annotations

import contextlib
import copy
import io
import math
import sys
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicSpline

from evs.analysis.procedures.map_points import SAMPLE_TIMESTEP, sample_scene
from evs.analysis.profiles import fit_sech2
from evs.mjcf_gen.scene import Scene
from evs.models import continuum
from evs.models.lattice_ode import LatticeODE
from evs.models.runs import load_scene, simulate
from evs.models.state import State

# This procedure's version (evs.analysis.cache, "procedures"): bump it when a change here changes
# its results; a kept result of a procedure that runs this one is then computed again.
VERSION = 1
LAUNCH_SQUARES = 60.0  # the launched pulse's travel before the first cut (squares), at least
LAUNCH_WIDTHS = 10.0  # ... and this many continuum widths (the window behind must fit)
TRAVEL = 60.0  # squares per relaunch
BACK, FRONT = 5.0, 5.0  # the window, in fitted widths W behind and ahead of the centre
OFFSET = 12  # columns between column 0 and the window's back edge (even)
MARGIN = 16  # columns beyond the pulse's last position (its front stays at rest there)
CORE = 2.0  # the profile change compares |xi| < CORE W
TOL = 1e-2  # converged: delta_n below this, and A changing by less than TOL / 10 per iteration


def paper_K() -> float:
    """K of ``sample_6x40`` (k_theta / (k l^2) = 0.0729 at the paper's k, k_theta)."""
    return load_scene("sample_6x40").params.K


@dataclass(frozen=True)
class Profile:
    """One cut: the window's columns ``j`` (relative to the centre, ``xi = j - X_c``) and its
    fields, each (6, n): u/a, v/a, theta (paper convention), and their rates in a sqrt(k/m)
    (u_t, v_t) and rad sqrt(k/m) (theta_t)."""

    xi: np.ndarray
    parity: np.ndarray  # (n,) column parity (0/1) of each window column
    u: np.ndarray
    v: np.ndarray
    theta: np.ndarray
    u_t: np.ndarray
    v_t: np.ndarray
    theta_t: np.ndarray
    A: float
    W: float
    Xc: float  # the fitted centre, columns of the strip it was cut from


def _strip(A: float, K: float, columns: int, duration_T: float, drive: str):
    """The free 6-row strip scene, ``columns`` long, for ``duration_T`` (units of T)."""
    ts = sample_scene(A, K, 2, 1e-3).params.time_scale
    scene = sample_scene(A, K, columns, duration_T * ts)
    if drive == "none":  # the same strip, column 0 held at rest
        raw = copy.deepcopy(scene.raw)
        raw["drive"] = {"kind": "none"}
        scene = Scene.from_dict(raw, name=scene.name, source=f"{scene.name} (free strip)")
    return scene


def _run(ode: LatticeODE, y0: np.ndarray, duration_T: float):
    """The strip run from the free state ``y0`` (positions then velocities, at t = 0) for
    ``duration_T`` (units of T): the front door's lattice RK4 at the sample maps' step, from
    that state (:class:`evs.models.state.State`), checked against the stability limit.

    Returns:
        ``(T, theta, final)``: the record times (nrec,) in T, theta (nrec, rows, cols) in the
        paper's convention, and the free state at the last record (positions then
        velocities), which a cut needs.
    """
    p = ode.p
    period = 1.0 / ode.scene.run.record_rate_hz
    scene = ode.scene.with_overrides({"run.duration_s": duration_T * p.time_scale})
    start = State(0.0, y0[: ode.nq], y0[ode.nq :], "lattice", ode.state_layout())
    step = f"T_rec/{max(1, round(period / SAMPLE_TIMESTEP))}"  # at most the maps' step
    with contextlib.redirect_stderr(io.StringIO()):  # the runs' notes on their limits
        traj = simulate(scene, model="lattice", method="RK4", timestep=step, initial_state=start)
    final = traj.final_state()
    T = np.arange(len(traj.t)) * period / p.time_scale
    return T, traj.theta, np.concatenate([final.q, final.v])


def _fields(ode: LatticeODE, state: np.ndarray) -> tuple[np.ndarray, ...]:
    """(X, Y, RZ, VX, VY, VRZ), each (rows, cols), from one free state (column 0 at 0)."""
    nq, nx, ny = ode.nq, ode.nx, ode.ny
    out = []
    for half in (state[:nq], state[nq:]):
        for sl, mask in (
            (slice(0, nx), ode.fx),
            (slice(nx, nx + ny), ode.fy),
            (slice(nx + ny, nq), ode.frz),
        ):
            f = np.zeros(ode.n)
            f[mask] = half[sl]
            out.append(f.reshape(ode.rows, ode.cols))
    return tuple(out)


def _pack(ode: LatticeODE, fields: tuple[np.ndarray, ...]) -> np.ndarray:
    """The free state from (X, Y, RZ, VX, VY, VRZ) (inverse of :func:`_fields`)."""
    parts = []
    for f, mask in zip(fields, (ode.fx, ode.fy, ode.frz) * 2, strict=True):
        parts.append(f.ravel()[mask])
    return np.concatenate(parts)


def _centre(ode: LatticeODE, theta: np.ndarray, W_guess: float, X_guess: float | None = None):
    """The sech^2 fit of the row-mean of ``theta`` (rows, cols), paper convention, around its
    largest positive value (the pulse; the dispersive tail's negative lobes are left out),
    looked for within 2 W_guess of ``X_guess`` where given (the faster precursor ahead is not
    the pulse): (A, X_c, W)."""
    theta = theta.mean(axis=0)
    X = np.arange(ode.cols, dtype=float)
    look = theta if X_guess is None else np.where(np.abs(X - X_guess) < 2 * W_guess, theta, 0)
    near = np.abs(X - X[int(np.argmax(look))]) < 3.0 * W_guess
    f = fit_sech2(X, np.where(near, theta, 0.0), width_guess=W_guess)
    if not (f.amplitude > 0 and 0.5 < f.width < ode.cols):
        raise ValueError(f"no pulse to fit: A = {f.amplitude:.3g}, W = {f.width:.3g}")
    return f.amplitude, f.centre, f.width


def cut(
    ode: LatticeODE, state: np.ndarray, W_guess: float, X_guess: float | None = None
) -> Profile:
    """The pulse's window of ``state`` (see the module docstring, step 2), as a Profile."""
    X, Y, RZ, VX, VY, VRZ = _fields(ode, state)
    A, Xc, W = _centre(ode, ode.sign * RZ, W_guess, X_guess)
    lo = math.floor(Xc - BACK * W)
    hi = math.ceil(Xc + FRONT * W)
    if lo < 1 or hi >= ode.cols:
        raise ValueError(f"the window [{lo}, {hi}] leaves the strip of {ode.cols} columns")
    j = np.arange(lo, hi + 1)
    a = ode.p.a
    ts = ode.p.time_scale
    x0, y0 = X[:, lo].mean(), Y[:, lo].mean()
    return Profile(
        xi=j - Xc,
        parity=j % 2,
        u=(X[:, j] - x0) / a,
        v=(Y[:, j] - y0) / a,
        theta=ode.sign[:, j] * RZ[:, j],
        u_t=VX[:, j] * ts / a,
        v_t=VY[:, j] * ts / a,
        theta_t=ode.sign[:, j] * VRZ[:, j] * ts,
        A=A,
        W=W,
        Xc=Xc,
    )


def place(ode: LatticeODE, prof: Profile, start: int) -> np.ndarray:
    """The free state of ``ode``'s strip at rest with ``prof``'s window from column ``start``
    (same parity as where it was cut), rest behind at the back edge, ahead at the front edge."""
    n = len(prof.xi)
    if (start - prof.parity[0]) % 2:
        raise ValueError(f"start column {start} changes the window's parity: allowed even shifts")
    if start < 1 or start + n > ode.cols:
        raise ValueError(f"start {start} puts the window outside the strip of {ode.cols} columns")
    a, ts = ode.p.a, ode.p.time_scale
    sign = ode.sign[:, start : start + n]
    fields = [np.zeros((ode.rows, ode.cols)) for _ in range(6)]
    for k, (f, scale) in enumerate(((prof.u, a), (prof.v, a))):
        fields[k][:, :start] = f[:, :1] * scale
        fields[k][:, start : start + n] = f * scale
        fields[k][:, start + n :] = f[:, -1:] * scale
    fields[2][:, start : start + n] = sign * prof.theta
    fields[3][:, start : start + n] = prof.u_t * a / ts
    fields[4][:, start : start + n] = prof.v_t * a / ts
    fields[5][:, start : start + n] = sign * prof.theta_t / ts
    return _pack(ode, tuple(fields))


def _d2(f: np.ndarray, parity: np.ndarray) -> np.ndarray:
    """d^2 f / dxi^2 at each column, spectrally on each parity (spacing 2) from its differences:
    ``f'' = IFFT(-k^2 / (1 - exp(-2ik)) FFT(diff f))`` (zero-padded; the k = 0 term is 0)."""
    out = np.zeros_like(f)
    for p in (0, 1):
        idx = np.flatnonzero(parity == p)
        g = np.diff(f[..., idx], axis=-1)
        pad = 4 * g.shape[-1]
        n = g.shape[-1] + pad
        gp = np.concatenate([g, np.zeros((*g.shape[:-1], pad))], axis=-1)
        k = 2 * np.pi * np.fft.fftfreq(n, d=2.0)
        mult = np.zeros(n, dtype=complex)
        nz = k != 0
        mult[nz] = -(k[nz] ** 2) / (1 - np.exp(-2j * k[nz]))
        d2 = np.fft.ifft(mult * np.fft.fft(gp, axis=-1), axis=-1).real[..., : g.shape[-1]]
        # d2[m] is f'' at the point idx[m + 1] (diff m is f[m+1] - f[m])
        out[..., idx[1:]] = d2
        out[..., idx[0]] = d2[..., 0]
    return out


def residual(ode: LatticeODE, prof: Profile, c: float, start: int) -> tuple[float, float]:
    """(relative, absolute) residual of ``c^2 P'' = M^-1 F(P)`` in chain units over the
    window's interior (its first and last two columns left out: the one-sided differences)."""
    state = place(ode, prof, start)
    q = state[: ode.nq]
    acc = ode.free_forces(q) / ode.free_mass()
    X, Y, RZ, *_ = _fields(ode, np.concatenate([acc, acc]))
    n = len(prof.xi)
    a, ts = ode.p.a, ode.p.time_scale
    cols = slice(start, start + n)
    accel = {
        "u": X[:, cols] * ts**2 / a,
        "v": Y[:, cols] * ts**2 / a,
        "theta": ode.sign[:, cols] * RZ[:, cols] * ts**2,
    }
    worst_r, worst_a = 0.0, 0.0
    for name in ("u", "v", "theta"):
        r = c**2 * _d2(getattr(prof, name), prof.parity) - accel[name]
        worst_r = max(worst_r, float(np.abs(r[:, 2:-2]).max()))
        worst_a = max(worst_a, float(np.abs(accel[name][:, 2:-2]).max()))
    return worst_r / worst_a, worst_r


def change(new: Profile, old: Profile) -> dict[str, float]:
    """``delta_n`` per field: the largest relative change of u, v, theta between two cuts at
    the same co-moving coordinate (each parity splined), over the pulse's core ``|xi| < CORE W``
    (the wake behind it is what the cuts remove)."""
    worst = {}
    for name in ("u", "v", "theta"):
        fn, fo = getattr(new, name), getattr(old, name)
        diff = []
        for p in (0, 1):
            i_n = np.flatnonzero(new.parity == p)
            i_o = np.flatnonzero(old.parity == p)
            xo = old.xi[i_o]
            x = new.xi[i_n]
            inside = (x > xo[0]) & (x < xo[-1]) & (np.abs(x) < CORE * new.W)
            spl = CubicSpline(xo, fo[:, i_o], axis=1)
            diff.append(np.abs(fn[:, i_n[inside]] - spl(new.xi[i_n[inside]])))
        scale = np.abs(fn[:, np.abs(new.xi) < CORE * new.W]).max()
        worst[name] = float(max(d.max() for d in diff) / scale)
    return worst


@dataclass(frozen=True)
class Iteration:
    """One relaunch: the fitted A, W, c over it, the distance its centre has travelled from
    column 0 of the launch (squares), and the convergence measures of its cut."""

    s: float
    A: float
    W: float
    c: float
    delta: float
    delta_theta: float
    residual: float
    residual_abs: float


def _speed(
    ode: LatticeODE, T: np.ndarray, theta: np.ndarray, W: float, X0: float | None, c0: float
):
    """(c, A, W, X_c at the end) from the centre fits over the second half of a run (theta
    (nrec, rows, cols), paper convention), the pulse looked for near ``X0 + c0 T`` (anywhere if
    ``X0`` is None)."""
    half = len(T) // 2
    pick = np.linspace(half, len(T) - 1, 8).astype(int)
    fits = []
    for i in pick:
        guess = None if X0 is None else X0 + c0 * T[i]
        held = theta[i].copy()
        held[:, 0] = 0.0  # column 0 is the drive's (its prescribed rotation), not the pulse's
        fits.append(_centre(ode, held, W, guess))
    Xc = np.array([f[1] for f in fits])
    c = float(np.polyfit(T[pick], Xc, 1)[0])
    return c, float(np.mean([f[0] for f in fits])), float(np.mean([f[2] for f in fits])), Xc[-1]


def iterate(
    A_drive: float,
    K: float | None = None,
    iterations: int = 6,
    travel: float = TRAVEL,
    launch: float = LAUNCH_SQUARES,
    verbose: bool = False,
) -> tuple[list[Iteration], Profile]:
    """Launch the chain's soliton of amplitude ``A_drive`` into the strip and relaunch its pulse
    ``iterations`` times (module docstring). Iteration 0 is the launch itself (its ``delta``
    is NaN). Returns the iterations and the last cut."""
    if not (0 < A_drive < math.pi / 4 - math.radians(25.0)):
        raise ValueError(f"A_drive = {A_drive!r} is out of range: allowed 0 < A < pi/4 - theta0")
    if iterations < 1:
        raise ValueError(f"iterations = {iterations!r} is out of range: allowed >= 1")
    K = paper_K() if K is None else K
    p = sample_scene(A_drive, K, 2, 1e-3).params
    sol = continuum.soliton(A_drive, p.normalized(), "energy")
    T_peak = 8.0 * sol.W / sol.c
    launch = max(launch, LAUNCH_WIDTHS * sol.W)
    cols = int(launch + 8 * sol.W + MARGIN)
    duration = T_peak + launch / (0.8 * sol.c)
    ode = LatticeODE(_strip(A_drive, K, cols, duration, "soliton"))
    T, theta, final = _run_driven(ode, duration)
    c, A, W, Xe = _speed(ode, T, theta, sol.W, None, 0.0)
    prof = cut(ode, final, W, Xe)
    out: list[Iteration] = []
    travelled = prof.Xc
    for n in range(iterations + 1):
        start = OFFSET + (prof.parity[0] % 2)
        cols = int(start + len(prof.xi) + travel + FRONT * prof.W + MARGIN)
        ode = LatticeODE(_strip(A_drive, K, cols + (cols % 2), travel / c + 2.0, "none"))
        if n:
            T, theta, final = _run(ode, place(ode, prof, start), travel / c)
            try:
                c_prev = c
                c, A, W, Xe = _speed(ode, T, theta, prof.W, start - prof.xi[0], c)
                if not 0.8 * c_prev < c < 1.25 * c_prev:
                    raise ValueError(f"the fitted speed jumps from {c_prev:.3g} to {c:.3g}")
                new = cut(ode, final, W, Xe)
            except (ValueError, RuntimeError) as err:  # the pulse is gone: no wave to cut
                if verbose:
                    print(f"iteration {n}: {err}", file=sys.stderr)
                break
            travelled += new.Xc - (start - prof.xi[0])
            d = change(new, prof)
            delta, delta_theta = max(d.values()), d["theta"]
            prof = new
            start = OFFSET + (prof.parity[0] % 2)
            cols = int(start + len(prof.xi) + MARGIN)
            ode = LatticeODE(_strip(A_drive, K, cols + (cols % 2), 2.0, "none"))
        else:
            delta = delta_theta = math.nan
        out.append(
            Iteration(travelled, A, W, c, delta, delta_theta, *residual(ode, prof, c, start))
        )
        if verbose:
            print(out[-1], file=sys.stderr)
    return out, prof


def decay_exponent(its: list[Iteration]) -> float:
    """``p`` in ``A ~ s^-p`` (s the distance travelled), the least-squares slope of log A
    against log s over the second half of the iterations: 0 for a solitary wave, 1/3 for a
    linear pulse spreading by dispersion (the Airy front)."""
    half = its[len(its) // 2 :]
    if len(half) < 2:
        return math.nan
    s = np.log([it.s for it in half])
    a = np.log([it.A for it in half])
    return float(-np.polyfit(s, a, 1)[0])


def _run_driven(ode: LatticeODE, duration_T: float):
    return _run(ode, np.zeros(2 * ode.nq), duration_T)


def chain_residual(
    A: float, travel: float | None = None, c_factor: float = 1.0
) -> tuple[float, float]:
    """The same residual for the mirrored chain of ``soliton_chain`` (its energy soliton of
    amplitude A, launched ``travel`` squares on the lattice ODE, by default 100 or 12 of its
    widths if more, so that the window behind it is clear of the drive), at ``c_factor`` times its
    fitted speed c: (residual, c). The chain carries a travelling wave, so this is the
    measure's floor (1.2e-3 at A = 0.05)."""
    if not (0 < A < math.pi / 4 - math.radians(25.0)):
        raise ValueError(f"A = {A!r} is out of range: allowed 0 < A < pi/4 - theta0")
    p = load_scene("soliton_chain").params
    sol = continuum.soliton(A, p.normalized(), "energy")
    travel = max(100.0, 12.0 * sol.W) if travel is None else travel
    duration = 8.0 * sol.W / sol.c + travel / sol.c
    cols = int(travel + (8 + FRONT) * sol.W + MARGIN)
    over = {"lattice.columns": cols, "drive.amplitude_rad": float(A)}
    ode = LatticeODE(
        load_scene("soliton_chain", over | {"run.duration_s": duration * p.time_scale})
    )
    T, theta, final = _run_driven(ode, duration)
    c, _, W, Xe = _speed(ode, T, theta, sol.W, None, 0.0)
    prof = cut(ode, final, W, Xe)
    start = OFFSET + (prof.parity[0] % 2)
    n = int(start + len(prof.xi) + MARGIN)
    rest = LatticeODE(
        load_scene(
            "soliton_chain", over | {"lattice.columns": n, "run.duration_s": 2 * p.time_scale}
        )
    )
    return residual(rest, prof, c * c_factor, start)[0], c
