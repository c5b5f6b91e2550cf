"""What building a scene's model, or a run, is estimated to cost, and the limits above which it
is refused: the build-cost model of the engine (:func:`build_cost`, from laws fitted to
measured builds), the :class:`Cost` of a build or a run (``evs.models.runs.cost`` adds each
model's stepping and records), the check against the limits (:func:`check_cost`, raising
:class:`TooLargeError` unless forced), this machine's memory (:func:`physical_memory`), the
formatting of seconds and bytes, and the one line said before a long build or run
(:func:`announce`)."""

from __future__ import annotations

import os
import sys
from dataclasses import dataclass

from evs.mjcf_gen.scene import Scene

# What building a scene's model costs, as laws in the number of squares n = rows x columns,
# fitted to benchmarks/results/stability.json (benchmarks/stability.py: the 6-row sample resized,
# dofs x, y, rz, no geoms; 2 cores shared with other processes, load average 3 to 4.5, one BLAS
# thread, MuJoCo 4.1.0); tests/system/test_failures_input.py fits them again from that file.
# Each law is least squares in log-log over n = 1000, 2000, 8000, 18000, 33000 (10x100 ...
# 100x330) of the CPU time (time.process_time), which the machine's load changes far less than
# the wall time:
#   build_spec: 0.639, 0.667, 2.80, 6.69, 11.9 s -> 1.02e-3 s n^0.892 (MuJoCo 4.0's MjSpec grew
#     ~n^2: each add re-serialised the whole spec; 4.1's adds are O(1))
#   compile: 0.117, 0.668, 5.83, 36.3, 119 s -> 2.20e-7 s n^1.928 (MuJoCo's compile is still
#     superlinear); each spec + compile within 22% of the two laws' sum
#   the stability analysis (sparse max_frequency): 0.093, 0.126, 0.548, 1.63, 3.81 s
#     -> 4.14e-5 s n^1.081 (each within 26%)
#   peak resident memory of the build, all six sizes (n = 240 too): 237, 276, 290, 583, 1204,
#     1452 MiB -> 261 MiB + 0.0397 MiB n (least squares, each within 19%)
# MuJoCo 4.0.1's laws (stability.json before the 4.1 refit, wall times on a quieter machine): build
# + compile 1.50e-7 s n^2.126, stability 7.34e-6 s n^1.257, 169 MiB + 0.0394 MiB n. MuJoCo also
# reserves an arena that grows ~48 nv^2 bytes (1.7 GB at 20x100) but touches little of it; from
# 60x300 on it could not be allocated (the benchmark's compile failed, and passed with a 512 MiB
# arena): the estimate is resident memory.
# The engine's mjData arena (MuJoCo's stack and constraint memory), sized from the model's need
# rather than MuJoCo's automatic ~48 nv^2 bytes: without contact, mj_forward, mj_step (Euler,
# implicitfast, MuJoCo's RK4), the energies and the sparse stability analysis use at most 201
# bytes a dof (measured with mjData.maxuse_arena at 6x40 to 40x200, nv 708 to 23920, every
# integrator; benchmarks/arena.py), so the arena is ARENA_BYTES_PER_DOF, 5x that, a dof and
# ARENA_FLOOR_BYTES more. A scene with contact keeps the automatic arena: its need grows with
# the contacts a run makes (0.47 kB to 4.2 kB a dof before any, at nv 708 to 8940).
ARENA_BYTES_PER_DOF = 1024
ARENA_FLOOR_BYTES = 2**21
SPEC_S_LAW = (1.02e-3, 0.892)  # (s, exponent)
COMPILE_S_LAW = (2.20e-7, 1.928)  # (s, exponent)
STABILITY_S_LAW = (4.14e-5, 1.081)  # (s, exponent)
BUILD_MIB_LAW = (261.0, 0.0397)  # (MiB, MiB per square)
# Geoms make the build slower (the measured scenes have none): with visual geoms 1.30x and 1.35x,
# with contact boxes 0.93x and 1.25x, at 10x100 and 20x100 (faster of 2 builds each, MuJoCo
# 4.0.1).
GEOM_FACTOR = 1.35
# Refused unless forced: an estimated build (with its stability analysis) or run (every
# model's, evs.models.runs.cost: the engine's build, the stepping and the records) above
# BUILD_LIMIT_S, memory above MEMORY_LIMIT_FRACTION of this machine's, or a Trajectory file
# above OUTPUT_LIMIT_BYTES. 120 s: the largest lattice the laws admit has 31900 squares
# (100x319: 120 s estimated, 100x330 127 s, measured 131 s of CPU; with MuJoCo 4.0.1's law,
# 15300 squares); 60x300 (43 s estimated, 43.0 s of CPU measured; 4.0.1: 154 s) is well inside.
# The engine cannot build more than evs.mjcf_gen.build.MAX_SQUARES squares at all. Half the
# memory leaves the other half to the run and to the rest of the machine. 2 GiB of output:
# Trajectory.save assembles the file in memory and Trajectory.load (evs movie, evs plot, the
# cache) reads all of it; it is 6000 times the sample's 20 ms record (351 KiB).
BUILD_LIMIT_S = 120.0
MEMORY_LIMIT_FRACTION = 0.5
OUTPUT_LIMIT_BYTES = 2.0 * 2**30
# A build or run estimated above this says so on stderr before it starts (it is otherwise
# silent).
PROGRESS_ABOVE_S = 2.0


class TooLargeError(ValueError):
    """A run whose estimated cost is above the limits (:func:`check_cost`); ``--force`` runs it."""


@dataclass(frozen=True)
class Cost:
    """What a build or a run is estimated to take: ``what`` (``building 60x300 engine
    model``), seconds and resident bytes, and what the estimate rests on (``basis``). A run's
    estimate (``evs.models.runs.cost``) also has its records: how many (``records``, of
    ``squares`` squares each), the memory they take (``records_nbytes``, part of ``nbytes``),
    the size of the Trajectory file that holds them (``output_bytes``), and the part of
    ``seconds`` that grows with the record's length (``stepping_s``)."""

    what: str
    seconds: float | None  # None: not estimated
    nbytes: float
    basis: str = "laws fitted to measured builds, evs.mjcf_gen.cost"
    records: int | None = None  # None: a build, no records
    squares: int = 0
    records_nbytes: float = 0.0
    output_bytes: float | None = None
    stepping_s: float = 0.0

    def estimate(self, last: str = ", ") -> str:
        """``14 s, 1.2 GiB`` (the memory alone where the time is not estimated), and a run's
        output, ``14 s, 1.2 GiB, 586 MiB output (61 records)``; ``last`` joins the last two."""
        parts = [] if self.seconds is None else [format_seconds(self.seconds)]
        parts.append(format_bytes(self.nbytes))
        if self.output_bytes is not None:
            parts.append(f"{format_bytes(self.output_bytes)} output ({self.records} records)")
        return last.join([", ".join(parts[:-1]), parts[-1]]) if len(parts) > 1 else parts[0]

    def __str__(self) -> str:
        return f"{self.what}: estimated {self.estimate()}"


def format_seconds(s: float) -> str:
    if s < 120:
        return f"{s:.2g} s" if s < 10 else f"{s:.0f} s"
    if s < 7200:
        return f"{s / 60:.1f} min"
    return f"{s / 3600:.0f} h"


def format_bytes(b: float) -> str:
    """``1.2 GiB``, ``320 MiB``: two digits below 10 of the unit, whole units above."""
    value, unit = float(b), "B"
    for power, name in ((40, "TiB"), (30, "GiB"), (20, "MiB"), (10, "KiB")):
        if b >= 2**power:
            value, unit = b / 2**power, name
            break
    return f"{value:.2g} {unit}" if value < 10 else f"{value:.0f} {unit}"


def build_cost(scene: Scene, *, what: str = "engine model", stability: bool = True) -> Cost:
    """The estimated time and resident memory of building and compiling ``scene``'s MuJoCo
    model (and, with ``stability``, of its stability analysis), from the laws fitted to the
    measured builds (``SPEC_S_LAW`` + ``COMPILE_S_LAW``, ``STABILITY_S_LAW``,
    ``BUILD_MIB_LAW``; ``GEOM_FACTOR`` with visual geoms or contact boxes)."""
    n = scene.rows * scene.columns
    seconds = sum(c * n**e for c, e in (SPEC_S_LAW, COMPILE_S_LAW))
    if scene.physics.visual or scene.physics.contact:
        seconds *= GEOM_FACTOR
    if stability:
        c, e = STABILITY_S_LAW
        seconds += c * n**e
    mib = BUILD_MIB_LAW[0] + BUILD_MIB_LAW[1] * n
    arena = arena_bytes(scene) or 0  # the automatic arena is reserved, little of it touched
    return Cost(f"building {scene.rows}x{scene.columns} {what}", seconds, mib * 2**20 + arena)


def arena_bytes(scene: Scene) -> int | None:
    """The engine's mjData arena for ``scene``, bytes (``MjSpec.memory``): ``ARENA_FLOOR_BYTES``
    and ``ARENA_BYTES_PER_DOF`` for each of its at most ``rows x columns x len(dofs)`` dofs;
    None (MuJoCo's automatic arena) for a scene with contact."""
    if scene.physics.contact:
        return None
    dofs = scene.rows * scene.columns * len(scene.physics.dofs)
    return ARENA_FLOOR_BYTES + ARENA_BYTES_PER_DOF * dofs


def physical_memory() -> float | None:
    """This machine's physical memory, bytes (None where the OS does not say)."""
    try:
        return float(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (AttributeError, ValueError, OSError):
        return None


def check_cost(cost: Cost, *, force: bool = False) -> None:
    """Raise :class:`TooLargeError` (one line: the estimate, the limits, what to make smaller
    and ``--force``) if ``cost`` is above ``BUILD_LIMIT_S``, ``MEMORY_LIMIT_FRACTION`` of the
    physical memory or ``OUTPUT_LIMIT_BYTES``, unless ``force``. What to make smaller: the
    records (their count and output named) when the output is over its limit or the records
    are most of the memory over its limit; the record's length or the lattice when the
    stepping is most of the time over its limit; else the lattice.

    Raises:
        TooLargeError: (a ValueError) as above.
    """
    if force:
        return
    over, why = [], set()
    if cost.seconds is not None and cost.seconds > BUILD_LIMIT_S:
        over.append(f"{BUILD_LIMIT_S:g} s")
        why.add("stepping" if cost.stepping_s > cost.seconds / 2 else "lattice")
    total = physical_memory()
    if total is not None and cost.nbytes > MEMORY_LIMIT_FRACTION * total:
        over.append(
            f"{format_bytes(MEMORY_LIMIT_FRACTION * total)} ({MEMORY_LIMIT_FRACTION:.0%} of "
            f"this machine's {format_bytes(total)})"
        )
        why.add("records" if cost.records_nbytes > cost.nbytes / 2 else "lattice")
    if cost.output_bytes is not None and cost.output_bytes > OUTPUT_LIMIT_BYTES:
        over.append(f"{format_bytes(OUTPUT_LIMIT_BYTES)} of output")
        why.add("records")
    if not over:
        return
    if "records" in why:
        advice = (
            f"the records are too many ({cost.records} records of {cost.squares} squares, "
            f"{format_bytes(cost.output_bytes or 0.0)} output): record fewer, with a lower "
            "run.record_rate_hz or a shorter run.duration_ms"
        )
    elif why == {"stepping"}:
        advice = "use a shorter run.duration_ms or a smaller lattice"
    else:
        advice = "use a smaller lattice"
    raise TooLargeError(
        f"{cost.what}: estimated {cost.estimate(' and ')}, over the limit of "
        f"{' and '.join(over)} ({cost.basis}): {advice}, or --force (force=True) to run it "
        "anyway"
    )


def announce(cost: Cost) -> None:
    """One line on stderr before a build or run estimated above ``PROGRESS_ABOVE_S``."""
    if cost.seconds is not None and cost.seconds > PROGRESS_ABOVE_S:
        print(cost, file=sys.stderr, flush=True)
