"""The continuum soliton (9)-(11), (S24)-(S27), for both variants, against the paper."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from evs.analysis.experiments.crosscheck import tolerance
from evs.analysis.procedures import discrete_soliton
from evs.mjcf_gen.params import Normalized
from evs.models import continuum
from evs.models.continuum import soliton

# ~20x the values measured with a print of each test's own expression (`.venv/bin/python -m pytest
# tests/models/test_continuum.py::<test>` with the values printed).
# (9) is an exact solution of (8): the residual's terms (~ A / W^2 ~ 6e-3 at A = 0.05) cancel to
# rounding (test_profiles_satisfy_eq8_and_S17); a wrong coefficient in P or Q leaves O(A^2 Q).
EQ8_RESIDUAL = 2e-15  # absolute; measured 9.9e-17 (printed), 7.6e-17 (energy)
# max of U on the grid zeta in [-60, 60] against U_max (test_Umax_Vmax_S26_S27): U is monotone,
# so its max is at zeta = -60, short of U_max by (1 - tanh(60 / W)) / 2 ~ exp(-120 / W) ~ 1e-12
UMAX_GRID = 3e-11  # measured 9.0e-13 (printed), 1.3e-12 (energy)


def s24_printed(A, norm):
    """(S24) transcribed as printed."""
    t0, K, al = norm.theta0, norm.K, norm.alpha
    c = math.sqrt(
        (6 * K + 3 * (1 + K) * math.sin(t0) ** 2 + A * (1 + K) * math.sin(2 * t0))
        / (6 * K + 6 * math.sin(t0) ** 2 + 2 * A * math.sin(2 * t0))
    )
    W = (1 / al) * math.sqrt(
        (1 - c**2)
        * (al**2 * (math.cos(2 * t0) - K) - c**2)
        / (2 * (1 - c**2) * K + (1 - 2 * c**2 + K) * math.sin(t0) ** 2)
    )
    return c, W


def test_printed_c_and_W_match_paper(norm, pv):
    sol = soliton(0.05, norm, "printed")
    c, W = pv("continuum.c_A005"), pv("continuum.W_A005")
    assert_allclose(sol.c, c.value, rtol=c.rtol)
    assert_allclose(sol.W, W.value, rtol=W.rtol)


@pytest.mark.parametrize("A", [0.01, 0.05, 0.2, 0.34])
def test_general_f_reduces_to_S24_for_printed(norm, A):
    sol = soliton(A, norm, "printed")
    c, W = s24_printed(A, norm)
    # same formula, another arrangement: rounding, amplified near W's cancellation, ~1e-14
    assert_allclose([sol.c, sol.W], [c, W], rtol=1e-13)


def test_energy_variant_differs(norm):
    e, p = soliton(0.05, norm, "energy"), soliton(0.05, norm, "printed")
    assert e.c < p.c
    assert abs(e.c / p.c - 1) > 1e-2


@pytest.mark.parametrize("variant", ["printed", "energy"])
def test_profiles_satisfy_eq8_and_S17(norm, variant):
    sol = soliton(0.05, norm, variant)
    zeta = np.linspace(-40, 40, 20001)
    assert np.abs(continuum.residual(sol, zeta)).max() <= EQ8_RESIDUAL
    # U' = -g theta (S17), by central differences on the fine grid (error dz^2 U''' ~ 1e-9)
    dU = np.gradient(sol.U(zeta), zeta)
    assert_allclose(dU[1:-1], -sol.g * sol.theta(zeta)[1:-1], rtol=0, atol=1e-7)


@pytest.mark.parametrize("variant", ["printed", "energy"])
def test_Umax_Vmax_S26_S27(norm, variant):
    sol = soliton(0.1, norm, variant)
    zeta = np.linspace(-60, 60, 40001)
    assert_allclose(sol.U(zeta).max(), sol.U_max, rtol=UMAX_GRID)
    # dU/dT = -c dU/dzeta
    V = -sol.c * np.gradient(sol.U(zeta), zeta)
    assert_allclose(V.max(), sol.V_max, rtol=1e-6)
    assert_allclose(sol.U_max / sol.V_max, 2 * sol.W / sol.c, rtol=1e-14)
    A, U, Vm = continuum.s27_curve(norm, variant)
    # U^max = 2 g A W with W ~ A^(-1/2): grows like sqrt(A); so does V^max, linearly
    assert len(A) > 100 and np.all(np.diff(U) > 0) and np.all(np.diff(Vm) > 0)


def test_existence_limits_printed(norm, pv):
    t = pv("continuum.theta0_max")
    a = pv("continuum.alpha_min")
    k = pv("continuum.K_max")
    assert_allclose(math.degrees(continuum.theta0_max(norm, "printed")), t.value, atol=t.atol)
    assert_allclose(continuum.alpha_min(norm, "printed"), a.value, atol=a.atol)
    assert_allclose(continuum.K_max(norm, "printed"), k.value, atol=k.atol)


def test_existence_test_S25(norm):
    assert continuum.exists_for_all_amplitudes(norm, "printed")
    assert not continuum.exists_for_all_amplitudes(Normalized(math.radians(38), 0.073, 1.7))
    assert not soliton(0.05, Normalized(norm.theta0, 0.5, norm.alpha), "printed").exists


def test_energy_speed_matches_energy_chain(norm):
    """The energy variant's continuum c(A), checked against the discrete energy chain.

    Measured: 0.7988 (continuum) vs 0.7970 (chain), 0.23%. The continuum keeps nonlinear terms to
    second order in theta (next order A^2 ~ 2.5e-3) and the leading dispersion term only (the
    next is ~ 1/(12 W^2) ~ 2.3e-3), so 1% bounds the expected difference."""
    run = discrete_soliton.run(0.05, norm, "energy")
    bound = tolerance(
        "test_energy_speed_matches_energy_chain"
    )  # analysis/experiments/crosscheck.py
    assert_allclose(run.c, run.continuum.c, rtol=bound)


def test_bad_amplitude(norm):
    with pytest.raises(ValueError, match=r"amplitude A = -0.1 rad is out of range: allowed 0 < A"):
        soliton(-0.1, norm)
    with pytest.raises(ValueError, match="pi/4 - theta0"):
        soliton(math.pi / 4 - norm.theta0, norm)
    with pytest.raises(ValueError, match="unknown soliton variant 'x': allowed energy, printed"):
        soliton(0.05, norm, "x")


def test_every_soliton_variant_has_its_coupling_and_an_unknown_one_is_refused(norm):
    """f = 1 - s K, s the sign of the chain variant's non-conservative term: energy 1,
    printed 1 - K ((S13)), eq1 1 + K (E2); no name falls back to f = 1 silently."""
    from evs.models.continuum import SOLITON_VARIANTS, coupling

    expected = {"energy": 1.0, "printed": 1.0 - norm.K, "eq1": 1.0 + norm.K}
    assert set(SOLITON_VARIANTS) == set(expected)
    for variant, f in expected.items():
        assert float(coupling(variant, norm.K)) == f, variant  # exact: one operation each
    for bad in ("x", "Energy", ""):
        with pytest.raises(ValueError, match="unknown soliton variant"):
            coupling(bad, norm.K)
