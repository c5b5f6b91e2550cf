"""Fig. 3(b)-(d) and S5(a)-(f): contour maps of the continuum's c and W; grey hatching where
no soliton exists ((S25) fails or the squares touch)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from evs.analysis.experiments.fig3_continuum import Result
from evs.analysis.procedures.maps import ContourMap

AXIS_LABEL = {"theta0": "θ0 (deg)", "K": "K", "alpha": "α"}


CAPTIONS = {  # one line under each figure in the report
    "fig3bcd_contours": (
        "The continuum soliton's W(A, K), c(A, θ0) and c(A, K), printed variant; hatched "
        "where no soliton exists ((S25) fails or A ≥ π/4 − θ0)."
    ),
    "figS5_contours": (
        "The continuum soliton's W and c over (A, θ0), (A, K) and (A, α), printed variant; "
        "hatched where no soliton exists."
    ),
}


def contour_panel(ax, fig, data: ContourMap, field: str, title: str) -> None:
    """Contours of c or log10 W over (A, ``data.axis``), the paper's panels; grey hatching
    where no soliton exists."""
    AA, YY, c, W, ok = data.A, data.Y, data.c, data.W, data.exists
    Z = c if field == "c" else np.log10(W)
    Yp = np.degrees(YY) if data.axis == "theta0" else YY
    cs = ax.contourf(AA, Yp, Z, levels=20, cmap="viridis")
    fig.colorbar(cs, ax=ax, label="c (a sqrt(k/m))" if field == "c" else "log10 W (a)")
    ax.contourf(AA, Yp, (~ok).astype(float), levels=[0.5, 1.5], colors=["0.85"], hatches=["//"])
    bad = np.argwhere(~ok)
    if len(bad):
        r, q = bad[len(bad) // 2]
        ax.text(
            AA[r, q],
            Yp[r, q],
            "no soliton",
            ha="center",
            va="center",
            fontsize=8,
            bbox={"fc": "white", "alpha": 0.7, "lw": 0},
        )
    ax.set_xlabel("A (rad)")
    ax.set_ylabel(AXIS_LABEL[data.axis])
    ax.set_title(title)


def plot(result: Result, name: str = "fig3bcd_contours") -> Figure:
    """The panels of figure ``name`` (``result.panels[name]``: axis, field, title), three to
    a row."""
    panels = result.panels[name]
    ncol = 3
    nrow = (len(panels) + ncol - 1) // ncol
    fig, axes = plt.subplots(
        nrow, ncol, figsize=(5 * ncol, 4 * nrow), constrained_layout=True, squeeze=False
    )
    for ax, (axis, field, title) in zip(axes.ravel(), panels, strict=False):
        contour_panel(ax, fig, result.maps[axis], field, f"{title} ({result.variant})")
    for ax in axes.ravel()[len(panels) :]:
        ax.set_visible(False)
    return fig
