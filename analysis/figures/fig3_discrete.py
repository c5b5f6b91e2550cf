"""Fig. 3(b)-(d) and S5 from the discrete model: the chain's c and W maps, both variants
(``fig3_discrete``), and per variant their deviation from the continuum's (9)-(11) with the
drift over 100 squares (``fig3_discrete_dev_printed``, ``fig3_discrete_dev_energy``).

What the cut's and the sample's figures share with these (:func:`percent_panel`,
:func:`plotted_y`) is here too.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import matplotlib
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from evs.analysis.experiments.fig3_discrete import Result
from evs.analysis.figures.fig3_continuum import AXIS_LABEL, contour_panel

if TYPE_CHECKING:
    from evs.analysis.procedures.maps import Map

AXES = ("theta0", "K", "alpha")  # the panels' columns
DEV_ROWS = (  # the deviation figures' rows: (the Map attribute, its label)
    ("dev_c", "c / c_cont − 1"),
    ("dev_W", "W / W_cont − 1 (θ fit)"),
    ("dev_W_U", "W_U / W_cont − 1 (U fit)"),
    ("drift", "max(|ΔA'|, |ΔW|) / value, 100 squares"),
)


CAPTIONS = {  # one line under each figure in the report
    "fig3_discrete": (
        "c and W of the chain (S8) driven by its own soliton, by direct simulation, both "
        "variants, 20x20 points per map."
    ),
    "fig3_discrete_dev_printed": (
        "The printed chain's c and W (θ and U fits) against the continuum's (9)-(11), in "
        "percent, and the pulse's drift over 100 squares."
    ),
    "fig3_discrete_dev_energy": (
        "The energy chain's c and W (θ and U fits) against the continuum's (9)-(11), in "
        "percent, and the pulse's drift over 100 squares."
    ),
}


def _hatch_missing(ax, m: Map, Yp) -> None:
    """Grey hatching where the continuum soliton does not exist (not simulated)."""
    AA, _ = np.meshgrid(m.A, m.Y)
    if (~m.exists).any():
        ax.contourf(
            AA, Yp, (~m.exists).astype(float), levels=[0.5, 1.5], colors=["0.85"], hatches=["//"]
        )


def _mark(ax, m: Map, Yp, *, drift: bool = True) -> None:
    """Black dots: not a soliton (drift > 1% over 100 squares); red crosses: no fit."""
    AA, _ = np.meshgrid(m.A, m.Y)
    failed = m["status"] == "failed"
    if drift:
        bad = m.not_soliton() & ~failed
        ax.plot(AA[bad], Yp[bad], "k.", ms=2.5)
    ax.plot(AA[failed], Yp[failed], "rx", ms=4)


def plotted_y(m: Map) -> np.ndarray:
    """The map's y values as plotted (theta0 in degrees)."""
    return np.degrees(m.Y) if m.spec.axis == "theta0" else m.Y


def plot_maps(chain: dict[tuple[str, str], Map]) -> Figure:
    """c and W of the chain (S8) from direct simulation, both variants, over (A, theta0),
    (A, K), (A, alpha): ``chain[(variant, axis)]``. Hatched: no soliton (not simulated); dots:
    not a soliton (drift > 1% over 100 squares)."""
    fig, axes = plt.subplots(4, 3, figsize=(15, 15.5), constrained_layout=True)
    rows = [(v, f) for v in ("printed", "energy") for f in ("W", "c")]
    for r, (variant, fld) in enumerate(rows):
        for q, axis in enumerate(AXES):
            m, ax = chain[(variant, axis)], axes[r, q]
            n = f"{len(m.spec.Y)}×{len(m.spec.A)}"
            title = f"discrete {fld}(A, {AXIS_LABEL[axis].split()[0]}), {variant}, {n}"
            contour_panel(ax, fig, m.contour_data(), fld, title)
            _mark(ax, m, np.meshgrid(m.A, plotted_y(m))[1])
    return fig


def percent_panel(ax, fig, m: Map, Z: np.ndarray, label: str, *, signed: bool) -> None:
    """``Z`` (fractions) in percent on the map's grid, the 1% contour, hatching and marks."""
    Yp = plotted_y(m)
    AA, YY = np.meshgrid(m.A, Yp)
    P = 100.0 * Z
    if signed:
        norm = matplotlib.colors.SymLogNorm(linthresh=1.0, linscale=1.0, vmin=-100, vmax=100)
        cmap = "RdBu_r"
    else:
        norm = matplotlib.colors.LogNorm(vmin=0.01, vmax=100)
        cmap = "magma_r"
    art = ax.pcolormesh(
        AA,
        YY,
        np.clip(P, -100, 100) if signed else np.clip(P, 0.01, 100),
        shading="nearest",
        cmap=cmap,
        norm=norm,
    )
    fig.colorbar(art, ax=ax, label=f"{label} (%)")
    A_ok = np.where(np.isfinite(P), np.abs(P), np.nan)
    if np.isfinite(A_ok).sum() > 3 and np.nanmin(A_ok) < 1 < np.nanmax(A_ok):
        ax.contour(AA, YY, A_ok, levels=[1.0], colors="k", linewidths=1.2)
    _hatch_missing(ax, m, YY)
    _mark(ax, m, YY, drift=False)
    ax.set_xlabel("A (rad)")
    ax.set_ylabel(AXIS_LABEL[m.spec.axis])


def plot_deviation(chain: dict[tuple[str, str], Map], variant: str) -> Figure:
    """Relative deviation of the discrete chain's c and W from the continuum's (9)-(11), and the
    drift over 100 squares, over (A, theta0 | K | alpha) for one variant. Black line: 1%."""
    fig, axes = plt.subplots(4, 3, figsize=(15, 15.5), constrained_layout=True)
    for r, (attr, label) in enumerate(DEV_ROWS):
        for q, axis in enumerate(AXES):
            m, ax = chain[(variant, axis)], axes[r, q]
            percent_panel(ax, fig, m, getattr(m, attr), label, signed=attr != "drift")
            ax.set_title(f"{label}, {variant}", fontsize=10)
    fig.suptitle(
        f"Discrete chain ({variant}) against the continuum: black line 1%; hatched: no soliton; "
        "red x: no fit"
    )
    return fig


def plot(result: Result, name: str = "fig3_discrete") -> Figure:
    """``fig3_discrete`` (the maps) or ``fig3_discrete_dev_<variant>`` (their deviation).

    Raises:
        ValueError: ``name`` is not one of the result's figures.
    """
    if name == "fig3_discrete":
        return plot_maps(result.chain)
    if name in result.figures:
        return plot_deviation(result.chain, name.rsplit("_", 1)[1])
    raise ValueError(f"unknown figure {name!r}: allowed {', '.join(result.figures)}")
