"""sin and cos for compiled kernels, vectorisable: the lattice's (:mod:`evs.models.lattice_fast`)
and the chain's (:mod:`evs.models.chain_fast`), which share it."""

from __future__ import annotations

import math

import numba

# sin and cos for the compiled kernel: fdlibm's reduction by pi/2 (Cody-Waite with 33 + 53 bits
# of pi/2: k pi/2 is exact for |k| < 2**20, here |k| < 7e4) and its minimax polynomials on
# [-pi/4, pi/4], branch-free so that the loop over squares vectorises (libm's scalar calls took
# 1.4 of the ~5 us of the 6x40 sample's RHS; this takes 0.45). Within SINCOS_MAX it agrees with
# numpy to 1.1e-16 (tests/models/test_lattice_fast.py); beyond it, or on a NaN, libm is used.
SINCOS_MAX = 1e5
_TWO_OVER_PI = 6.36619772367581382433e-01
_PIO2_1 = 1.57079632673412561417e00
_PIO2_1T = 6.07710050650619224932e-11
_S1, _S2, _S3 = -1.66666666666666324348e-01, 8.33333333332248946124e-03, -1.98412698298579493134e-04
_S4, _S5, _S6 = 2.75573137070700676789e-06, -2.50507602534068634195e-08, 1.58969099521155010221e-10
_C1, _C2, _C3 = 4.16666666666666019037e-02, -1.38888888888741095749e-03, 2.48015872894767294178e-05
_C4, _C5, _C6 = -2.75573143513906633035e-07, 2.08757232129817482790e-09, -1.13596475577881948265e-11


@numba.njit(cache=True)
def sincos_into(x, C, S):  # pragma: no cover - compiled
    """``C[:] = cos(x)``, ``S[:] = sin(x)``; libm's when some ``|x|`` exceeds
    :data:`SINCOS_MAX` (or is NaN)."""
    bad = 0
    for s in range(x.shape[0]):
        xs = x[s]
        bad += not abs(xs) <= SINCOS_MAX
        k = math.floor(xs * _TWO_OVER_PI + 0.5)
        r = (xs - k * _PIO2_1) - k * _PIO2_1T
        z = r * r
        sn = r + r * z * (_S1 + z * (_S2 + z * (_S3 + z * (_S4 + z * (_S5 + z * _S6)))))
        cs = 1.0 - 0.5 * z + z * z * (_C1 + z * (_C2 + z * (_C3 + z * (_C4 + z * (_C5 + z * _C6)))))
        quad = k - 4.0 * math.floor(0.25 * k)  # x = k pi/2 + r, quadrant k mod 4
        odd = quad == 1.0 or quad == 3.0
        s1 = cs if odd else sn
        c1 = sn if odd else cs
        S[s] = -s1 if quad >= 2.0 else s1
        C[s] = -c1 if (quad == 1.0 or quad == 2.0) else c1
    if bad:
        for s in range(x.shape[0]):
            C[s] = math.cos(x[s])
            S[s] = math.sin(x[s])
