"""Fig. 1(b)-(e): row 3's u_j(t) as a colour map, and its profiles, per impact."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from evs.analysis.experiments.fig1 import Result
from evs.analysis.figures.style import profile

CAPTIONS = {  # one line under each figure in the report
    "fig1_impacts": (
        "Engine, full 6x40 sample: row 3's u_j(t) and its profiles at 7, 10, 13 and 16 ms, "
        "for the paper's two impacts."
    ),
}


def plot(result: Result, name: str = "fig1_impacts") -> Figure:
    """Spatiotemporal u_j(t) of row 3 and profiles at t = 7, 10, 13, 16 ms, per impact."""
    runs = result.runs
    n = len(runs)
    fig, axes = plt.subplots(n, 2, figsize=(12, 3.6 * n), constrained_layout=True, squeeze=False)
    letters = iter("bcde")
    for (um, vm), run in runs.items():
        ax_st, ax_pr = axes[list(runs).index((um, vm))]
        j = np.arange(1, run.u.shape[1] + 1)
        mesh = ax_st.pcolormesh(j, run.t * 1e3, run.u * 1e3, shading="nearest", cmap="viridis")
        fig.colorbar(mesh, ax=ax_st, label="u_j (mm)")
        ax_st.set_xlabel("square j (row 3)")
        ax_st.set_ylabel("t (ms)")
        ax_st.set_title(f"({next(letters)}) engine, 6x40, impact ({um} mm, {vm:g} mm/s)")
        for tm in result.times_ms:
            ax_pr.plot(*profile(run, tm * 1e-3), marker="o", ms=3, label=f"t = {tm:g} ms")
        ax_pr.set_xlabel("square j (row 3)")
        ax_pr.set_ylabel("u_j (mm)")
        ax_pr.set_title(f"({next(letters)}) profiles, engine (x, y, rz)")
        ax_pr.legend(fontsize=8)
    return fig
