"""Every figure draws from small data, writes a non-empty image, and carries its axes labels."""

from __future__ import annotations

import numpy as np
import pytest

from evs.analysis import discrete_soliton, profiles
from evs.analysis.experiments import legacy as experiments
from evs.analysis.figures import legacy as figures
from evs.mjcf_gen.params import normalized_preset, preset
from evs.models.trajectory import Trajectory


def _traj(rows: int, cols: int = 24, nt: int = 61) -> Trajectory:
    t = np.linspace(0, 20e-3, nt)
    j = np.arange(cols)
    u = 4e-3 * 0.5 * (1 + np.tanh((t[:, None] * 2e3 - j[None, :]) / 2.0))
    u = np.repeat(u[:, None, :], rows, axis=1)
    return Trajectory(t=t, u=u, v=0.1 * u, theta=0.01 * u / 4e-3)


def _labels(fig):
    return [(ax.get_xlabel(), ax.get_ylabel()) for ax in fig.axes if ax.get_visible()]


def _written(fig, tmp_path, name):
    path = figures.save(fig, tmp_path, name)
    assert path.stat().st_size > 10_000
    return path


def test_fig1(tmp_path):
    fig = figures.plot_fig1({(3.11, 524.0): _traj(6), (4.10, 1166.0): _traj(6)})
    labels = _labels(fig)
    assert ("square j (row 3)", "t (ms)") in labels and ("square j (row 3)", "u_j (mm)") in labels
    assert sum(ax.get_legend() is not None for ax in fig.axes) == 2
    _written(fig, tmp_path, "fig1")


def test_fig2(tmp_path):
    runs = {k: _traj(6) for k in experiments.FIG2_IMPACTS}
    chain = {k: _traj(2) for k in experiments.FIG2_IMPACTS}
    fig = figures.plot_fig2(runs, chain, _traj(6))
    assert _labels(fig) == [("square j (row 3)", "u_j (mm)")] * 2
    assert all(ax.get_legend() is not None for ax in fig.axes)
    _written(fig, tmp_path, "fig2")


def test_fig3a(tmp_path):
    norm = normalized_preset()
    runs = {v: discrete_soliton.run(0.05, norm, v, n=70) for v in ("printed", "energy")}
    fig = figures.plot_fig3a(runs)
    labels = _labels(fig)
    assert ("X (squares)", "U = u / a") in labels and ("", "θ (rad)") in labels
    legend = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert any("c = " in t and "W = " in t for t in legend)
    _written(fig, tmp_path, "fig3a")


def test_contours_mask_no_soliton(tmp_path):
    _, _, c, W, ok = experiments.contour_data("theta0", n=40)
    assert (~ok).any() and ok.any() and np.isnan(c[~ok]).all() and np.isnan(W[~ok]).all()
    panels = [("theta0", "c", "c"), ("K", "W", "W"), ("alpha", "W", "W")]
    maps = {p[0]: experiments.contour_data(p[0], n=30) for p in panels}
    fig = figures.plot_contours(panels, maps)
    assert _labels(fig)[0] == ("A (rad)", "θ0 (deg)")
    assert any(t.get_text() == "no soliton" for ax in fig.axes for t in ax.texts)
    _written(fig, tmp_path, "contours")


def test_fig4(tmp_path):
    sq = 6
    markers = {
        m: {
            (u, 500.0): (np.linspace(0.1, 0.3, sq) * u, np.linspace(0.01, 0.05, sq))
            for u in (2.0, 3.0)
        }
        for m in ("chain", "engine")
    }
    fig = figures.plot_fig4(markers)  # more of Fig. 4 in tests/test_fig4.py
    assert _labels(fig)[0] == ("U^max = max(u) / a", "V^max = max(du/dt) / (a sqrt(k/m))")
    _written(fig, tmp_path, "fig4")


def test_figS7(tmp_path):
    X = np.linspace(10, 60, 20)
    tr = profiles.PulseTrack(
        t=X, amplitude=0.05 + 0 * X, centre=X, width=6 + 0 * X, c=0.8, t_end=60.0
    )
    fig = figures.plot_figS7({"a": tr, "b": tr})
    assert _labels(fig)[0] == ("pulse centre X_c (squares)", "|A'(X_c)| / |A'| at first fit")
    assert experiments.s7_drift(tr)["amplitude_change"] == 0.0
    _written(fig, tmp_path, "s7")


def test_figS8_and_S9(tmp_path):
    fig = figures.plot_figS8()
    assert _labels(fig) == [
        ("wavenumber μ (rad per square)", "ω / sqrt(k/m)"),
        ("wavenumber μ (rad per square)", "velocity / (a sqrt(k/m))"),
    ]
    _written(fig, tmp_path, "s8")
    th = np.linspace(0.02, 0.1, 20)
    from evs.models.statics import force_strain

    F, eps = force_strain(th, preset())
    data = experiments.Compression(preset(), th, F, eps, np.ones(20, bool))
    fig = figures.plot_figS9(data)
    assert _labels(fig) == [("strain ε (S37)", "force F (N)")]
    _written(fig, tmp_path, "s9")


def test_e6_figure(tmp_path):
    res = experiments.E6Result(full=_traj(6), noy=_traj(6), chain=_traj(2), table=[])
    fig = figures.plot_e6(res)
    assert _labels(fig) == [
        ("square j (row 3)", "u_j (mm)"),
        ("t (ms)", "u_j (mm)"),
        ("square j", "v_j (mm)"),
    ]
    _written(fig, tmp_path, "e6")


def test_unknown_figure_lists_valid_ones(tmp_path):
    with pytest.raises(ValueError, match="unknown figure 'fig9': allowed all, fig1, fig2"):
        figures.make("fig9", tmp_path)


def test_pdf_flag(tmp_path):
    path = figures.save(figures.plot_figS8(), tmp_path, "s8", pdf=True)
    assert path.suffix == ".pdf" and path.read_bytes()[:4] == b"%PDF"
