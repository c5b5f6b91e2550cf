"""The k that the free strip implies: its fastest signal, measured as an experiment would.

The paper fitted k so that the chain's lower band has c_g^max = 29 m/s ((S34),
``paper_values.toml`` ``dispersion.cg_experiment``, "the group velocity of the fastest
travelling wave packets"). Here the free 6 x 40 sample (``sample_6x40``, lattice ODE compiled
RK4 at T_rec/2, records at 30 kHz) and the chain (S8, energy variant, ``chain_40``) are driven
at small amplitude and the fastest signal is read off as an experiment would:

- the arrival time t_j of |u_j| at :data:`FRACTION` of the driven column's largest |u|, along
  the middle row (row 3, 1-based; rows 3 and 4 are mirror images) and linear between records;
- its speed: ``1 / slope`` of a straight-line fit of t_j against x_j = (j - 1) a over the
  squares :data:`FIT_SQUARES` (away from the drive and from the free end).

The inputs (:data:`INPUTS`): the paper's two impacts at 1% of their amplitude (the same time
profile, so the same spectrum: the experiment's drive, in the linear regime), and two sharper
impacts (rise time tau = u/(2 v) of 0.3 and 0.1 ms) that excite the bands' fastest packets.
The first input is the measurement (:attr:`Result.fastest_signal_strip`).

The refit. In units of a sqrt(k/m) the lattice depends on k only through K = k_theta/(k l^2)
(and alpha, theta0): scaling k and k_theta together by s scales every speed by sqrt(s) exactly.
But the impact's time profile is fixed in seconds, so a stiffer lattice sees a relatively
slower input and the measured speed does not scale exactly: ``k (29 m/s / v_strip)^2`` is the
first guess, and k_strip (k_theta scaled alike) is found by the secant method on log v against
log k, a run at each step, to :data:`SECANT_RTOL` of 29 m/s. With k_theta held at the paper's
value K changes with k: the strip's speed is scanned over k / k_paper in :data:`HELD_SCAN`
and the first bracket of 29 m/s refined the same way.

Fig. 1-2 again: the paper's two impacts on the strip at the paper's k and at k_strip (k_theta
scaled), against the chain at the paper's k (the paper reports that this chain describes its
sample): E6's difference of row 3 (max |u - u_chain| / max |u_chain|) before 10 ms and over
the 20 ms run, and the arrival of half the impact's displacement at squares :data:`SQUARES`.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np

from evs.analysis import cache
from evs.analysis.experiments.result import Result as _Result
from evs.analysis.metrics import relative
from evs.analysis.paper import TRACKED_ROW, paper_value
from evs.analysis.procedures.impacts import impact_scene
from evs.mjcf_gen.scene import Scene
from evs.models.trajectory import Trajectory

FRACTION = 0.01  # the arrival level, of the driven column's largest |u|
FRACTIONS = (0.01, 0.05)  # the levels shown
FIT_SQUARES = (6, 31)  # 1-based, inclusive
SCALE = 0.01  # the paper's impacts at 1% of their amplitude
FINE_HZ = 30000.0
IMPACTS = ((4.10, 1166.0), (3.11, 524.0))  # (u mm, v mm/s), Fig. 1
SHARP_TAU_MS = (0.3, 0.1)
SHARP_V_MM_S = 11.66  # the sharp inputs' peak velocity (1% of 1166 mm/s)
SQUARES = (10, 20, 30)  # arrival of half the impact's displacement, Fig. 1-2 again
EARLY_S = 10e-3
LATTICE = {"method": "RK4", "timestep": "T_rec/2"}
LATTICE_FIG = {"method": "RK4", "timestep": "T_rec/8"}  # 3 kHz records, as E6
CHAIN = {"variant": "energy"}
SECANT_RTOL = 1e-4
HELD_SCAN = (1.0, 1.5, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0, 20.0, 25.0)  # k / k_paper, k_theta held


def inputs() -> list[tuple[str, float, float]]:
    """(label, u_max mm, v_max mm/s) of each input."""
    out = [(f"impact ({u:g} mm, {v:g} mm/s) x {SCALE:g}", u * SCALE, v * SCALE) for u, v in IMPACTS]
    for tau in SHARP_TAU_MS:
        u = 2 * tau * 1e-3 * SHARP_V_MM_S  # tau = u / (2 v)
        out.append((f"sharp impact, tau = {tau:g} ms", u, SHARP_V_MM_S))
    return out


def scene(name: str, u_mm: float, v_mm_s: float, **over) -> Scene:
    """The shipped scene with the impact, records at 30 kHz, and the overrides."""
    return impact_scene(name, u_mm, v_mm_s, **{"run.record_rate_hz": FINE_HZ} | over)


def arrivals(traj: Trajectory, row: int, fraction: float = FRACTION) -> np.ndarray:
    """t_j (s) when |u_j| of ``row`` first reaches ``fraction`` of the driven column's largest
    |u| (linear between records; NaN if never)."""
    u = np.abs(traj.u[:, row])
    level = fraction * u[:, 0].max()
    out = np.full(u.shape[1], np.nan)
    for j in range(u.shape[1]):
        k = np.flatnonzero(u[:, j] >= level)
        if len(k):
            k = int(k[0])
            out[j] = (
                traj.t[0]
                if k == 0
                else np.interp(level, u[k - 1 : k + 1, j], traj.t[k - 1 : k + 1])
            )
    return out


def fastest_signal(traj: Trajectory, row: int, a: float, fraction: float = FRACTION) -> float:
    """The speed (m/s) of the arrival at ``fraction`` (:func:`arrivals`): 1 / slope of t_j
    against x_j = (j - 1) a over :data:`FIT_SQUARES`.

    Raises:
        ValueError: the level is not reached at every fitted square."""
    t = arrivals(traj, row, fraction)
    j0, j1 = FIT_SQUARES
    sel = t[j0 - 1 : j1]
    if not np.isfinite(sel).all():
        raise ValueError(
            f"fraction = {fraction!r}: the level is not reached at squares {j0}-{j1}; "
            "allowed a level that the signal reaches there"
        )
    x = np.arange(j0 - 1, j1) * a
    return float(1.0 / np.polyfit(x, sel, 1)[0])


def strip_speed(u_mm: float, v_mm_s: float, fraction: float = FRACTION, **over) -> float:
    """The strip's fastest signal (m/s) for the input, with the overrides (``lattice.k_N_m``)."""
    sc = scene("sample_6x40", u_mm, v_mm_s, **over)
    tr = cache.trajectory(sc, "lattice", **LATTICE)
    return fastest_signal(tr, TRACKED_ROW, sc.params.a, fraction)


def chain_speed(u_mm: float, v_mm_s: float, fraction: float = FRACTION, **over) -> float:
    sc = scene("chain_40", u_mm, v_mm_s, **over)
    tr = cache.trajectory(sc, "chain", **CHAIN)
    return fastest_signal(tr, 0, sc.params.a, fraction)


@dataclass(frozen=True)
class Fig12:
    """One paper impact: row 3's difference from the chain at the paper's k (before 10 ms,
    over 20 ms) for the strip at the paper's k and at k_strip, and the arrival (ms) of half the
    impact's displacement at :data:`SQUARES` for the chain, the strip and the refitted strip."""

    impact: tuple[float, float]
    diff_paper_early: float
    diff_paper_all: float
    diff_refit_early: float
    diff_refit_all: float
    arrival_chain_ms: list[float]
    arrival_paper_ms: list[float]
    arrival_refit_ms: list[float]
    times_ms: tuple[float, ...]  # Fig. 1's times
    u_chain_mm: np.ndarray  # (len(times), columns) row 0 of the chain
    u_paper_mm: np.ndarray  # row 3 of the strip at the paper's k
    u_refit_mm: np.ndarray  # row 3 of the strip at k_strip


def half_arrival_ms(traj: Trajectory, row: int) -> list[float]:
    t = arrivals(traj, row, 0.5)
    return [float(t[s - 1] * 1e3) for s in SQUARES]


def fig12(impact: tuple[float, float], over: dict) -> Fig12:
    """Fig. 1-2's impact on the strip at the paper's k and with ``over``, against the chain."""
    ch = cache.trajectory(impact_scene("chain_40", *impact), "chain", **CHAIN)
    paper = cache.trajectory(impact_scene("sample_6x40", *impact), "lattice", **LATTICE_FIG)
    refit = cache.trajectory(impact_scene("sample_6x40", *impact, **over), "lattice", **LATTICE_FIG)
    r = TRACKED_ROW
    early = ch.t <= EARLY_S + 1e-12
    times = tuple(float(x) for x in paper_value("experiments.fig1_times").value)
    ks = [int(np.argmin(np.abs(ch.t - x * 1e-3))) for x in times]
    return Fig12(
        impact,
        relative(paper.u[early, r], ch.u[early, 0]),
        relative(paper.u[:, r], ch.u[:, 0]),
        relative(refit.u[early, r], ch.u[early, 0]),
        relative(refit.u[:, r], ch.u[:, 0]),
        half_arrival_ms(ch, 0),
        half_arrival_ms(paper, r),
        half_arrival_ms(refit, r),
        times,
        ch.u[ks, 0] * 1e3,
        paper.u[ks, r] * 1e3,
        refit.u[ks, r] * 1e3,
    )


def overrides(k: float, k_paper: float, k_theta_paper: float, scale_theta: bool) -> dict:
    """The scene overrides for k (N/m): k_theta scaled with k (K fixed) or held."""
    kt = k_theta_paper * k / k_paper if scale_theta else k_theta_paper
    return {"lattice.k_N_m": k, "lattice.k_theta_N_m_rad": kt}


def secant_k(
    u_mm: float, v_mm_s: float, target: float, k0: float, k1: float, *, scale_theta: bool
) -> tuple[float, int, float]:
    """k (N/m) so that the strip's fastest signal for the input is ``target`` m/s, with k_theta
    scaled with k or held at the paper's value: the secant method on (log k, log v) from k0 and
    k1, to :data:`SECANT_RTOL`; (k, steps, the speed reached)."""
    from evs.mjcf_gen.params import preset

    p = preset("prl2017")

    def v_of(k: float) -> float:
        return strip_speed(u_mm, v_mm_s, **overrides(k, p.k, p.k_theta, scale_theta))

    lk = [math.log(k0), math.log(k1)]
    lv = [math.log(v_of(k0)), math.log(v_of(k1))]
    for n in range(1, 20):
        slope = (lv[-1] - lv[-2]) / (lk[-1] - lk[-2])
        lk.append(lk[-1] + (math.log(target) - lv[-1]) / slope)
        v = v_of(math.exp(lk[-1]))
        lv.append(math.log(v))
        if abs(v / target - 1.0) < SECANT_RTOL:
            return math.exp(lk[-1]), n, v
    raise ValueError(f"target = {target!r} m/s: the secant method did not converge in 20 steps")


@dataclass(frozen=True)
class Result(_Result):
    """The fastest signals, the refitted k and Fig. 1-2's impacts again."""

    figures = ("refit_k",)

    labels: list[str]
    strip_m_s: dict[float, list[float]]  # fraction -> per input, at the paper's k
    chain_m_s: dict[float, list[float]]
    unit_m_s: float  # a sqrt(k/m) at the paper's k
    target_m_s: float
    cg_max_chain: float  # (S33) energy variant's lower band, a sqrt(k/m)
    k_paper_N_m: float
    k_theta_paper: float
    k_strip_N_m: float  # k and k_theta scaled together
    check_m_s: float  # the strip's fastest signal at k_strip (run)

    k_strip_k_only_N_m: float  # k_theta held: the first k giving 29 m/s (NaN if none)
    held_scan: list[float]  # k / k_paper
    held_scan_m_s: list[float]  # the strip's fastest signal, k_theta held
    secant_steps: int  # of the k_strip refit
    k_chain_N_m: float  # the chain's fastest signal measured the same way, refitted to 29 m/s
    fig12: list[Fig12]
    arrival_ms: dict[str, np.ndarray]  # strip, chain, strip_k_strip: t_j (ms), first input
    wall_s: float = 0.0

    @property
    def fastest_signal_strip(self) -> float:
        """The measurement (first input, :data:`FRACTION`), a sqrt(k/m)."""
        return self.strip_m_s[FRACTION][0] / self.unit_m_s

    @property
    def fastest_signal_chain(self) -> float:
        return self.chain_m_s[FRACTION][0] / self.unit_m_s

    @property
    def ratio(self) -> float:
        """k_strip / k_paper."""
        return self.k_strip_N_m / self.k_paper_N_m

    def markdown(self) -> str:
        """The tables (docs/results.md's ``refit_k`` block)."""
        u = self.unit_m_s
        lines = [
            "| input | "
            + " | ".join(f"strip / chain at {f:.0%}, m/s (a sqrt(k/m))" for f in FRACTIONS)
            + " |",
            "|---|" + "---|" * len(FRACTIONS),
        ]
        for n, lab in enumerate(self.labels):
            cells = [
                f"{self.strip_m_s[f][n]:.2f} / {self.chain_m_s[f][n]:.2f} "
                f"({self.strip_m_s[f][n] / u:.3f} / {self.chain_m_s[f][n] / u:.3f})"
                for f in FRACTIONS
            ]
            lines.append(f"| {lab} | {' | '.join(cells)} |")
        kt = self.k_theta_paper
        lines += [
            "",
            "| parameters | k (N/m) | k_theta (N m/rad) | k / k_paper |",
            "|---|---|---|---|",
            f"| the paper's (S34) | {self.k_paper_N_m:.0f} | {kt:.4f} | 1 |",
            f"| strip, 29 m/s, k_theta scaled with k | {self.k_strip_N_m:.0f} | "
            f"{kt * self.ratio:.4f} | {self.ratio:.3f} |",
            f"| strip, 29 m/s, k_theta held (first k that gives it) | "
            f"{self.k_strip_k_only_N_m:.0f} | {kt:.4f} | "
            f"{self.k_strip_k_only_N_m / self.k_paper_N_m:.3f} |",
            f"| chain measured the same way, 29 m/s | {self.k_chain_N_m:.0f} | "
            f"{kt * self.k_chain_N_m / self.k_paper_N_m:.4f} | "
            f"{self.k_chain_N_m / self.k_paper_N_m:.3f} |",
            "",
            "| k / k_paper, k_theta held | " + " | ".join(f"{x:g}" for x in self.held_scan) + " |",
            "|---|" + "---|" * len(self.held_scan),
            "| strip's fastest signal, m/s | "
            + " | ".join(f"{v:.1f}" for v in self.held_scan_m_s)
            + " |",
            "| the same, a sqrt(k/m) | "
            + " | ".join(
                f"{v / (self.unit_m_s * math.sqrt(x)):.3f}"
                for x, v in zip(self.held_scan, self.held_scan_m_s, strict=True)
            )
            + " |",
            "",
            "| impact | row 3 vs chain (paper's k), t <= 10 ms / 20 ms: strip at the paper's k | "
            "strip at k_strip | half-u arrival at squares "
            + ", ".join(str(s) for s in SQUARES)
            + " (ms): chain | strip | strip at k_strip |",
            "|---|---|---|---|---|---|",
        ]
        for f in self.fig12:

            def ms(x: list[float]) -> str:
                return ", ".join("–" if not math.isfinite(v) else f"{v:.2f}" for v in x)

            lines.append(
                f"| ({f.impact[0]:g} mm, {f.impact[1]:g} mm/s) | {f.diff_paper_early:.3f} / "
                f"{f.diff_paper_all:.3f} | {f.diff_refit_early:.3f} / {f.diff_refit_all:.3f} | "
                f"{ms(f.arrival_chain_ms)} | {ms(f.arrival_paper_ms)} | {ms(f.arrival_refit_ms)} |"
            )
        return "\n".join(lines) + "\n"

    def section(self) -> str:
        return (
            f"The fastest signal: arrival at {FRACTION:.0%} (and {FRACTIONS[-1]:.0%}) of the "
            f"driven column's largest |u| along row 3, fitted over squares {FIT_SQUARES[0]}-"
            f"{FIT_SQUARES[1]}; a sqrt(k/m) = {self.unit_m_s:.2f} m/s at the paper's k.\n\n"
            + self.markdown()
        )

    def to_json(self) -> dict:
        return {
            "fastest_signal_chain": self.fastest_signal_chain,
            "fastest_signal_strip": self.fastest_signal_strip,
            "k_paper_N_m": self.k_paper_N_m,
            "k_strip_N_m": self.k_strip_N_m,
            "ratio": self.ratio,
            "k_strip_k_theta_held_N_m": self.k_strip_k_only_N_m,
            "k_theta_held_scan": {"k_over_k_paper": self.held_scan, "m_s": self.held_scan_m_s},
            "k_chain_same_measurement_N_m": self.k_chain_N_m,
            "unit_m_s": self.unit_m_s,
            "check_m_s": self.check_m_s,
            "inputs": self.labels,
            "strip_m_s": {f"{k:g}": v for k, v in self.strip_m_s.items()},
            "chain_m_s": {f"{k:g}": v for k, v in self.chain_m_s.items()},
            "fig12": [
                {
                    "impact": list(f.impact),
                    "diff_paper_k": [f.diff_paper_early, f.diff_paper_all],
                    "diff_k_strip": [f.diff_refit_early, f.diff_refit_all],
                    "arrival_half_ms": {
                        "squares": list(SQUARES),
                        "chain": f.arrival_chain_ms,
                        "strip": f.arrival_paper_ms,
                        "strip_k_strip": f.arrival_refit_ms,
                    },
                }
                for f in self.fig12
            ],
        }


def compute() -> Result:
    """Every measurement, both refits, the check run and Fig. 1-2's impacts (runs cached)."""
    from evs.models.dispersion import summary

    t0 = time.perf_counter()
    ins = inputs()
    strip = {f: [strip_speed(u, v, f) for _, u, v in ins] for f in FRACTIONS}
    chain = {f: [chain_speed(u, v, f) for _, u, v in ins] for f in FRACTIONS}
    sc = scene("sample_6x40", ins[0][1], ins[0][2])
    p = sc.params
    unit = p.a * math.sqrt(p.k / p.m)
    target = float(paper_value("dispersion.cg_experiment").value)
    s = (target / strip[FRACTION][0]) ** 2  # the first guess: speeds ~ sqrt(k) at fixed K
    u0, v0 = ins[0][1], ins[0][2]
    k_strip, steps, check = secant_k(u0, v0, target, p.k, p.k * s, scale_theta=True)
    over = overrides(k_strip, p.k, p.k_theta, True)
    held = [strip_speed(u0, v0, **overrides(p.k * x, p.k, p.k_theta, False)) for x in HELD_SCAN]
    k_only = math.nan
    for n in range(len(held) - 1):
        if (held[n] - target) * (held[n + 1] - target) <= 0:
            k0, k1 = p.k * HELD_SCAN[n], p.k * HELD_SCAN[n + 1]
            k_only, _, _ = secant_k(u0, v0, target, k0, k1, scale_theta=False)
            break
    k_chain = p.k * (target / chain[FRACTION][0]) ** 2
    figs = [fig12(imp, over) for imp in IMPACTS]
    runs = {
        "strip": (scene("sample_6x40", u0, v0), "lattice", LATTICE, TRACKED_ROW),
        "chain": (scene("chain_40", u0, v0), "chain", CHAIN, 0),
        "strip_k_strip": (scene("sample_6x40", u0, v0, **over), "lattice", LATTICE, TRACKED_ROW),
    }
    arr = {
        name: arrivals(cache.trajectory(sc_, model, **st), row) * 1e3
        for name, (sc_, model, st, row) in runs.items()
    }
    cg = summary(p.normalized(), p, "energy").cg_max
    return Result(
        [lab for lab, *_ in ins],
        strip,
        chain,
        unit,
        target,
        float(cg),
        p.k,
        p.k_theta,
        k_strip,
        check,
        k_only,
        list(HELD_SCAN),
        held,
        steps,
        k_chain,
        figs,
        arr,
        wall_s=time.perf_counter() - t0,
    )
