"""The free strip's solitary-wave iteration: the last profile per row, c(A) and W(A) against
the chain and the paper, and the convergence per iteration."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from evs.analysis.experiments.strip_wave import Result

CAPTIONS = {  # one line under each figure in the report
    "strip_wave": (
        "The free 6-row strip's pulse after launch, cut and relaunch: u, v, θ per row at one "
        "amplitude, c and W against the chain's soliton and the paper's, and the profile "
        "change and residual per relaunch."
    ),
}


def plot(result: Result, name: str = "strip_wave") -> Figure:
    """Top: u/a, v/a, theta per row at ``profile_A`` against xi = j - X_c. Bottom: c(A),
    W(A) (strip, chain, continuum, the paper's A = 0.05 values) and the profile change and
    residual per iteration, one line per amplitude."""
    r = result
    fig, axes = plt.subplots(2, 3, figsize=(16, 8.5), constrained_layout=True)
    for ax, field, label in zip(
        axes[0], ("u", "v", "theta"), ("u / a", "v / a", "θ (rad)"), strict=True
    ):
        for row in range(getattr(r, field).shape[0]):
            ax.plot(r.xi, getattr(r, field)[row], ".-", ms=3, lw=0.8, label=f"row {row + 1}")
        ax.set_xlabel("ξ = j − X_c (squares, a)")
        ax.set_ylabel(label)
        ax.set_title(f"{field} per row, last iteration, drive A = {r.profile_A:g}")
        ax.legend(fontsize=7)
    ax = axes[1, 0]
    ax.plot(r.amplitudes, r.c, "o-", label="strip (last iteration), at the drive's A")
    ax.plot(r.strip_A, r.c, "^", color="C0", mfc="none", label="strip, at its own fitted A")
    ax.plot(r.amplitudes, r.chain_c, "s--", label="chain (S8), energy")
    ax.plot(r.amplitudes, r.theory_c, "k-", label="continuum (9)-(11), printed")
    ax.plot([0.05], [r.printed["c_theory"]], "k*", ms=10, label="paper, theory (A = 0.05)")
    ax.plot([0.05], [r.printed["c_numeric"]], "rx", ms=9, label="paper, numerics (A = 0.05)")
    ax.set_xlabel("A (rad)")
    ax.set_ylabel("c (a √(k/m))")
    ax.set_title("speed")
    ax.legend(fontsize=7)
    ax = axes[1, 1]
    ax.plot(r.amplitudes, r.W, "o-", label="strip (last iteration), at the drive's A")
    ax.plot(r.strip_A, r.W, "^", color="C0", mfc="none", label="strip, at its own fitted A")
    ax.plot(r.amplitudes, r.chain_W, "s--", label="chain (S8), energy")
    ax.plot(r.amplitudes, r.theory_W, "k-", label="continuum (9)-(11), printed")
    ax.plot([0.05], [r.printed["W_theory"]], "k*", ms=10, label="paper, theory (A = 0.05)")
    ax.plot([0.05], [r.printed["W_numeric"]], "rx", ms=9, label="paper, numerics (A = 0.05)")
    ax.set_xlabel("A (rad)")
    ax.set_ylabel("W (a)")
    ax.set_title("width")
    ax.legend(fontsize=7)
    ax = axes[1, 2]
    it = np.arange(r.history["delta"].shape[1])
    for i, A in enumerate(r.amplitudes):
        col = f"C{i % 10}"
        ax.semilogy(it, r.history["delta"][i], "o-", color=col, ms=3, label=f"A = {A:g}")
        ax.semilogy(it, r.history["residual"][i], "x--", color=col, ms=3)
    ax.plot([], [], "ko-", label="profile change δ_n")
    ax.plot([], [], "kx--", label="residual (relative)")
    ax.set_xlabel("iteration (0: the launch)")
    ax.set_ylabel("δ_n, residual (1)")
    ax.set_title("convergence")
    ax.legend(fontsize=6, ncol=3, loc="upper right")
    fig.suptitle("The free 6-row strip: launch, cut, relaunch")
    return fig
