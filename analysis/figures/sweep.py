"""A sweep's metric over two of its varied keys (``evs plot``)."""

from __future__ import annotations

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

# A results.csv's text columns (evs.analysis.results_file: FIXED_COLUMNS, TAIL_COLUMNS): never
# an axis, even where read_results reads them as numbers (a message column all empty is NaN).
SWEEP_TEXT_COLUMNS = ("key", "status", "message")


def plot_sweep(
    table: dict[str, np.ndarray], x: str, y: str, z: str, *, log_z: bool = False
) -> Figure:
    """A sweep's metric ``z`` over two varied keys ``x`` and ``y``: a colour map if the runs
    form a full grid, else coloured markers. Runs that did not finish ok are crossed out.

    Raises:
        ValueError: ``x``, ``y`` or ``z`` is not a column of ``table``, or not a numeric one
            (``status``, ``message``, ``key``); the message names the numeric columns.
    """
    for name in (x, y, z):
        if name not in table:
            raise ValueError(f"column {name!r} is not in the results: allowed {', '.join(table)}")
    numeric = [
        k
        for k, col in table.items()
        if k not in SWEEP_TEXT_COLUMNS and np.issubdtype(np.asarray(col).dtype, np.number)
    ]
    for axis, name in (("x", x), ("y", y), ("z", z)):
        if name not in numeric:
            raise ValueError(
                f"{axis} = {name!r}: the column is not numeric (it holds e.g. "
                f"{str(table[name][0])!r}): allowed {', '.join(numeric)}"
            )
    ok = table["status"] == "ok"
    X, Y, Z = (np.asarray(table[n], float) for n in (x, y, z))
    fig, ax = plt.subplots(figsize=(6.4, 4.8), constrained_layout=True)
    xs, ys = np.unique(X), np.unique(Y)
    norm = matplotlib.colors.LogNorm() if log_z else None
    if len(xs) * len(ys) == len(X) and len(xs) > 1 and len(ys) > 1:
        grid = np.full((len(ys), len(xs)), np.nan)
        grid[np.searchsorted(ys, Y), np.searchsorted(xs, X)] = np.where(ok, Z, np.nan)
        art = ax.pcolormesh(xs, ys, grid, shading="nearest", cmap="viridis", norm=norm)
    else:
        art = ax.scatter(X[ok], Y[ok], c=Z[ok], cmap="viridis", norm=norm, s=25)
    if (~ok).any():
        ax.plot(X[~ok], Y[~ok], "rx", label=f"{int((~ok).sum())} runs failed")
        ax.legend(fontsize=8)
    fig.colorbar(art, ax=ax, label=z)
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    undefined = int((ok & ~np.isfinite(Z)).sum())
    note = f"; blank: {undefined} runs where it is undefined (NaN)" if undefined else ""
    ax.set_title(f"{z} over {len(X)} runs{note}", fontsize=10)
    return fig
