"""Fig. 1(b)-(e): the engine's full 6x40 sample under the paper's two impacts, row 3's u_j(t)
and its profiles at the paper's times."""

from __future__ import annotations

from dataclasses import dataclass

from evs.analysis import cache
from evs.analysis.experiments.result import Result as _Result
from evs.analysis.paper import TRACKED_ROW, paper_value
from evs.analysis.procedures.impacts import RowHistory, impact_scene

SCENE = "sample_6x40"


@dataclass(frozen=True)
class Result(_Result):
    """Row 3's u_j(t) per impact ``(u_max mm, v_max mm/s)``, and the profile times (ms)."""

    figures = ("fig1_impacts",)

    runs: dict[tuple[float, float], RowHistory]
    times_ms: tuple[float, ...]


def compute() -> Result:
    """The engine runs (cached) of the paper's Fig. 1 impacts, each from rest."""
    impacts = [tuple(x) for x in paper_value("experiments.fig1_impacts").value]
    runs = {
        imp: RowHistory.of(cache.trajectory(impact_scene(SCENE, *imp), "engine"), TRACKED_ROW)
        for imp in impacts
    }
    return Result(runs, tuple(paper_value("experiments.fig1_times").value))
