"""Fig. S9(b): the force-strain curve (S36)-(S37) and the engine's quasi-static compression."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from evs.analysis.experiments.figS9 import Result

CAPTIONS = {  # one line under each figure in the report
    "figS9_force_strain": (
        "(S36)-(S37) against the engine's slow compression of a mirrored two-row lattice, in "
        "its homogeneous window and after it buckles."
    ),
}


def plot(result: Result, name: str = "figS9_force_strain") -> Figure:
    """(S36)-(S37) against the measured (eps, F), the homogeneous window and what follows it."""
    F, eps, mask = result.F, result.eps, result.window
    Fa, ea = result.F_s36, result.eps_s37
    fig, ax = plt.subplots(figsize=(7, 5), constrained_layout=True)
    ax.plot(ea, Fa, "k-", label="(S36)-(S37), discrete model")
    ax.plot(
        eps[mask],
        F[mask],
        "o",
        ms=4,
        mfc="none",
        color="C0",
        label="engine: slow compression, mirrored rows (homogeneous window)",
    )
    if (~mask).any() and mask.any():
        after = np.arange(len(mask)) > np.flatnonzero(mask)[-1]
        ax.plot(
            eps[after],
            F[after],
            ".",
            ms=2,
            color="C3",
            alpha=0.5,
            label="engine: after the homogeneous state buckles",
        )
    ax.set_xlim(0, ea.max())
    ax.set_ylim(min(0, float(np.nanmin(F[mask])) if mask.any() else 0), Fa.max() * 1.05)
    ax.set_xlabel("strain ε (S37)")
    ax.set_ylabel("force F (N)")
    ax.set_title("Fig. S9(b): uniaxial compression")
    ax.legend(fontsize=8)
    return fig
