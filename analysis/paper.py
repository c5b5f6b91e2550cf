"""The paper's printed values, with their sources and the tolerances this project holds.

The values live in ``paper_values.toml`` beside this module: each with its unit, where the
paper prints it and the tolerance this project holds (its comments name the reference notes
of the team that wrote it; the project's own notes are ``docs/physics.md``).
``tests/analysis/test_paper_values.py`` checks the lookups (and, where the team's reference checkout
sits beside the repository, that this copy is unchanged from it).
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

from evs.mjcf_gen.params import Params
from evs.models.dispersion import k_from_group_velocity

PAPER_VALUES = Path(__file__).with_name("paper_values.toml")
TRACKED_ROW = 2  # 0-based: the paper tracks row 3 of six (p. 2, Fig. 1)


@dataclass(frozen=True)
class PaperValue:
    """One printed value: ``value`` in ``unit``, from ``source``, with the project's tolerance."""

    key: str
    value: Any
    unit: str
    source: str
    rtol: float | None = None
    atol: float | None = None

    def tolerance(self) -> float:
        """Absolute tolerance implied by rtol/atol (for scalar values)."""
        tol = 0.0
        if self.rtol is not None:
            tol = max(tol, self.rtol * abs(self.value))
        if self.atol is not None:
            tol = max(tol, self.atol)
        return tol

    def deviation(self, ours: float) -> float:
        """Relative deviation if an rtol is given, else absolute."""
        if self.rtol is not None:
            return (ours - self.value) / self.value
        return ours - self.value

    def agrees(self, ours: float) -> bool:
        return math.isfinite(ours) and abs(ours - self.value) <= self.tolerance()


@cache
def _table() -> dict[str, dict[str, Any]]:
    with open(PAPER_VALUES, "rb") as fh:
        return tomllib.load(fh)


def paper_value(dotted: str) -> PaperValue:
    """The value ``section.key``, e.g. ``paper_value("continuum.c_A005")``."""
    section, _, key = dotted.partition(".")
    table = _table()
    try:
        entry = table[section][key]
    except KeyError:
        raise KeyError(f"{dotted!r} is not in {PAPER_VALUES.name}") from None
    return PaperValue(
        key=dotted,
        value=entry["value"],
        unit=entry.get("unit", ""),
        source=entry.get("source", ""),
        rtol=entry.get("rtol"),
        atol=entry.get("atol"),
    )


def all_keys() -> list[str]:
    """Every ``section.key`` in the table."""
    return [f"{s}.{k}" for s, entries in _table().items() for k in entries]


def k_from_s34(cg_max: float, params: Params) -> float:
    """k (N/m) from (S34) at the experiment's measured group velocity (29 m/s) and the
    lower band's c_g^max (units of a sqrt(k/m)) of one variant; m and l from ``params``."""
    speed = float(paper_value("dispersion.cg_experiment").value)
    return k_from_group_velocity(cg_max, speed=speed, m=params.m, l=params.l)
