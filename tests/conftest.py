"""Shared fixtures: the paper's normalised parameters and its printed values."""

from __future__ import annotations

import pytest

from evs.analysis.movie import RenderingUnavailable, select_gl

# MuJoCo reads MUJOCO_GL when it is first imported: choose the headless backend before that.
try:
    GL_BACKEND: str | None = select_gl()
except RenderingUnavailable:
    GL_BACKEND = None

from evs.analysis.paper import paper_value
from evs.mjcf_gen.params import Normalized, normalized_preset


@pytest.fixture
def norm() -> Normalized:
    """(theta0, K, alpha) = (25 deg, 0.073, 1.70), as the paper's normalised results use."""
    return normalized_preset("prl2017")


@pytest.fixture
def pv():
    """``pv("continuum.c_A005")`` -> PaperValue from paper_values.toml."""
    return paper_value
