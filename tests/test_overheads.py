"""Issue 20, section 4: the Python around the compiled loops. A warm lattice RK4 run assembles
its Trajectory with array operations over all records (``LatticeODE.trajectory``), which must
give the per-record reference (``LatticeODE._full`` and ``LatticeODE.energy``, record by record)
to rounding; the lattice's drive-free arrays are built once per lattice."""

from __future__ import annotations

import numpy as np
import pytest

from evs.models import lattice_ode
from evs.models.lattice_ode import LatticeODE
from evs.models.runs import load_scene

# The vectorised records against the per-record reference, relative to each field's max
# (test_trajectory_is_the_per_record_assembly): u, v, theta are the same copies (measured 0:
# identical bits, the drive's tanh on an array and on a scalar agree here), the energy the same
# sums in another order: measured at most 1.1e-15 (soliton_rotates; 1.5e-16 to 2.2e-16 the
# others); 30x.
ASSEMBLY_RTOL = 3e-14

FIELDS = {"run.fields": ["u", "v", "theta", "energy"], "run.duration_ms": 4.0}
CASES = {
    "sample": ("sample_6x40", {}),
    "both_ends": ("collision_6x40", {}),  # [drive_right]: the last column driven too
    "periodic": ("sample_6x40", {"physics.lateral": "periodic"}),
    "mirror": (  # two mirrored rows, y free, the right end clamped; the sample's impact
        "quasistatic_mirror",
        {"run.record_rate_hz": 3000.0, "drive.u_max_mm": 4.1, "drive.v_max_mm_s": 1166.0},
    ),
    "soliton_rotates": ("soliton_chain", {}),  # a drive that rotates column 0
    "anisotropic": ("sample_6x40", {"physics.k_s_over_k": 4.0}),
}


def _reference(ode: LatticeODE, t: np.ndarray, states: np.ndarray):
    """The per-record assembly the vectorised one replaced: _full and energy at each record."""
    shape = (len(t), ode.rows, ode.cols)
    U, V, TH, E = np.zeros(shape), np.zeros(shape), np.zeros(shape), np.zeros(len(t))
    for k, tk in enumerate(t):
        X, Y, RZ, *_ = ode._full(tk, states[k])
        U[k], V[k] = X.reshape(ode.rows, ode.cols), Y.reshape(ode.rows, ode.cols)
        TH[k] = ode.sign * RZ.reshape(ode.rows, ode.cols)
        E[k] = ode.energy(tk, states[k])
    return U, V, TH, E


@pytest.mark.parametrize("case", sorted(CASES))
def test_trajectory_is_the_per_record_assembly(case):
    name, over = CASES[case]
    scene = load_scene(name, {**FIELDS, **over})
    ode = LatticeODE(scene)
    t, states, meta = ode.integrate(method="RK4", timestep="T_rec/8")
    traj = ode.trajectory(t, states, meta)
    new_fields = (traj.u, traj.v, traj.theta, traj.energy)
    for new, ref in zip(new_fields, _reference(ode, t, states), strict=True):
        scale = max(float(np.abs(ref).max()), 1e-300)
        assert np.abs(new - ref).max() <= ASSEMBLY_RTOL * scale
    assert np.abs(traj.energy).max() > 0 and np.abs(traj.u).max() > 0  # not an empty case


def test_energies_in_chunks_are_the_energies(monkeypatch):
    """A chunk smaller than the records (a large lattice's) changes nothing but the order."""
    scene = load_scene("sample_6x40", FIELDS)
    ode = LatticeODE(scene)
    t, states, _ = ode.integrate(method="RK4", timestep="T_rec/8")
    pos, vel = ode.full_records(t, states)
    whole = ode.energies(pos, vel)
    monkeypatch.setattr(lattice_ode, "ENERGY_CHUNK", 7 * ode.n)  # 7 records at a time
    assert np.array_equal(ode.energies(pos, vel), whole)


def test_full_records_refuses_states_of_the_wrong_shape():
    ode = LatticeODE(load_scene("sample_6x40"))
    with pytest.raises(ValueError, match=r"states has shape \(3, 5\): expected \(3, "):
        ode.full_records(np.zeros(3), np.zeros((3, 5)))


def test_the_lattice_is_built_once_and_the_drives_are_each_scenes_own():
    """A second scene of the same lattice (another drive) shares its arrays but not its drive;
    another lattice builds its own."""
    a = LatticeODE(load_scene("sample_6x40"))
    b = LatticeODE(load_scene("sample_6x40", {"drive.u_max_mm": 2.0}))
    c = LatticeODE(load_scene("sample_6x40", {"physics.lateral": "periodic"}))
    assert b.a_idx is a.a_idx and b._lat is a._lat
    assert b.drive != a.drive and b.drive.u_max == pytest.approx(2e-3)
    assert c.a_idx is not a.a_idx and len(c.a_idx) != len(a.a_idx)
    right = LatticeODE(load_scene("collision_6x40"))  # [drive_right]: the last column held
    assert right.nx == a.nx - a.rows and right.drive_right is not None
