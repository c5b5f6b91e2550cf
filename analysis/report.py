"""``out/report.md`` (``evs reproduce``) and ``evs figure``: the experiments of
:data:`~evs.analysis.experiments.EXPERIMENTS` computed, their figures drawn, and the movies.

The report has one section per experiment, in the table's order, with its figures, then the
movies, the wall time per step and the package versions. Everything in it is computed when it
is written (the slow experiments' results read from the cache, or skipped with the command that
computes them); nothing is copied from a previous run. This module names no experiment.
"""

from __future__ import annotations

import os
import shutil
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import partial
from pathlib import Path
from typing import Any

from evs.analysis import figures
from evs.analysis.experiments import EXPERIMENTS, Experiment, figure_selection
from evs.mjcf_gen.files import atomic_write_text, check_writable_dir
from evs.models.runs import load_scene
from evs.models.trajectory import versions

MOVIES = (
    # (scene, output name, still frame time in ms, columns framed, what it shows)
    (
        "sample_6x40",
        "impact_4p10mm",
        10.0,
        None,
        "the 6x40 sample under the (4.10 mm, 1166 mm/s) impact",
    ),
    (
        "soliton_chain",
        "soliton_chain",
        28.0,
        60,
        "the A = 0.05 soliton in the chain (first 60 of 160 squares)",
    ),
    (
        "collision_6x40",
        "collision_6x40",
        14.0,
        None,
        "a head-on collision in the 6x40 sample: the (4.10 mm, 1166 mm/s) impact at both ends",
    ),
)


def write_movies(
    out_dir: Path, *, still_dir: Path | None = None, progress: bool | None = None
) -> list[tuple[Path, str]]:
    """Simulate and render the main job's movies into ``out_dir`` (stills into ``still_dir``)."""
    from evs.analysis import movie
    from evs.models import runs

    done = []
    for name, out_name, still_ms, columns, what in MOVIES:
        scene = load_scene(name)
        traj = runs.simulate(scene, progress=progress)
        # start where the pulse enters (the soliton drive starts from rest, late)
        settings = movie.MovieSettings(columns=columns, start=movie.entry_time(traj))
        still = None if still_dir is None else still_dir / f"{out_name}.png"
        res = movie.write_movie(
            traj,
            scene,
            out_dir / f"{out_name}.mp4",
            settings,
            still=still,
            still_at=still_ms * 1e-3,
            progress=progress,
        )
        done.append((Path(res["out"]), what))
    return done


Say = Callable[[str], None]


@dataclass
class Steps:
    """The report's steps, each timed, and which experiments were computed, read from the
    cache or skipped (a slow one not in the cache)."""

    say: Say | None = None
    timings: dict[str, float] = field(default_factory=dict)
    ran: list[str] = field(default_factory=list)
    cached: list[str] = field(default_factory=list)
    skipped: list[Experiment] = field(default_factory=list)
    start: float = field(default_factory=time.perf_counter)

    def __call__(self, label: str, fn: Callable[[], Any]) -> Any:
        t = time.perf_counter()
        out = fn()
        self.timings[label] = time.perf_counter() - t
        if self.say is not None:
            total = time.perf_counter() - self.start
            self.say(
                f"[{len(self.timings)}] {label}: {self.timings[label]:.1f} s (total {total:.0f} s)"
            )
        return out

    def summary(self) -> list[str]:
        """One line each: ran, from the cache, skipped (with the command that computes each)."""
        lines = [f"ran: {', '.join(self.ran) or 'none'}"]
        lines.append(f"from the cache: {', '.join(self.cached) or 'none'}")
        if self.skipped:
            how = "; ".join(f"{e.name}: {e.how}" for e in self.skipped)
            lines.append(f"skipped (not in the cache): {how}")
        return lines


def experiment_section(
    experiment: Experiment, step: Steps, out_dir: Path, *, pdf: bool = False
) -> str | None:
    """One experiment's report section, its figures drawn into ``out_dir``: computed, or for a
    slow experiment read from the cache (None, and noted in ``step``, if it is not there)."""
    name = experiment.name
    if experiment.slow:
        result = step(f"{name} (from the cache)", experiment.cached)
        if result is None:
            step.skipped.append(experiment)
            return None
        step.cached.append(name)
    else:
        result = step(name, experiment.compute)
        step.ran.append(name)
    paths = []
    if result.figures:
        paths = step(f"{name}: figures", partial(figures.draw, name, result, out_dir, pdf=pdf))
    parts = [f"## {experiment.title}", "", result.section().rstrip("\n"), ""]
    parts += [f"![{p.stem}]({p.name})\n\n*{figures.caption(name, p.stem)}*\n" for p in paths]
    return "\n".join(parts)


def report_text(out_dir: Path, *, still_dir: Path | None = None, say: Say | None = None) -> str:
    """The report as Markdown; its figures and movies are written into ``out_dir``.

    One section per experiment of :data:`EXPERIMENTS`, in its order. ``say`` gets one line per
    step (each experiment, its figures, each movie) with its wall time, and at the end which
    experiments ran, which came from the cache and which were skipped."""
    step = Steps(say)
    sections = [experiment_section(e, step, out_dir) for e in EXPERIMENTS.values()]
    movies = step(
        "movies (impact on the 6x40 sample, soliton in the chain, a head-on collision)",
        lambda: write_movies(out_dir, still_dir=still_dir, progress=None if say else False),
    )
    if say is not None:
        for line in step.summary():
            say(line)
    lines = [
        "# Reproduction report: Deng et al., PRL 118, 204102 (2017)",
        "",
        "Generated by `evs reproduce`. In the tables ✓ (and *pass?* yes): within the tolerance",
        "of `paper_values.toml`, which are the project's tolerances, not the paper's; ✗ (no): not.",
        "Column *printed* is (S8) as printed (f = 1 - K); *energy* is the energy-consistent",
        "chain (f = 1). Parameter rows compare the presets `prl2017-printed` (printed J) and",
        "`prl2017` (J from alpha = 1.70); see docs/results.md, Notes on the paper.",
        "",
        *(f"- {line}" for line in step.summary()),
        "",
        *(s for s in sections if s is not None),
        "## Movies",
        "",
        *(f"- [{p.name}]({p.name}): {what}" for p, what in movies),
        "",
        "## Wall time per step",
        "",
        "| step | wall time (s) |",
        "|---|---|",
        *(f"| {k} | {v:.2f} |" for k, v in step.timings.items()),
        "",
        "## Package versions",
        "",
        "| package | version |",
        "|---|---|",
        *(f"| {k} | {v} |" for k, v in versions("matplotlib").items()),
        "",
    ]
    return "\n".join(lines)


def draw_figures(name: str, out_dir: Path, *, pdf: bool = False) -> list[Path]:
    """``evs figure NAME``: compute the experiments behind figure ``name`` (``all``, an
    experiment's name or one figure's, :func:`~evs.analysis.experiments.figure_selection`; a
    slow experiment is computed into the cache too) and draw them into ``out_dir``.

    Raises:
        ValueError: ``name`` names no figure (the message lists them).
    """
    paths = []
    for experiment, names in figure_selection(name):
        result = experiment.compute()
        paths += figures.draw(experiment.name, result, out_dir, only=names, pdf=pdf)
    return paths


def write_report(out_dir: Path, *, still_dir: Path | None = None, say: Say | None = None) -> Path:
    """Write ``out_dir/report.md`` with its figures and movies, and return its path.

    Everything is built in a hidden folder inside ``out_dir`` first and moved into place only
    when all of it is done, ``report.md`` last: an interrupted or failed run leaves ``out_dir``
    as it was (the folder is removed), never some figures new and the report old."""
    out = check_writable_dir(out_dir)
    if still_dir is not None:
        check_writable_dir(still_dir)
    stage = Path(tempfile.mkdtemp(dir=out, prefix=".reproduce-"))
    try:
        stills = None if still_dir is None else stage / "stills"
        if stills is not None:
            stills.mkdir()
        text = report_text(stage, still_dir=stills, say=say)
        atomic_write_text(stage / "report.md", text)
        for f in sorted(stage.iterdir(), key=lambda f: f.name == "report.md"):
            if f.is_file():
                os.replace(f, out / f.name)
        if stills is not None:
            for f in stills.iterdir():
                shutil.move(f, still_dir / f.name)  # may be another file system
    finally:
        shutil.rmtree(stage, ignore_errors=True)
    return out / "report.md"
