"""A chain launched with a continuum's wave, and fitted: which wave the chain keeps.

The chain (S8) of a wave's variant is driven at its first square as the discrete maps drive
theirs (:mod:`evs.analysis.procedures.map_points`: the compiled RK4 at the maps' step, a chain
long enough, the rotation peak passing the driven square at ``LEAD_WIDTHS`` W/c), by one of
:data:`LAUNCHES`: (S24)'s soliton (9), (11) (:func:`evs.models.continuum.soliton`), the derived
continuum's c and W with (11)'s U profile, or the derived wave with its whole U profile
(:class:`evs.models.longwave.SolitonDrive`). At ``FIT_TIMES`` (T = 10, 20, 30 after the peak
passes) theta is fitted with A' sech^2 and U with a tanh front; c is the slope of the centres.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from evs.analysis.procedures.discrete_soliton import LEAD_WIDTHS
from evs.analysis.procedures.map_points import (
    FIT_TIMES,
    MIN_WIDTH_GUESS,
    chain_length,
    chain_timestep,
)
from evs.analysis.profiles import fit_front, fit_sech2, speed_from_centres
from evs.mjcf_gen.params import Normalized
from evs.models import chain_fast, continuum, longwave
from evs.models.chain import Chain
from evs.models.drives import SolitonMatched

# This procedure's version (evs.analysis.cache, "procedures"): it keeps nothing, the int is
# the rule of the floor
VERSION = 1
# the launches: (S24)'s soliton; the derived c, W with (11)'s U; the derived wave, its own U
LAUNCHES = ("S24", "derived, (11)'s U", "derived")


@dataclass(frozen=True)
class Launch:
    """The chain driven by one continuum's wave of amplitude A (``continuum``, one of
    :data:`LAUNCHES`): the model's c and W, and the chain's fitted c, W (theta and U fits) and
    amplitude A' at T = 10, 20, 30."""

    variant: str
    continuum: str
    A: float
    c_model: float
    W_model: float
    c: float
    W: float
    W_U: float
    A_fit: float


def launch(sol: continuum.Soliton, norm: Normalized, name: str) -> Launch:
    """Raises ValueError for a ``name`` not in :data:`LAUNCHES`.

    The chain of ``sol``'s variant driven as the maps drive theirs (compiled RK4 at the
    maps' step, chain length, peak at ``LEAD_WIDTHS`` W/c), fitted at ``FIT_TIMES``: by ``sol``
    itself (:class:`evs.models.drives.SolitonMatched`, the U profile (11)) or, for ``name``
    ``derived``, by the derived wave with its whole U profile
    (:class:`evs.models.longwave.SolitonDrive`)."""
    times = np.asarray(FIT_TIMES)
    T_peak = LEAD_WIDTHS * sol.W / sol.c
    n = chain_length(sol, norm, times[-1])
    chain = Chain(n=n, norm=norm, variant=sol.variant)
    if name not in LAUNCHES:
        raise ValueError(f"unknown launch {name!r}: allowed {', '.join(LAUNCHES)}")
    if name == "derived":
        drive = longwave.SolitonDrive.of(sol.A, norm, sol.variant, T_peak)
    else:
        drive = SolitonMatched.of(sol, T_peak)
    step = chain_timestep(chain)
    res = chain_fast.simulate(
        chain, T_peak + times[-1], timestep=step, drive=drive, T_eval=T_peak + times
    )
    X, guess = np.arange(n, dtype=float), max(sol.W, MIN_WIDTH_GUESS)
    th = [fit_sech2(X, p, width_guess=guess) for p in res.theta]
    fu = [
        fit_front(X, p, centre_guess=f.centre, width_guess=guess)
        for p, f in zip(res.U, th, strict=True)
    ]
    return Launch(
        variant=sol.variant,
        continuum=name,
        A=sol.A,
        c_model=sol.c,
        W_model=sol.W,
        c=speed_from_centres(times, [f.centre for f in th]),
        W=float(np.mean([f.width for f in th])),
        W_U=float(np.mean([f.width for f in fu])),
        A_fit=float(np.mean([f.amplitude for f in th])),
    )
