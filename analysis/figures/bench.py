"""What accuracy costs in time: the work-precision plot of :mod:`evs.analysis.bench`."""

from __future__ import annotations

from typing import Any

import matplotlib.pyplot as plt
from matplotlib.figure import Figure


def plot_work_precision(result: dict[str, Any]) -> Figure:
    """Log-log work-precision plot: error against median wall time, one line per method."""
    fig, ax = plt.subplots(figsize=(8, 6), constrained_layout=True)
    methods = sorted({p["method"] for p in result["points"]})
    for k, m in enumerate(methods):
        pts = sorted((p for p in result["points"] if p["method"] == m), key=lambda p: p["wall_s"])
        label = m + (f" (order {result['order'][m]:.2f})" if m in result["order"] else "")
        ax.loglog(
            [p["wall_s"] for p in pts],
            [max(p["error"], 1e-16) for p in pts],
            marker="os^vD<>ph"[k % 9],
            label=label,
        )
    for eps in result["cheapest"]:  # the target errors
        ax.axhline(float(eps), color="0.8", lw=0.8, zorder=0)
    ax.set_xlabel("wall time, median of repeats (s)")
    ax.set_ylabel("error max|u - u_ref| / max|u_ref|")
    ax.set_title(
        f"work-precision, {result['scene']} "
        f"(reference agreement {result['reference']['agreement']:.1e})"
    )
    ax.legend(fontsize=8)
    return fig
