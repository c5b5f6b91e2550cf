"""Why a fixed-step run is refused or stopped, in one place for the engine and the lattice ODE's
compiled RK4: a timestep above the integrator's stability limit (refused before the run), and a
run that diverges anyway, with its likely cause.

The cause is the timestep when it is above the limit ``LIMIT[method] / omega_max``
(:mod:`evs.mjcf_gen.stability`), and only then; at a stable timestep it is the state against the
limits of rigid squares on hinges (:func:`evs.mjcf_gen.limits.physical_limits`): the drive. A
timestep these messages suggest divides the record period (:func:`evs.mjcf_gen.build.auto_timestep`,
half the limit rounded down to ``period / n``) and is written in full (``repr``), so that it can
be typed back in.
"""

from __future__ import annotations

import math

from evs.mjcf_gen.build import auto_timestep
from evs.mjcf_gen.limits import describe_limits, physical_limits
from evs.mjcf_gen.scene import Scene
from evs.mjcf_gen.stability import (  # is_above, UnstableTimestepError: re-exported here
    LIMIT,
    UnstableTimestepError,
    is_above,
)


class DivergenceError(RuntimeError):
    """The integration blew up; the message names time, timestep and the likely cause."""


def energy_bound(scene: Scene) -> float:
    """Kinetic energy, J, above which a state counts as diverged: ``n_squares k a^2`` (every
    square with the energy of a spring stretched by a whole lattice spacing)."""
    p = scene.params
    return scene.rows * scene.columns * p.k * p.a**2


def stability_limit(method: str, omega_max: float) -> float:
    """The largest stable timestep, s: ``LIMIT[method] / omega_max`` (infinite without a free
    dof, omega_max = 0)."""
    return LIMIT[method] / omega_max if omega_max > 0 else math.inf


def stable_suggestion(limit: float, record_rate_hz: float) -> str:
    """A stable timestep that divides the record period, in words: ``'<repr> s (T_rec/n)'``,
    either of which ``--timestep`` takes back, from :func:`evs.mjcf_gen.build.auto_timestep`
    (half the limit, rounded down to period/n)."""
    period = 1.0 / record_rate_hz
    dt = auto_timestep(limit, record_rate_hz)
    return f"{dt!r} s (T_rec/{round(period / dt)})"


def unstable_timestep(
    dt: float, *, method: str, omega_max: float, record_rate_hz: float, offer_auto: bool
) -> UnstableTimestepError:
    """The refusal of ``dt`` (s), above ``method``'s limit ``LIMIT[method] / omega_max``: the
    limit, and a stable timestep that divides the record period (``offer_auto``: or 'auto', for
    a model that takes it)."""
    limit = stability_limit(method, omega_max)
    return UnstableTimestepError(
        f"timestep {dt:.4g} s is above the {method} stability limit {limit:.4g} s "
        f"({LIMIT[method]:.3g}/omega_max, omega_max = {omega_max:.5g} rad/s): allowed timestep "
        f"<= {limit:.4g} s, e.g. {stable_suggestion(limit, record_rate_hz)}"
        + (" or 'auto'" if offer_auto else "")
    )


def timestep_cause(dt: float, *, method: str, omega_max: float, record_rate_hz: float) -> str:
    """The clause that names a timestep above the limit as the cause (for a divergence or a
    run past the physical limits)."""
    limit = stability_limit(method, omega_max)
    return (
        f"the timestep {dt:.4g} s is above the {method} stability limit {limit:.4g} s: use e.g. "
        f"{stable_suggestion(limit, record_rate_hz)}"
    )


def divergence(
    scene: Scene,
    t: float,
    dt: float,
    why: str,
    *,
    method: str,
    omega_max: float,
    auto: bool,
    records: tuple,
    offer_auto: bool = False,
) -> DivergenceError:
    """The error for a divergence at ``t`` (s) with timestep ``dt`` (s), ``why`` in words, and
    its likely cause: a timestep above the stability limit, else (``auto``, the timestep the
    scene's "auto" chose, or a stable one) the state in ``records`` (t, u, v, theta so far)
    against the contact and strain limits. ``offer_auto``: the model takes timestep = 'auto'."""
    limit = stability_limit(method, omega_max)
    head = f"simulation diverged at t = {t * 1e3:.4g} ms ({why}) with timestep {dt:.4g} s"
    if is_above(dt, limit):
        cause = timestep_cause(
            dt, method=method, omega_max=omega_max, record_rate_hz=scene.run.record_rate_hz
        )
        return DivergenceError(f"{head}; {cause}" + (" or timestep = 'auto'" if offer_auto else ""))
    head += f" ({'auto' if auto else 'given'}; the {method} stability limit is {limit:.4g} s)"
    lim = physical_limits(scene, *records)
    if not lim["exceeded"]:
        lo, hi = lim["contact_limits"]
        return DivergenceError(
            f"{head}: the state stayed inside the contact limits ({lo:.3g} < theta < {hi:.3g} "
            f"rad; theta {lim['theta_min']:.3g} to {lim['theta_max']:.3g}) and the strain limit "
            f"(+-{lim['strain_limit']:g}): try a smaller timestep, e.g. {0.5 * dt!r} s"
        )
    drive = ", ".join(f"{k} = {v!r}" for k, v in scene.raw.get("drive", {}).items() if k != "kind")
    cause = (
        "is too strong for a model without contact"
        if "contact" in lim["exceeded"]
        else "stretches the hinges far past what vertex springs describe"
    )
    return DivergenceError(
        f"{head}: not the timestep: by then {describe_limits(lim)}: the drive "
        f"({scene.drive.kind}{': ' + drive if drive else ''}) {cause}"
    )
