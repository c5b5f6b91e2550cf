"""The documents agree with the code: docs/physics.md's numbers, docs/scenes.md's key table,
every repository path that README.md and docs/ name; the README is short, and each generated
block is in one document once."""

from __future__ import annotations

import ast
import math
import re
import tomllib
from collections import defaultdict
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from evs.analysis.paper import paper_value
from evs.mjcf_gen import scene as scene_module
from evs.mjcf_gen.params import PRESETS, Normalized, normalized_preset, preset, square_of_inertia
from evs.mjcf_gen.scene import Scene, SceneError
from evs.models import dispersion, longwave
from evs.models.continuum import soliton
from evs.models.drives import DRIVE_KINDS, Impact, start_from_rest
from tests import docs_blocks

ROOT = Path(__file__).resolve().parents[2]
README = ROOT / "README.md"
PHYSICS_MD = ROOT / "docs" / "physics.md"
SCENES_MD = ROOT / "docs" / "scenes.md"
DOCUMENTS = (README, *sorted((ROOT / "docs").glob("*.md")))  # CHANGELOG.md names old paths


# ---- E7 ------------------------------------------------------------------------------------
def _uniform_square_J(p) -> float:
    """kg m^2: a uniform square of mass m and edge l sqrt(2) about its centre, m edge^2/6."""
    return p.m * p.edge**2 / 6


def _cored_square_J(p, rho_core: float) -> float:
    """kg m^2: a square of PDMS (``p.rho_pdms``) with a centred core of radius
    ``p.copper_radius`` and density ``rho_core``, scaled to the measured mass ``p.m``:
    ``J = m l^2/3 - dm (l^2/3 - R^2/2)``, with ``dm`` the core's excess mass."""
    R, area = p.copper_radius, p.edge**2
    core = math.pi * R**2
    mass = p.rho_pdms * area + (rho_core - p.rho_pdms) * core  # per unit depth
    dm = p.m * (rho_core - p.rho_pdms) * core / mass
    return p.m * p.l**2 / 3 - dm * (p.l**2 / 3 - R**2 / 2)


def test_prl2017_inertia_is_above_what_a_filled_square_can_have_E7():
    """E7: a uniform square of edge l sqrt(2) has J = m l^2/3 (21.24 g mm^2); a denser core
    only lowers it. prl2017's J (alpha = 1.70) is above that bound, the printed J is below."""
    for name in PRESETS:
        p = preset(name)
        assert math.isclose(_uniform_square_J(p), p.m * p.l**2 / 3, rel_tol=1e-14)
        assert p.l**2 / 3 > p.copper_radius**2 / 2  # the core's mean r^2 is the smaller
    bound = _uniform_square_J(preset("prl2017"))
    assert preset("prl2017").J > bound
    assert preset("prl2017-printed").J < bound
    # the same in alpha: alpha = l sqrt(m/J) >= sqrt(3) for every possible square
    assert preset("prl2017").alpha < math.sqrt(3) < preset("prl2017-printed").alpha


def test_a_denser_core_lowers_the_inertia_E7():
    """The formula of E7 against a direct integration over the square, and J falling as the
    core gets denser (no core: the uniform square's m l^2/3)."""
    p = preset()
    n = 1500  # midpoint rule; the disc's edge cells limit it to ~1/n of the core's share
    x = (np.arange(n) + 0.5) / n * p.edge - p.edge / 2
    X, Y = np.meshgrid(x, x)
    r2 = X**2 + Y**2
    rho = np.where(r2 < p.copper_radius**2, p.rho_copper, p.rho_pdms)
    direct = p.m * (rho * r2).sum() / rho.sum()
    assert math.isclose(direct, _cored_square_J(p, p.rho_copper), rel_tol=2e-3)
    densities = np.linspace(p.rho_pdms, p.rho_copper, 5)
    J = [_cored_square_J(p, rho_core) for rho_core in densities]
    assert math.isclose(J[0], _uniform_square_J(p), rel_tol=1e-14)
    assert all(np.diff(J) < 0)


# ---- docs/physics.md: every number comes from the code --------------------------------------
def _pv(key: str, *index: int) -> Callable[[], float]:
    def value() -> float:
        v = paper_value(key).value
        for i in index:
            v = v[i]
        return v

    return value


def _printed_chain_soliton(K: float):
    return soliton(0.05, Normalized(math.radians(25.0), K, 1.70), "printed")


@cache
def _bands(name: str):
    return dispersion.summary(normalized_preset(name), preset(name), "printed")


def _dispersion_factor(coefficients: dict[str, float]) -> float:
    """The factor of theta_zz in the travelling wave at c_lin, over alpha^2 (E9)."""
    c = longwave.longwave_speed(coefficients)
    return longwave.dispersion_factor(coefficients, c) / NORM.alpha**2


def _gamma(which: str) -> float:
    """gamma of the printed chain's lower band: its bands' (``chain``, extrapolated as
    continuum_check does) or the reduction of (S13) (``S13``)."""
    if which == "S13":
        return longwave.dispersion_gamma(longwave.printed_S13(NORM, "printed"))
    c = dispersion.longwave_speed(NORM, "printed")
    mu = np.array([0.08, 0.04])
    g = (c - dispersion.phase_velocity(mu, NORM, "printed")[:, 0]) / mu**2
    return float((4 * g[1] - g[0]) / 3)


P, PRINTED, NORM = preset("prl2017"), preset("prl2017-printed"), normalized_preset("prl2017")
SAMPLE_IMPACT = Impact(u_max=4.10e-3, v_max=1.166)

# Each decimal number of docs/physics.md (as written there) -> what computes it, in the unit
# of the text; a tuple where the text uses the number for several things.
NUMBERS: dict[str, Callable[[], float | tuple[float, ...]]] = {
    "2.38": lambda: P.copper_radius * 1e3,
    "5.517": lambda: P.l * 1e3,
    "7.80": lambda: P.edge * 1e3,
    "10.000": lambda: P.a * 1e3,
    "19235": lambda: P.k,
    "0.0427": lambda: P.k_theta,
    "25": lambda: (math.degrees(P.theta0), paper_value("parameters.theta0").value),
    "40": _pv("parameters.columns"),
    "29": _pv("dispersion.cg_experiment"),
    "10": lambda: (P.thickness * 1e3, paper_value("sech_input.B_values").value[1]),
    "20": _pv("sech_input.B_values", 0),
    "2.093": lambda: P.m * 1e3,
    "0.07293": lambda: (P.K, PRINTED.K, normalized_preset("prl2017-printed").K),
    "0.073": lambda: (NORM.K, paper_value("parameters.K").value),
    "1.70": lambda: (
        NORM.alpha,
        P.alpha,
        paper_value("parameters.alpha").value,
        PRINTED.l * math.cos(PRINTED.theta0) * math.sqrt(PRINTED.m / PRINTED.J),
    ),
    "22.04": lambda: P.J * 1e9,
    "18.11": lambda: (PRINTED.J * 1e9, paper_value("parameters.J").value),
    "1.876": lambda: (PRINTED.alpha, normalized_preset("prl2017-printed").alpha),
    "1030": lambda: P.rho_pdms,
    "8960": lambda: P.rho_copper,
    "2.04": lambda: P.drawn_mass * 1e3,
    "0.05": lambda: Scene.load(ROOT / "models" / "scenes" / "soliton_chain.toml").drive.values[
        "amplitude"
    ],  # the amplitude of Fig. 3(a)
    # E1, E3
    "4.66": lambda: 2 * P.l * math.sin(P.theta0) * 1e3,
    "0.056": lambda: NORM.K * math.sin(2 * NORM.theta0),
    "6.57": lambda: 2 * (2 * math.cos(NORM.theta0)) ** 2,  # 2 (a/l)^2
    "0.8152": lambda: (soliton(0.05, NORM, "printed").c, paper_value("continuum.c_A005").value),
    "5.9070": lambda: soliton(0.05, NORM, "printed").W,
    "0.7988": lambda: soliton(0.05, NORM, "energy").c,
    "5.9859": lambda: soliton(0.05, NORM, "energy").W,
    "0.8191": lambda: dispersion.longwave_speed(NORM, "printed"),
    "0.8032": lambda: dispersion.longwave_speed(NORM, "energy"),
    "0.8030": _pv("discrete_numerics.c_numeric"),
    # E4, E5
    "1164": lambda: _bands("prl2017").upper_band_min_Hz,
    "1699": lambda: _bands("prl2017").upper_band_max_Hz,
    "1284": lambda: _bands("prl2017-printed").upper_band_min_Hz,
    "1875": lambda: _bands("prl2017-printed").upper_band_max_Hz,
    "1170": _pv("dispersion.upper_band_Hz", 0),
    "1720": _pv("dispersion.upper_band_Hz", 1),
    "0.8670": _pv("dispersion.cg_max_lower"),
    "0.8663": lambda: dispersion.summary(NORM, P, "printed").cg_max,
    "23400": lambda: P.m * (29.0 / (0.8670 * P.a)) ** 2,  # (S34) with a instead of 2l
    # E7
    "21.24": lambda: _uniform_square_J(P) * 1e9,
    "2.83": lambda: P.copper_radius**2 / 2 * 1e6,
    "10.15": lambda: P.l**2 / 3 * 1e6,
    "1.732": lambda: math.sqrt(3),
    "10.64": lambda: (_cored_square_J(P, P.rho_copper) * 1e9, preset("prl2017-geometric").J * 1e9),
    "10.27": lambda: preset("prl2017-geometric").thickness * 1e3,
    # E7: the square of this make with the printed J (mjcf_gen.params.square_of_inertia)
    "26.6": lambda: square_of_inertia(18.11e-9)[0] * 1e3,
    "3.0": lambda: square_of_inertia(18.11e-9)[1] * 1e3,
    "0.43": lambda: (P.m * P.l**2 / 3 - 18.11e-9) / (P.l**2 / 3 - P.copper_radius**2 / 2) * 1e3,
    "7.8": lambda: P.edge * 1e3,
    "2.447": lambda: preset("prl2017-geometric").alpha,
    # E8, E9 and "The continuum limit, derived from the chain" (models/longwave.py)
    "0.8133": lambda: longwave.soliton(0.05, NORM, "printed").c,
    "0.7967": lambda: longwave.soliton(0.05, NORM, "energy").c,
    "6.014": lambda: longwave.soliton(0.05, NORM, "printed").W,
    "6.270": lambda: longwave.soliton(0.05, NORM, "energy").W,
    "3.6": lambda: 100 * 0.05 / (3 * math.tan(NORM.theta0)),  # U^max raised, %
    "0.570": lambda: _dispersion_factor(longwave.printed_S13(NORM, "printed")),
    "0.731": lambda: _dispersion_factor(longwave.derived(NORM, "printed")),
    "12": lambda: 1 / longwave.derived(NORM, "printed")["U.U_XXXX"],
    "32": lambda: 100 * (1 - _gamma("S13") / _gamma("chain")),  # %
    # rounding
    "5.9071": _pv("continuum.W_A005"),
    "5.9105": lambda: _printed_chain_soliton(P.K).W,
    # drives
    "1.5": lambda: start_from_rest(1.0, 1.0),  # t0 / (u_max/v_max)
    "0.25": lambda: SAMPLE_IMPACT.displacement(0.0)[0] / SAMPLE_IMPACT.u_max * 100,  # %
    "4.10": _pv("experiments.fig1_impacts", 1, 0),
    "1166": _pv("experiments.fig1_impacts", 1, 1),
    "3.11": _pv("experiments.fig1_impacts", 0, 0),
    "524": _pv("experiments.fig1_impacts", 0, 1),
    "1.76": lambda: SAMPLE_IMPACT.tau * 1e3,
    "5.27": lambda: SAMPLE_IMPACT.t0 * 1e3,
}

# Numbers that are a bound an existing test asserts: the test's code holds that constant.
HELD = {
    "1e-8": "tests/models/test_chain.py::test_printed_linear_stiffness_is_not_symmetric_E3",
    # the ring's squares
    "10": "tests/models/test_chain.py::test_printed_linear_stiffness_is_not_symmetric_E3",
}


def _numbers(text: str) -> set[str]:
    """The numbers a reader takes as claims, outside the citation (block quotes): every number
    with a decimal point or an exponent, and every integer of two or more digits. Not claims:
    one-digit integers (counts, factors and exponents: 6 rows, 2l, sqrt 3), equation numbers
    ((11), (S8): in parentheses, or after a letter), and numbers inside names (Fig. S2, E4,
    `prl2017`, `..._alpha_170_E4`: after a letter or an underscore)."""
    text = "\n".join(line for line in text.splitlines() if not line.startswith(">"))
    found = set()
    for m in re.finditer(r"(?<![\w.])\d+(?:\.\d+)?(?:e-?\d+)?(?![\w])", text):
        n = m[0]
        equation = text[m.start() - 1 : m.start()] == "(" and text[m.end() : m.end() + 1] == ")"
        if not n.isdigit() or (len(n) >= 2 and not equation):
            found.add(n)
    return found


def _rounds_to(value: float, text: str) -> bool:
    """``value`` written with the digits of ``text`` (trailing zeros of an integer: rounded to
    that place) is ``text``."""
    if "." in text:
        return f"{value:.{len(text.split('.')[1])}f}" == text
    zeros = len(text) - len(text.rstrip("0"))
    return round(value, -zeros) == int(text)


def _test_function(node_id: str) -> ast.FunctionDef | None:
    path, _, name = node_id.partition("::")
    file = ROOT / path
    if not file.is_file():
        return None
    for node in ast.walk(ast.parse(file.read_text(encoding="utf-8"))):
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef) and node.name == name:
            return node
    return None


def test_every_number_in_physics_md_is_computed_by_the_code():
    found = _numbers(PHYSICS_MD.read_text(encoding="utf-8"))
    unaccounted = sorted(found - set(NUMBERS) - set(HELD))
    assert not unaccounted, f"docs/physics.md: numbers with no source here: {unaccounted}"
    stale = sorted((set(NUMBERS) | set(HELD)) - found)
    assert not stale, f"numbers no longer in docs/physics.md: {stale}"
    wrong = []
    for text, compute in NUMBERS.items():
        values = compute()
        for v in values if isinstance(values, tuple) else (values,):
            if not _rounds_to(float(v), text):
                wrong.append(f"{text} (the code: {v!r})")
    assert not wrong, f"docs/physics.md disagrees with the code: {wrong}"


@pytest.mark.parametrize(("text", "node_id"), sorted(HELD.items()))
def test_held_numbers_are_asserted_by_their_test(text, node_id):
    fn = _test_function(node_id)
    assert fn is not None, f"{node_id} does not exist"
    constants = {
        float(n.value)
        for n in ast.walk(fn)
        if isinstance(n, ast.Constant) and type(n.value) in (int, float)
    }
    assert float(text) in constants, f"{node_id} does not hold {text}"


def test_physics_md_names_every_preset():
    text = PHYSICS_MD.read_text(encoding="utf-8")
    section = text[text.index("## Parameter presets") : text.index("## Errata")]
    table = {m for m in re.findall(r"^\| `([^`]+)`", section, re.M)}
    assert table == set(PRESETS)


# ---- docs/scenes.md: the key table and the readers ------------------------------------------
REQUIRED = object()


@dataclass(frozen=True)
class Key:
    """One row of the key table: the reader's section ("scene" for the top level), the
    spellings, the drive kind it belongs to (None: any), its default (a TOML value, REQUIRED,
    or None where the table describes it in words), the allowed cell and one example per
    spelling."""

    section: str
    spellings: tuple[str, ...]
    when: str | None
    default: Any
    allowed: str
    examples: tuple[Any, ...]


def _toml(text: str) -> Any:
    return tomllib.loads(f"v = {text}")["v"]


def _code_spans(cell: str) -> list[str]:
    return re.findall(r"`([^`]+)`", cell)


@cache
def _key_table() -> tuple[Key, ...]:
    text = SCENES_MD.read_text(encoding="utf-8")
    block = text[text.index("<!-- keys:begin -->") : text.index("<!-- keys:end -->")]
    lines = [line for line in block.splitlines() if line.startswith("|")]
    header = [c.strip() for c in lines[0].strip("|").split("|")]
    keys = []
    for line in lines[2:]:
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        assert len(cells) == len(header), f"docs/scenes.md: bad row {line!r}"
        row = dict(zip(header, cells, strict=True))
        section = "scene" if row["section"] == "top level" else row["section"].strip("`[]")
        spellings = tuple(_code_spans(row["key"]))
        when = re.fullmatch(r'`kind = "(\w+)"`', row["when"])
        spans = _code_spans(row["default"])
        if row["default"].startswith("required"):
            default = REQUIRED
        elif len(spans) == 1 and row["default"] == f"`{spans[0]}`":
            default = _toml(spans[0])
        else:
            default = None
        examples = tuple(_toml(s) for s in _code_spans(row["example"]))
        assert len(examples) == len(spellings), f"docs/scenes.md: one example per spelling: {line}"
        keys.append(Key(section, spellings, when and when[1], default, row["allowed"], examples))
    return tuple(keys)


def _row(spelling: str, section: str | None = None) -> Key:
    rows = [k for k in _key_table() if spelling in k.spellings and section in (None, k.section)]
    assert rows, f"{section}.{spelling} is not in docs/scenes.md"
    return rows[0]


def _default_kind() -> str:
    return _row("kind", "drive").examples[0]


def _put(raw: dict, section: str, key: str, value: Any) -> None:
    (raw if section == "scene" else raw.setdefault(section, {}))[key] = value


def _drop(raw: dict, k: Key) -> None:
    table = raw if k.section == "scene" else raw.get(k.section, {})
    for s in k.spellings:
        table.pop(s, None)


def _base(kind: str) -> dict:
    """The smallest scene of drive ``kind`` that the table allows: its required keys, each
    set to its first example."""
    raw: dict = {}
    for k in _key_table():
        if k.default is REQUIRED and k.when in (None, kind):
            _put(
                raw, k.section, k.spellings[0], kind if k.spellings[0] == "kind" else k.examples[0]
            )
    return raw


@pytest.fixture(scope="module")
def where(tmp_path_factory) -> str:
    """A scene file's path whose folder holds every CSV the table names (the drive table)."""
    folder = tmp_path_factory.mktemp("scene")
    t = np.linspace(0, 10e-3, 11)
    for k in _key_table():
        for ex in k.examples:
            if isinstance(ex, str) and ex.endswith(".csv"):
                np.savetxt(folder / ex, np.c_[t, 1e-4 * t], delimiter=",", header="t_s,u_m")
    return str(folder / "scene.toml")


def _load(raw: dict, where: str) -> Scene:
    return Scene.from_dict(raw, name="doc", source=where)


def _meaning(s: Scene) -> tuple:
    return (s.rows, s.columns, s.params, s.defects, s.physics, s.drive, s.run, s.drive_right)


SPELLINGS = [(k, i) for k in _key_table() for i in range(len(k.spellings))]


@pytest.mark.parametrize(
    ("key", "i"), SPELLINGS, ids=[f"{k.section}.{k.spellings[i]}" for k, i in SPELLINGS]
)
def test_every_key_in_the_table_is_accepted_with_its_example(key, i, where):
    raw = _base(key.when or _default_kind())
    _drop(raw, key)
    _put(raw, key.section, key.spellings[i], key.examples[i])
    _load(raw, where)  # an unknown key, or a value outside the allowed, raises SceneError


def _watch_the_readers(monkeypatch) -> tuple[dict[str, set[str]], dict[tuple[str, str], tuple]]:
    """Record every key the section readers of ``mjcf_gen/scene.py`` look for, by section,
    and the allowed values of each ``choice``: ``_Reader.take``/``quantity``/``choice``, and
    every ``pop``/``get``/``[]`` on the reader's table."""
    seen: dict[str, set[str]] = defaultdict(set)
    choices: dict[tuple[str, str], tuple] = {}
    Reader = scene_module._Reader

    class Watched(dict):
        section = ""

        def pop(self, key, *default):
            seen[self.section].add(key)
            return super().pop(key, *default)

        def get(self, key, default=None):
            seen[self.section].add(key)
            return super().get(key, default)

        def __getitem__(self, key):
            seen[self.section].add(key)
            return super().__getitem__(key)

    init, take, quantity, choice = Reader.__init__, Reader.take, Reader.quantity, Reader.choice

    def watched_init(self, source, section, table):
        init(self, source, section, table)
        self.table = Watched(self.table)
        self.table.section = section

    def watched_take(self, key, *args, **kwargs):
        seen[self.section].add(key)
        return take(self, key, *args, **kwargs)

    def watched_quantity(self, base, units, *args, **kwargs):
        seen[self.section].update(f"{base}_{u}" for u in units)
        return quantity(self, base, units, *args, **kwargs)

    def watched_choice(self, key, allowed, *args, **kwargs):
        choices[(self.section, key)] = tuple(allowed)
        return choice(self, key, allowed, *args, **kwargs)

    monkeypatch.setattr(Reader, "__init__", watched_init)
    monkeypatch.setattr(Reader, "take", watched_take)
    monkeypatch.setattr(Reader, "quantity", watched_quantity)
    monkeypatch.setattr(Reader, "choice", watched_choice)
    return seen, choices


def _read_every_kind(monkeypatch, where):
    seen, choices = _watch_the_readers(monkeypatch)
    for kind in DRIVE_KINDS:
        _load(_base(kind), where)
    seen["scene"] -= set(scene_module.SECTIONS)
    return seen, choices


def test_every_key_the_readers_look_for_is_in_the_table(monkeypatch, where):
    """The readers, run on a scene of every drive kind, look for these keys; each is a row
    (or a spelling of one) of the table, in its section."""
    seen, _ = _read_every_kind(monkeypatch, where)
    assert sum(map(len, seen.values())) > 30  # the watch works
    table = {(k.section, s) for k in _key_table() for s in k.spellings}
    missing = sorted(
        f"{sec}.{key}" for sec, keys in seen.items() for key in keys if (sec, key) not in table
    )
    assert not missing, f"keys the readers accept that docs/scenes.md lacks: {missing}"


def test_drive_right_reads_the_keys_of_drive_kind_by_kind(monkeypatch, where):
    """``[drive_right]`` has one row in the table, which says it takes ``[drive]``'s keys:
    its reader, on a scene of every drive kind given as ``[drive_right]``, looks for exactly
    the keys that ``[drive]``'s reader looks for, with the same choices."""
    seen, choices = _watch_the_readers(monkeypatch)
    for kind in DRIVE_KINDS:
        raw = _base(kind)
        raw["drive_right"] = raw.pop("drive")
        seen["drive"].clear()
        seen["drive_right"].clear()
        _load(raw, where)
        left = _base(kind)
        _load(left, where)
        assert seen["drive_right"] == seen["drive"], kind
        assert len(seen["drive"]) >= 1
    assert choices[("drive_right", "kind")] == choices[("drive", "kind")]


def test_every_key_named_in_scene_py_is_in_the_table():
    """A second net, for keys on paths no scene above reaches: every literal key that
    ``mjcf_gen/scene.py`` passes to ``take``, ``choice`` or ``quantity`` (a base name: one of
    its spellings), or looks up in a reader's ``table``, is in the table; and so is every key
    of every drive kind (its ``Key`` rows in the table of drive kinds), in ``[drive]``'s rows,
    with its kind."""
    tree = ast.parse((ROOT / "mjcf_gen" / "scene.py").read_text(encoding="utf-8"))
    keys, bases = set(), set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and isinstance(node.func, ast.Attribute) and node.args:
            first, attr = node.args[0], node.func.attr
            if not (isinstance(first, ast.Constant) and isinstance(first.value, str)):
                continue
            on_table = (
                isinstance(node.func.value, ast.Attribute) and node.func.value.attr == "table"
            )
            if attr in ("take", "choice") or (on_table and attr in ("pop", "get")):
                keys.add(first.value)
            elif attr == "quantity":
                bases.add(first.value)
        elif (
            isinstance(node, ast.Subscript)
            and isinstance(node.value, ast.Attribute)
            and node.value.attr == "table"
            and isinstance(node.slice, ast.Constant)
        ):
            keys.add(node.slice.value)
    assert len(keys) > 10 and len(bases) >= 3  # the scan works
    spellings = {s for k in _key_table() for s in k.spellings}
    assert keys <= spellings, sorted(keys - spellings)
    assert all(any(s.startswith(f"{b}_") for s in spellings) for b in bases), bases
    drive_rows = {(s, k.when) for k in _key_table() if k.section == "drive" for s in k.spellings}
    declared = {
        (s, kind.name) for kind in DRIVE_KINDS.values() for x in kind.keys
        for s in x.spellings
    }  # fmt: skip
    assert len(declared) > 10  # the table of drive kinds is read
    assert declared <= drive_rows, sorted(declared - drive_rows)


@pytest.mark.parametrize(
    "key",
    [k for k in _key_table() if k.default not in (None, REQUIRED)],
    ids=lambda k: k.spellings[0],
)
def test_a_documented_default_is_the_default(key, where):
    raw = _base(key.when or _default_kind())
    _drop(raw, key)
    left_out = _load(raw, where)
    _put(raw, key.section, key.spellings[0], key.default)
    assert _meaning(_load(raw, where)) == _meaning(left_out)


@pytest.mark.parametrize(
    "key", [k for k in _key_table() if k.default is REQUIRED], ids=lambda k: k.spellings[0]
)
def test_a_required_key_is_required(key, where):
    raw = _base(key.when or _default_kind())
    _load(raw, where)
    _drop(raw, key)
    with pytest.raises(SceneError):
        _load(raw, where)


def test_allowed_values_are_the_code_choices(monkeypatch, where):
    _, choices = _read_every_kind(monkeypatch, where)
    assert len(choices) >= 5
    for (section, key), allowed in choices.items():
        cell = _row(key, section).allowed
        assert {_toml(s) for s in _code_spans(cell)} == set(allowed), f"{section}.{key}"
    dofs = _row("dofs", "physics").allowed
    assert {tuple(_toml(s)) for s in _code_spans(dofs)} == set(scene_module.DOFS)
    fields = _row("fields", "run").allowed
    assert {_toml(s) for s in _code_spans(fields)} == set(scene_module.FIELDS)


def test_the_example_scenes_of_scenes_md_load():
    blocks = re.findall(r"```toml\n(.*?)```", SCENES_MD.read_text(encoding="utf-8"), re.S)
    assert len(blocks) == 2
    for block in blocks:
        Scene.from_dict(tomllib.loads(block), name="doc")
    shipped = ROOT / "models" / "scenes" / "sample_6x40.toml"
    assert tomllib.loads(blocks[0]) == tomllib.loads(shipped.read_text(encoding="utf-8"))


# ---- paths named by the documents ----------------------------------------------------------
PATH = re.compile(r"[A-Za-z0-9_.*<>/-]+(::[A-Za-z0-9_\[\].-]+)?")


def _named_paths(md: Path, text: str | None = None) -> list[str]:
    """The repository paths that ``md`` names, from the repository root.

    The rule:

    - Look at inline code spans (outside fenced blocks) and at the relative targets of
      Markdown links and images (resolved from ``md``'s folder).
    - Split a span at whitespace and ``=`` (``--mjcf=models/...``), so the scripts, scenes and
      tests that a command line names are checked too.
    - A piece names a repository path if it contains a ``/``, has a letter, and is made only
      of ``A-Z a-z 0-9 _ . - / * < >``, optionally followed by ``::test_name``. So formulas
      (``Δθ/l²``, ``(k/2)``) and URLs (``tcp://HOST:PORT``) are not paths, and neither is a
      bare file name (``report.md``, ``results.csv``, ``F.npz``): those are named relative to
      a folder the text gives, while a repository path is always written from the root.
    - Not repository paths: outputs under ``out/`` (what ``evs reproduce`` writes),
      placeholders, whose first part is written in capitals (``DIR/results.csv``,
      ``OUT/cache``), and timesteps written as a fraction of the record period (``T_rec/8``).
    - ``<scene>`` and ``*`` are wildcards: at least one file must match.
    """
    if text is None:
        text = md.read_text(encoding="utf-8")
    text = re.sub(r"^```.*?^```[^\n]*$", "", text, flags=re.S | re.M)
    paths = []
    for span in re.findall(r"`([^`]+)`", text):
        for piece in re.split(r"\s+|=", span):
            piece = piece.rstrip(",;")
            if not ("/" in piece and re.search("[A-Za-z]", piece) and PATH.fullmatch(piece)):
                continue
            if piece.startswith(("out/", "./out/")) or re.match(r"[A-Z][A-Z0-9_]*(/|$)", piece):
                continue
            if re.fullmatch(r"T_rec/[0-9A-Za-z]+", piece):  # a timestep: the record period / N
                continue
            paths.append(piece)
    for target in re.findall(r"\]\(([^)\s]+)\)", text):
        if re.match(r"[a-z]+:", target) or target.startswith("#"):
            continue
        file = (md.parent / target.split("#")[0]).resolve()
        paths.append(file.relative_to(ROOT).as_posix())
    return paths


def _exists(path: str) -> bool:
    file, _, test = path.partition("::")
    pattern = re.sub(r"<[^>]*>", "*", file)
    if "*" in pattern:
        return any(ROOT.glob(pattern.rstrip("/")))
    if not (ROOT / file).exists():
        return False
    return not test or _test_function(f"{file}::{test.split('[')[0]}") is not None


@pytest.mark.parametrize("md", DOCUMENTS, ids=lambda p: p.relative_to(ROOT).as_posix())
def test_every_path_a_document_names_exists(md):
    paths = _named_paths(md)
    assert len(paths) >= 5  # the rule finds the paths
    missing = sorted({p for p in paths if not _exists(p)})
    assert not missing, f"{md.name} names paths that are not in the repository: {missing}"


def test_path_rule():
    """The rule above on made-up text: what counts as a repository path and what does not."""
    text = (
        "`tests/system/test_docs.py::test_path_rule` `python benchmarks/x.py --out DIR` "
        "`--mjcf=models/mjcf/a.xml` `out/report.md` `DIR/results.csv` `report.md` "
        "`k_θ Δθ/l² (e_z × r_p)` `V = (k/2)|Δl|²` `--scheduler tcp://HOST:PORT` "
        "`models/mjcf/<scene>.xml` [a](physics.md) [b](https://example.org/x.md)\n"
        "```\nin/a/fence.py\n```\n"
    )
    assert _named_paths(PHYSICS_MD, text) == [
        "tests/system/test_docs.py::test_path_rule",
        "benchmarks/x.py",
        "models/mjcf/a.xml",
        "models/mjcf/<scene>.xml",
        "docs/physics.md",
    ]
    assert _exists("tests/system/test_docs.py::test_path_rule") and _exists(
        "models/mjcf/<scene>.xml"
    )
    assert not _exists("tests/system/test_docs.py::no_such_test") and not _exists(
        "reference/x.toml"
    )


def test_documents_cite_only_files_of_the_project():
    """The notes, the scene keys and the paper values are the project's own files."""
    for md in DOCUMENTS:
        text = md.read_text(encoding="utf-8")
        for stale in ("PHYSICS.md", "DESIGN", "reference/paper_values", "shared/"):
            assert stale not in text, f"{md.name} cites {stale!r}, which is not in the project"
    readme = README.read_text(encoding="utf-8")
    for own in ("analysis/paper_values.toml", "docs/physics.md", "docs/scenes.md"):
        assert own in readme


# ---- the README is short; each generated block is in one place -----------------------------
README_LINES = 250  # a README a newcomer reads in five minutes; the rest is in docs/


def test_readme_is_short_and_links_every_page():
    lines = README.read_text(encoding="utf-8").splitlines()
    assert len(lines) <= README_LINES, f"README.md has {len(lines)} lines: move text to docs/"
    text = "\n".join(lines)
    for page in sorted((ROOT / "docs").glob("*.md")):
        assert f"](docs/{page.name})" in text, f"README.md does not link docs/{page.name}"


def test_every_generated_block_is_in_one_document_once():
    found = docs_blocks.names()
    assert len(found) >= 9  # values, pairings, inertia, crosscheck, e6, lateral, maps, ...
    assert len(set(found)) == len(found), sorted(n for n in found if found.count(n) > 1)
    for name in found:
        docs_blocks.find(name)  # begin and end once each, in order, in one document


def test_a_block_is_found_in_any_document_and_only_once(tmp_path):
    a, b = tmp_path / "a.md", tmp_path / "b.md"
    a.write_text("x\n<!-- t:begin -->\n| 1 |\n<!-- t:end -->\n", encoding="utf-8")
    b.write_text("nothing here\n", encoding="utf-8")
    assert docs_blocks.find("t", [b, a]) == (a, "| 1 |\n")
    with pytest.raises(AssertionError, match="exactly one document"):
        docs_blocks.find("missing", [a, b])
    b.write_text(a.read_text(encoding="utf-8"), encoding="utf-8")
    with pytest.raises(AssertionError, match="exactly one document"):
        docs_blocks.find("t", [a, b])
    a.write_text(2 * b.read_text(encoding="utf-8"), encoding="utf-8")
    with pytest.raises(AssertionError, match="2x begin"):
        docs_blocks.find("t", [a])
    a.write_text("<!-- t:end -->\n<!-- t:begin -->\n", encoding="utf-8")
    with pytest.raises(AssertionError, match="ends before it begins"):
        docs_blocks.find("t", [a])
