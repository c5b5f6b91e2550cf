"""Move the maps of a cache made before the procedures' VERSIONs to their folders of now.

    python benchmarks/rekey_maps_cache.py [--cache out/cache]

A map's folder under ``CACHE/maps`` was named by its grid, its settings, the method's version
and the code digest of the modules its points ran; it is now named by its grid, its settings
and the VERSIONs of the procedures it runs (``evs.analysis.procedures.maps.MapSpec.digest``),
and the code digest is a second check kept in its ``map.json`` (``evs.analysis.cache``,
"Procedures' results"). So a cache of before finds none of its maps, and computes them again
(the maps of ``evs reproduce``: 81 s on 2 cores). This script, run once on such a cache, gives
each folder of before whose ``map.json`` holds a map of ``maps.all_specs()`` with the same
grid and settings (to the keys' rounding, ``evs.mjcf_gen.digest.canonical``) and the method's
version of now (``map_points.VERSION``) the folder of now, and a ``map.json`` with no code
digest: the first load of it says so in one line on stderr, and the map is used. A folder of
another version, or of no map of now, is left where it is. No results.csv changes.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
from pathlib import Path

from evs.analysis import cache
from evs.analysis.procedures import map_points, maps
from evs.mjcf_gen.digest import canonical
from evs.mjcf_gen.files import atomic_write_text


def adopt(root: Path, specs: list[maps.MapSpec] | None = None) -> list[tuple[Path, Path]]:
    """Move each map folder of before under ``root`` (a cache's ``maps`` folder) whose spec is
    one of ``specs`` (default ``maps.all_specs()``) to :func:`evs.analysis.procedures.maps.map_dir`;
    the (old, new) folders moved. A folder whose new place holds a results.csv already is left
    alone (the map was computed since).

    Raises:
        OSError: a folder cannot be moved.
    """
    by_name = {s.name: s for s in (specs if specs is not None else maps.all_specs())}
    moved = []
    for old in sorted(p for p in root.glob("*") if (p / "map.json").is_file()):
        try:
            stored = json.loads((old / "map.json").read_text(encoding="utf-8"))
        except ValueError:
            continue
        spec = by_name.get(stored.get("name")) if isinstance(stored, dict) else None
        if spec is None or "code" in stored or stored.get("version") != map_points.VERSION:
            continue  # of no map of now, already of now, or of another method
        inputs = {k: v for k, v in stored.items() if k != "version"}
        new = maps.map_dir(spec, root)
        if new == old or canonical(inputs) != canonical(spec.as_dict()):
            continue
        if (new / "results.csv").exists():
            continue
        new.parent.mkdir(parents=True, exist_ok=True)
        shutil.move(old, new)
        stamp = spec.as_dict() | cache.procedure_stamp(maps.__name__)
        stamp.pop("code")  # the code of before: not known, which its first load says
        atomic_write_text(new / "map.json", json.dumps(stamp, indent=2) + "\n")
        moved.append((old, new))
    return moved


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--cache", default="out/cache", help="the cache (default out/cache)")
    args = ap.parse_args(argv)
    root = Path(args.cache) / "maps"
    if not root.is_dir():
        print(f"rekey_maps_cache: {root}: no such folder", file=sys.stderr)
        return 2
    moved = adopt(root)
    for old, new in moved:
        print(f"{old.name} -> {new.name}")
    print(f"{len(moved)} maps moved")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
