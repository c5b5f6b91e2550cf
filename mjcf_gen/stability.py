"""Largest linear frequency of a compiled model and the largest stable timestep.

The stiffness is the finite-difference Jacobian of MuJoCo's own passive force at rest,
``K = -d qfrc_passive / d qpos`` (central differences), restricted to the free dofs (plus
``qfrc_actuator`` in a model with actuators: the constant forces that complete a periodic
lattice's wrap hinges, :func:`evs.mjcf_gen.build._add_wrap_hinge`, are part of the springs'
balance); with the
mass matrix M the highest frequency is ``omega_max = sqrt(max eig(K, M))``. For this lattice it
is close to ``l sqrt(8 k / J)``, but it is computed from the model, so it holds for any scene
(defects, other stiffnesses, the mirrored chain).

Two ways to get K:

* :func:`stiffness_matrix`, the dense reference: one central difference per dof, ``2 nv``
  evaluations of ``mj_fwdPosition + mj_fwdVelocity``, an (nv, nv) array. Its cost grows as nv^2
  (a 20 x 100 lattice: 75 s, 1.9 GB with the dense eigensolver).
* :func:`stiffness_matrix_sparse`, what :func:`max_frequency` uses: the same differences, many
  at once, by colouring. Only tendons couple kinematic trees (here every square is a tree: a
  child of the world with its own x, y, rz joints), so the coupling graph has an edge between
  two trees when one tendon wraps a site, geom or joint of each. Moving a dof of tree A changes
  the passive force only on the dofs of A's closed neighbourhood N[A] (A and the trees it shares
  a tendon with). Trees whose neighbourhoods are disjoint (distance >= 3 in the graph: a
  distance-2 colouring, greedy) get one colour, and all trees of a colour are moved together,
  their s-th dof by +h and then -h. A dof r of tree T then sees exactly one moved tree, the one
  of that colour in N[T] (two would be at distance <= 2), and every other tree that can act on
  r is at rest, so ``-(f+ - f-)[r] / 2h`` is the entry (r, dof s of that tree) computed from the
  same inputs as the dense reference's single-dof difference: the colouring is exact, not an
  approximation, and the sparse and dense matrices agree to rounding (bit for bit, as measured
  on the shipped scenes). The cost is ``2 x (colours) x (dofs per tree)`` evaluations,
  independent of the lattice's size: greedy colouring gives 7 colours on the rectangular
  lattices (44 evaluations with x, y, rz) and 6 on the two-row chains; the optimum is 5, which
  DSatur finds, but at 100k squares it takes as long as the 12 evaluations it would save. Two
  more evaluations check K along a random direction against the difference of the passive
  force along it: a coupling the graph missed (a passive force outside tendons) would show
  there as an O(1) mismatch, and flexes are refused up front.

The mass matrix of these models is diagonal (each square's centre of mass is at the origin of
its joints, with a diagonal inertia): :func:`diagonal_mass` reads its diagonal and refuses a
model whose ``mj_mulM`` differs from it. ``omega_max^2`` is then the largest eigenvalue of the
sparse ``M^-1/2 K M^-1/2`` on the free dofs, by Lanczos (:func:`lanczos_max`; a dense ``eigh``
for small matrices). Lanczos is the part whose cost grows faster than the lattice: the top
eigenvalues of a lattice with n columns are ~(pi / n)^2 apart (relative), and resolving them
takes a number of steps that grows with n (120 steps at 6x40, 580 at 40x200, 880 at 60x300,
2480 at 100x1000), each a product with the matrix. ``benchmarks/stability.py`` measures every
part: 0.02 s at 6x40 (dense: 0.2 s), 1.8 s at 60x300; at 100x1000 Lanczos alone takes ~15 s.

The stability limits on ``h omega_max`` of each integrator are :data:`LIMIT` in
:mod:`evs.mjcf_gen.step_limits` (re-exported here), which imports no MuJoCo.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass

import mujoco
import numpy as np
import scipy.sparse as sp
from scipy.linalg import eigh, eigh_tridiagonal

from evs.mjcf_gen.step_limits import (  # noqa: F401 (re-exported: evs.mjcf_gen.stability.LIMIT)
    ABOVE_RTOL,
    LIMIT,
    UnstableTimestepError,
    is_above,
)

# Below this many free dofs the eigenvalue comes from a dense eigh.
DENSE_EIGH_BELOW = 200
# Lanczos stops when the top Ritz pair's residual |A x - theta x| is below this times theta; the
# Ritz value's error is then ~ residual^2 / gap, far smaller (measured: 1e-15 relative).
LANCZOS_TOL = 1e-9
LANCZOS_MAXITER = 20_000
# Largest allowed mismatch, relative to max |K v|, between K v and the central difference of
# qfrc_passive along a random direction v. Rounding gives 2e-11 to 7e-10 on the shipped scenes
# (positions ~0.1 m differenced at steps of ~1e-9 m); a coupling the graph missed gives O(1).
CHECK_TOLERANCE = 1e-6
# Largest allowed |D^-1/2 M D^-1/2 v - v| (v ~ N(0, 1)) for a mass matrix taken as diagonal.
DIAGONAL_TOLERANCE = 1e-12
_SQUARE = re.compile(r"square_\d+_(\d+)")


def _check_slide_hinge(model: mujoco.MjModel, what: str) -> None:
    if model.nq != model.nv:
        raise ValueError(f"{what} needs a model with nq == nv (slide and hinge joints)")


def stiffness_matrix(model: mujoco.MjModel, *, h: float = 1e-7) -> np.ndarray:
    """``-d qfrc_passive / d qpos`` at ``qpos0``: (nv, nv), dense. Slide and hinge joints only.

    The reference implementation (``2 nv`` evaluations). The springs are linear in the vertex
    positions, so central differences are exact up to the rotation's curvature (O(h^2)
    relative) and rounding (O(eps / h))."""
    _check_slide_hinge(model, "stiffness_matrix")
    data = mujoco.MjData(model)
    K = np.zeros((model.nv, model.nv))
    for k in range(model.nv):
        cols = []
        for s in (h, -h):
            q = np.array(model.qpos0, dtype=float)
            q[k] += s
            cols.append(_passive(model, data, q))
        K[:, k] = -(cols[0] - cols[1]) / (2 * h)
    return 0.5 * (K + K.T)


def coupling_graph(model: mujoco.MjModel) -> sp.csr_matrix:
    """Which kinematic trees a passive force couples: (ntree, ntree) boolean, symmetric, with
    the diagonal set. Trees i and j are coupled when one tendon wraps an object (site, geom or
    joint) of each; objects on the world (no tree) are fixed and couple nothing."""
    if model.nflex:
        raise ValueError("the stiffness colouring does not cover flexes (they couple trees)")
    n = model.ntree
    wtype = np.asarray(model.wrap_type)
    obj = np.asarray(model.wrap_objid)
    body = np.full(model.nwrap, -1, dtype=np.int64)
    for kind, bodyid in (
        (mujoco.mjtWrap.mjWRAP_SITE, model.site_bodyid),
        (mujoco.mjtWrap.mjWRAP_JOINT, model.jnt_bodyid),
        (mujoco.mjtWrap.mjWRAP_SPHERE, model.geom_bodyid),
        (mujoco.mjtWrap.mjWRAP_CYLINDER, model.geom_bodyid),
    ):
        sel = wtype == int(kind)
        body[sel] = np.asarray(bodyid)[obj[sel]]
    # wrap adr[t] + i (0 <= i < num[t]) belongs to tendon t
    adr, num = np.asarray(model.tendon_adr), np.asarray(model.tendon_num)
    first = np.repeat(np.cumsum(num) - num, num)
    wrap = np.repeat(adr, num) + np.arange(int(num.sum())) - first
    wrap_tendon = np.full(model.nwrap, -1, dtype=np.int64)
    wrap_tendon[wrap] = np.repeat(np.arange(model.ntendon), num)
    tree = np.where(body >= 0, np.asarray(model.body_treeid)[np.maximum(body, 0)], -1)
    keep = (tree >= 0) & (wrap_tendon >= 0)
    inc = sp.csr_matrix(
        (np.ones(int(keep.sum())), (wrap_tendon[keep], tree[keep])), shape=(model.ntendon, n)
    )
    graph = (inc.T @ inc + sp.identity(n, format="csr")).astype(bool)
    return graph.tocsr()


def tree_colours(graph: sp.csr_matrix) -> np.ndarray:
    """A distance-2 colouring of ``graph`` (see :func:`coupling_graph`): one colour per tree,
    0, 1, ..., such that two trees of one colour have disjoint closed neighbourhoods. Greedy in
    the trees' order: each takes the smallest colour not used within distance 2."""
    n = graph.shape[0]
    g = sp.csr_matrix(graph, dtype=np.int32)
    two = (g @ g).tocsr()  # the pattern of trees within distance 2 (and the diagonal)
    indptr, indices = two.indptr.tolist(), two.indices.tolist()
    colour = [-1] * n
    for v in range(n):
        used = {colour[u] for u in indices[indptr[v] : indptr[v + 1]]}
        c = 0
        while c in used:
            c += 1
        colour[v] = c
    return np.array(colour, dtype=np.int64)


@dataclass(frozen=True)
class SparseStiffness:
    """:func:`sparse_stiffness`'s result: K and what it cost."""

    K: sp.csr_matrix  # (nv, nv), symmetrised
    colours: int  # colours of the trees
    evaluations: int  # mj_fwdPosition + mj_fwdVelocity calls, the check's 2 included
    check: float  # max |K v - central difference along v| / max |K v|, v random


def _passive(model: mujoco.MjModel, data: mujoco.MjData, qpos: np.ndarray) -> np.ndarray:
    """The springs' generalised force at ``qpos`` (at rest): ``qfrc_passive``, and with
    actuators ``+ qfrc_actuator`` (a periodic lattice's constant wrap forces, which balance
    the tension of its wrap tendons)."""
    data.qpos[:] = qpos
    data.qvel[:] = 0
    mujoco.mj_fwdPosition(model, data)
    mujoco.mj_fwdVelocity(model, data)
    if model.nu:
        mujoco.mj_fwdActuation(model, data)
        return data.qfrc_passive + data.qfrc_actuator
    return data.qfrc_passive.copy()


def _cat(parts: list[np.ndarray], dtype: type) -> np.ndarray:
    return np.concatenate(parts) if parts else np.zeros(0, dtype=dtype)


def coloured_stiffness(
    force: Callable[[np.ndarray], np.ndarray],
    q0: np.ndarray,
    graph: sp.csr_matrix,
    dof_tree: np.ndarray,
    dof_slot: np.ndarray,
    *,
    h: float = 1e-7,
    seed: int = 0,
    coupling: str = "the force couples dofs that the graph does not join",
) -> SparseStiffness:
    """``-d force / dq`` at ``q0`` by coloured central differences (see the module docstring):
    the colouring of any model whose dofs belong to trees (squares) coupled as ``graph`` says.

    Args:
        force: the generalised force at ``q`` (nv,), for ``q`` (nv,).
        q0: (nv,) where K is taken (at rest).
        graph: (ntree, ntree) boolean, symmetric, diagonal set (:func:`coupling_graph`): trees
            i and j are coupled when the force on a dof of one depends on a dof of the other.
        dof_tree: (nv,) the tree of each dof; dof_slot: (nv,) its index among its tree's dofs
            (a tree has at most one dof per slot).
        coupling: what a failed check means, in words (the message's end).

    Raises:
        RuntimeError: the check along a random direction (``seed``) failed: the force couples
            dofs that ``graph`` does not.
    """
    q0 = np.asarray(q0, dtype=float)
    nv = len(q0)
    dof_tree = np.asarray(dof_tree, dtype=np.int64)
    dof_slot = np.asarray(dof_slot, dtype=np.int64)
    colour = tree_colours(graph)
    ncol = int(colour.max()) + 1 if len(colour) else 0
    nslot = int(dof_slot.max()) + 1 if nv else 0
    # slot_dof[t, s]: the dof in slot s of tree t, -1 if none
    slot_dof = np.full((graph.shape[0], nslot), -1, dtype=np.int64)
    slot_dof[dof_tree, dof_slot] = np.arange(nv)
    # owner[c, t]: the tree of colour c in N[t] (unique by the colouring), -1 if none
    owner = np.full((ncol, graph.shape[0]), -1, dtype=np.int64)
    coo = graph.tocoo()
    owner[colour[coo.col], coo.row] = coo.col
    dof_colour = colour[dof_tree]
    rows, cols, vals = [], [], []
    evaluations = 0
    for c in range(ncol):
        own = owner[c, dof_tree]  # per dof: the moved tree it sees
        seen = np.flatnonzero(own >= 0)
        for s in range(nslot):
            moved = np.flatnonzero((dof_colour == c) & (dof_slot == s))
            if not len(moved):
                continue
            plus, minus = q0.copy(), q0.copy()
            plus[moved] += h
            minus[moved] -= h
            df = force(plus) - force(minus)
            evaluations += 2
            col = slot_dof[own[seen], s]
            r = seen[col >= 0]
            rows.append(r)
            cols.append(col[col >= 0])
            vals.append(-df[r] / (2 * h))
    K = sp.csr_matrix(
        (_cat(vals, float), (_cat(rows, np.int64), _cat(cols, np.int64))), shape=(nv, nv)
    )
    # the check: K v against the difference along a random v (before symmetrising)
    v = np.random.default_rng(seed).standard_normal(nv)
    fd = -(force(q0 + h * v) - force(q0 - h * v)) / (2 * h)
    evaluations += 2
    kv = K @ v
    scale = float(np.abs(kv).max()) if nv else 0.0
    check = float(np.abs(kv - fd).max() / scale) if scale > 0 else float(np.abs(fd).max())
    if not check <= CHECK_TOLERANCE:
        raise RuntimeError(
            f"sparse stiffness check failed: |K v - dF/dv| / |K v| = {check:.3g} > "
            f"{CHECK_TOLERANCE:g}: {coupling}"
        )
    K = (0.5 * (K + K.T)).tocsr()
    return SparseStiffness(K=K, colours=ncol, evaluations=evaluations, check=check)


def sparse_stiffness(model: mujoco.MjModel, *, h: float = 1e-7, seed: int = 0) -> SparseStiffness:
    """``-d qfrc_passive / d qpos`` at ``qpos0`` by coloured central differences (see the module
    docstring), with its cost and its check along a random direction (``seed``):
    :func:`coloured_stiffness` of MuJoCo's passive force over the kinematic trees.

    Raises:
        ValueError: the model has other than slide and hinge joints, or flexes.
        RuntimeError: the check failed (a passive coupling the tendons do not show).
    """
    _check_slide_hinge(model, "sparse_stiffness")
    graph = coupling_graph(model)
    # dofs are contiguous per tree: dof s of tree t is tree_dofadr[t] + s
    dof_tree = np.asarray(model.dof_treeid)
    dof_slot = np.arange(model.nv) - np.asarray(model.tree_dofadr)[dof_tree]
    qadr = np.asarray(model.jnt_qposadr)[np.asarray(model.dof_jntid)]
    data = mujoco.MjData(model)
    qpos0 = np.asarray(model.qpos0, dtype=float)

    def passive(q: np.ndarray) -> np.ndarray:  # q per dof; qpos at qadr (nq == nv)
        qpos = qpos0.copy()
        qpos[qadr] = q
        return _passive(model, data, qpos)

    return coloured_stiffness(
        passive,
        qpos0[qadr],
        graph,
        dof_tree,
        dof_slot,
        h=h,
        seed=seed,
        coupling="the passive force couples dofs that no tendon joins",
    )


def stiffness_matrix_sparse(model: mujoco.MjModel, *, h: float = 1e-7) -> sp.csr_matrix:
    """``-d qfrc_passive / d qpos`` at ``qpos0``: (nv, nv) ``scipy.sparse`` CSR, symmetrised; the
    same matrix as :func:`stiffness_matrix` (to rounding) at a cost independent of nv."""
    return sparse_stiffness(model, h=h).K


def diagonal_mass(model: mujoco.MjModel) -> np.ndarray:
    """The diagonal of the mass matrix at ``qpos0``, (nv,).

    Raises:
        ValueError: the mass matrix is not diagonal (checked with ``mj_mulM`` on two random
            vectors), or a diagonal entry is not positive.
    """
    data = mujoco.MjData(model)
    mujoco.mj_fwdPosition(model, data)
    # MuJoCo's sparse M: CSR of the lower triangle, the diagonal last in each row
    last = np.asarray(model.M_rowadr) + np.asarray(model.M_rownnz) - 1
    if not np.array_equal(np.asarray(model.M_colind)[last], np.arange(model.nv)):
        raise ValueError("unexpected layout of MuJoCo's sparse mass matrix")
    diag = np.array(data.M[last], dtype=float)
    if not (diag > 0).all():
        raise ValueError(f"mass matrix has {int((diag <= 0).sum())} non-positive diagonal entries")
    inv = 1.0 / np.sqrt(diag)
    rng = np.random.default_rng(1)
    res = np.zeros(model.nv)
    for _ in range(2):
        v = rng.standard_normal(model.nv)
        mujoco.mj_mulM(model, data, res, v * inv)
        err = float(np.abs(res * inv - v).max()) if model.nv else 0.0
        if not err <= DIAGONAL_TOLERANCE:
            raise ValueError(
                f"mass matrix is not diagonal: |D^-1/2 M D^-1/2 v - v| = {err:.3g} > "
                f"{DIAGONAL_TOLERANCE:g} (a body whose centre of mass is off its joints' axes?);"
                " the sparse frequency needs a diagonal M"
            )
    return diag


def lanczos_max(
    A: sp.spmatrix | np.ndarray,
    *,
    tol: float = LANCZOS_TOL,
    maxiter: int = LANCZOS_MAXITER,
    seed: int = 3,
) -> tuple[float, int]:
    """Largest eigenvalue of the symmetric ``A`` by plain Lanczos from a random vector, and the
    number of steps (products with A) it took.

    No reorthogonalisation and no restarts: the lost orthogonality only makes copies of
    converged Ritz values, it does not move the largest one. Every 20 steps the tridiagonal's
    top eigenpair gives the Ritz residual ``beta_k |s_k|``; the iteration stops when it is below
    ``tol`` times the Ritz value. ARPACK (``eigsh``) reaches the same value but its restarts make
    it 5 to 10 times slower on a lattice, whose top eigenvalues are close together.

    Raises:
        RuntimeError: not converged in ``maxiter`` steps.
    """
    n = A.shape[0]
    v = np.random.default_rng(seed).standard_normal(n)
    v /= np.linalg.norm(v)
    v_prev = np.zeros(n)
    beta = 0.0
    alphas: list[float] = []
    betas: list[float] = []
    theta, res = float("nan"), float("inf")
    scale = 0.0
    for k in range(1, maxiter + 1):
        w = A @ v
        if k > 1:
            w -= beta * v_prev
        alpha = float(v @ w)
        w -= alpha * v
        beta = float(np.linalg.norm(w))
        alphas.append(alpha)
        betas.append(beta)
        scale = max(scale, abs(alpha))
        breakdown = beta <= 1e-12 * scale  # an invariant subspace: the Ritz values are exact
        if k % 20 == 0 or breakdown or k == maxiter:
            val, vec = eigh_tridiagonal(
                np.array(alphas), np.array(betas[:-1]), select="i", select_range=(k - 1, k - 1)
            )
            theta, res = float(val[0]), beta * abs(float(vec[-1, 0]))
            if res <= tol * abs(theta) or breakdown:
                return theta, k
        v_prev, v = v, w / beta
    raise RuntimeError(
        f"Lanczos did not converge in {maxiter} steps: Ritz value {theta:.10g}, relative "
        f"residual {res / abs(theta):.3g} > {tol:g}"
    )


def largest_eigenvalue(A: sp.spmatrix | np.ndarray) -> float:
    """Largest eigenvalue of the symmetric matrix ``A``: :func:`lanczos_max`, or a dense ``eigh``
    below ``DENSE_EIGH_BELOW`` rows."""
    n = A.shape[0]
    if n == 0:
        raise ValueError("no dofs: the largest eigenvalue of an empty matrix is undefined")
    if n < DENSE_EIGH_BELOW:
        dense = A.toarray() if sp.issparse(A) else np.asarray(A)
        return float(eigh(dense, eigvals_only=True)[-1])
    return lanczos_max(A)[0]


def max_frequency(model: mujoco.MjModel, free_dofs: np.ndarray | None = None) -> float:
    """Largest linear angular frequency, rad/s, of the free dofs (default all): the sparse
    stiffness, the diagonal mass, ``sqrt`` of the largest eigenvalue of ``M^-1/2 K M^-1/2``."""
    K = stiffness_matrix_sparse(model)
    return frequency_of(K, diagonal_mass(model), free_dofs)


def frequency_of(K: sp.spmatrix, mass: np.ndarray, free_dofs: np.ndarray | None = None) -> float:
    """Largest linear angular frequency, rad/s, of the stiffness ``K`` (nv, nv) with the
    diagonal mass ``mass`` (nv,) on the dofs ``free_dofs`` (default all): ``sqrt`` of the
    largest eigenvalue of ``M^-1/2 K M^-1/2`` (:func:`largest_eigenvalue`)."""
    inv = 1.0 / np.sqrt(np.asarray(mass, dtype=float))
    idx = np.arange(K.shape[0]) if free_dofs is None else np.asarray(free_dofs, dtype=np.int64)
    S = sp.diags(inv[idx])
    A = (S @ sp.csr_matrix(K)[idx][:, idx] @ S).tocsr()
    return float(math.sqrt(max(largest_eigenvalue(A), 0.0)))


def max_frequency_dense(model: mujoco.MjModel, free_dofs: np.ndarray | None = None) -> float:
    """:func:`max_frequency` the reference way: dense K (:func:`stiffness_matrix`), dense M
    (``mj_fullM``), dense generalized ``eigh``. O(nv^2) memory, O(nv^3) time."""
    K = stiffness_matrix(model)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    M = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, M)
    idx = np.arange(model.nv) if free_dofs is None else np.asarray(free_dofs)
    lam = eigh(K[np.ix_(idx, idx)], M[np.ix_(idx, idx)], eigvals_only=True)
    return float(math.sqrt(max(lam.max(), 0.0)))


def stable_timestep(
    model: mujoco.MjModel, integrator: str, free_dofs: np.ndarray | None = None
) -> float:
    """Largest stable timestep, s, for ``integrator``: ``LIMIT[integrator] / omega_max``."""
    if integrator not in LIMIT:
        raise ValueError(f"unknown integrator {integrator!r}: allowed {', '.join(LIMIT)}")
    if free_dofs is None:
        free_dofs = free_dof_indices(model)
    return LIMIT[integrator] / max_frequency(model, free_dofs)


def free_dof_indices(model: mujoco.MjModel, driven_last: int | None = None) -> np.ndarray:
    """Dofs of the squares not in a driven column (bodies named ``square_<i>_<j>``): column 0,
    and column ``driven_last`` where given (the last column of a scene with ``[drive_right]``),
    in joint order (the first dof of each joint)."""
    free_body = np.zeros(model.nbody, dtype=bool)
    for b in range(model.nbody):
        m = _SQUARE.fullmatch(mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b) or "")
        free_body[b] = m is not None and int(m.group(1)) > 0 and int(m.group(1)) != driven_last
    jnt = np.flatnonzero(free_body[np.asarray(model.jnt_bodyid)])
    return np.asarray(model.jnt_dofadr)[jnt].astype(int)
