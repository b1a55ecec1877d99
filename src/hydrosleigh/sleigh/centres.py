"""The centres of the limit circles of transition solutions (Proposition 4.1 of [1]_), in closed form.

The drift of the point C is the exactly integrated series of :mod:`hydrosleigh.kernels.limit_centres`
(no quadrature): about 50 terms per solution, the same kernel for both engines. Solutions with
``|alpha| + |c1| >`` :data:`~hydrosleigh.kernels.limit_centres.SERIES_LIMIT`, or whose series did not
converge, take the quadrature of the drift to ``|T| = T_CUT``
(:func:`hydrosleigh.sleigh.trajectory.limit_centres`), which the tests also use as the independent
reference.

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import numpy as np

from ..kernels import limit_centres as klc
from ..kernels._jit import compiled
from . import trajectory
from .records import SolutionArrays

__all__ = ["BLOCK", "SPARE", "limit_centres"]

BLOCK = 4096  # solutions per NumPy call: the series' dozen complex temporaries stay in the L2 cache
# a block stops once all but this many of its solutions converged; those run again together from the start:
# for 1/32 of a block that costs about 2 terms per solution of the block (1/32 of ~60), less than the round of
# 4 terms (or more) it saves every other solution
SPARE = BLOCK // 32


def limit_centres(sol: SolutionArrays, engine: str = "numpy", out: np.ndarray | None = None) -> np.ndarray:
    """Positions of C as ``T -> -inf`` and ``T -> +inf`` for transition solutions with ``Z != 0``:
    ``(n, 4)`` columns ``past_x, past_y, future_x, future_y``; ``engine`` is ``"numpy"`` or ``"numba"``.

    ``out``, a ``(4, n)`` float64 array, receives the four columns as its rows (each field contiguous); the
    returned array is then its transpose."""
    n = len(sol)
    rows = np.empty((4, n)) if out is None else out
    eligible = np.abs(sol.alpha) + np.abs(sol.c1) <= klc.SERIES_LIMIT
    if eligible.all():
        done = _series(sol, engine, rows)
    else:
        done = np.zeros(n, dtype=np.bool_)
        series = np.flatnonzero(eligible)
        if series.size:
            part = np.empty((4, series.size))
            done[series] = _series(sol.take(series), engine, part)
            rows[:, series] = part
    rest = np.flatnonzero(~done)
    if rest.size:  # every row the series did not give is written here: no NaN fill before
        rows[:, rest] = trajectory.limit_centres(sol.take(rest), engine).T
    return rows.T


def _series(sol: SolutionArrays, engine: str, out: np.ndarray) -> np.ndarray:
    """:func:`~hydrosleigh.kernels.limit_centres.limit_centre_points` of every solution into the rows of
    ``out`` ``(4, n)``; returns where the series converged to finite centres."""
    n = len(sol)
    done = np.empty(n, dtype=np.bool_)
    if engine == "numba":
        compiled(klc.limit_centre_rows)(*sol.arrays(), out, done)
        done &= np.isfinite(out).all(axis=0)
    elif n == 1:  # plain floats: cheaper than NumPy calls on one-element arrays
        *point, converged = klc.limit_centre_points(*(float(a[0]) for a in sol.arrays()))
        out[:, 0] = point
        done[0] = converged and all(np.isfinite(point))
    else:
        with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
            for start in range(0, n, BLOCK):
                _block(sol, slice(start, min(start + BLOCK, n)), SPARE, out, done)
            late = np.flatnonzero(~done)  # the late solutions, and those the series cannot take
            for start in range(0, late.size, BLOCK):
                _block(sol, late[start:start + BLOCK], 0, out, done)
    return done


def _block(sol: SolutionArrays, rows, spare: int, out: np.ndarray, done: np.ndarray) -> None:
    """The series of the solutions ``rows`` (a slice or indices) into ``out[:, rows]`` and ``done[rows]``."""
    *point, converged = klc.limit_centre_points(*(a[rows] for a in sol.arrays()), spare)
    for k, value in enumerate(point):  # while in cache: the rows and their finiteness
        out[k, rows] = value
        converged &= np.isfinite(value)
    done[rows] = converged
