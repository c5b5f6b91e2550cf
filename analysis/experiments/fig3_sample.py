"""The free 6-row sample's (A, K) map (lattice ODE, RK4, fitted in row 3) against the
continuum's (9)-(11) and against the energy chain on the same 6x6 grid: is the chain's soliton
the sample's? (The maps ``sample-K-6`` and ``chain-energy-K-sample-6`` of
:mod:`evs.analysis.procedures.maps`.)
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from evs.analysis.experiments.result import Result as _Result
from evs.analysis.procedures import maps
from evs.analysis.procedures.maps import Map, MapSpec


def _pct(x: float) -> str:
    return f"{100 * x:+.0f}%" if abs(x) >= 0.1 else f"{100 * x:+.2g}%"


def table(s: Map, ch: Map | None) -> str:
    """docs/results.md's table of the sample ``s`` against the continuum and the energy chain
    ``ch`` on its grid (if given): the range of each deviation over the sample's fitted points,
    and how many points are a soliton."""
    lines = [
        f"The free 6-row sample, (A, K) on a {len(s.spec.Y)}×{len(s.spec.A)} grid, row 3, "
        "against the continuum (energy) and the energy chain on the same grid: the range "
        "over the sample's fitted points.",
        "",
        "| quantity | smallest | largest |",
        "|---|---|---|",
    ]
    rows = [("c / c_cont − 1", s.dev_c), ("W / W_cont − 1 (θ fit)", s.dev_W)]
    if ch is not None:
        both = s.ok & ch.ok
        rows += [
            ("c / c_chain − 1", np.where(both, s["c"] / ch["c"] - 1, np.nan)),
            ("W / W_chain − 1 (θ fit)", np.where(both, s["W"] / ch["W"] - 1, np.nan)),
        ]
    rows += [("drift over 100 squares (largest of amplitude, width)", s.drift)]
    for label, Z in rows:
        lines.append(f"| {label} | {_pct(np.nanmin(Z))} | {_pct(np.nanmax(Z))} |")
    n_lim = int((s.ok & (s["limits_exceeded"] > 0)).sum())
    lines += [
        "",
        f"Points simulated: {int(s.exists.sum())}; fitted: {int(s.ok.sum())}; a soliton "
        f"(drift ≤ 1%): {int(s.soliton().sum())}; past the contact or strain limit: {n_lim}; "
        f"computed in {np.sum(s['wall_s']):.0f} s"
        + (f" (the chain on its grid: {np.sum(ch['wall_s']):.0f} s)." if ch else "."),
    ]
    return "\n".join(lines)


@dataclass(frozen=True)
class Result(_Result):
    """The sample's map and the energy chain's on the same grid
    (:class:`evs.analysis.procedures.maps.Map` both)."""

    figures = ("fig3_sample",)

    sample: Map
    chain: Map

    def markdown(self) -> str:
        return table(self.sample, self.chain)


def specs() -> list[MapSpec]:
    """The sample's map, then the energy chain's on its grid."""
    return [maps.sample_spec(), maps.sample_chain_spec()]


def result(loaded: dict[str, Map]) -> Result:
    """The :class:`Result` of the maps of :func:`specs` (name -> map, in that order)."""
    sample, chain = loaded.values()
    return Result(sample, chain)


def compute() -> Result:
    """Both maps, computed into the cache where missing (a damaged row of a results.csv is
    dropped, one line on stderr, and computed again), one worker per core
    (:func:`evs.analysis.procedures.maps.result_of`)."""
    return maps.result_of(specs(), result, compute=True)


def cached() -> Result | None:
    """Both maps if they are in the cache, else None (nothing computed)."""
    return maps.result_of(specs(), result, compute=False)
