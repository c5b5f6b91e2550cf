"""The drive kind ``impact``: ``u_1(t) = s u_max/2 (1 + tanh((t - t0)/tau))`` (docs/physics.md,
"Drives"; the measured impacts of Fig. 1, 2 and S2 are "close to tanh"), s = +1 compressive
(pushing into the lattice) or -1 tensile (pulling), and optionally the column's rotation
ramped alike, ``theta_1(t) = rotation/2 (1 + tanh((t - t0)/tau))``: the sign of the rotation
it launches (at theta0 = 0 the lattice is symmetric under theta -> -theta, so a push alone
launches none)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from evs.mjcf_gen.drive_kinds import DriveKind, Key
from evs.mjcf_gen.units import LENGTH, ROTATION, SPEED, TIME
from evs.models.drives.base import ArrayLike, Drive, Triple, check_positive

# a drive's polarity: the sign of the displacement it prescribes (compressive pushes into the
# lattice, tensile pulls)
POLARITIES = {"compressive": 1, "tensile": -1}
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
        u_max: final displacement (m, or units of a), > 0: its size.
        v_max: peak velocity (m/s, or normalised).
        t0: time of the peak velocity (s, or normalised); default (None)
            :func:`start_from_rest`, 3 tau.
        sign: +1 compressive (``u_1`` rises to ``u_max``), -1 tensile (falls to ``-u_max``).
        theta_end: the column's final rotation, rad (paper convention), ramped as ``u_1``;
            0 (the default) leaves the rotation at 0.
    """

    u_max: float
    v_max: float
    t0: float | None = None
    sign: int = 1
    theta_end: float = 0.0

    def __post_init__(self) -> None:
        check_positive(self, "u_max", "v_max")
        if self.t0 is None:
            object.__setattr__(self, "t0", start_from_rest(self.u_max, self.v_max))
        check_positive(self, "t0")
        if self.sign not in (1, -1):
            raise ValueError(f"sign = {self.sign!r}: allowed 1 (compressive) or -1 (tensile)")
        if not math.isfinite(self.theta_end):
            raise ValueError(f"theta_end = {self.theta_end!r} rad is not finite")

    @property
    def tau(self) -> float:
        return self.u_max / (2.0 * self.v_max)

    def _ramp(self, t: ArrayLike, final: float, rate: float) -> Triple:
        """``final/2 (1 + tanh((t - t0)/tau))`` and its two derivatives, ``rate`` the peak
        of the first (``final/(2 tau)``)."""
        x = (np.asarray(t, dtype=float) - self.t0) / self.tau
        th = np.tanh(x)
        sech2 = 1.0 - th**2
        return 0.5 * final * (1.0 + th), rate * sech2, -2.0 * rate / self.tau * sech2 * th

    def displacement(self, t: ArrayLike) -> Triple:
        if self.sign == 1:  # u_max/(2 tau) = v_max
            return self._ramp(t, self.u_max, self.v_max)
        u, v, a = self._ramp(t, self.u_max, self.v_max)
        return -u, -v, -a

    def rotation(self, t: ArrayLike) -> Triple:
        if self.theta_end == 0.0:
            return super().rotation(t)
        return self._ramp(t, self.theta_end, self.theta_end / (2.0 * self.tau))


KIND = DriveKind(
    "impact",
    "the tanh impact u_1(t) = u_max/2 (1 + tanh((t - t0)/tau)), tau = u_max/(2 v_max)",
    keys=(
        Key("u_max", "final displacement u_max of the tanh impact", LENGTH, "mm"),
        Key("v_max", "peak velocity v_max of the impact", SPEED, "mm_s"),
        # None ("auto", the default): start_from_rest, 3 tau
        Key("t0", "time t0 of the peak velocity", TIME, "ms", default=None, auto=True),
        Key(
            "polarity",
            "compressive (a push) or tensile (a pull)",
            default="compressive",
            choices=tuple(POLARITIES),
        ),
        Key(
            "rotation",
            "the column's final rotation, ramped as u_1 (0: held)",
            ROTATION,
            "rad",
            default=0.0,
            bound="",
        ),
    ),
    rotates=lambda v: v["rotation"] != 0.0,
    signal=lambda v, params: Impact(
        u_max=v["u_max"],
        v_max=v["v_max"],
        t0=v["t0"],
        sign=POLARITIES[v["polarity"]],
        theta_end=v["rotation"],
    ),
    # the displacement rises monotonically, by half at the peak velocity t0, to u_max
    reach=lambda drive: (float(drive.t0), float(drive.u_max)),
)
