"""Head-on collisions (``collisions``): space-time maps of theta with the pulses' paths (the
local maxima of |theta|) and the lone pulses' free-flight paths."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from evs.analysis.experiments.collisions import Map, Result
from evs.analysis.figures import style  # noqa: F401 (the Agg back-end, as every figure)

CAPTIONS = {  # one line under each figure in the report
    "collisions": (
        "Head-on collisions: space-time maps of θ with each pulse's peak (markers) and its "
        "free-flight path (lines), in the chain, the 6-row lattice, a tensile pulse against a"
        " soliton, and the free strip."
    ),
}


def plot(result: Result, name: str = "collisions") -> Figure:
    """The four maps of :attr:`Result.maps`: the chain's and the 6-row lattice's
    same-direction collisions, the soliton against the tensile pulse, and the strip."""
    if name != "collisions":
        raise ValueError(f"unknown figure {name!r}: allowed {', '.join(Result.figures)}")
    fig, axes = plt.subplots(2, 2, figsize=(12, 9), constrained_layout=True)
    for ax, m in zip(axes.ravel(), result.maps, strict=True):
        _panel(fig, ax, m)
    fig.suptitle("Head-on collisions: theta (paper convention), pulse paths and free flight")
    return fig


def _panel(fig: Figure, ax, m: Map) -> None:
    n = m.theta.shape[1]
    lim = float(np.abs(m.theta[:, 1:-1]).max())
    im = ax.pcolormesh(np.arange(n), m.time, m.theta, cmap="RdBu_r", vmin=-lim, vmax=lim,
                       shading="nearest", rasterized=True)  # fmt: skip
    fig.colorbar(im, ax=ax, label="theta (rad)")
    ax.plot(m.path_square, m.path_time, "k.", ms=1.5, label="pulse peaks (local max |theta|)")
    ax.plot(m.free_left, m.time, "--", color="C2", lw=1.2, label="free flight, left pulse alone")
    ax.plot(m.free_right, m.time, "--", color="C4", lw=1.2, label="free flight, right pulse alone")
    ax.set_xlim(0, n - 1)
    ax.set_xlabel("square j (0-based)")
    ax.set_ylabel("time T (sqrt(m/k))" if m.time_unit == "T" else "time t (ms)")
    ax.set_title(m.title, fontsize=9)
    ax.legend(fontsize=7, loc="upper center")
