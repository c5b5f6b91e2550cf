"""One function per figure. Each takes the computed data (or computes it), draws it with the
paper's axes, units and labels, and writes PNG (or PDF) to an output directory.

Simulating and plotting are separate: the ``compute_*`` helpers run the models, the ``plot_*``
functions only draw, so a test can draw from a small trajectory.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from analysis import crosscheck
from mjcf_gen.files import atomic_write, check_writable_dir

MODEL_STYLE = {
    "full": {"color": "C0", "ls": "-", "label": "engine, dofs (x, y, rz)"},
    "noy": {"color": "C1", "ls": "--", "label": "engine, dofs (x, rz)"},
    "chain": {"color": "k", "ls": ":", "label": "chain model (S8), energy"},
}


def save(fig, out_dir: Path, name: str, *, pdf: bool = False) -> Path:
    """Write ``fig`` to ``out_dir/name.png`` (or ``.pdf``) atomically and close it."""
    out = check_writable_dir(out_dir)
    path = out / f"{name}.{'pdf' if pdf else 'png'}"
    atomic_write(path, lambda fh: fig.savefig(fh, format="pdf" if pdf else "png", dpi=150))
    plt.close(fig)
    return path


def plot_e6(res: crosscheck.E6Result, times_ms=(7.0, 10.0, 13.0)):
    """E6: row 3's displacement profiles with and without y motion, and the chain model."""
    r = crosscheck.TRACKED_ROW
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2), constrained_layout=True)
    ax = axes[0]
    for key in ("full", "noy", "chain"):
        traj = getattr(res, key)
        row = 0 if key == "chain" else r
        for n, tm in enumerate(times_ms):
            k = int(np.argmin(np.abs(traj.t - tm * 1e-3)))
            j = np.arange(1, traj.u.shape[2] + 1)
            ax.plot(
                j,
                traj.u[k, row] * 1e3,
                **(MODEL_STYLE[key] | {"label": None}),
                alpha=1.0 - 0.25 * n,
            )
    for key in ("full", "noy", "chain"):
        ax.plot([], [], **MODEL_STYLE[key])
    ax.set_xlabel("square j (row 3)")
    ax.set_ylabel("u_j (mm)")
    ax.set_title(f"profiles at t = {', '.join(f'{t:g}' for t in times_ms)} ms")
    ax.legend(fontsize=8)
    ax = axes[1]
    for key in ("full", "noy", "chain"):
        traj = getattr(res, key)
        row = 0 if key == "chain" else r
        for jj in (5, 20):
            ax.plot(
                traj.t * 1e3,
                traj.u[:, row, jj - 1] * 1e3,
                **(MODEL_STYLE[key] | {"label": f"{MODEL_STYLE[key]['label']}, j = {jj}"}),
                lw=1.0 if jj == 20 else 1.8,
            )
    ax.set_xlabel("t (ms)")
    ax.set_ylabel("u_j (mm)")
    ax.set_title("row 3, squares 5 and 20")
    ax.legend(fontsize=7)
    ax = axes[2]
    k = int(np.argmin(np.abs(res.full.t - 10e-3)))
    j = np.arange(1, res.full.u.shape[2] + 1)
    for i in range(res.full.v.shape[1]):
        ax.plot(j, res.full.v[k, i] * 1e3, label=f"row {i + 1}", lw=1.2)
    ax.set_xlabel("square j")
    ax.set_ylabel("v_j (mm)")
    ax.set_title("lateral displacement, dofs (x, y, rz), t = 10 ms")
    ax.legend(fontsize=7, ncol=2)
    fig.suptitle("E6: is 'squares do not move in y' a good assumption? Impact (4.10 mm, 1166 mm/s)")
    return fig


def figure_e6(out_dir: Path, *, pdf: bool = False) -> Path:
    return save(plot_e6(crosscheck.e6()), out_dir, "e6_lateral_motion", pdf=pdf)


FIGURES: dict[str, Callable[..., Path]] = {"e6": figure_e6}


def make(name: str, out_dir: Path, *, pdf: bool = False) -> list[Path]:
    """Draw figure ``name`` (or ``all``) into ``out_dir``."""
    if name != "all" and name not in FIGURES:
        raise ValueError(f"unknown figure {name!r}: allowed all, {', '.join(FIGURES)}")
    names = list(FIGURES) if name == "all" else [name]
    return [FIGURES[n](out_dir, pdf=pdf) for n in names]
