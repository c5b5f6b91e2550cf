"""Model-against-model cross-checks and the E6 comparison, as tables.

Each cross-check runs two independent models on the same scene and reports
``max |u_a - u_b| / max |u_b|`` with the tolerance the test suite holds (the tests are in
``tests/test_engine.py``, ``test_lattice_ode.py``, ``test_build.py``, ``test_dispersion.py``
and ``test_continuum.py``). ``evs crosscheck`` prints the table; the README carries it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from analysis import discrete_soliton
from analysis.metrics import relative
from analysis.paper import TRACKED_ROW
from mjcf_gen.scene import Scene
from models import dispersion
from models.runs import load_scene, simulate
from models.trajectory import Trajectory

RECORD_PERIOD = 1 / 3000.0  # s, of the shipped scenes


def scene(name: str, overrides: dict | None = None) -> Scene:
    return load_scene(name, overrides)


@dataclass(frozen=True)
class Check:
    pair: str
    quantity: str
    difference: float
    tolerance: float | None  # None: reported, not a pass/fail bound
    command: str


def crosschecks() -> list[Check]:
    """Run every cross-check (about 10 s on 2 cores)."""
    out: list[Check] = []
    s10 = scene("sample_6x40", {"run.duration_ms": 10.0})
    ref = simulate(s10, model="lattice", rtol=1e-11, atol=1e-15)
    eng = simulate(s10, timestep=RECORD_PERIOD / 32)
    out.append(
        Check(
            "engine RK4 (dt 10.4 us) vs lattice ODE (DOP853, rtol 1e-11)",
            "6x40 sample, u over 10 ms",
            relative(eng.u, ref.u),
            1e-6,
            "pytest tests/test_engine.py::test_engine_matches_lattice_ode_full_sample",
        )
    )
    ch = scene("chain_40")
    cref = simulate(ch, model="chain", variant="energy", rtol=1e-11, atol=1e-13)
    ceng = simulate(ch, timestep=RECORD_PERIOD / 32)
    out.append(
        Check(
            "engine RK4 (mirrored chain) vs chain model, energy",
            "u over 20 ms",
            relative(ceng.u, cref.u),
            1e-6,
            "pytest tests/test_engine.py::test_engine_chain_matches_energy_chain",
        )
    )
    ch10 = scene("chain_40", {"run.duration_ms": 10.0})
    lat = simulate(ch10, model="lattice", rtol=1e-11, atol=1e-15)
    c10 = simulate(ch10, model="chain", variant="energy", rtol=1e-11, atol=1e-13)
    out.append(
        Check(
            "lattice ODE (mirrored chain) vs chain model, energy",
            "u over 10 ms",
            relative(lat.u, c10.u),
            1e-7,
            "pytest tests/test_lattice_ode.py::test_lattice_on_chain_scene_is_the_energy_chain",
        )
    )
    cpr = simulate(ch, model="chain", variant="printed", rtol=1e-11, atol=1e-13)
    out.append(
        Check(
            "engine RK4 (mirrored chain) vs chain model, printed",
            "u over 20 ms",
            relative(ceng.u, cpr.u),
            None,
            "evs run models/scenes/chain_40.toml --model chain --variant printed ...",
        )
    )
    from mjcf_gen.params import normalized_preset

    run = discrete_soliton.run(0.05, normalized_preset("prl2017"), "energy")
    out.append(
        Check(
            "continuum (f = 1) vs chain model, energy",
            "soliton speed c, A = 0.05",
            abs(run.c / run.continuum.c - 1),
            1e-2,
            "pytest tests/test_continuum.py::test_energy_speed_matches_energy_chain",
        )
    )
    norm = normalized_preset("prl2017")
    mu = np.linspace(0, math.pi, 25)
    hb = dispersion.hessian_bands(mu, norm)
    ana = dispersion.bands(mu, norm, "energy")
    folded = np.sort(np.hstack([ana, dispersion.bands(math.pi - mu, norm, "energy")]), axis=1)
    out.append(
        Check(
            "bands (S33), energy vs Hessian of the chain energy",
            "omega, sqrt(k/m)",
            float(np.abs(hb - folded).max()),
            1e-6,
            "pytest tests/test_dispersion.py::test_hessian_bands_equal_energy_bands",
        )
    )
    return out


def markdown(checks: list[Check]) -> str:
    """The cross-checks as a Markdown table."""
    lines = [
        "| model pair | quantity | difference | tolerance | command |",
        "|---|---|---|---|---|",
    ]
    for c in checks:
        tol = "reported" if c.tolerance is None else f"{c.tolerance:.0e}"
        lines.append(f"| {c.pair} | {c.quantity} | {c.difference:.1e} | {tol} | `{c.command}` |")
    return "\n".join(lines) + "\n"


@dataclass(frozen=True)
class E6Result:
    """Row 3's u_j(t) in the free 6-row sample with dofs (x, y, rz) and (x, rz), and the chain."""

    full: Trajectory
    noy: Trajectory
    chain: Trajectory
    table: list[tuple[str, float, float]]  # (pair, before 10 ms, over 20 ms)


def e6(impact: tuple[float, float] | None = None) -> E6Result:
    """The E6 comparison for the (4.10 mm, 1166 mm/s) impact, or ``impact = (u_mm, v_mm_s)``."""
    over = {}
    if impact is not None:
        t0_ms = 3.0 * impact[0] / (2.0 * impact[1]) * 1e3  # start from rest, as the scenes do
        over = {"drive.u_max_mm": impact[0], "drive.v_max_mm_s": impact[1], "drive.t0_ms": t0_ms}
    full = simulate(scene("sample_6x40", over), timestep=RECORD_PERIOD / 16)
    noy = simulate(scene("sample_6x40_noy", over), timestep=RECORD_PERIOD / 16)
    ch = simulate(scene("chain_40", over), model="chain", variant="energy")
    r = TRACKED_ROW
    early = full.t <= 10e-3 + 1e-12
    table = []
    for name, a, b in (
        ("(x, y, rz) vs (x, rz)", full.u[:, r], noy.u[:, r]),
        ("(x, rz) vs chain (energy)", noy.u[:, r], ch.u[:, 0]),
        ("(x, y, rz) vs chain (energy)", full.u[:, r], ch.u[:, 0]),
    ):
        table.append((name, relative(a[early], b[early]), relative(a, b)))
    return E6Result(full=full, noy=noy, chain=ch, table=table)


def e6_markdown(res: E6Result) -> str:
    lines = [
        "| row 3, u_j(t) | max diff / max u, t <= 10 ms | over 20 ms |",
        "|---|---|---|",
        *(f"| {n} | {a:.3f} | {b:.3f} |" for n, a, b in res.table),
    ]
    return "\n".join(lines) + "\n"
