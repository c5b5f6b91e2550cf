"""Fig. 3(b)-(d) and Fig. S5: the continuum soliton's speed c and width W, (9)-(11), over
(A, theta0), (A, K) and (A, alpha), the other two parameters at the paper's values, on the
maps' grid (:data:`~evs.analysis.procedures.maps.CONTOUR_RANGES`,
:data:`~evs.analysis.procedures.maps.A_RANGE`: the discrete maps' too).

Each map is NaN where no soliton exists: (S25) fails, or the squares would touch
(A >= pi/4 - theta0).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from evs.analysis.experiments.result import Result as _Result
from evs.analysis.procedures.maps import A_RANGE, CONTOUR_RANGES, ContourMap
from evs.mjcf_gen.params import normalized_preset
from evs.models import continuum

N_GRID = 160
VARIANT = "printed"  # the paper's maps are the printed (9)-(11)

# the panels (axis, field, title) of each figure, as the paper letters them
PANELS = {
    "fig3bcd_contours": (
        ("K", "W", "(b) W(A, K)"),
        ("theta0", "c", "(c) c(A, θ0)"),
        ("K", "c", "(d) c(A, K)"),
    ),
    "figS5_contours": (
        ("theta0", "W", "(a) W(A, θ0)"),
        ("K", "W", "(b) W(A, K)"),
        ("alpha", "W", "(c) W(A, α)"),
        ("theta0", "c", "(d) c(A, θ0)"),
        ("K", "c", "(e) c(A, K)"),
        ("alpha", "c", "(f) c(A, α)"),
    ),
}


def contour_data(axis: str, variant: str = VARIANT, n: int = N_GRID) -> ContourMap:
    """c and W of (9)-(11) over (A, axis) for axis in theta0, K, alpha, the others at the
    paper's values, on an n x n grid."""
    base = normalized_preset("prl2017")
    lo, hi = CONTOUR_RANGES[axis]
    A = np.linspace(*A_RANGE, n)
    Y = np.linspace(lo, hi, n)
    AA, YY = np.meshgrid(A, Y)
    t0 = YY if axis == "theta0" else base.theta0
    K = YY if axis == "K" else base.K
    al = YY if axis == "alpha" else base.alpha
    f = continuum.coupling(variant, K)
    c = continuum.speed_of(AA, t0, K, al, f)
    W = continuum.width_of(AA, t0, K, al, f)
    ok = continuum.exists_of(AA, t0, K, al, f) & (AA < np.pi / 4 - t0) & np.isfinite(W)
    return ContourMap(axis, AA, YY, np.where(ok, c, np.nan), np.where(ok, W, np.nan), ok)


@dataclass(frozen=True)
class Result(_Result):
    """The continuum's maps, one per axis (theta0, K, alpha), of one variant; ``panels``: the
    panels of each figure."""

    figures = ("fig3bcd_contours", "figS5_contours")

    variant: str
    maps: dict[str, ContourMap]
    panels: dict[str, tuple[tuple[str, str, str], ...]]


def compute(variant: str = VARIANT, n: int = N_GRID) -> Result:
    """The three maps of ``variant`` on n x n grids."""
    return Result(variant, {ax: contour_data(ax, variant, n) for ax in CONTOUR_RANGES}, PANELS)
