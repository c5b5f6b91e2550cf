"""continuum_check: the coefficients of the chain's long-wave limit measured on its own forces
against the derivation (models/longwave.py) and (S13), the bands' dispersion, the paper's cut
(the committed maps), the launches, the docs block, the JSON and the figure."""

from __future__ import annotations

import itertools
import math
from pathlib import Path

import numpy as np
import pytest

from evs.analysis.experiments import continuum_check
from evs.analysis.figures import continuum_check as figure
from evs.analysis.procedures import maps, taylor
from evs.mjcf_gen.params import Normalized
from evs.models import longwave
from evs.models.chain import Chain
from tests.docs_blocks import block

ROOT = Path(__file__).resolve().parents[3]
# |measured - derived| over every term: the extrapolation's own error, measured (its last step's
# change, taylor.measure) at most 1.6e-9 at the paper's point (the theta^2 term; the rest 2e-13
# to 2.4e-10) and 2.5e-9 at the other points tested, the differences 1.5e-10 and 3.7e-10:
# 20x and 12x the largest error
COEFFICIENT_ATOL = 3e-8
# gamma of the bands against the derived reduction: the bands' extrapolation error, measured
# 2.9e-6 relative (the two agree to 3.6e-8): 10x
GAMMA_RTOL = 3e-5


@pytest.fixture(scope="module")
def result() -> continuum_check.Result:
    """The experiment on the committed cut maps (benchmarks/results/maps)."""
    cuts = {}
    for v in continuum_check.VARIANTS:
        spec = maps.cut_spec(v)
        cuts[v] = maps.read_map(spec, ROOT / "benchmarks" / "results" / "maps" / f"{spec.name}.csv")
        assert cuts[v] is not None
    return continuum_check.compute(cuts)


def test_measured_coefficients_equal_the_derivation(result):
    """Every term of both variants, measured on Chain.accelerations, is the derived one."""
    assert len(result.coefficients) == 2 * len(longwave.TERMS)
    for r in result.coefficients:
        assert r.error <= COEFFICIENT_ATOL, r
        assert abs(r.numerical - r.derived) <= COEFFICIENT_ATOL, r
    for v, zeros in result.symmetry_zeros.items():
        assert set(zeros) == set(taylor.SYMMETRY_ZEROS), v
        assert max(abs(x) for x in zeros.values()) <= COEFFICIENT_ATOL


def test_the_probe_truncation_shrinks_as_designed(norm):
    """After the first Richardson step a probe's error falls about 16x per level (eps^2 and
    L^-2 both 4x per level before it), as taylor.measure's second step assumes."""
    eq, factors = taylor.PROBES["theta.theta^2"]
    want = longwave.derived(norm, "printed")["theta.theta^2"]
    s = [
        taylor.probe(Chain(taylor.N0 * 2**k, norm, "printed", periodic=True), eq, factors, e)
        for k, e in enumerate(taylor.EPS0 / 2 ** np.arange(4))
    ]
    r1 = [(4 * b - a) / 3 - want for a, b in itertools.pairwise(s)]
    ratios = [abs(a / b) for a, b in itertools.pairwise(r1)]
    assert all(12 < x < 20 for x in ratios), ratios  # measured 15.98 and 15.97


def test_S13_differs_where_the_errata_say(result):
    """(S13) as printed against the derivation: the printed chain differs in the theta^2 and
    theta theta_X terms (E8) and the three dispersive ones (E9); the energy chain also in the
    coupling f (E3), and in nothing else."""
    for v, extra in (("printed", set()), ("energy", {"U.theta_X"})):
        differ = {r.key for r in result.coefficients if r.variant == v and r.note != "agrees"}
        e8 = {"U.theta*theta_X", "theta.theta^2"}
        e9 = {"U.U_XXXX", "U.theta_XXX", "theta.U_XXX"}
        assert differ == e8 | e9 | extra, v
        for r in result.coefficients:
            if r.variant == v and r.key in differ:
                assert r.note == continuum_check.ERRATA[r.key]
                assert abs(r.printed - r.numerical) > 1e3 * COEFFICIENT_ATOL


def test_reduction_gamma_is_the_bands_E9(result):
    """The derived travelling wave has the lower band's c_p = c_lin - gamma mu^2; (S13)'s
    misses gamma by about a third."""
    for v, g in result.gamma.items():
        assert g["chain_error"] <= GAMMA_RTOL / 10 * abs(g["chain"]), v
        assert g["derived"] == pytest.approx(g["chain"], rel=GAMMA_RTOL), v
        assert abs(g["S13"] / g["chain"] - 1) > 0.3, v  # measured 0.32 (printed), 0.36


def test_cut_c_is_the_derived_continuum(result):
    """docs/results.md: along the cut the chain's c is within 0.1% of the derived continuum's
    at the drive's A (measured 0.095% printed, 0.072% energy) and up to about 1% off (S24)'s,
    most of which (S24)'s own error; at the fitted A' the derived leaves up to 0.6% (0.58%),
    below 0.08% at A <= 0.05."""
    for v in continuum_check.VARIANTS:
        assert abs(result.largest(v, "c", "derived")[0]) < 1e-3, v
        assert abs(result.largest(v, "c", "S24")[0]) > 9e-3, v
        total, part, rest = result.continuum_part(v)
        assert abs(part) > 0.85 * abs(total) and abs(rest) < 1e-3, v
        assert abs(result.largest(v, "c", "derived", fit=True)[0]) < 6e-3, v
        small = result.cuts[v].A <= 0.05  # measured 0.062% (printed), 0.071%; (S24) 0.25%
        assert np.max(np.abs(result.cuts[v].deviation("c", "derived", fit=True)[small])) < 8e-4
        assert np.max(np.abs(result.cuts[v].deviation("c", "S24", fit=True)[small])) > 2e-3
        # the cut's continuum columns are (S24) itself
        cut = result.cuts[v]
        m = maps.read_map(
            maps.cut_spec(v),
            ROOT / "benchmarks" / "results" / "maps" / f"{maps.cut_spec(v).name}.csv",
        )
        np.testing.assert_allclose(cut.c_S24, m["c_cont"][0], rtol=1e-13)
        np.testing.assert_allclose(cut.W_S24, m["W_cont"][0], rtol=1e-11)


def test_derived_wave_launched_whole_keeps_its_amplitude_and_width(result):
    """Launched with its whole U profile, the chain keeps the derived wave's amplitude and
    width (theta fit) to 0.3% at A <= 0.05 (measured at most 0.18%, 0.12%) and its speed to
    0.1% (0.064%); launched with (S24)'s, it loses 4% of the amplitude at A = 0.05 (4.0%)."""
    for v in continuum_check.VARIANTS:
        for A in (0.01, 0.05):
            d = result.launched(v, "derived", A)
            assert abs(d.A_fit / A - 1) < 3e-3 and abs(d.W / d.W_model - 1) < 3e-3, d
            assert abs(d.c / d.c_model - 1) < 1e-3, d
        s = result.launched(v, "S24", 0.05)
        assert s.A_fit / s.A - 1 < -0.03, s


def test_docs_block(result):
    assert block("continuum_check") == result.markdown()


def test_json_keys(result):
    j = result.to_json()
    assert {"coefficients", "cut"} <= set(j)
    for row in j["coefficients"]:
        assert {"term", "printed", "derived", "numerical"} <= set(row)
    assert {"A", "c_discrete", "c_S24", "c_derived"} <= set(j["cut"])
    assert len(j["cut"]["c_derived"]["printed"]) == len(j["cut"]["A"])


def test_figure(result):
    fig = figure.plot(result)
    assert len(fig.axes) == 3
    assert set(figure.CAPTIONS) == set(continuum_check.Result.figures)


def test_existence_limits_follow_the_bands_E9(result, pv):
    """(S24)'s existence limits are the SM's (K 0.336, theta0 36.7 deg, alpha 1.09, printed);
    the derived continuum's K and alpha limits fall where the chain's lower band has gamma = 0
    (measured 4e-5 and 3e-5 apart: the amplitude grid), its theta0 limit near it (0.02 deg)."""
    e = {
        k: {a: float(x[0].split()[1].rstrip("°")) for a, x in d.items()}
        for k, d in result.existence["printed"].items()
    }
    for axis, key in (("K", "K_max"), ("theta0", "theta0_max"), ("alpha", "alpha_min")):
        paper = pv(f"continuum.{key}")  # the SM's limits, with their printed digits
        assert e["S24"][axis] == pytest.approx(paper.value, abs=paper.atol), axis
    for axis, tol in (("K", 1e-3), ("alpha", 1e-3), ("theta0", 0.1)):
        assert e["derived"][axis] == pytest.approx(e["bands_gamma_zero"][axis], abs=tol), axis


@pytest.mark.parametrize(
    "other",
    [
        Normalized(math.radians(15.0), 0.2, 2.5),
        Normalized(math.radians(35.0), 0.01, 1.1),
    ],
)
@pytest.mark.parametrize("variant", ["printed", "energy", "eq1"])
def test_measured_coefficients_equal_the_derivation_elsewhere(other, variant):
    """The derived formulas hold off the paper's point too, in every variant (the same
    tolerance: the extrapolation errors measured there are at most 2.5e-9)."""
    der = longwave.derived(other, variant)
    for key, (eq, factors) in taylor.PROBES.items():
        num, err = taylor.measure(other, variant, eq, factors)
        assert err <= COEFFICIENT_ATOL, key
        assert abs(num - der[key]) <= COEFFICIENT_ATOL, key
