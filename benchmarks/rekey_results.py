"""Rewrite the ``key`` column of the committed results under the current key scheme.

    python benchmarks/rekey_results.py [--results benchmarks/results]

A results row's key names the point or run it holds (``evs.analysis.procedures.maps._point_key``,
``evs.analysis.sweep.run_key``); the readers find rows by key, so results written under an earlier
key scheme read as incomplete. This script gives every row of

- ``maps/<map>.csv`` (the maps of ``evs.analysis.procedures.maps.all_specs``, by their name) and
- ``fig4/<study>/results.csv`` and ``sweep_impacts_<model>.csv`` (the sweeps of
  ``analysis/sweeps/<study>.toml`` and ``analysis/sweeps/impacts_<model>.toml``)

the key of the point or run its ``index`` names, after checking that the row's grid values (A and y
of a map; the varied keys of a sweep) are that point's or run's
(``evs.analysis.procedures.maps.rekey``, ``evs.analysis.sweep.rekey``). No data cell changes. It was
run once when the keys stopped depending on the last bit of a float (``evs.mjcf_gen.digest``).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from evs.analysis import sweep
from evs.analysis.procedures import maps

ROOT = Path(__file__).resolve().parents[1]
SPECS = ROOT / "analysis" / "sweeps"


def sweep_files(results: Path) -> dict[Path, Path]:
    """Each committed sweep results file under ``results`` -> its spec."""
    out = {results / "fig4" / p.stem / "results.csv": p for p in SPECS.glob("fig4_*.toml")}
    out |= {results / f"sweep_{p.stem}.csv": p for p in SPECS.glob("impacts_*.toml")}
    return out


def map_files(results: Path) -> dict[Path, maps.MapSpec]:
    """Each committed map under ``results`` -> its spec."""
    return {results / "maps" / f"{s.name}.csv": s for s in maps.all_specs()}


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--results", default=str(ROOT / "benchmarks" / "results"))
    args = ap.parse_args(argv)
    results = Path(args.results)
    try:
        for path, spec in map_files(results).items():
            print(f"{path}: {maps.rekey(spec, path)} keys changed")
        for path, toml in sweep_files(results).items():
            print(f"{path}: {sweep.rekey(toml, path)} keys changed")
    except ValueError as exc:  # SweepError is one
        print(f"rekey_results: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
