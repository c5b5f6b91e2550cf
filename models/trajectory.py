"""Trajectory: the common output of every model, and its NPZ file format.

Arrays (SI): ``t`` (nt,) s; ``u``, ``v`` (nt, rows, cols) m, x and y displacement of each square's
centre; ``theta`` (nt, rows, cols) rad in the paper's convention ``theta = (-1)^(i+j) rz``;
optionally ``energy`` (nt,) J, and, where the scene records them (``run.fields``), the
velocities ``u_t``, ``v_t`` (nt, rows, cols) m/s and ``theta_t`` rad/s. ``state`` is the
model's full state at the last record (:class:`evs.models.state.State`,
:meth:`Trajectory.final_state`), to continue the run from. ``meta`` holds the scene,
parameters, model, variant, integrator, timestep, wall time and package versions. Files are
written atomically; a file keeps the state as the arrays ``state_q``, ``state_v`` and
``meta["state"]`` (its time, model and layout).

A file's meta also holds :data:`CHECKSUM_KEY`, the SHA-256 of its arrays
(:func:`arrays_checksum`), written by :meth:`Trajectory.save`; :meth:`Trajectory.load` checks
the arrays against it (a file whose arrays are not the ones its meta was written with, another
run's under this meta, is refused) and leaves it out of the loaded ``meta``. A file written
before checksums were stored is loaded with one warning line on stderr, or refused with
``unverified="refuse"`` (the trajectory cache: a miss).
"""

from __future__ import annotations

import functools
import hashlib
import io
import json
import platform
import sys
from dataclasses import dataclass, field
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np

from evs.mjcf_gen.files import atomic_write
from evs.models.state import State, StateError

ARRAYS = ("t", "u", "v", "theta", "energy", "u_t", "v_t", "theta_t", "state_q", "state_v")
REQUIRED = ("t", "u", "v", "theta")
VELOCITIES = ("u_t", "v_t", "theta_t")  # the recorded velocities, where the scene asks for them
# The meta keys that describe a model's own run, in the order of ``evs.models.runs.META_KEYS``
# (which adds build_s, wall_s, versions, scene and settings).
MODEL_META_KEYS = ("model", "method", "variant", "timestep", "rtol", "atol", "steps", "nfev")


PACKAGES = ("elastic-vector-solitons", "mujoco", "numpy", "scipy", "numba")
# The key of a file's meta that holds arrays_checksum() of its arrays.
CHECKSUM_KEY = "arrays_sha256"
UNVERIFIED = ("warn", "refuse")  # what Trajectory.load does with a file without a checksum


def arrays_checksum(arrays: dict[str, np.ndarray | None]) -> str:
    """SHA-256 (64 hex digits) of a trajectory's arrays: for each of :data:`ARRAYS` present
    (not None), in that order (t, u, v, theta, energy, u_t, v_t, theta_t, state_q, state_v), the
    line ``"<name> <dtype> <shape>\n"``
    (numpy's ``dtype.str``, e.g. ``<f8``, and the shape as a Python tuple, e.g. ``(61, 6, 40)``),
    then the array's bytes in C order."""
    h = hashlib.sha256()
    for name in ARRAYS:
        a = arrays.get(name)
        if a is None:
            continue
        a = np.ascontiguousarray(a)
        h.update(f"{name} {a.dtype.str} {tuple(a.shape)}\n".encode())
        h.update(a.tobytes())
    return h.hexdigest()


@functools.cache
def _versions(names: tuple[str, ...]) -> tuple[tuple[str, str], ...]:
    out = {"python": platform.python_version()}
    for name in names:
        try:
            out[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            out[name] = "not installed"
    return tuple(out.items())


def versions(*extra: str) -> dict[str, str]:
    """Versions of Python and the packages a result depends on (:data:`PACKAGES`), and of
    ``extra`` packages (the report adds matplotlib); read once per process."""
    return dict(_versions(PACKAGES + extra))


def model_meta(
    model: str,
    method: str,
    *,
    variant: str | None = None,
    timestep: float | None = None,
    rtol: float | None = None,
    atol: float | None = None,
    steps: int | None = None,
    nfev: int | None = None,
    **extra: Any,
) -> dict[str, Any]:
    """The ``meta`` a model writes into its Trajectory: the :data:`MODEL_META_KEYS` that apply
    to it (those not None), then its own ``extra`` keys. The one place these keys are spelled;
    ``evs.models.runs.simulate`` fills in the rest of ``META_KEYS``."""
    common = {
        "model": model,
        "method": method,
        "variant": variant,
        "timestep": timestep,
        "rtol": rtol,
        "atol": atol,
        "steps": steps,
        "nfev": nfev,
    }
    return {k: v for k, v in common.items() if v is not None} | extra


@dataclass
class Trajectory:
    """Recorded motion of a rows x cols lattice (see the module docstring for units)."""

    t: np.ndarray
    u: np.ndarray
    v: np.ndarray
    theta: np.ndarray
    meta: dict[str, Any] = field(default_factory=dict)
    energy: np.ndarray | None = None
    u_t: np.ndarray | None = None
    v_t: np.ndarray | None = None
    theta_t: np.ndarray | None = None
    state: State | None = None

    def __post_init__(self) -> None:
        nt = len(self.t)
        for name in ("u", "v", "theta", *VELOCITIES):
            a = getattr(self, name)
            if a is None:
                continue
            if a.ndim != 3 or a.shape[0] != nt:
                raise ValueError(
                    f"Trajectory.{name} has shape {a.shape}: expected ({nt}, rows, cols)"
                )
        if not (self.u.shape == self.v.shape == self.theta.shape):
            raise ValueError("Trajectory.u, v and theta must have the same shape")
        for name in VELOCITIES:
            if getattr(self, name) is not None and getattr(self, name).shape != self.u.shape:
                raise ValueError(f"Trajectory.{name} must have u's shape {self.u.shape}")
        if self.energy is not None and self.energy.shape != (nt,):
            raise ValueError(f"Trajectory.energy has shape {self.energy.shape}: expected ({nt},)")

    @property
    def shape(self) -> tuple[int, int]:
        """(rows, cols)."""
        return self.u.shape[1], self.u.shape[2]

    def final_state(self) -> State:
        """The model's state at the last record: run the same scene from it
        (``simulate(scene, ..., initial_state=traj.final_state())``) to continue this run.

        Raises:
            StateError: the trajectory holds none (made by hand, or saved before states were
                kept).
        """
        if self.state is None:
            raise StateError(
                "this trajectory holds no final state (made without a model, or saved before "
                "states were kept): rerun it with evs.models.runs.simulate"
            )
        return self.state

    def _arrays(self) -> dict[str, np.ndarray]:
        """The arrays a file holds (:data:`ARRAYS`), the state's included."""
        arrays = {k: getattr(self, k) for k in ARRAYS[:-2] if getattr(self, k) is not None}
        if self.state is not None:
            arrays |= {"state_q": self.state.q, "state_v": self.state.v}
        return arrays

    def save(self, path: str | Path) -> Path:
        """Write an NPZ (arrays plus ``meta`` as JSON, with the arrays' checksum
        :data:`CHECKSUM_KEY`, and the final state's time, model and layout) atomically."""
        arrays = self._arrays()
        meta = self.meta | {CHECKSUM_KEY: arrays_checksum(arrays)}
        if self.state is not None:
            meta |= {"state": self.state.as_meta()}
        meta = json.dumps(meta, sort_keys=True, default=_jsonable)

        def write(fh) -> None:
            buf = io.BytesIO()
            np.savez(buf, meta=np.array(meta), **arrays)
            fh.write(buf.getvalue())

        return atomic_write(path, write)

    @classmethod
    def load(cls, path: str | Path, *, unverified: str = "warn") -> Trajectory:
        """Read a file written by :meth:`save`, its arrays checked against the checksum in
        its meta (:data:`CHECKSUM_KEY`, left out of the loaded ``meta``).

        Args:
            unverified: a file without a checksum (written before they were stored):
                ``"warn"``, load it with one warning line on stderr; ``"refuse"``, a
                TrajectoryFileError.

        Raises:
            TrajectoryFileError: (a ValueError) one line naming the file and what is wrong with
                it: missing, empty, not an NPZ (a text file, say), truncated or damaged (a bad
                CRC), holding other arrays than a trajectory's, or arrays of the wrong shape;
                arrays that do not match its checksum (another run's arrays under its meta);
                no checksum, with ``unverified="refuse"``.
            ValueError: ``unverified`` is not one of :data:`UNVERIFIED`.
        """
        if unverified not in UNVERIFIED:
            raise ValueError(f"unverified = {unverified!r}: allowed {', '.join(UNVERIFIED)}")
        path = Path(path)

        def bad(why: str) -> TrajectoryFileError:
            return TrajectoryFileError(f"{path}: {why}")

        try:
            with open(path, "rb") as fh:
                head = fh.read(4)
        except OSError as exc:
            raise bad(f"cannot read it ({exc.strerror or exc})") from None
        if not head:
            raise bad("empty file, not a trajectory")
        if head != b"PK\x03\x04":
            raise bad("not a trajectory file (a trajectory is an NPZ written by `evs run`)")
        try:
            with np.load(path, allow_pickle=False) as z:
                names = set(z.files)
                missing = [k for k in ("meta", *REQUIRED) if k not in names]
                foreign = sorted(names - {"meta", *ARRAYS})
                if missing or foreign:
                    what = [f"missing {', '.join(missing)}"] if missing else []
                    what += [f"unexpected {', '.join(foreign)}"] if foreign else []
                    raise bad(f"not a trajectory file: arrays {'; '.join(what)}")
                meta = json.loads(str(z["meta"]))
                arrays = {k: z[k] for k in ARRAYS if k in names}
        except TrajectoryFileError:
            raise
        except json.JSONDecodeError:
            raise bad("damaged: its meta is not JSON") from None
        except ValueError as exc:
            if "allow_pickle" in str(exc):
                raise bad("not a trajectory file: it holds Python objects") from None
            raise bad(f"damaged or truncated ({exc})") from None
        except Exception as exc:  # zipfile.BadZipFile (bad CRC, cut short), EOFError, zlib
            raise bad(f"damaged or truncated ({type(exc).__name__}: {exc})") from None
        stored = meta.pop(CHECKSUM_KEY, None) if isinstance(meta, dict) else None
        try:
            state = _state(meta.pop("state", None) if isinstance(meta, dict) else None, arrays)
            fields = {k: a for k, a in arrays.items() if k not in ("state_q", "state_v")}
            traj = cls(meta=meta, state=state, **fields)
        except (TypeError, ValueError, KeyError) as exc:
            raise bad(f"not a trajectory: {exc}") from None
        if stored is None:
            why = (
                f"no arrays checksum in its meta ({CHECKSUM_KEY}): written before checksums "
                "were stored, so its arrays cannot be checked against its meta"
            )
            if unverified == "refuse":
                raise bad(why)
            print(f"warning: {path}: {why}", file=sys.stderr, flush=True)
        elif stored != (actual := arrays_checksum(arrays)):
            raise bad(
                f"its arrays are not the ones its meta was written with (checksum "
                f"{str(stored)[:16]}..., the arrays' {actual[:16]}...): another run's arrays, "
                "or a damaged file"
            )
        return traj


def _state(info: dict[str, Any] | None, arrays: dict[str, np.ndarray]) -> State | None:
    """The State a file keeps (``meta["state"]`` and the arrays ``state_q``, ``state_v``)."""
    if info is None and "state_q" not in arrays:
        return None
    return State(info["t"], arrays["state_q"], arrays["state_v"], info["model"], info["layout"])


class TrajectoryFileError(ValueError):
    """A file that :meth:`Trajectory.load` cannot read as a Trajectory (a user error)."""


def _jsonable(x: Any) -> Any:
    if isinstance(x, np.generic):
        return x.item()
    if isinstance(x, np.ndarray):
        return x.tolist()
    if isinstance(x, Path):
        return str(x)
    raise TypeError(f"cannot store {type(x).__name__} in trajectory metadata")
