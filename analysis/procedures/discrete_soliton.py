"""The discrete chain driven by the continuum soliton: the numerics of Fig. 3(a).

The first square follows the soliton (9), (11) of amplitude A at ``X = 0`` (both U and theta);
the right end is free and far enough that its reflection never reaches the fitted pulses. At
the paper's times T = 10, 20, 30 (counted from the moment the rotation peak passes the driven
square) the rotation profile is fitted with ``A' sech^2((X - X_c)/W)`` and the displacement
profile with ``B (1 - tanh((X - X_c)/W))``; c is the slope of ``X_c(T)``.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from evs.analysis.profiles import PulseFit, fit_front, fit_sech2, speed_from_centres
from evs.mjcf_gen.params import Normalized
from evs.models.chain import ATOL, RTOL, Chain, ChainSolution
from evs.models.continuum import Soliton, soliton
from evs.models.drives import SolitonMatched

# This procedure's version (evs.analysis.cache, "procedures"): bump it when a change here changes
# its results; a kept result of a procedure that runs this one is then computed again.
VERSION = 1
# The drive starts at rest: its peak is this many widths (in time, W/c) after T = 0, where the
# soliton's rotation is A sech^2(8) = 4.5e-7 A.
LEAD_WIDTHS = 8.0


@dataclass(frozen=True)
class DiscreteSoliton:
    """Fits of the driven chain's pulse at the profile times.

    Attributes:
        continuum: the soliton that drives the chain (its ``variant`` may differ from the
            chain's, ``chain_variant``).
        times: (nt,) profile times, counted from the peak passing the driven square.
        theta_fits, U_fits: per time, the sech^2 fit of theta and the tanh fit of U.
        c: speed from the theta centres (a sqrt(k/m)); c_U likewise from the U fronts.
        W: mean theta width; W_U: mean U width (units of a).
        solution: the chain run (its T is shifted: ``solution.T - T_peak`` are profile times).
    """

    continuum: Soliton
    chain_variant: str
    times: np.ndarray
    T_peak: float
    theta_fits: tuple[PulseFit, ...]
    U_fits: tuple[PulseFit, ...]
    c: float
    c_U: float
    W: float
    W_U: float
    amplitude: float
    solution: ChainSolution

    def as_dict(self) -> dict[str, float | str]:
        return {
            "variant": self.chain_variant,
            "soliton_variant": self.continuum.variant,
            "A": self.continuum.A,
            "c": self.c,
            "W": self.W,
            "c_U": self.c_U,
            "W_U": self.W_U,
            "fitted_amplitude": self.amplitude,
            "c_continuum": self.continuum.c,
            "W_continuum": self.continuum.W,
        }


def run(
    A: float,
    norm: Normalized,
    variant: str = "energy",
    *,
    soliton_variant: str | None = None,
    times: Sequence[float] = (10.0, 20.0, 30.0),
    n: int = 160,
    rtol: float = RTOL,
    atol: float = ATOL,
) -> DiscreteSoliton:
    """Drive an ``n``-square chain of ``variant`` with the continuum soliton (9)-(11) of
    amplitude A of ``soliton_variant`` (default: the chain's own).

    Args:
        A: soliton amplitude, rad.
        norm: dimensionless parameters.
        variant: chain variant (S8): ``printed`` or ``energy``.
        soliton_variant: the variant whose continuum soliton drives the chain (the paper says
            it drove its chain with the printed (9), (11)).
        times: profile times (normalised), counted from the peak passing X = 0.
        n: squares; the default keeps the far end out of reach over T <= 30 (pulse centre at
            X ~ 24, leading tail and fastest linear waves, c_g <= 0.87, well short of X = 160).
    """
    sol = soliton(A, norm, soliton_variant or variant)
    times = np.asarray(times, dtype=float)
    T_peak = LEAD_WIDTHS * sol.W / sol.c
    chain = Chain(n=n, norm=norm, variant=variant)
    res = chain.simulate(
        T_peak + times.max(),
        drive=SolitonMatched.of(sol, T_peak),
        T_eval=T_peak + times,
        rtol=rtol,
        atol=atol,
    )
    X = np.arange(n, dtype=float)
    th_fits = tuple(fit_sech2(X, res.theta[k], width_guess=sol.W) for k in range(len(times)))
    U_fits = tuple(
        fit_front(X, res.U[k], centre_guess=f.centre, width_guess=sol.W)
        for k, f in enumerate(th_fits)
    )
    return DiscreteSoliton(
        continuum=sol,
        chain_variant=variant,
        times=times,
        T_peak=T_peak,
        theta_fits=th_fits,
        U_fits=U_fits,
        c=speed_from_centres(times, [f.centre for f in th_fits]),
        c_U=speed_from_centres(times, [f.centre for f in U_fits]),
        W=float(np.mean([f.width for f in th_fits])),
        W_U=float(np.mean([f.width for f in U_fits])),
        amplitude=float(np.mean([f.amplitude for f in th_fits])),
        solution=res,
    )
