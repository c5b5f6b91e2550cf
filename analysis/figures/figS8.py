"""Fig. S8: the dispersion bands (S33) and the lower band's velocities."""

from __future__ import annotations

import matplotlib.pyplot as plt
from matplotlib.figure import Figure

from evs.analysis.experiments.figS8 import Result

LINES = {"printed": "-", "energy": "--"}


CAPTIONS = {  # one line under each figure in the report
    "figS8_dispersion": (
        "The bands (S33) of both variants, and the lower band's group and phase velocities in"
        " units of a√(k/m) (E5)."
    ),
}


def plot(result: Result, name: str = "figS8_dispersion") -> Figure:
    """(a) Both bands per variant; (b) the lower band's group and phase velocity."""
    mu = result.mu
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.4), constrained_layout=True)
    for variant, b in result.variants.items():
        ls = LINES[variant]
        a1.plot(mu, b.omega[:, 0], "C0", ls=ls, label=f"lower band, {variant}")
        a1.plot(mu, b.omega[:, 1], "C3", ls=ls, label=f"upper band, {variant}")
        a2.plot(mu, b.group_velocity, "C0", ls=ls, label=f"group velocity, {variant}")
        a2.plot(mu, b.phase_velocity, "C2", ls=ls, label=f"phase velocity, {variant}")
    a1.set_xlabel("wavenumber μ (rad per square)")
    a1.set_ylabel("ω / sqrt(k/m)")
    a1.set_title("(a) dispersion (S33)")
    a2.set_xlabel("wavenumber μ (rad per square)")
    a2.set_ylabel("velocity / (a sqrt(k/m))")
    a2.set_title("(b) lower band (E5: units of a sqrt(k/m))")
    for ax in (a1, a2):
        ax.legend(fontsize=8)
    return fig
