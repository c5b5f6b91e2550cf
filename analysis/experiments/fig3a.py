"""Fig. 3(a): the chain (S8) driven at its first square by the continuum soliton (9)-(11) of
amplitude A = 0.05, its U and theta profiles at T = 10, 20, 30 against the continuum's, with the
fitted c and W (:mod:`evs.analysis.procedures.discrete_soliton`), for both variants."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from evs.analysis.experiments.result import Result as _Result
from evs.analysis.procedures import discrete_soliton
from evs.mjcf_gen.params import normalized_preset
from evs.models.chain import COMPARED

A = 0.05
VARIANTS = COMPARED  # the printed (S8) first, as the paper's figures
N_FINE = 2000  # points of the continuum's curves


@dataclass(frozen=True)
class Profiles:
    """One variant: the chain's U and theta at ``times`` on squares ``X``, the continuum's
    (9), (11) at the same times on the fine grid ``X_fine`` (its peak passes X = 0 at T = 0),
    and the fitted speeds and widths (theta: sech^2 fits; U: tanh fits)."""

    A: float
    times: np.ndarray
    X: np.ndarray
    U: np.ndarray
    theta: np.ndarray
    X_fine: np.ndarray
    U_continuum: np.ndarray
    theta_continuum: np.ndarray
    c_continuum: float
    W_continuum: float
    c: float
    W: float
    c_U: float
    W_U: float


def profiles(r: discrete_soliton.DiscreteSoliton) -> Profiles:
    """The profiles of one driven chain, and the continuum's at its times."""
    sol = r.continuum
    n = r.solution.U.shape[1]
    X_fine = np.linspace(0, n - 1, N_FINE)
    shifts = [X_fine - sol.c * T for T in r.times]
    return Profiles(
        A=sol.A,
        times=np.asarray(r.times),
        X=np.arange(n, dtype=float),
        U=r.solution.U,
        theta=r.solution.theta,
        X_fine=X_fine,
        U_continuum=np.array([sol.U(x) for x in shifts]),
        theta_continuum=np.array([sol.theta(x) for x in shifts]),
        c_continuum=sol.c,
        W_continuum=sol.W,
        c=r.c,
        W=r.W,
        c_U=r.c_U,
        W_U=r.W_U,
    )


@dataclass(frozen=True)
class Result(_Result):
    """Fig. 3(a)'s profiles, per variant."""

    figures = ("fig3a_soliton_profiles",)

    variants: dict[str, Profiles]

    def markdown(self) -> str:
        lines = [
            "| chain (S8) and soliton | c, continuum | W, continuum | c, θ fit | W, θ fit "
            "| c, U fit | W, U fit |",
            "|---|---|---|---|---|---|---|",
            *(
                f"| {v} | {p.c_continuum:.4f} | {p.W_continuum:.4f} | {p.c:.4f} | {p.W:.4f} "
                f"| {p.c_U:.4f} | {p.W_U:.4f} |"
                for v, p in self.variants.items()
            ),
        ]
        return "\n".join(lines) + "\n"


def compute(A: float = A, n: int = 160) -> Result:
    """Each variant's chain of ``n`` squares driven by its own soliton of amplitude A."""
    norm = normalized_preset("prl2017")
    return Result({v: profiles(discrete_soliton.run(A, norm, v, n=n)) for v in VARIANTS})
