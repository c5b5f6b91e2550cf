"""A scene's ``[drive]`` spec turned into a :class:`evs.models.drives.Drive`.

This is the one place that reads a :class:`evs.mjcf_gen.scene.DriveSpec`. It lives apart from
``models/drives.py`` so that the drives depend on nothing else in ``models/``: the soliton drive
needs the continuum soliton (9)-(11), and the continuum needs the chain's variants.
"""

from __future__ import annotations

from evs.mjcf_gen.params import Params
from evs.mjcf_gen.scene import DriveSpec, Scene
from evs.models.continuum import soliton
from evs.models.drives import Drive, Impact, Scaled, Sech, Table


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
