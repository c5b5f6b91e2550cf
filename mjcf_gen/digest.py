"""Keys that do not depend on a float's last bit.

A key, hash or file name that is kept (a cache file's name, a results row's ``key`` column, a
map's folder) must be the same on every machine for the same input. A float that was computed
through a transcendental function (``np.geomspace``, ``np.exp``, ``np.log``) can differ in its
last bits between CPUs: numpy takes SIMD paths (AVX2, AVX-512) whose results differ by a few
ulps (``+ - * /`` and ``sqrt`` are rounded the same everywhere), and ``repr`` of such a float
shows every bit. :func:`digest` hashes its
input after :func:`canonical` has rounded every float to :data:`SIGNIFICANT_DIGITS` significant
digits.

Why 12: a float64 holds 15.95 decimal digits; the SIMD paths differ by up to 4 ulps (measured:
``np.geomspace(0.002, 0.33, 25)`` against the correctly rounded values), i.e. in the 16th
digit, so 12 digits leave a factor of 1000 between the noise and the last digit kept, while any
two values that a user writes or a grid spaces apart (relative steps far above 1e-12) still
key differently. Rounding alone cannot be perfect: a value within an ulp of a rounding midpoint
of the 12th digit (a chance of 2e-5 to 4e-4 per value and ulp) can still round two ways; that
is why the grids themselves are computed the same on every machine
(:func:`evs.analysis.sweep.spaced`) and ``tests/system/test_keys.py`` nudges every shipped
key's input floats by one ulp.

In-memory keys that never leave the process (:func:`evs.mjcf_gen.build.structure_key`,
``evs.models.engine._stability_key``) stay exact: there reuse must be bit-exact, and the
process never meets another CPU's floats.
"""

from __future__ import annotations

import datetime
import hashlib
import json
import math
from typing import Any

import numpy as np

SIGNIFICANT_DIGITS = 12


def round_float(x: float) -> float:
    """``x`` rounded to :data:`SIGNIFICANT_DIGITS` significant digits; ``-0.0`` is ``0.0``, and
    NaN and the infinities are themselves (one NaN: its sign and payload are dropped)."""
    x = float(x)
    if math.isnan(x):
        return math.nan
    if math.isinf(x):
        return x
    return float(format(x, f".{SIGNIFICANT_DIGITS}g")) + 0.0  # + 0.0: -0.0 -> 0.0


def _key(k: Any) -> str:
    return k if isinstance(k, str) else str(canonical(k))


def canonical(obj: Any) -> Any:
    """``obj`` as JSON-able data in which every float (Python's, numpy's, the elements of numpy
    arrays) is :func:`round_float` of it: dicts (keys as strings), lists and tuples (as lists)
    are walked; strings, None, bools and integers (numpy's as Python's) are kept; dates and
    times (TOML's) become their ISO text.

    Raises:
        TypeError: ``obj`` holds a value of another type (its type is named).
    """
    if obj is None or isinstance(obj, str | bool):
        return obj
    if isinstance(obj, np.bool_):
        return bool(obj)
    if isinstance(obj, int | np.integer):
        return int(obj)
    if isinstance(obj, float | np.floating):
        return round_float(obj)
    if isinstance(obj, np.ndarray):
        return canonical(obj.tolist())
    if isinstance(obj, dict):
        return {_key(k): canonical(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [canonical(v) for v in obj]
    if isinstance(obj, datetime.date | datetime.time):
        return obj.isoformat()
    raise TypeError(
        f"digest: a {type(obj).__name__} ({obj!r}) cannot be keyed: allowed None, str, bool, int, "
        "float, numpy scalars and arrays, dates, and dicts, lists and tuples of them"
    )


def digest(obj: Any, *, length: int = 16) -> str:
    """The first ``length`` hex digits of the SHA-256 of ``json.dumps(canonical(obj),
    sort_keys=True)``: the same on every machine for inputs that differ only in the last bits
    of their floats (NaN and the infinities are spelled ``NaN``, ``Infinity``, ``-Infinity``).

    Raises:
        TypeError: ``obj`` holds a value :func:`canonical` does not take.
        ValueError: ``length`` is not an integer from 1 to 64.
    """
    if not (isinstance(length, int) and not isinstance(length, bool) and 1 <= length <= 64):
        raise ValueError(f"digest: length = {length!r}: allowed an integer from 1 to 64")
    text = json.dumps(canonical(obj), sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:length]
