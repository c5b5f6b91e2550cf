"""The front door to the models: one ``simulate(scene, *, settings)`` for every model.

This module owns:

- the table of models (:data:`MODELS`: ``engine``, ``lattice``, ``chain``), with the methods and
  options each accepts;
- :class:`Settings`, the model and its solver settings, validated against that table;
- the common ``meta`` schema of every Trajectory (:data:`META_KEYS`): model, method, variant,
  timestep or rtol/atol, steps or nfev (each model writes these with
  :func:`evs.models.trajectory.model_meta`), build_s, wall_s, versions, scene, settings,
  limits (how far the run went against the contact and strain limits of rigid squares on
  hinges, :func:`evs.mjcf_gen.limits.physical_limits`; a run past them says so on stderr) and
  drive_reach and drive_right_reach (each end's drive's peak against the record's end,
  :func:`evs.models.scene_drive.drive_reach`; a drive that has barely started says so);
- what a scene and settings may ask before anything runs (:func:`check`): effects and
  boundaries the model does not describe, a timestep that does not divide the record period,
  and a run estimated above the time, memory and output limits (:func:`cost`, from the laws
  in each model's row; ``force`` runs it);
- finding the shipped scenes by name (:func:`load_scene`, :func:`shipped_scenes`).

The record grid is ``scene.run.record_times()``, the same for every model.

Example::

    from evs.models.runs import load_scene, simulate
    scene = load_scene("sample_6x40", {"drive.u_max_mm": 3.11, "drive.v_max_mm_s": 524})
    traj = simulate(scene, model="lattice", method="RK4")
"""

from __future__ import annotations

import dataclasses
import math
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from evs.mjcf_gen.build import NO_TRANSVERSE_STIFFNESS, auto_timestep
from evs.mjcf_gen.cost import Cost, announce, build_cost, check_cost
from evs.mjcf_gen.files import shipped_or_path
from evs.mjcf_gen.limits import LIMITS_CHUNK, describe_limits, physical_limits
from evs.mjcf_gen.scene import INTEGRATORS, Scene, SceneError, grid_timestep, parse_timestep
from evs.mjcf_gen.stability import LIMIT
from evs.models import chain, engine, lattice_ode
from evs.models.divergence import is_above, stability_limit, timestep_cause
from evs.models.scene_drive import drive_of, drive_reach, drive_right_of
from evs.models.trajectory import MODEL_META_KEYS, Trajectory, versions

SCENES_DIR = Path(__file__).resolve().parent / "scenes"
MJCF_DIR = Path(__file__).resolve().parent / "mjcf"

# Every Trajectory's meta holds these keys (None where a key does not apply to the model).
META_KEYS = (
    *MODEL_META_KEYS,  # model, method, variant, timestep, rtol, atol, steps, nfev
    "build_s",
    "wall_s",
    "versions",
    "scene",
    "settings",
    "limits",  # evs.mjcf_gen.limits.physical_limits of the records
    "drive_reach",  # evs.models.scene_drive.drive_reach: the drive's peak against the record
    "drive_right_reach",  # the same of [drive_right] (None where the last column is not driven)
)


# ---- shipped scenes ------------------------------------------------------------------------
def shipped_scenes() -> list[Path]:
    """The scene files the project ships (``models/scenes/*.toml``), sorted by name."""
    return sorted(SCENES_DIR.glob("*.toml"))


def scene_path(name_or_path: str | Path) -> Path:
    """A scene file: an existing path as given, else the shipped scene of that name."""
    path = shipped_or_path(name_or_path, SCENES_DIR)
    if path is not None:
        return path
    names = ", ".join(s.stem for s in shipped_scenes())
    raise SceneError(f"{str(name_or_path)!r}: no such scene file or shipped scene: allowed {names}")


def load_scene(
    name_or_path: str | Path, overrides: Mapping[str, Any] | Sequence[str] | None = None
) -> Scene:
    """A scene by path or shipped name, with dotted ``section.key`` overrides (unit suffixes as
    in the TOML, e.g. ``{"drive.u_max_mm": 3.11}``, or the CLI's ``["drive.u_max_mm=3.11"]``).

    Raises:
        TypeError: ``name_or_path`` is not a str or Path, or ``overrides`` is neither a mapping
            nor a list of ``section.key=value`` strings.
        SceneError: (a ValueError) no such file or shipped scene, or a bad key or value.
    """
    if not isinstance(name_or_path, str | Path):
        raise TypeError(
            f"name_or_path: {name_or_path!r} ({type(name_or_path).__name__}) is not a scene: "
            "allowed a shipped scene's name or a path to a scene TOML (str or pathlib.Path)"
        )
    scene = Scene.load(scene_path(name_or_path))
    return scene.with_overrides(overrides) if overrides else scene


# ---- the table of models -------------------------------------------------------------------
@dataclass(frozen=True)
class Settings:
    """A model and its solver settings. ``None`` means the model's default.

    Attributes:
        model: ``engine``, ``lattice`` or ``chain``.
        method: engine: integrator (default the scene's ``run.integrator``); lattice:
            ``solve_ivp`` method or ``RK4`` (compiled fixed step); chain: ``solve_ivp`` method.
        timestep: engine (default the scene's) and lattice ``RK4``: seconds, ``"T_rec/N"``
            (the record period over a whole number N) or, engine only, ``"auto"``
            (:func:`evs.mjcf_gen.scene.parse_timestep`); a number within
            :data:`evs.mjcf_gen.scene.DIVIDES_RTOL` of T_rec/n is run as T_rec/n
            (``meta["timestep_given"]`` keeps it as given).
        rtol, atol: ``solve_ivp`` tolerances (atol in the state's units: SI for the lattice,
            normalised for the chain).
        variant: chain only, ``energy`` or ``printed`` (default ``energy``).
        rhs: lattice only, ``numba`` (compiled, default) or ``numpy`` (the reference).
        check_timestep: engine and lattice RK4: refuse a timestep above the stability limit
            (:mod:`evs.models.divergence`); if False, run, and stop a run that diverges.
        force: run a scene estimated above the time, memory or output limits (:func:`cost`).
            It changes no result, so :meth:`as_dict` (the run's key) leaves it out.

    Raises:
        ValueError: an unknown model or method, an option that does not apply to the model or
            to its method (``rtol`` with the lattice's fixed-step ``RK4``), a value out of range.
        TypeError: a timestep that is not a number, ``"auto"`` or ``"T_rec/N"``.
    """

    model: str = "engine"
    method: str | None = None
    timestep: float | str | None = None
    rtol: float | None = None
    atol: float | None = None
    variant: str | None = None
    rhs: str | None = None
    check_timestep: bool = True
    force: bool = False

    def __post_init__(self) -> None:
        if self.model not in MODELS:
            raise ValueError(f"unknown model {self.model!r}: allowed {', '.join(MODELS)}")
        info = MODELS[self.model]
        for name in ("method", "timestep", "rtol", "atol", "variant", "rhs"):
            if getattr(self, name) is not None and name not in info.options:
                users = [m for m, i in MODELS.items() if name in i.options]
                raise ValueError(
                    f"{name} = {getattr(self, name)!r} does not apply to the {self.model} model: "
                    f"allowed with {', '.join(users)}"
                )
        if self.method is not None and self.method not in info.methods:
            article = "an" if self.model[0] in "aeiou" else "a"
            raise ValueError(
                f"method {self.method!r} is not {article} {self.model} method: allowed "
                f"{', '.join(info.methods)}"
            )
        for name in ("check_timestep", "force"):
            if not isinstance(getattr(self, name), bool):
                raise ValueError(f"{name} = {getattr(self, name)!r}: allowed true or false")
        if self.timestep is not None:
            ts = parse_timestep(self.timestep)  # TypeError for "1e-4": write the number
            if isinstance(ts, str):
                object.__setattr__(self, "timestep", ts)  # "T_rec / 8" spelled "T_rec/8"
        for name in ("rtol", "atol"):
            value = getattr(self, name)
            if value is not None and not (isinstance(value, int | float) and 0 < value < np.inf):
                raise ValueError(f"{name} = {value!r} is out of range: allowed > 0")
        if self.variant is not None:
            chain.check_variant(self.variant)
        if self.rhs is not None and self.rhs not in ("numba", "numpy"):
            raise ValueError(f"rhs {self.rhs!r}: allowed numba, numpy")
        method = self.method or info.default_method
        for name, methods in info.method_options.items():
            if getattr(self, name) is not None and method not in methods:
                default = " (the default)" if self.method is None else ""
                raise ValueError(
                    f"{name} = {getattr(self, name)!r} does not apply to the {self.model} "
                    f"model's method {method!r}{default}: allowed with method "
                    f"{', '.join(methods)}"
                )
        if self.timestep is None and method in info.needs_timestep:
            raise ValueError(
                f"the {self.model} model's method {method!r} needs a timestep: allowed seconds "
                "or T_rec/N, e.g. 'T_rec/8'"
            )
        if self.timestep == "auto" and not info.auto_timestep:
            users = ", ".join(m for m, i in MODELS.items() if i.auto_timestep)
            raise ValueError(
                f"timestep = 'auto' does not apply to the {self.model} model: it is the "
                f"{users}'s (half its stability limit, rounded down to divide the record period): "
                "allowed seconds or T_rec/N"
            )

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> Settings:
        """Settings from a dict (e.g. a sweep spec's ``[model]``); unknown keys are errors."""
        fields = {f.name for f in dataclasses.fields(cls)}
        unknown = sorted(set(d) - fields)
        if unknown:
            raise ValueError(f"unknown setting {unknown[0]!r}: allowed {', '.join(sorted(fields))}")
        return cls(**d)

    def as_dict(self) -> dict[str, Any]:
        """The settings, JSON-able; options left unset (None) are left out, and ``force``,
        which changes no result."""
        return {k: v for k, v in dataclasses.asdict(self).items() if v is not None and k != "force"}


@dataclass(frozen=True)
class CostLaws:
    """A model's time laws, each ``(a, b)``: ``a + b n`` seconds (a cost per call and one per
    square), n the squares (the chain's evaluations: its columns), fitted to
    ``benchmarks/results/model_cost.json`` (``benchmarks/model_cost.py``: medians on this
    2-core machine, each law the line through the smallest and the largest size measured;
    ``tests/test_failures_input.py`` fits them again from that file).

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


@dataclass(frozen=True)
class Model:
    """One row of the table of models."""

    name: str
    methods: tuple[str, ...]
    options: frozenset[str]
    run: Callable[[Scene, Settings, bool | None], Trajectory]
    summary: str
    module: str  # the module that implements it (its source is in the cache's code fingerprint)
    # the run's estimated time, memory and output (:func:`cost`), from the model's laws
    estimate: Callable[[Scene, Settings], Cost]
    laws: CostLaws
    # why the model does not run a scene beyond the effects it lacks (None: it does run it):
    # the reason, as it follows the scene's name, and another way out ("" if none)
    refusal: Callable[[Scene], tuple[str, str] | None]
    # the model's own checks of scene and settings before it runs (the timestep's grid)
    check: Callable[[Scene, Settings], None]
    # the unit of length of the model's state (atol is in it): SI for engine and lattice, a for
    # the chain
    length_unit: Callable[[Scene], float] = lambda scene: 1.0
    # the scene effects beyond the spring network that the model simulates
    effects: frozenset[str] = frozenset()
    # the method used when none is given (None: the model has no such default, the engine's
    # is the scene's run.integrator)
    default_method: str | None = None
    # options that apply to some of the model's methods only (option -> those methods), and
    # the methods that need a timestep (fixed step, no default)
    method_options: Mapping[str, tuple[str, ...]] = dataclasses.field(default_factory=dict)
    needs_timestep: tuple[str, ...] = ()
    # whether timestep = "auto" (from the model's stability limit) applies
    auto_timestep: bool = False


def _run_engine(scene: Scene, s: Settings, progress: bool | None) -> Trajectory:
    return engine.simulate(
        scene,
        timestep=s.timestep,
        integrator=s.method,
        check_timestep=s.check_timestep,
        progress=progress,
        announce=progress is False,  # else simulate announced the whole run, build included
    )


def _run_lattice(scene: Scene, s: Settings, progress: bool | None) -> Trajectory:
    t0 = time.perf_counter()
    ode = lattice_ode.LatticeODE(scene)
    build_s = time.perf_counter() - t0
    kw: dict[str, Any] = {
        "method": s.method or lattice_ode.DEFAULT_METHOD,
        "rhs": s.rhs or "numba",
    }
    if s.method == "RK4":  # records on the scene's grid itself
        kw["timestep"] = s.timestep
        kw["check_timestep"] = s.check_timestep
    else:
        kw["rtol"] = s.rtol if s.rtol is not None else lattice_ode.RTOL
        kw["atol"] = s.atol if s.atol is not None else lattice_ode.ATOL
        kw["t_eval"] = scene.run.record_times()
    traj = ode.simulate(**kw)
    traj.meta["build_s"] = build_s + float(traj.meta.get("compile_s", 0.0))
    return traj


def _run_chain(scene: Scene, s: Settings, progress: bool | None) -> Trajectory:
    return chain.run_scene(
        scene,
        drive_of(scene),
        drive_right=drive_right_of(scene),
        variant=s.variant,
        method=s.method,
        rtol=s.rtol,
        atol=s.atol,
    )


def _records(scene: Scene) -> int:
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
COST_BASIS = "laws fitted to measured builds and runs, evs.mjcf_gen.cost and evs.models.runs.MODELS"


def _output_bytes(scene: Scene, nrec: int) -> float:
    n = scene.rows * scene.columns
    energy = "energy" in scene.run.fields
    return 8.0 * nrec * (3 * n + 1 + energy) + META_BYTES


def _run_cost(
    scene: Scene,
    model: str,
    seconds: float | None,
    stepping: float,
    nbytes: float,
    records_nbytes: float,
    *,
    build: Cost | None = None,
) -> Cost:
    """The Cost of a run: the records' time added, the output, and the build's if any."""
    n, nrec = scene.rows * scene.columns, _records(scene)
    rec = nrec * CostLaws.seconds(MODELS[model].laws.record, n)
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
        output_bytes=_output_bytes(scene, nrec),
        stepping_s=stepping + rec,
    )


def _engine_timestep(scene: Scene, settings: Settings, integrator: str) -> float:
    """The timestep the engine will take, s; for "auto", from the estimate
    ``omega_max ~ l sqrt(8 k w / (J f))`` (w the largest hinge weight, f the lightest
    square's mass factor: 14577 rad/s for the sample, whose measured omega_max is 13094)."""
    given = settings.timestep if settings.timestep is not None else scene.run.timestep
    period = 1.0 / scene.run.record_rate_hz
    if given != "auto":
        return grid_timestep(given, period)[0]
    p = scene.params
    weight = 2.0 if scene.physics.lateral in ("chain", "mirror") else 1.0
    lightest = float(scene.mass_factors().min()) if scene.defects else 1.0
    omega = p.l * math.sqrt(8.0 * p.k * weight / (p.J * lightest))
    return auto_timestep(LIMIT[integrator] / omega, scene.run.record_rate_hz)


def _cost_engine(scene: Scene, settings: Settings) -> Cost:
    n, nrec = scene.rows * scene.columns, _records(scene)
    integ = settings.method or scene.run.integrator
    steps = round(scene.run.duration / _engine_timestep(scene, settings, integ))
    stepping = steps * CostLaws.seconds(MODELS["engine"].laws.step[integ], n)
    records = 8.0 * nrec * (3 * n + 1 + ("energy" in scene.run.fields))
    build = None if engine.is_compiled(scene) else build_cost(scene)
    return _run_cost(scene, "engine", stepping, stepping, records, records, build=build)


def _cost_lattice(scene: Scene, settings: Settings) -> Cost:
    n, nrec = scene.rows * scene.columns, _records(scene)
    laws = MODELS["lattice"].laws
    state = 2 * len(scene.physics.dofs) * n  # values, at most
    records = 8.0 * nrec * (3 * n + 1 + ("energy" in scene.run.fields) + state)
    method = settings.method or MODELS["lattice"].default_method
    if method in lattice_ode.FIXED_STEP:
        sub = grid_timestep(settings.timestep, 1.0 / scene.run.record_rate_hz)[1]
        steps = (nrec - 1) * sub
        drive = 8.0 * 3 * (2 * steps + 1)  # the stage times, the driven u and theta
        stepping = steps * CostLaws.seconds(laws.step["RK4"], n)
        return _run_cost(scene, "lattice", stepping, stepping, records + drive, records + drive)
    records += 8.0 * nrec * state  # solve_ivp's list of states, then its array
    work = 8.0 * 16 * state
    if method in ("LSODA", "Radau", "BDF"):
        work += 32.0 * state**2
    T = scene.run.duration / scene.params.time_scale
    stepping = None
    if method in laws.evaluations_per_T:
        evals = laws.evaluations_per_T[method] * T
        stepping = evals * CostLaws.seconds(laws.step["evaluation"], n)
    return _run_cost(scene, "lattice", stepping, stepping or 0.0, records + work, records)


def _cost_chain(scene: Scene, settings: Settings) -> Cost:
    n, nrec = scene.rows * scene.columns, _records(scene)
    laws = MODELS["chain"].laws
    records = 8.0 * (8 * scene.columns + 3 * n) * nrec
    method = settings.method or MODELS["chain"].default_method
    T = scene.run.duration / scene.params.time_scale
    stepping = None
    if method in laws.evaluations_per_T:
        evals = laws.evaluations_per_T[method] * T
        stepping = evals * CostLaws.seconds(laws.step["evaluation"], scene.columns)
    return _run_cost(scene, "chain", stepping, stepping or 0.0, records, records)


def check(scene: Scene, settings: Settings) -> Cost:
    """Raise ValueError, before anything runs, if ``scene`` calls for what the model does not
    simulate (damping, contact) or describe (the chain: a laterally tied pair of rows, lateral
    = "chain", free right end, no defects; the engine: no transverse hinge stiffness, no
    energy of a periodic lattice), if the timestep does not divide the record period
    (engine: the given or the scene's; lattice RK4), or if the run is estimated above the
    limits (:func:`cost`, :func:`evs.mjcf_gen.cost.check_cost`) and not ``settings.force``.
    A scene the model does not run is refused naming the models that do run it, if any.

    Returns:
        The run's estimate (:func:`cost`).

    Raises:
        ValueError: as above (:class:`evs.mjcf_gen.cost.TooLargeError` for the estimate).
    """
    refused = _refusal(scene, settings.model)
    if refused is not None:
        why, otherwise = refused
        users = [m for m in MODELS if m != settings.model and _refusal(scene, m) is None]
        allowed = f"allowed with {', '.join(users)}" if users else "no other model runs it either"
        raise ValueError(f"scene {scene.name!r}{why}: {allowed}{otherwise}")
    MODELS[settings.model].check(scene, settings)
    estimate = cost(scene, settings)
    check_cost(estimate, force=settings.force)
    return estimate


def _refusal(scene: Scene, model: str) -> tuple[str, str] | None:
    """Why ``model`` does not run ``scene`` (None: it does): the reason, as it follows the
    scene's name in the message, and another way out than another model ("" if none). The
    message names the models that do run the scene (those with no refusal)."""
    info = MODELS[model]
    used = {"damping": scene.physics.damping > 0, "contact": scene.physics.contact}
    for effect in sorted(e for e, on in used.items() if on and e not in info.effects):
        return f" has {effect}, which the {model} model does not simulate", ""
    return info.refusal(scene)


def _check_timestep(scene: Scene, settings: Settings, what: str = "timestep") -> None:
    """A given timestep must divide the record period (:func:`grid_timestep`)."""
    given = settings.timestep
    if given is not None and given != "auto":
        grid_timestep(given, 1.0 / scene.run.record_rate_hz, what=what)


def _check_engine(scene: Scene, settings: Settings) -> None:
    """The engine's timestep, given or else the scene's, must divide the record period."""
    if settings.timestep is None and scene.run.timestep != "auto":
        settings = dataclasses.replace(settings, timestep=scene.run.timestep)
        _check_timestep(scene, settings, "run.timestep")
    else:
        _check_timestep(scene, settings)


def _engine_refusal(scene: Scene) -> tuple[str, str] | None:
    """What the engine's MJCF cannot express: the transverse hinge stiffness
    (``physics.k_s_over_k``, :data:`evs.mjcf_gen.build.NO_TRANSVERSE_STIFFNESS`), and the
    energy of a periodic lattice (MuJoCo's potential energy has its wrap tendons' tension but
    not the work of the constant wrap forces that balance it, ``evs.mjcf_gen.build``)."""
    if scene.physics.k_s_over_k is not None:
        return f": {NO_TRANSVERSE_STIFFNESS}", ""
    if scene.physics.lateral == "periodic" and "energy" in scene.run.fields:
        return (
            " has lateral = 'periodic' and records energy, which the engine does not give for "
            "it (MuJoCo's potential energy leaves out the constant wrap forces that balance the "
            "wrap tendons' tension)",
            ", or run.fields without 'energy'",
        )
    return None


def _chain_refusal(scene: Scene) -> tuple[str, str] | None:
    """The chain model (S8) is one row tied to its mirror images (S2), y fixed, free at the
    right end (or driven there, ``[drive_right]``), its squares all alike, its springs isotropic: a
    scene is that with lateral = "chain" (2 rows, dofs x, rz), right = "free", no defects and no
    k_s_over_k (as chain_40)."""
    ph = scene.physics
    why = None
    if ph.lateral != "chain":
        why = (
            f"has lateral = {ph.lateral!r} with {scene.rows} rows, which the chain model does not "
            "describe: it is the laterally tied lattice, lateral = 'chain' (2 rows, a row and its "
            "mirror image, dofs x, rz; as chain_40)"
        )
    elif ph.right != "free":
        why = f"has right = {ph.right!r}; the chain model's right end is free"
    elif scene.defects:
        why = "has defects (squares of other mass); the chain model's squares are all alike"
    elif ph.k_s_over_k is not None:
        why = (
            "has physics.k_s_over_k (a transverse hinge stiffness); the chain model's (S8) vertex "
            "springs are isotropic (the lattice model on this scene is the chain with k_s)"
        )
    return None if why is None else (f" {why}", "")


# The laws of each model's row (CostLaws: seconds = a + b n, (a, b)), fitted to
# benchmarks/results/model_cost.json (benchmarks/model_cost.py: medians of 5 on this 2-core
# machine, one BLAS thread; each law the line through the smallest and the largest size
# measured: 240 and 3840 squares for the engine, 240 and 400000 (the 200x2000 lattice)
# for the lattice, 40 and 200000 columns for the chain). Measured, e.g.: the engine's RK4 0.69
# and 8.9 ms a step at 240 and 3840 squares; the lattice's compiled RK4 0.022 and 66 ms a step,
# a DOP853 evaluation 0.031 and 35 ms at 240 and 400000 squares (0.18 ms at 3840), with 91
# evaluations per unit T for the sample's drive.
ENGINE_RK4 = (0.000138, 2.29e-06)  # per step
ENGINE_MUJOCO_RK4 = (2.8e-05, 2.3e-06)
ENGINE_EULER = (5.99e-05, 5.36e-07)
ENGINE_IMPLICITFAST = (3.39e-05, 5.71e-07)
ENGINE_RECORD = (0.0, 5.01e-08)  # per record
LATTICE_RK4 = (0.0, 1.66e-07)  # per step of the compiled RK4
LATTICE_EVALUATION = (1.44e-05, 8.84e-08)  # per right-hand side evaluation of a solve_ivp method
LATTICE_RECORD = (1.3e-05, 1.15e-07)
LATTICE_EVALUATIONS_PER_T = {"DOP853": 90.7, "RK45": 317.0, "RK23": 3490.0}
CHAIN_EVALUATION = (9.2e-05, 1.33e-07)  # n: the chain's columns
CHAIN_RECORD = (2.82e-06, 2.7e-08)  # n: the squares
CHAIN_EVALUATIONS_PER_T = {"DOP853": 56.5}

MODELS: dict[str, Model] = {
    m.name: m
    for m in (
        Model(
            "engine",
            INTEGRATORS,
            frozenset({"method", "timestep"}),
            _run_engine,
            "MuJoCo: the scene's MJCF with the prescribed drive",
            "evs.models.engine",
            effects=frozenset({"damping", "contact"}),
            auto_timestep=True,
            refusal=_engine_refusal,
            check=_check_engine,
            estimate=_cost_engine,
            laws=CostLaws(
                step={
                    "RK4": ENGINE_RK4,
                    "mujoco-RK4": ENGINE_MUJOCO_RK4,
                    "Euler": ENGINE_EULER,
                    "implicitfast": ENGINE_IMPLICITFAST,
                },
                record=ENGINE_RECORD,
            ),
        ),
        Model(
            "lattice",
            (*lattice_ode.METHODS, *lattice_ode.FIXED_STEP),
            frozenset({"method", "timestep", "rtol", "atol", "rhs"}),
            _run_lattice,
            "the same vertex-spring lattice in numpy/numba (the engine's reference)",
            "evs.models.lattice_ode",
            default_method=lattice_ode.DEFAULT_METHOD,
            method_options={
                "timestep": lattice_ode.FIXED_STEP,
                "rtol": lattice_ode.METHODS,
                "atol": lattice_ode.METHODS,
            },
            needs_timestep=lattice_ode.FIXED_STEP,
            refusal=lambda scene: None,  # every scene (k_s_over_k, periodic, energy included)
            check=_check_timestep,
            estimate=_cost_lattice,
            laws=CostLaws(
                step={"RK4": LATTICE_RK4, "evaluation": LATTICE_EVALUATION},
                record=LATTICE_RECORD,
                evaluations_per_T=LATTICE_EVALUATIONS_PER_T,
            ),
        ),
        Model(
            "chain",
            chain.METHODS,
            frozenset({"method", "rtol", "atol", "variant"}),
            _run_chain,
            "the chain model (S8), energy or printed variant",
            "evs.models.chain",
            length_unit=lambda scene: scene.params.a,
            default_method=chain.DEFAULT_METHOD,
            refusal=_chain_refusal,
            check=_check_timestep,
            estimate=_cost_chain,
            laws=CostLaws(
                step={"evaluation": CHAIN_EVALUATION},
                record=CHAIN_RECORD,
                evaluations_per_T=CHAIN_EVALUATIONS_PER_T,
            ),
        ),
    )
}


def cost(scene: Scene, settings: Settings) -> Cost:
    """What the run is estimated to take before it starts (the model's row of
    :data:`MODELS`: its ``estimate`` from its ``laws``): seconds, resident bytes, and its
    records (count, memory) and Trajectory file (8 bytes a value: t, u, v, theta and energy
    if recorded, and :data:`META_BYTES`). Time: the engine's build (:func:`
    evs.mjcf_gen.cost.build_cost`, unless this thread has compiled the structure), the
    stepping (steps, or right-hand side evaluations, times the law per step) and the records;
    numba's compile or cache load (0.2 s to 4 s, once per process) is left out. Memory, 8
    bytes a value:

    - engine: the build's (measured) and the records;
    - lattice: the records, the solver's state (x, y, rz and their rates: at most 6 values a
      square) at each record twice (solve_ivp's list and its array; the RK4's records), the
      RK4's drive at every stage time (3 arrays), a solve_ivp method's stages (16 states),
      and an implicit method's dense Jacobian and its factors (32 bytes an entry);
    - chain: U, theta, V, omega of the row twice (solution and state), and u, v, theta of every
      square;
    - every model: the limits' working set (:data:`LIMITS_VALUES` values a square and record,
      :data:`LIMITS_CHUNK` records at a time).
    """
    return MODELS[settings.model].estimate(scene, settings)


def simulate(
    scene: Scene | str | Path,
    *,
    settings: Settings | None = None,
    progress: bool | None = False,
    **kwargs: Any,
) -> Trajectory:
    """Simulate ``scene`` with the model and settings given, recorded on the scene's grid.

    Args:
        scene: a validated scene (see :func:`load_scene`), or a shipped scene's name or a scene
            file's path (loaded with :func:`load_scene`, no overrides).
        settings: the model and its settings; or give them as keywords
            (``simulate(scene, model="chain", variant="printed")``), not both.
        progress: show a progress bar (engine; None: when stderr is a terminal); unless
            False, a run estimated over ``PROGRESS_ABOVE_S`` (:func:`cost`) first says so in
            one line on stderr (False, the default, as in sweeps and figures, which show their
            own progress: only the engine's build says so).

    Returns:
        A Trajectory whose ``meta`` has every key of :data:`META_KEYS`.

    Raises:
        TypeError: ``scene`` is not a Scene, name or path; settings given twice.
        ValueError: a setting the model does not accept, a scene the model does not describe,
            a timestep that does not divide the record period (:func:`check`); its subclasses
            ``SceneError`` (a name or path that :func:`load_scene` refuses),
            ``UnstableTimestepError`` (a timestep above the stability limit) and
            ``TooLargeError`` (a run estimated above the limits, without ``force``).
        RuntimeError: the solver failed; ``DivergenceError``, the run diverged.
    """
    if isinstance(scene, str | Path):
        scene = load_scene(scene)
    elif not isinstance(scene, Scene):
        raise TypeError(
            f"scene: {scene!r} ({type(scene).__name__}) is not a scene: allowed a Scene "
            "(evs.models.runs.load_scene), a shipped scene's name or a scene file's path"
        )
    if settings is None:
        settings = Settings(**kwargs)
    elif kwargs:
        raise TypeError("give either settings or keyword settings, not both")
    estimate = check(scene, settings)
    if progress is not False:  # one line, if over PROGRESS_ABOVE_S (the engine's build included)
        announce(estimate)
    reaches = {end: drive_reach(scene, end) for end in ("drive", "drive_right")}
    for end, reach in reaches.items():  # said before the run, which may be long
        if reach is not None and reach.barely_started:
            _warn(scene, settings, f"{reach.describe()} (meta['{end}_reach'])")
    traj = MODELS[settings.model].run(scene, settings, progress)
    raw = traj.meta
    meta = {k: raw.get(k) for k in META_KEYS}
    limits = physical_limits(scene, traj.t, traj.u, traj.v, traj.theta)
    meta |= {
        "model": settings.model,
        "variant": raw.get("variant") if "variant" in MODELS[settings.model].options else None,
        "versions": versions(),
        "scene": scene.as_dict(),
        "settings": settings.as_dict(),
        "limits": limits,
        **{f"{end}_reach": None if r is None else r.as_dict() for end, r in reaches.items()},
    }
    meta |= {k: v for k, v in raw.items() if k not in meta}  # model-specific extras
    traj.meta = meta
    if limits["exceeded"]:
        _warn_limits(scene, settings, meta)
    return traj


def _warn(scene: Scene, settings: Settings, what: str) -> None:
    """One warning line on stderr about a run: ``warning: <scene> (<model> model): <what>``."""
    print(f"warning: {scene.name} ({settings.model} model): {what}", file=sys.stderr, flush=True)


def _warn_limits(scene: Scene, settings: Settings, meta: dict[str, Any]) -> None:
    """One line on stderr for a run past the contact or strain limit (``meta["limits"]``). The
    cause it names is a timestep above the stability limit where the run had one (a fixed-step
    run with ``check_timestep`` off: ``meta`` has ``omega_max``), else the missing contact."""
    limits = meta["limits"]
    dt, method, omega = meta.get("timestep"), meta.get("method"), meta.get("omega_max")
    if dt and omega and method in LIMIT and is_above(dt, stability_limit(method, omega)):
        rate = scene.run.record_rate_hz
        why = f"{timestep_cause(dt, method=method, omega_max=omega, record_rate_hz=rate)}; so"
    else:
        why = "the model has no contact, so" if not scene.physics.contact else "so"
    _warn(
        scene,
        settings,
        f"{describe_limits(limits)} (first at t = {limits['t_exceeded'] * 1e3:.4g} ms); "
        f"{why} the records from then on are not physical (meta['limits'])",
    )
