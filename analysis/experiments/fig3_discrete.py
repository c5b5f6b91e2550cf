"""Fig. 3(b)-(d) and S5 from the discrete model: c and W of the chain (S8), both variants,
over (A, K), (A, theta0) and (A, alpha) by direct simulation (the 20x20 maps
``chain-<variant>-<axis>-20`` of :mod:`evs.analysis.procedures.maps`), against the continuum
formulas (9)-(11): per map, the points within 1% and the range over its rows of the amplitude
up to which each quantity holds.

:func:`markdown` is docs/results.md's ``maps`` block: the tables of this experiment, of
``fig3_discrete_cut`` and of ``fig3_sample``, from every map of
:func:`evs.analysis.procedures.maps.all_specs` (``python -m
evs.analysis.experiments.fig3_discrete`` prints it).
"""

from __future__ import annotations

import math
import sys
from dataclasses import dataclass

import numpy as np

from evs.analysis.experiments import fig3_discrete_cut, fig3_sample
from evs.analysis.experiments.fig3_discrete_cut import QUANTITIES, threshold
from evs.analysis.experiments.result import Result as _Result
from evs.analysis.procedures import maps
from evs.analysis.procedures.maps import TOL, Map, MapSpec
from evs.mjcf_gen.files import check_writable_dir

AXIS_LABEL = {"K": "K", "theta0": "θ0", "alpha": "α"}


def thresholds(m: Map, quantity: str) -> np.ndarray:
    """:func:`~evs.analysis.experiments.fig3_discrete_cut.threshold` of every row of ``m`` for
    ``quantity`` (a key of QUANTITIES)."""
    dev = getattr(m, QUANTITIES[quantity][1])
    return np.array([threshold(m.A, dev[i], m.exists[i]) for i in range(len(m.Y))])


def count_within(m: Map, quantity: str, tol: float = TOL) -> int:
    """Points of ``m`` fitted with ``|quantity| <= tol``."""
    with np.errstate(invalid="ignore"):
        return int((m.ok & (np.abs(getattr(m, QUANTITIES[quantity][1])) <= tol)).sum())


def _y_text(axis: str, y: float) -> str:
    return f"θ0 = {math.degrees(y):.3g}°" if axis == "theta0" else f"{AXIS_LABEL[axis]} = {y:.3g}"


def _range_text(m: Map, quantity: str) -> str:
    """``lo–hi (at Y = ...)`` of the rows' thresholds: the smallest and largest over the rows
    with a simulated point, and the rows where it is largest (``none``: every row fails at its
    first simulated point)."""
    th = thresholds(m, quantity)
    keep = np.isfinite(th)
    lo, hi = float(np.min(th[keep])), float(np.max(th[keep]))
    if hi == 0.0:
        return "none"
    ys = m.Y[keep][th[keep] == hi]
    where = _y_text(m.spec.axis, float(ys[0]))
    if len(ys) > 1:
        last = _y_text(m.spec.axis, float(ys[-1])).split(" = ")[1]
        where = f"{where}–{last}"
    if lo == hi:
        return f"{_num(hi)} in every row"
    return f"{_num(lo)}–{_num(hi)} (largest at {where})"


def _num(a: float) -> str:
    return "0" if a == 0.0 else f"{a:.2g}"


def table(chain: list[Map]) -> str:
    """docs/results.md's table of the 2-D maps: per map, the points within 1% and the range of
    the rows' thresholds per quantity, the failed fits and the computing time."""
    labels = [label for label, _ in QUANTITIES.values()]
    lines = [
        "Over each map: the points within 1% (of those where the soliton exists), then the "
        "range over the map's rows of the amplitude up to which it holds from the row's "
        "smallest simulated A on (0: not even there), and the first and last row where that "
        "is largest.",
        "",
        "| map | variant | exists | " + " | ".join(labels) + " | fit failed | time (s) |",
        "|---|---|---|" + "---|" * len(labels) + "---|---|",
    ]
    for m in chain:
        cells = [f"{count_within(m, q)}; {_range_text(m, q)}" for q in QUANTITIES]
        lines.append(
            f"| chain (A, {AXIS_LABEL[m.spec.axis]}), {len(m.spec.Y)}×{len(m.spec.A)} | "
            f"{m.spec.variant} | {int(m.exists.sum())} | " + " | ".join(cells) + f" | "
            f"{int((m['status'] == 'failed').sum())} | {np.sum(m['wall_s']):.0f} |"
        )
    return "\n".join(lines)


def markdown(loaded: dict[str, Map]) -> str:
    """docs/results.md's tables of the discrete maps (name -> map, as from
    :func:`evs.analysis.procedures.maps.compute_all`): the paper's cut, the 2-D maps, and the
    free sample against the continuum and the chain; then the computing time of them all."""
    ms = list(loaded.values())
    cuts = [m for m in ms if m.spec.name.startswith("cut-")]
    chain = [m for m in ms if not (m.spec.name.startswith("cut-") or "sample" in m.spec.name)]
    parts = [fig3_discrete_cut.table(cuts), table(chain)]
    chains = {m.spec.name: m for m in ms if "sample" in m.spec.name}
    for s in (m for m in ms if m.spec.is_sample):
        ch = chains.get(s.spec.name.replace("sample-K", "chain-energy-K-sample"))
        parts.append(fig3_sample.table(s, ch))
    total = sum(float(np.sum(m["wall_s"])) for m in ms)
    parts.append(
        f"All {len(ms)} maps: {total:.0f} s of computing (the points' wall times, summed)."
    )
    return "\n\n".join(parts)


@dataclass(frozen=True)
class Result(_Result):
    """The chain's maps: (variant, axis) -> :class:`evs.analysis.procedures.maps.Map`, printed
    first."""

    figures = ("fig3_discrete", "fig3_discrete_dev_printed", "fig3_discrete_dev_energy")

    chain: dict[tuple[str, str], Map]

    def markdown(self) -> str:
        return table(list(self.chain.values()))


def specs() -> list[MapSpec]:
    """The 2 x 3 chain maps: each variant (printed first) over each axis."""
    return [maps.chain_spec(ax, v) for v in maps.VARIANTS for ax in maps.AXES]


def result(loaded: dict[str, Map]) -> Result:
    """The :class:`Result` of the maps of :func:`specs` (name -> map)."""
    return Result({(m.spec.variant, m.spec.axis): m for m in loaded.values()})


def compute() -> Result:
    """The six maps, computed into the cache where missing, one worker per core (about a
    minute on 2 cores: docs/performance.md; a damaged row of a results.csv is dropped, one line
    on stderr, and computed again: :func:`evs.analysis.procedures.maps.result_of`)."""
    return maps.result_of(specs(), result, compute=True)


def cached() -> Result | None:
    """The six maps if all are in the cache, else None (nothing computed)."""
    return maps.result_of(specs(), result, compute=False)


# ---- command line ----------------------------------------------------------------------------
def main(argv: list[str] | None = None) -> int:
    """``python -m evs.analysis.experiments.fig3_discrete``: compute (or resume) every map
    (:func:`evs.analysis.procedures.maps.all_specs`) into the cache and print docs/results.md's
    tables of them (:func:`markdown`); ``--export DIR`` also copies each map's results to
    ``DIR/<name>.csv``."""
    import argparse
    import shutil

    ap = argparse.ArgumentParser(
        prog="python -m evs.analysis.experiments.fig3_discrete", description=main.__doc__
    )
    ap.add_argument("--cache", help="the maps' directory (default: cache_dir()/maps)")
    ap.add_argument("--workers", type=int, default=1, help="worker processes (default 1)")
    ap.add_argument("--export", help="copy each map's results.csv to DIR/<name>.csv")
    ap.add_argument(
        "--repair",
        action="store_true",
        help="drop the damaged rows of a map's results.csv (one line says which), recompute them",
    )
    args = ap.parse_args(argv)
    say = lambda line: print(line, file=sys.stderr)  # noqa: E731
    try:
        done = maps.compute_all(
            directory=args.cache, workers=args.workers, say=say, repair=args.repair
        )
    except ValueError as exc:  # a damaged results.csv, a bad --workers: one line, exit 2
        print(f"{ap.prog}: error: {exc}", file=sys.stderr)
        return 2
    if args.export:
        out = check_writable_dir(args.export)
        for m in done.values():
            assert m.source is not None
            shutil.copyfile(m.source, out / f"{m.spec.name}.csv")
    print(markdown(done))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
