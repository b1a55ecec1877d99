"""The optional compiled kernel of :func:`hydrosleigh.batch.asymptotics` (extra ``[fast]``: numba).

Imported only by :mod:`hydrosleigh.batch` when numba is installed and the batch is large; the NumPy path
computes the same formulas in the same order (``tests/test_batch.py`` compares the two). One pass over the
rows: the Sylvester fast test of positive definiteness and every initial-data-free asymptotic field
(eqs. pars, rad, E:def_E and Theorem 4.2 of the reference paper).
"""

from __future__ import annotations

import math

import numba
import numpy as np

OK, NOT_FINITE, ASYMMETRIC, DOUBTFUL = 0, 1, 2, 3


@numba.njit(cache=True, nogil=True)
def _status(f, i, rtol):
    scale = 0.0
    for k in range(9):
        if not math.isfinite(f[i, k]):
            return NOT_FINITE
        scale = max(scale, abs(f[i, k]))
    asymmetry = max(abs(f[i, 1] - f[i, 3]), abs(f[i, 2] - f[i, 6]), abs(f[i, 5] - f[i, 7]))
    if asymmetry > rtol * max(scale, 2.2250738585072014e-308):
        return ASYMMETRIC
    return OK


@numba.njit(cache=True, nogil=True)
def asymptotic_rows(f, rtol, J, L1, L2, M, N, Z, D, E, alpha, beta, c1, c2, radius, cpx, cpy, distance,
                    turning, loops, limit_rotation, past_rotation, stability, invariant, status):
    """Fill the field arrays for the flattened tensors ``f`` ``(n, 9)``; ``status`` flags rows that are
    not finite, not symmetric, or need the eigenvalue test (:data:`DOUBTFUL`)."""
    nan = math.nan
    pi = math.pi
    for i in range(f.shape[0]):
        s = _status(f, i, rtol)
        status[i] = s
        if s != OK:
            continue
        j, m, n = f[i, 0], f[i, 4], f[i, 8]
        l1 = (f[i, 2] + f[i, 6]) * 0.5
        l2 = (f[i, 1] + f[i, 3]) * -0.5
        z = (f[i, 5] + f[i, 7]) * 0.5
        d = m * j - l2**2
        e = j * z**2 + 2.0 * l1 * l2 * z + m * l1**2
        trace = j + m + n
        if not (j > 0.0 and d > 0.0 and n * d - e > 1e3 * rtol * trace**3):
            status[i] = DOUBTFUL
        J[i], M[i], N[i], L1[i], L2[i], Z[i], D[i], E[i] = j, m, n, l1, l2, z, d, e
        stability[i] = e / d if e != 0.0 else nan
        invariant[i] = l1 == 0.0 and z == 0.0
        limit_rotation[i] = -1 if z > 0.0 else (1 if z < 0.0 else 0)
        past_rotation[i] = -limit_rotation[i]
        turning[i] = nan
        loops[i] = nan
        if e == 0.0:
            alpha[i] = beta[i] = c1[i] = c2[i] = nan
            radius[i] = cpx[i] = cpy[i] = distance[i] = nan
            continue
        a = -d * z / e
        root_d = math.sqrt(d)
        k1 = root_d * (z * l2 + m * l1) / e
        alpha[i], beta[i], c1[i], c2[i] = a, d * l1 / e, k1, root_d * (l1 * l2 + z * j) / e
        if z == 0.0:
            radius[i] = cpx[i] = cpy[i] = distance[i] = nan
            turning[i] = abs(k1) * pi
            loops[i] = math.floor(turning[i] / (2.0 * pi))
            continue
        cpy[i] = -l1 / z
        cpx[i] = 0.0
        radius[i] = abs(cpy[i])
        em = math.expm1(-pi * abs(a))
        sine = math.sin(0.5 * pi * k1)
        ratio = (em * em + 4.0 * (1.0 + em) * (sine * sine)) / (-em * (2.0 + em))
        distance[i] = math.sqrt(2.0 * pi * d / z**2 * (abs(a) * ratio) / (k1**2 + a**2))


def fill(f: np.ndarray, out: dict, rtol: float) -> np.ndarray:
    """Run :func:`asymptotic_rows` into the arrays of ``out``; return the per-row status."""
    status = np.empty(f.shape[0], dtype=np.int8)
    names = ("J", "L1", "L2", "M", "N", "Z", "D", "E", "alpha", "beta", "c1", "c2", "radius", "center_point_x",
             "center_point_y", "center_distance", "turning_angle", "loops", "limit_rotation", "past_rotation",
             "stability_rate", "has_invariant_measure")
    asymptotic_rows(f, rtol, *(out[name] for name in names), status)
    return status
