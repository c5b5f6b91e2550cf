"""Nothing wrong is ever shown as right: the cache, damaged files, unwritable outputs, an
interrupted main job, signals and the GL back-end. Each test asserts the message, the exit code
and that nothing partial or wrong is left behind.

Unwritable outputs are made with a read-only tmpfs mount (or, where mounting is not allowed, an
immutable directory): as root, ``chmod`` blocks nothing.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from evs.analysis import cache, cli
from evs.models.runs import load_scene
from evs.models.trajectory import Trajectory

ROOT = Path(__file__).resolve().parents[2]
EVS = [sys.executable, "-m", "evs.analysis.cli"]
# 6 ms: the sample's impact (t0 = 5.27 ms) has risen past half within the record (no warning)
SMALL = {"lattice.rows": 2, "lattice.columns": 6, "run.duration_ms": 6.0}


def _small(**over):
    return load_scene("sample_6x40", SMALL | over)


@pytest.fixture
def readonly_dir(tmp_path):
    """A directory no file can be written to, even by root."""
    d = tmp_path / "ro"
    d.mkdir()
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "ro,size=1m", "tmpfs", str(d)],
                      capture_output=True).returncode == 0:  # fmt: skip
        try:
            yield d
        finally:
            subprocess.run(["umount", str(d)], check=False)
        return
    if subprocess.run(["chattr", "+i", str(d)], capture_output=True).returncode == 0:
        try:
            yield d
        finally:
            subprocess.run(["chattr", "-i", str(d)], check=False)
        return
    pytest.skip("neither a read-only mount nor chattr +i is allowed here")


def _no_simulation(monkeypatch):
    """Any simulation from here on fails the test: outputs must be checked before."""

    def refuse(*a, **k):
        raise AssertionError("simulated before checking the output")

    from evs.models import runs

    monkeypatch.setattr(runs, "simulate", refuse)


# ---- 1. the cache --------------------------------------------------------------------------
def test_cache_refuses_a_file_copied_over_another_key(tmp_path, capsys):
    """A valid trajectory of another scene under this key is a miss: recomputed, said on
    stderr, and the file replaced by the right run."""
    a, b = _small(), _small(**{"drive.u_max_mm": 2.0})
    ta = cache.trajectory(a, directory=tmp_path)
    cache.trajectory(b, directory=tmp_path)
    path_b = next(p for p in tmp_path.glob("*.npz") if b.content_hash() in str(
        Trajectory.load(p).meta["scene"]["hash"]))  # fmt: skip
    shutil.copy(next(p for p in tmp_path.glob("*.npz") if p != path_b), path_b)
    capsys.readouterr()
    got = cache.trajectory(b, directory=tmp_path)
    err = capsys.readouterr().err
    assert f"cache: {path_b}: it holds another scene" in err and "recomputing" in err
    assert err.count("\n") == 1
    assert got.meta["scene"]["hash"] == b.content_hash()
    assert not np.allclose(got.u, ta.u)  # the 2 mm run, not the 4.1 mm one
    assert Trajectory.load(path_b).meta["scene"]["hash"] == b.content_hash()


def test_cache_refuses_other_settings_and_other_code(tmp_path, capsys, monkeypatch):
    s = _small()
    cache.trajectory(s, directory=tmp_path)
    (path,) = tmp_path.glob("*.npz")
    traj = Trajectory.load(path)
    traj.meta["settings"] = {"model": "engine", "timestep": 1e-6}
    traj.save(path)
    cache.trajectory(s, directory=tmp_path)
    assert "it holds other settings" in capsys.readouterr().err
    traj = Trajectory.load(path)
    traj.meta["cache"]["key"] = "0" * 16  # as if written by other code
    traj.save(path)
    cache.trajectory(s, directory=tmp_path)
    assert "other code or package versions" in capsys.readouterr().err
    assert Trajectory.load(path).meta["cache"]["key"] in path.name


def test_code_fingerprint_follows_the_models_sources(monkeypatch, tmp_path):
    """An edit to the engine's code changes the engine's key, not the chain's."""
    before = {m: cache.code_fingerprint(m) for m in ("engine", "chain")}
    edited = tmp_path / "engine.py"
    edited.write_text((ROOT / "models" / "engine.py").read_text() + "\n# edited\n")
    real = cache._source
    monkeypatch.setattr(
        cache, "_source", lambda mod: edited if mod == "evs.models.engine" else real(mod)
    )
    cache.code_digest.cache_clear()
    try:
        assert cache.code_fingerprint("engine") != before["engine"]
        assert cache.code_fingerprint("chain") == before["chain"]
    finally:
        cache.code_digest.cache_clear()


def test_code_fingerprint_follows_the_versions_of_the_packages_it_imports(monkeypatch):
    """Another MuJoCo changes the keys of the engine and the lattice (whose stability limit
    lives in evs.mjcf_gen.stability, which imports MuJoCo), not the chain's, which imports
    no MuJoCo; another numpy changes all three."""
    real = cache.versions()
    before = {m: cache.code_fingerprint(m) for m in ("engine", "lattice", "chain")}
    try:
        for package, changed in (("mujoco", {"engine", "lattice"}), ("numpy", set(before))):
            other = real | {package: real[package] + ".post1"}
            monkeypatch.setattr(cache, "versions", lambda other=other: other)
            cache.code_digest.cache_clear()
            after = {m: cache.code_fingerprint(m) for m in before}
            assert {m for m in before if after[m] != before[m]} == changed, package
    finally:
        cache.code_digest.cache_clear()


def test_cache_refuses_another_runs_arrays_under_the_right_meta(tmp_path, capsys):
    """The issue's forged file (fig1 drew the 3.11 mm run under the 4.10 mm title): the meta of
    this run, the arrays of another. The arrays' checksum in the meta makes it a miss: one line,
    recomputed, replaced."""
    a, b = _small(), _small(**{"drive.u_max_mm": 2.0})
    ta, tb = cache.trajectory(a, directory=tmp_path), cache.trajectory(b, directory=tmp_path)
    assert not np.allclose(ta.u, tb.u)
    path_b = next(p for p in tmp_path.glob("*.npz") if Trajectory.load(p).meta["scene"]["hash"]
                  == b.content_hash())  # fmt: skip
    path_a = next(p for p in tmp_path.glob("*.npz") if p != path_b)
    with np.load(path_b) as zb, np.load(path_a) as za:
        forged = {k: za[k] for k in za.files} | {"meta": zb["meta"]}
    np.savez(path_b, **forged)
    capsys.readouterr()
    got = cache.trajectory(b, directory=tmp_path)
    err = capsys.readouterr().err
    assert err == (
        f"cache: {path_b}: its arrays are not the ones its meta was written with (checksum "
        + err.split("(checksum ", 1)[1]
    )
    assert err.endswith("): another run's arrays, or a damaged file; recomputing\n")
    assert np.array_equal(got.u, tb.u)  # the 2 mm run, not the forged 4.1 mm arrays
    assert np.array_equal(Trajectory.load(path_b).u, tb.u)  # the file replaced


def test_cache_file_without_a_checksum_is_a_miss_and_a_user_file_a_warning(tmp_path, capsys):
    """A file written before checksums were stored: the cache cannot trust it (a miss, one
    line); a user's file (evs movie, Trajectory.load) loads with one warning line."""
    s = _small()
    traj = cache.trajectory(s, directory=tmp_path)
    (path,) = tmp_path.glob("*.npz")
    with np.load(path) as z:
        old = {k: z[k] for k in z.files}
    meta = json.loads(str(old["meta"]))
    del meta["arrays_sha256"]
    np.savez(path, **old | {"meta": np.array(json.dumps(meta))})
    capsys.readouterr()
    back = Trajectory.load(path)
    err = capsys.readouterr().err
    assert err == (
        f"warning: {path}: no arrays checksum in its meta (arrays_sha256): written before "
        "checksums were stored, so its arrays cannot be checked against its meta\n"
    )
    assert np.array_equal(back.u, traj.u) and "arrays_sha256" not in back.meta
    with pytest.raises(ValueError, match="no arrays checksum in its meta"):
        Trajectory.load(path, unverified="refuse")
    cache.trajectory(s, directory=tmp_path)
    err = capsys.readouterr().err
    assert err.startswith(f"cache: {path}: no arrays checksum") and err.count("\n") == 1
    assert err.endswith("; recomputing\n")
    capsys.readouterr()
    Trajectory.load(path)  # rewritten with its checksum: silent
    assert capsys.readouterr().err == ""


def test_cache_truncated_file_is_a_miss(tmp_path, capsys):
    s = _small()
    cache.trajectory(s, directory=tmp_path)
    (path,) = tmp_path.glob("*.npz")
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    capsys.readouterr()
    got = cache.trajectory(s, directory=tmp_path)
    err = capsys.readouterr().err
    assert err.startswith(f"cache: {path}: damaged or truncated") and err.count("\n") == 1
    assert Trajectory.load(path).t.shape == got.t.shape  # replaced by a whole file
    assert [p.name for p in tmp_path.iterdir()] == [path.name]  # no temporary left


def test_cache_goes_under_out_even_from_a_read_only_directory(tmp_path, readonly_dir,
                                                              monkeypatch):  # fmt: skip
    """``evs figure --out DIR`` keeps its cache in DIR/cache, and works from a read-only
    working directory."""
    monkeypatch.delenv("EVS_CACHE", raising=False)
    out = tmp_path / "figs"
    env = dict(os.environ)
    env.pop("EVS_CACHE", None)
    res = subprocess.run([*EVS, "figure", "fig1", "--out", str(out)], cwd=readonly_dir,
                         env=env, capture_output=True, text=True)  # fmt: skip
    assert res.returncode == 0, res.stderr
    assert (out / "fig1_impacts.png").is_file()
    assert len(list((out / "cache").glob("*.npz"))) == 2  # the two printed impacts
    assert list(readonly_dir.iterdir()) == []


# ---- 2. files ------------------------------------------------------------------------------
def _damaged(tmp_path: Path) -> dict[str, Path]:
    good = tmp_path / "good.npz"
    t = np.arange(4.0)
    z = np.zeros((4, 2, 3))
    Trajectory(t=t, u=z, v=z, theta=z, meta={"scene": {}}).save(good)
    data = good.read_bytes()
    files = {}
    files["truncated"] = tmp_path / "truncated.npz"
    files["truncated"].write_bytes(data[: len(data) // 2])
    flipped = bytearray(data)
    flipped[200] ^= 0xFF  # inside the first member's data: its CRC no longer matches
    files["bit-flipped"] = tmp_path / "flipped.npz"
    files["bit-flipped"].write_bytes(bytes(flipped))
    files["empty"] = tmp_path / "empty.npz"
    files["empty"].write_bytes(b"")
    files["text"] = tmp_path / "text.npz"
    files["text"].write_text("u, v, theta\n1, 2, 3\n")
    files["foreign arrays"] = tmp_path / "foreign.npz"
    np.savez(files["foreign arrays"], x=np.zeros(3))
    files["missing arrays"] = tmp_path / "missing.npz"
    np.savez(files["missing arrays"], meta=np.array("{}"), t=t, u=z)
    with np.load(good) as zf:  # its meta (and checksum), another run's u
        forged = {k: zf[k] for k in zf.files} | {"u": np.full_like(z, 1e-3)}
    files["other run's arrays"] = tmp_path / "forged.npz"
    np.savez(files["other run's arrays"], **forged)
    return files


MESSAGES = {
    "truncated": "damaged or truncated",
    "bit-flipped": "damaged or truncated (BadZipFile: Bad CRC-32",
    "empty": "empty file, not a trajectory",
    "text": "not a trajectory file (a trajectory is an NPZ",
    "foreign arrays": "not a trajectory file: arrays missing meta, t, u, v, theta; unexpected x",
    "missing arrays": "not a trajectory file: arrays missing v, theta",
    "other run's arrays": "its arrays are not the ones its meta was written with (checksum ",
}


@pytest.mark.parametrize("case", list(MESSAGES))
def test_damaged_trajectory_is_one_line_exit_2(case, tmp_path, capsys):
    path = _damaged(tmp_path)[case]
    with pytest.raises(ValueError, match="^" + str(path)):
        Trajectory.load(path)
    rc = cli.main(["movie", str(path), "--out", str(tmp_path / "m.gif")])
    err = capsys.readouterr().err
    assert rc == 2
    assert err == f"evs movie: error: {path}: " + err.split(f"{path}: ", 1)[1]
    assert MESSAGES[case] in err and err.count("\n") == 1 and "allow_pickle" not in err
    assert not (tmp_path / "m.gif").exists()


VERBS = {
    "run": lambda d: ["run", "sample_6x40", "--out", str(d / "t.npz")],
    "movie": lambda d: ["movie", "sample_6x40", "--out", str(d / "m.mp4")],
    "figure": lambda d: ["figure", "fig1", "--out", str(d / "figs")],
    "reproduce": lambda d: ["reproduce", "--out", str(d / "out")],
    "bench": lambda d: ["bench", "accuracy", "--results", str(d), "--out", str(d)],
    "sweep": lambda d: ["sweep", str(ROOT / "analysis/sweeps/impacts_lattice.toml"),
                        "--out", str(d / "sweep")],
}  # fmt: skip


@pytest.mark.parametrize("verb", list(VERBS))
def test_unwritable_out_is_found_before_any_simulation(verb, readonly_dir, capsys,
                                                       monkeypatch):  # fmt: skip
    _no_simulation(monkeypatch)
    rc = cli.main(VERBS[verb](readonly_dir))
    err = capsys.readouterr().err
    assert rc == 2, err
    assert err.startswith(f"evs {verb}: error: ") and err.count("\n") == 1
    assert str(readonly_dir) in err and ("not writable" in err or "cannot be created" in err)
    assert list(readonly_dir.iterdir()) == []


def test_immutable_output_file_is_refused(tmp_path, capsys, monkeypatch):
    target = tmp_path / "t.npz"
    target.write_bytes(b"old")
    if subprocess.run(["chattr", "+i", str(target)], capture_output=True).returncode:
        pytest.skip("chattr +i is not allowed here")
    try:
        _no_simulation(monkeypatch)
        rc = cli.main(["run", "sample_6x40", "--out", str(target)])
    finally:
        subprocess.run(["chattr", "-i", str(target)], check=False)
    err = capsys.readouterr().err
    assert rc == 2 and "cannot be replaced" in err and err.count("\n") == 1
    assert target.read_bytes() == b"old"


def test_reproduce_interrupted_midway_leaves_out_as_it_was(tmp_path, monkeypatch):
    """The main job builds into a hidden folder and moves everything in at the end, report.md
    last: interrupted after its movies, ``out/`` holds exactly what it held before."""
    from evs.analysis import report
    from evs.analysis.experiments import EXPERIMENTS

    out = tmp_path / "out"
    out.mkdir()
    (out / "report.md").write_text("old report\n")
    (out / "fig1_impacts.png").write_bytes(b"old figure")

    def movies(stage, *, still_dir=None, progress=None):
        (stage / "impact_4p10mm.mp4").write_bytes(b"new movie")
        return [(stage / "impact_4p10mm.mp4", "a movie")]

    monkeypatch.setattr(report, "write_movies", movies)
    # one fast experiment with a figure, drawn into the hidden folder before the movies
    monkeypatch.setattr(report, "EXPERIMENTS", {"figS8": EXPERIMENTS["figS8"]})
    lines = []

    def say(line):
        lines.append(line)
        if "movies" in line:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        report.write_report(out, say=say)
    assert len(lines) == 3  # figS8, its figure, movies
    assert sorted(p.name for p in out.iterdir()) == ["fig1_impacts.png", "report.md"]
    assert (out / "report.md").read_text() == "old report\n"
    assert (out / "fig1_impacts.png").read_bytes() == b"old figure"


# ---- 3. signals ----------------------------------------------------------------------------
def _terminate_when(proc, ready, timeout_s=120.0, signum=signal.SIGTERM):
    """Send ``signum`` once ``ready()`` is true; return (rc, stderr)."""
    t_end = time.monotonic() + timeout_s
    while not ready():
        if proc.poll() is not None or time.monotonic() > t_end:
            proc.kill()
            pytest.fail(f"never got ready; stderr: {proc.communicate()[1]}")
        time.sleep(0.05)
    proc.send_signal(signum)
    _, err = proc.communicate(timeout=60)
    return proc.returncode, err


def _hidden(d: Path) -> list[str]:
    return sorted(p.name for p in d.rglob(".*"))


def test_sigterm_during_movie_leaves_nothing(tmp_path):
    env = dict(os.environ)
    out = tmp_path / "m.mp4"
    proc = subprocess.Popen([*EVS, "movie", "sample_6x40", "--out", str(out), "--quiet"],
                            env=env, stderr=subprocess.PIPE, text=True)  # fmt: skip
    rc, err = _terminate_when(proc, lambda: bool(_hidden(tmp_path)))  # encoding has begun
    assert rc == 143
    assert err == "evs movie: interrupted by SIGTERM; no partial output left\n"
    assert list(tmp_path.iterdir()) == []


def test_sigterm_during_reproduce_leaves_nothing(tmp_path):
    env = dict(os.environ, EVS_CACHE=str(tmp_path / "cache"))
    out = tmp_path / "out"
    out.mkdir()
    (out / "report.md").write_text("old report\n")
    proc = subprocess.Popen([*EVS, "reproduce", "--out", str(out), "--quiet"],
                            env=env, stderr=subprocess.PIPE, text=True)  # fmt: skip
    rc, err = _terminate_when(proc, lambda: any(out.glob(".reproduce-*")))
    assert rc == 143
    assert err.endswith("evs reproduce: interrupted by SIGTERM; no partial output left\n")
    assert sorted(p.name for p in out.iterdir()) == ["report.md"]
    assert (out / "report.md").read_text() == "old report\n"


# `evs reproduce` with every step before Fig. 4's skipped: the step runs as in report_text
REPRODUCE_FIG4_ONLY = """
import sys
from evs.analysis import cli, report
from evs.analysis.experiments import fig4
report.report_text = lambda out_dir, *, still_dir=None, say=None: fig4.compute().section()
sys.exit(cli.main(sys.argv[1:]))
"""


@pytest.mark.parametrize("signum", [signal.SIGTERM, signal.SIGINT])
@pytest.mark.parametrize("verb", ["figure", "reproduce"])
def test_signal_during_the_fig4_sweep_of_another_verb_is_one_line(verb, signum, tmp_path):
    """The Fig. 4 sweep inside `evs figure fig4` or `evs reproduce` stopped by a signal: one
    line and exit 128 + the signal (it was a 40-line traceback of sweep.Interrupted, exit 1);
    the output folder is left as it was, the sweep's cache keeps the runs done (resumable)."""
    out = tmp_path / "out"
    out.mkdir()
    (out / "report.md").write_text("old report\n")
    if verb == "figure":
        cmd = [*EVS, "figure", "fig4", "--out", str(out)]
    else:
        cmd = [sys.executable, "-c", REPRODUCE_FIG4_ONLY, "reproduce", "--out", str(out), "--quiet"]
    proc = subprocess.Popen(cmd, stderr=subprocess.PIPE, text=True)
    started = lambda: any(out.glob("cache/sweeps/fig4-*/results.csv"))  # noqa: E731
    rc, err = _terminate_when(proc, started, signum=signum)
    (results,) = out.glob("cache/sweeps/fig4-*/results.csv")
    assert rc == 128 + signum, err
    assert err == (
        f"evs {verb}: interrupted by {signum.name}; no partial output left (a rerun resumes the "
        f"sweep kept in {results})\n"
    )
    assert sorted(p.name for p in out.iterdir()) == ["cache", "report.md"]
    assert (out / "report.md").read_text() == "old report\n"
    kept = results.read_text()
    assert kept == "" or kept.endswith("\n")  # whole rows (none yet if stopped before them)


# ---- 5. headless GL ------------------------------------------------------------------------
@pytest.mark.parametrize("value", ["glfw", "osmesa", "nonsense"])
def test_gl_backend_problems_are_one_line(value, tmp_path):
    """An explicit MUJOCO_GL that cannot render here (glfw without a display, osmesa without
    its library) or is no back-end at all: one line naming the back-ends and what each needs."""
    from evs.analysis import movie

    if value != "nonsense" and movie._probe(value) is None:
        pytest.skip(f"{value} renders on this machine")
    env = dict(os.environ, MUJOCO_GL=value)
    env.pop("DISPLAY", None)
    res = subprocess.run([*EVS, "movie", "sample_6x40", "--out", str(tmp_path / "m.gif")],
                         env=env, capture_output=True, text=True)  # fmt: skip
    assert res.stderr.count("\n") == 1, res.stderr
    assert res.stderr.startswith(f"evs movie: error: MUJOCO_GL={value}")
    if value == "nonsense":
        assert res.returncode == 2 and "allowed egl, osmesa, glfw" in res.stderr
    else:
        assert res.returncode == 1
        for backend, needs in (("egl", "libegl1"), ("osmesa", "libosmesa6")):
            assert f"{backend} (needs: apt-get install {needs}" in res.stderr
    assert list(tmp_path.iterdir()) == []
