"""Headless movies: frame count and size, motion of the coloured pulse, and bad input."""

from __future__ import annotations

import imageio.v2 as imageio
import numpy as np
import pytest

from evs.analysis import movie
from evs.mjcf_gen.scene import Scene
from evs.models import runs
from tests.conftest import GL_BACKEND

pytestmark = pytest.mark.skipif(GL_BACKEND is None, reason="no headless OpenGL (EGL or OSMesa)")

DURATION = 5e-3  # s
FPS = 10.0
SPEED = DURATION * FPS / 9  # 10 frames: t = 0, T/9, ..., T


@pytest.fixture(scope="module")
def small():
    raw = {
        "lattice": {"rows": 3, "columns": 16},
        "physics": {"dofs": ["x", "y", "rz"]},
        "drive": {"kind": "impact", "u_max_mm": 2.0, "v_max_mm_s": 2000.0, "t0_ms": 1.5},
        "run": {"duration_ms": DURATION * 1e3, "record_rate_hz": 5000.0},
    }
    scene = Scene.from_dict(raw, name="small")
    return scene, runs.simulate(scene)


def test_ten_frame_movie(tmp_path, small):
    scene, traj = small
    out = tmp_path / "m.mp4"
    s = movie.MovieSettings(fps=FPS, width=320, height=180, speed=SPEED)
    res = movie.write_movie(traj, scene, out, s, still=tmp_path / "still.png")
    assert res["frames"] == 10
    frames = [np.asarray(f, dtype=float) for f in imageio.get_reader(out, format="FFMPEG")]
    assert len(frames) == 10
    assert frames[0].shape == (180, 320, 3)
    diffs = [np.abs(f - frames[0]).mean() for f in frames[1:]]
    assert min(diffs[2:]) > 0.5  # the sample moves: frames differ
    # centroid (x) of what changed since the first frame, inside the view (below the caption,
    # above the colour bar): the coloured pulse moves toward +x
    top, bottom = 40, 180 - max(48, 180 // 9)
    xs = np.arange(320)
    cents = []
    for f in frames[3:]:
        w = np.abs(f - frames[0])[top:bottom].sum(axis=(0, 2))
        cents.append((w * xs).sum() / w.sum())
    assert cents[-1] > cents[0] + 20
    assert np.all(np.diff(cents) > -5)  # no backward jump beyond compression noise
    assert (tmp_path / "still.png").stat().st_size > 1000


def test_gif_output(tmp_path, small):
    scene, traj = small
    out = tmp_path / "m.gif"
    movie.write_movie(
        traj, scene, out, movie.MovieSettings(fps=FPS, width=160, height=90, speed=SPEED)
    )
    assert len(list(imageio.get_reader(out))) == 10


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        (
            {"color": "stress"},
            "unknown colour field 'stress': allowed rotation, displacement, none",
        ),
        ({"fps": 0.0}, "fps = 0.0 is out of range: allowed fps > 0"),
        ({"fps": -3.0}, "allowed fps > 0"),
        ({"width": 641}, "allowed even"),
        ({"speed": 0.0}, "speed = 0.0 is out of range"),
    ],
)
def test_bad_settings(kwargs, message):
    with pytest.raises(ValueError, match=None) as exc:
        movie.MovieSettings(**kwargs)
    assert message in str(exc.value)


def test_unwritable_path_and_foreign_trajectory(tmp_path, small):
    scene, traj = small
    s = movie.MovieSettings(fps=FPS, width=160, height=90, speed=SPEED)
    with pytest.raises(ValueError, match="does not exist"):
        movie.write_movie(traj, scene, tmp_path / "nope" / "m.mp4", s)
    other = scene.with_overrides({"lattice.columns": 17})
    with pytest.raises(ValueError, match="allowed a trajectory of this scene"):
        movie.write_movie(traj, other, tmp_path / "m.mp4", s)
    same_shape = scene.with_overrides({"drive.u_max_mm": 3.0})
    with pytest.raises(ValueError, match="recorded from scene hash"):
        movie.write_movie(traj, same_shape, tmp_path / "m.mp4", s)
    assert list(tmp_path.iterdir()) == []


def test_failure_mid_movie_leaves_no_file(tmp_path, small, monkeypatch):
    scene, traj = small
    calls = {"n": 0}
    original = movie.Renderer.render

    def flaky(self, *a):
        calls["n"] += 1
        if calls["n"] > 3:
            raise RuntimeError("renderer lost")
        return original(self, *a)

    monkeypatch.setattr(movie.Renderer, "render", flaky)
    with pytest.raises(RuntimeError, match="renderer lost"):
        movie.write_movie(
            traj,
            scene,
            tmp_path / "m.mp4",
            movie.MovieSettings(fps=FPS, width=160, height=90, speed=SPEED),
        )
    assert list(tmp_path.iterdir()) == []


def test_scene_of_trajectory_round_trip(tmp_path, small):
    scene, traj = small
    path = traj.save(tmp_path / "t.npz")
    from evs.analysis.origin import scene_of
    from evs.models.trajectory import Trajectory

    back = scene_of(Trajectory.load(path))
    assert back.content_hash() == scene.content_hash()


def _lattice_rows_px(img: np.ndarray, bar_h: int) -> tuple[int, int]:
    """First and last pixel row of the view (below the caption, above the colour bar) where a
    square is drawn: not white."""
    view = img[28 : img.shape[0] - bar_h].astype(int)
    inked = np.flatnonzero((np.abs(255 - view).sum(axis=2) > 60).sum(axis=1) > 5)
    return inked[0] + 28, inked[-1] + 28


def test_default_frame_follows_the_sample(tmp_path):
    """The 6x40 sample's squares fill most of the view's height (before: a fifth of a 960x540
    frame), because the default height follows the sample's aspect ratio."""
    scene = runs.load_scene("sample_6x40", {"run.duration_ms": 1.0})
    traj = runs.simulate(scene, progress=False)
    s = movie.MovieSettings(speed=1e-3 * 30)  # two frames
    h = s.frame_height(scene)
    assert h < 540 and h % 2 == 0
    movie.write_movie(traj, scene, tmp_path / "m.gif", s, still=tmp_path / "s.png")
    img = imageio.imread(tmp_path / "s.png")
    assert img.shape[:2] == (h, 960)
    top, bottom = _lattice_rows_px(img, movie.colorbar_height(h))
    assert (bottom - top) / (h - movie.colorbar_height(h)) > 0.55


def test_columns_frame_exactly_what_they_say():
    """``columns = 60`` of 160: square 60's centre is inside the frame, square 61's outside."""
    scene = runs.load_scene("soliton_chain")
    s = movie.MovieSettings(columns=60)
    ren = movie.Renderer(scene, s.width, s.frame_height(scene), columns=60)
    try:
        a = scene.params.a
        assert 0 < ren.pixel_x(59 * a) < s.width  # the 60th square (0-based 59)
        assert ren.pixel_x(60 * a) > s.width  # the 61st: outside
        assert ren.pixel_x(-0.5 * a) > 0  # the driven square's left vertex: inside
    finally:
        ren.close()


def test_movie_starts_where_the_pulse_enters():
    """The soliton chain's drive starts from rest, late: the first frame is at the pulse's
    entry (the first record with 1% of the largest |u|, less a tenth of that time)."""
    scene = runs.load_scene("soliton_chain")
    traj = runs.simulate(scene, progress=False)
    t_in = movie.entry_time(traj)
    u = np.abs(traj.u).max(axis=(1, 2))
    first = traj.t[np.argmax(u >= 1e-2 * u.max())]
    assert t_in == pytest.approx(0.9 * first) and t_in > 5e-3  # ms of a still chain skipped
    times = movie.frame_times(traj, movie.MovieSettings(start=t_in))
    assert times[0] == pytest.approx(t_in) and times[-1] <= traj.t[-1] + 1e-12
    with pytest.raises(ValueError, match="past the record's end"):
        movie.frame_times(traj, movie.MovieSettings(start=1.0))


def test_the_last_frame_never_passes_the_records_end():
    """t0 + n dt can round an ulp past the last record (90 / 3000 s, at 30 fps and 0.01 s/s):
    the frame times stay within the record, so interpolation never leaves its range."""
    from evs.models.trajectory import Trajectory

    t = np.arange(91) / 3000.0
    z = np.zeros((91, 1, 2))
    traj = Trajectory(t=t, u=z, v=z, theta=z)
    assert 90 * 0.01 / 30 > t[-1]  # the rounding this guards against
    times = movie.frame_times(traj, movie.MovieSettings(fps=30, speed=0.01))
    assert len(times) == 91 and times[-1] == t[-1] and (np.diff(times) > 0).all()


def test_both_driven_columns_are_marked():
    """A scene with a [drive_right] drives its last column too: the movie greys it, as it does
    column 0 (a scene without one leaves the last column in its field's colour)."""
    u = np.zeros((2, 5))
    both = movie.square_colors(u, u, "rotation", 0.1, right_driven=True)
    left = movie.square_colors(u, u, "rotation", 0.1)
    assert (both[:, 0] == movie.DRIVEN_RGBA).all() and (both[:, -1] == movie.DRIVEN_RGBA).all()
    assert (left[:, -1] != movie.DRIVEN_RGBA).any()
    assert runs.load_scene("collision_6x40").right_driven
