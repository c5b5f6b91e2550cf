"""The k that the strip implies (analysis/experiments/refit_k.py): the arrival measurement on a
known front, and the experiment's numbers."""

from __future__ import annotations

import functools
from types import SimpleNamespace

import numpy as np
import pytest

from evs.analysis.experiments import refit_k
from tests import docs_blocks


@functools.cache
def result() -> refit_k.Result:
    return refit_k.compute()  # ~14 s on 2 cores from an empty cache (slow tests)


def front(c: float, a: float = 0.01) -> SimpleNamespace:
    """A smooth front u_j(t) = tanh((t - x_j / c) / 1 ms) + 1 on a record grid of 30 kHz."""
    t = np.arange(0, 0.03, 1 / 30000)
    x = np.arange(40) * a
    u = 1.0 + np.tanh((t[:, None] - 2e-3 - x[None, :] / c) / 1e-3)
    return SimpleNamespace(t=t, u=u[:, None, :])


def test_fastest_signal_of_a_known_front():
    """Every level of a rigidly moving front arrives at its speed (linear interpolation
    between records: measured 2e-6 relative)."""
    for frac in (0.01, 0.05, 0.5):
        assert refit_k.fastest_signal(front(21.0), 0, 0.01, frac) == pytest.approx(21.0, rel=5e-5)


def test_fastest_signal_refuses_a_level_never_reached():
    with pytest.raises(ValueError, match="fraction = 2"):
        refit_k.fastest_signal(front(21.0), 0, 0.01, 2.0)


def test_strip_fastest_signal_one_run():
    """The measurement itself on one run (~1 s, in the default suite): the strip at the paper's
    k, the first input, 0.708954 a sqrt(k/m) (tolerance as in test_refit_k_numbers); the
    chain's 0.789752."""
    label, u, v = refit_k.inputs()[0]
    assert label.startswith("impact (4.1 mm, 1166 mm/s)")
    sc = refit_k.scene("sample_6x40", u, v)
    unit = sc.params.a * (sc.params.k / sc.params.m) ** 0.5
    assert refit_k.strip_speed(u, v) / unit == pytest.approx(0.708954, rel=2e-6)
    assert refit_k.chain_speed(u, v) / unit == pytest.approx(0.789752, rel=2e-6)


@pytest.mark.slow
def test_refit_k_numbers():
    """Measured: strip 0.708954, chain 0.789752 a sqrt(k/m) (21.49, 23.94 m/s). The strip's
    RK4 at T_rec/2 against T_rec/4 moves its speed by 5e-8 relative, the chain's solve_ivp at
    tighter tolerances by 1e-10: tolerances 2e-6 (~40x). k_strip = 1.9005 k (k_theta scaled):
    the secant stops within 1e-4 of 29 m/s and d log k / d log v = 2.1 there, so k is known to
    ~2e-4 (tolerance 2e-3); 1.4671 k for the chain measured alike (from the measured speed,
    tolerance 1e-5)."""
    r = result()
    assert r.fastest_signal_strip == pytest.approx(0.708954, rel=2e-6)
    assert r.fastest_signal_chain == pytest.approx(0.789752, rel=2e-6)
    assert r.ratio == pytest.approx(1.9005, rel=2e-3)
    # k_theta held: the speed peaks at 26.4 m/s (k = 4 k_paper) and first reaches 29 m/s at
    # 18.647 k_paper (two secant starts agree to 2e-4; tolerance 3e-3)
    assert r.k_strip_k_only_N_m / r.k_paper_N_m == pytest.approx(18.647, rel=3e-3)
    below = [v for x, v in zip(r.held_scan, r.held_scan_m_s, strict=True) if x <= 12]
    assert max(below) == pytest.approx(26.37, abs=0.05) and max(below) < r.target_m_s
    assert r.k_chain_N_m / r.k_paper_N_m == pytest.approx(1.46715, rel=1e-5)
    assert r.check_m_s == pytest.approx(r.target_m_s, rel=10 * refit_k.SECANT_RTOL)
    # the strip is slower than the chain for every input and level
    for f in refit_k.FRACTIONS:
        assert all(s < c for s, c in zip(r.strip_m_s[f], r.chain_m_s[f], strict=True))
    # neither impact reaches the chain's c_g^max (0.8645): the impact's spectrum is too low
    assert max(r.chain_m_s[refit_k.FRACTION][:2]) / r.unit_m_s < r.cg_max_chain
    # Fig. 1-2 again: row 3 against the chain (E6's 0.261 before 10 ms at the paper's k)
    f0, f1 = r.fig12
    # (measured 0.26062 and 0.14207; RK4 at T_rec/8 errs ~5e-7 of the pulse: tolerance 1e-4,
    # which also covers k_strip's 2e-4)
    assert f0.diff_paper_early == pytest.approx(0.26062, abs=1e-4)
    assert f0.diff_refit_early == pytest.approx(0.14207, abs=1e-3)
    assert f1.diff_refit_early > f1.diff_paper_early  # the weaker impact: farther


@pytest.mark.slow
def test_refit_k_docs_block():
    assert docs_blocks.block("refit_k") == result().markdown()


@pytest.mark.slow
def test_refit_k_json():
    j = result().to_json()
    keys = {"fastest_signal_chain", "fastest_signal_strip", "k_paper_N_m", "k_strip_N_m", "ratio"}
    assert keys <= set(j)
    assert j["ratio"] == pytest.approx(j["k_strip_N_m"] / j["k_paper_N_m"])


@pytest.mark.slow
def test_refit_k_figure(tmp_path):
    from evs.analysis.figures import refit_k as fig_module
    from evs.analysis.figures.style import save

    fig = fig_module.plot(result())
    assert all(ax.get_xlabel() and ax.get_ylabel() and ax.get_legend() for ax in fig.axes)
    assert save(fig, tmp_path, "refit_k").stat().st_size > 10_000
    with pytest.raises(ValueError, match="allowed refit_k"):
        fig_module.plot(result(), "nope")
