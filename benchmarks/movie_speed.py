"""Rendering speed of headless movies: frames per second for the 6x40 sample at 640x480.

What it measures (median of 5 repeats of 60 frames each, all in one run, same machine):
- ``render``: MuJoCo's update_scene + render only, with the project's settings (no sites, no
  tendons, no shadows, reflections, skybox or multisampling);
- ``render_default``: the same view with MuJoCo's defaults (shadow map, 4x multisampling,
  tendons drawn);
- ``frame``: the whole frame pipeline of ``evs.analysis.movie.frames`` (colours, caption, colour
  bar), without encoding;
- ``movie``: frames plus H.264 encoding to a file (``write_movie``).

Run: ``.venv/bin/python benchmarks/movie_speed.py`` (about 1 minute). Writes
``benchmarks/results/movie_speed.json``.
"""

from __future__ import annotations

import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

from evs.analysis.movie import select_gl

BACKEND = select_gl()

import mujoco  # noqa: E402
import numpy as np  # noqa: E402

from evs.analysis import movie  # noqa: E402
from evs.mjcf_gen.build import compile_model  # noqa: E402
from evs.models.runs import load_scene, simulate  # noqa: E402
from evs.models.trajectory import versions  # noqa: E402

W, H, N, REPEATS = 640, 480, 60, 5


def fps(fn) -> dict:
    times = []
    for _ in range(REPEATS):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    med = statistics.median(times)
    return {"frames_per_s": N / med, "median_s": med, "repeats_s": times}


def main() -> int:
    scene = load_scene("sample_6x40")
    traj = simulate(scene)
    ren = movie.Renderer(scene, W, H)
    u, v, th = traj.u[30], traj.v[30], traj.theta[30]
    rgba = np.ones((*u.shape, 4))

    def render():
        for _ in range(N):
            ren.render(u, v, th, rgba)

    # MuJoCo's defaults on the same model and view: 4x multisampling, a 4096 shadow map,
    # tendons drawn (group 0), reflections and skybox on
    plain = compile_model(scene.with_overrides({"physics.visual": True}))
    plain.vis.global_.fovy = ren.model.vis.global_.fovy
    default = mujoco.Renderer(plain, ren.view_h, W)
    d = mujoco.MjData(plain)
    mujoco.mj_forward(plain, d)
    cam = ren.cam

    def render_default():
        for _ in range(N):
            default.update_scene(d, camera=cam)
            default.render()

    speed = (traj.t[-1] - traj.t[0]) * 30.0 / (N - 1)
    settings = movie.MovieSettings(fps=30.0, width=W, height=H, speed=speed)

    def frame():
        for _ in movie.frames(traj, scene, settings):
            pass

    tmp = Path(tempfile.mkdtemp())

    def whole():
        movie.write_movie(traj, scene, tmp / "m.mp4", settings)

    results = {
        "scene": "sample_6x40",
        "size_px": [W, H],
        "frames": N,
        "gl_backend": BACKEND,
        "render": fps(render),
        "render_default": fps(render_default),
        "frame": fps(frame),
        "movie": fps(whole),
        "versions": versions(),
    }
    out = Path(__file__).with_name("results") / "movie_speed.json"
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(results, indent=2) + "\n")
    for k in ("render", "render_default", "frame", "movie"):
        print(f"{k:15s} {results[k]['frames_per_s']:7.1f} frames/s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
