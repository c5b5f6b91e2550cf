"""E7: a physically possible inertia.

``prl2017``'s J (fitted to alpha = 1.70) is above m l^2/3, which no square of the sample's make
can exceed; ``prl2017-geometric`` takes m and J from the geometry
(:func:`evs.mjcf_gen.params.geometric`: a PDMS square with a full-depth copper core). What
changes between the two: J, alpha, the continuum soliton (9)-(11), the bands (S33) and Fig. 1's
pulse in the engine (cached).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from evs.analysis import cache, metrics
from evs.analysis.experiments.result import Result as _Result
from evs.analysis.paper import TRACKED_ROW
from evs.mjcf_gen.params import preset
from evs.models import continuum, dispersion
from evs.models.runs import load_scene

PRESETS = ("prl2017", "prl2017-geometric")
A = 0.05  # the continuum soliton's amplitude


@dataclass(frozen=True)
class Result(_Result):
    """What changes between parameter presets: rows of (quantity, value per preset)."""

    presets: tuple[str, ...]
    rows: list[tuple[str, tuple[float, ...]]]

    def markdown(self) -> str:
        """One row per quantity: its value per preset and the last one's change from the first."""
        lines = [
            "| quantity | " + " | ".join(f"`{p}`" for p in self.presets) + " | change |",
            "|---|" + "---|" * (len(self.presets) + 1),
        ]
        for name, vals in self.rows:
            change = vals[-1] / vals[0] - 1 if vals[0] else math.nan
            cells = " | ".join(f"{v:.4g}" for v in vals)
            lines.append(f"| {name} | {cells} | {change:+.1%} |")
        return "\n".join(lines) + "\n"

    def section(self) -> str:
        return (
            "`prl2017`'s J (fitted to alpha = 1.70) is above m l^2/3, which no square of the "
            "sample's make can exceed; `prl2017-geometric` takes m and J from a PDMS square "
            "with a full-depth copper core (docs/physics.md, E7). The continuum rows use each "
            f"preset's own normalised parameters, K = k_theta/(k l^2) = {preset().K:.5f} from the "
            "printed k, k_theta and l, so their c and W differ in the fourth digit from the "
            "paper-values table's, which uses the paper's rounded K = 0.073 (docs/physics.md, "
            "Rounding). What changes:\n\n" + self.markdown()
        )


def compute(presets: tuple[str, ...] = PRESETS, A: float = A) -> Result:
    """E7: the default preset (J fitted to alpha = 1.70) against the one whose m and J follow
    from the geometry (:func:`evs.mjcf_gen.params.geometric`): J, alpha, the continuum soliton
    (9)-(11) at amplitude A (both variants, each preset's own normalised parameters), the
    bands (S33, energy variant), and Fig. 1's pulse (the engine, 6x40 sample, the (4.10 mm,
    1166 mm/s) impact: row 3's sech^2 fits and the front's arrival at square 20)."""
    cols: dict[str, list[float]] = {}
    for name in presets:
        p = preset(name)
        norm = p.normalized()
        scene = load_scene("sample_6x40", {"lattice.preset": name})
        traj = cache.trajectory(scene, "engine")
        pulse = metrics.pulse(traj, scene, row=TRACKED_ROW)
        bands = dispersion.summary(norm, p, "energy")
        sol = {v: continuum.soliton(A, norm, v) for v in ("printed", "energy")}
        cols[name] = [
            p.J * 1e9,
            p.alpha,
            sol["printed"].c,
            sol["printed"].W,
            sol["energy"].c,
            sol["energy"].W,
            bands.cg_max,
            bands.upper_band_min_Hz,
            bands.upper_band_max_Hz,
            pulse[f"c_row{TRACKED_ROW}"],
            pulse[f"W_row{TRACKED_ROW}"],
            pulse[f"A_row{TRACKED_ROW}"],
            metrics.arrival(traj, scene, square=20, row=TRACKED_ROW)["arrival_ms_20"],
        ]
    names = [
        "J (g mm^2)",
        "alpha = l sqrt(m/J)",
        f"c, continuum, printed, A = {A}",
        f"W, continuum, printed, A = {A}",
        f"c, continuum, energy, A = {A}",
        f"W, continuum, energy, A = {A}",
        "c_g^max, lower band (a sqrt(k/m))",
        "upper band, lowest (Hz)",
        "upper band, highest (Hz)",
        "Fig. 1 pulse, row 3: c (a sqrt(k/m))",
        "Fig. 1 pulse, row 3: W (a)",
        "Fig. 1 pulse, row 3: rotation amplitude (rad)",
        "Fig. 1 front at square 20 (ms)",
    ]
    rows = [(n, tuple(cols[p][k] for p in presets)) for k, n in enumerate(names)]
    return Result(tuple(presets), rows)
