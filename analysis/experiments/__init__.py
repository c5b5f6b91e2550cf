"""The experiments: one module per paper artefact or study, each ``compute() -> Result``.

:data:`EXPERIMENTS` maps a name to its :class:`Experiment`. The module
``evs.analysis.experiments.<name>`` computes it (no plotting: it runs the models and returns a
:class:`~evs.analysis.experiments.result.Result`), and ``evs.analysis.figures.<name>`` draws the
figures its result names. ``evs reproduce``, ``evs figure``, ``evs experiment`` and the report
(:mod:`evs.analysis.report`) loop over this table: adding an experiment is its two modules and
one line here.

An experiment that takes minutes gives ``minutes``, its measured compute time on this project's
2-core machine; its module then also has ``cached() -> Result | None``, the result if its runs
are all in the cache, and ``evs reproduce`` draws it only from there.
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from types import ModuleType

from evs.analysis.experiments.result import Result


@dataclass(frozen=True)
class Experiment:
    """One row of :data:`EXPERIMENTS`: the module's name, the report's heading for it, and for
    one that takes minutes its compute time (min, 2 cores, one worker)."""

    name: str
    title: str
    minutes: float | None = None

    @property
    def module(self) -> ModuleType:
        """``evs.analysis.experiments.<name>`` (imported on first use)."""
        return importlib.import_module(f"{__name__}.{self.name}")

    @property
    def slow(self) -> bool:
        return self.minutes is not None

    @property
    def figures(self) -> tuple[str, ...]:
        """The figures its result feeds (file names without suffix)."""
        return self.module.Result.figures

    def compute(self) -> Result:
        """Run it (from the cache where its runs are there)."""
        return self.module.compute()

    def cached(self) -> Result | None:
        """Its result if it can be had without minutes of computing: a fast experiment is
        computed, a slow one read from the cache (None if any of it is missing)."""
        return self.module.cached() if self.slow else self.compute()

    @property
    def how(self) -> str:
        """The command that computes it, and how long that takes."""
        return f"`evs experiment {self.name} --out OUT` (~{self.minutes:g} min on 2 cores)"


EXPERIMENTS: dict[str, Experiment] = {
    e.name: e
    for e in (
        Experiment("paper_values", "Paper values"),
        Experiment("crosscheck", "Cross-checks between models"),
        Experiment("fig1", "Fig. 1: impacts on the 6x40 sample"),
        Experiment("fig2", "Fig. 2: the engine against the chain model"),
        Experiment("fig3a", "Fig. 3(a): the chain driven by its soliton"),
        Experiment("fig3_continuum", "Fig. 3(b)-(d) and S5: the continuum's c and W"),
        Experiment("fig3_discrete", "Fig. 3(b)-(d) and S5 from the discrete chain"),
        Experiment("fig3_discrete_cut", "Along A at the paper's parameters"),
        Experiment("fig3_sample", "The free 6-row sample's (A, K) map"),
        Experiment("fig4", "Fig. 4: V^max / V_(S27)(U^max) per impact"),
        Experiment("fig4_scale", "Fig. 4 at scale", 7.3),
        Experiment("figS7", "Fig. S7: sech inputs form no soliton"),
        Experiment("figS8", "Fig. S8: dispersion"),
        Experiment("figS9", "Fig. S9: quasi-static compression"),
        Experiment("e6", "E6: lateral motion of the free 6-row sample, and its cause"),
        Experiment("edge_zone", "The edge zone against time in a tall sample"),
        Experiment("refit_k", "The k that the free strip implies"),
        Experiment("e7_inertia", "E7: a physically possible inertia"),
        Experiment("damping", "Damping"),
        Experiment("pairings", "Which chain did the paper integrate?"),
        Experiment("strip_wave", "The free strip's own solitary waves"),
        Experiment("collisions", "Head-on collisions of vector solitons"),
        Experiment("continuum_check", "A continuum derived from the chain, not copied from the SM"),
    )
}


def get(name: str) -> Experiment:
    """The experiment ``name``.

    Raises:
        ValueError: ``name`` is not in :data:`EXPERIMENTS` (the message lists them).
    """
    if name not in EXPERIMENTS:
        raise ValueError(f"unknown experiment {name!r}: allowed {', '.join(EXPERIMENTS)}")
    return EXPERIMENTS[name]


def with_figures() -> dict[str, tuple[str, ...]]:
    """Experiment name -> the figures it feeds, for those that feed any."""
    return {n: e.figures for n, e in EXPERIMENTS.items() if e.figures}


def figure_selection(name: str) -> list[tuple[Experiment, tuple[str, ...]]]:
    """What ``evs figure NAME`` draws: every figure (``all``), an experiment's figures, or one
    figure by its file name; as (experiment, figures) pairs.

    Raises:
        ValueError: ``name`` is none of these (the message lists the allowed names).
    """
    owners = with_figures()
    if name == "all":
        return [(EXPERIMENTS[n], f) for n, f in owners.items()]
    if name in owners:
        return [(EXPERIMENTS[name], owners[name])]
    for n, figs in owners.items():
        if name in figs:
            return [(EXPERIMENTS[n], (name,))]
    every = [f for figs in owners.values() for f in figs if f not in owners]
    raise ValueError(
        f"unknown figure {name!r}: allowed all, an experiment ({', '.join(owners)}) or one of "
        f"its figures ({', '.join(every)})"
    )
