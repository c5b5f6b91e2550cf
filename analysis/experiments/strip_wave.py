"""The free 6-row strip's own solitary waves: launch the chain's soliton, relaunch its pulse.

At each of :data:`AMPLITUDES` (over Fig. 3's axis, the paper's 0.05 included) the energy-chain
soliton of amplitude A drives the free 6-row strip and its pulse is cut out and relaunched
:data:`ITERATIONS` times on a fresh strip (:mod:`evs.analysis.procedures.strip_wave`: the
method, why, and the definitions of the profile change and of the residual). Per amplitude it
reports, at the last iteration, the strip pulse's c (a sqrt(k/m)), W (a) and fitted amplitude,
whether the iteration converged (profile change below
:data:`evs.analysis.procedures.strip_wave.TOL` and the amplitude changing by less than TOL/10
per iteration), and the residual; against the chain's soliton (the discrete chain (S8), energy
variant, driven by the same continuum soliton, :mod:`evs.analysis.procedures.discrete_soliton`)
and the paper's printed theory (continuum (9)-(11), printed variant) and numerics at A = 0.05.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from evs.analysis.experiments.result import Result as _Result
from evs.analysis.paper import paper_value
from evs.analysis.procedures import discrete_soliton, strip_wave
from evs.models import continuum

AMPLITUDES = (0.005, 0.01, 0.02, 0.05, 0.08, 0.12, 0.16, 0.2, 0.25, 0.3)  # rad, Fig. 3's axis
ITERATIONS = 6
PROFILE_A = 0.05  # the amplitude whose last profile the figure shows
FIELDS = ("s", "A", "W", "c", "delta", "delta_theta", "residual", "residual_abs")


@dataclass(frozen=True)
class Result(_Result):
    """Per amplitude (rows of the arrays, ``amplitudes`` the chain soliton's A that launched
    the pulse): ``history[f]`` (n_A, ITERATIONS + 1), NaN after a pulse is lost, for f in
    :data:`FIELDS` (iteration 0 is the launch); the last iteration's c, W, strip_A, residual,
    converged; the chain's (chain_c, chain_W) and the continuum's printed-variant (theory_c,
    theory_W) at the same A; and the last profile at :data:`PROFILE_A` (xi, u, v, theta, each
    (6, n))."""

    figures: ClassVar[tuple[str, ...]] = ("strip_wave",)
    amplitudes: np.ndarray
    history: dict[str, np.ndarray]
    c: np.ndarray
    W: np.ndarray
    strip_A: np.ndarray
    residual: np.ndarray
    converged: np.ndarray
    decay: np.ndarray
    chain_c: np.ndarray
    chain_W: np.ndarray
    chain_residual: np.ndarray
    theory_c: np.ndarray
    theory_W: np.ndarray
    printed: dict[str, float]
    profile_A: float
    xi: np.ndarray
    u: np.ndarray
    v: np.ndarray
    theta: np.ndarray

    def markdown(self) -> str:
        lines = [
            "| A (drive) | relaunches | strip A (last) | c | W | chain c | chain W | theory c "
            "| theory W | decay p | profile change | residual | chain's residual | converged |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
        ]
        for i, A in enumerate(self.amplitudes):
            done = np.isfinite(self.history["A"][i])
            delta = self.history["delta"][i][done]
            lines.append(
                f"| {A:.3g} | {int(done.sum()) - 1} | {self.strip_A[i]:.4f} | {self.c[i]:.4f} "
                f"| {self.W[i]:.2f} | {self.chain_c[i]:.4f} | {self.chain_W[i]:.2f} "
                f"| {self.theory_c[i]:.4f} | {self.theory_W[i]:.2f} | {self.decay[i]:.2f} "
                f"| {delta[-1]:.2f} | {self.residual[i]:.2f} | {self.chain_residual[i]:.1e} "
                f"| {'yes' if self.converged[i] else 'no'} |"
            )
        return "\n".join(lines)

    def section(self) -> str:
        n = int(self.converged.sum())
        A_first, A_last = self.history["A"][:, 1], self.strip_A
        return (
            "The chain's energy soliton launched into the free 6-row strip (lattice ODE, RK4), "
            f"its pulse cut out and relaunched up to {ITERATIONS} times, "
            f"{strip_wave.TRAVEL:g} squares each (`evs experiment strip_wave`). c in a√(k/m), "
            "W in a; the strip's A, c and W are the last relaunch's sech² fit of θ averaged "
            "over the six rows; decay p: A ~ s^-p over the second half of the relaunches "
            "(s the distance travelled; 0 for a solitary wave, 1/3 for a linear pulse's Airy "
            "spreading); profile change and residual (relative, chain units) as defined in "
            "`analysis/procedures/strip_wave.py`; the chain's residual is the same measure for the "
            "mirrored chain's soliton on the lattice ODE, 100 squares (or 12 W) from its "
            "drive.\n\n"
            + self.markdown()
            + f"\n\n{n} of {len(self.amplitudes)} amplitudes converged. Over the relaunches "
            f"the pulse's amplitude falls from {A_first.min():.3f}–{A_first.max():.3f} to "
            f"{A_last.min():.3f}–{A_last.max():.3f} and its speed stays within "
            f"{self.c.min():.3f}–{self.c.max():.3f} (the chain's soliton: "
            f"{self.chain_c.min():.3f}–{self.chain_c.max():.3f}). The paper prints "
            f"c = {self.printed['c_theory']:.4f}, W = {self.printed['W_theory']:.4f} (theory) "
            f"and c ≈ {self.printed['c_numeric']:.4f}, W ≈ {self.printed['W_numeric']:.4f} "
            "(its chain numerics) at A = 0.05.\n"
        )

    def to_json(self) -> dict[str, Any]:
        from evs.analysis.experiments.result import plain

        return plain(
            {
                "amplitudes": self.amplitudes,
                "c": self.c,
                "W": self.W,
                "converged": [bool(x) for x in self.converged],
                "residual": self.residual,
                "chain_c": self.chain_c,
                "chain_W": self.chain_W,
                "chain_residual": self.chain_residual,
                "strip_A": self.strip_A,
                "decay_exponent": self.decay,
                "theory_c": self.theory_c,
                "theory_W": self.theory_W,
                "history": self.history,
            }
        )


def converged(its: list[strip_wave.Iteration], n_expected: int) -> bool:
    """The last iteration's profile change below TOL and its amplitude changing by less than
    TOL/10 from the one before (a run that lost its pulse early never converges)."""
    if len(its) < n_expected or len(its) < 2:
        return False
    a, b = its[-2], its[-1]
    return bool(b.delta < strip_wave.TOL and abs(b.A - a.A) < strip_wave.TOL / 10 * abs(b.A))


def compute(amplitudes: tuple[float, ...] = AMPLITUDES, iterations: int = ITERATIONS) -> Result:
    """Run the iteration at every amplitude (about 20 s on 2 cores)."""
    K = strip_wave.paper_K()
    norm = strip_wave.sample_scene(0.05, K, 2, 1e-3).params.normalized()
    hist = {f: np.full((len(amplitudes), iterations + 1), np.nan) for f in FIELDS}
    conv, decay, chain_c, chain_W, chain_r, th_c, th_W = [], [], [], [], [], [], []
    profile = None
    for i, A in enumerate(amplitudes):
        its, prof = strip_wave.iterate(A, K, iterations=iterations)
        for k, it in enumerate(its):
            for f in FIELDS:
                hist[f][i, k] = getattr(it, f)
        conv.append(converged(its, iterations + 1))
        decay.append(strip_wave.decay_exponent(its))
        if profile is None or math.isclose(A, PROFILE_A):
            profile = (A, prof)
        chain = discrete_soliton.run(A, norm, "energy")
        chain_c.append(chain.c)
        chain_W.append(chain.W)
        chain_r.append(strip_wave.chain_residual(A)[0])
        sol = continuum.soliton(A, norm, "printed")
        th_c.append(sol.c)
        th_W.append(sol.W)
    last = {f: np.array([row[np.isfinite(row)][-1] for row in hist[f]]) for f in FIELDS}
    A_prof, prof = profile
    return Result(
        amplitudes=np.asarray(amplitudes, dtype=float),
        history=hist,
        c=last["c"],
        W=last["W"],
        strip_A=last["A"],
        residual=last["residual"],
        converged=np.asarray(conv, dtype=bool),
        decay=np.asarray(decay),
        chain_c=np.asarray(chain_c),
        chain_W=np.asarray(chain_W),
        chain_residual=np.asarray(chain_r),
        theory_c=np.asarray(th_c),
        theory_W=np.asarray(th_W),
        printed={
            "c_theory": paper_value("continuum.c_A005").value,
            "W_theory": paper_value("continuum.W_A005").value,
            "c_numeric": paper_value("discrete_numerics.c_numeric").value,
            "W_numeric": paper_value("discrete_numerics.W_numeric").value,
        },
        profile_A=float(A_prof),
        xi=prof.xi,
        u=prof.u,
        v=prof.v,
        theta=prof.theta,
    )
