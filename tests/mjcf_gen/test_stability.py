"""The sparse stability analysis (coloured finite differences, diagonal mass, Lanczos) against
the dense reference (one difference per dof, ``mj_fullM``, dense ``eigh``)."""

from __future__ import annotations

import math
from pathlib import Path

import mujoco
import numpy as np
import pytest
import scipy.sparse as sp

from evs.mjcf_gen import stability
from evs.mjcf_gen.build import build_spec
from evs.mjcf_gen.scene import Scene

SCENES = Path(__file__).resolve().parents[2] / "models" / "scenes"
# Shipped scenes small enough for the dense reference (all of them today: 2x20 to 6x40).
SMALL = [p for p in sorted(SCENES.glob("*.toml")) if (s := Scene.load(p)).rows * s.columns <= 400]
# max |K_sparse - K_dense| / max |K_dense|: measured 0 on every case below (the two differences
# are computed from the same inputs, see the module docstring, so they agree bit for bit); the
# bound leaves room for a MuJoCo that sums the passive force in another order.
K_TOL = 1e-14
# |omega_sparse / omega_dense - 1|: measured <= 2.2e-16 on every case below (Lanczos to a
# relative residual of 1e-9, or dense eigh under 200 dofs, vs dense generalized eigh): ~20 x that.
OMEGA_TOL = 5e-15


def _lattice(rows: int, cols: int) -> Scene:
    raw = {
        "lattice": {"rows": rows, "columns": cols},
        "physics": {"dofs": ["x", "y", "rz"]},
        "drive": {"kind": "none"},
        "run": {"duration_ms": 1.0},
    }
    return Scene.from_dict(raw, name=f"lattice_{rows}x{cols}")


def _defects() -> Scene:
    """The 6x40 sample (x, rz) with a 100x heavier and a 100x lighter square."""
    defects = [
        {"row": 2, "column": 10, "mass_factor": 100.0},
        {"row": 3, "column": 20, "mass_factor": 0.01},
    ]
    return Scene.load(SCENES / "sample_6x40_noy.toml").with_overrides({"lattice.defects": defects})


CASES = {p.stem: (lambda p=p: Scene.load(p)) for p in SMALL}
CASES["defects_6x40"] = _defects
CASES["lattice_3x5"] = lambda: _lattice(3, 5)


def _model(scene: Scene) -> mujoco.MjModel:
    return build_spec(scene, timestep=1e-5)[0].compile()


@pytest.fixture(scope="module", params=sorted(CASES))
def case(request) -> tuple[str, mujoco.MjModel, np.ndarray]:
    model = _model(CASES[request.param]())
    return request.param, model, stability.stiffness_matrix(model)


def test_shipped_scenes_are_covered():
    assert {"sample_6x40", "chain_40", "soliton_chain"} <= {p.stem for p in SMALL}


def test_sparse_stiffness_equals_dense(case):
    name, model, K_dense = case
    res = stability.sparse_stiffness(model)
    assert sp.issparse(res.K) and res.K.shape == (model.nv, model.nv)
    diff = np.abs(res.K.toarray() - K_dense).max() / np.abs(K_dense).max()
    assert diff <= K_TOL, name
    # the colours, not the size, set the cost: 2 per colour and dof slot, and 2 for the check
    assert res.evaluations <= 2 * res.colours * 3 + 2 < 2 * model.nv
    assert res.check <= stability.CHECK_TOLERANCE


def test_max_frequency_equals_dense(case):
    name, model, _ = case
    free = stability.free_dof_indices(model)
    w = stability.max_frequency(model, free)
    w_dense = stability.max_frequency_dense(model, free)
    assert abs(w / w_dense - 1) <= OMEGA_TOL, name


def test_max_frequency_all_dofs_and_defects():
    model = _model(_defects())
    w = stability.max_frequency(model)
    assert abs(w / stability.max_frequency_dense(model) - 1) <= OMEGA_TOL
    # the 100x lighter square's own mode sits ~10x above the lattice's band
    base = _model(Scene.load(SCENES / "sample_6x40_noy.toml"))
    assert 5 < w / stability.max_frequency(base) < 15


def test_colouring_is_distance_two():
    model = _model(_lattice(6, 40))
    graph = stability.coupling_graph(model)
    assert graph.shape == (model.ntree, model.ntree) and (graph != graph.T).nnz == 0
    colour = stability.tree_colours(graph)
    coo = graph.tocoo()
    # within every closed neighbourhood N[t] the colours differ
    pairs = set(zip(coo.row.tolist(), colour[coo.col].tolist(), strict=True))
    assert len(pairs) == graph.nnz
    # interior squares: 4 neighbours (2 tendons each) and themselves
    assert np.bincount(coo.row).max() == 5
    # a size-independent cost: the same colours for a smaller lattice
    small = stability.tree_colours(stability.coupling_graph(_model(_lattice(3, 5))))
    assert colour.max() == small.max()


def test_check_catches_a_missing_coupling(monkeypatch):
    model = _model(_lattice(3, 5))
    monkeypatch.setattr(
        stability, "coupling_graph", lambda m: sp.identity(m.ntree, format="csr", dtype=bool)
    )
    with pytest.raises(RuntimeError, match="check failed"):
        stability.stiffness_matrix_sparse(model)


def test_diagonal_mass_matches_full_matrix():
    model = _model(_defects())
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    M = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, M)
    diag = stability.diagonal_mass(model)
    assert np.array_equal(diag, np.diag(M)) and np.array_equal(diag, model.dof_M0)
    assert not (M - np.diag(np.diag(M))).any()


def test_non_diagonal_mass_is_refused():
    spec, _ = build_spec(_lattice(3, 5), timestep=1e-5)
    spec.body("square_1_2").ipos = [2e-3, 0.0, 0.0]  # centre of mass off the hinge: M couples
    model = spec.compile()
    with pytest.raises(ValueError, match="mass matrix is not diagonal"):
        stability.diagonal_mass(model)
    with pytest.raises(ValueError, match="mass matrix is not diagonal"):
        stability.max_frequency(model)


def _free_dofs_by_name(model: mujoco.MjModel) -> np.ndarray:
    """The former per-joint loop over names, as a reference."""
    out = []
    for jnt in range(model.njnt):
        body = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, model.jnt_bodyid[jnt]) or ""
        parts = body.split("_")
        if len(parts) == 3 and parts[0] == "square" and int(parts[2]) > 0:
            out.append(model.jnt_dofadr[jnt])
    return np.array(out, dtype=int)


@pytest.mark.parametrize("name", ["sample_6x40", "soliton_chain", "quasistatic_mirror"])
def test_free_dof_indices(name):
    model = _model(Scene.load(SCENES / f"{name}.toml"))
    free = stability.free_dof_indices(model)
    assert np.array_equal(free, _free_dofs_by_name(model))
    assert 0 < len(free) < model.nv


def _laplacian(n: int) -> sp.csr_matrix:
    return sp.diags([-np.ones(n - 1), 2 * np.ones(n), -np.ones(n - 1)], [-1, 0, 1], format="csr")


def test_lanczos_on_a_known_spectrum():
    # 2D Laplacian of a 20 x 100 grid: top eigenvalues 1.4e-5 (relative) apart, as a lattice's
    rows, cols = 20, 100
    A = sp.kron(_laplacian(rows), sp.identity(cols)) + sp.kron(sp.identity(rows), _laplacian(cols))
    exact = 4 + 2 * np.cos(np.pi / (rows + 1)) + 2 * np.cos(np.pi / (cols + 1))
    lam, steps = stability.lanczos_max(A.tocsr())
    # measured: exact to the last bit, in 220 steps
    assert abs(lam / exact - 1) <= 5e-15 and steps < A.shape[0] / 5
    small = stability.largest_eigenvalue(_laplacian(50))  # the dense path
    assert abs(small / (2 + 2 * np.cos(np.pi / 51)) - 1) < 5e-15
    with pytest.raises(RuntimeError, match="did not converge in 40 steps"):
        stability.lanczos_max(A.tocsr(), maxiter=40)
    with pytest.raises(ValueError, match="empty"):
        stability.largest_eigenvalue(sp.csr_matrix((0, 0)))


def test_stable_timestep_uses_the_limit():
    model = _model(_lattice(3, 5))
    w = stability.max_frequency(model, stability.free_dof_indices(model))
    for integ, limit in stability.LIMIT.items():
        assert stability.stable_timestep(model, integ) == pytest.approx(limit / w, rel=1e-15)
    with pytest.raises(ValueError, match="unknown integrator 'x'"):
        stability.stable_timestep(model, "x")


# ---- the lattice ODE's own omega_max (what its compiled RK4 checks its timestep against) -----
# |omega_lattice / omega_engine - 1|: measured 1.2e-10 (sample_6x40), 2.8e-10 (chain_40), 1.3e-10
# (sample_6x40_noy): the same springs differenced by two codes (MuJoCo's site kinematics, the
# lattice's own gaps), each rounding a ~1e-9 m difference of ~5e-3 m vertex vectors (~1e-10
# relative); ~35x the largest.
LATTICE_VS_ENGINE = 1e-8
# |omega_lattice / omega_hessian - 1| on the 3x4 lattice below: measured 1.4e-10 at most over the
# four k_s (second differences of the potential at h = 1e-5, 4 energies each); ~20x.
LATTICE_VS_HESSIAN = 3e-9


@pytest.mark.parametrize("name", ["sample_6x40", "chain_40", "sample_6x40_noy"])
def test_lattice_omega_max_is_the_engines(name):
    """Without k_s the lattice ODE is the MJCF's spring network: its own coloured stiffness
    (its forces, squares coupled by hinges) gives the engine's omega_max."""
    from evs.models.lattice_ode import LatticeODE

    scene = Scene.load(SCENES / f"{name}.toml")
    model = _model(scene)
    w_engine = stability.max_frequency(model, stability.free_dof_indices(model))
    ode = LatticeODE(scene)
    assert abs(ode.max_frequency() / w_engine - 1) <= LATTICE_VS_ENGINE
    res = ode.stiffness()
    assert res.evaluations <= 2 * res.colours * 3 + 2 < 2 * ode.nq  # colours, not the size
    assert ode.stable_timestep("RK4") == stability.LIMIT["RK4"] / ode.max_frequency()


@pytest.mark.parametrize("ratio", [None, 0.0, 0.25, 100.0])
def test_lattice_omega_max_with_k_s_is_the_dense_hessians(ratio):
    """The transverse hinge stiffness k_s (physics.k_s_over_k) enters omega_max: the sparse
    analysis of the lattice's forces against the dense Hessian of its potential energy
    (central second differences), ``sqrt(max eig(H, M))``; k_s = 100 k lifts it ~10x."""
    from scipy.linalg import eigh

    from evs.models.lattice_ode import LatticeODE

    raw = {
        "lattice": {"rows": 3, "columns": 4},
        "physics": {"dofs": ["x", "y", "rz"]} | ({} if ratio is None else {"k_s_over_k": ratio}),
        "drive": {"kind": "none"},
        "run": {"duration_ms": 1.0},
    }
    ode = LatticeODE(Scene.from_dict(raw, name="k_s"))
    nx, ny, nq = ode.nx, ode.ny, ode.nq

    def energy(q: np.ndarray) -> float:
        X, Y, RZ = np.zeros(ode.n), np.zeros(ode.n), np.zeros(ode.n)
        X[ode.fx], Y[ode.fy], RZ[ode.frz] = q[:nx], q[nx : nx + ny], q[nx + ny :]
        return ode.potential(X, Y, RZ)

    h = 1e-5  # m and rad
    E = np.eye(nq) * h
    H = np.zeros((nq, nq))
    for i in range(nq):
        for j in range(i, nq):
            pp, pm = energy(E[i] + E[j]), energy(E[i] - E[j])
            mp, mm = energy(E[j] - E[i]), energy(-E[i] - E[j])
            H[i, j] = H[j, i] = (pp - pm - mp + mm) / (4 * h * h)
    w_dense = math.sqrt(eigh(H, np.diag(ode.free_mass()), eigvals_only=True)[-1])
    assert abs(ode.max_frequency() / w_dense - 1) <= LATTICE_VS_HESSIAN
    iso = LatticeODE(Scene.from_dict(raw | {"physics": {"dofs": ["x", "y", "rz"]}}, name="k"))
    if ratio == 100.0:
        assert 8 < ode.max_frequency() / iso.max_frequency() < 12
