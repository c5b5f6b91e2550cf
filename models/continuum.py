"""The continuum sech^2 vector soliton, (9)-(11) and (S13)-(S27), for both chain variants.

Derivation with a coupling factor ``f`` (docs/physics.md E3; f = 1 - K for ``printed``, f = 1 for
``energy``). The long-wave limit of the chain is (S13) with the U equation
``U_TT = U_XX + f tan(theta0) theta_X``. With ``zeta = X - c T`` and zero integration
constant, (S17) becomes ``U' = -g theta`` with ``g = f tan(theta0) / (1 - c^2)``, and (S18)
``theta'' + P theta + Q theta^2 = 0`` with, writing ``D = 2c^2 - 2 + f``,

    P = 4 alpha^2 beta / (1 - c^2) [D sin^2 theta0 - 2 (1 - c^2) K]
    Q = 2 alpha^2 beta / (1 - c^2) D sin(2 theta0)
    beta = 1 / (alpha^2 (cos 2theta0 - K) - c^2)                                        (S16)

(f = 1 - K gives D = 2c^2 - 1 - K, i.e. (S19)). ``theta = A sech^2(zeta/W)`` solves it when
``P = -4/W^2`` and ``A Q = 6/W^2`` (S23), hence

    c^2 = [6K + (2 - f)(3 sin^2 theta0 + A sin 2theta0)] / [6K + 6 sin^2 theta0 + 2A sin 2theta0]
    W^2 = (1 - c^2)(alpha^2 (cos 2theta0 - K) - c^2) / (alpha^2 [2(1 - c^2) K - D sin^2 theta0])

which is (S24) for f = 1 - K. Then ``U = g A W (1 - tanh(zeta/W))`` (11), ``U^max = 2 g A W`` and
``V^max = c g A`` (S26), ``U^max / V^max = 2W/c`` (S27).

All ``*_of`` functions are vectorised over numpy arrays (for the contour maps of Fig. 3, S5).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.optimize import brentq

from evs.mjcf_gen.params import Normalized

ArrayLike = float | np.ndarray

# The continuum soliton's variants, each the long-wave limit of a chain force law
# (evs.models.chain.VARIANTS), by its coupling f = 1 - s K in the U equation, s the sign of the
# non-conservative k_theta term (docs/physics.md E2, E3): energy f = 1 (the energy-consistent
# chain), printed f = 1 - K ((S13) as printed), eq1 f = 1 + K (the sign of Eq. (1), E2).
SOLITON_VARIANTS: dict[str, float] = {"energy": 0.0, "printed": 1.0, "eq1": -1.0}


def check_variant(variant: str) -> str:
    """Return ``variant`` if it is one of :data:`SOLITON_VARIANTS`.

    Raises:
        ValueError: it is not (the message lists them).
    """
    if variant not in SOLITON_VARIANTS:
        allowed = ", ".join(SOLITON_VARIANTS)
        raise ValueError(f"unknown soliton variant {variant!r}: allowed {allowed}")
    return variant


def coupling(variant: str, K: ArrayLike) -> ArrayLike:
    """Coupling factor f of the U equation: ``1 - s K`` (:data:`SOLITON_VARIANTS`): ``1 - K``
    (printed (S13)), ``1`` (energy), ``1 + K`` (eq1).

    Raises:
        ValueError: an unknown variant.
    """
    s = SOLITON_VARIANTS[check_variant(variant)]
    K = np.asarray(K, dtype=float)
    return np.ones_like(K) if s == 0.0 else 1.0 - s * K


def amplitude_limit(theta0: float) -> float:
    """Largest amplitude before neighbouring squares touch, ``pi/4 - theta0`` (SM after (S25))."""
    return math.pi / 4 - theta0


def speed_of(A: ArrayLike, theta0: ArrayLike, K: ArrayLike, alpha: ArrayLike, f: ArrayLike):
    """Soliton speed c, (10) / (S24) generalised to coupling f (units of a sqrt(k/m)).

    c does not depend on alpha: ``alpha`` is taken only so that every ``*_of`` function has the
    signature ``(A or c, theta0, K, alpha, ...)``."""
    s2, sin2 = np.sin(theta0) ** 2, np.sin(2 * np.asarray(theta0))
    num = 6 * K + (2 - f) * (3 * s2 + A * sin2)
    den = 6 * K + 6 * s2 + 2 * A * sin2
    return np.sqrt(num / den)


def beta_of(c: ArrayLike, theta0: ArrayLike, K: ArrayLike, alpha: ArrayLike):
    """``beta`` of (S16)."""
    return 1.0 / (alpha**2 * (np.cos(2 * np.asarray(theta0)) - K) - c**2)


def PQ_of(A, theta0, K, alpha, f):
    """``(P, Q)`` of (8) / (S19) generalised to coupling f, at the soliton speed c(A)."""
    c = speed_of(A, theta0, K, alpha, f)
    D = 2 * c**2 - 2 + f
    one = 1 - c**2
    # c -> 1 or beta -> infinity at the edges of the (A, K, theta0, alpha) maps: P, Q become
    # inf/nan there, and (S25) then reads as "does not exist", which is what those edges are.
    with np.errstate(divide="ignore", invalid="ignore"):
        b = beta_of(c, theta0, K, alpha)
        P = 4 * alpha**2 * b / one * (D * np.sin(theta0) ** 2 - 2 * one * K)
        Q = 2 * alpha**2 * b / one * D * np.sin(2 * np.asarray(theta0))
    return P, Q


def width_of(A, theta0, K, alpha, f):
    """Soliton width W, (10) / (S24) generalised to coupling f; NaN where it is not real."""
    c = speed_of(A, theta0, K, alpha, f)
    D = 2 * c**2 - 2 + f
    one = 1 - c**2
    num = one * (alpha**2 * (np.cos(2 * np.asarray(theta0)) - K) - c**2)
    den = alpha**2 * (2 * one * K - D * np.sin(theta0) ** 2)
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.sqrt(num / den)


def exists_of(A, theta0, K, alpha, f):
    """The existence test (S25): ``P < 0`` and ``Q > 0`` (and so W is real)."""
    P, Q = PQ_of(A, theta0, K, alpha, f)
    return (P < 0) & (Q > 0)


def _check_amplitude(A: float, theta0: float) -> None:
    lim = amplitude_limit(theta0)
    if not (math.isfinite(A) and 0 < A < lim):
        raise ValueError(
            f"amplitude A = {A!r} rad is out of range: allowed 0 < A < pi/4 - theta0 = {lim:.6g}"
        )


@dataclass(frozen=True)
class Soliton:
    """The sech^2 vector soliton of amplitude A for one variant, (9)-(11), (S26).

    Attributes:
        A: rotation amplitude, rad.
        c, W: speed (a sqrt(k/m)) and width (a); NaN if it does not exist.
        P, Q: coefficients of (8).
        g: ``U' = -g theta`` (S17), ``g = f tan(theta0)/(1 - c^2)``.
        exists: (S25) holds.
        U_max, V_max: (S26), units of a and of a sqrt(k/m).
    """

    A: float
    norm: Normalized
    variant: str
    c: float
    W: float
    P: float
    Q: float
    g: float
    exists: bool

    @property
    def U_max(self) -> float:
        return 2.0 * self.g * self.A * self.W

    @property
    def V_max(self) -> float:
        return self.c * self.g * self.A

    def theta(self, zeta: np.ndarray) -> np.ndarray:
        """Rotation profile (9), ``A sech^2(zeta/W)``: (n,) rad."""
        return self.A / np.cosh(np.asarray(zeta) / self.W) ** 2

    def U(self, zeta: np.ndarray) -> np.ndarray:
        """Displacement profile (11), ``g A W (1 - tanh(zeta/W))``: (n,) units of a."""
        return self.g * self.A * self.W * (1.0 - np.tanh(np.asarray(zeta) / self.W))

    def as_dict(self) -> dict[str, float | bool | str]:
        return {
            "A": self.A,
            "c": self.c,
            "W": self.W,
            "U_max": self.U_max,
            "V_max": self.V_max,
            "P": self.P,
            "Q": self.Q,
            "exists": self.exists,
            "variant": self.variant,
            "theta0": self.norm.theta0,
            "K": self.norm.K,
            "alpha": self.norm.alpha,
        }


def soliton(A: float, norm: Normalized, variant: str = "printed") -> Soliton:
    """The soliton of amplitude ``A`` (rad, ``0 < A < pi/4 - theta0``), (9)-(11)."""
    check_variant(variant)
    _check_amplitude(A, norm.theta0)
    args = (A, norm.theta0, norm.K, norm.alpha, coupling(variant, norm.K))
    c = float(speed_of(*args))
    P, Q = (float(x) for x in PQ_of(*args))
    ok = bool(P < 0 and Q > 0)
    W = float(width_of(*args)) if ok else math.nan
    f = float(coupling(variant, norm.K))
    g = f * math.tan(norm.theta0) / (1 - c**2)
    return Soliton(A=A, norm=norm, variant=variant, c=c, W=W, P=P, Q=Q, g=g, exists=ok)


def residual(sol: Soliton, zeta: np.ndarray) -> np.ndarray:
    """Residual of (8), ``theta'' + P theta + Q theta^2``, with theta'' from (9) analytically."""
    x = np.asarray(zeta) / sol.W
    s2 = 1.0 / np.cosh(x) ** 2
    th = sol.A * s2
    d2 = sol.A / sol.W**2 * (4.0 * s2 - 6.0 * s2**2)
    return d2 + sol.P * th + sol.Q * th**2


def s27_curve(
    norm: Normalized, variant: str = "printed", A: np.ndarray | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The (S27) curve: ``(A, U^max, V^max)`` over amplitudes where the soliton exists."""
    if A is None:
        A = np.linspace(1e-3, amplitude_limit(norm.theta0), 400, endpoint=False)
    sols = [soliton(float(a), norm, variant) for a in A]
    keep = np.array([s.exists for s in sols])
    U = np.array([s.U_max for s in sols])[keep]
    V = np.array([s.V_max for s in sols])[keep]
    return np.asarray(A)[keep], U, V


# ---- existence limits (SM after (S25)) -----------------------------------------------------
def exists_for_all_amplitudes(norm: Normalized, variant: str = "printed", n: int = 2000) -> bool:
    """(S25) for every amplitude ``0 < A < pi/4 - theta0`` (checked on ``n`` amplitudes)."""
    lim = amplitude_limit(norm.theta0)
    A = np.linspace(0.0, lim, n + 1)[1:] * (1 - 1e-12)
    f = coupling(variant, norm.K)
    return bool(np.all(exists_of(A, norm.theta0, norm.K, norm.alpha, f)))


def _edge(pred, lo: float, hi: float) -> float:
    """The point in (lo, hi) where ``pred`` switches; pred(lo) != pred(hi)."""
    if pred(lo) == pred(hi):
        raise ValueError(f"no existence boundary in [{lo}, {hi}]")
    return brentq(lambda x: 0.5 - float(pred(x)), lo, hi, xtol=1e-10)


def theta0_max(norm: Normalized, variant: str = "printed") -> float:
    """Largest theta0 (rad) for which a soliton exists at every amplitude, K and alpha fixed."""

    def ok(t: float) -> bool:
        return exists_for_all_amplitudes(Normalized(t, norm.K, norm.alpha), variant)

    return _edge(ok, math.radians(5.0), math.radians(44.9))


def alpha_min(norm: Normalized, variant: str = "printed") -> float:
    """Smallest alpha for which a soliton exists at every amplitude, theta0 and K fixed."""

    def ok(a: float) -> bool:
        return exists_for_all_amplitudes(Normalized(norm.theta0, norm.K, a), variant)

    return _edge(ok, 0.05, 20.0)


def K_max(norm: Normalized, variant: str = "printed") -> float:
    """Largest K for which a soliton exists at every amplitude, theta0 and alpha fixed."""

    def ok(k: float) -> bool:
        return exists_for_all_amplitudes(Normalized(norm.theta0, k, norm.alpha), variant)

    return _edge(ok, 1e-6, 1.0)
