"""Fig. 4 / S6: records that cover each impact, the input ratio V^max / V_(S27)(U^max), and
the studies at scale (results.md, "The paper's figures" and "Fig. 4 at scale").

Measured values in the comments come from the command named there (this 2-core machine);
tolerances are 10-30x the measured deviation.
"""

from __future__ import annotations

import json
import shutil
import tomllib
from pathlib import Path

import numpy as np
import pytest

import evs.analysis.experiments as experiments
from evs.analysis import figures, metrics, sweep
from evs.analysis.experiments import EXPERIMENTS, fig4, fig4_scale
from evs.analysis.figures import fig4 as fig4_figure
from evs.analysis.figures.style import save
from evs.mjcf_gen.params import preset
from evs.models import continuum
from evs.models.runs import load_scene, simulate
from tests.docs_blocks import block

ROOT = Path(__file__).resolve().parents[3]
RESULTS = ROOT / "benchmarks" / "results" / "fig4"
SPECS = ROOT / "analysis" / "sweeps"
SLOWEST, FASTEST = (5.0, 500.0), (2.0, 1300.0)  # of FIG4_IMPACTS: largest and smallest tau


def _maxima(model: str, impact, scale: float = 1.0):
    """U^max, V^max at the paper's squares for one impact of fig4_spec(model), its record's
    columns and duration times ``scale``."""
    spec = fig4.fig4_spec(model, [impact])
    run = spec["runs"][0]
    over = spec["set"] | run
    over |= {
        "lattice.columns": int(run["lattice.columns"] * scale),
        "run.duration_ms": run["run.duration_ms"] * scale,
    }
    scene = load_scene(spec["base"], over)
    traj = simulate(scene, **spec["model"])
    m = spec["metrics"][0]
    vals = metrics.maxima(traj, scene, squares=m["squares"], row=m["row"])
    return tuple(np.array([vals[f"{q}_max_{s}"] for s in m["squares"]]) for q in "UV")


@pytest.fixture(scope="module")
def chain_runs():
    """The slowest, the fastest and the paper's impacts: their records and 1.5x as long."""
    imps = (SLOWEST, FASTEST, *fig4.PAPER_IMPACTS)
    return {imp: (_maxima("chain", imp), _maxima("chain", imp, 1.5)) for imp in imps}


@pytest.fixture(scope="module")
def chain_markers(tmp_path_factory):
    """fig4_markers("chain") for all 14 impacts, in a fresh cache (about 20 s)."""
    mp = pytest.MonkeyPatch()
    mp.setenv("EVS_CACHE", str(tmp_path_factory.mktemp("cache")))
    try:
        yield fig4.fig4_markers("chain", workers=1)
    finally:
        mp.undo()


@pytest.fixture(scope="module")
def studies():
    return fig4_scale.load_studies(RESULTS)


# ---- the impacts and their records ---------------------------------------------------------
def test_fig4_lives_in_its_module():
    assert not hasattr(experiments, "fig4_spec") and not hasattr(experiments, "FIG4_IMPACTS")
    assert fig4.PAPER_IMPACTS == ((3.11, 524.0), (4.10, 1166.0))
    assert set(fig4.PAPER_IMPACTS) <= set(fig4.FIG4_IMPACTS) and len(fig4.FIG4_IMPACTS) == 14
    assert EXPERIMENTS["fig4"].module is fig4 and EXPERIMENTS["fig4_scale"].module is fig4_scale
    assert EXPERIMENTS["fig4"].figures == ("fig4_Umax_Vmax",) and not EXPERIMENTS["fig4"].slow
    assert EXPERIMENTS["fig4_scale"].figures == ("fig4_ratio_map", "fig4_ratio_distance")


def test_the_old_record_missed_the_slow_drives_plateau():
    """The defect: 40 squares and 20 ms cut the slowest impact (t0 = 3 tau = 15 ms) short."""
    scene = load_scene(
        "chain_40",
        {"drive.u_max_mm": 5.0, "drive.v_max_mm_s": 500.0, "run.record_rate_hz": fig4.FINE_HZ},
    )
    m = metrics.maxima(simulate(scene, model="chain"), scene, squares=[1, 20], row=0)
    # measured 0.881 and 0.216 (this test's own runs)
    assert m["U_max_1"] / 0.5 < 0.9 and m["U_max_20"] / 0.5 < 0.3


def test_records_grow_with_tau_and_the_last_square():
    slow = fig4.record_for(*SLOWEST, 20)
    fast = fig4.record_for(*FASTEST, 20)
    assert slow.duration_ms > fast.duration_ms and slow.columns > fast.columns
    assert fig4.record_for(*SLOWEST, 40).columns > slow.columns
    # the free sample's slower pulse needs a longer record
    free = fig4.record_for(*SLOWEST, 20, lateral="free")
    assert free.duration_ms > slow.duration_ms and free.columns >= slow.columns
    assert fig4.record_for(*FASTEST, 20, min_columns=40).columns == 74  # more than 40
    assert fig4.record_for(8.0, 8000.0, 5, min_columns=40).columns == 40
    c_slow, c_fast = fig4.pulse_speeds(preset().normalized(), preset())
    assert (c_slow, c_fast) == pytest.approx((0.740, 0.865), abs=1e-3)  # results.md, Fig. 4
    # results.md, Fig. 4: the records' columns and durations (ms), smallest and largest
    for model, want in (("chain", (54, 81, 17.2, 46.8)), ("engine", (58, 85, 20.1, 49.7))):
        cols, ms = zip(*fig4.fig4_records(model).values(), strict=True)
        assert (min(cols), max(cols), min(ms), max(ms)) == want


def test_chain_records_cover_the_plateau_and_are_converged(chain_runs):
    """Every tracked square reaches u_max within its record, and 1.5x the columns and the
    duration change nothing that matters."""
    a = preset().a
    for (u, v), ((U, V), (U2, V2)) in chain_runs.items():
        # measured: smallest U^max / u_max 0.99993 (5, 500), larger records: |dU|/U <= 7.7e-5,
        # |dV|/V <= 7.7e-11 (python /tmp measurement of these runs, rtol 1e-10)
        assert (U / (u * 1e-3 / a)).min() > 1 - 2e-3, (u, v)
        np.testing.assert_allclose(U, U2, rtol=2e-3)
        np.testing.assert_allclose(V, V2, rtol=2e-9)


def test_engine_record_covers_the_slowest_impact():
    """The engine (free 6-row sample, row 3) on its record for (5 mm, 500 mm/s)."""
    (U, V), (U2, V2) = _maxima("engine", SLOWEST), _maxima("engine", SLOWEST, 1.5)
    # measured: smallest U^max / u_max 0.999999, |dU|/U 8.9e-5, |dV|/V 2.4e-12
    assert (U / 0.5).min() > 1 - 2e-3
    np.testing.assert_allclose(U, U2, rtol=2e-3)
    np.testing.assert_allclose(V, V2, rtol=5e-11)


def test_sample_pulses_are_faster_than_the_bound(studies):
    """FREE_SAMPLE_SLOW is a lower bound on the free sample's pulse speed: the fitted c of row
    3 in every run of the sample study (the records end before the pulse reaches the end)."""
    spec = sweep.load_spec(SPECS / "fig4_ratio_sample.toml")
    run = spec.runs[1]  # (4.10, 1166): the paper's; all three measured 0.628-0.631
    traj = simulate(run.scene, settings=spec.settings)
    c = metrics.pulse(traj, run.scene, row=fig4.SCALE["fig4_ratio_sample"].row)["c_row2"]
    assert c > fig4.FREE_SAMPLE_SLOW  # measured 0.628 against the bound 0.55
    # the chain's solitons: 0.7795-0.8030 over the (S27) curve (continuum, energy)
    assert fig4.pulse_speeds(preset().normalized(), preset())[0] / fig4.SLOW_FACTOR > c + 0.1


# ---- the input ratio ---------------------------------------------------------------------------
def test_ratio_is_one_on_the_curve():
    norm = preset().normalized()
    _, U, V = continuum.s27_curve(norm, "energy")
    # measured max |ratio - 1| = 4.4e-6 (log-log interpolation of 1500 points)
    np.testing.assert_allclose(fig4.input_ratio(U, V), 1.0, atol=1e-4)
    assert np.isnan(fig4.input_ratio(0.01, 1e-3))  # below the curve's smallest U: undefined


def test_square_1_carries_the_drives_ratio(chain_runs):
    """At square 1 the ratio is the drive's own, v_max / V_(S27)(u_max), in both models."""
    p = preset()
    for u, v in chain_runs:
        (U, V), _ = chain_runs[(u, v)]
        drive = v * 1e-3 / (p.a / p.time_scale) / fig4.s27_velocity(u * 1e-3 / p.a)
        # measured: 11.7024 against 11.7109 (7.3e-4 low: du/dt from 30 kHz records)
        assert fig4.input_ratio(U, V)[0] == pytest.approx(drive, rel=1e-2)
    assert fig4.s27_impact_velocity([2.0, 5.0]) == pytest.approx([111.0, 678.3], abs=0.5)


def test_paper_impacts_start_above_the_curve(chain_runs):
    """results.md: the paper's impacts start 1.96x and 2.53x above (S27)."""
    r = [fig4.input_ratio(*chain_runs[imp][0])[0] for imp in fig4.PAPER_IMPACTS]
    # measured 1.964 and 2.534 (chain, 30 kHz records); the drive's own 1.9643, 2.5344
    assert r == pytest.approx([1.964, 2.534], abs=0.01)


def test_engine_ratio_falls_near_the_driven_end():
    """results.md: in the free 6-row sample (engine) the paper's (4.10, 1166) falls from 2.53 to
    1.65 by square 10, the chain's stays at 2.53."""
    U, V = _maxima("engine", fig4.PAPER_IMPACTS[1])
    assert (U / 0.41).min() > 1 - 2e-3  # measured 1.0000 (and up to 1.048: the sample overshoots)
    r = fig4.input_ratio(U, V)
    # measured 2.534, 1.647 (square 10), 1.673 (square 20)
    assert r[0] == pytest.approx(2.534, abs=0.01)
    assert r[3] == pytest.approx(1.647, abs=0.05) and r[5] == pytest.approx(1.673, abs=0.05)


def test_chain_ratio_keeps_its_start_over_20_squares(chain_markers):
    """results.md: in the chain every impact's ratio at square 20 is within 4% of its square-1
    value; the grid's ratios at square 1 run from 0.74 to 11.7 (median 2.51)."""
    r = {imp: fig4.input_ratio(U, V) for imp, (U, V) in chain_markers.items()}
    change = np.array([x[-1] / x[0] - 1 for x in r.values()])
    # measured: -3.6% for (2, 1300), the rest within 1.2%
    assert np.abs(change).max() == pytest.approx(0.036, abs=0.01)
    assert change.argmin() == list(r).index(FASTEST)
    grid = np.array([r[imp][0] for imp in fig4.GRID_IMPACTS])
    # measured 0.737, 2.51 (median: the "2.5x" of the old README), 11.70
    assert grid.min() == pytest.approx(0.737, abs=0.01) and grid.max() == pytest.approx(
        11.70, abs=0.1
    )
    assert np.median(grid) == pytest.approx(2.51, abs=0.05)
    cov = fig4.coverage(chain_markers)
    assert min(c.min() for c in cov.values()) > 1 - 2e-3  # measured 0.99993 (5, 500)


def test_ratio_table_formats(chain_markers):
    text = fig4.ratio_markdown(fig4.ratio_rows({"chain": chain_markers}))
    assert text.count("\n") == 2 + len(fig4.FIG4_IMPACTS)
    assert "(4.1, 1166), paper" in text and "2.534" in text


# ---- at scale: specs, committed results, results.md ------------------------------------------
@pytest.mark.parametrize("name", list(fig4.SCALE))
def test_scale_specs_are_current(name):
    """analysis/sweeps/NAME.toml is `python benchmarks/fig4_scale.py --write-specs`."""
    text = (SPECS / f"{name}.toml").read_text(encoding="utf-8")
    assert text == fig4_scale.spec_toml(fig4.scale_spec(name), name)
    assert tomllib.loads(text) == fig4.scale_spec(name)
    sweep.load_spec(SPECS / f"{name}.toml")  # it validates


def test_scale_studies_are_the_issues_sizes():
    m, c, s = (fig4.scale_spec(n) for n in fig4.SCALE)
    assert len(m["runs"]) == 400 and m["metrics"][0]["squares"] == [1, 20, 40]
    assert m["model"]["model"] == "chain" and m["model"]["variant"] == "energy"
    # every square 1..N of the long rows (fig4.within reads them all)
    assert c["metrics"][0]["squares"] == list(range(1, 801))
    assert min(r["lattice.columns"] for r in c["runs"]) > 800
    assert s["model"] == {"model": "lattice", "method": "RK4", "timestep": 1 / 80000}
    assert s["metrics"][0]["squares"] == list(range(1, 151)) and load_scene(s["base"]).rows == 6
    assert load_scene(s["base"]).physics.lateral == "free"

    # results.md, Fig. 4 at scale: columns and durations (ms), smallest and largest
    def sizes(spec):
        cols = [r["lattice.columns"] for r in spec["runs"]]
        ms = [r["run.duration_ms"] for r in spec["runs"]]
        return min(cols), max(cols), min(ms), max(ms)

    assert sizes(m) == (74, 310, 25.1, 195.7)
    assert sizes(c) == (903, 924, 364.7, 394.3)
    assert sizes(s)[:2] == (228, 245)


def test_scale_settings_are_accurate_enough():
    """results.md: rtol 1e-6 (map, chain) puts V^max within 1e-5 of rtol 1e-10; 10 kHz records
    (chain, sample) put it up to 0.9% low against 30 kHz, on the steepest input."""
    out = {}
    for key, rtol, rate in (("ref", 1e-10, 3e4), ("rtol", 1e-6, 3e4), ("rate", 1e-10, 1e4)):
        rec = fig4.record_for(2.0, 1600.0, 40)
        scene = load_scene(
            "chain_40",
            {
                "drive.u_max_mm": 2.0,
                "drive.v_max_mm_s": 1600.0,
                "lattice.columns": rec.columns,
                "run.duration_ms": rec.duration_ms,
                "run.record_rate_hz": rate,
            },
        )
        traj = simulate(scene, model="chain", rtol=rtol, atol=rtol * 1e-2)
        m = metrics.maxima(traj, scene, squares=[1, 20, 40], row=0)
        out[key] = np.array([m[f"V_max_{s}"] for s in (1, 20, 40)])
    # measured: rtol 1e-6 |dV|/V < 1e-6 here (7e-6 at most over three map impacts);
    # 10 kHz: -0.89%, -0.82%, -0.58%
    np.testing.assert_allclose(out["rtol"], out["ref"], rtol=1e-4)
    low = out["rate"] / out["ref"] - 1
    assert np.all(low < 0) and low.min() == pytest.approx(-0.0089, abs=0.003)


def _rerun(name: str, index: int) -> dict[str, float]:
    spec = sweep.load_spec(SPECS / f"{name}.toml")
    run = spec.runs[index]
    traj = simulate(run.scene, settings=spec.settings)
    out = {}
    for m in spec.metrics:
        out |= metrics.compute(m, traj, run.scene)
    return out


def _check_row(studies, name: str, index: int) -> None:
    table = studies[name]
    got = _rerun(name, index)
    for col, val in got.items():
        # measured: bit for bit on this machine; 1e-9 leaves room for another BLAS or CPU
        assert val == pytest.approx(table[col][index], rel=1e-9), (name, index, col)


@pytest.mark.parametrize(
    ("name", "index"),
    [("fig4_ratio_map", 159), ("fig4_ratio_map", 270), ("fig4_ratio_sample", 1)],
)
def test_committed_results_are_what_the_code_computes(studies, name, index):
    """Rows of benchmarks/results/fig4/NAME/results.csv rerun from the shipped specs."""
    assert (studies[name]["status"] == "ok").all()
    _check_row(studies, name, index)


@pytest.mark.slow
def test_committed_long_chain_is_what_the_code_computes(studies):
    _check_row(studies, "fig4_ratio_chain", 1)  # (4.10, 1166), 800 squares: about 10 s


def test_readme_fig4_ratio_table_is_current(studies):
    table = block("fig4_ratio")
    assert table == fig4_scale.scale_markdown(studies), "run python benchmarks/fig4_scale.py"


# ---- the claims of results.md "Fig. 4 at scale" ------------------------------------------------
def test_every_scale_record_covers_its_pulse(studies):
    """Each record holds the plateau at every tracked square (U^max >= u_max, less the tanh's
    tail): measured smallest U^max / u_max 0.99977 (map), 1.0000 (chain), 1.0000 (sample)."""
    for name, s in fig4.SCALE.items():
        cov = fig4.coverage(fig4.markers_of(studies[name], s.squares))
        assert min(c.min() for c in cov.values()) > 1 - 3e-3, name


def test_map_crossing_line_is_the_drives_and_does_not_move(studies):
    m = fig4_scale.map_summary(studies["fig4_ratio_map"])
    line = fig4.s27_impact_velocity(m.u)
    # square 1: measured max |v* / V_(S27)(u_max) - 1| = 4.4e-5 (the 30 kHz records' du/dt)
    np.testing.assert_allclose(m.crossing[1], line, rtol=1e-3)
    # squares 20, 40: measured at most 0.26% and 0.31% from the square-1 line
    np.testing.assert_allclose(m.crossing[40], m.crossing[1], rtol=0.05)
    np.testing.assert_allclose(m.crossing[20], m.crossing[1], rtol=0.05)
    C, p = m.crossing_law(1)
    assert p == pytest.approx(1.98, abs=0.05) and C == pytest.approx(28.3, rel=0.05)


def test_map_ratio_barely_changes_over_40_squares(studies):
    """results.md: over 40 chain squares the ratio changes by at most 11% (the steepest inputs,
    downwards), median 0; the share within 10% of 1 stays 7%."""
    m = fig4_scale.map_summary(studies["fig4_ratio_map"])
    q = m.change(40) + 1
    # measured min 0.890, median 1.0000, max 1.004
    assert 0.85 < q.min() < 0.93 and q.max() < 1.02 and abs(np.median(q) - 1) < 2e-3
    within = [np.mean(np.abs(m.ratio[s] - 1) <= 0.1) for s in m.squares]
    assert within == pytest.approx([0.07] * 3, abs=0.01)  # measured 28 of 400 at each square


def _distances(studies, name):
    return {d.impact: d for d in fig4.distance_summary(studies[name], fig4.SCALE[name].squares)}


def test_long_chain_approaches_s27_slowly(studies):
    """results.md: along 800 chain squares the above-curve pulses fall towards (S27) without
    reaching 10% of it; the one that starts on it stays there; the one below stays below."""
    d = _distances(studies, "fig4_ratio_chain")
    above = [imp for imp in d if d[imp].at(1) > 1.1]
    assert len(above) == 3
    for imp in above:
        assert d[imp].within_10 is None and d[imp].at(800) < d[imp].at(1)
    # measured at 800 / at 1: 0.934 (3.11, 524), 0.802 (4.10, 1166), 0.428 (2, 1300); 10 kHz
    # records put V^max up to 0.9% low (against 30 kHz): abs 0.03
    loss = {imp: d[imp].at(800) / d[imp].at(1) for imp in above}
    assert loss[(3.11, 524.0)] == pytest.approx(0.934, abs=0.03)
    assert loss[(4.1, 1166.0)] == pytest.approx(0.802, abs=0.03)
    assert loss[FASTEST] == pytest.approx(0.428, abs=0.03)
    assert d[(4.1, 1166.0)].at(800) / d[(4.1, 1166.0)].at(400) == pytest.approx(0.925, abs=0.03)
    # over every square: no above-curve input is within 10% of 1 anywhere; (2, 1300) is lowest
    # at square 716 (measured 4.926; 4.988 at 800), a ripple past square 150
    assert all(np.all(np.abs(d[imp].ratio - 1) > 0.1) for imp in above)
    fast = d[FASTEST].ratio
    assert int(np.argmin(fast)) + 1 == 716 and fast.min() == pytest.approx(4.926, abs=2e-3)
    on = d[fig4.ON_CURVE]
    assert on.within_10 == 1 and np.abs(on.ratio - 1).max() < 0.02  # measured 0.0067 (every square)
    below = d[(5.0, 500.0)]
    assert below.ratio.max() < 0.8 and below.at(800) / below.at(1) - 1 < 0.03  # measured +1.0%


def test_sample_ratio_falls_for_every_impact(studies):
    """results.md: in the free 6-row sample the ratio falls for all three impacts, the two of the
    paper's to within 10% of 1 from square 135 and 145 (over every square), the one that starts
    on (S27) below it. The committed results are what the code computes (rerun bit for bit,
    test_committed_results_are_what_the_code_computes), so the squares are exact."""
    d = _distances(studies, "fig4_ratio_sample")
    assert d[(3.11, 524.0)].within_10 == 135 and d[(4.1, 1166.0)].within_10 == 145
    for imp in fig4.PAPER_IMPACTS:
        assert d[imp].at(150) < 1.1 and d[imp].at(150) / d[imp].at(1) < 0.6  # measured 0.55, 0.43
    on = d[fig4.ON_CURVE]
    assert on.within_10 is None and on.at(150) == pytest.approx(0.748, abs=0.03)
    # (3.11, 524) and the on-curve input fall almost monotonically (largest rise between
    # neighbours: measured 0.0081 and 0.0024)
    for imp in ((3.11, 524.0), fig4.ON_CURVE):
        assert np.diff(d[imp].ratio).max() < 0.02


def _dips(r: np.ndarray, depth: float) -> list[int]:
    """The squares (1-based) of the local minima of ``r`` followed by a rise of ``depth`` or
    more before the next local minimum."""
    out = []
    for i in range(1, len(r) - 1):
        if r[i] < r[i - 1] and r[i] <= r[i + 1]:
            k = i + 1
            while k + 1 < len(r) and r[k + 1] >= r[k]:
                k += 1
            if r[k] - r[i] >= depth:
                out.append(i + 1)
    return out


def test_sample_ratio_swings_past_square_100(studies):
    """results.md: over every square from 100 on, (4.10, 1166) swings between 1.058 and 1.130
    and (3.11, 524) lies between 1.082 and 1.198; the ratio of (4.10, 1166) dips at squares 10,
    26, 46, 67, 89, 108, 130 and rises after each (0.27 after 10, 0.05 after 130), in the band
    at 106-110 and 125-134 before it stays there from 145. 3-digit values as results.md prints
    them (abs 2e-3 covers the rounding; the values themselves are the committed results')."""
    d = _distances(studies, "fig4_ratio_sample")
    sq = np.array(d[(4.1, 1166.0)].squares)
    swing = {imp: d[imp].ratio[sq >= 100] for imp in fig4.PAPER_IMPACTS}
    assert (swing[(4.1, 1166.0)].min(), swing[(4.1, 1166.0)].max()) == pytest.approx(
        (1.058, 1.130), abs=2e-3
    )
    assert (swing[(3.11, 524.0)].min(), swing[(3.11, 524.0)].max()) == pytest.approx(
        (1.082, 1.198), abs=2e-3
    )
    r = d[(4.1, 1166.0)].ratio
    assert _dips(r, 0.02) == [10, 26, 46, 67, 89, 108, 130]
    assert r[14] - r[9] == pytest.approx(0.267, abs=2e-3)  # square 10 -> 15
    assert r[137] - r[129] == pytest.approx(0.0496, abs=2e-3) and r[137] == pytest.approx(
        1.107, abs=2e-3
    )
    band = sq[np.abs(r - 1) <= 0.1]
    expect = [*range(106, 111), *range(125, 135), *range(145, 151)]
    assert band.tolist() == expect


def test_within_reads_every_square(studies):
    """The first square from which the ratio stays within 10% of 1, over every square: a ratio
    that leaves the band at one square between tracked squares is seen. Read off the old
    tracked squares (1, 2, 3, 5, 7, 10-90 by 10, 100, 125, 150) it was 125 (4.10, 1166 mm/s) and
    150 (3.11, 524) in the committed sample, against 145 and 135 over every square."""
    sq = list(range(1, 151))
    r = np.linspace(1.5, 1.0, 150)  # within 10% from square 121 ...
    r[129] = 1.2  # ... but out of the band at square 130 only
    assert fig4.within(r, sq) == 131
    assert fig4.within(r, sq, tol=0.6) == 1 and fig4.within(r + 0.2, sq) is None
    old = [1, 2, 3, 5, 7, *range(10, 100, 10), 100, 125, 150]
    with pytest.raises(ValueError, match=r"every square 1\.\.N"):
        fig4.within(r[np.array(old) - 1], old)  # the old logic gave 125 here
    with pytest.raises(ValueError, match="one per square"):
        fig4.within(r[:-1], sq)
    # the committed sample: what the old logic gave at its squares, now refused
    d = _distances(studies, "fig4_ratio_sample")
    assert [d[imp].within_10 for imp in fig4.PAPER_IMPACTS] == [135, 145]
    ok = {imp: np.abs(np.array([d[imp].at(s) for s in old]) - 1) <= 0.1 for imp in d}
    first = {imp: old[np.flatnonzero(~o)[-1] + 1] for imp, o in ok.items() if o[-1]}
    assert first == {(3.11, 524.0): 150, (4.1, 1166.0): 125}  # the old, wrong reading


# ---- the experiments' results and the figures --------------------------------------------
def _fake_result():
    """A fig4 Result from made-up markers at every impact of Fig. 4 (no sweep run)."""
    sq = 6
    markers = {
        m: {
            imp: (np.full(sq, imp[0] / 10), np.linspace(0.04, 0.02, sq))
            for imp in fig4.FIG4_IMPACTS
        }
        for m in fig4.FIG4_MODELS
    }
    return fig4.result(markers)


def test_plot_fig4_zooms_to_the_markers_with_an_inset(tmp_path):
    fig = fig4_figure.plot(_fake_result())
    ax, inset, bx = fig.axes[0], fig.axes[0].child_axes[0], fig.axes[1]
    assert ax.get_xlim()[1] < 0.6 and inset.get_xlim()[1] > 2.0  # zoomed; the whole curve
    assert bx.get_ylabel().startswith("V^max / V_(S27)(U^max)")
    assert save(fig, tmp_path, "fig4").stat().st_size > 10_000


def test_fig4_labels(tmp_path):
    """The axes of panel (a) (was tests/analysis/test_figures.py::test_fig4, on two impacts)."""
    sq = 6
    markers = {
        m: {
            (u, 500.0): (np.linspace(0.1, 0.3, sq) * u, np.linspace(0.01, 0.05, sq))
            for u in (2.0, 3.0)
        }
        for m in ("chain", "engine")
    }
    fig = fig4_figure.plot(fig4.result(markers))
    ax = fig.axes[0]
    assert (ax.get_xlabel(), ax.get_ylabel()) == (
        "U^max = max(u) / a",
        "V^max = max(du/dt) / (a sqrt(k/m))",
    )
    assert save(fig, tmp_path, "fig4").stat().st_size > 10_000


def test_fig4_result_holds_what_the_figure_draws():
    """The ratios are input_ratio of the markers, the (S27) curves are both variants'; the
    result is JSON."""
    res = _fake_result()
    for m, mk in res.markers.items():
        for imp, (U, V) in mk.items():
            np.testing.assert_array_equal(res.ratios[m][imp], fig4.input_ratio(U, V))
    _, U, V = continuum.s27_curve(preset().normalized(), "printed")
    np.testing.assert_array_equal(res.s27["printed"][0], U)
    np.testing.assert_array_equal(res.s27["printed"][1], V)
    assert set(res.s27) == {"energy", "printed"} and res.squares == (1, 2, 5, 10, 15, 20)
    assert res.c_slow == pytest.approx({"chain": 0.740, "free": 0.55}, abs=1e-3)
    text = json.dumps(res.to_json())
    assert '"3.11, 524"' in text


def test_fig4_section_is_the_reports_text(chain_markers, studies):
    """The report's Fig. 4 text: what the records are, the per-impact table, the sample's
    table, and where the studies at scale are."""
    sample = fig4.SCALE["fig4_ratio_sample"]
    dist = fig4.distance_summary(studies[sample.name], sample.squares)
    res = fig4.result({"chain": chain_markers}, dist)
    section = res.section()
    assert res.markdown() in section
    assert section.startswith("V^max / V_(S27)(U^max) (energy variant's curve) at squares 1, ")
    assert "pulse at least 0.740 (chain) and 0.550 (free sample) a sqrt(k/m)" in section
    assert fig4.ratio_markdown(list(res.rows)) in section
    assert fig4.distance_markdown(dist, (1, 20, 40, 100, 150)) in section
    assert "`fig4_ratio_sample`, lattice RK4" in section and "`fig4_scale`" in section
    assert section.endswith('"Fig. 4 at scale").\n')


def test_scale_figures_draw(tmp_path, studies):
    paths = figures.draw("fig4_scale", fig4_scale.from_studies(studies), tmp_path)
    assert [p.name for p in paths] == ["fig4_ratio_map.png", "fig4_ratio_distance.png"]
    assert all(p.stat().st_size > 10_000 for p in paths)


def test_scale_result_is_read_from_the_cache_only_when_complete(tmp_path, monkeypatch, studies):
    """cached() runs nothing: None until all three studies are complete under the cache, then
    the studies' result (the committed results copied where compute() would write them)."""
    monkeypatch.setenv("EVS_CACHE", str(tmp_path))
    assert fig4_scale.cached() is None
    folders = {n: fig4.sweep_dir(fig4.scale_spec(n), n) for n in fig4.SCALE}
    for n in ("fig4_ratio_map", "fig4_ratio_chain"):
        folders[n].mkdir(parents=True)
        shutil.copy(RESULTS / n / "results.csv", folders[n])
    assert fig4_scale.cached() is None  # the sample is missing
    rows = (RESULTS / "fig4_ratio_sample" / "results.csv").read_text().splitlines(True)
    folders["fig4_ratio_sample"].mkdir(parents=True)
    (folders["fig4_ratio_sample"] / "results.csv").write_text("".join(rows[:-1]))
    assert fig4_scale.cached() is None  # one run missing
    shutil.copy(RESULTS / "fig4_ratio_sample" / "results.csv", folders["fig4_ratio_sample"])
    res = fig4_scale.cached()
    assert res is not None and res.markdown() == fig4_scale.scale_markdown(studies)
    assert res.section().endswith(res.markdown())
    line = fig4.s27_impact_velocity(res.line_u)
    np.testing.assert_array_equal(res.line_v, line)
    assert res.wall_s == pytest.approx(
        {"fig4_ratio_map": 367.7, "fig4_ratio_chain": 57.1, "fig4_ratio_sample": 15.2}, abs=0.1
    )
    # minutes of the registry: the committed runs' wall_s, one worker
    assert EXPERIMENTS["fig4_scale"].minutes == pytest.approx(
        sum(res.wall_s.values()) / 60, abs=0.05
    )
