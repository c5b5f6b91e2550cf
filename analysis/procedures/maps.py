"""Fig. 3(b)-(d) and S5 from the discrete model: c and W over (A, K), (A, theta0), (A, alpha)
by direct simulation, against the continuum formulas (9)-(11) the paper's maps come from.

Every point is the Fig. 3(a) experiment (:mod:`evs.analysis.discrete_soliton`): a chain (S8)
of one variant, driven at its first square by that variant's own continuum soliton (9), (11)
of amplitude A, the rotation peak passing the driven square at ``T = 8 W/c``; at the profile
times ``T = 10, 20, 30`` after that the rotation is fitted with ``A' sech^2((X - X_c)/W)``
and the displacement with ``B (1 - tanh((X - X_c)/W))``; c is the slope of ``X_c(T)`` and W the
mean width. Two things differ from :func:`evs.analysis.discrete_soliton.run`, both needed
off the paper's point:

- the chain is long enough for the drift measurement below (its length follows W and the
  fastest linear wave of the point's bands, so nothing reaches the free end in the run), and
  the fit window is at least ``3 * MIN_WIDTH_GUESS`` squares (the same window as Fig. 3(a)'s
  wherever ``W >= MIN_WIDTH_GUESS``; the continuum's W falls below one square near K = 0.4);
- the chain runs on its compiled fixed-step RK4 (:func:`evs.models.chain_fast.simulate`) at
  ``STEP_FRACTION`` of its stable step ``2 sqrt 2 / omega_max``, recorded at the exact profile
  times; ``benchmarks/chain_fast.py`` is the accuracy study that chose the step (over every
  map point c and W within 6.9e-7 and 1.8e-5 relative of DOP853 at rtol 1e-7, the method
  before; ``method="DOP853"`` is kept as the reference).

**Is it a soliton?** The same run goes on until the pulse has travelled ``DRIFT_SQUARES`` = 100
squares past its fit at T = 30 (fits at 90, 100, 110 and 120 squares of nominal travel at the
continuum's c); the amplitude and width at exactly 100 squares of fitted travel (linear
interpolation in the fitted centre) against those at T = 30 are ``drift_A`` and ``drift_W``.
A point whose pulse drifts by more than ``TOL`` = 1% in either, whose fit fails, or (the
sample) whose squares pass the contact or strain limit, is *not a soliton*.

Where no soliton exists ((S25) fails, or ``A >= pi/4 - theta0``) the point is marked and not
simulated (status ``no_soliton``).

The free 6-row sample (:func:`sample_spec`) is the same experiment on the lattice ODE (compiled
RK4): the 6-row sample of ``sample_6x40`` (dofs x, y, rz, free lateral edges), lengthened,
driven at its first column by the energy variant's soliton (``drive.kind = "soliton"`` as in
``soliton_chain``), fitted in row 3 (the row the paper tracks) at the records (3 kHz) nearest
the profile times. Its pulse is slower than the continuum's, so a first run to T = 30 gives the
speed that places the drift fits.

Results are kept as one ``results.csv`` per map (a row per point, written as each point is
done, so an interrupted computation resumes where it stopped) under
``cache_dir()/maps/<name>-<digest>``, the digest covering the map's grid and settings, the
source of the modules its points run (:func:`evs.analysis.cache.code_digest`), the package
versions and :data:`VERSION`. What the maps show, their tables and figures, are the experiments
``fig3_discrete``, ``fig3_discrete_cut`` and ``fig3_sample`` (:mod:`evs.analysis.experiments`).
"""

from __future__ import annotations

import contextlib
import dataclasses
import io
import json
import math
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from evs.analysis import cache
from evs.analysis.backends import backend_for
from evs.analysis.discrete_soliton import LEAD_WIDTHS
from evs.analysis.experiments.fig3_continuum import CONTOUR_RANGES, ContourMap
from evs.analysis.paper import TRACKED_ROW
from evs.analysis.profiles import PulseFit, fit_front, fit_sech2, speed_from_centres
from evs.analysis.results_file import append_rows, read_results, rekey_rows, rows_done
from evs.analysis.sweep import spaced
from evs.mjcf_gen.digest import digest
from evs.mjcf_gen.files import atomic_write_text, check_writable_dir
from evs.mjcf_gen.params import Normalized, normalized_preset
from evs.models import chain_fast, continuum, dispersion
from evs.models.chain import COMPARED, Chain
from evs.models.drives import SolitonMatched
from evs.models.progress import bar as progress_bar
from evs.models.runs import load_scene, simulate

VERSION = 2  # bump when the method changes: every cached map is then recomputed
AXES = ("K", "theta0", "alpha")
VARIANTS = COMPARED  # the chain's variants compared, printed first (the paper's maps)
A_RANGE = (0.005, 0.33)  # the amplitudes of fig3_continuum.contour_data
N_GRID = 20  # points per axis of the chain maps
SAMPLE_GRID = 6  # points per axis of the sample's (A, K) map
SAMPLE_K_RANGE = (0.02, 0.4)  # k_theta > 0 in a scene: the sample's K starts above 0
FIT_TIMES = (10.0, 20.0, 30.0)  # Fig. 3(a)'s profile times
DRIFT_SQUARES = 100.0
DRIFT_TRAVEL = (90.0, 100.0, 110.0, 120.0)  # nominal travel (squares) of the drift fits
MIN_WIDTH_GUESS = 2.0
TOL = 0.01
# the chain's integrator: the compiled RK4 at STEP_FRACTION of its stable step (the accuracy
# study benchmarks/chain_fast.py -> benchmarks/results/chain_fast.json); DOP853 at RTOL, ATOL is
# the reference it was checked against (the maps' method up to VERSION 1)
CHAIN_METHOD = "RK4"
STEP_FRACTION = 0.125
RTOL, ATOL = 1e-7, 1e-10
SAMPLE_RECORD_HZ = 3000.0
SAMPLE_TIMESTEP = 1.0 / SAMPLE_RECORD_HZ / 8  # s, T_rec/8 (the lattice RK4's 1e-6 setting)
PAPER_CUT = 25  # amplitudes of the 1-D cut at the paper's parameters

STATUSES = ("ok", "failed", "no_soliton")
CHAIN, SAMPLE = "chain", "sample"  # MapSpec.kind
# the modules a map's points run (cache.code_digest follows their project imports): a change there
# recomputes the maps, a change elsewhere (the scene reader, say, for a chain map) does not
CHAIN_CODE = (
    "evs.models.chain",
    "evs.models.chain_fast",
    "evs.models.continuum",
    "evs.models.dispersion",
    "evs.analysis.profiles",
    "evs.analysis.discrete_soliton",
)
SAMPLE_CODE = (*CHAIN_CODE, "evs.models.runs", "evs.models.lattice_ode")
RESULT_COLUMNS = (
    "c",
    "W",
    "c_U",
    "W_U",
    "amplitude",
    "drift_A",
    "drift_W",
    "distance",
    "n",
    "limits_exceeded",
    "end_ratio",
)
COLUMNS = (
    "index",
    "key",
    "A",
    "y",
    "c_cont",
    "W_cont",
    *RESULT_COLUMNS,
    "status",
    "message",
    "wall_s",
)


# ---- the maps --------------------------------------------------------------------------------
@dataclass(frozen=True)
class MapSpec:
    """One map: what is simulated (``kind``: the ``chain`` or the free 6-row ``sample``), its
    variant, the varied parameter and the grid, row-major over ``Y`` (rows) and ``A``
    (columns) as in :func:`evs.analysis.experiments.fig3_continuum.contour_data`."""

    name: str
    kind: str
    variant: str
    axis: str
    A: tuple[float, ...]
    Y: tuple[float, ...]

    def as_dict(self) -> dict[str, Any]:
        d = dataclasses.asdict(self)
        d = {("model" if k == "kind" else k): v for k, v in d.items()}  # map.json's spelling
        return d | {
            "version": VERSION,
            "fit_times": FIT_TIMES,
            "drift_travel": DRIFT_TRAVEL,
            "drift_squares": DRIFT_SQUARES,
            "min_width_guess": MIN_WIDTH_GUESS,
            "lead_widths": LEAD_WIDTHS,
            **(
                {"record_hz": SAMPLE_RECORD_HZ, "timestep": SAMPLE_TIMESTEP}
                if self.is_sample
                else {"method": CHAIN_METHOD, "step_fraction": STEP_FRACTION}
            ),
        }

    def digest(self) -> str:
        """12 hex digits of the grid, the settings and the code (:func:`map_dir`), the floats
        rounded (:func:`evs.mjcf_gen.digest.digest`): the same on every machine."""
        code = cache.code_digest(SAMPLE_CODE if self.is_sample else CHAIN_CODE)
        return digest([self.as_dict(), code], length=12)

    @property
    def is_sample(self) -> bool:
        return self.kind == SAMPLE

    def points(self) -> list[tuple[int, float, float]]:
        """(index, A, y) in row-major order."""
        return [
            (i * len(self.A) + j, a, y) for i, y in enumerate(self.Y) for j, a in enumerate(self.A)
        ]


def grid(axis: str, n: int = N_GRID) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """The amplitudes and ``axis`` values of an n x n map: the grid of
    :func:`evs.analysis.experiments.fig3_continuum.contour_data` at ``n`` points."""
    return tuple(spaced(*A_RANGE, n)), tuple(spaced(*CONTOUR_RANGES[axis], n))


def chain_spec(axis: str, variant: str, n: int = N_GRID) -> MapSpec:
    """The discrete chain's map over (A, ``axis``), the others at the paper's values."""
    A, Y = grid(axis, n)
    return MapSpec(f"chain-{variant}-{axis}-{n}", CHAIN, variant, axis, A, Y)


def sample_spec(n: int = SAMPLE_GRID) -> MapSpec:
    """The free 6-row sample's map over (A, K), the energy variant's soliton driving it."""
    A, K = tuple(spaced(*A_RANGE, n)), tuple(spaced(*SAMPLE_K_RANGE, n))
    return MapSpec(f"sample-K-{n}", SAMPLE, "energy", "K", A, K)


def sample_chain_spec(n: int = SAMPLE_GRID) -> MapSpec:
    """The energy chain on the sample map's grid (what the sample would do without its rows)."""
    s = sample_spec(n)
    return dataclasses.replace(s, name=f"chain-energy-K-sample-{n}", kind=CHAIN)


def cut_spec(variant: str, n: int = PAPER_CUT) -> MapSpec:
    """A 1-D map over A at the paper's (theta0, K, alpha): one row, A spaced geometrically
    (:func:`evs.analysis.sweep.spaced`: the same amplitudes on every machine)."""
    A = tuple(spaced(0.002, A_RANGE[1], n, "log"))
    K = normalized_preset("prl2017").K
    return MapSpec(f"cut-{variant}-{n}", CHAIN, variant, "K", A, (K,))


def all_specs(n: int = N_GRID, n_sample: int = SAMPLE_GRID) -> list[MapSpec]:
    """Every map of ``evs figure fig3_discrete``: the 2 x 3 chain maps, the paper's cut for
    both variants, the sample's map and the energy chain on its grid."""
    return [
        *(chain_spec(ax, v, n) for v in VARIANTS for ax in AXES),
        *(cut_spec(v) for v in VARIANTS),
        sample_spec(n_sample),
        sample_chain_spec(n_sample),
    ]


def norm_at(axis: str, y: float) -> Normalized:
    """The paper's normalised parameters with ``axis`` set to ``y``."""
    return dataclasses.replace(normalized_preset("prl2017"), **{axis: float(y)})


def continuum_point(A: float, norm: Normalized, variant: str) -> tuple[float, float, bool]:
    """(c, W, exists) of (9)-(11): exists is (S25), a real W and ``A < pi/4 - theta0``,
    the mask of :func:`evs.analysis.experiments.fig3_continuum.contour_data`."""
    args = (A, norm.theta0, norm.K, norm.alpha, continuum.coupling(variant, norm.K))
    c = float(continuum.speed_of(*args))
    W = float(continuum.width_of(*args))
    ok = bool(continuum.exists_of(*args)) and A < continuum.amplitude_limit(norm.theta0)
    ok = ok and math.isfinite(W)
    return (c, W, True) if ok else (math.nan, math.nan, False)


# ---- one point -------------------------------------------------------------------------------
def _cg_max(norm: Normalized, variant: str) -> float:
    mu = np.linspace(0.0, math.pi, 400)
    return float(np.nanmax(dispersion.group_velocity(mu, norm, variant)[:, 0]))


def _times(speed: float) -> np.ndarray:
    """Profile times: Fig. 3(a)'s, then the drift fits at ``DRIFT_TRAVEL`` squares of travel at
    ``speed`` past the last of them (counted from the peak passing X = 0)."""
    return np.array([*FIT_TIMES, *(FIT_TIMES[-1] + d / speed for d in DRIFT_TRAVEL)])


def chain_length(sol: continuum.Soliton, norm: Normalized, T_last: float) -> int:
    """Squares enough that neither the pulse (10 W past its centre at ``T_last`` after the peak
    passed X = 0) nor the fastest linear wave started by the drive reaches the free end."""
    T_peak = LEAD_WIDTHS * sol.W / sol.c
    front = max(sol.c * T_last + 10.0 * sol.W, _cg_max(norm, sol.variant) * (T_peak + T_last))
    return math.ceil(front + 20.0)


def _fits(X, theta, U, W_guess: float) -> tuple[list[PulseFit], list[PulseFit]]:
    """sech^2 fits of theta at every profile time, tanh fits of U at Fig. 3(a)'s."""
    g = max(W_guess, MIN_WIDTH_GUESS)
    th = []
    for prof in theta:
        f = fit_sech2(X, prof, width_guess=g)
        if not (np.all(np.isfinite(f.errors)) and f.width > 0.1 and f.amplitude > 0):
            raise ValueError(f"no sech^2 pulse (fit amplitude {f.amplitude:.3g}, W {f.width:.3g})")
        th.append(f)
    Uf = [
        fit_front(X, prof, centre_guess=f.centre, width_guess=g)
        for prof, f in zip(U[: len(FIT_TIMES)], th, strict=False)
    ]
    return th, Uf


def _fig3a(times: np.ndarray, th: list[PulseFit], Uf: list[PulseFit]) -> dict[str, float]:
    """c and W as in Fig. 3(a), from the fits at FIT_TIMES."""
    k = len(FIT_TIMES)
    return {
        "c": speed_from_centres(times[:k], [f.centre for f in th[:k]]),
        "W": float(np.mean([f.width for f in th[:k]])),
        "c_U": speed_from_centres(times[:k], [f.centre for f in Uf]),
        "W_U": float(np.mean([f.width for f in Uf])),
        "amplitude": float(np.mean([f.amplitude for f in th[:k]])),
    }


def _drift(th: list[PulseFit]) -> dict[str, float]:
    """Amplitude and width at ``DRIFT_SQUARES`` of fitted travel past the fit at the last of
    FIT_TIMES (linear interpolation between the fits; linear scaling if the last fit is short
    of it) against that fit's."""
    th = th[len(FIT_TIMES) - 1 :]
    travel = np.array([f.centre for f in th]) - th[0].centre
    amp = np.array([f.amplitude for f in th])
    wid = np.array([f.width for f in th])
    if not np.all(np.diff(travel) > 0):
        raise ValueError("the fitted pulse does not move forward")
    if travel[-1] >= DRIFT_SQUARES:
        dA = np.interp(DRIFT_SQUARES, travel, amp) / amp[0] - 1.0
        dW = np.interp(DRIFT_SQUARES, travel, wid) / wid[0] - 1.0
    else:
        scale = DRIFT_SQUARES / travel[-1]
        dA, dW = (amp[-1] / amp[0] - 1.0) * scale, (wid[-1] / wid[0] - 1.0) * scale
    return {"drift_A": float(dA), "drift_W": float(dW), "distance": float(travel[-1])}


def _end_ratio(theta: np.ndarray, amplitude: float) -> float:
    """Largest |theta| on the last 5 squares at the fit times, over the pulse amplitude."""
    return float(np.max(np.abs(theta[:, -5:])) / amplitude)


def chain_timestep(chain: Chain, step_fraction: float = STEP_FRACTION) -> float:
    """The maps' RK4 step for ``chain``: ``step_fraction`` of its stable step ``2 sqrt 2 /
    omega_max`` (:func:`evs.models.chain_fast.stable_timestep`), normalised time."""
    return step_fraction * chain_fast.stable_timestep(chain)


def chain_point(
    A: float,
    norm: Normalized,
    variant: str,
    *,
    method: str = CHAIN_METHOD,
    step_fraction: float = STEP_FRACTION,
    rtol: float = RTOL,
    atol: float = ATOL,
) -> dict[str, float]:
    """The chain of ``variant`` driven by its own soliton of amplitude A (module docstring):
    ``method`` ``"RK4"`` (compiled, at :func:`chain_timestep` of ``step_fraction``, the
    records at the exact profile times), or a ``solve_ivp`` method at ``rtol``, ``atol`` (the
    reference)."""
    sol = continuum.soliton(A, norm, variant)
    times = _times(sol.c)
    T_peak = LEAD_WIDTHS * sol.W / sol.c
    n = chain_length(sol, norm, times[-1])
    chain = Chain(n=n, norm=norm, variant=variant)
    run = {"drive": SolitonMatched.of(sol, T_peak), "T_eval": T_peak + times}
    if method == chain_fast.METHOD:
        res = chain_fast.simulate(
            chain, T_peak + times[-1], timestep=chain_timestep(chain, step_fraction), **run
        )
    else:
        res = chain.simulate(T_peak + times[-1], method=method, rtol=rtol, atol=atol, **run)
    th, Uf = _fits(np.arange(n, dtype=float), res.theta, res.U, sol.W)
    out = _fig3a(times, th, Uf) | _drift(th)
    return out | {"n": float(n), "limits_exceeded": 0.0, "end_ratio": _end_ratio(res.theta, A)}


def sample_scene(A: float, K: float, columns: int, duration_s: float):
    """The free 6-row sample (rows, dofs and lateral edges of ``sample_6x40``) driven at its
    first column by the energy soliton of amplitude A (``soliton_chain``'s drive), K set
    through k_theta."""
    six = load_scene("sample_6x40")
    p = load_scene("soliton_chain").params
    over = {
        "lattice.rows": six.rows,
        "physics.dofs": list(six.physics.dofs),
        "physics.lateral": six.physics.lateral,
        "lattice.columns": int(columns),
        "lattice.k_theta_N_m_rad": float(K * p.k * p.l**2),
        "drive.amplitude_rad": float(A),
        "drive.variant": "energy",
        "run.duration_s": float(duration_s),
        "run.record_rate_hz": SAMPLE_RECORD_HZ,
    }
    return load_scene("soliton_chain", over)


def _sample_run(A: float, K: float, times: np.ndarray, sol, norm):
    """Simulate the sample up to the last of ``times`` and fit row 3 at the nearest records."""
    T_peak = LEAD_WIDTHS * sol.W / sol.c
    n = chain_length(sol, norm, times[-1])
    ts = sample_scene(A, K, 2, 1e-3).params.time_scale
    scene = sample_scene(A, K, n, (T_peak + times[-1] + 2.0) * ts)
    with contextlib.redirect_stderr(io.StringIO()):  # the limits warning: kept in the row
        traj = simulate(scene, model="lattice", method="RK4", timestep=SAMPLE_TIMESTEP)
    T = traj.t / ts - T_peak
    rec = [int(np.argmin(np.abs(T - t))) for t in times]
    limits = traj.meta.get("limits") or {}
    exceeded = bool(limits.get("exceeded")) and limits["t_exceeded"] / ts - T_peak <= times[-1]
    theta = traj.theta[rec, TRACKED_ROW, :]
    U = traj.u[rec, TRACKED_ROW, :] / scene.params.a
    th, Uf = _fits(np.arange(n, dtype=float), theta, U, sol.W)
    return T[rec], th, Uf, n, exceeded, theta


def sample_point(A: float, K: float) -> dict[str, float]:
    """The free 6-row sample on the lattice ODE (compiled RK4), fitted in row 3 (0-based 2) at
    the records nearest the profile times. Its pulse is slower than the continuum's, so a first
    run to the last of FIT_TIMES gives the speed that places the drift fits."""
    norm = sample_scene(A, K, 2, 1e-3).params.normalized()  # K from k_theta, as the lattice's
    sol = continuum.soliton(A, norm, "energy")
    T, th, Uf, *_ = _sample_run(A, K, np.array(FIT_TIMES), sol, norm)
    speed = _fig3a(T, th, Uf)["c"]
    if not speed > 0:
        raise ValueError(f"the fitted pulse does not move forward (c = {speed:.3g})")
    T, th, Uf, n, exceeded, theta = _sample_run(A, K, _times(speed), sol, norm)
    out = _fig3a(T, th, Uf) | _drift(th)
    return out | {
        "n": float(n),
        "limits_exceeded": float(exceeded),
        "end_ratio": _end_ratio(theta, A),
    }


def compute_point(spec: MapSpec, A: float, y: float) -> dict[str, Any]:
    """One CSV row's values (no index/key): the continuum's c and W, the discrete ones (if a
    soliton exists), the status and the wall time."""
    t0 = time.perf_counter()
    norm = norm_at(spec.axis, y)
    c_cont, W_cont, exists = continuum_point(A, norm, spec.variant)
    row: dict[str, Any] = {"A": A, "y": y, "c_cont": c_cont, "W_cont": W_cont}
    if not exists:
        return row | {"status": "no_soliton", "message": "", "wall_s": 0.0}
    try:
        if spec.is_sample:
            out = sample_point(A, y)
        else:
            out = chain_point(A, norm, spec.variant)
        status, message = "ok", ""
    except (ValueError, RuntimeError) as exc:
        out, status, message = {}, "failed", f"{type(exc).__name__}: {exc}"
    return row | out | {"status": status, "message": message, "wall_s": time.perf_counter() - t0}


def _point_task(args: tuple[MapSpec, float, float]) -> dict[str, Any]:
    return compute_point(*args)


# ---- results: one resumable results.csv per map ---------------------------------------------
def map_dir(spec: MapSpec, directory: str | Path | None = None) -> Path:
    """Where a map's results live: ``DIR/<name>-<digest>`` (DIR: ``cache_dir()/maps``)."""
    root = Path(directory) if directory is not None else cache.cache_dir() / "maps"
    return root / f"{spec.name}-{spec.digest()}"


def _point_key(spec: MapSpec, A: float, y: float) -> str:
    """A point's key in results.csv: what is simulated and its (A, y), rounded
    (:func:`evs.mjcf_gen.digest.digest`), so a grid value a few ulps off on another CPU keys
    the same."""
    return digest([spec.kind, spec.variant, spec.axis, A, y])


REPAIR_HINT = (
    "rerun with --repair (python -m evs.analysis.experiments.fig3_discrete; Python: "
    "repair=True) to drop the damaged rows and compute them again"
)


def _done_keys(path: Path, repair: bool = False) -> set[str]:
    """Keys already in results.csv (:func:`evs.analysis.results_file.rows_done`: every row checked;
    a damaged one is an error, or dropped with ``repair``)."""
    rows = rows_done(path, statuses=STATUSES, repair=repair, hint=REPAIR_HINT)
    if rows and rows[0] != list(COLUMNS):
        raise ValueError(f"{path}: not a map's results (its columns differ): remove the file")
    return {r[1] for r in rows[1:]}


def compute(
    spec: MapSpec,
    directory: str | Path | None = None,
    *,
    workers: int | None = 1,
    progress: bool | None = None,
    repair: bool = False,
) -> Map:
    """Compute (or resume) ``spec`` into :func:`map_dir` and return the whole map. ``repair``
    drops the damaged rows of its results.csv (one line on stderr) and computes them again;
    ``workers`` None: one per core.

    Raises:
        ResultsError: a damaged row in results.csv (without ``repair``): the file, the line and
            the column.
        TypeError, ValueError: ``workers`` not an int >= 1.
    """
    d = check_writable_dir(map_dir(spec, directory))
    path = d / "results.csv"
    atomic_write_text(d / "map.json", json.dumps(spec.as_dict(), indent=2) + "\n")
    done = _done_keys(path, repair)
    todo = [(i, a, y) for i, a, y in spec.points() if _point_key(spec, a, y) not in done]
    n = len(spec.points())
    bar = progress_bar(n, spec.name, "point", progress, initial=n - len(todo))
    tasks = [({"index": i, "key": _point_key(spec, a, y)}, (spec, a, y)) for i, a, y in todo]
    try:
        append_rows(path, COLUMNS, backend_for(workers, len(todo)), _point_task, tasks, bar=bar)
    finally:
        bar.close()
    m = load(spec, directory)
    assert m is not None
    return m


def load(spec: MapSpec, directory: str | Path | None = None) -> Map | None:
    """The map from its results.csv under :func:`map_dir`, or None if it is not (completely)
    computed."""
    return read_map(spec, map_dir(spec, directory) / "results.csv")


def read_map(spec: MapSpec, path: str | Path) -> Map | None:
    """The map ``spec`` from a results.csv (its cache, or a copy), or None if the file is
    missing or lacks some of the map's points.

    Raises:
        ResultsError: a damaged row: the file, the line and the column.
    """
    path = Path(path)
    if not path.exists():
        return None
    table = read_results(path, statuses=STATUSES, hint=REPAIR_HINT)
    if not table:
        return None
    keys = [str(k) for k in table["key"]]
    want = [_point_key(spec, a, y) for _, a, y in spec.points()]
    if not set(want) <= set(keys):
        return None
    order = [keys.index(k) for k in want]
    shape = (len(spec.Y), len(spec.A))
    fields = {
        name: np.asarray(col)[order].reshape(shape)
        for name, col in table.items()
        if name not in ("index", "key")
    }
    return Map(spec=spec, fields=fields, source=str(path))


def rekey(spec: MapSpec, path: str | Path) -> int:
    """Rewrite the ``key`` column of a map's results.csv under the current key scheme
    (:func:`evs.analysis.results_file.rekey_rows`, each row's ``A`` and ``y`` checked against the
    point its ``index`` names); the number of keys that changed.

    Raises:
        SweepError: (a ValueError) see :func:`evs.analysis.results_file.rekey_rows`.
    """
    expected = [({"A": a, "y": y}, _point_key(spec, a, y)) for _, a, y in spec.points()]
    return rekey_rows(path, COLUMNS, expected, "point", f"map {spec.name}")


def compute_all(
    specs: Iterable[MapSpec] | None = None,
    directory: str | Path | None = None,
    *,
    workers: int | None = 1,
    progress: bool | None = None,
    say: Callable[[str], None] | None = None,
    repair: bool = False,
) -> dict[str, Map]:
    """Compute (or resume) every map; ``say`` gets one line per map with its wall time;
    ``repair``: see :func:`compute`.

    Raises:
        ResultsError: see :func:`compute`.
    """
    out = {}
    for spec in specs if specs is not None else all_specs():
        t0 = time.perf_counter()
        out[spec.name] = compute(spec, directory, workers=workers, progress=progress, repair=repair)
        if say is not None:
            say(f"{spec.name}: {time.perf_counter() - t0:.1f} s")
    return out


def load_all(
    specs: Iterable[MapSpec] | None = None, directory: str | Path | None = None
) -> dict[str, Map] | None:
    """Every map from its results, or None if any is missing."""
    out = {}
    for spec in specs if specs is not None else all_specs():
        m = load(spec, directory)
        if m is None:
            return None
        out[spec.name] = m
    return out


# ---- a computed map --------------------------------------------------------------------------
@dataclass
class Map:
    """A computed map: every CSV column as an (nY, nA) array (status, message as strings), and
    the results.csv it was read from (``source``)."""

    spec: MapSpec
    fields: dict[str, np.ndarray] = field(repr=False)
    source: str | None = None

    @property
    def A(self) -> np.ndarray:
        return np.asarray(self.spec.A)

    @property
    def Y(self) -> np.ndarray:
        return np.asarray(self.spec.Y)

    def __getitem__(self, name: str) -> np.ndarray:
        return self.fields[name]

    @property
    def exists(self) -> np.ndarray:
        """The continuum soliton exists (so the point was simulated)."""
        return self["status"] != "no_soliton"

    @property
    def ok(self) -> np.ndarray:
        """Simulated and fitted."""
        return self["status"] == "ok"

    @property
    def dev_c(self) -> np.ndarray:
        """``c / c_cont - 1`` (NaN where not fitted)."""
        return np.where(self.ok, self["c"] / self["c_cont"] - 1.0, np.nan)

    @property
    def dev_W(self) -> np.ndarray:
        """``W / W_cont - 1`` (theta fit; NaN where not fitted)."""
        return np.where(self.ok, self["W"] / self["W_cont"] - 1.0, np.nan)

    @property
    def dev_W_U(self) -> np.ndarray:
        """``W_U / W_cont - 1`` (U fit; NaN where not fitted)."""
        return np.where(self.ok, self["W_U"] / self["W_cont"] - 1.0, np.nan)

    @property
    def dev_amp(self) -> np.ndarray:
        """``A' / A - 1``, the fitted rotation amplitude against the drive's (NaN where not
        fitted)."""
        return np.where(self.ok, self["amplitude"] / self["A"] - 1.0, np.nan)

    @property
    def drift(self) -> np.ndarray:
        """``max(|drift_A|, |drift_W|)`` over 100 squares (NaN where not fitted)."""
        return np.where(
            self.ok, np.maximum(np.abs(self["drift_A"]), np.abs(self["drift_W"])), np.nan
        )

    def soliton(self, tol: float = TOL) -> np.ndarray:
        """Fitted, within the rigid squares' contact and strain limits (the sample), and
        amplitude and width drift by at most ``tol`` over 100 squares."""
        with np.errstate(invalid="ignore"):
            small = (np.abs(self["drift_A"]) <= tol) & (np.abs(self["drift_W"]) <= tol)
        return self.ok & small & ~(self["limits_exceeded"] > 0)

    def not_soliton(self, tol: float = TOL) -> np.ndarray:
        """Simulated (the continuum soliton exists) but not a soliton: drift > tol or no fit."""
        return self.exists & ~self.soliton(tol)

    def contour_data(self) -> ContourMap:
        """The fitted c and W on the grid as a continuum
        :class:`~evs.analysis.experiments.fig3_continuum.ContourMap` (NaN where not fitted)."""
        AA, YY = np.meshgrid(self.A, self.Y)
        c = np.where(self.ok, self["c"], np.nan)
        W = np.where(self.ok, self["W"], np.nan)
        return ContourMap(self.spec.axis, AA, YY, c, W, self.exists)
