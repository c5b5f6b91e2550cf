"""Sweeps: a spec of scene overrides x model settings -> one CSV row of metrics per run.

A spec (TOML, or the dict TOML gives)::

    base = "sample_6x40"                 # a shipped scene name, or a path (relative to the spec)
    [model]                              # models.runs.Settings: model, method, timestep, rtol...
    model = "engine"
    [set]                                # overrides for every run (optional)
    "run.duration_ms" = 20.0
    [axes]                               # any scene key, dotted, with its unit suffix
    "drive.u_max_mm" = [3.11, 4.10]      # a list, or a range:
    "drive.v_max_mm_s" = {start = 500.0, stop = 1200.0, num = 8, spacing = "linear"}
    [[runs]]                             # explicit cases (optional), after the product
    "drive.u_max_mm" = 2.0
    "drive.v_max_mm_s" = 300.0
    [[metrics]]                          # analysis.metrics: name and parameters
    name = "maxima"
    squares = [1, 20, 40]
    [output]
    trajectories = false                 # true: DIR/runs/<key>.npz for every run

The runs are the product of the axes (the last axis fastest), then the explicit runs. The whole
spec, every run's scene included, is validated before anything runs.

Output in DIR: ``results.csv`` (a row per run: index, key, the varied keys, the metric columns,
status ok|diverged|error, message, wall_s; :mod:`evs.analysis.results_file`), ``sweep.json``
(the spec, versions, totals) and, if asked, ``runs/<key>.npz``. A rerun skips the runs already
in results.csv (by key: the run's scene hash and model settings), and its results do not depend
on the backend or the number of workers (wall times apart): local worker processes (default,
one per core) or a ``dask.distributed`` scheduler (:mod:`evs.analysis.backends`). A damaged
row is an error naming the file, the line and the column, or with ``repair`` it is dropped and
run again.
"""

from __future__ import annotations

import decimal
import itertools
import json
import math
import signal
import time
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from evs.analysis import metrics
from evs.analysis.backends import backend_for, check_workers
from evs.analysis.results_file import (
    FIXED_COLUMNS,
    TAIL_COLUMNS,
    _cut_torn_line,
    _header,
    append_rows,
    read_results,
    rekey_rows,
    rows_done,
)
from evs.analysis.sweep_error import SweepError
from evs.mjcf_gen.digest import digest
from evs.mjcf_gen.files import atomic_write_text, check_writable_dir, shipped_or_path
from evs.mjcf_gen.scene import Scene, SceneError
from evs.models.engine import DivergenceError
from evs.models.progress import bar as progress_bar
from evs.models.runs import Settings, load_scene, scene_path, simulate
from evs.models.runs import check as check_model
from evs.models.trajectory import versions

SPECS_DIR = Path(__file__).resolve().parent / "sweeps"  # the shipped specs (package data)

SPEC_KEYS = ("base", "model", "set", "axes", "runs", "metrics", "output", "description")
RANGE_KEYS = {"start", "stop", "num", "spacing"}
SPACINGS = ("linear", "log")
SECTIONS = ("lattice", "physics", "drive", "drive_right", "run")


class Interrupted(KeyboardInterrupt):
    """SIGINT or SIGTERM during a sweep (``results``, its results.csv, is consistent). A
    KeyboardInterrupt, as Ctrl-C is: whatever runs the sweep (``evs figure fig4``, ``evs
    reproduce``) unwinds through its cleanup and ``evs`` reports it in one line, exit 128 +
    ``signum``."""

    def __init__(self, signum: int, results: Path | None = None):
        super().__init__(signal.Signals(signum).name)
        self.signum = signum
        self.results = results


# ---- the spec --------------------------------------------------------------------------------
@dataclass(frozen=True)
class Run:
    """One run of a sweep: its place, its varied values, its scene and its key."""

    index: int
    values: dict[str, Any]
    scene: Scene
    key: str


@dataclass
class Spec:
    """A validated sweep spec and its runs."""

    raw: dict[str, Any]
    source: str
    base: Path
    settings: Settings
    varied: list[str]  # the keys that vary (axes, then keys only explicit runs set)
    metrics: list[dict[str, Any]]
    columns: list[str]  # the CSV header
    save_trajectories: bool
    runs: list[Run] = field(default_factory=list)


def _flatten(table: dict[str, Any], where: str) -> dict[str, Any]:
    """``{"drive": {"u_max_mm": x}}`` (TOML's dotted keys) or ``{"drive.u_max_mm": x}`` ->
    ``{"drive.u_max_mm": x}``; a range table is a value, not a section."""
    if not isinstance(table, dict):
        raise SweepError(f"{where} must be a table of dotted scene keys")
    out = {}
    for k, v in table.items():
        if "." not in k and k in SECTIONS and isinstance(v, dict) and not set(v) <= RANGE_KEYS:
            out |= {f"{k}.{kk}": vv for kk, vv in v.items()}
        elif "." in k:
            out[k] = v
        else:
            raise SweepError(
                f"{where}: {k!r} is not a dotted scene key: allowed section.key with section "
                f"{', '.join(SECTIONS)}"
            )
    return out


def _axis_values(key: str, value: Any) -> list[Any]:
    where = f"axes.{key}"
    if isinstance(value, list):
        if not value:
            raise SweepError(f"{where}: an empty list: allowed at least one value")
        return value
    if not isinstance(value, dict):
        raise SweepError(f"{where}: {value!r}: allowed a list or {{start, stop, num, spacing}}")
    unknown = sorted(set(value) - RANGE_KEYS)
    if unknown:
        raise SweepError(f"{where}.{unknown[0]}: unknown key: allowed start, stop, num, spacing")
    missing = [k for k in ("start", "stop", "num") if k not in value]
    if missing:
        raise SweepError(f"{where}.{missing[0]}: is missing")
    start, stop, num = value["start"], value["stop"], value["num"]
    spacing = value.get("spacing", "linear")
    if not (isinstance(num, int) and not isinstance(num, bool) and num >= 1):
        raise SweepError(f"{where}.num: {num!r} is out of range: allowed an integer >= 1")
    for name, x in (("start", start), ("stop", stop)):
        if not (isinstance(x, int | float) and not isinstance(x, bool) and math.isfinite(x)):
            raise SweepError(f"{where}.{name}: {x!r} is not a finite number")
    if spacing not in SPACINGS:
        raise SweepError(f"{where}.spacing: {spacing!r} is not allowed: allowed linear, log")
    if spacing == "log" and (start <= 0 or stop <= 0):
        raise SweepError(f"{where}: spacing = 'log' needs start > 0 and stop > 0")
    return spaced(start, stop, num, spacing)


def spaced(start: float, stop: float, num: int, spacing: str = "linear") -> list[float]:
    """``num`` values from ``start`` to ``stop`` (both included, exactly), the same bits on
    every machine: ``linear`` is ``np.linspace`` (a product and a sum per value, which IEEE 754
    rounds the same on every CPU); ``log`` is ``start * (stop/start)**(k/(num-1))`` computed in
    :mod:`decimal` (software arithmetic, 50 digits) from the numbers as written (their
    ``repr``) and rounded once to a float, where ``np.geomspace`` takes the CPU's SIMD ``log``
    and ``power`` and differs by a few ulps between machines.

    Raises:
        TypeError: ``start`` or ``stop`` is not a number, or ``num`` not an integer.
        ValueError: a non-finite ``start`` or ``stop``, ``num < 1``, another ``spacing``, or
            ``log`` with ``start <= 0`` or ``stop <= 0``.
    """
    for name, x in (("start", start), ("stop", stop)):
        if isinstance(x, bool) or not isinstance(x, int | float | np.integer | np.floating):
            raise TypeError(f"spaced: {name} = {x!r}: allowed a number")
        if not math.isfinite(x):
            raise ValueError(f"spaced: {name} = {x!r}: allowed a finite number")
    if isinstance(num, bool) or not isinstance(num, int | np.integer):
        raise TypeError(f"spaced: num = {num!r}: allowed an integer >= 1")
    if num < 1:
        raise ValueError(f"spaced: num = {num!r}: allowed an integer >= 1")
    if spacing not in SPACINGS:
        raise ValueError(f"spaced: spacing = {spacing!r}: allowed {', '.join(SPACINGS)}")
    if spacing == "linear":
        return [float(x) for x in np.linspace(float(start), float(stop), int(num))]
    if start <= 0 or stop <= 0:
        raise ValueError(f"spaced: start = {start!r}, stop = {stop!r}: 'log' needs both > 0")
    if num == 1:
        return [float(start)]
    with decimal.localcontext(decimal.Context(prec=50)):
        lo, hi = decimal.Decimal(repr(float(start))), decimal.Decimal(repr(float(stop)))
        ratio = hi / lo
        inner = [float(lo * ratio ** (decimal.Decimal(k) / (num - 1))) for k in range(1, num - 1)]
    return [float(start), *inner, float(stop)]


def run_key(scene: Scene, settings: Settings) -> str:
    """A run's key: its scene's content hash and its model settings, their floats rounded
    (:func:`evs.mjcf_gen.digest.digest`): the same on every machine."""
    return digest([scene.content_hash(), settings.as_dict()])


def shipped_specs() -> list[Path]:
    """The sweep specs the project ships (``analysis/sweeps/*.toml``, installed with the
    package), sorted by name."""
    return sorted(SPECS_DIR.glob("*.toml"))


def spec_path(name_or_path: str | Path) -> Path:
    """A sweep spec file: an existing path as given, else the shipped spec of that name
    (``impacts_lattice``).

    Raises:
        SweepError: neither a file nor a shipped spec's name (the names are listed).
    """
    path = shipped_or_path(name_or_path, SPECS_DIR)
    if path is not None:
        return path
    names = ", ".join(s.stem for s in shipped_specs())
    raise SweepError(
        f"{str(name_or_path)!r}: no such sweep spec file or shipped spec: allowed {names}"
    )


def load_spec(
    spec: str | Path | dict[str, Any], *, source: str | None = None, force: bool = False
) -> Spec:
    """Read (if a path or a shipped spec's name, :func:`spec_path`) and validate a sweep spec,
    building every run's scene. ``force`` (``evs sweep --force``, or ``force = true`` in
    ``[model]``) runs scenes estimated above the build-time or memory limits
    (:func:`evs.models.runs.cost`).

    Raises:
        SweepError: (a ValueError) no such spec, not TOML, or a bad key, value or scene.
    """
    if isinstance(spec, str | Path):
        path = spec_path(spec)
        try:
            raw = tomllib.loads(path.read_text(encoding="utf-8"))
        except FileNotFoundError:
            raise SweepError(f"{path}: no such sweep spec") from None
        except tomllib.TOMLDecodeError as exc:
            raise SweepError(f"{path}: not valid TOML: {exc}") from None
        source, root = str(path), path.parent
    else:
        raw, source, root = spec, source or "<sweep>", Path(".")
    try:
        return _validate(raw, source, root, force)
    except (SceneError, ValueError, TypeError) as exc:  # a value of the wrong type is bad input
        msg = str(exc)
        raise SweepError(msg if msg.startswith(source) else f"{source}: {msg}") from None


def _validate(raw: dict[str, Any], source: str, root: Path, force: bool = False) -> Spec:
    unknown = sorted(set(raw) - set(SPEC_KEYS))
    if unknown:
        raise SweepError(f"{unknown[0]!r}: unknown key: allowed {', '.join(SPEC_KEYS)}")
    if "base" not in raw:
        raise SweepError("base: is missing (a shipped scene name or a scene path)")
    base_text = str(raw["base"])
    base = root / base_text if (root / base_text).is_file() else Path(base_text)
    base = scene_path(base)
    model = raw.get("model", {})
    if not isinstance(model, dict):
        raise SweepError("[model] must be a table of settings (model, method, timestep, ...)")
    settings = Settings.from_dict(model | ({"force": True} if force else {}))
    fixed = _flatten(raw.get("set", {}), "[set]")
    axes = _flatten(raw.get("axes", {}), "[axes]")
    values = {k: _axis_values(k, v) for k, v in axes.items()}
    explicit = raw.get("runs", [])
    if not isinstance(explicit, list) or not all(isinstance(r, dict) for r in explicit):
        raise SweepError("[[runs]] must be an array of tables of dotted scene keys")
    explicit = [_flatten(r, f"runs[{n}]") for n, r in enumerate(explicit)]
    if not values and not explicit:
        raise SweepError("nothing to run: give [axes] or [[runs]]")
    varied = list(values) + sorted({k for r in explicit for k in r} - set(values))
    mspecs = raw.get("metrics", [])
    if not isinstance(mspecs, list) or not mspecs:
        raise SweepError("[[metrics]]: give at least one metric (name and parameters)")
    mspecs = [m if isinstance(m, dict) else {"name": m} for m in mspecs]
    output = raw.get("output", {})
    if not isinstance(output, dict) or set(output) - {"trajectories"}:
        raise SweepError("[output]: allowed key trajectories (bool)")
    save = output.get("trajectories", False)
    if not isinstance(save, bool):
        raise SweepError(f"output.trajectories: {save!r} is not a bool")
    base_scene = load_scene(base, fixed)
    for m in mspecs:
        metrics.check(m, base_scene)
    mcols = [c for m in mspecs for c in metrics.columns(m)]
    dup = sorted({c for c in mcols if mcols.count(c) > 1})
    if dup:
        raise SweepError(f"metrics: column {dup[0]!r} twice: give each metric once")
    spec = Spec(
        raw=raw,
        source=source,
        base=base,
        settings=settings,
        varied=varied,
        metrics=mspecs,
        columns=[*FIXED_COLUMNS, *varied, *mcols, *TAIL_COLUMNS],
        save_trajectories=save,
    )
    product = (
        [dict(zip(values, combo, strict=True)) for combo in itertools.product(*values.values())]
        if values
        else []  # (the product of no axes would be one run of the base scene)
    )
    for index, over in enumerate([*product, *explicit]):
        try:
            scene = base_scene.with_overrides(over) if over else base_scene
        except SceneError as exc:
            shown = ", ".join(f"{k} = {v!r}" for k, v in over.items())
            raise SweepError(f"run {index} ({shown}): {exc}") from None
        try:
            check_model(scene, settings)
        except ValueError as exc:
            raise SweepError(f"run {index}: {exc}") from None
        for m in mspecs:
            metrics.check(m, scene)
        spec.runs.append(Run(index, over, scene, run_key(scene, settings)))
    keys = [r.key for r in spec.runs]
    if len(set(keys)) != len(keys):
        raise SweepError("two runs are the same scene and settings: make every run different")
    return spec


# ---- one run (in a worker) -----------------------------------------------------------------
def run_one(task: tuple[Run, Settings, list[dict[str, Any]], str | None]) -> dict[str, Any]:
    """Simulate one run and compute its metrics: the CSV row's values (no index/key)."""
    run, settings, mspecs, traj_path = task
    t0 = time.perf_counter()
    out: dict[str, Any] = {}
    status, message = "ok", ""
    try:
        traj = simulate(run.scene, settings=settings)
        if traj_path is not None:
            traj.save(traj_path)
        for m in mspecs:
            out |= metrics.compute(m, traj, run.scene)
    except DivergenceError as exc:
        status, message = "diverged", str(exc)
    except Exception as exc:  # recorded in the row; the sweep goes on
        status, message = "error", f"{type(exc).__name__}: {exc}"
    return out | {"status": status, "message": message, "wall_s": time.perf_counter() - t0}


# ---- the driver --------------------------------------------------------------------------------
@dataclass
class Result:
    """A sweep's outcome: the output directory, the counts, and the results table."""

    out: Path
    total: int
    done: int  # runs done by this call (the rest were in results.csv already)
    ok: int  # of all runs in results.csv
    failed: int  # diverged or error, of all runs
    wall_s: float
    table: dict[str, np.ndarray]

    @property
    def runs_per_s(self) -> float:
        return self.done / self.wall_s if self.wall_s > 0 else math.nan


def run_sweep(
    spec: str | Path | dict[str, Any] | Spec,
    out: str | Path,
    *,
    workers: int | None = None,
    scheduler: str | None = None,
    progress: bool | None = None,
    repair: bool = False,
) -> Result:
    """Run (or resume) a sweep into ``out``; see the module docstring.

    Args:
        spec: a spec file, its dict, or a validated :class:`Spec`.
        out: the output directory (created).
        workers: local worker processes (default: one per core; 1 runs in this process), no
            more than the runs to do; more than the cores: one line on stderr.
        scheduler: a ``dask.distributed`` scheduler address; then ``workers`` is ignored.
        progress: a progress bar (default: when stderr is a terminal).
        repair: drop the damaged rows of an existing results.csv (one line on stderr), so that
            their runs are run again; without it a damaged row is an error.

    Raises:
        SweepError: a bad spec or output directory, before anything runs.
        ResultsError: a damaged row in an existing results.csv (without ``repair``).
        TypeError, ValueError: ``workers`` not an int >= 1.
        Interrupted: on SIGINT/SIGTERM, after the workers are stopped and partial files removed.
    """
    check_workers(workers)
    spec = spec if isinstance(spec, Spec) else load_spec(spec)
    out = _output_dir(out)
    csv_path = out / "results.csv"
    done_keys = _existing(csv_path, spec.columns, [r.key for r in spec.runs], repair)
    todo = [r for r in spec.runs if r.key not in done_keys]
    runs_dir = out / "runs"
    if spec.save_trajectories:
        runs_dir.mkdir(exist_ok=True)
    backend = backend_for(workers, len(todo), scheduler)
    _write_json(out, spec, backend, None)
    counts = {"ok": 0, "diverged": 0, "error": 0}
    t0 = time.perf_counter()
    bar = progress_bar(len(spec.runs), "sweep", "run", progress, initial=len(spec.runs) - len(todo))

    def count(row: dict[str, Any]) -> None:
        counts[row["status"]] += 1
        bar.set_postfix(failed=counts["diverged"] + counts["error"], refresh=False)

    old = {s: signal.getsignal(s) for s in (signal.SIGINT, signal.SIGTERM)}

    def stop(signum, _frame):
        raise Interrupted(signum, csv_path)

    for s in old:
        signal.signal(s, stop)
    tasks = []
    for run in todo:
        traj = str(runs_dir / f"{run.key}.npz") if spec.save_trajectories else None
        cells = {"index": run.index, "key": run.key, **run.values}
        tasks.append((cells, (run, spec.settings, spec.metrics, traj)))
    try:
        append_rows(csv_path, spec.columns, backend, run_one, tasks, bar=bar, on_row=count)
    except BaseException:
        _remove_partial(runs_dir)
        raise
    finally:
        for s, h in old.items():
            signal.signal(s, h)
        bar.close()
    wall = time.perf_counter() - t0
    table = read_results(csv_path)
    n_ok = int(np.sum(table["status"] == "ok")) if table else 0
    result = Result(
        out=out,
        total=len(spec.runs),
        done=len(todo),
        ok=n_ok,
        failed=len(spec.runs) - n_ok,
        wall_s=wall,
        table=table,
    )
    _write_json(out, spec, backend, (result, counts))
    return result


def _existing(path: Path, header: list[str], spec_keys: list[str], repair: bool) -> set[str]:
    """Keys already in results.csv (:func:`rows_done`), checked against the spec."""
    _cut_torn_line(path)
    if _header(path) not in (None, header):
        raise SweepError(
            f"{path} holds the results of another spec (its columns differ): use another --out "
            "or remove the file"
        )
    rows = rows_done(path, repair=repair)
    if not rows:
        return set()
    keys = {r[1] for r in rows[1:]}
    foreign = keys - set(spec_keys)
    if foreign:
        raise SweepError(
            f"{path} holds runs that are not in this spec (e.g. key {sorted(foreign)[0]}): use "
            "another --out or remove the file"
        )
    return keys


def rekey(spec: str | Path | dict[str, Any] | Spec, path: str | Path) -> int:
    """Rewrite the ``key`` column of a sweep's results.csv under the current key scheme
    (:func:`rekey_rows`, each row checked against the run its ``index`` names); the number of
    keys that changed.

    Raises:
        SweepError: see :func:`rekey_rows`.
    """
    spec = spec if isinstance(spec, Spec) else load_spec(spec)
    expected = [({k: r.values.get(k, "") for k in spec.varied}, r.key) for r in spec.runs]
    return rekey_rows(path, spec.columns, expected, "run", spec.source)


def _output_dir(out: str | Path) -> Path:
    try:
        return check_writable_dir(out)
    except ValueError as exc:
        raise SweepError(f"--out: {exc}") from None


def _remove_partial(runs_dir: Path) -> None:
    """Remove the temporary files of trajectories being written when the sweep stopped."""
    if runs_dir.is_dir():
        for p in runs_dir.glob(".*"):
            p.unlink(missing_ok=True)


def _write_json(out: Path, spec: Spec, backend, finished) -> None:
    info: dict[str, Any] = {
        "spec": spec.raw,
        "source": spec.source,
        "base": str(spec.base),
        "settings": spec.settings.as_dict(),
        "columns": spec.columns,
        "runs": len(spec.runs),
        "backend": type(backend).__name__.strip("_").lower(),
        "workers": backend.workers,
        "versions": versions(),
        "finished": finished is not None,
    }
    if finished is not None:
        result, counts = finished
        info["totals"] = {
            "done_now": result.done,
            "skipped": result.total - result.done,
            **counts,
            "wall_s": result.wall_s,
            "runs_per_s": result.runs_per_s,
        }
    atomic_write_text(out / "sweep.json", json.dumps(info, indent=2, default=str) + "\n")
