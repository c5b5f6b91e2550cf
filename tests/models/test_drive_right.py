"""A drive at the last column (``[drive_right]``), alone or with column 0's.

- The scene reads it with the keys of ``[drive]``; it cannot go with ``right = "fixed"``.
- The compile-once structure key says which ends are driven (and whether each rotates).
- Mirror: ``[drive]`` of kind none holds column 0 (x, y, rz: a clamp), so the mirror image of a
  left-driven run with its right end clamped (``right = "fixed"``) is the run driven from the
  right only, ``u_j -> -u_{N-1-j}``, ``theta_j -> theta_{N-1-j}``, ``v_j -> v_{N-1-j}`` on an
  even number of columns (:class:`evs.models.drives.Mirrored`). Every model gives it to
  rounding, for every drive kind.
- Cross-checks with drives at both ends (the pulses collide inside the record): engine against
  the lattice ODE, and the lattice on the chain scene against the chain model, with the bounds
  of the left-drive cross-checks (evs.analysis.experiments.crosscheck).
"""

from __future__ import annotations

import copy

import numpy as np
import pytest

from evs.analysis import sweep
from evs.analysis.experiments.crosscheck import tolerance
from evs.mjcf_gen.build import has_rz, has_y, structure_key
from evs.mjcf_gen.params import normalized_preset
from evs.mjcf_gen.scene import Scene, SceneError
from evs.models.chain import Chain
from evs.models.drives import Drive, Impact, Mirrored
from evs.models.runs import load_scene, simulate

IMPACT_R = {"kind": "impact", "u_max_mm": 3.11, "v_max_mm_s": 1000.0}
BOTH = {f"drive_right.{k}": v for k, v in IMPACT_R.items()}

# The mirror of a run, relative to its max |u| (u, v) or max |theta|. The lattice ODE's compiled
# RK4 differs from its mirror by rounding only: measured 2.8e-14 (u), 1.0e-13 (theta) on
# chain_40 and 2.9e-14, 4.4e-14 (v 1.0e-14) on the 6 x 40 sample over 6 ms.
MIRROR_LATTICE = 1e-12
# The engine (MuJoCo) works in world coordinates: the mirrored squares sit ~0.3 m from the
# origin, where an ulp is 5.6e-17 m against the ~1e-18 m hinge gaps, so its rounding is the
# larger: measured 1.1e-12 (u), 1.1e-11 (theta) on chain_40, 2.7e-12, 4.9e-12 (v 1.5e-12) on
# the sample.
MIRROR_ENGINE_U = 3e-11
MIRROR_ENGINE_THETA = 3e-10
# The chain (S8), DOP853 at rtol 1e-11: its step sequence follows the error norm, which a
# mirror permutes and flips in sign only; measured 0 (to the bit) on 40 squares.
MIRROR_CHAIN = 1e-12

# Both ends driven: the bounds of the left-drive cross-checks (crosscheck.CHECKS, set from the
# RK4 dt^4 error and the DOP853 rtol 1e-11). Measured with a right drive: engine vs lattice
# 1.7e-9 (u, 6 x 40, 20 ms, pulses collide), lattice vs chain 3.1e-13 (u, chain_40, 20 ms).
ENGINE_VS_LATTICE = tolerance("test_engine_matches_lattice_ode_full_sample")
LATTICE_VS_CHAIN = tolerance("test_lattice_on_chain_scene_is_the_energy_chain")
ENGINE_VS_LATTICE_THETA = 1e-6  # as tests/models/test_engine.py; measured 4.6e-8 here


def _mirrored(scene: Scene) -> tuple[Scene, Scene]:
    """(left-driven with the right end clamped, its mirror: driven from the right only)."""
    raw = copy.deepcopy(scene.raw)
    raw.setdefault("physics", {})["right"] = "fixed"
    left = Scene.from_dict(raw, name="left", source=scene.source)
    raw = copy.deepcopy(scene.raw)
    raw["drive_right"] = raw.pop("drive")
    raw["drive"] = {"kind": "none"}
    return left, Scene.from_dict(raw, name="right", source=scene.source)


def _mirror_error(a, b) -> tuple[float, float, float]:
    """(u, v, theta) differences of ``b`` from the mirror image of ``a``, relative."""
    du = np.abs(a.u + b.u[:, :, ::-1]).max() / np.abs(a.u).max()
    dv = np.abs(a.v - b.v[:, :, ::-1]).max() / np.abs(a.u).max()
    dth = np.abs(a.theta - b.theta[:, :, ::-1]).max() / np.abs(a.theta).max()
    return float(du), float(dv), float(dth)


# ---- the scene -----------------------------------------------------------------------------
def test_a_scene_reads_drive_right_with_the_keys_of_drive():
    s = load_scene("chain_40", BOTH)
    assert s.right_driven and s.drive_right.kind == "impact"
    assert s.drive_right.values["u_max"] == pytest.approx(3.11e-3, rel=1e-15)
    assert load_scene("chain_40").drive_right.kind == "none"
    assert not load_scene("chain_40").right_driven
    # a new unit spelling replaces the old one, as in [drive]
    s2 = s.with_overrides({"drive_right.u_max_m": 0.002})
    assert s2.drive_right.values["u_max"] == 0.002 and "u_max_mm" not in s2.raw["drive_right"]


@pytest.mark.parametrize(
    ("over", "message"),
    [
        ({"drive_right.kind": "hammer"}, "drive_right.kind: 'hammer' is not allowed"),
        ({"drive_right.kind": "impact", "drive_right.u_max_mm": 1.0}, "drive_right.v_max"),
        ({**BOTH, "drive_right.B": 3.0}, "drive_right.B is not a key for kind = 'impact'"),
        ({**BOTH, "physics.right": "fixed"}, "which physics.right = 'fixed' clamps"),
        (
            {**BOTH, "lattice.defects": [{"row": 0, "column": 39, "mass_factor": 2.0}]},
            "in the last column, which [drive_right] drives: allowed column 1..38",
        ),
    ],
)
def test_bad_drive_right_is_refused_in_one_line(over, message):
    with pytest.raises(SceneError) as err:
        load_scene("chain_40", over)
    assert message in str(err.value) and "\n" not in str(err.value)


def test_a_fixed_right_end_without_a_right_drive_still_loads():
    s = load_scene("chain_40", {"physics.right": "fixed", "drive_right.kind": "none"})
    assert s.physics.right == "fixed" and not s.right_driven


def test_the_structure_key_covers_which_ends_are_driven():
    base = load_scene("chain_40")
    right = load_scene("chain_40", BOTH)
    sol = load_scene("chain_40", {"drive_right.kind": "soliton", "drive_right.amplitude_rad": 0.05})
    keys = {structure_key(s) for s in (base, right, sol)}
    assert len(keys) == 3  # none, driven (x), driven and rotated (x, rz)
    # the drive's values are field values: the same structure
    assert structure_key(right.with_overrides({"drive_right.u_max_mm": 2.0})) == structure_key(
        right
    )
    last = base.columns - 1
    assert has_rz(base, last) and not has_rz(right, last) and has_rz(sol, last)
    six = load_scene("sample_6x40", BOTH)
    assert has_y(load_scene("sample_6x40"), last) and not has_y(six, last)


def test_drive_right_is_a_sweep_axis():
    spec = sweep.load_spec(
        {
            "base": "chain_40",
            "model": {"model": "chain"},
            "set": {"run.duration_ms": 2.0, **BOTH},
            "axes": {"drive_right.u_max_mm": [2.0, 3.0]},
            "metrics": [{"name": "maxima", "squares": [1, 10], "row": 0}],
        }
    )
    assert [r.scene.drive_right.values["u_max"] for r in spec.runs] == [2e-3, 3e-3]
    assert len({r.key for r in spec.runs}) == 2


# ---- the mirror ----------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["chain_40", "sample_6x40"])
def test_right_only_drive_is_the_mirror_image_lattice_and_engine(name):
    left, right = _mirrored(load_scene(name, {"run.duration_ms": 6.0}))
    lat = {"model": "lattice", "method": "RK4", "timestep": "T_rec/16"}
    du, dv, dth = _mirror_error(simulate(left, **lat), simulate(right, **lat))
    assert max(du, dv, dth) <= MIRROR_LATTICE, (du, dv, dth)
    eng = {"model": "engine", "timestep": "T_rec/16"}
    du, dv, dth = _mirror_error(simulate(left, **eng), simulate(right, **eng))
    assert du <= MIRROR_ENGINE_U and dv <= MIRROR_ENGINE_U and dth <= MIRROR_ENGINE_THETA


def test_right_only_drive_is_the_mirror_image_chain():
    """(S8) directly: square 0 held (``Drive()``) and square n-1 driven, against square 0
    driven and square n-1 held (``Mirrored(Drive())``, the clamp)."""
    ch = Chain(n=40, norm=normalized_preset("prl2017"), variant="energy")
    d = Impact(u_max=0.5, v_max=0.4)  # normalised: U in a, T in sqrt(m/k)
    T = np.linspace(0.0, 60.0, 121)
    kw = {"T_eval": T, "rtol": 1e-11, "atol": 1e-13}
    a = ch.simulate(60.0, drive=d, drive_right=Mirrored(Drive()), **kw)
    b = ch.simulate(60.0, drive=Drive(), drive_right=Mirrored(d), **kw)
    assert np.abs(a.U + b.U[:, ::-1]).max() <= MIRROR_CHAIN * np.abs(a.U).max()
    assert np.abs(a.theta - b.theta[:, ::-1]).max() <= MIRROR_CHAIN * np.abs(a.theta).max()


@pytest.mark.parametrize(
    "drive",
    [
        {"kind": "soliton", "amplitude_rad": 0.05, "lead_widths": 4.0},
        {"kind": "sech", "B": 10.0, "T_peak": 40.0, "amplitude_a": 0.3},
        {"kind": "table", "file": "u1.csv"},
    ],
    ids=["soliton", "sech", "table"],
)
def test_every_drive_kind_works_at_the_right_end(drive, tmp_path):
    """Each kind at the right end is the mirror of the same kind at column 0 (lattice RK4 and
    the engine), so it pushes toward -x (u < 0 at the last column)."""
    t = np.linspace(0.0, 6e-3, 61)
    np.savetxt(tmp_path / "u1.csv", np.c_[t, 2e-3 * np.sin(np.pi * t / 6e-3) ** 2], delimiter=",")
    raw = copy.deepcopy(load_scene("chain_40").raw)
    raw["drive"] = drive
    raw["run"]["duration_ms"] = 5.0
    scene = Scene.from_dict(raw, name="k", source=str(tmp_path / "k.toml"))
    left, right = _mirrored(scene)
    lat = {"model": "lattice", "method": "RK4", "timestep": "T_rec/16"}
    a, b = simulate(left, **lat), simulate(right, **lat)
    assert max(_mirror_error(a, b)) <= MIRROR_LATTICE
    assert b.u[:, :, -1].min() < -0.1 * np.abs(a.u).max()  # pushed toward -x
    eng = {"model": "engine", "timestep": "T_rec/16"}
    du, _, dth = _mirror_error(simulate(left, **eng), simulate(right, **eng))
    assert du <= MIRROR_ENGINE_U and dth <= MIRROR_ENGINE_THETA


# ---- cross-checks with both ends driven ----------------------------------------------------
def test_both_ends_driven_engine_matches_lattice_ode():
    """The 6 x 40 sample over 20 ms, impacts at both ends: the pulses meet in the middle.
    RK4 at T_rec/32 (measured 1.7e-9 of u, 4.6e-8 of theta) against DOP853 at rtol 1e-11."""
    s = load_scene("sample_6x40", BOTH)
    ref = simulate(s, model="lattice", rtol=1e-11, atol=1e-15)
    eng = simulate(s, model="engine", timestep="T_rec/32")
    assert np.abs(eng.u - ref.u).max() <= ENGINE_VS_LATTICE * np.abs(ref.u).max()
    assert np.abs(eng.theta - ref.theta).max() <= ENGINE_VS_LATTICE_THETA * np.abs(ref.theta).max()
    assert ref.u[-1, :, -1].max() < 0 < ref.u[-1, :, 0].min()  # pushed from both ends


def test_both_ends_driven_lattice_on_chain_scene_is_the_chain():
    """chain_40 over 20 ms, impacts at both ends (measured 3.1e-13 of u)."""
    s = load_scene("chain_40", BOTH)
    lat = simulate(s, model="lattice", rtol=1e-11, atol=1e-15)
    ch = simulate(s, model="chain", variant="energy", rtol=1e-11, atol=1e-13)
    assert np.abs(lat.u - ch.u).max() <= LATTICE_VS_CHAIN * np.abs(ch.u).max()
    # the drive itself, to the rounding of the chain's normalisation (U a, T sqrt(m/k))
    np.testing.assert_allclose(ch.u[:, :, -1], lat.u[:, :, -1], rtol=1e-14, atol=0)
    assert ch.u[-1, 0, -1] == pytest.approx(-3.11e-3, rel=1e-6)
