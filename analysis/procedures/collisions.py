"""Head-on collisions, the runs: two pulses launched from both ends of the chain (S8) or of the
6-row lattice, and each pulse measured (:class:`Pulse`) against the same pulse travelling
alone. The experiment that assembles them is :mod:`evs.analysis.experiments.collisions`
(its docstring says what is measured and how).
"""

from __future__ import annotations

import copy
import functools
import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from evs.analysis.paper import TRACKED_ROW
from evs.mjcf_gen.params import normalized_preset
from evs.mjcf_gen.scene import Scene
from evs.models import chain_scene, continuum
from evs.models.chain import Chain
from evs.models.drives import Drive, Mirrored, SolitonMatched
from evs.models.lattice_ode import LatticeODE
from evs.models.runs import load_scene
from evs.models.state import State

# This procedure's version (evs.analysis.cache, "procedures"): bump it when a change here changes
# its results; a kept result of a procedure that runs this one is then computed again.
VERSION = 1
AMPLITUDES = (0.02, 0.05, 0.08)  # rad, the issue's
N_CHAIN = 200  # squares of the chain
N_LATTICE = 160  # columns of the 6-row lattice
N_STRIP = 120  # columns of the free 6-row strip
LEAD_WIDTHS = 8.0  # the soliton drive's peak passes the end square at T = 8 W / c
WINDOW_FWHM = 2.0  # the energy windows: +- 2 FWHM about each pulse's peak
STRIP_IMPACT = (4.10, 1166.0)  # mm, mm/s: the paper's impact (Fig. 1)
OPPOSITE_A = 0.05
LAUNCH_FRACTION = 0.5
# The chain's DOP853 tolerances (normalised units): global error ~1e-8 of the pulse, far below
# the differences measured (amplitude ratios 1e-4 off 1, phase shifts ~0.1 square).
CHAIN_RTOL, CHAIN_ATOL = 1e-9, 1e-11
# The lattice's compiled RK4 step, T_rec/8 (h omega_max = 0.55, as E6's studies: error ~1e-6 of
# the pulse).
LATTICE_TIMESTEP = "T_rec/8"


# ---- measuring a pulse ---------------------------------------------------------------------
@dataclass(frozen=True)
class Pulse:
    """One theta pulse in one profile: peak position (squares, 0-based, parabolic through the
    largest sample and its neighbours), peak value (rad) and FWHM (squares, linear
    interpolation of the half-maximum crossings)."""

    position: float
    amplitude: float
    fwhm: float


def pulse_in(theta: np.ndarray, lo: int, hi: int) -> Pulse:
    """The largest positive pulse of ``theta`` (n,) in squares ``lo .. hi - 1``."""
    seg = theta[lo:hi]
    k = int(np.argmax(seg))
    j = lo + k
    # the parabola through the peak and its neighbours refines it only at a true local maximum:
    # at the edge of ``lo .. hi`` on a slope (a pulse still entering) it would extrapolate
    if 0 < j < len(theta) - 1 and theta[j - 1] <= theta[j] >= theta[j + 1]:
        a, b, c = theta[j - 1], theta[j], theta[j + 1]
        den = a - 2 * b + c
        dx = 0.5 * (a - c) / den if den != 0 else 0.0
        peak = b - 0.25 * (a - c) * dx
    else:
        dx, peak = 0.0, theta[j]
    half = 0.5 * peak
    left = j
    while left > 0 and theta[left] > half:
        left -= 1
    right = j
    while right < len(theta) - 1 and theta[right] > half:
        right += 1

    def cross(i0: int, i1: int) -> float:
        t0, t1 = theta[i0], theta[i1]
        return i0 + (half - t0) / (t1 - t0) * (i1 - i0) if t1 != t0 else float(i0)

    fwhm = cross(right - 1, right) - cross(left, left + 1)
    return Pulse(position=float(j + dx), amplitude=float(peak), fwhm=float(fwhm))


def local_maxima(theta: np.ndarray, floor: float) -> np.ndarray:
    """Squares (float, parabolic peaks) of the local maxima of ``theta`` (n,) above ``floor``."""
    j = np.flatnonzero((theta[1:-1] > theta[:-2]) & (theta[1:-1] >= theta[2:])) + 1
    j = j[theta[j] > floor]
    a, b, c = theta[j - 1], theta[j], theta[j + 1]
    den = np.where(a - 2 * b + c == 0, -1.0, a - 2 * b + c)
    return j + 0.5 * (a - c) / den


# ---- the chain -----------------------------------------------------------------------------
def launch_time() -> float:
    """When every soliton drive's peak passes its end square (normalised T): 8 W/c of the
    widest soliton of :data:`AMPLITUDES` (the smallest A), so that each drive starts at least 8
    of its widths ahead and pulses of unequal A, which travel at nearly the same speed, meet
    near the middle."""
    norm = normalized_preset("prl2017")
    return max(LEAD_WIDTHS * s.W / s.c for s in (continuum.soliton(a, norm, "energy")
                                                   for a in AMPLITUDES))  # fmt: skip


def lead_widths(A: float) -> float:
    """The ``lead_widths`` of a scene's soliton drive of amplitude A that puts its peak at
    :func:`launch_time`."""
    s = continuum.soliton(A, normalized_preset("prl2017"), "energy")
    return launch_time() * s.c / s.W


def soliton_drive(A: float) -> SolitonMatched:
    """The chain's soliton drive of amplitude A (normalised), peak at :func:`launch_time`."""
    s = continuum.soliton(A, normalized_preset("prl2017"), "energy")
    return SolitonMatched.of(s, T_peak=launch_time())


def measure_time(a_left: float | None, a_right: float | None, n: int) -> float:
    """When the pulses are a quarter of the chain past its middle (normalised T): the launch
    time plus 3/4 n at the slower's continuum speed."""
    times = []
    for A in (a_left, a_right):
        if A is None:
            continue
        s = continuum.soliton(A, normalized_preset("prl2017"), "energy")
        times.append(launch_time() + 0.75 * (n - 1) / s.c)
    return max(times)


@dataclass(frozen=True)
class ChainRun:
    """A chain run: times T (nt,), theta (nt, n) and the energy density (nt, n) / (k a^2)."""

    T: np.ndarray
    theta: np.ndarray
    energy: np.ndarray


@functools.cache
def chain_run(
    a_left: float | None, a_right: float | None, n: int = N_CHAIN, T_end: float | None = None
) -> ChainRun:
    """The chain (S8, energy) with the soliton of amplitude ``a_left`` at square 0 and
    ``a_right`` at square n-1 (None: square 0 held, or square n-1 free), records every unit of
    T up to ``T_end`` (default: :func:`measure_time` of the pair with both drives, + 20)."""
    if T_end is None:
        pair = (a_left or a_right, a_right or a_left)
        T_end = math.ceil(measure_time(*pair, n)) + 20.0
    left = soliton_drive(a_left) if a_left is not None else Drive()
    right = Mirrored(soliton_drive(a_right)) if a_right is not None else None
    ch = Chain(n, normalized_preset("prl2017"), "energy")
    T = np.arange(0.0, T_end + 0.5, 1.0)
    sol = ch.simulate(
        T_end, drive=left, drive_right=right, T_eval=T, rtol=CHAIN_RTOL, atol=CHAIN_ATOL
    )
    energy = ch.energy_density(sol.U, sol.theta, sol.V, sol.omega)
    return ChainRun(T=sol.T, theta=sol.theta, energy=energy)


def _outside(energy: np.ndarray, pulses: list[Pulse]) -> float:
    """Energy outside +- WINDOW_FWHM FWHM of each pulse's peak."""
    j = np.arange(len(energy))
    inside = np.zeros(len(energy), bool)
    for p in pulses:
        inside |= np.abs(j - p.position) <= WINDOW_FWHM * p.fwhm
    return float(energy[~inside].sum())


@dataclass(frozen=True)
class Collision:
    """One head-on collision against the same pulses alone, at time T_m (normalised).

    ``left``/``right``: the pulse launched from that end (measured at T_m and T_m_right),
    after the collision (``_alone``: in
    its solo run). ``phase_shift_*``: squares, along the pulse's own direction of travel.
    ``radiated_energy_fraction``: the energy outside the pulses' windows in the collision run
    less that of the two solo runs, over the collision run's total."""

    model: str
    A: tuple[float, float]
    T_m: float
    left: Pulse
    left_alone: Pulse
    right: Pulse
    right_alone: Pulse
    radiated_energy_fraction: float
    # the lone pulses' own energy outside their windows over the collision run's total: what
    # the windows leave out without a collision (the scale below which the fraction means
    # nothing)
    window_floor: float
    T_m_right: float | None = None  # when the right pulse is measured (None: at T_m)

    @property
    def phase_shift_left(self) -> float:
        return self.left.position - self.left_alone.position

    @property
    def phase_shift_right(self) -> float:
        return -(self.right.position - self.right_alone.position)

    def row(self, side: str = "left") -> dict[str, Any]:
        p, alone = (
            (self.left, self.left_alone) if side == "left" else (self.right, self.right_alone)
        )
        shift = self.phase_shift_left if side == "left" else self.phase_shift_right
        return {
            "model": self.model,
            "A": self.A[0] if side == "left" else self.A[1],
            "A_other": self.A[1] if side == "left" else self.A[0],
            "amplitude_ratio": p.amplitude / alone.amplitude,
            "width_ratio": p.fwhm / alone.fwhm,
            "phase_shift_squares": shift,
            "radiated_energy_fraction": self.radiated_energy_fraction,
            "window_floor": self.window_floor,
        }


def chain_t_end(n: int = N_CHAIN) -> float:
    """The chain runs' common length (so that the lone pulses' runs serve every pair): the
    latest :func:`measure_time` over :data:`AMPLITUDES`, + 20."""
    return math.ceil(max(measure_time(a, b, n) for a in AMPLITUDES for b in AMPLITUDES)) + 20.0


def chain_collision(a1: float, a2: float, n: int = N_CHAIN) -> Collision:
    """The chain collision of ``a1`` (from the left) and ``a2`` (from the right), each pulse
    measured at its own :func:`measure_time` (a quarter of the chain past the middle), the
    radiation at the later of the two."""
    T_end = chain_t_end(n)
    both = chain_run(a1, a2, n, T_end)
    solo_l = chain_run(a1, None, n, T_end)
    solo_r = chain_run(None, a2, n, T_end)
    kl = int(np.argmin(np.abs(both.T - measure_time(a1, None, n))))
    kr = int(np.argmin(np.abs(both.T - measure_time(None, a2, n))))
    mid = n // 2
    left = pulse_in(both.theta[kl], mid, n - 2)
    right = pulse_in(both.theta[kr], 2, mid)
    left_alone = pulse_in(solo_l.theta[kl], mid, n - 2)
    right_alone = pulse_in(solo_r.theta[kr], 2, mid)
    k = max(kl, kr)
    now = [pulse_in(both.theta[k], mid, n - 2), pulse_in(both.theta[k], 2, mid)]
    e_total = float(both.energy[k].sum())
    alone = _outside(solo_l.energy[k], [pulse_in(solo_l.theta[k], mid, n - 2)]) + _outside(
        solo_r.energy[k], [pulse_in(solo_r.theta[k], 2, mid)]
    )
    rad = (_outside(both.energy[k], now) - alone) / e_total
    return Collision(
        "chain",
        (a1, a2),
        float(both.T[kl]),
        left,
        left_alone,
        right,
        right_alone,
        rad,
        alone / e_total,
        float(both.T[kr]),
    )


# ---- the 6-row lattice ---------------------------------------------------------------------
def with_drives(scene: Scene, left: dict | None, right: dict | None, **over: Any) -> Scene:
    """``scene`` with its ``[drive]`` replaced by ``left`` (None: kind none, column 0 held),
    its ``[drive_right]`` by ``right`` (None: none) and the dotted overrides ``over``."""
    raw = copy.deepcopy(scene.with_overrides(over).raw if over else scene.raw)
    raw["drive"] = dict(left) if left is not None else {"kind": "none"}
    raw.pop("drive_right", None)
    if right is not None:
        raw["drive_right"] = dict(right)
    return Scene.from_dict(raw, name=scene.name, source=scene.source)


def soliton_table(A: float) -> dict[str, Any]:
    """A ``[drive]`` table: the continuum soliton of amplitude A, energy variant."""
    return {
        "kind": "soliton",
        "amplitude_rad": A,
        "variant": "energy",
        "lead_widths": lead_widths(A),
    }


def _lattice_scene(a_left: float | None, a_right: float | None, columns: int, T_end: float):
    """``sample_6x40_noy`` with ``columns`` columns, soliton drives (None: none) and
    ``T_end`` (normalised) long."""
    base = load_scene("sample_6x40_noy")
    ms = T_end * base.params.time_scale * 1e3
    return with_drives(
        base,
        soliton_table(a_left) if a_left is not None else None,
        soliton_table(a_right) if a_right is not None else None,
        **{"lattice.columns": columns, "run.duration_ms": ms},
    )


@dataclass(frozen=True)
class LatticeRun:
    """A 6-row lattice run: times T (nt,) (normalised), row 3's theta (nt, columns) and the
    energy per column (nt, columns) / (k a^2) (:meth:`LatticeODE.column_energy`)."""

    T: np.ndarray
    theta: np.ndarray
    energy: np.ndarray


@functools.cache
def lattice_run(
    a_left: float | None,
    a_right: float | None,
    columns: int,
    T_end: float,
    timestep: str = LATTICE_TIMESTEP,
) -> LatticeRun:
    """The 6-row lattice run (compiled RK4 at ``timestep``) with the soliton of amplitude
    ``a_left`` at column 0 and ``a_right`` at the last (None: none), ``T_end`` long."""
    sc = _lattice_scene(a_left, a_right, columns, T_end)
    ode = LatticeODE(sc)
    t, states, meta = ode.integrate(method="RK4", timestep=timestep)
    tr = ode.trajectory(t, states, meta)
    p = sc.params
    energy = ode.column_energy(t, states) / (p.k * p.a**2)
    return LatticeRun(t / p.time_scale, tr.theta[:, TRACKED_ROW].copy(), energy)


def lattice_theta(
    a_left: float | None, a_right: float | None, columns: int, T_end: float
) -> tuple[np.ndarray, np.ndarray]:
    """(T (nt,), row 3's theta (nt, columns)) of :func:`lattice_run` (RK4, T_rec/8)."""
    r = lattice_run(a_left, a_right, columns, T_end)
    return r.T, r.theta


def lattice_collision(a: float, n: int = N_LATTICE, timestep: str = LATTICE_TIMESTEP) -> Collision:
    """The 6-row lattice's collision of two solitons of amplitude ``a``, measured at
    :func:`measure_time`; the radiated fraction as the chain's (:func:`chain_collision`),
    from the energy per column (summed over the 6 rows)."""
    T_m = measure_time(a, a, n)
    T_end = math.ceil(T_m) + 10.0
    both = lattice_run(a, a, n, T_end, timestep)
    solo_l = lattice_run(a, None, n, T_end, timestep)
    solo_r = lattice_run(None, a, n, T_end, timestep)
    k = int(np.argmin(np.abs(both.T - T_m)))
    mid = n // 2
    left = pulse_in(both.theta[k], mid, n - 2)
    right = pulse_in(both.theta[k], 2, mid)
    left_alone = pulse_in(solo_l.theta[k], mid, n - 2)
    right_alone = pulse_in(solo_r.theta[k], 2, mid)
    e_total = float(both.energy[k].sum())
    alone = _outside(solo_l.energy[k], [left_alone]) + _outside(solo_r.energy[k], [right_alone])
    rad = (_outside(both.energy[k], [left, right]) - alone) / e_total
    return Collision(
        "lattice",
        (a, a),
        float(both.T[k]),
        left,
        left_alone,
        right,
        right_alone,
        rad,
        alone / e_total,
    )


# ---- a collision seeded from states ----------------------------------------------------------
def seed(left: State, right: State, scene: Scene, *, right_rotation: int = 1) -> State:
    """The state of a head-on collision on the chain ``scene`` (driven at both ends), seeded
    at ``left.t`` from two lone pulses: ``left``, a chain state of a chain of the same length
    driven at square 0 only (its pulse travelling toward +x), as it is; and ``right``, another
    such state, mirrored (x -> -x: square j -> n-1-j, U -> -U, U' -> -U', theta and theta'
    kept in the paper's convention, as :class:`evs.models.drives.Mirrored` keeps a drive's
    rotation; times ``right_rotation`` = -1 to seed the pulse of the other rotation, which at
    theta0 = 0 is the mirror image theta -> -theta of the chain). Each lone state holds squares
    1..n-1; the collision's holds 1..n-2. The fields are summed: where one pulse is, the other's
    strain and rotation are nil (its displacement a constant: a rigid shift, which no force
    sees), so the sum is either pulse to within their tails' overlap.

    Raises:
        ValueError: the two states are not of one time, or not chain states of a chain of the
            scene's length driven at square 0 only; ``right_rotation`` not +-1.
    """
    n = scene.columns
    lone = chain_scene.state_layout(with_drives(scene, scene.raw["drive"], None))
    for name, s in (("left", left), ("right", right)):
        if s.model != "chain" or s.layout != lone:
            raise ValueError(f"{name}: a state of {s.layout} ({s.model}): allowed {lone}")
    if left.t != right.t:
        raise ValueError(f"left.t = {left.t!r} s and right.t = {right.t!r} s: allowed one time")
    if right_rotation not in (1, -1):
        raise ValueError(f"right_rotation = {right_rotation!r}: allowed 1 or -1")
    nf = n - 1  # the lone states' free squares 1..n-1, at index j - 1

    def fields(s: State) -> tuple[np.ndarray, ...]:
        return s.q[:nf], s.q[nf:], s.v[:nf], s.v[nf:]

    U, th, V, om = fields(left)
    Ur, thr, Vr, omr = fields(right)
    # square j (1..n-2) of the collision: the left pulse's j, the right pulse's n-1-j (1..n-2)
    j = np.arange(1, n - 1)
    k = (n - 1 - j) - 1
    out = (
        U[j - 1] - Ur[k],
        th[j - 1] + right_rotation * thr[k],
        V[j - 1] - Vr[k],
        om[j - 1] + right_rotation * omr[k],
    )
    return State(
        left.t,
        np.concatenate(out[:2]),
        np.concatenate(out[2:]),
        "chain",
        chain_scene.state_layout(scene),
    )
