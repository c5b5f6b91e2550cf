"""The free 6-row sample's (A, K) map against the continuum and the energy chain on its grid
(``fig3_sample``): each cell's deviation in percent, and the drift over 100 squares."""

from __future__ import annotations

from typing import TYPE_CHECKING

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from evs.analysis.experiments.fig3_sample import Result
from evs.analysis.figures.fig3_discrete import percent_panel, plotted_y

if TYPE_CHECKING:
    from evs.analysis.procedures.maps import Map


CAPTIONS = {  # one line under each figure in the report
    "fig3_sample": (
        "The free 6-row sample (lattice ODE) driven by the chain's energy soliton, row 3, "
        "over (A, K): c and W against the continuum's and the chain's."
    ),
}


def _annotate(ax, m: Map, Z: np.ndarray) -> None:
    """Each cell's value in percent."""
    for i, y in enumerate(plotted_y(m)):
        for j, a in enumerate(m.A):
            v = 100 * Z[i, j]
            if np.isfinite(v):
                ax.text(
                    a,
                    y,
                    f"{v:.0f}" if abs(v) >= 10 else f"{v:.2g}",
                    ha="center",
                    va="center",
                    fontsize=6,
                )


def plot(result: Result, name: str = "fig3_sample") -> Figure:
    """The free 6-row sample (lattice ODE) driven by the energy soliton, row 3: deviation of c
    and W from the continuum and from the energy chain on the same grid, and the drift of
    each over 100 squares.

    Raises:
        ValueError: ``name`` is not the result's figure.
    """
    if name not in result.figures:
        raise ValueError(f"unknown figure {name!r}: allowed {', '.join(result.figures)}")
    sample, chain = result.sample, result.chain
    fig, axes = plt.subplots(2, 3, figsize=(15, 8), constrained_layout=True)
    both = sample.ok & chain.ok
    with np.errstate(invalid="ignore"):
        panels = [
            (sample, sample.dev_c, "sample: c / c_cont − 1", True),
            (sample, sample.dev_W, "sample: W / W_cont − 1 (θ fit)", True),
            (sample, sample.drift, "sample: drift over 100 squares", False),
            (sample, np.where(both, sample["c"] / chain["c"] - 1, np.nan), "c / c_chain − 1", True),
            (
                sample,
                np.where(both, sample["W"] / chain["W"] - 1, np.nan),
                "W / W_chain − 1 (θ fit)",
                True,
            ),
            (chain, chain.drift, "chain (energy): drift over 100 squares", False),
        ]
    AA, YY = np.meshgrid(sample.A, sample.Y)
    past = sample.ok & (sample["limits_exceeded"] > 0)
    for ax, (m, Z, label, signed) in zip(axes.ravel(), panels, strict=True):
        percent_panel(ax, fig, m, Z, label, signed=signed)
        _annotate(ax, m, Z)
        ax.set_title(label, fontsize=10)
        if m is sample:
            ax.plot(AA[past], YY[past], "s", mfc="none", mec="k", ms=14)
    fig.suptitle(
        "Free 6-row sample (x, y, rz; lattice ODE, RK4), row 3, against the continuum and the "
        "chain (numbers in %; open squares: past the contact or strain limit; red x: no fit)"
    )
    return fig
