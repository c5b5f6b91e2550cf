"""Model-against-model cross-checks, as a table of data read by one loop.

Each row of :data:`CHECKS` runs two independent models on the same scene and measures their
difference (``max |u_a - u_b| / max |u_b|`` for trajectories) against the bound the test suite
holds; the tests read their bounds from this table (:func:`tolerance`). ``evs crosscheck``
(or ``evs experiment crosscheck``) prints the table; docs/checks.md carries it. A new check is
one more row.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache, partial

import numpy as np

from evs.analysis.experiments.result import Result as _Result
from evs.analysis.metrics import relative
from evs.analysis.procedures import discrete_soliton
from evs.mjcf_gen.params import normalized_preset
from evs.models import dispersion
from evs.models.progress import bar as progress_bar
from evs.models.runs import load_scene, simulate
from evs.models.trajectory import Trajectory

# the scene's record period over 32 (10.4 us at 3 kHz): RK4 error ~ (h omega_max)^4, ~1e-9 of
# the pulse
ENGINE_TIMESTEP = "T_rec/32"
TIGHT = {"rtol": 1e-11, "atol": 1e-15}  # the lattice ODE reference (DOP853)
TIGHT_CHAIN = {"rtol": 1e-11, "atol": 1e-13}  # the chain reference (DOP853, normalised units)


@cache
def _run(name: str, duration_ms: float | None, model: str, **settings) -> Trajectory:
    over = {} if duration_ms is None else {"run.duration_ms": duration_ms}
    return simulate(load_scene(name, over), model=model, **settings)


def _engine_vs_lattice() -> float:
    eng = _run("sample_6x40", 10.0, "engine", timestep=ENGINE_TIMESTEP)
    return relative(eng.u, _run("sample_6x40", 10.0, "lattice", **TIGHT).u)


def _engine_vs_chain(variant: str) -> float:
    eng = _run("chain_40", None, "engine", timestep=ENGINE_TIMESTEP)
    return relative(eng.u, _run("chain_40", None, "chain", variant=variant, **TIGHT_CHAIN).u)


def _lattice_vs_chain() -> float:
    lat = _run("chain_40", 10.0, "lattice", **TIGHT)
    return relative(lat.u, _run("chain_40", 10.0, "chain", variant="energy", **TIGHT_CHAIN).u)


def _continuum_vs_chain() -> float:
    res = discrete_soliton.run(0.05, normalized_preset("prl2017"), "energy")
    return abs(res.c / res.continuum.c - 1)


def _bands_vs_hessian() -> float:
    norm = normalized_preset("prl2017")
    mu = np.linspace(0, math.pi, 25)
    hb = dispersion.hessian_bands(mu, norm)
    ana = dispersion.bands(mu, norm, "energy")
    folded = np.sort(np.hstack([ana, dispersion.bands(math.pi - mu, norm, "energy")]), axis=1)
    return float(np.abs(hb - folded).max())


@dataclass(frozen=True)
class CrossCheck:
    """One row: two models, what is compared, how it is measured, the bound the test suite
    holds (None: reported, not a pass/fail bound) and the test (or command) that holds it."""

    pair: str
    quantity: str
    measure: Callable[[], float]
    tolerance: float | None
    command: str


CHECKS: tuple[CrossCheck, ...] = (
    CrossCheck(
        "engine RK4 (dt 10.4 us) vs lattice ODE (DOP853, rtol 1e-11)",
        "6x40 sample, u over 10 ms",
        _engine_vs_lattice,
        4e-8,  # measured 1.9e-9: RK4's dt^4 error (tests/models/test_engine.py says why 20x)
        "pytest tests/models/test_engine.py::test_engine_matches_lattice_ode_full_sample",
    ),
    CrossCheck(
        "engine RK4 (mirrored chain) vs chain model, energy",
        "u over 20 ms",
        partial(_engine_vs_chain, "energy"),
        4e-8,  # measured 1.9e-9, as above
        "pytest tests/models/test_engine.py::test_engine_chain_matches_energy_chain",
    ),
    CrossCheck(
        "lattice ODE (mirrored chain) vs chain model, energy",
        "u over 10 ms",
        _lattice_vs_chain,
        5e-12,  # measured 2.0e-13: two DOP853 runs at rtol 1e-11 on the same equations
        "pytest tests/models/test_lattice_ode.py::test_lattice_on_chain_scene_is_the_energy_chain",
    ),
    CrossCheck(
        "engine RK4 (mirrored chain) vs chain model, printed",
        "u over 20 ms",
        partial(_engine_vs_chain, "printed"),
        None,
        "evs run models/scenes/chain_40.toml --model chain --variant printed ...",
    ),
    CrossCheck(
        "continuum (f = 1) vs chain model, energy",
        "soliton speed c, A = 0.05",
        _continuum_vs_chain,
        1e-2,  # measured 2.3e-3: the continuum's truncation, O(A^2) and O(1/W^2), ~2.5e-3
        "pytest tests/models/test_continuum.py::test_energy_speed_matches_energy_chain",
    ),
    CrossCheck(
        "bands (S33), energy vs Hessian of the chain energy",
        "omega, sqrt(k/m)",
        _bands_vs_hessian,
        1e-11,  # measured 4.6e-13: the Hessian's finite differences (h^4 and rounding)
        "pytest tests/models/test_dispersion.py::test_hessian_bands_equal_energy_bands",
    ),
)


@dataclass(frozen=True)
class Check:
    """A measured row of :data:`CHECKS`."""

    pair: str
    quantity: str
    difference: float
    tolerance: float | None
    command: str


def tolerance(command: str) -> float:
    """The bound of the check that ``command`` (a test's node id, or a unique part of it)
    holds: the tests read their bounds from :data:`CHECKS`, so the table and the suite agree."""
    found = [c.tolerance for c in CHECKS if command in c.command and c.tolerance is not None]
    if len(found) != 1:
        raise KeyError(f"{command!r} names {len(found)} checks with a bound, expected 1")
    return found[0]


def crosschecks(progress: bool | None = False) -> list[Check]:
    """Run every cross-check of :data:`CHECKS` (about 10 s on 2 cores); ``progress``: a bar
    per row (None: when stderr is a terminal)."""
    bar = progress_bar(len(CHECKS), "cross-checks", "check", progress, leave=False)
    try:
        out = []
        for c in CHECKS:
            out.append(Check(c.pair, c.quantity, c.measure(), c.tolerance, c.command))
            bar.update(1)
        return out
    finally:
        bar.close()
        _run.cache_clear()


def markdown(checks: list[Check] | tuple[Check, ...]) -> str:
    """The cross-checks as a Markdown table."""
    lines = [
        "| model pair | quantity | difference | tolerance | command |",
        "|---|---|---|---|---|",
    ]
    for c in checks:
        tol = "reported" if c.tolerance is None else f"{c.tolerance:.0e}"
        lines.append(f"| {c.pair} | {c.quantity} | {c.difference:.1e} | {tol} | `{c.command}` |")
    return "\n".join(lines) + "\n"


@dataclass(frozen=True)
class Result(_Result):
    """Every row of :data:`CHECKS`, measured."""

    checks: tuple[Check, ...]

    def markdown(self) -> str:
        return markdown(self.checks)


def compute(progress: bool | None = False) -> Result:
    """Run every cross-check (:func:`crosschecks`)."""
    return Result(tuple(crosschecks(progress)))
