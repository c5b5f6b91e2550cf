"""The figures: one module per experiment, with the experiment's name, each
``plot(result, name) -> Figure``, and ``CAPTIONS``, one line per figure for the report.

A figure module draws from its experiment's
:class:`~evs.analysis.experiments.result.Result` only: it imports no model and runs no
simulation (``tests/system/test_architecture.py``), so a test can draw it from a small result. What
the figures share is in :mod:`evs.analysis.figures.style`.
"""

from __future__ import annotations

import importlib
from collections.abc import Sequence
from pathlib import Path

from evs.analysis.experiments.result import Result
from evs.analysis.figures.style import save


def draw(
    experiment: str,
    result: Result,
    out_dir: Path,
    *,
    only: Sequence[str] | None = None,
    pdf: bool = False,
) -> list[Path]:
    """Draw the figures of ``result`` (those in ``only``, if given) from the module
    ``evs.analysis.figures.<experiment>`` into ``out_dir``; return their paths."""
    names = [n for n in result.figures if only is None or n in only]
    if not names:
        return []  # an experiment with tables only has no figure module
    module = importlib.import_module(f"{__name__}.{experiment}")
    return [save(module.plot(result, n), out_dir, n, pdf=pdf) for n in names]


def caption(experiment: str, name: str) -> str:
    """The one-line caption of figure ``name`` (``CAPTIONS`` of its figure module).

    Raises:
        KeyError: the module gives no caption for ``name``.
    """
    return importlib.import_module(f"{__name__}.{experiment}").CAPTIONS[name]
