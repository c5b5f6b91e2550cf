"""A plain, non-editable install puts one name at the top of site-packages, ``evs``, and runs
from any directory: no ``models``, ``analysis`` or ``mjcf_gen`` to clash with another project's.

The fresh venv gets the dependencies already installed in the test environment through a path
line (not this project: the editable install's finder lives in a ``.pth`` file, which a path
line does not run), and then ``pip install --no-deps`` of the repository, built as a wheel.
"""

from __future__ import annotations

import json
import shutil
import site
import subprocess
import sysconfig
import venv
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="module")
def installed(tmp_path_factory) -> Path:
    env_dir = tmp_path_factory.mktemp("venv")
    venv.create(env_dir, with_pip=True)
    py = env_dir / "bin" / "python"
    purelib = subprocess.run(
        [py, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        capture_output=True, text=True, check=True,
    ).stdout.strip()  # fmt: skip
    deps = {sysconfig.get_paths()["purelib"], *site.getsitepackages()}
    (Path(purelib) / "deps_of_the_test_env.pth").write_text("\n".join(sorted(deps)) + "\n")
    (env_dir / "before.json").write_text(
        json.dumps(sorted(p.name for p in Path(purelib).iterdir()))
    )
    src = env_dir / "src"  # a copy: building in the checkout would leave build/ there
    shutil.copytree(ROOT, src, ignore=shutil.ignore_patterns(
        ".venv", ".git", "out", "build", "*.egg-info", "__pycache__", ".*cache"))  # fmt: skip
    res = subprocess.run(
        [py, "-m", "pip", "install", "--quiet", "--no-deps", str(src)],
        capture_output=True, text=True, cwd=env_dir,
    )  # fmt: skip
    if res.returncode:
        pytest.skip(f"pip could not build the wheel here: {res.stderr.strip()[-300:]}")
    return env_dir


def test_only_evs_at_the_top_of_site_packages(installed):
    py = installed / "bin" / "python"
    out = subprocess.run(
        [py, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
        capture_output=True, text=True, check=True,
    ).stdout.strip()  # fmt: skip
    names = {p.name for p in Path(out).iterdir()}
    new = names - set(json.loads((installed / "before.json").read_text()))
    assert {n for n in new if not n.endswith(".dist-info")} == {"evs"}, new
    assert {"models", "analysis", "mjcf_gen"}.isdisjoint(names)
    assert (Path(out) / "evs" / "models" / "scenes" / "sample_6x40.toml").is_file()
    # the example sweep specs are package data: `evs sweep impacts_lattice` works after pip
    assert (Path(out) / "evs" / "analysis" / "sweeps" / "impacts_lattice.toml").is_file()


def test_installed_package_runs_from_another_directory(installed, tmp_path):
    py = installed / "bin" / "python"
    code = (
        "import json, evs.models.runs as r, evs.analysis.paper as p;"
        "print(json.dumps([r.__file__, p.PAPER_VALUES.is_file(), len(r.shipped_scenes())]))"
    )
    res = subprocess.run([py, "-c", code], capture_output=True, text=True, cwd=tmp_path)
    assert res.returncode == 0, res.stderr
    where, has_values, n_scenes = json.loads(res.stdout)
    assert where.startswith(str(installed)) and has_values and n_scenes >= 6
    res = subprocess.run([py, "-c", "import models"], capture_output=True, text=True,
                         cwd=tmp_path)  # fmt: skip
    assert "No module named 'models'" in res.stderr
    cli = subprocess.run([installed / "bin" / "evs", "params", "--json"], capture_output=True,
                         text=True, cwd=tmp_path)  # fmt: skip
    assert cli.returncode == 0 and json.loads(cli.stdout)["preset"] == "prl2017"
    gen = subprocess.run([installed / "bin" / "evs", "gen", "sample_6x40", "--out", tmp_path / "x"],
                         capture_output=True, text=True, cwd=tmp_path)  # fmt: skip
    assert gen.returncode == 0 and (tmp_path / "x" / "sample_6x40.xml").is_file(), gen.stderr
    code = "from evs.analysis import sweep; print(sweep.load_spec('impacts_lattice').source)"
    res = subprocess.run([py, "-c", code], capture_output=True, text=True, cwd=tmp_path)
    assert res.returncode == 0 and res.stdout.strip().startswith(str(installed)), res.stderr
