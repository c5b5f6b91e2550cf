"""Along A at the paper's (theta0, K, alpha): the discrete chain's c, W (theta and U fits) and
fitted amplitude A' against the continuum's (9)-(11), and the drift over 100 squares, for both
variants (the maps ``cut-<variant>-25`` of :mod:`evs.analysis.procedures.maps`, 25 amplitudes
from 0.002 to 0.33, geometrically spaced).

Also what the tables of all the discrete maps compare (:data:`QUANTITIES`) and how far along a
row each holds (:func:`threshold`): the amplitude up to which its deviation stays within
``maps.TOL`` = 1%.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from evs.analysis.experiments.result import Result as _Result
from evs.analysis.procedures import maps
from evs.analysis.procedures.maps import TOL, Map, MapSpec

QUANTITIES = {  # what the tables compare: (label, the Map attribute)
    "c": ("c", "dev_c"),
    "W": ("W (θ fit)", "dev_W"),
    "W_U": ("W (U fit)", "dev_W_U"),
    "amplitude": ("amplitude A'", "dev_amp"),
    "drift": ("drift over 100 squares", "drift"),
}


def threshold(A: np.ndarray, dev: np.ndarray, exists: np.ndarray, tol: float = TOL) -> float:
    """Along one row of a map: the amplitude up to which ``|dev| <= tol`` holds, from the
    smallest simulated A on, where ``|dev|`` first reaches ``tol`` (linear interpolation between
    grid points). 0 if it fails at the row's first simulated point; the row's largest simulated
    A if it never fails; NaN if nothing in the row was simulated. A point that was simulated
    but not fitted counts as failing."""
    idx = np.flatnonzero(exists)
    if not len(idx):
        return math.nan
    x = np.abs(np.asarray(dev, dtype=float))[idx]
    a = np.asarray(A, dtype=float)[idx]
    bad = ~(x <= tol)  # NaN (no fit) fails
    if not bad.any():
        return float(a[-1])
    k = int(np.argmax(bad))
    if k == 0:
        return 0.0
    if not np.isfinite(x[k]):
        return float(a[k - 1])
    return float(np.interp(tol, [x[k - 1], x[k]], [a[k - 1], a[k]]))


def cut_row(m: Map) -> list[str]:
    """The cut's cells: per quantity, the amplitude up to which it holds to 1% (``all`` with
    its largest deviation if it holds at every amplitude)."""
    cells = []
    for _, attr in QUANTITIES.values():
        dev = np.abs(getattr(m, attr)[0])
        a = threshold(m.A, dev, m.exists[0])
        if np.all(dev[m.exists[0]] <= TOL):
            cells.append(f"all A ≤ {m.A[-1]:.2g} (largest {100 * np.nanmax(dev):.2g}%)")
        else:
            cells.append(f"{a:.2g}")
    return cells


def table(cuts: list[Map]) -> str:
    """docs/results.md's table of the cuts: per variant, where each quantity leaves 1%."""
    labels = [label for label, _ in QUANTITIES.values()]
    lines = [
        "At (θ0, K, α) = (25°, 0.073, 1.70), A from 0.002 to 0.33: the amplitude up to which "
        "each quantity is within 1% of the continuum's (the drift: below 1%).",
        "",
        "| variant | " + " | ".join(labels) + " |",
        "|---|" + "---|" * len(labels),
    ]
    for m in cuts:
        lines.append(f"| {m.spec.variant} | " + " | ".join(cut_row(m)) + " |")
    if cuts:
        t = ", ".join(f"{m.spec.variant} {np.sum(m['wall_s']):.0f} s" for m in cuts)
        lines += ["", f"{len(cuts[0].spec.A)} amplitudes, geometrically spaced; computed in {t}."]
    return "\n".join(lines)


@dataclass(frozen=True)
class Result(_Result):
    """The cut of each variant (variant -> :class:`evs.analysis.procedures.maps.Map`, one row
    over A)."""

    figures = ("fig3_discrete_cut",)

    cuts: dict[str, Map]

    def markdown(self) -> str:
        return table(list(self.cuts.values()))


def specs() -> list[MapSpec]:
    """The cut of each variant, printed first."""
    return [maps.cut_spec(v) for v in maps.VARIANTS]


def result(loaded: dict[str, Map]) -> Result:
    """The :class:`Result` of the maps of :func:`specs` (name -> map)."""
    return Result({m.spec.variant: m for m in loaded.values()})


def compute() -> Result:
    """The cuts, computed into the cache where missing (a damaged row of its results.csv is
    dropped, one line on stderr, and computed again), one worker per core
    (:func:`evs.analysis.procedures.maps.result_of`)."""
    return maps.result_of(specs(), result, compute=True)


def cached() -> Result | None:
    """The cuts if both are in the cache, else None (nothing computed)."""
    return maps.result_of(specs(), result, compute=False)
