"""The one place where ``engine`` is resolved to a backend: ``"numpy"``, ``"numba"`` or ``"auto"``.

``engine`` only selects how the kernels of :mod:`hydrosleigh.kernels` run, never what they compute:
``"numpy"`` calls them on arrays, ``"numba"`` runs their compiled versions (the optional extra ``[fast]``;
compiled once, then cached on disk). The results agree to rounding (``tests/test_kernels_engines.py``).

The auto rule: ``"auto"`` is ``"numba"`` when the work -- trajectory samples times cases, or asymptotic
records -- is at least :data:`AUTO_NUMBA_WORK` and numba is installed; else ``"numpy"``, and numba is not
even imported. The rule depends on the work only, never on what the process did before, so that a result
does not change with the history of the process (a sweep resumed in worker processes is identical to the
uninterrupted run). Once loaded, the compiled kernels are faster than the NumPy ones at every size measured
(one trajectory of 50 samples: 84 us against 194 us; 100 asymptotic records: 20 us against 100 us), but
importing numba and loading the cached kernels costs 0.5 to 3 s, which only a call of about a million
elements repays (10,000 trajectories of 201 samples save about 0.6 s). Measured on a shared 2-core Xeon
with the cases of ``benchmarks/bench_exact.py`` and ``benchmarks/bench_batch.py`` at smaller sizes;
``tests/test_kernels_engines.py`` checks that small work does not import numba.
"""

from __future__ import annotations

import numpy as np

from ..errors import HydrosleighError
from ..kernels._jit import compiled, numba_available

__all__ = ["AUTO_NUMBA_WORK", "ENGINES", "evaluate", "select_engine"]

ENGINES = ("auto", "numpy", "numba")
AUTO_NUMBA_WORK = 1_000_000


def select_engine(engine: str, work: int) -> str:
    """``"numpy"`` or ``"numba"`` for ``engine`` and ``work`` elements (the auto rule above).

    Raises
    ------
    HydrosleighError
        For an unknown ``engine``.
    OptionalDependencyError
        For ``engine="numba"`` without numba, naming the extra.
    """
    if engine not in ENGINES:
        raise HydrosleighError(f"engine must be 'auto', 'numpy' or 'numba', got {engine!r}")
    if engine == "auto":
        return "numba" if work >= AUTO_NUMBA_WORK and numba_available() else "numpy"
    if engine == "numba" and not numba_available():
        from .._optional import import_optional

        import_optional("numba", extra="fast", purpose="the compiled engine (engine='numba')")
    return engine


def evaluate(kernel, engine: str, *args):
    """``kernel(*args)`` on the backend ``engine`` (``"numpy"`` or ``"numba"``, already selected): NumPy
    broadcasting with the discarded branches' divisions by zero silenced, or the compiled kernel."""
    if engine == "numba":
        return compiled(kernel)(*args)
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        return kernel(*args)
