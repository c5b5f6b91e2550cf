"""The table of drive kinds: what a scene's ``[drive]`` and ``[drive_right]`` may say.

A drive kind is defined in one module of :mod:`evs.models.drives` (``evs.models.drives.<kind>``),
which holds its signal (the driven column's ``u(t)`` and ``theta(t)``: the soliton drive's is
the continuum soliton (9)-(11), a model, so the signals live in the models layer) and its
entry, a :class:`DriveKind`. Each entry declares:

- its keys (:class:`Key`), each with its units, default and range: the scene reader
  (:func:`evs.mjcf_gen.scene.Scene.from_dict`) reads ``[drive]`` and ``[drive_right]`` from them,
  and ``docs/scenes.md`` lists them;
- ``rotates(values)``, whether the drive prescribes its column's rotation: the one predicate
  every model reads, as ``scene.drive.rotates`` (the engine gives that column rz joints, the
  lattice ODE prescribes its rz; a column whose drive does not rotate it has its rotation held
  at 0, which the chain's prescribed theta of 0 also is);
- ``signal(values, params)``, the :class:`evs.models.drives.Drive` in SI;
- ``reach(drive)``, when the drive peaks and its largest displacement, for the "drive barely
  started" check of either end (:func:`evs.models.scene_drive.drive_reach`).

:mod:`evs.models.drives` registers every entry here (:func:`register`) when it is imported,
which every model and the front door (:func:`evs.models.runs.load_scene`) do: this layer reads
the kinds' keys and predicate from the table without importing the models. A scene read before
any kind is registered is refused in one line that says so.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

# a key with no default: the scene must give it
REQUIRED: Any = type("Required", (), {"__repr__": lambda self: "REQUIRED"})()

# the ranges a number may be restricted to (Key.bound): "" any finite number
BOUNDS = ("> 0", ">= 0", "!= 0", "")


@dataclass(frozen=True)
class Key:
    """One key of a drive kind.

    Attributes:
        name: the value's name in ``DriveSpec.values``; for a quantity (``units`` given) the
            base, written ``<name>_<unit>`` (``u_max_mm``), else the key as written.
        doc: what it is, in a few words (with its symbol and equation).
        units: unit suffix -> factor to SI (:mod:`evs.mjcf_gen.units`); None: a plain number
            or string.
        usual: the unit an unknown suffix is pointed to (``u_max_inch`` -> ``u_max_mm``).
        default: the value when the key is left out (SI); :data:`REQUIRED`: it must be given.
        bound: the range of a number: ``"> 0"``, ``">= 0"``, ``"!= 0"`` (a sign) or ``""``
            (any finite number).
        choices: a string key's allowed values (empty: the key is a number or a file).
        auto: the string ``"auto"`` is allowed too, read as None (the kind's own rule).
        file: a path, relative to the scene file's folder, that must exist.
    """

    name: str
    doc: str
    units: Mapping[str, float] | None = None
    usual: str = ""
    default: Any = REQUIRED
    bound: str = "> 0"
    choices: tuple[str, ...] = ()
    auto: bool = False
    file: bool = False

    def __post_init__(self) -> None:
        if self.bound not in BOUNDS:
            raise ValueError(f"Key {self.name!r}: bound {self.bound!r}: allowed {BOUNDS}")
        if self.units is not None and self.usual not in self.units:
            raise ValueError(f"Key {self.name!r}: usual unit {self.usual!r} is not in its units")

    @property
    def spellings(self) -> tuple[str, ...]:
        """How the key may be written in a scene."""
        if self.units is None:
            return (self.name,)
        return tuple(f"{self.name}_{u}" for u in self.units)


def never(values: Mapping[str, Any]) -> bool:
    """``rotates`` of a kind that never prescribes its column's rotation."""
    return False


def always(values: Mapping[str, Any]) -> bool:
    """``rotates`` of a kind that always prescribes its column's rotation."""
    return True


@dataclass(frozen=True)
class DriveKind:
    """One row of the table of drive kinds (module docstring).

    Attributes:
        name: the kind, as a scene writes it (``drive.kind``).
        summary: one line: the signal, with its equation.
        keys: the kind's keys (``kind`` itself is every kind's and is not listed).
        rotates: ``rotates(values) -> bool``, values the kind's as read (SI).
        signal: ``signal(values, params) -> Drive``, the drive in SI (``params`` the scene's
            :class:`evs.mjcf_gen.params.Params`).
        reach: ``reach(drive) -> (peak_s, u_max_m)``: when the drive peaks (s) and its largest
            displacement (m; a monotone drive's final one), or None for a kind that does not
            move its column.
    """

    name: str
    summary: str
    keys: tuple[Key, ...] = ()
    rotates: Callable[[Mapping[str, Any]], bool] = never
    signal: Callable[..., Any] | None = None
    reach: Callable[[Any], tuple[float, float]] | None = None

    def key(self, name: str) -> Key:
        """The key ``name`` (a value's name)."""
        for k in self.keys:
            if k.name == name:
                return k
        raise KeyError(f"drive kind {self.name!r} has no key {name!r}")


# name -> DriveKind, in registration order: filled by evs.models.drives (register)
DRIVE_KINDS: dict[str, DriveKind] = {}


def register(*kinds: DriveKind) -> dict[str, DriveKind]:
    """Add ``kinds`` to :data:`DRIVE_KINDS` (a kind of the same name is replaced) and return
    the table."""
    for kind in kinds:
        if not isinstance(kind, DriveKind):
            raise TypeError(f"{kind!r} is not a DriveKind")
        DRIVE_KINDS[kind.name] = kind
    return DRIVE_KINDS


def table() -> dict[str, DriveKind]:
    """The registered drive kinds.

    Raises:
        ValueError: none is registered yet (``evs.models.drives`` was not imported).
    """
    if not DRIVE_KINDS:
        raise ValueError(
            "no drive kind is registered: the kinds are defined in evs.models.drives, which "
            "registers them when imported (as evs.models.runs.load_scene and every model do)"
        )
    return DRIVE_KINDS
