"""Linear bands (S29)-(S33) against the paper and against the Hessian of the energy (E4, E5)."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from evs.analysis.experiments.crosscheck import tolerance
from evs.mjcf_gen.params import normalized_preset, preset
from evs.models import dispersion
from evs.models.dispersion import k_from_group_velocity


def test_cg_max_printed_matches_paper_E5(norm, pv):
    s = dispersion.summary(norm, preset(), "printed")
    cg = pv("dispersion.cg_max_lower")
    assert_allclose(s.cg_max, cg.value, rtol=cg.rtol)  # units of a sqrt(k/m)


def test_k_from_S34_uses_2l_E5(norm, pv):
    """(S34): k = 19235 N/m follows from 29 m/s with the 2l normalisation, not with a."""
    p = preset()
    cg = pv("dispersion.cg_max_lower").value
    speed = pv("dispersion.cg_experiment").value
    k = pv("parameters.k").value
    # printed digits: 29 m/s (2 digits) limits k to ~3%; the SM's own arithmetic to 1e-3
    assert_allclose(k_from_group_velocity(cg, speed=speed, m=p.m, l=p.l), k, rtol=1e-3)
    with_a = p.m * (speed / (cg * p.a)) ** 2
    assert_allclose(with_a, 23450, rtol=2e-3)


def test_upper_band_Hz_with_alpha_170_E4(pv):
    band = pv("dispersion.upper_band_Hz")
    s = dispersion.summary(normalized_preset("prl2017"), preset("prl2017"), "printed")
    assert_allclose([s.upper_band_min_Hz, s.upper_band_max_Hz], band.value, rtol=band.rtol)
    assert_allclose([s.upper_band_min_Hz, s.upper_band_max_Hz], [1164, 1699], atol=1)
    # with the printed J (alpha = 1.876) the band is 1284-1875 Hz: outside the tolerance
    s2 = dispersion.summary(
        normalized_preset("prl2017-printed"), preset("prl2017-printed"), "printed"
    )
    assert_allclose([s2.upper_band_min_Hz, s2.upper_band_max_Hz], [1284, 1875], atol=1)
    assert abs(s2.upper_band_max_Hz / band.value[1] - 1) > band.rtol


def test_longwave_speeds_E3(norm):
    # docs/physics.md E3: energy 0.8032, printed 0.8191 (4 printed digits)
    assert_allclose(dispersion.longwave_speed(norm, "energy"), 0.8032, atol=5e-5)
    assert_allclose(dispersion.longwave_speed(norm, "printed"), 0.8191, atol=5e-5)
    for v in ("energy", "printed"):
        mu = 1e-4
        # omega/mu = c (1 - O(mu^2)): relative error ~ mu^2 = 1e-8
        assert_allclose(
            dispersion.bands(mu, norm, v)[0, 0] / mu, dispersion.longwave_speed(norm, v), rtol=1e-7
        )


@pytest.mark.parametrize("variant", ["energy", "printed"])
def test_bands_are_eigenvalues_of_S33_matrix(norm, variant):
    for mu in np.linspace(0, np.pi, 7):
        lam = np.sort(np.linalg.eigvals(dispersion.matrix(mu, norm, variant)).real)
        assert_allclose(dispersion.bands(mu, norm, variant)[0] ** 2, lam, rtol=1e-12, atol=1e-14)


@pytest.mark.parametrize("variant", ["energy", "printed"])
def test_group_velocity_is_derivative(norm, variant):
    mu = np.linspace(0.05, np.pi - 0.05, 60)
    h = 1e-6
    fd = (dispersion.bands(mu + h, norm, variant) - dispersion.bands(mu - h, norm, variant)) / (
        2 * h
    )
    # central differences: h^2 omega''' ~ 1e-12, rounding eps/h ~ 1e-10
    assert_allclose(dispersion.group_velocity(mu, norm, variant), fd, rtol=0, atol=1e-8)
    cp = dispersion.phase_velocity(mu, norm, variant)
    assert_allclose(cp, dispersion.bands(mu, norm, variant) / mu[:, None], rtol=1e-15)


def test_hessian_bands_equal_energy_bands(norm):
    mu = np.linspace(0, np.pi, 25)
    hb = dispersion.hessian_bands(mu, norm)
    ana = dispersion.bands(mu, norm, "energy")
    folded = np.sort(np.hstack([ana, dispersion.bands(np.pi - mu, norm, "energy")]), axis=1)
    # Richardson-extrapolated 4-point differences, h = 1e-3: truncation h^4 ~ 1e-12; rounding
    # eps/h^2 ~ 1e-10 in omega^2. Measured max |difference| 4.6e-13 (`evs crosscheck`), the
    # bound (analysis/experiments/crosscheck.py) ~20x that.
    bound = tolerance("test_hessian_bands_equal_energy_bands")
    assert_allclose(hb, folded, rtol=0, atol=bound)


def test_printed_and_energy_bands_differ(norm):
    mu = np.linspace(0.1, 3.0, 20)
    d = np.abs(dispersion.bands(mu, norm, "printed") - dispersion.bands(mu, norm, "energy"))
    assert d.max() > 1e-3
