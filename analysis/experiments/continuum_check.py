"""A continuum derived from the chain, not copied from the SM: (S13) against the chain's forces.

Three checks, each of them independent of the others (docs/physics.md, "The continuum limit,
derived from the chain", and errata E8, E9):

1. **The coefficients.** The long-wave expansion of the chain's own right-hand side
   (:meth:`evs.models.chain.Chain.accelerations`), measured term by term on smooth fields
   (:mod:`evs.analysis.procedures.taylor`), against the derivation
   (:func:`evs.models.longwave.derived`) and against (S13) as printed
   (:func:`evs.models.longwave.printed_S13`).
2. **The linear dispersion.** ``c_p(mu) = c_lin - gamma mu^2`` of the lower band (S33)
   (:mod:`evs.models.dispersion`) against the gamma that each continuum's travelling-wave
   reduction implies (:func:`evs.models.longwave.dispersion_gamma`).
3. **Along the paper's cut.** c and W of the discrete chain (the committed maps
   ``cut-<variant>-25`` of :mod:`evs.analysis.procedures.maps`, read through
   :func:`evs.analysis.procedures.maps.result_of`: computed into the cache if missing, a few
   seconds) against (S24) and against the derived continuum's travelling wave
   (:func:`evs.models.longwave.reduce`), at the drive's A and at the fitted A'. Then the chain
   launched with each continuum's own soliton at :data:`LAUNCH_A` (compiled RK4, the maps'
   settings; fits at T = 10, 20, 30 after the peak passes), to see which speed the chain's pulse
   keeps and whether its width can tell the two apart.

Runs in about 2 s on 2 cores with the cut's maps in the cache and the chain's RK4 compiled;
from a cold cache (the maps computed, the RK4 compiled) about 20 s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from scipy.optimize import brentq

from evs.analysis.experiments import fig3_discrete_cut
from evs.analysis.experiments.result import Result as _Result
from evs.analysis.experiments.result import plain
from evs.analysis.procedures import maps
from evs.analysis.procedures.map_points import norm_at
from evs.analysis.procedures.maps import Map
from evs.analysis.procedures.taylor import (
    EPS0,
    LEVELS,
    N0,
    PROBES,
    SYMMETRY_ZEROS,
    bands_gamma,
    measure,
)
from evs.analysis.procedures.wave_launch import LAUNCHES, Launch, launch
from evs.mjcf_gen.params import Normalized, normalized_preset
from evs.models import continuum, dispersion, longwave
from evs.models.chain import COMPARED

VARIANTS = COMPARED  # printed first, as the paper
# where a derived coefficient differs from (S13): the erratum that says why
ERRATA = {
    "U.theta_X": "E3",
    "U.theta*theta_X": "E8",
    "theta.theta^2": "E8",
    "U.U_XXXX": "E9",
    "U.theta_XXX": "E9",
    "theta.U_XXX": "E9",
}
# printed and derived agree where they differ by less than this: the numbers are the same
# expressions in floating point, and anything that differs, differs by 1e-2 or more
SAME = 1e-12
MU = np.linspace(0.0, 0.8, 81)  # the figure's wavenumbers (rad per square)
LAUNCH_A = (0.01, 0.05, 0.2)


@dataclass(frozen=True)
class Coefficient:
    """One term of one variant: (S13) as printed (its f as the variant's, E3), derived, and
    measured on the chain's forces with its error; ``note``: ``agrees`` or the erratum."""

    variant: str
    key: str
    term: str
    equation: str
    printed: float
    derived: float
    numerical: float
    error: float
    note: str


def coefficients(norm: Normalized) -> tuple[list[Coefficient], dict[str, dict[str, float]]]:
    """Every term of :data:`PROBES` for each variant, and the terms the reflection forbids
    (variant -> term -> measured value)."""
    rows, zeros = [], {}
    for v in VARIANTS:
        der, pr = longwave.derived(norm, v), longwave.printed_S13(norm)
        for key, (eq, factors) in PROBES.items():
            num, err = measure(norm, v, eq, factors)
            same = abs(pr[key] - der[key]) < SAME
            note = "agrees" if same else ERRATA[key]
            term = longwave.TERMS[key][1]
            rows.append(Coefficient(v, key, term, eq, pr[key], der[key], num, err, note))
        zeros[v] = {k: measure(norm, v, eq, f)[0] for k, (eq, f) in SYMMETRY_ZEROS.items()}
    return rows, zeros


# where existence over every amplitude (the SM's reading of (S25)) is searched: the grid on
# which its switches are bracketed, and the brackets of the bands' gamma = 0
EXISTENCE_GRID = {
    "theta0": np.radians(np.linspace(0.5, 44.9, 90)),
    "K": np.linspace(0.0005, 1.0, 100),
    "alpha": np.linspace(0.05, 20.0, 100),
}
GAMMA_ZERO_BRACKET = {
    "theta0": (np.radians(2.0), np.radians(20.0)),
    "K": (0.05, 0.35),
    "alpha": (0.3, 1.5),
}


def existence(norm: Normalized, variant: str) -> dict[str, dict[str, list[str]]]:
    """Where a wave exists at every amplitude below pi/4 - theta0, along theta0 (deg), K and
    alpha from ``norm``: the bounds (``"<= x"``, ``">= x"``) for (S13) as printed (that is
    (S24), (S25)) and for the derived continuum, and where the chain's own lower band (S33)
    changes the sign of gamma (``"= x"``)."""

    def text(axis: str, x: float, op: str) -> str:
        return f"{op} {math.degrees(x):.4g}°" if axis == "theta0" else f"{op} {x:.4g}"

    out: dict[str, dict[str, list[str]]] = {}
    for name, of in (("S24", longwave.printed_S13), ("derived", longwave.derived)):
        out[name] = {}
        for axis, grid in EXISTENCE_GRID.items():
            edges = longwave.existence_edges(lambda p, of=of: of(p, variant), norm, axis, grid)
            out[name][axis] = [text(axis, x, "≤" if below else "≥") for x, below in edges]
    out["bands_gamma_zero"] = {}
    for axis, (lo, hi) in GAMMA_ZERO_BRACKET.items():

        def gamma(x: float, axis: str = axis) -> float:
            return bands_gamma(replace(norm, **{axis: float(x)}), variant)[0]

        zero = gamma(lo) * gamma(hi) < 0
        out["bands_gamma_zero"][axis] = (
            [text(axis, brentq(gamma, lo, hi, xtol=1e-10), "=")] if zero else []
        )
    return out


@dataclass(frozen=True)
class Cut:
    """One variant along the paper's cut (arrays over the cut's amplitudes A): the chain's
    fits (c, W of the theta and the U fit, the fitted amplitude ``A_fit``) and each continuum's
    c and W at the drive's A (``c_S24``, ``W_S24``, ``c_derived``, ``W_derived``) and c at the
    fitted amplitude (``c_S24_fit``, ``c_derived_fit``)."""

    A: np.ndarray
    A_fit: np.ndarray
    c: np.ndarray
    W: np.ndarray
    W_U: np.ndarray
    c_S24: np.ndarray
    W_S24: np.ndarray
    c_derived: np.ndarray
    W_derived: np.ndarray
    c_S24_fit: np.ndarray
    c_derived_fit: np.ndarray

    def deviation(self, quantity: str, continuum_name: str, *, fit: bool = False) -> np.ndarray:
        """``discrete / continuum - 1`` of ``c``, ``W`` or ``W_U`` against ``S24`` or
        ``derived`` (c only: at the fitted amplitude with ``fit``)."""
        model = "W" if quantity == "W_U" else quantity
        ref = getattr(self, f"{model}_{continuum_name}" + ("_fit" if fit else ""))
        return getattr(self, quantity) / ref - 1.0


def cut_of(m: Map, norm: Normalized) -> Cut:
    """The :class:`Cut` of one committed cut map (its one row)."""
    ok = m.ok[0]
    if not ok.all():
        raise ValueError(f"{m.spec.name}: {int((~ok).sum())} points not fitted")
    A, A_fit = m.A, m["amplitude"][0]
    printed = longwave.printed_S13(norm, m.spec.variant)
    der = longwave.derived(norm, m.spec.variant)
    s24, d = longwave.reduce(printed, A), longwave.reduce(der, A)
    return Cut(
        A=A,
        A_fit=A_fit,
        c=m["c"][0],
        W=m["W"][0],
        W_U=m["W_U"][0],
        c_S24=s24.c,
        W_S24=s24.W,
        c_derived=d.c,
        W_derived=d.W,
        c_S24_fit=longwave.reduce(printed, A_fit).c,
        c_derived_fit=longwave.reduce(der, A_fit).c,
    )


def launches(norm: Normalized) -> list[Launch]:
    """Each variant's chain launched at :data:`LAUNCH_A` with the (S24) soliton, the derived
    wave with (11)'s U profile, and the derived wave with its own (:data:`LAUNCHES`)."""
    out = []
    for v in VARIANTS:
        for A in LAUNCH_A:
            out.append(launch(continuum.soliton(A, norm, v), norm, LAUNCHES[0]))
            out += [launch(longwave.soliton(A, norm, v), norm, name) for name in LAUNCHES[1:]]
    return out


def _pct(x: float, digits: int = 2) -> str:
    return f"{100 * x:+.{digits}f}%"


@dataclass(frozen=True)
class Result(_Result):
    """The three checks (module docstring): the coefficient rows, the forbidden terms' measured
    values (variant -> term -> value), gamma (variant -> chain / S13 / derived), the cuts
    (variant -> :class:`Cut`), whether the chain's coefficients cut down to (S13)'s terms give a
    wave of positive A anywhere on the cut (``kept_exists``) or of negative A at every -A
    (``kept_negative``), with the largest Q of the former, the travelling wave's dispersion
    factor ((S13), derived), the launches, and the lower band's phase velocity on ``mu`` with
    the long-wave speed (for the figure)."""

    figures = ("continuum_check",)

    norm: Normalized
    coefficients: list[Coefficient]
    symmetry_zeros: dict[str, dict[str, float]]
    gamma: dict[str, dict[str, float]]
    cuts: dict[str, Cut]
    kept_exists: dict[str, bool]
    kept_negative: dict[str, bool]
    kept_Q_max: dict[str, float]
    dispersion_factor: dict[str, tuple[float, float]]
    launches: list[Launch]
    mu: np.ndarray
    phase_velocity: dict[str, np.ndarray]
    longwave_speed: dict[str, float]
    existence: dict[str, dict[str, dict[str, list[str]]]]

    # ---- summaries ----------------------------------------------------------------------
    def largest_numerical_difference(self) -> float:
        """The largest ``|numerical - derived|`` over every term and variant (the forbidden
        terms included, whose derived value is 0)."""
        d = [abs(r.numerical - r.derived) for r in self.coefficients]
        d += [abs(x) for z in self.symmetry_zeros.values() for x in z.values()]
        return max(d)

    def largest_error(self) -> float:
        """The largest extrapolation error of a measured coefficient."""
        return max(r.error for r in self.coefficients)

    def largest(
        self, variant: str, quantity: str, name: str, *, fit: bool = False
    ) -> tuple[float, float]:
        """``(deviation, A)`` where ``|discrete / continuum - 1|`` is largest along the cut."""
        cut = self.cuts[variant]
        dev = cut.deviation(quantity, name, fit=fit)
        k = int(np.nanargmax(np.abs(dev)))
        return float(dev[k]), float(cut.A[k])

    def continuum_part(self, variant: str, *, fit: bool = False) -> tuple[float, float, float]:
        """Where c deviates most from (S24) along the cut (at the drive's A, or with ``fit`` at
        the fitted A'): ``(c / c_S24 - 1, c_derived / c_S24 - 1, c / c_derived - 1)``, the
        deviation, the continuum's own part of it (the derived continuum against (S24)) and
        what is left."""
        cut = self.cuts[variant]
        k = int(np.argmax(np.abs(cut.deviation("c", "S24", fit=fit))))
        s24 = (cut.c_S24_fit if fit else cut.c_S24)[k]
        der = (cut.c_derived_fit if fit else cut.c_derived)[k]
        return float(cut.c[k] / s24 - 1), float(der / s24 - 1), float(cut.c[k] / der - 1)

    # ---- tables ---------------------------------------------------------------------------
    def coefficient_table(self) -> str:
        """The terms: (S13) as printed, derived (its value in each variant), and the chain's
        forces against the derivation."""
        by = {(r.variant, r.key): r for r in self.coefficients}
        head = (
            "| equation | term | (S13) as printed | derived | derived, printed | derived, energy "
            "| chain's forces − derived, largest | (S13) against the derivation |"
        )
        lines = [head, "|---|---|---|---|---|---|---|---|"]
        for key, (eq, term) in longwave.TERMS.items():
            rows = [by[(v, key)] for v in VARIANTS]
            d = max(abs(r.numerical - r.derived) for r in rows)
            notes = {r.variant: r.note for r in rows}
            note = notes["printed"]
            if notes["energy"] != notes["printed"]:
                note = f"printed: {notes['printed']}; energy: {notes['energy']} (f = 1)"
            derived, printed = longwave.FORMULAS[key]
            values = " | ".join(f"{by[(v, key)].derived:.6g}" for v in VARIANTS)
            lines.append(
                f"| {eq}_TT | {term} | {printed} | {derived} | {values} | {d:.1e} | {note} |"
            )
        return "\n".join(lines)

    def consequence_table(self) -> str:
        """gamma of the lower band, and the cut's largest deviations from each continuum."""
        g = self.gamma

        def row(label: str, cell) -> str:
            return f"| {label} | " + " | ".join(cell(v) for v in VARIANTS) + " |"

        def dev(q: str, name: str, fit: bool = False, digits: int = 3):
            def cell(v: str) -> str:
                d, A = self.largest(v, q, name, fit=fit)
                return f"{_pct(d, digits)} at A = {A:.2g}"

            return cell

        def part(fit: bool):
            def cell(v: str) -> str:
                total, own, rest = self.continuum_part(v, fit=fit)
                return f"{_pct(total, 3)} = {_pct(own, 3)} (continuum) {_pct(rest, 3)} (left)"

            return cell

        lines = [
            "| | printed | energy |",
            "|---|---|---|",
            row(
                "γ of the lower band, c_p = c_lin − γ μ², chain (S33)",
                lambda v: f"{g[v]['chain']:.5f}",
            ),
        ]
        for name, label in (("S13", "(S13)'s"), ("derived", "the derived continuum's")):
            lines.append(
                row(
                    f"γ from {label} travelling-wave reduction",
                    lambda v, n=name: f"{g[v][n]:.5f} ({_pct(g[v][n] / g[v]['chain'] - 1, 3)})",
                )
            )
        lines.append(
            row(
                "the reduction's dispersion factor at c_lin: (S13), derived",
                lambda v: " → ".join(f"{x:.4f}" for x in self.dispersion_factor[v]),
            )
        )
        models = (("S24", "(S24)"), ("derived", "the derived continuum"))
        for name, label in models:
            lines.append(row(f"c on the cut: largest c / c_model − 1, {label}", dev("c", name)))
        for name, label in models:
            lines.append(row(f"the same at the fitted amplitude A′, {label}", dev("c", name, True)))
        lines.append(
            row(
                "where c deviates most from (S24): that deviation, the continuum's part "
                "(c_derived / c_S24 − 1) and what is left",
                part(False),
            )
        )
        lines.append(row("the same at the fitted amplitude A′", part(True)))
        for q, label in (("W_U", "W (U fit)"), ("W", "W (θ fit)")):
            for name, mlabel in models:
                lines.append(
                    row(f"{label} on the cut: largest deviation, {mlabel}", dev(q, name, digits=2))
                )
        return "\n".join(lines)

    def existence_table(self) -> str:
        """Where a wave exists at every A < pi/4 - theta0, the others at the paper's values."""
        lines = [
            "| variant | along | (S24), (S25) | derived continuum | chain's lower band: γ = 0 |",
            "|---|---|---|---|---|",
        ]
        for v in VARIANTS:
            e = self.existence[v]
            for axis in EXISTENCE_GRID:
                cells = [
                    ", ".join(e[k][axis]) or "none" for k in ("S24", "derived", "bands_gamma_zero")
                ]
                lines.append(f"| {v} | {axis} | " + " | ".join(cells) + " |")
        return "\n".join(lines)

    def launch_table(self) -> str:
        """The chain launched with each continuum's soliton."""
        lines = [
            "| variant | A | launched with | c model | chain's c | W model | chain's W, U fit "
            "| chain's W, θ fit | A′ / A − 1 |",
            "|---|---|---|---|---|---|---|---|---|",
        ]
        for s in self.launches:
            lines.append(
                f"| {s.variant} | {s.A:g} | {s.continuum} | {s.c_model:.5f} | {s.c:.5f} "
                f"({_pct(s.c / s.c_model - 1, 3)}) | {s.W_model:.3f} | {s.W_U:.3f} "
                f"({_pct(s.W_U / s.W_model - 1)}) | {s.W:.3f} ({_pct(s.W / s.W_model - 1)}) "
                f"| {_pct(s.A_fit / s.A - 1)} |"
            )
        return "\n".join(lines)

    def markdown(self) -> str:
        n = len(self.coefficients) // len(VARIANTS)
        return "\n".join(
            [
                f"The {n} terms of the long-wave continuum at (θ0, K, α) = "
                f"({math.degrees(self.norm.theta0):g}°, {self.norm.K:g}, {self.norm.alpha:g}), "
                "each the factor of its term on the right-hand side of U_TT = … or θ_TT = … "
                "(α² included; f = 1 − K printed, 1 energy). The chain's forces: "
                f"{LEVELS} levels from eps = {EPS0:g} on a ring of {N0} squares, largest "
                f"extrapolation error {self.largest_error():.1e}; the terms that the "
                "reflection X → −X forbids measure at most "
                f"{max(abs(x) for z in self.symmetry_zeros.values() for x in z.values()):.1e}.",
                "",
                self.coefficient_table(),
                "",
                "What the differences do, and the paper's cut (A from "
                f"{self.cuts[VARIANTS[0]].A[0]:g} to {self.cuts[VARIANTS[0]].A[-1]:.2g}, "
                "the committed maps `cut-<variant>-25`):",
                "",
                self.consequence_table(),
                "",
                "Existence at every amplitude A < π/4 − θ0 ((S25) as the SM reads it), one "
                "parameter varied from the paper's point (θ0 from 0.5° to 44.9°, K to 1, α to "
                "20): the bounds, and where the chain's own lower band changes the sign of γ:",
                "",
                self.existence_table(),
                "",
                "The chain launched with each continuum's soliton (fits at T = 10, 20, 30):",
                "",
                self.launch_table(),
                "",
            ]
        )

    def launched(self, variant: str, name: str, A: float) -> Launch:
        """The launch of ``variant``'s chain with ``name`` (:data:`LAUNCHES`) at amplitude A."""
        for s in self.launches:
            if (s.variant, s.continuum, s.A) == (variant, name, A):
                return s
        raise KeyError((variant, name, A))

    def section(self) -> str:
        total, part, rest = self.continuum_part("printed")
        _, A_max = self.largest("printed", "c", "S24")
        ftotal, fpart, frest = self.continuum_part("printed", fit=True)
        d_der = {v: self.largest(v, "c", "derived")[0] for v in VARIANTS}
        kept = ", ".join(f"{v} {self.kept_Q_max[v]:.3g}" for v in VARIANTS)
        negative = (
            "waves of negative A only" if all(self.kept_negative.values()) else "nor of A < 0"
        )
        g = self.gamma["printed"]
        e = self.existence["printed"]
        k = int(np.argmax(np.abs(self.cuts["printed"].deviation("c", "S24", fit=True))))
        W_k = self.cuts["printed"].W[k]
        A = LAUNCH_A[1]
        s24, der = self.launched("printed", "S24", A), self.launched("printed", "derived", A)

        def dev(s: Launch) -> str:
            return (
                f"c {_pct(s.c / s.c_model - 1, 3)}, W {_pct(s.W / s.W_model - 1)}, "
                f"amplitude {_pct(s.A_fit / s.A - 1)}"
            )

        return (
            "The continuum (S13) is derived again from the chain (S8) (docs/physics.md, "
            '"The continuum limit, derived from the chain"), and each coefficient is measured '
            "on the chain's own forces: measured and derived agree to "
            f"{self.largest_numerical_difference():.1e}. Of (S13)'s seven terms six agree with "
            "the derivation (for the energy chain the coupling has f = 1, by design: E3). The θ² "
            "term is −6 α² sin 2θ0, not −4 α² sin 2θ0, and the same truncation of (S12) drops "
            "f θ θ_X from the U equation (E8). (S13) also leaves out U_XXXX/12, "
            "f tan θ0 θ_XXX/6 and −(α²/3) sin 2θ0 U_XXX, which enter the travelling wave at the "
            "order of the terms it keeps (E9): the travelling wave of (S13) has the lower band's "
            f"γ {_pct(g['S13'] / g['chain'] - 1, 0)} off, the derived one has it. Correcting E8 "
            "alone, within (S13)'s terms, leaves no wave of positive A on the cut (largest Q: "
            f"{kept}), {negative}. The derived continuum, every term of the "
            "order kept, has c(A) = c_(S24)(3A/2) and a larger dispersion factor "
            "(table).\n\n"
            "Along the paper's cut the discrete chain's c deviates from (S24) at the drive's "
            f"amplitude by up to {_pct(total)} (printed, A = {A_max:.2g}); {_pct(part)} of that "
            f"is the continuum's own error (c_derived / c_S24 − 1) and {_pct(rest)} is left. "
            "Against the derived continuum the chain's c is within "
            f"{_pct(d_der['printed'], 3)} (printed) and {_pct(d_der['energy'], 3)} (energy) "
            "over the whole cut. That is partly luck: the chain's pulse is smaller than the "
            "drive's A, and at its fitted amplitude A′ the deviation from (S24) is "
            f"{_pct(ftotal)}, of which {_pct(fpart)} is the continuum's and {_pct(frest)} is "
            f"left, where the pulse is {W_k:.1f} squares wide. The committed cut "
            "cannot tell the widths apart: it was launched with (S24)'s soliton, and the chain "
            "keeps a launched width over the fit window. Launched with each continuum's own "
            f"wave at A = {A:g} (printed), the chain's pulse differs from (S24)'s by {dev(s24)}, "
            f"and from the derived wave, launched with its whole U profile, by {dev(der)}.\n\n"
            "E9 moves the existence limits that the SM reads off (S25) (every A < π/4 − θ0, "
            "one parameter varied): for the derived continuum they fall where the chain's own "
            "lower band changes the sign of its long-wave dispersion γ, which (S13)'s travelling "
            f"wave gets wrong; printed: K {e['derived']['K'][0]} (bands: γ = 0 at K "
            f"{e['bands_gamma_zero']['K'][0].removeprefix('= ')}) against (S24)'s "
            f"{e['S24']['K'][0]}, θ0 {e['derived']['theta0'][0]} against {e['S24']['theta0'][0]}, "
            f"α {e['derived']['alpha'][0]} against {e['S24']['alpha'][0]}.\n\n" + self.markdown()
        )

    def to_json(self) -> dict:
        """Every field (:meth:`Result.to_json`), the coefficient rows with the keys ``term``,
        ``printed``, ``derived``, ``numerical``, and ``cut`` as ``{"A", "c_discrete",
        "c_S24", "c_derived", ...}``, each but A by variant, with ``cut_summary``."""
        names = {"c_discrete": "c", "W_discrete": "W", "W_U_discrete": "W_U"}
        names |= {f: f for f in ("c_S24", "c_derived", "W_S24", "W_derived", "A_fit")}
        names |= {"c_S24_at_A_fit": "c_S24_fit", "c_derived_at_A_fit": "c_derived_fit"}
        cut = {"A": self.cuts[VARIANTS[0]].A}
        cut |= {k: {v: getattr(self.cuts[v], a) for v in VARIANTS} for k, a in names.items()}
        summary: dict[str, dict] = {v: {} for v in VARIANTS}
        for v in VARIANTS:
            for base, fit in (("A", False), ("A_fit", True)):
                total, part, rest = self.continuum_part(v, fit=fit)
                summary[v][base] = {
                    "c_largest_deviation_S24": self.largest(v, "c", "S24", fit=fit)[0],
                    "c_largest_deviation_derived": self.largest(v, "c", "derived", fit=fit)[0],
                    "c_deviation_where_S24_largest": total,
                    "continuum_part": part,
                    "left": rest,
                }
        out = plain(self)
        out.pop("cuts")
        return out | plain({"cut": cut, "cut_summary": summary})


def compute(cuts: dict[str, Map] | None = None) -> Result:
    """The three checks (module docstring) at the paper's (theta0, K, alpha). ``cuts``: the cut
    maps by variant (default: :func:`evs.analysis.experiments.fig3_discrete_cut.compute`'s,
    from the cache or computed into it)."""
    norm = normalized_preset("prl2017")
    if cuts is None:
        cuts = fig3_discrete_cut.compute().cuts
    rows, zeros = coefficients(norm)
    cut_norm = norm_at("K", maps.cut_spec(VARIANTS[0]).Y[0])
    gam = {
        v: {
            "chain": bands_gamma(norm, v)[0],
            "chain_error": bands_gamma(norm, v)[1],
            "S13": longwave.dispersion_gamma(longwave.printed_S13(norm, v)),
            "derived": longwave.dispersion_gamma(longwave.derived(norm, v)),
        }
        for v in VARIANTS
    }
    kept = {v: longwave.kept_by_S13(longwave.derived(norm, v)) for v in VARIANTS}
    pos = {v: longwave.reduce(kept[v], cuts[v].A) for v in VARIANTS}
    neg = {v: longwave.reduce(kept[v], -cuts[v].A) for v in VARIANTS}
    factor = {
        v: tuple(
            longwave.dispersion_factor(c, longwave.longwave_speed(c))
            for c in (longwave.printed_S13(norm, v), longwave.derived(norm, v))
        )
        for v in VARIANTS
    }
    return Result(
        norm=norm,
        dispersion_factor=factor,
        coefficients=rows,
        symmetry_zeros=zeros,
        gamma=gam,
        cuts={v: cut_of(cuts[v], cut_norm) for v in VARIANTS},
        kept_exists={v: bool(np.any(pos[v].exists)) for v in VARIANTS},
        kept_negative={v: bool(np.all(neg[v].exists)) for v in VARIANTS},
        kept_Q_max={v: float(np.max(pos[v].Q)) for v in VARIANTS},
        launches=launches(norm),
        mu=MU,
        phase_velocity={v: dispersion.phase_velocity(MU, norm, v)[:, 0] for v in VARIANTS},
        longwave_speed={v: dispersion.longwave_speed(norm, v) for v in VARIANTS},
        existence={v: existence(norm, v) for v in VARIANTS},
    )
