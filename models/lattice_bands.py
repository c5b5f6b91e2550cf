"""The 2D lattice's linear Bloch bands, from the Hessian of the lattice ODE's energy.

Linearising the lattice ODE (:mod:`evs.models.lattice_ode`, (S3)-(S5)) about rest on the 2 x 2
cell of the checkerboard (rotation signs alternate in both directions) and inserting
``q_s = q~_b exp(i q . x_s)`` for every square s of cell site b gives
``omega^2 M q~ = D(q) q~`` with ``D(q)_ab = sum_s K_a,s exp(i q . (x_s - x_a))`` (K the stiffness,
``-dF/dq`` at rest, M the masses and inertias). Frequencies are in units of sqrt(k/m),
wavevectors in rad per a. With y held the bands at q = (mu, 0) contain the chain's (S33)
(:func:`evs.models.dispersion.bands`, energy variant) at mu and pi - mu.

Kept apart from :mod:`evs.models.dispersion` so that the chain's code (which the chain maps'
cache keys follow) does not depend on the lattice ODE.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.linalg import eigh

from evs.models.lattice_ode import LatticeODE

ArrayLike = float | np.ndarray


CELL_ROWS, CELL_COLS = (2, 3), (4, 5)  # the 2 x 2 cell inside the 6 x 8 lattice differentiated


def lattice_cell(scene, h: float = 1e-6) -> tuple[np.ndarray, np.ndarray]:
    """The 2D lattice's stiffness on its 2 x 2 cell (checkerboard rotation signs), from the
    lattice ODE's own forces (:meth:`evs.models.lattice_ode.LatticeODE.forces`).

    ``scene``'s parameters and hinge law on a free 6 x 8 lattice, every square's (x, y, rz)
    free (drive and boundaries play no part in the forces); ``K = -dF/dq`` at rest by central
    differences (steps h l and h rad: error O(h^2), ~1e-12 relative). The cell is the squares
    of rows :data:`CELL_ROWS` and columns :data:`CELL_COLS`: every hinge of theirs joins
    interior squares, so their rows of K are the infinite lattice's.

    Returns:
        ``blocks`` (12, 5, 5, 12): K between cell dof ``3 s + d`` (site s = 2 r + c, dof d in
        x, y, rz) and the dof of the square offset by (drow, dcol) in -2..2 from the cell's
        first square, folded onto its cell site; and the cell's mass diagonal (12,).
    """
    sc = scene.with_overrides(
        {
            "lattice.rows": 6,
            "lattice.columns": 8,
            "physics.lateral": "free",
            "physics.dofs": ["x", "y", "rz"],
        }
    )
    ode = LatticeODE(sc)
    n, cols = ode.n, ode.cols
    steps = (h * ode.p.l, h * ode.p.l, h)
    blocks = np.zeros((12, 5, 5, 12))
    mass = np.zeros(12)
    for d in range(3):
        for sq in range(n):
            r, c = divmod(sq, cols)
            q = [np.zeros(n), np.zeros(n), np.zeros(n)]
            q[d][sq] = steps[d]
            fp = ode.forces(*q)
            q[d][sq] = -steps[d]
            fm = ode.forces(*q)
            col = -(np.stack(fp) - np.stack(fm)) / (2 * steps[d])  # (3, n): dF_d'/dq_d(sq)
            site_b = 3 * (2 * (r % 2) + (c % 2)) + d
            for ra in CELL_ROWS:
                for ca in CELL_COLS:
                    # K symmetric: row (cell dof) = column of the response at the cell square
                    a_sq = ra * cols + ca
                    sa = 2 * (ra % 2) + (ca % 2)
                    odr, odc = r - ra, c - ca
                    if abs(odr) <= 2 and abs(odc) <= 2:
                        for da in range(3):
                            blocks[3 * sa + da, odr + 2, odc + 2, site_b] += col[da, a_sq]
    for ra in CELL_ROWS:
        for ca in CELL_COLS:
            sa = 2 * (ra % 2) + (ca % 2)
            sq = ra * cols + ca
            mass[3 * sa : 3 * sa + 3] = (ode.mass[sq], ode.mass[sq], ode.inertia[sq])
    return blocks, mass


def _bloch(cell, qx: float, qy: float) -> np.ndarray:
    blocks, _ = cell
    off = np.arange(-2, 3)
    ph = np.exp(1j * (qy * off[:, None] + qx * off[None, :]))  # (drow, dcol)
    D = np.einsum("arcb,rc->ab", blocks, ph)
    return 0.5 * (D + D.conj().T)


def lattice_modes(scene, qx: float, qy: float, *, cell=None) -> tuple[np.ndarray, np.ndarray]:
    """The 12 Bloch modes at ``(qx, qy)`` (rad per a): frequencies (12,), units of sqrt(k/m),
    ascending, and the eigenvectors (12, 12), column n the mode n's (x, y, rz) per cell site
    (:func:`lattice_bands`)."""
    cell = lattice_cell(scene) if cell is None else cell
    p = scene.params
    lam, vec = eigh(_bloch(cell, qx, qy), np.diag(cell[1]))
    return np.sqrt(np.clip(lam, 0.0, None)) / math.sqrt(p.k / p.m), vec


def lattice_bands(
    scene, qx: ArrayLike, qy: ArrayLike, *, cell=None, hold_y: bool = False
) -> np.ndarray:
    """The 2D lattice's 12 Bloch bands at wavevectors ``(qx, qy)`` (rad per a), units of
    sqrt(k/m): ``omega^2 M v = D(q) v`` with ``D(q)_ab = sum_s K_a,s exp(i q . (x_s - x_a))``
    over the squares s of site b (:func:`lattice_cell`), M the cell's masses and inertias
    (the 2 x 2 cell's zone is |q_x|, |q_y| <= pi/2 per a; D has period pi). ``hold_y``: y held
    (D and M without the y dofs), 8 bands; at q_y = 0 they contain the chain's (S33) bands
    (energy variant) at mu = q_x and pi - q_x.

    Returns:
        (nq, 12) frequencies (8 with ``hold_y``), ascending."""
    cell = lattice_cell(scene) if cell is None else cell
    p = scene.params
    keep = np.array([i for i in range(12) if not (hold_y and i % 3 == 1)])
    M = np.diag(cell[1][keep])
    qx, qy = np.broadcast_arrays(np.atleast_1d(qx).astype(float), np.atleast_1d(qy).astype(float))
    out = []
    for kx, ky in zip(qx, qy, strict=True):
        lam = eigh(_bloch(cell, kx, ky)[np.ix_(keep, keep)], M, eigvals_only=True)
        out.append(np.sqrt(np.clip(lam, 0.0, None)) / math.sqrt(p.k / p.m))
    return np.array(out)
