"""The adaptive solvers deliver the accuracy they are asked for: the error against a tight
reference, elementwise, is within a constant times the requested ``atol + rtol |y_ref|`` (as
scipy's own solve_ivp tests check), for rtol 1e-6, 1e-8 and 1e-10.

The ratio ``max |y - y_ref| / (atol + rtol |y_ref|)`` bounds the global error in units of the
requested tolerance. DOP853 controls the local error per step, so the global error is not
strictly proportional to rtol: it is the local errors carried along the run, and their sum
depends on the step sequence. The ratios measured here stay within 2x across four decades of
rtol. Each test also asserts a ratio above 1: the error is of the size asked for, so a solver
that silently ran at another (tighter) tolerance fails too.

Measured with the ratios printed from these tests' own expressions (``.venv/bin/python -m pytest
tests/models/test_solver_tolerances.py`` with a print of ``ratio``); each bound C is ~20x the
measured ratio at that rtol.
"""

from __future__ import annotations

import numpy as np
import pytest

from evs.mjcf_gen.scene import Scene
from evs.models import chain, lattice_ode
from evs.models.drives import Scaled
from evs.models.runs import load_scene
from evs.models.scene_drive import drive_of

# The lattice ODE (SI state) on a 3 x 10 lattice, impact at 3 ms, 6 ms; positions u, v, theta
# (m, m, rad) at every record. atol = 1e-3 rtol: a quarter of the pulse's max u (4 mm), 1% of
# max theta (0.12 rad). Measured ratio 27.4, 19.1, 14.1 at rtol 1e-6, 1e-8, 1e-10: it falls
# slowly with rtol (the global error grows a little slower than rtol; not pinned down further),
# hence a C per rtol.
LATTICE_C = {1e-6: 500.0, 1e-8: 400.0, 1e-10: 300.0}
LATTICE_ATOL_SCALE = 1e-3
# The chain model (normalised state: U in units of a, theta in rad, and their T-derivatives),
# chain_40's impact over 20 ms (T = 60). atol = 1e-2 rtol: 2.5% of max U (0.41), 30% of max
# theta (0.035). Measured ratio, energy variant: 55.3, 61.0, 59.6; printed: 55.5, 60.8, 60.9, at
# rtol 1e-6, 1e-8, 1e-10 (flat: the global error is proportional to rtol here).
CHAIN_C = 1200.0
CHAIN_ATOL_SCALE = 1e-2
RTOLS = (1e-6, 1e-8, 1e-10)


def _ratio(y: np.ndarray, ref: np.ndarray, rtol: float, atol: float) -> float:
    return float((np.abs(y - ref) / (atol + rtol * np.abs(ref))).max())


@pytest.fixture(scope="module")
def lattice_ref():
    """3 x 10, impact at 3 ms, 6 ms; DOP853 with the numpy RHS at rtol 1e-12 (it agrees with
    rtol 1e-13 to 2.2e-14 absolute, below 0.3 of the smallest tolerance asked, 1e-13)."""
    raw = {
        "lattice": {"rows": 3, "columns": 10},
        "physics": {"dofs": ["x", "y", "rz"]},
        "drive": {"kind": "impact", "u_max_mm": 4.10, "v_max_mm_s": 1166.0, "t0_ms": 3.0},
        "run": {"duration_ms": 6.0, "fields": ["u"], "record_rate_hz": 3000.0},
    }
    scene = Scene.from_dict(raw, name="small")
    ref = lattice_ode.simulate(scene, rhs="numpy", rtol=1e-12, atol=1e-15)
    return scene, np.stack([ref.u, ref.v, ref.theta])


@pytest.mark.parametrize("rtol", RTOLS)
def test_lattice_error_is_scaled_by_the_requested_tolerance(lattice_ref, rtol):
    scene, ref = lattice_ref
    atol = LATTICE_ATOL_SCALE * rtol
    traj = lattice_ode.simulate(scene, rtol=rtol, atol=atol)
    assert traj.meta["rtol"] == rtol and traj.meta["atol"] == atol
    ratio = _ratio(np.stack([traj.u, traj.v, traj.theta]), ref, rtol, atol)
    assert 1.0 < ratio <= LATTICE_C[rtol]


@pytest.fixture(scope="module")
def chain_case():
    """chain_40's chain model in its own units, as models.runs runs it, and a reference per
    variant: DOP853 at rtol 1e-12, atol 1e-15."""
    scene = load_scene("chain_40")
    p = scene.params
    T = scene.run.record_times() / p.time_scale
    drive = Scaled(drive_of(scene), length=p.a, time=p.time_scale)
    refs = {}
    for variant in chain.VARIANTS:
        ch = chain.Chain(n=scene.columns, norm=p.normalized(), variant=variant)
        sol = ch.simulate(float(T[-1]), drive=drive, T_eval=T, rtol=1e-12, atol=1e-15)
        refs[variant] = (ch, np.stack([sol.U, sol.theta, sol.V, sol.omega]))
    return T, drive, refs


@pytest.mark.parametrize("variant", chain.VARIANTS)
@pytest.mark.parametrize("rtol", RTOLS)
def test_chain_error_is_scaled_by_the_requested_tolerance(chain_case, variant, rtol):
    T, drive, refs = chain_case
    ch, ref = refs[variant]
    atol = CHAIN_ATOL_SCALE * rtol
    sol = ch.simulate(float(T[-1]), drive=drive, T_eval=T, rtol=rtol, atol=atol)
    assert sol.meta["rtol"] == rtol and sol.meta["atol"] == atol
    ratio = _ratio(np.stack([sol.U, sol.theta, sol.V, sol.omega]), ref, rtol, atol)
    assert 1.0 < ratio <= CHAIN_C


@pytest.mark.parametrize(
    ("name", "model", "bound"),
    # measured err / rtol on u, rtol 1e-4 to 1e-8: lattice 0.12-0.28, chain 0.06-0.11
    [("sample_6x40", "lattice", 5.0), ("chain_40", "chain", 2.0)],
)
@pytest.mark.parametrize("rtol", (1e-5, 1e-7))
def test_rtol_alone_sets_the_error(name, model, bound, rtol):
    """With rtol alone, atol comes from rtol and the state's scale per unit (m, rad, m/s,
    rad/s; the chain's a, rad and their T-rates: ``LatticeODE.state_scales``): the error in u
    against a tight run is then of the size asked for, ``bound`` times rtol at most and above
    rtol / 100 (the fixed default atol, 1e-14 m, made it 0.008 rtol at rtol 1e-5: the rtol
    was not what set the accuracy); and ``meta["atol"]`` says what was used."""
    from evs.models.runs import simulate

    scene = load_scene(name, {"run.duration_ms": 10.0})
    ref = simulate(scene, model=model, rtol=1e-12, atol=1e-15)
    traj = simulate(scene, model=model, rtol=rtol)
    err = np.abs(traj.u - ref.u).max() / np.abs(ref.u).max()
    assert rtol / 100 < err <= bound * rtol
    atol = traj.meta["atol"]
    assert traj.meta["rtol"] == rtol and isinstance(atol, dict) and len(atol) == 4
    assert all(v > 0 for v in atol.values())
