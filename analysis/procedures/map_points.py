"""One point of a discrete map (:mod:`evs.analysis.procedures.maps`): the method.

Every point is the Fig. 3(a) experiment (:mod:`evs.analysis.procedures.discrete_soliton`): a
chain (S8) of one variant, driven at its first square by that variant's own continuum soliton
(9), (11) of amplitude A, the rotation peak passing the driven square at ``T = 8 W/c``; at the
profile times ``T = 10, 20, 30`` after that the rotation is fitted with
``A' sech^2((X - X_c)/W)`` and the displacement with ``B (1 - tanh((X - X_c)/W))``; c is the
slope of ``X_c(T)`` and W the mean width. Two things differ from
:func:`evs.analysis.procedures.discrete_soliton.run`, both needed off the paper's point:

- the chain is long enough for the drift measurement below (its length follows W and the
  fastest linear wave of the point's bands, so nothing reaches the free end in the run), and
  the fit window is at least ``3 * MIN_WIDTH_GUESS`` squares (the same window as Fig. 3(a)'s
  wherever ``W >= MIN_WIDTH_GUESS``; the continuum's W falls below one square near K = 0.4);
- the chain runs on its compiled fixed-step RK4 (:func:`evs.models.chain_fast.simulate`) at
  ``STEP_FRACTION`` of its stable step ``2 sqrt 2 / omega_max``, recorded at the exact profile
  times; ``benchmarks/chain_fast.py`` is the accuracy study that chose the step (over every
  map point c and W within 6.9e-7 and 1.8e-5 relative of DOP853 at rtol 1e-7, the method
  before; ``method="DOP853"`` is kept as the reference).

**Is it a soliton?** The same run goes on until the pulse has travelled ``DRIFT_SQUARES`` = 100
squares past its fit at T = 30 (fits at 90, 100, 110 and 120 squares of nominal travel at the
continuum's c); the amplitude and width at exactly 100 squares of fitted travel (linear
interpolation in the fitted centre) against those at T = 30 are ``drift_A`` and ``drift_W``
(what counts as a soliton is :meth:`evs.analysis.procedures.maps.Map.soliton`).

Where no soliton exists ((S25) fails, or ``A >= pi/4 - theta0``) the point is not simulated
(:func:`continuum_point`).

The free 6-row sample (:func:`sample_point`) is the same experiment on the lattice ODE
(compiled RK4): the 6-row sample of ``sample_6x40`` (dofs x, y, rz, free lateral edges),
lengthened, driven at its first column by the energy variant's soliton (``drive.kind =
"soliton"`` as in ``soliton_chain``), fitted in row 3 (the row the paper tracks) at the records
(3 kHz) nearest the profile times. Its pulse is slower than the continuum's, so a first run to
T = 30 gives the speed that places the drift fits.
"""

from __future__ import annotations

import contextlib
import dataclasses
import io
import math

import numpy as np

from evs.analysis.paper import TRACKED_ROW
from evs.analysis.procedures.discrete_soliton import LEAD_WIDTHS
from evs.analysis.profiles import PulseFit, fit_front, fit_sech2, speed_from_centres
from evs.mjcf_gen.params import Normalized, normalized_preset
from evs.mjcf_gen.scene import Scene
from evs.models import chain_fast, continuum, dispersion
from evs.models.chain import Chain
from evs.models.drives import SolitonMatched
from evs.models.runs import load_scene, simulate

# The method's version (evs.analysis.cache, "procedures"): bump it when a change here changes a
# point's values; the cached maps are then recomputed. 1: DOP853 at RTOL, ATOL; 2: the chain's
# compiled RK4 at STEP_FRACTION.
VERSION = 2
FIT_TIMES = (10.0, 20.0, 30.0)  # Fig. 3(a)'s profile times
DRIFT_SQUARES = 100.0
DRIFT_TRAVEL = (90.0, 100.0, 110.0, 120.0)  # nominal travel (squares) of the drift fits
MIN_WIDTH_GUESS = 2.0
# the chain's integrator: the compiled RK4 at STEP_FRACTION of its stable step (the accuracy
# study benchmarks/chain_fast.py -> benchmarks/results/chain_fast.json); DOP853 at RTOL, ATOL is
# the reference it was checked against (the maps' method up to VERSION 1)
CHAIN_METHOD = "RK4"
STEP_FRACTION = 0.125
RTOL, ATOL = 1e-7, 1e-10
SAMPLE_RECORD_HZ = 3000.0
SAMPLE_TIMESTEP = 1.0 / SAMPLE_RECORD_HZ / 8  # s, T_rec/8 (the lattice RK4's 1e-6 setting)


# ---- the continuum ---------------------------------------------------------------------------
def norm_at(axis: str, y: float) -> Normalized:
    """The paper's normalised parameters with ``axis`` set to ``y``."""
    return dataclasses.replace(normalized_preset("prl2017"), **{axis: float(y)})


def continuum_point(A: float, norm: Normalized, variant: str) -> tuple[float, float, bool]:
    """(c, W, exists) of (9)-(11): exists is (S25), a real W and ``A < pi/4 - theta0``,
    the mask of :func:`evs.analysis.experiments.fig3_continuum.contour_data`."""
    args = (A, norm.theta0, norm.K, norm.alpha, continuum.coupling(variant, norm.K))
    c = float(continuum.speed_of(*args))
    W = float(continuum.width_of(*args))
    ok = bool(continuum.exists_of(*args)) and A < continuum.amplitude_limit(norm.theta0)
    ok = ok and math.isfinite(W)
    return (c, W, True) if ok else (math.nan, math.nan, False)


# ---- the chain -------------------------------------------------------------------------------
def _cg_max(norm: Normalized, variant: str) -> float:
    mu = np.linspace(0.0, math.pi, 400)
    return float(np.nanmax(dispersion.group_velocity(mu, norm, variant)[:, 0]))


def _times(speed: float) -> np.ndarray:
    """Profile times: Fig. 3(a)'s, then the drift fits at ``DRIFT_TRAVEL`` squares of travel at
    ``speed`` past the last of them (counted from the peak passing X = 0)."""
    return np.array([*FIT_TIMES, *(FIT_TIMES[-1] + d / speed for d in DRIFT_TRAVEL)])


def chain_length(sol: continuum.Soliton, norm: Normalized, T_last: float) -> int:
    """Squares enough that neither the pulse (10 W past its centre at ``T_last`` after the peak
    passed X = 0) nor the fastest linear wave started by the drive reaches the free end."""
    T_peak = LEAD_WIDTHS * sol.W / sol.c
    front = max(sol.c * T_last + 10.0 * sol.W, _cg_max(norm, sol.variant) * (T_peak + T_last))
    return math.ceil(front + 20.0)


def _fits(X, theta, U, W_guess: float) -> tuple[list[PulseFit], list[PulseFit]]:
    """sech^2 fits of theta at every profile time, tanh fits of U at Fig. 3(a)'s."""
    g = max(W_guess, MIN_WIDTH_GUESS)
    th = []
    for prof in theta:
        f = fit_sech2(X, prof, width_guess=g)
        if not (np.all(np.isfinite(f.errors)) and f.width > 0.1 and f.amplitude > 0):
            raise ValueError(f"no sech^2 pulse (fit amplitude {f.amplitude:.3g}, W {f.width:.3g})")
        th.append(f)
    Uf = [
        fit_front(X, prof, centre_guess=f.centre, width_guess=g)
        for prof, f in zip(U[: len(FIT_TIMES)], th, strict=False)
    ]
    return th, Uf


def _fig3a(times: np.ndarray, th: list[PulseFit], Uf: list[PulseFit]) -> dict[str, float]:
    """c and W as in Fig. 3(a), from the fits at FIT_TIMES."""
    k = len(FIT_TIMES)
    return {
        "c": speed_from_centres(times[:k], [f.centre for f in th[:k]]),
        "W": float(np.mean([f.width for f in th[:k]])),
        "c_U": speed_from_centres(times[:k], [f.centre for f in Uf]),
        "W_U": float(np.mean([f.width for f in Uf])),
        "amplitude": float(np.mean([f.amplitude for f in th[:k]])),
    }


def _drift(th: list[PulseFit]) -> dict[str, float]:
    """Amplitude and width at ``DRIFT_SQUARES`` of fitted travel past the fit at the last of
    FIT_TIMES (linear interpolation between the fits; linear scaling if the last fit is short
    of it) against that fit's."""
    th = th[len(FIT_TIMES) - 1 :]
    travel = np.array([f.centre for f in th]) - th[0].centre
    amp = np.array([f.amplitude for f in th])
    wid = np.array([f.width for f in th])
    if not np.all(np.diff(travel) > 0):
        raise ValueError("the fitted pulse does not move forward")
    if travel[-1] >= DRIFT_SQUARES:
        dA = np.interp(DRIFT_SQUARES, travel, amp) / amp[0] - 1.0
        dW = np.interp(DRIFT_SQUARES, travel, wid) / wid[0] - 1.0
    else:
        scale = DRIFT_SQUARES / travel[-1]
        dA, dW = (amp[-1] / amp[0] - 1.0) * scale, (wid[-1] / wid[0] - 1.0) * scale
    return {"drift_A": float(dA), "drift_W": float(dW), "distance": float(travel[-1])}


def _end_ratio(theta: np.ndarray, amplitude: float) -> float:
    """Largest |theta| on the last 5 squares at the fit times, over the pulse amplitude."""
    return float(np.max(np.abs(theta[:, -5:])) / amplitude)


def chain_timestep(chain: Chain, step_fraction: float = STEP_FRACTION) -> float:
    """The maps' RK4 step for ``chain``: ``step_fraction`` of its stable step ``2 sqrt 2 /
    omega_max`` (:func:`evs.models.chain_fast.stable_timestep`), normalised time."""
    return step_fraction * chain_fast.stable_timestep(chain)


def chain_point(
    A: float,
    norm: Normalized,
    variant: str,
    *,
    method: str = CHAIN_METHOD,
    step_fraction: float = STEP_FRACTION,
    rtol: float = RTOL,
    atol: float = ATOL,
) -> dict[str, float]:
    """The chain of ``variant`` driven by its own soliton of amplitude A (module docstring):
    ``method`` ``"RK4"`` (compiled, at :func:`chain_timestep` of ``step_fraction``, the
    records at the exact profile times), or a ``solve_ivp`` method at ``rtol``, ``atol`` (the
    reference)."""
    sol = continuum.soliton(A, norm, variant)
    times = _times(sol.c)
    T_peak = LEAD_WIDTHS * sol.W / sol.c
    n = chain_length(sol, norm, times[-1])
    chain = Chain(n=n, norm=norm, variant=variant)
    run = {"drive": SolitonMatched.of(sol, T_peak), "T_eval": T_peak + times}
    if method == chain_fast.METHOD:
        res = chain_fast.simulate(
            chain, T_peak + times[-1], timestep=chain_timestep(chain, step_fraction), **run
        )
    else:
        res = chain.simulate(T_peak + times[-1], method=method, rtol=rtol, atol=atol, **run)
    th, Uf = _fits(np.arange(n, dtype=float), res.theta, res.U, sol.W)
    out = _fig3a(times, th, Uf) | _drift(th)
    return out | {"n": float(n), "limits_exceeded": 0.0, "end_ratio": _end_ratio(res.theta, A)}


# ---- the free 6-row sample -------------------------------------------------------------------
def sample_scene(A: float, K: float, columns: int, duration_s: float) -> Scene:
    """The free 6-row sample (rows, dofs and lateral edges of ``sample_6x40``) driven at its
    first column by the energy soliton of amplitude A (``soliton_chain``'s drive), K set
    through k_theta."""
    six = load_scene("sample_6x40")
    p = load_scene("soliton_chain").params
    over = {
        "lattice.rows": six.rows,
        "physics.dofs": list(six.physics.dofs),
        "physics.lateral": six.physics.lateral,
        "lattice.columns": int(columns),
        "lattice.k_theta_N_m_rad": float(K * p.k * p.l**2),
        "drive.amplitude_rad": float(A),
        "drive.variant": "energy",
        "run.duration_s": float(duration_s),
        "run.record_rate_hz": SAMPLE_RECORD_HZ,
    }
    return load_scene("soliton_chain", over)


def _sample_run(A: float, K: float, times: np.ndarray, sol, norm):
    """Simulate the sample up to the last of ``times`` and fit row 3 at the nearest records."""
    T_peak = LEAD_WIDTHS * sol.W / sol.c
    n = chain_length(sol, norm, times[-1])
    ts = sample_scene(A, K, 2, 1e-3).params.time_scale
    scene = sample_scene(A, K, n, (T_peak + times[-1] + 2.0) * ts)
    with contextlib.redirect_stderr(io.StringIO()):  # the limits warning: kept in the row
        traj = simulate(scene, model="lattice", method="RK4", timestep=SAMPLE_TIMESTEP)
    T = traj.t / ts - T_peak
    rec = [int(np.argmin(np.abs(T - t))) for t in times]
    limits = traj.meta.get("limits") or {}
    exceeded = bool(limits.get("exceeded")) and limits["t_exceeded"] / ts - T_peak <= times[-1]
    theta = traj.theta[rec, TRACKED_ROW, :]
    U = traj.u[rec, TRACKED_ROW, :] / scene.params.a
    th, Uf = _fits(np.arange(n, dtype=float), theta, U, sol.W)
    return T[rec], th, Uf, n, exceeded, theta


def sample_point(A: float, K: float) -> dict[str, float]:
    """The free 6-row sample on the lattice ODE (compiled RK4), fitted in row 3 (0-based 2) at
    the records nearest the profile times. Its pulse is slower than the continuum's, so a first
    run to the last of FIT_TIMES gives the speed that places the drift fits."""
    norm = sample_scene(A, K, 2, 1e-3).params.normalized()  # K from k_theta, as the lattice's
    sol = continuum.soliton(A, norm, "energy")
    T, th, Uf, *_ = _sample_run(A, K, np.array(FIT_TIMES), sol, norm)
    speed = _fig3a(T, th, Uf)["c"]
    if not speed > 0:
        raise ValueError(f"the fitted pulse does not move forward (c = {speed:.3g})")
    T, th, Uf, n, exceeded, theta = _sample_run(A, K, _times(speed), sol, norm)
    out = _fig3a(T, th, Uf) | _drift(th)
    return out | {
        "n": float(n),
        "limits_exceeded": float(exceeded),
        "end_ratio": _end_ratio(theta, A),
    }
