"""One progress helper (evs.models.progress.bar) for every long loop: shown only on a terminal
unless forced, quiet in tests, and no other module draws its own bar."""

from __future__ import annotations

import ast
import io
import sys
from pathlib import Path

import pytest

from evs.models import progress

ROOT = Path(__file__).resolve().parents[2]
PACKAGES = ("mjcf_gen", "models", "analysis")


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


@pytest.mark.parametrize(
    ("tty", "show", "shown"),
    [(False, None, False), (True, None, True), (False, True, True), (True, False, False)],
)
def test_the_bar_shows_on_a_terminal_unless_told(monkeypatch, tty, show, shown):
    err = _Terminal() if tty else io.StringIO()
    monkeypatch.setattr(sys, "stderr", err)
    bar = progress.bar(3, "sweep", "run", show, initial=1)
    bar.update(2)
    bar.set_postfix(failed=0, refresh=False)
    assert bar.disable is not shown  # (close sets it)
    bar.close()
    assert ("3/3" in err.getvalue()) is shown, err.getvalue()


def test_only_the_helper_imports_tqdm():
    """The engine, the sweeps, the maps, the cross-checks and the movies use progress.bar."""
    users = []
    for package in PACKAGES:
        for path in sorted((ROOT / package).rglob("*.py")):
            for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
                names = []
                if isinstance(node, ast.ImportFrom) and node.module:
                    names = [node.module]
                elif isinstance(node, ast.Import):
                    names = [a.name for a in node.names]
                if any(n.split(".")[0] == "tqdm" for n in names):
                    users.append(str(path.relative_to(ROOT)))
    assert users == ["models/progress.py"]
