"""The project's copy of paper_values.toml is the shared one, and the report reads it."""

from __future__ import annotations

from pathlib import Path

import pytest

from evs.analysis.paper import PAPER_VALUES, all_keys, paper_value

SHARED = Path(__file__).resolve().parents[2] / "shared" / "reference" / "paper_values.toml"


@pytest.mark.skipif(not SHARED.exists(), reason="no shared/ checkout beside the repository")
def test_copy_is_in_sync_with_shared():
    assert PAPER_VALUES.read_bytes() == SHARED.read_bytes()


def test_lookup():
    v = paper_value("continuum.c_A005")
    assert v.rtol is not None and v.source
    assert "dispersion.upper_band_Hz" in all_keys()
    with pytest.raises(KeyError, match="not in"):
        paper_value("continuum.nope")
