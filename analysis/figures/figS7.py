"""Fig. S7: amplitude and width of the rotation pulse along the chain, per drive."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from evs.analysis.experiments.figS7 import Result

CAPTIONS = {  # one line under each figure in the report
    "figS7_sech_inputs": (
        "The chain (S8, energy) driven by sech inputs (B = 20, 10, 5) and by its own soliton:"
        " the rotation pulse's amplitude and width along the chain."
    ),
}


def plot(result: Result, name: str = "figS7_sech_inputs") -> Figure:
    """Amplitude and width of the rotation pulse against distance: sech inputs vs the soliton."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.4), constrained_layout=True)
    for label, tr in result.tracks.items():
        a1.plot(tr.centre, np.abs(tr.amplitude) / np.abs(tr.amplitude[0]), label=label)
        a2.plot(tr.centre, tr.width, label=label)
    a1.set_xlabel("pulse centre X_c (squares)")
    a1.set_ylabel("|A'(X_c)| / |A'| at first fit")
    a1.set_title("rotation amplitude along the chain")
    a2.set_xlabel("pulse centre X_c (squares)")
    a2.set_ylabel("width W (squares)")
    a2.set_title("sech² width along the chain")
    for ax in (a1, a2):
        ax.legend(fontsize=8)
    fig.suptitle("Fig. S7: sech inputs U_1 = sech(T/B) form no soliton (chain (S8), energy)")
    return fig
