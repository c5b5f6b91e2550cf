"""Headless offscreen movies of a Trajectory, rendered by MuJoCo in the scene's own MJCF.

The scene is built with its visual geoms (PDMS squares, copper inserts), a white backdrop and
an orthographic top camera framed on the sample. Each frame sets the joints from the
trajectory (linearly interpolated in time), colours every square by the chosen field on a
diverging colormap, and adds a header (scene, time in ms), a colour bar and a mark on the
driven column. Frames are encoded with imageio (imageio-ffmpeg carries its own ffmpeg; a
``.gif`` name gives a GIF).

Rendering is headless: :func:`select_gl` picks ``MUJOCO_GL`` (egl, then osmesa) before MuJoCo
is imported. What a frame draws decides the speed on a CPU renderer: sites, tendons, shadows,
reflections, skybox and multisampling are all off.
"""

from __future__ import annotations

import math
import os
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from evs.analysis.origin import check_belongs

COLOR_FIELDS = ("rotation", "displacement", "none")
_PROBE = (
    "import mujoco; m = mujoco.MjModel.from_xml_string('<mujoco/>'); "
    "r = mujoco.Renderer(m, 8, 8); r.render()"
)
_INSTALL = {
    "egl": "apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri",
    "osmesa": "apt-get install libosmesa6",
    "glfw": "a display ($DISPLAY) and apt-get install libglfw3; headless, use egl or osmesa",
}
GL_BACKENDS = tuple(_INSTALL)  # the values MuJoCo reads from MUJOCO_GL


class RenderingUnavailable(RuntimeError):
    """No OpenGL back-end can render here (or the one MUJOCO_GL names cannot)."""


def _probe(backend: str) -> str | None:
    """Render one tiny frame with ``backend`` in a subprocess: None if it works, else the last
    line of its error."""
    env = dict(os.environ, MUJOCO_GL=backend, PYOPENGL_PLATFORM=backend)
    if backend == "glfw":
        env.pop("PYOPENGL_PLATFORM")
    res = subprocess.run(
        [sys.executable, "-c", _PROBE], env=env, capture_output=True, text=True, timeout=120
    )
    if res.returncode == 0:
        return None
    return (res.stderr.strip().splitlines() or ["failed"])[-1][:120]


def _backends_hint() -> str:
    return "; ".join(f"{b} (needs: {_INSTALL[b]})" for b in GL_BACKENDS)


_selected: str | None = None  # the back-end this process chose or checked


def select_gl() -> str:
    """Choose an OpenGL back-end for MuJoCo, once per process, and return its name.

    A ``MUJOCO_GL`` already set must be one of :data:`GL_BACKENDS` (else ValueError) and is
    probed; otherwise ``egl`` then ``osmesa`` are probed and the first that renders is set
    (with ``PYOPENGL_PLATFORM``). Each probe renders in a subprocess, so that a missing library
    is a one-line :class:`RenderingUnavailable` naming the back-ends and what each needs, not a
    traceback. It must run before ``mujoco`` is first imported, which reads the variable then.
    """
    global _selected
    chosen = os.environ.get("MUJOCO_GL", "").strip().lower()
    if chosen and chosen == _selected:
        return chosen
    if chosen:
        if chosen not in GL_BACKENDS:
            raise ValueError(
                f"MUJOCO_GL={os.environ['MUJOCO_GL']} is not a MuJoCo back-end: allowed "
                f"{', '.join(GL_BACKENDS)} (or unset it to pick a headless one)"
            )
        err = _probe(chosen)
        if err is not None:
            raise RenderingUnavailable(
                f"MUJOCO_GL={chosen} cannot render here ({err}); back-ends: {_backends_hint()}; "
                "or unset MUJOCO_GL to pick a headless one"
            )
        _selected = chosen
        return chosen
    errors = []
    for backend in ("egl", "osmesa"):
        err = _probe(backend)
        if err is None:
            os.environ["MUJOCO_GL"] = backend
            os.environ["PYOPENGL_PLATFORM"] = backend
            _selected = backend
            return backend
        errors.append(f"{backend}: {err} (install: {_INSTALL[backend]})")
    raise RenderingUnavailable("no headless OpenGL for MuJoCo: " + "; ".join(errors))


@dataclass(frozen=True)
class MovieSettings:
    """Frame size (px; ``height`` None: follow the framed sample's aspect ratio), frame rate,
    colour field, playback speed (simulated s per video s), the columns framed, and the
    simulated time of the first frame (``start``, s; :func:`entry_time` finds the pulse's)."""

    fps: float = 30.0
    width: int = 960
    height: int | None = None
    color: str = "rotation"
    speed: float = 0.01
    columns: int | None = None  # frame only the first N columns (None: all)
    start: float = 0.0

    def __post_init__(self) -> None:
        if not (np.isfinite(self.fps) and self.fps > 0):
            raise ValueError(f"fps = {self.fps!r} is out of range: allowed fps > 0")
        for name in ("width", "height"):
            v = getattr(self, name)
            if v is None and name == "height":
                continue
            if not (isinstance(v, int) and 16 <= v <= 4096 and v % 2 == 0):
                raise ValueError(f"{name} = {v!r} px is out of range: allowed even 16..4096")
        if self.color not in COLOR_FIELDS:
            raise ValueError(
                f"unknown colour field {self.color!r}: allowed {', '.join(COLOR_FIELDS)}"
            )
        if not (np.isfinite(self.speed) and self.speed > 0):
            raise ValueError(f"speed = {self.speed!r} is out of range: allowed speed > 0 (s/s)")
        if self.columns is not None and self.columns < 2:
            raise ValueError(f"columns = {self.columns!r} is out of range: allowed >= 2")
        if not (np.isfinite(self.start) and self.start >= 0):
            raise ValueError(f"start = {self.start!r} s is out of range: allowed >= 0")

    def check_scene(self, scene) -> None:
        """Raise ValueError if ``columns`` asks for more columns than ``scene`` has (a frame of
        the first N columns of a sample with fewer would be the whole sample, silently).

        Raises:
            ValueError: ``columns`` above ``scene.columns``.
        """
        if self.columns is not None and self.columns > scene.columns:
            raise ValueError(
                f"columns = {self.columns} is more than scene {scene.name!r} has ({scene.rows} x "
                f"{scene.columns} squares): allowed 2 to {scene.columns}"
            )

    def frame_height(self, scene) -> int:
        """``height``, or the height at which the framed squares fill the view as they fill
        its width: the view (:data:`FILL_X` of the width, :data:`FILL_Y` of the view's height)
        plus the colour bar, even, at least 160 px (room for the caption and the bar)."""
        if self.height is not None:
            return self.height
        span_x, span_y = framed_span(scene, self.columns)
        view = self.width * fill_x(scene, self.columns) * span_y / span_x / FILL_Y
        return int(min(4096, max(160, 2 * round((view + BAR_H) / 2))))


# the framed squares span this fraction of the frame's width, or of the view's height
FILL_X, FILL_Y = 0.96, 0.70


def fill_x(scene, columns: int | None) -> float:
    """FILL_X for the whole sample; 1 when only the first ``columns`` are framed, so that the
    frame ends at the last one's right vertex and shows no part of the next."""
    return FILL_X if columns is None or columns >= scene.columns else 1.0


BAR_H = 72  # px under the view: the colour bar, its ticks and its label


def colorbar_height(height: int) -> int:
    """The colour bar's share of a frame ``height`` px tall."""
    return min(BAR_H, height // 3)


def framed_span(scene, columns: int | None = None) -> tuple[float, float]:
    """(x, y) extent in m of what a frame shows: half a spacing a around the squares' centres
    in x (the first ``columns`` only, ending at the last one's right vertex), a in y."""
    a = scene.params.a
    shown = scene.columns if columns is None else min(columns, scene.columns)
    return (shown - 0.5) * a + a, (scene.rows + 1) * a


def entry_time(traj, fraction: float = 1e-2) -> float:
    """The first record time at which some square's |u| reaches ``fraction`` of the largest
    |u|, minus a tenth of the time to that point: where a movie of the pulse should start."""
    u = np.abs(traj.u).max(axis=(1, 2))
    k = int(np.argmax(u >= fraction * u.max())) if u.max() > 0 else 0
    return float(traj.t[0] + 0.9 * (traj.t[k] - traj.t[0]))


class DisplayModel:
    """The scene's squares with their visual geoms (PDMS squares, copper inserts) on a white
    backdrop, compiled for display only: :meth:`pose` sets its joints from (u, v, theta) and
    colours each square, so that what drew a frame never touches a simulation's state. The
    movies (:class:`Renderer`) and ``evs view`` (:mod:`evs.analysis.viewer`) both draw it."""

    def __init__(
        self,
        scene,
        *,
        offscreen: tuple[int, int] | None = None,
        columns: int | None = None,
    ):
        import mujoco

        from evs.mjcf_gen.build import GROUP_COPPER, GROUP_PDMS, build_spec, joint_addresses

        vis_scene = (
            scene.with_overrides({"physics.visual": True}) if not scene.physics.visual else scene
        )
        spec, _ = build_spec(vis_scene, timestep=1e-5)
        p = scene.params
        a = p.a
        span_x, span_y = framed_span(scene, columns)
        x0, x1 = -a, -a + span_x
        y0, y1 = -a, -a + span_y
        self.center = ((x0 + x1) / 2, (y0 + y1) / 2)
        self.span = (span_x, span_y)
        self.fill_x = fill_x(scene, columns)
        spec.worldbody.add_geom(
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[4 * (x1 - x0), 4 * (y1 - y0) + 1, 1e-4],
            pos=[(x0 + x1) / 2, (y0 + y1) / 2, -p.thickness],
            rgba=[1, 1, 1, 1],
            group=GROUP_PDMS,
            contype=0,
            conaffinity=0,
        )
        g = spec.visual.global_
        if offscreen is not None:
            g.offwidth, g.offheight = offscreen
        g.orthographic = 1
        spec.visual.quality.offsamples = 0
        spec.visual.quality.shadowsize = 0
        spec.visual.headlight.ambient = [0.55, 0.55, 0.55]
        spec.visual.headlight.diffuse = [0.5, 0.5, 0.5]
        spec.visual.headlight.specular = [0.0, 0.0, 0.0]
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        m = self.model
        self.groups = (GROUP_PDMS, GROUP_COPPER)
        self.sign = scene.lattice.sign()
        rows, cols = scene.rows, scene.columns
        self.adr = joint_addresses(m, rows, cols)
        self.pdms = np.array(
            [
                [
                    mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_GEOM, f"square_{i}_{j}_pdms")
                    for j in range(cols)
                ]
                for i in range(rows)
            ]
        )
        self._mujoco = mujoco

    def top_camera(self, width: int, height: int, camera=None):
        """An orthographic top camera (``camera``, a fresh ``MjvCamera`` if None) on the framed
        squares, and the vertical extent in m a ``width`` x ``height`` px view must show (set
        ``model.vis.global_.fovy`` to :func:`orthographic_fovy` of it) so that they span FILL_X
        of its width or FILL_Y of its height, whichever is the tighter."""
        mj = self._mujoco
        cam = mj.MjvCamera() if camera is None else camera
        span_x, span_y = self.span
        ext = max(span_y / FILL_Y, span_x / self.fill_x * height / width)
        cam.type = mj.mjtCamera.mjCAMERA_FREE
        cam.lookat[:] = [self.center[0], self.center[1], 0.0]
        cam.distance = 1.0
        cam.elevation = -90.0
        cam.azimuth = 90.0
        cam.orthographic = 1  # the vertical extent: orthographic_fovy
        return cam, ext

    def option(self, opt=None):
        """Render options (``opt``, a fresh ``MjvOption`` if None) that show the squares' PDMS
        and copper geoms only: no sites, tendons or collision boxes."""
        opt = self._mujoco.MjvOption() if opt is None else opt
        opt.sitegroup[:] = 0
        opt.tendongroup[:] = 0
        opt.geomgroup[:] = 0
        for grp in self.groups:
            opt.geomgroup[grp] = 1
        return opt

    def pose(self, u, v, theta, rgba) -> None:
        """Set the squares at (u, v, theta) ((rows, cols) m, m, rad, paper convention) with
        colours ``rgba`` ((rows, cols, 4)), and their geoms' frames (``mj_kinematics``)."""
        m, d = self.model, self.data
        for dof, val in (("x", u), ("y", v), ("rz", self.sign * theta)):
            a = self.adr[dof]
            ok = a >= 0
            d.qpos[a[ok]] = val[ok]
        self._mujoco.mj_kinematics(m, d)
        m.geom_rgba[self.pdms.ravel()] = rgba.reshape(-1, 4)


PDMS_RGBA = np.array([0.80, 0.82, 0.86, 1.0])  # a square uncoloured (--color none)
DRIVEN_RGBA = np.array([0.30, 0.30, 0.30, 1.0])  # the driven column


def square_colors(u, theta, color: str, vmax: float, *, right_driven: bool = False) -> np.ndarray:
    """Each square's colour, (rows, cols, 4): the field ``color`` names (rotation θ in rad,
    displacement u in mm: :func:`field_of`) on the diverging ``coolwarm`` map over
    [-vmax, vmax], or plain PDMS grey (``none``); the driven columns dark grey (column 0, and
    the last one with ``right_driven``).

    Args:
        u, theta: (rows, cols) m, rad.
        vmax: the field's value at either end of the map, in its unit (rad or mm), > 0.
        right_driven: the scene drives its last column too (``[drive_right]``).
    """
    import matplotlib

    if color == "none":
        rgba = np.broadcast_to(PDMS_RGBA, (*np.shape(u), 4)).copy()
    else:
        _, scale = FIELD_UNITS[color]
        field = (theta if color == "rotation" else u) * scale
        rgba = matplotlib.colormaps["coolwarm"](0.5 + 0.5 * np.clip(field / vmax, -1, 1))
    rgba[:, 0] = DRIVEN_RGBA
    if right_driven:
        rgba[:, -1] = DRIVEN_RGBA
    return rgba


# each colour field's legend label and its scale from SI (rad, m) to the legend's unit
FIELD_UNITS = {"rotation": ("rotation θ (rad)", 1.0), "displacement": ("displacement u (mm)", 1e3)}


def orthographic_fovy(extent: float, distance: float = 1.0) -> float:
    """The ``model.vis.global_.fovy`` (degrees) at which an orthographic camera at
    ``distance`` m from its look-at point shows ``extent`` m vertically. MuJoCo 4.1 sizes an
    orthographic view as a perspective one's at the look-at point, 2 distance tan(fovy / 2);
    4.0 read fovy as the extent in m itself (with 4.1 that value zoomed the movies in on one
    square, tests/analysis/test_movie.py)."""
    return math.degrees(2.0 * math.atan(extent / (2.0 * distance)))


class Renderer:
    """Renders a scene's squares at given (u, v, theta) with per-square colours."""

    def __init__(self, scene, width: int, height: int, *, columns: int | None = None):
        import mujoco

        self.display = DisplayModel(scene, offscreen=(width, height), columns=columns)
        self.model, self.data = self.display.model, self.display.data
        m = self.model
        # the framed squares span FILL_X of the frame width, or FILL_Y of the view height above
        # the colour bar, whichever is the tighter
        self.bar_h = colorbar_height(height)
        self.view_h = height - self.bar_h
        self.cam, ext = self.display.top_camera(width, self.view_h)
        m.vis.global_.fovy = orthographic_fovy(ext, self.cam.distance)
        self.px_per_m = self.view_h / ext
        self.opt = self.display.option()
        self.renderer = mujoco.Renderer(m, self.view_h, width)
        self.width = width
        self._mujoco = mujoco

    def pixel_x(self, x: float) -> float:
        """Column in the rendered view of world coordinate x (m)."""
        return self.width / 2 + (x - self.cam.lookat[0]) * self.px_per_m

    def pixel_y(self, y: float) -> float:
        """Row in the rendered view of world coordinate y (m)."""
        return self.view_h / 2 - (y - self.cam.lookat[1]) * self.px_per_m

    def render(self, u, v, theta, rgba) -> np.ndarray:
        """The view, (view_h, width, 3) uint8.

        Args:
            u, v, theta: (rows, cols) m, m, rad (paper convention).
            rgba: (rows, cols, 4) colour of each square.
        """
        mj, d = self._mujoco, self.data
        self.display.pose(u, v, theta, rgba)
        self.renderer.update_scene(d, camera=self.cam, scene_option=self.opt)
        flags = self.renderer.scene.flags
        for f in (
            mj.mjtRndFlag.mjRND_SHADOW,
            mj.mjtRndFlag.mjRND_REFLECTION,
            mj.mjtRndFlag.mjRND_SKYBOX,
        ):
            flags[f] = 0
        return self.renderer.render()

    def close(self) -> None:
        self.renderer.close()


def _field(traj, color: str) -> tuple[np.ndarray | None, str, float]:
    if color == "none":
        return None, "", 1.0
    label, scale = FIELD_UNITS[color]
    return (traj.theta if color == "rotation" else traj.u), label, scale


def _colorbar(width: int, height: int, vmax: float, label: str, cmap) -> np.ndarray:
    # drawn on its own Agg canvas, not through pyplot: the caller's backend (a notebook's
    # inline one) is left as it was
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.cm import ScalarMappable
    from matplotlib.colors import Normalize
    from matplotlib.figure import Figure

    fig = Figure(figsize=(width / 100, height / 100), dpi=100)
    canvas = FigureCanvasAgg(fig)
    ax = fig.add_axes([0.3, 0.62, 0.4, 0.16])
    cb = fig.colorbar(
        ScalarMappable(norm=Normalize(-vmax, vmax), cmap=cmap),
        cax=ax,
        orientation="horizontal",
    )
    cb.set_label(label, fontsize=9, labelpad=1)
    cb.ax.tick_params(labelsize=8)
    canvas.draw()
    return np.asarray(canvas.buffer_rgba())[..., :3].copy()


def colorbar_image(width: int, height: int, vmax: float, color: str) -> np.ndarray:
    """The colour bar of field ``color`` over [-vmax, vmax] (rad or mm) as the movies draw it:
    (height, width, 3) uint8 (``evs view`` shows it in its overlay)."""
    import matplotlib

    label = FIELD_UNITS[color][0]
    return _colorbar(width, height, vmax, label, matplotlib.colormaps["coolwarm"])


def frame_times(traj, settings: MovieSettings) -> np.ndarray:
    """Simulated time of each frame, s: every ``speed / fps`` over the trajectory."""
    t0 = float(traj.t[0]) + settings.start
    if t0 > traj.t[-1]:
        raise ValueError(
            f"start = {settings.start * 1e3:g} ms is past the record's end "
            f"({(traj.t[-1] - traj.t[0]) * 1e3:g} ms): allowed 0 to that"
        )
    duration = float(traj.t[-1]) - t0
    nframes = int(np.floor(duration / settings.speed * settings.fps + 1e-9)) + 1
    # the last frame may land an ulp past the record's end (t0 + n dt rounds up): clip it
    return np.minimum(t0 + np.arange(nframes) * settings.speed / settings.fps, traj.t[-1])


def frames(traj, scene, settings: MovieSettings):
    """Yield the movie's frames: (height, width, 3) uint8 each."""
    import matplotlib
    from PIL import Image, ImageDraw, ImageFont
    from scipy.interpolate import interp1d

    cmap = matplotlib.colormaps["coolwarm"]
    values, label, scale = _field(traj, settings.color)
    vmax = float(np.abs(values).max() * scale) if values is not None else 1.0
    vmax = vmax if vmax > 0 else 1.0
    times = frame_times(traj, settings)
    height = settings.frame_height(scene)
    interp = {
        k: interp1d(traj.t, getattr(traj, k), axis=0, assume_sorted=True)
        for k in ("u", "v", "theta")
    }
    ren = Renderer(scene, settings.width, height, columns=settings.columns)
    from matplotlib import font_manager

    font_path = font_manager.findfont("DejaVu Sans")
    font = ImageFont.truetype(font_path, max(12, min(18, height // 14)))
    bar = _colorbar(settings.width, ren.bar_h, vmax, label, cmap) if values is not None else None
    a = scene.params.a
    x_drive = ren.pixel_x(-0.6 * a)
    framed_right = settings.columns is None or settings.columns >= scene.columns
    x_right = (
        ren.pixel_x((scene.columns - 0.4) * a) if scene.right_driven and framed_right else None
    )
    y_lo, y_hi = ren.pixel_y(-0.6 * a), ren.pixel_y((scene.rows - 0.4) * a)
    try:
        for t in times:
            u, v, th = (interp[k](t) for k in ("u", "v", "theta"))
            rgba = square_colors(u, th, settings.color, vmax, right_driven=scene.right_driven)
            view = ren.render(u, v, th, rgba)
            img = Image.new("RGB", (settings.width, height), "white")
            img.paste(Image.fromarray(view), (0, 0))
            if bar is not None:
                img.paste(Image.fromarray(bar), (0, ren.view_h))
            draw = ImageDraw.Draw(img)
            draw.text((10, 8), f"{scene.name}   t = {t * 1e3:7.2f} ms", fill="black", font=font)
            draw.line([(x_drive, y_hi), (x_drive, y_lo)], fill=(200, 0, 0), width=3)
            draw.text((x_drive - 4, y_lo + 4), "driven", fill=(200, 0, 0), font=font)
            if x_right is not None:  # a [drive_right] at the last column
                draw.line([(x_right, y_hi), (x_right, y_lo)], fill=(200, 0, 0), width=3)
                w = draw.textlength("driven", font=font)
                draw.text((x_right - w + 4, y_lo + 4), "driven", fill=(200, 0, 0), font=font)
            yield np.asarray(img)
    finally:
        ren.close()


def write_movie(
    traj,
    scene,
    path: str | Path,
    settings: MovieSettings,
    *,
    still: str | Path | None = None,
    still_at: float | None = None,
    progress: bool | None = None,
) -> dict:
    """Render ``traj`` in ``scene`` to ``path`` (.mp4 or .gif) atomically.

    Args:
        still: also write one frame as PNG: the one nearest ``still_at`` (s; default the middle).
        progress: a bar over the frames (None: when stderr is a terminal).

    Returns:
        ``{"out", "frames", "fps", "width", "height", "render_s", "still"}``.

    Raises:
        ValueError: ``traj`` is not of ``scene`` (:func:`check_belongs`), ``settings`` asks
            for more columns than it has (:meth:`MovieSettings.check_scene`), or ``path`` is
            neither .mp4 nor .gif.
    """
    import time

    import imageio.v2 as imageio

    from evs.mjcf_gen.files import atomic_path
    from evs.models.progress import bar as progress_bar

    check_belongs(traj, scene)
    settings.check_scene(scene)
    path = Path(path)
    if path.suffix.lower() not in (".mp4", ".gif"):
        raise ValueError(f"--out {str(path)!r}: allowed a name ending in .mp4 or .gif")
    t0 = time.perf_counter()
    n = 0
    ft = frame_times(traj, settings)
    mid = len(ft) // 2 if still_at is None else int(np.argmin(np.abs(ft - still_at)))
    middle = None
    with atomic_path(path) as tmp:
        if path.suffix.lower() == ".gif":
            writer = imageio.get_writer(
                tmp, format="GIF", mode="I", duration=1000.0 / settings.fps, loop=0
            )
        else:
            writer = imageio.get_writer(
                tmp,
                format="FFMPEG",
                fps=settings.fps,
                codec="libx264",
                quality=7,
                macro_block_size=2,
                pixelformat="yuv420p",
            )
        bar = progress_bar(len(ft), path.name, "frame", progress, leave=False)
        with writer as w, bar:
            for f in frames(traj, scene, settings):
                bar.update()
                if n == mid:
                    middle = f
                w.append_data(f)
                n += 1
    if still is not None:
        with atomic_path(Path(still)) as tmp:
            imageio.imwrite(tmp, middle, format="PNG")
    return {
        "out": str(path),
        "frames": n,
        "fps": settings.fps,
        "width": settings.width,
        "height": settings.frame_height(scene),
        "render_s": time.perf_counter() - t0,
        "still": None if still is None else str(still),
    }
