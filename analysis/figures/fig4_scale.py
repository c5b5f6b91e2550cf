"""Fig. 4 at scale: the ratio V^max / V_(S27)(U^max) over the 400-impact map, and along the long
chain and the long sample (:mod:`evs.analysis.experiments.fig4_scale`)."""

from __future__ import annotations

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from evs.analysis.experiments.fig4 import Distance
from evs.analysis.experiments.fig4_scale import Result

CAPTIONS = {  # one line under each figure in the report
    "fig4_ratio_map": (
        "The chain model over 400 impacts: V^max / V_(S27)(U^max) at squares 1, 20, 40, and "
        "its change from square 1 to 40."
    ),
    "fig4_ratio_distance": (
        "V^max / V_(S27)(U^max) along a long chain (solid) and a long free 6-row sample "
        "(dashed), per impact."
    ),
}


def _ratio_norm(*grids):
    """A log colour scale centred on ratio 1 (symmetric in log)."""
    r = np.concatenate([np.ravel(g) for g in grids])
    r = r[np.isfinite(r) & (r > 0)]
    top = float(np.exp(np.abs(np.log(r)).max())) if len(r) else 2.0
    return matplotlib.colors.LogNorm(vmin=1.0 / top, vmax=top)


def plot_ratio_map(result: Result) -> Figure:
    """V^max / V_(S27)(U^max) over the (u_max, v_max) grid, one panel per square
    (``result.map``), with the contours 0.9, 1, 1.1 and the line v_max = V_(S27)(u_max) on
    which the drive itself lies on the curve; the last panel is the ratio at the last square
    over the ratio at square 1."""
    summary = result.map
    sq = summary.squares
    n = len(sq) + 1
    fig, axes = plt.subplots(1, n, figsize=(4.6 * n, 4.6), constrained_layout=True)
    norm = _ratio_norm(*summary.ratio.values())
    uu = result.line_u
    line = result.line_v
    for ax, s in zip(axes, sq, strict=False):
        g = summary.ratio[s]
        art = ax.pcolormesh(summary.u, summary.v, g, shading="nearest", cmap="RdBu_r", norm=norm)
        cs = ax.contour(summary.u, summary.v, g, levels=[0.9, 1.0, 1.1], colors="k")
        ax.clabel(cs, fmt="%g", fontsize=7)
        ax.set_title(f"V^max / V_(S27)(U^max) at square {s}", fontsize=9)
    fig.colorbar(art, ax=list(axes[: len(sq)]), label="V^max / V_(S27)(U^max), energy variant")
    ax = axes[-1]
    change = summary.change(sq[-1]) + 1.0
    top = float(np.nanmax(np.abs(np.log(change)))) or 0.01
    cnorm = matplotlib.colors.LogNorm(vmin=np.exp(-top), vmax=np.exp(top))
    art = ax.pcolormesh(summary.u, summary.v, change, shading="nearest", cmap="PuOr", norm=cnorm)
    ax.set_title(f"ratio at square {sq[-1]} / ratio at square 1", fontsize=9)
    fig.colorbar(art, ax=ax, label=f"ratio at {sq[-1]} / ratio at 1")
    for ax in axes:
        ax.plot(uu, line, ":", color="gold", lw=2, label="v_max = V_(S27)(u_max)")
        for u, v in result.paper_impacts:
            ax.plot(u, v, "k*", ms=9)
        ax.set_yscale("log")
        ax.set_xlabel("u_max (mm)")
        ax.set_ylabel("v_max (mm/s)")
    axes[0].plot([], [], "k*", label="the paper's impacts")
    axes[0].legend(fontsize=7, loc="upper left")
    fig.suptitle(
        f"Chain model (energy): {summary.ratio[sq[0]].size} impacts; each record covers its "
        "drive and the pulse's passage before any reflection",
        fontsize=10,
    )
    return fig


def plot_ratio_distance(chain: list[Distance], sample: list[Distance]) -> Figure:
    """The ratio against the square along a long chain (solid) and a long free-edged 6-row
    sample (dashed), per impact."""
    fig, ax = plt.subplots(figsize=(8.5, 5.2), constrained_layout=True)
    impacts = list(dict.fromkeys([d.impact for d in chain] + [d.impact for d in sample]))
    colour = {imp: f"C{k % 10}" for k, imp in enumerate(impacts)}
    for rows, ls, what in ((chain, "-", "chain"), (sample, "--", "6-row sample")):
        for d in rows:
            ax.plot(d.squares, d.ratio, ls, color=colour[d.impact], lw=1.2)  # every square
        n = max(d.squares[-1] for d in rows)
        ax.plot([], [], ls, color="k", label=f"{what}, squares 1-{n}")
    for imp in impacts:
        ax.plot([], [], "s", color=colour[imp], label=f"({imp[0]:g} mm, {imp[1]:g} mm/s)")
    ax.axhspan(0.9, 1.1, color="0.9", zorder=0, label="within 10% of (S27)")
    ax.axhline(1.0, color="purple", lw=1)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("square j")
    ax.set_ylabel("V^max / V_(S27)(U^max), energy variant")
    ax.set_title("Fig. 4 at scale: the ratio along the row", fontsize=10)
    ax.legend(fontsize=7, ncol=2)
    return fig


def plot(result: Result, name: str = "fig4_ratio_map") -> Figure:
    """``fig4_ratio_map`` (:func:`plot_ratio_map`) or ``fig4_ratio_distance``
    (:func:`plot_ratio_distance`, the chain and the sample)."""
    if name == "fig4_ratio_map":
        return plot_ratio_map(result)
    if name == "fig4_ratio_distance":
        return plot_ratio_distance(list(result.chain), list(result.sample))
    raise ValueError(f"unknown figure {name!r}: allowed {', '.join(Result.figures)}")
