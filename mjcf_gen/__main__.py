"""``python -m evs.mjcf_gen SCENE.toml ... --out DIR [--check]``: write or check scenes' MJCF.

Each scene ``NAME.toml`` gets ``DIR/NAME.xml``, the full-precision MJCF of
:func:`evs.mjcf_gen.build.to_xml`. With ``--check`` nothing is written and the exit code is 1 if any
file is missing or stale. ``evs gen`` does this for the scenes the project ships.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterable
from pathlib import Path

from evs.mjcf_gen.build import to_xml
from evs.mjcf_gen.files import atomic_write_text
from evs.mjcf_gen.scene import Scene


def generate(scenes: Iterable[Path], out_dir: Path, *, check: bool = False) -> list[Path]:
    """Write (or, with ``check``, compare) the MJCF of every scene file in ``scenes``.

    Returns:
        The files that were stale or missing (all written ones if not ``check``).
    """
    changed = []
    if not check:
        out_dir.mkdir(parents=True, exist_ok=True)
    for path in scenes:
        xml = to_xml(Scene.load(path))
        target = out_dir / f"{Path(path).stem}.xml"
        if not target.exists() or target.read_text(encoding="utf-8") != xml:
            changed.append(target)
            if not check:
                atomic_write_text(target, xml)
    return changed


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m evs.mjcf_gen", description=__doc__.splitlines()[0]
    )
    parser.add_argument("scenes", nargs="+", type=Path, help="scene TOML files")
    parser.add_argument("--out", required=True, type=Path, help="directory of the MJCF files")
    parser.add_argument("--check", action="store_true", help="fail if any MJCF is stale")
    args = parser.parse_args(argv)
    changed = generate(args.scenes, args.out, check=args.check)
    for p in changed:
        print(f"stale: {p} (regenerate it)" if args.check else f"wrote {p}", file=sys.stderr)
    return 1 if (args.check and changed) else 0


if __name__ == "__main__":
    sys.exit(main())
