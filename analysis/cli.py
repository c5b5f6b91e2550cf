"""The ``evs`` command.

Every verb that makes numbers has ``--json``, which prints exactly one JSON object on stdout.
User errors (bad values, unknown names, unwritable paths) print one line on stderr and exit 2,
with no traceback.
"""

from __future__ import annotations

import argparse
import signal
import sys
from collections.abc import Callable, Sequence
from typing import Any

from evs.analysis import verbs
from evs.mjcf_gen.params import PRESETS
from evs.models.chain import VARIANTS
from evs.models.continuum import SOLITON_VARIANTS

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
    p.set_defaults(func=verbs.cmd_params)

    p = sub.add_parser("soliton", help="continuum soliton (9)-(11): c, W, U^max, V^max")
    p.add_argument(
        "--amplitude", "-A", type=_amplitude, required=True, help="rad, 0 < A < pi/4 - theta0"
    )
    p.add_argument("--discrete", action="store_true", help="also drive the chain with it (Fig. 3a)")
    p.add_argument(
        "--soliton-variant",
        choices=list(SOLITON_VARIANTS),
        help="with --discrete: drive the --variant chain with this variant's soliton "
        "(default: its own)",
    )
    common(p)
    p.set_defaults(func=verbs.cmd_soliton)

    p = sub.add_parser("existence", help="existence limits theta0_max, alpha_min, K_max (S25)")
    common(p)
    p.set_defaults(func=verbs.cmd_existence)

    p = sub.add_parser("dispersion", help="linear bands (S29)-(S33): c_g^max, band edges")
    common(p)
    p.set_defaults(func=verbs.cmd_dispersion)

    p = sub.add_parser(
        "gen", help="write models/mjcf/<scene>.xml for every shipped scene, or DIR/<scene>.xml"
    )
    p.add_argument(
        "scenes", nargs="*", help="scene TOML files or shipped names (default: every shipped one)"
    )
    p.add_argument("--out", help="directory of the MJCF files (default: models/mjcf)")
    p.add_argument("--check", action="store_true", help="exit 1 if any MJCF is stale")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=verbs.cmd_gen)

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
    p.add_argument(
        "--from",
        dest="from_",
        metavar="TRAJ.npz",
        help="run from the final state of this saved run (same model and scene: it continues "
        "it, from its last record to the scene's duration)",
    )
    p.add_argument("--out", required=True, help="output .npz")
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=verbs.cmd_run)

    p = sub.add_parser(
        "crosscheck", help="model-against-model differences (the table of docs/checks.md)"
    )
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=verbs.cmd_crosscheck)

    p = sub.add_parser("figure", help="draw a figure: NAME or all")
    p.add_argument("name", help="all, an experiment's name or a figure's (listed below)")
    p.epilog_of = _figures_help
    p.add_argument("--out", default="out", help="output directory (default: out)")
    p.add_argument("--pdf", action="store_true", help="write PDF instead of PNG")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=verbs.cmd_figure)

    p = sub.add_parser("experiment", help="run an experiment and print its result's tables")
    p.add_argument("name", help="an experiment's name (listed below)")
    p.epilog_of = _experiments_help
    p.add_argument("--out", default="out", help="its cache goes under OUT/cache (default: out)")
    p.add_argument("--json", action="store_true", help="the whole result as JSON")
    p.set_defaults(func=verbs.cmd_experiment)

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
    p.set_defaults(func=verbs.cmd_movie)

    p = sub.add_parser("view", help="play a scene live in MuJoCo's viewer (needs a display)")
    p.add_argument("scene", help="scene TOML file, or the name of a shipped scene")
    p.add_argument(
        "--speed",
        type=float,
        default=0.005,
        help="simulated seconds per wall second (default 0.005: 20 ms last 4 s); "
        "keys - and = halve and double it",
    )
    p.add_argument("--color", default="rotation", help="rotation, displacement or none")
    p.add_argument(
        "--timestep",
        type=_timestep,
        help="engine timestep: seconds, T_rec/N or auto (default: the scene's)",
    )
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a scene key by its dotted name, e.g. drive.u_max_mm=3.11",
    )
    p.add_argument(
        "--steps", type=int, help="pause after this many steps (a scripted run; keys resume)"
    )
    p.add_argument(
        "--save-state", help="with --steps: write n, t, u, v, theta there (.npz) on pausing"
    )
    p.set_defaults(func=verbs.cmd_view)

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
    p.set_defaults(func=verbs.cmd_bench)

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
    p.set_defaults(func=verbs.cmd_sweep)

    p = sub.add_parser("plot", help="plot a sweep's metric over two varied keys")
    p.add_argument("results", help="a sweep's output directory or its results.csv")
    p.add_argument("--x", required=True, help="column on the x axis, e.g. drive.u_max_mm")
    p.add_argument("--y", required=True, help="column on the y axis")
    p.add_argument("--z", required=True, help="the metric column to colour by")
    p.add_argument("--log", action="store_true", help="logarithmic colour scale")
    p.add_argument("--out", required=True, help="output .png or .pdf")
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=verbs.cmd_plot)

    p = sub.add_parser("reproduce", help="the main job: every figure and out/report.md")
    p.add_argument("--out", default="out", help="output directory (default: out)")
    p.add_argument("--stills", help="also save a still of each movie in this directory")
    p.add_argument("--quiet", action="store_true")
    p.add_argument("--json", action="store_true")
    p.set_defaults(func=verbs.cmd_reproduce)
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
