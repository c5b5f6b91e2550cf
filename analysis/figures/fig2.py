"""Fig. 2(b), (c): row 3's profiles, the engine against the chain model (S8)."""

from __future__ import annotations

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from evs.analysis.experiments.fig2 import PANEL_C, Result
from evs.analysis.figures.style import profile

CAPTIONS = {  # one line under each figure in the report
    "fig2_profiles": (
        "Row 3's profiles, engine against the chain model (S8, energy): (b) five impacts at "
        "9.5 ms (two of them the paper's); (c) (4.10 mm, 1166 mm/s) at 6.7, 10 and 13.3 ms, "
        "with the engine's (x, rz) sample."
    ),
}


def plot(result: Result, name: str = "fig2_profiles") -> Figure:
    """Profiles at 9.5 ms for several impacts, and at 6.7, 10, 13.3 ms for (4.10, 1166)."""
    t_b, times_c = result.time_b_ms, result.times_c_ms
    engine, chain = result.engine, result.chain
    fig, (axb, axc) = plt.subplots(1, 2, figsize=(13, 4.5), constrained_layout=True)
    for n, key in enumerate(engine):
        col = f"C{n}"
        axb.plot(
            *profile(engine[key], t_b * 1e-3),
            color=col,
            marker="o",
            ms=3,
            label=f"({key[0]} mm, {key[1]:g} mm/s) engine",
        )
        axb.plot(*profile(chain[key], t_b * 1e-3), color=col, ls="--")
    axb.plot([], [], "k--", label="chain model (S8), energy")
    axb.set_xlabel("square j (row 3)")
    axb.set_ylabel("u_j (mm)")
    axb.set_title(f"(b) t = {t_b:g} ms")
    axb.legend(fontsize=7)
    for n, tm in enumerate(times_c):
        col = f"C{n}"
        axc.plot(
            *profile(engine[PANEL_C], tm * 1e-3),
            color=col,
            marker="o",
            ms=3,
            label=f"t = {tm:g} ms, engine (x, y, rz)",
        )
        axc.plot(
            *profile(chain[PANEL_C], tm * 1e-3),
            color=col,
            ls="--",
            label=f"t = {tm:g} ms, chain (S8), energy",
        )
        axc.plot(
            *profile(result.noy, tm * 1e-3),
            color=col,
            ls=":",
            label=f"t = {tm:g} ms, engine (x, rz)",
        )
    axc.set_xlabel("square j (row 3)")
    axc.set_ylabel("u_j (mm)")
    axc.set_title("(c) impact (4.10 mm, 1166 mm/s)")
    axc.legend(fontsize=7)
    return fig
