"""The vertex-spring lattice in numpy: the engine's independent reference (no MuJoCo).

The same energy as the MJCF, written directly:

    V = sum_h w_h [ k/2 |g_h|^2 + k_theta/2 (rz_b - rz_a)^2 ],
    g_h = (c_b + d_b + R(rz_b) r_b) - (c_a + d_a + R(rz_a) r_a),

with ``c`` the rest centres, ``d`` the displacements, ``r`` the rest vertex vectors of the two
vertices of hinge ``h`` and ``w_h`` its weight (2 for the mirrored chain's vertical hinges). The
forces are ``-k w g`` on vertex b and ``+k w g`` on vertex a, and their torques ``R r x F``; all of
it is vectorised over hinges (``np.bincount`` gathers per square). Column 0 follows the drive
exactly: its x and rz (and their rates) are known functions of time; its y is 0.
"""

from __future__ import annotations

import time

import numpy as np
from scipy.integrate import solve_ivp

from mjcf_gen.scene import Scene
from models.drives import from_spec
from models.trajectory import Trajectory, versions

METHODS = ("RK45", "DOP853", "LSODA", "Radau", "BDF", "RK23")


class LatticeODE:
    """The scene's lattice as a first-order ODE in its free dofs."""

    def __init__(self, scene: Scene):
        self.scene = scene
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
        self.rest_gap = (c[self.b_idx] + self.rb) - (c[self.a_idx] + self.ra)  # ~1e-18 m
        self.kw = p.k * w
        self.ktw = p.k_theta * w
        self.n = self.rows * self.cols
        self.drive = from_spec(scene.drive, p)
        # free dofs per kind, flat over squares: column 0 is driven (x prescribed, y held, rz
        # prescribed or held); a fixed right end holds the last column
        shape = (self.rows, self.cols)
        fx = np.ones(shape, bool)
        fx[:, 0] = False
        if scene.physics.right == "fixed":
            fx[:, -1] = False
        fy = np.zeros(shape, bool)
        if self.has_y:
            fy[:, 1:] = True
        frz = np.ones(shape, bool)
        frz[:, 0] = False
        if scene.physics.right == "fixed":  # clamped: x, y and rz held
            fy[:, -1] = False
            frz[:, -1] = False
        self.fx, self.fy, self.frz = fx.ravel(), fy.ravel(), frz.ravel()
        self.nx, self.ny, self.nrz = int(fx.sum()), int(fy.sum()), int(frz.sum())
        self.nq = self.nx + self.ny + self.nrz
        f = scene.mass_factors().ravel()
        self.mass, self.inertia = p.m * f, p.J * f  # (rows*cols,) kg, kg m^2
        self.driven = np.zeros(shape, bool)
        self.driven[:, 0] = True
        self.driven = self.driven.ravel()

    # ---- mechanics -------------------------------------------------------------------------
    def _gaps(self, X: np.ndarray, Y: np.ndarray, RZ: np.ndarray):
        """Hinge gaps (gx, gy) and the current vertex vectors (rax, ray, rbx, rby), each (nh,).

        Written component by component: on 434 hinges numpy's per-call overhead, not
        arithmetic, is the cost, so fewer and simpler calls are what makes it fast."""
        a, b = self.a_idx, self.b_idx
        c, s = np.cos(RZ), np.sin(RZ)
        ca, sa, cb, sb = c[a], s[a], c[b], s[b]
        rax = ca * self.ra[:, 0] - sa * self.ra[:, 1]
        ray = sa * self.ra[:, 0] + ca * self.ra[:, 1]
        rbx = cb * self.rb[:, 0] - sb * self.rb[:, 1]
        rby = sb * self.rb[:, 0] + cb * self.rb[:, 1]
        gx = self.rest_gap[:, 0] + (X[b] - X[a]) + (rbx - self.rb[:, 0]) - (rax - self.ra[:, 0])
        gy = self.rest_gap[:, 1] + (Y[b] - Y[a]) + (rby - self.rb[:, 1]) - (ray - self.ra[:, 1])
        return gx, gy, rax, ray, rbx, rby

    def forces(self, X: np.ndarray, Y: np.ndarray, RZ: np.ndarray):
        """Spring forces and torques on every square: (Fx, Fy, Tz), each (rows*cols,) N, N m.

        Args:
            X, Y: (rows*cols,) m, centre displacements. RZ: (rows*cols,) rad, rotations.
        """
        a, b, n = self.a_idx, self.b_idx, self.n
        gx, gy, rax, ray, rbx, rby = self._gaps(X, Y, RZ)
        fx, fy = self.kw * gx, self.kw * gy  # force on vertex a; minus that on vertex b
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
        return float(0.5 * (self.kw * (gx**2 + gy**2)).sum() + 0.5 * (self.ktw * dth**2).sum())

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
        u, v, _ = self.drive.displacement(t)
        th, om, _ = self.drive.rotation(t)
        d = self.driven
        X[d], VX[d] = u, v
        RZ[d], VRZ[d] = self.sign.ravel()[d] * th, self.sign.ravel()[d] * om
        return X, Y, RZ, VX, VY, VRZ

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

    def simulate(
        self,
        *,
        method: str = "DOP853",
        rtol: float = 1e-10,
        atol: float = 1e-14,
        t_eval: np.ndarray | None = None,
        y0: np.ndarray | None = None,
    ) -> Trajectory:
        """Integrate the scene with ``solve_ivp`` and record at the scene's rate.

        Args:
            method, rtol, atol: passed to ``solve_ivp``; atol in the state's SI units (m, rad,
                m/s, rad/s), so 1e-14 is far below the ~1e-3 m pulse.
            t_eval: (nt,) s; default every record period from 0 to the duration.
            y0: initial free state (default at rest).
        """
        if method not in METHODS:
            raise ValueError(f"unknown method {method!r}: allowed {', '.join(METHODS)}")
        run = self.scene.run
        if t_eval is None:
            nrec = int(np.floor(run.duration * run.record_rate_hz + 1e-9))
            t_eval = np.arange(nrec + 1) / run.record_rate_hz
        if y0 is None:
            y0 = np.zeros(2 * self.nq)
        wall = time.perf_counter()
        sol = solve_ivp(
            self.rhs,
            (0.0, float(t_eval[-1])),
            y0,
            method=method,
            t_eval=t_eval,
            rtol=rtol,
            atol=atol,
        )
        wall = time.perf_counter() - wall
        if not sol.success:
            raise RuntimeError(
                f"solve_ivp ({method}) failed at t = {sol.t[-1]:.6g} s: {sol.message}"
            )
        shape = (len(sol.t), self.rows, self.cols)
        U, V, TH = np.zeros(shape), np.zeros(shape), np.zeros(shape)
        E = np.zeros(len(sol.t)) if "energy" in run.fields else None
        for k, t in enumerate(sol.t):
            X, Y, RZ, *_ = self._full(t, sol.y[:, k])
            U[k], V[k] = X.reshape(self.rows, self.cols), Y.reshape(self.rows, self.cols)
            TH[k] = self.sign * RZ.reshape(self.rows, self.cols)
            if E is not None:
                E[k] = self.energy(t, sol.y[:, k])
        meta = {
            "model": "lattice",
            "scene": self.scene.as_dict(),
            "method": method,
            "rtol": rtol,
            "atol": atol,
            "nfev": int(sol.nfev),
            "wall_s": wall,
            "versions": versions(),
        }
        return Trajectory(t=sol.t, u=U, v=V, theta=TH, energy=E, meta=meta)


def simulate(scene: Scene, **kwargs) -> Trajectory:
    """``LatticeODE(scene).simulate(**kwargs)``."""
    return LatticeODE(scene).simulate(**kwargs)
