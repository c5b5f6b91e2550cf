"""E6: the free 6-row sample's lateral motion (``e6_lateral_motion``), and what makes its row 3
differ from the chain (``e6_lateral_edges``)."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from evs.analysis.experiments import e6
from evs.analysis.experiments.e6 import Cause, Motion, Result
from evs.analysis.figures.style import MODEL_STYLE, ROW

TIMES_MS = (7.0, 10.0, 13.0)  # the profiles' times
SQUARES = (5, 20)  # the squares whose u_j(t) is drawn
LATERAL_MS = 10.0  # the time of the lateral profiles


CAPTIONS = {  # one line under each figure in the report
    "e6_lateral_motion": (
        "E6: row 3 of the free 6-row sample with and without y motion, against the chain "
        "model, for the (4.10 mm, 1166 mm/s) impact."
    ),
    "e6_lateral_edges": (
        "What makes row 3 differ from the chain: (a) the number of rows, (b) the rows of the "
        "tallest sample (the edge zone, t ≤ 10 ms), (c) the transverse hinge stiffness k_s/k."
    ),
}


def plot(result: Result, name: str = "e6_lateral_motion") -> Figure:
    """The figure ``name`` of :attr:`Result.figures`: the comparison (``e6_lateral_motion``)
    or its explanation (``e6_lateral_edges``)."""
    if name == "e6_lateral_motion":
        return plot_motion(result.motion)
    if name == "e6_lateral_edges":
        return plot_edges(result.cause)
    raise ValueError(f"unknown figure {name!r}: allowed {', '.join(Result.figures)}")


# ---- the comparison -----------------------------------------------------------------------
def plot_motion(res: Motion, times_ms=TIMES_MS) -> Figure:
    """E6: row 3's displacement profiles with and without y motion, and the chain model."""
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2), constrained_layout=True)
    ax = axes[0]
    for key in e6.RUNS:
        t, u = res.t[key], res.u[key]
        for n, tm in enumerate(times_ms):
            k = int(np.argmin(np.abs(t - tm * 1e-3)))
            j = np.arange(1, u.shape[1] + 1)
            ax.plot(
                j,
                u[k] * 1e3,
                **(MODEL_STYLE[key] | {"label": None}),
                alpha=1.0 - 0.25 * n,
            )
    for key in e6.RUNS:
        ax.plot([], [], **MODEL_STYLE[key])
    ax.set_xlabel(f"square j (row {ROW + 1})")
    ax.set_ylabel("u_j (mm)")
    ax.set_title(f"profiles at t = {', '.join(f'{t:g}' for t in times_ms)} ms")
    ax.legend(fontsize=8)
    ax = axes[1]
    for key in e6.RUNS:
        t, u = res.t[key], res.u[key]
        for jj in SQUARES:
            ax.plot(
                t * 1e3,
                u[:, jj - 1] * 1e3,
                **(MODEL_STYLE[key] | {"label": f"{MODEL_STYLE[key]['label']}, j = {jj}"}),
                lw=1.0 if jj == max(SQUARES) else 1.8,
            )
    ax.set_xlabel("t (ms)")
    ax.set_ylabel("u_j (mm)")
    ax.set_title(f"row {ROW + 1}, squares {' and '.join(str(j) for j in SQUARES)}")
    ax.legend(fontsize=7)
    ax = axes[2]
    t = res.t["full"]
    k = int(np.argmin(np.abs(t - LATERAL_MS * 1e-3)))
    j = np.arange(1, res.v.shape[2] + 1)
    for i in range(res.v.shape[1]):
        ax.plot(j, res.v[k, i] * 1e3, label=f"row {i + 1}", lw=1.2)
    ax.set_xlabel("square j")
    ax.set_ylabel("v_j (mm)")
    ax.set_title(f"lateral displacement, dofs (x, y, rz), t = {LATERAL_MS:g} ms")
    ax.legend(fontsize=7, ncol=2)
    u_mm, v_mm_s = res.impact
    fig.suptitle(
        "E6: is 'squares do not move in y' a good assumption? "
        f"Impact ({u_mm:.2f} mm, {v_mm_s:g} mm/s)"
    )
    return fig


# ---- the explanation ----------------------------------------------------------------------
def _name(imp, s) -> str:
    return f"({imp[0]:g} mm, {imp[1]:g} mm/s){', 1%' if s != 1.0 else ''}"


def _rows_panel(ax, res: Cause, imps, styles) -> None:
    """(a): the difference of row 3 and of the middle row against the number of rows."""
    for c, imp in enumerate(imps):
        for s, st in styles.items():
            pts = sorted(
                (p for p in res.rows if p.impact == imp and p.scale == s), key=lambda p: p.rows
            )
            n = [p.rows for p in pts if p.row3 is not None]
            ax.plot(
                n,
                [p.row3 for p in pts if p.row3 is not None],
                color=f"C{c}",
                **st,
                label=f"row 3, {_name(imp, s)}",
            )
            ax.plot(
                [p.rows for p in pts],
                [p.middle for p in pts],
                color=f"C{c}",
                alpha=0.45,
                **st,
                label=f"middle row, {_name(imp, s)}" if s == 1.0 else None,
            )
        per = res.bound("periodic", imp).diff
        ax.axhline(per, color=f"C{c}", lw=0.8, ls="--")
    ax.axhline(e6.TARGET, color="grey", lw=0.8)
    ax.set_xscale("log", base=2)
    ax.set_xlabel("rows N (free edges)")
    ax.set_ylabel("max |u - u_chain| / max |u_chain|, t <= 10 ms")
    ax.set_title("(a) rows; dashed: periodic, 6 rows; grey: 5%")
    ax.legend(fontsize=6.5)


def _profile_panel(ax, res: Cause, imps, styles) -> None:
    """(a): the difference of each row of the tallest sample, its lower half."""
    for c, imp in enumerate(imps):
        for s, st in styles.items():
            prof = res.profile[(imp, s)]
            half = len(prof) // 2
            ax.plot(np.arange(1, half + 1), prof[:half], color=f"C{c}", **st, label=_name(imp, s))
    ax.axhline(e6.TARGET, color="grey", lw=0.8)
    ax.set_xlabel(f"row i (1-based) of the {max(p.rows for p in res.rows)}-row sample")
    ax.set_ylabel("difference from the chain, t <= 10 ms")
    ax.set_title("(b) across the tallest sample: the edge zone, t ≤ 10 ms")
    ax.legend(fontsize=7)


def _transverse_panel(ax, res: Cause, imps, styles) -> None:
    """(c): row 3 of the free sample, and the chain with k_s, against k_s/k."""
    for c, imp in enumerate(imps):
        for s, st in styles.items():
            pts = sorted(res.transverse_at(imp, s), key=lambda p: p.ratio)
            r = [p.ratio for p in pts]
            ax.plot(
                r,
                [p.free for p in pts],
                color=f"C{c}",
                **st,
                label=f"free 6 rows, {_name(imp, s)}",
            )
            if s == 1.0:
                ax.plot(
                    r,
                    [p.chain_ks for p in pts],
                    color=f"C{c}",
                    alpha=0.45,
                    ls="--",
                    label=f"chain with k_s, {_name(imp, s)}",
                )
    ax.axhline(e6.TARGET, color="grey", lw=0.8)
    ax.set_xscale("symlog", linthresh=0.01)
    ax.set_xlim(0.0, 1.3 * max(p.ratio for p in res.transverse))
    ax.set_xlabel("k_s / k")
    ax.set_ylabel("row 3: difference from the chain (S8), t <= 10 ms")
    ax.set_title("(c) transverse hinge stiffness")
    ax.legend(fontsize=6.5)


def plot_edges(res: Cause) -> Figure:
    """E6's explanation: the difference from the chain against the number of rows, across the
    rows of the tallest sample, and against k_s/k; full lines the printed impacts, dotted at
    1% of their amplitude."""
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.4), constrained_layout=True)
    imps = [i for i in e6.IMPACTS if any(p.impact == i for p in res.rows)]
    lo = min(e6.SCALES)
    styles = {1.0: {"ls": "-", "marker": "o"}, lo: {"ls": ":", "marker": "x"}}
    _rows_panel(axes[0], res, imps, styles)
    _profile_panel(axes[1], res, imps, styles)
    _transverse_panel(axes[2], res, imps, styles)
    fig.suptitle("E6: what makes row 3 of the free 6-row sample differ from the chain model")
    return fig
