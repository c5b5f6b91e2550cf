"""Model-against-paper comparisons, as tables.

:func:`paper_rows` computes every paper value of ``paper_values.toml`` that the chain,
continuum and dispersion models produce, for both variants, and :func:`markdown` renders it.
The README's value table is this output (a test regenerates it and compares).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from analysis import discrete_soliton
from analysis.paper import PaperValue, paper_value
from mjcf_gen.params import normalized_preset, preset
from models import continuum, dispersion
from models.chain import VARIANTS


@dataclass(frozen=True)
class Row:
    """One compared quantity: the paper's value and ours per variant (None: not applicable)."""

    label: str
    paper: PaperValue
    ours: dict[str, float]
    command: str
    index: int | None = None  # for list-valued paper entries

    @property
    def paper_value(self) -> float:
        v = self.paper.value
        return float(v[self.index] if self.index is not None else v)

    def agrees(self, variant: str) -> bool:
        ours = self.ours[variant]
        tol = (
            self.paper.tolerance()
            if self.index is None
            else self.paper.rtol * abs(self.paper_value)
        )
        return math.isfinite(ours) and abs(ours - self.paper_value) <= tol


def k_from_group_velocity(cg_max: float, *, speed: float, m: float, l: float) -> float:
    """(S34) solved for k: ``k = m (speed / (c_g^max 2 l))^2`` (the SM's 2l normalisation, E5)."""
    return m * (speed / (cg_max * 2.0 * l)) ** 2


def paper_rows(A: float = 0.05) -> list[Row]:
    """Every comparable paper value, with ours for the ``printed`` and ``energy`` variants.

    Normalised models use the paper's ``(25 deg, 0.073, 1.70)`` (``normalized_preset``); the
    parameter rows compare the dimensional presets ``prl2017-printed`` (column "printed") and
    ``prl2017`` (column "energy"), whose J differ (E4).
    """
    norm = normalized_preset("prl2017")
    dims = {"printed": preset("prl2017-printed"), "energy": preset("prl2017")}
    rows: list[Row] = []
    rows.append(
        Row(
            "K (derived from k, k_theta, l)",
            paper_value("parameters.K"),
            {v: dims[v].K for v in VARIANTS},
            "evs params --preset P --json",
        )
    )
    rows.append(
        Row(
            "alpha = l sqrt(m/J)",
            paper_value("parameters.alpha"),
            {v: dims[v].alpha for v in VARIANTS},
            "evs params --preset P --json",
        )
    )
    sols = {v: continuum.soliton(A, norm, v) for v in VARIANTS}
    cmd = f"evs soliton --amplitude {A} --variant V --json"
    rows.append(
        Row(
            f"c (continuum, A = {A})",
            paper_value("continuum.c_A005"),
            {v: sols[v].c for v in VARIANTS},
            cmd,
        )
    )
    rows.append(
        Row(
            f"W (continuum, A = {A})",
            paper_value("continuum.W_A005"),
            {v: sols[v].W for v in VARIANTS},
            cmd,
        )
    )
    cmd = "evs existence --variant V --json"
    rows.append(
        Row(
            "theta0_max (deg)",
            paper_value("continuum.theta0_max"),
            {v: math.degrees(continuum.theta0_max(norm, v)) for v in VARIANTS},
            cmd,
        )
    )
    rows.append(
        Row(
            "alpha_min",
            paper_value("continuum.alpha_min"),
            {v: continuum.alpha_min(norm, v) for v in VARIANTS},
            cmd,
        )
    )
    rows.append(
        Row(
            "K_max",
            paper_value("continuum.K_max"),
            {v: continuum.K_max(norm, v) for v in VARIANTS},
            cmd,
        )
    )
    runs = {v: discrete_soliton.run(A, norm, v) for v in VARIANTS}
    cmd = f"evs soliton --amplitude {A} --variant V --discrete --json"
    rows.append(
        Row(
            "c (discrete chain, theta fit)",
            paper_value("discrete_numerics.c_numeric"),
            {v: runs[v].c for v in VARIANTS},
            cmd,
        )
    )
    rows.append(
        Row(
            "W (discrete chain, theta fit)",
            paper_value("discrete_numerics.W_numeric"),
            {v: runs[v].W for v in VARIANTS},
            cmd,
        )
    )
    rows.append(
        Row(
            "W (discrete chain, U fit)",
            paper_value("discrete_numerics.W_numeric"),
            {v: runs[v].W_U for v in VARIANTS},
            cmd,
        )
    )
    bands = {v: dispersion.summary(norm, dims["energy"], v) for v in VARIANTS}
    cmd = "evs dispersion --variant V --json"
    rows.append(
        Row(
            "c_g^max, lower band (a sqrt(k/m))",
            paper_value("dispersion.cg_max_lower"),
            {v: bands[v].cg_max for v in VARIANTS},
            cmd,
        )
    )
    rows.append(
        Row(
            "upper band, lowest (Hz)",
            paper_value("dispersion.upper_band_Hz"),
            {v: bands[v].upper_band_min_Hz for v in VARIANTS},
            cmd,
            index=0,
        )
    )
    rows.append(
        Row(
            "upper band, highest (Hz)",
            paper_value("dispersion.upper_band_Hz"),
            {v: bands[v].upper_band_max_Hz for v in VARIANTS},
            cmd,
            index=1,
        )
    )
    p = dims["energy"]
    speed = float(paper_value("dispersion.cg_experiment").value)
    k_paper = paper_value("parameters.k")
    k_row = PaperValue(k_paper.key, k_paper.value, k_paper.unit, "(S34) from 29 m/s", rtol=2e-3)
    rows.append(
        Row(
            "k from (S34) and 29 m/s (N/m)",
            k_row,
            {
                v: k_from_group_velocity(bands[v].cg_max, speed=speed, m=p.m, l=p.l)
                for v in VARIANTS
            },
            cmd,
        )
    )
    return rows


def _fmt(x: float) -> str:
    if not math.isfinite(x):
        return "n/a"
    return f"{x:.5g}" if abs(x) < 1000 else f"{x:.0f}"


def markdown(rows: list[Row]) -> str:
    """The rows as a Markdown table: paper value | ours (printed) | ours (energy) | command.

    A check mark means within the tolerance of ``paper_values.toml``; a cross means outside it.
    """
    lines = [
        "| quantity | paper value | tolerance | ours (printed) | ours (energy) | command |",
        "|---|---|---|---|---|---|",
    ]
    for r in rows:
        tol = f"rtol {r.paper.rtol:g}" if r.paper.rtol is not None else f"atol {r.paper.atol:g}"
        cells = [f"{_fmt(r.ours[v])} {'✓' if r.agrees(v) else '✗'}" for v in VARIANTS[::-1]]
        lines.append(
            f"| {r.label} | {_fmt(r.paper_value)} | {tol} | {cells[0]} | {cells[1]} | "
            f"`{r.command}` |"
        )
    return "\n".join(lines) + "\n"


def report_rows(rows: list[Row]) -> list[dict[str, object]]:
    """One line per (quantity, variant): paper, ours, variant/model, deviation, tolerance,
    pass?, command."""
    out = []
    for r in rows:
        tol = f"rtol {r.paper.rtol:g}" if r.paper.rtol is not None else f"atol {r.paper.atol:g}"
        for v in VARIANTS[::-1]:
            ours = r.ours[v]
            dev = (
                (ours - r.paper_value) / r.paper_value
                if r.paper.rtol is not None
                else (ours - r.paper_value)
            )
            out.append(
                {
                    "quantity": r.label,
                    "key": r.paper.key,
                    "paper": r.paper_value,
                    "ours": ours,
                    "variant": v,
                    "deviation": dev,
                    "relative": r.paper.rtol is not None,
                    "tolerance": tol,
                    "pass": r.agrees(v),
                    "command": r.command.replace(" V ", f" {v} ").replace(
                        "--preset P",
                        f"--preset {'prl2017-printed' if v == 'printed' else 'prl2017'}",
                    ),
                }
            )
    return out


def report_markdown(rows: list[Row]) -> str:
    """The report's table: paper, ours, variant/model, deviation, tolerance, pass?, command."""
    lines = [
        "| quantity | paper | ours | variant/model | deviation | tolerance | pass? | command |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for d in report_rows(rows):
        dev = f"{d['deviation']:+.2%}" if d["relative"] else f"{d['deviation']:+.3g}"
        model = (
            d["variant"]
            if not str(d["key"]).startswith("parameters.")
            else ("prl2017-printed" if d["variant"] == "printed" else "prl2017")
        )
        lines.append(
            f"| {d['quantity']} | {_fmt(d['paper'])} | {_fmt(d['ours'])} | {model} | {dev} | "
            f"{d['tolerance']} | {'yes' if d['pass'] else 'no'} | `{d['command']}` |"
        )
    return "\n".join(lines) + "\n"
