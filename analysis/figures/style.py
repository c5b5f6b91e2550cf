"""What every figure shares: the back-end, how a figure is written, the models' colours."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from evs.analysis.paper import TRACKED_ROW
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
