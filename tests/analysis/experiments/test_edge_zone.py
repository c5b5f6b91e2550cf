"""The edge zone (analysis/experiments/edge_zone.py): the 2D lattice's bands, the Rayleigh
speed, the depth of a map, and the experiment's numbers."""

from __future__ import annotations

import functools
import itertools
import math

import numpy as np
import pytest

from evs.analysis.experiments import edge_zone
from evs.models import dispersion, lattice_bands
from evs.models.runs import load_scene
from tests import docs_blocks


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
    w = lattice_bands.lattice_bands(sc, [0.0, math.pi, 0.3], [0.0, 0.0, 0.2])
    assert (w[0, :2] < 1e-3).all() and w[0, 2] > 1.0
    np.testing.assert_allclose(w[1], w[0], atol=1e-3)
    np.testing.assert_allclose(
        lattice_bands.lattice_bands(sc, 0.3 + math.pi, 0.2 - math.pi)[0], w[2], rtol=1e-9
    )


def test_lattice_bands_with_y_held_contain_the_chain_bands():
    """With y held, the 2D lattice's bands at q = (mu, 0) contain the chain's (S33) bands
    (energy variant) at mu and pi - mu (the 2 x 2 cell folds them): an independent formula
    against the Hessian of the lattice ODE's forces. Measured: 9e-11 at most (central
    differences, O(h^2)); tolerance 2e-9 (~20x)."""
    sc = load_scene("sample_6x40")
    norm = sc.params.normalized()
    cell = lattice_bands.lattice_cell(sc)
    for mu in (0.3, 0.8, 1.2):
        w = lattice_bands.lattice_bands(sc, mu, 0.0, cell=cell, hold_y=True)[0]
        chain = np.concatenate(
            [
                dispersion.bands(mu, norm, "energy")[0],
                dispersion.bands(np.pi - mu, norm, "energy")[0],
            ]
        )
        assert len(w) == 8
        for x in chain:
            assert np.abs(w - x).min() < 2e-9
    # with y free they are not the chain's: y couples at q_y = 0 (E6); measured 0.060 here
    w = lattice_bands.lattice_bands(sc, 0.8, 0.0, cell=cell)[0]
    assert np.abs(w - dispersion.bands(0.8, norm, "energy")[0, 1]).min() > 1e-2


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
    """The full experiment (64 x 80 squares, ~6 s). Measured growth at 5%: 1.646154 rows/ms
    (16.5 m/s) for (4.10 mm, 1166 mm/s), 1.581986 at 1% amplitude, 1.085562 for (3.11 mm,
    524 mm/s). RK4 at T_rec/16 instead of T_rec/8 (and the chain at tighter tolerances) moves
    them by at most 1.3e-6 rows/ms: tolerance 3e-5 (~20x)."""
    r = result()
    g = [c.growth_rows_per_ms[edge_zone.TARGET] for c in r.cases]
    assert g == pytest.approx([1.646154, 1.085562, 1.581986], abs=3e-5)
    assert r.growth_m_s == pytest.approx(g[0] * r.a_mm)
    assert r.a_mm == pytest.approx(10.0002, abs=1e-4)
    # below the transverse wave speed at every level, rising as the level falls
    for c in r.cases:
        rates = [c.growth_rows_per_ms[lv] for lv in sorted(c.growth_rows_per_ms)]
        assert all(x > y for x, y in itertools.pairwise(rates))
        assert rates[0] * r.a_mm < r.predicted_m_s


def test_edge_hump_falls_behind_the_pulse():
    """The edge row's lateral hump: measured 12.48 (full) and 13.69 m/s (1%), the bulk pulse
    24.19 and 24.36 m/s. The hump's column is the edge row's argmax (whole columns): a one-column
    shift at either end of the 10 ms fit moves the slope by up to ~1 m/s; here the timestep's
    effect is 0 (the same columns at T_rec/16). Tolerance 0.05 m/s guards the columns found;
    docs/results.md states the 1% hump within 3% of c_R (measured 2.8%)."""
    r = result()
    full, lin = r.cases[0], r.cases[2]
    assert full.hump_m_s == pytest.approx(12.484, abs=0.05)
    assert lin.hump_m_s == pytest.approx(13.694, abs=0.05)
    assert lin.bulk_m_s == pytest.approx(24.363, abs=0.05)
    assert abs(lin.hump_m_s / (r.bands.c_R * r.unit_m_s) - 1) < 0.03
    k = [int(np.argmin(np.abs(lin.t_ms - t))) for t in (10.0, 22.0)]
    assert lin.bulk_col[k[1]] - lin.hump_col[k[1]] > lin.bulk_col[k[0]] - lin.hump_col[k[0]] + 8


def test_edge_zone_figure(tmp_path):
    from evs.analysis.figures import edge_zone as fig_module
    from evs.analysis.figures.style import save

    fig = fig_module.plot(result())
    assert all(ax.get_xlabel() and ax.get_ylabel() and ax.get_title() for ax in fig.axes[:4])
    assert save(fig, tmp_path, "edge_zone").stat().st_size > 10_000
    with pytest.raises(ValueError, match="allowed edge_zone"):
        fig_module.plot(result(), "nope")


def test_edge_zone_docs_block():
    assert docs_blocks.block("edge_zone") == result().markdown()


def test_edge_zone_json():
    j = result().to_json()
    assert {"growth_rows_per_ms", "growth_m_s", "predicted_m_s", "depth"} <= set(j)
    assert len(j["depth"]["t_ms"]) == len(j["depth"]["rows"])
