"""The generated tables of the README and docs/ are the ones the code computes now (wherever
they are: :mod:`tests.docs_blocks`), and the README's examples run."""

from __future__ import annotations

import pytest

from evs.analysis.experiments.paper_values import markdown, paper_rows
from tests.docs_blocks import ROOT, block, documents

README = ROOT / "README.md"
CLI_MD = ROOT / "docs" / "cli.md"


def test_readme_value_table_is_current():
    table = block("values")
    assert table == markdown(paper_rows()), "the table is stale: paste `markdown(paper_rows())`"


def test_report_changes_when_a_parameter_changes(monkeypatch):
    """The report is computed: change K in the normalised preset and the table changes."""
    from evs.analysis.experiments import paper_values as compare
    from evs.mjcf_gen.params import Normalized

    before = markdown(paper_rows())
    monkeypatch.setattr(compare, "normalized_preset", lambda name: Normalized(0.4363, 0.08, 1.7))
    after = markdown(paper_rows())
    assert before != after


@pytest.mark.slow
def test_readme_crosscheck_table_is_current():
    from evs.analysis.experiments import crosscheck

    assert block("crosscheck") == crosscheck.markdown(crosscheck.crosschecks())


@pytest.mark.slow
def test_readme_e6_table_is_current():
    from evs.analysis.experiments import e6

    assert block("e6") == e6.motion().markdown()


@pytest.mark.slow
def test_reproduce_writes_everything(tmp_path, monkeypatch):
    """`evs reproduce` end to end: the report, every figure, the movies (a few minutes)."""
    from evs.analysis.cli import main
    from evs.analysis.experiments import EXPERIMENTS

    monkeypatch.setenv("EVS_CACHE", str(tmp_path / "cache"))
    assert main(["reproduce", "--out", str(tmp_path / "out"), "--quiet"]) == 0
    out = tmp_path / "out"
    report = (out / "report.md").read_text()
    assert (
        "| quantity | paper | ours | variant/model | deviation | tolerance | pass? | expected? "
        "| command |" in report
    )
    # the slow experiments (Fig. 4 at scale) are drawn only from the cache; the maps are computed
    fast = [f for e in EXPERIMENTS.values() if not e.slow for f in e.figures]
    assert sorted(p.stem for p in out.glob("*.png")) == sorted(fast)
    for e in EXPERIMENTS.values():
        assert f"## {e.title}" in report or e.slow, e.name
    skipped = [e.how for e in EXPERIMENTS.values() if e.slow]
    assert "skipped (not in the cache): " in report and all(h in report for h in skipped)
    assert (out / "impact_4p10mm.mp4").stat().st_size > 10_000
    assert (out / "soliton_chain.mp4").stat().st_size > 10_000
    assert (out / "collision_6x40.mp4").stat().st_size > 10_000


def test_python_blocks_run(tmp_path, monkeypatch):
    """Every ```python block of the README runs, in order, from a fresh directory."""
    import re

    blocks = re.findall(r"```python\n(.*?)```", README.read_text(encoding="utf-8"), re.S)
    assert len(blocks) >= 2
    monkeypatch.chdir(tmp_path)
    namespace: dict = {}
    for code in blocks:
        exec(compile(code, "README.md", "exec"), namespace)
    assert (tmp_path / "out" / "api_sweep" / "results.csv").is_file()
    assert namespace["res"].ok == 6


def test_report_explains_every_miss_but_the_real_ones():
    """The report's "expected?" column: every row outside its tolerance has a reason, and none
    is left unexplained (a new miss fails here; so does a reason on a row that passes)."""
    from evs.analysis.experiments.paper_values import paper_rows, report_rows

    rows = report_rows(paper_rows())
    misses = [d for d in rows if not d["pass"]]
    assert all(d["expected"] for d in misses)
    real = {(d["quantity"], d["variant"]) for d in misses if d["expected"].startswith("no")}
    assert real == set()
    assert not [d for d in rows if d["pass"] and d["expected"]]


def test_report_says_how_many_values_pass():
    """The paper-values section opens with its count: 28 lines, 18 within tolerance, 10 expected
    misses, 0 unexplained (a new value, pass or miss, changes it)."""
    from evs.analysis.experiments import paper_values

    res = paper_values.compute()
    assert res.summary() == {"lines": 28, "within": 18, "expected": 10, "unexplained": 0}
    assert res.section().startswith(
        "28 lines (a value and a column each): 18 within tolerance, 10 expected misses, "
        "0 unexplained."
    )


def test_readme_pairings_table_is_current():
    from evs.analysis.experiments import pairings

    assert block("pairings") == pairings.compute().markdown()


def test_readme_inertia_table_is_current():
    from evs.analysis.experiments import e7_inertia

    assert block("inertia") == e7_inertia.compute().markdown()


def test_readme_movie_frame_size_is_the_default():
    """The documents' default frame size of the 6x40 sample is what `evs movie` renders (it
    once said 960x276 when the frames were 960x300)."""
    import re

    from evs.analysis.movie import MovieSettings
    from evs.models.runs import load_scene

    text = "".join(p.read_text(encoding="utf-8") for p in documents())
    found = re.findall(r"(\d+)×(\d+) for the 6×40 sample", text)
    assert found, "the documents no longer state the 6x40 sample's default frame size"
    s = MovieSettings()
    for w, h in found:
        assert (int(w), int(h)) == (s.width, s.frame_height(load_scene("sample_6x40")))


def test_failure_table_names_tests_that_exist():
    """Every `file.py::test_name` in docs/cli.md's table of failure classes is a test there."""
    import ast
    import re

    text = CLI_MD.read_text(encoding="utf-8")
    table = text[text.index("## Bad input and failures") :].split("\n## ")[0]
    rows = [r for r in table.splitlines() if r.startswith("| ") and "::" in r]
    assert len(rows) >= 15
    tests_dir = ROOT / "tests"
    for row in rows:
        cells = row.split(" | ")
        assert re.fullmatch(r"[0-9]+(, [0-9]+)?|[0-9]+; [0-9]+|—", cells[2]), row  # an exit code
        for file, name in re.findall(r"`(test_\w+\.py)::(test_\w+)`", cells[3]):
            tree = ast.parse((tests_dir / file).read_text(encoding="utf-8"))
            names = {n.name for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)}
            assert name in names, f"docs/cli.md failure table: {file}::{name} does not exist"
