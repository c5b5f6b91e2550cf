"""Fig. 3(b)-(d) and S5 from the discrete model: c and W over (A, K), (A, theta0), (A, alpha)
by direct simulation, against the continuum formulas (9)-(11) the paper's maps come from.

The grid (:data:`CONTOUR_RANGES`, :data:`A_RANGE`: the paper's maps,
:func:`evs.analysis.experiments.fig3_continuum.contour_data`, and these), the maps
(:class:`MapSpec`: the chain's 2 x 3 maps, the paper's cut, the free 6-row sample's map), each
point's row (:func:`compute_point`; the method is :mod:`evs.analysis.procedures.map_points`),
and a computed map (:class:`Map`) with what makes a point a soliton (:meth:`Map.soliton`: a
fit whose amplitude and width drift by at most ``TOL`` = 1% over 100 squares, and for the
sample within the squares' contact and strain limits).

Results are kept as one ``results.csv`` per map (a row per point, written as each point is
done, so an interrupted computation resumes where it stopped) under
``cache_dir()/maps/<name>-<digest>``, with its ``map.json``. The digest covers the map's grid
and settings and the VERSION of this procedure and of those it runs
(:func:`evs.analysis.cache.procedure_key`); the code digest of what it runs is stored in
map.json and checked on load (:func:`evs.analysis.cache.check_procedure`: a change is one line
on stderr, and the map is used). What the maps show, their tables and figures, are the
experiments ``fig3_discrete``, ``fig3_discrete_cut`` and ``fig3_sample``
(:mod:`evs.analysis.experiments`), which get their result through :func:`result_of`.
"""

from __future__ import annotations

import dataclasses
import json
import time
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal, TypeVar, overload

import numpy as np

from evs.analysis import cache
from evs.analysis.backends import backend_for
from evs.analysis.procedures import map_points
from evs.analysis.procedures.discrete_soliton import LEAD_WIDTHS
from evs.analysis.procedures.map_points import (
    CHAIN_METHOD,
    DRIFT_SQUARES,
    DRIFT_TRAVEL,
    FIT_TIMES,
    MIN_WIDTH_GUESS,
    SAMPLE_RECORD_HZ,
    SAMPLE_TIMESTEP,
    STEP_FRACTION,
)
from evs.analysis.results_file import append_rows, read_results, rekey_rows, rows_done
from evs.analysis.sweep import spaced
from evs.mjcf_gen.digest import digest
from evs.mjcf_gen.files import atomic_write_text, check_writable_dir
from evs.mjcf_gen.params import normalized_preset
from evs.models.chain import COMPARED
from evs.models.progress import bar as progress_bar

# This procedure's version (evs.analysis.cache, "procedures"): bump it when a change here (the
# grid, a map's row) changes a map's values; the cached maps are then recomputed. The method of a
# point has its own (map_points.VERSION), and the maps' key holds both.
VERSION = 1
AXES = ("K", "theta0", "alpha")
VARIANTS = COMPARED  # the chain's variants compared, printed first (the paper's maps)
# the grid of the paper's maps (Fig. 3(b)-(d), S5) and of the discrete ones
CONTOUR_RANGES = {
    "theta0": (np.radians(5.0), np.radians(40.0)),
    "K": (0.0, 0.4),
    "alpha": (0.5, 3.0),
}
A_RANGE = (0.005, 0.33)
N_GRID = 20  # points per axis of the chain maps
SAMPLE_GRID = 6  # points per axis of the sample's (A, K) map
SAMPLE_K_RANGE = (0.02, 0.4)  # k_theta > 0 in a scene: the sample's K starts above 0
PAPER_CUT = 25  # amplitudes of the 1-D cut at the paper's parameters
TOL = 0.01  # a soliton's largest drift of amplitude and width over DRIFT_SQUARES (Map.soliton)

STATUSES = ("ok", "failed", "no_soliton")
CHAIN, SAMPLE = "chain", "sample"  # MapSpec.kind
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


# ---- the grid --------------------------------------------------------------------------------
@dataclass(frozen=True)
class ContourMap:
    """c and W of (9)-(11) on the (A, axis) grid (``A``, ``Y``: meshgrids; ``Y`` in rad for
    theta0); ``exists`` is False where no soliton exists (c and W NaN there)."""

    axis: str
    A: np.ndarray
    Y: np.ndarray
    c: np.ndarray
    W: np.ndarray
    exists: np.ndarray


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
        """The map's inputs: its fields, and the settings of the method that its points use
        (map.json holds these and :func:`evs.analysis.cache.procedure_stamp`)."""
        d = dataclasses.asdict(self)
        d = {("model" if k == "kind" else k): v for k, v in d.items()}  # map.json's spelling
        return d | {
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
        """12 hex digits of the grid and the settings (:meth:`as_dict`) and of this procedure's
        VERSION and those of the procedures it runs (:func:`evs.analysis.cache.procedure_key`;
        the code is not in it: :func:`map_dir`), the floats rounded
        (:func:`evs.mjcf_gen.digest.digest`): the same on every machine."""
        return cache.procedure_key(__name__, self.as_dict(), length=12)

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


def compute_point(spec: MapSpec, A: float, y: float) -> dict[str, Any]:
    """One CSV row's values (no index/key): the continuum's c and W, the discrete ones (if a
    soliton exists), the status and the wall time."""
    t0 = time.perf_counter()
    norm = map_points.norm_at(spec.axis, y)
    c_cont, W_cont, exists = map_points.continuum_point(A, norm, spec.variant)
    row: dict[str, Any] = {"A": A, "y": y, "c_cont": c_cont, "W_cont": W_cont}
    if not exists:
        return row | {"status": "no_soliton", "message": "", "wall_s": 0.0}
    try:
        if spec.is_sample:
            out = map_points.sample_point(A, y)
        else:
            out = map_points.chain_point(A, norm, spec.variant)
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
    ``workers`` None: one per core. A map computed by other code (its map.json's code digest)
    is used and resumed, with one line on stderr (:func:`evs.analysis.cache.check_procedure`).

    Raises:
        ResultsError: a damaged row in results.csv (without ``repair``): the file, the line and
            the column.
        TypeError, ValueError: ``workers`` not an int >= 1.
    """
    d = check_writable_dir(map_dir(spec, directory))
    path = d / "results.csv"
    _check_code(d)
    # the current code's stamp: after one line about a changed digest, the entry is this code's
    stamp = spec.as_dict() | cache.procedure_stamp(__name__)
    atomic_write_text(d / "map.json", json.dumps(stamp, indent=2) + "\n")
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


def _check_code(d: Path) -> None:
    """The second check of a map kept in ``d``: the code digest in its map.json against the
    current code's (:func:`evs.analysis.cache.check_procedure`); nothing if it holds no
    results yet."""
    if not (d / "results.csv").exists():
        return
    try:
        stored = json.loads((d / "map.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):  # missing or damaged: its code is not known
        stored = None
    cache.check_procedure(stored, __name__, d)


def load(spec: MapSpec, directory: str | Path | None = None) -> Map | None:
    """The map from its results.csv under :func:`map_dir`, or None if it is not (completely)
    computed. A map computed by other code is used, with one line on stderr
    (:func:`evs.analysis.cache.check_procedure`)."""
    d = map_dir(spec, directory)
    m = read_map(spec, d / "results.csv")
    if m is not None:
        _check_code(d)
    return m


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


R = TypeVar("R")


@overload
def result_of(
    specs: Sequence[MapSpec], result: Callable[[dict[str, Map]], R], *, compute: Literal[True]
) -> R: ...
@overload
def result_of(
    specs: Sequence[MapSpec], result: Callable[[dict[str, Map]], R], *, compute: Literal[False]
) -> R | None: ...
def result_of(
    specs: Sequence[MapSpec], result: Callable[[dict[str, Map]], R], *, compute: bool
) -> R | None:
    """An experiment's Result from its maps, ``result(name -> map)``: with ``compute``, the
    maps computed into the cache where missing, one worker per core (a damaged row of a
    results.csv dropped, one line on stderr, and computed again: the experiment's
    ``compute()``); without, read from the cache only, None if any is missing (its
    ``cached()``).

    Raises:
        ResultsError: see :func:`compute` (a damaged row, read without ``compute``).
    """
    if compute:
        return result(compute_all(specs, workers=None, repair=True))
    loaded = load_all(specs)
    return None if loaded is None else result(loaded)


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
        """The fitted c and W on the grid as a :class:`ContourMap`, as the continuum's (NaN
        where not fitted)."""
        AA, YY = np.meshgrid(self.A, self.Y)
        c = np.where(self.ok, self["c"], np.nan)
        W = np.where(self.ok, self["W"], np.nan)
        return ContourMap(self.spec.axis, AA, YY, c, W, self.exists)
