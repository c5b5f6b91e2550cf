"""Drive signals for a driven column, and the table of drive kinds.

Every drive gives its column's displacement, velocity and acceleration (and rotation) at any
time (:class:`~evs.models.drives.base.Drive`). A drive kind is one module here,
``evs.models.drives.<kind>``, with its signal and its ``KIND``, a
:class:`evs.mjcf_gen.drive_kinds.DriveKind` (keys with units, ``rotates``, ``signal``,
``reach``); :data:`KINDS` lists them, and importing this package registers each in the table
that every layer reads (:data:`evs.mjcf_gen.drive_kinds.DRIVE_KINDS`, also
:data:`DRIVE_KINDS` here). Adding a kind is its module and its name in :data:`KINDS`.
"""

from __future__ import annotations

import importlib

from evs.mjcf_gen.drive_kinds import DRIVE_KINDS, DriveKind, register
from evs.models.drives.base import ArrayLike, Drive, Mirrored, Scaled, Triple
from evs.models.drives.impact import START_FROM_REST_TAUS, Impact, start_from_rest
from evs.models.drives.sech import Sech
from evs.models.drives.soliton import SolitonMatched
from evs.models.drives.table import Table

__all__ = [
    "DRIVE_KINDS",
    "KINDS",
    "START_FROM_REST_TAUS",
    "ArrayLike",
    "Drive",
    "DriveKind",
    "Impact",
    "Mirrored",
    "Scaled",
    "Sech",
    "SolitonMatched",
    "Table",
    "Triple",
    "kind",
    "register_kinds",
    "start_from_rest",
]

# The table of drive kinds: one name per kind, its module evs.models.drives.<name> (with KIND).
KINDS = ("impact", "soliton", "sech", "table", "none")


def register_kinds(names: tuple[str, ...] | None = None) -> dict[str, DriveKind]:
    """Import the module of every kind in ``names`` (default :data:`KINDS`) and register its
    ``KIND``; returns the table."""
    for name in KINDS if names is None else names:
        module = importlib.import_module(f"{__name__}.{name}")
        entry = module.KIND
        if entry.name != name:
            raise ValueError(f"{module.__name__}.KIND is named {entry.name!r}, not {name!r}")
        register(entry)
    return DRIVE_KINDS


def kind(name: str) -> DriveKind:
    """The drive kind ``name``.

    Raises:
        ValueError: no such kind (the message lists them).
    """
    if name not in DRIVE_KINDS:
        raise ValueError(f"unknown drive kind {name!r}: allowed {', '.join(DRIVE_KINDS)}")
    return DRIVE_KINDS[name]


register_kinds()
