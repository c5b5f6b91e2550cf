"""The long-wave continuum derived from the chain (models/longwave.py): its travelling wave
against (S24) and the chain's bands, and its soliton drive (docs/physics.md, E8, E9)."""

from __future__ import annotations

import math

import numpy as np
import pytest
from numpy.testing import assert_allclose

from evs.mjcf_gen.params import Normalized
from evs.models import continuum, dispersion, longwave
from evs.models.drives import SolitonMatched

# the reduction of a coefficient set and (S24) are two closed forms of the same algebra; they
# agree to rounding (measured 2.2e-16 in c, 2.9e-13 in W, whose 1/(small bracket) at small A
# amplifies rounding): 20x that
ALGEBRA_RTOL = 1e-11
# central differences at h = 1e-5 of the drive's closed forms: error h^2 f''' ~ 1e-10 of the
# scale; measured 2.6e-11 (displacement), 2.0e-12 (rotation)
DRIVE_ATOL = 1e-9
AMPLITUDES = np.geomspace(0.002, 0.33, 9)
PARAMETERS = [
    Normalized(math.radians(25.0), 0.073, 1.70),
    Normalized(math.radians(15.0), 0.02, 2.5),
    Normalized(math.radians(33.0), 0.2, 1.2),
]


@pytest.mark.parametrize("norm", PARAMETERS)
@pytest.mark.parametrize("variant", ["printed", "energy", "eq1"])
def test_printed_coefficients_reduce_to_S24(norm, variant):
    """(S13) as printed (f of the variant) through the general reduction is (S24) with f."""
    f = continuum.coupling(variant, norm.K)
    w = longwave.reduce(longwave.printed_S13(norm, variant), AMPLITUDES)
    args = (AMPLITUDES, norm.theta0, norm.K, norm.alpha, f)
    assert_allclose(w.c, continuum.speed_of(*args), rtol=ALGEBRA_RTOL)
    ok = continuum.exists_of(*args)
    assert np.array_equal(w.exists, ok)
    assert_allclose(w.W[ok], continuum.width_of(*args)[ok], rtol=ALGEBRA_RTOL)


@pytest.mark.parametrize("norm", PARAMETERS)
@pytest.mark.parametrize("variant", ["printed", "energy"])
def test_derived_speed_is_S24_at_three_halves_the_amplitude_E8(norm, variant):
    """With E8 (theta^2: 6 for 4, and f theta theta_X) the balance A Q = -3/2 P becomes
    A Q_(S24) = -P_(S24): c_derived(A) = c_(S24)(3A/2) exactly (docs/physics.md)."""
    f = continuum.coupling(variant, norm.K)
    c = longwave.reduce(longwave.derived(norm, variant), AMPLITUDES).c
    s24 = continuum.speed_of(1.5 * AMPLITUDES, norm.theta0, norm.K, norm.alpha, f)
    assert_allclose(c, s24, rtol=ALGEBRA_RTOL)


@pytest.mark.parametrize("variant", ["printed", "energy"])
def test_longwave_speed_is_the_bands(norm, variant):
    """P = 0 at A = 0: the speed of both continua is the bands' long-wave speed (S33)."""
    want = dispersion.longwave_speed(norm, variant)
    for coefficients in (longwave.printed_S13(norm, variant), longwave.derived(norm, variant)):
        assert longwave.longwave_speed(coefficients) == pytest.approx(want, rel=1e-14)


def test_S13_terms_alone_give_no_positive_wave_E8(norm):
    """The chain's coefficients cut down to (S13)'s terms: Q < 0 near c_lin, so the sech^2 wave
    has A < 0 only; the complete derived set has A > 0 waves, as the chain does."""
    kept = longwave.kept_by_S13(longwave.derived(norm, "printed"))
    assert not longwave.reduce(kept, AMPLITUDES).exists.any()
    assert longwave.reduce(kept, -AMPLITUDES).exists.all()
    assert longwave.reduce(longwave.derived(norm, "printed"), AMPLITUDES).exists.all()


def test_unknown_term_is_refused(norm):
    with pytest.raises(ValueError, match=r"unknown term 'U\.x': allowed U\.U_XX"):
        longwave.reduce({"U.x": 1.0}, 0.05)


@pytest.mark.parametrize("variant", ["printed", "energy"])
def test_drive_derivatives_and_Umax(norm, variant):
    """The drive's velocity and acceleration are the derivatives of its profiles, U(-inf) is
    2 g A W + 4/3 m A^2 W, and without h and m it is the (11) drive SolitonMatched."""
    d = longwave.SolitonDrive.of(0.1, norm, variant, T_peak=20.0)
    T, h = np.linspace(0.0, 40.0, 801), 1e-5
    for f in (d.displacement, d.rotation):
        _, v, a = f(T)
        assert_allclose((f(T + h)[0] - f(T - h)[0]) / (2 * h), v, atol=DRIVE_ATOL)
        assert_allclose((f(T + h)[1] - f(T - h)[1]) / (2 * h), a, atol=DRIVE_ATOL)
    far = d.displacement(np.array([1e6]))[0][0]
    assert far == pytest.approx(2 * d.g * d.A * d.W + 4 / 3 * d.m * d.A**2 * d.W, rel=1e-14)
    assert d.m / d.g == pytest.approx(1 / (2 * math.tan(norm.theta0)), rel=1e-14)
    plain = SolitonMatched(A=d.A, c=d.c, W=d.W, g=d.g, T_peak=d.T_peak)
    bare = longwave.SolitonDrive(d.A, d.c, d.W, d.g, 0.0, 0.0, d.T_peak)
    for ours, theirs in ((bare.displacement, plain.displacement), (bare.rotation, plain.rotation)):
        assert_allclose(np.array(ours(T)), np.array(theirs(T)), rtol=1e-13, atol=1e-16)


def test_no_drive_where_no_wave(norm):
    with pytest.raises(ValueError, match=r"no derived wave exists for A = 0.05 \(printed\)"):
        longwave.SolitonDrive.of(0.05, Normalized(norm.theta0, 0.5, norm.alpha), "printed", 1.0)


@pytest.mark.parametrize("norm", PARAMETERS)
@pytest.mark.parametrize("variant", ["printed", "energy"])
def test_derived_width_is_the_closed_form_of_physics_md(norm, variant):
    """W^2 = (1 - c^2)(alpha^2 [cos 2theta0 - K + f sin^2 theta0 (3 - 4c^2)/(3 (1 - c^2)^2)]
    - c^2) / (alpha^2 [2 (1 - c^2) K - D sin^2 theta0]), D = 2c^2 - 2 + f (docs/physics.md)."""
    f = continuum.coupling(variant, norm.K)
    w = longwave.reduce(longwave.derived(norm, variant), AMPLITUDES)
    c2, s2, a2 = w.c**2, math.sin(norm.theta0) ** 2, norm.alpha**2
    D = 2 * c2 - 2 + f
    disp = math.cos(2 * norm.theta0) - norm.K + f * s2 * (3 - 4 * c2) / (3 * (1 - c2) ** 2)
    W2 = (1 - c2) * (a2 * disp - c2) / (a2 * (2 * (1 - c2) * norm.K - D * s2))
    ok = w.exists
    assert_allclose(w.W[ok] ** 2, W2[ok], rtol=ALGEBRA_RTOL)
