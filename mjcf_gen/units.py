"""Unit suffixes of scene keys and their factors to SI, per quantity.

A dimensional scene key is written ``<base>_<unit>`` (``u_max_mm``, ``duration_ms``); the
reader (:mod:`evs.mjcf_gen.scene`) multiplies the value by the unit's factor and stores SI.
Units are never guessed: a bare base (``u_max``) is an error that lists these spellings.
"""

from __future__ import annotations

import math

LENGTH = {"m": 1.0, "mm": 1e-3}
TIME = {"s": 1.0, "ms": 1e-3}
SPEED = {"m_s": 1.0, "mm_s": 1e-3}
ANGLE = {"rad": 1.0, "deg": math.pi / 180}
ROTATION = {"rad": 1.0}  # a rotation amplitude: radians only
MASS = {"kg": 1.0, "g": 1e-3}
INERTIA = {"kg_m2": 1.0, "g_mm2": 1e-9}
FREQ = {"hz": 1.0}
STIFFNESS = {"N_m": 1.0}
TORSION = {"N_m_rad": 1.0}
DAMPING = {"N_m_s_rad": 1.0}

# every unit table, for turning a written key back into its base (``u_max_mm`` -> ``u_max``)
ALL = (LENGTH, TIME, SPEED, ANGLE, ROTATION, MASS, INERTIA, FREQ, STIFFNESS, TORSION, DAMPING)


def base_of(key: str) -> str:
    """``u_max_mm`` -> ``u_max``; the longest matching unit suffix wins (``_m_s`` over ``_s``);
    a key with no unit suffix is its own base."""
    for u in sorted({u for table in ALL for u in table}, key=len, reverse=True):
        if key.endswith(f"_{u}"):
            return key[: -len(u) - 1]
    return key
