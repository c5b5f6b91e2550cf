"""The work-precision study: its reference check, orders, and the 'cheapest method' table."""

from __future__ import annotations

import json

import pytest

from evs.analysis import bench


def test_study_on_one_method(tmp_path):
    res = bench.study("soliton_chain", repeats=1, methods=("engine RK4",))
    assert res["reference"]["agreement"] <= bench.REFERENCE_AGREEMENT
    assert len(res["points"]) == len(bench.STEPS["engine RK4"])
    assert 3.8 < res["order"]["engine RK4"] < 4.2  # stage-timed RK4 is 4th order
    path, png = bench.write(res, results_dir=tmp_path, out_dir=tmp_path)
    back = json.loads(path.read_text())
    assert set(back) >= {"points", "order", "cheapest", "reference", "versions"}
    assert png.stat().st_size > 10_000
    assert "| to reach error | use | at | wall time (ms) | cheapest engine method |" in (
        bench.markdown(res)
    )


def test_cheapest_picks_fastest_that_reaches_target():
    pts = [
        bench.Point("a", "s1", 1.0, 1e-3, 0.5, 0.0),
        bench.Point("b", "s2", 1.0, 1e-5, 0.2, 0.0),
        bench.Point("c", "s3", 1.0, 1e-7, 0.9, 0.0),
    ]
    best = bench.cheapest(pts)
    assert best["0.01"]["method"] == "b" and best["1e-06"]["method"] == "c"
    assert bench.cheapest(pts[:1])["1e-06"] is None


def test_bad_scene_and_repeats():
    with pytest.raises(ValueError, match="unknown scene 'x': allowed sample_6x40, soliton_chain"):
        bench.study("x")
    with pytest.raises(ValueError, match="repeats = 0"):
        bench.study("soliton_chain", repeats=0)


def test_evs_bench_writes_only_under_its_out(tmp_path, monkeypatch):
    """`evs bench` once wrote ./benchmarks/results into whatever directory it ran from."""
    from evs.analysis import cli

    real = bench.study
    monkeypatch.setattr(
        bench, "study", lambda name, **kw: real(name, repeats=1, methods=("engine RK4",))
    )
    cwd = tmp_path / "cwd"
    cwd.mkdir()
    monkeypatch.chdir(cwd)
    out = tmp_path / "out"
    assert cli.main(["bench", "accuracy", "--scene", "soliton_chain", "--out", str(out)]) == 0
    assert list(cwd.iterdir()) == []
    names = sorted(p.name for p in out.iterdir())
    assert names == ["accuracy_soliton_chain.json", "work_precision_soliton_chain.png"]
