"""The front door to the models: one ``simulate(scene, *, settings)`` for every model.

This module owns:

- the table of models (:data:`MODELS`: ``engine``, ``lattice``, ``chain``), with the methods and
  options each accepts;
- :class:`Settings`, the model and its solver settings, validated against that table;
- the common ``meta`` schema of every Trajectory (:data:`META_KEYS`): model, method, variant,
  timestep or rtol/atol, steps or nfev (each model writes these with
  :func:`evs.models.trajectory.model_meta`), build_s, wall_s, versions, scene, settings, and
  limits (how far the run went against the contact and strain limits of rigid squares on
  hinges, :func:`evs.mjcf_gen.scene.physical_limits`; a run past them says so on stderr);
- what a scene and settings may ask before anything runs (:func:`check`): effects and
  boundaries the model does not describe, a timestep that does not divide the record period,
  and a run estimated above the build-time and memory limits (:func:`cost`; ``force`` runs it);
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

from evs.mjcf_gen.build import NO_TRANSVERSE_STIFFNESS, Cost, build_cost, check_cost
from evs.mjcf_gen.scene import (
    INTEGRATORS,
    Scene,
    SceneError,
    describe_limits,
    grid_timestep,
    parse_timestep,
    physical_limits,
)
from evs.models import chain, engine, lattice_ode
from evs.models.drives import Scaled
from evs.models.scene_drive import drive_of, drive_reach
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
    "limits",  # evs.mjcf_gen.scene.physical_limits of the records
    "drive_reach",  # evs.models.scene_drive.drive_reach: the drive's peak against the record
)


# ---- shipped scenes ------------------------------------------------------------------------
def shipped_scenes() -> list[Path]:
    """The scene files the project ships (``models/scenes/*.toml``), sorted by name."""
    return sorted(SCENES_DIR.glob("*.toml"))


def scene_path(name_or_path: str | Path) -> Path:
    """A scene file: an existing path as given, else the shipped scene of that name."""
    p = Path(name_or_path)
    if p.is_file():
        return p
    if p.suffix in ("", ".toml") and p.parent == Path("."):
        shipped = SCENES_DIR / f"{p.stem}.toml"
        if shipped.is_file():
            return shipped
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
        check_timestep: engine: refuse a timestep above the stability limit.
        force: run a scene estimated above the build-time or memory limits (:func:`cost`).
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
        if self.timestep == "auto" and self.model != "engine":
            raise ValueError(
                f"timestep = 'auto' does not apply to the {self.model} model: it is the "
                "engine's (half its stability limit, rounded down to divide the record period): "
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
class Model:
    """One row of the table of models."""

    name: str
    methods: tuple[str, ...]
    options: frozenset[str]
    run: Callable[[Scene, Settings, bool | None], Trajectory]
    summary: str
    module: str  # the module that implements it (its source is in the cache's code fingerprint)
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


def _run_engine(scene: Scene, s: Settings, progress: bool | None) -> Trajectory:
    return engine.simulate(
        scene,
        timestep=s.timestep,
        integrator=s.method,
        check_timestep=s.check_timestep,
        progress=progress,
    )


def _run_lattice(scene: Scene, s: Settings, progress: bool | None) -> Trajectory:
    t0 = time.perf_counter()
    ode = lattice_ode.LatticeODE(scene)
    build_s = time.perf_counter() - t0
    kw: dict[str, Any] = {"method": s.method or "DOP853", "rhs": s.rhs or "numba"}
    if s.method == "RK4":  # records on the scene's grid itself
        kw["timestep"] = s.timestep
    else:
        kw["rtol"] = s.rtol if s.rtol is not None else 1e-10
        kw["atol"] = s.atol if s.atol is not None else 1e-14
        kw["t_eval"] = scene.run.record_times()
    traj = ode.simulate(**kw)
    traj.meta["build_s"] = build_s + float(traj.meta.get("compile_s", 0.0))
    return traj


def _run_chain(scene: Scene, s: Settings, progress: bool | None) -> Trajectory:
    """The chain model (S8) for a scene: one row of ``scene.columns`` squares with the scene's
    drive, in the scene's own derived ``params.normalized()``. Every row of the Trajectory is the
    chain's row, as (S2) ties them; ``v`` is 0 (no y motion)."""
    t0 = time.perf_counter()
    p = scene.params
    t_eval = scene.run.record_times()
    ch = chain.Chain(n=scene.columns, norm=p.normalized(), variant=s.variant or "energy")
    drive = Scaled(drive_of(scene), length=p.a, time=p.time_scale)
    T = t_eval / p.time_scale
    build_s = time.perf_counter() - t0
    wall = time.perf_counter()
    sol = ch.simulate(
        float(T[-1]),
        drive=drive,
        T_eval=T,
        method=s.method or "DOP853",
        rtol=s.rtol if s.rtol is not None else 1e-10,
        atol=s.atol if s.atol is not None else 1e-12,
    )
    wall = time.perf_counter() - wall
    rows = scene.rows
    u = np.repeat(sol.U[:, None, :] * p.a, rows, axis=1)
    theta = np.repeat(sol.theta[:, None, :], rows, axis=1)
    energy = None
    if "energy" in scene.run.fields and sol.energy is not None:
        energy = sol.energy * p.k * p.a**2 * rows  # per row (k a^2 units) times rows
    meta = sol.meta | {"build_s": build_s, "wall_s": wall}
    return Trajectory(t=t_eval, u=u, v=np.zeros_like(u), theta=theta, meta=meta, energy=energy)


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
        ),
        Model(
            "lattice",
            (*lattice_ode.METHODS, "RK4"),
            frozenset({"method", "timestep", "rtol", "atol", "rhs"}),
            _run_lattice,
            "the same vertex-spring lattice in numpy/numba (the engine's reference)",
            "evs.models.lattice_ode",
            default_method="DOP853",
            method_options={
                "timestep": lattice_ode.FIXED_STEP,
                "rtol": lattice_ode.METHODS,
                "atol": lattice_ode.METHODS,
            },
            needs_timestep=lattice_ode.FIXED_STEP,
        ),
        Model(
            "chain",
            chain.METHODS,
            frozenset({"method", "rtol", "atol", "variant"}),
            _run_chain,
            "the chain model (S8), energy or printed variant",
            "evs.models.chain",
            lambda scene: scene.params.a,
        ),
    )
}


def _records(scene: Scene) -> int:
    """The number of records (``len(scene.run.record_times())``, without making them)."""
    return math.floor(scene.run.duration * scene.run.record_rate_hz + 1e-9) + 1


def cost(scene: Scene, settings: Settings) -> Cost:
    """What the run is estimated to take before it steps: the engine's build, compile and
    stability analysis (time and resident memory, :func:`evs.mjcf_gen.build.build_cost`) plus
    its records; the lattice and chain build nothing that costs time (not estimated), their
    memory is the records and the solver's state at each record, 8 bytes a value:

    - engine: u, v, theta: 3 values per square and record;
    - lattice: those 3, and the state (x, y, rz and their rates: at most 6) at each record;
    - chain: U, theta, V, omega of the row twice (solution and state), and u, v, theta of every
      square.
    """
    n, nrec = scene.rows * scene.columns, _records(scene)
    size = f"{scene.rows}x{scene.columns}"
    if settings.model == "engine":
        build = build_cost(scene)
        return Cost(build.what, build.seconds, build.nbytes + 8 * 3 * n * nrec, build.basis)
    basis = f"{nrec} records and the solver's state at each, evs.models.runs.cost"
    if settings.model == "lattice":
        return Cost(f"running {size} lattice model", None, 8 * 9 * n * nrec, basis)
    nbytes = 8 * (8 * scene.columns + 3 * n) * nrec
    return Cost(f"running {size} chain model", None, nbytes, basis)


def check(scene: Scene, settings: Settings) -> None:
    """Raise ValueError, before anything runs, if ``scene`` calls for what the model does not
    simulate (damping, contact) or describe (the chain: a laterally tied pair of rows, lateral
    = "chain", free right end, no defects; the engine: no transverse hinge stiffness, no
    energy of a periodic lattice), if the timestep does not divide the record period
    (engine: the given or the scene's; lattice RK4), or if the run is estimated above the
    limits (:func:`cost`, :func:`evs.mjcf_gen.build.check_cost`) and not ``settings.force``.
    A scene the model does not run is refused naming the models that do run it, if any.

    Raises:
        ValueError: as above (:class:`evs.mjcf_gen.build.TooLargeError` for the estimate).
    """
    refused = _refusal(scene, settings.model)
    if refused is not None:
        why, otherwise = refused
        users = [m for m in MODELS if m != settings.model and _refusal(scene, m) is None]
        allowed = f"allowed with {', '.join(users)}" if users else "no other model runs it either"
        raise ValueError(f"scene {scene.name!r}{why}: {allowed}{otherwise}")
    given = settings.timestep
    what = "timestep"
    if given is None and settings.model == "engine" and scene.run.timestep != "auto":
        given, what = scene.run.timestep, "run.timestep"
    if given is not None and given != "auto":
        grid_timestep(given, 1.0 / scene.run.record_rate_hz, what=what)
    check_cost(cost(scene, settings), force=settings.force)


def _refusal(scene: Scene, model: str) -> tuple[str, str] | None:
    """Why ``model`` does not run ``scene`` (None: it does): the reason, as it follows the
    scene's name in the message, and another way out than another model ("" if none). The
    message names the models that do run the scene (those with no refusal)."""
    info = MODELS[model]
    used = {"damping": scene.physics.damping > 0, "contact": scene.physics.contact}
    for effect in sorted(e for e, on in used.items() if on and e not in info.effects):
        return f" has {effect}, which the {model} model does not simulate", ""
    if model == "chain":
        return _chain_refusal(scene)
    if model == "engine":
        return _engine_refusal(scene)
    return None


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
    right end, its squares all alike, its springs isotropic: a scene is that with lateral =
    "chain" (2 rows, dofs x, rz), right = "free", no defects and no k_s_over_k (as chain_40)."""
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
        progress: show a progress bar (engine; None: when stderr is a terminal).

    Returns:
        A Trajectory whose ``meta`` has every key of :data:`META_KEYS`.

    Raises:
        TypeError: ``scene`` is not a Scene, name or path; settings given twice.
        ValueError: a setting the model does not accept, a scene the model does not describe,
            a timestep that is unstable or does not divide the record period, or a run
            estimated above the limits (:func:`check`).
        RuntimeError: the run diverged or the solver failed.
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
    check(scene, settings)
    reach = drive_reach(scene)
    if reach is not None and reach.barely_started:  # said before the run, which may be long
        _warn(scene, settings, f"{reach.describe()} (meta['drive_reach'])")
    traj = MODELS[settings.model].run(scene, settings, progress)
    raw = traj.meta
    meta = {k: raw.get(k) for k in META_KEYS}
    limits = physical_limits(scene, traj.t, traj.u, traj.v, traj.theta)
    meta |= {
        "model": settings.model,
        "variant": raw.get("variant") if settings.model == "chain" else None,
        "versions": versions(),
        "scene": scene.as_dict(),
        "settings": settings.as_dict(),
        "limits": limits,
        "drive_reach": None if reach is None else reach.as_dict(),
    }
    meta |= {k: v for k, v in raw.items() if k not in meta}  # model-specific extras
    traj.meta = meta
    if limits["exceeded"]:
        _warn_limits(scene, settings, limits)
    return traj


def _warn(scene: Scene, settings: Settings, what: str) -> None:
    """One warning line on stderr about a run: ``warning: <scene> (<model> model): <what>``."""
    print(f"warning: {scene.name} ({settings.model} model): {what}", file=sys.stderr, flush=True)


def _warn_limits(scene: Scene, settings: Settings, limits: dict[str, Any]) -> None:
    """One line on stderr for a run past the contact or strain limit (``meta["limits"]``)."""
    nocontact = "the model has no contact, so" if not scene.physics.contact else "so"
    _warn(
        scene,
        settings,
        f"{describe_limits(limits)} (first at t = {limits['t_exceeded'] * 1e3:.4g} ms); "
        f"{nocontact} the records from then on are not physical (meta['limits'])",
    )
