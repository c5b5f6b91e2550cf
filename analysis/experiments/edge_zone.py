"""The edge zone: how deep, against time, the free sample differs from the chain.

A tall free sample (:data:`ROWS` rows, :data:`COLUMNS` columns, ``sample_6x40`` resized; the
lattice ODE's compiled RK4 at T_rec/8, as E6's tall samples) and the chain (S8, energy
variant) of the same length, each impact from rest: the paper's two impacts and the first at
1% of its amplitude (:data:`CASES`).

The map: row i's difference from the chain over the window [0, t],
``D_i(t) = max_{t' <= t, j} |u_ij - u_chain,j| / max_{t' <= t, j} |u_chain,j|``, E6's
difference with its window's end t as the second axis (rows counted from the nearer free
edge; row N + 1 - i moves as row i). The depth at t is the number of rows from the edge with
D_i(t) > :data:`TARGET` (continuous: log D interpolated linearly between the rows around the
crossing); its growth speed is the slope of a straight-line fit over :data:`FIT_MS`, in rows
per ms, and times the spacing a = 2 l cos(theta0) in m/s (rows/ms x a mm = m/s).

The wave speed it is compared with: the 2D lattice's linear bands
(:func:`evs.models.lattice_bands.lattice_bands`), from the Hessian of the lattice ODE's energy on
its 2 x 2 cell: ``omega^2 M v = D(q) v``, ``D(q)_ab = sum_s K_a,s exp(i q . (x_s - x_a))``.
Along y (q = (0, q_y)) the two acoustic bands start as ``omega = c q``: a longitudinal wave
(v), c_L, and a transverse one (u, polarised along the pulse), c_T, both from the slope at
q_y a = 1e-3 (the same slopes along x, and c_L equal to the chain's long-wave speed (S33), are
checked in tests/analysis/experiments/test_edge_zone.py). The edge zone is a difference in u
carried inwards from the edge, so a transverse wave along y is the candidate carrier; the
largest group velocity of any band along y bounds how fast a linear signal crosses the rows.

The wake: the edge row's lateral hump behind the pulse (:func:`hump`: the edge row's largest v,
its column and height per record) against the bulk pulse (the middle row's largest |theta|).
A steady wake would keep its distance behind the pulse and its height. Its speed is compared
with the Rayleigh speed of the long-wave continuum with the lattice's c_L, c_T and the
longitudinal speed along (1, 1) (:func:`rayleigh`).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from evs.analysis import cache
from evs.analysis.experiments.result import Result as _Result
from evs.analysis.procedures.impacts import impact_scene
from evs.mjcf_gen.scene import Scene
from evs.models import lattice_bands
from evs.models.runs import Settings
from evs.models.trajectory import Trajectory

ROWS = 64
COLUMNS = 80  # long enough that the pulse meets no free end before DURATION_MS
DURATION_MS = 22.0
CASES = ((4.10, 1166.0, 1.0), (3.11, 524.0, 1.0), (4.10, 1166.0, 0.01))  # (u mm, v mm/s, scale)
TARGET = 0.05  # "within 5% of the chain"
THRESHOLDS = (0.02, 0.05, 0.1, 0.2)  # the depth's growth at other levels (sensitivity)
FIT_MS = (8.0, 18.0)  # the straight-line fit of depth(t)
LATTICE = {"method": "RK4", "timestep": "T_rec/8"}
CHAIN = {"variant": "energy"}


def scenes(u_mm: float, v_mm_s: float, scale: float) -> tuple[Scene, Scene]:
    """The tall free sample and the chain (``chain_40`` lengthened) for one case."""
    over = {"lattice.columns": COLUMNS, "run.duration_ms": DURATION_MS}
    tall = impact_scene(
        "sample_6x40", u_mm * scale, v_mm_s * scale, **over, **{"lattice.rows": ROWS}
    )
    chain = impact_scene("chain_40", u_mm * scale, v_mm_s * scale, **over)
    return tall, chain


def runs(case) -> tuple[Trajectory, Trajectory]:
    """The case's two runs, through the cache."""
    tall, chain = scenes(*case)
    return (
        cache.trajectory(tall, "lattice", **LATTICE),
        cache.trajectory(chain, "chain", **CHAIN),
    )


def in_cache() -> bool:
    """Whether every run is in the cache (nothing computed)."""
    for case in CASES:
        for sc, model, s in zip(scenes(*case), ("lattice", "chain"), (LATTICE, CHAIN), strict=True):
            path = (
                cache.cache_dir()
                / f"{sc.name}-{model}-{cache.key(sc, Settings(model=model, **s))}.npz"
            )
            if not path.exists():
                return False
    return True


def window_map(tall: Trajectory, chain: Trajectory) -> np.ndarray:
    """D_i(t) (nt, ROWS // 2): row i's (from the bottom edge) difference from the chain over the
    window [0, t] (the module docstring); NaN before the chain moves."""
    half = tall.u.shape[1] // 2
    num = np.maximum.accumulate(np.abs(tall.u[:, :half] - chain.u[:, :1]).max(axis=2), axis=0)
    den = np.maximum.accumulate(np.abs(chain.u[:, 0]).max(axis=1))
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(den[:, None] > 0, num / den[:, None], np.nan)


def depth(D: np.ndarray, level: float = TARGET) -> np.ndarray:
    """Rows from the edge with D > ``level`` at each record (nt,), continuous: the crossing of
    log D between the last row above and the first below (0 if the edge row is below)."""
    out = np.zeros(D.shape[0])
    for k, d in enumerate(D):
        above = np.flatnonzero(~(d > level))
        if not np.isfinite(d[0]) or d[0] <= level:
            continue
        if len(above) == 0:
            out[k] = len(d)
            continue
        i = int(above[0])  # first row (0-based) at or below the level; rows 0..i-1 above it
        lo, hi = math.log(d[i - 1]), math.log(max(d[i], 1e-300))
        out[k] = i + (lo - math.log(level)) / (lo - hi) - 0.5
    return out


def growth(t: np.ndarray, dep: np.ndarray) -> tuple[float, float]:
    """Slope (rows/ms) and intercept (rows) of depth against t (ms) over :data:`FIT_MS`."""
    tm = t * 1e3
    m = (tm >= FIT_MS[0] - 1e-9) & (tm <= FIT_MS[1] + 1e-9)
    slope, icpt = np.polyfit(tm[m], dep[m], 1)
    return float(slope), float(icpt)


def hump(tall: Trajectory) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The edge row's lateral hump behind the pulse, per record: its column (the largest v of
    the edge row, 1-based), its height (mm), and the bulk pulse's column (the middle row's
    largest |theta|, 1-based)."""
    mid = tall.theta.shape[1] // 2 - 1
    bulk = np.abs(tall.theta[:, mid]).argmax(axis=1) + 1.0
    col = tall.v[:, 0].argmax(axis=1) + 1.0
    return col, tall.v[:, 0].max(axis=1) * 1e3, bulk


def speed(t_ms: np.ndarray, col: np.ndarray, a_mm: float) -> float:
    """Slope of ``col`` against t over :data:`FIT_MS`, m/s (columns/ms x a mm)."""
    m = (t_ms >= FIT_MS[0] - 1e-9) & (t_ms <= FIT_MS[1] + 1e-9)
    return float(np.polyfit(t_ms[m], col[m], 1)[0] * a_mm)


@dataclass(frozen=True)
class Bands:
    """The 2D lattice's bands along y (q_y a in [0, pi/2], the 2 x 2 cell's zone edge) and
    their speeds, units of a sqrt(k/m): c_L, c_T (long-wave slopes of the longitudinal and
    transverse acoustic bands) and the largest group velocity of any band along y; and along x,
    c_L and c_T the same way (C4 symmetry: equal to those along y)."""

    q: np.ndarray  # (nq,) rad per a
    omega: np.ndarray  # (nq, 12) sqrt(k/m)
    c_L: float
    c_T: float
    cg_max_y: float
    c_L_x: float
    c_T_x: float
    c_L_diagonal: float  # the longitudinal long-wave speed along (1, 1)
    c_R: float  # the Rayleigh (edge) wave of the long-wave continuum with these speeds


def bands(scene: Scene, nq: int = 401) -> Bands:
    """:class:`Bands` of ``scene``'s lattice (:func:`evs.models.lattice_bands.lattice_bands`).

    The acoustic bands are told apart by their polarisation at q a = 1e-3: the eigenvector's
    x (u) share against its y (v) share."""
    cell = lattice_bands.lattice_cell(scene)
    q = np.linspace(0.0, math.pi / 2, nq)
    w = lattice_bands.lattice_bands(scene, 0 * q, q, cell=cell)
    cg = np.abs(np.gradient(w, q, axis=0))
    speeds = []
    e = 1e-3 / math.sqrt(2)
    c_diag = float(lattice_bands.lattice_modes(scene, e, e, cell=cell)[0][1] / 1e-3)
    for qx, qy in ((0.0, 1e-3), (1e-3, 0.0)):
        vecs = lattice_bands.lattice_modes(scene, qx, qy, cell=cell)
        (w2, v2) = vecs
        ux = np.abs(v2[0::3, :2]).sum(axis=0)
        uy = np.abs(v2[1::3, :2]).sum(axis=0)
        qn = math.hypot(qx, qy)
        trans_is_u = qy > 0  # along y the transverse mode moves in x
        pol = ux if trans_is_u else uy
        i_t = int(np.argmax(pol))
        speeds.append((w2[1 - i_t] / qn, w2[i_t] / qn))
    (cl, ct), (clx, ctx) = speeds
    return Bands(
        q,
        w,
        float(cl),
        float(ct),
        float(cg.max()),
        float(clx),
        float(ctx),
        c_diag,
        rayleigh(float(cl), float(ct), c_diag),
    )


def rayleigh(c_L: float, c_T: float, c_diag: float) -> float:
    """The Rayleigh wave speed along a free edge of the square-symmetric long-wave continuum
    whose waves run at c_L and c_T along the axes and c_diag (longitudinal) along (1, 1):
    C11 = c_L^2, C66 = c_T^2, C12 = 2 c_diag^2 - C11 - 2 C66 (per unit density), and X = c_R^2
    the root in (0, C66) of the orthotropic secular equation (Chadwick 1976)
    ``C11 C66 (C11 - X) X^2 = (C66 - X) (C11 (C11 - X) - C12^2)^2`` (with C22 = C11)."""
    from scipy.optimize import brentq

    c11, c66 = c_L**2, c_T**2
    c12 = 2 * c_diag**2 - c11 - 2 * c66

    def f(x: float) -> float:
        return c11 * c66 * (c11 - x) * x**2 - (c66 - x) * (c11 * (c11 - x) - c12**2) ** 2

    return math.sqrt(brentq(f, 1e-9 * c66, c66 * (1 - 1e-12)))


@dataclass(frozen=True)
class Case:
    """One case's map, depth and wake."""

    impact: tuple[float, float]
    scale: float
    t_ms: np.ndarray  # (nt,)
    D: np.ndarray  # (nt, ROWS // 2), window difference per row from the edge
    depth_rows: np.ndarray  # (nt,) at TARGET
    growth_rows_per_ms: dict[float, float]  # threshold -> slope over FIT_MS
    intercept_rows: float  # of the TARGET fit
    hump_col: np.ndarray  # (nt,) the edge row's lateral hump (largest v), 1-based column
    hump_mm: np.ndarray  # (nt,) its height, mm per unit scale
    bulk_col: np.ndarray  # (nt,) the bulk pulse (middle row's largest |theta|), 1-based
    hump_m_s: float  # the hump's speed over FIT_MS
    bulk_m_s: float  # the bulk pulse's speed over FIT_MS
    v_edge_mm: np.ndarray  # (len(PROFILE_TIMES_MS), cols) the edge row's v, mm per unit scale

    @property
    def label(self) -> str:
        u, v = self.impact
        return f"({u:g} mm, {v:g} mm/s)" + ("" if self.scale == 1.0 else f" x {self.scale:g}")


def case_of(case, tall: Trajectory, chain: Trajectory) -> Case:
    D = window_map(tall, chain)
    dep = depth(D)
    g = {lv: growth(tall.t, depth(D, lv))[0] for lv in THRESHOLDS}
    _, icpt = growth(tall.t, dep)
    col, height, bulk = hump(tall)
    tm = tall.t * 1e3
    a_mm = tall_a_mm(case)
    ks = [int(np.argmin(np.abs(tm - t))) for t in PROFILE_TIMES_MS]
    return Case(
        (case[0], case[1]),
        case[2],
        tm,
        D,
        dep,
        g,
        icpt,
        col,
        height / case[2],
        bulk,
        speed(tm, col, a_mm),
        speed(tm, bulk, a_mm),
        tall.v[ks, 0] * 1e3 / case[2],
    )


def tall_a_mm(case) -> float:
    """The spacing a = 2 l cos(theta0), mm."""
    return scenes(*case)[0].params.a * 1e3


@dataclass(frozen=True)
class Result(_Result):
    """Every case (:data:`CASES`), the bands along y, the spacing a (mm) and the unit
    a sqrt(k/m) (m/s); the wall time."""

    figures = ("edge_zone",)

    cases: list[Case]
    bands: Bands
    a_mm: float
    unit_m_s: float
    wall_s: float = 0.0

    @property
    def growth_rows_per_ms(self) -> float:
        """The first case's growth at :data:`TARGET`."""
        return self.cases[0].growth_rows_per_ms[TARGET]

    @property
    def growth_m_s(self) -> float:
        return self.growth_rows_per_ms * self.a_mm

    @property
    def predicted_m_s(self) -> float:
        """The transverse acoustic wave's long-wave speed along y, c_T, in m/s."""
        return self.bands.c_T * self.unit_m_s

    def markdown(self) -> str:
        """The growth table and the depth table (docs/results.md's ``edge_zone`` block)."""
        lines = [
            "| case | growth at 5%, rows/ms | m/s | a sqrt(k/m) | at 2% / 10% / 20%, rows/ms |",
            "|---|---|---|---|---|",
        ]
        for c in self.cases:
            g = c.growth_rows_per_ms
            ms = g[TARGET] * self.a_mm
            other = " / ".join(f"{g[lv]:.2f}" for lv in THRESHOLDS if lv != TARGET)
            lines.append(
                f"| {c.label} | {g[TARGET]:.2f} | {ms:.1f} | {ms / self.unit_m_s:.3f} | {other} |"
            )
        b = self.bands
        lines += [
            "",
            "| 2D lattice, along y | a sqrt(k/m) | m/s |",
            "|---|---|---|",
            f"| transverse acoustic c_T (u) | {b.c_T:.4f} | {b.c_T * self.unit_m_s:.1f} |",
            f"| longitudinal acoustic c_L (v) | {b.c_L:.4f} | {b.c_L * self.unit_m_s:.1f} |",
            f"| largest group velocity, any band | {b.cg_max_y:.4f} | "
            f"{b.cg_max_y * self.unit_m_s:.1f} |",
            f"| longitudinal along (1, 1) | {b.c_L_diagonal:.4f} | "
            f"{b.c_L_diagonal * self.unit_m_s:.1f} |",
            f"| Rayleigh wave of the long-wave continuum, c_R | {b.c_R:.4f} | "
            f"{b.c_R * self.unit_m_s:.1f} |",
            "",
            "| t (ms) | " + " | ".join(c.label for c in self.cases) + " |",
            "|---|" + "---|" * len(self.cases),
        ]
        for tm in DEPTH_TIMES_MS:
            cells = [f"{np.interp(tm, c.t_ms, c.depth_rows):.1f}" for c in self.cases]
            lines.append(f"| {tm:g} | {' | '.join(cells)} |")
        lines += [
            "",
            "| case | bulk pulse, m/s | edge hump, m/s | hump height (mm, per unit scale) at "
            + ", ".join(f"{t:g}" for t in WAKE_TIMES_MS)
            + " ms | hump's lag behind the pulse (columns) at the same times |",
            "|---|---|---|---|---|",
        ]
        for c in self.cases:
            ks = [int(np.argmin(np.abs(c.t_ms - t))) for t in WAKE_TIMES_MS]
            h = ", ".join(f"{c.hump_mm[k]:.2f}" for k in ks)
            lag = ", ".join(f"{c.bulk_col[k] - c.hump_col[k]:.0f}" for k in ks)
            lines.append(f"| {c.label} | {c.bulk_m_s:.1f} | {c.hump_m_s:.1f} | {h} | {lag} |")
        return "\n".join(lines) + "\n"

    def section(self) -> str:
        return (
            f"A free sample of {ROWS} x {COLUMNS} squares against the chain (S8, energy) of "
            f"{COLUMNS} squares; depth: rows from the nearer edge whose difference over [0, t] "
            f"exceeds {TARGET:.0%}; growth fitted over {FIT_MS[0]:g}-{FIT_MS[1]:g} ms.\n\n"
            + self.markdown()
        )

    def to_json(self) -> dict:
        c0 = self.cases[0]
        return {
            "growth_rows_per_ms": self.growth_rows_per_ms,
            "growth_m_s": self.growth_m_s,
            "predicted_m_s": self.predicted_m_s,
            "depth": {"t_ms": c0.t_ms.tolist(), "rows": c0.depth_rows.tolist()},
            "cases": [
                {
                    "impact": list(c.impact),
                    "scale": c.scale,
                    "growth_rows_per_ms": {f"{k:g}": v for k, v in c.growth_rows_per_ms.items()},
                    "depth_rows": c.depth_rows.tolist(),
                    "hump_m_s": c.hump_m_s,
                    "bulk_m_s": c.bulk_m_s,
                    "hump_mm": c.hump_mm.tolist(),
                    "hump_col": c.hump_col.tolist(),
                    "bulk_col": c.bulk_col.tolist(),
                }
                for c in self.cases
            ],
            "bands": {
                "c_T": self.bands.c_T,
                "c_L": self.bands.c_L,
                "cg_max_y": self.bands.cg_max_y,
                "c_L_diagonal": self.bands.c_L_diagonal,
                "c_R": self.bands.c_R,
            },
            "hump_m_s": c0.hump_m_s,
            "rayleigh_m_s": self.bands.c_R * self.unit_m_s,
            "a_mm": self.a_mm,
            "unit_m_s": self.unit_m_s,
        }


DEPTH_TIMES_MS = (6.0, 8.0, 10.0, 12.0, 14.0, 16.0, 18.0, 20.0, 22.0)
WAKE_TIMES_MS = (10.0, 14.0, 18.0, 22.0)
PROFILE_TIMES_MS = (10.0, 14.0, 18.0, 22.0)


def compute() -> Result:
    """Every case's runs (cached) and the 2D lattice's bands."""
    t0 = time.perf_counter()
    cases = [case_of(case, *runs(case)) for case in CASES]
    sc = scenes(*CASES[0])[0]
    p = sc.params
    return Result(
        cases,
        bands(sc),
        p.a * 1e3,
        p.a * math.sqrt(p.k / p.m),
        wall_s=time.perf_counter() - t0,
    )


def cached() -> Result | None:
    """The result if every run is in the cache, else None (nothing run)."""
    return compute() if in_cache() else None
