"""One function per figure. Each takes the computed data (or computes it), draws it with the
paper's axes, units and labels, and writes PNG (or PDF) to an output directory.

Only drawing lives here: the data come from :mod:`evs.analysis.experiments` (which runs the
models and imports no matplotlib), the ``plot_*`` functions only draw, so a test can draw from
a small trajectory, and each ``figure_*`` function joins the two.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

from evs.analysis import discrete_soliton
from evs.analysis.experiments import legacy as experiments
from evs.analysis.experiments.legacy import FIG2_IMPACTS, Compression, E6Result, contour_data
from evs.analysis.paper import TRACKED_ROW, paper_value
from evs.mjcf_gen.files import atomic_write, check_writable_dir
from evs.mjcf_gen.params import normalized_preset, preset
from evs.models import continuum, dispersion, statics

MODEL_STYLE = {
    "full": {"color": "C0", "ls": "-", "label": "engine, dofs (x, y, rz)"},
    "noy": {"color": "C1", "ls": "--", "label": "engine, dofs (x, rz)"},
    "chain": {"color": "k", "ls": ":", "label": "chain model (S8), energy"},
}
ROW = TRACKED_ROW


def save(fig, out_dir: Path, name: str, *, pdf: bool = False) -> Path:
    """Write ``fig`` to ``out_dir/name.png`` (or ``.pdf``) atomically and close it."""
    out = check_writable_dir(out_dir)
    path = out / f"{name}.{'pdf' if pdf else 'png'}"
    atomic_write(path, lambda fh: fig.savefig(fh, format="pdf" if pdf else "png", dpi=150))
    plt.close(fig)
    return path


def plot_e6(res: E6Result, times_ms=(7.0, 10.0, 13.0)):
    """E6: row 3's displacement profiles with and without y motion, and the chain model."""
    r = TRACKED_ROW
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2), constrained_layout=True)
    ax = axes[0]
    for key in ("full", "noy", "chain"):
        traj = getattr(res, key)
        row = 0 if key == "chain" else r
        for n, tm in enumerate(times_ms):
            k = int(np.argmin(np.abs(traj.t - tm * 1e-3)))
            j = np.arange(1, traj.u.shape[2] + 1)
            ax.plot(
                j,
                traj.u[k, row] * 1e3,
                **(MODEL_STYLE[key] | {"label": None}),
                alpha=1.0 - 0.25 * n,
            )
    for key in ("full", "noy", "chain"):
        ax.plot([], [], **MODEL_STYLE[key])
    ax.set_xlabel("square j (row 3)")
    ax.set_ylabel("u_j (mm)")
    ax.set_title(f"profiles at t = {', '.join(f'{t:g}' for t in times_ms)} ms")
    ax.legend(fontsize=8)
    ax = axes[1]
    for key in ("full", "noy", "chain"):
        traj = getattr(res, key)
        row = 0 if key == "chain" else r
        for jj in (5, 20):
            ax.plot(
                traj.t * 1e3,
                traj.u[:, row, jj - 1] * 1e3,
                **(MODEL_STYLE[key] | {"label": f"{MODEL_STYLE[key]['label']}, j = {jj}"}),
                lw=1.0 if jj == 20 else 1.8,
            )
    ax.set_xlabel("t (ms)")
    ax.set_ylabel("u_j (mm)")
    ax.set_title("row 3, squares 5 and 20")
    ax.legend(fontsize=7)
    ax = axes[2]
    k = int(np.argmin(np.abs(res.full.t - 10e-3)))
    j = np.arange(1, res.full.u.shape[2] + 1)
    for i in range(res.full.v.shape[1]):
        ax.plot(j, res.full.v[k, i] * 1e3, label=f"row {i + 1}", lw=1.2)
    ax.set_xlabel("square j")
    ax.set_ylabel("v_j (mm)")
    ax.set_title("lateral displacement, dofs (x, y, rz), t = 10 ms")
    ax.legend(fontsize=7, ncol=2)
    fig.suptitle("E6: is 'squares do not move in y' a good assumption? Impact (4.10 mm, 1166 mm/s)")
    return fig


def figure_e6(out_dir: Path, *, pdf: bool = False) -> Path:
    return save(plot_e6(experiments.e6()), out_dir, "e6_lateral_motion", pdf=pdf)


def _profile(traj, t_s: float, row: int) -> tuple[np.ndarray, np.ndarray]:
    k = int(np.argmin(np.abs(traj.t - t_s)))
    return np.arange(1, traj.u.shape[2] + 1), traj.u[k, row] * 1e3


# ---- Fig. 1(b)-(e) ---------------------------------------------------------------------------
def plot_fig1(trajs: dict[tuple[float, float], object], times_ms=None):
    """Spatiotemporal u_j(t) of row 3 and profiles at t = 7, 10, 13, 16 ms, per impact."""
    times_ms = times_ms or paper_value("experiments.fig1_times").value
    n = len(trajs)
    fig, axes = plt.subplots(n, 2, figsize=(12, 3.6 * n), constrained_layout=True, squeeze=False)
    letters = iter("bcde")
    for (um, vm), traj in trajs.items():
        ax_st, ax_pr = axes[list(trajs).index((um, vm))]
        j = np.arange(1, traj.u.shape[2] + 1)
        mesh = ax_st.pcolormesh(
            j, traj.t * 1e3, traj.u[:, ROW] * 1e3, shading="nearest", cmap="viridis"
        )
        fig.colorbar(mesh, ax=ax_st, label="u_j (mm)")
        ax_st.set_xlabel("square j (row 3)")
        ax_st.set_ylabel("t (ms)")
        ax_st.set_title(f"({next(letters)}) engine, 6x40, impact ({um} mm, {vm:g} mm/s)")
        for tm in times_ms:
            ax_pr.plot(*_profile(traj, tm * 1e-3, ROW), marker="o", ms=3, label=f"t = {tm:g} ms")
        ax_pr.set_xlabel("square j (row 3)")
        ax_pr.set_ylabel("u_j (mm)")
        ax_pr.set_title(f"({next(letters)}) profiles, engine (x, y, rz)")
        ax_pr.legend(fontsize=8)
    return fig


def figure_fig1(out_dir: Path, *, pdf: bool = False) -> Path:
    impacts = [tuple(x) for x in paper_value("experiments.fig1_impacts").value]
    trajs = {imp: experiments.run(experiments.impact_scene("sample_6x40", *imp)) for imp in impacts}
    return save(plot_fig1(trajs), out_dir, "fig1_impacts", pdf=pdf)


# ---- Fig. 2(b), (c) --------------------------------------------------------------------------
def plot_fig2(engine_runs: dict, chain_runs: dict, noy_run=None):
    """Profiles at 9.5 ms for several impacts, and at 6.7, 10, 13.3 ms for (4.10, 1166)."""
    t_b = paper_value("experiments.fig2b_time").value
    times_c = paper_value("experiments.fig2c_times").value
    fig, (axb, axc) = plt.subplots(1, 2, figsize=(13, 4.5), constrained_layout=True)
    for n, key in enumerate(engine_runs):
        col = f"C{n}"
        axb.plot(
            *_profile(engine_runs[key], t_b * 1e-3, ROW),
            color=col,
            marker="o",
            ms=3,
            label=f"({key[0]} mm, {key[1]:g} mm/s) engine",
        )
        axb.plot(*_profile(chain_runs[key], t_b * 1e-3, 0), color=col, ls="--")
    axb.plot([], [], "k--", label="chain model (S8), energy")
    axb.set_xlabel("square j (row 3)")
    axb.set_ylabel("u_j (mm)")
    axb.set_title(f"(b) t = {t_b:g} ms")
    axb.legend(fontsize=7)
    key = (4.10, 1166.0)
    for n, tm in enumerate(times_c):
        col = f"C{n}"
        axc.plot(
            *_profile(engine_runs[key], tm * 1e-3, ROW),
            color=col,
            marker="o",
            ms=3,
            label=f"t = {tm:g} ms, engine (x, y, rz)",
        )
        axc.plot(
            *_profile(chain_runs[key], tm * 1e-3, 0),
            color=col,
            ls="--",
            label=f"t = {tm:g} ms, chain (S8), energy",
        )
        if noy_run is not None:
            axc.plot(
                *_profile(noy_run, tm * 1e-3, ROW),
                color=col,
                ls=":",
                label=f"t = {tm:g} ms, engine (x, rz)",
            )
    axc.set_xlabel("square j (row 3)")
    axc.set_ylabel("u_j (mm)")
    axc.set_title("(c) impact (4.10 mm, 1166 mm/s)")
    axc.legend(fontsize=7)
    return fig


def figure_fig2(out_dir: Path, *, pdf: bool = False) -> Path:
    run, scene = experiments.run, experiments.impact_scene
    eng = {k: run(scene("sample_6x40", *k)) for k in FIG2_IMPACTS}
    ch = {k: run(scene("chain_40", *k), "chain", variant="energy") for k in FIG2_IMPACTS}
    noy = run(scene("sample_6x40_noy", 4.10, 1166.0))
    return save(plot_fig2(eng, ch, noy), out_dir, "fig2_profiles", pdf=pdf)


# ---- Fig. 3(a) -------------------------------------------------------------------------------
def plot_fig3a(runs: dict):
    """Normalised U (left axis) and theta (right axis) at T = 10, 20, 30: continuum (lines) and
    discrete chain (markers), one panel per variant."""
    fig, axes = plt.subplots(
        1, len(runs), figsize=(7 * len(runs), 4.4), constrained_layout=True, squeeze=False
    )
    for ax, (variant, r) in zip(axes[0], runs.items(), strict=True):
        ax2 = ax.twinx()
        sol = r.continuum
        n = r.solution.U.shape[1]
        X = np.arange(n, dtype=float)
        Xf = np.linspace(0, n - 1, 2000)
        for k, T in enumerate(r.times):
            col = f"C{k}"
            Xc = sol.c * T  # continuum: the peak passes X = 0 at T = 0
            ax.plot(Xf, sol.U(Xf - Xc), color=col, lw=1.2)
            ax2.plot(Xf, sol.theta(Xf - Xc), color=col, lw=1.2, ls="--")
            ax.plot(X, r.solution.U[k], "o", color=col, ms=3, mfc="none")
            ax2.plot(X, r.solution.theta[k], "s", color=col, ms=3)
        ax.plot([], [], "k-", label=f"continuum U: c = {sol.c:.4f}, W = {sol.W:.4f}")
        ax.plot([], [], "k--", label="continuum θ")
        ax.plot(
            [],
            [],
            "ko",
            mfc="none",
            ms=4,
            label=f"discrete U: c = {r.c_U:.4f}, W = {r.W_U:.4f} (tanh fit)",
        )
        ax.plot([], [], "ks", ms=4, label=f"discrete θ: c = {r.c:.4f}, W = {r.W:.4f} (sech² fit)")
        ax.set_xlim(0, min(n - 1, 50))
        ax.set_xlabel("X (squares)")
        ax.set_ylabel("U = u / a")
        ax2.set_ylabel("θ (rad)")
        ax.set_title(
            f"(a) {variant} variant, A = {sol.A}, T = " + ", ".join(f"{t:g}" for t in r.times)
        )
        ax.legend(fontsize=7, loc="upper right")
    return fig


def figure_fig3a(out_dir: Path, *, pdf: bool = False) -> Path:
    norm = normalized_preset("prl2017")
    runs = {v: discrete_soliton.run(0.05, norm, v) for v in ("printed", "energy")}
    return save(plot_fig3a(runs), out_dir, "fig3a_soliton_profiles", pdf=pdf)


# ---- Fig. 3(b)-(d), S5(a)-(f) ----------------------------------------------------------------
_AXIS_LABEL = {"theta0": "θ0 (deg)", "K": "K", "alpha": "α"}


def _contour(ax, fig, data, axis, field, title):
    AA, YY, c, W, ok = data
    Z = c if field == "c" else np.log10(W)
    Yp = np.degrees(YY) if axis == "theta0" else YY
    cs = ax.contourf(AA, Yp, Z, levels=20, cmap="viridis")
    fig.colorbar(cs, ax=ax, label="c (a sqrt(k/m))" if field == "c" else "log10 W (a)")
    ax.contourf(AA, Yp, (~ok).astype(float), levels=[0.5, 1.5], colors=["0.85"], hatches=["//"])
    bad = np.argwhere(~ok)
    if len(bad):
        r, q = bad[len(bad) // 2]
        ax.text(
            AA[r, q],
            Yp[r, q],
            "no soliton",
            ha="center",
            va="center",
            fontsize=8,
            bbox={"fc": "white", "alpha": 0.7, "lw": 0},
        )
    ax.set_xlabel("A (rad)")
    ax.set_ylabel(_AXIS_LABEL[axis])
    ax.set_title(title)


def plot_contours(panels, maps: dict, variant: str = "printed"):
    """Contour maps (A, axis) of c or W from ``maps[axis]`` (:func:`contour_data`); grey
    hatching: (S25) fails or squares touch."""
    ncol = 3
    nrow = (len(panels) + ncol - 1) // ncol
    fig, axes = plt.subplots(
        nrow, ncol, figsize=(5 * ncol, 4 * nrow), constrained_layout=True, squeeze=False
    )
    for ax, (axis, field, title) in zip(axes.ravel(), panels, strict=False):
        _contour(ax, fig, maps[axis], axis, field, f"{title} ({variant})")
    for ax in axes.ravel()[len(panels) :]:
        ax.set_visible(False)
    return fig


def _maps(panels, variant: str = "printed") -> dict:
    return {axis: contour_data(axis, variant) for axis in {p[0] for p in panels}}


def figure_fig3bcd(out_dir: Path, *, pdf: bool = False) -> Path:
    panels = [("K", "W", "(b) W(A, K)"), ("theta0", "c", "(c) c(A, θ0)"), ("K", "c", "(d) c(A, K)")]
    return save(plot_contours(panels, _maps(panels)), out_dir, "fig3bcd_contours", pdf=pdf)


def figure_figS5(out_dir: Path, *, pdf: bool = False) -> Path:
    panels = [
        ("theta0", "W", "(a) W(A, θ0)"),
        ("K", "W", "(b) W(A, K)"),
        ("alpha", "W", "(c) W(A, α)"),
        ("theta0", "c", "(d) c(A, θ0)"),
        ("K", "c", "(e) c(A, K)"),
        ("alpha", "c", "(f) c(A, α)"),
    ]
    return save(plot_contours(panels, _maps(panels)), out_dir, "figS5_contours", pdf=pdf)


# ---- Fig. 3(b)-(d), S5 from the discrete model (analysis.maps) -------------------------------
# The maps are computed by `evs figure fig3_discrete` (or `python -m evs.analysis.maps`) into
# OUT/cache/maps; evs reproduce draws these figures only from there (from_cache).
_DISCRETE_AXES = ("theta0", "K", "alpha")


def _chain_maps(loaded: dict) -> dict:
    """(variant, axis) -> Map, from name -> :class:`evs.analysis.maps.Map`."""
    return {(m.spec.variant, m.spec.axis): m for m in loaded.values()}


def _hatch_missing(ax, m, Yp) -> None:
    """Grey hatching where the continuum soliton does not exist (not simulated)."""
    AA, _ = np.meshgrid(m.A, m.Y)
    if (~m.exists).any():
        ax.contourf(
            AA, Yp, (~m.exists).astype(float), levels=[0.5, 1.5], colors=["0.85"], hatches=["//"]
        )


def _mark(ax, m, Yp, *, drift: bool = True) -> None:
    """Black dots: not a soliton (drift > 1% over 100 squares); red crosses: no fit."""
    AA, _ = np.meshgrid(m.A, m.Y)
    failed = m["status"] == "failed"
    if drift:
        bad = m.not_soliton() & ~failed
        ax.plot(AA[bad], Yp[bad], "k.", ms=2.5)
    ax.plot(AA[failed], Yp[failed], "rx", ms=4)


def _y(m):
    return np.degrees(m.Y) if m.spec.axis == "theta0" else m.Y


def plot_discrete_maps(chain: dict):
    """c and W of the chain (S8) from direct simulation, both variants, over (A, theta0),
    (A, K), (A, alpha): ``chain[(variant, axis)]`` is a :class:`evs.analysis.maps.Map`. Hatched:
    no soliton (not simulated); dots: not a soliton (drift > 1% over 100 squares)."""
    fig, axes = plt.subplots(4, 3, figsize=(15, 15.5), constrained_layout=True)
    rows = [(v, f) for v in ("printed", "energy") for f in ("W", "c")]
    for r, (variant, fld) in enumerate(rows):
        for q, axis in enumerate(_DISCRETE_AXES):
            m, ax = chain[(variant, axis)], axes[r, q]
            n = f"{len(m.spec.Y)}×{len(m.spec.A)}"
            title = f"discrete {fld}(A, {_AXIS_LABEL[axis].split()[0]}), {variant}, {n}"
            _contour(ax, fig, m.contour_data(), axis, fld, title)
            _mark(ax, m, np.meshgrid(m.A, _y(m))[1])
    return fig


_DEV_ROWS = (
    ("dev_c", "c / c_cont − 1"),
    ("dev_W", "W / W_cont − 1 (θ fit)"),
    ("dev_W_U", "W_U / W_cont − 1 (U fit)"),
    ("drift", "max(|ΔA'|, |ΔW|) / value, 100 squares"),
)


def _percent_panel(ax, fig, m, Z, label: str, *, signed: bool) -> None:
    """``Z`` (fractions) in percent on the map's grid, the 1% contour, hatching and marks."""
    Yp = _y(m)
    AA, YY = np.meshgrid(m.A, Yp)
    P = 100.0 * Z
    if signed:
        norm = matplotlib.colors.SymLogNorm(linthresh=1.0, linscale=1.0, vmin=-100, vmax=100)
        cmap = "RdBu_r"
    else:
        norm = matplotlib.colors.LogNorm(vmin=0.01, vmax=100)
        cmap = "magma_r"
    art = ax.pcolormesh(
        AA,
        YY,
        np.clip(P, -100, 100) if signed else np.clip(P, 0.01, 100),
        shading="nearest",
        cmap=cmap,
        norm=norm,
    )
    fig.colorbar(art, ax=ax, label=f"{label} (%)")
    A_ok = np.where(np.isfinite(P), np.abs(P), np.nan)
    if np.isfinite(A_ok).sum() > 3 and np.nanmin(A_ok) < 1 < np.nanmax(A_ok):
        ax.contour(AA, YY, A_ok, levels=[1.0], colors="k", linewidths=1.2)
    _hatch_missing(ax, m, YY)
    _mark(ax, m, YY, drift=False)
    ax.set_xlabel("A (rad)")
    ax.set_ylabel(_AXIS_LABEL[m.spec.axis])


def plot_discrete_deviation(chain: dict, variant: str):
    """Relative deviation of the discrete chain's c and W from the continuum's (9)-(11), and the
    drift over 100 squares, over (A, theta0 | K | alpha) for one variant. Black line: 1%."""
    fig, axes = plt.subplots(4, 3, figsize=(15, 15.5), constrained_layout=True)
    for r, (attr, label) in enumerate(_DEV_ROWS):
        for q, axis in enumerate(_DISCRETE_AXES):
            m, ax = chain[(variant, axis)], axes[r, q]
            _percent_panel(ax, fig, m, getattr(m, attr), label, signed=attr != "drift")
            ax.set_title(f"{label}, {variant}", fontsize=10)
    fig.suptitle(
        f"Discrete chain ({variant}) against the continuum: black line 1%; hatched: no soliton; "
        "red x: no fit"
    )
    return fig


def plot_discrete_cut(cuts: dict):
    """Along A at the paper's (theta0, K, alpha): |deviation| of c, W (theta and U fits) and the
    fitted amplitude from the continuum's, and the drift of amplitude and width over 100
    squares; ``cuts[variant]``."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.6), constrained_layout=True)
    for variant, ls in (("printed", "-"), ("energy", "--")):
        m = cuts[variant]
        for attr, label, color in (
            ("dev_c", "c", "C0"),
            ("dev_W", "W (θ fit)", "C1"),
            ("dev_W_U", "W (U fit)", "C2"),
            ("dev_amp", "amplitude A'", "C5"),
        ):
            a1.plot(
                m.A,
                100 * np.abs(getattr(m, attr)[0]),
                ls,
                color=color,
                marker=".",
                label=f"{label}, {variant}",
            )
        for key, label, color in (("drift_A", "amplitude", "C3"), ("drift_W", "width", "C4")):
            a2.plot(
                m.A,
                100 * np.abs(m[key][0]),
                ls,
                color=color,
                marker=".",
                label=f"{label}, {variant}",
            )
    for ax in (a1, a2):
        ax.axhline(1.0, color="k", lw=0.8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("A (rad)")
        ax.legend(fontsize=7, ncol=2)
    a1.set_ylabel("|discrete / continuum − 1| (%)")
    a1.set_title("discrete chain against (9)-(11), (θ0, K, α) = (25°, 0.073, 1.70)")
    a2.set_ylabel("|change over 100 squares| (%)")
    a2.set_title("drift of the rotation pulse over 100 squares")
    return fig


def _annotate(ax, m, Z) -> None:
    """Each cell's value in percent."""
    for i, y in enumerate(_y(m)):
        for j, a in enumerate(m.A):
            v = 100 * Z[i, j]
            if np.isfinite(v):
                ax.text(
                    a,
                    y,
                    f"{v:.0f}" if abs(v) >= 10 else f"{v:.2g}",
                    ha="center",
                    va="center",
                    fontsize=6,
                )


def plot_sample_map(sample, chain):
    """The free 6-row sample (lattice ODE) driven by the energy soliton, row 3: deviation of c
    and W from the continuum and from the energy chain on the same grid, and the drift of
    each over 100 squares (:class:`evs.analysis.maps.Map` both)."""
    fig, axes = plt.subplots(2, 3, figsize=(15, 8), constrained_layout=True)
    both = sample.ok & chain.ok
    with np.errstate(invalid="ignore"):
        panels = [
            (sample, sample.dev_c, "sample: c / c_cont − 1", True),
            (sample, sample.dev_W, "sample: W / W_cont − 1 (θ fit)", True),
            (sample, sample.drift, "sample: drift over 100 squares", False),
            (sample, np.where(both, sample["c"] / chain["c"] - 1, np.nan), "c / c_chain − 1", True),
            (
                sample,
                np.where(both, sample["W"] / chain["W"] - 1, np.nan),
                "W / W_chain − 1 (θ fit)",
                True,
            ),
            (chain, chain.drift, "chain (energy): drift over 100 squares", False),
        ]
    AA, YY = np.meshgrid(sample.A, sample.Y)
    past = sample.ok & (sample["limits_exceeded"] > 0)
    for ax, (m, Z, label, signed) in zip(axes.ravel(), panels, strict=True):
        _percent_panel(ax, fig, m, Z, label, signed=signed)
        _annotate(ax, m, Z)
        ax.set_title(label, fontsize=10)
        if m is sample:
            ax.plot(AA[past], YY[past], "s", mfc="none", mec="k", ms=14)
    fig.suptitle(
        "Free 6-row sample (x, y, rz; lattice ODE, RK4), row 3, against the continuum and the "
        "chain (numbers in %; open squares: past the contact or strain limit; red x: no fit)"
    )
    return fig


def _discrete_specs(name: str) -> list:
    from evs.analysis import maps

    if name == "fig3_discrete_cut":
        return [maps.cut_spec(v) for v in maps.VARIANTS]
    if name == "fig3_sample":
        return [maps.sample_spec(), maps.sample_chain_spec()]
    return [maps.chain_spec(ax, v) for v in maps.VARIANTS for ax in maps.AXES]


def _discrete_maps(name: str, compute: bool) -> dict | None:
    from evs.analysis import maps

    specs = _discrete_specs(name)
    # the cache's own files: a damaged row is dropped (one line on stderr) and recomputed
    return maps.compute_all(specs, repair=True) if compute else maps.load_all(specs)


def _draw_discrete(name: str, loaded: dict, out_dir: Path, pdf: bool) -> Path:
    if name == "fig3_discrete":
        fig = plot_discrete_maps(_chain_maps(loaded))
    elif name.startswith("fig3_discrete_dev_"):
        fig = plot_discrete_deviation(_chain_maps(loaded), name.rsplit("_", 1)[1])
    elif name == "fig3_discrete_cut":
        fig = plot_discrete_cut({m.spec.variant: m for m in loaded.values()})
    else:
        sample, chain = loaded.values()
        fig = plot_sample_map(sample, chain)
    return save(fig, out_dir, name, pdf=pdf)


def figure_fig3_discrete(out_dir: Path, *, pdf: bool = False) -> Path:
    """The 2 x 3 chain maps of c and W (computed into the cache if not there: ~20 min)."""
    return _draw_discrete("fig3_discrete", _discrete_maps("fig3_discrete", True), out_dir, pdf)


def figure_fig3_discrete_dev_printed(out_dir: Path, *, pdf: bool = False) -> Path:
    name = "fig3_discrete_dev_printed"
    return _draw_discrete(name, _discrete_maps(name, True), out_dir, pdf)


def figure_fig3_discrete_dev_energy(out_dir: Path, *, pdf: bool = False) -> Path:
    name = "fig3_discrete_dev_energy"
    return _draw_discrete(name, _discrete_maps(name, True), out_dir, pdf)


def figure_fig3_discrete_cut(out_dir: Path, *, pdf: bool = False) -> Path:
    name = "fig3_discrete_cut"
    return _draw_discrete(name, _discrete_maps(name, True), out_dir, pdf)


def figure_fig3_sample(out_dir: Path, *, pdf: bool = False) -> Path:
    return _draw_discrete("fig3_sample", _discrete_maps("fig3_sample", True), out_dir, pdf)


# figures whose data take minutes: evs reproduce draws them only if already computed
FROM_CACHE = (
    "fig3_discrete",
    "fig3_discrete_dev_printed",
    "fig3_discrete_dev_energy",
    "fig3_discrete_cut",
    "fig3_sample",
)


def from_cache(name: str, out_dir: Path, *, pdf: bool = False) -> list[Path]:
    """Draw ``name`` (one of FROM_CACHE) if its maps are in the cache, else draw nothing."""
    loaded = _discrete_maps(name, False)
    return [] if loaded is None else [_draw_discrete(name, loaded, out_dir, pdf)]


def all_from_cache(out_dir: Path, *, pdf: bool = False) -> list[Path]:
    """Every FROM_CACHE figure whose maps are in the cache; one line on stderr names those that
    are not and the command that computes them."""
    import sys

    drawn, missing = [], []
    for name in FROM_CACHE:
        paths = from_cache(name, out_dir, pdf=pdf)
        drawn += paths
        if not paths:
            missing.append(name)
    if missing:
        print(
            f"not computed under the cache, so not drawn: {', '.join(missing)} "
            "(`evs figure fig3_discrete --out OUT` computes their maps, ~19 min on 2 cores)",
            file=sys.stderr,
        )
    return drawn


# ---- Fig. 4 / S6 -----------------------------------------------------------------------------
FIG4_FILLS = {"chain": "full", "engine": "none"}  # filled markers: the chain model
FIG4_LABELS = {"chain": "chain model (S8), energy", "engine": "engine, free 6-row sample, row 3"}


def plot_fig4(markers: dict, norm=None):
    """(a) The (S27) curve in the U^max - V^max plane and the simulated maxima, zoomed to the
    markers (inset: the whole curve); (b) each impact's ratio V^max / V_(S27)(U^max) (energy
    variant) against the square. ``markers``: model -> impact -> (U^max, V^max) at the paper's
    squares."""
    from evs.analysis import fig4

    norm = norm or preset().normalized()
    squares = fig4.fig4_squares()
    fig, (ax, bx) = plt.subplots(
        1, 2, figsize=(13, 6.4), constrained_layout=True, gridspec_kw={"width_ratios": [1.25, 1]}
    )
    inset = ax.inset_axes([0.68, 0.05, 0.3, 0.26])  # below the curve, where no marker is
    curves = {v: continuum.s27_curve(norm, v)[1:] for v in ("energy", "printed")}
    for variant, ls in (("energy", "-"), ("printed", "--")):
        U, V = curves[variant]
        for a in (ax, inset):
            a.plot(U, V, color="purple", ls=ls, lw=1.2, label=f"(S27), {variant}")
    shapes = "os^vDP"
    allU = np.concatenate([U for m in markers.values() for U, _ in m.values()])
    allV = np.concatenate([V for m in markers.values() for _, V in m.values()])
    for model, markers_m in markers.items():
        fill = FIG4_FILLS.get(model, "full")
        for U, V in markers_m.values():
            for n in range(len(squares)):
                ax.plot(U[n], V[n], shapes[n % 6], color=f"C{n}", fillstyle=fill, ms=5)
            inset.plot(U, V, ".", color="0.3", ms=2)
    paper = [imp for imp in fig4.PAPER_IMPACTS if imp in next(iter(markers.values()))]
    first = next(iter(markers.values()))
    for imp in paper:
        U, V = first[imp]
        ax.annotate(
            f"paper ({imp[0]:g} mm, {imp[1]:g} mm/s)",
            (U[0], V[0]),
            xytext=(8, 6),
            textcoords="offset points",
            fontsize=7,
        )
    x0, x1 = allU.min(), allU.max()
    y1 = allV.max()
    pad = 0.06 * (x1 - x0)
    ax.set_xlim(x0 - pad, x1 + pad)
    ax.set_ylim(0.0, 1.08 * y1)
    inset.add_patch(
        matplotlib.patches.Rectangle(
            (x0 - pad, 0.0), x1 - x0 + 2 * pad, 1.08 * y1, fill=False, ec="k", lw=0.8
        )
    )
    inset.set_title("the whole (S27) curve", fontsize=7)
    inset.tick_params(labelsize=6)
    for n, sq in enumerate(squares):
        ax.plot([], [], shapes[n % 6], color=f"C{n}", label=f"square {sq}")
    for model in markers:
        ax.plot([], [], "ko", fillstyle=FIG4_FILLS.get(model, "full"), label=FIG4_LABELS[model])
    ax.set_xlabel("U^max = max(u) / a")
    ax.set_ylabel("V^max = max(du/dt) / (a sqrt(k/m))")
    n_imp = len(first)
    ax.set_title(f"(a) Fig. 4 / S6: {n_imp} impacts per model, zoomed to the markers", fontsize=10)
    ax.legend(fontsize=7, ncol=4, loc="upper center", bbox_to_anchor=(0.5, -0.1))
    # (b) the ratio against the square
    styles = {"chain": "-", "engine": "--"}
    for k, imp in enumerate(first):
        for model, markers_m in markers.items():
            r = fig4.input_ratio(*markers_m[imp], norm)
            bx.plot(squares, r, styles.get(model, "-"), color=f"C{k % 10}", marker=".", lw=1)
    # label each impact at square 1 (where both models start from the drive's own ratio),
    # spread out vertically (in log) so that no two labels overlap
    r1 = {imp: float(fig4.input_ratio(*first[imp], norm)[0]) for imp in first}
    order = sorted(first, key=lambda imp: r1[imp])
    y = np.log([r1[imp] for imp in order])
    for n in range(1, len(y)):
        y[n] = max(y[n], y[n - 1] + 0.075)
    for k, imp in enumerate(order):
        bx.annotate(
            f"({imp[0]:g}, {imp[1]:g})",
            (squares[0], r1[imp]),
            xytext=(-1.2, float(np.exp(y[k]))),
            textcoords="data",
            fontsize=6,
            va="center",
            ha="right",
            color=f"C{list(first).index(imp) % 10}",
            arrowprops={"arrowstyle": "-", "color": "0.7", "lw": 0.5},
        )
    bx.axhspan(0.9, 1.1, color="0.9", zorder=0, label="within 10% of (S27)")
    bx.axhline(1.0, color="purple", lw=1)
    for model in markers:
        bx.plot([], [], styles.get(model, "-"), color="k", label=FIG4_LABELS[model])
    bx.set_yscale("log")
    bx.set_xlim(-8.5, squares[-1] + 1)
    bx.set_xticks(squares)
    bx.set_xlabel("square j")
    bx.set_ylabel("V^max / V_(S27)(U^max), energy variant")
    bx.set_title("(b) the ratio at each square, per impact (u_max mm, v_max mm/s)", fontsize=10)
    bx.legend(fontsize=7, loc="upper right")
    return fig


def figure_fig4(out_dir: Path, *, pdf: bool = False) -> Path:
    from evs.analysis import fig4

    markers = {m: fig4.fig4_markers(m) for m in fig4.FIG4_MODELS}
    return save(plot_fig4(markers), out_dir, "fig4_Umax_Vmax", pdf=pdf)


def _ratio_norm(*grids):
    """A log colour scale centred on ratio 1 (symmetric in log)."""
    r = np.concatenate([np.ravel(g) for g in grids])
    r = r[np.isfinite(r) & (r > 0)]
    top = float(np.exp(np.abs(np.log(r)).max())) if len(r) else 2.0
    return matplotlib.colors.LogNorm(vmin=1.0 / top, vmax=top)


def plot_fig4_ratio_map(summary, params=None):
    """Fig. 4 at scale: V^max / V_(S27)(U^max) over the (u_max, v_max) grid, one panel per
    square (a :class:`evs.analysis.fig4.MapSummary`), with the contours 0.9, 1, 1.1 and the line
    v_max = V_(S27)(u_max) on which the drive itself lies on the curve; the last panel is the
    ratio at the last square over the ratio at square 1."""
    from evs.analysis import fig4

    sq = summary.squares
    n = len(sq) + 1
    fig, axes = plt.subplots(1, n, figsize=(4.6 * n, 4.6), constrained_layout=True)
    norm = _ratio_norm(*summary.ratio.values())
    uu = np.linspace(summary.u[0], summary.u[-1], 200)
    line = fig4.s27_impact_velocity(uu, params)
    for ax, s in zip(axes, sq, strict=False):
        g = summary.ratio[s]
        art = ax.pcolormesh(summary.u, summary.v, g, shading="nearest", cmap="RdBu_r", norm=norm)
        cs = ax.contour(summary.u, summary.v, g, levels=[0.9, 1.0, 1.1], colors="k")
        ax.clabel(cs, fmt="%g", fontsize=7)
        ax.set_title(f"V^max / V_(S27)(U^max) at square {s}", fontsize=9)
    fig.colorbar(art, ax=list(axes[: len(sq)]), label="V^max / V_(S27)(U^max), energy variant")
    ax = axes[-1]
    change = summary.change(sq[-1]) + 1.0
    top = float(np.nanmax(np.abs(np.log(change)))) or 0.01
    cnorm = matplotlib.colors.LogNorm(vmin=np.exp(-top), vmax=np.exp(top))
    art = ax.pcolormesh(summary.u, summary.v, change, shading="nearest", cmap="PuOr", norm=cnorm)
    ax.set_title(f"ratio at square {sq[-1]} / ratio at square 1", fontsize=9)
    fig.colorbar(art, ax=ax, label=f"ratio at {sq[-1]} / ratio at 1")
    for ax in axes:
        ax.plot(uu, line, ":", color="gold", lw=2, label="v_max = V_(S27)(u_max)")
        for u, v in fig4.PAPER_IMPACTS:
            ax.plot(u, v, "k*", ms=9)
        ax.set_yscale("log")
        ax.set_xlabel("u_max (mm)")
        ax.set_ylabel("v_max (mm/s)")
    axes[0].plot([], [], "k*", label="the paper's impacts")
    axes[0].legend(fontsize=7, loc="upper left")
    fig.suptitle(
        f"Chain model (energy): {summary.ratio[sq[0]].size} impacts; each record covers its "
        "drive and the pulse's passage before any reflection",
        fontsize=10,
    )
    return fig


def plot_fig4_ratio_distance(chain: list, sample: list):
    """Fig. 4 at scale: the ratio against the square along a long chain (solid) and a long
    free-edged 6-row sample (dashed), per impact (:class:`evs.analysis.fig4.Distance`)."""
    fig, ax = plt.subplots(figsize=(8.5, 5.2), constrained_layout=True)
    impacts = list(dict.fromkeys([d.impact for d in chain] + [d.impact for d in sample]))
    colour = {imp: f"C{k % 10}" for k, imp in enumerate(impacts)}
    for rows, ls, what in ((chain, "-", "chain"), (sample, "--", "6-row sample")):
        for d in rows:
            ax.plot(d.squares, d.ratio, ls, color=colour[d.impact], marker=".", ms=3, lw=1.2)
        n = max(d.squares[-1] for d in rows)
        ax.plot([], [], ls, color="k", label=f"{what}, squares 1-{n}")
    for imp in impacts:
        ax.plot([], [], "s", color=colour[imp], label=f"({imp[0]:g} mm, {imp[1]:g} mm/s)")
    ax.axhspan(0.9, 1.1, color="0.9", zorder=0, label="within 10% of (S27)")
    ax.axhline(1.0, color="purple", lw=1)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("square j")
    ax.set_ylabel("V^max / V_(S27)(U^max), energy variant")
    ax.set_title("Fig. 4 at scale: the ratio along the row", fontsize=10)
    ax.legend(fontsize=7, ncol=2)
    return fig


def figure_fig4_scale(out_dir: Path, studies: dict, *, pdf: bool = False) -> list[Path]:
    """The two at-scale figures from the three studies' results tables
    (:func:`evs.analysis.fig4.load_studies`; ``python benchmarks/fig4_scale.py`` runs them)."""
    from evs.analysis import fig4

    summary = fig4.map_summary(studies["fig4_ratio_map"], fig4.SCALE["fig4_ratio_map"].squares)
    chain = fig4.distance_summary(
        studies["fig4_ratio_chain"], fig4.SCALE["fig4_ratio_chain"].squares
    )
    sample = fig4.distance_summary(
        studies["fig4_ratio_sample"], fig4.SCALE["fig4_ratio_sample"].squares
    )
    return [
        save(plot_fig4_ratio_map(summary), out_dir, "fig4_ratio_map", pdf=pdf),
        save(plot_fig4_ratio_distance(chain, sample), out_dir, "fig4_ratio_distance", pdf=pdf),
    ]


# ---- Fig. S7 ---------------------------------------------------------------------------------
def plot_figS7(tracks: dict):
    """Amplitude and width of the rotation pulse against distance: sech inputs vs the soliton."""
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.4), constrained_layout=True)
    for label, tr in tracks.items():
        a1.plot(tr.centre, np.abs(tr.amplitude) / np.abs(tr.amplitude[0]), label=label)
        a2.plot(tr.centre, tr.width, label=label)
    a1.set_xlabel("pulse centre X_c (squares)")
    a1.set_ylabel("|A'(X_c)| / |A'| at first fit")
    a1.set_title("rotation amplitude along the chain")
    a2.set_xlabel("pulse centre X_c (squares)")
    a2.set_ylabel("width W (squares)")
    a2.set_title("sech² width along the chain")
    for ax in (a1, a2):
        ax.legend(fontsize=8)
    fig.suptitle("Fig. S7: sech inputs U_1 = sech(T/B) form no soliton (chain (S8), energy)")
    return fig


def figure_figS7(out_dir: Path, *, pdf: bool = False) -> Path:
    B_values = paper_value("sech_input.B_values").value
    tracks = {f"sech input, B = {B:g}": experiments.sech_response(B) for B in B_values}
    tracks["soliton-matched, A = 0.05"] = experiments.soliton_response()
    return save(plot_figS7(tracks), out_dir, "figS7_sech_inputs", pdf=pdf)


# ---- Fig. S8 ---------------------------------------------------------------------------------
def plot_figS8(norm=None):
    norm = norm or normalized_preset("prl2017")
    mu = np.linspace(0, np.pi, 400)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.4), constrained_layout=True)
    for variant, ls in (("printed", "-"), ("energy", "--")):
        w = dispersion.bands(mu, norm, variant)
        a1.plot(mu, w[:, 0], "C0", ls=ls, label=f"lower band, {variant}")
        a1.plot(mu, w[:, 1], "C3", ls=ls, label=f"upper band, {variant}")
        a2.plot(
            mu,
            dispersion.group_velocity(mu, norm, variant)[:, 0],
            "C0",
            ls=ls,
            label=f"group velocity, {variant}",
        )
        a2.plot(
            mu,
            dispersion.phase_velocity(mu, norm, variant)[:, 0],
            "C2",
            ls=ls,
            label=f"phase velocity, {variant}",
        )
    a1.set_xlabel("wavenumber μ (rad per square)")
    a1.set_ylabel("ω / sqrt(k/m)")
    a1.set_title("(a) dispersion (S33)")
    a2.set_xlabel("wavenumber μ (rad per square)")
    a2.set_ylabel("velocity / (a sqrt(k/m))")
    a2.set_title("(b) lower band (E5: units of a sqrt(k/m))")
    for ax in (a1, a2):
        ax.legend(fontsize=8)
    return fig


def figure_figS8(out_dir: Path, *, pdf: bool = False) -> Path:
    return save(plot_figS8(), out_dir, "figS8_dispersion", pdf=pdf)


# ---- Fig. S9 ---------------------------------------------------------------------------------
def plot_figS9(data: Compression):
    """Force-strain curve (S36)-(S37) and the engine's quasi-static compression."""
    params, F, eps, mask = data.params, data.F, data.eps, data.window
    th = np.linspace(0, np.pi / 4 - params.theta0, 300)
    Fa, ea = statics.force_strain(th, params)
    fig, ax = plt.subplots(figsize=(7, 5), constrained_layout=True)
    ax.plot(ea, Fa, "k-", label="(S36)-(S37), discrete model")
    ax.plot(
        eps[mask],
        F[mask],
        "o",
        ms=4,
        mfc="none",
        color="C0",
        label="engine: slow compression, mirrored rows (homogeneous window)",
    )
    if (~mask).any() and mask.any():
        after = np.arange(len(mask)) > np.flatnonzero(mask)[-1]
        ax.plot(
            eps[after],
            F[after],
            ".",
            ms=2,
            color="C3",
            alpha=0.5,
            label="engine: after the homogeneous state buckles",
        )
    ax.set_xlim(0, ea.max())
    ax.set_ylim(min(0, float(np.nanmin(F[mask])) if mask.any() else 0), Fa.max() * 1.05)
    ax.set_xlabel("strain ε (S37)")
    ax.set_ylabel("force F (N)")
    ax.set_title("Fig. S9(b): uniaxial compression")
    ax.legend(fontsize=8)
    return fig


def figure_figS9(out_dir: Path, *, pdf: bool = False) -> Path:
    return save(plot_figS9(experiments.s9_data()), out_dir, "figS9_force_strain", pdf=pdf)


# ---- E6, the explanation: edges, boundary, transverse stiffness (analysis/lateral.py) --------
def plot_lateral(res):
    """E6's explanation (:class:`evs.analysis.lateral.LateralResult`): the difference from the
    chain against the number of rows, across the rows of the tallest sample, and against k_s/k;
    full lines the printed impacts, dotted at 1% of their amplitude."""
    from evs.analysis import lateral

    fig, axes = plt.subplots(1, 3, figsize=(15, 4.4), constrained_layout=True)
    imps = [i for i in lateral.IMPACTS if any(p.impact == i for p in res.rows)]
    lo = min(lateral.SCALES)
    styles = {1.0: {"ls": "-", "marker": "o"}, lo: {"ls": ":", "marker": "x"}}

    def name(imp, s):
        return f"({imp[0]:g} mm, {imp[1]:g} mm/s){', 1%' if s != 1.0 else ''}"

    ax = axes[0]
    for c, imp in enumerate(imps):
        for s, st in styles.items():
            pts = sorted(
                (p for p in res.rows if p.impact == imp and p.scale == s), key=lambda p: p.rows
            )
            n = [p.rows for p in pts if p.row3 is not None]
            ax.plot(
                n,
                [p.row3 for p in pts if p.row3 is not None],
                color=f"C{c}",
                **st,
                label=f"row 3, {name(imp, s)}",
            )
            ax.plot(
                [p.rows for p in pts],
                [p.middle for p in pts],
                color=f"C{c}",
                alpha=0.45,
                **st,
                label=f"middle row, {name(imp, s)}" if s == 1.0 else None,
            )
        per = res.bound("periodic", imp).diff
        ax.axhline(per, color=f"C{c}", lw=0.8, ls="--")
    ax.axhline(lateral.TARGET, color="grey", lw=0.8)
    ax.set_xscale("log", base=2)
    ax.set_xlabel("rows N (free edges)")
    ax.set_ylabel("max |u - u_chain| / max |u_chain|, t <= 10 ms")
    ax.set_title("(a) rows; dashed: periodic, 6 rows; grey: 5%")
    ax.legend(fontsize=6.5)
    ax = axes[1]
    for c, imp in enumerate(imps):
        for s, st in styles.items():
            prof = res.profile[(imp, s)]
            half = len(prof) // 2
            ax.plot(np.arange(1, half + 1), prof[:half], color=f"C{c}", **st, label=name(imp, s))
    ax.axhline(lateral.TARGET, color="grey", lw=0.8)
    ax.set_xlabel(f"row i (1-based) of the {max(p.rows for p in res.rows)}-row sample")
    ax.set_ylabel("difference from the chain, t <= 10 ms")
    ax.set_title("(a) across the tallest sample: the edge zone")
    ax.legend(fontsize=7)
    ax = axes[2]
    for c, imp in enumerate(imps):
        for s, st in styles.items():
            pts = sorted(res.transverse_at(imp, s), key=lambda p: p.ratio)
            r = [p.ratio for p in pts]
            ax.plot(
                r, [p.free for p in pts], color=f"C{c}", **st, label=f"free 6 rows, {name(imp, s)}"
            )
            if s == 1.0:
                ax.plot(
                    r,
                    [p.chain_ks for p in pts],
                    color=f"C{c}",
                    alpha=0.45,
                    ls="--",
                    label=f"chain with k_s, {name(imp, s)}",
                )
    ax.axhline(lateral.TARGET, color="grey", lw=0.8)
    ax.set_xscale("symlog", linthresh=0.01)
    ax.set_xlim(0.0, 1.3 * max(p.ratio for p in res.transverse))
    ax.set_xlabel("k_s / k")
    ax.set_ylabel("row 3: difference from the chain (S8), t <= 10 ms")
    ax.set_title("(c) transverse hinge stiffness")
    ax.legend(fontsize=6.5)
    fig.suptitle("E6: what makes row 3 of the free 6-row sample differ from the chain model")
    return fig


def figure_lateral(out_dir: Path, *, pdf: bool = False) -> Path:
    from evs.analysis import lateral

    return save(plot_lateral(lateral.study()), out_dir, "e6_lateral_edges", pdf=pdf)


FIGURES: dict[str, Callable[..., Path]] = {
    "fig1": figure_fig1,
    "fig2": figure_fig2,
    "fig3a": figure_fig3a,
    "fig3bcd": figure_fig3bcd,
    "figS5": figure_figS5,
    "fig3_discrete": figure_fig3_discrete,
    "fig3_discrete_dev_printed": figure_fig3_discrete_dev_printed,
    "fig3_discrete_dev_energy": figure_fig3_discrete_dev_energy,
    "fig3_discrete_cut": figure_fig3_discrete_cut,
    "fig3_sample": figure_fig3_sample,
    "fig4": figure_fig4,
    "figS7": figure_figS7,
    "figS8": figure_figS8,
    "figS9": figure_figS9,
    "e6": figure_e6,
    "lateral": figure_lateral,
}


def make(name: str, out_dir: Path, *, pdf: bool = False) -> list[Path]:
    """Draw figure ``name`` (or ``all``) into ``out_dir``."""
    if name != "all" and name not in FIGURES:
        raise ValueError(f"unknown figure {name!r}: allowed all, {', '.join(FIGURES)}")
    names = list(FIGURES) if name == "all" else [name]
    return [FIGURES[n](out_dir, pdf=pdf) for n in names]
