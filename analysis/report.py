"""``out/report.md``: the paper's values next to ours, with timings and package versions.

Everything in the report is computed when it is written; nothing is copied from a previous
run.
"""

from __future__ import annotations

import os
import shutil
import tempfile
import time
from collections.abc import Callable
from functools import partial
from pathlib import Path
from typing import Any

from evs.analysis import crosscheck, experiments, fig4, figures, lateral
from evs.analysis.compare import paper_rows, report_markdown
from evs.analysis.paper import paper_value
from evs.mjcf_gen.files import atomic_write_text, check_writable_dir
from evs.models.runs import load_scene
from evs.models.trajectory import versions

# Entries of paper_values.toml that are inputs or experimental settings, not model outputs
UNPRODUCED = {
    "parameters.theta0, l, m, J, k, k_theta, copper_radius, rows, columns": "inputs (the presets)",
    "continuum.A_contact": "a definition (pi/4 - theta0), used as the amplitude limit",
    "experiments.* but damping_effect": "experimental settings (impacts, times, camera rate)",
    "sech_input.B_values": "inputs of Fig. S7",
    "quasistatic.shear_modulus": "the FE model's material (ABAQUS); this project has no FE model",
}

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


def report_text(out_dir: Path, *, still_dir: Path | None = None, say: Say | None = None) -> str:
    """The report as Markdown; its figures and movies are written into ``out_dir``.

    ``say`` gets one line per step (value tables, cross-checks, each movie, each figure) with
    its wall time."""
    timings: dict[str, float] = {}
    start = time.perf_counter()

    def step(label: str, fn: Callable[[], Any]) -> Any:
        t = time.perf_counter()
        out = fn()
        timings[label] = time.perf_counter() - t
        if say is not None:
            total = time.perf_counter() - start
            say(f"[{len(timings)}] {label}: {timings[label]:.1f} s (total {total:.0f} s)")
        return out

    table = step(
        "paper values (continuum, chain, dispersion)", lambda: report_markdown(paper_rows())
    )
    checks = step(
        "cross-checks (engine, lattice ODE, chain, continuum, bands)",
        lambda: crosscheck.markdown(crosscheck.crosschecks(progress=None if say else False)),
    )
    movies = step(
        "movies (impact on the 6x40 sample, soliton in the chain)",
        lambda: write_movies(out_dir, still_dir=still_dir, progress=None if say else False),
    )
    figs = []
    for name in figures.FIGURES:
        if name == "e6" or name in figures.FROM_CACHE:
            continue  # e6: drawn below from the same runs as its table; FROM_CACHE: next step
        figs.extend(step(f"figure {name}", partial(figures.make, name, out_dir)))
    figs.extend(
        step(  # minutes to compute: drawn only if `evs figure NAME --out OUT` computed them
            "figures of the discrete maps, Fig. 3(b)-(d)/S5 (from the cache, if computed)",
            lambda: [p for n in figures.FROM_CACHE for p in figures.from_cache(n, out_dir)],
        )
    )
    e6 = step("figure e6 (and its table)", experiments.e6)
    damping = step("damping (4.10 mm impact, with and without)", experiments.damping_effect)
    inertia = step("E7: the geometric inertia preset", experiments.inertia_presets)
    pairings = step("which chain the paper integrated (4 pairings)", experiments.pairings)
    figs.append(figures.save(figures.plot_e6(e6), out_dir, "e6_lateral_motion"))
    lines = [
        "# Reproduction report: Deng et al., PRL 118, 204102 (2017)",
        "",
        "Generated by `evs reproduce`. ✓: within the tolerance of `paper_values.toml`; ✗: not.",
        "Column *printed* is (S8) as printed (f = 1 - K); *energy* is the energy-consistent",
        "chain (f = 1). Parameter rows compare the presets `prl2017-printed` (printed J) and",
        "`prl2017` (J from alpha = 1.70); see README, Notes on the paper.",
        "",
        "## Paper values",
        "",
        table,
        "## Cross-checks between models",
        "",
        checks,
        "## E6: lateral motion of the free 6-row sample",
        "",
        e6.markdown(),
        "## E6: what causes it (analysis/lateral.py)",
        "",
        "Row 3 (or the row named) against the chain (S8, energy), max |u - u_chain| / "
        "max |u_chain| before 10 ms; lattice ODE, RK4. Computed once by the step `figure "
        "lateral` (README, E6: what causes it, says what the numbers show).",
        "",
        lateral.study().markdown(),
        "## Damping",
        "",
        f"The paper (p. 2): damping reduces the displacement amplitude by less than "
        f"{paper_value('experiments.damping_effect').value:.0%}. With the hinge damping of "
        f"`sample_6x40_damped`, c = {damping.c:g} N m s/rad (this project's choice: the paper "
        "gives no value), the incoming pulse's maxima in row 3 drop by:",
        "",
        damping.markdown(),
        "## Which chain did the paper integrate?",
        "",
        "Each chain (S8) driven by each continuum soliton (9)-(11) at A = 0.05, fitted as in "
        "Fig. 3(a); the paper says it drove its chain with the printed soliton (README, "
        '"Which variant do the paper\'s numerics match?"):',
        "",
        experiments.pairings_markdown(pairings),
        "## E7: a physically possible inertia",
        "",
        "`prl2017`'s J (fitted to alpha = 1.70) is above m l^2/3, which no square of the "
        "sample's make can exceed; `prl2017-geometric` takes m and J from a PDMS square with a "
        "full-depth copper core (docs/physics.md, E7). What changes:",
        "",
        inertia.markdown(),
        "## Fig. 4: V^max / V_(S27)(U^max) per impact (analysis/fig4.py)",
        "",
        step(  # the figure's cached sweeps, and the 6 x 150 sample's (8 s of runs, cached)
            "Fig. 4 tables: the ratio per impact, and along a 6 x 150 sample", fig4.report_markdown
        ),
        "The 400-impact map and the 800-square chain: `python benchmarks/fig4_scale.py` "
        '(README, "Fig. 4 at scale").',
        "",
        "## Figures",
        "",
        *(f"### {p.stem}\n\n![{p.stem}]({p.name})\n" for p in figs),
        "## Paper values no model produces",
        "",
        *(f"- `{k}`: {why}" for k, why in UNPRODUCED.items()),
        "",
        "## Movies",
        "",
        *(f"- [{p.name}]({p.name}): {what}" for p, what in movies),
        "",
        "## Wall time per step",
        "",
        "| step | wall time (s) |",
        "|---|---|",
        *(f"| {k} | {v:.2f} |" for k, v in timings.items()),
        "",
        "## Package versions",
        "",
        "| package | version |",
        "|---|---|",
        *(f"| {k} | {v} |" for k, v in versions("matplotlib").items()),
        "",
    ]
    return "\n".join(lines)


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
