"""The chain model (S8) of Deng et al. (2017), in normalised units, in three variants.

A row of ``n`` squares with displacement ``U_j`` (units of ``a``) and rotation ``theta_j``
(paper's alternating convention), in time ``T = t sqrt(k/m)``. Rows above and below are tied as
in (S2) and nothing moves in y, so each square has one vertical hinge of its own (half of the two
it shares), on which both squares carry the same ``theta``.

The model is written as sums over hinges, so that boundaries need no ghost squares:

- horizontal hinge ``h`` between squares ``L[h]`` and ``R[h] = L[h] + 1`` (and ``(n-1, 0)`` for a
  ring): stretch ``dx = U_R - U_L - (C_R + C_L - 2 cos theta0) / (2 cos theta0)``, shear
  ``dy = (S_R - S_L) / (2 cos theta0)``, relative rotation ``dtheta = theta_L + theta_R``, where
  ``C = cos(theta0 + theta)``, ``S = sin(theta0 + theta)``;
- vertical hinge of square ``j``: ``dy = -(C_j - cos theta0) / cos theta0``, ``dtheta = 2 theta_j``.

Potential (normalised by ``k a^2``)::

    V = sum_h 1/2 (dx^2 + dy^2) + K/(8 cos^2 theta0) dtheta^2

and kinetic energy ``1/2 U'^2 + theta'^2 / (8 cos^2 theta0 alpha^2)``.

Variants (:data:`VARIANTS`, docs/physics.md E2, E3):

- ``energy``: Lagrange's equations of ``V``; conservative. This is what a spring network (and
  MuJoCo) realises.
- ``printed``: (S8) as printed. It adds to the U equation the term
  ``-K/(2 cos theta0) (theta_{j+1} - theta_{j-1}) sin(theta_j + theta0)``, which comes from the
  force ``k_theta dtheta / l^2 (e_z x r_p)`` in (S6); per hinge it is ``-K S_L dtheta/(2 cos)``
  on the left square and ``+K S_R dtheta/(2 cos)`` on the right one, so it breaks Newton's third
  law and derives from no potential.
- ``eq1``: the sign of that term as printed in the main text's Eq. (1). It shows E2: its
  linearisation disagrees with (S29).

A new hinge law goes in :meth:`Chain._energy_hinges` (V and its forces, which the ``printed``
variant reuses); the ``printed`` variant's own term is :meth:`Chain._printed_hinges`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.integrate import solve_ivp

from evs.mjcf_gen.params import Normalized
from evs.models.drives import Drive
from evs.models.trajectory import model_meta

# solve_ivp's defaults for the chain (its state is normalised: U in a, theta in rad)
DEFAULT_METHOD = "DOP853"
RTOL, ATOL = 1e-10, 1e-12
# The chain's variants, its force laws (docs/physics.md E2, E3), each with the sign of the
# non-conservative k_theta term in the U equation: the energy variant has none; printed and
# eq1 add Chain._printed_hinges with this sign. Their continuum limits are
# evs.models.continuum.SOLITON_VARIANTS.
VARIANTS: dict[str, float] = {"energy": 0.0, "printed": 1.0, "eq1": -1.0}
# the two the project compares throughout (E3), (S8) as printed first as in the paper's
# figures: eq1 only shows E2 (its linearisation disagrees with (S29))
COMPARED = ("printed", "energy")


def check_variant(variant: str) -> str:
    """Return ``variant`` if it is one of the chain's :data:`VARIANTS`.

    Raises:
        ValueError: it is not (the message lists them).
    """
    if variant not in VARIANTS:
        raise ValueError(f"unknown chain variant {variant!r}: allowed {', '.join(VARIANTS)}")
    return variant


METHODS = ("RK45", "DOP853", "LSODA", "Radau", "BDF", "RK23")


@dataclass(frozen=True)
class Chain:
    """A chain of ``n`` squares, (S8), with hinge lists for an open chain or a ring.

    Attributes:
        n: number of squares, the driven one (index 0) included.
        norm: dimensionless parameters.
        variant: one of :data:`VARIANTS`: ``energy``, ``printed`` or ``eq1``.
        periodic: add the hinge ``(n-1, 0)`` (a ring; n must be even so signs alternate).
    """

    n: int
    norm: Normalized
    variant: str = "energy"
    periodic: bool = False
    left: np.ndarray = field(init=False, repr=False)
    right: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        if not (isinstance(self.n, int | np.integer) and self.n >= 2):
            raise ValueError(f"n = {self.n!r} squares is out of range: allowed integer >= 2")
        if self.periodic and self.n % 2:
            raise ValueError(f"n = {self.n} is odd: a ring needs an even number of squares")
        check_variant(self.variant)
        left = np.arange(self.n - 1)
        right = left + 1
        if self.periodic:
            left, right = np.append(left, self.n - 1), np.append(right, 0)
        object.__setattr__(self, "left", left)
        object.__setattr__(self, "right", right)

    # ---- building blocks -------------------------------------------------------------------
    @property
    def inv_theta_mass(self) -> float:
        """Inverse rotational mass ``4 cos^2(theta0) alpha^2``.

        ``theta'' = inv_theta_mass * (-dV/dtheta)`` with V normalised by ``k a^2``.
        """
        return 4.0 * np.cos(self.norm.theta0) ** 2 * self.norm.alpha**2

    def _hinge_terms(self, U: np.ndarray, th: np.ndarray):
        """The hinges' kinematics (module docstring), shared by every variant: ``c0 =
        cos theta0``, ``C``, ``S`` (..., n) and, per horizontal hinge, ``dx``, ``dy``,
        ``dtheta`` (..., nh)."""
        c0 = np.cos(self.norm.theta0)
        C = np.cos(self.norm.theta0 + th)
        S = np.sin(self.norm.theta0 + th)
        L, R = self.left, self.right
        dx = U[..., R] - U[..., L] - (C[..., R] + C[..., L] - 2.0 * c0) / (2.0 * c0)
        dy = (S[..., R] - S[..., L]) / (2.0 * c0)
        dth = th[..., L] + th[..., R]
        return c0, C, S, dx, dy, dth

    # ---- the hinge laws: one function per variant --------------------------------------------
    def _energy_hinges(
        self, U: np.ndarray, th: np.ndarray, terms: tuple | None = None, *, potential: bool = False
    ):
        """The ``energy`` variant's hinge law: the potential (normalised by ``k a^2``)

            V = sum_h [1/2 (dx^2 + dy^2) + K/(8 c0^2) dtheta^2]
              + sum_j [1/2 ((C_j - c0)/c0)^2 + K/(8 c0^2) (2 theta_j)^2],

        horizontal hinges first, then the vertical hinge of each square, and (S8) as Lagrange's
        equations of it. ``terms``: :meth:`_hinge_terms` of ``(U, th)`` if already computed.

        Returns:
            ``(-dV/dU, -dV/dtheta)``, each (..., n); with ``potential``, ``V`` (...) instead.
        """
        K = self.norm.K
        c0, C, S, dx, dy, dth = self._hinge_terms(U, th) if terms is None else terms
        if potential:
            tors = K / (8.0 * c0**2)
            horizontal = 0.5 * (dx**2 + dy**2) + tors * dth**2
            vertical = 0.5 * ((C - c0) / c0) ** 2 + tors * (2.0 * th) ** 2
            return horizontal.sum(axis=-1) + vertical.sum(axis=-1)
        L, R = self.left, self.right
        FU = np.zeros(np.broadcast_shapes(U.shape, th.shape))
        G = np.zeros_like(FU)  # generalised torque -dV/dtheta
        # linear springs: dV/dU_R = dx, dV/dU_L = -dx
        _scatter(FU, L, dx)
        _scatter(FU, R, -dx)
        # d(dx)/dtheta = S/(2 c0) at both ends; d(dy)/dtheta = +C_R/(2c0), -C_L/(2c0)
        _scatter(G, L, -dx * S[..., L] / (2 * c0) + dy * C[..., L] / (2 * c0))
        _scatter(G, R, -dx * S[..., R] / (2 * c0) - dy * C[..., R] / (2 * c0))
        tors = K / (4.0 * c0**2) * dth
        _scatter(G, L, -tors)
        _scatter(G, R, -tors)
        # vertical hinge of each square
        G += (C - c0) * S / c0**2 - K * th / c0**2
        return FU, G

    def _printed_hinges(self, U: np.ndarray, th: np.ndarray, sign: float = 1.0):
        """The ``printed`` variant's hinge law, (S8) as printed: the ``energy`` variant's
        forces plus, in the U equation, the non-conservative term of the torsional force,

            -sign K/(2 c0) (theta_{j+1} - theta_{j-1}) sin(theta_j + theta0),

        per hinge ``-sign K S_L dtheta/(2 c0)`` on the left square and ``+sign K S_R
        dtheta/(2 c0)`` on the right one; ``sign = -1`` is Eq. (1)'s ``eq1``.

        Returns:
            ``(FU, G)``, the generalised forces on U and theta, each (..., n).
        """
        terms = self._hinge_terms(U, th)
        FU, G = self._energy_hinges(U, th, terms)
        K = self.norm.K
        c0, _, S, _, _, dth = terms
        f = sign * K / (2.0 * c0) * dth
        _scatter(FU, self.left, -f * S[..., self.left])
        _scatter(FU, self.right, f * S[..., self.right])
        return FU, G

    def potential(self, U: np.ndarray, th: np.ndarray) -> np.ndarray:
        """Potential energy ``V / (k a^2)`` of the ``energy`` variant
        (:meth:`_energy_hinges`).

        Args:
            U: (..., n) displacements in units of a.
            th: (..., n) rotations, rad, paper convention.
        """
        return self._energy_hinges(U, th, potential=True)

    def energy_density(
        self, U: np.ndarray, th: np.ndarray, V: np.ndarray, omega: np.ndarray
    ) -> np.ndarray:
        """The ``energy`` variant's energy / (k a^2) per square, (..., n): each square's
        kinetic energy and vertical hinge (:meth:`_energy_hinges`), and half of each horizontal
        hinge it has. Summed over the squares it is :meth:`potential` + :meth:`kinetic`."""
        K = self.norm.K
        c0, C, _, dx, dy, dth = self._hinge_terms(U, th)
        tors = K / (8.0 * c0**2)
        horizontal = 0.5 * (dx**2 + dy**2) + tors * dth**2
        e = 0.5 * ((C - c0) / c0) ** 2 + tors * (2.0 * th) ** 2
        e = e + 0.5 * V**2 + 0.5 * omega**2 / self.inv_theta_mass
        _scatter(e, self.left, 0.5 * horizontal)
        _scatter(e, self.right, 0.5 * horizontal)
        return e

    def kinetic(self, V: np.ndarray, omega: np.ndarray) -> np.ndarray:
        """Kinetic energy / (k a^2) for velocities ``V = U'`` and ``omega = theta'``: (..., n)."""
        return 0.5 * (V**2).sum(axis=-1) + 0.5 * (omega**2).sum(axis=-1) / self.inv_theta_mass

    def accelerations(self, U: np.ndarray, th: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Accelerations ``(U'', theta'')`` of (S8) for every square, as sums over hinges:
        the variant's hinge law (:meth:`_energy_hinges`, :meth:`_printed_hinges`).

        Args:
            U: (..., n) displacements in units of a.
            th: (..., n) rotations, rad.

        Returns:
            ``(U'', theta'')``, each (..., n). Entries of prescribed squares are to be ignored.
        """
        extra = VARIANTS[self.variant]
        if extra:
            FU, G = self._printed_hinges(U, th, extra)
        else:
            FU, G = self._energy_hinges(U, th)
        return FU, self.inv_theta_mass * G

    # ---- integration -----------------------------------------------------------------------
    def rhs(
        self, drive: Drive | None, drive_right: Drive | None = None
    ) -> Callable[[float, np.ndarray], np.ndarray]:
        """First-order right-hand side ``y' = f(T, y)`` with ``y = (U, theta, U', theta')`` of the
        free squares (all of them if ``drive`` and ``drive_right`` are None, else squares 1..n-1,
        or 1..n-2 with ``drive_right``, which prescribes square n-1)."""
        n = self.n
        if drive_right is not None:
            if drive is None:
                raise ValueError("drive_right needs a drive of square 0 too (a Drive() holds it)")
            nf = n - 2

            def f_both(T: float, y: np.ndarray) -> np.ndarray:
                U = np.empty(n)
                th = np.empty(n)
                U[0] = drive.displacement(T)[0]
                th[0] = drive.rotation(T)[0]
                U[-1] = drive_right.displacement(T)[0]
                th[-1] = drive_right.rotation(T)[0]
                U[1:-1], th[1:-1] = y[:nf], y[nf : 2 * nf]
                aU, ath = self.accelerations(U, th)
                return np.concatenate([y[2 * nf :], aU[1:-1], ath[1:-1]])

            return f_both
        if drive is None:
            nf = n

            def f(T: float, y: np.ndarray) -> np.ndarray:
                U, th, V, om = y[:n], y[n : 2 * n], y[2 * n : 3 * n], y[3 * n :]
                aU, ath = self.accelerations(U, th)
                return np.concatenate([V, om, aU, ath])

            return f
        nf = n - 1

        def f_driven(T: float, y: np.ndarray) -> np.ndarray:
            U = np.empty(n)
            th = np.empty(n)
            U[0] = drive.displacement(T)[0]
            th[0] = drive.rotation(T)[0]
            U[1:], th[1:] = y[:nf], y[nf : 2 * nf]
            aU, ath = self.accelerations(U, th)
            return np.concatenate([y[2 * nf :], aU[1:], ath[1:]])

        return f_driven

    def simulate(
        self,
        T_end: float,
        *,
        drive: Drive | None = None,
        drive_right: Drive | None = None,
        U0: np.ndarray | None = None,
        theta0: np.ndarray | None = None,
        V0: np.ndarray | None = None,
        omega0: np.ndarray | None = None,
        T_eval: np.ndarray | None = None,
        method: str = DEFAULT_METHOD,
        rtol: float = RTOL,
        atol: float = ATOL,
        max_step: float = np.inf,
        T0: float = 0.0,
    ) -> ChainSolution:
        """Integrate (S8) from ``T0`` (default 0) to ``T_end`` with
        ``scipy.integrate.solve_ivp``.

        Args:
            T_end: normalised end time, > 0.
            drive: prescribes square 0 (``drive.displacement`` in units of a and
                ``drive.rotation`` in rad, both in normalised time); None leaves it free.
            drive_right: prescribes square n-1 likewise (already pointing toward -x:
                ``evs.models.drives.Mirrored``); needs ``drive``.
            U0, theta0, V0, omega0: (n,) the state at ``T0`` (default at rest); entries of a
                driven square are replaced by the drive.
            T_eval: (nt,) output times in [T0, T_end]; default 201 equally spaced.
            method, rtol, atol, max_step: passed to ``solve_ivp`` (atol a number, or one per
                entry of the free state).
            T0: the start, normalised time.
        """
        if not (np.isfinite(T_end) and T_end > 0):
            raise ValueError(f"T_end = {T_end!r} is out of range: allowed T_end > 0")
        if not (np.isfinite(T0) and 0 <= T0 <= T_end):
            raise ValueError(f"T0 = {T0!r} is out of range: allowed 0 <= T0 <= T_end = {T_end!r}")
        if method not in METHODS:
            raise ValueError(f"unknown method {method!r}: allowed {', '.join(METHODS)}")
        for name, tol in (("rtol", rtol), ("atol", atol)):
            if not np.all(np.asarray(tol) > 0):
                raise ValueError(f"{name} = {tol!r} is out of range: allowed {name} > 0")
        n = self.n
        first = 0 if drive is None else 1
        stop = n - 1 if drive_right is not None else n
        y0 = self.initial_state(U0, theta0, V0, omega0, first=first, stop=stop)
        if T_eval is None:
            T_eval = np.linspace(T0, T_end, 201)
        sol = solve_ivp(
            self.rhs(drive, drive_right),
            (T0, T_end),
            y0,
            method=method,
            t_eval=T_eval,
            rtol=rtol,
            atol=atol,
            max_step=max_step,
        )
        if not sol.success:
            raise RuntimeError(f"solve_ivp ({method}) failed at T = {sol.t[-1]:.6g}: {sol.message}")
        return self.solution(
            sol.t,
            sol.y.T,
            drive=drive,
            drive_right=drive_right,
            method=method,
            rtol=rtol,
            atol=atol,
            nfev=int(sol.nfev),
        )

    def initial_state(
        self,
        U0: np.ndarray | None = None,
        theta0: np.ndarray | None = None,
        V0: np.ndarray | None = None,
        omega0: np.ndarray | None = None,
        *,
        first: int = 0,
        stop: int | None = None,
    ) -> np.ndarray:
        """The first-order state ``y = (U, theta, U', theta')`` of squares ``first .. stop - 1``
        (the free ones: :meth:`rhs`) from (n,) arrays, each at rest where None.

        Raises:
            ValueError: an array not of shape (n,).
        """
        n = self.n
        stop = n if stop is None else stop
        state = [
            np.zeros(n) if x is None else np.asarray(x, float) for x in (U0, theta0, V0, omega0)
        ]
        for name, x in zip(("U0", "theta0", "V0", "omega0"), state, strict=True):
            if x.shape != (n,):
                raise ValueError(f"{name} has shape {x.shape}: expected ({n},)")
        return np.concatenate([x[first:stop] for x in state])

    def solution(
        self,
        T: np.ndarray,
        Y: np.ndarray,
        *,
        drive: Drive | None,
        drive_right: Drive | None,
        method: str,
        **settings: Any,
    ) -> ChainSolution:
        """The :class:`ChainSolution` of free-square states ``Y`` (nt, 4 nf) at times ``T``
        (nt,), as :meth:`rhs` orders them: the driven squares filled in from their drives, the
        energy (``energy`` variant) and the meta (``settings``: the integrator's, e.g. rtol,
        atol, nfev or timestep, steps)."""
        n = self.n
        first = 0 if drive is None else 1
        stop = n - 1 if drive_right is not None else n
        nf = stop - first
        U, th, V, om = (np.empty((len(T), n)) for _ in range(4))
        U[:, first:stop], th[:, first:stop] = Y[:, :nf], Y[:, nf : 2 * nf]
        V[:, first:stop], om[:, first:stop] = Y[:, 2 * nf : 3 * nf], Y[:, 3 * nf :]
        if drive is not None:
            U[:, 0], V[:, 0], _ = drive.displacement(T)
            th[:, 0], om[:, 0], _ = drive.rotation(T)
        if drive_right is not None:
            U[:, -1], V[:, -1], _ = drive_right.displacement(T)
            th[:, -1], om[:, -1], _ = drive_right.rotation(T)
        energy = None
        if self.variant == "energy":
            energy = self.potential(U, th) + self.kinetic(V, om)
        meta = model_meta(
            "chain",
            method,
            variant=self.variant,
            **settings,
            n=n,
            theta0=self.norm.theta0,
            K=self.norm.K,
            alpha=self.norm.alpha,
            periodic=self.periodic,
        )
        return ChainSolution(T=T, U=U, theta=th, V=V, omega=om, energy=energy, meta=meta)


@dataclass(frozen=True)
class ChainSolution:
    """Output of :meth:`Chain.simulate`, normalised units.

    Attributes:
        T: (nt,) normalised time.
        U, theta, V, omega: (nt, n) displacement (a), rotation (rad), and their T-derivatives.
        energy: (nt,) total energy / (k a^2), ``energy`` variant only (else None). With a drive it
            changes by the work the drive does.
        meta: solver settings and parameters.
    """

    T: np.ndarray
    U: np.ndarray
    theta: np.ndarray
    V: np.ndarray
    omega: np.ndarray
    energy: np.ndarray | None
    meta: dict[str, Any]


def _scatter(out: np.ndarray, idx: np.ndarray, values: np.ndarray) -> None:
    """``out[..., idx] += values``. Each of ``left`` and ``right`` holds every square at most
    once, so plain fancy indexing accumulates correctly (and is much faster than ``np.add.at``)."""
    out[..., idx] += values
