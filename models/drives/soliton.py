"""The drive kind ``soliton``: the continuum soliton (9), (11) evaluated at the driven square
``X = 0``, its rotation peak passing at ``T_peak`` (Fig. 3(a): A = 0.05). Its amplitude's sign
is the rotation's, and its polarity the displacement's: compressive, a push (``U`` the
continuum soliton's, which has theta > 0 and ``U' = -g theta`` at theta0 > 0), or tensile, a
pull (``-U``): at theta0 = 0 the chain is symmetric under theta -> -theta with U kept, so a
compressive pulse may rotate either way."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from evs.mjcf_gen.drive_kinds import DriveKind, Key, always
from evs.mjcf_gen.units import ROTATION
from evs.models import continuum
from evs.models.drives.base import ArrayLike, Drive, Scaled, Triple
from evs.models.drives.impact import POLARITIES


@dataclass(frozen=True)
class SolitonMatched(Drive):
    """The soliton (9), (11) evaluated at the driven square ``X = 0`` (normalised units).

    ``theta = A sech^2(zeta/W)`` and ``U = g A W (1 - tanh(zeta/W))`` with
    ``zeta = -c (T - T_peak)`` and ``g = f tan(theta0)/(1 - c^2)`` (f the variant's coupling).
    Build it from a continuum soliton with :meth:`of`.

    Attributes:
        A, c, W, g: amplitude (rad), speed, width, and ``U' = -g theta`` coefficient (S17).
        T_peak: time at which the rotation peak passes the driven square.
        theta_sign: the rotation's sign: +1, ``theta = A sech^2``, or -1, ``-A sech^2``.
        u_sign: the displacement's sign: +1 compressive (the soliton's ``U``), -1 tensile.
    """

    A: float
    c: float
    W: float
    g: float
    T_peak: float
    theta_sign: int = 1
    u_sign: int = 1

    def __post_init__(self) -> None:
        for name in ("theta_sign", "u_sign"):
            if getattr(self, name) not in (1, -1):
                raise ValueError(f"{name} = {getattr(self, name)!r}: allowed 1 or -1")

    @classmethod
    def of(
        cls, sol: continuum.Soliton, T_peak: float, *, theta_sign: int = 1, u_sign: int = 1
    ) -> SolitonMatched:
        """The soliton ``sol`` at X = 0 as a drive, its peak passing at ``T_peak``, its
        rotation and displacement of the signs given.

        Raises:
            ValueError: ``sol`` does not exist ((S25) fails).
        """
        if not sol.exists:
            raise ValueError(f"no soliton exists for A = {sol.A} ({sol.variant}): (S25) fails")
        return cls(sol.A, sol.c, sol.W, sol.g, T_peak, theta_sign, u_sign)

    def _x(self, t: ArrayLike) -> np.ndarray:
        return -self.c * (np.asarray(t, dtype=float) - self.T_peak) / self.W

    def rotation(self, t: ArrayLike) -> Triple:
        x = self._x(t)
        th = np.tanh(x)
        s2 = 1.0 - th**2
        k = self.c / self.W  # dx/dt = -k
        A = self.A if self.theta_sign == 1 else -self.A
        theta = A * s2
        dtheta = A * 2.0 * s2 * th * k  # d/dx sech^2 = -2 sech^2 tanh
        d2theta = A * k**2 * s2 * (4.0 * th**2 - 2.0 * s2)
        return theta, dtheta, d2theta

    def displacement(self, t: ArrayLike) -> Triple:
        x = self._x(t)
        th = np.tanh(x)
        s2 = 1.0 - th**2
        k = self.c / self.W
        amp = self.g * self.A * self.W
        if self.u_sign == -1:
            amp = -amp
        u = amp * (1.0 - th)
        v = amp * s2 * k  # d/dx (1 - tanh) = -sech^2, dx/dt = -k
        a = amp * k**2 * 2.0 * s2 * th
        return u, v, a


def _signal(values, params) -> Drive:
    """The soliton of amplitude ``|amplitude|`` of the scene's own derived
    ``params.normalized()`` (docs: "Rounding"), its rotation of the amplitude's sign and its
    displacement of the polarity's, its peak ``lead_widths`` widths behind the start, in SI
    (the scene's ``a`` and ``sqrt(m/k)``).

    Raises:
        ValueError: theta0 = 0, where the continuum soliton does not exist (its coupling and
            its quadratic term vanish with sin theta0, (S19), and c -> 1).
    """
    if params.theta0 == 0:
        raise ValueError(
            "drive.kind = 'soliton' at theta0 = 0: the continuum soliton (9)-(11) does not "
            "exist there (its coupling and quadratic term vanish with sin theta0, (S19)): "
            "allowed theta0 > 0, or the impact drive with its rotation_rad"
        )
    A = values["amplitude"]
    sol = continuum.soliton(abs(A), params.normalized(), values["variant"])
    drive = SolitonMatched.of(
        sol,
        T_peak=values["lead_widths"] * sol.W / sol.c,
        theta_sign=1 if A > 0 else -1,
        u_sign=POLARITIES[values["polarity"]],
    )
    return Scaled(drive, length=1.0 / params.a, time=1.0 / params.time_scale)


def _reach(drive: Scaled) -> tuple[float, float]:
    """The rotation peak (where the displacement is half its final value) and the final
    displacement ``U^max = 2 g A W`` (S26), SI."""
    d = drive.drive
    return d.T_peak / drive.time, abs(2.0 * d.g * d.A * d.W / drive.length)


KIND = DriveKind(
    "soliton",
    "the continuum soliton (9), (11) at the driven square, U and theta both prescribed",
    keys=(
        Key(
            "amplitude",
            "rotation amplitude A of the continuum soliton (9); its sign is the rotation's",
            ROTATION,
            "rad",
            bound="!= 0",
        ),
        Key(
            "variant",
            "which continuum soliton (E3)",
            default="energy",
            choices=tuple(continuum.SOLITON_VARIANTS),
        ),
        Key(
            "polarity",
            "compressive or tensile displacement",
            default="compressive",
            choices=tuple(POLARITIES),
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
