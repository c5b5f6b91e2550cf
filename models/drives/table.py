"""The drive kind ``table``: a measured ``u_1(t)`` from a two-column CSV (t in s, u in m),
cubic-spline interpolated."""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.interpolate import CubicSpline

from evs.mjcf_gen.drive_kinds import DriveKind, Key, never
from evs.models.drives.base import ArrayLike, Drive, Triple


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


def _reach(drive: Table) -> tuple[float, float]:
    """The largest ``|u_1|`` and when, on 16 points per table row (a peak between rows
    counts)."""
    t = np.linspace(drive.t[0], drive.t[-1], 16 * len(drive.t))
    u = np.abs(drive.displacement(t)[0])
    return float(t[np.argmax(u)]), float(u.max())


KIND = DriveKind(
    "table",
    "a measured u_1(t) from a CSV of t_s,u_m rows, cubic-spline interpolated",
    keys=(Key("file", "a CSV of t_s,u_m", file=True),),
    rotates=never,
    signal=lambda values, params: Table.from_csv(values["file"]),
    reach=_reach,
)
