"""Every figure draws from a small Result, writes a non-empty image, and carries its axes
labels; the figure names resolve as `evs figure NAME` takes them."""

from __future__ import annotations

import importlib
import json

import numpy as np
import pytest

from evs.analysis import figures, profiles
from evs.analysis.experiments import (
    EXPERIMENTS,
    fig1,
    fig2,
    fig3_continuum,
    fig3a,
    figS7,
    figS8,
    figS9,
    figure_selection,
    with_figures,
)
from evs.analysis.figures.style import save
from evs.analysis.procedures.impacts import RowHistory
from evs.mjcf_gen.params import normalized_preset, preset


def _row(cols: int = 24, nt: int = 61) -> RowHistory:
    t = np.linspace(0, 20e-3, nt)
    j = np.arange(cols)
    return RowHistory(t, 4e-3 * 0.5 * (1 + np.tanh((t[:, None] * 2e3 - j[None, :]) / 2.0)))


def _plot(experiment: str, result, *name: str):
    """analysis/figures/<experiment>.py's plot."""
    return importlib.import_module(f"evs.analysis.figures.{experiment}").plot(result, *name)


def _labels(fig):
    return [(ax.get_xlabel(), ax.get_ylabel()) for ax in fig.axes if ax.get_visible()]


def _written(fig, tmp_path, name):
    path = save(fig, tmp_path, name)
    assert path.stat().st_size > 10_000
    return path


def test_fig1(tmp_path):
    res = fig1.Result({(3.11, 524.0): _row(), (4.10, 1166.0): _row()}, (7.0, 10.0, 13.0, 16.0))
    fig = _plot("fig1", res)
    labels = _labels(fig)
    assert ("square j (row 3)", "t (ms)") in labels and ("square j (row 3)", "u_j (mm)") in labels
    assert sum(ax.get_legend() is not None for ax in fig.axes) == 2
    _written(fig, tmp_path, "fig1")


def test_fig2(tmp_path):
    runs = {k: _row() for k in fig2.IMPACTS}
    res = fig2.Result(runs, dict(runs), _row(), 9.5, (6.7, 10.0, 13.3))
    fig = _plot("fig2", res)
    assert _labels(fig) == [("square j (row 3)", "u_j (mm)")] * 2
    assert all(ax.get_legend() is not None for ax in fig.axes)
    _written(fig, tmp_path, "fig2")


def test_fig3a(tmp_path):
    res = fig3a.compute(n=70)
    fig = _plot("fig3a", res)
    labels = _labels(fig)
    assert ("X (squares)", "U = u / a") in labels and ("", "θ (rad)") in labels
    legend = [t.get_text() for t in fig.axes[0].get_legend().get_texts()]
    assert any("c = " in t and "W = " in t for t in legend)
    assert [t for t in legend if t.startswith("T = ")] == ["T = 10", "T = 20", "T = 30"]
    # the continuum's curves are in the result: its peak at c T on the fine grid
    p = res.variants["energy"]
    k = int(np.argmax(p.theta_continuum[0]))
    assert abs(p.X_fine[k] - p.c_continuum * p.times[0]) < 2 * (p.X_fine[1] - p.X_fine[0])
    assert res.markdown().count("\n") == 4  # header, rule, two variants
    _written(fig, tmp_path, "fig3a")


def test_contours_mask_no_soliton(tmp_path):
    m = fig3_continuum.contour_data("theta0", n=40)
    assert np.isnan(m.c[~m.exists]).all() and np.isfinite(m.c[m.exists]).all()
    assert (~m.exists).any() and m.exists.any()
    res = fig3_continuum.compute(n=30)
    for name in res.figures:
        fig = _plot("fig3_continuum", res, name)
        assert len([ax for ax in fig.axes if ax.get_visible()]) >= 2 * len(res.panels[name])
        _written(fig, tmp_path, name)


def test_figS7(tmp_path):
    X = np.linspace(10, 60, 20)
    tr = profiles.PulseTrack(
        t=X, amplitude=0.05 + 0 * X, centre=X, width=6 + 0 * X, c=0.8, t_end=60.0
    )
    res = figS7.Result({"a": tr, "b": tr})
    fig = _plot("figS7", res)
    assert _labels(fig)[0] == ("pulse centre X_c (squares)", "|A'(X_c)| / |A'| at first fit")
    assert figS7.drift(tr)["amplitude_change"] == 0.0
    assert "| a | 50.0 | +0.0% | +0.0% |" in res.markdown()
    _written(fig, tmp_path, "s7")


def test_figS8_and_S9(tmp_path):
    fig = _plot("figS8", figS8.compute(normalized_preset(), n=50))
    assert _labels(fig) == [
        ("wavenumber μ (rad per square)", "ω / sqrt(k/m)"),
        ("wavenumber μ (rad per square)", "velocity / (a sqrt(k/m))"),
    ]
    _written(fig, tmp_path, "s8")
    th = np.linspace(0.02, 0.1, 20)
    from evs.models.statics import force_strain

    F, eps = force_strain(th, preset())
    res = figS9.result(preset(), th, F, eps, np.ones(20, bool))
    assert res.eps_s37[0] == 0 and res.F_s36[0] == 0  # (S36)-(S37) from the unloaded state
    fig = _plot("figS9", res)
    assert _labels(fig) == [("strain ε (S37)", "force F (N)")]
    _written(fig, tmp_path, "s9")


def test_figure_names_resolve():
    """`evs figure NAME` takes all, an experiment or one of its figures; anything else is one
    line naming both kinds."""
    assert [(e.name, f) for e, f in figure_selection("fig3_continuum")] == [
        ("fig3_continuum", ("fig3bcd_contours", "figS5_contours"))
    ]
    assert [(e.name, f) for e, f in figure_selection("figS5_contours")] == [
        ("fig3_continuum", ("figS5_contours",))
    ]
    every = figure_selection("all")
    assert {e.name for e, _ in every} == {n for n, e in EXPERIMENTS.items() if e.figures}
    with pytest.raises(ValueError, match=r"unknown figure 'fig9': allowed all, an experiment "):
        figure_selection("fig9")


def test_draw_only_the_figures_asked(tmp_path):
    res = fig3_continuum.compute(n=20)
    paths = figures.draw("fig3_continuum", res, tmp_path, only=("figS5_contours",))
    assert [p.name for p in paths] == ["figS5_contours.png"]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["figS5_contours.png"]


def test_results_turn_into_json():
    """A Result's JSON is plain: arrays as lists, NaN as null, tuple keys as text."""
    res = fig3_continuum.compute(n=8)
    text = json.dumps(res.to_json(), allow_nan=False)
    back = json.loads(text)
    assert back["variant"] == "printed" and len(back["maps"]["K"]["c"]) == 8
    assert None in back["maps"]["theta0"]["c"][-1]  # NaN where no soliton exists
    row = fig1.Result({(3.11, 524.0): _row(4, 3)}, (7.0,)).to_json()
    assert list(row["runs"]) == ["3.11, 524"] and len(row["runs"]["3.11, 524"]["u"]) == 3


def test_pdf_flag(tmp_path):
    path = save(_plot("figS8", figS8.compute(n=20)), tmp_path, "s8", pdf=True)
    assert path.suffix == ".pdf" and path.read_bytes()[:4] == b"%PDF"


def test_every_figure_has_a_one_line_caption():
    """The report puts a caption under each figure: its figure module's CAPTIONS."""
    for name, figs in with_figures().items():
        for fig in figs:
            text = figures.caption(name, fig)
            assert text.endswith(".") and "\n" not in text and 20 < len(text) < 300, (name, fig)
