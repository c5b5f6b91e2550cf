"""Fig. S8: the linear dispersion of the chain (S29)-(S33), both variants: the two bands, and
the lower band's group and phase velocities (in units of a sqrt(k/m), erratum E5)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from evs.analysis.experiments.result import Result as _Result
from evs.mjcf_gen.params import Normalized, normalized_preset
from evs.models import dispersion
from evs.models.chain import COMPARED

VARIANTS = COMPARED  # the printed (S8) first, as the paper's figures


@dataclass(frozen=True)
class Bands:
    """One variant on the wavenumber grid: omega / sqrt(k/m) of both bands (n x 2), and the
    lower band's group and phase velocities."""

    omega: np.ndarray
    group_velocity: np.ndarray
    phase_velocity: np.ndarray


@dataclass(frozen=True)
class Result(_Result):
    """The wavenumbers mu (rad per square) and each variant's :class:`Bands`."""

    figures = ("figS8_dispersion",)

    mu: np.ndarray
    variants: dict[str, Bands]


def compute(norm: Normalized | None = None, n: int = 400) -> Result:
    """(S33) on n wavenumbers from 0 to pi, at the paper's parameters unless ``norm``."""
    norm = norm or normalized_preset("prl2017")
    mu = np.linspace(0, np.pi, n)
    return Result(
        mu,
        {
            v: Bands(
                dispersion.bands(mu, norm, v),
                dispersion.group_velocity(mu, norm, v)[:, 0],
                dispersion.phase_velocity(mu, norm, v)[:, 0],
            )
            for v in VARIANTS
        },
    )
