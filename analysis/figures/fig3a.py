"""Fig. 3(a): the driven chain's U and theta profiles against the continuum soliton's."""

from __future__ import annotations

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from evs.analysis.experiments.fig3a import Result

CAPTIONS = {  # one line under each figure in the report
    "fig3a_soliton_profiles": (
        "The chain driven by its own soliton (9)-(11), A = 0.05: U and θ at T = 10, 20, 30 "
        "(colours), continuum lines and chain markers, both variants, with the fitted c and "
        "W."
    ),
}


def plot(result: Result, name: str = "fig3a_soliton_profiles") -> Figure:
    """Normalised U (left axis) and theta (right axis) at T = 10, 20, 30: continuum (lines) and
    discrete chain (markers), one panel per variant."""
    runs = result.variants
    fig, axes = plt.subplots(
        1, len(runs), figsize=(7 * len(runs), 4.4), constrained_layout=True, squeeze=False
    )
    for ax, (variant, r) in zip(axes[0], runs.items(), strict=True):
        ax2 = ax.twinx()
        n = len(r.X)
        for k, _ in enumerate(r.times):
            col = f"C{k}"
            ax.plot(r.X_fine, r.U_continuum[k], color=col, lw=1.2)
            ax2.plot(r.X_fine, r.theta_continuum[k], color=col, lw=1.2, ls="--")
            ax.plot(r.X, r.U[k], "o", color=col, ms=3, mfc="none")
            ax2.plot(r.X, r.theta[k], "s", color=col, ms=3)
        ax.plot(
            [], [], "k-", label=f"continuum U: c = {r.c_continuum:.4f}, W = {r.W_continuum:.4f}"
        )
        ax.plot([], [], "k--", label="continuum θ")
        ax.plot(
            [],
            [],
            "ko",
            mfc="none",
            ms=4,
            label=f"discrete U: c = {r.c_U:.4f}, W = {r.W_U:.4f} (tanh fit)",
        )
        ax.plot([], [], "ks", ms=4, label=f"discrete θ: c = {r.c:.4f}, W = {r.W:.4f} (sech² fit)")
        for k, T in enumerate(r.times):
            ax.plot([], [], "s", color=f"C{k}", ms=6, label=f"T = {T:g}")
        ax.set_xlim(0, min(n - 1, 50))
        ax.set_xlabel("X (squares)")
        ax.set_ylabel("U = u / a")
        ax2.set_ylabel("θ (rad)")
        ax.set_title(
            f"(a) {variant} variant, A = {r.A}, T = " + ", ".join(f"{t:g}" for t in r.times)
        )
        ax.legend(fontsize=7, loc="upper right")
    return fig
