"""A scene's ``[drive]`` spec turned into a :class:`evs.models.drives.Drive`.

This is the one place that reads a :class:`evs.mjcf_gen.scene.DriveSpec`. It lives apart from
``models/drives.py`` so that the drives depend on nothing else in ``models/``: the soliton drive
needs the continuum soliton (9)-(11), and the continuum needs the chain's variants.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np

from evs.mjcf_gen.params import Params
from evs.mjcf_gen.scene import DriveSpec, Scene
from evs.models.continuum import soliton
from evs.models.drives import Drive, Impact, Mirrored, Scaled, Sech, SolitonMatched, Table


def from_spec(spec: DriveSpec, params: Params) -> Drive:
    """The SI drive of a scene's ``[drive]`` for ``params``.

    Normalised drives (soliton, sech) are scaled with the scene's own ``a`` and ``sqrt(m/k)``;
    the soliton uses the scene's derived ``params.normalized()`` (docs: "Rounding")."""
    v = spec.values
    to_si = {"length": 1.0 / params.a, "time": 1.0 / params.time_scale}
    if spec.kind == "none":
        return Drive()
    if spec.kind == "impact":
        # t0 None ("auto", the default): models.drives.start_from_rest, 3 tau
        return Impact(u_max=v["u_max"], v_max=v["v_max"], t0=v["t0"])
    if spec.kind == "soliton":
        sol = soliton(v["amplitude"], params.normalized(), v["variant"])
        return Scaled(sol.drive(T_peak=v["lead_widths"] * sol.W / sol.c), **to_si)
    if spec.kind == "sech":
        return Scaled(Sech(B=v["B"], T_peak=v["T_peak"], amplitude=v["amplitude"]), **to_si)
    if spec.kind == "table":
        return Table.from_csv(v["file"])
    raise ValueError(f"unknown drive kind {spec.kind!r}")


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
        kind: the drive's kind (``scene.drive.kind``).
        peak_s: when the drive peaks, s: impact and soliton, its peak velocity (the impact's
            t0, the soliton's rotation peak), where the displacement is half its final value;
            sech and table, the largest ``|u_1|``.
        record_s: the record's length, s (its last record time).
        u_max_m: the drive's largest ``|u_1|``, m (the impact's and soliton's final value).
        reached: the largest ``|u_1|`` within the record over ``u_max_m``.
    """

    kind: str
    peak_s: float
    record_s: float
    u_max_m: float
    reached: float

    @property
    def barely_started(self) -> bool:
        """Whether the record ends before the drive reaches :data:`DRIVE_REACH_MIN`."""
        return self.reached < DRIVE_REACH_MIN

    def as_dict(self) -> dict[str, Any]:
        return asdict(self)

    def describe(self) -> str:
        """One clause: the drive's peak against the record's end, and how far it got."""
        return (
            f"the {self.kind} drive peaks at t = {self.peak_s * 1e3:.4g} ms, past the record's "
            f"end at {self.record_s * 1e3:.4g} ms: within the record the driven column reaches "
            f"{self.reached:.2%} of its largest displacement ({self.u_max_m * 1e3:.4g} mm)"
        )


def drive_reach(scene: Scene) -> DriveReach | None:
    """The scene's drive against its record (:class:`DriveReach`); None for ``kind = "none"``.

    The largest ``|u_1|`` within the record is taken over the record times and 4097 even
    times from 0 to the last record (a peak between two records counts)."""
    drive = drive_of(scene)
    record = scene.run.record_times()
    end = float(record[-1])
    if isinstance(drive, Impact):
        peak, u_max = float(drive.t0), drive.u_max
    elif isinstance(drive, Scaled) and isinstance(drive.drive, SolitonMatched):
        d = drive.drive
        peak, u_max = d.T_peak / drive.time, 2.0 * d.g * d.A * d.W / drive.length
    elif isinstance(drive, Scaled) and isinstance(drive.drive, Sech):
        peak, u_max = drive.drive.T_peak / drive.time, drive.drive.amplitude / drive.length
    elif isinstance(drive, Table):
        t = np.linspace(drive.t[0], drive.t[-1], 16 * len(drive.t))
        u = np.abs(drive.displacement(t)[0])
        peak, u_max = float(t[np.argmax(u)]), float(u.max())
    else:
        return None
    times = np.concatenate([record, np.linspace(0.0, end, 4097)])  # (the max: no sort needed)
    within = float(np.abs(drive.displacement(times)[0]).max())
    reached = within / u_max if u_max > 0 else 1.0
    return DriveReach(scene.drive.kind, peak, end, u_max, min(reached, 1.0))
