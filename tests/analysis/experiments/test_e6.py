"""E6, the explanation: the periodic lateral boundary (lattice ODE and engine), the hinge law
with a transverse stiffness k_s (lattice ODE), every claim of results.md "E6" that the studies
of analysis/experiments/e6.py make, and its two figures.

Bounds on agreements between implementations are 10-30x the values measured with each test's
own expression (printed once:
``.venv/bin/python -m pytest tests/analysis/experiments/test_e6.py::<test>``);
the claims' thresholds are results.md's words, with the measured values in the comments
(``evs experiment e6`` prints them all)."""

from __future__ import annotations

import itertools
import re

import mujoco
import numpy as np
import pytest
from numpy.testing import assert_allclose

from evs.analysis.experiments import EXPERIMENTS, e6
from evs.analysis.metrics import relative
from evs.mjcf_gen.build import (
    FieldMap,
    build_spec,
    compile_model,
    joint_addresses,
    set_fields,
    structure_key,
)
from evs.mjcf_gen.lattice import Lattice
from evs.mjcf_gen.scene import Scene, SceneError
from evs.mjcf_gen.stability import (
    free_dof_indices,
    max_frequency,
    stiffness_matrix,
    stiffness_matrix_sparse,
)
from evs.models import lattice_fast
from evs.models.lattice_ode import LatticeODE
from evs.models.runs import load_scene, simulate
from tests.docs_blocks import block

PERIOD = 1.0 / 3000.0

# engine (passive + actuator forces) against the lattice ODE's forces at random states,
# relative to max |F| (test_periodic_engine_forces_equal_lattice): measured 1.7e-14 (x),
# 2.4e-15 (y), 1.4e-14 (rz); the wrap tendon's tension, ~k rows a = 1154 N, is cancelled by
# the constant wrap forces, and its rounding is what is left
ENGINE_FORCES = 3e-13
# engine forces at rest, N (test_periodic_engine_is_at_rest): measured 1.1e-12
REST_FORCE = 2e-11
# engine RK4 (dt = T_rec/32) against the lattice ODE (DOP853, rtol 1e-11), periodic 6x40 over
# 10 ms, relative to max |u_ref| (test_periodic_engine_matches_lattice_ode): measured 9.4e-10
# (u), 2.8e-9 (v, relative to max |u|), 1.3e-7 (theta)
ENGINE_VS_LATTICE = 2e-8
ENGINE_VS_LATTICE_V = 6e-8
ENGINE_VS_LATTICE_THETA = 3e-6
# central differences of the potential against the forces, relative to max |F|
# (test_anisotropic_and_periodic_forces_are_minus_gradient): measured 3.9e-10 to 4.8e-10
GRADIENT_FD = 1e-8
# compiled against numpy right-hand side, relative to max |f| (test_*_numba_equals_numpy):
# measured 5.0e-15 (k_s = 7 k), 2.6e-16 (periodic, k_s = 0), 4.3e-15 (periodic, y held)
NUMBA_VS_NUMPY = 1e-13
# a periodic lattice driven uniformly keeps its two-row period: u of N = 2 against N = 6,
# relative (test_periodic_lattice_keeps_its_two_row_period): measured 4.4e-15
TWO_ROW_PERIOD = 1e-13
# RK4 at n and 2n steps per record period, k_s = 100 k (n = 80), relative difference of u
# (test_transverse_timestep_is_converged): measured 1.6e-8
RK4_CONVERGED = 5e-7
# free periodic lattice with k_s, DOP853 rtol 1e-12, relative energy drift over 5 ms
# (test_free_periodic_anisotropic_lattice_conserves_energy): measured 3.6e-13
ENERGY_DRIFT = 1e-11


def _small(over: dict | None = None, rows: int = 4, cols: int = 6) -> Scene:
    return load_scene("sample_6x40", {"lattice.rows": rows, "lattice.columns": cols} | (over or {}))


# ---- the periodic lateral boundary -----------------------------------------------------------
def test_periodic_needs_an_even_number_of_rows():
    with pytest.raises(SceneError, match="lateral = 'periodic': allowed an even number of rows"):
        load_scene("sample_6x40", {"physics.lateral": "periodic", "lattice.rows": 5})
    with pytest.raises(ValueError, match="even number of rows"):
        Lattice(3, 4, 0.4363, 5.517e-3, periodic=True)


@pytest.mark.parametrize("rows", [2, 4, 6])
def test_periodic_wrap_hinges_close_at_rest(rows):
    """The wrap hinges (top row to the bottom row's image one period up) close at rest, as
    every other hinge: measured max |g| = 5.6e-17 m."""
    lat = load_scene("sample_6x40", {"physics.lateral": "periodic", "lattice.rows": rows}).lattice
    h = lat.hinges()
    assert int(np.any(h.shifts(), axis=1).sum()) == lat.cols
    assert np.abs(lat.hinge_gaps()).max() < 1e-15


def test_periodic_engine_is_at_rest():
    """The wrap tendons carry ~k rows a of tension at rest; the constant wrap forces balance
    it, so the engine's generalised force at rest is rounding only."""
    model = compile_model(_small({"physics.lateral": "periodic"}, rows=6, cols=40))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    assert np.abs(data.qfrc_passive).max() > 1000.0  # the tension is there
    assert np.abs(data.qfrc_passive + data.qfrc_actuator).max() < REST_FORCE


@pytest.mark.parametrize("dofs", [["x", "y", "rz"], ["x", "rz"]])
def test_periodic_engine_forces_equal_lattice(dofs):
    """At random states the engine's wrap mapping (tendon + constant site forces) gives the
    forces of the lattice ODE's image spring, which the gradient test holds to its energy."""
    scene = _small({"physics.lateral": "periodic", "physics.dofs": dofs}, rows=6, cols=40)
    model = compile_model(scene)
    data = mujoco.MjData(model)
    ode = LatticeODE(scene)
    rng = np.random.default_rng(7)
    rows, cols = scene.rows, scene.columns
    adr = joint_addresses(model, rows, cols)
    for _ in range(3):
        X = rng.normal(0, 1e-3, (rows, cols))
        Y = rng.normal(0, 1e-3, (rows, cols)) if ode.has_y else np.zeros((rows, cols))
        RZ = rng.normal(0, 0.1, (rows, cols))
        Y[:, 0] = 0
        RZ[:, 0] = 0
        for dof, arr in (("x", X), ("y", Y), ("rz", RZ)):
            has = adr[dof] >= 0
            data.qpos[adr[dof][has]] = arr[has]
        mujoco.mj_forward(model, data)
        for dof, F in zip(
            ("x", "y", "rz"), ode.forces(X.ravel(), Y.ravel(), RZ.ravel()), strict=True
        ):
            has = adr[dof] >= 0
            if has.any():
                ours = F.reshape(rows, cols)[has]
                theirs = (data.qfrc_passive + data.qfrc_actuator)[adr[dof][has]]
                assert_allclose(theirs, ours, rtol=0, atol=ENGINE_FORCES * np.abs(ours).max())


def test_periodic_engine_matches_lattice_ode():
    scene = load_scene("sample_6x40", {"physics.lateral": "periodic", "run.duration_ms": 10.0})
    eng = simulate(scene, model="engine", timestep=PERIOD / 32)
    ref = simulate(scene, model="lattice", method="DOP853", rtol=1e-11, atol=1e-14)
    scale = np.abs(ref.u).max()
    assert relative(eng.u, ref.u) <= ENGINE_VS_LATTICE
    assert np.abs(eng.v - ref.v).max() <= ENGINE_VS_LATTICE_V * scale
    assert relative(eng.theta, ref.theta) <= ENGINE_VS_LATTICE_THETA


def test_periodic_stability_covers_the_wrap():
    """The stiffness colouring sees the wrap tendons (they couple the top and bottom rows'
    trees) and the constant wrap forces' part of the stiffness: the coloured K equals the
    dense one; omega_max is the free sample's within a few per cent (measured 13209 against
    13094 rad/s: the same squares, held by four hinges each)."""
    model = compile_model(_small({"physics.lateral": "periodic"}, rows=4, cols=8))
    dense = stiffness_matrix(model)
    assert_allclose(stiffness_matrix_sparse(model).toarray(), dense, rtol=0, atol=1e-12)
    w_free = max_frequency(compile_model(load_scene("sample_6x40")))
    six = compile_model(load_scene("sample_6x40", {"physics.lateral": "periodic"}))
    w = max_frequency(six, free_dof_indices(six))
    assert abs(w / w_free - 1) < 0.03


def test_periodic_set_fields_writes_the_wrap_forces():
    """A periodic scene with another k reuses the compiled structure: set_fields writes the
    tendons' stiffness and the constant wrap forces exactly as a fresh compile has them."""
    a = _small({"physics.lateral": "periodic"})
    b = a.with_overrides({"lattice.k_N_m": 12000.0})
    assert structure_key(a) == structure_key(b)
    own = build_spec(b, timestep=1e-5)[0].compile()
    other = build_spec(a, timestep=1e-5)[0].compile()
    set_fields(other, b, FieldMap.of(other, b))
    assert own.nu == 2 * b.columns
    for name in ("tendon_stiffness", "actuator_biasprm", "actuator_gear"):
        np.testing.assert_array_equal(getattr(other, name), getattr(own, name), err_msg=name)


def test_periodic_engine_refuses_energy():
    scene = _small({"physics.lateral": "periodic", "run.fields": ["u", "energy"]})
    with pytest.raises(ValueError, match="constant wrap forces"):
        simulate(scene, model="engine")


def test_periodic_lattice_keeps_its_two_row_period():
    """Driven uniformly, the periodic lattice moves with the period of its structure, two rows
    (rows 2 apart alike), whatever its number of rows: an independent check of the wrap, whose
    squares are hinged across it and not by symmetry."""
    two, six = (
        e6.lattice_run(
            e6.scene(
                "sample_6x40", (4.10, 1166.0), **{"physics.lateral": "periodic", "lattice.rows": n}
            )
        )
        for n in (2, 6)
    )
    for i in range(6):
        assert relative(six.u[:, i], two.u[:, i % 2]) <= TWO_ROW_PERIOD
        assert relative(six.theta[:, i], two.theta[:, i % 2]) <= TWO_ROW_PERIOD


def test_chain_model_refuses_periodic():
    with pytest.raises(ValueError, match="lateral = 'periodic'"):
        simulate(load_scene("sample_6x40", {"physics.lateral": "periodic"}), model="chain")


# ---- the transverse hinge stiffness ----------------------------------------------------------
def test_transverse_stiffness_key():
    assert load_scene("sample_6x40").physics.k_s_over_k is None  # isotropic by default
    assert load_scene("sample_6x40", {"physics.k_s_over_k": 3}).physics.k_s_over_k == 3.0
    with pytest.raises(SceneError, match=re.escape("physics.k_s_over_k = -1.0 is out of range")):
        load_scene("sample_6x40", {"physics.k_s_over_k": -1.0})


@pytest.mark.parametrize(
    "over",
    [
        {"physics.k_s_over_k": 7.0},
        {"physics.k_s_over_k": 0.0, "physics.lateral": "periodic"},
        {"physics.k_s_over_k": 3.0, "physics.lateral": "periodic", "physics.dofs": ["x", "rz"]},
    ],
)
def test_anisotropic_and_periodic_forces_are_minus_gradient(over):
    """The anisotropic law's forces (and the periodic wrap's) are minus the gradient of
    V = sum_h w [k (n.g)^2 + k_s (t.g)^2] / 2 + the torsion springs, by central differences."""
    ode = LatticeODE(_small(over))
    rng = np.random.default_rng(3)
    q = [rng.normal(0, 1e-3, ode.n), rng.normal(0, 1e-3, ode.n), rng.normal(0, 0.1, ode.n)]
    forces = ode.forces(*q)
    for k, F in enumerate(forces):
        h = 1e-7 if k < 2 else 1e-6
        grad = np.zeros(ode.n)
        for s in range(ode.n):
            plus, minus = [x.copy() for x in q], [x.copy() for x in q]
            plus[k][s] += h
            minus[k][s] -= h
            grad[s] = -(ode.potential(*plus) - ode.potential(*minus)) / (2 * h)
        assert np.abs(grad - F).max() <= GRADIENT_FD * np.abs(F).max()


@pytest.mark.parametrize(
    "over",
    [
        {"physics.k_s_over_k": 7.0},
        {"physics.k_s_over_k": 0.0, "physics.lateral": "periodic"},
        {"physics.k_s_over_k": 3.0, "physics.lateral": "periodic", "physics.dofs": ["x", "rz"]},
    ],
)
def test_anisotropic_and_periodic_numba_equals_numpy(over):
    ode = LatticeODE(_small(over))
    y = np.random.default_rng(4).normal(0, 1e-4, 2 * ode.nq)
    ref = ode.rhs(0.0, y)
    assert np.abs(ode.rhs_numba(0.0, y) - ref).max() <= NUMBA_VS_NUMPY * np.abs(ref).max()


def test_anisotropic_law_in_numpy_and_numba_is_one_law():
    ode = LatticeODE(_small({"physics.k_s_over_k": 5.0}))
    gx, gy = np.random.default_rng(1).normal(size=(2, len(ode.kw))) * 1e-4
    fx, fy = ode._anisotropic_hinge(gx, gy)
    law = lattice_fast._anisotropic_hinge_force.py_func
    got = np.array(
        [
            law(k, ks, n[0], n[1], x, y)
            for k, ks, n, x, y in zip(ode.kw, ode.ksw, ode.axis, gx, gy, strict=True)
        ]
    )
    assert np.array_equal(got, np.stack([fx, fy], axis=1))


def test_k_s_equal_to_k_is_todays_law_exactly():
    """k_s = k runs the anisotropic law and gives today's isotropic model bit for bit, with y
    free and with the periodic boundary."""
    for over in ({}, {"physics.lateral": "periodic"}):
        iso = e6.lattice_run(e6.scene("sample_6x40", (4.10, 1166.0), **over))
        over_ks = over | {"physics.k_s_over_k": 1.0}
        ani = e6.lattice_run(e6.scene("sample_6x40", (4.10, 1166.0), **over_ks))
        assert np.array_equal(iso.u, ani.u) and np.array_equal(iso.v, ani.v)
        assert np.array_equal(iso.theta, ani.theta)
    ode = LatticeODE(_small({"physics.k_s_over_k": 1.0}))
    gx, gy = np.random.default_rng(2).normal(size=(2, len(ode.kw))) * 1e-4
    for a, b in zip(ode._anisotropic_hinge(gx, gy), ode._vertex_hinge(gx, gy), strict=True):
        assert np.array_equal(a, b)


def test_free_periodic_anisotropic_lattice_conserves_energy():
    raw = {
        "lattice": {"rows": 4, "columns": 5},
        "physics": {"lateral": "periodic", "k_s_over_k": 4.0},
        "drive": {"kind": "none"},
        "run": {"duration_ms": 5.0, "fields": ["u", "energy"], "record_rate_hz": 2000.0},
    }
    ode = LatticeODE(Scene.from_dict(raw, name="free"))
    y0 = np.concatenate([np.random.default_rng(5).normal(0, 1e-4, ode.nq), np.zeros(ode.nq)])
    traj = ode.simulate(method="DOP853", rtol=1e-12, atol=1e-16, y0=y0)
    E = traj.energy
    assert (E.max() - E.min()) / E[0] <= ENERGY_DRIFT


def test_engine_and_chain_refuse_the_transverse_stiffness():
    scene = load_scene("sample_6x40", {"physics.k_s_over_k": 2.0})
    with pytest.raises(ValueError, match="no element for the transverse hinge stiffness"):
        simulate(scene, model="engine")
    with pytest.raises(ValueError, match="no element for the transverse hinge stiffness"):
        build_spec(scene)
    with pytest.raises(ValueError, match="isotropic"):
        simulate(load_scene("chain_40", {"physics.k_s_over_k": 2.0}), model="chain")


def test_transverse_timestep_is_converged():
    """k_s = 100 k at e6.substeps (80 a record period) against twice as many steps."""
    sc = e6.scene("sample_6x40", (4.10, 1166.0), **{"physics.k_s_over_k": 100.0})
    n = e6.substeps(100.0)
    assert n == 80
    a = e6.lattice_run(sc)
    b = simulate(sc, model="lattice", method="RK4", timestep=PERIOD / (2 * n))
    assert relative(a.u, b.u) <= RK4_CONVERGED


# ---- the studies and results.md's claims -----------------------------------------------------
@pytest.fixture(scope="module")
def res() -> e6.Cause:
    return e6.study()


@pytest.fixture(scope="module")
def motion() -> e6.Motion:
    return e6.motion()


STRONG, WEAK = e6.IMPACTS


def test_readme_lateral_table_is_current(res):
    assert block("lateral") == res.markdown()


def test_study_reproduces_the_e6_table(res, motion):
    """The lattice RK4 at T_rec/8 gives E6's engine numbers (row 3, before 10 ms): y free
    0.261, y held 0.036 against the chain."""
    table = {name: early for name, early, _ in motion.table}
    free = res.bound("free edges, y free", STRONG).diff
    held = res.bound("free edges, y held", STRONG).diff
    assert abs(free - table["(x, y, rz) vs chain (energy)"]) < 1e-4
    assert abs(held - table["(x, rz) vs chain (energy)"]) < 1e-4


def test_a_the_middle_row_approaches_the_chain_and_row_3_does_not(res):
    """(a) The middle row's difference falls with N to the periodic lattice's (4.10 mm: 0.357
    at N = 2, 0.008 at N = 32; periodic 0.009), while row 3, two rows from the free edge,
    levels off (0.184, 0.180, 0.181, 0.181 for N = 12 ... 32; weak impact 0.041)."""
    for imp, floor in ((STRONG, 0.18), (WEAK, 0.041)):
        mids = [res.row(imp, n).middle for n in e6.ROWS]
        assert all(a > b for a, b in itertools.pairwise(mids))
        assert res.row(imp, 32).middle < 0.01
        assert abs(res.row(imp, 32).middle - res.bound("periodic", imp).diff) < 0.002
        row3 = [res.row(imp, n).row3 for n in e6.ROWS if n >= 12]
        assert max(row3) - min(row3) < 0.005
        assert abs(row3[-1] - floor) < 0.002


def test_a_the_edge_zone(res):
    """(a) Across the 32-row sample the difference falls from the edge row inwards (4.10 mm:
    0.338, 0.249, 0.181, ..., below 0.02 from row 9 on and 0.010 at row 11): an edge zone
    about 8 rows deep."""
    prof = res.profile[(STRONG, 1.0)]
    assert all(a > b for a, b in itertools.pairwise(prof[:11]))
    assert prof[0] > 0.3 and prof[8] < 0.02 and prof[10] <= 0.0105
    # "by 20% to 40% a row" down to row 9: ratios measured 0.64 to 0.74
    assert all(0.6 <= b / a <= 0.8 for a, b in itertools.pairwise(prof[:9]))
    assert prof[7] >= 0.02  # row 8 is still in the edge zone (0.028)


def test_b_periodic_y_free_is_the_chain_and_the_mirror_strip_is_the_free_sample(res):
    """(b) With y free and the period fixed, row 3 is within 0.9% of the chain (weak impact
    0.4%), closer than the free sample with y held (3.6%); the laterally stress-free mirror
    strip differs as much as the free 6-row sample (0.258 against 0.261). The periodic
    lattice's squares still move in y, by 0.029 mm against 1.29 mm with free edges."""
    for imp in (STRONG, WEAK):
        per = res.bound("periodic", imp)
        assert per.diff < 0.01
        assert per.diff < res.bound("free edges, y held", imp).diff
        assert 0 < per.v_max_mm < 0.05 * res.bound("free edges, y free", imp).v_max_mm
    free, mirror = (res.bound(k, STRONG).diff for k in ("free edges, y free", "mirror"))
    assert abs(mirror - free) < 0.01


def test_c_no_transverse_stiffness_brings_the_strong_impact_within_5_percent(res):
    """(c) k_s/k from 0 to 100: row 3 of the free 6-row sample stays 0.230 (k_s = 100 k) to
    0.311 (k_s = 0) from the chain; the weak impact comes within 5% only for k_s >= 10 k
    (0.049, 0.048, 0.047), where the chain with that k_s is itself 4.4% to 8.6% from (S8); the
    largest |v| hardly changes above k_s = k (1.288 mm, 1.277 mm at 100 k)."""
    strong = res.transverse_at(STRONG)
    assert min(p.free for p in strong) > 0.2 > e6.TARGET
    assert res.closest_transverse(STRONG).ratio == max(e6.RATIOS)
    weak_in = [p.ratio for p in res.transverse_at(WEAK) if p.free < e6.TARGET]
    assert weak_in == [r for r in e6.RATIOS if r >= 10.0]
    for p in res.transverse_at(WEAK):
        if p.ratio >= 10.0:
            assert p.chain_ks > 0.04
    v = {p.ratio: p.v_max_mm for p in strong}
    assert abs(v[100.0] / v[1.0] - 1) < 0.02
    # k_s = k is (S8): the lattice RK4 at T_rec/8 against the chain's DOP853, measured 3.3e-7
    assert next(p for p in strong if p.ratio == 1.0).chain_ks < 1e-5


def test_d_at_one_percent_the_differences_stay(res):
    """(d) At 1% of the amplitude each difference keeps 80% to 100% of its size (free 6 rows,
    4.10 mm: 0.215 against 0.261; row 3 of 32 rows 0.154 against 0.181; periodic 0.009 and
    0.009): the effect is linear in the amplitude, not a nonlinear one."""
    lo = min(e6.SCALES)
    pairs = [
        (res.bound("free edges, y free", i, lo).diff, res.bound("free edges, y free", i).diff)
        for i in (STRONG, WEAK)
    ]
    pairs += [(res.row(i, 32, lo).row3, res.row(i, 32).row3) for i in (STRONG, WEAK)]
    pairs += [(res.bound("mirror", i, lo).diff, res.bound("mirror", i).diff) for i in (STRONG,)]
    for small, full in pairs:
        assert 0.8 <= small / full <= 1.0
    for i in (STRONG, WEAK):
        assert res.bound("periodic", i, lo).diff < 0.01
        assert min(p.free for p in res.transverse_at(i, lo)) > 0.04


def test_lateral_figure(res, tmp_path):
    from evs.analysis import figures
    from evs.analysis.figures import e6 as drawing

    result = e6.Result(motion=_motion(), cause=res)
    fig = drawing.plot(result, "e6_lateral_edges")
    assert len(fig.axes) == 3
    assert [ax.get_title()[:3] for ax in fig.axes] == ["(a)", "(b)", "(c)"]
    path = figures.style.save(fig, tmp_path, "e6_lateral_edges")
    assert path.stat().st_size > 10_000
    assert [p.name for p in figures.draw("e6", result, tmp_path)] == [
        "e6_lateral_motion.png",
        "e6_lateral_edges.png",
    ]
    assert EXPERIMENTS["e6"].figures == ("e6_lateral_motion", "e6_lateral_edges")


# ---- E6's comparison: its table and its figure ------------------------------------------------
def _motion(rows: int = 6, cols: int = 24, nt: int = 61) -> e6.Motion:
    """A small synthetic E6 comparison: a tanh front along the row, every run alike."""
    t = np.linspace(0, 20e-3, nt)
    j = np.arange(cols)
    u = 4e-3 * 0.5 * (1 + np.tanh((t[:, None] * 2e3 - j[None, :]) / 2.0))
    v = 0.1 * np.repeat(u[:, None, :], rows, axis=1)
    return e6.Motion(
        impact=e6.IMPACT, t=dict.fromkeys(e6.RUNS, t), u=dict.fromkeys(e6.RUNS, u), v=v, table=[]
    )


def test_e6_figure(res, tmp_path):
    from evs.analysis import figures
    from evs.analysis.figures import e6 as drawing

    fig = drawing.plot(e6.Result(motion=_motion(), cause=res), "e6_lateral_motion")
    assert [(ax.get_xlabel(), ax.get_ylabel()) for ax in fig.axes if ax.get_visible()] == [
        ("square j (row 3)", "u_j (mm)"),
        ("t (ms)", "u_j (mm)"),
        ("square j", "v_j (mm)"),
    ]
    path = figures.style.save(fig, tmp_path, "e6")
    assert path.stat().st_size > 10_000


def test_e6_result_holds_arrays_and_its_tables(res, motion):
    """The Result holds row 3's u(t) of the three runs, not their trajectories; its markdown
    is docs/results.md's two blocks, E6's table first."""
    m = motion
    assert set(m.u) == set(m.t) == set(e6.RUNS)
    assert all(isinstance(x, np.ndarray) for x in (*m.u.values(), *m.t.values(), m.v))
    assert m.u["full"].shape == m.u["chain"].shape == (len(m.t["full"]), 40)
    assert m.v.shape == (len(m.t["full"]), 6, 40)
    result = e6.Result(m, res)
    assert result.markdown() == block("e6") + "\n" + block("lateral")
    assert result.section().startswith(block("e6"))
