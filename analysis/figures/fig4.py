"""Fig. 4 / S6: the (S27) curve and the simulated (U^max, V^max), and the ratio
V^max / V_(S27)(U^max) at each square (:mod:`evs.analysis.experiments.fig4`)."""

from __future__ import annotations

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from evs.analysis.experiments.fig4 import Result

FILLS = {"chain": "full", "engine": "none"}  # filled markers: the chain model
LABELS = {"chain": "chain model (S8), energy", "engine": "engine, free 6-row sample, row 3"}


CAPTIONS = {  # one line under each figure in the report
    "fig4_Umax_Vmax": (
        "(a) The (S27) curve and the simulated (U^max, V^max) at squares 1-20, chain and "
        "engine, 14 impacts; (b) V^max / V_(S27)(U^max) per impact against the square."
    ),
}


def plot(result: Result, name: str = "fig4_Umax_Vmax") -> Figure:
    """(a) The (S27) curve in the U^max - V^max plane and the simulated maxima, zoomed to the
    markers (inset: the whole curve); (b) each impact's ratio V^max / V_(S27)(U^max) (energy
    variant) against the square; ``result.markers``: model -> impact -> (U^max, V^max) at the
    paper's squares."""
    markers = result.markers
    squares = list(result.squares)
    fig, (ax, bx) = plt.subplots(
        1, 2, figsize=(13, 6.4), constrained_layout=True, gridspec_kw={"width_ratios": [1.25, 1]}
    )
    inset = ax.inset_axes([0.68, 0.05, 0.3, 0.26])  # below the curve, where no marker is
    curves = result.s27
    for variant, ls in (("energy", "-"), ("printed", "--")):
        U, V = curves[variant]
        for a in (ax, inset):
            a.plot(U, V, color="purple", ls=ls, lw=1.2, label=f"(S27), {variant}")
    shapes = "os^vDP"
    allU = np.concatenate([U for m in markers.values() for U, _ in m.values()])
    allV = np.concatenate([V for m in markers.values() for _, V in m.values()])
    for model, markers_m in markers.items():
        fill = FILLS.get(model, "full")
        for U, V in markers_m.values():
            for n in range(len(squares)):
                ax.plot(U[n], V[n], shapes[n % 6], color=f"C{n}", fillstyle=fill, ms=5)
            inset.plot(U, V, ".", color="0.3", ms=2)
    paper = [imp for imp in result.paper_impacts if imp in next(iter(markers.values()))]
    first = next(iter(markers.values()))
    for imp in paper:
        U, V = first[imp]
        ax.annotate(
            f"paper ({imp[0]:g} mm, {imp[1]:g} mm/s)",
            (U[0], V[0]),
            xytext=(8, 6),
            textcoords="offset points",
            fontsize=7,
        )
    x0, x1 = allU.min(), allU.max()
    y1 = allV.max()
    pad = 0.06 * (x1 - x0)
    ax.set_xlim(x0 - pad, x1 + pad)
    ax.set_ylim(0.0, 1.08 * y1)
    inset.add_patch(
        matplotlib.patches.Rectangle(
            (x0 - pad, 0.0), x1 - x0 + 2 * pad, 1.08 * y1, fill=False, ec="k", lw=0.8
        )
    )
    inset.set_title("the whole (S27) curve", fontsize=7)
    inset.tick_params(labelsize=6)
    for n, sq in enumerate(squares):
        ax.plot([], [], shapes[n % 6], color=f"C{n}", label=f"square {sq}")
    for model in markers:
        ax.plot([], [], "ko", fillstyle=FILLS.get(model, "full"), label=LABELS[model])
    ax.set_xlabel("U^max = max(u) / a")
    ax.set_ylabel("V^max = max(du/dt) / (a sqrt(k/m))")
    n_imp = len(first)
    ax.set_title(f"(a) Fig. 4 / S6: {n_imp} impacts per model, zoomed to the markers", fontsize=10)
    ax.legend(fontsize=7, ncol=4, loc="upper center", bbox_to_anchor=(0.5, -0.1))
    # (b) the ratio against the square
    styles = {"chain": "-", "engine": "--"}
    for k, imp in enumerate(first):
        for model in markers:
            r = result.ratios[model][imp]
            bx.plot(squares, r, styles.get(model, "-"), color=f"C{k % 10}", marker=".", lw=1)
    # label each impact at square 1 (where both models start from the drive's own ratio),
    # spread out vertically (in log) so that no two labels overlap
    ratios = result.ratios[next(iter(markers))]
    r1 = {imp: float(ratios[imp][0]) for imp in first}
    order = sorted(first, key=lambda imp: r1[imp])
    y = np.log([r1[imp] for imp in order])
    for n in range(1, len(y)):
        y[n] = max(y[n], y[n - 1] + 0.075)
    for k, imp in enumerate(order):
        bx.annotate(
            f"({imp[0]:g}, {imp[1]:g})",
            (squares[0], r1[imp]),
            xytext=(-1.2, float(np.exp(y[k]))),
            textcoords="data",
            fontsize=6,
            va="center",
            ha="right",
            color=f"C{list(first).index(imp) % 10}",
            arrowprops={"arrowstyle": "-", "color": "0.7", "lw": 0.5},
        )
    bx.axhspan(0.9, 1.1, color="0.9", zorder=0, label="within 10% of (S27)")
    bx.axhline(1.0, color="purple", lw=1)
    for model in markers:
        bx.plot([], [], styles.get(model, "-"), color="k", label=LABELS[model])
    bx.set_yscale("log")
    bx.set_xlim(-8.5, squares[-1] + 1)
    bx.set_xticks(squares)
    bx.set_xlabel("square j")
    bx.set_ylabel("V^max / V_(S27)(U^max), energy variant")
    bx.set_title("(b) the ratio at each square, per impact (u_max mm, v_max mm/s)", fontsize=10)
    bx.legend(fontsize=7, loc="upper right")
    return fig
