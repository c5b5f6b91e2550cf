"""Fig. 3(a) numerics: the chain driven by the soliton, fitted at T = 10, 20, 30."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from evs.analysis import discrete_soliton


@pytest.fixture(scope="module")
def runs():
    from evs.mjcf_gen.params import normalized_preset

    norm = normalized_preset("prl2017")
    return {v: discrete_soliton.run(0.05, norm, v) for v in ("printed", "energy")}


def test_printed_chain_matches_paper_numerics(runs, pv):
    """The paper's c ~ 0.8030 and W ~ 5.8824 are matched by the printed chain, with W taken
    from the displacement front (the rotation profile of either chain is ~2-3.5% wider)."""
    c, W = pv("discrete_numerics.c_numeric"), pv("discrete_numerics.W_numeric")
    r = runs["printed"]
    assert_allclose(r.c, c.value, rtol=c.rtol)
    assert_allclose(r.W_U, W.value, rtol=W.rtol)


def test_energy_chain_width_is_outside_paper_tolerance(runs, pv):
    c, W = pv("discrete_numerics.c_numeric"), pv("discrete_numerics.W_numeric")
    r = runs["energy"]
    assert_allclose(r.c, c.value, rtol=c.rtol)  # c alone does not tell the variants apart
    assert abs(r.W_U / W.value - 1) > W.rtol
    for v in ("printed", "energy"):
        assert abs(runs[v].W / W.value - 1) > W.rtol  # theta-fit widths: 6.01 and 6.09


def test_pulse_keeps_its_shape(runs):
    for r in runs.values():
        widths = [f.width for f in r.theta_fits]
        amps = [f.amplitude for f in r.theta_fits]
        # a soliton: width and amplitude constant between T = 10 and 30 to < 0.5%
        assert_allclose(widths, widths[0], rtol=5e-3)
        assert_allclose(amps, amps[0], rtol=5e-3)
        assert_allclose(r.c, r.c_U, rtol=2e-3)  # U and theta travel together (a vector soliton)


def test_continuum_profiles_follow_discrete_ones(runs):
    """The discrete theta profile is close to the continuum's (9) at the same centre: the
    difference is the ~4% lower amplitude the chain settles at (0.048 against 0.05)."""
    r = runs["printed"]
    X = np.arange(r.solution.theta.shape[1], dtype=float)
    k = 2
    f = r.theta_fits[k]
    th_cont = r.continuum.theta(X - f.centre)
    diff = np.abs(r.solution.theta[-1] - th_cont).max()
    assert diff <= 0.1 * r.continuum.A
