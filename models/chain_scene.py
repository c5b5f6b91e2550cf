"""The chain model (S8) on a scene: its row in the table of models, and its scene adapter over
both integrators, ``solve_ivp`` (:meth:`evs.models.chain.Chain.simulate`) and the compiled
fixed-step RK4 (:func:`evs.models.chain_fast.simulate`).

A scene the chain describes is one row of ``scene.columns`` squares tied to its mirror image
(lateral = "chain", dofs x, rz), free or driven at its right end, its squares all alike and its
springs isotropic (:func:`_refusal`). The chain runs in the scene's own derived
``params.normalized()``, its drives scaled to units of a and T = t sqrt(k/m); every row of the
Trajectory is the chain's row, as (S2) ties them, and ``v`` is 0 (no y motion).

A chain state (:class:`evs.models.state.State`) holds the free squares' ``U`` (units of a) and
``theta`` (rad), then their rates in normalised time; its time is the scene's, in s.
"""

from __future__ import annotations

import time

import numpy as np

from evs.mjcf_gen.cost import Cost
from evs.mjcf_gen.scene import Scene, grid_timestep
from evs.models import chain_fast
from evs.models.chain import ATOL, DEFAULT_METHOD, METHODS, RTOL, Chain
from evs.models.drives import Scaled
from evs.models.model import (
    CostLaws,
    Model,
    check_record_grid,
    record_values,
    records,
    run_cost,
    start_record,
)
from evs.models.scene_drive import drive_of, drive_right_of, motion_scales
from evs.models.state import State
from evs.models.trajectory import VELOCITIES, Trajectory

FIXED_STEP = (chain_fast.METHOD,)  # the compiled RK4


def state_layout(scene: Scene) -> str:
    """What orders a chain state of ``scene``: its squares and driven ends, the free squares'
    U and theta then their rates."""
    n = scene.columns
    free = n - 2 if scene.right_driven else n - 1
    ends = f"squares 0 and {n - 1}" if scene.right_driven else "square 0"
    return f"chain of {n} squares, driven {ends}: U, theta of the {free} free squares"


# the units of a chain state's entries (U, theta, then their rates in T = t sqrt(k/m)), for a
# tolerance given per unit
UNITS = ("a", "rad", "a/T", "rad/T")


def state_scales(scene: Scene, state: State | None = None) -> dict[str, float]:
    """The chain state's scale per unit (:data:`UNITS`): the scene's motion's
    (:func:`evs.models.scene_drive.motion_scales`, SI: from the drives, or where none moves from
    ``state``'s largest values) in the chain's units; what atol is scaled by when only rtol is
    given."""
    p = scene.params
    a, ts = p.a, p.time_scale
    measured = None
    if state is not None:
        nf = len(state.q) // 2
        measured = {
            "m": float(np.abs(state.q[:nf]).max(initial=0.0)) * a,
            "rad": float(np.abs(state.q[nf:]).max(initial=0.0)),
            "m/s": float(np.abs(state.v[:nf]).max(initial=0.0)) * a / ts,
            "rad/s": float(np.abs(state.v[nf:]).max(initial=0.0)) / ts,
        }
    si = motion_scales(scene, measured)
    return {
        "a": si["m"] / a,
        "rad": si["rad"],
        "a/T": si["m/s"] * ts / a,
        "rad/T": si["rad/s"] * ts,
    }


def run_scene(
    scene: Scene,
    *,
    variant: str | None = None,
    method: str | None = None,
    rtol: float | None = None,
    atol: float | None = None,
    timestep: float | str | None = None,
    check_timestep: bool = True,
    initial_state: State | None = None,
) -> Trajectory:
    """The chain model (S8) for a scene (module docstring): one row of ``scene.columns``
    squares driven by the scene's ``[drive]`` (and its last square by ``[drive_right]``), in the
    scene's own derived ``params.normalized()``. None takes the default (``energy``,
    :data:`evs.models.chain.DEFAULT_METHOD`, its RTOL and ATOL).

    Args:
        method: a ``solve_ivp`` method, or ``"RK4"`` (compiled, fixed step; then
            ``timestep``: seconds or ``"T_rec/N"`` that divide the record period, each record
            interval cut into that many equal steps).
        initial_state: run from this state (a chain state of this scene, :func:`state_layout`)
            at its time, a record time, to the scene's duration.

    Raises:
        ValueError: a timestep off the record grid, above the RK4 stability limit
            (``UnstableTimestepError``), or an initial_state that does not fit (StateError).
        RuntimeError: the solver failed or RK4 diverged.
    """
    t0 = time.perf_counter()
    p = scene.params
    record_t = scene.run.record_times()
    start = start_record(scene, initial_state)
    t_eval = record_t[start:]
    ch = Chain(n=scene.columns, norm=p.normalized(), variant=variant or "energy")
    drive = Scaled(drive_of(scene), length=p.a, time=p.time_scale)
    right = drive_right_of(scene)
    drive_right = None if right is None else Scaled(right, length=p.a, time=p.time_scale)
    T = t_eval / p.time_scale
    n = scene.columns
    stop = n - 1 if drive_right is not None else n
    state0: dict = {}
    if initial_state is not None:
        initial_state.check("chain", state_layout(scene), 2 * (stop - 1))
        nf = stop - 1
        for name, values in zip(
            ("U0", "theta0", "V0", "omega0"),
            (*np.split(initial_state.q, [nf]), *np.split(initial_state.v, [nf])),
            strict=True,
        ):
            full = np.zeros(n)
            full[1:stop] = values
            state0[name] = full
    build_s = time.perf_counter() - t0
    wall = time.perf_counter()
    method = method or DEFAULT_METHOD
    common = {"drive": drive, "drive_right": drive_right, "T_eval": T, "T0": float(T[0])}
    if method in FIXED_STEP:
        h = grid_timestep(timestep, 1.0 / scene.run.record_rate_hz)[0]
        sol = chain_fast.simulate(
            ch,
            float(T[-1]),
            timestep=h / p.time_scale,
            check_timestep=check_timestep,
            **common,
            **state0,
        )
        sol.meta.update(timestep=h, timestep_given=timestep, omega_max=sol.meta["omega_max"])
    else:
        per_unit = None
        if rtol is not None and atol is None:  # atol from rtol and the state's scale
            per_unit = {u: rtol * x for u, x in state_scales(scene, initial_state).items()}
            nf = stop - 1
            atol = np.repeat([per_unit[u] for u in UNITS], nf)
        sol = ch.simulate(
            float(T[-1]),
            method=method,
            rtol=rtol if rtol is not None else RTOL,
            atol=atol if atol is not None else ATOL,
            **common,
            **state0,
        )
        if per_unit is not None:
            sol.meta["atol"] = per_unit
    wall = time.perf_counter() - wall
    rows = scene.rows
    shape = (len(t_eval), rows, n)
    u = np.broadcast_to(sol.U[:, None, :] * p.a, shape).copy()
    theta = np.broadcast_to(sol.theta[:, None, :], shape).copy()
    energy = None
    fields = scene.run.fields
    if "energy" in fields and sol.energy is not None:
        energy = sol.energy * p.k * p.a**2 * rows  # per row (k a^2 units) times rows
    rates = {}
    if any(f in fields for f in VELOCITIES):
        u_t = sol.V * (p.a / p.time_scale)
        th_t = sol.omega / p.time_scale
        rates = {
            "u_t": np.broadcast_to(u_t[:, None, :], shape).copy(),
            "v_t": np.zeros(shape),
            "theta_t": np.broadcast_to(th_t[:, None, :], shape).copy(),
        }
    last = np.s_[-1, 1:stop]
    final = State(
        float(t_eval[-1]),
        np.concatenate([sol.U[last], sol.theta[last]]),
        np.concatenate([sol.V[last], sol.omega[last]]),
        "chain",
        state_layout(scene),
    )
    meta = sol.meta | {"build_s": build_s, "wall_s": wall}
    return Trajectory(
        t=t_eval,
        u=u,
        v=np.zeros_like(u),
        theta=theta,
        meta=meta,
        energy=energy,
        state=final,
        **rates,
    )


# ---- the chain's row in the table of models (evs.models.registry) --------------------------
# Its cost laws (CostLaws: seconds = a + b n, (a, b)), fitted to
# benchmarks/results/model_cost.json (benchmarks/model_cost.py: medians of 5 on this 2-core
# machine; the line through the smallest and the largest size measured, 40 and 200000 columns).
CHAIN_EVALUATION = (9.2e-05, 1.33e-07)  # per solve_ivp evaluation; n: the chain's columns
CHAIN_RECORD = (2.82e-06, 2.7e-08)  # n: the squares
CHAIN_EVALUATIONS_PER_T = {"DOP853": 56.5}
# per step of the compiled RK4, n the columns: medians of 5 of chain_fast.simulate's
# meta["wall_s"] / steps, 4.6 us at 40 columns and 29.6 ms at 200000 (the soliton drive, 1/8 of
# the stable step; the line through the largest, within 30% of the smallest)
CHAIN_RK4 = (0.0, 1.48e-07)


def _run(scene: Scene, s, progress: bool | None, initial_state: State | None) -> Trajectory:
    """The row's ``run``: :func:`run_scene` with the settings ``s``."""
    return run_scene(
        scene,
        variant=s.variant,
        method=s.method,
        rtol=s.rtol,
        atol=s.atol,
        timestep=s.timestep,
        check_timestep=s.check_timestep,
        initial_state=initial_state,
    )


def _estimate(scene: Scene, settings) -> Cost:
    """The row's ``estimate`` (:func:`evs.models.model.run_cost`): U, theta, V, omega of the row
    twice (solution and state), and the records of every square."""
    nrec = records(scene)
    laws = MODEL.laws
    values = 8.0 * (8 * scene.columns + record_values(scene) - 1) * nrec
    method = settings.method or DEFAULT_METHOD
    stepping = None
    if method in FIXED_STEP:
        sub = grid_timestep(settings.timestep, 1.0 / scene.run.record_rate_hz)[1]
        stepping = (nrec - 1) * sub * CostLaws.seconds(laws.step["RK4"], scene.columns)
    elif method in laws.evaluations_per_T:
        T = scene.run.duration / scene.params.time_scale
        evals = laws.evaluations_per_T[method] * T
        stepping = evals * CostLaws.seconds(laws.step["evaluation"], scene.columns)
    return run_cost(scene, "chain", laws, stepping, stepping or 0.0, values, values)


def _refusal(scene: Scene) -> tuple[str, str] | None:
    """The chain model (S8) is one row tied to its mirror images (S2), y fixed, free at the
    right end (or driven there, ``[drive_right]``), its squares all alike, its springs
    isotropic: a scene is that with lateral = "chain", right = "free", no defects and no
    k_s_over_k (as chain_40)."""
    ph = scene.physics
    why = None
    if ph.lateral != "chain":
        why = (
            f"has lateral = {ph.lateral!r} with {scene.rows} rows, which the chain model does not "
            "describe: it is the laterally tied lattice, lateral = 'chain' (2 rows, a row and its "
            "mirror image, dofs x, rz; as chain_40)"
        )
    elif ph.right != "free":
        why = f"has right = {ph.right!r}; the chain model's right end is free"
    elif scene.defects:
        why = "has defects (squares of other mass); the chain model's squares are all alike"
    elif ph.k_s_over_k is not None:
        why = (
            "has physics.k_s_over_k (a transverse hinge stiffness); the chain model's (S8) vertex "
            "springs are isotropic (the lattice model on this scene is the chain with k_s)"
        )
    return None if why is None else (f" {why}", "")


MODEL = Model(
    "chain",
    (*METHODS, *FIXED_STEP),
    frozenset({"method", "timestep", "rtol", "atol", "variant"}),
    _run,
    "the chain model (S8), energy, printed or eq1 variant",
    __name__,
    length_unit=lambda scene: scene.params.a,
    default_method=DEFAULT_METHOD,
    method_options={"timestep": FIXED_STEP, "rtol": METHODS, "atol": METHODS},
    needs_timestep=FIXED_STEP,
    refusal=_refusal,
    check=check_record_grid,
    estimate=_estimate,
    laws=CostLaws(
        step={"evaluation": CHAIN_EVALUATION, "RK4": CHAIN_RK4},
        record=CHAIN_RECORD,
        evaluations_per_T=CHAIN_EVALUATIONS_PER_T,
    ),
)
