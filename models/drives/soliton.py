"""The drive kind ``soliton``: the continuum soliton (9), (11) evaluated at the driven square
``X = 0``, its rotation peak passing at ``T_peak`` (Fig. 3(a): A = 0.05)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from evs.mjcf_gen.drive_kinds import DriveKind, Key, always
from evs.mjcf_gen.units import ROTATION
from evs.models import continuum
from evs.models.drives.base import ArrayLike, Drive, Scaled, Triple


@dataclass(frozen=True)
class SolitonMatched(Drive):
    """The soliton (9), (11) evaluated at the driven square ``X = 0`` (normalised units).

    ``theta = A sech^2(zeta/W)`` and ``U = g A W (1 - tanh(zeta/W))`` with
    ``zeta = -c (T - T_peak)`` and ``g = f tan(theta0)/(1 - c^2)`` (f the variant's coupling).
    Build it from a continuum soliton with :meth:`of`.

    Attributes:
        A, c, W, g: amplitude (rad), speed, width, and ``U' = -g theta`` coefficient (S17).
        T_peak: time at which the rotation peak passes the driven square.
    """

    A: float
    c: float
    W: float
    g: float
    T_peak: float

    @classmethod
    def of(cls, sol: continuum.Soliton, T_peak: float) -> SolitonMatched:
        """The soliton ``sol`` at X = 0 as a drive, its peak passing at ``T_peak``.

        Raises:
            ValueError: ``sol`` does not exist ((S25) fails).
        """
        if not sol.exists:
            raise ValueError(f"no soliton exists for A = {sol.A} ({sol.variant}): (S25) fails")
        return cls(A=sol.A, c=sol.c, W=sol.W, g=sol.g, T_peak=T_peak)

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


def _signal(values, params) -> Drive:
    """The soliton of the scene's own derived ``params.normalized()`` (docs: "Rounding"), its
    peak ``lead_widths`` widths behind the start, in SI (the scene's ``a`` and ``sqrt(m/k)``)."""
    sol = continuum.soliton(values["amplitude"], params.normalized(), values["variant"])
    drive = SolitonMatched.of(sol, T_peak=values["lead_widths"] * sol.W / sol.c)
    return Scaled(drive, length=1.0 / params.a, time=1.0 / params.time_scale)


def _reach(drive: Scaled) -> tuple[float, float]:
    """The rotation peak (where the displacement is half its final value) and the final
    displacement ``U^max = 2 g A W`` (S26), SI."""
    d = drive.drive
    return d.T_peak / drive.time, 2.0 * d.g * d.A * d.W / drive.length


KIND = DriveKind(
    "soliton",
    "the continuum soliton (9), (11) at the driven square, U and theta both prescribed",
    keys=(
        Key(
            "amplitude",
            "rotation amplitude A of the continuum soliton (9)",
            ROTATION,
            "rad",
        ),
        Key(
            "variant",
            "which continuum soliton (E3)",
            default="energy",
            choices=tuple(continuum.SOLITON_VARIANTS),
        ),
        Key(
            "lead_widths",
            "the rotation peak passes the driven square at T = lead_widths W/c",
            default=8.0,
        ),
    ),
    rotates=always,
    signal=_signal,
    reach=_reach,
)
