"""The generated blocks of the documents, in whichever document holds them.

A generated table sits between ``<!-- NAME:begin -->`` and ``<!-- NAME:end -->`` in README.md
or in one of ``docs/*.md``; the tests that regenerate a table read it with :func:`block`, so
that moving a table from one page to another needs no change to its test.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"


def documents() -> tuple[Path, ...]:
    """README.md and every ``docs/*.md``, in that order."""
    return (README, *sorted((ROOT / "docs").glob("*.md")))


def find(name: str, docs: Sequence[Path] | None = None) -> tuple[Path, str]:
    """The document that holds block ``name`` and the block's text (after its begin line, up
    to its end marker).

    Raises:
        AssertionError: if the block is in no document, in more than one, twice in one, or its
            markers are out of order.
    """
    begin, end = f"<!-- {name}:begin -->\n", f"<!-- {name}:end -->"
    hits = []
    for path in documents() if docs is None else docs:
        text = path.read_text(encoding="utf-8")
        if begin in text or end in text:
            n_begin, n_end = text.count(begin), text.count(end)
            assert (n_begin, n_end) == (1, 1), (
                f"{path.name}: block {name!r} {n_begin}x begin, {n_end}x end"
            )
            i, j = text.index(begin), text.index(end)
            assert i < j, f"{path.name}: block {name!r} ends before it begins"
            hits.append((path, text[i + len(begin) : j]))
    where = [p.name for p, _ in hits]
    assert len(hits) == 1, f"block {name!r} must be in exactly one document, found in {where}"
    return hits[0]


def block(name: str) -> str:
    """The text of block ``name`` (see :func:`find`)."""
    return find(name)[1]


def names(docs: Sequence[Path] | None = None) -> list[str]:
    """The names of every block that the documents open, in order (repeats included)."""
    out = []
    for path in documents() if docs is None else docs:
        out += re.findall(r"<!-- (\w+):begin -->", path.read_text(encoding="utf-8"))
    return out
