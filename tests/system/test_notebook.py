"""docs/quickstart.ipynb: committed without outputs, and run from a fresh kernel (nbclient), so
that it cannot go stale."""

from __future__ import annotations

import time
from pathlib import Path

import pytest

nbformat = pytest.importorskip("nbformat", reason="the test extras: pip install -e '.[test]'")
nbclient = pytest.importorskip("nbclient", reason="the test extras: pip install -e '.[test]'")

from tests.conftest import GL_BACKEND  # noqa: E402

NOTEBOOK = Path(__file__).resolve().parents[2] / "docs" / "quickstart.ipynb"


def test_notebook_is_committed_without_outputs():
    nb = nbformat.read(NOTEBOOK, as_version=4)
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert len(code) >= 6
    for c in code:
        assert c.outputs == [] and c.execution_count is None, c.source[:60]


@pytest.mark.skipif(GL_BACKEND is None, reason="no headless OpenGL (its step 5 renders a frame)")
def test_notebook_runs_from_a_fresh_kernel(tmp_path: Path):
    nb = nbformat.read(NOTEBOOK, as_version=4)
    t0 = time.perf_counter()
    # a cell that raises fails the test with its traceback (CellExecutionError)
    nbclient.NotebookClient(
        nb, timeout=120, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}
    ).execute()
    wall = time.perf_counter() - t0
    images = [
        o
        for c in nb.cells
        if c.cell_type == "code"
        for o in c.outputs
        if "image/png" in o.get("data", {})
    ]
    text = "".join(o.get("text", "") for c in nb.cells for o in c.get("outputs", []))
    # the four figures: two models, the sech^2 fit, the sweep's map, the movie frame
    assert len(images) == 4, [c.source[:40] for c in nb.cells if c.cell_type == "code"]
    assert "relative difference of theta" in text and "W =" in text
    # measured: 14-23 s on 2 busy cores (kernel start and numba's first compile included)
    assert wall < 60, wall
