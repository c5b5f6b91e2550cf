"""The limits of rigid squares on hinges that no model here enforces, and how far a run's
records went against them: contact (a square's rotation at which it touches its neighbours,
:func:`contact_limits`) and strain (a hinge's centre distance, :func:`hinge_strain`,
:data:`STRAIN_LIMIT`); :func:`physical_limits` measures records against both and
:func:`describe_limits` says it in words.

Its own module, next to the geometry of ``lattice.py`` rather than in it: ``lattice.py`` is the
pure geometry that the scene reader builds on (``scene.py`` imports it), while
:func:`physical_limits` reads a scene (its ``params`` and ``physics.contact``), which would make
``lattice.py`` import ``scene.py`` back."""

from __future__ import annotations

import math
import warnings
from typing import Any

import numpy as np

from evs.mjcf_gen.scene import Scene

# |strain| above which a run is flagged (:func:`physical_limits`), the strain of a hinge being
# the relative change of the distance between the centres of its two squares. 0.5, because
# both ways it is past what hinged rigid squares can do: compressed by more than
# l sqrt 2 / a - 1 = 22% (prl2017; a = 2 l cos theta0) two squares of edge l sqrt 2 overlap in
# any orientation, and stretched by 50% their centres, at most 2 l + |g| apart, put the vertex
# spring's stretch |g| at 0.72 l or more (prl2017), a ligament as long as the square. Normal runs
# stay far inside: sample_6x40 -0.090 to +0.050 (measured, engine, auto timestep).
STRAIN_LIMIT = 0.5


def contact_limits(theta0: float) -> tuple[float, float]:
    """The rotations, rad (paper's convention), at which a square touches its neighbours in
    the same state: ``theta0 + theta = pi/4`` (closing: ``pi/4 - theta0``) and
    ``theta0 + theta = -pi/4`` (``-(pi/4 + theta0)``, past the open, aligned state)."""
    return (-(math.pi / 4 + theta0), math.pi / 4 - theta0)


def hinge_strain(a: float, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """Strain of every hinge: the relative change of the distance between the centres of its
    two squares, for displacements ``u``, ``v`` (..., rows, cols) m of a lattice of spacing
    ``a`` m: (..., rows * (cols - 1) + (rows - 1) * cols), horizontal hinges first."""
    dxh, dyh = a + np.diff(u, axis=-1), np.diff(v, axis=-1)
    dxv, dyv = np.diff(u, axis=-2), a + np.diff(v, axis=-2)
    lead = u.shape[:-2]
    h = np.hypot(dxh, dyh).reshape(*lead, -1)
    w = np.hypot(dxv, dyv).reshape(*lead, -1)
    return np.concatenate([h, w], axis=-1) / a - 1.0


# Records :func:`physical_limits` takes at a time.
LIMITS_CHUNK = 64


def physical_limits(
    scene: Scene, t: np.ndarray, u: np.ndarray, v: np.ndarray, theta: np.ndarray
) -> dict[str, Any]:
    """How far records (``t`` (nt,) s; ``u``, ``v``, ``theta`` (nt, rows, cols)) went against
    the two limits of rigid squares on hinges that no model here enforces (non-finite records
    are skipped):

    - contact: theta outside :func:`contact_limits` (squares would touch; not counted when the
      scene simulates contact);
    - strain: ``|`` :func:`hinge_strain` ``|`` above :data:`STRAIN_LIMIT`.

    Returns:
        ``theta_min``, ``theta_max`` (rad), ``contact_limits`` ([low, high] rad),
        ``strain_min``, ``strain_max``, ``strain_limit``, ``exceeded`` (a list of ``"contact"``
        and ``"strain"``) and ``t_exceeded`` (s, the first record past one, or None).
    """
    lo, hi = contact_limits(scene.params.theta0)
    a = scene.params.a
    ext = {"theta": [math.inf, -math.inf], "strain": [math.inf, -math.inf]}
    first = {"contact": None, "strain": None}
    step = LIMITS_CHUNK  # records at a time: a large lattice's strains are not all held at once
    for k in range(0, len(t), step):
        chunk = slice(k, k + step)
        if all(np.isfinite(x[chunk]).all() for x in (u, v, theta)):
            per_record = _finite_extremes(a, u[chunk], v[chunk], theta[chunk])
        else:
            per_record = _extremes(a, u[chunk], v[chunk], theta[chunk])
        for name, (rmin, rmax) in per_record.items():
            with np.errstate(invalid="ignore"):
                if np.isfinite(rmin).any():
                    ext[name] = [
                        min(ext[name][0], np.nanmin(rmin)),
                        max(ext[name][1], np.nanmax(rmax)),
                    ]
                if name == "theta":
                    past = (rmin < lo) | (rmax > hi)
                else:
                    past = (np.abs(rmin) > STRAIN_LIMIT) | (np.abs(rmax) > STRAIN_LIMIT)
            key = "contact" if name == "theta" else "strain"
            hits = np.flatnonzero(past)
            if first[key] is None and hits.size:
                first[key] = float(t[chunk][hits[0]])
    if scene.physics.contact:
        first["contact"] = None  # the scene simulates contact: touching is not a failure
    exceeded = [k for k in ("contact", "strain") if first[k] is not None]

    def finite(x: float) -> float | None:
        return float(x) if math.isfinite(x) else None

    return {
        "theta_min": finite(ext["theta"][0]),
        "theta_max": finite(ext["theta"][1]),
        "contact_limits": [lo, hi],
        "strain_min": finite(ext["strain"][0]),
        "strain_max": finite(ext["strain"][1]),
        "strain_limit": STRAIN_LIMIT,
        "exceeded": exceeded,
        "t_exceeded": min((first[k] for k in exceeded), default=None),
    }


def _extremes(
    a: float, u: np.ndarray, v: np.ndarray, theta: np.ndarray
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Per record (nt,): the smallest and largest theta and :func:`hinge_strain`, skipping
    non-finite values (NaN where a record has none)."""
    out = {}
    nt = len(theta)
    for name, x in (("theta", theta.reshape(nt, -1)), ("strain", hinge_strain(a, u, v))):
        if not x.shape[1]:  # no hinge (one square)
            out[name] = (np.full(nt, np.nan), np.full(nt, np.nan))
            continue
        x = np.where(np.isfinite(x), x, np.nan)
        with np.errstate(invalid="ignore"), warnings.catch_warnings():
            warnings.simplefilter("ignore", RuntimeWarning)  # an all-NaN record: NaN, skipped
            out[name] = (np.nanmin(x, axis=1), np.nanmax(x, axis=1))
    return out


def _finite_extremes(
    a: float, u: np.ndarray, v: np.ndarray, theta: np.ndarray
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """:func:`_extremes` of finite records, faster: the strain's extremes from those of the
    squared centre distances (the strain is monotonic in them), square roots of 2 nt numbers
    instead of one per hinge."""
    nt = len(theta)
    th = theta.reshape(nt, -1)
    d2 = [
        ((a + np.diff(u, axis=-1)) ** 2 + np.diff(v, axis=-1) ** 2).reshape(nt, -1),
        (np.diff(u, axis=-2) ** 2 + (a + np.diff(v, axis=-2)) ** 2).reshape(nt, -1),
    ]
    d2 = [x for x in d2 if x.shape[1]]  # a single row or column has one kind of hinge
    lo = np.minimum.reduce([x.min(axis=1) for x in d2]) if d2 else np.full(nt, np.nan)
    hi = np.maximum.reduce([x.max(axis=1) for x in d2]) if d2 else np.full(nt, np.nan)
    return {
        "theta": (th.min(axis=1), th.max(axis=1)),
        "strain": (np.sqrt(lo) / a - 1.0, np.sqrt(hi) / a - 1.0),
    }


def describe_limits(limits: dict[str, Any]) -> str:
    """What :func:`physical_limits` found past its limits, in words (one clause per limit)."""
    out = []
    lo, hi = limits["contact_limits"]
    if "contact" in limits["exceeded"]:
        th = limits["theta_max"] if limits["theta_max"] > hi else limits["theta_min"]
        bound = hi if th > hi else lo
        out.append(
            f"theta = {th:.3g} rad, past the contact limit {bound:.3g} rad (squares would touch)"
        )
    if "strain" in limits["exceeded"]:
        smax, smin = limits["strain_max"], limits["strain_min"]
        eps = smax if abs(smax) >= abs(smin) else smin
        out.append(f"hinge strain {eps:+.3g} (centre distance), past +-{limits['strain_limit']:g}")
    return " and ".join(out)
