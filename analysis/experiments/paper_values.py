"""The paper's values against ours, as tables.

:func:`paper_rows` computes every paper value of ``paper_values.toml`` that the chain,
continuum and dispersion models produce, for both variants, and :func:`markdown` renders it.
The value table of docs/results.md is this output (a test regenerates it and compares); the
report's (:func:`report_markdown`) has one line per value and column, with the deviation.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from operator import attrgetter
from types import SimpleNamespace
from typing import Any

from evs.analysis.experiments.result import Result as _Result
from evs.analysis.paper import PaperValue, k_from_s34, paper_value
from evs.analysis.procedures import discrete_soliton
from evs.mjcf_gen.params import normalized_preset, preset
from evs.models import continuum, dispersion
from evs.models.chain import COMPARED

VARIANTS = COMPARED[::-1]  # the energy chain, then (S8) as printed


@dataclass(frozen=True)
class Row:
    """One compared quantity: the paper's (scalar) value and ours per variant."""

    label: str
    paper: PaperValue
    ours: dict[str, float]
    command: str
    columns: str = "variant"  # "variant" or "preset"
    expected: dict[str, str] = field(default_factory=dict)  # variant -> why a miss is expected

    @property
    def paper_value(self) -> float:
        return float(self.paper.value)

    def agrees(self, variant: str) -> bool:
        return self.paper.agrees(self.ours[variant])


def _sources(A: float) -> dict[str, Callable[[str], Any]]:
    """What each row reads, per variant: the dimensional preset (column "printed" is
    ``prl2017-printed``, "energy" is ``prl2017``: their J differ, E4), the continuum soliton
    (9)-(11) at amplitude A, the existence limits (S25), the discrete chain driven by the
    printed soliton (as the paper says it drove its chain; every pairing is in
    :mod:`evs.analysis.experiments.pairings`), and the bands (S33), all on the paper's
    normalised ``(25 deg, 0.073, 1.70)``."""
    norm = normalized_preset("prl2017")
    dims = {"printed": preset("prl2017-printed"), "energy": preset("prl2017")}
    return {
        "preset": dims.__getitem__,
        "soliton": lambda v: continuum.soliton(A, norm, v),
        "existence": lambda v: SimpleNamespace(
            theta0_max=math.degrees(continuum.theta0_max(norm, v)),
            alpha_min=continuum.alpha_min(norm, v),
            K_max=continuum.K_max(norm, v),
        ),
        "chain": lambda v: discrete_soliton.run(A, norm, v, soliton_variant="printed"),
        "bands": lambda v: dispersion.summary(norm, dims["energy"], v),
    }


def _k_from_s34(bands) -> float:
    return k_from_s34(bands.cg_max, preset("prl2017"))


@dataclass(frozen=True)
class Entry:
    """A row of :data:`ROWS`: ``ours(source(variant))`` against the paper value ``key`` (its
    element ``index`` for a list; ``rtol`` and ``source_note`` override the file's)."""

    label: str
    key: str
    source: str
    ours: Callable[[Any], float]
    command: str
    index: int | None = None
    rtol: float | None = None
    source_note: str | None = None
    # the columns compare the two presets (parameter rows) or the two chain variants
    columns: str = "variant"
    # why a miss is expected, per column; a miss without a reason is a real one
    expected: tuple[tuple[str, str], ...] = ()


# Why a miss is expected. The paper's continuum, discrete and band values come from the
# printed (S8) (E3: the energy chain, f = 1, is another model); its alpha from J = 22.04 g mm^2,
# not the printed 18.11 (E4); k from (S34) inherits the variant's c_g^max as 1/c_g^2.
_PRINTED_ONLY = (("energy", "the paper's value is the printed (S8)'s; the energy chain (E3) "
                  "is another model"),)  # fmt: skip
PRESET_OF = {"printed": "prl2017-printed", "energy": "prl2017"}  # the parameter rows' columns
_SOLITON = "evs soliton --amplitude {A} --variant V --json"
_EXISTENCE = "evs existence --variant V --json"
_CHAIN = "evs soliton --amplitude {A} --variant V --discrete --soliton-variant printed --json"
# The paper does not say which profile its W comes from: the printed chain's displacement front
# matches it, and so does the energy chain's rotation pulse (experiments.pairings).
_ONE_FIT = "the paper's W is matched by {other}; it does not say which profile it fitted"
_BANDS = "evs dispersion --variant V --json"

ROWS: tuple[Entry, ...] = (
    Entry("K (derived from k, k_theta, l)", "parameters.K", "preset", attrgetter("K"),
          "evs params --preset P --json", columns="preset"),
    Entry("alpha = l sqrt(m/J)", "parameters.alpha", "preset", attrgetter("alpha"),
          "evs params --preset P --json", columns="preset",
          expected=(("printed", "the printed J = 18.11 g mm^2 does not give the printed "
                     "alpha = 1.70 (E4)"),)),
    Entry("c (continuum, A = {A})", "continuum.c_A005", "soliton", attrgetter("c"), _SOLITON,
          expected=_PRINTED_ONLY),
    Entry("W (continuum, A = {A})", "continuum.W_A005", "soliton", attrgetter("W"), _SOLITON,
          expected=_PRINTED_ONLY),
    Entry("theta0_max (deg)", "continuum.theta0_max", "existence", attrgetter("theta0_max"),
          _EXISTENCE, expected=_PRINTED_ONLY),
    Entry("alpha_min", "continuum.alpha_min", "existence", attrgetter("alpha_min"), _EXISTENCE,
          expected=_PRINTED_ONLY),
    Entry("K_max", "continuum.K_max", "existence", attrgetter("K_max"), _EXISTENCE,
          expected=_PRINTED_ONLY),
    Entry("c (discrete chain, theta fit)", "discrete_numerics.c_numeric", "chain",
          attrgetter("c"), _CHAIN),
    Entry("W (discrete chain, theta fit)", "discrete_numerics.W_numeric", "chain",
          attrgetter("W"), _CHAIN,
          expected=(("printed", _ONE_FIT.format(other="this chain's U fit")),)),
    Entry("W (discrete chain, U fit)", "discrete_numerics.W_numeric", "chain",
          attrgetter("W_U"), _CHAIN,
          expected=(("energy", _ONE_FIT.format(other="this chain's theta fit")),)),
    Entry("c_g^max, lower band (a sqrt(k/m))", "dispersion.cg_max_lower", "bands",
          attrgetter("cg_max"), _BANDS, expected=_PRINTED_ONLY),
    Entry("upper band, lowest (Hz)", "dispersion.upper_band_Hz", "bands",
          attrgetter("upper_band_min_Hz"), _BANDS, index=0),
    Entry("upper band, highest (Hz)", "dispersion.upper_band_Hz", "bands",
          attrgetter("upper_band_max_Hz"), _BANDS, index=1),
    Entry("k from (S34) and 29 m/s (N/m)", "parameters.k", "bands", _k_from_s34, _BANDS,
          rtol=2e-3, source_note="(S34) from 29 m/s",
          expected=(("energy", "k goes as 1/c_g^max^2 and the paper's c_g^max is the printed "
                     "(S8)'s"),)),
)  # fmt: skip


def _paper(e: Entry) -> PaperValue:
    """The paper value of an entry as a scalar, with the entry's overrides."""
    pv = paper_value(e.key)
    value = pv.value if e.index is None else pv.value[e.index]
    return replace(
        pv,
        value=value,
        rtol=e.rtol if e.rtol is not None else pv.rtol,
        source=e.source_note or pv.source,
    )


def paper_rows(A: float = 0.05) -> list[Row]:
    """Every comparable paper value of :data:`ROWS`, with ours for the ``printed`` and
    ``energy`` variants; each source is computed once per variant."""
    sources = _sources(A)
    made: dict[tuple[str, str], Any] = {}

    def source(name: str, v: str) -> Any:
        if (name, v) not in made:
            made[name, v] = sources[name](v)
        return made[name, v]

    return [
        Row(
            e.label.format(A=A),
            _paper(e),
            {v: float(e.ours(source(e.source, v))) for v in VARIANTS},
            e.command.format(A=A),
            e.columns,
            dict(e.expected),
        )
        for e in ROWS
    ]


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
            dev = r.paper.deviation(ours)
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
                    "column": PRESET_OF[v] if r.columns == "preset" else v,
                    "expected": "" if r.agrees(v) else r.expected.get(v, "no: not explained"),
                    "command": r.command.replace(" V ", f" {v} ").replace(
                        "--preset P", f"--preset {PRESET_OF[v]}"
                    ),
                }
            )
    return out


def report_markdown(rows: list[Row]) -> str:
    """The report's table: paper, ours, variant/model, deviation, tolerance, pass?, and for a
    miss whether it is expected (with the reason), command."""
    lines = [
        "| quantity | paper | ours | variant/model | deviation | tolerance | pass? | expected? "
        "| command |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for d in report_rows(rows):
        dev = f"{d['deviation']:+.2%}" if d["relative"] else f"{d['deviation']:+.3g}"
        expected = d["expected"] if d["expected"].startswith("no") else (
            f"yes: {d['expected']}" if d["expected"] else ""
        )  # fmt: skip
        lines.append(
            f"| {d['quantity']} | {_fmt(d['paper'])} | {_fmt(d['ours'])} | {d['column']} | "
            f"{dev} | {d['tolerance']} | {'yes' if d['pass'] else 'no'} | {expected} | "
            f"`{d['command']}` |"
        )
    return "\n".join(lines) + "\n"


# Entries of paper_values.toml that are inputs or experimental settings, not model outputs
UNPRODUCED = {
    "parameters.theta0, l, m, J, k, k_theta, copper_radius, rows, columns": "inputs (the presets)",
    "continuum.A_contact": "a definition (pi/4 - theta0), used as the amplitude limit",
    "experiments.* but damping_effect": "experimental settings (impacts, times, camera rate)",
    "sech_input.B_values": "inputs of Fig. S7",
    "quasistatic.shear_modulus": "the FE model's material (ABAQUS); this project has no FE model",
}


@dataclass(frozen=True)
class Result(_Result):
    """Every comparable paper value with ours, per variant (:func:`paper_rows`)."""

    rows: tuple[Row, ...]

    def markdown(self) -> str:
        return markdown(list(self.rows))

    def summary(self) -> dict[str, int]:
        """Lines of the report's table (a value and a column each): within tolerance, missed
        for a stated reason, missed without one."""
        lines = report_rows(list(self.rows))
        passed = sum(d["pass"] for d in lines)
        expected = sum(not d["pass"] and not d["expected"].startswith("no") for d in lines)
        return {"lines": len(lines), "within": passed, "expected": expected,
                "unexplained": len(lines) - passed - expected}  # fmt: skip

    def section(self) -> str:
        n = self.summary()
        unproduced = "\n".join(f"- `{k}`: {why}" for k, why in UNPRODUCED.items())
        return (
            f"{n['lines']} lines (a value and a column each): {n['within']} within tolerance, "
            f"{n['expected']} expected misses, {n['unexplained']} unexplained. *pass?*: within "
            "the tolerance of `paper_values.toml` (the project's tolerances, not the paper's). "
            "*deviation*: ours against the paper's, relative (in %) for a value with an rtol, "
            "absolute (in the value's unit) for one with an atol.\n\n"
            f"{report_markdown(list(self.rows))}\nPaper values no model produces:\n\n{unproduced}\n"
        )

    def to_json(self) -> dict[str, Any]:
        return {"rows": report_rows(list(self.rows))}


def compute(A: float = 0.05) -> Result:
    """The paper's values and ours at soliton amplitude A (:func:`paper_rows`)."""
    return Result(tuple(paper_rows(A)))
