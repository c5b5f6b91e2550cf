"""Fig. 4 at scale: the ratio V^max / V_(S27)(U^max) over 400 impacts and along long rows.

    python benchmarks/fig4_scale.py                    # all three studies, 1 worker
    python benchmarks/fig4_scale.py --only fig4_ratio_sample --workers 2
    python benchmarks/fig4_scale.py --write-specs      # regenerate analysis/sweeps/fig4_*.toml

Each study is the sweep spec ``analysis/sweeps/NAME.toml``, written from
``evs.analysis.experiments.fig4.scale_spec`` (``tests/analysis/experiments/test_fig4.py``
checks the files are current); running it here
(``evs.analysis.experiments.fig4_scale.run_study``) is the same as
``evs sweep analysis/sweeps/NAME.toml --out OUT/NAME``, and is resumed if ``OUT/NAME`` has
results. Then the script draws ``OUT/fig4_ratio_map.png`` and ``OUT/fig4_ratio_distance.png``
(the experiment ``fig4_scale``'s figures; ``--readme``: also into ``analysis/readme_figures/``)
and prints the README's table (``fig4_scale.scale_markdown``) and the compute time of each
study (the sum of its runs' ``wall_s``, one worker). ``evs experiment fig4_scale --out OUT``
runs the same three into ``OUT/cache`` instead.
"""

from __future__ import annotations

import argparse
import shutil
import sys
import time
from pathlib import Path

from evs.analysis import figures
from evs.analysis.experiments import fig4, fig4_scale

ROOT = Path(__file__).resolve().parents[1]
SPECS = ROOT / "analysis" / "sweeps"
READMEFIG = ROOT / "analysis" / "readme_figures"


def write_specs() -> list[Path]:
    """analysis/sweeps/NAME.toml for every study of fig4.SCALE."""
    out = []
    for name in fig4.SCALE:
        path = SPECS / f"{name}.toml"
        path.write_text(fig4_scale.spec_toml(fig4.scale_spec(name), name), encoding="utf-8")
        out.append(path)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=str(ROOT / "benchmarks" / "results" / "fig4"))
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--only", choices=list(fig4.SCALE), action="append")
    ap.add_argument("--write-specs", action="store_true", help="write the spec files and stop")
    ap.add_argument("--readme", action="store_true", help="copy the figures for the README")
    args = ap.parse_args(argv)
    if args.write_specs:
        for p in write_specs():
            print(p.relative_to(ROOT))
        return 0
    out = Path(args.out)
    for name in args.only or list(fig4.SCALE):
        t = time.perf_counter()
        res = fig4_scale.run_study(name, out / name, workers=args.workers)
        print(
            f"{name}: {res.total} runs ({res.done} now) in {time.perf_counter() - t:.1f} s, "
            f"{res.failed} failed",
            file=sys.stderr,
        )
        if res.failed:
            return 1
    if not all((out / n / "results.csv").exists() for n in fig4.SCALE):
        return 0  # the figures and the table need all three studies
    studies = fig4_scale.load_studies(out)
    for path in figures.draw("fig4_scale", fig4_scale.from_studies(studies), out):
        print(path)
        if args.readme:
            shutil.copy(path, READMEFIG / path.name)
    print(fig4_scale.scale_markdown(studies), end="")
    for name, table in studies.items():
        print(f"{name}: {len(table['wall_s'])} runs, {table['wall_s'].sum():.1f} s of runs")
    return 0


if __name__ == "__main__":
    sys.exit(main())
