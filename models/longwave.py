"""The long-wave, weakly nonlinear limit of the chain (S8), derived from the chain itself.

The derivation is in docs/physics.md ("The continuum limit, derived from the chain"). With
smooth fields ``U_j(T) = U(X = j, T)`` and ``theta_j(T) = theta(X = j, T)`` (the chain's
alternating sign convention, so that a pulse has one sign of theta), the ordering
``theta ~ U_X ~ eps``, ``d/dX ~ d/dT ~ eps^(1/2)`` and Taylor expansion of the three-square
stencil, the chain's equations become, to the order that the sech^2 travelling wave needs,

    U_TT     = U_XX + 1/12 U_XXXX + f tan(theta0) (theta_X + 1/6 theta_XXX) + f theta theta_X
    theta_TT = alpha^2 [(cos 2theta0 - K) theta_XX - 2 sin 2theta0 (U_X + 1/6 U_XXX)
                        - 8 (K + sin^2 theta0) theta - 4 cos^2 theta0 U_X theta
                        - 6 sin 2theta0 theta^2]

with the coupling ``f = 1 - s K`` of the chain's variant (:func:`evs.models.continuum.coupling`:
1 for ``energy``, 1 - K for ``printed``). (S13) as printed keeps the terms without the 1/12, 1/6
and ``f theta theta_X`` ones, and has ``-4 sin 2theta0 theta^2`` (errata E8, E9).

A coefficient set is a ``dict`` over :data:`TERMS` (the terms missing from it are 0), the
factor of each term on the right-hand side of its equation, alpha^2 included:
:func:`derived` (the chain's), :func:`printed_S13` ((S13) as printed) and :func:`kept_by_S13`
(a set cut down to the terms (S13) keeps). :func:`reduce` solves the travelling wave of any set
as the SM does, (S14)-(S24): for the printed set it is (S24) for every f, for the derived one the
continuum derived here. All ``reduce`` outputs are vectorised over the amplitude A.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import brentq

from evs.mjcf_gen.params import Normalized
from evs.models import continuum
from evs.models.drives.base import Drive, Triple

ArrayLike = float | np.ndarray

# The terms of the long-wave continuum: key -> (equation, the term). The equation is "U" (the
# right-hand side of U_TT) or "theta" (of theta_TT); a product is written with "*".
TERMS: dict[str, tuple[str, str]] = {
    "U.U_XX": ("U", "U_XX"),
    "U.theta_X": ("U", "theta_X"),
    "U.theta*theta_X": ("U", "theta theta_X"),
    "U.U_XXXX": ("U", "U_XXXX"),
    "U.theta_XXX": ("U", "theta_XXX"),
    "theta.theta_XX": ("theta", "theta_XX"),
    "theta.U_X": ("theta", "U_X"),
    "theta.theta": ("theta", "theta"),
    "theta.U_X*theta": ("theta", "U_X theta"),
    "theta.theta^2": ("theta", "theta^2"),
    "theta.U_XXX": ("theta", "U_XXX"),
}
# the terms (S13) keeps: linear to second order in X-derivatives (U_XX, theta_X; theta_XX,
# U_X, theta), the linear coupling, and the quadratic theta^2 and U_X theta of the theta equation
S13_TERMS = (
    "U.U_XX",
    "U.theta_X",
    "theta.theta_XX",
    "theta.U_X",
    "theta.theta",
    "theta.U_X*theta",
    "theta.theta^2",
)

# The derived coefficients and (S13)'s (with f for (1 - K), E3), as docs/physics.md writes them.
FORMULAS: dict[str, tuple[str, str]] = {
    "U.U_XX": ("1", "1"),
    "U.theta_X": ("f tan θ0", "(1 − K) tan θ0"),
    "U.theta*theta_X": ("f", "0"),
    "U.U_XXXX": ("1/12", "0"),
    "U.theta_XXX": ("f tan θ0 / 6", "0"),
    "theta.theta_XX": ("α² (cos 2θ0 − K)", "α² (cos 2θ0 − K)"),
    "theta.U_X": ("−2 α² sin 2θ0", "−2 α² sin 2θ0"),
    "theta.theta": ("−8 α² (K + sin²θ0)", "−8 α² (K + sin²θ0)"),
    "theta.U_X*theta": ("−4 α² cos²θ0", "−4 α² cos²θ0"),
    "theta.theta^2": ("−6 α² sin 2θ0", "−4 α² sin 2θ0"),
    "theta.U_XXX": ("−(α²/3) sin 2θ0", "0"),
}


def derived(norm: Normalized, variant: str = "printed") -> dict[str, float]:
    """The chain's long-wave coefficients (module docstring), derived from (S8) (docs/physics.md,
    "The continuum limit, derived from the chain"), for the chain variant ``variant``.

    Raises:
        ValueError: an unknown variant.
    """
    t0, K, a2 = norm.theta0, norm.K, norm.alpha**2
    f = float(continuum.coupling(variant, K))
    s0, c0, s2 = math.sin(t0), math.cos(t0), math.sin(2 * t0)
    return {
        "U.U_XX": 1.0,
        "U.theta_X": f * math.tan(t0),
        "U.theta*theta_X": f,
        "U.U_XXXX": 1.0 / 12.0,
        "U.theta_XXX": f * math.tan(t0) / 6.0,
        "theta.theta_XX": a2 * (math.cos(2 * t0) - K),
        "theta.U_X": -2.0 * a2 * s2,
        "theta.theta": -8.0 * a2 * (K + s0**2),
        "theta.U_X*theta": -4.0 * a2 * c0**2,
        "theta.theta^2": -6.0 * a2 * s2,
        "theta.U_XXX": -a2 * s2 / 3.0,
    }


def printed_S13(norm: Normalized, variant: str = "printed") -> dict[str, float]:
    """(S13) as printed, its coupling ``(1 - K) tan(theta0)`` replaced by ``f tan(theta0)`` of
    ``variant`` (E3: ``printed`` is (S13) itself); the terms it does not have are 0.

    Raises:
        ValueError: an unknown variant.
    """
    t0, K, a2 = norm.theta0, norm.K, norm.alpha**2
    f = float(continuum.coupling(variant, K))
    s2 = math.sin(2 * t0)
    out = dict.fromkeys(TERMS, 0.0)
    out |= {
        "U.U_XX": 1.0,
        "U.theta_X": f * math.tan(t0),
        "theta.theta_XX": a2 * (math.cos(2 * t0) - K),
        "theta.U_X": -2.0 * a2 * s2,
        # -4 (2K + cos^2 theta0 U_X + 2 sin^2 theta0) theta
        "theta.theta": -4.0 * a2 * (2 * K + 2 * math.sin(t0) ** 2),
        "theta.U_X*theta": -4.0 * a2 * math.cos(t0) ** 2,
        "theta.theta^2": -4.0 * a2 * s2,
    }
    return out


def kept_by_S13(coefficients: dict[str, float]) -> dict[str, float]:
    """``coefficients`` with every term that (S13) does not keep set to 0 (:data:`S13_TERMS`)."""
    return {k: (coefficients.get(k, 0.0) if k in S13_TERMS else 0.0) for k in TERMS}


@dataclass(frozen=True)
class TravellingWave:
    """The sech^2 wave ``theta = A sech^2(zeta/W)``, ``zeta = X - c T``, of a coefficient set,
    (S14)-(S24), each field an array over the amplitudes.

    Attributes:
        A: amplitudes, rad.
        c, W: speed (a sqrt(k/m)) and width (a); W is NaN where no wave exists.
        P, Q: ``theta'' + P theta + Q theta^2 = 0``, (S18).
        g, h, m: ``U_zeta = -g theta - h theta_zz - m theta^2`` (:func:`reduce`; (S17) is
            ``-g theta``).
        exists: (S25), ``P < 0`` and ``A Q > 0`` (``Q > 0`` for the SM's A > 0).
    """

    A: np.ndarray
    c: np.ndarray
    W: np.ndarray
    P: np.ndarray
    Q: np.ndarray
    g: np.ndarray
    h: np.ndarray
    m: np.ndarray
    exists: np.ndarray


def _get(coefficients: dict[str, float], key: str) -> float:
    if key not in TERMS:
        raise ValueError(f"unknown term {key!r}: allowed {', '.join(TERMS)}")
    return float(coefficients.get(key, 0.0))


def reduce(coefficients: dict[str, float], A: ArrayLike) -> TravellingWave:
    """The travelling wave of a coefficient set, solved as the SM solves (S13), (S14)-(S24).

    With ``zeta = X - c T`` the U equation integrates once (zero constant, (S17)) to
    ``(c^2 - u2) U_z = u4 U_zzz + a1 theta + a3 theta_zz + n/2 theta^2``, so that to the order
    kept ``U_z = -g theta - h theta_zz - m theta^2`` with ``g = a1/(u2 - c^2)``,
    ``h = (a3 - u4 g)/(u2 - c^2)``, ``m = n/(2 (u2 - c^2))`` (``U_zzz = -g theta_zz`` inside the
    small terms). Put into the theta equation this is (S18) with

        P = (b0 - b1 g) / Dn,   Q = (q - b1 m - r g) / Dn,   Dn = b2 - b1 h - b3 g - c^2,

    and ``P = -4/W^2``, ``A Q = 6/W^2`` (S23) fix c and W: Dn cancels in ``A Q + 3/2 P = 0``,
    which is linear in c^2. Letters: u2, u4, a1, a3, n the factors of U_XX, U_XXXX, theta_X,
    theta_XXX, theta theta_X in the U equation; b2, b1, b3, b0, r, q those of theta_XX, U_X,
    U_XXX, theta, U_X theta, theta^2 in the theta equation. The printed (S13) gives (S24).

    Args:
        coefficients: a coefficient set over :data:`TERMS` (missing terms are 0).
        A: amplitudes, rad (any shape).

    Raises:
        ValueError: an unknown term in ``coefficients``.
    """
    for k in coefficients:
        _get(coefficients, k)
    u2, u4 = _get(coefficients, "U.U_XX"), _get(coefficients, "U.U_XXXX")
    a1, a3 = _get(coefficients, "U.theta_X"), _get(coefficients, "U.theta_XXX")
    n = _get(coefficients, "U.theta*theta_X")
    b2, b1 = _get(coefficients, "theta.theta_XX"), _get(coefficients, "theta.U_X")
    b3, b0 = _get(coefficients, "theta.U_XXX"), _get(coefficients, "theta.theta")
    r, q = _get(coefficients, "theta.U_X*theta"), _get(coefficients, "theta.theta^2")
    A = np.asarray(A, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        c2 = u2 - (A * (b1 * n / 2 + r * a1) + 1.5 * b1 * a1) / (A * q + 1.5 * b0)
        one = u2 - c2
        g = a1 / one
        h = (a3 - u4 * g) / one
        m = n / (2 * one)
        Dn = b2 - b1 * h - b3 * g - c2
        P = (b0 - b1 * g) / Dn
        Q = (q - b1 * m - r * g) / Dn
        exists = (P < 0) & (A * Q > 0) & (c2 > 0)
        W = np.where(exists, np.sqrt(-4.0 / np.where(exists, P, -1.0)), np.nan)
        c = np.sqrt(np.where(c2 > 0, c2, np.nan))
    return TravellingWave(A=A, c=c, W=W, P=P, Q=Q, g=g, h=h, m=m, exists=exists)


def longwave_speed(coefficients: dict[str, float]) -> float:
    """The linear long-wave speed of a coefficient set: ``P = 0`` at ``A = 0``,
    ``c^2 = u2 - b1 a1 / b0`` (letters of :func:`reduce`)."""
    u2, a1 = _get(coefficients, "U.U_XX"), _get(coefficients, "U.theta_X")
    b1, b0 = _get(coefficients, "theta.U_X"), _get(coefficients, "theta.theta")
    return math.sqrt(u2 - b1 * a1 / b0)


def dispersion_factor(coefficients: dict[str, float], c: float) -> float:
    """The factor of ``theta_zz`` in the travelling wave's theta equation before ``c^2`` is
    taken off, ``b2 - b1 h - b3 g`` (``Dn + c^2``, letters of :func:`reduce`): ``alpha^2
    (cos 2theta0 - K)`` for (S13), raised by the terms of E9 for the derived continuum."""
    u2, u4 = _get(coefficients, "U.U_XX"), _get(coefficients, "U.U_XXXX")
    a1, a3 = _get(coefficients, "U.theta_X"), _get(coefficients, "U.theta_XXX")
    b2, b1 = _get(coefficients, "theta.theta_XX"), _get(coefficients, "theta.U_X")
    b3 = _get(coefficients, "theta.U_XXX")
    one = u2 - c**2
    g = a1 / one
    return b2 - b1 * (a3 - u4 * g) / one - b3 * g


def dispersion_gamma(coefficients: dict[str, float]) -> float:
    """``gamma`` of the lower band's phase velocity ``c_p(mu) = c_lin - gamma mu^2 + O(mu^4)``
    that the travelling-wave reduction implies: a linear wave ``theta ~ cos(mu zeta)`` solves
    (S18) when ``P(c) = mu^2``, so ``gamma = -1 / (dP/dc)`` at the long-wave speed, where
    ``dP/dc = -2 c b1 a1 / ((u2 - c^2)^2 Dn)`` (letters of :func:`reduce`)."""
    c = longwave_speed(coefficients)
    u2, a1 = _get(coefficients, "U.U_XX"), _get(coefficients, "U.theta_X")
    b1 = _get(coefficients, "theta.U_X")
    Dn = dispersion_factor(coefficients, c) - c**2
    return (u2 - c**2) ** 2 * Dn / (2 * c * b1 * a1)


def soliton(A: float, norm: Normalized, variant: str = "printed") -> continuum.Soliton:
    """The derived continuum's sech^2 wave of amplitude ``A`` as a
    :class:`evs.models.continuum.Soliton`: the derived c, W, P, Q and the leading-order g (its
    U profile is then (11)'s, without the terms of :class:`SolitonDrive`).

    Raises:
        ValueError: an unknown variant.
    """
    w = reduce(derived(norm, variant), A)
    return continuum.Soliton(
        A=float(A),
        norm=norm,
        variant=variant,
        c=float(w.c),
        W=float(w.W),
        P=float(w.P),
        Q=float(w.Q),
        g=float(w.g),
        exists=bool(w.exists),
    )


@dataclass(frozen=True)
class SolitonDrive(Drive):
    """The derived continuum's wave at the driven square X = 0, ``zeta = -c (T - T_peak)``:
    ``theta = A sech^2(zeta/W)`` and, integrating ``U_zeta = -g theta - h theta_zz - m theta^2``
    from ``U(+inf) = 0`` (:func:`reduce`),

        U = g A W (1 - t) + 2 h (A/W) s t + m A^2 W (2/3 - t + t^3/3),
        t = tanh(zeta/W), s = sech^2(zeta/W),

    so ``U(-inf) = 2 g A W + 4/3 m A^2 W``: the (S26) U^max raised by ``A/(3 tan theta0)``
    relative (``m/g = 1/(2 tan theta0)``). Normalised units.

    Attributes:
        A, c, W, g, h, m: amplitude (rad), speed, width and the U profile's factors.
        T_peak: time at which the rotation peak passes the driven square.
    """

    A: float
    c: float
    W: float
    g: float
    h: float
    m: float
    T_peak: float

    @classmethod
    def of(cls, A: float, norm: Normalized, variant: str, T_peak: float) -> SolitonDrive:
        """The derived wave of amplitude ``A`` of ``variant``'s chain.

        Raises:
            ValueError: no wave exists there ((S25) fails), or an unknown variant.
        """
        w = reduce(derived(norm, variant), A)
        if not bool(w.exists):
            raise ValueError(f"no derived wave exists for A = {A} ({variant}): (S25) fails")
        g, h, m = float(w.g), float(w.h), float(w.m)
        return cls(A=float(A), c=float(w.c), W=float(w.W), g=g, h=h, m=m, T_peak=T_peak)

    def _tk(self, t):
        x = -self.c * (np.asarray(t, dtype=float) - self.T_peak) / self.W
        th = np.tanh(x)
        return th, 1.0 - th**2, self.c / self.W  # tanh, sech^2, -dx/dT

    def rotation(self, t) -> Triple:
        th, s, k = self._tk(t)
        A = self.A
        return A * s, A * 2.0 * s * th * k, A * k**2 * s * (4.0 * th**2 - 2.0 * s)

    def displacement(self, t) -> Triple:
        th, s, k = self._tk(t)
        A, W, g, h, m = self.A, self.W, self.g, self.h, self.m
        e = 2.0 * h * A / W
        u = g * A * W * (1 - th) + e * s * th + m * A**2 * W * (2 / 3 - th + th**3 / 3)
        du = -g * A * W * s + e * (s**2 - 2 * s * th**2) - m * A**2 * W * s**2  # d/dx
        d2u = 2 * g * A * W * s * th + e * (4 * s * th**3 - 8 * s**2 * th)
        d2u = d2u + 4 * m * A**2 * W * s**2 * th
        return u, -k * du, k**2 * d2u


def exists_for_all_amplitudes(coefficients: dict[str, float], theta0: float, n: int = 2000) -> bool:
    """(S25) at every amplitude ``0 < A < pi/4 - theta0`` (``n`` of them), as the SM reads its
    existence limits (after (S25)); ``theta0`` rad, that of the coefficients."""
    A = np.linspace(0.0, continuum.amplitude_limit(theta0), n + 1)[1:] * (1 - 1e-12)
    return bool(np.all(reduce(coefficients, A).exists))


def existence_edges(
    coefficients_of: Callable[[Normalized], dict[str, float]],
    norm: Normalized,
    axis: str,
    grid: np.ndarray,
) -> list[tuple[float, bool]]:
    """The values of ``axis`` (``theta0`` rad, ``K`` or ``alpha``; the others as in ``norm``)
    where :func:`exists_for_all_amplitudes` of ``coefficients_of(parameters)`` switches, each
    with whether the wave exists below it: every switch on ``grid`` refined by bisection to
    1e-10."""

    def ok(x: float) -> bool:
        p = replace(norm, **{axis: float(x)})
        return exists_for_all_amplitudes(coefficients_of(p), p.theta0)

    flags = [ok(x) for x in grid]
    edges = []
    for lo, hi, a, b in zip(grid, grid[1:], flags, flags[1:], strict=False):
        if a != b:
            x = brentq(lambda x, a=a: 0.5 - float(ok(x) == a), lo, hi, xtol=1e-10)
            edges.append((float(x), a))
    return edges
