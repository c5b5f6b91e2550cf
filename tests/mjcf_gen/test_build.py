"""The generated MJCF: up to date, full precision, names, and only the elements asked for."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest
from numpy.testing import assert_allclose

from evs.mjcf_gen.build import compile_model, generate, joint_addresses, to_xml
from evs.mjcf_gen.scene import Scene
from evs.mjcf_gen.stability import free_dof_indices, max_frequency
from evs.models.lattice_ode import LatticeODE
from evs.models.runs import MJCF_DIR as MJCF
from evs.models.runs import shipped_scenes

SCENES = {p.stem: p for p in shipped_scenes()}


def _minimal(**physics) -> Scene:
    raw = {
        "lattice": {"rows": 2, "columns": 4},
        "physics": {"dofs": ["x", "rz"]} | physics,
        "drive": {"kind": "impact", "u_max_mm": 1.0, "v_max_mm_s": 100.0},
        "run": {"duration_ms": 1.0, "fields": ["u"]},
    }
    return Scene.from_dict(raw, name="minimal")


def test_shipped_mjcf_is_up_to_date():
    assert generate(shipped_scenes(), MJCF, check=True) == [], "run `evs gen`"


@pytest.mark.parametrize("name", sorted(SCENES))
def test_shipped_mjcf_loads_and_is_at_rest(name):
    """Loads unchanged from the file (as MuJoCo's own tools would), and at rest every spring
    force is below 1e-9 N (6-digit XML would leave ~1e-4 N)."""
    model = mujoco.MjModel.from_xml_path(str(MJCF / f"{name}.xml"))
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    k = Scene.load(SCENES[name]).params.k
    spring = [i for i in range(model.ntendon) if model.tendon(i).name.startswith("spring_")]
    assert np.abs(data.ten_length[spring]).max() * 2 * k < 1e-9
    assert np.abs(data.qfrc_passive).max() < 1e-9
    for _ in range(10):
        mujoco.mj_step(model, data)
    assert not np.any(data.warning.number), "a shipped scene warns when stepped"


def test_names_follow_design():
    model = compile_model(Scene.load(SCENES["sample_6x40"]))
    names = {model.body(i).name for i in range(model.nbody)}
    assert {"square_0_0", "square_5_39"} <= names
    joints = {model.joint(i).name for i in range(model.njnt)}
    assert {"square_0_0_x", "square_3_7_x", "square_3_7_y", "square_3_7_rz"} <= joints
    assert "square_0_0_y" not in joints and "square_0_0_rz" not in joints  # held
    sites = {model.site(i).name for i in range(model.nsite)}
    assert {"square_2_3_v0", "square_2_3_v3"} <= sites
    tendons = {model.tendon(i).name for i in range(model.ntendon)}
    assert {"spring_h_0_0", "spring_v_4_39", "torsion_h_2_5", "torsion_v_0_1"} <= tendons
    # explicit inertia from the preset, centred
    b = model.body("square_2_2")
    p = Scene.load(SCENES["sample_6x40"]).params
    assert_allclose(b.mass, p.m, rtol=1e-15)
    assert_allclose(b.inertia[2], p.J, rtol=1e-15)
    assert_allclose(b.ipos, 0.0, atol=0)


def test_minimal_scene_has_only_what_it_needs():
    s = _minimal()
    model = compile_model(s)
    assert model.ngeom == 0  # no visual, no contact: no geoms
    assert model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_CONTACT
    assert model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_AUTORESET
    assert model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_DAMPER
    assert not model.opt.enableflags & mujoco.mjtEnableBit.mjENBL_ENERGY
    assert np.all(model.opt.gravity == 0)
    assert all(not model.joint(i).name.endswith("_y") for i in range(model.njnt))
    assert np.all(model.dof_damping == 0) and np.all(model.tendon_damping == 0)
    assert model.nsensor == 0 and model.nu == 0
    xml = to_xml(s)
    assert "<geom" not in xml and "<sensor" not in xml


def test_visual_and_energy_only_when_asked():
    raw = {
        "lattice": {"rows": 2, "columns": 4},
        "physics": {"visual": True},
        "drive": {"kind": "none"},
        "run": {"duration_ms": 1.0, "fields": ["u", "energy"]},
    }
    model = compile_model(Scene.from_dict(raw, name="v"))
    assert model.ngeom == 2 * 8
    assert np.all(model.geom_contype == 0) and np.all(model.geom_conaffinity == 0)
    assert model.opt.enableflags & mujoco.mjtEnableBit.mjENBL_ENERGY
    # geoms add no mass: bodies keep the preset mass
    assert_allclose(model.body_mass[1:], Scene.from_dict(raw, name="v").params.m, rtol=1e-15)


@pytest.mark.parametrize("name", ["sample_6x40", "chain_40"])
def test_spring_forces_equal_lattice_gradient(name):
    """5(c): at random states, MuJoCo's passive forces in the shipped MJCF equal the numpy
    lattice's forces, which test_lattice_ode checks against minus the energy gradient."""
    scene = Scene.load(SCENES[name])
    model = mujoco.MjModel.from_xml_path(str(MJCF / f"{name}.xml"))
    data = mujoco.MjData(model)
    ode = LatticeODE(scene)
    rng = np.random.default_rng(7)
    rows, cols = scene.rows, scene.columns
    adr = joint_addresses(model, rows, cols)  # qpos = dof addresses: 1-dof joints only
    assert model.nq == model.nv
    for _ in range(3):
        X = rng.normal(0, 1e-3, (rows, cols))
        Y = rng.normal(0, 1e-3, (rows, cols)) if ode.has_y else np.zeros((rows, cols))
        RZ = rng.normal(0, 0.1, (rows, cols))
        Y[:, 0] = 0
        if scene.drive.kind != "soliton":
            RZ[:, 0] = 0
        for dof, arr in (("x", X), ("y", Y), ("rz", RZ)):
            has = adr[dof] >= 0
            data.qpos[adr[dof][has]] = arr[has]
        mujoco.mj_forward(model, data)
        Fx, Fy, Tz = ode.forces(X.ravel(), Y.ravel(), RZ.ravel())
        for dof, F in (("x", Fx), ("y", Fy), ("rz", Tz)):
            has = adr[dof] >= 0
            ours = F.reshape(rows, cols)[has]
            theirs = data.qfrc_passive[adr[dof][has]]
            if ours.size:
                # two implementations of the same double-precision arithmetic: rounding only
                scale = np.abs(ours).max()
                assert_allclose(theirs, ours, rtol=0, atol=1e-8 * scale)


def test_max_frequency_close_to_estimate():
    scene = Scene.load(SCENES["sample_6x40"])
    model = compile_model(scene)
    p = scene.params
    w = max_frequency(model, free_dof_indices(model))
    # "about l sqrt(8k/J)": the rotational mode of a square held by its 4 hinges; coupling to
    # translation lowers it (here by 10%)
    assert 0.8 < w / (p.l * np.sqrt(8 * p.k / p.J)) <= 1.0
    # The mirrored chain contains the chain's modes (the symmetric ones, up to the upper band
    # edge of (S33), 3.52 sqrt(k/m)) and antisymmetric ones the chain model has not: its
    # stability limit must cover both, so it is the higher.
    chain = compile_model(Scene.load(SCENES["chain_40"]))
    from evs.models.dispersion import summary

    top = summary(p.normalized(), p, "energy").upper_band_max / p.time_scale
    assert max_frequency(chain, free_dof_indices(chain)) > top


def test_more_squares_than_mujoco_compiles_are_refused_before_building():
    """MuJoCo compiles fewer than 65534 bodies, the world included: MAX_SQUARES empty bodies
    compile, one more fails in compile (after the MjSpec is built: 135 s at 100x1000); a lattice
    above it is refused by build_spec before anything is built, in one line."""
    from evs.mjcf_gen.build import MAX_SQUARES, build_spec, check_buildable

    for n, ok in ((MAX_SQUARES, True), (MAX_SQUARES + 1, False)):
        spec = mujoco.MjSpec()
        for i in range(n):
            spec.worldbody.add_body(name=f"b{i}", mass=1.0, inertia=[1.0, 1.0, 1.0])
        if ok:
            assert spec.compile().nbody == n + 1
        else:
            with pytest.raises(ValueError, match="bodies plus flexes must be less than 65534"):
                spec.compile()
    check_buildable(_minimal().with_overrides({"lattice.rows": 4, "lattice.columns": 16383}))
    big = _minimal().with_overrides({"lattice.rows": 4, "lattice.columns": 16384})
    with pytest.raises(ValueError) as err:
        build_spec(big)
    assert str(err.value) == (
        "scene 'minimal': 4x16384 = 65536 squares: allowed at most 65532 for the engine (MuJoCo "
        "compiles fewer than 65534 bodies, the world included); the lattice and chain models "
        "have no such limit"
    )
