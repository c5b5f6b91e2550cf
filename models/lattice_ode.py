"""The vertex-spring lattice without MuJoCo: the engine's independent reference (numpy).

The same energy as the MJCF, written directly:

    V = sum_h w_h [ k/2 |g_h|^2 + k_theta/2 (rz_b - rz_a)^2 ],
    g_h = (c_b + d_b + R(rz_b) r_b) - (c_a + d_a + R(rz_a) r_a),

with ``c`` the rest centres, ``d`` the displacements, ``r`` the rest vertex vectors of the two
vertices of hinge ``h`` and ``w_h`` its weight (2 for the mirrored chain's vertical hinges). The
forces are ``-k w g`` on vertex b and ``+k w g`` on vertex a, and their torques ``R r x F``.
A periodic lattice's wrap hinges take vertex b on the image of square b one period up
(``Hinges.shift``: its rest centre is ``c_b + (0, rows a)``).
A new hinge law goes in :meth:`LatticeODE._vertex_hinge` (numpy: forces and energy) and
:func:`evs.models.lattice_fast._vertex_hinge_force` (the compiled kernel's forces), the two
places it is written. The anisotropic law of a scene with ``physics.k_s_over_k`` is the second
such pair, :meth:`LatticeODE._anisotropic_hinge` and
:func:`evs.models.lattice_fast._anisotropic_hinge_force`:
``V_h = w [k (n.g)^2 + k_s (t.g)^2] / 2``, n the hinge's rest ligament axis
(``Hinges.axes``), t = (-n_y, n_x).
Column 0 follows the drive exactly: its x and rz (and their rates) are known functions of time;
its y is 0. The lattice has no damping (a scene's ``damping`` is not modelled here).

Two right-hand sides compute the same forces:

* ``rhs="numpy"`` (:meth:`LatticeODE.rhs`): vectorised over hinges (``np.bincount`` gathers per
  square). It stays the reference: the compiled path is tested against it (to 1e-12; they
  differ by rounding, ~4e-16).
* ``rhs="numba"`` (:meth:`LatticeODE.rhs_numba`, the default): the compiled kernels of
  :mod:`evs.models.lattice_fast`, plain loops over squares and hinges, the same arithmetic
  hinge by hinge. The drive is a Python object, so the wrapper evaluates it at ``t`` with numpy
  and hands the kernel the driven columns' ``u`` and ``theta`` (:meth:`LatticeODE._drives_at`).

Integrators: the ``solve_ivp`` methods (:data:`METHODS`) with either right-hand side, and
``method="RK4"`` (compiled only): classical fixed-step Runge-Kutta whose whole time loop runs
in numba (:func:`evs.models.lattice_fast.rk4`, the project's one compiled RK4,
:func:`evs.models.integrators.rk4`). Before the loop the drive is evaluated, vectorised, at
every stage time ``t_n``, ``t_n + h/2``, ``t_n + h`` (the forces need only the driven column's
position; its velocity enters the energy, computed afterwards from the records). The timestep
must divide the record period (:func:`evs.mjcf_gen.scene.grid_timestep`), and the state is
recorded at the scene's record times. It must also be stable: at most ``2 sqrt 2 / omega_max``,
omega_max the lattice's own largest linear frequency (:meth:`LatticeODE.max_frequency`: the
engine's coloured stiffness of this lattice's forces, k_s included), else it is refused before
stepping (:func:`evs.models.divergence.unstable_timestep`); with the check off, a state that
diverges as the engine counts it stops the run with the engine's DivergenceError and cause
(the compiled loop stops at the first state that is not finite; the records from there on are
NaN).
Compilation, or loading numba's on-disk cache, happens once per process in a warm-up call timed
apart from the stepping (``meta["compile_s"]``; ``meta["wall_s"]`` is the stepping alone).
"""

from __future__ import annotations

import json
import threading
import time

import numpy as np
import scipy.sparse as sp
from scipy.integrate import solve_ivp

from evs.mjcf_gen import stability
from evs.mjcf_gen.cost import Cost
from evs.mjcf_gen.scene import Scene, grid_timestep
from evs.models import lattice_fast
from evs.models.divergence import (
    divergence,
    energy_bound,
    is_above,
    stability_limit,
    unstable_timestep,
)
from evs.models.drives import Drive, Mirrored
from evs.models.model import (
    CostLaws,
    Model,
    check_record_grid,
    record_values,
    records,
    run_cost,
    runs_everything,
    start_record,
)
from evs.models.scene_drive import from_spec, motion_scales
from evs.models.state import State
from evs.models.trajectory import VELOCITIES, Trajectory, model_meta, versions

METHODS = ("RK45", "DOP853", "LSODA", "Radau", "BDF", "RK23")
# solve_ivp's defaults for the lattice (SI state: 1e-14 m is far below the ~1e-3 m pulse)
DEFAULT_METHOD = "DOP853"
RTOL, ATOL = 1e-10, 1e-14
FIXED_STEP = ("RK4",)
# the units of the free state's entries, for a tolerance given per unit (LatticeODE.per_dof)
UNITS = ("m", "rad", "m/s", "rad/s")
RHS = ("numba", "numpy")

# omega_max of the lattices analysed in this process, by _omega_key (oldest dropped first)
_OMEGA: dict[str, float] = {}
OMEGA_CACHE_SIZE = 64


class _Built(threading.local):
    """Per thread (the compiled kernels' scratch arrays are written by each run): the
    drive-free attributes of the lattices built, by :func:`_omega_key` (oldest dropped first)."""

    def __init__(self) -> None:
        self.built: dict[str, dict] = {}


_STRUCTURES = _Built()
STRUCTURE_CACHE_SIZE = 8
# squares x records that LatticeODE.energies takes at a time
ENERGY_CHUNK = 1 << 18


def _omega_key(scene: Scene) -> str:
    """What omega_max depends on: every scene section but the drives and the run, and whether
    the last column is driven, exactly (the key never leaves the process, so it is the floats'
    repr, not a rounded digest)."""
    keep = {k: v for k, v in scene.raw.items() if k not in ("drive", "drive_right", "run")}
    # a driven last column holds its dofs: which ends are driven is in the key
    return json.dumps({**keep, "right_driven": scene.right_driven}, sort_keys=True, default=str)


class LatticeODE:
    """The scene's lattice as a first-order ODE in its free dofs.

    What does not depend on the drives (hinges, masses, free dofs, the compiled kernels'
    arrays) is built once per lattice in a thread (:data:`_STRUCTURES`, keyed as omega_max):
    a sweep over drives builds its lattice once. Those arrays are shared between the
    LatticeODEs of one lattice: read them, do not write them."""

    def __init__(self, scene: Scene):
        key = _omega_key(scene)
        cache = _STRUCTURES.built
        built = cache.get(key)
        if built is None:
            built = self._structure(scene)
            cache[key] = built
            while len(cache) > STRUCTURE_CACHE_SIZE:
                cache.pop(next(iter(cache)))
        self.__dict__.update(built)
        self.scene = scene
        p = self.p  # (the scene's params: they are in the key)
        self.drive = from_spec(scene.drive, p)
        # the last column's drive ([drive_right]), pushing toward -x; None: not driven
        self.drive_right = Mirrored(from_spec(scene.drive_right, p)) if scene.right_driven else None
        self._omega_max: float | None = None
        # whether either drive prescribes its column's rotation (the drive kind's predicate,
        # the engine's too): else the driven rz is held at 0 and not evaluated per RHS call
        self._rotates = scene.drive.rotates or scene.drive_right.rotates

    def _structure(self, scene: Scene) -> dict:
        """The attributes that do not depend on the drives (the lattice, its hinges, masses
        and free dofs, and the compiled kernels' arrays), as a dict."""
        p = scene.params
        lat = scene.lattice
        self.p = p
        self.rows, self.cols = lat.rows, lat.cols
        self.sign = lat.sign()
        self.has_y = "y" in scene.physics.dofs
        h, w = scene.hinges()
        self.a_idx = h.ia * self.cols + h.ja  # flat square index of vertex a's square
        self.b_idx = h.ib * self.cols + h.jb
        r0 = lat.vertex_vectors()
        self.ra = r0[h.ia, h.ja, h.pa]  # (nh, 2) rest vertex vectors
        self.rb = r0[h.ib, h.jb, h.pb]
        c = lat.centres().reshape(-1, 2)
        # vertex b of a wrap hinge is on square b's image, one period up (h.shifts())
        cb = c[self.b_idx] + h.shifts()
        self.rest_gap = (cb + self.rb) - (c[self.a_idx] + self.ra)  # ~1e-18 m (~1e-16 wrapped)
        self.kw = p.k * w
        self.ktw = p.k_theta * w
        ratio = scene.physics.k_s_over_k
        self.anisotropic = ratio is not None
        self.ksw = (p.k * ratio if self.anisotropic else p.k) * w  # k_s w
        self.axis = h.axes()  # (nh, 2) rest ligament axes n
        self.n = self.rows * self.cols
        # free dofs per kind, flat over squares: column 0 is driven (x prescribed, y held, rz
        # prescribed or held); a fixed right end, or a driven one, holds the last column's
        shape = (self.rows, self.cols)
        held_last = scene.physics.right == "fixed" or scene.right_driven
        fx = np.ones(shape, bool)
        fx[:, 0] = False
        if held_last:
            fx[:, -1] = False
        fy = np.zeros(shape, bool)
        if self.has_y:
            fy[:, 1:] = True
        frz = np.ones(shape, bool)
        frz[:, 0] = False
        if held_last:  # clamped (x, y and rz held) or driven (x, rz prescribed, y held)
            fy[:, -1] = False
            frz[:, -1] = False
        self.fx, self.fy, self.frz = fx.ravel(), fy.ravel(), frz.ravel()
        self.nx, self.ny, self.nrz = int(fx.sum()), int(fy.sum()), int(frz.sum())
        self.nq = self.nx + self.ny + self.nrz
        f = scene.mass_factors().ravel()
        self.mass, self.inertia = p.m * f, p.J * f  # (rows*cols,) kg, kg m^2
        left = np.zeros(shape, bool)
        left[:, 0] = True
        right = np.zeros(shape, bool)
        if scene.right_driven:
            right[:, -1] = True
        self.driven_left, self.driven_right = left.ravel(), right.ravel()
        self.driven = self.driven_left | self.driven_right
        self._lat = self._compiled_lattice()
        self._free_mass = self.free_mass()
        self._energy_bound = energy_bound(scene)
        return dict(self.__dict__)

    def _compiled_lattice(self) -> lattice_fast.CompiledLattice:
        """The arrays the compiled kernels read (:func:`evs.models.lattice_fast.arrays`)."""
        return lattice_fast.arrays(
            a_idx=self.a_idx,
            b_idx=self.b_idx,
            ra=self.ra,
            rb=self.rb,
            rest_gap=self.rest_gap,
            kw=self.kw,
            ktw=self.ktw,
            ksw=self.ksw,
            axis=self.axis,
            anisotropic=self.anisotropic,
            fx=self.fx,
            fy=self.fy,
            frz=self.frz,
            mass=self.mass,
            inertia=self.inertia,
            driven_left=self.driven_left,
            driven_right=self.driven_right,
            sign=self.sign.ravel(),
        )

    # ---- mechanics -------------------------------------------------------------------------
    def _gaps(self, X: np.ndarray, Y: np.ndarray, RZ: np.ndarray):
        """Hinge gaps (gx, gy) and the current vertex vectors (rax, ray, rbx, rby), each (nh,)
        (or (..., nh) for states (..., n)).

        Written component by component: on 434 hinges numpy's per-call overhead, not
        arithmetic, is the cost, so fewer and simpler calls are what makes it fast."""
        a, b = self.a_idx, self.b_idx
        c, s = np.cos(RZ), np.sin(RZ)
        ca, sa, cb, sb = c[..., a], s[..., a], c[..., b], s[..., b]
        rax = ca * self.ra[:, 0] - sa * self.ra[:, 1]
        ray = sa * self.ra[:, 0] + ca * self.ra[:, 1]
        rbx = cb * self.rb[:, 0] - sb * self.rb[:, 1]
        rby = sb * self.rb[:, 0] + cb * self.rb[:, 1]
        dx, dy = X[..., b] - X[..., a], Y[..., b] - Y[..., a]
        gx = self.rest_gap[:, 0] + dx + (rbx - self.rb[:, 0]) - (rax - self.ra[:, 0])
        gy = self.rest_gap[:, 1] + dy + (rby - self.rb[:, 1]) - (ray - self.ra[:, 1])
        return gx, gy, rax, ray, rbx, rby

    def _vertex_hinge(self, gx: np.ndarray, gy: np.ndarray, *, energy: bool = False):
        """The vertex-spring hinge law, hinge by hinge: a zero-length linear spring of
        stiffness ``k w`` across the gap ``g = (gx, gy)`` (nh,) m,

            F_a = k w g = -F_b,    V_h = k w |g|^2 / 2.

        Returns:
            ``(fx, fy)``, the force on vertex a (N); with ``energy``, ``V_h`` (J) instead.
            :func:`_vertex_hinge_force` is the same law in the compiled kernel.
        """
        if energy:
            return 0.5 * (self.kw * (gx**2 + gy**2))
        return self.kw * gx, self.kw * gy

    def _anisotropic_hinge(self, gx: np.ndarray, gy: np.ndarray, *, energy: bool = False):
        """The anisotropic hinge law (``physics.k_s_over_k``), hinge by hinge: a zero-length
        spring of stiffness ``k w`` along the rest ligament axis n and ``k_s w`` across it
        (t = (-n_y, n_x)), on the gap ``g = (gx, gy)`` (nh,) m,

            F_a = (k w n n^T + k_s w t t^T) g = -F_b,
            V_h = [k w (n.g)^2 + k_s w (t.g)^2] / 2.

        ``k_s = k`` is :meth:`_vertex_hinge` (to the bit: n and t are unit axes).

        Returns:
            ``(fx, fy)``, the force on vertex a (N); with ``energy``, ``V_h`` (J) instead.
            :func:`_anisotropic_hinge_force` is the same law in the compiled kernel.
        """
        nx, ny = self.axis[:, 0], self.axis[:, 1]
        tx, ty = -ny, nx
        if energy:
            return 0.5 * (self.kw * (nx * gx + ny * gy) ** 2 + self.ksw * (tx * gx + ty * gy) ** 2)
        gn = self.kw * (nx * gx + ny * gy)
        gt = self.ksw * (tx * gx + ty * gy)
        return gn * nx + gt * tx, gn * ny + gt * ty

    def _hinge_law(self, gx: np.ndarray, gy: np.ndarray, *, energy: bool = False):
        """The scene's hinge law: :meth:`_anisotropic_hinge` with ``physics.k_s_over_k``, else
        :meth:`_vertex_hinge`."""
        law = self._anisotropic_hinge if self.anisotropic else self._vertex_hinge
        return law(gx, gy, energy=energy)

    def forces(self, X: np.ndarray, Y: np.ndarray, RZ: np.ndarray):
        """Spring forces and torques on every square: (Fx, Fy, Tz), each (rows*cols,) N, N m.

        Args:
            X, Y: (rows*cols,) m, centre displacements. RZ: (rows*cols,) rad, rotations.
        """
        a, b, n = self.a_idx, self.b_idx, self.n
        gx, gy, rax, ray, rbx, rby = self._gaps(X, Y, RZ)
        fx, fy = self._hinge_law(gx, gy)  # force on vertex a; minus that on vertex b
        tors = self.ktw * (RZ[b] - RZ[a])
        Fx = np.bincount(a, fx, n) - np.bincount(b, fx, n)
        Fy = np.bincount(a, fy, n) - np.bincount(b, fy, n)
        Tz = np.bincount(a, rax * fy - ray * fx + tors, n) - np.bincount(
            b, rbx * fy - rby * fx + tors, n
        )
        return Fx, Fy, Tz

    def potential(self, X: np.ndarray, Y: np.ndarray, RZ: np.ndarray) -> float:
        """Potential energy, J."""
        gx, gy, *_ = self._gaps(X, Y, RZ)
        dth = RZ[self.b_idx] - RZ[self.a_idx]
        return float(self._hinge_law(gx, gy, energy=True).sum() + 0.5 * (self.ktw * dth**2).sum())

    def potentials(self, X: np.ndarray, Y: np.ndarray, RZ: np.ndarray) -> np.ndarray:
        """:meth:`potential` of many states at once: ``X``, ``Y``, ``RZ`` (nt, n) -> (nt,) J."""
        gx, gy, *_ = self._gaps(X, Y, RZ)
        dth = RZ[..., self.b_idx] - RZ[..., self.a_idx]
        hinge = self._hinge_law(gx, gy, energy=True).sum(axis=-1)
        return hinge + 0.5 * (self.ktw * dth**2).sum(axis=-1)

    # ---- stability -------------------------------------------------------------------------
    def free_forces(self, q: np.ndarray) -> np.ndarray:
        """The spring forces and torques on the free dofs (nq,) at free positions ``q`` (nq,),
        the driven column at rest (:meth:`forces`, the numpy reference)."""
        nx, ny = self.nx, self.ny
        X, Y, RZ = np.zeros(self.n), np.zeros(self.n), np.zeros(self.n)
        X[self.fx], Y[self.fy], RZ[self.frz] = q[:nx], q[nx : nx + ny], q[nx + ny :]
        Fx, Fy, Tz = self.forces(X, Y, RZ)
        return np.concatenate([Fx[self.fx], Fy[self.fy], Tz[self.frz]])

    def free_mass(self) -> np.ndarray:
        """The mass (x, y) or rotational inertia (rz) of each free dof, (nq,) kg or kg m^2."""
        m, J = self.mass, self.inertia
        return np.concatenate([m[self.fx], m[self.fy], J[self.frz]])

    def stiffness(self) -> stability.SparseStiffness:
        """``K = -d F / d q`` of the free dofs at rest, (nq, nq) sparse: the engine's coloured
        central differences (:func:`evs.mjcf_gen.stability.coloured_stiffness`) of this
        lattice's own forces (:meth:`free_forces`, the hinge law of the scene: with
        ``physics.k_s_over_k``, the transverse stiffness k_s), squares coupled by hinges."""
        a, b, n = self.a_idx, self.b_idx, self.n
        ones = np.ones(len(a), dtype=bool)
        adj = sp.csr_matrix((ones, (a, b)), shape=(n, n))
        graph = (adj + adj.T + sp.identity(n, format="csr", dtype=bool)).astype(bool).tocsr()
        tree = np.concatenate([np.flatnonzero(f) for f in (self.fx, self.fy, self.frz)])
        slot = np.repeat([0, 1, 2], [self.nx, self.ny, self.nrz])
        return stability.coloured_stiffness(
            self.free_forces,
            np.zeros(self.nq),
            graph,
            tree,
            slot,
            coupling="the lattice's forces couple squares that no hinge joins",
        )

    def max_frequency(self) -> float:
        """omega_max, rad/s: the largest linear frequency of the free dofs at rest, from
        :meth:`stiffness` and the diagonal masses (:func:`evs.mjcf_gen.stability.frequency_of`,
        the engine's analysis). Computed once per lattice in a process (:data:`_OMEGA`): a
        sweep over drives or run settings analyses its lattice once."""
        if self._omega_max is None:
            key = _omega_key(self.scene)
            if key not in _OMEGA:  # without a free dof (all driven or held): 0
                nq = self.nq
                _OMEGA[key] = (
                    stability.frequency_of(self.stiffness().K, self.free_mass()) if nq else 0.0
                )
                while len(_OMEGA) > OMEGA_CACHE_SIZE:
                    _OMEGA.pop(next(iter(_OMEGA)))
            self._omega_max = _OMEGA[key]
        return self._omega_max

    def stable_timestep(self, method: str = "RK4") -> float:
        """The largest stable timestep, s: ``LIMIT[method] / omega_max``
        (:data:`evs.mjcf_gen.stability.LIMIT`; infinite without a free dof)."""
        return stability_limit(method, self.max_frequency())

    def _diverged(self, t: np.ndarray, states: np.ndarray) -> tuple[int, str] | None:
        """The first record (index) whose state counts as diverged, as the engine counts it
        (non-finite, or kinetic energy above :func:`evs.models.divergence.energy_bound`; the
        driven column's included), and why; None if none."""
        nq = self.nq
        with np.errstate(over="ignore", invalid="ignore"):
            kin = 0.5 * (states[:, nq:] ** 2 @ self._free_mass)
            for drive, d in self._drives():
                vd = drive.displacement(t)[1]
                om = drive.rotation(t)[1]
                kin = kin + 0.5 * (self.mass[d].sum() * vd**2 + self.inertia[d].sum() * om**2)
        bound = self._energy_bound  # energy_bound(self.scene)
        finite = np.isfinite(states).all(axis=1)
        bad = np.flatnonzero(~finite | ~(kin <= bound))
        if not len(bad):
            return None
        k = int(bad[0])
        if not finite[k]:
            return k, "the state is not finite"
        return k, f"kinetic energy {kin[k]:.3g} J exceeds the bound {bound:.3g} J"

    # ---- state <-> per-square arrays -------------------------------------------------------
    def _full(self, t: float, y: np.ndarray):
        """Positions and velocities of all squares from the free state and the drive at t."""
        nx, ny, nq = self.nx, self.ny, self.nq
        X, Y, RZ = np.zeros(self.n), np.zeros(self.n), np.zeros(self.n)
        VX, VY, VRZ = np.zeros(self.n), np.zeros(self.n), np.zeros(self.n)
        q, qd = y[:nq], y[nq:]
        X[self.fx], VX[self.fx] = q[:nx], qd[:nx]
        Y[self.fy], VY[self.fy] = q[nx : nx + ny], qd[nx : nx + ny]
        RZ[self.frz], VRZ[self.frz] = q[nx + ny :], qd[nx + ny :]
        for drive, d in self._drives():
            u, v, _ = drive.displacement(t)
            th, om, _ = drive.rotation(t)
            X[d], VX[d] = u, v
            RZ[d], VRZ[d] = self.sign.ravel()[d] * th, self.sign.ravel()[d] * om
        return X, Y, RZ, VX, VY, VRZ

    def _drives(self) -> list[tuple[Drive, np.ndarray]]:
        """Each drive and the flat mask of the squares it moves: column 0's, then the last
        column's (``[drive_right]``) where there is one."""
        out = [(self.drive, self.driven_left)]
        if self.drive_right is not None:
            out.append((self.drive_right, self.driven_right))
        return out

    def rhs(self, t: float, y: np.ndarray) -> np.ndarray:
        """``y' = f(t, y)``, ``y = (x, y, rz, vx, vy, vrz)`` of the free dofs."""
        X, Y, RZ, *_ = self._full(t, y)
        Fx, Fy, Tz = self.forces(X, Y, RZ)
        m, J = self.mass, self.inertia
        acc = (Fx[self.fx] / m[self.fx], Fy[self.fy] / m[self.fy], Tz[self.frz] / J[self.frz])
        return np.concatenate([y[self.nq :], *acc])

    def energy(self, t: float, y: np.ndarray) -> float:
        """Kinetic plus potential energy, J (the driven column's kinetic energy included)."""
        X, Y, RZ, VX, VY, VRZ = self._full(t, y)
        kin = 0.5 * (self.mass * (VX**2 + VY**2)).sum() + 0.5 * (self.inertia * VRZ**2).sum()
        return kin + self.potential(X, Y, RZ)

    def column_energy(self, t: np.ndarray, states: np.ndarray) -> np.ndarray:
        """The energy per column, J, (nt, cols), of the free states (nt, 2 nq) at times t (nt,)
        s: each square's kinetic energy (the driven columns' included, their velocities from
        the drive) plus half of each hinge's energy, linear and torsional, to each of its two
        squares (the whole of it where both are one square, a mirrored chain's vertical
        hinge), summed over the rows of each column. The energy density of the vertex-spring
        energy of the module docstring; summed over the columns it is :meth:`energy`."""
        t = np.asarray(t, dtype=float)
        states = np.asarray(states, dtype=float)
        if states.shape != (len(t), 2 * self.nq):
            raise ValueError(f"states has shape {states.shape}: expected ({len(t)}, {2 * self.nq})")
        pos, vel = self.full_records(t, states)
        full = np.concatenate([pos, vel]).swapaxes(0, 1)  # (nt, 6, n)
        out = np.zeros((len(t), self.cols))
        a_col, b_col = self.a_idx % self.cols, self.b_idx % self.cols
        sq_col = np.arange(self.n) % self.cols
        for k in range(len(t)):
            X, Y, RZ, VX, VY, VRZ = full[k]
            kin = 0.5 * self.mass * (VX**2 + VY**2) + 0.5 * self.inertia * VRZ**2
            gx, gy, *_ = self._gaps(X, Y, RZ)
            dth = RZ[self.b_idx] - RZ[self.a_idx]
            half = 0.5 * (self._hinge_law(gx, gy, energy=True) + 0.5 * self.ktw * dth**2)
            out[k] = (
                np.bincount(sq_col, kin, self.cols)
                + np.bincount(a_col, half, self.cols)
                + np.bincount(b_col, half, self.cols)
            )
        return out

    # ---- the compiled path (evs.models.lattice_fast) -------------------------------------
    def _drives_at(self, t: float | np.ndarray) -> np.ndarray:
        """The driven columns as the compiled kernels read them at ``t`` (a time, or (nt,)
        times): (4,) or (nt, 4), column 0's displacement (m) and paper-convention rotation
        (rad), then the last column's (0 where it is not driven)."""
        tt = np.asarray(t, dtype=np.float64)
        out = np.zeros((*tt.shape, 4))
        for side, drive in enumerate((self.drive, self.drive_right)):
            if drive is None:
                continue
            out[..., 2 * side] = np.broadcast_to(drive.displacement(tt)[0], tt.shape)
            if self._rotates:
                out[..., 2 * side + 1] = np.broadcast_to(drive.rotation(tt)[0], tt.shape)
        return out

    def rhs_numba(self, t: float, y: np.ndarray) -> np.ndarray:
        """:meth:`rhs` computed by the compiled kernel (:func:`evs.models.lattice_fast.rhs`:
        the same forces, to rounding)."""
        return lattice_fast.rhs(self._lat, t, y, self._drives_at(t))

    def compile(self) -> dict[str, float]:
        """Compile (or load from numba's cache) both kernels; seconds each took, 0 when they
        were already compiled in this process (:func:`evs.models.lattice_fast.compile`)."""
        return lattice_fast.compile(self._lat)

    def _rk4_run(
        self, y0: np.ndarray, h: float, nsteps: int, rec_every: int, first: int = 0
    ) -> np.ndarray:
        """The compiled RK4 loop (:func:`evs.models.lattice_fast.rk4`): states
        (nsteps // rec_every + 1, 2 nq) every ``rec_every`` steps of ``h`` from step ``first``
        (``t = first h``, ``y0`` the state there). The drive is evaluated here, vectorised, at
        all the stage times ``i h / 2``, i = 2 first .. 2 (first + nsteps): counted from
        ``t = 0``, so that a run continued from a state takes the very steps of one run from
        rest."""
        times = np.arange(2 * first, 2 * (first + nsteps) + 1) * (0.5 * h)
        return lattice_fast.rk4(
            self._lat, y0, float(h), int(nsteps), int(rec_every), times, self._drives_at(times)
        )

    # ---- integration -----------------------------------------------------------------------
    def simulate(
        self,
        *,
        method: str = DEFAULT_METHOD,
        rtol: float = RTOL,
        atol: float = ATOL,
        t_eval: np.ndarray | None = None,
        y0: np.ndarray | None = None,
        rhs: str = "numba",
        timestep: float | str | None = None,
        check_timestep: bool = True,
        initial_state: State | None = None,
    ) -> Trajectory:
        """Integrate the scene and record at the scene's rate: :meth:`integrate` (its
        arguments, returns and errors) with the states turned into a Trajectory."""
        return self.trajectory(
            *self.integrate(
                method=method,
                rtol=rtol,
                atol=atol,
                t_eval=t_eval,
                y0=y0,
                rhs=rhs,
                timestep=timestep,
                check_timestep=check_timestep,
                initial_state=initial_state,
            )
        )

    def integrate(
        self,
        *,
        method: str = DEFAULT_METHOD,
        rtol: float = RTOL,
        atol: float = ATOL,
        t_eval: np.ndarray | None = None,
        y0: np.ndarray | None = None,
        rhs: str = "numba",
        timestep: float | str | None = None,
        check_timestep: bool = True,
        initial_state: State | None = None,
    ) -> tuple[np.ndarray, np.ndarray, dict]:
        """Integrate the scene and record the free states at the scene's rate: ``(t (nt,) s,
        states (nt, 2 nq), meta)``, which :meth:`trajectory` turns into a Trajectory and
        :meth:`column_energy` into the energy per column.

        Args:
            method: a ``solve_ivp`` method (:data:`METHODS`) or ``"RK4"``, the compiled
                fixed-step classical Runge-Kutta.
            rtol, atol: passed to ``solve_ivp``; atol in the state's SI units (m, rad, m/s,
                rad/s), so 1e-14 is far below the ~1e-3 m pulse, or a dict of one per unit
                (:data:`UNITS`, as :meth:`state_scales` gives them). Unused by RK4.
            t_eval: (nt,) s; default every record period from 0 to the duration. ``solve_ivp``
                methods only: RK4 records at the scene's record times.
            y0: initial free state at t = 0 (default at rest).
            initial_state: run from this state instead (:class:`evs.models.state.State` of
                this lattice: its free dofs, :meth:`state_layout`), at its time, a record
                time, to the scene's duration, the drives continued on the scene's clock; RK4
                counts its steps from t = 0, so a continued run is the whole run to the bit.
            rhs: ``"numba"`` (compiled) or ``"numpy"`` (the reference); RK4 is compiled only.
            timestep: RK4's step (required there, not allowed otherwise): seconds that divide
                the record period to ``evs.mjcf_gen.scene.DIVIDES_RTOL`` (the step used is exactly
                ``period / round(period / timestep)``; ``meta["timestep_given"]`` keeps the
                number given), or ``"T_rec/N"`` (:func:`evs.mjcf_gen.scene.grid_timestep`).
            check_timestep: RK4: refuse a timestep above the stability limit
                (:meth:`stable_timestep`) before running; if False, run, and a state that
                diverges (as the engine counts it) stops it with a DivergenceError.

        Returns:
            The record times, the free states at them and ``meta``, which has ``model``,
            ``method``, ``rhs``, ``nfev`` (RHS evaluations), ``wall_s`` (stepping only),
            ``compile_s`` (this call's JIT compile or cache load, 0 if already compiled),
            and ``rtol``, ``atol`` (``solve_ivp``) or ``timestep``, ``steps``, ``omega_max``
            (RK4).

        Raises:
            ValueError: an unknown method or rhs, options that do not go together, a y0 of
                the wrong shape, an RK4 timestep that does not divide the record period, an
                initial_state that is not this lattice's or not at a record time (StateError);
                an
                :class:`evs.models.divergence.UnstableTimestepError` for one above the
                stability limit (``check_timestep``).
            DivergenceError: RK4 diverged (:func:`evs.models.divergence.divergence`: the
                timestep named as the cause when it is above the limit, else the drive).
            RuntimeError: ``solve_ivp`` failed.
        """
        if method not in METHODS + FIXED_STEP:
            allowed = ", ".join(METHODS + FIXED_STEP)
            raise ValueError(f"unknown method {method!r}: allowed {allowed}")
        if rhs not in RHS:
            raise ValueError(f"unknown rhs {rhs!r}: allowed {', '.join(RHS)}")
        run = self.scene.run
        start = start_record(self.scene, initial_state)
        if initial_state is not None:
            if y0 is not None:
                raise ValueError("give y0 or initial_state, not both")
            initial_state.check("lattice", self.state_layout(), self.nq)
            y0 = np.concatenate([initial_state.q, initial_state.v])
        if y0 is None:
            y0 = np.zeros(2 * self.nq)
        y0 = np.asarray(y0, dtype=float)
        if y0.shape != (2 * self.nq,):
            raise ValueError(f"y0 has shape {y0.shape}: expected ({2 * self.nq},)")
        period = 1.0 / run.record_rate_hz
        record_t = run.record_times()
        nrec = len(record_t) - 1
        if method == "RK4":
            if rhs != "numba":
                raise ValueError("method 'RK4' runs compiled: allowed rhs = 'numba'")
            if timestep is None:
                raise ValueError("method 'RK4' needs a timestep (s)")
            if t_eval is not None:
                raise ValueError("method 'RK4' records at the scene's record times: no t_eval")
            h, sub = grid_timestep(timestep, period)  # T_rec/sub: snapped, or T_rec/N
            steps = (nrec - start) * sub
            omega = self.max_frequency()
            if check_timestep and is_above(h, self.stable_timestep("RK4")):
                raise unstable_timestep(
                    h,
                    method="RK4",
                    omega_max=omega,
                    record_rate_hz=run.record_rate_hz,
                    offer_auto=False,
                )
            compile_s = lattice_fast.compile_rk4(self._lat)
            wall = time.perf_counter()
            states = self._rk4_run(y0, h, steps, sub, start * sub)
            wall = time.perf_counter() - wall
            t = record_t[start:]
            diverged = self._diverged(t, states)
            if diverged is not None:
                k, why = diverged
                part = self.trajectory(t[: k + 1], states[: k + 1], {})
                raise divergence(
                    self.scene,
                    float(t[k]),
                    h,
                    why,
                    method="RK4",
                    omega_max=omega,
                    auto=False,
                    records=(part.t, part.u, part.v, part.theta),
                )
            solver = {
                "timestep": h,
                "steps": steps,
                "nfev": 4 * steps,
                "omega_max": omega,
                "timestep_given": timestep,
            }
        else:
            if timestep is not None:
                raise ValueError(f"timestep is for method 'RK4', not {method!r}")
            if t_eval is None:
                t_eval = record_t[start:]
            fun = self.rhs
            compile_s = 0.0
            atol_arg = self.per_dof(atol) if isinstance(atol, dict) else atol
            if rhs == "numba":
                fun = self.rhs_numba
                compile_s = lattice_fast.compile_rhs(self._lat)
            wall = time.perf_counter()
            sol = solve_ivp(
                fun,
                (float(record_t[start]), float(t_eval[-1])),
                y0,
                method=method,
                t_eval=t_eval,
                rtol=rtol,
                atol=atol_arg,
            )
            wall = time.perf_counter() - wall
            if not sol.success:
                raise RuntimeError(
                    f"solve_ivp ({method}) failed at t = {sol.t[-1]:.6g} s: {sol.message}"
                )
            t, states = sol.t, sol.y.T
            solver = {"rtol": rtol, "atol": atol, "nfev": int(sol.nfev)}
        meta = model_meta(
            "lattice",
            method,
            **solver,
            scene=self.scene.as_dict(),
            rhs=rhs,
            wall_s=wall,
            compile_s=compile_s,
            versions=versions(),
        )
        return t, states, meta

    def trajectory(self, t: np.ndarray, states: np.ndarray, meta: dict) -> Trajectory:
        """Per-square records from the free states (nt, 2 nq) at times ``t``, all records at
        once (:meth:`full_records`, :meth:`energies`): the values of :meth:`_full` and
        :meth:`energy` record by record, to rounding."""
        t = np.asarray(t, dtype=float)
        fields = self.scene.run.fields
        want_energy = "energy" in fields
        want_rates = any(f in fields for f in VELOCITIES)
        pos, vel = self.full_records(t, states, velocities=want_energy or want_rates)
        E = self.energies(pos, vel) if want_energy else None
        shape = (len(t), self.rows, self.cols)
        sign = self.sign.ravel()
        pos[2] *= sign  # theta, paper convention
        rates = {}
        if want_rates:
            rates = dict(zip(VELOCITIES, (vel[0], vel[1], vel[2] * sign), strict=True))
        nq = self.nq
        final = None
        if len(t):
            final = State(
                float(t[-1]), states[-1, :nq], states[-1, nq:], "lattice", self.state_layout()
            )
        return Trajectory(
            t=t,
            u=pos[0].reshape(shape),
            v=pos[1].reshape(shape),
            theta=pos[2].reshape(shape),
            energy=E,
            meta=meta,
            state=final,
            **{k: a.reshape(shape) for k, a in rates.items()},
        )

    def state_scales(self, state: State | None = None) -> dict[str, float]:
        """The state's scale per unit (:data:`UNITS`): the scene's motion's
        (:func:`evs.models.scene_drive.motion_scales`: from the drives, or where none moves
        from ``state``'s largest values of each unit). What a tolerance derived from rtol
        alone is scaled by (the front door: atol = rtol x scale)."""
        measured = None
        if state is not None:
            x = self.nx + self.ny  # the translations, then the rotations
            measured = {
                "m": float(np.abs(state.q[:x]).max(initial=0.0)),
                "m/s": float(np.abs(state.v[:x]).max(initial=0.0)),
                "rad": float(np.abs(state.q[x:]).max(initial=0.0)),
                "rad/s": float(np.abs(state.v[x:]).max(initial=0.0)),
            }
        return motion_scales(self.scene, measured)

    def per_dof(self, values: dict[str, float]) -> np.ndarray:
        """A value per unit (:data:`UNITS`) as one per entry of the free state (2 nq,): x and
        y in m, rz in rad, then their rates."""
        x, r = self.nx + self.ny, self.nrz
        return np.concatenate(
            [
                np.full(x, values["m"]),
                np.full(r, values["rad"]),
                np.full(x, values["m/s"]),
                np.full(r, values["rad/s"]),
            ]
        )

    def state_layout(self) -> str:
        """What orders a state of this lattice (:class:`evs.models.state.State`): its size,
        dofs, boundaries and driven ends, and its free dofs (x, y, rz of the free squares, row
        by row, then their rates)."""
        ph = self.scene.physics
        ends = "columns 0 and the last" if self.scene.right_driven else "column 0"
        return (
            f"lattice {self.rows}x{self.cols}, dofs {', '.join(ph.dofs)}, lateral {ph.lateral}, "
            f"right {ph.right}, driven {ends}: free {self.nx} x, {self.ny} y, {self.nrz} rz"
        )

    def full_records(
        self, t: np.ndarray, states: np.ndarray, *, velocities: bool = True
    ) -> tuple[np.ndarray, np.ndarray | None]:
        """:meth:`_full` at every record at once: the positions (X, Y, RZ) and, with
        ``velocities``, the velocities (VX, VY, VRZ) of all squares, each (3, nt, n) (else
        None), from the free states (nt, 2 nq) and the drives evaluated at all the times
        ``t`` (nt,) in one call each."""
        t = np.asarray(t, dtype=float)
        nx, ny, nq = self.nx, self.ny, self.nq
        if states.shape != (len(t), 2 * nq):
            raise ValueError(f"states has shape {states.shape}: expected ({len(t)}, {2 * nq})")
        pos = np.zeros((3, len(t), self.n))
        vel = np.zeros((3, len(t), self.n)) if velocities else None
        lat = self._lat  # the free squares of each kind as indices (sx, sy, srz)
        cuts = ((lat.sx, 0, nx), (lat.sy, nx, nx + ny), (lat.srz, nx + ny, nq))
        for k, (free, lo, hi) in enumerate(cuts):
            pos[k][:, free] = states[:, lo:hi]
            if vel is not None:
                vel[k][:, free] = states[:, nq + lo : nq + hi]
        sign = self.sign.ravel()
        for drive, d in self._drives():
            u, v, _ = drive.displacement(t)
            th, om, _ = drive.rotation(t)
            pos[0][:, d] = np.broadcast_to(u, t.shape)[:, None]
            pos[2][:, d] = sign[d] * np.broadcast_to(th, t.shape)[:, None]
            if vel is not None:
                vel[0][:, d] = np.broadcast_to(v, t.shape)[:, None]
                vel[2][:, d] = sign[d] * np.broadcast_to(om, t.shape)[:, None]
        return pos, vel

    def energies(self, pos: np.ndarray, vel: np.ndarray) -> np.ndarray:
        """:meth:`energy` at every record: kinetic plus potential energy, J, (nt,), of the
        squares' positions and velocities (3, nt, n) (:meth:`full_records`), taken
        :data:`ENERGY_CHUNK` values at a time (a large lattice's hinge gaps are not all held
        at once)."""
        nt = pos.shape[1]
        out = np.empty(nt)
        step = max(1, ENERGY_CHUNK // max(self.n, 1))
        for k in range(0, nt, step):
            X, Y, RZ = pos[:, k : k + step]
            VX, VY, VRZ = vel[:, k : k + step]
            kin = 0.5 * (self.mass * (VX**2 + VY**2)).sum(axis=-1)
            kin = kin + 0.5 * (self.inertia * VRZ**2).sum(axis=-1)
            out[k : k + step] = kin + self.potentials(X, Y, RZ)
        return out


def simulate(scene: Scene, **kwargs) -> Trajectory:
    """``LatticeODE(scene).simulate(**kwargs)``."""
    return LatticeODE(scene).simulate(**kwargs)


# ---- the lattice ODE's row in the table of models (evs.models.registry) --------------------
# Its cost laws (CostLaws: seconds = a + b n, (a, b), n the squares), fitted to
# benchmarks/results/model_cost.json (benchmarks/model_cost.py: medians of 5 on this 2-core
# machine, one BLAS thread; each law the line through the smallest and the largest size
# measured, 240 and 400000 squares, the 200x2000 lattice): the compiled RK4 0.022 and 66 ms a
# step, a DOP853 evaluation 0.031 and 35 ms (0.18 ms at 3840), with 91 evaluations per unit T
# for the sample's drive.
LATTICE_RK4 = (0.0, 1.66e-07)  # per step of the compiled RK4
LATTICE_EVALUATION = (1.44e-05, 8.84e-08)  # per right-hand side evaluation of a solve_ivp method
LATTICE_RECORD = (1.3e-05, 1.15e-07)
LATTICE_EVALUATIONS_PER_T = {"DOP853": 90.7, "RK45": 317.0, "RK23": 3490.0}


def _run(scene: Scene, s, progress: bool | None, initial_state: State | None) -> Trajectory:
    """The row's ``run``: :meth:`LatticeODE.simulate` with the settings ``s`` (its build, the
    drive-free arrays and numba's compile, in ``meta["build_s"]``)."""
    t0 = time.perf_counter()
    ode = LatticeODE(scene)
    build_s = time.perf_counter() - t0
    kw: dict = {"method": s.method or DEFAULT_METHOD, "rhs": s.rhs or "numba"}
    if s.method == "RK4":  # records on the scene's grid itself
        kw["timestep"] = s.timestep
        kw["check_timestep"] = s.check_timestep
    elif s.rtol is not None and s.atol is None:  # atol from rtol and the state's scale
        kw["rtol"] = s.rtol
        kw["atol"] = {u: s.rtol * x for u, x in ode.state_scales(initial_state).items()}
    else:
        kw["rtol"] = s.rtol if s.rtol is not None else RTOL
        kw["atol"] = s.atol if s.atol is not None else ATOL
    traj = ode.simulate(**kw, initial_state=initial_state)
    traj.meta["build_s"] = build_s + float(traj.meta.get("compile_s", 0.0))
    return traj


def _estimate(scene: Scene, settings) -> Cost:
    """The row's ``estimate`` (:func:`evs.models.model.run_cost`): the records, the solver's
    state (at most 6 values a square) at each record twice (solve_ivp's list and its array;
    the RK4's records), the RK4's drive at every stage time, a solve_ivp method's stages (16
    states) and an implicit method's dense Jacobian and its factors (32 bytes an entry)."""
    n, nrec = scene.rows * scene.columns, records(scene)
    laws = MODEL.laws
    state = 2 * len(scene.physics.dofs) * n  # values, at most
    values = 8.0 * nrec * (record_values(scene) + state)
    method = settings.method or DEFAULT_METHOD
    if method in FIXED_STEP:
        sub = grid_timestep(settings.timestep, 1.0 / scene.run.record_rate_hz)[1]
        steps = (nrec - 1) * sub
        drive = 8.0 * 5 * (2 * steps + 1)  # the stage times and the drives' 4 values
        stepping = steps * CostLaws.seconds(laws.step["RK4"], n)
        total = values + drive
        return run_cost(scene, "lattice", laws, stepping, stepping, total, total)
    values_ivp = values + 8.0 * nrec * state  # solve_ivp's list of states, then its array
    work = 8.0 * 16 * state
    if method in ("LSODA", "Radau", "BDF"):
        work += 32.0 * state**2
    T = scene.run.duration / scene.params.time_scale
    stepping = None
    if method in laws.evaluations_per_T:
        evals = laws.evaluations_per_T[method] * T
        stepping = evals * CostLaws.seconds(laws.step["evaluation"], n)
    return run_cost(scene, "lattice", laws, stepping, stepping or 0.0, values_ivp + work, values)


MODEL = Model(
    "lattice",
    (*METHODS, *FIXED_STEP),
    frozenset({"method", "timestep", "rtol", "atol", "rhs"}),
    _run,
    "the same vertex-spring lattice in numpy/numba (the engine's reference)",
    __name__,
    default_method=DEFAULT_METHOD,
    method_options={"timestep": FIXED_STEP, "rtol": METHODS, "atol": METHODS},
    needs_timestep=FIXED_STEP,
    refusal=runs_everything,  # every scene (k_s_over_k, periodic, energy included)
    check=check_record_grid,
    estimate=_estimate,
    laws=CostLaws(
        step={"RK4": LATTICE_RK4, "evaluation": LATTICE_EVALUATION},
        record=LATTICE_RECORD,
        evaluations_per_T=LATTICE_EVALUATIONS_PER_T,
    ),
)
