"""What every drive signal is: displacement, velocity and acceleration of its column at any time.

A drive is unit-agnostic: :class:`evs.models.drives.impact.Impact` and
:class:`evs.models.drives.table.Table` are written in SI (m, s), while the soliton and sech
drives are naturally normalised (units of ``a``, time ``T``). :class:`Scaled` converts between
the two (``Scaled(impact, length=a, time=sqrt(m/k))`` is the impact in normalised units), and
:class:`Mirrored` turns a drive round for the last column. The engine needs all three of
``(u, v, a)`` at any time, so every drive provides them analytically (or from the spline's
derivatives).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

ArrayLike = float | np.ndarray
Triple = tuple[np.ndarray, np.ndarray, np.ndarray]


def check_positive(obj: object, *names: str) -> None:
    """ValueError unless every attribute ``names`` of ``obj`` is finite and > 0."""
    for name in names:
        value = getattr(obj, name)
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"{name} = {value!r} is out of range: allowed {name} > 0")


def zeros(t: ArrayLike) -> Triple:
    """``(0, 0, 0)`` at times ``t``, each of t's shape."""
    z = np.zeros_like(np.asarray(t, dtype=float))
    return z, z.copy(), z.copy()


class Drive:
    """Base class: zero displacement and rotation (a held column). Subclasses override what
    they prescribe."""

    def displacement(self, t: ArrayLike) -> Triple:
        """``(u, du/dt, d2u/dt2)`` at times ``t``."""
        return zeros(t)

    def rotation(self, t: ArrayLike) -> Triple:
        """``(theta, dtheta/dt, d2theta/dt2)`` at times ``t`` (paper convention, rad)."""
        return zeros(t)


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


@dataclass(frozen=True)
class Unrotated(Drive):
    """``drive`` with its column's rotation held at 0: what a drive whose kind does not rotate
    its column (``DriveKind.rotates`` false) prescribes in every model, whatever its signal's
    own rotation (:func:`evs.models.scene_drive.from_spec`)."""

    drive: Drive

    def displacement(self, t: ArrayLike) -> Triple:
        return self.drive.displacement(t)
