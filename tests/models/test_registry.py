"""A model is its module and one line of the table of models: a new one, written here into a
temporary folder, is run by the front door (``simulate``, ``evs run``) with the common meta,
its refusals and cost, with no other file changed; and a row can be given itself, as
``solve_ivp`` takes an ``OdeSolver`` class."""

from __future__ import annotations

import json
import sys
import textwrap

import numpy as np
import pytest

from evs.analysis.cli import main
from evs.models import registry
from evs.models.runs import META_KEYS, Settings, check, load_scene, simulate

TOY = '''
"""A toy model: the lattice as one rigid body, every square moving with the drive of column 0
(infinitely stiff springs). It runs every scene without lateral = "periodic"."""
import numpy as np

from evs.models.model import CostLaws, Model, check_record_grid, run_cost, start_record
from evs.models.scene_drive import drive_of
from evs.models.state import State
from evs.models.trajectory import Trajectory, model_meta


def _run(scene, settings, progress, initial_state):
    k0 = start_record(scene, initial_state)
    if initial_state is not None:
        initial_state.check("toy", "toy: one rigid body", 1)
    t = scene.run.record_times()[k0:]
    u, v, _ = drive_of(scene).displacement(t)
    shape = (len(t), scene.rows, scene.columns)
    U = np.broadcast_to(np.asarray(u)[:, None, None], shape).copy()
    meta = model_meta("toy", "exact", wall_s=0.0, build_s=0.0)
    state = State(float(t[-1]), [u[-1]], [v[-1]], "toy", "toy: one rigid body")
    return Trajectory(t, U, np.zeros(shape), np.zeros(shape), meta, state=state)


def _refusal(scene):
    if scene.physics.lateral == "periodic":
        return " is periodic, which a rigid body is not", ""
    return None


MODEL = Model(
    "toy",
    ("exact",),
    frozenset(),
    _run,
    "a rigid body that follows the drive",
    __name__,
    estimate=lambda scene, s: run_cost(scene, "toy", MODEL.laws, 0.0, 0.0, 0.0, 0.0),
    laws=CostLaws(step={}, record=(0.0, 0.0)),
    refusal=_refusal,
    check=check_record_grid,
)
'''


@pytest.fixture
def toy(tmp_path, monkeypatch):
    """Register ``toy``: its module in a temporary folder of evs.models, and its line."""
    import evs.models

    folder = tmp_path / "models"
    folder.mkdir()
    (folder / "toy.py").write_text(textwrap.dedent(TOY))
    monkeypatch.setattr(evs.models, "__path__", [*evs.models.__path__, str(folder)])
    monkeypatch.setattr(registry, "MODULES", (*registry.MODULES, "toy"))  # the one line
    registry.register_modules()
    yield registry.MODELS["toy"]
    registry.MODELS.pop("toy", None)
    sys.modules.pop("evs.models.toy", None)


def test_a_new_model_runs_through_the_front_door(toy):
    scene = load_scene("sample_6x40", {"run.duration_ms": 10.0})
    traj = simulate(scene, model="toy")
    assert set(META_KEYS) <= set(traj.meta) and traj.meta["model"] == "toy"
    u = traj.u[:, 3, 20]
    tau = 4.10e-3 / (2 * 1.166)  # the sample's impact, t0 = 3 tau
    assert u[-1] == pytest.approx(4.10e-3 * 0.5 * (1 + np.tanh((10e-3 - 3 * tau) / tau)))
    assert np.all(traj.u == traj.u[:, :1, :1])  # one rigid body
    half = simulate(load_scene("sample_6x40", {"run.duration_ms": 6.0}), model="toy")
    rest = simulate(scene, model="toy", initial_state=half.final_state())
    assert rest.t[0] == pytest.approx(6e-3) and np.array_equal(rest.u, traj.u[18:])
    # its refusal, and the front door names the models that run what it refuses
    with pytest.raises(ValueError, match=r"is periodic, which a rigid body is not: allowed"):
        check(load_scene("sample_6x40", {"physics.lateral": "periodic"}), Settings(model="toy"))
    with pytest.raises(ValueError, match=r"method = 'RK4' does not apply to the toy model"):
        Settings(model="toy", method="RK4")


def test_evs_run_takes_the_new_model(toy, tmp_path, capsys):
    out = tmp_path / "toy.npz"
    assert main(["run", "sample_6x40", "--model", "toy", "--out", str(out), "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["model"] == "toy"
    with pytest.raises(SystemExit) as exc:
        main(["run", "sample_6x40", "--help"])
    assert exc.value.code == 0
    assert "toy: a rigid body that follows the drive" in capsys.readouterr().out


def test_a_row_itself_is_a_model(toy):
    """Settings takes the row itself (registered on the way) and keeps its name."""
    registry.MODELS.pop("toy")
    s = Settings(model=toy)
    assert s.model == "toy" and registry.MODELS["toy"] is toy
    traj = simulate(load_scene("chain_40", {"run.duration_ms": 2.0}), settings=s)
    assert traj.meta["settings"] == {"model": "toy", "check_timestep": True}
