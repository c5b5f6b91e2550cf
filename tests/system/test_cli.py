"""The evs command: --json output, and one-line errors with exit code 2."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from evs.analysis.cli import main


def _run(capsys, *argv):
    rc = main(list(argv))
    out, err = capsys.readouterr()
    return rc, out, err


def test_soliton_json(capsys, pv):
    rc, out, _ = _run(capsys, "soliton", "--amplitude", "0.05", "--json")
    assert rc == 0
    obj = json.loads(out)
    assert {"c", "W", "U_max", "V_max", "exists", "variant"} <= set(obj)
    assert obj["variant"] == "printed" and obj["exists"] is True
    assert abs(obj["c"] - pv("continuum.c_A005").value) < 1e-4


def test_dispersion_json(capsys):
    rc, out, _ = _run(capsys, "dispersion", "--variant", "energy", "--json")
    assert rc == 0
    keys = {
        "cg_max",
        "c_longwave",
        "lower_band_max",
        "upper_band_min",
        "upper_band_max",
        "upper_band_min_Hz",
        "upper_band_max_Hz",
        "variant",
    }
    obj = json.loads(out)
    assert keys <= set(obj) and obj["variant"] == "energy"


def test_params_and_existence(capsys):
    rc, out, _ = _run(capsys, "params", "--preset", "prl2017-printed", "--json")
    assert rc == 0 and abs(json.loads(out)["alpha"] - 1.8755) < 1e-3
    rc, out, _ = _run(capsys, "existence", "--json")
    assert rc == 0 and set(json.loads(out)) >= {"theta0_max_deg", "alpha_min", "K_max"}


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["soliton", "--amplitude", "-0.1"], "amplitude A = -0.1 rad is out of range"),
        (["soliton", "--amplitude", "0.4"], "allowed 0 < A < pi/4 - theta0"),
        (["soliton", "--amplitude", "abc"], "not a number"),
        (["soliton", "--amplitude", "0.05", "--variant", "eq9"], "invalid choice: 'eq9'"),
        (["dispersion", "--preset", "nope"], "invalid choice: 'nope'"),
    ],
)
def test_bad_input_exits_2_with_one_line(capsys, argv, message):
    with pytest.raises(SystemExit) as exc:  # argparse errors exit through SystemExit
        rc = main(argv)
        raise SystemExit(rc)
    assert exc.value.code == 2
    err = capsys.readouterr().err
    assert message in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_console_script_runs():
    out = subprocess.run(
        [sys.executable, "-m", "evs.analysis.cli", "soliton", "-A", "0.05", "--json"],
        capture_output=True,
        text=True,
        check=True,
    )
    assert json.loads(out.stdout)["W"] > 0


def test_reproduce_unwritable_output(capsys, tmp_path):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    rc, _, err = _run(capsys, "reproduce", "--out", str(blocker / "sub"))
    assert rc == 2 and "cannot be created" in err and len(err.strip().splitlines()) == 1


def test_parser_does_not_import_mujoco():
    """`evs movie` and `evs reproduce` choose MUJOCO_GL before MuJoCo is imported: building the
    parser must not import it."""
    import subprocess
    import sys

    code = "import sys, analysis.cli as c; c.build_parser(); print('mujoco' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"


def _help(*argv: str) -> str:
    import contextlib
    import io

    buf = io.StringIO()
    with contextlib.redirect_stdout(buf), pytest.raises(SystemExit):
        main([*argv, "--help"])
    return " ".join(buf.getvalue().split())  # argparse wraps lines


def test_help_lists_the_choices_and_defaults():
    """--help names the figures, the models with their methods, and the variants' defaults."""
    from evs.analysis.experiments import EXPERIMENTS, with_figures
    from evs.models.runs import MODELS

    text = _help("figure")
    assert "figures: all, an experiment's name" in text
    for name, figs in with_figures().items():
        assert f" {name}: {', '.join(figs)}" in text, name
        if EXPERIMENTS[name].slow:
            assert f"{', '.join(figs)} (computed into OUT/cache first: ~" in text, name
    text = _help("experiment")
    for e in EXPERIMENTS.values():
        assert f" {e.name}: {e.title}" in text, e.name
    text = _help("run")
    for m in MODELS.values():
        assert f"{m.name}: {m.summary}" in text
        assert f"methods: {', '.join(m.methods)} (default: " in text
    assert "chain model only (default energy)" in text
    for verb in ("soliton", "existence", "dispersion"):
        assert "(default: printed, the paper's)" in _help(verb)


def test_experiment_prints_its_table_or_its_result_as_json(capsys, tmp_path):
    """`evs experiment NAME` prints the Result's tables; --json the whole Result, plain."""
    rc, out, _ = _run(capsys, "experiment", "figS7", "--out", str(tmp_path))
    assert rc == 0 and out.startswith("| drive (chain (S8), energy) |")
    assert out.count("\n") == 7  # header, rule, three sech inputs, the soliton, a blank line
    rc, out, _ = _run(capsys, "experiment", "figS8", "--out", str(tmp_path), "--json")
    obj = json.loads(out)
    assert rc == 0 and obj["experiment"] == "figS8"
    assert set(obj["result"]["variants"]) == {"printed", "energy"}
    assert len(obj["result"]["mu"]) == len(obj["result"]["variants"]["energy"]["omega"])


def test_unknown_experiment_is_one_line(capsys, tmp_path):
    rc, out, err = _run(capsys, "experiment", "fig9", "--out", str(tmp_path))
    assert rc == 2 and out == "" and err.count("\n") == 1
    assert "unknown experiment 'fig9': allowed paper_values, crosscheck, fig1" in err
