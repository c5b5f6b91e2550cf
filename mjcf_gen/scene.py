"""Scene: the lattice, its parameters, the effects to simulate, the drive and the run settings.

A scene is read from TOML (stdlib ``tomllib``) and validated: an unknown key, a value without
its unit, or a value out of range raises :class:`SceneError` naming the file, the key and what
is allowed. Units are never guessed: dimensional keys carry a unit suffix (``u_max_mm``,
``duration_ms``, ``record_rate_hz``, ...), and every value is stored in SI.

Sections::

    [lattice]  rows, columns, preset, parameter overrides (theta0_deg, l_mm, m_g, J_g_mm2,
               k_N_m, k_theta_N_m_rad, or their SI forms), and defects (heavier or lighter
               squares: [{row, column, mass_factor}])
    [physics]  dofs = ["x", "y", "rz"] or ["x", "rz"]; lateral = "free" | "chain" | "mirror" |
               "periodic"; right = "free" | "fixed"; contact (bool); damping_N_m_s_rad (or
               damping = 0: none); visual (bool); k_s_over_k (the hinges' transverse
               stiffness over k; absent: the isotropic vertex spring)
    [drive]    kind, a row of the table of drive kinds (evs.mjcf_gen.drive_kinds: "impact",
               "soliton", "sech", "table", "none", each defined in evs.models.drives), and
               that kind's keys (impact: u_max, v_max and t0, the time of peak velocity,
               "auto" by default: 3 tau, which starts from rest)
    [drive_right]  the drive of the last column, pushing toward -x: the keys of [drive]
               (no table: the last column is not driven); not with right = "fixed"
    [run]      duration_ms, integrator, timestep ("auto" or seconds), record_rate_hz, fields

Lateral ``chain`` realises the chain model's constraint (S2): two rows, a row and its mirror
image, y fixed, and the vertical hinges between them with twice the stiffness, because each
square of the chain has two vertical hinges (above and below) to squares in the same state.
Lateral ``mirror`` is the same pair of rows with y free: the laterally periodic lattice in its
mirror-symmetric motions, which include every homogeneous deformation (the row spacing changes
by the same amount at both of a square's vertical hinges), laterally stress-free.
Lateral ``periodic`` is the laterally periodic lattice itself, in all its motions, with its
period fixed at rows x a (``mirror``'s period follows its rows' spacing): an even number of
rows, the top row hinged to the bottom row's image one period up
(:class:`evs.mjcf_gen.lattice.Lattice`, ``periodic``), y free or held.

``k_s_over_k`` selects the anisotropic hinge law: the vertex spring's force on vertex a is
``(k n n^T + k_s t t^T) g``, with g the hinge's gap, n its rest ligament axis (the line joining
the two squares' rest centres: x for a horizontal hinge, y for a vertical one) and t the
perpendicular; ``k_s = k`` is the isotropic spring, which is what a scene without the key has.

``right = "fixed"`` clamps the last column (x, y and rz held: no joints there), as the driven
column is clamped but for its prescribed x: with it a slow drive compresses the lattice
quasi-statically (Fig. S9).
"""

from __future__ import annotations

import copy
import difflib
import math
import re
import tomllib
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np

from evs.mjcf_gen import drive_kinds
from evs.mjcf_gen.digest import digest
from evs.mjcf_gen.drive_kinds import Key
from evs.mjcf_gen.lattice import Hinges, Lattice
from evs.mjcf_gen.params import PRESETS, Params, preset
from evs.mjcf_gen.units import (
    ANGLE,
    DAMPING,
    FREQ,
    INERTIA,
    LENGTH,
    MASS,
    STIFFNESS,
    TIME,
    TORSION,
    base_of,
)

DOFS = (("x", "y", "rz"), ("x", "rz"))
LATERAL = ("free", "chain", "mirror", "periodic")
RIGHT = ("free", "fixed")
INTEGRATORS = ("RK4", "Euler", "implicitfast", "mujoco-RK4")
# what a run may record: displacements and rotation, energy, and the velocities (u_t, v_t m/s,
# theta_t rad/s), which every model has in its state
FIELDS = ("u", "v", "theta", "energy", "u_t", "v_t", "theta_t")


class SceneError(ValueError):
    """A scene that cannot be used, with the file and key that make it so."""


# [lattice] parameter overrides: base name -> (units, Params field)
_PARAM_KEYS = {
    "theta0": (ANGLE, "theta0"),
    "l": (LENGTH, "l"),
    "m": (MASS, "m"),
    "J": (INERTIA, "J"),
    "k": (STIFFNESS, "k"),
    "k_theta": (TORSION, "k_theta"),
}


# The unit each quantity is usually written in (the shipped scenes'): what an unknown unit
# suffix (``u_max_inch``) is pointed to.
_USUAL_UNIT = {
    "theta0": "deg",
    "l": "mm",
    "m": "g",
    "J": "g_mm2",
    "k": "N_m",
    "k_theta": "N_m_rad",
    "damping": "N_m_s_rad",
    "duration": "ms",
    "record_rate": "hz",
}
# How a value's Python type is named in a message ("is not an integer").
_KIND_NAMES = {
    int: "an integer",
    float: "a number",
    str: "a string",
    bool: "true or false",
    list: "a list",
    dict: "a table",
}


def _spell(units: dict[str, float], base: str) -> str:
    return ", ".join(f"{base}_{u}" for u in units)


def _kind_name(kind: type | tuple[type, ...]) -> str:
    kinds = (kind,) if isinstance(kind, type) else kind
    return " or ".join(_KIND_NAMES.get(k, k.__name__) for k in kinds)


def suggest(
    key: str,
    accepted: list[str],
    quantities: Mapping[str, Mapping[str, float]],
    usual: Mapping[str, str] | None = None,
) -> str:
    """What to say about a ``key`` that is not in ``accepted``: ``did you mean X?``, X the
    closest accepted key (``difflib``), or, where the key is a quantity with an unknown unit
    suffix (``u_max_inch``, closest to a spelling of ``u_max`` or to nothing), the quantity's
    usual spelling (``u_max_mm``: ``usual``, base -> unit, else the shipped scenes' units);
    else the accepted keys."""
    usual = {**_USUAL_UNIT, **(usual or {})}
    close = difflib.get_close_matches(key, accepted, n=1, cutoff=0.6)
    for base in sorted(quantities, key=len, reverse=True):
        spellings = [f"{base}_{u}" for u in quantities[base]]
        if key.startswith(f"{base}_") and (not close or close[0] in spellings):
            spelled = f"{base}_{usual[base]}"
            return f"did you mean {spelled}? ({base} is written {', '.join(spellings)})"
    if close:
        return f"did you mean {close[0]}?"
    return f"allowed {', '.join(accepted)}"


class _Reader:
    """Takes keys out of one TOML table and reports problems with file and dotted key.

    Messages name a key and its value as the scene wrote them (``drive.u_max_mm = -4.1``),
    never the SI value the scene stores."""

    def __init__(self, source: str, section: str, table: Any):
        if not isinstance(table, dict):
            raise SceneError(f"{source}: [{section}] must be a table")
        self.source, self.section, self.table = source, section, dict(table)
        # quantity base -> (the key as written, the value as written)
        self.written: dict[str, tuple[str, Any]] = {}

    def err(self, key: str, msg: str) -> SceneError:
        return SceneError(f"{self.source}: {self.section}.{key}: {msg}")

    def err_value(self, key: str, msg: str) -> SceneError:
        """An error about the value of ``key`` (a quantity's base or a plain key): names the
        key and the value as written, ``section.key = value msg``."""
        wkey, raw = self.written.get(key, (key, None))
        return SceneError(f"{self.source}: {self.section}.{wkey} = {raw!r} {msg}")

    def expect(
        self,
        plain: tuple[str, ...],
        quantities: Mapping[str, Mapping[str, float]],
        elsewhere: Callable[[str], str] = lambda key: "",
        usual: Mapping[str, str] | None = None,
    ) -> None:
        """Refuse, before anything is read, a key that is neither one of ``plain`` nor a
        spelling of one of ``quantities`` (base -> units; a bare base is left to
        :meth:`quantity`, which asks for the unit), with a suggestion (:func:`suggest`, with
        ``usual`` units); ``elsewhere(key)`` says where the key would belong (another drive
        kind's)."""
        accepted = [*plain, *(f"{b}_{u}" for b, units in quantities.items() for u in units)]
        for key in self.table:
            if key not in accepted and key not in quantities:
                raise SceneError(
                    f"{self.source}: {self.section}.{key} is not a key{elsewhere(key)}: "
                    f"{suggest(key, accepted, quantities, usual)}"
                )

    def take(self, key: str, kind: type | tuple[type, ...], default: Any = ...) -> Any:
        if key not in self.table:
            if default is ...:
                raise self.err(key, "is missing")
            return default
        value = self.table.pop(key)
        if kind is float and isinstance(value, int) and not isinstance(value, bool):
            value = float(value)
        if not isinstance(value, kind) or (kind is not bool and isinstance(value, bool)):
            raise self.err(key, f"{value!r} is not {_kind_name(kind)}")
        return value

    def quantity(self, base: str, units: dict[str, float], default: Any = ...) -> float | None:
        """A dimensional value given as ``base_<unit>``, converted to SI (the key and value
        as written are kept for messages: :meth:`err_value`)."""
        given = [u for u in units if f"{base}_{u}" in self.table]
        if base in self.table:
            raise self.err(base, f"has no unit: write one of {_spell(units, base)}")
        if len(given) > 1:
            raise self.err(base, f"given twice ({_spell({u: 1 for u in given}, base)})")
        if not given:
            if default is ...:
                raise self.err(base, f"is missing: write one of {_spell(units, base)}")
            return default
        key = f"{base}_{given[0]}"
        self.written[base] = (key, self.table[key])
        value = self.take(key, float)
        if not math.isfinite(value):
            raise self.err_value(base, "is not finite")
        return value * units[given[0]]

    def choice(self, key: str, allowed: tuple[str, ...], default: Any = ...) -> str:
        value = self.take(key, str, default)
        if value not in allowed:
            raise self.err(key, f"{value!r} is not allowed: allowed {', '.join(allowed)}")
        return value

    def positive(self, key: str, value: float | None, *, allow_zero: bool = False) -> float | None:
        """``value`` if it is > 0 (>= 0 with ``allow_zero``), else an error naming ``key``
        (a quantity's base or a plain key) and its value as written."""
        if value is None:
            return None
        if value < 0 or (value == 0 and not allow_zero):
            bound = ">= 0" if allow_zero else "> 0"
            self.written.setdefault(key, (key, value))
            raise self.err_value(key, f"is out of range: allowed {bound}")
        return value

    def done(self) -> None:
        if self.table:
            key = sorted(self.table)[0]
            raise SceneError(f"{self.source}: {self.section}.{key} is not a key")


@dataclass(frozen=True)
class Physics:
    """The effects a scene simulates: degrees of freedom, lateral boundary, contact, damping,
    visual geoms."""

    dofs: tuple[str, ...] = ("x", "y", "rz")
    lateral: str = "free"
    right: str = "free"
    contact: bool = False
    damping: float = 0.0
    visual: bool = False
    k_s_over_k: float | None = None  # None: the isotropic vertex spring (k_s = k)


@dataclass(frozen=True)
class DriveSpec:
    """A drive, as data (SI): ``[drive]``'s of the first column, ``[drive_right]``'s of the last
    one, read by its kind's keys (:mod:`evs.mjcf_gen.drive_kinds`); its kind's ``signal``
    builds it (``evs.models.scene_drive.from_spec``).

    Attributes:
        kind: the drive kind's name (a row of :data:`evs.mjcf_gen.drive_kinds.DRIVE_KINDS`).
        values: its keys' values, SI, by the keys' names.
        rotates: whether it prescribes its column's rotation (the kind's ``rotates`` of
            ``values``): the one answer every model reads.
    """

    kind: str = "none"
    values: dict[str, Any] = field(default_factory=dict)
    rotates: bool = False


@dataclass(frozen=True)
class RunSpec:
    """Run settings. ``timestep`` is seconds or ``"auto"``; ``record_rate_hz`` is the output
    rate of the recorded ``fields``."""

    duration: float = 20e-3  # s
    integrator: str = "RK4"
    timestep: float | str = "auto"  # s
    record_rate_hz: float = 3000.0
    fields: tuple[str, ...] = ("u", "v", "theta")

    def record_times(self) -> np.ndarray:
        """The record grid every model writes, s: every record period from 0 to the duration
        (the last record at or just before it)."""
        nrec = int(np.floor(self.duration * self.record_rate_hz + 1e-9))
        return np.arange(nrec + 1) / self.record_rate_hz


# A timestep divides the record period when period/timestep is an integer to this relative
# error (a period/n written out to 17 digits is off by ~1e-16; a timestep that is not period/n
# is off by at least 1/n).
DIVIDES_RTOL = 1e-9


def record_substeps(timestep: float, period: float, *, what: str = "timestep") -> int:
    """``period / timestep`` when it is an integer n to :data:`DIVIDES_RTOL` (the timestep is
    then T_rec/n to that relative error, and is used as exactly T_rec/n: :func:`grid_timestep`),
    else ValueError naming ``what`` (the timestep as the user gave it: ``--timestep``,
    ``run.timestep``) and the nearest timesteps that divide the record period, above and below,
    in full precision (``repr``: typed back, they are accepted) and as ``T_rec/n``: another
    timestep would put the records off the record grid.

    Raises:
        ValueError: the timestep is not > 0 or does not divide the record period.
    """
    if not (math.isfinite(timestep) and timestep > 0):
        raise ValueError(f"{what} = {timestep!r} s is out of range: allowed > 0")
    ratio = period / timestep
    n = max(1, round(ratio))
    if abs(ratio - n) <= DIVIDES_RTOL * n:
        return n
    ns = sorted({max(1, math.floor(ratio)), math.ceil(ratio)})
    near = " or ".join(f"{period / k!r} s (T_rec/{k})" for k in ns)
    raise ValueError(
        f"{what} = {timestep!r} s does not divide the record period T_rec = {period:.6g} s "
        f"({1 / period:.6g} Hz), so the records would be off the record grid: allowed "
        f"T_rec/n, e.g. {near}"
    )


# A timestep written as a fraction of the record period T_rec = 1/record_rate_hz: "T_rec/N",
# N a whole number >= 1 (spaces around the slash allowed), e.g. "T_rec/8".
TIMESTEP_FRACTION = re.compile(r"T_rec\s*/\s*(\d+)")
TIMESTEP_GRAMMAR = "seconds > 0 (a number), 'auto' or 'T_rec/N' (N a whole number >= 1)"


def parse_timestep(value: Any, *, what: str = "timestep") -> float | str:
    """A timestep as given, validated: seconds > 0 (an int or float, returned as float),
    ``"auto"`` (the engine's: half its stability limit, rounded down to divide the record
    period) or ``"T_rec/N"`` (:data:`TIMESTEP_FRACTION`; returned as ``"T_rec/N"``).

    Raises:
        TypeError: ``value`` is neither a number nor a string (a bool, a list), or a string
            that is neither ``"auto"`` nor ``T_rec/N`` (``"1e-4"``: write the number).
        ValueError: a number that is not finite and > 0, or ``T_rec/0``.
    """
    if isinstance(value, int | float) and not isinstance(value, bool):
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"{what} = {value!r} s is out of range: allowed {TIMESTEP_GRAMMAR}")
        return float(value)
    if isinstance(value, str):
        if value == "auto":
            return value
        m = TIMESTEP_FRACTION.fullmatch(value.strip())
        if m is not None:
            if int(m.group(1)) < 1:
                raise ValueError(f"{what} = {value!r} is out of range: allowed T_rec/N, N >= 1")
            return f"T_rec/{int(m.group(1))}"
    raise TypeError(
        f"{what} = {value!r} ({type(value).__name__}) is not a timestep: allowed {TIMESTEP_GRAMMAR}"
    )


def grid_timestep(
    value: float | str, period: float, *, what: str = "timestep"
) -> tuple[float, int]:
    """The timestep used for ``value`` (seconds or ``"T_rec/N"``, :func:`parse_timestep`) on a
    record grid of ``period`` s: ``(period / n, n)``, n the substeps per record period. A
    number within :data:`DIVIDES_RTOL` of a divisor is snapped to it (the models say so in
    ``meta["timestep_given"]``, the value as given, next to ``meta["timestep"]``, the one used).

    Raises:
        TypeError, ValueError: as :func:`parse_timestep` (``"auto"`` is not resolved here), or
            a number that does not divide the period (:func:`record_substeps`).
    """
    value = parse_timestep(value, what=what)
    if value == "auto":
        raise ValueError(f"{what} = 'auto' is resolved by the engine: allowed seconds or T_rec/N")
    if isinstance(value, str):
        n = int(TIMESTEP_FRACTION.fullmatch(value).group(1))
    else:
        n = record_substeps(value, period, what=what)
    return period / n, n


@dataclass(frozen=True)
class Scene:
    """A validated scene. ``raw`` keeps the TOML content (for hashing, overrides and output)."""

    name: str
    rows: int
    columns: int
    preset: str
    overrides: dict[str, float]
    physics: Physics
    drive: DriveSpec
    run: RunSpec
    raw: dict[str, Any]
    source: str = "<scene>"
    defects: tuple[tuple[int, int, float], ...] = ()  # (row, column, mass factor)
    # the last column's drive ([drive_right]), pushing toward -x; kind "none": not driven
    drive_right: DriveSpec = field(default_factory=DriveSpec)

    @property
    def right_driven(self) -> bool:
        """Whether the last column is driven (``[drive_right]`` of a kind other than none)."""
        return self.drive_right.kind != "none"

    # ---- loading ---------------------------------------------------------------------------
    @classmethod
    def load(cls, path: str | Path) -> Scene:
        """Read and validate a scene file."""
        p = Path(path)
        try:
            with open(p, "rb") as fh:
                raw = tomllib.load(fh)
        except FileNotFoundError:
            raise SceneError(f"{p}: no such scene file") from None
        except tomllib.TOMLDecodeError as exc:
            raise SceneError(f"{p}: not valid TOML: {exc}") from None
        return cls.from_dict(raw, name=p.stem, source=str(p))

    @classmethod
    def from_dict(cls, raw: dict[str, Any], *, name: str, source: str = "<scene>") -> Scene:
        """Validate a scene given as the dict TOML would produce.

        Each section has its reader (``_read_<section>``); they run in the order of the
        sections, so the first problem found is the one reported."""
        raw = copy.deepcopy(raw)
        _read_top(_Reader(source, "scene", raw))
        lat = _read_lattice(_Reader(source, "lattice", raw.get("lattice", {})))
        physics = _read_physics(_Reader(source, "physics", raw.get("physics", {})), lat.rows)
        drive = _read_drive(_Reader(source, "drive", raw.get("drive", {"kind": "none"})), source)
        right = DriveSpec()
        if "drive_right" in raw:
            right = _read_drive(_Reader(source, "drive_right", raw["drive_right"]), source)
            _check_right_drive(source, physics, right, lat)
        run = _read_run(_Reader(source, "run", raw.get("run", {})))
        return cls(
            name=name,
            rows=lat.rows,
            columns=lat.columns,
            preset=lat.preset,
            overrides=lat.overrides,
            defects=lat.defects,
            physics=physics,
            drive=drive,
            run=run,
            raw=raw,
            source=source,
            drive_right=right,
        )

    # ---- overrides -------------------------------------------------------------------------
    def with_overrides(self, settings: Mapping[str, Any] | Sequence[str]) -> Scene:
        """A new scene with overrides applied: a mapping ``{"section.key": value}``, or the
        CLI's ``--set`` strings ``["section.key=value", ...]`` (values parsed as TOML).

        Raises:
            TypeError: ``settings`` is neither a mapping nor a list of strings.
            SceneError: a malformed setting, an unknown key or a bad value.
        """
        raw = copy.deepcopy(self.raw)
        if isinstance(settings, Mapping):
            items = settings.items()
        elif isinstance(settings, list | tuple) and all(isinstance(x, str) for x in settings):
            items = map(_split_setting, settings)
        else:
            raise TypeError(
                f"overrides: {settings!r} ({type(settings).__name__}) is not allowed: allowed a "
                "dict {'section.key': value} or a list of 'section.key=value' strings"
            )
        for dotted, value in items:
            section, _, key = dotted.partition(".")
            if not key or section not in SECTIONS:
                raise SceneError(
                    f"override {dotted!r}: allowed section.key with section {', '.join(SECTIONS)}"
                )
            table = raw.setdefault(section, {})
            # a new unit suffix replaces the old spelling of the same quantity
            base = base_of(key)
            for old in [k for k in table if base_of(k) == base and k != key]:
                del table[old]
            table[key] = value
        source = (
            self.source if self.source.endswith(" (with --set)") else f"{self.source} (with --set)"
        )
        return Scene.from_dict(raw, name=self.name, source=source)

    # ---- derived ---------------------------------------------------------------------------
    @property
    def params(self) -> Params:
        """The dimensional parameters: the preset with this scene's overrides (frozen; built
        once per Scene)."""
        cached = self.__dict__.get("_params")
        if cached is None:
            cached = preset(self.preset).replace(**self.overrides)
            object.__setattr__(self, "_params", cached)
        return cached

    @property
    def lattice(self) -> Lattice:
        p = self.params
        periodic = self.physics.lateral == "periodic"
        return Lattice(self.rows, self.columns, p.theta0, p.l, periodic=periodic)

    def mass_factors(self) -> np.ndarray:
        """(rows, cols) factor on each square's mass and rotational inertia (defects)."""
        f = np.ones((self.rows, self.columns))
        for i, j, factor in self.defects:
            f[i, j] = factor
        return f

    def hinges(self) -> tuple[Hinges, np.ndarray]:
        """The hinges this scene builds and their stiffness multipliers (nh,).

        ``free``: every hinge of the lattice, weight 1. ``chain``: the horizontal hinges of both
        rows and the vertical hinges between them with weight 2 (see the module docstring).
        ``periodic``: every hinge, the wrap hinges included, weight 1."""
        h = self.lattice.hinges()
        weight = np.ones(len(h))
        if self.physics.lateral in ("chain", "mirror"):
            weight[h.vertical] = 2.0
        return h, weight

    def content_hash(self) -> str:
        """SHA-256 (first 16 hex digits) of the scene's content, its floats rounded
        (:func:`evs.mjcf_gen.digest.digest`: an override computed a few ulps off on another CPU
        hashes the same). Computed once per Scene (a Scene and its ``raw`` are not changed
        after it is read)."""
        cached = self.__dict__.get("_content_hash")
        if cached is None:
            cached = digest(self.raw)
            object.__setattr__(self, "_content_hash", cached)
        return cached

    def as_dict(self) -> dict[str, Any]:
        return {"name": self.name, "source": self.source, "hash": self.content_hash(), **self.raw}


def _split_setting(text: str) -> tuple[str, Any]:
    if "=" not in text:
        raise SceneError(
            f"override {text!r}: expected 'section.key=value' (e.g. drive.u_max_mm=3.11)"
        )
    key, _, value = text.partition("=")
    try:
        parsed = tomllib.loads(f"v = {value}")["v"]
    except tomllib.TOMLDecodeError:
        parsed = value  # a bare word: take it as a string
    return key.strip(), parsed


SECTIONS = ("lattice", "physics", "drive", "drive_right", "run")


def _check_right_drive(source: str, physics: Physics, right: DriveSpec, lat: Any) -> None:
    """A driven last column (``[drive_right]`` of a kind other than none) is neither clamped
    (``physics.right = "fixed"``) nor a defect's square (the driven squares' masses are the
    preset's, as column 0's)."""
    if right.kind == "none":
        return
    if physics.right == "fixed":
        raise SceneError(
            f"{source}: drive_right.kind = {right.kind!r} drives the last column, which "
            "physics.right = 'fixed' clamps: allowed right = 'free' with a [drive_right]"
        )
    cols = lat.columns
    for i, j, _ in lat.defects:
        if j == cols - 1:
            raise SceneError(
                f"{source}: lattice.defects: square [{i}, {j}] is in the last column, which "
                f"[drive_right] drives: allowed column 1..{cols - 2}"
            )


class _LatticeSection(NamedTuple):
    """What ``[lattice]`` gives: the size, the preset, its overrides (SI) and the defects."""

    rows: int
    columns: int
    preset: str
    overrides: dict[str, float]
    defects: tuple[tuple[int, int, float], ...]


def _read_top(top: _Reader) -> None:
    """The top level: the sections and a ``description``, nothing else."""
    allowed = [*SECTIONS, "description"]
    for key in top.table:
        if key not in allowed:
            close = difflib.get_close_matches(key, allowed, n=1, cutoff=0.6)
            hint = f"did you mean {close[0]}?" if close else f"allowed {', '.join(allowed)}"
            raise SceneError(f"{top.source}: {key} is not a section: {hint}")


def _read_lattice(lat: _Reader) -> _LatticeSection:
    """``[lattice]``: rows, columns, preset, parameter overrides and defects; the overridden
    preset must be valid. Each override is checked as written (``theta0_deg = 50``) before
    the preset takes it."""
    lat.expect(
        ("rows", "columns", "preset", "defects"),
        {base: units for base, (units, _) in _PARAM_KEYS.items()},
    )
    rows = lat.take("rows", int)
    cols = lat.take("columns", int)
    for key, value in (("rows", rows), ("columns", cols)):
        if value < 1:
            raise lat.err(key, f"{value} is out of range: allowed integer >= 1")
    if cols < 2:
        raise lat.err("columns", f"{cols} is out of range: allowed >= 2 (column 0 is driven)")
    preset_name = lat.choice("preset", tuple(PRESETS), "prl2017")
    overrides: dict[str, float] = {}
    for base, (units, fname) in _PARAM_KEYS.items():
        value = lat.quantity(base, units, None)
        if value is None:
            continue
        if base == "theta0":
            if not 0 <= value < math.pi / 4:
                key = lat.written[base][0]
                top = "45" if key.endswith("_deg") else f"{math.pi / 4:.6g} (pi/4)"
                raise lat.err_value(base, f"is out of range: allowed 0 <= {key} < {top}")
        else:
            lat.positive(base, value)
        overrides[fname] = value
    l_min = math.sqrt(2.0) * preset(preset_name).copper_radius
    if overrides.get("l", math.inf) <= l_min:
        key = lat.written["l"][0]
        unit = LENGTH[key.rsplit("_", 1)[1]]
        raise lat.err_value(
            "l",
            f"is out of range: allowed {key} > {l_min / unit:.4g} (the copper insert, radius "
            f"{preset(preset_name).copper_radius * 1e3:g} mm, must fit in the square's edge "
            "l sqrt 2)",
        )
    defects = tuple(_read_defects(lat, rows, cols))
    lat.done()
    try:
        preset(preset_name).replace(**overrides)
    except ValueError as exc:
        shown = ", ".join(f"{k} = {v!r}" for k, v in lat.written.values())
        raise SceneError(f"{lat.source}: [lattice] with {shown}: {exc}") from None
    return _LatticeSection(rows, cols, preset_name, overrides, defects)


def _read_physics(phy: _Reader, rows: int) -> Physics:
    """``[physics]``: dofs, lateral and right boundaries, contact, damping, visual and the
    hinges' transverse stiffness; a ``chain`` or ``mirror`` lateral boundary needs
    ``rows = 2`` and its own dofs, a ``periodic`` one an even number of rows."""
    phy.expect(
        ("dofs", "lateral", "right", "contact", "visual", "k_s_over_k"),
        {"damping": DAMPING},
    )
    dofs = tuple(phy.take("dofs", list, ["x", "y", "rz"]))
    if dofs not in DOFS:
        raise phy.err("dofs", f"{list(dofs)} is not allowed: allowed {[list(d) for d in DOFS]}")
    lateral = phy.choice("lateral", LATERAL, "free")
    right = phy.choice("right", RIGHT, "free")
    contact = phy.take("contact", bool, False)
    # material damping: a viscous moment at each hinge, -c d(rz_b - rz_a)/dt (N m s/rad);
    # a bare `damping = 0` means none and needs no unit
    if "damping" in phy.table and phy.table["damping"] == 0:
        phy.table.pop("damping")
    damping = phy.positive("damping", phy.quantity("damping", DAMPING, 0.0), allow_zero=True)
    visual = phy.take("visual", bool, False)
    k_s_over_k = phy.take("k_s_over_k", float, None)
    if k_s_over_k is not None and not (math.isfinite(k_s_over_k) and k_s_over_k >= 0):
        phy.written["k_s_over_k"] = ("k_s_over_k", k_s_over_k)
        raise phy.err_value("k_s_over_k", "is out of range: allowed >= 0 (finite)")
    phy.done()
    if lateral in ("chain", "mirror"):
        if rows != 2:
            raise SceneError(
                f"{phy.source}: lattice.rows: {rows} is not allowed with lateral = {lateral!r}: "
                "allowed 2 (a row and its mirror image, (S2))"
            )
        if lateral == "chain" and dofs != ("x", "rz"):
            raise phy.err("dofs", "lateral = 'chain' needs dofs = ['x', 'rz'] (y is fixed)")
        if lateral == "mirror" and dofs != ("x", "y", "rz"):
            raise phy.err("dofs", "lateral = 'mirror' needs dofs = ['x', 'y', 'rz']")
    if lateral == "periodic" and rows % 2:
        raise SceneError(
            f"{phy.source}: lattice.rows: {rows} is not allowed with lateral = 'periodic': "
            "allowed an even number of rows (the top row is hinged to the bottom row, and the "
            "orientation signs (-1)^(i+j) must alternate across that wrap as between any two "
            "rows, else its hinges are open at rest)"
        )
    return Physics(
        dofs=dofs,
        lateral=lateral,
        right=right,
        contact=contact,
        damping=damping,
        visual=visual,
        k_s_over_k=k_s_over_k,
    )


def _read_run(run: _Reader) -> RunSpec:
    """``[run]``: duration, integrator, timestep, record rate and fields; the record rate must
    not exceed 1/timestep, and the duration must hold one record period."""
    run.expect(("integrator", "timestep", "fields"), {"duration": TIME, "record_rate": FREQ})
    duration = run.positive("duration", run.quantity("duration", TIME))
    integrator = run.choice("integrator", INTEGRATORS, "RK4")
    timestep = _read_timestep(run)
    rate = run.positive("record_rate_hz", run.quantity("record_rate", FREQ, 3000.0))
    fields = tuple(run.take("fields", list, ["u", "v", "theta"]))
    bad = [f for f in fields if f not in FIELDS]
    if bad or not fields:
        raise run.err("fields", f"{bad or fields!r} is not allowed: allowed {', '.join(FIELDS)}")
    run.done()
    if isinstance(timestep, str) and timestep != "auto":  # T_rec/N: stored in seconds
        timestep = grid_timestep(timestep, 1.0 / rate)[0]
    if isinstance(timestep, float) and rate > 1.0 / timestep * (1 + 1e-12):
        raise SceneError(
            f"{run.source}: run.record_rate_hz: {rate:g} Hz is above 1/timestep = "
            f"{1 / timestep:g} Hz: allowed record_rate_hz <= 1/timestep"
        )
    if duration * rate < 1:
        key = run.written["duration"][0]
        unit = key.rsplit("_", 1)[1]
        raise run.err_value(
            "duration",
            f"is shorter than one record period: allowed {key} >= 1/record_rate_hz = "
            f"{1 / rate / TIME[unit]:.6g} {unit}",
        )
    return RunSpec(duration, integrator, timestep, rate, fields)


def _read_timestep(run: _Reader) -> float | str:
    """``run.timestep``: ``"auto"`` (the default), seconds > 0, or ``"T_rec/N"`` (returned as
    written; :func:`_read_run` turns it into seconds once the record rate is known)."""
    timestep = run.table.pop("timestep", "auto")
    try:
        return parse_timestep(timestep, what="run.timestep")
    except (TypeError, ValueError) as exc:
        raise SceneError(f"{run.source}: {exc}") from None


def _read_defects(lat: _Reader, rows: int, cols: int):
    """``defects = [{row = i, column = j, mass_factor = f}, ...]``: square [i, j] gets f times
    the preset's mass and rotational inertia (a heavier or lighter square)."""
    items = lat.take("defects", list, [])
    for n, d in enumerate(items):
        key = f"defects[{n}]"
        if not isinstance(d, dict) or set(d) != {"row", "column", "mass_factor"}:
            raise lat.err(key, "must be a table {row, column, mass_factor}")
        i, j, f = d["row"], d["column"], d["mass_factor"]
        if not (isinstance(i, int) and 0 <= i < rows and isinstance(j, int) and 1 <= j < cols):
            raise lat.err(
                key,
                f"square [{i}, {j}] is out of range: allowed row 0..{rows - 1}, "
                f"column 1..{cols - 1} (column 0 is driven)",
            )
        if not (isinstance(f, int | float) and math.isfinite(f) and f > 0):
            raise lat.err(key, f"mass_factor = {f!r} is out of range: allowed > 0")
        yield (i, j, float(f))


def _read_drive(r: _Reader, source: str) -> DriveSpec:
    """``[drive]`` or ``[drive_right]``: its kind, a row of the table of drive kinds
    (:func:`evs.mjcf_gen.drive_kinds.table`), and that kind's keys (:func:`_read_key`)."""
    kinds = drive_kinds.table()
    name = r.choice("kind", tuple(kinds))
    kind = kinds[name]

    def elsewhere(key: str) -> str:
        owners = [
            k.name
            for k in kinds.values()
            if any(key in x.spellings or base_of(key) == x.name for x in k.keys)
        ]
        return f" for kind = {name!r} (it is for kind = {owners[0]!r})" if owners else ""

    plain = ("kind", *(k.name for k in kind.keys if k.units is None))
    quantities = {k.name: k.units for k in kind.keys if k.units is not None}
    r.expect(plain, quantities, elsewhere, {k.name: k.usual for k in kind.keys if k.units})
    values = {k.name: _read_key(r, k, source) for k in kind.keys}
    r.done()
    return DriveSpec(kind=name, values=values, rotates=bool(kind.rotates(values)))


def _read_key(r: _Reader, key: Key, source: str) -> Any:
    """One key of a drive kind (:class:`evs.mjcf_gen.drive_kinds.Key`), as declared: a
    quantity in its units, a plain number, a choice or a file; ``"auto"`` where the key allows
    it (None); its default when left out."""
    default = ... if key.default is drive_kinds.REQUIRED else key.default
    if key.auto and any(r.table.get(s) == "auto" for s in key.spellings):
        r.table.pop(next(s for s in key.spellings if r.table.get(s) == "auto"))
        return None
    if key.choices:
        return r.choice(key.name, key.choices, default)
    if key.file:
        rel = r.take(key.name, str, default)
        path = (Path(source).parent / rel) if source != "<scene>" else Path(rel)
        if not path.is_file():
            raise r.err(key.name, f"{str(path)!r} does not exist ({key.doc})")
        return str(path)
    if key.units is not None:
        value = r.quantity(key.name, key.units, default)
    else:
        value = r.take(key.name, float, default)
        if value is not None and not math.isfinite(value):
            r.written.setdefault(key.name, (key.name, value))
            raise r.err_value(key.name, "is not finite")
    if value is None or not key.bound:
        return value
    if key.bound == "!= 0":
        if value == 0:
            r.written.setdefault(key.name, (key.name, value))
            raise r.err_value(key.name, "is out of range: allowed != 0 (its sign matters)")
        return value
    return r.positive(key.name, value, allow_zero=key.bound == ">= 0")
