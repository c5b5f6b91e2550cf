"""The paper values (the project's own ``analysis/paper_values.toml``, the reference) and the
report's lookups of them."""

from __future__ import annotations

import pytest

from evs.analysis.paper import all_keys, paper_value


def test_lookup():
    v = paper_value("continuum.c_A005")
    assert v.rtol is not None and v.source
    assert "dispersion.upper_band_Hz" in all_keys()
    with pytest.raises(KeyError, match="not in"):
        paper_value("continuum.nope")
