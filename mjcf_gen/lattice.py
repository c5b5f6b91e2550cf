"""Geometry of a rows x cols rotating-squares lattice (SM, (S4)-(S5), docs/physics.md E1).

Square ``[i, j]`` has row ``i`` (from the bottom) and column ``j`` (from the driven end), both
0-based. Its centre is at ``(j a, i a)`` with ``a = 2 l cos(theta0)``. Its orientation sign is
``s = (-1)**(i + j)`` and its vertex ``p`` (0 right, 1 top, 2 left, 3 bottom) sits at distance
``l`` and angle ``s theta0 + p pi/2`` from the centre when at rest. A rotation ``rz`` (absolute,
counter-clockwise) adds ``rz`` to every vertex angle; the paper's rotation is ``theta = s rz``.

(S4) prints the sign as ``(-1)**j``. Vertically adjacent squares are mirror images, so it must be
``(-1)**(i + j)``; with ``(-1)**j`` the vertical hinges do not close at rest (E1). Both are
available through ``sign_rule`` so that a test can show it.

A ``periodic`` lattice (laterally periodic, period ``rows * a`` in y) has one more vertical hinge
per column, the wrap hinge, from the top vertex of ``[rows - 1, j]`` to the bottom vertex of the
image of ``[0, j]`` one period up (:attr:`Hinges.shift`). It closes at rest only if the rows are
even: the signs ``(-1)**(i + j)`` must alternate across the wrap as they do between any two
rows.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Literal

import numpy as np

SignRule = Literal["checkerboard", "printed_S4"]


@dataclass(frozen=True)
class Hinges:
    """Hinges of a lattice: hinge ``h`` joins vertex ``pa[h]`` of square ``(ia[h], ja[h])`` to
    vertex ``pb[h]`` of square ``(ib[h], jb[h])``.

    Horizontal hinges join a right vertex (0) to the left vertex (2) of the next column; vertical
    hinges join a top vertex (1) to the bottom vertex (3) of the next row. Each array is (nh,).
    ``shift`` (nh, 2) m is where square b's image sits relative to square b: zero, except for
    the wrap hinges of a periodic lattice (``(0, rows a)``: vertex b is the image's, one period
    up); None means zero for every hinge.
    """

    ia: np.ndarray
    ja: np.ndarray
    pa: np.ndarray
    ib: np.ndarray
    jb: np.ndarray
    pb: np.ndarray
    vertical: np.ndarray  # bool
    shift: np.ndarray | None = None

    def __len__(self) -> int:
        return len(self.ia)

    def shifts(self) -> np.ndarray:
        """``shift`` as an (nh, 2) array (zeros where it is None)."""
        return np.zeros((len(self), 2)) if self.shift is None else self.shift

    def axes(self) -> np.ndarray:
        """The rest ligament axis ``n`` of every hinge, (nh, 2): the unit vector along the line
        joining the rest centres of square a and square b (b's image for a wrap hinge),
        ``(1, 0)`` for a horizontal hinge and ``(0, 1)`` for a vertical one, exactly."""
        n = np.zeros((len(self), 2))
        n[~self.vertical, 0] = 1.0
        n[self.vertical, 1] = 1.0
        return n


@dataclass(frozen=True)
class Lattice:
    """A rows x cols lattice of rigid squares of half-diagonal ``l`` (m) at rest angle ``theta0``
    (rad)."""

    rows: int
    cols: int
    theta0: float
    l: float
    sign_rule: SignRule = "checkerboard"
    periodic: bool = False

    def __post_init__(self) -> None:
        for name in ("rows", "cols"):
            value = getattr(self, name)
            if not (isinstance(value, int | np.integer) and value >= 1):
                raise ValueError(f"{name} = {value!r} is out of range: allowed integer >= 1")
        if not (0.0 <= self.theta0 < np.pi / 4):
            raise ValueError(
                f"theta0 = {self.theta0!r} rad is out of range: allowed 0 <= theta0 < pi/4"
            )
        if not self.l > 0:
            raise ValueError(f"l = {self.l!r} m is out of range: allowed l > 0")
        if self.sign_rule not in ("checkerboard", "printed_S4"):
            raise ValueError(
                f"sign_rule = {self.sign_rule!r}: allowed 'checkerboard' or 'printed_S4'"
            )
        if self.periodic and self.rows % 2:
            raise ValueError(
                f"rows = {self.rows} is not allowed in a periodic lattice: allowed an even number "
                "of rows (the orientation signs (-1)^(i+j) must alternate across the wrap, or "
                "its hinges are open at rest)"
            )

    @property
    def a(self) -> float:
        """m, lattice spacing ``2 l cos(theta0)``."""
        return 2.0 * self.l * np.cos(self.theta0)

    @property
    def shape(self) -> tuple[int, int]:
        return (self.rows, self.cols)

    def centres(self) -> np.ndarray:
        """Rest positions of the square centres: (rows, cols, 2) m."""
        i, j = np.indices(self.shape)
        return np.stack([j * self.a, i * self.a], axis=-1).astype(float)

    def sign(self) -> np.ndarray:
        """Orientation sign ``s``: (rows, cols), +1 or -1. ``theta = s * rz`` (paper's rotation)."""
        i, j = np.indices(self.shape)
        exponent = j if self.sign_rule == "printed_S4" else i + j
        return np.where(exponent % 2 == 0, 1.0, -1.0)

    def vertex_angles(self, rz: np.ndarray | float = 0.0) -> np.ndarray:
        """Angles of the four vertex vectors: (rows, cols, 4) rad, for rotations ``rz``
        (rows, cols) rad."""
        rz = np.broadcast_to(np.asarray(rz, dtype=float), self.shape)
        p = np.arange(4) * (np.pi / 2)
        return (self.sign() * self.theta0 + rz)[..., None] + p

    def vertex_vectors(self, rz: np.ndarray | float = 0.0) -> np.ndarray:
        """Vectors from each centre to its vertices: (rows, cols, 4, 2) m, (S4)."""
        ang = self.vertex_angles(rz)
        return self.l * np.stack([np.cos(ang), np.sin(ang)], axis=-1)

    def hinges(self) -> Hinges:
        """All hinges, horizontal first (row-major), then vertical (row-major); a periodic
        lattice's wrap hinges last, ``[rows - 1, j]`` to ``[0, j]`` (column order)."""
        i, j = np.indices((self.rows, self.cols - 1))
        hi, hj = i.ravel(), j.ravel()
        i, j = np.indices((self.rows - 1, self.cols))
        vi, vj = i.ravel(), j.ravel()
        wj = np.arange(self.cols) if self.periodic else np.zeros(0, int)
        nh, nv, nw = len(hi), len(vi), len(wj)
        shift = None
        if self.periodic:
            shift = np.zeros((nh + nv + nw, 2))
            shift[nh + nv :, 1] = self.rows * self.a
        return Hinges(
            ia=np.concatenate([hi, vi, np.full(nw, self.rows - 1)]),
            ja=np.concatenate([hj, vj, wj]),
            pa=np.concatenate([np.zeros(nh, int), np.ones(nv + nw, int)]),
            ib=np.concatenate([hi, vi + 1, np.zeros(nw, int)]),
            jb=np.concatenate([hj + 1, vj, wj]),
            pb=np.concatenate([np.full(nh, 2), np.full(nv + nw, 3)]),
            vertical=np.concatenate([np.zeros(nh, bool), np.ones(nv + nw, bool)]),
            shift=shift,
        )

    def hinge_gaps(self, displacement: np.ndarray | None = None, rz: np.ndarray | float = 0.0):
        """Vector from vertex a to vertex b of every hinge: (nh, 2) m.

        Args:
            displacement: (rows, cols, 2) m, centre displacements; zero if None.
            rz: (rows, cols) rad, absolute rotations.
        """
        pos = self.centres()
        if displacement is not None:
            pos = pos + displacement
        vert = pos[:, :, None, :] + self.vertex_vectors(rz)
        h = self.hinges()
        return vert[h.ib, h.jb, h.pb] + h.shifts() - vert[h.ia, h.ja, h.pa]
