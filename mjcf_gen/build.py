"""Scene -> ``mujoco.MjSpec`` -> MJCF, with only the elements the scene calls for.

Each square ``[i, j]`` is a child body of the world at ``(j a, i a, 0)`` with an explicit inertial
(mass m, rotational inertia J about z, centred), slide joints ``square_i_j_x`` (and ``_y`` if the
scene's dofs include y) and a hinge ``square_i_j_rz`` about z, and its four vertex sites
``square_i_j_v0..v3``. Column 0 is driven: it has the x joint (its position is prescribed), no
y joint (held at 0), and an rz joint only if the drive prescribes a rotation (its kind's
``rotates``, :mod:`evs.mjcf_gen.drive_kinds`: the soliton drive's).
A scene with ``[drive_right]`` drives the last column the same way.

Every hinge has a spatial tendon ``spring_{h|v}_i_j`` between its two vertex sites, stiffness k
and spring length 0 (an exact linear vector spring, ``F = -k (p_b - p_a)``), and a fixed tendon
``torsion_{h|v}_i_j`` on the two rz joints (``rz_b - rz_a``, stiffness k_theta). Where a neighbour
is a driven square with its rotation held, that joint is left out of the torsion tendon.
``h`` hinges join ``[i, j]`` to ``[i, j+1]``; ``v`` hinges join ``[i, j]`` to ``[i+1, j]``.

Effects: no gravity; contacts and the damper only if the scene calls for them (the damper's flag
is decided in one place, :func:`set_effect_flags`); autoreset disabled (a divergence must be
seen, not silently reset); energy computed only if the scene records it; visual geoms (a PDMS
square of edge l sqrt 2 and a copper cylinder) only if asked, in groups 1 and 2, with no
collision and no mass.

:func:`build_spec` composes one function per element kind: options, square bodies (inertial,
joints, vertex sites, geoms) and hinges. A new hinge law goes in :func:`_add_vertex_hinge` (the
vertex spring; :func:`_add_torsion_spring` holds the torsional one).

A periodic lattice (``lateral = "periodic"``) has wrap hinges, from the top vertex ``p_a`` of
``[rows - 1, j]`` to the bottom vertex ``p_b`` of ``[0, j]``'s image one period up,
``p_b + s`` with ``s = (0, rows a)``. Its vertex spring has the energy
``k |p_b + s - p_a|^2 / 2 = k |p_b - p_a|^2 / 2 + k s.(p_b - p_a) + const`` exactly, and
:func:`_add_wrap_hinge` builds both terms from MuJoCo elements: a spatial tendon between the
two sites (stiffness k, spring length 0, as any hinge: it spans the sample and carries a
tension of about k rows a), and two constant world-frame forces ``+k s`` on ``p_a`` and
``-k s`` on ``p_b`` (site actuators measured from a world site ``lattice_frame``, gear along s,
zero gain and a constant affine bias: force = bias). Together they are the force
``F_a = k (p_b + s - p_a) = -F_b`` of the image spring, to rounding of the tendon's tension.
The hinge law with a transverse stiffness (``physics.k_s_over_k``) has no such mapping and is
not built (the engine refuses it, ``evs.models.runs.check``): its energy couples one
world-frame component of the gap between two moving sites, ``(n.g)^2``, and MuJoCo's elements
measure a path length (spatial tendons), a linear combination of joint coordinates (fixed
tendons) or an actuator's own length, none of which is that component.

``MjSpec.to_xml()`` writes 6 significant digits, which would leave the vertex sites ~1e-9 m apart
at rest. :func:`to_xml` therefore rewrites every number this module sets at full precision
(``repr`` of the double), so that the XML is exactly the model the engine runs.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar

import mujoco
import numpy as np

from evs.mjcf_gen.files import atomic_write_text
from evs.mjcf_gen.scene import Scene
from evs.mjcf_gen.stability import free_dof_indices, stable_timestep

GROUP_SITES, GROUP_PDMS, GROUP_COPPER, GROUP_COLLISION = 3, 1, 2, 4
# Collision boxes are this fraction of the square's edge: hinge neighbours meet at a vertex at
# rest, and full-size boxes would collide there. Shrunk, they collide only once their facing
# edges close, i.e. past the contact limit theta = pi/4 - theta0 (for the rigid squares).
COLLISION_SCALE = 0.98
# Contact: normal force only (condim 1), stiff on the pulse's time scale (0.2 ms, critically
# damped): MuJoCo's default 20 ms would let squares sink far into each other.
CONTACT_SOLREF = (2e-4, 1.0)
RGBA_PDMS = (0.80, 0.82, 0.86, 1.0)
RGBA_COPPER = (0.85, 0.50, 0.25, 1.0)
INTEGRATOR_ENUM = {
    "RK4": mujoco.mjtIntegrator.mjINT_RK4,
    "mujoco-RK4": mujoco.mjtIntegrator.mjINT_RK4,
    "Euler": mujoco.mjtIntegrator.mjINT_EULER,
    "implicitfast": mujoco.mjtIntegrator.mjINT_IMPLICITFAST,
}
# The timestep "auto" picks: this fraction of the stability limit, rounded down to divide the
# record period.
AUTO_MARGIN = 0.5

# Why the engine has no transverse hinge stiffness (the module docstring): evs.models.runs.check
# and build_spec refuse a scene with physics.k_s_over_k for the engine with this reason.
NO_TRANSVERSE_STIFFNESS = (
    "the engine has no element for the transverse hinge stiffness (physics.k_s_over_k): its "
    "energy (k - k_s) (n.g)^2 / 2 couples one world-frame component of the gap between two "
    "moving vertex sites, and MuJoCo's spatial tendons measure distances, its fixed tendons "
    "linear combinations of joint coordinates and its actuators their own length only"
)


# MuJoCo (4.1.0) compiles fewer than 65534 bodies plus flexes, the world body included: a
# lattice of more squares failed in spec.compile(), after its MjSpec was built (100x1000: 135 s
# of building, then "number of bodies plus flexes must be less than 65534").
MAX_SQUARES = 65532


def check_buildable(scene: Scene) -> None:
    """Refuse a scene that has no MuJoCo model: the hinge law with a transverse stiffness
    (``physics.k_s_over_k``), or more squares than MuJoCo compiles bodies (:data:`MAX_SQUARES`).
    It is in no :func:`structure_key`, so the engine checks it before it looks for a compiled
    structure too (a cached one would run the isotropic law).

    Raises:
        ValueError: ``physics.k_s_over_k`` is set (:data:`NO_TRANSVERSE_STIFFNESS`), or the
            lattice has more than :data:`MAX_SQUARES` squares.
    """
    if scene.physics.k_s_over_k is not None:
        raise ValueError(f"scene {scene.name!r}: {NO_TRANSVERSE_STIFFNESS}")
    n = scene.rows * scene.columns
    if n > MAX_SQUARES:
        raise ValueError(
            f"scene {scene.name!r}: {scene.rows}x{scene.columns} = {n} squares: allowed at most "
            f"{MAX_SQUARES} for the engine (MuJoCo compiles fewer than 65534 bodies, the world "
            "included); the lattice and chain models have no such limit"
        )


def body_name(i: int, j: int) -> str:
    return f"square_{i}_{j}"


def hinge_name(kind: str, vertical: bool, i: int, j: int) -> str:
    return f"{kind}_{'v' if vertical else 'h'}_{i}_{j}"


# the world site the wrap forces of a periodic lattice are measured from (:func:`_add_wrap_hinge`)
LATTICE_FRAME = "lattice_frame"


def wrap_force_name(end: str, j: int) -> str:
    """The constant force on vertex ``end`` (``"a"``: the top row's, ``"b"``: the bottom row's)
    of the wrap hinge of column ``j``."""
    return f"wrap_{end}_{j}"


def has_rz(scene: Scene, j: int) -> bool:
    """Whether column ``j`` has rz joints (a driven column, 0 or the last with
    ``[drive_right]``, only if its drive rotates it; a fixed right end never)."""
    last = j == scene.columns - 1
    if scene.physics.right == "fixed" and last:
        return False
    if last and scene.right_driven:  # the right-end drive's column, as column 0
        return scene.drive_right.rotates
    return j > 0 or scene.drive.rotates


def has_y(scene: Scene, j: int) -> bool:
    """Whether column ``j`` has y joints (not a driven column, 0 or the last with
    ``[drive_right]``, nor a fixed right end)."""
    held = (scene.physics.right == "fixed" or scene.right_driven) and j == scene.columns - 1
    return "y" in scene.physics.dofs and j > 0 and not held


def driven_last(scene: Scene) -> int | None:
    """The last column's index where ``[drive_right]`` drives it, else None (its squares are
    then free, or held by ``right = "fixed"``)."""
    return scene.columns - 1 if scene.right_driven else None


@dataclass
class _Exact:
    """Full-precision values of the attributes set on named elements: (tag, name) -> attrs."""

    values: dict[tuple[str, str], dict[str, str]] = field(default_factory=dict)

    def set(self, tag: str, name: str, **attrs: float | tuple[float, ...] | np.ndarray) -> None:
        out = self.values.setdefault((tag, name), {})
        for key, value in attrs.items():
            arr = np.atleast_1d(np.asarray(value, dtype=float))
            out[key] = " ".join(repr(float(x)) for x in arr)


def build_spec(scene: Scene, *, timestep: float | None = None) -> tuple[mujoco.MjSpec, _Exact]:
    """The scene's model as an ``MjSpec``, and the full-precision values for its XML.

    The model has no actuators and no sensors: the drive is prescribed by the engine on the
    driven column's joints (:func:`has_rz`, :func:`has_y`), and records are read from the state.

    Args:
        scene: validated scene.
        timestep: s; default the scene's, or a placeholder if it is "auto" (see
            :func:`resolve_timestep`).

    Raises:
        ValueError: a scene the engine cannot build (:func:`check_buildable`).
    """
    check_buildable(scene)
    exact = _Exact()
    spec = mujoco.MjSpec()
    spec.modelname = scene.name
    spec.compiler.degree = False
    _set_options(spec, scene, timestep, exact)
    _add_squares(spec, scene, exact)
    _add_hinges(spec, scene, exact)
    return spec, exact


def _set_options(spec: mujoco.MjSpec, scene: Scene, timestep: float | None, exact: _Exact) -> None:
    """``<option>``: no gravity, the integrator and timestep, autoreset off; contact, damping
    and energy only if the scene uses them."""
    opt = spec.option
    opt.gravity = [0.0, 0.0, 0.0]
    opt.integrator = INTEGRATOR_ENUM[scene.run.integrator]
    dt = timestep if timestep is not None else scene.run.timestep
    opt.timestep = 1e-5 if dt == "auto" else float(dt)
    exact.set("option", "", timestep=opt.timestep)
    dis = mujoco.mjtDisableBit
    opt.disableflags |= dis.mjDSBL_AUTORESET
    if not scene.physics.contact:
        opt.disableflags |= dis.mjDSBL_CONTACT
    set_effect_flags(opt, scene.physics.damping, "energy" in scene.run.fields)


def set_effect_flags(opt: Any, damping: float, energy: bool) -> None:
    """The option flags that a scene's damping and recorded fields decide, on an ``MjSpec``'s
    ``option`` or a compiled model's ``opt``: the damper disabled without damping, the energy
    computed only if recorded. The one place either is decided (:func:`build_spec` and
    :func:`set_fields`)."""
    dis = int(mujoco.mjtDisableBit.mjDSBL_DAMPER)
    en = int(mujoco.mjtEnableBit.mjENBL_ENERGY)
    opt.disableflags = (opt.disableflags | dis) if damping == 0.0 else (opt.disableflags & ~dis)
    opt.enableflags = (opt.enableflags | en) if energy else (opt.enableflags & ~en)


def _add_squares(spec: mujoco.MjSpec, scene: Scene, exact: _Exact) -> None:
    """One body per square, row by row: its inertial, joints, vertex sites and geoms."""
    p = scene.params
    lat = scene.lattice
    centres = lat.centres()
    verts = lat.vertex_vectors()
    factor = scene.mass_factors()
    sign = lat.sign()
    for i in range(lat.rows):
        for j in range(lat.cols):
            name = body_name(i, j)
            pos = (centres[i, j, 0], centres[i, j, 1], 0.0)
            body = spec.worldbody.add_body(name=name, pos=pos)
            exact.set("body", name, pos=pos)
            _set_inertial(body, name, p.m * factor[i, j], p.J * factor[i, j], exact)
            _add_joints(body, name, scene, j)
            _add_vertex_sites(body, name, verts[i, j], exact)
            _add_geoms(body, name, scene, sign[i, j] * p.theta0, exact)


def _set_inertial(body, name: str, mass: float, J: float, exact: _Exact) -> None:
    """An explicit, centred inertial: ``mass`` (kg) and rotational inertia ``J`` about z
    (kg m^2) of a thin plate (I_xx + I_yy = I_zz)."""
    body.explicitinertial = True
    body.mass = mass
    body.ipos = [0.0, 0.0, 0.0]
    body.iquat = [1.0, 0.0, 0.0, 0.0]
    inertia = (J / 2, J / 2, J)  # a thin plate: I_xx + I_yy = I_zz
    body.inertia = list(inertia)
    exact.set("inertial", name, mass=mass, diaginertia=inertia)


def _add_joints(body, name: str, scene: Scene, j: int) -> None:
    """The square's slide joints x (not at a fixed right end) and y (:func:`has_y`), and its
    hinge rz (:func:`has_rz`)."""
    if not (scene.physics.right == "fixed" and j == scene.columns - 1):
        body.add_joint(name=f"{name}_x", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[1, 0, 0])
    if has_y(scene, j):
        body.add_joint(name=f"{name}_y", type=mujoco.mjtJoint.mjJNT_SLIDE, axis=[0, 1, 0])
    if has_rz(scene, j):
        body.add_joint(name=f"{name}_rz", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 0, 1])


def _add_vertex_sites(body, name: str, verts: np.ndarray, exact: _Exact) -> None:
    """Sites ``<name>_v0..v3`` at the square's four rest vertex vectors ``verts`` (4, 2), m."""
    for q in range(4):
        sname = f"{name}_v{q}"
        spos = (verts[q, 0], verts[q, 1], 0.0)
        body.add_site(name=sname, pos=spos, size=[0.3e-3, 0, 0], group=GROUP_SITES)
        exact.set("site", sname, pos=spos)


def _add_geoms(body, name: str, scene: Scene, angle: float, exact: _Exact) -> None:
    """The square's visual geoms and collision box, each only if the scene asks for it;
    ``angle`` is the square's rest orientation ``s theta0``."""
    p = scene.params
    if scene.physics.visual:
        _add_visual(body, name, angle, p, exact)
    if scene.physics.contact:
        _add_collision(body, name, angle, p, exact)


def _add_hinges(spec: mujoco.MjSpec, scene: Scene, exact: _Exact) -> None:
    """Every hinge of the scene, in hinge order: its vertex spring, then its torsion spring."""
    p = scene.params
    hinges, weight = scene.hinges()
    shift = hinges.shifts()
    if np.any(shift):
        spec.worldbody.add_site(name=LATTICE_FRAME, pos=[0.0, 0.0, 0.0], group=GROUP_SITES)
    for h in range(len(hinges)):
        ia, ja, pa = int(hinges.ia[h]), int(hinges.ja[h]), int(hinges.pa[h])
        ib, jb, pb = int(hinges.ib[h]), int(hinges.jb[h]), int(hinges.pb[h])
        vertical = bool(hinges.vertical[h])
        site_a, site_b = f"{body_name(ia, ja)}_v{pa}", f"{body_name(ib, jb)}_v{pb}"
        name = hinge_name("spring", vertical, ia, ja)
        if np.any(shift[h]):
            _add_wrap_hinge(spec, name, site_a, site_b, p.k * weight[h], shift[h], ja, exact)
        else:
            _add_vertex_hinge(spec, name, site_a, site_b, p.k * weight[h], exact)
        joints = [(body_name(ib, jb), 1.0), (body_name(ia, ja), -1.0)]
        joints = [(b, c) for (b, c), jj in zip(joints, (jb, ja), strict=True) if has_rz(scene, jj)]
        if joints:
            tname = hinge_name("torsion", vertical, ia, ja)
            _add_torsion_spring(spec, tname, joints, scene, weight[h], exact)


def _add_vertex_hinge(
    spec: mujoco.MjSpec, name: str, site_a: str, site_b: str, k: float, exact: _Exact
) -> None:
    """The vertex-spring hinge law, ``F_b = -k (p_b - p_a) = -F_a``: a spatial tendon between
    the two vertex sites with stiffness ``k`` (N/m, the weighted k) and spring length 0, an
    exact linear vector spring of energy ``k |p_b - p_a|^2 / 2``."""
    ten = spec.add_tendon(name=name, stiffness=k, springlength=[0.0, 0.0])
    ten.wrap_site(site_a)
    ten.wrap_site(site_b)
    exact.set("spatial", name, stiffness=k)


def _add_wrap_hinge(
    spec: mujoco.MjSpec,
    name: str,
    site_a: str,
    site_b: str,
    k: float,
    shift: np.ndarray,
    j: int,
    exact: _Exact,
) -> None:
    """The vertex spring of a wrap hinge, whose vertex b is on the image of its square one
    period ``shift`` (2,) m away: ``F_a = k (p_b + shift - p_a) = -F_b``, as the tendon
    ``k (p_b - p_a)`` of :func:`_add_vertex_hinge` plus the constant forces ``+k shift`` on
    site a and ``-k shift`` on site b (the module docstring)."""
    _add_vertex_hinge(spec, name, site_a, site_b, k, exact)
    length = float(np.hypot(*shift))
    gear = (shift[0] / length, shift[1] / length, 0.0, 0.0, 0.0, 0.0)
    for end, site, sign in (("a", site_a, 1.0), ("b", site_b, -1.0)):
        aname = wrap_force_name(end, j)
        force = sign * k * length
        act = spec.add_actuator(name=aname, target=site, refsite=LATTICE_FRAME)
        act.trntype = mujoco.mjtTrn.mjTRN_SITE
        act.gear = list(gear)
        act.gaintype = mujoco.mjtGain.mjGAIN_FIXED
        act.gainprm = [0.0] * 10
        act.biastype = mujoco.mjtBias.mjBIAS_AFFINE
        act.biasprm = [force] + [0.0] * 9
        act.ctrllimited = mujoco.mjtLimited.mjLIMITED_FALSE
        act.forcelimited = mujoco.mjtLimited.mjLIMITED_FALSE
        exact.set("general", aname, gear=gear, biasprm=force)


def _add_torsion_spring(
    spec: mujoco.MjSpec,
    name: str,
    joints: list[tuple[str, float]],
    scene: Scene,
    weight: float,
    exact: _Exact,
) -> None:
    """The torsional spring ``M_b = -k_theta (rz_b - rz_a) = -M_a``: a fixed tendon on the rz
    joints of ``joints`` (body, coefficient), stiffness ``k_theta weight``, and with the
    scene's damping the viscous moment ``-c weight d(rz_b - rz_a)/dt``."""
    p = scene.params
    kt = p.k_theta * weight
    tor = spec.add_tendon(name=name, stiffness=kt, springlength=[0.0, 0.0])
    for b, c in joints:
        tor.wrap_joint(f"{b}_rz", c)
    exact.set("fixed", name, stiffness=kt)
    if scene.physics.damping > 0:
        ct = scene.physics.damping * weight
        tor.damping = [ct, 0.0, 0.0]  # linear viscous term only
        exact.set("fixed", name, damping=ct)


def _add_square_box(body, gname: str, angle: float, p, exact: _Exact, scale: float, **kw) -> None:
    """A massless box of edge ``scale * l sqrt 2`` with its corners on the square's vertex
    directions (box corners sit at 45 deg, the vertices at ``s theta0``)."""
    half = scale * p.edge / 2
    rot = angle - math.pi / 4
    quat = (math.cos(rot / 2), 0.0, 0.0, math.sin(rot / 2))
    size = (half, half, p.thickness / 2)
    body.add_geom(
        name=gname,
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=list(size),
        quat=list(quat),
        density=0.0,
        mass=0.0,
        **kw,
    )
    exact.set("geom", gname, size=size, quat=quat)


def _add_visual(body, name: str, angle: float, p, exact: _Exact) -> None:
    """PDMS square (edge l sqrt 2, vertices at the hinge points) and copper insert."""
    _add_square_box(
        body,
        f"{name}_pdms",
        angle,
        p,
        exact,
        1.0,
        rgba=list(RGBA_PDMS),
        group=GROUP_PDMS,
        contype=0,
        conaffinity=0,
    )
    csize = (p.copper_radius, p.thickness / 2 * 1.02)  # slightly proud of the PDMS face
    body.add_geom(
        name=f"{name}_copper",
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        size=[*csize, 0.0],
        rgba=list(RGBA_COPPER),
        group=GROUP_COPPER,
        contype=0,
        conaffinity=0,
        density=0.0,
        mass=0.0,
    )
    exact.set("geom", f"{name}_copper", size=csize)


def _add_collision(body, name: str, angle: float, p, exact: _Exact) -> None:
    """A frictionless collision box, ``COLLISION_SCALE`` of the square, with no mass."""
    _add_square_box(
        body,
        f"{name}_collision",
        angle,
        p,
        exact,
        COLLISION_SCALE,
        group=GROUP_COLLISION,
        contype=1,
        conaffinity=1,
        condim=1,
        solref=list(CONTACT_SOLREF),
        rgba=[0.5, 0.5, 0.5, 0.3],
    )


def auto_timestep(limit: float, record_rate_hz: float) -> float:
    """The timestep "auto" picks, s: ``AUTO_MARGIN`` times the stability ``limit`` (s), rounded
    down so that it divides the record period."""
    period = 1.0 / record_rate_hz
    return period / math.ceil(period / (AUTO_MARGIN * limit))


def resolve_timestep(scene: Scene) -> float:
    """The scene's timestep, s; for "auto", :func:`auto_timestep` of the stability limit of the
    scene's integrator."""
    if scene.run.timestep != "auto":
        return float(scene.run.timestep)
    spec, _ = build_spec(scene, timestep=1e-5)
    model = spec.compile()
    free = free_dof_indices(model, driven_last(scene))
    limit = stable_timestep(model, scene.run.integrator, free)
    return auto_timestep(limit, scene.run.record_rate_hz)


def to_xml(scene: Scene) -> str:
    """The scene's MJCF at full precision (see the module docstring)."""
    spec, exact = build_spec(scene, timestep=resolve_timestep(scene))
    root = ET.fromstring(spec.to_xml())
    for el in root.iter():
        tag = el.tag
        if tag == "inertial":
            continue
        key = (tag, el.get("name", ""))
        if tag == "option":
            key = ("option", "")
        for attr, value in exact.values.get(key, {}).items():
            el.set(attr, value)
        if tag == "body":
            inertial = el.find("inertial")
            for attr, value in exact.values.get(("inertial", el.get("name", "")), {}).items():
                inertial.set(attr, value)  # type: ignore[union-attr]
    ET.indent(root, space="  ")
    return ET.tostring(root, encoding="unicode") + "\n"


def generate(scenes: Iterable[Path], out_dir: Path, *, check: bool = False) -> list[Path]:
    """Write (or, with ``check``, compare) the MJCF of every scene file in ``scenes``: each
    ``NAME.toml`` gets ``out_dir/NAME.xml``, the full-precision MJCF of :func:`to_xml`, written
    atomically (``evs gen``).

    Returns:
        The files that were stale or missing (all written ones if not ``check``).
    """
    changed = []
    if not check:
        out_dir.mkdir(parents=True, exist_ok=True)
    for path in scenes:
        xml = to_xml(Scene.load(path))
        target = out_dir / f"{Path(path).stem}.xml"
        if not target.exists() or target.read_text(encoding="utf-8") != xml:
            changed.append(target)
            if not check:
                atomic_write_text(target, xml)
    return changed


def joint_addresses(model: mujoco.MjModel, rows: int, cols: int) -> dict[str, np.ndarray]:
    """qpos address of each square's ``x``, ``y`` and ``rz`` joint: (rows, cols) int arrays,
    -1 where the square has no such joint (a held dof)."""
    out = {}
    for dof in ("x", "y", "rz"):
        a = -np.ones((rows, cols), dtype=int)
        for i in range(rows):
            for j in range(cols):
                jid = mujoco.mj_name2id(
                    model, mujoco.mjtObj.mjOBJ_JOINT, f"{body_name(i, j)}_{dof}"
                )
                if jid >= 0:
                    a[i, j] = model.jnt_qposadr[jid]
        out[dof] = a
    return out


def compile_model(scene: Scene) -> mujoco.MjModel:
    """The model the engine runs: compiled from :func:`to_xml`'s text, as any MuJoCo tool would."""
    return mujoco.MjModel.from_xml_string(to_xml(scene))


# ---- compile once ------------------------------------------------------------------------------
def structure_key(scene: Scene) -> str:
    """Hash of what decides the compiled model's elements and geometry: size, rest geometry
    (theta0, l), dofs, lateral and right boundaries, contact and visual geoms, which ends are
    driven (column 0 always, the last column with ``[drive_right]``) and whether each driven
    column rotates. Two scenes with the same key compile to the same bodies, joints,
    sites, tendons and geoms; they differ at most in the values :func:`set_fields` writes.

    Exact (``float.hex``), not :func:`evs.mjcf_gen.digest.digest`'s rounding: the key never
    leaves the process (the compiled-structure cache), and reuse must be bit-exact."""
    p = scene.params
    text = json.dumps(
        {
            "rows": scene.rows,
            "columns": scene.columns,
            "theta0": p.theta0.hex(),
            "l": p.l.hex(),
            "dofs": scene.physics.dofs,
            "lateral": scene.physics.lateral,
            "right": scene.physics.right,
            "contact": scene.physics.contact,
            "visual": scene.physics.visual,
            "driven_rz": has_rz(scene, 0),
            "right_driven": scene.right_driven,
            "right_driven_rz": scene.right_driven and has_rz(scene, scene.columns - 1),
        },
        sort_keys=True,
    )
    return hashlib.sha256(text.encode()).hexdigest()[:16]


@dataclass(frozen=True)
class FieldMap:
    """Where a scene's values sit in a compiled model: body ids (rows, cols) and, per hinge, the
    spring and torsion tendon ids (-1 where a hinge has no torsion tendon) and its weight."""

    body: np.ndarray
    spring: np.ndarray
    torsion: np.ndarray
    weight: np.ndarray
    # a periodic lattice's wrap forces: actuator ids, the hinge of each, its sign (+1 on vertex
    # a, -1 on vertex b) and the period |s| (m): force = sign (k w) |s|, as built
    wrap: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    wrap_hinge: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=int))
    wrap_sign: np.ndarray = field(default_factory=lambda: np.zeros(0))
    wrap_length: np.ndarray = field(default_factory=lambda: np.zeros(0))

    @classmethod
    def of(cls, model: mujoco.MjModel, scene: Scene) -> FieldMap:
        obj = mujoco.mjtObj
        body = np.array(
            [
                [
                    mujoco.mj_name2id(model, obj.mjOBJ_BODY, body_name(i, j))
                    for j in range(scene.columns)
                ]
                for i in range(scene.rows)
            ]
        )
        hinges, weight = scene.hinges()
        names = [
            (bool(v), int(i), int(j))
            for v, i, j in zip(hinges.vertical, hinges.ia, hinges.ja, strict=True)
        ]
        spring = np.array(
            [mujoco.mj_name2id(model, obj.mjOBJ_TENDON, hinge_name("spring", *n)) for n in names]
        )
        torsion = np.array(
            [mujoco.mj_name2id(model, obj.mjOBJ_TENDON, hinge_name("torsion", *n)) for n in names]
        )
        wrap, of, sign, length = [], [], [], []
        shift = hinges.shifts()
        for h in np.flatnonzero(np.any(shift, axis=1)):
            for end, sgn in (("a", 1.0), ("b", -1.0)):
                name = wrap_force_name(end, int(hinges.ja[h]))
                wrap.append(mujoco.mj_name2id(model, obj.mjOBJ_ACTUATOR, name))
                of.append(h)
                sign.append(sgn)
                length.append(float(np.hypot(*shift[h])))
        return cls(
            body=body,
            spring=spring,
            torsion=torsion,
            weight=weight,
            wrap=np.array(wrap, dtype=int),
            wrap_hinge=np.array(of, dtype=int),
            wrap_sign=np.array(sign, dtype=float),
            wrap_length=np.array(length, dtype=float),
        )


@dataclass(frozen=True)
class FieldValues:
    """Every value of a scene that :func:`set_fields` writes into a compiled model, and nothing
    else: set_fields reads the scene only through these. Plain numbers (exact floats), so that
    two scenes compare and hash by them (``evs.models.engine._stability_key``).

    ``OPTIONS`` names the fields that are MuJoCo options, not model arrays: they do not change
    the model's stiffness or masses (its stability limit)."""

    m: float  # kg
    J: float  # kg m^2
    mass_factors: tuple[float, ...]  # (rows * cols,) row by row, defects included
    k: float  # N/m
    k_theta: float  # N m/rad
    damping: float  # N m s/rad
    energy: bool  # the energy flag (energy recorded)
    integrator: str

    OPTIONS: ClassVar[tuple[str, ...]] = ("energy", "integrator")

    @classmethod
    def of(cls, scene: Scene) -> FieldValues:
        p = scene.params
        return cls(
            m=float(p.m),
            J=float(p.J),
            mass_factors=tuple(float(x) for x in scene.mass_factors().ravel()),
            k=float(p.k),
            k_theta=float(p.k_theta),
            damping=float(scene.physics.damping),
            energy="energy" in scene.run.fields,
            integrator=scene.run.integrator,
        )

    def model_values(self) -> dict[str, Any]:
        """The fields that are model arrays (not ``OPTIONS``), by name."""
        return {
            f.name: getattr(self, f.name)
            for f in dataclasses.fields(self)
            if f.name not in self.OPTIONS
        }


def set_fields(model: mujoco.MjModel, scene: Scene, fields: FieldMap) -> bool:
    """Write the values of ``scene`` that MuJoCo keeps as model fields into ``model``, compiled
    from a scene with the same :func:`structure_key`: masses and inertias (defects included),
    tendon stiffness (k, k_theta), hinge damping, the integrator and the energy flag, all read
    from :class:`FieldValues` ``.of(scene)``. The timestep is the caller's (it may depend on the
    stability limit of these values).

    Returns:
        Whether masses changed; then ``mujoco.mj_setConst`` has updated the constants derived
        from them (``dof_M0``, subtree masses, inverse weights)."""
    v = FieldValues.of(scene)
    b = fields.body
    f = np.array(v.mass_factors).reshape(b.shape)
    mass = v.m * f
    inertia = np.stack([v.J / 2 * f, v.J / 2 * f, v.J * f], axis=-1)  # thin plate, as built
    w = fields.weight
    model.tendon_stiffness[fields.spring] = v.k * w
    model.actuator_biasprm[fields.wrap, 0] = (
        fields.wrap_sign * (v.k * w[fields.wrap_hinge]) * fields.wrap_length
    )
    has_t = fields.torsion >= 0
    model.tendon_stiffness[fields.torsion[has_t]] = v.k_theta * w[has_t]
    model.tendon_damping[fields.torsion[has_t]] = v.damping * w[has_t]
    set_effect_flags(model.opt, v.damping, v.energy)
    model.opt.integrator = INTEGRATOR_ENUM[v.integrator]
    changed = not (
        np.array_equal(model.body_mass[b], mass) and np.array_equal(model.body_inertia[b], inertia)
    )
    if changed:
        model.body_mass[b] = mass
        model.body_inertia[b] = inertia
        mujoco.mj_setConst(model, mujoco.MjData(model))
    return changed
