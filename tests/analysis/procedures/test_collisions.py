"""Head-on collisions (``evs experiment collisions``).

The default tests run short chains (100 squares) and a short 6-row lattice (80 columns); the
full experiment (200 squares, 160 columns, its table in docs/collisions.md and its figure) is
the slow test. Bounds are ~30x the change each number shows when the solver is tightened (the
chain's DOP853 from rtol 1e-9 to 1e-11; the lattice's RK4 from T_rec/8 to T_rec/32), which is
the numbers' own error; the claims (a ratio near 1, a sign) are asserted with their measured
values beside them.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

from evs.analysis.experiments import EXPERIMENTS, collisions
from evs.analysis.procedures import collisions as runs
from evs.mjcf_gen.params import normalized_preset
from evs.models.chain import Chain
from tests.docs_blocks import block

# chain, A = 0.05 both ends, 100 squares. Tightening DOP853 (rtol 1e-9 -> 1e-11) moved the
# amplitude ratio by 5.4e-10, the width ratio by 2.9e-9, the phase shift by 1.3e-8 squares.
CHAIN_RATIO_TOL = 2e-8
CHAIN_WIDTH_TOL = 1e-7
CHAIN_SHIFT_TOL = 5e-7
# the left and right pulses of the equal collision differ because the lone runs' far ends
# differ (free on the right, held on the left): measured 3.6e-7 (amplitude), 2.3e-6 (shift)
LEFT_RIGHT_RATIO_TOL = 1e-5
LEFT_RIGHT_SHIFT_TOL = 1e-4
# the 6-row lattice, 80 columns: RK4 T_rec/8 -> T_rec/32 moved the ratio by 2.6e-8, the
# shift by 6.7e-7 squares
LATTICE_RATIO_TOL = 1e-6
LATTICE_SHIFT_TOL = 2e-5
# its radiated fraction and window floor: RK4 T_rec/8 -> T_rec/16 (4th order: the change is
# ~15/16 of the T_rec/8 error) moved them by 1.9e-12 and 2.5e-13 (of the total energy)
LATTICE_RAD_TOL = 5e-11
LATTICE_FLOOR_TOL = 5e-12


@pytest.fixture(scope="module")
def equal100():
    return runs.chain_collision(0.05, 0.05, n=100)


def test_energy_density_sums_to_the_chain_energy():
    ch = Chain(12, normalized_preset("prl2017"), "energy")
    rng = np.random.default_rng(0)
    U, th, V, om = (0.05 * rng.standard_normal((3, 12)) for _ in range(4))
    e = ch.energy_density(U, th, V, om)
    total = ch.potential(U, th) + ch.kinetic(V, om)
    np.testing.assert_allclose(e.sum(axis=-1), total, rtol=1e-13)  # rounding of the sums


def test_equal_solitons_emerge_unaltered_in_the_chain(equal100):
    left, right = equal100.row("left"), equal100.row("right")
    assert left["amplitude_ratio"] == pytest.approx(0.9997253935, abs=CHAIN_RATIO_TOL)
    assert left["width_ratio"] == pytest.approx(0.9996094778, abs=CHAIN_WIDTH_TOL)
    assert left["phase_shift_squares"] == pytest.approx(-0.1152951, abs=CHAIN_SHIFT_TOL)
    assert right["amplitude_ratio"] == pytest.approx(
        left["amplitude_ratio"], abs=LEFT_RIGHT_RATIO_TOL
    )
    assert right["phase_shift_squares"] == pytest.approx(
        left["phase_shift_squares"], abs=LEFT_RIGHT_SHIFT_TOL
    )
    # the radiated fraction (measured 3.0e-8) is far below what the windows leave out of the
    # lone pulses (3.4e-6): nothing radiated is resolved
    assert abs(equal100.radiated_energy_fraction) <= 1e-6
    assert equal100.window_floor == pytest.approx(3.3986e-6, rel=1e-3)


def test_unequal_pulses_in_the_chain():
    c = runs.chain_collision(0.02, 0.08, n=100)
    small, big = c.row("left"), c.row("right")
    # measured 1.0001358, -0.153847 (the small pulse), 0.9997593, -0.065066 (the big one)
    assert small["amplitude_ratio"] == pytest.approx(1.0001358, abs=CHAIN_RATIO_TOL * 10)
    assert small["phase_shift_squares"] == pytest.approx(-0.153847, abs=CHAIN_SHIFT_TOL * 10)
    assert big["amplitude_ratio"] == pytest.approx(0.9997593, abs=CHAIN_RATIO_TOL * 10)
    assert big["phase_shift_squares"] == pytest.approx(-0.065066, abs=CHAIN_SHIFT_TOL * 10)
    # the smaller pulse is shifted the more
    assert small["phase_shift_squares"] < big["phase_shift_squares"] < 0


def test_equal_solitons_in_the_6_row_lattice():
    c = runs.lattice_collision(0.05, n=80)
    r = c.row("left")
    assert r["amplitude_ratio"] == pytest.approx(1.0005479, abs=LATTICE_RATIO_TOL)
    assert r["phase_shift_squares"] == pytest.approx(-0.158912, abs=LATTICE_SHIFT_TOL)
    # measured -2.0695590e-06: the collision run has less energy outside the windows than the
    # lone runs, by less than what the windows leave out of the lone pulses (2.5435288e-06)
    assert c.radiated_energy_fraction == pytest.approx(-2.0695590e-06, abs=LATTICE_RAD_TOL)
    assert c.window_floor == pytest.approx(2.5435288e-06, abs=LATTICE_FLOOR_TOL)
    assert abs(c.radiated_energy_fraction) < c.window_floor


def test_only_the_tensile_drive_launches_a_negative_rotation():
    tries = [collisions.attempt(*a) for a in collisions.ATTEMPTS]
    assert [t.launched for t in tries] == [True, False, False, False]
    tensile, soliton = tries[0], tries[-1]
    # measured: -0.0471742 at square 20, decaying to 0.94498 of it at square 140; the
    # soliton's peak grows by 0.5% (1.00518) over the same distance
    assert tensile.min_theta[0] == pytest.approx(-0.0471742, abs=1e-6)
    assert tensile.decay == pytest.approx(0.944983, abs=1e-5)
    assert soliton.max_theta[-1] / soliton.max_theta[0] == pytest.approx(1.00518, abs=1e-4)
    # prescribing a negative rotation with a compression still gives a positive pulse
    assert tries[1].max_theta[0] == pytest.approx(0.0479573, abs=1e-6)


def test_the_soliton_and_the_tensile_pulse_pass_through_each_other():
    o = collisions.opposite_collision(n=100)
    assert o.outcome == "penetrate"
    # measured +0.131137 (the soliton, ahead) and -0.154609 (the tensile pulse, behind)
    assert o.positive.position - o.positive_alone.position == pytest.approx(0.131137, abs=1e-5)
    assert -(o.negative.position - o.negative_alone.position) == pytest.approx(-0.154609, abs=1e-5)


def test_the_strip_impacts_collide():
    st = collisions.strip()
    # measured 0.960569 (T_rec/32: the same to 1e-6), -1.82466 squares
    assert st.left.amplitude / st.left_alone.amplitude == pytest.approx(0.96057, abs=1e-4)
    assert st.phase_shift == pytest.approx(-1.8247, abs=1e-2)


def test_collisions_is_registered():
    e = EXPERIMENTS["collisions"]
    assert e.figures == ("collisions",) and not e.slow


@pytest.mark.slow
def test_the_full_experiment_is_the_docs_table_and_its_figure(tmp_path):
    from evs.analysis import figures

    res = collisions.compute()
    assert block("collisions") == res.markdown()
    js = json.loads(json.dumps(res.to_json()))
    assert {"same_direction", "unequal", "opposite_direction", "strip"} <= set(js)
    assert js["opposite_direction"]["launched"] is True
    assert all(abs(r["amplitude_ratio"] - 1) < 3e-3 for r in js["same_direction"])
    paths = figures.draw("collisions", res, tmp_path)
    assert [p.name for p in paths] == ["collisions.png"]


def test_a_pulse_on_a_slope_is_not_extrapolated():
    """pulse_in refines the peak with a parabola only at a local maximum: searched from square 3
    of a pulse still entering at square 0 (falling from there), it is square 3 itself, not a
    parabola's vertex tens of squares away (the free-flight stubs of an earlier figure)."""
    X = np.arange(60.0)
    entering = 0.05 * np.exp(-X / 4.0)
    assert runs.pulse_in(entering, 3, 57).position == 3.0
    peak = runs.pulse_in(0.05 / np.cosh((X - 20.3) / 5.0) ** 2, 3, 57)
    assert abs(peak.position - 20.3) < 0.05  # a real peak is still refined between squares


def test_a_collision_seeded_from_a_lone_pulse_is_the_driven_collision():
    """Run from a state: the lone pulse's state (the chain driven at square 0 only), and its
    mirror image, seed the collision of two drives (:func:`collisions.seed`) once the pulse is
    ~40 squares in; run on from there (the chain's RK4, T_rec/8) it is the collision launched
    from rest, to rounding (the pulses' tails overlap by e^-8 there). Measured, relative to
    the largest: theta 2.5e-14, u 4.7e-15; bounds 20x."""
    from evs.models.runs import load_scene, simulate

    n, A = 200, 0.05
    tab = runs.soliton_table(A)
    base = load_scene("chain_40", {"lattice.columns": n})
    ms = base.params.time_scale * 1e3  # one unit of T, in ms
    t1 = round((runs.launch_time() + 50.0) * ms * 3) / 3  # a record time of the 3 kHz grid
    t_end = (runs.measure_time(A, A, n) + 20.0) * ms
    lone = runs.with_drives(base, tab, None, **{"run.duration_ms": t1})
    both = runs.with_drives(base, tab, tab, **{"run.duration_ms": t_end})
    kw = {"model": "chain", "method": "RK4", "timestep": "T_rec/8"}
    state = simulate(lone, **kw).final_state()
    seeded = simulate(both, **kw, initial_state=runs.seed(state, state, both))
    driven = simulate(both, **kw)
    k = len(driven.t) - len(seeded.t)
    assert seeded.t[0] == driven.t[k] == pytest.approx(t1 * 1e-3, rel=1e-12)
    for f, bound in (("theta", 5e-13), ("u", 1e-13)):
        ref = getattr(driven, f)[k:]
        assert np.abs(getattr(seeded, f) - ref).max() <= bound * np.abs(ref).max(), f
    with pytest.raises(ValueError, match="right_rotation = 0"):
        runs.seed(state, state, both, right_rotation=0)
    with pytest.raises(ValueError, match="right: a state of"):
        runs.seed(state, seeded.final_state(), both)
