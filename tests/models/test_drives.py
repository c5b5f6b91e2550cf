"""Drive signals: analytic derivatives, the tanh impact's maxima, and the CSV table."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from evs.mjcf_gen.params import preset
from evs.models.continuum import soliton
from evs.models.drives import Impact, Scaled, Sech, SolitonMatched, Table, start_from_rest


def _check_derivatives(fn, t, scale):
    h = 1e-6 * scale
    _, v, a = fn(t)
    xp, vp, _ = fn(t + h)
    xm, vm, _ = fn(t - h)
    # central differences: error ~ h^2 x''' and eps x / h
    assert_allclose(v, (xp - xm) / (2 * h), rtol=1e-6, atol=1e-6 * np.abs(v).max())
    assert_allclose(a, (vp - vm) / (2 * h), rtol=1e-6, atol=1e-6 * np.abs(a).max())


def test_impact_maxima_and_derivatives():
    d = Impact(u_max=4.10e-3, v_max=1.166, t0=10e-3)
    t = np.linspace(0, 60e-3, 60001)
    u, v, _ = d.displacement(t)
    # tau = 1.76 ms: u is within 1 - tanh(28) ~ 1e-24 of u_max at 60 ms; the sampled peak of v
    # is within (dt/tau)^2 ~ 3e-7 of v_max
    assert_allclose(u.max(), 4.10e-3, rtol=1e-12)
    assert_allclose(v.max(), 1.166, rtol=1e-6)
    _check_derivatives(d.displacement, t[1:-1:50], 1e-3)
    assert_allclose(d.rotation(t)[0], 0.0, atol=0)


def test_sech_and_soliton_derivatives(norm):
    _check_derivatives(Sech(B=5.0, T_peak=20.0).displacement, np.linspace(0, 40, 50), 1.0)
    drv = SolitonMatched.of(soliton(0.05, norm, "printed"), T_peak=30.0)
    T = np.linspace(0, 60, 61)
    _check_derivatives(drv.displacement, T, 1.0)
    _check_derivatives(drv.rotation, T, 1.0)
    assert_allclose(drv.rotation(30.0)[0], 0.05, rtol=1e-15)


def test_scaled_is_the_same_motion():
    p = preset()
    d = Impact(u_max=4.10e-3, v_max=1.166, t0=2e-3)
    s = Scaled(d, length=p.a, time=p.time_scale)
    T = np.linspace(0, 30, 7)
    u, v, a = d.displacement(T * p.time_scale)
    U, V, A = s.displacement(T)
    assert_allclose(U, u / p.a, rtol=1e-15)
    assert_allclose(V, v * p.time_scale / p.a, rtol=1e-15)
    assert_allclose(A, a * p.time_scale**2 / p.a, rtol=1e-15)


def test_table_interpolates_smoothly(tmp_path):
    d = Impact(u_max=1.0, v_max=1.0, t0=3.0)
    t = np.linspace(0, 6, 601)
    path = tmp_path / "u1.csv"
    np.savetxt(path, np.c_[t, d.displacement(t)[0]], delimiter=",", header="t_s,u_m")
    tab = Table.from_csv(path)
    tt = np.linspace(0.5, 5.5, 37)
    # cubic spline of a smooth signal at spacing 0.01: error ~ h^4 u'''' ~ 1e-8
    assert_allclose(tab.displacement(tt)[0], d.displacement(tt)[0], atol=1e-7)
    assert_allclose(tab.displacement(tt)[1], d.displacement(tt)[1], atol=1e-5)


def test_table_rejects_non_increasing_time(tmp_path):
    path = tmp_path / "bad.csv"
    path.write_text("t,u\n0,0\n1,1\n2,2\n2,3\n4,4\n")
    with pytest.raises(ValueError, match="does not increase at data row 4"):
        Table.from_csv(path)


@pytest.mark.parametrize("bad", [{"u_max": -1.0}, {"v_max": 0.0}, {"t0": float("nan")}])
def test_impact_validation(bad):
    with pytest.raises(ValueError, match="out of range"):
        Impact(**({"u_max": 1.0, "v_max": 1.0, "t0": 1.0} | bad))


def test_impact_without_t0_starts_from_rest():
    """No t0: the one rule, t0 = 3 tau, and the drive is at rest at t = 0 (u 0.25% of u_max,
    v 1% of v_max)."""
    d = Impact(u_max=4.10e-3, v_max=1.166)
    assert d.t0 == start_from_rest(4.10e-3, 1.166) == 3.0 * d.tau
    u, v, _ = d.displacement(0.0)
    assert_allclose(u / d.u_max, (1 - np.tanh(3.0)) / 2, rtol=1e-12)
    assert u / d.u_max < 2.5e-3 and v / d.v_max < 1e-2
    with pytest.raises(ValueError, match=r"v_max = 0\.0 is out of range"):
        Impact(u_max=1.0, v_max=0.0)
