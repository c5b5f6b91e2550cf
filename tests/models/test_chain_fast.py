"""The chain's compiled fast path (models/chain_fast.py): the numba right-hand side is the numpy
one (every variant, open chain and ring, driven or not), the compiled RK4 is fourth order,
converges to DOP853, records at the exact output times, and refuses an unstable step; omega_max
(models/dispersion.py) is the ring's own largest linear frequency."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from evs.mjcf_gen.params import normalized_preset
from evs.models import chain_fast, continuum, dispersion
from evs.models.chain import Chain
from evs.models.divergence import UnstableTimestepError
from evs.models.drives import Mirrored, SolitonMatched

NORM = normalized_preset("prl2017")
VARIANTS = ("energy", "printed", "eq1")
# numba against numpy, each block to this times its own max: the same operations in the same
# order, with the kernel's own sin/cos (evs.models.sincos, an ulp from numpy's): measured
# 8.5e-16 at most over test_compiled_rhs_is_the_numpy_rhs's cases; 20x.
NUMBA_VS_NUMPY_RHS = 2e-14
# RK4 at the stable step / 8 against DOP853 at rtol 1e-12 (the paper's point to T = 40, the
# pulse still entering): measured 7.4e-7 of max|theta| (next to the driven square; DOP853 at
# rtol 1e-13 moves it by 9e-11); 20x.
RK4_VS_DOP853 = 1.5e-5


def _soliton_drive(A: float = 0.05, variant: str = "printed"):
    sol = continuum.soliton(A, NORM, variant)
    return SolitonMatched.of(sol, 8.0 * sol.W / sol.c)


@pytest.mark.parametrize("variant", VARIANTS)
@pytest.mark.parametrize("periodic", [False, True])
@pytest.mark.parametrize("driven", [0, 1, 2])
def test_compiled_rhs_is_the_numpy_rhs(variant, periodic, driven):
    """chain_fast.rhs against Chain.rhs on random states, free / driven at 0 / at both ends."""
    n = 30
    ch = Chain(n=n, norm=NORM, variant=variant, periodic=periodic)
    drive = _soliton_drive() if driven else None
    right = Mirrored(_soliton_drive()) if driven == 2 else None
    f_np, f_nb = ch.rhs(drive, right), chain_fast.rhs(ch, drive, right)
    nf = n - driven
    rng = np.random.default_rng(1)
    scale = np.repeat([0.05, 0.1, 0.05, 0.1], nf)
    for T in (0.0, 12.3, 40.0):
        y = rng.normal(0.0, scale)
        a, b = f_np(T, y), f_nb(T, y)
        for blk in range(4):
            s = slice(blk * nf, (blk + 1) * nf)
            assert np.max(np.abs(a[s] - b[s])) <= NUMBA_VS_NUMPY_RHS * np.max(np.abs(a[s]))


@pytest.mark.parametrize("variant", VARIANTS)
def test_compiled_accelerations_are_numpys(variant):
    ch = Chain(n=12, norm=NORM, variant=variant, periodic=True)
    rng = np.random.default_rng(2)
    U, th = rng.normal(0.0, 0.05, 12), rng.normal(0.0, 0.1, 12)
    for a, b in zip(ch.accelerations(U, th), chain_fast.accelerations(ch, U, th), strict=True):
        assert np.max(np.abs(a - b)) <= NUMBA_VS_NUMPY_RHS * np.max(np.abs(a))


@pytest.mark.parametrize("variant", VARIANTS)
@pytest.mark.parametrize("change", [{}, {"K": 0.01}, {"alpha": 3.0}, {"theta0": 0.05}])
def test_omega_max_is_the_rings_largest_frequency(variant, change):
    """dispersion.max_frequency against the eigenvalues of the linearised ring of 64 squares
    (central differences of Chain.accelerations at rest; mu = pi is one of its wavenumbers):
    measured 1.5e-11 relative (the differences' error); 20x."""
    norm = dataclasses.replace(NORM, **change)
    n, eps = 64, 1e-6
    ch = Chain(n=n, norm=norm, variant=variant, periodic=True)
    J = np.empty((2 * n, 2 * n))
    for k in range(2 * n):
        x = np.zeros(2 * n)
        x[k] = eps
        plus = np.concatenate(ch.accelerations(x[:n], x[n:]))
        minus = np.concatenate(ch.accelerations(-x[:n], -x[n:]))
        J[:, k] = (plus - minus) / (2 * eps)
    omega = float(np.sqrt(np.max(np.linalg.eigvals(-J).real)))
    assert omega == pytest.approx(dispersion.max_frequency(norm, variant), rel=3e-10)
    assert chain_fast.max_frequency(ch) == dispersion.max_frequency(norm, variant)


@pytest.fixture(scope="module")
def paper_run():
    """The paper's point (printed, A = 0.05) on 120 squares to T = 40, recorded off any uniform
    step grid, and its DOP853 reference at rtol 1e-12."""
    ch = Chain(n=120, norm=NORM, variant="printed")
    drive = _soliton_drive()
    T_eval = np.array([10.0, 20.0, 35.7, 40.0])
    ref = ch.simulate(40.0, drive=drive, T_eval=T_eval, rtol=1e-12, atol=1e-14)
    return ch, drive, T_eval, ref


def _err(sol, ref) -> float:
    return float(np.max(np.abs(sol.theta - ref.theta)) / np.max(np.abs(ref.theta)))


def test_rk4_is_fourth_order(paper_run):
    """Halving the step divides the error by ~16: measured ratios 13.5, 14.0, 15.6 from the
    stable step / 2 down to / 16 (errors 1.4e-4 to 4.8e-8 of max|theta|), fitted order 3.8."""
    ch, drive, T_eval, ref = paper_run
    h0 = chain_fast.stable_timestep(ch)
    hs = h0 / np.array([2.0, 4.0, 8.0, 16.0])
    errs = [
        _err(chain_fast.simulate(ch, 40.0, drive=drive, T_eval=T_eval, timestep=h), ref) for h in hs
    ]
    ratios = np.array(errs[:-1]) / np.array(errs[1:])
    assert np.all((ratios > 11.0) & (ratios < 20.0)), ratios
    order = np.polyfit(np.log(hs), np.log(errs), 1)[0]
    assert 3.7 < order < 4.3, order


def test_rk4_converges_to_dop853_and_records_at_the_output_times(paper_run):
    ch, drive, T_eval, ref = paper_run
    h = chain_fast.stable_timestep(ch) / 8
    sol = chain_fast.simulate(ch, 40.0, drive=drive, T_eval=T_eval, timestep=h)
    assert np.array_equal(sol.T, T_eval)
    assert _err(sol, ref) < RK4_VS_DOP853
    assert np.array_equal(sol.theta[:, 0], drive.rotation(T_eval)[0])  # the driven square
    # every interval in the fewest equal steps of at most h
    bounds = np.concatenate([[0.0], T_eval])
    assert sol.meta["steps"] == int(np.sum(np.ceil(np.diff(bounds) / h)))
    assert sol.meta["method"] == "RK4" and sol.meta["timestep"] == h
    assert sol.meta["omega_max"] == chain_fast.max_frequency(ch)


def test_step_grid_ends_each_interval_at_a_record():
    hs, rec, stages = chain_fast.step_grid(np.array([0.0, 1.0, 1.25, 3.0]), 0.3)
    assert list(hs[:4]) == [0.25] * 4 and hs[4] == 0.25 and np.allclose(hs[5:], 1.75 / 6)
    assert np.flatnonzero(rec).tolist() == [3, 4, 10]
    assert stages[0] == 0.0 and stages[-1] == 3.0 and stages[8] == 1.0 and stages[10] == 1.25
    assert np.allclose(stages[1::2], stages[0:-1:2] + hs / 2)


def test_rk4_energy_variant_keeps_its_energy_on_a_free_ring():
    """A free ring of the energy variant released from a twisted state: its energy drifts by
    RK4's error, which shrinks with the step (measured 6.4e-4, 5.0e-5, 1.6e-6 of the energy at
    the stable step / 8, / 16, / 32 over T = 50; DOP853 at rtol 1e-12 6.7e-12): at / 32 within
    20x of that, and each halving at least 8 times smaller."""
    n = 40
    ch = Chain(n=n, norm=NORM, variant="energy", periodic=True)
    th0 = 0.1 * np.sin(2 * np.pi * np.arange(n) / n)
    drift = []
    for k in (8, 16, 32):
        sol = chain_fast.simulate(ch, 50.0, theta0=th0, timestep=chain_fast.stable_timestep(ch) / k)
        drift.append(float(np.max(np.abs(sol.energy - sol.energy[0])) / sol.energy[0]))
    assert drift[2] < 3e-5
    assert drift[0] > 8 * drift[1] > 64 * drift[2]


def test_rk4_refuses_a_step_above_the_stability_limit_and_stops_a_divergence():
    ch = Chain(n=40, norm=NORM, variant="printed")
    limit = chain_fast.stable_timestep(ch)
    assert limit == pytest.approx(2 * np.sqrt(2) / dispersion.max_frequency(NORM, "printed"))
    drive = _soliton_drive()
    with pytest.raises(UnstableTimestepError, match=r"^timestep .* is above the RK4 stability"):
        chain_fast.simulate(ch, 10.0, drive=drive, timestep=1.01 * limit)
    chain_fast.simulate(ch, 10.0, drive=drive, timestep=limit)  # at the limit: allowed
    with pytest.raises(RuntimeError, match="RK4 diverged at T = "):
        T = 300 * limit  # one interval of steps of exactly 1.5 limit
        chain_fast.simulate(
            ch, T, drive=drive, T_eval=[T], timestep=1.5 * limit, check_timestep=False
        )


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"T_end": 0.0}, r"^T_end = 0.0 is out of range: allowed T_end > 0$"),
        ({"timestep": -1.0}, r"^timestep = -1.0 is out of range: allowed timestep > 0$"),
        ({"T_eval": [1.0, 20.0]}, r"^T_eval = 20.0 is out of range: allowed increasing"),
        ({"T_eval": [2.0, 1.0]}, r"^T_eval = 'not increasing' is out of range"),
        ({"U0": np.zeros(3)}, r"^U0 has shape \(3,\): expected \(10,\)$"),
    ],
)
def test_bad_input_is_one_line(kwargs, message):
    ch = Chain(n=10, norm=NORM)
    args = {"T_end": 10.0, "timestep": 0.1} | kwargs
    with pytest.raises(ValueError, match=message):
        chain_fast.simulate(ch, args.pop("T_end"), **args)


def test_compile_reports_once():
    chain_fast.compile()
    assert chain_fast.compile() == {"rhs": 0.0, "rk4": 0.0}
