"""Fig. 4 / S6: the incoming pulse's (U^max, V^max) against the (S27) curve, and the input
ratio V^max / V_(S27)(U^max) per impact, without plotting (the figure is
:mod:`evs.analysis.figures.fig4`).

- The impacts (:data:`FIG4_IMPACTS`: a 4 x 3 grid of ours and the paper's two printed impacts),
  the models (:data:`FIG4_MODELS`) and how long each impact's record must be
  (:func:`record_for`: sample columns and duration derived from t0, tau, the pulse speeds and
  the last tracked square, so that the drive and the pulse's passage past every tracked square
  are recorded before any reflection can arrive).
- The sweeps behind the figure (:func:`fig4_spec`, :func:`fig4_markers`, kept under the cache
  directory by :func:`run_cached`) and a check that each record covers its pulse
  (:func:`coverage`: U^max / u_max at every tracked square).
- The input ratio V^max / V_(S27)(U^max): the marker's V over the (S27) curve's V at the same
  U (:func:`s27_velocity`, :func:`input_ratio`, :func:`ratio_rows`, :func:`ratio_markdown`).
- The studies at scale (:data:`SCALE`, :func:`scale_spec`): what they run is defined here, as
  the ratio along a row (:func:`distance_summary`, :func:`distance_markdown`), because this
  experiment's report shows the 6 x 150 sample's; the experiment that runs all three, and
  the 400-impact map's summary, is :mod:`evs.analysis.experiments.fig4_scale`.
- :func:`compute`: the :class:`Result` of the figure's two sweeps (chain model and engine)
  and of the 6 x 150 sample.

The (S27) curve the ratio refers to is the ``energy`` variant's (docs/physics.md, E3): the
conservative chain that the chain model, the lattice and the engine realise.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from evs.analysis import cache, sweep
from evs.analysis.experiments.result import Result as _Result
from evs.analysis.paper import TRACKED_ROW, paper_value
from evs.analysis.procedures.impacts import FINE_HZ  # velocities are differentiated from u
from evs.mjcf_gen.digest import digest
from evs.mjcf_gen.params import Normalized, Params, preset
from evs.models import continuum, dispersion
from evs.models.drives import START_FROM_REST_TAUS
from evs.models.runs import load_scene

VARIANT = "energy"  # the (S27) curve the ratio refers to

# ---- impacts, models and records -----------------------------------------------------------
# Ours: a grid over the range of the paper's impacts (its Fig. 4 prints none of its values).
GRID_IMPACTS = tuple((u, v) for u in (2.0, 3.0, 4.0, 5.0) for v in (500.0, 900.0, 1300.0))
# The paper's two printed impacts (Fig. 1(b)-(e)), (u_max mm, v_max mm/s).
PAPER_IMPACTS = tuple(
    (float(u), float(v)) for u, v in paper_value("experiments.fig1_impacts").value
)
FIG4_IMPACTS = GRID_IMPACTS + PAPER_IMPACTS

# the scene, the tracked row and the settings of each model Fig. 4 compares
FIG4_MODELS = {
    "chain": ("chain_40", 0, {"model": "chain", "variant": "energy"}),
    "engine": ("sample_6x40", TRACKED_ROW, {"model": "engine"}),
}

PLATEAU_TAUS = 4.0  # the drive is at 1 - (1 - tanh 4)/2 = 99.97% of u_max at t0 + 4 tau
MARGIN_T = 10.0  # T: kept free after the pulse's plateau has passed the last tracked square
SLOW_FACTOR = 0.95  # the plateau is taken to move at 0.95 x the slowest soliton's speed
# A free-edged sample's pulse is slower than the chain's (its squares move in y too): the
# fitted c of row 3 is 0.594 for Fig. 1's pulse on 6 x 40 and 0.628-0.631 over 150 squares for
# the impacts of SCALE
# (tests/analysis/experiments/test_fig4.py::test_sample_pulses_are_faster_than_the_bound).
# No band structure of the free sample is computed here, so its bound is that measurement, less
# 7.5%.
FREE_SAMPLE_SLOW = 0.55


@functools.cache
def pulse_speeds(norm: Normalized, params: Params, lateral: str = "chain") -> tuple[float, float]:
    """``(c_slow, c_fast)`` in a sqrt(k/m): a lower bound on the speed at which a pulse's
    plateau moves (:data:`SLOW_FACTOR` x the slowest soliton of the variant, at the contact
    amplitude; :data:`FREE_SAMPLE_SLOW` for a sample with free lateral edges) and an upper
    bound on any signal's speed (the chain's lower band's largest group velocity, (S34))."""
    A = np.linspace(1e-3, continuum.amplitude_limit(norm.theta0), 60, endpoint=False)
    c_min = min(continuum.soliton(float(a), norm, VARIANT).c for a in A)
    c_fast = dispersion.summary(norm, params, VARIANT).cg_max
    c_slow = FREE_SAMPLE_SLOW if lateral == "free" else SLOW_FACTOR * c_min
    return c_slow, float(c_fast)


@dataclass(frozen=True)
class Record:
    """How long one impact's record is: the sample's columns and the duration.

    Attributes:
        columns: squares in the row.
        duration_ms: the record's length.
        tau: the drive's tau = u_max/(2 v_max), in T (units of sqrt(m/k)).
        passed: T at which the pulse's plateau has passed the last tracked square.
    """

    columns: int
    duration_ms: float
    tau: float
    passed: float


def record_for(
    u_mm: float,
    v_mm_s: float,
    last_square: int,
    *,
    lateral: str = "chain",
    params: Params | None = None,
    min_columns: int = 0,
) -> Record:
    """The record that covers an impact's drive and its pulse's passage past squares
    1..``last_square``, before any reflection (normalised time T, squares):

    - the drive (tanh, t0 = 3 tau) has reached 99.97% of u_max at t0 + 4 tau;
    - the pulse's plateau has passed square j by ``passed = 7 tau + (j - 1)/c_slow + 10``;
    - a pulse of width W (sech^2 of theta; W = c tau for a slow drive, and at most the (S27)
      soliton's width at the same U^max for a fast one) leaves square 1 at t0; the reflection's
      leading tail (2 W ahead of its centre, at c_fast at most) is back at square j at
      ``3 tau + (2 N - 1 - j - 4 W)/c_fast``, which must come after ``passed``: the columns
      ``N`` (at least ``min_columns``). This is also what the ``maxima`` metric's cut-off
      requires (:func:`evs.analysis.profiles.maxima`).

    The record ends at ``passed``. ``lateral``: the scene's ``physics.lateral`` (``free``: the
    slower pulse of a free-edged sample)."""
    p = params or preset()
    norm = p.normalized()
    c_slow, c_fast = pulse_speeds(norm, p, lateral)
    tau = u_mm / (2.0 * v_mm_s) / p.time_scale  # mm / (mm/s) = s
    t0 = START_FROM_REST_TAUS * tau
    j = last_square
    passed = t0 + PLATEAU_TAUS * tau + (j - 1) / c_slow + MARGIN_T
    W = max(c_fast * tau, s27_width(u_mm * 1e-3 / p.a, norm))
    columns = math.ceil((c_fast * (passed - t0) + j + 1 + 4 * W) / 2)
    duration_ms = math.ceil(passed * p.time_scale * 1e4) / 10  # ms, up to 0.1 ms
    return Record(max(columns, min_columns, j), duration_ms, tau, passed)


def impact_runs(
    base: str, impacts: Iterable[tuple[float, float]], last_square: int, *, min_columns: int = 0
) -> list[dict[str, Any]]:
    """A sweep's explicit runs on scene ``base``: each impact with its own columns and
    duration (:func:`record_for`)."""
    lateral = load_scene(base).physics.lateral
    runs = []
    for u, v in impacts:
        rec = record_for(u, v, last_square, lateral=lateral, min_columns=min_columns)
        runs.append(
            {
                "drive.u_max_mm": float(u),
                "drive.v_max_mm_s": float(v),
                "lattice.columns": rec.columns,
                "run.duration_ms": rec.duration_ms,
            }
        )
    return runs


def fig4_squares() -> list[int]:
    """The paper's squares, 1, 2, 5, 10, 15, 20 (1-based)."""
    return [int(s) for s in paper_value("experiments.fig4_squares").value]


def fig4_spec(model: str, impacts=FIG4_IMPACTS) -> dict:
    """The sweep behind Fig. 4 for one model: one run per impact (starting from rest,
    t0 = 3 tau), recorded finely, U^max and V^max at the paper's squares. Each run's sample has
    the scene's columns (40) or more, and a duration, from :func:`record_for`."""
    base, row, settings = FIG4_MODELS[model]
    squares = fig4_squares()
    columns = load_scene(base).columns
    return {
        "base": base,
        "model": settings,
        "set": {"run.record_rate_hz": FINE_HZ, "drive.t0_ms": "auto"},
        "runs": impact_runs(base, impacts, max(squares), min_columns=columns),
        "metrics": [{"name": "maxima", "squares": squares, "row": row}],
    }


def sweep_dir(spec: dict, name: str) -> Path:
    """A sweep's folder under the cache directory, named by the spec and the model's code
    fingerprint, as a trajectory is (:mod:`evs.analysis.cache`: the model's new code, a new
    sweep)."""
    code = cache.code_fingerprint(spec["model"]["model"])
    return cache.cache_dir() / "sweeps" / f"{name}-{digest([spec, code], length=12)}"


def run_cached(spec: dict, name: str, *, workers: int | None = None) -> dict[str, np.ndarray]:
    """Run (or load) a sweep under the cache directory; its results table. The cache's own
    file: a damaged row is dropped (one line on stderr) and run again."""
    res = sweep.run_sweep(spec, sweep_dir(spec, name), workers=workers, repair=True)
    if res.failed:
        raise RuntimeError(f"{name} sweep: {res.failed} runs failed (see {res.out}/results.csv)")
    return res.table


def markers_of(table: dict[str, np.ndarray], squares: Sequence[int]) -> dict:
    """impact -> (U^max, V^max at ``squares``) from a results table (rows in run order)."""
    impacts = zip(table["drive.u_max_mm"], table["drive.v_max_mm_s"], strict=True)
    return {
        (float(u), float(v)): tuple(
            np.array([table[f"{q}_max_{sq}"][n] for sq in squares]) for q in "UV"
        )
        for n, (u, v) in enumerate(impacts)
    }


def fig4_markers(model: str, impacts=FIG4_IMPACTS, *, workers: int | None = None) -> dict:
    """(U^max, V^max) at squares 1, 2, 5, 10, 15, 20 for each impact: dict impact -> (U, V).
    Run as a sweep (all cores unless ``workers``), kept under the cache directory."""
    spec = fig4_spec(model, impacts)
    return markers_of(run_cached(spec, f"fig4-{model}", workers=workers), fig4_squares())


def coverage(markers: dict, params: Params | None = None) -> dict:
    """impact -> U^max / (u_max / a) at each tracked square: 1 where the record holds the
    pulse's whole plateau (the chain and the sample come to rest at u_max behind it)."""
    a = (params or preset()).a
    return {(u, v): U / (u * 1e-3 / a) for (u, v), (U, _) in markers.items()}


# ---- the input ratio -------------------------------------------------------------------------
@functools.cache
def _curve(norm: Normalized, variant: str) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    A_lim = continuum.amplitude_limit(norm.theta0)
    A, U, V = continuum.s27_curve(norm, variant, np.linspace(1e-4, A_lim, 1500, endpoint=False))
    W = np.array([continuum.soliton(float(a), norm, variant).W for a in A])
    return U, V, W


def s27_velocity(U, norm: Normalized | None = None, variant: str = VARIANT) -> np.ndarray:
    """V^max of the (S27) curve at U^max = ``U`` (log-log interpolation of the curve, which
    goes as V ~ U^2 at small amplitude); NaN outside the curve's range."""
    Uc, Vc, _ = _curve(norm or preset().normalized(), variant)
    lu = np.log(np.asarray(U, float))
    out = np.exp(np.interp(lu, np.log(Uc), np.log(Vc)))
    return np.where((lu >= np.log(Uc[0])) & (lu <= np.log(Uc[-1])), out, np.nan)


def s27_width(U, norm: Normalized | None = None, variant: str = VARIANT) -> float:
    """The width W (squares) of the (S27) soliton whose U^max is ``U``."""
    Uc, _, Wc = _curve(norm or preset().normalized(), variant)
    return float(np.interp(np.log(U), np.log(Uc), Wc))


def input_ratio(U, V, norm: Normalized | None = None, variant: str = VARIANT) -> np.ndarray:
    """V^max / V_(S27)(U^max): 1 on the curve, above 1 for a pulse steeper than the soliton
    that has its displacement."""
    return np.asarray(V, float) / s27_velocity(U, norm, variant)


@dataclass(frozen=True)
class RatioRow:
    """One impact of Fig. 4: its record and the ratio at the paper's squares, per model."""

    impact: tuple[float, float]
    paper: bool
    record: dict[str, tuple[int, float]]  # model -> (columns, duration_ms) of its run
    ratio: dict[str, np.ndarray]  # model -> ratio at fig4_squares()
    covered: dict[str, float]  # model -> smallest U^max / u_max over the squares


def fig4_records(model: str, impacts=FIG4_IMPACTS) -> dict:
    """impact -> (columns, duration_ms) of its run in :func:`fig4_spec`."""
    return {
        (r["drive.u_max_mm"], r["drive.v_max_mm_s"]): (r["lattice.columns"], r["run.duration_ms"])
        for r in fig4_spec(model, impacts)["runs"]
    }


def ratio_rows(markers: dict[str, dict]) -> list[RatioRow]:
    """The table behind Fig. 4: ``markers`` is model -> :func:`fig4_markers`."""
    models = list(markers)
    cov = {m: coverage(markers[m]) for m in models}
    impacts = list(markers[models[0]])
    records = {m: fig4_records(m, impacts) for m in models}
    return [
        RatioRow(
            impact=imp,
            paper=imp in PAPER_IMPACTS,
            record={m: records[m][imp] for m in models},
            ratio={m: input_ratio(*markers[m][imp]) for m in models},
            covered={m: float(cov[m][imp].min()) for m in models},
        )
        for imp in impacts
    ]


def ratio_markdown(rows: list[RatioRow]) -> str:
    """The per-impact table: record, ratio at squares 1, 10, 20 for each model, coverage."""
    models = list(rows[0].ratio)
    squares = fig4_squares()
    at = [squares.index(s) for s in (1, 10, 20)]
    head = ["impact (u_max mm, v_max mm/s)"]
    head += [f"{m}: columns, ms" for m in models]
    head += [f"{m}: ratio at 1, 10, 20" for m in models] + ["smallest U^max / u_max"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        name = f"({r.impact[0]:.3g}, {r.impact[1]:.4g})" + (", paper" if r.paper else "")
        cells = [name, *(f"{r.record[m][0]}, {r.record[m][1]:g}" for m in models)]
        cells += [", ".join(f"{r.ratio[m][k]:.3f}" for k in at) for m in models]
        cells.append(f"{min(r.covered.values()):.4f}")
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


# ---- at scale: the ratio map, the long chain and the long sample ---------------------------
CHAIN_SETTINGS = {"model": "chain", "variant": "energy", "rtol": 1e-6, "atol": 1e-8}
LONG_HZ = 10000.0  # the long runs' record rate: V^max up to 0.9% low against 30 kHz (measured)
ON_CURVE = (4.0, 440.0)  # ratio 1.00 at square 1: v_max = V_(S27)(4 mm) = 438 mm/s


def every_square(last: int) -> tuple[int, ...]:
    """Every square 1..``last`` of a long row: :func:`within` needs them all (a square left out
    can hide where the ratio leaves the band)."""
    return tuple(range(1, last + 1))


@dataclass(frozen=True)
class ScaleStudy:
    """One at-scale study: its scene, model settings, record rate, row, squares, impacts."""

    name: str
    description: str
    base: str
    settings: dict[str, Any]
    rate_hz: float
    row: int
    squares: tuple[int, ...]
    impacts: tuple[tuple[float, float], ...]


MAP_U_MM = tuple(float(x) for x in np.round(np.linspace(2.0, 5.0, 20), 6))
MAP_V_MM_S = tuple(float(x) for x in np.round(sweep.spaced(100.0, 1600.0, 20, "log"), 3))

# A description is part of the spec, so of its cache folder's name (sweep_dir) and of the spec
# in the committed benchmarks/results/fig4/NAME/sweep.json. The map's still names
# evs.analysis.fig4.record_for (now in this module): rewording it means running its 400 impacts
# again (368 s) for nothing else; the chain's and the sample's were reworded when they came to
# track every square, which changed their specs anyway.
SCALE = {
    s.name: s
    for s in (
        ScaleStudy(
            "fig4_ratio_map",
            "Fig. 4 at scale: U^max, V^max at squares 1, 20, 40 for 20 x 20 impacts (chain, "
            "energy); each run's columns and duration from evs.analysis.fig4.record_for",
            "chain_40",
            CHAIN_SETTINGS,
            FINE_HZ,
            0,
            (1, 20, 40),
            tuple((u, v) for u in MAP_U_MM for v in MAP_V_MM_S),
        ),
        ScaleStudy(
            "fig4_ratio_chain",
            "Fig. 4 at scale: U^max, V^max at every square of an 800-square chain (energy) for "
            "five impacts; each run's columns and duration from "
            "evs.analysis.experiments.fig4.record_for",
            "chain_40",
            CHAIN_SETTINGS,
            LONG_HZ,
            0,
            every_square(800),
            (*PAPER_IMPACTS, ON_CURVE, (2.0, 1300.0), (5.0, 500.0)),
        ),
        ScaleStudy(
            "fig4_ratio_sample",
            "Fig. 4 at scale: U^max, V^max at every square 1-150 of row 3 of a free-edged 6-row "
            "sample (lattice RK4, dt = record period / 8) for three impacts; each run's columns "
            "and duration from evs.analysis.experiments.fig4.record_for",
            "sample_6x40",
            {"model": "lattice", "method": "RK4", "timestep": 1.0 / (8 * LONG_HZ)},
            LONG_HZ,
            TRACKED_ROW,
            every_square(150),
            (*PAPER_IMPACTS, ON_CURVE),
        ),
    )
}


def scale_spec(name: str) -> dict[str, Any]:
    """The sweep spec of one study of :data:`SCALE` (what ``analysis/sweeps/NAME.toml``
    holds)."""
    s = SCALE[name]
    return {
        "description": s.description,
        "base": s.base,
        "model": dict(s.settings),
        # the base scene is checked against the metric too: as long as the last square
        "set": {
            "run.record_rate_hz": s.rate_hz,
            "drive.t0_ms": "auto",
            "lattice.columns": max(s.squares),
        },
        "runs": impact_runs(s.base, s.impacts, max(s.squares)),
        "metrics": [{"name": "maxima", "squares": list(s.squares), "row": s.row}],
    }


def ratios_of(table: dict[str, np.ndarray], squares: Sequence[int]) -> dict:
    """impact -> the ratio at ``squares`` from a study's results table."""
    return {imp: input_ratio(U, V) for imp, (U, V) in markers_of(table, squares).items()}


def within(ratio: np.ndarray, squares: Sequence[int], tol: float = 0.1) -> int | None:
    """The first square from which the ratio stays within ``tol`` of 1 up to the row's last
    square (None: it is not within by the last square). ``squares`` must be every square
    1..N (:func:`every_square`): read off a selection of squares, a square left out where the
    ratio is outside the band would go unseen.

    Raises:
        ValueError: ``squares`` not 1..N, or not as many as the ratios.
    """
    r = np.asarray(ratio, float)
    sq = [int(s) for s in squares]
    if sq != list(range(1, len(sq) + 1)):
        gap = next((i + 1 for i, s in enumerate(sq) if s != i + 1), None)
        raise ValueError(
            f"within: squares must be every square 1..N, got a gap or disorder at square {gap} "
            f"of {sq[:3]}...{sq[-1:]}"
        )
    if r.shape != (len(sq),):
        raise ValueError(f"within: {r.shape} ratios for {len(sq)} squares; allowed one per square")
    ok = np.abs(r - 1.0) <= tol
    if not ok[-1]:
        return None
    bad = np.flatnonzero(~ok)
    return int(sq[0] if len(bad) == 0 else sq[bad[-1] + 1])


@dataclass(frozen=True)
class Distance:
    """How one impact's ratio evolves along a row."""

    impact: tuple[float, float]
    squares: tuple[int, ...]
    ratio: np.ndarray
    within_10: int | None  # :func:`within`, tol 0.1, over every square

    def at(self, square: int) -> float:
        return float(self.ratio[self.squares.index(square)])

    def gap_closed(self, square: int) -> float:
        """The fraction of |ratio - 1| at square 1 gone by ``square``."""
        g0 = abs(self.at(1) - 1.0)
        return (g0 - abs(self.at(square) - 1.0)) / g0 if g0 > 0 else math.nan


def distance_summary(table: dict[str, np.ndarray], squares: Sequence[int]) -> list[Distance]:
    """Per impact of a long-row study: the ratio along the row."""
    sq = tuple(int(s) for s in squares)
    return [Distance(imp, sq, r, within(r, sq)) for imp, r in ratios_of(table, sq).items()]


def s27_impact_velocity(u_mm, params: Params | None = None) -> np.ndarray:
    """The v_max (mm/s) of the impact whose (u_max, v_max) lies on (S27): V_(S27)(u_max/a)
    in mm/s (square 1 carries the drive's own maxima)."""
    p = params or preset()
    V = s27_velocity(np.asarray(u_mm, float) * 1e-3 / p.a, p.normalized())
    return V * p.a / p.time_scale * 1e3


def cell(x: float | None, spec: str = ".3f") -> str:
    """A table cell: ``x`` formatted, or a dash where it is None or not finite."""
    return "—" if x is None or not np.isfinite(x) else format(x, spec)


def distance_markdown(rows: list[Distance], columns: Sequence[int]) -> str:
    """One row per impact: the ratio at ``columns`` (squares), where it first stays within 10%
    of 1, and its change over the whole row and over the row's second half."""
    last = rows[0].squares[-1]
    half = min(rows[0].squares, key=lambda s: abs(s - last / 2))
    head = ["impact (u_max mm, v_max mm/s)", *(f"ratio at {c}" for c in columns)]
    head += ["within 10% of 1 from square", f"ratio at {last} / at 1", f"at {last} / at {half}"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for d in rows:
        cells = [f"({d.impact[0]:g}, {d.impact[1]:g})", *(cell(d.at(c)) for c in columns)]
        cells += [cell(d.within_10, "d"), cell(d.at(last) / d.at(1)), cell(d.at(last) / d.at(half))]
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


# ---- the experiment ----------------------------------------------------------------------
Markers = dict[tuple[float, float], tuple[np.ndarray, np.ndarray]]  # impact -> (U, V)
LATERAL = ("chain", "free")  # the physics.lateral of FIG4_MODELS' scenes


@dataclass(frozen=True)
class Result(_Result):
    """Fig. 4 / S6: the markers of each model, their ratio, the (S27) curves, the tables.

    Attributes:
        squares: the paper's squares (:func:`fig4_squares`).
        paper_impacts: the paper's two impacts (:data:`PAPER_IMPACTS`).
        markers: model -> impact -> (U^max, V^max) at ``squares`` (:func:`fig4_markers`).
        ratios: model -> impact -> V^max / V_(S27)(U^max) at ``squares`` (:func:`input_ratio`).
        s27: variant (energy, printed) -> (U^max, V^max) along the whole (S27) curve.
        rows: the per-impact table (:func:`ratio_rows`).
        sample: the ratio along row 3 of the 6 x 150 sample, per impact (``sample_name``).
        c_slow: lateral (chain, free) -> the records' bound on the pulse's speed
            (:func:`pulse_speeds`, a sqrt(k/m)).
    """

    figures = ("fig4_Umax_Vmax",)

    squares: tuple[int, ...]
    paper_impacts: tuple[tuple[float, float], ...]
    markers: dict[str, Markers]
    ratios: dict[str, dict[tuple[float, float], np.ndarray]]
    s27: dict[str, tuple[np.ndarray, np.ndarray]]
    rows: tuple[RatioRow, ...]
    sample: tuple[Distance, ...]
    sample_name: str
    c_slow: dict[str, float]

    def markdown(self) -> str:
        """The ratio per impact, and along the 6 x 150 sample."""
        return "\n".join(
            [
                ratio_markdown(list(self.rows)),
                f"Along row 3 of a free-edged 6-row sample (`{self.sample_name}`, lattice RK4):",
                "",
                distance_markdown(list(self.sample), (1, 20, 40, 100, 150)),
            ]
        )

    def section(self) -> str:
        """The tables, what they hold, and where the studies at scale are."""
        return "\n".join(
            [
                "V^max / V_(S27)(U^max) (energy variant's curve) at squares 1, 10 and 20, per "
                "impact of Fig. 4. Each record covers its drive and its pulse's passage past "
                "square 20 before any reflection: columns and duration from "
                "`evs.analysis.experiments.fig4.record_for` (t0 = 3 tau, plateau at t0 + 4 tau, "
                f"pulse at least {self.c_slow['chain']:.3f} (chain) and "
                f"{self.c_slow['free']:.3f} (free sample) a sqrt(k/m)); the last column is "
                "U^max / u_max, 1 where the record holds the whole plateau.",
                "",
                self.markdown(),
                "The 400-impact map and the 800-square chain are the experiment `fig4_scale` "
                "(`evs experiment fig4_scale --out OUT`, or `python benchmarks/fig4_scale.py`; "
                'docs/results.md, "Fig. 4 at scale").',
                "",
            ]
        )


def result(
    markers: dict[str, Markers],
    sample: Sequence[Distance] = (),
    *,
    sample_name: str = "fig4_ratio_sample",
    norm: Normalized | None = None,
) -> Result:
    """The :class:`Result` of ``markers`` (model -> :func:`fig4_markers`; models of
    :data:`FIG4_MODELS`) and the sample's :func:`distance_summary`: the ratios (the input
    ratio of each marker), the (S27) curves of both variants and the per-impact table."""
    norm = norm or preset().normalized()
    ratios = {
        m: {imp: input_ratio(U, V, norm) for imp, (U, V) in mk.items()} for m, mk in markers.items()
    }
    return Result(
        squares=tuple(fig4_squares()),
        paper_impacts=PAPER_IMPACTS,
        markers=markers,
        ratios=ratios,
        s27={v: continuum.s27_curve(norm, v)[1:] for v in ("energy", "printed")},
        rows=tuple(ratio_rows(markers)),
        sample=tuple(sample),
        sample_name=sample_name,
        c_slow={lat: pulse_speeds(preset().normalized(), preset(), lat)[0] for lat in LATERAL},
    )


def compute(*, workers: int | None = None) -> Result:
    """The figure's two sweeps (chain model and engine, 14 impacts each) and the 6 x 150
    sample's (15 s of runs with one worker), each run or loaded under the cache directory
    (:func:`run_cached`; all cores unless ``workers``)."""
    markers = {m: fig4_markers(m, workers=workers) for m in FIG4_MODELS}
    sample = SCALE["fig4_ratio_sample"]
    table = run_cached(scale_spec(sample.name), sample.name, workers=workers)
    return result(markers, distance_summary(table, sample.squares), sample_name=sample.name)
