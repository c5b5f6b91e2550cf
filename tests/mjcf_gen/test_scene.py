"""Scene TOML: validation with file and key in every message, units, overrides."""

from __future__ import annotations

import math

import pytest

from evs.mjcf_gen.scene import Scene, SceneError
from evs.models.runs import shipped_scenes

BASE = {
    "lattice": {"rows": 2, "columns": 5},
    "drive": {"kind": "impact", "u_max_mm": 1.0, "v_max_mm_s": 100.0},
    "run": {"duration_ms": 1.0},
}


def _scene(**sections):
    raw = {k: dict(v) for k, v in BASE.items()}
    for section, values in sections.items():
        raw.setdefault(section, {}).update(values)
    return Scene.from_dict(raw, name="t", source="t.toml")


def test_shipped_scenes_load():
    names = {p.stem for p in shipped_scenes()}
    assert {"sample_6x40", "sample_6x40_noy", "chain_40", "soliton_chain"} <= names
    s = Scene.load(next(p for p in shipped_scenes() if p.stem == "sample_6x40"))
    assert (s.rows, s.columns) == (6, 40)
    assert s.physics.dofs == ("x", "y", "rz")
    assert math.isclose(s.drive.values["u_max"], 4.10e-3, rel_tol=1e-15)
    assert math.isclose(s.drive.values["v_max"], 1.166, rel_tol=1e-15)
    assert math.isclose(s.run.duration, 20e-3, rel_tol=1e-15)
    assert s.run.record_rate_hz == 3000.0


def test_units_are_converted():
    s = _scene(lattice={"k_N_m": 1000.0, "J_g_mm2": 20.0, "theta0_deg": 20.0})
    assert s.params.k == 1000.0
    assert math.isclose(s.params.J, 20e-9, rel_tol=1e-15)
    assert math.isclose(s.params.theta0, math.radians(20.0), rel_tol=1e-15)


@pytest.mark.parametrize(
    ("sections", "message"),
    [
        ({"run": {"speed": 1}}, "t.toml: run.speed is not a key: allowed integrator"),
        ({"lattice": {"k": 5.0}}, "lattice.k: has no unit: write one of k_N_m"),
        ({"drive": {"u_max": 1.0}}, "drive.u_max: has no unit: write one of u_max_m, u_max_mm"),
        ({"lattice": {"k_N_m": -1.0}}, "lattice.k_N_m = -1.0 is out of range: allowed > 0"),
        ({"lattice": {"rows": 0}}, "lattice.rows: 0 is out of range"),
        ({"physics": {"dofs": ["x"]}}, "physics.dofs: ['x'] is not allowed"),
        ({"physics": {"lateral": "helical"}}, "allowed free, chain, mirror, periodic"),
        ({"run": {"integrator": "RK45"}}, "allowed RK4, Euler, implicitfast, mujoco-RK4"),
        ({"run": {"timestep": -1.0}}, "run.timestep = -1.0 s is out of range"),
        ({"run": {"timestep": 1e-3, "record_rate_hz": 3000.0}}, "above 1/timestep"),
        ({"run": {"fields": ["u", "stress"]}}, "run.fields: ['stress'] is not allowed"),
        ({"drive": {"kind": "hammer"}}, "drive.kind: 'hammer' is not allowed"),
        ({"physics": {"lateral": "chain"}}, "lateral = 'chain' needs dofs"),
        (
            {"drive": {"kind": "table", "file": "nope.csv"}},
            "drive.u_max_mm is not a key for kind = 'table' (it is for kind = 'impact')",
        ),
        ({"drive": {"v_max_mm_s": 0.0}}, "drive.v_max_mm_s = 0.0 is out of range: allowed > 0"),
    ],
)
def test_bad_scenes_name_file_and_key(sections, message):
    with pytest.raises(SceneError, match=None) as exc:
        _scene(**sections)
    assert message in str(exc.value)
    assert "t.toml" in str(exc.value)


def test_chain_needs_two_rows():
    with pytest.raises(SceneError, match="allowed 2"):
        _scene(lattice={"rows": 3}, physics={"lateral": "chain", "dofs": ["x", "rz"]})


def test_overrides_and_hash():
    s = _scene()
    t = s.with_overrides(["run.timestep=1e-5", "run.integrator=Euler", "drive.u_max_m=0.002"])
    assert t.run.timestep == 1e-5 and t.run.integrator == "Euler"
    assert t.drive.values["u_max"] == 0.002  # the _m spelling replaced the _mm one
    assert t.content_hash() != s.content_hash()
    assert s.with_overrides([]).content_hash() == s.content_hash()
    with pytest.raises(SceneError, match=r"override 'nope': expected 'section\.key=value'"):
        s.with_overrides(["nope"])
    with pytest.raises(SceneError, match=r"allowed section\.key"):
        s.with_overrides(["foo.bar=1"])


def test_chain_hinge_weights():
    s = _scene(physics={"lateral": "chain", "dofs": ["x", "rz"]})
    h, w = s.hinges()
    assert set(w[h.vertical]) == {2.0} and set(w[~h.vertical]) == {1.0}


def test_impact_t0_is_auto_by_default():
    """No t0 and ``t0_ms = "auto"`` are the same drive: t0 left to the one rule (3 tau); the
    shipped impacts say ``"auto"``."""
    for drive in ({}, {"t0_ms": "auto"}, {"t0_s": "auto"}):
        assert _scene(drive=drive).drive.values["t0"] is None
    assert _scene(drive={"t0_ms": 2.0}).drive.values["t0"] == pytest.approx(2e-3, rel=1e-15)
    for p in shipped_scenes():
        s = Scene.load(p)
        if s.drive.kind == "impact":
            assert s.raw["drive"]["t0_ms"] == "auto", p.name
