"""Polarity as an input: the impact and soliton drives push or pull, and rotate their column
either way; at theta0 = 0 the chain is symmetric under theta -> -theta; every model runs
theta0 = 0 and small K; ``meta["launched"]`` is the sign of the rotation a run launched."""

from __future__ import annotations

import copy

import numpy as np
import pytest

from evs.mjcf_gen.scene import Scene, SceneError
from evs.models.runs import load_scene, simulate

RK4 = {"method": "RK4", "timestep": "T_rec/8"}
FLAT = {"lattice.theta0_deg": 0.0, "run.duration_ms": 10.0}


# (settings, bound on u, bound on theta), relative to the largest. Measured on chain_40 at
# theta0 = 0, rotation_rad = +-0.02, 10 ms: the chain 0 and 0 (bit for bit: its forces are even
# in theta there); the lattice ODE's RK4 8.5e-16 and 2.5e-14; the engine 1.8e-13 and 2.0e-11
# (MuJoCo sums its forces in another order). Bounds ~20x those, the chain's at an ulp.
MIRROR = [
    ({"model": "chain", **RK4}, 1e-16, 1e-16),
    ({"model": "lattice", **RK4}, 2e-14, 5e-13),
    ({"model": "engine"}, 4e-12, 4e-10),
]


@pytest.mark.parametrize(("settings", "u_bound", "theta_bound"), MIRROR, ids=lambda x: str(x))
def test_at_theta0_zero_the_other_rotation_is_the_mirror_image(settings, u_bound, theta_bound):
    """The symmetric chain (theta0 = 0: the open lattice, every square alike): a push with the
    column's rotation ramped to +r or to -r launches mirror images, theta -> -theta with u
    unchanged, in the chain (S8), and in the lattice ODE and the engine on the chain scene
    (a row and its mirror image, y fixed)."""
    runs = [
        simulate(load_scene("chain_40", {**FLAT, "drive.rotation_rad": r}), **settings)
        for r in (0.02, -0.02)
    ]
    a, b = runs
    assert np.abs(a.u - b.u).max() <= u_bound * np.abs(a.u).max()
    assert np.abs(a.theta + b.theta).max() <= theta_bound * np.abs(a.theta).max()
    assert np.abs(a.theta[:, :, 5:]).max() > 1e-4  # a rotation has travelled into the chain
    assert (a.meta["launched"]["drive"], b.meta["launched"]["drive"]) == (1, -1)


def test_the_free_strip_at_theta0_zero_is_not_symmetric():
    """In a free 6-row strip the rows move apart in x (the edges have fewer vertical hinges),
    and a vertical hinge's gap couples rz to the rows' relative x (its x-gap is
    ``u_b - u_a + l (sin rz_a + sin rz_b)``): theta -> -theta with u kept is no symmetry there.
    Measured (sample_6x40_noy, dofs x, rz, theta0 = 0, rotation_rad = +-0.02): u differs by
    3.4e-4 of its largest; the claim is that it is far above rounding (> 3e-6)."""
    a, b = (
        simulate(
            load_scene("sample_6x40_noy", {**FLAT, "drive.rotation_rad": r}), **RK4, model="lattice"
        )
        for r in (0.02, -0.02)
    )
    assert np.abs(a.u - b.u).max() > 3e-6 * np.abs(a.u).max()


def _pulse_sign(traj, end: str = "drive") -> int:
    """The sign of the interior's largest |theta| (past the driven columns and their
    neighbours, on the end's half)."""
    n = traj.theta.shape[2]
    th = traj.theta[:, :, 2 : n // 2] if end == "drive" else traj.theta[:, :, n // 2 : n - 2]
    return 1 if th.max() > -th.min() else -1


@pytest.mark.parametrize(
    ("over", "sign"),
    [
        ({}, 1),  # the paper's push launches theta > 0 (theta0 = 25 deg)
        ({"drive.polarity": "tensile"}, -1),  # a pull, theta < 0
    ],
)
@pytest.mark.parametrize("settings", [{"model": "chain"}, {"model": "lattice", **RK4}, {}])
def test_a_tensile_impact_launches_the_sign_meta_says(over, sign, settings):
    traj = simulate(load_scene("chain_40", {**over, "run.duration_ms": 10.0}), **settings)
    assert traj.meta["launched"] == {"drive": sign, "drive_right": None}
    assert _pulse_sign(traj) == sign
    assert np.sign(traj.u[-1, 0, 0]) == sign  # pushed, or pulled


def test_the_soliton_drive_takes_the_rotation_s_sign_and_a_polarity():
    """amplitude_rad's sign is the rotation's, polarity the displacement's; the meta reads the
    sign launched at either end."""
    base = {"run.duration_ms": 10.0}
    for amp, pol, sign in ((0.05, "compressive", 1), (-0.05, "tensile", -1)):
        over = {**base, "drive.amplitude_rad": amp, "drive.polarity": pol}
        traj = simulate(load_scene("soliton_chain", over), model="chain")
        assert traj.meta["launched"]["drive"] == sign == _pulse_sign(traj)
        assert np.sign(traj.u[-1, 0, 0]) == (1 if pol == "compressive" else -1)
    raw = copy.deepcopy(load_scene("chain_40", base).raw)
    raw["drive_right"] = {**raw.pop("drive"), "polarity": "tensile"}  # column 0 held
    traj = simulate(Scene.from_dict(raw, name="pull_right"), model="chain")
    assert traj.meta["launched"] == {"drive": None, "drive_right": -1}
    assert _pulse_sign(traj, "drive_right") == -1
    assert traj.u[-1, 0, -1] > 0  # the last column pulled toward +x, away from the chain
    with pytest.raises(SceneError, match=r"drive\.amplitude_rad = 0\.0 is out of range"):
        load_scene("soliton_chain", {"drive.amplitude_rad": 0.0})


@pytest.mark.parametrize(
    ("name", "settings"),
    [
        ("chain_40", {"model": "chain"}),
        ("chain_40", {"model": "lattice", **RK4}),
        ("chain_40", {}),
        ("sample_6x40", {"model": "lattice", **RK4}),
        ("sample_6x40", {}),
    ],
)
@pytest.mark.parametrize("over", [FLAT, {"lattice.k_theta_N_m_rad": 0.0427 * 0.01}])
def test_every_model_runs_theta0_zero_and_one_percent_of_k_theta(name, settings, over):
    traj = simulate(load_scene(name, {"run.duration_ms": 10.0, **over}), **settings)
    assert np.isfinite(traj.u).all() and np.isfinite(traj.theta).all()
    assert np.abs(traj.u).max() > 1e-3  # the push went in
    assert traj.meta["launched"]["drive"] == (0 if over is FLAT else 1)


def test_the_soliton_drive_is_refused_at_theta0_zero_in_one_line():
    scene = load_scene("soliton_chain", {"lattice.theta0_deg": 0.0})
    with pytest.raises(ValueError, match=r"^drive\.kind = 'soliton' at theta0 = 0: .* impact") as e:
        simulate(scene, model="chain")
    assert "\n" not in str(e.value)
