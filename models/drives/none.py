"""The drive kind ``none``: the column is held at rest (x, y and rz: a clamp)."""

from __future__ import annotations

from evs.mjcf_gen.drive_kinds import DriveKind
from evs.models.drives.base import Drive

KIND = DriveKind(
    "none",
    "no drive: the column is held at rest (x, y and rz)",
    signal=lambda values, params: Drive(),
)
