"""The continuum derived from the chain: c along the paper's cut, the launched pulses, and the
lower band's phase velocity against each continuum's long-wave dispersion."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from evs.analysis.experiments.continuum_check import LAUNCHES, VARIANTS, Result

COLOURS = {"printed": "C0", "energy": "C3"}
MARKERS = {"S24": "o", "derived": "s"}
LAUNCH_MARKERS = dict(zip(LAUNCHES, ("o", "^", "s"), strict=True))
MU_SHOWN = 0.4  # rad per square: where c_lin - gamma mu^2 still describes the band

CAPTIONS = {  # one line under each figure in the report
    "continuum_check": (
        "(a) The chain's c along the paper's cut against (S24) and the derived continuum; (b) the"
        " chain launched with each one's wave: θ-fit width (filled) and amplitude (open); (c)"
        " the lower band's phase velocity (S33) against each travelling wave's c_lin − γ μ²."
    ),
}


def plot(result: Result, name: str = "continuum_check") -> Figure:
    """(a) c / c_model - 1 along the cut; (b) the launches; (c) the phase velocity."""
    fig, (a1, a2, a3) = plt.subplots(1, 3, figsize=(16, 4.6), constrained_layout=True)
    for v in VARIANTS:
        cut = result.cuts[v]
        for model, label in (("S24", "(S24)"), ("derived", "derived")):
            a1.semilogx(
                cut.A,
                100 * cut.deviation("c", model),
                color=COLOURS[v],
                marker=MARKERS[model],
                mfc="none" if model == "derived" else COLOURS[v],
                ls="-" if model == "derived" else ":",
                label=f"{v}: against {label}",
            )
    a1.axhline(0.0, color="k", lw=0.6)
    a1.set_xlabel("drive amplitude A (rad)")
    a1.set_ylabel("c / c_model − 1 (%)")
    a1.set_title("(a) the chain's c along the cut")
    for s in result.launches:
        if s.continuum not in (LAUNCHES[0], LAUNCHES[-1]):  # the middle one: in the table
            continue
        m = LAUNCH_MARKERS[s.continuum]
        for y, ls in ((s.W / s.W_model - 1, "width"), (s.A_fit / s.A - 1, "amplitude")):
            a2.plot(
                s.A,
                100 * y,
                m,
                color=COLOURS[s.variant],
                mfc="none" if ls == "amplitude" else COLOURS[s.variant],
                label=f"{s.variant}, {s.continuum}: {ls}",
            )
    a2.axhline(0.0, color="k", lw=0.6)
    a2.set_xscale("log")
    a2.set_xlabel("launched amplitude A (rad)")
    a2.set_ylabel("chain / launched − 1 (%), θ fit")
    a2.set_title("(b) launched with each continuum's wave")
    handles, labels = a2.get_legend_handles_labels()
    seen = dict(zip(labels, handles, strict=True))
    a2.legend(seen.values(), seen.keys(), fontsize=6, ncol=2)
    mu = np.asarray(result.mu)
    keep = mu <= MU_SHOWN
    mu = mu[keep]
    for v in VARIANTS:
        c0 = result.longwave_speed[v]
        a3.plot(
            mu,
            np.asarray(result.phase_velocity[v])[keep],
            color=COLOURS[v],
            label=f"{v}: chain (S33)",
        )
        for model, ls in (("S13", ":"), ("derived", "--")):
            g = result.gamma[v][model]
            a3.plot(mu, c0 - g * mu**2, color=COLOURS[v], ls=ls, label=f"{v}: {model}")
    a3.set_xlabel("wavenumber μ (rad per square)")
    a3.set_ylabel("phase velocity / (a sqrt(k/m))")
    a3.set_title("(c) lower band: c_lin − γ μ²")
    for ax in (a1, a3):
        ax.legend(fontsize=7)
    return fig
