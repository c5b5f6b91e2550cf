"""The front door to the models: one ``simulate(scene, *, settings)`` for every model.

This module owns:

- :class:`Settings`, the model and its solver settings, validated against the table of models
  (:data:`evs.models.registry.MODELS`: ``engine``, ``lattice``, ``chain``, each row defined
  beside its model, with the methods and options it accepts, its refusals and cost law; a
  row can also be given itself, ``Settings(model=row)``);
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

The record grid is ``scene.run.record_times()``, the same for every model. A run starts from
rest at t = 0, or from a state (``initial_state``: an :class:`evs.models.state.State` of the
model, e.g. an earlier run's ``Trajectory.final_state()``) at one of the grid's times, and
goes on to the scene's duration.

Example::

    from evs.models.runs import load_scene, simulate
    scene = load_scene("sample_6x40", {"drive.u_max_mm": 3.11, "drive.v_max_mm_s": 524})
    traj = simulate(scene, model="lattice", method="RK4")
"""

from __future__ import annotations

import dataclasses
import math
import sys
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from evs.mjcf_gen.cost import Cost, announce, check_cost
from evs.mjcf_gen.files import shipped_or_path
from evs.mjcf_gen.limits import describe_limits, physical_limits
from evs.mjcf_gen.scene import Scene, SceneError, parse_timestep
from evs.mjcf_gen.stability import LIMIT
from evs.models.chain import check_variant
from evs.models.divergence import is_above, stability_limit, timestep_cause
from evs.models.model import Model
from evs.models.registry import MODELS, model_of
from evs.models.scene_drive import drive_reach
from evs.models.state import State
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
    "initial_state",  # the state the run started from (its t, model, layout), None from rest
    "launched",  # the sign of theta each driven end launched (launched_signs)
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


# ---- the settings of a run -----------------------------------------------------------------
@dataclass(frozen=True)
class Settings:
    """A model and its solver settings. ``None`` means the model's default.

    Attributes:
        model: ``engine``, ``lattice`` or ``chain`` (a name in
            :data:`evs.models.registry.MODELS`), or a model's row itself
            (:class:`evs.models.model.Model`, registered on the way; kept as its name).
        method: engine: integrator (default the scene's ``run.integrator``); lattice and
            chain: a ``solve_ivp`` method or ``RK4`` (compiled fixed step).
        timestep: engine (default the scene's), lattice and chain ``RK4``: seconds, ``"T_rec/N"``
            (the record period over a whole number N) or, engine only, ``"auto"``
            (:func:`evs.mjcf_gen.scene.parse_timestep`); a number within
            :data:`evs.mjcf_gen.scene.DIVIDES_RTOL` of T_rec/n is run as T_rec/n
            (``meta["timestep_given"]`` keeps it as given).
        rtol, atol: ``solve_ivp`` tolerances (atol in the state's units: SI for the lattice,
            normalised for the chain).
        variant: chain only, ``energy``, ``printed`` or ``eq1`` (default ``energy``).
        rhs: lattice only, ``numba`` (compiled, default) or ``numpy`` (the reference).
        check_timestep: fixed-step methods: refuse a timestep above the stability limit
            (:mod:`evs.models.divergence`); if False, run, and stop a run that diverges.
        force: run a scene estimated above the time, memory or output limits (:func:`cost`).
            It changes no result, so :meth:`as_dict` (the run's key) leaves it out.

    Raises:
        ValueError: an unknown model or method, an option that does not apply to the model or
            to its method (``rtol`` with the lattice's fixed-step ``RK4``), a value out of range.
        TypeError: a timestep that is not a number, ``"auto"`` or ``"T_rec/N"``.
    """

    model: str | Model = "engine"
    method: str | None = None
    timestep: float | str | None = None
    rtol: float | None = None
    atol: float | None = None
    variant: str | None = None
    rhs: str | None = None
    check_timestep: bool = True
    force: bool = False

    def __post_init__(self) -> None:
        if not isinstance(self.model, str | Model):
            raise ValueError(f"model = {self.model!r}: allowed {', '.join(MODELS)} or a Model")
        info = model_of(self.model)
        object.__setattr__(self, "model", info.name)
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
            check_variant(self.variant)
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


def cost(scene: Scene, settings: Settings) -> Cost:
    """What the run is estimated to take before it starts (the model's row of
    :data:`MODELS`: its ``estimate`` from its ``laws``): seconds, resident bytes, and its
    records (count, memory) and Trajectory file (8 bytes a value: t, u, v, theta, and energy
    and the velocities if recorded, and :data:`evs.models.model.META_BYTES`). Time: the
    engine's build (:func:`evs.mjcf_gen.cost.build_cost`, unless this thread has compiled
    the structure), the stepping (steps, or right-hand side evaluations, times the law per
    step) and the records; numba's compile or cache load (0.2 s to 4 s, once per process) is
    left out. Memory, 8 bytes a value:

    - engine: the build's (measured) and the records;
    - lattice: the records, the solver's state (x, y, rz and their rates: at most 6 values a
      square) at each record twice (solve_ivp's list and its array; the RK4's records), the
      RK4's drives at every stage time (5 arrays), a solve_ivp method's stages (16 states),
      and an implicit method's dense Jacobian and its factors (32 bytes an entry);
    - chain: U, theta, V, omega of the row twice (solution and state), and u, v, theta of every
      square;
    - every model: the limits' working set (:data:`evs.models.model.LIMITS_VALUES` values a
      square and record, :data:`evs.mjcf_gen.limits.LIMITS_CHUNK` records at a time).
    """
    return MODELS[settings.model].estimate(scene, settings)


def simulate(
    scene: Scene | str | Path,
    *,
    settings: Settings | None = None,
    progress: bool | None = False,
    initial_state: State | None = None,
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
        initial_state: run from this state (an :class:`evs.models.state.State` of the model
            and scene, e.g. ``traj.final_state()`` of an earlier run) at its time, one of the
            record grid's, to the scene's duration, the drives continued on the scene's own
            clock; the records start with it. Default: from rest at t = 0. A fixed-step run
            continued from a state is the whole run to the bit.

    Returns:
        A Trajectory whose ``meta`` has every key of :data:`META_KEYS`, and whose ``state``
        is the model's state at the last record (:meth:`Trajectory.final_state`).

    Raises:
        TypeError: ``scene`` is not a Scene, name or path; settings given twice.
        ValueError: a setting the model does not accept, a scene the model does not describe,
            a timestep that does not divide the record period (:func:`check`); its subclasses
            ``SceneError`` (a name or path that :func:`load_scene` refuses),
            ``UnstableTimestepError`` (a timestep above the stability limit) and
            ``TooLargeError`` (a run estimated above the limits, without ``force``) and
            ``StateError`` (an initial_state of another model or scene, or not at a record
            time).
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
    if initial_state is not None and not isinstance(initial_state, State):
        raise TypeError(
            f"initial_state: {initial_state!r} ({type(initial_state).__name__}) is not a "
            "State: allowed evs.models.state.State, e.g. an earlier run's traj.final_state()"
        )
    traj = MODELS[settings.model].run(scene, settings, progress, initial_state)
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
        "initial_state": None if initial_state is None else initial_state.as_meta(),
        "launched": launched_signs(scene, traj),
        **{f"{end}_reach": None if r is None else r.as_dict() for end, r in reaches.items()},
    }
    meta |= {k: v for k, v in raw.items() if k not in meta}  # model-specific extras
    traj.meta = meta
    if limits["exceeded"]:
        _warn_limits(scene, settings, meta)
    return traj


# a rotation below this (rad) counts as none launched: rounding of a symmetric run (theta0 = 0,
# no rotation prescribed) stays many orders below it, any pulse far above
LAUNCHED_MIN_RAD = 1e-9


def launched_signs(scene: Scene, traj: Trajectory) -> dict[str, int | None]:
    """The sign of the rotation (paper convention) that each driven end launched: +1, -1, or
    0 where none above :data:`LAUNCHED_MIN_RAD` (None where that end is not driven). An end's
    pulse is read on its side of the lattice (its half, with both ends driven), past the
    driven column and its neighbour: the sign of theta where ``|theta|`` first reaches half
    of its largest there, over the records."""
    n = scene.columns
    ends = {"drive": scene.drive.kind != "none", "drive_right": scene.right_driven}
    both = all(ends.values())
    cols = {
        "drive": slice(2, n // 2 if both else n),
        "drive_right": slice(n // 2 if both else 0, n - 2),
    }
    out: dict[str, int | None] = {}
    for end, driven in ends.items():
        if not driven:
            out[end] = None
            continue
        th = traj.theta[:, :, cols[end]].reshape(len(traj.t), -1)
        if th.size == 0:
            out[end] = 0
            continue
        peak = np.abs(th).max(axis=1)
        top = float(peak.max()) if np.isfinite(peak).all() else math.nan
        if not top > LAUNCHED_MIN_RAD:
            out[end] = 0
            continue
        k = int(np.argmax(peak >= 0.5 * top))
        out[end] = 1 if th[k, int(np.argmax(np.abs(th[k])))] > 0 else -1
    return out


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
