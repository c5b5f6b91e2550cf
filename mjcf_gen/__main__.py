"""``python -m mjcf_gen [--check]`` (the same as ``evs gen``): write or check the shipped MJCF.

Every scene in ``models/scenes/*.toml`` has its MJCF at ``models/mjcf/<scene>.xml``. With
``--check`` nothing is written and the exit code is 1 if any file is missing or stale.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from mjcf_gen.build import to_xml
from mjcf_gen.files import atomic_write_text
from mjcf_gen.scene import Scene

ROOT = Path(__file__).resolve().parents[1]
SCENES = ROOT / "models" / "scenes"
MJCF = ROOT / "models" / "mjcf"


def shipped_scenes() -> list[Path]:
    """The scene files the project ships, sorted by name."""
    return sorted(SCENES.glob("*.toml"))


def generate(*, check: bool = False, out_dir: Path = MJCF) -> list[Path]:
    """Write (or, with ``check``, compare) the MJCF of every shipped scene.

    Returns:
        The files that were stale or missing (all written ones if not ``check``).
    """
    changed = []
    if not check:
        out_dir.mkdir(parents=True, exist_ok=True)
    for path in shipped_scenes():
        xml = to_xml(Scene.load(path))
        target = out_dir / f"{path.stem}.xml"
        if not target.exists() or target.read_text(encoding="utf-8") != xml:
            changed.append(target)
            if not check:
                atomic_write_text(target, xml)
    return changed


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m mjcf_gen", description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="fail if any shipped MJCF is stale")
    args = parser.parse_args(argv)
    changed = generate(check=args.check)
    if args.check:
        for p in changed:
            print(f"stale: {p.relative_to(ROOT)} (run `evs gen`)", file=sys.stderr)
        return 1 if changed else 0
    for p in changed:
        print(f"wrote {p.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
