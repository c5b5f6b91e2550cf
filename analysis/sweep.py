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
status ok|diverged|error, message, wall_s), ``sweep.json`` (the spec, versions, totals) and,
if asked, ``runs/<key>.npz``. Rows are written in run order as soon as every earlier run is
done, each in one write, so the file is always a consistent prefix of the sweep: a rerun skips
the runs already there (by key: the run's scene hash and model settings), and its results do
not depend on the backend or the number of workers (wall times apart). Every row read is checked
(:func:`check_rows`): a damaged one is an error naming the file, the line and the column, or
with ``repair`` it is dropped and run again (the file is put back in run order at the end).

Backends: local worker processes (default, one per core) or a ``dask.distributed`` scheduler
(``scheduler="tcp://HOST:PORT"``). Each worker keeps its compiled structures between runs
(``evs.models.engine``), so runs that differ only in the drive or model fields do not recompile.
"""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import csv
import ctypes
import decimal
import io
import itertools
import json
import math
import multiprocessing
import os
import re
import signal
import sys
import time
import tomllib
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from evs.analysis import metrics
from evs.mjcf_gen.digest import canonical, digest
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
SECTIONS = ("lattice", "physics", "drive", "run")
FIXED_COLUMNS = ("index", "key")
TAIL_COLUMNS = ("status", "message", "wall_s")
STATUSES = ("ok", "diverged", "error")  # a sweep row's status
REPAIR_HINT = (
    "rerun with --repair (Python: repair=True) to drop the damaged rows and run them again"
)


class SweepError(ValueError):
    """A sweep spec that cannot run, with the key that makes it so."""


class ResultsError(ValueError):
    """A damaged row of a results file: one line naming the file, the line and the column."""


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


# ---- backends --------------------------------------------------------------------------------
class _Local:
    """Worker processes on this machine (forked: they start with the modules imported)."""

    def __init__(self, workers: int):
        self.workers = workers
        ctx = multiprocessing.get_context("fork" if os.name == "posix" else "spawn")
        self.pool = cf.ProcessPoolExecutor(
            max_workers=workers,
            mp_context=ctx,
            initializer=_worker_signals,
            initargs=(os.getpid(),),
        )

    def submit(self, fn: Callable, arg: Any):
        # the first submit forks the workers: a signal then would reach the driver inside an
        # at-fork hook, which swallows the exception (the sweep ran on), so it waits until
        # after (the workers unblock it for themselves: _worker_signals)
        with _signals_blocked():
            return self.pool.submit(fn, arg)

    def wait(self, futures: set) -> set:
        done, _ = cf.wait(futures, return_when=cf.FIRST_COMPLETED)
        return done

    def close(self, *, cancel: bool = False) -> None:
        if cancel:
            for p in list(getattr(self.pool, "_processes", {}).values()):
                p.terminate()
        self.pool.shutdown(wait=not cancel, cancel_futures=cancel)


_STOP_SIGNALS = {signal.SIGINT, signal.SIGTERM}


@contextlib.contextmanager
def _signals_blocked() -> Iterator[None]:
    """SIGINT and SIGTERM held back (delivered on leaving) in this thread, and in any process
    it forks, until that process unblocks them."""
    if not hasattr(signal, "pthread_sigmask"):
        yield
        return
    old = signal.pthread_sigmask(signal.SIG_BLOCK, _STOP_SIGNALS)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, old)


def _worker_signals(parent: int) -> None:
    """Workers leave SIGINT to the driver (a Ctrl-C reaches the whole process group) and die
    plainly on SIGTERM: the driver stops them and keeps results.csv consistent. They die with
    the driver too (:func:`die_with_parent`)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    if hasattr(signal, "pthread_sigmask"):  # (forked with them blocked: _Local.submit)
        signal.pthread_sigmask(signal.SIG_UNBLOCK, _STOP_SIGNALS)
    die_with_parent(parent)


PR_SET_PDEATHSIG = 1  # <linux/prctl.h>


def die_with_parent(parent: int) -> None:
    """Have this (worker) process killed when ``parent``, the process that started it, dies,
    even by SIGKILL: on Linux the kernel sends it SIGKILL then (``prctl(PR_SET_PDEATHSIG)``).
    Elsewhere nothing is set. A worker pool's initializer: otherwise a killed driver leaves its
    idle workers behind, holding its pipes open."""
    if not sys.platform.startswith("linux"):
        return
    libc = ctypes.CDLL(None, use_errno=True)
    if libc.prctl(PR_SET_PDEATHSIG, int(signal.SIGKILL), 0, 0, 0) != 0:
        return  # (not allowed here: the worker lives on, as it would without)
    if os.getppid() != parent:  # the parent died before prctl: no signal will come
        os._exit(1)


class _Serial:
    """One worker: the runs in this process, in order (no pickling; easiest to debug)."""

    workers = 1

    def submit(self, fn: Callable, arg: Any):
        f: cf.Future = cf.Future()
        f.set_result(fn(arg))
        return f

    def wait(self, futures: set) -> set:
        return set(futures)

    def close(self, *, cancel: bool = False) -> None:
        pass


class _Dask:
    """A running ``dask.distributed`` scheduler (any cluster: local, SSH, dask-jobqueue...)."""

    def __init__(self, address: str):
        from distributed import Client

        try:
            self.client = Client(address, timeout="10s")
        except OSError as exc:
            raise SweepError(f"--scheduler {address!r}: cannot connect ({exc})") from None
        self.workers = max(1, sum(self.client.nthreads().values()))

    def submit(self, fn: Callable, arg: Any):
        return self.client.submit(fn, arg, pure=False)

    def wait(self, futures: set) -> set:
        from distributed import wait

        return set(wait(list(futures), return_when="FIRST_COMPLETED").done)

    def close(self, *, cancel: bool = False) -> None:
        self.client.close()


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


def read_results(
    path: str | Path, *, statuses: tuple[str, ...] = STATUSES, hint: str = ""
) -> dict[str, np.ndarray]:
    """``results.csv`` as columns: numbers as float arrays, status/message/key as strings (and a
    scene-key column as strings unless all of it is numbers). Every row is checked first
    (:func:`check_rows`); ``statuses`` are the allowed statuses (a map's differ). A torn last
    line (a row being written) is left out, and the file is not changed.

    Raises:
        ResultsError: a damaged row: the file, the line and the column, then ``hint``.
    """
    path = Path(path)
    with open(path, newline="", encoding="utf-8", errors="replace") as fh:  # (bad bytes: a
        text = fh.read()  # damaged row, named below)
    # a torn last line is the row a running (or killed) sweep is writing: not read, and the
    # file is left as it is (the sweep's rerun cuts it)
    records = _records(text[: text.rfind("\n") + 1] if not text.endswith("\n") else text)
    _raise_first(path, check_rows(records, statuses), hint)
    if len(records) < 2:
        return {}
    header, rows = records[0][1], [r for _, r in records[1:]]
    out = {}
    for n, name in enumerate(header):
        col = [r[n] for r in rows]
        try:
            out[name] = np.array([float(x) if x != "" else math.nan for x in col])
        except ValueError:
            out[name] = np.array(col)
    return out


def rows_done(
    path: Path,
    *,
    statuses: tuple[str, ...] = STATUSES,
    repair: bool = False,
    hint: str = REPAIR_HINT,
) -> list[list[str]]:
    """The rows of a results.csv written one row per write (none if it does not exist), header
    first. A torn last line (a kill mid-write) is cut off the file first. Every other row is
    checked (:func:`check_rows`): a damaged one is an error, or with ``repair`` it is dropped
    from the file (the others kept, in order), so that its run is run again, and one line on
    stderr says so.

    Raises:
        ResultsError: a damaged row (without ``repair``): the file, the line and the column,
            then ``hint``.
    """
    data = _cut_torn_line(path)
    if data is None:
        return []
    records = _records(data.decode("utf-8", errors="replace"))
    damaged = check_rows(records, statuses)
    if damaged and (not repair or damaged[0][0] == 1):  # (a damaged header: nothing to keep)
        _raise_first(path, damaged, hint if damaged[0][0] != 1 else "remove the file")
    if damaged:
        bad = {line for line, _ in damaged}
        records = [(line, r) for line, r in records if line not in bad]
        atomic_write_text(path, "".join(_csv_line(r) for _, r in records))
        line, why = damaged[0]
        more = f" (and {len(damaged) - 1} more)" if len(damaged) > 1 else ""
        print(
            f"{path}: line {line}, {why}{more}: dropped {len(damaged)} damaged "
            f"row{'s' if len(damaged) > 1 else ''}, to be run again",
            file=sys.stderr,
        )
    return [r for _, r in records]


def _cut_torn_line(path: Path) -> bytes | None:
    """The bytes of ``path`` (None if it does not exist), a torn last line cut off the file."""
    if not path.exists():
        return None
    data = path.read_bytes()
    if data and not data.endswith(b"\n"):
        data = data[: data.rfind(b"\n") + 1]
        path.write_bytes(data)
    return data


_INDEX = re.compile(r"[0-9]+")
_KEY = re.compile(r"[0-9a-f]+")


def check_rows(
    records: list[tuple[int, list[str]]], statuses: tuple[str, ...] = STATUSES
) -> list[tuple[int, str]]:
    """The damaged rows of a results file: ``(line, what is wrong, naming the column)``.

    ``records`` are (line, cells) with the header first (:func:`_records`). The header starts
    with index, key and ends with status, message, wall_s. In every row: as many cells as the
    header; ``index`` a whole number; ``key`` hexadecimal, and no key twice; ``status`` one of
    ``statuses``; ``wall_s`` a number; a scene key column (a dotted name: ``drive.u_max_mm``) as
    written; every other (metric) column a number, ``nan`` or empty."""
    if not records:
        return []
    line, header = records[0]
    n_fixed, n_tail = len(FIXED_COLUMNS), len(TAIL_COLUMNS)
    if (
        len(header) < n_fixed + n_tail
        or tuple(header[:n_fixed]) != FIXED_COLUMNS
        or tuple(header[-n_tail:]) != TAIL_COLUMNS
    ):
        return [
            (line, "the header: not a results header (index, key, ..., status, message, wall_s)")
        ]
    seen: dict[str, int] = {}
    damaged = []
    for line, row in records[1:]:
        why = _row_problem(header, row, statuses)
        if why is None:
            key = row[1]
            if key in seen:
                why = f"column 'key': {key!r} is on line {seen[key]} already"
            else:
                seen[key] = line
        if why is not None:
            damaged.append((line, why))
    return damaged


def _row_problem(header: list[str], row: list[str], statuses: tuple[str, ...]) -> str | None:
    if len(row) < len(header):
        return f"column {header[len(row)]!r}: missing ({len(row)} of {len(header)} cells)"
    if len(row) > len(header):
        return f"{len(row)} cells, more than the {len(header)} columns"
    for name, cell in zip(header, row, strict=True):
        if name == "index":
            ok = bool(_INDEX.fullmatch(cell))
            allowed = "a whole number >= 0"
        elif name == "key":
            ok, allowed = bool(_KEY.fullmatch(cell)), "a hexadecimal key"
        elif name == "status":
            ok, allowed = cell in statuses, ", ".join(statuses)
        elif name == "message" or "." in name:  # free text, or a scene key's value as written
            continue
        else:  # wall_s and the metrics
            ok, allowed = _is_number(cell, empty=name != "wall_s"), "a number or nan"
        if not ok:
            return f"column {name!r}: {cell!r} is not allowed: allowed {allowed}"
    return None


def _is_number(cell: str, *, empty: bool) -> bool:
    if cell == "":
        return empty
    try:
        float(cell)
    except ValueError:
        return False
    return True


def _records(text: str) -> list[tuple[int, list[str]]]:
    """CSV text -> (line where the record starts, cells); a cell may hold a newline."""
    reader = csv.reader(io.StringIO(text))
    out, line = [], 1
    for cells in reader:
        out.append((line, cells))
        line = reader.line_num + 1
    return out


def _raise_first(path: Path, damaged: list[tuple[int, str]], hint: str) -> None:
    if damaged:
        line, why = damaged[0]
        more = f" (and {len(damaged) - 1} more damaged rows)" if len(damaged) > 1 else ""
        raise ResultsError(f"{path}: line {line}, {why}{more}" + (f"; {hint}" if hint else ""))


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


def _header(path: Path) -> list[str] | None:
    """The first record of a results file (None if there is none)."""
    if not path.exists():
        return None
    with open(path, newline="", encoding="utf-8", errors="replace") as fh:
        return next(csv.reader(fh), None)


def _in_run_order(path: Path) -> None:
    """Rewrite results.csv in run order (by index) if it is not: a repaired row was run again
    last. Its rows were checked when read and written (:func:`append_rows`)."""
    rows = [r for _, r in _records(path.read_text(encoding="utf-8"))]
    body = sorted(rows[1:], key=lambda r: int(r[0]))
    if body != rows[1:]:
        atomic_write_text(path, "".join(_csv_line(r) for r in [rows[0], *body]))


def check_workers(workers: Any, what: str = "workers") -> int | None:
    """``workers`` if it is a worker count (an int >= 1) or None (one per core).

    Raises:
        TypeError: not an int.
        ValueError: below 1.
    """
    if workers is None:
        return None
    if not isinstance(workers, int) or isinstance(workers, bool):
        raise TypeError(f"{what}: {workers!r} is a {type(workers).__name__}: allowed an int >= 1")
    if workers < 1:
        raise ValueError(f"{what}: {workers} is out of range: allowed an int >= 1")
    return workers


def local_workers(workers: int | None, runs: int, what: str = "workers") -> int:
    """The local worker processes for ``runs`` runs: ``workers`` (default: one per core) but no
    more than the runs; one line on stderr if that is more than the cores.

    Raises:
        TypeError, ValueError: see :func:`check_workers`.
    """
    cores = cpu_count()
    n = min(check_workers(workers, what) or cores, max(runs, 1))
    if n > cores:
        print(
            f"warning: {what} = {workers}: {n} worker processes on {cores} cores share them "
            "(the default is one per core)",
            file=sys.stderr,
        )
    return n


def cpu_count() -> int:
    """The cores this process may run on."""
    if hasattr(os, "sched_getaffinity"):
        return len(os.sched_getaffinity(0))
    return os.cpu_count() or 1


def _format(value: Any) -> str:
    """A results.csv cell: floats (NumPy's too) exactly (``repr``), lists and dicts as JSON."""
    if isinstance(value, float | np.floating):
        return repr(float(value))
    if isinstance(value, list | dict):
        return json.dumps(value)
    return str(value)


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


def _cell_value(cell: str) -> Any:
    """A results.csv cell as the value :func:`_format` wrote (JSON where it parses)."""
    try:
        return json.loads(cell)
    except ValueError:
        return cell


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


def rekey_rows(
    path: str | Path,
    columns: Sequence[str],
    expected: Sequence[tuple[dict[str, Any], str]],
    item: str,
    source: str,
) -> int:
    """Rewrite the ``key`` column of a results file (a sweep's or a map's) written under an
    earlier key scheme (``benchmarks/rekey_results.py``): row ``index`` gets
    ``expected[index]``'s key, after its cells are checked to hold ``expected[index]``'s values
    (to :func:`evs.mjcf_gen.digest.canonical`'s rounding); every other cell is written back as
    it was. The number of keys that changed is returned.

    Raises:
        SweepError: the file is missing, has other columns than ``source``'s, holds a short
            row, or a row whose index is no ``item`` of ``source`` or whose values are not
            that ``item``'s (the file, the line and the column).
    """
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise SweepError(f"{path}: no such results file") from None
    rows = list(csv.reader(io.StringIO(text)))
    if not rows or rows[0] != list(columns):
        raise SweepError(f"{path}: its columns are not those of {source}")
    changed, at = 0, list(columns).index("key")
    for line, row in enumerate(rows[1:], start=2):
        if len(row) != len(columns):
            raise SweepError(f"{path}, line {line}: {len(row)} cells: allowed {len(columns)}")
        cells = dict(zip(columns, row, strict=True))
        index = int(cells["index"]) if cells["index"].isdigit() else -1
        if not 0 <= index < len(expected):
            raise SweepError(
                f"{path}, line {line}: index {cells['index']!r}: allowed 0 to {len(expected) - 1}"
            )
        values, key = expected[index]
        for k, want in values.items():
            if canonical(_cell_value(cells[k])) != canonical(want):
                raise SweepError(
                    f"{path}, line {line}: {k} = {cells[k]!r}, but {item} {index} of {source} "
                    f"has {want!r}"
                )
        changed += row[at] != key
        row[at] = key
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerows(rows)
    atomic_write_text(path, buf.getvalue())
    return changed


def _output_dir(out: str | Path) -> Path:
    try:
        return check_writable_dir(out)
    except ValueError as exc:
        raise SweepError(f"--out: {exc}") from None


def backend_for(workers: int | None, runs: int, scheduler: str | None = None) -> Any:
    """Where rows run: a ``dask.distributed`` scheduler if given, else local worker processes
    (:func:`local_workers`; one runs them in this process).

    Raises:
        SweepError: the scheduler cannot be reached.
        TypeError, ValueError: ``workers`` not an int >= 1.
    """
    if scheduler is not None:
        return _Dask(scheduler)
    n = local_workers(workers, runs)
    return _Serial() if n == 1 else _Local(n)


def append_rows(
    path: Path,
    columns: Sequence[str],
    backend: Any,
    fn: Callable[[Any], dict[str, Any]],
    todo: Sequence[tuple[dict[str, Any], Any]],
    *,
    bar: Any = None,
    on_row: Callable[[dict[str, Any]], None] | None = None,
) -> None:
    """The resumable row runner of the sweeps and the maps: run ``fn(arg)`` on ``backend`` for
    each ``(cells, arg)`` of ``todo`` and append each row to the results file at ``path`` in
    ``todo``'s order, as soon as it and those before it are done: ``cells`` (the row's own:
    index, key, ...) with ``fn``'s result, in ``columns`` (a missing one empty), one write
    per row. The header comes first if the file is new or empty. ``on_row`` sees each
    result, ``bar`` (:func:`evs.models.progress.bar`) counts them; on any exception the
    backend's workers are stopped before it propagates, else the backend is closed and the
    file put in run order (``index``: a repaired row, run again, was appended last)."""
    try:
        new_file = not path.exists() or path.stat().st_size == 0
        with open(path, "a", newline="", encoding="utf-8") as fh:
            if new_file:
                _write_row(fh, list(columns))
            for (cells, _), row in zip(todo, _ordered(backend, fn, todo), strict=True):
                if on_row is not None:
                    on_row(row)
                both = cells | row
                _write_row(fh, [_format(both.get(c, "")) for c in columns])
                if bar is not None:
                    bar.update(1)
    except BaseException:
        backend.close(cancel=True)
        raise
    backend.close()
    _in_run_order(path)


def _ordered(
    backend, fn: Callable[[Any], dict[str, Any]], todo: Sequence[tuple[dict[str, Any], Any]]
) -> Iterator[dict[str, Any]]:
    """Results of ``fn`` on ``todo``'s arguments in order, with at most a few in flight per
    worker (memory stays flat however long the sweep)."""
    window = 4 * backend.workers
    pending: dict[Any, int] = {}
    ready: dict[int, dict] = {}
    nxt = 0  # next position of todo to yield
    queue = iter(enumerate(todo))
    exhausted = False
    while nxt < len(todo):
        while not exhausted and len(pending) + len(ready) < window:
            item = next(queue, None)
            if item is None:
                exhausted = True
                break
            pos, (_, arg) = item
            pending[backend.submit(fn, arg)] = pos
        if nxt not in ready:
            for f in backend.wait(set(pending)):
                ready[pending.pop(f)] = f.result()
        while nxt in ready:
            yield ready.pop(nxt)
            nxt += 1


def _csv_line(cells: list[str]) -> str:
    buf = io.StringIO()
    csv.writer(buf, lineterminator="\n").writerow(cells)
    return buf.getvalue()


def _write_row(fh, cells: list[str]) -> None:
    fh.write(_csv_line(cells))  # one write per row: a kill leaves whole rows (or a torn last one)
    fh.flush()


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
