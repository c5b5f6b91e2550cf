"""Fig. 3(a) numerics: the chain driven by the soliton, fitted at T = 10, 20, 30."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from evs.analysis.procedures import discrete_soliton


@pytest.fixture(scope="module")
def runs():
    from evs.mjcf_gen.params import normalized_preset

    norm = normalized_preset("prl2017")
    return {v: discrete_soliton.run(0.05, norm, v) for v in ("printed", "energy")}


@pytest.fixture(scope="module")
def pairings():
    """(chain, soliton) -> the four pairings of evs.analysis.experiments.pairings."""
    from evs.analysis.experiments import pairings

    return {(p.chain, p.soliton): p for p in pairings.compute().rows}


def test_printed_soliton_matches_the_paper_on_either_chain(pairings, pv):
    """The paper drove its chain with the printed soliton (9), (11), and its c ~ 0.8030,
    W ~ 5.8824 are matched by that soliton on either chain, each with one fit: the printed
    chain's displacement front (measured W_U 5.8989, +0.28%; c +1.27%) and the energy chain's
    rotation pulse (W_theta 5.8934, +0.19%; c -0.77%)."""
    c, W = pv("discrete_numerics.c_numeric"), pv("discrete_numerics.W_numeric")
    pr, en = pairings["printed", "printed"], pairings["energy", "printed"]
    assert c.agrees(pr.c_theta) and W.agrees(pr.W_U)
    assert c.agrees(en.c_theta) and W.agrees(en.W_theta)
    # ... and each chain only with that fit: the other misses by more than the 1% tolerance
    assert not W.agrees(pr.W_theta) and not W.agrees(en.W_U)


def test_energy_soliton_misses_the_papers_width(pairings, pv):
    """Driven by the energy soliton, neither chain gives the paper's W with either fit
    (measured +5.6% / +3.7% printed chain, +3.5% / +1.6% energy chain): the paper's driving
    soliton was the printed one, as it says."""
    W = pv("discrete_numerics.W_numeric")
    for chain in ("printed", "energy"):
        p = pairings[chain, "energy"]
        assert not W.agrees(p.W_theta) and not W.agrees(p.W_U)


def test_with_the_amplitude_held_the_verdict_reverses(pairings, pv):
    """W from the theta fit with its amplitude held at the drive's A = 0.05: the energy soliton
    matches the paper's W on both chains (measured +0.64% printed chain, +0.25% energy chain)
    and the printed soliton misses it on both (-1.06%, -1.47%), the other way round from the
    fit with the amplitude free."""
    W = pv("discrete_numerics.W_numeric")
    for chain, dev in (("printed", 0.0064), ("energy", 0.0025)):
        held = pairings[chain, "energy"].W_theta_held
        assert W.agrees(held) and held / W.value - 1 == pytest.approx(dev, abs=1e-4)
    for chain, dev in (("printed", -0.0106), ("energy", -0.0147)):
        held = pairings[chain, "printed"].W_theta_held
        assert not W.agrees(held) and held / W.value - 1 == pytest.approx(dev, abs=1e-4)
    # held at A, the width is below the free fit's: the free fit's A' is below A
    assert all(p.W_theta_held < p.W_theta for p in pairings.values())


def test_speed_does_not_tell_the_chains_apart(pairings, pv):
    """c is within the paper's 1.5% for all four pairings (measured -0.77% .. +1.34%)."""
    c = pv("discrete_numerics.c_numeric")
    assert all(c.agrees(p.c_theta) and c.agrees(p.c_U) for p in pairings.values())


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
