"""What each ``evs`` verb does, given its parsed arguments (:mod:`evs.analysis.cli` parses
them and turns a ``ValueError`` into one line and exit 2).

Every verb that makes numbers has ``--json``, which prints exactly one JSON object on stdout.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from evs.mjcf_gen.files import check_writable_dir, check_writable_file
from evs.mjcf_gen.params import normalized_preset, preset


def _emit(obj: dict, as_json: bool) -> None:
    if as_json:
        print(json.dumps(obj, allow_nan=True))
        return
    width = max(len(k) for k in obj)
    for k, v in obj.items():
        print(f"{k:<{width}}  {v:.6g}" if isinstance(v, float) else f"{k:<{width}}  {v}")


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
        from evs.analysis.procedures.discrete_soliton import run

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
    from evs.mjcf_gen.build import generate
    from evs.models.runs import MJCF_DIR, scene_path, shipped_scenes

    if args.scenes:
        if args.out is None:
            raise ValueError("evs gen SCENE ...: --out DIR is required with scene files")
        check_writable_dir(args.out, "--out")
        scenes, out = [scene_path(s) for s in args.scenes], Path(args.out)
    else:
        scenes, out = shipped_scenes(), MJCF_DIR if args.out is None else Path(args.out)
    changed = generate(scenes, out, check=args.check)
    shipped = out == MJCF_DIR
    names = [f"models/mjcf/{p.name}" if shipped else str(p) for p in changed]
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


def cmd_run(args: argparse.Namespace) -> None:
    from evs.models import runs
    from evs.models.trajectory import Trajectory

    out = check_writable_file(args.out, (".npz",))
    settings = _settings(args)
    scene = runs.load_scene(args.scene)
    if args.set:
        scene = scene.with_overrides(args.set)
    start = None if args.from_ is None else Trajectory.load(args.from_).final_state()
    progress = None if not args.quiet else False
    traj = runs.simulate(scene, settings=settings, progress=progress, initial_state=start)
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


def cmd_view(args: argparse.Namespace) -> None:
    import os

    from evs.analysis import viewer

    settings = viewer.ViewSettings(speed=args.speed, color=args.color, stop_at=args.steps)
    if args.save_state is not None:
        if args.steps is None:
            raise ValueError(f"--save-state {args.save_state}: needs --steps N")
        check_writable_file(args.save_state, (".npz",), "--save-state")
    # the viewer opens a GLFW window: MuJoCo's own GL back-end must be GLFW too
    os.environ["MUJOCO_GL"] = "glfw"
    os.environ.pop("PYOPENGL_PLATFORM", None)
    viewer.check_display()  # before a build: no display is one line, exit 2
    from evs.models import runs

    scene = runs.load_scene(args.scene)
    if args.set:
        scene = scene.with_overrides(args.set)
    res = viewer.run(
        scene,
        settings,
        timestep=args.timestep,
        save_state=args.save_state,
        say=lambda line: print(line, flush=True),
    )
    print(f"closed at step {res['steps']} (t = {res['t'] * 1e3:.4f} ms, {res['loops']} loops)")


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
