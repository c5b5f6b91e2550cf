"""An experiment is its two modules and one line of EXPERIMENTS: a new one, written here into a
temporary folder, is run by `evs experiment`, drawn by `evs figure` and put in the report with
no other file changed."""

from __future__ import annotations

import json
import textwrap

import pytest

from evs.analysis import experiments, figures, report
from evs.analysis.cli import main
from evs.analysis.experiments import EXPERIMENTS, Experiment

EXPERIMENT = '''
"""A toy experiment: the squares of 0..n-1."""
from dataclasses import dataclass

import numpy as np

from evs.analysis.experiments.result import Result as _Result


@dataclass(frozen=True)
class Result(_Result):
    figures = ("toy_squares",)
    x: np.ndarray
    y: np.ndarray

    def markdown(self) -> str:
        rows = "".join(f"| {a} | {b} |\\n" for a, b in zip(self.x, self.y))
        return "| x | y |\\n|---|---|\\n" + rows


def compute() -> Result:
    x = np.arange(4)
    return Result(x, x**2)


def cached() -> Result | None:
    return None  # as a slow experiment whose runs are not in the cache
'''

FIGURE = '''
"""The toy experiment's figure."""
import matplotlib.pyplot as plt

from evs.analysis.experiments.toy import Result

CAPTIONS = {"toy_squares": "y = x^2 at four points."}


def plot(result: Result, name: str = "toy_squares"):
    fig, ax = plt.subplots()
    ax.plot(result.x, result.y, "o-", label="y = x^2")
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.legend()
    return fig
'''


@pytest.fixture
def toy(tmp_path, monkeypatch):
    """Register ``toy``: its two modules in a temporary folder, and its line."""
    for package, source in ((experiments, EXPERIMENT), (figures, FIGURE)):
        folder = tmp_path / package.__name__.rsplit(".", 1)[1]
        folder.mkdir()
        (folder / "toy.py").write_text(textwrap.dedent(source))
        monkeypatch.setattr(package, "__path__", [*package.__path__, str(folder)])
    line = {"toy": Experiment("toy", "A toy: y = x^2")}
    monkeypatch.setattr(experiments, "EXPERIMENTS", EXPERIMENTS | line)
    yield experiments.EXPERIMENTS["toy"]
    import sys

    for name in ("evs.analysis.experiments.toy", "evs.analysis.figures.toy"):
        sys.modules.pop(name, None)


def test_a_new_experiment_runs_from_the_command_line(toy, tmp_path, capsys):
    assert main(["experiment", "toy", "--out", str(tmp_path / "out")]) == 0
    assert (
        capsys.readouterr().out
        == "| x | y |\n|---|---|\n| 0 | 0 |\n| 1 | 1 |\n| 2 | 4 |\n| 3 | 9 |\n\n"
    )
    assert main(["experiment", "toy", "--out", str(tmp_path / "out"), "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == {
        "experiment": "toy",
        "result": {"x": [0, 1, 2, 3], "y": [0, 1, 4, 9]},
    }


def test_a_new_experiment_is_drawn_by_evs_figure(toy, tmp_path, capsys):
    assert main(["figure", "toy", "--out", str(tmp_path), "--json"]) == 0
    assert json.loads(capsys.readouterr().out) == {"figures": [str(tmp_path / "toy_squares.png")]}
    assert main(["figure", "toy_squares", "--out", str(tmp_path / "b")]) == 0  # by its file name
    assert capsys.readouterr().out == f"wrote {tmp_path / 'b' / 'toy_squares.png'}\n"


def test_a_new_experiment_is_a_section_of_the_report(toy, tmp_path):
    step = report.Steps()
    text = report.experiment_section(toy, step, tmp_path)
    assert text.startswith("## A toy: y = x^2\n\n| x | y |\n")
    assert (
        "![toy_squares](toy_squares.png)\n\n*y = x^2 at four points.*" in text
        and (tmp_path / "toy_squares.png").exists()
    )
    assert step.ran == ["toy"] and step.skipped == []


def test_a_slow_one_not_in_the_cache_is_skipped_and_named(toy, tmp_path, monkeypatch):
    slow = Experiment("toy", "A toy: y = x^2", minutes=3.0)
    step, out = report.Steps(), tmp_path / "out"
    out.mkdir()
    assert report.experiment_section(slow, step, out) is None
    assert step.skipped == [slow] and list(out.iterdir()) == []
    assert step.summary()[-1] == (
        "skipped (not in the cache): toy: `evs experiment toy --out OUT` (~3 min on 2 cores)"
    )
