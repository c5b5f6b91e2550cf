"""Compile-once cannot go stale: every scene key of docs/scenes.md's table either changes the
compiled structure's key, or a run on the reused (cached) structure is bit for bit a run on a
fresh compile. The table is read by tests/system/test_docs.py's parser, so a new key is checked as
soon as it is documented (and test_docs checks that every key the readers accept is)."""

from __future__ import annotations

import copy
from typing import Any

import numpy as np
import pytest

from evs.mjcf_gen.build import FieldMap, FieldValues, build_spec, set_fields, structure_key
from evs.mjcf_gen.scene import Scene, SceneError
from evs.models import engine
from tests.system.test_docs import Key, _base, _drop, _key_table, _load, _meaning, _put

# Small and short, so that ~40 keys x 2 bases x 3 runs stay fast; big enough that every example
# of the table fits (defects at row 2, column 20; periodic lateral needs an even row count).
SMALL = {"lattice": {"rows": 4, "columns": 24}, "run": {"duration_ms": 1.0}}
# The bases: every key is changed from each. "contact" has the collision and visual geoms,
# whose sizes come from the preset's geometry (edge, thickness, copper radius).
BASES = {"plain": {}, "contact": {"physics": {"contact": True, "visual": True}}}


@pytest.fixture(scope="module")
def where(tmp_path_factory) -> str:
    """A scene file's path whose folder holds every CSV the table names and, for each, another
    one (``other_<name>``: another drive table) to change ``drive.file`` to."""
    folder = tmp_path_factory.mktemp("scene")
    t = np.linspace(0, 10e-3, 11)
    for k in _key_table():
        for ex in k.examples:
            if isinstance(ex, str) and ex.endswith(".csv"):
                for name, slope in ((ex, 1e-4), (f"other_{ex}", 2e-4)):
                    np.savetxt(folder / name, np.c_[t, slope * t], delimiter=",", header="t_s,u_m")
    return str(folder / "scene.toml")


def _small(raw: dict, extra: dict) -> dict:
    raw = copy.deepcopy(raw)
    for section, values in SMALL.items():
        raw.setdefault(section, {}).update(values)
    for section, values in extra.items():
        raw.setdefault(section, {}).update(values)
    return raw


def _kind_of(key: Key) -> str:
    return key.when or _row_kind_default()


def _row_kind_default() -> str:
    return next(k for k in _key_table() if k.spellings == ("kind",)).examples[0]


def _candidates(key: Key) -> list[tuple[str, Any]]:
    """(spelling, value) to try, in order: the table's examples, then valid different values
    where an example is the default (the other boolean, a number 10 % larger, another CSV)."""
    out = list(zip(key.spellings, key.examples, strict=True))
    for s, v in out[:]:
        if isinstance(v, bool):
            out.append((s, not v))
        elif isinstance(v, float):
            out.append((s, 1.1 * v))
        elif isinstance(v, str) and v.endswith(".csv"):
            out.append((s, f"other_{v}"))
    return out


def _changed(key: Key, base_raw: dict, where: str) -> tuple[Scene, Scene]:
    """The base scene and the first candidate value of ``key`` that loads and changes what
    the scene means (the top-level description changes nothing by design)."""
    base = _load(base_raw, where)
    for spelling, value in _candidates(key):
        raw = copy.deepcopy(base_raw)
        _drop(raw, key)
        _put(raw, key.section, spelling, value)
        try:
            scene = _load(raw, where)
        except SceneError:
            continue  # this example needs another base (e.g. a key of another drive kind)
        if key.spellings == ("description",) or _meaning(scene) != _meaning(base):
            return base, scene
    raise AssertionError(f"no example of {key.section}.{key.spellings[0]} changes the scene")


def _outcome(scene: Scene) -> tuple:
    """What an engine run of ``scene`` gives: its arrays and the timestep and omega_max it ran
    with, or the error it raised (type and message)."""
    try:
        traj = engine.simulate(scene, progress=False, announce=False)
    except (ValueError, RuntimeError) as err:
        return ("error", type(err).__name__, str(err))
    arrays = [traj.t, traj.u, traj.v, traj.theta]
    if traj.energy is not None:
        arrays.append(traj.energy)
    return ("run", traj.meta["timestep"], traj.meta["omega_max"], *(a.tobytes() for a in arrays))


def _assert_not_stale(base: Scene, changed: Scene) -> None:
    if structure_key(changed) != structure_key(base):
        return  # a fresh compile anyway
    engine.clear_cache()
    fresh = _outcome(changed)
    engine.clear_cache()
    _outcome(base)  # the cache now holds the base's structure (or nothing, if it was refused)
    reused = _outcome(changed)
    assert reused[:3] == fresh[:3], f"reused {reused[:3]} != fresh {fresh[:3]}"
    assert reused == fresh, "a run on the reused structure differs from a fresh compile"


CASES = [(b, k) for b in BASES for k in _key_table()]


@pytest.mark.parametrize(
    ("base_name", "key"),
    CASES,
    ids=[f"{b}-{k.section}.{k.spellings[0]}" for b, k in CASES],
)
def test_a_changed_key_recompiles_or_reuses_bit_for_bit(base_name, key, where):
    base_raw = _small(_base(_kind_of(key)), BASES[base_name])
    if key.spellings == ("kind",):  # every other drive kind, each from its own smallest scene
        base = _load(base_raw, where)
        for kind in sorted({k.when for k in _key_table() if k.when} - {base.drive.kind}):
            other = _load(_small(_base(kind), BASES[base_name]), where)
            _assert_not_stale(base, other)
        return
    _assert_not_stale(*_changed(key, base_raw, where))


# a new value for every model value of FieldValues (what set_fields writes)
FIELD_CHANGES = {
    "lattice.m_g": 2.5,
    "lattice.J_g_mm2": 20.0,
    "lattice.k_N_m": 15000.0,
    "lattice.k_theta_N_m_rad": 0.05,
    "lattice.defects": [{"row": 1, "column": 3, "mass_factor": 2.0}],
    "physics.damping_N_m_s_rad": 5e-6,
}


def test_the_stability_key_follows_every_field_value():
    """engine._stability_key is derived from FieldValues (what set_fields writes): a scene
    that changes any model value changes the key, and one that changes none keeps it."""
    raw = _small(_base(_row_kind_default()), {})
    base = Scene.from_dict(raw, name="base")
    for k, v in FIELD_CHANGES.items():
        changed = base.with_overrides({k: v})
        assert FieldValues.of(changed) != FieldValues.of(base), k
        assert engine._stability_key(changed) != engine._stability_key(base), k
    same = base.with_overrides({"drive.u_max_mm": 3.0, "run.record_rate_hz": 6000.0})
    assert engine._stability_key(same) == engine._stability_key(base)


def test_the_engine_refuses_a_scene_it_cannot_build_even_when_its_structure_is_cached():
    """physics.k_s_over_k is in no structure key: a cached structure of the same scene without
    it must not run it with the isotropic law (the engine refuses it, as build_spec does)."""
    raw = _small(_base(_row_kind_default()), {})
    base = Scene.from_dict(raw, name="base")
    engine.clear_cache()
    engine.simulate(base, progress=False, announce=False)
    with pytest.raises(ValueError, match="k_s_over_k"):
        engine.simulate(base.with_overrides({"physics.k_s_over_k": 2.0}), progress=False)


def test_set_fields_reads_every_field_value():
    """Each model value of FieldValues reaches the model: set_fields on a structure compiled
    from the base, with one value changed, gives the changed scene's own compile."""
    raw = _small(_base(_row_kind_default()), {})
    base = Scene.from_dict(raw, name="base")
    changed = base.with_overrides(FIELD_CHANGES)
    assert set(FieldValues.of(base).model_values()) == {
        "m",
        "J",
        "mass_factors",
        "k",
        "k_theta",
        "damping",
    }
    own = build_spec(changed, timestep=1e-5)[0].compile()
    other = build_spec(base, timestep=1e-5)[0].compile()
    set_fields(other, changed, FieldMap.of(other, changed))
    for name in ("tendon_stiffness", "tendon_damping", "body_mass", "body_inertia", "dof_M0"):
        np.testing.assert_array_equal(getattr(other, name), getattr(own, name), err_msg=name)
