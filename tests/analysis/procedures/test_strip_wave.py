"""The free strip's solitary-wave iteration (evs.analysis.procedures.strip_wave; the experiment
strip_wave)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from evs.analysis.experiments import strip_wave as experiment
from evs.analysis.procedures import strip_wave as sw
from evs.models.lattice_ode import LatticeODE
from tests.docs_blocks import block


def test_d2_is_the_second_derivative_of_a_front_and_a_pulse():
    # f'' from the differences on each parity (spacing 2), spectrally: a sech^2 pulse and its
    # tanh front (a step: no periodic jump), W = 6, centre between columns. Measured max error
    # 5.9e-5 (pulse) and 1.4e-5 (front) of max |f''|, at the centre; tolerance 2e-3, 30x.
    j = np.arange(-60, 61).astype(float)
    xi = j - 0.3
    W = 6.0
    pulse = 1 / np.cosh(xi / W) ** 2
    front = 1 - np.tanh(xi / W)
    d2_pulse = (2 / W**2) * pulse * (2 - 3 * pulse)
    d2_front = 2 / W**2 * np.tanh(xi / W) * pulse
    parity = (j % 2).astype(int)
    for f, d2 in ((pulse, d2_pulse), (front, d2_front)):
        got = sw._d2(f[None, :], parity)[0]
        assert np.abs(got - d2).max() < 2e-3 * np.abs(d2).max()


@pytest.fixture(scope="module")
def short():
    """Drive A = 0.05, two relaunches of 30 squares after the 60-square launch (~2 s)."""
    return sw.iterate(0.05, iterations=2, travel=30.0)


def test_cut_and_place_give_back_the_window(short):
    # place(cut) gives the window back (its back edge is at mean x = y = 0 already): the same
    # numbers to rounding (measured <= 1e-17); the window must keep its column parity.
    _, prof = short
    ode = LatticeODE(sw._strip(0.05, sw.paper_K(), 160, 2.0, "none"))
    start = sw.OFFSET + prof.parity[0] % 2
    again = sw.cut(ode, sw.place(ode, prof, start), prof.W, start - prof.xi[0])
    for name in ("u", "v", "theta", "u_t", "v_t", "theta_t"):
        a, b = getattr(prof, name), getattr(again, name)
        n = min(a.shape[1], b.shape[1])
        shift = round(again.xi[0] - prof.xi[0])
        assert shift == 0
        np.testing.assert_allclose(b[:, :n], a[:, :n], rtol=0, atol=1e-12)
    with pytest.raises(ValueError, match="parity"):
        sw.place(ode, prof, start + 1)


def test_cutting_does_not_change_what_the_pulse_does():
    # The launched pulse at T_peak + 100, cut and placed at the same columns of a free strip,
    # against the uncut run, both 100 T on. Measured: fitted A 0.0546714 against 0.0546770
    # (1.0e-4 of it), centre 121.7936 against 121.7927. Tolerances 3e-3 of A and 0.03
    # squares, 30x.
    A, K = 0.05, sw.paper_K()
    p = sw.sample_scene(A, K, 2, 1e-3).params
    sol = sw.continuum.soliton(A, p.normalized(), "energy")
    D = 8.0 * sol.W / sol.c + 100
    ode = LatticeODE(sw._strip(A, K, 260, D + 100, "soliton"))
    T, theta, _ = sw._run(ode, np.zeros(2 * ode.nq), D + 100)
    i = int(np.argmin(abs(T - D)))
    _, _, at_cut = sw._run(ode, np.zeros(2 * ode.nq), T[i])  # the same run, to the cut
    prof = sw.cut(ode, at_cut, 6.0)
    lo = round(prof.xi[0] + prof.Xc)
    free = LatticeODE(sw._strip(A, K, 260, 100, "none"))
    _, theta2, _ = sw._run(free, sw.place(free, prof, lo), T[-1] - T[i] + 1e-9)
    a = sw._centre(ode, theta[-1], prof.W)
    b = sw._centre(free, theta2[-1], prof.W)
    assert abs(b[0] - a[0]) < 3e-3 * a[0]
    assert abs(b[1] - a[1]) < 0.03


def test_the_strip_pulse_decays_and_is_slower_than_the_chain(short):
    its, _ = short
    # measured on this short run: A 0.0823 -> 0.0630 -> 0.0565 (launch, two relaunches),
    # c 0.600 -> 0.620 -> 0.625, W 5.9 -> 7.4 -> 8.1; delta 0.58, 0.34; residual 0.71, 0.67,
    # 0.38. The chain's soliton at A = 0.05: c = 0.797.
    A = [it.A for it in its]
    c = [it.c for it in its]
    assert len(its) == 3
    assert A[2] < A[1] < A[0]
    assert its[2].W > its[1].W > its[0].W
    assert all(0.55 < x < 0.7 for x in c)
    assert its[0].residual > 0.1  # the launch is far from a travelling wave (measured 0.71)
    assert math.isnan(its[0].delta) and its[1].delta > 0.1


def test_the_residual_vanishes_for_the_chains_own_soliton():
    # The measure's floor: the mirrored chain's soliton on the lattice ODE, 100 squares from its
    # drive. Measured 1.22e-3 at A = 0.05 (the pulse's own slow drift and the RK4 step, 0.126 T,
    # error ~h^4); the strip's pulse at the same amplitude: 0.2-0.7. Tolerance 5e-3, 4x (the
    # floor is what is tested: it must stay far below the strip's). With c 3% off the same
    # profile fails the equations of motion: measured 0.0606, 50x the floor.
    r, c = sw.chain_residual(0.05)
    assert r < 5e-3
    assert abs(c - 0.79682) < 2e-4  # measured 0.796825 (the chain's fitted c: 0.79690)
    wrong, _ = sw.chain_residual(0.05, c_factor=1.03)
    assert wrong > 10 * r


def test_the_residual_sees_a_wrong_speed():
    _, prof = sw.iterate(0.05, iterations=1, travel=30.0)
    ode = LatticeODE(sw._strip(0.05, sw.paper_K(), 200, 2.0, "none"))
    start = sw.OFFSET + prof.parity[0] % 2
    right = sw.residual(ode, prof, 0.62, start)[0]
    wrong = sw.residual(ode, prof, 0.9, start)[0]
    assert wrong > 2 * right  # measured 2.47 against 0.669 (c = 0.620 fitted: 0.670)


def test_bad_input():
    with pytest.raises(ValueError, match=r"A_drive = 0\.5"):
        sw.iterate(0.5)
    with pytest.raises(ValueError, match="iterations = 0"):
        sw.iterate(0.05, iterations=0)
    with pytest.raises(ValueError, match="A = -1"):
        sw.chain_residual(-1.0)


def test_json_keys_and_table():
    r = experiment.compute(amplitudes=(0.05,), iterations=1)
    js = r.to_json()
    for key in ("amplitudes", "c", "W", "converged", "residual", "chain_c", "chain_W"):
        assert len(js[key]) == 1, key
    assert js["converged"] == [False]
    assert abs(js["chain_c"][0] - 0.7969) < 1e-3  # discrete_soliton.run, measured 0.79690
    assert "| 0.05 | 1 |" in r.markdown()


@pytest.mark.slow
def test_the_docs_table_is_the_experiments():
    # ~40 s: the ten amplitudes, six relaunches each
    r = experiment.compute()
    assert block("strip_wave") == r.markdown() + "\n"
    # what docs/results.md says of it. No amplitude converges: the pulse's amplitude falls at
    # every relaunch at every amplitude (p measured 0.10-0.64; > 0.05 is what "decays" needs);
    # c measured 0.632-0.646 (+-0.02: "nearly independent of A, far below the chain's");
    # residual 0.06-0.52 against the chain's 2.7e-4-1.2e-3 at A <= 0.05 (>= 110x).
    assert not r.converged.any()
    assert (r.decay > 0.05).all()
    for row in r.history["A"]:
        a = row[1:][np.isfinite(row[1:])]
        assert (np.diff(a) < 0).all()
    assert (np.abs(r.c - 0.639) < 0.02).all()
    assert (r.c < r.chain_c - 0.1).all()
    small = r.amplitudes <= 0.05
    assert (r.chain_residual[small] < 5e-3).all()
    assert (r.residual[small] > 50 * r.chain_residual[small]).all()
    # the smallest amplitude, closest to keeping its shape: residual measured 0.026-0.059 at
    # every iteration, delta 0.053-0.066 (the docs: "0.03-0.06", "0.05")
    assert r.amplitudes[0] == 0.005
    assert 0.02 < np.nanmin(r.history["residual"][0]) < np.nanmax(r.history["residual"][0]) < 0.07
    assert 0.04 < np.nanmin(r.history["delta"][0]) < np.nanmax(r.history["delta"][0]) < 0.08
