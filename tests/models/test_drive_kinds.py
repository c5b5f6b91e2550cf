"""A drive kind is its module and one line of the table: a new one, written here into a
temporary folder, is read from a scene, rotates its column or not by its one predicate, and
runs in the lattice ODE and the engine alike, with no other file changed."""

from __future__ import annotations

import copy
import sys
import textwrap

import numpy as np
import pytest
from numpy.testing import assert_allclose

from evs.mjcf_gen import drive_kinds
from evs.mjcf_gen.build import has_rz, structure_key
from evs.mjcf_gen.scene import Scene, SceneError
from evs.models import drives
from evs.models.runs import load_scene, simulate
from evs.models.scene_drive import drive_of, drive_reach

TOY = '''
"""A toy drive kind: a smooth ramp of the column's x, and of its rotation if ``spin``."""
from dataclasses import dataclass

import numpy as np

from evs.mjcf_gen.drive_kinds import DriveKind, Key
from evs.mjcf_gen.units import LENGTH, ROTATION, TIME
from evs.models.drives.base import Drive


def _ramp(t, end, rise):
    """end (1 - cos(pi s)) / 2, s = t / rise clipped to [0, 1], and its two derivatives."""
    s = np.clip(np.asarray(t, dtype=float) / rise, 0.0, 1.0)
    inside = (s > 0) & (s < 1)
    w = np.pi / rise
    return (
        0.5 * end * (1 - np.cos(np.pi * s)),
        0.5 * end * w * np.sin(np.pi * s) * inside,
        0.5 * end * w**2 * np.cos(np.pi * s) * inside,
    )


@dataclass(frozen=True)
class Ramp(Drive):
    u_end: float
    t_rise: float
    theta_end: float

    def displacement(self, t):
        return _ramp(t, self.u_end, self.t_rise)

    def rotation(self, t):
        return _ramp(t, self.theta_end, self.t_rise)


KIND = DriveKind(
    "toy",
    "a smooth ramp of x (and of the rotation, if spin)",
    keys=(
        Key("u_end", "final displacement", LENGTH, "mm"),
        Key("t_rise", "rise time", TIME, "ms"),
        Key("theta_end", "final rotation", ROTATION, "rad", default=0.02),
        Key("spin", "whether it rotates its column", default="yes", choices=("yes", "no")),
    ),
    rotates=lambda v: v["spin"] == "yes",
    signal=lambda v, params: Ramp(v["u_end"], v["t_rise"], v["theta_end"]),
    reach=lambda d: (0.5 * d.t_rise, d.u_end),
)
'''


@pytest.fixture
def toy(tmp_path, monkeypatch):
    """Register ``toy``: its module in a temporary folder of the package, and its line."""
    folder = tmp_path / "drives"
    folder.mkdir()
    (folder / "toy.py").write_text(textwrap.dedent(TOY))
    monkeypatch.setattr(drives, "__path__", [*drives.__path__, str(folder)])
    monkeypatch.setattr(drives, "KINDS", (*drives.KINDS, "toy"))  # the one line
    drives.register_kinds()
    yield drives.DRIVE_KINDS["toy"]
    drive_kinds.DRIVE_KINDS.pop("toy", None)
    sys.modules.pop("evs.models.drives.toy", None)


def _scene(spin: str, **drive) -> Scene:
    raw = copy.deepcopy(load_scene("sample_6x40").raw)
    raw["drive"] = {"kind": "toy", "u_end_mm": 0.5, "t_rise_ms": 2.0, "spin": spin, **drive}
    raw["run"] = {"duration_ms": 4.0, "record_rate_hz": 3000.0}
    return Scene.from_dict(raw, name=f"toy_{spin}")


def test_a_new_kind_is_read_with_its_keys_units_and_predicate(toy):
    s = _scene("yes")
    assert s.drive.kind == "toy" and s.drive.rotates
    assert s.drive.values == {"u_end": 5e-4, "t_rise": 2e-3, "theta_end": 0.02, "spin": "yes"}
    assert not _scene("no").drive.rotates
    with pytest.raises(SceneError, match=r"drive\.u_end: is missing: write one of u_end_m"):
        Scene.from_dict({**_scene("yes").raw, "drive": {"kind": "toy", "t_rise_ms": 1.0}}, name="x")
    with pytest.raises(SceneError, match=r"drive\.u_max_mm is not a key for kind = 'toy' \(it is"):
        _scene("yes", u_max_mm=1.0)
    with pytest.raises(SceneError, match=r"drive\.spin: 'maybe' is not allowed: allowed yes, no"):
        _scene("maybe")
    # its reach is read for the drive-barely-started check
    reach = drive_reach(_scene("yes"))
    assert reach.kind == "toy" and reach.peak_s == pytest.approx(1e-3, rel=1e-15)
    assert reach.reached == 1.0


def test_the_predicate_decides_the_engine_joints_and_every_model_reads_it(toy):
    spin, still = _scene("yes"), _scene("no")
    assert has_rz(spin, 0) and not has_rz(still, 0)
    assert structure_key(spin) != structure_key(still)
    # a kind that does not rotate its column holds it, whatever its signal's rotation
    assert np.all(drive_of(still).rotation(np.linspace(0, 4e-3, 9))[0] == 0)
    assert drive_of(spin).rotation(4e-3)[0] == pytest.approx(0.02, rel=1e-15)


@pytest.mark.parametrize("spin", ["yes", "no"])
def test_a_new_kind_runs_alike_in_the_lattice_and_the_engine(toy, spin):
    """The engine's stage-timed RK4 and the lattice ODE's compiled RK4 take the same steps on
    the same equations: at T_rec/8 they agree to rounding, accumulated over 96 steps. Measured
    (this test), relative to each field's largest: u 1.3e-11, v 1.0e-11, theta 1.0e-11 (spin
    "yes"; 1.1e-11, 8.4e-12, 8.9e-12 with "no"); the bound is ~20x that."""
    scene = _scene(spin)
    eng = simulate(scene, timestep="T_rec/8")
    lat = simulate(scene, model="lattice", method="RK4", timestep="T_rec/8")
    for f in ("u", "v", "theta"):
        a, b = getattr(eng, f), getattr(lat, f)
        assert_allclose(a, b, rtol=0, atol=2.5e-10 * np.abs(b).max(), err_msg=f)
    theta0 = eng.theta[:, :, 0]
    if spin == "yes":  # column 0 follows the ramp in both
        assert_allclose(theta0[-1], 0.02, rtol=1e-12)
    else:
        assert np.all(theta0 == 0) and np.all(lat.theta[:, :, 0] == 0)
    assert np.abs(eng.theta[-1, :, 5]).max() > 1e-4  # the pulse has left the driven column


def test_a_new_kind_drives_the_right_end_alike_in_the_lattice_and_the_engine(toy):
    """``[drive_right]`` reads the new kind's keys and predicate too: the engine gives the last
    column rz joints, and both models agree as at the left end (the same bound; measured
    here: u 8.8e-12, v 8.3e-12, theta 1.0e-11 relative to the largest)."""
    raw = copy.deepcopy(_scene("yes").raw)
    raw["drive_right"], raw["drive"] = raw.pop("drive"), {"kind": "none"}
    scene = Scene.from_dict(raw, name="toy_right")
    assert scene.drive_right.rotates and has_rz(scene, scene.columns - 1)
    eng = simulate(scene, timestep="T_rec/8")
    lat = simulate(scene, model="lattice", method="RK4", timestep="T_rec/8")
    for f in ("u", "v", "theta"):
        a, b = getattr(eng, f), getattr(lat, f)
        assert_allclose(a, b, rtol=0, atol=2.5e-10 * np.abs(b).max(), err_msg=f)
    assert eng.u[-1, 0, -1] == pytest.approx(-5e-4, rel=1e-12)  # pushing toward -x
    assert eng.theta[-1, 0, -1] == pytest.approx(0.02, rel=1e-12)
    assert drive_reach(scene, "drive_right").kind == "toy"
