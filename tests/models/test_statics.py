"""(S35)-(S37) against a slow compression in the engine, and Fig. S7's 'no soliton' claim."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from evs.analysis.experiments import figS7, figS9
from evs.models import engine, statics
from evs.models.runs import load_scene


def test_force_strain_small_rotation_limit():
    from evs.mjcf_gen.params import preset

    p = preset()
    th = np.array([1e-6])
    F, eps = statics.force_strain(th, p)
    # F ~ 4 k_theta theta / (l sin theta0); eps ~ theta (2K/sin theta0 + sin theta0)
    assert_allclose(F, 4 * p.k_theta * th / (p.l * np.sin(p.theta0)), rtol=1e-5)
    assert_allclose(eps, th * (2 * p.K / np.sin(p.theta0) + np.sin(p.theta0)), rtol=1e-5)


def test_quasistatic_engine_follows_S36_S37():
    """The engine compresses two mirrored rows (y free: the laterally periodic lattice) over
    0.25 s, 30x the wave transit time; in the middle square, F(theta) and eps(theta) follow
    (S36)-(S37) while the state stays homogeneous. The ramp's start-up ringing is an absolute
    error, ~0.05 N in F and ~3e-4 in strain (measured 0.054 N, 2.6e-4); the relative part
    bounds the quasi-static (inertial) error, measured 0.9% in F and 0.35% in eps."""
    scene = load_scene("quasistatic_mirror")
    traj = engine.simulate(scene)
    theta, F, eps = figS9.measured(traj, scene)
    ok = figS9.homogeneous_window(traj)
    assert ok.sum() > 50 and theta[ok].max() > 0.1
    Fa, ea = statics.force_strain(theta[ok], scene.params)
    assert_allclose(F[ok], Fa, rtol=1e-2, atol=0.06)
    assert_allclose(eps[ok], ea, rtol=5e-3, atol=3e-4)


@pytest.mark.parametrize("B", [20.0, 10.0, 5.0])
def test_sech_inputs_form_no_soliton(B):
    """Fig. S7: the sech input's pulse keeps changing amplitude and width over ~100 squares,
    while the soliton-matched drive's stays within 0.5%."""
    d = figS7.drift(figS7.sech_response(B))
    ref = figS7.drift(figS7.soliton_response())
    assert abs(ref["amplitude_change"]) < 5e-3 and abs(ref["width_change"]) < 5e-3
    assert abs(d["amplitude_change"]) > 0.05 or abs(d["width_change"]) > 0.05


def test_figS9_says_its_contact_warning_is_expected(tmp_path, monkeypatch, capfd):
    """The run goes past the contact limit on purpose: a line before its warning says so, and a
    cached run prints neither."""
    monkeypatch.setenv("EVS_CACHE", str(tmp_path))
    figS9.compute()
    err = capfd.readouterr().err
    assert err.index(figS9.EXPECTED_WARNING) < err.index("past the contact limit")
    figS9.compute()
    assert capfd.readouterr().err == ""
