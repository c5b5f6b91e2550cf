"""`evs sweep`: validation before anything runs, the same results on every backend, resuming,
clean stops on SIGTERM, failed runs recorded, and the metrics."""

from __future__ import annotations

import csv
import json
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from evs.analysis import backends, metrics, results_file, sweep
from evs.analysis.metrics import relative
from evs.models.runs import load_scene, simulate
from evs.models.trajectory import Trajectory

EVS = [sys.executable, "-m", "evs.analysis.cli"]

SPEC = """
base = "chain_40"
[model]
model = "engine"
[set]
"run.duration_ms" = 12.0
[axes]
"drive.u_max_mm" = {start = 3.0, stop = 4.5, num = 3}
"drive.v_max_mm_s" = [600.0, 1166.0]
[[runs]]
"drive.u_max_mm" = 4.10
"drive.v_max_mm_s" = 1166.0
"drive.t0_ms" = 5.3
[[metrics]]
name = "maxima"
squares = [1, 10]
row = 0
[[metrics]]
name = "arrival"
square = 10
row = 0
[[metrics]]
name = "lateral"
"""


def _spec(tmp_path: Path, text: str = SPEC, name: str = "spec.toml") -> Path:
    p = tmp_path / name
    p.write_text(text)
    return p


def _rows(path: Path) -> list[dict[str, str]]:
    with open(path, newline="") as fh:
        return [{k: v for k, v in r.items() if k != "wall_s"} for r in csv.DictReader(fh)]


def _evs(*args: str, **kw) -> subprocess.CompletedProcess:
    return subprocess.run([*EVS, *args], capture_output=True, text=True, **kw)


def test_runs_are_the_product_then_the_explicit_runs(tmp_path):
    spec = sweep.load_spec(_spec(tmp_path))
    values = [r.values for r in spec.runs]
    assert len(values) == 3 * 2 + 1
    assert values[:2] == [
        {"drive.u_max_mm": 3.0, "drive.v_max_mm_s": 600.0},
        {"drive.u_max_mm": 3.0, "drive.v_max_mm_s": 1166.0},
    ]  # the last axis fastest
    assert values[-1]["drive.t0_ms"] == 5.3
    assert spec.varied == ["drive.u_max_mm", "drive.v_max_mm_s", "drive.t0_ms"]
    assert spec.columns[-3:] == ["status", "message", "wall_s"]
    only = sweep.load_spec(
        {"base": "chain_40", "runs": [{"drive.u_max_mm": 2.0}], "metrics": ["lateral"]}
    )
    assert [r.values for r in only.runs] == [{"drive.u_max_mm": 2.0}]  # no axes: no base run
    log = sweep._axis_values("x.y", {"start": 1.0, "stop": 100.0, "num": 3, "spacing": "log"})
    np.testing.assert_allclose(log, [1.0, 10.0, 100.0], rtol=1e-15)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (("[model]", "[model]\nsteps = 3"), "unknown setting 'steps'"),
        (('"drive.u_max_mm" = {', '"u_max_mm" = {'), "'u_max_mm' is not a dotted scene key"),
        (("num = 3", "num = 0"), "axes.drive.u_max_mm.num: 0 is out of range"),
        (("num = 3}", 'num = 3, spacing = "cubic"}'), "'cubic' is not allowed: allowed linear"),
        (("[600.0, 1166.0]", "[600.0, -5.0]"), r"run 1 \(.*v_max_mm_s = -5.0\).*out of range"),
        (('"drive.v_max_mm_s" = [', '"drive.v_max_inch_s" = ['), "v_max_inch_s is not a key"),
        (('name = "lateral"', 'name = "speed"'), "metric 'speed' is not known: allowed pulse"),
        (("squares = [1, 10]", "squares = [1, 41]"), "square 41 is out of range: allowed 1..40"),
        (('name = "lateral"', 'name = "energy_drift"'), "needs run.fields to include 'energy'"),
        (('base = "chain_40"', 'base = "chain_41"'), "no such scene file or shipped scene"),
        (
            (
                '4.10\n"drive.v_max_mm_s" = 1166.0\n"drive.t0_ms" = 5.3',
                '4.5\n"drive.v_max_mm_s" = 1166.0',
            ),
            "two runs are the same scene and settings",
        ),
    ],
)
def test_bad_spec_is_one_line_exit_2_and_nothing_written(tmp_path, change, message):
    text = SPEC.replace(*change)
    assert text != SPEC
    out = tmp_path / "out"
    res = _evs("sweep", str(_spec(tmp_path, text)), "--out", str(out))
    assert res.returncode == 2, res.stderr
    assert len(res.stderr.strip().splitlines()) == 1 and "Traceback" not in res.stderr
    assert re.search(message, res.stderr), res.stderr
    assert not out.exists()


def test_same_results_with_one_worker_two_workers_and_dask(tmp_path):
    """results.csv, wall times apart, does not depend on the backend. The Dask backend runs on
    a LocalCluster with 2 worker processes (any dask.distributed scheduler works the same)."""
    from distributed import LocalCluster

    spec = _spec(tmp_path)
    one = sweep.run_sweep(spec, tmp_path / "one", workers=1)
    two = sweep.run_sweep(spec, tmp_path / "two", workers=2)
    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        dask = sweep.run_sweep(spec, tmp_path / "dask", scheduler=cluster.scheduler_address)
    assert one.ok == two.ok == dask.ok == 7
    rows = _rows(tmp_path / "one" / "results.csv")
    assert (
        rows == _rows(tmp_path / "two" / "results.csv") == _rows(tmp_path / "dask" / "results.csv")
    )
    info = json.loads((tmp_path / "dask" / "sweep.json").read_text())
    assert info["backend"] == "dask" and info["finished"] and info["totals"]["ok"] == 7
    # the metric columns are the metrics of each run's own trajectory
    scene = load_scene(
        "chain_40", {"run.duration_ms": 12.0, "drive.u_max_mm": 4.5, "drive.v_max_mm_s": 1166.0}
    )
    traj = simulate(scene)
    want = metrics.compute({"name": "maxima", "squares": [1, 10], "row": 0}, traj, scene)
    row = next(
        r for r in rows if r["drive.u_max_mm"] == "4.5" and r["drive.v_max_mm_s"] == "1166.0"
    )
    assert float(row["U_max_10"]) == want["U_max_10"]


def test_resume_skips_done_runs_and_mends_a_torn_line(tmp_path):
    spec = _spec(tmp_path)
    full = sweep.run_sweep(spec, tmp_path / "full", workers=1)
    part = tmp_path / "part"
    part.mkdir()
    lines = (tmp_path / "full" / "results.csv").read_text().splitlines(keepends=True)
    (part / "results.csv").write_text("".join(lines[:3]) + lines[3][:25])  # 2 runs + a torn one
    torn = (part / "results.csv").read_bytes()
    # a reader (evs plot of a running sweep) skips the row being written and changes nothing
    # (before: "line 4, column 'status': missing", exit 2)
    assert list(results_file.read_results(part / "results.csv")["index"]) == [0, 1]
    assert (part / "results.csv").read_bytes() == torn
    res = sweep.run_sweep(spec, part, workers=2)
    assert res.done == full.total - 2 and res.ok == full.total
    assert _rows(part / "results.csv") == _rows(tmp_path / "full" / "results.csv")
    again = sweep.run_sweep(spec, part, workers=2)
    assert again.done == 0
    other = _spec(tmp_path, SPEC.replace('name = "lateral"', 'name = "pulse"\nrow = 0'), "b.toml")
    with pytest.raises(sweep.SweepError, match="holds the results of another spec"):
        sweep.run_sweep(other, part)


def test_failed_runs_are_recorded_and_the_sweep_goes_on(tmp_path):
    """A timestep far above the stability limit (checks off) diverges; the other runs finish."""
    text = SPEC.replace("[model]", "[model]\ncheck_timestep = false").replace(
        "[[runs]]", '[[runs]]\n"run.timestep" = 3.3333333333333335e-4\n'
    )
    res = _evs("sweep", str(_spec(tmp_path, text)), "--out", str(tmp_path / "o"), "--workers", "2")
    assert res.returncode == 1
    assert "1 runs failed" in res.stderr
    rows = _rows(tmp_path / "o" / "results.csv")
    assert [r["status"] for r in rows] == ["ok"] * 6 + ["diverged"]
    assert "simulation diverged at t =" in rows[-1]["message"]


def _sigterm_after_rows(spec: Path, out: Path, *, workers: int, rows: int):
    """Start `evs sweep`, SIGTERM it once results.csv holds ``rows`` rows; (process, stderr)."""
    proc = subprocess.Popen(
        [*EVS, "sweep", str(spec), "--out", str(out), "--workers", str(workers)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    csv_path = out / "results.csv"
    deadline = time.time() + 60
    while time.time() < deadline and (not csv_path.exists() or len(_rows(csv_path)) < rows):
        time.sleep(0.05)
    proc.send_signal(signal.SIGTERM)
    return proc, proc.communicate(timeout=30)[1]


def test_sigterm_leaves_consistent_results_and_no_partial_files(tmp_path):
    many = SPEC.replace("num = 3}", "num = 40}").replace(
        "[[metrics]]", "[output]\ntrajectories = true\n[[metrics]]", 1
    )
    spec = _spec(tmp_path, many)
    out = tmp_path / "o"
    proc, err = _sigterm_after_rows(spec, out, workers=2, rows=3)
    csv_path = out / "results.csv"
    assert proc.returncode == 143, err
    assert "interrupted by SIGTERM" in err and "Traceback" not in err
    rows = _rows(csv_path)
    assert 3 <= len(rows) < 81
    assert [int(r["index"]) for r in rows] == list(range(len(rows)))  # a prefix, in order
    assert csv_path.read_text().endswith("\n")
    assert not [p for p in (out / "runs").iterdir() if p.name.startswith(".")]
    res = sweep.run_sweep(spec, out, workers=2)
    assert res.done == 81 - len(rows) and res.ok == 81
    assert len(list((out / "runs").glob("*.npz"))) == 81


def test_unwritable_out_is_found_before_any_run(tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("")
    res = _evs("sweep", str(_spec(tmp_path)), "--out", str(blocker / "sub"))
    assert res.returncode == 2 and "--out" in res.stderr


def test_sigterm_in_a_one_worker_sweep_stops_it(tmp_path):
    """With one worker the runs are in this process: the signal stops the sweep there, and is
    never recorded as a failed run (it was: status error, "Interrupted: SIGTERM", and the sweep
    went on)."""
    spec = _spec(tmp_path, SPEC.replace("num = 3}", "num = 40}"))
    out = tmp_path / "o"
    proc, err = _sigterm_after_rows(spec, out, workers=1, rows=1)
    csv_path = out / "results.csv"
    assert proc.returncode == 143, err
    assert err == f"evs sweep: interrupted by SIGTERM; {csv_path} holds the runs done so far " \
        "(rerun to resume)\n"  # fmt: skip
    rows = _rows(csv_path)
    assert 1 <= len(rows) < 81 and {r["status"] for r in rows} == {"ok"}
    assert [int(r["index"]) for r in rows] == list(range(len(rows)))


def _workers_of(pid: int) -> list:
    import psutil

    return psutil.Process(pid).children(recursive=True)


def _alive(procs: list) -> list:
    import psutil

    alive = []
    for p in procs:
        try:
            if p.status() != psutil.STATUS_ZOMBIE:
                alive.append(p)
        except psutil.NoSuchProcess:
            pass
    return alive


def test_workers_die_with_a_killed_sweep(tmp_path):
    """``kill -9`` of ``evs sweep``: its workers exit at once (PR_SET_PDEATHSIG) instead of
    staying idle, holding its pipes open."""
    spec = _spec(tmp_path, SPEC.replace("num = 3}", "num = 40}"))
    out = tmp_path / "o"
    proc = subprocess.Popen([*EVS, "sweep", str(spec), "--out", str(out), "--workers", "2"],
                            stderr=subprocess.DEVNULL)  # fmt: skip
    csv_path = out / "results.csv"
    deadline = time.time() + 60
    while time.time() < deadline and (not csv_path.exists() or len(_rows(csv_path)) < 1):
        time.sleep(0.05)  # a row done: the workers have started (and run their initializer)
    workers = _workers_of(proc.pid)
    assert len(workers) >= 2 and proc.poll() is None
    proc.kill()
    proc.wait()
    deadline = time.time() + 5.0  # the bound
    while _alive(workers) and time.time() < deadline:
        time.sleep(0.05)
    left = _alive(workers)
    for p in left:  # (the old code's workers: do not leave them running)
        p.kill()
    assert not left, f"{len(left)} workers still alive 5 s after the sweep was killed"


DAMAGE = {  # what is written over one line of a finished results.csv, and what is reported
    "garbage line": (3, lambda line: "garbage\n", "column 'key': missing (1 of 14 cells)"),
    "non-numeric metric": (
        4,
        lambda line: line.replace(line.split(",")[5], "banana", 1),
        "column 'U_max_1': 'banana' is not allowed: allowed a number or nan",
    ),
}


@pytest.fixture(scope="module")
def finished(tmp_path_factory) -> tuple[Path, Path]:
    """A spec and its finished sweep (one worker, in this process)."""
    d = tmp_path_factory.mktemp("finished")
    spec = _spec(d)
    sweep.run_sweep(spec, d / "o", workers=1, progress=False)
    return spec, d / "o" / "results.csv"


@pytest.mark.parametrize("damage", DAMAGE)
def test_a_damaged_row_is_one_line_exit_2_and_repair_runs_it_again(finished, damage, tmp_path,
                                                                   capsys):  # fmt: skip
    """A garbage middle line, or a metric that is no number: the rerun and ``evs plot`` name
    the file, the line and the column (exit 2, nothing changed); ``--repair`` drops that row,
    runs it again and leaves the file in run order, as a sweep without damage."""
    from evs.analysis import cli

    spec, full = finished
    line, edit, why = DAMAGE[damage]
    out = tmp_path / "o"
    out.mkdir()
    csv_path = out / "results.csv"
    lines = full.read_text().splitlines(keepends=True)
    lines[line - 1] = edit(lines[line - 1])
    csv_path.write_text("".join(lines))
    damaged = csv_path.read_text()
    capsys.readouterr()
    argv = ["sweep", str(spec), "--out", str(out), "--workers", "1", "--json"]
    assert cli.main(argv) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"evs sweep: error: {csv_path}: line {line}, {why}; rerun with --repair")
    assert err.count("\n") == 1 and csv_path.read_text() == damaged
    png = tmp_path / "map.png"
    plot = ["plot", str(out), "--x", "drive.u_max_mm", "--y", "drive.v_max_mm_s", "--z", "V_max_10"]
    assert cli.main([*plot, "--out", str(png)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"evs plot: error: {csv_path}: line {line}, {why}; `evs sweep SPEC")
    assert err.count("\n") == 1 and not png.exists()
    assert cli.main([*argv, "--repair"]) == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out)["done_now"] == 1
    assert (
        captured.err == f"{csv_path}: line {line}, {why}: dropped 1 damaged row, to be run again\n"
    )
    assert _rows(csv_path) == _rows(full)  # the same rows, in run order
    assert cli.main([*plot, "--out", str(png)]) == 0


def test_check_rows_names_the_line_and_the_column():
    """Every rule of a results row, with a message holding a newline (a quoted cell over two
    lines: the line numbers are the file's)."""
    header = "index,key,drive.u_max_mm,c,status,message,wall_s\n"
    good = "0,00ff,auto,1.5,ok,,0.1\n"
    cases = {
        '1,0a,3.0,,error,"two\nlines",0.2\n': None,  # a failed run: no metric
        "-1,0b,3.0,nan,ok,,0.1\n": "column 'index': '-1' is not allowed: allowed a whole",
        "2,XY,3.0,1,ok,,0.1\n": "column 'key': 'XY' is not allowed: allowed a hexadecimal key",
        "2,0c,3.0,1,done,,0.1\n": "column 'status': 'done' is not allowed: allowed ok, diverged",
        "2,0d,3.0,1,ok,,\n": "column 'wall_s': '' is not allowed: allowed a number or nan",
        "2,0e,3.0,1,ok,,0.1,9\n": "8 cells, more than the 7 columns",
        "\n": "column 'index': missing (0 of 7 cells)",
        "2,00ff,3.0,1,ok,,0.1\n": "column 'key': '00ff' is on line 2 already",
    }
    for row, why in cases.items():
        text = header + good + '1,0a,3.0,,error,"two\nlines",0.2\n' + row
        got = results_file.check_rows(results_file._records(text))
        if why is None:
            assert got == [(5, "column 'key': '0a' is on line 3 already")]  # (itself, again)
        else:
            assert len(got) == 1 and got[0][0] == 5 and got[0][1].startswith(why), got
    assert results_file.check_rows(results_file._records("index,x,status\n")) == [
        (1, "the header: not a results header (index, key, ..., status, message, wall_s)")
    ]


def test_worker_count_is_checked_capped_and_warned(tmp_path, monkeypatch, capsys):
    """0, a negative count or not an int: one line (ValueError, TypeError; exit 2 in the CLI).
    More workers than runs: capped at the runs; more than the cores: one line says so."""
    spec = sweep.load_spec(
        {"base": "chain_40", "set": {"run.duration_ms": 2.0}, "metrics": ["lateral"],
         "axes": {"drive.u_max_mm": [2.0, 3.0, 4.0]}}
    )  # fmt: skip
    for bad, exc in ((0, ValueError), (-2, ValueError), ("2", TypeError), (True, TypeError)):
        with pytest.raises(exc, match=rf"^workers: {bad!r} .*allowed an int >= 1$"):
            sweep.run_sweep(spec, tmp_path / "bad", workers=bad)
    assert not (tmp_path / "bad").exists()
    monkeypatch.setattr(backends, "cpu_count", lambda: 2)
    capsys.readouterr()
    res = sweep.run_sweep(spec, tmp_path / "o", workers=1000, progress=False)
    assert res.ok == 3
    assert json.loads((tmp_path / "o" / "sweep.json").read_text())["workers"] == 3
    assert capsys.readouterr().err == (
        "warning: workers = 1000: 3 worker processes on 2 cores share them (the default is one "
        "per core)\n"
    )
    for n in ("0", "-3"):
        res = _evs("sweep", str(_spec(tmp_path)), "--out", str(tmp_path / "cli"), "--workers", n)
        assert res.returncode == 2
        assert (
            res.stderr == f"evs sweep: error: --workers: {n} is out of range: allowed an int >= 1\n"
        )
    assert not (tmp_path / "cli").exists()


# ---- metrics -------------------------------------------------------------------------------
def _synthetic(u_row: np.ndarray, t: np.ndarray) -> Trajectory:
    u = np.zeros((len(t), 1, u_row.shape[1]))
    u[:, 0] = u_row
    return Trajectory(t=t, u=u, v=np.zeros_like(u), theta=np.zeros_like(u))


def test_arrival_interpolates_the_crossing():
    t = np.linspace(0, 1e-2, 11)
    u = np.zeros((11, 3))
    u[:, 0] = 1.0
    u[:, 2] = np.clip((t - 3e-3) / 2e-3, 0, 1)  # reaches 0.5 at t = 4 ms
    scene = load_scene("sample_6x40", {"lattice.rows": 1, "lattice.columns": 3})  # its shape
    got = metrics.arrival(_synthetic(u, t), scene, square=3, row=0)
    assert got == {"arrival_ms_3": pytest.approx(4.0, rel=1e-12)}
    u[:, 2] = 0.0
    assert np.isnan(metrics.arrival(_synthetic(u, t), scene, square=3, row=0)["arrival_ms_3"])


def test_diff_metric_is_the_e6_comparison():
    """diff against dofs (x, rz) is max |u - u_noy| / max |u_noy| over the row."""
    scene = load_scene("sample_6x40", {"run.duration_ms": 6.0})
    traj = simulate(scene)
    noy = simulate(scene.with_overrides({"physics.dofs": ["x", "rz"]}))
    got = metrics.diff(traj, scene, set={"physics.dofs": ["x", "rz"]}, row=2)
    assert got["diff_row2"] == relative(traj.u[:, 2], noy.u[:, 2])
    assert got["diff_row2"] > 1e-3  # y freedom changes the pulse (E6)


def test_energy_drift_is_small_for_the_conservative_chain():
    """The energy chain conserves energy once the drive stops working. Measured on this scene
    (DOP853, rtol 1e-10): 3.2e-10 with the default quiet = 1e-6 (the bound is ~15x that); with
    a looser quiet the drive's remaining work shows: 8.3e-8 at 1e-4, 5.2e-7 at 1e-3."""
    scene = load_scene(
        "chain_40",
        {
            "run.duration_ms": 30.0,
            "run.fields": ["u", "v", "theta", "energy"],
            "drive.u_max_mm": 2.0,
            "drive.v_max_mm_s": 2000.0,
        },
    )
    traj = simulate(scene, model="chain")
    drift = metrics.energy_drift(traj, scene)["energy_drift"]
    assert 0 <= drift < 5e-9
    loose = metrics.energy_drift(traj, scene, quiet=1e-3)["energy_drift"]
    assert loose > 100 * drift  # the drive still works at 1e-3 of its peak speed


def test_plot_of_a_results_table(tmp_path):
    """A full grid is drawn as a colour map, failed runs are crossed out; the CLI writes it."""
    from evs.analysis.figures.sweep import plot_sweep

    X, Y = np.meshgrid([1.0, 2.0, 3.0], [10.0, 20.0])
    table = {
        "a.x": X.ravel(),
        "b.y": Y.ravel(),
        "m": (X * Y).ravel(),
        "status": np.array(["ok"] * 5 + ["diverged"]),
    }
    fig = plot_sweep(table, "a.x", "b.y", "m")
    ax = fig.axes[0]
    assert ax.get_xlabel() == "a.x" and ax.get_ylabel() == "b.y"
    grid = ax.collections[0].get_array()
    assert np.ma.count_masked(grid) == 1 and grid.max() == 40.0
    assert "1 runs failed" in ax.get_legend().get_texts()[0].get_text()
    with pytest.raises(ValueError, match="column 'zz' is not in the results"):
        plot_sweep(table, "a.x", "b.y", "zz")
    spec = _spec(tmp_path)
    sweep.run_sweep(spec, tmp_path / "o", workers=1)
    png = tmp_path / "map.png"
    args = ["plot", str(tmp_path / "o"), "--x", "drive.u_max_mm", "--y", "drive.v_max_mm_s"]
    res = _evs(*args, "--z", "V_max_10", "--out", str(png))
    assert res.returncode == 0, res.stderr
    assert png.stat().st_size > 10_000
    bad = _evs(*args, "--z", "nope", "--out", str(png))
    assert bad.returncode == 2 and "column 'nope'" in bad.stderr


def test_a_worker_compiles_each_structure_once(tmp_path, monkeypatch):
    """Runs that differ in the drive (and model fields) reuse the worker's compiled model."""
    from evs.models import engine

    engine.clear_cache()
    calls = []
    compile_ = engine.Structure.compile
    monkeypatch.setattr(
        engine.Structure, "compile", classmethod(lambda cls, s: calls.append(1) or compile_(s))
    )
    text = SPEC.replace("[[runs]]", '[[runs]]\n"lattice.k_N_m" = 15000.0\n')
    res = sweep.run_sweep(_spec(tmp_path, text), tmp_path / "o", workers=1)  # in this process
    assert res.ok == 7 and len(calls) == 1


def test_a_run_the_model_cannot_simulate_is_a_spec_error(tmp_path):
    text = SPEC.replace('model = "engine"', 'model = "chain"').replace(
        '"drive.t0_ms" = 5.3', '"drive.t0_ms" = 5.3\n"physics.damping_N_m_s_rad" = 1e-6'
    )
    with pytest.raises(sweep.SweepError, match=r"run 6: .*has damping, which the chain model"):
        sweep.load_spec(_spec(tmp_path, text))


def test_shipped_specs_load_by_name():
    """`evs sweep impacts_lattice`: the example specs ship with the package (analysis/sweeps)."""
    names = [p.stem for p in sweep.shipped_specs()]
    assert {"impacts_engine", "impacts_lattice"} <= set(names)
    by_name = sweep.load_spec("impacts_lattice")
    by_path = sweep.load_spec(sweep.SPECS_DIR / "impacts_lattice.toml")
    assert [r.key for r in by_name.runs] == [r.key for r in by_path.runs]
    with pytest.raises(sweep.SweepError, match=r"'impacts_nope': no such sweep spec .* allowed "):
        sweep.load_spec("impacts_nope")


def test_workers_with_a_scheduler_is_an_option_that_does_nothing(tmp_path, capsys):
    """The scheduler's workers run the sweep: --workers beside --scheduler did nothing, silently."""
    from evs.analysis import cli

    argv = ["sweep", str(_spec(tmp_path)), "--out", str(tmp_path / "o"), "--workers", "2"]
    rc = cli.main([*argv, "--scheduler", "tcp://127.0.0.1:1"])
    err = capsys.readouterr().err
    assert rc == 2 and "--workers 2 does not apply with --scheduler" in err
    assert err.count("\n") == 1 and not (tmp_path / "o").exists()


def _square(x: float) -> dict:
    return {"y": x * x, "status": "ok"}


class _Boom(Exception):
    pass


def _fails_at_two(x: float) -> dict:
    if x == 2.0:
        raise _Boom
    return {"y": x, "status": "ok"}


def test_append_rows_is_resumable_in_order_and_closes_its_backend(tmp_path):
    """The one row runner (sweeps and maps): the header once, each row in todo's order with its
    own cells, appended on a second call; an exception stops the backend's workers."""
    path = tmp_path / "results.csv"
    cols = ["index", "key", "x", "y", "status"]
    todo = [({"index": i, "key": f"k{i}", "x": x}, x) for i, x in enumerate([1.5, 0.5])]
    results_file.append_rows(path, cols, backends._Serial(), _square, todo)
    results_file.append_rows(
        path, cols, backends._Serial(), _square, [({"index": 2, "key": "k2"}, 3.0)]
    )
    assert path.read_text() == (
        "index,key,x,y,status\n0,k0,1.5,2.25,ok\n1,k1,0.5,0.25,ok\n2,k2,,9.0,ok\n"
    )

    closed = []

    class Backend(backends._Serial):
        def close(self, *, cancel: bool = False) -> None:
            closed.append(cancel)

    other = tmp_path / "other.csv"
    todo = [({"index": i}, x) for i, x in enumerate([1.0, 2.0, 3.0])]
    with pytest.raises(_Boom):
        results_file.append_rows(other, ["index", "y"], Backend(), _fails_at_two, todo)
    assert other.read_text().startswith("index,y\n")
    assert closed == [True]


def test_a_timestep_of_the_wrong_type_in_a_spec_is_one_line(tmp_path, capsys):
    """[model] timestep = "1e-4" is a TypeError in Settings; in a spec it is bad input: one
    line, exit 2 (before: a traceback, exit 1)."""
    from evs.analysis import cli

    text = SPEC.replace("[model]", '[model]\ntimestep = "1e-4"')
    rc = cli.main(["sweep", str(_spec(tmp_path, text)), "--out", str(tmp_path / "o")])
    err = capsys.readouterr().err
    assert rc == 2 and err.count("\n") == 1 and "timestep = '1e-4' (str) is not a timestep" in err
