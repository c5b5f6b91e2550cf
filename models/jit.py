"""What the compiled (numba) kernels of the lattice ODE and the chain share besides their sin/cos
(:mod:`evs.models.sincos`) and their RK4 (:mod:`evs.models.integrators`): timing a kernel's
compile."""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any


def compile_time(kernel: Any, call: Callable[[], Any]) -> float:
    """Run ``call()`` (a warm-up of the numba dispatcher ``kernel``) unless ``kernel`` is
    compiled in this process already; its time if it compiled or loaded ``kernel`` from numba's
    cache, else 0. (``kernel.overloads`` holds its compiled signatures: counting them is cheaper
    than ``kernel.signatures``, which a warm run would pay for each call.)"""
    before = len(kernel.overloads)
    if before:  # compiled in this process already (the kernels' argument types never change)
        return 0.0
    t = time.perf_counter()
    call()
    t = time.perf_counter() - t
    return t if len(kernel.overloads) > before else 0.0
