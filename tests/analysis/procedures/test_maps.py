"""Fig. 3(b)-(d) and S5 from the discrete model (analysis/procedures/maps.py and map_points.py, the
experiments fig3_discrete, fig3_discrete_cut, fig3_sample): the grid, the cache, the method, the
figures, and every claim of results.md's "Fig. 3(b)-(d) and S5 from the discrete model".

The full maps take a few minutes (docs/performance.md); the tests recompute a few of their
points, and read the committed results (benchmarks/results/maps/*.csv, written by
``python -m evs.analysis.experiments.fig3_discrete --export benchmarks/results/maps``) for
results.md's tables.
"""

from __future__ import annotations

import dataclasses
import importlib.util
import json
import math
from pathlib import Path

import numpy as np
import pytest

from evs.analysis import cache
from evs.analysis.experiments import fig3_discrete
from evs.analysis.experiments.fig3_continuum import contour_data
from evs.analysis.procedures import discrete_soliton, map_points, maps
from evs.analysis.profiles import PulseFit
from tests.docs_blocks import block

ROOT = Path(__file__).resolve().parents[3]
RESULTS = ROOT / "benchmarks" / "results" / "maps"


def committed() -> dict[str, maps.Map]:
    out = {}
    for spec in maps.all_specs():
        m = maps.read_map(spec, RESULTS / f"{spec.name}.csv")
        assert m is not None, f"{RESULTS}/{spec.name}.csv is missing or incomplete"
        out[spec.name] = m
    return out


@pytest.fixture(scope="module")
def results() -> dict[str, maps.Map]:
    return committed()


def cut_point(variant: str, k: int) -> tuple[float, dict]:
    """Point k of the paper's cut, recomputed."""
    A = maps.cut_spec(variant).A[k]
    return A, map_points.chain_point(
        A, map_points.norm_at("K", maps.cut_spec(variant).Y[0]), variant
    )


# ---- the grid and the marks ---------------------------------------------------------------
@pytest.mark.parametrize("variant", maps.VARIANTS)
@pytest.mark.parametrize("axis", maps.AXES)
def test_grid_and_continuum_are_contour_datas(axis, variant):
    """The maps' grid, continuum c and W, and existence mask are those of the paper's maps
    (fig3_continuum.contour_data) at the same number of points."""
    cm = contour_data(axis, variant, 5)
    AA, YY, c, W, ok = cm.A, cm.Y, cm.c, cm.W, cm.exists
    A, Y = maps.grid(axis, 5)
    np.testing.assert_array_equal(AA[0], A)
    np.testing.assert_array_equal(YY[:, 0], Y)
    for i, y in enumerate(Y):
        for j, a in enumerate(A):
            cc, ww, ex = map_points.continuum_point(a, map_points.norm_at(axis, y), variant)
            assert ex == ok[i, j]
            if ex:
                assert cc == pytest.approx(c[i, j], rel=1e-14)
                assert ww == pytest.approx(W[i, j], rel=1e-14)


def test_points_without_a_soliton_are_marked_and_not_simulated(monkeypatch):
    """(S25) fails at K = 0, alpha = 0.5; A = 0.1 >= pi/4 - 40 deg: marked, never run."""

    def boom(*a, **k):
        raise AssertionError("simulated a point without a soliton")

    monkeypatch.setattr(map_points, "chain_point", boom)
    monkeypatch.setattr(map_points, "sample_point", boom)
    cases = [
        (maps.chain_spec("K", "printed"), 0.05, 0.0),
        (maps.chain_spec("alpha", "energy"), 0.05, 0.5),
        (maps.chain_spec("theta0", "printed"), 0.1, math.radians(40.0)),
        (maps.sample_spec(), 0.33, 0.4),
    ]
    for spec, A, y in cases:
        row = maps.compute_point(spec, A, y)
        assert row["status"] == "no_soliton" and math.isnan(row["c_cont"])


# ---- the cache ----------------------------------------------------------------------------
def _fake_point(calls):
    def point(A, norm, variant, **kw):
        calls.append(A)
        return {c: A * norm.K for c in maps.RESULT_COLUMNS}

    return point


def test_results_resume_after_a_torn_line(tmp_path, monkeypatch):
    """A kill mid-row leaves a torn last line: the rerun cuts it and computes only the rows
    that are missing; the map reads back the same."""
    calls: list[float] = []
    monkeypatch.setattr(map_points, "chain_point", _fake_point(calls))
    spec = maps.MapSpec("tiny", maps.CHAIN, "energy", "K", (0.05, 0.1), (0.0, 0.073, 0.1))
    first = maps.compute(spec, tmp_path)
    n = int(first.exists.sum())
    assert len(calls) == n == 4  # no soliton at K = 0
    csv = maps.map_dir(spec, tmp_path) / "results.csv"
    data = csv.read_bytes()
    csv.write_bytes(data[: data.rstrip(b"\n").rfind(b"\n") + 5])  # the last row, torn
    second = maps.compute(spec, tmp_path)
    assert len(calls) == n + 1
    np.testing.assert_array_equal(first["c"], second["c"])
    np.testing.assert_array_equal(first["status"], second["status"])


@pytest.mark.parametrize(
    ("edit", "why"),
    [
        (lambda cells: cells[:3], f"column 'y': missing (3 of {len(maps.COLUMNS)} cells)"),
        (lambda cells: [*cells[:6], "banana", *cells[7:]], "column 'c': 'banana' is not allowed"),
        (lambda cells: [*cells[:-3], "fine", *cells[-2:]], "column 'status': 'fine' is not"),
    ],
    ids=["torn middle row", "non-numeric metric", "unknown status"],
)
def test_a_damaged_row_is_an_error_and_repair_recomputes_it(tmp_path, monkeypatch, capsys, edit,
                                                            why):  # fmt: skip
    """A damaged middle row of a map's results.csv: computing (resuming) it or reading it names
    the file, the line and the column; ``repair=True`` drops that row, recomputes only it, and
    the map reads back the same."""
    calls: list[float] = []
    monkeypatch.setattr(map_points, "chain_point", _fake_point(calls))
    spec = maps.MapSpec("tiny", maps.CHAIN, "energy", "K", (0.05, 0.1), (0.0, 0.073, 0.1))
    first = maps.compute(spec, tmp_path)
    csv = maps.map_dir(spec, tmp_path) / "results.csv"
    lines = csv.read_text().splitlines(keepends=True)
    lines[4] = ",".join(edit(lines[4].rstrip("\n").split(","))) + "\n"  # line 5: a simulated point
    csv.write_text("".join(lines))
    damaged = csv.read_text()
    for call in (lambda: maps.compute(spec, tmp_path), lambda: maps.read_map(spec, csv)):
        with pytest.raises(ValueError) as info:
            call()
        assert str(info.value).startswith(f"{csv}: line 5, {why}")
        assert "--repair" in str(info.value) and "\n" not in str(info.value)
    assert csv.read_text() == damaged and len(calls) == 4
    assert fig3_discrete.main(["--cache", str(tmp_path), "--workers", "0"]) == 2
    assert capsys.readouterr().err.endswith("workers: 0 is out of range: allowed an int >= 1\n")
    second = maps.compute(spec, tmp_path, repair=True)
    err = capsys.readouterr().err
    assert err.startswith(f"{csv}: line 5, {why}") and err.endswith(
        "dropped 1 damaged row, to be run again\n"
    )
    assert len(calls) == 5
    for name in ("c", "status", "y"):
        np.testing.assert_array_equal(first[name], second[name])
    # the recomputed row is back in its place (before: appended last, out of order)
    indices = [line.split(",")[0] for line in csv.read_text().splitlines()[1:]]
    assert indices == [str(i) for i in range(len(spec.points()))]


def test_a_missing_point_is_not_a_map(tmp_path, monkeypatch):
    monkeypatch.setattr(map_points, "chain_point", _fake_point([]))
    spec = dataclasses.replace(maps.chain_spec("K", "energy", 3), name="tiny")
    maps.compute(spec, tmp_path)
    bigger = dataclasses.replace(spec, A=(*spec.A, 0.3))
    assert maps.load(bigger, tmp_path) is None  # another digest: another directory
    assert maps.read_map(bigger, maps.map_dir(spec, tmp_path) / "results.csv") is None


def test_digest_follows_grid_and_versions_not_code(monkeypatch):
    """A map's folder is named by its grid, its settings and the VERSIONs of the procedures it
    runs (maps, map_points, discrete_soliton); the code is not in it (the second check is)."""
    spec = maps.chain_spec("K", "energy", 3)
    d = spec.digest()
    assert dataclasses.replace(spec, A=spec.A[:2]).digest() != d
    assert maps.chain_spec("K", "printed", 3).digest() != d
    assert cache.procedure_versions(maps.__name__) == {
        "discrete_soliton": discrete_soliton.VERSION,
        "map_points": map_points.VERSION,
        "maps": maps.VERSION,
    }
    for module in (maps, map_points, discrete_soliton):
        with monkeypatch.context() as m:
            m.setattr(module, "VERSION", module.VERSION + 1)
            assert spec.digest() != d, module.__name__
    assert spec.digest() == d
    monkeypatch.setattr(cache, "code_digest", lambda *a, **k: "0" * 16)
    assert spec.digest() == d


def test_a_map_of_other_code_is_used_with_one_line(tmp_path, monkeypatch, capsys):
    """The second check: a map whose map.json holds another code digest (or none) is used as it
    is, nothing recomputed, with one line on stderr naming the procedure and its folder, once
    per process; compute() then stamps it with the current code."""
    calls: list[float] = []
    monkeypatch.setattr(map_points, "chain_point", _fake_point(calls))
    monkeypatch.setattr(cache, "_warned", set())
    spec = dataclasses.replace(maps.chain_spec("K", "energy", 3), name="tiny")
    first = maps.compute(spec, tmp_path)
    n = len(calls)
    assert capsys.readouterr().err == ""
    d = maps.map_dir(spec, tmp_path)
    stamp = json.loads((d / "map.json").read_text())
    assert stamp["procedure"] == "maps" and stamp["code"] == cache.code_digest((maps.__name__,))
    assert stamp["versions"] == cache.procedure_versions(maps.__name__)
    (d / "map.json").write_text(json.dumps(stamp | {"code": "0123456789abcdef"}))
    again = maps.load(spec, tmp_path)
    assert again is not None
    np.testing.assert_array_equal(again["c"], first["c"])
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "procedure maps" in err and str(d) in err
    assert "0123456789abcdef" in err and "bump the VERSION" in err
    assert maps.load(spec, tmp_path) is not None and capsys.readouterr().err == ""  # once
    monkeypatch.setattr(cache, "_warned", set())
    (d / "map.json").unlink()  # none recorded
    maps.compute(spec, tmp_path)
    assert len(calls) == n  # used, not recomputed
    assert "holds no code digest" in capsys.readouterr().err
    assert json.loads((d / "map.json").read_text())["code"] == stamp["code"]
    monkeypatch.setattr(cache, "_warned", set())
    assert maps.load(spec, tmp_path) is not None and capsys.readouterr().err == ""


# ---- the method ---------------------------------------------------------------------------
def _fit(centre, amplitude, width):
    return PulseFit(amplitude, centre, width, (0.0, 0.0, 0.0), 10)


def test_drift_is_taken_at_100_squares_past_the_fit_at_T30():
    """Amplitude linear in the travel from the T = 30 fit: the drift is read at exactly 100
    squares (interpolated), the fits before T = 30 do not count; short of 100 it is scaled."""
    fits = [_fit(5.0, 9.0, 1.0), _fit(12.0, 9.0, 1.0)]  # T = 10, 20: ignored
    fits += [_fit(20.0 + d, 1.0 + 0.001 * d, 4.0 - 0.002 * d) for d in (0, 90, 105, 118)]
    out = map_points._drift(fits)
    assert out["drift_A"] == pytest.approx(0.1, rel=1e-12)
    assert out["drift_W"] == pytest.approx(-0.05, rel=1e-12)
    assert out["distance"] == 118.0
    short = [*fits[:2], _fit(20.0, 1.0, 4.0), _fit(70.0, 1.1, 4.0)]
    assert map_points._drift(short)["drift_A"] == pytest.approx(0.2, rel=1e-12)


def test_rk4_gives_the_numbers_of_dop853():
    """The maps' compiled RK4 (map_points.STEP_FRACTION of the stable step) against DOP853 at rtol
    1e-10 (the maps' method up to VERSION 1 ran it at 1e-7) at a hard point (A = 0.3,
    theta0 = 5 deg): measured |dc/c| 5.9e-7, |dW/W| 3.0e-6, c_U 2.5e-8, W_U 8.2e-7, amplitude
    2.2e-6, drifts 1.5e-5 and 3.4e-5 absolute; tolerances ~20x (the amplitude's 25x)."""
    norm = map_points.norm_at("theta0", math.radians(5.0))
    rk4 = map_points.chain_point(0.3, norm, "printed")
    ref = map_points.chain_point(0.3, norm, "printed", method="DOP853", rtol=1e-10, atol=1e-12)
    for k, rel in (("c", 1.2e-5), ("W", 6e-5), ("c_U", 5e-7), ("W_U", 1.6e-5), ("amplitude", 5e-5)):
        assert rk4[k] == pytest.approx(ref[k], rel=rel), k
    assert rk4["drift_A"] == pytest.approx(ref["drift_A"], abs=3e-4)
    assert rk4["drift_W"] == pytest.approx(ref["drift_W"], abs=7e-4)


def test_nothing_reaches_the_free_end(results):
    """Over every computed point the chain (or sample) is long enough: |theta| on its last 5
    squares stays below 3e-5 of A at every fit (measured largest 1.5e-6, theta0 = 5 deg,
    A = 0.31, in the committed maps; 20x)."""
    worst = max(float(np.nanmax(m["end_ratio"])) for m in results.values())
    assert worst < 3e-5
    drifted = [m["distance"][m.ok] for m in results.values() if not m.spec.is_sample]
    assert (
        min(float(d.min()) for d in drifted) >= map_points.DRIFT_SQUARES
    )  # interpolated, not scaled


# ---- the committed results are this code's, and the results.md shows them ----------------------
SPOT = {  # one simulated point (A, y) of each committed map, recomputed by the test
    "chain-printed-K-20": (0.1076, 0.1263),
    "chain-printed-theta0-20": (0.2445, 0.5053),
    "chain-printed-alpha-20": (0.1589, 1.6842),
    "chain-energy-K-20": (0.0221, 0.0211),
    "chain-energy-theta0-20": (0.1418, 0.2480),
    "chain-energy-alpha-20": (0.3300, 2.8684),
    "cut-printed-25": (0.0921, None),
    "cut-energy-25": (0.1139, None),
    "sample-K-6": (0.135, 0.172),
    "chain-energy-K-sample-6": (0.135, 0.172),
}


@pytest.mark.parametrize("name", list(SPOT))
def test_committed_results_are_this_codes(results, name):
    """The nearest grid point to SPOT[name], recomputed now, equals the committed row: the same
    code gives the same numbers, up to the CPU. Bit for bit on the machine that wrote them;
    on another CPU (another SIMD exp/log, numba's FMA) they differ by rounding. Measured when
    the chain ran DOP853 (an AMD EPYC against the committing machine, all ten spots, the
    adaptive steps differing): c, W, c_U, W_U and the amplitude within 9.9e-9 relative (the
    sample's W; the chain's 1.1e-9), the drifts (themselves relative changes, judged against
    maps.TOL = 1e-2) within 1.4e-8 absolute. Hence rel 2e-7 and abs 3e-7 (about 20x), kept for
    the chain's fixed-step RK4 (map_points.VERSION 2), which has no adaptive step to part."""
    m = results[name]
    a, y = SPOT[name]
    j = int(np.argmin(np.abs(m.A - a)))
    i = 0 if y is None else int(np.argmin(np.abs(m.Y - y)))
    assert m.ok[i, j]
    row = maps.compute_point(m.spec, float(m.A[j]), float(m.Y[i]))
    assert row["status"] == "ok"
    for k in ("c", "W", "c_U", "W_U", "amplitude"):
        assert row[k] == pytest.approx(m[k][i, j], rel=2e-7), k
    for k in ("drift_A", "drift_W"):
        assert row[k] == pytest.approx(m[k][i, j], abs=3e-7), k


def test_readme_tables_are_current(results):
    table = block("maps").strip()
    assert table == fig3_discrete.markdown(results), (
        "the maps tables are stale: paste `python -m evs.analysis.experiments.fig3_discrete` "
        "(after computing)"
    )


# ---- results.md's claims, on a few recomputed points --------------------------------------
@pytest.mark.parametrize("variant", maps.VARIANTS)
def test_paper_point_c_holds_to_1pct_up_to_A_033(variant):
    """c of the discrete chain is within 1% of (10) at every A up to 0.33 (measured largest
    0.98% printed, 0.93% energy, at A = 0.33; the deviation grows with A)."""
    A, p = cut_point(variant, -1)
    c = map_points.continuum_point(A, map_points.norm_at("K", 0.073), variant)[0]
    assert abs(p["c"] / c - 1) < maps.TOL
    assert abs(p["c"] / c - 1) > 0.009  # ... and only just


@pytest.mark.parametrize("variant", maps.VARIANTS)
def test_paper_point_width_from_theta_leaves_1pct_near_A_0026(variant):
    """W of the theta fit crosses 1% between A = 0.0208 and 0.0257 (measured 0.83% / 1.00%
    printed, 0.82% / 0.99% energy) while W of the U fit stays within 0.5% (0.07%, 0.11%)."""
    norm = map_points.norm_at("K", 0.073)
    spec = maps.cut_spec(variant)
    k_lo = int(np.argmin(np.abs(np.asarray(spec.A) - 0.0208)))
    devs = []
    for k in (k_lo, k_lo + 2):
        A, p = cut_point(variant, k)
        _, W, _ = map_points.continuum_point(A, norm, variant)
        devs.append((p["W"] / W - 1, p["W_U"] / W - 1))
    assert devs[0][0] < maps.TOL < devs[1][0]
    assert all(abs(u) < 0.005 for _, u in devs)


@pytest.mark.parametrize("variant", maps.VARIANTS)
def test_paper_point_stops_being_a_soliton_near_A_01(variant):
    """Over 100 squares the pulse keeps its amplitude and width to 1% at A = 0.0921 (measured
    largest drift 0.87% printed, 0.70% energy, of the width) and not at A = 0.1139 (1.35%,
    1.16%)."""
    spec = maps.cut_spec(variant)
    k = int(np.argmin(np.abs(np.asarray(spec.A) - 0.0921)))
    drift = []
    for kk in (k, k + 1):
        _, p = cut_point(variant, kk)
        drift.append(max(abs(p["drift_A"]), abs(p["drift_W"])))
    assert drift[0] < maps.TOL < drift[1]


def test_paper_point_amplitude_leaves_1pct_near_A_0012():
    """The fitted amplitude A' is within 1% of the drive's A at A = 0.0110 and not at 0.0136
    (measured -0.94% / -1.16% printed, -0.93% / -1.14% energy)."""
    spec = maps.cut_spec("printed")
    k = int(np.argmin(np.abs(np.asarray(spec.A) - 0.0110)))
    for variant in maps.VARIANTS:
        dev = [p["amplitude"] / A - 1 for A, p in (cut_point(variant, kk) for kk in (k, k + 1))]
        assert abs(dev[0]) < maps.TOL < abs(dev[1])


def test_maps_claims(results):
    """The results.md's statements about the 2-D maps and the cut, from the committed results
    (which test_committed_results_are_this_codes ties to the code)."""
    chain = {k: m for k, m in results.items() if k.startswith("chain-") and "sample" not in k}
    for m in chain.values():
        AA = np.meshgrid(m.A, m.Y)[0]
        with np.errstate(invalid="ignore"):
            # W of the theta fit holds to 1% only at the two smallest amplitudes of the grid
            assert np.all(AA[m.ok & (np.abs(m.dev_W) <= maps.TOL)] <= m.A[1])
            # A' only at the smallest
            assert np.all(AA[m.ok & (np.abs(m.dev_amp) <= maps.TOL)] <= m.A[0])
        if m.spec.axis == "alpha":  # c holds to 1% at every point of the (A, alpha) maps
            assert fig3_discrete.count_within(m, "c") == int(m.exists.sum())
    # W of the U fit holds to 0.5% along the whole cut
    for v in maps.VARIANTS:
        cut = results[f"cut-{v}-{maps.PAPER_CUT}"]
        assert np.nanmax(np.abs(cut.dev_W_U)) < 0.005
    # the continuum's W falls below one square at large K (why the fit window has a floor)
    assert np.nanmin(results["chain-printed-K-20"]["W_cont"]) < 1.0
    # where a soliton reaches furthest: K = 0.021 (every amplitude), theta0 = 28.9 deg
    for v, a_min in (("printed", 0.25), ("energy", 0.28)):
        K = results[f"chain-{v}-K-20"]
        drift = fig3_discrete.thresholds(K, "drift")
        assert drift[1] == K.A[-1] and K.Y[1] == pytest.approx(0.0211, 0.01)
        th = results[f"chain-{v}-theta0-20"]
        i = int(np.nanargmax(fig3_discrete.thresholds(th, "drift")))
        assert math.degrees(th.Y[i]) == pytest.approx(28.9, abs=0.1)
        assert fig3_discrete.thresholds(th, "drift")[i] >= a_min - 0.005


def test_free_sample_is_not_the_chains_soliton(results):
    """The free 6-row sample carries no soliton anywhere on its grid: every fitted point drifts
    by more than 2% over 100 squares (measured 2.9% or more), and its c is more than 4% below
    the energy chain's (measured 4.1% to 68%)."""
    s = results["sample-K-6"]
    ch = results["chain-energy-K-sample-6"]
    assert s.ok.sum() > 0 and not s.soliton().any()
    assert np.nanmin(s.drift) > 0.02
    assert np.all(s["c"][s.ok] < ch["c"][s.ok] * (1 - 0.04))


# ---- figures and the report ----------------------------------------------------------------
MAP_EXPERIMENTS = ("fig3_discrete", "fig3_discrete_cut", "fig3_sample")


def _tiny(monkeypatch, tmp_path) -> list[float]:
    """Small maps of fake points for the three experiments, in a cache under ``tmp_path``;
    the A of every point computed."""
    from evs.analysis.experiments import fig3_discrete_cut, fig3_sample

    calls: list[float] = []
    monkeypatch.setattr(map_points, "chain_point", _fake_point(calls))
    monkeypatch.setattr(
        map_points,
        "sample_point",
        lambda A, K: calls.append(A) or {c: A for c in maps.RESULT_COLUMNS},
    )
    cut = [dataclasses.replace(maps.cut_spec(v), A=(0.01, 0.1)) for v in maps.VARIANTS]
    chain = [maps.chain_spec(ax, v, 4) for v in maps.VARIANTS for ax in maps.AXES]
    sample = [maps.sample_spec(3), maps.sample_chain_spec(3)]
    monkeypatch.setattr(fig3_discrete_cut, "specs", lambda: cut)
    monkeypatch.setattr(fig3_sample, "specs", lambda: sample)
    monkeypatch.setattr(fig3_discrete, "specs", lambda: chain)
    monkeypatch.setattr(cache, "_chosen", tmp_path / "cache")
    monkeypatch.delenv("EVS_CACHE", raising=False)
    # the experiments ask for one worker per core (workers=None); the fake points run here,
    # so that ``calls`` sees them
    serial = maps.backend_for
    monkeypatch.setattr(maps, "backend_for", lambda w, runs: WORKERS.append(w) or serial(1, runs))
    WORKERS.clear()
    return calls


WORKERS: list = []  # the workers each map computed by _tiny's experiments asked for


def test_figures_draw_from_the_cache_only_when_computed(monkeypatch, tmp_path):
    """Each experiment's cached() is None until its maps are computed, and computes nothing;
    compute() computes them into the cache, and its figures draw from either."""
    from evs.analysis import figures
    from evs.analysis.experiments import EXPERIMENTS

    calls = _tiny(monkeypatch, tmp_path)
    drawn = [f for n in MAP_EXPERIMENTS for f in EXPERIMENTS[n].figures]
    assert drawn == [
        "fig3_discrete",
        "fig3_discrete_dev_printed",
        "fig3_discrete_dev_energy",
        "fig3_discrete_cut",
        "fig3_sample",
    ]
    for name in MAP_EXPERIMENTS:
        assert EXPERIMENTS[name].module.cached() is None
    assert calls == []
    for name in MAP_EXPERIMENTS:
        result = EXPERIMENTS[name].compute()  # computes into the cache
        paths = figures.draw(name, result, tmp_path / "b")
        assert [p.stem for p in paths] == list(result.figures)
        assert all(p.stat().st_size > 0 for p in paths)
    n = len(calls)
    assert n > 0
    for name in MAP_EXPERIMENTS:
        again = EXPERIMENTS[name].module.cached()  # now it is there
        assert again is not None
        assert figures.draw(name, again, tmp_path / "c")[0].name == f"{again.figures[0]}.png"
    assert len(calls) == n


def test_report_computes_these_figures(monkeypatch, tmp_path):
    """evs reproduce computes the maps (these experiments are fast since the chain's compiled
    RK4) and draws their figures; nothing is skipped."""
    from evs.analysis import report
    from evs.analysis.experiments import EXPERIMENTS

    calls = _tiny(monkeypatch, tmp_path)
    step = report.Steps()
    for name in MAP_EXPERIMENTS:
        assert not EXPERIMENTS[name].slow
        text = report.experiment_section(EXPERIMENTS[name], step, tmp_path / "out")
        assert text is not None and f"![{EXPERIMENTS[name].figures[0]}]" in text
    assert calls and step.ran == list(MAP_EXPERIMENTS) and step.skipped == []
    assert WORKERS and set(WORKERS) == {None}  # one worker per core


def _rekey_script():
    spec = importlib.util.spec_from_file_location(
        "rekey_maps_cache", ROOT / "benchmarks" / "rekey_maps_cache.py"
    )
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_a_cache_of_before_the_versions_is_moved_not_recomputed(tmp_path, monkeypatch, capsys):
    """benchmarks/rekey_maps_cache.py: a map folder named the way of before (grid, settings,
    method version and code digest; its map.json with "version" and no stamp) is moved to its
    folder of now and used, nothing recomputed; one of another method's version is left."""
    calls: list[float] = []
    monkeypatch.setattr(map_points, "chain_point", _fake_point(calls))
    monkeypatch.setattr(cache, "_warned", set())
    spec = dataclasses.replace(maps.chain_spec("K", "energy", 3), name="tiny")
    other = dataclasses.replace(spec, name="tiny-v1")
    root = tmp_path / "maps"
    for s, version in ((spec, map_points.VERSION), (other, 1)):
        maps.compute(s, root)
        old = root / f"{s.name}-0123456789ab"  # as the digest of before named it
        maps.map_dir(s, root).rename(old)
        (old / "map.json").write_text(json.dumps(s.as_dict() | {"version": version}))
    n = len(calls)
    moved = _rekey_script().adopt(root, [spec, other])
    assert [(o.name, d) for o, d in moved] == [("tiny-0123456789ab", maps.map_dir(spec, root))]
    assert (root / "tiny-v1-0123456789ab").is_dir()  # another method: left, computed again
    capsys.readouterr()
    assert maps.load(spec, root) is not None and len(calls) == n
    assert "holds no code digest" in capsys.readouterr().err
    assert maps.load(other, root) is None
