"""Along A at the paper's (theta0, K, alpha): the discrete chain's deviation from the
continuum's (9)-(11) and its drift over 100 squares, both variants (``fig3_discrete_cut``)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from evs.analysis.experiments.fig3_discrete_cut import Result

CAPTIONS = {  # one line under each figure in the report
    "fig3_discrete_cut": (
        "Along A at the paper's (θ0, K, α): how far the chain's c and W are from the "
        "continuum's, and the drift over 100 squares."
    ),
}


def plot(result: Result, name: str = "fig3_discrete_cut") -> Figure:
    """|deviation| of c, W (theta and U fits) and the fitted amplitude from the continuum's,
    and the drift of amplitude and width over 100 squares, along A; ``result.cuts[variant]``.

    Raises:
        ValueError: ``name`` is not the result's figure.
    """
    if name not in result.figures:
        raise ValueError(f"unknown figure {name!r}: allowed {', '.join(result.figures)}")
    cuts = result.cuts
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.6), constrained_layout=True)
    for variant, ls in (("printed", "-"), ("energy", "--")):
        m = cuts[variant]
        for attr, label, color in (
            ("dev_c", "c", "C0"),
            ("dev_W", "W (θ fit)", "C1"),
            ("dev_W_U", "W (U fit)", "C2"),
            ("dev_amp", "amplitude A'", "C5"),
        ):
            a1.plot(
                m.A,
                100 * np.abs(getattr(m, attr)[0]),
                ls,
                color=color,
                marker=".",
                label=f"{label}, {variant}",
            )
        for key, label, color in (("drift_A", "amplitude", "C3"), ("drift_W", "width", "C4")):
            a2.plot(
                m.A,
                100 * np.abs(m[key][0]),
                ls,
                color=color,
                marker=".",
                label=f"{label}, {variant}",
            )
    for ax in (a1, a2):
        ax.axhline(1.0, color="k", lw=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("A (rad)")
        ax.legend(fontsize=7, ncol=2)
    a1.set_ylabel("|discrete / continuum − 1| (%)")
    a1.set_title("discrete chain against (9)-(11), (θ0, K, α) = (25°, 0.073, 1.70)")
    a2.set_ylabel("|change over 100 squares| (%)")
    a2.set_title("drift of the rotation pulse over 100 squares")
    return fig
