"""Fig. S7: the chain (S8) driven by sech inputs U_1 = sech((T - T_peak)/B) (S28) forms no
soliton: its rotation pulse's amplitude and width drift along the chain, while the pulse of the
chain driven by its own continuum soliton (9)-(11) keeps both."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from evs.analysis import profiles
from evs.analysis.experiments.result import Result as _Result
from evs.analysis.paper import paper_value
from evs.mjcf_gen.params import normalized_preset
from evs.models import continuum
from evs.models.chain import Chain, ChainSolution
from evs.models.drives import Sech, SolitonMatched
from evs.models.trajectory import Trajectory

SOLITON_A = 0.05


def sech_response(B: float, *, n: int = 220, variant: str = "energy") -> profiles.PulseTrack:
    """The chain driven by U_1 = sech((T - T_peak)/B) (S28), T_peak = 8 B; its theta pulse
    tracked with sech^2 fits (one per unit of T)."""
    norm = normalized_preset("prl2017")
    T_peak = 8.0 * B
    T_end = T_peak + 140.0
    sol = Chain(n, norm, variant).simulate(
        T_end, drive=Sech(B=B, T_peak=T_peak), T_eval=np.arange(0.0, T_end, 1.0)
    )
    return track_solution(sol)


def soliton_response(
    A: float = SOLITON_A, *, n: int = 220, variant: str = "energy"
) -> profiles.PulseTrack:
    """The chain driven by its own continuum soliton (9)-(11) of amplitude A, tracked alike."""
    norm = normalized_preset("prl2017")
    s = continuum.soliton(A, norm, variant)
    T_peak = 8.0 * s.W / s.c
    T_end = T_peak + 140.0
    sol = Chain(n, norm, variant).simulate(
        T_end, drive=SolitonMatched.of(s, T_peak), T_eval=np.arange(0.0, T_end, 1.0)
    )
    return track_solution(sol)


def track_solution(sol: ChainSolution) -> profiles.PulseTrack:
    """The sech^2 fits of a chain solution's rotation pulse (normalised time)."""
    th = sol.theta[:, None, :]
    traj = Trajectory(t=sol.T, u=sol.U[:, None, :], v=np.zeros_like(th), theta=th)
    return profiles.track_pulse(traj, row=0, time_scale=1.0)


def drift(tr: profiles.PulseTrack) -> dict[str, float]:
    """Relative change of amplitude and width over the tracked distance."""
    return {
        "distance": float(tr.centre[-1] - tr.centre[0]),
        "amplitude_change": float(abs(tr.amplitude[-1]) / abs(tr.amplitude[0]) - 1),
        "width_change": float(tr.width[-1] / tr.width[0] - 1),
    }


@dataclass(frozen=True)
class Result(_Result):
    """The tracked pulse per drive (label -> its sech^2 fits along the chain)."""

    figures = ("figS7_sech_inputs",)

    tracks: dict[str, profiles.PulseTrack]

    def markdown(self) -> str:
        lines = [
            "| drive (chain (S8), energy) | distance tracked (squares) | amplitude change "
            "| width change |",
            "|---|---|---|---|",
        ]
        for label, tr in self.tracks.items():
            d = drift(tr)
            lines.append(
                f"| {label} | {d['distance']:.1f} | {d['amplitude_change']:+.1%} "
                f"| {d['width_change']:+.1%} |"
            )
        return "\n".join(lines) + "\n"


def compute() -> Result:
    """The paper's sech inputs (B = 20, 10, 5) and the soliton-matched drive (A = 0.05)."""
    B_values = paper_value("sech_input.B_values").value
    tracks = {f"sech input, B = {B:g}": sech_response(B) for B in B_values}
    tracks[f"soliton-matched, A = {SOLITON_A:g}"] = soliton_response()
    return Result(tracks)
