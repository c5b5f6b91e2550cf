"""The edge zone (analysis/experiments/edge_zone.py): the 2D lattice's bands, the Rayleigh
speed, the depth of a map, and the experiment's numbers."""

from __future__ import annotations

import functools
import itertools
import math

import numpy as np
import pytest

from evs.analysis.experiments import edge_zone
from evs.models import dispersion
from evs.models.runs import load_scene

from . import docs_blocks


@functools.cache
def result() -> edge_zone.Result:
    return edge_zone.compute()  # ~6 s on 2 cores from an empty cache


def test_lattice_bands_long_wave_speeds():
    """The 2D lattice's longitudinal long-wave speed is the chain's (S33) long-wave speed
    (measured: 1.7e-9 relative; the Hessian's central differences err ~1e-12 and the slope at
    q a = 1e-3 by O(q^2) ~ 1e-7), equal along x and y (C4) and along (1, 1)."""
    sc = load_scene("sample_6x40")
    b = edge_zone.bands(sc, nq=21)
    chain = dispersion.longwave_speed(sc.params.normalized(), "energy")
    assert b.c_L == pytest.approx(chain, rel=3e-6)
    assert b.c_L_x == pytest.approx(b.c_L, rel=3e-6)
    assert b.c_T_x == pytest.approx(b.c_T, rel=3e-6)
    assert b.c_L_diagonal == pytest.approx(b.c_L, rel=3e-6)  # measured 2e-10
    assert b.c_T == pytest.approx(0.70711, rel=3e-5)  # measured 0.7071068
    assert b.c_T < b.c_L < b.cg_max_y


def test_lattice_bands_two_zero_modes_and_period():
    """At q = 0 the 12 bands have two rigid translations (omega ~ 1e-4 of sqrt(k/m) from the
    differences' noise, measured) and the 2 x 2 cell's D(q) has period pi per a."""
    sc = load_scene("sample_6x40")
    w = dispersion.lattice_bands(sc, [0.0, math.pi, 0.3], [0.0, 0.0, 0.2])
    assert (w[0, :2] < 1e-3).all() and w[0, 2] > 1.0
    np.testing.assert_allclose(w[1], w[0], atol=1e-3)
    np.testing.assert_allclose(
        dispersion.lattice_bands(sc, 0.3 + math.pi, 0.2 - math.pi)[0], w[2], rtol=1e-9
    )


def test_rayleigh_speed_of_an_isotropic_solid():
    """lambda = mu (Poisson 1/4): c_R = 0.91940 c_T (the textbook root)."""
    c = edge_zone.rayleigh(math.sqrt(3.0), 1.0, math.sqrt(3.0))
    assert c == pytest.approx(0.919402, rel=1e-5)


def test_depth_of_an_exponential_profile():
    """D_i = 0.4 exp(-i / 3): the 5% crossing at i = 3 ln 8 rows from the edge row's centre,
    exact for log-linear interpolation."""
    rows = np.arange(30)
    D = 0.4 * np.exp(-rows / 3.0)[None, :]
    assert edge_zone.depth(D)[0] == pytest.approx(3 * math.log(8) + 0.5, rel=1e-12)
    assert edge_zone.depth(D * 0.1)[0] == 0.0


def test_edge_zone_growth_and_edge_hump():
    """The full experiment (64 x 80 rows and columns, ~6 s). Measured: growth 1.65 rows/ms at
    5% (16.5 m/s), 1.58 at 1% amplitude, 1.09 for (3.11 mm, 524 mm/s); RK4 at T_rec/8 errs
    ~1e-6 of the pulse, so these change in the third digit only with the fit window. The
    tolerances (0.05 rows/ms) are 10x the spread between the full and 1% cases' hump speed
    relation below."""
    r = result()
    g = [c.growth_rows_per_ms[edge_zone.TARGET] for c in r.cases]
    assert g[0] == pytest.approx(1.65, abs=0.05)
    assert g[2] == pytest.approx(1.58, abs=0.05)
    assert g[1] == pytest.approx(1.09, abs=0.05)
    assert r.growth_m_s == pytest.approx(g[0] * r.a_mm)
    # below the transverse wave speed at every level, approaching it as the level falls
    for c in r.cases:
        levels = sorted(c.growth_rows_per_ms)
        rates = [c.growth_rows_per_ms[lv] for lv in levels]
        assert all(x > y for x, y in itertools.pairwise(rates))
        assert rates[0] * r.a_mm < r.predicted_m_s
    # the edge hump falls behind the pulse: no steady wake; at 1% it runs at c_R within 5%
    # (measured 13.7 against 14.1 m/s, 3%)
    lin = r.cases[2]
    assert lin.hump_m_s == pytest.approx(r.bands.c_R * r.unit_m_s, rel=0.06)
    assert lin.bulk_m_s > 1.5 * lin.hump_m_s
    k = [int(np.argmin(np.abs(lin.t_ms - t))) for t in (10.0, 22.0)]
    assert lin.bulk_col[k[1]] - lin.hump_col[k[1]] > lin.bulk_col[k[0]] - lin.hump_col[k[0]] + 8


def test_edge_zone_docs_block():
    assert docs_blocks.block("edge_zone") == result().markdown()


def test_edge_zone_json():
    j = result().to_json()
    assert {"growth_rows_per_ms", "growth_m_s", "predicted_m_s", "depth"} <= set(j)
    assert len(j["depth"]["t_ms"]) == len(j["depth"]["rows"])
