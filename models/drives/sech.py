"""The drive kind ``sech``: the sech input (S28), ``U_1(T) = U0 sech((T - T_peak)/B)``, which
forms no soliton (Fig. S7)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from evs.mjcf_gen.drive_kinds import DriveKind, Key, never
from evs.models.drives.base import ArrayLike, Drive, Scaled, Triple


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


def _signal(values, params) -> Drive:
    """(S28) in SI: normalised with the scene's own ``a`` and ``sqrt(m/k)``."""
    sech = Sech(B=values["B"], T_peak=values["T_peak"], amplitude=values["amplitude_a"])
    return Scaled(sech, length=1.0 / params.a, time=1.0 / params.time_scale)


KIND = DriveKind(
    "sech",
    "the sech input (S28), U_1(T) = U0 sech((T - T_peak)/B), normalised",
    keys=(
        # (S28) is normalised: U_1(T) = amplitude_a * sech((T - T_peak)/B), U in units of a
        Key("B", "width B of the sech input (S28), time T"),
        Key("T_peak", "time of the sech input's maximum, time T", bound=">= 0"),
        Key("amplitude_a", "peak displacement U0 of the sech input, units of a", default=1.0),
    ),
    rotates=never,
    signal=_signal,
    # the displacement peaks at T_peak
    reach=lambda drive: (drive.drive.T_peak / drive.time, drive.drive.amplitude / drive.length),
)
