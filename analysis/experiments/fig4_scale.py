"""Fig. 4 at scale, beyond the paper: the input ratio V^max / V_(S27)(U^max) over 400 impacts
and along long rows, without plotting (the figures are :mod:`evs.analysis.figures.fig4_scale`).

The three studies of :data:`~evs.analysis.experiments.fig4.SCALE` (defined with Fig. 4's
records and ratio in :mod:`evs.analysis.experiments.fig4`): a map of the ratio at squares 1, 20
and 40 over a 20 x 20 grid of impacts (chain), the ratio at every square of an 800-square chain
and of row 3 of a 6 x 150 free-edged sample (lattice RK4) for a few impacts (so that
:func:`~evs.analysis.experiments.fig4.within` reads every square).

- :func:`run_study` runs (or resumes) one through the sweep machinery, into its folder under
  the cache directory or into a folder given (``python benchmarks/fig4_scale.py`` writes
  ``benchmarks/results/fig4/NAME``); :func:`spec_toml` writes its spec file
  (``analysis/sweeps/NAME.toml``).
- :func:`map_summary`, :func:`map_markdown`, :func:`scale_markdown`: what the ratio does over
  the map; the rows' summaries are :func:`~evs.analysis.experiments.fig4.distance_summary`.
- :func:`compute` runs all three (minutes: ``minutes`` of its entry in
  :data:`~evs.analysis.experiments.EXPERIMENTS`, the sum of the committed runs' ``wall_s``),
  :func:`cached` reads them from the cache, :func:`from_studies` makes the :class:`Result` of
  their results tables (:func:`load_studies` reads the committed ones).
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from evs.analysis import results_file, sweep
from evs.analysis.experiments.fig4 import (
    PAPER_IMPACTS,
    SCALE,
    Distance,
    cell,
    distance_markdown,
    distance_summary,
    ratios_of,
    run_cached,
    s27_impact_velocity,
    scale_spec,
    sweep_dir,
)
from evs.analysis.experiments.result import Result as _Result
from evs.mjcf_gen.params import Params


# ---- the studies' specs and runs ----------------------------------------------------------
def run_study(
    name: str, out: str | Path | None = None, *, workers: int | None = None
) -> sweep.Result:
    """Run (or resume) the study ``name`` of :data:`SCALE`: by default into its folder under
    the cache directory (:func:`~evs.analysis.experiments.fig4.sweep_dir`, from
    :func:`~evs.analysis.experiments.fig4.scale_spec`; a damaged row of that file is run
    again), else into ``out`` from the shipped spec ``analysis/sweeps/NAME.toml``, as ``evs
    sweep analysis/sweeps/NAME.toml --out OUT`` runs it. One worker per core unless
    ``workers``."""
    if out is None:
        spec = scale_spec(name)
        return sweep.run_sweep(spec, sweep_dir(spec, name), workers=workers, repair=True)
    return sweep.run_sweep(sweep.SPECS_DIR / f"{name}.toml", out, workers=workers)


def _toml_value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int | float):
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    if isinstance(v, list | tuple):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{json.dumps(k)} = {_toml_value(x)}" for k, x in v.items()) + " }"
    raise TypeError(f"no TOML for {v!r}")


def spec_toml(spec: dict[str, Any], name: str) -> str:
    """A sweep spec as TOML (``tomllib.loads`` of it gives ``spec`` back)."""
    lines = [
        f"# {name}: written by `python benchmarks/fig4_scale.py --write-specs` from",
        "# evs.analysis.experiments.fig4.scale_spec;",
        "# tests/analysis/experiments/test_fig4.py checks that it is current.",
        f"description = {_toml_value(spec['description'])}",
        f"base = {_toml_value(spec['base'])}",
        "runs = [",
        *(f"  {_toml_value(r)}," for r in spec["runs"]),
        "]",
        "",
        "[model]",
        *(f"{k} = {_toml_value(v)}" for k, v in spec["model"].items()),
        "",
        "[set]",
        *(f"{json.dumps(k)} = {_toml_value(v)}" for k, v in spec["set"].items()),
    ]
    for m in spec["metrics"]:
        lines += ["", "[[metrics]]", *(f"{k} = {_toml_value(v)}" for k, v in m.items())]
    return "\n".join(lines) + "\n"


# ---- the summaries ------------------------------------------------------------------------
@dataclass(frozen=True)
class MapSummary:
    """The ratio map: grids (v x u) of the ratio at each square, and where it crosses 1."""

    u: np.ndarray  # mm
    v: np.ndarray  # mm/s
    squares: tuple[int, ...]
    ratio: dict[int, np.ndarray]  # square -> (len(v), len(u))
    crossing: dict[int, np.ndarray]  # square -> v_max (mm/s) where the ratio is 1, per u

    def change(self, square: int) -> np.ndarray:
        """ratio at ``square`` / ratio at square 1 - 1, per impact."""
        return self.ratio[square] / self.ratio[self.squares[0]] - 1.0

    def crossing_law(self, square: int) -> tuple[float, float]:
        """``(C, p)`` of the least-squares fit v = C u^p (mm/s, mm) of the crossing line."""
        v = self.crossing[square]
        ok = np.isfinite(v)
        p, logC = np.polyfit(np.log(self.u[ok]), np.log(v[ok]), 1)
        return float(np.exp(logC)), float(p)

    def closer(self, square: int) -> float:
        """The fraction of impacts whose ratio is closer to 1 at ``square`` than at square 1."""
        r0, r = self.ratio[self.squares[0]], self.ratio[square]
        return float(np.mean(np.abs(np.log(r)) < np.abs(np.log(r0))))


def _crossing(v: np.ndarray, r: np.ndarray) -> float:
    """v where r (increasing with v) crosses 1, interpolating log r against log v."""
    lr = np.log(r)
    k = np.flatnonzero((lr[:-1] < 0) & (lr[1:] >= 0))
    if len(k) == 0:
        return math.nan
    i = int(k[0])
    f = -lr[i] / (lr[i + 1] - lr[i])
    return float(np.exp(np.log(v[i]) + f * (np.log(v[i + 1]) - np.log(v[i]))))


def map_summary(table: dict[str, np.ndarray], squares: Sequence[int] = (1, 20, 40)) -> MapSummary:
    """The ratio map of the ``fig4_ratio_map`` study's results table."""
    ratios = ratios_of(table, squares)
    u = np.unique(table["drive.u_max_mm"])
    v = np.unique(table["drive.v_max_mm_s"])
    grids = {s: np.full((len(v), len(u)), np.nan) for s in squares}
    for (uu, vv), r in ratios.items():
        i, j = int(np.searchsorted(v, vv)), int(np.searchsorted(u, uu))
        for n, s in enumerate(squares):
            grids[s][i, j] = r[n]
    cross = {s: np.array([_crossing(v, g[:, j]) for j in range(len(u))]) for s, g in grids.items()}
    return MapSummary(u, v, tuple(squares), grids, cross)


def load_studies(out: str | Path) -> dict[str, dict[str, np.ndarray]]:
    """The results tables of the studies of :data:`SCALE` under ``out`` (``out/NAME``)."""
    return {n: results_file.read_results(Path(out) / n / "results.csv") for n in SCALE}


def map_markdown(m: MapSummary, u_marks: Sequence[float] = (2.0, 3.1, 4.0, 5.0)) -> str:
    """Per square of the map: the ratio's range, the share of impacts within 10% of 1, how much
    the ratio has changed since square 1, and v_max where the ratio is 1 at a few u_max."""
    cols = [int(np.argmin(np.abs(m.u - u))) for u in u_marks]
    head = ["square", "ratio: min, median, max", "within 10% of 1"]
    head += ["ratio / ratio at square 1: min, median, max"]
    head += [f"ratio 1 at u_max = {m.u[c]:.2f} mm: v_max (mm/s)" for c in cols]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for s in m.squares:
        r, q = m.ratio[s], m.change(s) + 1.0
        cells = [str(s), f"{np.nanmin(r):.3f}, {np.nanmedian(r):.3f}, {np.nanmax(r):.3f}"]
        cells.append(f"{np.mean(np.abs(r - 1) <= 0.1):.1%}")
        cells.append(f"{np.nanmin(q):.3f}, {np.nanmedian(q):.4f}, {np.nanmax(q):.3f}")
        cells += [cell(m.crossing[s][c], ".1f") for c in cols]
        lines.append("| " + " | ".join(cells) + " |")
    C, p = m.crossing_law(m.squares[0])
    lines += [
        "",
        f"Ratio 1 at square 1 (the drive itself on (S27)): v_max = {C:.1f} mm/s x "
        f"(u_max / mm)^{p:.2f} (least squares over the {len(m.u)} u_max of the grid).",
    ]
    return "\n".join(lines) + "\n"


def scale_markdown(studies: dict[str, dict[str, np.ndarray]]) -> str:
    """docs/results.md's "Fig. 4 at scale" tables, from the three studies' results tables."""
    return from_studies(studies).markdown()


# ---- the experiment ----------------------------------------------------------------------
@dataclass(frozen=True)
class Result(_Result):
    """The three studies, summarised.

    Attributes:
        map: the ratio map (``fig4_ratio_map``, :func:`map_summary`).
        chain: the ratio along the 800-square chain, per impact (``fig4_ratio_chain``).
        sample: the ratio along row 3 of the 6 x 150 sample, per impact (``fig4_ratio_sample``).
        impacts: the map's number of impacts.
        line_u, line_v: the line v_max = V_(S27)(u_max) (mm, mm/s) over the map's u_max, on
            which the drive itself lies on (S27)
            (:func:`~evs.analysis.experiments.fig4.s27_impact_velocity`).
        paper_impacts: the paper's two impacts (u_max mm, v_max mm/s).
        wall_s: study -> the sum of its runs' wall times (s, one worker).
    """

    figures = ("fig4_ratio_map", "fig4_ratio_distance")

    map: MapSummary
    chain: tuple[Distance, ...]
    sample: tuple[Distance, ...]
    impacts: int
    line_u: np.ndarray
    line_v: np.ndarray
    paper_impacts: tuple[tuple[float, float], ...]
    wall_s: dict[str, float]

    def markdown(self) -> str:
        """The "Fig. 4 at scale" tables of docs/results.md: the map, the chain, the sample."""
        chain, sample = list(self.chain), list(self.sample)
        return "\n".join(
            [
                f"Map, chain model (energy), {self.impacts} impacts (`fig4_ratio_map`):",
                "",
                map_markdown(self.map),
                f"Along an {chain[0].squares[-1]}-square chain (`fig4_ratio_chain`):",
                "",
                distance_markdown(chain, (1, 20, 40, 100, 150, 400, 800)),
                f"Along row 3 of a free-edged 6-row sample, squares 1-{sample[0].squares[-1]} "
                "(`fig4_ratio_sample`, lattice RK4):",
                "",
                distance_markdown(sample, (1, 20, 40, 100, 150)),
            ]
        )

    def section(self) -> str:
        """The tables, and where the studies come from."""
        return "\n".join(
            [
                "The ratio V^max / V_(S27)(U^max) of Fig. 4 beyond the paper's 20 squares and 14 "
                'impacts (docs/results.md, "Fig. 4 at scale"), from the three studies under the '
                "cache directory; `python benchmarks/fig4_scale.py` writes the committed copy, "
                "`benchmarks/results/fig4/`.",
                "",
                self.markdown(),
            ]
        )


def from_studies(studies: dict[str, dict[str, np.ndarray]], params: Params | None = None) -> Result:
    """The :class:`Result` of the three studies' results tables (study -> table)."""
    m = map_summary(studies["fig4_ratio_map"], SCALE["fig4_ratio_map"].squares)
    chain = distance_summary(studies["fig4_ratio_chain"], SCALE["fig4_ratio_chain"].squares)
    sample = distance_summary(studies["fig4_ratio_sample"], SCALE["fig4_ratio_sample"].squares)
    uu = np.linspace(m.u[0], m.u[-1], 200)
    return Result(
        map=m,
        chain=tuple(chain),
        sample=tuple(sample),
        impacts=len(studies["fig4_ratio_map"]["index"]),
        line_u=uu,
        line_v=s27_impact_velocity(uu, params),
        paper_impacts=PAPER_IMPACTS,
        wall_s={n: float(t["wall_s"].sum()) for n, t in studies.items()},
    )


def compute(*, workers: int | None = None) -> Result:
    """Run (or resume) the three studies in their folders under the cache directory (those of
    :func:`run_study`; about 7 min with one worker) and summarise them.

    Raises:
        RuntimeError: a run failed (the study's results.csv names it).
    """
    return from_studies({n: run_cached(scale_spec(n), n, workers=workers) for n in SCALE})


def cached() -> Result | None:
    """The :class:`Result` if the three studies are complete under the cache directory (every
    run there, and ok), else None; runs nothing."""
    studies = {}
    for name in SCALE:
        spec = scale_spec(name)
        path = sweep_dir(spec, name) / "results.csv"
        if not path.exists():
            return None
        try:
            table = results_file.read_results(path)
        except results_file.ResultsError:
            return None  # a damaged row: compute() runs it again
        if len(table.get("index", ())) != len(spec["runs"]) or (table["status"] != "ok").any():
            return None
        studies[name] = table
    return from_studies(studies)
