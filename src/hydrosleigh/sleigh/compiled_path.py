"""The compiled engine's path for one exact trajectory: the initial data to every field in one compiled call.

:func:`hydrosleigh.kernels.samples.explicit_grid_fields` checks the grid, finds the explicit solution
(eqs. (20), (21) of [1]_) and writes the fields of :func:`~hydrosleigh.sleigh.trajectory.exact_fields`, the
times, the energy and the constraint residual into one block, so that the Python around the kernel is a few
checks of floats: a whole 11-sample trajectory takes about 12 us, against 42 us through ``explicit_solution``
and ``exact_fields`` (and the difference grows when the interpreter's caches are cold, as between other work).

It takes the common case only: numbers of type ``float``, ``int`` or ``numpy.float64`` within range, a
writeable C-contiguous float64 grid (numba would compile a version of its own for any other array type), a
transition of finite energy on an equally spaced grid, a tensor that is not near-classical
(:func:`~hydrosleigh.sleigh.trajectory.near_classical`). Everything else, bad input included, gets ``None``
and takes the general path, which names any error. The values are those of the general path with
``engine="numba"`` (the same kernels), up to the last bit of ``tau0``: compiled, ``arcsinh`` is the C
library's, which rounds differently from NumPy's in about one case in twelve
(``tests/sleigh/test_compiled_path.py``).

References
----------
.. [1] Yu. N. Fedorov and L. C. Garcia-Naranjo, "The hydrodynamic Chaplygin sleigh",
   J. Phys. A: Math. Theor. 43 (2010) 434013, arXiv:1004.4484.
"""

from __future__ import annotations

import numpy as np

from .._validate import MAX_MAGNITUDE, SMALLEST_NORMAL, plain_initial_data
from ..kernels import samples as ksm
from ..kernels._jit import compiled
from . import quadrature as q
from . import single_path
from .engine import runs_compiled
from .trajectory import near_classical, physical_constants

__all__ = ["kernel_constants", "trajectory"]


def kernel_constants(inertia) -> tuple | None:
    """The arguments of :func:`~hydrosleigh.kernels.samples.explicit_grid_fields` that depend on the tensor only
    (a :class:`~hydrosleigh.sleigh.planar_inertia.PlanarInertia`), or ``None`` for a near-classical tensor,
    which the general path takes (computed once per sleigh). The NumPy one-call path,
    :func:`hydrosleigh.sleigh.single_path.trajectory`, takes the same tuple."""
    n = inertia.normalised
    D, E, alpha, beta, c1, c2 = inertia.normalised_constants
    if near_classical(beta, c2, n.Z, n.L1):
        return None
    return (n.J, n.L1, n.L2, n.M, n.Z, D, E, alpha, beta, c1, c2, n.scale, physical_constants(inertia))


def trajectory(constants: tuple, omega0, v10, t, phi0, x0, y0, engine):
    """The exact :class:`~hydrosleigh._types.PlanarTrajectory` from ``(omega0, v10, phi0, x0, y0)`` at ``t = 0``,
    sampled at ``t``, of the sleigh whose tensor gave ``constants`` (:func:`kernel_constants`), when ``engine``
    resolves to ``"numba"`` and the compiled call applies (module docstring); else ``None``. Raises nothing of
    its own."""
    # numba compiles another version for each array type: a read-only or strided grid takes the general path,
    # which copies it, rather than a compilation of its own
    flags = t.flags if type(t) is np.ndarray else None
    if not (flags is not None and t.dtype == np.float64 and t.ndim == 1 and flags.c_contiguous and flags.writeable
            and runs_compiled(engine, t.size, "trajectory")):
        return None
    values = plain_initial_data(omega0, v10, phi0, x0, y0)
    if values is None:
        return None
    block = np.empty((t.size, single_path.FIELD_BLOCK), order="F")  # each field a contiguous column
    if not compiled(ksm.explicit_grid_fields)(*constants, *values, t, MAX_MAGNITUDE, SMALLEST_NORMAL, q.NODES,
                                              q.WEIGHTS, q.ANTIDERIVATIVE_T, block.T):
        return None
    return single_path.trajectory_of_block(block)
