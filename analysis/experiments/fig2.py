"""Fig. 2(b), (c): row 3's profiles in the engine's 6x40 sample against the chain model (S8),
for five impacts at 9.5 ms, and for (4.10 mm, 1166 mm/s) at 6.7, 10 and 13.3 ms (with the
engine's (x, rz) sample too).

The paper prints only two of the five impacts of Fig. 2(b); the other three are ours, spread
over the same range of (u_max, v_max).
"""

from __future__ import annotations

from dataclasses import dataclass

from evs.analysis import cache
from evs.analysis.experiments.result import Result as _Result
from evs.analysis.paper import TRACKED_ROW, paper_value
from evs.analysis.procedures.impacts import RowHistory, impact_scene

IMPACTS = ((2.5, 400.0), (3.11, 524.0), (3.5, 800.0), (4.10, 1166.0), (4.6, 1400.0))
PANEL_C = (4.10, 1166.0)  # the impact of panel (c)


@dataclass(frozen=True)
class Result(_Result):
    """Row 3 of the engine's sample and the chain per impact, the (x, rz) sample for panel
    (c)'s impact, and the panels' times (ms)."""

    figures = ("fig2_profiles",)

    engine: dict[tuple[float, float], RowHistory]
    chain: dict[tuple[float, float], RowHistory]
    noy: RowHistory
    time_b_ms: float
    times_c_ms: tuple[float, ...]


def compute() -> Result:
    """The engine (6x40, dofs x, y, rz), the chain (S8, energy) and, for panel (c), the
    engine's (x, rz) sample; all cached, each from rest."""
    engine, chain = {}, {}
    for imp in IMPACTS:
        eng = cache.trajectory(impact_scene("sample_6x40", *imp), "engine")
        ch = cache.trajectory(impact_scene("chain_40", *imp), "chain", variant="energy")
        engine[imp], chain[imp] = RowHistory.of(eng, TRACKED_ROW), RowHistory.of(ch, 0)
    noy = cache.trajectory(impact_scene("sample_6x40_noy", *PANEL_C), "engine")
    return Result(
        engine,
        chain,
        RowHistory.of(noy, TRACKED_ROW),
        paper_value("experiments.fig2b_time").value,
        tuple(paper_value("experiments.fig2c_times").value),
    )
