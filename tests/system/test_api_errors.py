"""The Python API gives the same one-line errors as the CLI: a wrong type is a TypeError naming
the argument, its value and what is allowed."""

from __future__ import annotations

import numpy as np
import pytest

from evs.mjcf_gen.scene import SceneError
from evs.models.runs import SCENES_DIR, load_scene, simulate


@pytest.mark.parametrize("bad", [640, 6.4, None, ["sample_6x40"]])
def test_load_scene_of_a_non_path_is_a_type_error(bad):
    # before: pathlib's "expected str, bytes or os.PathLike object, not int"
    with pytest.raises(TypeError, match=r"name_or_path: .* is not a scene: allowed a shipped"):
        load_scene(bad)


def test_load_scene_takes_a_name_or_a_path():
    by_name = load_scene("chain_40")
    assert load_scene(SCENES_DIR / "chain_40.toml").content_hash() == by_name.content_hash()
    assert load_scene(str(SCENES_DIR / "chain_40.toml")).content_hash() == by_name.content_hash()


@pytest.mark.parametrize(
    "bad",
    [[("drive.u_max_mm", 3.11)], ["drive.u_max_mm", 3.11], "drive.u_max_mm=3", 3.11],
)
def test_overrides_of_the_wrong_shape_are_a_type_error(bad):
    # before: "--set ('drive.u_max_mm', 3.11): expected section.key=value", a CLI message
    with pytest.raises(TypeError, match=r"overrides: .* allowed a dict \{'section\.key': value\}"):
        load_scene("chain_40", bad)


def test_overrides_as_a_dict_or_as_set_strings_agree():
    a = load_scene("chain_40", {"drive.u_max_mm": 3.0})
    b = load_scene("chain_40", ["drive.u_max_mm=3.0"])
    assert a.content_hash() == b.content_hash() and a.drive.values["u_max"] == 0.003


def test_a_malformed_set_string_names_no_cli_flag():
    with pytest.raises(SceneError, match=r"^override 'drive\.u_max_mm': expected") as exc:
        load_scene("chain_40", ["drive.u_max_mm"])
    assert "--set" not in str(exc.value)


def test_simulate_takes_a_scene_name_or_path():
    # before: AttributeError: 'str' object has no attribute 'physics'
    want = simulate(load_scene("chain_40"), model="chain")
    for source in ("chain_40", SCENES_DIR / "chain_40.toml"):
        got = simulate(source, model="chain")
        assert got.meta["scene"]["hash"] == want.meta["scene"]["hash"]
        np.testing.assert_array_equal(got.theta, want.theta)  # the same run, bit for bit


@pytest.mark.parametrize("bad", [640, None, {"lattice": {}}])
def test_simulate_of_a_non_scene_is_a_type_error(bad):
    with pytest.raises(TypeError, match=r"scene: .* is not a scene: allowed a Scene"):
        simulate(bad, model="chain")
