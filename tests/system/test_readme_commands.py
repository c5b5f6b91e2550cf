"""Every `evs` command the documentation shows runs, so that the examples cannot go stale.

- Each ``evs ...`` line of a shell code block (```sh, ```console, ```bash or a bare ```) in
  README.md and docs/*.md runs through ``evs.analysis.cli.main`` from a fresh directory, in
  the order written, with small overrides where a command is long (:func:`_shorter`): a sweep
  runs its spec on a 2 x 2 corner of its grid, a run records 2 ms. Before this test, the
  README's `evs plot ... --z arrival_ms_40` named a column the shipped spec does not make.
- Each inline `evs VERB ...` span names only options that VERB has.
- docs/sweeps.md's excerpt of a shipped spec is that spec's text.
"""

from __future__ import annotations

import re
import shlex
import tomllib
from pathlib import Path

from evs.analysis import cli, sweep

ROOT = Path(__file__).resolve().parents[2]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
SHELL = {"", "sh", "console", "bash", "shell"}  # the languages of a shell code block
LONG = {"reproduce", "bench", "crosscheck"}  # minutes each: their own tests cover them


def _commands(path: Path) -> list[list[str]]:
    out, fence = [], None  # fence: the open block's language
    for line in path.read_text(encoding="utf-8").splitlines():
        if line.startswith("```"):
            fence = line[3:].strip() if fence is None else None
        elif fence in SHELL and line.removeprefix("$ ").startswith("evs "):
            out.append(shlex.split(line.removeprefix("$ "), comments=True)[1:])
    return out


def _small_spec(name: str) -> dict:
    """The shipped spec ``name`` on the first two values of each axis."""
    raw = tomllib.loads(sweep.spec_path(name).read_text(encoding="utf-8"))
    for key, axis in raw.get("axes", {}).items():
        if isinstance(axis, dict):
            spacing = axis.get("spacing", "linear")
            axis = sweep.spaced(axis["start"], axis["stop"], axis["num"], spacing)
        raw["axes"][key] = list(axis[:2])
    return raw


def _shorter(argv: list[str]) -> list[str]:
    """``argv`` made short enough for a test: a run records 2 ms."""
    return [*argv, "--set", "run.duration_ms=2"] if argv[0] == "run" else argv


COMMANDS = [(p.relative_to(ROOT).as_posix(), c) for p in DOCS for c in _commands(p)]


def test_the_docs_show_commands():
    verbs = {c[0] for _, c in COMMANDS}
    assert {"sweep", "plot"} <= verbs, verbs


def test_every_shown_command_runs(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    real_load = sweep.load_spec

    def small(spec, **kw):  # a shipped spec by name runs on a 2 x 2 corner of its grid
        if isinstance(spec, str) and not Path(spec).exists():
            return real_load(_small_spec(spec), source=f"{spec} (2 x 2)", **kw)
        return real_load(spec, **kw)

    monkeypatch.setattr(sweep, "load_spec", small)
    ran = 0
    for where, argv in COMMANDS:
        if argv[0] in LONG:
            continue
        rc = cli.main(_shorter(argv))
        assert rc == 0, f"{where}: `evs {shlex.join(argv)}` exited {rc}"
        ran += 1
    assert ran >= 2


def _inline_commands() -> list[tuple[str, list[str]]]:
    out = []
    for path in DOCS:
        for span in re.findall(r"`(evs [^`]+)`", path.read_text(encoding="utf-8")):
            out.append((path.name, span.split()[1:]))
    return out


def test_inline_commands_name_only_options_their_verb_has():
    parser = cli.build_parser()
    verbs = next(a for a in parser._actions if a.dest == "verb").choices
    checked = 0
    for where, words in _inline_commands():
        if not words or words[0] not in verbs:
            continue
        have = set(verbs[words[0]]._option_string_actions)
        for w in words[1:]:
            flag = w.strip("[]|,.;:()").split("=")[0]
            if flag.startswith("--"):
                assert flag in have, f"{where}: `evs {' '.join(words)}`: {words[0]} has no {flag}"
                checked += 1
    assert checked > 20


def test_sweeps_md_spec_excerpt_is_the_shipped_spec():
    text = (ROOT / "docs" / "sweeps.md").read_text(encoding="utf-8")
    block = re.search(r"`impacts_engine` is .*?```toml\n(.*?)```", text, re.S).group(1)
    spec = sweep.spec_path("impacts_engine").read_text(encoding="utf-8")
    for line in block.splitlines():
        if line.startswith("# ..."):
            continue
        assert line in spec.splitlines(), line
