"""Effects a scene calls for: damping and contact are real effects when on, absent when off."""

from __future__ import annotations

import mujoco
import numpy as np

from evs.mjcf_gen.build import compile_model, joint_addresses
from evs.models import engine
from evs.models.runs import load_scene


def _vmax(traj, row: int, col: int) -> float:
    return float(np.gradient(traj.u[:, row, col], traj.t).max())


def test_damping_reduces_pulse_by_less_than_ten_percent(pv):
    """Material damping (viscous, at the hinges' relative rotation) as the paper describes it:
    with the scene's documented c = 5e-6 N m s/rad, the pulse's peak velocity at square 20 of
    row 3 drops by a few percent and less than the paper's 10%."""
    plain = engine.simulate(load_scene("sample_6x40"))
    damped_scene = load_scene("sample_6x40_damped")
    assert compile_model(damped_scene).tendon_damping.max() > 0
    damped = engine.simulate(damped_scene)
    drop = 1 - _vmax(damped, 2, 19) / _vmax(plain, 2, 19)
    assert 0.01 < drop < pv("experiments.damping_effect").value
    th_drop = 1 - np.abs(damped.theta[:, 2, 19]).max() / np.abs(plain.theta[:, 2, 19]).max()
    assert 0.01 < th_drop < 0.1


def _contacts(traj, scene):
    """Evaluate each record in the scene's contact model: (min contact distance, max normal
    force) per record (distance < 0: penetration)."""
    sc = scene.with_overrides({"physics.contact": True})
    m = compile_model(sc)
    d = mujoco.MjData(m)
    sign = sc.lattice.sign()
    fields = {"x": traj.u, "y": traj.v, "rz": traj.theta * sign}
    adr = [
        (a[i, j], fields[dof], i, j)
        for dof, a in joint_addresses(m, sc.rows, sc.columns).items()
        for i, j in zip(*np.nonzero(a >= 0), strict=True)
    ]
    dist, force = [], []
    for k in range(len(traj.t)):
        for a, arr, i, j in adr:
            d.qpos[a] = arr[k, i, j]
        d.qvel[:] = 0
        mujoco.mj_forward(m, d)
        dist.append(min((c.dist for c in d.contact[: d.ncon]), default=np.inf))
        force.append(d.efc_force.max() if d.nefc else 0.0)
    return np.array(dist), np.array(force)


def test_contact_is_a_real_effect():
    """Compressed past the contact limit (the quasi-static scene pushed to 30 mm, where the
    homogeneous state buckles and squares rotate by up to ~1 rad), squares interpenetrate by
    several mm without contact; with contact they touch, carry normal forces, and sink in by
    less than 1 mm (the soft contact's 0.2 ms time constant)."""
    base = load_scene("quasistatic_mirror", {"drive.u_max_mm": 30.0, "drive.v_max_mm_s": 60.0})
    free = base.with_overrides({"physics.contact": False})
    assert compile_model(free).ngeom == 0
    t_free = engine.simulate(free)
    dist_free, _ = _contacts(t_free, free)
    assert dist_free.min() < -3e-3  # interpenetration, mm-deep
    touching = base.with_overrides({"physics.contact": True})
    model = compile_model(touching)
    assert model.ngeom == touching.rows * touching.columns
    assert not model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_CONTACT
    t_on = engine.simulate(touching)
    dist_on, force_on = _contacts(t_on, touching)
    assert np.isfinite(dist_on).any() and force_on.max() > 0  # contact forces where they touch
    assert dist_on.min() > -1e-3


def test_report_damping_effect_on_the_displacement_amplitude(pv):
    """The report's damping table: the paper's claim is about the displacement amplitude.
    Measured U^max drops 0.4%, 0.7%, 0.9% at squares 5, 10, 20 (`evs reproduce`, "Damping"):
    damping grows with distance and stays below the paper's 10%."""
    from evs.analysis.experiments import damping

    d = damping.compute()
    assert np.all(np.diff(d.U_drop) > 0) and d.U_drop[0] > 0
    assert np.all(d.U_drop < pv("experiments.damping_effect").value)
