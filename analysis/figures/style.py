"""What every figure shares: the back-end, how a figure is written, the models' colours, a
row's profile at a time."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from evs.analysis.paper import TRACKED_ROW
from evs.analysis.procedures.impacts import RowHistory
from evs.mjcf_gen.files import atomic_write, check_writable_dir

MODEL_STYLE = {
    "full": {"color": "C0", "ls": "-", "label": "engine, dofs (x, y, rz)"},
    "noy": {"color": "C1", "ls": "--", "label": "engine, dofs (x, rz)"},
    "chain": {"color": "k", "ls": ":", "label": "chain model (S8), energy"},
}
ROW = TRACKED_ROW  # the row the paper tracks (0-based), in the figures' labels "row 3"


def save(fig: Figure, out_dir: Path, name: str, *, pdf: bool = False) -> Path:
    """Write ``fig`` to ``out_dir/name.png`` (or ``.pdf``) atomically and close it."""
    out = check_writable_dir(out_dir)
    path = out / f"{name}.{'pdf' if pdf else 'png'}"
    atomic_write(path, lambda fh: fig.savefig(fh, format="pdf" if pdf else "png", dpi=150))
    plt.close(fig)
    return path


def profile(run: RowHistory, t_s: float) -> tuple[np.ndarray, np.ndarray]:
    """A row's profile at the record nearest ``t_s``: squares 1..n and u_j in mm."""
    k = int(np.argmin(np.abs(run.t - t_s)))
    return np.arange(1, run.u.shape[1] + 1), run.u[k] * 1e3
