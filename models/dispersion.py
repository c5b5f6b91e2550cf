"""Linear dispersion of the chain, (S29)-(S33), and an independent Hessian cross-check.

Linearising (S8) about rest and inserting ``(U_j, theta_j) = (U~, theta~) exp i(mu j - omega T)``
gives ``omega^2 (U~, theta~) = D(mu) (U~, theta~)`` (S33) with

    D_UU = 2 - 2 cos mu                     D_Ut = -i f tan(theta0) sin mu
    D_tU = 2i alpha^2 sin(2 theta0) sin mu  D_tt = 2 alpha^2 [(1 + 2 sin^2 theta0 + 3K)
                                                              - (cos 2theta0 - K) cos mu]

where f = 1 - K is the printed (S29) and f = 1 the ``energy`` variant (no (1 - K) factor).
Frequencies are in units of ``sqrt(k/m)``, wavenumbers ``mu`` per square (``mu in [0, pi]``), and
velocities in units of ``a sqrt(k/m)`` (docs/physics.md E5).

The cross-check (:func:`hessian_bands`) takes the finite-difference Hessian of the ``energy``
chain's potential on a ring, Bloch-reduces it on a two-square cell and solves the generalised
eigenproblem ``H v = omega^2 M v``; it shares no formula with :func:`bands`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.linalg import eigh
from scipy.optimize import minimize_scalar

from evs.mjcf_gen.params import Normalized, Params
from evs.models.chain import Chain, check_variant
from evs.models.continuum import coupling

ArrayLike = float | np.ndarray


def _entries(mu: np.ndarray, norm: Normalized, f: float):
    t0, K, al = norm.theta0, norm.K, norm.alpha
    s = np.sin(mu)
    a = 2.0 - 2.0 * np.cos(mu)
    d = 2 * al**2 * ((1 + 2 * math.sin(t0) ** 2 + 3 * K) - (math.cos(2 * t0) - K) * np.cos(mu))
    bc = 4.0 * f * al**2 * math.sin(t0) ** 2 * s**2  # D_Ut * D_tU
    da = 2.0 * s
    dd = 2 * al**2 * (math.cos(2 * t0) - K) * s
    dbc = 8.0 * f * al**2 * math.sin(t0) ** 2 * s * np.cos(mu)
    return a, d, bc, da, dd, dbc


def matrix(mu: float, norm: Normalized, variant: str = "printed") -> np.ndarray:
    """``D(mu)`` of (S33): (2, 2) complex, acting on ``(U~, theta~)``."""
    f = float(coupling(variant, norm.K))
    t0, K, al = norm.theta0, norm.K, norm.alpha
    return np.array(
        [
            [2 - 2 * np.cos(mu), -1j * f * math.tan(t0) * np.sin(mu)],
            [
                2j * al**2 * math.sin(2 * t0) * np.sin(mu),
                2
                * al**2
                * ((1 + 2 * math.sin(t0) ** 2 + 3 * K) - (math.cos(2 * t0) - K) * np.cos(mu)),
            ],
        ]
    )


def bands(mu: ArrayLike, norm: Normalized, variant: str = "printed") -> np.ndarray:
    """Frequencies of the lower and upper band, (S33): (nmu, 2), units of sqrt(k/m)."""
    check_variant(variant)
    mu = np.atleast_1d(np.asarray(mu, dtype=float))
    a, d, bc, *_ = _entries(mu, norm, float(coupling(variant, norm.K)))
    mid, root = 0.5 * (a + d), np.sqrt(0.25 * (a - d) ** 2 + bc)
    lam = np.stack([mid - root, mid + root], axis=-1)
    return np.sqrt(np.clip(lam, 0.0, None))


def group_velocity(mu: ArrayLike, norm: Normalized, variant: str = "printed") -> np.ndarray:
    """``d omega / d mu`` of both bands: (nmu, 2), units of a sqrt(k/m). Analytic derivative."""
    mu = np.atleast_1d(np.asarray(mu, dtype=float))
    a, d, bc, da, dd, dbc = _entries(mu, norm, float(coupling(variant, norm.K)))
    root = np.sqrt(0.25 * (a - d) ** 2 + bc)
    droot = (0.5 * (a - d) * (da - dd) + dbc) / (2.0 * root)
    dlam = np.stack([0.5 * (da + dd) - droot, 0.5 * (da + dd) + droot], axis=-1)
    w = bands(mu, norm, variant)
    with np.errstate(invalid="ignore", divide="ignore"):
        cg = dlam / (2.0 * w)
    # at mu = 0 the lower band's omega = 0: its limit is the long-wave speed
    cg[mu == 0, 0] = longwave_speed(norm, variant)
    return cg


def phase_velocity(mu: ArrayLike, norm: Normalized, variant: str = "printed") -> np.ndarray:
    """``omega / mu`` of both bands: (nmu, 2), units of a sqrt(k/m)."""
    mu = np.atleast_1d(np.asarray(mu, dtype=float))
    w = bands(mu, norm, variant)
    with np.errstate(invalid="ignore", divide="ignore"):
        cp = w / mu[:, None]
    cp[mu == 0, 0] = longwave_speed(norm, variant)
    return cp


# omega_max's grid over [0, pi]: the upper band is smooth, so its largest sample is within
# ~1e-7 relative of the maximum (tests/models/test_chain_fast.py checks it against the ring's own)
_MU_GRID = 2049


def max_frequency(norm: Normalized, variant: str = "printed") -> float:
    """omega_max, the largest linear frequency of the chain (S33), units of sqrt(k/m): the
    upper band's maximum over ``mu in [0, pi]`` (largest of a fine grid), for any chain variant
    (``eq1``'s U equation has the printed k_theta term's opposite sign, so its coupling is
    ``f = 1 + K``, docs/physics.md E2).

    Every finite chain's frequencies lie below it (a ring's are the bands at its wavenumbers;
    an open or driven chain's Hessian is the ring's less a hinge, and fewer dofs), so it sets
    RK4's stable step ``2 sqrt 2 / omega_max`` (:mod:`evs.models.chain_fast`)."""
    f = float(coupling(check_variant(variant), norm.K))
    mu = np.linspace(0.0, math.pi, _MU_GRID)
    a, d, bc, *_ = _entries(mu, norm, f)
    upper = 0.5 * (a + d) + np.sqrt(0.25 * (a - d) ** 2 + bc)
    return float(math.sqrt(max(float(np.max(upper)), 0.0)))


def longwave_speed(norm: Normalized, variant: str = "printed") -> float:
    """``lim omega/mu`` of the lower band: ``sqrt(1 - f sin^2 theta0 / (2 (sin^2 theta0 + K)))``.

    From the mu -> 0 expansion of (S33): ``omega^2 ~ mu^2 - D_Ut D_tU / D_tt``.
    """
    f = float(coupling(variant, norm.K))
    s2 = math.sin(norm.theta0) ** 2
    return math.sqrt(1.0 - f * s2 / (2.0 * (s2 + norm.K)))


@dataclass(frozen=True)
class BandSummary:
    """Band edges and velocities of (S33) for one parameter set (normalised; Hz if dimensional)."""

    variant: str
    cg_max: float  # a sqrt(k/m), lower band
    mu_cg_max: float  # rad per square
    c_longwave: float  # a sqrt(k/m)
    lower_band_max: float  # sqrt(k/m)
    upper_band_min: float  # sqrt(k/m)
    upper_band_max: float  # sqrt(k/m)
    frequency_scale_Hz: float  # sqrt(k/m) / (2 pi), Hz

    @property
    def upper_band_min_Hz(self) -> float:
        return self.upper_band_min * self.frequency_scale_Hz

    @property
    def upper_band_max_Hz(self) -> float:
        return self.upper_band_max * self.frequency_scale_Hz

    def as_dict(self) -> dict[str, float | str]:
        return {
            "cg_max": self.cg_max,
            "mu_cg_max": self.mu_cg_max,
            "c_longwave": self.c_longwave,
            "lower_band_max": self.lower_band_max,
            "upper_band_min": self.upper_band_min,
            "upper_band_max": self.upper_band_max,
            "upper_band_min_Hz": self.upper_band_min_Hz,
            "upper_band_max_Hz": self.upper_band_max_Hz,
            "variant": self.variant,
        }


def summary(norm: Normalized, params: Params, variant: str = "printed") -> BandSummary:
    """Band edges, c_g^max of the lower band and the long-wave speed.

    Args:
        norm: the normalised parameters of the bands.
        params: dimensional preset that supplies the frequency scale ``sqrt(k/m)``.
    """
    check_variant(variant)
    mu = np.linspace(0.0, math.pi, 2001)
    cg = group_velocity(mu, norm, variant)[:, 0]
    i = int(np.nanargmax(cg))
    lo, hi = mu[max(i - 1, 0)], mu[min(i + 1, len(mu) - 1)]
    if hi > lo:
        res = minimize_scalar(
            lambda m: -group_velocity(m, norm, variant)[0, 0],
            bounds=(lo, hi),
            method="bounded",
            options={"xatol": 1e-12},
        )
        mu_star, cg_max = float(res.x), float(-res.fun)
    else:
        mu_star, cg_max = float(mu[i]), float(cg[i])
    w = bands(mu, norm, variant)
    return BandSummary(
        variant=variant,
        cg_max=cg_max,
        mu_cg_max=mu_star,
        c_longwave=longwave_speed(norm, variant),
        lower_band_max=float(w[:, 0].max()),
        upper_band_min=float(w[:, 1].min()),
        upper_band_max=float(w[:, 1].max()),
        frequency_scale_Hz=1.0 / (2.0 * math.pi * params.time_scale),
    )


def hessian_bands(
    mu: ArrayLike, norm: Normalized, *, ncell: int = 4, h: float = 1e-3
) -> np.ndarray:
    """Bands of the ``energy`` chain from the finite-difference Hessian of its potential.

    A ring of ``2 ncell`` squares; the Hessian of ``Chain.potential`` at rest comes from the
    4-point mixed central difference, Richardson-extrapolated from steps ``h`` and ``h/2`` (error
    O(h^4)). It is Bloch-reduced on the two-square cell with cell wavenumber ``q = 2 mu``; the four
    eigenvalues of ``H(q) v = omega^2 M v``, ``M = diag(1, 1/(4 cos^2 theta0 alpha^2))``, are the
    single-square bands at ``mu`` and ``pi - mu`` folded together.

    Returns:
        (nmu, 4) frequencies, ascending, units of sqrt(k/m).
    """
    if ncell < 3:
        raise ValueError(f"ncell = {ncell} is out of range: allowed ncell >= 3")
    chain = Chain(n=2 * ncell, norm=norm, variant="energy", periodic=True)
    H = (4.0 * _fd_hessian(chain, h / 2) - _fd_hessian(chain, h)) / 3.0
    ndof = 4  # (U, theta) of two squares; dof index = 2 * square + (0 for U, 1 for theta)
    blocks = {k: H[0:ndof, (k % ncell) * ndof : (k % ncell) * ndof + ndof] for k in (-1, 0, 1)}
    m = np.diag([1.0, 1.0 / chain.inv_theta_mass] * 2)
    out = []
    for q in 2.0 * np.atleast_1d(np.asarray(mu, dtype=float)):
        Hq = sum(blocks[k] * np.exp(1j * q * k) for k in (-1, 0, 1))
        lam = eigh(0.5 * (Hq + Hq.conj().T), m, eigvals_only=True)
        out.append(np.sqrt(np.clip(lam, 0.0, None)))
    return np.array(out)


def _fd_hessian(chain: Chain, h: float) -> np.ndarray:
    n = chain.n
    ndof = 2 * n
    eye = np.eye(ndof) * h
    # state vector ordering: (U_0, theta_0, U_1, theta_1, ...)
    pp = eye[:, None, :] + eye[None, :, :]
    pm = eye[:, None, :] - eye[None, :, :]

    def V(x: np.ndarray) -> np.ndarray:
        return chain.potential(x[..., 0::2], x[..., 1::2])

    return (V(pp) - V(pm) - V(-pm) + V(-pp)) / (4.0 * h * h)


def k_from_group_velocity(cg_max: float, *, speed: float, m: float, l: float) -> float:
    """(S34) solved for k: ``k = m (speed / (c_g^max 2 l))^2`` (the SM's 2l normalisation, E5)."""
    return m * (speed / (cg_max * 2.0 * l)) ** 2
