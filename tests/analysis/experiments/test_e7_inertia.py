"""E7: the preset whose m and J follow from the geometry, and what it changes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from evs.mjcf_gen.params import geometric, preset


def test_geometric_preset_is_the_drawn_square():
    """m is the measured 2.093 g at the thickness found; J is the drawn square's polar moment,
    checked against a midpoint-rule integration over the square (n = 1500: the core's edge
    cells limit it to ~1e-3)."""
    p = preset("prl2017-geometric")
    assert p == geometric()
    assert math.isclose(p.drawn_mass, preset().m, rel_tol=1e-12)
    n = 1500
    x = (np.arange(n) + 0.5) / n * p.edge - p.edge / 2
    X, Y = np.meshgrid(x, x)
    r2 = X**2 + Y**2
    rho = np.where(r2 < p.copper_radius**2, p.rho_copper, p.rho_pdms)
    cell = (p.edge / n) ** 2 * p.thickness
    assert math.isclose((rho * r2).sum() * cell, p.J, rel_tol=2e-3)
    assert math.isclose((rho.sum() * cell), p.m, rel_tol=2e-3)
    # E7's bound: below a uniform square's m l^2/3, so alpha above sqrt(3)
    assert p.J < p.m * p.l**2 / 3 and p.alpha > math.sqrt(3)
    assert (p.k, p.k_theta, p.l, p.theta0) == (preset().k, preset().k_theta, preset().l,
                                               preset().theta0)  # fmt: skip


@pytest.fixture(scope="module")
def comparison():
    from evs.analysis.experiments import e7_inertia

    return dict(e7_inertia.compute().rows)


def test_what_the_geometric_inertia_changes(comparison):
    """Measured (`evs reproduce`, "E7"): the upper band moves by the ratio of the alphas
    (+44.0%, it is the squares' rotation), the continuum soliton widens by 16% (c is the
    same to 1e-4), but Fig. 1's pulse in the 6x40 sample changes by less than 1% (c +0.2%,
    W -0.9%, front at square 20 -0.1%)."""
    ratio = comparison["alpha = l sqrt(m/J)"][1] / comparison["alpha = l sqrt(m/J)"][0]
    for band in ("upper band, lowest (Hz)", "upper band, highest (Hz)"):
        lo, hi = comparison[band]
        assert hi / lo == pytest.approx(ratio, rel=1e-3)
    for v in ("printed", "energy"):
        c0, c1 = comparison[f"c, continuum, {v}, A = 0.05"]
        W0, W1 = comparison[f"W, continuum, {v}, A = 0.05"]
        assert abs(c1 / c0 - 1) < 1e-3 and W1 / W0 - 1 > 0.1
    for q in ("Fig. 1 pulse, row 3: c (a sqrt(k/m))", "Fig. 1 pulse, row 3: W (a)",
              "Fig. 1 front at square 20 (ms)"):  # fmt: skip
        a, b = comparison[q]
        assert abs(b / a - 1) < 0.02, q


def test_papers_upper_band_is_the_fitted_alphas(comparison, pv):
    """The paper's 1170-1720 Hz (Movie S1/S2 captions) is what alpha = 1.70 gives (within its
    2%), not the geometric alpha = 2.447 (+44%)."""
    band = pv("dispersion.upper_band_Hz")
    for k, name in enumerate(("upper band, lowest (Hz)", "upper band, highest (Hz)")):
        fitted, geometric_hz = comparison[name]
        assert abs(fitted / band.value[k] - 1) < band.rtol
        assert abs(geometric_hz / band.value[k] - 1) > 10 * band.rtol
