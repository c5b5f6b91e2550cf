"""Drive signals for the first column: each gives displacement, velocity and acceleration.

A drive is unit-agnostic: :class:`Impact` and :class:`Table` are written in SI (m, s), while
:class:`SolitonMatched` and :class:`Sech` are naturally normalised (units of ``a``, time ``T``).
:class:`Scaled` converts between the two (``Scaled(impact, length=a, time=sqrt(m/k))`` is the
impact in normalised units). The engine needs all three of ``(u, v, a)`` at any time, so every
drive provides them analytically (or from the spline's derivatives).
"""

from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.interpolate import CubicSpline

ArrayLike = float | np.ndarray
Triple = tuple[np.ndarray, np.ndarray, np.ndarray]


def _check_positive(obj: object, *names: str) -> None:
    """ValueError unless every attribute ``names`` of ``obj`` is finite and > 0."""
    for name in names:
        value = getattr(obj, name)
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"{name} = {value!r} is out of range: allowed {name} > 0")


def _zeros(t: ArrayLike) -> Triple:
    z = np.zeros_like(np.asarray(t, dtype=float))
    return z, z.copy(), z.copy()


class Drive:
    """Base class: zero displacement and rotation. Subclasses override what they prescribe."""

    def displacement(self, t: ArrayLike) -> Triple:
        """``(u, du/dt, d2u/dt2)`` at times ``t``."""
        return _zeros(t)

    def rotation(self, t: ArrayLike) -> Triple:
        """``(theta, dtheta/dt, d2theta/dt2)`` at times ``t`` (paper convention, rad)."""
        return _zeros(t)


# The impact's peak velocity, in units of tau, that makes it start from rest: at t = 0,
# u_1 = u_max/2 (1 - tanh 3) = 0.25% of u_max and du_1/dt = v_max sech^2 3 = 1% of v_max.
START_FROM_REST_TAUS = 3.0


def start_from_rest(u_max: float, v_max: float) -> float:
    """The impact's time of peak velocity ``t0 = 3 tau``, ``tau = u_max/(2 v_max)``: the drive
    then starts from rest (``u_1(0)`` = 0.25% of u_max). The one rule for the impact's start:
    a scene's ``t0_ms = "auto"`` (and no t0) and :class:`Impact` without ``t0`` use it."""
    return START_FROM_REST_TAUS * (u_max / (2.0 * v_max))


@dataclass(frozen=True)
class Impact(Drive):
    """Impact-like drive ``u_1(t) = u_max/2 (1 + tanh((t - t0)/tau))``, ``tau = u_max/(2 v_max)``.

    The tanh profile has maximum ``u_max`` and maximum velocity ``v_max`` (docs/physics.md,
    "Drives"; Fig. S2 profiles are "close to tanh").

    Attributes:
        u_max: final displacement (m, or units of a).
        v_max: peak velocity (m/s, or normalised).
        t0: time of the peak velocity (s, or normalised); default (None)
            :func:`start_from_rest`, 3 tau.
    """

    u_max: float
    v_max: float
    t0: float | None = None

    def __post_init__(self) -> None:
        _check_positive(self, "u_max", "v_max")
        if self.t0 is None:
            object.__setattr__(self, "t0", start_from_rest(self.u_max, self.v_max))
        _check_positive(self, "t0")

    @property
    def tau(self) -> float:
        return self.u_max / (2.0 * self.v_max)

    def displacement(self, t: ArrayLike) -> Triple:
        x = (np.asarray(t, dtype=float) - self.t0) / self.tau
        th = np.tanh(x)
        sech2 = 1.0 - th**2
        u = 0.5 * self.u_max * (1.0 + th)
        v = self.v_max * sech2  # u_max/(2 tau) = v_max
        a = -2.0 * self.v_max / self.tau * sech2 * th
        return u, v, a


@dataclass(frozen=True)
class Sech(Drive):
    """The sech input (S28), ``U_1(T) = U0 sech((T - T_peak)/B)`` (normalised units).

    Attributes:
        B: width, > 0 (Fig. S7: 20, 10, 5).
        T_peak: time of the maximum (S28 puts it at T = 0; shifting it lets the chain start at
            rest).
        amplitude: ``U0``, 1 in (S28).
    """

    B: float
    T_peak: float = 0.0
    amplitude: float = 1.0

    def __post_init__(self) -> None:
        if not (math.isfinite(self.B) and self.B > 0):
            raise ValueError(f"B = {self.B!r} is out of range: allowed B > 0")
        if not (math.isfinite(self.amplitude) and self.amplitude > 0):
            raise ValueError(f"amplitude = {self.amplitude!r} is out of range: allowed > 0")

    def displacement(self, t: ArrayLike) -> Triple:
        x = (np.asarray(t, dtype=float) - self.T_peak) / self.B
        s = 1.0 / np.cosh(x)
        th = np.tanh(x)
        u = self.amplitude * s
        v = -self.amplitude * s * th / self.B
        a = self.amplitude * s * (th**2 - s**2) / self.B**2
        return u, v, a


@dataclass(frozen=True)
class SolitonMatched(Drive):
    """The soliton (9), (11) evaluated at the driven square ``X = 0`` (normalised units).

    ``theta = A sech^2(zeta/W)`` and ``U = g A W (1 - tanh(zeta/W))`` with
    ``zeta = -c (T - T_peak)`` and ``g = f tan(theta0)/(1 - c^2)`` (f = 1 - K printed, 1 energy).
    Build it with :func:`evs.models.continuum.soliton` ``(...).drive(T_peak)``.

    Attributes:
        A, c, W, g: amplitude (rad), speed, width, and ``U' = -g theta`` coefficient (S17).
        T_peak: time at which the rotation peak passes the driven square.
    """

    A: float
    c: float
    W: float
    g: float
    T_peak: float

    def _x(self, t: ArrayLike) -> np.ndarray:
        return -self.c * (np.asarray(t, dtype=float) - self.T_peak) / self.W

    def rotation(self, t: ArrayLike) -> Triple:
        x = self._x(t)
        th = np.tanh(x)
        s2 = 1.0 - th**2
        k = self.c / self.W  # dx/dt = -k
        theta = self.A * s2
        dtheta = self.A * 2.0 * s2 * th * k  # d/dx sech^2 = -2 sech^2 tanh
        d2theta = self.A * k**2 * s2 * (4.0 * th**2 - 2.0 * s2)
        return theta, dtheta, d2theta

    def displacement(self, t: ArrayLike) -> Triple:
        x = self._x(t)
        th = np.tanh(x)
        s2 = 1.0 - th**2
        k = self.c / self.W
        amp = self.g * self.A * self.W
        u = amp * (1.0 - th)
        v = amp * s2 * k  # d/dx (1 - tanh) = -sech^2, dx/dt = -k
        a = amp * k**2 * 2.0 * s2 * th
        return u, v, a


@dataclass(frozen=True)
class Table(Drive):
    """A measured ``u_1(t)`` from a two-column CSV (t in s, u in m), cubic-spline interpolated.

    Outside the table the displacement is held at its end values (zero velocity).
    """

    t: np.ndarray
    u: np.ndarray

    def __post_init__(self) -> None:
        t = np.asarray(self.t, dtype=float)
        u = np.asarray(self.u, dtype=float)
        if t.ndim != 1 or t.shape != u.shape or len(t) < 4:
            raise ValueError(
                f"drive table needs >= 4 rows of (t, u); got shapes {t.shape}, {u.shape}"
            )
        bad = np.flatnonzero(np.diff(t) <= 0)
        if bad.size:
            r = bad[0] + 1
            raise ValueError(
                f"drive table time does not increase at data row {r + 1}: t = {float(t[r])!r} s "
                f"after {float(t[r - 1])!r} s (allowed: strictly increasing t)"
            )
        if not (np.all(np.isfinite(t)) and np.all(np.isfinite(u))):
            raise ValueError("drive table holds a non-finite value")
        object.__setattr__(self, "_spline", CubicSpline(t, u, bc_type="clamped"))

    @classmethod
    def from_csv(cls, path: str | Path) -> Table:
        """Read ``t,u`` rows (SI); a first row that is not numeric is taken as a header."""
        rows: list[tuple[float, float]] = []
        with open(path, newline="") as fh:
            for k, row in enumerate(csv.reader(fh)):
                if not row or row[0].lstrip().startswith("#"):
                    continue
                try:
                    rows.append((float(row[0]), float(row[1])))
                except (ValueError, IndexError):
                    if k == 0:
                        continue
                    raise ValueError(f"{path}: row {k + 1} is not 't,u' numbers: {row!r}") from None
        arr = np.array(rows, dtype=float).reshape(-1, 2)
        return cls(t=arr[:, 0], u=arr[:, 1])

    def displacement(self, t: ArrayLike) -> Triple:
        tt = np.clip(np.asarray(t, dtype=float), self.t[0], self.t[-1])
        inside = (np.asarray(t) >= self.t[0]) & (np.asarray(t) <= self.t[-1])
        sp = self._spline  # type: ignore[attr-defined]
        return sp(tt), sp(tt, 1) * inside, sp(tt, 2) * inside


@dataclass(frozen=True)
class Scaled(Drive):
    """``drive`` expressed in other units: ``U(T) = u(T * time) / length``.

    ``Scaled(d, length=a, time=sqrt(m/k))`` turns an SI drive into normalised units; rotations
    are dimensionless and only their time derivatives scale.
    """

    drive: Drive
    length: float
    time: float

    def displacement(self, t: ArrayLike) -> Triple:
        u, v, a = self.drive.displacement(np.asarray(t, dtype=float) * self.time)
        return u / self.length, v * self.time / self.length, a * self.time**2 / self.length

    def rotation(self, t: ArrayLike) -> Triple:
        th, w, al = self.drive.rotation(np.asarray(t, dtype=float) * self.time)
        return th, w * self.time, al * self.time**2


@dataclass(frozen=True)
class Mirrored(Drive):
    """``drive`` at the last column, pushing toward -x: ``u_N(t) = -u(t)``, and the rotation
    (paper convention) unchanged, ``theta_N(t) = theta(t)``.

    The mirror image ``x -> -x`` of a pulse that ``drive`` launches from column 0: a
    compressive pulse (``U' = -g theta < 0``, (S17)) closes the pores whichever way it travels,
    so the paper-convention rotation keeps its sign and only the displacement turns round. On
    an even number of columns the mirror maps the lattice onto itself (square ``j`` onto
    ``N - 1 - j``, of the opposite orientation sign), so a right-driven run is the mirror image
    ``u_j -> -u_{N-1-j}``, ``theta_j -> theta_{N-1-j}`` of the left-driven one.
    """

    drive: Drive

    def displacement(self, t: ArrayLike) -> Triple:
        u, v, a = self.drive.displacement(t)
        return -u, -v, -a

    def rotation(self, t: ArrayLike) -> Triple:
        return self.drive.rotation(t)
