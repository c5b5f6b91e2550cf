"""Nothing wrong is ever shown as right, for input: scenes too large to build, drives past what
rigid squares on hinges can do, divergence at a stable timestep, timesteps that put the records
off the grid, options that would do nothing, and messages that echo what the user wrote.

Each test asserts the message, the exit code and that nothing partial is left (the ``--out``
file is not created). The large scenes are refused before anything is built: the tests make
any build fail them.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pytest

from evs.analysis import cli, sweep
from evs.mjcf_gen import build
from evs.mjcf_gen import cost as cost_model
from evs.mjcf_gen.cost import Cost, TooLargeError, build_cost, check_cost
from evs.mjcf_gen.limits import STRAIN_LIMIT, contact_limits, hinge_strain
from evs.mjcf_gen.scene import Scene, SceneError, record_substeps
from evs.models import engine, runs
from evs.models.engine import Engine
from evs.models.model import META_BYTES, CostLaws
from evs.models.runs import Settings, load_scene
from evs.models.trajectory import Trajectory
from tests.conftest import GL_BACKEND

ROOT = Path(__file__).resolve().parents[2]
SAMPLE = ROOT / "models" / "scenes" / "sample_6x40.toml"
HUGE = ["--set", "lattice.rows=200", "--set", "lattice.columns=2000"]
# the example of an absurd drive: |theta| ~ 8 rad, neighbour strain -347%
ABSURD = ["--set", "drive.u_max_mm=50", "--set", "drive.v_max_mm_s=100000"]
CONTACT = math.pi / 4 - math.radians(25.0)  # prl2017's contact limit, rad


def _evs(capsys, *argv: str) -> tuple[int, str, str]:
    capsys.readouterr()
    rc = cli.main([*argv])
    out, err = capsys.readouterr()
    return rc, out, err


def _one_error_line(err: str, verb: str) -> str:
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith(f"evs {verb}: error: ") and "Traceback" not in err
    return lines[0]


@pytest.fixture
def no_build(monkeypatch):
    """Any MuJoCo build from here on fails the test: a refusal must come before it."""

    def refuse(*a, **k):
        raise AssertionError("built a model before refusing it")

    monkeypatch.setattr(engine.Structure, "compile", classmethod(refuse))
    monkeypatch.setattr(engine, "build_spec", refuse)
    monkeypatch.setattr(build, "build_spec", refuse)


def _scene_file(tmp_path: Path, old: str, new: str, name: str = "s.toml") -> Path:
    text = SAMPLE.read_text()
    assert old in text
    path = tmp_path / name
    path.write_text(text.replace(old, new))
    return path


# ---- A. large scenes -------------------------------------------------------------------------
def test_a_large_scene_is_refused_before_building(tmp_path, capsys, no_build):
    """200 x 2000 squares (the issue's silent 120 s): refused with the estimate, the limit and
    --force, before anything is built; no output."""
    out = tmp_path / "big.npz"
    rc, _, err = _evs(capsys, "run", "sample_6x40", *HUGE, "--out", str(out))
    line = _one_error_line(err, "run")
    assert rc == 2
    assert "building 200x2000 engine model and running it: estimated " in line
    assert "over the limit of 120 s and " in line and "of this machine's" in line
    assert "use a smaller lattice, or --force" in line
    assert not out.exists()


def test_a_large_scene_in_a_sweep_is_refused_before_anything_runs(tmp_path, capsys, no_build):
    spec = tmp_path / "big.toml"
    spec.write_text(
        'base = "sample_6x40"\n[set]\n"lattice.rows" = 100\n"lattice.columns" = 500\n'
        '[[runs]]\n"drive.u_max_mm" = 3.0\n[[metrics]]\nname = "lateral"\n'
    )
    out = tmp_path / "sweep_out"
    rc, _, err = _evs(capsys, "sweep", str(spec), "--out", str(out))
    line = _one_error_line(err, "sweep")
    assert rc == 2
    assert f"{spec}: run 0: building 100x500 engine model and running it: estimated " in line
    assert "over the limit of 120 s (laws fitted to measured builds" in line and "--force" in line
    assert not out.exists()


@pytest.mark.skipif(GL_BACKEND is None, reason="no headless OpenGL (EGL or OSMesa)")
def test_a_large_movie_is_refused_before_simulating(tmp_path, capsys, no_build, monkeypatch):
    """`evs movie` builds a render model of the scene too: its estimate is checked before the
    simulation (and --force passes to both)."""
    scene = _scene_file(tmp_path, "rows = 6\ncolumns = 40", "rows = 200\ncolumns = 2000")
    out = tmp_path / "m.mp4"
    rc, _, err = _evs(capsys, "movie", str(scene), "--out", str(out))
    line = _one_error_line(err, "movie")
    assert rc == 2 and "building 200x2000 render model: estimated " in line
    assert "--force" in line and not out.exists()
    seen = []

    def captured(scene, *, settings, progress, **kw):
        seen.append(settings)
        raise ValueError("stopped after the checks")

    monkeypatch.setattr(runs, "simulate", captured)
    rc, _, err = _evs(capsys, "movie", str(scene), "--out", str(out), "--force")
    assert rc == 2 and "stopped after the checks" in err and seen[0].force
    assert not out.exists()


def test_a_force_skips_only_the_refusal(tmp_path, capsys, monkeypatch, no_build):
    """--force (Settings.force) passes the estimate's check, and nothing else: the CLI hands it
    to the model settings; it is not part of the run's key (as_dict)."""
    scene = load_scene("sample_6x40", {"lattice.rows": 200, "lattice.columns": 2000})
    with pytest.raises(TooLargeError, match="200x2000 engine model"):
        runs.check(scene, Settings())
    runs.check(scene, Settings(force=True))  # the estimate logic only: no build here
    with pytest.raises(ValueError, match="has lateral = 'free' with 200 rows"):
        runs.check(scene, Settings(model="chain", force=True))  # other checks still apply
    assert Settings(force=True).as_dict() == Settings().as_dict()
    with pytest.raises(ValueError, match=r"force = 'yes': allowed true or false"):
        Settings(force="yes")
    seen = []

    def captured(scene, *, settings, progress, **kw):
        seen.append(settings)
        raise ValueError("stopped after the checks")

    monkeypatch.setattr(runs, "simulate", captured)
    out = tmp_path / "big.npz"
    rc, _, err = _evs(capsys, "run", "sample_6x40", *HUGE, "--out", str(out), "--force")
    assert rc == 2 and "stopped after the checks" in err and seen[0].force
    assert not out.exists()
    # the sweep: --force validates the spec that is refused without it
    raw = {
        "base": "sample_6x40",
        "set": {"lattice.rows": 200, "lattice.columns": 2000},
        "runs": [{"drive.u_max_mm": 3.0}],
        "metrics": ["lateral"],
    }
    with pytest.raises(sweep.SweepError, match="run 0: building 200x2000 engine model"):
        sweep.load_spec(raw)
    assert sweep.load_spec(raw, force=True).settings.force
    assert sweep.load_spec(raw | {"model": {"force": True}}).settings.force


def test_a_memory_limit_and_the_lattice_estimate(monkeypatch):
    """The memory limit is a fraction of this machine's memory; the lattice's memory is its
    records and solver states, most of it here, so the message names the records."""
    scene = load_scene(
        "sample_6x40",
        {"lattice.rows": 200, "lattice.columns": 2000, "run.record_rate_hz": 30000.0},
    )
    cost = runs.cost(scene, Settings(model="lattice"))
    n, nrec = 200 * 2000, len(scene.run.record_times())
    # records: u, v, theta and t; states: 6 values a square, twice; DOP853's 16 stages; the
    # limits' 64-record chunks of 4 values a square
    assert cost.nbytes == 8 * (nrec * (3 * n + 1 + 2 * 6 * n) + 16 * 6 * n + 4 * n * 64)
    assert cost.records == nrec == 601 and cost.output_bytes == 8 * nrec * (3 * n + 1) + 2**14
    monkeypatch.setattr(cost_model, "physical_memory", lambda: 8.0 * 2**30)
    with pytest.raises(TooLargeError) as exc:
        runs.check(scene, Settings(model="lattice"))
    msg = str(exc.value)
    assert msg.startswith(
        f"running 200x2000 lattice model: estimated {cost.estimate(' and ')}, over the limit "
        "of 120 s and 4 GiB"
    )
    assert cost.estimate(" and ").endswith(", 28 GiB and 5.4 GiB output (601 records)")
    assert "4 GiB (50% of this machine's 8 GiB) and 2 GiB of output" in msg
    assert "the records are too many (601 records of 400000 squares, 5.4 GiB output)" in msg
    check_cost(Cost("x", None, 3.9 * 2**30), force=False)  # under the limit: passes


@pytest.fixture
def no_run(monkeypatch):
    """The lattice and chain models fail the test if they start: a refusal must come first."""

    def refuse(*a, **k):
        raise AssertionError("ran a model before refusing it")

    from evs.models import chain_scene, lattice_ode

    monkeypatch.setattr(lattice_ode, "LatticeODE", refuse)
    monkeypatch.setattr(chain_scene, "Chain", refuse)


@pytest.mark.parametrize(
    ("scene", "argv", "what"),
    [
        ("sample_6x40", ["--model", "lattice"], "running 200x2000 lattice model"),
        (
            "sample_6x40",
            ["--model", "lattice", "--method", "RK4", "--timestep", "T_rec/64"],
            "running 200x2000 lattice model",
        ),
        ("chain_40", ["--model", "chain"], "running 2x400000 chain model"),
    ],
)
def test_a_every_model_is_refused_over_the_time_limit(
    tmp_path, capsys, no_build, no_run, scene, argv, what
):
    """The issue's lattice run of 200 x 2000 squares (181 s of silence, then a 586 MB file) is
    refused with its estimate, as the engine's build is; so is a chain of 400000 columns
    (before: both ran, unguarded)."""
    size = HUGE if scene == "sample_6x40" else ["--set", "lattice.columns=400000"]
    out = tmp_path / "big.npz"
    rc, _, err = _evs(capsys, "run", scene, *argv, *size, "--out", str(out))
    line = _one_error_line(err, "run")
    assert rc == 2 and f"{what}: estimated " in line
    assert " output (61 records), over the limit of 120 s" in line
    assert "(laws fitted to measured builds and runs, evs.mjcf_gen.cost and " in line
    assert line.endswith(
        ": use a shorter run.duration_ms or a smaller lattice, or --force (force=True) to run "
        "it anyway"
    )
    assert not out.exists()


@pytest.mark.parametrize(
    ("over", "records"),
    [("run.record_rate_hz=1e9", 20000001), ("run.duration_ms=2e7", 60000001)],
)
@pytest.mark.parametrize("model", ["engine", "lattice", "chain"])
def test_a_too_many_records_are_named(tmp_path, capsys, no_build, no_run, model, over, records):
    """Records too many for memory and output: the message names them (count, squares,
    output) and what makes fewer, not "use a smaller lattice" (before: it said that, or the
    lattice and chain ran)."""
    scene = "chain_40" if model == "chain" else "sample_6x40"
    squares = 80 if model == "chain" else 240
    argv = ["run", scene, "--model", model, "--set", over, "--out", str(tmp_path / "r.npz")]
    rc, _, err = _evs(capsys, *argv)
    line = _one_error_line(err, "run")
    assert rc == 2
    assert f" output ({records} records), over the limit of " in line
    assert f": the records are too many ({records} records of {squares} squares, " in line
    assert line.endswith(
        "output): record fewer, with a lower run.record_rate_hz or a shorter run.duration_ms, "
        "or --force (force=True) to run it anyway"
    )
    assert "smaller lattice" not in line


def test_a_a_run_over_two_seconds_says_so_in_one_line(capsys, monkeypatch, no_run):
    """A run estimated over PROGRESS_ABOVE_S prints its estimate, one line, before it starts,
    when it shows progress (`evs run`: progress=None; before: the lattice and chain were
    silent); the engine's line is the whole run's, its build included, and its own build line
    is not repeated. Without progress (sweeps, figures) only the engine's build says so."""
    monkeypatch.setattr(engine.Structure, "compile", classmethod(lambda *a: 1 / 0))
    engine.clear_cache()
    for scene, settings in (
        (load_scene("sample_6x40", {"lattice.rows": 40, "lattice.columns": 200}), Settings()),
        (
            load_scene("sample_6x40", {"lattice.rows": 24, "lattice.columns": 160}),
            Settings(model="lattice", method="RK4", timestep="T_rec/64"),
        ),
        (load_scene("chain_40", {"lattice.columns": 20000}), Settings(model="chain")),
    ):
        est = runs.cost(scene, settings)
        assert cost_model.PROGRESS_ABOVE_S < est.seconds < cost_model.BUILD_LIMIT_S
        capsys.readouterr()
        with pytest.raises((ZeroDivisionError, AssertionError)):  # stopped where it starts
            runs.simulate(scene, settings=settings, progress=None)
        assert capsys.readouterr().err == f"{est}\n"
        with pytest.raises((ZeroDivisionError, AssertionError)):
            runs.simulate(scene, settings=settings, progress=False)
        alone = build_cost(scene)  # the engine's build, as before
        assert capsys.readouterr().err == (f"{alone}\n" if settings.model == "engine" else "")
        assert str(est).startswith(f"{est.what}: estimated ") and " output (61 records)" in str(est)
    assert est.what == "running 2x20000 chain model"
    for settings in (Settings(), Settings(model="lattice"), Settings(model="chain")):
        small = runs.cost(load_scene("chain_40"), settings)  # 0.1 to 0.5 s: silent
        cost_model.announce(small)
        assert small.seconds < cost_model.PROGRESS_ABOVE_S and capsys.readouterr().err == ""


def test_a_build_laws_are_the_measured_ones():
    """The laws in evs.mjcf_gen.cost, fitted again from benchmarks/results/stability.json's CPU
    times (the wall times of a shared machine carry its load): the same exponents and
    coefficients (to their 3 printed digits); each measured build within 40% of the spec and
    compile laws' sum, each stability analysis within 40% of its law (measured: 21% and 25%,
    on a shared machine)."""
    doc = json.loads((ROOT / "benchmarks" / "results" / "stability.json").read_text())
    built = [e for e in doc["results"] if "failed" not in e["build"]]
    n = np.array([e["bodies"] for e in built], float)
    spec = np.array([e["build"]["build_spec_cpu_s"] for e in built])
    comp = np.array([e["build"]["compile_cpu_s"] for e in built])
    st = np.array([e["sparse"]["sparse_cpu_s"] for e in built])
    mib = np.array([e["build"]["peak_rss_mib"] for e in built])
    big = n >= 1000
    laws = (
        (cost_model.SPEC_S_LAW, spec),
        (cost_model.COMPILE_S_LAW, comp),
        (cost_model.STABILITY_S_LAW, st),
    )
    for law, y in laws:
        e, logc = np.polyfit(np.log(n[big]), np.log(y[big]), 1)
        assert law[1] == pytest.approx(e, abs=1e-3)
        assert law[0] == pytest.approx(math.exp(logc), rel=5e-3)
    build = sum(c * n[big] ** e for c, e in (cost_model.SPEC_S_LAW, cost_model.COMPILE_S_LAW))
    assert np.all(np.abs(build / (spec + comp)[big] - 1) <= 0.4)
    c, e = cost_model.STABILITY_S_LAW
    assert np.all(np.abs(c * n[big] ** e / st[big] - 1) <= 0.4)
    slope, base = np.polyfit(n, mib, 1)
    assert cost_model.BUILD_MIB_LAW == pytest.approx((base, slope), rel=5e-3)
    # what the limit means: 60x300 (18000 squares) is well under it, 100x330 (measured) over;
    # the largest lattice under it has 31900 squares (evs.mjcf_gen.cost)
    sample = load_scene("sample_6x40", {"lattice.rows": 60, "lattice.columns": 300})
    assert build_cost(sample).seconds < cost_model.BUILD_LIMIT_S / 2
    near = {"lattice.rows": 100, "lattice.columns": 319}
    assert build_cost(load_scene("sample_6x40", near)).seconds < cost_model.BUILD_LIMIT_S
    over = {"lattice.rows": 100, "lattice.columns": 330}
    assert build_cost(load_scene("sample_6x40", over)).seconds > cost_model.BUILD_LIMIT_S


def _two_point_law(n, y) -> tuple[float, float]:
    """(a, b) of y = a + b n through the points of the smallest and the largest n (a >= 0,
    else through 0), as benchmarks/model_cost.py fits."""
    n, y = np.asarray(n, float), np.asarray(y, float)
    lo, hi = int(np.argmin(n)), int(np.argmax(n))
    b = (y[hi] - y[lo]) / (n[hi] - n[lo])
    a = y[lo] - b * n[lo]
    return (a, b) if a >= 0 else (0.0, y[hi] / n[hi])


def _measured_scene(r: dict):
    run = {"run.duration_ms": r["duration_s"] * 1e3}
    if r["records"] == 601:
        run["run.record_rate_hz"] = 30000.0
    if r["model"] == "chain":
        return load_scene("chain_40", {"lattice.columns": r["columns"], **run})
    size = {"lattice.rows": r["rows"], "lattice.columns": r["columns"]}
    return load_scene("sample_6x40", size | run)


def test_a_run_laws_are_the_measured_ones():
    """Every model's laws (evs.models.runs.MODELS), fitted again from
    benchmarks/results/model_cost.json: the same coefficients (to their 3 printed digits); each
    measured point within a factor of 2 of its law (measured: 0.55 to 1.92; the lattice's laws
    run over at the sizes between 240 and 400000 squares, whose per-square cost the largest
    sets); each file's size at most the estimate and within META_BYTES of it; the memory
    estimate of the lattice's and chain's runs 0.9 to 1.6 times numpy's traced peak
    (measured: 0.97 to 1.34)."""
    doc = json.loads((ROOT / "benchmarks" / "results" / "model_cost.json").read_text())
    measured = doc["runs"]
    laws = {m: runs.MODELS[m].laws for m in runs.MODELS}
    checked = []

    def check(law, points, per):
        n = [p["columns"] if p["model"] == "chain" else p["squares"] for p in points]
        y = [p["wall_s"] / p[per] for p in points]
        a, b = _two_point_law(n, y)
        assert law == pytest.approx((a, b), rel=5e-3, abs=1e-12)
        for ni, yi in zip(n, y, strict=True):
            assert 0.5 <= CostLaws.seconds(law, ni) / yi <= 2.0, (law, ni)
        checked.append(len(points))

    def sel(model, method, rtol=None):  # the runs at 3 kHz (20 ms, and the large ones' 1 ms)
        return [
            r
            for r in measured
            if r["model"] == model
            and r["method"] == method
            and r["records"] != 601
            and rtol in (None, r["rtol"])
        ]

    for integ, law in laws["engine"].step.items():
        check(law, sel("engine", integ), "steps")
    check(laws["lattice"].step["RK4"], sel("lattice", "RK4"), "steps")
    check(laws["lattice"].step["evaluation"], sel("lattice", "DOP853", 1e-10), "nfev")
    check(laws["chain"].step["evaluation"], sel("chain", "DOP853"), "nfev")
    for model, law in laws.items():
        fine = [
            r
            for r in measured
            if r["model"] == model and (r["records"] == 601 or r["squares"] == 400000)
        ]
        n, y = [r["squares"] for r in fine], [r["record_s"] for r in fine]
        assert law.record == pytest.approx(_two_point_law(n, y), rel=5e-3, abs=1e-12)
    for method, per_T in laws["lattice"].evaluations_per_T.items():
        counts = [r["nfev"] / r["T"] for r in sel("lattice", method, 1e-10) if r["records"] == 61]
        assert per_T == pytest.approx(float(np.median(counts)), rel=5e-3)
    counts = [r["nfev"] / r["T"] for r in sel("chain", "DOP853") if r["records"] == 61]
    assert laws["chain"].evaluations_per_T["DOP853"] == pytest.approx(np.median(counts), rel=5e-3)
    assert len(checked) == 7 and min(checked) >= 4  # every law, four sizes or more each
    for r in measured:
        scene = _measured_scene(r)
        method = {"method": r["method"]} if r["model"] != "chain" else {}
        if r["model"] == "lattice" and r["method"] == "RK4":
            method["timestep"] = f"T_rec/{r['steps'] // (r['records'] - 1)}"
        if r["rtol"] not in (None, 1e-10):
            method["rtol"] = r["rtol"]
        est = runs.cost(scene, Settings(model=r["model"], **method))
        assert r["file_bytes"] <= est.output_bytes <= r["file_bytes"] + META_BYTES
        if "peak_traced_bytes" in r:
            assert 0.9 <= est.nbytes / r["peak_traced_bytes"] <= 1.6, r


def test_a_long_build_says_so_before_it_starts(capsys, monkeypatch):
    """A build estimated over PROGRESS_ABOVE_S prints one line on stderr before it starts; the
    engine calls it just before compiling (the compile is stopped here)."""
    scene = load_scene("sample_6x40", {"lattice.rows": 40, "lattice.columns": 200})
    est = build_cost(scene)
    assert est.seconds > cost_model.PROGRESS_ABOVE_S

    def stop(*a, **k):
        raise RuntimeError("stopped before the build")

    monkeypatch.setattr(engine.Structure, "compile", classmethod(stop))
    engine.clear_cache()
    capsys.readouterr()
    with pytest.raises(RuntimeError, match="stopped before the build"):
        engine.structure(scene)
    err = capsys.readouterr().err
    assert err == f"building 40x200 engine model: estimated {est.estimate()}\n"
    assert err.startswith("building 40x200 engine model: estimated ") and " MiB\n" in err
    cost_model.announce(build_cost(load_scene("sample_6x40")))  # 0.02 s: silent
    assert capsys.readouterr().err == ""


# ---- B. physically absurd drives -------------------------------------------------------------
@pytest.mark.parametrize(
    ("scene", "model"),
    [
        ("sample_6x40", []),
        ("sample_6x40", ["--model", "lattice"]),
        ("chain_40", ["--model", "chain"]),
    ],
)
def test_b_a_drive_past_contact_warns_once_and_is_recorded(tmp_path, capsys, scene, model):
    """The issue's drive (50 mm at 100 m/s): it runs (exit 0) but says once on stderr what was
    exceeded, its value, the limit and that the model has no contact, and the Trajectory's
    meta["limits"] records it."""
    out = tmp_path / "absurd.npz"
    argv = ["run", scene, *model, *ABSURD, "--set", "run.duration_ms=3", "--out", str(out)]
    rc, _, err = _evs(capsys, *argv, "--quiet")
    assert rc == 0
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    name = model[1] if model else "engine"
    assert lines[0].startswith(f"warning: {scene} ({name} model): theta = ")
    assert f"rad, past the contact limit {CONTACT:.3g} rad (squares would touch)" in lines[0]
    assert "past +-0.5 (first at t = 0.6667 ms); the model has no contact" in lines[0]
    lim = Trajectory.load(out).meta["limits"]
    assert lim["exceeded"] == ["contact", "strain"]
    assert lim["contact_limits"] == pytest.approx([-(math.pi / 4 + math.radians(25)), CONTACT])
    assert lim["theta_max"] > 1.5 and lim["strain_max"] > 1.0 and lim["strain_limit"] == 0.5


def test_b_near_the_contact_limit_is_not_a_warning(capsys):
    """tests/system/test_hard_cases.py case (a): the chain soliton at 0.9 of the contact limit, on
    purpose; it stays inside both limits and says nothing."""
    scene = load_scene(
        "soliton_chain",
        {"drive.amplitude_rad": 0.9 * CONTACT, "lattice.columns": 60, "run.duration_ms": 20.0},
    )
    capsys.readouterr()
    traj = runs.simulate(scene)
    lim = traj.meta["limits"]
    assert capsys.readouterr().err == ""
    assert lim["exceeded"] == [] and lim["t_exceeded"] is None
    assert 0.8 * 0.9 * CONTACT < lim["theta_max"] < CONTACT
    assert abs(lim["strain_min"]) < STRAIN_LIMIT and lim["strain_max"] < STRAIN_LIMIT


def test_b_limits_are_the_geometry_of_the_squares():
    """Contact at theta0 + theta = +-pi/4 (a square's edge then lies along its neighbour's);
    the strain is the centre distance's relative change."""
    lo, hi = contact_limits(math.radians(25.0))
    assert hi == pytest.approx(CONTACT) and lo == pytest.approx(-math.radians(70.0))
    a = 0.01
    u = np.zeros((1, 2, 3))
    u[0, 0, 1] = -0.6 * a  # square [0, 1] halfway into square [0, 0]
    eps = hinge_strain(a, u, np.zeros_like(u))
    assert eps.shape == (1, 2 * 2 + 1 * 3)
    assert eps[0, :2] == pytest.approx([-0.6, 0.6])  # the hinges left and right of it
    assert eps[0, 5] == pytest.approx(math.hypot(0.6, 1.0) - 1)  # the vertical one above
    assert eps[0, [2, 3, 4, 6]] == pytest.approx(0.0)  # the others


@pytest.mark.parametrize(
    ("scene", "model"),
    [("sample_6x40", "engine"), ("sample_6x40", "lattice"), ("chain_40", "chain")],
)
def test_b_a_drive_that_peaks_past_the_record_warns_once(tmp_path, capsys, scene, model):
    """The issue's 410 mm impact: t0 = 3 tau = 527 ms in a 20 ms record, so the driven column
    moves 1.27 mm. It runs (exit 0) and says so in one line with the peak time and the record's
    length (before: silent); meta["drive_reach"] records it."""
    out = tmp_path / "late.npz"
    argv = ["run", scene, "--model", model, "--set", "drive.u_max_mm=410", "--out", str(out)]
    rc, _, err = _evs(capsys, *argv, "--quiet")
    assert rc == 0
    assert err == (
        f"warning: {scene} ({model} model): the impact drive peaks at t = 527.4 ms, past the "
        "record's end at 20 ms: within the record the driven column reaches 0.31% of its "
        "largest displacement (410 mm) (meta['drive_reach'])\n"
    )
    reach = Trajectory.load(out).meta["drive_reach"]
    assert reach["peak_s"] == pytest.approx(3 * 0.410 / (2 * 1.166))
    assert reach["reached"] * 410 == pytest.approx(1.272, abs=1e-3)  # mm, the 1.27
    rc, _, err = _evs(capsys, "run", scene, "--model", model, "--out", str(out), "--quiet")
    assert rc == 0 and err == ""  # the scene's own 4.10 mm drive peaks at 5.27 ms: silent
    assert Trajectory.load(out).meta["drive_reach"]["reached"] > 0.999


def test_b_barely_started_is_half_the_largest_displacement(tmp_path):
    """ "Barely started": within the record the driven column reaches less than
    DRIVE_REACH_MIN = 50% of its largest displacement. For the impact that is exactly a peak
    (t0) past the last record; the soliton, sech and table drives are held to the same rule."""
    from evs.models.scene_drive import DRIVE_REACH_MIN, drive_reach

    assert DRIVE_REACH_MIN == 0.5
    t0 = 3 * 4.10 / (2 * 1166.0)  # s, the sample's impact
    before = drive_reach(load_scene("sample_6x40", {"run.duration_ms": 5.0}))  # last record 5 ms
    after = drive_reach(load_scene("sample_6x40", {"run.duration_ms": 5.4}))  # 5.333 ms
    assert before.peak_s == after.peak_s == pytest.approx(t0)
    assert before.record_s < before.peak_s < after.record_s
    assert before.barely_started and not after.barely_started
    assert before.reached == pytest.approx((1 + math.tanh((5.0 - t0 * 1e3) / (t0 * 1e3 / 3))) / 2)
    soliton = load_scene("soliton_chain")
    full = drive_reach(soliton)
    assert full.kind == "soliton" and full.record_s > full.peak_s and not full.barely_started
    short = drive_reach(load_scene("soliton_chain", {"run.duration_ms": 15.0}))
    assert short.peak_s == full.peak_s > short.record_s and short.barely_started
    assert short.u_max_m == full.u_max_m and 0 < short.reached < 0.5
    sech = {
        "lattice": {"rows": 2, "columns": 5},
        "physics": {"lateral": "chain", "dofs": ["x", "rz"]},
        "drive": {"kind": "sech", "B": 20.0, "T_peak": 400.0},
        "run": {"duration_ms": 5.0},
    }
    late = drive_reach(Scene.from_dict(sech, name="sech"))
    assert late.barely_started and late.peak_s > late.record_s
    sech["drive"]["T_peak"] = 40.0
    assert not drive_reach(Scene.from_dict(sech, name="sech")).barely_started
    t = np.linspace(0.0, 40e-3, 41)
    np.savetxt(tmp_path / "u1.csv", np.c_[t, 1e-3 * (t / t[-1]) ** 2], delimiter=",")
    table = {"drive": {"kind": "table", "file": "u1.csv"}, "run": {"duration_ms": 20.0}}
    raw = {**sech, **table}
    src = str(tmp_path / "t.toml")
    r = drive_reach(Scene.from_dict(raw, name="table", source=src))
    assert r.peak_s == pytest.approx(40e-3) and r.reached == pytest.approx(0.25, rel=1e-3)
    assert r.barely_started
    assert drive_reach(Scene.from_dict({**sech, "drive": {"kind": "none"}}, name="n")) is None


# ---- C. divergence at a stable timestep ------------------------------------------------------
def test_c_divergence_at_the_auto_timestep_names_the_drive_not_the_timestep(tmp_path, capsys):
    """A drive of 1 m at 1000 m/s diverges at the auto timestep: the message gives the time,
    the state against the contact limit, and blames the drive, not the timestep."""
    out = tmp_path / "diverged.npz"
    over = ["--set", "drive.u_max_mm=1000", "--set", "drive.v_max_mm_s=1e6"]
    rc, _, err = _evs(capsys, "run", "sample_6x40", *over, "--out", str(out), "--quiet")
    line = _one_error_line(err, "run")
    assert rc == 1
    assert "simulation diverged at t = 1 ms (kinetic energy " in line
    assert "with timestep 8.333e-05 s (auto; the RK4 stability limit is 0.000216 s)" in line
    assert "not the timestep: by then theta = " in line
    assert f"past the contact limit {CONTACT:.3g} rad (squares would touch)" in line
    assert line.endswith(
        "the drive (impact: u_max_mm = 1000, v_max_mm_s = 1000000.0, t0_ms = 'auto') is too "
        "strong for a model without contact"
    )
    assert "use e.g." not in line and "dt = None" not in line
    assert not out.exists()


@pytest.mark.parametrize(
    ("argv", "limit", "suggested"),
    [  # the two: theta = 252 rad and 1.4e4 rad, exit 0, before
        (["--timestep", "3.3333333333333335e-4"], "0.000216", "8.333333333333333e-05 s (T_rec/4)"),
        (["--timestep", "4.1666666666666665e-05", "--set", "physics.k_s_over_k=100"],
         "2.171e-05", "1.075268817204301e-05 s (T_rec/31)"),
    ],
)  # fmt: skip
def test_c_lattice_rk4_above_the_stability_limit_is_refused(
    tmp_path, capsys, no_build, argv, limit, suggested
):
    """The compiled lattice RK4 refuses a timestep above its own limit (k_s included) as the
    engine does: exit 2, naming the limit and a timestep that divides the record period."""
    out = tmp_path / "unstable.npz"
    lattice = ["--model", "lattice", "--method", "RK4"]
    rc, _, err = _evs(capsys, "run", "sample_6x40", *lattice, *argv, "--out", str(out))
    line = _one_error_line(err, "run")
    assert rc == 2
    assert f"is above the RK4 stability limit {limit} s (2.83/omega_max" in line
    assert line.endswith(f"allowed timestep <= {limit} s, e.g. {suggested}")
    assert not out.exists()
    again = ["--timestep", suggested.split()[0], *argv[2:], "--set", "run.duration_ms=2"]
    rc, _, _ = _evs(capsys, "run", "sample_6x40", *lattice, *again, "--out", str(out), "--quiet")
    assert rc == 0 and out.exists()


def test_c_lattice_rk4_divergence_at_a_stable_timestep_names_the_drive(tmp_path, capsys):
    """The lattice RK4 at T_rec/8 (stable) with the drive of test_c above: it stops as the
    engine does (it ran to the end before, exit 0), and blames the drive, not the timestep."""
    out = tmp_path / "diverged.npz"
    over = ["--set", "drive.u_max_mm=1000", "--set", "drive.v_max_mm_s=1e6"]
    lattice = ["--model", "lattice", "--method", "RK4", "--timestep", repr(1 / 3000 / 8)]
    rc, _, err = _evs(capsys, "run", "sample_6x40", *lattice, *over, "--out", str(out))
    line = _one_error_line(err, "run")
    assert rc == 1
    assert "with timestep 4.167e-05 s (given; the RK4 stability limit is 0.000216 s)" in line
    assert "not the timestep: by then theta = " in line and "is too strong for a model" in line
    assert not out.exists()


@pytest.mark.parametrize("model", [{}, {"model": "lattice", "method": "RK4"}])
def test_c_a_run_past_contact_above_the_limit_names_the_timestep(capsys, model):
    """With the check off, at 1.05 x the limit (a record every step), the issue's absurd drive
    passes the contact limit in 3 ms without diverging: the warning names the timestep as the
    cause (before: "the model has no contact")."""
    base = load_scene(
        "sample_6x40", {"run.duration_ms": 3.0, "drive.u_max_mm": 50, "drive.v_max_mm_s": 1e5}
    )
    limit = Engine.load(base).stable_timestep()
    dt = 1.05 * limit
    scene = base.with_overrides({"run.record_rate_hz": 1 / dt})
    capsys.readouterr()
    traj = runs.simulate(scene, timestep=dt, check_timestep=False, **model)
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("warning: sample_6x40 (")
    assert f"; the timestep {dt:.4g} s is above the RK4 stability limit {limit:.4g} s: " in err
    assert "no contact" not in err
    assert traj.meta["limits"]["exceeded"] == ["contact", "strain"]


# ---- D. record times -------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("argv", "what"),
    [
        (["--timestep", "1.1e-4"], "timestep"),
        (["--set", "run.timestep=1.1e-4"], "run.timestep"),
        (["--model", "lattice", "--method", "RK4", "--timestep", "1.1e-4"], "timestep"),
    ],
)
def test_d_a_timestep_off_the_record_grid_is_refused(tmp_path, capsys, no_build, argv, what):
    out = tmp_path / "off.npz"
    rc, _, err = _evs(capsys, "run", "sample_6x40", *argv, "--out", str(out))
    line = _one_error_line(err, "run")
    assert rc == 2
    assert line.endswith(
        f"{what} = 0.00011 s does not divide the record period T_rec = 0.000333333 s (3000 Hz), "
        "so the records would be off the record grid: allowed T_rec/n, e.g. "
        "0.0001111111111111111 s (T_rec/3) or 8.333333333333333e-05 s (T_rec/4)"
    )
    assert not out.exists()


@pytest.mark.parametrize(
    "model", [[], ["--model", "lattice", "--method", "RK4"]], ids=["engine", "lattice"]
)
def test_d_the_suggested_timestep_typed_back_is_accepted(tmp_path, capsys, model):
    """The refusal's suggestions are printed in full precision: typed back as printed, each
    runs, on the record grid (before: it suggested 8.333e-05, and refused it again)."""
    out = tmp_path / "back.npz"
    short = ["--set", "run.duration_ms=2", "--quiet"]
    rc, _, err = _evs(
        capsys, "run", "sample_6x40", *model, *short, "--timestep", "8.333e-05", "--out", str(out)
    )
    assert rc == 2 and "8.333e-05 s does not divide" in err and not out.exists()
    suggested = re.findall(r"e\.g\. (\S+) s \(T_rec/(\d+)\) or (\S+) s \(T_rec/(\d+)\)", err)
    assert len(suggested) == 1, err
    for text, n in (suggested[0][:2], suggested[0][2:]):
        rc, _, err = _evs(
            capsys, "run", "sample_6x40", *model, *short, "--timestep", text, "--out", str(out)
        )
        assert rc == 0, err
        meta = Trajectory.load(out).meta
        assert meta["timestep"] == 1 / 3000 / int(n)  # exactly T_rec/n


@pytest.mark.parametrize(
    "settings", [{}, {"model": "lattice", "method": "RK4"}], ids=["engine", "lattice"]
)
def test_d_a_timestep_within_1e9_of_a_divisor_is_snapped_and_meta_says_so(settings):
    """T_rec/4 off by 3e-10 relative (inside DIVIDES_RTOL): run as exactly T_rec/4, and meta
    keeps the number given (before: the engine ran the number given, and meta said nothing)."""
    scene = load_scene("sample_6x40", {"run.duration_ms": 2.0})
    given = 1 / 3000 / 4 * (1 + 3e-10)
    traj = runs.simulate(scene, timestep=given, **settings)
    assert traj.meta["timestep"] == 1 / 3000 / 4 and traj.meta["timestep_given"] == given
    assert traj.meta["steps"] == 6 * 4
    np.testing.assert_allclose(traj.t, scene.run.record_times(), rtol=0, atol=1e-15)
    with pytest.raises(ValueError, match=r"does not divide"):  # 2e-9 off: refused
        runs.simulate(scene, timestep=1 / 3000 / 4 * (1 + 2e-9), **settings)


@pytest.mark.parametrize(
    "argv",
    [
        ["--timestep", "T_rec/8"],
        ["--timestep", "T_rec / 8"],
        ["--set", "run.timestep=T_rec/8"],
        ["--model", "lattice", "--method", "RK4", "--timestep", "T_rec/8"],
    ],
)
def test_d_a_timestep_as_a_fraction_of_the_record_period(tmp_path, capsys, argv):
    """``T_rec/8`` is the record period over 8, exactly, for the engine, the scene's
    run.timestep and the lattice's RK4 (before: argparse refused it, not a float)."""
    out = tmp_path / "frac.npz"
    rc, _, err = _evs(
        capsys,
        "run",
        "sample_6x40",
        "--set",
        "run.duration_ms=2",
        *argv,
        "--out",
        str(out),
        "--quiet",
    )
    assert rc == 0, err
    meta = Trajectory.load(out).meta
    assert meta["timestep"] == 1 / 3000 / 8 and meta["steps"] == 6 * 8
    if "--timestep" in argv:
        assert meta["timestep_given"] == "T_rec/8" == meta["settings"]["timestep"]


@pytest.mark.parametrize("text", ["T_rec/0", "T_rec/2.5", "T/8", "abc", "0", "-1e-4", "nan"])
def test_d_a_timestep_that_is_none_of_the_forms_is_refused(tmp_path, capsys, text):
    out = tmp_path / "bad.npz"
    capsys.readouterr()
    with pytest.raises(SystemExit) as exc:  # argparse's errors exit through SystemExit
        cli.main(["run", "sample_6x40", f"--timestep={text}", "--out", str(out)])
    err = capsys.readouterr().err
    assert exc.value.code == 2 and not out.exists()
    assert err == (
        f"evs: error: argument --timestep: {text!r} is not a timestep: allowed seconds > 0 "
        "(a number), 'auto' or 'T_rec/N' (N a whole number >= 1)\n"
    )


def test_d_timestep_types_in_the_api():
    """§5: ``timestep="1e-4"`` is a type error (before: "out of range"), and ``"auto"``, the
    scene's own documented value, is accepted (before: "out of range"): it overrides a scene
    whose run.timestep is a number with the engine's auto timestep."""
    for call in (
        lambda: Settings(timestep="1e-4"),
        lambda: engine.simulate(load_scene("sample_6x40"), timestep="1e-4"),
        lambda: runs.simulate(load_scene("sample_6x40"), timestep=[1e-4]),
    ):
        with pytest.raises(TypeError, match=r"^timestep = .* is not a timestep: allowed seconds"):
            call()
    with pytest.raises(ValueError, match=r"^timestep = 0 s is out of range: allowed seconds"):
        Settings(timestep=0)
    fixed = load_scene("sample_6x40", {"run.duration_ms": 2.0, "run.timestep": 1 / 6000})
    auto = load_scene("sample_6x40", {"run.duration_ms": 2.0})
    want = runs.simulate(auto).meta["timestep"]
    assert want != 1 / 6000
    for traj in (
        runs.simulate(fixed, timestep="auto"),
        runs.simulate(fixed, settings=Settings(timestep="auto")),
        engine.simulate(fixed, timestep="auto"),
    ):
        assert traj.meta["timestep"] == want and traj.meta["timestep_given"] == "auto"
    assert runs.simulate(fixed).meta["timestep_given"] == 1 / 6000
    with pytest.raises(ValueError, match="timestep = 'auto' does not apply to the lattice"):
        Settings(model="lattice", method="RK4", timestep="auto")


def test_d_a_dividing_timestep_records_on_the_grid():
    """period/3 divides: the engine's records are the scene's record times, the last at the
    duration; a timestep above the period has period/1 as its only neighbour."""
    scene = load_scene("sample_6x40", {"run.duration_ms": 2.0})
    traj = runs.simulate(scene, timestep=1 / 3000 / 3)
    np.testing.assert_allclose(traj.t, scene.run.record_times(), rtol=0, atol=1e-15)
    assert traj.t[-1] <= scene.run.duration * (1 + 1e-12)
    with pytest.raises(ValueError, match=r"e\.g\. 0\.0003333333333333333 s \(T_rec/1\)$"):
        record_substeps(1e-3, 1 / 3000)


# ---- E. options that do nothing ----------------------------------------------------------------
@pytest.mark.parametrize("model", ["engine", "lattice"])
def test_e_variant_with_a_model_that_has_none(tmp_path, capsys, model):
    out = tmp_path / "v.npz"
    argv = ["run", "sample_6x40", "--model", model, "--variant", "printed", "--out", str(out)]
    rc, _, err = _evs(capsys, *argv)
    line = _one_error_line(err, "run")
    assert rc == 2
    assert line.endswith(
        f"variant = 'printed' does not apply to the {model} model: allowed with chain"
    )
    assert not out.exists()


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (
            ["--method", "RK4", "--timestep", "T_rec/8", "--rtol", "1e-6"],
            "rtol = 1e-06 does not apply to the lattice model's method 'RK4': allowed with "
            "method RK45, DOP853, LSODA, Radau, BDF, RK23",
        ),
        (
            ["--method", "RK4", "--timestep", "T_rec/8", "--atol", "1e-12"],
            "atol = 1e-12 does not apply to the lattice model's method 'RK4': allowed with "
            "method RK45, DOP853, LSODA, Radau, BDF, RK23",
        ),
        (
            ["--timestep", "1e-5"],
            "timestep = 1e-05 does not apply to the lattice model's method 'DOP853' (the "
            "default): allowed with method RK4",
        ),
        (
            ["--method", "RK4"],
            "the lattice model's method 'RK4' needs a timestep: allowed seconds or T_rec/N, "
            "e.g. 'T_rec/8'",
        ),
    ],
)
def test_e_an_option_that_does_not_apply_to_the_method(tmp_path, capsys, argv, message):
    """The lattice's fixed-step RK4 has no tolerances: --rtol and --atol with it are errors,
    as an option the model does not take is (before: ignored, and meta said rtol None while
    settings said 1e-06)."""
    out = tmp_path / "m.npz"
    rc, _, err = _evs(capsys, "run", "sample_6x40", "--model", "lattice", *argv, "--out", str(out))
    assert rc == 2 and _one_error_line(err, "run") == f"evs run: error: {message}"
    assert not out.exists()


def test_e_the_chain_model_on_a_scene_it_does_not_describe(tmp_path, capsys):
    out = tmp_path / "c.npz"
    rc, _, err = _evs(capsys, "run", "sample_6x40", "--model", "chain", "--out", str(out))
    line = _one_error_line(err, "run")
    assert rc == 2
    assert line.endswith(
        "scene 'sample_6x40' has lateral = 'free' with 6 rows, which the chain model does not "
        "describe: it is the laterally tied lattice, lateral = 'chain' (2 rows, a row and its "
        "mirror image, dofs x, rz; as chain_40): allowed with engine, lattice"
    )
    assert not out.exists()
    chain = Settings(model="chain")
    with pytest.raises(ValueError, match="has lateral = 'mirror' with 2 rows"):
        runs.check(load_scene("quasistatic_mirror"), chain)
    with pytest.raises(ValueError, match="has right = 'fixed'; the chain model's right end"):
        runs.check(load_scene("chain_40", {"physics.right": "fixed"}), chain)
    defect = [{"row": 0, "column": 3, "mass_factor": 2.0}]
    with pytest.raises(ValueError, match="has defects"):
        runs.check(load_scene("chain_40", {"lattice.defects": defect}), chain)
    runs.check(load_scene("chain_40"), chain)  # the scene it describes
    with pytest.raises(sweep.SweepError, match="run 0: scene 'sample_6x40' has lateral = 'free'"):
        sweep.load_spec(
            {
                "base": "sample_6x40",
                "model": {"model": "chain"},
                "runs": [{"drive.u_max_mm": 3.0}],
                "metrics": ["lateral"],
            }
        )


def test_e_a_refusal_names_only_the_models_that_run_the_scene(tmp_path, capsys):
    """The chain model refuses k_s naming the lattice only: the engine refuses k_s too
    (before: "allowed with engine, lattice"); a scene no model runs says so."""
    out = tmp_path / "k.npz"
    argv = ["run", "chain_40", "--model", "chain", "--set", "physics.k_s_over_k=0.5"]
    rc, _, err = _evs(capsys, *argv, "--out", str(out))
    assert rc == 2 and _one_error_line(err, "run").endswith(
        "has physics.k_s_over_k (a transverse hinge stiffness); the chain model's (S8) vertex "
        "springs are isotropic (the lattice model on this scene is the chain with k_s): allowed "
        "with lattice"
    )
    assert not out.exists()
    for scene, model, allowed in (
        (load_scene("chain_40", {"physics.k_s_over_k": 0.5}), "engine", ": allowed with lattice"),
        (load_scene("chain_40", {"physics.contact": True}), "chain", ": allowed with engine"),
        (
            load_scene("sample_6x40", {"physics.contact": True, "physics.k_s_over_k": 0.5}),
            "lattice",
            "has contact, which the lattice model does not simulate: no other model runs it either",
        ),
    ):
        with pytest.raises(ValueError) as exc:
            runs.check(scene, Settings(model=model))
        assert str(exc.value).endswith(allowed), exc.value


@pytest.mark.skipif(GL_BACKEND is None, reason="no headless OpenGL (EGL or OSMesa)")
def test_e_movie_scene_option_with_a_scene_source(tmp_path, capsys):
    out = tmp_path / "m.mp4"
    rc, _, err = _evs(
        capsys, "movie", "sample_6x40", "--scene", "chain_40", "--out", str(out), "--quiet"
    )
    line = _one_error_line(err, "movie")
    assert rc == 2 and "--scene chain_40: applies to a trajectory .npz source only" in line
    assert not out.exists()


@pytest.mark.skipif(GL_BACKEND is None, reason="no headless OpenGL (EGL or OSMesa)")
def test_e_movie_columns_beyond_the_sample_are_refused(tmp_path, capsys, monkeypatch):
    """--columns 100 of a 40-column sample is refused, naming its size, before the simulation
    (before: silently framed as 40); the API's write_movie refuses it too."""

    def refuse(*a, **k):
        raise AssertionError("simulated before refusing")

    monkeypatch.setattr(runs, "simulate", refuse)
    out = tmp_path / "m.mp4"
    rc, _, err = _evs(capsys, "movie", "sample_6x40", "--columns", "100", "--out", str(out))
    assert rc == 2 and _one_error_line(err, "movie") == (
        "evs movie: error: columns = 100 is more than scene 'sample_6x40' has (6 x 40 squares): "
        "allowed 2 to 40"
    )
    assert not out.exists()
    from evs.analysis import movie

    scene = load_scene("chain_40")
    traj = Trajectory(
        t=np.array([0.0, 1e-3]),
        u=np.zeros((2, 2, 40)),
        v=np.zeros((2, 2, 40)),
        theta=np.zeros((2, 2, 40)),
    )
    with pytest.raises(ValueError, match=r"columns = 41 is more than scene 'chain_40' has"):
        movie.write_movie(traj, scene, out, movie.MovieSettings(columns=41))
    assert not out.exists()


@pytest.mark.skipif(GL_BACKEND is None, reason="no headless OpenGL (EGL or OSMesa)")
def test_e_movie_scene_option_takes_a_shipped_scene_name(tmp_path, capsys):
    """`evs movie TRAJ.npz --scene chain_40`: a shipped scene's name, as every verb takes
    (before: "chain_40: no such scene file")."""
    traj_path = tmp_path / "c.npz"
    runs.simulate(load_scene("chain_40"), model="chain").save(traj_path)
    out = tmp_path / "m.gif"
    fast = ["--speed", "0.02", "--fps", "10", "--width", "160", "--quiet"]  # a few small frames
    rc, _, err = _evs(
        capsys, "movie", str(traj_path), "--scene", "chain_40", *fast, "--out", str(out)
    )
    assert rc == 0, err
    assert out.stat().st_size > 0
    rc, _, err = _evs(
        capsys,
        "movie",
        str(traj_path),
        "--scene",
        "sample_6x40",
        *fast,
        "--out",
        str(tmp_path / "n.gif"),
    )
    assert rc == 2 and "trajectory has 2 x 40 squares but scene 'sample_6x40'" in err


@pytest.mark.parametrize("axis", ["--x", "--z"])
def test_e_plot_of_a_column_that_is_not_numeric(tmp_path, capsys, axis):
    """`evs plot --z status` names the column and the numeric columns there are, exit 2
    (before: "could not convert string to float: np.str_('ok')", a traceback)."""
    results = ROOT / "benchmarks" / "results" / "sweep_impacts_lattice.csv"
    out = tmp_path / "p.png"
    xyz = {"--x": "drive.u_max_mm", "--y": "drive.v_max_mm_s", "--z": "arrival_ms_20"}
    xyz[axis] = "status"
    argv = [a for kv in xyz.items() for a in kv]
    rc, _, err = _evs(capsys, "plot", str(results), *argv, "--out", str(out))
    assert rc == 2 and _one_error_line(err, "plot") == (
        f"evs plot: error: {axis[2:]} = 'status': the column is not numeric (it holds e.g. "
        "'ok'): allowed index, drive.u_max_mm, drive.v_max_mm_s, arrival_ms_20, arrival_ms_10, "
        "lateral_max_mm, wall_s"
    )
    assert not out.exists()


# ---- F. messages -----------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("old", "new", "message"),
    [
        (
            "u_max_mm = 4.10",
            "u_max_mm = -4.1",
            "drive.u_max_mm = -4.1 is out of range: allowed > 0",
        ),
        (
            "u_max_mm = 4.10",
            "u_max_inch = 4",
            "drive.u_max_inch is not a key: did you mean u_max_mm? (u_max is written u_max_m, "
            "u_max_mm)",
        ),
        ("rows = 6", "rows = 2.5", "lattice.rows: 2.5 is not an integer"),
        ("visual = false", "visual = 1", "physics.visual: 1 is not true or false"),
        (
            "duration_ms = 20.0",
            "duration_ms = 0.1",
            "run.duration_ms = 0.1 is shorter than one record period: allowed duration_ms >= "
            "1/record_rate_hz = 0.333333 ms",
        ),
        (
            'preset = "prl2017"',
            'preset = "prl2017"\ntheta0_deg = 50',
            "lattice.theta0_deg = 50 is out of range: allowed 0 <= theta0_deg < 45",
        ),
        (
            'preset = "prl2017"',
            'preset = "prl2017"\nl_mm = 1.0',
            "lattice.l_mm = 1.0 is out of range: allowed l_mm > 3.366 (the copper insert, radius "
            "2.38 mm, must fit in the square's edge l sqrt 2)",
        ),
        (
            'preset = "prl2017"',
            'preset = "prl2017"\nm_g = -2',
            "lattice.m_g = -2 is out of range: allowed > 0",
        ),
        ('t0_ms = "auto"', "t0_ms = -1", "drive.t0_ms = -1 is out of range: allowed > 0"),
        ("[drive]", "[drvie]", "drvie is not a section: did you mean drive?"),
        (
            "duration_ms = 20.0",
            "durration_ms = 20.0",
            "run.durration_ms is not a key: did you mean duration_ms?",
        ),
        (
            "u_max_mm = 4.10",
            "u_max_mm = 4.10\namplitude_rad = 0.1",
            "drive.amplitude_rad is not a key for kind = 'impact' (it is for kind = 'soliton'): "
            "allowed kind, polarity, u_max_m, u_max_mm, v_max_m_s, v_max_mm_s, t0_s, t0_ms, "
            "rotation_rad",
        ),
    ],
)
def test_f_messages_echo_the_key_and_value_as_written(tmp_path, capsys, old, new, message):
    path = _scene_file(tmp_path, old, new)
    out = tmp_path / "f.npz"
    rc, _, err = _evs(capsys, "run", str(path), "--out", str(out))
    line = _one_error_line(err, "run")
    assert rc == 2
    assert line == f"evs run: error: {path}: {message}"
    assert "0.0041" not in line and "is not a int" not in line and "None" not in line
    assert not out.exists()


def test_f_a_missing_table_file_names_it(tmp_path):
    raw = {
        "lattice": {"rows": 2, "columns": 5},
        "drive": {"kind": "table", "file": "nope.csv"},
        "run": {"duration_ms": 1.0},
    }
    with pytest.raises(SceneError, match=r"drive\.file: 'nope\.csv' does not exist"):
        Scene.from_dict(raw, name="t")


def test_f_grammar_of_model_messages(tmp_path, capsys):
    out = tmp_path / "g.npz"
    rc, _, err = _evs(capsys, "run", "sample_6x40", "--method", "RK45", "--out", str(out))
    assert rc == 2 and _one_error_line(err, "run").endswith(
        "method 'RK45' is not an engine method: allowed RK4, Euler, implicitfast, mujoco-RK4"
    )
    with pytest.raises(ValueError, match="method 'Euler' is not a chain method"):
        Settings(model="chain", method="Euler")
    assert not out.exists()
