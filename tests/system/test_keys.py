"""Keys and results that do not depend on the CPU (evs.mjcf_gen.digest, evs.analysis.sweep.spaced).

Every key that is kept (a map point's and a sweep run's ``key`` column, a map's and Fig. 4's
sweep folder, the trajectory cache's file name, a scene's content hash) is nudged here through
its input floats by one ulp up and down (``np.nextafter``), as another CPU's SIMD exp/log would
nudge a computed value, and must not change. Every committed results file under
``benchmarks/results/`` is read through the readers the figures use and must be complete,
here and as another CPU would compute the grids.
"""

from __future__ import annotations

import dataclasses
import json
import math
import shutil
import tomllib
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from evs.analysis import cache, results_file, sweep
from evs.analysis.experiments import fig4
from evs.analysis.procedures import map_points, maps
from evs.mjcf_gen.digest import SIGNIFICANT_DIGITS, canonical, digest, round_float
from evs.models.runs import Settings, load_scene

ROOT = Path(__file__).resolve().parents[2]
RESULTS = ROOT / "benchmarks" / "results"
SPECS = ROOT / "analysis" / "sweeps"
# each committed sweep results file and the shipped spec that wrote it
SWEEP_RESULTS = {
    "fig4/fig4_ratio_map/results.csv": "fig4_ratio_map",
    "fig4/fig4_ratio_chain/results.csv": "fig4_ratio_chain",
    "fig4/fig4_ratio_sample/results.csv": "fig4_ratio_sample",
    "sweep_impacts_engine.csv": "impacts_engine",
    "sweep_impacts_lattice.csv": "impacts_lattice",
}
UP, DOWN = math.inf, -math.inf


def nudged(obj: Any, towards: float) -> Any:
    """``obj`` with every float moved by one ulp towards ``towards`` (dicts, lists and tuples
    walked; ints, bools and strings kept). Zero is kept: one ulp from 0 is a denormal, a
    relative change without bound, which no CPU's rounding makes."""
    if isinstance(obj, float | np.floating) and obj != 0.0:
        return float(np.nextafter(float(obj), towards))
    if isinstance(obj, dict):
        return {k: nudged(v, towards) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return type(obj)(nudged(v, towards) for v in obj)
    return obj


def _spec_raw(name: str) -> dict[str, Any]:
    return tomllib.loads((SPECS / f"{name}.toml").read_text(encoding="utf-8"))


# ---- the digest ------------------------------------------------------------------------------
def test_digest_rounds_every_kind_of_float_the_same():
    x = 0.1 + 0.2  # 0.30000000000000004
    assert round_float(x) == 0.3 and format(round_float(x), f".{SIGNIFICANT_DIGITS}g") == "0.3"
    same = [{"a": x, "b": [1, 2.5]}, {"b": (1, np.float64(2.5)), "a": np.float64(0.3)}]
    assert digest(same[0]) == digest(same[1])
    assert digest(np.array([x, 1.0])) == digest([0.3, 1.0])
    assert digest(-0.0) == digest(0.0)
    assert digest(float("nan")) == digest(np.float64("-nan")) == digest(np.nan)
    assert digest(math.inf) != digest(-math.inf)
    assert canonical({"n": np.int64(3), "ok": np.bool_(True)}) == {"n": 3, "ok": True}


def test_digest_keeps_apart_what_a_user_would_write_apart():
    """12 significant digits: values 1e-10 apart (relative) key differently, ints and floats
    too, and the length is honoured."""
    assert digest(1.0) != digest(1.0 + 1e-10)
    assert digest(3.11) != digest(3.1100000001)
    assert digest([1]) != digest([1.0]) and digest("1") != digest(1)
    assert len(digest({"a": 1}, length=12)) == 12


def test_digest_refuses_what_it_cannot_key():
    with pytest.raises(TypeError, match=r"^digest: a set \(\{1\}\) cannot be keyed: allowed None"):
        digest({"a": {1}})  # a set has no order
    with pytest.raises(ValueError, match=r"^digest: length = 0: allowed an integer from 1 to 64$"):
        digest(1.0, length=0)


# ---- the grids ---------------------------------------------------------------------------
def test_log_grid_is_exact_and_does_not_use_the_cpus_exp_or_log(monkeypatch):
    """``spaced(..., "log")`` is decimal arithmetic: exact decades (np.geomspace gives
    1000.0000000000007 in ``geomspace(1, 1e6, 7)`` on some CPUs), and numpy's transcendental
    functions, which take the CPU's SIMD paths, are never called."""
    want = sweep.spaced(0.002, 0.33, 25, "log")

    def boom(*a, **k):
        raise AssertionError("spaced called numpy's exp/log/power")

    for name in ("geomspace", "logspace", "power", "log", "log10", "exp"):
        monkeypatch.setattr(np, name, boom)
    assert sweep.spaced(0.002, 0.33, 25, "log") == want
    assert sweep.spaced(1.0, 1e6, 7, "log") == [1.0, 10.0, 100.0, 1e3, 1e4, 1e5, 1e6]
    assert sweep.spaced(2.0, 5.0, 1, "log") == [2.0]
    monkeypatch.undo()
    # the values themselves: numpy's within a few ulps (measured up to 4 on an AMD EPYC)
    np.testing.assert_allclose(want, np.geomspace(0.002, 0.33, 25), rtol=1e-14)
    assert want[0] == 0.002 and want[-1] == 0.33


def test_linear_grid_is_numpys_linspace():
    """Linear spacing is np.linspace (products and sums only, rounded the same by every CPU),
    so the maps' grid stays fig3_continuum.contour_data's
    (tests/analysis/procedures/test_maps.py)."""
    assert sweep.spaced(0.005, 0.33, 20) == [float(x) for x in np.linspace(0.005, 0.33, 20)]


@pytest.mark.parametrize(
    ("args", "error", "message"),
    [
        ((0.0, 1.0, 3, "log"), ValueError, r"start = 0.0, stop = 1.0: 'log' needs both > 0"),
        ((1.0, 2.0, 0), ValueError, r"num = 0: allowed an integer >= 1"),
        ((1.0, 2.0, 2.0), TypeError, r"num = 2.0: allowed an integer >= 1"),
        ((1.0, math.inf, 2), ValueError, r"stop = inf: allowed a finite number"),
        (("1", 2.0, 2), TypeError, r"start = '1': allowed a number"),
        ((1.0, 2.0, 2, "geometric"), ValueError, r"spacing = 'geometric': allowed linear, log"),
    ],
)
def test_spaced_refuses_bad_arguments(args, error, message):
    with pytest.raises(error, match="^spaced: " + message + "$"):
        sweep.spaced(*args)


def test_grids_do_not_change_when_numpys_geomspace_is_another_cpus(monkeypatch):
    """Every map's grid is the same when np.geomspace returns values one ulp off (another CPU)."""
    before = {s.name: (s.A, s.Y) for s in maps.all_specs()}
    real = np.geomspace
    monkeypatch.setattr(np, "geomspace", lambda *a, **k: np.nextafter(real(*a, **k), np.inf))
    assert {s.name: (s.A, s.Y) for s in maps.all_specs()} == before
    assert fig4.MAP_V_MM_S == tuple(
        float(x) for x in np.round(sweep.spaced(100, 1600, 20, "log"), 3)
    )


# ---- (a) one ulp does not change a key -------------------------------------------------------
@pytest.mark.parametrize("spec", maps.all_specs(), ids=lambda s: s.name)
def test_map_keys_do_not_change_by_one_ulp(spec):
    """Every point key of every map, and the map's folder digest, with A and y nudged."""
    for _, a, y in spec.points():
        key = maps._point_key(spec, a, y)
        for da in (UP, DOWN):
            for dy in (UP, DOWN):
                assert maps._point_key(spec, nudged(a, da), nudged(y, dy)) == key, (a, y)
    for towards in (UP, DOWN):
        other = dataclasses.replace(spec, A=nudged(spec.A, towards), Y=nudged(spec.Y, towards))
        assert other.A != spec.A  # the nudge is real
        assert other.digest() == spec.digest()
        assert maps.map_dir(other, "d") == maps.map_dir(spec, "d")


@pytest.mark.parametrize("name", sorted(set(SWEEP_RESULTS.values())))
def test_sweep_run_keys_do_not_change_by_one_ulp(name):
    """Every run key of the shipped sweep specs, with every float of the spec nudged (the axes'
    start and stop, the explicit runs' values, [set], the timestep, the tolerances)."""
    raw = _spec_raw(name)
    keys = [r.key for r in sweep.load_spec(raw, source=name).runs]
    for towards in (UP, DOWN):
        other = nudged(raw, towards)
        assert other != raw
        assert [r.key for r in sweep.load_spec(other, source=name).runs] == keys


def test_a_log_axis_keys_the_same_one_ulp_off():
    raw = {
        "base": "sample_6x40",
        "model": {"model": "lattice", "method": "RK4", "timestep": 1.6666666666666666e-4},
        "axes": {"drive.v_max_mm_s": {"start": 300.0, "stop": 1600.0, "num": 7, "spacing": "log"}},
        "metrics": [{"name": "lateral"}],
    }
    spec = sweep.load_spec(raw)
    assert [r.values["drive.v_max_mm_s"] for r in spec.runs] == sweep.spaced(300, 1600, 7, "log")
    for towards in (UP, DOWN):
        assert [r.key for r in sweep.load_spec(nudged(raw, towards)).runs] == [
            r.key for r in spec.runs
        ]


SCENES = [  # (scene, overrides, settings) of a few cached runs
    ("sample_6x40", {"drive.u_max_mm": 3.11, "drive.v_max_mm_s": 524.0}, {"model": "engine"}),
    ("sample_6x40", {}, {"model": "lattice", "method": "RK4", "timestep": 1 / 24000}),
    ("chain_40", {"run.duration_ms": 12.5}, {"model": "chain", "rtol": 1e-8, "atol": 1e-10}),
    ("soliton_chain", {"drive.amplitude_rad": 0.1 / 3}, {"model": "lattice", "rtol": 1e-7}),
]


@pytest.mark.parametrize(("name", "over", "settings"), SCENES)
def test_cache_key_and_scene_hash_do_not_change_by_one_ulp(name, over, settings):
    scene, s = load_scene(name, over), Settings(**settings)
    for towards in (UP, DOWN):
        other = load_scene(name, nudged(over, towards))
        assert other.content_hash() == scene.content_hash()
        assert cache.key(other, Settings(**nudged(settings, towards))) == cache.key(scene, s)


def test_scene_hash_of_a_computed_override_does_not_change_by_one_ulp():
    """A grid value computed by numpy, as the maps' sample scenes and the sweeps set them."""
    k = float(np.linspace(0.02, 0.4, 6)[3]) * 0.123
    base = load_scene("sample_6x40", {"lattice.k_theta_N_m_rad": k}).content_hash()
    for towards in (UP, DOWN):
        over = {"lattice.k_theta_N_m_rad": nudged(k, towards)}
        assert load_scene("sample_6x40", over).content_hash() == base
    assert load_scene("sample_6x40", {"lattice.k_theta_N_m_rad": k * 1.01}).content_hash() != base


@pytest.mark.parametrize("model", list(fig4.FIG4_MODELS))
def test_fig4_sweep_folder_does_not_change_by_one_ulp(model):
    spec = fig4.fig4_spec(model)
    for towards in (UP, DOWN):
        assert nudged(spec, towards) != spec
        assert fig4.sweep_dir(nudged(spec, towards), "x") == fig4.sweep_dir(spec, "x")


def test_a_cached_run_is_found_with_settings_one_ulp_off(tmp_path, monkeypatch, capsys):
    """The same file, no recomputation and no word on stderr (the key and the file's check both
    round)."""
    scene = load_scene("chain_40", {"run.duration_ms": 2.0})
    first = cache.trajectory(scene, "chain", directory=tmp_path, rtol=1e-6 / 3)

    def boom(*a, **k):
        raise AssertionError("recomputed a cached run")

    monkeypatch.setattr(cache, "simulate", boom)
    capsys.readouterr()
    for towards in (UP, DOWN):
        got = cache.trajectory(scene, "chain", directory=tmp_path, rtol=nudged(1e-6 / 3, towards))
        np.testing.assert_array_equal(got.u, first.u)
    assert capsys.readouterr().err == ""
    assert len(list(tmp_path.glob("*.npz"))) == 1


# ---- (b) the committed results read complete ---------------------------------------------
def test_every_committed_results_file_is_read_here():
    """Each CSV under benchmarks/results is a map of maps.all_specs() or a sweep of
    SWEEP_RESULTS (so the tests below read it), and each JSON loads."""
    csvs = {p.relative_to(RESULTS).as_posix() for p in RESULTS.rglob("*.csv")}
    known = {f"maps/{s.name}.csv" for s in maps.all_specs()} | set(SWEEP_RESULTS)
    assert csvs == known
    jsons = sorted(RESULTS.rglob("*.json"))
    assert len(jsons) >= 10
    for p in jsons:
        data = json.loads(p.read_text(encoding="utf-8"))
        assert isinstance(data, dict) and data, p


def _complete_map(spec: maps.MapSpec) -> maps.Map:
    m = maps.read_map(spec, RESULTS / "maps" / f"{spec.name}.csv")
    assert m is not None, f"benchmarks/results/maps/{spec.name}.csv is missing or incomplete"
    return m


@pytest.mark.parametrize("spec", maps.all_specs(), ids=lambda s: s.name)
def test_committed_map_is_complete(spec):
    """maps.read_map finds every point; the file's A and y are the spec's (to the keys'
    rounding); the statuses are the map's, no_soliton exactly where (S25) fails."""
    m = _complete_map(spec)
    assert np.all(np.isin(m["status"], maps.STATUSES))
    AA, YY = np.meshgrid(spec.A, spec.Y)
    assert canonical(m["A"]) == canonical(AA) and canonical(m["y"]) == canonical(YY)
    exists = [
        [
            map_points.continuum_point(a, map_points.norm_at(spec.axis, y), spec.variant)[2]
            for a in spec.A
        ]
        for y in spec.Y
    ]
    np.testing.assert_array_equal(m.exists, exists)


@pytest.mark.parametrize("spec", maps.all_specs(), ids=lambda s: s.name)
def test_committed_map_is_complete_on_another_cpu(spec):
    """As another CPU would compute the grid (every A and y one ulp up, or down), the committed
    file still holds every point."""
    for towards in (UP, DOWN):
        other = dataclasses.replace(spec, A=nudged(spec.A, towards), Y=nudged(spec.Y, towards))
        assert maps.read_map(other, RESULTS / "maps" / f"{spec.name}.csv") is not None


def test_committed_cut_is_complete_when_geomspace_is_another_cpus(monkeypatch):
    """The failure of a fresh machine: np.geomspace one ulp off there."""
    real = np.geomspace
    monkeypatch.setattr(np, "geomspace", lambda *a, **k: np.nextafter(real(*a, **k), -np.inf))
    for variant in maps.VARIANTS:
        _complete_map(maps.cut_spec(variant))


@pytest.mark.parametrize(("path", "name"), list(SWEEP_RESULTS.items()))
def test_committed_sweep_is_complete(path, name):
    """results_file.read_results: a row per run of the shipped spec, in run order, found by its key
    (as a rerun finds it), with the run's varied values and status ok."""
    spec = sweep.load_spec(SPECS / f"{name}.toml")
    table = results_file.read_results(RESULTS / path)
    assert list(table) == spec.columns
    np.testing.assert_array_equal(table["index"], np.arange(len(spec.runs)))
    assert [str(k) for k in table["key"]] == [r.key for r in spec.runs]
    assert np.all(table["status"] == "ok")
    for k in spec.varied:
        got = [canonical(float(x)) for x in table[k]]
        assert got == [canonical(float(r.values[k])) for r in spec.runs], k


# ---- re-keying results written under an earlier key scheme --------------------------------
def _scramble_keys(path: Path) -> None:
    """Every row's key replaced by another, distinct one (an earlier scheme's keys)."""
    lines = path.read_text(encoding="utf-8").splitlines(keepends=True)
    out = [lines[0]]
    for line in lines[1:]:
        index, _key, rest = line.split(",", 2)
        out.append(f"{index},{int(index):016x},{rest}")
    path.write_text("".join(out), encoding="utf-8")


def test_rekey_gives_back_the_committed_files(tmp_path):
    """Old keys replaced by the current ones, every other byte as it was."""
    spec = maps.cut_spec("printed")
    m_path = tmp_path / "cut.csv"
    shutil.copy(RESULTS / "maps" / f"{spec.name}.csv", m_path)
    _scramble_keys(m_path)
    assert maps.read_map(spec, m_path) is None
    assert maps.rekey(spec, m_path) == len(spec.points())
    assert m_path.read_bytes() == (RESULTS / "maps" / f"{spec.name}.csv").read_bytes()
    assert maps.rekey(spec, m_path) == 0
    s_path = tmp_path / "results.csv"
    shutil.copy(RESULTS / "fig4" / "fig4_ratio_chain" / "results.csv", s_path)
    _scramble_keys(s_path)
    assert sweep.rekey(SPECS / "fig4_ratio_chain.toml", s_path) == 5
    assert s_path.read_bytes() == (RESULTS / "fig4/fig4_ratio_chain/results.csv").read_bytes()


def test_rekey_refuses_a_row_that_is_not_the_point(tmp_path):
    """A row whose grid values are not its index's point or run: one line naming the file, the
    line and the column; the file is left as it was."""
    spec = maps.cut_spec("energy")
    path = tmp_path / "cut.csv"
    lines = (RESULTS / "maps" / f"{spec.name}.csv").read_text(encoding="utf-8").splitlines()
    cells = lines[3].split(",")
    cells[2] = "0.5"  # A of point 2
    lines[3] = ",".join(cells)
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    before = path.read_bytes()
    with pytest.raises(
        ValueError, match=rf"^{path}, line 4: A = '0.5', but point 2 of map cut-energy"
    ):
        maps.rekey(spec, path)
    assert path.read_bytes() == before
    s_path = tmp_path / "results.csv"
    text = (RESULTS / "fig4" / "fig4_ratio_chain" / "results.csv").read_text(encoding="utf-8")
    s_path.write_text(text.replace(",4.1,1166.0,", ",4.2,1166.0,"), encoding="utf-8")
    with pytest.raises(
        sweep.SweepError,
        match=r"line 3: drive.u_max_mm = '4.2', but run 1 of .*fig4_ratio_chain.toml has",
    ):
        sweep.rekey(SPECS / "fig4_ratio_chain.toml", s_path)
    with pytest.raises(ValueError, match=r"no such results file"):
        maps.rekey(spec, tmp_path / "none.csv")
