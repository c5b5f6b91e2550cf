"""MuJoCo engine: load the scene's MJCF, apply the prescribed drive, step, record a Trajectory.

The driven column's x (and, for the soliton drive, rz) follows the drive; y and rz are otherwise
held because those joints do not exist. How the drive enters the integration decides the order
of convergence:

- ``RK4`` (default): a stage-timed classical RK4 built on ``mj_forward``. At each of the four
  stages the driven joints are set to the drive's position and velocity *at that stage's time*
  and MuJoCo computes the free dofs' accelerations; the update is RK4's. It converges at 4th
  order (tests/models/test_engine.py measures the slope). A run's loop takes the drive from tables
  evaluated once at every stage time (:meth:`Engine.drive_table`) and computes the stages in
  place in two small compiled loops (:class:`_RK4`): :meth:`Engine.rk4_step`, step by step,
  to the bit, with little Python between the ``mj_forward`` calls. Their arithmetic is the
  lattice's and the chain's compiled RK4's (:func:`evs.models.integrators.stage` and
  :func:`evs.models.integrators.update`); the loop itself cannot be theirs, since MuJoCo
  computes each stage's accelerations.
- ``Euler`` and ``implicitfast``: MuJoCo's own ``mj_step``, with the drive set at the start of
  each step. Both are first order.
- ``mujoco-RK4``: MuJoCo's built-in RK4, which holds the driven qpos and qvel constant across its
  stages. It converges at 2nd order only (the drive enters at the step's start).

Compile once: the compiled model of a scene is kept per :func:`evs.mjcf_gen.build.structure_key`
(size, rest geometry, dofs, boundaries, contact, visual geoms). A later scene with the same
structure reuses it; :func:`evs.mjcf_gen.build.set_fields` writes what differs (masses, inertias,
stiffnesses, damping, integrator, energy flag) and the timestep into the model. The stability
limit omega_max is cached per structure and those values.

Divergence is detected at every recorded step: a non-finite state, a MuJoCo warning, or kinetic
energy above ``n_squares * k * a^2`` (every square carrying the energy of a spring stretched by a
whole lattice spacing: far outside the model). The run stops with a :class:`DivergenceError`
naming the time and the timestep, and the likely cause (:func:`evs.models.divergence.divergence`):
a timestep above the stability limit (then the limit, and a stable timestep that divides the
record period), or, at a stable timestep ("auto" or one at or below the limit),
the state by then against the limits of rigid squares on hinges
(:func:`evs.mjcf_gen.limits.physical_limits`: past the contact limit, squares would touch).

An explicit timestep must divide the record period (:func:`evs.mjcf_gen.scene.grid_timestep`:
seconds within ``DIVIDES_RTOL`` of T_rec/n, run as T_rec/n, or "T_rec/N"), else the records
would be off the grid: it is refused before anything is built. A build
estimated above ``evs.mjcf_gen.cost.PROGRESS_ABOVE_S`` says so on stderr first.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import threading
import time
from collections import OrderedDict
from dataclasses import dataclass

import mujoco
import numba
import numpy as np

from evs.mjcf_gen.build import (
    NO_TRANSVERSE_STIFFNESS,
    FieldMap,
    FieldValues,
    auto_timestep,
    build_spec,
    check_buildable,
    driven_last,
    has_rz,
    joint_addresses,
    set_fields,
    structure_key,
)
from evs.mjcf_gen.cost import Cost, announce, arena_bytes, build_cost
from evs.mjcf_gen.scene import INTEGRATORS, Scene, grid_timestep, parse_timestep
from evs.mjcf_gen.stability import LIMIT, free_dof_indices, max_frequency
from evs.models import integrators
from evs.models.divergence import (
    DivergenceError,  # noqa: F401 (re-exported: evs.models.engine.DivergenceError)
    UnstableTimestepError,  # noqa: F401 (re-exported)
    divergence,
    energy_bound,
    is_above,
    unstable_timestep,
)
from evs.models.drives import Drive
from evs.models.model import (
    CostLaws,
    Model,
    check_record_grid,
    record_values,
    records,
    run_cost,
    start_record,
)
from evs.models.progress import bar as progress_bar
from evs.models.scene_drive import drive_of, drive_right_of
from evs.models.state import State
from evs.models.trajectory import VELOCITIES, Trajectory, model_meta

# compiled structures kept per process (a sweep worker keeps the few it meets)
CACHE_SIZE = 8


@dataclass
class Structure:
    """A compiled model and the index maps that do not change with its field values."""

    key: str
    model: mujoco.MjModel
    data: mujoco.MjData
    fields: FieldMap
    free: np.ndarray  # (nfree,) dof indices (nq == nv for slide/hinge joints)
    x_adr: np.ndarray  # (rows, cols) qpos index of x, y, rz; -1 where the joint is absent
    y_adr: np.ndarray
    rz_adr: np.ndarray
    compile_s: float

    @classmethod
    def compile(cls, scene: Scene) -> Structure:
        """Build and compile the scene's MjSpec (the same model ``evs gen`` writes as MJCF)."""
        t0 = time.perf_counter()
        spec = build_spec(scene, timestep=1e-5)[0]
        arena = arena_bytes(scene)
        if arena is not None:  # the model's own need, not MuJoCo's ~48 nv^2 bytes
            spec.memory = arena
        model = spec.compile()
        adr = joint_addresses(model, scene.rows, scene.columns)
        return cls(
            key=structure_key(scene),
            model=model,
            data=mujoco.MjData(model),
            fields=FieldMap.of(model, scene),
            free=free_dof_indices(model, driven_last(scene)),
            x_adr=adr["x"],
            y_adr=adr["y"],
            rz_adr=adr["rz"],
            compile_s=time.perf_counter() - t0,
        )


class _Cache(threading.local):
    """Per thread (a structure's MjData is its state): compiled structures, least recently
    used last out, and omega_max per structure and field values."""

    def __init__(self) -> None:
        self.structures: OrderedDict[str, Structure] = OrderedDict()
        self.omega: dict[str, float] = {}


_CACHE = _Cache()


def clear_cache() -> None:
    """Forget this thread's compiled structures and stability limits."""
    _CACHE.structures.clear()
    _CACHE.omega.clear()


def is_compiled(scene: Scene) -> bool:
    """Whether this thread holds the compiled structure of ``scene`` (a run builds nothing)."""
    return structure_key(scene) in _CACHE.structures


def structure(scene: Scene, *, say: bool = True) -> tuple[Structure, bool]:
    """The compiled structure of ``scene`` and whether it came from the cache; a build
    estimated over ``PROGRESS_ABOVE_S`` says so first (``say``; evs.models.runs.simulate
    announces the whole run instead).

    Raises:
        ValueError: a scene the engine cannot build (:func:`check_buildable`), refused even
            when a structure of its key is cached.
    """
    check_buildable(scene)
    key = structure_key(scene)
    cache = _CACHE.structures
    if key in cache:
        cache.move_to_end(key)
        return cache[key], True
    if say:
        announce(build_cost(scene))
    st = Structure.compile(scene)
    cache[key] = st
    while len(cache) > CACHE_SIZE:
        cache.popitem(last=False)
    return st, False


def _stability_key(scene: Scene) -> str:
    """The key of omega_max: the structure and every model value that set_fields writes
    (:meth:`FieldValues.model_values`, so a value added there is in the key)."""
    # exact floats (repr), not evs.mjcf_gen.digest's rounding: the key never leaves the process
    # (the omega_max cache) and a reused limit must be the scene's own, bit for bit
    text = json.dumps([structure_key(scene), FieldValues.of(scene).model_values()])
    return hashlib.sha256(text.encode()).hexdigest()[:16]


@dataclass
class Engine:
    """A scene on its compiled structure: the drive, the timestep and the per-scene arrays.

    The structure (model and data) is shared with every later Engine of the same structure in
    this thread, which writes its own field values into it: use one Engine at a time."""

    scene: Scene
    structure: Structure
    drive: Drive
    drv_x: np.ndarray  # (rows,) qpos index of the driven x joints
    drv_rz: np.ndarray | None  # (rows,) driven rz joints, if the drive rotates them
    drv_sign: np.ndarray  # (rows,) orientation sign of the driven squares
    sign: np.ndarray  # (rows, cols)
    omega_max: float  # rad/s, largest linear frequency of the free dofs
    reused: bool  # the structure came from the cache
    # the last column's drive ([drive_right], pushing toward -x), its x and rz joints and
    # signs, as column 0's; None where the last column is not driven
    drive_right: Drive | None = None
    drv_x_right: np.ndarray | None = None
    drv_rz_right: np.ndarray | None = None
    drv_sign_right: np.ndarray | None = None

    @property
    def model(self) -> mujoco.MjModel:
        return self.structure.model

    @property
    def data(self) -> mujoco.MjData:
        return self.structure.data

    @property
    def free(self) -> np.ndarray:
        return self.structure.free

    @classmethod
    def load(
        cls, scene: Scene, *, timestep: float | str | None = None, announce: bool = True
    ) -> Engine:
        """The scene on its (cached) compiled structure, with the timestep set: ``timestep``
        if given (seconds or "T_rec/N", on the record grid: :func:`grid_timestep`; or "auto"),
        else the scene's ("auto" resolved from the cached omega_max)."""
        st, reused = structure(scene, say=announce)
        set_fields(st.model, scene, st.fields)
        skey = _stability_key(scene)
        if skey not in _CACHE.omega:
            _CACHE.omega[skey] = max_frequency(st.model, st.free)
        omega = _CACHE.omega[skey]
        if timestep is None:
            timestep = scene.run.timestep
        elif timestep != "auto":  # seconds or T_rec/N, on the record grid
            timestep = grid_timestep(timestep, 1.0 / scene.run.record_rate_hz)[0]
        if timestep == "auto":
            limit = LIMIT[scene.run.integrator] / omega
            timestep = auto_timestep(limit, scene.run.record_rate_hz)
        st.model.opt.timestep = float(timestep)
        sign = scene.lattice.sign()
        rz0, rzn = st.rz_adr[:, 0], st.rz_adr[:, -1]
        right = drive_right_of(scene)
        return cls(
            scene=scene,
            structure=st,
            drive=drive_of(scene),
            drv_x=st.x_adr[:, 0].copy(),
            drv_rz=rz0.copy() if np.all(rz0 >= 0) else None,
            drv_sign=sign[:, 0].copy(),
            sign=sign,
            omega_max=omega,
            reused=reused,
            drive_right=right,
            drv_x_right=st.x_adr[:, -1].copy() if right is not None else None,
            drv_rz_right=rzn.copy() if right is not None and np.all(rzn >= 0) else None,
            drv_sign_right=sign[:, -1].copy() if right is not None else None,
        )

    @property
    def timestep(self) -> float:
        return float(self.model.opt.timestep)

    # ---- pieces ----------------------------------------------------------------------------
    def set_drive(self, t: float) -> None:
        """Set the driven joints' position and velocity to the drives' at time t (column 0's,
        and the last column's with ``[drive_right]``)."""
        d = self.data
        u, v, _ = self.drive.displacement(t)
        d.qpos[self.drv_x] = u
        d.qvel[self.drv_x] = v
        if self.drv_rz is not None:
            th, om, _ = self.drive.rotation(t)
            d.qpos[self.drv_rz] = self.drv_sign * th
            d.qvel[self.drv_rz] = self.drv_sign * om
        if self.drive_right is not None:
            u, v, _ = self.drive_right.displacement(t)
            d.qpos[self.drv_x_right] = u
            d.qvel[self.drv_x_right] = v
            if self.drv_rz_right is not None:
                th, om, _ = self.drive_right.rotation(t)
                d.qpos[self.drv_rz_right] = self.drv_sign_right * th
                d.qvel[self.drv_rz_right] = self.drv_sign_right * om

    def drive_table(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """:meth:`set_drive` at many times at once: the driven joints' addresses (nd,) (x and
        rz of column 0, then of the last column with ``[drive_right]``) and their positions
        and velocities at each time of ``t``, each (nt, nd), every drive evaluated once on all
        of ``t``. Setting ``qpos[adr] = pos[i]``, ``qvel[adr] = vel[i]`` is :meth:`set_drive`
        at ``t[i]``, the same values to the bit."""
        t = np.asarray(t, dtype=float)
        adr, pos, vel = [], [], []
        sides = [(self.drive, self.drv_x, self.drv_rz, self.drv_sign)]
        if self.drive_right is not None:
            sides.append(
                (self.drive_right, self.drv_x_right, self.drv_rz_right, self.drv_sign_right)
            )
        for drive, x, rz, sign in sides:
            u, v, _ = (np.broadcast_to(a, t.shape) for a in drive.displacement(t))
            adr.append(x)
            pos.append(np.repeat(u[:, None], len(x), axis=1))
            vel.append(np.repeat(v[:, None], len(x), axis=1))
            if rz is not None:
                th, om, _ = (np.broadcast_to(a, t.shape) for a in drive.rotation(t))
                adr.append(rz)
                pos.append(sign * th[:, None])
                vel.append(sign * om[:, None])
        return (
            np.concatenate(adr),
            np.ascontiguousarray(np.concatenate(pos, axis=1)),
            np.ascontiguousarray(np.concatenate(vel, axis=1)),
        )

    def acceleration(self, t: float, q: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Free dofs' accelerations at (t, q, v) with the drive at t: (nfree,)."""
        d = self.data
        d.time = t
        d.qpos[self.free] = q
        d.qvel[self.free] = v
        self.set_drive(t)
        mujoco.mj_forward(self.model, d)
        return d.qacc[self.free]

    def rk4_step(self, t: float, h: float) -> None:
        """One stage-timed RK4 step of the free dofs, from t to t + h."""
        d = self.data
        q0, v0 = d.qpos[self.free], d.qvel[self.free]
        a1 = self.acceleration(t, q0, v0)
        q2, v2 = q0 + 0.5 * h * v0, v0 + 0.5 * h * a1
        a2 = self.acceleration(t + 0.5 * h, q2, v2)
        q3, v3 = q0 + 0.5 * h * v2, v0 + 0.5 * h * a2
        a3 = self.acceleration(t + 0.5 * h, q3, v3)
        q4, v4 = q0 + h * v3, v0 + h * a3
        a4 = self.acceleration(t + h, q4, v4)
        d.qpos[self.free] = q0 + h / 6 * (v0 + 2 * v2 + 2 * v3 + v4)
        d.qvel[self.free] = v0 + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4)
        d.time = t + h
        self.set_drive(t + h)

    def mujoco_step(self, t: float) -> None:
        """One ``mj_step`` with the drive set at the start of the step."""
        d = self.data
        d.time = t
        self.set_drive(t)
        mujoco.mj_step(self.model, d)

    def record(self):
        """Current (u, v, theta) of all squares: each (rows, cols)."""
        q = self.data.qpos
        st = self.structure
        u = np.where(st.x_adr >= 0, q[np.maximum(st.x_adr, 0)], 0.0)
        v = np.where(st.y_adr >= 0, q[np.maximum(st.y_adr, 0)], 0.0)
        rz = np.where(st.rz_adr >= 0, q[np.maximum(st.rz_adr, 0)], 0.0)
        return u, v, self.sign * rz

    def records(self, states: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """:meth:`record` of many states at once: qpos (nrec, nq) -> (u, v, theta), each
        (nrec, rows, cols)."""
        st = self.structure

        def field(adr: np.ndarray) -> np.ndarray:
            return np.where(adr >= 0, states[:, np.maximum(adr, 0)], 0.0)

        return field(st.x_adr), field(st.y_adr), self.sign * field(st.rz_adr)

    def stable_timestep(self, integrator: str | None = None) -> float:
        """Largest stable timestep of this model for ``integrator`` (s), from omega_max."""
        integ = integrator or self.scene.run.integrator
        return LIMIT[integ] / self.omega_max

    def kinetic_energy(self) -> float:
        return float(0.5 * (self.model.dof_M0 * self.data.qvel**2).sum())


def simulate(
    scene: Scene,
    *,
    timestep: float | None = None,
    integrator: str | None = None,
    check_timestep: bool = True,
    progress: bool | None = None,
    announce: bool = True,
    initial_state: State | None = None,
) -> Trajectory:
    """Run the scene in MuJoCo and record its fields at its record rate.

    Args:
        scene: validated scene.
        timestep: overrides the scene's (default: the scene's): seconds, "T_rec/N" or
            "auto" (:func:`evs.mjcf_gen.scene.parse_timestep`); seconds within
            ``DIVIDES_RTOL`` of T_rec/n run as T_rec/n (``meta["timestep_given"]``).
        integrator: overrides the scene's (RK4, Euler, implicitfast, mujoco-RK4).
        check_timestep: refuse a timestep above the stability limit before running (a
            :class:`UnstableTimestepError`); if False, run and let divergence detection stop it.
        progress: show a progress bar (default: when stderr is a terminal).
        announce: say so on stderr before a build estimated over ``PROGRESS_ABOVE_S``.
        initial_state: run from this state (:class:`evs.models.state.State` of this scene's
            engine model: ``qpos``, ``qvel``, :func:`state_layout`) at its time, a record time,
            to the scene's duration, the drives continued on the scene's clock; default from
            rest at t = 0. Fixed-step runs continue to the bit: the steps are counted from
            t = 0 (``n dt``) as in a run from rest.

    Returns:
        Trajectory with ``meta`` holding the integrator, timestep (as used), timestep_given,
        steps, build and wall times (the common schema is written by ``evs.models.runs``),
        its ``state`` the state at the last record, and the velocities where the scene
        records them (``run.fields``).

    Raises:
        TypeError: a timestep that is not a number, "auto" or "T_rec/N" (``"1e-4"``).
        ValueError: a timestep that does not divide the record period;
            :class:`UnstableTimestepError` (a ValueError), one above the stability limit.
        DivergenceError: (a RuntimeError) the run blew up.
        StateError: (a ValueError) ``initial_state`` is not a state of this scene's engine
            model, or not at a record time.
    """
    if integrator is not None and integrator != scene.run.integrator:
        scene = scene.with_overrides({"run.integrator": integrator})
    integ = scene.run.integrator
    given = scene.run.timestep if timestep is None else parse_timestep(timestep)
    auto = given == "auto"
    if not auto:  # before building: records off the grid are refused, T_rec/n snapped
        what = "timestep" if timestep is not None else "run.timestep"
        timestep = grid_timestep(given, 1.0 / scene.run.record_rate_hz, what=what)[0]
    wall0 = time.perf_counter()
    eng = Engine.load(scene, timestep=timestep, announce=announce)
    dt = eng.timestep
    if check_timestep and not auto and is_above(dt, eng.stable_timestep()):
        raise unstable_timestep(
            dt,
            method=integ,
            omega_max=eng.omega_max,
            record_rate_hz=scene.run.record_rate_hz,
            offer_auto=True,
        )
    run = scene.run
    nsteps = round(run.duration / dt)
    # record at the step nearest each record time (exact if dt divides the record period);
    # from a state, from its record on (step n0)
    k0 = start_record(scene, initial_state)
    rec_steps = np.minimum(np.round(run.record_times() / dt).astype(int), nsteps)[k0:]
    n0 = int(rec_steps[0])
    nrec = len(rec_steps)
    T = rec_steps * dt
    E = np.zeros(nrec) if "energy" in run.fields else None
    e_bound = energy_bound(scene)
    model, d = eng.model, eng.data
    mujoco.mj_resetData(model, d)
    layout = state_layout(scene, model)
    if initial_state is not None:
        initial_state.check("engine", layout, model.nq)
        d.qpos[:] = initial_state.q
        d.qvel[:] = initial_state.v
    eng.set_drive(n0 * dt)
    build_s = time.perf_counter() - wall0
    bar = progress_bar(nsteps - n0, scene.name, "step", progress, leave=False)
    step_wall = time.perf_counter()
    # the drives at every time a step sets them (:meth:`Engine.drive_table`), evaluated once:
    # t_n = n dt (records, stage 1, mj_step), and RK4's t_n + dt/2 and t_n + dt, n from n0
    tn = np.arange(n0, nsteps + 1) * dt
    adr, at_q, at_v = eng.drive_table(tn)
    stepper = _RK4(eng, adr, tn[:-1], dt) if integ == "RK4" else None
    qpos, qvel = d.qpos, d.qvel
    states = np.empty((nrec, model.nq))  # qpos at each record
    velocities = any(f in run.fields for f in VELOCITIES)
    vstates = np.empty((nrec, model.nv)) if velocities else None  # qvel at each record
    final_v = np.empty(model.nv)
    m0 = model.dof_M0
    k = 0
    for n in range(n0, nsteps + 1):
        t = n * dt
        i = n - n0  # the tables' row of step n
        while k < nrec and rec_steps[k] == n:
            d.time = t
            qpos[adr] = at_q[i]
            qvel[adr] = at_v[i]
            if E is not None:
                mujoco.mj_forward(model, d)
                E[k] = d.energy[0] + d.energy[1]
            states[k] = qpos
            if vstates is not None:
                vstates[k] = qvel
            if k == nrec - 1:
                final_v[:] = qvel
            # a cheap test first (the kinetic energy as Engine.kinetic_energy computes it); the
            # reference check, which says why, where it fails
            kin = 0.5 * (m0 * qvel**2).sum()
            fine = kin <= e_bound and math.isfinite(qpos.sum()) and not d.warning.number.any()
            why = None if fine else _diverged(eng, e_bound)
            if why is not None:
                rec = (T[: k + 1], *eng.records(states[: k + 1]))
                raise divergence(
                    scene,
                    t,
                    dt,
                    why,
                    method=integ,
                    omega_max=eng.omega_max,
                    auto=auto,
                    records=rec,
                    offer_auto=True,
                )
            k += 1
        if n == nsteps:
            break
        if stepper is not None:
            stepper.step(i, t, at_q[i], at_v[i])
        else:
            d.time = t
            qpos[adr] = at_q[i]
            qvel[adr] = at_v[i]
            mujoco.mj_step(model, d)
        bar.update(1)
    U, V, TH = eng.records(states)
    rates = dict(zip(VELOCITIES, eng.records(vstates), strict=True)) if velocities else {}
    step_s = time.perf_counter() - step_wall
    bar.close()
    meta = model_meta(
        "engine",
        integ,
        timestep=dt,
        steps=nsteps - n0,
        stages=4 if integ == "RK4" else 1,
        build_s=build_s,
        wall_s=step_s,
        compiled=not eng.reused,
        omega_max=eng.omega_max,
        timestep_given=given,  # as given (a number, T_rec/N or auto); timestep: as used
    )
    final = State(float(T[-1]), states[-1], final_v, "engine", layout)
    return Trajectory(t=T, u=U, v=V, theta=TH, energy=E, meta=meta, state=final, **rates)


def state_layout(scene: Scene, model: mujoco.MjModel) -> str:
    """What orders an engine state of ``scene`` (:class:`evs.models.state.State`): the
    lattice, its dofs and boundaries, which columns are driven and which rotate, and the
    compiled model's ``qpos`` length (its joints in body order, ``square_{i}_{j}_x, _y,
    _rz`` as they exist)."""
    last = scene.columns - 1
    ends = [f"column 0 (x{', rz' if has_rz(scene, 0) else ''})"]
    if scene.right_driven:
        ends.append(f"column {last} (x{', rz' if has_rz(scene, last) else ''})")
    ph = scene.physics
    return (
        f"engine {scene.rows}x{scene.columns}, dofs {', '.join(ph.dofs)}, lateral {ph.lateral}, "
        f"right {ph.right}, driven {' and '.join(ends)}: qpos of {model.nq} joints"
    )


@numba.njit(cache=True)
def _rk4_stage(qpos, qvel, q0, v0, v, a, c, adr, dq, dv, v_out, a_out):  # pragma: no cover
    """One RK4 stage's state: ``qpos = q0 + c v``, ``qvel = v0 + c a``
    (:func:`evs.models.integrators.stage`), ``v_out = qvel``, ``a_out = a`` (the previous
    stage's qacc, kept), then the driven joints ``adr`` at ``(dq, dv)``."""
    integrators.stage(q0, v0, c, v, a, qpos, qvel)
    for i in range(qpos.shape[0]):
        v_out[i] = qvel[i]
        a_out[i] = a[i]
    for j in range(adr.shape[0]):
        qpos[adr[j]] = dq[j]
        qvel[adr[j]] = dv[j]


@numba.njit(cache=True)
def _rk4_update(
    qpos, qvel, q0, v0, v2, v3, v4, a1, a2, a3, a4, h6, adr, dq, dv
):  # pragma: no cover
    """RK4's update (:func:`evs.models.integrators.update`), in :meth:`Engine.rk4_step`'s order
    of operations, ``q0 + h/6 (v0 + 2 v2 + 2 v3 + v4)`` and ``v0 + h/6 (a1 + 2 a2 + 2 a3 +
    a4)``, then the driven joints at ``(dq, dv)`` (a state that is not finite is the
    divergence check's, at the records)."""
    integrators.update(q0, v0, h6, v0, v2, v3, v4, a1, a2, a3, a4, qpos, qvel)
    for j in range(adr.shape[0]):
        qpos[adr[j]] = dq[j]
        qvel[adr[j]] = dv[j]


class _RK4:
    """:meth:`Engine.rk4_step` without its Python overheads: the drive taken from tables
    evaluated once (:meth:`Engine.drive_table`), the stages and the update computed on the whole
    qpos and qvel in place by two small compiled loops (every dof that is not free is driven:
    the drive overwrites what they wrote there), in buffers allocated once. The same operations
    on the free dofs, in the same order, as :meth:`Engine.rk4_step`: the same state to the bit
    (``tests/system/test_overheads.py``)."""

    def __init__(self, eng: Engine, adr: np.ndarray, tn: np.ndarray, h: float):
        self.model, self.data = eng.model, eng.data
        self.adr, self.h = np.ascontiguousarray(adr, dtype=np.int64), h
        self.hh, self.h6 = 0.5 * h, h / 6
        _, self.mid_q, self.mid_v = eng.drive_table(tn + 0.5 * h)
        _, self.end_q, self.end_v = eng.drive_table(tn + h)
        nv = self.model.nv
        self.q0, self.v0, self.v2, self.v3, self.v4, self.a1, self.a2, self.a3 = (
            np.empty(nv) for _ in range(8)
        )

    def step(self, n: int, t: float, dq: np.ndarray, dv: np.ndarray) -> None:
        """Step ``n``, from ``t`` to ``t + h``; (dq, dv) the drive at t."""
        m, d, adr, hh, h = self.model, self.data, self.adr, self.hh, self.h
        qpos, qvel, qacc = d.qpos, d.qvel, d.qacc
        q0, v0, v2, v3, v4 = self.q0, self.v0, self.v2, self.v3, self.v4
        a1, a2, a3 = self.a1, self.a2, self.a3
        mq, mv = self.mid_q[n], self.mid_v[n]
        d.time = t
        qpos[adr] = dq
        qvel[adr] = dv
        q0[:] = qpos
        v0[:] = qvel
        mujoco.mj_forward(m, d)
        _rk4_stage(qpos, qvel, q0, v0, v0, qacc, hh, adr, mq, mv, v2, a1)
        d.time = t + 0.5 * h
        mujoco.mj_forward(m, d)
        _rk4_stage(qpos, qvel, q0, v0, v2, qacc, hh, adr, mq, mv, v3, a2)
        mujoco.mj_forward(m, d)
        _rk4_stage(qpos, qvel, q0, v0, v3, qacc, h, adr, self.end_q[n], self.end_v[n], v4, a3)
        d.time = t + h
        mujoco.mj_forward(m, d)
        _rk4_update(
            qpos,
            qvel,
            q0,
            v0,
            v2,
            v3,
            v4,
            a1,
            a2,
            a3,
            qacc,
            self.h6,
            adr,
            self.end_q[n],
            self.end_v[n],
        )


def _diverged(eng: Engine, e_bound: float) -> str | None:
    """Why the current state is a divergence (None: it is not)."""
    d = eng.data
    if not (np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel))):
        return "the state is not finite"
    if np.any(d.warning.number > 0):
        names = [mujoco.mjtWarning(int(i)).name for i in np.flatnonzero(d.warning.number)]
        return f"MuJoCo warned ({', '.join(names)})"
    if eng.kinetic_energy() > e_bound:
        return f"kinetic energy {eng.kinetic_energy():.3g} J exceeds the bound {e_bound:.3g} J"
    return None


# ---- the engine's row in the table of models (evs.models.registry) -------------------------
# Its cost laws (CostLaws: seconds = a + b n, (a, b), n the squares), fitted to
# benchmarks/results/model_cost.json (benchmarks/model_cost.py: medians of 5 on this 2-core
# machine, one BLAS thread; each law the line through the smallest and the largest size
# measured, 240 and 3840 squares): the engine's RK4 0.69 and 8.9 ms a step at those sizes.
ENGINE_RK4 = (0.000138, 2.29e-06)  # per step
ENGINE_MUJOCO_RK4 = (2.8e-05, 2.3e-06)
ENGINE_EULER = (5.99e-05, 5.36e-07)
ENGINE_IMPLICITFAST = (3.39e-05, 5.71e-07)
ENGINE_RECORD = (0.0, 5.01e-08)  # per record


def _run(scene: Scene, s, progress: bool | None, initial_state: State | None) -> Trajectory:
    """The row's ``run``: :func:`simulate` with the settings ``s``."""
    return simulate(
        scene,
        timestep=s.timestep,
        integrator=s.method,
        check_timestep=s.check_timestep,
        progress=progress,
        announce=progress is False,  # else simulate announced the whole run, build included
        initial_state=initial_state,
    )


def _timestep(scene: Scene, settings, integrator: str) -> float:
    """The timestep the engine will take, s; for "auto", from the estimate
    ``omega_max ~ l sqrt(8 k w / (J f))`` (w the largest hinge weight, f the lightest
    square's mass factor: 14577 rad/s for the sample, whose measured omega_max is 13094)."""
    given = settings.timestep if settings.timestep is not None else scene.run.timestep
    period = 1.0 / scene.run.record_rate_hz
    if given != "auto":
        return grid_timestep(given, period)[0]
    p = scene.params
    weight = 2.0 if scene.physics.lateral in ("chain", "mirror") else 1.0
    lightest = float(scene.mass_factors().min()) if scene.defects else 1.0
    omega = p.l * math.sqrt(8.0 * p.k * weight / (p.J * lightest))
    return auto_timestep(LIMIT[integrator] / omega, scene.run.record_rate_hz)


def _estimate(scene: Scene, settings) -> Cost:
    """The row's ``estimate``: the build (unless compiled in this thread), the steps and the
    records (:func:`evs.models.model.run_cost`)."""
    n, nrec = scene.rows * scene.columns, records(scene)
    integ = settings.method or scene.run.integrator
    steps = round(scene.run.duration / _timestep(scene, settings, integ))
    stepping = steps * CostLaws.seconds(MODEL.laws.step[integ], n)
    values = 8.0 * nrec * record_values(scene)
    build = None if is_compiled(scene) else build_cost(scene)
    return run_cost(scene, "engine", MODEL.laws, stepping, stepping, values, values, build=build)


def _check(scene: Scene, settings) -> None:
    """The engine's timestep, given or else the scene's, must divide the record period."""
    if settings.timestep is None and scene.run.timestep != "auto":
        settings = dataclasses.replace(settings, timestep=scene.run.timestep)
        check_record_grid(scene, settings, "run.timestep")
    else:
        check_record_grid(scene, settings)


def _refusal(scene: Scene) -> tuple[str, str] | None:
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


MODEL = Model(
    "engine",
    INTEGRATORS,
    frozenset({"method", "timestep"}),
    _run,
    "MuJoCo: the scene's MJCF with the prescribed drive",
    __name__,
    effects=frozenset({"damping", "contact"}),
    auto_timestep=True,
    refusal=_refusal,
    check=_check,
    estimate=_estimate,
    laws=CostLaws(
        step={
            "RK4": ENGINE_RK4,
            "mujoco-RK4": ENGINE_MUJOCO_RK4,
            "Euler": ENGINE_EULER,
            "implicitfast": ENGINE_IMPLICITFAST,
        },
        record=ENGINE_RECORD,
    ),
)
