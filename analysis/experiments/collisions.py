"""Head-on collisions of vector solitons: two pulses launched from both ends.

Deng, Tournat, Wang & Bertoldi, PRL 122, 044101 (2019) report that solitons exciting rotations of
the same direction emerge unaltered from a head-on collision, and that solitons of opposite
rotations repel. This module tests the first claim in this project's models, and asks whether
the second can be set up at all in this lattice (theta0 = 25 deg).

- **Same direction** (:mod:`evs.analysis.procedures.collisions`: ``chain_collision``,
  ``lattice_collision``): the continuum
  soliton (9)-(11) (energy variant) launched from both ends (``[drive]`` and
  ``[drive_right]``, kind soliton), both drives peaking at :func:`launch_time`, of
  - ``chain``: the chain (S8), energy variant, :data:`N_CHAIN` squares (``Chain.simulate``
    directly, for its velocities: the energy density :meth:`Chain.energy_density`);
  - ``lattice``: the lattice ODE on 6 rows x :data:`N_LATTICE` columns, dofs (x, rz), free
    edges (``sample_6x40_noy`` lengthened), row 3, compiled RK4 at T_rec/8 (its energy per
    column, summed over the rows: :meth:`LatticeODE.column_energy`).
  Each pulse after the collision is compared with the same pulse travelling alone (the run
  with only its own end driven) at its :func:`measure_time`, when it is a quarter of the chain
  past the middle: amplitude and width (FWHM of theta) ratios, phase shift (peak position with
  the other pulse minus without, in squares, counted along the pulse's own direction of
  travel), and, in both models, the energy the collision radiates: the energy outside the
  pulses' windows (+-2 FWHM) in the collision run less that of the two solo runs, over the
  collision run's total.
- **Unequal pulses** (``chain_collision``): the chain with A1 != A2 over
  :data:`AMPLITUDES`.
- **Opposite directions** (:func:`attempt`, :func:`opposite_collision`): drives that try to
  launch a pulse of negative rotation into the chain: the soliton's signal negated (a tensile
  pulse), the soliton's compression with its rotation prescribed negative, and the latter at
  theta0 = 5 deg. A pulse counts as launched if, ``DISTANCES[0]`` squares from the driven end,
  the largest negative rotation is at least :data:`LAUNCH_FRACTION` of the driven amplitude and
  exceeds the largest positive one there. The tensile pulse, which is launched, is collided
  with the soliton.
- **The free 6-row strip** (:func:`strip`): dofs (x, y, rz), free edges, 6 x :data:`N_STRIP`,
  the paper's impact (4.10 mm, 1166 mm/s) at both ends against the impact alone.

Every number is measured on the runs; nothing is fitted to the 2019 paper.
"""

from __future__ import annotations

import dataclasses
import functools
import math
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from evs.analysis.experiments.result import Result as _Result
from evs.analysis.paper import TRACKED_ROW
from evs.analysis.procedures.collisions import (
    AMPLITUDES,
    CHAIN_ATOL,
    CHAIN_RTOL,
    LATTICE_TIMESTEP,
    LAUNCH_FRACTION,
    LEAD_WIDTHS,
    N_CHAIN,
    N_LATTICE,
    N_STRIP,
    OPPOSITE_A,
    STRIP_IMPACT,
    Collision,
    Pulse,
    chain_collision,
    chain_run,
    chain_t_end,
    lattice_collision,
    lattice_theta,
    local_maxima,
    measure_time,
    pulse_in,
    soliton_drive,
    with_drives,
)
from evs.mjcf_gen.params import normalized_preset
from evs.models import continuum
from evs.models.chain import Chain
from evs.models.drives import Drive, Mirrored, SolitonMatched
from evs.models.runs import load_scene, simulate


# ---- opposite directions -------------------------------------------------------------------
@dataclass(frozen=True)
class Signed(Drive):
    """``drive`` with its displacement times ``su`` and its rotation times ``sth``."""

    drive: Drive
    su: float
    sth: float

    def displacement(self, t):
        u, v, a = self.drive.displacement(t)
        return self.su * u, self.su * v, self.su * a

    def rotation(self, t):
        th, w, al = self.drive.rotation(t)
        return self.sth * th, self.sth * w, self.sth * al


@dataclass(frozen=True)
class Attempt:
    """One try at a pulse of negative rotation from the left end of the chain: how, and the
    pulse's largest negative and positive rotation (rad) at each of :data:`DISTANCES` squares
    from the driven end over the run."""

    how: str
    theta0_deg: float
    driven_amplitude: float
    min_theta: tuple[float, ...]
    max_theta: tuple[float, ...]

    @property
    def launched(self) -> bool:
        """A negative-rotation pulse reaches the nearest distance with at least
        :data:`LAUNCH_FRACTION` of the driven amplitude and is the larger excursion there."""
        neg = -self.min_theta[0]
        return neg >= LAUNCH_FRACTION * self.driven_amplitude and neg > self.max_theta[0]

    @property
    def decay(self) -> float:
        """The negative pulse's amplitude at the farthest distance over that at the nearest."""
        return self.min_theta[-1] / self.min_theta[0]


DISTANCES = (20, 60, 100, 140)  # squares from the driven end where the tries are read
ATTEMPTS = (
    ("tensile: the soliton's displacement and rotation both negated", 25.0, -1.0, -1.0),
    ("compressive displacement, rotation prescribed negative", 25.0, 1.0, -1.0),
    ("compressive displacement, rotation prescribed negative, theta0 = 5 deg", 5.0, 1.0, -1.0),
    ("the soliton itself (positive rotation), for comparison", 25.0, 1.0, 1.0),
)


@functools.cache
def attempt(how: str, theta0_deg: float, su: float, sth: float, n: int = 160) -> Attempt:
    """The chain (S8, energy) at rest angle ``theta0_deg`` driven by its soliton
    (A = OPPOSITE_A) with signs ``su`` on the displacement, ``sth`` on the rotation: the
    extreme rotations at :data:`DISTANCES` until a soliton would be 10 squares past the last."""
    norm = dataclasses.replace(normalized_preset("prl2017"), theta0=math.radians(theta0_deg))
    s = continuum.soliton(OPPOSITE_A, norm, "energy")
    T_peak = LEAD_WIDTHS * s.W / s.c
    T_end = T_peak + (DISTANCES[-1] + 10) / s.c
    drive = Signed(SolitonMatched.of(s, T_peak=T_peak), su, sth)
    sol = Chain(n, norm, "energy").simulate(
        T_end, drive=drive, T_eval=np.arange(0.0, T_end, 0.5), rtol=CHAIN_RTOL, atol=CHAIN_ATOL
    )
    th = sol.theta[:, list(DISTANCES)]
    lo = tuple(float(x) for x in th.min(axis=0))
    hi = tuple(float(x) for x in th.max(axis=0))
    return Attempt(how, theta0_deg, OPPOSITE_A, lo, hi)


@dataclass(frozen=True)
class Opposite:
    """The head-on collision of the compressive soliton (A, from the left) and the tensile
    pulse (its signal negated, from the right), against each alone, at time T_m: the positive
    pulse's and the negative pulse's peak positions (squares) with and without the other."""

    A: float
    T_m: float
    positive: Pulse
    positive_alone: Pulse
    negative: Pulse
    negative_alone: Pulse
    T: np.ndarray
    theta: np.ndarray  # (nt, n) the collision run

    @property
    def outcome(self) -> str:
        mid = 0.5 * (self.theta.shape[1] - 1)
        through = self.positive.position > mid and self.negative.position < mid
        return "penetrate" if through else "do not penetrate"


def _negated_right(A: float) -> Drive:
    return Mirrored(Signed(soliton_drive(A), -1.0, -1.0))


@functools.cache
def _opposite_run(left: bool, right: bool, A: float, n: int, T_end: float):
    ch = Chain(n, normalized_preset("prl2017"), "energy")
    T = np.arange(0.0, T_end + 0.5, 1.0)
    sol = ch.simulate(
        T_end,
        drive=soliton_drive(A) if left else Drive(),
        drive_right=_negated_right(A) if right else None,
        T_eval=T,
        rtol=1e-10,
        atol=1e-12,
    )
    return sol.T, sol.theta


def opposite_collision(A: float = OPPOSITE_A, n: int = N_CHAIN) -> Opposite:
    """The compressive soliton against the tensile pulse (:class:`Opposite`)."""
    T_m = measure_time(A, A, n)
    T_end = math.ceil(T_m) + 20.0
    T, both = _opposite_run(True, True, A, n, T_end)
    _, pos = _opposite_run(True, False, A, n, T_end)
    _, neg = _opposite_run(False, True, A, n, T_end)
    k = int(np.argmin(np.abs(T - T_m)))
    return Opposite(
        A,
        float(T[k]),
        pulse_in(both[k], 1, n - 1),
        pulse_in(pos[k], 1, n - 1),
        pulse_in(-both[k], 1, n - 1),
        pulse_in(-neg[k], 1, n - 1),
        T,
        both,
    )


# ---- the strip -----------------------------------------------------------------------------
@functools.cache
def strip_theta(left: bool, right: bool, columns: int = N_STRIP, duration_ms: float = 60.0):
    """(t (nt,) s, row 3's theta (nt, columns)) of the free 6-row strip (dofs x, y, rz) with
    the paper's impact at the ends asked for (lattice RK4 at T_rec/8)."""
    impact = {"kind": "impact", "u_max_mm": STRIP_IMPACT[0], "v_max_mm_s": STRIP_IMPACT[1]}
    sc = with_drives(
        load_scene("sample_6x40"),
        impact if left else None,
        impact if right else None,
        **{"lattice.columns": columns, "run.duration_ms": duration_ms},
    )
    tr = simulate(sc, model="lattice", method="RK4", timestep=LATTICE_TIMESTEP)
    return tr.t, tr.theta[:, TRACKED_ROW].copy()


@dataclass(frozen=True)
class Strip:
    """The free 6-row strip with the paper's impact at both ends against the impact alone,
    row 3, at time t_m (s) when the lone pulse's peak is 3/4 along: its pulse after the
    collision and alone, and the phase shift (squares)."""

    t_m: float
    left: Pulse
    left_alone: Pulse

    @property
    def phase_shift(self) -> float:
        return self.left.position - self.left_alone.position


def strip() -> Strip:
    """:class:`Strip` from :func:`strip_theta`."""
    t, both = strip_theta(True, True)
    _, solo = strip_theta(True, False)
    n = both.shape[1]
    track = np.array([pulse_in(row, 1, n - 1).position for row in solo])
    k = int(np.flatnonzero(track >= 0.75 * (n - 1))[0])
    mid = n // 2
    return Strip(float(t[k]), pulse_in(both[k], mid, n - 2), pulse_in(solo[k], mid, n - 2))


# ---- the maps the figure draws -------------------------------------------------------------
@dataclass(frozen=True)
class Map:
    """A space-time map of theta (rad) over squares (n,) and times (nt,) (normalised T, or ms
    for the strip), the local maxima of |theta| above half the smaller amplitude (the pulses'
    paths: times and squares of the points), and each lone pulse's path (free flight: its peak
    square at each time, NaN before it is formed)."""

    title: str
    time_unit: str
    time: np.ndarray
    theta: np.ndarray
    path_time: np.ndarray
    path_square: np.ndarray
    free_left: np.ndarray
    free_right: np.ndarray


def _paths(time: np.ndarray, theta: np.ndarray, floor: float) -> tuple[np.ndarray, np.ndarray]:
    ts, js = [], []
    for tk, row in zip(time, np.abs(theta), strict=True):
        j = local_maxima(row, floor)
        ts.append(np.full(len(j), tk))
        js.append(j)
    return np.concatenate(ts), np.concatenate(js)


def _free(theta: np.ndarray, floor: float, sign: float = 1.0) -> np.ndarray:
    """The peak square of the lone pulse at each record (NaN while below ``floor``, or within
    3 squares of an end: being launched, or reflected)."""
    n = theta.shape[1]
    out = np.full(theta.shape[0], np.nan)
    for k, row in enumerate(sign * theta):
        if row[3:-3].max() > floor:
            p = pulse_in(row, 3, n - 3).position
            out[k] = p if 3 < p < n - 4 else np.nan
    return out


def _maps(A: float) -> tuple[Map, ...]:
    T_end = chain_t_end()
    both = chain_run(A, A, N_CHAIN, T_end)
    sl, sr = chain_run(A, None, N_CHAIN, T_end), chain_run(None, A, N_CHAIN, T_end)
    floor = 0.5 * A
    chain_map = Map(
        f"chain (S8), A = {A:g} from both ends",
        "T",
        both.T,
        both.theta,
        *_paths(both.T, both.theta, floor),
        _free(sl.theta, floor),
        _free(sr.theta, floor),
    )
    Tl = math.ceil(measure_time(A, A, N_LATTICE)) + 10.0
    T, lb = lattice_theta(A, A, N_LATTICE, Tl)
    _, ll = lattice_theta(A, None, N_LATTICE, Tl)
    _, lr = lattice_theta(None, A, N_LATTICE, Tl)
    lattice_map = Map(
        f"6-row lattice, dofs (x, rz), row 3, A = {A:g}",
        "T",
        T,
        lb,
        *_paths(T, lb, floor),
        _free(ll, floor),
        _free(lr, floor),
    )
    o = opposite_collision()
    To = math.ceil(measure_time(o.A, o.A, N_CHAIN)) + 20.0
    _, pos = _opposite_run(True, False, o.A, N_CHAIN, To)
    _, neg = _opposite_run(False, True, o.A, N_CHAIN, To)
    opp_map = Map(
        f"chain: soliton (A = {o.A:g}) against the tensile pulse",
        "T",
        o.T,
        o.theta,
        *_paths(o.T, o.theta, 0.5 * o.A),
        _free(pos, 0.5 * o.A),
        _free(neg, 0.5 * o.A, -1.0),
    )
    t, sb = strip_theta(True, True)
    _, ss = strip_theta(True, False)
    floor_s = 0.3 * float(np.abs(ss[:, 1:-1]).max())
    ss_mirror = ss[:, ::-1]
    strip_map = Map(
        "free 6-row strip (x, y, rz), row 3, impacts at both ends",
        "ms",
        t * 1e3,
        sb,
        *_paths(t * 1e3, sb, floor_s),
        _free(ss, floor_s),
        _free(ss_mirror, floor_s),
    )
    return chain_map, lattice_map, opp_map, strip_map


# ---- the result ----------------------------------------------------------------------------
@dataclass(frozen=True)
class Result(_Result):
    """``evs experiment collisions``: the same-direction collisions (chain and lattice), the
    unequal pairs (chain), the tries at a negative-rotation pulse and its collision, the strip,
    and the maps ``evs figure collisions`` draws."""

    figures: ClassVar[tuple[str, ...]] = ("collisions",)
    same: tuple[Collision, ...]
    unequal: tuple[Collision, ...]
    attempts: tuple[Attempt, ...]
    opposite: Opposite
    strip: Strip
    maps: tuple[Map, ...]

    def markdown(self) -> str:
        """The tables (docs/results.md's ``collisions`` block)."""
        lines = [
            "| model | A (this pulse) | A (the other) | amplitude after / alone | width after / "
            "alone | phase shift (squares) | radiated energy fraction |",
            "|---|---|---|---|---|---|---|",
        ]
        for c in (*self.same, *self.unequal):
            for side in ("left",) if c.A[0] == c.A[1] else ("left", "right"):
                r = c.row(side)
                lines.append(
                    f"| {r['model']} | {r['A']:g} | {r['A_other']:g} | {r['amplitude_ratio']:.4f} "
                    f"| {r['width_ratio']:.4f} | {r['phase_shift_squares']:+.3f} "
                    f"| {r['radiated_energy_fraction']:.1e} |"
                )
        lines += [
            "",
            f"| try at a negative rotation (chain, A = {OPPOSITE_A:g}) | theta0 (deg) | "
            + " | ".join(f"min theta at {d}" for d in DISTANCES)
            + f" | max theta at {DISTANCES[0]} | max theta at {DISTANCES[-1]} | negative pulse "
            "launched |",
            "|---|---|" + "---|" * len(DISTANCES) + "---|---|---|",
        ]
        for a in self.attempts:
            lines.append(
                f"| {a.how} | {a.theta0_deg:g} | "
                + " | ".join(f"{x:.4f}" for x in a.min_theta)
                + f" | {a.max_theta[0]:.4f} | {a.max_theta[-1]:.4f} | "
                f"{'yes' if a.launched else 'no'} |"
            )
        o, st = self.opposite, self.strip
        lines += [
            "",
            "| head-on pair | pulse | peak square with the other | alone | shift (squares) |",
            "|---|---|---|---|---|",
            f"| soliton vs tensile pulse (chain, T = {o.T_m:g}) | positive (from the left) | "
            f"{o.positive.position:.2f} | {o.positive_alone.position:.2f} | "
            f"{o.positive.position - o.positive_alone.position:+.3f} |",
            f"| | negative (from the right) | {o.negative.position:.2f} | "
            f"{o.negative_alone.position:.2f} | "
            f"{-(o.negative.position - o.negative_alone.position):+.3f} |",
            f"| impacts (strip, t = {st.t_m * 1e3:.3g} ms) | from the left, row 3 | "
            f"{st.left.position:.2f} | {st.left_alone.position:.2f} | {st.phase_shift:+.3f} |",
        ]
        return "\n".join(lines) + "\n"

    def section(self) -> str:
        o, st = self.opposite, self.strip
        tensile, soliton = self.attempts[0], self.attempts[-1]
        chains = [c for c in (*self.same, *self.unequal) if c.model == "chain"]
        lattice = [c for c in self.same if c.model == "lattice"]
        everyone = [*chains, *lattice]
        below = sum(abs(c.radiated_energy_fraction) < c.window_floor for c in everyone)
        return (
            "Head-on collisions: the continuum soliton (9)-(11) launched from both "
            f"ends of the chain (S8, energy variant, {N_CHAIN} squares) and of the 6-row lattice "
            f"(dofs x, rz, {N_LATTICE} columns), each pulse compared with the same pulse alone "
            "when both are a quarter of the chain past its middle; the phase shift is counted "
            "along the pulse's own direction (negative: behind).\n\n"
            + self.markdown()
            + "\nThe radiated fraction is the collision run's energy outside +-2 FWHM of its "
            "two peaks less that of the lone pulses, over the collision run's total; its size "
            f"is at most {max(abs(c.radiated_energy_fraction) for c in chains):.1e} in the "
            f"chain and {max(abs(c.radiated_energy_fraction) for c in lattice):.1e} in the "
            f"6-row lattice, and in {below} of the {len(everyone)} collisions it is below what "
            "the windows leave out of the lone pulses themselves (their energy outside their "
            f"windows, {min(c.window_floor for c in everyone):.1e} and more).\n"
            "\nA compressive drive launches a positive rotation whatever rotation it prescribes "
            "at the end square; the tensile drive launches a negative one, whose amplitude is "
            f"{tensile.decay:.3f} times as large at square {DISTANCES[-1]} as at square "
            f"{DISTANCES[0]} (the soliton's: {soliton.max_theta[-1] / soliton.max_theta[0]:.3f}"
            f"). Against the soliton the two {o.outcome}. In the strip the impacts' pulses meet "
            f"and the one from the left has {st.left.amplitude / st.left_alone.amplitude:.3f} "
            "of its lone amplitude after the collision.\n"
        )

    def to_json(self) -> dict[str, Any]:
        same = [c.row("left") for c in self.same]
        unequal = [c.row(side) for c in self.unequal for side in ("left", "right")]
        o, st = self.opposite, self.strip
        launched = [a for a in self.attempts[:3] if a.launched]
        return {
            "same_direction": same,
            "unequal": {"model": "chain", "pairs": unequal},
            "opposite_direction": {
                "launched": bool(launched),
                "how": launched[0].how if launched else "none of the tries",
                "outcome": o.outcome,
                "attempts": [
                    {
                        "how": a.how,
                        "theta0_deg": a.theta0_deg,
                        "distances_squares": list(DISTANCES),
                        "min_theta": list(a.min_theta),
                        "max_theta": list(a.max_theta),
                        "launched": a.launched,
                    }
                    for a in self.attempts
                ],
                "positive_phase_shift_squares": o.positive.position - o.positive_alone.position,
                "negative_phase_shift_squares": -(o.negative.position - o.negative_alone.position),
                "negative_amplitude_ratio": o.negative.amplitude / o.negative_alone.amplitude,
                "positive_amplitude_ratio": o.positive.amplitude / o.positive_alone.amplitude,
            },
            "strip": {
                "impact_mm_mm_s": list(STRIP_IMPACT),
                "columns": N_STRIP,
                "t_ms": st.t_m * 1e3,
                "amplitude_ratio": st.left.amplitude / st.left_alone.amplitude,
                "width_ratio": st.left.fwhm / st.left_alone.fwhm,
                "phase_shift_squares": st.phase_shift,
            },
        }


def compute() -> Result:
    """Every run of the module (about a minute on 2 cores)."""
    same = tuple(chain_collision(a, a) for a in AMPLITUDES) + tuple(
        lattice_collision(a) for a in AMPLITUDES
    )
    pairs = [(a, b) for i, a in enumerate(AMPLITUDES) for b in AMPLITUDES[i + 1 :]]
    unequal = tuple(chain_collision(a, b) for a, b in pairs)
    return Result(
        same=same,
        unequal=unequal,
        attempts=tuple(attempt(*a) for a in ATTEMPTS),
        opposite=opposite_collision(),
        strip=strip(),
        maps=_maps(0.05),
    )
