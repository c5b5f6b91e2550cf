"""An earlier commit of this repository checked out beside it and imported as ``evs``: for the
tests and benchmarks that compare this tree's code with an earlier commit's on the same
machine (``tests/models/test_rk4_unchanged.py``, ``benchmarks/sweep.py --before``).

Nothing here imports the project, so a benchmark can use it without importing a test.
"""

from __future__ import annotations

import contextlib
import subprocess
from collections.abc import Iterator
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def unavailable(commit: str, root: Path = ROOT) -> str | None:
    """Why ``commit`` cannot be checked out beside ``root`` (no git, not a git checkout, the
    commit not in its history: a source archive or a shallow clone), or None if it can."""
    try:
        inside = subprocess.run(
            ["git", "-C", str(root), "rev-parse", "--is-inside-work-tree"],
            capture_output=True,
            text=True,
        )
    except FileNotFoundError:
        return "git is not installed"
    if inside.returncode or inside.stdout.strip() != "true":
        return f"{root} is not a git checkout"
    known = subprocess.run(
        ["git", "-C", str(root), "cat-file", "-e", f"{commit}^{{commit}}"], capture_output=True
    )
    if known.returncode:
        return f"commit {commit} is not in this checkout's history"
    return None


@contextlib.contextmanager
def worktree(commit: str, tree: Path, root: Path = ROOT) -> Iterator[Path]:
    """``commit`` checked out (detached) at ``tree`` as a temporary git worktree of ``root``,
    removed on exit."""
    git = ["git", "-C", str(root), "worktree"]
    subprocess.run([*git, "add", "--detach", str(tree), commit], check=True, capture_output=True)
    try:
        yield tree
    finally:
        subprocess.run([*git, "remove", "--force", str(tree)], check=True, capture_output=True)


def importable(tree: Path, tmp: Path) -> tuple[str, Path]:
    """The CLI module of a source tree and the PYTHONPATH that imports it from that tree, not
    from the installed package: trees from before the ``evs`` install name import their three
    folders at the top level; later ones get an ``evs`` folder of links to them under ``tmp``
    (PYTHONPATH comes before the editable install's finder)."""
    if '"evs.analysis"' not in (tree / "pyproject.toml").read_text():
        return "analysis.cli", tree
    path = tmp / f"path-{tree.name}" / "evs"
    path.mkdir(parents=True, exist_ok=True)
    for pkg in ("mjcf_gen", "models", "analysis"):
        if not (path / pkg).exists():
            (path / pkg).symlink_to(tree / pkg)
    return "evs.analysis.cli", path.parent
