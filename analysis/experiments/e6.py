"""E6: the free 6-row sample's lateral motion, and what makes its row 3 differ from the chain.

The comparison (:func:`motion`): row 3's u_j(t) in the free 6 x 40 sample with dofs (x, y, rz)
against dofs (x, rz) and against the chain model (S8, energy variant), the engine at a
sixteenth of the record period. With y free it differs from the chain by 26% of the pulse
before 10 ms, with y held by 3.6%.

The explanation (:func:`study`): four studies, each against the same chain (S8, energy variant,
the isotropic vertex spring), each difference being E6's
``max_{t <= 10 ms, j} |u - u_chain| / max |u_chain|`` over one row:

- (a) :func:`rows_study`: free-edged samples of N = 2 ... 32 rows, row 3 and the middle row
  (1-based N/2; rows N/2 and N/2 + 1 are mirror images), and every row of the tallest;
- (b) :func:`boundary_study`: six rows with y free and a periodic lateral boundary
  (``lateral = "periodic"``: the top row hinged to the bottom row, so the period, 6 a, is
  fixed), against the free edges with y free and with y held, and the two-row ``mirror``
  strip, which is laterally stress-free (its period follows the rows' spacing);
- (c) :func:`transverse_study`: a transverse hinge stiffness k_s next to k
  (``physics.k_s_over_k`` from 0 to 100), on the free 6-row sample and on the chain scene
  itself (the lattice model on ``chain_40``: the chain with k_s);
- (d) each of them again at 1% of the impact's amplitude (u_max and v_max scaled by 0.01,
  the same time profile): :func:`study` runs both.

Every run of the studies is the lattice ODE's compiled RK4 at ``period / n``
(period = 1/record_rate_hz): n = 8, and ``8 ceil(sqrt(k_s/k))`` for k_s > k, whose hinges are
stiffer (the highest frequency grows as sqrt(k_s)). :func:`study` computes all of it once per
process (about 8 s on 2 cores). :func:`compute` gives both, the :class:`Result` that
``evs experiment e6`` prints (:meth:`Motion.markdown` and :meth:`Cause.markdown`, the tables
of docs/results.md) and ``evs figure e6`` draws.
"""

from __future__ import annotations

import functools
import math
import time
from dataclasses import dataclass, field

import numpy as np

from evs.analysis.experiments.result import Result as _Result
from evs.analysis.metrics import relative
from evs.analysis.paper import TRACKED_ROW
from evs.analysis.procedures.impacts import impact_scene
from evs.mjcf_gen.scene import Scene
from evs.models.runs import load_scene, simulate
from evs.models.trajectory import Trajectory

IMPACTS = ((4.10, 1166.0), (3.11, 524.0))  # (u_max mm, v_max mm/s), the printed ones
IMPACT = IMPACTS[0]  # E6's comparison (:func:`motion`)
ROWS = (2, 4, 6, 8, 12, 16, 24, 32)
# k_s / k: 0, 1 and log-spaced from 0.01 to 100
RATIOS = (0.0, 0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0)
SCALES = (1.0, 0.01)  # the impact as printed, and at 1% of its amplitude (d)
EARLY_S = 10e-3  # the differences are taken before this time, as in E6's table
TARGET = 0.05  # "within 5% of the chain"
SUBSTEPS = 8  # RK4 steps per record period (k_s <= k)
PROFILE_ROWS = 12  # rows of the tallest sample shown in the per-row table


# ---- E6: the comparison --------------------------------------------------------------------
RUNS = ("full", "noy", "chain")  # dofs (x, y, rz), dofs (x, rz), the chain model (S8, energy)


@dataclass(frozen=True)
class Motion:
    """E6's three runs for one impact: per run (:data:`RUNS`) its record times ``t[run]``
    (nt,) in s and row 3's ``u[run]`` (nt, columns) in m (the chain's row 0), the full
    run's lateral displacement ``v`` (nt, rows, columns) in m, and the table: per pair of runs
    (name, difference before 10 ms, difference over the whole run)."""

    impact: tuple[float, float]
    t: dict[str, np.ndarray]
    u: dict[str, np.ndarray]
    v: np.ndarray
    table: list[tuple[str, float, float]]

    def markdown(self) -> str:
        """The table (docs/results.md's ``e6`` block)."""
        lines = [
            "| row 3, u_j(t) | max diff / max u, t <= 10 ms | over 20 ms |",
            "|---|---|---|",
            *(f"| {n} | {a:.3f} | {b:.3f} |" for n, a, b in self.table),
        ]
        return "\n".join(lines) + "\n"


def motion(impact: tuple[float, float] = IMPACT) -> Motion:
    """The E6 comparison for the impact ``(u_mm, v_mm_s)``, each model starting from rest:
    E6's difference ``max |u_a - u_b| / max |u_b|`` of row 3 between each pair of runs
    (:func:`evs.analysis.metrics.relative`), before 10 ms and over the run.

    The engine runs at a sixteenth of the record period (RK4 error ~1e-8 of the pulse, far
    below the differences compared)."""
    period = 1.0 / load_scene("sample_6x40").run.record_rate_hz
    full = simulate(impact_scene("sample_6x40", *impact), timestep=period / 16)
    noy = simulate(impact_scene("sample_6x40_noy", *impact), timestep=period / 16)
    ch = simulate(impact_scene("chain_40", *impact), model="chain", variant="energy")
    r = TRACKED_ROW
    early = full.t <= EARLY_S + 1e-12
    table = []
    for name, a, b in (
        ("(x, y, rz) vs (x, rz)", full.u[:, r], noy.u[:, r]),
        ("(x, rz) vs chain (energy)", noy.u[:, r], ch.u[:, 0]),
        ("(x, y, rz) vs chain (energy)", full.u[:, r], ch.u[:, 0]),
    ):
        table.append((name, relative(a[early], b[early]), relative(a, b)))
    runs = {"full": (full, r), "noy": (noy, r), "chain": (ch, 0)}
    return Motion(
        impact=tuple(impact),
        t={k: tr.t for k, (tr, _) in runs.items()},
        u={k: tr.u[:, row].copy() for k, (tr, row) in runs.items()},
        v=full.v,
        table=table,
    )


# ---- the explanation: the runs -------------------------------------------------------------
def substeps(k_s_over_k: float | None) -> int:
    """RK4 steps per record period: :data:`SUBSTEPS`, times ``ceil(sqrt(k_s/k))`` for k_s > k
    (h omega_max stays at the isotropic lattice's 0.55)."""
    r = 1.0 if k_s_over_k is None else max(1.0, k_s_over_k)
    return SUBSTEPS * math.ceil(math.sqrt(r) - 1e-12)


def scene(
    name: str,
    impact: tuple[float, float],
    scale: float = 1.0,
    **over,
) -> Scene:
    """The shipped scene ``name`` with the impact ``(u_mm, v_mm_s)`` times ``scale`` (starting
    from rest) and the dotted overrides ``over`` (``{"lattice.rows": 12}``)."""
    return impact_scene(name, impact[0] * scale, impact[1] * scale, **over)


def lattice_run(sc: Scene) -> Trajectory:
    """The lattice ODE's compiled RK4 at ``period / substeps(k_s/k)``."""
    period = 1.0 / sc.run.record_rate_hz
    dt = period / substeps(sc.physics.k_s_over_k)
    return simulate(sc, model="lattice", method="RK4", timestep=dt)


@functools.cache
def chain_run(impact: tuple[float, float], scale: float = 1.0) -> Trajectory:
    """The chain model (S8, energy variant) on ``chain_40`` with the impact: the reference."""
    return simulate(scene("chain_40", impact, scale), model="chain", variant="energy")


def difference(traj: Trajectory, row: int, ref: Trajectory) -> float:
    """E6's difference of ``traj``'s row ``row`` (0-based) from the chain ``ref``:
    ``max |u - u_chain| / max |u_chain|`` over the row's squares and the records before
    :data:`EARLY_S`."""
    early = traj.t <= EARLY_S + 1e-12
    return relative(traj.u[early, row], ref.u[early, 0])


def middle_row(rows: int) -> int:
    """0-based index of the middle row of a free sample of ``rows`` rows: 1-based rows/2 (for
    an even number of rows, rows/2 and rows/2 + 1 are mirror images and move alike in x)."""
    return max(rows // 2 - 1, 0)


# ---- (a) rows ------------------------------------------------------------------------------
@dataclass(frozen=True)
class RowsPoint:
    """One free-edged sample of ``rows`` rows: row 3's difference (None below 3 rows) and the
    middle row's, and the largest |v| (mm)."""

    impact: tuple[float, float]
    scale: float
    rows: int
    row3: float | None
    middle: float
    v_max_mm: float


def rows_study(
    impacts=IMPACTS, rows=ROWS, scale: float = 1.0
) -> tuple[list[RowsPoint], dict[tuple[float, float], list[float]]]:
    """(a): the free sample (``sample_6x40`` resized) with ``rows`` rows, each impact.

    Returns:
        The points, and for each impact the difference of every row (1-based 1 ... max rows)
        of the tallest sample."""
    points, profile = [], {}
    for imp in impacts:
        ref = chain_run(imp, scale)
        for n in rows:
            tr = lattice_run(scene("sample_6x40", imp, scale, **{"lattice.rows": n}))
            r3 = difference(tr, TRACKED_ROW, ref) if n > TRACKED_ROW else None
            mid = difference(tr, middle_row(n), ref)
            points.append(RowsPoint(imp, scale, n, r3, mid, float(np.abs(tr.v).max() * 1e3)))
            if n == max(rows):
                profile[imp] = [difference(tr, i, ref) for i in range(n)]
    return points, profile


# ---- (b) the lateral boundary --------------------------------------------------------------
# (label, scene, overrides, row): the free sample with y free and with y held, the periodic
# sample with y free, and the laterally stress-free two-row strip
BOUNDARIES = (
    ("free edges, y free (x, y, rz)", "sample_6x40", {}, TRACKED_ROW),
    ("free edges, y held (x, rz)", "sample_6x40_noy", {}, TRACKED_ROW),
    ("periodic, y free (x, y, rz)", "sample_6x40", {"physics.lateral": "periodic"}, TRACKED_ROW),
    (
        "mirror strip, y free (2 rows, laterally stress-free)",
        "chain_40",
        {"physics.lateral": "mirror", "physics.dofs": ["x", "y", "rz"]},
        0,
    ),
)


@dataclass(frozen=True)
class BoundaryPoint:
    label: str
    impact: tuple[float, float]
    scale: float
    diff: float
    v_max_mm: float


def boundary_study(impacts=IMPACTS, scale: float = 1.0) -> list[BoundaryPoint]:
    """(b): the 6-row sample with free or periodic lateral edges (:data:`BOUNDARIES`)."""
    out = []
    for imp in impacts:
        ref = chain_run(imp, scale)
        for label, name, over, row in BOUNDARIES:
            tr = lattice_run(scene(name, imp, scale, **over))
            v = float(np.abs(tr.v).max() * 1e3)
            out.append(BoundaryPoint(label, imp, scale, difference(tr, row, ref), v))
    return out


# ---- (c) a transverse hinge stiffness ------------------------------------------------------
@dataclass(frozen=True)
class TransversePoint:
    """k_s/k: row 3 of the free 6-row sample against the chain (S8), the chain scene with this
    k_s (the lattice model on ``chain_40``) against the same chain, and the sample's largest
    |v| (mm)."""

    impact: tuple[float, float]
    scale: float
    ratio: float
    free: float
    chain_ks: float
    v_max_mm: float


def transverse_study(ratios=RATIOS, impacts=IMPACTS, scale: float = 1.0) -> list[TransversePoint]:
    """(c): ``physics.k_s_over_k`` over ``ratios`` on the free 6-row sample and the chain
    scene."""
    out = []
    for imp in impacts:
        ref = chain_run(imp, scale)
        for r in ratios:
            over = {"physics.k_s_over_k": float(r)}
            free = lattice_run(scene("sample_6x40", imp, scale, **over))
            tied = lattice_run(scene("chain_40", imp, scale, **over))
            out.append(
                TransversePoint(
                    imp,
                    scale,
                    float(r),
                    difference(free, TRACKED_ROW, ref),
                    difference(tied, 0, ref),
                    float(np.abs(free.v).max() * 1e3),
                )
            )
    return out


# ---- all four ------------------------------------------------------------------------------
@dataclass(frozen=True)
class Cause:
    """(a)-(c) at each of :data:`SCALES` ((d) is the second scale), and the wall time."""

    rows: list[RowsPoint]
    profile: dict[tuple[tuple[float, float], float], list[float]]  # (impact, scale) -> per row
    boundary: list[BoundaryPoint]
    transverse: list[TransversePoint]
    wall_s: float = field(default=0.0, compare=False)

    # ---- look-ups ---------------------------------------------------------------------------
    def row(self, impact, rows: int, scale: float = 1.0) -> RowsPoint:
        return next(
            p for p in self.rows if p.impact == impact and p.rows == rows and p.scale == scale
        )

    def bound(self, label: str, impact, scale: float = 1.0) -> BoundaryPoint:
        return next(
            p
            for p in self.boundary
            if p.label.startswith(label) and p.impact == impact and p.scale == scale
        )

    def transverse_at(self, impact, scale: float = 1.0) -> list[TransversePoint]:
        return [p for p in self.transverse if p.impact == impact and p.scale == scale]

    def closest_transverse(self, impact, scale: float = 1.0) -> TransversePoint:
        """The k_s/k that brings row 3 of the free sample closest to the chain."""
        return min(self.transverse_at(impact, scale), key=lambda p: p.free)

    # ---- tables -----------------------------------------------------------------------------
    def markdown(self) -> str:
        """The tables of (a)-(c) (docs/results.md's ``lateral`` block)."""
        imps = sorted({p.impact for p in self.rows}, key=IMPACTS.index)
        lo = min(SCALES)

        def cell(x: float | None) -> str:
            return "–" if x is None else f"{x:.3f}"

        def head(what: str) -> list[str]:
            cols = [f"({u:g} mm, {v:g} mm/s){s}" for u, v in imps for s in ("", ", 1%")]
            return [f"| {what} | {' | '.join(cols)} |", "|---|" + "---|" * len(cols)]

        nrows = sorted({p.rows for p in self.rows})
        lines = ["(a) Free edges, N rows: row 3 / middle row (1-based N/2) against the chain.", ""]
        lines += head("N")
        for n in nrows:
            cells = [
                f"{cell(self.row(i, n, s).row3)} / {cell(self.row(i, n, s).middle)}"
                for i in imps
                for s in (1.0, lo)
            ]
            lines.append(f"| {n} | {' | '.join(cells)} |")
        top = max(nrows)
        shown = min(PROFILE_ROWS, top)
        lines += [
            "",
            f"(a) N = {top}: each row's difference, rows 1 to {shown} from the bottom edge "
            f"(row {top + 1} - i moves as row i).",
            "",
            "| impact | " + " | ".join(str(i + 1) for i in range(shown)) + " |",
            "|---|" + "---|" * shown,
        ]
        for i in imps:
            for s in (1.0, lo):
                prof = self.profile[(i, s)][:shown]
                tag = f"({i[0]:g} mm, {i[1]:g} mm/s){', 1%' if s != 1.0 else ''}"
                lines.append(f"| {tag} | {' | '.join(cell(x) for x in prof)} |")
        lines += ["", "(b) Six rows (the mirror strip: two), row 3 against the chain.", ""]
        lines += head("lateral boundary")
        for label, *_ in BOUNDARIES:
            cells = [cell(self.bound(label, i, s).diff) for i in imps for s in (1.0, lo)]
            lines.append(f"| {label} | {' | '.join(cells)} |")
        lines += [
            "",
            "(c) Transverse hinge stiffness k_s: row 3 of the free 6-row sample / the chain "
            "scene with the same k_s (y held), against the chain (S8).",
            "",
        ]
        lines += head("k_s / k")
        for r in sorted({p.ratio for p in self.transverse}):
            cells = []
            for i in imps:
                for s in (1.0, lo):
                    p = next(q for q in self.transverse_at(i, s) if q.ratio == r)
                    cells.append(f"{cell(p.free)} / {cell(p.chain_ks)}")
            lines.append(f"| {r:g} | {' | '.join(cells)} |")
        return "\n".join(lines) + "\n"


@functools.cache
def study(scales: tuple[float, ...] = SCALES) -> Cause:
    """(a), (b) and (c) at each of ``scales`` ((d): the impacts at 1% of their amplitude),
    computed once per process."""
    t = time.perf_counter()
    rows, profile, bound, trans = [], {}, [], []
    for s in scales:
        pts, prof = rows_study(scale=s)
        rows += pts
        profile |= {(imp, s): v for imp, v in prof.items()}
        bound += boundary_study(scale=s)
        trans += transverse_study(scale=s)
    return Cause(rows, profile, bound, trans, wall_s=time.perf_counter() - t)


# ---- the result ----------------------------------------------------------------------------
@dataclass(frozen=True)
class Result(_Result):
    """E6's comparison (``motion``, the figure ``e6_lateral_motion``) and its explanation
    (``cause``, the figure ``e6_lateral_edges``)."""

    figures = ("e6_lateral_motion", "e6_lateral_edges")

    motion: Motion
    cause: Cause

    def markdown(self) -> str:
        """E6's table, a blank line, and the tables of (a)-(c)."""
        return self.motion.markdown() + "\n" + self.cause.markdown()

    def section(self) -> str:
        return (
            self.motion.markdown() + "\n### What causes it\n\n"
            "Row 3 (or the row named) against the chain (S8, energy), max |u - u_chain| / "
            "max |u_chain| before 10 ms; lattice ODE, RK4 (docs/results.md, E6: what causes "
            "it, says what the numbers show).\n\n" + self.cause.markdown()
        )


def compute() -> Result:
    """E6's comparison for the (4.10 mm, 1166 mm/s) impact (:func:`motion`) and the studies of
    its cause (:func:`study`)."""
    return Result(motion(), study())
