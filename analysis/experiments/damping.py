"""Damping: the paper's "damping reduces the displacement amplitude by less than 10%" (p. 2).

The impact (4.10 mm, 1166 mm/s) on the 6x40 sample without damping (``sample_6x40``) and with
the hinges' viscous damping of ``sample_6x40_damped`` (c in N m s/rad: this project's choice,
the paper gives none): the maxima U^max and V^max of the incoming pulse in row 3
(:func:`evs.analysis.metrics.maxima`), engine, recorded at
:data:`~evs.analysis.procedures.impacts.FINE_HZ` (cached).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from evs.analysis import cache
from evs.analysis.experiments.result import Result as _Result
from evs.analysis.metrics import maxima
from evs.analysis.paper import TRACKED_ROW, paper_value
from evs.analysis.procedures.impacts import FINE_HZ
from evs.models.runs import load_scene

SQUARES = (5, 10, 20)
SCENES = ("sample_6x40", "sample_6x40_damped")  # without, with damping


@dataclass(frozen=True)
class Result(_Result):
    """U^max and V^max of the incoming pulse in row 3 at ``squares``, without and with the
    hinges' damping of ``sample_6x40_damped`` (``c`` in N m s/rad)."""

    c: float
    squares: tuple[int, ...]
    U_plain: np.ndarray
    U_damped: np.ndarray
    V_plain: np.ndarray
    V_damped: np.ndarray

    @property
    def U_drop(self) -> np.ndarray:
        """1 - U^max(damped) / U^max(plain), per square."""
        return 1 - self.U_damped / self.U_plain

    @property
    def V_drop(self) -> np.ndarray:
        """1 - V^max(damped) / V^max(plain), per square."""
        return 1 - self.V_damped / self.V_plain

    def markdown(self) -> str:
        """The drops per square."""
        lines = [
            "| square (row 3) | U^max drop | V^max drop |",
            "|---|---|---|",
            *(
                f"| {q} | {u:.1%} | {v:.1%} |"
                for q, u, v in zip(self.squares, self.U_drop, self.V_drop, strict=True)
            ),
        ]
        return "\n".join(lines) + "\n"

    def section(self) -> str:
        return (
            f"The paper (p. 2): damping reduces the displacement amplitude by less than "
            f"{paper_value('experiments.damping_effect').value:.0%}. With the hinge damping of "
            f"`sample_6x40_damped`, c = {self.c:g} N m s/rad (this project's choice: the paper "
            "gives no value), the incoming pulse's maxima in row 3 drop by:\n\n" + self.markdown()
        )


def compute(squares: tuple[int, ...] = SQUARES) -> Result:
    """The maxima of the incoming pulse (before the reflection comes back,
    :func:`evs.analysis.metrics.maxima`) at ``squares`` of row 3, with and without damping, for
    the impact (4.10 mm, 1166 mm/s) of the shipped scenes."""
    out = {}
    for name in SCENES:
        scene = load_scene(name, {"run.record_rate_hz": FINE_HZ})
        out[name] = maxima(
            cache.trajectory(scene, "engine"), scene, squares=list(squares), row=TRACKED_ROW
        )
    pl, dm = (out[name] for name in SCENES)

    def col(d, q):
        return np.array([d[f"{q}_max_{sq}"] for sq in squares])

    c = load_scene("sample_6x40_damped").physics.damping
    return Result(c, tuple(squares), col(pl, "U"), col(dm, "U"), col(pl, "V"), col(dm, "V"))
