"""The ``evs`` command.

Every verb that makes numbers has ``--json``, which prints exactly one JSON object on stdout.
User errors (bad values, unknown names, unwritable paths) print one line on stderr and exit 2,
with no traceback.
"""

from __future__ import annotations

import argparse
import json
import math
import signal
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from evs.mjcf_gen.files import check_writable_dir, check_writable_file
from evs.mjcf_gen.params import PRESETS, normalized_preset, preset
from evs.models.chain import VARIANTS

EXIT_USER_ERROR = 2


class _Parser(argparse.ArgumentParser):
    # a text for the end of --help that needs a heavy import (the models, the figures): made
    # only when help is asked for, so that `evs movie` still picks the GL back-end first
    epilog_of: Callable[[], str] | None = None

    def error(self, message: str) -> None:  # one line, exit 2 (argparse prints usage too)
        self.exit(EXIT_USER_ERROR, f"evs: error: {message}\n")

    def format_help(self) -> str:
        if self.epilog_of is not None:
            self.epilog = self.epilog_of()
        return super().format_help()


def _models_help() -> str:
    """The models, each with its methods and options (``evs run --help``)."""
    from evs.models.runs import MODELS

    lines = ["models (--model; default engine), their methods (--method) and options:"]
    for m in MODELS.values():
        lines.append(f"  {m.name}: {m.summary}")
        default = m.default_method or "the scene's run.integrator"
        lines.append(f"    methods: {', '.join(m.methods)} (default: {default})")
        lines.append(f"    options: {', '.join(sorted(m.options))}")
    return "\n".join(lines)


def _figures_help() -> str:
    """The figure names (``evs figure --help``)."""
    from evs.analysis.experiments import EXPERIMENTS, with_figures

    lines = ["figures: all, an experiment's name (all its figures), or one figure's name:"]
    for name, figs in with_figures().items():
        slow = EXPERIMENTS[name]
        note = f" (computed into OUT/cache first: ~{slow.minutes:g} min)" if slow.slow else ""
        lines.append(f"  {name}: {', '.join(figs)}{note}")
    return "\n".join(lines)


def _experiments_help() -> str:
    """The experiments (``evs experiment --help``)."""
    from evs.analysis.experiments import EXPERIMENTS

    lines = ["experiments:"]
    for e in EXPERIMENTS.values():
        note = f" (~{e.minutes:g} min on 2 cores)" if e.slow else ""
        lines.append(f"  {e.name}: {e.title}{note}")
    return "\n".join(lines)


def _emit(obj: dict, as_json: bool) -> None:
    if as_json:
        print(json.dumps(obj, allow_nan=True))
        return
    width = max(len(k) for k in obj)
    for k, v in obj.items():
        print(f"{k:<{width}}  {v:.6g}" if isinstance(v, float) else f"{k:<{width}}  {v}")


# ---- verbs ---------------------------------------------------------------------------------
def cmd_params(args: argparse.Namespace) -> None:
    p = preset(args.preset)
    out = {
        "preset": args.preset,
        "theta0_deg": math.degrees(p.theta0),
        "l_m": p.l,
        "m_kg": p.m,
        "J_kg_m2": p.J,
        "k_N_per_m": p.k,
        "k_theta_N_m_per_rad": p.k_theta,
        "K": p.K,
        "alpha": p.alpha,
        "a_m": p.a,
        "edge_m": p.edge,
        "time_scale_s": p.time_scale,
        "velocity_scale_m_per_s": p.velocity_scale,
    }
    _emit(out, args.json)


def cmd_soliton(args: argparse.Namespace) -> None:
    from evs.models.continuum import soliton

    norm = normalized_preset(args.preset)
    sol = soliton(args.amplitude, norm, args.variant)
    out = {
        "c": sol.c,
        "W": sol.W,
        "U_max": sol.U_max,
        "V_max": sol.V_max,
        "exists": sol.exists,
        "variant": sol.variant,
        "A": sol.A,
        "preset": args.preset,
        "theta0": norm.theta0,
        "K": norm.K,
        "alpha": norm.alpha,
    }
    if args.soliton_variant is not None and not args.discrete:
        raise ValueError(f"--soliton-variant {args.soliton_variant}: only with --discrete")
    if args.discrete:
        from evs.analysis.discrete_soliton import run

        res = run(args.amplitude, norm, args.variant, soliton_variant=args.soliton_variant)
        out |= {
            "soliton_variant": res.continuum.variant,
            "c_discrete": res.c,
            "W_discrete": res.W,
            "c_discrete_U": res.c_U,
            "W_discrete_U": res.W_U,
            "A_discrete": res.amplitude,
        }
    _emit(out, args.json)


def cmd_existence(args: argparse.Namespace) -> None:
    from evs.models import continuum

    norm = normalized_preset(args.preset)
    out = {
        "theta0_max_deg": math.degrees(continuum.theta0_max(norm, args.variant)),
        "alpha_min": continuum.alpha_min(norm, args.variant),
        "K_max": continuum.K_max(norm, args.variant),
        "variant": args.variant,
        "preset": args.preset,
    }
    _emit(out, args.json)


def cmd_dispersion(args: argparse.Namespace) -> None:
    from evs.analysis.paper import k_from_s34
    from evs.models.dispersion import summary

    p = preset(args.preset)
    s = summary(normalized_preset(args.preset), p, args.variant)
    k = k_from_s34(s.cg_max, p)  # (S34) at the measured 29 m/s
    _emit(s.as_dict() | {"k_from_S34_N_per_m": k, "preset": args.preset}, args.json)


def cmd_gen(args: argparse.Namespace) -> int:
    from evs.mjcf_gen.__main__ import generate
    from evs.models.runs import MJCF_DIR, shipped_scenes

    changed = generate(shipped_scenes(), MJCF_DIR, check=args.check)
    names = [f"models/mjcf/{p.name}" for p in changed]
    if args.json:
        print(json.dumps({"check": args.check, "stale" if args.check else "written": names}))
    for name in names:
        if args.check:
            print(f"stale: {name} (run `evs gen`)", file=sys.stderr)
        elif not args.json:
            print(f"wrote {name}")
    return 1 if (args.check and changed) else 0


def _settings(args: argparse.Namespace):
    """The model settings a verb's --model/--method/... options give."""
    from evs.models.runs import Settings

    given = {
        "model": args.model,
        "method": args.method,
        "timestep": args.timestep,
        "rtol": args.rtol,
        "atol": args.atol,
        "variant": args.variant,
        "rhs": args.rhs,
    }
    return Settings(**{k: v for k, v in given.items() if v is not None}, force=args.force)


def _timestep(text: str) -> float | str:
    """``--timestep``: seconds, ``T_rec/N`` or ``auto`` (``evs.mjcf_gen.scene.parse_timestep``)."""
    from evs.mjcf_gen.scene import TIMESTEP_GRAMMAR, parse_timestep

    try:
        value: float | str = float(text)
    except ValueError:
        value = text
    try:
        return parse_timestep(value)
    except (TypeError, ValueError):
        raise argparse.ArgumentTypeError(
            f"{text!r} is not a timestep: allowed {TIMESTEP_GRAMMAR}"
        ) from None


def _add_model_options(p: argparse.ArgumentParser) -> None:
    # models.runs (and MuJoCo) is imported only when a verb runs: `evs movie` and `evs
    # reproduce` pick the GL back-end first. Settings names the allowed models.
    p.add_argument("--model", default="engine", help="engine (default), lattice or chain")
    p.add_argument("--method", help="the model's method (listed below with its default)")
    p.add_argument(
        "--timestep",
        type=_timestep,
        help="engine, or lattice with --method RK4: seconds, T_rec/N (the record period over a "
        "whole number N, e.g. T_rec/8) or auto (engine only: half its stability limit)",
    )
    p.add_argument("--rtol", type=float, help="solve_ivp rtol (lattice but RK4, chain)")
    p.add_argument("--atol", type=float, help="solve_ivp atol (lattice but RK4, chain)")
    p.add_argument("--variant", choices=list(VARIANTS), help="chain model only (default energy)")
    p.add_argument("--rhs", choices=["numba", "numpy"], help="lattice right-hand side")
    _add_force(p, "run")


def _add_force(p: argparse.ArgumentParser, what: str) -> None:
    p.add_argument(
        "--force",
        action="store_true",
        help=f"{what} a scene estimated above the time, memory or output limits "
        "(evs.mjcf_gen.cost: BUILD_LIMIT_S, MEMORY_LIMIT_FRACTION, OUTPUT_LIMIT_BYTES)",
    )


def cmd_run(args: argparse.Namespace) -> None:
    from evs.models import runs

    out = check_writable_file(args.out, (".npz",))
    settings = _settings(args)
    scene = runs.load_scene(args.scene)
    if args.set:
        scene = scene.with_overrides(args.set)
    traj = runs.simulate(scene, settings=settings, progress=None if not args.quiet else False)
    traj.save(out)
    m = traj.meta
    res = {k: m[k] for k in ("model", "method", "variant", "timestep", "rtol", "steps", "nfev")}
    res |= {"build_s": m["build_s"], "wall_s": m["wall_s"], "out": str(out)}
    if args.json:
        print(json.dumps(res))
    elif not args.quiet:
        work = (
            f"{m['steps']} steps, dt = {m['timestep']:.4g} s"
            if m["steps"]
            else (f"{m['nfev']} evaluations, rtol = {m['rtol']:g}")
        )
        print(
            f"{m['model']} ({m['method']}): {work}; build {m['build_s']:.3g} s, "
            f"stepping {m['wall_s']:.3g} s -> {out}"
        )


def cmd_crosscheck(args: argparse.Namespace) -> None:
    from evs.analysis.experiments import get

    result = get("crosscheck").compute()  # the same as `evs experiment crosscheck`
    if args.json:
        print(json.dumps(result.to_json()))
    else:
        print(result.markdown(), end="")


def cmd_figure(args: argparse.Namespace) -> None:
    from evs.analysis import cache
    from evs.analysis.report import draw_figures

    out = check_writable_dir(args.out, "--out")
    cache.use(out / "cache")
    paths = draw_figures(args.name, out, pdf=args.pdf)
    if args.json:
        print(json.dumps({"figures": [str(p) for p in paths]}))
    else:
        for p in paths:
            print(f"wrote {p}")


def cmd_experiment(args: argparse.Namespace) -> None:
    from evs.analysis import cache
    from evs.analysis.experiments import get

    experiment = get(args.name)
    out = check_writable_dir(args.out, "--out")
    cache.use(out / "cache")
    result = experiment.compute()
    if args.json:
        print(json.dumps({"experiment": args.name, "result": result.to_json()}))
    else:
        print(result.markdown() or f"{args.name}: no table (`evs figure {args.name}` draws it)")


def cmd_movie(args: argparse.Namespace) -> None:
    from evs.analysis import movie

    settings = movie.MovieSettings(
        fps=args.fps,
        width=args.width,
        height=args.height,
        color=args.color,
        speed=args.speed,
        columns=args.columns,
    )
    out = check_writable_file(args.out, (".mp4", ".gif"))
    if args.still:
        check_writable_file(args.still, (".png",), "--still")
    movie.select_gl()
    from evs.analysis.origin import scene_of
    from evs.models.trajectory import Trajectory

    if args.still_at_ms is not None and not args.still:
        raise ValueError(f"--still-at-ms {args.still_at_ms:g}: needs --still F.png")
    source = Path(args.source)
    if args.scene and source.suffix != ".npz":
        raise ValueError(
            f"--scene {args.scene}: applies to a trajectory .npz source only (the scene "
            f"{args.source!r} is the one simulated)"
        )
    from evs.models import runs

    traj = None
    if source.suffix == ".npz":
        traj = Trajectory.load(source)
        # a scene file or a shipped scene's name, as every verb takes
        scene = runs.load_scene(args.scene) if args.scene else scene_of(traj)
        end_s = float(traj.t[-1])
    else:
        scene = runs.load_scene(source)
        end_s = float(scene.run.record_times()[-1])
    settings.check_scene(scene)  # before a simulation
    still_at = None if args.still_at_ms is None else args.still_at_ms * 1e-3
    if still_at is not None and not 0.0 <= still_at <= end_s + 1e-12:
        raise ValueError(
            f"--still-at-ms {args.still_at_ms:g}: allowed 0 to {end_s * 1e3:g} ms (the record)"
        )
    from evs.mjcf_gen.cost import announce, build_cost, check_cost

    render = build_cost(
        scene.with_overrides({"physics.visual": True}), what="render model", stability=False
    )
    check_cost(render, force=args.force)  # before a simulation: refused, nothing has run
    if traj is None:
        traj = runs.simulate(
            scene,
            settings=runs.Settings(force=args.force),
            progress=None if not args.quiet else False,
        )
    announce(render)
    res = movie.write_movie(
        traj,
        scene,
        out,
        settings,
        still=args.still,
        still_at=still_at,
        progress=None if not (args.quiet or args.json) else False,
    )
    if args.json:
        print(json.dumps(res))
    elif not args.quiet:
        print(f"wrote {res['out']}: {res['frames']} frames in {res['render_s']:.2f} s")


def cmd_bench(args: argparse.Namespace) -> None:
    from evs.analysis import bench

    scenes = bench.SCENES if args.scene == "all" else (args.scene,)
    results = args.out if args.results is None else args.results
    check_writable_dir(results, "--results")
    check_writable_dir(args.out, "--out")
    out = {}
    for name in scenes:
        say = (
            None if args.json or args.quiet else (lambda m, n=name: print(f"[{n}] {m}", flush=True))
        )
        res = bench.study(name, repeats=args.repeats, progress=say)
        path, png = bench.write(res, results_dir=results, out_dir=args.out)
        out[name] = {
            "json": str(path),
            "plot": str(png),
            "order": res["order"],
            "cheapest": res["cheapest"],
        }
        if not args.json:
            print(bench.markdown(res), end="")
            print(bench.steps_markdown(res), end="")
            print(f"orders: {bench.order_markdown(res)}\nwrote {path} and {png}")
    if args.json:
        print(json.dumps(out))


def cmd_sweep(args: argparse.Namespace) -> int:
    from evs.analysis import backends, sweep

    backends.check_workers(args.workers, "--workers")
    if args.scheduler is not None and args.workers is not None:
        raise ValueError(
            f"--workers {args.workers} does not apply with --scheduler: the scheduler's workers "
            "run the sweep; allowed one of them"
        )
    spec = sweep.load_spec(args.spec, force=args.force)
    check_writable_dir(args.out, "--out")
    quiet = args.quiet or args.json
    res = sweep.run_sweep(  # a signal: sweep.Interrupted, reported by main
        spec,
        args.out,
        workers=args.workers,
        scheduler=args.scheduler,
        progress=False if quiet else None,
        repair=args.repair,
    )
    summary = {
        "out": str(res.out),
        "runs": res.total,
        "done_now": res.done,
        "skipped": res.total - res.done,
        "ok": res.ok,
        "failed": res.failed,
        "wall_s": res.wall_s,
        "runs_per_s": res.runs_per_s,
    }
    if args.json:
        print(json.dumps(summary))
    elif not args.quiet:
        print(
            f"{res.done} runs in {res.wall_s:.3g} s ({res.runs_per_s:.3g} runs/s), "
            f"{res.total - res.done} already done; {res.ok} ok -> {res.out}/results.csv"
        )
    if res.failed:
        print(
            f"evs sweep: {res.failed} runs failed (see status and message in results.csv)",
            file=sys.stderr,
        )
        return 1
    return 0


def cmd_plot(args: argparse.Namespace) -> None:
    from evs.analysis import results_file
    from evs.analysis.figures.style import save
    from evs.analysis.figures.sweep import plot_sweep

    src = Path(args.results)
    path = src / "results.csv" if src.is_dir() else src
    if not path.is_file():
        raise ValueError(f"{args.results!r}: no results.csv there (run `evs sweep` first)")
    out = check_writable_file(args.out, (".png", ".pdf"))
    hint = "`evs sweep SPEC --out DIR --repair` drops the damaged rows and runs them again"
    table = results_file.read_results(path, hint=hint)
    fig = plot_sweep(table, args.x, args.y, args.z, log_z=args.log)
    written = save(fig, out.parent, out.stem, pdf=out.suffix == ".pdf")
    if args.json:
        print(json.dumps({"figure": str(written)}))
    elif not args.quiet:
        print(f"wrote {written}")


def cmd_reproduce(args: argparse.Namespace) -> None:
    from evs.analysis.movie import select_gl

    select_gl()  # before MuJoCo is imported: it reads MUJOCO_GL then
    from evs.analysis import cache
    from evs.analysis.report import write_report

    out = check_writable_dir(args.out, "--out")
    stills = check_writable_dir(args.stills, "--stills") if args.stills else None
    cache.use(out / "cache")
    quiet = args.quiet or args.json
    say = None if quiet else (lambda line: print(line, file=sys.stderr, flush=True))
    path = write_report(out, still_dir=stills, say=say)
    if args.json:
        print(json.dumps({"report": str(path)}))
    elif not args.quiet:
        print(f"wrote {path}")


# ---- parser --------------------------------------------------------------------------------
def _amplitude(text: str) -> float:
    try:
        return float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"amplitude {text!r} is not a number (rad)") from None


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="evs", description="Elastic vector solitons (Deng et al., PRL 2017).")
    sub = parser.add_subparsers(dest="verb", required=True, parser_class=_Parser)

    def common(p: argparse.ArgumentParser, *, variant: bool = True) -> None:
        p.add_argument("--preset", default="prl2017", choices=list(PRESETS))
        if variant:
            p.add_argument(
                "--variant",
                default="printed",
                choices=list(VARIANTS),
                help="which form of (S8) (default: printed, the paper's)",
            )
        p.add_argument("--json", action="store_true", help="print one JSON object")

    p = sub.add_parser("params", help="physical parameters of a preset and derived K, alpha, a")
    common(p, variant=False)
    p.set_defaults(func=cmd_params)

    p = sub.add_parser("soliton", help="continuum soliton (9)-(11): c, W, U^max, V^max")
    p.add_argument(
        "--amplitude", "-A", type=_amplitude, required=True, help="rad, 0 < A < pi/4 - theta0"
    )
    p.add_argument("--discrete", action="store_true", help="also drive the chain with it (Fig. 3a)")
    p.add_argument(
        "--soliton-variant",
        choices=list(VARIANTS),
        help="with --discrete: drive the --variant chain with this variant's soliton "
        "(default: its own)",
    )
    common(p)
    p.set_defaults(func=cmd_soliton)

    p = sub.add_parser("existence", help="existence limits theta0_max, alpha_min, K_max (S25)")
    common(p)
    p.set_defaults(func=cmd_existence)

    p = sub.add_parser("dispersion", help="linear bands (S29)-(S33): c_g^max, band edges")
    common(p)
    p.set_defaults(func=cmd_dispersion)

    p = sub.add_parser("gen", help="write models/mjcf/<scene>.xml for every shipped scene")
    p.add_argument("--check", action="store_true", help="exit 1 if any shipped MJCF is stale")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_gen)

    p = sub.add_parser("run", help="simulate a scene with a model and save the Trajectory (NPZ)")
    p.add_argument("scene", help="scene TOML file, or the name of a shipped scene")
    p.formatter_class = argparse.RawDescriptionHelpFormatter
    p.epilog_of = _models_help
    _add_model_options(p)
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a scene key by its dotted name, e.g. drive.u_max_mm=3.11",
    )
    p.add_argument("--out", required=True, help="output .npz")
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_run)

    p = sub.add_parser("crosscheck", help="model-against-model differences (the README table)")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_crosscheck)

    p = sub.add_parser("figure", help="draw a figure: NAME or all")
    p.add_argument("name", help="all, an experiment's name or a figure's (listed below)")
    p.epilog_of = _figures_help
    p.add_argument("--out", default="out", help="output directory (default: out)")
    p.add_argument("--pdf", action="store_true", help="write PDF instead of PNG")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_figure)

    p = sub.add_parser("experiment", help="run an experiment and print its result's tables")
    p.add_argument("name", help="an experiment's name (listed below)")
    p.epilog_of = _experiments_help
    p.add_argument("--out", default="out", help="its cache goes under OUT/cache (default: out)")
    p.add_argument("--json", action="store_true", help="the whole result as JSON")
    p.set_defaults(func=cmd_experiment)

    p = sub.add_parser("movie", help="headless movie of a scene (simulated) or a trajectory")
    p.add_argument(
        "source", help="scene .toml or shipped name (run by the engine), or a trajectory .npz"
    )
    p.add_argument("--out", required=True, help="output .mp4 (or .gif)")
    p.add_argument(
        "--scene",
        help="with a .npz: the scene it belongs to, a file or a shipped scene's name "
        "(default: its metadata)",
    )
    p.add_argument("--fps", type=float, default=30.0)
    p.add_argument("--width", type=int, default=960, help="px")
    p.add_argument("--height", type=int, help="px (default: the framed sample's aspect ratio)")
    p.add_argument("--color", default="rotation", help="rotation, displacement or none")
    p.add_argument("--speed", type=float, default=0.01, help="simulated seconds per video second")
    p.add_argument("--columns", type=int, help="frame only the first N columns")
    p.add_argument("--still", help="also write one frame as this PNG")
    p.add_argument("--still-at-ms", type=float, help="time of that frame, ms (default: middle)")
    _add_force(p, "simulate and render")
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_movie)

    p = sub.add_parser("bench", help="benchmarks: `accuracy` (work-precision study)")
    p.add_argument("study", choices=["accuracy"])
    p.add_argument("--scene", default="all", choices=["all", "sample_6x40", "soliton_chain"])
    p.add_argument("--repeats", type=int, default=5, help="timed runs per setting (median)")
    p.add_argument("--out", default="out", help="output directory (default: out)")
    p.add_argument(
        "--results",
        help="write the JSON here instead (default: --out; the repository's "
        "committed results: benchmarks/results)",
    )
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_bench)

    p = sub.add_parser("sweep", help="run a sweep spec: one results.csv row per run")
    p.add_argument("spec", help="sweep spec TOML, or a shipped spec's name (e.g. impacts_lattice)")
    p.add_argument("--out", required=True, help="output directory (resumed if it has results)")
    p.add_argument("--workers", type=int, help="local worker processes (default: one per core)")
    p.add_argument("--scheduler", help="dask.distributed scheduler address, e.g. tcp://host:8786")
    p.add_argument(
        "--repair",
        action="store_true",
        help="drop the damaged rows of DIR/results.csv (one line says which) and run them again",
    )
    _add_force(p, "run")
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_sweep)

    p = sub.add_parser("plot", help="plot a sweep's metric over two varied keys")
    p.add_argument("results", help="a sweep's output directory or its results.csv")
    p.add_argument("--x", required=True, help="column on the x axis, e.g. drive.u_max_mm")
    p.add_argument("--y", required=True, help="column on the y axis")
    p.add_argument("--z", required=True, help="the metric column to colour by")
    p.add_argument("--log", action="store_true", help="logarithmic colour scale")
    p.add_argument("--out", required=True, help="output .png or .pdf")
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_plot)

    p = sub.add_parser("reproduce", help="the main job: every figure and out/report.md")
    p.add_argument("--out", default="out", help="output directory (default: out)")
    p.add_argument("--stills", help="also save a still of each movie in this directory")
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=cmd_reproduce)
    return parser


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised where the process is, so that it unwinds as Ctrl-C does: every atomic
    writer removes its temporary file and ``evs reproduce`` its staging folder."""

    signum = signal.SIGTERM


def _interrupted(exc: KeyboardInterrupt, verb: str) -> tuple[str, int]:
    """The line and exit code of a SIGINT (Ctrl-C) or SIGTERM in any verb, a sweep's
    (``evs.analysis.sweep.Interrupted``, with its ``signum`` and ``results``) included."""
    signum = signal.Signals(getattr(exc, "signum", signal.SIGINT))
    results = getattr(exc, "results", None)
    if results is None:
        left = "no partial output left"
    elif verb == "sweep":
        left = f"{results} holds the runs done so far (rerun to resume)"
    else:
        left = f"no partial output left (a rerun resumes the sweep kept in {results})"
    return f"evs {verb}: interrupted by {signum.name}; {left}", 128 + signum


def _terminate(signum: int, frame: Any) -> None:
    raise Terminated


def main(argv: Sequence[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    previous = signal.signal(signal.SIGTERM, _terminate)
    try:
        rc = args.func(args)
    except ValueError as exc:  # bad user input: one line, no traceback
        print(f"evs {args.verb}: error: {exc}", file=sys.stderr)
        return EXIT_USER_ERROR
    except KeyboardInterrupt as exc:  # SIGINT or SIGTERM: exit 128 + the signal's number
        line, rc = _interrupted(exc, args.verb)
        print(line, file=sys.stderr)
        return rc
    except RuntimeError as exc:  # a run that diverged or a solver that failed: no traceback
        print(f"evs {args.verb}: error: {exc}", file=sys.stderr)
        return 1
    finally:
        signal.signal(signal.SIGTERM, previous)
    return int(rc or 0)


if __name__ == "__main__":
    sys.exit(main())
