"""Atomic file output: write to a temporary file beside the target, then rename.

A failed or interrupted write never leaves a half-written file at the target path.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import IO


def _probe(directory: Path) -> None:
    """Create and remove a file in ``directory``: the one test that a read-only mount, an
    immutable directory or a full disk cannot pass (``os.access`` says yes to root)."""
    fd, tmp = tempfile.mkstemp(dir=directory, prefix=".evs-probe-")
    os.close(fd)
    os.unlink(tmp)


def check_writable_dir(path: str | Path, option: str = "output directory") -> Path:
    """Create ``path`` (and parents) if needed; raise ValueError, one line starting with
    ``option`` (the command-line option, say), if no file can be written there. Call it before
    any simulation, so that a run is never lost to its output."""
    p = Path(path)
    try:
        p.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ValueError(f"{option} {str(p)!r} cannot be created: {exc.strerror}") from None
    try:
        _probe(p)
    except OSError as exc:
        raise ValueError(f"{option} {str(p)!r} is not writable: {exc.strerror}") from None
    return p


def check_writable_file(path: str | Path, suffixes: tuple[str, ...], option: str = "--out") -> Path:
    """Check, before any work, that ``path`` can be written: an allowed suffix, an existing and
    writable directory, and, if the file exists, a regular file that may be replaced."""
    p = Path(path)
    if p.suffix.lower() not in suffixes:
        allowed = " or ".join(suffixes)
        raise ValueError(f"{option} {str(path)!r}: allowed a name ending in {allowed}")
    parent = p.parent if str(p.parent) else Path(".")
    if not parent.is_dir():
        raise ValueError(f"{option} {str(path)!r}: directory {str(parent)!r} does not exist")
    try:
        _probe(parent)
    except OSError as exc:
        raise ValueError(
            f"{option} {str(path)!r}: directory {str(parent)!r} is not writable: {exc.strerror}"
        ) from None
    if p.exists() and (not p.is_file() or not os.access(p, os.W_OK)):
        why = "not a regular file" if not p.is_file() else "it cannot be replaced (immutable?)"
        raise ValueError(f"{option} {str(path)!r}: {why}")
    return p


@contextlib.contextmanager
def atomic_path(path: str | Path) -> Iterator[Path]:
    """A temporary path beside ``path`` (same suffix, for writers that go by extension); renamed
    to ``path`` when the block succeeds, removed when it fails."""
    target = Path(path)
    parent = target.parent if str(target.parent) else Path(".")
    if not parent.is_dir():
        raise ValueError(f"cannot write {str(target)!r}: directory {str(parent)!r} does not exist")
    try:
        fd, tmp = tempfile.mkstemp(dir=parent, prefix=f".{target.stem}.", suffix=target.suffix)
    except OSError as exc:
        raise ValueError(f"cannot write {str(target)!r}: {exc.strerror}") from None
    os.close(fd)
    try:
        yield Path(tmp)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; give the file the usual mode
        try:
            os.replace(tmp, target)
        except OSError as exc:
            raise ValueError(f"cannot write {str(target)!r}: {exc.strerror}") from None
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def atomic_write(path: str | Path, write: Callable[[IO[bytes]], None]) -> Path:
    """Call ``write(fh)`` on a temporary binary file, then rename it to ``path``."""
    with atomic_path(path) as tmp, open(tmp, "wb") as fh:
        write(fh)
    return Path(path)


def atomic_write_text(path: str | Path, text: str) -> Path:
    """Write ``text`` (UTF-8) to ``path`` atomically."""
    return atomic_write(path, lambda fh: fh.write(text.encode("utf-8")))


def shipped_or_path(name_or_path: str | Path, folder: Path) -> Path | None:
    """A TOML file by path or by the name of one shipped in ``folder``: an existing path as
    given, else ``folder/<name>.toml`` for a bare name (``sample_6x40``, ``impacts_lattice``),
    else None (the caller names what is allowed: ``sorted(folder.glob("*.toml"))``)."""
    p = Path(name_or_path)
    if p.is_file():
        return p
    if p.suffix in ("", ".toml") and p.parent == Path("."):
        shipped = folder / f"{p.stem}.toml"
        if shipped.is_file():
            return shipped
    return None
