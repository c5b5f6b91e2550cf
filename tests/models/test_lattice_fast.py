"""The compiled lattice path (models/lattice_fast.py, through models/lattice_ode.py): the numba
right-hand side is the numpy one, the compiled RK4 is fourth order and converges to the
solve_ivp reference, and a free lattice keeps its energy."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from numpy.testing import assert_allclose

from evs.mjcf_gen.scene import Scene, record_substeps
from evs.models import lattice_fast, lattice_ode, sincos
from evs.models.engine import DivergenceError, UnstableTimestepError  # (evs.models.divergence)
from evs.models.lattice_ode import LatticeODE
from evs.models.runs import load_scene

SCENES = Path(__file__).resolve().parents[2] / "models" / "scenes"
PERIOD = 1 / 3000.0  # record period of the shipped scenes and of _small, s
IMPACT = {"kind": "impact", "u_max_mm": 4.10, "v_max_mm_s": 1166.0, "t0_ms": 3.0}

# Compiled against numpy, ~20x the values measured with a print of each test's own expression
# (`.venv/bin/python -m pytest tests/models/test_lattice_fast.py::<test>` with the values printed).
# The right-hand sides, each block to this times its own max (test_compiled_rhs_is_the_numpy_rhs):
# the same arithmetic in another order, with the kernel's own sin/cos (1 ulp), so rounding only.
NUMBA_VS_NUMPY_RHS = 2e-14  # measured 9.4e-16 at most over the scenes
# The same solve_ivp run with either RHS (test_solve_ivp_with_either_rhs): both took the same 1457
# evaluations, so the difference is those rounding differences carried through the integration.
# Were the step sequences to part (an accept/reject decision flipped by rounding), it would be
# ~rtol = 1e-10 instead and fail this bound: then the step sequences should be looked at.
NUMBA_VS_NUMPY_SOLVE = 2e-13  # measured 8.0e-15 of max|u|


def _small(
    rows: int = 3,
    cols: int = 10,
    *,
    dofs=("x", "y", "rz"),
    drive: dict | None = None,
    duration_ms: float = 6.0,
    fields=("u",),
    lattice: dict | None = None,
    **physics,
) -> Scene:
    """A small scene recorded at 3000 Hz (impact drive unless ``drive`` is given)."""
    raw = {
        "lattice": {"rows": rows, "columns": cols, **(lattice or {})},
        "physics": {"dofs": list(dofs), **physics},
        "drive": drive or IMPACT,
        "run": {"duration_ms": duration_ms, "fields": list(fields), "record_rate_hz": 3000.0},
    }
    return Scene.from_dict(raw, name="small")


def _err(a, b) -> float:
    """``max |u_a - u_b| / max |u_b|`` (analysis.metrics.relative)."""
    return float(np.abs(a.u - b.u).max() / np.abs(b.u).max())


DEFECTS = [
    {"row": 1, "column": 3, "mass_factor": 3.0},
    {"row": 2, "column": 8, "mass_factor": 0.25},
]
RHS_SCENES = {
    "free x y rz": _small(),
    "no y": _small(dofs=("x", "rz")),
    "chain": Scene.load(SCENES / "chain_40.toml"),
    "mirror": _small(2, 8, lateral="mirror"),
    "defects": _small(4, 9, lattice={"defects": DEFECTS}),
    "right fixed": _small(3, 7, right="fixed"),
    "soliton drive": _small(
        2,
        12,
        dofs=("x", "rz"),
        lateral="chain",
        drive={"kind": "soliton", "amplitude_rad": 0.1},
        duration_ms=20.0,  # the rotation peaks at 14.6 ms
    ),
    "sample": Scene.load(SCENES / "sample_6x40.toml"),
}


@pytest.mark.parametrize("name", list(RHS_SCENES))
def test_compiled_rhs_is_the_numpy_rhs(name):
    """Random states and times; each block (velocities, x, y, rz accelerations) to
    NUMBA_VS_NUMPY_RHS of its own size. Measured: <= 9.4e-16 (the kernel does the numpy
    arithmetic hinge by hinge, with its own sin/cos and reciprocal masses)."""
    ode = LatticeODE(RHS_SCENES[name])
    rng = np.random.default_rng(list(RHS_SCENES).index(name))
    nx, ny, nq = ode.nx, ode.ny, ode.nq
    blocks = {
        "x": slice(nq, nq + nx),
        "y": slice(nq + nx, nq + nx + ny),
        "rz": slice(nq + nx + ny, None),
    }
    for _ in range(5):
        t = rng.uniform(0, ode.scene.run.duration)
        q = np.concatenate([rng.normal(0, 5e-4, nx + ny), rng.normal(0, 0.1, ode.nrz)])
        y = np.concatenate([q, rng.normal(0, 0.3, nq)])
        ref, got = ode.rhs(t, y), ode.rhs_numba(t, y)
        assert got.shape == ref.shape
        assert np.array_equal(got[:nq], ref[:nq])
        for key, sl in blocks.items():
            if ref[sl].size:
                scale = np.abs(ref[sl]).max()
                assert np.abs(got[sl] - ref[sl]).max() <= NUMBA_VS_NUMPY_RHS * scale, key
    if name == "soliton drive":  # the driven column rotates: its forces reach column 1
        d = ode.drive.rotation(np.linspace(0, ode.scene.run.duration, 50))[0]
        assert np.abs(d).max() > 0.05


def test_compiled_sincos_is_numpys():
    """The kernel's own sin/cos against numpy's: measured 1.1e-16 at most (an ulp of 1)."""
    rng = np.random.default_rng(3)
    x = np.concatenate(
        [
            rng.normal(0, 0.1, 5000),
            rng.uniform(-10, 10, 5000),
            rng.uniform(-sincos.SINCOS_MAX, sincos.SINCOS_MAX, 5000),
            np.arange(-8, 9) * np.pi / 4,  # the quadrant edges
            [0.0, -0.0, 1e-300],
        ]
    )
    C, S = np.empty_like(x), np.empty_like(x)
    sincos.sincos_into(x, C, S)
    assert np.abs(C - np.cos(x)).max() <= 4.5e-16
    assert np.abs(S - np.sin(x)).max() <= 4.5e-16
    big = np.array([0.3, 2 * sincos.SINCOS_MAX, np.nan])  # libm's then
    C, S = np.empty(3), np.empty(3)
    sincos.sincos_into(big, C, S)
    assert_allclose(C[:2], np.cos(big[:2]), rtol=0, atol=1e-15)
    assert_allclose(S[:2], np.sin(big[:2]), rtol=0, atol=1e-15)
    assert np.isnan(C[2]) and np.isnan(S[2])


def test_solve_ivp_with_either_rhs():
    """The same problem through solve_ivp: measured 8.0e-15 at rtol 1e-10, both with 1457
    evaluations (bound NUMBA_VS_NUMPY_SOLVE)."""
    scene = _small(duration_ms=4.0)
    a = lattice_ode.simulate(scene, rhs="numpy")
    b = lattice_ode.simulate(scene, rhs="numba")
    assert _err(b, a) <= NUMBA_VS_NUMPY_SOLVE
    assert a.meta["rhs"] == "numpy" and b.meta["rhs"] == "numba"
    assert a.meta["compile_s"] == 0.0
    for key in ("model", "method", "nfev", "wall_s", "rtol", "atol"):
        assert key in b.meta
    assert b.meta["model"] == "lattice" and b.meta["method"] == "DOP853"


def test_rk4_meta_and_compile_once():
    """Meta keys and counts; the kernel compiles (or loads) once per process, for any scene."""
    scene = _small(duration_ms=2.0)
    ode = LatticeODE(scene)
    first = ode.simulate(method="RK4", timestep=PERIOD / 4)
    again = ode.simulate(method="RK4", timestep=PERIOD / 4)
    steps = 6 * 4  # 2 ms at 3000 Hz = 6 records, 4 steps each
    for tr in (first, again):
        m = tr.meta
        assert (m["model"], m["method"], m["rhs"]) == ("lattice", "RK4", "numba")
        assert m["steps"] == steps and m["nfev"] == 4 * steps
        assert m["timestep"] == pytest.approx(PERIOD / 4, rel=1e-15)
        assert m["wall_s"] > 0 and m["compile_s"] >= 0
        assert_allclose(tr.t, np.arange(7) * PERIOD, rtol=0, atol=1e-15)
    assert again.meta["compile_s"] == 0.0  # compiled once per process
    assert np.array_equal(first.u, again.u)
    # another lattice and drive reuse the compiled kernel: one signature, no recompilation
    other = LatticeODE(_small(2, 5, dofs=("x", "rz"), drive={"kind": "none"}, duration_ms=1.0))
    assert other.simulate(method="RK4", timestep=PERIOD / 2).meta["compile_s"] == 0.0
    assert len(lattice_fast._rk4_kernel.signatures) == 1


def test_rk4_timestep_must_divide_the_record_period():
    assert record_substeps(PERIOD / 8 * (1 + 1e-12), PERIOD) == 8
    with pytest.raises(
        ValueError,
        match=r"e\.g\. 4\.761904761904762e-05 s \(T_rec/7\) or "
        r"4\.1666666666666665e-05 s \(T_rec/8\)",
    ):
        record_substeps(45e-6, PERIOD)
    ode = LatticeODE(_small(duration_ms=1.0))
    with pytest.raises(ValueError, match="does not divide the record period"):
        ode.simulate(method="RK4", timestep=45e-6)
    with pytest.raises(ValueError, match="needs a timestep"):
        ode.simulate(method="RK4")
    with pytest.raises(ValueError, match="rhs = 'numba'"):
        ode.simulate(method="RK4", timestep=PERIOD / 4, rhs="numpy")
    with pytest.raises(ValueError, match="timestep is for method 'RK4'"):
        ode.simulate(timestep=PERIOD / 4)
    with pytest.raises(ValueError, match="unknown rhs"):
        ode.simulate(rhs="fortran")


@pytest.mark.parametrize(
    ("over", "n"),
    [({}, 1), ({"physics.k_s_over_k": 100.0}, 8)],  # the two: T_rec, and T_rec/8 at k_s
)
def test_rk4_timestep_above_the_stability_limit_is_refused(over, n):
    """The compiled RK4 checks its timestep against the lattice's own omega_max (k_s included:
    k_s = 100 k lifts it ~10x) and refuses one above 2 sqrt 2 / omega_max before stepping,
    naming the limit and a timestep that divides the record period; that one runs."""
    scene = Scene.load(SCENES / "sample_6x40.toml").with_overrides(over | {"run.duration_ms": 2.0})
    ode = LatticeODE(scene)
    limit = ode.stable_timestep("RK4")
    assert PERIOD / n > limit
    with pytest.raises(UnstableTimestepError) as exc:
        ode.simulate(method="RK4", timestep=PERIOD / n)
    msg = str(exc.value)
    assert f"is above the RK4 stability limit {limit:.4g} s (2.83/omega_max, omega_max = " in msg
    got = re.search(r"e\.g\. (\S+) s \(T_rec/(\d+)\)$", msg)
    suggested, k = float(got.group(1)), int(got.group(2))
    assert record_substeps(suggested, PERIOD) == k and suggested <= limit
    traj = ode.simulate(method="RK4", timestep=suggested)
    assert traj.meta["omega_max"] == ode.max_frequency()
    assert np.abs(traj.theta).max() < 0.1  # rad: the impact's pulse, not a blow-up


def test_rk4_without_a_free_dof_has_no_limit():
    """Two columns, the driven one and a clamped right end: nothing oscillates (omega_max = 0),
    so no timestep is refused (a guard: the check must not break what ran before)."""
    ode = LatticeODE(_small(3, 2, right="fixed", duration_ms=1.0))
    assert ode.nq == 0 and ode.max_frequency() == 0.0 and ode.stable_timestep() == np.inf
    assert ode.simulate(method="RK4", timestep=PERIOD).u.shape == (4, 3, 2)


def test_rk4_divergence_above_the_limit_names_the_timestep():
    """With the check off, the T_rec run (theta = 252 rad before) stops as the engine's does,
    and the cause it names is the timestep, not the contact limit."""
    ode = LatticeODE(Scene.load(SCENES / "sample_6x40.toml"))
    with pytest.raises(DivergenceError) as exc:
        ode.simulate(method="RK4", timestep=PERIOD, check_timestep=False)
    msg = str(exc.value)
    assert msg.startswith("simulation diverged at t = ") and "exceeds the bound" in msg
    assert msg.endswith(
        "with timestep 0.0003333 s; the timestep 0.0003333 s is above the RK4 stability limit "
        "0.000216 s: use e.g. 8.333333333333333e-05 s (T_rec/4)"
    )
    assert "contact" not in msg and "drive" not in msg


@pytest.fixture(scope="module")
def small_ref():
    """3 x 10, impact at 3 ms, 6 ms; DOP853 with the numpy RHS at rtol 1e-12 (agrees with
    rtol 1e-11 to 9e-14 of the pulse, far below the RK4 errors compared against it)."""
    scene = _small()
    return scene, lattice_ode.simulate(scene, rhs="numpy", rtol=1e-12, atol=1e-15)


def test_rk4_is_fourth_order(small_ref):
    scene, ref = small_ref
    ns = (8, 16, 32, 64)
    errs = [_err(lattice_ode.simulate(scene, method="RK4", timestep=PERIOD / n), ref) for n in ns]
    slopes = np.log2(np.array(errs[:-1]) / np.array(errs[1:]))
    # measured errors 8.6e-6, 5.3e-7, 3.3e-8, 2.0e-9: slopes 4.011, 4.022, 4.015, within 0.022 of
    # 4; 0.15 is about 7x that. A mid-step drive taken at the wrong time or a dropped stage
    # gives 2 or less.
    assert np.all(np.abs(slopes - 4.0) < 0.15), slopes
    assert errs[-1] > 1e3 * 1e-13  # still far above the reference's own error


@pytest.fixture(scope="module")
def sample_ref():
    """The full 6 x 40 sample, 20 ms: DOP853 with the numpy RHS at rtol 1e-11 (the converged
    reference of analysis/bench.py; 7193 evaluations, 0.5 s)."""
    scene = Scene.load(SCENES / "sample_6x40.toml")
    return scene, lattice_ode.simulate(scene, rhs="numpy", rtol=1e-11, atol=1e-15)


def test_rk4_at_the_target_timestep(sample_ref):
    """RK4 at dt = T_rec/8 = 41.7 us, the setting that reaches 1e-6 fastest
    (benchmarks/lattice_fast.py). Measured error 6.28e-7 of max|u|
    (`.venv/bin/python benchmarks/lattice_fast.py`); 1e-5 is 16x that."""
    scene, ref = sample_ref
    traj = lattice_ode.simulate(scene, method="RK4", timestep=PERIOD / 8)
    assert_allclose(traj.t, ref.t, rtol=0, atol=1e-15)
    assert _err(traj, ref) <= 1e-5
    assert traj.meta["steps"] == 480 and traj.meta["nfev"] == 1920


def test_rk4_conserves_energy_of_a_free_lattice():
    """No drive, a random initial state (every band excited), energy recorded. RK4's energy
    error falls as dt^5 here (measured 1.3e-4 at T_rec/16, 4.2e-6 at T_rec/32: 32x)."""
    scene = _small(3, 5, drive={"kind": "none"}, duration_ms=5.0, fields=("u", "energy"))
    ode = LatticeODE(scene)
    rng = np.random.default_rng(9)
    y0 = np.concatenate(
        [rng.normal(0, 2e-4, ode.nx + ode.ny), rng.normal(0, 0.02, ode.nrz), np.zeros(ode.nq)]
    )
    drift = []
    for n in (16, 32):
        E = ode.simulate(method="RK4", timestep=PERIOD / n, y0=y0).energy
        assert E is not None and E[0] > 0
        drift.append(np.abs(E - E[0]).max() / E[0])
    assert drift[1] <= 1e-4  # 24x the measured 4.2e-6
    assert drift[0] / drift[1] > 16  # at least fourth order


def test_omega_max_is_analysed_once_per_lattice(monkeypatch):
    """A sweep over drives analyses its lattice once (the analysis was 62% of a 6x40 RK4 run);
    another lattice (k_s) is analysed again, and gets its own omega_max."""
    from evs.mjcf_gen import stability

    calls = []
    real = stability.frequency_of
    monkeypatch.setattr(stability, "frequency_of", lambda *a: calls.append(1) or real(*a))
    monkeypatch.setattr(lattice_ode, "_OMEGA", {})
    base = load_scene("sample_6x40")
    w = LatticeODE(base).max_frequency()
    for u in (2.0, 3.0):
        other = base.with_overrides({"drive.u_max_mm": u, "run.duration_ms": 5.0})
        assert LatticeODE(other).max_frequency() == w
    assert len(calls) == 1
    stiff = LatticeODE(base.with_overrides({"physics.k_s_over_k": 4.0})).max_frequency()
    assert len(calls) == 2 and stiff > w
