"""The computations behind the figures and the report, without any plotting.

Each function runs the models (through :mod:`evs.analysis.cache` where a run is expensive) and
returns plain arrays or a small dataclass, for a figure (:mod:`evs.analysis.figures`), the report,
a test or a sweep metric.

- impacts on the shipped scenes: :func:`impact_scene`, :func:`run`, the impacts of Fig. 2
  (Fig. 4's impacts, records and sweeps are in :mod:`evs.analysis.fig4`);
- the continuum's c and W over (A, theta0 | K | alpha), Fig. 3(b)-(d) and S5
  (:func:`contour_data`);
- the chain driven by sech inputs (S28) or by the soliton (9)-(11), Fig. S7
  (:func:`sech_response`, :func:`soliton_response`, :func:`s7_drift`);
- the quasi-static compression against (S36)-(S37), Fig. S9 (:func:`measured`,
  :func:`homogeneous_window`, :func:`s9_data`);
- E6, the free 6-row sample with and without y motion against the chain (:func:`e6`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from evs.analysis import cache, discrete_soliton, profiles
from evs.analysis.metrics import relative
from evs.analysis.paper import TRACKED_ROW, paper_value
from evs.mjcf_gen.params import Params, normalized_preset
from evs.mjcf_gen.scene import Scene
from evs.models import continuum
from evs.models.chain import Chain, ChainSolution
from evs.models.drives import Sech
from evs.models.runs import load_scene, simulate
from evs.models.trajectory import Trajectory

FINE_HZ = 30000.0  # record rate where velocities are differentiated from u


# ---- impacts ---------------------------------------------------------------------------------
def impact_scene(name: str, u_mm: float, v_mm_s: float, **over) -> Scene:
    """A shipped scene with the impact (u_max, v_max); its drive starts from rest
    (``t0_ms = "auto"``, 3 tau: u_1(0) = 0.25% of u_max)."""
    drive = {"drive.u_max_mm": u_mm, "drive.v_max_mm_s": v_mm_s, "drive.t0_ms": "auto"}
    return load_scene(name, drive | over)


def run(scene: Scene, model: str = "engine", **settings) -> Trajectory:
    """The cached trajectory (see :mod:`evs.analysis.cache`)."""
    return cache.trajectory(scene, model, **settings)


# The paper prints only two of the five impacts of Fig. 2(b); the other three are ours, spread
# over the same range of (u_max, v_max).
FIG2_IMPACTS = ((2.5, 400.0), (3.11, 524.0), (3.5, 800.0), (4.10, 1166.0), (4.6, 1400.0))

# Fig. 4's impacts, records, sweeps and ratios: evs.analysis.fig4.


# ---- Fig. 3(b)-(d), S5: the continuum's maps -------------------------------------------------
CONTOUR_RANGES = {
    "theta0": (np.radians(5.0), np.radians(40.0)),
    "K": (0.0, 0.4),
    "alpha": (0.5, 3.0),
}


def contour_data(axis: str, variant: str = "printed", n: int = 160):
    """c and W of (9)-(11) over (A, axis) for axis in theta0, K, alpha, the others at the
    paper's values.

    Returns (A grid, axis grid, c, W, exists) with c and W NaN where (S25) fails or the squares
    would touch (A >= pi/4 - theta0)."""
    base = normalized_preset("prl2017")
    lo, hi = CONTOUR_RANGES[axis]
    A = np.linspace(0.005, 0.33, n)
    Y = np.linspace(lo, hi, n)
    AA, YY = np.meshgrid(A, Y)
    t0 = YY if axis == "theta0" else base.theta0
    K = YY if axis == "K" else base.K
    al = YY if axis == "alpha" else base.alpha
    f = continuum.coupling(variant, K)
    c = continuum.speed_of(AA, t0, K, al, f)
    W = continuum.width_of(AA, t0, K, al, f)
    ok = continuum.exists_of(AA, t0, K, al, f) & (AA < np.pi / 4 - t0) & np.isfinite(W)
    return AA, YY, np.where(ok, c, np.nan), np.where(ok, W, np.nan), ok


# ---- Fig. S7: sech inputs against the soliton -----------------------------------------------
def sech_response(B: float, *, n: int = 220, variant: str = "energy") -> profiles.PulseTrack:
    """The chain driven by U_1 = sech((T - T_peak)/B) (S28), T_peak = 8 B; its theta pulse
    tracked with sech^2 fits (one per unit of T)."""
    norm = normalized_preset("prl2017")
    T_peak = 8.0 * B
    T_end = T_peak + 140.0
    sol = Chain(n, norm, variant).simulate(
        T_end, drive=Sech(B=B, T_peak=T_peak), T_eval=np.arange(0.0, T_end, 1.0)
    )
    return track_solution(sol)


def soliton_response(
    A: float = 0.05, *, n: int = 220, variant: str = "energy"
) -> profiles.PulseTrack:
    """The chain driven by its own continuum soliton (9)-(11) of amplitude A, tracked alike."""
    norm = normalized_preset("prl2017")
    s = continuum.soliton(A, norm, variant)
    T_peak = 8.0 * s.W / s.c
    T_end = T_peak + 140.0
    sol = Chain(n, norm, variant).simulate(
        T_end, drive=s.drive(T_peak), T_eval=np.arange(0.0, T_end, 1.0)
    )
    return track_solution(sol)


def track_solution(sol: ChainSolution) -> profiles.PulseTrack:
    """The sech^2 fits of a chain solution's rotation pulse (normalised time)."""
    th = sol.theta[:, None, :]
    traj = Trajectory(t=sol.T, u=sol.U[:, None, :], v=np.zeros_like(th), theta=th)
    return profiles.track_pulse(traj, row=0, time_scale=1.0)


def s7_drift(tr: profiles.PulseTrack) -> dict[str, float]:
    """Relative change of amplitude and width over the tracked distance."""
    return {
        "distance": float(tr.centre[-1] - tr.centre[0]),
        "amplitude_change": float(abs(tr.amplitude[-1]) / abs(tr.amplitude[0]) - 1),
        "width_change": float(tr.width[-1] / tr.width[0] - 1),
    }


# ---- Fig. S9: quasi-static compression -------------------------------------------------------
def measured(
    traj: Trajectory, scene: Scene, *, column: int | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(theta, F, eps)`` at the middle of a quasi-statically compressed lattice row 0, to
    compare with (S36)-(S37) (:func:`evs.models.statics.force_strain`).

    theta is the mean |theta| of the two squares of the middle horizontal hinge, F the
    compressive x-force in that hinge (``-k g_x`` of its zero-length spring), and eps the
    shortening of their centre distance over 2l, (S37)'s strain.
    """
    p = scene.params
    lat = scene.lattice
    j = scene.columns // 2 - 1 if column is None else column
    h = lat.hinges()
    hinge = next(k for k in range(len(h)) if not h.vertical[k] and h.ia[k] == 0 and h.ja[k] == j)
    F = np.empty(len(traj.t))
    for k in range(len(traj.t)):
        d = np.stack([traj.u[k], traj.v[k]], axis=-1)
        F[k] = -p.k * lat.hinge_gaps(d, lat.sign() * traj.theta[k])[hinge, 0]
    theta = 0.5 * (np.abs(traj.theta[:, 0, j]) + np.abs(traj.theta[:, 0, j + 1]))
    eps = -(traj.u[:, 0, j + 1] - traj.u[:, 0, j]) / (2.0 * p.l)
    return theta, F, eps


def homogeneous_window(
    traj: Trajectory, *, theta_min: float = 0.02, tied_m: float = 1e-9
) -> np.ndarray:
    """Samples where the compressed mirrored lattice is still in its homogeneous state: the two
    rows tied to ``tied_m`` (an antisymmetric, buckling mode grows exponentially from rounding
    once that state is unstable) and the rotation above ``theta_min`` (below it the ramp's
    start-up ringing is as large as the static response). Returns a (nt,) bool mask."""
    tied = np.abs(traj.u[:, 0] - traj.u[:, 1]).max(axis=1) < tied_m
    broken = np.flatnonzero(~tied)
    ok = np.ones(len(traj.t), bool)
    if broken.size:
        ok[broken[0] :] = False
    theta = np.abs(traj.theta[:, 0, traj.theta.shape[2] // 2])
    return ok & (theta > theta_min)


@dataclass(frozen=True)
class Compression:
    """The engine's quasi-static compression: (theta, F, eps) per record and the mask of the
    homogeneous window."""

    params: Params
    theta: np.ndarray
    F: np.ndarray
    eps: np.ndarray
    window: np.ndarray


def s9_data() -> Compression:
    """The quasi-static engine run of ``quasistatic_mirror`` (cached), measured."""
    scene = load_scene("quasistatic_mirror")
    traj = run(scene)
    theta, F, eps = measured(traj, scene)
    return Compression(scene.params, theta, F, eps, homogeneous_window(traj))


# ---- which chain did the paper integrate? ---------------------------------------------------
@dataclass(frozen=True)
class Pairing:
    """The chain of one variant driven by the continuum soliton of one variant: c and W from
    the rotation pulse's sech^2 fits (theta) and the displacement front's tanh fits (U)."""

    chain: str
    soliton: str
    c_theta: float
    W_theta: float
    c_U: float
    W_U: float


def pairings(A: float = 0.05) -> list[Pairing]:
    """Every pairing of the printed and energy chains (S8) with the printed and energy
    solitons (9)-(11) at amplitude A, as Fig. 3(a) drives its chain (the paper says: with the
    printed (9) and (11))."""
    norm = normalized_preset("prl2017")
    out = []
    for chain in ("printed", "energy"):
        for sol in ("printed", "energy"):
            r = discrete_soliton.run(A, norm, chain, soliton_variant=sol)
            out.append(Pairing(chain, sol, r.c, r.W, r.c_U, r.W_U))
    return out


def pairings_markdown(rows: list[Pairing]) -> str:
    """The four pairings against the paper's c ~ 0.8030 and W ~ 5.8824 (p. 3), with each
    value's deviation; a check mark: within the paper value's tolerance."""
    c, W = paper_value("discrete_numerics.c_numeric"), paper_value("discrete_numerics.W_numeric")

    def cell(x, pv) -> str:
        return f"{x:.4f} ({x / pv.value - 1:+.2%}) {'✓' if pv.agrees(x) else '✗'}"

    lines = [
        "| chain (S8) | driven by soliton | c, θ fit | W, θ fit | c, U fit | W, U fit |",
        "|---|---|---|---|---|---|",
        *(
            f"| {r.chain} | {r.soliton} | {cell(r.c_theta, c)} | {cell(r.W_theta, W)} | "
            f"{cell(r.c_U, c)} | {cell(r.W_U, W)} |"
            for r in rows
        ),
    ]
    return "\n".join(lines) + "\n"


# ---- E7: a physically possible inertia ------------------------------------------------------
INERTIA_PRESETS = ("prl2017", "prl2017-geometric")


@dataclass(frozen=True)
class PresetComparison:
    """What changes between parameter presets: rows of (quantity, value per preset)."""

    presets: tuple[str, ...]
    rows: list[tuple[str, tuple[float, ...]]]

    def markdown(self) -> str:
        lines = [
            "| quantity | " + " | ".join(f"`{p}`" for p in self.presets) + " | change |",
            "|---|" + "---|" * (len(self.presets) + 1),
        ]
        for name, vals in self.rows:
            change = vals[-1] / vals[0] - 1 if vals[0] else math.nan
            cells = " | ".join(f"{v:.4g}" for v in vals)
            lines.append(f"| {name} | {cells} | {change:+.1%} |")
        return "\n".join(lines) + "\n"


def inertia_presets(presets: tuple[str, ...] = INERTIA_PRESETS, A: float = 0.05):
    """E7: the default preset (J fitted to alpha = 1.70) against the one whose m and J follow
    from the geometry (:func:`evs.mjcf_gen.params.geometric`): J, alpha, the continuum soliton
    (9)-(11) at amplitude A (both variants, each preset's own normalised parameters), the
    bands (S33, energy variant), and Fig. 1's pulse (the engine, 6x40 sample, the (4.10 mm,
    1166 mm/s) impact: row 3's sech^2 fits and the front's arrival at square 20)."""
    from evs.analysis import metrics
    from evs.mjcf_gen.params import preset
    from evs.models import dispersion

    cols: dict[str, list[float]] = {}
    for name in presets:
        p = preset(name)
        norm = p.normalized()
        scene = load_scene("sample_6x40", {"lattice.preset": name})
        traj = run(scene)
        pulse = metrics.pulse(traj, scene, row=TRACKED_ROW)
        bands = dispersion.summary(norm, p, "energy")
        sol = {v: continuum.soliton(A, norm, v) for v in ("printed", "energy")}
        cols[name] = [
            p.J * 1e9,
            p.alpha,
            sol["printed"].c,
            sol["printed"].W,
            sol["energy"].c,
            sol["energy"].W,
            bands.cg_max,
            bands.upper_band_min_Hz,
            bands.upper_band_max_Hz,
            pulse[f"c_row{TRACKED_ROW}"],
            pulse[f"W_row{TRACKED_ROW}"],
            pulse[f"A_row{TRACKED_ROW}"],
            metrics.arrival(traj, scene, square=20, row=TRACKED_ROW)["arrival_ms_20"],
        ]
    names = [
        "J (g mm^2)",
        "alpha = l sqrt(m/J)",
        f"c, continuum, printed, A = {A}",
        f"W, continuum, printed, A = {A}",
        f"c, continuum, energy, A = {A}",
        f"W, continuum, energy, A = {A}",
        "c_g^max, lower band (a sqrt(k/m))",
        "upper band, lowest (Hz)",
        "upper band, highest (Hz)",
        "Fig. 1 pulse, row 3: c (a sqrt(k/m))",
        "Fig. 1 pulse, row 3: W (a)",
        "Fig. 1 pulse, row 3: rotation amplitude (rad)",
        "Fig. 1 front at square 20 (ms)",
    ]
    rows = [(n, tuple(cols[p][k] for p in presets)) for k, n in enumerate(names)]
    return PresetComparison(tuple(presets), rows)


# ---- damping --------------------------------------------------------------------------------
DAMPING_SQUARES = (5, 10, 20)


@dataclass(frozen=True)
class DampingEffect:
    """U^max and V^max of the incoming pulse in row 3, without and with the hinges' damping of
    ``sample_6x40_damped`` (c in N m s/rad: this project's choice, the paper gives none)."""

    c: float
    squares: tuple[int, ...]
    U_plain: np.ndarray
    U_damped: np.ndarray
    V_plain: np.ndarray
    V_damped: np.ndarray

    @property
    def U_drop(self) -> np.ndarray:
        return 1 - self.U_damped / self.U_plain

    @property
    def V_drop(self) -> np.ndarray:
        return 1 - self.V_damped / self.V_plain

    def markdown(self) -> str:
        lines = [
            "| square (row 3) | U^max drop | V^max drop |",
            "|---|---|---|",
            *(
                f"| {q} | {u:.1%} | {v:.1%} |"
                for q, u, v in zip(self.squares, self.U_drop, self.V_drop, strict=True)
            ),
        ]
        return "\n".join(lines) + "\n"


def damping_effect(squares: tuple[int, ...] = DAMPING_SQUARES) -> DampingEffect:
    """The paper's "damping reduces the displacement amplitude by less than 10%" (p. 2), for
    the impact (4.10 mm, 1166 mm/s): the maxima of the incoming pulse (before the reflection
    comes back, :func:`evs.analysis.profiles.maxima`) with and without damping."""
    from evs.analysis.metrics import maxima

    out = {}
    for name in ("sample_6x40", "sample_6x40_damped"):
        scene = load_scene(name, {"run.record_rate_hz": FINE_HZ})
        out[name] = maxima(run(scene), scene, squares=list(squares), row=TRACKED_ROW)
    pl, dm = out["sample_6x40"], out["sample_6x40_damped"]

    def col(d, q):
        return np.array([d[f"{q}_max_{sq}"] for sq in squares])

    c = load_scene("sample_6x40_damped").physics.damping
    return DampingEffect(c, tuple(squares), col(pl, "U"), col(dm, "U"), col(pl, "V"), col(dm, "V"))


# ---- E6: lateral motion ---------------------------------------------------------------------
@dataclass(frozen=True)
class E6Result:
    """Row 3's u_j(t) in the free 6-row sample with dofs (x, y, rz) and (x, rz), and the chain."""

    full: Trajectory
    noy: Trajectory
    chain: Trajectory
    table: list[tuple[str, float, float]]  # (pair, before 10 ms, over 20 ms)

    def markdown(self) -> str:
        """The table as Markdown (the README's and the report's E6 table)."""
        lines = [
            "| row 3, u_j(t) | max diff / max u, t <= 10 ms | over 20 ms |",
            "|---|---|---|",
            *(f"| {n} | {a:.3f} | {b:.3f} |" for n, a, b in self.table),
        ]
        return "\n".join(lines) + "\n"


def e6(impact: tuple[float, float] = (4.10, 1166.0)) -> E6Result:
    """The E6 comparison for the impact ``(u_mm, v_mm_s)``, each model starting from rest.

    The engine runs at a sixteenth of the record period (RK4 error ~1e-8 of the pulse, far
    below the differences compared)."""
    period = 1.0 / load_scene("sample_6x40").run.record_rate_hz
    full = simulate(impact_scene("sample_6x40", *impact), timestep=period / 16)
    noy = simulate(impact_scene("sample_6x40_noy", *impact), timestep=period / 16)
    ch = simulate(impact_scene("chain_40", *impact), model="chain", variant="energy")
    r = TRACKED_ROW
    early = full.t <= 10e-3 + 1e-12
    table = []
    for name, a, b in (
        ("(x, y, rz) vs (x, rz)", full.u[:, r], noy.u[:, r]),
        ("(x, rz) vs chain (energy)", noy.u[:, r], ch.u[:, 0]),
        ("(x, y, rz) vs chain (energy)", full.u[:, r], ch.u[:, 0]),
    ):
        table.append((name, relative(a[early], b[early]), relative(a, b)))
    return E6Result(full=full, noy=noy, chain=ch, table=table)
