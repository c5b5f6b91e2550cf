"""Wave profiles: sech^2 fits of rotation pulses and tanh fits of displacement fronts.

A profile is a function of the square index ``X = j`` (units of a) at one time. The fits are
local: only squares within ``window * W_guess`` of the peak take part, so trailing radiation
and a reflection from the far end do not bias them.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.optimize import curve_fit


def sech2(X: np.ndarray, A: float, Xc: float, W: float) -> np.ndarray:
    """``A sech^2((X - Xc)/W)``, the rotation profile (9)."""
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


def _fit(model, X: np.ndarray, y: np.ndarray, p0: tuple[float, float, float], mask) -> PulseFit:
    if mask.sum() < 4:
        raise ValueError(f"only {int(mask.sum())} points near the pulse: need >= 4 to fit")
    p, cov = curve_fit(model, X[mask], y[mask], p0=p0, maxfev=20000)
    err = tuple(float(e) for e in np.sqrt(np.diag(cov)))
    return PulseFit(float(p[0]), float(p[1]), abs(float(p[2])), err, int(mask.sum()))  # type: ignore[arg-type]


def fit_sech2(
    X: np.ndarray, theta: np.ndarray, *, width_guess: float, window: float = 3.0
) -> PulseFit:
    """Fit ``theta = A sech^2((X - Xc)/W)`` around the largest |theta|.

    Args:
        X: (n,) positions (units of a).
        theta: (n,) rotations (rad).
        width_guess: starting W, also sets the window.
        window: squares within ``window * width_guess`` of the peak are fitted.
    """
    X = np.asarray(X, dtype=float)
    theta = np.asarray(theta, dtype=float)
    j = int(np.argmax(np.abs(theta)))
    mask = np.abs(X - X[j]) < window * width_guess
    return _fit(sech2, X, theta, (theta[j], X[j], width_guess), mask)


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
