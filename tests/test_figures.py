"""Figures draw from small trajectories and carry the expected labels."""

from __future__ import annotations

import numpy as np

from analysis import crosscheck, figures
from models.trajectory import Trajectory


def _traj(rows: int, cols: int = 24, nt: int = 61) -> Trajectory:
    t = np.linspace(0, 20e-3, nt)
    j = np.arange(cols)
    u = 4e-3 * 0.5 * (1 + np.tanh((t[:, None] * 2e3 - j[None, :]) / 2.0))
    u = np.repeat(u[:, None, :], rows, axis=1)
    return Trajectory(t=t, u=u, v=0.1 * u, theta=0.01 * u / 4e-3)


def test_e6_figure(tmp_path):
    res = crosscheck.E6Result(full=_traj(6), noy=_traj(6), chain=_traj(2), table=[])
    fig = figures.plot_e6(res)
    labels = [(ax.get_xlabel(), ax.get_ylabel()) for ax in fig.axes]
    assert labels == [
        ("square j (row 3)", "u_j (mm)"),
        ("t (ms)", "u_j (mm)"),
        ("square j", "v_j (mm)"),
    ]
    assert all(ax.get_legend() is not None for ax in fig.axes)
    path = figures.save(fig, tmp_path, "e6")
    assert path.stat().st_size > 10_000


def test_unknown_figure_lists_valid_ones(tmp_path):
    import pytest

    with pytest.raises(ValueError, match="unknown figure 'fig9': allowed all, e6"):
        figures.make("fig9", tmp_path)
