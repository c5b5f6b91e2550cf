"""Lattice geometry: hinges close at rest, the (S4) sign erratum E1, and the y force of E6."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from evs.mjcf_gen.lattice import Lattice
from evs.mjcf_gen.params import preset


def _lattice(rows=6, cols=40, **kw) -> Lattice:
    p = preset()
    return Lattice(rows, cols, p.theta0, p.l, **kw)


def test_every_hinge_closes_at_rest():
    lat = _lattice()
    gaps = lat.hinge_gaps()
    # geometry only: the closure is exact up to rounding of ~10 mm coordinates (~1e-18 m)
    assert np.abs(gaps).max() <= 1e-12
    h = lat.hinges()
    assert len(h) == 6 * 39 + 5 * 40
    assert h.vertical.sum() == 5 * 40


def test_printed_S4_sign_opens_vertical_hinges_E1():
    lat = _lattice(sign_rule="printed_S4")
    gaps = np.linalg.norm(lat.hinge_gaps(), axis=1)
    h = lat.hinges()
    assert gaps[~h.vertical].max() <= 1e-12  # horizontal hinges still close
    # vertical ones are off by 2 l sin(theta0) = 4.66 mm
    p = preset()
    assert_allclose(gaps[h.vertical], 2 * p.l * np.sin(p.theta0), rtol=1e-12)


def test_spacing_is_10mm():
    assert_allclose(_lattice().a, 10.000e-3, atol=5e-7)


def test_sign_and_vertex_vectors():
    lat = _lattice(3, 4)
    s = lat.sign()
    assert s[0, 0] == 1 and s[0, 1] == -1 and s[1, 0] == -1 and s[1, 1] == 1
    r = lat.vertex_vectors()
    assert_allclose(np.linalg.norm(r, axis=-1), lat.l, rtol=1e-15)
    # right vertex of a + square at angle +theta0
    assert_allclose(np.arctan2(r[0, 0, 0, 1], r[0, 0, 0, 0]), lat.theta0, rtol=1e-14)


def test_rigid_motion_keeps_hinges_closed():
    lat = _lattice(4, 5)
    d = np.broadcast_to(np.array([1e-3, -2e-3]), (*lat.shape, 2))
    assert np.abs(lat.hinge_gaps(d)).max() <= 1e-12


def test_horizontal_springs_push_in_y_E6():
    """E6: with theta_j varying along x, horizontal springs pull squares in y by
    k s [sin(theta_{j+1}+theta0) - sin(theta_{j-1}+theta0)] * l; the chain model's "no y
    motion" is therefore a constraint that carries force."""
    p = preset()
    lat = Lattice(2, 8, p.theta0, p.l)
    rng = np.random.default_rng(1)
    theta = np.repeat(rng.normal(0, 0.05, (1, 8)), 2, axis=0)  # rows tied as in (S2)
    rz = lat.sign() * theta
    gaps = lat.hinge_gaps(rz=rz)
    h = lat.hinges()
    fy = np.zeros(lat.shape)
    # force on vertex a is +k gap, on b is -k gap (zero-rest-length springs)
    np.add.at(fy, (h.ia[~h.vertical], h.ja[~h.vertical]), p.k * gaps[~h.vertical, 1])
    np.add.at(fy, (h.ib[~h.vertical], h.jb[~h.vertical]), -p.k * gaps[~h.vertical, 1])
    j = np.arange(1, 7)
    S = np.sin(theta[0] + p.theta0)
    expected = p.k * p.l * lat.sign()[0, j] * (S[j + 1] - S[j - 1])
    assert_allclose(fy[0, j], expected, rtol=1e-9)
    assert np.abs(expected).max() > 1e-3 * p.k * p.l * 0.05  # not a vanishing effect


@pytest.mark.parametrize("bad", [{"rows": 0}, {"cols": 2.5}, {"theta0": 1.0}, {"l": -1.0}])
def test_lattice_validation(bad):
    kw = {"rows": 2, "cols": 2, "theta0": 0.4, "l": 1.0} | bad
    with pytest.raises(ValueError, match="out of range"):
        Lattice(**kw)
