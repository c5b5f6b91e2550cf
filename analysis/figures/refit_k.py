"""The k that the strip implies (``refit_k``): the arrival of the fastest signal along row 3,
and Fig. 1's impact on the strip at the paper's k and at the refitted k against the chain."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from evs.analysis.experiments import refit_k
from evs.analysis.experiments.refit_k import Result
from evs.analysis.figures import style  # noqa: F401  (the Agg back-end)

CAPTIONS = {  # one line under each figure in the report
    "refit_k": (
        "The fastest signal's arrival along row 3 of the strip and the chain, and row 3's "
        "profiles for the paper's two impacts at the paper's k and at the k refitted to 29 "
        "m/s."
    ),
}

LABELS = {
    "strip": ("C0", "-", "strip (6 x 40), paper's k"),
    "chain": ("k", ":", "chain (S8, energy), paper's k"),
    "strip_k_strip": ("C3", "--", "strip, k_strip"),
}


def plot(result: Result, name: str = "refit_k") -> Figure:
    """The figure ``refit_k``: (a) arrival times and their fits, (b) and (c) row 3's
    profiles at Fig. 1's times for the paper's two impacts."""
    if name != "refit_k":
        raise ValueError(f"unknown figure {name!r}: allowed {', '.join(Result.figures)}")
    fig, axes = plt.subplots(1, 3, figsize=(16, 4.6), constrained_layout=True)
    ax = axes[0]
    j0, j1 = refit_k.FIT_SQUARES
    for key, (c, ls, lab) in LABELS.items():
        t = result.arrival_ms[key]
        j = np.arange(1, len(t) + 1)
        ax.plot(j, t, color=c, ls=ls, label=lab)
    ax.axvspan(j0, j1, color="0.9", zorder=0, label=f"fitted squares {j0}-{j1}")
    ax.set_xlabel("square j (row 3)")
    ax.set_ylabel(f"arrival of {refit_k.FRACTION:.0%} of the drive's |u| (ms)")
    ax.set_title(
        f"(a) {result.labels[0]}:\nstrip {result.strip_m_s[refit_k.FRACTION][0]:.1f} m/s, "
        f"chain {result.chain_m_s[refit_k.FRACTION][0]:.1f} m/s, target "
        f"{result.target_m_s:g} m/s",
        fontsize=10,
    )
    ax.legend(fontsize=7)
    for ax, f in zip(axes[1:], result.fig12, strict=True):
        j = np.arange(1, f.u_chain_mm.shape[1] + 1)
        for n in range(len(f.times_ms)):
            a = 1.0 - 0.2 * n
            for key, u in (
                ("chain", f.u_chain_mm),
                ("strip", f.u_paper_mm),
                ("strip_k_strip", f.u_refit_mm),
            ):
                c, ls, lab = LABELS[key]
                ax.plot(j, u[n], color=c, ls=ls, alpha=a, label=lab if n == 0 else None)
        ax.set_xlabel("square j (row 3; the chain's row)")
        ax.set_ylabel("u_j (mm)")
        times = ", ".join(f"{t:g}" for t in f.times_ms)
        ax.set_title(
            f"({'bc'[result.fig12.index(f)]}) ({f.impact[0]:g} mm, {f.impact[1]:g} mm/s) at "
            f"t = {times} ms",
            fontsize=10,
        )
        ax.legend(fontsize=7)
    fig.suptitle(
        f"The k the strip implies: k_strip = {result.ratio:.2f} x the paper's k "
        "(k_theta scaled with k)"
    )
    return fig
