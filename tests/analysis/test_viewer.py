"""`evs view`: the live viewer under a virtual X display (Xvfb), and its refusal without one.

The viewer test starts Xvfb, runs `evs view` with `--steps N --save-state F.npz` (it plays N
engine steps, pauses and writes its state), takes a screenshot of the screen with `xwd`, and
checks that the image shows the coloured lattice and that the state is that of a headless
`evs.models.engine.simulate` of the same steps. `make test` installs Xvfb and xwd (the
Makefile's `xvfb` target); elsewhere the test is skipped with the reason.
"""

from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from evs.analysis import viewer
from evs.models import runs
from evs.models.engine import simulate

EVS = [sys.executable, "-m", "evs.analysis.cli"]
HAVE_X = shutil.which("Xvfb") is not None and shutil.which("xwd") is not None
NO_X = "no Xvfb or xwd on PATH (`make test` installs them: the Makefile's xvfb target)"
SCREEN = (1280, 800)
# the 6x40 sample at T_rec/2 (the scene's "auto"), 20 ms: 120 steps a loop. The override makes
# it 10 ms on T_rec/8: 240 steps, a few hundred steps in the engine, stopped at a record time
SETTINGS = ["run.timestep=T_rec/8", "run.duration_ms=10"]
STEPS = 200  # 200 dt = 25 records of T_rec (1/3000 s): t = 8.333 ms, the pulse well inside


def read_xwd(data: bytes) -> np.ndarray:
    """An xwd dump (ZPixmap, 24 or 32 bits per pixel, TrueColor) as (height, width, 3) uint8."""
    header = np.frombuffer(data[:100], dtype=">u4")
    header_size, version, fmt, _depth, width, height = header[:6]
    byte_order, bpp, bytes_per_line = header[7], header[11], header[12]
    ncolors = header[19]
    if version != 7 or fmt != 2 or bpp not in (24, 32):
        raise ValueError(f"xwd dump of format {fmt}, {bpp} bpp: allowed ZPixmap 24/32 bpp")
    start = int(header_size) + 12 * int(ncolors)
    px = np.frombuffer(data[start : start + int(height) * int(bytes_per_line)], dtype=np.uint8)
    px = px.reshape(int(height), int(bytes_per_line))[:, : int(width) * (int(bpp) // 8)]
    px = px.reshape(int(height), int(width), int(bpp) // 8)
    # LSBFirst (0): bytes B, G, R(, pad); MSBFirst (1): (pad,) R, G, B
    rgb = px[..., 2::-1] if byte_order == 0 else px[..., -3:]
    return np.ascontiguousarray(rgb)


@pytest.fixture(scope="module")
def xdisplay():
    if not HAVE_X:
        pytest.skip(NO_X)
    r, w = os.pipe()
    proc = subprocess.Popen(
        ["Xvfb", "-displayfd", str(w), "-screen", "0", f"{SCREEN[0]}x{SCREEN[1]}x24"],
        pass_fds=(w,),
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    os.close(w)
    number = b""
    while not number.endswith(b"\n"):
        chunk = os.read(r, 16)
        if not chunk:
            break
        number += chunk
    os.close(r)
    if not number.strip():
        proc.kill()
        pytest.skip("Xvfb did not start")
    yield f":{number.decode().strip()}"
    proc.terminate()
    proc.wait(timeout=10)


def test_view_under_xvfb_shows_the_lattice_and_steps_as_the_engine(xdisplay, tmp_path: Path):
    state = tmp_path / "state.npz"
    env = dict(os.environ, DISPLAY=xdisplay, MUJOCO_GL="glfw")
    env.pop("PYOPENGL_PLATFORM", None)
    sets = [a for s in SETTINGS for a in ("--set", s)]
    cmd = [*EVS, "view", "sample_6x40", *sets, "--speed", "0.01", "--steps", str(STEPS)]
    proc = subprocess.Popen(
        [*cmd, "--save-state", str(state)],
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        deadline = time.monotonic() + 60
        while not state.exists() and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.1)
        assert state.exists(), f"the viewer did not pause: {proc.poll()}"
        time.sleep(1.5)  # a few frames drawn after the pause
        shot = subprocess.run(
            ["xwd", "-root", "-silent", "-display", xdisplay], capture_output=True, check=True
        ).stdout
    finally:
        proc.send_signal(signal.SIGTERM)
        out, err = proc.communicate(timeout=30)
    assert proc.returncode == 128 + signal.SIGTERM, err
    assert f"paused at step {STEPS}" in out
    assert "Traceback" not in err and "Segmentation" not in err, err

    img = read_xwd(shot).astype(float)
    assert img.shape == (SCREEN[1], SCREEN[0], 3)
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    # the rotation colours (coolwarm): a square turned by about +vmax is deep red (g < 0.35 r;
    # the copper inserts' orange has g = 0.59 r, so they are not counted), one turned the other
    # way or the bar's left end blue (b > r + 40); the backdrop white
    deep_red = np.count_nonzero((r > 120) & (g < 0.35 * r) & (b < 0.45 * r))
    blue = np.count_nonzero(b > r + 40)
    white = np.count_nonzero(img.min(axis=-1) > 235)
    total = img.shape[0] * img.shape[1]
    assert img.std() > 20, "the screenshot is blank"
    # measured (Xvfb 1280x800, the viewer's window 853x533 at the top left): deep red 433-462 px,
    # blue 806 px, backdrop 27-34% of the screen. Bounds a factor 4 to 5 below: not blank, the
    # lattice drawn on its backdrop, both ends of the rotation colours present
    assert deep_red > 100 and blue > 150, (deep_red, blue)
    assert white > 0.05 * total, white

    got = np.load(state)
    assert int(got["n"]) == STEPS
    scene = runs.load_scene("sample_6x40", SETTINGS)
    traj = simulate(scene, progress=False)
    k = int(np.argmin(np.abs(traj.t - float(got["t"]))))
    assert abs(traj.t[k] - float(got["t"])) < 1e-12
    # the same calls in the same order on the same model: equal to rounding (measured: 0)
    for f in ("u", "v", "theta"):
        ref = getattr(traj, f)[k]
        np.testing.assert_allclose(got[f], ref, rtol=0, atol=1e-12 * np.abs(ref).max())
    assert np.abs(traj.theta[k]).max() > 1e-3  # the pulse is in the sample at that time


def test_player_is_the_headless_engine_run_and_loops():
    """Without a display: the Player's state after n steps is simulate's record there, and it
    restarts from rest at the end of the duration."""
    scene = runs.load_scene(
        "sample_6x40",
        ["lattice.columns=8", "run.duration_ms=2", "run.timestep=T_rec/2"],
    )
    traj = simulate(scene, progress=False)
    p = viewer.Player(scene)
    assert p.nsteps == 12 and p.steps_per_record == 2
    for k in range(1, len(traj.t)):
        p.step_record()
        assert p.n == 2 * k
        for got, ref in zip(p.state(), (traj.u[k], traj.v[k], traj.theta[k]), strict=True):
            np.testing.assert_array_equal(got, ref)  # measured: bit for bit
    p.step()  # past the end: the loop starts again from rest
    assert p.n == 0 and p.loops == 1
    u, v, th = p.state()
    assert np.all(u[:, 1:] == 0) and np.all(v == 0) and np.all(th[:, 1:] == 0)
    assert np.all(u[:, 0] == p.drive_u()) and p.drive_u() > 0  # the drive at t = 0 (3 tau)


def test_controls_keys():
    c = viewer.Controls(0.01)
    c.key(viewer.KEY_SPACE)
    c.key(viewer.KEY_EQUAL)
    assert c.take() == (True, 0, False, 0.02)
    c.key(viewer.KEY_MINUS)
    c.key(viewer.KEY_MINUS)
    c.key(viewer.KEY_RIGHT)
    c.key(viewer.KEY_BACKSPACE)
    assert c.take() == (True, 1, True, 0.005)
    assert c.take() == (True, 0, False, 0.005)  # requests are taken once


@pytest.mark.parametrize("display", [None, ":987"])  # unset; set, with no X server there
def test_view_without_a_display_is_one_line_exit_2(display):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    if display is not None:
        env["DISPLAY"] = display
    res = subprocess.run(
        [*EVS, "view", "sample_6x40"], env=env, capture_output=True, text=True, timeout=120
    )
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and "evs movie" in lines[0] and "display" in lines[0], res.stderr


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["--speed", "0"], "--speed 0.0"),
        (["--speed", "nan"], "--speed nan"),
        (["--color", "hue"], "unknown colour field 'hue'"),
        (["--steps", "-1"], "--steps -1"),
        (["--save-state", "x.npz"], "needs --steps"),
    ],
)
def test_view_bad_input_is_one_line_exit_2(args, needle):
    res = subprocess.run(
        [*EVS, "view", "sample_6x40", *args], capture_output=True, text=True, timeout=120
    )
    assert res.returncode == 2, res.stderr
    assert needle in res.stderr and len(res.stderr.strip().splitlines()) == 1, res.stderr
