"""``evs view SCENE``: the scene's impact playing live in MuJoCo's passive viewer.

The physics is the engine's own: :class:`Player` loads the scene with
:meth:`evs.models.engine.Engine.load` and advances it with :meth:`Engine.rk4_step` (the
stage-timed RK4 with the scene's drive; ``Engine.mujoco_step`` for MuJoCo's integrators),
from the state :func:`evs.models.engine.simulate` starts from, so that after n steps it holds
what a headless run holds after n steps. What the window draws is a separate display model
(:class:`evs.analysis.movie.DisplayModel`: the squares' visual geoms on a white backdrop) posed
from the engine's state each frame and coloured as the movies colour it
(:func:`evs.analysis.movie.square_colors`), so the viewer's own keys and mouse never touch the
simulation.

Playback runs in slow motion (``speed`` simulated seconds per wall second) and in a loop: at
the end of the scene's duration it starts again from rest. Keys (those MuJoCo's ``simulate``
uses for the same things): Space pauses, → (Right) steps one record, Backspace restarts,
``-`` and ``=`` halve and double the speed. The overlay shows the time, the drive's
displacement, the speed and the colour bar.
"""

from __future__ import annotations

import os
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

# GLFW key codes (the viewer's key_callback receives them)
KEY_SPACE, KEY_RIGHT, KEY_BACKSPACE, KEY_MINUS, KEY_EQUAL = 32, 262, 259, 45, 61
KEYS = {  # key: what it does (the overlay's text; MuJoCo's font has no arrows)
    "Space": "pause / resume",
    "Right": "one record on",
    "Backspace": "restart",
    "- =": "speed / 2, x 2",
}
DEFAULT_SPEED = 0.005  # simulated s per wall s: 20 ms of the sample last 4 s
SPEED_RANGE = (1e-6, 1.0)
FRAME_S = 1 / 60  # a frame drawn every this many wall seconds
STEP_BUDGET_S = 0.5 * FRAME_S  # stepping per frame at most this long (then the picture lags)


class NoDisplay(ValueError):
    """``evs view`` was asked for where there is no display to open a window on."""


def check_display() -> None:
    """Raise :class:`NoDisplay` (one line, pointing to ``evs movie``) unless a window can open:
    ``$DISPLAY`` (or ``$WAYLAND_DISPLAY``) set and GLFW able to initialise on it."""
    hint = "evs view needs a display; without one, `evs movie SCENE --out F.mp4` renders it"
    if sys.platform != "darwin" and not (
        os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")
    ):
        raise NoDisplay(f"no display ($DISPLAY is not set): {hint}")
    import glfw

    glfw.ERROR_REPORTING = "ignore"
    if not glfw.init():
        where = os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY") or "?"
        raise NoDisplay(f"cannot open display {where!r} (GLFW failed to initialise): {hint}")


@dataclass(frozen=True)
class ViewSettings:
    """Playback speed (simulated s per wall s), colour field, and, for a scripted run, the step
    at which playback pauses (``stop_at``; None: play on)."""

    speed: float = DEFAULT_SPEED
    color: str = "rotation"
    stop_at: int | None = None

    def __post_init__(self) -> None:
        from evs.analysis.movie import COLOR_FIELDS

        lo, hi = SPEED_RANGE
        if not (np.isfinite(self.speed) and lo <= self.speed <= hi):
            raise ValueError(
                f"--speed {self.speed!r} (simulated s per wall s) is out of range: allowed "
                f"{lo:g} to {hi:g}"
            )
        if self.color not in COLOR_FIELDS:
            raise ValueError(
                f"unknown colour field {self.color!r}: allowed {', '.join(COLOR_FIELDS)}"
            )
        if self.stop_at is not None and not (isinstance(self.stop_at, int) and self.stop_at >= 0):
            raise ValueError(f"--steps {self.stop_at!r} is out of range: allowed 0 or more")


class Player:
    """The scene on the engine, stepped one timestep at a time, in a loop.

    ``n`` counts the steps since the last restart; the state after n steps is the one
    :func:`evs.models.engine.simulate` holds after n steps (the same calls in the same order:
    ``mj_resetData``, ``set_drive(0)``, then ``rk4_step(n dt, dt)``)."""

    def __init__(self, scene, *, timestep: float | str | None = None):
        from evs.models.engine import Engine

        self.scene = scene
        self.engine = Engine.load(scene, timestep=timestep)
        self.dt = self.engine.timestep
        self.nsteps = round(scene.run.duration / self.dt)
        self.steps_per_record = max(1, round(1.0 / scene.run.record_rate_hz / self.dt))
        self.loops = 0
        self.restart()

    def restart(self) -> None:
        """Back to rest at t = 0, the drive set (as ``simulate`` starts)."""
        import mujoco

        mujoco.mj_resetData(self.engine.model, self.engine.data)
        self.engine.set_drive(0.0)
        self.n = 0

    @property
    def t(self) -> float:
        return self.n * self.dt

    def step(self) -> None:
        """One timestep; at the end of the scene's duration, restart instead (the loop)."""
        if self.n >= self.nsteps:
            self.loops += 1
            self.restart()
            return
        if self.scene.run.integrator == "RK4":
            self.engine.rk4_step(self.t, self.dt)
        else:
            self.engine.mujoco_step(self.t)
        self.n += 1
        if not np.all(np.isfinite(self.engine.data.qpos)):
            raise RuntimeError(
                f"{self.scene.name}: the state is not finite at t = {self.t * 1e3:.4g} ms "
                f"(dt = {self.dt:.4g} s): the run diverged"
            )

    def step_record(self) -> None:
        """Steps up to the next record time (one record period)."""
        self.step()
        while self.n % self.steps_per_record and self.n < self.nsteps:
            self.step()

    def state(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(u, v, theta) of every square now: (rows, cols) m, m, rad (paper convention)."""
        return self.engine.record()

    def drive_u(self) -> float:
        """The driven column's displacement now, m."""
        return float(self.engine.drive.displacement(self.t)[0])


def color_scale(scene, color: str, *, timestep: float | str | None = None) -> float:
    """The colour map's end value (rad or mm): the field's largest |value| over a headless
    engine run of the scene (``simulate``), so that colours mean the same in every loop."""
    from evs.analysis.movie import FIELD_UNITS
    from evs.models.engine import simulate

    if color == "none":
        return 1.0
    traj = simulate(scene, timestep=timestep, progress=False)
    values = traj.theta if color == "rotation" else traj.u
    vmax = float(np.abs(values).max() * FIELD_UNITS[color][1])
    return vmax if vmax > 0 else 1.0


class Controls:
    """What the keys change: paused, a record to step, a restart asked for, the speed."""

    def __init__(self, speed: float):
        self.speed = speed
        self.paused = False
        self.step_records = 0
        self.restart = False
        self._lock = threading.Lock()

    def key(self, keycode: int) -> None:
        """The viewer's key callback (it runs on the viewer's thread)."""
        lo, hi = SPEED_RANGE
        with self._lock:
            if keycode == KEY_SPACE:
                self.paused = not self.paused
            elif keycode == KEY_RIGHT:
                self.paused = True
                self.step_records += 1
            elif keycode == KEY_BACKSPACE:
                self.restart = True
            elif keycode == KEY_MINUS:
                self.speed = max(lo, self.speed / 2)
            elif keycode == KEY_EQUAL:
                self.speed = min(hi, self.speed * 2)

    def take(self) -> tuple[bool, int, bool, float]:
        """(paused, records to step, restart, speed), the step and restart requests cleared."""
        with self._lock:
            out = (self.paused, self.step_records, self.restart, self.speed)
            self.step_records, self.restart = 0, False
            return out


def overlay_text(player: Player, speed: float, paused: bool) -> list[tuple[str, str]]:
    """The overlay's two boxes, each two columns (names, values): the time, the drive's
    displacement, the speed and the state (top left), and the keys (bottom left)."""
    state = "paused" if paused else f"playing (loop {player.loops + 1})"
    status = (
        "scene\ntime\ndrive u\nspeed\nstate",
        f"{player.scene.name}\n{player.t * 1e3:8.3f} ms of {player.nsteps * player.dt * 1e3:g}\n"
        f"{player.drive_u() * 1e3:8.4f} mm\n{speed:g} s/s ({speed * 1e3:g} ms per s)\n"
        f"{state}, step {player.n}",
    )
    keys = ("\n".join(KEYS), "\n".join(KEYS.values()))
    return [status, keys]


def run(
    scene,
    settings: ViewSettings,
    *,
    timestep: float | str | None = None,
    save_state: str | Path | None = None,
    say=None,
) -> dict:
    """Open the viewer on ``scene`` and play it until the window is closed.

    Args:
        settings: speed, colour field, and ``stop_at``: pause there (a scripted run).
        save_state: with ``stop_at``, write ``n, t, u, v, theta`` there (.npz) on pausing.
        say: a callable given one line when playback pauses at ``stop_at``.

    Returns:
        ``{"steps", "t", "loops"}`` when the window closed.

    Raises:
        NoDisplay: (a ValueError) no display (:func:`check_display`).
    """
    check_display()
    import mujoco
    import mujoco.viewer

    from evs.analysis import movie

    vmax = color_scale(scene, settings.color, timestep=timestep)
    player = Player(scene, timestep=timestep)
    display = movie.DisplayModel(scene)
    controls = Controls(settings.speed)
    before = set(threading.enumerate())
    handle = mujoco.viewer.launch_passive(
        display.model,
        display.data,
        key_callback=controls.key,
        show_left_ui=False,
        show_right_ui=False,
    )
    viewer_threads = [t for t in threading.enumerate() if t not in before]
    bar_size = None
    bar = None
    stopped = False
    try:
        with handle.lock():
            display.option(handle.opt)
        budget = 0.0
        last = time.perf_counter()
        while handle.is_running():
            frame_start = time.perf_counter()
            paused, records, restart, speed = controls.take()
            if restart:
                player.restart()
                budget = 0.0
            if settings.stop_at is not None and player.n >= settings.stop_at and not stopped:
                stopped = True
                controls.paused = paused = True
                u, v, th = player.state()
                if save_state is not None:
                    np.savez(save_state, n=player.n, t=player.t, u=u, v=v, theta=th)
                if say is not None:
                    say(f"paused at step {player.n} (t = {player.t * 1e3:.4f} ms)")
            for _ in range(records):
                player.step_record()
            if not paused:
                budget = min(budget + (frame_start - last) * speed, 4 * player.dt + speed * 0.1)
                while budget >= player.dt and time.perf_counter() - frame_start < STEP_BUDGET_S:
                    if settings.stop_at is not None and not stopped:
                        if player.n >= settings.stop_at:
                            break
                    player.step()
                    budget -= player.dt
            last = frame_start
            u, v, th = player.state()
            rgba = movie.square_colors(
                u, th, settings.color, vmax, right_driven=player.scene.right_driven
            )
            viewport = handle.viewport
            with handle.lock():
                display.pose(u, v, th, rgba)
                if viewport is not None and viewport.width > 0:
                    cam, ext = display.top_camera(viewport.width, viewport.height, handle.cam)
                    handle.m.vis.global_.fovy = movie.orthographic_fovy(ext, cam.distance)
            (status, keys) = overlay_text(player, speed, paused)
            font, grid = mujoco.mjtFontScale.mjFONTSCALE_150, mujoco.mjtGridPos
            handle.set_texts(
                [(font, grid.mjGRID_TOPLEFT, *status), (font, grid.mjGRID_BOTTOMLEFT, *keys)]
            )
            if settings.color != "none" and viewport is not None and viewport.width > 0:
                size = (min(480, viewport.width), min(72, viewport.height // 3))
                if size != bar_size:
                    bar = movie.colorbar_image(size[0], size[1], vmax, settings.color)
                    bar_size = size
                    rect = mujoco.MjrRect(viewport.width - size[0], 0, size[0], size[1])
                    handle.set_images((rect, bar))
            handle.sync()
            rest = FRAME_S - (time.perf_counter() - frame_start)
            if rest > 0:
                time.sleep(rest)
    finally:
        handle.close()
        for t in viewer_threads:  # let the viewer destroy its window before GLFW terminates
            t.join(timeout=10)
    return {"steps": player.n, "t": player.t, "loops": player.loops}
