"""The progress bar of every long loop (an engine run's steps, a sweep's runs, a map's points,
the cross-checks, a movie's frames): on stderr, shown only when stderr is a terminal unless
forced, so that tests, pipes and logs stay quiet."""

from __future__ import annotations

import sys
from typing import Any


def bar(
    total: int,
    desc: str,
    unit: str,
    show: bool | None = None,
    *,
    initial: int = 0,
    leave: bool = True,
) -> Any:
    """A ``tqdm`` bar over ``total`` items (``initial`` done already) named ``desc``.

    Args:
        total: the items in all.
        desc: its label.
        unit: what an item is ("step", "run", ...).
        show: True shows it, False never; None (default) only when stderr is a terminal.
        initial: items done before (a resumed sweep or map).
        leave: keep the finished bar on screen.

    Returns:
        The bar; a hidden one (``disable=True``) takes the same calls (``update``,
        ``set_postfix``, ``close``, ``with``) and writes nothing.
    """
    from tqdm import tqdm

    if show is None:
        show = sys.stderr.isatty()
    return tqdm(
        total=total,
        initial=initial,
        desc=desc,
        unit=unit,
        leave=leave,
        disable=not show,
        file=sys.stderr,
    )
