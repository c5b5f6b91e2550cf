"""The README's value table is the one `evs reproduce` computes now."""

from __future__ import annotations

from pathlib import Path

import pytest

from analysis.compare import markdown, paper_rows

README = Path(__file__).resolve().parents[1] / "README.md"


def test_readme_value_table_is_current():
    text = README.read_text(encoding="utf-8")
    begin, end = "<!-- values:begin -->\n", "<!-- values:end -->"
    table = text[text.index(begin) + len(begin) : text.index(end)]
    assert table == markdown(paper_rows()), "README table is stale: paste `markdown(paper_rows())`"


def test_report_changes_when_a_parameter_changes(monkeypatch):
    """The report is computed: change K in the normalised preset and the table changes."""
    import analysis.compare as compare
    from mjcf_gen.params import Normalized

    before = markdown(paper_rows())
    monkeypatch.setattr(compare, "normalized_preset", lambda name: Normalized(0.4363, 0.08, 1.7))
    after = markdown(paper_rows())
    assert before != after


def _block(name: str) -> str:
    text = README.read_text(encoding="utf-8")
    begin, end = f"<!-- {name}:begin -->\n", f"<!-- {name}:end -->"
    return text[text.index(begin) + len(begin) : text.index(end)]


@pytest.mark.slow
def test_readme_crosscheck_table_is_current():
    from analysis import crosscheck

    assert _block("crosscheck") == crosscheck.markdown(crosscheck.crosschecks())


@pytest.mark.slow
def test_readme_e6_table_is_current():
    from analysis import crosscheck

    assert _block("e6") == crosscheck.e6_markdown(crosscheck.e6())
