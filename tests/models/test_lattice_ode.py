"""The numpy lattice: forces are minus the energy gradient, energy is conserved, and on the
chain scene it is the chain model."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from evs.analysis.experiments.crosscheck import tolerance
from evs.mjcf_gen.scene import Scene
from evs.models import lattice_ode, runs
from evs.models.lattice_ode import LatticeODE
from evs.models.runs import shipped_scenes

SCENES = {p.stem: p for p in shipped_scenes()}

# Bounds ~20x the values measured with a print of each test's own expression (`.venv/bin/python
# -m pytest tests/models/test_lattice_ode.py::<test>` with the values printed).
# Lattice ODE (DOP853, rtol 1e-11, atol 1e-15) against the chain model (DOP853, rtol 1e-11, atol
# 1e-13), chain_40 over 10 ms, relative to the chain's max (test_lattice_on_chain_scene_is_*).
# The equations are the same, so the difference is the two solvers' global errors at rtol 1e-11
# (DOP853, 8th order, on differently scaled states: SI and normalised); the bound leaves room for
# their step sequences to part differently, not for a wrong term (the printed variant's is 2e-2).
LATTICE_VS_CHAIN = tolerance("test_lattice_on_chain_scene_is_the_energy_chain")  # u; 2.0e-13
# theta is ~10x smaller than u / a and the chain's atol 1e-13 (normalised) is the looser on it
LATTICE_VS_CHAIN_THETA = 1e-9  # measured 3.7e-11
# Central differences of the potential against the forces, relative to max |F|: truncation
# h^2 V''' and rounding eps V / h (test_forces_are_minus_gradient)
GRADIENT_FD = 5e-9  # measured 1.5e-11 (x), 3.8e-12 (y), 2.0e-10 (rz, h = 1e-6 rad)
# Free lattice, DOP853 at rtol 1e-12 over ~70 periods of the highest mode: relative energy drift
# (test_free_lattice_conserves_energy; DOP853's local error per step is below rtol, and it does
# not accumulate into a trend here over the 5 ms)
FREE_ENERGY_DRIFT = 1e-11  # measured 4.2e-13 (x, y, rz), 5.2e-13 (x, rz)


def _free_scene(rows=3, cols=5, dofs=("x", "y", "rz")):
    raw = {
        "lattice": {"rows": rows, "columns": cols},
        "physics": {"dofs": list(dofs)},
        "drive": {"kind": "none"},
        "run": {"duration_ms": 5.0, "fields": ["u", "energy"], "record_rate_hz": 2000.0},
    }
    return Scene.from_dict(raw, name="free")


def test_forces_are_minus_gradient():
    ode = LatticeODE(_free_scene())
    rng = np.random.default_rng(8)
    n = ode.n
    X, Y, RZ = rng.normal(0, 1e-3, n), rng.normal(0, 1e-3, n), rng.normal(0, 0.1, n)
    Fx, Fy, Tz = ode.forces(X, Y, RZ)
    for arr, F, h in ((X, Fx, 1e-7), (Y, Fy, 1e-7), (RZ, Tz, 1e-6)):
        g = np.zeros(n)
        for k in range(n):
            arr[k] += h
            vp = ode.potential(X, Y, RZ)
            arr[k] -= 2 * h
            vm = ode.potential(X, Y, RZ)
            arr[k] += h
            g[k] = (vp - vm) / (2 * h)
        # central differences: truncation ~ h^2 V''' relative 1e-12..1e-10, rounding ~ eps V/h
        assert_allclose(F, -g, rtol=0, atol=GRADIENT_FD * np.abs(F).max())


@pytest.mark.parametrize("dofs", [("x", "y", "rz"), ("x", "rz")])
def test_free_lattice_conserves_energy(dofs):
    scene = _free_scene(dofs=dofs)
    ode = LatticeODE(scene)
    rng = np.random.default_rng(9)
    y0 = np.concatenate(
        [rng.normal(0, 2e-4, ode.nx + ode.ny), rng.normal(0, 0.02, ode.nrz), np.zeros(ode.nq)]
    )
    traj = ode.simulate(y0=y0, rtol=1e-12, atol=1e-16)
    E = traj.energy
    # DOP853 at rtol 1e-12 over ~70 periods of the highest mode: measured drift 4.2e-13, 5.2e-13
    assert_allclose(E, E[0], rtol=FREE_ENERGY_DRIFT)


def test_lattice_on_chain_scene_is_the_energy_chain():
    """Lattice ODE against the chain model: two rows mirrored with doubled vertical hinges and no
    y motion are (S8) without the non-conservative term. Both at rtol 1e-11: measured 2.0e-13
    of the pulse (u), 3.7e-11 (theta); bounds LATTICE_VS_CHAIN*."""
    scene = Scene.load(SCENES["chain_40"]).with_overrides({"run.duration_ms": 10.0})
    L = lattice_ode.simulate(scene, rtol=1e-11, atol=1e-15)
    C = runs.simulate(scene, model="chain", variant="energy", rtol=1e-11, atol=1e-13)
    assert_allclose(L.u, C.u, rtol=0, atol=LATTICE_VS_CHAIN * np.abs(C.u).max())
    assert_allclose(L.theta, C.theta, rtol=0, atol=LATTICE_VS_CHAIN_THETA * np.abs(C.theta).max())
    P = runs.simulate(scene, model="chain", variant="printed")
    assert np.abs(L.u - P.u).max() > 1e-2 * np.abs(C.u).max()  # and it is not the printed one


# LatticeODE.column_energy (the lattice's radiated energy in collisions). Summed over the columns it
# is LatticeODE.energy: the same terms, summed in another order, so they differ by rounding
# (measured 2.1e-16 of the largest energy on chain_40; 4.4e-16 on the 3 x 5 free lattice).
COLUMN_SUM = 5e-15
# On chain_40 (a row and its mirror image, doubled vertical hinges) each column's energy is the
# rows times the chain's Chain.energy_density of the same state (k a^2 units): the same energy
# written in normalised units (the chain's hinge terms from (S8)), so again rounding, measured
# 4.9e-14 of the largest column energy.
COLUMN_VS_CHAIN = 1e-12


def _chain40_states():
    scene = Scene.load(SCENES["chain_40"]).with_overrides({"run.duration_ms": 10.0})
    ode = LatticeODE(scene)
    t, states, _ = ode.integrate(method="RK4", timestep="T_rec/8")
    return ode, t, states


def test_column_energy_sums_to_the_energy():
    ode, t, states = _chain40_states()
    ce = ode.column_energy(t, states)
    assert ce.shape == (len(t), ode.cols)
    E = np.array([ode.energy(tk, yk) for tk, yk in zip(t, states, strict=True)])
    assert E.max() > 0
    assert_allclose(ce.sum(axis=1), E, rtol=0, atol=COLUMN_SUM * E.max())
    # a 2-D lattice with y, random state: every hinge kind and dof enters
    free = LatticeODE(_free_scene())
    y = np.random.default_rng(3).normal(0, 1e-3, (4, 2 * free.nq))
    tt = np.zeros(4)
    Ef = np.array([free.energy(0.0, yk) for yk in y])
    assert_allclose(free.column_energy(tt, y).sum(axis=1), Ef, rtol=0, atol=COLUMN_SUM * Ef.max())


def test_column_energy_on_the_chain_scene_is_the_chain_energy_density():
    from evs.models.chain import Chain

    ode, t, states = _chain40_states()
    p, cols = ode.p, ode.cols
    full = np.array([np.stack(ode._full(tk, yk)) for tk, yk in zip(t, states, strict=True)])
    sign = ode.sign.ravel()[:cols]
    X, RZ, VX, VRZ = (full[:, i, :cols] for i in (0, 2, 3, 5))  # row 0
    chain = Chain(cols, p.normalized(), "energy")
    e = chain.energy_density(
        X / p.a, sign * RZ, VX * p.time_scale / p.a, sign * VRZ * p.time_scale
    ) * (p.k * p.a**2 * ode.rows)
    ce = ode.column_energy(t, states)
    assert_allclose(ce, e, rtol=0, atol=COLUMN_VS_CHAIN * ce.max())
    # the pulse is in the middle columns at the end: a wrong share of a hinge would move it
    assert ce[-1].argmax() not in (0, cols - 1)


def test_column_energy_refuses_states_of_the_wrong_shape():
    ode = LatticeODE(_free_scene())
    with pytest.raises(ValueError, match="states has shape"):
        ode.column_energy(np.zeros(2), np.zeros((2, 3)))
