"""A model's row in the table of models: what the front door (:mod:`evs.models.runs`) needs to
run it, check a scene against it and estimate its cost.

Each model defines its row where it is defined (``MODEL`` in its module: the engine's in
:mod:`evs.models.engine`, the lattice ODE's in :mod:`evs.models.lattice_ode`, the chain's in
:mod:`evs.models.chain_scene`), with its scene adapter, its refusals and its cost law;
:mod:`evs.models.registry` holds the table. This module has the row's type (:class:`Model`),
the cost laws' (:class:`CostLaws`) and what every model's estimate shares (:func:`run_cost`).
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from evs.mjcf_gen.cost import Cost
from evs.mjcf_gen.limits import LIMITS_CHUNK
from evs.mjcf_gen.scene import Scene, grid_timestep
from evs.models.state import State, StateError


@dataclass(frozen=True)
class CostLaws:
    """A model's time laws, each ``(a, b)``: ``a + b n`` seconds (a cost per call and one per
    square), n the squares (the chain's evaluations: its columns), fitted to
    ``benchmarks/results/model_cost.json`` (``benchmarks/model_cost.py``: medians on this
    2-core machine, each law the line through the smallest and the largest size measured;
    ``tests/system/test_failures_input.py`` fits them again from that file).

    Attributes:
        step: per step of a fixed-step method (by name), or per right-hand side evaluation of
            a ``solve_ivp`` method (``"evaluation"``).
        record: per record, what follows the stepping (the records' conversion, the limits).
        evaluations_per_T: ``solve_ivp`` method -> evaluations per unit of normalised time
            ``t / sqrt(m/k)``, measured at the model's default tolerances with the shipped
            scene's drive (a looser rtol does not make fewer: DOP853 at 1e-7 took 3.5 times
            as many, its step then held by stability, not accuracy); a method not listed (the
            implicit ones, whose dense Jacobian is not measured) has no time estimate.
    """

    step: Mapping[str, tuple[float, float]]
    record: tuple[float, float]
    evaluations_per_T: Mapping[str, float] = dataclasses.field(default_factory=dict)

    @staticmethod
    def seconds(law: tuple[float, float], n: int) -> float:
        """``a + b n`` of ``law = (a, b)``."""
        return law[0] + law[1] * n


# run(scene, settings, progress, initial_state) -> Trajectory; settings an
# evs.models.runs.Settings (typed loosely here: the front door imports the table, not the
# reverse)
Runner = Callable[[Scene, Any, "bool | None", "State | None"], Any]


@dataclass(frozen=True)
class Model:
    """One row of the table of models.

    Attributes:
        name: how settings name it (``Settings(model=...)``, ``evs run --model``).
        methods: its integrators, by name.
        options: the settings it accepts (of ``method``, ``timestep``, ``rtol``, ``atol``,
            ``variant``, ``rhs``).
        run: ``run(scene, settings, progress, initial_state) -> Trajectory``: the scene
            simulated with the settings, from rest or from ``initial_state`` (an
            :class:`evs.models.state.State` of this model), recorded on the scene's grid; its
            ``meta`` has the model's own keys (``evs.models.trajectory.model_meta``) and its
            ``state`` the state at the last record.
        summary: one line for ``evs run --help``.
        module: the module that implements it (its source is in the cache's code fingerprint).
        estimate: ``estimate(scene, settings) -> Cost``, the run's time, memory and output
            (:func:`run_cost`), from ``laws``.
        laws: its measured cost laws.
        refusal: ``refusal(scene)``: why it does not run a scene beyond the effects it lacks
            (the reason, as it follows the scene's name, and another way out, "" if none), or
            None where it runs it.
        check: ``check(scene, settings)``: its own checks before it runs (the timestep's grid).
        length_unit: the unit of length of its state, m (atol is in it).
        effects: the scene effects beyond the spring network that it simulates.
        default_method: the method used when none is given (None: no such default; the
            engine's is the scene's run.integrator).
        method_options: options that apply to some of its methods only (option -> methods).
        needs_timestep: its methods that need a timestep (fixed step, no default).
        auto_timestep: whether timestep = "auto" (from its stability limit) applies.
    """

    name: str
    methods: tuple[str, ...]
    options: frozenset[str]
    run: Runner
    summary: str
    module: str
    estimate: Callable[[Scene, Any], Cost]
    laws: CostLaws
    refusal: Callable[[Scene], tuple[str, str] | None]
    check: Callable[[Scene, Any], None]
    length_unit: Callable[[Scene], float] = lambda scene: 1.0
    effects: frozenset[str] = frozenset()
    default_method: str | None = None
    method_options: Mapping[str, tuple[str, ...]] = dataclasses.field(default_factory=dict)
    needs_timestep: tuple[str, ...] = ()
    auto_timestep: bool = False


def runs_everything(scene: Scene) -> tuple[str, str] | None:
    """The ``refusal`` of a model that runs every scene."""
    return None


def check_record_grid(scene: Scene, settings: Any, what: str = "timestep") -> None:
    """A given timestep must divide the record period (:func:`grid_timestep`): the ``check``
    of a model whose fixed-step methods record on the grid itself."""
    given = settings.timestep
    if given is not None and given != "auto":
        grid_timestep(given, 1.0 / scene.run.record_rate_hz, what=what)


def records(scene: Scene) -> int:
    """The number of records (``len(scene.run.record_times())``, without making them)."""
    return math.floor(scene.run.duration * scene.run.record_rate_hz + 1e-9) + 1


# What a Trajectory file holds besides its arrays (its meta, as JSON, and the NPZ's headers):
# the shipped scenes' files carry 2 to 4 KiB of it.
META_BYTES = 16 * 2**10
# physical_limits (every model's records, after the run) works on LIMITS_CHUNK records at a
# time, with about LIMITS_VALUES temporary values a square and record (the traced peaks of
# benchmarks/model_cost.py, less the records and states, are 2 to 3).
LIMITS_VALUES = 4
# The basis every run's estimate names
COST_BASIS = (
    "laws fitted to measured builds and runs, evs.mjcf_gen.cost and the models' rows "
    "(evs.models.registry.MODELS)"
)


def record_values(scene: Scene) -> int:
    """Values a record holds: t, u, v, theta of every square, and energy and the velocities
    where the scene records them."""
    n = scene.rows * scene.columns
    fields = scene.run.fields
    velocities = sum(f in fields for f in ("u_t", "v_t", "theta_t"))
    return (3 + velocities) * n + 1 + ("energy" in fields)


def output_bytes(scene: Scene, nrec: int) -> float:
    """The Trajectory file's bytes: 8 a value of every record, and :data:`META_BYTES`."""
    return 8.0 * nrec * record_values(scene) + META_BYTES


def run_cost(
    scene: Scene,
    model: str,
    laws: CostLaws,
    seconds: float | None,
    stepping: float,
    nbytes: float,
    records_nbytes: float,
    *,
    build: Cost | None = None,
) -> Cost:
    """The Cost of a run of ``model`` (its ``laws``): the records' time added, the output,
    and the build's if any."""
    n, nrec = scene.rows * scene.columns, records(scene)
    rec = nrec * CostLaws.seconds(laws.record, n)
    seconds = None if seconds is None else seconds + rec
    nbytes += 8.0 * LIMITS_VALUES * n * min(nrec, LIMITS_CHUNK)
    what = f"running {scene.rows}x{scene.columns} {model} model"
    if build is not None:
        what = f"{build.what} and running it"
        seconds = None if seconds is None else seconds + build.seconds
        nbytes += build.nbytes
    return Cost(
        what,
        seconds,
        nbytes,
        COST_BASIS,
        records=nrec,
        squares=n,
        records_nbytes=records_nbytes,
        output_bytes=output_bytes(scene, nrec),
        stepping_s=stepping + rec,
    )


def start_record(scene: Scene, state: State | None) -> int:
    """The index of the record a run starts at: 0 from rest, else the record whose time is
    ``state.t`` (the scene's own clock and grid: a run continues the scene's drives from there
    to its duration).

    Raises:
        StateError: ``state.t`` is not a record time of the scene.
    """
    if state is None:
        return 0
    rate = scene.run.record_rate_hz
    last = records(scene) - 1
    k = round(state.t * rate)
    if not (0 <= k <= last and abs(state.t * rate - k) <= 1e-9 * max(k, 1)):
        raise StateError(
            f"initial_state t = {state.t * 1e3:.6g} ms is not a record time of scene "
            f"{scene.name!r}: allowed 0 to {last / rate * 1e3:.6g} ms every "
            f"{1e3 / rate:.6g} ms (a run from a state continues on the scene's record grid)"
        )
    return k
