"""Which chain did the paper integrate? Each chain (S8), printed and energy, driven by each
continuum soliton (9)-(11), printed and energy, at A = 0.05 and fitted as Fig. 3(a) is
(:func:`evs.analysis.procedures.discrete_soliton.run`), against the paper's c ~ 0.8030 and
W ~ 5.8824 (p. 3). The paper says it drove its chain with the printed (9) and (11).

W has two estimators, and the verdict depends on which: the sech^2 fit of the rotation pulse
with its amplitude free (as Fig. 3(a) is fitted; the chain settles at A' ~ 0.048), and the
same fit with the amplitude held at the drive's A (``W_theta_held``). The tolerances of the
check marks are this project's (``paper_values.toml``), not the paper's: it prints none.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from evs.analysis.experiments.result import Result as _Result
from evs.analysis.paper import paper_value
from evs.analysis.procedures import discrete_soliton
from evs.analysis.profiles import fit_sech2
from evs.mjcf_gen.params import normalized_preset

A = 0.05  # the soliton's amplitude, Fig. 3(a)'s


@dataclass(frozen=True)
class Pairing:
    """The chain of one variant driven by the continuum soliton of one variant: c and W from
    the rotation pulse's sech^2 fits (theta) and the displacement front's tanh fits (U)."""

    chain: str
    soliton: str
    c_theta: float
    W_theta: float
    c_U: float
    W_U: float
    W_theta_held: float  # the theta fit with its amplitude held at the drive's A


def held_width(r: discrete_soliton.DiscreteSoliton, A: float) -> float:
    """The mean width of the rotation pulse's sech^2 fits (9) at the profile times with the
    amplitude held at A (the drive's), as :func:`evs.analysis.procedures.discrete_soliton.run`
    fits it with the amplitude free."""
    X = np.arange(r.solution.theta.shape[1], dtype=float)
    fits = [fit_sech2(X, th, width_guess=r.continuum.W, amplitude=A) for th in r.solution.theta]
    return float(np.mean([f.width for f in fits]))


def pairings(A: float = A) -> list[Pairing]:
    """Every pairing of the printed and energy chains (S8) with the printed and energy
    solitons (9)-(11) at amplitude A, as Fig. 3(a) drives its chain (the paper says: with the
    printed (9) and (11))."""
    norm = normalized_preset("prl2017")
    out = []
    for chain in ("printed", "energy"):
        for sol in ("printed", "energy"):
            r = discrete_soliton.run(A, norm, chain, soliton_variant=sol)
            out.append(Pairing(chain, sol, r.c, r.W, r.c_U, r.W_U, held_width(r, A)))
    return out


def markdown(rows: list[Pairing]) -> str:
    """The four pairings against the paper's c ~ 0.8030 and W ~ 5.8824 (p. 3), with each
    value's deviation; a check mark: within the project's tolerance of the paper value."""
    c, W = paper_value("discrete_numerics.c_numeric"), paper_value("discrete_numerics.W_numeric")

    def cell(x, pv) -> str:
        return f"{x:.4f} ({x / pv.value - 1:+.2%}) {'✓' if pv.agrees(x) else '✗'}"

    lines = [
        "| chain (S8) | driven by soliton | c, θ fit | W, θ fit | W, θ fit, A' held at A "
        "| c, U fit | W, U fit |",
        "|---|---|---|---|---|---|---|",
        *(
            f"| {r.chain} | {r.soliton} | {cell(r.c_theta, c)} | {cell(r.W_theta, W)} | "
            f"{cell(r.W_theta_held, W)} | {cell(r.c_U, c)} | {cell(r.W_U, W)} |"
            for r in rows
        ),
    ]
    return "\n".join(lines) + "\n"


@dataclass(frozen=True)
class Result(_Result):
    """The four pairings (chain, soliton) at amplitude ``A``, printed chain first."""

    A: float
    rows: list[Pairing]

    def markdown(self) -> str:
        """The table of docs/results.md's ``pairings`` block (:func:`markdown`)."""
        return markdown(self.rows)

    def section(self) -> str:
        return (
            f"Each chain (S8) driven by each continuum soliton (9)-(11) at A = {self.A:g}, "
            "fitted as in Fig. 3(a); the paper says it drove its chain with the printed soliton "
            '(docs/results.md, "Which variant do the paper\'s numerics match?"). W by two '
            "estimators: the θ fit with its amplitude free (the chain settles at A' ~ 0.048) "
            f"and held at A = {self.A:g}; the verdict depends on which. ✓: within this "
            "project's tolerance (1.5% in c, 1% in W), not the paper's (it gives none):\n\n"
            + self.markdown()
        )


def compute(A: float = A) -> Result:
    """The four pairings at amplitude A (:func:`pairings`)."""
    return Result(A, pairings(A))
