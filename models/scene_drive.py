"""A scene's drives: ``[drive]`` and ``[drive_right]`` turned into
:class:`evs.models.drives.Drive` signals, and how far each gets within the record.

Nothing here knows a drive kind: each kind's entry in the table of drive kinds
(:data:`evs.models.drives.DRIVE_KINDS`) builds its signal and says when it peaks.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from evs.mjcf_gen.params import Params
from evs.mjcf_gen.scene import DriveSpec, Scene
from evs.models.drives import Drive, Mirrored, kind
from evs.models.drives.base import Unrotated


def from_spec(spec: DriveSpec, params: Params) -> Drive:
    """The SI drive of a scene's ``[drive]`` (or ``[drive_right]``, before it is mirrored) for
    ``params``: its kind's ``signal`` (normalised drives, soliton and sech, are scaled with the
    scene's own ``a`` and ``sqrt(m/k)``; the soliton uses the scene's derived
    ``params.normalized()``, docs: "Rounding"). A drive whose kind does not rotate its column
    (``spec.rotates`` false) has its rotation held at 0 whatever its signal's
    (:class:`evs.models.drives.base.Unrotated`, where the signal has a rotation of its own), so
    that every model reads the one predicate.

    Raises:
        ValueError: an unknown kind, or values its signal refuses.
    """
    drive = kind(spec.kind).signal(spec.values, params)
    if not spec.rotates and type(drive).rotation is not Drive.rotation:
        # a signal with a rotation of its own (a kind that says it does not rotate): held
        probe = np.linspace(0.0, 10.0, 1001) * params.time_scale * 100  # 0 .. 1000 T
        if np.any(drive.rotation(probe)[0] != 0.0):
            drive = Unrotated(drive)
    return drive


def drive_of(scene: Scene) -> Drive:
    """The SI drive of ``scene``'s first column."""
    return from_spec(scene.drive, scene.params)


def drive_right_of(scene: Scene) -> Drive | None:
    """The SI drive of ``scene``'s last column (``[drive_right]``), pushing toward -x
    (:class:`evs.models.drives.Mirrored`), or None where the last column is not driven."""
    if not scene.right_driven:
        return None
    return Mirrored(from_spec(scene.drive_right, scene.params))


# A drive is "barely started" when, within the record, the driven column reaches less than this
# fraction of its largest displacement: for the impact and the soliton (whose displacement rises
# monotonically, by half at the peak velocity, the soliton's rotation peak) it is exactly a peak
# past the record's end; for the sech and the table (whose displacement peaks) the record then
# ends before the rising half.
DRIVE_REACH_MIN = 0.5


@dataclass(frozen=True)
class DriveReach:
    """How far a scene's drive gets within its record (:func:`drive_reach`).

    Attributes:
        kind: the drive's kind (``scene.drive.kind``, or ``scene.drive_right.kind``).
        peak_s: when the drive peaks, s (its kind's ``reach``): impact and soliton, its peak
            velocity (the impact's t0, the soliton's rotation peak), where the displacement is
            half its final value; sech and table, the largest ``|u_1|``.
        record_s: the record's length, s (its last record time).
        u_max_m: the drive's largest ``|u_1|``, m (the impact's and soliton's final value).
        reached: the largest ``|u_1|`` within the record over ``u_max_m``.
    """

    kind: str
    peak_s: float
    record_s: float
    u_max_m: float
    reached: float
    end: str = "drive"  # the scene section: "drive" (column 0) or "drive_right" (the last)

    @property
    def barely_started(self) -> bool:
        """Whether the record ends before the drive reaches :data:`DRIVE_REACH_MIN`."""
        return self.reached < DRIVE_REACH_MIN

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)

    def describe(self) -> str:
        """One clause: the drive's peak against the record's end, and how far it got."""
        which = "" if self.end == "drive" else "right-end ([drive_right]) "
        return (
            f"the {which}{self.kind} drive peaks at t = {self.peak_s * 1e3:.4g} ms, past the "
            f"record's end at {self.record_s * 1e3:.4g} ms: within the record the driven column "
            f"reaches {self.reached:.2%} of its largest displacement ({self.u_max_m * 1e3:.4g} mm)"
        )


def reach_of(
    spec: DriveSpec, params: Params, record: np.ndarray, end: str = "drive"
) -> DriveReach | None:
    """The drive ``spec`` (of the scene section ``end``) against the record times ``record``
    (:class:`DriveReach`); None for a kind without a ``reach`` (``none``). The last column's
    drive is the mirror image of its spec's, of the same ``|u_1|``.

    The largest ``|u_1|`` within the record is taken over the record times and 4097 even
    times from 0 to the last record (a peak between two records counts)."""
    entry = kind(spec.kind)
    if entry.reach is None:
        return None
    drive = entry.signal(spec.values, params)
    peak, u_max = entry.reach(drive)
    last = float(record[-1])
    times = np.concatenate([record, np.linspace(0.0, last, 4097)])  # (the max: no sort needed)
    within = float(np.abs(drive.displacement(times)[0]).max())
    reached = within / u_max if u_max > 0 else 1.0
    return DriveReach(spec.kind, float(peak), last, float(u_max), min(reached, 1.0), end)


def drive_reach(scene: Scene, end: str = "drive") -> DriveReach | None:
    """The scene's ``[drive]`` (``end = "drive"``) or ``[drive_right]`` (``"drive_right"``)
    against its record (:func:`reach_of`); None for a kind that does not move its column
    (``none``, or a last column that is not driven)."""
    if end not in ("drive", "drive_right"):
        raise ValueError(f"end {end!r}: allowed drive, drive_right")
    spec = scene.drive if end == "drive" else scene.drive_right
    return reach_of(spec, scene.params, scene.run.record_times(), end)


def motion_scales(scene: Scene, measured: dict[str, float] | None = None) -> dict[str, float]:
    """The scale of a scene's motion per unit, SI: from its drives over the run, the largest
    ``|u_1|`` (``"m"``) and ``|du_1/dt|`` (``"m/s"``) of the driven columns, and their largest
    rotation (``"rad"``) and its rate (``"rad/s"``) where a drive rotates its column, else the
    displacement's over the spacing a (a strain's rotation); where no drive moves, the
    ``measured`` values (a state's largest, per unit) where given; where those are 0 too, a
    length of 1e-3 a and its rate over sqrt(m/k). What a tolerance given as rtol alone is
    scaled by (atol = rtol x scale)."""
    t = np.linspace(0.0, scene.run.duration, 4097)
    u = v = th = om = 0.0
    ends = [(scene.drive, drive_of(scene))]
    if scene.right_driven:
        ends.append((scene.drive_right, drive_right_of(scene)))
    for spec, drive in ends:
        uu, vv, _ = drive.displacement(t)
        u, v = max(u, float(np.abs(uu).max())), max(v, float(np.abs(vv).max()))
        if spec.rotates:
            tt, ww, _ = drive.rotation(t)
            th, om = max(th, float(np.abs(tt).max())), max(om, float(np.abs(ww).max()))
    if u == 0.0 and measured is not None:
        u, v, th, om = measured["m"], measured["m/s"], measured["rad"], measured["rad/s"]
    a, ts = scene.params.a, scene.params.time_scale
    u = u or 1e-3 * a
    v = v or u / ts
    return {"m": u, "rad": th or u / a, "m/s": v, "rad/s": om or v / a}
