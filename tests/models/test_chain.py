"""The chain model (S8): stencil, energy, conservation, and the non-conservative term (E2, E3)."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from evs.models.chain import Chain
from evs.models.dispersion import matrix
from evs.models.drives import Impact


def s8_printed(U, th, norm, extra=1.0):
    """(S8) as printed, interior squares 1..n-2, transcribed term by term from the SM.

    ``extra`` multiplies the K term of the U equation: 1 printed (S8), 0 energy-consistent.
    """
    t0, K, al = norm.theta0, norm.K, norm.alpha
    c0 = np.cos(t0)
    C, S = np.cos(th + t0), np.sin(th + t0)
    j = np.arange(1, len(U) - 1)
    p, m = j + 1, j - 1
    aU = U[p] - 2 * U[j] + U[m] - 1 / (2 * c0) * (C[p] - C[m] + extra * K * (th[p] - th[m]) * S[j])
    ath = al**2 * (
        -K * (th[p] + 6 * th[j] + th[m])
        - 2 * (U[p] - U[m]) * c0 * S[j]
        + S[j] * (C[p] + 6 * C[j] + C[m] - 8 * c0)
        + C[j] * (S[p] + S[m] - 2 * S[j])
    )
    return aU, ath


@pytest.mark.parametrize(("variant", "extra"), [("printed", 1.0), ("energy", 0.0)])
def test_interior_equations_equal_printed_S8(norm, variant, extra):
    rng = np.random.default_rng(2)
    chain = Chain(12, norm, variant)
    for _ in range(5):
        U, th = rng.normal(0, 0.3, 12), rng.normal(0, 0.15, 12)
        aU, ath = chain.accelerations(U, th)
        rU, rth = s8_printed(U, th, norm, extra)
        # same arithmetic in another order: agreement to rounding (entries are O(1-10))
        assert_allclose(aU[1:-1], rU, rtol=0, atol=1e-12)
        assert_allclose(ath[1:-1], rth, rtol=0, atol=1e-12)


def test_energy_accelerations_are_minus_gradient(norm):
    rng = np.random.default_rng(3)
    chain = Chain(9, norm, "energy")
    U, th = rng.normal(0, 0.2, 9), rng.normal(0, 0.1, 9)
    aU, ath = chain.accelerations(U, th)
    h = 1e-5
    gU, gth = np.zeros(9), np.zeros(9)
    for k in range(9):
        e = np.zeros(9)
        e[k] = h
        gU[k] = (chain.potential(U + e, th) - chain.potential(U - e, th)) / (2 * h)
        gth[k] = (chain.potential(U, th + e) - chain.potential(U, th - e)) / (2 * h)
    # central differences: truncation h^2 V''' ~ 1e-10, rounding eps V / h ~ 1e-11
    assert_allclose(aU, -gU, rtol=0, atol=1e-7)
    assert_allclose(ath, -chain.inv_theta_mass * gth, rtol=0, atol=1e-7)


def test_printed_is_not_a_gradient(norm):
    rng = np.random.default_rng(4)
    U, th = rng.normal(0, 0.2, 9), rng.normal(0, 0.1, 9)
    aE, _ = Chain(9, norm, "energy").accelerations(U, th)
    aP, _ = Chain(9, norm, "printed").accelerations(U, th)
    assert np.abs(aE - aP).max() > 1e-3


def test_free_chain_conserves_energy(norm):
    rng = np.random.default_rng(5)
    n = 20
    chain = Chain(n, norm, "energy")
    sol = chain.simulate(
        200.0,
        U0=rng.normal(0, 0.02, n),
        theta0=rng.normal(0, 0.03, n),
        V0=rng.normal(0, 0.02, n),
        rtol=1e-12,
        atol=1e-14,
    )
    drift = np.abs(sol.energy / sol.energy[0] - 1).max()
    # DOP853 at rtol 1e-12 over ~200 / (2 pi / 3.5) ~ 110 fastest periods: ~1e-11 drift
    assert drift <= 1e-8


def test_free_chain_conserves_momentum(norm):
    rng = np.random.default_rng(6)
    n = 16
    chain = Chain(n, norm, "energy")
    sol = chain.simulate(20.0, U0=rng.normal(0, 0.02, n), theta0=rng.normal(0, 0.03, n))
    # no external force in x on a free chain: sum U' constant (to the solver's rtol 1e-10)
    P = sol.V.sum(axis=1)
    assert_allclose(P, P[0], rtol=0, atol=1e-9)


def _linear_stiffness(chain):
    """B = diag((a/l)^2, 1/alpha^2) (-d accel / dq) at rest, (U, theta) per square.

    This is the Hessian of V/(k l^2) in (U, theta) when the model derives from a potential."""
    n = chain.n
    h = 1e-6
    A = np.zeros((2 * n, 2 * n))
    for k in range(2 * n):
        q = np.zeros(2 * n)
        q[k] = h
        ap = np.concatenate(chain.accelerations(q[0::2], q[1::2]), axis=None)
        am = np.concatenate(chain.accelerations(-q[0::2], -q[1::2]), axis=None)
        d = -(ap - am) / (2 * h)
        A[0::2, k], A[1::2, k] = d[:n], d[n:]
    t0, al = chain.norm.theta0, chain.norm.alpha
    scale = np.tile([(2 * np.cos(t0)) ** 2, 1 / al**2], n)
    return scale[:, None] * A


def test_printed_linear_stiffness_is_not_symmetric_E3(norm):
    """docs/physics.md E3: on a 10-square ring the mass-scaled stiffness of printed (S8) has an
    asymmetry of 0.056 against entries up to 6.6; without the K term it is symmetric."""
    B = _linear_stiffness(Chain(10, norm, "printed", periodic=True))
    asym = np.abs(B - B.T).max()
    # The K term is -K/(2 cos) sin(theta0) (theta_{j+1} - theta_{j-1}): scaled by (a/l)^2 its
    # entries are K sin(2 theta0) = 0.0559, with no partner in the theta equation.
    assert_allclose(asym, norm.K * np.sin(2 * norm.theta0), rtol=1e-6)
    assert_allclose(asym, 0.056, atol=5e-4)
    assert_allclose(np.abs(B).max(), 2 * (2 * np.cos(norm.theta0)) ** 2, rtol=1e-6)  # 6.57
    E = _linear_stiffness(Chain(10, norm, "energy", periodic=True))
    # central differences of a quadratic-plus-cubic force: error ~ h^2 ~ 1e-12, rounding 1e-10
    assert np.abs(E - E.T).max() <= 1e-8


def test_sign_of_eq1_contradicts_S29_E2(norm):
    """E2: linearised, (S8) as printed gives the (1 - K) of (S29); Eq. (1)'s sign gives 1 + K."""
    n = 10
    mu = 2 * np.pi / n  # one Bloch wave on the ring
    for variant, factor in (("printed", 1 - norm.K), ("eq1", 1 + norm.K), ("energy", 1.0)):
        B = _linear_stiffness(Chain(n, norm, variant, periodic=True))
        # U_j row, theta_{j+1} and theta_{j-1} columns, unscaled: -(factor/2) tan(theta0) * (+-1)
        coeff = B[2 * 3, 2 * 4 + 1] / (2 * np.cos(norm.theta0)) ** 2
        assert_allclose(coeff, -0.5 * factor * np.tan(norm.theta0), rtol=1e-6)
    D = matrix(mu, norm, "printed")
    assert_allclose(D[0, 1], -1j * (1 - norm.K) * np.tan(norm.theta0) * np.sin(mu), rtol=1e-14)


def test_driven_chain_follows_drive_and_starts_at_rest(norm):
    drive = Impact(u_max=0.3, v_max=0.2, t0=5.0)
    sol = Chain(10, norm, "energy").simulate(8.0, drive=drive, T_eval=np.linspace(0, 8, 17))
    assert_allclose(sol.U[:, 0], drive.displacement(sol.T)[0], rtol=1e-15)
    assert_allclose(sol.theta[:, 0], 0.0, atol=0)
    assert np.abs(sol.U[0, 1:]).max() == 0
    assert sol.U[-1, 1] > 0  # the push has arrived at square 2


def test_chain_validation(norm):
    with pytest.raises(ValueError, match="unknown chain variant 'x': allowed energy, printed, eq1"):
        Chain(4, norm, "x")
    with pytest.raises(ValueError, match="n = 1 squares"):
        Chain(1, norm)
    with pytest.raises(ValueError, match="odd"):
        Chain(5, norm, periodic=True)
    with pytest.raises(ValueError, match="T_end"):
        Chain(4, norm).simulate(-1.0)
    with pytest.raises(ValueError, match="unknown method"):
        Chain(4, norm).simulate(1.0, method="Euler")
