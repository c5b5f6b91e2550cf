"""The results file of a sweep or a map, ``results.csv``: a header (index, key, the varied keys,
the value columns, status, message, wall_s), then a row per run.

Rows are appended in run order as soon as every earlier run is done, each in one write
(:func:`append_rows`, the one row runner of the sweeps and the maps), so the file is always a
consistent prefix of the runs: a kill leaves whole rows, or a torn last line that a reader skips
and a rerun cuts. Every row read is checked (:func:`check_rows`): a damaged one is an error
naming the file, the line and the column, or with ``repair`` (:func:`rows_done`) it is dropped
and run again (the file is put back in run order at the end). :func:`rekey_rows` rewrites the
``key`` column written under an earlier key scheme.
"""

from __future__ import annotations

import csv
import io
import json
import math
import re
import statistics
import sys
import time
from collections.abc import Callable, Iterator, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from evs.analysis.sweep_error import SweepError
from evs.mjcf_gen.digest import canonical
from evs.mjcf_gen.files import atomic_write_text

FIXED_COLUMNS = ("index", "key")
TAIL_COLUMNS = ("status", "message", "wall_s")
STATUSES = ("ok", "diverged", "error")  # a sweep row's status
REPAIR_HINT = (
    "rerun with --repair (Python: repair=True) to drop the damaged rows and run them again"
)


class ResultsError(ValueError):
    """A damaged row of a results file: one line naming the file, the line and the column."""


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


def _format(value: Any) -> str:
    """A results.csv cell: floats (NumPy's too) exactly (``repr``), lists and dicts as JSON."""
    if isinstance(value, float | np.floating):
        return repr(float(value))
    if isinstance(value, list | dict):
        return json.dumps(value)
    return str(value)


def _cell_value(cell: str) -> Any:
    """A results.csv cell as the value :func:`_format` wrote (JSON where it parses)."""
    try:
        return json.loads(cell)
    except ValueError:
        return cell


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


# Seconds of work a batch of rows sent to a worker holds (:func:`_ordered`): a run's measured
# time decides how many runs that is, so that handing out runs and returning rows costs little
# against the runs themselves (a 4 ms lattice run on its own spent a large part of its time
# there), while the last batches shrink so that the workers finish together.
BATCH_S = 0.2
MAX_BATCH = 256  # runs in a batch at most
BATCH_SAMPLES = 32  # the latest run times the batch size is sized from (their median)


def _run_batch(job: tuple[Callable[[Any], dict[str, Any]], list[Any]]) -> list[tuple[Any, float]]:
    """A worker's batch: ``fn(arg)`` for each arg of ``job = (fn, args)``, in order, with the
    seconds each took."""
    fn, args = job
    out = []
    for arg in args:
        t0 = time.perf_counter()
        res = fn(arg)
        out.append((res, time.perf_counter() - t0))
    return out


def batch_size(run_s: float | None, remaining: int, workers: int, batch_s: float) -> int:
    """How many runs the next batch holds: ``batch_s`` seconds of runs of ``run_s`` seconds
    each (1 while no run has been timed, or with ``batch_s`` 0), at most :data:`MAX_BATCH`
    and at most ``remaining / (2 workers)``, so that the last batches shrink to single runs
    and no worker is left with a long batch while the others are done."""
    if run_s is None or batch_s <= 0:
        return 1
    n = int(batch_s / max(run_s, 1e-9))
    return max(1, min(n, MAX_BATCH, remaining // (2 * workers)))


def _ordered(
    backend, fn: Callable[[Any], dict[str, Any]], todo: Sequence[tuple[dict[str, Any], Any]]
) -> Iterator[dict[str, Any]]:
    """Results of ``fn`` on ``todo``'s arguments in order. A backend whose runs go to other
    processes (``backend.batched``: the local pool, dask) gets them in batches of consecutive
    runs, :func:`batch_size` runs each, sized from the times of the runs done so far
    (:data:`BATCH_S`); at most two batches per worker are in flight (memory stays flat however
    long the sweep)."""
    batched = getattr(backend, "batched", False)
    window = (2 if batched else 4) * backend.workers
    batch_s = BATCH_S if batched else 0.0
    pending: dict[Any, tuple[int, int]] = {}  # future -> (first position, runs)
    ready: dict[int, dict] = {}
    times: list[float] = []  # seconds of the runs done, latest last
    nxt = 0  # next position of todo to yield
    sent = 0  # positions handed out
    while nxt < len(todo):
        while sent < len(todo) and len(pending) < window and len(ready) < window * MAX_BATCH:
            run_s = statistics.median(times[-BATCH_SAMPLES:]) if times else None
            n = batch_size(run_s, len(todo) - sent, backend.workers, batch_s)
            args = [arg for _, arg in todo[sent : sent + n]]
            if batched:
                pending[backend.submit(_run_batch, (fn, args))] = (sent, n)
            else:
                pending[backend.submit(fn, args[0])] = (sent, 1)
            sent += n
        if nxt not in ready:
            for f in backend.wait(set(pending)):
                first, n = pending.pop(f)
                if batched:
                    for k, (res, seconds) in enumerate(f.result()):
                        ready[first + k] = res
                        times.append(seconds)
                    del times[:-BATCH_SAMPLES]
                else:
                    ready[first] = f.result()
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
