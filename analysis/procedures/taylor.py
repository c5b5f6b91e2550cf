"""The long-wave coefficients of the chain's forces, measured on smooth fields.

The chain (S8)'s right-hand side (:meth:`evs.models.chain.Chain.accelerations`, numpy) is
expanded, term by term, on smooth long-wave fields, without any of the algebra of
:mod:`evs.models.longwave`: a term ``F1^(p1) [F2^(p2)]`` of the U or the theta equation is
probed on a ring of ``n`` squares with fields ``F(X) = eps L^p phi_p(X/L)``, ``L = n / (2 pi)``,
whose derivatives at X = 0 are 0 below order p and 1 at p (:func:`shape`); the acceleration
at X = 0 is differenced in eps (central for a linear term, second or mixed for a quadratic
one, :func:`probe`) and extrapolated (Richardson, twice, :func:`measure`) over
:data:`LEVELS` levels that halve eps and double L together: the truncation errors, O(eps^2)
from the next nonlinear order and O(L^-2) from the next derivative, shrink 4x per level. The
error of a coefficient is the change between the last two extrapolations. Only the squares
-1, 0, 1 enter the acceleration at X = 0, so the fields' size far from X = 0 does not matter.

The linear part has a second, independent measure: :func:`bands_gamma`, the long-wave
dispersion ``c_p(mu) = c_lin - gamma mu^2`` of the chain's lower band (S33).

The fields follow the chain's conventions: U in units of a, theta in the chain's alternating
sign convention (a pulse has one sign of theta), X = j.
"""

from __future__ import annotations

import itertools
import math

import numpy as np

from evs.mjcf_gen.params import Normalized
from evs.models import dispersion
from evs.models.chain import Chain

# This procedure's version (evs.analysis.cache, "procedures"): it keeps nothing, the int is
# the rule of the floor
VERSION = 1
# The probes: term -> (equation, its factors as (field, derivative order)); the terms of
# evs.models.longwave.TERMS, then those the reflection X -> -X, U -> -U (theta even) forbids.
PROBES: dict[str, tuple[str, tuple[tuple[str, int], ...]]] = {
    "U.U_XX": ("U", (("U", 2),)),
    "U.theta_X": ("U", (("theta", 1),)),
    "U.theta*theta_X": ("U", (("theta", 0), ("theta", 1))),
    "U.U_XXXX": ("U", (("U", 4),)),
    "U.theta_XXX": ("U", (("theta", 3),)),
    "theta.theta_XX": ("theta", (("theta", 2),)),
    "theta.U_X": ("theta", (("U", 1),)),
    "theta.theta": ("theta", (("theta", 0),)),
    "theta.U_X*theta": ("theta", (("U", 1), ("theta", 0))),
    "theta.theta^2": ("theta", (("theta", 0), ("theta", 0))),
    "theta.U_XXX": ("theta", (("U", 3),)),
}
SYMMETRY_ZEROS: dict[str, tuple[str, tuple[tuple[str, int], ...]]] = {
    "U.theta": ("U", (("theta", 0),)),
    "U.U_X": ("U", (("U", 1),)),
    "U.theta_XX": ("U", (("theta", 2),)),
    "U.theta^2": ("U", (("theta", 0), ("theta", 0))),
    "U.U_X*theta": ("U", (("U", 1), ("theta", 0))),
    "theta.theta_X": ("theta", (("theta", 1),)),
    "theta.U_XX": ("theta", (("U", 2),)),
    "theta.theta*theta_X": ("theta", (("theta", 0), ("theta", 1))),
}
DISPERSION_MU = (0.16, 0.08, 0.04)  # the bands' gamma: (c_lin - c_p)/mu^2 here, extrapolated
EPS0, N0, LEVELS = 0.01, 64, 4  # first level's eps and ring (L = 10.2); each level eps/2, 2L


def shape(p: int, x: np.ndarray) -> np.ndarray:
    """``phi_p(x)``, 2 pi periodic, with ``phi_p^(k)(0) = 0`` for k < p, ``= 1`` for k = p and
    0 for k = p + 1 (parity): cos, sin, 1 - cos, (2 sin x - sin 2x)/6,
    (4 (1 - cos x) - (1 - cos 2x))/12; written without cancelling differences."""
    forms = {
        0: np.cos,
        1: np.sin,
        2: lambda x: 2.0 * np.sin(x / 2) ** 2,
        3: lambda x: (2.0 * np.sin(x) - np.sin(2 * x)) / 6.0,
        4: lambda x: (4.0 * np.sin(x / 2) ** 2 - np.sin(x) ** 2) / 6.0,
    }
    return forms[p](x)


def probe(chain: Chain, equation: str, factors: tuple[tuple[str, int], ...], eps: float) -> float:
    """One finite-difference estimate of a term's coefficient on the ring ``chain`` (module
    docstring, item 1): each factor's field ``eps L^p phi_p(X/L)``, the acceleration of
    ``equation`` at square 0 differenced in eps."""
    n = chain.n
    L = n / (2 * math.pi)
    x = 2 * math.pi * np.arange(n) / n
    fields = [(f, L**p * shape(p, x)) for f, p in factors]

    def a(*e: float) -> float:
        U, th = np.zeros(n), np.zeros(n)
        for (f, s), ei in zip(fields, e, strict=True):
            if f == "U":
                U += ei * s
            else:
                th += ei * s
        aU, ath = chain.accelerations(U, th)
        return float((aU if equation == "U" else ath)[0])

    if len(factors) == 1:
        return (a(eps) - a(-eps)) / (2 * eps)
    if factors[0] == factors[1]:
        return (a(eps, 0.0) + a(-eps, 0.0) - 2 * a(0.0, 0.0)) / (2 * eps**2)
    return (a(eps, eps) - a(eps, -eps) - a(-eps, eps) + a(-eps, -eps)) / (4 * eps**2)


def measure(
    norm: Normalized, variant: str, equation: str, factors: tuple[tuple[str, int], ...]
) -> tuple[float, float]:
    """A term's coefficient from the chain's forces and its error: :func:`probe` at
    :data:`LEVELS` levels (eps halved and L doubled per level), extrapolated twice (errors
    ``~4^-k``, then ``~16^-k``); the error is the change between the last two extrapolations."""
    s = [
        probe(Chain(N0 * 2**k, norm, variant, periodic=True), equation, factors, EPS0 / 2**k)
        for k in range(LEVELS)
    ]
    r1 = [(4 * b - a) / 3 for a, b in itertools.pairwise(s)]
    r2 = [(16 * b - a) / 15 for a, b in itertools.pairwise(r1)]
    return r2[-1], abs(r2[-1] - r2[-2])


def bands_gamma(norm: Normalized, variant: str) -> tuple[float, float]:
    """gamma of the chain's lower band (S33), ``(c_lin - c_p(mu))/mu^2`` at
    :data:`DISPERSION_MU` (halving), extrapolated to mu -> 0 (Richardson, twice: its errors
    ``mu^2``, ``mu^4``), and its error, the last extrapolation's change. Smaller mu lose digits:
    c_lin - c_p is then a difference of nearly equal numbers."""
    c_lin = dispersion.longwave_speed(norm, variant)
    mu = np.asarray(DISPERSION_MU)
    g = (c_lin - dispersion.phase_velocity(mu, norm, variant)[:, 0]) / mu**2
    r1 = (4 * g[1:] - g[:-1]) / 3
    r2 = (16 * r1[1] - r1[0]) / 15
    return float(r2), float(abs(r2 - r1[1]))
