"""The edge zone (``edge_zone``): the rows x time map of the difference from the chain with its
5% contour, the zone's depth against time, and the edge row's lateral hump behind the pulse."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.colors import LogNorm
from matplotlib.figure import Figure

from evs.analysis.experiments import edge_zone
from evs.analysis.experiments.edge_zone import Result
from evs.analysis.figures import style  # noqa: F401  (the Agg back-end)

CAPTIONS = {  # one line under each figure in the report
    "edge_zone": (
        "The edge zone of a tall free sample against the chain: (a) the difference per row "
        "over time with the 5% contour, (b) its depth against time, (c) the edge row's hump, "
        "(d) the 2D lattice's bands."
    ),
}


def plot(result: Result, name: str = "edge_zone") -> Figure:
    """The figure ``edge_zone``: (a) the map, (b) the depth, (c) the edge row's v(j), (d) the
    2D lattice's bands along y."""
    if name != "edge_zone":
        raise ValueError(f"unknown figure {name!r}: allowed {', '.join(Result.figures)}")
    fig, grid = plt.subplots(2, 2, figsize=(13, 9), constrained_layout=True)
    axes = grid.ravel()
    c0 = result.cases[0]
    ax = axes[0]
    rows = np.arange(1, c0.D.shape[1] + 1)
    D = np.where(np.isfinite(c0.D) & (c0.D > 0), c0.D, np.nan)
    mesh = ax.pcolormesh(c0.t_ms, rows, D.T, norm=LogNorm(1e-3, 1.0), shading="nearest")
    fig.colorbar(mesh, ax=ax, label="difference from the chain over [0, t]")
    cs = ax.contour(c0.t_ms, rows, np.nan_to_num(D.T), levels=[edge_zone.TARGET], colors="w")
    ax.clabel(cs, fmt={edge_zone.TARGET: f"{edge_zone.TARGET:.0%}"}, fontsize=8)
    ax.plot([], [], color="w", label=f"{edge_zone.TARGET:.0%} contour")
    ax.set_xlabel("end of the window t (ms)")
    ax.set_ylabel("row from the free edge")
    ax.set_title(f"(a) {c0.label}, {edge_zone.ROWS} x {edge_zone.COLUMNS} sample")
    ax.legend(fontsize=8, loc="upper left")
    ax = axes[1]
    lo, hi = edge_zone.FIT_MS
    for n, c in enumerate(result.cases):
        g = c.growth_rows_per_ms[edge_zone.TARGET]
        ax.plot(c.t_ms, c.depth_rows, color=f"C{n}", label=f"{c.label}: {g:.2f} rows/ms")
        tt = np.array([lo, hi])
        ax.plot(tt, c.intercept_rows + g * tt, color=f"C{n}", ls=":", lw=1)
    ct = result.predicted_m_s / result.a_mm  # rows/ms
    tt = np.array([lo, hi])
    mid = np.interp(lo, c0.t_ms, c0.depth_rows)
    ax.plot(tt, mid + ct * (tt - lo), "k--", label=f"slope c_T = {ct:.2f} rows/ms")
    ax.set_xlabel("t (ms)")
    ax.set_ylabel(f"depth (rows with difference > {edge_zone.TARGET:.0%})")
    ax.set_title(f"(b) depth; dotted: fits over {lo:g}-{hi:g} ms")
    ax.legend(fontsize=7)
    ax = axes[2]
    last = result.cases[-1]
    j = np.arange(1, last.v_edge_mm.shape[1] + 1)
    for n, tm in enumerate(edge_zone.PROFILE_TIMES_MS):
        k = int(np.argmin(np.abs(last.t_ms - tm)))
        ax.plot(j, last.v_edge_mm[n], color=f"C{n}", label=f"t = {tm:g} ms")
        ax.axvline(last.bulk_col[k], color=f"C{n}", ls=":", lw=1)
    ax.set_xlabel("square j")
    ax.set_ylabel("edge row's v_j (mm, per unit of the impact's scale)")
    ax.set_title(
        f"(c) {last.label}: edge hump {last.hump_m_s:.1f} m/s,\n"
        f"c_R = {result.bands.c_R * result.unit_m_s:.1f} m/s; dotted: the bulk pulse's peak",
        fontsize=10,
    )
    ax.legend(fontsize=7)
    ax = axes[3]
    b = result.bands
    for n in range(b.omega.shape[1]):
        ax.plot(
            b.q, b.omega[:, n], color="0.3", lw=1, label="bands (2 x 2 cell)" if n == 0 else None
        )
    qq = b.q[b.q <= 0.6]
    ax.plot(qq, b.c_T * qq, "C3--", label=f"c_T q, c_T = {b.c_T:.4f}")
    ax.plot(qq, b.c_L * qq, "C0--", label=f"c_L q, c_L = {b.c_L:.4f}")
    ax.set_xlabel("q_y a (rad), q = (0, q_y)")
    ax.set_ylabel("omega / sqrt(k/m)")
    ax.set_title("(d) the 2D lattice's bands along y (lattice ODE's Hessian)", fontsize=10)
    ax.legend(fontsize=7)
    fig.suptitle("The edge zone: where the free sample differs from the chain (S8, energy)")
    return fig
