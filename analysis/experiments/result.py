"""What every experiment returns: a frozen dataclass of plain arrays and numbers.

A :class:`Result` says which figures it feeds (``figures``, the file names without suffix that
:mod:`evs.analysis.figures` draws from it), gives its tables as Markdown (:meth:`~Result.markdown`)
and its report section (:meth:`~Result.section`, the tables with the sentences around them), and
turns itself into JSON for scripts (:meth:`~Result.to_json`).
"""

from __future__ import annotations

import dataclasses
import math
from typing import Any, ClassVar

import numpy as np


class Result:
    """The base of every experiment's result (subclasses are ``@dataclass(frozen=True)``)."""

    figures: ClassVar[tuple[str, ...]] = ()

    def markdown(self) -> str:
        """The result's tables as Markdown ("" where it has none)."""
        return ""

    def section(self) -> str:
        """The report's text for this result: its tables, and what they compare."""
        return self.markdown()

    def to_json(self) -> dict[str, Any]:
        """Every field as JSON-ready values: arrays as (nested) lists, NaN and inf as None,
        tuple keys as "a, b" strings, nested dataclasses as objects."""
        return plain(self)


def plain(x: Any) -> Any:
    """``x`` as JSON-ready values (see :meth:`Result.to_json`)."""
    if dataclasses.is_dataclass(x) and not isinstance(x, type):
        return {f.name: plain(getattr(x, f.name)) for f in dataclasses.fields(x)}
    if isinstance(x, dict):
        return {_key(k): plain(v) for k, v in x.items()}
    if isinstance(x, np.ndarray):
        return plain(x.tolist())
    if isinstance(x, list | tuple):
        return [plain(v) for v in x]
    if isinstance(x, np.generic):
        return plain(x.item())
    if isinstance(x, float) and not math.isfinite(x):
        return None
    return x


def _key(k: Any) -> str:
    if isinstance(k, tuple):
        return ", ".join(f"{v:g}" if isinstance(v, float) else str(v) for v in k)
    return f"{k:g}" if isinstance(k, float) else str(k)
