"""Where the rows of a sweep or a map run: local worker processes (default, one per core), this
process (one worker), or a ``dask.distributed`` scheduler (``scheduler="tcp://HOST:PORT"``).

A backend has ``workers`` (how many rows run at once), ``batched`` (whether its runs are handed
out in batches of consecutive runs, sized from their measured time), ``submit(fn, arg)`` (a future),
``wait(futures)`` (those done, at least one) and ``close(cancel=...)``
(:func:`evs.analysis.results_file.append_rows` runs the rows on one). Local workers are forked
with the modules imported, leave SIGINT to the driver, die plainly on SIGTERM and die with the
driver even when it is killed (Linux: ``PR_SET_PDEATHSIG``). Each worker keeps its compiled
structures between runs (``evs.models.engine``), so runs that differ only in the drive or model
fields do not recompile.
"""

from __future__ import annotations

import concurrent.futures as cf
import contextlib
import ctypes
import multiprocessing
import os
import signal
import sys
from collections.abc import Callable, Iterator
from typing import Any

from evs.analysis.sweep_error import SweepError


class _Local:
    """Worker processes on this machine (forked: they start with the modules imported)."""

    batched = True  # runs go to other processes: handed out in batches (results_file._ordered)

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
    batched = False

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

    batched = True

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
