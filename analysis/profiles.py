"""Wave profiles: sech^2 fits of rotation pulses and tanh fits of displacement fronts.

A profile is a function of the square index ``X = j`` (units of a) at one time. The fits are
local: only squares within ``window * W_guess`` of the peak take part, so trailing radiation
and a reflection from the far end do not bias them.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np
from scipy.optimize import OptimizeWarning, curve_fit


def sech2(X: np.ndarray, A: float, Xc: float, W: float) -> np.ndarray:
    """``A sech^2((X - Xc)/W)``, the rotation profile (9)."""
    with np.errstate(over="ignore"):  # far tails: cosh overflows to inf, sech^2 to 0, as it should
        return A / np.cosh((X - Xc) / W) ** 2


def tanh_front(X: np.ndarray, B: float, Xc: float, W: float) -> np.ndarray:
    """``B (1 - tanh((X - Xc)/W))``, the displacement profile (11) with ``B = g A W``."""
    return B * (1.0 - np.tanh((X - Xc) / W))


@dataclass(frozen=True)
class PulseFit:
    """Result of a profile fit: amplitude (A for sech^2, B for tanh), centre and width, in the
    units of the profile and of X, with one-sigma errors from the fit covariance."""

    amplitude: float
    centre: float
    width: float
    errors: tuple[float, float, float]
    n_points: int


def _fit(
    model, X: np.ndarray, y: np.ndarray, p0: tuple[float, ...], mask, held: float | None = None
) -> PulseFit:
    """Least squares of ``model(X, amplitude, centre, width)`` on ``mask``; with ``held``, the
    amplitude is held there and ``p0`` is (centre, width)."""
    if mask.sum() < 4:
        raise ValueError(f"only {int(mask.sum())} points near the pulse: need >= 4 to fit")
    f = model if held is None else (lambda X, Xc, W: model(X, held, Xc, W))
    with warnings.catch_warnings():  # a degenerate fit reports inf errors; callers check them
        warnings.simplefilter("ignore", OptimizeWarning)
        p, cov = curve_fit(f, X[mask], y[mask], p0=p0, maxfev=20000)
    err = tuple(float(e) for e in np.sqrt(np.diag(cov)))
    if held is not None:
        p, err = (held, *p), (0.0, *err)
    return PulseFit(float(p[0]), float(p[1]), abs(float(p[2])), err, int(mask.sum()))  # type: ignore[arg-type]


def fit_sech2(
    X: np.ndarray,
    theta: np.ndarray,
    *,
    width_guess: float,
    window: float = 3.0,
    amplitude: float | None = None,
) -> PulseFit:
    """Fit ``theta = A sech^2((X - Xc)/W)`` (9) around the largest |theta|.

    Args:
        X: (n,) positions (units of a).
        theta: (n,) rotations (rad).
        width_guess: starting W, also sets the window.
        window: squares within ``window * width_guess`` of the peak are fitted.
        amplitude: hold A at this value (with the sign of the peak) and fit Xc and W only;
            None: fit A too.
    """
    X = np.asarray(X, dtype=float)
    theta = np.asarray(theta, dtype=float)
    j = int(np.argmax(np.abs(theta)))
    mask = np.abs(X - X[j]) < window * width_guess
    if amplitude is None:
        return _fit(sech2, X, theta, (theta[j], X[j], width_guess), mask)
    held = float(np.copysign(amplitude, theta[j]))
    return _fit(sech2, X, theta, (X[j], width_guess), mask, held=held)


def fit_front(
    X: np.ndarray, U: np.ndarray, *, centre_guess: float, width_guess: float, window: float = 3.0
) -> PulseFit:
    """Fit ``U = B (1 - tanh((X - Xc)/W))`` to a displacement front near ``centre_guess``."""
    X = np.asarray(X, dtype=float)
    U = np.asarray(U, dtype=float)
    mask = np.abs(X - centre_guess) < window * width_guess
    B0 = 0.5 * float(U[mask].max()) if mask.any() else 0.0
    return _fit(tanh_front, X, U, (B0, centre_guess, width_guess), mask)


def speed_from_centres(T: np.ndarray, centres: np.ndarray) -> float:
    """Pulse speed: least-squares slope of the fitted centre against time."""
    T = np.asarray(T, dtype=float)
    if len(T) < 2:
        raise ValueError("need the centre at >= 2 times to measure a speed")
    return float(np.polyfit(T, np.asarray(centres, dtype=float), 1)[0])


# ---- working on Trajectories -----------------------------------------------------------------
@dataclass(frozen=True)
class PulseTrack:
    """A rotation pulse followed through a trajectory row (normalised units, X = j).

    Attributes:
        t: (n,) s, times at which the pulse was fitted (the incoming pulse only).
        amplitude, centre, width: (n,) sech^2 fit of theta at each time (rad, a, a).
        c: speed, units of a sqrt(k/m), slope of the centre against T = t sqrt(k/m).
        t_end: s, time at which the pulse's front reaches the free end (fits stop there).
    """

    t: np.ndarray
    amplitude: np.ndarray
    centre: np.ndarray
    width: np.ndarray
    c: float
    t_end: float


def track_pulse(
    traj, *, row: int = 0, time_scale: float, width_guess: float = 6.0, min_amplitude: float = 0.2
) -> PulseTrack:
    """Follow the main rotation pulse of one row with sech^2 fits.

    Which fits count (the incoming pulse): the peak of |theta| must lie at least ``width_guess``
    squares from the driven end (it has left the impactor's vibrations) and its fitted front,
    centre + 2 W, must not yet have reached the free end; the first time it has is ``t_end``, and
    every later fit is dropped (it would mix incoming and reflected pulses). Fits whose amplitude
    is below ``min_amplitude`` times the largest are dropped too.

    Args:
        traj: a Trajectory; theta is taken in the paper's convention.
        row: the row to follow (0-based).
        time_scale: s, sqrt(m/k), to express c in a sqrt(k/m).
    """
    th = traj.theta[:, row, :]
    n = th.shape[1]
    X = np.arange(n, dtype=float)
    peak = float(np.abs(th).max())
    ts, amps, cents, widths = [], [], [], []
    t_end = float(traj.t[-1])
    for k, t in enumerate(traj.t):
        prof = th[k]
        j = int(np.argmax(np.abs(prof)))
        if j < width_guess or abs(prof[j]) < min_amplitude * peak:
            continue
        try:
            f = fit_sech2(X, prof, width_guess=width_guess)
        except (RuntimeError, ValueError):
            continue
        if not (np.all(np.isfinite(f.errors)) and f.width > 0.5):
            continue  # a failed fit (no covariance, or a width below one square)
        if f.centre + 2 * f.width >= n - 1:
            t_end = float(t)
            break
        ts.append(t)
        amps.append(f.amplitude)
        cents.append(f.centre)
        widths.append(f.width)
    if len(ts) < 2:
        raise ValueError("no incoming pulse could be fitted in this row (too short or too small)")
    T = np.asarray(ts) / time_scale
    return PulseTrack(
        t=np.asarray(ts),
        amplitude=np.asarray(amps),
        centre=np.asarray(cents),
        width=np.asarray(widths),
        c=speed_from_centres(T, cents),
        t_end=t_end,
    )


def maxima(
    traj,
    squares,
    *,
    row: int,
    a: float,
    time_scale: float,
    c: float | None = None,
    track: PulseTrack | None = None,
):
    """U^max and V^max (normalised: u/a and (du/dt)/(a sqrt(k/m))) of the incoming pulse at
    each square (1-based numbers, as in Fig. 4).

    The incoming pulse at square j is the signal before the wave reflected by the free end can
    arrive there: up to ``t_end + (N - 1 - j - 2 W)/c``, with t_end when the pulse front
    (centre + 2 W) reaches the end (:func:`track_pulse`). The reflected front then needs
    ``(N - 1 - j)/c`` to come back; stopping 2 W earlier keeps its leading tail (which carries
    ``1 - tanh 2`` of its displacement) out. Without a speed (c None) the whole record is used.
    Velocities are central differences of the recorded u (record the run finely). ``track``:
    the row's :func:`track_pulse`, if the caller has it already.

    Returns:
        ``(U_max, V_max)``, each (len(squares),).
    """
    u = traj.u[:, row, :] / a
    T = traj.t / time_scale
    V = np.gradient(u, T, axis=0)
    n = u.shape[1]
    limit = np.full(len(squares), T[-1])
    if c is not None:
        tr = track if track is not None else track_pulse(traj, row=row, time_scale=time_scale)
        T_end = tr.t_end / time_scale
        W = float(np.mean(tr.width))
        limit = np.array([T_end + (n - j - 2 * W) / c for j in squares])  # j 1-based
    Um, Vm = [], []
    for jj, lim in zip(squares, limit, strict=True):
        m = T <= lim
        Um.append(u[m, jj - 1].max())
        Vm.append(V[m, jj - 1].max())
    return np.array(Um), np.array(Vm)
