"""Pulse tracking and maxima on synthetic travelling solitons with a known c and W."""

from __future__ import annotations

import numpy as np
from numpy.testing import assert_allclose

from evs.analysis import profiles
from evs.mjcf_gen.params import normalized_preset
from evs.models.continuum import soliton
from evs.models.trajectory import Trajectory

N = 60


def _synthetic(reflect: bool = False, nt: int = 400, T_end: float = 90.0):
    """theta = A sech^2((X - c T)/W) and U from (11), in normalised units (time_scale 1, a 1);
    with ``reflect``, a mirror pulse comes back from the end X = N - 1."""
    sol = soliton(0.05, normalized_preset(), "energy")
    T = np.linspace(0, T_end, nt)
    X = np.arange(N, dtype=float)
    Xc = 8.0 + sol.c * T[:, None]
    th = sol.theta(X[None, :] - Xc)
    U = sol.U(X[None, :] - Xc)
    if reflect:
        mirror = 2 * (N - 1) - Xc
        th = th + sol.theta(X[None, :] - mirror)
        U = U + sol.U(-(X[None, :] - mirror))
    th3 = th[:, None, :]
    return sol, Trajectory(t=T, u=U[:, None, :], v=np.zeros_like(th3), theta=th3)


def test_track_recovers_speed_and_width():
    sol, traj = _synthetic()
    tr = profiles.track_pulse(traj, row=0, time_scale=1.0)
    # exact profile sampled at integer X: the fit recovers it to the fit's rounding
    assert_allclose(tr.c, sol.c, rtol=1e-6)
    assert_allclose(tr.width, sol.W, rtol=1e-6)
    assert_allclose(tr.amplitude, sol.A, rtol=1e-6)
    # the track stops once the front centre + 2W reaches the far end
    assert tr.centre.max() + 2 * tr.width.max() < N - 1


def test_maxima_ignore_the_reflection():
    sol, traj = _synthetic(reflect=True, nt=600, T_end=140.0)  # the reflection passes back
    squares = [12, 20]  # ahead of the pulse at T = 0 (X_c = 8), and 6 W from the end
    U, V = profiles.maxima(traj, squares, row=0, a=1.0, time_scale=1.0, c=sol.c)
    # the incoming pulse: U^max = 2 g A W, V^max = c g A (S26); sampling at dT = 0.23: 1e-3
    # the reflected front's tail at 4 W from a square at the end of its window: < 0.1%
    assert_allclose(U, sol.U_max, rtol=2e-3)
    assert_allclose(V, sol.V_max, rtol=2e-3)
    U_all, _ = profiles.maxima(traj, squares, row=0, a=1.0, time_scale=1.0, c=None)
    assert np.all(U_all > 1.5 * sol.U_max)  # the whole record mixes in the reflected wave


def test_sech2_fit_with_the_amplitude_held():
    """Held at the true amplitude the fit returns the true centre and width (to rounding);
    held below it, the width comes out wider to keep the pulse's area."""
    X = np.arange(80.0)
    theta = -0.05 * profiles.sech2(X, 1.0, 31.7, 5.9)
    f = profiles.fit_sech2(X, theta, width_guess=5.0, amplitude=0.05)
    assert f.amplitude == -0.05 and f.errors[0] == 0.0
    assert abs(f.centre - 31.7) < 1e-9 and abs(f.width - 5.9) < 1e-9
    assert profiles.fit_sech2(X, theta, width_guess=5.0, amplitude=0.045).width > 5.9 * 1.05
